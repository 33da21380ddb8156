"""Start every service as its own process on loopback ports (a stage as several replicas, if asked), restart one
that dies, stop them all cleanly."""
from __future__ import annotations

import json
import logging
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

import httpx

from .host_share import SHARE_DIR_VARIABLE

STAGE_MODULES = {"decomposer": "llm_decomposer.server", "segmenter": "segmenter.server",
                 "proposer": "grasp_proposer.server", "scorer": "scorer.server"}


log = logging.getLogger("ovalgrasp.launcher")
RESTART_BACKOFF_S = (0.5, 10.0)  # first delay, cap; doubled per restart in a row
STABLE_S = 30.0  # a process up this long has recovered: its next failure starts the backoff again
# Stages sharing one host with the orchestrator run this much nicer, so that its admission control answers a 429 at
# once while every core computes for admitted requests (16 clients on 2 cores: 429 max 128 ms at equal priority).
STAGE_NICE = 5


@dataclass
class Cluster:
    """Processes by name: a stage's name (`segmenter`), or `segmenter-1`, `segmenter-2`, … for its replicas."""
    processes: dict[str, subprocess.Popen] = field(default_factory=dict)
    addresses: dict[str, str] = field(default_factory=dict)  # stage → its address setting (replicas: comma list)
    replicas: dict[str, str] = field(default_factory=dict)  # stage process → host:port
    metrics: dict[str, str] = field(default_factory=dict)  # stage process → host:port of its Prometheus /metrics
    url: str = ""
    commands: dict[str, list[str]] = field(default_factory=dict)  # how each process is restarted, on its port
    env: dict[str, str] = field(default_factory=dict)
    log_to: int | None = subprocess.DEVNULL
    restarts: dict[str, int] = field(default_factory=dict)  # total, per process
    _streak: dict[str, int] = field(default_factory=dict)
    _started: dict[str, float] = field(default_factory=dict)
    _due: dict[str, float] = field(default_factory=dict)
    tabletop_share: str | None = None  # the folder this cluster's stages share their tabletop lifts in, made for them

    def supervise(self) -> None:
        """Restart any process that has exited, after a backoff, on the port it had (its clients keep their
        addresses; gRPC channels reconnect). Call it periodically; /readyz reports the gap meanwhile."""
        now = time.monotonic()
        for name, p in self.processes.items():
            if p.poll() is None:
                if now - self._started.get(name, now) > STABLE_S:
                    self._streak[name] = 0
                continue
            if name not in self._due:
                streak = self._streak.get(name, 0)
                delay = min(RESTART_BACKOFF_S[1], RESTART_BACKOFF_S[0] * 2 ** streak)
                self._due[name] = now + delay
                log.warning("%s exited with code %s; restarting in %.1f s", name, p.returncode, delay)
            if now >= self._due[name]:
                del self._due[name]
                self._streak[name] = self._streak.get(name, 0) + 1
                self.restarts[name] = self.restarts.get(name, 0) + 1
                self.processes[name] = _spawn(self.commands[name], stdout=subprocess.DEVNULL, stderr=self.log_to,
                                              env=self.env, nice=name != "orchestrator")
                self._started[name] = now
                log.warning("%s restarted (restart %d)", name, self.restarts[name])

    def stop(self, timeout: float = 10.0) -> None:
        for p in self.processes.values():
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        deadline = time.time() + timeout
        for p in self.processes.values():
            try:
                p.wait(max(0.1, deadline - time.time()))
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        if self.tabletop_share:
            shutil.rmtree(self.tabletop_share, ignore_errors=True)

    def kill_stage(self, name: str) -> None:
        p = self.processes[name]
        p.kill()
        p.wait()


def stage_command(module: str, port: int = 0, host: str = "127.0.0.1", metrics_port: int = 0) -> list[str]:
    return [sys.executable, "-m", module, "--port", str(port), "--host", host,
            *(["--metrics-port", str(metrics_port)] if metrics_port else [])]


def _spawn(command: list[str], nice: bool = True, **popen) -> subprocess.Popen:
    """A stage's process (`nice`: at STAGE_NICE), or the orchestrator's. Reniced from here once started, not with
    a preexec_fn, which may deadlock the child of a process with threads (the supervisor runs beside clients)."""
    p = subprocess.Popen(command, **popen)
    if nice:
        os.setpriority(os.PRIO_PROCESS, p.pid, os.getpriority(os.PRIO_PROCESS, 0) + STAGE_NICE)  # relative, as nice
    return p


