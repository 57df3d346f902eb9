"""Picking sessions against a hostile client or a demanding robot (issue 12): a huge image
with a tiny box, hundreds of steps, a client filling the store, frames that leave fruit out
or drop their ids, a lost answer to POST /sessions, odd steps. Each refusal is checked for
its status, its exact message, and a session left as it was."""

from __future__ import annotations

import base64
import json
import sqlite3
import struct
import threading
import time
from pathlib import Path

import cv2
import numpy as np
import pytest
from fastapi.testclient import TestClient

from service.client import Client
from service.core.domain import Report
from service.http.api.answers import session_response
from service.http.app import create_app
from service.runtime.imageio import PNG_MAGIC
from service.runtime.working import decode_working_image
from tests.live import LoseFirstAnswer, make_settings, synth_clusters

WEIGHTS = Path(__file__).resolve().parents[2] / "weights"


@pytest.fixture(scope="module")
def clusters(tmp_path_factory):
    return synth_clusters(tmp_path_factory.mktemp("hostile_sessions"), 3, 41, (3, 5))


@pytest.fixture(scope="module")
def client():
    with TestClient(create_app(make_settings())) as c:
        yield c


def b64(data: bytes) -> str:
    return base64.b64encode(data).decode()


def png(image: np.ndarray) -> bytes:
    return cv2.imencode(".png", image)[1].tobytes()


def open_json(c, image: bytes, fruits, headers=None, **extra):
    body = {"image": b64(image), "fruits": fruits, **extra}
    return c.post("/sessions", json=body, headers=headers or {})


def harvest(c, sid, fruit_id, step, outcome="picked", **extra):
    return c.post(
        f"/sessions/{sid}/harvest",
        json={"fruit_id": fruit_id, "step": step, "outcome": outcome, **extra},
    )


def store_of(c):
    return c.app.state.picker.store


def refused(r, status: int, detail: str) -> None:
    assert (r.status_code, r.json()["detail"]) == (status, detail)


# ------------------------------------------------------------------ item 2: working image


def test_huge_image_with_tiny_box_stores_a_small_png(client):
    """A 4096 x 4096 PNG (about 50 KB) with a 2-pixel box stored 50 MB raw per session."""
    big = png(np.zeros((4096, 4096, 3), np.uint8))
    # b, 300 px, makes it a cluster photo: with small fruit only, the service would frame
    # their cluster (decode.frame_cluster) and store that region, not the whole image.
    fruits = [{"id": "tiny", "box": [10, 10, 12, 12]}, {"id": "b", "box": [100, 100, 400, 400]}]
    r = open_json(client, big, fruits)
    assert r.status_code == 201
    sid, first = r.json()["session_id"], r.json()["next"]
    s = store_of(client).get(sid)
    assert s.image.startswith(PNG_MAGIC)
    assert decode_working_image(s.image).shape == (1024, 1024, 3)  # GLSEQ_SESSION_IMAGE_MAX_SIDE
    assert store_of(client).footprint(sid)["image"] < 100_000
    r = harvest(client, sid, first, 0)  # painted out of the capped image and re-ranked
    assert r.status_code == 200 and r.json()["remaining"] == 1
    assert decode_working_image(store_of(client).get(sid).image).shape == (1024, 1024, 3)


VARY = ("session_id", "timing_ms", "expires_at")  # what two sessions' answers may differ in


