"""Top-1 and Position Match Rate on hand-made cases."""

from __future__ import annotations

import math

import pytest

from export.evaluation.metrics import position_match, predicted_order, ranking_metrics, top1_hit

RANKS = [1, 2, 3]
PERFECT = [3.0, 2.0, 1.0]
LAST_TWO_SWAPPED = [3.0, 1.0, 2.0]
WRONG_TOP = [1.0, 2.0, 3.0]


def test_perfect_order_scores_one_and_one():
    assert top1_hit(PERFECT, RANKS) is True
    assert position_match(PERFECT, RANKS) == 1.0


def test_swapped_last_two_keeps_top1_and_matches_one_third():
    assert top1_hit(LAST_TWO_SWAPPED, RANKS) is True
    assert position_match(LAST_TWO_SWAPPED, RANKS) == pytest.approx(1 / 3)


def test_wrong_top_fruit_misses_top1():
    assert top1_hit(WRONG_TOP, RANKS) is False
    assert position_match(WRONG_TOP, RANKS) == pytest.approx(1 / 3)  # the middle one matches


def test_metrics_follow_ranks_not_input_order():
    # Fruit listed in any order: ranks say the second one is picked first.
    assert top1_hit([0.1, 0.9, 0.5], [3, 1, 2]) is True
    assert position_match([0.1, 0.9, 0.5], [3, 1, 2]) == 1.0


def test_predicted_order_keeps_input_order_for_ties():
    assert predicted_order([1.0, 2.0, 2.0, 0.0]).tolist() == [1, 2, 0, 3]


def test_ranking_metrics_average_over_samples():
    out = ranking_metrics(
        [(PERFECT, RANKS), (LAST_TWO_SWAPPED, RANKS), (WRONG_TOP, RANKS), ([], [])]
    )
    assert out["n"] == 3  # the empty sample is skipped
    assert out["top1"] == pytest.approx(2 / 3)
    assert out["pmr"] == pytest.approx((1 + 1 / 3 + 1 / 3) / 3)


def test_ranking_metrics_of_nothing_is_nan():
    out = ranking_metrics([])
    assert out["n"] == 0
    assert math.isnan(out["top1"]) and math.isnan(out["pmr"])
