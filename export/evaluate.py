"""Evaluate an exported model on every state of every cluster of a dataset, beside heuristics.

    python -m export.evaluate --model weights/glseqnet.onnx --data /tmp/val [--box-jitter 0.1]

Runs the service's own path (box clipping, decoding, ``service.runtime.preprocess`` and
``service.runtime.ranker`` on onnxruntime, or TorchScript for a ``.ts`` file). Prints a table, then
as its last line one JSON object:
``{"model", "n_clusters", "n_states", "top1", "pmr", "box_jitter", "baselines": {...}}``.
``--box-jitter F`` moves each box edge by up to F of the box size (seeded), for the model and
the heuristics alike, as a detector's boxes would.
"""

from __future__ import annotations

import argparse
import json
import time
from collections.abc import Iterator
from pathlib import Path
from typing import NamedTuple

import numpy as np

from export.data.images import decode_bgr, read_bgr
from export.dataset import load_states
from export.evaluation.baselines import BASELINES
from export.evaluation.metrics import ranking_metrics
from service.config import Settings
from service.core.domain import Cluster, Fruit, Limits, Report, SessionView
from service.core.harvest import repainted, uncovered_prior
from service.core.picking import Picker
from service.core.sessions import SqliteStore
from service.runtime.inpaint import remove_fruit
from service.runtime.ranker import Ranker


def jitter_boxes(boxes: np.ndarray, fraction: float, rng: np.random.Generator) -> np.ndarray:
    if fraction <= 0:
        return boxes
    wh = np.tile(boxes[:, 2:] - boxes[:, :2], 2)
    return boxes + rng.uniform(-fraction, fraction, boxes.shape) * wh


def score_encoded(ranker: Ranker, blob: bytes, ids, boxes: np.ndarray):
    """(scores, clipped boxes) for an encoded image, exactly as POST /rank computes them."""
    fruits = [Fruit(fid, b) for fid, b in zip(ids, boxes, strict=True)]
    image, scale, cb, _ = ranker.load_cluster(blob, fruits)
    boxes = np.stack([f.box for f in fruits])
    # A camera frame's cluster box (service.runtime.decode.frame_cluster), as /rank reads it.
    return ranker.score(image, boxes * scale, None if cb is None else cb * scale), boxes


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
    """One state of a harvest without a new image, as ``harvest_walk`` or ``session_walk``
    makes it. The service answers ``scores + prior``."""

    step: int  # 0: the first photo
    scores: np.ndarray  # the model's, on the painted image, without the prior
    boxes: np.ndarray  # as annotated in the first state (in a session: as it clipped them)
    ranks: np.ndarray
    picked: list[list[float]]  # the boxes painted out so far, the last pick last
    prior: np.ndarray  # what the card's harvest prior adds to each score (0 at step 0)


def _prior(ranker: Ranker, boxes: np.ndarray, picked: list[list[float]]) -> np.ndarray:
    if not picked:
        return np.zeros(len(boxes))
    return uncovered_prior(ranker.uncovered_weight, boxes, picked[-1])


def harvest_walk(
    ranker: Ranker, test: Path, hole: int | None, clusters: int | None = None
) -> Iterator[HarvestState]:
    """Every state of ``test`` (its first ``clusters``) with every harvested fruit removed
    from the first state's whole image by ``service.runtime.inpaint`` at ``max_hole_px`` ``hole``
    (None: full resolution), boxes as annotated in the first state. A session paints its
    working image instead, scaled down to what the model reads: ``session_walk``."""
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
            scores = ranker.score(image, boxes)
            yield HarvestState(k, scores, boxes, ranks, list(picked), _prior(ranker, boxes, picked))


def session_walk(
    ranker: Ranker, test: Path, clusters: int | None = None, limits: Limits | None = None
) -> Iterator[HarvestState]:
    """Every state of ``test`` (its first ``clusters``) as a picking session answers it: the
    first state's image and boxes open a session (``service.core.picking.Picker``, as ``POST
    /sessions`` does), then each harvested fruit is reported picked without a new photo (as
    ``POST /sessions/{id}/harvest`` does), under ``limits`` (default: the service's
    settings). Scores are each answer's, less the prior the service added."""
    limits = limits or Settings().limits()
    picker = Picker(ranker, SqliteStore(":memory:", ttl_s=3600.0, max_sessions=1), limits)
    doc = json.loads((test / "dataset.json").read_text())
    for cid in doc["clusters"][:clusters]:
        ann = json.loads((test / cid / "annotations.json").read_text())
        opening = ann["states"][0]
        fruits = [Fruit(f["id"], np.array(f["box"], np.float64)) for f in opening["fruits"]]
        cluster = Cluster((test / cid / opening["image"]).read_bytes(), fruits, None)
        view, _ = picker.open(cluster, time.perf_counter(), "evaluate")
        picked: list[list[float]] = []
        for k, st in enumerate(ann["states"]):
            if k > 0:
                fid = ann["states"][k - 1]["harvested"]
                answer = picker.harvest(
                    view.session_id, Report(fid, k - 1, "picked"), time.perf_counter()
                )
                assert isinstance(answer, SessionView)  # a new step, not a retry
                view = answer
                picked.append(picker.store.get(view.session_id).state.fruits[fid].box)
            state = picker.store.get(view.session_id).state
            ids = [f["id"] for f in st["fruits"]]
            served = {f.id: f.score for f in view.answer.fruits}
            boxes = np.array([state.fruits[i].box for i in ids], np.float64)
            prior = _prior(ranker, boxes, picked)
            scores = np.array([served[i] for i in ids]) - prior
            ranks = np.array([f["rank"] for f in st["fruits"]])
            yield HarvestState(k, scores, boxes, ranks, list(picked), prior)
        picker.delete(view.session_id)


def service_inpaint_scores(
    model: Path, test: Path, holes: tuple[int | str | None, ...] = (None, 48, 24, 16)
) -> dict:
    """Top-1 / PMR when each state is made as a harvest without a new image makes it, by
    hole: ``"session"``, a picking session's own answers (``session_walk``); a number or
    None, the whole first image painted at that largest hole side (``harvest_walk``). Scores
    after a pick include the model card's prior for what each pick uncovered, as the service
    adds it (``service.core.harvest.uncovered_prior``; where the card has one, ``without_prior``
    gives the same states' figures without it).

    The states after a pick are also split as a session's answer splits them: ``named``,
    where painting out a picked fruit reached some fruit left (the answer's ``uncovered``,
    ``service.core.harvest.uncovered``), and ``clear``, where it reached none."""
    ranker = Ranker.from_files(model)
    fitted = ranker.card.harvest is not None
    out = {}
    for hole in holes:
        pairs, plain = [], []
        split: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {"named": [], "clear": []}
        if hole == "session":
            walk = session_walk(ranker, test)
        elif hole is None or isinstance(hole, int):
            walk = harvest_walk(ranker, test, hole)
        else:
            raise ValueError(f"hole: expected a side in pixels, None or 'session', not {hole!r}")
        for st in walk:
            scores = st.scores + st.prior
            if st.step > 0:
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