def test_a_session_answers_the_same_whichever_way_its_image_is_stored(clusters):
    """Raw BGR and PNG hold the same pixels: every answer of a session, opened and then
    harvested without a photo, is the same in both; auto keeps a cluster's small working
    image raw in SQLite and a 4096 x 4096 photo's 1024 x 1024 one as PNG."""
    c = clusters[0]
    fruits = [{"id": f["id"], "box": f["box"]} for f in c["fruits"]]
    answers, heads = {}, {}
    for fmt in ("png", "raw", "auto"):
        with TestClient(create_app(make_settings(session_image_format=fmt))) as tc:
            opened = open_json(tc, c["jpeg"], fruits).json()
            sid, steps = opened.pop("session_id"), [opened]
            heads[fmt] = store_of(tc).get(sid).image[:4]
            for k in range(len(fruits) - 1):
                r = harvest(tc, sid, steps[-1]["next"], k)
                assert r.status_code == 200
                steps.append(r.json())
            answers[fmt] = [{k: v for k, v in a.items() if k not in VARY} for a in steps]
            if fmt == "auto":
                big = png(np.zeros((4096, 4096, 3), np.uint8))
                box = [{"id": "b", "box": [100, 100, 400, 400]}]
                huge = open_json(tc, big, box).json()["session_id"]
                assert store_of(tc).get(huge).image.startswith(PNG_MAGIC)
    assert answers["raw"] == answers["png"] == answers["auto"]
    assert heads == {"png": PNG_MAGIC[:4], "raw": b"BGR1", "auto": b"BGR1"}


def framed(image: np.ndarray, fruits: list[dict]):
    """The cluster at the centre of a black frame three times its size (even offsets, so
    that preprocess's rounding of half pixels falls the same way), its boxes moved there."""
    h, w = image.shape[:2]
    dx, dy = w + w % 2, h + h % 2
    frame = np.zeros((3 * dy, 3 * dx, 3), np.uint8)
    frame[dy : dy + h, dx : dx + w] = image
    moved = [{"id": f["id"], "box": np.add(f["box"], [dx, dy, dx, dy]).tolist()} for f in fruits]
    return frame, moved, [dx, dy, dx + w, dy + h]


def stored_scores(c, sid: str) -> dict[str, float]:
    """The model's scores on a session's stored working image, for its stored boxes."""
    s = store_of(c).get(sid)
    st = s.state
    shift = np.array(st.origin * 2)
    boxes = np.array([st.fruits[k].box for k in st.remaining]) - shift
    cb = (np.array(st.cluster_box) - shift) * st.scale
    scores = c.app.state.picker.ranker.score(decode_working_image(s.image), boxes * st.scale, cb)
    return dict(zip(st.remaining, scores.tolist(), strict=True))


def test_working_image_of_a_camera_frame_is_its_cluster_region(client, clusters):
    """With cluster_box, only the region the model reads is kept: at full resolution (small
    fruit) it gives the model exactly the pixels of the whole frame."""
    c = clusters[0]
    image = cv2.imdecode(np.frombuffer(c["jpeg"], np.uint8), cv2.IMREAD_COLOR)
    small = cv2.resize(image, None, fx=0.3, fy=0.3, interpolation=cv2.INTER_AREA)
    fruits = [{"id": f["id"], "box": np.multiply(f["box"], 0.3).tolist()} for f in c["fruits"]]
    frame, moved, cb = framed(small, fruits)
    st = open_json(client, png(frame), moved, cluster_box=cb).json()
    s = store_of(client).get(st["session_id"])
    assert s.state.scale == 1.0  # crops under 56 px: nothing to scale down
    work = decode_working_image(s.image)
    assert work.shape[0] * work.shape[1] < frame.shape[0] * frame.shape[1] / 4
    # The same pixels; the boxes, shifted to the region's origin, round differently in float32
    # when the model reads them as fractions of its view.
    expected = {f["id"]: pytest.approx(f["score"], abs=1e-4) for f in st["fruits"]}
    assert stored_scores(client, st["session_id"]) == expected

    frame, moved, cb = framed(image, c["fruits"])  # fruit of 100 px and more: scaled down
    st = open_json(client, png(frame), moved, cluster_box=cb).json()
    s = store_of(client).get(st["session_id"])
    side = max(image.shape[:2]) * s.state.scale
    assert s.state.scale < 1 and max(decode_working_image(s.image).shape[:2]) <= side + 4


# --------------------------------------------------------------- item 3: history, step cap


