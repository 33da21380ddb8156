"""Tabletop geometry shared by the segmenter and the proposer: gravity, support plane, object clusters.

All functions are pure: arrays in (camera frame, metres), arrays out.

Frames as robots see them: the largest plane is not always the table (a floor, a wall or a robot's base may
be larger), and the table need not fill the frame. `lift_tabletop` takes as the support the horizontal
plane that compact objects stand on (with `T_world_cam`: the peaks of the height histogram; without: the
planes RANSAC finds in turn whose normal a camera above a table can see), preferring a higher one that holds
a fair share of them (a robot's base or the floor lies below the table; what stands under a table, its
legs, stands on no lower plane; a wall's foot is no object). Every point beyond the support's edge (its
convex outline grown by SUPPORT_EDGE_MARGIN), on another large plane (a wall, a cabinet side) or on
something standing mostly beyond the edge is background: NaN height, so `cluster_objects` never takes it,
whoever calls it. Flying pixels (depths floating between two surfaces at a depth edge, as RealSense-class
sensors return them) are dropped first, in frames whose edges have them; large frames are lifted at a pixel
stride that keeps the work near POINT_BUDGET pixels (`Tabletop.stride`; `pixel_mask` paints full-size
masks from such points).
"""
from __future__ import annotations

import threading
import weakref
from collections import OrderedDict
from concurrent.futures import Future
from dataclasses import dataclass, replace

import numpy as np

from .camera import Intrinsics, backproject, transform_points
from .errors import NoSupportPlane


POINT_BUDGET = 640 * 480  # pixels lifted per frame at stride 1: larger frames take a larger stride
FLYING_MIN_GAP = 0.03  # m: depth edges this deep have flying pixels worth removing (they bridge objects)
FLYING_MIN_SHARE = 0.15  # a flying pixel lies at least this share of the edge's depth from either side
FLYING_GAP_RATIO = 3.0  # the edge's depth, over what the surfaces beside it span at their own slope
FLYING_NOISE = 0.004  # depth noise per metre of range the slopes are floored at (RealSense-class: ~2 mm at 1 m)
FLYING_FRAME_SHARE = 0.08  # flying pixels are removed from frames where they line this share of the depth edges
SUPPORT_INLIER = 0.01  # m: points this close to a candidate plane are that plane
SUPPORT_CELL = 0.02  # m: grid cell of a plane's extent in its own xy
SUPPORT_EDGE_MARGIN = 0.05  # m: the support's extent grows by this before points count as beyond its edge
SUPPORT_MIN_SHARE = 0.02  # a candidate support holds at least this share of the points …
SUPPORT_MIN_AREA = 0.04  # m² … and is a connected patch this large (larger than an object's top)
SUPPORT_PIECE_SHARE = 0.1  # pieces of a support this share of its largest one are the same support
SUPPORTED_MAX_HEIGHT = 0.4  # m: objects standing on a candidate support are below this …
SUPPORTED_MAX_EXTENT = 0.45  # m: … and this wide (a wall's foot, a table's legs, a counter are not) …
SUPPORTED_FLAT_HEIGHT = 0.06  # m: … unless lying this low, long and flat (a racket, a broom), up to …
SUPPORTED_FLAT_EXTENT = 1.6  # m
SUPPORT_ROOF_AREA = 0.1  # m²: a support this large roofs what lies in its outline, on it or under it
SUPPORT_PREFER_HIGHER = 0.2  # a higher support wins when it holds this share of the best one's objects
# A support holding fewer points than this holds nothing: a robot's base standing on the floor beside a table with
# only flat things on it (a fork lying down) made the floor the support, and the table top one huge object
SUPPORT_MIN_HELD = 50
PARALLEL_COS = np.cos(np.radians(15))  # planes whose normals are this close are parallel (a table and the floor)
LARGE_PLANE_AREA = 0.15  # m²: a connected plane this large, and …
LARGE_PLANE_EXTENT = 0.5  # m: … this long, above the support, is background (a wall), not an object's face
LARGE_PLANE_INLIER = 0.015  # m
LARGE_PLANE_CLEAR = 0.02  # m: planes are sought this far above the support
MAX_OBJECT_EXTENT = 0.8  # m: a cluster wider than this (footprint diagonal) is background, not an object


