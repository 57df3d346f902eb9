"""The live server against generated input: schemathesis from /openapi.json (no 5xx, every
answer matches the schema), then hypothesis strategies for deep, huge and odd JSON in every
field a body carries, as JSON and as multipart form fields (no 5xx, and a JSON ``detail``)."""

from __future__ import annotations

import base64
import json

import cv2
import httpx
import numpy as np
import pytest
import schemathesis
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from schemathesis.checks import not_a_server_error
from schemathesis.specs.openapi.checks import (
    response_schema_conformance,
    status_code_conformance,
)

from tests.live import free_port, start_server, stop_server

CHECKS = [not_a_server_error, status_code_conformance, response_schema_conformance]
SCHEMA_EXAMPLES = 100  # per operation
ODD_EXAMPLES = 300  # per body route and encoding
FUZZ = settings(
    deadline=None, database=None, suppress_health_check=list(HealthCheck), print_blob=True
)


@pytest.fixture(scope="module")
def url(tmp_path_factory):
    port = free_port()
    server = start_server(port, tmp_path_factory.mktemp("schemathesis") / "s.db")
    yield f"http://127.0.0.1:{port}"
    stop_server(server)


def test_api_never_fails_and_keeps_its_schema(url):
    schema = schemathesis.openapi.from_url(f"{url}/openapi.json")
    tested = []
    for result in schema.get_all_operations():
        operation = result.ok()

        @given(case=operation.as_strategy())
        @settings(FUZZ, max_examples=SCHEMA_EXAMPLES)
        def fuzz(case):
            case.call_and_validate(checks=CHECKS, timeout=30)

        fuzz()
        tested.append(operation.label)
    assert len(tested) >= 8, tested


# Raw JSON texts, so that what json.dumps would never write (NaN, 5000 digits) is sent too.
DEEP = st.builds(
    lambda depth, pair: pair[0] * depth + pair[1] * depth,
    st.integers(1, 5000),
    st.sampled_from([("[", "]"), ('{"a":[', "]}")]),
)
HUGE_INT = st.builds(
    lambda sign, n: sign + "9" * n, st.sampled_from(["", "-"]), st.integers(300, 6000)
)
ODD_NUMBER = st.sampled_from(
    ["NaN", "Infinity", "-Infinity", "1e309", "-1e309", "1e-400", "-0", "1" + "0" * 400 + ".5"]
)
UNICODE_DIGITS = st.text(st.characters(categories=("Nd", "No")), min_size=1, max_size=12)
LONG_STRING = st.integers(1000, 1_000_000).map(lambda n: "x" * n)
ODD = st.one_of(  # one odd JSON value
    HUGE_INT,
    ODD_NUMBER,
    DEEP,
    UNICODE_DIGITS.map(json.dumps),
    LONG_STRING.map(json.dumps),
    st.integers(-(10**6), 10**6).map(str),
    st.floats(allow_nan=False, allow_infinity=False).map(repr),
    st.sampled_from(["null", "true", "[]", "{}", '""', '"0"']),
)
ODD_TEXT = st.one_of(  # one odd form field, as typed
    UNICODE_DIGITS,
    HUGE_INT,
    ODD_NUMBER,
    DEEP,
    LONG_STRING,
    st.sampled_from(["", "-1", " 1", "1.0"]),
)


def jpeg() -> bytes:
    image = np.full((240, 320, 3), (40, 140, 40), np.uint8)
    cv2.circle(image, (160, 120), 50, (30, 30, 220), -1)
    return cv2.imencode(".jpg", image)[1].tobytes()


IMAGE = jpeg()
IMAGE_B64 = json.dumps(base64.b64encode(IMAGE).decode())


