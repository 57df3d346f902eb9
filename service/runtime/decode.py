"""Image bytes -> pixels: the smallest BGR image that loses nothing the model sees, decoded
from the layout ``service.runtime.imageio`` read and checked.

A cluster image (``decode_cluster``) is read once for its layout; its fruit boxes are
clipped to it; a camera frame sent without a cluster box is framed around its fruit
(``frame_cluster``), since the global view then reads a small part of the image; then a JPEG
is decoded at 1/2, 1/4 or 1/8 size when every fruit crop and the global view stay at or
above the model's input size (``reduction``). Coordinates in the answer stay in the caller's
pixels through ``scale``.

A JPEG cut short and given an end marker back decodes without an error, into grey blocks:
when the stored image's last block is that grey, or the grey cannot tell (several scans,
four components, a last restart interval of one MCU: ``imageio.Layout.grey_if_cut``), it is
decoded again with filler where the scan ended (``_cut_short``): only a scan that stopped
early reads the filler, and changes (at full size for a progressive file, whose last scans
refine fine detail only)."""

from __future__ import annotations

from typing import NamedTuple

import cv2
import numpy as np

from service.core.domain import Fruit, clip_to_image, full_view_scale
from service.core.errors import BadInput
from service.runtime.imageio import CORRUPT, Layout, read_checked
from service.runtime.preprocess import PreprocessConfig

_FILLER = bytes(np.random.default_rng(12).integers(0, 255, 512, dtype=np.uint8))  # no 0xFF
_REDUCED = {
    1: cv2.IMREAD_COLOR,
    2: cv2.IMREAD_REDUCED_COLOR_2,
    4: cv2.IMREAD_REDUCED_COLOR_4,
    8: cv2.IMREAD_REDUCED_COLOR_8,
}


class DecodedCluster(NamedTuple):
    image: np.ndarray  # BGR, maybe reduced
    scale: float  # the caller's pixel coordinates times this are the decoded image's
    cluster_box: np.ndarray | None  # clipped to the image; framed when none was sent
    size: tuple[int, int]  # (width, height) of the image as sent


def decode_cluster(
    data: bytes,
    fruits: list[Fruit],
    preprocess: PreprocessConfig,
    cluster_box=None,
    max_bytes: int = 1 << 62,
    max_pixels: int = 1 << 62,
    max_aspect: float | None = None,
) -> DecodedCluster:
    """The layout is read and checked once (with ``max_aspect``, the aspect first); fruit
    boxes (and the cluster box) are clipped to the image in place; without a cluster box, a
    camera frame gets one (``frame_cluster``); then the image is decoded at the largest
    reduction ``preprocess`` allows."""
    lay = read_checked(data, max_bytes, max_pixels, max_aspect)
    w, h = lay.size
    cb = clip_to_image(fruits, cluster_box, w, h)
    boxes = np.stack([f.box for f in fruits])
    p = preprocess
    if cb is None:
        cb = frame_cluster(boxes, w, h, p.box_margin)
    side = float(max(w, h)) if cb is None else float(max(cb[2] - cb[0], cb[3] - cb[1]))
    factor = reduction(boxes, side, p.global_size, p.local_size, p.box_margin)
    image = decode_checked(data, lay, factor)
    return DecodedCluster(image, image.shape[1] / w, cb, (w, h))


# A largest fruit box under this fraction of the image's longer side (under 5.6 px of the
# 112 px global view) is a cluster in a wider camera frame, not a cluster photo. Training
# never shows fruit that small: in all 3419 states of 300 generated clusters of each style
# (export.synth, seed 7, harvests included), the largest fruit box is 0.116 of the image's
# longer side or more, none is framed; in the 48 real plant photos (1600 x 1200) it is 0.107
# or more; a 4000 x 3000 phone frame's 80 px fruit are 0.02. The rule reads fruit size, not
# the share of the image the fruit cover: the share falls as fruit are picked (after a pick,
# 15 % of greenhouse and 31 % of classic states cover under a tenth of their image), the
# fruit's size does not.
MIN_FRUIT_SIDE = 0.05


def frame_cluster(
    boxes, width: int, height: int, margin: float, min_fruit: float = MIN_FRUIT_SIDE
) -> np.ndarray | None:
    """The cluster box a camera frame sent without one is ranked with, [x1, y1, x2, y2]; None
    (the whole image, as before) for a cluster photo. A frame is an image whose largest
    fruit box's longer side is under ``min_fruit`` of the image's longer side; its cluster
    box is ``grown_union`` of the fruit boxes, clipped to the image. Without it the cluster
    would fill a few pixels of the global view, which no training image does."""
    b = np.asarray(boxes, np.float64).reshape(-1, 4)
    largest = float(np.maximum(b[:, 2] - b[:, 0], b[:, 3] - b[:, 1]).max())
    if largest >= min_fruit * max(width, height):
        return None
    return np.clip(grown_union(b, margin), 0, [width, height, width, height])


