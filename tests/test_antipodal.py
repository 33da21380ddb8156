"""The analytic antipodal sampler on rendered scenes, judged by the simulated executor."""
import numpy as np
import pytest

from grasp_proposer.antipodal import AntipodalSampler
from ovalgrasp.camera import backproject
from sim.world import Placement, SceneSpec, World


@pytest.fixture(scope="module", params=["scissors", "mug"])
def world_and_grasps(request):
    w = World(SceneSpec(request.param, [Placement(request.param, 3, 0.8, 0.0, 0.3)]))
    r = w.render()
    grasps = AntipodalSampler().propose(r.depth, r.intrinsics, r.T_world_cam)
    yield request.param, w, r, grasps
    w.close()


def test_contacts_are_seen_points_of_the_object(world_and_grasps):
    _, _, r, grasps = world_and_grasps
    assert len(grasps) > 0
    seen, _ = backproject(r.depth, r.intrinsics, r.labels > 0)
    nearest = np.min(np.linalg.norm(grasps.contacts[:, None] - seen[None, ::4], axis=2), axis=1)
    assert np.percentile(nearest, 95) < 0.006  # on a seen surface, not where a finger pad would be in the air


def test_frames_keep_the_contract(world_and_grasps):
    _, _, _, grasps = world_and_grasps
    R = grasps.poses[:, :3, :3]
    assert np.allclose(np.einsum("nij,nik->njk", R, R), np.eye(3), atol=1e-6)
    assert np.allclose(np.linalg.det(R), 1.0, atol=1e-6)
    # The contact is under the contact finger's pad: within the pad's extent of the ideal contact point.
    ideal = grasps.poses[:, :3, 3] - (grasps.widths / 2)[:, None] * R[:, :, 0] + 0.1034 * R[:, :, 2]
    local = np.einsum("nji,nj->ni", R, grasps.contacts - ideal)
    assert np.all(np.abs(local[:, 1]) <= 0.013) and np.all(np.abs(local[:, 2]) <= 0.05)


def test_one_of_the_best_grasps_lifts_the_object(world_and_grasps):
    name, w, _, grasps = world_and_grasps  # a 1 cm tall pair of scissors lying flat included
    outcomes = [w.execute_grasp(grasps.poses[i], 0, min(grasps.widths[i], 0.1)) for i in range(min(3, len(grasps)))]
    assert any(o.lifted for o in outcomes), [o.reason for o in outcomes]


def test_the_terms_of_each_hold_are_the_grasps_own(world_and_grasps):
    """propose_explained (bench_grasp_oracle --dump) answers propose's grasps, each with the terms of its hold: the
    grip within the object's height, levers within its reach, the approach as the pose says."""
    name, w, r, grasps = world_and_grasps
    explained, terms = AntipodalSampler().propose_explained(r.depth, r.intrinsics, r.T_world_cam)
    assert np.array_equal(explained.poses, grasps.poses) and np.array_equal(explained.widths, grasps.widths)
    assert all(len(v) == len(grasps) for v in terms.values())
    assert np.array_equal(terms["width"], grasps.widths)
    assert np.all(terms["lever"] <= 0.15) and np.all(terms["twist_arm"] <= np.linalg.norm([0.15, 0.15]))
    assert np.all(terms["grip_height"] > 0) and np.all(terms["grip_height"] <= terms["body_height"] + 0.01)
    assert np.all(terms["seen_points"] <= terms["held_points"]) and np.all(terms["body_volume"] > 0)
    assert np.allclose(terms["down"], -np.einsum("ij,nj->ni", r.T_world_cam[:3, :3], grasps.poses[:, :3, 2])[:, 2])
