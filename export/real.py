r"""The real-photo benchmark: hand-annotated clusters of real photos, ranked as a robot sends them.

    python -m export.real --model weights/glseqnet.onnx \
        --clusters ../shared/real/tomato_plant/clusters.json --json runs/real.json \
        --sheet docs/real_misses.jpg
    python -m export.real --fold-scores runs/real-cv/scores.json --clusters ...  # cross-validated

Each cluster is cut out of its photo as a robot's camera frames it, JPEG-encoded and ranked
through the service's own path (``Ranker.load_cluster`` and ``Ranker.score``) on every
installed backend. Scored on what a person could tell from the photo:

- first pick free: the top-scored candidate is one of ``first_in``;
- occlusion pairs: each [front, back] pair of ``before`` is ordered front first;
- ripeness pairs: each [riper, less ripe] pair of ``ripe_before`` is ordered riper first;
- all pairs: the occlusion and ripeness pairs together.

Beside the model: every heuristic of ``export.evaluation.baselines``, a random order's
expectation and the fitted feature baseline (``export.evaluation.featurebase``), fitted on the
other folds' photos with the folds of ``export.data.realdata.photo_folds``. Intervals: 95 %
bootstrap over clusters, and a paired one of the model's all-pairs gain over the best
baseline. A tie counts half.
"""

from __future__ import annotations

import argparse
import json
import logging
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import cv2
import numpy as np

from export.data.images import decode_bgr, read_bgr
from export.data.realdata import (
    FOLDS,
    RealCluster,
    cluster_view,
    encode_view,
    load_clusters,
    photo_folds,
)
from export.evaluation.baselines import BASELINES
from export.evaluation.featurebase import fit_pairs, fruit_features
from service.config import Settings
from service.core.domain import Cluster, Fruit
from service.core.ranking import rank
from service.runtime.backends import BackendError
from service.runtime.card import ModelCard
from service.runtime.ranker import Ranker
from service.runtime.selection import load_backend, not_reduced

log = logging.getLogger(__name__)

METRICS = ("first", "occlusion", "ripeness", "pairs")
BACKENDS = ("onnxruntime", "onnxruntime-int8", "openvino", "openvino-int8", "openvino-bf16")
FITTED = "fitted features (cross-validated)"
BOOTSTRAP, CI_SEED = 2000, 7


@dataclass
class Outcome:
    """One method on one cluster: 1 right, 0 wrong, 0.5 a tie (or a random order's odds)."""

    first: float
    occlusion: list[float] = field(default_factory=list)
    ripeness: list[float] = field(default_factory=list)
    free: list[float] = field(default_factory=list)  # (free, blocked) pairs, for training

    @property
    def pairs(self) -> list[float]:
        return self.occlusion + self.ripeness

    def counts(self, metric: str) -> tuple[float, int]:
        if metric == "first":
            return self.first, 1
        values = getattr(self, metric)
        return float(sum(values)), len(values)


def _ordered(scores: np.ndarray, i: int, j: int) -> float:
    if scores[i] == scores[j]:
        return 0.5
    return float(scores[i] > scores[j])


def outcome(cluster: RealCluster, scores: np.ndarray) -> Outcome:
    """How ``scores`` [N] (the candidates of ``cluster``, in its order) rank the cluster."""
    scores = np.asarray(scores, np.float64)
    top = np.flatnonzero(scores == scores.max())
    first = float(np.mean([cluster.ids[i] in cluster.first_in for i in top]))

    def judged(pairs) -> list[float]:
        return [_ordered(scores, cluster.index(a), cluster.index(b)) for a, b in pairs]

    return Outcome(
        first, judged(cluster.before), judged(cluster.ripe_before), judged(cluster.free_pairs)
    )


