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
from dataclasses import asdict, dataclass
from multiprocessing import Pool
from pathlib import Path

import cv2
import numpy as np

log = logging.getLogger(__name__)

FORMAT_NAME = "glseqnet-dataset"
FORMAT_VERSION = 1

MATURE_RIPENESS = (0.62, 1.0)  # ripeness range of fruit the robot may pick
IMMATURE_RIPENESS = (0.0, 0.42)  # green and breaker fruit, never picked
BLOCK_COVER = 0.12  # a fruit covered this much by fruit in front of it is blocked
CRISP_BAND = (0.04, 0.25)  # generated scenes keep every fruit cover outside this band
MIN_VISIBLE = 0.35  # every mature fruit shows at least this much of itself
MIN_TOP_GAP = 0.10  # generated scenes keep the first two priorities this far apart
W_FREE, W_RIPE, W_VISIBLE = 2.0, 1.0, 1.0  # weights of the priority score


@dataclass(frozen=True)
class SynthParams:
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
    backgrounds: tuple[str, ...] = ("film", "pipes", "soil", "foliage")


# A test distribution outside every training range: dim light with a strong colour cast,
# a dark background never seen in training, and smaller fruit.
SHIFTED = {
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


def ripeness_rgb(t: float) -> np.ndarray:
    """Skin colour (RGB, 0..255) along the continuum green -> breaker -> turning -> red."""
    return np.array([np.interp(t, _RIPENESS_KEYS, _RIPENESS_RGB[:, c]) for c in range(3)])


# ---------------------------------------------------------------------------------------------
# Scene sampling


def _u(rng, lo, hi) -> float:
    return float(rng.uniform(lo, hi))


def _stem_points(rng, w: int, h: int, cx: float, cy: float, spread: float) -> list[list[float]]:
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


def _pair_ok(x: float, y: float, r: float, f: dict) -> bool:
    """Two fruit either barely touch or clearly overlap, and neither hides most of the other."""
    d = float(np.hypot(x - f["cx"], y - f["cy"]))
    if d < 0.45 * (r + f["r"]):
        return False
    lens = _lens_area(d, r, f["r"])
    lo, hi = CRISP_BAND[0] - 0.02, CRISP_BAND[1] + 0.04
    return all(not lo < lens / (np.pi * rr * rr) < hi for rr in (r, f["r"]))


def sample_scene(rng: np.random.Generator, params: SynthParams) -> dict:
    """One random cluster scene (not yet checked for crispness)."""
    w = int(rng.integers(params.size[0], params.size[1] + 1))
    h = int(np.clip(w * _u(rng, 0.75, 1.33), params.size[0], params.size[1]))
    n_m = int(rng.integers(params.mature[0], params.mature[1] + 1))
    n_g = int(rng.integers(params.immature[0], params.immature[1] + 1))
    n = n_m + n_g
    side = min(w, h)
    r0 = side * _u(rng, 0.30, 0.38) / np.sqrt(n + 1.5)
    cx, cy = w * _u(rng, 0.42, 0.58), h * _u(rng, 0.45, 0.6)
    spread = r0 * np.sqrt(n) * 0.95
    stem = _stem_points(rng, w, h, cx, cy - spread * 0.6, spread)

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
        for _ in range(40):
            fx = cx + rng.normal(0, spread * 0.55)
            fy = cy + rng.normal(0, spread * 0.45)
            if kind == "m" and not (r * 1.1 < fx < w - r * 1.1 and r * 1.1 < fy < h - r * 1.1):
                continue
            if all(_pair_ok(fx, fy, r, f) for f in fruits):
                break
        else:
            continue  # no room for this fruit: the cluster is smaller
        ripeness = next(strata) if kind == "m" else _u(rng, *IMMATURE_RIPENESS)
        fruits.append(
            {
                "kind": kind,
                "cx": round(float(fx), 2),
                "cy": round(float(fy), 2),
                "r": round(float(r), 2),
                "aspect": round(_u(rng, 0.88, 1.0), 3),  # vertical / horizontal radius
                "angle": round(_u(rng, -0.4, 0.4), 3),  # radians
                "depth": round(depth, 4),  # 0 nearest the camera, 1 farthest
                "ripeness": round(float(ripeness), 4),
                "calyx": round(_u(rng, -0.5, 0.5), 3),  # calyx offset from the top, radians
                "shade": round(_u(rng, 0.85, 1.1), 3),
            }
        )
    mature_i = [i for i, f in enumerate(fruits) if f["kind"] == "m"]
    green_i = [i for i, f in enumerate(fruits) if f["kind"] == "g"]
    for k, i in enumerate(mature_i):
        fruits[i]["id"] = f"f{k}"
    for k, i in enumerate(green_i):
        fruits[i]["id"] = f"g{k}"
    for f in fruits:
        top = np.array([f["cx"], f["cy"] - f["r"] * f["aspect"] * 0.8])
        pts = np.array(stem)
        j = int(np.argmin(np.hypot(*(pts - top).T)))
        f["pedicel"] = [round(float(v), 1) for v in pts[j]]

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

    bg_kind = str(rng.choice(list(params.backgrounds)))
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


# ---------------------------------------------------------------------------------------------
# Geometry: masks in each fruit's bounding box, an id map per state


def _fruit_geometry(f: dict) -> tuple[int, int, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(x0, y0, u, v, d2, coverage) on the fruit's pixel box; d2 < 1 inside the ellipse."""
    rx, ry = f["r"], f["r"] * f["aspect"]
    ext = max(rx, ry) + 2
    x0, y0 = int(np.floor(f["cx"] - ext)), int(np.floor(f["cy"] - ext))
    x1, y1 = int(np.ceil(f["cx"] + ext)), int(np.ceil(f["cy"] + ext))
    yy, xx = np.mgrid[y0:y1, x0:x1].astype(np.float32)
    dx, dy = xx + 0.5 - f["cx"], yy + 0.5 - f["cy"]
    c, s = np.cos(f["angle"]), np.sin(f["angle"])
    u = (c * dx + s * dy) / rx
    v = (-s * dx + c * dy) / ry
    d2 = u * u + v * v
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
        ripe = (f["ripeness"] - MATURE_RIPENESS[0]) / (MATURE_RIPENESS[1] - MATURE_RIPENESS[0])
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


def _fruit_patch(f: dict, geom: tuple, light: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Shaded ellipsoid with highlight and calyx: BGR float32 and alpha."""
    x0, y0, u, v, d2, alpha, mask = geom
    nz = np.sqrt(np.clip(1 - d2, 0, 1))
    diffuse = np.clip(u * light[0] + v * light[1] + nz * light[2], 0, 1)
    half = light + np.array([0, 0, 1.0])
    half /= np.linalg.norm(half)
    spec = np.clip(u * half[0] + v * half[1] + nz * half[2], 0, 1) ** 36
    base = ripeness_rgb(f["ripeness"])[::-1].astype(np.float32) * f["shade"]
    rim = 0.55 + 0.45 * np.sqrt(nz)
    rgb = base * ((0.3 + 0.8 * diffuse) * rim)[..., None] + (spec * 170)[..., None]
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


def _shadow_patch(f: dict, alpha: np.ndarray, light: np.ndarray) -> tuple[int, int, np.ndarray]:
    """A soft contact shadow a fruit casts on what lies behind it: (dx, dy, strength)."""
    sigma = max(1.0, f["r"] * 0.12)
    pad = int(np.ceil(3 * sigma + f["r"] * 0.1)) + 1
    a = cv2.copyMakeBorder(alpha, pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0)
    shift = np.float32([[1, 0, -light[0] * f["r"] * 0.1], [0, 1, -light[1] * f["r"] * 0.1]])
    a = cv2.warpAffine(a, shift, (a.shape[1], a.shape[0]))
    return -pad, -pad, cv2.GaussianBlur(a, (0, 0), sigma) * 0.5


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
        self.fruit_patches = [
            _fruit_patch(f, g, light)
            for f, g in zip(scene["fruits"], self.geometry.fruit, strict=True)
        ]
        self.fruit_layers = [_layer(rgb, alpha) for rgb, alpha in self.fruit_patches]
        self.shadows = []
        for f, (_, alpha) in zip(scene["fruits"], self.fruit_patches, strict=True):
            dx, dy, shade = _shadow_patch(f, alpha, light)
            self.shadows.append((dx, dy, 1 - shade[..., None]))
        self.leaf_patches = []
        for leaf, (x0, y0, m) in zip(scene["leaves"], self.geometry.leaf, strict=True):
            hh, ww = m.shape
            grad = np.linspace(0.75, 1.15, ww, dtype=np.float32)[None, :, None]
            col = np.array(leaf["rgb"], np.float32)[::-1] * grad * np.ones((hh, 1, 1), np.float32)
            poly = (np.array(leaf["poly"]) - [x0, y0]) * 4
            mid = np.round(np.stack([poly[0], poly[len(poly) // 2 - 1]])).astype(np.int32)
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
        cv2.randn(noise, 0, scene["noise"])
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


def _iter_states(scene: dict, geometry: SceneGeometry):
    """The states of a cluster, first to last: each harvests the previous state's first pick."""
    present = {f["id"] for f in scene["fruits"]}
    while True:
        pr = priorities(scene, present, geometry)
        if not pr:
            return
        order = sorted(pr, key=lambda k: (-pr[k]["score"], pr[k]["depth"], k))
        yield {"present": sorted(present), "order": order, "priorities": pr}
        present = present - {order[0]}


def _state_is_crisp(st: dict) -> bool:
    pr = st["priorities"]
    for m in pr.values():
        if m["box"] is None or m["visible"] < MIN_VISIBLE:
            return False
        if CRISP_BAND[0] < m["cover"] < CRISP_BAND[1]:
            return False
    scores = sorted((m["score"] for m in pr.values()), reverse=True)
    return len(scores) < 2 or scores[0] - scores[1] >= MIN_TOP_GAP


def _crisp_states(scene: dict, geometry: SceneGeometry, params: SynthParams) -> list | None:
    """All states, or None as soon as one is not crisp (the scene is then re-drawn)."""
    states = []
    for st in _iter_states(scene, geometry):
        if not states and len(st["priorities"]) < params.mature[0]:
            return None
        if not _state_is_crisp(st):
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
    return scene, list(_iter_states(scene, geometry)), params.max_attempts, geometry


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
                {"id": fid, "box": [round(float(v), 1) for v in box], "rank": order.index(fid) + 1}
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
    cid = f"c{index:05d}"
    folder = out / cid
    folder.mkdir(parents=True, exist_ok=True)
    renderer = Renderer(scene, geometry)
    ann_states = _noisy_annotations(states, params, np.random.default_rng([seed, index, 99991]))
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
        "attempts": attempts,
        "fruit_states": len(pairs),
        "blocked": sum(pairs),
    }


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
        "--shifted",
        action="store_true",
        help="appearance outside the training ranges (dim light, colour cast, dark "
        "background, smaller fruit), for robustness tests",
    )
    args = ap.parse_args(argv)
    params = SynthParams(
        label_noise=args.label_noise,
        box_noise=args.box_noise,
        size=tuple(args.size),
        **(SHIFTED if args.shifted else {}),
    )
    t0 = time.perf_counter()
    summary = generate(args.out, args.clusters, args.seed, params, args.workers)
    dt = time.perf_counter() - t0
    summary["seconds"] = round(dt, 2)
    summary["clusters_per_s"] = round(args.clusters / dt, 1)
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
