"""Hard cases: synthetic states built to hold the picks a real greenhouse photo got wrong.

    python -m export.hardcases --out data/hard --per-family 60 --seed 7

Each family is a scene placed by hand (with random sizes, colours, lighting and background
drawn as the "greenhouse" style draws them), labelled by the same picking rule as every
other state (``export.synth.priorities``) and kept only when the hard configuration holds:

- ``sliver``: a ripe fruit, redder than the two fruit in front of it, visible only as a
  sliver below and between them; its crop is mostly their red.
- ``stems``: a turning fruit behind crossing stems and partly behind the fruit below it,
  beside an exposed red fruit.
- ``big_blocked``: a large fruit behind a smaller one, beside a small free fruit.
- ``edge``: a free fruit cut by the image edge beside fruit blocked inside the frame.

Each family is a dataset folder of its own (``OUT/<family>``), one state per cluster (the
hard configuration; later states are ordinary).
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from dataclasses import asdict
from pathlib import Path

import numpy as np

from export.synth import (
    FORMAT_NAME,
    FORMAT_VERSION,
    RULE_VERSION,
    SceneGeometry,
    SynthParams,
    band_polygon,
    iter_states,
    name_and_hang,
    sample_close_up,
    state_is_crisp,
    stem_points,
    write_states,
)

FAMILIES = ("sliver", "stems", "big_blocked", "edge")


def _fruit(cx, cy, r, depth, ripeness, kind="m", rng=None) -> dict:
    return {
        "kind": kind,
        "cx": round(float(cx), 2),
        "cy": round(float(cy), 2),
        "r": round(float(r), 2),
        "aspect": round(float(rng.uniform(0.88, 1.0)), 3),
        "angle": round(float(rng.uniform(-0.3, 0.3)), 3),
        "depth": round(float(depth), 4),
        "ripeness": round(float(ripeness), 4),
        "calyx": round(float(rng.uniform(-0.5, 0.5)), 3),
        "shade": round(float(rng.uniform(0.9, 1.05)), 3),
        "ribs": 0,
        "rib_depth": 0.0,
        "rib_phase": 0.0,
        "tint": 0.0,
    }


def _sliver(rng, w, h, r) -> tuple[list[dict], list[dict]]:
    cx, cy = w * rng.uniform(0.4, 0.6), h * rng.uniform(0.35, 0.5)
    gap = r * rng.uniform(0.85, 1.0)
    front = [
        _fruit(
            x,
            cy,
            r * rng.uniform(0.95, 1.1),
            rng.uniform(0.0, 0.2),
            rng.uniform(0.66, 0.8),
            rng=rng,
        )
        for x in (cx - gap, cx + gap)
    ]
    hidden = _fruit(
        cx + rng.uniform(-0.2, 0.2) * r,
        cy + r * rng.uniform(0.45, 0.85),
        r * rng.uniform(0.95, 1.15),
        rng.uniform(0.6, 0.95),
        rng.uniform(0.93, 1.0),  # the reddest fruit of the cluster
        rng=rng,
    )
    return [*front, hidden], []


def _stems(rng, w, h, r) -> tuple[list[dict], list[dict]]:
    cx, cy = w * rng.uniform(0.35, 0.5), h * rng.uniform(0.35, 0.5)
    turning = _fruit(cx, cy, r, rng.uniform(0.6, 0.9), rng.uniform(0.63, 0.7), rng=rng)
    below = _fruit(
        cx + rng.uniform(-0.3, 0.3) * r,
        cy + r * rng.uniform(1.0, 1.35),
        r * rng.uniform(0.95, 1.1),
        rng.uniform(0.0, 0.3),
        rng.uniform(0.7, 0.85),
        rng=rng,
    )
    red = _fruit(  # beside, higher or lower: the height tells nothing
        cx + r * rng.uniform(2.2, 2.8) * rng.choice([-1, 1]),
        cy + rng.uniform(-1.2, 1.4) * r,
        r * rng.uniform(0.9, 1.05),
        rng.uniform(0.2, 0.6),
        rng.uniform(0.92, 1.0),
        rng=rng,
    )
    stems = []
    for _ in range(int(rng.integers(1, 3))):
        a = rng.uniform(0.3, 1.3) * rng.choice([-1, 1]) + np.pi / 2
        ss = np.linspace(-1.4, 1.4, 12)[:, None] * r
        pts = np.hstack([cx + ss * np.cos(a), cy + ss * np.sin(a)])
        pts += rng.uniform(-0.3, 0.3, 2) * r
        rgb = rng.uniform([70, 110, 40], [125, 155, 75])
        stems.append(
            {
                "poly": band_polygon(pts, max(2.0, r * rng.uniform(0.1, 0.18))),
                "rgb": [round(float(v), 1) for v in rgb],
                "stem": True,
            }
        )
    return [turning, below, red], stems


def _big_blocked(rng, w, h, r) -> tuple[list[dict], list[dict]]:
    cx, cy = w * rng.uniform(0.35, 0.5), h * rng.uniform(0.4, 0.55)
    big = _fruit(cx, cy, r * 1.4, rng.uniform(0.5, 0.8), rng.uniform(0.85, 1.0), rng=rng)
    a = rng.uniform(0, 2 * np.pi)
    d = r * rng.uniform(0.8, 1.3)
    front = _fruit(
        cx + np.cos(a) * d,
        cy + np.sin(a) * d,
        r * rng.uniform(0.8, 1.0),
        rng.uniform(0.0, 0.3),
        rng.uniform(0.66, 0.8),
        rng=rng,
    )
    small = _fruit(
        cx + r * rng.choice([-1, 1]) * rng.uniform(2.8, 3.4),
        cy + rng.uniform(-0.5, 0.5) * r,
        r * rng.uniform(0.6, 0.75),
        rng.uniform(0.3, 0.9),
        rng.uniform(0.66, 0.85),
        rng=rng,
    )
    return [big, front, small], []


def _edge(rng, w, h, r) -> tuple[list[dict], list[dict]]:
    side = int(rng.integers(4))
    out = rng.uniform(0.3, 0.55) * 2 * r  # how much of the fruit's width is outside
    x = [r - out, w - r + out, w * rng.uniform(0.3, 0.7), w * rng.uniform(0.3, 0.7)][side]
    y = [h * rng.uniform(0.3, 0.7), h * rng.uniform(0.3, 0.7), r - out, h - r + out][side]
    cut = _fruit(x, y, r, rng.uniform(0.2, 0.6), rng.uniform(0.66, 0.9), rng=rng)
    cx, cy = w / 2, h / 2
    back = _fruit(cx, cy, r * 1.05, rng.uniform(0.6, 0.9), rng.uniform(0.9, 1.0), rng=rng)
    a = rng.uniform(0, 2 * np.pi)
    front = _fruit(
        cx + np.cos(a) * r * 0.9,
        cy + np.sin(a) * r * 0.9,
        r,
        rng.uniform(0.0, 0.3),
        rng.uniform(0.66, 0.9),
        rng=rng,
    )
    return [cut, back, front], []


BUILDERS: dict[str, Callable] = {
    "sliver": _sliver,
    "stems": _stems,
    "big_blocked": _big_blocked,
    "edge": _edge,
}


def _holds(family: str, first: dict) -> bool:
    """Whether the first state holds the family's hard configuration."""
    pr = first["priorities"]
    blocked = [k for k, m in pr.items() if m["blocked"]]
    free = [k for k, m in pr.items() if not m["blocked"]]
    if not blocked or not free:
        return False
    if family == "sliver":
        return any(pr[k]["visible"] < 0.3 for k in blocked)
    if family == "edge":
        return any(pr[k]["visible"] < 0.75 for k in free)
    return True


