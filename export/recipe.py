r"""The one recipe of the shipped weights: every stage from the repository and the real photos.

    python -m export.recipe weights/recipe.json            # make weights
    python -m export.recipe weights/recipe.json --cv       # make cv: the cross-validated figures

Stages, each skipped where it ran before with the same arguments, so a run cut short goes on
where it stopped (``<run>/stages.json`` records the stages done and a fingerprint of each
one's arguments; the fine-tuning itself resumes from its last epoch). A stage whose arguments
changed in the recipe runs again, with every stage after it: a new ``base_share`` makes a new
soup. A fine-tuning trained with other options is refused (``export.realtune``): give the
recipe another ``run`` folder. Delete ``stages.json`` to run every stage again:

1. ``data``: the synthetic sets the recipe names (``export.synth``; a style ``hard/<family>``
   makes that family of ``export.hardcases``, in a folder named after it).
2. ``tune-K``: the committed base checkpoint fine-tuned on every real cluster with synthetic
   states mixed in (``export.realtune --folds 0``), once per part of the recipe's ``soup``
   (each part's options over ``tune``'s), into ``<run>/part-K``; then ``soup``: the mean of
   the parts' weights (``export.realtune.soup``, ``<run>/soup.pt``), with the base's own
   weights in it at the recipe's ``base_share`` (0 where absent).
3. ``export``: TorchScript, ONNX, parity and the bf16 gate (``export.export --no-int8``),
   then the onnxruntime int8 model and the OpenVINO int8 IR, each calibrated on synthetic
   states and the real clusters (``export.quantize``).
4. ``prior``: the harvest prior fitted on synthetic harvests (``export.prior``).
5. ``gates``: every precision gate measured again, on synthetic states and on the real
   clusters (``export.gates``): ``auto`` serves only a backend that changed nothing there.

``--cv`` runs the same fine-tunings once per fold of photos instead, averages each fold's
parts and scores each fold's held-out photos (``export.real``), the figures that chose the
recipe. Each stage's time is printed and kept in ``<run>/stages.json``.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import logging
import shutil
import time
from dataclasses import asdict, fields, is_dataclass
from pathlib import Path

from export import export as export_cli
from export import gates, hardcases, prior, quantize, real, synth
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


INT8_HOLDOUT_FOLDS = 2  # photo folds the int8 calibration is checked on, each left out once
# The recipe's keys each later stage reads: a change elsewhere in the recipe (its "about")
# does not make it run again.
EXPORT = ("gate_data", "calibration_data", "calibration_states", "real_clusters")
PRIOR = ("prior_data", "prior_clusters")
GATES = ("real_clusters", "gate_data")


def only(recipe: dict, *keys: str) -> dict:
    return {k: recipe[k] for k in keys}


HARD = "hard/"  # a synthetic set's style "hard/<family>": that family of export.hardcases


def hard_family(spec: dict) -> str:
    """The hard-case family a synthetic set's spec names (its style ``hard/<family>``), or ""."""
    return spec["style"].removeprefix(HARD) if spec["style"].startswith(HARD) else ""


def made_otherwise(out: Path, spec: dict) -> str:
    """How the generator's dataset under ``out`` differs from ``spec`` (its style, clusters
    and seed, and this picking rule), as "seed 41 -> 42"; "" where it matches. A dataset
    made otherwise (imported, say) is refused: the recipe would write over it."""
    made = json.loads((out / "dataset.json").read_text()).get("generator") or {}
    maker = "export.hardcases" if hard_family(spec) else "export.synth"
    if made.get("name") != maker:
        raise SystemExit(
            f"{out} holds a dataset that {maker} did not make, and the recipe's "
            "synthetic sets are made there: name another folder in the recipe"
        )
    style = (made.get("params") or {}).get("style")
    then = {
        "style": HARD + str(made.get("family")) if maker == "export.hardcases" else style,
        "clusters": made.get("clusters"),
        "seed": made.get("seed"),
        "rule": made.get("rule", 1),
    }
    now = {k: spec[k] for k in ("style", "clusters", "seed")} | {"rule": synth.RULE_VERSION}
    return ", ".join(f"{k} {then[k]} -> {now[k]}" for k in now if then[k] != now[k])


