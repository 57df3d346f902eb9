"""The harvest state machine: a session's first state, and ``apply_step``, where one harvest
report moves a session to its next state.

A report names the ``step`` it acted on; ``apply_step`` takes the one at the session's step
(a retry, at an earlier step, is answered by ``service.core.picking`` from the stored answer):

- ``picked``: the fruit leaves the truss; without a new photo it is painted out of the
  working image and the rest are scored again on it, each plus the model card's prior for
  what the pick may have uncovered (``uncovered_prior``).
- ``failed``: the fruit stays and moves behind every fruit that failed fewer times; fruit
  with equal failure counts keep the model's order. At ``limits.max_failures`` failed picks
  it leaves the order (it is ``skipped``), so a fruit the robot cannot pick ends the loop.
- ``skipped``: the robot gives up on the fruit: it stays on the truss, out of the order.
  Neither a failure nor a skip changes the working image or the others' scores.
- a new photo: its fruit (by id, every one still on the truss) are scored on it, and it
  becomes the working image. A skipped fruit may be in it, and is left out.

Each answer names the fruit a pick without a new photo may have uncovered (``uncovered``):
their scores rest on the last photo's look; and those a pick of the first fruit would
(``next_touches``).

A step reads in one direction, and no module it leaves is entered again
(tests/service/test_harvest_walk.py): ``service.core.picking`` reads the session from the
store; ``apply_step`` checks the report, then does the image work of its path, each stage
one call: a new photo is decoded and its fruit scored (``service.core.ranking.rank``), then
it becomes the working image (``service.runtime.working.working_image``); a pick without
one decodes the stored working image and paints the fruit out
(``service.runtime.working.paint_out``), then the rest are scored on it
(``service.core.ranking.score``); a failure or a skip does none. Then it orders what is left
and builds the answer; nothing here writes: ``service.core.picking`` stores the result."""

from __future__ import annotations

import time
from dataclasses import replace
from typing import NamedTuple

import numpy as np

from service.core.domain import (
    Cluster,
    Fruit,
    FruitState,
    HarvestState,
    Limits,
    Photo,
    Ranking,
    Report,
    Session,
    Step,
    StepAnswer,
    Timing,
    ms_since,
    order_with_failures,
    painted_bounds,
)
from service.core.errors import BadInput, Conflict
from service.core.ranking import Scorer, rank, score
from service.runtime.imageio import check_image
from service.runtime.working import paint_out, working_image

NO_TIMING = {"decode": 0.0, "preprocess": 0.0, "inference": 0.0, "total": 0.0}


class StepResult(NamedTuple):
    state: HarvestState
    image: bytes | None  # the new working image; None keeps the stored one
    expires: float  # unix time: the session's new expiry
    answer: StepAnswer


# ----------------------------------------------------------------------------- the states


def repainted(box, picked) -> bool:
    """Whether painting the fruit in box ``picked`` out reaches into ``box``: their areas
    meet, with ``picked`` grown to what ``remove_fruit`` paints (touching edges do not)."""
    return uncovered_share(box, picked) > 0


def uncovered_share(box, picked) -> float:
    """The share of ``box``'s area that painting out the fruit in box ``picked`` reaches
    (``painted_bounds``): 0 for boxes apart, 1 for a box wholly inside."""
    p = painted_bounds(picked)
    w = min(box[2], p[2]) - max(box[0], p[0])
    h = min(box[3], p[3]) - max(box[1], p[1])
    area = (box[2] - box[0]) * (box[3] - box[1])
    return 0.0 if w <= 0 or h <= 0 or area <= 0 else float(w * h / area)


def uncovered_prior(weight: float, boxes, picked) -> np.ndarray:
    """What a pick without a new photo adds to the scores of the fruit in ``boxes`` [N, 4]
    left after it: ``weight`` (the card's ``harvest.uncovered_weight``) times each box's
    ``uncovered_share`` of the pick's. Painting a fruit out cannot show the part of the
    fruit behind it that the pick freed, so that fruit still looks hidden; the weight is
    fitted on training harvests (``export.prior``, docs/service.md)."""
    return np.array([weight * uncovered_share(b, picked) for b in boxes], np.float64)


