"""Frames as robots see them (ovalgrasp.geometry): the support under the objects rather than the largest
plane, background that is never an object, RealSense-like depth, 1280×720 at a bounded cost.

The frames are rendered with numpy (bench/bench_frames.py): a table that does not fill the frame, the floor
beside and in front of it, a wall just behind its far edge, a robot's base below table height at the bottom
of the frame, four objects (a box in front of a taller cylinder 3 cm behind it, a low box, a cylinder near
the wall), with depth noise, holes, NaNs and flying pixels at depth edges.
"""
import sys
from pathlib import Path

import numpy as np
import pytest

from ovalgrasp.geometry import (FLAT_MIN_HEIGHT, Tabletop, cluster_objects, depth_edges, flat_floor, flying_pixels,
                                frame_stride, lift_tabletop, pixel_mask)

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "bench"))
from bench_frames import (BASE, FLOOR, FLYING, OBJECT_LABEL, TABLE, TABLE_TOP, WALL,  # noqa: E402
                          synthetic_frame)

FRAMES = [("oblique", 640), ("oblique", 1280), ("topdown", 1280)]


@pytest.fixture(scope="module")
def frames():
    return {(name, width): synthetic_frame(name, width) for name, width in FRAMES}


def _lift(frame, posed: bool) -> tuple[Tabletop, np.ndarray, np.ndarray]:
    """The Tabletop, cluster labels (as the segmenter and the proposer call them) and each point's GT label."""
    top = lift_tabletop(frame.depth, frame.intrinsics, frame.T_world_cam if posed else None)
    labels = cluster_objects(top.points_world, top.height, min_height=flat_floor(top.height))
    return top, labels, frame.labels[top.pixels[:, 1], top.pixels[:, 0]]


CASES = [(name, width, posed) for name, width in FRAMES for posed in (True, False)]


@pytest.mark.parametrize("name,width,posed", CASES)
def test_the_support_is_the_table_not_the_largest_plane(frames, name, width, posed):
    frame = frames[(name, width)]
    top, _, gt = _lift(frame, posed)
    if posed:
        assert not top.estimated_gravity and abs(top.table_z - TABLE_TOP) < 0.005
    else:
        up_true = frame.T_world_cam[2, :3]  # world z in camera coordinates
        up = top.T_world_cam[2, :3]
        assert top.estimated_gravity and np.degrees(np.arccos(np.clip(up @ up_true, -1, 1))) < 2.0
        assert abs(top.T_world_cam[2, 3] - (frame.T_world_cam[2, 3] - TABLE_TOP)) < 0.01  # camera above the table
    table_top = (gt == TABLE) & (np.abs(top.height) < 0.02)
    assert table_top.sum() > 0.5 * (gt == TABLE).sum() * (0.5 if name == "oblique" else 1)  # its top, not its front
    assert np.nanmedian(top.height[table_top]) == pytest.approx(0.0, abs=0.003)


@pytest.mark.parametrize("name,width,posed", CASES)
def test_floor_wall_and_robot_base_are_never_objects(frames, name, width, posed):
    frame = frames[(name, width)]
    top, labels, gt = _lift(frame, posed)
    for surface in (FLOOR, WALL, BASE):
        assert not (labels[gt == surface] >= 0).any(), surface
    assert top.background[np.isin(gt, (FLOOR, BASE))].mean() > 0.95  # beyond the table's edge
    if name == "oblique":  # the wall's face above the table: a large plane, not an object's face
        h = np.nan_to_num(top.height, nan=-1.0)
        assert not ((gt == WALL) & (h > FLAT_MIN_HEIGHT) & (h < 0.5)).any()
    on_table = labels >= 0
    assert (gt[on_table] == TABLE).mean() < 0.01


