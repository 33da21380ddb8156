"""The HTTP API's models (the orchestrator's OpenAPI document is built from them) and a small Python client.

Frames and units as in ARCHITECTURE §2: metres, the optical camera frame, Contact-GraspNet's gripper frame.
"""
from __future__ import annotations

import json
import os
import time
from datetime import datetime
from typing import Annotated, Literal

import httpx
from pydantic import BaseModel, ConfigDict, Field, WithJsonSchema
from pydantic.json_schema import SkipJsonSchema

Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]
Matrix4 = Annotated[list[Annotated[list[float], Field(min_length=4, max_length=4)]], Field(min_length=4, max_length=4)]
Base64 = Annotated[str, WithJsonSchema({"type": "string", "format": "byte"})]
Binary = Annotated[bytes, WithJsonSchema({"type": "string", "format": "binary"})]
Point = Annotated[list[float], Field(min_length=2, max_length=2, description="[u, v] pixel")]
Box = Annotated[list[float], Field(min_length=4, max_length=4, description="[x0, y0, x1, y1] pixels")]


def _absent(description: str = ""):
    """An optional field that is left out, never null, on the wire: documented without a null default."""
    return Field(None, description=description or None, json_schema_extra=lambda schema: schema.pop("default", None))


# --- requests ---------------------------------------------------------------------------------------------------

class CameraIntrinsics(BaseModel):
    """Pinhole intrinsics in pixels: u = fx·x/z + cx, v = fy·y/z + cy; width × height must match the images."""
    fx: float = Field(gt=0)
    fy: float = Field(gt=0)
    cx: float
    cy: float
    width: int = Field(ge=1)
    height: int = Field(ge=1)


class GraspOptions(BaseModel):
    """`options` of POST /v1/grasp; an unknown key is a 422 on `options.<key>`."""
    model_config = ConfigDict(extra="forbid")
    top_k: int = Field(5, ge=1, le=100, description="grasps returned, best first")
    depth_scale: Annotated[float, Field(ge=1e-6, le=1.0)] | SkipJsonSchema[None] = _absent(
        "metres per unit of a uint16 depth (default 0.001: millimetres)")
    return_masks: bool = Field(False, description="add each found part's mask as base64 PNG (`parts[].mask_png_b64`)")
    target: Point | Box | None = Field(None, description="which object is meant: a pixel or a box (or a target mask)")


_TASK = "the task sentence, e.g. \"pour the tea from the kettle\" (at most 500 characters)"
_POSE = "4×4, optical camera → gravity-aligned world (z up); without it gravity is estimated from the support plane"
_MASK = "full-size PNG mask of the object meant (instead of options.target)"


class GraspJSONRequest(BaseModel):
    """application/json body of POST /v1/grasp: the images base64-encoded."""
    model_config = ConfigDict(extra="forbid")
    rgb_b64: Base64 = Field(description="PNG or JPEG, base64")
    depth_b64: Base64 = Field(description="16-bit PNG (mm, or options.depth_scale) or float32 .npy (m), base64")
    intrinsics: CameraIntrinsics
    task: str = Field(min_length=1, description=_TASK)
    T_world_cam: Matrix4 | None = Field(None, description=_POSE)
    options: GraspOptions | None = None
    target_mask_b64: Base64 | None = Field(None, description=_MASK + ", base64")


class GraspMultipartRequest(BaseModel):
    """multipart/form-data body of POST /v1/grasp: images as files, the rest as JSON text fields."""
    model_config = ConfigDict(extra="forbid")
    rgb: Binary = Field(description="PNG or JPEG file")
    depth: Binary = Field(description="16-bit PNG (mm, or options.depth_scale) or float32 .npy (m) file")
    intrinsics: str = Field(description="JSON CameraIntrinsics: fx, fy, cx, cy, width, height")
    task: str = Field(min_length=1, description=_TASK)
    T_world_cam: str | SkipJsonSchema[None] = _absent("JSON " + _POSE)
    options: str | SkipJsonSchema[None] = _absent("JSON GraspOptions")
    target_mask: Binary | SkipJsonSchema[None] = _absent(_MASK)


# --- responses --------------------------------------------------------------------------------------------------