@dataclass
class Tabletop:
    """Pixels of a frame lifted into a gravity-aligned frame, with the support plane at height 0.

    Arrays are per kept pixel (valid depth within range, on the stride's grid, not a flying pixel).
    """
    T_world_cam: np.ndarray  # (4,4) camera → world with z up and the table at z = table_z
    table_z: float
    pixels: np.ndarray  # (N,2) int (u, v) of every pixel kept
    points_cam: np.ndarray  # (N,3) camera frame, metres
    points_world: np.ndarray  # (N,3) world frame, metres
    height: np.ndarray  # (N,) above the support, metres; NaN on background (beyond the support's edge, a wall)
    estimated_gravity: bool
    background: np.ndarray | None = None  # (N,) bool: can be no object (the NaN heights)
    stride: int = 1  # pixel step of the grid the points were taken on (a point stands for stride × stride pixels)
    extent: np.ndarray | None = None  # (K,2) world xy, metres: the support's outline (convex, before the margin)

    def coarser(self, factor: int) -> tuple["Tabletop", np.ndarray]:
        """The same analysis on a grid `factor` times coarser (the points whose pixels lie on it), and which
        points those are (indices into this one's arrays)."""
        keep = np.nonzero((self.pixels % (self.stride * factor) == 0).all(axis=1))[0]
        background = None if self.background is None else self.background[keep]
        return replace(self, pixels=self.pixels[keep], points_cam=self.points_cam[keep],
                       points_world=self.points_world[keep], height=self.height[keep], background=background,
                       stride=self.stride * factor), keep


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
    """RANSAC plane: (unit normal (3,), d, inlier mask) with n·p + d = 0. Every hypothesis from 3 points drawn with
    `seed`, scored at once; the best one's inliers refitted by least squares. The same points give the same plane
    on every run (open3d's segment_plane, seeded, did not: 6 of 40 frames lifted without a pose differed)."""
    points = np.asarray(points, np.float64)
    if len(points) < 50:
        raise NoSupportPlane("too few valid depth points to find the support plane")
    rng = np.random.default_rng(seed)
    a, b, c = (points[rng.integers(0, len(points), iterations)] for _ in range(3))
    normals = np.cross(b - a, c - a)
    length = np.linalg.norm(normals, axis=1)
    proper = length > 1e-12  # three distinct, non-collinear points
    if not proper.any():
        raise NoSupportPlane("the depth points span no plane")
    normals = normals[proper] / length[proper, None]
    offsets = -np.einsum("ij,ij->i", normals, a[proper])
    inliers = np.abs(points @ normals.T + offsets) < distance  # (N, hypotheses)
    best = inliers[:, int(inliers.sum(axis=0).argmax())]
    support = points[best]
    centre = support.mean(axis=0)
    n = np.linalg.svd(support - centre, full_matrices=False)[2][2]
    d = float(-n @ centre)
    return n, d, np.abs(points @ n + d) < distance


def frame_stride(height: int, width: int, stride: int = 1) -> int:
    """The pixel step for a frame: `stride` at 640×480-class frames, scaled up so that about POINT_BUDGET
    pixels are lifted (1280×720: 2× the step)."""
    return max(1, int(stride)) * max(1, int(round(np.sqrt(height * width / POINT_BUDGET))))


def depth_edges(depth: np.ndarray, step: int = 1) -> np.ndarray:
    """(H', W') bool on the grid depth[::step, ::step]: valid pixels whose 5×5 neighbourhood spans a depth
    edge of at least FLYING_MIN_GAP."""
    import cv2
    ok = np.isfinite(depth) & (depth > 0)
    z = np.where(ok, depth, 0.0).astype(np.float32)
    kernel = np.ones((5, 5), np.uint8)
    far = cv2.dilate(z, kernel)
    near = cv2.erode(np.where(ok, z, np.float32(1e4)), kernel)
    return ((far - near >= FLYING_MIN_GAP) & ok)[::step, ::step]


