"""What the service reasons about, as plain types: a cluster a client sent, a ranking of its
fruit, a picking session and one harvest report. No HTTP and no storage format here: the
routes (service.http.api, service.http.requests) turn requests into these types and answers out of
them; the store (service.core.sessions) reads and writes them.

Beside the types, the few rules on them that several layers apply: a stage's milliseconds
(``ms_since``); the region a pick paints out of an image (``painted_bounds``), which the
painting (service.runtime.inpaint) and the harvest's answers (service.core.harvest) share;
the scale of an image that loses nothing the model sees (``full_view_scale``), which the
decode and the working image share."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Literal, get_args

import numpy as np

from service.core.errors import BadInput

MAX_ID_LENGTH = 64  # characters of a fruit id
# How a request's box arrays are written (service.http.requests): corners, corner and size (COCO),
# centre and size; with "n", in fractions of the image's width and height.
BoxFormat = Literal["xyxy", "xywh", "cxcywh", "xyxyn", "xywhn", "cxcywhn"]
BOX_FORMATS: tuple[str, ...] = get_args(BoxFormat)
# What a robot reports of a fruit: picked (it leaves the truss), failed (it stays, behind the
# others), skipped (it stays on the truss but leaves the order: the robot gives up on it).
Outcome = Literal["picked", "failed", "skipped"]
OUTCOMES: tuple[str, ...] = get_args(Outcome)
Timing = dict[str, float]  # milliseconds per stage, in the order Server-Timing lists them


def ms_since(t0: float) -> float:
    """Milliseconds since ``time.perf_counter()`` read ``t0``, to the microsecond."""
    return round((time.perf_counter() - t0) * 1e3, 3)


@dataclass(frozen=True)
class Limits:
    """What one request may hold, and how far a session may go."""

    max_fruits: int  # fruit boxes per request
    max_image_bytes: int
    max_image_pixels: int
    steps_per_fruit: int  # harvest reports a session takes, per fruit it opened with
    image_max_side: int  # longest side of a session's working image, pixels
    max_image_aspect: float = 8.0  # longest image side over its shortest
    max_failures: int = 3  # failed picks of one fruit, after which it leaves the order
    max_field_bytes: int = 1024 * 1024  # a multipart text field (fruits, cluster_box, ...)
    render_max_side: int = 1600  # longest side of a ?render=png|jpeg answer, pixels
    image_format: str = "auto"  # a session's working image: "png", "raw" or "auto" (by size)


# ------------------------------------------------------------------------------ a request


@dataclass
class Fruit:
    """A fruit as the client sent it."""

    id: str
    box: np.ndarray  # [4] float64, client pixels; clipped to the image once it is known
    clipped: bool = False
    named: bool = True  # False: the client sent no id, so it is the fruit's index


@dataclass
class Cluster:
    """One photo of a cluster and its fruit: what /rank and a session's opening send."""

    image: bytes
    fruits: list[Fruit]
    cluster_box: np.ndarray | None  # the cluster's region of a camera frame, client pixels


@dataclass
class Photo:
    """A new photo a harvest report may carry; without fruit, they keep their boxes (the
    photo must then have the size of the last one)."""

    image: bytes
    fruits: list[Fruit] | None
    cluster_box: np.ndarray | None


@dataclass(frozen=True)
class Report:
    """A harvest report: what the robot did at ``step``, and maybe a photo taken after it."""

    fruit_id: str
    step: int
    outcome: str  # one of OUTCOMES
    photo: Photo | None = None  # its fruits, if any, are the new boxes


def _clip(box: np.ndarray, limit: np.ndarray, field: str) -> np.ndarray:
    """The box clipped to the image; it must be at least a pixel wide and high, inside it."""
    if box[2] - box[0] < 1 or box[3] - box[1] < 1:
        raise BadInput(f"{field}: must be at least 1 pixel wide and high")
    clipped = np.clip(box, 0, limit)
    if clipped[2] - clipped[0] < 1 or clipped[3] - clipped[1] < 1:
        raise BadInput(f"{field}: entirely outside the image")
    return clipped


