"""The vectorised scorer against a straightforward per-grasp reference (ARCHITECTURE §3)."""
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from ovalgrasp.camera import Intrinsics
from scorer.core import (CLOSING_BOX_HALF, HOLD_SHORTLIST, Z_SEGMENT, HeatmapConfig, _fewest_held_first,
                         build_heatmap, score_grasps)

INTR = Intrinsics(100.0, 100.0, 32.0, 24.0, 64, 48)


def reference_score(heatmap, intr, pose, contact, points):
    """One grasp at a time, written from the paper's definition."""
    def lookup(p):
        if p is None or p[2] <= 0:
            return float(heatmap.min())
        u = int(np.rint(intr.fx * p[0] / p[2] + intr.cx))
        v = int(np.rint(intr.fy * p[1] / p[2] + intr.cy))
        if 0 <= u < intr.width and 0 <= v < intr.height:
            return float(heatmap[v, u])
        return float(heatmap.min())
    s_c = lookup(contact)
    R, o = pose[:3, :3], pose[:3, 3]
    best_box, best_any = None, None
    for p in points:
        local = R.T @ (p - o)
        zc = min(max(local[2], Z_SEGMENT[0]), Z_SEGMENT[1])
        d2 = local[0] ** 2 + local[1] ** 2 + (local[2] - zc) ** 2
        if best_any is None or d2 < best_any[0]:
            best_any = (d2, p)
        inside = (abs(local[0]) <= CLOSING_BOX_HALF[0] and abs(local[1]) <= CLOSING_BOX_HALF[1]
                  and Z_SEGMENT[0] <= local[2] <= Z_SEGMENT[1])
        if inside and (best_box is None or d2 < best_box[0]):
            best_box = (d2, p)
    chosen = best_box or best_any
    s_z = lookup(chosen[1] if chosen else None)
    return s_c + s_z, best_box is None


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), n_grasps=st.integers(1, 12), n_points=st.integers(1, 60))
def test_vectorised_matches_reference(seed, n_grasps, n_points):
    rng = np.random.default_rng(seed)
    heatmap = rng.uniform(0, 255, (INTR.height, INTR.width)).astype(np.float32)
    points = rng.uniform([-0.15, -0.1, 0.4], [0.15, 0.1, 0.7], (n_points, 3))
    poses = np.tile(np.eye(4), (n_grasps, 1, 1))
    poses[:, :3, :3] = Rotation.random(n_grasps, random_state=seed).as_matrix()
    poses[:, :3, 3] = rng.uniform([-0.2, -0.15, 0.2], [0.2, 0.15, 0.8], (n_grasps, 3))
    contacts = rng.uniform([-0.3, -0.2, -0.1], [0.3, 0.2, 0.8], (n_grasps, 3))  # some behind the camera
    scored = score_grasps(heatmap, INTR, poses, contacts, points, chunk=5)
    for i in range(n_grasps):
        total, fallback = reference_score(heatmap, INTR, poses[i], contacts[i], points)
        assert abs(scored.total[i] - total) < 1e-3
        assert scored.z_fallback[i] == fallback
    fb = scored.z_fallback[scored.order]
    assert np.all(np.diff(fb.astype(int)) >= 0)  # grasps holding an object point first …
    for group in (scored.order[~fb], scored.order[fb]):  # … each group by the paper's score
        assert np.all(np.diff(scored.total[group]) <= 1e-6)
    paper = score_grasps(heatmap, INTR, poses, contacts, points, chunk=5, holding_first=False)
    assert np.all(np.diff(paper.total[paper.order]) <= 1e-6)