def flying_pixels(depth: np.ndarray, step: int = 1, edges: np.ndarray | None = None) -> np.ndarray:
    """(H', W') bool on the grid depth[::step, ::step]: flying pixels, which float between a nearer and a
    farther surface at a depth edge (stereo or time-of-flight windows straddling the edge).

    Along each of four directions (at full resolution), a pixel, or a run of two adjacent pixels it belongs
    to (in either order: veils are not monotonic), is flying when the pixels on either side of the run are
    at least FLYING_MIN_GAP apart in depth, the run lies inside that gap by FLYING_MIN_SHARE of it from
    either side, and the gap is FLYING_GAP_RATIO times what the surfaces on either side would span over the
    run at their own slope (two pixels out; at least the sensor's noise): two surfaces, not one steep one.
    The near and far sides of an edge are kept, so are the rim of a surface curving away (a little step
    and then the edge) and a surface seen nearly edge-on (it keeps stepping). Only pixels near a depth edge
    (`edges`, from `depth_edges`) are tested."""
    H, W = depth.shape
    if edges is None:
        edges = depth_edges(depth, step)
    out = np.zeros(edges.shape, bool)
    gv, gu = np.nonzero(edges)
    if len(gv) == 0:
        return out
    z = np.where(np.isfinite(depth) & (depth > 0), depth, np.nan).astype(np.float32)
    r = 4
    pad = np.pad(z, r, constant_values=np.nan)
    rows, cols = gv * step + r, gu * step + r

    def at(k: int, dy: int, dx: int) -> np.ndarray:
        return pad[rows + k * dy, cols + k * dx]

    z0 = at(0, 0, 0)
    noise = FLYING_NOISE * np.fmax(z0, 0.3)
    flag = np.zeros(len(z0), bool)

    def inside(lo, hi, b, b2, a, a2, length):
        """Runs of `length` pixels with depths in [lo, hi] between b (before) and a (after); b2, a2: two
        pixels further out on each side."""
        gap = a - b
        s = FLYING_MIN_SHARE * np.abs(gap)
        forward = (lo - b >= s) & (a - hi >= s)  # b nearer, a farther
        backward = (b - hi >= s) & (lo - a >= s)  # b farther, a nearer
        slope = np.fmax(np.nan_to_num(np.fmax(np.abs(b - b2), np.abs(a2 - a)) / 2, nan=0.0), noise)
        apart = (np.abs(gap) >= FLYING_MIN_GAP) & (np.abs(gap) >= FLYING_GAP_RATIO * (length + 1) * slope)
        return apart & (forward | backward)
    with np.errstate(invalid="ignore"):
        for dy, dx in ((0, 1), (1, 0), (1, 1), (1, -1)):
            m = {k: at(-k, dy, dx) for k in range(1, 5)}
            p = {k: at(k, dy, dx) for k in range(1, 5)}
            flag |= inside(z0, z0, m[1], m[3], p[1], p[3], 1)
            flag |= inside(np.minimum(m[1], z0), np.maximum(m[1], z0), m[2], m[4], p[1], p[3], 2)  # run (p − e, p)
            flag |= inside(np.minimum(z0, p[1]), np.maximum(z0, p[1]), m[1], m[3], p[2], p[4], 2)  # run (p, p + e)
    out[gv[flag], gu[flag]] = True
    return out


def _cells(xy: np.ndarray, origin: np.ndarray, cell: float) -> tuple[np.ndarray, np.ndarray]:
    """Cell indices (ix, iy) of xy points (N,2) on a grid starting at `origin`. Column by column: numpy's
    arithmetic on an (N,2) array runs a two-element inner loop per row, 10–20× slower."""
    return (np.floor((xy[:, 0] - origin[0]) / cell).astype(np.int64),
            np.floor((xy[:, 1] - origin[1]) / cell).astype(np.int64))


def grid_cells(xy: np.ndarray, cell: float) -> tuple[np.ndarray, np.ndarray, tuple[int, int]]:
    """Cell indices (N,2) int (ix, iy) of xy points, the grid origin, and its shape (ny, nx)."""
    origin = np.array([xy[:, 0].min(), xy[:, 1].min()]) - 2 * cell
    ix, iy = _cells(xy, origin, cell)
    shape = (int(iy.max()) + 3, int(ix.max()) + 3)
    return np.column_stack([ix, iy]), origin, shape


def _support_region(xy: np.ndarray, on_plane: np.ndarray, cell: float = SUPPORT_CELL, margin: float = 0.0,
                    xy_eval: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, float] | None:
    """Where a plane extends, in its own xy: the convex outline of its larger connected patches (objects
    standing on it leave holes and notches and may cut it in pieces; the outline closes them), grown by
    `margin`. xy (N,2), on_plane (N,) bool: the points it is found from.
    → (inside the grown outline, inside the outline itself: (N,) bool for xy, or (M,) for `xy_eval` (M,2)
    when given; the outline (K,2) in xy; the patches' area, m²), or None."""
    import cv2
    if on_plane.sum() < 10:
        return None
    idx, origin, shape = grid_cells(xy, cell)
    occ = np.zeros(shape, np.uint8)
    occ[idx[on_plane, 1], idx[on_plane, 0]] = 1
    occ = cv2.morphologyEx(occ, cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8))
    # Thin lines are where another surface crosses the plane's height (a wall's foot), not the plane.
    occ = cv2.morphologyEx(occ, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
    n, lab, stats, _ = cv2.connectedComponentsWithStats(occ, connectivity=8)
    if n <= 1:
        return None
    area = stats[:, cv2.CC_STAT_AREA].copy()
    area[0] = 0
    # Objects standing on a table can cut it in pieces (their footprints and the table they hide): the
    # larger pieces are all the table.
    keep = area >= max(SUPPORT_PIECE_SHARE * area.max(), 4)
    ys, xs = np.nonzero(keep[lab])
    hull = cv2.convexHull(np.stack([xs, ys], axis=1).astype(np.int32))
    core = np.zeros(shape, np.uint8)
    cv2.fillConvexPoly(core, hull, 1)
    r = int(np.ceil(margin / cell))
    grown = cv2.dilate(core, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))) if r > 0 else core
    outline = (hull.reshape(-1, 2) + 0.5) * cell + origin
    ix, iy = _cells(xy_eval, origin, cell) if xy_eval is not None else (idx[:, 0], idx[:, 1])
    ok = np.nonzero((ix >= 0) & (ix < shape[1]) & (iy >= 0) & (iy < shape[0]))[0]
    core = cv2.erode(core, np.ones((3, 3), np.uint8))  # the outline's cells reach up to a cell beyond the edge
    # One look-up for both: bit 0 inside the grown outline, bit 1 within the outline itself.
    code = ((grown > 0) | ((core > 0) << 1)).astype(np.uint8)
    found = np.zeros(len(ix), np.uint8)
    found[ok] = code[iy[ok], ix[ok]]
    return (found & 1) > 0, (found & 2) > 0, outline, float(area[keep].sum()) * cell * cell


