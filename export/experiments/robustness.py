"""The shipped model and the heuristics under box jitter, on a shifted set, and inpainted."""

from __future__ import annotations

from pathlib import Path

from export.evaluate import evaluate, service_inpaint_scores
from export.experiments.grids import BUDGETS, dataset
from export.synth import SHIFTED, SynthParams


def robustness(model: Path, budget_name: str, paths: dict) -> dict:
    b = BUDGETS[budget_name]
    root = paths["data"] / budget_name
    test = dataset(root, "test", b.test_clusters)
    shifted = dataset(root, "shifted", b.test_clusters, SynthParams(**SHIFTED))
    rows = {}
    for jitter in (0.0, 0.05, 0.1, 0.2):
        rows[f"jitter {jitter:.2f}"] = evaluate(model, test, box_jitter=jitter)
    rows["shifted"] = evaluate(model, shifted)
    shifted_params = {k: list(v) if isinstance(v, tuple) else v for k, v in SHIFTED.items()}
    return {"model": str(model), "shifted_params": shifted_params,
            "sets": rows,
            "harvest_without_image": service_inpaint_scores(model, test)}  # fmt: skip
