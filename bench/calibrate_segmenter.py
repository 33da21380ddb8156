"""Fit the geometric segmenter's confidence calibration on a simulated suite (build it with another seed
than the suite you report on: `ovalgrasp sim build-suite --out runs/suite-seed1 --seed 1`).

Run: .venv/bin/python bench/calibrate_segmenter.py --suite runs/suite-seed1 runs/unseen-seed1 \
         --out services/segmenter/segmenter/data/geometric_calibration.json   (several families at once)
Then measure on the other suite: bench/bench_segmenter.py --suite runs/suite (its reliability table).
"""
import argparse
from pathlib import Path

from bench_segmenter import iou, known_type, trial_frame  # the same measures the reliability table uses
from segmenter.calibration import fit
from segmenter.geometric import GeometricSegmenter
from sim.suite import load_scene, load_trials


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--suite", type=Path, required=True, nargs="+", help="one or more suites (families)")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    g = GeometricSegmenter()
    parts, objects, names, count = [], [], [], 0
    for suite in args.suite:
        name, trials = load_trials(suite)
        trials = [t for t in trials if t.kind != "lookalike"]  # no single right object to score against
        names.append(f"{name} ({suite.name})")
        count += len(trials)
        for t in trials:
            scene = load_scene(suite / "scenes" / t.scene)
            _collect(g, scene, t, parts, objects)
    calibration = fit(parts, objects, f"{' + '.join(names)}, {count} trials")
    calibration.save(args.out)
    print(f"fitted on {len(parts)} part masks and {len(objects)} object masks → {args.out}")
    print(calibration)


def _collect(g, scene, t, parts, objects):
    """The trial's raw evidence and whether each mask is right (IoU ≥ 0.5)."""
    seg, evidence = g.segment_with_evidence(trial_frame(scene, t), known_type(t.object), list(t.desirable),
                                            list(t.undesirable))
    tuned = evidence["tuned"]
    if seg.object.found:
        objects.append((evidence["object_margin"], tuned, iou(seg.object.mask, scene.object_mask(t.target)) >= 0.5))
    for p in seg.parts:
        gt = scene.part_mask(t.target, p.name)
        if p.found and gt.any():
            kind, pixels = evidence["parts"][p.name]
            parts.append((kind, pixels, tuned, iou(p.mask, gt) >= 0.5))


if __name__ == "__main__":
    main()
