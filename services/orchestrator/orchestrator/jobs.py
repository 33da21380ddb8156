"""Async jobs: POST /v1/jobs queues a checked request on a Redis Stream; workers in a consumer group run it.

Keys (all under `jobs_prefix`):
- `job:<id>`: one hash per job: status, times, attempts, the payload (`in:<field>`, stored once; dropped when the
  job ends), then the result or the error. TTL `job_ttl_s`.
- `stream`: one entry per unfinished job, carrying only the job id; consumer group `workers`. An entry is acked
  and deleted when its job ends, so the stream's length is the backlog (queued + running).
- `idem:<key>`: Idempotency-Key → job id, TTL `job_ttl_s`.
- `artifacts:<request id>`: heatmap.png and overlay.png of a finished job's request, TTL `job_ttl_s`.

Delivery is at least once. A worker heartbeats the entry it runs (XCLAIM JUSTID, which resets its idle time
without counting a delivery); an entry idle for `job_min_idle_s` belongs to a worker that died or lost Redis, and
any worker takes it over with XAUTOCLAIM (a new delivery: attempts + 1). A stage unavailable, or a bug, leaves
the entry pending, so it is retried after `job_min_idle_s`; after `job_max_attempts` deliveries the job is failed
with the last reason. Bad input found by a worker fails the job at once (the same 4xx body /v1/grasp gives).
"""
from __future__ import annotations

import asyncio
import hashlib
import json
import logging
import os
import socket
import time
import uuid
from datetime import datetime, timezone

import redis
import redis.asyncio as aioredis
from redis.asyncio.retry import Retry
from redis.backoff import ExponentialBackoff

from .admission import Overloaded

log = logging.getLogger("ovalgrasp.jobs")
GROUP = "workers"
BINARY_FIELDS = ("rgb", "depth", "target_mask")
FINAL = (b"done", b"failed")
META = ("status", "created", "started", "finished", "attempts", "result", "error")


class JobsUnavailable(Exception):
    """Redis cannot be reached (or no job queue is configured): a 503 on stage `jobs`."""


class BacklogFull(Exception):
    def __init__(self, backlog: int, limit: int):
        super().__init__(f"busy: {backlog} jobs unfinished, the backlog limit is {limit}; nothing was queued")
        self.backlog = backlog


class IdempotencyConflict(Exception):
    """The key already names a job with another body."""


def payload(fields: dict) -> dict[str, bytes]:
    """The request's fields as they are stored: images as bytes, the rest as text (a JSON value as JSON text,
    which the parsing reads back the same). A null is left out: the parsing reads null and absent alike."""
    out = {}
    for name, value in fields.items():
        if value is None:
            continue
        if name in BINARY_FIELDS:
            out[f"in:{name}"] = bytes(value)
        else:
            text = value if isinstance(value, str) else json.dumps(value)
            out[f"in:{name}"] = text.encode("utf-8", "surrogatepass")
    return out


def fields_of(job: dict[bytes, bytes]) -> dict:
    """The inverse of payload()."""
    out = {}
    for key, value in job.items():
        if key.startswith(b"in:"):
            name = key[3:].decode()
            out[name] = value if name in BINARY_FIELDS else value.decode("utf-8", "surrogatepass")
    return out


def _fingerprint(stored: dict[str, bytes]) -> str:
    h = hashlib.sha256()
    for key in sorted(stored):
        h.update(f"{key}:{len(stored[key])}:".encode())
        h.update(stored[key])
    return h.hexdigest()


def _iso(t: bytes | None) -> str | None:
    return datetime.fromtimestamp(float(t), timezone.utc).isoformat(timespec="microseconds") if t else None


