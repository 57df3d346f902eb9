"""Issue 12, replayed as a hostile client against `python -m service` on the shipped weights:
items 1 (tall and wide images, and fruit boxes), 5 (slow clients, huge headers, too many
connections), 6 (a 4096-pixel render, 23 MB of JSON), 7 (deep nesting, huge numbers, odd
steps, clients gone mid-body), 8 (EXIF orientation), 10 (cut and padded files), 11 (base64
forms), 12 (the probes and the Docker HEALTHCHECK on a server with an API key) and 14
(messages). Items 2, 3, 4, 9 and 13 and the cases already handled (API key, CORS, racing and
retried steps) are replayed by tests/service/test_hostile_live_sessions.py; item 15 (an XML
bomb in a CVAT import) is no HTTP request and stays in tests/service/test_hostile_images.py,
whose inputs (tests/live.py) the cases of items 8, 10 and 11 send.

One server for the module (tests/live.py HostileServer), configured as a hardened deployment
would be (an API key, a short request deadline so the test is quick), and a /healthz poller
in a process of its own for the whole module. Each case asserts its status and message;
every request's peak server memory is measured (VmHWM, reset before each) and held under
RSS_CEILING_MB; the last test but three asserts that /healthz answered within HEALTHZ_MS
throughout and that the server's RSS never passed RSS_CEILING_MB. The figures are printed
with ``pytest -s tests/service/test_hostile_live.py``.
"""

from __future__ import annotations

import base64
import contextlib
import json
import os
import re
import selectors
import socket
import subprocess
import sys
import threading
import time
from dataclasses import dataclass

import cv2
import httpx
import numpy as np
import pytest

from tests.live import (
    BASE64_FORMS,
    BASE64_GARBAGE,
    HEALTHZ_MS,
    HOSTILE_DEADLINE_S,
    HOSTILE_ENV,
    HOSTILE_KEY,
    MOTION_VIDEO,
    ROOT,
    RSS_CEILING_MB,
    HealthPoller,
    HostileServer,
    base64_ready,
    cut_with_end,
    free_port,
    png_cut_in_idat,
    png_missing_idat,
    raw_answer,
    read_until_closed,
    rss_mb,
    stored_for,
    synth_clusters,
    with_exif,
)
from tests.live import multipart_body as multipart

KEY = HOSTILE_KEY
DEADLINE_S = HOSTILE_DEADLINE_S
MAX_CONNECTIONS = int(HOSTILE_ENV["GLSEQ_MAX_CONNECTIONS"])
MAX_HEADER_BYTES = 32 * 1024  # the default
AUTH = {"X-API-Key": KEY}
JSON = "application/json"
START = {  # the first bytes of a body, after which spaces are still valid
    "application/json": b'{"fruits": ',
    "multipart/form-data; boundary=x": b'--x\r\nContent-Disposition: form-data; name="f"\r\n\r\n',
}
LATE = json.dumps({"detail": f"request not received within {DEADLINE_S} s"}, separators=(",", ":"))


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """The module's server, as a hardened deployment runs it (HOSTILE_ENV), and its poller."""
    hostile = HostileServer(tmp_path_factory.mktemp("hostile"), HOSTILE_ENV)
    yield hostile
    hostile.close()


@pytest.fixture(autouse=True)
def window(request, server):
    """When each test ran, to tell which one a slow /healthz answer fell in."""
    with server.window(request.node.name):
        yield


@pytest.fixture(scope="module")
def url(server) -> str:
    return server.url


def png(height: int, width: int, circles: int = 0) -> bytes:
    image = np.zeros((height, width, 3), np.uint8)
    for i in range(circles):
        cv2.circle(image, (300 + 700 * i, 400 + 500 * i), 200, (40, 40, 220), -1)
    return cv2.imencode(".png", image, [cv2.IMWRITE_PNG_COMPRESSION, 9])[1].tobytes()


@pytest.fixture(scope="module")
def cluster() -> tuple[bytes, list[dict]]:
    """A 640x480 JPEG of five red fruit on green, and their boxes."""
    image = np.full((480, 640, 3), (40, 140, 40), np.uint8)
    fruits = []
    for i, (x, y) in enumerate([(120, 150), (260, 170), (400, 160), (190, 300), (340, 310)]):
        cv2.circle(image, (x, y), 55, (30, 30, 200 + 10 * i), -1)
        fruits.append({"id": f"f{i}", "box": [x - 58, y - 58, x + 58, y + 58]})
    return cv2.imencode(".jpg", image)[1].tobytes(), fruits


