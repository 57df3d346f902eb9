"""Prometheus metrics of the service (text format at GET /metrics).

Names follow Prometheus' conventions: counters end in ``_total``, durations are histograms
in seconds ending in ``_seconds``, and ``glseq_model_info`` is an info metric (value 1) whose
labels name the model, its version, the backend and the replica, for joins
(``* on(instance) group_left(model, version) glseq_model_info``).

With ``--workers N`` every worker is a process of its own: ``python -m service`` then sets
``PROMETHEUS_MULTIPROC_DIR`` before the workers start, prometheus_client writes each worker's
values there, and whichever worker answers a scrape sums them all (its multiprocess mode),
so the counters and histograms add up over the workers. ``process_*`` metrics are then
given per worker, with a ``pid`` label."""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Iterator
from pathlib import Path

from prometheus_client import (
    CollectorRegistry,
    Counter,
    Gauge,
    Histogram,
    PlatformCollector,
    ProcessCollector,
    generate_latest,
)
from prometheus_client.core import Metric
from prometheus_client.multiprocess import MultiProcessCollector, mark_process_dead

MULTIPROC_ENV = "PROMETHEUS_MULTIPROC_DIR"

STAGE_BUCKETS = (
    0.0005,
    0.001,
    0.002,
    0.004,
    0.006,
    0.008,
    0.012,
    0.016,
    0.0226,
    0.032,
    0.05,
    0.1,
    0.25,
    0.5,
    1.0,
)
# A lane is usually free at once: the waits that matter are those behind 1 to 3 inferences.
WAIT_BUCKETS = (0.0001, 0.0005, 0.001, 0.002, 0.004, 0.008, 0.016, 0.032, 0.064, 0.128, 0.5, 2.0)


def multiprocess_dir() -> str | None:
    """The folder prometheus_client's multiprocess mode writes to, if it is on."""
    return os.environ.get(MULTIPROC_ENV) or None


class Unrecorded:
    """Stands in for Metrics on a warm-up request (service.http.warmup): it takes every metric
    call and keeps nothing."""

    def __getattr__(self, name: str) -> Unrecorded:
        return self

    def __call__(self, *args: object, **kwargs: object) -> Unrecorded:
        return self


UNRECORDED = Unrecorded()


class Metrics:
    def __init__(self):
        self.multiprocess = multiprocess_dir() is not None
        self.registry = CollectorRegistry()
        self.requests = Counter(
            "glseq_requests_total",
            "HTTP requests by route and status (499: the client went away before its answer)",
            ["route", "method", "status"],
            registry=self.registry,
        )
        self.latency = Histogram(
            "glseq_request_seconds",
            "HTTP request latency by route",
            ["route"],
            buckets=STAGE_BUCKETS,
            registry=self.registry,
        )
        self.stage = Histogram(
            "glseq_stage_seconds",
            "time per pipeline stage",
            ["stage"],
            buckets=STAGE_BUCKETS,
            registry=self.registry,
        )
        self.errors = Counter(
            "glseq_errors_total",
            "answers with a 4xx or 5xx status",
            ["route", "status"],
            registry=self.registry,
        )
        self.sessions = Gauge(
            "glseq_active_sessions",
            "live picking sessions",
            registry=self.registry,
            multiprocess_mode="mostrecent",  # every worker counts the same shared store
        )
        self.fruits = Histogram(
            "glseq_fruits_per_request",
            "fruit boxes a request ranked: /rank, a session's opening and each harvest step "
            "that ranked what is left",
            buckets=(1, 2, 3, 4, 5, 6, 8, 12, 16, 24, 32, 64),
            registry=self.registry,
        )
        self.in_flight = Gauge(
            "glseq_requests_in_flight",
            "HTTP requests being answered now",
            registry=self.registry,
            multiprocess_mode="livesum",
        )
        self.lane_wait = Histogram(
            "glseq_lane_wait_seconds",
            "time an inference waited for its turn on an inference lane (GLSEQ_LANES)",
            buckets=WAIT_BUCKETS,
            registry=self.registry,
        )
        self.model = Gauge(
            "glseq_model_info",
            "the model this replica serves (value 1): name, version, backend, replica",
            ["model", "version", "backend", "replica"],
            registry=self.registry,
            multiprocess_mode="max",
        )
        if not self.multiprocess:  # a multiprocess scrape gives them per worker instead
            ProcessCollector(registry=self.registry)
            PlatformCollector(registry=self.registry)

    def describe_model(self, info: dict, replica: str) -> None:
        self.model.labels(info["name"], info["version"], info["backend"], replica).set(1)

    def observe_timing(self, timing: dict | None) -> None:
        if not timing:
            return
        for stage, ms in timing.items():
            self.stage.labels(stage).observe(ms / 1e3)

    def exposition(self) -> bytes:
        """The text a scrape gets: this process's metrics, or every worker's, summed."""
        path = multiprocess_dir()
        if not self.multiprocess or path is None:
            return generate_latest(self.registry)
        registry = CollectorRegistry()
        MultiProcessCollector(registry, path)
        registry.register(WorkerProcesses(Path(path)))
        return generate_latest(registry)

    def close(self) -> None:
        """A worker that stops takes its share of the live gauges with it."""
        path = multiprocess_dir()
        if self.multiprocess and path is not None:
            mark_process_dead(os.getpid(), path)


_PID = re.compile(r"_(\d+)\.db$")


def _returns(pid: int) -> Callable[[], int]:
    """ProcessCollector's ``pid``: a function that gives the process id."""
    return lambda: pid


class WorkerProcesses:
    """``process_*`` metrics of every live worker that wrote to the multiprocess folder,
    each sample labelled with the worker's pid."""

    def __init__(self, path: Path):
        self.path = path

    def pids(self) -> list[int]:
        found = {int(m.group(1)) for f in self.path.glob("*.db") if (m := _PID.search(f.name))}
        return sorted(p for p in found if Path(f"/proc/{p}").is_dir())

    def collect(self) -> Iterator[Metric]:
        families: dict[str, Metric] = {}
        for pid in self.pids():
            for family in ProcessCollector(pid=_returns(pid), registry=None).collect():
                out = families.get(family.name)
                if out is None:
                    out = families[family.name] = Metric(
                        family.name, family.documentation, family.type, family.unit
                    )
                for s in family.samples:
                    out.add_sample(s.name, {**s.labels, "pid": str(pid)}, s.value)
        yield from families.values()
