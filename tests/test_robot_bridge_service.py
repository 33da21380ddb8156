"""The robot bridge's gRPC service as a real process (sim backend: the MuJoCo camera and executor) against a real
orchestrator over HTTP on loopback: plan without moving, arming, dry run, execution, e-stop, refusals."""
import json
import os
import socket
import subprocess
import sys
import threading
import time

import grpc
import httpx
import numpy as np
import pytest

from ovalgrasp.v1 import robot_bridge_pb2 as pb
from ovalgrasp.v1 import robot_bridge_pb2_grpc as pb_grpc

pytestmark = pytest.mark.slow
TASK = "drink coffee from the mug"


@pytest.fixture(scope="module")
def start_bridge(orchestrator, mug_scene_dir, tmp_path_factory):
    """start(**settings) → a stub of a new bridge process; .log is its stderr (JSON lines), .metrics its /metrics."""
    started = []

    def start(**settings):
        env = {**os.environ, "OVALGRASP_BRIDGE_ORCHESTRATOR_URL": orchestrator,
               "OVALGRASP_BRIDGE_SIM_SCENE": str(mug_scene_dir)}
        env.update({f"OVALGRASP_BRIDGE_{k.upper()}": str(v) for k, v in settings.items()})
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            metrics_port = s.getsockname()[1]
        log = tmp_path_factory.mktemp("bridge") / "stderr.log"
        with open(log, "w") as err:
            p = subprocess.Popen([sys.executable, "-m", "robot_bridge.server", "--port", "0", "--metrics-port",
                                  str(metrics_port)], env=env, stdout=subprocess.PIPE, stderr=err, text=True)
        started.append(p)
        line = p.stdout.readline()
        assert line, f"robot bridge exited during start-up (code {p.wait()}): {log.read_text()[-2000:]}"
        stub = pb_grpc.RobotBridgeStub(grpc.insecure_channel(f"127.0.0.1:{json.loads(line)['port']}"))
        stub.log = log
        stub.metrics = f"http://127.0.0.1:{metrics_port}/metrics"
        return stub

    yield start
    for p in started:
        p.terminate()
        p.wait(10)


def _position(pose):
    return np.array(pose.position)


def test_plan_gives_a_base_link_grasp_and_moves_nothing(start_bridge):
    stub = start_bridge()
    plan = stub.Plan(pb.PlanRequest(task=TASK), timeout=60)
    assert plan.base_frame == "base_link" and plan.HasField("selected") and plan.selected.refusal == ""
    assert plan.orchestrator_request_id and plan.frame_id == "sim-1"
    g = plan.selected
    p, pre, wrist = _position(g.grasp), _position(g.pre_grasp), _position(g.wrist_roll)
    assert 0.5 < p[0] < 1.1 and 0.72 < p[2] < 1.0  # on the table in front of the robot
    approach = (p - pre) / np.linalg.norm(p - pre)
    assert np.linalg.norm(p - pre) == pytest.approx(0.10, abs=1e-5)
    np.testing.assert_allclose(p - wrist, 0.16645 * approach, atol=1e-5)
    status = next(stub.StreamStatus(pb.StatusRequest(), timeout=10))
    assert status.state == "idle" and not status.armed and status.dry_run and status.executor == "mujoco"
    assert list(status.attempts) == []  # Plan is not an attempt: nothing moved


def test_unarmed_execute_is_refused_and_dry_run_is_the_default(start_bridge):
    stub = start_bridge()
    with pytest.raises(grpc.RpcError) as e:
        stub.Execute(pb.ExecuteRequest(task=TASK), timeout=60)
    assert e.value.code() == grpc.StatusCode.PERMISSION_DENIED and e.value.details() == "token: not armed"
    token = stub.Arm(pb.ArmRequest()).token
    with pytest.raises(grpc.RpcError) as e:
        stub.Execute(pb.ExecuteRequest(task=TASK, token="0" * 32), timeout=60)
    assert e.value.code() == grpc.StatusCode.PERMISSION_DENIED and "not the current arm token" in e.value.details()
    with pytest.raises(grpc.RpcError) as e:
        stub.Execute(pb.ExecuteRequest(task=" ", token=token), timeout=60)
    assert e.value.code() == grpc.StatusCode.INVALID_ARGUMENT and e.value.details().startswith("task:")
    with pytest.raises(grpc.RpcError) as e:
        stub.Execute(pb.ExecuteRequest(task=TASK, token=token, max_attempts=11), timeout=60)
    assert e.value.code() == grpc.StatusCode.INVALID_ARGUMENT and e.value.details().startswith("max_attempts:")
    r = stub.Execute(pb.ExecuteRequest(task=TASK, token=token), timeout=60)  # armed, but dry run by default
    assert not r.success and r.outcome == "dry_run" and len(r.attempts) == 1
    a = r.attempts[0]
    assert a.finger_gap_m == -1 and a.HasField("grasp") and a.grasp.refusal == ""
    stub.Disarm(pb.DisarmRequest())
    with pytest.raises(grpc.RpcError) as e:
        stub.Execute(pb.ExecuteRequest(task=TASK, token=token), timeout=60)
    assert e.value.code() == grpc.StatusCode.PERMISSION_DENIED


