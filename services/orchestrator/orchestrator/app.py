"""The HTTP API: POST /v1/grasp (multipart or JSON), async jobs (POST /v1/jobs, GET /v1/jobs/{id}), artifacts,
health, readiness, metrics.

The bodies are parsed by hand (every problem a 4xx naming the field, never a 500); their schemas, and every
response, are declared from the models in `ovalgrasp.client` so that OpenAPI documents the real contract.
"""
from __future__ import annotations

import asyncio
import base64
import json
import logging
import math
import time
import uuid
from collections import OrderedDict
from contextlib import asynccontextmanager, contextmanager
from dataclasses import dataclass
from functools import partial

import numpy as np
from fastapi import FastAPI, Request
from fastapi.responses import JSONResponse, Response
from prometheus_client import CONTENT_TYPE_LATEST, Counter, generate_latest
from pydantic.json_schema import models_json_schema
from starlette.exceptions import HTTPException
from starlette.formparsers import MultiPartException

from ovalgrasp.camera import Intrinsics
from ovalgrasp.client import (Busy, FieldError, GraspJSONRequest, GraspMultipartRequest, GraspResponse, Health, Job,
                              NotFound, Readiness, StageError)
from ovalgrasp.codecs import decode_depth, decode_rgb, encode_png
from ovalgrasp.errors import InvalidInput, StageUnavailable, UnknownObject
from ovalgrasp.host_share import share_folder
from ovalgrasp.service import request_id_var
from ovalgrasp.types import Frame, TargetHint
from ovalgrasp.wire import check_frame, target_from, validate_camera_pose

from . import dashboard, telemetry
from .admission import Admission, Overloaded
from .auth import ApiKeys, protect
from .jobs import BacklogFull, IdempotencyConflict, JobStore, JobsUnavailable, start_workers, stop_workers
from .pipeline import GraspResult, run_pipeline
from .settings import OrchestratorSettings
from .stages import GrpcStages, LocalStages, request_deadline

MAX_PAYLOAD_BYTES = 32 * 1024 * 1024
OPTIONS = {"top_k": (int, 1, 100), "depth_scale": (float, 1e-6, 1.0), "return_masks": (bool, None, None),
           "target": (list, None, None)}
FIELDS = ("rgb", "depth", "intrinsics", "T_world_cam", "task", "options", "target_mask")
BINARY_FIELDS = ("rgb", "depth", "target_mask")
MEDIA_TYPES = ("multipart/form-data", "application/json")
KEEP_RESULTS = 64

REQUESTS = Counter("ovalgrasp_requests_total", "Grasp requests by outcome", ["status"])
log = logging.getLogger("ovalgrasp.orchestrator")


class PayloadTooLarge(InvalidInput):
    """413."""


class UnsupportedMediaType(InvalidInput):
    """415."""


def _error(exc: InvalidInput | StageUnavailable) -> tuple[int, dict]:
    """(status, body) of a refused request: 4xx naming the field, 503 naming the stage."""
    if isinstance(exc, StageUnavailable):
        log.warning("%s", exc)  # with what the transport said (addresses, ports): the log's, not the body's
        return 503, {"detail": exc.public, "stage": exc.stage}
    status = 413 if isinstance(exc, PayloadTooLarge) else 415 if isinstance(exc, UnsupportedMediaType) else 422
    extra = {}
    if isinstance(exc, UnknownObject):
        extra["closest_known_types"] = [{"object": n, "similarity": round(s, 4)} for n, s in exc.candidates]
    return status, {"detail": [{"loc": exc.field.split("."), "field": exc.field, "msg": exc.problem, **extra}]}


def _refused(exc: InvalidInput | StageUnavailable, status: int | None = None) -> JSONResponse:
    """`status` overrides the one the exception maps to (a 409 naming a field)."""
    mapped, body = _error(exc)
    status = status or mapped
    REQUESTS.labels(str(status)).inc()
    return JSONResponse(status_code=status, content=body)


@dataclass
class GraspInput:
    """A request's fields, checked: what the pipeline runs on."""
    frame: Frame
    task: str
    options: dict
    target: TargetHint | None


