"""Decompositions cached in Redis. A cache outage degrades to no cache, never to a failed request: after a failure
the cache is skipped for `cooldown_s` (a circuit breaker), so a frozen or down Redis costs one timeout and one
warning per cooldown instead of one each per request."""
from __future__ import annotations

import hashlib
import json
import logging
import time

from ovalgrasp.contracts import warm
from ovalgrasp.knowledge import normalise
from ovalgrasp.types import Decomposition

log = logging.getLogger(__name__)
PREFIX = "ovalgrasp:decomposition:v1:"


def cache_key(backend: str, model: str, prompt_version: str, task: str, object_hint: str = "",
              image_digest: str = "") -> str:
    payload = json.dumps([backend, model, prompt_version, normalise(task), normalise(object_hint), image_digest])
    return PREFIX + hashlib.sha256(payload.encode()).hexdigest()


class DecompositionCache:
    def __init__(self, url: str, ttl_s: int = 86_400, timeout_s: float = 0.2, cooldown_s: float = 30.0):
        import redis
        self.ttl_s = ttl_s
        self.client = redis.Redis.from_url(url, socket_timeout=timeout_s, socket_connect_timeout=timeout_s)
        self.cooldown_s = cooldown_s
        self.errors = 0  # failed calls to Redis
        self.skipped = 0  # calls not made while the breaker was open
        self._open_until = 0.0

    def _available(self) -> bool:
        if time.monotonic() < self._open_until:
            self.skipped += 1
            return False
        return True

    def _failed(self, exc: Exception, what: str) -> None:
        self.errors += 1
        self._open_until = time.monotonic() + self.cooldown_s
        log.warning("decomposition cache unavailable (%s), skipped for %.0f s: %s", what, self.cooldown_s, exc)

    def get(self, key: str) -> Decomposition | None:
        import redis
        if not self._available():
            return None
        try:
            raw = self.client.get(key)
        except redis.RedisError as exc:
            self._failed(exc, "read")
            return None
        if raw is None:
            return None
        try:
            return Decomposition.from_dict(json.loads(raw))
        except (ValueError, KeyError, TypeError):
            log.warning("ignoring a malformed cache entry %s", key)
            return None

    def put(self, key: str, value: Decomposition) -> None:
        import redis
        if not self._available():
            return
        try:
            self.client.set(key, json.dumps(value.as_dict()), ex=self.ttl_s)
        except redis.RedisError as exc:
            self._failed(exc, "write")


class CachedDecomposer:
    """Any decomposer behind the cache."""

    def __init__(self, backend, cache: DecompositionCache):
        self.backend = backend
        self.cache = cache
        self.name = backend.name
        self.model = backend.model
        self.prompt_version = getattr(backend, "prompt_version", "-")

    def warm(self) -> None:
        warm(self.backend)

    def decompose(self, task: str, image_png: bytes | None = None) -> Decomposition:
        return self.decompose_with_status(task, image_png)[0]

    def decompose_with_status(self, task: str, image_png: bytes | None = None,
                              object_hint: str = "") -> tuple[Decomposition, bool]:
        # The knowledge base ignores images; for a vision LLM the answer depends on the scene.
        seen = hashlib.sha256(image_png).hexdigest() if image_png and self.prompt_version != "-" else ""
        key = cache_key(self.name, self.model, self.prompt_version, task, object_hint, seen)
        cached = self.cache.get(key)
        if cached is not None:
            return cached, True
        result = self.backend.decompose(task, image_png)
        self.cache.put(key, result)
        return result, False
