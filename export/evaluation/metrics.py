"""Top-1 accuracy and Position Match Rate (section 2.4), over real fruit only.

Each sample is one state of a cluster: the model's scores for its L real fruit and their
annotated ranks (1 = pick first). Top-1: the fruit with the highest score is the one ranked 1.
PMR: the fraction of positions j = 1..L where the j-th fruit of the predicted order (scores
descending) is the j-th fruit of the annotated order; averaged over samples.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import TypeAlias

import numpy as np

# Scores and ranks come as lists in tests and as arrays from a model or a data set.
Scores: TypeAlias = Sequence[float] | np.ndarray
Ranks: TypeAlias = Sequence[int] | np.ndarray


def predicted_order(scores: Scores) -> np.ndarray:
    """Candidate indices, best first; equal scores keep input order."""
    return np.argsort(-np.asarray(scores, dtype=np.float64), kind="stable")


def top1_hit(scores: Scores, ranks: Ranks) -> bool:
    return int(np.asarray(ranks)[predicted_order(scores)[0]]) == 1


def position_match(scores: Scores, ranks: Ranks) -> float:
    true_order = np.argsort(np.asarray(ranks), kind="stable")
    return float(np.mean(predicted_order(scores) == true_order))


def ranking_metrics(samples: Iterable[tuple[Scores, Ranks]]) -> dict:
    """{"top1", "pmr", "n"} over (scores, ranks) pairs of real fruit."""
    hits, pmrs = [], []
    for scores, ranks in samples:
        if len(ranks) == 0:
            continue
        hits.append(top1_hit(scores, ranks))
        pmrs.append(position_match(scores, ranks))
    if not hits:
        return {"top1": float("nan"), "pmr": float("nan"), "n": 0}
    return {"top1": float(np.mean(hits)), "pmr": float(np.mean(pmrs)), "n": len(hits)}
