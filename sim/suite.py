"""The public evaluation suite: scenes rendered to disk in the wire formats, and the trials over them.

Layout of a suite folder:
    suite.json                      name, seed, trials [{id, kind, scene, target, task, object, desirable, undesirable}]
    scenes/<id>/rgb.png             uint8 RGB
    scenes/<id>/depth.png           uint16 millimetres (0 = no reading), sensor noise applied when enabled
    scenes/<id>/labels.png          uint16 part labels (0 = background; see scene.json "labels")
    scenes/<id>/intrinsics.json     fx, fy, cx, cy, width, height
    scenes/<id>/camera_pose.json    {"T_world_cam": 4×4} optical camera → world (z up)
    scenes/<id>/scene.json          placements, camera, settled state, label table (to replay in MuJoCo)

Two families share the layout. `build_suite` is the public suite (sim/objects.py, one head camera);
`build_unseen_suite` is the held-out one (sim/objects_unseen.py, Fetch head at several tilts and heights,
a top-down 1280×720 RealSense-like view, walls, robot base, small tables). Its trials add `send_pose`
(false: evaluate without T_world_cam; camera_pose.json is then ground truth only) and `instances` (every
instance of the named type, for the look-alike trials, whose right answer is "ambiguous").
"""
from __future__ import annotations

import json
import math
import zlib
from dataclasses import asdict, dataclass, field
from pathlib import Path

import cv2
import numpy as np

from ovalgrasp.camera import Intrinsics
from ovalgrasp.codecs import encode_depth_png, encode_png

from .objects import OBJECT_BUILDERS, build_object
from .objects_unseen import UNSEEN_BUILDERS, geom_points
from .sensor import noisy_depth, realsense_depth
from .tasks import SINGLE_OBJECT_TYPES, TASKS, VISUAL_TASKS, Task
from .tasks_unseen import TOPDOWN_TASKS, UNSEEN_TASKS
from .world import (TABLE_TOP, Backdrop, CameraSpec, Placement, Render, RigCamera, SceneSpec,
                    World, build_spec)

CLUTTER_SCENES = 15
DISTRACTOR_TYPES = sorted(TASKS)


@dataclass
class Trial:
    id: str
    kind: str  # single | clutter | visual; the unseen suite: single | clutter | lookalike | topdown
    scene: str
    target: int  # instance index of the target object in the scene
    task: str
    object: str
    desirable: list[str]
    undesirable: list[str]
    send_pose: bool = True  # False: the frame goes out without T_world_cam
    instances: list[int] = field(default_factory=list)  # lookalike: every instance of the named type


EXTENSION_FIELDS = ("send_pose", "instances")  # not written by the public suite (its suite.json is unchanged)


def footprint_radius(type_name: str, seed: int) -> float:
    """A conservative radius of the object's footprint about its origin (m), for non-overlapping layouts."""
    r = 0.0
    for g in build_object(type_name, seed).geoms:
        if g.fromto is not None:
            ends = (g.fromto[:2], g.fromto[3:5])
            r = max(r, *(math.hypot(*e) + g.size[0] for e in ends))
        else:
            extent = math.hypot(*g.size[:2]) if g.kind == "box" else max(g.size)
            r = max(r, math.hypot(g.pos[0], g.pos[1]) + extent)
    return r


def _camera(rng) -> CameraSpec:
    return CameraSpec(height=float(rng.uniform(1.05, 1.15)), distance=float(rng.uniform(0.75, 0.9)),
                      target_y=float(rng.uniform(-0.03, 0.03)), yaw=float(rng.uniform(-0.12, 0.12)))


def _yaw(rng, type_name, seed) -> float:
    """A yaw in the range that keeps the object's parts in view (either family)."""
    lo, hi = build_spec(type_name, seed).yaw_range
    return float(rng.uniform(lo, hi))


def single_scene(scene_id: str, type_name: str, seed: int) -> SceneSpec:
    rng = np.random.default_rng(seed)
    cam = _camera(rng)
    obj_seed = int(rng.integers(1 << 30))
    placement = Placement(type_name, obj_seed, cam.distance + float(rng.uniform(-0.04, 0.04)),
                          cam.target_y + float(rng.uniform(-0.06, 0.06)), _yaw(rng, type_name, obj_seed))
    return SceneSpec(scene_id, [placement], cam)


