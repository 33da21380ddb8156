"""gRPC server of the grasp proposer."""
from __future__ import annotations

import asyncio

from ovalgrasp.codecs import decode_mask
from ovalgrasp.contracts import warm
from ovalgrasp.service import rpc, serve_main
from ovalgrasp.v1 import proposer_pb2, proposer_pb2_grpc
from ovalgrasp.wire import RecentDepths, frame_from_pb, grasps_to_pb

from .registry import proposer_from_settings

FULL_NAME = proposer_pb2.DESCRIPTOR.services_by_name["GraspProposer"].full_name


class ProposerServicer(proposer_pb2_grpc.GraspProposerServicer):
    def __init__(self, backend):
        self.backend = backend
        self.depths = RecentDepths()  # the orchestrator's focus call re-sends the frame it proposed on

    @rpc("propose")
    async def Propose(self, request, context):
        frame = frame_from_pb(request.frame, need_rgb=False, depths=self.depths)
        mask = decode_mask(request.object_mask_png, frame.depth.shape, "object_mask_png") if request.object_mask_png else None
        grasps = await asyncio.to_thread(self.backend.propose, frame.depth, frame.intrinsics, frame.T_world_cam, mask)
        return proposer_pb2.ProposeResponse(grasps=grasps_to_pb(grasps), backend=self.backend.name)


def make_servicers(backend=None):
    backend = backend if backend is not None else proposer_from_settings()
    warm(backend)  # kernels compiled (or loaded from numba's cache) before SERVING
    servicer = ProposerServicer(backend)
    return lambda server: proposer_pb2_grpc.add_GraspProposerServicer_to_server(servicer, server)


def main(argv=None):
    serve_main("grasp-proposer", [FULL_NAME], make_servicers, argv)


if __name__ == "__main__":
    main()
