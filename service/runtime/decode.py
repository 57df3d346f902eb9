"""The image-decode policy: an encoded cluster image -> the smallest BGR image that loses
nothing the model sees.

A JPEG is decoded at 1/2, 1/4 or 1/8 size when every fruit crop and the global view stay at
or above the model's input size (``imageio.reduction``); coordinates in the answer stay in
the caller's pixels through ``scale``. A camera frame sent without a cluster box is framed
around its fruit (``preprocess.frame_cluster``) before the reduction is chosen, since the
global view then reads a small part of the image."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from service.core.domain import Fruit, clip_to_image
from service.runtime.imageio import check_image, decode_checked, reduction
from service.runtime.preprocess import PreprocessConfig, frame_cluster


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
) -> DecodedCluster:
    """The header is checked once; fruit boxes (and the cluster box) are clipped to the image
    in place; without a cluster box, a camera frame gets one (``frame_cluster``); then the
    image is decoded at the largest reduction ``preprocess`` allows."""
    kind, w, h = check_image(data, max_bytes, max_pixels)
    cb = clip_to_image(fruits, cluster_box, w, h)
    boxes = np.stack([f.box for f in fruits])
    p = preprocess
    if cb is None:
        cb = frame_cluster(boxes, w, h, p.box_margin)
    side = float(max(w, h)) if cb is None else float(max(cb[2] - cb[0], cb[3] - cb[1]))
    factor = reduction(boxes, side, p.global_size, p.local_size, p.box_margin)
    image = decode_checked(data, kind, w, h, factor)
    return DecodedCluster(image, image.shape[1] / w, cb, (w, h))
