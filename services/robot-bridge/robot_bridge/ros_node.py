"""The ROS1 node: the Fetch head camera in, grasp poses in base_link out.

Subscribes RGB, depth (32FC1 m or 16UC1 mm) and CameraInfo, pairs RGB and depth by stamp, looks up the camera
pose (optical frame → base_link) with tf2 and sends it as T_world_cam, and on a task (std_msgs/String on ~task,
or a Plan/Execute of the gRPC service) publishes:
  ~grasp, ~pre_grasp   geometry_msgs/PoseStamped, gripper_link in base_link
  ~grasps              visualization_msgs/MarkerArray, the top candidates (green selected, grey others, red refused)
  ~overlay             sensor_msgs/Image rgb8, the frame with the candidates drawn
  ~response            std_msgs/String, the orchestrator's answer and the plan as JSON
An e-stop topic (std_msgs/Bool true, or std_msgs/Empty) calls the executor's stop().

Run: `python -m robot_bridge.ros_node _orchestrator_url:=http://HOST:8080` (parameters below, all private)."""
from __future__ import annotations

import json
import logging
import threading
import time

import numpy as np

from . import ros_env

ros_env.setup()

import rospy  # noqa: E402
import tf2_ros  # noqa: E402
from geometry_msgs.msg import PoseStamped  # noqa: E402
from sensor_msgs.msg import CameraInfo, Image  # noqa: E402
from std_msgs.msg import Bool, Empty, String  # noqa: E402
from visualization_msgs.msg import Marker, MarkerArray  # noqa: E402

from .core import (SafetyLimits, StampPairer, depth_from_image_fields, intrinsics_from_camera_info,  # noqa: E402
                   matrix_from_pose, quaternion_xyzw, rgb_from_image_fields)
from .frames import Frame  # noqa: E402
from .loop import LoopConfig, Plan, grasp_dict, plan_from_response  # noqa: E402

log = logging.getLogger("robot_bridge.ros")

PARAMS = {  # private parameter → default
    "rgb_topic": "/head_camera/rgb/image_raw",
    "depth_topic": "/head_camera/depth_registered/image_raw",
    "info_topic": "/head_camera/rgb/camera_info",
    "base_frame": "base_link",
    "camera_frame": "",  # empty: the images' header.frame_id (head_camera_rgb_optical_frame on the Fetch)
    "pair_tolerance_s": 0.02,
    "tf_timeout_s": 0.5,
    "capture_timeout_s": 5.0,
    "orchestrator_url": "http://127.0.0.1:8080",
    "top_k": 10,
    "markers": 5,
    "pre_grasp_m": 0.10,
    "estop_topic": "/oval_grasp/estop",
    "estop_type": "bool",  # bool: std_msgs/Bool (true stops) | empty: std_msgs/Empty
}


def pose_stamped(T: np.ndarray, frame: str, stamp) -> PoseStamped:
    msg = PoseStamped()
    msg.header.frame_id, msg.header.stamp = frame, stamp
    msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = (float(v) for v in T[:3, 3])
    q = quaternion_xyzw(T[:3, :3])
    msg.pose.orientation.x, msg.pose.orientation.y, msg.pose.orientation.z, msg.pose.orientation.w = map(float, q)
    return msg


def matrix_from_transform(t) -> np.ndarray:
    """geometry_msgs/TransformStamped → 4×4 (child → parent)."""
    tr, r = t.transform.translation, t.transform.rotation
    return matrix_from_pose([tr.x, tr.y, tr.z], [r.x, r.y, r.z, r.w])


