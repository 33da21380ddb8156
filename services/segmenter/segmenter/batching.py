"""Concurrent segment requests gathered into batches for one forward pass (GPU backends).

A bounded queue: a full queue refuses at once (RESOURCE_EXHAUSTED upstream) rather than letting
latency grow without bound. A batch closes at `max_batch` requests or `max_wait_s` after its first
request. If a batch fails, its requests are retried one by one so one bad request fails alone.
Up to `concurrency` batches run at once: 1 for a GPU model (one forward pass at a time), one per core
for a backend that segments request by request on the CPU (the geometric default), so batching never
serialises work that used to run side by side.
"""
from __future__ import annotations

import asyncio
import logging
import os
import time

from prometheus_client import Gauge, Histogram

from ovalgrasp.contracts import BatchSegmenter
from ovalgrasp.types import Segmentation, SegmentRequest

log = logging.getLogger(__name__)
QUEUE_DEPTH = Gauge("ovalgrasp_segmenter_queue_depth", "Segment requests waiting for a batch")
BATCH_SIZE = Histogram("ovalgrasp_segmenter_batch_size", "Requests per segmenter forward pass",
                       buckets=(1, 2, 4, 8, 16, 32))
QUEUE_WAIT = Histogram("ovalgrasp_segmenter_queue_wait_seconds", "Time from arrival to the start of its batch")


class QueueFull(Exception):
    pass


def run_batch(backend, requests: list[SegmentRequest]) -> list[Segmentation]:
    if isinstance(backend, BatchSegmenter):
        return backend.segment_batch(requests)
    return [backend.segment(r.frame, r.object_name, list(r.desirable), list(r.undesirable), r.attributes,
                            known_type=r.known_type, target=r.target) for r in requests]


class Batcher:
    def __init__(self, backend, max_batch: int = 8, max_wait_s: float = 0.01, max_queue: int = 64,
                 concurrency: int | None = None):
        self.backend = backend
        batched = isinstance(backend, BatchSegmenter)
        self.concurrency = concurrency or (1 if batched else max(1, os.cpu_count() or 1))
        self.max_batch, self.max_wait_s = (max_batch, max_wait_s) if batched else (1, 0.0)
        self.queue: asyncio.Queue = asyncio.Queue(max_queue)
        self.batches: list[int] = []  # sizes of recent batches (tests, logs)
        self._task: asyncio.Task | None = None

    def start(self) -> None:
        if self._task is None:
            self._task = asyncio.get_running_loop().create_task(self._run())

    async def stop(self) -> None:
        if self._task is not None:
            self._task.cancel()
            await asyncio.gather(self._task, return_exceptions=True)
            self._task = None

    async def submit(self, request: SegmentRequest) -> Segmentation:
        self.start()
        future = asyncio.get_running_loop().create_future()
        try:
            self.queue.put_nowait((request, future, time.perf_counter()))
        except asyncio.QueueFull:
            raise QueueFull(f"segmenter queue full ({self.queue.maxsize} waiting); retry later") from None
        QUEUE_DEPTH.set(self.queue.qsize())
        return await future

    async def _collect(self) -> list:
        batch = [await self.queue.get()]
        deadline = time.perf_counter() + self.max_wait_s
        while len(batch) < self.max_batch:
            remaining = deadline - time.perf_counter()
            if remaining <= 0:
                break
            try:
                batch.append(await asyncio.wait_for(self.queue.get(), remaining))
            except asyncio.TimeoutError:
                break
        QUEUE_DEPTH.set(self.queue.qsize())
        return [item for item in batch if not item[1].cancelled()]  # callers that gave up

    async def _run(self) -> None:
        slots = asyncio.Semaphore(self.concurrency)
        running: set[asyncio.Task] = set()
        try:
            while True:
                await slots.acquire()
                batch = await self._collect()
                if not batch:
                    slots.release()
                    continue
                task = asyncio.get_running_loop().create_task(self._process(batch))
                running.add(task)
                task.add_done_callback(lambda t: (running.discard(t), slots.release()))
        finally:
            for task in running:
                task.cancel()

    async def _process(self, batch: list) -> None:
        now = time.perf_counter()
        for _, _, arrived in batch:
            QUEUE_WAIT.observe(now - arrived)
        BATCH_SIZE.observe(len(batch))
        self.batches = [*self.batches[-99:], len(batch)]
        requests = [r for r, _, _ in batch]
        try:
            results = await asyncio.to_thread(run_batch, self.backend, requests)
        except Exception:
            log.warning("a batch of %d failed; running its requests one by one", len(batch))
            results = []
            for r in requests:
                try:
                    results.append((await asyncio.to_thread(run_batch, self.backend, [r]))[0])
                except Exception as exc:  # noqa: BLE001 — handed to that request's caller
                    results.append(exc)
        for (_, future, _), result in zip(batch, results):
            if future.done():
                continue
            if isinstance(result, Exception):
                future.set_exception(result)
            else:
                future.set_result(result)
