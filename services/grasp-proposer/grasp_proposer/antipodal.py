"""Analytic grasp sampler for single-view clouds.

A head camera sees only the front of each object. The space right behind every seen surface point
is unknown, so the sampler treats it as occupied (extruding each point along its viewing ray, down
to the table, up to `occlusion_depth`). Then it samples gripper frames at surface points and keeps
those whose closing region holds (seen or occluded) object points, whose fingers and palm are free
along the whole approach, and whose fingertips clear the table. It works in the gravity frame from
`ovalgrasp.geometry`; output is in the camera frame, Contact-GraspNet convention (ARCHITECTURE §2).

Every candidate frame of every surface point is judged in one compiled pass (`_judge_frames`, numba): a frame
stops at its first failed test, so most point-frame pairs cost a few multiplications instead of the ~50 dense
(frames × points) array passes this took in numpy.
"""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from numba import njit
from scipy.spatial import cKDTree

from ovalgrasp.camera import Intrinsics
from ovalgrasp.geometry import cluster_objects, flat_floor, shared_tabletop, voxel_downsample
from ovalgrasp.types import GraspSet

from ovalgrasp.gripper import (APPROACH_TRAVEL, CONTACT_Z, FINGER_HALF_Y, FINGER_THICKNESS, FINGERTIP_Z, MAX_OPENING, PALM_HALF,
                               PALM_Z)

MIN_REACH = 0.003  # fingertips reach at least this far past the surface point they close around
_GRIPPER = (PALM_Z, FINGERTIP_Z, FINGER_HALF_Y, FINGER_THICKNESS, PALM_HALF[0], PALM_HALF[1], APPROACH_TRAVEL)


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


