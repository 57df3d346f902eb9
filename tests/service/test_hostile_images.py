"""Hostile and odd images and request bodies (issue 12, image input and parsing): EXIF
orientation, truncated and padded files, base64 forms, absurd aspect ratios, huge numbers,
deep nesting, tiny boxes, and an XML bomb in a CVAT import. Every refusal is checked by its
status and its exact message; the tall image's memory is measured in a fresh process."""

from __future__ import annotations

import base64
import itertools
import json
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest
from fastapi.testclient import TestClient

from service.http.app import create_app
from service.runtime.decode import decode_image
from service.runtime.preprocess import crop_global
from tests.live import (
    BASE64_FORMS,
    BASE64_GARBAGE,
    MOTION_VIDEO,
    base64_ready,
    cut_with_end,
    make_settings,
    png_cut_in_idat,
    png_missing_idat,
    stored_for,
    synth_clusters,
    with_exif,
)

ROOT = Path(__file__).resolve().parents[2]
WEIGHTS = ROOT / "weights"
CORRUPT = "image is corrupt or truncated"
TALL_RSS_CEILING_MB = 300  # one request with the 512 x 32768 black PNG (3.45 GB before)


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    """One synthetic cluster: (BGR image as displayed, fruits [{id, box}])."""
    (cluster,) = synth_clusters(tmp_path_factory.mktemp("hostile_scene"), 1, 7, (4, 6))
    image = cv2.imdecode(np.frombuffer(cluster["jpeg"], np.uint8), cv2.IMREAD_COLOR)
    return image, cluster["fruits"]


@pytest.fixture(scope="module")
def client():
    with TestClient(create_app(make_settings())) as c:
        yield c


def jpeg(image: np.ndarray, *params: int) -> bytes:
    return cv2.imencode(".jpg", image, [cv2.IMWRITE_JPEG_QUALITY, 95, *params])[1].tobytes()


def png(image: np.ndarray) -> bytes:
    return cv2.imencode(".png", image)[1].tobytes()


def rank(c, data: bytes, fruits, **extra):
    """POST /rank as multipart; ``fruits`` a list, or the form field's text as sent."""
    text = fruits if isinstance(fruits, str) else json.dumps(fruits)
    return c.post(
        "/rank",
        files={"image": ("c.img", data, "application/octet-stream")},
        data={"fruits": text, **extra},
    )


def rank_b64(c, text: str, fruits):
    return c.post("/rank", json={"image": text, "fruits": fruits})


def refused(r) -> tuple[int, str]:
    return r.status_code, r.json()["detail"]


# --------------------------------------------------------------------------- EXIF orientation


@pytest.mark.parametrize("encode", [png, jpeg], ids=["png", "jpeg"])
def test_rank_same_for_all_eight_exif_orientations(client, scene, encode):
    """The same scene stored eight ways, each with the EXIF orientation that shows it upright,
    and boxes drawn on the upright picture: one ranking. Lossless PNG gives equal scores;
    JPEG, whose 8x8 blocks fall elsewhere on a turned picture, moves each score by under 1 %
    of the scores' spread, so only fruit that close may trade places."""
    image, fruits = scene
    answers = []
    for o in range(1, 9):
        data = with_exif(encode(np.ascontiguousarray(stored_for(image, o))), o)
        r = rank(client, data, fruits)
        assert r.status_code == 200, (o, r.text)
        assert r.json()["image_frame"] == "exif-oriented"
        answers.append(r.json())
    ids = [f["id"] for f in fruits]
    scores = np.array(
        [[{f["id"]: f["score"] for f in a["fruits"]}[i] for i in ids] for a in answers]
    )
    if encode is png:
        assert np.allclose(scores, scores[0], atol=1e-6)
    tol = 0.01 * np.ptp(scores[0])
    assert np.abs(scores - scores[0]).max() < tol, scores
    for a, s in zip(answers, scores, strict=True):
        rank_of = {fid: k for k, fid in enumerate(a["order"])}
        for i, j in itertools.combinations(range(len(ids)), 2):
            if abs(scores[0][i] - scores[0][j]) >= 2 * tol:  # apart: the same order every time
                first = (scores[0][i] > scores[0][j]) == (rank_of[ids[i]] < rank_of[ids[j]])
                assert first, (a["order"], s)