def test_session_rows_grow_linearly_over_400_steps(clusters):
    """Every history entry embedded the whole answer, history included: quadratic growth.
    Now the doc grows by one flat entry a step, and each step's stored answer is one size."""
    c = clusters[1]
    settings = make_settings(session_steps_per_fruit=250, max_failures_per_fruit=1000)
    with TestClient(create_app(settings)) as tc:
        st = open_json(tc, c["jpeg"], c["fruits"][:2]).json()
        sid, sizes = st["session_id"], {0: store_of(tc).footprint(st["session_id"])}
        for step in range(400):
            r = harvest(tc, sid, st["next"], step, "failed")
            assert r.status_code == 200
            st = r.json()
            if step + 1 in (100, 200, 400):
                sizes[step + 1] = store_of(tc).footprint(sid)
    per_step = [
        (sizes[b]["doc"] - sizes[a]["doc"]) / (b - a) for a, b in ((0, 100), (100, 200), (200, 400))
    ]
    assert max(per_step) < 80 and max(per_step) - min(per_step) < 2, per_step
    assert sizes[400]["answer_rows"] == 401
    per_answer = sizes[400]["answers"] / 401
    assert per_answer < 1.1 * sizes[0]["answers"], (per_answer, sizes[0])
    assert sizes[400]["doc"] < 40_000


def test_steps_past_the_limit_are_409_and_change_nothing(clusters):
    c = clusters[1]
    settings = make_settings(max_failures_per_fruit=10)  # the step cap comes first here
    with TestClient(create_app(settings)) as tc:  # 4 steps per fruit
        st = open_json(tc, c["jpeg"], c["fruits"][:2]).json()
        sid, answers = st["session_id"], []
        for step in range(8):
            r = harvest(tc, sid, st["next"], step, "failed")
            answers.append(r.content)
            st = r.json()
        before = tc.get(f"/sessions/{sid}").json()
        refused(
            harvest(tc, sid, st["next"], 8, "failed"), 409, "session reached its limit of 8 steps"
        )
        refused(harvest(tc, sid, st["next"], 8), 409, "session reached its limit of 8 steps")
        assert tc.get(f"/sessions/{sid}").json() == before
        retry = harvest(tc, sid, before["history"][7]["fruit_id"], 7, "failed")
        assert retry.content == answers[7]  # an applied step still answers, byte for byte


# ---------------------------------------------------------------------- item 4: capacity


def test_full_store_is_503_with_retry_after_before_any_inference(clusters):
    c = clusters[0]
    with TestClient(create_app(make_settings(max_sessions=2, session_ttl_s=600))) as tc:
        for _ in range(2):
            assert open_json(tc, c["jpeg"], c["fruits"]).status_code == 201
        picker, ranked = tc.app.state.picker, []
        rank = picker.rank
        picker.rank = lambda *a: ranked.append(1) or rank(*a)
        r = open_json(tc, c["jpeg"], c["fruits"])
        refused(r, 503, "session store is full (2 sessions)")
        assert 590 <= int(r.headers["retry-after"]) <= 600
        assert ranked == [] and store_of(tc).count_live() == 2


def test_one_client_cannot_fill_the_store(tmp_path, clusters):
    """Two apps on one store file (as two workers), one per client address."""
    c, db = clusters[0], str(tmp_path / "s.db")
    settings = make_settings(session_db=db, max_sessions=10, max_sessions_per_client=2)
    with (
        TestClient(create_app(settings), client=("10.0.0.1", 5000)) as one,
        TestClient(create_app(settings), client=("10.0.0.2", 5000)) as two,
    ):
        opened = [open_json(one, c["jpeg"], c["fruits"]).json() for _ in range(2)]
        r = open_json(one, c["jpeg"], c["fruits"])
        refused(r, 429, "this client has 2 open sessions, as many as a client may")
        assert int(r.headers["retry-after"]) >= 1
        assert store_of(one).count_live() == 2
        assert open_json(two, c["jpeg"], c["fruits"]).status_code == 201
        assert one.delete(f"/sessions/{opened[0]['session_id']}").status_code == 204
        assert open_json(one, c["jpeg"], c["fruits"]).status_code == 201