def rank_body(image: bytes, fruits, **extra) -> bytes:
    payload = {"image": base64.b64encode(image).decode(), "fruits": fruits, **extra}
    return json.dumps(payload).encode()


def post_json(url: str, path: str, body: bytes, timeout: float = 60) -> httpx.Response:
    headers = {**AUTH, "Content-Type": "application/json"}
    return httpx.post(url + path, content=body, headers=headers, timeout=timeout)


def send(url: str, path: str, built: tuple[str, bytes]) -> httpx.Response:
    ctype, body = built
    headers = {**AUTH, "Content-Type": ctype}
    return httpx.post(url + path, content=body, headers=headers, timeout=60)


def raw_head(port: int, length: int, ctype: str = "application/json", key: str = KEY) -> bytes:
    return (
        f"POST /rank HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nX-API-Key: {key}\r\n"
        f"Content-Type: {ctype}\r\nContent-Length: {length}\r\n\r\n"
    ).encode()


def trickle(port: int, n: int, every_s: float, give_up_s: float) -> list[dict]:
    """``n`` requests whose body comes a byte every ``every_s``; what each got, and when."""
    socks, out = [], {}
    sel = selectors.DefaultSelector()
    for _ in range(n):
        s = socket.create_connection(("127.0.0.1", port))
        s.sendall(raw_head(port, 100_000) + START["application/json"])
        s.setblocking(False)
        sel.register(s, selectors.EVENT_READ, {"t0": time.monotonic(), "data": b""})
        socks.append(s)
    end, next_byte = time.monotonic() + give_up_s, time.monotonic() + every_s
    while len(out) < n and time.monotonic() < end:
        for key, _ in sel.select(timeout=0.05):
            s, state = key.fileobj, key.data
            try:
                chunk = s.recv(65536)
            except ConnectionResetError:
                chunk = b""
            state["data"] += chunk
            if not chunk:
                out[s] = {"after_s": time.monotonic() - state["t0"], "data": state["data"]}
                sel.unregister(s)
        if time.monotonic() >= next_byte:
            next_byte += every_s
            for s in socks:
                if s not in out:
                    with contextlib.suppress(OSError):  # answered since the last select
                        s.send(b" ")
    for s in socks:
        s.close()
    return list(out.values())


