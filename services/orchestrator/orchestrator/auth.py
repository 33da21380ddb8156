"""API keys and per-key rate limits for the HTTP API.

A key is a random string (`ovalgrasp api-key` makes one); the orchestrator stores only its SHA-256
(OVALGRASP_API_KEYS, OVALGRASP_API_KEYS_FILE), so its configuration holds nothing a client could present, and a
random 256-bit key needs no slow password hash. A client sends `Authorization: Bearer <key>`. When any key is
configured, every route but the probes (/healthz, /readyz, /metrics) and the dashboard's page and static files
(dashboard.public_paths(): HTML, JS, CSS, no data) needs one, the OpenAPI document and /docs included; the page asks
for a key and its script sends it on every data request. With none configured the API is open. Each key has its own
token bucket (per orchestrator replica). A key is never logged: it is named by its entry's name, or by the first 12
hex digits of its hash.
"""
from __future__ import annotations

import hashlib
import logging
import math
import re
import secrets
import time

from fastapi import FastAPI, Request
from fastapi.responses import JSONResponse
from prometheus_client import Counter
from pydantic.json_schema import models_json_schema

from ovalgrasp.client import Busy, Unauthorized

OPEN_PATHS = frozenset({"/healthz", "/readyz", "/metrics"})  # probes: schedulers and Prometheus hold no key
ENTRY = re.compile(r"sha256:([0-9a-f]{64})(?:\s+(\S.*))?")
REFUSED = Counter("ovalgrasp_auth_refusals_total", "Requests refused by API-key checks", ["reason"])
log = logging.getLogger("ovalgrasp.orchestrator.auth")


def new_key() -> str:
    return "ovg_" + secrets.token_urlsafe(32)


def hash_key(key: str) -> str:
    """The entry to configure for `key`: `sha256:<64 hex digits>`."""
    return "sha256:" + hashlib.sha256(key.encode()).hexdigest()


def parse_entries(text: str, source: str) -> dict[str, str]:
    """Entries `sha256:<64 hex> [name]`, separated by commas or newlines, `#` starting a comment → {hex: name}.
    ValueError names the source and the entry's number, never its text (it may be a key pasted by mistake)."""
    keys = {}
    for n, entry in enumerate(re.split(r"[,\n]", text), 1):
        entry = entry.split("#", 1)[0].strip()
        if not entry:
            continue
        match = ENTRY.fullmatch(entry)
        if match is None:
            raise ValueError(f"{source}: entry {n} is not `sha256:<64 lowercase hex digits> [name]` "
                             "(store a key's hash, from `ovalgrasp api-key`, never the key)")
        keys[match.group(1)] = (match.group(2) or "").strip() or f"sha256:{match.group(1)[:12]}"
    return keys


class TokenBucket:
    """`burst` requests at once, refilled at `rate_per_s`."""

    def __init__(self, rate_per_s: float, burst: int, clock=time.monotonic):
        self.rate, self.burst, self.clock = rate_per_s, burst, clock
        self.tokens, self.stamp = float(burst), clock()

    def take(self) -> float:
        """0.0 when a request may go now (its token is taken), else the seconds until a token is back."""
        now = self.clock()
        self.tokens = min(self.burst, self.tokens + (now - self.stamp) * self.rate)
        self.stamp = now
        if self.tokens >= 1:
            self.tokens -= 1
            return 0.0
        return (1 - self.tokens) / self.rate


class ApiKeys:
    def __init__(self, names: dict[str, str], rate_per_s: float, burst: int):
        self.names = names  # sha256 hex → name
        self.rate_per_s, self.burst = rate_per_s, burst
        self.buckets = {digest: TokenBucket(rate_per_s, burst) for digest in names}

    @classmethod
    def from_settings(cls, settings) -> ApiKeys | None:
        """None when no key is configured (the API is open)."""
        names = settings.api_key_names()
        return cls(names, settings.api_key_rate_per_s, settings.api_key_burst) if names else None


def _unauthorized(detail: str, reason: str) -> JSONResponse:
    REFUSED.labels(reason).inc()
    challenge = 'Bearer realm="ovalgrasp"' + (', error="invalid_token"' if reason == "invalid" else "")
    return JSONResponse(status_code=401, content={"detail": detail}, headers={"WWW-Authenticate": challenge})


def protect(app: FastAPI, keys: ApiKeys) -> None:
    """Require a key on every route but OPEN_PATHS and the dashboard's page and files, rate-limit each key, and
    declare both in the OpenAPI document."""
    from .dashboard import public_paths  # here, not at import: the CLI's `api-key` needs none of the dashboard

    # Exact paths, not a prefix: no other path under /dashboard/static, `..` or not, is ever let through.
    open_paths = OPEN_PATHS | public_paths()

    @app.middleware("http")
    async def api_key(request: Request, call_next):
        if request.url.path in open_paths:
            return await call_next(request)
        scheme, _, key = request.headers.get("authorization", "").partition(" ")
        key = key.strip()
        if scheme.lower() != "bearer" or not key:
            log.info("refused %s %s: no API key", request.method, request.url.path)
            return _unauthorized("missing API key: send the header `Authorization: Bearer <key>`", "missing")
        # A dict lookup by digest: timing can only tell about the digest, which reveals nothing of a key.
        digest = hashlib.sha256(key.encode()).hexdigest()
        name = keys.names.get(digest)
        if name is None:
            log.info("refused %s %s: unknown API key", request.method, request.url.path)
            return _unauthorized("invalid API key", "invalid")
        wait = keys.buckets[digest].take()
        if wait:
            REFUSED.labels("rate_limited").inc()
            retry = max(1, math.ceil(wait))
            return JSONResponse(status_code=429, headers={"Retry-After": str(retry)}, content={
                "detail": f"rate limit of API key {name} ({keys.rate_per_s:g}/s, burst {keys.burst}); "
                          f"retry in {retry} s", "retry_after_s": retry})
        return await call_next(request)

    base_openapi = app.openapi

    def openapi() -> dict:
        if not app.openapi_schema:
            _document(base_openapi(), keys, open_paths)
        return app.openapi_schema

    app.openapi = openapi


def _document(doc: dict, keys: ApiKeys, open_paths: frozenset[str]) -> None:
    components = doc.setdefault("components", {})
    components.setdefault("securitySchemes", {})["ApiKey"] = {
        "type": "http", "scheme": "bearer", "description": "an API key (`ovalgrasp api-key`), as a bearer token"}
    _, defs = models_json_schema([(m, "serialization") for m in (Unauthorized, Busy)],
                                 ref_template="#/components/schemas/{model}")
    components.setdefault("schemas", {}).update(defs["$defs"])
    limit = f"this API key's rate limit ({keys.rate_per_s:g} requests/s, burst {keys.burst})"

    def body(model: str) -> dict:
        return {"application/json": {"schema": {"$ref": f"#/components/schemas/{model}"}}}
    retry_after = {"Retry-After": {"description": "seconds", "schema": {"type": "integer"}}}
    for path, operations in doc.get("paths", {}).items():
        if path in open_paths:
            continue
        for op in operations.values():
            op["security"] = [{"ApiKey": []}]
            responses = op.setdefault("responses", {})
            responses["401"] = {"description": "no API key, or not a valid one (header WWW-Authenticate)",
                                "content": body("Unauthorized")}
            if "429" in responses:
                responses["429"]["description"] += f"; or {limit}"
            else:
                responses["429"] = {"description": f"{limit} exceeded; nothing was done", "headers": retry_after,
                                    "content": body("Busy")}