@dataclass
class Outcome:
    """One request's answer: 200 with `result`, or a 4xx/503 `body` (see _error)."""
    status: int
    body: dict
    result: GraspResult | None = None

    def artifacts(self) -> dict[str, bytes]:
        """The PNGs GET /v1/requests/{id}/… serves, rendered now (a job keeps them in Redis)."""
        return {"heatmap.png": self.result.heatmap.png, "overlay.png": encode_png(render_overlay(self.result))}


async def parse_grasp(fields: dict) -> GraspInput:
    """The fields of either body (see _read_fields) checked and decoded; InvalidInput names the field at fault."""
    unknown = set(fields) - set(FIELDS)
    if unknown:
        raise InvalidInput(sorted(unknown)[0], f"unknown field; valid: {', '.join(FIELDS)}")
    options = _parse_options(fields.get("options"))
    for name in ("rgb", "depth"):
        if not fields.get(name):
            raise InvalidInput(name, "is required")
    from llm_decomposer.core import validate_task
    task = validate_task(fields.get("task") if isinstance(fields.get("task"), str) else "")
    # Decoding takes tens of ms: in a worker thread, so that the event loop keeps answering (a 429 included).
    frame = await asyncio.to_thread(build_frame, fields["rgb"], fields["depth"], fields.get("intrinsics"),
                                    fields.get("T_world_cam"), options.get("depth_scale"))
    with _blame("options.target"):
        target = target_from(options.get("target"), fields.get("target_mask"), frame.depth.shape, "options.target")
    return GraspInput(frame, task, options, target)


async def answer(stages, fields: dict) -> Outcome:
    """Check `fields`, run the pipeline: the one path of POST /v1/grasp and of a job's worker."""
    try:
        inp = await parse_grasp(fields)
        request_id = uuid.uuid4().hex[:16]
        request_id_var.set(request_id)  # every log line from here on carries it
        result = await run_pipeline(stages, inp.frame, inp.task, request_id, target=inp.target)
    except (InvalidInput, StageUnavailable) as exc:
        return telemetry.observe(Outcome(*_error(exc)), fields.get("task"))
    log.info("grasp for %r: %d candidates in %.3f s", inp.task, len(result.grasps), result.timings["total"])
    return telemetry.observe(Outcome(200, result.as_json(inp.options.get("top_k", 5),
                                                         masks=inp.options.get("return_masks", False)), result),
                             inp.task)


@contextmanager
def _blame(field: str):
    """A stray ValueError/TypeError/OverflowError while reading `field` (inf in JSON, a huge integer, a wrong
    type deep inside) is that field's fault: a 422 naming it, not a 500."""
    try:
        yield
    except InvalidInput:
        raise
    except (ValueError, TypeError, OverflowError, RecursionError) as exc:
        raise InvalidInput(field, f"is malformed ({type(exc).__name__}: {exc})") from None


def _parse_options(raw) -> dict:
    if raw in (None, ""):
        return {}
    if isinstance(raw, str):
        try:
            raw = json.loads(raw)
        except (ValueError, RecursionError):
            raise InvalidInput("options", "must be a JSON object") from None
    if raw is None:  # JSON null, as a JSON body may send it
        return {}
    if not isinstance(raw, dict):
        raise InvalidInput("options", "must be a JSON object")
    out = {}
    for key, value in raw.items():
        if key not in OPTIONS:
            raise InvalidInput(f"options.{key}", f"unknown option; valid: {', '.join(OPTIONS)}")
        kind, lo, hi = OPTIONS[key]
        if kind is list:
            out[key] = value
            continue
        if kind is bool:
            if not isinstance(value, bool):
                raise InvalidInput(f"options.{key}", "must be true or false")
            out[key] = value
            continue
        if kind is int and not (isinstance(value, int) or (isinstance(value, float) and value.is_integer())):
            raise InvalidInput(f"options.{key}", f"must be an integer, got {value!r}")
        try:
            v = kind(value)
        except (TypeError, ValueError, OverflowError):
            raise InvalidInput(f"options.{key}", f"must be {'an integer' if kind is int else 'a number'}") from None
        if isinstance(value, bool) or not lo <= v <= hi:
            raise InvalidInput(f"options.{key}", f"must be within [{lo}, {hi}]")
        out[key] = v
    return out


def _json_field(raw, field: str):
    if isinstance(raw, (bytes, bytearray)):
        raw = raw.decode("utf-8", "replace")
    if isinstance(raw, str):
        try:
            return json.loads(raw)
        except (ValueError, RecursionError):
            raise InvalidInput(field, "is not valid JSON") from None
    return raw