def _spread_centres(world: np.ndarray, labels: np.ndarray, total: int) -> tuple[np.ndarray, np.ndarray]:
    """Surface points to grasp at, and the cluster of each: every cluster gets a share (at least 12), spread by
    farthest-point sampling."""
    ids = [int(c) for c in np.unique(labels[labels >= 0])]
    if not ids:
        return np.zeros((0, 3)), np.zeros(0, np.int64)
    out, of = [], []
    for c in ids:
        pts = voxel_downsample(world[labels == c], 0.008)
        k = min(len(pts), max(12, total // len(ids)))
        chosen = [int(np.argmin(pts[:, 2]))]  # deterministic start: the lowest point
        dist = np.linalg.norm(pts - pts[chosen[0]], axis=1)
        for _ in range(k - 1):
            chosen.append(int(np.argmax(dist)))
            dist = np.minimum(dist, np.linalg.norm(pts - pts[chosen[-1]], axis=1))
        out.append(pts[chosen])
        of.append(np.full(len(chosen), c))
    return np.concatenate(out), np.concatenate(of)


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


def _table_limited(frames: dict, centres: np.ndarray, table_z: float, cfg: AntipodalConfig) -> dict:
    """The frames at every surface point, flattened with `centre` (index into `centres`), each reach past the
    point (`depth_in`) cut to what the table leaves room for, so that objects lower than the deepest reach
    (scissors lying flat) are held as deep as the fingertips may go. A cut reach that repeats a shallower one of
    the same direction is dropped."""
    Z, X, Y = frames["z"], frames["x"], frames["y"]
    drop = (cfg.max_width / 2 + FINGER_THICKNESS) * np.abs(X[:, 2]) + FINGER_HALF_Y * np.abs(Y[:, 2])
    room = centres[:, None, 2] - table_z - cfg.table_clearance - drop[None, :]  # (C,F): lowest fingertip corner
    down = -Z[:, 2]
    allowed = np.where(down > 1e-6, room / np.maximum(down, 1e-6), np.inf)
    depth = np.minimum(frames["depth_in"][None, :], allowed)
    keep = depth >= MIN_REACH
    # _frame_set lists each direction's reaches consecutively, shallowest first.
    same_direction = np.r_[False, (X[1:] == X[:-1]).all(axis=1) & (Z[1:] == Z[:-1]).all(axis=1)]
    keep[:, 1:] &= ~(same_direction[None, 1:] & (depth[:, 1:] <= depth[:, :-1]))
    centre, frame = np.nonzero(keep)
    centre = np.ascontiguousarray(centre)  # one compiled signature: nonzero's outputs are strided views
    return {"centre": centre, "x": X[frame], "y": Y[frame], "z": Z[frame], "depth_in": depth[centre, frame]}


def _csr(neighbours) -> tuple[np.ndarray, np.ndarray]:
    """cKDTree's list of index lists → (flat indices, offsets) for the compiled pass."""
    offsets = np.zeros(len(neighbours) + 1, np.int64)
    np.cumsum([len(n) for n in neighbours], out=offsets[1:])
    return np.concatenate([np.asarray(n, np.int64) for n in neighbours]), offsets


HOLD_TERMS = ("held_points", "seen_points", "pad_depth", "width", "down", "closing_tilt", "off_centre", "twist_arm",
              "lever", "grip_height", "body_height", "body_volume")


def _no_terms() -> dict[str, np.ndarray]:
    return {k: np.zeros(0) for k in HOLD_TERMS}


class AntipodalSampler:
    name = "antipodal"

    def __init__(self, config: AntipodalConfig = AntipodalConfig()):
        self.config = config

    def warm(self) -> None:
        """One pass over a synthetic tabletop: the frame judge compiled (~10 s once; numba caches it beside this
        module) or loaded from the cache, open3d and SciPy's KD-tree loaded."""
        from ovalgrasp.contracts import warm_up_frame
        frame = warm_up_frame()
        self.propose(frame.depth, frame.intrinsics, frame.T_world_cam)

    def propose(self, depth: np.ndarray, intr: Intrinsics, T_world_cam: np.ndarray | None = None,
                object_mask: np.ndarray | None = None) -> GraspSet:
        """depth (H,W) metres → grasps (camera frame). `object_mask`: only grasps centred there and with their contact
        there (the orchestrator's second pass on a small part to grasp)."""
        return self._propose(depth, intr, T_world_cam, object_mask, explain=False)[0]

    def propose_explained(self, depth: np.ndarray, intr: Intrinsics, T_world_cam: np.ndarray | None = None,
                          object_mask: np.ndarray | None = None) -> tuple[GraspSet, dict[str, np.ndarray]]:
        """`propose`'s grasps and, per grasp, the terms of its hold (HOLD_TERMS, gravity frame, metres), for
        `bench/bench_grasp_oracle.py --dump`: what a hold's outcome is measured against."""
        return self._propose(depth, intr, T_world_cam, object_mask, explain=True)

    def _propose(self, depth, intr, T_world_cam, object_mask, explain: bool):
        cfg = self.config
        # The segmenter's lift when it runs in this process (computed once), on every other pixel: the gripper
        # needs no finer. Clusters down to the plane's noise floor, so that flat objects (scissors lying down) are
        # graspable too.
        top, _ = shared_tabletop(depth, intr, T_world_cam).coarser(2)
        labels = cluster_objects(top.points_world, top.height, min_height=flat_floor(top.height))
        on_object = labels >= 0
        if object_mask is not None:
            on_object &= object_mask[top.pixels[:, 1], top.pixels[:, 0]]
        if not on_object.any():
            return GraspSet.empty(), _no_terms()
        camera = top.T_world_cam[:3, 3]  # camera centre in the world frame
        seen = top.points_world[labels >= 0]
        view = seen.mean(axis=0) - camera
        view_h = np.array([view[0], view[1], 0.0]) / max(np.hypot(view[0], view[1]), 1e-9)
        bodies = {} if explain else None
        seen_pts, hidden_pts = self._with_occluded(top.points_world, labels, camera, view_h, top.table_z, bodies)
        # Seen surfaces keep thin parts (handles); the hidden volume only needs to be coarse.
        seen_pts = voxel_downsample(seen_pts, 0.006)
        solid = np.concatenate([seen_pts, voxel_downsample(hidden_pts, 0.012)])
        solid_seen = np.arange(len(solid)) < len(seen_pts)
        coarse = voxel_downsample(solid, 0.012)
        centres, centre_body = _spread_centres(top.points_world, np.where(on_object, labels, -1), cfg.samples)
        if len(centres) == 0:
            return GraspSet.empty(), _no_terms()
        frames = _table_limited(_frame_set(view_h), centres, top.table_z, cfg)
        # Every point: a dropped one is a missed collision. The coarse cloud covers the whole gripper's sweep.
        fine_idx, fine_off = _csr(cKDTree(solid).query_ball_point(centres, 0.085))
        reach_idx, reach_off = _csr(cKDTree(coarse).query_ball_point(centres, 0.26))
        ok, width, count, seen_count, pad_z, offset, touched, flip = _judge_frames(
            centres, frames["centre"], frames["x"], frames["y"], frames["z"], frames["depth_in"],
            solid, solid_seen, fine_idx, fine_off, coarse, reach_idx, reach_off, top.table_z,
            cfg.max_width, cfg.clearance, cfg.extra_opening, cfg.table_clearance, _GRIPPER)
        T_cam_world = np.linalg.inv(top.T_world_cam)
        if object_mask is not None:  # the contact too: a wide hold centred on a teapot's knob closes on its lid
            pix, seen_ok = intr.project(solid[touched] @ T_cam_world[:3, :3].T + T_cam_world[:3, 3])
            near_mask = cv2.dilate(object_mask.astype(np.uint8), np.ones((5, 5), np.uint8)) > 0
            ok &= seen_ok & near_mask[pix[:, 1], pix[:, 0]]
        if not ok.any():
            return GraspSet.empty(), _no_terms()
        at = frames["centre"][ok]
        X, Z, depth_in = frames["x"][ok], frames["z"][ok], frames["depth_in"][ok]
        p = centres[at]
        origins = p - (FINGERTIP_Z - depth_in)[:, None] * Z + offset[ok][:, None] * X  # fingers centred on the hold
        X = np.where(flip[ok][:, None], -X, X)  # x points from the contact finger across the hold
        T_world = np.tile(np.eye(4), (len(X), 1, 1))
        T_world[:, :3, 0], T_world[:, :3, 1], T_world[:, :3, 2], T_world[:, :3, 3] = X, np.cross(Z, X), Z, origins
        grip_point = origins + CONTACT_Z * Z
        cluster_centres = np.array([top.points_world[labels == c].mean(axis=0) for c in np.unique(labels[labels >= 0])])
        to_cluster = np.linalg.norm(cluster_centres[None, :, :2] - centres[:, None, :2], axis=2)
        nearest = cluster_centres[np.argmin(to_cluster, axis=1)][at]
        centred = np.clip(1.0 - np.linalg.norm(grip_point[:, :2] - nearest[:, :2], axis=1) / 0.15, 0.2, 1.0)
        top_down = 0.6 + 0.4 * np.maximum(0.0, -Z[:, 2])
        level = 1.0 - 0.5 * np.abs(X[:, 2])  # closing across gravity holds upright shapes squarely
        # More held material along the pads grips better; contact near the fingertips only is fragile.
        fill = np.minimum(1.0, count[ok] / 120.0) * np.clip(1.0 - np.abs(pad_z[ok] - 0.092) / 0.05, 0.05, 1.0)
        score = fill * top_down * centred * level
        # A few per centre keep the set spread over the scene: best first within each centre, then the best overall.
        by_centre = np.lexsort((-score, at))
        rank = np.arange(len(at)) - np.searchsorted(at[by_centre], at[by_centre])
        kept = by_centre[rank < cfg.per_centre]
        order = kept[np.argsort(-score[kept], kind="stable")[: cfg.max_grasps]]
        poses = T_cam_world @ T_world[order]
        contacts = solid[touched[ok][order]] @ T_cam_world[:3, :3].T + T_cam_world[:3, 3]
        grasps = GraspSet(poses, contacts, width[ok][order], score[order] / max(float(score[order].max()), 1e-9))
        if not explain:
            return grasps, None
        body = [bodies[int(c)] for c in centre_body[at[order]]]
        com = np.array([b[0] for b in body]).reshape(-1, 3)
        lever = com - grip_point[order]
        terms = {"held_points": count[ok][order], "seen_points": seen_count[ok][order],
                 "pad_depth": pad_z[ok][order], "width": width[ok][order], "down": -Z[order, 2],
                 "closing_tilt": np.abs(X[order, 2]),
                 "off_centre": np.linalg.norm(grip_point[order, :2] - nearest[order, :2], axis=1),
                 # Gravity about the closing line turns the object between the pads, which only their friction
                 # resists; about any other axis the two pads resist it as a couple.
                 "twist_arm": np.abs(np.einsum("ij,ij->i", lever, np.cross([0.0, 0.0, 1.0], X[order]))),
                 "lever": np.linalg.norm(lever[:, :2], axis=1),
                 "grip_height": grip_point[order, 2] - top.table_z,
                 "body_height": np.array([b[2] for b in body]) - top.table_z,
                 "body_volume": np.array([b[1] for b in body])}
        return grasps, terms

    def _with_occluded(self, world: np.ndarray, labels: np.ndarray, camera: np.ndarray, view_h: np.ndarray,
                       table_z: float, bodies: dict | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Seen object points plus samples of the space each hides along its viewing ray, above the table; into
        `bodies`, when given, per cluster (centroid of both, volume of both at 12 mm voxels, top height): the body
        a grasp lifts.

        An object is assumed about as deep as it is wide across the view (capped), so the hidden
        space behind each cluster extends that far.
        """
        side = np.array([-view_h[1], view_h[0], 0.0])
        seen_all, hidden_all = [], []
        for c in np.unique(labels[labels >= 0]):
            seen = world[labels == c]
            lo, hi = np.percentile(seen @ side, [2, 98])
            depth = float(np.clip(hi - lo, 0.02, self.config.occlusion_depth))
            seen = voxel_downsample(seen, 0.006)
            rays = seen - camera
            rays /= np.linalg.norm(rays, axis=1, keepdims=True)
            steps = np.arange(0.01, depth + 1e-9, 0.01)
            hidden = (seen[None, :, :] + steps[:, None, None] * rays[None, :, :]).reshape(-1, 3)
            hidden = hidden[hidden[:, 2] > table_z + 0.004]
            seen_all.append(seen)
            hidden_all.append(hidden)
            if bodies is not None:
                volume = voxel_downsample(np.concatenate([seen, hidden]), 0.012)
                bodies[int(c)] = (volume.mean(axis=0), len(volume) * 0.012 ** 3, float(seen[:, 2].max()))
        return np.concatenate(seen_all), np.concatenate(hidden_all)


@njit(cache=True, nogil=True)
def _judge_frames(centres, frame_centre, X, Y, Z, depth_in, fine, fine_seen, fine_idx, fine_off, coarse, reach_idx,
                  reach_off, table_z, max_width, clearance, extra_opening, table_clearance, gripper):
    """Per candidate frame (its surface point p = centres[frame_centre], frames grouped by centre): (ok, width,
    points in the closing region, the seen ones within 7 cm of p among them, the points' mean depth along z in the
    gripper frame, offset of the hold's centre along x, index into `fine` of the contact, whether the contact finger
    is the one at +x).

    A frame is kept when its closing region holds ≥ 4 seen points within 7 cm of p and ≥ 6 points in all, at
    most the opening less both clearances and at least 8 mm across; no point lies where an open finger would be;
    the grasp plane cuts through the object (it continues on both sides of the fingers); both fingertips clear
    the table; and palm and fingers are free over the whole approach (`coarse` points within reach of p).
    The contact is the seen held point nearest either finger's pad (as Contact-GraspNet's contacts are
    observed points): projected into the image it lands on the part that is held, where the pad's ideal
    position can fall beside a thin object or on its hidden side.
    fine: seen surfaces at 6 mm, then the assumed hidden volume (fine_seen marks the seen);
    fine_idx/fine_off and reach_idx/reach_off: each centre's neighbours in `fine` and `coarse` (CSR);
    gripper: `_GRIPPER` (an argument, not globals: numba's cache would keep stale constants of another module).
    """
    PALM_Z, FINGERTIP_Z, FINGER_HALF_Y, FINGER_THICKNESS, PALM_HALF_X, PALM_HALF_Y, APPROACH_TRAVEL = gripper
    n = len(frame_centre)
    ok = np.zeros(n, np.bool_)
    width = np.zeros(n)
    count_held = np.zeros(n)
    seen_held = np.zeros(n)
    pad_z = np.zeros(n)
    offset = np.zeros(n)
    touched = np.zeros(n, np.int64)
    flip = np.zeros(n, np.bool_)
    half = max_width / 2
    held_r2 = 0.07 * 0.07
    slab = 2.5 * FINGER_HALF_Y  # the grasp plane's neighbourhood: where anything below can happen
    palm_back = PALM_Z - 0.04 - APPROACH_TRAVEL
    largest = int(np.max(np.diff(fine_off))) if len(fine_off) > 1 else 0
    # A direction's slab, split: points between the fingers' side faces (what they enclose, where an open finger
    # may hit) and those beyond them (only whether the object goes on past the fingers on both sides).
    in_k = np.empty(largest, np.int64)
    in_x, in_z = np.empty(largest), np.empty(largest)
    in_held, in_seen = np.empty(largest, np.bool_), np.empty(largest, np.bool_)
    out_x, out_y, out_z = np.empty(largest), np.empty(largest), np.empty(largest)
    largest_reach = int(np.max(np.diff(reach_off))) if len(reach_off) > 1 else 0
    sweep_x, sweep_y, sweep_z = np.empty(largest_reach), np.empty(largest_reach), np.empty(largest_reach)
    sweep_half_y = max(PALM_HALF_Y, FINGER_HALF_Y)
    f_end = 0
    while f_end < n:
        # One centre's frames share its neighbourhood, gathered once, relative to p.
        c = frame_centre[f_end]
        c_start = f_end
        while f_end < n and frame_centre[f_end] == c:
            f_end += 1
        near = fine_idx[fine_off[c]:fine_off[c + 1]]
        rel = fine[near] - centres[c]
        seen = fine_seen[near]
        seen_close = seen & ((rel ** 2).sum(axis=1) <= held_r2)  # seen points that count as held
        reach = coarse[reach_idx[reach_off[c]:reach_off[c + 1]]] - centres[c]
        g_end = c_start
        while g_end < f_end:
            # Frames of one direction (its reaches) share the points' coordinates but for an offset along z.
            g_start = g_end
            g_end += 1
            while (g_end < f_end and X[g_end, 0] == X[g_start, 0] and X[g_end, 1] == X[g_start, 1]
                   and X[g_end, 2] == X[g_start, 2] and Z[g_end, 0] == Z[g_start, 0]
                   and Z[g_end, 1] == Z[g_start, 1] and Z[g_end, 2] == Z[g_start, 2]):
                g_end += 1
            xx, xy, xz = X[g_start, 0], X[g_start, 1], X[g_start, 2]
            yx, yy, yz = Y[g_start, 0], Y[g_start, 1], Y[g_start, 2]
            zx, zy, zz = Z[g_start, 0], Z[g_start, 1], Z[g_start, 2]
            # Every test below reads a point only between a frame's palm and fingertips along z: of the direction's
            # reaches, from the deepest palm to the farthest fingertip (a hair wider: the tests decide).
            z_lo = np.min(depth_in[g_start:g_end]) - (FINGERTIP_Z - PALM_Z) - 1e-9
            z_hi = np.max(depth_in[g_start:g_end]) + 1e-9
            m_sweep = -1  # the reach points the direction's approach may sweep: gathered for its first frame in pass 3
            m_in = m_out = 0
            for k in range(len(near)):
                lz = rel[k, 0] * zx + rel[k, 1] * zy + rel[k, 2] * zz
                if lz < z_lo or lz > z_hi:
                    continue
                ly = rel[k, 0] * yx + rel[k, 1] * yy + rel[k, 2] * yz
                if abs(ly) <= FINGER_HALF_Y:
                    in_k[m_in] = k
                    in_x[m_in] = rel[k, 0] * xx + rel[k, 1] * xy + rel[k, 2] * xz
                    in_z[m_in] = lz
                    in_held[m_in] = seen_close[k]
                    in_seen[m_in] = seen[k]
                    m_in += 1
                elif abs(ly) < slab:
                    out_y[m_out] = ly
                    out_x[m_out] = rel[k, 0] * xx + rel[k, 1] * xy + rel[k, 2] * xz
                    out_z[m_out] = lz
                    m_out += 1
            for f in range(g_start, g_end):
                back = FINGERTIP_Z - depth_in[f]  # the gripper's origin is p − back·z: fingertips reach depth_in past p
                # Pass 1: what the open fingers enclose.
                held = 0
                count = 0
                x_lo, x_hi, sum_z = np.inf, -np.inf, 0.0
                for i in range(m_in):
                    lz = in_z[i] + back
                    if lz < PALM_Z or lz > FINGERTIP_Z:
                        continue
                    lx = in_x[i]
                    if in_held[i] and abs(lx) <= 0.05:
                        held += 1
                    if abs(lx) <= half:
                        count += 1
                        x_lo, x_hi, sum_z = min(x_lo, lx), max(x_hi, lx), sum_z + lz
                span = x_hi - x_lo
                if held < 4 or count < 6 or span + 2 * clearance > max_width or span < 0.008:
                    continue
                mid = (x_lo + x_hi) / 2
                # Both fingertips above the table, the lowest pad corner included.
                tip_z = centres[c, 2] - back * zz + FINGERTIP_Z * zz
                corner_drop = FINGER_HALF_Y * abs(yz) + FINGER_THICKNESS * abs(xz)
                if min(tip_z + (mid - half) * xz, tip_z + (mid + half) * xz) - corner_drop < table_z + table_clearance:
                    continue
                # Pass 2: nothing where an open finger is, the object on both sides of the grasp plane, the contact.
                blocked = False
                beyond_pos = beyond_neg = False
                gap_lo_min, gap_hi_min = np.inf, np.inf
                at_lo, at_hi = -1, -1
                for i in range(m_in):
                    lz = in_z[i] + back
                    if lz < PALM_Z or lz > FINGERTIP_Z:
                        continue
                    lx = in_x[i]
                    from_mid = abs(lx - mid)
                    if from_mid >= half - 0.005 and from_mid <= half + FINGER_THICKNESS:
                        blocked = True
                        break
                    if in_seen[i] and abs(lx) <= half:
                        if lx - x_lo < gap_lo_min:
                            gap_lo_min, at_lo = lx - x_lo, near[in_k[i]]
                        if x_hi - lx < gap_hi_min:
                            gap_hi_min, at_hi = x_hi - lx, near[in_k[i]]
                if blocked:
                    continue
                for i in range(m_out):
                    lz = out_z[i] + back
                    if lz < PALM_Z or lz > FINGERTIP_Z or out_x[i] < x_lo or out_x[i] > x_hi:
                        continue
                    if out_y[i] > 0:
                        beyond_pos = True
                    else:
                        beyond_neg = True
                    if beyond_pos and beyond_neg:
                        break
                if not (beyond_pos and beyond_neg) or at_lo < 0:
                    continue
                # Pass 3: palm and fingers free over the whole approach, not only at the grasp.
                if m_sweep < 0:
                    sweep_lo = palm_back - (FINGERTIP_Z - np.min(depth_in[g_start:g_end])) - 1e-9
                    sweep_hi = PALM_Z - (FINGERTIP_Z - np.max(depth_in[g_start:g_end])) + 1e-9
                    m_sweep = 0
                    for k in range(len(reach)):
                        rz = reach[k, 0] * zx + reach[k, 1] * zy + reach[k, 2] * zz
                        if rz <= sweep_lo or rz >= sweep_hi:
                            continue
                        cy = reach[k, 0] * yx + reach[k, 1] * yy + reach[k, 2] * yz
                        if abs(cy) > sweep_half_y:
                            continue
                        sweep_z[m_sweep] = rz
                        sweep_y[m_sweep] = cy
                        sweep_x[m_sweep] = reach[k, 0] * xx + reach[k, 1] * xy + reach[k, 2] * xz
                        m_sweep += 1
                for k in range(m_sweep):
                    cz = sweep_z[k] + back
                    if cz >= PALM_Z or cz <= palm_back:
                        continue
                    cy = sweep_y[k]
                    from_mid = abs(sweep_x[k] - mid)
                    in_palm = abs(cy) <= PALM_HALF_Y and from_mid <= PALM_HALF_X
                    in_finger_sweep = (cz >= PALM_Z - APPROACH_TRAVEL and abs(cy) <= FINGER_HALF_Y
                                       and from_mid >= half and from_mid <= half + FINGER_THICKNESS)
                    if in_palm or in_finger_sweep:
                        blocked = True
                        break
                if blocked:
                    continue
                ok[f] = True
                width[f] = span + extra_opening
                offset[f] = mid
                flip[f] = gap_hi_min < gap_lo_min
                touched[f] = at_hi if flip[f] else at_lo
                count_held[f] = count
                seen_held[f] = held
                pad_z[f] = sum_z / count
    return ok, width, count_held, seen_held, pad_z, offset, touched, flip
