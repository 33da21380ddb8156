"""One conversion per boundary: what a stage is sent is what the client sent or the previous stage answered,
not a re-encoding of it; the scorer answers scores and order, not the grasps back."""
import asyncio

import numpy as np
import pytest

from ovalgrasp.codecs import decode_rgb, encode_mask_png
from ovalgrasp.launcher import start_stage
from ovalgrasp.types import Frame, Heatmap, PartMask
from ovalgrasp.wire import frame_from_pb, frame_to_pb, part_from_pb, part_to_pb
from sim.suite import load_scene


@pytest.fixture(scope="module")
def scene(suite_dir):
    return load_scene(suite_dir / "scenes" / "single-00-mug")


def test_the_clients_image_is_forwarded_as_sent_and_the_proposer_gets_depth_only(scene):
    import cv2
    jpeg = cv2.imencode(".jpg", cv2.cvtColor(scene.rgb, cv2.COLOR_RGB2BGR))[1].tobytes()
    frame = Frame(decode_rgb(jpeg), scene.depth, scene.intrinsics, scene.T_world_cam, rgb_encoded=jpeg)
    assert frame_to_pb(frame).rgb.png == jpeg
    depth_only = frame_to_pb(frame, rgb=None)
    assert not depth_only.HasField("rgb") and depth_only.depth.raw.data and depth_only.has_T_world_cam
    # A frame made in process (no client bytes) is encoded once, losslessly.
    assert np.array_equal(decode_rgb(frame_to_pb(Frame(scene.rgb, scene.depth, scene.intrinsics)).rgb.png), scene.rgb)
    # For a stage on this host the decoded pixels go as they are: the same frame comes out of the message.
    raw = frame_to_pb(frame, rgb="raw")
    assert raw.rgb.WhichOneof("data") == "raw"
    assert np.array_equal(frame_from_pb(raw).rgb, frame.rgb)
    with pytest.raises(ValueError, match="rgb"):
        frame_to_pb(frame, rgb=True)


def test_a_requests_frame_is_filled_in_place_with_what_a_whole_message_carries(scene):
    """The stage clients fill a request's frame and depth fields in place: a message handed to a constructor is
    copied whole (3.7 MB of depth at 1280×720, per stage). Same bytes on the wire either way."""
    from ovalgrasp.v1 import proposer_pb2, scorer_pb2, segmenter_pb2
    from ovalgrasp.wire import depth_from_pb, depth_to_pb
    frame = Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam, rgb_encoded=b"client bytes")
    for make, rgb in ((segmenter_pb2.SegmentRequest, "encoded"), (segmenter_pb2.SegmentRequest, "raw"),
                      (proposer_pb2.ProposeRequest, None)):
        filled = make(request_id="r")
        frame_to_pb(frame, rgb=rgb, into=filled.frame)
        assert filled.SerializeToString() == make(request_id="r", frame=frame_to_pb(frame, rgb=rgb)).SerializeToString()
    score = scorer_pb2.ScoreRequest(request_id="r")
    depth_to_pb(scene.depth, into=score.depth)
    assert np.array_equal(depth_from_pb(score.depth), scene.depth.astype(np.float32))


def test_a_mask_goes_on_as_it_came():
    mask = np.zeros((48, 64), bool)
    mask[10:20, 5:30] = True
    import cv2
    sent = cv2.imencode(".png", mask.astype(np.uint8) * 255, [cv2.IMWRITE_PNG_COMPRESSION, 0])[1].tobytes()
    assert sent != encode_mask_png(mask)  # so that an encoding on the way would show
    from ovalgrasp.v1 import common_pb2
    received = part_from_pb(common_pb2.PartMask(name="handle", role="desirable", found=True, confidence=0.8,
                                                mask_png=sent), mask.shape)
    assert np.array_equal(received.mask, mask)
    assert part_to_pb(received).mask_png == sent
    made_here = PartMask("handle", "desirable", True, 0.8, mask)
    assert part_to_pb(made_here).mask_png == encode_mask_png(mask)


