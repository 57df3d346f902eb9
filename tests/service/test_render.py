"""The ranking drawn for an operator (service.http.render): scaled to a browser's size, each
label sized from its own box and never larger than it."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from service.core.domain import RankedFruit
from service.http.render import (
    FIRST,
    LABEL_SHARE,
    MAX_LABEL_PX,
    MIN_LABEL_PX,
    draw_ranking,
    fit_side,
    label_room,
    label_style,
    render_ranking,
)

SIDES = [
    (8, 8),
    (15, 15),
    (20, 14),
    (32, 32),
    (40, 30),
    (30, 120),
    (81, 81),
    (200, 150),
    (900, 700),
]


@pytest.mark.parametrize(("w", "h"), SIDES)
@pytest.mark.parametrize("label", ["1", "7", "12", "32"])
def test_label_fits_inside_its_box(w, h, label):
    """The drawn label, outline included, is within the box's lines and at most 40 % of its
    shorter side (48 px) high; too small to read, it is left out."""
    style = label_style(label, w, h)
    room_w = label_room(w, h)[0]
    if style is None:  # too small to read: only boxes under 32 px go without
        assert min(w, h) < 32
        return
    assert MIN_LABEL_PX <= style.height <= min(LABEL_SHARE * min(w, h), MAX_LABEL_PX)
    assert style.width <= room_w < w


def test_label_grows_with_its_box_not_with_the_image():
    heights = [label_style("3", s, s).height for s in (20, 40, 80)]
    assert heights[0] < heights[1] < heights[2]


def test_drawn_label_stays_inside_its_box():
    """The pixels drawn for a fruit (box and label) are all inside its box."""
    image = np.zeros((300, 400, 3), np.uint8)
    fruits = [
        RankedFruit("a", [50.0, 60.0, 130.0, 140.0], 2.0, 1, False),
        RankedFruit("b", [200.0, 100.0, 232.0, 132.0], 1.0, 12, False),
    ]
    drawn = draw_ranking(image, fruits)
    for f in fruits:
        x1, y1, x2, y2 = (round(v) for v in f.box)
        line = 4 if f.rank == 1 else 2  # half the widest line (8) reaches outside
        outside = drawn.copy()
        outside[y1 - line : y2 + line + 1, x1 - line : x2 + line + 1] = 0
        others = [g for g in fruits if g is not f]
        for g in others:
            gx1, gy1, gx2, gy2 = (round(v) for v in g.box)
            outside[gy1 - 8 : gy2 + 9, gx1 - 8 : gx2 + 9] = 0
        assert not outside.any()
        inner = drawn[y1 + line : y2 - line, x1 + line : x2 - line]
        assert inner.any()  # its label
    assert tuple(drawn[60, 90]) == FIRST


def decoded(data: bytes) -> np.ndarray:
    return cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)


def test_render_caps_the_longest_side_and_scales_the_boxes():
    image = np.full((3000, 4000, 3), 60, np.uint8)
    fruits = [RankedFruit("a", [2000.0, 1500.0, 2080.0, 1580.0], 1.0, 1, False)]
    drawn = decoded(render_ranking(image, fruits, 1.0, "png", 1600))
    assert drawn.shape == (1200, 1600, 3)
    # The box, 0.4 times its size: 32 px from (800, 600), its yellow top line there.
    assert tuple(drawn[600, 805]) == FIRST and tuple(drawn[600, 835]) != FIRST
    jpeg = render_ranking(image, fruits, 1.0, "jpeg", 1600)
    assert jpeg[:2] == b"\xff\xd8" and decoded(jpeg).shape == (1200, 1600, 3)
    assert fit_side(image[:100, :200], 1600)[1] == 1.0  # a small image is drawn as it is
