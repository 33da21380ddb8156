"""Async jobs against the real app and a real Redis (its own key prefix per test, DB 15): submit → poll → done
with POST /v1/grasp's body; idempotency; bad input refused as /v1/grasp refuses it; a full backlog → 429; a worker
process SIGKILLed mid-job → reclaimed (XAUTOCLAIM) and finished by another, nothing lost; artifacts served by
another replica; Redis down or frozen → POST /v1/jobs 503 while /v1/grasp answers, then the workers resume."""
import base64
import json
import os
import signal
import socket
import subprocess
import sys
import time
import uuid
from contextlib import contextmanager
from datetime import datetime
from pathlib import Path

import jsonschema
import numpy as np
import pytest
import redis
from fastapi.testclient import TestClient

from orchestrator.app import MAX_PAYLOAD_BYTES, create_app
from orchestrator.settings import OrchestratorSettings
from orchestrator.stages import STAGES, LocalStages
from ovalgrasp.client import Busy, GraspResponse, Job, OvalGraspClient, StageUnavailableError
from ovalgrasp.sample import sample_form

REDIS = "redis://127.0.0.1:6379/15"
ROOT = Path(__file__).resolve().parents[1]
DATA, FILES = sample_form()


@pytest.fixture(scope="module")
def stages():
    s = LocalStages()
    with TestClient(create_app(s)) as c:  # warm the models once for the module
        assert c.post("/v1/grasp", data=DATA, files=FILES).status_code == 200
    return s


@pytest.fixture
def prefix():
    """A key prefix of this test's own; its keys are deleted afterwards."""
    p = f"test-jobs:{uuid.uuid4().hex[:8]}:"
    yield p
    r = redis.Redis.from_url(REDIS)
    for key in r.scan_iter(match=p + "*"):
        r.delete(key)
    r.close()


def _settings(prefix: str, url: str = REDIS, **kw) -> OrchestratorSettings:
    return OrchestratorSettings(jobs_redis_url=url, jobs_prefix=prefix, job_min_idle_s=1.0, **kw)


def _sparse_depth() -> bytes:
    from ovalgrasp.codecs import decode_png_gray, encode_png
    depth = decode_png_gray(FILES["depth"][1])
    sparse = np.zeros_like(depth)
    sparse[200:203, 300:303] = depth[200:203, 300:303]
    return encode_png(sparse)


def _wait(client: TestClient, job_id: str, timeout: float = 60.0) -> dict:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        job = client.get(f"/v1/jobs/{job_id}").json()
        if job["status"] in ("done", "failed"):
            return job
        time.sleep(0.1)
    raise AssertionError(f"job {job_id} not finished after {timeout} s: {job}")


