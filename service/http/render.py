"""Drawing a ranking on the cluster image, for an operator looking from a browser.

The image is scaled down to ``max_side`` first (a camera frame drawn at 4000 x 3000 was a
17 MB PNG, more than a browser tab needs), and every box's line and rank label are sized
from that box, not from the image, so a label never covers more than its fruit."""

from __future__ import annotations

from typing import Literal, NamedTuple

import cv2
import numpy as np

from service.core.domain import RankedFruit

FIRST = (0, 230, 255)  # BGR yellow: the fruit to pick now
OTHER = (255, 255, 255)
FONT = cv2.FONT_HERSHEY_SIMPLEX
RENDER_MAX_SIDE = 1600  # longest side of a rendered image (GLSEQ_RENDER_MAX_SIDE)
LABEL_SHARE = 0.4  # a label's height, at most, over its box's shorter side
MIN_LABEL_PX = 6  # below this height a digit cannot be read: the box alone is drawn
MAX_LABEL_PX = 48  # and above it a label only hides more of a large fruit
JPEG_QUALITY = 90
RenderFormat = Literal["png", "jpeg"]


class LabelStyle(NamedTuple):
    """How a rank label is drawn, and where its pixels fall (its black outline included)."""

    scale: float  # OpenCV font scale
    thickness: int  # the label's stroke, pixels
    outline: int  # the black stroke under it, pixels
    left: int  # its first drawn column, from the text origin
    top: int  # its first drawn row, from the text origin (negative: above the baseline)
    width: int  # drawn size, pixels
    height: int


def line_width(box_w: float, box_h: float) -> int:
    """A box's line, pixels: a fortieth of its shorter side, 1 to 8 (the first pick's twice)."""
    return int(min(8, max(1, round(min(box_w, box_h) / 40))))


def _style(label: str, scale: float) -> LabelStyle:
    """The label at ``scale``, its extent measured by drawing it: the extent OpenCV's
    getTextSize gives is the glyphs' cell (a "1" at scale 1: 27 px high, 21 drawn), and
    strokes widen them by a size-dependent amount."""
    thickness = max(1, round(scale * 2))
    outline = thickness + 2 * max(1, thickness // 2)
    (w, h), base = cv2.getTextSize(label, FONT, scale, outline)
    pad = outline + 2
    canvas = np.zeros((h + base + 2 * pad, w + 2 * pad), np.uint8)
    org = (pad, h + pad)
    cv2.putText(canvas, label, org, FONT, scale, 255, outline, cv2.LINE_AA)
    ys, xs = np.nonzero(canvas)
    if len(xs) == 0:
        return LabelStyle(scale, thickness, outline, 0, 0, 0, 0)
    left, top = int(xs.min()) - org[0], int(ys.min()) - org[1]
    width, height = int(xs.max() - xs.min()) + 1, int(ys.max() - ys.min()) + 1
    return LabelStyle(scale, thickness, outline, left, top, width, height)


def label_room(box_w: float, box_h: float) -> tuple[float, float]:
    """(width, height) a box's label may take: inside its lines (the first pick's, the
    thicker), at most ``LABEL_SHARE`` of its shorter side and ``MAX_LABEL_PX`` high."""
    inner = box_w - 2 * (2 * line_width(box_w, box_h) + 1)
    return inner, min(LABEL_SHARE * min(box_w, box_h), MAX_LABEL_PX)


def label_style(label: str, box_w: float, box_h: float) -> LabelStyle | None:
    """The largest label that fits in its box (``label_room``); None when that is under
    ``MIN_LABEL_PX`` high: a label too small to read would only hide the fruit."""
    room_w, room_h = label_room(box_w, box_h)
    if room_h < MIN_LABEL_PX or room_w < 1:
        return None
    unit = _style(label, 1.0)  # the drawn size grows about linearly with the scale
    style = _style(label, min(room_w / unit.width, room_h / unit.height))
    for _ in range(8):  # strokes are whole pixels: shrink until it fits
        fit = min(room_w / max(style.width, 1), room_h / max(style.height, 1))
        if fit >= 1:
            break
        style = _style(label, style.scale * min(fit, 0.95))
    fits = 0 < style.width <= room_w and style.height <= room_h
    return style if fits and style.height >= MIN_LABEL_PX else None


def fit_side(image: np.ndarray, max_side: int) -> tuple[np.ndarray, float]:
    """``image`` scaled down so its longest side is at most ``max_side``, and that scale."""
    h, w = image.shape[:2]
    f = min(1.0, max_side / max(h, w))
    if f >= 1.0:
        return image.copy(), 1.0
    size = (max(1, round(w * f)), max(1, round(h * f)))
    return cv2.resize(image, size, interpolation=cv2.INTER_AREA), f


def draw_ranking(
    image: np.ndarray,
    fruits: list[RankedFruit],
    scale: float = 1.0,
    max_side: int = RENDER_MAX_SIDE,
) -> np.ndarray:
    """A copy of ``image``, its longest side at most ``max_side``, with each fruit's box and
    rank (1 = pick first) drawn on it; ``scale`` maps client pixels to ``image`` pixels."""
    out, f = fit_side(image, max_side)
    for fruit in sorted(fruits, key=lambda fr: -fr.rank):  # the first pick drawn on top
        x1, y1, x2, y2 = (round(v * scale * f) for v in fruit.box)
        first = fruit.rank == 1
        color = FIRST if first else OTHER
        line = line_width(x2 - x1, y2 - y1) * (2 if first else 1)
        cv2.rectangle(out, (x1, y1), (x2, y2), color, line)
        _label(out, str(fruit.rank), (x1, y1, x2, y2), line, color)
    return out


def _label(out: np.ndarray, label: str, box, line: int, color) -> None:
    """The rank in the box's top-left corner, inside its lines, outlined in black."""
    x1, y1, x2, y2 = box
    style = label_style(label, x2 - x1, y2 - y1)
    if style is None:
        return
    # Where its drawn pixels start: a pixel inside the (first pick's) line.
    x0, y0 = x1 + 2 * line_width(x2 - x1, y2 - y1) + 1, y1 + 2 * line_width(x2 - x1, y2 - y1) + 1
    org = (x0 - style.left, y0 - style.top)
    cv2.putText(out, label, org, FONT, style.scale, (0, 0, 0), style.outline, cv2.LINE_AA)
    cv2.putText(out, label, org, FONT, style.scale, color, style.thickness, cv2.LINE_AA)


def encode(image: np.ndarray, fmt: RenderFormat) -> bytes:
    """PNG (lossless, level 3) or JPEG (quality 90: a tenth of the PNG of a photo)."""
    if fmt == "png":
        ok, buf = cv2.imencode(".png", image, [cv2.IMWRITE_PNG_COMPRESSION, 3])
    else:
        ok, buf = cv2.imencode(".jpg", image, [cv2.IMWRITE_JPEG_QUALITY, JPEG_QUALITY])
    if not ok:
        raise RuntimeError(f"{fmt} encoding failed")
    return buf.tobytes()


def render_ranking(
    image: np.ndarray,
    fruits: list[RankedFruit],
    scale: float = 1.0,
    fmt: RenderFormat = "png",
    max_side: int = RENDER_MAX_SIDE,
) -> bytes:
    """``draw_ranking`` encoded as ``fmt``: one call, made in a worker thread, since a
    4096-pixel image takes a good part of a second to scale, draw and encode."""
    return encode(draw_ranking(image, fruits, scale, max_side), fmt)
