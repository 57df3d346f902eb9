"""Drawing a ranking on the cluster image, for an operator looking from a browser."""

from __future__ import annotations

import cv2
import numpy as np

from service.domain import RankedFruit

FIRST = (0, 230, 255)  # BGR yellow: the fruit to pick now
OTHER = (255, 255, 255)


def draw_ranking(image: np.ndarray, fruits: list[RankedFruit], scale: float = 1.0) -> np.ndarray:
    """A copy of ``image`` with each fruit's box and rank (1 = pick first) drawn on it;
    ``scale`` maps client pixels to ``image`` pixels."""
    out = image.copy()
    thick = max(1, round(max(out.shape[:2]) / 300))
    for f in sorted(fruits, key=lambda f: -f.rank):
        x1, y1, x2, y2 = (round(v * scale) for v in f.box)
        color = FIRST if f.rank == 1 else OTHER
        cv2.rectangle(out, (x1, y1), (x2, y2), color, thick * (2 if f.rank == 1 else 1))
        label = str(f.rank)
        org = (x1 + 3, y1 + 4 + 12 * thick)
        cv2.putText(out, label, org, cv2.FONT_HERSHEY_SIMPLEX, 0.45 * thick, (0, 0, 0), 3 * thick)
        cv2.putText(out, label, org, cv2.FONT_HERSHEY_SIMPLEX, 0.45 * thick, color, thick)
    return out


def png_bytes(image: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", image, [cv2.IMWRITE_PNG_COMPRESSION, 3])
    if not ok:
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()


def ranking_png(image: np.ndarray, fruits: list[RankedFruit], scale: float = 1.0) -> bytes:
    """``draw_ranking`` encoded as PNG: one call, made in a worker thread, since a 4096-pixel
    image takes about a second to draw and encode."""
    return png_bytes(draw_ranking(image, fruits, scale))