def _supported(xy: np.ndarray, h: np.ndarray, over: np.ndarray) -> float:
    """How much a candidate support holds up: the points of compact clusters standing `over` it (its
    outline, less what a higher support roofs), below SUPPORTED_MAX_HEIGHT, at most SUPPORTED_MAX_EXTENT
    wide (longer when lying flat: a tennis racket seen from above), not cut off by that height (no table leg) and
    no tall panel (a wall's foot). xy, h: points in the candidate's
    frame (height above it)."""
    import cv2
    above = over & (h > 1.2 * SUPPORT_INLIER) & (h < SUPPORTED_MAX_HEIGHT)
    if above.sum() < 10:
        return 0.0
    idx, _, shape = grid_cells(xy[above], SUPPORT_CELL)
    occ = np.zeros(shape, np.uint8)
    occ[idx[:, 1], idx[:, 0]] = 1
    n, lab, stats, _ = cv2.connectedComponentsWithStats(occ, connectivity=8)
    comp = lab[idx[:, 1], idx[:, 0]]
    count = np.bincount(comp, minlength=n)
    top = np.zeros(n)
    np.maximum.at(top, comp, h[above])
    wide = np.maximum(stats[:, cv2.CC_STAT_WIDTH], stats[:, cv2.CC_STAT_HEIGHT]) * SUPPORT_CELL
    # A tall thing whose footprint is a long thin line is a panel (the foot of a wall), not an object.
    thickness = stats[:, cv2.CC_STAT_AREA] * SUPPORT_CELL ** 2 / np.maximum(wide, SUPPORT_CELL)
    panel = (wide >= 0.2) & (thickness <= 0.05) & (top >= 0.1)
    lying = (top <= SUPPORTED_FLAT_HEIGHT) & (wide <= SUPPORTED_FLAT_EXTENT)
    compact = ((wide <= SUPPORTED_MAX_EXTENT) | lying) & (top < SUPPORTED_MAX_HEIGHT - 0.03) & (count >= 3) & ~panel
    compact[0] = False  # background label of the grid
    return float(count[compact].sum())


def _score_supports(candidates: list[dict]) -> None:
    """Sets each candidate's "score" (`_supported`) from its "xy" and "h" (the same scoring points in its own
    frame); 0 for a patch smaller than SUPPORT_MIN_AREA (an object's top). What lies in the outline of a higher,
    parallel support of at least SUPPORT_ROOF_AREA, on it or under it (a table's legs on the floor; the table's
    top and front 5 cm above a robot's base), stands on no lower one; nor does what lies on a large plane (a
    wall's foot). "tilted": a plane (without a pose) lying across two large parallel ones, which scores 0."""
    for c in candidates:
        c["region"] = _support_region(c["xy"], np.abs(c["h"]) < SUPPORT_INLIER)
    # Without a pose, two large parallel planes (a table and the floor below it) show which way is up: a plane
    # across them (through a stripe of the table, a roller's top and a robot's base) is no support.
    large = [c for c in candidates if "n" in c and c["region"] is not None and c["region"][3] >= SUPPORT_ROOF_AREA]
    level = next((a["n"] for a in large for b in large if a is not b and a["n"] @ b["n"] >= PARALLEL_COS), None)
    for c in candidates:
        region = c["region"]
        c["tilted"] = level is not None and bool(c["n"] @ level < PARALLEL_COS)
        if region is None or region[3] < SUPPORT_MIN_AREA or c["tilted"]:
            c["score"] = 0.0
            continue
        over = region[0].copy()
        for o in candidates:
            roof = o["region"]
            if (o is c or roof is None or roof[3] < SUPPORT_ROOF_AREA or o["higher"] <= c["higher"]
                    or ("n" in c and c["n"] @ o["n"] < PARALLEL_COS)):
                continue
            over &= ~(roof[0] & (o["h"] < SUPPORT_INLIER))
        clear = over & (c["h"] > 1.2 * SUPPORT_INLIER)
        band = clear & (c["h"] < SUPPORTED_MAX_HEIGHT)
        # a wall's foot: planes sought among all that rises above the candidate, a wall's upper part too
        over &= ~_large_planes(np.column_stack([c["xy"], c["h"]]), c["h"], clear, foot=band)
        c["score"] = _supported(c["xy"], c["h"], over)


