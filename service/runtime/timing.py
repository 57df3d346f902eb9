"""Timing a backend on fixed inputs: what backend selection, quantization, experiments and the
benchmark (``service.bench``) all measure."""

from __future__ import annotations

import time
from collections.abc import Mapping

import numpy as np


def time_backend(backend, inputs: Mapping[str, np.ndarray], runs: int, warmup: int) -> list[float]:
    """Milliseconds of each of ``runs`` runs of ``backend`` on named ``inputs``, after
    ``warmup`` untimed runs."""
    for _ in range(warmup):
        backend.run(inputs)
    out = []
    for _ in range(runs):
        t0 = time.perf_counter()
        backend.run(inputs)
        out.append((time.perf_counter() - t0) * 1e3)
    return out


def median_ms(backend, inputs: Mapping[str, np.ndarray], runs: int, warmup: int) -> float:
    """The median of ``time_backend``."""
    return float(np.median(time_backend(backend, inputs, runs, warmup)))