@pytest.mark.parametrize("name,width,posed", CASES)
def test_each_object_is_one_cluster_and_flying_pixels_bridge_none(frames, name, width, posed):
    frame = frames[(name, width)]
    _, labels, gt = _lift(frame, posed)
    owner = {}
    for k in range(frame.n_objects):
        mine = gt == OBJECT_LABEL + k
        ids, counts = np.unique(labels[mine & (labels >= 0)], return_counts=True)
        assert len(ids), f"object {k} not clustered"
        main = int(ids[counts.argmax()])
        assert counts.max() >= 0.9 * mine.sum(), f"object {k} split or lost"
        owner[k] = main
    assert len(set(owner.values())) == frame.n_objects, f"objects merged: {owner}"
    for k, c in owner.items():
        members = gt[labels == c]
        assert np.isin(members, (OBJECT_LABEL + k, FLYING)).mean() > 0.97  # nothing else joined it


def test_flying_pixels_are_found_on_realsense_depth_and_clean_edges_are_kept():
    frame = synthetic_frame("oblique", 1280, seed=3)
    step = frame_stride(*frame.depth.shape)
    flags = flying_pixels(frame.depth, step)
    truth = frame.labels[::step, ::step]
    assert flags[truth == FLYING].mean() > 0.5
    assert flags[(truth > 0) & (truth != FLYING)].mean() < 0.005
    # Rendered depth has clean edges: what the test finds there is a surface's rim, and lift_tabletop keeps it.
    clean = synthetic_frame("oblique", 640, seed=3, realsense=False)
    edges = depth_edges(clean.depth)
    assert flying_pixels(clean.depth, 1, edges).sum() < 0.02 * edges.sum()
    top = lift_tabletop(clean.depth, clean.intrinsics, clean.T_world_cam)
    assert len(top.pixels) == int(((clean.depth > 0) & (clean.depth < 2.0)).sum())


def test_large_frames_are_lifted_at_a_stride_and_masks_stay_whole():
    assert frame_stride(480, 640) == 1 and frame_stride(720, 1280) == 2 and frame_stride(480, 640, 2) == 2
    assert frame_stride(720, 1280, 2) == 4
    pix = np.array([[0, 0], [2, 0], [4, 6], [1279, 719]])
    m = pixel_mask((720, 1280), pix, 2)
    assert m.sum() == 3 * 4 + 1 and m[1, 1] and m[7, 5] and m[719, 1279]


def test_segmenter_on_a_topdown_1280_frame_without_pose():
    from ovalgrasp.types import Frame
    from segmenter.geometric import GeometricSegmenter
    frame = synthetic_frame("topdown", 1280, seed=1)
    seg = GeometricSegmenter().segment(Frame(frame.rgb, frame.depth, frame.intrinsics, None), "soda can",
                                       [], [], ("yellow",))
    mask = seg.object.mask
    assert seg.object.found and mask.shape == (720, 1280)
    can = frame.labels == OBJECT_LABEL + 3  # the yellow cylinder, 15 cm tall
    assert (mask & can).sum() / (mask | can).sum() > 0.85
    assert not (mask & np.isin(frame.labels, (FLOOR, BASE, WALL))).any()
    import cv2
    closed = cv2.morphologyEx(mask.astype(np.uint8), cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8)) > 0
    assert closed.sum() - mask.sum() < 0.01 * mask.sum()  # no stride holes


def test_an_explicit_candidate_mask_and_tiny_frames():
    frame = synthetic_frame("oblique", 640, seed=0)
    top, labels, gt = _lift(frame, True)
    only_a = gt == OBJECT_LABEL
    again = cluster_objects(top.points_world, top.height, min_height=flat_floor(top.height), candidate=only_a)
    assert set(np.unique(gt[again >= 0])) <= {OBJECT_LABEL} and (again >= 0).sum() > 0.9 * only_a.sum()
    small = frame.depth[::10, ::10].copy()  # 64×48: still a support, no error
    from ovalgrasp.camera import Intrinsics
    intr = Intrinsics(40.0, 40.0, 31.5, 23.5, 64, 48)
    tiny = lift_tabletop(small, intr, frame.T_world_cam)
    assert len(tiny.pixels) == len(tiny.height) == len(tiny.background)


