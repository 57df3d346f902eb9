"""The session stores without a server: a typed session written and read back as the same
documents every store so far holds, and the same semantics in SQLite and in a real Redis
(each store test runs against both): idempotency keys, one writer per step, TTL expiry,
capacity, delete."""

from __future__ import annotations

import json
import threading
import time
from dataclasses import replace

import pytest

from service.core.domain import FruitState, HarvestState, RankedFruit, Session, Step, StepAnswer
from service.core.errors import Conflict, NotFound, StoreFull, TooManySessions
from service.core.sessions import (
    IDEMPOTENCY_REUSED,
    dump_answer,
    dump_state,
    load_answer,
    load_state,
)
from service.core.stores import open_store


def state(**kw) -> HarvestState:
    base = dict(
        fruits={
            "a": FruitState([1.0, 2.0, 30.0, 40.0], False, 1, 0.75),
            "b": FruitState([50.0, 2.0, 80.0, 40.0], True, 0, 0.5),
        },
        remaining=["b", "a"],
        harvested=[],
        history=[Step(0, "a", "failed")],
        scale=0.5,
        origin=[0.0, 2.0],
        size=[100, 60],
        cluster_box=None,
        model={"name": "glseqnet", "version": "1", "backend": "onnxruntime"},
    )
    return HarvestState(**{**base, **kw})


def answer(s: HarvestState, expires: float = 123.456) -> StepAnswer:
    return StepAnswer(s.ranked(), expires, {"decode": 0.0, "total": 1.5})


def first_answer(s: Session) -> StepAnswer:
    """What the store asks for as it writes a new session."""
    return answer(s.state, round(s.expires, 3))


@pytest.fixture(params=["sqlite", "redis"])
def make_store(request, tmp_path):
    """Stores over one backend, as replicas (or workers) open it: an SQLite file, or an
    empty real Redis."""
    if request.param == "sqlite":
        url = f"sqlite:///{tmp_path / 'sessions.db'}"
    else:
        url = request.getfixturevalue("redis_url")
    opened = []

    def make(ttl_s=60.0, max_sessions=3, max_per_client=2):
        opened.append(open_store(url, ttl_s, max_sessions, max_per_client))
        return opened[-1]

    yield make
    for s in opened:
        s.close()


@pytest.fixture
def store(make_store):
    return make_store()


def test_state_round_trips_through_its_document():
    st = state(history=[Step(0, "a", "failed", {"kept": "as answered then"})])
    assert load_state(dump_state(st)) == st
    doc = json.loads(dump_state(st))
    assert list(doc) == [
        *("scale", "origin", "size", "cluster_box", "fruits", "remaining", "harvested"),
        *("history", "model", "painted"),
    ]
    assert doc["fruits"]["a"] == {
        "box": [1.0, 2.0, 30.0, 40.0],
        "clipped": False,
        "failed": 1,
        "score": 0.75,
    }
    assert doc["history"] == [
        {"step": 0, "fruit_id": "a", "outcome": "failed", "response": {"kept": "as answered then"}}
    ]


def test_document_without_painted_fruit_counts_every_harvested_one_as_painted():
    st = state()
    st.harvested, st.painted = ["c", "d"], ["d"]
    doc = json.loads(dump_state(st))
    assert load_state(json.dumps(doc)).painted == ["d"]
    del doc["painted"]  # a store written before the field: which picks had photos is lost
    assert load_state(json.dumps(doc)).painted == ["c", "d"]


def test_framed_cluster_box_round_trips_and_an_older_document_framed_nothing():
    st = state(cluster_box=[10.0, 20.0, 300.0, 240.0], framed=True)
    doc = json.loads(dump_state(st))
    assert doc["framed"] is True and load_state(dump_state(st)) == st
    del doc["framed"]  # a sent cluster box, or a store written before framing
    assert load_state(json.dumps(doc)).framed is False
    assert "framed" not in json.loads(dump_state(state()))


