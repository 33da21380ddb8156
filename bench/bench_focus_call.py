"""The proposer service asked twice about one frame, as the pipeline does when few candidates hold the parts to
grasp (its second call carries those parts' mask): p50 of each call over gRPC, on the 640×480 and the 1280×720 frame
of bench_latency.py. Since session 22 the service decodes a frame sent twice once (`ovalgrasp.wire.RecentDepths`),
so its second call reuses the tabletop its first lifted; before, it lifted the frame again.

Run: .venv/bin/python bench/bench_focus_call.py [--runs 10]
Each run sends a new frame (one depth value changed), so that no run is served by the previous one.
"""
import ovalgrasp  # first, as every service: its math-library thread defaults precede numpy's load
import argparse
import dataclasses
import time

import numpy as np


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=10)
    args = parser.parse_args()
    import grpc

    from bench_latency import sample_frames
    from ovalgrasp.codecs import encode_mask_png
    from ovalgrasp.launcher import start_stage
    from ovalgrasp.v1 import proposer_pb2, proposer_pb2_grpc
    from ovalgrasp.wire import frame_to_pb
    frames = sample_frames()
    server, address = start_stage("grasp_proposer.server")
    try:
        with grpc.insecure_channel(address, options=[("grpc.max_receive_message_length", 64 << 20),
                                                     ("grpc.max_send_message_length", 64 << 20)]) as channel:
            stub = proposer_pb2_grpc.GraspProposerStub(channel)
            print(f"runs per frame: {args.runs} (median); ovalgrasp from {ovalgrasp.__file__}")
            for name, frame in frames.items():
                H, W = frame.depth.shape
                focus = np.zeros((H, W), bool)
                focus[H // 3:2 * H // 3, W // 3:2 * W // 3] = True  # a part to grasp, in the middle of the view
                first, second = [], []
                for run in range(args.runs + 1):  # the first run warms the channel and the server
                    depth = frame.depth.copy()
                    depth[0, 0] += np.float32(1e-4 * (run + 1))  # a new frame each run
                    msg = frame_to_pb(dataclasses.replace(frame, depth=depth), rgb=None)
                    t0 = time.perf_counter()
                    stub.Propose(proposer_pb2.ProposeRequest(request_id="b", frame=msg), timeout=60)
                    t1 = time.perf_counter()
                    stub.Propose(proposer_pb2.ProposeRequest(request_id="b", frame=msg,
                                                             object_mask_png=encode_mask_png(focus)), timeout=60)
                    t2 = time.perf_counter()
                    if run:
                        first.append(t1 - t0)
                        second.append(t2 - t1)
                print(f"{name:34s} first call p50 {np.median(first):.3f} s   second call (the parts' mask) p50 "
                      f"{np.median(second):.3f} s")
    finally:
        server.terminate()
        server.wait(10)


if __name__ == "__main__":
    main()
