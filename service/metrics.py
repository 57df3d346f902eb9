"""Prometheus metrics of the service (text format at GET /metrics)."""

from __future__ import annotations

from prometheus_client import CollectorRegistry, Counter, Gauge, Histogram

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


class Metrics:
    def __init__(self):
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
            "glseq_active_sessions", "live picking sessions", registry=self.registry
        )
        self.fruits = Histogram(
            "glseq_fruits_per_request",
            "fruit boxes per ranking",
            buckets=(1, 2, 3, 4, 5, 6, 8, 12, 16, 24, 32, 64),
            registry=self.registry,
        )

    def observe_timing(self, timing: dict | None) -> None:
        if not timing:
            return
        for stage, ms in timing.items():
            self.stage.labels(stage).observe(ms / 1e3)