def make_case(family: str, seed: int, index: int, max_attempts: int = 200):
    """(scene, first state, geometry) of one hard case."""
    params = SynthParams(mature=(3, 3), immature=(0, 0))
    for attempt in range(max_attempts):
        rng = np.random.default_rng([seed, FAMILIES.index(family), index, attempt])
        scene = sample_close_up(rng, params)  # lighting, background, camera
        w, h = scene["width"], scene["height"]
        r = min(w, h) * rng.uniform(0.1, 0.14)
        fruits, stems = BUILDERS[family](rng, w, h, r)
        for _ in range(int(rng.integers(0, 3))):  # green fruit around the cluster
            a = rng.uniform(0, 2 * np.pi)
            green = _fruit(
                w / 2 + np.cos(a) * r * 3.2,
                h / 2 + np.sin(a) * r * 3.2,
                r * 0.75,
                rng.uniform(0, 1),
                rng.uniform(0.0, 0.4),
                kind="g",
                rng=rng,
            )
            fruits.append(green)
        stem = stem_points(rng, w, h, w / 2, h * 0.3, r * 2)
        name_and_hang(fruits, stem)
        scene.update(
            stem=stem, fruits=fruits, leaves=[*stems, *scene["leaves"][:1]], hard_case=family
        )
        geometry = SceneGeometry(scene)
        first = next(iter_states(scene, geometry), None)
        if first is None or len(first["priorities"]) < 2:
            continue
        if state_is_crisp(first, "greenhouse") and _holds(family, first):
            return scene, first, geometry
    raise RuntimeError(f"no {family} case in {max_attempts} attempts (seed {seed}, {index})")


def generate(out: Path, per_family: int, seed: int, families=FAMILIES) -> dict:
    """Writes one dataset folder per family under ``out``; returns states per family."""
    params = SynthParams()
    summary = {}
    for family in families:
        root = out / family
        root.mkdir(parents=True, exist_ok=True)
        ids = []
        for i in range(per_family):
            scene, first, geometry = make_case(family, seed, i)
            cid = f"{family}{i:04d}"
            write_states(root / cid, scene, [first], geometry, params, np.random.default_rng(i))
            ids.append(cid)
        doc = {
            "format": FORMAT_NAME,
            "format_version": FORMAT_VERSION,
            "source": "synthetic",
            "generator": {
                "name": "export.hardcases",
                "rule": RULE_VERSION,
                "family": family,
                "seed": seed,
                "clusters": per_family,
                "params": asdict(params),
            },
            "clusters": ids,
        }
        (root / "dataset.json").write_text(json.dumps(doc, indent=1))
        summary[family] = per_family
    return summary


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--per-family", type=int, default=60)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--family", choices=FAMILIES, nargs="+", default=list(FAMILIES))
    args = ap.parse_args(argv)
    print(json.dumps(generate(args.out, args.per_family, args.seed, args.family)))


if __name__ == "__main__":
    main()