def test_a_job_is_answered_as_grasp_would_and_a_key_names_one_job(stages, prefix):
    with TestClient(create_app(stages, _settings(prefix))) as client, \
            TestClient(create_app(stages, _settings(prefix, job_workers=0))) as replica:
        sync = client.post("/v1/grasp", data=DATA, files=FILES)
        assert sync.status_code == 200
        first = client.post("/v1/jobs", data=DATA, files=FILES, headers={"Idempotency-Key": "frame-1"})
        assert first.status_code == 202, first.text
        job = Job.model_validate(first.json())
        assert job.status in ("queued", "running") and first.headers["Location"] == f"/v1/jobs/{job.job_id}"
        again = client.post("/v1/jobs", data=DATA, files=FILES, headers={"Idempotency-Key": "frame-1"})
        assert again.status_code == 202 and again.json()["job_id"] == job.job_id
        assert again.headers["Idempotent-Replayed"] == "true"
        other = client.post("/v1/jobs", data={**DATA, "task": "hand me the kettle"}, files=FILES,
                            headers={"Idempotency-Key": "frame-1"})
        assert other.status_code == 409 and other.json()["detail"][0]["field"] == "Idempotency-Key"
        as_json = client.post("/v1/jobs", json={
            "rgb_b64": base64.b64encode(FILES["rgb"][1]).decode(), "depth_b64": base64.b64encode(FILES["depth"][1]
                                                                                                 ).decode(),
            "intrinsics": json.loads(DATA["intrinsics"]), "task": DATA["task"],
            "T_world_cam": None, "target_mask_b64": None, "options": {"top_k": 2}})  # null: as if absent
        assert as_json.status_code == 202, as_json.text
        # Input that only the pipeline finds wrong (9 valid depth pixels: no support plane): the job fails with
        # /v1/grasp's 422, and is not retried.
        sparse = {**FILES, "depth": ("depth.png", _sparse_depth(), "image/png")}
        later = client.post("/v1/jobs", data=DATA, files=sparse)
        assert later.status_code == 202, later.text

        done = _wait(client, job.job_id)
        assert done["status"] == "done" and done["attempts"] == 1 and done["error"] is None, done
        Job.model_validate(done)
        result, expected = done["result"], sync.json()
        GraspResponse.model_validate(result)
        assert set(result) == set(expected) and result["request_id"] != expected["request_id"]
        for key in ("decomposition", "parts", "grasps", "selected_grasp", "candidates", "backends"):
            assert result[key] == expected[key], key  # the same pipeline on the same frame
        assert done["created"] <= done["started"] <= done["finished"]
        small = _wait(client, as_json.json()["job_id"])
        assert small["status"] == "done" and len(small["result"]["grasps"]) == 2
        failed = _wait(client, later.json()["job_id"])
        refused = client.post("/v1/grasp", data=DATA, files=sparse)
        assert failed["status"] == "failed" and failed["attempts"] == 1 and failed["result"] is None, failed
        assert failed["error"] == {"status": 422, **refused.json()} and refused.status_code == 422
        assert failed["error"]["detail"][0]["field"] == "depth"
        Job.model_validate(failed)

        # Another replica (no workers) serves the job and its request's artifacts, from Redis.
        assert replica.get(f"/v1/jobs/{job.job_id}").json() == done
        for name in ("heatmap.png", "overlay.png"):
            png = replica.get(f"/v1/requests/{result['request_id']}/{name}")
            assert png.status_code == 200 and png.headers["content-type"] == "image/png", name
            assert png.content[:4] == b"\x89PNG"
        assert replica.get(f"/v1/requests/{expected['request_id']}/heatmap.png").status_code == 404  # sync: local
        assert client.get(f"/v1/requests/{expected['request_id']}/heatmap.png").status_code == 200
        assert replica.get(f"/v1/jobs/{uuid.uuid4().hex}").status_code == 404

        # The payload was stored once, and dropped when the job ended.
        r = redis.Redis.from_url(REDIS)
        stored = r.hkeys(f"{prefix}job:{job.job_id}")
        assert not any(k.startswith(b"in:") for k in stored) and r.xlen(f"{prefix}stream") == 0
        assert 0 < r.ttl(f"{prefix}job:{job.job_id}") <= 86_400
        r.close()

        api = OvalGraspClient("http://testserver")
        api.http = client
        typed = api.submit_job(FILES["rgb"][1], FILES["depth"][1], json.loads(DATA["intrinsics"]), DATA["task"],
                               options={"top_k": 1}, idempotency_key="frame-2")
        finished = api.wait_job(typed.job_id, timeout=60, poll_s=0.1)
        assert finished.status == "done" and len(finished.result.grasps) == 1


def test_bad_input_is_refused_before_queueing_as_grasp_refuses_it(stages, prefix):
    with TestClient(create_app(stages, _settings(prefix, job_workers=0))) as client:
        cases = {"options.speed": dict(data={**DATA, "options": '{"speed": 3}'}, files=FILES),
                 "rgb": dict(data=DATA, files={"depth": FILES["depth"]}),
                 "intrinsics": dict(data={**DATA, "intrinsics": '{"fx": Infinity}'}, files=FILES),
                 "task": dict(data={**DATA, "task": ""}, files=FILES)}
        for field, kwargs in cases.items():
            job = client.post("/v1/jobs", **kwargs)
            assert job.status_code == 422 and job.json()["detail"][0]["field"] == field, (field, job.text)
            assert job.json() == client.post("/v1/grasp", **kwargs).json(), field
        assert client.post("/v1/jobs", content=b"x", headers={"content-type": "text/plain"}).status_code == 415
        big = client.post("/v1/jobs", content=b"0" * (MAX_PAYLOAD_BYTES + 1),
                          headers={"content-type": "application/json"})
        assert big.status_code == 413 and big.json()["detail"][0]["field"] == "body"
        bad_key = client.post("/v1/jobs", data=DATA, files=FILES, headers={"Idempotency-Key": "x" * 201})
        assert bad_key.status_code == 422 and bad_key.json()["detail"][0]["field"] == "Idempotency-Key"
        assert redis.Redis.from_url(REDIS).xlen(f"{prefix}stream") == 0  # nothing was queued