def test_a_grasp_that_holds_nothing_of_the_object_ranks_after_one_that_does():
    """The z-axis fallback reads the nearest object point's heat: a grasp beside the object, on its neighbour,
    can score more than a grasp on it; it must not be the one executed."""
    heatmap = np.zeros((INTR.height, INTR.width), np.float32)
    heatmap[:, 32:] = 255.0  # the right half of the image is hot
    points = np.array([[0.05, 0.0, 0.5]])  # the object: one point on the hot side
    holding, beside = np.eye(4), np.eye(4)
    holding[:3, 3] = [0.05, 0.0, 0.5 - 0.1034]  # closes on the point
    beside[:3, 3] = [0.15, 0.0, 0.5 - 0.1034]  # 10 cm to the side: nothing of the object between its fingers
    contacts = np.array([[-0.02, 0.0, 0.5], [0.15, 0.0, 0.5]])  # the holding grasp's contact on the cold side
    scored = score_grasps(heatmap, INTR, np.stack([holding, beside]), contacts, points)
    assert list(scored.z_fallback) == [False, True] and scored.total[1] > scored.total[0]
    assert list(scored.order) == [0, 1]
    assert list(score_grasps(heatmap, INTR, np.stack([holding, beside]), contacts, points,
                             holding_first=False).order) == [1, 0]


def test_when_no_candidate_holds_the_object_none_is_selected():
    """The answer names why instead of selecting a grasp that would close on air or a neighbour."""
    from orchestrator.pipeline import GraspResult
    from ovalgrasp.types import Decomposition, Frame, GraspSet, PartMask, Segmentation
    heatmap = np.zeros((INTR.height, INTR.width), np.float32)
    points = np.array([[0.05, 0.0, 0.5]])
    holding, beside = np.eye(4), np.eye(4)
    holding[:3, 3] = [0.05, 0.0, 0.5 - 0.1034]
    beside[:3, 3] = [0.15, 0.0, 0.5 - 0.1034]
    mask = np.ones((INTR.height, INTR.width), bool)
    frame = Frame(np.zeros((INTR.height, INTR.width, 3), np.uint8), np.ones((INTR.height, INTR.width), np.float32), INTR)

    def answer(poses, object_found=True, veto=False):
        contacts = poses[:, :3, 3] + [0, 0, 0.1034]
        grasps = GraspSet(poses, contacts, np.full(len(poses), 0.05), np.ones(len(poses)))
        seg = Segmentation(PartMask("mug", "object", object_found, 0.9 if object_found else 0.0,
                                    mask if object_found else None))
        ranked = score_grasps(heatmap, INTR, poses, contacts, points if object_found else np.zeros((0, 3)),
                              avoid=np.ones(len(points), bool) if veto else None, avoid_policy="veto")
        return GraspResult("r", "t", Decomposition("mug", ("handle",), ()), seg, grasps, ranked, None, {}, {}, frame)

    held = answer(np.stack([beside, holding]))
    assert held.no_grasp_reason is None and held.selected == 1
    air = answer(np.stack([beside]))
    assert air.no_grasp_reason == "none_holds_the_object" and air.selected is None
    body = air.as_json()
    assert body["selected_grasp"] is None and body["no_grasp_reason"] == "none_holds_the_object"
    assert len(body["grasps"]) == 1 and body["grasps"][0]["z_axis_fallback"]
    assert answer(np.zeros((0, 4, 4))).no_grasp_reason == "no_candidates"
    assert answer(np.stack([holding]), veto=True).no_grasp_reason == "all_touch_avoided_parts"  # its one point avoided
    assert answer(np.stack([holding]), object_found=False).no_grasp_reason == "object_not_found"


def test_heatmap_follows_the_paper():
    shape = (48, 64)
    obj = np.zeros(shape, bool)
    obj[10:40, 10:50] = True
    handle = np.zeros(shape, bool)
    handle[10:40, 40:50] = True
    spout = np.zeros(shape, bool)
    spout[10:40, 10:18] = True
    H = build_heatmap(shape, obj, [(handle, 0.9)], [(spout, 0.8)], HeatmapConfig(blur_kernel=0))
    assert H.min() == 0 and H.max() == 255
    assert H[20, 45] == 255  # desirable part on the object is hottest
    assert H[0, 0] == 0  # background: nothing added
    assert H[0, 0] < H[20, 12] < H[20, 30] < H[20, 45]  # avoid (1 − 0.8) < body (1) < grasp (1 + 0.9)
    blurred = build_heatmap(shape, obj, [(handle, 0.9)], [(spout, 0.8)])
    assert 0 < blurred[20, 40] < 255  # the 3×3 blur softens the part edge


