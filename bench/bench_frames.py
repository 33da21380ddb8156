"""Frames as robots see them: p50 of the support + clustering step and of the whole geometric segmenter
at 640×480 and 1280×720.

Run: .venv/bin/python bench/bench_frames.py [--suite runs/suite] [--unseen runs/unseen] [--runs 3]
With `--suite` the public suite's scenes give 640×480 figures and the `--unseen` folder (default
runs/unseen, used when present) 1280×720 ones (scenes/<id>/{rgb.png,depth.png,intrinsics.json}, with
camera_pose.json sent unless the folder's suite.json says `send_pose: false`). The synthetic frames below
are always timed too: a table that does not fill the frame, the floor beyond its edge, a wall behind it, a
robot base below table height, RealSense-like depth (noise, holes, flying pixels at depth edges), seen
obliquely and top-down, each with and without a pose.

The synthetic frames are also the fixtures of tests/test_geometry_frames.py: `synthetic_frame(name)`.
"""
from __future__ import annotations

import argparse
import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ovalgrasp.camera import Intrinsics

# GT labels in a synthetic frame: 0 = no reading, then background surfaces, objects from OBJECT_LABEL on.
FLOOR, TABLE, WALL, BASE, FLYING = 1, 2, 3, 4, 5
OBJECT_LABEL = 10
TABLE_TOP = 0.72


@dataclass
class SyntheticFrame:
    rgb: np.ndarray  # (H,W,3) uint8
    depth: np.ndarray  # (H,W) float32 metres, 0/NaN = no reading
    labels: np.ndarray  # (H,W) int: FLOOR, TABLE, WALL, BASE, FLYING, OBJECT_LABEL + k; 0 = no reading
    intrinsics: Intrinsics
    T_world_cam: np.ndarray  # (4,4) the true pose (pass None to the code under test for "no pose")
    n_objects: int


def look_at(eye, target, up=(0.0, 0.0, 1.0)) -> np.ndarray:
    """T_world_cam of an optical camera (x right, y down, z forward) at `eye` looking at `target`; `up` only
    fixes the roll (for a top-down view pass the world direction that should point up in the image)."""
    eye, target = np.asarray(eye, float), np.asarray(target, float)
    z = target - eye
    z /= np.linalg.norm(z)
    x = np.cross(z, up)
    x /= np.linalg.norm(x)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x, np.cross(z, x), z, eye
    return T


def _box_hits(o, D, centre, size, yaw):
    """Ray parameter t (depth along unnormalised rays) where rays o + t·D first hit a box standing at
    `centre` (x, y, z of its bottom face), size (sx, sy, sz), turned by `yaw` about z; inf if missed."""
    c, s = np.cos(-yaw), np.sin(-yaw)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
    ol = R @ (o - np.asarray(centre, float))
    Dl = D @ R.T
    half = np.array([size[0] / 2, size[1] / 2, 0.0])
    lo, hi = -half, half + np.array([0, 0, size[2]])
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = (lo - ol) / Dl, (hi - ol) / Dl
    tmin = np.nanmax(np.minimum(t1, t2), axis=1)
    tmax = np.nanmin(np.maximum(t1, t2), axis=1)
    hit = (tmax >= tmin) & (tmin > 0)
    return np.where(hit, tmin, np.inf)


def _cylinder_hits(o, D, centre, radius, height):
    """Upright cylinder with its bottom at `centre`: the side and the top cap."""
    ox, oy, oz = o - np.asarray(centre, float)
    dx, dy, dz = D[:, 0], D[:, 1], D[:, 2]
    a = dx * dx + dy * dy
    b = 2 * (ox * dx + oy * dy)
    cc = ox * ox + oy * oy - radius * radius
    disc = b * b - 4 * a * cc
    with np.errstate(divide="ignore", invalid="ignore"):
        t_side = (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a)
        z_side = oz + t_side * dz
        side_ok = (disc >= 0) & (t_side > 0) & (z_side >= 0) & (z_side <= height)
        t_top = (height - oz) / dz
        xt, yt = ox + t_top * dx, oy + t_top * dy
        top_ok = (t_top > 0) & (xt * xt + yt * yt <= radius * radius)
    return np.minimum(np.where(side_ok, t_side, np.inf), np.where(top_ok, t_top, np.inf))


