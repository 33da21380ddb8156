"""gRPC server of the scorer."""
from __future__ import annotations

import asyncio

from ovalgrasp.service import rpc, serve_main
from ovalgrasp.types import Heatmap
from ovalgrasp.v1 import scorer_pb2, scorer_pb2_grpc
from ovalgrasp.wire import depth_from_pb, grasps_from_pb, heatmap_to_pb, intrinsics_from_pb, segmentation_from_pb

from .core import ScoringConfig, score_segmented

FULL_NAME = scorer_pb2.DESCRIPTOR.services_by_name["Scorer"].full_name


class ScorerServicer(scorer_pb2_grpc.ScorerServicer):
    def __init__(self, config: ScoringConfig):
        self.config = config

    @rpc("score")
    async def Score(self, request, context):
        intr = intrinsics_from_pb(request.intrinsics)
        depth = depth_from_pb(request.depth)
        seg = segmentation_from_pb(request.object, request.parts, depth.shape)
        grasps = grasps_from_pb(request.grasps)
        scored, heatmap = await asyncio.to_thread(score_segmented, seg, grasps, depth, intr, self.config)
        order = scored.order[: request.top_k] if request.top_k > 0 else scored.order
        response = scorer_pb2.ScoreResponse(order=order.tolist(), total_score=scored.total.tolist(),
                                            contact_score=scored.contact.tolist(), z_axis_score=scored.z_axis.tolist(),
                                            z_axis_fallback=scored.z_fallback.tolist())
        heatmap_to_pb(Heatmap(heatmap), response, request.heatmap_as_raw)
        return response


def make_servicers():
    from .settings import ScorerSettings
    servicer = ScorerServicer(ScorerSettings().config())
    return lambda server: scorer_pb2_grpc.add_ScorerServicer_to_server(servicer, server)


def main(argv=None):
    serve_main("scorer", [FULL_NAME], make_servicers, argv)


if __name__ == "__main__":
    main()
