"""Picking heuristics that see only what the service sees: the image and the fruit boxes.

Each takes a BGR image and boxes [N, 4] and returns scores [N] (higher = pick earlier), so
they are judged by the same metrics as the model.
"""

from __future__ import annotations

import zlib
from collections.abc import Callable

import numpy as np


def _boxes(boxes) -> np.ndarray:
    return np.asarray(boxes, dtype=np.float64).reshape(-1, 4)


def centre_patch(image: np.ndarray, box) -> np.ndarray:
    """The central half (in width and height) of ``box`` in ``image``: the fruit's own skin,
    least of it a neighbour's or the background."""
    x1, y1, x2, y2 = box
    w, h = x2 - x1, y2 - y1
    return image[
        max(0, int(y1 + h / 4)) : max(1, int(y2 - h / 4)),
        max(0, int(x1 + w / 4)) : max(1, int(x2 - w / 4)),
    ]


def overlaps(boxes) -> np.ndarray:
    """[N, N] intersection areas of each pair of boxes, 0 on the diagonal."""
    b = _boxes(boxes)
    ix = np.clip(
        np.minimum(b[:, None, 2], b[None, :, 2]) - np.maximum(b[:, None, 0], b[None, :, 0]), 0, None
    )
    iy = np.clip(
        np.minimum(b[:, None, 3], b[None, :, 3]) - np.maximum(b[:, None, 1], b[None, :, 1]), 0, None
    )
    inter = ix * iy
    np.fill_diagonal(inter, 0)
    return inter


def random_order(image: np.ndarray, boxes, seed: int = 0) -> np.ndarray:
    """Random scores, seeded by the boxes so that a state always gets the same draw but the
    order fruit are listed in does not decide which wins."""
    b = _boxes(boxes)
    return np.random.default_rng([seed, zlib.crc32(np.round(b, 1).tobytes())]).random(len(b))


def lowest_first(image: np.ndarray, boxes) -> np.ndarray:
    """The fruit hanging lowest (largest bottom edge) first."""
    return _boxes(boxes)[:, 3]


def largest_first(image: np.ndarray, boxes) -> np.ndarray:
    """The largest box first: the fruit nearest the camera."""
    b = _boxes(boxes)
    return (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])


def reddest_first(image: np.ndarray, boxes) -> np.ndarray:
    """The fruit whose central half is reddest (mean R - G) first."""
    out = []
    for box in _boxes(boxes):
        patch = centre_patch(image, box).astype(np.float64)
        out.append(float((patch[..., 2] - patch[..., 1]).mean()) if patch.size else 0.0)
    return np.array(out)


def outermost_first(image: np.ndarray, boxes) -> np.ndarray:
    """The fruit farthest from the centroid of all box centres first."""
    b = _boxes(boxes)
    c = np.stack([(b[:, 0] + b[:, 2]) / 2, (b[:, 1] + b[:, 3]) / 2], 1)
    return np.linalg.norm(c - c.mean(0), axis=1)


def least_overlap_first(image: np.ndarray, boxes) -> np.ndarray:
    """The fruit whose box overlaps the other boxes least (as a fraction of its area) first."""
    b = _boxes(boxes)
    area = np.maximum((b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1]), 1e-9)
    return -overlaps(b).sum(1) / area


BASELINES: dict[str, Callable[[np.ndarray, np.ndarray], np.ndarray]] = {
    "random": random_order,
    "lowest_first": lowest_first,
    "largest_first": largest_first,
    "reddest_first": reddest_first,
    "outermost_first": outermost_first,
    "least_overlap_first": least_overlap_first,
}
