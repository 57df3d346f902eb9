"""The lane scheduler: one inference at a time on the full backend, overlapping ones on
one-thread lanes, and the requests that wait for a lane scored together.

A lone inference runs on ``backend`` with all its threads. While one runs, a request that
arrives takes one of the one-thread ``lanes`` (``backend.lanes(n)``), so that at most
``max(1, len(lanes))`` inferences run at once (with one lane or none, one at a time). On 2
cores, one-thread runs side by side do more per second than two-thread runs in turn, and a
lone request keeps the two-thread latency (docs/latency.md).

Requests that find no runner free queue up. When one frees, the oldest waiting request
takes it and brings along those queued behind it, up to ``max_batch`` and as far as the
padding allows, in one inference (``service.runtime.batching``: one batch of B clusters costs less
than B runs). If fewer are queued, it waits for more until ``max_wait_s`` after its own
arrival, which has usually passed while it waited for the runner. A request that finds a
runner free never queues. If a batched run fails (a runtime error, or one caller's inputs
that do not stack), each of its requests is run alone, so that a failure reaches only the
caller it belongs to.

Every waiting request sleeps on a condition of its own (all share one lock) and is woken
only when it can go on: the head of the queue when a runner frees, or when a request joins
while it gathers a batch; a request scored in another's batch when that batch ends. At
concurrency 8 a condition shared by all woke every waiter at each of these events.
"""

from __future__ import annotations

import logging
import threading
import time
from collections import deque
from collections.abc import Callable, Mapping

import numpy as np

from service.runtime.backends import Backend
from service.runtime.batching import BatchPolicy, split, stack

log = logging.getLogger(__name__)


class _Request:
    """One caller's inputs waiting in the queue, and what its inference gave."""

    __slots__ = ("done", "error", "inputs", "scores", "t0", "wake")

    def __init__(self, inputs: Mapping[str, np.ndarray], t0: float, lock: threading.Lock):
        self.inputs, self.t0 = inputs, t0
        self.wake = threading.Condition(lock)  # this request's own wake-up, on the shared lock
        self.scores: np.ndarray | None = None
        self.error: BaseException | None = None
        self.done = False

    def result(self) -> np.ndarray:
        if self.error is not None:
            raise self.error
        assert self.scores is not None
        return self.scores


class LaneScheduler:
    def __init__(
        self,
        backend: Backend,
        lanes: list[Backend] | None = None,
        policy: BatchPolicy | None = None,
    ):
        self.backend = backend
        self.lanes = list(lanes or [])
        self.policy = policy or BatchPolicy()
        self._free = list(self.lanes)
        self._running = 0
        self._limit = max(1, len(self.lanes))
        self._queue: deque[_Request] = deque()
        self._lock = threading.Lock()
        self.queued = 0  # requests that waited in the queue, since the start
        self.batched = 0  # inferences that scored more than one request, since the start
        self.on_wait: Callable[[float], None] | None = None  # told each inference's wait, s

    @property
    def running(self) -> int:
        """Inferences running now."""
        return self._running

    @property
    def idle_lanes(self) -> int:
        return len(self._free)

    def run(self, inputs: Mapping[str, np.ndarray]) -> np.ndarray:
        """The backend's scores for named ``inputs``: at once on the full backend when nothing
        else runs, else on a free lane, else (none free) queued and scored with the requests
        queued beside it."""
        t0 = time.perf_counter()
        with self._lock:
            if not self._queue and self._can_start():
                runner = self._take()
                request = None
            else:
                request = _Request(inputs, t0, self._lock)
                self._queue.append(request)
                self.queued += 1
                if self.policy.max_batch > 1:  # the head may be gathering a batch
                    self._wake_head()
                batch, runner = self._await_turn(request)
        if request is None:
            return self._run_alone(inputs, runner, t0)
        if batch:  # this caller leads the batch; the others wait for it
            self._run_batch(batch, runner)
        return request.result()

    def _can_start(self) -> bool:
        return self._running < self._limit and (not self._running or bool(self._free))

    def _take(self) -> Backend | None:
        """A runner (None: the full backend), counted as running; under the lock."""
        lane = self._free.pop() if self._running else None
        self._running += 1
        return lane

    def _give_back(self, runner: Backend | None) -> None:
        """Under the lock."""
        self._running -= 1
        if runner is not None:
            self._free.append(runner)
        self._wake_head()

    def _wake_head(self) -> None:
        """Under the lock: the head of the queue checks whether it can go on."""
        if self._queue:
            self._queue[0].wake.notify()

    def _await_turn(self, request: _Request) -> tuple[list[_Request], Backend | None]:
        """Under the lock, until ``request`` heads the queue and a runner is free (then: the
        batch it leads and the runner) or another leader scored it (then: no batch)."""
        while not request.done:
            if self._queue and self._queue[0] is request and self._can_start():
                runner = self._take()
                deadline = request.t0 + self.policy.max_wait_s
                while len(self._queue) < self.policy.max_batch:
                    left = deadline - time.perf_counter()
                    if left <= 0:
                        break
                    request.wake.wait(left)
                batch = self._gather()
                self._wake_head()  # the next in the queue may start on another runner
                return batch, runner
            request.wake.wait()
        return [], None

    def _gather(self) -> list[_Request]:
        """The head of the queue and those behind it that ``policy`` lets join, taken out
        of the queue (the rest keep their order); under the lock."""
        batch = [self._queue.popleft()]
        for r in list(self._queue):
            if self.policy.joins([b.inputs for b in batch], r.inputs):
                batch.append(r)
                self._queue.remove(r)
        return batch

    def _waited(self, t0: float) -> None:
        if self.on_wait is not None:
            self.on_wait(time.perf_counter() - t0)

    def _run_alone(self, inputs: Mapping[str, np.ndarray], runner: Backend | None, t0: float):
        self._waited(t0)
        try:
            return (runner or self.backend).run(inputs)
        finally:
            with self._lock:
                self._give_back(runner)

    def _run_batch(self, batch: list[_Request], runner: Backend | None) -> None:
        backend = runner or self.backend
        for r in batch:
            self._waited(r.t0)
        together = False
        try:
            together = len(batch) > 1 and self._run_together(backend, batch)
            for r in [] if together else batch:
                try:
                    r.scores = backend.run(r.inputs)
                except Exception as exc:  # the caller's own failure, raised in its thread
                    r.error = exc
        finally:
            with self._lock:
                for r in batch:
                    if r.scores is None and r.error is None:  # interrupted before its run
                        r.error = RuntimeError("the batch was interrupted before this run")
                    r.done = True
                    r.wake.notify()  # the leader's own wake-up finds no one waiting
                self.batched += together
                self._give_back(runner)

    @staticmethod
    def _run_together(backend: Backend, batch: list[_Request]) -> bool:
        """Scores ``batch`` in one inference; False (nothing set) if that failed."""
        inputs = [r.inputs for r in batch]
        try:
            scores = split(backend.run(stack(inputs)), inputs)
        except Exception as exc:  # one caller's inputs or the runtime: each is run alone
            log.warning("a batch of %d failed (%s); running each request alone", len(batch), exc)
            return False
        for r, s in zip(batch, scores, strict=True):
            r.scores = s
        return True