def _free_port(host: str) -> int:
    import socket
    with socket.socket() as s:
        s.bind((host, 0))
        return s.getsockname()[1]


def start_stage(module: str, env: dict[str, str] | None = None, host: str = "127.0.0.1",
                log_to: int | None = subprocess.DEVNULL) -> tuple[subprocess.Popen, str]:
    """One stage server on a free port: (its process, host:port), once it reports the port (models loaded)."""
    p = _spawn(stage_command(module, 0, host), stdout=subprocess.PIPE, stderr=log_to, env=env, text=True)
    line = p.stdout.readline()
    if not line:
        raise RuntimeError(f"{module} exited during start-up (code {p.wait()})")
    return p, f"{host}:{json.loads(line)['port']}"


def start_cluster(http_port: int = 0, host: str = "127.0.0.1", startup_timeout: float = 60.0,
                  log_to: int | None = subprocess.DEVNULL, replicas: dict[str, int] | None = None,
                  env: dict[str, str] | None = None) -> Cluster:
    """The stage servers on free ports (`replicas`: how many of a stage, e.g. {"segmenter": 2}; one otherwise),
    each with its Prometheus /metrics on another, then the orchestrator pointing at them, balancing over a stage's
    replicas; waits for /readyz. `env`: added to this process's environment for all of them."""
    replicas = replicas or {}
    for stage, n in replicas.items():
        if stage not in STAGE_MODULES:
            raise ValueError(f"unknown stage {stage!r}; valid: {', '.join(STAGE_MODULES)}")
        if not isinstance(n, int) or not 1 <= n <= 16:
            raise ValueError(f"replicas of {stage} must be an integer from 1 to 16, got {n!r}")
    env = {**os.environ, **(env or {})}
    cluster = Cluster(env=env, log_to=log_to)
    if not env.get(SHARE_DIR_VARIABLE, "").strip():  # the stages all run here: one tabletop lift per frame
        cluster.tabletop_share = tempfile.mkdtemp(prefix="ovalgrasp-tabletops-",
                                                  dir="/dev/shm" if os.access("/dev/shm", os.W_OK) else None)
        env[SHARE_DIR_VARIABLE] = cluster.tabletop_share
    try:
        of_stage = {}  # process name → (stage, module, metrics port)
        for stage, module in STAGE_MODULES.items():
            n = replicas.get(stage, 1)
            for i in range(1, n + 1):
                name = stage if n == 1 else f"{stage}-{i}"
                metrics_port = _free_port(host)
                of_stage[name] = stage, module, metrics_port
                # all start side by side; their ports are read below
                cluster.processes[name] = _spawn(stage_command(module, 0, host, metrics_port),
                                                 stdout=subprocess.PIPE, stderr=log_to, env=env, text=True)
        for name, p in cluster.processes.items():
            line = p.stdout.readline()
            if not line:
                raise RuntimeError(f"stage {name} exited during start-up (code {p.wait()})")
            stage, module, metrics_port = of_stage[name]
            port = json.loads(line)["port"]
            cluster.replicas[name] = f"{host}:{port}"
            cluster.metrics[name] = f"{host}:{metrics_port}"
            cluster.commands[name] = stage_command(module, port, host, metrics_port)
            cluster._started[name] = time.monotonic()
        for name, (stage, _, _) in of_stage.items():
            cluster.addresses[stage] = ",".join(filter(None, [cluster.addresses.get(stage), cluster.replicas[name]]))
        if http_port == 0:
            http_port = _free_port(host)
        env.update({f"OVALGRASP_{k.upper()}_ADDR": v for k, v in cluster.addresses.items()})
        cluster.commands["orchestrator"] = [sys.executable, "-m", "orchestrator.app", "--host", host,
                                            "--port", str(http_port)]
        cluster.processes["orchestrator"] = _spawn(cluster.commands["orchestrator"], nice=False, stdout=log_to,
                                                   stderr=log_to, env=env)
        cluster._started["orchestrator"] = time.monotonic()
        cluster.url = f"http://{host}:{http_port}"
        deadline = time.time() + startup_timeout
        while time.time() < deadline:
            if cluster.processes["orchestrator"].poll() is not None:
                raise RuntimeError("orchestrator exited during start-up")
            try:
                if httpx.get(f"{cluster.url}/readyz", timeout=1.0).status_code == 200:
                    return cluster
            except httpx.HTTPError:
                pass
            time.sleep(0.2)
        raise RuntimeError(f"services not ready within {startup_timeout} s")
    except BaseException:
        cluster.stop()
        raise
