r"""The one recipe of the shipped weights: every stage from the repository and the real photos.

    python -m export.recipe weights/recipe.json            # make weights
    python -m export.recipe weights/recipe.json --cv       # make cv: the cross-validated figures

Stages, each skipped where its output is already there, so a run cut short goes on where it
stopped (``<run>/stages.json`` records the stages done; the fine-tuning itself resumes from
its last epoch; delete that file to run every stage again):

1. ``data``: the synthetic sets the recipe names (``export.synth``).
2. ``tune-K``: the committed base checkpoint fine-tuned on every real cluster with synthetic
   states mixed in (``export.realtune --folds 0``), once per part of the recipe's ``soup``
   (each part's options over ``tune``'s), into ``<run>/part-K``; then ``soup``: the mean of
   the parts' weights (``export.realtune.soup``, ``<run>/soup.pt``), with the base's own
   weights in it at the recipe's ``base_share`` (0 where absent).
3. ``export``: TorchScript, ONNX, onnxruntime int8, parity and precision gates
   (``export.export``), then the OpenVINO int8 IR (``export.quantize``).
4. ``prior``: the harvest prior fitted on synthetic harvests (``export.prior``).
5. ``gates``: every precision gate measured again, on synthetic states and on the real
   clusters (``export.gates``): ``auto`` serves only a backend that changed nothing there.

``--cv`` runs the same fine-tunings once per fold of photos instead, averages each fold's
parts and scores each fold's held-out photos (``export.real``), the figures that chose the
recipe. Each stage's time is printed and kept in ``<run>/stages.json``.
"""

from __future__ import annotations

import argparse
import json
import logging
import time
from dataclasses import fields
from pathlib import Path

from export import export as export_cli
from export import gates, prior, quantize, real, synth
from export.realtune import TuneConfig, soup, tune

log = logging.getLogger(__name__)


def load_recipe(path: Path) -> dict:
    doc = json.loads(path.read_text())
    for where, options in [("tune", doc["tune"]), *(("soup", p) for p in doc.get("soup", []))]:
        unknown = set(options) - {f.name for f in fields(TuneConfig)}
        if unknown:
            raise SystemExit(f"{path}: {where} has no option {sorted(unknown)}")
    return doc


def parts(recipe: dict) -> list[dict]:
    """The options of each fine-tuning whose weights are averaged: ``tune`` with each part
    of ``soup`` over it (one part, ``tune`` itself, without a soup)."""
    return [recipe["tune"] | part for part in recipe.get("soup", [{}])]


def tune_config(recipe: dict, out: Path, folds: int, options: dict | None = None) -> TuneConfig:
    t = dict(recipe["tune"] if options is None else options)
    if t.get("val"):
        t["val"] = Path(t["val"])
    if recipe.get("teacher"):  # another recipe, whose run (the same folds) is distilled
        t["teacher"] = Path(load_recipe(Path(recipe["teacher"]))["run"] + ("-cv" if folds else ""))
    return TuneConfig(
        init=Path(recipe["base"]),
        clusters=[Path(p) for p in recipe["real_clusters"]],
        out=out,
        synthetic=[Path(p) for p in recipe["tune_data"]],
        folds=folds,
        **t,
    )


def make_data(recipe: dict) -> None:
    for out, spec in recipe["synthetic"].items():
        if (Path(out) / "dataset.json").is_file():
            continue
        synth.main(
            ["--out", out, "--style", spec["style"], "--clusters", str(spec["clusters"]),
             "--seed", str(spec["seed"])]
        )  # fmt: skip


def make_export(recipe: dict, checkpoint: Path, weights: Path) -> None:
    gate_data = recipe["gate_data"]
    export_cli.main(["--checkpoint", str(checkpoint), "--out", str(weights), "--data", gate_data])
    quantize.main(
        ["--model", str(weights / "glseqnet.onnx"), "--runtime", "openvino", "--card",
         "--data", gate_data, "--calibration-data", recipe["calibration_data"],
         "--calibration", str(recipe["calibration_states"])]
    )  # fmt: skip


def make_prior(recipe: dict, weights: Path) -> None:
    prior.main(
        ["--model", str(weights / "glseqnet.onnx"), "--data", *recipe["prior_data"],
         "--clusters", str(recipe["prior_clusters"]), "--card"]
    )  # fmt: skip


def make_gates(recipe: dict, weights: Path) -> None:
    real = [Path(p) for p in recipe["real_clusters"]]
    card, _ = gates.regate(weights, Path(recipe["gate_data"]), real=real)
    for kind, gate in card.precision_gates.items():
        log.info("gate %s: passed %s, real %s", kind, gate.passed, gate.real)


class Stages:
    """Runs named stages in order, timing each, and records the times in ``path``."""

    def __init__(self, path: Path):
        self.path = path
        self.times = json.loads(path.read_text()) if path.is_file() else {}

    def run(self, name: str, fn, *args) -> None:
        if name in self.times:
            log.info("stage %s: done before (%.1f s), skipped", name, self.times[name])
            return
        t0 = time.perf_counter()
        log.info("stage %s", name)
        fn(*args)
        self.times[name] = round(time.perf_counter() - t0, 1)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.path.write_text(json.dumps(self.times, indent=1))
        log.info("stage %s: %.1f s", name, self.times[name])


def fine_tunings(recipe: dict, stages: Stages, run: Path, folds: int) -> list[Path]:
    """Runs each part's fine-tuning (stage ``tune-K``) into ``<run>/part-K``."""
    folders = []
    for k, options in enumerate(parts(recipe)):
        folders.append(run / f"part-{k}")
        stages.run(f"tune-{k}", tune, tune_config(recipe, folders[-1], folds, options))
    return folders


def weights_recipe(recipe: dict, weights: Path) -> None:
    run = Path(recipe["run"])
    stages = Stages(run / "stages.json")
    stages.run("data", make_data, recipe)
    folders = fine_tunings(recipe, stages, run, 0)
    stages.run("soup", soup, folders, tune_config(recipe, run, 0), recipe.get("base_share", 0.0))
    stages.run("export", make_export, recipe, run / "soup.pt", weights)
    stages.run("prior", make_prior, recipe, weights)
    stages.run("gates", make_gates, recipe, weights)


def cv_recipe(recipe: dict) -> None:
    out = Path(recipe["run"] + "-cv")
    stages = Stages(out / "stages.json")
    stages.run("data", make_data, recipe)
    folders = fine_tunings(recipe, stages, out, recipe["folds"])
    config = tune_config(recipe, out, recipe["folds"])
    stages.run("soup", soup, folders, config, recipe.get("base_share", 0.0))
    args = ["--fold-scores", str(out / "scores.json"), "--json", str(out / "real.json")]
    stages.run("score", real.main, ["--clusters", *recipe["real_clusters"], *args])


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("recipe", type=Path, help="the recipe (weights/recipe.json)")
    ap.add_argument("--weights", type=Path, default=Path("weights"), help="where they go")
    ap.add_argument("--cv", action="store_true", help="the cross-validated run instead")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(message)s")
    recipe = load_recipe(args.recipe)
    if args.cv:
        cv_recipe(recipe)
    else:
        weights_recipe(recipe, args.weights)


if __name__ == "__main__":
    main()
