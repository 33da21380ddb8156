"""The robot bridge's pure core: image fields, pairing, the CGN → gripper_link offset, poses, safety, planning."""
import math

import numpy as np
import pytest

from robot_bridge.core import (GRIPPER_LINK_DEPTH, BridgeInputError, SafetyLimits, StampPairer, backed_off,
                               cgn_from_gripper_link, check_transform, depth_from_image_fields,
                               gripper_link_from_cgn, intrinsics_from_camera_info, matrix_from_pose, plan_grasps,
                               quaternion_xyzw, refusal, rgb_from_image_fields, rotation_angle_deg,
                               wrist_roll_from_gripper_link)


def rot(axis, deg):
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    return {"x": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]), "y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            "z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]


def T(R=np.eye(3), t=(0, 0, 0)):
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = R, t
    return M


# --- images ---------------------------------------------------------------------------------------------------

def test_rgb8_and_bgr8_with_row_padding():
    rgb = np.arange(2 * 3 * 3, dtype=np.uint8).reshape(2, 3, 3)
    padded = np.zeros((2, 12), np.uint8)  # step 12 > 9 bytes per row
    padded[:, :9] = rgb.reshape(2, 9)
    assert np.array_equal(rgb_from_image_fields("rgb8", 2, 3, 12, padded.tobytes()), rgb)
    bgr = rgb[:, :, ::-1].copy()
    assert np.array_equal(rgb_from_image_fields("bgr8", 2, 3, 9, bgr.tobytes()), rgb)
    bgra = np.concatenate([bgr, np.full((2, 3, 1), 255, np.uint8)], axis=2)
    assert np.array_equal(rgb_from_image_fields("bgra8", 2, 3, 12, bgra.tobytes()), rgb)


def test_rgb_errors_name_the_field():
    with pytest.raises(BridgeInputError, match="rgb.encoding"):
        rgb_from_image_fields("yuv422", 2, 2, 4, bytes(8))
    with pytest.raises(BridgeInputError, match="rgb.data"):
        rgb_from_image_fields("rgb8", 2, 2, 6, bytes(11))
    with pytest.raises(BridgeInputError, match="rgb.step"):
        rgb_from_image_fields("rgb8", 2, 2, 5, bytes(12))


def test_depth_16uc1_millimetres_both_byte_orders():
    mm = np.array([[0, 1000], [1234, 65535]], np.uint16)
    little = depth_from_image_fields("16UC1", 2, 2, 4, False, mm.astype("<u2").tobytes())
    big = depth_from_image_fields("16UC1", 2, 2, 4, True, mm.astype(">u2").tobytes())
    expected = np.array([[0, 1.0], [1.234, 65.535]], np.float32)
    np.testing.assert_allclose(little, expected, rtol=1e-6)
    np.testing.assert_array_equal(little, big)
    assert little.dtype == np.float32


def test_depth_32fc1_metres_padding_and_invalid_values():
    m = np.array([[0.5, np.nan], [np.inf, -1.0]], np.float32)
    rows = np.zeros((2, 12), np.uint8)  # step 12: 4 bytes of padding per row
    rows[:, :8] = np.frombuffer(m.astype(">f4").tobytes(), np.uint8).reshape(2, 8)
    d = depth_from_image_fields("32FC1", 2, 2, 12, True, rows.tobytes())
    np.testing.assert_array_equal(d, [[0.5, 0.0], [0.0, 0.0]])
    with pytest.raises(BridgeInputError, match="depth.encoding"):
        depth_from_image_fields("8UC1", 2, 2, 2, False, bytes(4))


def test_camera_info_intrinsics():
    K = [554.25, 0, 320.5, 0, 554.3, 240.5, 0, 0, 1]
    assert intrinsics_from_camera_info(K, 640, 480) == {"fx": 554.25, "fy": 554.3, "cx": 320.5, "cy": 240.5,
                                                        "width": 640, "height": 480}
    with pytest.raises(BridgeInputError, match="camera_info.K"):
        intrinsics_from_camera_info([0] * 9, 640, 480)
    with pytest.raises(BridgeInputError, match="camera_info.K"):
        intrinsics_from_camera_info([1, 2, 3], 640, 480)


