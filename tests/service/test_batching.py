"""Requests that wait for a lane are scored in one inference: each caller gets its own
scores (as if alone, on the shipped fp32 ONNX model), a failure reaches only its caller, and
a request that finds a runner free never queues."""

from __future__ import annotations

import math
import threading
import time
from concurrent.futures import Future, ThreadPoolExecutor

import numpy as np
import pytest

from service.config import REPO_WEIGHTS as WEIGHTS
from service.runtime.backends import OnnxRuntimeBackend
from service.runtime.batching import split, stack
from service.runtime.card import ModelCard
from service.runtime.ranker import Ranker

CARD = ModelCard.load(WEIGHTS / "model.json")
ATOL = 1e-5


@pytest.fixture(scope="module")
def fp32() -> OnnxRuntimeBackend:
    return OnnxRuntimeBackend(WEIGHTS / "glseqnet.onnx", intra_threads=1)


class Gated:
    """A backend that holds its first run until ``release`` is set and records the batch
    size of every run; ``poison``: a global-view value whose presence fails the run."""

    def __init__(self, inner, name: str = "full", poison: float | None = None):
        self.inner, self.name, self.input_names = inner, name, inner.input_names
        self.release, self.started = threading.Event(), threading.Event()
        self.sizes: list[int] = []
        self.starts: list[float] = []  # time.perf_counter() as each run began (after the hold)
        self.poison = poison

    def run(self, x):
        if not self.started.is_set():
            self.started.set()
            assert self.release.wait(30)
        self.starts.append(time.perf_counter())
        self.sizes.append(x["mask"].shape[0])
        if self.poison is not None and np.any(x["global"][:, 0, 0, 0] == self.poison):
            raise RuntimeError("runtime failed on this input")
        return self.inner.run(x)

    def lanes(self, n):
        """Lanes that share the hold and the record: only the first run of all is held."""
        out = [Gated(self.inner, f"lane{i}", self.poison) for i in range(n)]
        for lane in out:
            lane.release, lane.started, lane.sizes = self.release, self.started, self.sizes
            lane.starts = self.starts
        return out


def clusters(ns, seed: int = 0) -> list[dict]:
    """Different clusters: one per candidate count in ``ns``, each its own seed."""
    return [CARD.dummy_inputs(1, n, seed=seed + i) for i, n in enumerate(ns)]


def wait_until(test, timeout: float = 30.0) -> None:
    deadline = time.monotonic() + timeout
    while not test():
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.001)


def queue_behind_a_blocked_run(ranker: Ranker, gated: Gated, batch: list[dict]):
    """Starts one run that holds the only runner, queues ``batch`` behind it, then lets it
    go: the futures of the blocked run and of each queued caller."""
    pool = ThreadPoolExecutor(len(batch) + 1)
    first = pool.submit(ranker.run, CARD.dummy_inputs(1, 2, seed=99))
    assert gated.started.wait(30)
    futures: list[Future] = []
    for k, x in enumerate(batch):
        futures.append(pool.submit(ranker.run, x))
        wait_until(lambda k=k: ranker.scheduler.queued == k + 1)  # FIFO, in this order
    gated.release.set()
    pool.shutdown(wait=True)
    return first, futures


def test_stacked_clusters_of_different_sizes_score_as_alone(fp32):
    xs = clusters([1, 3, 5, 8, 2, 32])
    alone = [fp32.run(x) for x in xs]
    together = split(fp32.run(stack(xs)), xs)
    for a, t in zip(alone, together, strict=True):
        assert t.shape == a.shape
        np.testing.assert_allclose(t, a, rtol=0, atol=ATOL)


def test_stack_refuses_inputs_it_would_broadcast_or_cast():
    x = clusters([2])[0]
    one_pixel = dict(x, local=np.ascontiguousarray(x["local"][..., :1, :1]))
    for bad in (one_pixel, dict(x, local=x["local"].astype(np.float64))):
        with pytest.raises(ValueError, match="does not stack"):
            stack([x, bad])


