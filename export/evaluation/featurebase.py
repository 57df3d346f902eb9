"""A fitted feature baseline: a pairwise logistic regression on what boxes and colours say.

What a network must beat before it earns its arithmetic. Each fruit gets a few features that
the boxes and the pixels inside them give (size, shape, position in the cluster, overlap with
its neighbours, colour); P(i before j) = sigmoid(w . (f_i - f_j)), fitted on annotated pairs
with an L2 penalty, so a fruit's score is w . f_i and the order is by score, like the model's.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from export.evaluation.baselines import centre_patch, overlaps

FEATURES = (
    "area",  # box area / cluster image area
    "log_area",
    "log_aspect",  # log(w / h)
    "area_rank",  # 0 smallest .. 1 largest in the cluster
    "cx",  # box centre, 0..1 of the image width
    "cy",
    "bottom",  # bottom edge, 0..1 of the image height
    "from_centroid",  # distance of the centre from the centroid, in mean box sides
    "overlap",  # share of the box covered by other boxes (summed)
    "max_overlap",  # largest share of the box covered by one other box
    "touches_edge",  # 1 where the box meets the image border (cut off by the crop)
    "redness",  # mean R - G of the central half, 0..1
    "redness_rank",  # 0 least red .. 1 reddest in the cluster
    "brightness",  # mean of the central half, 0..1
)


def _rank01(v: np.ndarray) -> np.ndarray:
    if len(v) < 2:
        return np.zeros_like(v)
    return np.argsort(np.argsort(v, kind="stable"), kind="stable") / (len(v) - 1)


def fruit_features(image: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """[N, len(FEATURES)] for the N boxes (x1 y1 x2 y2 px) of one BGR cluster image."""
    b = np.asarray(boxes, np.float64).reshape(-1, 4)
    h, w = image.shape[:2]
    bw, bh = np.maximum(b[:, 2] - b[:, 0], 1e-6), np.maximum(b[:, 3] - b[:, 1], 1e-6)
    area = bw * bh
    cx, cy = (b[:, 0] + b[:, 2]) / 2, (b[:, 1] + b[:, 3]) / 2
    side = np.sqrt(area.mean())
    share = overlaps(b) / area[:, None]
    edge = (b[:, 0] <= 1) | (b[:, 1] <= 1) | (b[:, 2] >= w - 1) | (b[:, 3] >= h - 1)
    patches = [centre_patch(image, box).reshape(-1, 3).astype(np.float64) for box in b]
    red = np.array([(p[:, 2] - p[:, 1]).mean() / 255 if len(p) else 0.0 for p in patches])
    bright = np.array([p.mean() / 255 if len(p) else 0.0 for p in patches])
    cols = [
        area / (w * h),
        np.log(area / (w * h)),
        np.log(bw / bh),
        _rank01(area),
        cx / w,
        cy / h,
        b[:, 3] / h,
        np.hypot(cx - cx.mean(), cy - cy.mean()) / side,
        share.sum(1),
        share.max(1) if len(b) > 1 else np.zeros(len(b)),
        edge.astype(np.float64),
        red,
        _rank01(red),
        bright,
    ]
    return np.stack(cols, 1)


@dataclass(frozen=True)
class PairModel:
    weights: np.ndarray  # [F] on standardized features
    mean: np.ndarray  # [F]
    std: np.ndarray  # [F]

    def score(self, features: np.ndarray) -> np.ndarray:
        return ((features - self.mean) / self.std) @ self.weights


def fit_pairs(
    features: list[np.ndarray],
    pairs: list[list[tuple[int, int]]],
    l2: float = 1.0,
    steps: int = 500,
) -> PairModel:
    """Logistic regression on the differences f_first - f_second of every (first, second)
    index pair of each cluster, by Newton's method (a convex problem of a dozen weights)."""
    allf = np.concatenate(features)
    mean, std = allf.mean(0), allf.std(0) + 1e-9
    z = [(f - mean) / std for f in features]
    d = np.array([z[k][i] - z[k][j] for k, ps in enumerate(pairs) for i, j in ps]).reshape(
        -1, allf.shape[1]
    )
    w = np.zeros(allf.shape[1])
    if len(d) == 0:
        return PairModel(w, mean, std)
    # Each pair is one example labelled 1 (first before second); the symmetric copy labelled 0
    # is the same example mirrored, so the intercept stays 0 and the score is w . f.
    for _ in range(steps):
        p = 1 / (1 + np.exp(-(d @ w)))
        grad = d.T @ (p - 1) + l2 * w
        hess = (d * (p * (1 - p))[:, None]).T @ d + l2 * np.eye(len(w))
        step = np.linalg.solve(hess, grad)
        w -= step
        if np.abs(step).max() < 1e-8:
            break
    return PairModel(w, mean, std)
