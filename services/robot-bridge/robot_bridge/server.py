"""gRPC server of the robot bridge: Plan, Arm/Disarm, Execute (closed loop), Stop (e-stop), StreamStatus.

`python -m robot_bridge.server --port N [--metrics-port M]`, configured by OVALGRASP_BRIDGE_* (settings.py)."""
from __future__ import annotations

import asyncio
import hmac
import json
import logging
import secrets
import threading

import grpc
import httpx

from ovalgrasp.client import InvalidRequest
from ovalgrasp.service import StageError, rpc
from ovalgrasp.v1 import robot_bridge_pb2 as pb
from ovalgrasp.v1 import robot_bridge_pb2_grpc as pb_grpc

from .core import BridgeInputError
from .loop import Attempt, ClosedLoop, OrchestratorPlanner, grasp_dict
from .settings import BridgeSettings

FULL_NAME = pb.DESCRIPTOR.services_by_name["RobotBridge"].full_name
HISTORY = 100
log = logging.getLogger("robot_bridge")


def _pose_pb(d: dict) -> pb.Pose:
    return pb.Pose(position=d["position"], quaternion_xyzw=d["quaternion_xyzw"])


def grasp_pb(d: dict) -> pb.PlannedGrasp:
    return pb.PlannedGrasp(rank=d["rank"], grasp=_pose_pb(d["grasp"]), pre_grasp=_pose_pb(d["pre_grasp"]),
                           wrist_roll=_pose_pb(d["wrist_roll"]), width_m=d["width_m"],
                           total_score=d["total_score"], refusal=d["refusal"])


def attempt_pb(a: Attempt) -> pb.Attempt:
    msg = pb.Attempt(attempt=a.attempt, frame_id=a.frame_id, task=a.task,
                     orchestrator_request_id=a.orchestrator_request_id, outcome=a.outcome, reason=a.reason,
                     finger_gap_m=a.finger_gap_m, phase=a.phase, timings_s=a.timings_s)
    if a.grasp is not None:
        msg.grasp.CopyFrom(grasp_pb(a.grasp))
    return msg


def _task(task: str) -> str:
    if not task.strip() or len(task) > 500:
        raise StageError(grpc.StatusCode.INVALID_ARGUMENT, "task: must be 1–500 characters")
    return task


class RobotBridgeServicer(pb_grpc.RobotBridgeServicer):
    def __init__(self, loop: ClosedLoop, dry_run: bool, executor_name: str):
        self.loop = loop
        self.dry_run = dry_run
        self.executor_name = executor_name
        self.token: str | None = None
        self.state = "idle"
        self.history: list[Attempt] = []
        self.busy = threading.Lock()
        self._watchers: set[asyncio.Queue] = set()
        self._aio = asyncio.get_running_loop()
        loop.on_attempt = self._attempt
        loop.on_state = self._state

    # -- status fan-out (called from the execution thread) -------------------------------------------------
    def _status(self) -> pb.BridgeStatus:
        return pb.BridgeStatus(state=self.state, armed=self.token is not None, dry_run=self.dry_run,
                               executor=self.executor_name, attempts=[attempt_pb(a) for a in self.history])

    def _publish(self) -> None:
        status = self._status()
        for q in list(self._watchers):
            self._aio.call_soon_threadsafe(q.put_nowait, status)

    def _attempt(self, a: Attempt) -> None:
        self.history = (self.history + [a])[-HISTORY:]
        self._publish()

    def _state(self, state: str) -> None:
        self.state = state
        self._publish()

    # -- RPCs ------------------------------------------------------------------------------------------------
    @rpc("bridge.plan", {BridgeInputError: grpc.StatusCode.INVALID_ARGUMENT})
    async def Plan(self, request, context):
        task = _task(request.task)
        plan = await asyncio.to_thread(self._plan, task)
        out = pb.PlanResponse(frame_id=plan.frame.frame_id, reason=plan.reason, base_frame="base_link",
                              orchestrator_request_id=(plan.response or {}).get("request_id", ""),
                              candidates=[grasp_pb(grasp_dict(c)) for c in plan.candidates])
        if plan.selected is not None:
            out.selected.CopyFrom(grasp_pb(grasp_dict(plan.selected)))
        return out

    def _plan(self, task):
        try:
            return self.loop.plan(task)
        except InvalidRequest as exc:  # the orchestrator refused what we sent: name its field
            raise StageError(grpc.StatusCode.INVALID_ARGUMENT, f"{exc.field or 'request'}: {exc.problem}")
        except httpx.HTTPError as exc:
            raise StageError(grpc.StatusCode.UNAVAILABLE, f"orchestrator: {exc}")
        except TimeoutError as exc:  # no camera frame (ROS backend)
            raise StageError(grpc.StatusCode.UNAVAILABLE, f"camera: {exc}")

    @rpc("bridge.arm")
    async def Arm(self, request, context):
        self.token = secrets.token_hex(16)
        self.loop.executor.reset_stop()  # arming is the operator's explicit release of an e-stop
        log.warning("armed")
        self._publish()
        return pb.ArmResponse(token=self.token)

    @rpc("bridge.disarm")
    async def Disarm(self, request, context):
        self.token = None
        self._publish()
        return pb.DisarmResponse()

    @rpc("bridge.execute")
    async def Execute(self, request, context):
        task = _task(request.task)
        if self.token is None or not hmac.compare_digest(request.token.encode(), self.token.encode()):
            raise StageError(grpc.StatusCode.PERMISSION_DENIED,
                             "token: not armed" if self.token is None else "token: not the current arm token")
        if request.max_attempts < 0 or request.max_attempts > 10:
            raise StageError(grpc.StatusCode.INVALID_ARGUMENT, "max_attempts: must be 0 (default) to 10")
        if not self.busy.acquire(blocking=False):
            raise StageError(grpc.StatusCode.FAILED_PRECONDITION, "bridge: an execution is already running")
        try:
            attempts = await asyncio.to_thread(self.loop.run, task, not self.dry_run, request.max_attempts or None)
        finally:
            self.busy.release()
        last = attempts[-1].outcome if attempts else "aborted"
        return pb.ExecuteResponse(success=last == "success", outcome=last, attempts=[attempt_pb(a) for a in attempts])

    @rpc("bridge.stop")
    async def Stop(self, request, context):
        was = self.busy.locked()
        self.loop.stop()
        self.token = None  # an e-stop disarms: moving again needs a new Arm
        log.warning("e-stop (executing: %s)", was)
        self._state("stopped")
        return pb.StopResponse(was_executing=was)

    async def StreamStatus(self, request, context):
        q: asyncio.Queue = asyncio.Queue()
        self._watchers.add(q)
        try:
            yield self._status()
            while True:
                yield await q.get()
        finally:
            self._watchers.discard(q)


