"""Removing a harvested fruit from an image: OpenCV inpainting over its (dilated) mask.

Shared by the service's harvest step and by ``export.dataset states``. Only a region around
the fruit is processed, so the cost follows the fruit's size, not the image's. What the
ellipse reaches, the fruit's box grown by its rim, is ``service.core.domain.painted_bounds``.
"""

from __future__ import annotations

import cv2
import numpy as np

from service.core.domain import DILATE, painted_rim

INPAINT_RADIUS = 5  # pixels of neighbourhood OpenCV's Telea method looks at
# Telea's cost grows with the hole's area: holes wider than this are filled at reduced scale
# (the filled pixels are smooth anyway) and only the masked pixels are pasted back.
MAX_HOLE_PX = 24


def fruit_mask(shape: tuple[int, int], box, polygon=None, dilate: float = DILATE) -> np.ndarray:
    """uint8 mask (255 = remove): the polygon if given, else the ellipse inscribed in the box."""
    mask = np.zeros(shape[:2], np.uint8)
    x1, y1, x2, y2 = (float(v) for v in box)
    grow = painted_rim(box, dilate)
    if polygon is not None and len(polygon) >= 3:
        pts = np.round(np.asarray(polygon, np.float64).reshape(-1, 2) * 4).astype(np.int32)
        cv2.fillPoly(mask, [pts], 255, cv2.LINE_8, 2)
        k = max(1, round(grow)) * 2 + 1
        return cv2.dilate(mask, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k)))
    centre = (round((x1 + x2) / 2 * 4), round((y1 + y2) / 2 * 4))
    axes = (max(1, round(((x2 - x1) / 2 + grow) * 4)), max(1, round(((y2 - y1) / 2 + grow) * 4)))
    cv2.ellipse(mask, centre, axes, 0, 0, 360, 255, -1, cv2.LINE_8, 2)
    return mask


def remove_fruit(
    image: np.ndarray,
    box,
    polygon=None,
    dilate: float = DILATE,
    max_hole_px: int | None = MAX_HOLE_PX,
) -> np.ndarray:
    """A copy of ``image`` with the fruit in ``box`` (or ``polygon``) painted over.

    ``max_hole_px``: a hole wider than this is filled at the scale that makes it this wide;
    None fills at full resolution."""
    h, w = image.shape[:2]
    x1, y1, x2, y2 = (float(v) for v in box)
    pad = max(x2 - x1, y2 - y1) * (0.25 + dilate) + 2 * INPAINT_RADIUS
    rx0, ry0 = max(0, int(x1 - pad)), max(0, int(y1 - pad))
    rx1, ry1 = min(w, int(np.ceil(x2 + pad))), min(h, int(np.ceil(y2 + pad)))
    out = image.copy()
    if rx1 <= rx0 or ry1 <= ry0:
        return out
    local_box = (x1 - rx0, y1 - ry0, x2 - rx0, y2 - ry0)
    local_poly = None
    if polygon is not None:
        local_poly = np.asarray(polygon, np.float64).reshape(-1, 2) - [rx0, ry0]
    roi = np.ascontiguousarray(out[ry0:ry1, rx0:rx1])
    mask = fruit_mask(roi.shape, local_box, local_poly, dilate)
    side = max(x2 - x1, y2 - y1) * (1 + dilate)
    if max_hole_px is None or side <= max_hole_px:
        out[ry0:ry1, rx0:rx1] = cv2.inpaint(roi, mask, INPAINT_RADIUS, cv2.INPAINT_TELEA)
        return out
    s = max_hole_px / side
    size = (max(1, round(roi.shape[1] * s)), max(1, round(roi.shape[0] * s)))
    small = cv2.inpaint(
        cv2.resize(roi, size, interpolation=cv2.INTER_AREA),
        cv2.resize(mask, size, interpolation=cv2.INTER_NEAREST),
        INPAINT_RADIUS,
        cv2.INPAINT_TELEA,
    )
    filled = cv2.resize(small, (roi.shape[1], roi.shape[0]), interpolation=cv2.INTER_LINEAR)
    hole = mask > 0
    roi[hole] = filled[hole]
    out[ry0:ry1, rx0:rx1] = roi
    return out
