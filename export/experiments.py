"""Experiments on the synthetic benchmark: the paper's Tables 1 and 2, and past them.

    python -m export.experiments table1|table2|losses|ablation --budget smoke|full
    python -m export.experiments closedloop|robustness|inpainting|latency|cost --budget full
    python -m export.experiments report             # docs/results.md from the cached rows

Every trained row uses the same synthetic split (training clusters seed 1024, validation seed
1025), the same training code as the shipped model (``export.train``) and is scored on the
same held-out clusters (seed 4242) with the service's crop / normalize code. A row's result is
cached as ``<results>/<row>.json`` (``docs/results/`` for the full budget) and skipped when it
is already there, so a grid can be completed over several runs; each command then rewrites
``docs/results.md`` and the figures from whatever rows exist.

``closedloop`` lets each policy (the shipped model, the picking rule itself, every heuristic)
pick a whole cluster on its own, the scene re-rendered after every pick, right or wrong, and
counts picks of fruit that another fruit still blocks. ``robustness`` scores the shipped model
and the heuristics under box jitter and on a shifted test set (``export.synth.SHIFTED``).
``inpainting`` fine-tunes the shipped weights on exact and on inpainted post-harvest states and
scores both kinds of test state. ``latency`` re-times every row's model (run it on a quiet
machine; training rows do not time themselves, as the machine is busy training then).
"""

from __future__ import annotations

import argparse
import functools
import json
import logging
import platform
import shutil
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import cv2
import numpy as np

from export.baselines import BASELINES
from export.dataset import inpainted_copy
from export.synth import SHIFTED, SynthParams, generate, make_cluster, priorities
from export.synth import Renderer as SceneRenderer

log = logging.getLogger(__name__)

ROOT = Path(__file__).resolve().parent.parent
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


# ------------------------------------------------------------------------------------ data


def _dataset(root: Path, split: str, clusters: int, params: SynthParams | None = None) -> Path:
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
        "train": _dataset(root, "train", b.train_clusters),
        "val": _dataset(root, "val", b.val_clusters),
        "test": _dataset(root, "test", b.test_clusters),
    }


# ------------------------------------------------------------------------------ trained rows


def _env() -> dict:
    import torch

    return {
        "cpu": platform.processor() or platform.machine(),
        "torch": torch.__version__,
        "threads": torch.get_num_threads(),
    }


def row_gmac(row: Row) -> float:
    from export.flops import gmacs
    from export.model import GLSeqNetConfig

    cfg = GLSeqNetConfig(streams=row.streams, fusion=row.fusion)
    return gmacs(cfg, row.global_size, row.local_size, 5)


