"""The real server (uvicorn on a free loopback port) on the shipped weights, driven by the
robot client: whole picking loops, a dropped response retried, a kill and a restart."""

from __future__ import annotations

import json

import httpx
import pytest

from export.synth import SynthParams, generate
from service.client import Client, pick_all
from tests.live import free_port, start_server


class DropFirstHarvestResponse(httpx.HTTPTransport):
    """Delivers the request, then loses the answer once: what a robot on bad Wi-Fi sees."""

    def __init__(self):
        super().__init__()
        self.dropped = 0

    def handle_request(self, request):
        response = super().handle_request(request)
        if request.url.path.endswith("/harvest") and self.dropped == 0:
            response.read()
            self.dropped += 1
            raise httpx.ReadTimeout("response lost", request=request)
        return response


@pytest.fixture(scope="module")
def clusters(tmp_path_factory):
    root = tmp_path_factory.mktemp("live_clusters")
    generate(root, clusters=3, seed=57, params=SynthParams(mature=(4, 6)), workers=1)
    out = []
    for cid in json.loads((root / "dataset.json").read_text())["clusters"]:
        ann = json.loads((root / cid / "annotations.json").read_text())
        states = {s["state"]: s for s in ann["states"]}
        out.append({"dir": root / cid, "states": states})
    return out


def fruits_of(state: dict) -> list[dict]:
    return [{"id": f["id"], "box": f["box"]} for f in state["fruits"]]


def test_picking_loops_survive_retries_and_a_restart(tmp_path, clusters):
    port, db = free_port(), tmp_path / "sessions.db"
    server = start_server(port, db)
    url = f"http://127.0.0.1:{port}"
    try:
        # 1. A whole loop without new images, one failed pick, one lost response.
        transport = DropFirstHarvestResponse()
        c0 = clusters[0]
        first = c0["states"][0]
        with Client(url, transport=transport, backoff_s=0.05) as client:
            session = client.open_session(
                (c0["dir"] / first["image"]).read_bytes(), fruits_of(first)
            )
            n = session.state["remaining"]
            failed_once = set()

            def pick(fruit_id, state):
                if not failed_once:
                    failed_once.add(fruit_id)
                    return "failed", None, None
                return "picked", None, None

            final = pick_all(session, pick)
        assert transport.dropped == 1
        assert final["done"] and sorted(final["harvested"]) == sorted(
            f["id"] for f in first["fruits"]
        )
        assert final["step"] == n + 1  # n picks and one failed attempt, each applied once
        assert [h["outcome"] for h in final["history"]].count("failed") == 1

        # 2. A loop with a new image after every pick (the synthetic re-render).
        c1 = clusters[1]
        with Client(url) as client:
            st0 = c1["states"][0]
            session = client.open_session((c1["dir"] / st0["image"]).read_bytes(), fruits_of(st0))
            k = 0
            while session.next is not None:
                picked = session.next
                k += 1
                nxt = c1["states"].get(k)
                if nxt is not None and picked == c1["states"][k - 1]["harvested"]:
                    session.report(
                        picked, "picked", (c1["dir"] / nxt["image"]).read_bytes(), fruits_of(nxt)
                    )
                else:
                    session.report(picked, "picked")
            assert session.state["done"]

        # 3. A session open when the server is killed continues after the restart.
        c2 = clusters[2]
        st0 = c2["states"][0]
        with Client(url) as client:
            session = client.open_session((c2["dir"] / st0["image"]).read_bytes(), fruits_of(st0))
            session.report(session.next, "picked")
            before = session.state
        server.kill()
        server.wait(timeout=10)
        server = start_server(port, db)
        with Client(url) as client:
            resumed = client.resume(before["session_id"])
            assert resumed.state["step"] == before["step"] == 1
            assert resumed.state["order"] == before["order"]
            final = pick_all(resumed, lambda fid, st: ("picked", None, None))
        assert final["done"] and len(final["harvested"]) == len(st0["fruits"])
    finally:
        server.kill()
        server.wait(timeout=10)
