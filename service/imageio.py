"""Image bytes -> BGR array, refusing what is not a whole JPEG or PNG within the limits.

The declared size is read from the header before anything is decoded, so a small file that
claims a huge picture (a decompression bomb) is refused without allocating it.
"""

from __future__ import annotations

import base64
import binascii
import struct

import cv2
import numpy as np

from service.errors import BadInput, TooLarge, UnsupportedMedia

JPEG_MAGIC = b"\xff\xd8\xff"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
_SOF = {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF}


def image_kind(data: bytes) -> str:
    if data.startswith(JPEG_MAGIC):
        return "jpeg"
    if data.startswith(PNG_MAGIC):
        return "png"
    raise UnsupportedMedia("image must be JPEG or PNG")


def _jpeg_size(data: bytes) -> tuple[int, int]:
    i = 2
    n = len(data)
    while i + 4 <= n:
        if data[i] != 0xFF:
            i += 1
            continue
        marker = data[i + 1]
        if marker in (0xD8, 0x01) or 0xD0 <= marker <= 0xD7 or marker == 0xFF:
            i += 1 if marker == 0xFF else 2
            continue
        (length,) = struct.unpack(">H", data[i + 2 : i + 4])
        if marker in _SOF:
            if i + 9 > n:
                break
            h, w = struct.unpack(">HH", data[i + 5 : i + 9])
            return w, h
        i += 2 + length
    raise BadInput("image is corrupt or truncated")


def declared_size(data: bytes) -> tuple[int, int]:
    """(width, height) from the header, without decoding."""
    if image_kind(data) == "png":
        if len(data) < 24 or data[12:16] != b"IHDR":
            raise BadInput("image is corrupt or truncated")
        return struct.unpack(">II", data[16:24])
    return _jpeg_size(data)


def _complete(data: bytes, kind: str) -> bool:
    tail = data.rstrip(b"\x00")[-12:]
    return tail.endswith(b"\xff\xd9") if kind == "jpeg" else b"IEND" in tail


_REDUCED = {
    1: cv2.IMREAD_COLOR,
    2: cv2.IMREAD_REDUCED_COLOR_2,
    4: cv2.IMREAD_REDUCED_COLOR_4,
    8: cv2.IMREAD_REDUCED_COLOR_8,
}


def check_image(data: bytes, max_bytes: int, max_pixels: int) -> tuple[str, int, int]:
    """(kind, width, height) of a whole JPEG/PNG within the limits, read from its header."""
    if not data:
        raise BadInput("image is empty")
    if len(data) > max_bytes:
        raise TooLarge(f"image exceeds {max_bytes} bytes")
    kind = image_kind(data)
    w, h = declared_size(data)
    if w <= 0 or h <= 0:
        raise BadInput("image is corrupt or truncated")
    if w * h > max_pixels:
        raise TooLarge(f"image exceeds {max_pixels} pixels")
    if not _complete(data, kind):
        raise BadInput("image is corrupt or truncated")
    return kind, w, h


def decode_image(data: bytes, max_bytes: int, max_pixels: int, reduce: int = 1) -> np.ndarray:
    """BGR uint8 image (JPEGs optionally decoded at 1/reduce scale), or a ServiceError."""
    return decode_checked(data, *check_image(data, max_bytes, max_pixels), reduce)


def decode_checked(data: bytes, kind: str, w: int, h: int, reduce: int = 1) -> np.ndarray:
    """Decodes an image that check_image has passed as (kind, w, h)."""
    if kind != "jpeg":
        reduce = 1
    img = cv2.imdecode(np.frombuffer(data, np.uint8), _REDUCED[reduce])
    if img is None or img.shape[1] != -(-w // reduce) or img.shape[0] != -(-h // reduce):
        raise BadInput("image is corrupt or truncated")
    return img


def reduction(
    boxes: np.ndarray, region_side: float, global_size: int, local_size: int, margin: float
) -> int:
    """The largest JPEG decode reduction (1, 2, 4, 8) that keeps every fruit crop and the
    global view at or above the model's input size, so reduced decoding loses nothing."""
    crop = float(np.min(np.maximum(boxes[:, 2] - boxes[:, 0], boxes[:, 3] - boxes[:, 1])))
    crop *= 1 + 2 * margin
    for factor in (8, 4, 2):
        if crop / factor >= local_size and region_side / factor >= global_size:
            return factor
    return 1


def decode_base64(text: str, max_bytes: int) -> bytes:
    if not isinstance(text, str) or not text:
        raise BadInput("image must be a non-empty base64 string")
    if len(text) > (max_bytes * 4) // 3 + 8:
        raise TooLarge(f"image exceeds {max_bytes} bytes")
    if text.startswith("data:") and "," in text:
        text = text.split(",", 1)[1]
    try:
        return base64.b64decode(text, validate=True)
    except (binascii.Error, ValueError) as exc:
        raise BadInput("image is not valid base64") from exc
