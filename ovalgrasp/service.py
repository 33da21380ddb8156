"""gRPC plumbing shared by every stage service: server factory, health, reflection, request ids,
JSON logs, Prometheus metrics, and the one place domain errors become status codes."""
from __future__ import annotations

import asyncio
import contextvars
import functools
import json
import logging
import signal
import sys
import time
from typing import Awaitable, Callable

import grpc
from grpc_health.v1 import health, health_pb2, health_pb2_grpc
from grpc_reflection.v1alpha import reflection
from prometheus_client import Counter, Histogram, start_http_server

from .errors import InvalidInput

MAX_MESSAGE_BYTES = 64 * 1024 * 1024
GRPC_OPTIONS = [("grpc.max_receive_message_length", MAX_MESSAGE_BYTES),
                ("grpc.max_send_message_length", MAX_MESSAGE_BYTES)]

request_id_var: contextvars.ContextVar[str] = contextvars.ContextVar("request_id", default="-")

STAGE_SECONDS = Histogram("ovalgrasp_stage_duration_seconds", "Time spent in a stage's core", ["stage"],
                          buckets=(0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2, 5, 10))
STAGE_ERRORS = Counter("ovalgrasp_stage_errors_total", "Stage calls that ended in an error", ["stage", "code"])


class JsonFormatter(logging.Formatter):
    def __init__(self, service: str):
        super().__init__()
        self.service = service

    def format(self, record: logging.LogRecord) -> str:
        entry = {"ts": round(record.created, 3), "service": self.service, "severity": record.levelname,
                 "logger": record.name, "request_id": request_id_var.get(), "message": record.getMessage()}
        if record.exc_info:
            entry["exception"] = self.formatException(record.exc_info)
        return json.dumps(entry)


def configure_logging(service: str, level: int = logging.INFO) -> None:
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(JsonFormatter(service))
    root = logging.getLogger()
    root.handlers[:] = [handler]
    root.setLevel(level)


class StageError(Exception):
    """A domain error with the status it maps to."""

    def __init__(self, code: grpc.StatusCode, message: str):
        super().__init__(message)
        self.code = code


def rpc(stage: str, domain_errors: dict[type, grpc.StatusCode] | None = None):
    """Wrap an async servicer method: request id, deadline check, metrics, errors → status codes."""
    mapping = {InvalidInput: grpc.StatusCode.INVALID_ARGUMENT,  # NoSupportPlane and UnknownObject included
               **(domain_errors or {})}
    log = logging.getLogger(f"ovalgrasp.{stage}")

    def decorate(method: Callable[..., Awaitable]):
        @functools.wraps(method)
        async def wrapper(self, request, context: grpc.aio.ServicerContext):
            request_id_var.set(getattr(request, "request_id", "") or "-")
            remaining = context.time_remaining()
            if remaining is not None and remaining <= 0:
                await context.abort(grpc.StatusCode.DEADLINE_EXCEEDED, f"{stage}: deadline already passed")
            start = time.perf_counter()
            try:
                return await method(self, request, context)
            except tuple(mapping) as exc:
                code = next(c for t, c in mapping.items() if isinstance(exc, t))
                STAGE_ERRORS.labels(stage, code.name).inc()
                log.info("rejected: %s", exc)
                await context.abort(code, str(exc))
            except StageError as exc:
                STAGE_ERRORS.labels(stage, exc.code.name).inc()
                await context.abort(exc.code, str(exc))
            finally:
                STAGE_SECONDS.labels(stage).observe(time.perf_counter() - start)
                log.info("handled in %.3f s", time.perf_counter() - start)
        return wrapper
    return decorate


# Connections are closed (gracefully) after a while so that clients resolve the stage's name again and spread
# onto replicas added since (a headless Service scaled up); the grace outlasts the longest stage deadline.
SERVER_OPTIONS = [*GRPC_OPTIONS, ("grpc.max_connection_age_ms", 300_000), ("grpc.max_connection_age_grace_ms", 60_000)]


def create_server(service_name: str, full_names: list[str], add_servicers: Callable[[grpc.aio.Server], None],
                  port: int = 0, host: str = "127.0.0.1",
                  tls=None) -> tuple[grpc.aio.Server, int, health.HealthServicer]:
    """An aio server with health (NOT_SERVING until `mark_serving`), reflection and message limits; TLS on its
    port when `tls` (ovalgrasp.tls.TlsSettings) holds a certificate.

    Binds port 0 by default so tests start servers side by side.
    """
    server = grpc.aio.server(options=SERVER_OPTIONS)
    add_servicers(server)
    health_servicer = health.HealthServicer()
    health_pb2_grpc.add_HealthServicer_to_server(health_servicer, server)
    for name in ("", *full_names):
        health_servicer.set(name, health_pb2.HealthCheckResponse.NOT_SERVING)
    reflection.enable_server_reflection((*full_names, reflection.SERVICE_NAME, health.SERVICE_NAME), server)
    if tls is not None and tls.serving:
        bound = server.add_secure_port(f"{host}:{port}", tls.server_credentials())
    else:
        bound = server.add_insecure_port(f"{host}:{port}")
    logging.getLogger("ovalgrasp").info("%s listening on %s:%d (%s)", service_name, host, bound,
                                        "TLS" if tls is not None and tls.serving else "plaintext")
    return server, bound, health_servicer


def mark(health_servicer: health.HealthServicer, full_names: list[str], serving: bool) -> None:
    status = health_pb2.HealthCheckResponse.SERVING if serving else health_pb2.HealthCheckResponse.NOT_SERVING
    for name in ("", *full_names):
        health_servicer.set(name, status)


async def run_until_signalled(server: grpc.aio.Server, health_servicer, full_names: list[str],
                              grace_s: float = 5.0) -> None:
    """Serve; on SIGTERM/SIGINT report NOT_SERVING first, then stop gracefully."""
    stop = asyncio.Event()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGTERM, signal.SIGINT):
        loop.add_signal_handler(sig, stop.set)
    await server.start()
    mark(health_servicer, full_names, True)
    await stop.wait()
    mark(health_servicer, full_names, False)
    await server.stop(grace_s)


def serve_main(service: str, full_names: list[str], make_servicers: Callable[[], Callable[[grpc.aio.Server], None]],
               argv: list[str] | None = None) -> None:
    """Entry point of a stage service: `python -m <pkg>.server --port N [--metrics-port M]`."""
    import argparse
    parser = argparse.ArgumentParser(prog=f"{service}-server")
    parser.add_argument("--port", type=int, default=0)
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--metrics-port", type=int, default=0, help="Prometheus /metrics port (0 = off)")
    args = parser.parse_args(argv)
    configure_logging(service)
    from .tls import TlsSettings
    tls = TlsSettings()  # a bad TLS configuration fails here, before any model loads
    from .threads import pin_threads
    logging.getLogger("ovalgrasp").info("%s: math-library threads pinned to %d", service, pin_threads())
    if args.metrics_port:
        start_http_server(args.metrics_port, addr=args.host)

    async def main():
        adders = make_servicers()  # loads models before the port reports SERVING
        server, port, hs = create_server(service, full_names, adders, args.port, args.host, tls)
        print(json.dumps({"service": service, "port": port}), flush=True)
        await run_until_signalled(server, hs, full_names)

    asyncio.run(main())