def random_outcome(cluster: RealCluster) -> Outcome:
    """A random order's expectation: a free first pick with the free share, each pair 1/2."""
    first = len(cluster.first_in) / len(cluster.ids)
    half = [0.5] * len(cluster.before), [0.5] * len(cluster.ripe_before)
    return Outcome(first, half[0], half[1], [0.5] * len(cluster.free_pairs))


@dataclass
class View:
    """A cluster as the service receives it: the encoded crop, its pixels, its boxes."""

    cluster: RealCluster
    blob: bytes
    image: np.ndarray
    boxes: np.ndarray


def read_photos(clusters: list[RealCluster]) -> dict[Path, np.ndarray]:
    """Each photo the clusters are annotated in, read once."""
    return {path: read_bgr(path) for path in dict.fromkeys(c.photo for c in clusters)}


def views(clusters: list[RealCluster], photos: dict[Path, np.ndarray] | None = None) -> list[View]:
    """Each cluster as the service receives it; ``photos`` (``read_photos``) where read."""
    photos = read_photos(clusters) if photos is None else photos
    out = []
    for c in clusters:
        crop, boxes = cluster_view(c, photos[c.photo])
        blob = encode_view(crop)
        out.append(View(c, blob, decode_bgr(blob), boxes))
    return out


LIMITS = Settings().limits()  # the service's default limits


def service_scores(ranker: Ranker, view: View) -> np.ndarray:
    """Scores exactly as POST /rank computes them for the view's JPEG and boxes, without a
    cluster box (the crop is the cluster image), in the cluster's candidate order."""
    fruits = [Fruit(fid, b.copy()) for fid, b in zip(view.cluster.ids, view.boxes, strict=True)]
    got = rank(ranker, LIMITS, Cluster(view.blob, fruits, None), time.perf_counter())
    return np.array([got.scores[fid] for fid in view.cluster.ids], np.float64)


def installed_rankers(model: Path, kinds: tuple[str, ...] = BACKENDS) -> dict[str, Ranker]:
    """A Ranker for each backend that is installed here and has its model beside ``model``."""
    card = ModelCard.load(model.parent / "model.json")
    out = {}
    for kind in kinds:
        try:
            backend = load_backend(kind, model)
        except (BackendError, ImportError, RuntimeError) as exc:
            log.info("%s: not scored (%s)", kind, exc)
            continue
        why = not_reduced(kind, backend)
        if why is not None:
            log.info("%s: not scored (%s)", kind, why)
            continue
        out[kind] = Ranker(card, backend)
    return out


def fitted_scores(vs: list[View], folds: list[int]) -> list[np.ndarray]:
    """The fitted feature baseline's scores, each cluster's from a fit on the other folds."""
    feats = [fruit_features(v.image, v.boxes) for v in vs]
    pairs = [train_pairs(v.cluster) for v in vs]
    out: list[np.ndarray] = [np.zeros(0)] * len(vs)
    for k in sorted(set(folds)):
        train = [i for i, f in enumerate(folds) if f != k]
        fit = fit_pairs([feats[i] for i in train], [pairs[i] for i in train])
        for i, f in enumerate(folds):
            if f == k:
                out[i] = fit.score(feats[i])
    return out


def train_pairs(cluster: RealCluster) -> list[tuple[int, int]]:
    """(first, second) index pairs a fit learns from: occlusion, ripeness, free before blocked."""
    pairs = {*cluster.before, *cluster.ripe_before, *cluster.free_pairs}
    return sorted((cluster.index(a), cluster.index(b)) for a, b in pairs)


def totals(outcomes: list[Outcome], metric: str) -> tuple[float, int]:
    """Right (a tie half) and out of how many, over every cluster's ``outcomes``."""
    got = [o.counts(metric) for o in outcomes]
    return sum(h for h, _ in got), sum(c for _, c in got)


def rate(outcomes: list[Outcome], metric: str) -> float:
    hits, n = totals(outcomes, metric)
    return hits / n if n else float("nan")


