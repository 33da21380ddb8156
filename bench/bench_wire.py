"""What the wire costs a stage call, on the 640×480 and the 1280×720 frame of bench_latency.py: a segmenter request's
frame built, serialised, parsed and read back with the colour image as the client's PNG ("encoded", a segmenter on
another host) or as raw pixels ("raw", one on this host: `orchestrator.stages.on_this_host`); and the scorer
request's pieces (built, parsed, depth read back) and its response, around the scoring itself; the masks written and
read as PNG (to and from another host) and as packed bits (between processes of one host).

Run: .venv/bin/python bench/bench_wire.py [--runs 30]
Prints the median of each step in milliseconds.
"""
import ovalgrasp  # first, as every service: its math-library thread defaults precede numpy's load
import argparse
import asyncio
import dataclasses
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_frames import p50  # noqa: E402


def median_ms(f, runs: int) -> float:
    return round(p50(f, runs) * 1e3, 2)


def main():
    from bench_latency import TASK, sample_frames
    from orchestrator.pipeline import run_pipeline
    from orchestrator.stages import LocalStages
    from ovalgrasp.types import Heatmap
    from ovalgrasp.v1 import scorer_pb2, segmenter_pb2
    from ovalgrasp.wire import (depth_from_pb, depth_to_pb, frame_from_pb, frame_to_pb, grasps_to_pb, intrinsics_to_pb,
                                part_to_pb, segmentation_from_pb)
    from scorer.core import ScoringConfig, score_segmented
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=30)
    runs = parser.parse_args().runs
    stages = LocalStages()
    for name, frame in sample_frames().items():
        def to_segmenter(form):
            def once():
                request = segmenter_pb2.SegmentRequest(request_id="b")
                frame_to_pb(frame, rgb=form, into=request.frame)
                received = segmenter_pb2.SegmentRequest()
                received.ParseFromString(request.SerializeToString())
                frame_from_pb(received.frame)
            return once
        print(f"{name}: frame to the segmenter and read back: encoded {median_ms(to_segmenter('encoded'), runs)} ms, "
              f"raw {median_ms(to_segmenter('raw'), runs)} ms")

        result = asyncio.run(run_pipeline(stages, frame, TASK))
        seg, grasps = result.segmentation, result.grasps

        def build(as_bits=False):
            request = scorer_pb2.ScoreRequest(request_id="b", intrinsics=intrinsics_to_pb(frame.intrinsics),
                                              object=part_to_pb(seg.object, as_bits),
                                              parts=[part_to_pb(p, as_bits) for p in seg.parts],
                                              grasps=grasps_to_pb(grasps))
            depth_to_pb(frame.depth, into=request.depth)
            return request
        wire = build().SerializeToString()
        received = scorer_pb2.ScoreRequest()
        received.ParseFromString(wire)
        depth = depth_from_pb(received.depth)
        config = ScoringConfig()
        scored, heatmap = score_segmented(seg, grasps, frame.depth, frame.intrinsics, config)

        def response():
            return scorer_pb2.ScoreResponse(heatmap_png=Heatmap(heatmap).png, order=scored.order.tolist(),
                                            total_score=scored.total.tolist()).SerializeToString()
        steps = {"built": median_ms(build, runs),
                 "parsed": median_ms(lambda: scorer_pb2.ScoreRequest().ParseFromString(wire), runs),
                 "depth read": median_ms(lambda: depth_from_pb(received.depth), runs),
                 "scoring": median_ms(lambda: score_segmented(seg, grasps, frame.depth, frame.intrinsics, config), 5),
                 "response": median_ms(response, runs)}
        print(f"{name}: score request ({len(grasps)} grasps, {len(seg.parts)} parts, {len(wire) / 1e6:.1f} MB): "
              + ", ".join(f"{k} {v} ms" for k, v in steps.items()))
        masks = [seg.object, *seg.parts]
        for form, as_bits in (("PNG", False), ("packed bits", True)):
            sent = [part_to_pb(p, as_bits) for p in masks]
            # a segmenter's own masks (no PNG yet): what each boundary's sender and receiver spend on them
            written = median_ms(lambda: [part_to_pb(dataclasses.replace(p, png=None), as_bits) for p in masks], runs)
            read = median_ms(lambda: segmentation_from_pb(sent[0], sent[1:], depth.shape), runs)
            print(f"{name}: {len(masks)} masks as {form}: written {written} ms, read {read} ms, "
                  f"{sum(m.ByteSize() for m in sent) / 1e3:.0f} kB")


if __name__ == "__main__":
    main()
