"""Open-vocabulary backends end to end on tiny random-weight models built from their configs (offline),
batching of concurrent requests, warm-up before SERVING, and the plugin loader.

Random weights make the answers noise: the tests check load paths, pre/post-processing, mask shapes,
score ranges, phrase batching and the service around them, not segmentation quality.
"""
import asyncio
import json
import os
import subprocess
import sys

import grpc
import numpy as np
import pytest

from ovalgrasp.types import Frame
from segmenter.batching import Batcher, QueueFull
from ovalgrasp.types import SegmentRequest
from segmenter.plugins import PluginUnavailable, part_vocabulary
from segmenter.registry import make_segmenter
from segmenter.tiny_models import build_all
from sim.suite import load_scene


@pytest.fixture(scope="session")
def tiny(tmp_path_factory):
    return build_all(tmp_path_factory.mktemp("tiny-models"))


def backend_kwargs(name, tiny, **extra):
    if name == "clipseg":
        return {"model": str(tiny["clipseg"]), "threshold": 0.0, "mask_threshold": 0.0, **extra}
    detector = tiny["owlv2" if name == "owlv2-sam" else "grounding-dino"]
    return {"detector": str(detector), "sam": str(tiny["sam"]), "threshold": 0.0, **extra}


BACKENDS = ["owlv2-sam", "grounding-dino-sam", "clipseg"]


@pytest.fixture(scope="module")
def frame(suite_dir):
    s = load_scene(suite_dir / "scenes" / "single-01-kettle")
    return Frame(s.rgb, s.depth, s.intrinsics, s.T_world_cam)


@pytest.mark.parametrize("name", BACKENDS)
def test_three_phrases_in_one_call_give_well_formed_masks(name, tiny, frame):
    seg = make_segmenter(name, **backend_kwargs(name, tiny)).segment(frame, "kettle", ["handle"], ["spout", "lid"])
    H, W = frame.depth.shape
    assert [(p.name, p.role) for p in seg.parts] == [("handle", "desirable"), ("spout", "undesirable"),
                                                     ("lid", "undesirable")]
    assert seg.object.role == "object" and seg.object.found and seg.object.mask.shape == (H, W)
    grown = seg.object.mask.copy()
    import cv2
    grown = cv2.dilate(grown.astype(np.uint8), np.ones((5, 5), np.uint8)) > 0
    for p in [seg.object, *seg.parts]:
        assert 0.0 <= p.confidence <= 1.0
        if p.found:
            assert p.mask.dtype == bool and p.mask.shape == (H, W) and p.mask.any()
        else:
            assert p.mask is None and p.confidence == 0.0
    for p in seg.parts:
        assert not p.found or not (p.mask & ~grown).any()  # parts lie on their object


@pytest.mark.parametrize("name", BACKENDS)
def test_nothing_above_the_threshold_is_not_found_not_an_error(name, tiny, frame):
    seg = make_segmenter(name, **backend_kwargs(name, tiny, threshold=1.01)).segment(frame, "flux capacitor",
                                                                                   ["widget"], ["gizmo"])
    assert not seg.object.found and not any(p.found for p in seg.parts)


@pytest.mark.parametrize("name", BACKENDS)
def test_a_batch_gives_what_each_request_gives_alone(name, tiny, frame):
    backend = make_segmenter(name, **backend_kwargs(name, tiny))
    small = Frame(frame.rgb[::2, ::2].copy(), frame.depth[::2, ::2].copy(), frame.intrinsics)
    requests = [SegmentRequest(frame, "kettle", ("handle",), ("spout", "lid")),
                SegmentRequest(small, "mug", ("handle",), ())]
    together = backend.segment_batch(requests)
    for r, batched in zip(requests, together):
        alone = backend.segment_batch([r])[0]
        for a, b in zip([alone.object, *alone.parts], [batched.object, *batched.parts]):
            assert a.found == b.found and abs(a.confidence - b.confidence) < 2e-3
            if a.found:
                iou = (a.mask & b.mask).sum() / max((a.mask | b.mask).sum(), 1)
                assert iou > 0.95


def test_missing_model_folder_is_a_clear_start_up_error(tmp_path):
    with pytest.raises(RuntimeError, match="cannot load .*nowhere"):
        make_segmenter("clipseg", model=str(tmp_path / "nowhere"))