def run_row(row: Row, budget_name: str, data: dict[str, Path], runs: Path, results: Path) -> dict:
    """Train, score and cache one row; a cached row is returned as it is."""
    from export.dataset import load_states
    from export.losses import LOSSES
    from export.train import StateSet, evaluate_set, load_checkpoint, parse_args, train

    path = results / f"{row.name}.json"
    if path.is_file():
        return json.loads(path.read_text())
    b = BUDGETS[budget_name]
    out = runs / row.name
    args = parse_args(
        [
            "--data", str(data["train"]), "--val", str(data["val"]), "--out", str(out),
            "--loss", row.loss, "--global-size", str(row.global_size),
            "--local-size", str(row.local_size), "--streams", row.streams,
            "--fusion", row.fusion, "--epochs", str(b.epochs),
            "--batch-size", str(b.batch_size), "--max-steps", str(b.max_steps), "--quiet",
        ]
    )  # fmt: skip
    done = out / "summary.json"
    if done.is_file() and (out / "best.pt").is_file():
        # Trained to the end before, then stopped before it was scored: only score it.
        summary = json.loads(done.read_text())
        log.info("scoring %s, trained before (%s)", row.name, out)
    else:
        log.info("training %s", row.name)
        summary = train(args)
    model, pcfg, _ = load_checkpoint(out / "best.pt")
    test = StateSet(load_states(data["test"]), pcfg)
    t0 = time.perf_counter()
    scored = evaluate_set(model, test, LOSSES[row.loss], bf16=False)
    history = json.loads((out / "metrics.json").read_text())["history"]  # every epoch
    best = max(history, key=lambda h: (h["val"]["top1"], h["val"]["pmr"]))
    result = {
        "row": {"name": row.name, **asdict(row)},
        "budget": {"name": budget_name, **asdict(b)},
        "data": {k: _describe(v) for k, v in data.items()},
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


def _threads_line(rows: dict) -> str:
    """Training threads of the rows, e.g. "2 threads (1 thread: row-a, row-b)."."""
    by = {}
    for name, doc in sorted(rows.items()):
        by.setdefault(doc["env"]["threads"], []).append(name)
    common = max(by, key=lambda t: len(by[t]))
    rest = [f"{t} thread{'s' * (t != 1)}: {', '.join(n)}" for t, n in by.items() if t != common]
    return f"{common} threads" + (f" ({'; '.join(rest)})" if rest else "") + "."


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


@functools.cache
def _describe(path: Path) -> dict:
    from export.dataset import read_manifest

    doc = read_manifest(path)
    n_states = sum(
        len(json.loads((path / c / "annotations.json").read_text())["states"])
        for c in doc["clusters"]
    )
    gen = doc.get("generator") or {}
    return {"clusters": len(doc["clusters"]), "states": n_states, "seed": gen.get("seed")}


def time_row(row: Row, runs_dir: Path, n_runs: int, threads: int = 2) -> dict:
    """Model-only median ms (one global, five local, batch 1) per installed backend.

    The row's trained weights are used when its run folder still holds them, else an
    untrained model of the same shape (the cost is the same)."""
    from export.export import export_onnx, model_input_names
    from export.model import GLSeqNet, GLSeqNetConfig
    from export.train import load_checkpoint
    from service.backends import BackendError
    from service.bench import time_backend
    from service.preprocess import PreprocessConfig
    from service.ranker import REDUCED_PRECISION, dummy_inputs, load_backend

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
    import torch

    from export.losses import ranknet_loss
    from export.model import GLSeqNet
    from export.train import _autocast, bf16_supported

    b = BUDGETS[budget_name]
    states = _describe(data["train"])["states"]
    sizes = sorted({(r.global_size, r.local_size) for rows in GRIDS.values() for r in rows})
    out = {"batch_size": b.batch_size, "train_states": states, "epochs": b.epochs, "rows": {}}
    torch.manual_seed(0)
    for g_size, l_size in sizes:
        model = GLSeqNet().to(memory_format=torch.channels_last).train()
        opt = torch.optim.AdamW(model.parameters(), 1e-3)
        n = b.batch_size
        g = torch.randn(n, 3, g_size, g_size).contiguous(memory_format=torch.channels_last)
        loc, mask = torch.randn(n, 4, 3, l_size, l_size), torch.ones(n, 4)
        ranks = torch.arange(1, 5).repeat(n, 1)
        times = []
        for _ in range(steps + 1):  # the first step warms up
            t0 = time.perf_counter()
            with _autocast(bf16_supported()):
                scores = model(g, loc, mask)
            loss = ranknet_loss(scores.float(), ranks, mask)
            opt.zero_grad()
            loss.backward()
            opt.step()
            times.append(time.perf_counter() - t0)
        ms = min(times[1:]) / n * 1e3
        out["rows"][f"{g_size}/{l_size}"] = {
            "ms_per_state": round(ms, 2),
            "projected_row_s": round(ms * states * b.epochs / 1e3),
        }
        log.info("%d/%d: %.1f ms per training state", g_size, l_size, ms)
    return out


# ------------------------------------------------------------------------------ closed loop


def closed_loop(model: Path, clusters: int, seed: int = SEEDS["test"]) -> dict:
    """Each policy picks every cluster to the end on its own; per policy the blocked-pick rate
    and the share of clusters cleared without a blocked pick."""
    from export.evaluate import score_encoded
    from service.ranker import Ranker

    ranker = Ranker.from_files(model)
    policies = {"model": None, "rule": None, **BASELINES}
    keys = ("picks", "blocked", "avoidable", "clean", "first_blocked")
    tally = {name: dict.fromkeys(keys, 0) for name in policies}
    for index in range(clusters):
        scene, _, _, geometry = make_cluster(seed, index, CLASSIC)
        for name, fn in policies.items():
            renderer = SceneRenderer(scene, geometry)
            present = {f["id"] for f in scene["fruits"]}
            image, removed, blocked_picks, step = None, None, 0, 0
            while True:
                pr = priorities(scene, present, geometry)
                seen = sorted(fid for fid, m in pr.items() if m["box"] is not None)
                if not seen:
                    break
                image = (
                    renderer.render(present)
                    if image is None
                    else renderer.render_after(image, present, removed)
                )
                if name == "rule":
                    choice = min(seen, key=lambda k: (-pr[k]["score"], pr[k]["depth"], k))
                else:
                    boxes = np.array([pr[k]["box"] for k in seen], np.float64)
                    _, buf = cv2.imencode(
                        ".jpg", image, [cv2.IMWRITE_JPEG_QUALITY, scene["jpeg_quality"]]
                    )
                    if name == "model":
                        scores, _ = score_encoded(ranker, buf.tobytes(), seen, boxes)
                    else:
                        decoded = cv2.imdecode(buf, cv2.IMREAD_COLOR)
                        scores = fn(decoded, boxes)
                    choice = seen[int(np.argmax(scores))]
                blocked = pr[choice]["blocked"]
                blocked_picks += blocked
                # Avoidable: a fruit nothing blocked was there to be picked instead.
                tally[name]["avoidable"] += blocked and not all(pr[k]["blocked"] for k in seen)
                if step == 0 and blocked:
                    tally[name]["first_blocked"] += 1
                tally[name]["picks"] += 1
                present.discard(choice)
                removed, step = choice, step + 1
            tally[name]["blocked"] += blocked_picks
            tally[name]["clean"] += blocked_picks == 0
    out = {}
    for name, t in tally.items():
        out[name] = {
            "picks": t["picks"],
            "blocked_picks": t["blocked"],
            "blocked_pick_rate": t["blocked"] / max(1, t["picks"]),
            "avoidable_blocked_picks": t["avoidable"],
            "clusters_cleared_clean": t["clean"] / clusters,
            "first_pick_blocked": t["first_blocked"] / clusters,
        }
    return {"model": str(model), "clusters": clusters, "seed": seed, "policies": out}


# ------------------------------------------------------------------------------- robustness


def robustness(model: Path, budget_name: str, paths: dict) -> dict:
    from export.evaluate import evaluate

    b = BUDGETS[budget_name]
    root = paths["data"] / budget_name
    test = _dataset(root, "test", b.test_clusters)
    shifted = _dataset(root, "shifted", b.test_clusters, SynthParams(**SHIFTED))
    rows = {}
    for jitter in (0.0, 0.05, 0.1, 0.2):
        rows[f"jitter {jitter:.2f}"] = evaluate(model, test, box_jitter=jitter)
    rows["shifted"] = evaluate(model, shifted)
    return {"model": str(model), "shifted_params": {k: list(v) for k, v in SHIFTED.items()},
            "sets": rows,
            "harvest_without_image": service_inpaint_scores(model, test)}  # fmt: skip


# ------------------------------------------------------------------------------ inpainting


def service_inpaint_scores(model: Path, test: Path, holes=(None, 48, 24, 16)) -> dict:
    """Top-1 / PMR when each state is made as a harvest without a new image makes it: the
    first state's image with every harvested fruit removed by ``service.inpaint`` at each
    ``max_hole_px`` (None: full resolution), boxes as annotated in the first state."""
    from export.metrics import ranking_metrics
    from service.inpaint import remove_fruit
    from service.ranker import Ranker

    ranker = Ranker.from_files(model)
    doc = json.loads((test / "dataset.json").read_text())
    out = {}
    for hole in holes:
        pairs = []
        for cid in doc["clusters"]:
            ann = json.loads((test / cid / "annotations.json").read_text())
            image = cv2.imread(str(test / cid / ann["states"][0]["image"]), cv2.IMREAD_COLOR)
            first = {f["id"]: f["box"] for f in ann["states"][0]["fruits"]}
            for k, st in enumerate(ann["states"]):
                if k > 0:
                    picked = first[ann["states"][k - 1]["harvested"]]
                    image = remove_fruit(image, picked, max_hole_px=hole)
                boxes = np.array([first[f["id"]] for f in st["fruits"]], np.float64)
                pairs.append(
                    (ranker.score(image, boxes), np.array([f["rank"] for f in st["fruits"]]))
                )
        m = ranking_metrics(pairs)
        out["full" if hole is None else str(hole)] = {
            "top1": m["top1"],
            "pmr": m["pmr"],
            "states": m["n"],
        }
    return out


def inpainting(init: Path, budget_name: str, paths: dict) -> dict:
    """Fine-tune ``init`` on exact and on inpainted states; score both on both test kinds."""
    from export.evaluate import evaluate
    from export.export import export_all
    from export.train import parse_args, train

    b = BUDGETS[budget_name]
    root = paths["data"] / budget_name
    exact = _dataset(root, "inpaint", b.inpaint_clusters)
    tests = {"exact": _dataset(root, "test", b.test_clusters)}
    tests["inpainted"] = inpainted_copy(tests["exact"], root / "test-inpainted")
    val = _dataset(root, "val", b.val_clusters)
    trained_on = {"exact": exact, "inpainted": inpainted_copy(exact, root / "inpaint-inpainted")}
    out = {"init": str(init), "clusters": b.inpaint_clusters, "epochs": b.inpaint_epochs,
           "val": _describe(val), "rows": {}}  # fmt: skip
    for kind, data in trained_on.items():
        run = paths["runs"] / f"inpainting-{kind}"
        args = parse_args(
            ["--init", str(init), "--data", str(data), "--val", str(val), "--out", str(run),
             "--epochs", str(b.inpaint_epochs), "--lr", "1e-3", "--batch-size",
             str(b.batch_size), "--max-steps", str(b.max_steps), "--quiet"]
        )  # fmt: skip
        summary = train(args)
        export_all(run / "best.pt", run / "export", None)
        scores = {}
        for test_kind, test in tests.items():
            r = evaluate(run / "export" / "glseqnet.onnx", test)
            scores[test_kind] = {"top1": r["top1"], "pmr": r["pmr"], "states": r["n_states"]}
        out["rows"][kind] = {"train": _describe(data), "train_seconds": summary["train_seconds"],
                             "test": scores}  # fmt: skip
    shipped = {}
    for test_kind, test in tests.items():
        r = evaluate(ROOT / "weights" / "glseqnet.onnx", test)
        shipped[test_kind] = {"top1": r["top1"], "pmr": r["pmr"], "states": r["n_states"]}
    out["shipped"] = shipped
    return out


# ---------------------------------------------------------------------------------- report


def _load(results: Path) -> tuple[dict[str, dict], dict[str, dict]]:
    rows, extra = {}, {}
    for path in sorted(results.glob("*.json")):
        doc = json.loads(path.read_text())
        (rows if "row" in doc else extra)[path.stem] = doc
    return rows, extra


def _rel(path: str) -> str:
    p = Path(path)
    return str(p.relative_to(ROOT)) if p.is_absolute() and p.is_relative_to(ROOT) else str(p)


def _f(v, spec: str = ".3f") -> str:
    return "—" if v is None else format(v, spec)


def _grid_table(grid: str, rows: dict[str, dict]) -> list[str]:
    lines = [
        "| row | global | local | loss | Top-1 | PMR | paper Top-1 | paper PMR | "
        "ORT fp32 ms | fastest ms | GMAC | train s | epochs to best |",
        "|" + " --- |" * 13,
    ]
    for row in GRIDS[grid]:
        r = rows.get(row.name)
        paper = PAPER.get(row.name, (None,) * 4)
        label = row.name
        if r is None:
            lines.append(
                f"| {label} | {row.global_size} | {row.local_size} | {row.loss} | not run yet "
                f"| | {_f(paper[0])} | {_f(paper[1])} | | | | | |"
            )
            continue
        lat = r.get("latency_ms") or {}
        fast = [(v, k) for k, v in lat.items() if k not in ("source", "threads", "runs")]
        fastest, fast_name = min(fast) if fast else (None, "")
        lines.append(
            f"| {label} | {row.global_size} | {row.local_size} | {row.loss} | {r['top1']:.3f} "
            f"| {r['pmr']:.3f} | {_f(paper[0])} | {_f(paper[1])} "
            f"| {_f(lat.get('onnxruntime'), '.2f')} "
            f"| {_f(fastest, '.2f')} {fast_name} | {r['gmac']:.3f} | {r['train_seconds']:.0f} "
            f"| {r['epochs_to_best']}/{r['epochs']} |"
        )
    return lines


def _plot_curves(rows: dict[str, dict], names: list[str], key: str, path: Path, title: str):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    have = [n for n in names if n in rows]
    if not have:
        return False
    keys = [key] if isinstance(key, str) else list(key)
    fig, axes = plt.subplots(1, len(keys), figsize=(5 * len(keys), 3.6), squeeze=False)
    for ax, k in zip(axes[0], keys, strict=True):
        for n in have:
            h = rows[n]["history"]
            ax.plot([e["epoch"] for e in h], [e[k] for e in h], marker="o", label=n)
        ax.set_xlabel("epoch")
        ax.set_title(k.replace("_", " "))
        ax.legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def report(results: Path, out_md: Path) -> str:
    rows, extra = _load(results)
    figs = out_md.parent / (out_md.stem + "_figures")
    figs.mkdir(parents=True, exist_ok=True)
    any_row = next(iter(rows.values()), None)
    lines = ["# Experiments on the synthetic benchmark", ""]
    lines += [
        "Generated by `python -m export.experiments report` from the JSON files in "
        f"`{results.relative_to(ROOT) if results.is_relative_to(ROOT) else results}`; "
        "each table command trains the rows it is missing and rewrites this page.",
        "",
    ]
    if any_row:
        b, d = any_row["budget"], any_row["data"]
        lines += [
            f"Budget `{b['name']}`: {d['train']['clusters']} training clusters "
            f"({d['train']['states']} states, seed {d['train']['seed']}), "
            f"{d['val']['clusters']} validation clusters ({d['val']['states']} states) to pick "
            f"the best epoch, {b['epochs']} epochs of batch {b['batch_size']}, bf16 autocast, "
            f"the augmentation of `export.train`. Test: {d['test']['clusters']} held-out "
            f"clusters ({d['test']['states']} states, seed {d['test']['seed']}), scored in fp32. "
            f"The shipped model had 2400 clusters and 14 epochs, so these rows are far less "
            "trained than it is: compare them with each other, not with it. "
            f"Machine: {any_row['env']['cpu']}, torch {any_row['env']['torch']}, "
            + _threads_line(rows),
            "",
            "`train s` is the training loop's wall-clock time, and the machine did other work "
            "meanwhile (tests, benchmarks that paused training, and rows trained side by "
            "side at one thread each), so it overstates the cost, unevenly; the training "
            "cost table below is measured on its own.",
            "",
            f"Noise: with {d['test']['states']} test states, two binomial standard errors of a "
            f"Top-1 near {any_row['top1']:.2f} are "
            f"{2 * (any_row['top1'] * (1 - any_row['top1']) / d['test']['states']) ** 0.5:.3f}"
            " (more, as states of one cluster are not independent): smaller differences "
            "between rows are not evidence.",
            "",
            "Latency: model only, one global and five local images, batch 1, median of "
            "`python -m export.experiments latency` (2 threads); the fastest backend is "
            "OpenVINO bf16 where installed, timed without the parity gate.",
            "",
        ]
    sections = [
        ("table1", "Table 1: loss x resolution (global = local)"),
        ("table2", "Table 2: global resolution, local 56, RankNet"),
        ("losses", "Losses at 56/56, with ListMLE and LambdaLoss"),
        ("ablation", "Ablation at 56/56, RankNet"),
    ]
    notes = {
        "ablation": "Global only: the global stream's feature map pooled inside each fruit's "
        "box, beside the pooled global feature (no crops). Local only: each crop scored alone. "
        "Sum: the two 64-d features added instead of concatenated. The global-only model takes "
        "the fruit boxes as a fourth input; the local-only one has no global input (its "
        "export drops it), so the service cannot load it and it is not timed.",
        "losses": "ListMLE: the Plackett-Luce likelihood of the annotated order. LambdaLoss: "
        "RankNet's pairs weighted by the NDCG change of swapping them (`export/losses.py`).",
    }
    for grid, title in sections:
        lines += [f"## {title}", "", *_grid_table(grid, rows), ""]
        if grid in notes:
            lines += [notes[grid], ""]
    t1 = [r.name for r in GRIDS["table1"]]
    t2 = [r.name for r in GRIDS["table2"]]
    pics = [
        ("fig4_training_loss.png", t1, "train_loss", "Training loss, Table 1 rows (cf. Fig. 4)"),
        ("fig5_validation.png", t1, ("val_top1", "val_pmr"), "Validation, Table 1 (cf. Fig. 5)"),
        ("fig8_global_resolution.png", t2, ("val_top1", "val_pmr"),
         "Validation, Table 2 (cf. Fig. 8)"),
        ("losses_validation.png", [r.name for r in GRIDS["losses"]], ("val_top1", "val_pmr"),
         "Validation, losses"),
    ]  # fmt: skip
    for name, names, key, title in pics:
        if _plot_curves(rows, names, key, figs / name, title):
            lines += [f"![{title}]({figs.name}/{name})", ""]
    if "cost" in extra:
        c = extra["cost"]
        lines += [
            "## Training cost per resolution",
            "",
            "`python -m export.experiments cost`: one training step (bf16, batch "
            f"{c['batch_size']}, 4 fruit per state, no data loading) per state, and what a "
            f"row of this budget ({c['train_states']} states x {c['epochs']} epochs) would "
            "take at that rate, before validation and data loading.",
            "",
            "| global/local | ms per state | projected row, s |",
            "| --- | --- | --- |",
        ]
        for key, v in c["rows"].items():
            lines.append(f"| {key} | {v['ms_per_state']:.1f} | {v['projected_row_s']} |")
        lines.append("")
    if "closedloop" in extra:
        c = extra["closedloop"]
        lines += [
            "## Closed-loop picking",
            "",
            f"`python -m export.experiments closedloop`: {c['clusters']} scenes (seed "
            f"{c['seed']}), each picked to the end by each policy on its own, re-rendered after "
            f"every pick. Model: `{_rel(c['model'])}`. A blocked pick takes a fruit that another "
            "fruit still covers by at least 12 % (where a gripper collides); it is avoidable "
            "when a free fruit was there to pick instead. When every fruit left is blocked "
            "(often by a green fruit, never picked), any policy must make a blocked pick.",
            "",
            "| policy | picks | blocked picks | of them avoidable | blocked-pick rate "
            "| clusters cleared clean | first pick blocked |",
            "|" + " --- |" * 7,
        ]
        for name, p in c["policies"].items():
            lines.append(
                f"| {name} | {p['picks']} | {p['blocked_picks']} "
                f"| {p['avoidable_blocked_picks']} | {p['blocked_pick_rate']:.3f} "
                f"| {p['clusters_cleared_clean']:.3f} | {p['first_pick_blocked']:.3f} |"
            )
        lines.append("")
    if "robustness" in extra:
        r = extra["robustness"]
        names = ["GL-SeqNet", *BASELINES]
        lines += [
            "## Robustness",
            "",
            f"`python -m export.experiments robustness`, model `{_rel(r['model'])}`: Top-1 / PMR "
            "with each box edge moved by up to the given fraction of the box size, and on a "
            f"shifted test set ({', '.join(f'{k} {v}' for k, v in r['shifted_params'].items())}).",
            "",
            "| set | " + " | ".join(names) + " |",
            "|" + " --- |" * (len(names) + 1),
        ]
        for label, s in r["sets"].items():
            cells = [f"{s['top1']:.3f} / {s['pmr']:.3f}"]
            cells += [f"{s['baselines'][n]['top1']:.3f} / {s['baselines'][n]['pmr']:.3f}"
                      for n in BASELINES]  # fmt: skip
            lines.append(f"| {label} ({s['n_states']} states) | " + " | ".join(cells) + " |")
        lines.append("")
        if "harvest_without_image" in r:
            lines += [
                "The same model on the test states as a harvest without a new image makes them "
                "(the first image, each harvested fruit painted out by `service.inpaint` with "
                "holes filled at up to the given width, the service's default being "
                "24 px):",
                "",
                "| max hole px | Top-1 | PMR |",
                "| --- | --- | --- |",
            ]
            for hole, v in r["harvest_without_image"].items():
                lines.append(f"| {hole} | {v['top1']:.3f} | {v['pmr']:.3f} |")
            lines.append("")
    if "inpainting" in extra:
        p = extra["inpainting"]
        lines += [
            "## Inpainted vs exact post-harvest states",
            "",
            f"`python -m export.experiments inpainting`: the shipped weights fine-tuned "
            f"{p['epochs']} epochs on {p['clusters']} clusters (seed {SEEDS['inpaint']}), once "
            "on exactly re-rendered states and once on states rebuilt by inpainting (exact "
            "ranks kept), both scored on exact and on inpainted held-out states.",
            "",
            "| trained on | exact test Top-1 / PMR | inpainted test Top-1 / PMR |",
            "| --- | --- | --- |",
        ]
        for kind, v in [("the --init weights, not fine-tuned", {"test": p["shipped"]}),
                        *[(f"{k} states", v) for k, v in p["rows"].items()]]:  # fmt: skip
            e, i = v["test"]["exact"], v["test"]["inpainted"]
            lines.append(
                f"| {kind} | {e['top1']:.3f} / {e['pmr']:.3f} | {i['top1']:.3f} / {i['pmr']:.3f} |"
            )
        lines.append("")
    discussion = results / "discussion.md"
    if discussion.is_file():
        lines += [discussion.read_text().strip(), ""]
    text = "\n".join(lines)
    out_md.write_text(text)
    return text


# ------------------------------------------------------------------------------------ main


def _paths(budget: str, results: Path | None) -> dict:
    base = ROOT / "runs" / "experiments" / budget
    default = ROOT / "docs" / "results" if budget == "full" else base / "results"
    return {
        "data": ROOT / "data" / "experiments",
        "runs": base,
        "results": results or default,
    }


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument(
        "command",
        choices=[*GRIDS, "closedloop", "robustness", "inpainting", "latency", "cost", "report"],
    )
    ap.add_argument("--budget", choices=sorted(BUDGETS), default="full")
    ap.add_argument("--results", type=Path, default=None, help="folder of cached row results")
    ap.add_argument("--data-root", type=Path, default=None, help="generated datasets")
    ap.add_argument("--runs", type=Path, default=None, help="training run folders")
    ap.add_argument("--md", type=Path, default=None, help="report path (default: results.md)")
    ap.add_argument("--model", type=Path, default=ROOT / "weights" / "glseqnet.onnx")
    ap.add_argument("--init", type=Path, default=ROOT / "weights" / "glseqnet.pt")
    ap.add_argument(
        "--row", action="append", default=None, metavar="NAME",
        help="only this row of the grid (repeatable), e.g. listnet-g224-l224; rows can then "
        "train in parallel processes (OMP_NUM_THREADS=1 each)",
    )  # fmt: skip
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    paths = _paths(args.budget, args.results)
    if args.data_root:
        paths["data"] = args.data_root
    if args.runs:
        paths["runs"] = args.runs
    paths["results"].mkdir(parents=True, exist_ok=True)
    b = BUDGETS[args.budget]
    if args.command in GRIDS:
        run_grid(args.command, args.budget, paths, args.row)
    elif args.command == "latency":
        run_latency(args.budget, paths)
    elif args.command != "report":
        if args.command == "closedloop":
            doc = closed_loop(args.model, b.test_clusters)
        elif args.command == "cost":
            doc = training_cost(args.budget, datasets(args.budget, paths["data"]))
        elif args.command == "robustness":
            doc = robustness(args.model, args.budget, paths)
        else:
            doc = inpainting(args.init, args.budget, paths)
        (paths["results"] / f"{args.command}.json").write_text(json.dumps(doc, indent=1))
    md = args.md or (
        ROOT / "docs" / "results.md" if args.budget == "full" else paths["results"] / "results.md"
    )
    report(paths["results"], md)
    print(json.dumps({"command": args.command, "results": str(paths["results"]), "md": str(md)}))


if __name__ == "__main__":
    main()
