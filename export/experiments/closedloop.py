"""Closed-loop picking: each policy clears whole clusters alone, re-rendered after each pick."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np

from export.data.images import decode_bgr
from export.evaluate import score_encoded
from export.evaluation.baselines import BASELINES
from export.experiments.grids import CLASSIC, SEEDS
from export.synth import Renderer, make_cluster, priorities
from service.runtime.ranker import Ranker

TALLY = ("picks", "blocked", "avoidable", "clean", "first_blocked")


def closed_loop(model: Path, clusters: int, seed: int = SEEDS["test"]) -> dict:
    """Each policy picks every cluster to the end on its own; per policy the blocked-pick rate
    and the share of clusters cleared without a blocked pick."""
    ranker = Ranker.from_files(model)
    policies = {"model": None, "rule": None, **BASELINES}
    tally = {name: dict.fromkeys(TALLY, 0) for name in policies}
    for index in range(clusters):
        scene, _, _, geometry = make_cluster(seed, index, CLASSIC)
        for name, fn in policies.items():
            play_cluster(scene, geometry, name, fn, ranker, tally[name])
    out = {}
    for name, t in tally.items():
        out[name] = {
            "picks": t["picks"],
            "blocked_picks": t["blocked"],
            "blocked_pick_rate": t["blocked"] / max(1, t["picks"]),
            "avoidable_blocked_picks": t["avoidable"],
            "clusters_cleared_clean": t["clean"] / clusters,
            "first_pick_blocked": t["first_blocked"] / clusters,
        }
    return {"model": str(model), "clusters": clusters, "seed": seed, "policies": out}


def play_cluster(scene, geometry, name: str, fn, ranker: Ranker, tally: dict) -> None:
    """One policy picks one cluster until no fruit is seen; counts into ``tally``."""
    renderer = Renderer(scene, geometry)
    present = {f["id"] for f in scene["fruits"]}
    image: np.ndarray | None = None
    removed: str | None = None  # the fruit picked last, set from the second render on
    blocked_picks = step = 0
    while True:
        pr = priorities(scene, present, geometry)
        seen = sorted(fid for fid, m in pr.items() if m["box"] is not None)
        if not seen:
            break
        if image is None or removed is None:
            image = renderer.render(present)
        else:
            image = renderer.render_after(image, present, removed)
        choice = choose(name, fn, ranker, scene, image, pr, seen)
        blocked = pr[choice]["blocked"]
        blocked_picks += blocked
        # Avoidable: a fruit nothing blocked was there to be picked instead.
        tally["avoidable"] += blocked and not all(pr[k]["blocked"] for k in seen)
        if step == 0 and blocked:
            tally["first_blocked"] += 1
        tally["picks"] += 1
        present.discard(choice)
        removed, step = choice, step + 1
    tally["blocked"] += blocked_picks
    tally["clean"] += blocked_picks == 0


def choose(
    name: str, fn: Callable | None, ranker: Ranker, scene, image, pr: dict, seen: list[str]
) -> str:
    """The fruit a policy picks next: the rule's own order, the model's or a heuristic's top
    score on the JPEG the camera would send."""
    if name == "rule":
        return min(seen, key=lambda k: (-pr[k]["score"], pr[k]["depth"], k))
    boxes = np.array([pr[k]["box"] for k in seen], np.float64)
    _, buf = cv2.imencode(".jpg", image, [cv2.IMWRITE_JPEG_QUALITY, scene["jpeg_quality"]])
    if name == "model":
        scores, _ = score_encoded(ranker, buf.tobytes(), seen, boxes)
    else:
        if fn is None:
            raise ValueError(f"policy {name!r} has no scoring function")
        scores = fn(decode_bgr(buf), boxes)
    return seen[int(np.argmax(scores))]
