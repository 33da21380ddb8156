"""Pinhole camera geometry in the optical frame (x right, y down, z forward; metres)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import InvalidInput

FOCAL_PER_SIDE = (0.05, 50.0)


@dataclass(frozen=True)
class Intrinsics:
    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int

    def validate(self, field: str = "intrinsics") -> "Intrinsics":
        for name in ("fx", "fy"):
            value = getattr(self, name)
            if not np.isfinite(value) or value <= 0:
                raise InvalidInput(f"{field}.{name}", f"must be a positive finite number, got {value}")
        for name in ("cx", "cy"):
            if not np.isfinite(getattr(self, name)):
                raise InvalidInput(f"{field}.{name}", "must be finite")
        for name in ("width", "height"):
            if int(getattr(self, name)) <= 0:
                raise InvalidInput(f"{field}.{name}", f"must be a positive integer, got {getattr(self, name)}")
        # Bounded by the image: a focal length of 1e308 px passes as finite but sends every point to the optical
        # axis. 0.05–50 × the longer side spans fields of view from ≈ 170° down to ≈ 1°.
        side = max(int(self.width), int(self.height))
        for name in ("fx", "fy"):
            if not FOCAL_PER_SIDE[0] * side <= getattr(self, name) <= FOCAL_PER_SIDE[1] * side:
                raise InvalidInput(f"{field}.{name}", f"must be within {FOCAL_PER_SIDE[0]}–{FOCAL_PER_SIDE[1]} × the "
                                                      f"image's longer side ({side} px), got {getattr(self, name)}")
        for name, extent in (("cx", int(self.width)), ("cy", int(self.height))):
            if not -extent <= getattr(self, name) <= 2 * extent:
                raise InvalidInput(f"{field}.{name}", f"must be within [-{extent}, {2 * extent}] px (the image "
                                                      f"and as much again each side), got {getattr(self, name)}")
        return self

    def as_dict(self) -> dict:
        return {"fx": self.fx, "fy": self.fy, "cx": self.cx, "cy": self.cy,
                "width": self.width, "height": self.height}

    @classmethod
    def from_dict(cls, data: dict, field: str = "intrinsics") -> "Intrinsics":
        if not isinstance(data, dict):
            raise InvalidInput(field, "must be a JSON object with fx, fy, cx, cy, width, height")
        missing = [k for k in ("fx", "fy", "cx", "cy", "width", "height") if k not in data]
        if missing:
            raise InvalidInput(field, f"missing {', '.join(missing)}")
        for name in ("width", "height"):  # pixels: a whole number, not silently truncated (640.5 is no size)
            value = data[name]
            if isinstance(value, bool) or not isinstance(value, (int, float)) or value != value or (
                    isinstance(value, float) and not value.is_integer()):
                raise InvalidInput(f"{field}.{name}", f"must be a whole number of pixels, got {value!r}")
        try:
            intr = cls(float(data["fx"]), float(data["fy"]), float(data["cx"]), float(data["cy"]),
                       int(data["width"]), int(data["height"]))
        except (TypeError, ValueError, OverflowError) as exc:  # OverflowError: 1e400 or an infinite size
            raise InvalidInput(field, f"values must be finite numbers ({exc})") from None
        return intr.validate(field)

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """points (N,3) camera frame → integer pixels (N,2) as (u, v) and a validity mask (N,)."""
        points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        z = points[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = self.fx * points[:, 0] / z + self.cx
            v = self.fy * points[:, 1] / z + self.cy
        ok = np.isfinite(u) & np.isfinite(v) & (z > 0)
        ui = np.zeros(len(points), dtype=np.int64)
        vi = np.zeros(len(points), dtype=np.int64)
        ui[ok] = np.rint(u[ok]).astype(np.int64)
        vi[ok] = np.rint(v[ok]).astype(np.int64)
        ok &= (ui >= 0) & (ui < self.width) & (vi >= 0) & (vi < self.height)
        return np.stack([ui, vi], axis=1), ok


def valid_depth(depth: np.ndarray) -> np.ndarray:
    """(H,W) bool: pixels with a finite, positive reading."""
    return np.isfinite(depth) & (depth > 0)


def backproject(depth: np.ndarray, intr: Intrinsics, mask: np.ndarray | None = None
                ) -> tuple[np.ndarray, np.ndarray]:
    """depth (H,W) float32 metres → points (N,3) in the camera frame and their pixels (N,2) (u, v).

    OpenCV/ROS convention: integer pixel coordinates are pixel centres (project rounds).
    """
    keep = valid_depth(depth)
    if mask is not None:
        keep &= mask.astype(bool)
    v, u = np.nonzero(keep)
    z = depth[v, u].astype(np.float64)
    x = (u - intr.cx) * z / intr.fx
    y = (v - intr.cy) * z / intr.fy
    return np.stack([x, y, z], axis=1), np.stack([u, v], axis=1)


def transform_points(T: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Apply a 4×4 homogeneous transform to (N,3) points (einsum: it does not wait on BLAS threads, several times
    faster than a matrix product on a busy machine)."""
    return np.einsum("ij,nj->ni", T[:3, :3], points) + T[:3, 3]
