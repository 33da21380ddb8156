"""Where few candidates hold the parts to grasp, the pipeline asks the proposer again, on those parts only."""
import asyncio

import numpy as np
import pytest

from ovalgrasp.camera import Intrinsics
from ovalgrasp.types import Frame, GraspSet, PartMask, Segmentation

INTR = Intrinsics(500.0, 500.0, 32.0, 24.0, 64, 48)


def _grasps_at(pixels: list[tuple[int, int]], depth: float = 1.0) -> GraspSet:
    """Grasps whose contacts project onto `pixels` (u, v) at `depth` metres."""
    contacts = np.array([[(u - INTR.cx) * depth / INTR.fx, (v - INTR.cy) * depth / INTR.fy, depth] for u, v in pixels])
    n = len(contacts)
    return GraspSet(np.tile(np.eye(4), (n, 1, 1)), contacts.reshape(-1, 3), np.full(n, 0.05), np.ones(n))


def _segmentation(found: bool = True, ambiguous: bool = False) -> Segmentation:
    obj = np.zeros((48, 64), bool)
    obj[10:40, 10:50] = True
    knob = np.zeros_like(obj)
    knob[10:14, 28:32] = True
    return Segmentation(PartMask("teapot", "object", True, 0.9, obj),
                        [PartMask("knob", "desirable", found, 0.6, knob if found else None),
                         PartMask("spout", "undesirable", True, 0.6, obj & ~knob)], ambiguous)


def test_the_proposer_is_asked_again_only_where_support_is_thin():
    from orchestrator.pipeline import MIN_DESIRABLE_SUPPORT, sparse_desirable
    seg = _segmentation()
    on_knob, elsewhere = [(29, 11)] * (MIN_DESIRABLE_SUPPORT - 1), [(15, 30)] * 50
    focus = sparse_desirable(seg, _grasps_at(on_knob + elsewhere), INTR)
    assert focus is not None and np.array_equal(focus, seg.parts[0].mask)
    assert sparse_desirable(seg, _grasps_at(on_knob + [(30, 12)] + elsewhere), INTR) is None  # enough hold it
    assert sparse_desirable(seg, GraspSet.empty(), INTR) is not None  # none at all: ask there
    assert sparse_desirable(_segmentation(found=False), _grasps_at(elsewhere), INTR) is None  # no part to aim at
    assert sparse_desirable(_segmentation(ambiguous=True), _grasps_at(elsewhere), INTR) is None  # no grasp is chosen


def test_a_mask_keeps_only_grasps_centred_and_touching_there():
    from grasp_proposer.antipodal import AntipodalSampler
    from sim.world import Placement, SceneSpec, World
    w = World(SceneSpec("mug", [Placement("mug", 3, 0.8, 0.0, 1.5)]))  # the handle to one side
    r = w.render()
    w.close()
    handle = np.isin(r.labels, [k + 1 for k, (_, part) in enumerate(w.part_labels) if part == "handle"])
    assert handle.sum() > 100
    grasps = AntipodalSampler().propose(r.depth, r.intrinsics, r.T_world_cam, handle)
    assert len(grasps) > 0
    pixels, ok = r.intrinsics.project(grasps.contacts)
    assert ok.all()
    ys, xs = np.nonzero(handle)
    gap = np.min(np.hypot(pixels[:, 0, None] - xs[None], pixels[:, 1, None] - ys[None]), axis=1)
    assert gap.max() <= 3  # on the handle, give or take the 6 mm voxels a contact is taken from


@pytest.fixture(scope="module")
def teapot():
    from sim.world import Placement, SceneSpec, World
    w = World(SceneSpec("teapot", [Placement("teapot", 0, 0.8, 0.0, 2.0)]))
    r = w.render()
    w.close()
    knob = np.isin(r.labels, [k + 1 for k, (_, part) in enumerate(w.part_labels) if part == "knob"])
    return Frame(r.rgb, r.depth, r.intrinsics, r.T_world_cam), knob


def test_a_small_part_to_grasp_gets_grasps_of_its_own(teapot):
    """A teapot's lid is lifted by its knob: the proposer's samples, spread over the pot, hold the lid around the knob
    (without the second pass the selected contact lies on the lid); asked again on the knob, it holds the knob."""
    from orchestrator.pipeline import run_pipeline
    from orchestrator.stages import LocalStages
    frame, knob = teapot
    result = asyncio.run(run_pipeline(LocalStages(), frame, "lift the lid of the teapot to add more leaves"))
    assert result.decomposition.desirable == ("knob",)
    assert "propose_focus" in result.timings
    (u, v), = frame.intrinsics.project(result.grasps.contacts[[result.selected]])[0]
    assert knob[v, u], "the selected grasp's contact is not on the knob"
