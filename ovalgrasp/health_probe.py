"""`python -m ovalgrasp.health_probe HOST:PORT`: exit 0 when the gRPC server there reports SERVING on
grpc.health.v1 (a container healthcheck; Kubernetes probes the same endpoint natively, but only in plaintext: a
stage serving TLS is probed with this command). TLS as OVALGRASP_GRPC_TLS_* say (ovalgrasp.tls)."""
from __future__ import annotations

import sys

import grpc
from grpc_health.v1 import health_pb2, health_pb2_grpc


def serving(address: str, timeout_s: float = 2.0, tls=None) -> bool:
    credentials = tls.channel_credentials() if tls is not None else None
    channel = (grpc.secure_channel(address, credentials, options=tls.channel_options()) if credentials
               else grpc.insecure_channel(address))
    with channel:
        try:
            answer = health_pb2_grpc.HealthStub(channel).Check(health_pb2.HealthCheckRequest(), timeout=timeout_s)
        except grpc.RpcError:
            return False
    return answer.status == health_pb2.HealthCheckResponse.SERVING


def main(argv: list[str] | None = None) -> int:
    from .tls import TlsSettings
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1:
        print("usage: python -m ovalgrasp.health_probe HOST:PORT", file=sys.stderr)
        return 2
    return 0 if serving(args[0], tls=TlsSettings()) else 1


if __name__ == "__main__":
    sys.exit(main())
