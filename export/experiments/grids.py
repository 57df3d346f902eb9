"""What the experiments run on: budgets, the rows of each grid, and their generated datasets."""

from __future__ import annotations

import functools
import json
import logging
import shutil
from dataclasses import dataclass
from pathlib import Path

from export.dataset import read_manifest
from export.synth import SynthParams, generate

log = logging.getLogger(__name__)

ROOT = Path(__file__).resolve().parents[2]
# The paper's tables are reproduced on the first generator's look, so rows stay comparable
# with the results already in docs/results; the sim-to-real sets are export.proxy's.
CLASSIC = SynthParams(style="classic")
SEEDS = {"train": 1024, "val": 1025, "test": 4242, "shifted": 4243, "inpaint": 11}
PAPER = {  # Tables 1 and 2 of the paper: Top-1, PMR, time per inference (ms), GFLOPs
    "ranknet-g224-l224": (0.925, 0.950, 22.8, None),
    "ranknet-g112-l112": (0.925, 0.960, 22.6, None),
    "ranknet-g56-l56": (0.950, 0.970, 22.3, 0.734),
    "listnet-g224-l224": (0.925, 0.950, 22.9, None),
    "listnet-g112-l112": (0.925, 0.950, 22.7, None),
    "listnet-g56-l56": (0.925, 0.950, 22.2, None),
    "mse-g224-l224": (0.850, 0.920, 23.0, None),
    "mse-g112-l112": (0.850, 0.925, 22.8, None),
    "mse-g56-l56": (0.900, 0.945, 22.3, None),
    "ranknet-g224-l56": (0.950, 0.970, 22.7, 2.567),
    "ranknet-g112-l56": (0.950, 0.970, 22.6, 1.100),
}


@dataclass(frozen=True)
class Budget:
    train_clusters: int
    val_clusters: int
    test_clusters: int
    epochs: int
    batch_size: int
    max_steps: int = 0  # 0: every step of every epoch
    latency_runs: int = 200
    inpaint_clusters: int = 500  # training clusters of the inpainting experiment
    inpaint_epochs: int = 3


BUDGETS = {
    # Small enough for `make test`: every command, every row, a few steps each.
    "smoke": Budget(
        6,
        3,
        4,
        epochs=1,
        batch_size=4,
        max_steps=2,
        latency_runs=10,
        inpaint_clusters=4,
        inpaint_epochs=1,
    ),
    # On the 2-core CPU with bf16 every row but the three 224/224 ones trains in minutes;
    # those take about an hour each (`python -m export.experiments cost` projects them), so
    # they need a session of their own, or a GPU.
    "full": Budget(400, 60, 150, epochs=5, batch_size=32),
}


@dataclass(frozen=True)
class Row:
    loss: str = "ranknet"
    global_size: int = 56
    local_size: int = 56
    streams: str = "both"
    fusion: str = "concat"

    @property
    def name(self) -> str:
        tail = "" if self.streams == "both" else f"-{self.streams}-only"
        tail += "" if self.fusion == "concat" else f"-{self.fusion}"
        return f"{self.loss}-g{self.global_size}-l{self.local_size}{tail}"


GRIDS = {
    "table1": [Row(loss, r, r) for loss in ("ranknet", "listnet", "mse") for r in (224, 112, 56)],
    "table2": [Row("ranknet", g, 56) for g in (224, 112, 56)],
    "losses": [Row(loss) for loss in ("ranknet", "listnet", "mse", "listmle", "lambda")],
    "ablation": [Row(), Row(streams="global"), Row(streams="local"), Row(fusion="sum")],
}


def dataset(root: Path, split: str, clusters: int, params: SynthParams | None = None) -> Path:
    """The split's folder under ``root``, generated once (deterministic from its seed)."""
    path = root / split
    if not (path / "dataset.json").is_file():
        if path.exists():
            shutil.rmtree(path)
        summary = generate(path, clusters, SEEDS[split], params or CLASSIC)
        log.info("generated %s: %s", path, summary)
    return path


def datasets(budget_name: str, data_root: Path) -> dict[str, Path]:
    b = BUDGETS[budget_name]
    root = data_root / budget_name
    return {
        "train": dataset(root, "train", b.train_clusters),
        "val": dataset(root, "val", b.val_clusters),
        "test": dataset(root, "test", b.test_clusters),
    }


@functools.cache
def describe(path: Path) -> dict:
    """Clusters, states and generator seed of a dataset folder."""
    doc = read_manifest(path)
    n_states = sum(
        len(json.loads((path / c / "annotations.json").read_text())["states"])
        for c in doc["clusters"]
    )
    gen = doc.get("generator") or {}
    return {"clusters": len(doc["clusters"]), "states": n_states, "seed": gen.get("seed")}
