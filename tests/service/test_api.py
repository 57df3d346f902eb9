"""The HTTP API through TestClient, on the shipped weights: every route and error class."""

from __future__ import annotations

import base64
import json
import re
import struct
import zlib
from pathlib import Path

import cv2
import numpy as np
import pytest
from fastapi.testclient import TestClient

from export.evaluate import score_encoded
from export.synth import SynthParams, generate
from service.core.domain import Fruit
from service.core.harvest import repainted
from service.http.app import create_app
from service.runtime.decode import frame_cluster, grown_union
from service.runtime.ranker import Ranker
from tests.live import make_settings

ROOT = Path(__file__).resolve().parents[2]
WEIGHTS = ROOT / "weights"
REAL_CLUSTERS = ROOT.parent / "shared" / "real" / "tomato_plant" / "clusters.json"


@pytest.fixture(scope="module")
def clusters(tmp_path_factory):
    root = tmp_path_factory.mktemp("api_clusters")
    generate(root, clusters=4, seed=31, params=SynthParams(mature=(3, 6)), workers=1)
    out = []
    for cid in json.loads((root / "dataset.json").read_text())["clusters"]:
        ann = json.loads((root / cid / "annotations.json").read_text())
        st = ann["states"][0]
        out.append(
            {
                "jpeg": (root / cid / st["image"]).read_bytes(),
                "fruits": [{"id": f["id"], "box": f["box"]} for f in st["fruits"]],
                "path": root / cid / st["image"],
            }
        )
    return out


@pytest.fixture(scope="module")
def client():
    with TestClient(create_app(make_settings(max_fruits=8))) as c:
        yield c


def b64(data: bytes) -> str:
    return base64.b64encode(data).decode()


def rank_json(c, cluster, **extra):
    return c.post(
        "/rank", json={"image": b64(cluster["jpeg"]), "fruits": cluster["fruits"], **extra}
    )


def open_session(c, cluster):
    return c.post(
        "/sessions",
        files={"image": ("c.jpg", cluster["jpeg"], "image/jpeg")},
        data={"fruits": json.dumps(cluster["fruits"])},
    )


# ------------------------------------------------------------------------------------- /rank


def test_rank_json_returns_order_scores_and_timing(client, clusters):
    r = rank_json(client, clusters[0])
    assert r.status_code == 200
    body = r.json()
    ids = {f["id"] for f in clusters[0]["fruits"]}
    assert set(body["order"]) == ids and body["next"] == body["order"][0]
    assert [f["rank"] for f in body["fruits"]] == list(range(1, len(ids) + 1))
    scores = [f["score"] for f in body["fruits"]]
    assert scores == sorted(scores, reverse=True)
    assert body["model"]["backend"] == "onnxruntime"
    assert set(body["timing_ms"]) == {"decode", "preprocess", "inference", "total"}
    assert "inference;dur=" in r.headers["server-timing"]


def test_rank_multipart_equals_json(client, clusters):
    c = clusters[1]
    multi = client.post(
        "/rank",
        files={"image": ("c.jpg", c["jpeg"], "image/jpeg")},
        data={"fruits": json.dumps(c["fruits"])},
    )
    assert multi.status_code == 200
    assert multi.json()["order"] == rank_json(client, c).json()["order"]


def test_rank_matches_evaluate_path(client, clusters):
    """The service ranks exactly as export.evaluate's Ranker does on the same input."""
    ranker = Ranker.from_files(WEIGHTS / "glseqnet.onnx")
    for c in clusters:
        boxes = np.array([f["box"] for f in c["fruits"]])
        scores, _ = score_encoded(ranker, c["jpeg"], [f["id"] for f in c["fruits"]], boxes)
        expected = [c["fruits"][i]["id"] for i in np.argsort(-scores, kind="stable")]
        body = rank_json(client, c).json()
        assert body["order"] == expected
        served = {f["id"]: f["score"] for f in body["fruits"]}
        assert np.allclose([served[f["id"]] for f in c["fruits"]], scores, atol=1e-5)


def test_rank_without_ids_uses_indices(client, clusters):
    fruits = [{"box": f["box"]} for f in clusters[0]["fruits"]]
    body = client.post("/rank", json={"image": b64(clusters[0]["jpeg"]), "fruits": fruits}).json()
    assert sorted(body["order"]) == [str(i) for i in range(len(fruits))]


def test_rank_clips_partly_outside_box_and_says_so(client, clusters):
    c = clusters[0]
    fruits = [dict(f) for f in c["fruits"]]
    _, y1, x2, y2 = fruits[0]["box"]
    fruits[0]["box"] = [-30.0, y1, x2, y2]
    body = client.post("/rank", json={"image": b64(c["jpeg"]), "fruits": fruits}).json()
    clipped = {f["id"]: f for f in body["fruits"]}[fruits[0]["id"]]
    assert clipped["clipped"] is True and clipped["box"][0] == 0.0
    others = [f for f in body["fruits"] if f["id"] != fruits[0]["id"]]
    assert not any(f["clipped"] for f in others)


