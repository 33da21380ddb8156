"""Scoring throughput: the vectorised scorer vs the per-grasp reference loop (tests/test_scorer.py), and what the
undesirable-points check and the clearance tie-break (its distance transform included) add.

Run: .venv/bin/python bench/bench_scoring.py
"""
import sys
import time
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from test_scorer import reference_score  # noqa: E402

from ovalgrasp.camera import Intrinsics  # noqa: E402
from scorer.core import score_grasps  # noqa: E402


def main(n_grasps=2000, n_points=4000, repeats=5):
    intr = Intrinsics(554.25, 554.25, 320.5, 240.5, 640, 480)
    rng = np.random.default_rng(0)
    heatmap = rng.uniform(0, 255, (480, 640)).astype(np.float32)
    points = rng.uniform([-0.1, -0.1, 0.8], [0.1, 0.1, 1.0], (n_points, 3))
    poses = np.tile(np.eye(4), (n_grasps, 1, 1))
    poses[:, :3, :3] = Rotation.random(n_grasps, random_state=0).as_matrix()
    poses[:, :3, 3] = rng.uniform([-0.1, -0.1, 0.7], [0.1, 0.1, 0.9], (n_grasps, 3))
    contacts = poses[:, :3, 3] + 0.1 * poses[:, :3, 2]
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        score_grasps(heatmap, intr, poses, contacts, points)
        times.append(time.perf_counter() - t)
    vec = float(np.median(times))
    avoid = points[:, 0] > 0.05  # a quarter of the object on an undesirable part
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        score_grasps(heatmap, intr, poses, contacts, points, avoid=avoid)
        times.append(time.perf_counter() - t)
    checked = float(np.median(times))
    import cv2
    undesirable = np.zeros((480, 640), bool)
    undesirable[:, 400:] = True
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        clearance = np.minimum(cv2.distanceTransform((~undesirable).astype(np.uint8), cv2.DIST_L2, 3), 8.0)
        score_grasps(heatmap, intr, poses, contacts, points, avoid=avoid, clearance=clearance)
        times.append(time.perf_counter() - t)
    cleared = float(np.median(times))
    k = 40  # the reference is slow: time a sample of grasps
    t = time.perf_counter()
    for i in range(k):
        reference_score(heatmap, intr, poses[i], contacts[i], points)
    ref = (time.perf_counter() - t) / k
    print(f"grasps={n_grasps} object_points={n_points}")
    print(f"vectorised: {n_grasps / vec:,.0f} grasps/s ({1e3 * vec / n_grasps:.3f} ms/grasp, median of {repeats})")
    print(f"with the undesirable-points check: {1e3 * checked:.1f} ms vs {1e3 * vec:.1f} ms for all {n_grasps} grasps "
          f"(+{1e3 * (checked - vec):.1f} ms)")
    print(f"… and the clearance tie-break: {1e3 * cleared:.1f} ms (+{1e3 * (cleared - vec):.1f} ms over neither)")
    print(f"reference loop: {1 / ref:,.0f} grasps/s ({1e3 * ref:.2f} ms/grasp)")
    print(f"speed-up: {ref * n_grasps / vec:.0f}x")


if __name__ == "__main__":
    main()