def test_document_without_origin_reads_as_a_whole_image():
    doc = json.loads(dump_state(state()))
    del doc["origin"]
    assert load_state(json.dumps(doc)).origin == [0.0, 0.0]


def test_answer_round_trips():
    a = answer(state())
    assert load_answer(dump_answer(a)) == a
    assert a.fruits[0] == RankedFruit("b", [50.0, 2.0, 80.0, 40.0], 0.5, 1, True, 0)
    named = replace(a, uncovered=["b"], next_touches=["a"])
    assert load_answer(dump_answer(named)) == named
    doc = json.loads(dump_answer(named))
    del doc["uncovered"], doc["next_touches"]  # an answer stored before the two fields
    old = load_answer(json.dumps(doc))
    assert (old.uncovered, old.next_touches) == (None, None)
    assert json.loads(dump_answer(old)) == doc  # kept as it was given
    boxed = replace(named, cluster_box=[1.5, 2.0, 300.25, 200.0])
    assert load_answer(dump_answer(boxed)) == boxed
    assert "cluster_box" not in json.loads(dump_answer(named))  # the whole image: none


def test_insert_get_advance(store):
    st = state()
    s, created = store.insert(st, b"png", first_answer, "c1")
    assert created and store.get(s.id).state == st and store.get(s.id).image == b"png"
    assert store.answer(s.id, 0) == first_answer(s)
    after = state(remaining=["b"], harvested=["a"], history=[*st.history, Step(1, "a", "picked")])
    assert store.advance(store.get(s.id), after, None, 9e12, answer(after))
    got = store.get(s.id)
    assert (got.step, got.state, got.image) == (1, after, b"png")  # None keeps the image


def test_a_step_is_written_once(store):
    s, _ = store.insert(state(), b"", first_answer, "c1")
    read = store.get(s.id)
    assert store.advance(read, state(), b"x", 9e12, answer(state()))
    assert not store.advance(read, state(), b"y", 9e12, answer(state()))  # moved on: refused
    assert store.get(s.id).image == b"x"


def test_idempotency_key_finds_its_session_or_refuses_another_body(store):
    s, created = store.insert(state(), b"", first_answer, "c1", "key-1", "fp-1")
    again, created_again = store.insert(state(), b"", first_answer, "c1", "key-1", "fp-1")
    assert created and not created_again and again.id == s.id
    assert store.find_key("c1", "key-1", "fp-1") == s.id
    assert store.find_key("c2", "key-1", "fp-1") is None  # keys are per client
    with pytest.raises(Conflict, match=f"^{IDEMPOTENCY_REUSED}$"):
        store.find_key("c1", "key-1", "fp-2")


def test_capacity_per_client_and_in_all(store):
    for _ in range(2):
        store.insert(state(), b"", first_answer, "c1")
    with pytest.raises(TooManySessions) as err:
        store.insert(state(), b"", first_answer, "c1")
    assert err.value.status == 429 and 1 <= err.value.retry_after <= 60
    store.insert(state(), b"", first_answer, "c2")
    with pytest.raises(StoreFull) as err:
        store.check_room("c3")
    assert err.value.status == 503 and store.count_live() == 3


def test_deleted_session_is_not_found(store):
    s, _ = store.insert(state(), b"", first_answer, "c1")
    store.delete(s.id)
    with pytest.raises(NotFound, match=f"^session {s.id} not found$"):
        store.get(s.id)


