"""The core without a server: ranking and the harvest state machine (service.core.ranking,
service.core.harvest, service.core.picking) over a fake ranker that scores the leftmost fruit
best."""

from __future__ import annotations

import time
from dataclasses import replace
from types import SimpleNamespace

import cv2
import numpy as np
import pytest

from service.core.domain import Cluster, Fruit, Limits, Report
from service.core.errors import BadInput, Conflict
from service.core.picking import Picker
from service.core.ranking import rank
from service.core.sessions import SqliteStore


def refused(error, call) -> str:
    """The detail of the ``error`` that ``call()`` raises."""
    with pytest.raises(error) as err:
        call()
    return err.value.detail


class FakeRanker:
    """What the core needs of service.runtime.ranker.Ranker: no model, the leftmost box
    scores best."""

    cfg = SimpleNamespace(global_size=112, local_size=56, box_margin=0.1)

    def __init__(self, uncovered_weight: float = 0.0):
        self.info = {"name": "fake", "version": "0", "backend": "none"}
        self.uncovered_weight = uncovered_weight

    def timed_score(self, image, boxes, cluster_box=None):
        return 1.0 - np.asarray(boxes)[:, 0] / 1000.0, 0.1, 0.2


LIMITS = Limits(
    max_fruits=8,
    max_image_bytes=1 << 20,
    max_image_pixels=1 << 20,
    steps_per_fruit=2,
    image_max_side=256,
)
BOXES = {"a": [10, 10, 40, 40], "b": [60, 10, 90, 40], "c": [110, 10, 140, 40]}


def photo(fruits=BOXES) -> Cluster:
    image = cv2.imencode(".png", np.full((120, 160, 3), 90, np.uint8))[1].tobytes()
    boxes = None if fruits is None else [Fruit(k, np.array(b, float)) for k, b in fruits.items()]
    return Cluster(image, boxes, None)


@pytest.fixture
def picker():
    store = SqliteStore(":memory:", ttl_s=60, max_sessions=10)
    yield Picker(FakeRanker(), store, LIMITS)
    store.close()


def opened(picker) -> str:
    view, created = picker.open(photo(), time.perf_counter(), "client")
    assert created and view.step == 0
    return view.session_id


def test_rank_orders_by_score_with_timing():
    r = rank(FakeRanker(), LIMITS, photo(), time.perf_counter())
    ranked = r.ranked()
    assert [(f.id, f.rank) for f in ranked] == [("a", 1), ("b", 2), ("c", 3)]
    assert ranked[0].box == [10.0, 10.0, 40.0, 40.0] and not ranked[0].clipped
    assert set(r.timing) == {"decode", "preprocess", "inference", "total"}


def test_rank_clips_boxes_to_the_image():
    r = rank(FakeRanker(), LIMITS, photo({"a": [150, 100, 200, 150]}), time.perf_counter())
    assert r.ranked()[0].box == [150.0, 100.0, 160.0, 120.0] and r.ranked()[0].clipped


def test_pick_removes_the_fruit_and_reranks(picker):
    sid = opened(picker)
    view = picker.harvest(sid, Report("a", 0, "picked"), time.perf_counter())
    assert (view.step, view.order, view.harvested) == (1, ["b", "c"], ["a"])
    assert "inpaint" in view.timing
    assert picker.get(sid).order == ["b", "c"]


def test_failed_pick_moves_the_fruit_behind(picker):
    sid = opened(picker)
    view = picker.harvest(sid, Report("a", 0, "failed"), time.perf_counter())
    assert view.order == ["b", "c", "a"] and view.harvested == []
    assert [f.failed_picks for f in view.answer.fruits] == [0, 0, 1]


def test_retry_of_a_step_gets_the_same_answer(picker):
    sid = opened(picker)
    first = picker.harvest(sid, Report("a", 0, "picked"), time.perf_counter())
    picker.harvest(sid, Report("b", 1, "picked"), time.perf_counter())
    again = picker.harvest(sid, Report("a", 0, "picked"), time.perf_counter())
    assert again == first


def test_conflicting_retry_and_a_step_ahead_are_conflicts(picker):
    sid = opened(picker)
    picker.harvest(sid, Report("a", 0, "picked"), time.perf_counter())
    assert (
        refused(
            Conflict, lambda: picker.harvest(sid, Report("b", 0, "picked"), time.perf_counter())
        )
        == "step 0 was already applied to fruit 'a' (picked)"
    )
    assert (
        refused(
            Conflict, lambda: picker.harvest(sid, Report("b", 5, "picked"), time.perf_counter())
        )
        == "step 5 is ahead of the session, which is at step 1"
    )
    assert (
        refused(
            BadInput, lambda: picker.harvest(sid, Report("a", 1, "picked"), time.perf_counter())
        )
        == "fruit_id: 'a' is not on the cluster"
    )


