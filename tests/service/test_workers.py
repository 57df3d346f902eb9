"""Several worker processes share the SQLite session store."""

from __future__ import annotations

import json
import os

from export.synth import SynthParams, generate
from tests.live import clients_per_worker, free_port, start_server, stop_server


def test_session_continues_through_another_worker(tmp_path):
    generate(tmp_path / "d", clusters=1, seed=91, params=SynthParams(mature=(8, 8)), workers=1)
    st = json.loads((tmp_path / "d" / "c00000" / "annotations.json").read_text())["states"][0]
    jpeg = (tmp_path / "d" / "c00000" / st["image"]).read_bytes()
    fruits = [{"id": f["id"], "box": f["box"]} for f in st["fruits"]]
    port = free_port()
    server = start_server(port, tmp_path / "sessions.db", workers=2)
    try:
        by_worker = clients_per_worker(f"http://127.0.0.1:{port}")
        assert len(by_worker) == 2, "did not reach two workers"
        (w1, c1), (w2, c2) = by_worker.items()
        r = c1.post(
            "/sessions",
            files={"image": ("c.jpg", jpeg, "image/jpeg")},
            data={"fruits": json.dumps(fruits)},
        )
        assert r.headers["x-worker"] == w1
        state = r.json()
        sid, turn = state["session_id"], 0
        while state["next"] is not None:
            client, tag = (c2, w2) if turn % 2 == 0 else (c1, w1)  # alternate workers
            r = client.post(
                f"/sessions/{sid}/harvest", json={"fruit_id": state["next"], "step": state["step"]}
            )
            assert r.status_code == 200 and r.headers["x-worker"] == tag
            state = r.json()
            turn += 1
        assert state["done"] and len(state["harvested"]) == len(fruits)
        assert c1.get(f"/sessions/{sid}").json() == c2.get(f"/sessions/{sid}").json()
        for c in (c1, c2):
            c.close()
    finally:
        stop_server(server)  # SIGTERM: the supervisor stops its workers


def test_auto_is_chosen_once_for_every_worker(monkeypatch):
    """Each worker timing its own candidates could serve another backend than its sibling:
    ``python -m service --workers N`` chooses once and names the choice to every worker."""
    from service.__main__ import pin_auto_backend
    from service.config import Settings

    monkeypatch.setenv("GLSEQ_BACKEND", "auto")  # restored after the test
    assert pin_auto_backend(Settings(), 1) is None  # one worker decides alone
    assert os.environ["GLSEQ_BACKEND"] == "auto"
    assert pin_auto_backend(Settings(backend="onnxruntime"), 2) is None  # named: kept
    chosen = pin_auto_backend(Settings(), 2)
    assert chosen is not None and chosen != "auto"
    assert os.environ["GLSEQ_BACKEND"] == chosen
    assert Settings().backend == chosen  # what each spawned worker's settings read
