"""The robot bridge's pure core: sensor_msgs fields → arrays, RGB/depth pairing, the Contact-GraspNet →
Fetch `gripper_link` offset, pre-grasp and wrist poses, and the safety checks. Arrays in, arrays out; no ROS,
no gRPC, no I/O.

Frames: `base_link` (Fetch: x forward, y left, z up, on the floor), the optical head camera
(`head_camera_rgb_optical_frame`: x right, y down, z forward), Contact-GraspNet's gripper frame (CGN: z approach,
x closing, origin at the gripper base, ARCHITECTURE §2) and the Fetch `gripper_link` (x approach, fingers along ±y).
Metres, radians, seconds.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ovalgrasp.gripper import APPROACH_TRAVEL, CONTACT_Z, MAX_OPENING


class BridgeInputError(ValueError):
    """Bad input to the bridge; `field` names what is wrong (→ gRPC INVALID_ARGUMENT)."""

    def __init__(self, field: str, problem: str):
        super().__init__(f"{field}: {problem}")
        self.field = field
        self.problem = problem


# --- images without cv_bridge ----------------------------------------------------------------------------------

_COLOUR = {"rgb8": (3, [0, 1, 2]), "bgr8": (3, [2, 1, 0]), "rgba8": (4, [0, 1, 2]), "bgra8": (4, [2, 1, 0])}


def _rows(data: bytes, height: int, width: int, step: int, row_bytes: int, what: str) -> np.ndarray:
    """(height, row_bytes) uint8 view of a sensor_msgs/Image buffer; `step` may pad each row."""
    if height <= 0 or width <= 0:
        raise BridgeInputError(f"{what}.height/width", f"must be positive, got {height}×{width}")
    if step < row_bytes:
        raise BridgeInputError(f"{what}.step", f"{step} is shorter than a row ({row_bytes} bytes)")
    if len(data) < step * height:
        raise BridgeInputError(f"{what}.data", f"{len(data)} bytes, expected step × height = {step * height}")
    return np.frombuffer(bytes(data), np.uint8, count=step * height).reshape(height, step)[:, :row_bytes]


def rgb_from_image_fields(encoding: str, height: int, width: int, step: int, data: bytes) -> np.ndarray:
    """sensor_msgs/Image (rgb8, bgr8, rgba8, bgra8) → (H,W,3) uint8 RGB."""
    if encoding not in _COLOUR:
        raise BridgeInputError("rgb.encoding", f"{encoding!r} not supported; one of {sorted(_COLOUR)}")
    channels, order = _COLOUR[encoding]
    rows = _rows(data, height, width, step, width * channels, "rgb")
    return np.ascontiguousarray(rows.reshape(height, width, channels)[:, :, order])


def depth_from_image_fields(encoding: str, height: int, width: int, step: int, is_bigendian: bool,
                            data: bytes) -> np.ndarray:
    """sensor_msgs/Image depth → (H,W) float32 metres, 0 = no reading.

    32FC1: metres (NaN/inf/negative → 0); 16UC1 (also `mono16`): millimetres (0 = no reading, as OpenNI drivers
    send it). `is_bigendian` decides the byte order of each value, `step` the row stride."""
    if encoding == "32FC1":
        dtype, scale = np.dtype(">f4" if is_bigendian else "<f4"), 1.0
    elif encoding in ("16UC1", "mono16"):
        dtype, scale = np.dtype(">u2" if is_bigendian else "<u2"), 0.001
    else:
        raise BridgeInputError("depth.encoding", f"{encoding!r} not supported; one of ['16UC1', '32FC1']")
    rows = _rows(data, height, width, step, width * dtype.itemsize, "depth")
    depth = np.ascontiguousarray(rows).view(dtype).reshape(height, width).astype(np.float32) * np.float32(scale)
    depth[~np.isfinite(depth) | (depth < 0)] = 0.0
    return depth


def intrinsics_from_camera_info(K, width: int, height: int) -> dict:
    """CameraInfo `K` (row-major 3×3) → the API's intrinsics dict (fx, fy, cx, cy, width, height)."""
    K = np.asarray(K, np.float64).reshape(-1)
    if K.size != 9 or not np.all(np.isfinite(K)):
        raise BridgeInputError("camera_info.K", "must be 9 finite numbers")
    if K[0] <= 0 or K[4] <= 0:
        raise BridgeInputError("camera_info.K", f"fx, fy must be positive, got {K[0]}, {K[4]}")
    if width <= 0 or height <= 0:
        raise BridgeInputError("camera_info.width/height", f"must be positive, got {width}×{height}")
    return {"fx": float(K[0]), "fy": float(K[4]), "cx": float(K[2]), "cy": float(K[5]),
            "width": int(width), "height": int(height)}