# ------------------------------------------------------------- item 9: fruit across frames


def test_new_image_without_ids_is_422(client, clusters):
    """Boxes in another order without ids would silently give ids to other fruit."""
    c = clusters[0]
    st = open_json(client, c["jpeg"], [{"box": f["box"]} for f in c["fruits"]]).json()
    sid, nxt = st["session_id"], st["next"]
    rest = [{"box": f["box"]} for f in reversed(st["fruits"]) if f["id"] != nxt]
    r = harvest(client, sid, nxt, 0, image=b64(c["jpeg"]), fruits=rest)
    refused(r, 422, "fruits[0].id: required with a new image")
    assert client.get(f"/sessions/{sid}").json() == {**st, "timing_ms": None}


def test_new_image_leaving_fruit_out_is_422_naming_them(client, clusters):
    c = clusters[0]
    st = open_json(client, c["jpeg"], c["fruits"]).json()
    sid, nxt = st["session_id"], st["next"]
    rest = [f for f in c["fruits"] if f["id"] != nxt]
    r = harvest(client, sid, nxt, 0, image=b64(c["jpeg"]), fruits=rest[1:])
    refused(r, 422, f"fruits: missing from the new image: {rest[0]['id']!r}")
    r = harvest(client, sid, nxt, 0, image=b64(c["jpeg"]), fruits=[])
    left = ", ".join(repr(f) for f in st["order"] if f != nxt)
    refused(r, 422, f"fruits: missing from the new image: {left}")
    assert client.get(f"/sessions/{sid}").json() == {**st, "timing_ms": None}


def test_new_image_in_another_order_keeps_each_fruit_its_box(client, clusters):
    c = clusters[0]
    st = open_json(client, c["jpeg"], c["fruits"]).json()
    sid, nxt = st["session_id"], st["next"]
    moved = [
        {"id": f["id"], "box": np.add(f["box"], 2).tolist()}
        for f in reversed(c["fruits"])
        if f["id"] != nxt
    ]
    r = harvest(client, sid, nxt, 0, image=b64(c["jpeg"]), fruits=moved)
    assert r.status_code == 200
    boxes = {f["id"]: f["box"] for f in r.json()["fruits"]}
    assert boxes == {f["id"]: f["box"] for f in moved}


@pytest.mark.parametrize("last_frame", [{"fruits": []}, {}])
def test_photo_after_the_last_pick_finishes_the_session(client, clusters, last_frame):
    c = clusters[0]
    st = open_json(client, c["jpeg"], c["fruits"][:2]).json()
    sid = st["session_id"]
    st = harvest(client, sid, st["next"], 0).json()
    last = st["next"]
    r = harvest(client, sid, last, 1, image=b64(c["jpeg"]), **last_frame)
    assert r.status_code == 200
    done = r.json()
    assert done["done"] and done["next"] is None and done["remaining"] == 0
    assert done["harvested"][-1] == last and len(done["harvested"]) == 2
    assert store_of(client).footprint(sid)["image"] == 0  # nothing is ranked again


def test_photo_after_the_last_pick_is_still_checked(client, clusters):
    c = clusters[0]
    st = open_json(client, c["jpeg"], c["fruits"][:1]).json()
    sid, last = st["session_id"], st["next"]
    refused(
        harvest(client, sid, last, 0, image=b64(b"GIF89a...")), 415, "image must be JPEG or PNG"
    )
    r = harvest(client, sid, last, 0, image=b64(c["jpeg"]), fruits=c["fruits"][:1])
    refused(r, 422, f"fruits[0].id: {last!r} was just picked")
    assert client.get(f"/sessions/{sid}").json() == {**st, "timing_ms": None}


# ------------------------------------------------------------- item 13: Idempotency-Key