def test_pairing_by_stamp():
    p = StampPairer(tolerance_s=0.02)
    assert p.add_rgb(10.00, "r0") is None
    assert p.add_depth(10.05, "d0") is None  # 50 ms apart: beyond the tolerance
    assert p.add_rgb(10.06, "r1") == ("r1", "d0", 10.06)
    assert p.add_depth(10.061, "d1") is None  # r1 already paired; nothing left to pair with
    assert p.add_rgb(10.10, "r2") is None  # 39 ms from d1
    assert p.add_rgb(10.07, "r3") == ("r3", "d1", 10.07)  # the closest within tolerance wins
    with pytest.raises(BridgeInputError, match="pair_tolerance_s"):
        StampPairer(-1)


# --- poses ----------------------------------------------------------------------------------------------------

def test_gripper_link_offset_by_hand():
    """CGN grasp at the identity: gripper_link x (approach) = CGN z, y (fingers) = CGN x, origin 0.1034 m along
    the approach, where the contacts lie (origin = contact + (w/2)x − 0.1034z)."""
    gl = gripper_link_from_cgn(np.eye(4))
    np.testing.assert_allclose(gl[:3, 0], [0, 0, 1])
    np.testing.assert_allclose(gl[:3, 1], [1, 0, 0])
    np.testing.assert_allclose(gl[:3, 2], [0, 1, 0])
    np.testing.assert_allclose(gl[:3, 3], [0, 0, 0.1034])
    assert GRIPPER_LINK_DEPTH == 0.1034
    # A CGN grasp approaching straight down (z → −z_world) closing along world y, base at (0.7, 0.1, 1.0):
    R = np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1]], float)  # columns: x_cgn=(0,1,0), y_cgn=(1,0,0), z_cgn=(0,0,-1)
    gl = gripper_link_from_cgn(T(R, (0.7, 0.1, 1.0)))
    np.testing.assert_allclose(gl[:3, 3], [0.7, 0.1, 1.0 - 0.1034])  # between the fingers, below the base
    np.testing.assert_allclose(gl[:3, 0], [0, 0, -1])  # approach down
    np.testing.assert_allclose(gl[:3, 1], [0, 1, 0])  # fingers along world y
    np.testing.assert_allclose(cgn_from_gripper_link(gl), T(R, (0.7, 0.1, 1.0)), atol=1e-12)
    # The contacts (pads) at ±w/2 along gripper_link y sit where CGN's contact is: base + 0.1034 z ∓ (w/2) x.
    w = 0.06
    contact_cgn = T(R, (0.7, 0.1, 1.0)) @ np.array([-w / 2, 0, 0.1034, 1])
    np.testing.assert_allclose(gl @ np.array([0, -w / 2, 0, 1]), contact_cgn, atol=1e-12)


def test_pre_grasp_and_wrist_roll():
    gl = T(rot("z", 90), (0.8, 0.0, 0.9))  # approach (+x of gripper_link) along world +y
    np.testing.assert_allclose(backed_off(gl, 0.1)[:3, 3], [0.8, -0.1, 0.9], atol=1e-12)
    wr = wrist_roll_from_gripper_link(gl)
    np.testing.assert_allclose(wr[:3, 3], [0.8, -0.16645, 0.9], atol=1e-12)
    np.testing.assert_allclose(wr[:3, :3], gl[:3, :3])


