"""Overlapping requests run on one-thread lanes, a lone one on the full backend; never more
inferences at once than the limit, and every caller gets its own inputs' scores."""

from __future__ import annotations

import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from service.config import REPO_WEIGHTS as WEIGHTS
from service.runtime.backends import OnnxRuntimeBackend
from service.runtime.card import ModelCard
from service.runtime.ranker import Ranker


class Recorder:
    """A backend whose score is the first pixel of the global view; records who ran when."""

    def __init__(self, name: str, log: list, lock: threading.Lock, running: list, hold: float):
        self.name, self.log, self.lock, self.running, self.hold = name, log, lock, running, hold
        self.shared = (log, lock, running, hold)

    def run(self, x):
        with self.lock:
            self.running[0] += 1
            self.log.append((self.name, self.running[0]))
        time.sleep(self.hold)
        with self.lock:
            self.running[0] -= 1
        # One score per row of a batch: each cluster's own first pixel.
        return np.broadcast_to(x["global"][:, :1, 0, 0], x["mask"].shape).astype(np.float32)

    def lanes(self, n):
        return [Recorder(f"lane{i}", *self.shared) for i in range(n)]


def recording_ranker(lanes: int, hold: float = 0.05) -> tuple[Ranker, list]:
    log, lock, running = [], threading.Lock(), [0]
    full = Recorder("full", log, lock, running, hold)
    card = ModelCard.load(WEIGHTS / "model.json")
    return Ranker(card, full, full.lanes(lanes)), log


def inputs(value: float) -> dict:
    return {
        "global": np.full((1, 3, 4, 4), value, np.float32),
        "local": np.zeros((1, 2, 3, 4, 4), np.float32),
        "mask": np.ones((1, 2), np.float32),
    }


def test_a_lone_request_runs_on_the_full_backend():
    ranker, log = recording_ranker(lanes=2)
    for k in range(3):
        assert ranker.run(inputs(k))[0, 0] == k
    assert [name for name, _ in log] == ["full"] * 3


@pytest.mark.parametrize("lanes", [0, 1, 2, 3])
def test_overlapping_requests_never_exceed_the_limit_and_keep_their_own_scores(lanes):
    ranker, log = recording_ranker(lanes)
    with ThreadPoolExecutor(8) as pool:
        results = list(pool.map(lambda k: ranker.run(inputs(k))[0, 0], range(16)))
    assert results == list(range(16))  # no answer went to the wrong caller
    assert max(running for _, running in log) == max(1, lanes)
    if lanes <= 1:
        assert {name for name, _ in log} == {"full"}  # one at a time
    else:
        assert any(name.startswith("lane") for name, _ in log)
    # A lane is never used by two runs at once.
    assert ranker.scheduler.running == 0 and ranker.scheduler.idle_lanes == lanes


def test_failing_runs_give_their_lanes_back():
    ranker, _ = recording_ranker(lanes=2, hold=0.02)
    runners = [ranker.backend, *ranker.lanes]
    working = [r.run for r in runners]

    def broken(*a):
        time.sleep(0.02)
        raise RuntimeError("runtime failed")

    for r in runners:
        r.run = broken
    with ThreadPoolExecutor(4) as pool:
        futures = [pool.submit(ranker.run, inputs(k)) for k in range(8)]
    assert all(isinstance(f.exception(), RuntimeError) for f in futures)
    assert ranker.scheduler.running == 0 and ranker.scheduler.idle_lanes == 2
    for r, run in zip(runners, working, strict=True):
        r.run = run
    with ThreadPoolExecutor(4) as pool:
        assert list(pool.map(lambda k: ranker.run(inputs(k))[0, 0], range(8))) == list(range(8))


def test_onnxruntime_lanes_give_the_full_backends_scores():
    full = OnnxRuntimeBackend(WEIGHTS / "glseqnet.onnx", intra_threads=2)
    card = ModelCard.load(WEIGHTS / "model.json")
    ranker = Ranker(card, full, full.lanes(2))
    batch = [card.dummy_inputs(1, 4, seed) for seed in range(6)]
    expected = [full.run(x) for x in batch]
    with ThreadPoolExecutor(3) as pool:
        got = list(pool.map(ranker.run, batch))
    for e, r in zip(expected, got, strict=True):
        np.testing.assert_allclose(r, e, rtol=1e-5, atol=1e-5)


def test_openvino_lanes_give_the_full_backends_scores():
    pytest.importorskip("openvino")
    from service.runtime.backends import OpenVinoBackend

    full = OpenVinoBackend(WEIGHTS / "glseqnet.onnx", "f32", threads=2)
    lanes = full.lanes(2)
    card = ModelCard.load(WEIGHTS / "model.json")
    x = card.dummy_inputs(1, 3, seed=1)
    expected = full.run(x)
    with ThreadPoolExecutor(2) as pool:
        got = list(pool.map(lambda lane: lane.run(x), lanes))
    for r in got:
        np.testing.assert_allclose(r, expected, rtol=1e-4, atol=1e-4)


@pytest.mark.parametrize("max_batch", [1, 4])
def test_many_callers_all_finish_with_their_own_scores(max_batch):
    """Each waiter is woken only when it can go on: none may be left asleep."""
    from service.runtime.batching import BatchPolicy
    from service.runtime.lanes import LaneScheduler

    log, lock, running = [], threading.Lock(), [0]
    full = Recorder("full", log, lock, running, 0.002)
    sched = LaneScheduler(full, full.lanes(3), BatchPolicy(max_batch=max_batch, max_wait_s=0.001))
    results: dict[int, float] = {}

    def caller(first: int) -> None:
        for k in range(first, 400, 24):
            results[k] = float(sched.run(inputs(k))[0, 0])

    # Daemon threads: a caller left asleep fails the test instead of hanging it.
    threads = [threading.Thread(target=caller, args=(i,), daemon=True) for i in range(24)]
    for t in threads:
        t.start()
    deadline = time.monotonic() + 60
    for t in threads:
        t.join(max(0.0, deadline - time.monotonic()))
    assert not any(t.is_alive() for t in threads), "a caller was never woken"
    assert results == {k: float(k) for k in range(400)}
    assert sched.running == 0 and sched.idle_lanes == 3
    assert sched.queued > 0  # the queue was exercised
    if max_batch > 1:
        assert sched.batched > 0