def clip_to_image(fruits: list[Fruit], cluster_box, width: int, height: int):
    """Clips boxes to the image in place; a box under a pixel, or outside, is an error."""
    limit = np.array([width, height, width, height], np.float64)
    for i, f in enumerate(fruits):
        clipped = _clip(f.box, limit, f"fruits[{i}].box")
        f.clipped = bool(np.any(clipped != f.box))
        f.box = clipped
    return None if cluster_box is None else _clip(cluster_box, limit, "cluster_box")


# ---------------------------------------------------------- geometry several layers apply

DILATE = 0.12  # the ellipse in the box is grown by this fraction to cover the fruit's rim


def painted_rim(box, dilate: float = DILATE) -> float:
    """How far what a pick paints out reaches past each side of the fruit's box, in its pixels."""
    x1, y1, x2, y2 = (float(v) for v in box)
    return max(x2 - x1, y2 - y1) * dilate / 2


def painted_bounds(box, dilate: float = DILATE) -> tuple[float, float, float, float]:
    """The rectangle that holds every pixel painted out for the fruit in ``box`` (the ellipse
    ``service.runtime.inpaint.remove_fruit`` paints without a polygon)."""
    grow = painted_rim(box, dilate)
    x1, y1, x2, y2 = (float(v) for v in box)
    return x1 - grow, y1 - grow, x2 + grow, y2 + grow


def full_view_scale(
    boxes: np.ndarray, view_side: float, global_size: int, local_size: int, margin: float
) -> float:
    """The smallest scale of an image at which the global view (``view_side`` pixels) and
    every fruit's crop still reach the model's input sizes: scaled down to it, nothing the
    model sees is lost. The one rule for a reduced decode (``service.runtime.decode``) and a
    session's working image (``service.runtime.working``)."""
    crops = np.maximum(boxes[:, 2] - boxes[:, 0], boxes[:, 3] - boxes[:, 1]) * (1 + 2 * margin)
    return max(global_size / max(view_side, 1.0), local_size / max(float(crops.min()), 1.0))


# -------------------------------------------------------------------------------- ranking


def order_with_failures(scores: dict[str, float], failed: dict[str, int]) -> list[str]:
    """Fruit ids first to last: fewer failed picks first, then higher score, then id."""
    return sorted(scores, key=lambda k: (failed.get(k, 0), -scores[k], k))


@dataclass(frozen=True)
class RankedFruit:
    """A fruit as an answer shows it."""

    id: str
    box: list[float]  # client pixels, rounded to 0.01
    score: float
    rank: int  # 1: pick it first
    clipped: bool
    failed_picks: int | None = None  # sessions only: picks of it that failed


@dataclass
class Ranking:
    """The model's scores for the fruit of one image."""

    fruits: list[Fruit]  # boxes in the client's pixels
    scores: dict[str, float]
    timing: Timing
    image: np.ndarray  # as decoded, maybe at reduced scale
    scale: float  # decoded pixels per client pixel
    cluster_box: np.ndarray | None  # client pixels: the one sent, or the frame's (framed)
    size: tuple[int, int]  # (width, height) of the image as sent
    framed: bool = False  # no cluster box was sent; decode.frame_cluster chose this one

    def ranked(self) -> list[RankedFruit]:
        """Every fruit, best first."""
        by_id = {f.id: f for f in self.fruits}
        out = []
        for k, fid in enumerate(order_with_failures(self.scores, {})):
            f = by_id[fid]
            box = [round(float(v), 2) for v in f.box]
            out.append(RankedFruit(fid, box, self.scores[fid], k + 1, f.clipped))
        return out


# ------------------------------------------------------------------------------- sessions


@dataclass
class FruitState:
    """A fruit of a session: where it is, how often its pick failed, its latest score."""

    box: list[float]  # client pixels
    clipped: bool
    failed: int
    score: float


@dataclass(frozen=True)
class Step:
    """An applied harvest report."""

    step: int
    fruit_id: str
    outcome: str
    response: dict | None = None  # the whole answer, kept by stores older than answers


