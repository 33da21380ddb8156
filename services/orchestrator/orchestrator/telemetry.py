"""What the orchestrator exports about itself beyond the request counter: end-to-end latency, admission counts,
the job backlog and stage health (Prometheus gauges, so that Grafana and the dashboard read the same numbers),
a bounded ring of the requests answered here, and the `Monitor` that samples health and backlog on a timer and
keeps snapshots of the cumulative metrics, from which the dashboard takes rates and quantiles over a window.
"""
from __future__ import annotations

import asyncio
import logging
import math
import socket
import time
from collections import deque
from dataclasses import dataclass, field

import grpc
from grpc_health.v1 import health_pb2, health_pb2_grpc
from prometheus_client import REGISTRY, Gauge, Histogram

from ovalgrasp.service import STAGE_ERRORS, STAGE_SECONDS

from .jobs import JobsUnavailable
from .stages import CHANNEL_OPTIONS, STAGES

log = logging.getLogger("ovalgrasp.orchestrator")

REQUEST_SECONDS = Histogram("ovalgrasp_request_duration_seconds", "Pipeline time of a request answered 200",
                            buckets=(0.1, 0.25, 0.5, 1, 2, 5, 10, 20, 30, 60))
ADMISSION = Gauge("ovalgrasp_admission_requests", "Requests holding a pipeline slot (running) or waiting for one",
                  ["state"])
ADMISSION_LIMIT = Gauge("ovalgrasp_admission_limit", "Pipeline slots (running) and queue places (waiting)",
                        ["state"])
JOBS_BACKLOG = Gauge("ovalgrasp_jobs_backlog", "Unfinished jobs (queued + running); NaN while Redis is unreachable")
JOBS_BACKLOG_LIMIT = Gauge("ovalgrasp_jobs_backlog_limit", "Unfinished jobs accepted before POST /v1/jobs is 429")
STAGE_UP = Gauge("ovalgrasp_stage_up", "1 when the stage (one replica at least) answers SERVING on grpc.health.v1",
                 ["stage"])
STAGE_REPLICAS = Gauge("ovalgrasp_stage_replicas", "Replicas a stage's address names (gRPC), by health",
                       ["stage", "state"])
# The series the dashboard differences over its window: the same ones Grafana's panels read.
WINDOWED = ("ovalgrasp_requests_total", "ovalgrasp_stage_duration_seconds_bucket",
            "ovalgrasp_stage_duration_seconds_sum", "ovalgrasp_request_duration_seconds_bucket",
            "ovalgrasp_request_duration_seconds_sum", "ovalgrasp_stage_errors_total")
RECENT = 24  # requests kept for the gallery; fewer than app.KEEP_RESULTS, so their overlays are still served


def observe(outcome, task) -> object:
    """Record one answered request (an app.Outcome: 200 with a result, or a 4xx/503 body) in the metrics and the
    ring of recent requests; returns `outcome`. `task` is the task field as sent (any type: it may be bad input)."""
    result = outcome.result
    if result is not None:
        for stage in STAGES:
            if stage in result.timings:
                STAGE_SECONDS.labels(stage).observe(result.timings[stage])
        REQUEST_SECONDS.observe(result.timings["total"])
    elif outcome.status == 503:  # a stage down or past its deadline, as the caller saw it
        STAGE_ERRORS.labels(outcome.body["stage"], "UNAVAILABLE").inc()
    recent.append(_entry(outcome, task))
    return outcome


def _entry(outcome, task) -> dict:
    """A gallery entry (dashboard.RecentRequest): plain values only, nothing that holds an image."""
    entry = {"at": time.time(), "status": outcome.status,
             "task": task[:200] if isinstance(task, str) else None}
    r = outcome.result
    if r is None:
        detail = outcome.body.get("detail")
        problem = detail[0] if isinstance(detail, list) and detail else {}
        entry.update(field=problem.get("field") or outcome.body.get("stage"), detail=problem.get("msg") or detail)
        return entry
    body = outcome.body
    chosen = body["selected_grasp"]
    entry.update(request_id=r.request_id, task=r.task, decomposition=body["decomposition"],
                 selected_part=selected_part(r), no_grasp_reason=body["no_grasp_reason"],
                 candidates=body["candidates"], total_s=round(r.timings["total"], 4),
                 scores=None if chosen is None else {k: chosen[k] for k in ("total_score", "contact_score",
                                                                               "z_axis_score")})
    return entry