@pytest.mark.parametrize("o", range(1, 9))
@pytest.mark.parametrize("encode", [png, jpeg], ids=["png", "jpeg"])
def test_decode_applies_orientation_as_training_does(scene, encode, o):
    """The service's decoder gives the pixels OpenCV's IMREAD_COLOR gives, which training
    (export.train) and the dataset tools read with."""
    data = with_exif(encode(np.ascontiguousarray(stored_for(scene[0], o))), o)
    ours = decode_image(data, 1 << 30, 1 << 30)
    assert np.array_equal(ours, cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR))
    assert ours.shape == scene[0].shape


def test_dataset_check_flags_a_size_turned_by_exif(tiny_dataset, tmp_path):
    import shutil

    from export.dataset import check

    root = tmp_path / "turned"
    shutil.copytree(tiny_dataset, root)
    cid = json.loads((root / "dataset.json").read_text())["clusters"][0]
    st = json.loads((root / cid / "annotations.json").read_text())["states"][0]
    path = root / cid / st["image"]
    path.write_bytes(with_exif(path.read_bytes(), 6))  # annotated on the stored pixels
    w, h = st["width"], st["height"]
    want = (
        f"{root / cid / 'annotations.json'}: states[0]: size {w}x{h} differs from the image's "
        f"{h}x{w}: its EXIF orientation turns it, boxes must be in the turned frame"
    )
    assert want in check(root)


# ----------------------------------------------------------------- truncated and padded files


