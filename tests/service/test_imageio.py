"""Image checks without a server: what service.runtime.imageio refuses before decoding, and the one
downscale rule a reduced decode and a session's working image share."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from service.core.domain import full_view_scale
from service.core.errors import BadInput, TooLarge, UnsupportedMedia
from service.runtime.decode import reduction
from service.runtime.imageio import check_aspect, check_image


def refused(error, call) -> str:
    """The detail of the ``error`` that ``call()`` raises."""
    with pytest.raises(error) as err:
        call()
    return err.value.detail


def jpeg(h: int, w: int) -> bytes:
    return cv2.imencode(".jpg", np.full((h, w, 3), 120, np.uint8))[1].tobytes()


def test_check_image_reads_kind_and_size_from_the_header():
    assert check_image(jpeg(30, 50), 1 << 20, 1 << 20) == ("jpeg", 50, 30)


@pytest.mark.parametrize(
    ("data", "error", "detail"),
    [
        (b"", BadInput, "image is empty"),
        (b"GIF89a" + bytes(40), UnsupportedMedia, "image must be JPEG or PNG"),
        (jpeg(30, 50)[:-40], BadInput, "image is corrupt or truncated"),
    ],
)
def test_check_image_refuses(data, error, detail):
    with pytest.raises(error) as err:
        check_image(data, 1 << 20, 1 << 20)
    assert err.value.detail == detail


def test_check_image_limits():
    assert (
        refused(TooLarge, lambda: check_image(jpeg(30, 50), 100, 1 << 20))
        == "image exceeds 100 bytes"
    )
    assert (
        refused(TooLarge, lambda: check_image(jpeg(30, 50), 1 << 20, 1000))
        == "image exceeds 1000 pixels"
    )


def test_check_aspect():
    check_aspect(jpeg(10, 80), 8.0)
    assert (
        refused(BadInput, lambda: check_aspect(jpeg(10, 81), 8.0))
        == "image aspect ratio exceeds 8:1"
    )


def test_reduction_is_the_largest_factor_above_the_full_view_scale():
    boxes = np.array([[0.0, 0.0, 400.0, 400.0]])  # crop 480 px with a margin of 0.1
    need = full_view_scale(boxes, 2000.0, 112, 56, 0.1)
    assert need == pytest.approx(56 / 480)
    assert reduction(boxes, 2000.0, 112, 56, 0.1) == 8  # 1/8 = 0.125 >= 0.1167
    assert reduction(boxes, 600.0, 112, 56, 0.1) == 4  # the global view: 112 / 600
    assert reduction(boxes / 10, 2000.0, 112, 56, 0.1) == 1  # 48-px crops: no reduction