def clutter_scene(scene_id: str, target_type: str, seed: int) -> SceneSpec:
    """Target near the back, 2–5 distractors in front of and beside it, none overlapping."""
    rng = np.random.default_rng(seed)
    cam = _camera(rng)
    t_seed = int(rng.integers(1 << 30))
    placements = [Placement(target_type, t_seed, cam.distance + 0.08, cam.target_y + float(rng.uniform(-0.05, 0.05)),
                            _yaw(rng, target_type, t_seed))]
    radii = [footprint_radius(target_type, t_seed)]
    n_distractors = int(rng.integers(2, 6))
    candidates = [t for t in DISTRACTOR_TYPES if t != target_type]
    attempts = 0
    while len(placements) < 1 + n_distractors and attempts < 400:
        attempts += 1
        kind = candidates[int(rng.integers(len(candidates)))]
        s = int(rng.integers(1 << 30))
        r = footprint_radius(kind, s)
        # The first distractor stands between camera and target to occlude it partly.
        if len(placements) == 1:
            x = placements[0].x - radii[0] - r - float(rng.uniform(0.01, 0.05))
            y = placements[0].y + float(rng.choice([-1, 1])) * float(rng.uniform(0.03, 0.07))
        else:
            x = cam.distance + float(rng.uniform(-0.2, 0.2))
            y = cam.target_y + float(rng.uniform(-0.28, 0.28))
        if any(math.hypot(x - p.x, y - p.y) < r + rp + 0.01 for p, rp in zip(placements, radii)):
            continue
        placements.append(Placement(kind, s, x, y, float(rng.uniform(-math.pi, math.pi))))
        radii.append(r)
    return SceneSpec(scene_id, placements, cam)


def _part_pixels(render: Render, world: World, instance: int) -> dict[str, int]:
    counts = {}
    for n, (inst, part) in enumerate(world.part_labels):
        if inst == instance:
            counts[part] = int((render.labels == n + 1).sum())
    return counts


def _target_ok(world: World, render: Render, target: int, task: Task | None, clutter: bool) -> bool:
    """The target sits on the table, and the parts its task names are in view."""
    if abs(world.object_pose(target)[2, 3] - 0.72) > 0.05:
        return False
    visible = _part_pixels(render, world, target)
    names = list(task.desirable) if task else []
    if any(visible.get(p, 0) < 20 for p in names):
        return False
    if clutter:
        alone = world.render(hide_instances=tuple(i for i in range(len(world.specs)) if i != target))
        full = sum(visible.values())
        unoccluded = sum(_part_pixels(alone, world, target).values())
        if unoccluded == 0 or not 0.05 <= 1 - full / unoccluded <= 0.7:
            return False
    return True


def write_scene(folder: Path, world: World, render: Render, depth_noise: bool, seed: int,
                sensor: str = "structured-light", extra: dict | None = None) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    if not depth_noise:
        depth = render.depth
    elif sensor == "realsense-d4xx":
        depth = realsense_depth(render.depth, np.random.default_rng(seed), fx=render.intrinsics.fx)
    else:
        depth = noisy_depth(render.depth, np.random.default_rng(seed))
    (folder / "rgb.png").write_bytes(encode_png(render.rgb))
    (folder / "depth.png").write_bytes(encode_depth_png(depth))
    (folder / "labels.png").write_bytes(encode_png(render.labels.astype(np.uint16)))
    (folder / "intrinsics.json").write_text(json.dumps(render.intrinsics.as_dict(), indent=1))
    (folder / "camera_pose.json").write_text(json.dumps({"T_world_cam": render.T_world_cam.tolist()}, indent=1))
    meta = {
        "scene_id": world.scene.scene_id,
        "placements": [asdict(p) for p in world.scene.placements],
        "camera": asdict(world.scene.camera),
        "settled_qpos": world.settled_qpos.tolist(),
        "labels": [{"label": n + 1, "instance": inst, "object": world.specs[inst].type, "part": part}
                   for n, (inst, part) in enumerate(world.part_labels)],
        "barcodes": {str(i): s.barcode for i, s in enumerate(world.specs) if s.barcode},
        "depth_noise": depth_noise,
    }
    if world.scene.backdrop is not None:
        meta["backdrop"] = asdict(world.scene.backdrop)
    meta.update(extra or {})
    (folder / "scene.json").write_text(json.dumps(meta, indent=1))


