"""``python -m export.evaluate`` on the exported model and the tiny dataset."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

BASELINE_NAMES = {
    "random",
    "lowest_first",
    "largest_first",
    "reddest_first",
    "outermost_first",
    "least_overlap_first",
}


def _evaluate(repo_env, *args: str) -> dict:
    proc = subprocess.run(
        [sys.executable, "-m", "export.evaluate", *args],
        capture_output=True,
        text=True,
        env=repo_env,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


def _check(result: dict, model: str) -> None:
    assert result["model"] == model
    assert result["n_clusters"] == 6
    assert result["n_states"] >= 12
    assert 0.0 <= result["top1"] <= 1.0
    assert 0.0 <= result["pmr"] <= 1.0
    assert set(result["baselines"]) >= BASELINE_NAMES
    for name, metrics in result["baselines"].items():
        assert 0.0 <= metrics["top1"] <= 1.0, name
        assert 0.0 <= metrics["pmr"] <= 1.0, name


@pytest.fixture(scope="module")
def plain_result(repo_env, exported_weights, tiny_dataset) -> dict:
    model = str(exported_weights / "glseqnet.onnx")
    return _evaluate(repo_env, "--model", model, "--data", str(tiny_dataset))


def test_evaluate_reports_model_and_baselines(plain_result, exported_weights):
    _check(plain_result, str(exported_weights / "glseqnet.onnx"))
    assert plain_result["box_jitter"] == 0.0


def test_evaluate_counts_every_state_of_the_dataset(plain_result, tiny_dataset):
    from export.dataset import load_states

    assert plain_result["n_states"] == len(load_states(tiny_dataset))


def test_evaluate_with_box_jitter_reports_it(repo_env, exported_weights, tiny_dataset):
    model = str(exported_weights / "glseqnet.onnx")
    result = _evaluate(
        repo_env, "--model", model, "--data", str(tiny_dataset), "--box-jitter", "0.1"
    )
    _check(result, model)
    assert result["box_jitter"] == 0.1


def test_harvests_without_a_new_image_split_as_the_sessions_answer_splits_them(
    exported_weights, tiny_dataset
):
    from export.evaluate import service_inpaint_scores
    from service.core.harvest import repainted

    doc = json.loads((tiny_dataset / "dataset.json").read_text())
    named = clear = 0
    for cid in doc["clusters"]:
        states = json.loads((tiny_dataset / cid / "annotations.json").read_text())["states"]
        first = {f["id"]: f["box"] for f in states[0]["fruits"]}
        for k in range(1, len(states)):
            picked = [first[states[j]["harvested"]] for j in range(k)]
            left = [first[f["id"]] for f in states[k]["fruits"]]
            if any(repainted(b, p) for b in left for p in picked):
                named += 1
            else:
                clear += 1
    r = service_inpaint_scores(exported_weights / "glseqnet.onnx", tiny_dataset, holes=(24,))
    row = r["24"]
    assert row["after_pick_named"]["states"] == named
    assert row["after_pick_clear"]["states"] == clear
    assert named + clear == row["states"] - len(doc["clusters"])
    assert named > 0  # the tiny set's clusters hold fruit that overlap


def test_harvests_without_a_new_image_are_scored_with_the_cards_prior(
    exported_weights, tiny_dataset, tmp_path
):
    import dataclasses
    import shutil

    from export.evaluate import harvest_walk, service_inpaint_scores
    from service.core.harvest import uncovered_share
    from service.runtime.card import HarvestPrior, ModelCard
    from service.runtime.ranker import Ranker

    plain = service_inpaint_scores(exported_weights / "glseqnet.onnx", tiny_dataset, holes=(24,))
    assert "without_prior" not in plain["24"]  # the tiny export's card has no prior
    weights = shutil.copytree(exported_weights, tmp_path / "weights")
    card = ModelCard.load(weights / "model.json")
    prior = HarvestPrior(uncovered_weight=1000.0, data=(), states=0, top1=0.0, top1_without=0.0)
    dataclasses.replace(card, harvest=prior).save(weights / "model.json")
    lifted = service_inpaint_scores(weights / "glseqnet.onnx", tiny_dataset, holes=(24,))["24"]
    assert lifted["without_prior"] == {k: plain["24"][k] for k in ("top1", "pmr")}
    # The first photos are scored as they are; only the states after a pick change.
    assert lifted["after_pick_clear"] == plain["24"]["after_pick_clear"]
    # At this weight the fruit with the largest share of the last pick's painting goes first
    # in every state after a pick that reached one.
    ranker = Ranker.from_files(weights / "glseqnet.onnx")
    hits, reached = [], 0
    for st in harvest_walk(ranker, tiny_dataset, 24):
        shares = np.array([uncovered_share(b, st.picked[-1]) for b in st.boxes]) if st.step else 0
        if st.step and shares.max() > 0:
            reached += 1
            hits.append(st.ranks[int(np.argmax(shares))] == 1)
        else:
            hits.append(st.ranks[int(np.argmax(st.scores))] == 1)
    assert reached > 0 and lifted["top1"] == pytest.approx(np.mean(hits))


def test_the_session_walk_scores_what_a_robots_session_answers(tmp_path):
    """The proxy's harvests without a new image are the answers of POST /sessions and
    POST /sessions/{id}/harvest, prior included, on the shipped weights."""
    from fastapi.testclient import TestClient

    from export.evaluate import session_walk
    from export.synth import SynthParams, generate
    from service.http.app import create_app
    from service.runtime.ranker import Ranker
    from tests.live import WEIGHTS, make_settings

    data = tmp_path / "clusters"
    generate(data, clusters=3, seed=57, params=SynthParams(), workers=1)
    ranker = Ranker.from_files(WEIGHTS / "glseqnet.onnx", backend="onnxruntime")
    assert ranker.uncovered_weight > 0  # the shipped card's prior is part of what is compared
    walked = list(session_walk(ranker, data))
    answers = []
    with TestClient(create_app(make_settings())) as client:
        for cid in json.loads((data / "dataset.json").read_text())["clusters"]:
            states = json.loads((data / cid / "annotations.json").read_text())["states"]
            fruits = [{"id": f["id"], "box": f["box"]} for f in states[0]["fruits"]]
            jpeg = (data / cid / states[0]["image"]).read_bytes()
            r = client.post(
                "/sessions",
                files={"image": ("c.jpg", jpeg, "image/jpeg")},
                data={"fruits": json.dumps(fruits)},
            )
            assert r.status_code == 201
            body = r.json()
            for k, st in enumerate(states):
                if k > 0:
                    report = {"fruit_id": states[k - 1]["harvested"], "step": k - 1}
                    body = client.post(f"/sessions/{body['session_id']}/harvest", json=report)
                    body = body.json()
                served = {f["id"]: f["score"] for f in body["fruits"]}
                answers.append([served[f["id"]] for f in st["fruits"]])
    assert len(walked) == len(answers) and any(st.prior.max() > 0 for st in walked)
    for st, served in zip(walked, answers, strict=True):
        assert st.scores + st.prior == pytest.approx(served, abs=1e-9)
