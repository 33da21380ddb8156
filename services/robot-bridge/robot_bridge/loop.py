"""The closed loop: capture → orchestrator → base_link → safety → execute → judge by the gripper → retry.

Every attempt is recorded, logged as one JSON line (logger `robot_bridge.attempts`) and counted in Prometheus."""
from __future__ import annotations

import json
import logging
import threading
import time
from dataclasses import asdict, dataclass, field
from typing import Callable

import numpy as np
from prometheus_client import Counter, Histogram

from ovalgrasp.gripper import APPROACH_TRAVEL

from .core import PlannedGrasp, SafetyLimits, plan_grasps, quaternion_xyzw
from .executor import Executor
from .frames import Frame, FrameSource

log = logging.getLogger("robot_bridge.attempts")

ATTEMPTS = Counter("ovalgrasp_robot_attempts_total", "Grasp attempts by outcome", ["outcome"])
ATTEMPT_SECONDS = Histogram("ovalgrasp_robot_attempt_duration_seconds", "Time per attempt phase", ["phase"],
                            buckets=(0.05, 0.1, 0.25, 0.5, 1, 2, 5, 10, 30, 60))
EXECUTIONS = Counter("ovalgrasp_robot_executions_total", "Execute calls by final result", ["result"])

OUTCOMES = ("success", "failed", "refused", "no_grasp", "aborted", "error", "dry_run")


def pose_dict(T: np.ndarray) -> dict:
    return {"position": [round(float(v), 6) for v in T[:3, 3]],
            "quaternion_xyzw": [round(float(v), 6) for v in quaternion_xyzw(T[:3, :3])]}


def grasp_dict(p: PlannedGrasp) -> dict:
    return {"rank": p.rank, "grasp": pose_dict(p.T_base_gl), "pre_grasp": pose_dict(p.T_base_pre),
            "wrist_roll": pose_dict(p.T_base_wrist), "width_m": round(p.width_m, 5),
            "total_score": round(p.total_score, 4), "refusal": p.refusal}


@dataclass
class Attempt:
    attempt: int
    frame_id: str
    task: str
    orchestrator_request_id: str
    outcome: str  # one of OUTCOMES
    reason: str
    grasp: dict | None  # grasp_dict of what was (or would have been) executed
    finger_gap_m: float = -1.0
    phase: str = ""
    timings_s: dict = field(default_factory=dict)


@dataclass
class Plan:
    frame: Frame
    response: dict | None  # the orchestrator's GraspResponse body
    candidates: list[PlannedGrasp]
    selected: PlannedGrasp | None
    reason: str  # why nothing is selected
    timings_s: dict


# (frame, task) → GraspResponse dict; raises on failure (its message is recorded)
Planner = Callable[[Frame, str], dict]


class OrchestratorPlanner:
    """The orchestrator's POST /v1/grasp through ovalgrasp.client, with the frame's camera pose as T_world_cam."""

    def __init__(self, url: str, top_k: int = 5, timeout_s: float = 60.0):
        from ovalgrasp.client import OvalGraspClient
        self.client = OvalGraspClient(url, timeout=timeout_s)
        self.top_k = top_k

    def __call__(self, frame: Frame, task: str) -> dict:
        from ovalgrasp.codecs import encode_depth_png, encode_png
        return self.client.grasp(encode_png(frame.rgb), encode_depth_png(frame.depth), frame.intrinsics, task,
                                 T_world_cam=frame.T_base_cam, options={"top_k": self.top_k})

    def close(self) -> None:
        self.client.close()


@dataclass
class LoopConfig:
    max_attempts: int = 3
    pre_grasp_m: float = APPROACH_TRAVEL
    avoid_radius_m: float = 0.03  # a retry skips grasps this close to one that failed
    limits: SafetyLimits = field(default_factory=SafetyLimits)


def plan_from_response(frame: Frame, response: dict, config: LoopConfig, avoid: list[np.ndarray] = (),
                       timings_s: dict | None = None) -> Plan:
    """The orchestrator's answer for `frame` as base_link candidates, the first executable one selected."""
    cands = plan_grasps(response, frame.T_base_cam, config.limits, config.pre_grasp_m, list(avoid),
                        config.avoid_radius_m)
    selected = next((c for c in cands if not c.refusal), None)
    if selected is not None:
        reason = ""
    elif cands:
        reason = f"every candidate refused; best: {cands[0].refusal}"
    else:
        reason = f"no grasp ({response.get('no_grasp_reason') or 'no candidate holds the object'})"
    return Plan(frame, response, cands, selected, reason, dict(timings_s or {}))