def test_out_of_workspace_is_refused_with_the_reason(start_bridge):
    stub = start_bridge(dry_run="false", workspace_max="[1.15, 0.7, 0.6]")  # a box below the table top
    plan = stub.Plan(pb.PlanRequest(task=TASK), timeout=60)
    assert not plan.HasField("selected") and plan.candidates
    assert all("outside the workspace box" in c.refusal and c.refusal.endswith("on z") for c in plan.candidates)
    assert plan.reason.startswith("every candidate refused")
    token = stub.Arm(pb.ArmRequest()).token
    r = stub.Execute(pb.ExecuteRequest(task=TASK, token=token, max_attempts=2), timeout=120)
    assert [a.outcome for a in r.attempts] == ["refused", "refused"] and not r.success
    assert all(a.finger_gap_m == -1 for a in r.attempts)  # the executor never ran


def _watch(stub):
    statuses = []
    stream = stub.StreamStatus(pb.StatusRequest(), timeout=120)

    def read():
        try:
            for s in stream:
                statuses.append(s)
        except grpc.RpcError as exc:  # cancelled at the test's end
            assert exc.code() == grpc.StatusCode.CANCELLED, exc

    threading.Thread(target=read, daemon=True).start()
    return statuses, stream


def test_armed_execute_grasps_and_reports_the_gripper(start_bridge):
    stub = start_bridge(dry_run="false", sim_realtime="0")
    statuses, stream = _watch(stub)
    token = stub.Arm(pb.ArmRequest()).token
    r = stub.Execute(pb.ExecuteRequest(task=TASK, token=token, max_attempts=1), timeout=120)
    a = r.attempts[0]
    # The mug's selected grasp lifts it (tests/test_e2e.py): the gripper ends held apart by it.
    assert r.success and a.outcome == "success" and a.phase == "done" and 0.004 < a.finger_gap_m < 0.1, a
    assert set(a.timings_s) == {"capture", "plan", "execute", "total"} and a.frame_id == "sim-1"
    time.sleep(0.2)
    states = [s.state for s in statuses]
    changes = [x for i, x in enumerate(states) if i == 0 or x != states[i - 1]]
    assert changes == ["idle", "planning", "executing", "idle"]
    assert [x.outcome for x in statuses[-1].attempts] == ["success"] and statuses[-1].armed
    # One JSON log line per attempt, with the grasp in base_link; and the Prometheus counters.
    lines = [json.loads(json.loads(x)["message"]) for x in stub.log.read_text().splitlines()
             if x.startswith("{") and '"logger": "robot_bridge.attempts"' in x]
    assert len(lines) == 1 and lines[0]["event"] == "attempt" and lines[0]["outcome"] == "success"
    assert lines[0]["frame_id"] == "sim-1" and lines[0]["task"] == TASK and lines[0]["orchestrator_request_id"]
    np.testing.assert_allclose(lines[0]["grasp"]["grasp"]["position"], list(a.grasp.grasp.position), atol=1e-6)
    metrics = httpx.get(stub.metrics).text
    assert 'ovalgrasp_robot_attempts_total{outcome="success"} 1.0' in metrics
    assert 'ovalgrasp_robot_attempt_duration_seconds_count{phase="execute"} 1.0' in metrics
    stream.cancel()


def test_estop_aborts_mid_execution(start_bridge):
    stub = start_bridge(dry_run="false", sim_realtime="1.0")  # paced to the wall clock, as an arm moves
    statuses, stream = _watch(stub)
    token = stub.Arm(pb.ArmRequest()).token
    result = {}
    run = threading.Thread(target=lambda: result.update(
        r=stub.Execute(pb.ExecuteRequest(task=TASK, token=token, max_attempts=3), timeout=120)))
    run.start()
    deadline = time.time() + 60
    while not any(s.state == "executing" for s in statuses) and time.time() < deadline:
        time.sleep(0.01)
    time.sleep(0.5)  # well inside the ~3 s execution
    t_stop = time.perf_counter()
    assert stub.Stop(pb.StopRequest()).was_executing
    run.join(30)
    stopped_in = time.perf_counter() - t_stop
    r = result["r"]
    assert r.outcome == "aborted" and not r.success and len(r.attempts) == 1  # no retry after an e-stop
    a = r.attempts[0]
    assert a.reason == "aborted by e-stop" and a.phase in ("approach", "close", "lift"), a
    assert 0.4 < a.timings_s["execute"] < 1.5
    assert stopped_in < 0.5, stopped_in
    with pytest.raises(grpc.RpcError) as e:  # the e-stop disarmed: the old token no longer moves anything
        stub.Execute(pb.ExecuteRequest(task=TASK, token=token), timeout=60)
    assert e.value.code() == grpc.StatusCode.PERMISSION_DENIED
    time.sleep(0.2)
    assert statuses[-1].state == "stopped" and not statuses[-1].armed
    assert [x.outcome for x in statuses[-1].attempts] == ["aborted"]
    stream.cancel()
