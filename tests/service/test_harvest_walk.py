"""The walk of one harvest step: the project modules a call of ``Picker.harvest`` enters, in
order, on the shipped weights (the real Ranker on onnxruntime, an in-memory SQLite store).

The rule: a step reads in one direction. A module that was left (no frame of it remains on
the stack) is never entered again during the step. Returning to a caller still on the stack
is fine, so the orchestrators (``service.core.picking``, ``service.core.harvest``,
``service.core.ranking``) call on after each stage returns. The one exception is the session
store (``service.core.sessions``): it is read once, at the start of the step, and written
once, at its end, so it enters the walk first and last and nowhere in between.

The walk counts calls (a frame entered), not returns, collapses consecutive repeats and leaves
out the vocabulary types every layer constructs (``service.core.domain``, ``.errors``). Each
call also belongs to a stage (``STAGES``), and the stages of each path come in their order:

- a pick without a photo: store, check, paint (decode the stored working image, paint the
  fruit out, encode it: one call), score, order, store;
- a pick with a photo: store, check, decode, score, working image, order, store;
- a failed pick: store, check, order, store (no image work at all);
- a retry: store, check, store (the answer stored then, without the ranker).

``pytest tests/service/test_harvest_walk.py -s`` prints each path's walk and stages."""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from service.core.domain import Cluster, Fruit, Limits, Photo, Report, SessionView
from service.core.harvest import repainted
from service.core.picking import Picker
from service.core.sessions import SqliteStore
from service.runtime.ranker import Ranker
from service.runtime.working import crop_square

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "cluster.json"
IGNORED = {"service.core.domain", "service.core.errors"}
STORE = "service.core.sessions"
# The stage of a call: that of its module, or, in a module that holds more than one stage,
# that of the function entered. A call of no stage (an orchestrator's own, or a helper inside
# a stage) leaves the stage as it was. The order itself is service.core.domain's
# order_with_failures, outside the walk; answer_of writes the ordered answer.
STAGES = {
    "core.sessions": "store",
    "core.harvest.check_report": "check",
    "core.harvest.check_frame": "check",
    "core.harvest.check_retry": "check",
    "runtime.decode": "decode",
    "runtime.imageio": "decode",
    "runtime.working.paint_out": "paint",
    "runtime.inpaint": "paint",
    "runtime.ranker": "score",
    "runtime.card": "score",
    "runtime.preprocess": "score",
    "runtime.lanes": "score",
    "runtime.backends": "score",
    "runtime.working.working_image": "working image",
    "core.harvest.answer_of": "order",
}
LIMITS = Limits(
    max_fruits=8,
    max_image_bytes=1 << 22,
    max_image_pixels=1 << 22,
    steps_per_fruit=2,
    image_max_side=1024,
)


def short(module: str) -> str:
    return module.removeprefix("service.")


class Walk:
    """What the project's code did while it records: every call as (module, function), the
    walk (the modules entered, consecutive repeats collapsed) and the modules entered again
    after they were left (``reentered``, as it happened)."""

    def __init__(self):
        self.calls: list[tuple[str, str]] = []
        self.modules: list[str] = []
        self.reentered: list[str] = []

    def _on_event(self, frame, event, arg) -> None:
        if event != "call":
            return
        name = frame.f_globals.get("__name__", "")
        if not name.startswith("service.") or name in IGNORED:
            return
        if name in self.modules and name not in _on_stack(frame.f_back):
            self.reentered.append(name)
        self.calls.append((name, frame.f_code.co_name))
        if not self.modules or self.modules[-1] != name:
            self.modules.append(name)

    def stages(self) -> list[str]:
        """The stages of the calls, in order, consecutive repeats collapsed."""
        out: list[str] = []
        for module, function in self.calls:
            m = short(module)
            stage = STAGES.get(f"{m}.{function}", STAGES.get(m))
            if stage is not None and (not out or out[-1] != stage):
                out.append(stage)
        return out

    def __enter__(self) -> Walk:
        sys.setprofile(self._on_event)
        return self

    def __exit__(self, *exc) -> None:
        sys.setprofile(None)


