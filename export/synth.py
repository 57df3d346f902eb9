"""Synthetic tomato clusters with a hidden 3-D scene and a ground-truth picking order.

    python -m export.synth --out data/train --clusters 1500 --seed 1

Each cluster is a scene (a dict, stored in its ``annotations.json``): image size, background,
truss (main stem and pedicels), fruits (centre, depth, radii, ripeness) and leaves. The scene
is rendered once per state; after the first-ranked fruit is harvested it is rendered again
without that fruit and its pedicel (exact removal) and re-ranked, until no mature fruit is left.

The picking rule is :func:`picking_order`, a pure function of the scene and of which fruits are
still on the truss. See the README, section "The picking rule".
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import time
from dataclasses import asdict, dataclass, replace
from multiprocessing import Pool
from pathlib import Path
from typing import TypedDict

import cv2
import numpy as np

log = logging.getLogger(__name__)

FORMAT_NAME = "glseqnet-dataset"
FORMAT_VERSION = 1

MATURE_RIPENESS = (0.62, 1.0)  # ripeness range of fruit the robot may pick
IMMATURE_RIPENESS = (0.0, 0.42)  # green and breaker fruit, never picked
BLOCK_COVER = 0.12  # a fruit covered this much by fruit in front of it is blocked
CRISP_BAND = (0.04, 0.25)  # generated scenes keep every fruit cover outside this band
MIN_VISIBLE = 0.35  # "classic" style: every mature fruit shows at least this much of itself
MIN_SLIVER = 0.06  # other styles: a blocked fruit may show as little as this (a sliver)
MIN_BOX_PX = 6  # and every mature fruit's visible box is at least this many pixels a side
MIN_TOP_GAP = 0.10  # generated scenes keep the first two priorities this far apart
W_FREE, W_RIPE, W_VISIBLE = 2.0, 1.0, 1.0  # weights of the priority score
# The picking rule's version, in each dataset.json. 1: the ripeness term read the scene's
# ripeness, which the colour spread (tint) hides by up to 0.105 of the term; 2 (2026-12-17):
# it reads the ripeness the skin shows (skin_ripeness). Classic-style labels are the same.
RULE_VERSION = 2


STYLES = ("greenhouse", "classic", "heldout")


@dataclass(frozen=True)
class SynthParams:
    # "greenhouse" (the default): close-up framing, fruit hidden down to a sliver, colour
    # stages of real trusses, calyx, skin texture, soft highlights, ribbed and cherry shapes,
    # stems in front, wide lighting and camera randomization. "classic": the first
    # generator's look (every fruit at least 35 % visible), kept for comparable results.
    # "heldout": a style training never uses (matte shading, extra-close framing, sky and
    # concrete backgrounds), scored as its own test set.
    style: str = "greenhouse"
    mature: tuple[int, int] = (2, 8)  # number of mature fruit per cluster, inclusive
    immature: tuple[int, int] = (0, 6)  # number of green fruit per cluster, inclusive
    size: tuple[int, int] = (250, 700)  # image side range, pixels
    label_noise: float = 0.0  # probability that a state's ranks get one adjacent swap
    box_noise: float = 0.0  # boxes jittered by up to this fraction of their size
    max_attempts: int = 60  # scenes re-drawn until they pass the crispness checks
    # Appearance ranges; the defaults are the training distribution, ``SHIFTED`` leaves it.
    fruit_scale: tuple[float, float] = (0.85, 1.15)  # fruit radius relative to the cluster's
    exposure: tuple[float, float] = (0.75, 1.2)  # overall brightness gain
    cast: tuple[float, float] = (0.88, 1.12)  # per-channel colour gain
    backgrounds: tuple[str, ...] = ()  # empty: the style's own families


class Appearance(TypedDict, total=False):
    """SynthParams fields that move a data set away from the training distribution."""

    style: str
    fruit_scale: tuple[float, float]
    exposure: tuple[float, float]
    cast: tuple[float, float]
    backgrounds: tuple[str, ...]


# A test distribution outside every training range: dim light with a strong colour cast,
# a dark background never seen in training, and smaller fruit.
SHIFTED: Appearance = {
    "style": "classic",
    "fruit_scale": (0.6, 0.8),
    "exposure": (0.45, 0.7),
    "cast": (0.72, 1.28),
    "backgrounds": ("night",),
}


# ---------------------------------------------------------------------------------------------
# Colour


_RIPENESS_KEYS = np.array([0.0, 0.3, 0.5, 0.62, 0.8, 1.0])
_RIPENESS_RGB = np.array(
    [
        [62, 128, 38],
        [120, 160, 48],
        [200, 170, 60],
        [238, 132, 44],
        [222, 70, 30],
        [170, 22, 18],
    ],
    dtype=np.float32,
)


# The colour stages of real trusses in diffuse daylight (paler, pinker and more orange than
# the classic ramp): green, breaker, turning (the first pickable), pink, light red, red.
_STAGE_KEYS = np.array([0.0, 0.25, 0.42, 0.62, 0.74, 0.87, 1.0])
_STAGE_RGB = np.array(
    [
        [88, 138, 58],
        [150, 168, 86],
        [198, 172, 104],
        [214, 128, 78],
        [226, 110, 96],
        [214, 74, 60],
        [178, 40, 34],
    ],
    dtype=np.float32,
)


def ripeness_rgb(t: float, style: str = "classic") -> np.ndarray:
    """Skin colour (RGB, 0..255) along the continuum green -> breaker -> turning -> red."""
    keys, rgb = (_RIPENESS_KEYS, _RIPENESS_RGB) if style == "classic" else (_STAGE_KEYS, _STAGE_RGB)
    return np.array([np.interp(t, keys, rgb[:, c]) for c in range(3)])


def skin_ripeness(f: dict) -> float:
    """The ripeness a fruit's skin shows: its ripeness moved by its fruit-to-fruit colour
    spread (``tint``, absent in the classic style). The renderer paints it and the picking
    rule reads it, so the rule's ripeness is the one the image shows."""
    return float(np.clip(f["ripeness"] + f.get("tint", 0.0) * 0.5, 0, 1))


def _grade(rgb: np.ndarray, saturation: float, hue: float) -> np.ndarray:
    """RGB (..., 3) with its saturation scaled and a hue turn: ``hue`` > 0 moves red towards
    orange (red light into green), < 0 towards pink (into blue)."""
    grey = rgb.mean(-1, keepdims=True)
    out = grey + (rgb - grey) * saturation
    out[..., 1 if hue > 0 else 2] += abs(hue) * 0.4 * out[..., 0]
    return np.clip(out, 0, 255)


# ---------------------------------------------------------------------------------------------
# Scene sampling


def _u(rng, lo, hi) -> float:
    return float(rng.uniform(lo, hi))


def stem_points(rng, w: int, h: int, cx: float, cy: float, spread: float) -> list[list[float]]:
    x0 = cx + _u(rng, -0.25, 0.25) * w
    pts = []
    for k in range(7):
        s = k / 6
        x = x0 + (cx - x0) * s + spread * 0.5 * np.sin(s * np.pi * _u(rng, 0.8, 1.6))
        y = -0.05 * h + (cy + spread * 0.3 + 0.05 * h) * s
        pts.append([float(x), float(y)])
    return pts


