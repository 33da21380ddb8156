
import cv2
import numpy as np
import pytest

from ovalgrasp.camera import backproject
from sim.objects import OBJECT_BUILDERS, build_object
from sim.suite import load_scene, load_trials
from sim.textures import barcode_image, ean13_check_digit, random_ean13
from sim.world import InvalidGrasp, Placement, SceneSpec, World


def _top_down(world, centre):
    T = np.eye(4)
    T[:3, 0], T[:3, 2] = [1, 0, 0], [0, 0, -1]
    T[:3, 1] = np.cross(T[:3, 2], T[:3, 0])
    T[:3, 3] = centre - 0.1034 * T[:3, 2]
    return np.linalg.inv(world.T_world_cam) @ T


@pytest.fixture(scope="module")
def mug_world():
    w = World(SceneSpec("mug", [Placement("mug", 3, 0.8, 0.0, 1.5)]))
    yield w
    w.close()


def test_executor_lifts_a_mug_grasped_across_its_body(mug_world):
    h = 2 * build_object("mug", 3).geoms[0].size[1]
    centre = mug_world.object_pose(0)[:3, 3] + [0, 0, 0.6 * h]
    outcome = mug_world.execute_grasp(_top_down(mug_world, centre), 0, 0.08)
    assert outcome.lifted, outcome.reason
    assert outcome.touched_parts == ["body"]
    assert outcome.lift_height_m >= 0.10


def test_the_physics_setting_decides_whether_the_mug_slips(mug_world):
    # μ·2F against the mug's weight (~2.6 N): 0.05 × 2 × 20 N slips, the strict setting (0.5, 20 N) holds, and the
    # default's friction is back for the next grasp (each execution applies its own).
    from sim.world import DEFAULT_PHYSICS, STRICT_PHYSICS, Physics
    h = 2 * build_object("mug", 3).geoms[0].size[1]
    mug_world._restore()  # the mug where it settled, not where an earlier test's grasp left it
    grasp = _top_down(mug_world, mug_world.object_pose(0)[:3, 3] + [0, 0, 0.6 * h])
    assert not mug_world.execute_grasp(grasp, 0, 0.08, physics=Physics("slippery", 0.05, 20.0)).lifted
    assert mug_world.execute_grasp(grasp, 0, 0.08, physics=STRICT_PHYSICS).lifted
    assert mug_world.execute_grasp(grasp, 0, 0.08).lifted
    pads = sorted(mug_world._finger_geoms)
    assert np.allclose(mug_world.model.geom_friction[pads, 0], DEFAULT_PHYSICS.pad_friction)


def test_executor_fails_a_grasp_in_the_air_beside_the_mug(mug_world):
    centre = mug_world.object_pose(0)[:3, 3] + [0, 0.2, 0.05]
    outcome = mug_world.execute_grasp(_top_down(mug_world, centre), 0, 0.08)
    assert not outcome.lifted and outcome.touched_parts == []


@pytest.mark.parametrize("pose,message", [
    (np.full((4, 4), np.nan), "finite"),
    (np.diag([2.0, 1, 1, 1]), "orthonormal"),
    (np.diag([1.0, 1, -1, 1]), "orthonormal"),
])
def test_executor_refuses_bad_poses(mug_world, pose, message):
    with pytest.raises(InvalidGrasp, match=message):
        mug_world.execute_grasp(pose, 0, 0.05)


def test_same_seed_same_images():
    spec = SceneSpec("det", [Placement("kettle", 11, 0.8, 0.02, 1.4), Placement("knife", 5, 0.7, -0.15, 0.3)])
    a, b = World(spec).render(), World(spec).render()
    assert np.array_equal(a.rgb, b.rgb) and np.array_equal(a.depth, b.depth) and np.array_equal(a.labels, b.labels)


def test_camera_model_matches_the_intrinsics(mug_world):
    """A rendered object point back-projects onto the object's true surface."""
    r = mug_world.render()
    pts, _ = backproject(r.depth, r.intrinsics, r.labels > 0)
    world = pts @ r.T_world_cam[:3, :3].T + r.T_world_cam[:3, 3]
    centre = mug_world.object_pose(0)[:3, 3]
    radius = build_object("mug", 3).geoms[0].size[0]
    body = world[world[:, 2] > centre[2] + 0.02]
    radial = np.hypot(body[:, 0] - centre[0], body[:, 1] - centre[1])
    assert np.median(np.abs(radial - radius)) < 0.004


def test_library_has_24_types_with_named_parts():
    assert len(OBJECT_BUILDERS) >= 24
    for name in OBJECT_BUILDERS:
        spec = build_object(name, 0)
        assert set(g.part for g in spec.geoms) == set(spec.parts), name