class StampPairer:
    """Pairs RGB and depth messages whose stamps differ by at most `tolerance_s` (the closest pair wins).

    Keeps the last `keep` of each; `add_*` returns (rgb_item, depth_item, rgb_stamp) when a pair forms, else None.
    Both queues are cleared up to the pair, so a frame is paired once."""

    def __init__(self, tolerance_s: float = 0.02, keep: int = 10):
        if tolerance_s < 0:
            raise BridgeInputError("pair_tolerance_s", f"must be ≥ 0, got {tolerance_s}")
        self.tolerance_s = tolerance_s
        self.keep = keep
        self.rgb: list[tuple[float, object]] = []
        self.depth: list[tuple[float, object]] = []

    def add_rgb(self, stamp: float, item):
        return self._add(self.rgb, self.depth, stamp, item, rgb_first=True)

    def add_depth(self, stamp: float, item):
        return self._add(self.depth, self.rgb, stamp, item, rgb_first=False)

    def _add(self, mine, other, stamp, item, rgb_first):
        mine.append((float(stamp), item))
        del mine[:-self.keep]
        if not other:
            return None
        j = int(np.argmin([abs(s - stamp) for s, _ in other]))
        if abs(other[j][0] - stamp) > self.tolerance_s:
            return None
        o_stamp, o_item = other[j]
        del other[:j + 1]
        mine.clear()
        return (item, o_item, stamp) if rgb_first else (o_item, item, o_stamp)


# --- poses ----------------------------------------------------------------------------------------------------

# gripper_link in the CGN gripper frame. Axes: gripper_link x (approach) = CGN z, y (finger slide) = CGN x
# (closing), z = x × y = CGN y. Origin: CGN z = CONTACT_Z (0.1034 m), the midpoint between the two contacts
# (origin = contact + (w/2)·x − 0.1034·z): Fetch's gripper_link sits between its finger pads, whose tips reach
# about a centimetre beyond it, as CGN's fingertips (z = 0.112) lie 8.6 mm beyond its contact depth.
GRIPPER_LINK_DEPTH = CONTACT_Z
T_CGN_GRIPPER_LINK = np.array([[0.0, 1.0, 0.0, 0.0],
                               [0.0, 0.0, 1.0, 0.0],
                               [1.0, 0.0, 0.0, GRIPPER_LINK_DEPTH],
                               [0.0, 0.0, 0.0, 1.0]])
T_GRIPPER_LINK_CGN = np.linalg.inv(T_CGN_GRIPPER_LINK)
WRIST_ROLL_TO_GRIPPER_LINK = 0.16645  # Fetch URDF: gripper_link is this far along +x of wrist_roll_link
FETCH_FINGER_TRAVEL = 0.05  # each finger slides up to this far from the centre along ±y