def _render_valid(scene_fn, scene_id, type_name, seed, task, clutter, tries=25):
    for k in range(tries):
        spec = scene_fn(scene_id, type_name, seed + 7919 * k)
        world = World(spec)
        render = world.render()
        if _target_ok(world, render, 0, task, clutter):
            return world, render, seed + 7919 * k
        world.close()
    raise RuntimeError(f"no valid layout for {scene_id} after {tries} tries")


def build_suite(out: Path, seed: int = 0, depth_noise: bool = True, progress=None) -> list[Trial]:
    """Render the public suite (60 single-object, 15 cluttered, 7 visual-semantic trials) into `out`."""
    out = Path(out)
    (out / "scenes").mkdir(parents=True, exist_ok=True)
    trials: list[Trial] = []
    jobs = []
    for n, t in enumerate(SINGLE_OBJECT_TYPES):
        jobs.append(("single", f"single-{n:02d}-{t.replace(' ', '_')}", t, TASKS[t], single_scene))
    for n in range(CLUTTER_SCENES):
        t = SINGLE_OBJECT_TYPES[(n * 7) % len(SINGLE_OBJECT_TYPES)]
        task = TASKS[t][n % 3]
        jobs.append(("clutter", f"clutter-{n:02d}-{t.replace(' ', '_')}", t, [task], clutter_scene))
    for n, task in enumerate(VISUAL_TASKS):
        jobs.append(("visual", f"visual-{n:02d}-{task.object.replace(' ', '_')}", task.object, [task], single_scene))
    for k, (kind, scene_id, type_name, tasks, fn) in enumerate(jobs):
        scene_seed = seed * 100003 + k * 101
        # One layout serves all of a scene's tasks: it must show every part that any of them names.
        combined = Task("", type_name, tuple(sorted({p for t in tasks for p in t.desirable})), ())
        world, render, used_seed = _render_valid(fn, scene_id, type_name, scene_seed, combined, kind == "clutter")
        write_scene(out / "scenes" / scene_id, world, render, depth_noise, used_seed)
        world.close()
        for j, task in enumerate(tasks):
            trials.append(Trial(f"{scene_id}-t{j}", kind, scene_id, 0, task.text, task.object,
                                list(task.desirable), list(task.undesirable)))
        if progress:
            progress(k + 1, len(jobs))
    public = [{k: v for k, v in asdict(t).items() if k not in EXTENSION_FIELDS} for t in trials]
    (out / "suite.json").write_text(json.dumps({"name": "public", "seed": seed, "depth_noise": depth_noise,
                                                "trials": public}, indent=1))
    return trials


@dataclass
class SceneOnDisk:
    folder: Path
    rgb: np.ndarray
    depth: np.ndarray
    labels: np.ndarray
    intrinsics: Intrinsics
    T_world_cam: np.ndarray
    meta: dict

    def world(self) -> World:
        """The MuJoCo world in the state the scene was rendered in."""
        cam = self.meta["camera"]
        backdrop = self.meta.get("backdrop")
        spec = SceneSpec(self.meta["scene_id"], [Placement(**p) for p in self.meta["placements"]],
                         RigCamera(**cam) if "model" in cam else CameraSpec(**cam),
                         Backdrop(**backdrop) if backdrop else None)
        return World(spec, settled_qpos=np.array(self.meta["settled_qpos"]))

    def part_mask(self, instance: int, part: str) -> np.ndarray:
        ids = [e["label"] for e in self.meta["labels"] if e["instance"] == instance and e["part"] == part]
        return np.isin(self.labels, ids)

    def object_mask(self, instance: int) -> np.ndarray:
        ids = [e["label"] for e in self.meta["labels"] if e["instance"] == instance]
        return np.isin(self.labels, ids)


def load_scene(folder: Path) -> SceneOnDisk:
    from ovalgrasp.codecs import decode_depth, decode_rgb
    folder = Path(folder)
    labels = cv2.imread(str(folder / "labels.png"), cv2.IMREAD_UNCHANGED).astype(np.int32)
    return SceneOnDisk(folder, decode_rgb((folder / "rgb.png").read_bytes()),
                       decode_depth((folder / "depth.png").read_bytes()), labels,
                       Intrinsics.from_dict(json.loads((folder / "intrinsics.json").read_text())),
                       np.array(json.loads((folder / "camera_pose.json").read_text())["T_world_cam"]),
                       json.loads((folder / "scene.json").read_text()))