def test_a_step_has_one_writer_among_replicas(make_store):
    """Eight writers on four store objects (four replicas) race for one step: one wins."""
    stores = [make_store() for _ in range(4)]
    s, _ = stores[0].insert(state(), b"", first_answer, "c1")
    read = stores[0].get(s.id)
    barrier, won = threading.Barrier(8), []

    def write(k: int):
        barrier.wait()
        st = state(harvested=[f"w{k}"])
        won.append(stores[k % 4].advance(read, st, f"img{k}".encode(), 9e12, answer(st)))

    threads = [threading.Thread(target=write, args=(k,)) for k in range(8)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert sorted(won) == [False] * 7 + [True]
    got = stores[1].get(s.id)
    winner = got.state.harvested[0]
    assert got.step == 1 and got.image == f"img{winner[1:]}".encode()


def test_stored_answer_reads_back_byte_for_byte(store):
    s, _ = store.insert(state(), b"", first_answer, "c1")
    after = state(remaining=["b"], harvested=["a"])
    given = StepAnswer(after.ranked(), 1234.567, {"inpaint": 1.0625, "total": 3.14159})
    assert store.advance(store.get(s.id), after, None, 9e12, given)
    assert dump_answer(store.answer(s.id, 1)) == dump_answer(given)
    assert dump_answer(store.answer(s.id, 0)) == dump_answer(first_answer(s))
    assert store.answer(s.id, 2) is None


def test_working_image_is_stored_as_its_bytes(store):
    image = bytes(range(256)) * 40  # any bytes, NULs included, kept as they are
    s, _ = store.insert(state(), image, first_answer, "c1")
    assert store.get(s.id).image == image
    assert store.footprint(s.id) == {
        "doc": len(dump_state(state())),
        "image": len(image),
        "answers": len(dump_answer(first_answer(s))),
        "answer_rows": 1,
    }


def test_session_expires_after_its_ttl_and_frees_its_place(make_store):
    store = make_store(ttl_s=0.4, max_sessions=1)
    s, _ = store.insert(state(), b"", first_answer, "c1")
    with pytest.raises(StoreFull) as err:
        store.insert(state(), b"", first_answer, "c2")
    assert err.value.retry_after == 1
    time.sleep(0.5)
    with pytest.raises(NotFound, match=f"^session {s.id} expired$"):
        store.get(s.id)
    assert store.count_live() == 0
    store.insert(state(), b"", first_answer, "c2")  # the expired one holds no place


def test_a_step_keeps_the_session_alive(make_store):
    store = make_store(ttl_s=0.6)
    s, _ = store.insert(state(), b"", first_answer, "c1")
    time.sleep(0.4)
    assert store.advance(store.get(s.id), state(), None, time.time() + 0.6, answer(state()))
    time.sleep(0.4)  # past the first expiry, not past the step's
    assert store.get(s.id).step == 1 and store.count_live() == 1


def test_idempotency_key_of_a_deleted_session_opens_a_new_one(store):
    s, _ = store.insert(state(), b"", first_answer, "c1", "key-1", "fp-1")
    store.delete(s.id)
    assert store.find_key("c1", "key-1", "fp-1") is None
    again, created = store.insert(state(), b"", first_answer, "c1", "key-1", "fp-2")
    assert created and again.id != s.id


def test_deleted_session_frees_its_place(store):
    a, _ = store.insert(state(), b"", first_answer, "c1")
    store.insert(state(), b"", first_answer, "c1")
    store.delete(a.id)
    store.insert(state(), b"", first_answer, "c1")  # per-client cap 2: room again
    assert store.count_live() == 2
    with pytest.raises(NotFound, match=f"^session {a.id} not found$"):
        store.delete(a.id)


def test_auto_stores_working_images_raw_in_sqlite_and_as_png_in_redis():
    from service.config import Settings

    weights = {"model_path": "weights/glseqnet.onnx"}
    assert Settings(**weights).limits().image_format == "auto"  # SQLite: raw up to 256 x 256
    redis = Settings(**weights, session_store="redis://127.0.0.1:6379/0")
    assert redis.limits().image_format == "png"  # bytes that cross the network
    chosen = Settings(**weights, session_store="redis://h:1/0", session_image_format="raw")
    assert chosen.limits().image_format == "raw"  # what the operator names, kept
