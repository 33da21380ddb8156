"""The HTTP API: POST /v1/grasp (multipart or JSON), artifacts, health, readiness, metrics."""
from __future__ import annotations

import base64
import binascii
import json
import logging
import uuid
from collections import OrderedDict
from contextlib import asynccontextmanager

import numpy as np
from fastapi import FastAPI, Request
from fastapi.responses import JSONResponse, Response
from prometheus_client import CONTENT_TYPE_LATEST, Counter, generate_latest

from ovalgrasp.camera import Intrinsics, InvalidInput
from ovalgrasp.codecs import decode_depth, decode_rgb, encode_png
from ovalgrasp.geometry import NoSupportPlane
from ovalgrasp.service import STAGE_SECONDS, request_id_var
from ovalgrasp.types import Frame
from ovalgrasp.wire import check_frame, target_from, validate_camera_pose

from .pipeline import GraspResult, run_pipeline
from .stages import STAGES, GrpcStages, LocalStages, StageUnavailable, UnknownObject

MAX_PAYLOAD_BYTES = 32 * 1024 * 1024
OPTIONS = {"top_k": (int, 1, 100), "depth_scale": (float, 1e-6, 1.0), "return_masks": (bool, None, None),
           "target": (list, None, None)}
FIELDS = ("rgb", "depth", "intrinsics", "T_world_cam", "task", "options", "target_mask")
KEEP_RESULTS = 64

REQUESTS = Counter("ovalgrasp_requests_total", "Grasp requests by outcome", ["status"])
log = logging.getLogger("ovalgrasp.orchestrator")


def _unprocessable(field: str, problem: str, **extra) -> JSONResponse:
    REQUESTS.labels("422").inc()
    return JSONResponse(status_code=422, content={"detail": [{"loc": field.split("."), "field": field, "msg": problem,
                                                              **extra}]})


def _parse_options(raw) -> dict:
    if raw in (None, ""):
        return {}
    if isinstance(raw, str):
        try:
            raw = json.loads(raw)
        except json.JSONDecodeError:
            raise InvalidInput("options", "must be a JSON object") from None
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
        try:
            v = kind(value)
        except (TypeError, ValueError):
            raise InvalidInput(f"options.{key}", f"must be a {kind.__name__}") from None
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
        except json.JSONDecodeError:
            raise InvalidInput(field, "is not valid JSON") from None
    return raw


def build_frame(rgb_bytes: bytes, depth_bytes: bytes, intrinsics, T_world_cam, depth_scale: float | None) -> Frame:
    if intrinsics is None:
        raise InvalidInput("intrinsics", "is required (fx, fy, cx, cy, width, height)")
    intr = Intrinsics.from_dict(_json_field(intrinsics, "intrinsics"))
    rgb = decode_rgb(rgb_bytes, "rgb")
    depth = decode_depth(depth_bytes, "depth", depth_scale)
    T = None
    if T_world_cam not in (None, ""):
        value = _json_field(T_world_cam, "T_world_cam")
        if isinstance(value, dict):
            value = value.get("T_world_cam")
        try:
            T = validate_camera_pose(np.array(value, dtype=float))
        except (TypeError, ValueError) as exc:
            if isinstance(exc, InvalidInput):
                raise
            raise InvalidInput("T_world_cam", "must be a 4×4 array of numbers") from None
    return check_frame(Frame(rgb, depth, intr, T))


