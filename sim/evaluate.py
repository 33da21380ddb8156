"""Run a pipeline over a suite and measure the paper's metrics against ground truth.

Part selection success: predicted desirable masks cover ≥ 80% of the visible ground-truth desirable
pixels, and the selected grasp's contact lies on a desirable part and on no undesirable one.
Grasp success: the executor lifted the object and the fingers touched a desirable part and no
undesirable one; measured under the default physics (pads μ 1.2, 40 N per finger) and again under a strict
setting (μ 0.5, 20 N: sim.world.STRICT_PHYSICS), so that no figure rests on generous friction.

The unseen suite adds two kinds. `topdown`: scored like `single`, but the frame goes out without a camera
pose (the trial's `send_pose` is false). `lookalike`: several instances of the named type and no word
that tells them apart, so the right answer is "ambiguous"; a trial counts as detected when the response
says `ambiguous: true` (a response without that field counts as not detected).
"""
from __future__ import annotations

import asyncio
import csv
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from ovalgrasp.camera import backproject
from ovalgrasp.gripper import MAX_OPENING

from .suite import SceneOnDisk, Trial, load_scene, load_trials
from .world import STRICT_PHYSICS

COVERAGE = 0.8
CONTACT_RADIUS = 0.02
PAPER = {"single": {"part": 95.0, "grasp": 78.3, "time": 19.86}, "clutter": {"part": 80.0}}


@dataclass
class TrialResult:
    id: str
    kind: str
    task: str
    predicted_object: str
    predicted_desirable: str
    coverage: float
    contact_part: str
    part_selection: bool
    lifted: bool
    touched: str
    grasp_success: bool
    failure: str
    t_decompose: float
    t_segment: float
    t_propose: float
    t_score: float
    t_total: float
    ambiguous: bool = False  # the response said the request was ambiguous
    selected: bool = False  # a grasp was selected
    candidates_on_instances: int = 0  # lookalike: instances whose box a reported candidate box overlaps
    grasp_success_strict: bool = False  # the same grasp, executed under sim.world.STRICT_PHYSICS
    failure_strict: str = ""


def contact_part(scene: SceneOnDisk, instance: int, contact: np.ndarray) -> str:
    """The ground-truth part nearest the contact point (within 2 cm), or '' when none."""
    best, best_d = "", CONTACT_RADIUS
    for entry in scene.meta["labels"]:
        if entry["instance"] != instance:
            continue
        pts, _ = backproject(scene.depth, scene.intrinsics, scene.labels == entry["label"])
        if len(pts):
            d = float(np.min(np.linalg.norm(pts - contact, axis=1)))
            if d < best_d:
                best, best_d = entry["part"], d
    return best


def desirable_coverage(scene: SceneOnDisk, trial: Trial, masks: dict) -> float:
    """Fraction of the visible ground-truth desirable pixels that the predicted desirable masks cover."""
    gt = np.zeros(scene.labels.shape, bool)
    for p in trial.desirable:
        gt |= scene.part_mask(trial.target, p)
    if not gt.any():
        return 1.0
    pred = np.zeros_like(gt)
    for name, m in masks.items():
        pred |= m
    return float((pred & gt).sum() / gt.sum())


def _name_key(name: str) -> str:
    return "".join(ch for ch in (name or "").lower() if ch.isalnum())


def same_object(predicted: str, truth: str) -> bool:
    """The decomposed object names the ground-truth type: the same name up to spaces, hyphens and case, or
    one of the ground truth's own aliases for it (sim/tasks_unseen.OBJECT_ALIASES)."""
    from .tasks_unseen import OBJECT_ALIASES
    key = _name_key(predicted)
    return bool(key) and key in {_name_key(n) for n in (truth, *OBJECT_ALIASES.get(truth, ()))}


def _ambiguity(body: dict | None) -> tuple[bool, list[list[float]]]:
    """(ambiguous?, candidate boxes) from a response, read defensively: absent fields mean "not ambiguous"."""
    body = body or {}
    boxes = []
    for key in ("ambiguous_objects", "candidates"):  # `candidates` is the grasp count in older responses
        if isinstance(body.get(key), list):
            boxes += [c["box"] for c in body[key] if isinstance(c, dict) and "box" in c]
    return bool(body.get("ambiguous", False)), boxes


def _box_iou(a, b) -> float:
    ix = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
    iy = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    inter = ix * iy
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return inter / union if union > 0 else 0.0


def candidates_on_instances(scene: SceneOnDisk, instances: list[int], boxes) -> int:
    """How many of the instances have a candidate box overlapping their ground-truth box (IoU ≥ 0.3)."""
    n = 0
    for i in instances:
        ys, xs = np.nonzero(scene.object_mask(i))
        if len(xs) == 0:
            continue
        gt = [float(xs.min()), float(ys.min()), float(xs.max() + 1), float(ys.max() + 1)]
        n += any(_box_iou(gt, [float(v) for v in b]) >= 0.3 for b in boxes)
    return n