def make_data(recipe: dict) -> None:
    for name, spec in recipe["synthetic"].items():
        out = Path(name)
        family = hard_family(spec)
        if family and (family not in hardcases.FAMILIES or out.name != family):
            raise SystemExit(
                f"{name}: a set of style {spec['style']} must be one of "
                f"{', '.join(HARD + f for f in hardcases.FAMILIES)}, in a folder named {family}"
            )
        if (out / "dataset.json").is_file():
            changed = made_otherwise(out, spec)
            if not changed:
                continue
            log.info("%s was made with other settings (%s): made again", out, changed)
            shutil.rmtree(out)
        if family:
            hardcases.generate(out.parent, spec["clusters"], spec["seed"], [family])
            continue
        synth.main(
            ["--out", name, "--style", spec["style"], "--clusters", str(spec["clusters"]),
             "--seed", str(spec["seed"])]
        )  # fmt: skip


def make_export(recipe: dict, checkpoint: Path, weights: Path) -> None:
    gate_data = recipe["gate_data"]
    export_cli.main(
        ["--checkpoint", str(checkpoint), "--out", str(weights), "--data", gate_data, "--no-int8"]
    )
    # Both int8 models, calibrated on the real clusters too; onnxruntime's also counts
    # what it changes on photos left out of its calibration (export.quantize --real-holdout).
    for runtime, extra in (
        ("onnxruntime", ["--real-holdout", str(INT8_HOLDOUT_FOLDS)]),
        ("openvino", []),
    ):
        quantize.main(
            ["--model", str(weights / "glseqnet.onnx"), "--runtime", runtime, "--card",
             "--data", gate_data, "--calibration-data", recipe["calibration_data"],
             "--calibration", str(recipe["calibration_states"]),
             "--calibration-real", *recipe["real_clusters"], *extra]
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


def fingerprint(args) -> str:
    """A short hash of a stage's arguments (options, paths, dataclasses)."""

    def simple(v):
        return asdict(v) if is_dataclass(v) and not isinstance(v, type) else str(v)

    plain = json.dumps(args, sort_keys=True, default=simple)
    return hashlib.sha256(plain.encode()).hexdigest()[:16]


class Stages:
    """Runs named stages in order, timing each, and records in ``path`` each one's time and
    the fingerprint of its arguments. A stage done before with the same arguments is
    skipped; one whose arguments changed runs again, and so does every stage after it."""

    def __init__(self, path: Path):
        self.path = path
        done = json.loads(path.read_text()) if path.is_file() else {}
        # a record without a fingerprint (written before there were any) counts as changed
        self.done = {k: v if isinstance(v, dict) else {"s": v} for k, v in done.items()}
        self.rerun = False  # a stage ran: every later one runs too

    def run(self, name: str, fn, *args) -> None:
        key, before = fingerprint(args), self.done.get(name)
        if before is not None and not self.rerun and before.get("key") == key:
            log.info("stage %s: done before (%.1f s), skipped", name, before["s"])
            return
        if before is not None:
            log.info("stage %s: its arguments or an earlier stage changed, run again", name)
        self.rerun = True
        t0 = time.perf_counter()
        log.info("stage %s", name)
        fn(*args)
        self.done[name] = {"s": round(time.perf_counter() - t0, 1), "key": key}
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.path.write_text(json.dumps(self.done, indent=1))
        log.info("stage %s: %.1f s", name, self.done[name]["s"])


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
    stages.run("data", make_data, only(recipe, "synthetic"))
    folders = fine_tunings(recipe, stages, run, 0)
    stages.run("soup", soup, folders, tune_config(recipe, run, 0), recipe.get("base_share", 0.0))
    stages.run("export", make_export, only(recipe, *EXPORT), run / "soup.pt", weights)
    stages.run("prior", make_prior, only(recipe, *PRIOR), weights)
    stages.run("gates", make_gates, only(recipe, *GATES), weights)


def cv_recipe(recipe: dict) -> None:
    out = Path(recipe["run"] + "-cv")
    stages = Stages(out / "stages.json")
    stages.run("data", make_data, only(recipe, "synthetic"))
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
