"""The walk of one harvest step: the project modules a call of ``Picker.harvest`` enters, in
order, on the shipped weights (the real Ranker, onnxruntime, an in-memory SQLite store).

A step reads in one direction: a module that was left (no frame of it remains on the stack)
is never entered again during the step. Returning to a caller still on the stack is fine, so
the orchestrators (``service.core.picking``, ``service.core.harvest``) may call on after a
stage returns. The one exception is the session store (``service.core.sessions``): it is read
once at the start of the step and written once at its end, and enters the walk there and
nowhere in between.

The walk counts calls (a frame entered), not returns, collapses consecutive repeats and leaves
out the vocabulary types every layer constructs (``service.core.domain``, ``.errors``).
``pytest tests/service/test_harvest_walk.py -s`` prints each path's walk."""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from service.core.domain import Cluster, Fruit, Limits, Photo, Report
from service.core.picking import Picker
from service.core.sessions import SqliteStore
from service.runtime.ranker import Ranker

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "cluster.json"
IGNORED = {"service.core.domain", "service.core.errors"}
STORE = "service.core.sessions"
LIMITS = Limits(
    max_fruits=8,
    max_image_bytes=1 << 22,
    max_image_pixels=1 << 22,
    steps_per_fruit=2,
    image_max_side=1024,
)


class Walk:
    """The project modules entered while it records, and those entered again after being
    left (``reentered``, in the order it happened)."""

    def __init__(self):
        self.modules: list[str] = []
        self.reentered: list[str] = []
        self._entered: set[str] = set()

    def _on_event(self, frame, event, arg) -> None:
        if event != "call":
            return
        name = frame.f_globals.get("__name__", "")
        if not name.startswith("service.") or name in IGNORED:
            return
        if name in self._entered and name not in _on_stack(frame.f_back):
            self.reentered.append(name)
        self._entered.add(name)
        if not self.modules or self.modules[-1] != name:
            self.modules.append(name)

    def __enter__(self) -> Walk:
        sys.setprofile(self._on_event)
        return self

    def __exit__(self, *exc) -> None:
        sys.setprofile(None)


def _on_stack(frame) -> set[str]:
    names = set()
    while frame is not None:
        names.add(frame.f_globals.get("__name__", ""))
        frame = frame.f_back
    return names


def short(walk: list[str]) -> str:
    return " -> ".join(m.removeprefix("service.") for m in walk)


@pytest.fixture(scope="module")
def ranker():
    return Ranker.from_files(ROOT / "weights" / "glseqnet.onnx", backend="onnxruntime")


@pytest.fixture
def picker(ranker):
    store = SqliteStore(":memory:", ttl_s=60, max_sessions=10)
    yield Picker(ranker, store, LIMITS)
    store.close()


def example() -> Cluster:
    doc = json.loads(EXAMPLE.read_text())
    image = (EXAMPLE.parent / doc["image"]).read_bytes()
    fruits = [Fruit(f["id"], np.array(f["box"], np.float64)) for f in doc["fruits"]]
    return Cluster(image, fruits, None)


def walk_of(picker: Picker, report: Report, label: str) -> Walk:
    sid = picker.open(example(), time.perf_counter(), "client")[0].session_id
    return walk_at(picker, sid, report, label)


def walk_at(picker: Picker, sid: str, report: Report, label: str) -> Walk:
    t0 = time.perf_counter()
    with Walk() as walk:
        picker.harvest(sid, report, t0)
    print(f"\n{label}:\n  {short(walk.modules)}\n  entered again: {walk.reentered}")
    return walk


def first_pick(picker: Picker) -> str:
    return picker.get(picker.open(example(), time.perf_counter(), "c")[0].session_id).order[0]


def test_walk_of_a_pick_without_a_photo(picker):
    walk_of(picker, Report(first_pick(picker), 0, "picked"), "picked, no photo")


def test_walk_of_a_pick_with_a_photo(picker):
    cluster = example()
    fid = first_pick(picker)
    frame = Photo(cluster.image, [f for f in cluster.fruits if f.id != fid], None)
    walk_of(picker, Report(fid, 0, "picked", frame), "picked, new photo")


def test_walk_of_a_failed_pick(picker):
    walk_of(picker, Report(first_pick(picker), 0, "failed"), "failed")


def test_walk_of_a_retry(picker):
    view, _ = picker.open(example(), time.perf_counter(), "client")
    report = Report(view.order[0], 0, "failed")
    picker.harvest(view.session_id, report, time.perf_counter())
    walk_at(picker, view.session_id, report, "retry")