def test_same_idempotency_key_and_body_returns_the_first_session(client, clusters):
    c = clusters[2]
    key = {"Idempotency-Key": "robot-7/cluster-12"}
    live = store_of(client).count_live()
    first = open_json(client, c["jpeg"], c["fruits"], key)
    again = client.post(  # the same request as multipart: another boundary, the same body
        "/sessions",
        files={"image": ("c.jpg", c["jpeg"], "image/jpeg")},
        data={"fruits": json.dumps(c["fruits"])},
        headers=key,
    )
    assert first.status_code == again.status_code == 201
    assert again.content == first.content
    assert again.headers["idempotent-replayed"] == "true"
    assert "idempotent-replayed" not in first.headers
    assert store_of(client).count_live() == live + 1


def test_same_idempotency_key_with_another_body_is_409(client, clusters):
    c = clusters[2]
    key = {"Idempotency-Key": "reused-key"}
    st = open_json(client, c["jpeg"], c["fruits"], key).json()
    live = store_of(client).count_live()
    r = open_json(client, c["jpeg"], c["fruits"][:1], key)
    refused(r, 409, "Idempotency-Key was already used with another body")
    assert store_of(client).count_live() == live
    assert client.get(f"/sessions/{st['session_id']}").json() == {**st, "timing_ms": None}


@pytest.mark.parametrize("key", ["k" * 256, "two words", "\x7f"])
def test_odd_idempotency_key_is_422(client, clusters, key):
    c = clusters[2]
    live = store_of(client).count_live()
    r = open_json(client, c["jpeg"], c["fruits"], {"Idempotency-Key": key})
    refused(r, 422, "Idempotency-Key: expected 1 to 255 visible ASCII characters")
    assert store_of(client).count_live() == live


def test_idempotency_key_lives_as_long_as_its_session(tmp_path, clusters):
    c, db = clusters[2], str(tmp_path / "s.db")
    key = {"Idempotency-Key": "k-1"}
    settings = make_settings(session_db=db, max_sessions=2, session_ttl_s=0.5)
    with (
        TestClient(create_app(settings), client=("10.0.0.1", 1)) as one,
        TestClient(create_app(settings), client=("10.0.0.2", 1)) as two,
    ):
        sid = open_json(one, c["jpeg"], c["fruits"], key).json()["session_id"]
        other = open_json(two, c["jpeg"], c["fruits"], key).json()["session_id"]
        assert other != sid  # keys are per client
        refused(open_json(one, c["jpeg"], c["fruits"]), 503, "session store is full (2 sessions)")
        replay = open_json(one, c["jpeg"], c["fruits"], key)  # a full store still replays
        assert (replay.status_code, replay.json()["session_id"]) == (201, sid)
        time.sleep(0.6)
        assert open_json(one, c["jpeg"], c["fruits"], key).json()["session_id"] != sid


def test_client_retrying_a_lost_opening_opens_one_session(client, clusters):
    c = clusters[2]
    live = store_of(client).count_live()
    transport = LoseFirstAnswer(client._transport)  # the TestClient's own, into the app
    with Client("http://testserver", transport=transport, backoff_s=0.01) as robot:
        session = robot.open_session(c["jpeg"], c["fruits"])
    assert transport.lost == 1
    assert store_of(client).count_live() == live + 1
    assert client.get(f"/sessions/{session.id}").status_code == 200


# ----------------------------------------------------------------- item 7: odd step values


@pytest.mark.parametrize(
    ("step", "detail"),
    [
        ("²", "step: expected a non-negative integer"),
        ("٣", "step: expected a non-negative integer"),
        ("1" * 5000, "step: must be at most 2147483647"),
        (" 0", "step: expected a non-negative integer"),
    ],
)
def test_odd_form_step_is_422(client, clusters, step, detail):
    c = clusters[0]
    st = open_json(client, c["jpeg"], c["fruits"]).json()
    sid = st["session_id"]
    form = {"fruit_id": (None, st["next"]), "step": (None, step)}  # multipart text fields
    r = client.post(f"/sessions/{sid}/harvest", files=form)
    refused(r, 422, detail)
    assert client.get(f"/sessions/{sid}").json() == {**st, "timing_ms": None}