def grown_union(boxes, margin: float) -> np.ndarray:
    """The union of ``boxes`` grown by ``margin`` of its width on the left and right and of
    its height above and below: with the card's ``box_margin``, the context each fruit's own
    crop gets, around the whole cluster (what a robot's photo of the cluster shows)."""
    b = np.asarray(boxes, np.float64).reshape(-1, 4)
    (x1, y1), (x2, y2) = b[:, :2].min(0), b[:, 2:].max(0)
    dx, dy = (x2 - x1) * margin, (y2 - y1) * margin
    return np.array([x1 - dx, y1 - dy, x2 + dx, y2 + dy])


def reduction(
    boxes: np.ndarray, region_side: float, global_size: int, local_size: int, margin: float
) -> int:
    """The largest JPEG decode reduction (1, 2, 4, 8) at or above ``full_view_scale``, so
    reduced decoding loses nothing."""
    need = full_view_scale(boxes, region_side, global_size, local_size, margin)
    for factor in (8, 4, 2):
        if need * factor <= 1.0:
            return factor
    return 1


def decode_image(data: bytes, max_bytes: int, max_pixels: int, reduce: int = 1) -> np.ndarray:
    """BGR uint8 image (JPEGs optionally decoded at 1/reduce scale), or a ServiceError."""
    return decode_checked(data, read_checked(data, max_bytes, max_pixels), reduce)


def decode_checked(data: bytes, lay: Layout, reduce: int = 1) -> np.ndarray:
    """Decodes an image that ``read_checked`` has passed as ``lay``, its orientation applied;
    anything after the end marker is left out."""
    w, h = lay.size
    if lay.kind != "jpeg":
        reduce = 1
    img = cv2.imdecode(np.frombuffer(data, np.uint8, count=lay.end), _REDUCED[reduce])
    if img is None or img.shape[1] != -(-w // reduce) or img.shape[0] != -(-h // reduce):
        raise BadInput(CORRUPT)
    if lay.kind == "jpeg" and _cut_short(data, lay, img, reduce):
        raise BadInput(CORRUPT)
    return img


# Where the stored image's last block (bottom right) shows, per orientation: top row or
# bottom (0 / -1), left column or right.
_LAST_CORNER = {1: (-1, -1), 2: (-1, 0), 3: (0, 0), 4: (0, -1)}
_LAST_CORNER.update({o + 4: corner for o, corner in _LAST_CORNER.items()})


def _last_block_grey(img: np.ndarray, lay: Layout, reduce: int) -> bool:
    """Whether the stored image's last block shows flat mid-grey (luma 128): what libjpeg
    decodes a block to when the scan ended before it."""
    kx = max(1, ((lay.width - 1) % 8 + 1) // reduce)  # its columns inside the image
    ky = max(1, ((lay.height - 1) % 8 + 1) // reduce)
    rows, cols = (kx, ky) if lay.orientation >= 5 else (ky, kx)
    bottom, right = _LAST_CORNER[lay.orientation]
    patch = img[-rows:] if bottom else img[:rows]
    patch = patch[:, -cols:] if right else patch[:, :cols]
    luma = patch.astype(np.float32) @ np.array([0.114, 0.587, 0.299], np.float32)
    return bool(np.all(np.abs(luma - 128.0) <= 2.0))


def _cut_short(data: bytes, lay: Layout, img: np.ndarray, reduce: int) -> bool:
    """Whether a JPEG's last scan stops before its last block (then given an end marker):
    decoded again with filler before the end marker, only such a scan reads it and changes.
    Sequential files are compared at 1/8 size; progressive ones at full size, since their
    last scans refine fine detail only, which a cut leaves less sharp where that scan stops.
    That costs a progressive file one more full decode, two where it is decoded reduced or
    turned (docs/service.md)."""
    if lay.grey_if_cut and not _last_block_grey(img, lay, reduce):
        return False
    # A 1/8 decode reads the DC coefficients only: enough where every scan holds them, not
    # for a progressive file's last scans, which refine the AC ones (the fine detail).
    scale = cv2.IMREAD_COLOR if lay.progressive else cv2.IMREAD_REDUCED_COLOR_8
    flags = scale | cv2.IMREAD_IGNORE_ORIENTATION
    scan = data[: lay.end - 2].rstrip(b"\xff")  # fill bytes, or half a stuffed 0xFF 0x00
    whole: np.ndarray | None = img  # decoded at full size, as stored: no need to decode it again
    if not (lay.progressive and reduce == 1 and lay.orientation == 1):
        whole = cv2.imdecode(np.frombuffer(data, np.uint8, count=lay.end), flags)
    probe = cv2.imdecode(np.frombuffer(scan + _FILLER + b"\xff\xd9", np.uint8), flags)
    return whole is None or probe is None or not np.array_equal(whole, probe)