class JobStore:
    def __init__(self, url: str, prefix: str, ttl_s: int, max_backlog: int, timeout_s: float, block_s: float = 1.0):
        self.prefix, self.ttl_s, self.max_backlog, self.block_s = prefix, ttl_s, max_backlog, block_s
        self.stream = prefix + "stream"
        # One retry covers a connection gone stale (a restarted Redis); more would multiply a frozen Redis' cost.
        retry = Retry(ExponentialBackoff(cap=0.1, base=0.01), 1)
        self.redis = aioredis.Redis.from_url(url, socket_timeout=timeout_s, socket_connect_timeout=timeout_s,
                                             retry=retry)
        # Workers block in XREADGROUP for block_s: their socket timeout must outlast it.
        self.worker_redis = aioredis.Redis.from_url(url, socket_timeout=timeout_s + block_s,
                                                    socket_connect_timeout=timeout_s, retry=retry)

    @classmethod
    def from_settings(cls, s) -> JobStore:
        return cls(s.jobs_redis_url, s.jobs_prefix, s.job_ttl_s, s.max_backlog, s.jobs_redis_timeout_s)

    def job_key(self, job_id: str) -> str:
        return f"{self.prefix}job:{job_id}"

    def artifacts_key(self, request_id: str) -> str:
        return f"{self.prefix}artifacts:{request_id}"

    async def close(self) -> None:
        await self.redis.aclose()
        await self.worker_redis.aclose()

    async def submit(self, fields: dict, idempotency_key: str | None) -> tuple[dict, bool]:
        """Queue a checked request → (the job as GET answers it, whether an Idempotency-Key replayed it)."""
        stored = payload(fields)
        fingerprint = _fingerprint(stored)
        try:
            job_id = uuid.uuid4().hex
            if idempotency_key is not None:
                idem = f"{self.prefix}idem:{hashlib.sha256(idempotency_key.encode()).hexdigest()}"
                if not await self.redis.set(idem, job_id, nx=True, ex=self.ttl_s):
                    return await self._replay(idem, fingerprint), True
            backlog = await self.redis.xlen(self.stream)
            if backlog >= self.max_backlog:
                if idempotency_key is not None:
                    await self.redis.delete(idem)  # nothing was queued under it
                raise BacklogFull(backlog, self.max_backlog)
            now = str(time.time())
            async with self.redis.pipeline(transaction=True) as pipe:  # the job and its entry, or neither
                pipe.hset(self.job_key(job_id), mapping={"status": "queued", "created": now, "attempts": 0,
                                                         "fingerprint": fingerprint, **stored})
                pipe.expire(self.job_key(job_id), self.ttl_s)
                pipe.xadd(self.stream, {"job": job_id})
                await pipe.execute()
            return await self.get(job_id), False
        except redis.RedisError as exc:
            raise JobsUnavailable(f"the job queue (Redis) is unavailable: {type(exc).__name__}") from None

    async def _replay(self, idem: str, fingerprint: str) -> dict:
        job_id = (await self.redis.get(idem) or b"").decode()
        known = await self.redis.hget(self.job_key(job_id), "fingerprint")
        if known is None:  # its job expired first, or its submission is still being written: rare
            raise IdempotencyConflict("the key's job is gone or not yet written; retry or use a new key")
        if known.decode() != fingerprint:
            raise IdempotencyConflict(f"already names job {job_id}, submitted with another body")
        return await self.get(job_id)

    async def get(self, job_id: str) -> dict | None:
        try:
            values = await self.redis.hmget(self.job_key(job_id), META)
        except redis.RedisError as exc:
            raise JobsUnavailable(f"the job queue (Redis) is unavailable: {type(exc).__name__}") from None
        v = dict(zip(META, values))
        if v["status"] is None:
            return None
        return {"job_id": job_id, "status": v["status"].decode(), "attempts": int(v["attempts"] or 0),
                "created": _iso(v["created"]), "started": _iso(v["started"]), "finished": _iso(v["finished"]),
                "result": json.loads(v["result"]) if v["result"] else None,
                "error": json.loads(v["error"]) if v["error"] else None}

    async def backlog(self) -> int:
        """Unfinished jobs (queued + running): the stream's length, since an entry is deleted when its job ends."""
        try:
            return await self.redis.xlen(self.stream)
        except redis.RedisError as exc:
            raise JobsUnavailable(f"the job queue (Redis) is unavailable: {type(exc).__name__}") from None

    async def artifact(self, request_id: str, name: str) -> bytes | None:
        try:
            return await self.redis.hget(self.artifacts_key(request_id), name)
        except redis.RedisError as exc:
            raise JobsUnavailable(f"the job store (Redis) is unavailable: {type(exc).__name__}") from None


