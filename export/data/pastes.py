"""Clusters composed of real fruit: real skin, light and background, exact front and back.

The real clusters hold few overlapping pairs (38 in 52 clusters), and the generator's fruit
are drawn. A composite takes fruit that hang alone in the training photos (no other box
touches theirs), cuts each to the ellipse inside its box and lays several over a region of a
training photo, back to front, the way fruit of a truss overlap: which fruit is in front,
and how much of the one behind it hides, is then known exactly. A person's protocol gives
the labels (docs/annotating.md): a fruit covered in front by ``COVER`` or more of itself is
blocked, each such [front, back] pair of candidates is a ``before`` pair, and the free
candidates are ``first_in``; of two free fruit whose photos' labels give their ripeness
classes, the riper is a ``ripe_before`` pair's first (the field photos' fully ripened before
half-ripened), so that composites teach colour where they can as well. Sizes are drawn
independently of depth, so "larger is in front" earns nothing; a stem painted across a
front fruit or a blurred composite leave the labels as they are, as in the photos the
network gets wrong.

Built for ``export.realtune --paste-batch``: the fruit and backgrounds come only from the
photos a fold trains on, so no test photo's fruit is ever pasted.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from export.data.realdata import RealCluster

COVER = 0.15  # the protocol's threshold: covered this much in front, a fruit is blocked
UNSURE = (0.05, 0.22)  # a pair covered this much is near the threshold: composed again
MIN_VISIBLE = 0.35  # every pasted fruit shows at least this much of itself
MIN_SIDE = 24  # px: a fruit cut from a photo is at least this wide and tall
ROUND = (0.7, 1.4)  # width / height of a fruit's box: roughly round, not cut by a neighbour
SKIN = 0.6  # share of the ellipse in a ripe fruit's box that has a ripe fruit's hue
REGION_TRIES = 8  # background regions drawn; the one the photo's fruit cover least is kept
TRIM = 0.05  # share of a fruit's crop cut off each side before it is pasted
TRIES = 20  # attempts at a composite whose labels are all far from the threshold


@dataclass(frozen=True)
class Patch:
    """A ripe fruit cut from a photo: its box's pixels (BGR), the photo, and how ripe its
    annotator called it where the photo's labels say (a higher class is riper: the field
    photos' 1 half-ripened, 2 fully ripened), else None."""

    bgr: np.ndarray
    source: Path | None = None
    ripeness: int | None = None
    redness: float = 0.0  # how red it is (higher is redder): what ``redder_front`` orders by


def skin_share(bgr: np.ndarray) -> float:
    """The share of the ellipse inside ``bgr`` whose hue is a ripe or turning fruit's (red,
    orange, yellow, pink) and saturated: a box that a leaf or a stem mostly fills scores low."""
    h, w = bgr.shape[:2]
    inside = _ellipse((h, w), w / 2, h / 2, w / 2, h / 2) > 0.5
    hsv = cv2.cvtColor(bgr, cv2.COLOR_BGR2HSV)
    hue, sat = hsv[..., 0], hsv[..., 1]
    skin = ((hue <= 30) | (hue >= 150)) & (sat >= 70)
    return float((skin & inside).sum() / max(1, inside.sum()))


def lone_fruit(
    photo: np.ndarray,
    boxes: Mapping[str, Sequence[float]],
    source: Path | None = None,
    ripeness: Mapping[str, int] | None = None,
) -> list[Patch]:
    """The ripe fruit of ``photo`` fit to paste: ``boxes`` (id -> x1 y1 x2 y2, ids r* ripe)
    whose box no other box touches, inside the photo, roughly round, not too small, and
    mostly skin (``skin_share``); each with its class in ``ripeness`` (id -> class), if
    given."""
    h, w = photo.shape[:2]
    arr = np.array(list(boxes.values()), np.float64).reshape(-1, 4)
    out = []
    for k, fid in enumerate(boxes):
        x1, y1, x2, y2 = arr[k]
        bw, bh = x2 - x1, y2 - y1
        if min(bw, bh) < MIN_SIDE or not ROUND[0] <= bw / bh <= ROUND[1]:
            continue
        if x1 < 1 or y1 < 1 or x2 > w - 1 or y2 > h - 1:
            continue
        others = np.delete(arr, k, 0)  # export.data imports no other export code
        touch = (
            (others[:, 0] < x2) & (others[:, 2] > x1) & (others[:, 1] < y2) & (others[:, 3] > y1)
        )
        if touch.any():
            continue
        crop = np.ascontiguousarray(photo[int(y1) : int(np.ceil(y2)), int(x1) : int(np.ceil(x2))])
        if fid.startswith("r") and skin_share(crop) >= SKIN:
            out.append(Patch(crop, source, None if ripeness is None else ripeness.get(fid)))
    return out


