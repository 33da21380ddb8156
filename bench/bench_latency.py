"""End-to-end latency: in-process vs over gRPC (separate processes), serial vs parallel fan-out, on a 640×480
Fetch-head frame (mug) and a 1280×720 top-down RealSense-like frame sent without a camera pose.

Run: .venv/bin/python bench/bench_latency.py [--runs 10] [--baseline main]
Prints the median of each configuration's total time and of each stage. In one process the segmenter and the
proposer share the frame's tabletop lift (`ovalgrasp.geometry.shared_tabletop`); the rows "serial, tabletop
not shared" do the same work as the gRPC stages (each its own), so gRPC serial over them is what transport costs. `--baseline REF` measures that git ref
too, in the same run (a temporary worktree whose packages this script imports in a child process), and adds
its p50 and the ratio baseline / now.
"""
import os

CALLER_ENV = dict(os.environ)  # for the baseline's process: as the caller started this one, before ovalgrasp's defaults

import ovalgrasp  # first, as every service: its math-library thread defaults precede numpy's load
import argparse
import asyncio
import dataclasses
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TASK = "drink coffee from the mug"


def sample_frames() -> dict:
    from ovalgrasp.types import Frame
    from sim.suite import load_scene, single_scene, unseen_scene, write_scene
    from sim.world import World
    frames = {}
    for name, spec, sensor, send_pose in (
            ("mug 640x480", single_scene("bench-mug", "mug", 1234), "structured-light", True),
            ("mug 1280x720 top-down, no pose", unseen_scene("bench-topdown", "topdown", "mug", 1234), "realsense-d4xx",
             False)):
        folder = Path(tempfile.mkdtemp()) / "scene"
        world = World(spec)
        write_scene(folder, world, world.render(), depth_noise=True, seed=1, sensor=sensor)
        world.close()
        s = load_scene(folder)
        # As the HTTP API builds it: with the client's PNG bytes (on a baseline whose Frame has that field).
        sent = {"rgb_encoded": (folder / "rgb.png").read_bytes()} if "rgb_encoded" in Frame.__dataclass_fields__ else {}
        frames[name] = Frame(s.rgb, s.depth, s.intrinsics, s.T_world_cam if send_pose else None, **sent)
    return frames


async def measure(stages, frame, parallel, runs):
    from orchestrator.pipeline import run_pipeline
    totals, per_stage = [], {}
    await run_pipeline(stages, frame, TASK, parallel=parallel)  # warm-up
    for run in range(runs):
        # A new frame per request: the in-process tabletop memo is keyed by the array, and the same array every run
        # would serve every run's lift from the first (it did: 2× too fast); the proposer service keeps the last
        # frames it decoded by content, so over gRPC the same bytes would do the same. One corner value changes.
        depth = frame.depth.copy()
        depth[0, 0] += np.float32(1e-4 * (run + 1))
        request = dataclasses.replace(frame, depth=depth)
        r = await run_pipeline(stages, request, TASK, parallel=parallel)
        totals.append(r.timings["total"])
        for k, v in r.timings.items():
            per_stage.setdefault(k, []).append(v)
    return float(np.median(totals)), {k: round(float(np.median(v)), 3) for k, v in per_stage.items()}


