"""Fit the harvest prior: what a pick without a new photo adds to the score of each fruit
it may have uncovered, recorded in the model card's ``harvest`` section.

    python -m export.prior --model weights/glseqnet.onnx \\
        --data data/gh-train2 data/classic-train --clusters 600 --card

Painting the picked fruit out cannot show the part of the fruit behind it that the pick
freed, so that fruit still looks hidden and its score stays low, while the picking rule now
puts it first more often than not. The service adds ``uncovered_weight`` times the share of
each remaining box that painting out the pick reached (``service.core.harvest.uncovered_prior``).
The weight is the one of a grid (``GRID``) that orders the most states after a pick of the
given training clusters right first (the smallest of equals), with their harvests made by a
picking session, as the service makes them (``export.evaluate.session_walk``). Prints one
line per weight, then as its last line one JSON object: the card's section.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from collections.abc import Iterable, Sequence
from pathlib import Path

import numpy as np

from export.evaluate import session_walk
from service.core.harvest import uncovered_share
from service.runtime.card import HarvestPrior, ModelCard
from service.runtime.ranker import Ranker

GRID = tuple(float(w) for w in np.round(np.arange(0.0, 20.001, 0.25), 2))

# (the model's scores, each box's uncovered share of the last pick, ranks), one per state
Sample = tuple[np.ndarray, np.ndarray, np.ndarray]


def samples(ranker: Ranker, data: Path, clusters: int | None) -> list[Sample]:
    """The states after a pick of ``data``'s first ``clusters``, as a session answers them
    (the scores without the card's prior)."""
    out = []
    for st in session_walk(ranker, data, clusters):
        if st.step > 0:
            shares = np.array([uncovered_share(b, st.picked[-1]) for b in st.boxes])
            out.append((st.scores, shares, st.ranks))
    return out


def top1_with(rows: Iterable[Sample], weight: float) -> float:
    hits = [ranks[int(np.argmax(s + weight * u))] == 1 for s, u, ranks in rows]
    return float(np.mean(hits)) if hits else float("nan")


def fit(rows: Sequence[Sample], grid: Sequence[float] = GRID) -> tuple[float, list[float]]:
    """(the weight of ``grid`` with the highest Top-1 on ``rows``, the smallest of equals;
    the Top-1 of every weight of the grid)."""
    if not rows:
        raise ValueError("no state after a pick to fit on")
    curve = [top1_with(rows, w) for w in grid]
    return grid[int(np.argmax(curve))], curve


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--model", type=Path, required=True, help="the ONNX model beside its card")
    ap.add_argument("--data", type=Path, nargs="+", required=True, help="training datasets")
    ap.add_argument("--clusters", type=int, default=None, help="the first N of each dataset")
    ap.add_argument("--card", action="store_true", help="record it in the model's card")
    args = ap.parse_args(argv)
    ranker = Ranker.from_files(args.model, backend="onnxruntime")
    rows = [row for d in args.data for row in samples(ranker, d, args.clusters)]
    weight, curve = fit(rows)
    for w, top1 in zip(GRID, curve, strict=True):
        print(f"weight {w:5.2f}  top1 {top1:.4f}")
    prior = HarvestPrior(
        uncovered_weight=weight,
        data=tuple(str(d) for d in args.data),
        states=len(rows),
        top1=round(curve[GRID.index(weight)], 4),
        top1_without=round(curve[0], 4),
        extra={"clusters": args.clusters} if args.clusters else {},
    )
    if args.card:
        path = args.model.parent / "model.json"
        card = ModelCard.load(path)
        dataclasses.replace(card, harvest=prior).save(path)
    print(json.dumps(prior.to_dict()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
