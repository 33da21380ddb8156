"""How much of #15's gap is ranking: the top K candidates of each trial executed, in the scorer's order, under both
physics settings. Prints the top pick's grasp success beside the share of trials where any of the top K succeeds
(what a perfect ranking of the same candidates would reach), and why the top pick failed.

Run: .venv/bin/python bench/bench_grasp_oracle.py --suite runs/suite-s1 [--top 25] [--kinds single visual]
[--dump runs/holds-s1.npz] (`--dump`: per executed candidate its hold terms from the sampler, the scorer's ranking
keys and both outcomes: the data `bench/fit_hold_quality.py` reads)
(tune on a suite built with another seed, `ovalgrasp sim build-suite --family public --seed 1 --out runs/suite-s1`;
about 4 s per trial at --top 25 on 2 cores).
"""
import argparse
from collections import Counter
from pathlib import Path

import numpy as np

import scorer.core
from grasp_proposer.antipodal import HOLD_TERMS, AntipodalSampler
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


class ExplainedSampler(AntipodalSampler):
    """The sampler, keeping each grasp's hold terms (by its pose's bytes) for the dump."""

    def __init__(self):
        super().__init__()
        self.terms = {}

    def propose(self, depth, intr, T_world_cam=None, object_mask=None):
        grasps, terms = self.propose_explained(depth, intr, T_world_cam, object_mask)
        for i, pose in enumerate(grasps.poses):
            self.terms[pose.tobytes()] = [float(terms[k][i]) for k in HOLD_TERMS]
        return grasps


class ScorerKeys:
    """The scorer's last ranking, as `scorer.core._fewest_held_first` receives it (the order by its keys, the keys,
    the object points each closing box holds), recorded on the way through for the dump."""

    def __init__(self):
        self.last = {}
        self._reorder = scorer.core._fewest_held_first
        scorer.core._fewest_held_first = self

    def __call__(self, order, keys, held, *args, **kwargs):
        self.last = {"order": order.copy(), "keys": [k.copy() for k in keys], "held": held.copy()}
        return self._reorder(order, keys, held, *args, **kwargs)

    def columns(self, i: int) -> list[float]:
        """Grasp i's place in the order by keys (before the fewest-held reorder), whether it is level with the first
        on every key, the points its closing box holds."""
        if not self.last:
            return [-1.0, 0.0, float("nan")]
        order, keys = self.last["order"], self.last["keys"]
        place = np.nonzero(order == i)[0]
        level = all(k[i] <= k[order[0]] + 1e-6 for k in keys)
        return [float(place[0]) if len(place) else -1.0, float(level), float(self.last["held"][i])]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--suite", type=Path, required=True)
    parser.add_argument("--top", type=int, default=25, help="candidates executed per trial, best first")
    parser.add_argument("--kinds", nargs="+", default=["single", "visual"])
    parser.add_argument("--limit", type=int, help="only the first N trials of those kinds")
    parser.add_argument("--dump", type=Path, help="write every executed candidate's terms and outcomes here (.npz)")
    args = parser.parse_args()
    name, trials = load_trials(args.suite)
    runner = InProcessRunner()
    sampler = runner.stages.proposer = ExplainedSampler()
    ranking = ScorerKeys()
    rows = []  # see `columns` below
    top1, best, failures = [], [], Counter()
    chosen = [t for t, trial in enumerate(trials) if trial.kind in args.kinds][:args.limit]
    for t in chosen:
        trial = trials[t]
        scene = load_scene(args.suite / "scenes" / trial.scene)
        sampler.terms.clear()
        ranking.last = {}
        r = runner.result(scene, trial.task, send_pose=trial.send_pose)
        outcomes = []  # (default, strict) GraspOutcome per executed candidate, in the scorer's order
        for i in r.ranked.order[:args.top]:
            world = scene.world()
            T, width = r.grasps.poses[i], min(float(r.grasps.widths[i]), MAX_OPENING)
            outcomes.append(tuple(world.execute_grasp(T, trial.target, width, physics=p)
                                  for p in (DEFAULT_PHYSICS, STRICT_PHYSICS)))
            world.close()
        held = np.array([[held_by_the_right_part(o, trial) for o in pair] for pair in outcomes], bool).reshape(-1, 2)
        for rank, i in enumerate(r.ranked.order[:args.top]):
            terms = sampler.terms.get(r.grasps.poses[i].tobytes(), [np.nan] * len(HOLD_TERMS))
            rows.append([t, rank, i, float(r.grasps.scores[i]), float(r.ranked.total[i]),
                         float(r.ranked.z_fallback[i]), *ranking.columns(i), *held[rank], *terms])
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
    if args.dump:
        columns = ("trial", "rank", "index", "proposer_score", "total", "z_fallback", "keyed_place", "level",
                   "box_points", "held", "held_strict", *HOLD_TERMS)
        np.savez(args.dump, rows=np.array(rows, float).reshape(-1, len(columns)), columns=np.array(columns),
                 kinds=np.array([tr.kind for tr in trials]), objects=np.array([tr.object for tr in trials]))


if __name__ == "__main__":
    main()