def build_frame(rgb_bytes: bytes, depth_bytes: bytes, intrinsics, T_world_cam, depth_scale: float | None) -> Frame:
    if intrinsics is None:
        raise InvalidInput("intrinsics", "is required (fx, fy, cx, cy, width, height)")
    with _blame("intrinsics"):
        intr = Intrinsics.from_dict(_json_field(intrinsics, "intrinsics"))
    with _blame("rgb"):
        rgb = decode_rgb(rgb_bytes, "rgb")
    with _blame("depth"):
        depth = decode_depth(depth_bytes, "depth", depth_scale)
    T = None
    if T_world_cam not in (None, ""):
        value = _json_field(T_world_cam, "T_world_cam")
        if isinstance(value, dict):
            value = value.get("T_world_cam")
        try:
            T = validate_camera_pose(np.array(value, dtype=float))
        except (TypeError, ValueError, OverflowError) as exc:
            if isinstance(exc, InvalidInput):
                raise
            raise InvalidInput("T_world_cam", "must be a 4×4 array of numbers") from None
    return check_frame(Frame(rgb, depth, intr, T, rgb_encoded=bytes(rgb_bytes)))


def _body_schemas() -> dict:
    """Component schemas of the hand-parsed request bodies (FastAPI does not see them). A multipart text field
    holds, as JSON text, what the JSON body holds as a value: its contentSchema says so."""
    _, defs = models_json_schema([(m, "validation") for m in (GraspMultipartRequest, GraspJSONRequest)],
                                 ref_template="#/components/schemas/{model}")
    schemas = defs["$defs"]
    form, body = (schemas[m.__name__]["properties"] for m in (GraspMultipartRequest, GraspJSONRequest))
    for name in ("intrinsics", "T_world_cam", "options"):
        form[name].update(contentMediaType="application/json", contentSchema=body[name])
    return schemas


def _ref(model) -> dict:
    return {"$ref": f"#/components/schemas/{model.__name__}"}


def _json(model, description: str) -> dict:
    return {"model": model, "description": description}


PNG = {"content": {"image/png": {"schema": {"type": "string", "format": "binary"}}}}
GRASP_BODY = {"requestBody": {"required": True, "content": {
    "multipart/form-data": {"schema": _ref(GraspMultipartRequest), "encoding": {
        "rgb": {"contentType": "image/png, image/jpeg"},
        "depth": {"contentType": "image/png, application/octet-stream"},
        "target_mask": {"contentType": "image/png"}}},
    "application/json": {"schema": _ref(GraspJSONRequest)}}}}
GRASP_RESPONSES = {
    200: {"description": "ranked grasps (or an ambiguous answer with none selected)",
          "headers": {"X-Request-ID": {"description": "the request id", "schema": {"type": "string"}}}},
    413: _json(FieldError, f"body over {MAX_PAYLOAD_BYTES} bytes (`field`: body)"),
    415: _json(FieldError, "neither multipart/form-data nor application/json (`field`: content-type)"),
    422: _json(FieldError, "bad input, `detail[0].field` names it (a task naming no known object: "
                           "`closest_known_types`)"),
    429: {**_json(Busy, "at capacity: every pipeline slot taken and the queue full; nothing was started"),
          "headers": {"Retry-After": {"description": "seconds", "schema": {"type": "integer"}}}},
    503: _json(StageError, "a stage is down or past its deadline; `stage` names it"),
}
JOB_HEADER = {"parameters": [{"name": "Idempotency-Key", "in": "header", "required": False, "schema": {
    "type": "string", "minLength": 1, "maxLength": 200}, "description": (
    "the same key with the same body within the job TTL answers the same job (no new one); with another body, 409")}]}
JOB_RESPONSES = {
    202: {"model": Job, "description": "accepted (queued), or the job an Idempotency-Key already named "
                                       "(header Idempotent-Replayed: true)",
          "headers": {"Location": {"description": "the job's URL", "schema": {"type": "string"}}}},
    409: _json(FieldError, "the Idempotency-Key names a job with another body (`field`: Idempotency-Key)"),
    413: GRASP_RESPONSES[413], 415: GRASP_RESPONSES[415],
    422: _json(FieldError, "bad input, `detail[0].field` names it, as POST /v1/grasp answers it"),
    429: {**_json(Busy, "the job backlog is full; nothing was queued"),
          "headers": GRASP_RESPONSES[429]["headers"]},
    503: _json(StageError, "the job queue (Redis) is unavailable or not configured; `stage`: jobs"),
}