class Worker:
    """Runs jobs one at a time: reclaimed ones first, then new ones. `run(fields)` is the same path as POST
    /v1/grasp (app.answer); each job takes a turn of `admission` as a synchronous request does."""

    def __init__(self, store: JobStore, run, admission, consumer: str, min_idle_s: float, max_attempts: int,
                 request_deadline_s: float):
        self.store, self.run, self.admission, self.consumer = store, run, admission, consumer
        self.min_idle_ms = int(min_idle_s * 1000)
        self.max_attempts, self.request_deadline_s = max_attempts, request_deadline_s
        self.r = store.worker_redis
        self.finished = 0
        self._warned = 0.0

    async def serve(self) -> None:
        """Forever (until cancelled); Redis outages are waited out with backoff, then work resumes."""
        backoff = 0.1
        while True:
            try:
                await self._ensure_group()
                while True:
                    entry = await self._next()
                    backoff = 0.1
                    if entry is not None:
                        await self._handle(*entry)
            except redis.RedisError as exc:  # down, frozen, restarted (NOGROUP: its data is gone)
                if time.monotonic() - self._warned > 30:  # one warning per outage, not one per retry
                    self._warned = time.monotonic()
                    log.warning("worker %s: job queue unavailable, retrying with backoff: %s", self.consumer, exc)
                await asyncio.sleep(backoff)
                backoff = min(2 * backoff, 5.0)

    async def _ensure_group(self) -> None:
        try:
            await self.r.xgroup_create(self.store.stream, GROUP, id="0", mkstream=True)
        except redis.ResponseError as exc:
            if "BUSYGROUP" not in str(exc):
                raise

    async def _next(self):
        _, claimed, _ = await self.r.xautoclaim(self.store.stream, GROUP, self.consumer, self.min_idle_ms,
                                                start_id="0-0", count=1)
        if claimed:
            return claimed[0]
        new = await self.r.xreadgroup(GROUP, self.consumer, {self.store.stream: ">"}, count=1,
                                      block=int(self.store.block_s * 1000))
        return new[0][1][0] if new and new[0][1] else None

    async def _handle(self, entry_id: bytes, entry: dict) -> None:
        job_id = entry[b"job"].decode()
        key = self.store.job_key(job_id)
        job = await self.r.hgetall(key)
        pending = await self.r.xpending_range(self.store.stream, GROUP, min=entry_id, max=entry_id, count=1)
        attempts = pending[0]["times_delivered"] if pending else 1
        if job.get(b"status") in FINAL or not job:  # ended by an attempt that died before its ack, or expired
            await self._end(entry_id, key, job, {})
            return
        if attempts > self.max_attempts:
            why = job.get(b"last_error", b"the worker running it stopped (killed, or lost Redis)").decode()
            await self._end(entry_id, key, job, {"status": "failed", "attempts": attempts - 1, "error": json.dumps({
                "status": 503, "detail": f"gave up after {self.max_attempts} attempts: {why}", "stage": "jobs"})})
            return
        await self.r.hset(key, mapping={"status": "running", "started": str(time.time()), "attempts": attempts})
        log.info("job %s: attempt %d by %s", job_id, attempts, self.consumer)
        heartbeat = asyncio.ensure_future(self._heartbeat(entry_id))
        try:
            outcome = await self._run(fields_of(job))
            if outcome.status == 200:
                artifacts = await asyncio.to_thread(outcome.artifacts)
                await self._end(entry_id, key, job, {"status": "done", "result": json.dumps(outcome.body)},
                                (outcome.result.request_id, artifacts))
            elif outcome.status == 503 and attempts < self.max_attempts:  # a stage down: retried after min_idle
                await self.r.hset(key, mapping={"status": "queued", "last_error": outcome.body["detail"]})
            else:  # bad input found now, or a stage still down at the last attempt
                await self._end(entry_id, key, job, {"status": "failed",
                                                     "error": json.dumps({"status": outcome.status, **outcome.body})})
        except redis.RedisError:
            raise  # the entry stays pending: reclaimed later, here or elsewhere
        except Exception as exc:  # a bug: logged with its traceback, retried, failed after max_attempts
            log.exception("job %s: attempt %d failed", job_id, attempts)
            await self.r.hset(key, "last_error", f"internal error ({type(exc).__name__})")
        finally:
            heartbeat.cancel()

    async def _run(self, fields: dict):
        from .stages import request_deadline
        request_deadline.set(time.monotonic() + self.request_deadline_s)  # the wait for a turn counts, as in sync
        while True:
            try:
                async with self.admission.turn():
                    return await self.run(fields)
            except Overloaded as exc:  # the synchronous queue is full: let it drain, keep the job
                await asyncio.sleep(min(exc.retry_after_s, 1.0))

    async def _heartbeat(self, entry_id: bytes) -> None:
        """Keep the entry ours while it runs: reset its idle time without counting a delivery."""
        while True:
            await asyncio.sleep(self.min_idle_ms / 3000)
            try:
                await self.r.xclaim(self.store.stream, GROUP, self.consumer, 0, [entry_id], justid=True)
            except redis.RedisError:
                pass  # Redis away: the run loop finds out when the job ends

    async def _end(self, entry_id: bytes, key: str, job: dict, fields: dict, artifacts=None) -> None:
        """Record how the job ended, drop its payload, keep the artifacts, ack and delete its entry: one
        transaction, so a job is never both finished and still queued."""
        async with self.r.pipeline(transaction=True) as pipe:
            if fields:
                pipe.hset(key, mapping={**fields, "finished": str(time.time())})
                inputs = [k for k in job if k.startswith(b"in:")]
                if inputs:
                    pipe.hdel(key, *inputs)
                pipe.expire(key, self.store.ttl_s)
            if artifacts is not None:
                request_id, pngs = artifacts
                pipe.hset(self.store.artifacts_key(request_id), mapping=pngs)
                pipe.expire(self.store.artifacts_key(request_id), self.store.ttl_s)
            pipe.xack(self.store.stream, GROUP, entry_id)
            pipe.xdel(self.store.stream, entry_id)
            await pipe.execute()
        self.finished += 1
        if fields:
            log.info("job %s: %s", key.rsplit(":", 1)[1], fields["status"])