@dataclass
class HarvestState:
    """Where the harvest of one cluster stands, and how the working image maps to the
    client's pixels (working pixel = (client - origin) * scale)."""

    fruits: dict[str, FruitState]  # every fruit the session opened with
    remaining: list[str]  # fruit still on the truss, best first
    harvested: list[str]  # fruit picked, in order
    history: list[Step]
    scale: float
    origin: list[float]  # the working image's top-left, client pixels
    size: list[int]  # (width, height) of the client's latest image
    cluster_box: list[float] | None  # client pixels
    model: dict  # name, version, backend that ranked it
    # Fruit picked and painted out of the working image since the client's last photo.
    painted: list[str] = field(default_factory=list)
    # The cluster box was framed (decode.frame_cluster), not sent: a new photo is framed
    # anew, since this box is in the last photo's pixels; a sent box holds for later photos.
    framed: bool = False

    def ranked(self) -> list[RankedFruit]:
        """The fruit still on the truss, best first."""
        out = []
        for k, fid in enumerate(self.remaining):
            f = self.fruits[fid]
            out.append(
                RankedFruit(fid, [round(v, 2) for v in f.box], f.score, k + 1, f.clipped, f.failed)
            )
        return out


@dataclass
class Session:
    id: str
    step: int  # harvest reports applied
    expires: float  # unix time
    state: HarvestState
    image: bytes  # the working image (service.runtime.working), PNG; empty once none remain


@dataclass(frozen=True)
class StepAnswer:
    """What the answer of a step holds beyond the history: written once, when the step is
    applied, so a retry gets the same answer."""

    fruits: list[RankedFruit]  # still on the truss, best first
    expires_at: float
    timing: Timing | None
    # service.core.harvest.uncovered and next_touches; None in an answer stored before them.
    uncovered: list[str] | None = None
    next_touches: list[str] | None = None
    # The cluster box the step was ranked with (client pixels): sent, or framed; None for
    # the whole image, and in an answer stored before it.
    cluster_box: list[float] | None = None

    def later_fields(self) -> dict[str, list[str] | list[float]]:
        """``uncovered``, ``next_touches`` and ``cluster_box`` where this answer has them: an
        answer stored before them is given again without them, one of the whole image has no
        cluster box."""
        pairs = (
            ("uncovered", self.uncovered),
            ("next_touches", self.next_touches),
            ("cluster_box", self.cluster_box),
        )
        return {key: value for key, value in pairs if value is not None}


@dataclass(frozen=True)
class SessionView:
    """A session as answered at ``step``: the answer of that step and the history up to it
    (the history only grows, so any later state rebuilds the same view)."""

    session_id: str
    step: int
    answer: StepAnswer
    history: list[Step]  # the first ``step`` entries
    model: dict

    @property
    def order(self) -> list[str]:
        return [f.id for f in self.answer.fruits]

    @property
    def timing(self) -> Timing | None:
        return self.answer.timing

    @property
    def harvested(self) -> list[str]:
        return [h.fruit_id for h in self.history if h.outcome == "picked"]

    @property
    def skipped(self) -> list[str]:
        """Fruit left out of the order, still on the truss, in the order they left it: given
        up by a ``skipped`` report, or after too many failed picks."""
        return skipped_fruit(self.history, set(self.order))


@dataclass(frozen=True)
class KeptAnswer:
    """A step's whole answer, as a store older than the answers table kept it in the
    step's history entry: given again as it was first given."""

    doc: dict

    @property
    def timing(self) -> Timing | None:
        return self.doc.get("timing_ms")


def skipped_fruit(history: list[Step], remaining: set[str]) -> list[str]:
    """Fruit the ``history`` names that were neither picked nor are ``remaining``, by the
    step that last named them (the step that took them out of the order)."""
    picked = {h.fruit_id for h in history if h.outcome == "picked"}
    last = {h.fruit_id: h.step for h in history}
    out = [fid for fid in last if fid not in picked and fid not in remaining]
    return sorted(out, key=last.__getitem__)
