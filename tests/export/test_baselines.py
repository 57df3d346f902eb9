"""Picking heuristics prefer what their names promise."""

from __future__ import annotations

import numpy as np
import pytest

from export.evaluation.baselines import (
    BASELINES,
    largest_first,
    least_overlap_first,
    lowest_first,
    outermost_first,
    random_order,
    reddest_first,
)

IMAGE = np.zeros((200, 300, 3), np.uint8)
BOXES = np.array(
    [[10, 10, 50, 50], [40, 40, 90, 100], [200, 150, 240, 190], [60, 20, 80, 40]], np.float64
)


@pytest.mark.parametrize("name", sorted(BASELINES))
def test_baseline_returns_one_finite_score_per_box(name):
    scores = np.asarray(BASELINES[name](IMAGE, BOXES))
    assert scores.shape == (4,)
    assert np.isfinite(scores).all()


def test_baselines_cover_every_heuristic():
    assert set(BASELINES) == {
        "random",
        "lowest_first",
        "largest_first",
        "reddest_first",
        "outermost_first",
        "least_overlap_first",
    }


def test_random_order_is_seeded():
    assert np.array_equal(random_order(IMAGE, BOXES, seed=3), random_order(IMAGE, BOXES, seed=3))
    assert not np.array_equal(random_order(IMAGE, BOXES, 3), random_order(IMAGE, BOXES, 4))


def test_lowest_first_prefers_the_larger_bottom_edge():
    boxes = [[10, 10, 40, 40], [100, 60, 120, 90], [200, 0, 260, 80]]
    assert int(np.argmax(lowest_first(IMAGE, boxes))) == 1


def test_largest_first_prefers_the_bigger_box():
    boxes = [[0, 0, 20, 20], [50, 50, 110, 100], [150, 0, 190, 40]]
    assert int(np.argmax(largest_first(IMAGE, boxes))) == 1


def test_reddest_first_prefers_a_red_patch_over_a_green_one():
    image = np.full((100, 200, 3), 90, np.uint8)
    image[20:60, 10:50] = (30, 200, 40)  # BGR green
    image[20:60, 110:150] = (20, 30, 210)  # BGR red
    boxes = [[10, 20, 50, 60], [110, 20, 150, 60]]
    scores = reddest_first(image, boxes)
    assert scores[1] > scores[0]
    assert scores[0] < 0 < scores[1]


def test_least_overlap_first_prefers_the_isolated_box():
    boxes = [[0, 0, 40, 40], [20, 20, 60, 60], [150, 150, 190, 190], [30, 0, 70, 40]]
    scores = least_overlap_first(IMAGE, boxes)
    assert int(np.argmax(scores)) == 2
    assert scores[2] == 0.0


def test_outermost_first_prefers_the_far_box():
    boxes = [[50, 50, 70, 70], [60, 55, 80, 75], [55, 65, 75, 85], [250, 160, 270, 180]]
    assert int(np.argmax(outermost_first(IMAGE, boxes))) == 3