def test_a_full_backlog_is_429_with_retry_after(stages, prefix):
    with TestClient(create_app(stages, _settings(prefix, job_workers=0, max_backlog=2))) as client:
        accepted = [client.post("/v1/jobs", data=DATA, files=FILES) for _ in range(2)]
        assert [a.status_code for a in accepted] == [202, 202]
        full = client.post("/v1/jobs", data=DATA, files=FILES, headers={"Idempotency-Key": "late"})
        assert full.status_code == 429
        Busy.model_validate(full.json())
        assert int(full.headers["Retry-After"]) == full.json()["retry_after_s"] >= 1
        r = redis.Redis.from_url(REDIS)
        assert r.xlen(f"{prefix}stream") == 2 and not list(r.scan_iter(match=f"{prefix}idem:*"))  # key not spent
        r.close()
        doc = client.get("/openapi.json").json()
        responses = doc["paths"]["/v1/jobs"]["post"]["responses"]
        assert {"202", "409", "413", "415", "422", "429", "503"} <= set(responses)
        assert "Retry-After" in responses["429"]["headers"] and "Location" in responses["202"]["headers"]
        assert {"200", "404", "503"} <= set(doc["paths"]["/v1/jobs/{job_id}"]["get"]["responses"])
        queued = client.get(f"/v1/jobs/{accepted[0].json()['job_id']}").json()
        assert queued["status"] == "queued" and queued["attempts"] == 0 and queued["started"] is None
        jsonschema.Draft202012Validator({**doc["components"]["schemas"]["Job"], "components": doc["components"]}
                                        ).validate(queued)


def _worker_process(prefix: str, url: str = REDIS) -> subprocess.Popen:
    env = {**os.environ, "OVALGRASP_JOBS_REDIS_URL": url, "OVALGRASP_JOBS_PREFIX": prefix,
           "OVALGRASP_JOB_WORKERS": "1", "OVALGRASP_JOB_MIN_IDLE_S": "1"}
    return subprocess.Popen([sys.executable, "-m", "orchestrator.cli", "worker"], env=env, cwd=ROOT,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)


def test_a_worker_killed_mid_job_loses_nothing(stages, prefix):
    """5 jobs; the worker process running the first is SIGKILLed mid-job; two workers in another replica reclaim
    that one (its second delivery) and run the rest. A job takes longer than min_idle there, and one worker waits
    for the other's pipeline slot: only the heartbeat keeps a live worker's job from being reclaimed (attempts 1)."""
    with TestClient(create_app(stages, _settings(prefix, job_workers=0))) as front:
        ids = [front.post("/v1/jobs", data=DATA, files=FILES).json()["job_id"] for _ in range(5)]
        worker = _worker_process(prefix)
        try:
            end = time.monotonic() + 90
            running = None
            while running is None and time.monotonic() < end and worker.poll() is None:
                states = {i: front.get(f"/v1/jobs/{i}").json()["status"] for i in ids}
                running = next((i for i, s in states.items() if s == "running"), None)
                time.sleep(0.02)
            assert running is not None, worker.stderr.read().decode()[-2000:] if worker.poll() else "none started"
            worker.send_signal(signal.SIGKILL)
            killed_at, killed_wall = time.monotonic(), time.time()
            worker.wait(10)
        finally:
            if worker.poll() is None:
                worker.kill()
        assert front.get(f"/v1/jobs/{running}").json()["status"] == "running"  # it died mid-job
        with TestClient(create_app(stages, _settings(prefix, job_workers=2, max_concurrent=1))):
            reclaimed = _wait(front, running, timeout=60)
            reclaimed_s = time.monotonic() - killed_at
            jobs = {i: _wait(front, i, timeout=60) for i in ids}
        assert all(j["status"] == "done" for j in jobs.values()), jobs
        assert reclaimed["attempts"] == 2 and all(j["attempts"] == 1 for i, j in jobs.items() if i != running)
        assert redis.Redis.from_url(REDIS).xlen(f"{prefix}stream") == 0
        restarted_s = datetime.fromisoformat(reclaimed["started"]).timestamp() - killed_wall
        print(f"\nSIGKILL mid-job → reclaimed (attempt 2 started) after {restarted_s:.2f} s, finished after "
              f"{reclaimed_s:.2f} s (min_idle 1 s); {len(jobs)}/5 jobs done, 0 lost")


def test_a_job_whose_workers_keep_dying_fails_after_max_attempts(stages, prefix):
    """Delivered to a consumer that never acks (as a worker killed at once would leave it): with max_attempts 1,
    the reclaiming worker fails it, naming why, instead of running it again."""
    with TestClient(create_app(stages, _settings(prefix, job_workers=0))) as front:
        job_id = front.post("/v1/jobs", data=DATA, files=FILES).json()["job_id"]
        r = redis.Redis.from_url(REDIS)
        r.xgroup_create(f"{prefix}stream", "workers", id="0")
        assert r.xreadgroup("workers", "gone", {f"{prefix}stream": ">"}, count=1)  # delivered, never acked
        r.close()
        with TestClient(create_app(stages, _settings(prefix, job_max_attempts=1))):
            failed = _wait(front, job_id, timeout=30)
    assert failed["status"] == "failed" and failed["attempts"] == 1 and failed["error"]["stage"] == "jobs", failed
    assert failed["error"]["status"] == 503 and "gave up after 1 attempts" in failed["error"]["detail"]


