"""The orchestrator's settings (pydantic-settings, env prefix OVALGRASP_), validated at start-up."""
from __future__ import annotations

import os
from pathlib import Path

from pydantic import Field, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from ovalgrasp.tls import TlsSettings


class OrchestratorSettings(BaseSettings):
    """Stage addresses: all four for gRPC, none for the in-process pipeline. Each is `host:port` (every address the
    name resolves to is a replica) or `ip:port,ip:port,…` (the replicas listed): see stages.stage_target."""
    # hide_input_in_errors: a start-up error never repeats what was set (a key pasted where its hash belongs)
    model_config = SettingsConfigDict(env_prefix="OVALGRASP_", hide_input_in_errors=True)
    decomposer_addr: str | None = None
    segmenter_addr: str | None = None
    proposer_addr: str | None = None
    scorer_addr: str | None = None
    decomposer_image: bool = False  # send the RGB image to the decomposer (vision-capable LLMs)
    deadline_decompose_s: float = Field(5.0, gt=0)  # raise it for a remote LLM (GPT-4o takes seconds)
    deadline_segment_s: float = Field(10.0, gt=0)
    deadline_propose_s: float = Field(15.0, gt=0)
    deadline_score_s: float = Field(5.0, gt=0)
    request_deadline_s: float = Field(30.0, gt=0)  # end to end; each stage call gets what is left of it
    # Backpressure: requests in the pipeline at once (default half the cores: segment ∥ propose take one each
    # per request) and waiting for a turn (default as many: a slot never idles, and a wait is at most about one
    # request's time); one more is answered 429 at once.
    max_concurrent: int | None = Field(None, ge=1, le=1024)
    max_queue: int | None = Field(None, ge=0, le=10_000)
    # Async jobs (orchestrator/jobs.py): a Redis Stream and a consumer group; unset URL = POST /v1/jobs is 503.
    jobs_redis_url: str | None = None  # e.g. redis://127.0.0.1:6379/0
    jobs_prefix: str = "ovalgrasp:jobs:v1:"  # every key of the job queue starts with it
    job_workers: int = Field(1, ge=0, le=64)  # workers in this process; 0 = this replica only accepts jobs
    job_min_idle_s: float = Field(10.0, gt=0)  # a job pending this long without a heartbeat is reclaimed
    job_max_attempts: int = Field(3, ge=1, le=100)  # deliveries before a job is failed for good
    job_ttl_s: int = Field(86_400, ge=1)  # payload, status, result and artifacts are kept this long
    max_backlog: int = Field(100, ge=1)  # unfinished jobs (queued + running); one more is answered 429
    jobs_redis_timeout_s: float = Field(0.5, gt=0)  # per Redis call: a down Redis is a 503 this fast
    # API keys (orchestrator/auth.py), stored as hashes only: entries `sha256:<64 hex> [name]`, separated by commas
    # or newlines, here and/or in a file (one a line, # comments). None configured = no authentication.
    api_keys: str | None = None
    api_keys_file: Path | None = None
    api_key_rate_per_s: float = Field(5.0, gt=0)  # each key's token bucket: sustained requests per second
    api_key_burst: int = Field(20, ge=1)  # and how many it may send at once
    grpc_tls: TlsSettings = Field(default_factory=TlsSettings)  # OVALGRASP_GRPC_TLS_* (ovalgrasp/tls.py)

    @model_validator(mode="after")
    def all_or_none(self):
        from .stages import stage_target
        names = ("DECOMPOSER", "SEGMENTER", "PROPOSER", "SCORER")
        addrs = [self.decomposer_addr, self.segmenter_addr, self.proposer_addr, self.scorer_addr]
        if any(addrs) and not all(addrs):
            missing = [n for n, a in zip(names, addrs) if not a]
            raise ValueError(f"set all stage addresses or none; missing OVALGRASP_{missing[0]}_ADDR")
        for name, addr in zip(names, addrs):
            if addr:
                try:
                    stage_target(addr)
                except ValueError as exc:
                    raise ValueError(f"OVALGRASP_{name}_ADDR: {exc}") from None
        self.api_key_names()  # a malformed entry or an unreadable file fails at start-up
        return self

    def api_key_names(self) -> dict[str, str]:
        """The configured keys: sha256 hex → name (empty: no authentication)."""
        from .auth import parse_entries
        names = parse_entries(self.api_keys or "", "OVALGRASP_API_KEYS")
        if self.api_keys_file is not None:
            try:
                text = self.api_keys_file.read_text()
            except OSError as exc:
                raise ValueError(f"OVALGRASP_API_KEYS_FILE: cannot read {self.api_keys_file}: "
                                 f"{exc.strerror or exc}") from None
            names.update(parse_entries(text, f"OVALGRASP_API_KEYS_FILE ({self.api_keys_file})"))
        return names

    @property
    def remote(self) -> bool:
        return bool(self.decomposer_addr)

    @property
    def concurrency(self) -> int:
        return self.max_concurrent or max(1, (os.cpu_count() or 1) // 2)

    @property
    def queue(self) -> int:
        return self.max_queue if self.max_queue is not None else self.concurrency
