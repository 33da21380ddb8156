"""End-to-end latency: in-process vs over gRPC (separate processes), serial vs parallel fan-out, on a 640×480
Fetch-head frame (mug) and a 1280×720 top-down RealSense-like frame sent without a camera pose.

Run: .venv/bin/python bench/bench_latency.py [--runs 10] [--baseline main]
Prints the median of each configuration's total time and of each stage; in-process and gRPC requests are taken in
turn. In one process the segmenter and the proposer share the frame's tabletop lift
(`ovalgrasp.geometry.shared_tabletop`), in two on one host too (`ovalgrasp.host_share`); the rows "serial, tabletop
not shared" show what a second lift costs. `--baseline REF` measures that git ref too, in the same run (a temporary worktree whose packages this script imports in a child process), and adds
its p50 and the ratio baseline / now.
"""
import os

CALLER_ENV = dict(os.environ)  # for the baseline's process: as the caller started this one, before ovalgrasp's defaults

import ovalgrasp  # first, as every service: its math-library thread defaults precede numpy's load
import argparse
import asyncio
import dataclasses
import inspect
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


async def measure(transports: dict, frame, parallel, runs) -> dict:
    """Each transport's (p50 total, p50 per stage), their requests taken in turn (which goes first alternates), so
    that the machine's drift over a run (its speed moves ±20% within minutes) falls on all of them alike."""
    from orchestrator.pipeline import run_pipeline
    totals = {name: [] for name in transports}
    per_stage = {name: {} for name in transports}
    for stages in transports.values():
        await run_pipeline(stages, frame, TASK, parallel=parallel)  # warm-up
    names = list(transports)
    for run in range(runs):
        for turn, name in enumerate(names if run % 2 == 0 else names[::-1]):
            # A new frame per request: the in-process tabletop memo is keyed by the array, and the same array every
            # run would serve every run's lift from the first (it did: 2× too fast); the stage services keep the
            # last frames they lifted by content, so over gRPC the same bytes would do the same. One corner changes.
            depth = frame.depth.copy()
            depth[0, 0] += np.float32(1e-4 * (run * len(names) + turn + 1))
            r = await run_pipeline(transports[name], dataclasses.replace(frame, depth=depth), TASK, parallel=parallel)
            totals[name].append(r.timings["total"])
            for k, v in r.timings.items():
                per_stage[name].setdefault(k, []).append(v)
    return {name: (float(np.median(totals[name])), {k: round(float(np.median(v)), 3) for k, v in per_stage[name].items()})
            for name in transports}


def measure_all(runs: int) -> list[dict]:
    """One row per (frame, transport, fan-out): p50 total and per stage, seconds. In-process and gRPC requests
    alternate; then in-process with each stage lifting the tabletop itself (the work the gRPC stages did before
    they shared it on the host: `ovalgrasp.host_share`)."""
    from orchestrator.stages import GrpcStages, LocalStages
    from ovalgrasp import geometry
    from ovalgrasp.launcher import start_cluster
    frames = sample_frames()
    rows = []
    local = LocalStages()
    cluster = start_cluster()
    try:
        a = cluster.addresses

        # As the orchestrator `ovalgrasp up` starts gets it: the cluster's share folder (on code that takes one).
        share = getattr(cluster, "env", {}).get("OVALGRASP_TABLETOP_SHARE_DIR")
        sharing = {"frame_share": share} if "frame_share" in inspect.signature(GrpcStages).parameters else {}

        async def both(frame, parallel):
            g = GrpcStages(a["decomposer"], a["segmenter"], a["proposer"], a["scorer"], **sharing)
            try:
                return await measure({"in-process": local, "gRPC": g}, frame, parallel, runs)
            finally:
                await g.close()
        for frame_name, frame in frames.items():
            for parallel in (False, True):
                for transport, (med, stages) in asyncio.run(both(frame, parallel)).items():
                    rows.append({"frame": frame_name, "transport": transport,
                                 "mode": "parallel" if parallel else "serial", "p50": med, "stages": stages})
    finally:
        cluster.stop()
    memo = getattr(geometry, "_MEMO", None)
    if memo is not None:  # each stage lifts the tabletop itself
        size, memo.size = memo.size, 0
        try:
            for frame_name, frame in frames.items():
                med, stages = asyncio.run(measure({"in-process": local}, frame, False, runs))["in-process"]
                rows.append({"frame": frame_name, "transport": "in-process", "mode": "serial, tabletop not shared",
                             "p50": med, "stages": stages})
        finally:
            memo.size = size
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
        if grpc_serial and local_serial and grpc_parallel and local_parallel:
            print(f"{frame}: gRPC over in-process {100 * (grpc_serial / local_serial - 1):+.0f}% serial, "
                  f"{100 * (grpc_parallel / local_parallel - 1):+.0f}% parallel")


if __name__ == "__main__":
    main()