def check_transform(T, field: str) -> np.ndarray:
    """A finite, rigid 4×4 (orthonormal right-handed rotation, last row 0 0 0 1), else BridgeInputError."""
    T = np.asarray(T, np.float64)
    if T.shape != (4, 4):
        raise BridgeInputError(field, f"must be 4×4, got shape {T.shape}")
    if not np.all(np.isfinite(T)):
        raise BridgeInputError(field, "holds NaN or inf")
    R = T[:3, :3]
    if not np.allclose(R.T @ R, np.eye(3), atol=1e-4) or np.linalg.det(R) < 0:
        raise BridgeInputError(field, "rotation is not orthonormal and right-handed")
    if not np.allclose(T[3], [0, 0, 0, 1]):
        raise BridgeInputError(field, "last row must be [0, 0, 0, 1]")
    return T


def gripper_link_from_cgn(T_x_cgn: np.ndarray) -> np.ndarray:
    """A CGN grasp pose in any frame x → the Fetch gripper_link pose in the same frame."""
    return np.asarray(T_x_cgn, np.float64) @ T_CGN_GRIPPER_LINK


def cgn_from_gripper_link(T_x_gl: np.ndarray) -> np.ndarray:
    return np.asarray(T_x_gl, np.float64) @ T_GRIPPER_LINK_CGN


def backed_off(T_x_gl: np.ndarray, distance: float) -> np.ndarray:
    """gripper_link moved `distance` back along its approach (+x): the pre-grasp (or, negative, past it)."""
    T = np.array(T_x_gl, np.float64)
    T[:3, 3] -= distance * T[:3, 0]
    return T


def wrist_roll_from_gripper_link(T_x_gl: np.ndarray) -> np.ndarray:
    """wrist_roll_link (MoveIt's end-effector parent on the Fetch): gripper_link − 0.16645 m along its +x."""
    return backed_off(T_x_gl, WRIST_ROLL_TO_GRIPPER_LINK)


