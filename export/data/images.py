"""Trusted images (data sets, rendered scenes) as BGR arrays.

OpenCV returns None for a file or buffer it cannot decode; these raise instead, so a broken
data set stops at the image that broke it rather than deep in preprocessing. Requests to the
service go through ``service.runtime.imageio``, which also checks sizes and truncation.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np


def read_bgr(path: str | Path) -> np.ndarray:
    """The image file at ``path`` as BGR uint8, its EXIF orientation applied."""
    image = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if image is None:
        raise ValueError(f"cannot read an image from {path}")
    return image


def decode_bgr(data: bytes | np.ndarray) -> np.ndarray:
    """Encoded image bytes (JPEG, PNG) as BGR uint8, its EXIF orientation applied."""
    buf = np.frombuffer(data, np.uint8) if isinstance(data, bytes) else data
    image = cv2.imdecode(buf, cv2.IMREAD_COLOR)
    if image is None:
        raise ValueError("cannot decode the image bytes")
    return image
