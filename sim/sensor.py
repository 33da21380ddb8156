"""A seeded depth-sensor model: axial noise growing with range, 1 mm quantisation, dropout at edges."""
from __future__ import annotations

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
