"""Backpressure: a bounded number of requests in the pipeline and waiting; one more is refused at once with 429
and Retry-After (nothing started for it); a request's deadline bounds every stage call after it."""
import asyncio
import json
import time
from concurrent.futures import ThreadPoolExecutor

import pytest
from fastapi.testclient import TestClient

from orchestrator.admission import Admission, Overloaded
from orchestrator.app import create_app
from orchestrator.settings import OrchestratorSettings
from orchestrator.stages import GrpcStages, LocalStages, request_deadline
from ovalgrasp.errors import StageUnavailable
from ovalgrasp.client import Busy, BusyError, OvalGraspClient
from ovalgrasp.sample import SAMPLE_DIR as SAMPLE, sample_form



def test_a_full_queue_refuses_at_once_and_a_freed_slot_admits_the_next():
    async def scenario():
        admission = Admission(concurrency=1, max_queue=1)
        release = asyncio.Event()
        order = []

        async def request(name):
            async with admission.turn():
                order.append(name)
                await release.wait()
        first = asyncio.ensure_future(request("first"))
        await asyncio.sleep(0)
        second = asyncio.ensure_future(request("second"))  # waits for the slot
        await asyncio.sleep(0)
        assert (admission.running, admission.waiting) == (1, 1)
        with pytest.raises(Overloaded) as refused:
            async with admission.turn():
                pass
        release.set()
        await asyncio.gather(first, second)
        return order, refused.value, admission
    order, refused, admission = asyncio.run(scenario())
    assert order == ["first", "second"] and refused.retry_after_s >= 1
    assert (admission.running, admission.waiting) == (0, 0)


def test_a_cancelled_waiter_gives_its_place_back():
    async def scenario():
        admission = Admission(concurrency=1, max_queue=1)
        hold = asyncio.Event()

        async def request():
            async with admission.turn():
                await hold.wait()
        running = asyncio.ensure_future(request())
        await asyncio.sleep(0)
        waiter = asyncio.ensure_future(request())
        await asyncio.sleep(0)
        waiter.cancel()  # the client went away while waiting
        await asyncio.gather(waiter, return_exceptions=True)
        assert admission.waiting == 0
        late = asyncio.ensure_future(request())  # its place is free again: admitted, not refused
        await asyncio.sleep(0)
        hold.set()
        await asyncio.gather(running, late)
        return admission
    assert asyncio.run(scenario()).running == 0


def test_over_http_only_200_and_429_and_the_429_says_when_to_retry():
    settings = OrchestratorSettings(max_concurrent=1, max_queue=0)
    data, files = sample_form()
    with TestClient(create_app(LocalStages(), settings)) as client:
        assert client.post("/v1/grasp", data=data, files=files).status_code == 200  # warm
        with ThreadPoolExecutor(4) as pool:
            answers = list(pool.map(lambda _: client.post("/v1/grasp", data=data, files=files), range(4)))
        statuses = sorted(r.status_code for r in answers)
        assert set(statuses) == {200, 429}, statuses
        busy = next(r for r in answers if r.status_code == 429)
        Busy.model_validate(busy.json())
        assert int(busy.headers["Retry-After"]) == busy.json()["retry_after_s"] >= 1
        doc = client.get("/openapi.json").json()
        assert "Retry-After" in doc["paths"]["/v1/grasp"]["post"]["responses"]["429"]["headers"]
        api = OvalGraspClient("http://testserver")
        api.http = client
        with ThreadPoolExecutor(3) as pool:
            outcomes = list(pool.map(lambda _: _try(api, data), range(3)))
        assert any(isinstance(o, BusyError) and o.retry_after_s >= 1 for o in outcomes), outcomes


def _try(api, data):
    try:
        return api.grasp(rgb=(SAMPLE / "rgb.png").read_bytes(), depth=(SAMPLE / "depth.png").read_bytes(),
                         intrinsics=json.loads(data["intrinsics"]), task=data["task"],
                         T_world_cam=json.loads(data["T_world_cam"]))
    except BusyError as exc:
        return exc


def test_a_passed_deadline_stops_before_the_next_stage_call():
    async def scenario():
        stages = GrpcStages("127.0.0.1:1", "127.0.0.1:1", "127.0.0.1:1", "127.0.0.1:1")
        try:
            request_deadline.set(time.monotonic() - 0.01)
            started = time.monotonic()
            with pytest.raises(StageUnavailable) as exc:
                await stages.decompose("r", "pour the tea")
            return exc.value, time.monotonic() - started
        finally:
            await stages.close()
    exc, _ = asyncio.run(scenario())
    assert exc.stage == "decompose" and "deadline" in str(exc)