def load_trials(suite_dir: Path) -> tuple[str, list[Trial]]:
    data = json.loads((Path(suite_dir) / "suite.json").read_text())
    return data["name"], [Trial(**t) for t in data["trials"]]


# --- the unseen suite ----------------------------------------------------------------------------------
UNSEEN_CLUTTER_SCENES = 12
UNSEEN_LOOKALIKE_SCENES = 12
UNSEEN_TOPDOWN_SCENES = 12
UNSEEN_TYPES = list(UNSEEN_BUILDERS)
ALL_DISTRACTOR_TYPES = sorted(OBJECT_BUILDERS) + sorted(UNSEEN_BUILDERS)
# Fetch head views: (height range, horizontal distance range) per tilt.
FETCH_VIEWS = {"oblique": ((0.95, 1.05), (0.85, 1.0)), "standard": ((1.05, 1.2), (0.7, 0.9)),
               "steep": ((1.2, 1.35), (0.6, 0.75))}
TABLE_COLOURS = [(0.92, 0.92, 0.9, 1), (0.2, 0.2, 0.22, 1), (0.55, 0.58, 0.62, 1), (0.45, 0.3, 0.2, 1),
                 (0.7, 0.78, 0.85, 1)]
FLOOR_COLOURS = [(0.35, 0.35, 0.38, 1), (0.5, 0.4, 0.3, 1), (0.75, 0.72, 0.66, 1), (0.22, 0.24, 0.3, 1)]
WALL_COLOURS = [(0.9, 0.89, 0.85, 1), (0.8, 0.75, 0.65, 1), (0.7, 0.72, 0.75, 1), (0.75, 0.82, 0.88, 1)]
BASE_COLOURS = [(0.12, 0.12, 0.13, 1), (0.2, 0.2, 0.22, 1), (0.3, 0.3, 0.32, 1), (0.75, 0.76, 0.78, 1)]


def radius_any(type_name: str, seed: int) -> float:
    """Footprint radius about the origin for an object of either family."""
    if type_name in OBJECT_BUILDERS:
        return footprint_radius(type_name, seed)
    pts = np.vstack([geom_points(g) for g in build_spec(type_name, seed).geoms])
    return float(np.max(np.hypot(pts[:, 0], pts[:, 1])))


def _pick(rng, items):
    return items[int(rng.integers(len(items)))]


def fetch_camera(rng) -> RigCamera:
    """The Fetch head (640×480 Primesense intrinsics) at a sampled tilt and height; robot at x = 0."""
    profile = _pick(rng, list(FETCH_VIEWS))
    (h0, h1), (d0, d1) = FETCH_VIEWS[profile]
    h, d, yaw = float(rng.uniform(h0, h1)), float(rng.uniform(d0, d1)), float(rng.uniform(-0.15, 0.15))
    y0 = float(rng.uniform(-0.05, 0.05))
    target = (d * math.cos(yaw), y0 + d * math.sin(yaw), TABLE_TOP + float(rng.uniform(0.0, 0.05)))
    return RigCamera("fetch-head", profile, (0.0, y0, h), target)


def realsense_topdown(rng, look_xy) -> RigCamera:
    """A RealSense-like colour-aligned depth camera 0.7–0.9 m above the table, looking nearly straight down,
    the robot at the bottom of the image."""
    hz, tilt, yaw = float(rng.uniform(0.7, 0.9)), float(rng.uniform(0.0, 0.2)), float(rng.uniform(-0.35, 0.35))
    back = hz * math.tan(tilt)
    pos = (look_xy[0] - back * math.cos(yaw), look_xy[1] - back * math.sin(yaw), TABLE_TOP + hz)
    fx = float(rng.uniform(905, 915))
    return RigCamera("realsense-d4xx", "top-down", pos, (look_xy[0], look_xy[1], TABLE_TOP),
                     (-math.cos(yaw), -math.sin(yaw), 0.0), fx=fx, fy=fx * float(1 + rng.uniform(-0.003, 0.003)),
                     cx=640 + float(rng.uniform(-4, 4)), cy=360 + float(rng.uniform(-4, 4)), width=1280, height=720)


