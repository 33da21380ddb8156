"""The four stages behind one async interface: in-process (tests, embedded default) or over gRPC."""
from __future__ import annotations

import asyncio
import ipaddress
import json
import logging
import threading
import time
import weakref
from collections import OrderedDict
from contextvars import ContextVar
from dataclasses import dataclass

import grpc
import numpy as np

from ovalgrasp.codecs import encode_mask_png
from ovalgrasp.errors import InvalidInput, StageUnavailable, UnknownObject
from ovalgrasp.host_share import HostFrames, SharedFrame
from ovalgrasp.service import GRPC_OPTIONS, MAX_MESSAGE_BYTES
from ovalgrasp.types import Decomposition, Frame, GraspSet, Heatmap, ScoredGrasps, Segmentation, TargetHint
from ovalgrasp.v1 import (decomposer_pb2, decomposer_pb2_grpc, proposer_pb2, proposer_pb2_grpc, scorer_pb2,
                          scorer_pb2_grpc, segmenter_pb2, segmenter_pb2_grpc)
from ovalgrasp.wire import (decomposition_from_pb, decomposition_to_pb, depth_to_pb, frame_to_pb, grasps_from_pb,
                            grasps_to_pb, heatmap_from_pb, intrinsics_to_pb, part_to_pb, rgb_bytes,
                            segmentation_from_pb, target_to_pb)

STAGES = ("decompose", "segment", "propose", "score")
# Frames whose shared files a client holds: a frame's is let go after its score call (a pipeline's last), and at
# most this many (the requests in flight; one that failed before scoring) are kept.
SHARED_IN_FLIGHT = 32
# A stage that this many times in a row could not map a frame's file has no share folder, or another one: it is
# sent frames inline from then on. (Once is also a frame let go while its request was still queued.)
SHARE_MISSES = 3
log = logging.getLogger("ovalgrasp.orchestrator")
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

    def __init__(self, decomposer=None, segmenter=None, proposer=None, decomposer_image: bool = False, scoring=None):
        """Each stage: a backend object, a backend name, or None for what the settings (OVALGRASP_*) say; `scoring` a
        scorer.core.ScoringConfig, or None for OVALGRASP_SCORER_*.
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
        if scoring is None:
            from scorer.settings import ScorerSettings
            scoring = ScorerSettings().config()
        self.scoring = scoring
        self.backends = {"decompose": self.decomposer.name, "segment": self.segmenter.name,
                         "propose": self.proposer.name, "score": "heatmap"}

    async def decompose(self, rid: str, task: str, frame: Frame | None = None) -> Decomposition:
        from llm_decomposer.core import UnknownTask
        from llm_decomposer.llm import LLMUnavailable
        from llm_decomposer.validation import DecompositionRejected
        image = rgb_bytes(frame) if self.decomposer_image and frame is not None else None
        try:
            return await asyncio.to_thread(self.decomposer.decompose, task, image)
        except (UnknownTask, DecompositionRejected) as exc:
            raise UnknownObject("task", str(exc), getattr(exc, "candidates", None)) from None
        except LLMUnavailable as exc:  # its message names the LLM server's URL: detail, not for HTTP bodies
            raise StageUnavailable("decompose", "its LLM server is unavailable", detail=str(exc)) from None

    async def segment(self, rid: str, frame: Frame, d: Decomposition, target: TargetHint | None = None
                      ) -> Segmentation:
        return await asyncio.to_thread(self.segmenter.segment, frame, d.object, list(d.desirable), list(d.undesirable),
                                       d.attributes, known_type=d.analogy_of, target=target)

    async def propose(self, rid: str, frame: Frame, focus: np.ndarray | None = None) -> GraspSet:
        return await asyncio.to_thread(self.proposer.propose, frame.depth, frame.intrinsics, frame.T_world_cam, focus)

    async def score(self, rid: str, frame: Frame, seg: Segmentation, grasps: GraspSet
                    ) -> tuple[ScoredGrasps, Heatmap]:
        from scorer.core import score_segmented
        scored, heatmap = await asyncio.to_thread(score_segmented, seg, grasps, frame.depth, frame.intrinsics,
                                                  self.scoring)
        return scored, Heatmap(heatmap)

    async def health(self) -> dict[str, bool]:
        return {s: True for s in STAGES}

    async def close(self) -> None:
        pass


def stage_target(addresses: str) -> str:
    """The gRPC target of a stage's replicas, from its address setting:
    - `host:port`: resolved by DNS, every address the name holds is a replica (a Kubernetes headless Service, a
      compose service with replicas);
    - `ip:port,ip:port,…`: the replicas listed (all IPv4 or all IPv6, `[v6]:port`).
    ValueError says what is wrong."""
    entries = [a.strip() for a in addresses.split(",")]
    hosts = []
    for entry in entries:
        host, sep, port = entry.rpartition(":")
        if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
            raise ValueError(f"{entry!r} is not host:port")
        hosts.append(host)
    if len(entries) == 1:
        return f"dns:///{entries[0]}"
    try:
        versions = {ipaddress.ip_address(h.strip("[]")).version for h in hosts}
    except ValueError:
        raise ValueError(f"{addresses!r}: a list of replicas must be ip:port entries; for names give one DNS name "
                         "that resolves to every replica") from None
    if len(versions) > 1:
        raise ValueError(f"{addresses!r}: mixes IPv4 and IPv6 replicas")
    return f"ipv{versions.pop()}:{','.join(entries)}"


def on_this_host(addresses: str) -> bool:
    """Whether every replica an address setting names is on this host (loopback): no network between them, so a
    frame's pixels cost less to copy than to encode or decode."""
    for entry in addresses.split(","):
        host = entry.strip().rpartition(":")[0].strip("[]")
        if host == "localhost":
            continue
        try:
            if not ipaddress.ip_address(host).is_loopback:
                return False
        except ValueError:  # a DNS name: a Service, a compose service, another machine
            return False
    return True