def test_steps_past_the_cap_are_409(picker):
    picker.limits = replace(LIMITS, max_failures=100)  # the step cap comes first here
    sid = opened(picker)
    for step in range(6):  # 2 steps per fruit, 3 fruit
        picker.harvest(sid, Report("a", step, "failed"), time.perf_counter())
    with pytest.raises(Conflict) as err:
        picker.harvest(sid, Report("a", 6, "failed"), time.perf_counter())
    assert (err.value.status, err.value.detail) == (409, "session reached its limit of 6 steps")
    assert picker.get(sid).step == 6


def test_last_pick_ends_the_session(picker):
    sid = opened(picker)
    for step, fid in enumerate(["a", "b", "c"]):
        view = picker.harvest(sid, Report(fid, step, "picked"), time.perf_counter())
    assert (view.order, view.harvested) == ([], ["a", "b", "c"])
    assert picker.store.footprint(sid)["image"] == 0  # nothing is ranked again
    assert (
        refused(
            Conflict, lambda: picker.harvest(sid, Report("a", 3, "picked"), time.perf_counter())
        )
        == "nothing left to harvest"
    )


def test_new_photo_must_name_every_fruit_left(picker):
    sid = opened(picker)
    frame = photo({"c": BOXES["c"]})
    assert (
        refused(
            BadInput,
            lambda: picker.harvest(sid, Report("a", 0, "picked", frame), time.perf_counter()),
        )
        == "fruits: missing from the new image: 'b'"
    )
    moved = {"b": [120, 60, 150, 90], "c": [20, 60, 50, 90]}  # c now leftmost
    view = picker.harvest(sid, Report("a", 0, "picked", photo(moved)), time.perf_counter())
    assert view.order == ["c", "b"] and view.answer.fruits[0].box == [20.0, 60.0, 50.0, 90.0]


def step(picker, sid: str, fid: str, n: int, outcome: str, frame=None):
    return picker.harvest(sid, Report(fid, n, outcome, frame), time.perf_counter())


def test_a_fruit_that_keeps_failing_is_skipped_and_the_loop_ends(picker):
    picker.limits = replace(LIMITS, steps_per_fruit=10, max_failures=3)
    sid = opened(picker)
    view, n = picker.get(sid), 0
    while view.order:  # the robot fails every pick
        view = step(picker, sid, view.order[0], n, "failed")
        n += 1
    assert n == 9 and view.harvested == []  # 3 failures of each of 3 fruit
    assert view.skipped == ["a", "b", "c"]  # in the order they left
    assert [h.outcome for h in view.history] == ["failed"] * 9
    assert refused(Conflict, lambda: step(picker, sid, "a", 9, "failed")) == (
        "nothing left to harvest"
    )


def test_a_skip_takes_the_fruit_out_of_the_order_at_once(picker):
    sid = opened(picker)
    view = step(picker, sid, "a", 0, "skipped")
    assert (view.order, view.skipped, view.harvested) == (["b", "c"], ["a"], [])
    assert refused(BadInput, lambda: step(picker, sid, "a", 1, "picked")) == (
        "fruit_id: 'a' was skipped"
    )
    view = step(picker, sid, "b", 1, "picked")
    assert (view.order, view.skipped, view.harvested) == (["c"], ["a"], ["b"])
    assert picker.get(sid).skipped == ["a"]


def test_a_new_photo_may_show_a_skipped_fruit_which_stays_out(picker):
    sid = opened(picker)
    step(picker, sid, "a", 0, "skipped")
    view = step(picker, sid, "b", 1, "picked", photo({"a": BOXES["a"], "c": BOXES["c"]}))
    assert (view.order, view.skipped, view.harvested) == (["c"], ["a"], ["b"])


def test_failures_under_the_limit_keep_the_fruit_behind(picker):
    sid = opened(picker)  # the default limit: 3 failures
    view = step(picker, sid, "a", 0, "failed")
    view = step(picker, sid, "a", 1, "failed")
    assert (view.order, view.skipped) == (["b", "c", "a"], [])
    assert view.answer.fruits[-1].failed_picks == 2


OVERLAPPING = {"a": [10, 10, 40, 40], "b": [35, 10, 65, 40], "c": [110, 10, 140, 40]}


def test_a_pick_without_a_photo_names_the_neighbours_it_may_have_uncovered(picker):
    view, _ = picker.open(photo(OVERLAPPING), time.perf_counter(), "client")
    sid = view.session_id
    assert view.answer.uncovered == []  # a first photo shows every fruit as it is
    assert view.order[0] == "a" and view.answer.next_touches == ["b"]  # warned before the pick
    after = step(picker, sid, "a", 0, "picked")
    assert after.order == ["b", "c"] and after.answer.uncovered == ["b"]  # b's box met a's
    assert after.answer.next_touches == []  # b's box meets no other fruit left
    assert picker.get(sid).answer.uncovered == ["b"]
    # A failed pick paints nothing out: b stays named, for the pick that did.
    failed = step(picker, sid, "c", 1, "failed")
    assert failed.answer.uncovered == ["b"]
    # The retry of the first pick gets the answer it got then.
    assert step(picker, sid, "a", 0, "picked").answer.uncovered == ["b"]


