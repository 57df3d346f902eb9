"""docs/results.md from the cached result files: report.md.tmpl's sections, filled in order."""

from __future__ import annotations

import functools
import json
import re
from pathlib import Path
from string import Template

from export.evaluation.baselines import BASELINES
from export.experiments.grids import GRIDS, PAPER, ROOT, SEEDS

TEMPLATE = Path(__file__).with_name("report.md.tmpl")
# (file, grid whose rows it plots, curve key(s), title): the paper's figures and one more.
FIGURES = [
    ("fig4_training_loss.png", "table1", "train_loss", "Training loss, Table 1 rows (cf. Fig. 4)"),
    ("fig5_validation.png", "table1", ("val_top1", "val_pmr"), "Validation, Table 1 (cf. Fig. 5)"),
    ("fig8_global_resolution.png", "table2", ("val_top1", "val_pmr"),
     "Validation, Table 2 (cf. Fig. 8)"),
    ("losses_validation.png", "losses", ("val_top1", "val_pmr"), "Validation, losses"),
]  # fmt: skip
LATENCY_INFO = ("source", "threads", "runs")  # the keys of latency_ms that are not timings


@functools.cache
def sections() -> dict[str, Template]:
    """The template's sections by name; the text before the first marker is its comment."""
    parts = re.split(r"^<!-- (\w+) -->\n", TEMPLATE.read_text(), flags=re.M)
    pairs = zip(parts[1::2], parts[2::2], strict=True)
    return {name: Template(body.strip("\n")) for name, body in pairs}


def _fill(name: str, **values) -> str:
    return sections()[name].substitute(values)


def load_results(results: Path) -> tuple[dict[str, dict], dict[str, dict]]:
    """(trained rows by name, the other experiments' results by command)."""
    rows: dict[str, dict] = {}
    extra: dict[str, dict] = {}
    for path in sorted(results.glob("*.json")):
        doc = json.loads(path.read_text())
        (rows if "row" in doc else extra)[path.stem] = doc
    return rows, extra


def _rel(path: str) -> str:
    p = Path(path)
    return str(p.relative_to(ROOT)) if p.is_absolute() and p.is_relative_to(ROOT) else str(p)


def _f(v, spec: str = ".3f") -> str:
    return "—" if v is None else format(v, spec)


def _threads_line(rows: dict) -> str:
    """Training threads of the rows, e.g. "2 threads (1 thread: row-a, row-b)."."""
    by: dict[int, list[str]] = {}
    for name, doc in sorted(rows.items()):
        by.setdefault(doc["env"]["threads"], []).append(name)
    common = max(by, key=lambda t: len(by[t]))
    rest = [f"{t} thread{'s' * (t != 1)}: {', '.join(n)}" for t, n in by.items() if t != common]
    return f"{common} threads" + (f" ({'; '.join(rest)})" if rest else "") + "."


def budget_values(rows: dict[str, dict]) -> dict:
    """The budget section's numbers, from the first row (every row shares budget and data)."""
    r = next(iter(rows.values()))
    b, d = r["budget"], r["data"]
    n_test = d["test"]["states"]
    return {
        "budget": b["name"],
        "epochs": b["epochs"],
        "batch_size": b["batch_size"],
        **{f"{split}_{k}": d[split][k] for split in d for k in ("clusters", "states", "seed")},
        "cpu": r["env"]["cpu"],
        "torch": r["env"]["torch"],
        "threads": _threads_line(rows),
        "top1": f"{r['top1']:.2f}",
        "two_se": f"{2 * (r['top1'] * (1 - r['top1']) / n_test) ** 0.5:.3f}",
    }


def grid_rows(grid: str, rows: dict[str, dict]) -> list[str]:
    lines = []
    for row in GRIDS[grid]:
        r = rows.get(row.name)
        paper = PAPER.get(row.name, (None,) * 4)
        if r is None:
            lines.append(
                f"| {row.name} | {row.global_size} | {row.local_size} | {row.loss} | not run yet "
                f"| | {_f(paper[0])} | {_f(paper[1])} | | | | | |"
            )
            continue
        lat = r.get("latency_ms") or {}
        fast = [(v, k) for k, v in lat.items() if k not in LATENCY_INFO]
        fastest, fast_name = min(fast) if fast else (None, "")
        lines.append(
            f"| {row.name} | {row.global_size} | {row.local_size} | {row.loss} | {r['top1']:.3f} "
            f"| {r['pmr']:.3f} | {_f(paper[0])} | {_f(paper[1])} "
            f"| {_f(lat.get('onnxruntime'), '.2f')} "
            f"| {_f(fastest, '.2f')} {fast_name} | {r['gmac']:.3f} | {r['train_seconds']:.0f} "
            f"| {r['epochs_to_best']}/{r['epochs']} |"
        )
    return lines