def _service_config(service: str) -> str:
    # Round robin over every replica the target resolves to. UNAVAILABLE (a replica killed mid-call, refusing,
    # restarting) is retried with backoff, declared here rather than in a hand-written loop: the retry is picked
    # afresh, so it lands on another ready replica, and it stays within the call's deadline (what is left of the
    # request's).
    return json.dumps({"loadBalancingConfig": [{"round_robin": {}}], "methodConfig": [{
        "name": [{"service": service}], "retryPolicy": {
            "maxAttempts": 4, "initialBackoff": "0.05s", "maxBackoff": "0.5s", "backoffMultiplier": 2,
            "retryableStatusCodes": ["UNAVAILABLE"]}}]})


CHANNEL_OPTIONS = [*GRPC_OPTIONS, ("grpc.enable_retries", 1),
                   # a call is retried only while its request is buffered (256 KiB by default): frames are larger
                   ("grpc.per_rpc_retry_buffer_size", MAX_MESSAGE_BYTES),
                   # a restarted replica is reconnected within ~2 s, not after an exponential backoff of minutes
                   ("grpc.initial_reconnect_backoff_ms", 200), ("grpc.max_reconnect_backoff_ms", 2000)]


class _SharedFrames:
    """Each frame written once to the host's share folder for the stages on this host, by depth array (the pipeline
    hands every stage the same Frame); its file is let go by `release`, when the frame is freed, or when
    SHARED_IN_FLIGHT newer ones were written. None: the folder failed (the frame goes inline)."""

    def __init__(self, folder: str):
        self.frames = HostFrames(folder)
        # Re-entrant: a frame freed by a collection while the lock is held calls _drop on this thread.
        self.lock = threading.RLock()
        self.entries: OrderedDict[int, tuple[weakref.ref, SharedFrame]] = OrderedDict()

    def get(self, frame: Frame, with_rgb: bool) -> SharedFrame | None:
        """with_rgb: the pixels too (for a segmenter on this host; the proposer and the scorer read depth only)."""
        key = id(frame.depth)
        with self.lock:
            entry = self.entries.get(key)
            if entry is not None and entry[0]() is frame.depth:
                return entry[1]
        arrays = {"depth": np.ascontiguousarray(frame.depth, np.float32)}
        if with_rgb:
            arrays["rgb"] = np.ascontiguousarray(frame.rgb, np.uint8)
        shared = self.frames.put(arrays)
        if shared is None:
            return None
        with self.lock:
            self.entries[key] = (weakref.ref(frame.depth, lambda _, key=key: self._drop(key)), shared)
            while len(self.entries) > SHARED_IN_FLIGHT:
                self.entries.popitem(last=False)[1][1].close()
        return shared

    def release(self, frame: Frame) -> None:
        """The frame's file let go: no stage call of this request needs it any more."""
        with self.lock:
            entry = self.entries.get(id(frame.depth))
            if entry is not None and entry[0]() is frame.depth:
                del self.entries[id(frame.depth)]
                entry[1].close()

    def _drop(self, key: int) -> None:
        with self.lock:
            entry = self.entries.get(key)
            if entry is not None and entry[0]() is None:
                del self.entries[key]
                entry[1].close()