def _leaf_polygon(rng, cx: float, cy: float, length: float, angle: float) -> list[list[float]]:
    width = length * _u(rng, 0.32, 0.48)
    ss = np.linspace(0, 1, 24)
    half = 0.5 * width * np.sin(np.pi * ss) ** 0.8
    teeth = 1 + 0.08 * np.sign(np.sin(ss * np.pi * 14))
    xs = (ss - 0.5) * length
    upper = np.stack([xs, half * teeth], 1)
    lower = np.stack([xs[::-1], -(half * teeth)[::-1]], 1)
    poly = np.concatenate([upper, lower])
    c, s = np.cos(angle), np.sin(angle)
    rot = poly @ np.array([[c, s], [-s, c]])
    return (rot + np.array([cx, cy])).round(1).tolist()


def _lens_area(d: float, r1: float, r2: float) -> float:
    """Area shared by two discs of radii r1, r2 whose centres are d apart."""
    if d >= r1 + r2:
        return 0.0
    if d <= abs(r1 - r2):
        return np.pi * min(r1, r2) ** 2
    a1 = r1 * r1 * np.arccos((d * d + r1 * r1 - r2 * r2) / (2 * d * r1))
    a2 = r2 * r2 * np.arccos((d * d + r2 * r2 - r1 * r1) / (2 * d * r2))
    tri = 0.5 * np.sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2))
    return float(a1 + a2 - tri)


def _pair_ok(x: float, y: float, r: float, f: dict, deep: bool = False) -> bool:
    """Two fruit either barely touch or clearly overlap; unless ``deep``, neither hides most
    of the other."""
    d = float(np.hypot(x - f["cx"], y - f["cy"]))
    if d < (0.12 if deep else 0.45) * (r + f["r"]):
        return False
    lens = _lens_area(d, r, f["r"])
    lo, hi = CRISP_BAND[0] - 0.02, CRISP_BAND[1] + 0.04
    return all(not lo < lens / (np.pi * rr * rr) < hi for rr in (r, f["r"]))


CLASSIC_BACKGROUNDS = ("film", "pipes", "soil", "foliage")
GREENHOUSE_BACKGROUNDS = ("film", "pipes", "soil", "foliage", "gutter", "hand")
HELDOUT_BACKGROUNDS = ("sky", "concrete")


def sample_scene(rng: np.random.Generator, params: SynthParams) -> dict:
    """One random cluster scene (not yet checked for crispness)."""
    if params.style not in STYLES:
        raise ValueError(f"style must be one of {', '.join(STYLES)}, not {params.style!r}")
    if params.style != "classic":
        return sample_close_up(rng, params)
    return sample_classic(rng, params)


def sample_classic(rng: np.random.Generator, params: SynthParams) -> dict:
    """A scene of the first generator's ("classic") look. The draws keep their order (image
    size, fruit, leaves, then the look), so a seed makes the same scene as it always did."""
    w = int(rng.integers(params.size[0], params.size[1] + 1))
    h = int(np.clip(w * _u(rng, 0.75, 1.33), params.size[0], params.size[1]))
    n_m = int(rng.integers(params.mature[0], params.mature[1] + 1))
    n_g = int(rng.integers(params.immature[0], params.immature[1] + 1))
    side = min(w, h)
    r0 = side * _u(rng, 0.30, 0.38) / np.sqrt(n_m + n_g + 1.5)
    cx, cy = w * _u(rng, 0.42, 0.58), h * _u(rng, 0.45, 0.6)
    spread = r0 * np.sqrt(n_m + n_g) * 0.95
    stem = stem_points(rng, w, h, cx, cy - spread * 0.6, spread)
    fruits = _classic_fruits(rng, params, n_m, n_g, r0, (cx, cy, spread), (w, h))
    name_and_hang(fruits, stem)
    leaves = _classic_leaves(rng, fruits)
    bg_kind = str(rng.choice(list(params.backgrounds or CLASSIC_BACKGROUNDS)))
    return {
        "width": w,
        "height": h,
        "stem": stem,
        "stem_width": round(max(2.0, r0 * _u(rng, 0.12, 0.2)), 1),
        "stem_rgb": [round(v, 1) for v in rng.uniform([70, 110, 40], [120, 150, 70]).tolist()],
        "fruits": fruits,
        "leaves": leaves,
        "background": {"kind": bg_kind, "seed": int(rng.integers(2**31))},
        "light": [round(v, 3) for v in (_u(rng, -0.6, 0.6), _u(rng, -0.8, -0.2), 0.8)],
        "exposure": round(_u(rng, *params.exposure), 3),
        "gradient": [round(_u(rng, -0.15, 0.15), 3), round(_u(rng, -0.15, 0.15), 3)],
        "cast": [round(_u(rng, *params.cast), 3) for _ in range(3)],
        "blur": round(_u(rng, 0.0, 1.3), 2),
        "noise": round(_u(rng, 0.0, 7.0), 2),
        "jpeg_quality": int(rng.integers(60, 96)),
    }


def _classic_fruits(rng, params: SynthParams, n_m: int, n_g: int, r0: float, cluster, size):
    """Mature and green fruit in random order around the cluster (cx, cy, spread); a fruit
    with no room is left out, so the cluster is smaller."""
    cx, cy, spread = cluster
    w, h = size
    fruits: list[dict] = []
    kinds = ["m"] * n_m + ["g"] * n_g
    rng.shuffle(kinds)
    # Mature ripeness is stratified so that a cluster's fruit differ visibly in colour.
    lo, hi = MATURE_RIPENESS
    strata = iter(lo + (rng.permutation(n_m) + rng.uniform(0.15, 0.85, n_m)) / n_m * (hi - lo))
    for kind in kinds:
        depth = _u(rng, 0.0, 1.0)
        r = (
            r0
            * _u(rng, *params.fruit_scale)
            * (1.12 - 0.24 * depth)
            * (0.85 if kind == "g" else 1.0)
        )
        spot = _place_classic(rng, fruits, kind, r, cx, cy, spread, w, h)
        if spot is None:
            continue
        ripeness = next(strata) if kind == "m" else _u(rng, *IMMATURE_RIPENESS)
        fruits.append(
            {
                "kind": kind,
                "cx": round(float(spot[0]), 2),
                "cy": round(float(spot[1]), 2),
                "r": round(float(r), 2),
                "aspect": round(_u(rng, 0.88, 1.0), 3),  # vertical / horizontal radius
                "angle": round(_u(rng, -0.4, 0.4), 3),  # radians
                "depth": round(depth, 4),  # 0 nearest the camera, 1 farthest
                "ripeness": round(float(ripeness), 4),
                "calyx": round(_u(rng, -0.5, 0.5), 3),  # calyx offset from the top, radians
                "shade": round(_u(rng, 0.85, 1.1), 3),
            }
        )
    return fruits