def create_app(stages=None, settings: OrchestratorSettings | None = None) -> FastAPI:
    results: OrderedDict[str, GraspResult] = OrderedDict()
    settings = settings or OrchestratorSettings()
    admission = Admission(settings.concurrency, settings.queue)
    jobs = JobStore.from_settings(settings) if settings.jobs_redis_url else None

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        app.state.stages = stages or _stages_from_env()
        # Workers share this replica's admission control with POST /v1/grasp (see jobs.py).
        workers = start_workers(jobs, partial(answer, app.state.stages), admission, settings) if jobs else []
        app.state.monitor = monitor = telemetry.Monitor(admission, jobs, settings.grpc_tls)  # read by the dashboard
        monitor.start(app.state.stages)
        yield
        await monitor.stop()
        await stop_workers(workers)
        if jobs:
            await jobs.close()
        await app.state.stages.close()

    app = FastAPI(title="OVAL-Grasp", version="0.1.0", lifespan=lifespan,
                  description="Task-oriented 6-DoF grasps from an RGB-D frame and a task sentence.")
    dashboard.install(app)

    base_openapi = app.openapi

    def openapi() -> dict:
        if not app.openapi_schema:
            base_openapi()["components"]["schemas"].update(_body_schemas())
        return app.openapi_schema

    app.openapi = openapi

    @app.middleware("http")
    async def limit_payload(request: Request, call_next):
        length = request.headers.get("content-length")
        if length and length.isdigit() and int(length) > MAX_PAYLOAD_BYTES:
            return _refused(PayloadTooLarge(
                "body", f"payload of {int(length)} bytes exceeds the {MAX_PAYLOAD_BYTES}-byte limit"))
        return await call_next(request)

    keys = ApiKeys.from_settings(settings)
    if keys is not None:  # added last, so it runs first: nothing is read for a request without a valid key
        protect(app, keys)

    @app.get("/healthz", response_model=Health, summary="Liveness")
    async def healthz():
        return {"status": "ok"}

    @app.get("/readyz", response_model=Readiness, summary="Readiness: every stage SERVING",
             responses={503: _json(Readiness, "a stage is not SERVING")})
    async def readyz(request: Request):
        health = await request.app.state.stages.health()
        ready = all(health.values())
        return JSONResponse(status_code=200 if ready else 503, content={"ready": ready, "stages": health})

    @app.get("/metrics", response_class=Response, summary="Prometheus metrics",
             responses={200: {"description": "Prometheus text exposition",
                              "content": {CONTENT_TYPE_LATEST: {"schema": {"type": "string"}}}}})
    async def metrics():
        return Response(generate_latest(), media_type=CONTENT_TYPE_LATEST)

    @app.post("/v1/grasp", summary="Task-oriented grasp for one RGB-D frame", response_model=GraspResponse,
              responses=GRASP_RESPONSES, openapi_extra=GRASP_BODY,
              description="One RGB-D frame and a task sentence, as multipart/form-data (image files, JSON text "
                          "fields) or as application/json (images base64): GraspMultipartRequest, GraspJSONRequest. "
                          "When look-alikes fit the task equally and nothing tells them apart, the answer is 200 with "
                          "ambiguous: true, ambiguous_objects (box, cost) and no selected grasp: send options.target "
                          "or target_mask to choose. A task naming no object the decomposer knows or can liken to one "
                          "is 422 on `task` with the closest known types.")
    async def grasp(request: Request):
        request_deadline.set(time.monotonic() + settings.request_deadline_s)  # the wait for a turn counts
        try:
            async with admission.turn():
                return await _grasp(request)
        except Overloaded as exc:
            return _busy(exc.retry_after_s, str(exc))

    async def _grasp(request: Request):
        try:
            fields = await _read_fields(request)
        except InvalidInput as exc:
            return _refused(exc)
        outcome = await answer(request.app.state.stages, fields)
        REQUESTS.labels(str(outcome.status)).inc()
        if outcome.result is None:
            return JSONResponse(status_code=outcome.status, content=outcome.body)
        results[outcome.result.request_id] = outcome.result
        while len(results) > KEEP_RESULTS:
            results.popitem(last=False)
        return JSONResponse(outcome.body, headers={"X-Request-ID": outcome.result.request_id})

    @app.post("/v1/jobs", summary="Queue a grasp request as an async job", status_code=202, response_model=Job,
              responses=JOB_RESPONSES, openapi_extra={**GRASP_BODY, **JOB_HEADER},
              description="The same bodies as POST /v1/grasp, checked the same way before anything is queued (a "
                          "bad one is the same 413/415/422); answered 202 with the job (poll GET /v1/jobs/{id}, "
                          "the Location header). Workers on any replica run it at least once; its result and "
                          "artifacts are kept for the job TTL.")
    async def submit_job(request: Request):
        try:
            if jobs is None:
                raise JobsUnavailable("no job queue configured (set OVALGRASP_JOBS_REDIS_URL)")
            key = _idempotency_key(request.headers.get("idempotency-key"))
            fields = await _read_fields(request)
            await parse_grasp(fields)  # bad input is refused now, not found by a worker later
            job, replayed = await jobs.submit(fields, key)
        except (InvalidInput, JobsUnavailable) as exc:
            return _refused(StageUnavailable("jobs", str(exc)) if isinstance(exc, JobsUnavailable) else exc)
        except IdempotencyConflict as exc:
            return _refused(InvalidInput("Idempotency-Key", str(exc)), status=409)
        except BacklogFull as exc:
            wait = max(1, math.ceil(exc.backlog * admission.service_s / max(1, settings.job_workers)))
            return _busy(wait, str(exc))
        headers = {"Location": f"/v1/jobs/{job['job_id']}", **({"Idempotent-Replayed": "true"} if replayed else {})}
        return JSONResponse(status_code=202, content=job, headers=headers)

    @app.get("/v1/jobs/{job_id}", summary="A job's status, and its result when done", response_model=Job,
             responses={404: _json(NotFound, "no such job, or its TTL passed"),
                        503: _json(StageError, "the job queue (Redis) is unavailable; `stage`: jobs")})
    async def get_job(job_id: str):
        try:
            if jobs is None:
                raise JobsUnavailable("no job queue configured (set OVALGRASP_JOBS_REDIS_URL)")
            job = await jobs.get(job_id)
        except JobsUnavailable as exc:
            return _refused(StageUnavailable("jobs", str(exc)))
        if job is None:
            return JSONResponse(status_code=404, content={"detail": f"no job {job_id}"})
        return JSONResponse(job)

    async def _artifact(request_id: str, name: str) -> Response:
        """From this replica's recent synchronous requests, else a job's artifacts in Redis (any replica's)."""
        r = results.get(request_id)
        if r is not None:
            png = r.heatmap.png if name == "heatmap.png" else encode_png(render_overlay(r))
            return Response(png, media_type="image/png")
        png = None
        if jobs is not None:
            try:
                png = await jobs.artifact(request_id, name)
            except JobsUnavailable as exc:
                return _refused(StageUnavailable("jobs", str(exc)))
        if png is None:
            return JSONResponse(status_code=404, content={"detail": f"no recent request {request_id}"})
        return Response(png, media_type="image/png")

    artifact = {"response_class": Response,
                "responses": {200: PNG, 404: _json(NotFound, f"not among the last {KEEP_RESULTS} requests nor a "
                                                             "job's within the job TTL"),
                              503: _json(StageError, "not here, and the job store (Redis) is unavailable")}}

    @app.get("/v1/requests/{request_id}/heatmap.png", summary="The task heatmap (8-bit gray)", **artifact)
    async def heatmap_png(request_id: str):
        return await _artifact(request_id, "heatmap.png")

    @app.get("/v1/requests/{request_id}/overlay.png", summary="RGB with the heatmap and the selected gripper",
             **artifact)
    async def overlay_png(request_id: str):
        return await _artifact(request_id, "overlay.png")

    return app