def test_queued_callers_are_scored_in_one_inference_each_with_its_own_scores(fp32):
    gated = Gated(fp32)
    ranker = Ranker(CARD, gated, max_batch=8, max_wait_s=0.0, max_padding=math.inf)
    xs = clusters([4, 1, 6, 3])
    first, futures = queue_behind_a_blocked_run(ranker, gated, xs)
    assert gated.sizes == [1, 4]  # the blocked run, then the four queued in one
    assert ranker.scheduler.batched == 1
    first.result()
    for x, f in zip(xs, futures, strict=True):
        np.testing.assert_allclose(f.result(), fp32.run(x), rtol=0, atol=ATOL)


def test_a_batch_never_exceeds_max_batch(fp32):
    gated = Gated(fp32)
    ranker = Ranker(CARD, gated, max_batch=3, max_wait_s=0.0, max_padding=math.inf)
    xs = clusters([2, 5, 1, 4, 3])
    _, futures = queue_behind_a_blocked_run(ranker, gated, xs)
    assert gated.sizes == [1, 3, 2]
    for x, f in zip(xs, futures, strict=True):
        np.testing.assert_allclose(f.result(), fp32.run(x), rtol=0, atol=ATOL)


def test_a_small_cluster_does_not_join_a_batch_it_would_pad_past_the_limit(fp32):
    """8 and 7 fruit batch together (4% of the work padded); 1 fruit beside 8 would make
    its batch spend 29% more on padded crops than on real ones, past the 20% default."""
    gated = Gated(fp32)
    ranker = Ranker(CARD, gated, max_wait_s=0.0)
    xs = clusters([8, 1, 7])
    _, futures = queue_behind_a_blocked_run(ranker, gated, xs)
    assert gated.sizes == [1, 2, 1]  # [8, 7] first, then the 1 that waited behind them
    for x, f in zip(xs, futures, strict=True):
        np.testing.assert_allclose(f.result(), fp32.run(x), rtol=0, atol=ATOL)


def test_many_threads_on_lanes_each_get_their_own_scores(fp32):
    full = OnnxRuntimeBackend(WEIGHTS / "glseqnet.onnx", intra_threads=2)
    ranker = Ranker(CARD, full, full.lanes(2), max_batch=4)
    xs = clusters([1 + k % 7 for k in range(24)], seed=7)
    with ThreadPoolExecutor(8) as pool:
        got = list(pool.map(ranker.run, xs))
    for x, g in zip(xs, got, strict=True):
        np.testing.assert_allclose(g, fp32.run(x), rtol=0, atol=ATOL)
    assert ranker.scheduler.running == 0 and ranker.scheduler.idle_lanes == 2


def test_a_backend_error_on_one_input_fails_only_its_caller(fp32):
    gated = Gated(fp32, poison=99.0)
    ranker = Ranker(CARD, gated, max_wait_s=0.0)
    xs = clusters([3, 2, 4])
    xs[1]["global"][0, 0, 0, 0] = 99.0
    _, futures = queue_behind_a_blocked_run(ranker, gated, xs)
    with pytest.raises(RuntimeError, match="runtime failed on this input"):
        futures[1].result()
    for k in (0, 2):
        np.testing.assert_allclose(futures[k].result(), fp32.run(xs[k]), rtol=0, atol=ATOL)
    assert ranker.scheduler.batched == 0  # the batch failed; each ran alone
    assert ranker.scheduler.running == 0


def test_inputs_that_do_not_stack_fail_only_their_caller(fp32):
    gated = Gated(fp32)
    ranker = Ranker(CARD, gated, max_wait_s=0.0)
    xs = clusters([3, 2, 4])
    bad = dict(xs[1], local=np.zeros((1, 2, 3, 20, 20), np.float32))  # the wrong crop size
    _, futures = queue_behind_a_blocked_run(ranker, gated, [xs[0], bad, xs[2]])
    with pytest.raises(Exception, match=r"local|dimension|shape"):
        futures[1].result()
    for k in (0, 2):
        np.testing.assert_allclose(futures[k].result(), fp32.run(xs[k]), rtol=0, atol=ATOL)