def test_masks_between_processes_of_one_host_cross_as_packed_bits_and_go_elsewhere_as_png():
    from ovalgrasp.errors import InvalidInput
    mask = np.zeros((47, 63), bool)  # pixels not a multiple of 8
    mask[10:20, 5:30] = True
    mask[-1, -1] = True
    sent = part_to_pb(PartMask("handle", "desirable", True, 0.8, mask), as_bits=True)
    assert sent.mask_bits and not sent.mask_png
    received = part_from_pb(sent, mask.shape)
    assert np.array_equal(received.mask, mask) and received.png is None
    assert part_to_pb(received).mask_png == encode_mask_png(mask)  # on to another host: a PNG, made once
    sent.mask_bits = sent.mask_bits[:-1]
    with pytest.raises(InvalidInput) as err:
        part_from_pb(sent, mask.shape, "parts[0]")
    assert err.value.field == "parts[0].mask_bits" and "371 bytes" in str(err.value)


def test_stages_on_this_host_are_sent_packed_masks():
    import asyncio
    from orchestrator.stages import GrpcStages

    async def flags(segmenter, scorer):
        g = GrpcStages("127.0.0.1:1", segmenter, "127.0.0.1:1", scorer)
        try:
            return g.segmenter_bits, g.scorer_bits
        finally:
            await g.close()
    assert asyncio.run(flags("127.0.0.1:1,127.0.0.1:2", "localhost:3")) == (True, True)
    assert asyncio.run(flags("gpu-node.lab:50052", "127.0.0.1:3")) == (False, True)
    assert asyncio.run(flags("127.0.0.1:1", "10.0.0.5:3")) == (True, False)


def test_a_parts_edge_uncertainty_crosses_the_wire_and_is_checked():
    from ovalgrasp.errors import InvalidInput
    from ovalgrasp.v1 import common_pb2
    mask = np.zeros((48, 64), bool)
    mask[10:20, 5:30] = True
    sent = part_to_pb(PartMask("handle", "desirable", True, 0.8, mask, edge_px=12.5))
    assert part_from_pb(sent, mask.shape).edge_px == 12.5
    for bad in (-1.0, float("nan"), 1e6):
        msg = common_pb2.PartMask(name="handle", role="desirable", found=True, confidence=0.8,
                                  mask_png=encode_mask_png(mask), edge_px=bad)
        with pytest.raises(InvalidInput) as err:
            part_from_pb(msg, mask.shape, "parts[0]")
        assert err.value.field == "parts[0].edge_px"


def test_a_heatmap_is_converted_at_most_once():
    array = np.linspace(0, 255, 48 * 64, dtype=np.float32).reshape(48, 64)
    made_here = Heatmap(array)
    assert made_here.array is array and made_here.png is made_here.png  # encoded on first use, then kept
    off_the_wire = Heatmap(png=made_here.png)
    assert np.array_equal(off_the_wire.array, array.astype(np.uint8))
    assert off_the_wire.png is made_here.png
    with pytest.raises(ValueError):
        Heatmap()


def test_a_heatmap_goes_to_a_caller_on_this_host_raw_and_elsewhere_as_png():
    from ovalgrasp.errors import InvalidInput
    from ovalgrasp.v1 import scorer_pb2
    from ovalgrasp.wire import heatmap_from_pb, heatmap_to_pb
    array = np.linspace(-20, 300, 48 * 64, dtype=np.float32).reshape(48, 64)  # clipped to [0, 255] either way
    got = {}
    for as_raw in (True, False):
        response = scorer_pb2.ScoreResponse()
        heatmap_to_pb(Heatmap(array), response, as_raw)
        assert response.HasField("heatmap_raw") == as_raw and bool(response.heatmap_png) != as_raw
        got[as_raw] = heatmap_from_pb(scorer_pb2.ScoreResponse.FromString(response.SerializeToString()), (48, 64))
    assert np.array_equal(got[True].array, got[False].array) and got[True].png == got[False].png
    wrong = scorer_pb2.ScoreResponse()
    heatmap_to_pb(Heatmap(array[:, :32]), wrong, True)
    with pytest.raises(InvalidInput) as err:
        heatmap_from_pb(wrong, (48, 64))
    assert err.value.field == "heatmap_raw"


