"""Decomposer accuracy (suite tasks and unseen paraphrases) and latency (knowledge base, cache hit).

Run: .venv/bin/python bench/bench_decomposer.py [--redis-url redis://127.0.0.1:6379/0]
Correct = object and desirable set match the ground truth, and no desirable part is listed as undesirable.
"""
import argparse
import time
import uuid

import numpy as np

from llm_decomposer.core import UnknownTask
from llm_decomposer.registry import make_decomposer
from sim.paraphrases import PARAPHRASES
from sim.tasks import TASKS, VISUAL_TASKS


def accuracy(decomposer, tasks):
    correct, misses = 0, []
    for t in tasks:
        try:
            d = decomposer.decompose(t.text)
        except UnknownTask:
            misses.append((t.text, "unknown"))
            continue
        ok = d.object == t.object and set(d.desirable) == set(t.desirable) and not set(d.undesirable) & set(t.desirable)
        correct += ok
        if not ok:
            misses.append((t.text, f"{d.object}: {list(d.desirable)} / {list(d.undesirable)}"))
    return 100 * correct / len(tasks), misses


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--redis-url", default="redis://127.0.0.1:6379/0")
    args = parser.parse_args()
    kb = make_decomposer("knowledge-base")
    suite = [t for ts in TASKS.values() for t in ts] + VISUAL_TASKS
    acc_suite, _ = accuracy(kb, suite)
    acc_para, misses = accuracy(kb, PARAPHRASES)
    print(f"knowledge base: suite tasks {acc_suite:.1f}% of {len(suite)}, unseen paraphrases {acc_para:.1f}% of "
          f"{len(PARAPHRASES)}")
    for text, got in misses:
        print(f"  miss: {text!r} → {got}")
    times = []
    for t in suite:
        s = time.perf_counter()
        kb.decompose(t.text)
        times.append(time.perf_counter() - s)
    print(f"latency p50: knowledge base {1e3 * np.median(times):.2f} ms")
    cached = make_decomposer("knowledge-base", redis_url=args.redis_url)
    salt = uuid.uuid4().hex[:8]  # fresh keys, so the first pass misses
    for t in suite:
        cached.decompose_with_status(f"{t.text} {salt}")
    hits = []
    for t in suite:
        s = time.perf_counter()
        _, hit = cached.decompose_with_status(f"{t.text} {salt}")
        hits.append(time.perf_counter() - s)
        assert hit
    print(f"latency p50: Redis cache hit {1e3 * np.median(hits):.2f} ms")


if __name__ == "__main__":
    main()