@pytest.mark.parametrize(
    "params",
    [(), (cv2.IMWRITE_JPEG_PROGRESSIVE, 1), (cv2.IMWRITE_JPEG_RST_INTERVAL, 4)],
    ids=["baseline", "progressive", "restarts"],
)
def test_half_a_jpeg_with_an_end_marker_is_422(client, scene, params):
    data = jpeg(scene[0], *params)
    r = rank(client, cut_with_end(data, len(data) // 2), scene[1])
    assert refused(r) == (422, CORRUPT)


def test_jpeg_cut_at_a_restart_marker_is_422(client, scene):
    """A cut just before a restart marker leaves every restart interval whole: the count of
    restart markers tells it."""
    data = jpeg(scene[0], cv2.IMWRITE_JPEG_RST_INTERVAL, 2)
    at = data.index(b"\xff\xd3", len(data) // 2)
    assert refused(rank(client, cut_with_end(data, at), scene[1])) == (422, CORRUPT)


def test_jpeg_with_data_after_its_end_marker_is_ranked(client, scene):
    """Motion photos append a video after the JPEG's end marker."""
    data = jpeg(scene[0])
    plain, padded = rank(client, data, scene[1]), rank(client, data + MOTION_VIDEO, scene[1])
    assert padded.status_code == 200
    assert padded.json()["fruits"] == plain.json()["fruits"]


def test_png_cut_inside_idat_with_iend_appended_is_422(client, scene):
    r = rank(client, png_cut_in_idat(png(scene[0])), scene[1])
    assert refused(r) == (422, CORRUPT)


def test_png_missing_its_last_idat_chunks_is_422(client, scene):
    """Whole chunks, too little image data: the chunk walk passes, libpng refuses."""
    data = png_missing_idat(png(scene[0]))
    assert refused(rank(client, data, scene[1])) == (422, CORRUPT)


def test_png_with_data_after_iend_is_ranked(client, scene):
    data = png(scene[0])
    plain, padded = rank(client, data, scene[1]), rank(client, data + b"trailer" * 100, scene[1])
    assert padded.status_code == 200
    assert padded.json()["fruits"] == plain.json()["fruits"]


# ---------------------------------------------------------------------------------- base64


@pytest.mark.parametrize("form", list(BASE64_FORMS.values()), ids=list(BASE64_FORMS))
def test_common_base64_forms_are_accepted(client, scene, form):
    data = base64_ready(png(scene[0]))
    assert b"-" in base64.urlsafe_b64encode(data) and b"_" in base64.urlsafe_b64encode(data)
    plain = rank(client, data, scene[1])
    r = rank_b64(client, form(data), scene[1])
    assert r.status_code == 200, r.text
    assert r.json()["fruits"] == plain.json()["fruits"]


@pytest.mark.parametrize("text", BASE64_GARBAGE)
def test_base64_garbage_is_422(client, scene, text):
    assert refused(rank_b64(client, text, scene[1])) == (422, "image is not valid base64")


# ----------------------------------------------------------------------------- aspect ratio


def black_png(width: int, height: int) -> bytes:
    return png(np.zeros((height, width, 3), np.uint8))


@pytest.mark.parametrize(("w", "h"), [(512, 32768), (64, 262144), (32768, 512)])
def test_absurd_aspect_ratio_is_422(client, w, h):
    r = rank(client, black_png(w, h), [{"id": "a", "box": [10, 10, 40, 40]}])
    assert refused(r) == (422, "image aspect ratio exceeds 8:1")


def test_aspect_limit_is_configurable_and_tall_images_then_rank():
    with TestClient(create_app(make_settings(max_image_aspect=5000, warmup_runs=1))) as c:
        for w, h in [(512, 32768), (64, 262144)]:
            r = rank(c, black_png(w, h), [{"id": "a", "box": [10, 10, 40, 40]}])
            assert r.status_code == 200, (w, h, r.text)
        r = rank(c, black_png(16, 262144), [{"id": "a", "box": [2, 10, 12, 40]}])
        assert refused(r) == (422, "image aspect ratio exceeds 5000:1")


def test_global_view_of_a_tall_image_matches_padding_first():
    """Past the padding budget the in-image part is resized first: the same picture as
    padding the whole square, to within half an output pixel at the edges."""
    image = np.full((2048, 64, 3), 200, np.uint8)
    image[:, :8] = 40
    got = crop_global(image, 112)
    want = cv2.resize(
        cv2.copyMakeBorder(image, 0, 0, 992, 992, cv2.BORDER_CONSTANT, value=0),
        (112, 112),
        interpolation=cv2.INTER_AREA,
    )
    assert got.shape == (112, 112, 3)
    assert np.abs(got.astype(int) - want).max(axis=0).max(axis=1).tolist().count(0) >= 106
    assert np.all(got[:, :54] == 0) and np.all(got[:, 58:] == 0)


TALL_REQUEST = """
import json, sys
import cv2, numpy as np
from fastapi.testclient import TestClient
from service.http.app import create_app
from service.config import Settings

def rss_mb(field):
    for line in open("/proc/self/status"):
        if line.startswith(field):
            return int(line.split()[1]) / 1024

settings = Settings(model_path="weights/glseqnet.onnx", session_db=":memory:",
                    backend="onnxruntime", max_image_aspect=float(sys.argv[1]), warmup_runs=1)
data = cv2.imencode(".png", np.zeros((32768, 512, 3), np.uint8))[1].tobytes()
files = {"image": ("tall.png", data, "image/png")}
fruits = json.dumps([{"id": "a", "box": [10, 10, 40, 40]}])
with TestClient(create_app(settings)) as c:
    c.post("/rank", files={"image": ("s.png", cv2.imencode(".png", np.zeros((64, 64, 3),
           np.uint8))[1].tobytes(), "image/png")}, data={"fruits": fruits})
    before = rss_mb("VmRSS")
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")  # peak := now
    except OSError:
        before = rss_mb("VmHWM")
    r = c.post("/rank", files=files, data={"fruits": fruits})
    print(json.dumps({"status": r.status_code, "bytes": len(data),
                      "growth_mb": rss_mb("VmHWM") - before}))
"""


@pytest.mark.parametrize("max_aspect", [8, 5000], ids=["refused", "ranked"])
def test_tall_image_memory_stays_under_ceiling(repo_env, max_aspect):
    """Peak RSS growth of one request with a 100 KB, 512 x 32768 black PNG (issue 12: 3.45 GB),
    refused by the default aspect limit and ranked with the limit lifted."""
    out = subprocess.run(
        [sys.executable, "-c", TALL_REQUEST, str(max_aspect)],
        cwd=ROOT,
        env=repo_env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, out.stderr[-2000:]
    got = json.loads(out.stdout.strip().splitlines()[-1])
    print(f"tall PNG ({got['bytes']} bytes), max_aspect {max_aspect}: {got}")
    assert got["status"] == (422 if max_aspect == 8 else 200)
    assert got["growth_mb"] < TALL_RSS_CEILING_MB


# ------------------------------------------------------------------------- boxes and nesting


def test_sub_pixel_box_inside_the_image_is_422_with_its_own_message(client, scene):
    data = png(scene[0])
    r = rank(client, data, [{"id": "a", "box": [10, 10, 10.5, 10.5]}])
    assert refused(r) == (422, "fruits[0].box: must be at least 1 pixel wide and high")
    r = rank(client, data, scene[1], cluster_box=json.dumps([10, 10, 10.5, 200]))
    assert refused(r) == (422, "cluster_box: must be at least 1 pixel wide and high")


HUGE = "1" + "0" * 400  # a 401-digit integer: valid JSON, past any float


def test_401_digit_numbers_are_422(client, scene):
    b64 = base64.b64encode(png(scene[0])).decode()
    body = f'{{"image": "{b64}", "fruits": [{{"box": [0, 0, {HUGE}, 10]}}]}}'
    r = client.post("/rank", content=body, headers={"content-type": "application/json"})
    assert refused(r) == (422, "fruits[0].box: must be finite numbers")
    body = f'{{"image": "{b64}", "fruits": [{{"box": [0, 0, 10, 10]}}], '
    body += f'"cluster_box": [0, 0, {HUGE}, 10]}}'
    r = client.post("/rank", content=body, headers={"content-type": "application/json"})
    assert refused(r) == (422, "cluster_box: must be finite numbers")
    r = rank(client, png(scene[0]), f'[{{"box": [-{HUGE}, 0, 10, 10]}}]')
    assert refused(r) == (422, "fruits[0].box: must be finite numbers")


@pytest.mark.parametrize("depth", [1000, 100_000])
def test_deeply_nested_fruits_are_422(client, scene, depth):
    deep = "[" * depth + "]" * depth
    b64 = base64.b64encode(png(scene[0])).decode()
    body = f'{{"image": "{b64}", "fruits": {deep}}}'
    r = client.post("/rank", content=body, headers={"content-type": "application/json"})
    assert refused(r) == (422, "body: nested too deeply")
    r = rank(client, png(scene[0]), deep)
    assert refused(r) == (422, "fruits: nested too deeply")


# ------------------------------------------------------------------------------------ CVAT


def test_cvat_billion_laughs_is_refused(tmp_path):
    from export.data.formats import FormatError, read_cvat
    from export.dataset import main

    lol = ['<!ENTITY lol0 "lol">'] + [
        f'<!ENTITY lol{k} "{f"&lol{k - 1};" * 10}">' for k in range(1, 10)
    ]
    bomb = tmp_path / "bomb.xml"
    bomb.write_text(
        '<?xml version="1.0"?>\n<!DOCTYPE annotations [\n' + "\n".join(lol) + "\n]>\n"
        '<annotations><image id="0" name="a.jpg" width="10" height="10">'
        '<box label="t" xtl="1" ytl="1" xbr="5" ybr="5"><attribute name="rank">&lol9;'
        "</attribute></box></image></annotations>\n"
    )
    with pytest.raises(FormatError) as err:
        read_cvat(bomb)
    assert str(err.value) == "bomb.xml: refused, XML entities or external references"
    assert main(["import", str(bomb), "--from", "cvat", "--out", str(tmp_path / "out")]) == 1


def test_json_body_over_its_limit_is_413_and_multipart_carries_it():
    image = np.random.default_rng(1).integers(0, 256, (1200, 1600, 3), dtype=np.uint8)
    data = png(image)  # noise: about 5.8 MB, 7.7 MB as base64
    fruits = [{"id": "a", "box": [100, 100, 300, 300]}, {"id": "b", "box": [500, 500, 700, 700]}]
    with TestClient(create_app(make_settings(max_json_bytes=4 * 1024 * 1024))) as c:
        r = rank_b64(c, base64.b64encode(data).decode(), fruits)
        assert refused(r) == (413, "JSON body exceeds 4194304 bytes: send the image as multipart")
        assert rank(c, data, fruits).status_code == 200
