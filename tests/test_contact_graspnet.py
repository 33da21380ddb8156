"""Contact-GraspNet in plain torch: ops against brute force, strict checkpoint loading, the input path."""
import hashlib
import logging

import numpy as np
import pytest
import torch

from grasp_proposer.cgn_model import FusedMLP, PointConv, ball_query, farthest_point_sample, mlp
from grasp_proposer.contact_graspnet import CheckpointError, ContactGraspNetProposer, default_checkpoint, load_model


@pytest.mark.parametrize("impl", ["kdtree", "dense"])
def test_ball_query_takes_the_first_points_in_index_order(impl):
    import grasp_proposer.cgn_model as cgn
    query = cgn._ball_query_kdtree if impl == "kdtree" else cgn._ball_query_dense
    g = torch.Generator().manual_seed(0)
    src, dst = torch.rand(300, 3, generator=g, dtype=torch.float64), torch.rand(20, 3, generator=g, dtype=torch.float64)
    for (nb, ok), r in zip(query(src, dst, [0.2, 0.3], 16), [0.2, 0.3]):
        for i in range(len(dst)):
            inside = torch.nonzero(torch.linalg.norm(src - dst[i], dim=1) <= r)[:, 0][:16]
            assert torch.equal(nb[i][ok[i]], inside)


def test_farthest_point_sample_is_farthest_first():
    pos = torch.tensor([[0.0, 0, 0], [1, 0, 0], [0.1, 0, 0], [0.5, 0, 0]])
    assert farthest_point_sample(pos, 3).tolist() == [0, 1, 3]


def test_point_conv_matches_torch_geometric_rule():
    """Max over local_nn([x_j, pos_j − pos_i]) with edges src == dst (by index) dropped and i → i added."""
    g = torch.Generator().manual_seed(1)
    src_pos, x = torch.rand(40, 3, generator=g), torch.rand(40, 5, generator=g)
    centres = torch.tensor([0, 7, 3, 20])
    dst_pos = src_pos[centres]
    net = mlp((8, 16, 12)).eval()
    (nb, ok), = ball_query(src_pos, dst_pos, [0.5], max_neighbours=10)
    out = PointConv(net)(x, src_pos, dst_pos, nb, ok)
    for i in range(len(centres)):
        sources = [int(j) for j in nb[i][ok[i]] if int(j) != i] + [i]
        msgs = torch.cat([x[sources], src_pos[sources] - dst_pos[i]], dim=1)
        assert torch.allclose(out[i], net(msgs).max(dim=0).values, atol=1e-5)


def test_folded_batchnorm_is_exact():
    net = mlp((6, 32, 16))
    for m in net.modules():
        if isinstance(m, torch.nn.BatchNorm1d):  # non-trivial statistics, negative scales included
            m.running_mean.uniform_(-1, 1)
            m.running_var.uniform_(0.5, 2)
            m.weight.data.uniform_(-2, 2)
            m.bias.data.uniform_(-1, 1)
    net.eval()
    x_src, rel = torch.randn(30, 3), torch.randn(7, 9, 3)
    neighbours = torch.randint(0, 30, (7, 9))
    msg = torch.cat([x_src[neighbours], rel], dim=2)
    fused = FusedMLP(net)
    with torch.no_grad():
        assert torch.allclose(fused(msg.reshape(-1, 6)), net(msg.reshape(-1, 6)), atol=1e-5)
        expected = net(msg.reshape(-1, 6)).reshape(7, 9, -1).max(dim=1).values
        assert torch.allclose(fused.max_over_neighbours(x_src, rel, neighbours), expected, atol=1e-5)


@pytest.fixture(scope="module")
def checkpoint():
    return default_checkpoint()


def test_checkpoint_loads_strictly_and_logs_its_checksum(checkpoint, caplog):
    with caplog.at_level(logging.INFO):
        _, digest = load_model(checkpoint, "cpu")
    assert digest == hashlib.sha256(checkpoint.read_bytes()).hexdigest()
    assert digest in caplog.text


def test_missing_or_mismatched_checkpoint_is_refused(tmp_path, checkpoint):
    with pytest.raises(CheckpointError, match="not found"):
        load_model(tmp_path / "nope.pth", "cpu")
    state = torch.load(checkpoint, map_location="cpu", weights_only=True)["state_dict"]
    state.pop(next(iter(state)))
    torch.save({"state_dict": state}, tmp_path / "partial.pth")
    with pytest.raises(CheckpointError, match="does not match"):
        load_model(tmp_path / "partial.pth", "cpu")
    (tmp_path / "junk.pth").write_bytes(b"not a checkpoint")
    with pytest.raises(CheckpointError, match="cannot read"):
        load_model(tmp_path / "junk.pth", "cpu")


def test_grasps_on_a_simulated_mug_follow_the_contract(suite_dir):
    from ovalgrasp.camera import backproject
    from sim.suite import load_scene
    scene = load_scene(suite_dir / "scenes" / "single-00-mug")
    grasps = ContactGraspNetProposer().propose(scene.depth, scene.intrinsics, scene.T_world_cam)
    assert len(grasps) >= 1
    R = grasps.poses[:, :3, :3]
    assert np.allclose(R.transpose(0, 2, 1) @ R, np.eye(3), atol=1e-4)
    origin = grasps.contacts + (grasps.widths / 2)[:, None] * R[:, :, 0] - 0.1034 * R[:, :, 2]
    assert np.allclose(origin, grasps.poses[:, :3, 3], atol=1e-6)
    assert np.all((grasps.widths > 0) & (grasps.widths <= 0.10))
    obj, _ = backproject(scene.depth, scene.intrinsics, scene.object_mask(0))
    nearest = np.min(np.linalg.norm(grasps.contacts[:, None] - obj[None], axis=2), axis=1)
    assert np.median(nearest) < 0.01  # contacts lie on the mug