class GrpcStages:
    """Each stage a separate service, balanced over its replicas; addresses as `stage_target` takes them. `tls`: an
    ovalgrasp.tls.TlsSettings (TLS when it names a CA). `frame_share`: the host's share folder
    (`host_share.share_folder()`), through which stages on this host get each frame's arrays without their bytes
    on the wire."""

    def __init__(self, decomposer: str, segmenter: str, proposer: str, scorer: str, deadlines: Deadlines = Deadlines(),
                 decomposer_image: bool = False, tls=None, frame_share: str | None = None):
        self.decomposer_image = decomposer_image
        self.addresses = {"decompose": decomposer, "segment": segmenter, "propose": proposer, "score": scorer}
        names = {"decompose": "ovalgrasp.v1.Decomposer", "segment": "ovalgrasp.v1.Segmenter",
                 "propose": "ovalgrasp.v1.GraspProposer", "score": "ovalgrasp.v1.Scorer"}
        credentials = tls.channel_credentials() if tls is not None else None
        self.channels = {}
        for s, a in self.addresses.items():
            options = [*CHANNEL_OPTIONS, ("grpc.service_config", _service_config(names[s]))]
            if "," in a:  # the authority (and TLS name) of a list: its first replica's, not the whole list
                options.append(("grpc.default_authority", a.split(",")[0].strip()))
            if credentials is None:
                self.channels[s] = grpc.aio.insecure_channel(stage_target(a), options=options)
            else:
                self.channels[s] = grpc.aio.secure_channel(stage_target(a), credentials,
                                                           options=[*options, *tls.channel_options()])
        self.deadlines = deadlines
        # The segmenter on this host gets the pixels this process decoded (not the client's PNG to decode again:
        # 13 ms at 1280×720); one elsewhere the client's compressed bytes.
        self.segmenter_rgb = "raw" if on_this_host(segmenter) else "encoded"
        # Masks cross between processes of this host as packed bits: no PNG encoded and decoded at each boundary.
        self.segmenter_bits, self.scorer_bits = on_this_host(segmenter), on_this_host(scorer)
        self._shared_frames = _SharedFrames(frame_share) if frame_share else None
        # Stages that take frames through the share folder; one that answers it has none is sent them inline.
        self.sharing = {s: self._shared_frames is not None and on_this_host(self.addresses[s])
                        for s in ("segment", "propose", "score")}
        self._share_misses = dict.fromkeys(self.sharing, 0)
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
            # The transport's details name addresses and ports: logged (app._error), never sent to the client.
            why = {grpc.StatusCode.DEADLINE_EXCEEDED: f"no answer within {timeout:.1f} s",
                   grpc.StatusCode.UNAVAILABLE: "no replica reachable, or its own backend is down"}.get(code, "failed")
            raise StageUnavailable(stage, f"{code.name}: {why}", detail=exc.details() or "") from None

    async def decompose(self, rid: str, task: str, frame: Frame | None = None) -> Decomposition:
        request = decomposer_pb2.DecomposeRequest(request_id=rid, task=task)
        if self.decomposer_image and frame is not None:
            request.image.png = rgb_bytes(frame)
        r = await self._call("decompose", self._decomposer.Decompose, request)
        self.backends["decompose"] = r.backend
        return decomposition_from_pb(r.decomposition)

    async def _call_with_frame(self, stage: str, method, frame: Frame, request_for):
        """`_call` with the request `request_for(shared)` builds: naming the frame's shared file where the stage
        takes them, else (and after a stage answers that it cannot map it) with the arrays inline."""
        shared = self._shared_frames.get(frame, self.sharing["segment"]) if self.sharing[stage] else None
        if shared is None:
            return await self._call(stage, method, request_for(None))
        try:
            answer = await self._call(stage, method, request_for(shared))
        except InvalidInput as exc:
            if not exc.field.endswith(".shared"):
                raise
            self._share_misses[stage] += 1
            if self._share_misses[stage] >= SHARE_MISSES:
                log.warning("%s cannot take frames through the share folder (%s: %s): sending them inline", stage,
                            exc.field, exc.problem)
                self.sharing[stage] = False
            return await self._call(stage, method, request_for(None))
        self._share_misses[stage] = 0
        return answer

    async def segment(self, rid: str, frame: Frame, d: Decomposition, target: TargetHint | None = None
                      ) -> Segmentation:
        def request_for(shared):
            request = segmenter_pb2.SegmentRequest(request_id=rid, decomposition=decomposition_to_pb(d),
                                                   has_target=target is not None, masks_as_bits=self.segmenter_bits)
            frame_to_pb(frame, rgb=self.segmenter_rgb, into=request.frame, shared=shared)
            if target is not None:
                request.target.CopyFrom(target_to_pb(target))
            return request
        r = await self._call_with_frame("segment", self._segmenter.Segment, frame, request_for)
        self.backends["segment"] = r.backend
        return segmentation_from_pb(r.object, r.parts, frame.depth.shape, r.ambiguous, r.candidates)

    async def propose(self, rid: str, frame: Frame, focus: np.ndarray | None = None) -> GraspSet:
        def request_for(shared):
            request = proposer_pb2.ProposeRequest(request_id=rid)
            frame_to_pb(frame, rgb=None, into=request.frame, shared=shared)
            if focus is not None:
                request.object_mask_png = encode_mask_png(focus)
            return request
        r = await self._call_with_frame("propose", self._proposer.Propose, frame, request_for)
        self.backends["propose"] = r.backend
        return grasps_from_pb(r.grasps)

    async def score(self, rid: str, frame: Frame, seg: Segmentation, grasps: GraspSet
                    ) -> tuple[ScoredGrasps, Heatmap]:
        def request_for(shared):
            request = scorer_pb2.ScoreRequest(request_id=rid, intrinsics=intrinsics_to_pb(frame.intrinsics),
                                              object=part_to_pb(seg.object, self.scorer_bits),
                                              parts=[part_to_pb(p, self.scorer_bits) for p in seg.parts],
                                              grasps=grasps_to_pb(grasps), heatmap_as_raw=self.scorer_bits)
            depth_to_pb(frame.depth, into=request.depth, shared=shared)
            return request
        try:
            r = await self._call_with_frame("score", self._scorer.Score, frame, request_for)
        finally:
            if self._shared_frames is not None:  # the pipeline's last call on the frame
                self._shared_frames.release(frame)
        self.backends["score"] = "heatmap"
        n = len(grasps)
        scores = [np.array(v, float) for v in (r.total_score, r.contact_score, r.z_axis_score)]
        order = np.array(r.order, int)
        if any(len(v) != n for v in scores) or len(r.z_axis_fallback) != n or ((order < 0) | (order >= n)).any():
            raise StageUnavailable("score", f"its scores or order do not fit the {n} grasps sent")
        try:
            heatmap = heatmap_from_pb(r, frame.depth.shape)
        except InvalidInput as exc:  # the scorer's answer at fault, not the client's request
            raise StageUnavailable("score", f"its heatmap: {exc}") from None
        return ScoredGrasps(order, *scores, np.array(r.z_axis_fallback, bool)), heatmap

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