def selected_part(r) -> str | None:
    """The name of the mask the selected grasp's contact falls on in the image: a desirable or undesirable part's,
    else the object's (its body); None when no grasp is selected or the contact is on no mask."""
    if r.selected is None:
        return None
    uv, ok = r.frame.intrinsics.project(r.grasps.contacts[r.selected])
    if not ok[0]:
        return None
    u, v = uv[0]
    for p in [*r.segmentation.parts, r.segmentation.object]:
        if p.found and p.mask[v, u]:
            return p.name
    return None


recent: deque[dict] = deque(maxlen=RECENT)  # this process's, as its Prometheus registry is


@dataclass
class Snapshot:
    """The cumulative values of the WINDOWED series at time `t` (time.monotonic())."""
    t: float
    values: dict[tuple, float] = field(default_factory=dict)  # (sample name, sorted label items) → value

    @staticmethod
    def take() -> Snapshot:
        values = {}
        for metric in REGISTRY.restricted_registry(WINDOWED).collect():
            for s in metric.samples:
                values[(s.name, tuple(sorted(s.labels.items())))] = s.value
        return Snapshot(time.monotonic(), values)

    def minus(self, earlier: Snapshot) -> dict[tuple, float]:
        """What each series added since `earlier` (a series new since then started at 0)."""
        return {k: v - earlier.values.get(k, 0.0) for k, v in self.values.items()}


def replica_addresses(setting: str) -> list[str]:
    """The replicas a stage's address setting names (stages.stage_target): each entry of a list, else every address
    its host resolves to (a headless Service, a compose service with replicas). [] when the name does not resolve."""
    entries = [a.strip() for a in setting.split(",")]
    if len(entries) > 1:
        return entries
    host, _, port = entries[0].rpartition(":")
    try:
        infos = socket.getaddrinfo(host.strip("[]"), int(port), type=socket.SOCK_STREAM)
    except socket.gaierror:
        return []
    return sorted({f"[{info[4][0]}]:{port}" if info[0] == socket.AF_INET6 else f"{info[4][0]}:{port}"
                   for info in infos})


def _certified_host(setting: str) -> str:
    """The name a stage's TLS certificate is checked against: the host of its setting (a list: of its first entry),
    as the stages' own channel checks it."""
    return setting.split(",")[0].strip().rpartition(":")[0].strip("[]")


class ReplicaProbe:
    """grpc.health.v1 on every replica of every stage, each over a channel of its own: the stages' channels balance
    over the replicas, so their health says only that one answered."""

    def __init__(self, addresses: dict[str, str], tls=None):
        self.addresses, self.tls = addresses, tls  # stage → address setting; ovalgrasp.tls.TlsSettings
        self.channels: dict[str, grpc.aio.Channel] = {}

    def _channel(self, address: str, host: str) -> grpc.aio.Channel:
        # The stages' channel options: their reconnect backoff, so a restarted replica shows up here as fast.
        if address not in self.channels:
            credentials = self.tls.channel_credentials() if self.tls is not None else None
            if credentials is None:
                self.channels[address] = grpc.aio.insecure_channel(address, options=CHANNEL_OPTIONS)
            else:  # the certificate names the host of the setting, not the address it resolved to
                override = self.tls.channel_options() or [("grpc.ssl_target_name_override", host)]
                self.channels[address] = grpc.aio.secure_channel(address, credentials,
                                                                 options=[*CHANNEL_OPTIONS, *override])
        return self.channels[address]

    async def probe(self) -> dict[str, dict[str, bool]]:
        """stage → {replica address → SERVING}."""
        async def one(address: str, host: str) -> bool:
            try:
                r = await health_pb2_grpc.HealthStub(self._channel(address, host)).Check(
                    health_pb2.HealthCheckRequest(), timeout=1.0)
                return r.status == health_pb2.HealthCheckResponse.SERVING
            except grpc.aio.AioRpcError:
                return False
        resolved = await asyncio.gather(*(asyncio.to_thread(replica_addresses, a) for a in self.addresses.values()))
        calls = [(stage, replica, _certified_host(setting))
                 for (stage, setting), replicas in zip(self.addresses.items(), resolved) for replica in replicas]
        up = await asyncio.gather(*(one(replica, host) for _, replica, host in calls))
        out = {stage: {} for stage in self.addresses}
        for (stage, replica, _), serving in zip(calls, up):
            out[stage][replica] = serving
        for gone in set(self.channels) - {replica for _, replica, _ in calls}:  # scaled down, or moved
            await self.channels.pop(gone).close()
        return out

    async def close(self) -> None:
        for ch in self.channels.values():
            await ch.close()