def test_a_queued_request_waits_for_company_until_max_wait_after_its_arrival(fp32):
    """Queued alone behind a run, a request that then finds the runner free waits for others
    to join until ``max_wait_s`` after it arrived, not after the runner freed, and then goes
    alone. The run ahead holds the runner 1.5 s of the 2 s: the request starts about 0.5 s
    after the release (2 s after it, if the wait counted from the release)."""
    gated = Gated(fp32)
    ranker = Ranker(CARD, gated, max_batch=8, max_wait_s=2.0)
    with ThreadPoolExecutor(2) as pool:
        first = pool.submit(ranker.run, CARD.dummy_inputs(1, 2, seed=99))
        assert gated.started.wait(30)
        x = CARD.dummy_inputs(1, 3, seed=5)
        arrived = time.perf_counter()
        queued = pool.submit(ranker.run, x)
        wait_until(lambda: ranker.scheduler.queued == 1)
        time.sleep(max(0.0, arrived + 1.5 - time.perf_counter()))
        released = time.perf_counter()
        gated.release.set()  # the runner frees; the batch has room for 7 more
        np.testing.assert_allclose(queued.result(30), fp32.run(x), rtol=0, atol=ATOL)
        first.result(30)
    assert gated.sizes[:2] == [1, 1]
    assert gated.starts[1] - arrived >= 2.0
    assert gated.starts[1] - released < 1.25, gated.starts[1] - released


def test_a_full_batch_goes_without_waiting_out_max_wait(fp32):
    """With as many queued as ``max_batch``, the batch starts as soon as a runner frees,
    long before a 30 s ``max_wait_s``."""
    gated = Gated(fp32)
    ranker = Ranker(CARD, gated, max_batch=3, max_wait_s=30.0, max_padding=math.inf)
    xs = clusters([2, 4, 3])
    t0 = time.perf_counter()
    _, futures = queue_behind_a_blocked_run(ranker, gated, xs)
    assert gated.sizes == [1, 3] and gated.starts[1] - t0 < 10.0
    for x, f in zip(xs, futures, strict=True):
        np.testing.assert_allclose(f.result(), fp32.run(x), rtol=0, atol=ATOL)


def test_a_lone_request_never_queues(fp32):
    ranker = Ranker(CARD, fp32, max_wait_s=10.0)  # a wait it would notice, if it took one
    waits: list[float] = []
    ranker.scheduler.on_wait = waits.append
    for x in clusters([1, 5, 3]):
        np.testing.assert_allclose(ranker.run(x), fp32.run(x), rtol=0, atol=ATOL)
    assert ranker.scheduler.queued == 0 and ranker.scheduler.batched == 0
    assert len(waits) == 3


def test_a_request_that_finds_a_lane_free_does_not_queue(fp32):
    gated = Gated(fp32)
    ranker = Ranker(CARD, gated, gated.lanes(2), max_wait_s=10.0)
    with ThreadPoolExecutor(2) as pool:
        first = pool.submit(ranker.run, CARD.dummy_inputs(1, 2))
        assert gated.started.wait(30)  # the full backend is held
        x = CARD.dummy_inputs(1, 4, seed=3)
        np.testing.assert_allclose(pool.submit(ranker.run, x).result(30), fp32.run(x), atol=ATOL)
        gated.release.set()
        first.result(30)
    assert ranker.scheduler.queued == 0


def test_scheduler_settings_are_checked(fp32):
    for bad in ({"max_batch": 0}, {"max_wait_s": -1.0}, {"max_padding": -0.5}):
        with pytest.raises(ValueError, match="max_batch must be >= 1"):
            Ranker(CARD, fp32, **bad)