def test_barcodes_are_real_ean13():
    code = random_ean13(np.random.default_rng(4))
    assert ean13_check_digit(code[:12]) == code[12]
    img = cv2.copyMakeBorder(barcode_image(code), 40, 40, 40, 40, cv2.BORDER_CONSTANT, value=(255, 255, 255))
    import zxingcpp  # OpenCV 5.0's barcode detector finds no EAN-13 here, not even canonical ones
    decoded = [(r.text, r.format.name) for r in zxingcpp.read_barcodes(img)]
    assert decoded == [(code, "EAN13")]


def test_suite_counts_and_every_part_visible(suite_dir):
    name, trials = load_trials(suite_dir)
    kinds = [t.kind for t in trials]
    assert kinds.count("single") == 60 and kinds.count("clutter") == 15 and kinds.count("visual") >= 6
    seen: dict[str, set] = {}
    declared: dict[str, set] = {}
    for t in trials:
        scene = load_scene(suite_dir / "scenes" / t.scene)
        obj = scene.meta["placements"][t.target]["type"]
        declared[obj] = set(build_object(obj, scene.meta["placements"][t.target]["seed"]).parts)
        for part in declared[obj]:
            if scene.part_mask(t.target, part).sum() >= 10:
                seen.setdefault(obj, set()).add(part)
    missing = {o: declared[o] - seen.get(o, set()) for o in declared if declared[o] - seen.get(o, set())}
    assert not missing, f"parts never visible: {missing}"


def test_clutter_targets_are_partly_occluded(suite_dir):
    _, trials = load_trials(suite_dir)
    for t in (t for t in trials if t.kind == "clutter"):
        scene = load_scene(suite_dir / "scenes" / t.scene)
        assert 3 <= len(scene.meta["placements"]) <= 6
        assert all(scene.part_mask(t.target, p).sum() >= 20 for p in t.desirable), t.id


def test_ground_truth_segmenter_and_its_noise(suite_dir):
    from ovalgrasp.types import Frame
    from sim.ground_truth import GroundTruthNoise, GroundTruthSegmenter
    scene = load_scene(suite_dir / "scenes" / "single-00-mug")
    frame = Frame(scene.rgb, scene.depth, scene.intrinsics, scene.T_world_cam)
    exact = GroundTruthSegmenter(scene).segment(frame, "mug", ["handle"], ["body"])
    assert np.array_equal(exact.parts[0].mask, scene.part_mask(0, "handle")) and exact.parts[0].confidence == 1.0
    dropped = GroundTruthSegmenter(scene, GroundTruthNoise(drop_part=1.0)).segment(frame, "mug", ["handle"], ["body"])
    assert not any(p.found for p in dropped.parts)
    noisy = GroundTruthNoise.parse("morph=-2,conf=0.3,seed=5")
    a = GroundTruthSegmenter(scene, noisy).segment(frame, "mug", ["handle"], ["body"])
    b = GroundTruthSegmenter(scene, noisy).segment(frame, "mug", ["handle"], ["body"])
    assert a.parts[1].mask.sum() < exact.parts[1].mask.sum()  # eroded
    assert [p.confidence for p in a.parts] == [p.confidence for p in b.parts]  # seeded
    missing = GroundTruthSegmenter(scene).segment(frame, "kettle", ["handle"], [])
    assert not missing.object.found and not missing.parts[0].found
    with pytest.raises(ValueError, match="unknown ground-truth noise"):
        GroundTruthNoise.parse("blur=3")


def test_sim_eval_cli_writes_csv_report_and_json_last_line(suite_dir, tmp_path):
    import json
    import subprocess
    import sys
    out = tmp_path / "eval"
    r = subprocess.run([sys.executable, "-m", "orchestrator.cli", "sim", "eval", "--suite", str(suite_dir), "--out",
                        str(out), "--kinds", "single", "--limit", "3", "--ground-truth"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout.strip().splitlines()[-1])
    assert summary["trials"] == 3 and 0 <= summary["single_part_selection"] <= 100
    assert "single_grasp_success" in summary and 0 <= summary["single_grasp_success_strict"] <= 100
    rows = (out / "trials.csv").read_text().strip().splitlines()
    assert len(rows) == 4 and rows[0].startswith("id,kind,task")
    report = (out / "report.md").read_text()
    assert "| OVAL-Grasp (paper, Fetch) | PartGLEE | 95.0% | 78.3% | 19.86 s |" in report
    assert "ground truth (sim)" in report
