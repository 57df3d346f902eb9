"""Trained rows: each row of a grid trained, scored on the held-out clusters, cached, timed."""

from __future__ import annotations

import json
import logging
import platform
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch

from export.dataset import load_states
from export.experiments.grids import BUDGETS, GRIDS, Row, datasets, describe
from export.export import export_onnx, model_input_names
from export.flops import gmacs
from export.train import StateSet, TrainConfig, bf16_autocast, bf16_supported, evaluate_set, train
from export.training.checkpoint import load_checkpoint
from export.training.losses import LOSSES, ranknet_loss
from export.training.model import GLSeqNet, GLSeqNetConfig
from service.runtime.backends import BackendError
from service.runtime.card import dummy_inputs
from service.runtime.preprocess import PreprocessConfig
from service.runtime.selection import REDUCED_PRECISION, load_backend
from service.runtime.timing import time_backend

log = logging.getLogger(__name__)


def _env() -> dict:
    return {
        "cpu": platform.processor() or platform.machine(),
        "torch": torch.__version__,
        "threads": torch.get_num_threads(),
    }


def row_gmac(row: Row) -> float:
    cfg = GLSeqNetConfig(streams=row.streams, fusion=row.fusion)
    return gmacs(cfg, row.global_size, row.local_size, 5)


def row_config(row: Row, budget_name: str, data: dict[str, Path], out: Path) -> TrainConfig:
    """The training run of a row: the budget's schedule on the split's train and val sets."""
    b = BUDGETS[budget_name]
    return TrainConfig(
        data=[data["train"]], val=data["val"], out=out, loss=row.loss,
        global_size=row.global_size, local_size=row.local_size, streams=row.streams,
        fusion=row.fusion, epochs=b.epochs, batch_size=b.batch_size, max_steps=b.max_steps,
        quiet=True,
    )  # fmt: skip


def run_row(row: Row, budget_name: str, data: dict[str, Path], runs: Path, results: Path) -> dict:
    """Train, score and cache one row; a cached row is returned as it is."""
    path = results / f"{row.name}.json"
    if path.is_file():
        return json.loads(path.read_text())
    out = runs / row.name
    done = out / "summary.json"
    if done.is_file() and (out / "best.pt").is_file():
        # Trained to the end before, then stopped before it was scored: only score it.
        summary = json.loads(done.read_text())
        log.info("scoring %s, trained before (%s)", row.name, out)
    else:
        log.info("training %s", row.name)
        summary = train(row_config(row, budget_name, data, out))
    model, pcfg, _ = load_checkpoint(out / "best.pt")
    test = StateSet(load_states(data["test"]), pcfg)
    t0 = time.perf_counter()
    scored = evaluate_set(model, test, LOSSES[row.loss], bf16=False)
    history = json.loads((out / "metrics.json").read_text())["history"]  # every epoch
    best = max(history, key=lambda h: (h["val"]["top1"], h["val"]["pmr"]))
    result = {
        "row": {"name": row.name, **asdict(row)},
        "budget": {"name": budget_name, **asdict(BUDGETS[budget_name])},
        "data": {k: describe(v) for k, v in data.items()},
        "top1": scored["top1"],
        "pmr": scored["pmr"],
        "test_states": scored["n"],
        "test_seconds": round(time.perf_counter() - t0, 1),
        "gmac": round(row_gmac(row), 4),
        "params": sum(p.numel() for p in model.parameters()),
        "train_seconds": summary["train_seconds"],
        "epochs": summary["epochs"],
        "epochs_to_best": best["epoch"],
        "history": curve(history),
        "bf16": summary["bf16"],
        "env": _env(),
        "latency_ms": {},
    }
    results.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(result, indent=1))
    log.info("%s: Top-1 %.3f PMR %.3f", row.name, result["top1"], result["pmr"])
    return result


def curve(history: list[dict]) -> list[dict]:
    """Per epoch: training loss and validation loss, Top-1 and PMR."""
    return [
        {
            "epoch": h["epoch"],
            "train_loss": h["train_loss"],
            "val_loss": h["val"]["loss"],
            "val_top1": h["val"]["top1"],
            "val_pmr": h["val"]["pmr"],
        }
        for h in history
    ]


