"""Cluster image + fruit boxes -> scores, on any backend.

The pieces it puts together live apart: the model card (``service.runtime.card``), which
backend runs (``service.runtime.selection``), how overlapping inferences share the cores
(``service.runtime.lanes``), how an image is decoded (``service.runtime.decode``) and the
crops the model sees (``service.runtime.preprocess``)."""

from __future__ import annotations

import time
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from service.core.domain import Fruit
from service.runtime.backends import Backend
from service.runtime.batching import MAX_BATCH, MAX_PADDING, MAX_WAIT_S, BatchPolicy, stack
from service.runtime.card import ModelCard, ModelCardError
from service.runtime.decode import DecodedCluster, decode_cluster
from service.runtime.lanes import LaneScheduler
from service.runtime.preprocess import model_inputs
from service.runtime.selection import open_backend


class Ranker:
    """Scores every fruit of a cluster; the highest score is picked first. Inferences run
    on ``backend``, or on one of its one-thread ``lanes`` while another runs, and requests
    that wait for a lane are scored together, up to ``max_batch`` (``LaneScheduler``)."""

    def __init__(
        self,
        card: ModelCard,
        backend: Backend,
        lanes: list[Backend] | None = None,
        max_batch: int = MAX_BATCH,
        max_wait_s: float = MAX_WAIT_S,
        max_padding: float = MAX_PADDING,
    ):
        takes = getattr(backend, "input_names", card.input_names)
        if tuple(takes) != card.input_names:
            raise ModelCardError(
                f"model card {card.name} {card.version} lists inputs {card.input_names}, "
                f"its {backend.name} model takes {tuple(takes)}"
            )
        self.card = card
        self.backend = backend
        self.cfg = card.preprocess
        # The card's harvest prior (``service.core.harvest.uncovered_prior``), 0 without one:
        # read once, so a harvest step reads it without a call into the card.
        self.uncovered_weight = card.uncovered_weight
        crops = (self.cfg.global_size / self.cfg.local_size) ** 2  # the views' work ratio
        policy = BatchPolicy(max_batch, max_wait_s, max_padding, crops)
        self.scheduler = LaneScheduler(backend, lanes, policy)

    @property
    def lanes(self) -> list[Backend]:
        return self.scheduler.lanes

    @property
    def info(self) -> dict:
        return {
            "name": self.card.name,
            "version": self.card.version,
            "backend": self.backend.name,
            "harvest_prior": self.uncovered_weight,
        }

    @classmethod
    def from_files(
        cls,
        model_path: str | Path,
        card_path: str | Path | None = None,
        backend: str | None = None,
        threads: int = 0,
        lanes: int = 0,
        spin: str = "run",
        max_batch: int = MAX_BATCH,
        max_wait_s: float = MAX_WAIT_S,
    ) -> Ranker:
        model_path = Path(model_path)
        card = ModelCard.load(card_path or model_path.parent / "model.json")
        chosen = open_backend(card, model_path, backend, threads, spin)
        lane_list = chosen.lanes(lanes) if lanes > 1 else []
        return cls(card, chosen, lane_list, max_batch, max_wait_s)

    def run(self, inputs: Mapping[str, np.ndarray]) -> np.ndarray:
        """The backend's scores for named ``inputs`` (``model_inputs``)."""
        return self.scheduler.run(inputs)

    def load_cluster(
        self,
        data: bytes,
        fruits: list[Fruit],
        cluster_box=None,
        max_bytes: int = 1 << 62,
        max_pixels: int = 1 << 62,
    ) -> DecodedCluster:
        """(BGR image, scale, clipped cluster box, (width, height)) for an encoded image, as
        ``decode_cluster`` decodes it for this model."""
        return decode_cluster(data, fruits, self.cfg, cluster_box, max_bytes, max_pixels)

    def timed_score(self, image: np.ndarray, boxes, cluster_box=None):
        """(scores [N], preprocess ms, inference ms) for the N boxes of one BGR image."""
        t0 = time.perf_counter()
        inputs = self.inputs(image, boxes, cluster_box)
        t1 = time.perf_counter()
        scores = self.run(inputs)[0]
        t2 = time.perf_counter()
        return scores, (t1 - t0) * 1e3, (t2 - t1) * 1e3

    def inputs(self, image: np.ndarray, boxes, cluster_box=None) -> dict[str, np.ndarray]:
        """The model's named inputs (those its card lists) for the N boxes of one BGR image."""
        return model_inputs(image, boxes, self.cfg, cluster_box, self.card.needs_boxes)

    def score(self, image: np.ndarray, boxes, cluster_box=None) -> np.ndarray:
        """float32 scores [N] for the N boxes of one BGR image."""
        return self.timed_score(image, boxes, cluster_box)[0]

    def warm_up(self, runs: int) -> None:
        size = self.cfg.global_size * 2
        image = np.full((size, size, 3), 127, np.uint8)
        boxes = np.array([[10, 10, 70, 70]] * 5, np.float64)
        for _ in range(runs):
            self.score(image, boxes)
        inputs = self.inputs(image, boxes)
        for lane in self.lanes:  # a lane's first run is slow too
            for _ in range(runs):
                lane.run(inputs)
        if self.scheduler.policy.max_batch > 1:  # so is a batch's (OpenVINO meets a new shape)
            pair = stack([inputs, self.inputs(image, boxes[:3])])
            for runner in [self.backend, *self.lanes]:
                runner.run(pair)
