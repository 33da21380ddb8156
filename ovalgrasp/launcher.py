"""Start every service as its own process on loopback ports; stop them all cleanly."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field

import httpx

STAGE_MODULES = {"decomposer": "llm_decomposer.server", "segmenter": "segmenter.server",
                 "proposer": "grasp_proposer.server", "scorer": "scorer.server"}


@dataclass
class Cluster:
    processes: dict[str, subprocess.Popen] = field(default_factory=dict)
    addresses: dict[str, str] = field(default_factory=dict)
    url: str = ""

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

    def kill_stage(self, name: str) -> None:
        p = self.processes[name]
        p.kill()
        p.wait()


def start_cluster(http_port: int = 0, host: str = "127.0.0.1", startup_timeout: float = 60.0,
                  log_to: int | None = subprocess.DEVNULL) -> Cluster:
    """Four stage servers on free ports, then the orchestrator pointing at them; waits for /readyz."""
    import socket
    env = dict(os.environ)
    cluster = Cluster()
    try:
        for name, module in STAGE_MODULES.items():
            p = subprocess.Popen([sys.executable, "-m", module, "--port", "0", "--host", host],
                                 stdout=subprocess.PIPE, stderr=log_to, env=env, text=True)
            cluster.processes[name] = p
        for name, p in cluster.processes.items():
            line = p.stdout.readline()
            if not line:
                raise RuntimeError(f"stage {name} exited during start-up (code {p.wait()})")
            cluster.addresses[name] = f"{host}:{json.loads(line)['port']}"
        if http_port == 0:
            with socket.socket() as s:
                s.bind((host, 0))
                http_port = s.getsockname()[1]
        env.update({f"OVALGRASP_{k.upper()}_ADDR": v for k, v in cluster.addresses.items()})
        cluster.processes["orchestrator"] = subprocess.Popen(
            [sys.executable, "-m", "orchestrator.app", "--host", host, "--port", str(http_port)],
            stdout=log_to, stderr=log_to, env=env)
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
