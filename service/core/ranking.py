"""Ranking one cluster image: decode it (checked, maybe reduced) and score its fruit."""

from __future__ import annotations

import time
from typing import NamedTuple, Protocol

import numpy as np

from service.core.domain import Cluster, Fruit, Limits, Ranking, ms_since
from service.runtime.imageio import check_aspect
from service.runtime.preprocess import PreprocessConfig


class Scorer(Protocol):
    """What the core needs of ``service.runtime.ranker.Ranker`` (the core's tests pass a fake)."""

    cfg: PreprocessConfig  # the model's input sizes and crop margin

    @property
    def info(self) -> dict:  # name, version, backend
        ...

    uncovered_weight: float  # the card's harvest prior (0: none), service.core.harvest

    def load_cluster(
        self, data: bytes, fruits: list[Fruit], cluster_box, max_bytes: int, max_pixels: int
    ) -> tuple[np.ndarray, float, np.ndarray | None, tuple[int, int]]: ...

    def timed_score(self, image: np.ndarray, boxes, cluster_box=None): ...


class Decoded(NamedTuple):
    image: np.ndarray  # BGR, maybe at reduced scale
    scale: float  # decoded pixels per client pixel
    cluster_box: np.ndarray | None  # clipped to the image, client pixels
    size: tuple[int, int]  # (width, height) of the image as sent
    ms: float
    framed: bool  # the client sent no cluster box: ``cluster_box`` is the frame_cluster's


def decode(
    ranker: Scorer, limits: Limits, data: bytes, fruits: list[Fruit], cluster_box
) -> Decoded:
    """The image, checked against ``limits``; fruit boxes are clipped to it in place."""
    t0 = time.perf_counter()
    check_aspect(data, limits.max_image_aspect)
    image, scale, cb, size = ranker.load_cluster(
        data, fruits, cluster_box, limits.max_image_bytes, limits.max_image_pixels
    )
    framed = cluster_box is None and cb is not None
    return Decoded(image, scale, cb, size, ms_since(t0), framed)


def score(
    ranker: Scorer,
    image: np.ndarray,
    scale: float,
    fruits: list[Fruit],
    cluster_box,
    decode_ms: float,
    t_start: float,
    origin=(0.0, 0.0),
    framed: bool = False,
) -> Ranking:
    """Scores for boxes in client pixels; ``image`` pixel = (client - origin) * scale."""
    shift = np.array([*origin, *origin], np.float64)
    boxes = (np.stack([f.box for f in fruits]) - shift) * scale
    cb = None if cluster_box is None else (np.asarray(cluster_box) - shift) * scale
    scores, pre_ms, inf_ms = ranker.timed_score(image, boxes, cb)
    timing = {
        "decode": decode_ms,
        "preprocess": round(pre_ms, 3),
        "inference": round(inf_ms, 3),
        "total": ms_since(t_start),
    }
    by_id = {f.id: float(s) for f, s in zip(fruits, scores, strict=True)}
    return Ranking(fruits, by_id, timing, image, scale, cluster_box, framed)


def rank(ranker: Scorer, limits: Limits, cluster: Cluster, t_start: float) -> Ranking:
    """What POST /rank answers: the cluster's fruit scored, on the image as decoded."""
    d = decode(ranker, limits, cluster.image, cluster.fruits, cluster.cluster_box)
    return score(
        ranker, d.image, d.scale, cluster.fruits, d.cluster_box, d.ms, t_start, framed=d.framed
    )