def test_the_tabletop_is_lifted_once_per_depth_array_and_read_only(frames):
    from concurrent.futures import ThreadPoolExecutor

    from ovalgrasp.geometry import shared_tabletop
    frame = frames[("oblique", 640)]
    with ThreadPoolExecutor(2) as pool:  # the segmenter and the proposer, at once
        first, second = pool.map(lambda _: shared_tabletop(frame.depth, frame.intrinsics, frame.T_world_cam), [0, 1])
    assert first is second
    expected = lift_tabletop(frame.depth, frame.intrinsics, frame.T_world_cam)
    assert np.array_equal(first.points_world, expected.points_world)
    assert np.array_equal(first.height, expected.height, equal_nan=True)
    with pytest.raises(ValueError):
        first.height[0] = 1.0  # a stage writing into it would change the other's input
    # Another array (equal bytes), another pose or none: lifted for itself.
    assert shared_tabletop(frame.depth.copy(), frame.intrinsics, frame.T_world_cam) is not first
    assert shared_tabletop(frame.depth, frame.intrinsics, None).estimated_gravity


def test_a_coarser_tabletop_keeps_the_points_on_the_coarser_grid(frames):
    frame = frames[("oblique", 1280)]
    top, labels, _ = _lift(frame, posed=True)
    coarse, kept = top.coarser(2)
    assert coarse.stride == 2 * top.stride and len(coarse.pixels) == len(kept) < len(top.pixels)
    assert (coarse.pixels % coarse.stride == 0).all()
    on_grid = (top.pixels % coarse.stride == 0).all(axis=1)
    assert np.array_equal(coarse.pixels, top.pixels[on_grid])
    assert np.array_equal(coarse.height, top.height[on_grid], equal_nan=True)
    assert np.array_equal(coarse.background, top.background[on_grid]) and len(labels[kept]) == len(kept)


def test_the_support_plane_is_the_same_on_every_run(frames):
    """Frames sent without a pose are lifted by RANSAC: the same frame must give the same tabletop (open3d's seeded
    segment_plane did not), or no figure measured on such frames is reproducible."""
    from ovalgrasp.geometry import fit_plane
    frame = frames[("topdown", 1280)]
    first = lift_tabletop(frame.depth, frame.intrinsics, None)
    again = lift_tabletop(frame.depth.copy(), frame.intrinsics, None)
    assert np.array_equal(first.T_world_cam, again.T_world_cam)
    assert np.array_equal(first.height, again.height, equal_nan=True)
    rng = np.random.default_rng(3)
    plane = np.c_[rng.uniform(-1, 1, (3000, 2)), 0.002 * rng.standard_normal(3000)]  # z ≈ 0, 2 mm noise
    clutter = rng.uniform(-1, 1, (1000, 3))
    n, d, inliers = fit_plane(np.r_[plane, clutter])
    assert abs(abs(n[2]) - 1) < 1e-3 and abs(d) < 2e-3 and inliers[:3000].mean() > 0.99


def test_with_only_flat_things_on_it_the_support_is_the_table_above_the_floor():
    """Seen from above without a pose, a table holding only a fork lying flat (nothing stands clear of it) and a
    larger floor around it: the support is the table, the nearer of the two."""
    from ovalgrasp.camera import Intrinsics
    from ovalgrasp.geometry import lift_tabletop
    H, W = 480, 640
    depth = np.full((H, W), 1.5, np.float32)  # the floor fills most of the frame
    depth[150:330, 200:440] = 0.8  # the table's top, 0.7 m nearer
    depth[230:236, 260:380] = 0.795  # a fork, 5 mm thick
    top = lift_tabletop(depth, Intrinsics(500.0, 500.0, 320.0, 240.0, W, H))
    on_table = (top.pixels[:, 1] >= 160) & (top.pixels[:, 1] < 320) & (top.pixels[:, 0] >= 210) & (top.pixels[:, 0] < 250)
    assert np.nanmax(np.abs(top.height[on_table])) < 0.005