def _place_classic(rng, fruits, kind, r, cx, cy, spread, w, h):
    """A centre for a new fruit around the cluster centre, a mature one wholly inside the
    image; None when 40 tries find no room."""
    for _ in range(40):
        fx = cx + rng.normal(0, spread * 0.55)
        fy = cy + rng.normal(0, spread * 0.45)
        if kind == "m" and not (r * 1.1 < fx < w - r * 1.1 and r * 1.1 < fy < h - r * 1.1):
            continue
        if all(_pair_ok(fx, fy, r, f) for f in fruits):
            return fx, fy
    return None


def _classic_leaves(rng, fruits: list[dict]) -> list[dict]:
    """Up to three leaves, most beside a mature fruit (none when no fruit is mature)."""
    mature_i = [i for i, f in enumerate(fruits) if f["kind"] == "m"]
    leaves = []
    for _ in range(int(rng.integers(0, 4)) if mature_i else 0):
        pick = mature_i if rng.random() < 0.8 else range(len(fruits))
        f = fruits[int(rng.choice(pick))]
        a = _u(rng, 0, 2 * np.pi)
        dist = f["r"] * _u(rng, 0.9, 1.6)
        length = f["r"] * _u(rng, 1.6, 2.8)
        lx, ly = f["cx"] + np.cos(a) * dist, f["cy"] + np.sin(a) * dist
        leaves.append(
            {
                "poly": _leaf_polygon(rng, lx, ly, length, a + _u(rng, -0.6, 0.6)),
                "rgb": [round(v, 1) for v in rng.uniform([38, 95, 28], [75, 145, 60]).tolist()],
            }
        )
    return leaves


def name_and_hang(fruits: list[dict], stem: list[list[float]]) -> None:
    """Ids (f0.. mature, g0.. green) and each fruit's pedicel end on the stem, in place."""
    for prefix, kind in (("f", "m"), ("g", "g")):
        for k, f in enumerate(f for f in fruits if f["kind"] == kind):
            f["id"] = f"{prefix}{k}"
    pts = np.array(stem)
    for f in fruits:
        top = np.array([f["cx"], f["cy"] - f["r"] * f["aspect"] * 0.8])
        j = int(np.argmin(np.hypot(*(pts - top).T)))
        f["pedicel"] = [round(float(v), 1) for v in pts[j]]


def band_polygon(pts: np.ndarray, width: float) -> list[list[float]]:
    """A stem of ``width`` along the polyline ``pts`` as a closed polygon."""
    d = np.gradient(pts, axis=0)
    n = np.stack([-d[:, 1], d[:, 0]], 1) / (np.linalg.norm(d, axis=1, keepdims=True) + 1e-9)
    half = width / 2
    return np.concatenate([pts + n * half, (pts - n * half)[::-1]]).round(1).tolist()


def _place_close_up(rng, fruits, kind, r, depth, cx, cy, spread, w, h, edge_ok):
    """A centre for a new fruit: often tucked behind an earlier one (hidden down to a
    sliver), else around the cluster centre; None when there is no room."""
    for _ in range(40):
        behind = [f for f in fruits if f["depth"] < depth]
        if behind and rng.random() < 0.45:
            f = behind[int(rng.integers(len(behind)))]
            a = _u(rng, 0, 2 * np.pi)
            dist = _u(rng, 0.2, 0.85) * (r + f["r"])
            fx, fy = f["cx"] + np.cos(a) * dist, f["cy"] + np.sin(a) * dist
        else:
            fx = cx + rng.normal(0, spread * 0.55)
            fy = cy + rng.normal(0, spread * 0.45)
        # Mature fruit may be cut by the image edge, never by more than about half.
        m = -0.1 * r if (kind == "m" and edge_ok) else r * 1.1
        if kind == "m" and not (m < fx < w - m and m < fy < h - m):
            continue
        if all(_pair_ok(fx, fy, r, f, deep=True) for f in fruits):
            return fx, fy
    return None


def sample_close_up(rng: np.random.Generator, params: SynthParams) -> dict:
    """A close-up scene of the "greenhouse" or "heldout" style."""
    held = params.style == "heldout"
    w = int(rng.integers(params.size[0], params.size[1] + 1))
    h = int(np.clip(w * _u(rng, 0.75, 1.4), params.size[0], params.size[1]))
    variety = str(rng.choice(["round", "round", "cherry", "beefsteak"]))
    n_m = int(rng.integers(params.mature[0], params.mature[1] + 1))
    n_g = int(rng.integers(params.immature[0], min(params.immature[1], 3) + 1))
    n = n_m + n_g
    side = min(w, h)
    framing = (0.5, 0.62) if held else (0.36, 0.52)  # fruit radius x sqrt(n) / image side
    r0 = side * _u(rng, *framing) / np.sqrt(n + 1.0) * (0.8 if variety == "cherry" else 1.0)
    cx, cy = w * _u(rng, 0.38, 0.62), h * _u(rng, 0.4, 0.62)
    spread = r0 * np.sqrt(n) * 0.9
    stem = stem_points(rng, w, h, cx, cy - spread * 0.6, spread)
    edge_ok = rng.random() < 0.4
    fruits = _close_up_fruits(rng, variety, n_m, n_g, r0, (cx, cy, spread), (w, h), edge_ok)
    name_and_hang(fruits, stem)
    stem_rgb = rng.uniform([70, 110, 40], [125, 155, 75])
    leaves = _close_up_leaves(rng, fruits, (cx, cy), r0)
    leaves += _crossing_stems(rng, (cx, cy, spread), r0, stem_rgb)
    backgrounds = params.backgrounds or (HELDOUT_BACKGROUNDS if held else GREENHOUSE_BACKGROUNDS)
    bg_kind = str(rng.choice(list(backgrounds)))
    return {
        "style": params.style,
        "width": w,
        "height": h,
        "stem": stem,
        "stem_width": round(max(2.0, r0 * _u(rng, 0.1, 0.18)), 1),
        "stem_rgb": [round(v, 1) for v in stem_rgb.tolist()],
        "fruits": fruits,
        "leaves": leaves,
        "background": {"kind": bg_kind, "seed": int(rng.integers(2**31))},
        "light": [round(v, 3) for v in (_u(rng, -0.7, 0.7), _u(rng, -0.9, -0.1), 0.8)],
        "exposure": round(_u(rng, 0.6, 1.35), 3),
        "gradient": [round(_u(rng, -0.25, 0.25), 3), round(_u(rng, -0.25, 0.25), 3)],
        "cast": [round(_u(rng, 0.8, 1.22), 3) for _ in range(3)],  # white balance
        "saturation": round(_u(rng, 0.55, 1.3), 3),
        "hue": round(_u(rng, -0.25, 0.25), 3),
        "ambient": round(_u(rng, 0.3, 0.65), 3),  # diffuse daylight flattens the shading
        "specular": [round(_u(rng, 4, 40), 1), round(_u(rng, 40, 170), 1)],  # power, gain
        "texture": round(_u(rng, 0.0, 0.07), 3),
        "shadow": round(_u(rng, 0.0, 0.6), 3),  # contact shadow strength (0: none)
        "matte": held,  # the held-out shading model: no highlight, wrapped diffuse light
        "blur": round(_u(rng, 0.0, 1.8), 2),
        "noise": round(_u(rng, 0.0, 10.0), 2),
        "jpeg_quality": int(rng.integers(45, 96)),
    }


