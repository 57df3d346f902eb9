"""Evaluate an exported model on every state of every cluster of a dataset, beside heuristics.

    python -m export.evaluate --model weights/glseqnet.onnx --data /tmp/val [--box-jitter 0.1]

Runs the service's own path (box clipping, decoding, ``service.preprocess`` and
``service.ranker`` on onnxruntime, or TorchScript for a ``.ts`` file). Prints a table, then
as its last line one JSON object:
``{"model", "n_clusters", "n_states", "top1", "pmr", "box_jitter", "baselines": {...}}``.
``--box-jitter F`` moves each box edge by up to F of the box size (seeded), for the model and
the heuristics alike, as a detector's boxes would.
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Iterator
from pathlib import Path
from typing import NamedTuple

import numpy as np

from export.baselines import BASELINES
from export.dataset import load_states
from export.images import decode_bgr, read_bgr
from export.metrics import ranking_metrics
from service.domain import Fruit
from service.harvest import repainted, uncovered_prior
from service.inpaint import remove_fruit
from service.ranker import Ranker


def jitter_boxes(boxes: np.ndarray, fraction: float, rng: np.random.Generator) -> np.ndarray:
    if fraction <= 0:
        return boxes
    wh = np.tile(boxes[:, 2:] - boxes[:, :2], 2)
    return boxes + rng.uniform(-fraction, fraction, boxes.shape) * wh


def score_encoded(ranker: Ranker, blob: bytes, ids, boxes: np.ndarray):
    """(scores, clipped boxes) for an encoded image, exactly as POST /rank computes them."""
    fruits = [Fruit(fid, b) for fid, b in zip(ids, boxes, strict=True)]
    image, scale, _, _ = ranker.load_cluster(blob, fruits)
    boxes = np.stack([f.box for f in fruits])
    return ranker.score(image, boxes * scale), boxes


def evaluate(
    model: Path, data: Path, box_jitter: float = 0.0, seed: int = 0, backend: str | None = None
) -> dict:
    ranker = Ranker.from_files(model, backend=backend)
    states = load_states(data)
    rng = np.random.default_rng(seed)
    model_pairs: list[tuple[np.ndarray, np.ndarray]] = []
    base_pairs: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {name: [] for name in BASELINES}
    for st in states:
        blob = st.image.read_bytes()
        boxes = jitter_boxes(st.boxes.astype(np.float64), box_jitter, rng)
        scores, boxes = score_encoded(ranker, blob, st.ids, boxes)
        model_pairs.append((scores, st.ranks))
        image = decode_bgr(blob)
        for name, fn in BASELINES.items():
            base_pairs[name].append((fn(image, boxes), st.ranks))
    m = ranking_metrics(model_pairs)
    return {
        "model": str(model),
        "n_clusters": len({s.cluster_id for s in states}),
        "n_states": len(states),
        "top1": m["top1"],
        "pmr": m["pmr"],
        "box_jitter": box_jitter,
        "baselines": {
            name: {k: v for k, v in ranking_metrics(p).items() if k != "n"}
            for name, p in base_pairs.items()
        },
    }


class HarvestState(NamedTuple):
    """One state of a harvest without a new image, as ``harvest_walk`` makes it."""

    step: int  # 0: the first photo
    scores: np.ndarray  # the model's, on the painted image, without the prior
    boxes: np.ndarray  # as annotated in the first state
    ranks: np.ndarray
    picked: list[list[float]]  # the boxes painted out so far, the last pick last


def harvest_walk(
    ranker: Ranker, test: Path, hole: int | None, clusters: int | None = None
) -> Iterator[HarvestState]:
    """Every state of ``test`` (its first ``clusters``) made as a harvest without a new
    image makes it: the first state's image with every harvested fruit removed by
    ``service.inpaint`` at ``max_hole_px`` ``hole`` (None: full resolution), boxes as
    annotated in the first state."""
    doc = json.loads((test / "dataset.json").read_text())
    for cid in doc["clusters"][:clusters]:
        ann = json.loads((test / cid / "annotations.json").read_text())
        image = read_bgr(test / cid / ann["states"][0]["image"])
        first = {f["id"]: f["box"] for f in ann["states"][0]["fruits"]}
        picked: list[list[float]] = []
        for k, st in enumerate(ann["states"]):
            if k > 0:
                picked.append(first[ann["states"][k - 1]["harvested"]])
                image = remove_fruit(image, picked[-1], max_hole_px=hole)
            boxes = np.array([first[f["id"]] for f in st["fruits"]], np.float64)
            ranks = np.array([f["rank"] for f in st["fruits"]])
            yield HarvestState(k, ranker.score(image, boxes), boxes, ranks, list(picked))


def service_inpaint_scores(model: Path, test: Path, holes=(None, 48, 24, 16)) -> dict:
    """Top-1 / PMR when each state is made as a harvest without a new image makes it
    (``harvest_walk``), with the model card's prior for what each pick uncovered added to
    the scores after it, as the service adds it (``service.harvest.uncovered_prior``; where
    the card has one, ``without_prior`` gives the same states' figures without it).

    The states after a pick are also split as a session's answer splits them: ``named``,
    where painting out a picked fruit reached some fruit left (the answer's ``uncovered``,
    ``service.harvest.uncovered``), and ``clear``, where it reached none."""
    ranker = Ranker.from_files(model)
    weight, fitted = ranker.uncovered_weight, ranker.card.harvest is not None
    out = {}
    for hole in holes:
        pairs, plain = [], []
        split: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {"named": [], "clear": []}
        for st in harvest_walk(ranker, test, hole):
            scores = st.scores
            if st.step > 0:
                scores = scores + uncovered_prior(weight, st.boxes, st.picked[-1])
                named = any(repainted(b, p) for b in st.boxes for p in st.picked)
                split["named" if named else "clear"].append((scores, st.ranks))
            pairs.append((scores, st.ranks))
            plain.append((st.scores, st.ranks))
        m = ranking_metrics(pairs)
        row = {"top1": m["top1"], "pmr": m["pmr"], "states": m["n"]}
        for kind, part in split.items():
            pm = ranking_metrics(part)
            row[f"after_pick_{kind}"] = {"top1": pm["top1"], "states": pm["n"]}
        if fitted:
            pm = ranking_metrics(plain)
            row["without_prior"] = {"top1": pm["top1"], "pmr": pm["pmr"]}
        out["full" if hole is None else str(hole)] = row
    return out


def format_table(result: dict) -> str:
    rows = [("GL-SeqNet", result["top1"], result["pmr"])]
    rows += [(name, r["top1"], r["pmr"]) for name, r in result["baselines"].items()]
    lines = [
        f"{result['n_clusters']} clusters, {result['n_states']} states, "
        f"box jitter {result['box_jitter']}",
        f"{'method':<22}{'Top-1':>8}{'PMR':>8}",
    ]
    lines += [f"{name:<22}{top1:>8.3f}{pmr:>8.3f}" for name, top1, pmr in rows]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--model", type=Path, required=True)
    ap.add_argument("--data", type=Path, required=True)
    ap.add_argument("--box-jitter", type=float, default=0.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument(
        "--backend",
        choices=["onnxruntime", "onnxruntime-int8", "torchscript", "openvino", "openvino-bf16"],
        default=None,
        help="default: onnxruntime for .onnx, torchscript for .ts",
    )
    args = ap.parse_args(argv)
    result = evaluate(args.model, args.data, args.box_jitter, args.seed, args.backend)
    print(format_table(result))
    print(json.dumps(result))


if __name__ == "__main__":
    main()