# Objects on the table, (x, y) relative to the table's centre: A in front of a taller B with a
# 3 cm gap (flying pixels at A's top edge would bridge them), C lying low, D near the table's far edge.
OBJECTS = [
    ("box", (-0.13, 0.05), dict(size=(0.06, 0.12, 0.16), yaw=0.0), (200, 35, 30)),
    ("cylinder", (-0.03, 0.03), dict(radius=0.04, height=0.22), (35, 70, 200)),
    ("box", (0.03, -0.19), dict(size=(0.10, 0.06, 0.05), yaw=0.5), (40, 160, 60)),
    ("cylinder", (0.17, 0.20), dict(radius=0.035, height=0.15), (220, 200, 40)),
]
COLOURS = {FLOOR: (95, 95, 100), TABLE: (165, 125, 85), WALL: (205, 205, 195), BASE: (45, 45, 50)}


def _scene_hits(o, D, table_centre, table_size, wall_x, base):
    """Per ray: (t, label) of the nearest surface."""
    n = len(D)
    best_t, best_l = np.full(n, np.inf), np.zeros(n, np.int32)

    def take(t, label):
        closer = t < best_t
        best_t[closer] = t[closer]
        best_l[closer] = label
    with np.errstate(divide="ignore", invalid="ignore"):
        t_floor = np.where(D[:, 2] < 0, -o[2] / D[:, 2], np.inf)
    take(t_floor, FLOOR)
    tx, ty = table_centre
    take(_box_hits(o, D, (tx, ty, 0.0), (*table_size, TABLE_TOP), 0.0), TABLE)
    if wall_x is not None:
        take(_box_hits(o, D, (wall_x + 0.05, 0.0, 0.0), (0.1, 6.0, 2.5), 0.0), WALL)
    if base is not None:
        take(_box_hits(o, D, *base, 0.0), BASE)
    for k, (kind, (dx, dy), params, _) in enumerate(OBJECTS):
        centre = (tx + dx, ty + dy, TABLE_TOP)
        t = (_box_hits(o, D, centre, params["size"], params["yaw"]) if kind == "box"
             else _cylinder_hits(o, D, centre, params["radius"], params["height"]))
        take(t, OBJECT_LABEL + k)
    return best_t, best_l


