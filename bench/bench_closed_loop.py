"""Closed loop on the simulated suite through the robot bridge's own code path: the simulated head camera →
the orchestrator over HTTP (T_world_cam from the camera pose) → base_link gripper_link poses → safety →
MujocoExecutor → success judged by the gripper → on failure a fresh capture of the scene as the attempt left
it, and the next grasp away from the failed one.

The bridge decides from the gripper alone; this bench judges each attempt with ground truth as sim/evaluate
does: the target lifted ≥ 0.10 m and held by both fingers after the tug, the fingers touched a desirable part
of the target and no undesirable one (clutter trials too, with the trial's target). One run with up to N
attempts gives both figures: a run limited to 1 attempt is exactly its first attempt (same state, same frame).

    MUJOCO_GL=egl .venv/bin/ovalgrasp up --port 8091 &
    .venv/bin/python bench/bench_closed_loop.py --suite runs/suite --url http://127.0.0.1:8091 [--limit 10]
"""
from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

from robot_bridge.loop import ClosedLoop, LoopConfig, OrchestratorPlanner  # noqa: E402
from robot_bridge.sim_backend import MujocoExecutor, SimCamera, SimWorld  # noqa: E402
from sim.suite import load_scene, load_trials  # noqa: E402


class GroundTruthJudge:
    """Watches one execution through the executor's observer (ground truth the bridge never sees)."""

    def __init__(self, target: int):
        self.target = target
        self.reset()

    def reset(self):
        self.rest_z, self.touched, self.other, self.height, self.both_at_end = None, set(), False, 0.0, False

    def observe(self, phase: str, w) -> None:
        if phase == "pre-grasp":
            self.reset()
            self.rest_z = w.object_pose(self.target)[2, 3]
        elif phase == "close":
            for grip, geom in w._gripper_contacts():
                if grip in w._finger_geoms and w._geom_instance[geom] >= 0:
                    if w._geom_instance[geom] == self.target:
                        self.touched.add(w.part_labels[w._geom_label[geom] - 1][1])
                    else:
                        self.other = True
        elif phase == "hold":
            self.height = float(w.object_pose(self.target)[2, 3] - self.rest_z)
            fingers = {g for g, o in w._gripper_contacts() if g in w._finger_geoms
                       and w._geom_instance[o] == self.target}
            self.both_at_end = len(fingers) == 2

    def lifted(self) -> bool:
        return self.height >= 0.10 and self.both_at_end

    def success(self, trial) -> bool:
        return self.lifted() and bool(self.touched & set(trial.desirable)) and not self.touched & set(trial.undesirable)


def run(suite: Path, url: str, attempts: int, kinds: list[str], limit: int | None, out: Path | None) -> dict:
    _, trials = load_trials(suite)
    chosen = []
    for kind in kinds:
        chosen += [t for t in trials if t.kind == kind][:limit]
    planner = OrchestratorPlanner(url, top_k=10)  # as the service (settings.top_k)
    rows = []
    t_start = time.perf_counter()
    for i, trial in enumerate(chosen):
        scene = load_scene(suite / "scenes" / trial.scene)
        sim = SimWorld(scene.world())
        judge = GroundTruthJudge(trial.target)
        per_attempt_gt, details = [], []
        executor = MujocoExecutor(sim, realtime=0.0, observer=judge.observe)

        def on_attempt(a, judge=judge, trial=trial):
            ran = a.outcome in ("success", "failed")
            per_attempt_gt.append(bool(ran and judge.success(trial)))
            details.append({"lifted": bool(ran and judge.lifted()), "touched": sorted(judge.touched)} if ran else None)
            judge.reset()

        # The first capture is the suite's own recorded frame (as sim/evaluate sends it); later ones render the
        # scene as the failed attempt left it.
        loop = ClosedLoop(SimCamera(sim, first=(scene.rgb, scene.depth)), planner, executor, LoopConfig(max_attempts=attempts),
                          on_attempt=on_attempt)
        t0 = time.perf_counter()
        history = loop.run(trial.task, move=True)
        sim.world.close()
        row = {"trial": trial.id, "kind": trial.kind, "task": trial.task,
               "gt_success_1": per_attempt_gt[0] if per_attempt_gt else False,
               "gt_success_n": per_attempt_gt[-1] if per_attempt_gt else False,
               "bridge_success_1": history[0].outcome == "success" if history else False,
               "bridge_success_n": history[-1].outcome == "success" if history else False,
               "attempts": len(history), "outcomes": [a.outcome for a in history],
               "reasons": [a.reason for a in history], "gt": per_attempt_gt, "gt_details": details,
               "seconds": round(time.perf_counter() - t0, 2)}
        rows.append(row)
        print(json.dumps(row), file=sys.stderr, flush=True)
    if out:
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text("".join(json.dumps(r) + "\n" for r in rows))
    summary = {"attempts_max": attempts, "seconds": round(time.perf_counter() - t_start, 1)}
    for kind in kinds:
        rs = [r for r in rows if r["kind"] == kind]
        if not rs:
            continue
        n = len(rs)
        ran = [(a, g) for r in rs for a, g in zip(r["outcomes"], r["gt"]) if a in ("success", "failed")]
        summary[kind] = {
            "trials": n,
            "success_1_attempt": round(100 * sum(r["gt_success_1"] for r in rs) / n, 1),
            f"success_up_to_{attempts}": round(100 * sum(r["gt_success_n"] for r in rs) / n, 1),
            "mean_attempts": round(sum(r["attempts"] for r in rs) / n, 2),
            # how often the gripper's own verdict (gap after lift and tug) agreed with ground truth
            "executions": len(ran),
            "gripper_verdict_agrees": round(100 * sum((a == "success") == g for a, g in ran) / max(1, len(ran)), 1),
            "gripper_says_success_gt_fails": sum(a == "success" and not g for a, g in ran),
            # of those, the object was held and lifted but by the wrong part (the gripper cannot tell parts)
            "of_which_lifted_wrong_part": sum(a == "success" and not g and d["lifted"] for r in rs
                                              for a, g, d in zip(r["outcomes"], r["gt"], r["gt_details"]) if d),
        }
    return summary


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--suite", default="runs/suite")
    ap.add_argument("--url", default="http://127.0.0.1:8091")
    ap.add_argument("--attempts", type=int, default=3)
    ap.add_argument("--kinds", nargs="+", default=["single", "clutter"])
    ap.add_argument("--limit", type=int, default=None, help="first N trials of each kind")
    ap.add_argument("--out", default="runs/closed_loop/trials.jsonl")
    args = ap.parse_args()
    logging.basicConfig(level=logging.WARNING)
    summary = run(Path(args.suite), args.url, args.attempts, args.kinds, args.limit, Path(args.out))
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
