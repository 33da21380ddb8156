"""The simulated Fetch stand-in: a camera and a parallel-jaw executor over one MuJoCo world (sim/world.py).

`base_link` here is the sim world frame (x forward, z up, floor at z = 0, the head camera about 1.1 m up behind
the table, as on a Fetch): T_base_world = identity. The executor sees only the gripper (finger gap, its own
motion), never the objects' labels; the judgement with ground truth stays in bench/bench_closed_loop.py, which
watches through `observer`.

The world persists between attempts: after each execution the gripper is parked and the scene settles where
the attempt left it, and the next capture renders that state (a failed grasp may have moved the object)."""
from __future__ import annotations

import threading
import time
from typing import Callable

import numpy as np

from .core import cgn_from_gripper_link, check_transform
from .executor import ExecutionResult
from .frames import Frame

CONTROL_CYCLE_S = 0.01  # the e-stop flag is read every cycle (5 physics steps of 2 ms)
LIFT_M = 0.15
CLOSE_CTRL = -0.02  # finger position target past closed: the actuators squeeze at their force limit


class SimWorld:
    """One MuJoCo world shared by the camera and the executor (a lock: one at a time)."""

    def __init__(self, world):
        self.world = world
        self.lock = threading.Lock()
        self.captures = 0
        self.executions = 0

    @classmethod
    def from_scene_dir(cls, folder) -> "SimWorld":
        from sim.suite import load_scene
        return cls(load_scene(folder).world())


class SimCamera:
    """Renders the world's current state from its head camera, as the Fetch head camera would publish it.

    noise_seed: depth through sim/sensor.py's structured-light model (the Fetch's head camera is one), seeded per
    capture (noise_seed + capture number); None: the clean render."""

    def __init__(self, sim: SimWorld, frame_id: str = "head_camera_rgb_optical_frame", noise_seed: int | None = 0,
                 first: tuple[np.ndarray, np.ndarray] | None = None):
        self.sim = sim
        self.frame_id = frame_id
        self.noise_seed = noise_seed
        self.first = first  # (rgb, depth) recorded of the world's initial state (a suite scene's own files)

    def capture(self) -> Frame:
        if self.first is not None and self.sim.captures == 0 and self.sim.executions == 0:
            rgb, depth = self.first  # nothing has moved since it was recorded: replay it
            self.sim.captures = 1
            return Frame(rgb, depth, self.sim.world.scene.camera.intrinsics().as_dict(),
                         np.asarray(self.sim.world.T_world_cam, np.float64), "sim-1", time.time(), self.frame_id)
        with self.sim.lock:
            r = self.sim.world.render()
            self.sim.captures += 1
            n = self.sim.captures
        depth = r.depth
        if self.noise_seed is not None:
            from sim.sensor import noisy_depth
            depth = noisy_depth(depth, np.random.default_rng(self.noise_seed + n))
        return Frame(r.rgb, depth, r.intrinsics.as_dict(), np.asarray(r.T_world_cam, np.float64),
                     f"sim-{n}", time.time(), self.frame_id)