def _choose(candidates: list[dict]) -> dict:
    """The support under the objects: the candidate holding most ("score"), unless a higher one ("higher")
    comparable with it ("comparable": parallel) holds at least SUPPORT_PREFER_HIGHER of that (a robot's
    base or the floor with a few things on it lies below the table). When none holds anything that stands clear
    of it (only flat things: a fork lying down), or the best only a few points (under SUPPORT_MIN_HELD: a robot's
    base on the floor), the highest of the large patches: a table seen above the floor."""
    best = max(candidates, key=lambda c: c["score"])
    if best["score"] < SUPPORT_MIN_HELD:
        large = [c for c in candidates if c.get("region") is not None and c["region"][3] >= SUPPORT_MIN_AREA
                 and c.get("comparable", True)]
        return max(large, key=lambda c: c["higher"]) if large else candidates[0]
    floor = max(3.0, SUPPORT_PREFER_HIGHER * best["score"])
    eligible = [c for c in candidates if c is best or (c["score"] >= floor and c.get("comparable", True))]
    return max(eligible, key=lambda c: c["higher"])


def _plausible_table_normal(n: np.ndarray) -> bool:
    """A horizontal surface a camera above it sees (camera frame, n towards the camera): nearly along the
    view from above (any roll), or up in the image (−y) with a roll under ~35° and not seen edge-on."""
    return bool(-n[2] >= 0.8 or (n[1] <= 0.3 and abs(n[0]) <= 0.6 and -n[2] >= 0.15))


def _large_planes(world: np.ndarray, height: np.ndarray, candidate: np.ndarray, max_planes: int = 3,
                  foot: np.ndarray | None = None) -> np.ndarray:
    """(N,) bool: candidate points on a large connected plane (a wall, a cabinet side, a shelf): at least
    LARGE_PLANE_AREA and LARGE_PLANE_EXTENT long, larger than any object's face. Planes are sought among
    points clear of the support's noise (above LARGE_PLANE_CLEAR); one parallel to the support within
    LARGE_PLANE_CLEAR of it is the support's own noise, not a plane of its own.
    foot: (N,) bool, within `candidate`: these points are out too wherever they lie on an upright plane that is
    large somewhere (the foot of a wall seen in pieces under a table and between its legs, the wall itself seen
    whole above it)."""
    import cv2
    out = np.zeros(len(world), bool)
    feet = np.zeros(len(world), bool)
    idx = np.nonzero(candidate)[0]
    clear = idx[height[idx] > LARGE_PLANE_CLEAR]
    if len(clear) < 200:
        return out
    rng = np.random.default_rng(1)
    pool = clear[rng.choice(len(clear), min(len(clear), 6000), replace=False)]
    for k in range(max_planes):
        if len(pool) < 200:
            break
        n, d, inl = fit_plane(world[pool], distance=0.01, iterations=150, seed=k)
        if inl.sum() < 100:
            break
        scale = np.linalg.norm(n)
        n, d = n / scale, d / scale
        if abs(n[2]) > 0.9 and np.median(height[pool[inl]]) < 2 * LARGE_PLANE_CLEAR:
            pool = pool[~inl]
            continue
        near = idx[np.abs(world[idx] @ n + d) < LARGE_PLANE_INLIER]
        a = np.cross(n, [0.0, 0.0, 1.0] if abs(n[2]) < 0.9 else [1.0, 0.0, 0.0])
        a /= np.linalg.norm(a)
        b = np.cross(n, a)
        uv = np.stack([world[near] @ a, world[near] @ b], axis=1)
        cell_idx, _, shape = grid_cells(uv, SUPPORT_CELL)
        occ = np.zeros(shape, np.uint8)
        occ[cell_idx[:, 1], cell_idx[:, 0]] = 1
        occ = cv2.morphologyEx(occ, cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8))
        m, lab, stats, _ = cv2.connectedComponentsWithStats(occ, connectivity=8)
        comp = lab[cell_idx[:, 1], cell_idx[:, 0]]
        area = stats[:, cv2.CC_STAT_AREA] * SUPPORT_CELL ** 2
        long = np.maximum(stats[:, cv2.CC_STAT_WIDTH], stats[:, cv2.CC_STAT_HEIGHT]) * SUPPORT_CELL
        large = (area >= LARGE_PLANE_AREA) & (long >= LARGE_PLANE_EXTENT)
        large[0] = False
        if not large.any():
            break  # RANSAC takes the largest plane first: the rest are smaller still
        out[near[large[comp]]] = True
        if foot is not None and abs(n[2]) < 0.5:
            feet[near[foot[near]]] = True
        pool = pool[~out[pool] & ~inl]
    return out | feet