HINTS = ("point", "box", "mask")


def target_hint(scene: SceneOnDisk, instance: int, kind: str):
    """The hint an operator or a detector would give for the target: a click on its most interior visible pixel,
    its visible box, or its visible mask (from the ground truth)."""
    import cv2

    from ovalgrasp.types import TargetHint
    mask = scene.object_mask(instance)
    if kind == "mask":
        return TargetHint(mask=mask)
    ys, xs = np.nonzero(mask)
    if kind == "box":
        return TargetHint(box=(float(xs.min()), float(ys.min()), float(xs.max() + 1), float(ys.max() + 1)))
    inside = cv2.distanceTransform(mask.astype(np.uint8), cv2.DIST_L2, 5)
    v, u = np.unravel_index(int(inside.argmax()), inside.shape)
    return TargetHint(point=(float(u), float(v)))


def _run_trial(runner, scene: SceneOnDisk, trial: Trial, hint: str | None = None):
    """The runner on one trial; the camera pose is withheld when the trial says so; `hint` sends a target hint."""
    extra = {} if getattr(trial, "send_pose", True) else {"send_pose": False}
    if hint:
        extra["target"] = target_hint(scene, trial.target, hint)
    return runner.run(scene, trial.task, **extra)


class InProcessRunner:
    """The pipeline in this process; `ground_truth` swaps in the sim-only ground-truth segmenter."""

    def __init__(self, ground_truth=None):
        from orchestrator.stages import LocalStages
        self.stages = LocalStages()
        self.ground_truth = ground_truth  # GroundTruthNoise, or None for the configured segmenter

    def result(self, scene: SceneOnDisk, task: str, send_pose: bool = True, target=None):
        """The pipeline's GraspResult for the scene's frame."""
        from orchestrator.pipeline import run_pipeline
        from ovalgrasp.types import Frame
        if self.ground_truth is not None:
            from .ground_truth import GroundTruthSegmenter
            self.stages.segmenter = GroundTruthSegmenter(scene, self.ground_truth)
            self.stages.backends["segment"] = self.stages.segmenter.name
        frame = Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam if send_pose else None)
        return asyncio.run(run_pipeline(self.stages, frame, task, target=target))

    def run(self, scene: SceneOnDisk, task: str, send_pose: bool = True, target=None):
        r = self.result(scene, task, send_pose, target)
        body = r.as_json(top_k=1)
        body.setdefault("ambiguous", bool(getattr(r, "ambiguous", False)))
        return body, desirable_masks(r.segmentation), r.heatmap.array


def desirable_masks(seg) -> dict:
    return {p.name: p.mask for p in seg.parts if p.found and p.role == "desirable"}


def _client_target(hint):
    if hint is None:
        return None
    return hint.point if hint.point is not None else hint.box if hint.box is not None else hint.mask


class HttpRunner:
    def __init__(self, url: str):
        from ovalgrasp.client import OvalGraspClient
        self.client = OvalGraspClient(url)

    def run(self, scene: SceneOnDisk, task: str, send_pose: bool = True, target=None):
        import base64

        from ovalgrasp.codecs import decode_mask, decode_png_gray
        folder = scene.folder
        body = self.client.grasp((folder / "rgb.png").read_bytes(), (folder / "depth.png").read_bytes(),
                                 scene.intrinsics.as_dict(), task, scene.T_world_cam if send_pose else None,
                                 {"top_k": 1, "return_masks": True}, target=_client_target(target))
        heatmap = decode_png_gray(self.client.artifact(body["request_id"], "heatmap.png")).astype(np.float32)
        masks = {p["name"]: decode_mask(base64.b64decode(p["mask_png_b64"]), scene.labels.shape)
                 for p in body["parts"] if p["role"] == "desirable" and p["found"]}
        return body, masks, heatmap


