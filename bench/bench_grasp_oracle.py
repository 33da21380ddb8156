"""How much of #15's gap is ranking: the top K candidates of each trial executed, in the scorer's order, under both
physics settings. Prints the top pick's grasp success beside the share of trials where any of the top K succeeds
(what a perfect ranking of the same candidates would reach), and why the top pick failed.

Run: .venv/bin/python bench/bench_grasp_oracle.py --suite runs/suite-s1 [--top 25] [--kinds single visual]
(tune on a suite built with another seed, `ovalgrasp sim build-suite --family public --seed 1 --out runs/suite-s1`;
about 4 s per trial at --top 25 on 2 cores).
"""
import argparse
from collections import Counter
from pathlib import Path

import numpy as np

from ovalgrasp.gripper import MAX_OPENING
from sim.evaluate import InProcessRunner, held_by_the_right_part
from sim.suite import load_scene, load_trials
from sim.world import DEFAULT_PHYSICS, STRICT_PHYSICS


def why(outcome, trial) -> str:
    """The top pick's failure, in a few words."""
    touched = set(outcome.touched_parts)
    if touched & set(trial.undesirable) or (touched and not touched & set(trial.desirable)):
        return "touched a part it should not"
    if "not lifted" in outcome.reason:
        return "on the right part, slipped (not lifted)"
    return outcome.reason.split(" (")[0] or "other"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--suite", type=Path, required=True)
    parser.add_argument("--top", type=int, default=25, help="candidates executed per trial, best first")
    parser.add_argument("--kinds", nargs="+", default=["single", "visual"])
    args = parser.parse_args()
    name, trials = load_trials(args.suite)
    runner = InProcessRunner()
    top1, best, failures = [], [], Counter()
    for trial in trials:
        if trial.kind not in args.kinds:
            continue
        scene = load_scene(args.suite / "scenes" / trial.scene)
        r = runner.result(scene, trial.task, send_pose=trial.send_pose)
        outcomes = []  # (default, strict) GraspOutcome per executed candidate, in the scorer's order
        for i in r.ranked.order[:args.top]:
            world = scene.world()
            T, width = r.grasps.poses[i], min(float(r.grasps.widths[i]), MAX_OPENING)
            outcomes.append(tuple(world.execute_grasp(T, trial.target, width, physics=p)
                                  for p in (DEFAULT_PHYSICS, STRICT_PHYSICS)))
            world.close()
        held = np.array([[held_by_the_right_part(o, trial) for o in pair] for pair in outcomes], bool).reshape(-1, 2)
        top1.append(held[0] if len(held) else np.zeros(2, bool))
        best.append(held.any(axis=0))
        if not len(held):
            failures["no candidate"] += 1
        elif not held[0, 0]:
            failures[why(outcomes[0][0], trial)] += 1
    top1, best = np.array(top1), np.array(best)
    print(f"suite {name} ({args.suite}), kinds {' '.join(args.kinds)}, {len(top1)} trials, top {args.top} executed")
    print(f"top pick:        grasp {100 * top1[:, 0].mean():.1f}% (strict {100 * top1[:, 1].mean():.1f}%)")
    print(f"any of the top {args.top}: grasp {100 * best[:, 0].mean():.1f}% (strict {100 * best[:, 1].mean():.1f}%)")
    print("top pick's failures:", ", ".join(f"{k} {v}" for k, v in failures.most_common()))


if __name__ == "__main__":
    main()
