"""The decomposition cache against the real Redis server (127.0.0.1:6379), and its outage."""
import socket
import time
import uuid

import pytest
import redis

from llm_decomposer.cache import CachedDecomposer, DecompositionCache, cache_key
from llm_decomposer.core import KnowledgeBaseDecomposer
from llm_decomposer.registry import make_decomposer

REDIS_URL = "redis://127.0.0.1:6379/15"


class CountingDecomposer(KnowledgeBaseDecomposer):
    """The real knowledge-base backend, counting how often it is asked."""
    calls = 0

    def decompose(self, task, image_png=None):
        self.calls += 1
        return super().decompose(task, image_png)


@pytest.fixture()
def cache():
    r = redis.Redis.from_url(REDIS_URL)
    r.ping()  # the CI script starts Redis; fail loudly if it is not there
    c = DecompositionCache(REDIS_URL, ttl_s=120)
    yield c
    for key in r.scan_iter("ovalgrasp:decomposition:*"):
        r.delete(key)


def test_second_request_is_a_cache_hit_with_a_ttl(cache):
    backend = CountingDecomposer()
    d = CachedDecomposer(backend, cache)
    task = f"pour the tea {uuid.uuid4().hex[:6]} from the kettle"
    first, hit1 = d.decompose_with_status(task)
    second, hit2 = d.decompose_with_status(task.upper())  # normalised key
    assert (hit1, hit2) == (False, True) and first == second and backend.calls == 1
    key = cache_key("knowledge-base", backend.model, "-", task)
    assert 0 < cache.client.ttl(key) <= 120


def test_keys_separate_backend_model_prompt_and_hint():
    keys = {cache_key("a", "m", "p1", "t"), cache_key("b", "m", "p1", "t"), cache_key("a", "n", "p1", "t"),
            cache_key("a", "m", "p2", "t"), cache_key("a", "m", "p1", "t", "mug"),
            cache_key("a", "m", "p1", "t", "", "image-digest")}
    assert len(keys) == 6


def test_redis_outage_degrades_to_no_cache():
    with socket.socket() as s:  # a port with nothing listening
        s.bind(("127.0.0.1", 0))
        dead = f"redis://127.0.0.1:{s.getsockname()[1]}/0"
    d = make_decomposer("knowledge-base", redis_url=dead)
    result, hit = d.decompose_with_status("cut the bread with the knife")
    assert result.object == "knife" and not hit
    assert (d.cache.errors, d.cache.skipped) == (1, 1)  # the failed read opens the breaker: the write is skipped


def test_a_down_cache_is_skipped_for_its_cooldown_then_tried_again():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        dead = f"redis://127.0.0.1:{s.getsockname()[1]}/0"
    cache = DecompositionCache(dead, cooldown_s=0.3)
    assert cache.get("k") is None and (cache.errors, cache.skipped) == (1, 0)
    for _ in range(5):  # within the cooldown: no connection attempt, no warning
        assert cache.get("k") is None
    assert (cache.errors, cache.skipped) == (1, 5)
    time.sleep(0.35)
    assert cache.get("k") is None and cache.errors == 2  # tried again after the cooldown


def test_a_frozen_redis_costs_one_timeout_and_one_warning_per_cooldown(caplog):
    """A real redis-server of the test's own, stopped with SIGSTOP: connections open, nothing answers."""
    import signal
    import subprocess
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    proc = subprocess.Popen(["redis-server", "--port", str(port), "--bind", "127.0.0.1", "--save", "",
                             "--appendonly", "no"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        url = f"redis://127.0.0.1:{port}/0"
        deadline = time.monotonic() + 10
        while True:
            try:
                redis.Redis.from_url(url).ping()
                break
            except redis.ConnectionError:
                assert time.monotonic() < deadline, "redis-server did not start"
                time.sleep(0.05)
        d = make_decomposer("knowledge-base", redis_url=url)
        d.cache.cooldown_s = 1.0
        d.decompose_with_status("cut the bread with the knife")  # connected and warm
        proc.send_signal(signal.SIGSTOP)
        caplog.set_level("WARNING", logger="llm_decomposer.cache")
        took = []
        for _ in range(10):
            start = time.perf_counter()
            result, hit = d.decompose_with_status("pour the tea from the kettle")
            took.append(time.perf_counter() - start)
            assert result.object == "kettle" and not hit
        warnings = [r for r in caplog.records if r.name == "llm_decomposer.cache"]
        timeout = d.cache.client.connection_pool.connection_kwargs["socket_timeout"]
        assert took[0] >= timeout  # the one timeout
        # The breaker is open: Redis is not asked (a request that asked it would wait out the timeout, and count an
        # error). Not a speed bound: 50 ms failed under a loaded CI run (65 ms).
        assert max(took[1:]) < timeout, took
        assert len(warnings) == 1 and d.cache.errors == 1
        time.sleep(1.05)
        d.decompose_with_status("pour the tea from the kettle")  # the cooldown is over: tried, and warned, again
        assert d.cache.errors == 2 and len([r for r in caplog.records if r.name == "llm_decomposer.cache"]) == 2
        print(f"\nfrozen Redis: first request {took[0] * 1000:.0f} ms, then max {max(took[1:]) * 1000:.1f} ms")
    finally:
        proc.send_signal(signal.SIGCONT)
        proc.kill()
        proc.wait()
