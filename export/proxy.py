"""The sim-to-real proxy: models and heuristics on what the training generator leaves out.

    python -m export.proxy --model weights/glseqnet.onnx --model shipped=runs/old.onnx \\
        --json docs/results/proxy.json --markdown docs/results/proxy.md

No real greenhouse photo is on these machines, so a model is judged on sets the training
distribution does not hold, besides the default generator's own held-out seed:

- ``greenhouse``: the default ("greenhouse") style, a seed no training run uses (4244).
- ``heldout_style``: the "heldout" style (matte shading, extra-close framing, sky and
  concrete backgrounds), never used in training (seed 4245).
- ``classic``: the first generator's look on its held-out seed (4242, 150 clusters).
- ``hard/<family>``: the hard cases of ``export.hardcases`` (seed 7).
- ``inpainted``: the greenhouse and classic sets' harvests without a new image, as a
  picking session answers them (``session``: ``export.evaluate.session_walk``, the
  service's own path, which paints its working image) and with the whole first image
  painted at full resolution (``full``); ``inpainted_full``: the greenhouse set inpainted at
  full resolution, as training data is.

For every set: Top-1, PMR, the first pick free (of the states that hold a blocked fruit
and a free one, the share whose first pick is free: the real benchmark's first figure, and
the error a gripper pays for), the blocked-before-free pair accuracy (the fraction of
(blocked, free) fruit pairs of a state where the free fruit scores higher) and the order of
two blocked fruit, for every model and every heuristic of ``export.evaluation.baselines``.
The sets are generated under ``--data`` once.
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import numpy as np

from export import hardcases
from export.data.images import decode_bgr
from export.dataset import inpainted_copy, load_states
from export.evaluate import score_encoded, service_inpaint_scores
from export.evaluation.baselines import BASELINES
from export.evaluation.metrics import ranking_metrics
from export.synth import SceneGeometry, SynthParams, current_rule, generate, priorities
from service.runtime.ranker import Ranker

SETS = {  # name: (style, seed, clusters)
    "greenhouse": ("greenhouse", 4244, 150),
    "heldout_style": ("heldout", 4245, 150),
    "classic": ("classic", 4242, 150),
}
HARD_SEED, HARD_PER_FAMILY = 7, 60


def _stale(path: Path) -> bool:
    """Whether the set at ``path`` must be made (again): missing, or labelled by an older
    picking rule, whose files are removed."""
    if current_rule(path):
        return False
    shutil.rmtree(path, ignore_errors=True)
    return True


def build_sets(root: Path, clusters: int | None = None, per_family: int | None = None) -> dict:
    """{set name: dataset folder}, generating what is missing under ``root``, or labelled by
    an older picking rule (``synth.RULE_VERSION``), which is replaced."""
    out = {}
    for name, (style, seed, n) in SETS.items():
        path = root / name
        if _stale(path):
            generate(path, clusters or n, seed, SynthParams(style=style))
        out[name] = path
    hard = root / "hard"
    missing = [f for f in hardcases.FAMILIES if _stale(hard / f)]
    if missing:
        hardcases.generate(hard, per_family or HARD_PER_FAMILY, HARD_SEED, missing)
    for family in hardcases.FAMILIES:
        out[f"hard/{family}"] = hard / family
    return out


def blocked_flags(root: Path) -> dict[tuple[str, int], dict[str, bool]]:
    """{(cluster, state): {fruit id: blocked}} from each cluster's scene, by the picking rule."""
    doc = json.loads((root / "dataset.json").read_text())
    out = {}
    for cid in doc["clusters"]:
        ann = json.loads((root / cid / "annotations.json").read_text())
        scene = ann.get("scene")
        if scene is None:
            continue
        geometry = SceneGeometry(scene)
        present = {f["id"] for f in scene["fruits"]}
        for st in ann["states"]:
            pr = priorities(scene, present, geometry)
            out[(cid, int(st["state"]))] = {k: m["blocked"] for k, m in pr.items()}
            present = present - {st["harvested"]}
    return out


