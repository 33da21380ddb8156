"""End-to-end latency on a suite scene: in-process vs over gRPC (separate processes), serial vs parallel fan-out.

Run: .venv/bin/python bench/bench_latency.py [--runs 10]
Prints the median of each configuration's total time and of each stage.
"""
import argparse
import asyncio
import json
import tempfile
from pathlib import Path

import numpy as np

from orchestrator.pipeline import run_pipeline
from orchestrator.stages import GrpcStages, LocalStages
from ovalgrasp.launcher import start_cluster
from ovalgrasp.types import Frame
from sim.suite import load_scene, single_scene, write_scene
from sim.world import World


def sample_frame() -> Frame:
    folder = Path(tempfile.mkdtemp()) / "scene"
    world = World(single_scene("bench-mug", "mug", 1234))
    write_scene(folder, world, world.render(), depth_noise=True, seed=1)
    s = load_scene(folder)
    return Frame(s.rgb, s.depth, s.intrinsics, s.T_world_cam)


async def measure(stages, frame, parallel, runs):
    totals, per_stage = [], {}
    await run_pipeline(stages, frame, "drink coffee from the mug", parallel=parallel)  # warm-up
    for _ in range(runs):
        r = await run_pipeline(stages, frame, "drink coffee from the mug", parallel=parallel)
        totals.append(r.timings["total"])
        for k, v in r.timings.items():
            per_stage.setdefault(k, []).append(v)
    return float(np.median(totals)), {k: round(float(np.median(v)), 3) for k, v in per_stage.items()}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=10)
    args = parser.parse_args()
    frame = sample_frame()
    rows = []
    local = LocalStages()
    for parallel in (False, True):
        med, stages = asyncio.run(measure(local, frame, parallel, args.runs))
        rows.append(("in-process", "parallel" if parallel else "serial", med, stages))
    cluster = start_cluster()
    try:
        a = cluster.addresses

        async def grpc_run(parallel):
            g = GrpcStages(a["decomposer"], a["segmenter"], a["proposer"], a["scorer"])
            try:
                return await measure(g, frame, parallel, args.runs)
            finally:
                await g.close()
        for parallel in (False, True):
            med, stages = asyncio.run(grpc_run(parallel))
            rows.append(("gRPC", "parallel" if parallel else "serial", med, stages))
    finally:
        cluster.stop()
    print(f"runs per configuration: {args.runs} (median), scene: mug, 640x480")
    for transport, mode, med, stages in rows:
        print(f"{transport:10s} {mode:8s} p50 total {med:.3f} s   stages {json.dumps(stages)}")


if __name__ == "__main__":
    main()
