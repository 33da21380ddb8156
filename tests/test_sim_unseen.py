"""The unseen family, its cameras and backgrounds, its suite and its evaluation (sim/objects_unseen.py …)."""
import json
import math
import re

import numpy as np
import pytest

from ovalgrasp.camera import backproject
from sim.objects import OBJECT_BUILDERS
from sim.objects_unseen import UNSEEN_BUILDERS, MeshGeom
from sim.world import build_spec
from sim.sensor import realsense_depth
from sim.tasks_unseen import TOPDOWN_TASKS, UNSEEN_TASKS
from sim.world import TABLE_TOP, Backdrop, Placement, RigCamera, SceneSpec, World

COLOUR_OR_PLACE = re.compile(r"\b(red|blue|green|yellow|black|white|grey|gray|orange|purple|pink|brown|silver|left|"
                             r"right|big|small|large|little|tall|short|nearest|closest|second|other)\b")


def test_family_is_new_and_large():
    assert len(UNSEEN_BUILDERS) >= 22
    assert not set(UNSEEN_BUILDERS) & set(OBJECT_BUILDERS)
    assert all(name == name.lower() for name in UNSEEN_BUILDERS)


def test_every_type_builds_deterministically_from_meshes():
    for name in UNSEEN_BUILDERS:
        a, b, c = build_spec(name, 7), build_spec(name, 7), build_spec(name, 8)
        assert a == b and a != c, name
        assert set(g.part for g in a.geoms) == set(a.parts), name
        assert any(isinstance(g, MeshGeom) for g in a.geoms), name
        assert 0 < a.mass < 2 and a.yaw_range[0] < a.yaw_range[1]
        pts = np.vstack([g.points() for g in a.geoms if isinstance(g, MeshGeom)])
        assert abs(pts[:, 2].min()) < 1e-6  # rests on z = 0


def test_tasks_name_only_parts_the_type_has():
    assert set(UNSEEN_TASKS) == set(UNSEEN_BUILDERS)
    for name, tasks in UNSEEN_TASKS.items():
        parts = set(build_spec(name, 0).parts)
        assert 2 <= len(tasks) <= 3, name
        for t in tasks:
            assert t.object == name and name in t.text, t
            assert t.desirable and set(t.desirable) <= parts and set(t.undesirable) <= parts, t
            assert not set(t.desirable) & set(t.undesirable), t
            assert not COLOUR_OR_PLACE.search(t.text), t  # usable for the look-alike trials
    for name, j in TOPDOWN_TASKS:
        assert j < len(UNSEEN_TASKS[name])


def _head_view(x=0.75):
    return RigCamera(pos=(0.0, 0.0, 1.15), target=(x, 0.0, TABLE_TOP + 0.04))


def _topdown_view(x=0.75, fx=910.0):
    return RigCamera("realsense-d4xx", "top-down", (x - 0.08, 0.0, TABLE_TOP + 0.8), (x, 0.0, TABLE_TOP),
                     (-1.0, 0.0, 0.0), fx=fx, fy=fx, cx=640.0, cy=360.0, width=1280, height=720)


def test_every_type_loads_settles_and_shows_each_part():
    """One render per type from a head camera (a top-down one for what that hides): every part has pixels."""
    missing = {}
    for name in UNSEEN_BUILDERS:
        spec = build_spec(name, 3)
        yaw = sum(spec.yaw_range) / 2
        seen = set()
        for cam in (_head_view(), _topdown_view()):
            w = World(SceneSpec(name, [Placement(name, 3, 0.75, 0.0, yaw)], cam), settle_seconds=0.3)
            r = w.render()
            assert abs(w.object_pose(0)[2, 3] - TABLE_TOP) < 0.05, name
            seen |= {part for n, (_, part) in enumerate(w.part_labels) if (r.labels == n + 1).sum() >= 1}
            w.close()
            if seen == set(spec.parts):
                break
        if seen != set(spec.parts):
            missing[name] = set(spec.parts) - seen
    assert not missing, f"parts never rendered: {missing}"


