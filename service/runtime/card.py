"""The model card (``weights/model.json``): the one contract between ``export/`` and ``service/``.

The export writes it (``ModelCard.save``), ``export.quantize`` updates it through it
(``dataclasses.replace`` then ``save``), the service reads it (``ModelCard.load``). Every
section is a dataclass; keys this code does not know (a card from a newer export) are kept
in ``extra`` and written back, so an old or new card survives load -> save.

    card = ModelCard.load("weights/model.json")
    card.preprocess.global_size, card.input_names, card.gate("onnxruntime-int8").passed
"""

from __future__ import annotations

import dataclasses
import datetime as dt
import hashlib
import json
import math
import os
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from service.runtime.backends import OUTPUT_NAMES
from service.runtime.preprocess import BOXES_INPUT, PreprocessConfig, input_names

# A field with this metadata is left out of the JSON while it is None (absent in old cards);
# every other None is written as null, as the export always has.
OMIT_NONE = {"omit_none": True}
BOXES_MEANING = "fruit boxes x1, y1, x2, y2 as fractions (0..1) of the global view"


class ModelCardError(ValueError):
    """A weights/model.json that is missing or does not describe a usable model."""


def _split(cls, d: Mapping[str, Any]) -> tuple[dict, dict]:
    """(the keys ``cls`` has fields for, every other key) of one JSON object."""
    if not isinstance(d, Mapping):
        raise TypeError(f"{cls.__name__} must be an object, not {type(d).__name__}")
    names = {f.name for f in dataclasses.fields(cls)} - {"extra"}
    known = {k: v for k, v in d.items() if k in names}
    return known, {k: v for k, v in d.items() if k not in names}