def test_off_image_contacts_score_the_minimum():
    heatmap = np.full((INTR.height, INTR.width), 100, np.float32)
    heatmap[0, 0] = 7
    poses = np.tile(np.eye(4), (2, 1, 1))
    contacts = np.array([[0, 0, -1.0], [10.0, 0, 0.5]])
    s = score_grasps(heatmap, INTR, poses, contacts, np.zeros((0, 3)))
    assert np.all(s.contact == 7) and np.all(s.z_axis == 7) and np.all(s.z_fallback)


def test_a_grasp_that_would_close_on_an_undesirable_part_ranks_after_one_that_does_not():
    """The heatmap reads two points of a grasp; the fingers close on every point between them. A grasp whose
    closing box holds points of a part to keep free (a label, a blade) loses to a clean one of lower score."""
    heatmap = np.zeros((INTR.height, INTR.width), np.float32)
    heatmap[:, 32:] = 255.0
    # the object: a hot stretch on the right (x ≥ 0), a cold one on the left; its points at x ≥ 0.07 are undesirable
    points = np.array([[x, 0.0, 0.5] for x in np.linspace(-0.1, 0.1, 21)])
    avoid = points[:, 0] >= 0.07
    clean, touching = np.eye(4), np.eye(4)
    clean[:3, 3] = [-0.05, 0.0, 0.5 - 0.05]  # closes on the cold left stretch only
    touching[:3, 3] = [0.06, 0.0, 0.5 - 0.05]  # hot, but its box reaches the undesirable points
    contacts = np.array([[-0.05, 0.0, 0.5], [0.06, 0.0, 0.5]])
    poses = np.stack([clean, touching])
    plain = score_grasps(heatmap, INTR, poses, contacts, points)
    assert plain.total[1] > plain.total[0] and list(plain.order) == [1, 0]
    assert list(score_grasps(heatmap, INTR, poses, contacts, points, avoid=avoid).order) == [0, 1]
    assert list(score_grasps(heatmap, INTR, poses, contacts, points, avoid=avoid, holding_first=False).order) == [1, 0]
    # the avoid policy: veto leaves the touching grasp out, off ranks by score alone
    assert list(score_grasps(heatmap, INTR, poses, contacts, points, avoid=avoid, avoid_policy="veto").order) == [0]
    assert list(score_grasps(heatmap, INTR, poses, contacts, points, avoid=avoid, avoid_policy="off").order) == [1, 0]


def test_scoring_settings_come_from_the_environment_and_are_checked(monkeypatch):
    import pytest
    from pydantic import ValidationError

    from scorer.core import ScoringConfig
    from scorer.settings import ScorerSettings
    assert ScorerSettings().config() == ScoringConfig()
    monkeypatch.setenv("OVALGRASP_SCORER_ORDER", "paper")
    monkeypatch.setenv("OVALGRASP_SCORER_AVOID", "veto")
    assert (ScorerSettings().config().order, ScorerSettings().config().avoid) == ("paper", "veto")
    monkeypatch.setenv("OVALGRASP_SCORER_AVOID", "sometimes")
    with pytest.raises(ValidationError, match="avoid"):
        ScorerSettings()
    with pytest.raises(ValueError, match="order must be one of"):
        ScoringConfig(order="best")


