"""The four stages behind one async interface: in-process (tests, embedded default) or over gRPC."""
from __future__ import annotations

import asyncio
import json
import time
from contextvars import ContextVar
from dataclasses import dataclass

import grpc
import numpy as np

from ovalgrasp.errors import InvalidInput, StageUnavailable, UnknownObject
from ovalgrasp.service import GRPC_OPTIONS
from ovalgrasp.types import Decomposition, Frame, GraspSet, Heatmap, ScoredGrasps, Segmentation, TargetHint
from ovalgrasp.v1 import (decomposer_pb2, decomposer_pb2_grpc, proposer_pb2, proposer_pb2_grpc, scorer_pb2,
                          scorer_pb2_grpc, segmenter_pb2, segmenter_pb2_grpc)
from ovalgrasp.wire import (decomposition_from_pb, decomposition_to_pb, depth_to_pb, frame_to_pb, grasps_from_pb,
                            grasps_to_pb, intrinsics_to_pb, part_to_pb, rgb_to_pb, segmentation_from_pb, target_to_pb)

STAGES = ("decompose", "segment", "propose", "score")
# time.monotonic() by which the current request must be answered; every stage call gets what is left of it.
request_deadline: ContextVar[float | None] = ContextVar("request_deadline", default=None)


@dataclass
class Deadlines:
    decompose: float = 5.0
    segment: float = 10.0
    propose: float = 15.0
    score: float = 5.0


class LocalStages:
    """Every stage's core in this process; CPU-bound work runs in worker threads."""

    def __init__(self, decomposer=None, segmenter=None, proposer=None, decomposer_image: bool = False):
        """Each stage: a backend object, a backend name, or None for what the settings (OVALGRASP_*) say.
        Pins this process's math-library threads (ovalgrasp.threads): the segmenter and proposer share its cores."""
        from ovalgrasp.threads import pin_threads
        pin_threads()
        from grasp_proposer.registry import proposer_from_settings
        from llm_decomposer.registry import decomposer_from_settings
        from grasp_proposer.settings import ProposerSettings
        from llm_decomposer.settings import DecomposerSettings
        from segmenter.registry import segmenter_from_settings
        from segmenter.settings import SegmenterSettings
        if decomposer is None or isinstance(decomposer, str):
            decomposer = decomposer_from_settings(DecomposerSettings(**({"backend": decomposer} if decomposer else {})))
        self.decomposer = decomposer
        self.decomposer_image = decomposer_image
        if segmenter is None or isinstance(segmenter, str):
            segmenter = segmenter_from_settings(SegmenterSettings(**({"backend": segmenter} if segmenter else {})))
        self.segmenter = segmenter
        if proposer is None or isinstance(proposer, str):
            proposer = proposer_from_settings(ProposerSettings(**({"backend": proposer} if proposer else {})))
        self.proposer = proposer
        self.backends = {"decompose": self.decomposer.name, "segment": self.segmenter.name,
                         "propose": self.proposer.name, "score": "heatmap"}

    async def decompose(self, rid: str, task: str, frame: Frame | None = None) -> Decomposition:
        from llm_decomposer.core import UnknownTask
        from llm_decomposer.llm import LLMUnavailable
        from llm_decomposer.validation import DecompositionRejected
        from ovalgrasp.wire import rgb_to_pb
        image = rgb_to_pb(frame).png if self.decomposer_image and frame is not None else None
        try:
            return await asyncio.to_thread(self.decomposer.decompose, task, image)
        except (UnknownTask, DecompositionRejected) as exc:
            raise UnknownObject("task", str(exc), getattr(exc, "candidates", None)) from None
        except LLMUnavailable as exc:
            raise StageUnavailable("decompose", str(exc)) from None

    async def segment(self, rid: str, frame: Frame, d: Decomposition, target: TargetHint | None = None
                      ) -> Segmentation:
        return await asyncio.to_thread(self.segmenter.segment, frame, d.object, list(d.desirable), list(d.undesirable),
                                       d.attributes, known_type=d.analogy_of, target=target)

    async def propose(self, rid: str, frame: Frame) -> GraspSet:
        return await asyncio.to_thread(self.proposer.propose, frame.depth, frame.intrinsics, frame.T_world_cam)

    async def score(self, rid: str, frame: Frame, seg: Segmentation, grasps: GraspSet
                    ) -> tuple[ScoredGrasps, Heatmap]:
        from scorer.core import score_segmented
        scored, heatmap = await asyncio.to_thread(score_segmented, seg, grasps, frame.depth, frame.intrinsics)
        return scored, Heatmap(heatmap)

    async def health(self) -> dict[str, bool]:
        return {s: True for s in STAGES}

    async def close(self) -> None:
        pass


def _service_config(service: str) -> str:
    # Retries only on UNAVAILABLE, with backoff, declared in the channel (not hand-written loops).
    return json.dumps({"methodConfig": [{"name": [{"service": service}], "retryPolicy": {
        "maxAttempts": 3, "initialBackoff": "0.05s", "maxBackoff": "0.5s", "backoffMultiplier": 2,
        "retryableStatusCodes": ["UNAVAILABLE"]}}]})


