"""How part selection and grasp success degrade with segmentation quality.

Run: .venv/bin/python bench/segmentation_degradation.py --suite runs/suite [--kinds single]
Evaluates the pipeline with the ground-truth segmenter (sim only) at increasing seeded noise, then the
embedded geometric segmenter, and prints one table row each.
"""
import argparse
import tempfile
from pathlib import Path

from sim.evaluate import InProcessRunner, evaluate
from sim.ground_truth import GroundTruthNoise

LEVELS = [("ground truth", GroundTruthNoise()),
          ("GT, 20% parts dropped", GroundTruthNoise(drop_part=0.2, seed=1)),
          ("GT, eroded 3 px + conf σ 0.2", GroundTruthNoise(morph_px=-3, confidence_sigma=0.2, seed=2)),
          ("GT, dilated 4 px + conf σ 0.3", GroundTruthNoise(morph_px=4, confidence_sigma=0.3, seed=3))]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--suite", required=True)
    parser.add_argument("--kinds", nargs="+", default=["single"])
    args = parser.parse_args()
    rows = []
    for label, noise in [*LEVELS, ("embedded geometric", None)]:
        out = Path(tempfile.mkdtemp())
        s = evaluate(Path(args.suite), InProcessRunner(noise), out, tuple(args.kinds), progress=False,
                     segmenter_label=label)
        rows.append((label, s))
    kinds = args.kinds
    header = " | ".join(f"{k} part sel. | {k} grasp" if k != "clutter" else "clutter part sel." for k in kinds)
    print(f"| segmentation | {header} |")
    for label, s in rows:
        cells = " | ".join(f"{s[f'{k}_part_selection']}% | {s[f'{k}_grasp_success']}%" if k != "clutter"
                           else f"{s['clutter_part_selection']}%" for k in kinds)
        print(f"| {label} | {cells} |")


if __name__ == "__main__":
    main()