def pair_accuracy(samples: list[tuple[np.ndarray, list[bool]]]) -> tuple[float, int]:
    """(fraction of (blocked, free) pairs where the free fruit scores higher, pairs)."""
    right = total = 0
    for scores, blocked in samples:
        b = np.asarray(blocked, bool)
        s = np.asarray(scores, np.float64)
        diff = s[~b][:, None] - s[b][None, :]  # free minus blocked
        right += int((diff > 0).sum())
        total += diff.size
    return (right / total if total else float("nan")), total


def first_free_rate(samples: list[tuple[np.ndarray, list[bool]]]) -> tuple[float, int]:
    """(share of states holding a blocked and a free fruit whose highest score is a free
    fruit's, such states). A state of free fruit only, or of blocked only, cannot tell."""
    right = total = 0
    for scores, blocked in samples:
        b = np.asarray(blocked, bool)
        if b.all() or not b.any():
            continue
        total += 1
        right += int(not b[int(np.argmax(np.asarray(scores, np.float64)))])
    return (right / total if total else float("nan")), total


def blocked_order_accuracy(
    samples: list[tuple[np.ndarray, list[bool], np.ndarray]],
) -> tuple[float, int]:
    """(fraction of pairs of two blocked fruit of different ranks that the scores order as
    the ranks do, pairs). Neither fruit can be picked yet; their order is most of what PMR
    misses once the (blocked, free) pairs are right (docs/training.md)."""
    right = total = 0
    for scores, blocked, ranks in samples:
        b = np.asarray(blocked, bool)
        s = np.asarray(scores, np.float64)[b]
        r = np.asarray(ranks)[b]
        first = r[:, None] < r[None, :]  # the row fruit is ranked before the column fruit
        right += int((s[:, None] > s[None, :])[first].sum())
        total += int(first.sum())
    return (right / total if total else float("nan")), total


def _summary(pairs, blocked_pairs) -> dict:
    m = ranking_metrics(pairs)
    acc, n_pairs = pair_accuracy([(s, b) for s, b, _ in blocked_pairs])
    free, n_free = first_free_rate([(s, b) for s, b, _ in blocked_pairs])
    bb, n_bb = blocked_order_accuracy(blocked_pairs)
    return {
        "top1": m["top1"],
        "pmr": m["pmr"],
        "pair_acc": acc,
        "states": m["n"],
        "pairs": n_pairs,
        "first_free": free,
        "first_free_states": n_free,
        "blocked_order_acc": bb,
        "blocked_order_pairs": n_bb,
    }


def score_set(rankers: dict[str, Ranker], root: Path) -> dict:
    """{method: {"top1", "pmr", "pair_acc", "states", "pairs", "blocked_order_acc",
    "blocked_order_pairs"}} on one dataset folder."""
    if not rankers:  # the heuristics score the boxes as a model's POST /rank clips them
        raise ValueError("score_set needs at least one model")
    flags = blocked_flags(root)
    methods = [*rankers, *BASELINES]
    pairs: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {m: [] for m in methods}
    bpairs: dict[str, list[tuple[np.ndarray, list[bool], np.ndarray]]] = {m: [] for m in methods}
    for st in load_states(root):
        blob = st.image.read_bytes()
        image = decode_bgr(blob)
        scores = {}
        boxes = st.boxes.astype(np.float64)
        for name, ranker in rankers.items():
            scores[name], clipped = score_encoded(ranker, blob, st.ids, boxes.copy())
        for name, fn in BASELINES.items():
            scores[name] = fn(image, clipped)
        blocked = flags.get((st.cluster_id, st.index))
        for name in methods:
            pairs[name].append((scores[name], st.ranks))
            if blocked is not None:
                bpairs[name].append((scores[name], [blocked[i] for i in st.ids], st.ranks))
    return {name: _summary(pairs[name], bpairs[name]) for name in methods}


