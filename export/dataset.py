"""The project's dataset format, read back for training and evaluation.

A dataset is a folder with ``dataset.json`` (format, format_version, source, generator,
clusters) and one folder per cluster holding its state images and ``annotations.json``:
``{"cluster_id", "states": [{"state", "image", "width", "height", "harvested",
"fruits": [{"id", "box": [x1, y1, x2, y2], "rank"}]}], "scene": {...}}`` (``scene`` only
for synthetic clusters). See the README, section "Dataset format".
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from export.synth import FORMAT_NAME, FORMAT_VERSION


class DatasetError(ValueError):
    """A dataset folder that does not follow the format."""


@dataclass(frozen=True)
class State:
    cluster_id: str
    index: int  # state number within the cluster, 0 = before any harvest
    image: Path
    ids: tuple[str, ...]
    boxes: np.ndarray  # [N, 4] float32, x1 y1 x2 y2 in the image's pixels
    ranks: np.ndarray  # [N] int64, 1 = pick first


def read_manifest(root: Path) -> dict:
    path = Path(root) / "dataset.json"
    if not path.is_file():
        raise DatasetError(f"{path}: missing")
    doc = json.loads(path.read_text())
    if doc.get("format") != FORMAT_NAME or doc.get("format_version") != FORMAT_VERSION:
        raise DatasetError(f"{path}: not a {FORMAT_NAME} v{FORMAT_VERSION} dataset")
    return doc


def load_states(root: str | Path) -> list[State]:
    """Every state of every cluster listed in ``dataset.json``, in order."""
    root = Path(root)
    states = []
    for cid in read_manifest(root)["clusters"]:
        ann = json.loads((root / cid / "annotations.json").read_text())
        for st in ann["states"]:
            fruits = st["fruits"]
            states.append(
                State(
                    cluster_id=cid,
                    index=int(st["state"]),
                    image=root / cid / st["image"],
                    ids=tuple(f["id"] for f in fruits),
                    boxes=np.array([f["box"] for f in fruits], np.float32).reshape(-1, 4),
                    ranks=np.array([f["rank"] for f in fruits], np.int64),
                )
            )
    return states