@pytest.fixture(scope="module")
def topdown_scene():
    backdrop = Backdrop(table_center=(0.8, 0.0), table_half=(0.3, 0.4), base="cylinder", base_front_x=0.45,
                        base_top=0.6, wall_x=1.25)
    spec = SceneSpec("td", [Placement("cleaver", 1, 0.78, 0.05, 0.3), Placement("jar", 2, 0.72, -0.15, 0.0)],
                     _topdown_view(0.75, 912.0), backdrop)
    w = World(spec, settle_seconds=0.5)
    yield w, w.render()
    w.close()


def test_topdown_renders_1280x720_with_realsense_depth(topdown_scene):
    w, r = topdown_scene
    assert r.rgb.shape == (720, 1280, 3) and r.depth.shape == r.labels.shape == (720, 1280)
    assert r.intrinsics.width == 1280 and r.intrinsics.fx == 912.0
    d = realsense_depth(r.depth, np.random.default_rng(0), fx=r.intrinsics.fx)
    objects = r.labels > 0
    assert (d[objects] > 0).mean() > 0.8  # valid on the objects …
    assert (d == 0).mean() > 0.01 and (d[~objects] == 0).sum() > (d[objects] == 0).sum()  # … holes elsewhere
    assert np.abs(np.round(d[d > 0] * 1000) - d[d > 0] * 1000).max() < 1e-2  # 1 mm quantisation
    np.testing.assert_array_equal(d, realsense_depth(r.depth, np.random.default_rng(0), fx=r.intrinsics.fx))
    # The camera model matches the intrinsics: the table top back-projects to z = TABLE_TOP.
    table = (r.labels == 0) & (r.depth > 0)
    pts, _ = backproject(r.depth, r.intrinsics, table)
    world = pts @ r.T_world_cam[:3, :3].T + r.T_world_cam[:3, 3]
    assert np.isclose(np.median(world[:, 2]), TABLE_TOP, atol=0.003)


def test_wall_and_robot_base_are_background(topdown_scene):
    w, r = topdown_scene
    px = w.geom_pixels(r)
    assert px.get("robot_base", 0) > 1000 and px.get("table", 0) > 1000 and px.get("floor", 0) > 0
    for name in ("bg_robot_base", "bg_wall", "table", "floor"):
        gid = w.model.geom(name).id
        assert not r.labels[r.geom_ids == gid].any(), name
    head = World(SceneSpec("wall", [Placement("teapot", 0, 0.75, 0.0, 1.5)], _head_view(),
                           Backdrop(table_center=(0.8, 0.0), table_half=(0.25, 0.3), wall_x=1.1)), settle_seconds=0.1)
    hr = head.render()
    assert head.geom_pixels(hr).get("wall", 0) > 1000 and hr.labels.max() > 0
    assert not hr.labels[hr.geom_ids == head.model.geom("bg_wall").id].any()
    head.close()


@pytest.fixture(scope="module")
def mini_suite(tmp_path_factory):
    from sim.suite import build_unseen_suite
    out = tmp_path_factory.mktemp("unseen")
    build_unseen_suite(out, seed=0, limit=1)
    return out


def test_unseen_suite_layout_and_trials(mini_suite):
    from sim.suite import load_scene, load_trials
    name, trials = load_trials(mini_suite)
    assert name == "unseen" and sorted(t.kind for t in trials) == ["clutter", "lookalike", "single", "topdown"]
    raw = json.loads((mini_suite / "suite.json").read_text())["trials"]
    assert all("send_pose" in t for t in raw)
    for t in trials:
        scene = load_scene(mini_suite / "scenes" / t.scene)
        assert t.send_pose == (t.kind != "topdown") == scene.meta["send_pose"]
        assert (mini_suite / "scenes" / t.scene / "camera_pose.json").exists()
        types = [p["type"] for p in scene.meta["placements"]]
        assert types[t.target] == t.object and t.object in UNSEEN_BUILDERS
        if t.kind == "lookalike":
            assert 2 <= len(t.instances) <= 3 and all(types[i] == t.object for i in t.instances)
            assert not COLOUR_OR_PLACE.search(t.task)
        if t.kind == "topdown":
            assert scene.rgb.shape == (720, 1280, 3) and scene.intrinsics.fx > 900
        if t.kind == "clutter":
            assert 3 <= len(types) <= 6
        assert all(scene.part_mask(t.target, p).sum() > 0 for p in t.desirable)
        # The world replays from scene.json (camera, backdrop and settled state).
        if t.kind == "topdown":
            w = scene.world()
            np.testing.assert_allclose(w.T_world_cam, scene.T_world_cam, atol=1e-9)
            assert np.array_equal(w.render().labels, scene.labels)
            w.close()


