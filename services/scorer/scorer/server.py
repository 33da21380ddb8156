"""gRPC server of the scorer."""
from __future__ import annotations

import asyncio

import numpy as np

from ovalgrasp.codecs import encode_png
from ovalgrasp.service import rpc, serve_main
from ovalgrasp.types import GraspSet
from ovalgrasp.v1 import scorer_pb2, scorer_pb2_grpc
from ovalgrasp.wire import depth_from_pb, grasps_from_pb, intrinsics_from_pb, segmentation_from_pb

from .core import score_segmented

FULL_NAME = scorer_pb2.DESCRIPTOR.services_by_name["Scorer"].full_name


def ranked_grasp_messages(request_grasps, scored, top_k: int):
    order = scored.order[: top_k] if top_k > 0 else scored.order
    out = []
    for i in order:
        g = type(request_grasps[0])()
        g.CopyFrom(request_grasps[int(i)])
        g.total_score, g.contact_score = float(scored.total[i]), float(scored.contact[i])
        g.z_axis_score, g.z_axis_fallback = float(scored.z_axis[i]), bool(scored.z_fallback[i])
        g.candidate_index = int(i)
        out.append(g)
    return out


class ScorerServicer(scorer_pb2_grpc.ScorerServicer):
    @rpc("score")
    async def Score(self, request, context):
        intr = intrinsics_from_pb(request.intrinsics)
        depth = depth_from_pb(request.depth)
        seg = segmentation_from_pb(request.object, request.parts, depth.shape)
        grasps = grasps_from_pb(request.grasps) if request.grasps else GraspSet.empty()
        scored, heatmap = await asyncio.to_thread(score_segmented, seg, grasps, depth, intr)
        msgs = ranked_grasp_messages(request.grasps, scored, request.top_k) if len(grasps) else []
        return scorer_pb2.ScoreResponse(grasps=msgs, heatmap_png=encode_png(np.clip(heatmap, 0, 255).astype(np.uint8)))


def make_servicers():
    servicer = ScorerServicer()
    return lambda server: scorer_pb2_grpc.add_ScorerServicer_to_server(servicer, server)


def main(argv=None):
    serve_main("scorer", [FULL_NAME], make_servicers, argv)


if __name__ == "__main__":
    main()