def _close_up_fruits(rng, variety: str, n_m: int, n_g: int, r0: float, cluster, size, edge_ok):
    """The close-up's fruit around the cluster (cx, cy, spread), often tucked behind one
    another; a beefsteak cluster's fruit share their number of ribs."""
    cx, cy, spread = cluster
    w, h = size
    kinds = ["m"] * n_m + ["g"] * n_g
    rng.shuffle(kinds)
    lo, hi = MATURE_RIPENESS
    strata = iter(lo + (rng.permutation(n_m) + rng.uniform(0.15, 0.85, n_m)) / n_m * (hi - lo))
    ribs = int(rng.integers(5, 9)) if variety == "beefsteak" else 0
    fruits: list[dict] = []
    for kind in kinds:
        depth = _u(rng, 0.0, 1.0)
        r = r0 * _u(rng, 0.85, 1.15) * (1.12 - 0.24 * depth) * (0.85 if kind == "g" else 1.0)
        spot = _place_close_up(rng, fruits, kind, r, depth, cx, cy, spread, w, h, edge_ok)
        if spot is None:
            continue
        ripeness = next(strata) if kind == "m" else _u(rng, *IMMATURE_RIPENESS)
        aspect = (0.74, 0.9) if variety == "beefsteak" else (0.88, 1.0)
        fruits.append(
            {
                "kind": kind,
                "cx": round(float(spot[0]), 2),
                "cy": round(float(spot[1]), 2),
                "r": round(float(r), 2),
                "aspect": round(_u(rng, *aspect), 3),
                "angle": round(_u(rng, -0.4, 0.4), 3),
                "depth": round(depth, 4),
                "ripeness": round(float(ripeness), 4),
                "calyx": round(_u(rng, -0.5, 0.5), 3),
                "shade": round(_u(rng, 0.88, 1.08), 3),
                "ribs": ribs,
                "rib_depth": round(_u(rng, 0.03, 0.08), 3) if ribs else 0.0,
                "rib_phase": round(_u(rng, 0, 2 * np.pi), 3),
                "tint": round(_u(rng, -0.08, 0.08), 3),  # fruit-to-fruit colour spread
            }
        )
    return fruits


def _close_up_leaves(rng, fruits: list[dict], centre, r0: float) -> list[dict]:
    """Up to four leaves, each beside a fruit (beside the cluster centre when none)."""
    cx, cy = centre
    leaves = []
    for _ in range(int(rng.integers(0, 5))):
        f = fruits[int(rng.integers(len(fruits)))] if fruits else {"cx": cx, "cy": cy, "r": r0}
        a = _u(rng, 0, 2 * np.pi)
        dist, length = f["r"] * _u(rng, 0.8, 1.7), f["r"] * _u(rng, 1.6, 3.2)
        lx, ly = f["cx"] + np.cos(a) * dist, f["cy"] + np.sin(a) * dist
        leaves.append(
            {
                "poly": _leaf_polygon(rng, lx, ly, length, a + _u(rng, -0.6, 0.6)),
                "rgb": [round(v, 1) for v in rng.uniform([38, 95, 28], [80, 150, 65]).tolist()],
            }
        )
    return leaves


def _crossing_stems(rng, cluster, r0: float, stem_rgb: np.ndarray) -> list[dict]:
    """Up to two stems or pedicels crossing in front of fruit (they occlude like leaves do)."""
    cx, cy, spread = cluster
    leaves = []
    for _ in range(int(rng.integers(0, 3))):
        a = _u(rng, 0, np.pi)
        length = spread * _u(rng, 1.0, 2.2)
        x0, y0 = cx + rng.normal(0, spread * 0.4), cy + rng.normal(0, spread * 0.4)
        ss = np.linspace(-0.5, 0.5, 12)[:, None]
        bend = _u(rng, -0.15, 0.15) * length * (1 - 4 * ss**2)
        pts = np.hstack([x0 + ss * length * np.cos(a), y0 + ss * length * np.sin(a)])
        pts += bend * np.array([[-np.sin(a), np.cos(a)]])
        leaves.append(
            {
                "poly": band_polygon(pts, max(2.0, r0 * _u(rng, 0.08, 0.16))),
                "rgb": [round(float(v * _u(rng, 0.8, 1.1)), 1) for v in stem_rgb],
                "stem": True,
            }
        )
    return leaves


# ---------------------------------------------------------------------------------------------
# Geometry: masks in each fruit's bounding box, an id map per state