class ClosedLoop:
    """Plans and executes a task with retries. `on_attempt(attempt)` and `on_state(state)` report progress."""

    def __init__(self, source: FrameSource, planner: Planner, executor: Executor, config: LoopConfig = LoopConfig(),
                 on_attempt: Callable[[Attempt], None] | None = None,
                 on_state: Callable[[str], None] | None = None):
        self.source, self.planner, self.executor, self.config = source, planner, executor, config
        self.on_attempt = on_attempt or (lambda a: None)
        self.on_state = on_state or (lambda s: None)
        self.on_plan: Callable[[Plan], None] = lambda p: None  # e.g. the ROS node publishes every plan
        self.stopped = threading.Event()

    def plan(self, task: str, avoid: list[np.ndarray] = ()) -> Plan:
        """Capture a fresh frame, ask the orchestrator, transform and check every candidate. Never moves."""
        t0 = time.perf_counter()
        frame = self.source.capture()
        t1 = time.perf_counter()
        response = self.planner(frame, task)
        t2 = time.perf_counter()
        plan = plan_from_response(frame, response, self.config, avoid,
                                  {"capture": round(t1 - t0, 4), "plan": round(t2 - t1, 4)})
        self.on_plan(plan)
        return plan

    def stop(self) -> None:
        self.stopped.set()
        self.executor.stop()

    def run(self, task: str, move: bool, max_attempts: int | None = None) -> list[Attempt]:
        """Up to `max_attempts`; stops at the first success, an e-stop, or a dry run (move=False: plan only)."""
        self.stopped.clear()
        attempts: list[Attempt] = []
        failed_at: list[np.ndarray] = []
        for n in range(1, (max_attempts or self.config.max_attempts) + 1):
            if self.stopped.is_set():
                break
            t0 = time.perf_counter()
            self.on_state("planning")
            try:
                plan = self.plan(task, failed_at)
            except Exception as exc:  # an unavailable orchestrator or camera is an attempt that failed, recorded
                a = Attempt(n, "", task, "", "error", f"planning failed: {exc}", None,
                            timings_s={"total": round(time.perf_counter() - t0, 4)})
                self._record(attempts, a)
                continue
            rid = (plan.response or {}).get("request_id", "")
            if plan.selected is None:
                outcome = "refused" if plan.candidates else "no_grasp"
                best = grasp_dict(plan.candidates[0]) if plan.candidates else None
                self._record(attempts, Attempt(n, plan.frame.frame_id, task, rid, outcome, plan.reason, best,
                                               timings_s={**plan.timings_s,
                                                          "total": round(time.perf_counter() - t0, 4)}))
                if (plan.response or {}).get("no_grasp_reason") == "ambiguous":
                    break  # look-alikes: another frame will not tell them apart; the caller must name the target
                continue
            g = plan.selected
            if not move:
                self._record(attempts, Attempt(n, plan.frame.frame_id, task, rid, "dry_run",
                                               "dry run: nothing moved", grasp_dict(g),
                                               timings_s={**plan.timings_s,
                                                          "total": round(time.perf_counter() - t0, 4)}))
                break
            if self.stopped.is_set():
                self._record(attempts, Attempt(n, plan.frame.frame_id, task, rid, "aborted", "aborted by e-stop",
                                               grasp_dict(g), timings_s=plan.timings_s))
                break
            self.on_state("executing")
            t3 = time.perf_counter()
            try:
                result = self.executor.execute(g.T_base_gl, g.width_m, self.config.pre_grasp_m)
            except Exception as exc:  # the arm's own failure: recorded, and no retry on an arm in an unknown state
                log.exception("executor failed")
                self._record(attempts, Attempt(n, plan.frame.frame_id, task, rid, "error", f"executor failed: {exc}",
                                               grasp_dict(g), timings_s={**plan.timings_s,
                                                                         "total": round(time.perf_counter() - t0, 4)}))
                break
            t4 = time.perf_counter()
            outcome = "success" if result.success else "aborted" if result.aborted else "failed"
            self._record(attempts, Attempt(n, plan.frame.frame_id, task, rid, outcome, result.reason, grasp_dict(g),
                                           round(result.finger_gap_m, 5), result.phase,
                                           {**plan.timings_s, "execute": round(t4 - t3, 4),
                                            "total": round(t4 - t0, 4)}))
            if result.success or result.aborted:
                break
            failed_at.append(g.T_base_gl[:3, 3].copy())
        self.on_state("stopped" if self.stopped.is_set() else "idle")
        final = attempts[-1].outcome if attempts else "aborted"
        EXECUTIONS.labels(final if final in ("success", "aborted", "dry_run") else "failed").inc()
        return attempts

    def _record(self, attempts: list[Attempt], a: Attempt) -> None:
        attempts.append(a)
        ATTEMPTS.labels(a.outcome).inc()
        for phase in ("capture", "plan", "execute"):
            if phase in a.timings_s:
                ATTEMPT_SECONDS.labels(phase).observe(a.timings_s[phase])
        log.info(json.dumps({"event": "attempt", **asdict(a)}))
        self.on_attempt(a)