def _ellipse(shape: tuple[int, int], cx: float, cy: float, ax: float, ay: float) -> np.ndarray:
    """A filled ellipse's mask, float32 0..1 with a one-pixel soft edge."""
    yy, xx = np.mgrid[0 : shape[0], 0 : shape[1]].astype(np.float32)
    d = np.sqrt(((xx + 0.5 - cx) / ax) ** 2 + ((yy + 0.5 - cy) / ay) ** 2)
    return np.clip((1 - d) * min(ax, ay) + 0.5, 0, 1)


@dataclass(frozen=True)
class Background:
    """A photo composites are laid over, and its fruit's boxes [M, 4] (regions avoid them)."""

    bgr: np.ndarray
    boxes: np.ndarray


def _canvas(backgrounds: list[Background], w: int, h: int, rng: np.random.Generator):
    """A ``w`` x ``h`` region of a random background photo, scaled by 0.7 to 1.4, float32:
    of ``REGION_TRIES`` regions, the one its own fruit's boxes cover least, so that few
    unlisted fruit lie under the pasted ones."""
    bg = backgrounds[int(rng.integers(len(backgrounds)))]
    ph, pw = bg.bgr.shape[:2]
    scale = rng.uniform(0.7, 1.4)
    rw, rh = min(pw, max(8, round(w / scale))), min(ph, max(8, round(h / scale)))
    best, least = (0, 0), np.inf
    for _ in range(REGION_TRIES):
        x0, y0 = int(rng.integers(0, pw - rw + 1)), int(rng.integers(0, ph - rh + 1))
        b = bg.boxes
        ix = (np.minimum(b[:, 2], x0 + rw) - np.maximum(b[:, 0], x0)).clip(0)
        iy = (np.minimum(b[:, 3], y0 + rh) - np.maximum(b[:, 1], y0)).clip(0)
        covered = float((ix * iy).sum())
        if covered < least:
            best, least = (x0, y0), covered
    x0, y0 = best
    region = bg.bgr[y0 : y0 + rh, x0 : x0 + rw]
    return cv2.resize(region, (w, h), interpolation=cv2.INTER_LINEAR).astype(np.float32)


def _labels_clear(full: list[np.ndarray], depth: list[int]):
    """(cover matrix [i, j], the share of fruit i that fruit j in front hides; each fruit's
    visible mask) of the fruit masks ``full`` at ``depth`` (0 in front), or None where a
    label would be unsure: a pair covered near the protocol's threshold, or a fruit showing
    less than ``MIN_VISIBLE``."""
    n = len(full)
    cover = np.zeros((n, n))
    visible = []
    for i in range(n):
        area = max(1, int(full[i].sum()))
        ahead = np.zeros_like(full[i])
        for j in range(n):
            if depth[j] < depth[i]:
                cover[i, j] = (full[i] & full[j]).sum() / area
                ahead |= full[j]
        visible.append(full[i] & ~ahead)
        if visible[-1].sum() < MIN_VISIBLE * area:
            return None
    if ((cover > UNSURE[0]) & (cover < UNSURE[1])).any():
        return None
    return cover, visible


@dataclass(frozen=True)
class _Hung:
    """A fruit placed on a composite: its patch, ellipse (centre, half-axes, radius), the
    depth drawn for it (smaller is nearer) and its soft mask over the canvas."""

    patch: Patch
    cx: float
    cy: float
    ax: float
    ay: float
    r: float
    draw: float
    mask: np.ndarray


def _place(chosen: list[Patch], w: int, h: int, rng: np.random.Generator, by_colour: bool = False):
    """(hung fruit, depth ranks, cover matrix, visible masks) of those of ``chosen`` hung
    with clear labels: each near an earlier one (so neighbours overlap about as often as on
    a truss), at a random depth (``by_colour``: the redder in front); a fruit whose spots all
    make a label unsure is left out."""
    base = rng.uniform(0.13, 0.24) * min(w, h)
    hung: list[_Hung] = []
    labels: tuple = ([], np.zeros((0, 0)), [])
    for p in chosen:
        r = base * rng.uniform(0.7, 1.35)
        aspect = p.bgr.shape[1] / p.bgr.shape[0]
        d = float(rng.uniform())
        if by_colour:
            d = -p.redness
        for _ in range(TRIES):
            if not hung:
                cx, cy = w / 2 + rng.uniform(-0.1, 0.1) * w, h / 2 + rng.uniform(-0.1, 0.1) * h
            else:
                near = hung[int(rng.integers(len(hung)))]
                angle, gap = rng.uniform(0, 2 * np.pi), (near.r + r) * rng.uniform(0.45, 1.2)
                cx, cy = near.cx + np.cos(angle) * gap, near.cy + np.sin(angle) * gap
            ax, ay = r * np.sqrt(aspect), r / np.sqrt(aspect)  # half-axes: the box's shape
            # the whole fruit on the canvas: its box's pixels fill exactly its ellipse
            cx, cy = float(np.clip(cx, ax, w - ax)), float(np.clip(cy, ay, h - ay))
            fruit = _Hung(p, cx, cy, ax, ay, r, d, _ellipse((h, w), cx, cy, ax, ay))
            ranks = list(np.argsort(np.argsort([f.draw for f in [*hung, fruit]])))
            got = _labels_clear([f.mask > 0.5 for f in [*hung, fruit]], ranks)
            if got is not None:
                hung.append(fruit)
                labels = (ranks, *got)
                break
    return (hung, *labels)