def run(models: dict[str, Path], data: Path, holes=(None, "session")) -> dict:
    sets = build_sets(data)
    rankers = {name: Ranker.from_files(path) for name, path in models.items()}
    out: dict[str, dict] = {"models": {k: str(v) for k, v in models.items()}, "sets": {}}
    for name, root in sets.items():
        out["sets"][name] = score_set(rankers, root)
    out["inpainted"] = {
        name: {s: service_inpaint_scores(path, sets[s], holes) for s in ("greenhouse", "classic")}
        for name, path in models.items()
    }
    # The same harvests as a training set would hold them (inpainted at full resolution).
    inpainted = data / "greenhouse-inpainted"
    _stale(inpainted)  # inpainted_copy makes what is missing
    inpainted = inpainted_copy(sets["greenhouse"], inpainted)
    out["sets"]["inpainted_full"] = score_set(rankers, inpainted)
    return out


def markdown(result: dict) -> str:
    """One table per set: Top-1, PMR and pair accuracy of every method."""
    lines = []
    for name, rows in result["sets"].items():
        first = next(iter(rows.values()))
        lines += [
            f"### {name} ({first['states']} states, {first['pairs']} blocked/free pairs, "
            f"{first['blocked_order_pairs']} blocked/blocked pairs, "
            f"{first['first_free_states']} states with a blocked and a free fruit)",
            "",
            "| method | Top-1 | PMR | first pick free | blocked-before-free pairs "
            "| blocked/blocked order |",
            "| --- | --- | --- | --- | --- | --- |",
        ]
        for method, r in rows.items():
            acc = "n/a" if r["pairs"] == 0 else f"{r['pair_acc']:.3f}"
            bb = "n/a" if r["blocked_order_pairs"] == 0 else f"{r['blocked_order_acc']:.3f}"
            ff = "n/a" if r["first_free_states"] == 0 else f"{r['first_free']:.3f}"
            lines.append(f"| {method} | {r['top1']:.3f} | {r['pmr']:.3f} | {ff} | {acc} | {bb} |")
        lines.append("")
    lines += ["### harvest without a new image (`session`: as a picking session answers it)", ""]
    lines += [
        "States after a pick split as the session's answer splits them: `named`, painting "
        "out a picked fruit reached some fruit left (the answer's `uncovered`), or `clear`. "
        "Scores after a pick include the model card's prior for what it uncovered, as the "
        "service adds it; `without prior`: the same states without it (n/a: the card has none).",
        "",
        "| model | set | painted | Top-1 | PMR | states | after a pick, named: Top-1 (states) "
        "| clear: Top-1 (states) | without prior: Top-1 |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for model, by_set in result["inpainted"].items():
        for name, by_hole in by_set.items():
            for hole, r in by_hole.items():
                parts = []
                for kind in ("named", "clear"):
                    part = r.get(f"after_pick_{kind}")
                    none = not part or not part["states"]
                    parts.append("n/a" if none else f"{part['top1']:.3f} ({part['states']})")
                plain = r.get("without_prior")
                lines.append(
                    f"| {model} | {name} | {hole} | {r['top1']:.3f} | {r['pmr']:.3f} "
                    f"| {r['states']} | {parts[0]} | {parts[1]} "
                    f"| {'n/a' if plain is None else format(plain['top1'], '.3f')} |"
                )
    return "\n".join(lines) + "\n"


def _model_arg(text: str) -> tuple[str, Path]:
    name, sep, path = text.partition("=")
    return (name, Path(path)) if sep else (Path(text).stem, Path(text))


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument(
        "--model", type=_model_arg, action="append", required=True, help="[NAME=]PATH, repeatable"
    )
    ap.add_argument("--data", type=Path, default=Path("data/proxy"), help="where the sets live")
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--markdown", type=Path, default=None)
    args = ap.parse_args(argv)
    result = run(dict(args.model), args.data)
    text = markdown(result)
    if args.json:
        args.json.write_text(json.dumps(result, indent=1))
    if args.markdown:
        args.markdown.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