def test_a_stage_down_is_retried_then_the_job_fails_naming_it(prefix, monkeypatch):
    port = _free_port()  # nothing listens there: every stage call is UNAVAILABLE
    for stage in ("DECOMPOSER", "SEGMENTER", "PROPOSER", "SCORER"):  # gRPC stages, made in the app's loop
        monkeypatch.setenv(f"OVALGRASP_{stage}_ADDR", f"127.0.0.1:{port}")
    with TestClient(create_app(None, _settings(prefix, job_max_attempts=2))) as client:
        sync = client.post("/v1/grasp", data=DATA, files=FILES)
        job_id = client.post("/v1/jobs", data=DATA, files=FILES).json()["job_id"]
        failed = _wait(client, job_id, timeout=30)
    assert sync.status_code == 503 and failed["status"] == "failed" and failed["attempts"] == 2, failed
    assert failed["error"]["status"] == 503 and failed["error"]["stage"] in STAGES, failed


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextmanager
def _redis_server(port: int):
    """A redis-server of this test's own (no persistence, as the local one)."""
    proc = subprocess.Popen(["redis-server", "--port", str(port), "--bind", "127.0.0.1", "--save", "",
                             "--appendonly", "no"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    r = redis.Redis(port=port)
    for _ in range(100):
        try:
            r.ping()
            break
        except redis.ConnectionError:
            time.sleep(0.05)
    try:
        yield proc
    finally:
        r.close()
        if proc.poll() is None:
            proc.send_signal(signal.SIGCONT)
            proc.kill()
            proc.wait(10)


def test_redis_down_is_503_for_jobs_only_and_workers_resume(stages, prefix):
    port = _free_port()
    url = f"redis://127.0.0.1:{port}/0"
    with TestClient(create_app(stages, _settings(prefix, url=f"redis://127.0.0.1:{_free_port()}/0"))) as nowhere:
        t0 = time.monotonic()
        down = nowhere.post("/v1/jobs", data=DATA, files=FILES)
        assert down.status_code == 503 and down.json()["stage"] == "jobs" and time.monotonic() - t0 < 2.0, down.text
        assert nowhere.get(f"/v1/jobs/{uuid.uuid4().hex}").json()["stage"] == "jobs"
        assert nowhere.post("/v1/grasp", data=DATA, files=FILES).status_code == 200
    with _redis_server(port) as server, TestClient(create_app(stages, _settings(prefix, url=url, job_workers=0))) \
            as front:
        queued = [front.post("/v1/jobs", data=DATA, files=FILES).json()["job_id"] for _ in range(2)]
        server.send_signal(signal.SIGSTOP)  # frozen: connections hang, as a stalled Redis does
        try:
            t0 = time.monotonic()
            frozen = front.post("/v1/jobs", data=DATA, files=FILES)
            frozen_s = time.monotonic() - t0
            assert frozen.status_code == 503 and frozen.json()["stage"] == "jobs", frozen.text
            assert front.post("/v1/grasp", data=DATA, files=FILES).status_code == 200  # sync path unaffected
            with TestClient(create_app(stages, _settings(prefix, url=url, job_workers=1))) as back:
                time.sleep(2.0)  # its worker meets the frozen Redis, and backs off
                server.send_signal(signal.SIGCONT)
                thawed = time.monotonic()
                done = [_wait(back, i, timeout=60) for i in queued]
                resumed_s = time.monotonic() - thawed
                assert [j["status"] for j in done] == ["done", "done"], done

                # Restarted (its data lost: no persistence): the same worker goes on with new jobs.
                server.kill()
                server.wait(10)
                assert front.post("/v1/jobs", data=DATA, files=FILES).status_code == 503
                with _redis_server(port):
                    new = front.post("/v1/jobs", data=DATA, files=FILES)
                    assert new.status_code == 202, new.text
                    assert _wait(back, new.json()["job_id"], timeout=60)["status"] == "done"
        finally:
            server.send_signal(signal.SIGCONT)
    print(f"\nfrozen Redis: POST /v1/jobs 503 in {frozen_s:.2f} s; 2 queued jobs done {resumed_s:.2f} s after it "
          f"thawed; after a restart a new job ran")


def test_the_client_says_the_queue_is_down(stages, prefix):
    with TestClient(create_app(stages, OrchestratorSettings())) as client:  # no Redis configured
        api = OvalGraspClient("http://testserver")
        api.http = client
        with pytest.raises(StageUnavailableError) as down:
            api.submit_job(FILES["rgb"][1], FILES["depth"][1], json.loads(DATA["intrinsics"]), DATA["task"])
        assert down.value.stage == "jobs" and "OVALGRASP_JOBS_REDIS_URL" in down.value.problem