def evaluate(suite_dir: Path, runner, out: Path, kinds=("single", "clutter", "visual"), execute: bool = True,
             progress=True, segmenter_label: str = "embedded default", limit: int | None = None,
             hint: str | None = None) -> dict:
    """`kinds=None` evaluates every kind the suite has; `hint` (point | box | mask) sends each trial's target
    as a hint, as an operator's click or a detector would."""
    from tqdm import tqdm
    name, trials = load_trials(suite_dir)
    trials = [t for t in trials if kinds is None or t.kind in kinds][:limit]
    out.mkdir(parents=True, exist_ok=True)
    results: list[TrialResult] = []
    for trial in tqdm(trials, disable=not progress, desc=f"sim eval {name}"):
        scene = load_scene(Path(suite_dir) / "scenes" / trial.scene)
        failure = ""
        try:
            body, masks, heatmap = _run_trial(runner, scene, trial, hint)
        except Exception as exc:  # a failed request is a failed trial, recorded with its reason
            body, masks, heatmap, failure = None, {}, None, f"request failed: {exc}"
        d = (body or {}).get("decomposition", {})
        sel = (body or {}).get("selected_grasp")
        cov = desirable_coverage(scene, trial, masks) if body else 0.0
        cpart = contact_part(scene, trial.target, np.array(sel["contact_m"])) if sel else ""
        part_ok = bool(sel) and part_selected(trial, d.get("object", ""), cov, cpart)
        ambiguous, boxes = _ambiguity(body)
        on_instances = candidates_on_instances(scene, trial.instances, boxes) if trial.kind == "lookalike" else 0
        if trial.kind == "lookalike":  # the right answer is "ambiguous"; a confident pick is wrong
            part_ok = False
            failure = failure or ("" if ambiguous else "not reported ambiguous")
        lifted, touched, grasp_ok, strict_ok, failure_strict = False, [], False, False, ""
        if sel and execute and trial.kind not in ("clutter", "lookalike"):
            world = scene.world()
            T, width = np.array(sel["T_cam_grasp"]), min(sel["width_m"], MAX_OPENING)
            outcome = world.execute_grasp(T, trial.target, width)
            strict = world.execute_grasp(T, trial.target, width, physics=STRICT_PHYSICS)
            world.close()
            lifted, touched = outcome.lifted, outcome.touched_parts
            grasp_ok = held_by_the_right_part(outcome, trial)
            strict_ok = held_by_the_right_part(strict, trial)
            failure = failure or outcome.reason
            failure_strict = strict.reason
        elif not sel and not failure and trial.kind != "lookalike":
            failure = f"no grasp selected ({(body or {}).get('no_grasp_reason') or ('ambiguous' if ambiguous else '?')})"
        t = (body or {}).get("timings_s", {})
        results.append(TrialResult(trial.id, trial.kind, trial.task, d.get("object", ""), "|".join(d.get("desirable", [])),
                                   round(cov, 3), cpart, part_ok, lifted, "|".join(touched), grasp_ok, failure,
                                   t.get("decompose", 0), t.get("segment", 0), t.get("propose", 0), t.get("score", 0),
                                   t.get("total", 0), ambiguous, bool(sel), on_instances, strict_ok, failure_strict))
        ok = ambiguous if trial.kind == "lookalike" else part_ok and (grasp_ok or trial.kind == "clutter")
        if not ok and heatmap is not None:
            _failure_image(out / "failures" / f"{trial.id}.png", scene, heatmap, sel)
    with open(out / "trials.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(asdict(results[0]).keys()))
        writer.writeheader()
        writer.writerows(asdict(r) for r in results)
    summary = summarise(name, results)
    summary["segmenter"] = segmenter_label
    (out / "report.md").write_text(report_markdown(summary))
    return summary


def part_selected(trial: Trial, predicted_object: str, coverage: float, contact: str) -> bool:
    """The paper's part selection for a selected grasp: the right object, its desirable masks covering COVERAGE of
    the visible desirable pixels, the contact on a desirable part and on no undesirable one."""
    return (same_object(predicted_object, trial.object) and coverage >= COVERAGE and contact in trial.desirable
            and contact not in trial.undesirable)


def held_by_the_right_part(outcome, trial: Trial) -> bool:
    touched = set(outcome.touched_parts)
    return outcome.lifted and bool(touched & set(trial.desirable)) and not touched & set(trial.undesirable)


def _failure_image(path: Path, scene: SceneOnDisk, heatmap: np.ndarray, sel) -> None:
    from ovalgrasp.codecs import encode_png

    from ovalgrasp.visualize import draw_gripper, heatmap_overlay
    path.parent.mkdir(parents=True, exist_ok=True)
    img = heatmap_overlay(scene.rgb, heatmap)
    if sel:
        img = draw_gripper(img, np.array(sel["T_cam_grasp"]), sel["width_m"], scene.intrinsics)
    path.write_bytes(encode_png(np.concatenate([scene.rgb, img], axis=1)))


def summarise(name: str, results: list[TrialResult]) -> dict:
    summary = {"suite": name, "trials": len(results)}
    for kind in ("single", "clutter", "visual", "topdown"):
        rs = [r for r in results if r.kind == kind]
        if not rs:
            continue
        summary[f"{kind}_trials"] = len(rs)
        summary[f"{kind}_part_selection"] = round(100 * np.mean([r.part_selection for r in rs]), 1)
        if kind != "clutter":
            summary[f"{kind}_grasp_success"] = round(100 * np.mean([r.grasp_success for r in rs]), 1)
            summary[f"{kind}_grasp_success_strict"] = round(100 * np.mean([r.grasp_success_strict for r in rs]), 1)
        summary[f"{kind}_time_p50_s"] = round(float(np.median([r.t_total for r in rs])), 3)
    rs = [r for r in results if r.kind == "lookalike"]
    if rs:
        summary["lookalike_trials"] = len(rs)
        summary["lookalike_ambiguous"] = round(100 * np.mean([r.ambiguous for r in rs]), 1)
        summary["lookalike_confident_pick"] = round(100 * np.mean([r.selected and not r.ambiguous for r in rs]), 1)
        summary["lookalike_time_p50_s"] = round(float(np.median([r.t_total for r in rs])), 3)
    return summary


def report_markdown(s: dict) -> str:
    lines = [f"# OVAL-Grasp simulated evaluation: suite `{s['suite']}` ({s['trials']} trials)", "",
             "## Table 1: 20 objects × 3 tasks", "",
             "| Method | Segment source | Part selection | Grasp success | Time |", "|---|---|---|---|---|",
             "| GraspGPT (paper) | ground truth | 60.0% | 56.7% | 128.67 s |",
             "| ShapeGrasp (paper) | ground truth | 73.3% | 66.7% | 22.21 s |",
             "| OVAL-Grasp (paper, Fetch) | PartGLEE | 95.0% | 78.3% | 19.86 s |"]
    if "single_trials" in s:
        lines.append(f"| OVAL-Grasp (ours, sim) | {s['segmenter']} | {s['single_part_selection']}% | "
                     f"{s['single_grasp_success']}% (strict physics {s['single_grasp_success_strict']}%) | "
                     f"{s['single_time_p50_s']} s (p50) |")
    lines += ["", "## Table 2: 15 cluttered scenes", "", "| Method | Segment source | Part selection |", "|---|---|---|",
              "| GraspGPT (paper) | ground truth | 26.7% |", "| ShapeGrasp (paper) | ground truth | 46.7% |",
              "| OVAL-Grasp (paper) | PartGLEE | 80.0% |"]
    if "clutter_trials" in s:
        lines.append(f"| OVAL-Grasp (ours, sim) | {s['segmenter']} | {s['clutter_part_selection']}% |")
    if "visual_trials" in s:
        lines += ["", "## Visual-semantic trials (barcode, label)", "",
                  f"Part selection {s['visual_part_selection']}%, grasp success {s['visual_grasp_success']}% "
                  f"(strict physics {s['visual_grasp_success_strict']}%) "
                  f"over {s['visual_trials']} trials."]
    if "topdown_trials" in s:
        lines += ["", "## Top-down 1280×720 frames, sent without a camera pose", "",
                  f"Part selection {s['topdown_part_selection']}%, grasp success {s['topdown_grasp_success']}% "
                  f"(strict physics {s['topdown_grasp_success_strict']}%) "
                  f"over {s['topdown_trials']} trials ({s['topdown_time_p50_s']} s p50)."]
    if "lookalike_trials" in s:
        lines += ["", "## Look-alikes: 2–3 instances of the named type, no word tells them apart", "",
                  f"Reported ambiguous in {s['lookalike_ambiguous']}% of {s['lookalike_trials']} trials; "
                  f"a grasp picked anyway in {s['lookalike_confident_pick']}%."]
    if s["suite"] != "public":
        lines += ["", f"Suite `{s['suite']}` is not the paper's protocol: its objects, cameras and phrasings were not "
                  "used for tuning, and the paper's rows above are for orientation only."]
    return "\n".join(lines) + "\n"


def run_eval_cli(suite: str, out: str, url: str | None, kinds: list[str], no_execute: bool,
                 ground_truth: str | None = None, limit: int | None = None, hint: str | None = None) -> dict:
    from .ground_truth import GroundTruthNoise
    if url and ground_truth is not None:
        raise ValueError("the ground-truth segmenter runs in-process only; drop --url")
    runner = HttpRunner(url) if url else InProcessRunner(
        GroundTruthNoise.parse(ground_truth) if ground_truth is not None else None)
    start = time.time()
    label = "ground truth (sim)" if ground_truth is not None else (f"API at {url}" if url else "embedded default")
    summary = evaluate(Path(suite), runner, Path(out), tuple(kinds) if kinds else None, execute=not no_execute,
                       segmenter_label=label + (f", {hint} hint" if hint else ""), limit=limit, hint=hint)
    summary["wall_s"] = round(time.time() - start, 1)
    return summary