def test_plugins_load_only_where_installed():
    for name, project in (("partglee", "PartGLEE"), ("vlpart", "VLPart")):
        with pytest.raises(PluginUnavailable, match=project):
            make_segmenter(name)
    assert part_vocabulary("kettle", ["handle", "spout"]) == ["kettle", "kettle:handle", "kettle:spout"]


def test_concurrent_requests_share_batches_and_a_bad_one_fails_alone(tiny, frame):
    backend = make_segmenter("clipseg", **backend_kwargs("clipseg", tiny))
    bad = Frame(np.zeros((4, 4), np.uint8), frame.depth, frame.intrinsics)  # not RGB: the processor refuses it

    async def scenario():
        batcher = Batcher(backend, max_batch=4, max_wait_s=0.2, max_queue=8)
        good = [SegmentRequest(frame, "kettle", ("handle",), ()) for _ in range(3)]
        results = await asyncio.gather(*(batcher.submit(r) for r in good),
                                       batcher.submit(SegmentRequest(bad, "kettle", ("handle",), ())),
                                       return_exceptions=True)
        sizes = list(batcher.batches)
        await batcher.stop()
        return results, sizes
    results, sizes = asyncio.run(scenario())
    assert sizes[0] == 4  # all four in one forward pass
    assert all(r.object.found for r in results[:3]) and isinstance(results[3], Exception)


def test_full_queue_refuses_at_once(tiny, frame):
    backend = make_segmenter("clipseg", **backend_kwargs("clipseg", tiny))

    async def scenario():
        batcher = Batcher(backend, max_batch=1, max_wait_s=0.0, max_queue=1)
        r = SegmentRequest(frame, "kettle", ("handle",), ())
        results = await asyncio.gather(*(batcher.submit(r) for _ in range(4)), return_exceptions=True)
        await batcher.stop()
        return results
    results = asyncio.run(scenario())
    assert any(isinstance(x, QueueFull) for x in results) and any(not isinstance(x, Exception) for x in results)


def test_service_serves_only_after_warm_up_and_reports_its_backend(tiny, frame):
    from grpc_health.v1 import health_pb2, health_pb2_grpc

    from ovalgrasp.types import Decomposition
    from ovalgrasp.v1 import segmenter_pb2, segmenter_pb2_grpc
    from ovalgrasp.wire import decomposition_to_pb, frame_to_pb
    env = {**os.environ, "OVALGRASP_SEGMENTER_BACKEND": "clipseg", "OVALGRASP_SEGMENTER_CLIPSEG": str(tiny["clipseg"]),
           "OVALGRASP_SEGMENTER_THRESHOLD": "0.0"}
    proc = subprocess.Popen([sys.executable, "-m", "segmenter.server", "--port", "0"], stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, env=env, text=True)
    try:
        line = proc.stdout.readline()  # printed once the model is loaded and warmed
        addr = f"127.0.0.1:{json.loads(line)['port']}"
        with grpc.insecure_channel(addr) as ch:
            health = health_pb2_grpc.HealthStub(ch).Check(health_pb2.HealthCheckRequest(), timeout=5)
            assert health.status == health_pb2.HealthCheckResponse.SERVING
            r = segmenter_pb2_grpc.SegmenterStub(ch).Segment(segmenter_pb2.SegmentRequest(
                frame=frame_to_pb(frame), decomposition=decomposition_to_pb(Decomposition("kettle", ("handle",), ()))),
                timeout=30)
            assert r.backend == "clipseg" and r.object.found and len(r.parts) == 1
    finally:
        proc.terminate()
        proc.wait(10)


def test_per_request_backends_run_side_by_side_not_in_batches(frame):
    from segmenter.geometric import GeometricSegmenter
    batcher_config = Batcher(GeometricSegmenter(), max_batch=8, max_wait_s=0.05)
    assert batcher_config.max_batch == 1 and batcher_config.concurrency == max(1, os.cpu_count() or 1)

    async def scenario():
        batcher = Batcher(GeometricSegmenter(), concurrency=2)
        r = SegmentRequest(frame, "kettle", ("handle",), ("spout",))
        results = await asyncio.gather(*(batcher.submit(r) for _ in range(3)))
        sizes = list(batcher.batches)
        await batcher.stop()
        return results, sizes
    results, sizes = asyncio.run(scenario())
    assert sizes == [1, 1, 1] and all(s.object.found and s.parts[0].found for s in results)