def test_a_long_thing_lying_on_the_table_holds_it_up_against_the_floor():
    """Seen from above without a pose: a table holding only something long and flat (a tennis racket, 0.6 m,
    2 cm high: longer than any compact object) and a box standing on the floor beside it. The support is the
    table; the floor's box does not make the floor the support."""
    from ovalgrasp.camera import Intrinsics
    from ovalgrasp.geometry import lift_tabletop
    H, W = 480, 640
    depth = np.full((H, W), 1.5, np.float32)  # the floor
    depth[100:400, 60:600] = 0.8  # the table's top, 0.86 × 0.48 m
    depth[240:270, 110:490] = 0.78  # the racket lying on it
    depth[20:60, 10:50] = 1.4  # a box on the floor, 10 cm tall
    top = lift_tabletop(depth, Intrinsics(500.0, 500.0, 320.0, 240.0, W, H))
    on_table = (top.pixels[:, 1] >= 110) & (top.pixels[:, 1] < 230) & (top.pixels[:, 0] >= 70) & (top.pixels[:, 0] < 590)
    assert np.nanmax(np.abs(top.height[on_table])) < 0.005
    on_racket = (top.pixels[:, 1] >= 245) & (top.pixels[:, 1] < 265) & (top.pixels[:, 0] >= 120) & (top.pixels[:, 0] < 480)
    assert np.nanmedian(top.height[on_racket]) == pytest.approx(0.02, abs=0.003)


def test_a_walls_foot_seen_under_a_table_does_not_make_the_floor_the_support():
    """A table with only a flat fork on it, in front of a wall: under the table, between its legs, the camera sees
    the wall's foot in short pieces (cut off above by the table). They stand on the floor like objects would,
    but lie on the wall's plane, which is large where it shows above the table: the table stays the support."""
    from ovalgrasp.geometry import _candidates_with_pose, _choose, _score_supports
    rng = np.random.default_rng(0)

    def patch(x, y, z, n):
        return np.column_stack([rng.uniform(*x, n), rng.uniform(*y, n), rng.uniform(*z, n)])
    floor = patch((0.3, 1.3), (-1.0, 1.0), (0.0, 0.0), 12000)
    table = patch((0.6, 1.1), (-0.4, 0.4), (0.72, 0.72), 12000)
    fork = patch((0.8, 0.98), (0.0, 0.02), (0.722, 0.725), 300)
    wall_above = patch((1.3, 1.3), (-1.0, 1.0), (0.74, 1.4), 8000)
    feet = [patch((1.3, 1.3), (y, y + 0.12), (0.0, 0.2), 700) for y in (-0.6, 0.45)]  # between the legs
    world = np.concatenate([floor, table, fork, wall_above, *feet]) + rng.normal(0, 0.001, (1, 3))
    candidates = _candidates_with_pose(world, camera_z=1.1)
    assert sorted(round(c["table_z"], 2) for c in candidates) == [0.0, 0.72]
    for c in candidates:
        c["xy"], c["h"], c["higher"] = world[:, :2], world[:, 2] - c["table_z"], c["table_z"]
    _score_supports(candidates)
    assert [c["score"] for c in candidates if abs(c["table_z"]) < 0.01] == [0.0]  # the feet hold nothing up
    assert _choose(candidates)["table_z"] == pytest.approx(0.72, abs=0.005)