class GrpcStages:
    """Each stage a separate service; addresses are host:port."""

    def __init__(self, decomposer: str, segmenter: str, proposer: str, scorer: str, deadlines: Deadlines = Deadlines(),
                 decomposer_image: bool = False):
        self.decomposer_image = decomposer_image
        self.addresses = {"decompose": decomposer, "segment": segmenter, "propose": proposer, "score": scorer}
        names = {"decompose": "ovalgrasp.v1.Decomposer", "segment": "ovalgrasp.v1.Segmenter",
                 "propose": "ovalgrasp.v1.GraspProposer", "score": "ovalgrasp.v1.Scorer"}
        self.channels = {s: grpc.aio.insecure_channel(a, options=[*GRPC_OPTIONS, ("grpc.enable_retries", 1),
                                                                   ("grpc.service_config", _service_config(names[s]))])
                         for s, a in self.addresses.items()}
        self.deadlines = deadlines
        self._decomposer = decomposer_pb2_grpc.DecomposerStub(self.channels["decompose"])
        self._segmenter = segmenter_pb2_grpc.SegmenterStub(self.channels["segment"])
        self._proposer = proposer_pb2_grpc.GraspProposerStub(self.channels["propose"])
        self._scorer = scorer_pb2_grpc.ScorerStub(self.channels["score"])
        self.backends = {s: "" for s in STAGES}

    async def _call(self, stage: str, method, request):
        timeout = getattr(self.deadlines, stage)
        deadline = request_deadline.get()
        if deadline is not None:
            left = deadline - time.monotonic()
            if left <= 0:
                raise StageUnavailable(stage, "the request's deadline passed before this stage was called")
            timeout = min(timeout, left)
        try:
            return await method(request, timeout=timeout)
        except grpc.aio.AioRpcError as exc:
            code = exc.code()
            if code == grpc.StatusCode.INVALID_ARGUMENT:
                field, _, problem = (exc.details() or "").partition(": ")
                raise InvalidInput(field or stage, problem or exc.details()) from None
            if code == grpc.StatusCode.NOT_FOUND and stage == "decompose":
                raise UnknownObject("task", exc.details()) from None
            raise StageUnavailable(stage, f"{code.name}: {exc.details()}") from None

    async def decompose(self, rid: str, task: str, frame: Frame | None = None) -> Decomposition:
        request = decomposer_pb2.DecomposeRequest(request_id=rid, task=task)
        if self.decomposer_image and frame is not None:
            request.image.CopyFrom(rgb_to_pb(frame))
        r = await self._call("decompose", self._decomposer.Decompose, request)
        self.backends["decompose"] = r.backend
        return decomposition_from_pb(r.decomposition)

    async def segment(self, rid: str, frame: Frame, d: Decomposition, target: TargetHint | None = None
                      ) -> Segmentation:
        request = segmenter_pb2.SegmentRequest(request_id=rid, frame=frame_to_pb(frame),
                                               decomposition=decomposition_to_pb(d), has_target=target is not None)
        if target is not None:
            request.target.CopyFrom(target_to_pb(target))
        r = await self._call("segment", self._segmenter.Segment, request)
        self.backends["segment"] = r.backend
        return segmentation_from_pb(r.object, r.parts, frame.depth.shape, r.ambiguous, r.candidates)

    async def propose(self, rid: str, frame: Frame) -> GraspSet:
        r = await self._call("propose", self._proposer.Propose,
                             proposer_pb2.ProposeRequest(request_id=rid, frame=frame_to_pb(frame, rgb=False)))
        self.backends["propose"] = r.backend
        return grasps_from_pb(r.grasps)

    async def score(self, rid: str, frame: Frame, seg: Segmentation, grasps: GraspSet
                    ) -> tuple[ScoredGrasps, Heatmap]:
        r = await self._call("score", self._scorer.Score, scorer_pb2.ScoreRequest(
            request_id=rid, intrinsics=intrinsics_to_pb(frame.intrinsics), depth=depth_to_pb(frame.depth),
            object=part_to_pb(seg.object), parts=[part_to_pb(p) for p in seg.parts], grasps=grasps_to_pb(grasps)))
        self.backends["score"] = "heatmap"
        n = len(grasps)
        scores = [np.array(v, float) for v in (r.total_score, r.contact_score, r.z_axis_score)]
        order = np.array(r.order, int)
        if any(len(v) != n for v in scores) or len(r.z_axis_fallback) != n or ((order < 0) | (order >= n)).any():
            raise StageUnavailable("score", f"its scores or order do not fit the {n} grasps sent")
        return ScoredGrasps(order, *scores, np.array(r.z_axis_fallback, bool)), Heatmap(png=r.heatmap_png)

    async def health(self) -> dict[str, bool]:
        from grpc_health.v1 import health_pb2, health_pb2_grpc

        async def one(stage):
            try:
                r = await health_pb2_grpc.HealthStub(self.channels[stage]).Check(health_pb2.HealthCheckRequest(), timeout=1.0)
                return r.status == health_pb2.HealthCheckResponse.SERVING
            except grpc.aio.AioRpcError:
                return False
        results = await asyncio.gather(*(one(s) for s in STAGES))
        return dict(zip(STAGES, results))

    async def close(self) -> None:
        for ch in self.channels.values():
            await ch.close()