def sample_backdrop(rng, cam: RigCamera, placements: list[Placement], radii: list[float]) -> Backdrop:
    """A table just large enough for the objects plus a margin (so the floor often shows), and sometimes
    a wall behind it and the robot's base in front of it, placed where the camera sees it."""
    topdown = cam.model != "fetch-head"
    x_lo = min(p.x - r for p, r in zip(placements, radii))
    x_hi = max(p.x + r for p, r in zip(placements, radii))
    y_lo = min(p.y - r for p, r in zip(placements, radii))
    y_hi = max(p.y + r for p, r in zip(placements, radii))
    near = x_lo - float(rng.uniform(0.03, 0.12) if topdown else rng.uniform(0.06, 0.3))
    far = x_hi + float(rng.uniform(0.08, 0.4))
    left, right = y_lo - float(rng.uniform(0.06, 0.4)), y_hi + float(rng.uniform(0.06, 0.4))
    bd = Backdrop(table_center=((near + far) / 2, (left + right) / 2), table_half=((far - near) / 2, (right - left) / 2),
                  table_rgba=None if rng.random() < 0.35 else _pick(rng, TABLE_COLOURS),
                  floor_rgba=_pick(rng, FLOOR_COLOURS), floor_tiles=bool(rng.random() < 0.3),
                  light_pos=(float(rng.uniform(0.2, 1.2)), float(rng.uniform(-0.8, 0.8)), float(rng.uniform(2.0, 2.8))),
                  light_diffuse=float(rng.uniform(0.45, 0.75)), ambient=float(rng.uniform(0.25, 0.42)))
    bd.wall_rgba = _pick(rng, WALL_COLOURS)
    if rng.random() < (0.2 if topdown else 0.45):
        bd.wall_x = far + float(rng.uniform(0.0, 0.35))
    elif not topdown:
        bd.room_x = float(rng.uniform(2.6, 3.8))
    if rng.random() < (0.6 if topdown else 0.45):
        top = float(rng.uniform(0.35, 0.7)) if topdown else float(rng.uniform(0.5, 0.7))
        front_max = near - 0.02
        if topdown:
            front_min = front_max - 0.1
        else:  # the lowest ray of the view must reach the base's top before its front edge
            pos, tgt = np.asarray(cam.pos), np.asarray(cam.target)
            dep = math.atan2(pos[2] - tgt[2], math.hypot(*(tgt[:2] - pos[:2])))
            low = dep + math.atan((cam.height / 2) / cam.fy)
            front_min = pos[0] + (pos[2] - top) / math.tan(min(low, 1.5)) + 0.03
        if front_min < front_max:
            bd.base = "cylinder" if rng.random() < 0.5 else "box"
            bd.base_front_x = float(rng.uniform(front_min, front_max))
            bd.base_top, bd.base_radius = top, float(rng.uniform(0.26, 0.32))
            bd.base_y = float(cam.pos[1] + rng.uniform(-0.05, 0.05))
            bd.base_rgba = _pick(rng, BASE_COLOURS)
    return bd


def _spread(rng, target: Placement, target_r: float, kinds: list[str], n: int, cam_x_dir: float,
            x_span: float, y_span: float, occluder: bool):
    """Distractors around a target, none overlapping; optionally the first stands in front of it."""
    placements, radii = [target], [target_r]
    attempts = 0
    while len(placements) < 1 + n and attempts < 600:
        attempts += 1
        kind = _pick(rng, kinds)
        s = int(rng.integers(1 << 30))
        r = radius_any(kind, s)
        if occluder and len(placements) == 1:
            x = target.x - cam_x_dir * (target_r + r + float(rng.uniform(0.01, 0.05)))
            y = target.y + float(rng.choice([-1, 1])) * float(rng.uniform(0.03, 0.07))
        else:
            x = target.x + float(rng.uniform(-x_span, x_span))
            y = target.y + float(rng.uniform(-y_span, y_span))
        if any(math.hypot(x - p.x, y - p.y) < r + rp + 0.01 for p, rp in zip(placements, radii)):
            continue
        placements.append(Placement(kind, s, x, y, float(rng.uniform(-math.pi, math.pi))))
        radii.append(r)
    return placements, radii