def time_row(row: Row, runs_dir: Path, n_runs: int, threads: int = 2) -> dict:
    """Model-only median ms (one global, five local, batch 1) per installed backend.

    The row's trained weights are used when its run folder still holds them, else an
    untrained model of the same shape (the cost is the same)."""
    ckpt = runs_dir / row.name / "best.pt"
    if ckpt.is_file():
        model, pcfg, _ = load_checkpoint(ckpt)
        source = "trained"
    else:
        model = GLSeqNet(GLSeqNetConfig(streams=row.streams, fusion=row.fusion)).eval()
        pcfg = PreprocessConfig(global_size=row.global_size, local_size=row.local_size)
        source = "untrained, same shape"
    onnx_path = runs_dir / row.name / "model.onnx"
    onnx_path.parent.mkdir(parents=True, exist_ok=True)
    export_onnx(model, pcfg, onnx_path)
    inputs = dummy_inputs(pcfg, model_input_names(model))
    out = {"source": source, "threads": threads, "runs": n_runs}
    for kind in ("onnxruntime", *REDUCED_PRECISION):
        try:
            backend = load_backend(kind, onnx_path, threads)
        except BackendError:
            continue
        try:
            samples = time_backend(backend, inputs, n_runs, max(5, n_runs // 10))
        except (RuntimeError, ValueError) as exc:  # the local-only model has no global input
            log.info("%s on %s: %s", row.name, kind, str(exc).splitlines()[-1])
            continue
        out[kind] = float(np.median(samples))
    return out


def run_grid(grid: str, budget_name: str, paths: dict, only: list[str] | None = None) -> list[dict]:
    """Every row of the grid (or only the named ones), cheapest first."""
    rows = GRIDS[grid]
    if only:
        unknown = sorted(set(only) - {r.name for r in rows})
        if unknown:
            raise SystemExit(f"no such row in {grid}: {', '.join(unknown)}")
        rows = [r for r in rows if r.name in only]
    data = datasets(budget_name, paths["data"])
    cheapest_first = sorted(rows, key=lambda r: r.global_size**2 + 5 * r.local_size**2)
    return [run_row(r, budget_name, data, paths["runs"], paths["results"]) for r in cheapest_first]


def run_latency(budget_name: str, paths: dict) -> None:
    b = BUDGETS[budget_name]
    for path in sorted(paths["results"].glob("*.json")):
        doc = json.loads(path.read_text())
        if "row" not in doc:
            continue
        row = Row(**{k: v for k, v in doc["row"].items() if k != "name"})
        doc["latency_ms"] = time_row(row, paths["runs"], b.latency_runs)
        path.write_text(json.dumps(doc, indent=1))
        log.info("latency %s: %s", row.name, doc["latency_ms"])


def training_cost(budget_name: str, data: dict[str, Path], steps: int = 3) -> dict:
    """Measured ms per training state (forward, backward, AdamW step, bf16 autocast, batch
    as the budget's, 4 fruit per state, no data loading) for every resolution of the grids,
    and the training time a row of the budget would take at that rate."""
    b = BUDGETS[budget_name]
    states = describe(data["train"])["states"]
    sizes = sorted({(r.global_size, r.local_size) for rows in GRIDS.values() for r in rows})
    out = {"batch_size": b.batch_size, "train_states": states, "epochs": b.epochs, "rows": {}}
    torch.manual_seed(0)
    for g_size, l_size in sizes:
        ms = _train_step_ms(b.batch_size, g_size, l_size, steps)
        out["rows"][f"{g_size}/{l_size}"] = {
            "ms_per_state": round(ms, 2),
            "projected_row_s": round(ms * states * b.epochs / 1e3),
        }
        log.info("%d/%d: %.1f ms per training state", g_size, l_size, ms)
    return out


def _train_step_ms(n: int, g_size: int, l_size: int, steps: int) -> float:
    """The fastest of ``steps`` training steps on random batches of ``n``, ms per state."""
    # torch's stubs list no memory_format for Module.to, which takes it at run time.
    model = GLSeqNet().to(memory_format=torch.channels_last).train()  # type: ignore[call-overload]
    opt = torch.optim.AdamW(model.parameters(), 1e-3)
    g = torch.randn(n, 3, g_size, g_size).contiguous(memory_format=torch.channels_last)
    loc, mask = torch.randn(n, 4, 3, l_size, l_size), torch.ones(n, 4)
    ranks = torch.arange(1, 5).repeat(n, 1)
    times = []
    for _ in range(steps + 1):  # the first step warms up
        t0 = time.perf_counter()
        with bf16_autocast(bf16_supported()):
            scores = model(g, loc, mask)
        loss = ranknet_loss(scores.float(), ranks, mask)
        opt.zero_grad()
        loss.backward()
        opt.step()
        times.append(time.perf_counter() - t0)
    return min(times[1:]) / n * 1e3
