"""Proposers on the simulated suite's single-object scenes, without a task heatmap.

Run: .venv/bin/python bench/bench_proposers.py --suite runs/suite [--proposers antipodal contact-graspnet]
Per proposer: scenes with ≥ 1 grasp whose contact lies on the target (within 1 cm of its points),
the lift rate of its top-scored grasp in the MuJoCo executor, and the median proposal time.
"""
import argparse
import time

import numpy as np

from grasp_proposer.registry import make_proposer
from ovalgrasp.camera import backproject
from sim.suite import load_scene, load_trials


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--suite", required=True)
    parser.add_argument("--proposers", nargs="+", default=["antipodal", "contact-graspnet"])
    args = parser.parse_args()
    _, trials = load_trials(args.suite)
    scenes = sorted({t.scene for t in trials if t.kind == "single"})
    print(f"{len(scenes)} single-object scenes")
    for name in args.proposers:
        proposer = make_proposer(name)
        on_target, lifted, times = [], [], []
        for scene_id in scenes:
            scene = load_scene(f"{args.suite}/scenes/{scene_id}")
            t = time.perf_counter()
            grasps = proposer.propose(scene.depth, scene.intrinsics, scene.T_world_cam)
            times.append(time.perf_counter() - t)
            obj, _ = backproject(scene.depth, scene.intrinsics, scene.object_mask(0))
            if len(grasps) == 0:
                on_target.append(False)
                lifted.append(False)
                continue
            d = np.min(np.linalg.norm(grasps.contacts[:, None, :] - obj[None, ::4, :], axis=2), axis=1)
            on_target.append(bool((d < 0.01).any()))
            world = scene.world()
            lifted.append(world.execute_grasp(grasps.poses[0], 0, float(min(grasps.widths[0], 0.1))).lifted)
            world.close()
        print(f"{name:17s} scenes with a grasp on the target {100 * np.mean(on_target):.1f}%  "
              f"top-1 lift {100 * np.mean(lifted):.1f}%  propose p50 {np.median(times):.2f} s")


if __name__ == "__main__":
    main()
