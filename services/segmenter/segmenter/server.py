"""gRPC server of the segmenter."""
from __future__ import annotations

import asyncio

from ovalgrasp.service import rpc, serve_main
from ovalgrasp.v1 import segmenter_pb2, segmenter_pb2_grpc
from ovalgrasp.wire import decomposition_from_pb, frame_from_pb, part_to_pb

from .registry import make_segmenter

FULL_NAME = segmenter_pb2.DESCRIPTOR.services_by_name["Segmenter"].full_name


class SegmenterServicer(segmenter_pb2_grpc.SegmenterServicer):
    def __init__(self, backend):
        self.backend = backend

    @rpc("segment")
    async def Segment(self, request, context):
        frame = frame_from_pb(request.frame)
        d = decomposition_from_pb(request.decomposition)
        seg = await asyncio.to_thread(self.backend.segment, frame, d.object, list(d.desirable), list(d.undesirable))
        return segmenter_pb2.SegmentResponse(object=part_to_pb(seg.object), parts=[part_to_pb(p) for p in seg.parts],
                                             backend=self.backend.name)


def make_servicers(backend_name: str = "geometric"):
    servicer = SegmenterServicer(make_segmenter(backend_name))
    return lambda server: segmenter_pb2_grpc.add_SegmenterServicer_to_server(servicer, server)


def main(argv=None):
    from ovalgrasp.settings import SegmenterSettings
    settings = SegmenterSettings()
    serve_main("segmenter", [FULL_NAME], lambda: make_servicers(settings.backend),
               argv)


if __name__ == "__main__":
    main()