def _beyond_edge(xy: np.ndarray, height: np.ndarray, above: np.ndarray, within: np.ndarray) -> np.ndarray:
    """(N,) bool: points above the support, in its grown margin, that belong to something standing mostly
    beyond its edge (the strip of a wall just behind the table, seen from above): connected pieces (2D grid
    of SUPPORT_CELL) of `above` points clear of the support's noise of which less than half lie `within`
    the support's outline; and the points in the margin still in that noise."""
    import cv2
    out = above & ~within & ~(height > LARGE_PLANE_CLEAR / 2)
    idx = np.nonzero(above & (height > LARGE_PLANE_CLEAR / 2))[0]
    if len(idx) == 0 or within[idx].all():
        return out
    cells, _, shape = grid_cells(xy[idx], SUPPORT_CELL)
    occ = np.zeros(shape, np.uint8)
    occ[cells[:, 1], cells[:, 0]] = 1
    n, lab = cv2.connectedComponents(occ, connectivity=8)
    comp = lab[cells[:, 1], cells[:, 0]]
    share = np.bincount(comp, weights=within[idx], minlength=n) / np.maximum(np.bincount(comp, minlength=n), 1)
    out[idx[share[comp] < 0.5]] = True
    return out


def _candidates_with_pose(world_sample: np.ndarray, camera_z: float) -> list[dict]:
    """Heights of horizontal surfaces: the histogram's mode first (the dominant surface), then its other peaks."""
    z = world_sample[:, 2]
    edges = np.arange(z.min(), z.max() + 0.01, 0.005)
    hist, edges = np.histogram(z, bins=edges)
    k_mode = int(hist.argmax())
    peaks = [k for k in range(len(hist)) if hist[k] >= max(30, SUPPORT_MIN_SHARE * len(z))
             and hist[k] == hist[max(0, k - 3):k + 4].max() and k != k_mode]
    out = []
    for k in [k_mode] + sorted(peaks, key=lambda k: -hist[k]):
        near = np.abs(z - (edges[k] + 0.0025)) < 0.01
        table_z = float(np.median(z[near]))
        if any(abs(table_z - c["table_z"]) < 0.02 for c in out) or (out and table_z > camera_z - 0.1):
            continue
        out.append({"table_z": table_z})
    return out


def _candidates_without_pose(sample: np.ndarray, max_planes: int = 5) -> list[dict]:
    """Planes (n towards the camera, d = the camera's height above it) found by RANSAC in turn, each on the
    points the earlier ones left; those a camera above a table could see as its top."""
    planes, rest = [], sample
    for k in range(max_planes):
        if len(rest) < max(50, SUPPORT_MIN_SHARE * len(sample)):
            break
        n, d, inl = fit_plane(rest, seed=k)
        if inl.sum() < max(30, SUPPORT_MIN_SHARE * len(sample)):
            break
        scale = np.linalg.norm(n)
        n, d = n / scale, d / scale
        if d < 0:  # orient the normal towards the camera: the camera (the origin) is d above the plane
            n, d = -n, -d
        if d > 0.05 and not any(abs(n @ p["n"]) > 0.996 and abs(d - p["d"]) < 0.02 for p in planes):
            planes.append({"n": n, "d": d, "plausible": _plausible_table_normal(n)})
        rest = rest[~inl]
    if not planes:
        raise NoSupportPlane("no plane in the depth points to take as the support")
    plausible = [p for p in planes if p["plausible"]]
    return plausible or planes