def test_a_frame_sent_twice_is_decoded_once_and_its_tabletop_lifted_once(scene):
    """The proposer's second call on a frame (the parts to grasp) finds the array, and so the tabletop analysis, of
    its first; another frame is decoded anew, and only the last two are kept."""
    from ovalgrasp.geometry import shared_tabletop
    from ovalgrasp.wire import RecentDepths, frame_from_pb
    depths = RecentDepths(size=2)
    msg = frame_to_pb(Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam), rgb=None)
    first = frame_from_pb(msg, need_rgb=False, depths=depths)
    again = frame_from_pb(msg, need_rgb=False, depths=depths)
    assert again.depth is first.depth and not first.depth.flags.writeable  # shared: nobody writes to it
    assert shared_tabletop(again.depth, again.intrinsics, again.T_world_cam) is shared_tabletop(
        first.depth, first.intrinsics, first.T_world_cam)
    other = frame_to_pb(Frame(scene.rgb, scene.depth + np.float32(0.001), scene.intrinsics, scene.T_world_cam),
                        rgb=None)
    moved = frame_from_pb(other, need_rgb=False, depths=depths)
    assert moved.depth is not first.depth and np.allclose(moved.depth, first.depth + 0.001)
    third = frame_to_pb(Frame(scene.rgb, scene.depth + np.float32(0.002), scene.intrinsics), rgb=None)
    frame_from_pb(third, need_rgb=False, depths=depths)  # pushes the first frame out (two are kept)
    assert frame_from_pb(msg, need_rgb=False, depths=depths).depth is not first.depth
    assert np.array_equal(frame_from_pb(msg, need_rgb=False).depth, scene.depth)  # without the memo: as before


def test_scores_over_grpc_are_the_in_process_scores(scene):
    """The scorer answers order and per-grasp scores only; the orchestrator joins them to the grasps it holds."""
    from orchestrator.stages import GrpcStages, LocalStages
    from ovalgrasp.types import Decomposition
    frame = Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam)
    local = LocalStages()
    d = Decomposition("mug", ("handle",), ("body",))
    seg = asyncio.run(local.segment("t", frame, d))
    grasps = asyncio.run(local.propose("t", frame))
    handle = seg.parts[0].mask
    focused = asyncio.run(local.propose("t", frame, handle))
    want, want_heat = asyncio.run(local.score("t", frame, seg, grasps))
    scorer, scorer_addr = start_stage("scorer.server")
    proposer, proposer_addr = start_stage("grasp_proposer.server")
    try:
        async def remote():
            stages = GrpcStages("127.0.0.1:1", "127.0.0.1:1", proposer_addr, scorer_addr)
            try:
                remote_grasps = await stages.propose("t", frame)
                remote_focused = await stages.propose("t", frame, handle)  # the mask travels as object_mask_png
                return remote_grasps, remote_focused, *await stages.score("t", frame, seg, grasps)
            finally:
                await stages.close()
        remote_grasps, remote_focused, got, heat = asyncio.run(remote())
        _bad_focus_masks_are_refused_by_name(proposer_addr, frame)
    finally:
        for p in (scorer, proposer):
            p.terminate()
            p.wait(10)
    np.testing.assert_allclose(remote_grasps.poses, grasps.poses, atol=1e-9)  # the proposer read depth alone
    assert 0 < len(focused) < len(grasps)
    np.testing.assert_allclose(remote_focused.poses, focused.poses, atol=1e-9)
    assert list(got.order) == list(want.order) and len(got.order) == len(grasps) > 0
    for name in ("total", "contact", "z_axis"):
        np.testing.assert_allclose(getattr(got, name), getattr(want, name), atol=1e-9)
    assert np.array_equal(got.z_fallback, want.z_fallback)
    assert heat.png[:4] == b"\x89PNG" and np.array_equal(heat.array, np.clip(want_heat.array, 0, 255).astype(np.uint8))