def _to_json(value: Any) -> Any:
    if dataclasses.is_dataclass(value) and hasattr(value, "to_dict"):
        return value.to_dict()
    if isinstance(value, Mapping):
        return {k: _to_json(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_to_json(v) for v in value]
    return value


def _dump(obj) -> dict:
    """A section as JSON: its fields in order, then the keys it kept in ``extra``."""
    out = {}
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if f.name.endswith("extra") or (value is None and f.metadata.get("omit_none")):
            continue
        out[f.name] = _to_json(value)
    out.update(getattr(obj, "extra", {}))
    return out


def _optional(cls, d):
    return None if d is None else cls.from_dict(d)


@dataclass(frozen=True)
class TensorSpec:
    name: str
    shape: tuple[int | str, ...]  # a string is a dynamic axis of the export
    dtype: str = "float32"
    meaning: str | None = field(default=None, metadata=OMIT_NONE)
    extra: dict = field(default_factory=dict)

    @property
    def dynamic_axes(self) -> dict[int, str]:
        return {i: d for i, d in enumerate(self.shape) if isinstance(d, str)}

    def to_dict(self) -> dict:
        return _dump(self)

    @classmethod
    def from_dict(cls, d: Mapping) -> TensorSpec:
        known, extra = _split(cls, d)
        shape = tuple(v if isinstance(v, str) else int(v) for v in known.pop("shape"))
        return cls(shape=shape, **known, extra=extra)


@dataclass(frozen=True)
class Artifacts:
    """File name per format, relative to the card's folder."""

    onnx: str
    torchscript: str | None = field(default=None, metadata=OMIT_NONE)
    checkpoint: str | None = field(default=None, metadata=OMIT_NONE)  # the weights, for --init
    onnx_int8: str | None = field(default=None, metadata=OMIT_NONE)  # export.quantize's
    # export.quantize --runtime openvino's OpenVINO IR (its weights: the .bin beside it)
    openvino_int8: str | None = field(default=None, metadata=OMIT_NONE)
    extra: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return _dump(self)

    @classmethod
    def from_dict(cls, d: Mapping) -> Artifacts:
        known, extra = _split(cls, d)
        return cls(**{k: str(v) for k, v in known.items()}, extra=extra)


@dataclass(frozen=True)
class Parity:
    """Eager PyTorch vs every exported runtime (``export.gates.parity_check``)."""

    atol: float  # largest score difference allowed
    cases: int  # input sets compared
    max_abs_diff: dict[str, float]  # per runtime, over all cases
    passed: bool
    extra: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return _dump(self)

    @classmethod
    def from_dict(cls, d: Mapping) -> Parity:
        known, extra = _split(cls, d)
        return cls(**known, extra=extra)


@dataclass(frozen=True)
class PrecisionGate:
    """A reduced-precision backend against fp32 onnxruntime on a validation set
    (``export.gates.precision_gates``); ``GLSEQ_BACKEND=auto`` uses only one that passed."""

    installed: bool
    passed: bool
    reason: str | None = field(default=None, metadata=OMIT_NONE)  # why it is not installed
    states: int | None = field(default=None, metadata=OMIT_NONE)
    top1_agreement: float | None = field(default=None, metadata=OMIT_NONE)  # same first choice
    top1: float | None = field(default=None, metadata=OMIT_NONE)
    pmr: float | None = field(default=None, metadata=OMIT_NONE)
    top1_fp32: float | None = field(default=None, metadata=OMIT_NONE)
    pmr_fp32: float | None = field(default=None, metadata=OMIT_NONE)
    rule: str | None = field(default=None, metadata=OMIT_NONE)
    # The same against fp32 on hand-annotated real clusters (``export.gates.real_checks``):
    # clusters, first_picks_changed, pairs_flipped, pairs, file, passed (none changed).
    real: dict | None = field(default=None, metadata=OMIT_NONE)
    extra: dict = field(default_factory=dict)

    @property
    def serves(self) -> bool:
        """Whether ``auto`` may serve it: passed, and measured on real photos, where it changed
        no first pick and flipped no annotated pair (synthetic states alone let through
        backends that answered real clusters differently)."""
        return self.passed and self.real is not None and bool(self.real.get("passed"))

    def to_dict(self) -> dict:
        return _dump(self)

    @classmethod
    def from_dict(cls, d: Mapping) -> PrecisionGate:
        known, extra = _split(cls, d)
        return cls(**known, extra=extra)


@dataclass(frozen=True)
class Quantization:
    calibration: str  # the dataset the int8 activations were calibrated on
    states: int  # its states, and the real clusters' views where there are some
    method: str | None = field(default=None, metadata=OMIT_NONE)  # absent: onnxruntime QDQ
    # The clusters files whose real views were calibrated on too (``export.quantize
    # --calibration-real``), and what the int8 model changed on photos it was not calibrated
    # on (``--real-holdout``: folds, clusters, first_picks_changed, pairs_flipped, pairs).
    real_clusters: tuple[str, ...] | None = field(default=None, metadata=OMIT_NONE)
    held_out: dict | None = field(default=None, metadata=OMIT_NONE)
    extra: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return _dump(self)

    @classmethod
    def from_dict(cls, d: Mapping) -> Quantization:
        known, extra = _split(cls, d)
        if known.get("real_clusters") is not None:
            known["real_clusters"] = tuple(known["real_clusters"])
        return cls(**known, extra=extra)


@dataclass(frozen=True)
class HarvestPrior:
    """What a harvest without a new photo adds to a remaining fruit's score:
    ``uncovered_weight`` times the share of its box that painting out the pick reached
    (``service.core.harvest.uncovered_share``). The pick may have freed that fruit, which the
    painted image cannot show. Fitted by ``export.prior`` on the harvests of training
    clusters."""

    uncovered_weight: float
    data: tuple[str, ...]  # the datasets it was fitted on
    states: int  # their states after a pick
    top1: float  # the Top-1 of those states with the weight
    top1_without: float  # and without it
    extra: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return _dump(self)

    @classmethod
    def from_dict(cls, d: Mapping) -> HarvestPrior:
        known, extra = _split(cls, d)
        weight = float(known["uncovered_weight"])
        if not math.isfinite(weight) or weight < 0:
            raise ValueError(f"harvest.uncovered_weight must be a finite number >= 0, not {weight}")
        data = known.get("data", [])
        if not isinstance(data, list):
            raise TypeError("harvest.data must be a list of dataset paths")
        known.update(uncovered_weight=weight, data=tuple(str(v) for v in data))
        return cls(**known, extra=extra)


@dataclass(frozen=True)
class Validation:
    top1: float
    pmr: float
    n: int  # validation states
    extra: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return _dump(self)

    @classmethod
    def from_dict(cls, d: Mapping) -> Validation:
        known, extra = _split(cls, d)
        return cls(**known, extra=extra)


@dataclass(frozen=True)
class Training:
    """What the checkpoint says about its run. The dataset records (path, states, weight,
    generator) are ``export.dataset``'s, kept as JSON: the service never reads them."""

    data: Any = None  # one record or a list of them
    validation_data: Any = None
    augment: dict | None = None
    epoch: int | None = None
    seed: int | None = None
    bf16: bool | None = None
    extra: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return _dump(self)

    @classmethod
    def from_dict(cls, d: Mapping) -> Training:
        known, extra = _split(cls, d)
        return cls(**known, extra=extra)


def input_specs(preprocess: PreprocessConfig, names: Sequence[str]) -> tuple[TensorSpec, ...]:
    """The card's ``inputs`` for a model taking ``names`` (``input_names``)."""
    g, loc = preprocess.global_size, preprocess.local_size
    shapes = {
        "global": ("batch", 3, g, g),
        "local": ("batch", "candidates", 3, loc, loc),
        "mask": ("batch", "candidates"),
        BOXES_INPUT: ("batch", "candidates", 4),
    }
    return tuple(
        TensorSpec(n, shapes[n], meaning=BOXES_MEANING if n == BOXES_INPUT else None) for n in names
    )


def output_specs(pad_score: float) -> tuple[TensorSpec, ...]:
    meaning = f"higher is picked first; padded slots get {pad_score:g}"
    return (TensorSpec(OUTPUT_NAMES[0], ("batch", "candidates"), meaning=meaning),)


def dummy_inputs(
    preprocess: PreprocessConfig,
    names: Sequence[str],
    batch: int = 1,
    n: int = 5,
    seed: int = 0,
) -> dict[str, np.ndarray]:
    """Seeded stand-in inputs of the given names (a card's ``input_names``): normal noise for
    the views, every slot real, and boxes of 5-50% of the view's side inside it. The paper's
    timing case is the default: one global view, five fruit, batch 1."""
    rng = np.random.default_rng(seed)
    g, loc = preprocess.global_size, preprocess.local_size
    xy = rng.uniform(0.0, 0.5, (batch, n, 2))
    wh = rng.uniform(0.05, 0.5, (batch, n, 2))
    arrays = {
        "global": rng.standard_normal((batch, 3, g, g), np.float32),
        "local": rng.standard_normal((batch, n, 3, loc, loc), np.float32),
        "mask": np.ones((batch, n), np.float32),
        BOXES_INPUT: np.concatenate([xy, xy + wh], -1).astype(np.float32),
    }
    return {name: arrays[name] for name in names}


def file_sha256(path: Path) -> str:
    """The digest the card records for an artifact."""
    h = hashlib.sha256()
    with Path(path).open("rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def files_version(sha256: Mapping[str, str], day: dt.date | None = None) -> str:
    """The version a card gives its files: the day (today by default) and the first 8 hex
    digits of one digest over every file's name and sha256, in name order, so that any file
    made again differently (an int8 model calibrated anew, say) gives a new version."""
    h = hashlib.sha256()
    for name in sorted(sha256):
        h.update(f"{name} {sha256[name]}\n".encode())
    return f"{day or dt.date.today():%Y.%m.%d}+{h.hexdigest()[:8]}"


@dataclass(frozen=True, kw_only=True)
class ModelCard:
    """Fields in the order the export has always written them."""

    name: str
    version: str  # files_version(sha256): date + 8 hex digits of every file's digest
    created: str | None = None  # ISO time of the export
    architecture: dict | None = None  # export.training.model.GLSeqNetConfig.to_dict()
    preprocess: PreprocessConfig
    inputs: tuple[TensorSpec, ...]  # in the order of GLSeqNet.forward
    outputs: tuple[TensorSpec, ...] = ()
    opset: int | None = None
    loss: str | None = None
    training: Training | None = None
    validation: Validation | None = None
    flops_gmac: dict[str, float] | None = None  # per input configuration
    params: int | None = None
    artifacts: Artifacts
    quantization: Quantization | None = None  # None until an int8 model is calibrated
    # The OpenVINO int8 model's (NNCF), absent until one is made.
    openvino_quantization: Quantization | None = field(default=None, metadata=OMIT_NONE)
    # export.prior's, absent until fitted: a harvest without a new photo then adds nothing.
    harvest: HarvestPrior | None = field(default=None, metadata=OMIT_NONE)
    sha256: dict[str, str] = field(default_factory=dict)  # per artifact file name
    parity: Parity | None = None
    precision_gates: dict[str, PrecisionGate] = field(default_factory=dict)  # per backend
    extra: dict = field(default_factory=dict)  # keys this code does not know, kept
    preprocess_extra: dict = field(default_factory=dict)  # those of the preprocess section

    @property
    def input_names(self) -> tuple[str, ...]:
        return tuple(i.name for i in self.inputs)

    @property
    def needs_boxes(self) -> bool:
        """Whether the model takes the fruit boxes (fractions of the global view)."""
        return BOXES_INPUT in self.input_names

    @property
    def uncovered_weight(self) -> float:
        """``HarvestPrior.uncovered_weight``, 0 where no prior was fitted."""
        return 0.0 if self.harvest is None else self.harvest.uncovered_weight

    def gate(self, kind: str) -> PrecisionGate | None:
        return self.precision_gates.get(kind)

    def dummy_inputs(self, batch: int = 1, n: int = 5, seed: int = 0) -> dict[str, np.ndarray]:
        """``dummy_inputs`` for this card's model."""
        return dummy_inputs(self.preprocess, self.input_names, batch, n, seed)

    def with_artifact(self, kind: str, path: Path) -> ModelCard:
        """This card with the file ``path`` (beside the card) recorded as format ``kind``."""
        artifacts = Artifacts.from_dict({**self.artifacts.to_dict(), kind: path.name})
        return dataclasses.replace(self.with_file(path), artifacts=artifacts)

    def with_file(self, path: Path) -> ModelCard:
        """This card with the digest of ``path`` (beside the card) recorded, and the version
        of its files as they now are."""
        digests = {**self.sha256, path.name: file_sha256(path)}
        return dataclasses.replace(self, sha256=digests, version=files_version(digests))

    def to_dict(self) -> dict:
        out = _dump(self)
        out["preprocess"] = {**self.preprocess.to_dict(), **self.preprocess_extra}
        return out

    @classmethod
    def from_dict(cls, d: Mapping) -> ModelCard:
        """Raises KeyError, TypeError or ValueError for a malformed card (``load`` says which
        file)."""
        known, extra = _split(cls, d)
        preprocess, preprocess_extra = _split(PreprocessConfig, known["preprocess"])
        return cls(
            name=str(known["name"]),
            version=str(known["version"]),
            preprocess=PreprocessConfig.from_dict(preprocess),
            inputs=tuple(TensorSpec.from_dict(i) for i in known["inputs"]),
            artifacts=Artifacts.from_dict(known["artifacts"]),
            created=known.get("created"),
            architecture=known.get("architecture"),
            outputs=tuple(TensorSpec.from_dict(o) for o in known.get("outputs", ())),
            opset=known.get("opset"),
            loss=known.get("loss"),
            training=_optional(Training, known.get("training")),
            validation=_optional(Validation, known.get("validation")),
            flops_gmac=known.get("flops_gmac"),
            params=known.get("params"),
            quantization=_optional(Quantization, known.get("quantization")),
            openvino_quantization=_optional(Quantization, known.get("openvino_quantization")),
            harvest=_optional(HarvestPrior, known.get("harvest")),
            sha256=dict(known.get("sha256") or {}),
            parity=_optional(Parity, known.get("parity")),
            precision_gates={
                k: PrecisionGate.from_dict(v)
                for k, v in (known.get("precision_gates") or {}).items()
            },
            extra=extra,
            preprocess_extra=preprocess_extra,
        )

    @classmethod
    def load(cls, path: str | Path) -> ModelCard:
        path = Path(path)
        try:
            card = cls.from_dict(json.loads(path.read_text()))
        except FileNotFoundError as exc:
            raise ModelCardError(f"model card {path} not found") from exc
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise ModelCardError(f"model card {path} is unreadable: {exc}") from exc
        if card.input_names not in (input_names(False), input_names(True)):
            raise ModelCardError(f"model card {path} lists unknown inputs {card.input_names}")
        return card

    def save(self, path: str | Path) -> None:
        """Writes the card atomically: a reader sees the old card or the new one, never half."""
        path = Path(path)
        text = json.dumps(self.to_dict(), indent=1) + "\n"
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
        try:
            with os.fdopen(fd, "w") as f:
                f.write(text)
            os.chmod(tmp, 0o644)  # mkstemp's 0600 would hide the card from the service's user
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
