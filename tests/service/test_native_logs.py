"""With GLSEQ_LOG_FORMAT=json every line on stderr is JSON, even those libjpeg writes itself
to file descriptor 2 from inside OpenCV's decoder (service.http.logs.capture_native_stderr)."""

from __future__ import annotations

import base64
import io
import json
import os

import cv2
import httpx
import numpy as np
import pytest

from service.http import logs
from service.http.schemas import EXAMPLE_BOXES, EXAMPLE_IMAGE
from tests.live import json_logged_server, stop_server

LIBJPEG = "extraneous bytes before marker 0xd9"


def warning_jpeg() -> bytes:
    """The example cluster as a valid JPEG with 509 zero bytes before its end marker: libjpeg
    decodes it whole and writes `Corrupt JPEG data: N extraneous bytes before marker 0xd9`."""
    png = np.frombuffer(base64.b64decode(EXAMPLE_IMAGE), np.uint8)
    ok, jpeg = cv2.imencode(".jpg", cv2.imdecode(png, cv2.IMREAD_COLOR))
    assert ok and jpeg.tobytes().endswith(b"\xff\xd9")
    return jpeg.tobytes()[:-2] + bytes(509) + b"\xff\xd9"


@pytest.mark.parametrize("workers", [1, 2])
def test_libjpeg_lines_are_json_records(tmp_path, workers):
    """One process, or a supervisor whose workers write to its pipe: every line of stderr,
    start to stop, is a JSON object, and libjpeg's warning is one of service.native."""
    proc, url, _ = json_logged_server(tmp_path, workers)
    try:
        image = base64.b64encode(warning_jpeg()).decode()
        fruits = [{"id": k, "box": b} for k, b in EXAMPLE_BOXES["xyxy"].items()]
        r = httpx.post(f"{url}/rank", json={"image": image, "fruits": fruits}, timeout=60)
        assert r.status_code == 200, r.text  # libjpeg's warning is no error: ranked as usual
    finally:
        stop_server(proc)  # at exit, what the pipe still holds is logged
    lines = (tmp_path / "stderr.log").read_text().splitlines()
    records = [json.loads(line) for line in lines]  # every line, or this raises
    assert all(isinstance(r, dict) for r in records), lines
    native = [r for r in records if r["logger"] == "service.native"]
    assert any(LIBJPEG in r["message"] and r["level"] == "WARNING" for r in native), lines
    assert any(r.get("route") == "/rank" and r.get("status") == 200 for r in records)


def pumped(data: bytes, monkeypatch) -> list[str]:
    """What the reader makes of ``data`` written to the pipe: the lines written out."""
    out = io.StringIO()
    monkeypatch.setattr(logs, "_original_stderr", out)
    read_end, write_end = os.pipe()
    with os.fdopen(write_end, "wb") as w:  # the reader runs once the writers have closed
        w.write(data)
    logs._pump(read_end)
    return out.getvalue().splitlines()


def test_the_reader_passes_records_on_and_bounds_the_rest(monkeypatch):
    record = json.dumps({"logger": "service.access", "message": "GET /livez 200"})
    data = b"\n".join(
        [
            record.encode(),
            b"libpng warning: iCCP: known incorrect sRGB profile\r",
            b"\x1b[31mforged\x1b[0m",
            b"\xff\xfe not utf-8",
            b"x" * 1000,
            b"",
            b"no newline at the end",
        ]
    )
    lines = pumped(data, monkeypatch)
    assert lines[0] == record  # a worker's record, as it is
    docs = [json.loads(line) for line in lines[1:]]
    assert {d["logger"] for d in docs} == {"service.native"}
    assert {d["level"] for d in docs} == {"WARNING"}
    messages = [d["message"] for d in docs]
    assert messages[0] == "libpng warning: iCCP: known incorrect sRGB profile"
    assert messages[1] == "\\x1b[31mforged\\x1b[0m"  # no terminal escapes reach the log
    assert messages[2] == "\\xff\\xfe not utf-8"
    assert len(messages[3]) == logs.MAX_LOGGED_DETAIL + 3 and messages[3].endswith("...")
    assert messages[4] == "no newline at the end"  # the blank line is dropped