def _resample_rates(outcomes: list[Outcome], metric: str, idx: np.ndarray) -> np.ndarray:
    hits = np.array([o.counts(metric)[0] for o in outcomes])
    counts = np.array([o.counts(metric)[1] for o in outcomes])
    return hits[idx].sum(1) / np.maximum(counts[idx].sum(1), 1)


def bootstrap_index(n: int, runs: int = BOOTSTRAP, seed: int = CI_SEED) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, n, (runs, n))


def interval(values: np.ndarray) -> list[float]:
    lo, hi = np.percentile(values, [2.5, 97.5])
    return [float(lo), float(hi)]


def summarize(outcomes: list[Outcome], idx: np.ndarray) -> dict:
    out = {}
    for m in METRICS:
        hits, n = totals(outcomes, m)
        out[m] = {
            "rate": rate(outcomes, m),
            "hits": float(hits),
            "n": int(n),
            "ci95": interval(_resample_rates(outcomes, m, idx)),
        }
    return out


def paired_gain(model: list[Outcome], base: list[Outcome], idx: np.ndarray, metric: str) -> dict:
    diff = _resample_rates(model, metric, idx) - _resample_rates(base, metric, idx)
    return {"gain": rate(model, metric) - rate(base, metric), "ci95": interval(diff)}


def baseline_outcomes(vs: list[View], fitted: list[np.ndarray]) -> dict[str, list[Outcome]]:
    """Every heuristic, the fitted baseline (its ``fitted_scores``) and a random order's
    expectation."""
    out: dict[str, list[Outcome]] = {}
    for name, fn in BASELINES.items():
        if name != "random":
            out[name] = [outcome(v.cluster, fn(v.image, v.boxes)) for v in vs]
    out[FITTED] = [outcome(v.cluster, s) for v, s in zip(vs, fitted, strict=True)]
    out["random (expected)"] = [random_outcome(v.cluster) for v in vs]
    return out


def fold_scores(path: Path, clusters: list[RealCluster], folds: list[int]) -> list[np.ndarray]:
    """A cross-validated run's scores (``export.realtune --folds K`` writes scores.json): each
    cluster scored by the model of the fold that never saw its photo."""
    doc = json.loads(path.read_text())
    if doc["folds"] != folds or len(doc["scores"]) != len(clusters):
        raise SystemExit(f"{path}: scored other clusters or folds than --clusters gives")
    return [np.asarray(s, np.float64) for s in doc["scores"]]


def disagreement(scores: list[np.ndarray], ref: list[np.ndarray], vs: list[View]) -> dict:
    """First picks changed and annotated pairs flipped against the reference's scores."""
    firsts = sum(int(np.argmax(s) != np.argmax(r)) for s, r in zip(scores, ref, strict=True))
    flipped = total = 0
    for s, r, v in zip(scores, ref, vs, strict=True):
        c = v.cluster
        for a, b in {*c.before, *c.ripe_before, *c.free_pairs}:
            i, j = c.index(a), c.index(b)
            total += 1
            flipped += int(np.sign(s[i] - s[j]) != np.sign(r[i] - r[j]))
    return {"first_picks_changed": firsts, "pairs_flipped": flipped, "pairs": total}


