"""The paper's scoring beside ours on the same trials: one in-process request per trial (same segmentation, same
candidates), the best grasp picked two ways, each executed under both physics settings.

- paper: S = S_c + S_z alone (OVALGRASP_SCORER_ORDER=paper), as the paper ranks;
- ours: the default scorer (grasps that hold an object point first, then those whose closing box keeps clear of
  undesirable parts, then S);
- veto: ours with OVALGRASP_SCORER_AVOID=veto (a grasp whose fingers would close on a part to avoid is never
  picked; when every candidate would, no grasp: a failed trial here).

Run: .venv/bin/python bench/bench_scoring_modes.py --suite runs/suite [--kinds single visual] [--ground-truth]
Prints part selection (the pick's contact on a desirable part, masks covering ≥ 80%) and grasp success (default /
strict physics) per scoring, over the same trials. --ground-truth scores the simulator's own part masks (the
ceiling the segmenter is not part of).
"""
import argparse
from pathlib import Path

import numpy as np

from ovalgrasp.gripper import MAX_OPENING
from sim.evaluate import (InProcessRunner, contact_part, desirable_coverage, desirable_masks, held_by_the_right_part,
                          part_selected)
from sim.suite import load_scene, load_trials
from sim.world import DEFAULT_PHYSICS, STRICT_PHYSICS


def pick(r, config) -> int | None:
    """The best grasp under another scoring `config` (scorer.core.ScoringConfig), on the same segmentation and
    candidates; None where it selects none."""
    from scorer.core import score_segmented
    if not r.segmentation.object.found or not len(r.grasps):
        return None
    scored, _ = score_segmented(r.segmentation, r.grasps, r.frame.depth, r.frame.intrinsics, config)
    if not len(scored.order) or (config.order == "ours" and scored.z_fallback[scored.order[0]]):
        return None  # as the service answers: no grasp rather than one that holds none of the object
    return int(scored.order[0])


def judge(scene, trial, r, i: int | None, coverage: float) -> tuple[bool, bool, bool]:
    """(part selection, grasp success default, grasp success strict) of candidate i."""
    if i is None:
        return False, False, False
    contact = contact_part(scene, trial.target, r.grasps.contacts[i])
    part_ok = part_selected(trial, r.decomposition.object, coverage, contact)
    world = scene.world()
    T, width = r.grasps.poses[i], min(float(r.grasps.widths[i]), MAX_OPENING)
    held = [held_by_the_right_part(world.execute_grasp(T, trial.target, width, physics=p), trial)
            for p in (DEFAULT_PHYSICS, STRICT_PHYSICS)]
    world.close()
    return part_ok, held[0], held[1]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--suite", type=Path, required=True)
    parser.add_argument("--kinds", nargs="+", default=["single", "visual"])
    parser.add_argument("--ground-truth", action="store_true", help="the simulator's part masks, no segmenter")
    args = parser.parse_args()
    from sim.ground_truth import GroundTruthNoise
    name, trials = load_trials(args.suite)
    runner = InProcessRunner(GroundTruthNoise.parse("") if args.ground_truth else None)
    from scorer.core import ScoringConfig
    if runner.stages.scoring != ScoringConfig():
        parser.error("run with the default scoring settings: 'ours' is the service's default")
    rows = {"paper": [], "ours": [], "veto": []}
    differ = 0
    for trial in trials:
        if trial.kind not in args.kinds:
            continue
        scene = load_scene(args.suite / "scenes" / trial.scene)
        r = runner.result(scene, trial.task, send_pose=getattr(trial, "send_pose", True))
        coverage = desirable_coverage(scene, trial, desirable_masks(r.segmentation))
        picks = {"paper": pick(r, ScoringConfig(order="paper")), "ours": r.selected,
                 "veto": pick(r, ScoringConfig(avoid="veto"))}
        differ += picks["paper"] != picks["ours"]
        for mode, i in picks.items():
            rows[mode].append(judge(scene, trial, r, i, coverage))
    n = len(rows["ours"])
    print(f"suite {name} ({args.suite}), kinds {' '.join(args.kinds)}, {n} trials"
          + (", ground-truth masks" if args.ground_truth else "") + f"; paper's and our picks differ in {differ}")
    print(f"{'scoring':8s} {'part selection':>15s} {'grasp (default)':>16s} {'grasp (strict)':>15s}")
    for mode, rs in rows.items():
        a = np.array(rs, bool).reshape(-1, 3)
        print(f"{mode:8s} {100 * a[:, 0].mean():14.1f}% {100 * a[:, 1].mean():15.1f}% {100 * a[:, 2].mean():14.1f}%")


if __name__ == "__main__":
    main()