def _on_stack(frame) -> set[str]:
    """The modules of ``frame`` and every frame that called it."""
    names = set()
    while frame is not None:
        names.add(frame.f_globals.get("__name__", ""))
        frame = frame.f_back
    return names


def assert_one_direction(walk: Walk) -> None:
    """Nothing left is entered again, except the store: read first, written last."""
    assert walk.modules[1] == walk.modules[-1] == STORE
    assert STORE not in walk.modules[2:-1]
    assert walk.reentered == [STORE]


@pytest.fixture(scope="module")
def ranker():
    return Ranker.from_files(ROOT / "weights" / "glseqnet.onnx", backend="onnxruntime")


@pytest.fixture
def picker(ranker):
    store = SqliteStore(":memory:", ttl_s=60, max_sessions=10)
    yield Picker(ranker, store, LIMITS)
    store.close()


def example() -> Cluster:
    """The sample cluster of examples/ (a JPEG, five fruit, no cluster box)."""
    doc = json.loads(EXAMPLE.read_text())
    image = (EXAMPLE.parent / doc["image"]).read_bytes()
    fruits = [Fruit(f["id"], np.array(f["box"], np.float64)) for f in doc["fruits"]]
    return Cluster(image, fruits, None)


def opened(picker: Picker) -> SessionView:
    return picker.open(example(), time.perf_counter(), "client")[0]


def walk_of(picker: Picker, sid: str, report: Report, label: str) -> Walk:
    """The walk of the step ``report`` reports, printed under ``label``."""
    t0 = time.perf_counter()
    with Walk() as walk:
        answer = picker.harvest(sid, report, t0)
    assert isinstance(answer, SessionView)
    print(f"\n{label}:\n  walk: {' -> '.join(map(short, walk.modules))}")
    print(f"  stages: {' -> '.join(walk.stages())}")
    return walk


def test_the_walk_sees_a_module_entered_again():
    with Walk() as walk:
        repainted([0, 0, 10, 10], [5, 5, 15, 15])
        crop_square([0, 0, 10, 10], 0.1)
        repainted([0, 0, 10, 10], [5, 5, 15, 15])
    assert walk.modules == [
        "service.core.harvest",
        "service.runtime.working",
        "service.core.harvest",
    ]
    assert walk.reentered == ["service.core.harvest"]


def test_a_pick_without_a_photo_paints_in_one_call_then_scores(picker):
    view = opened(picker)
    report = Report(view.order[0], 0, "picked")
    walk = walk_of(picker, view.session_id, report, "a pick without a photo")
    assert_one_direction(walk)
    assert walk.stages() == ["store", "check", "paint", "score", "order", "store"]


def test_a_pick_with_a_photo_decodes_scores_then_keeps_it(picker):
    view = opened(picker)
    fid, cluster = view.order[0], example()
    photo = Photo(cluster.image, [f for f in cluster.fruits if f.id != fid], None)
    walk = walk_of(picker, view.session_id, Report(fid, 0, "picked", photo), "a pick with a photo")
    assert_one_direction(walk)
    assert walk.stages() == ["store", "check", "decode", "score", "working image", "order", "store"]


def test_a_failed_pick_does_no_image_work(picker):
    view = opened(picker)
    walk = walk_of(picker, view.session_id, Report(view.order[0], 0, "failed"), "a failed pick")
    assert_one_direction(walk)
    assert walk.stages() == ["store", "check", "order", "store"]
    assert not [m for m in walk.modules if m.startswith("service.runtime.")]


def test_a_retry_answers_from_the_store_without_the_ranker(picker):
    view = opened(picker)
    report = Report(view.order[0], 0, "failed")
    first = picker.harvest(view.session_id, report, time.perf_counter())
    walk = walk_of(picker, view.session_id, report, "a retry")
    assert_one_direction(walk)
    assert walk.stages() == ["store", "check", "store"]
    assert not [m for m in walk.modules if m.startswith("service.runtime.")]
    assert picker.harvest(view.session_id, report, time.perf_counter()) == first