def _fruit_geometry(f: dict) -> tuple[int, int, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(x0, y0, u, v, d2, coverage) on the fruit's pixel box; d2 < 1 inside the ellipse."""
    rx, ry = f["r"], f["r"] * f["aspect"]
    ribs, rib_depth = int(f.get("ribs", 0)), float(f.get("rib_depth", 0.0))
    ext = max(rx, ry) * (1 + rib_depth) + 2
    x0, y0 = int(np.floor(f["cx"] - ext)), int(np.floor(f["cy"] - ext))
    x1, y1 = int(np.ceil(f["cx"] + ext)), int(np.ceil(f["cy"] + ext))
    yy, xx = np.mgrid[y0:y1, x0:x1].astype(np.float32)
    dx, dy = xx + 0.5 - f["cx"], yy + 0.5 - f["cy"]
    c, s = np.cos(f["angle"]), np.sin(f["angle"])
    u = (c * dx + s * dy) / rx
    v = (-s * dx + c * dy) / ry
    d2 = u * u + v * v
    if ribs:  # a ribbed (beefsteak) outline: the radius swells and dips around the fruit
        lobes = 1 + rib_depth * np.cos(ribs * np.arctan2(v, u) + f.get("rib_phase", 0.0))
        d2 = d2 / lobes**2
    alpha = np.clip((1 - np.sqrt(d2)) * min(rx, ry) + 0.5, 0, 1)
    return x0, y0, u, v, d2, alpha


def _leaf_mask(leaf: dict, w: int, h: int) -> tuple[int, int, np.ndarray]:
    poly = np.array(leaf["poly"], dtype=np.float32)
    x0, y0 = np.floor(poly.min(0)).astype(int) - 1
    x1, y1 = np.ceil(poly.max(0)).astype(int) + 2
    m = np.zeros((y1 - y0, x1 - x0), dtype=np.uint8)
    cv2.fillPoly(m, [np.round((poly - [x0, y0]) * 4).astype(np.int32)], 255, cv2.LINE_AA, 2)
    return int(x0), int(y0), m


def _paste_bool(dst: np.ndarray, x0: int, y0: int, mask: np.ndarray, value: int) -> None:
    h, w = dst.shape
    mh, mw = mask.shape
    ax0, ay0, ax1, ay1 = max(x0, 0), max(y0, 0), min(x0 + mw, w), min(y0 + mh, h)
    if ax1 <= ax0 or ay1 <= ay0:
        return
    sub = mask[ay0 - y0 : ay1 - y0, ax0 - x0 : ax1 - x0]
    dst[ay0:ay1, ax0:ax1][sub] = value


class SceneGeometry:
    """Masks of a scene, reused by every state (only which fruit are present changes)."""

    def __init__(self, scene: dict):
        self.scene = scene
        self.w, self.h = scene["width"], scene["height"]
        self.fruit = []
        for f in scene["fruits"]:
            x0, y0, u, v, d2, alpha = _fruit_geometry(f)
            self.fruit.append((x0, y0, u, v, d2, alpha, alpha >= 0.5))
        self.leaf = [_leaf_mask(leaf, self.w, self.h) for leaf in scene["leaves"]]
        # Far to near: later entries are drawn over earlier ones.
        self.order = sorted(range(len(scene["fruits"])), key=lambda i: -scene["fruits"][i]["depth"])

    def id_maps(self, present: set[str]) -> tuple[np.ndarray, np.ndarray]:
        """(fruit-only id map, id map with leaves as -2); -1 is background."""
        fruit_map = np.full((self.h, self.w), -1, dtype=np.int16)
        fruits = self.scene["fruits"]
        for i in self.order:
            if fruits[i]["id"] in present:
                x0, y0, *_, mask = self.fruit[i]
                _paste_bool(fruit_map, x0, y0, mask, i)
        full = fruit_map.copy()
        for x0, y0, m in self.leaf:
            _paste_bool(full, x0, y0, m >= 128, -2)
        return fruit_map, full

    def measure(self, present: set[str]) -> dict[str, dict]:
        """Per present mature fruit: fruit cover, visible fraction and visible box."""
        fruit_map, full = self.id_maps(present)
        out = {}
        for i, f in enumerate(self.scene["fruits"]):
            if f["kind"] != "m" or f["id"] not in present:
                continue
            x0, y0, *_, mask = self.fruit[i]
            area = float(mask.sum())
            # The part of the fruit's box inside the image.
            cx0, cy0 = max(x0, 0), max(y0, 0)
            cx1, cy1 = min(x0 + mask.shape[1], self.w), min(y0 + mask.shape[0], self.h)
            mask = mask[cy0 - y0 : cy1 - y0, cx0 - x0 : cx1 - x0]
            fm = fruit_map[cy0:cy1, cx0:cx1]
            vis = full[cy0:cy1, cx0:cx1] == i
            x0, y0 = cx0, cy0
            ys, xs = np.nonzero(vis)
            box = (
                [
                    float(xs.min() + x0),
                    float(ys.min() + y0),
                    float(xs.max() + x0 + 1),
                    float(ys.max() + y0 + 1),
                ]
                if len(xs)
                else None
            )
            out[f["id"]] = {
                "cover": float(((fm[mask] != i) & (fm[mask] >= 0)).sum()) / area,
                "visible": float(vis.sum()) / area,
                "box": box,
            }
        return out


# ---------------------------------------------------------------------------------------------
# The picking rule


def priorities(scene: dict, present: set[str], geometry: SceneGeometry | None = None) -> dict:
    """Priority score of each present mature fruit (higher is picked first) and its inputs."""
    geometry = geometry or SceneGeometry(scene)
    measured = geometry.measure(present)
    by_id = {f["id"]: f for f in scene["fruits"]}
    out = {}
    for fid, m in measured.items():
        f = by_id[fid]
        free = 0.0 if m["cover"] >= BLOCK_COVER else 1.0
        ripe = (skin_ripeness(f) - MATURE_RIPENESS[0]) / (MATURE_RIPENESS[1] - MATURE_RIPENESS[0])
        score = W_FREE * free + W_RIPE * ripe + W_VISIBLE * m["visible"]
        out[fid] = {**m, "blocked": not free, "score": score, "depth": f["depth"]}
    return out


def picking_order(scene: dict, present: set[str], geometry: SceneGeometry | None = None) -> list:
    """Present mature fruit ids, first to pick first: by score, then nearer, then id."""
    pr = priorities(scene, present, geometry)
    return sorted(pr, key=lambda k: (-pr[k]["score"], pr[k]["depth"], k))


# ---------------------------------------------------------------------------------------------
# Rendering


def _background(scene: dict) -> np.ndarray:
    """Out-of-focus greenhouse background with the main stem, BGR float32."""
    full_w, full_h = scene["width"], scene["height"]
    w, h = full_w // 2, full_h // 2  # drawn at half resolution: it is blurred anyway
    bg = scene["background"]
    rng = np.random.default_rng(bg["seed"])
    kind = bg["kind"]

    def blobs(lo, hi, scale):
        small = rng.uniform(0, 1, (max(2, h // scale), max(2, w // scale))).astype(np.float32)
        field = cv2.resize(small, (w, h), interpolation=cv2.INTER_LINEAR)
        lo = np.asarray(lo, np.float32)
        return cv2.merge([field * (hi[c] - lo[c]) + lo[c] for c in range(3)])

    if kind == "film":
        img = blobs([200, 205, 200], [240, 242, 238], 40)
        for x in rng.uniform(0, w, int(rng.integers(2, 6))):
            cv2.line(img, (int(x), 0), (int(x + rng.uniform(-30, 30)), h), (180, 185, 180), 2)
    elif kind == "pipes":
        img = blobs([40, 45, 40], [90, 95, 85], 30)
        for y in rng.uniform(0.5 * h, h, int(rng.integers(1, 4))):
            t = int(rng.uniform(6, 18))
            cv2.line(img, (0, int(y)), (w, int(y)), (170, 175, 180), t)
            cv2.line(img, (0, int(y - t / 4)), (w, int(y - t / 4)), (225, 230, 235), max(1, t // 4))
    elif kind == "night":  # only in the shifted test set
        img = blobs([4, 6, 5], [28, 30, 26], 25)
    elif kind == "soil":
        img = blobs([60, 75, 95], [110, 125, 150], 8)
    elif kind == "gutter":  # a white gutter and a dark crop row behind it
        img = blobs([30, 50, 35], [80, 100, 80], 20)
        y = int(rng.uniform(0.55, 0.9) * h)
        cv2.rectangle(img, (0, y), (w, y + int(rng.uniform(8, 24))), (225, 228, 230), -1)
    elif kind == "hand":  # a worker's glove or hand at the edge of the frame
        img = blobs([150, 170, 160], [210, 220, 215], 30)
        c = (int(rng.uniform(0, 1) * w), int(rng.choice([0.0, 1.0]) * h))
        axes = (int(rng.uniform(0.15, 0.3) * w), int(rng.uniform(0.1, 0.25) * h))
        skin = rng.uniform([120, 150, 190], [170, 190, 235]).tolist()
        cv2.ellipse(img, c, axes, float(rng.uniform(0, 180)), 0, 360, skin, -1)
    elif kind == "sky":  # only in the held-out style: bright sky through the roof
        img = blobs([225, 200, 170], [255, 235, 215], 60)
    elif kind == "concrete":  # only in the held-out style
        img = blobs([120, 122, 125], [165, 168, 170], 4)
    else:
        img = blobs([25, 55, 25], [60, 110, 55], 20)
    # Background foliage: out-of-focus leaves (BGR).
    for _ in range(int(rng.integers(2, 8))):
        poly = _leaf_polygon(
            rng, rng.uniform(0, w), rng.uniform(0, h), rng.uniform(40, 160), rng.uniform(0, np.pi)
        )
        col = rng.uniform([25, 70, 20], [60, 120, 55])
        cv2.fillPoly(img, [np.array(poly, np.int32)], col.tolist(), cv2.LINE_AA)
    img = cv2.resize(cv2.GaussianBlur(img, (0, 0), 1.25), (full_w, full_h))
    stem = np.array(scene["stem"], np.float32)
    col = np.array(scene["stem_rgb"], np.float32)[::-1].tolist()
    cv2.polylines(
        img,
        [np.round(stem * 4).astype(np.int32)],
        False,
        col,
        max(1, round(scene["stem_width"])),
        cv2.LINE_AA,
        2,
    )
    return img


def _fruit_patch(
    f: dict, geom: tuple, light: np.ndarray, look: dict | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Shaded ellipsoid with highlight and calyx: BGR float32 and alpha. ``look`` (None for
    the classic style) holds the scene's colour grading, shading and texture."""
    x0, y0, u, v, d2, alpha, mask = geom
    nz = np.sqrt(np.clip(1 - d2, 0, 1))
    diffuse = np.clip(u * light[0] + v * light[1] + nz * light[2], 0, 1)
    half = light + np.array([0, 0, 1.0])
    half /= np.linalg.norm(half)
    spec = np.clip(u * half[0] + v * half[1] + nz * half[2], 0, 1) ** 36
    rim = 0.55 + 0.45 * np.sqrt(nz)
    if look is None:  # classic
        base = ripeness_rgb(f["ripeness"])[::-1].astype(np.float32) * f["shade"]
        rgb = base * ((0.3 + 0.8 * diffuse) * rim)[..., None] + (spec * 170)[..., None]
    else:
        skin = ripeness_rgb(skin_ripeness(f), "greenhouse")
        colour = _grade(skin, look["saturation"], look["hue"])
        base = colour[::-1].astype(np.float32) * f["shade"]
        amb = look["ambient"]
        if look["matte"]:  # wrapped diffuse light, no highlight
            light_term = amb + (1 - amb) * np.clip((diffuse + 0.4) / 1.4, 0, 1)
            rgb = base * (light_term * (0.75 + 0.25 * nz))[..., None]
        else:
            power, gain = look["specular"]
            soft = np.clip(u * half[0] + v * half[1] + nz * half[2], 0, 1) ** power
            light_term = amb + (1.1 - amb) * diffuse
            rgb = base * (light_term * rim)[..., None] + (soft * gain)[..., None]
        if look["texture"] > 0:  # fine skin texture: brightness flecks at the fruit's scale
            grain = look["rng"].normal(0, look["texture"], u.shape).astype(np.float32)
            rgb = rgb * (1 + cv2.GaussianBlur(grain, (0, 0), 0.8))[..., None]
    # Calyx: a dark green star at the stem end.
    r = f["r"]
    a0 = -np.pi / 2 + f["calyx"] + f["angle"]
    ccx = f["cx"] - x0 + np.cos(a0) * r * f["aspect"] * 0.72
    ccy = f["cy"] - y0 + np.sin(a0) * r * f["aspect"] * 0.72
    star = []
    for k in range(10):
        ang = a0 + k * np.pi / 5
        rad = r * (0.34 if k % 2 == 0 else 0.08)
        star.append([ccx + np.cos(ang) * rad, ccy + np.sin(ang) * rad * 0.6])
    calyx = np.zeros(u.shape, np.uint8)
    cv2.fillPoly(calyx, [np.round(np.array(star) * 4).astype(np.int32)], 255, cv2.LINE_AA, 2)
    c = (calyx.astype(np.float32) / 255 * mask)[..., None]
    rgb = rgb * (1 - c) + np.array([40, 110, 55], np.float32) * c
    return np.clip(rgb, 0, 255).astype(np.float32), alpha


def _shadow_patch(
    f: dict, alpha: np.ndarray, light: np.ndarray, strength: float = 0.5
) -> tuple[int, int, np.ndarray]:
    """A soft contact shadow a fruit casts on what lies behind it: (dx, dy, strength)."""
    sigma = max(1.0, f["r"] * 0.12)
    pad = int(np.ceil(3 * sigma + f["r"] * 0.1)) + 1
    a = cv2.copyMakeBorder(alpha, pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0)
    shift = np.array(
        [[1, 0, -light[0] * f["r"] * 0.1], [0, 1, -light[1] * f["r"] * 0.1]], np.float32
    )
    a = cv2.warpAffine(a, shift, (a.shape[1], a.shape[0]))
    return -pad, -pad, cv2.GaussianBlur(a, (0, 0), sigma) * strength


def _composite(img: np.ndarray, x0: int, y0: int, keep: np.ndarray, add=None) -> None:
    """img = img * keep + add over the patch at (x0, y0), clipped to the image, in place."""
    h, w = img.shape[:2]
    ph, pw = keep.shape[:2]
    ax0, ay0, ax1, ay1 = max(x0, 0), max(y0, 0), min(x0 + pw, w), min(y0 + ph, h)
    if ax1 <= ax0 or ay1 <= ay0:
        return
    dst = img[ay0:ay1, ax0:ax1]
    np.multiply(dst, keep[ay0 - y0 : ay1 - y0, ax0 - x0 : ax1 - x0], out=dst)
    if add is not None:
        np.add(dst, add[ay0 - y0 : ay1 - y0, ax0 - x0 : ax1 - x0], out=dst)


def _layer(rgb: np.ndarray, alpha: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(keep, add) of an alpha-blended patch: img * (1 - alpha) + rgb * alpha."""
    a = alpha[..., None]
    return 1 - a, rgb * a


class Renderer:
    """Renders any state of one scene; everything that does not change is built once."""

    def __init__(self, scene: dict, geometry: SceneGeometry | None = None):
        self.scene = scene
        self.geometry = geometry or SceneGeometry(scene)
        w, h = scene["width"], scene["height"]
        self.background = _background(scene)
        light = np.array(scene["light"], np.float64)
        light /= np.linalg.norm(light)
        look = None
        if scene.get("style", "classic") != "classic":
            look = {
                k: scene[k]
                for k in ("saturation", "hue", "ambient", "specular", "texture", "matte")
            }
            look["rng"] = np.random.default_rng(scene["background"]["seed"] + 1)
        self.fruit_patches = [
            _fruit_patch(f, g, light, look)
            for f, g in zip(scene["fruits"], self.geometry.fruit, strict=True)
        ]
        self.fruit_layers = [_layer(rgb, alpha) for rgb, alpha in self.fruit_patches]
        self.shadows = []
        for f, (_, alpha) in zip(scene["fruits"], self.fruit_patches, strict=True):
            dx, dy, shade = _shadow_patch(f, alpha, light, scene.get("shadow", 0.5))
            self.shadows.append((dx, dy, 1 - shade[..., None]))
        self.leaf_patches = []
        for leaf, (x0, y0, m) in zip(scene["leaves"], self.geometry.leaf, strict=True):
            hh, ww = m.shape
            grad = np.linspace(0.75, 1.15, ww, dtype=np.float32)[None, :, None]
            col = np.array(leaf["rgb"], np.float32)[::-1] * grad * np.ones((hh, 1, 1), np.float32)
            poly = (np.array(leaf["poly"]) - [x0, y0]) * 4
            mid = np.round(np.stack([poly[0], poly[len(poly) // 2 - 1]])).astype(np.int32)
            if not leaf.get("stem"):  # a leaf's midrib
                cv2.line(col, tuple(mid[0]), tuple(mid[1]), (90, 170, 120), 1, cv2.LINE_AA, 2)
            self.leaf_patches.append((x0, y0, *_layer(col, m.astype(np.float32) / 255)))
        gx, gy = scene["gradient"]
        corners = scene["exposure"] * (
            1 + np.array([[-gx - gy, gx - gy], [-gx + gy, gx + gy]], np.float32) / 2
        )
        cast = np.array(scene["cast"], np.float32)[::-1]
        gain = cv2.resize(corners, (w, h), interpolation=cv2.INTER_LINEAR)
        self.gain = cv2.merge([gain * c for c in cast])
        noise = np.zeros((h // 2 + 1, w // 2 + 1, 3), np.float32)
        cv2.setRNGSeed(scene["background"]["seed"])
        # OpenCV takes scalars for the mean and deviation; its stubs ask for arrays.
        cv2.randn(noise, 0, scene["noise"])  # type: ignore[call-overload]
        self.noise = cv2.resize(noise, (w, h), interpolation=cv2.INTER_NEAREST)

    def _pedicel_line(self, f: dict) -> tuple[np.ndarray, int]:
        top = (f["cx"], f["cy"] - f["r"] * f["aspect"] * 0.7)
        thick = max(1, round(self.scene["stem_width"] * 0.6))
        return np.round(np.array([f["pedicel"], top]) * 4).astype(np.int32), thick

    def _before_blur(self, present: set[str], rect: tuple[int, int, int, int] | None = None):
        """Background, pedicels, fruit, leaves and illumination, before blur and noise: the
        whole image, or only the rectangle (x0, y0, x1, y1)."""
        s = self.scene
        img = self.background.copy()
        col = np.array(s["stem_rgb"], np.float32)[::-1].tolist()
        fruits = s["fruits"]
        for f in fruits:
            if f["id"] in present:
                p, thick = self._pedicel_line(f)
                cv2.line(img, tuple(p[0]), tuple(p[1]), col, thick, cv2.LINE_AA, 2)
        ox, oy = 0, 0
        gain = self.gain
        if rect is not None:
            ox, oy, x1, y1 = rect
            img = img[oy:y1, ox:x1].copy()
            gain = gain[oy:y1, ox:x1]
        for i in self.geometry.order:
            if fruits[i]["id"] in present:
                x0, y0 = self.geometry.fruit[i][:2]
                dx, dy, keep = self.shadows[i]
                _composite(img, x0 + dx - ox, y0 + dy - oy, keep)
                _composite(img, x0 - ox, y0 - oy, *self.fruit_layers[i])
        for x0, y0, keep, add in self.leaf_patches:
            _composite(img, x0 - ox, y0 - oy, keep, add)
        img *= gain
        return img

    def render(self, present: set[str]) -> np.ndarray:
        """BGR uint8 image of the truss with only the ``present`` fruit."""
        img = self._before_blur(present)
        if self.scene["blur"] > 0.3:
            img = cv2.GaussianBlur(img, (0, 0), self.scene["blur"])
        img += self.noise
        return np.clip(img, 0, 255).astype(np.uint8)

    def render_after(self, previous: np.ndarray, present: set[str], removed: str) -> np.ndarray:
        """``render(present)``, given ``previous`` = the render with ``removed`` also present:
        only the pixels that removing it can change are computed again."""
        s = self.scene
        i = next(k for k, f in enumerate(s["fruits"]) if f["id"] == removed)
        x0, y0 = self.geometry.fruit[i][:2]
        dx, dy, keep = self.shadows[i]
        p, thick = self._pedicel_line(s["fruits"][i])
        xs = [
            x0 + dx,
            x0 + dx + keep.shape[1],
            *(p[:, 0] // 4 - thick - 2),
            *(p[:, 0] // 4 + thick + 3),
        ]
        ys = [
            y0 + dy,
            y0 + dy + keep.shape[0],
            *(p[:, 1] // 4 - thick - 2),
            *(p[:, 1] // 4 + thick + 3),
        ]
        h, w = previous.shape[:2]
        # The blur spreads a change over its kernel radius, and needs as much again around it.
        radius = (round(s["blur"] * 8 + 1) | 1) // 2 + 1 if s["blur"] > 0.3 else 0

        def grow(k: int) -> tuple[int, int, int, int]:
            return (
                max(0, int(min(xs)) - k),
                max(0, int(min(ys)) - k),
                min(w, int(max(xs)) + k),
                min(h, int(max(ys)) + k),
            )

        out_rect, in_rect = grow(radius), grow(2 * radius)
        region = self._before_blur(present, in_rect)
        if s["blur"] > 0.3:
            region = cv2.GaussianBlur(region, (0, 0), s["blur"])
        ax0, ay0, ax1, ay1 = out_rect
        bx0, by0 = ax0 - in_rect[0], ay0 - in_rect[1]
        inner = region[by0 : by0 + ay1 - ay0, bx0 : bx0 + ax1 - ax0] + self.noise[ay0:ay1, ax0:ax1]
        out = previous.copy()
        out[ay0:ay1, ax0:ax1] = np.clip(inner, 0, 255).astype(np.uint8)
        return out


# ---------------------------------------------------------------------------------------------
# Clusters and states


def iter_states(scene: dict, geometry: SceneGeometry):
    """The states of a cluster, first to last: each harvests the previous state's first pick."""
    present = {f["id"] for f in scene["fruits"]}
    while True:
        pr = priorities(scene, present, geometry)
        if not pr:
            return
        order = sorted(pr, key=lambda k: (-pr[k]["score"], pr[k]["depth"], k))
        yield {"present": sorted(present), "order": order, "priorities": pr}
        present = present - {order[0]}


def state_is_crisp(st: dict, style: str = "classic") -> bool:
    """Every label is far from the rule's thresholds, and every fruit can be seen.

    Classic: every fruit shows 35 %. Other styles: a blocked fruit may show as a sliver
    (its cover is far above the blocking threshold, so its label is not in doubt), a free
    one at least 20 %; every visible box is at least ``MIN_BOX_PX`` a side."""
    pr = st["priorities"]
    for m in pr.values():
        if m["box"] is None:
            return False
        if style == "classic":
            if m["visible"] < MIN_VISIBLE:
                return False
        else:
            bw, bh = m["box"][2] - m["box"][0], m["box"][3] - m["box"][1]
            least = MIN_SLIVER if m["blocked"] else 0.2
            if m["visible"] < least or min(bw, bh) < MIN_BOX_PX:
                return False
        if CRISP_BAND[0] < m["cover"] < CRISP_BAND[1]:
            return False
    scores = sorted((m["score"] for m in pr.values()), reverse=True)
    return len(scores) < 2 or scores[0] - scores[1] >= MIN_TOP_GAP


def _crisp_states(scene: dict, geometry: SceneGeometry, params: SynthParams) -> list | None:
    """All states, or None as soon as one is not crisp (the scene is then re-drawn)."""
    states: list[dict] = []
    for st in iter_states(scene, geometry):
        if not states and len(st["priorities"]) < params.mature[0]:
            return None
        if not state_is_crisp(st, params.style):
            return None
        states.append(st)
    return states or None


def make_cluster(
    seed: int, index: int, params: SynthParams
) -> tuple[dict, list[dict], int, SceneGeometry]:
    """(scene, states, attempts, geometry): the first sampled scene passing the checks."""
    for attempt in range(params.max_attempts):
        rng = np.random.default_rng([seed, index, attempt])
        scene = sample_scene(rng, params)
        geometry = SceneGeometry(scene)
        states = _crisp_states(scene, geometry, params)
        if states is not None:
            return scene, states, attempt + 1, geometry
    return scene, list(iter_states(scene, geometry)), params.max_attempts, geometry


def _noisy_annotations(states, params: SynthParams, rng) -> list[dict]:
    out = []
    for k, st in enumerate(states):
        order = list(st["order"])
        if len(order) > 1 and rng.random() < params.label_noise:
            j = int(rng.integers(len(order) - 1))
            order[j], order[j + 1] = order[j + 1], order[j]
        fruits = []
        for fid in sorted(st["priorities"]):
            box = np.array(st["priorities"][fid]["box"], dtype=np.float64)
            if params.box_noise > 0:
                wh = np.tile(box[2:] - box[:2], 2)
                box = box + rng.uniform(-params.box_noise, params.box_noise, 4) * wh
            fruits.append(
                {
                    "id": fid,
                    "box": [round(float(v), 1) for v in box],
                    "rank": order.index(fid) + 1,
                    "blocked": bool(st["priorities"][fid]["blocked"]),  # exact, by the rule
                }
            )
        out.append(
            {
                "state": k,
                "image": f"state_{k:02d}.jpg",
                "fruits": fruits,
                "harvested": st["order"][0],
            }
        )
    return out


def write_cluster(out: Path, seed: int, index: int, params: SynthParams) -> dict:
    scene, states, attempts, geometry = make_cluster(seed, index, params)
    rng = np.random.default_rng([seed, index, 99991])
    return {**write_states(out / f"c{index:05d}", scene, states, geometry, params, rng),
            "attempts": attempts}  # fmt: skip


def write_states(
    folder: Path, scene: dict, states: list[dict], geometry: SceneGeometry, params, rng
) -> dict:
    """Renders ``states`` of ``scene`` into ``folder`` (JPEGs and ``annotations.json``)."""
    cid = folder.name
    folder.mkdir(parents=True, exist_ok=True)
    renderer = Renderer(scene, geometry)
    ann_states = _noisy_annotations(states, params, rng)
    img = None
    for k, (st, ann) in enumerate(zip(states, ann_states, strict=True)):
        present = set(st["present"])
        if img is None:
            img = renderer.render(present)
        else:  # only the region the last harvest changed is rendered again
            img = renderer.render_after(img, present, states[k - 1]["order"][0])
        ok, buf = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, scene["jpeg_quality"]])
        if not ok:
            raise RuntimeError(f"JPEG encoding failed for {cid}")
        (folder / ann["image"]).write_bytes(buf.tobytes())
        ann["width"], ann["height"] = scene["width"], scene["height"]
    doc = {"cluster_id": cid, "states": ann_states, "scene": scene}
    (folder / "annotations.json").write_text(json.dumps(doc, separators=(",", ":")))
    pairs = [m["blocked"] for st in states for m in st["priorities"].values()]
    return {
        "id": cid,
        "states": len(states),
        "fruit_states": len(pairs),
        "blocked": sum(pairs),
    }


def dataset_rule(root: Path) -> int | None:
    """The picking rule that labelled the generator's dataset under ``root`` (a manifest of
    export.synth or export.hardcases without a ``rule`` is rule 1's); None when there is no
    dataset, or an imported one, whose order is its annotators'."""
    doc_path = Path(root) / "dataset.json"
    if not doc_path.is_file():
        return None
    generator = json.loads(doc_path.read_text()).get("generator") or {}
    if generator.get("name") not in ("export.synth", "export.hardcases"):
        return None
    return int(generator.get("rule", 1))


def current_rule(root: Path) -> bool:
    """Whether the dataset under ``root`` exists and is labelled by this ``RULE_VERSION``."""
    return dataset_rule(root) == RULE_VERSION


def _write_one(args) -> dict:
    return write_cluster(*args)


def generate(out: Path, clusters: int, seed: int, params: SynthParams, workers: int = 0) -> dict:
    """Writes ``clusters`` clusters and ``dataset.json`` under ``out``; returns the summary."""
    out.mkdir(parents=True, exist_ok=True)
    jobs = [(out, seed, i, params) for i in range(clusters)]
    workers = workers or os.cpu_count() or 1
    if workers > 1 and clusters > 1:
        with Pool(workers) as pool:
            results = pool.map(_write_one, jobs, chunksize=8)
    else:
        results = [_write_one(j) for j in jobs]
    doc = {
        "format": FORMAT_NAME,
        "format_version": FORMAT_VERSION,
        "source": "synthetic",
        "generator": {
            "name": "export.synth",
            "rule": RULE_VERSION,
            "seed": seed,
            "clusters": clusters,
            "params": asdict(params),
        },
        "clusters": [r["id"] for r in results],
    }
    (out / "dataset.json").write_text(json.dumps(doc, indent=1))
    return {
        "clusters": clusters,
        "states": sum(r["states"] for r in results),
        "mean_attempts": float(np.mean([r["attempts"] for r in results])),
        "not_crisp": sum(r["attempts"] >= params.max_attempts for r in results),
        # Fraction of (mature fruit, state) pairs in which the fruit is blocked.
        "blocked_fraction": round(
            sum(r["blocked"] for r in results) / max(1, sum(r["fruit_states"] for r in results)), 4
        ),
    }


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--clusters", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=0, help="processes (0: one per core)")
    ap.add_argument("--label-noise", type=float, default=0.0)
    ap.add_argument("--box-noise", type=float, default=0.0)
    ap.add_argument(
        "--size",
        type=int,
        nargs=2,
        default=SynthParams.size,
        metavar=("MIN", "MAX"),
        help="image side range in pixels",
    )
    ap.add_argument(
        "--style",
        choices=STYLES,
        default=SynthParams.style,
        help="greenhouse (default): close-ups with hard occlusions and real colour stages; "
        "classic: the first generator's look; heldout: a style training never uses",
    )
    ap.add_argument(
        "--shifted",
        action="store_true",
        help="appearance outside the training ranges (dim light, colour cast, dark "
        "background, smaller fruit), for robustness tests",
    )
    args = ap.parse_args(argv)
    params = SynthParams(
        style=args.style,
        label_noise=args.label_noise,
        box_noise=args.box_noise,
        size=tuple(args.size),
    )
    if args.shifted:  # its style too: the same distribution as the experiments' shifted set
        params = replace(params, **SHIFTED)
    t0 = time.perf_counter()
    summary = generate(args.out, args.clusters, args.seed, params, args.workers)
    dt = time.perf_counter() - t0
    summary["seconds"] = round(dt, 2)
    summary["clusters_per_s"] = round(args.clusters / dt, 1)
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
