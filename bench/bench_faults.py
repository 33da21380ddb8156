"""Faults under load, against real processes and a real Redis: a segmenter replica SIGKILLed mid-load, and the
jobs' (and decomposer cache's) Redis restarted mid-run. Prints what the sync clients got, when the killed replica
served again, and what became of the async jobs.

Run: .venv/bin/python bench/bench_faults.py [--seconds 40] [--clients 4] [--jobs 20] [--redis redis://127.0.0.1:6379/15]
1. `kill-segmenter`: a cluster with two segmenter replicas (`start_cluster(replicas={"segmenter": 2})`), jobs on
   `--redis` under a key prefix of this run's own (deleted afterwards), supervised here as `ovalgrasp up` does.
   `--clients` sync clients post the bundled scene in a loop for `--seconds`, while `--jobs` jobs are submitted;
   segmenter-1 is SIGKILLed `--kill-at` s in. A job is lost when it is not done or failed `--job-wait` s after the
   load ends.
2. `restart-redis`: a private redis-server on a free port (append-only file, as in compose) holds the jobs (DB 0) and the
   decomposer's cache (DB 1); 2 sync clients and jobs run; it is stopped (SIGTERM) `--kill-at` s in, for
   `--outage` s, then started again on the same port. Jobs queued before the stop are gone with it (no
   persistence); the figures are the sync path during the outage, POST /v1/jobs during it, and the jobs after.
"""
import argparse
import json
import shutil
import signal
import socket
import subprocess
import tempfile
import threading
import time
import uuid
from collections import Counter
from dataclasses import dataclass, field

import httpx
import redis

from bench_load import post_until  # the same sync client
from ovalgrasp.health_probe import serving
from ovalgrasp.launcher import start_cluster
from ovalgrasp.sample import sample_form

TERMINAL = ("done", "failed")
ENV = {"OVALGRASP_REQUEST_DEADLINE_S": "60"}  # generous: 6 processes on 2 busy cores


@dataclass
class Load:
    """Sync clients and a job submitter against `url`, for `seconds`; what each request got, and when (monotonic)."""
    url: str
    clients: int
    seconds: float
    jobs: int
    sync: list = field(default_factory=list)  # (start, end, status)
    submits: list = field(default_factory=list)  # (time, status, job id or None)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def run(self) -> list[threading.Thread]:
        self.began = time.monotonic()
        self.stop = self.began + self.seconds
        threads = [threading.Thread(target=self._client, daemon=True) for _ in range(self.clients)]
        threads.append(threading.Thread(target=self._submitter, daemon=True))
        for t in threads:
            t.start()
        return threads

    def _client(self):
        post_until(self.url, self.stop, self._record)

    def _record(self, start, end, status):
        with self._lock:
            self.sync.append((start, end, status))

    def _submitter(self):
        data, files = sample_form()
        every = self.seconds / self.jobs
        with httpx.Client(timeout=60) as http:
            for i in range(self.jobs):
                time.sleep(max(0.0, self.began + i * every - time.monotonic()))
                try:
                    r = http.post(f"{self.url}/v1/jobs", data=data, files=files)
                    status, job_id = r.status_code, r.json().get("job_id") if r.status_code == 202 else None
                except httpx.HTTPError as exc:
                    status, job_id = type(exc).__name__, None
                with self._lock:
                    self.submits.append((time.monotonic(), status, job_id))

    def sync_between(self, t0: float, t1: float) -> Counter:
        """Statuses of the sync requests that were in flight at some moment of [t0, t1]."""
        return Counter(s for start, end, s in self.sync if start <= t1 and end >= t0)


def wait_jobs(url: str, ids: list[str], timeout: float) -> dict[str, dict]:
    """Each job's last state, polled until all are done or failed, or `timeout` s."""
    states: dict[str, dict] = {}
    end = time.monotonic() + timeout
    with httpx.Client(timeout=10) as http:
        while time.monotonic() < end:
            for i in ids:
                if states.get(i, {}).get("status") in TERMINAL:
                    continue
                try:
                    r = http.get(f"{url}/v1/jobs/{i}")
                    states[i] = r.json() if r.status_code == 200 else {"status": f"HTTP {r.status_code}"}
                except httpx.HTTPError as exc:
                    states[i] = {"status": type(exc).__name__}
            if all(states.get(i, {}).get("status") in TERMINAL for i in ids):
                break
            time.sleep(0.5)
    return states