def test_quaternions_round_trip_and_known_values():
    np.testing.assert_allclose(quaternion_xyzw(rot("z", 90)), [0, 0, math.sqrt(0.5), math.sqrt(0.5)], atol=1e-12)
    np.testing.assert_allclose(quaternion_xyzw(rot("x", 180)), [1, 0, 0, 0], atol=1e-12)
    rng = np.random.default_rng(0)
    for _ in range(200):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        M = matrix_from_pose([0, 0, 0], q)
        back = quaternion_xyzw(M[:3, :3])
        np.testing.assert_allclose(matrix_from_pose([0, 0, 0], back), M, atol=1e-9)
    assert rotation_angle_deg(rot("y", 30), rot("y", 75)) == pytest.approx(45)


def test_check_transform_names_the_problem():
    bad = np.eye(4)
    bad[0, 3] = np.nan
    with pytest.raises(BridgeInputError, match="grasp: holds NaN"):
        check_transform(bad, "grasp")
    with pytest.raises(BridgeInputError, match="orthonormal"):
        check_transform(np.diag([1, 1, 2, 1.0]), "grasp")
    with pytest.raises(BridgeInputError, match="orthonormal"):
        check_transform(np.diag([1, 1, -1, 1.0]), "grasp")  # a reflection
    with pytest.raises(BridgeInputError, match="4×4"):
        check_transform(np.eye(3), "grasp")


# --- safety ---------------------------------------------------------------------------------------------------

DOWN = np.array([[0, 0, 1], [0, 1, 0], [-1, 0, 0]], float)  # gripper_link x → −z (top-down)


def test_safety_accepts_a_table_grasp_and_refuses_each_limit():
    lim = SafetyLimits()
    ok = T(DOWN, (0.7, 0.0, 0.8))
    assert refusal(ok, 0.05, lim, backed_off(ok, 0.1)) == ""
    assert "outside the workspace box" in refusal(T(DOWN, (0.7, 0.9, 0.8)), 0.05, lim) and "on y" in \
        refusal(T(DOWN, (0.7, 0.9, 0.8)), 0.05, lim)
    assert "pre-grasp" in refusal(ok, 0.05, lim, T(DOWN, (0.7, 0.0, 1.6)))
    assert "reach" in refusal(T(DOWN, (1.1, 0.6, 1.2)), 0.05, lim)
    up = np.array([[0, 0, -1], [0, 1, 0], [1, 0, 0]], float)  # approach from below (+z)
    assert "approach 180.0°" in refusal(T(up, (0.7, 0, 0.8)), 0.05, lim)
    level = T(np.eye(3), (0.7, 0, 0.8))  # approach along +x: 90° from down, allowed
    assert refusal(level, 0.05, lim) == ""
    tilted = T(rot("y", -30), (0.7, 0, 0.8))  # approach 30° above level, i.e. 120° from straight down
    assert "approach 120.0°" in refusal(tilted, 0.05, lim)
    nan = ok.copy()
    nan[1, 3] = np.nan
    assert refusal(nan, 0.05, lim).startswith("invalid pose: grasp: holds NaN")
    skew = ok.copy()
    skew[:3, :3] *= 1.1
    assert "orthonormal" in refusal(skew, 0.05, lim)
    assert "width" in refusal(ok, 0.2, lim)


def test_plan_grasps_transforms_every_candidate_and_skips_fallbacks():
    forward = np.array([0.8, 0.0, -0.4]) / np.linalg.norm([0.8, 0.0, -0.4])  # a head camera looking down, ahead
    right = np.cross(forward, [0, 0, 1.0])
    right /= np.linalg.norm(right)
    T_base_cam = T(np.stack([right, np.cross(forward, right), forward], axis=1), (0.05, 0.0, 1.1))
    T_cam_g = T(rot("y", 10), (0.0, 0.1, 0.7))
    g = {"T_cam_grasp": T_cam_g.tolist(), "width_m": 0.04, "total_score": 300.0, "z_axis_fallback": False}
    far = {**g, "T_cam_grasp": T(np.eye(3), (0, 0, 5.0)).tolist(), "total_score": 200.0}
    fallback = {**g, "z_axis_fallback": True}
    out = plan_grasps({"grasps": [g, fallback, far]}, T_base_cam, SafetyLimits(), 0.1)
    assert [p.rank for p in out] == [0, 2]
    expected = T_base_cam @ T_cam_g @ np.array([[0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 0.1034], [0, 0, 0, 1]])
    np.testing.assert_allclose(out[0].T_base_gl, expected, atol=1e-12)
    np.testing.assert_allclose(out[0].T_base_pre[:3, 3], expected[:3, 3] - 0.1 * expected[:3, 0], atol=1e-12)
    assert "workspace" in out[1].refusal
    again = plan_grasps({"grasps": [g]}, T_base_cam, SafetyLimits(), 0.1, avoid=[expected[:3, 3] + 0.01])
    assert "already failed" in again[0].refusal