def uncovered(state: HarvestState) -> list[str]:
    """Fruit still on the truss, best first, that painting out a fruit picked since the last
    photo reached: the pick may have uncovered part of them, which the working image cannot
    show, so their scores rest on the last photo's look (docs/service.md)."""
    painted = [state.fruits[p].box for p in state.painted]
    return [
        fid for fid in state.remaining if any(repainted(state.fruits[fid].box, b) for b in painted)
    ]


def next_touches(state: HarvestState) -> list[str]:
    """Fruit still on the truss, best first, that a pick of the first one, reported without
    a new photo, would leave ``uncovered``."""
    if not state.remaining:
        return []
    first = state.fruits[state.remaining[0]].box
    return [fid for fid in state.remaining[1:] if repainted(state.fruits[fid].box, first)]


def answer_of(state: HarvestState, expires_at: float, timing: Timing | None) -> StepAnswer:
    """The answer of ``state``, as a step stores it."""
    cb = None if state.cluster_box is None else [round(v, 2) for v in state.cluster_box]
    return StepAnswer(state.ranked(), expires_at, timing, uncovered(state), next_touches(state), cb)


def first_state(ranker: Scorer, r: Ranking, limits: Limits) -> tuple[HarvestState, bytes]:
    """A new session's state and working image, from the ranking of its first photo."""
    image, scale, origin = working_image(ranker.cfg, r, limits.image_max_side, limits.image_format)
    state = HarvestState(
        fruits={f.id: FruitState(f.box.tolist(), f.clipped, 0, r.scores[f.id]) for f in r.fruits},
        remaining=order_with_failures(r.scores, {}),
        harvested=[],
        history=[],
        scale=scale,
        origin=origin,
        size=list(r.size),
        cluster_box=None if r.cluster_box is None else r.cluster_box.tolist(),
        model=ranker.info,
        framed=r.framed,
    )
    return state, image


def check_report(s: Session, report: Report, limits: Limits) -> None:
    """Conflict or BadInput unless ``report`` can be applied to ``s`` now."""
    if report.step > s.step:
        raise Conflict(f"step {report.step} is ahead of the session, which is at step {s.step}")
    if not s.state.remaining:
        raise Conflict("nothing left to harvest")
    limit = limits.steps_per_fruit * len(s.state.fruits)
    if s.step >= limit:
        raise Conflict(f"session reached its limit of {limit} steps")
    if report.fruit_id not in s.state.remaining:
        state = s.state
        gone = report.fruit_id in state.harvested or report.fruit_id not in state.fruits
        why = "is not on the cluster" if gone else "was skipped"
        raise BadInput(f"fruit_id: {report.fruit_id!r} {why}")


def check_retry(s: Session, report: Report) -> Step:
    """The applied step a retry names; Conflict if it names another fruit or outcome."""
    entry = s.state.history[report.step]
    if (entry.fruit_id, entry.outcome) != (report.fruit_id, report.outcome):
        raise Conflict(
            f"step {report.step} was already applied to fruit {entry.fruit_id!r} ({entry.outcome})"
        )
    return entry


def apply_step(
    ranker: Scorer, limits: Limits, s: Session, report: Report, t_start: float, ttl_s: float
) -> StepResult:
    """Session ``s`` after ``report`` (at ``s.step``): the new state, working image, expiry
    (``ttl_s`` from now) and answer, stage after stage: check, the image work of the step's
    path, order, answer."""
    check_report(s, report, limits)
    old = s.state
    fruits = {k: replace(v) for k, v in old.fruits.items()}
    state = replace(old, fruits=fruits)
    fid, picked = report.fruit_id, report.outcome == "picked"
    if report.outcome == "failed":
        fruits[fid].failed += 1
    leaves = picked or report.outcome == "skipped" or fruits[fid].failed >= limits.max_failures
    remaining = [f for f in old.remaining if f != fid or not leaves]
    photo = report.photo
    if photo is not None and photo.fruits is not None:
        check_frame(old, report, remaining, photo.fruits)
    timing, image = dict(NO_TIMING), None  # a failed pick leaves the stored image as it is
    if not remaining:
        image = b""  # nothing is ranked again; a last photo is checked, not kept
        state.painted = []
        if photo is not None:
            check_image(photo.image, limits.max_image_bytes, limits.max_image_pixels)
    elif photo is not None:
        remaining, image, timing = rerank_new_image(
            ranker, limits, state, remaining, photo, t_start
        )
        state.painted = []
    elif picked:
        image, timing = paint_and_score(
            ranker, state, s.image, fid, remaining, t_start, limits.image_format
        )
        state.painted = [*old.painted, fid]
    failed = {k: fruits[k].failed for k in remaining}
    state.remaining = order_with_failures({k: fruits[k].score for k in remaining}, failed)
    if picked:
        state.harvested = [*old.harvested, fid]
    state.history = [*old.history, Step(s.step, fid, report.outcome)]
    timing["total"] = ms_since(t_start)  # stops before the answer and the session write
    expires = time.time() + ttl_s
    return StepResult(state, image, expires, answer_of(state, round(expires, 3), timing))


