"""The lane scheduler: one inference at a time on the full backend, overlapping ones on
one-thread lanes.

A lone inference runs on ``backend`` with all its threads. While one runs, a request that
arrives takes one of the one-thread ``lanes`` (``backend.lanes(n)``), so that at most
``max(1, len(lanes))`` inferences run at once and the rest wait their turn (with one lane or
none, one at a time). On 2 cores, one-thread runs side by side do more per second than
two-thread runs in turn, and a lone request keeps the two-thread latency (README, Latency).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Mapping

import numpy as np

from service.backends import Backend


class LaneScheduler:
    def __init__(self, backend: Backend, lanes: list[Backend] | None = None):
        self.backend = backend
        self.lanes = list(lanes or [])
        self._free = list(self.lanes)
        self._running = 0
        self._limit = max(1, len(self.lanes))
        self._turn = threading.Condition()
        self.on_wait: Callable[[float], None] | None = None  # told each inference's wait, s

    @property
    def running(self) -> int:
        """Inferences running now."""
        return self._running

    @property
    def idle_lanes(self) -> int:
        return len(self._free)

    def run(self, inputs: Mapping[str, np.ndarray]) -> np.ndarray:
        """The backend's scores for named ``inputs``, on the full backend when nothing else
        runs, else on a free lane (waiting for one, or for the limit, when none is)."""
        t0 = time.perf_counter()
        with self._turn:
            while self._running >= self._limit or (self._running and not self._free):
                self._turn.wait()
            lane = self._free.pop() if self._running else None
            self._running += 1
        if self.on_wait is not None:
            self.on_wait(time.perf_counter() - t0)
        try:
            return (lane or self.backend).run(inputs)
        finally:
            with self._turn:
                self._running -= 1
                if lane is not None:
                    self._free.append(lane)
                self._turn.notify()
