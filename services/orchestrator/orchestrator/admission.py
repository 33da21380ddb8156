"""Backpressure: at most `concurrency` requests run the pipeline at once and at most `max_queue` wait for a turn;
one more is refused on arrival (429 with the expected wait as Retry-After) instead of being admitted to time out
inside a stage while the stages keep computing for it."""
from __future__ import annotations

import asyncio
import math
import time
from contextlib import asynccontextmanager


class Overloaded(Exception):
    def __init__(self, retry_after_s: int, running: int, waiting: int):
        super().__init__(f"busy: {running} requests running and {waiting} waiting; retry in {retry_after_s} s")
        self.retry_after_s = retry_after_s


class Admission:
    def __init__(self, concurrency: int, max_queue: int):
        if concurrency < 1 or max_queue < 0:
            raise ValueError("concurrency must be ≥ 1 and max_queue ≥ 0")
        self.concurrency, self.max_queue = concurrency, max_queue
        self.running = 0
        self.waiting = 0
        self._turns = asyncio.Condition()
        self.service_s = 1.0  # running mean of a request's time in the pipeline (seeds Retry-After)

    def expected_wait_s(self) -> float:
        return (self.waiting + max(0, self.running - self.concurrency + 1)) * self.service_s / self.concurrency

    @asynccontextmanager
    async def turn(self):
        """Run the body when a slot is free; raise Overloaded at once when the queue is full."""
        if self.running >= self.concurrency and self.waiting >= self.max_queue:
            raise Overloaded(max(1, math.ceil(self.expected_wait_s())), self.running, self.waiting)
        self.waiting += 1
        try:
            async with self._turns:
                await self._turns.wait_for(lambda: self.running < self.concurrency)
                self.running += 1
        finally:
            self.waiting -= 1
        start = time.perf_counter()
        try:
            yield
        finally:
            self.service_s += 0.2 * (time.perf_counter() - start - self.service_s)
            async with self._turns:
                self.running -= 1
                self._turns.notify_all()  # a woken waiter may have been cancelled meanwhile