def test_rank_with_cluster_box_cuts_global_view(client, clusters):
    c = clusters[2]
    img = cv2.imdecode(np.frombuffer(c["jpeg"], np.uint8), cv2.IMREAD_COLOR)
    h, w = img.shape[:2]
    frame = np.zeros((h + 200, w + 300, 3), np.uint8)
    frame[100 : 100 + h, 150 : 150 + w] = img
    _, buf = cv2.imencode(".png", frame)
    fruits = [
        {
            "id": f["id"],
            "box": [f["box"][0] + 150, f["box"][1] + 100, f["box"][2] + 150, f["box"][3] + 100],
        }
        for f in c["fruits"]
    ]
    r = client.post(
        "/rank",
        json={
            "image": b64(buf.tobytes()),
            "fruits": fruits,
            "cluster_box": [150, 100, 150 + w, 100 + h],
        },
    )
    assert r.status_code == 200
    assert set(r.json()["order"]) == {f["id"] for f in c["fruits"]}


# --------------------------------------------------------------------- whole camera frames

CAMERA = (4000, 3000)  # a phone camera's frame, width x height
CAMERA_FRUIT_PX = 80  # its fruit, as issue 30 found them
# The frame's fruit boxes at an even offset, so preprocess's rounding of half pixels falls
# the same way in the frame as in the crop.
AT = (1800, 1400)
# A frame's scores against its crop's: the crop is cut out to whole, even pixels around the
# framed box, which lies at fractions of one, so its global view spans up to 2 px more of a
# 150 to 600 px cluster. Held to a share of the crop's score spread, since the scale of the
# scores is the model's: the weights fine-tuned on real photos (2026-12-24) spread a cluster's
# scores over 5 to 30 and moved them by up to 4.4 % of that (0234); the weights before moved
# them by at most 0.13 (with the whole frame as the global view, as before framing, up to 8.4
# off the crop's and 11 of 35 real orders changed).
FRAME_TOLERANCE = 0.08
BOX_MARGIN = 0.15  # the shipped card's box_margin (test_card_margin_is_the_one_frames_use)


def png_bytes(image: np.ndarray) -> bytes:
    return cv2.imencode(".png", image)[1].tobytes()


def post_png(c, image: np.ndarray, boxes: dict, path: str = "/rank", **fields):
    """``image`` as a PNG file part, ``boxes`` {id: box} as fruits, ``fields`` beside them
    (a string as it is, anything else as JSON)."""
    fruits = [{"id": k, "box": [float(v) for v in b]} for k, b in boxes.items()]
    extra = {k: v if isinstance(v, str) else json.dumps(v) for k, v in fields.items()}
    data = {"fruits": json.dumps(fruits), **extra}
    return c.post(path, files={"image": ("f.png", png_bytes(image), "image/png")}, data=data)