def start_workers(store: JobStore, run, admission, settings) -> list[asyncio.Task]:
    """`settings.job_workers` workers as tasks of the running loop, each its own consumer."""
    base = f"{socket.gethostname()}-{os.getpid()}-{uuid.uuid4().hex[:6]}"
    return [asyncio.ensure_future(Worker(store, run, admission, f"{base}-{n}", settings.job_min_idle_s,
                                         settings.job_max_attempts, settings.request_deadline_s).serve())
            for n in range(settings.job_workers)]


async def stop_workers(tasks: list[asyncio.Task]) -> None:
    """Cancel: a job cut short stays pending and is reclaimed by a worker that goes on."""
    for t in tasks:
        t.cancel()
    await asyncio.gather(*tasks, return_exceptions=True)


async def serve_workers() -> None:
    """A worker process (`ovalgrasp worker`): OVALGRASP_JOB_WORKERS workers, no HTTP; the stages as the
    orchestrator's settings say (in-process by default)."""
    import signal
    from functools import partial

    from ovalgrasp.errors import InvalidInput

    from .admission import Admission
    from .app import _stages_from_env, answer
    from .settings import OrchestratorSettings
    settings = OrchestratorSettings()
    if not settings.jobs_redis_url:
        raise InvalidInput("OVALGRASP_JOBS_REDIS_URL", "is required: a worker needs the job queue's Redis")
    store = JobStore.from_settings(settings)
    stages = _stages_from_env()
    tasks = start_workers(store, partial(answer, stages), Admission(settings.concurrency, settings.queue),
                          settings)
    stop = asyncio.Event()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGTERM, signal.SIGINT):
        loop.add_signal_handler(sig, stop.set)
    log.info("%d job workers on %s", len(tasks), settings.jobs_prefix)
    await stop.wait()
    await stop_workers(tasks)
    await store.close()
    await stages.close()
