r"""Cross-validated real-photo figures when the camera or the light changes.

    python -m export.experiments.lighting runs/weights-cv [runs/other-cv ...] \
        [runs/weights-cv@0.25] [--base weights/base/glseqnet-base.pt] [--json runs/lighting.json]

A study, not part of the benchmark. The real clusters are plant-factory photos under pink LED
light and field photos in daylight; a robot's greenhouse may be lit and photographed
otherwise. Each row changes every photo as another camera or light would, before the cluster
is cropped as a robot sends it (``export.real.views``), and scores each cross-validated run
of ``make cv`` or ``export.realtune`` (a folder with ``scores.json`` and ``fold-K/last.pt``,
or a recipe's ``part-*/fold-K/last.pt``, whose mean is each fold's model, as the recipe's
soup takes it) on every cluster with the model of the fold that never saw its photo;
``RUN@SHARE`` mixes the base checkpoint into each fold's mean at that share, as a recipe's
``base_share`` does. Beside them: the base checkpoint (trained on no real photo) and
``reddest_first``.

The changes (``CHANGES``): ``grayworld`` balances each photo's channels to one grey (a
camera's automatic white balance, which takes the plant factory's LED cast away), ``warm``
a yellower light (blue 0.85, green 1.08), ``dark`` 0.6 of the exposure, ``lowres`` a third
of the resolution scaled back up (a cheaper camera, or a cluster further away).
"""

from __future__ import annotations

import argparse
import json
import logging
from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np

from export.data.realdata import RealCluster, load_clusters
from export.evaluation.baselines import reddest_first
from export.real import outcome, read_photos, totals, views
from export.realtune import held_out_scores, mean_model, score_views, soup_weights
from export.training.checkpoint import load_checkpoint

log = logging.getLogger(__name__)

ROOT = Path(__file__).resolve().parents[2]


def grayworld(photo: np.ndarray) -> np.ndarray:
    means = photo.reshape(-1, 3).astype(np.float64).mean(0)
    return np.clip(photo * (means.mean() / np.maximum(means, 1.0)), 0, 255).astype(np.uint8)


def warm(photo: np.ndarray) -> np.ndarray:
    return np.clip(photo * np.array([0.85, 1.08, 1.0]), 0, 255).astype(np.uint8)


def dark(photo: np.ndarray) -> np.ndarray:
    return np.clip(photo * 0.6, 0, 255).astype(np.uint8)