def quaternion_xyzw(R: np.ndarray) -> np.ndarray:
    """Rotation matrix → unit quaternion (x, y, z, w), w ≥ 0 (Shepperd's method, stable for every rotation)."""
    R = np.asarray(R, np.float64)[:3, :3]
    t = np.trace(R)
    if t > 0:
        s = 2.0 * math.sqrt(t + 1.0)
        q = [(R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s, 0.25 * s]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(max(1.0 + R[i, i] - R[j, j] - R[k, k], 1e-12))
        q = [0.0] * 4
        q[i] = 0.25 * s
        q[j] = (R[j, i] + R[i, j]) / s
        q[k] = (R[k, i] + R[i, k]) / s
        q[3] = (R[k, j] - R[j, k]) / s
    q = np.array(q)
    q /= np.linalg.norm(q)
    return -q if q[3] < 0 else q


def matrix_from_pose(position, quat_xyzw) -> np.ndarray:
    """(x, y, z) + quaternion (x, y, z, w) → 4×4."""
    x, y, z, w = np.asarray(quat_xyzw, np.float64) / np.linalg.norm(quat_xyzw)
    T = np.eye(4)
    T[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    T[:3, 3] = position
    return T


def rotation_angle_deg(Ra: np.ndarray, Rb: np.ndarray) -> float:
    """The angle of Ra⁻¹·Rb in degrees."""
    c = (np.trace(np.asarray(Ra)[:3, :3].T @ np.asarray(Rb)[:3, :3]) - 1) / 2
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


# --- safety ---------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class SafetyLimits:
    """What the bridge lets the arm do, in base_link. Defaults fit a Fetch at a table (torso down)."""
    workspace_min: tuple[float, float, float] = (0.25, -0.7, 0.45)  # gripper_link and pre-grasp, metres
    workspace_max: tuple[float, float, float] = (1.15, 0.7, 1.5)
    shoulder: tuple[float, float, float] = (0.033, 0.0, 0.726)  # shoulder_pan_link with the torso down
    max_reach_m: float = 1.05  # shoulder → gripper_link
    # Angle between the approach (gripper_link +x) and gravity (−z of base_link): 0 top-down, 90 level, 180 from
    # below. Fetch's wrist cannot come up from under a table-top object.
    max_approach_from_down_deg: float = 110.0
    max_width_m: float = MAX_OPENING


def refusal(T_base_gl: np.ndarray, width_m: float, limits: SafetyLimits,
            T_base_pre: np.ndarray | None = None) -> str:
    """Why this gripper_link pose (base_link) must not be executed, or '' when it may."""
    try:
        T = check_transform(T_base_gl, "grasp")
    except BridgeInputError as exc:
        return f"invalid pose: {exc}"
    if not math.isfinite(width_m) or not 0 <= width_m <= limits.max_width_m + 1e-9:
        return f"width {width_m} m outside [0, {limits.max_width_m}] m"
    lo, hi = np.array(limits.workspace_min), np.array(limits.workspace_max)
    for name, P in (("grasp", T), ("pre-grasp", T_base_pre)):
        if P is None:
            continue
        p = P[:3, 3]
        if np.any(p < lo) or np.any(p > hi):
            axis = "xyz"[int(np.argmax((p < lo) | (p > hi)))]
            box = " .. ".join("(" + ", ".join(f"{v:g}" for v in b) + ")" for b in (lo, hi))
            return f"{name} position ({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}) m outside the workspace box {box} on {axis}"
    reach = float(np.linalg.norm(T[:3, 3] - np.array(limits.shoulder)))
    if reach > limits.max_reach_m:
        return f"reach {reach:.3f} m from the shoulder beyond the limit {limits.max_reach_m} m"
    angle = math.degrees(math.acos(max(-1.0, min(1.0, float(-T[2, 0])))))
    if angle > limits.max_approach_from_down_deg:
        return f"approach {angle:.1f}° from straight down beyond the limit {limits.max_approach_from_down_deg}°"
    return ""


# --- planning -------------------------------------------------------------------------------------------------

@dataclass
class PlannedGrasp:
    """One candidate in base_link, as gripper_link poses. `refusal` is '' when it may be executed."""
    rank: int  # in the orchestrator's answer, 0 = best
    T_base_gl: np.ndarray
    T_base_pre: np.ndarray
    T_base_wrist: np.ndarray
    width_m: float
    total_score: float
    refusal: str = ""
    T_cam_cgn: np.ndarray = field(default_factory=lambda: np.eye(4))


def plan_grasps(response: dict, T_base_cam: np.ndarray, limits: SafetyLimits,
                pre_grasp_m: float = APPROACH_TRAVEL, avoid: list[np.ndarray] = (),
                avoid_radius_m: float = 0.03) -> list[PlannedGrasp]:
    """Every grasp of an orchestrator answer (GraspResponse dict) in base_link, best first, each checked.

    Grasps the orchestrator flags as holding no object point (`z_axis_fallback`) are left out; a grasp within
    `avoid_radius_m` of a position in `avoid` (base_link, e.g. one that already failed) is refused."""
    T_base_cam = check_transform(T_base_cam, "T_base_cam")
    out = []
    for rank, g in enumerate(response.get("grasps") or []):
        if g.get("z_axis_fallback"):
            continue
        T_cam = np.asarray(g["T_cam_grasp"], np.float64)
        T_gl = gripper_link_from_cgn(T_base_cam @ T_cam)
        width = min(float(g["width_m"]), limits.max_width_m)
        pre = backed_off(T_gl, pre_grasp_m)
        reason = refusal(T_gl, width, limits, pre)
        if not reason and any(np.linalg.norm(T_gl[:3, 3] - a) < avoid_radius_m for a in avoid):
            reason = f"within {avoid_radius_m} m of a grasp that already failed"
        out.append(PlannedGrasp(rank, T_gl, pre, wrist_roll_from_gripper_link(T_gl), width,
                                float(g.get("total_score", 0.0)), reason, T_cam))
    return out