def unseen_scene(scene_id: str, kind: str, type_name: str, seed: int) -> SceneSpec:
    """A scene of the unseen suite: `kind` is single | clutter | lookalike | topdown; instance 0 is the target."""
    rng = np.random.default_rng(seed)
    if kind == "topdown":
        look = (float(rng.uniform(0.6, 0.85)), float(rng.uniform(-0.1, 0.1)))
        cam = realsense_topdown(rng, look)
        centre = look
    else:
        cam = fetch_camera(rng)
        centre = (cam.target[0], cam.target[1])
    t_seed = int(rng.integers(1 << 30))
    back = 0.06 if kind == "clutter" else 0.0
    target = Placement(type_name, t_seed, centre[0] + back + float(rng.uniform(-0.03, 0.03)),
                       centre[1] + float(rng.uniform(-0.04, 0.04)), _yaw(rng, type_name, t_seed))
    r0 = radius_any(type_name, t_seed)
    kinds = [t for t in ALL_DISTRACTOR_TYPES if t != type_name]
    if kind == "clutter":
        placements, radii = _spread(rng, target, r0, kinds, int(rng.integers(2, 6)), 1.0, 0.2 + 0.3 * r0,
                                    0.28 + 0.8 * r0, True)
    elif kind == "topdown":
        placements, radii = _spread(rng, target, r0, kinds, int(_pick(rng, [0, 0, 1, 2])), 1.0, 0.15, 0.25, False)
    elif kind == "lookalike":
        n = int(rng.integers(2, 4))
        seeds = [t_seed]
        while len(seeds) < n:  # similar size: footprints within 20 % of the first
            s = int(rng.integers(1 << 30))
            if abs(radius_any(type_name, s) / r0 - 1) <= 0.2:
                seeds.append(s)
        rs = [radius_any(type_name, s) for s in seeds]
        gaps = [float(rng.uniform(0.03, 0.08)) for _ in range(n - 1)]
        width = 2 * sum(rs) + sum(gaps)
        y = centre[1] + width / 2
        placements, radii = [], []
        for k, (s, r) in enumerate(zip(seeds, rs)):
            y -= r
            placements.append(Placement(type_name, s, centre[0] + float(rng.uniform(-0.03, 0.03)), y,
                                        _yaw(rng, type_name, s)))
            radii.append(r)
            y -= r + (gaps[k] if k < n - 1 else 0)
        # The named target is instance 0 wherever it stands; shuffle so it is not always the leftmost.
        order = [0] + list(rng.permutation(np.arange(1, n)))
        placements = [placements[i] for i in order]
        radii = [radii[i] for i in order]
    else:
        placements, radii = [target], [r0]
    return SceneSpec(scene_id, placements, cam, sample_backdrop(rng, cam, placements, radii))


def _on_table(world: World, instance: int) -> bool:
    T = world.object_pose(instance)
    bd = world.scene.backdrop
    (cx, cy), (hx, hy) = bd.table_center, bd.table_half
    return (abs(T[2, 3] - TABLE_TOP) < 0.05 and abs(T[0, 3] - cx) < hx - 0.01 and abs(T[1, 3] - cy) < hy - 0.01)


def _unseen_ok(world: World, render: Render, kind: str, task: Task, instances: list[int]) -> bool:
    scale = render.labels.size / (640 * 480)
    if not all(_on_table(world, i) for i in range(len(world.specs))):
        return False
    totals = []
    for i in instances:
        visible = _part_pixels(render, world, i)
        if any(visible.get(p, 0) < 30 * scale for p in task.desirable):
            return False
        if any(visible.get(p, 0) < 3 * scale for p in task.undesirable):
            return False
        totals.append(sum(visible.values()))
    if min(totals) < 300 * scale or min(totals) < 0.4 * max(totals):
        return False
    if kind == "clutter":
        if len(world.specs) < 3:  # 2–5 distractors
            return False
        alone = world.render(hide_instances=tuple(range(1, len(world.specs))))
        unoccluded = sum(_part_pixels(alone, world, 0).values())
        if unoccluded == 0 or not 0.03 <= 1 - totals[0] / unoccluded <= 0.6:
            return False
    return True