def cluster_fields(where: str, odd: str) -> dict[str, str | None]:
    """The JSON texts of a valid cluster's fields, but for ``odd`` at ``where``."""
    box = {"box[0]": f"[{odd},70,210,170]", "box[3]": f"[110,70,210,{odd}]", "box": odd}
    fid = odd if where == "id" else '"a"'
    fruit = f'{{"id":{fid},"box":{box.get(where, "[110,70,210,170]")}}}'
    if where.startswith("bbox"):  # a Detection2D-shaped fruit
        x, size = (odd if where == k else "160" for k in ("bbox.x", "bbox.size_x"))
        center = f'{{"position":{{"x":{x},"y":120}}}}'
        fruit = f'{{"id":"a","bbox":{{"center":{center},"size_x":{size},"size_y":100}}}}'
    cluster_box = {"cluster_box": odd, "cluster_box[2]": f"[0,0,{odd},240]"}.get(where)
    return {
        "fruits": odd if where == "fruits" else f"[{fruit}]",
        "cluster_box": cluster_box,
        "box_format": odd if where == "box_format" else None,
    }


def json_body(fields: dict[str, str | None]) -> str:
    return "{" + ",".join(f"{json.dumps(k)}:{v}" for k, v in fields.items() if v) + "}"


CLUSTER_PLACES = ["fruits", "id", "box", "box[0]", "box[3]", "cluster_box", "cluster_box[2]"]
CLUSTER_PLACES += ["box_format", "bbox.x", "bbox.size_x"]
RANK_JSON = st.builds(
    lambda where, odd: (
        odd
        if where == "body"
        else json_body(
            {"image": IMAGE_B64, **cluster_fields(where, odd), "x": odd if where == "x" else None}
        )
    ),
    st.sampled_from([*CLUSTER_PLACES, "x", "body"]),
    ODD,
)
HARVEST_JSON = st.builds(
    lambda where, odd: json_body(
        {"fruit_id": '"a"', "step": "0", "outcome": '"failed"'} | {where: odd}
    ),
    st.sampled_from(["fruit_id", "step", "outcome", "fruits"]),
    ODD,
)
RANK_FORM = st.builds(cluster_fields, st.sampled_from(CLUSTER_PLACES), ODD)
HARVEST_FORM = st.builds(
    lambda where, odd: {"fruit_id": "a", "step": "0", "outcome": "failed"} | {where: odd},
    st.sampled_from(["fruit_id", "step", "outcome"]),
    ODD_TEXT,
)


def refused_cleanly(r: httpx.Response) -> None:
    assert r.status_code < 500, (r.status_code, r.text[:300])
    if r.status_code >= 400:
        assert isinstance(r.json()["detail"], str)


@pytest.fixture(scope="module")
def harvest_path(url) -> str:
    body = {"image": json.loads(IMAGE_B64), "fruits": [{"id": "a", "box": [110, 70, 210, 170]}]}
    r = httpx.post(f"{url}/sessions", json=body)
    assert r.status_code == 201, r.text
    return f"/sessions/{r.json()['session_id']}/harvest"


def test_odd_json_is_never_a_server_error(url, harvest_path):
    headers = {"Content-Type": "application/json"}
    with httpx.Client(base_url=url, timeout=30, headers=headers) as client:

        @given(body=RANK_JSON)
        @settings(FUZZ, max_examples=ODD_EXAMPLES)
        def rank(body):
            refused_cleanly(client.post("/rank", content=body))

        @given(body=HARVEST_JSON)
        @settings(FUZZ, max_examples=ODD_EXAMPLES)
        def harvest(body):
            refused_cleanly(client.post(harvest_path, content=body))

        rank()
        harvest()


def test_odd_form_fields_are_never_a_server_error(url, harvest_path):
    with httpx.Client(base_url=url, timeout=30) as client:

        @given(fields=RANK_FORM)
        @settings(FUZZ, max_examples=ODD_EXAMPLES)
        def rank(fields):
            files = {"image": ("c.jpg", IMAGE, "image/jpeg")}
            data = {k: v for k, v in fields.items() if v is not None}
            refused_cleanly(client.post("/rank", data=data, files=files))

        @given(fields=HARVEST_FORM)
        @settings(FUZZ, max_examples=ODD_EXAMPLES)
        def harvest(fields):
            multipart = {"x": ("x", b"")}  # a file part, so that httpx sends multipart
            refused_cleanly(client.post(harvest_path, data=fields, files=multipart))

        rank()
        harvest()
