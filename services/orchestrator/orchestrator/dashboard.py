"""The operators' dashboard: GET /dashboard (static/dashboard.html; static/dashboard.js polls the summary) and
GET /v1/dashboard/summary, typed by `DashboardSummary`.

The summary is this process's state only: its Prometheus series (telemetry.WINDOWED) differenced over the
monitor's window, its admission counts, the job backlog in Redis (shared by every replica), stage health as
last probed, and its ring of recent requests. Rates and quantiles are computed the way PromQL's rate() and
histogram_quantile() compute them, so the page and the Grafana panels agree.
"""
from __future__ import annotations

import math
import time
from datetime import datetime, timezone
from importlib import resources
from typing import Literal

from fastapi import APIRouter, FastAPI, Request
from fastapi.responses import HTMLResponse
from fastapi.staticfiles import StaticFiles
from pydantic import BaseModel, Field

from ovalgrasp.client import DecompositionOut, NoGraspReason

from . import telemetry
from .stages import STAGES

STATIC = resources.files("orchestrator") / "static"  # packaged with the orchestrator (pyproject package-data)
PAGE, STATIC_PREFIX = "/dashboard", "/dashboard/static"
Seconds = float | None


class Replica(BaseModel):
    address: str = Field(description="host:port of one replica, as the stage's address resolved")
    healthy: bool = Field(description="SERVING at the last probe")


class StageStats(BaseModel):
    stage: Literal["decompose", "segment", "propose", "score"]
    healthy: bool | None = Field(description="SERVING at the last probe (grpc.health.v1), one replica at least; null "
                                             "before the first")
    replicas: list[Replica] = Field(description="every replica, probed one by one; empty when the stage runs "
                                                "in-process")
    calls: int = Field(ge=0, description="calls completed in the window (requests answered 200)")
    calls_per_s: float = Field(ge=0)
    p50_s: Seconds = Field(description="in the window, from the histogram buckets; null without calls")
    p95_s: Seconds
    mean_s: Seconds
    errors: int = Field(ge=0, description="calls that found the stage unavailable or past its deadline, in the window")
    calls_total: int = Field(ge=0, description="since the process started")
    errors_total: int = Field(ge=0)


class RequestStats(BaseModel):
    total: int = Field(ge=0, description="HTTP answers to grasp requests since the process started, any status "
                                         "(ovalgrasp_requests_total)")
    by_status: dict[str, int] = Field(description="status → HTTP answers since the process started")
    window_by_status: dict[str, int] = Field(description="status → HTTP answers in the window")
    per_s: float = Field(ge=0, description="HTTP answers per second in the window, any status")
    grasps: int = Field(ge=0, description="requests the pipeline answered 200 in the window, synchronous and jobs")
    grasps_total: int = Field(ge=0)
    grasps_per_s: float = Field(ge=0, description="the throughput: pipeline answers (200) per second in the window")
    p50_s: Seconds = Field(description="pipeline time of those answers")
    p95_s: Seconds


class QueueStats(BaseModel):
    running: int = Field(ge=0, description="requests holding a pipeline slot (synchronous and jobs)")
    max_running: int = Field(ge=1)
    waiting: int = Field(ge=0, description="the admission queue: requests waiting for a slot")
    max_waiting: int = Field(ge=0)
    jobs_enabled: bool
    jobs_backlog: int | None = Field(description="unfinished jobs (queued + running); null when jobs are off or "
                                                 "Redis cannot be reached")
    jobs_max_backlog: int | None


class Scores(BaseModel):
    total_score: float
    contact_score: float
    z_axis_score: float


class RecentRequest(BaseModel):
    at: datetime
    status: int = Field(description="200, or the 4xx/503 it was answered")
    request_id: str | None = Field(None, description="names its artifacts under /v1/requests/; null when refused "
                                                     "before the pipeline started")
    task: str | None = None
    decomposition: DecompositionOut | None = None
    selected_part: str | None = Field(None, description="the mask the selected grasp's contact falls on")
    no_grasp_reason: NoGraspReason | None = None
    scores: Scores | None = Field(None, description="of the selected grasp")
    candidates: int | None = None
    total_s: Seconds = None
    overlay_url: str | None = Field(None, description="the heatmap and the selected gripper over the image")
    field: str | None = Field(None, description="the field (4xx) or stage (503) at fault")
    detail: str | None = None


class DashboardSummary(BaseModel):
    generated_at: datetime
    uptime_s: float
    window_s: float = Field(description="the span the windowed figures cover (shorter just after start-up)")
    stages_in_process: bool
    requests: RequestStats
    queue: QueueStats
    stages: list[StageStats]
    recent: list[RecentRequest] = Field(description="newest first")


def histogram_quantile(q: float, buckets: list[tuple[float, float]]) -> float | None:
    """PromQL's histogram_quantile over cumulative (upper bound, count) pairs sorted by bound, +Inf last: linear
    within the bucket holding the rank; the highest finite bound when that bucket is +Inf; None when empty."""
    total = buckets[-1][1] if buckets else 0.0
    if total <= 0:
        return None
    rank = q * total
    lower, below = 0.0, 0.0
    for upper, count in buckets:
        if count >= rank:
            if math.isinf(upper):
                return lower
            return lower + (upper - lower) * (rank - below) / (count - below) if count > below else upper
        lower, below = upper, count
    return lower


