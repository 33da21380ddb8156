"""Analytic grasp sampler for single-view clouds: sample gripper frames at surface points, keep those whose
closing region holds object points, whose fingers and palm are free and whose fingertips clear the table.

Works on the partial cloud a head camera sees (no back surfaces needed), in the gravity frame from
`ovalgrasp.geometry`. Output in the camera frame, Contact-GraspNet convention (ARCHITECTURE §2).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from ovalgrasp.camera import Intrinsics
from ovalgrasp.geometry import cluster_objects, lift_tabletop
from ovalgrasp.types import GraspSet

PALM_Z = 0.066  # palm face along the approach axis
TIP_Z = 0.112  # fingertips
CONTACT_Z = 0.1034
FINGER_HALF_Y = 0.012
FINGER_THICKNESS = 0.012


@dataclass(frozen=True)
class AntipodalConfig:
    max_width: float = 0.10  # Fetch gripper opening
    width_margin: float = 0.01  # opened this much wider than the object
    samples: int = 150  # surface points tried
    table_clearance: float = 0.008  # fingertips stay this far above the table
    max_grasps: int = 300
    seed: int = 0


def _voxel_downsample(points: np.ndarray, voxel: float) -> np.ndarray:
    keys = np.floor(points / voxel).astype(np.int64)
    _, first = np.unique(keys, axis=0, return_index=True)
    return points[np.sort(first)]


def _approach_directions() -> np.ndarray:
    """Approach axes in the world frame (z up): straight down, tilted down, and horizontal."""
    dirs = [np.array([0.0, 0.0, -1.0])]
    for tilt in (np.radians(35), np.radians(70), np.radians(90)):
        for az in np.radians(np.arange(0, 360, 45)):
            dirs.append(np.array([np.sin(tilt) * np.cos(az), np.sin(tilt) * np.sin(az), -np.cos(tilt)]))
    return np.array(dirs)


def _closing_axes(z: np.ndarray, count: int = 6) -> np.ndarray:
    ref = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    a = np.cross(z, ref)
    a /= np.linalg.norm(a)
    b = np.cross(z, a)
    return np.array([np.cos(t) * a + np.sin(t) * b for t in np.linspace(0, np.pi, count, endpoint=False)])


class AntipodalSampler:
    name = "antipodal"

    def __init__(self, config: AntipodalConfig = AntipodalConfig()):
        self.config = config
        xs, zs, depths = [], [], []
        for z in _approach_directions():
            for x in _closing_axes(z):
                for depth_in in (0.02, 0.035):
                    xs.append(x)
                    zs.append(z)
                    depths.append(depth_in)
        x, z = np.array(xs), np.array(zs)
        self._frames = {"x": x, "y": np.cross(z, x), "z": z, "depth_in": np.array(depths)}

    def propose(self, depth: np.ndarray, intr: Intrinsics, T_world_cam: np.ndarray | None = None,
                object_mask: np.ndarray | None = None) -> GraspSet:
        cfg = self.config
        top = lift_tabletop(depth, intr, T_world_cam, stride=2)
        labels = cluster_objects(top.points_world, top.height)
        on_object = labels >= 0
        if object_mask is not None:
            on_object &= object_mask[top.pixels[:, 1], top.pixels[:, 0]]
        obj_idx = np.nonzero(on_object)[0]
        if len(obj_idx) == 0:
            return GraspSet.empty()
        world = top.points_world
        # Collisions count against everything above the table, not just the target.
        obstacles = _voxel_downsample(world[top.height > 0.004], 0.005)
        tree = cKDTree(obstacles)
        rng = np.random.default_rng(cfg.seed)
        centres_idx = rng.choice(obj_idx, min(cfg.samples, len(obj_idx)), replace=False)
        frames = self._frames
        found_T, found_w, found_s = [], [], []
        for ci in centres_idx:
            p = world[ci]
            near = obstacles[tree.query_ball_point(p, 0.16)]
            if len(near) < 5:
                continue
            if len(near) > 800:
                near = near[rng.choice(len(near), 800, replace=False)]
            ok, width, fill, centre = self._check(near, p, frames, top.table_z)
            if not ok.any():
                continue
            X, Z, depth_in = frames["x"][ok], frames["z"][ok], frames["depth_in"][ok]
            origins = p - (TIP_Z - depth_in)[:, None] * Z + centre[ok][:, None] * X  # fingers centred on the hold
            T = np.tile(np.eye(4), (int(ok.sum()), 1, 1))
            T[:, :3, 0], T[:, :3, 1], T[:, :3, 2], T[:, :3, 3] = X, np.cross(Z, X), Z, origins
            found_T.append(T)
            found_w.append(width[ok])
            found_s.append(fill[ok] * (0.6 + 0.4 * np.maximum(0.0, -Z[:, 2])))  # favour top-down approaches
        if not found_T:
            return GraspSet.empty()
        all_s = np.concatenate(found_s)
        order = np.argsort(-all_s, kind="stable")[: cfg.max_grasps]
        T_world = np.concatenate(found_T)[order]
        widths = np.concatenate(found_w)[order]
        scores = all_s[order]
        scores = scores / max(scores.max(), 1e-9)
        T_cam_world = np.linalg.inv(top.T_world_cam)
        poses = T_cam_world @ T_world
        contacts = (poses[:, :3, 3] - (widths / 2)[:, None] * poses[:, :3, 0] + CONTACT_Z * poses[:, :3, 2])
        return GraspSet(poses, contacts, widths, scores)

    def _check(self, pts: np.ndarray, p: np.ndarray, frames: dict, table_z: float):
        """Vectorised over F candidate frames at surface point p: (ok, width, fill, centre offset along x)."""
        cfg = self.config
        X, Y, Z, depth_in = frames["x"], frames["y"], frames["z"], frames["depth_in"]
        origin = p - (TIP_Z - depth_in)[:, None] * Z  # (F,3): fingertips reach depth_in past p
        local = pts[None, :, :] - origin[:, None, :]  # (F,K,3)
        lx = np.einsum("fkc,fc->fk", local, X)
        ly = np.einsum("fkc,fc->fk", local, Y)
        lz = np.einsum("fkc,fc->fk", local, Z)
        half = cfg.max_width / 2
        in_slab = (np.abs(ly) <= FINGER_HALF_Y) & (lz >= PALM_Z) & (lz <= TIP_Z)
        between = in_slab & (np.abs(lx) <= half)
        count = between.sum(axis=1)
        x_lo = np.where(between, lx, np.inf).min(axis=1)
        x_hi = np.where(between, lx, -np.inf).max(axis=1)
        width = np.minimum(x_hi - x_lo + cfg.width_margin, 1.0)
        centre = np.where(count > 0, (x_lo + x_hi) / 2, 0.0)
        ok = (count >= 4) & (width <= cfg.max_width)
        # The grasp plane must cut through the object, not graze its silhouette: it continues on both sides.
        across = (lz >= PALM_Z) & (lz <= TIP_Z) & (lx >= x_lo[:, None]) & (lx <= x_hi[:, None])
        for side in (-1.0, 1.0):
            ok &= (across & (side * ly > FINGER_HALF_Y) & (side * ly < 2.5 * FINGER_HALF_Y)).any(axis=1)
        rel = lx - centre[:, None]
        # The fingers open fully (as the executor does): their pads must be free of obstacles.
        fingers = in_slab & (np.abs(rel) >= half) & (np.abs(rel) <= half + FINGER_THICKNESS)
        palm = (np.abs(ly) <= 0.03) & (lz < PALM_Z) & (lz > PALM_Z - 0.04) & (np.abs(rel) <= 0.065)
        ok &= ~fingers.any(axis=1) & ~palm.any(axis=1)
        for side in (-1.0, 1.0):  # both fingertips clear the table
            tip = origin + (centre + side * half)[:, None] * X + TIP_Z * Z
            ok &= tip[:, 2] >= table_z + cfg.table_clearance
        mean_z = np.where(between, lz, 0).sum(axis=1) / np.maximum(count, 1)
        fill = np.minimum(1.0, count / 40.0) * np.clip(1.0 - np.abs(mean_z - CONTACT_Z) / 0.05, 0.01, 1.0)
        return ok, width, fill, centre
