"""gRPC server of the decomposer: proto ⇄ domain, the knowledge-base core in a worker thread."""
from __future__ import annotations

import asyncio

import grpc

from ovalgrasp.contracts import DecomposerWithCache, warm
from ovalgrasp.service import rpc, serve_main
from ovalgrasp.v1 import decomposer_pb2, decomposer_pb2_grpc
from ovalgrasp.wire import decomposition_to_pb

from .core import UnknownTask
from .llm import LLMUnavailable
from .registry import decomposer_from_settings
from .validation import DecompositionRejected

FULL_NAME = decomposer_pb2.DESCRIPTOR.services_by_name["Decomposer"].full_name


class DecomposerServicer(decomposer_pb2_grpc.DecomposerServicer):
    def __init__(self, backend):
        self.backend = backend

    @rpc("decompose", {UnknownTask: grpc.StatusCode.NOT_FOUND, DecompositionRejected: grpc.StatusCode.NOT_FOUND,
                       LLMUnavailable: grpc.StatusCode.UNAVAILABLE})
    async def Decompose(self, request, context):
        image = request.image.png if request.HasField("image") and request.image.png else None
        if isinstance(self.backend, DecomposerWithCache):
            d, hit = await asyncio.to_thread(self.backend.decompose_with_status, request.task, image)
        else:
            d, hit = await asyncio.to_thread(self.backend.decompose, request.task, image), False
        return decomposer_pb2.DecomposeResponse(decomposition=decomposition_to_pb(d), backend=self.backend.name,
                                                model=self.backend.model, cache_hit=hit)


def make_servicers(settings=None):
    backend = decomposer_from_settings(settings)
    warm(backend)  # load the encoder before the port reports SERVING
    servicer = DecomposerServicer(backend)
    return lambda server: decomposer_pb2_grpc.add_DecomposerServicer_to_server(servicer, server)


def main(argv=None):
    from .settings import DecomposerSettings
    settings = DecomposerSettings()
    serve_main("llm-decomposer", [FULL_NAME], lambda: make_servicers(settings), argv)


if __name__ == "__main__":
    main()
