"""Cluster image + fruit boxes -> scores and picking order, on any backend."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from service.backends import (
    BOXES_INPUT,
    Backend,
    BackendError,
    OnnxRuntimeBackend,
    OpenVinoBackend,
    TorchScriptBackend,
    input_names,
)
from service.imageio import check_image, decode_checked, reduction
from service.preprocess import PreprocessConfig, model_inputs
from service.requests import Fruit, clip_to_image

# Used only after passing the export's parity gate against fp32 onnxruntime.
REDUCED_PRECISION = ("openvino-bf16", "onnxruntime-int8")


def int8_path(onnx_path: str | Path) -> Path:
    """Where the int8 (QDQ) model of an fp32 ONNX file lives: beside it, ``-int8`` added."""
    p = Path(onnx_path)
    return p.with_name(f"{p.stem}-int8{p.suffix}")


class ModelCardError(ValueError):
    """A weights/model.json that is missing or does not describe a usable model."""


@dataclass(frozen=True)
class ModelCard:
    name: str
    version: str
    preprocess: PreprocessConfig
    artifacts: dict  # file name per format, relative to the card's folder
    raw: dict  # the whole card
    input_names: tuple[str, ...] = input_names(False)  # the model's inputs, in order

    @property
    def needs_boxes(self) -> bool:
        """Whether the model takes the fruit boxes (fractions of the global view)."""
        return BOXES_INPUT in self.input_names

    @classmethod
    def load(cls, path: str | Path) -> ModelCard:
        path = Path(path)
        try:
            raw = json.loads(path.read_text())
            card = cls(
                name=str(raw["name"]),
                version=str(raw["version"]),
                preprocess=PreprocessConfig.from_dict(raw["preprocess"]),
                artifacts=dict(raw["artifacts"]),
                raw=raw,
                input_names=tuple(str(i["name"]) for i in raw["inputs"]),
            )
        except FileNotFoundError as exc:
            raise ModelCardError(f"model card {path} not found") from exc
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise ModelCardError(f"model card {path} is unreadable: {exc}") from exc
        if card.input_names not in (input_names(False), input_names(True)):
            raise ModelCardError(f"model card {path} lists unknown inputs {card.input_names}")
        return card


def dummy_inputs(
    cfg: PreprocessConfig, names: Sequence[str], batch: int = 1, n: int = 5, seed: int = 0
) -> dict[str, np.ndarray]:
    """Seeded stand-in inputs of the given names (a model card's ``input_names``): normal
    noise for the views, every slot real, and boxes of 5-50% of the view's side inside it.
    The paper's timing case is the default: one global view, five fruit, batch 1."""
    rng = np.random.default_rng(seed)
    g, loc = cfg.global_size, cfg.local_size
    xy = rng.uniform(0.0, 0.5, (batch, n, 2))
    wh = rng.uniform(0.05, 0.5, (batch, n, 2))
    arrays = {
        "global": rng.standard_normal((batch, 3, g, g), np.float32),
        "local": rng.standard_normal((batch, n, 3, loc, loc), np.float32),
        "mask": np.ones((batch, n), np.float32),
        BOXES_INPUT: np.concatenate([xy, xy + wh], -1).astype(np.float32),
    }
    return {name: arrays[name] for name in names}


def load_backend(kind: str, model_path: str | Path, threads: int = 0, spin: str = "run") -> Backend:
    if kind == "onnxruntime":
        return OnnxRuntimeBackend(model_path, intra_threads=threads, spin=spin)
    if kind == "torchscript":
        return TorchScriptBackend(model_path, threads=threads)
    if kind == "onnxruntime-int8":
        path = int8_path(model_path)
        if not path.is_file():
            raise BackendError(f"no int8 model {path} (python -m export.quantize makes it)")
        backend = OnnxRuntimeBackend(path, intra_threads=threads, spin=spin)
        backend.name = kind
        return backend
    if kind == "openvino":
        return OpenVinoBackend(model_path, "f32", threads)
    if kind == "openvino-bf16":
        return OpenVinoBackend(model_path, "bf16", threads)
    raise ValueError(f"unknown backend {kind!r}")


def _median_ms(backend: Backend, card: ModelCard, runs: int = 30) -> float:
    x = dummy_inputs(card.preprocess, card.input_names)
    for _ in range(5):
        backend.run(x)
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        backend.run(x)
        times.append(time.perf_counter() - t0)
    return float(np.median(times)) * 1e3


def auto_backend(card: ModelCard, onnx_path: Path, threads: int, spin: str = "run") -> Backend:
    """The fastest installed backend: fp32 onnxruntime, or a reduced-precision one that passed
    the parity gate recorded in the model card."""
    gates = card.raw.get("precision_gates", {})
    candidates = [OnnxRuntimeBackend(onnx_path, intra_threads=threads, spin=spin)]
    for kind in REDUCED_PRECISION:
        if not gates.get(kind, {}).get("passed"):
            continue
        try:
            candidates.append(load_backend(kind, onnx_path, threads, spin))
        except BackendError:
            continue  # not installed here
    return min(candidates, key=lambda b: _median_ms(b, card))


class Ranker:
    """Scores every fruit of a cluster; the highest score is picked first.

    A lone inference runs on ``backend`` with all its threads. While one runs, a request
    that arrives takes one of the one-thread ``lanes`` (``backend.lanes(n)``), so that at
    most ``max(1, len(lanes))`` inferences run at once and the rest wait their turn (with
    one lane or none, one at a time). On 2 cores, one-thread runs side by side do more per
    second than two-thread runs in turn, and a lone request keeps the two-thread latency
    (README, Latency)."""

    def __init__(self, card: ModelCard, backend: Backend, lanes: list[Backend] | None = None):
        takes = getattr(backend, "input_names", card.input_names)
        if tuple(takes) != card.input_names:
            raise ModelCardError(
                f"model card {card.name} {card.version} lists inputs {card.input_names}, "
                f"its {backend.name} model takes {tuple(takes)}"
            )
        self.card = card
        self.backend = backend
        self.cfg = card.preprocess
        self.lanes = list(lanes or [])
        self._free = list(self.lanes)
        self._running = 0
        self._limit = max(1, len(self.lanes))
        self._turn = threading.Condition()

    @property
    def info(self) -> dict:
        return {"name": self.card.name, "version": self.card.version, "backend": self.backend.name}

    @classmethod
    def from_files(
        cls,
        model_path: str | Path,
        card_path: str | Path | None = None,
        backend: str | None = None,
        threads: int = 0,
        lanes: int = 0,
        spin: str = "run",
    ) -> Ranker:
        model_path = Path(model_path)
        card = ModelCard.load(card_path or model_path.parent / "model.json")
        kind = backend or ("torchscript" if model_path.suffix == ".ts" else "onnxruntime")
        wanted = "torchscript" if kind == "torchscript" else "onnx"
        artifact = card.artifacts.get(wanted)
        if artifact and model_path.suffix != (".ts" if wanted == "torchscript" else ".onnx"):
            model_path = model_path.parent / artifact  # the card's file for this backend
        if kind == "auto":
            chosen = auto_backend(card, model_path, threads, spin)
        else:
            chosen = load_backend(kind, model_path, threads, spin)
        return cls(card, chosen, chosen.lanes(lanes) if lanes > 1 else [])

    def run(self, inputs: Mapping[str, np.ndarray]) -> np.ndarray:
        """The backend's scores for named ``inputs`` (``model_inputs``), on the full backend
        when nothing else runs, else on a lane."""
        with self._turn:
            while self._running >= self._limit or (self._running and not self._free):
                self._turn.wait()
            lane = self._free.pop() if self._running else None
            self._running += 1
        try:
            return (lane or self.backend).run(inputs)
        finally:
            with self._turn:
                self._running -= 1
                if lane is not None:
                    self._free.append(lane)
                self._turn.notify()

    def load_cluster(
        self,
        data: bytes,
        fruits: list[Fruit],
        cluster_box=None,
        max_bytes: int = 1 << 62,
        max_pixels: int = 1 << 62,
    ) -> tuple[np.ndarray, float, np.ndarray | None, tuple[int, int]]:
        """(BGR image, scale, clipped cluster box, (width, height)) for an encoded image.

        The header is checked once; fruit boxes (and the cluster box) are clipped to the image
        in place. A JPEG is decoded at 1/2, 1/4 or 1/8 size when every fruit crop and the
        global view stay at or above the model's input size; ``scale`` maps the caller's
        pixel coordinates to the decoded image's."""
        kind, w, h = check_image(data, max_bytes, max_pixels)
        cb = clip_to_image(fruits, cluster_box, w, h)
        side = float(max(w, h)) if cb is None else float(max(cb[2] - cb[0], cb[3] - cb[1]))
        cfg = self.cfg
        boxes = np.stack([f.box for f in fruits])
        factor = reduction(boxes, side, cfg.global_size, cfg.local_size, cfg.box_margin)
        image = decode_checked(data, kind, w, h, factor)
        return image, image.shape[1] / w, cb, (w, h)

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
