"""Segmentation quality on the simulated suite: mean IoU per part type, object IoU, a reliability table
of confidences, latency per 640×480 frame; optionally the plumbing cost of each tiny transformers backend.

Run: .venv/bin/python bench/bench_segmenter.py --suite runs/suite [--backend geometric|ground-truth] [--tiny]
A mask is "right" when its IoU with the target's visible ground-truth part is ≥ 0.5; the reliability
table bins confidences and compares each bin's mean confidence with how often its masks are right.
"""
import argparse
import json
import tempfile
import time
from collections import defaultdict
from pathlib import Path

import numpy as np

from ovalgrasp.types import Frame
from sim.suite import load_scene, load_trials

BINS = [0.0, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0001]


def iou(a: np.ndarray, b: np.ndarray) -> float:
    union = (a | b).sum()
    return float((a & b).sum() / union) if union else 0.0


def trial_frame(scene, trial) -> Frame:
    """The frame as a client sends it: without the camera pose where the trial says so (top-down views)."""
    return Frame(scene.rgb, scene.depth, scene.intrinsics,
                 scene.T_world_cam if getattr(trial, "send_pose", True) else None)


def known_type(name: str) -> str:
    """The knowledge-base type a suite's object type is (another family may spell it differently)."""
    from ovalgrasp.knowledge import load_knowledge_base
    return load_knowledge_base().type_named(name) or name


def evaluate(make_backend, suite: Path, kinds: list[str]):
    _, trials = load_trials(suite)
    trials = [t for t in trials if t.kind in kinds]
    per_part, per_object, samples, times = defaultdict(list), defaultdict(list), [], []
    for t in trials:
        scene = load_scene(suite / "scenes" / t.scene)
        frame = trial_frame(scene, t)
        backend = make_backend(scene)
        start = time.perf_counter()
        seg = backend.segment(frame, known_type(t.object), list(t.desirable), list(t.undesirable))
        times.append(time.perf_counter() - start)
        gt_object = scene.object_mask(t.target)
        per_object[t.kind].append(iou(seg.object.mask, gt_object) if seg.object.found else 0.0)
        if seg.object.found:
            samples.append((seg.object.confidence, per_object[t.kind][-1] >= 0.5, "object"))
        for p in seg.parts:
            gt = scene.part_mask(t.target, p.name)
            if gt.sum() == 0:
                continue  # not visible in this view: nothing to score
            value = iou(p.mask, gt) if p.found else 0.0
            per_part[f"{t.object}/{p.name}"].append(value)
            if p.found:
                samples.append((p.confidence, value >= 0.5, p.name))
    return per_part, per_object, samples, times


def reliability(samples):
    conf = np.array([s[0] for s in samples])
    right = np.array([s[1] for s in samples], float)
    rows, ece = [], 0.0
    for lo, hi in zip(BINS[:-1], BINS[1:]):
        sel = (conf >= lo) & (conf < hi)
        if sel.any():
            rows.append((lo, min(hi, 1.0), int(sel.sum()), float(conf[sel].mean()), float(right[sel].mean())))
            ece += sel.sum() / len(conf) * abs(conf[sel].mean() - right[sel].mean())
    return rows, ece


def clutter_target_choice(suite: Path):
    """Cluttered scenes: is the chosen object the trial's target (task words only)? Then every object of
    those scenes asked for by its type, without and with its colour word ("the red kettle", the colour read
    off its ground-truth pixels); and does a colour no object has give "not found"?"""
    from ovalgrasp.colours import COLOURS, colour_share
    from segmenter.geometric import GeometricSegmenter
    _, trials = load_trials(suite)
    g = GeometricSegmenter()
    targets = n_targets = plain = coloured = asked = absent_ok = absent_n = 0

    def on(frame, obj, mask, attributes=(), parts=()):
        seg = g.segment(frame, obj, list(parts), [], attributes)
        return seg.object.found and (seg.object.mask & mask).sum() > 0.5 * seg.object.mask.sum()
    for t in (t for t in trials if t.kind == "clutter"):
        scene = load_scene(suite / "scenes" / t.scene)
        frame = Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam)
        n_targets += 1
        targets += on(frame, t.object, scene.object_mask(t.target), parts=t.desirable)
        for j, placement in enumerate(scene.meta["placements"]):
            obj, mask = placement["type"].replace("_", " "), scene.object_mask(j)
            if mask.sum() < 200 or obj not in g.kb.objects:
                continue
            colour = max(COLOURS, key=lambda c: colour_share(scene.rgb, mask, c))
            asked += 1
            plain += on(frame, obj, mask)
            coloured += on(frame, obj, mask, (colour,))
        missing = [c for c in COLOURS if colour_share(scene.rgb, scene.labels > 0, c) < 0.005]
        if missing:
            absent_n += 1
            absent_ok += not g.segment(frame, t.object, list(t.desirable), [], (missing[0],)).object.found
    print(f"clutter: the target chosen in {targets}/{n_targets} trials; every object asked for by its type: "
          f"{plain}/{asked} right, {coloured}/{asked} with its colour word; a colour absent from the scene → "
          f"not found in {absent_ok}/{absent_n}")


