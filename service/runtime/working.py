"""What a picking session keeps of its photo: the working image, the part of the client's
photo the model reads, scaled down to what the model needs, and stored as PNG.

A step enters here once: a photo becomes the working image in one call (``working_image``:
cut, scale, encode), and a pick without a new photo paints the fruit out of the stored one
in one call (``paint_out``: decode, paint, encode)."""

from __future__ import annotations

import math
import struct

import cv2
import numpy as np

from service.core.domain import Ranking, full_view_scale
from service.runtime.inpaint import remove_fruit
from service.runtime.preprocess import PreprocessConfig

_RAW = struct.Struct(">4sII")  # tag, height, width
# The largest working image ``auto`` stores raw (196 KB): a model's view of a cluster is
# rarely larger (gh-val's median is 189x180), and a store of big ones stays PNG-sized.
RAW_MAX_PIXELS = 256 * 256
PNG_LEVEL = 1  # a 174x138 working image: 27 KB in 1.1 ms (level 6: 23 KB in 3.6 ms)
# One filter for every row (SUB: each byte less the one to its left) instead of libpng's
# choice per row: gh-val's working images (median 189x180) encode in 1.11 ms, not 1.58, and
# decode in 0.67, not 0.84, for 41.2 KB, not 38.4 (docs/latency.md).
PNG_PARAMS = [
    cv2.IMWRITE_PNG_COMPRESSION,
    PNG_LEVEL,
    cv2.IMWRITE_PNG_FILTER,
    cv2.IMWRITE_PNG_FILTER_SUB,
]


def crop_square(box, margin: float) -> tuple[float, float, float, float]:
    """The square preprocess crops around ``box``: side ``max(w, h) * (1 + 2 * margin)``."""
    x1, y1, x2, y2 = (float(v) for v in box)
    half = max(x2 - x1, y2 - y1) * (1 + 2 * margin) / 2
    cx, cy = (x1 + x2) / 2, (y1 + y2) / 2
    return cx - half, cy - half, cx + half, cy + half


def working_region(
    boxes: np.ndarray, cluster_box, width: int, height: int, margin: float
) -> tuple[int, int, int, int]:
    """The pixels the model reads, (x0, y0, x1, y1): the whole image for a global view of
    it; with a cluster box, its square and every fruit's crop square, in the image."""
    if cluster_box is None:
        return 0, 0, width, height
    squares = np.array([crop_square(cluster_box, 0.0), *(crop_square(b, margin) for b in boxes)])
    (x0, y0), (x1, y1) = squares[:, :2].min(0), squares[:, 2:].max(0)
    # A pixel of slack for preprocess's rounding of crop corners, and an even origin: round()
    # takes half pixels to even, so only an even shift leaves every crop where it was.
    x0, y0 = (max(0, math.floor(v) - 1) for v in (x0, y0))
    x1, y1 = min(width, math.ceil(x1) + 1), min(height, math.ceil(y1) + 1)
    return x0 - x0 % 2, y0 - y0 % 2, x1, y1


def working_image(
    cfg: PreprocessConfig, r: Ranking, max_side: int, fmt: str
) -> tuple[bytes, float, list[float]]:
    """(working image as ``fmt`` stores it, its pixels per client pixel, its top-left in
    client pixels): the part of the decoded image of ``r`` that the model reads, scaled down
    to what the model needs and to ``max_side`` at most."""
    h, w = r.image.shape[:2]
    boxes = np.stack([f.box for f in r.fruits]) * r.scale
    cb = None if r.cluster_box is None else np.asarray(r.cluster_box) * r.scale
    x0, y0, x1, y1 = working_region(boxes, cb, w, h, cfg.box_margin)
    side = max(w, h) if cb is None else float(max(cb[2] - cb[0], cb[3] - cb[1]))
    need = full_view_scale(boxes, side, cfg.global_size, cfg.local_size, cfg.box_margin)
    s = min(1.0, need, max_side / max(x1 - x0, y1 - y0, 1))
    work = r.image[y0:y1, x0:x1]
    if s < 1.0:
        size = (max(1, round((x1 - x0) * s)), max(1, round((y1 - y0) * s)))
        work = cv2.resize(work, size, interpolation=cv2.INTER_AREA)
    image = encode_working_image(np.ascontiguousarray(work), fmt)
    return image, r.scale * s, [x0 / r.scale, y0 / r.scale]


def paint_out(stored: bytes, box, fmt: str) -> tuple[np.ndarray, bytes]:
    """The stored working image with the fruit in ``box`` (its pixels) painted out: (its
    pixels, to score the fruit left on, and its bytes as ``fmt`` stores them)."""
    work = remove_fruit(decode_working_image(stored), box)
    return work, encode_working_image(work, fmt)


def encode_working_image(image: np.ndarray, fmt: str) -> bytes:
    """The working image, losslessly, so each re-rank reads the very pixels of the last step
    on any worker: ``png`` (about 0.4 of the raw size, 0.8 ms to encode and 0.4 to decode a
    190x180 image on the AMD EPYC), ``raw``, its BGR bytes behind a 12-byte header
    (microseconds either way), or ``auto``: raw up to RAW_MAX_PIXELS, PNG above, so a store
    of large working images stays as small as before (docs/service.md, Picking sessions)."""
    h, w = image.shape[:2]
    if fmt == "auto":
        fmt = "raw" if h * w <= RAW_MAX_PIXELS else "png"
    if fmt == "raw":
        return _RAW.pack(b"BGR1", h, w) + np.ascontiguousarray(image, np.uint8).tobytes()
    if fmt != "png":
        raise ValueError(f"no working image format {fmt!r}")
    ok, data = cv2.imencode(".png", image, PNG_PARAMS)
    if not ok:
        raise ValueError("working image could not be encoded")
    return data.tobytes()


def decode_working_image(data: bytes) -> np.ndarray:
    """A stored working image, PNG or raw BGR (whichever it was stored as)."""
    if data[:4] == b"BGR1":
        _, h, w = _RAW.unpack_from(data)
        if len(data) == _RAW.size + h * w * 3:
            return np.frombuffer(data, np.uint8, offset=_RAW.size).reshape(h, w, 3).copy()
    image = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)
    if image is None:
        raise ValueError("stored session image is damaged")
    return image