# b's box reaches 3.8 px into what painting out c's paints (c's 30 px box + 1.8 px).
BEHIND = {"a": [10, 10, 40, 40], "b": [88, 10, 118, 40], "c": [60, 10, 90, 40]}


@pytest.fixture
def weighted():
    """A picker whose ranker's card has a harvest prior of 6."""
    store = SqliteStore(":memory:", ttl_s=60, max_sessions=10)
    yield Picker(FakeRanker(6.0), store, LIMITS)
    store.close()


@pytest.mark.parametrize("weight", [0.0, 6.0])
def test_the_card_prior_lifts_the_fruit_a_pick_without_a_photo_uncovered(weight, picker, weighted):
    picker = weighted if weight else picker
    view, _ = picker.open(photo(BEHIND), time.perf_counter(), "client")
    assert view.order == ["a", "c", "b"]  # leftmost first
    after = step(picker, view.session_id, "c", 0, "picked")
    scores = {f.id: f.score for f in after.answer.fruits}
    share = (91.8 - 88) / 30  # of b's box inside c's painted bounds
    assert scores["b"] == pytest.approx(1 - 88 / 1000 + weight * share)
    assert scores["a"] == pytest.approx(1 - 10 / 1000)  # a's box meets none of c's
    assert after.order == (["b", "a"] if weight else ["a", "b"])
    # A new photo shows what the pick uncovered: the prior is not added to its scores.
    fresh = photo({"a": BEHIND["a"], "b": BEHIND["b"]})
    again = step(picker, view.session_id, "a", 1, "failed", fresh)
    assert {f.id: f.score for f in again.answer.fruits}["b"] == pytest.approx(1 - 88 / 1000)


def test_the_prior_follows_the_last_pick_and_does_not_build_up(weighted):
    # d lies under both c's and b's painting; after the second pick only b's counts.
    boxes = {**BEHIND, "d": [86, 30, 116, 60]}
    view, _ = weighted.open(photo(boxes), time.perf_counter(), "client")
    sid = view.session_id
    first = step(weighted, sid, "c", 0, "picked")
    second = step(weighted, sid, "b", 1, "picked")
    scores = {f.id: f.score for f in second.answer.fruits}
    # b's painting reaches 1.8 px past its box: x 86.2 to 119.8, y 8.2 to 41.8.
    share = (116 - 86.2) * (41.8 - 30) / (30 * 30)  # of d's box inside it
    assert scores["d"] == pytest.approx(1 - 86 / 1000 + 6 * share)
    assert {f.id: f.score for f in first.answer.fruits}["a"] == scores["a"]  # reached by neither
    # A failed pick paints nothing out: the scores stay those of the last painting.
    failed = step(weighted, sid, "a", 2, "failed")
    assert {f.id: f.score for f in failed.answer.fruits} == scores


def test_a_new_photo_clears_what_earlier_picks_may_have_uncovered(picker):
    view, _ = picker.open(photo(OVERLAPPING), time.perf_counter(), "client")
    sid = view.session_id
    step(picker, sid, "a", 0, "picked")
    fresh = {"b": OVERLAPPING["b"], "c": OVERLAPPING["c"]}
    assert step(picker, sid, "c", 1, "failed", photo(fresh)).answer.uncovered == []
    assert picker.get(sid).answer.uncovered == []
    # A pick that touches no other box names none.
    assert step(picker, sid, "b", 2, "picked").answer.uncovered == []


def test_a_neighbour_the_painted_rim_reaches_is_named_one_past_it_is_not(picker):
    # remove_fruit paints a's ellipse grown by 6 % of its 30 px side: 1.8 px past its box.
    near = {"a": [10, 10, 40, 40], "b": [41, 10, 71, 40], "c": [120, 10, 150, 40]}
    view, _ = picker.open(photo(near), time.perf_counter(), "client")
    assert view.answer.next_touches == ["b"]
    assert step(picker, view.session_id, "a", 0, "picked").answer.uncovered == ["b"]
    far = {"a": [10, 10, 40, 40], "b": [43, 10, 73, 40], "c": [120, 10, 150, 40]}
    view, _ = picker.open(photo(far), time.perf_counter(), "client2")
    assert view.answer.next_touches == []
    assert step(picker, view.session_id, "a", 0, "picked").answer.uncovered == []


def test_an_answer_stored_before_the_two_lists_is_answered_without_them():
    from service.core.domain import RankedFruit, SessionView, StepAnswer
    from service.http.api.answers import session_answer

    model = {"name": "fake", "version": "0", "backend": "none"}
    old = StepAnswer([RankedFruit("a", [1.0, 2.0, 3.0, 4.0], 0.5, 1, False, 0)], 9.0, None)
    body = session_answer(SessionView("s", 1, old, [], model)).model_dump(exclude_unset=True)
    assert "uncovered" not in body and "next_touches" not in body
    new = replace(old, uncovered=["a"], next_touches=[])
    body = session_answer(SessionView("s", 1, new, [], model)).model_dump(exclude_unset=True)
    assert (body["uncovered"], body["next_touches"]) == (["a"], [])