def measure_all(runs: int) -> list[dict]:
    """One row per (frame, transport, fan-out): p50 total and per stage, seconds."""
    from orchestrator.stages import GrpcStages, LocalStages
    from ovalgrasp import geometry
    from ovalgrasp.launcher import start_cluster
    frames = sample_frames()
    rows = []
    local = LocalStages()
    for frame_name, frame in frames.items():
        for parallel in (False, True):
            med, stages = asyncio.run(measure(local, frame, parallel, runs))
            rows.append({"frame": frame_name, "transport": "in-process", "mode": "parallel" if parallel else "serial",
                         "p50": med, "stages": stages})
    memo = getattr(geometry, "_MEMO", None)
    if memo is not None:  # the same work as over gRPC: each stage lifts the tabletop itself (what transport costs)
        size, memo.size = memo.size, 0
        try:
            for frame_name, frame in frames.items():
                med, stages = asyncio.run(measure(local, frame, False, runs))
                rows.append({"frame": frame_name, "transport": "in-process", "mode": "serial, tabletop not shared",
                             "p50": med, "stages": stages})
        finally:
            memo.size = size
    cluster = start_cluster()
    try:
        a = cluster.addresses

        async def grpc_run(frame, parallel):
            g = GrpcStages(a["decomposer"], a["segmenter"], a["proposer"], a["scorer"])
            try:
                return await measure(g, frame, parallel, runs)
            finally:
                await g.close()
        for frame_name, frame in frames.items():
            for parallel in (False, True):
                med, stages = asyncio.run(grpc_run(frame, parallel))
                rows.append({"frame": frame_name, "transport": "gRPC", "mode": "parallel" if parallel else "serial",
                             "p50": med, "stages": stages})
    finally:
        cluster.stop()
    return rows


def measure_ref(ref: str, runs: int) -> list[dict]:
    """measure_all() on the code of git ref `ref`: its packages first on the path of a child process (and of the
    stage servers that child starts), this script's measuring code."""
    with tempfile.TemporaryDirectory() as tmp:
        tree = Path(tmp) / "baseline"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(tree), ref], check=True,
                       capture_output=True)
        try:
            paths = [tree] + sorted(p for p in (tree / "services").iterdir() if p.is_dir())
            env = {**CALLER_ENV, "PYTHONPATH": os.pathsep.join(map(str, paths))}
            out = subprocess.run([sys.executable, str(Path(__file__).resolve()), "--runs", str(runs), "--json"],
                                 cwd=tree, env=env, check=True, capture_output=True, text=True)
            return json.loads(out.stdout.strip().splitlines()[-1])
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(tree)], check=False,
                           capture_output=True)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--baseline", help="git ref measured in the same run, e.g. main or a commit")
    parser.add_argument("--json", action="store_true", help="print the rows as one JSON line")
    args = parser.parse_args()
    rows = measure_all(args.runs)
    if args.json:
        print(json.dumps(rows))
        return
    baseline = {}
    if args.baseline:
        baseline = {(r["frame"], r["transport"], r["mode"]): r for r in measure_ref(args.baseline, args.runs)}
    print(f"runs per configuration: {args.runs} (median)" + (f"; baseline: {args.baseline}" if baseline else ""))
    for r in rows:
        line = f"{r['frame']:31s} {r['transport']:10s} {r['mode']:28s} p50 {r['p50']:.3f} s"
        base = baseline.get((r["frame"], r["transport"], r["mode"]))
        if base:
            line += f"   baseline {base['p50']:.3f} s ({base['p50'] / r['p50']:.2f}x)"
        print(line + f"   stages {json.dumps(r['stages'])}")
        if base:
            print(f"{'':31s} {'':10s} {'':28s} baseline stages {json.dumps(base['stages'])}")
    p50 = {(r["frame"], r["transport"], r["mode"]): r["p50"] for r in rows}
    for frame in dict.fromkeys(r["frame"] for r in rows):
        grpc_serial, grpc_parallel = p50.get((frame, "gRPC", "serial")), p50.get((frame, "gRPC", "parallel"))
        local_serial, local_parallel = p50.get((frame, "in-process", "serial")), p50.get((frame, "in-process", "parallel"))
        unshared = p50.get((frame, "in-process", "serial, tabletop not shared"))
        if grpc_serial and local_serial and grpc_parallel and local_parallel:
            line = (f"{frame}: gRPC over in-process {100 * (grpc_serial / local_serial - 1):+.0f}% serial, "
                    f"{100 * (grpc_parallel / local_parallel - 1):+.0f}% parallel")
            if unshared:
                line += f"; transport alone (gRPC serial over in-process not shared) {100 * (grpc_serial / unshared - 1):+.0f}%"
            print(line)


if __name__ == "__main__":
    main()
