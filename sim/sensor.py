"""Seeded depth-sensor models: structured light (Kinect-class) and active stereo (RealSense D4xx)."""
from __future__ import annotations

import cv2
import numpy as np


def noisy_depth(depth: np.ndarray, rng: np.random.Generator, edge_threshold_m: float = 0.02,
                edge_dropout: float = 0.5) -> np.ndarray:
    """depth (H,W) float32 metres, 0 = no reading → a copy as a structured-light sensor would return it.

    Axial σ follows Nguyen et al. (2012) for Kinect-class sensors: 1.2 mm + 1.9 mm·(z − 0.4 m)².
    """
    out = depth.astype(np.float32).copy()
    valid = out > 0
    z = out[valid]
    out[valid] = z + rng.normal(0.0, 1.0, z.shape) * (0.0012 + 0.0019 * (z - 0.4) ** 2)
    out = np.round(out * 1000.0) / 1000.0
    gy, gx = np.gradient(np.where(valid, depth, 0).astype(np.float32))
    edges = (np.hypot(gx, gy) > edge_threshold_m) & valid
    drop = edges & (rng.random(out.shape) < edge_dropout)
    out[drop | ~valid] = 0.0
    return out.astype(np.float32)


def realsense_depth(depth: np.ndarray, rng: np.random.Generator, fx: float = 910.0, baseline_m: float = 0.05,
                    subpixel: float = 0.08, min_range_m: float = 0.28, band_fraction: float | None = None,
                    flying: float = 0.4, holes: float = 0.006) -> np.ndarray:
    """depth (H,W) float32 metres, 0 = no reading → a copy as an active-stereo RealSense D4xx would return it.

    - stereo shadow: a surface the right imager cannot see past a nearer one (left of near objects) reads 0,
      and so does a band on the image's left edge, as wide as the disparity (cropped by `band_fraction`);
    - axial noise σ = z²·subpixel/(fx·baseline), plus a smooth low-frequency ripple; disparity quantised to
      1/32 px, then depth to 1 mm;
    - flying pixels: at depth edges some pixels take a value between the near and the far surface;
    - holes: scattered blobs with no reading (low texture, specular patches), and nothing below `min_range_m`.
    """
    z = depth.astype(np.float64)
    h, w = z.shape
    valid = z > 0
    disp = np.where(valid, fx * baseline_m / np.where(valid, z, 1.0), 0.0)
    shadow = np.zeros_like(valid)
    kmax = int(min(np.ceil(disp.max() - disp[valid].min()) if valid.any() else 0, 96))
    for k in range(1, kmax + 1):  # a nearer pixel k to the right hides this one from the right imager
        shadow[:, :-k] |= disp[:, k:] - disp[:, :-k] > k
    frac = float(rng.uniform(0.3, 1.0)) if band_fraction is None else band_fraction
    cols = np.arange(w)[None, :]
    band = cols < disp * frac
    sigma = z ** 2 * subpixel / (fx * baseline_m)
    ripple = cv2.GaussianBlur(rng.normal(0, 1, (h // 16 + 1, w // 16 + 1)).astype(np.float32), (0, 0), 1.5)
    ripple = cv2.resize(ripple, (w, h), interpolation=cv2.INTER_CUBIC).astype(np.float64)
    noisy = z + rng.normal(0, 1, z.shape) * sigma + ripple * 0.6 * sigma
    d_q = np.round(fx * baseline_m / np.where(noisy > 0, noisy, 1.0) * 32) / 32
    out = np.where(valid, fx * baseline_m / np.maximum(d_q, 1e-6), 0.0)
    # Flying pixels: mixtures of the near and far surface at depth discontinuities.
    near = cv2.erode(np.where(valid, z, 99.0).astype(np.float32), np.ones((3, 3), np.uint8)).astype(np.float64)
    far = cv2.dilate(z.astype(np.float32), np.ones((3, 3), np.uint8)).astype(np.float64)
    edge = valid & (far - near > 0.03) & (near < 99)
    fly = edge & (rng.random(z.shape) < flying)
    t = rng.random(z.shape)
    out[fly] = (near + t * (far - near))[fly]
    # Blob holes.
    blobs = cv2.GaussianBlur(rng.random((h // 8 + 1, w // 8 + 1)).astype(np.float32), (0, 0), 1.2)
    blobs = cv2.resize(blobs, (w, h), interpolation=cv2.INTER_LINEAR)
    hole = blobs > np.quantile(blobs, 1 - holes) if holes > 0 else np.zeros_like(valid)
    out[~valid | shadow | band | hole | (out < min_range_m) | (out > 10.0)] = 0.0
    return (np.round(out * 1000.0) / 1000.0).astype(np.float32)