def _unseen_jobs(limit: int | None = None) -> list[tuple[str, str, str, Task]]:
    """(kind, scene id, type, task) for every scene of the unseen suite, in a fixed order."""
    jobs = []
    n = 0
    for t in UNSEEN_TYPES:
        for j, task in enumerate(UNSEEN_TASKS[t]):
            jobs.append(("single", f"single-{n:02d}-{t.replace(' ', '_')}-{j}", t, task))
            n += 1
    for n in range(UNSEEN_CLUTTER_SCENES):
        t = UNSEEN_TYPES[(n * 8 + 1) % len(UNSEEN_TYPES)]
        task = UNSEEN_TASKS[t][n % len(UNSEEN_TASKS[t])]
        jobs.append(("clutter", f"clutter-{n:02d}-{t.replace(' ', '_')}", t, task))
    for n in range(UNSEEN_LOOKALIKE_SCENES):
        t = UNSEEN_TYPES[(n * 7 + 3) % len(UNSEEN_TYPES)]
        task = UNSEEN_TASKS[t][(n // 2) % len(UNSEEN_TASKS[t])]
        jobs.append(("lookalike", f"lookalike-{n:02d}-{t.replace(' ', '_')}", t, task))
    for n in range(UNSEEN_TOPDOWN_SCENES):
        t, j = TOPDOWN_TASKS[n % len(TOPDOWN_TASKS)]
        jobs.append(("topdown", f"topdown-{n:02d}-{t.replace(' ', '_')}", t, UNSEEN_TASKS[t][j]))
    if limit is not None:
        per_kind: dict[str, int] = {}
        kept = []
        for job in jobs:
            per_kind[job[0]] = per_kind.get(job[0], 0) + 1
            if per_kind[job[0]] <= limit:
                kept.append(job)
        jobs = kept
    return jobs


def build_unseen_scene(scene_id: str, kind: str, type_name: str, task: Task, seed: int, tries: int = 30):
    """(world, render, used seed, instances) of the first valid layout from `seed` on."""
    for k in range(tries):
        used = seed + 7919 * k
        spec = unseen_scene(scene_id, kind, type_name, used)
        world = World(spec)
        instances = [i for i, p in enumerate(spec.placements) if p.type == type_name] if kind == "lookalike" else [0]
        render = world.render()
        if _unseen_ok(world, render, kind, task, instances):
            return world, render, used, instances
        world.close()
    raise RuntimeError(f"no valid layout for {scene_id} after {tries} tries")


def build_unseen_suite(out: Path, seed: int = 0, depth_noise: bool = True, progress=None,
                       limit: int | None = None) -> list[Trial]:
    """Render the unseen suite into `out` (same layout as the public one); `limit` keeps the first N scenes
    of each kind (for tests). Nothing here was used to tune the knowledge base, the part rules or the
    calibration: freeze a build and report on it before tuning anything on other seeds."""
    out = Path(out)
    (out / "scenes").mkdir(parents=True, exist_ok=True)
    jobs = _unseen_jobs(limit)
    trials: list[Trial] = []
    for k, (kind, scene_id, type_name, task) in enumerate(jobs):
        scene_seed = seed * 100003 + zlib.crc32(scene_id.encode()) % 100000  # a partial build makes the same scenes
        world, render, used, instances = build_unseen_scene(scene_id, kind, type_name, task, scene_seed)
        cam = world.scene.camera
        send_pose = kind != "topdown"
        extra = {"family": "unseen", "kind": kind, "sensor": "realsense-d4xx" if kind == "topdown" else "structured-light",
                 "camera_model": cam.model, "camera_profile": cam.profile, "send_pose": send_pose,
                 "background_pixels": world.geom_pixels(render)}
        write_scene(out / "scenes" / scene_id, world, render, depth_noise, used, extra["sensor"], extra)
        world.close()
        trials.append(Trial(f"{scene_id}-t0", kind, scene_id, 0, task.text, task.object, list(task.desirable),
                            list(task.undesirable), send_pose, instances if kind == "lookalike" else []))
        if progress:
            progress(k + 1, len(jobs))
    (out / "suite.json").write_text(json.dumps({
        "name": "unseen", "family": "unseen", "seed": seed, "depth_noise": depth_noise, "types": UNSEEN_TYPES,
        "trials": [asdict(t) for t in trials]}, indent=1))
    return trials
