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