class Monitor:
    """Samples stage and replica health and the job backlog every `period_s` (into the gauges) and keeps a snapshot
    of the cumulative series each time, so that a summary can difference the last `window_s`."""

    def __init__(self, admission, jobs, tls=None, window_s: float = 60.0, period_s: float = 2.0):
        self.admission, self.jobs, self.tls, self.window_s, self.period_s = admission, jobs, tls, window_s, period_s
        self.stages = None
        self.probe: ReplicaProbe | None = None  # over gRPC only
        self.health: dict[str, bool] | None = None  # None until the first probe has answered
        self.replicas: dict[str, dict[str, bool]] = {}  # stage → {address → SERVING}; empty in-process
        self.history: deque[Snapshot] = deque(maxlen=int(window_s / period_s) + 3)
        self.started = time.time()
        self._task: asyncio.Task | None = None
        # Read when scraped: the live counts of this app's admission control.
        for state in ("running", "waiting"):
            ADMISSION.labels(state).set_function(lambda s=state: getattr(admission, s))
        ADMISSION_LIMIT.labels("running").set(admission.concurrency)
        ADMISSION_LIMIT.labels("waiting").set(admission.max_queue)
        if jobs is not None:
            JOBS_BACKLOG_LIMIT.set(jobs.max_backlog)

    def start(self, stages) -> None:
        self.stages = stages
        addresses = getattr(stages, "addresses", None)  # GrpcStages: stage → address setting
        self.probe = ReplicaProbe(addresses, self.tls) if addresses else None
        self.history.append(Snapshot.take())
        self._task = asyncio.ensure_future(self._run())

    async def stop(self) -> None:
        if self._task is not None:
            self._task.cancel()
            await asyncio.gather(self._task, return_exceptions=True)
        if self.probe is not None:
            await self.probe.close()

    async def _run(self) -> None:
        while True:
            try:
                await self.sample()
            except Exception:  # a bug here must not stop the sampling (nor the app): logged, tried again
                log.exception("dashboard monitor: sampling failed")
            await asyncio.sleep(self.period_s)

    async def sample(self) -> None:
        try:
            # Each probe has its own 1 s timeout; this bounds the rest (a name that takes long to resolve).
            if self.probe is not None:
                self.replicas = await asyncio.wait_for(self.probe.probe(), timeout=max(self.period_s, 3.0))
                health = {s: any(r.values()) for s, r in self.replicas.items()}
            else:
                health = await asyncio.wait_for(self.stages.health(), timeout=max(self.period_s, 3.0))
        except asyncio.TimeoutError:
            health = {s: False for s in STAGES}
        self.health = health
        for stage, up in health.items():
            STAGE_UP.labels(stage).set(1 if up else 0)
        for stage, replicas in self.replicas.items():
            STAGE_REPLICAS.labels(stage, "serving").set(sum(replicas.values()))
            STAGE_REPLICAS.labels(stage, "not_serving").set(len(replicas) - sum(replicas.values()))
        if self.jobs is not None:
            backlog = await self.backlog()
            JOBS_BACKLOG.set(math.nan if backlog is None else backlog)
        self.history.append(Snapshot.take())

    async def backlog(self) -> int | None:
        """Unfinished jobs now, None when jobs are off or Redis cannot be reached."""
        if self.jobs is None:
            return None
        try:
            return await self.jobs.backlog()
        except JobsUnavailable:
            return None

    def since_window(self) -> tuple[Snapshot, Snapshot]:
        """(the snapshot at least `window_s` old, else the oldest; one taken now)."""
        now = Snapshot.take()
        base = self.history[0] if self.history else now
        for s in self.history:
            if now.t - s.t < self.window_s:
                break
            base = s
        return base, now
