"""Wall time of one grasp trial in the MuJoCo executor (approach, close, lift, hold, shake).

Run: .venv/bin/python bench/bench_executor.py
Builds a few single-object scenes, proposes grasps with the analytic sampler, executes each scene's
top grasp, and prints the median and max wall time per trial and the lift rate.
"""
import time

import numpy as np

from grasp_proposer.antipodal import AntipodalSampler
from sim.tasks import SINGLE_OBJECT_TYPES
from sim.suite import single_scene
from sim.world import World


def main():
    sampler = AntipodalSampler()
    times, lifted = [], []
    for k, kind in enumerate(SINGLE_OBJECT_TYPES):
        world = World(single_scene(f"bench-{k}", kind, 500 + k))
        r = world.render()
        grasps = sampler.propose(r.depth, r.intrinsics, r.T_world_cam)
        for i in range(min(3, len(grasps))):
            t = time.perf_counter()
            outcome = world.execute_grasp(grasps.poses[i], 0, float(grasps.widths[i]))
            times.append(time.perf_counter() - t)
            lifted.append(outcome.lifted)
        world.close()
    print(f"executor trials: {len(times)} over {len(SINGLE_OBJECT_TYPES)} object types")
    print(f"wall time per trial: median {np.median(times):.3f} s, max {np.max(times):.3f} s")
    print(f"lift rate of the sampler's top-3 grasps (no task heatmap): {100 * np.mean(lifted):.1f}%")


if __name__ == "__main__":
    main()