def plot_curves(rows: dict[str, dict], names: list[str], key, path: Path, title: str) -> bool:
    """Per-epoch curves of the named rows that exist; False (no file) when none does."""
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


def cost_section(c: dict) -> str:
    rows = [
        f"| {key} | {v['ms_per_state']:.1f} | {v['projected_row_s']} |"
        for key, v in c["rows"].items()
    ]
    return _fill(
        "cost",
        batch_size=c["batch_size"],
        train_states=c["train_states"],
        epochs=c["epochs"],
        rows="\n".join(rows),
    )


def closedloop_section(c: dict) -> str:
    rows = [
        f"| {name} | {p['picks']} | {p['blocked_picks']} "
        f"| {p['avoidable_blocked_picks']} | {p['blocked_pick_rate']:.3f} "
        f"| {p['clusters_cleared_clean']:.3f} | {p['first_pick_blocked']:.3f} |"
        for name, p in c["policies"].items()
    ]
    return _fill(
        "closedloop", clusters=c["clusters"], seed=c["seed"], model=_rel(c["model"]),
        rows="\n".join(rows),
    )  # fmt: skip


def robustness_sections(r: dict) -> list[str]:
    names = ["GL-SeqNet", *BASELINES]
    table = ["| set | " + " | ".join(names) + " |", "|" + " --- |" * (len(names) + 1)]
    for label, s in r["sets"].items():
        cells = [f"{s['top1']:.3f} / {s['pmr']:.3f}"]
        cells += [f"{s['baselines'][n]['top1']:.3f} / {s['baselines'][n]['pmr']:.3f}"
                  for n in BASELINES]  # fmt: skip
        table.append(f"| {label} ({s['n_states']} states) | " + " | ".join(cells) + " |")
    shifted = ", ".join(f"{k} {v}" for k, v in r["shifted_params"].items())
    out = [_fill("robustness", model=_rel(r["model"]), shifted=shifted, table="\n".join(table))]
    if "harvest_without_image" in r:
        rows = [
            f"| {hole} | {v['top1']:.3f} | {v['pmr']:.3f} |"
            for hole, v in r["harvest_without_image"].items()
        ]
        out.append(_fill("harvest_without_image", rows="\n".join(rows)))
    return out


def inpainting_section(p: dict) -> str:
    kinds = [("the --init weights, not fine-tuned", {"test": p["shipped"]}),
             *[(f"{k} states", v) for k, v in p["rows"].items()]]  # fmt: skip
    rows = []
    for kind, v in kinds:
        e, i = v["test"]["exact"], v["test"]["inpainted"]
        rows.append(
            f"| {kind} | {e['top1']:.3f} / {e['pmr']:.3f} | {i['top1']:.3f} / {i['pmr']:.3f} |"
        )
    return _fill(
        "inpainting", epochs=p["epochs"], clusters=p["clusters"], seed=SEEDS["inpaint"],
        rows="\n".join(rows),
    )  # fmt: skip


def report(results: Path, out_md: Path) -> str:
    """Writes ``out_md`` and its figures (``<stem>_figures/``) from the files in ``results``."""
    rows, extra = load_results(results)
    figs = out_md.parent / (out_md.stem + "_figures")
    figs.mkdir(parents=True, exist_ok=True)
    shown = results.relative_to(ROOT) if results.is_relative_to(ROOT) else results
    blocks = [_fill("page", results=shown)]
    if rows:
        blocks.append(_fill("budget", **budget_values(rows)))
    for grid in GRIDS:
        table = _fill("grid_table", rows="\n".join(grid_rows(grid, rows)))
        blocks.append(_fill(grid, table=table))
    for name, grid, key, title in FIGURES:
        if plot_curves(rows, [r.name for r in GRIDS[grid]], key, figs / name, title):
            blocks.append(_fill("figure", title=title, path=f"{figs.name}/{name}"))
    if "cost" in extra:
        blocks.append(cost_section(extra["cost"]))
    if "closedloop" in extra:
        blocks.append(closedloop_section(extra["closedloop"]))
    if "robustness" in extra:
        blocks += robustness_sections(extra["robustness"])
    if "inpainting" in extra:
        blocks.append(inpainting_section(extra["inpainting"]))
    discussion = results / "discussion.md"
    if discussion.is_file():
        blocks.append(discussion.read_text().strip())
    text = "\n\n".join(blocks) + "\n"
    out_md.write_text(text)
    return text
