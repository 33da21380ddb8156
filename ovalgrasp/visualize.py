"""Pictures for people: ground-truth part overlays, heatmaps and grasps drawn on the RGB frame."""
from __future__ import annotations

import cv2
import numpy as np

from ovalgrasp.camera import Intrinsics


def label_colours(n: int) -> np.ndarray:
    """n distinct RGB colours (golden-angle hues), uint8 (n,3)."""
    hues = (np.arange(n) * 137.508) % 360
    hsv = np.stack([hues / 2, np.full(n, 200), np.full(n, 255)], axis=1).astype(np.uint8)[None]
    return cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)[0]


def part_overlay(rgb: np.ndarray, labels: np.ndarray, names: dict[int, str], alpha: float = 0.55) -> np.ndarray:
    """RGB with each labelled part tinted and named at its centroid."""
    out = rgb.copy()
    colours = label_colours(max(names, default=0) + 1)
    for label, name in names.items():
        m = labels == label
        if not m.any():
            continue
        out[m] = (out[m] * (1 - alpha) + colours[label] * alpha).astype(np.uint8)
        v, u = np.nonzero(m)
        cv2.putText(out, name, (int(u.mean()) - 20, int(v.mean())), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (255, 255, 255), 1,
                    cv2.LINE_AA)
    return out


def heatmap_overlay(rgb: np.ndarray, heatmap: np.ndarray, alpha: float = 0.5) -> np.ndarray:
    """RGB blended with a [0,255] heatmap (JET colours)."""
    h = np.clip(heatmap, 0, 255).astype(np.uint8)
    colour = cv2.cvtColor(cv2.applyColorMap(h, cv2.COLORMAP_JET), cv2.COLOR_BGR2RGB)
    return (rgb * (1 - alpha) + colour * alpha).astype(np.uint8)


def draw_gripper(img: np.ndarray, T_cam_grasp: np.ndarray, width: float, intr: Intrinsics,
                 colour=(0, 255, 0), thickness: int = 2) -> np.ndarray:
    """Draw a parallel-jaw gripper (Contact-GraspNet frame) projected into the image."""
    from .gripper import outline
    pts = outline(width)
    cam = pts @ T_cam_grasp[:3, :3].T + T_cam_grasp[:3, 3]
    z = np.maximum(cam[:, 2], 1e-6)
    uv = np.stack([intr.fx * cam[:, 0] / z + intr.cx, intr.fy * cam[:, 1] / z + intr.cy], axis=1)
    uv = np.round(uv).astype(int)
    out = img.copy()
    for a, b in [(0, 1), (2, 3), (2, 4), (3, 5)]:
        cv2.line(out, tuple(uv[a]), tuple(uv[b]), colour, thickness, cv2.LINE_AA)
    return out