class DecompositionOut(BaseModel):
    object: str
    desirable: list[str]
    undesirable: list[str]
    attributes: list[str] | SkipJsonSchema[None] = _absent("colour words for the object, from the task")
    analogy_of: str | SkipJsonSchema[None] = _absent("known type whose parts apply to an unseen word")
    similarity: float | SkipJsonSchema[None] = _absent("how close that analogy is, [0, 1]")


class PartOut(BaseModel):
    name: str
    role: Literal["object", "desirable", "undesirable"]
    found: bool
    confidence: float = Field(ge=0, le=1)
    pixels: int = Field(ge=0)
    edge_px: float = Field(0.0, ge=0, description="how far the mask's edge may lie from where it is drawn, pixels "
                                                    "(a cut placed by a length prior); 0 = as drawn")
    mask_png_b64: Base64 | SkipJsonSchema[None] = _absent("with options.return_masks, found parts only")


class GraspOut(BaseModel):
    """One grasp in the camera frame (Contact-GraspNet gripper frame: z approach, x closing)."""
    T_cam_grasp: Matrix4
    position: Vec3 = Field(description="metres")
    quaternion_xyzw: Annotated[list[float], Field(min_length=4, max_length=4)]
    width_m: float
    contact_m: Vec3 = Field(description="observed contact point on one finger, metres")
    proposer_score: float = Field(description="the proposer's confidence, on its source's own scale")
    source: str = Field(description="the proposer backend it came from (antipodal, contact-graspnet; fused: either)")
    total_score: float = Field(description="contact_score + z_axis_score")
    contact_score: float
    z_axis_score: float
    z_axis_fallback: bool = Field(description="no object point in the closing box: the nearest one overall was used")


class AmbiguousObject(BaseModel):
    box: Annotated[list[int], Field(min_length=4, max_length=4, description="[x0, y0, x1, y1] pixels")]
    cost: float = Field(description="how badly it fits the request; lower is better")


class TargetOut(BaseModel):
    """The target hint as understood: one of point, box or mask_pixels."""
    point: Point | SkipJsonSchema[None] = _absent()
    box: Box | SkipJsonSchema[None] = _absent()
    mask_pixels: int | SkipJsonSchema[None] = _absent()


NoGraspReason = Literal["ambiguous", "object_not_found", "no_candidates", "none_holds_the_object",
                        "all_touch_avoided_parts"]


class GraspResponse(BaseModel):
    """200 of POST /v1/grasp. `selected_grasp` is the one to execute; null when none was found or the request is
    ambiguous (several look-alikes fit and nothing told them apart: send options.target)."""
    request_id: str = Field(description="also the X-Request-ID header; names the artifacts under /v1/requests/")
    task: str
    decomposition: DecompositionOut
    parts: list[PartOut] = Field(description="the object first, then its parts")
    grasps: list[GraspOut] = Field(description="top_k, best first; empty when ambiguous")
    selected_grasp: GraspOut | None
    no_grasp_reason: NoGraspReason | None = Field(description=(
        "why selected_grasp is null: ambiguous (look-alikes, send options.target), object_not_found, no_candidates "
        "(no grasp fits the depth), none_holds_the_object (no candidate's closing box holds a point of the object: "
        "`grasps` still lists them, each with z_axis_fallback true), all_touch_avoided_parts (the scorer's avoid "
        "policy is veto, OVALGRASP_SCORER_AVOID, and every candidate's fingers close on a part to avoid)"))
    ambiguous: bool
    ambiguous_objects: list[AmbiguousObject] = Field(description="the look-alikes, best first")
    target: TargetOut | None
    candidates: int = Field(ge=0, description="grasps proposed before ranking")
    timings_s: dict[str, float] = Field(description="per stage and total, seconds")
    backends: dict[str, str] = Field(description="the backend of each stage")


class KnownType(BaseModel):
    object: str
    similarity: float


class FieldProblem(BaseModel):
    loc: list[str]
    field: str = Field(description="the field at fault, e.g. `options.target`, `depth`, `content-type`")
    msg: str
    closest_known_types: list[KnownType] | SkipJsonSchema[None] = _absent(
        "a task naming no known object: the nearest known types")


class FieldError(BaseModel):
    """413, 415 and 422: `detail[0].field` names what to fix."""
    detail: list[FieldProblem] = Field(min_length=1)


class StageError(BaseModel):
    """503: a pipeline stage is down or past its deadline."""
    detail: str
    stage: str = Field(description="decompose | segment | propose | score | jobs (the job queue)")