def camera_frame(photo: np.ndarray, boxes: dict, at=AT):
    """(frame, its boxes, crop, the crop's boxes) for a cluster photo and its fruit boxes:
    the photo scaled so its median fruit is 80 px and put at ``at`` in a black 4000 x 3000
    frame; the crop is the region the service frames there (``grown_union``, out to even
    pixels), and the frame keeps that region only (black around it: what the crop alone is
    letterboxed with, so that only the framing differs)."""
    b = np.array(list(boxes.values()), np.float64)
    s = CAMERA_FRUIT_PX / np.median(np.maximum(b[:, 2] - b[:, 0], b[:, 3] - b[:, 1]))
    small = cv2.resize(photo, None, fx=s, fy=s, interpolation=cv2.INTER_AREA)
    canvas = np.zeros((CAMERA[1], CAMERA[0], 3), np.uint8)
    canvas[at[1] : at[1] + small.shape[0], at[0] : at[0] + small.shape[1]] = small
    in_frame = np.add(b * s, [*at, *at])
    g = grown_union(in_frame, BOX_MARGIN)
    x0, y0 = (int(v) // 2 * 2 for v in np.floor(g[:2]))  # even, as the frame's offsets
    x1, y1 = (int(v) for v in np.ceil(g[2:]))
    frame = np.zeros_like(canvas)
    frame[y0:y1, x0:x1] = crop = canvas[y0:y1, x0:x1]
    in_crop = np.subtract(in_frame, [x0, y0, x0, y0])
    ids = list(boxes)
    return frame, dict(zip(ids, in_frame, strict=True)), crop, dict(zip(ids, in_crop, strict=True))


def scores_of(body) -> dict[str, float]:
    return {f["id"]: f["score"] for f in body["fruits"]}


def assert_frame_ranks_as_its_crop(client, cases, label: str) -> int:
    """Each (photo, boxes) as a camera frame without cluster_box and as its crop alone: the
    same order and scores within FRAME_TOLERANCE of the crop's score spread; the frame's
    answer names the box it was cut at. Prints the scores once (pytest -s). Returns the
    clusters compared."""
    compared = 0
    for name, photo, boxes in cases:
        frame, frame_boxes, crop, crop_boxes = camera_frame(photo, boxes)
        if frame_cluster(list(frame_boxes.values()), *CAMERA, BOX_MARGIN) is None:
            continue  # a fruit far larger than the median: not a frame by the rule
        whole, alone = post_png(client, frame, frame_boxes), post_png(client, crop, crop_boxes)
        assert whole.status_code == alone.status_code == 200, whole.text
        w, a = whole.json(), alone.json()
        assert "cluster_box" not in a  # the crop is a cluster photo
        want = frame_cluster(list(frame_boxes.values()), *CAMERA, BOX_MARGIN)
        assert w["cluster_box"] == pytest.approx(want.tolist(), abs=0.01)
        sw, sa = scores_of(w), scores_of(a)
        print(
            f"{label} {name}: frame {[round(sw[k], 3) for k in a['order']]} "
            f"crop {[round(sa[k], 3) for k in a['order']]} "
            f"max diff {max(abs(sw[k] - sa[k]) for k in sa):.4f}"
        )
        assert w["order"] == a["order"], name
        tolerance = FRAME_TOLERANCE * (max(sa.values()) - min(sa.values()))
        assert sw == {k: pytest.approx(v, abs=tolerance) for k, v in sa.items()}, name
        compared += 1
    return compared


def test_card_margin_is_the_one_frames_use():
    assert Ranker.from_files(WEIGHTS / "glseqnet.onnx").cfg.box_margin == BOX_MARGIN


def test_camera_frame_without_cluster_box_ranks_as_its_crop_synthetic(client, clusters):
    cases = []
    for i, c in enumerate(clusters):
        photo = cv2.imdecode(np.frombuffer(c["jpeg"], np.uint8), cv2.IMREAD_COLOR)
        cases.append((f"cluster {i}", photo, {f["id"]: f["box"] for f in c["fruits"]}))
    assert assert_frame_ranks_as_its_crop(client, cases, "synthetic") == len(clusters)


def test_camera_frame_without_cluster_box_ranks_as_its_crop_real(client):
    """Issue 30 item 3: the hand-annotated clusters of the real plant photos, each scaled to
    80 px fruit and put on a 4000 x 3000 frame, rank as their crops do."""
    if not REAL_CLUSTERS.is_file():
        pytest.skip("../shared/real is absent: real photos not available")
    probes = json.loads(REAL_CLUSTERS.read_text())["probes"]
    cases = []
    for p in probes:
        photo = cv2.imread(str(REAL_CLUSTERS.parent / p["image"]))
        cases.append((f"{p['image']} {p['crop']}", photo, {f["id"]: f["box"] for f in p["fruits"]}))
    assert assert_frame_ranks_as_its_crop(client, cases, "real") >= 30


def test_cluster_photo_is_not_reframed(client, clusters):
    """Fruit that fill the image: no cluster_box in the answer, and the scores of the whole
    image's global view, as before framing existed."""
    ranker = Ranker.from_files(WEIGHTS / "glseqnet.onnx")
    for c in clusters:
        fruits = [Fruit(f["id"], np.array(f["box"], np.float64)) for f in c["fruits"]]
        image, scale, cb, _ = ranker.load_cluster(c["jpeg"], fruits)
        assert cb is None
        want = ranker.score(image, np.stack([f.box for f in fruits]) * scale)
        body = rank_json(client, c).json()
        assert set(body) == {"order", "next", "fruits", "model", "image_frame", "timing_ms"}
        served = scores_of(body)
        assert [served[f.id] for f in fruits] == pytest.approx(want.tolist(), abs=1e-5)
        st = open_session(client, c).json()
        assert "cluster_box" not in st and scores_of(st) == pytest.approx(served, abs=1e-9)


def test_session_on_a_camera_frame_keeps_its_box_and_frames_a_new_photo_anew(client, clusters):
    """A session opened on a frame ranks as /rank does and names the same cluster_box; a
    pick without a photo keeps it (the stored image is that region); a new photo, taken
    with the camera moved, is framed anew around its own boxes, as /rank frames it."""
    c = clusters[0]
    photo = cv2.imdecode(np.frombuffer(c["jpeg"], np.uint8), cv2.IMREAD_COLOR)
    boxes = {f["id"]: f["box"] for f in c["fruits"]}
    frame, frame_boxes, _, _ = camera_frame(photo, boxes)
    ranked = post_png(client, frame, frame_boxes).json()
    st = post_png(client, frame, frame_boxes, "/sessions").json()
    assert st["cluster_box"] == ranked["cluster_box"] and st["order"] == ranked["order"]
    assert scores_of(st) == pytest.approx(scores_of(ranked), abs=1e-9)
    sid = st["session_id"]
    st = client.post(f"/sessions/{sid}/harvest", json={"fruit_id": st["next"], "step": 0}).json()
    assert st["cluster_box"] == ranked["cluster_box"]
    moved, moved_boxes, _, _ = camera_frame(photo, boxes, at=(600, 2000))
    pick = st["next"]
    rest = {k: moved_boxes[k] for k in st["order"] if k != pick}
    r = post_png(client, moved, rest, f"/sessions/{sid}/harvest", fruit_id=pick, step=1)
    assert r.status_code == 200, r.text
    after, alone = r.json(), post_png(client, moved, rest).json()
    assert after["cluster_box"] == alone["cluster_box"] != ranked["cluster_box"]
    assert after["order"] == alone["order"]
    assert scores_of(after) == pytest.approx(scores_of(alone), abs=1e-9)


def test_a_later_photo_of_an_odd_sized_image_without_fruits_is_taken(client, clusters):
    """A 4001 x 3000 JPEG of large fruit, decoded at an eighth of its size, keeps the size it
    was sent at: a later photo of that size needs no fruit boxes (it was refused as "another
    size", the size read back from the reduced decode being 4001 x 2995)."""
    c = clusters[0]
    photo = cv2.imdecode(np.frombuffer(c["jpeg"], np.uint8), cv2.IMREAD_COLOR)
    sx, sy = 4001 / photo.shape[1], 3000 / photo.shape[0]
    big = cv2.resize(photo, (4001, 3000), interpolation=cv2.INTER_LINEAR)
    jpeg = cv2.imencode(".jpg", big, [cv2.IMWRITE_JPEG_QUALITY, 95])[1].tobytes()
    boxes = [
        {"id": f["id"], "box": np.multiply(f["box"], [sx, sy, sx, sy]).tolist()}
        for f in c["fruits"]
    ]
    image = {"image": ("f.jpg", jpeg, "image/jpeg")}
    st = client.post("/sessions", files=image, data={"fruits": json.dumps(boxes)})
    assert st.status_code == 201, st.text
    sid, pick = st.json()["session_id"], st.json()["next"]
    r = client.post(f"/sessions/{sid}/harvest", files=image, data={"fruit_id": pick, "step": "0"})
    assert r.status_code == 200, r.text
    assert pick not in r.json()["order"] and len(r.json()["order"]) == len(boxes) - 1


def test_session_keeps_a_sent_cluster_box_for_a_later_photo(client, clusters):
    c = clusters[1]
    boxes = {f["id"]: f["box"] for f in c["fruits"]}
    image = cv2.imdecode(np.frombuffer(c["jpeg"], np.uint8), cv2.IMREAD_COLOR)
    h, w = image.shape[:2]
    sent = [0.0, 0.0, float(w), float(h - 10)]
    st = post_png(client, image, boxes, "/sessions", cluster_box=sent).json()
    assert st["cluster_box"] == sent
    rest = {k: boxes[k] for k in st["order"][1:]}
    sid = st["session_id"]
    r = post_png(client, image, rest, f"/sessions/{sid}/harvest", fruit_id=st["next"], step=0)
    assert r.status_code == 200 and r.json()["cluster_box"] == sent


# ------------------------------------------------------------------------------- bad input


def png_claiming(width: int, height: int) -> bytes:
    """A tiny PNG whose header declares a huge picture (decompression bomb)."""
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    chunk = b"IHDR" + ihdr
    data = b"\x89PNG\r\n\x1a\n" + struct.pack(">I", len(ihdr)) + chunk
    data += struct.pack(">I", zlib.crc32(chunk))
    idat = zlib.compress(b"\x00" * 64)
    data += (
        struct.pack(">I", len(idat))
        + b"IDAT"
        + idat
        + struct.pack(">I", zlib.crc32(b"IDAT" + idat))
    )
    return data + struct.pack(">I", 0) + b"IEND" + struct.pack(">I", zlib.crc32(b"IEND"))


BAD_BOXES = [
    ([0, 0, 0, 10], "fruits[0].box: must have positive width and height"),
    # A COCO [x, y, w, h] box sent as xyxy: its corners come out reversed.
    (
        [30, 30, 10, 40],
        "fruits[0].box: x2 < x1 or y2 < y1; if these are [x, y, w, h], send box_format=xywh",
    ),
    ([5000, 5000, 5100, 5100], "fruits[0].box: entirely outside the image"),
    ([1, 2, 3], "fruits[0].box: expected 4 numbers [x1, y1, x2, y2]"),
    (["a", 2, 3, 4], "fruits[0].box: expected 4 numbers [x1, y1, x2, y2]"),
]


@pytest.mark.parametrize(("box", "detail"), BAD_BOXES)
def test_rank_bad_box_is_422(client, clusters, box, detail):
    r = client.post(
        "/rank", json={"image": b64(clusters[0]["jpeg"]), "fruits": [{"id": "x", "box": box}]}
    )
    assert (r.status_code, r.json()["detail"]) == (422, detail)


@pytest.mark.parametrize("number", ["NaN", "Infinity", "-Infinity", "1e999"])
def test_rank_non_finite_box_is_422(client, clusters, number):
    image = b64(clusters[0]["jpeg"])
    body = f'{{"image": "{image}", "fruits": [{{"box": [{number}, 0, 10, 10]}}]}}'
    r = client.post("/rank", content=body, headers={"content-type": "application/json"})
    assert (r.status_code, r.json()["detail"]) == (422, "fruits[0].box: must be finite numbers")


def test_rank_fruit_count_limits_are_422(client, clusters):
    for fruits in ([], [{"box": [1, 1, 20, 20]}] * 9):
        r = client.post("/rank", json={"image": b64(clusters[0]["jpeg"]), "fruits": fruits})
        assert (r.status_code, r.json()["detail"]) == (422, "fruits: expected 1 to 8 fruits")


def test_rank_duplicate_ids_are_422(client, clusters):
    fruits = [{"id": "a", "box": [1, 1, 20, 20]}, {"id": "a", "box": [30, 30, 50, 50]}]
    r = client.post("/rank", json={"image": b64(clusters[0]["jpeg"]), "fruits": fruits})
    assert (r.status_code, r.json()["detail"]) == (422, "fruits: duplicate id 'a'")


@pytest.mark.parametrize(
    ("make", "status", "detail"),
    [
        (lambda j: j[: len(j) // 2], 422, "image is corrupt or truncated"),
        (lambda j: j[:4] + b"\x00" * 200 + j[204:], 422, "image is corrupt or truncated"),
        (lambda j: b"GIF89a" + j[6:], 415, "image must be JPEG or PNG"),
        (
            lambda j: cv2.imencode(".png", np.zeros((40, 40, 3), np.uint8))[1].tobytes()[:-20],
            422,
            "image is corrupt or truncated",
        ),
        (lambda j: png_claiming(100_000, 100_000), 413, "image exceeds 16777216 pixels"),
        (lambda j: b"", 422, "image must be a non-empty base64 string"),
    ],
)
def test_rank_bad_image(client, clusters, make, status, detail):
    data = make(clusters[0]["jpeg"])
    r = client.post("/rank", json={"image": b64(data), "fruits": clusters[0]["fruits"]})
    assert (r.status_code, r.json()["detail"]) == (status, detail)


def test_rank_bad_base64_json_and_type(client, clusters):
    fruits = clusters[0]["fruits"]
    r = client.post("/rank", json={"image": "not base64 !!", "fruits": fruits})
    assert (r.status_code, r.json()["detail"]) == (422, "image is not valid base64")
    r = client.post("/rank", content=b"{nope", headers={"content-type": "application/json"})
    assert (r.status_code, r.json()["detail"]) == (422, "body: invalid JSON")
    r = client.post("/rank", content=b"x", headers={"content-type": "text/plain"})
    assert r.status_code == 415
    r = client.post(
        "/rank",
        files={"image": ("c.jpg", clusters[0]["jpeg"], "image/jpeg")},
        data={"fruits": "[{"},
    )
    assert (r.status_code, r.json()["detail"]) == (422, "fruits: invalid JSON")
    r = client.post("/rank", json={"image": b64(clusters[0]["jpeg"])})
    assert (r.status_code, r.json()["detail"]) == (422, "fruits: required")


def test_body_over_limit_is_413():
    with TestClient(create_app(make_settings(max_body_bytes=8192))) as c:
        r = c.post("/rank", content=b"x" * 10_000, headers={"content-type": "application/json"})
        assert (r.status_code, r.json()["detail"]) == (413, "request body exceeds 8192 bytes")
        assert c.get("/healthz").status_code == 200


def test_image_over_byte_limit_is_413(clusters):
    with TestClient(create_app(make_settings(max_image_bytes=2048))) as c:
        r = rank_json(c, clusters[0])
        assert (r.status_code, r.json()["detail"]) == (413, "image exceeds 2048 bytes")


def test_json_body_over_its_limit_is_413_declared_or_streamed():
    """A JSON body is refused from its Content-Length, and a chunked one (no length) once
    more than the limit has come, with the same message; the service answers on."""
    too_big = (413, "JSON body exceeds 4096 bytes: send the image as multipart")
    json_type = {"content-type": "application/json"}
    with TestClient(create_app(make_settings(max_json_bytes=4096))) as c:
        r = c.post("/rank", content=b'{"fruits": ' + b" " * 5000 + b"}", headers=json_type)
        assert (r.status_code, r.json()["detail"]) == too_big
        chunks = iter([b'{"fruits": ', b" " * 3000, b" " * 3000, b"}"])
        r = c.post("/rank", content=chunks, headers=json_type)
        assert "content-length" not in r.request.headers
        assert (r.status_code, r.json()["detail"]) == too_big
        r = c.post("/rank", content=iter([b'{"fruits": []', b" " * 3000, b"}"]), headers=json_type)
        assert (r.status_code, r.json()["detail"]) == (422, "image: required")
        assert c.get("/healthz").status_code == 200


def test_multipart_text_field_over_its_limit_is_413_while_a_larger_image_file_is_ranked(clusters):
    """A fruits field is gathered in memory and decoded on the event loop, so it is bounded
    (GLSEQ_MAX_FIELD_BYTES); the image, a file part, is not held to that bound."""
    cluster = clusters[0]
    assert len(cluster["jpeg"]) > 2048
    with TestClient(create_app(make_settings(max_field_bytes=2048))) as c:
        image = {"image": ("c.jpg", cluster["jpeg"], "image/jpeg")}
        r = c.post("/rank", files=image, data={"fruits": json.dumps(cluster["fruits"])})
        assert r.status_code == 200, r.text
        padded = json.dumps(cluster["fruits"]) + " " * 2048
        r = c.post("/rank", files=image, data={"fruits": padded})
        assert (r.status_code, r.json()["detail"]) == (
            413,
            "multipart field exceeds 2048 bytes (send the image as a file part)",
        )
        assert c.get("/healthz").status_code == 200


# ---------------------------------------------------------------------------------- sessions


def test_session_open_harvest_to_the_end(client, clusters):
    c = clusters[0]
    r = open_session(client, c)
    assert r.status_code == 201
    st = r.json()
    assert st["step"] == 0 and st["harvested"] == [] and st["remaining"] == len(c["fruits"])
    assert st["next"] == st["order"][0] and st["expires_at"] > 0 and st["uncovered"] == []
    sid = st["session_id"]
    assert len(sid) >= 22  # 128 random bits, URL-safe base64
    boxes = {f["id"]: f["box"] for f in st["fruits"]}
    picked = []
    while st["next"] is not None:
        nxt = st["next"]
        touches = [k for k in st["order"][1:] if repainted(boxes[k], boxes[nxt])]
        assert st["next_touches"] == touches
        r = client.post(f"/sessions/{sid}/harvest", json={"fruit_id": nxt, "step": st["step"]})
        assert r.status_code == 200
        st = r.json()
        picked.append(nxt)
        assert nxt not in st["order"] and st["harvested"] == picked
        # Named: the fruit left that painting a picked one out reached (no new image was sent).
        met = [k for k in st["order"] if any(repainted(boxes[k], boxes[p]) for p in picked)]
        assert st["uncovered"] == met
    assert st["done"] and st["remaining"] == 0 and len(picked) == len(c["fruits"])
    assert client.get(f"/sessions/{sid}").json()["harvested"] == picked
    r = client.post(f"/sessions/{sid}/harvest", json={"fruit_id": picked[0], "step": st["step"]})
    assert (r.status_code, r.json()["detail"]) == (409, "nothing left to harvest")


def test_session_retry_same_step_returns_same_answer(client, clusters):
    st = open_session(client, clusters[1]).json()
    sid, nxt = st["session_id"], st["next"]
    first = client.post(f"/sessions/{sid}/harvest", json={"fruit_id": nxt, "step": 0})
    again = client.post(f"/sessions/{sid}/harvest", json={"fruit_id": nxt, "step": 0})
    assert first.status_code == again.status_code == 200
    assert again.json() == first.json()
    assert client.get(f"/sessions/{sid}").json()["step"] == 1
    other = next(f for f in first.json()["order"])
    r = client.post(f"/sessions/{sid}/harvest", json={"fruit_id": other, "step": 0})
    assert r.status_code == 409
    assert r.json()["detail"] == f"step 0 was already applied to fruit {nxt!r} (picked)"
    r = client.post(f"/sessions/{sid}/harvest", json={"fruit_id": other, "step": 5})
    assert (r.status_code, r.json()["detail"]) == (
        409,
        "step 5 is ahead of the session, which is at step 1",
    )


def test_session_unknown_fruit_is_422_and_changes_nothing(client, clusters):
    st = open_session(client, clusters[1]).json()
    sid = st["session_id"]
    r = client.post(f"/sessions/{sid}/harvest", json={"fruit_id": "nope", "step": 0})
    assert (r.status_code, r.json()["detail"]) == (422, "fruit_id: 'nope' is not on the cluster")
    after = client.get(f"/sessions/{sid}").json()
    assert after["step"] == 0 and after["order"] == st["order"]


def test_session_failed_pick_moves_fruit_behind(client, clusters):
    st = open_session(client, clusters[2]).json()
    sid, first = st["session_id"], st["next"]
    r = client.post(
        f"/sessions/{sid}/harvest", json={"fruit_id": first, "step": 0, "outcome": "failed"}
    )
    st2 = r.json()
    assert st2["order"][-1] == first and st2["order"][:-1] == st["order"][1:]
    assert {f["id"]: f["failed_picks"] for f in st2["fruits"]}[first] == 1
    assert st2["harvested"] == [] and st2["remaining"] == st["remaining"]
    assert st2["history"] == [{"step": 0, "fruit_id": first, "outcome": "failed"}]


def test_session_harvest_with_new_image_reranks_on_it(client, clusters):
    c = clusters[3]
    st = open_session(client, c).json()
    sid, nxt = st["session_id"], st["next"]
    rest = [f for f in c["fruits"] if f["id"] != nxt]
    r = client.post(
        f"/sessions/{sid}/harvest",
        files={"image": ("n.jpg", c["jpeg"], "image/jpeg")},
        data={"fruit_id": nxt, "step": "0", "fruits": json.dumps(rest)},
    )
    assert r.status_code == 200
    body = r.json()
    expected = rank_json(client, {"jpeg": c["jpeg"], "fruits": rest}).json()["order"]
    assert body["order"] == expected and body["harvested"] == [nxt]


def test_session_get_delete_and_unknown(client, clusters):
    sid = open_session(client, clusters[0]).json()["session_id"]
    assert client.get(f"/sessions/{sid}").status_code == 200
    assert client.delete(f"/sessions/{sid}").status_code == 204
    r = client.get(f"/sessions/{sid}")
    assert (r.status_code, r.json()["detail"]) == (404, f"session {sid} not found")
    r = client.post("/sessions/zzz/harvest", json={"fruit_id": "a", "step": 0})
    assert (r.status_code, r.json()["detail"]) == (404, "session zzz not found")


def test_session_expired_is_404_saying_expired(clusters):
    with TestClient(create_app(make_settings(session_ttl_s=0.05))) as c:
        sid = open_session(c, clusters[0]).json()["session_id"]
        import time

        time.sleep(0.1)
        r = c.get(f"/sessions/{sid}")
        assert (r.status_code, r.json()["detail"]) == (404, f"session {sid} expired")


def test_session_store_full_is_503(clusters):
    with TestClient(create_app(make_settings(max_sessions=2))) as c:
        assert open_session(c, clusters[0]).status_code == 201
        assert open_session(c, clusters[0]).status_code == 201
        r = open_session(c, clusters[0])
        assert (r.status_code, r.json()["detail"]) == (503, "session store is full (2 sessions)")


def test_session_bad_harvest_fields(client, clusters):
    sid = open_session(client, clusters[0]).json()["session_id"]
    r = client.post(f"/sessions/{sid}/harvest", json={"fruit_id": "a", "step": -1})
    assert (r.status_code, r.json()["detail"]) == (422, "step: expected a non-negative integer")
    r = client.post(f"/sessions/{sid}/harvest", json={"fruit_id": "a", "step": 0, "outcome": "x"})
    assert (r.status_code, r.json()["detail"]) == (
        422,
        "outcome: expected 'picked', 'failed' or 'skipped'",
    )
    assert client.get(f"/sessions/{sid}").json()["step"] == 0


def test_session_skips_a_fruit_that_keeps_failing_and_ends(client, clusters):
    st = open_session(client, clusters[2]).json()
    sid, fruits = st["session_id"], len(st["order"])
    while st["next"] is not None:  # a robot whose every pick fails
        r = client.post(
            f"/sessions/{sid}/harvest",
            json={"fruit_id": st["next"], "step": st["step"], "outcome": "failed"},
        )
        assert r.status_code == 200, r.text
        st = r.json()
    assert st["step"] == 3 * fruits and st["done"]  # GLSEQ_MAX_FAILURES_PER_FRUIT's default
    assert sorted(st["skipped"]) == sorted(open_session(client, clusters[2]).json()["order"])
    assert st["harvested"] == [] and {h["outcome"] for h in st["history"]} == {"failed"}


def test_session_skipped_outcome_leaves_the_order(client, clusters):
    st = open_session(client, clusters[3]).json()
    sid, first = st["session_id"], st["next"]
    r = client.post(
        f"/sessions/{sid}/harvest", json={"fruit_id": first, "step": 0, "outcome": "skipped"}
    )
    after = r.json()
    assert r.status_code == 200 and after["order"] == st["order"][1:]
    assert after["skipped"] == [first] and after["harvested"] == []
    assert after["history"] == [{"step": 0, "fruit_id": first, "outcome": "skipped"}]
    assert client.get(f"/sessions/{sid}").json()["skipped"] == [first]
    r = client.post(f"/sessions/{sid}/harvest", json={"fruit_id": first, "step": 1})
    assert (r.status_code, r.json()["detail"]) == (422, f"fruit_id: {first!r} was skipped")


# ----------------------------------------------------------------------------- operations


def test_health_ready_model_metrics_openapi(client, clusters):
    assert client.get("/healthz").json() == {"status": "ok"}
    assert client.get("/readyz").json() == {"status": "ready"}
    card = client.get("/model").json()
    assert card["backend"] == "onnxruntime" and card["preprocess"]["global_size"] == 112
    assert card["lanes"] == 3  # GLSEQ_LANES's default
    rank_json(client, clusters[0])
    text = client.get("/metrics").text
    assert 'glseq_requests_total{method="POST",route="/rank",status="200"}' in text
    assert "glseq_stage_seconds_bucket" in text and "glseq_active_sessions" in text
    spec = client.get("/openapi.json").json()
    body = spec["paths"]["/rank"]["post"]["requestBody"]["content"]
    assert {"application/json", "multipart/form-data"} <= set(body)
    assert client.get("/docs").status_code == 200


def test_missing_model_stops_start_with_one_line(tmp_path):
    import subprocess
    import sys

    env = {"GLSEQ_MODEL_PATH": str(tmp_path / "missing.onnx"), "PATH": "/usr/bin:/bin"}
    p = subprocess.run(
        [sys.executable, "-m", "service", "--port", "1"],
        capture_output=True,
        text=True,
        env=env,
        cwd=Path(__file__).resolve().parents[2],
        timeout=60,
    )
    assert p.returncode == 2
    assert p.stderr.strip().splitlines() == [
        "glseqnet: configuration error: GLSEQ_MODEL_PATH: "
        f"model file {tmp_path / 'missing.onnx'} does not exist"
    ]


def test_rank_render_png_draws_the_ranking(client, clusters):
    c = clusters[0]
    r = client.post(
        "/rank?render=png",
        files={"image": ("c.jpg", c["jpeg"], "image/jpeg")},
        data={"fruits": json.dumps(c["fruits"])},
    )
    assert r.status_code == 200 and r.headers["content-type"] == "image/png"
    drawn = cv2.imdecode(np.frombuffer(r.content, np.uint8), cv2.IMREAD_COLOR)
    plain = cv2.imdecode(np.frombuffer(c["jpeg"], np.uint8), cv2.IMREAD_COLOR)
    scale = drawn.shape[1] / plain.shape[1]  # drawn on the image as decoded for the model
    # A reduced JPEG decode rounds odd sides up: 1/2, 1/4 or 1/8 of the side, plus under 1 px.
    assert any(abs(drawn.shape[1] - plain.shape[1] * f) < 1 for f in (1, 0.5, 0.25, 0.125))
    first = rank_json(client, c).json()["fruits"][0]["box"]
    x1, y1 = round(first[0] * scale), round(first[1] * scale)
    assert tuple(drawn[y1, x1 + 3]) == (0, 230, 255)  # the yellow box of the first pick


def test_render_of_a_camera_frame_is_capped_at_1600_px(client, clusters):
    """Issue 30 item 5: a 4000 x 3000 frame is drawn at 1600 x 1200 (GLSEQ_RENDER_MAX_SIDE),
    as PNG or, with render=jpeg, as JPEG."""
    photo = cv2.imdecode(np.frombuffer(clusters[0]["jpeg"], np.uint8), cv2.IMREAD_COLOR)
    frame, boxes, _, _ = camera_frame(photo, {f["id"]: f["box"] for f in clusters[0]["fruits"]})
    for render, media in (("png", "image/png"), ("jpeg", "image/jpeg")):
        r = post_png(client, frame, boxes, f"/rank?render={render}")
        assert (r.status_code, r.headers["content-type"]) == (200, media)
        drawn = cv2.imdecode(np.frombuffer(r.content, np.uint8), cv2.IMREAD_COLOR)
        assert drawn.shape == (1200, 1600, 3)
        print(f"render={render} of a 4000x3000 frame: {len(r.content) / 1e3:.0f} KB")


def test_render_unknown_value_is_422(client, clusters):
    r = client.post("/rank?render=gif", json={"image": b64(clusters[0]["jpeg"]), "fruits": []})
    assert (r.status_code, r.json()["detail"]) == (
        422,
        "query.render: Input should be 'json', 'png' or 'jpeg'",
    )


def test_render_max_side_is_a_setting(monkeypatch):
    monkeypatch.setenv("GLSEQ_RENDER_MAX_SIDE", "800")
    assert make_settings().limits().render_max_side == 800
    monkeypatch.setenv("GLSEQ_RENDER_MAX_SIDE", "10")
    with pytest.raises(ValueError, match="render_max_side"):
        make_settings()


def test_torchscript_backend_serves_the_same_order(clusters):
    settings = make_settings(backend="torchscript")
    with TestClient(create_app(settings)) as c:
        body = rank_json(c, clusters[0]).json()
        assert body["model"]["backend"] == "torchscript"
    with TestClient(create_app(make_settings())) as c:
        assert rank_json(c, clusters[0]).json()["order"] == body["order"]


# ------------------------------------------------------------------------ OpenAPI and /docs


def examples_of(spec: dict) -> list[tuple[str, dict]]:
    """(path, example) of every JSON request example the document gives."""
    out = []
    for path, item in spec["paths"].items():
        for op in item.values():
            media = op.get("requestBody", {}).get("content", {}).get("application/json")
            if media is None:
                continue
            schema = resolve(spec, media["schema"])
            out += [(path, ex) for ex in schema.get("examples", [])]
            out += [(path, ex["value"]) for ex in media.get("examples", {}).values()]
    return out


def resolve(spec: dict, node: dict) -> dict:
    ref = node.get("$ref")
    if ref is None:
        return node
    assert ref.startswith("#/"), ref
    node = spec
    for part in ref[2:].split("/"):
        node = node[part]
    return node


def test_every_openapi_example_is_a_request_that_succeeds(client):
    spec = client.get("/openapi.json").json()
    examples = examples_of(spec)
    assert {p for p, _ in examples} == {"/rank", "/sessions", "/sessions/{session_id}/harvest"}
    assert len(examples) >= 16  # per box_format and Detection2D, for /rank and /sessions
    for path, example in examples:
        if "{session_id}" in path:  # a harvest report: of a session opened for it
            opened = client.post("/sessions", json=examples[0][1]).json()
            path = path.format(session_id=opened["session_id"])
        r = client.post(path, json=example)
        assert r.status_code in (200, 201), (path, example, r.text)


def test_every_openapi_reference_resolves(client):
    spec = client.get("/openapi.json").json()
    text = json.dumps(spec)
    refs = set(re.findall(r'"\$ref": "([^"]+)"', text))
    assert "#/components/schemas/FruitIn" in refs
    for ref in refs:
        assert resolve(spec, {"$ref": ref}), ref


@pytest.mark.parametrize("page", ["/docs", "/redoc"])
def test_docs_load_nothing_from_another_host(client, page):
    r = client.get(page)
    assert r.status_code == 200
    assert re.findall(r"(?:https?:)?//[\w.-]+", r.text) == []
    assets = re.findall(r"""(?:src|href)=["']?([^"' >]+)""", r.text)
    assert any(a.endswith(".js") for a in assets), assets
    for asset in assets:
        assert asset.startswith("/docs/assets/"), asset
        assert client.get(asset).status_code == 200, asset
    assert client.get("/docs/assets/../config.py").status_code == 404