def build_loop(settings: BridgeSettings) -> tuple[ClosedLoop, str]:
    """The frame source and executor of the configured backend, around the orchestrator planner."""
    planner = OrchestratorPlanner(settings.orchestrator_url, settings.top_k)
    if settings.backend == "sim":
        from .sim_backend import MujocoExecutor, SimCamera, SimWorld
        sim = SimWorld.from_scene_dir(settings.sim_scene)
        source, executor = SimCamera(sim), MujocoExecutor(sim, settings.min_finger_gap_m, settings.sim_realtime)
        return ClosedLoop(source, planner, executor, settings.loop_config()), executor.name
    from .moveit_executor import MoveItExecutor
    from .ros_node import BridgeNode
    node = BridgeNode.from_params(planner=planner, limits=settings.limits(), pre_grasp_m=settings.pre_grasp_m)
    executor = MoveItExecutor(settings.pre_grasp_m, min_gap_m=settings.min_finger_gap_m)
    node.executor = executor  # the e-stop topic stops it
    loop = ClosedLoop(node, planner, executor, settings.loop_config())
    loop.on_plan = node.publish  # every plan shows in RViz: poses, markers, overlay
    return loop, executor.name


async def serve(settings: BridgeSettings, port: int = 0, host: str = "127.0.0.1"):
    """Build, bind and start; returns (server, port, health servicer, servicer). SERVING once started."""
    from ovalgrasp.service import create_server, mark
    loop, name = await asyncio.to_thread(build_loop, settings)
    servicer = RobotBridgeServicer(loop, settings.dry_run, name)
    server, bound, hs = create_server("robot-bridge", [FULL_NAME],
                                      lambda s: pb_grpc.add_RobotBridgeServicer_to_server(servicer, s), port, host)
    await server.start()
    mark(hs, [FULL_NAME], True)
    return server, bound, hs, servicer


def main(argv=None):
    import argparse
    import signal

    from prometheus_client import start_http_server

    from ovalgrasp.service import configure_logging, mark
    parser = argparse.ArgumentParser(prog="robot-bridge-server")
    parser.add_argument("--port", type=int, default=0)
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--metrics-port", type=int, default=0, help="Prometheus /metrics port (0 = off)")
    args = parser.parse_args(argv)
    configure_logging("robot-bridge")
    settings = BridgeSettings()  # invalid settings fail here, at start-up
    if args.metrics_port:
        start_http_server(args.metrics_port, addr=args.host)

    async def run():
        server, port, hs, servicer = await serve(settings, args.port, args.host)
        print(json.dumps({"service": "robot-bridge", "port": port, "dry_run": settings.dry_run}), flush=True)
        stop = asyncio.Event()
        for sig in (signal.SIGTERM, signal.SIGINT):
            asyncio.get_running_loop().add_signal_handler(sig, stop.set)
        await stop.wait()
        mark(hs, [FULL_NAME], False)
        servicer.loop.stop()  # never leave the arm moving on shutdown
        await server.stop(5.0)

    asyncio.run(run())


if __name__ == "__main__":
    main()