# --- executors and settings -----------------------------------------------------------------------------------

def test_moveit_executor_says_what_it_needs():
    from robot_bridge.moveit_executor import MoveItExecutor  # the module imports without ROS or MoveIt
    with pytest.raises(ImportError, match="moveit_msgs, control_msgs"):
        MoveItExecutor()


def test_mujoco_executor_refuses_a_nan_pose_and_runs_nothing():
    from robot_bridge.sim_backend import MujocoExecutor, SimWorld
    from sim.world import CameraSpec, Placement, SceneSpec, World
    world = World(SceneSpec("one-mug", [Placement("mug", 3, 0.8, 0.0, 0.0)], CameraSpec()), settle_seconds=0.2)
    before = world.data.qpos.copy()
    executor = MujocoExecutor(SimWorld(world))
    bad = np.eye(4)
    bad[2, 3] = np.nan
    with pytest.raises(BridgeInputError, match="grasp: holds NaN"):
        executor.execute(bad, 0.05, 0.1)
    np.testing.assert_array_equal(world.data.qpos, before)
    # A grasp in the air: the fingers close on nothing and the executor says so from the gap alone.
    T = np.eye(4)
    T[:3, :3] = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]  # gripper_link approach straight down
    T[:3, 3] = [0.8, 0.4, 0.95]
    r = executor.execute(T, 0.05, 0.1)
    assert not r.success and r.phase == "close" and r.reason.startswith("gripper closed on nothing") and r.finger_gap_m < 0
    world.close()


def test_settings_are_checked_at_start():
    from pydantic import ValidationError

    from robot_bridge.settings import BridgeSettings
    with pytest.raises(ValidationError, match="OVALGRASP_BRIDGE_SIM_SCENE"):
        BridgeSettings(backend="sim", sim_scene=None)
    with pytest.raises(ValidationError, match="workspace_min must be below workspace_max"):
        BridgeSettings(sim_scene="x", workspace_min=(0, 0, 2.0))
    s = BridgeSettings(sim_scene="x")
    assert s.dry_run and s.limits() == SafetyLimits()


def test_layering_of_the_bridge():
    """The bridge talks to the pipeline over HTTP only; the simulator and ROS stay in their own modules."""
    import ast
    from pathlib import Path
    root = Path(__file__).resolve().parents[1] / "services" / "robot-bridge" / "robot_bridge"
    found = {}
    for path in root.glob("*.py"):
        names = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                names |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names.add(node.module.split(".")[0])
        found[path.name] = names
    services = {"llm_decomposer", "segmenter", "grasp_proposer", "scorer", "orchestrator"}
    ros = {"rospy", "tf2_ros", "sensor_msgs", "geometry_msgs", "visualization_msgs", "std_msgs", "actionlib",
           "moveit_msgs", "control_msgs", "shape_msgs"}
    assert {f: n & services for f, n in found.items() if n & services} == {}
    assert {f for f, n in found.items() if "sim" in n} == {"sim_backend.py"}
    assert {f for f, n in found.items() if n & ros} <= {"ros_node.py", "moveit_executor.py", "ros_env.py"}
    assert not found["core.py"] & ({"grpc", "httpx", "sim", "mujoco"} | ros)