def _start_proposer(env_extra):
    import json
    import os
    import subprocess
    import sys
    env = dict(os.environ, OVALGRASP_PROPOSER_BACKEND="contact-graspnet", **env_extra)
    p = subprocess.Popen([sys.executable, "-m", "grasp_proposer.server", "--port", "0"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, env=env, text=True)
    line = p.stdout.readline()
    return p, (json.loads(line)["port"] if line else None)


def test_proposer_service_serves_contact_graspnet(suite_dir):
    import grpc

    from ovalgrasp.types import Frame
    from ovalgrasp.v1 import proposer_pb2, proposer_pb2_grpc
    from ovalgrasp.wire import frame_to_pb
    from sim.suite import load_scene
    p, port = _start_proposer({})
    try:
        scene = load_scene(suite_dir / "scenes" / "single-00-mug")
        frame = frame_to_pb(Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam))
        with grpc.insecure_channel(f"127.0.0.1:{port}") as ch:
            r = proposer_pb2_grpc.GraspProposerStub(ch).Propose(proposer_pb2.ProposeRequest(frame=frame), timeout=120)
        assert r.backend == "contact-graspnet" and len(r.grasps.width_m) >= 1
    finally:
        p.terminate()
        p.wait()


def test_proposer_service_refuses_to_start_on_a_bad_checkpoint(tmp_path):
    (tmp_path / "bad.pth").write_bytes(b"junk")
    p, port = _start_proposer({"OVALGRASP_PROPOSER_CHECKPOINT": str(tmp_path / "bad.pth")})
    assert port is None and p.wait(timeout=60) != 0
    assert "cannot read checkpoint" in p.stderr.read()


def test_in_process_stages_honour_the_proposer_setting(monkeypatch):
    from orchestrator.stages import LocalStages
    monkeypatch.setenv("OVALGRASP_PROPOSER_BACKEND", "contact-graspnet")
    assert LocalStages().backends["propose"] == "contact-graspnet"
    monkeypatch.setenv("OVALGRASP_PROPOSER_BACKEND", "antipodal")
    assert LocalStages().backends["propose"] == "antipodal"


def test_fused_proposals_keep_the_samplers_first_drop_repeats_and_name_each_source(suite_dir):
    from grasp_proposer.antipodal import AntipodalSampler
    from grasp_proposer.fused import FUSED_SAME_M, FusedProposer, duplicates_of
    from ovalgrasp.wire import grasps_from_pb, grasps_to_pb
    from sim.suite import load_scene
    scene = load_scene(suite_dir / "scenes" / "single-00-mug")
    sampler, network = AntipodalSampler(), ContactGraspNetProposer()
    alone = [m.propose(scene.depth, scene.intrinsics, scene.T_world_cam) for m in (sampler, network)]
    fused = FusedProposer((sampler, network)).propose(scene.depth, scene.intrinsics, scene.T_world_cam)
    n = len(alone[0])
    assert fused.sources[:n] == ("antipodal",) * n and np.allclose(fused.poses[:n], alone[0].poses)
    added = fused.poses[n:]
    assert 0 < len(added) == alone[1].poses.shape[0] - duplicates_of(alone[0].poses, alone[1].poses).sum()
    assert set(fused.sources[n:]) == {"contact-graspnet"} and not duplicates_of(fused.poses[:n], added).any()
    # a pose moved by less than the tolerance repeats its original; the closing direction's sign does not matter
    flipped = alone[0].poses[:1].copy()
    flipped[:, :3, 0] *= -1
    flipped[:, :3, 1] *= -1
    flipped[:, :3, 3] += [FUSED_SAME_M / 2, 0, 0]
    assert duplicates_of(alone[0].poses, flipped).all()
    assert grasps_from_pb(grasps_to_pb(fused)).sources == fused.sources  # the sources cross the wire


def test_in_process_stages_build_the_fused_proposer(monkeypatch):
    from orchestrator.stages import LocalStages
    monkeypatch.setenv("OVALGRASP_PROPOSER_BACKEND", "fused")
    stages = LocalStages()
    assert stages.backends["propose"] == "fused"
    assert [m.name for m in stages.proposer.members] == ["antipodal", "contact-graspnet"]


@pytest.mark.skipif(torch.cuda.is_available(), reason="needs a machine where the CUDA device is missing")
def test_a_failing_fused_member_is_left_out_and_all_failing_fail_the_request(suite_dir):
    from grasp_proposer.antipodal import AntipodalSampler
    from grasp_proposer.contact_graspnet import CGNConfig
    from grasp_proposer.fused import FusedProposer
    from sim.suite import load_scene
    scene = load_scene(suite_dir / "scenes" / "single-00-mug")
    sampler = AntipodalSampler()
    # the configured device is not there at run time (no CUDA on this machine): the network raises when it runs
    gone = ContactGraspNetProposer(CGNConfig(device="cuda"), model=ContactGraspNetProposer().model)
    fused = FusedProposer((sampler, gone)).propose(scene.depth, scene.intrinsics, scene.T_world_cam)
    alone = sampler.propose(scene.depth, scene.intrinsics, scene.T_world_cam)
    assert len(fused) == len(alone) > 0 and set(fused.sources) == {"antipodal"}
    with pytest.raises(AssertionError, match="CUDA"):
        FusedProposer((gone,)).propose(scene.depth, scene.intrinsics, scene.T_world_cam)
