"""The real Fetch: MoveIt (moveit_msgs) for the arm, control_msgs/GripperCommand for the gripper.

moveit_msgs, control_msgs and actionlib come with the robot's ROS Noetic install (and the ROS Noetic container
image), not with Debian: they are imported when the executor is made, never at import time, and a missing one is
an ImportError that says so. Phases: pre-grasp (MoveGroup to the wrist_roll_link pose), open, approach and lift
(Cartesian paths through compute_cartesian_path, run by execute_trajectory), close (gripper_action); success is
read off the gripper's reported position (finger gap). Every wait polls the e-stop flag each control cycle and
cancels the running goal when it is set."""
from __future__ import annotations

import threading
import time

import numpy as np

from .core import WRIST_ROLL_TO_GRIPPER_LINK, backed_off, check_transform, wrist_roll_from_gripper_link
from .executor import ExecutionResult

CONTROL_CYCLE_S = 0.02


class MoveItExecutor:
    name = "moveit"

    def __init__(self, pre_grasp_m: float = 0.10, group: str = "arm", base_frame: str = "base_link",
                 gripper_action: str = "gripper_controller/gripper_action", min_gap_m: float = 0.004,
                 lift_m: float = 0.15, max_effort: float = 60.0, velocity_scaling: float = 0.3,
                 timeout_s: float = 30.0):
        try:
            from . import ros_env
            ros_env.setup()
            import actionlib
            from control_msgs.msg import GripperCommandAction, GripperCommandGoal  # noqa: F401
            from moveit_msgs.msg import ExecuteTrajectoryAction, MoveGroupAction  # noqa: F401
            from moveit_msgs.srv import GetCartesianPath  # noqa: F401
            import rospy
        except ImportError as exc:
            raise ImportError(f"MoveItExecutor needs the robot's ROS Noetic install (moveit_msgs, control_msgs, "
                              f"actionlib): {exc}. Run it on the Fetch (source /opt/ros/noetic/setup.bash) or in "
                              "the ros:noetic image; here use the sim backend.") from exc
        self.rospy, self.actionlib = rospy, actionlib
        self.group, self.base_frame, self.pre_grasp_m = group, base_frame, pre_grasp_m
        self.min_gap_m, self.lift_m, self.max_effort = min_gap_m, lift_m, max_effort
        self.velocity_scaling, self.timeout_s = velocity_scaling, timeout_s
        self._stop = threading.Event()
        self._active = None
        self.move_group = actionlib.SimpleActionClient("move_group", MoveGroupAction)
        self.execute_traj = actionlib.SimpleActionClient("execute_trajectory", ExecuteTrajectoryAction)
        self.gripper = actionlib.SimpleActionClient(gripper_action, GripperCommandAction)
        for client in (self.move_group, self.execute_traj, self.gripper):
            if not client.wait_for_server(rospy.Duration(10.0)):
                raise RuntimeError(f"action server {client.action_client.ns} not available")
        rospy.wait_for_service("compute_cartesian_path", 10.0)
        self.cartesian = rospy.ServiceProxy("compute_cartesian_path", GetCartesianPath)

    def stop(self) -> None:
        self._stop.set()
        active = self._active
        if active is not None:
            active.cancel_all_goals()  # the controllers stop at their next cycle

    def reset_stop(self) -> None:
        self._stop.clear()

    # -- helpers ---------------------------------------------------------------------------------------------
    def _wait(self, client) -> str:
        self._active = client
        deadline = time.monotonic() + self.timeout_s
        try:
            while not client.wait_for_result(self.rospy.Duration(CONTROL_CYCLE_S)):
                if self._stop.is_set():
                    client.cancel_all_goals()
                    return "aborted by e-stop"
                if time.monotonic() > deadline:
                    client.cancel_all_goals()
                    return f"timed out after {self.timeout_s} s"
        finally:
            self._active = None
        return ""

    def _pose(self, T):
        from geometry_msgs.msg import Pose

        from .core import quaternion_xyzw
        p = Pose()
        p.position.x, p.position.y, p.position.z = (float(v) for v in T[:3, 3])
        p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = map(float, quaternion_xyzw(T[:3, :3]))
        return p

    def _move_to(self, T_wrist) -> str:
        from geometry_msgs.msg import PoseStamped
        from moveit_msgs.msg import (Constraints, MotionPlanRequest, MoveGroupGoal, OrientationConstraint,
                                     PositionConstraint)
        from shape_msgs.msg import SolidPrimitive
        target = PoseStamped()
        target.header.frame_id = self.base_frame
        target.pose = self._pose(T_wrist)
        pos = PositionConstraint(link_name="wrist_roll_link", weight=1.0)
        pos.header.frame_id = self.base_frame
        pos.constraint_region.primitives.append(SolidPrimitive(type=SolidPrimitive.SPHERE, dimensions=[0.005]))
        pos.constraint_region.primitive_poses.append(target.pose)
        ori = OrientationConstraint(link_name="wrist_roll_link", orientation=target.pose.orientation, weight=1.0,
                                    absolute_x_axis_tolerance=0.02, absolute_y_axis_tolerance=0.02,
                                    absolute_z_axis_tolerance=0.02)
        ori.header.frame_id = self.base_frame
        req = MotionPlanRequest(group_name=self.group, num_planning_attempts=3, allowed_planning_time=5.0,
                                max_velocity_scaling_factor=self.velocity_scaling,
                                max_acceleration_scaling_factor=self.velocity_scaling)
        req.goal_constraints.append(Constraints(position_constraints=[pos], orientation_constraints=[ori]))
        goal = MoveGroupGoal(request=req)
        goal.planning_options.plan_only = False
        self.move_group.send_goal(goal)
        reason = self._wait(self.move_group)
        if reason:
            return reason
        code = self.move_group.get_result().error_code.val
        return "" if code == 1 else f"move_group failed (MoveItErrorCodes {code})"

    def _cartesian(self, T_from, T_to) -> str:
        from moveit_msgs.msg import ExecuteTrajectoryGoal
        res = self.cartesian(group_name=self.group, link_name="wrist_roll_link", max_step=0.01, jump_threshold=0.0,
                             avoid_collisions=False,  # the approach must touch the object; the plan was checked
                             waypoints=[self._pose(T_from), self._pose(T_to)])
        if res.error_code.val != 1 or res.fraction < 0.95:
            return f"Cartesian path only {res.fraction:.0%} feasible (code {res.error_code.val})"
        self.execute_traj.send_goal(ExecuteTrajectoryGoal(trajectory=res.solution))
        reason = self._wait(self.execute_traj)
        if reason:
            return reason
        code = self.execute_traj.get_result().error_code.val
        return "" if code == 1 else f"execute_trajectory failed (MoveItErrorCodes {code})"

    def _grip(self, position: float) -> tuple[str, float]:
        from control_msgs.msg import GripperCommandGoal
        goal = GripperCommandGoal()
        goal.command.position, goal.command.max_effort = position, self.max_effort
        self.gripper.send_goal(goal)
        reason = self._wait(self.gripper)
        result = self.gripper.get_result()
        return reason, float(result.position) if result is not None else -1.0

    # -- the sequence ----------------------------------------------------------------------------------------
    def execute(self, T_base_gl: np.ndarray, width_m: float, pre_grasp_m: float | None = None) -> ExecutionResult:
        T_gl = check_transform(T_base_gl, "grasp")
        pre = self.pre_grasp_m if pre_grasp_m is None else pre_grasp_m
        W_grasp = wrist_roll_from_gripper_link(T_gl)
        W_pre = backed_off(T_gl, pre + WRIST_ROLL_TO_GRIPPER_LINK)
        W_up = W_grasp.copy()
        W_up[2, 3] += self.lift_m
        gap = -1.0

        def ended(phase, reason):
            return ExecutionResult(False, gap, phase, reason, aborted=reason == "aborted by e-stop")

        for phase, step in (("open", lambda: self._grip(0.10)[0]), ("pre-grasp", lambda: self._move_to(W_pre)),
                            ("approach", lambda: self._cartesian(W_pre, W_grasp))):
            if self._stop.is_set():
                return ended(phase, "aborted by e-stop")
            reason = step()
            if reason:
                return ended(phase, reason)
        reason, gap = self._grip(0.0)
        if reason:
            return ended("close", reason)
        if gap < self.min_gap_m:
            return ended("close", f"gripper closed on nothing (gap {gap:.4f} m)")
        reason = self._cartesian(W_grasp, W_up)
        if reason:
            return ended("lift", reason)
        reason, gap = self._grip(0.0)  # squeeze again: the reported position is the gap with the load
        if reason:
            return ended("hold", reason)
        if gap < self.min_gap_m:
            return ended("hold", f"object slipped out (gap {gap:.4f} m)")
        return ExecutionResult(True, gap, "done", "")