def compose(
    patches: list[Patch],
    backgrounds: list[Background],
    rng: np.random.Generator,
    name: str = "composite",
    stem=None,
    blur: float = 0.25,
    redder_front: float = 0.0,
) -> tuple[RealCluster, np.ndarray]:
    """A composite cluster (its labels as ``RealCluster``, its crop the whole image) and its
    BGR image. ``stem(image, box, rng)``, if given, paints a stem across a front fruit of half
    the composites that have one; a share ``blur`` of them is defocused. A share
    ``redder_front`` of them hang their fruit by colour, the redder (``Patch.redness``) in
    front, as the real photos mostly do; the rest at depths drawn apart from colour. Raises
    ValueError when ``patches`` holds fewer than two fruit."""
    if len(patches) < 2:
        raise ValueError("compose needs two or more fruit to paste")
    by_colour = bool(redder_front) and rng.random() < redder_front
    for _ in range(TRIES):
        got = _try_compose(patches, backgrounds, rng, name, stem, blur, by_colour)
        if got is not None:
            return got
    raise ValueError(f"no composite with clear labels in {TRIES} tries")


def _try_compose(patches, backgrounds, rng, name, stem, blur, by_colour=False):
    w, h = (int(v) for v in rng.integers(240, 480, 2))
    n = min(len(patches), int(rng.integers(2, 7)))
    chosen = [patches[int(k)] for k in rng.choice(len(patches), n, replace=False)]
    hung, depth, cover, visible = _place(chosen, w, h, rng, by_colour)
    if len(hung) < 2:
        return None
    image = _canvas(backgrounds, w, h, rng)
    for i in np.argsort(depth)[::-1]:  # back to front
        f = hung[i]
        x1, y1 = max(0, int(np.floor(f.cx - f.ax))), max(0, int(np.floor(f.cy - f.ay)))
        x2, y2 = min(w, int(np.ceil(f.cx + f.ax))), min(h, int(np.ceil(f.cy + f.ay)))
        patch = f.patch.bgr[:, ::-1] if rng.random() < 0.5 else f.patch.bgr
        ph, pw = patch.shape[:2]
        dx, dy = round(TRIM * pw), round(TRIM * ph)
        # the crop's own outline lies a little inside its box: trimmed, no rim of what was
        # around the fruit in its photo shows at the pasted outline
        patch = patch[dy : ph - dy, dx : pw - dx]
        tile = cv2.resize(patch, (x2 - x1, y2 - y1), interpolation=cv2.INTER_LINEAR)
        tile = tile.astype(np.float32) * rng.uniform(0.85, 1.15)
        alpha = f.mask[y1:y2, x1:x2, None]
        shadow = cv2.GaussianBlur(f.mask, (0, 0), max(1.0, 0.12 * f.r))
        shift = np.float32([[1, 0, 0.06 * f.r], [0, 1, 0.1 * f.r]])
        shadow = cv2.warpAffine(shadow, shift, (w, h))[..., None]
        image *= 1 - 0.35 * shadow
        image[y1:y2, x1:x2] = image[y1:y2, x1:x2] * (1 - alpha) + tile * alpha
    ids = tuple(f"r{i + 1}" for i in range(len(hung)))
    boxes = []
    for v in visible:
        ys, xs = np.nonzero(v)
        boxes.append([xs.min(), ys.min(), xs.max() + 1, ys.max() + 1])
    blocked = {
        ids[i]: tuple(ids[j] for j in np.nonzero(cover[i] >= COVER)[0])
        for i in range(len(hung))
        if (cover[i] >= COVER).any()
    }
    before = tuple((front_id, back) for back, fronts in blocked.items() for front_id in fronts)
    first_in = frozenset(fid for fid in ids if fid not in blocked)
    if not first_in:
        return None
    # the protocol's ripeness pairs: both free, the first of a riper class
    ripe = {fid: f.patch.ripeness for fid, f in zip(ids, hung, strict=True) if fid in first_in}
    known = [fid for fid in ids if ripe.get(fid) is not None]
    ripe_before = tuple((a, b) for a in known for b in known if ripe[a] > ripe[b])
    box_arr = np.array(boxes, np.float64)
    if stem is not None and before and rng.random() < 0.5:
        front_id = before[int(rng.integers(len(before)))][0]
        image = stem(np.clip(image, 0, 255).astype(np.uint8), box_arr[ids.index(front_id)], rng)
    if rng.random() < blur:
        image = cv2.GaussianBlur(image, (0, 0), rng.uniform(0.004, 0.012) * min(w, h))
    cluster = RealCluster(
        photo=Path(name),
        crop=(0, 0, w, h),
        ids=ids,
        boxes=box_arr,
        blocked=blocked,
        first_in=first_in,
        before=before,
        ripe_before=ripe_before,
    )
    return cluster, np.clip(image, 0, 255).astype(np.uint8)