def test_a_table_just_above_a_robots_base_is_not_an_object_lying_on_the_base():
    """A robot's base in view, its top 5 cm below the table in front of it, and a whisk lying on the table: the
    table's top and its front face, a few centimetres above the base's plane and long and flat, would pass for
    a flat object lying on the base; they lie in the table's outline, on or under it, and hold nothing up."""
    from ovalgrasp.geometry import _candidates_with_pose, _choose, _score_supports
    rng = np.random.default_rng(0)

    def patch(x, y, z, n):
        return np.column_stack([rng.uniform(*x, n), rng.uniform(*y, n), rng.uniform(*z, n)])
    base = patch((0.2, 0.48), (-0.3, 0.3), (0.675, 0.675), 4000)
    table = patch((0.5, 1.1), (-0.45, 0.45), (0.72, 0.72), 12000)
    front = patch((0.5, 0.5), (-0.45, 0.45), (0.68, 0.72), 2000)  # the table's front face
    whisk = patch((0.75, 0.98), (0.0, 0.03), (0.722, 0.745), 300)
    world = np.concatenate([base, table, front, whisk]) + rng.normal(0, 0.001, (1, 3))
    candidates = _candidates_with_pose(world, camera_z=1.1)
    assert sorted(round(c["table_z"], 2) for c in candidates) == [0.68, 0.72]
    for c in candidates:
        c["xy"], c["h"], c["higher"] = world[:, :2], world[:, 2] - c["table_z"], c["table_z"]
    _score_supports(candidates)
    assert [c["score"] for c in candidates if c["table_z"] < 0.7] == [0.0]
    assert _choose(candidates)["table_z"] == pytest.approx(0.72, abs=0.005)


def test_a_few_points_on_the_floor_do_not_make_it_the_support_under_a_table_with_only_flat_things():
    """Seen from above without a pose: a fork lying flat on the table (nothing stands clear of it) and a small thing
    on the floor beside the table (a robot's base at the frame's edge). The floor holds a few points; that is
    holding nothing, and the support is the table above it."""
    from ovalgrasp.camera import Intrinsics
    from ovalgrasp.geometry import lift_tabletop
    H, W = 480, 640
    depth = np.full((H, W), 1.5, np.float32)
    depth[150:330, 200:440] = 0.8  # the table's top
    depth[230:236, 260:380] = 0.795  # the fork
    depth[440:452, 300:312] = 1.42  # 8 cm tall, on the floor
    top = lift_tabletop(depth, Intrinsics(500.0, 500.0, 320.0, 240.0, W, H))
    u, v = top.pixels[:, 0], top.pixels[:, 1]
    on_fork = (v >= 231) & (v < 235) & (u >= 265) & (u < 375)
    assert np.nanmedian(top.height[on_fork]) == pytest.approx(0.005, abs=0.002)


def test_a_plane_across_the_table_and_the_floor_is_no_support():
    """Seen from above without a pose: a table and the floor below it, parallel, and a tilted plane (here a ramp
    holding a box, in a frame one RANSAC plane can cut through a stripe of the table, a roller's top and a robot's
    base): two large parallel planes show which way is up, and the tilted one is no support, however much it holds."""
    from ovalgrasp.camera import Intrinsics
    from ovalgrasp.geometry import lift_tabletop
    H, W = 480, 640
    intr = Intrinsics(500.0, 500.0, 320.0, 240.0, W, H)
    depth = np.full((H, W), 1.5, np.float32)
    depth[40:300, 40:420] = 0.8  # the table's top
    depth[150:156, 100:300] = 0.795  # a fork lying on it
    v, u = np.mgrid[0:H, 0:W]
    rays = np.stack([(u - intr.cx) / intr.fx, (v - intr.cy) / intr.fy, np.ones((H, W))], axis=-1)
    n = np.array([0.0, np.sin(np.radians(35)), -np.cos(np.radians(35))])  # the ramp, towards the camera
    ramp = -1.0 / (rays @ n)  # the plane n·p + 1.0 = 0
    region = (u >= 440) & (v >= 40) & (v < 460) & (ramp > 0.5) & (ramp < 1.45)
    depth[region] = ramp[region]
    box = region & (u >= 480) & (u < 560) & (v >= 200) & (v < 280)
    depth[box] -= 0.08  # standing on the ramp
    top = lift_tabletop(depth, intr)
    table = (top.pixels[:, 1] >= 60) & (top.pixels[:, 1] < 140) & (top.pixels[:, 0] >= 60) & (top.pixels[:, 0] < 400)
    assert np.nanmax(np.abs(top.height[table])) < 0.005
    assert top.T_world_cam[:3, 2] @ np.array([0.0, 0.0, 1.0]) < -0.99  # up is the table's normal