class Busy(BaseModel):
    """429: every pipeline slot is taken and the queue is full; nothing was started. Header Retry-After."""
    detail: str
    retry_after_s: int = Field(ge=1, description="the expected wait, also the Retry-After header")


class NotFound(BaseModel):
    detail: str


class Unauthorized(BaseModel):
    """401: no API key, or one the server does not hold (when the server has keys configured)."""
    detail: str


class JobError(BaseModel):
    """Why a job failed: the status and body POST /v1/grasp would have answered (4xx naming the field, 503 naming
    the stage), or a 503 on stage `jobs` when every attempt's worker stopped before finishing it."""
    status: int = Field(ge=400, le=599)
    detail: list[FieldProblem] | str
    stage: str | SkipJsonSchema[None] = _absent("with 503: the stage")


class Job(BaseModel):
    """An async job (POST /v1/jobs, GET /v1/jobs/{id}); times are UTC, ISO 8601."""
    job_id: str
    status: Literal["queued", "running", "done", "failed"]
    attempts: int = Field(ge=0, description="runs started so far: 2 when the first worker died mid-job")
    created: datetime
    started: datetime | None = Field(description="the latest attempt's start")
    finished: datetime | None
    result: GraspResponse | None = Field(description="when done: the body POST /v1/grasp answers")
    error: JobError | None = Field(description="when failed")


class Health(BaseModel):
    status: Literal["ok"]


class Readiness(BaseModel):
    ready: bool
    stages: dict[str, bool] = Field(description="stage → SERVING")


# --- the client -------------------------------------------------------------------------------------------------

class ApiError(httpx.HTTPStatusError):
    """A 4xx/5xx answer, with what the server said; still an httpx.HTTPStatusError for older callers."""

    def __init__(self, response: httpx.Response):
        try:
            body = response.json()
        except ValueError:
            body = {"detail": response.text}
        self.status = response.status_code
        self.body = body if isinstance(body, dict) else {"detail": body}
        detail = self.body.get("detail")
        first = detail[0] if isinstance(detail, list) and detail and isinstance(detail[0], dict) else {}
        self.field: str | None = first.get("field")
        self.stage: str | None = self.body.get("stage")
        self.problem = str(first.get("msg") if first else detail)
        what = self.field or (f"stage {self.stage}" if self.stage else response.request.url.path)
        super().__init__(f"HTTP {self.status} {what}: {self.problem}", request=response.request, response=response)


class InvalidRequest(ApiError):
    """409 (an Idempotency-Key reused with another body), 413, 415, 422: the request is at fault; `field` names
    what to fix, `problem` says why."""


class StageUnavailableError(ApiError):
    """503: `stage` is down; retrying later may help."""


class BusyError(ApiError):
    """429: the service is at capacity and started nothing; retry after `retry_after_s`."""

    def __init__(self, response: httpx.Response):
        super().__init__(response)
        self.retry_after_s = int(self.body.get("retry_after_s") or response.headers.get("Retry-After") or 1)


def _raise_for(r: httpx.Response) -> None:
    if r.status_code < 400:
        return
    if r.status_code in (409, 413, 415, 422):
        raise InvalidRequest(r)
    if r.status_code == 503:
        raise StageUnavailableError(r)
    if r.status_code == 429:
        raise BusyError(r)
    raise ApiError(r)


