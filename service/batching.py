"""Several clusters' model inputs as one batch, and the batch's scores back per cluster.

Each cluster's inputs are batch-first, as ``service.preprocess.model_inputs`` makes them:
global [b, 3, G, G], local [b, N, 3, L, L], mask [b, N] (and boxes [b, N, 4]). Clusters of
different N are padded to the largest N with black crops, zero boxes and mask 0. The model
never lets a padded slot reach a real one (its attention and box geometry skip mask-0 slots,
each crop is encoded alone, batch norm is frozen), so a cluster's scores in a batch are its
scores alone, within float rounding (tests/test_batching.py: 1e-5 on fp32 onnxruntime).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from service.backends import INPUT_NAMES

GLOBAL_INPUT = INPUT_NAMES[0]  # the only input without a candidate axis
MASK_INPUT = INPUT_NAMES[2]


def _candidates(x: Mapping[str, np.ndarray]) -> tuple[int, int]:
    """(batch, candidates) of one caller's inputs; ValueError if its arrays disagree."""
    b, n = np.shape(x[MASK_INPUT])
    for name, a in x.items():
        want = (b,) if name == GLOBAL_INPUT else (b, n)
        if a.shape[: len(want)] != want:
            raise ValueError(f"input {name} has shape {a.shape}, the mask {(b, n)}")
    return b, n


def _pad(a: np.ndarray, n: int) -> np.ndarray:
    """``a`` [b, k, ...] zero-padded to [b, n, ...] (a copy only when k < n)."""
    if a.shape[1] == n:
        return a
    out = np.zeros((a.shape[0], n, *a.shape[2:]), a.dtype)
    out[:, : a.shape[1]] = a
    return out


def stack(inputs: Sequence[Mapping[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """One batch of several callers' named inputs, padded to the largest candidate count.
    ValueError if they do not name the same inputs or their shapes disagree."""
    names = tuple(inputs[0])
    if any(tuple(x) != names for x in inputs):
        raise ValueError(f"inputs name different arrays: {[tuple(x) for x in inputs]}")
    n = max(_candidates(x)[1] for x in inputs)
    return {
        name: np.concatenate(
            [x[name] if name == GLOBAL_INPUT else _pad(x[name], n) for x in inputs]
        )
        for name in names
    }


def split(scores: np.ndarray, inputs: Sequence[Mapping[str, np.ndarray]]) -> list[np.ndarray]:
    """The batch's scores [sum b, N] back as each caller's [b, n], in the order of ``inputs``."""
    out, start = [], 0
    for x in inputs:
        b, n = _candidates(x)
        out.append(scores[start : start + b, :n].copy())
        start += b
    return out