def benchmark(
    vs: list[View],
    model: Path | None = None,
    cv_scores: Path | None = None,
    kinds: tuple[str, ...] = BACKENDS,
    k: int = FOLDS,
) -> dict:
    """Every method's outcomes and figures on the clusters of ``vs`` (``views``; see the
    module's docstring)."""
    clusters = [v.cluster for v in vs]
    folds = photo_folds(clusters, k)
    fitted = fitted_scores(vs, folds)
    methods = baseline_outcomes(vs, fitted)
    scores: dict[str, list[np.ndarray]] = {}
    if cv_scores is not None:  # first: the contact sheet draws the first model's misses
        scores["model (cross-validated)"] = fold_scores(cv_scores, clusters, folds)
    if model is not None:
        for kind, ranker in installed_rankers(model, kinds).items():
            scores[f"model ({kind})"] = [service_scores(ranker, v) for v in vs]
    models = {
        name: [outcome(v.cluster, s) for v, s in zip(vs, ss, strict=True)]
        for name, ss in scores.items()
    }
    idx = bootstrap_index(len(vs))
    bases = {n: o for n, o in methods.items() if not n.startswith("random")}
    best = max(bases, key=lambda n: rate(bases[n], "pairs"))
    result = {
        "clusters": len(vs),
        "photos": len({c.photo.name for c in clusters}),
        "folds": folds,
        "best_baseline": best,
        "methods": {n: summarize(o, idx) for n, o in {**models, **methods}.items()},
        "gain_over_best": {n: paired_gain(o, bases[best], idx, "pairs") for n, o in models.items()},
        "per_cluster": {
            n: [asdict(x) | {"cluster": v.cluster.name} for x, v in zip(o, vs, strict=True)]
            for n, o in {**models, **methods}.items()
        },
        "scores": {n: [s.tolist() for s in ss] for n, ss in scores.items()},
    }
    if "model (onnxruntime)" in scores:
        ref = scores["model (onnxruntime)"]
        result["against_fp32"] = {
            n: disagreement(ss, ref, vs)
            for n, ss in scores.items()
            if n not in ("model (onnxruntime)", "model (cross-validated)")
        }
    result["fitted_misses"] = {
        n: model_on_fitted_misses(ss, fitted, vs) for n, ss in scores.items()
    }
    return result


def model_on_fitted_misses(scores: list[np.ndarray], fitted: list[np.ndarray], vs: list[View]):
    """The model's answer on each annotated pair the fitted baseline orders wrongly."""
    out = []
    for s, f, v in zip(scores, fitted, vs, strict=True):
        c = v.cluster
        for kind, pairs in (("occlusion", c.before), ("ripeness", c.ripe_before)):
            for a, b in pairs:
                i, j = c.index(a), c.index(b)
                if _ordered(f, i, j) < 1:
                    out.append(
                        {
                            "cluster": c.name,
                            "kind": kind,
                            "pair": [a, b],
                            "model_right": _ordered(s, i, j) == 1,
                        }
                    )
    return out


def format_table(result: dict) -> str:
    """The figures as a Markdown table: rate (hits / n) [95 % interval] per metric."""
    head = "| method | first pick free | occlusion pairs | ripeness pairs | all pairs |"
    lines = [head, "| --- | --- | --- | --- | --- |"]
    for name, figs in result["methods"].items():
        cells = []
        for m in METRICS:
            f = figs[m]
            lo, hi = f["ci95"]
            cells.append(f"{f['rate']:.3f} ({f['hits']:g}/{f['n']}) [{lo:.2f}, {hi:.2f}]")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    lines.append("")
    best = result["best_baseline"]
    for name, g in result["gain_over_best"].items():
        lo, hi = g["ci95"]
        lines.append(f"{name}: all-pairs gain over {best} {g['gain']:+.3f} [{lo:+.3f}, {hi:+.3f}]")
    for name, misses in result.get("fitted_misses", {}).items():
        right = sum(m["model_right"] for m in misses)
        lines.append(f"{name}: right on {right} of the {len(misses)} pairs {FITTED} orders wrongly")
    for name, d in result.get("against_fp32", {}).items():
        lines.append(
            f"{name} against fp32 onnxruntime: {d['first_picks_changed']} first picks changed, "
            f"{d['pairs_flipped']} of {d['pairs']} annotated pairs flipped"
        )
    return "\n".join(lines)


