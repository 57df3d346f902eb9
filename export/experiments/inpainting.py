"""Fine-tuning on exactly re-rendered vs inpainted post-harvest states, scored on both kinds."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from export.dataset import inpainted_copy
from export.evaluate import evaluate
from export.experiments.grids import BUDGETS, ROOT, dataset, describe
from export.export import export_all
from export.train import TrainConfig, train


def inpainting(init: Path, budget_name: str, paths: dict) -> dict:
    """Fine-tune ``init`` on exact and on inpainted states; score both on both test kinds."""
    b = BUDGETS[budget_name]
    root = paths["data"] / budget_name
    exact = dataset(root, "inpaint", b.inpaint_clusters)
    tests = {"exact": dataset(root, "test", b.test_clusters)}
    tests["inpainted"] = inpainted_copy(tests["exact"], root / "test-inpainted")
    val = dataset(root, "val", b.val_clusters)
    trained_on = {"exact": exact, "inpainted": inpainted_copy(exact, root / "inpaint-inpainted")}
    out: dict[str, Any] = {"init": str(init), "clusters": b.inpaint_clusters,
                           "epochs": b.inpaint_epochs, "val": describe(val),
                           "rows": {}}  # fmt: skip
    for kind, data in trained_on.items():
        run = paths["runs"] / f"inpainting-{kind}"
        config = TrainConfig(
            init=init, data=[data], val=val, out=run, epochs=b.inpaint_epochs, lr=1e-3,
            batch_size=b.batch_size, max_steps=b.max_steps, quiet=True,
        )  # fmt: skip
        summary = train(config)
        export_all(run / "best.pt", run / "export", None)
        scores = {kind: _scores(run / "export" / "glseqnet.onnx", t) for kind, t in tests.items()}
        out["rows"][kind] = {"train": describe(data), "train_seconds": summary["train_seconds"],
                             "test": scores}  # fmt: skip
    shipped = ROOT / "weights" / "glseqnet.onnx"
    out["shipped"] = {kind: _scores(shipped, t) for kind, t in tests.items()}
    return out


def _scores(model: Path, test: Path) -> dict:
    r = evaluate(model, test)
    return {"top1": r["top1"], "pmr": r["pmr"], "states": r["n_states"]}
