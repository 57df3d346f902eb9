"""Issue 12, replayed as a hostile client against `python -m service` on the shipped weights.

One server for the module, configured as a hardened deployment would be (an API key, a short
request deadline so the test is quick), and a /healthz poller in a process of its own for the
whole module. Each case asserts its status and message; every request's peak server memory is
measured (VmHWM, reset before each); the last test asserts that /healthz answered within
HEALTHZ_MS throughout and that the server's RSS never passed RSS_CEILING_MB. The figures are
printed with ``pytest -s tests/test_hostile_live.py``.
"""

from __future__ import annotations

import base64
import contextlib
import json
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
    ROOT,
    HealthPoller,
    free_port,
    peak_mb,
    raw_answer,
    read_until_closed,
    reset_peak,
    rss_mb,
    start_server,
    stop_server,
)

RSS_CEILING_MB = 500  # the server process, children included, at any moment of the module
HEALTHZ_MS = 100  # the longest /healthz answer the poller may see, at any moment
KEY = "hostile-test-key-0123456789"
DEADLINE_S = 4  # GLSEQ_REQUEST_TIMEOUT_S here (30 s by default)
MAX_CONNECTIONS = 300
MAX_HEADER_BYTES = 32 * 1024  # the default
ENV = {
    "GLSEQ_API_KEY": KEY,
    "GLSEQ_REQUEST_TIMEOUT_S": str(DEADLINE_S),
    "GLSEQ_BODY_TIMEOUT_S": "3",  # longer than the trickle's 1 s gaps: only the deadline cuts
    "GLSEQ_MAX_CONNECTIONS": str(MAX_CONNECTIONS),
}
AUTH = {"X-API-Key": KEY}
JSON = "application/json"
START = {  # the first bytes of a body, after which spaces are still valid
    "application/json": b'{"fruits": ',
    "multipart/form-data; boundary=x": b'--x\r\nContent-Disposition: form-data; name="f"\r\n\r\n',
}
LATE = json.dumps({"detail": f"request not received within {DEADLINE_S} s"}, separators=(",", ":"))

PEAKS: dict[str, dict] = {}  # case -> memory figures of its request
FIGURES: dict[str, object] = {}
WINDOWS: dict[str, tuple[float, float]] = {}  # test -> time.time() at its start and end


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    db = tmp_path_factory.mktemp("hostile") / "sessions.db"
    port = free_port()
    proc = start_server(port, db, ENV)
    poller = HealthPoller(port, proc.pid)
    yield port, proc, poller
    if "healthz" not in FIGURES:
        FIGURES["healthz"] = poller.stop()
    stop_server(proc)


@pytest.fixture(autouse=True)
def window(request):
    """When each test ran, to tell which one a slow /healthz answer fell in."""
    t0 = time.time()
    yield
    WINDOWS[request.node.name] = (t0, time.time())


@pytest.fixture(scope="module")
def url(server) -> str:
    return f"http://127.0.0.1:{server[0]}"


def measured(server, case: str, request):
    """``request()``, with the server's peak memory during it recorded under ``case``."""
    pid = server[1].pid
    reset_peak(pid)
    before = rss_mb(pid)
    t0 = time.perf_counter()
    result = request()
    seconds = time.perf_counter() - t0
    peak = peak_mb(pid)
    PEAKS[case] = {"rss_before_mb": before, "peak_mb": peak, "added_mb": peak - before}
    PEAKS[case]["seconds"] = seconds
    assert peak < RSS_CEILING_MB, (case, PEAKS[case])
    return result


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