def _realsense(depth: np.ndarray, labels: np.ndarray, rng: np.random.Generator, fx: float
               ) -> tuple[np.ndarray, np.ndarray]:
    """Clean depth → RealSense-like: axial noise growing with range, 1 mm steps, flying pixels (depths
    between the two sides) on a 1–2 pixel band at depth edges, holes (speckle, blobs, edge shadows, NaNs)."""
    import cv2
    out = depth.astype(np.float64).copy()
    ok = np.isfinite(out)
    z = np.where(ok, out, 0.0)
    nearest = np.where(ok, z, 9.0).astype(np.float32)
    near3, far3 = cv2.erode(nearest, np.ones((3, 3))), cv2.dilate(z.astype(np.float32), np.ones((3, 3)))
    near5, far5 = cv2.erode(nearest, np.ones((5, 5))), cv2.dilate(z.astype(np.float32), np.ones((5, 5)))
    labels = labels.copy()
    # A ramp across the edge: a pixel on the near side floats a little towards the far one, a pixel on the
    # far side a little more (as stereo matching windows straddling the edge return them).
    for near, far, p, spread in ((near3, far3, 0.7, (0.15, 0.5)), (near5, far5, 0.2, (0.05, 0.3))):
        edge = ok & (far - near > 0.03) & (far < 9.0) & (rng.random(z.shape) < p) & (labels != FLYING)
        near_side = (z - near) < (far - z)
        mix = rng.uniform(*spread, z.shape)
        mix = np.where(near_side, mix, 1.0 - mix)
        out[edge] = near[edge] + mix[edge] * (far[edge] - near[edge])
        labels[edge] = FLYING
    zz = np.where(ok, out, 0.0)
    out = zz + rng.normal(0.0, 1.0, zz.shape) * (0.001 + 0.0015 * zz ** 2) * (zz > 0)
    out = np.round(out * 1000.0) / 1000.0
    hole = ~ok | (rng.random(z.shape) < 0.01)  # no return, speckle
    # Shadows of the IR projector: left of a near edge, a few pixels without a reading.
    step = np.zeros(z.shape, bool)
    step[:, :-1] = (z[:, 1:] - z[:, :-1]) < -0.03
    shadow = cv2.dilate(step.astype(np.uint8), np.ones((1, max(3, int(fx / 200))), np.uint8), anchor=(0, 0)) > 0
    hole |= shadow & (rng.random(z.shape) < 0.8)
    H, W = z.shape
    for _ in range(6):  # blobs: dark or shiny patches
        cy, cx, r = rng.integers(0, H), rng.integers(0, W), rng.integers(4, max(5, W // 60))
        yy, xx = np.ogrid[:H, :W]
        hole |= (yy - cy) ** 2 + (xx - cx) ** 2 < r * r
    out[hole] = 0.0
    out = out.astype(np.float32)
    nan = (rng.random(z.shape) < 0.002) & ~hole
    out[nan] = np.nan
    labels[hole | nan] = 0
    return out, labels


SCENES = {
    # A wide RealSense-like camera above and behind the table's near edge: the table does not fill the frame
    # (floor beside it and between it and the robot's base, below table height at the bottom of the frame),
    # a wall just behind the table's far edge.
    "oblique": dict(eye=(0.0, 0.0, 1.2), pitch=0.66,
                    table_centre=(0.825, 0.0), table_size=(0.55, 0.7), wall_x=1.14,
                    base=((0.25, 0.0, 0.0), (0.42, 0.6, 0.40))),
    # Straight down from 0.73 m above the table, as a wrist or overhead camera: the robot's base and the
    # floor at the bottom of the frame, floor at the sides.
    "topdown": dict(eye=(0.72, 0.0, TABLE_TOP + 0.73), target=(0.72, 0.0, 0.0), up=(1.0, 0.0, 0.0),
                    table_centre=(0.775, 0.0), table_size=(0.55, 0.7), wall_x=None,
                    base=((0.255, 0.0, 0.0), (0.41, 0.6, 0.40))),
}
SIZES = {  # (width, height, fx): RealSense-like intrinsics
    ("oblique", 640): (640, 480, 400.0), ("oblique", 1280): (1280, 720, 640.0),
    ("topdown", 640): (640, 480, 610.0), ("topdown", 1280): (1280, 720, 910.0),
}


def synthetic_frame(name: str = "oblique", width: int = 1280, seed: int = 0, realsense: bool = True
                    ) -> SyntheticFrame:
    """A rendered synthetic frame (numpy ray casting): see SCENES; width 640 or 1280."""
    spec = SCENES[name]
    W, H, f = SIZES[(name, width)]
    intr = Intrinsics(f, f, W / 2 - 0.5, H / 2 - 0.5, W, H)
    if "pitch" in spec:  # look down by `pitch` radians along +x
        eye = np.asarray(spec["eye"], float)
        target = eye + np.array([np.cos(spec["pitch"]), 0.0, -np.sin(spec["pitch"])])
        T = look_at(eye, target)
    else:
        T = look_at(spec["eye"], spec["target"], spec.get("up", (0.0, 0.0, 1.0)))
    v, u = np.mgrid[:H, :W]
    d_cam = np.stack([(u.ravel() - intr.cx) / f, (v.ravel() - intr.cy) / f, np.ones(H * W)], axis=1)
    D = d_cam @ T[:3, :3].T
    t, lab = _scene_hits(T[:3, 3], D, spec["table_centre"], spec["table_size"], spec["wall_x"], spec["base"])
    depth = np.where(np.isfinite(t) & (t < 8.0), t, np.nan).reshape(H, W)
    labels = np.where(np.isfinite(depth.ravel()), lab, 0).reshape(H, W)
    rng = np.random.default_rng(seed)
    colours = {**COLOURS, **{OBJECT_LABEL + k: o[3] for k, o in enumerate(OBJECTS)}}
    rgb = np.zeros((H, W, 3), np.float64)
    for label, colour in colours.items():
        rgb[labels == label] = colour
    shade = np.clip(1.1 - 0.15 * np.nan_to_num(depth, nan=2.0), 0.6, 1.1)[..., None]
    rgb = np.clip(rgb * shade + rng.normal(0, 4, rgb.shape), 0, 255).astype(np.uint8)
    if realsense:
        depth, labels = _realsense(depth, labels, rng, f)
    else:
        depth = np.nan_to_num(depth, nan=0.0).astype(np.float32)
    return SyntheticFrame(rgb, depth.astype(np.float32), labels, intr, T, len(OBJECTS))


# ---------------------------------------------------------------------------------------------- bench


def p50(fn, runs: int) -> float:
    """Median wall time of `runs` calls of fn, seconds."""
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def _geometry_step(depth, intr, T):
    from ovalgrasp.geometry import cluster_objects, flat_floor, lift_tabletop
    top = lift_tabletop(depth, intr, T)
    return cluster_objects(top.points_world, top.height, min_height=flat_floor(top.height))


def _scenes_on_disk(folder: Path, size: tuple[int, int], limit: int) -> list[tuple]:
    """(name, rgb, depth, intrinsics, T_world_cam or None) of up to `limit` scenes of `size` (W, H) in
    folder/scenes/<id>/; the pose is sent as the folder's suite.json says (`send_pose`, default yes)."""
    from ovalgrasp.codecs import decode_depth, decode_rgb
    send_pose = {}
    if (folder / "suite.json").exists():
        for t in json.loads((folder / "suite.json").read_text()).get("trials", []):
            send_pose[t["scene"]] = send_pose.get(t["scene"], True) and t.get("send_pose", True)
    out = []
    for scene in sorted((folder / "scenes").glob("*")):
        if len(out) >= limit or not (scene / "depth.png").exists():
            continue
        intr = Intrinsics.from_dict(json.loads((scene / "intrinsics.json").read_text()))
        if (intr.width, intr.height) != size:
            continue
        pose = scene / "camera_pose.json"
        T = (np.array(json.loads(pose.read_text())["T_world_cam"]) if pose.exists() and send_pose.get(scene.name, True)
             else None)
        out.append((f"{folder.name}/{scene.name}{'' if T is not None else ' (no pose)'}",
                    decode_rgb((scene / "rgb.png").read_bytes()), decode_depth((scene / "depth.png").read_bytes()),
                    intr, T))
    return out


def _synthetic(width: int) -> list[tuple]:
    out = []
    for name in ("oblique", "topdown"):
        f = synthetic_frame(name, width)
        for posed in (True, False):
            out.append((f"synthetic/{name}{'' if posed else ' (no pose)'}", f.rgb, f.depth, f.intrinsics,
                        f.T_world_cam if posed else None))
    return out


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--suite", type=Path, help="the public suite: its 640×480 scenes")
    parser.add_argument("--unseen", type=Path, default=Path("runs/unseen"),
                        help="scenes with 1280×720 ones (top-down, no pose), used with --suite when present")
    parser.add_argument("--scenes", type=int, default=12, help="scenes per source")
    parser.add_argument("--runs", type=int, default=3, help="timed runs per scene")
    args = parser.parse_args()
    from ovalgrasp.types import Frame
    from segmenter.geometric import GeometricSegmenter
    seg = GeometricSegmenter()
    groups: list[tuple[str, list]] = []
    if args.suite is not None and (args.suite / "scenes").is_dir():
        groups.append(("640×480", _scenes_on_disk(args.suite, (640, 480), args.scenes)))
        if args.unseen is not None and (args.unseen / "scenes").is_dir():
            groups.append(("1280×720", _scenes_on_disk(args.unseen, (1280, 720), args.scenes)))
    groups += [("640×480", _synthetic(640)), ("1280×720", _synthetic(1280))]
    for size, scenes in groups:
        if not scenes:
            continue
        geo, full = [], []
        for name, rgb, depth, intr, T in scenes:
            _geometry_step(depth, intr, T)  # warm (imports, open3d)
            g = p50(lambda: _geometry_step(depth, intr, T), args.runs)
            s = p50(lambda: seg.segment(Frame(rgb, depth, intr, T), "mug", ["handle"], ["body"]), args.runs)
            geo.append(g)
            full.append(s)
            print(f"  {size} {name}: support + clustering {g * 1e3:.0f} ms, segmenter {s * 1e3:.0f} ms")
        origin = scenes[0][0].split("/")[0]
        print(f"{size} {origin} ({len(scenes)} frames): lift_tabletop + cluster_objects p50 "
              f"{np.median(geo) * 1e3:.0f} ms; GeometricSegmenter().segment p50 {np.median(full) * 1e3:.0f} ms, "
              f"max {np.max(full) * 1e3:.0f} ms")


if __name__ == "__main__":
    main()