def lift_tabletop(depth: np.ndarray, intr: Intrinsics, T_world_cam: np.ndarray | None = None,
                  stride: int = 1, max_range: float = 2.0) -> Tabletop:
    """Find the support plane (in the gravity frame when `T_world_cam` is given) and heights above it.

    depth: (H,W) metres, 0/NaN/inf = no reading. `stride` is the pixel step at 640×480-class frames; larger
    frames take a proportionally larger one (`frame_stride`). Points beyond the support's edge (grown by
    SUPPORT_EDGE_MARGIN) or on another large plane are background: NaN height, in `background`."""
    H, W = depth.shape
    step = frame_stride(H, W, stride)
    valid = np.zeros(depth.shape, bool)
    valid[::step, ::step] = True
    with np.errstate(invalid="ignore"):
        valid &= depth < max_range
    edges = depth_edges(depth, step)
    flying = flying_pixels(depth, step, edges)
    # Rendered depth, or a driver that filters flying pixels, leaves clean edges: what the test finds there is
    # the rim of a surface curving away (a spout's base behind a kettle's side), which is kept.
    if flying.sum() >= FLYING_FRAME_SHARE * max(1, int(edges.sum())):
        valid[::step, ::step] &= ~flying
    pts, pix = backproject(depth, intr, valid)
    if len(pts) < 50:
        raise NoSupportPlane("too few valid depth points to find the support plane")
    rng = np.random.default_rng(0)
    pick = rng.choice(len(pts), min(len(pts), 8000), replace=False)
    sample = pts[pick]
    every = max(1, len(pts) // 40000)  # a denser subset to score supports by: the objects' share is small
    scoring = pts[::every]
    if T_world_cam is not None:
        T = np.asarray(T_world_cam, float)
        world = transform_points(T, pts)
        candidates = _candidates_with_pose(world[pick], float(T[2, 3]))
        if len(candidates) > 1:
            scoring_w = world[::every]
            for c in candidates:
                c["xy"], c["h"], c["higher"] = scoring_w[:, :2], scoring_w[:, 2] - c["table_z"], c["table_z"]
            _score_supports(candidates)
            choice = _choose(candidates)
        else:
            choice = candidates[0]
        table_z = choice["table_z"]
        height = world[:, 2] - table_z
        estimated = False
    else:
        candidates = _candidates_without_pose(sample)
        if len(candidates) > 1:
            for c in candidates:
                w = transform_points(_frame_from_normal(c["n"], c["d"]), scoring)
                c["xy"], c["h"] = w[:, :2], w[:, 2]
                c["higher"] = -c["d"]  # parallel planes: the one nearer the camera is higher
            _score_supports(candidates)
            candidates = [c for c in candidates if not c["tilted"]]  # two level ones remain where any is tilted
            best = max(candidates, key=lambda c: c["score"])
            for c in candidates:  # only planes parallel to the best one compare by height
                c["comparable"] = bool(c["n"] @ best["n"] > PARALLEL_COS)
            choice = _choose(candidates)
        else:
            choice = candidates[0]
        T = _frame_from_normal(choice["n"], choice["d"])
        world = transform_points(T, pts)
        table_z = 0.0
        height = world[:, 2].copy()
        estimated = True
    fit = world[::every]
    region = _support_region(fit[:, :2], np.abs(fit[:, 2] - table_z) < SUPPORT_INLIER, margin=SUPPORT_EDGE_MARGIN,
                             xy_eval=world[:, :2])
    background = np.zeros(len(pts), bool)
    outline = None
    if region is not None:
        inside, within, outline, _ = region
        background = ~inside
        above = inside & (height > FLAT_MIN_HEIGHT) & (height < 0.5)
        background |= _large_planes(world, height, above)
        background |= _beyond_edge(world[:, :2], height, above & ~background, within)
    height[background] = np.nan
    return Tabletop(T, table_z, pix, pts, world, height, estimated, background, step, outline)


CLUSTER_MIN_HEIGHT = 0.008  # clustering starts this far above the support plane (clear of its depth noise)
FLAT_MIN_HEIGHT = 0.003  # flat objects (scissors lying down) start here, at least 5σ of the plane's noise


def flat_floor(height: np.ndarray) -> float:
    """Height above which a point is surely not the table: 5σ of the support plane's depth noise
    (robust σ from the points near the plane), and at least FLAT_MIN_HEIGHT. NaN heights are ignored."""
    near_table = np.abs(height) < CLUSTER_MIN_HEIGHT
    noise = 1.4826 * float(np.median(np.abs(height[near_table]))) if near_table.any() else 0.001
    return max(FLAT_MIN_HEIGHT, 5 * noise)


def voxel_groups(points: np.ndarray, voxel: float) -> tuple[np.ndarray, np.ndarray]:
    """Points (N,3) binned on a grid of `voxel` metres: (index of each occupied voxel's first point, the voxel of
    each point), voxels ordered by their (x, y, z) cell. One integer key per cell: a row-wise unique's result at a
    fraction of its cost."""
    if len(points) == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    keys = np.floor(points / voxel).astype(np.int64)
    keys -= keys.min(axis=0)
    dims = keys.max(axis=0) + 1
    flat = (keys[:, 0] * dims[1] + keys[:, 1]) * dims[2] + keys[:, 2]
    _, first, inverse = np.unique(flat, return_index=True, return_inverse=True)
    return first, inverse.ravel()


def voxel_downsample(points: np.ndarray, voxel: float) -> np.ndarray:
    """One point per occupied voxel, the first of it in input order: observed positions stay exact (a thin handle
    is not moved to a voxel centre)."""
    return points[np.sort(voxel_groups(points, voxel)[0])]


def cluster_objects(points_world: np.ndarray, height: np.ndarray, min_height: float = CLUSTER_MIN_HEIGHT,
                    max_height: float = 0.5, voxel: float = 0.006, eps: float = 0.014, min_points: int = 8,
                    candidate: np.ndarray | None = None, max_extent: float = MAX_OBJECT_EXTENT) -> np.ndarray:
    """Label (N,) per point: −1 for table/background, else an object cluster id (0 = largest).

    Points with a NaN height (a Tabletop's background) and, when given, outside `candidate` (N,) bool are
    never clustered; a cluster whose footprint diagonal exceeds `max_extent` is background too."""
    import open3d as o3d
    labels = np.full(len(points_world), -1, np.int64)
    with np.errstate(invalid="ignore"):
        keep = (height > min_height) & (height < max_height)
    if candidate is not None:
        keep &= candidate
    above = np.nonzero(keep)[0]
    if len(above) < min_points:
        return labels
    first, inverse = voxel_groups(points_world[above], voxel)
    centres = np.zeros((len(first), 3))
    np.add.at(centres, inverse, points_world[above])
    centres /= np.bincount(inverse, minlength=len(first))[:, None]
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(centres))
    vox_labels = np.asarray(pcd.cluster_dbscan(eps=eps, min_points=min_points, print_progress=False))
    point_labels = vox_labels[inverse]
    ok = point_labels >= 0
    if not ok.any():
        return labels
    ids, inv, counts = np.unique(point_labels[ok], return_inverse=True, return_counts=True)
    pts = points_world[above[ok]]
    lo = np.full((len(ids), 3), np.inf)
    hi = np.full((len(ids), 3), -np.inf)
    np.minimum.at(lo, inv, pts)
    np.maximum.at(hi, inv, pts)
    too_wide = np.hypot(hi[:, 0] - lo[:, 0], hi[:, 1] - lo[:, 1]) > max_extent
    # Renumber by size so that 0 is the largest cluster.
    order = [i for i in np.argsort(-counts) if not too_wide[i]]
    rank = np.full(len(ids), -1, np.int64)
    rank[order] = np.arange(len(order))
    labels[above[ok]] = rank[inv.ravel()]
    return labels


