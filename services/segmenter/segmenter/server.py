"""gRPC server of the segmenter: requests batched per forward pass; SERVING only once the model is warm."""
from __future__ import annotations

import grpc

from ovalgrasp.contracts import warm
from ovalgrasp.service import rpc, serve_main
from ovalgrasp.types import SegmentRequest
from ovalgrasp.v1 import segmenter_pb2, segmenter_pb2_grpc
from ovalgrasp.wire import candidates_to_pb, decomposition_from_pb, frame_from_pb, part_to_pb, target_from_pb

from .batching import Batcher, QueueFull
from .registry import segmenter_from_settings

FULL_NAME = segmenter_pb2.DESCRIPTOR.services_by_name["Segmenter"].full_name


class SegmenterServicer(segmenter_pb2_grpc.SegmenterServicer):
    def __init__(self, backend, batcher: Batcher):
        self.backend = backend
        self.batcher = batcher

    @rpc("segment", {QueueFull: grpc.StatusCode.RESOURCE_EXHAUSTED})
    async def Segment(self, request, context):
        frame = frame_from_pb(request.frame)
        d = decomposition_from_pb(request.decomposition)
        target = target_from_pb(request.target, frame.depth.shape) if request.has_target else None
        seg = await self.batcher.submit(SegmentRequest(frame, d.object, d.desirable, d.undesirable, d.attributes,
                                                       d.analogy_of, target))
        bits = request.masks_as_bits
        return segmenter_pb2.SegmentResponse(object=part_to_pb(seg.object, bits),
                                             parts=[part_to_pb(p, bits) for p in seg.parts],
                                             backend=self.backend.name, ambiguous=seg.ambiguous,
                                             candidates=candidates_to_pb(seg.candidates))


def make_servicers(settings):
    backend = segmenter_from_settings(settings)
    warm(backend)  # weights loaded and one pass run before SERVING
    batcher = Batcher(backend, settings.max_batch, settings.max_wait_ms / 1000, settings.max_queue)
    servicer = SegmenterServicer(backend, batcher)
    return lambda server: segmenter_pb2_grpc.add_SegmenterServicer_to_server(servicer, server)


def main(argv=None):
    from .settings import SegmenterSettings
    settings = SegmenterSettings()
    serve_main("segmenter", [FULL_NAME], lambda: make_servicers(settings), argv)


if __name__ == "__main__":
    main()