def test_equal_scores_go_to_the_grasp_clear_of_the_undesirable_parts_edge():
    """Both grasps read full heat, but one's contact sits on the edge of a part to avoid (a handle's end where the
    blade starts): the clearer one ranks first; the paper's order keeps the proposer's."""
    import cv2
    heatmap = np.full((INTR.height, INTR.width), 255.0, np.float32)
    undesirable = np.zeros((INTR.height, INTR.width), bool)
    undesirable[:, 40:] = True  # columns from 40 on
    clearance = np.minimum(cv2.distanceTransform((~undesirable).astype(np.uint8), cv2.DIST_L2, 3), 8.0)
    contacts = np.array([[0.035, 0.0, 0.5], [-0.05, 0.0, 0.5]])  # columns 39 (at the edge) and 22
    poses = np.tile(np.eye(4), (2, 1, 1))
    poses[:, :3, 3] = contacts - [0, 0, 0.1034]
    points = contacts.copy()
    scored = score_grasps(heatmap, INTR, poses, contacts, points, clearance=clearance)
    assert scored.total[0] == scored.total[1] and list(scored.order) == [1, 0]
    assert list(score_grasps(heatmap, INTR, poses, contacts, points, clearance=clearance,
                             holding_first=False).order) == [0, 1]


def test_equal_scores_go_to_the_grasp_clear_of_the_objects_other_parts_too():
    """A body to grasp round a label the task does not name: the label is neither desirable nor undesirable, but a
    finger pad centred on the body's edge presses it too. Of two grasps on full heat, the one 2 px from the label
    ranks after the one 50 px away."""
    from ovalgrasp.types import GraspSet, PartMask, Segmentation
    from scorer.core import score_segmented
    intr = Intrinsics(500.0, 500.0, 320.0, 240.0, 640, 480)  # full size: the cap is 5 px of a 640-wide image
    depth = np.full((intr.height, intr.width), 0.5)
    obj = np.zeros(depth.shape, bool)
    obj[100:400, 100:500] = True
    body = obj.copy()
    body[200:300] = False  # the label's rows
    contacts = np.array([[0.0, (198 - 240) * 0.001, 0.5], [0.0, (150 - 240) * 0.001, 0.5]])  # rows 198 and 150
    poses = np.tile(np.eye(4), (2, 1, 1))
    poses[:, :3, 3] = contacts - [0, 0, 0.1034]
    grasps = GraspSet(poses, contacts, np.full(2, 0.05), np.ones(2))
    seg = Segmentation(PartMask("jar", "object", True, 0.9, obj), [PartMask("body", "desirable", True, 0.9, body)])
    scored, _ = score_segmented(seg, grasps, depth, intr)
    assert scored.total[0] == scored.total[1] and list(scored.order) == [1, 0]


def test_a_part_whose_edge_is_uncertain_keeps_equal_grasps_farther_from_it():
    """A cut placed by a length prior (edge_px): of two grasps on full heat, the one 8 px from the part to avoid
    beats the one 17 px away only while the edge is as drawn; uncertain by 20 px, the farther one ranks first."""
    from ovalgrasp.types import GraspSet, PartMask, Segmentation
    from scorer.core import score_segmented
    depth = np.full((INTR.height, INTR.width), 0.5)
    obj = np.zeros(depth.shape, bool)
    obj[20:28, 4:60] = True
    holding, avoided = obj.copy(), obj.copy()
    holding[:, 40:] = False
    avoided[:, :40] = False
    contacts = np.array([[(32 - 32) * 0.005, 0.0, 0.5], [(23 - 32) * 0.005, 0.0, 0.5]])  # columns 32 and 23
    poses = np.tile(np.eye(4), (2, 1, 1))
    poses[:, :3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]  # closing across the part (image rows), not along it
    poses[:, :3, 3] = contacts - [0, 0, 0.1034]
    grasps = GraspSet(poses, contacts, np.full(2, 0.05), np.ones(2))

    def order(edge_px):
        seg = Segmentation(PartMask("knife", "object", True, 0.9, obj),
                           [PartMask("handle", "desirable", True, 0.9, holding, edge_px=edge_px),
                            PartMask("blade", "undesirable", True, 0.9, avoided, edge_px=edge_px)])
        scored, _ = score_segmented(seg, grasps, depth, INTR)
        assert scored.total[0] == scored.total[1]
        return list(scored.order)
    assert order(0.0) == [0, 1]  # both past the 5 px cap: the proposer's order stands
    assert order(20.0) == [1, 0]


