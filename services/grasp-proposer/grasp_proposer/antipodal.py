"""Analytic grasp sampler for single-view clouds.

A head camera sees only the front of each object. The space right behind every seen surface point
is unknown, so the sampler treats it as occupied (extruding each point along its viewing ray, down
to the table, up to `occlusion_depth`). Then it samples gripper frames at surface points and keeps
those whose closing region holds (seen or occluded) object points, whose fingers and palm are free
along the whole approach, and whose fingertips clear the table. It works in the gravity frame from
`ovalgrasp.geometry`; output is in the camera frame, Contact-GraspNet convention (ARCHITECTURE §2).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from ovalgrasp.camera import Intrinsics
from ovalgrasp.geometry import cluster_objects, flat_floor, lift_tabletop
from ovalgrasp.types import GraspSet

from ovalgrasp.gripper import (APPROACH_TRAVEL, CONTACT_Z, FINGER_HALF_Y, FINGER_THICKNESS, FINGERTIP_Z, MAX_OPENING, PALM_HALF,
                               PALM_Z)

MIN_REACH = 0.003  # fingertips reach at least this far past the surface point they close around


@dataclass(frozen=True)
class AntipodalConfig:
    max_width: float = MAX_OPENING  # the fingers open fully on the approach
    clearance: float = 0.01  # each open finger keeps this much free space beside what it holds
    extra_opening: float = 0.005  # reported width = held extent + this (Contact-GraspNet's convention)
    per_centre: int = 4  # best grasps kept per sampled surface point
    samples: int = 100  # surface points tried, spread over every object
    occlusion_depth: float = 0.15  # cap on the unknown space assumed occupied behind an object
    table_clearance: float = 0.004  # fingertips stay this far above the table
    max_grasps: int = 300


def _voxel_downsample(points: np.ndarray, voxel: float) -> np.ndarray:
    keys = np.floor(points / voxel).astype(np.int64)
    _, first = np.unique(keys, axis=0, return_index=True)
    return points[np.sort(first)]


def _spread_centres(world: np.ndarray, labels: np.ndarray, total: int) -> np.ndarray:
    """Surface points to grasp at: every cluster gets a share (at least 12), spread by farthest-point sampling."""
    ids = [int(c) for c in np.unique(labels) if c >= 0]
    if not ids:
        return np.zeros((0, 3))
    out = []
    for c in ids:
        pts = _voxel_downsample(world[labels == c], 0.008)
        k = min(len(pts), max(12, total // len(ids)))
        chosen = [int(np.argmin(pts[:, 2]))]  # deterministic start: the lowest point
        dist = np.linalg.norm(pts - pts[chosen[0]], axis=1)
        for _ in range(k - 1):
            chosen.append(int(np.argmax(dist)))
            dist = np.minimum(dist, np.linalg.norm(pts - pts[chosen[-1]], axis=1))
        out.append(pts[chosen])
    return np.concatenate(out)


def _frame_set(view_h: np.ndarray) -> dict[str, np.ndarray]:
    """Candidate (x, y, z) gripper axes in the world frame, the approach coming from the robot's side.

    view_h: horizontal unit vector from the camera towards the scene.
    """
    side = np.array([-view_h[1], view_h[0], 0.0])
    approaches = [np.array([0.0, 0.0, -1.0])]
    for tilt in np.radians([35, 65, 90]):
        for az in np.radians([-60, -30, 0, 30, 60]):
            horizontal = np.cos(az) * view_h + np.sin(az) * side
            approaches.append(np.sin(tilt) * horizontal - np.cos(tilt) * np.array([0, 0, 1.0]))
    xs, zs, depths = [], [], []
    for z in approaches:
        z = z / np.linalg.norm(z)
        ref = side if abs(z @ side) < 0.9 else view_h
        a = np.cross(z, ref)
        a /= np.linalg.norm(a)
        b = np.cross(z, a)
        for t in np.linspace(0, np.pi, 6, endpoint=False):
            for depth_in in (0.008, 0.02, 0.035):
                xs.append(np.cos(t) * a + np.sin(t) * b)
                zs.append(z)
                depths.append(depth_in)
    x, z = np.array(xs), np.array(zs)
    return {"x": x, "y": np.cross(z, x), "z": z, "depth_in": np.array(depths)}


def _table_limited(frames: dict, p: np.ndarray, table_z: float, cfg: AntipodalConfig) -> dict:
    """The frames at surface point p with each reach past p (`depth_in`) cut to what the table leaves
    room for, so that objects lower than the deepest reach (scissors lying flat) are held as deep as
    the fingertips may go. A cut reach that repeats a shallower one of the same direction is dropped."""
    Z, X, Y = frames["z"], frames["x"], frames["y"]
    drop = (cfg.max_width / 2 + FINGER_THICKNESS) * np.abs(X[:, 2]) + FINGER_HALF_Y * np.abs(Y[:, 2])
    room = p[2] - table_z - cfg.table_clearance - drop  # how far the lowest fingertip corner may go below p
    down = -Z[:, 2]
    allowed = np.where(down > 1e-6, room / np.maximum(down, 1e-6), np.inf)
    depth = np.minimum(frames["depth_in"], allowed)
    keep = depth >= MIN_REACH
    # _frame_set lists each direction's reaches consecutively, shallowest first.
    same_direction = np.r_[False, (X[1:] == X[:-1]).all(axis=1) & (Z[1:] == Z[:-1]).all(axis=1)]
    keep &= ~(same_direction & np.r_[False, depth[1:] <= depth[:-1]])
    return {**{k: v[keep] for k, v in frames.items()}, "depth_in": depth[keep]}


class AntipodalSampler:
    name = "antipodal"

    def __init__(self, config: AntipodalConfig = AntipodalConfig()):
        self.config = config

    def propose(self, depth: np.ndarray, intr: Intrinsics, T_world_cam: np.ndarray | None = None,
                object_mask: np.ndarray | None = None) -> GraspSet:
        """depth (H,W) metres → grasps (camera frame). `object_mask` restricts where grasps may be centred."""
        cfg = self.config
        top = lift_tabletop(depth, intr, T_world_cam, stride=2)
        # Down to the plane's noise floor, so that flat objects (scissors lying down) are graspable too.
        labels = cluster_objects(top.points_world, top.height, min_height=flat_floor(top.height))
        on_object = labels >= 0
        if object_mask is not None:
            on_object &= object_mask[top.pixels[:, 1], top.pixels[:, 0]]
        if not on_object.any():
            return GraspSet.empty()
        camera = top.T_world_cam[:3, 3]  # camera centre in the world frame
        seen = top.points_world[labels >= 0]
        view = seen.mean(axis=0) - camera
        view_h = np.array([view[0], view[1], 0.0]) / max(np.hypot(view[0], view[1]), 1e-9)
        seen_pts, hidden_pts = self._with_occluded(top.points_world, labels, camera, view_h, top.table_z)
        # Seen surfaces keep thin parts (handles); the hidden volume only needs to be coarse.
        seen_pts = _voxel_downsample(seen_pts, 0.006)
        solid = np.concatenate([seen_pts, _voxel_downsample(hidden_pts, 0.012)])
        solid_seen = np.arange(len(solid)) < len(seen_pts)
        coarse = _voxel_downsample(solid, 0.012)
        tree, seen_tree, coarse_tree = cKDTree(solid), cKDTree(seen_pts), cKDTree(coarse)
        frames = _frame_set(view_h)
        centres = _spread_centres(top.points_world, np.where(on_object, labels, -1), cfg.samples)
        cluster_centre = {int(c): top.points_world[labels == c].mean(axis=0) for c in np.unique(labels[labels >= 0])}
        found_T, found_w, found_s, found_c = [], [], [], []
        for p in centres:
            at_p = _table_limited(frames, p, top.table_z, cfg)
            # Cheap pass on seen points near p: only frames whose closing region holds seen material go on.
            held = self._held_count(seen_pts[seen_tree.query_ball_point(p, 0.07)], p, at_p)
            keep = held >= 4
            if not keep.any():
                continue
            sub = {k: v[keep] for k, v in at_p.items()}
            near = tree.query_ball_point(p, 0.085)
            fine = solid[near]  # every point: a dropped one is a missed collision
            reach = coarse[coarse_tree.query_ball_point(p, 0.26)]
            ok, width, fill, centre, touched, flip = self._check(fine, solid_seen[near], reach, p, sub, top.table_z)
            if not ok.any():
                continue
            X, Z, depth_in = sub["x"][ok], sub["z"][ok], sub["depth_in"][ok]
            origins = p - (FINGERTIP_Z - depth_in)[:, None] * Z + centre[ok][:, None] * X  # fingers centred on the hold
            X = np.where(flip[ok][:, None], -X, X)  # x points from the contact finger across the hold
            T = np.tile(np.eye(4), (int(ok.sum()), 1, 1))
            T[:, :3, 0], T[:, :3, 1], T[:, :3, 2], T[:, :3, 3] = X, np.cross(Z, X), Z, origins
            grip_point = origins + CONTACT_Z * Z
            nearest = min(cluster_centre.values(), key=lambda c: np.linalg.norm(c[:2] - p[:2]))
            centred = np.clip(1.0 - np.linalg.norm(grip_point[:, :2] - nearest[:2], axis=1) / 0.15, 0.2, 1.0)
            top_down = 0.6 + 0.4 * np.maximum(0.0, -Z[:, 2])
            level = 1.0 - 0.5 * np.abs(X[:, 2])  # closing across gravity holds upright shapes squarely
            score = fill[ok] * top_down * centred * level
            best = np.argsort(-score)[: cfg.per_centre]  # a few per centre keep the set spread over the scene
            found_T.append(T[best])
            found_w.append(width[ok][best])
            found_s.append(score[best])
            found_c.append(fine[touched[ok][best]])
        if not found_T:
            return GraspSet.empty()
        all_s = np.concatenate(found_s)
        order = np.argsort(-all_s, kind="stable")[: cfg.max_grasps]
        T_world = np.concatenate(found_T)[order]
        widths = np.concatenate(found_w)[order]
        scores = all_s[order] / max(float(all_s.max()), 1e-9)
        T_cam_world = np.linalg.inv(top.T_world_cam)
        poses = T_cam_world @ T_world
        contacts = np.concatenate(found_c)[order] @ T_cam_world[:3, :3].T + T_cam_world[:3, 3]
        return GraspSet(poses, contacts, widths, scores)

    def _with_occluded(self, world: np.ndarray, labels: np.ndarray, camera: np.ndarray, view_h: np.ndarray,
                       table_z: float) -> np.ndarray:
        """Seen object points plus samples of the space each hides along its viewing ray, above the table.

        An object is assumed about as deep as it is wide across the view (capped), so the hidden
        space behind each cluster extends that far.
        """
        side = np.array([-view_h[1], view_h[0], 0.0])
        seen_all, hidden_all = [], []
        for c in np.unique(labels[labels >= 0]):
            seen = world[labels == c]
            lo, hi = np.percentile(seen @ side, [2, 98])
            depth = float(np.clip(hi - lo, 0.02, self.config.occlusion_depth))
            seen = _voxel_downsample(seen, 0.006)
            rays = seen - camera
            rays /= np.linalg.norm(rays, axis=1, keepdims=True)
            steps = np.arange(0.01, depth + 1e-9, 0.01)
            hidden = (seen[None, :, :] + steps[:, None, None] * rays[None, :, :]).reshape(-1, 3)
            seen_all.append(seen)
            hidden_all.append(hidden[hidden[:, 2] > table_z + 0.004])
        return np.concatenate(seen_all), np.concatenate(hidden_all)

    @staticmethod
    def _local(pts: np.ndarray, origin: np.ndarray, frames: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Point coordinates in every frame, each (F,K), from one matrix product."""
        axes = np.concatenate([frames["x"], frames["y"], frames["z"]])  # (3F,3)
        proj = (pts @ axes.T).T  # (3F,K)
        offset = np.einsum("fc,fc->f", np.tile(origin, (3, 1)), axes)[:, None]
        f = len(frames["x"])
        local = proj - offset
        return local[:f], local[f:2 * f], local[2 * f:]

    def _held_count(self, pts: np.ndarray, p: np.ndarray, frames: dict) -> np.ndarray:
        """(F,) number of points inside each frame's closing region (fully open fingers)."""
        if len(pts) == 0:
            return np.zeros(len(frames["x"]), int)
        origin = p - (FINGERTIP_Z - frames["depth_in"])[:, None] * frames["z"]
        lx, ly, lz = self._local(pts, origin, frames)
        return ((np.abs(ly) <= FINGER_HALF_Y) & (lz >= PALM_Z) & (lz <= FINGERTIP_Z) & (np.abs(lx) <= 0.05)).sum(axis=1)

    def _check(self, fine: np.ndarray, fine_seen: np.ndarray, coarse: np.ndarray, p: np.ndarray, frames: dict,
               table_z: float):
        """Vectorised over F candidate frames at surface point p: (ok, width, fill, centre offset along x,
        index into `fine` of the contact, whether the contact finger is the one at +x).

        The contact is a seen point the fingers hold, nearest either finger's pad (as Contact-GraspNet's
        contacts are observed points): projected into the image it lands on the part that is held, where
        the pad's ideal position can fall beside a thin object or on its hidden side.
        fine: points near p (seen surfaces at 6 mm, then the assumed hidden volume; fine_seen marks the
        seen) for what the fingers hold and touch at the grasp;
        coarse: points in reach of the whole gripper for the sweep of palm and fingers along the approach.
        """
        cfg = self.config
        X, Y, Z, depth_in = frames["x"], frames["y"], frames["z"], frames["depth_in"]
        origin = p - (FINGERTIP_Z - depth_in)[:, None] * Z  # (F,3): fingertips reach depth_in past p
        lx, ly, lz = self._local(fine, origin, frames)
        half = cfg.max_width / 2
        in_slab = (np.abs(ly) <= FINGER_HALF_Y) & (lz >= PALM_Z) & (lz <= FINGERTIP_Z)
        between = in_slab & (np.abs(lx) <= half)
        count = between.sum(axis=1)
        x_lo = np.where(between, lx, np.inf).min(axis=1)
        x_hi = np.where(between, lx, -np.inf).max(axis=1)
        has = count > 0
        x_lo, x_hi = np.where(has, x_lo, 0.0), np.where(has, x_hi, 0.0)
        width = x_hi - x_lo + cfg.extra_opening
        centre = (x_lo + x_hi) / 2
        ok = (count >= 6) & (x_hi - x_lo + 2 * cfg.clearance <= cfg.max_width) & (x_hi - x_lo >= 0.008)
        rel = lx - centre[:, None]
        fingers = in_slab & (np.abs(rel) >= half - 0.005) & (np.abs(rel) <= half + FINGER_THICKNESS)
        ok &= ~fingers.any(axis=1)
        # The grasp plane cuts through the object instead of grazing it: the object continues on both sides.
        across = (lz >= PALM_Z) & (lz <= FINGERTIP_Z) & (lx >= x_lo[:, None]) & (lx <= x_hi[:, None])
        for sign in (-1.0, 1.0):
            ok &= (across & (sign * ly > FINGER_HALF_Y) & (sign * ly < 2.5 * FINGER_HALF_Y)).any(axis=1)
            tip = origin + (centre + sign * half)[:, None] * X + FINGERTIP_Z * Z
            corner_drop = FINGER_HALF_Y * np.abs(Y[:, 2]) + FINGER_THICKNESS * np.abs(X[:, 2])  # lowest pad corner
            ok &= tip[:, 2] - corner_drop >= table_z + cfg.table_clearance
        if ok.any() and len(coarse):
            idx = np.nonzero(ok)[0]
            sub = {k: v[idx] for k, v in frames.items()}
            cx, cy, cz = self._local(coarse, origin[idx], sub)
            crel = cx - centre[idx, None]
            # Palm and fingers must be free over the whole approach, not only at the grasp.
            finger_sweep = ((cz >= PALM_Z - APPROACH_TRAVEL) & (cz < PALM_Z) & (np.abs(cy) <= FINGER_HALF_Y)
                            & (np.abs(crel) >= half) & (np.abs(crel) <= half + FINGER_THICKNESS))
            palm = ((cz < PALM_Z) & (cz > PALM_Z - 0.04 - APPROACH_TRAVEL) & (np.abs(cy) <= PALM_HALF[1])
                    & (np.abs(crel) <= PALM_HALF[0]))
            ok[idx] &= ~finger_sweep.any(axis=1) & ~palm.any(axis=1)
        held_seen = between & fine_seen[None, :]
        gap_lo = np.where(held_seen, lx - x_lo[:, None], np.inf)
        gap_hi = np.where(held_seen, x_hi[:, None] - lx, np.inf)
        flip = gap_hi.min(axis=1) < gap_lo.min(axis=1)
        touched = np.where(flip, gap_hi.argmin(axis=1), gap_lo.argmin(axis=1))
        ok &= held_seen.any(axis=1)
        mean_z = np.where(between, lz, 0).sum(axis=1) / np.maximum(count, 1)
        # More held material along the pads grips better; contact near the fingertips only is fragile.
        fill = np.minimum(1.0, count / 120.0) * np.clip(1.0 - np.abs(mean_z - 0.092) / 0.05, 0.05, 1.0)
        return ok, width, fill, centre, touched, flip