class _Recorder:
    """A runner that records whether a pose was sent and answers 'ambiguous' for look-alikes only."""

    def __init__(self):
        self.calls = []

    def run(self, scene, task, send_pose=True):
        self.calls.append((scene.meta["scene_id"], send_pose))
        amb = scene.meta["kind"] == "lookalike"
        boxes = []
        for e in scene.meta["labels"]:
            ys, xs = np.nonzero(scene.labels == e["label"])
            if amb and len(xs):
                boxes.append({"box": [int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1], "cost": 1.0})
        body = {"decomposition": {"object": "?", "desirable": []}, "selected_grasp": None, "ambiguous": amb,
                "ambiguous_objects": boxes, "candidates": 0, "timings_s": {"total": 0.1}}
        return body, {}, None


class _OldRunner:
    """A runner from before send_pose and ambiguity existed."""

    def run(self, scene, task):
        return {"decomposition": {}, "selected_grasp": None, "timings_s": {}}, {}, None


def test_evaluation_withholds_the_pose_and_scores_lookalikes(mini_suite, tmp_path):
    from sim.evaluate import evaluate
    rec = _Recorder()
    summary = evaluate(mini_suite, rec, tmp_path / "a", kinds=None, execute=False, progress=False)
    sent = dict(rec.calls)
    assert [k for k, v in sent.items() if not v] == [k for k in sent if k.startswith("topdown")]
    assert summary["lookalike_trials"] == 1 and summary["lookalike_ambiguous"] == 100.0
    assert summary["lookalike_confident_pick"] == 0.0
    assert summary["topdown_trials"] == 1 and "single_part_selection" in summary
    rows = (tmp_path / "a" / "trials.csv").read_text().splitlines()
    assert "candidates_on_instances" in rows[0]
    report = (tmp_path / "a" / "report.md").read_text()
    assert "Look-alikes" in report and "Top-down" in report
    # No `ambiguous` field: not detected. An old-style runner still works where the pose is sent.
    old = evaluate(mini_suite, _OldRunner(), tmp_path / "b", kinds=("lookalike", "single"), execute=False,
                   progress=False)
    assert old["lookalike_ambiguous"] == 0.0


def test_candidate_boxes_are_matched_to_instances(mini_suite):
    from sim.evaluate import candidates_on_instances
    from sim.suite import load_scene, load_trials
    _, trials = load_trials(mini_suite)
    t = next(t for t in trials if t.kind == "lookalike")
    scene = load_scene(mini_suite / "scenes" / t.scene)
    ys, xs = np.nonzero(scene.object_mask(t.instances[0]))
    box = [int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1]
    assert candidates_on_instances(scene, t.instances, [box]) == 1
    assert candidates_on_instances(scene, t.instances, [[0, 0, 5, 5]]) == 0


def test_head_cameras_span_oblique_to_steep():
    from sim.suite import fetch_camera
    rng = np.random.default_rng(0)
    tilts = set()
    for _ in range(30):
        cam = fetch_camera(rng)
        pos, R = cam.pose()
        assert 0.95 <= pos[2] <= 1.35 and np.allclose(R.T @ R, np.eye(3)) and np.linalg.det(R) > 0
        tilts.add(cam.profile)
        depression = math.degrees(math.asin(-R[2, 2]))
        assert 10 < depression < 50
    assert tilts == {"oblique", "standard", "steep"}


def test_decomposed_object_names_match_up_to_spelling_and_aliases():
    from sim.evaluate import same_object
    from sim.tasks_unseen import OBJECT_ALIASES
    assert set(OBJECT_ALIASES) == set(UNSEEN_BUILDERS)
    assert same_object("ice cream scoop", "ice-cream scoop") and same_object("Tea pot", "teapot")
    assert same_object("aerosol can", "spray can") and same_object("mug", "mug")
    assert not same_object("soup can", "teapot") and not same_object("", "jar") and not same_object("bottle", "mug")
