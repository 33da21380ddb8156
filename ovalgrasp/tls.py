"""Optional TLS on gRPC between the orchestrator and the stages (env OVALGRASP_GRPC_TLS_*); off when nothing is set.

One set of variables serves both ends, so `ovalgrasp up` (one environment for every process) and one pod per
service (each its own) configure it the same way:
- a stage server serves TLS on its port when `cert` and `key` are set;
- the orchestrator (and `ovalgrasp.health_probe`) speaks TLS when `ca` is set, verifying every stage against it,
  and presents `cert`/`key` as its client certificate when they are set;
- `require_client_cert`: stage servers accept only clients whose certificate `ca` signed (mutual TLS).
"""
from __future__ import annotations

from pathlib import Path

import grpc
from pydantic import model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict


class TlsSettings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="OVALGRASP_GRPC_TLS_")
    cert: Path | None = None  # PEM certificate chain of this process
    key: Path | None = None  # its PEM private key
    ca: Path | None = None  # PEM bundle of the CA(s) that sign the peers' certificates
    require_client_cert: bool = False
    server_name: str | None = None  # the name the stages' certificates hold, when not the host of their address

    @model_validator(mode="after")
    def _check(self):
        if (self.cert is None) != (self.key is None):
            raise ValueError("set OVALGRASP_GRPC_TLS_CERT and OVALGRASP_GRPC_TLS_KEY together")
        if self.require_client_cert and self.ca is None:
            raise ValueError("OVALGRASP_GRPC_TLS_REQUIRE_CLIENT_CERT needs OVALGRASP_GRPC_TLS_CA (who signs clients)")
        for name in ("cert", "key", "ca"):
            path = getattr(self, name)
            if path is not None and not path.is_file():
                raise ValueError(f"OVALGRASP_GRPC_TLS_{name.upper()}: {path} is not a readable file")
        return self

    @property
    def serving(self) -> bool:
        return self.cert is not None

    def server_credentials(self) -> grpc.ServerCredentials:
        ca = self.ca.read_bytes() if self.require_client_cert else None
        return grpc.ssl_server_credentials([(self.key.read_bytes(), self.cert.read_bytes())], root_certificates=ca,
                                           require_client_auth=self.require_client_cert)

    def channel_credentials(self) -> grpc.ChannelCredentials | None:
        """None when TLS is off on the client side (no `ca`)."""
        if self.ca is None:
            return None
        own = (self.key.read_bytes(), self.cert.read_bytes()) if self.cert is not None else (None, None)
        return grpc.ssl_channel_credentials(self.ca.read_bytes(), *own)

    def channel_options(self) -> list[tuple[str, str]]:
        return [("grpc.ssl_target_name_override", self.server_name)] if self.ca and self.server_name else []