class MujocoExecutor:
    """Executes a gripper_link pose (base_link) with the simulated gripper: pre-grasp, approach, close, lift, hold.

    realtime: pace the simulation to the wall clock (1.0) as a real arm would take, or run as fast as it can (0).
    observer(phase, world): called after each phase (the bench reads ground truth through it).
    The gripper opens fully for the approach (as the Fetch and sim/world.py's executor do); `width_m` is not used.
    It steps World's primitives (place_gripper, tug_path; _restore, _run): World.execute_grasp has no stop hook."""

    name = "mujoco"

    def __init__(self, sim: SimWorld, min_gap_m: float = 0.004, realtime: float = 0.0,
                 observer: Callable[[str, object], None] | None = None):
        self.sim = sim
        self.min_gap_m = min_gap_m
        self.realtime = realtime
        self.observer = observer
        self._stop = threading.Event()

    def stop(self) -> None:
        self._stop.set()

    def reset_stop(self) -> None:
        self._stop.clear()

    def finger_gap(self) -> float:
        w = self.sim.world
        return float(sum(w.data.qpos[q] for q in w._finger_qadr))

    def execute(self, T_base_gl: np.ndarray, width_m: float, pre_grasp_m: float = 0.10) -> ExecutionResult:
        T_gl = check_transform(T_base_gl, "grasp")
        T_g = cgn_from_gripper_link(T_gl)  # the MuJoCo gripper body is modelled in the CGN gripper frame
        with self.sim.lock:
            self.sim.executions += 1
            try:
                return self._execute(T_g, pre_grasp_m)
            finally:
                self._settle_after()

    # -- phases ---------------------------------------------------------------------------------------------
    def _cycle(self, seconds: float, path=None) -> str:
        """Run `seconds` in control cycles; '' or why it stopped (e-stop, instability)."""
        w = self.sim.world
        cycles = max(1, int(round(seconds / CONTROL_CYCLE_S)))
        start = time.perf_counter()
        for k in range(cycles):
            if self._stop.is_set():
                return "aborted by e-stop"
            s0, s1 = k / cycles, (k + 1) / cycles
            reason = w._run(CONTROL_CYCLE_S, None if path is None else (lambda s: path(s0 + s * (s1 - s0))))
            if reason:
                return reason
            if self.realtime > 0:
                ahead = (k + 1) * CONTROL_CYCLE_S / self.realtime - (time.perf_counter() - start)
                if ahead > 0:
                    time.sleep(ahead)
        return ""

    def _execute(self, T_g: np.ndarray, pre_grasp_m: float) -> ExecutionResult:
        from sim.world import tug_path
        w = self.sim.world
        w._restore()
        T_pre = T_g.copy()
        T_pre[:3, 3] -= pre_grasp_m * T_g[:3, 2]
        w.place_gripper(T_pre)

        def result(ok, phase, reason, aborted=False):
            return ExecutionResult(ok, self.finger_gap(), phase, reason, aborted)

        def ended(phase, reason):
            return result(False, phase, reason, aborted=reason == "aborted by e-stop")

        if self._stop.is_set():
            return ended("pre-grasp", "aborted by e-stop")
        if any(True for _ in w._gripper_contacts()):  # the robot's collision check before moving in
            return result(False, "pre-grasp", "collision at the pre-grasp pose")
        self._observe("pre-grasp")

        def lerp(T0, T1):
            def at(s):
                T = T0.copy()
                T[:3, 3] = T0[:3, 3] + s * (T1[:3, 3] - T0[:3, 3])
                return T
            return at

        reason = self._cycle(0.25, lerp(T_pre, T_g))
        if reason:
            return ended("approach", reason)
        self._observe("approach")
        w.data.ctrl[:] = CLOSE_CTRL
        reason = self._cycle(0.5)
        self._observe("close")
        if reason:
            return ended("close", reason)
        if self.finger_gap() < self.min_gap_m:
            return result(False, "close", f"gripper closed on nothing (gap {self.finger_gap():.4f} m)")
        T_up = T_g.copy()
        T_up[2, 3] += LIFT_M
        reason = self._cycle(1.0, lerp(T_g, T_up))
        if reason:
            return ended("lift", reason)
        self._observe("lift")
        # Hold, tug sideways and back, hold (as sim/world.py's executor does): a slipping object shows as the gap
        # closing.
        reason = self._cycle(0.4) or self._cycle(0.8, tug_path(T_up)) or self._cycle(0.2)
        if reason:
            return ended("hold", reason)
        self._observe("hold")
        gap = self.finger_gap()
        if gap < self.min_gap_m:
            return result(False, "hold", f"object slipped out (gap {gap:.4f} m)")
        return result(True, "done", "")

    def _observe(self, phase: str) -> None:
        if self.observer is not None:
            self.observer(phase, self.sim.world)

    def _settle_after(self) -> None:
        """Open, move the gripper away, let the scene settle, and make that the state the camera sees next."""
        w = self.sim.world
        if not np.all(np.isfinite(w.data.qpos)):
            w._restore()
            return
        w.data.ctrl[:] = 0.05
        a = w._grip_qadr
        w.data.qpos[a:a + 7] = [0, 0, 3, 1, 0, 0, 0]
        w.data.qvel[w._grip_dadr:w._grip_dadr + 6] = 0
        w.data.mocap_pos[w._mocap] = [0, 0, 3]
        w.data.mocap_quat[w._mocap] = [1, 0, 0, 0]
        w._run(1.0)
        if np.all(np.isfinite(w.data.qpos)):
            w.data.qvel[:] = 0
            w.settled_qpos = w.data.qpos.copy()
        w._restore()