def test_where_no_grasp_holds_the_part_asked_for_the_nearest_one_to_it_ranks_first():
    """A fork handed over by its tines, lying flat: no candidate closes on the tines, and every one on the handle
    reads the same heat and no clearance. The one nearest the tines ranks first, leaving most of the handle to the
    guest; the paper's order keeps the proposer's."""
    from ovalgrasp.types import GraspSet, PartMask, Segmentation
    from scorer.core import ScoringConfig, score_segmented
    depth = np.full((INTR.height, INTR.width), 0.5)
    obj = np.zeros(depth.shape, bool)
    obj[20:28, 4:60] = True
    tines, handle = obj.copy(), obj.copy()
    tines[:, :44] = False
    handle[:, 44:] = False
    contacts = np.array([[(20 - 32) * 0.005, 0.0, 0.5], [(38 - 32) * 0.005, 0.0, 0.5]])  # columns 20 and 38
    poses = np.tile(np.eye(4), (2, 1, 1))
    poses[:, :3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    poses[:, :3, 3] = contacts - [0, 0, 0.1034]
    grasps = GraspSet(poses, contacts, np.full(2, 0.05), np.ones(2))
    seg = Segmentation(PartMask("fork", "object", True, 0.9, obj),
                       [PartMask("tines", "desirable", True, 0.9, tines),
                        PartMask("handle", "undesirable", True, 0.9, handle)])
    scored, _ = score_segmented(seg, grasps, depth, INTR)
    assert scored.total[0] == scored.total[1] and list(scored.order) == [1, 0]
    paper, _ = score_segmented(seg, grasps, depth, INTR, ScoringConfig(order="paper"))
    assert list(paper.order) == [0, 1]


def test_equal_scores_go_to_the_grasp_that_holds_the_least_of_the_object_between_its_fingers():
    """Both grasps read the same heat and no clearance: one closes round a thin rod whose section ends within its
    fingers, the other presses a stretch of a slab that goes on past them. The rod's ranks first; the paper's order
    keeps the proposer's."""
    heatmap = np.full((INTR.height, INTR.width), 255.0, np.float32)
    ys = np.linspace(-0.01, 0.01, 3)
    slab = np.array([[x, y, 0.5] for x in np.linspace(-0.13, -0.03, 11) for y in ys])
    rod = np.array([[x, y, 0.5] for x in (0.075, 0.085) for y in ys])
    poses = np.tile(np.eye(4), (2, 1, 1))
    poses[:, :3, 3] = [[-0.08, 0.0, 0.5 - 0.1034], [0.08, 0.0, 0.5 - 0.1034]]
    contacts = np.array([[-0.08, 0.0, 0.5], [0.08, 0.0, 0.5]])
    scored = score_grasps(heatmap, INTR, poses, contacts, np.concatenate([slab, rod]))
    assert scored.total[0] == scored.total[1] and not scored.z_fallback.any()
    assert list(scored.order) == [1, 0]
    paper = score_grasps(heatmap, INTR, poses, contacts, np.concatenate([slab, rod]), holding_first=False)
    assert list(paper.order) == [0, 1]
    # Only the proposer's first few level grasps are reordered: a rod grasp after a dozen slab grasps stays last.
    many = np.concatenate([np.repeat(poses[:1], HOLD_SHORTLIST, axis=0), poses[1:]])
    many_contacts = np.concatenate([np.repeat(contacts[:1], HOLD_SHORTLIST, axis=0), contacts[1:]])
    late = score_grasps(heatmap, INTR, many, many_contacts, np.concatenate([slab, rod]))
    assert list(late.order) == list(range(HOLD_SHORTLIST + 1))
    # Holds within HOLD_MARGIN of the fewest are one tier, in the proposer's order: a few points are the view.
    level = [np.zeros(3)]
    assert list(_fewest_held_first(np.arange(3), level, np.array([30, 27, 10]))) == [2, 0, 1]
    assert list(_fewest_held_first(np.arange(3), level, np.array([30, 27, 26]))) == [0, 1, 2]
