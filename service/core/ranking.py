"""Ranking one cluster image: decode it (checked, maybe reduced) and score its fruit.

``rank`` does both in one call, each stage entered once: the decode in
``service.runtime.decode`` (it needs only the model's preprocess config), then the model
through the ranker (``Scorer``). ``score`` scores boxes on an image already decoded: a
session's working image."""

from __future__ import annotations

import time
from typing import Protocol

import numpy as np

from service.core.domain import Cluster, Fruit, Limits, Ranking, Timing, ms_since
from service.core.errors import BadInput
from service.runtime.decode import decode_cluster
from service.runtime.preprocess import PreprocessConfig


class Scorer(Protocol):
    """What the core needs of ``service.runtime.ranker.Ranker`` (the core's tests pass a fake)."""

    cfg: PreprocessConfig  # the model's input sizes and crop margin
    uncovered_weight: float  # the card's harvest prior (0: none), service.core.harvest

    @property
    def info(self) -> dict:  # name, version, backend
        ...

    def timed_score(self, image: np.ndarray, boxes, cluster_box=None): ...


def rank(
    ranker: Scorer,
    limits: Limits,
    cluster: Cluster,
    t_start: float,
    size: list[int] | None = None,
) -> Ranking:
    """The cluster's fruit scored on its image as decoded, checked against ``limits``; fruit
    boxes are clipped to it in place. What POST /rank answers, and a session's photos. With
    ``size`` (a harvest step's new photo sent without fruit, which keep the last photo's
    boxes), BadInput unless the image has that size, before the model runs."""
    t0 = time.perf_counter()
    image, scale, cb, sent = decode_cluster(
        cluster.image,
        cluster.fruits,
        ranker.cfg,
        cluster.cluster_box,
        limits.max_image_bytes,
        limits.max_image_pixels,
        limits.max_image_aspect,
    )
    framed = cluster.cluster_box is None and cb is not None
    decode_ms = ms_since(t0)
    if size is not None and list(sent) != size:
        raise BadInput("fruits: required when the new image has another size")
    scores, timing = score(ranker, image, scale, cluster.fruits, cb, decode_ms, t_start)
    return Ranking(cluster.fruits, scores, timing, image, scale, cb, sent, framed)


def score(
    ranker: Scorer,
    image: np.ndarray,
    scale: float,
    fruits: list[Fruit],
    cluster_box,
    decode_ms: float,
    t_start: float,
    origin=(0.0, 0.0),
) -> tuple[dict[str, float], Timing]:
    """(score by fruit id, timing) for boxes in client pixels; ``image`` pixel = (client -
    origin) * scale."""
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
    return {f.id: float(s) for f, s in zip(fruits, scores, strict=True)}, timing