def create_app(stages=None) -> FastAPI:
    results: OrderedDict[str, GraspResult] = OrderedDict()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        app.state.stages = stages or _stages_from_env()
        yield
        await app.state.stages.close()

    app = FastAPI(title="OVAL-Grasp", version="0.1.0", lifespan=lifespan,
                  description="Task-oriented 6-DoF grasps from an RGB-D frame and a task sentence.")

    @app.middleware("http")
    async def limit_payload(request: Request, call_next):
        length = request.headers.get("content-length")
        if length and length.isdigit() and int(length) > MAX_PAYLOAD_BYTES:
            return _unprocessable("body", f"payload of {int(length)} bytes exceeds the {MAX_PAYLOAD_BYTES}-byte limit")
        return await call_next(request)

    @app.get("/healthz")
    async def healthz():
        return {"status": "ok"}

    @app.get("/readyz")
    async def readyz(request: Request):
        health = await request.app.state.stages.health()
        ready = all(health.values())
        return JSONResponse(status_code=200 if ready else 503, content={"ready": ready, "stages": health})

    @app.get("/metrics")
    async def metrics():
        return Response(generate_latest(), media_type=CONTENT_TYPE_LATEST)

    @app.post("/v1/grasp", summary="Task-oriented grasp for one RGB-D frame",
              description="multipart/form-data: rgb (PNG/JPEG file), depth (16-bit PNG mm or float32 .npy m), "
                          "intrinsics (JSON), task (text), optional T_world_cam (JSON 4×4), options (JSON: "
                          "top_k, depth_scale, return_masks, target: [u, v] pixel or [x0, y0, x1, y1] box of the object "
                          "meant), optional target_mask (PNG, the object's mask). Or application/json with rgb_b64, "
                          "depth_b64 and target_mask_b64 instead of files. When look-alikes fit the task equally and "
                          "nothing tells them apart, the answer is 200 with ambiguous: true, ambiguous_objects (box, "
                          "cost) and no selected grasp: send a target to choose. A task naming no object the "
                          "decomposer knows or can liken to one is 422 on `task` with the closest known types.")
    async def grasp(request: Request):
        try:
            body = await request.body()
            if len(body) > MAX_PAYLOAD_BYTES:
                raise InvalidInput("body", f"payload exceeds the {MAX_PAYLOAD_BYTES}-byte limit")
            fields = await _read_fields(request)
            unknown = set(fields) - set(FIELDS)
            if unknown:
                raise InvalidInput(sorted(unknown)[0], f"unknown field; valid: {', '.join(FIELDS)}")
            options = _parse_options(fields.get("options"))
            for name in ("rgb", "depth"):
                if not fields.get(name):
                    raise InvalidInput(name, "is required")
            task = fields.get("task")
            task = task.decode() if isinstance(task, bytes) else task
            from llm_decomposer.core import validate_task
            task = validate_task(task if isinstance(task, str) else "")
            frame = build_frame(fields["rgb"], fields["depth"], fields.get("intrinsics"), fields.get("T_world_cam"),
                                options.get("depth_scale"))
            request_id = uuid.uuid4().hex[:16]
            request_id_var.set(request_id)  # every log line from here on carries it
            target = target_from(options.get("target"), fields.get("target_mask"), frame.depth.shape, "options.target")
            result = await run_pipeline(request.app.state.stages, frame, task, request_id, target=target)
        except UnknownObject as exc:
            return _unprocessable(exc.field, exc.problem, closest_known_types=[
                {"object": n, "similarity": round(s, 4)} for n, s in exc.candidates])
        except (InvalidInput, NoSupportPlane) as exc:
            field = exc.field if isinstance(exc, InvalidInput) else "depth"
            return _unprocessable(field, exc.problem if isinstance(exc, InvalidInput) else str(exc))
        except StageUnavailable as exc:
            REQUESTS.labels("503").inc()
            return JSONResponse(status_code=503, content={"detail": str(exc), "stage": exc.stage})
        for stage in STAGES:
            if stage in result.timings:
                STAGE_SECONDS.labels(stage).observe(result.timings[stage])
        results[result.request_id] = result
        while len(results) > KEEP_RESULTS:
            results.popitem(last=False)
        REQUESTS.labels("200").inc()
        log.info("grasp for %r: %d candidates in %.3f s", task, len(result.grasps), result.timings["total"])
        return JSONResponse(result.as_json(options.get("top_k", 5), masks=options.get("return_masks", False)),
                            headers={"X-Request-ID": result.request_id})

    def _result(request_id: str) -> GraspResult | JSONResponse:
        if request_id not in results:
            return JSONResponse(status_code=404, content={"detail": f"no recent request {request_id}"})
        return results[request_id]

    @app.get("/v1/requests/{request_id}/heatmap.png")
    async def heatmap_png(request_id: str):
        r = _result(request_id)
        if isinstance(r, JSONResponse):
            return r
        return Response(encode_png(np.clip(r.heatmap, 0, 255).astype(np.uint8)), media_type="image/png")

    @app.get("/v1/requests/{request_id}/overlay.png")
    async def overlay_png(request_id: str):
        r = _result(request_id)
        if isinstance(r, JSONResponse):
            return r
        return Response(encode_png(render_overlay(r)), media_type="image/png")

    return app


def render_overlay(r: GraspResult) -> np.ndarray:
    from ovalgrasp.visualize import draw_gripper, heatmap_overlay
    img = heatmap_overlay(r.frame.rgb, r.heatmap)
    if r.selected is not None:
        img = draw_gripper(img, r.grasps.poses[r.selected], float(r.grasps.widths[r.selected]), r.frame.intrinsics)
    return img


async def _read_fields(request: Request) -> dict:
    ctype = request.headers.get("content-type", "")
    if ctype.startswith("application/json"):
        try:
            data = json.loads(await request.body())
        except json.JSONDecodeError:
            raise InvalidInput("body", "is not valid JSON") from None
        if not isinstance(data, dict):
            raise InvalidInput("body", "must be a JSON object")
        fields = {}
        for key, value in data.items():
            if key in ("rgb_b64", "depth_b64", "target_mask_b64"):
                try:
                    fields[key[:-4]] = base64.b64decode(value or "", validate=True)
                except (binascii.Error, TypeError):
                    raise InvalidInput(key, "is not valid base64") from None
            else:
                fields[key] = value
        return fields
    if ctype.startswith("multipart/form-data"):
        form = await request.form()
        fields = {}
        for key, value in form.multi_items():
            fields[key] = await value.read() if hasattr(value, "read") else value
        return fields
    raise InvalidInput("content-type", "must be multipart/form-data or application/json")


def _stages_from_env():
    from ovalgrasp.settings import OrchestratorSettings

    from .stages import Deadlines
    s = OrchestratorSettings()
    if not s.remote:
        return LocalStages(decomposer_image=s.decomposer_image)
    deadlines = Deadlines(s.deadline_decompose_s, s.deadline_segment_s, s.deadline_propose_s, s.deadline_score_s)
    return GrpcStages(s.decomposer_addr, s.segmenter_addr, s.proposer_addr, s.scorer_addr, deadlines,
                      decomposer_image=s.decomposer_image)


def main(argv=None):
    import argparse

    import uvicorn

    from ovalgrasp.service import configure_logging
    parser = argparse.ArgumentParser(prog="orchestrator")
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--port", type=int, default=8080)
    args = parser.parse_args(argv)
    configure_logging("orchestrator")
    from ovalgrasp.settings import OrchestratorSettings
    OrchestratorSettings()  # a bad or partial configuration fails here, not at the first request
    uvicorn.run(create_app(), host=args.host, port=args.port, log_config=None)


if __name__ == "__main__":
    main()
