"""The public evaluation suite: scenes rendered to disk in the wire formats, and the trials over them.

Layout of a suite folder:
    suite.json                      name, seed, trials [{id, kind, scene, target, task, object, desirable, undesirable}]
    scenes/<id>/rgb.png             uint8 RGB
    scenes/<id>/depth.png           uint16 millimetres (0 = no reading), sensor noise applied when enabled
    scenes/<id>/labels.png          uint16 part labels (0 = background; see scene.json "labels")
    scenes/<id>/intrinsics.json     fx, fy, cx, cy, width, height
    scenes/<id>/camera_pose.json    {"T_world_cam": 4×4} optical camera → world (z up)
    scenes/<id>/scene.json          placements, camera, settled state, label table (to replay in MuJoCo)
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import cv2
import numpy as np

from ovalgrasp.camera import Intrinsics
from ovalgrasp.codecs import encode_depth_png, encode_png

from .objects import build_object
from .sensor import noisy_depth
from .tasks import SINGLE_OBJECT_TYPES, TASKS, VISUAL_TASKS, Task
from .world import CameraSpec, Placement, Render, SceneSpec, World

CLUTTER_SCENES = 15
DISTRACTOR_TYPES = sorted(TASKS)


@dataclass
class Trial:
    id: str
    kind: str  # single | clutter | visual
    scene: str
    target: int  # instance index of the target object in the scene
    task: str
    object: str
    desirable: list[str]
    undesirable: list[str]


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
    lo, hi = build_object(type_name, seed).yaw_range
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


def write_scene(folder: Path, world: World, render: Render, depth_noise: bool, seed: int) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    depth = noisy_depth(render.depth, np.random.default_rng(seed)) if depth_noise else render.depth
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
    (out / "suite.json").write_text(json.dumps({"name": "public", "seed": seed, "depth_noise": depth_noise,
                                                "trials": [asdict(t) for t in trials]}, indent=1))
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
        spec = SceneSpec(self.meta["scene_id"], [Placement(**p) for p in self.meta["placements"]],
                         CameraSpec(**self.meta["camera"]))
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