def _busy(retry_after_s: int, why: str) -> JSONResponse:
    REQUESTS.labels("429").inc()
    return JSONResponse(status_code=429, content={"detail": why, "retry_after_s": retry_after_s},
                        headers={"Retry-After": str(retry_after_s)})


def _idempotency_key(raw: str | None) -> str | None:
    if raw is None:
        return None
    if not 1 <= len(raw) <= 200 or not raw.isprintable():
        raise InvalidInput("Idempotency-Key", "must be 1 to 200 printable characters")
    return raw


def render_overlay(r: GraspResult) -> np.ndarray:
    from ovalgrasp.visualize import draw_gripper, heatmap_overlay
    img = heatmap_overlay(r.frame.rgb, r.heatmap.array)
    if r.selected is not None:
        img = draw_gripper(img, r.grasps.poses[r.selected], float(r.grasps.widths[r.selected]), r.frame.intrinsics)
    return img


async def _read_body(request: Request) -> bytes:
    """The body, refused (413) as soon as it passes the limit: a chunked upload has no content-length."""
    size, chunks = 0, []
    async for chunk in request.stream():
        size += len(chunk)
        if size > MAX_PAYLOAD_BYTES:
            raise PayloadTooLarge("body", f"payload exceeds the {MAX_PAYLOAD_BYTES}-byte limit")
        chunks.append(chunk)
    request._body = b"".join(chunks)  # Starlette's form() replays a cached body
    return request._body