def test_odd_json_step_is_422(client, clusters):
    c = clusters[0]
    st = open_json(client, c["jpeg"], c["fruits"]).json()
    sid, nxt = st["session_id"], st["next"]
    refused(harvest(client, sid, nxt, 2**40), 422, "step: must be at most 2147483647")
    refused(harvest(client, sid, nxt, "²"), 422, "step: expected a non-negative integer")
    body = json.dumps({"fruit_id": nxt, "step": 0}).replace(": 0", ": " + "9" * 5000)
    r = client.post(
        f"/sessions/{sid}/harvest", content=body, headers={"content-type": "application/json"}
    )
    refused(r, 422, "body: invalid JSON")
    assert client.get(f"/sessions/{sid}").json() == {**st, "timing_ms": None}


# ------------------------------------------------------------------------- durability


def test_racing_reports_of_one_step_apply_it_once_with_one_answer(client, clusters):
    c = clusters[1]
    st = open_json(client, c["jpeg"], c["fruits"]).json()
    sid, nxt, picker = st["session_id"], st["next"], client.app.state.picker
    answers, errors = [], []

    def report():
        try:
            view = picker.harvest(sid, Report(nxt, 0, "picked"), time.perf_counter())
            answers.append(session_response(view).body.decode())
        except Exception as exc:  # collected and asserted below
            errors.append(repr(exc))

    threads = [threading.Thread(target=report) for _ in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == [] and len(set(answers)) == 1
    after = client.get(f"/sessions/{sid}").json()
    assert after["step"] == 1 and after["history"] == [
        {"step": 0, "fruit_id": nxt, "outcome": "picked"}
    ]
    again = harvest(client, sid, nxt, 0)
    assert json.loads(again.content) == json.loads(answers[0])


def test_store_written_before_this_format_continues(tmp_path, clusters):
    """A store of raw images and answers inside the history (the format before) opens; its
    sessions answer retries as they did, and continue."""
    c, db = clusters[0], tmp_path / "old.db"
    image = cv2.imdecode(np.frombuffer(c["jpeg"], np.uint8), cv2.IMREAD_COLOR)
    h, w = image.shape[:2]
    a, b = c["fruits"][0]["id"], c["fruits"][1]["id"]
    kept = {"session_id": "old", "step": 1, "order": [b, a], "note": "as answered then"}
    doc = {
        "scale": 1.0,
        "size": [w, h],
        "cluster_box": None,
        "fruits": {
            f["id"]: {"box": f["box"], "clipped": False, "failed": int(f["id"] == a), "score": 0.0}
            for f in c["fruits"][:2]
        },
        "remaining": [b, a],
        "harvested": [],
        "history": [{"step": 0, "fruit_id": a, "outcome": "failed", "response": kept}],
        "model": {"name": "glseqnet", "version": "old", "backend": "onnxruntime"},
    }
    raw = struct.pack(">4sII", b"BGR1", h, w) + image.tobytes()
    with sqlite3.connect(db) as con:
        con.execute(
            "CREATE TABLE sessions (id TEXT PRIMARY KEY, step INTEGER NOT NULL, "
            "expires REAL NOT NULL, doc TEXT NOT NULL, image BLOB NOT NULL)"
        )
        con.execute(
            "INSERT INTO sessions VALUES ('old', 1, ?, ?, ?)",
            (time.time() + 600, json.dumps(doc), raw),
        )
    settings = make_settings(session_db=str(db), session_image_format="png")
    with TestClient(create_app(settings)) as tc:
        assert tc.get("/sessions/old").json()["history"] == [
            {"step": 0, "fruit_id": a, "outcome": "failed"}
        ]
        assert harvest(tc, "old", a, 0, "failed").json() == kept
        r = harvest(tc, "old", b, 1)
        assert r.status_code == 200
        assert r.json()["order"] == [a] and r.json()["harvested"] == [b]
        assert store_of(tc).get("old").image.startswith(PNG_MAGIC)