def _bad_focus_masks_are_refused_by_name(address, frame):
    import grpc
    from ovalgrasp.v1 import proposer_pb2, proposer_pb2_grpc
    H, W = frame.depth.shape
    with grpc.insecure_channel(address) as channel:
        stub = proposer_pb2_grpc.GraspProposerStub(channel)
        for bad in (b"not a png", encode_mask_png(np.ones((H // 2, W), bool))):
            request = proposer_pb2.ProposeRequest(request_id="t", frame=frame_to_pb(frame, rgb=None),
                                                  object_mask_png=bad)
            with pytest.raises(grpc.RpcError) as err:
                stub.Propose(request, timeout=30)
            assert err.value.code() == grpc.StatusCode.INVALID_ARGUMENT
            assert err.value.details().startswith("object_mask_png")
        empty = proposer_pb2.ProposeRequest(request_id="t", frame=frame_to_pb(frame, rgb=None),
                                            object_mask_png=encode_mask_png(np.zeros((H, W), bool)))
        from ovalgrasp.wire import grasps_from_pb
        assert len(grasps_from_pb(stub.Propose(empty, timeout=30).grasps)) == 0  # nothing to focus on: not an error


def test_raw_depth_off_the_wire_is_metres_with_invalid_pixels_zero_and_its_own_array():
    """float32 metres are taken as sent (one copy), 16-bit as millimetres unless `depth_scale` says otherwise; NaN,
    inf and negative values read 0 (no return); the array is the caller's to write."""
    from ovalgrasp.v1 import common_pb2 as pb
    from ovalgrasp.wire import depth_from_pb
    metres = np.array([[0.5, np.nan], [np.inf, -1.0]], np.float32)
    msg = pb.Image(raw=pb.RawArray(dtype="float32", shape=[2, 2], data=metres.tobytes()))
    depth = depth_from_pb(msg)
    assert depth.dtype == np.float32 and depth.tolist() == [[0.5, 0.0], [0.0, 0.0]]
    depth[0, 0] = 9.0
    assert depth_from_pb(msg)[0, 0] == np.float32(0.5)
    mm = np.array([[500, 0], [1234, 65535]], np.uint16)
    msg = pb.Image(raw=pb.RawArray(dtype="uint16", shape=[2, 2], data=mm.tobytes()))
    np.testing.assert_allclose(depth_from_pb(msg), mm * np.float32(0.001))
    msg.depth_scale = 0.0005
    np.testing.assert_allclose(depth_from_pb(msg), mm * np.float32(0.0005))
    msg = pb.Image(raw=pb.RawArray(dtype="float32", shape=[2, 2], data=metres.tobytes()), depth_scale=2.0)
    assert depth_from_pb(msg).tolist() == [[1.0, 0.0], [0.0, 0.0]]


def _put_frame(folder, frame):
    from ovalgrasp.host_share import HostFrames
    return HostFrames(folder).put({"depth": frame.depth, "rgb": frame.rgb})


def test_a_frame_through_the_share_folder_is_named_not_carried_and_read_as_sent(scene, tmp_path, monkeypatch):
    from ovalgrasp.host_share import SHARE_DIR_VARIABLE
    monkeypatch.setenv(SHARE_DIR_VARIABLE, str(tmp_path))
    frame = Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam)
    shared = _put_frame(tmp_path, frame)
    msg = frame_to_pb(frame, rgb="raw", shared=shared)
    assert msg.depth.WhichOneof("data") == msg.rgb.WhichOneof("data") == "shared"
    assert msg.ByteSize() < 1000  # no pixel on the wire
    got = frame_from_pb(msg)
    assert np.array_equal(got.depth, frame.depth) and np.array_equal(got.rgb, frame.rgb)
    assert not got.depth.flags.writeable and not got.rgb.flags.writeable  # the mapping itself, shared
    # A depth with holes written by another client is cleaned as raw depth is: its own copy, invalid pixels 0.
    holes = frame.depth.copy()
    holes[0, :3] = [np.nan, -1.0, np.inf]
    dirty = frame_to_pb(Frame(frame.rgb, holes, frame.intrinsics), rgb=None,
                        shared=_put_frame(tmp_path, Frame(frame.rgb, holes, frame.intrinsics)))
    cleaned = frame_from_pb(dirty, need_rgb=False).depth
    assert np.array_equal(cleaned, frame_from_pb(frame_to_pb(Frame(frame.rgb, holes, frame.intrinsics))).depth)
    assert cleaned.flags.writeable and (cleaned[0, :3] == 0).all()


@pytest.mark.parametrize("change, problem", [
    (dict(file="../../etc/passwd"), "file must be a name"),
    (dict(file="0" * 32 + ".frame"), "no file"),
    (dict(shape=[4000, 4000]), "fewer than"),
    (dict(dtype="float64"), "dtype must be"),
    (dict(offset=3), "offset"),
    (None, "no share folder"),
])
def test_a_shared_array_that_cannot_be_read_is_refused_naming_the_field(scene, tmp_path, monkeypatch, change, problem):
    from ovalgrasp.errors import InvalidInput
    from ovalgrasp.host_share import SHARE_DIR_VARIABLE
    frame = Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam)
    msg = frame_to_pb(frame, rgb=None, shared=_put_frame(tmp_path, frame))
    if change is None:
        monkeypatch.delenv(SHARE_DIR_VARIABLE, raising=False)  # a stage without the folder (another host's)
    else:
        monkeypatch.setenv(SHARE_DIR_VARIABLE, str(tmp_path))
        for key, value in change.items():
            if key == "shape":
                msg.depth.shared.shape[:] = value
            else:
                setattr(msg.depth.shared, key, value)
    with pytest.raises(InvalidInput) as err:
        frame_from_pb(msg, need_rgb=False)
    assert err.value.field == "frame.depth.shared"
    assert problem in err.value.problem


def test_stages_on_this_host_take_each_frame_through_the_share_folder_or_inline(scene, tmp_path):
    """Same answers either way: through the folder the stages were started with, and inline (after each stage
    answered it could not find the file) when the client names another."""
    import os

    from orchestrator.stages import SHARE_MISSES, GrpcStages, LocalStages
    from ovalgrasp.host_share import SHARE_DIR_VARIABLE
    from ovalgrasp.types import Decomposition
    frame = Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam)
    local = LocalStages()
    d = Decomposition("mug", ("handle",), ("body",))
    want_seg = asyncio.run(local.segment("t", frame, d))
    want_grasps = asyncio.run(local.propose("t", frame))
    want = asyncio.run(local.score("t", frame, want_seg, want_grasps))[0]
    env = {**os.environ, SHARE_DIR_VARIABLE: str(tmp_path / "share")}
    servers = [start_stage(m, env=env) for m in ("segmenter.server", "grasp_proposer.server", "scorer.server")]
    (tmp_path / "elsewhere").mkdir()
    try:
        async def remote(folder):
            stages = GrpcStages("127.0.0.1:1", servers[0][1], servers[1][1], servers[2][1], frame_share=str(folder))
            answers = []
            try:
                for _ in range(SHARE_MISSES):
                    seg = await stages.segment("t", frame, d)
                    grasps = await stages.propose("t", frame)
                    answers.append((seg, grasps, (await stages.score("t", frame, seg, grasps))[0],
                                    set(s for s, on in stages.sharing.items() if on)))
                    assert not stages._shared_frames.entries  # let go after the pipeline's last call, score
                return answers
            finally:
                await stages.close()
        answers = {name: asyncio.run(remote(tmp_path / name)) for name in ("share", "elsewhere")}
    finally:
        for p, _ in servers:
            p.terminate()
            p.wait(10)
    every = {"segment", "propose", "score"}
    assert [a[3] for a in answers["share"]] == [every] * SHARE_MISSES
    # Inline each time; sharing stops after SHARE_MISSES misses in a row (one may be a frame let go too early).
    assert [a[3] for a in answers["elsewhere"]] == [every] * (SHARE_MISSES - 1) + [set()]
    assert len(list((tmp_path / "share").glob("*.frame"))) == SHARE_MISSES  # one per pipeline, for its three stages
    for seg, grasps, scored, _ in [*answers["share"], *answers["elsewhere"]]:
        for got, expected in zip([seg.object, *seg.parts], [want_seg.object, *want_seg.parts]):
            assert np.array_equal(got.mask, expected.mask) and got.confidence == pytest.approx(expected.confidence)
        np.testing.assert_allclose(grasps.poses, want_grasps.poses, atol=1e-9)
        assert list(scored.order) == list(want.order)


def test_a_frame_is_shared_without_its_pixels_when_no_segmenter_on_this_host_reads_them(scene, tmp_path):
    from orchestrator.stages import _SharedFrames
    frame = Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam)
    depth_only = _SharedFrames(str(tmp_path / "a")).get(frame, with_rgb=False)
    both = _SharedFrames(str(tmp_path / "b")).get(frame, with_rgb=True)
    assert set(depth_only.offsets) == {"depth"} and set(both.offsets) == {"depth", "rgb"}
    assert (tmp_path / "a" / depth_only.file).stat().st_size == frame.depth.nbytes