async def _read_fields(request: Request) -> dict:
    """Both bodies as one dict: images as bytes, the rest as text (multipart) or JSON values."""
    ctype = request.headers.get("content-type", "").split(";")[0].strip().lower()
    if ctype not in MEDIA_TYPES:
        raise UnsupportedMediaType("content-type", f"must be {' or '.join(MEDIA_TYPES)}, got {ctype or 'none'}")
    body = await _read_body(request)
    if ctype == "application/json":
        try:
            data = json.loads(body)
        except (ValueError, RecursionError):
            raise InvalidInput("body", "is not valid JSON") from None
        if not isinstance(data, dict):
            raise InvalidInput("body", "must be a JSON object")
        fields = {}
        for key, value in data.items():
            if key in BINARY_FIELDS:
                raise InvalidInput(key, f"in a JSON body send {key}_b64 (base64)")
            if key in ("rgb_b64", "depth_b64", "target_mask_b64"):
                try:
                    fields[key[:-4]] = base64.b64decode(value or "", validate=True)
                except (ValueError, TypeError):
                    raise InvalidInput(key, "is not valid base64") from None
            else:
                fields[key] = value
        return fields
    try:
        async with request.form(max_part_size=MAX_PAYLOAD_BYTES) as form:
            fields = {}
            for key, value in form.multi_items():
                raw = await value.read() if hasattr(value, "read") else value
                if key in BINARY_FIELDS:
                    fields[key] = raw.encode("utf-8", "surrogatepass") if isinstance(raw, str) else raw
                elif isinstance(raw, bytes):  # a text field sent as a file
                    try:
                        fields[key] = raw.decode("utf-8")
                    except UnicodeDecodeError:
                        raise InvalidInput(key, "must be UTF-8 text") from None
                else:
                    fields[key] = raw
    except (HTTPException, MultiPartException) as exc:  # Starlette raises 400 for a malformed multipart body
        why = getattr(exc, "detail", exc)
        raise InvalidInput("body", f"is not a readable multipart/form-data body ({why})") from None
    return fields


def _stages_from_env():
    from .stages import Deadlines
    s = OrchestratorSettings()
    if not s.remote:
        return LocalStages(decomposer_image=s.decomposer_image)
    deadlines = Deadlines(s.deadline_decompose_s, s.deadline_segment_s, s.deadline_propose_s, s.deadline_score_s)
    return GrpcStages(s.decomposer_addr, s.segmenter_addr, s.proposer_addr, s.scorer_addr, deadlines,
                      decomposer_image=s.decomposer_image, tls=s.grpc_tls, frame_share=share_folder())


def main(argv=None):
    import argparse

    import uvicorn

    from ovalgrasp.service import configure_logging
    parser = argparse.ArgumentParser(prog="orchestrator")
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--port", type=int, default=8080)
    args = parser.parse_args(argv)
    configure_logging("orchestrator")
    settings = OrchestratorSettings()  # a bad or partial configuration fails here, not at the first request
    uvicorn.run(create_app(settings=settings), host=args.host, port=args.port, log_config=None)


if __name__ == "__main__":
    main()