MEMO_FRAMES = 2  # frames whose analyses are kept (~15 MB each at 640×480): the requests in flight


class _FrameMemo:
    """Tabletop analyses of the last MEMO_FRAMES depth arrays, keyed by the array object itself (not its bytes):
    stages that share a process are handed the same array and compute its analysis once; a second caller that
    comes while the first computes waits for that result. An entry goes when its array is freed or is pushed
    out. Arrays handed to the stages are never written to, so the object stands for its contents."""

    def __init__(self, size: int = MEMO_FRAMES):
        self.size = size
        self.lock = threading.Lock()
        self.entries: OrderedDict[int, tuple] = OrderedDict()  # id(depth) → (weakref, intrinsics, pose, Future)

    def get(self, depth: np.ndarray, intr: Intrinsics, T_world_cam: np.ndarray | None, compute):
        pose = None if T_world_cam is None else np.asarray(T_world_cam, float).copy()
        with self.lock:
            entry = self.entries.get(id(depth))
            if (entry is not None and entry[0]() is depth and entry[1] == intr
                    and (pose is None if entry[2] is None else pose is not None and np.array_equal(entry[2], pose))):
                future, owner = entry[3], False
            else:
                future, owner = Future(), True
                key = id(depth)
                self.entries[key] = (weakref.ref(depth, lambda _, key=key: self._drop(key)), intr, pose, future)
                while len(self.entries) > self.size:
                    self.entries.popitem(last=False)
        if owner:
            try:
                future.set_result(compute())
            except BaseException as exc:  # the waiters get the same error (NoSupportPlane: bad depth)
                future.set_exception(exc)
        return future.result()

    def _drop(self, key: int) -> None:
        with self.lock:
            entry = self.entries.get(key)
            if entry is not None and entry[0]() is None:
                del self.entries[key]


_MEMO = _FrameMemo()


def shared_tabletop(depth: np.ndarray, intr: Intrinsics, T_world_cam: np.ndarray | None = None) -> Tabletop:
    """`lift_tabletop` at stride 1, computed once per depth array in a process: the segmenter and the proposer share
    it when they run in one (the proposer takes `coarser(2)` of it and clusters those points itself, as it did on
    its own stride-2 lift); with `host_share` set up, so do the stage processes of one host. The result is shared:
    its arrays are read-only."""
    from .host_share import host_tabletops
    host = host_tabletops()

    def lift():
        return lift_tabletop(depth, intr, T_world_cam)

    def compute():
        top = lift() if host is None else host.get(depth, intr, T_world_cam, lift)
        for a in (top.pixels, top.points_cam, top.points_world, top.height, top.background):
            if a is not None:
                a.flags.writeable = False  # shared between stages: a write would change the other's input
        return top
    return _MEMO.get(depth, intr, T_world_cam, compute)


def pixel_mask(shape: tuple[int, int], pixels: np.ndarray, stride: int = 1) -> np.ndarray:
    """(H,W) bool image of points' pixels (N,2) (u, v), each standing for the stride × stride block of pixels
    it was taken for (a Tabletop's `stride`), so that masks from strided points have no holes."""
    H, W = shape
    out = np.zeros((H, W), bool)
    if len(pixels) == 0:
        return out
    u, v = pixels[:, 0], pixels[:, 1]
    for dv in range(stride):
        for du in range(stride):
            out[np.minimum(v + dv, H - 1), np.minimum(u + du, W - 1)] = True
    return out
