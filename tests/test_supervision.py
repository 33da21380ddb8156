"""`ovalgrasp up` supervises its processes: a stage killed outright comes back on its port after a backoff, and
requests succeed again without the orchestrator being restarted."""
import json
import os
import time

import httpx
import pytest

from ovalgrasp.launcher import STAGE_NICE, start_cluster, start_stage
from ovalgrasp.sample import sample_form



def _post(url):
    data, files = sample_form()
    return httpx.post(f"{url}/v1/grasp", data=data, files=files, timeout=60)


@pytest.mark.slow
def test_a_killed_stage_is_restarted_on_its_port_and_serves_again():
    cluster = start_cluster()
    try:
        before = cluster.addresses["segmenter"]
        cluster.kill_stage("segmenter")
        down = _post(cluster.url)
        assert down.status_code == 503 and down.json()["stage"] == "segment"
        ready, deadline = False, time.monotonic() + 60
        while time.monotonic() < deadline and not ready:
            cluster.supervise()
            ready = httpx.get(f"{cluster.url}/readyz", timeout=2).status_code == 200
            time.sleep(0.2)
        assert ready and cluster.restarts == {"segmenter": 1} and cluster.addresses["segmenter"] == before
        # the stages, restarted ones too, yield the CPU to the orchestrator's admission control
        ours = os.getpriority(os.PRIO_PROCESS, 0)
        nice = {name: os.getpriority(os.PRIO_PROCESS, p.pid) - ours for name, p in cluster.processes.items()}
        assert nice.pop("orchestrator") == 0 and set(nice.values()) == {STAGE_NICE}
        assert _post(cluster.url).status_code == 200
    finally:
        cluster.stop()


def test_the_health_probe_tells_serving_from_gone():
    from ovalgrasp.health_probe import main
    proc, address = start_stage("scorer.server")
    try:
        assert main([address]) == 0
    finally:
        proc.kill()
        proc.wait()
    assert main([address]) == 1 and main([]) == 2