class OvalGraspClient:
    def __init__(self, url: str, timeout: float = 60.0, api_key: str | None = None):
        """api_key: sent as `Authorization: Bearer <key>`; None takes OVALGRASP_API_KEY from the environment (how
        the CLI, `sim eval --url` and the robot bridge authenticate). A server without keys ignores it."""
        self.url = url.rstrip("/")
        key = api_key if api_key is not None else os.environ.get("OVALGRASP_API_KEY")
        self.http = httpx.Client(timeout=timeout, headers={"Authorization": f"Bearer {key}"} if key else None)

    def grasp(self, rgb: bytes, depth: bytes, intrinsics: dict, task: str, T_world_cam=None,
              options: dict | None = None, target=None) -> dict:
        """POST /v1/grasp → the GraspResponse body as the server sent it (a dict; grasp_result() parses it).
        Raises InvalidRequest (.field) on 413/415/422, BusyError (.retry_after_s) on 429, StageUnavailableError
        (.stage) on 503, ApiError otherwise.
        target: which object is meant: (u, v) pixel, (x0, y0, x1, y1) box, or a mask as PNG bytes or an (H,W)
        array."""
        return self._post_grasp(rgb, depth, intrinsics, task, T_world_cam, options, target)

    def grasp_result(self, rgb: bytes, depth: bytes, intrinsics: dict | CameraIntrinsics, task: str,
                     T_world_cam=None, options: dict | GraspOptions | None = None, target=None) -> GraspResponse:
        """As grasp(), parsed into the response model."""
        return GraspResponse.model_validate(self._post_grasp(rgb, depth, intrinsics, task, T_world_cam, options,
                                                             target))

    def submit_job(self, rgb: bytes, depth: bytes, intrinsics: dict | CameraIntrinsics, task: str, T_world_cam=None,
                   options: dict | GraspOptions | None = None, target=None, idempotency_key: str | None = None) -> Job:
        """POST /v1/jobs: the inputs of grasp() queued → the Job (queued, or the one `idempotency_key` names).
        Raises as grasp() does: InvalidRequest (409 too: the key names another body), BusyError, and
        StageUnavailableError with stage `jobs` when the queue is down."""
        data, files = self._grasp_form(rgb, depth, intrinsics, task, T_world_cam, options, target)
        headers = {"Idempotency-Key": idempotency_key} if idempotency_key is not None else {}
        r = self.http.post(f"{self.url}/v1/jobs", data=data, files=files, headers=headers)
        _raise_for(r)
        return Job.model_validate(r.json())

    def job(self, job_id: str) -> Job:
        """GET /v1/jobs/{id}; ApiError (404) for an unknown or expired id."""
        r = self.http.get(f"{self.url}/v1/jobs/{job_id}")
        _raise_for(r)
        return Job.model_validate(r.json())

    def wait_job(self, job_id: str, timeout: float = 300.0, poll_s: float = 0.5) -> Job:
        """Poll until the job is done or failed; TimeoutError after `timeout` seconds."""
        end = time.monotonic() + timeout
        while True:
            job = self.job(job_id)
            if job.status in ("done", "failed"):
                return job
            if time.monotonic() > end:
                raise TimeoutError(f"job {job_id} still {job.status} after {timeout} s")
            time.sleep(poll_s)

    def _post_grasp(self, rgb, depth, intrinsics, task, T_world_cam, options, target) -> dict:
        data, files = self._grasp_form(rgb, depth, intrinsics, task, T_world_cam, options, target)
        r = self.http.post(f"{self.url}/v1/grasp", data=data, files=files)
        _raise_for(r)
        return r.json()

    @staticmethod
    def _grasp_form(rgb, depth, intrinsics, task, T_world_cam, options, target) -> tuple[dict, dict]:
        if isinstance(intrinsics, CameraIntrinsics):
            intrinsics = intrinsics.model_dump()
        if isinstance(options, GraspOptions):
            options = options.model_dump(exclude_defaults=True)
        data = {"intrinsics": json.dumps(intrinsics), "task": task}
        mask_png = None
        if target is not None:
            if isinstance(target, (bytes, bytearray)):
                mask_png = bytes(target)
            elif getattr(target, "ndim", 1) == 2:
                from .codecs import encode_mask_png
                mask_png = encode_mask_png(target.astype(bool))
            else:
                options = {**(options or {}), "target": [float(v) for v in target]}
        if T_world_cam is not None:
            data["T_world_cam"] = json.dumps([list(map(float, row)) for row in T_world_cam])
        if options:
            data["options"] = json.dumps(options)
        files = {"rgb": ("rgb.png", rgb, "image/png"), "depth": ("depth.png", depth, "application/octet-stream")}
        if mask_png is not None:
            files["target_mask"] = ("target_mask.png", mask_png, "image/png")
        return data, files

    def artifact(self, request_id: str, name: str = "overlay.png") -> bytes:
        """GET /v1/requests/{id}/{heatmap,overlay}.png → PNG bytes; ApiError (404) for an unknown or expired id."""
        r = self.http.get(f"{self.url}/v1/requests/{request_id}/{name}")
        _raise_for(r)
        return r.content

    def close(self) -> None:
        self.http.close()
