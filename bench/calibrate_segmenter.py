"""Fit the geometric segmenter's confidence calibration on a simulated suite (build it with another seed
than the suite you report on: `ovalgrasp sim build-suite --out runs/suite-seed1 --seed 1`).

Run: .venv/bin/python bench/calibrate_segmenter.py --suite runs/suite-seed1 \
         --out services/segmenter/segmenter/data/geometric_calibration.json
Then measure on the other suite: bench/bench_segmenter.py --suite runs/suite (its reliability table).
"""
import argparse
from pathlib import Path

from bench_segmenter import iou  # the same "right mask" measure the reliability table uses
from ovalgrasp.types import Frame
from segmenter.calibration import fit
from segmenter.geometric import GeometricSegmenter
from sim.suite import load_scene, load_trials


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--suite", type=Path, required=True)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    name, trials = load_trials(args.suite)
    g = GeometricSegmenter()
    parts, objects = [], []
    for t in trials:
        scene = load_scene(args.suite / "scenes" / t.scene)
        frame = Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam)
        seg, evidence = g.segment_with_evidence(frame, t.object, list(t.desirable), list(t.undesirable))
        if seg.object.found:
            objects.append((evidence["object_margin"], iou(seg.object.mask, scene.object_mask(t.target)) >= 0.5))
        for p in seg.parts:
            gt = scene.part_mask(t.target, p.name)
            if p.found and gt.any():
                kind, pixels = evidence["parts"][p.name]
                parts.append((kind, pixels, iou(p.mask, gt) >= 0.5))
    calibration = fit(parts, objects, f"{name} ({args.suite.name}, {len(trials)} trials)")
    calibration.save(args.out)
    print(f"fitted on {len(parts)} part masks and {len(objects)} object masks → {args.out}")
    print(calibration)


if __name__ == "__main__":
    main()