def multipart(fields: dict[str, str | bytes]) -> tuple[str, bytes]:
    """A multipart/form-data body; a bytes value is sent as a JPEG file."""
    out = b""
    for name, value in fields.items():
        out += f'--x\r\nContent-Disposition: form-data; name="{name}"'.encode()
        if isinstance(value, bytes):
            out += b'; filename="c.jpg"\r\nContent-Type: image/jpeg\r\n\r\n' + value + b"\r\n"
        else:
            out += b"\r\n\r\n" + value.encode() + b"\r\n"
    return "multipart/form-data; boundary=x", out + b"--x--\r\n"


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
    port, proc, _ = server
    rss0 = rss_mb(proc.pid)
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
    FIGURES["slow_clients"] = {
        "rank_during": len(served),
        "rss_before_mb": rss0,
        "rss_after_mb": rss_mb(proc.pid),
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
    assert rss_mb(proc.pid) < rss0 + 50


def test_body_trickled_after_its_answer_is_cut_off_at_the_deadline(server):
    """A 401 (or 404) is answered without reading the body; the bytes that keep coming each
    reset uvicorn's keep-alive timer, so only the request deadline ends the connection."""
    port = server[0]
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
    port = server[0]
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Pad: " + b"a" * MAX_HEADER_BYTES)
        data, closed = read_until_closed(s, 5)
    status, head, body = raw_answer(data)
    assert (status, head["connection"], closed) == (431, "close", True)
    assert json.loads(body) == {"detail": f"request headers exceed {MAX_HEADER_BYTES} bytes"}


def test_connections_over_the_limit_are_503_and_idle_ones_408(server, url, cluster):
    port = server[0]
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


def test_23_mb_of_json_objects_is_refused_before_it_is_parsed(server, url, cluster):
    image, _ = cluster
    fruits = [{"id": str(i), "box": [1.5, 2.5, 30.5, 40.5]} for i in range(480_000)]
    body = rank_body(image, fruits)
    assert 22e6 < len(body) < 24 * 1024 * 1024
    r = measured(server, "23 MB JSON, 480,000 fruit objects", lambda: post_json(url, "/rank", body))
    assert (r.status_code, r.json()["detail"]) == (
        413,
        "JSON body exceeds 6291456 bytes: send the image as multipart",
    )
    body = rank_body(image, fruits[:100_000])  # under the JSON limit
    assert len(body) < 6291456
    r = measured(server, "5 MB JSON, 100,000 fruit objects", lambda: post_json(url, "/rank", body))
    assert (r.status_code, r.json()["detail"]) == (
        422,
        "body: too many JSON values (at most 32 fruits)",
    )
    ctype, body = multipart({"image": image, "fruits": json.dumps(fruits[:300_000])})
    r = measured(
        server,
        "multipart, a 13 MB fruits field of 300,000 objects",
        lambda: send(url, "/rank", (ctype, body)),
    )
    assert (r.status_code, r.json()["detail"]) == (
        422,
        "fruits: too many JSON values (at most 32 fruits)",
    )


def test_render_of_a_4096_pixel_image_runs_off_the_event_loop(server, url):
    image = png(4096, 4096, circles=5)
    fruits = [
        {"id": str(i), "box": [100 + 700 * i, 200 + 500 * i, 500 + 700 * i, 600 + 500 * i]}
        for i in range(5)
    ]
    body = rank_body(image, fruits)
    r = measured(
        server,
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
    r = measured(server, case.name, lambda: send(url, path, built))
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
    r = measured(server, name, lambda: post_json(url, "/rank", rank_body(image, fruits)))
    assert r.status_code in (200, 422), r.text[:200]
    assert PEAKS[name]["added_mb"] < 150  # what decoding it once takes, not a padded square


def metric(url: str, route: str, status: str) -> float:
    text = httpx.get(url + "/metrics", headers=AUTH).text
    pattern = rf'^glseq_requests_total\{{(?=[^}}]*route="{re.escape(route)}")'
    pattern += rf'(?=[^}}]*status="{status}")[^}}]*\}} (\S+)$'
    return sum(float(m) for m in re.findall(pattern, text, re.M))


def test_client_gone_mid_body_is_counted_499_never_500(server, url):
    port = server[0]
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
    code = code.replace("127.0.0.1:8000", f"127.0.0.1:{server[0]}")
    assert subprocess.run([sys.executable, "-c", code], timeout=10).returncode == 0


def test_healthz_answered_fast_and_memory_bounded_throughout(server):
    """Last in the module: what the poller saw while every case above ran."""
    FIGURES["healthz"] = figures = server[2].stop()
    figures["slow"] = [
        (round(ms, 1), next((n for n, (a, b) in WINDOWS.items() if a <= t <= b), "between tests"))
        for t, ms in figures["slow"]
    ]
    worst = max(PEAKS.items(), key=lambda kv: kv[1]["added_mb"], default=("none", {}))
    FIGURES["largest_single_request"] = {"input": worst[0], **worst[1]}
    FIGURES["per_request"] = PEAKS
    print("\nhostile:", json.dumps(FIGURES, indent=1, default=float))
    assert figures["failures"] == []
    assert figures["max_rss_mb"] < RSS_CEILING_MB
    assert figures["max_ms"] < HEALTHZ_MS, figures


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
        poller = HealthPoller(server[0], server[1].pid)
        time.sleep(0.5)
        r = measured(server, kind, lambda built=built: send(url, "/rank", built))
        time.sleep(0.5)
        stalls[kind] = round(poller.stop()["max_ms"], 1)
        assert r.status_code == 200, r.text[:200]
    print("\nlongest /healthz answer while it was ranked (ms):", json.dumps(stalls))
    print("memory:", json.dumps({k: v for k, v in PEAKS.items() if k in stalls}))
