"""``python -m export.experiments``: run one command, then rewrite the report."""

from __future__ import annotations

import argparse
import json
import logging
from pathlib import Path

from export.experiments import __doc__ as OVERVIEW
from export.experiments.closedloop import closed_loop
from export.experiments.grids import BUDGETS, GRIDS, ROOT, datasets
from export.experiments.inpainting import inpainting
from export.experiments.report import report
from export.experiments.robustness import robustness
from export.experiments.rows import run_grid, run_latency, training_cost

COMMANDS = [*GRIDS, "closedloop", "robustness", "inpainting", "latency", "cost", "report"]


def default_paths(budget: str, results: Path | None) -> dict:
    base = ROOT / "runs" / "experiments" / budget
    default = ROOT / "docs" / "results" if budget == "full" else base / "results"
    return {
        "data": ROOT / "data" / "experiments",
        "runs": base,
        "results": results or default,
    }


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(
        prog="python -m export.experiments",
        description=OVERVIEW,
        formatter_class=argparse.RawTextHelpFormatter,
    )
    ap.add_argument("command", choices=COMMANDS)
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
    return ap.parse_args(argv)


def run_command(command: str, budget: str, paths: dict, args: argparse.Namespace) -> None:
    """A grid trains its missing rows, latency re-times them, the others cache one JSON."""
    if command in GRIDS:
        run_grid(command, budget, paths, args.row)
        return
    if command == "latency":
        run_latency(budget, paths)
        return
    if command == "report":
        return
    if command == "closedloop":
        doc = closed_loop(args.model, BUDGETS[budget].test_clusters)
    elif command == "cost":
        doc = training_cost(budget, datasets(budget, paths["data"]))
    elif command == "robustness":
        doc = robustness(args.model, budget, paths)
    else:
        doc = inpainting(args.init, budget, paths)
    (paths["results"] / f"{command}.json").write_text(json.dumps(doc, indent=1))


def main(argv: list[str] | None = None) -> None:
    args = parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    paths = default_paths(args.budget, args.results)
    if args.data_root:
        paths["data"] = args.data_root
    if args.runs:
        paths["runs"] = args.runs
    paths["results"].mkdir(parents=True, exist_ok=True)
    run_command(args.command, args.budget, paths, args)
    md = args.md or (
        ROOT / "docs" / "results.md" if args.budget == "full" else paths["results"] / "results.md"
    )
    report(paths["results"], md)
    print(json.dumps({"command": args.command, "results": str(paths["results"]), "md": str(md)}))
