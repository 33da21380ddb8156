"""Peak memory of the grasp-proposer service while it serves a 640×480 frame, per backend.

Run: .venv/bin/python bench/bench_proposer_memory.py --suite runs/suite
Starts the real gRPC service as its own process, sends three Propose requests, reads the process's
peak resident set (VmHWM) from /proc before and after.
"""
import argparse
import json
import os
import subprocess
import sys

import grpc

from ovalgrasp.service import GRPC_OPTIONS
from ovalgrasp.types import Frame
from ovalgrasp.v1 import proposer_pb2, proposer_pb2_grpc
from ovalgrasp.wire import frame_to_pb
from sim.suite import load_scene


def vm(pid: int, key: str) -> float:
    for line in open(f"/proc/{pid}/status"):
        if line.startswith(key):
            return int(line.split()[1]) / 1024
    return float("nan")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--suite", required=True)
    parser.add_argument("--backends", nargs="+", default=["antipodal", "contact-graspnet"])
    args = parser.parse_args()
    scene = load_scene(f"{args.suite}/scenes/single-01-kettle")
    frame = frame_to_pb(Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam))
    frame.ClearField("rgb")
    for backend in args.backends:
        env = dict(os.environ, OVALGRASP_PROPOSER_BACKEND=backend)
        p = subprocess.Popen([sys.executable, "-m", "grasp_proposer.server", "--port", "0"], stdout=subprocess.PIPE,
                             stderr=subprocess.DEVNULL, env=env, text=True)
        try:
            port = json.loads(p.stdout.readline())["port"]
            idle = vm(p.pid, "VmHWM")
            with grpc.insecure_channel(f"127.0.0.1:{port}", options=GRPC_OPTIONS) as ch:
                stub = proposer_pb2_grpc.GraspProposerStub(ch)
                grpc.channel_ready_future(ch).result(timeout=60)
                for _ in range(3):
                    n = len(stub.Propose(proposer_pb2.ProposeRequest(request_id="mem", frame=frame), timeout=120).grasps.width_m)
            print(f"{backend:17s} peak RSS {vm(p.pid, 'VmHWM'):.0f} MiB (after start-up {idle:.0f} MiB), "
                  f"{n} grasps per request")
        finally:
            p.terminate()
            p.wait()


if __name__ == "__main__":
    main()