def paint_and_score(
    ranker: Scorer,
    state: HarvestState,
    stored: bytes,
    fid: str,
    remaining: list[str],
    t_start: float,
    fmt: str,
) -> tuple[bytes, Timing]:
    """The picked fruit painted out of the working image, and the rest scored on it, each
    plus the card's prior for what the pick uncovered: (working image, timing)."""
    t0 = time.perf_counter()
    scale, origin, fruits = state.scale, state.origin, state.fruits
    box = (np.array(fruits[fid].box) - [*origin, *origin]) * scale
    work, image = paint_out(stored, box, fmt)
    inpaint_ms = ms_since(t0)
    live = [Fruit(k, np.array(fruits[k].box)) for k in remaining]
    cb = None if state.cluster_box is None else np.array(state.cluster_box)
    scores, timing = score(ranker, work, scale, live, cb, 0.0, t_start, origin)
    prior = uncovered_prior(ranker.uncovered_weight, [f.box for f in live], fruits[fid].box)
    for f, extra in zip(live, prior, strict=True):
        fruits[f.id].score = scores[f.id] + float(extra)
    return image, {"inpaint": inpaint_ms, **timing}


def check_frame(old: HarvestState, report: Report, remaining: list[str], frame: list[Fruit]):
    """A new image's fruits name, by id, every fruit still in the order (and maybe some
    that were skipped: they are still on the truss)."""
    for i, f in enumerate(frame):
        if not f.named:
            raise BadInput(f"fruits[{i}].id: required with a new image")
        if f.id not in old.fruits or f.id in old.harvested:
            raise BadInput(f"fruits[{i}].id: {f.id!r} is not on the cluster")
        if f.id == report.fruit_id and report.outcome == "picked":
            raise BadInput(f"fruits[{i}].id: {f.id!r} was just picked")
    seen = {f.id for f in frame}
    missing = [fid for fid in remaining if fid not in seen]
    if missing:
        raise BadInput(f"fruits: missing from the new image: {', '.join(map(repr, missing))}")


def rerank_new_image(
    ranker: Scorer,
    limits: Limits,
    state: HarvestState,
    remaining: list[str],
    photo: Photo,
    t_start: float,
) -> tuple[list[str], bytes, Timing]:
    """Scores the fruit on a new photo, which becomes the working image (``state`` is
    updated in place): (fruit on it, working image, timing)."""
    fruits = state.fruits
    if photo.fruits is not None:  # every fruit left, and maybe some that were skipped
        live = [f for f in photo.fruits if f.id in remaining]
    else:
        live = [Fruit(k, np.array(fruits[k].box)) for k in remaining]
    cb = photo.cluster_box
    if cb is None and state.cluster_box is not None and not state.framed:
        cb = np.array(state.cluster_box)  # the client's box holds for its later photos
    # A framed box is not carried over: it is in the last photo's pixels, and the new one's
    # fruit boxes say where the cluster is now; it is framed anew, as POST /rank would.
    same_size = state.size if photo.fruits is None else None  # the boxes are the last photo's
    r = rank(ranker, limits, Cluster(photo.image, live, cb), t_start, same_size)
    for f in live:
        fs = fruits[f.id]
        fs.box, fs.clipped, fs.score = f.box.tolist(), f.clipped, r.scores[f.id]
    state.size = list(r.size)
    state.cluster_box = None if r.cluster_box is None else [float(v) for v in r.cluster_box]
    state.framed = r.framed
    image, state.scale, state.origin = working_image(
        ranker.cfg, r, limits.image_max_side, limits.image_format
    )
    return [f.id for f in live], image, r.timing
