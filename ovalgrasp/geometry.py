"""Tabletop geometry shared by the segmenter and the proposer: gravity, support plane, object clusters.

All functions are pure: arrays in (camera frame, metres), arrays out.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .camera import Intrinsics, backproject, transform_points


class NoSupportPlane(ValueError):
    pass


@dataclass
class Tabletop:
    """Pixels of a frame lifted into a gravity-aligned frame, with the support plane at height 0."""
    T_world_cam: np.ndarray  # (4,4) camera → world with z up and the table at z = table_z
    table_z: float
    pixels: np.ndarray  # (N,2) (u, v) of every valid pixel kept
    points_cam: np.ndarray  # (N,3)
    points_world: np.ndarray  # (N,3)
    height: np.ndarray  # (N,) height above the table, metres
    estimated_gravity: bool


def _frame_from_normal(normal: np.ndarray, d: float) -> np.ndarray:
    """T_world_cam for a plane n·p + d = 0 (camera frame, n towards the camera): world z = n, origin under the camera."""
    z = normal / np.linalg.norm(normal)
    x = np.cross([0.0, 1.0, 0.0], z)  # camera's y axis points down: x ends up along the view, horizontally
    if np.linalg.norm(x) < 1e-6:
        x = np.cross([1.0, 0.0, 0.0], z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.stack([x, y, z])  # rows: world axes in camera coordinates
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = [0.0, 0.0, d]  # camera sits d above the plane (plane at world z = 0)
    return T


def fit_plane(points: np.ndarray, distance: float = 0.008, iterations: int = 200, seed: int = 0
              ) -> tuple[np.ndarray, float, np.ndarray]:
    """RANSAC plane via open3d: (normal (3,), d, inlier mask) with n·p + d = 0."""
    import open3d as o3d
    if len(points) < 50:
        raise NoSupportPlane("too few valid depth points to find the support plane")
    o3d.utility.random.seed(seed)
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    model, inliers = pcd.segment_plane(distance_threshold=distance, ransac_n=3, num_iterations=iterations)
    n = np.array(model[:3])
    d = float(model[3])
    mask = np.zeros(len(points), bool)
    mask[np.asarray(inliers, int)] = True
    return n, d, mask


def lift_tabletop(depth: np.ndarray, intr: Intrinsics, T_world_cam: np.ndarray | None = None,
                  stride: int = 1, max_range: float = 2.0) -> Tabletop:
    """Find the support plane (in the gravity frame when `T_world_cam` is given) and heights above it."""
    valid = np.zeros(depth.shape, bool)
    valid[::stride, ::stride] = True
    valid &= depth < max_range
    pts, pix = backproject(depth, intr, valid)
    if len(pts) < 50:
        raise NoSupportPlane("too few valid depth points to find the support plane")
    rng = np.random.default_rng(0)
    sample = pts[rng.choice(len(pts), min(len(pts), 8000), replace=False)]
    if T_world_cam is not None:
        world = transform_points(T_world_cam, pts)
        # The support plane is the dominant horizontal surface: the mode of point heights.
        sample_w = transform_points(T_world_cam, sample)
        hist, edges = np.histogram(sample_w[:, 2], bins=np.arange(sample_w[:, 2].min(), sample_w[:, 2].max() + 0.01, 0.005))
        k = int(hist.argmax())
        near = np.abs(sample_w[:, 2] - (edges[k] + 0.0025)) < 0.01
        table_z = float(np.median(sample_w[near, 2]))
        return Tabletop(np.asarray(T_world_cam, float), table_z, pix, pts, world, world[:, 2] - table_z, False)
    n, d, _ = fit_plane(sample)
    if n @ -sample.mean(axis=0) < 0:  # orient the normal towards the camera
        n, d = -n, -d
    T = _frame_from_normal(n, d / np.linalg.norm(n))
    world = transform_points(T, pts)
    return Tabletop(T, 0.0, pix, pts, world, world[:, 2], True)


CLUSTER_MIN_HEIGHT = 0.008  # clustering starts this far above the support plane (clear of its depth noise)
FLAT_MIN_HEIGHT = 0.003  # flat objects (scissors lying down) start here, at least 5σ of the plane's noise


def flat_floor(height: np.ndarray) -> float:
    """Height above which a point is surely not the table: 5σ of the support plane's depth noise
    (robust σ from the points near the plane), and at least FLAT_MIN_HEIGHT."""
    near_table = np.abs(height) < CLUSTER_MIN_HEIGHT
    noise = 1.4826 * float(np.median(np.abs(height[near_table]))) if near_table.any() else 0.001
    return max(FLAT_MIN_HEIGHT, 5 * noise)


def cluster_objects(points_world: np.ndarray, height: np.ndarray, min_height: float = CLUSTER_MIN_HEIGHT,
                    max_height: float = 0.5, voxel: float = 0.006, eps: float = 0.014, min_points: int = 8
                    ) -> np.ndarray:
    """Label (N,) per point: −1 for table/background, else an object cluster id (0 = largest)."""
    import open3d as o3d
    labels = np.full(len(points_world), -1, np.int64)
    above = np.nonzero((height > min_height) & (height < max_height))[0]
    if len(above) < min_points:
        return labels
    keys = np.floor(points_world[above] / voxel).astype(np.int64)
    _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    centres = np.zeros((len(first), 3))
    np.add.at(centres, inverse.ravel(), points_world[above])
    centres /= np.bincount(inverse.ravel(), minlength=len(first))[:, None]
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(centres))
    vox_labels = np.asarray(pcd.cluster_dbscan(eps=eps, min_points=min_points, print_progress=False))
    point_labels = vox_labels[inverse.ravel()]
    ok = point_labels >= 0
    if not ok.any():
        return labels
    # Renumber by size so that 0 is the largest cluster.
    ids, counts = np.unique(point_labels[ok], return_counts=True)
    rank = {int(i): r for r, i in enumerate(ids[np.argsort(-counts)])}
    labels[above[ok]] = [rank[int(i)] for i in point_labels[ok]]
    return labels
