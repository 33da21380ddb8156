"""Concurrent clients against the HTTP API: statuses, successful throughput, latency of successes and of 429s,
beside one client alone in the same run.

Run: .venv/bin/python bench/bench_load.py [--clients 16] [--seconds 60] [--url http://127.0.0.1:8080]
Without --url it starts every stage as its own process on loopback (as `ovalgrasp up` does). Each client posts
the bundled scene in a loop; after a 429 it waits for Retry-After (at most 1 s here, so that the clients keep
the server at capacity) and posts again.
"""
import argparse
import json
import threading
import time
from collections import Counter

import httpx
import numpy as np

from ovalgrasp.sample import sample_form


def post_until(url: str, stop: float, record) -> None:
    """One client: posts the bundled scene to POST /v1/grasp until `stop` (monotonic), calling record(start, end,
    status) after each answer; after a 429 it waits for Retry-After (at most 1 s, so that the clients keep the
    server at capacity). bench_faults' sync clients are these too."""
    data, files = sample_form()
    with httpx.Client(timeout=120) as http:
        while time.monotonic() < stop:
            start = time.monotonic()
            try:
                r = http.post(f"{url}/v1/grasp", data=data, files=files)
                status = r.status_code
            except httpx.HTTPError as exc:
                status, r = type(exc).__name__, None
            record(start, time.monotonic(), status)
            if status == 429:
                time.sleep(min(1.0, float(r.headers.get("Retry-After", 1))))


def run_clients(url: str, clients: int, seconds: float) -> dict:
    statuses, ok_s, busy_s = Counter(), [], []
    lock = threading.Lock()
    stop = time.monotonic() + seconds

    def record(start, end, status):
        with lock:
            statuses[status] += 1
            (ok_s if status == 200 else busy_s if status == 429 else []).append(end - start)

    threads = [threading.Thread(target=post_until, args=(url, stop, record)) for _ in range(clients)]
    began = time.monotonic()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    wall = time.monotonic() - began

    def pct(values, q):
        return round(float(np.percentile(values, q)), 3) if values else None
    return {"clients": clients, "seconds": round(wall, 1), "statuses": dict(statuses),
            "throughput_ok_per_s": round(len(ok_s) / wall, 3), "ok_p50_s": pct(ok_s, 50), "ok_p99_s": pct(ok_s, 99),
            "busy_p50_s": pct(busy_s, 50), "busy_p99_s": pct(busy_s, 99),
            "busy_max_s": round(max(busy_s), 3) if busy_s else None}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--clients", type=int, default=16)
    parser.add_argument("--seconds", type=float, default=60)
    parser.add_argument("--url")
    args = parser.parse_args()
    cluster = None
    if not args.url:
        from ovalgrasp.launcher import start_cluster
        cluster = start_cluster()
        args.url = cluster.url
    try:
        data, files = sample_form()
        httpx.post(f"{args.url}/v1/grasp", data=data, files=files, timeout=120)  # warm
        single = run_clients(args.url, 1, args.seconds)
        loaded = run_clients(args.url, args.clients, args.seconds)
    finally:
        if cluster:
            cluster.stop()
    print(json.dumps({"single": single, "loaded": loaded}, indent=1))
    others = {s: n for s, n in loaded["statuses"].items() if s not in (200, 429)}
    print(f"{args.clients} clients × {args.seconds:.0f} s: statuses {loaded['statuses']} (other than 200/429: "
          f"{others or 'none'}); successful throughput {loaded['throughput_ok_per_s']}/s = "
          f"{loaded['throughput_ok_per_s'] / max(single['throughput_ok_per_s'], 1e-9):.2f}× one client's "
          f"{single['throughput_ok_per_s']}/s; p99 of successes {loaded['ok_p99_s']} s = "
          f"{(loaded['ok_p99_s'] or 0) / single['ok_p50_s']:.2f}× one client's p50 {single['ok_p50_s']} s; "
          f"429 answered in p50 {loaded['busy_p50_s']} s, p99 {loaded['busy_p99_s']} s, max {loaded['busy_max_s']} s")


if __name__ == "__main__":
    main()