def lowres(photo: np.ndarray) -> np.ndarray:
    h, w = photo.shape[:2]
    small = cv2.resize(photo, (max(1, w // 3), max(1, h // 3)), interpolation=cv2.INTER_AREA)
    return cv2.resize(small, (w, h), interpolation=cv2.INTER_LINEAR)


CHANGES: dict[str, Callable[[np.ndarray], np.ndarray]] = {
    "none": lambda photo: photo,
    "grayworld": grayworld,
    "warm": warm,
    "dark": dark,
    "lowres": lowres,
}
METRICS = ("first", "occlusion", "ripeness")


def fold_checkpoints(run: Path, k: int) -> list[Path]:
    """The checkpoints whose mean is fold ``k``'s model in the run folder ``run``."""
    files = sorted(run.glob(f"part-*/fold-{k}/last.pt")) or sorted(run.glob(f"fold-{k}/last.pt"))
    if not files:
        raise SystemExit(f"{run}: no fold-{k}/last.pt (nor part-*/fold-{k}/last.pt)")
    return files


def run_and_share(run: Path) -> tuple[Path, float]:
    """``RUN@SHARE`` (the recipe's ``base_share``: that share of each fold's mean is the base
    checkpoint's weights) split; a plain folder has a share of 0."""
    folder, sep, share = str(run).rpartition("@")
    return (Path(folder), float(share)) if sep else (run, 0.0)


def fold_models(run: Path, folds: list[int], base: Path | None) -> dict:
    """{fold: (model, preprocessing)}: each fold's mean of ``run``, with the base checkpoint
    at ``RUN@SHARE``'s share of it, as the recipe's soup makes it."""
    folder, share = run_and_share(run)
    if share and base is None:
        raise SystemExit(f"{run}: a base share needs the base checkpoint (--base)")
    out = {}
    for k in folds:
        files = fold_checkpoints(folder, k)
        members = [*files, base] if share and base is not None else files
        out[k] = mean_model(members, soup_weights(len(files), share))
    return out


def read_run(run: Path) -> tuple[list[Path], list[int]]:
    """The clusters files and the fold of each cluster that ``run``'s scores.json records."""
    path = run / "scores.json"
    if not path.is_file():
        raise SystemExit(f"{run}: no scores.json, not a finished cross-validated run")
    doc = json.loads(path.read_text())
    return [Path(p) for p in doc["clusters"]], [int(f) for f in doc["folds"]]


def counts(clusters: list[RealCluster], scores: list) -> dict[str, list[float]]:
    """Right (a tie half) and out of how many, for each metric of ``METRICS``."""
    got = [outcome(c, np.asarray(s)) for c, s in zip(clusters, scores, strict=True)]
    return {m: [float(v) for v in totals(got, m)] for m in METRICS}


def lighting(
    runs: list[Path],
    clusters: list[RealCluster],
    folds: list[int],
    base: Path | None,
    changes: dict[str, Callable[[np.ndarray], np.ndarray]] = CHANGES,
    soup_base: Path | None = None,
) -> dict:
    """{change: {method: counts}}: each run scored with its fold models, the base (None: not
    scored) and ``reddest_first``, on every cluster's photo changed as ``changes`` say. A
    run given as ``RUN@SHARE`` mixes ``soup_base`` (default: ``base``) into each fold's mean."""
    soup_base = soup_base or base
    models = {str(r): fold_models(r, sorted(set(folds)), soup_base) for r in runs}
    if base is not None:
        model, pcfg, _ = load_checkpoint(base)
        models = {"base": {k: (model, pcfg) for k in sorted(set(folds))}} | models
    photos = read_photos(clusters)
    out: dict = {}
    for name, change in changes.items():
        vs = views(clusters, {p: change(im) for p, im in photos.items()})
        row = {}
        for method, per_fold in models.items():

            def score_fold(k: int, test: list, per_fold=per_fold) -> list:
                model, pcfg = per_fold[k]
                return score_views(model, pcfg, test)

            scores = held_out_scores(vs, folds, score_fold)
            row[method] = counts(clusters, scores)
        row["reddest_first"] = counts(clusters, [reddest_first(v.image, v.boxes) for v in vs])
        out[name] = row
        log.info("%s: %s", name, row)
    return out


def format_table(result: dict) -> str:
    methods = list(next(iter(result.values())))
    lines = [
        "| change | " + " | ".join(methods) + " |",
        "| --- |" + " --- |" * len(methods),
    ]
    for name, row in result.items():
        cells = [" / ".join(f"{row[m][k][0]:g}" for k in METRICS) for m in methods]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    totals = " / ".join(str(int(v[1])) for v in next(iter(result.values()))[methods[0]].values())
    lines.append(f"\nEach cell: first picks free / occlusion pairs / ripeness pairs, of {totals}.")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(message)s")
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("runs", type=Path, nargs="+", help="cross-validated run folders")
    ap.add_argument("--base", type=Path, default=ROOT / "weights" / "base" / "glseqnet-base.pt")
    ap.add_argument("--no-base", action="store_true", help="leave the base checkpoint out")
    ap.add_argument("--json", type=Path, default=None, help="write every count here too")
    args = ap.parse_args(argv)
    files, folds = read_run(run_and_share(args.runs[0])[0])
    for r in args.runs[1:]:
        if read_run(run_and_share(r)[0]) != (files, folds):
            raise SystemExit(
                f"{r} was cross-validated on other clusters or folds than {args.runs[0]}"
            )
    clusters = [c for p in files for c in load_clusters(p)]
    base = None if args.no_base else args.base
    result = lighting(args.runs, clusters, folds, base, soup_base=args.base)
    print(format_table(result))
    if args.json is not None:
        args.json.write_text(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