def _histogram(values: dict[tuple, float], name: str, label: dict[str, str]):
    """(count, sum, cumulative buckets) of histogram `name`, its series matching `label` summed."""
    want = set(label.items())
    buckets, total_sum = {}, 0.0
    for (sample, labels), value in values.items():
        items = dict(labels)
        if not want <= set(labels):
            continue
        if sample == f"{name}_bucket":
            le = float(items["le"])
            buckets[le] = buckets.get(le, 0.0) + value
        elif sample == f"{name}_sum":
            total_sum += value
    pairs = sorted(buckets.items())
    return (pairs[-1][1] if pairs else 0.0), total_sum, pairs


def _by_label(values: dict[tuple, float], sample: str, label: str) -> dict[str, float]:
    out: dict[str, float] = {}
    for (name, labels), value in values.items():
        if name == sample:
            key = dict(labels)[label]
            out[key] = out.get(key, 0.0) + value
    return out


def _round(x: float | None, digits: int = 4) -> float | None:
    return None if x is None else round(x, digits)


async def summarize(monitor: telemetry.Monitor) -> DashboardSummary:
    base, now = monitor.since_window()
    span = max(now.t - base.t, 1e-9)
    delta = now.minus(base)
    stages = []
    errors_now = _by_label(now.values, "ovalgrasp_stage_errors_total", "stage")
    errors_window = _by_label(delta, "ovalgrasp_stage_errors_total", "stage")
    for stage in STAGES:
        n, total, buckets = _histogram(delta, "ovalgrasp_stage_duration_seconds", {"stage": stage})
        n_total = _histogram(now.values, "ovalgrasp_stage_duration_seconds", {"stage": stage})[0]
        healthy = None if monitor.health is None else monitor.health.get(stage)
        stages.append(StageStats(
            stage=stage, healthy=healthy,
            replicas=[Replica(address=a, healthy=up) for a, up in monitor.replicas.get(stage, {}).items()],
            calls=round(n), calls_per_s=round(n / span, 4),
            p50_s=_round(histogram_quantile(0.5, buckets)), p95_s=_round(histogram_quantile(0.95, buckets)),
            mean_s=_round(total / n) if n else None, errors=round(errors_window.get(stage, 0)),
            calls_total=round(n_total), errors_total=round(errors_now.get(stage, 0))))
    by_status = {k: round(v) for k, v in _by_label(now.values, "ovalgrasp_requests_total", "status").items()}
    window_by_status = {k: round(v) for k, v in _by_label(delta, "ovalgrasp_requests_total", "status").items() if v}
    grasps, _, e2e = _histogram(delta, "ovalgrasp_request_duration_seconds", {})
    requests = RequestStats(total=sum(by_status.values()), by_status=by_status, window_by_status=window_by_status,
                            per_s=round(sum(window_by_status.values()) / span, 4), grasps=round(grasps),
                            grasps_total=round(_histogram(now.values, "ovalgrasp_request_duration_seconds", {})[0]),
                            grasps_per_s=round(grasps / span, 4),
                            p50_s=_round(histogram_quantile(0.5, e2e)), p95_s=_round(histogram_quantile(0.95, e2e)))
    a = monitor.admission
    queue = QueueStats(running=a.running, max_running=a.concurrency, waiting=a.waiting, max_waiting=a.max_queue,
                       jobs_enabled=monitor.jobs is not None, jobs_backlog=await monitor.backlog(),
                       jobs_max_backlog=monitor.jobs.max_backlog if monitor.jobs is not None else None)
    recent = [RecentRequest(**{**e, "at": datetime.fromtimestamp(e["at"], timezone.utc),
                               "overlay_url": f"/v1/requests/{e['request_id']}/overlay.png"
                               if e.get("request_id") else None})
              for e in reversed(telemetry.recent)]
    return DashboardSummary(generated_at=datetime.now(timezone.utc), uptime_s=round(time.time() - monitor.started, 1),
                            window_s=round(span, 1), stages_in_process=monitor.probe is None, requests=requests,
                            queue=queue, stages=stages, recent=recent)


router = APIRouter(tags=["dashboard"])


@router.get(PAGE, response_class=HTMLResponse, summary="The operators' dashboard (HTML)",
            description="Per-stage latency, throughput, errors and health, the admission queue and job backlog, and "
                        "the recent requests with their overlays; it polls GET /v1/dashboard/summary.")
async def dashboard_page():
    return HTMLResponse((STATIC / "dashboard.html").read_text())


# exclude_unset: a field the answer leaves out (DecompositionOut's optional ones) stays out, as in GraspResponse.
@router.get("/v1/dashboard/summary", response_model=DashboardSummary, response_model_exclude_unset=True,
            summary="What the dashboard shows, as JSON")
async def dashboard_summary(request: Request):
    return await summarize(request.app.state.monitor)


def public_paths() -> frozenset[str]:
    """The page and each of its static files, by exact path: HTML, JS and CSS, no data, so auth.py lets them through
    without a key (a browser cannot attach one to a page load); the page's script sends the key for the data."""
    return frozenset({PAGE} | {f"{STATIC_PREFIX}/{f.name}" for f in STATIC.iterdir() if f.is_file()})


def install(app: FastAPI) -> None:
    """The routes and the page's script and style; they read `app.state.monitor`, made by the app's lifespan."""
    app.include_router(router)
    app.mount(STATIC_PREFIX, StaticFiles(directory=str(STATIC)), name="dashboard-static")