def tiny_latency(suite: Path, runs: int = 5):
    from segmenter.registry import make_segmenter
    from segmenter.tiny_models import build_all
    _, trials = load_trials(suite)
    scene = load_scene(suite / "scenes" / trials[0].scene)
    frame = Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam)
    with tempfile.TemporaryDirectory() as tmp:
        tiny = build_all(Path(tmp))
        configs = {"owlv2-sam": {"detector": str(tiny["owlv2"]), "sam": str(tiny["sam"])},
                   "grounding-dino-sam": {"detector": str(tiny["grounding-dino"]), "sam": str(tiny["sam"])},
                   "clipseg": {"model": str(tiny["clipseg"])}}
        for name, kwargs in configs.items():
            backend = make_segmenter(name, **kwargs)
            backend.warm()
            times = []
            for _ in range(runs):
                s = time.perf_counter()
                backend.segment(frame, trials[0].object, list(trials[0].desirable), list(trials[0].undesirable))
                times.append(time.perf_counter() - s)
            print(f"tiny {name}: p50 {np.median(times) * 1e3:.1f} ms per 640×480 frame "
                  f"({1 + len(trials[0].desirable) + len(trials[0].undesirable)} phrases; plumbing only)")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--suite", type=Path, required=True)
    parser.add_argument("--backend", default="geometric", choices=["geometric", "ground-truth"])
    parser.add_argument("--kinds", nargs="+", default=["single", "clutter", "visual", "topdown"])
    parser.add_argument("--tiny", action="store_true", help="also time the tiny transformers backends")
    parser.add_argument("--json", type=Path, help="write the samples (confidence, right, part) here")
    args = parser.parse_args()
    if args.backend == "geometric":
        from segmenter.geometric import GeometricSegmenter
        shared = GeometricSegmenter()
        make = lambda scene: shared  # noqa: E731
    else:
        from sim.ground_truth import GroundTruthSegmenter
        make = GroundTruthSegmenter
    per_part, per_object, samples, times = evaluate(make, args.suite, args.kinds)
    print(f"{args.backend} segmenter on {args.suite} ({', '.join(args.kinds)})")
    print(f"latency p50 {np.median(times):.3f} s, max {np.max(times):.3f} s per frame")
    for kind, values in per_object.items():
        print(f"object IoU ({kind}): mean {np.mean(values):.3f} over {len(values)} trials")
    by_type = defaultdict(list)
    for key, values in per_part.items():
        by_type[key.split("/")[1]].extend(values)
    print("mean IoU per part type (visible parts; not found = 0):")
    for part, values in sorted(by_type.items(), key=lambda kv: -len(kv[1])):
        print(f"  {part:14s} {np.mean(values):.3f}  (n={len(values)})")
    rows, ece = reliability(samples)
    print("reliability (a mask is right when IoU ≥ 0.5):")
    print("  confidence bin   n    mean confidence   right")
    for lo, hi, n, c, r in rows:
        print(f"  [{lo:.1f}, {hi:.1f})  {n:4d}   {c:.3f}             {r:.3f}")
    print(f"  expected calibration error {ece:.3f} over {len(samples)} masks")
    if args.json:
        args.json.write_text(json.dumps([[float(c), bool(r), p] for c, r, p in samples]))
    if args.backend == "geometric" and "clutter" in args.kinds:
        clutter_target_choice(args.suite)
    if args.tiny:
        tiny_latency(args.suite)


if __name__ == "__main__":
    main()