class BridgeNode:
    """A FrameSource over the head camera topics, and the publisher of plans. Call rospy.init_node first."""

    def __init__(self, planner=None, config: LoopConfig = LoopConfig(), executor=None, **params):
        unknown = set(params) - set(PARAMS)
        if unknown:
            raise ValueError(f"unknown parameter {sorted(unknown)[0]}; known: {sorted(PARAMS)}")
        self.p = {**PARAMS, **params}
        self.planner, self.config, self.executor = planner, config, executor
        self.pairer = StampPairer(float(self.p["pair_tolerance_s"]))
        self.info: CameraInfo | None = None
        self.latest: Frame | None = None
        self.frames = 0
        self._cond = threading.Condition()
        self._pair_lock = threading.Lock()
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.pub_grasp = rospy.Publisher("~grasp", PoseStamped, queue_size=1, latch=True)
        self.pub_pre = rospy.Publisher("~pre_grasp", PoseStamped, queue_size=1, latch=True)
        self.pub_markers = rospy.Publisher("~grasps", MarkerArray, queue_size=1, latch=True)
        self.pub_overlay = rospy.Publisher("~overlay", Image, queue_size=1, latch=True)
        self.pub_response = rospy.Publisher("~response", String, queue_size=1, latch=True)
        self.subs = [rospy.Subscriber(self.p["rgb_topic"], Image, self._on_rgb, queue_size=2, buff_size=2 ** 24),
                     rospy.Subscriber(self.p["depth_topic"], Image, self._on_depth, queue_size=2, buff_size=2 ** 24),
                     rospy.Subscriber(self.p["info_topic"], CameraInfo, self._on_info, queue_size=1),
                     rospy.Subscriber("~task", String, self._on_task, queue_size=1)]
        if self.p["estop_type"] == "empty":
            self.subs.append(rospy.Subscriber(self.p["estop_topic"], Empty, lambda m: self.estop()))
        elif self.p["estop_type"] == "bool":
            self.subs.append(rospy.Subscriber(self.p["estop_topic"], Bool, lambda m: m.data and self.estop()))
        else:
            raise ValueError(f"estop_type: {self.p['estop_type']!r}, expected 'bool' or 'empty'")

    @classmethod
    def from_params(cls, planner=None, limits: SafetyLimits = SafetyLimits(), pre_grasp_m: float = 0.10,
                    executor=None, node_name: str = "oval_grasp_bridge") -> "BridgeNode":
        """Init the ROS node (if not yet) and read its private parameters."""
        if not rospy.core.is_initialized():
            rospy.init_node(node_name, disable_signals=True)
        params = {k: rospy.get_param("~" + k, v) for k, v in PARAMS.items()}
        return cls(planner, LoopConfig(pre_grasp_m=pre_grasp_m, limits=limits), executor, **params)

    # -- inputs ------------------------------------------------------------------------------------------------
    def _on_info(self, msg: CameraInfo) -> None:
        self.info = msg

    def _on_rgb(self, msg: Image) -> None:
        with self._pair_lock:
            pair = self.pairer.add_rgb(msg.header.stamp.to_sec(), msg)
        if pair:
            self._make_frame(*pair)

    def _on_depth(self, msg: Image) -> None:
        with self._pair_lock:
            pair = self.pairer.add_depth(msg.header.stamp.to_sec(), msg)
        if pair:
            self._make_frame(*pair)

    def _make_frame(self, rgb_msg: Image, depth_msg: Image, stamp: float) -> None:
        info = self.info
        if info is None:
            rospy.logwarn_throttle(5, "no camera_info yet on %s" % self.p["info_topic"])
            return
        try:
            rgb = rgb_from_image_fields(rgb_msg.encoding, rgb_msg.height, rgb_msg.width, rgb_msg.step, rgb_msg.data)
            depth = depth_from_image_fields(depth_msg.encoding, depth_msg.height, depth_msg.width, depth_msg.step,
                                            bool(depth_msg.is_bigendian), depth_msg.data)
            if depth.shape != rgb.shape[:2]:
                raise ValueError(f"depth {depth.shape} and rgb {rgb.shape[:2]} differ in size (not registered?)")
            intr = intrinsics_from_camera_info(info.K, info.width, info.height)
            cam = self.p["camera_frame"] or rgb_msg.header.frame_id
            t = self.tf_buffer.lookup_transform(self.p["base_frame"], cam, rgb_msg.header.stamp,
                                                rospy.Duration(float(self.p["tf_timeout_s"])))
        except Exception as exc:  # a bad message or a missing transform drops this frame, said once per 5 s
            rospy.logwarn_throttle(5, f"frame dropped: {exc}")
            return
        frame = Frame(rgb, depth, intr, matrix_from_transform(t), f"{cam}@{stamp:.6f}", stamp, cam)
        with self._cond:
            self.latest = frame
            self.frames += 1
            self._cond.notify_all()

    def capture(self) -> Frame:
        """The first frame stamped after this call (a failed grasp may have moved things)."""
        since = rospy.get_time()
        deadline = time.monotonic() + float(self.p["capture_timeout_s"])
        with self._cond:
            while self.latest is None or self.latest.stamp < since:
                left = deadline - time.monotonic()
                if left <= 0 or rospy.is_shutdown():
                    raise TimeoutError(f"no paired RGB-D frame with a transform to {self.p['base_frame']} within "
                                       f"{self.p['capture_timeout_s']} s")
                self._cond.wait(left)
            return self.latest

    # -- plans ---------------------------------------------------------------------------------------------------
    def _on_task(self, msg: String) -> None:
        try:
            self.plan(msg.data)
        except Exception as exc:
            rospy.logerr(f"planning '{msg.data}' failed: {exc}")
            self.pub_response.publish(String(json.dumps({"task": msg.data, "error": str(exc)})))

    def plan(self, task: str) -> Plan:
        frame = self.capture()
        response = self.planner(frame, task)
        plan = plan_from_response(frame, response, self.config)
        self.publish(plan)
        return plan

    def publish(self, plan: Plan) -> None:
        stamp = rospy.Time.from_sec(plan.frame.stamp)
        base = self.p["base_frame"]
        if plan.selected is not None:
            self.pub_grasp.publish(pose_stamped(plan.selected.T_base_gl, base, stamp))
            self.pub_pre.publish(pose_stamped(plan.selected.T_base_pre, base, stamp))
        self.pub_markers.publish(self.markers(plan, stamp))
        self.pub_overlay.publish(self.overlay(plan, stamp))
        self.pub_response.publish(String(json.dumps({
            "task": (plan.response or {}).get("task", ""), "frame_id": plan.frame.frame_id,
            "response": plan.response, "reason": plan.reason,
            "selected": grasp_dict(plan.selected) if plan.selected is not None else None,
            "candidates": [grasp_dict(c) for c in plan.candidates]})))

    def markers(self, plan: Plan, stamp) -> MarkerArray:
        out = MarkerArray()
        clear = Marker()
        clear.action = Marker.DELETEALL
        out.markers.append(clear)
        for i, c in enumerate(plan.candidates[: int(self.p["markers"])]):
            m = Marker()
            m.header.frame_id, m.header.stamp = self.p["base_frame"], stamp
            m.ns, m.id, m.type, m.action = "oval_grasp", i, Marker.ARROW, Marker.ADD
            m.pose = pose_stamped(c.T_base_pre, "", stamp).pose  # an arrow along +x: pre-grasp → grasp
            m.scale.x, m.scale.y, m.scale.z = float(self.config.pre_grasp_m), 0.01, 0.01
            chosen = plan.selected is not None and c.rank == plan.selected.rank
            m.color.r, m.color.g, m.color.b = (0.1, 0.9, 0.1) if chosen else (0.9, 0.1, 0.1) if c.refusal else \
                (0.6, 0.6, 0.6)
            m.color.a = 1.0
            out.markers.append(m)
        return out

    def overlay(self, plan: Plan, stamp) -> Image:
        from ovalgrasp.camera import Intrinsics
        from ovalgrasp.visualize import draw_gripper
        img = plan.frame.rgb
        intr = Intrinsics.from_dict(plan.frame.intrinsics)
        for c in reversed(plan.candidates[: int(self.p["markers"])]):
            chosen = plan.selected is not None and c.rank == plan.selected.rank
            img = draw_gripper(img, c.T_cam_cgn, c.width_m, intr,
                               (0, 255, 0) if chosen else (255, 0, 0) if c.refusal else (160, 160, 160))
        msg = Image()
        msg.header.frame_id, msg.header.stamp = plan.frame.camera_frame, stamp
        msg.height, msg.width = img.shape[:2]
        msg.encoding, msg.is_bigendian, msg.step = "rgb8", 0, img.shape[1] * 3
        msg.data = np.ascontiguousarray(img).tobytes()
        return msg

    def estop(self) -> None:
        rospy.logwarn("e-stop received")
        if self.executor is not None:
            self.executor.stop()


def main() -> None:
    from ovalgrasp.service import configure_logging

    from .loop import OrchestratorPlanner
    configure_logging("robot-bridge")
    rospy.init_node("oval_grasp_bridge")
    url = rospy.get_param("~orchestrator_url", PARAMS["orchestrator_url"])
    planner = OrchestratorPlanner(url, int(rospy.get_param("~top_k", PARAMS["top_k"])))
    BridgeNode.from_params(planner, pre_grasp_m=float(rospy.get_param("~pre_grasp_m", PARAMS["pre_grasp_m"])))
    rospy.loginfo(f"oval_grasp_bridge: orchestrator {url}; publish a task on ~task")
    rospy.spin()


if __name__ == "__main__":
    main()