def contact_sheet(result: dict, vs: list[View], method: str, path: Path) -> int:
    """Tiles of the clusters ``method`` got wrong somewhere: each candidate numbered by the
    method's order, wrongly ordered pairs joined by a red line (front/riper end dotted);
    returns how many tiles it drew."""
    rows = result["per_cluster"][method]
    scores = result["scores"][method]
    tiles = []
    for v, row, s in zip(vs, rows, scores, strict=True):
        wrong = [p for p, x in zip(v.cluster.before, row["occlusion"], strict=True) if x < 1]
        wrong += [p for p, x in zip(v.cluster.ripe_before, row["ripeness"], strict=True) if x < 1]
        if row["first"] < 1 or wrong:
            tiles.append(_tile(v, np.asarray(s), wrong, row["first"] < 1))
    if not tiles:
        return 0
    cols = min(4, len(tiles))
    blank = np.zeros_like(tiles[0])
    grid = [
        tiles[i : i + cols] + [blank] * (cols - len(tiles[i : i + cols]))
        for i in range(0, len(tiles), cols)
    ]
    sheet = np.vstack([np.hstack(r) for r in grid])
    path.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(path), sheet, [cv2.IMWRITE_JPEG_QUALITY, 85])
    return len(tiles)


TILE = 360


def _tile(v: View, scores: np.ndarray, wrong, first_wrong: bool) -> np.ndarray:
    h, w = v.image.shape[:2]
    s = TILE / max(h, w)
    img = cv2.resize(v.image, (round(w * s), round(h * s)), interpolation=cv2.INTER_AREA)
    order = np.argsort(-scores, kind="stable")
    rank = {int(i): r + 1 for r, i in enumerate(order)}
    boxes = v.boxes * s
    for i, (x1, y1, x2, y2) in enumerate(boxes.astype(int)):
        free = v.cluster.ids[i] in v.cluster.first_in
        colour = (80, 220, 80) if free else (40, 160, 255)
        cv2.rectangle(img, (x1, y1), (x2, y2), colour, 1)
        cv2.putText(
            img,
            str(rank[i]),
            (x1 + 2, y1 + 14),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.45,
            (255, 255, 255),
            1,
            cv2.LINE_AA,
        )
    for a, b in wrong:
        pa, pb = (boxes[v.cluster.index(x)] for x in (a, b))
        ca = (int((pa[0] + pa[2]) / 2), int((pa[1] + pa[3]) / 2))
        cb = (int((pb[0] + pb[2]) / 2), int((pb[1] + pb[3]) / 2))
        cv2.line(img, ca, cb, (0, 0, 255), 2)
        cv2.circle(img, ca, 4, (0, 0, 255), -1)
    out = np.zeros((TILE + 18, TILE, 3), np.uint8)
    out[: img.shape[0], : img.shape[1]] = img
    label = v.cluster.name + ("  first pick blocked" if first_wrong else "")
    cv2.putText(out, label, (4, TILE + 13), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (230, 230, 230), 1)
    return out


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--clusters", type=Path, nargs="+", required=True, help="clusters.json files")
    p.add_argument("--model", type=Path, help="an fp32 ONNX model with model.json beside it")
    p.add_argument("--fold-scores", type=Path, help="scores.json of export.realtune --folds K")
    p.add_argument("--backends", nargs="+", default=list(BACKENDS), help="backends to try")
    p.add_argument("--limit", type=int, default=None, help="only the first N clusters")
    p.add_argument("--json", type=Path, help="write every figure and outcome here")
    p.add_argument("--sheet", type=Path, help="a contact sheet of the model's misses (JPEG)")
    args = p.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    clusters = [c for path in args.clusters for c in load_clusters(path)][: args.limit]
    vs = views(clusters)
    result = benchmark(vs, args.model, args.fold_scores, tuple(args.backends))
    print(f"{result['clusters']} clusters in {result['photos']} photos, {FOLDS} folds by photo")
    print(format_table(result))
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(result, indent=1))
    if args.sheet and result["scores"]:
        method = next(iter(result["scores"]))
        n = contact_sheet(result, vs, method, args.sheet)
        print(f"{args.sheet}: {n} clusters {method} got wrong somewhere")


if __name__ == "__main__":
    main()