def job_counts(url: str, ids: list[str], timeout: float) -> dict:
    states = wait_jobs(url, ids, timeout)
    status = Counter(states.get(i, {}).get("status") for i in ids)
    return {"submitted": len(ids), "done": status["done"], "failed": status["failed"],
            "lost": len(ids) - status["done"] - status["failed"],
            "attempts": dict(Counter(s.get("attempts") for s in states.values() if s.get("status") == "done")),
            "states": dict(status)}


def warm(url: str) -> None:
    data, files = sample_form()
    for _ in range(2):  # the first request after start-up loads lazily; the second meets the other replica
        httpx.post(f"{url}/v1/grasp", data=data, files=files, timeout=120)


def kill_segmenter(args) -> dict:
    prefix = f"bench-faults:{uuid.uuid4().hex[:8]}:"
    cluster = start_cluster(replicas={"segmenter": 2}, startup_timeout=240, env={
        **ENV, "OVALGRASP_JOBS_REDIS_URL": args.redis, "OVALGRASP_JOBS_PREFIX": prefix})
    try:
        warm(cluster.url)
        victim = "segmenter-1"
        address = cluster.replicas[victim]
        load = Load(cluster.url, args.clients, args.seconds, args.jobs)
        threads = load.run()
        killed = back = None
        while any(t.is_alive() for t in threads) or (killed and back is None and time.monotonic() - killed < 60):
            cluster.supervise()  # as `ovalgrasp up` does
            now = time.monotonic()
            if killed is None and now - load.began >= args.kill_at:
                cluster.kill_stage(victim)  # SIGKILL
                killed = time.monotonic()
            elif killed and back is None and serving(address, timeout_s=0.5):
                back = time.monotonic()
            time.sleep(0.1)
        ended = time.monotonic()
        ids = [j for _, s, j in load.submits if s == 202]
        jobs = job_counts(cluster.url, ids, args.job_wait)
        statuses = Counter(s for _, _, s in load.sync)
        return {"clients": args.clients, "seconds": round(ended - load.began, 1),
                "sync_statuses": dict(statuses),
                "sync_failed": sum(n for s, n in statuses.items() if s not in (200, 429)),
                "sync_while_down": dict(load.sync_between(killed, back or ended)),
                "back_after_s": round(back - killed, 1) if back else None, "restarts": dict(cluster.restarts),
                "job_posts": dict(Counter(s for _, s, _ in load.submits)), "jobs": jobs}
    finally:
        cluster.stop()
        r = redis.Redis.from_url(args.redis)
        for key in r.scan_iter(match=prefix + "*"):
            r.delete(key)
        r.close()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _redis_server(port: int, folder: str) -> subprocess.Popen:
    """A private redis-server on `port` with an append-only file in `folder` (as deploy/docker-compose.yml runs
    it: a restart keeps the queue), once it answers PING."""
    proc = subprocess.Popen(["redis-server", "--port", str(port), "--bind", "127.0.0.1", "--save", "",
                             "--appendonly", "yes", "--appendfsync", "everysec", "--dir", folder],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    r = redis.Redis(port=port, socket_timeout=1)
    try:
        for _ in range(200):
            try:
                r.ping()
                return proc
            except redis.ConnectionError:
                if proc.poll() is not None:
                    raise RuntimeError(f"redis-server on port {port} exited (code {proc.returncode})")
                time.sleep(0.05)
        raise RuntimeError(f"redis-server on port {port} did not answer")
    finally:
        r.close()


def restart_redis(args) -> dict:
    port = _free_port()
    folder = tempfile.mkdtemp(prefix="bench-faults-redis-")
    server = _redis_server(port, folder)
    cluster = None
    try:
        cluster = start_cluster(startup_timeout=240, env={
            **ENV, "OVALGRASP_JOBS_REDIS_URL": f"redis://127.0.0.1:{port}/0",
            "OVALGRASP_DECOMPOSER_REDIS_URL": f"redis://127.0.0.1:{port}/1"})
        warm(cluster.url)
        load = Load(cluster.url, 2, args.seconds, args.jobs)
        threads = load.run()
        down = up = None
        while any(t.is_alive() for t in threads):
            cluster.supervise()
            now = time.monotonic()
            if down is None and now - load.began >= args.kill_at:
                with load._lock:
                    before = [j for _, s, j in load.submits if s == 202]
                snapshot = wait_jobs(cluster.url, before, 0.1)  # one look at each, just before the stop
                server.send_signal(signal.SIGTERM)
                server.wait(30)
                down = time.monotonic()
            elif down and up is None and now - down >= args.outage:
                server = _redis_server(port, folder)  # the same port: every client's URL still holds
                up = time.monotonic()
            time.sleep(0.1)
        if up is None:
            raise RuntimeError("the load ended before Redis was started again: raise --seconds")
        during = Counter(s for t, s, _ in load.submits if down <= t <= up)
        after = [j for t, s, j in load.submits if s == 202 and t > up]
        statuses = Counter(s for _, _, s in load.sync)
        return {"seconds": round(time.monotonic() - load.began, 1), "outage_s": round(up - down, 1),
                "sync_statuses": dict(statuses), "sync_during_outage": dict(load.sync_between(down, up)),
                "sync_after": dict(Counter(s for start, _, s in load.sync if start > up)),
                "job_posts_before": len(before), "job_posts_during_outage": dict(during),
                "job_posts_after": dict(Counter(s for t, s, _ in load.submits if t > up)),
                "jobs_after": job_counts(cluster.url, after, args.job_wait),
                # kept by the append-only file: their states just before the stop, and once all is done
                "jobs_before": {"submitted": len(before),
                                "at_stop": dict(Counter(snapshot.get(i, {}).get("status") for i in before)),
                                "after_restart": job_counts(cluster.url, before, args.job_wait)["states"]}}
    finally:
        if cluster:
            cluster.stop()
        if server.poll() is None:
            server.kill()
            server.wait(10)
        shutil.rmtree(folder, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--scenario", choices=("all", "kill-segmenter", "restart-redis"), default="all")
    parser.add_argument("--clients", type=int, default=4)
    parser.add_argument("--seconds", type=float, default=40)
    parser.add_argument("--jobs", type=int, default=20)
    parser.add_argument("--kill-at", type=float, default=10)
    parser.add_argument("--outage", type=float, default=5)
    parser.add_argument("--job-wait", type=float, default=120)
    parser.add_argument("--redis", default="redis://127.0.0.1:6379/15")
    args = parser.parse_args()
    lines = []
    if args.scenario in ("all", "kill-segmenter"):
        k = kill_segmenter(args)
        print(json.dumps({"kill_segmenter": k}, indent=1), flush=True)
        j = k["jobs"]
        lines.append(f"kill a segmenter replica ({k['clients']} clients × {k['seconds']:.0f} s): sync statuses "
                     f"{k['sync_statuses']}, failed (not 200/429) {k['sync_failed']}; while it was down "
                     f"{k['sync_while_down']}; back serving after {k['back_after_s']} s; jobs submitted "
                     f"{j['submitted']} / done {j['done']} / failed {j['failed']} / lost {j['lost']}")
    if args.scenario in ("all", "restart-redis"):
        r = restart_redis(args)
        print(json.dumps({"restart_redis": r}, indent=1), flush=True)
        a = r["jobs_after"]
        lines.append(f"restart Redis (2 clients × {r['seconds']:.0f} s, down {r['outage_s']} s): sync during the "
                     f"outage {r['sync_during_outage']}, after {r['sync_after']}; POST /v1/jobs during the outage "
                     f"{r['job_posts_during_outage']}; jobs submitted after the restart {a['submitted']} / done "
                     f"{a['done']} / failed {a['failed']} / lost {a['lost']}; submitted before the stop "
                     f"{r['jobs_before']['submitted']} (at the stop {r['jobs_before']['at_stop']}; after the "
                     f"restart, from Redis's append-only file: {r['jobs_before']['after_restart']})")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