def huge_header(port: int, size: int, complete: bool) -> str:
    """Sends a header of ``size`` bytes; "431", "reset" (refused while still sending) or
    what else came back."""
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
            s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Pad: ")
            chunk = b"a" * 65536
            for _ in range(size // len(chunk)):
                s.sendall(chunk)
            if complete:
                s.sendall(b"\r\n\r\n")
            data, _ = read_until_closed(s, 10)
    except (BrokenPipeError, ConnectionResetError):
        return "reset"
    status, _, body = raw_answer(data)
    if status == 431 and json.loads(body) == {
        "detail": f"request headers exceed {MAX_HEADER_BYTES} bytes"
    }:
        return "431"
    return repr(data[:200])


def test_trickled_bodies_and_huge_headers_leave_real_requests_served(server, url, cluster):
    port, pid = server.port, server.pid
    rss0 = rss_mb(pid)
    results: dict[str, object] = {}

    def headers():
        results["unfinished"] = [huge_header(port, 1 << 20, False) for _ in range(10)]
        results["complete_50mb"] = huge_header(port, 50 << 20, True)

    threads = [
        threading.Thread(target=lambda: results.update(trickle=trickle(port, 200, 1.0, 15))),
        threading.Thread(target=headers),
    ]
    for t in threads:
        t.start()
    served, body = [], rank_body(*cluster)
    with httpx.Client(base_url=url, headers=AUTH, timeout=10) as client:
        while any(t.is_alive() for t in threads):
            r = client.post("/rank", content=body, headers={"Content-Type": "application/json"})
            served.append(r.status_code)
            time.sleep(0.3)
    for t in threads:
        t.join()
    server.figures["slow_clients"] = {
        "rank_during": len(served),
        "rss_before_mb": rss0,
        "rss_after_mb": rss_mb(pid),
        "trickle_cut_after_s": max(a["after_s"] for a in results["trickle"]),
        "headers": {"unfinished_1mb": results["unfinished"], "50mb": results["complete_50mb"]},
    }
    assert served and set(served) == {200}
    assert len(results["trickle"]) == 200  # every trickler was answered and closed
    for answer in results["trickle"]:
        status, head, text = raw_answer(answer["data"])
        assert (status, text.decode(), head["connection"]) == (408, LATE, "close")
        assert DEADLINE_S - 0.5 < answer["after_s"] < DEADLINE_S + 2
    assert set(results["unfinished"]) <= {"431", "reset"}
    assert results["complete_50mb"] in ("431", "reset")
    assert rss_mb(pid) < rss0 + 50


def test_body_trickled_after_its_answer_is_cut_off_at_the_deadline(server):
    """A 401 (or 404) is answered without reading the body; the bytes that keep coming each
    reset uvicorn's keep-alive timer, so only the request deadline ends the connection."""
    port = server.port
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        t0 = time.monotonic()
        s.sendall(raw_head(port, 100_000, key="wrong") + START["application/json"])
        answer, closed = s.recv(65536), False
        while not closed and time.monotonic() - t0 < DEADLINE_S + 5:
            time.sleep(0.5)
            try:
                s.send(b" ")
                s.settimeout(0.01)
                closed = s.recv(65536) == b""
            except TimeoutError:
                pass
            except OSError:
                closed = True
        waited = time.monotonic() - t0
    assert raw_answer(answer)[0] == 401
    assert closed and DEADLINE_S - 0.5 < waited < DEADLINE_S + 2


def test_header_just_over_the_limit_is_431(server):
    port = server.port
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Pad: " + b"a" * MAX_HEADER_BYTES)
        data, closed = read_until_closed(s, 5)
    status, head, body = raw_answer(data)
    assert (status, head["connection"], closed) == (431, "close", True)
    assert json.loads(body) == {"detail": f"request headers exceed {MAX_HEADER_BYTES} bytes"}


def test_connections_over_the_limit_are_503_and_idle_ones_408(server, url, cluster):
    port = server.port
    body = rank_body(*cluster)
    with httpx.Client(base_url=url, headers=AUTH, timeout=10) as client:
        client.get("/healthz")  # opened before the flood: kept, and served throughout
        socks = [socket.create_connection(("127.0.0.1", port)) for _ in range(MAX_CONNECTIONS + 20)]
        r = client.post("/rank", content=body, headers={"Content-Type": "application/json"})
        assert r.status_code == 200
        t0 = time.monotonic()
        answers = [raw_answer(read_until_closed(s, DEADLINE_S + 5)[0]) for s in socks]
        waited = time.monotonic() - t0
    for s in socks:
        s.close()
    refused = [a for a in answers if a[0] == 503]
    assert 20 <= len(refused) <= 25  # the poller's and this client's connections count too
    for _, head, text in refused:
        assert json.loads(text) == {"detail": f"too many connections (at most {MAX_CONNECTIONS})"}
        assert head["retry-after"] == "1"
    idle = [a for a in answers if a[0] != 503]
    assert {(a[0], a[2].decode()) for a in idle} == {(408, LATE)}
    assert waited < DEADLINE_S + 3
    assert httpx.get(url + "/healthz").status_code == 200  # room again


def fruit_objects(n: int) -> str:
    """The JSON text of ``n`` fruit objects, as ``json.dumps`` writes it: joined as text in a
    tenth of the time, so the client's own CPU stays out of what the /healthz poller sees."""
    return ", ".join(f'{{"id": "{i}", "box": [1.5, 2.5, 30.5, 40.5]}}' for i in range(n))


def test_fruit_objects_text_is_what_json_dumps_writes():
    fruits = [{"id": str(i), "box": [1.5, 2.5, 30.5, 40.5]} for i in range(3)]
    assert f"[{fruit_objects(3)}]" == json.dumps(fruits)


def rank_text_body(image: bytes, fruits_text: str) -> bytes:
    """rank_body's bytes for a fruits list given as its JSON text."""
    return f'{{"image": "{base64.b64encode(image).decode()}", "fruits": [{fruits_text}]}}'.encode()


def test_23_mb_of_json_objects_is_refused_before_it_is_parsed(server, url, cluster):
    image, _ = cluster
    body = rank_text_body(image, fruit_objects(480_000))
    assert 22e6 < len(body) < 24 * 1024 * 1024
    r = server.measured("23 MB JSON, 480,000 fruit objects", lambda: post_json(url, "/rank", body))
    assert (r.status_code, r.json()["detail"]) == (
        413,
        "JSON body exceeds 6291456 bytes: send the image as multipart",
    )
    # Refused from its Content-Length: the server does not hold it (it added 42 MB when read).
    assert server.peaks["23 MB JSON, 480,000 fruit objects"]["added_mb"] < 8
    body = rank_text_body(image, fruit_objects(100_000))  # under the JSON limit
    assert len(body) < 6291456
    r = server.measured("5 MB JSON, 100,000 fruit objects", lambda: post_json(url, "/rank", body))
    assert (r.status_code, r.json()["detail"]) == (
        422,
        "body: too many JSON values (at most 32 fruits)",
    )
    ctype, body = multipart({"image": image, "fruits": f"[{fruit_objects(300_000)}]"})
    r = server.measured(
        "multipart, a 13 MB fruits field of 300,000 objects",
        lambda: send(url, "/rank", (ctype, body)),
    )
    assert (r.status_code, r.json()["detail"]) == (
        413,
        "multipart field exceeds 1048576 bytes (send the image as a file part)",
    )


def test_render_of_a_4096_pixel_image_runs_off_the_event_loop(server, url):
    image = png(4096, 4096, circles=5)
    fruits = [
        {"id": str(i), "box": [100 + 700 * i, 200 + 500 * i, 500 + 700 * i, 600 + 500 * i]}
        for i in range(5)
    ]
    body = rank_body(image, fruits)
    r = server.measured(
        f"render=png of a 4096x4096 PNG ({len(image) // 1024} KB)",
        lambda: post_json(url, "/rank?render=png", body),
    )
    assert (r.status_code, r.headers["content-type"]) == (200, "image/png")
    assert r.content.startswith(b"\x89PNG")


@dataclass
class Case:
    name: str
    body: object  # (image, fruits) -> (content type, body)
    path: str = "/rank"
    status: int = 422
    detail: str | None = None  # exact, where the message is settled
    prefix: str = ""  # else what it starts with


def json_case(**fields):
    def build(image, fruits):
        payload = {"image": base64.b64encode(image).decode(), "fruits": fruits, **fields}
        return JSON, json.dumps(payload).encode()

    return build


def raw_json(text_of):
    return lambda image, fruits: (JSON, text_of(base64.b64encode(image).decode()).encode())


def form(**fields):
    return lambda image, fruits: multipart({"image": image, "fruits": json.dumps(fruits), **fields})


DEEP = "[" * 1000 + "]" * 1000
HUGE = 10**400
BIG = "9" * 5000  # past Python's 4300-digit limit for int()
BOX = [10, 10, 60, 60]
CASES = [
    Case(
        "fruits nested 1000 deep (JSON)",
        raw_json(lambda b64: f'{{"image": "{b64}", "fruits": {DEEP}}}'),
        detail="body: nested too deeply",
    ),
    Case(
        "fruits nested 1000 deep (multipart)", form(fruits=DEEP), detail="fruits: nested too deeply"
    ),
    Case(
        "an unknown field nested 1000 deep (JSON)",
        raw_json(lambda b64: f'{{"image": "{b64}", "fruits": [{{"box": {BOX}}}], "x": {DEEP}}}'),
        detail="body: nested too deeply",
    ),
    Case(
        "a box holding a 401-digit integer",
        json_case(fruits=[{"box": [HUGE, 10, 60, 60]}]),
        prefix="fruits[0].box",
    ),
    Case(
        "a cluster_box holding a 401-digit integer",
        json_case(fruits=[{"box": BOX}], cluster_box=[0, 0, HUGE, 100]),
        prefix="cluster_box",
    ),
    Case(
        "a 5000-digit integer",
        raw_json(
            lambda b64: f'{{"image": "{b64}", "fruits": [{{"box": [{"9" * 5000}, 1, 2, 3]}}]}}'
        ),
        detail="body: invalid JSON",
    ),
    Case(
        "NaN and Infinity in a box",
        raw_json(lambda b64: f'{{"image": "{b64}", "fruits": [{{"box": [NaN, 1, Infinity, 3]}}]}}'),
        detail="fruits[0].box: must be finite numbers",
    ),
    Case(
        "unicode digits for a coordinate",
        raw_json(lambda b64: f'{{"image": "{b64}", "fruits": [{{"box": ["١٠", 1, 20, 30]}}]}}'),
        detail="fruits[0].box: expected 4 numbers [x1, y1, x2, y2]",
    ),
    Case(
        'step "²" (multipart)',
        lambda image, fruits: multipart({"fruit_id": "f0", "step": "²"}),
        path="/sessions/{sid}/harvest",
        detail="step: expected a non-negative integer",
    ),
    Case(
        "a 5000-digit step (multipart)",
        lambda image, fruits: multipart({"fruit_id": "f0", "step": "7" * 5000}),
        path="/sessions/{sid}/harvest",
        detail="step: must be at most 2147483647",
    ),
    Case(
        'step "²" (JSON)',
        lambda image, fruits: (JSON, json.dumps({"fruit_id": "f0", "step": "²"}).encode()),
        path="/sessions/{sid}/harvest",
        detail="step: expected a non-negative integer",
    ),
    Case(
        "a 401-digit step (JSON)",
        lambda image, fruits: (JSON, json.dumps({"fruit_id": "f0", "step": HUGE}).encode()),
        path="/sessions/{sid}/harvest",
        detail="step: must be at most 2147483647",
    ),
]


@pytest.fixture(scope="module")
def session_id(url, cluster) -> str:
    r = post_json(url, "/sessions", rank_body(*cluster))
    assert r.status_code == 201, r.text
    return r.json()["session_id"]


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_hostile_input_is_a_4xx_with_a_stable_message(server, url, cluster, session_id, case):
    built = case.body(*cluster)
    path = case.path.format(sid=session_id)
    r = server.measured(case.name, lambda: send(url, path, built))
    detail = r.json().get("detail", "") if r.headers["content-type"] == "application/json" else ""
    assert r.status_code == case.status, (r.status_code, r.text[:200])
    if case.detail is not None:
        assert detail == case.detail
    assert detail.startswith(case.prefix) and detail != "internal error"


@pytest.mark.parametrize(("width", "height"), [(512, 32768), (64, 262144)])
def test_tiny_png_of_an_absurd_shape_costs_little_memory(server, url, width, height):
    image = png(height, width)
    fruits = [{"id": "a", "box": [10, 10, 40, 40]}]
    name = f"a {len(image) // 1024} KB PNG of {width}x{height}, one small box"
    r = server.measured(name, lambda: post_json(url, "/rank", rank_body(image, fruits)))
    assert r.status_code in (200, 422), r.text[:200]
    assert server.peaks[name]["added_mb"] < 150  # what decoding it once takes, not a padded square


@pytest.mark.parametrize(
    ("width", "height", "box"),
    [(1024, 8192, [500, 0, 504, 8192]), (8192, 1024, [0, 500, 8192, 504])],
    ids=["tall-box", "wide-box"],
)
def test_very_tall_or_wide_fruit_box_costs_little_memory(server, url, width, height, box):
    """Item 1's fruit-box path: a 4-pixel sliver of a box across the whole of an image at
    the aspect limit (8:1). Its crop, padded to a square first, was 10650 x 10650 pixels
    (340 MB); the same image with a small box is measured beside it."""
    image = png(height, width)
    small = [{"id": "a", "box": [10, 10, 40, 40]}]
    name = f"a {width}x{height} PNG"
    r = server.measured(
        f"{name}, a small box", lambda: post_json(url, "/rank", rank_body(image, small))
    )
    assert r.status_code == 200, r.text[:200]
    fruits = [{"id": "sliver", "box": box}, *small]
    case = f"{name}, a {box[2] - box[0]}x{box[3] - box[1]} box"
    r = server.measured(case, lambda: post_json(url, "/rank", rank_body(image, fruits)))
    assert r.status_code == 200, r.text[:200]
    assert {f["id"]: f["box"] for f in r.json()["fruits"]}["sliver"] == box
    assert server.peaks[case]["added_mb"] < 150, server.peaks[case]


def metric(url: str, route: str, status: str) -> float:
    text = httpx.get(url + "/metrics", headers=AUTH).text
    pattern = rf'^glseq_requests_total\{{(?=[^}}]*route="{re.escape(route)}")'
    pattern += rf'(?=[^}}]*status="{status}")[^}}]*\}} (\S+)$'
    return sum(float(m) for m in re.findall(pattern, text, re.M))


def test_client_gone_mid_body_is_counted_499_never_500(server, url):
    port = server.port
    before = {s: metric(url, "/rank", s) for s in ("499", "500", "422")}
    for ctype in ("application/json", "multipart/form-data; boundary=x") * 10:
        with socket.create_connection(("127.0.0.1", port)) as s:
            s.sendall(raw_head(port, 100_000, ctype) + START[ctype] + b" " * 1000)
    deadline = time.monotonic() + 10
    while metric(url, "/rank", "499") < before["499"] + 20 and time.monotonic() < deadline:
        time.sleep(0.1)
    assert metric(url, "/rank", "499") == before["499"] + 20
    assert metric(url, "/rank", "500") == before["500"]
    assert metric(url, "/rank", "422") == before["422"]


def test_probes_answer_head_and_the_docker_healthcheck_passes_with_a_key(server, url):
    for path in ("/healthz", "/readyz"):
        assert httpx.head(url + path).status_code == 200
    dockerfile = (ROOT / "Dockerfile").read_text()
    code = re.search(r'HEALTHCHECK[^\n]*\\\n\s*CMD python -c "(.+)"\n', dockerfile).group(1)
    code = code.replace("127.0.0.1:8000", f"127.0.0.1:{server.port}")
    assert subprocess.run([sys.executable, "-c", code], timeout=10).returncode == 0


# ------------------------------------------- items 8, 10, 11, 14: images and bodies, live
# The inputs of tests/service/test_hostile_images.py (the same scene and builders, tests/live.py),
# sent to the module's server over HTTP.

CORRUPT = "image is corrupt or truncated"


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    """test_hostile_images' scene: (BGR image as displayed, fruits [{id, box}])."""
    (cluster,) = synth_clusters(tmp_path_factory.mktemp("hostile_scene"), 1, 7, (4, 6))
    image = cv2.imdecode(np.frombuffer(cluster["jpeg"], np.uint8), cv2.IMREAD_COLOR)
    return image, cluster["fruits"]


def encode_jpeg(image: np.ndarray, *params: int) -> bytes:
    return cv2.imencode(".jpg", image, [cv2.IMWRITE_JPEG_QUALITY, 95, *params])[1].tobytes()


def encode_png(image: np.ndarray) -> bytes:
    return cv2.imencode(".png", image)[1].tobytes()


def rank_form(url: str, data: bytes, fruits, **fields: str) -> httpx.Response:
    return send(url, "/rank", multipart({"image": data, "fruits": json.dumps(fruits), **fields}))


def refused(r: httpx.Response) -> tuple[int, str]:
    return r.status_code, r.json()["detail"]


@pytest.mark.parametrize("encode", [encode_png, encode_jpeg], ids=["png", "jpeg"])
def test_eight_exif_orientations_rank_alike(server, url, scene, encode):
    """Item 8: the scene stored eight ways, each with the EXIF orientation that shows it
    upright, boxes drawn on the upright picture: one ranking (equal scores for PNG)."""
    image, fruits = scene
    answers = []
    for o in range(1, 9):
        data = with_exif(encode(np.ascontiguousarray(stored_for(image, o))), o)
        case = f"EXIF orientation {o}, {encode.__name__.removeprefix('encode_')}"
        r = server.measured(case, lambda data=data: rank_form(url, data, fruits))
        assert r.status_code == 200, (o, r.text[:200])
        assert r.json()["image_frame"] == "exif-oriented"
        answers.append(r.json())
    orders = [a["order"] for a in answers]
    assert all(order == orders[0] for order in orders), orders
    if encode is encode_png:
        scores = [[f["score"] for f in a["fruits"]] for a in answers]
        assert np.allclose(scores, scores[0], atol=1e-6)


def jpeg_cut_at_restart(image: np.ndarray) -> bytes:
    data = encode_jpeg(image, cv2.IMWRITE_JPEG_RST_INTERVAL, 2)
    return cut_with_end(data, data.index(b"\xff\xd3", len(data) // 2))


def half_jpeg(*params: int):
    def build(image: np.ndarray) -> bytes:
        data = encode_jpeg(image, *params)
        return cut_with_end(data, len(data) // 2)

    return build


TRUNCATED = {
    "half a baseline JPEG, an end marker appended": half_jpeg(),
    "half a progressive JPEG, an end marker appended": half_jpeg(cv2.IMWRITE_JPEG_PROGRESSIVE, 1),
    "half a JPEG with restarts, an end marker appended": half_jpeg(
        cv2.IMWRITE_JPEG_RST_INTERVAL, 4
    ),
    "a JPEG cut at a restart marker, an end marker appended": jpeg_cut_at_restart,
    "a PNG cut inside IDAT, IEND appended": lambda image: png_cut_in_idat(encode_png(image)),
    "a PNG missing its last IDAT chunks": lambda image: png_missing_idat(encode_png(image)),
}


@pytest.mark.parametrize("name", list(TRUNCATED))
def test_truncated_image_is_422(server, url, scene, name):
    """Item 10: a cut file whose end marker was put back is refused, not ranked."""
    data = TRUNCATED[name](scene[0])
    r = server.measured(name, lambda: rank_form(url, data, scene[1]))
    assert refused(r) == (422, CORRUPT)


@pytest.mark.parametrize(
    ("encode", "trailer"),
    [(encode_jpeg, MOTION_VIDEO), (encode_png, b"trailer" * 100)],
    ids=["jpeg-then-motion-video", "png-then-data-after-iend"],
)
def test_image_with_data_after_its_end_is_ranked(server, url, scene, encode, trailer):
    """Item 10: data after the end marker (a motion photo's video) is ignored."""
    data = encode(scene[0])
    plain = rank_form(url, data, scene[1])
    case = f"{encode.__name__.removeprefix('encode_')} with {len(trailer)} bytes after its end"
    padded = server.measured(case, lambda: rank_form(url, data + trailer, scene[1]))
    assert (plain.status_code, padded.status_code) == (200, 200), padded.text[:200]
    assert padded.json()["fruits"] == plain.json()["fruits"]


def rank_base64(url: str, text: str, fruits) -> httpx.Response:
    return post_json(url, "/rank", json.dumps({"image": text, "fruits": fruits}).encode())


@pytest.mark.parametrize("form", list(BASE64_FORMS))
def test_common_base64_forms_are_accepted(server, url, scene, form):
    """Item 11: wrapped at 76 columns, unpadded, URL-safe, a data URL: the same answer."""
    data = base64_ready(encode_png(scene[0]))
    plain = rank_form(url, data, scene[1])
    r = server.measured(
        f"base64 {form}", lambda: rank_base64(url, BASE64_FORMS[form](data), scene[1])
    )
    assert (plain.status_code, r.status_code) == (200, 200), r.text[:200]
    assert r.json()["fruits"] == plain.json()["fruits"]


@pytest.mark.parametrize("text", BASE64_GARBAGE)
def test_base64_garbage_is_422(server, url, scene, text):
    r = server.measured(f"base64 garbage {text!r}", lambda: rank_base64(url, text, scene[1]))
    assert refused(r) == (422, "image is not valid base64")


def test_sub_pixel_box_is_422_with_its_own_message(server, url, scene):
    """Item 14: a box [10, 10, 10.5, 10.5] inside the image is not "entirely outside" it."""
    data = encode_png(scene[0])
    sliver = [{"id": "a", "box": [10, 10, 10.5, 10.5]}]
    r = server.measured("a sub-pixel box", lambda: rank_form(url, data, sliver))
    assert refused(r) == (422, "fruits[0].box: must be at least 1 pixel wide and high")
    cb = json.dumps([10, 10, 10.5, 200])
    r = server.measured(
        "a sub-pixel cluster_box", lambda: rank_form(url, data, scene[1], cluster_box=cb)
    )
    assert refused(r) == (422, "cluster_box: must be at least 1 pixel wide and high")


MULTIPART = "multipart/form-data; boundary=x"
FILE_PART = b'--x\r\nContent-Disposition: form-data; name="image"; filename="c.jpg"\r\n\r\n'
MAX_BODY_BYTES = 24 * 1024 * 1024  # GLSEQ_MAX_BODY_BYTES's default
TOO_BIG = {"detail": f"request body exceeds {MAX_BODY_BYTES} bytes"}


def test_stalled_multipart_body_is_408(server):
    """Item 14: a multipart body that stops coming is 408 (it was "invalid multipart form")."""
    port = server.port
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        t0 = time.monotonic()
        s.sendall(raw_head(port, 100_000, MULTIPART) + START[MULTIPART])
        data, closed = read_until_closed(s, DEADLINE_S + 5)
        waited = time.monotonic() - t0
    status, head, body = raw_answer(data)
    assert (status, head["connection"], closed) == (408, "close", True)
    assert json.loads(body) == {"detail": "request body not received within 3 s"}
    assert 2.5 < waited < DEADLINE_S + 1


def test_multipart_body_over_the_limit_is_413_declared_or_streamed(server):
    """Item 14: over GLSEQ_MAX_BODY_BYTES, by its Content-Length or as the streamed
    (chunked) bytes pass the limit, a multipart body is 413 (it was "invalid multipart
    form"). The stream stops one byte past the limit, which the server must have read."""
    port = server.port
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        s.sendall(raw_head(port, MAX_BODY_BYTES + 1, MULTIPART) + FILE_PART)
        status, head, body = raw_answer(read_until_closed(s, 10)[0])
    assert (status, head["connection"], json.loads(body)) == (413, "close", TOO_BIG)

    def streamed():
        head = (
            f"POST /rank HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nX-API-Key: {KEY}\r\n"
            f"Content-Type: {MULTIPART}\r\nTransfer-Encoding: chunked\r\n\r\n"
        ).encode()
        with socket.create_connection(("127.0.0.1", port), timeout=30) as s:
            s.sendall(head)
            left, first = MAX_BODY_BYTES + 1, FILE_PART
            while left:
                chunk = first + b"\xff" * (min(1 << 20, left) - len(first))
                s.sendall(b"%x\r\n" % len(chunk) + chunk + b"\r\n")
                left, first = left - len(chunk), b""
            return raw_answer(read_until_closed(s, 10)[0])

    status, head, body = server.measured("a streamed 24 MiB multipart body", streamed)
    assert (status, head["connection"], json.loads(body)) == (413, "close", TOO_BIG)


def test_healthz_answered_fast_and_memory_bounded_throughout(server):
    """Last in the module: what the poller saw while every case above ran."""
    figures = server.finish()
    print("\nhostile:", json.dumps(server.figures, indent=1, default=float))
    assert figures["failures"] == []
    assert figures["max_rss_mb"] < RSS_CEILING_MB
    assert figures["max_ms"] < HEALTHZ_MS, figures["slow"]


def test_short_api_key_stops_the_start_naming_its_variable(tmp_path):
    """Item 14: `python -m service` with a 5-character GLSEQ_API_KEY (after the /healthz
    check: a second server's start takes the CPU the poller shares)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT), "GLSEQ_SESSION_DB": str(tmp_path / "s.db")}
    env["GLSEQ_API_KEY"] = "short"
    cmd = [sys.executable, "-m", "service", "--port", str(free_port())]
    out = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    assert out.returncode == 2, out.stderr[-2000:]
    assert out.stderr.strip().splitlines()[-1] == (
        "glseqnet: configuration error: GLSEQ_API_KEY: String should have at least 16 characters"
    )


def test_poller_stopped_at_once_still_reports(server):
    """tests/live.py HealthPoller returns once its child has polled: stopped at once, it
    reports that poll (it used to fail on no polls, IndexError, when stopped before one)."""
    figures = HealthPoller(server.port, server.pid).stop()
    assert figures["polls"] >= 1 and figures["failures"] == []
    assert figures["max_ms"] > 0 and figures["max_rss_mb"] > 0


def test_a_16_mb_jpeg_goes_as_multipart_and_a_4_mb_one_as_json(server, url):
    """After issue 12's /healthz figures: a JSON body costs the event loop about 10 ms a MB,
    which no worker thread takes off it (json.loads and base64 decoding hold the GIL), so a
    JSON body is bounded (GLSEQ_MAX_JSON_BYTES) and a big image goes as multipart. The stalls
    are printed, not asserted."""
    noise = np.random.default_rng(0).integers(0, 256, (2800, 2800, 3), np.uint8)
    image = cv2.imencode(".jpg", noise, [cv2.IMWRITE_JPEG_QUALITY, 100])[1].tobytes()
    assert 10e6 < len(image) < 16 * 1024 * 1024
    fruits = [{"id": "a", "box": [100, 100, 600, 600]}, {"id": "b", "box": [900, 100, 1500, 700]}]
    r = post_json(url, "/rank", rank_body(image, fruits))
    assert r.status_code == 413, r.text[:200]
    small = cv2.imencode(".jpg", noise[:780], [cv2.IMWRITE_JPEG_QUALITY, 100])[1].tobytes()
    assert len(small) > 4e6 and len(rank_body(small, fruits)) < 6291456
    stalls = {}
    for kind, built in (
        (f"a {len(small) / 1e6:.1f} MB JPEG as base64 JSON", (JSON, rank_body(small, fruits))),
        (
            f"a {len(image) / 1e6:.1f} MB JPEG as multipart",
            multipart({"image": image, "fruits": json.dumps(fruits)}),
        ),
    ):
        poller = HealthPoller(server.port, server.pid)
        time.sleep(0.5)
        r = server.measured(kind, lambda built=built: send(url, "/rank", built))
        time.sleep(0.5)
        stalls[kind] = round(poller.stop()["max_ms"], 1)
        assert r.status_code == 200, r.text[:200]
    print("\nlongest /healthz answer while it was ranked (ms):", json.dumps(stalls))
    print("memory:", json.dumps({k: v for k, v in server.peaks.items() if k in stalls}))
