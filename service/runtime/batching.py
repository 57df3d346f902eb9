"""Several clusters' model inputs as one batch, and the batch's scores back per cluster.

Each cluster's inputs are batch-first, as ``service.runtime.preprocess.model_inputs`` makes them:
global [b, 3, G, G], local [b, N, 3, L, L], mask [b, N] (and boxes [b, N, 4]). Clusters of
different N are padded to the largest N with black crops, zero boxes and mask 0. The model
never lets a padded slot reach a real one (its attention and box geometry skip mask-0 slots,
each crop is encoded alone, batch norm is frozen), so a cluster's scores in a batch are its
scores alone, within float rounding (tests/service/test_batching.py: 1e-5 on fp32 onnxruntime).

Padded crops are still encoded, so a batch only takes clusters whose padding costs little
(``BatchPolicy.max_padding``): a cluster of 1 fruit does not join one of 8.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from service.runtime.preprocess import INPUT_NAMES

GLOBAL_INPUT = INPUT_NAMES[0]  # the only input without a candidate axis
MASK_INPUT = INPUT_NAMES[2]
MAX_BATCH = 8  # requests scored in one inference
MAX_WAIT_S = 0.001  # longest a queued request waits for company after it arrived
# Batch 4 cost 2.00 ms a cluster against 2.53 alone (OpenVINO bf16, equal clusters): a 20%
# saving, which padding of more than a fifth of the real work would eat.
MAX_PADDING = 0.2


@dataclass(frozen=True)
class BatchPolicy:
    """Which queued requests the lane scheduler scores together (``service.runtime.lanes``)."""

    max_batch: int = MAX_BATCH
    max_wait_s: float = MAX_WAIT_S
    max_padding: float = MAX_PADDING  # work on padded slots over the batch's real work
    global_crops: float = 4.0  # a global view's work in fruit crops: (global / crop side)^2

    def __post_init__(self):
        if self.max_batch < 1 or self.max_wait_s < 0 or self.max_padding < 0:
            raise ValueError(f"max_batch must be >= 1, max_wait_s and max_padding >= 0: {self}")

    def joins(self, batch: Sequence[Mapping[str, np.ndarray]], x: Mapping[str, np.ndarray]) -> bool:
        """Whether ``x`` may join ``batch``: room left, and the padding stays within
        ``max_padding`` (False for inputs whose shapes are not a cluster's)."""
        if len(batch) >= self.max_batch:
            return False
        try:
            sizes = [_candidates(y) for y in (*batch, x)]
        except (KeyError, ValueError):
            return False
        n = max(k for _, k in sizes)
        real = sum(b * (self.global_crops + k) for b, k in sizes)
        padded = sum(b for b, _ in sizes) * (self.global_crops + n)
        return padded <= (1 + self.max_padding) * real


def _candidates(x: Mapping[str, np.ndarray]) -> tuple[int, int]:
    """(batch, candidates) of one caller's inputs; ValueError if its arrays disagree."""
    b, n = np.shape(x[MASK_INPUT])
    for name, a in x.items():
        want = (b,) if name == GLOBAL_INPUT else (b, n)
        if a.shape[: len(want)] != want:
            raise ValueError(f"input {name} has shape {a.shape}, the mask {(b, n)}")
    return b, n


def stack(inputs: Sequence[Mapping[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """One batch of several callers' named inputs, padded with zeros to the largest candidate
    count (each array copied once, into its place). ValueError if they do not name the same
    inputs or their shapes disagree."""
    names = tuple(inputs[0])
    if any(tuple(x) != names for x in inputs):
        raise ValueError(f"inputs name different arrays: {[tuple(x) for x in inputs]}")
    sizes = [_candidates(x) for x in inputs]
    n = max(k for _, k in sizes)
    out = {}
    for name in names:
        first = inputs[0][name]
        shape = first.shape[1:] if name == GLOBAL_INPUT else (n, *first.shape[2:])
        buf = np.zeros((sum(b for b, _ in sizes), *shape), first.dtype)
        start = 0
        for x, (b, k) in zip(inputs, sizes, strict=True):
            part = buf[start : start + b] if name == GLOBAL_INPUT else buf[start : start + b, :k]
            a = x[name]
            if a.shape != part.shape or a.dtype != buf.dtype:  # no broadcasting, no casting
                raise ValueError(
                    f"input {name} {a.dtype}{a.shape} does not stack with {first.dtype}"
                )
            part[...] = a
            start += b
        out[name] = buf
    return out


def split(scores: np.ndarray, inputs: Sequence[Mapping[str, np.ndarray]]) -> list[np.ndarray]:
    """The batch's scores [sum b, N] back as each caller's [b, n], in the order of ``inputs``."""
    out, start = [], 0
    for x in inputs:
        b, n = _candidates(x)
        out.append(scores[start : start + b, :n].copy())
        start += b
    return out
