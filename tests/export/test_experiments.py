"""The experiment harness at its smoke budget: every command runs and its report is filled.

Checks the shape of what a user reads (cached rows, the generated page, the figures), never
how well a two-step training run ranks."""

from __future__ import annotations

import json

import pytest

from export.evaluation.baselines import BASELINES
from export.experiments.cli import main
from export.experiments.grids import GRIDS, SEEDS, Row, datasets
from export.experiments.report import report
from export.experiments.rows import run_row


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    root = tmp_path_factory.mktemp("experiments")
    common = ["--budget", "smoke", "--data-root", str(root / "data"), "--runs", str(root / "runs")]
    results = root / "results"
    commands = ("table1", "table2", "losses", "ablation", "closedloop", "robustness", "cost")
    for command in commands:
        main([command, *common, "--results", str(results)])
    main(["latency", *common, "--results", str(results)])
    return root, results


def test_every_row_of_every_grid_is_cached_with_its_figures(smoke):
    _, results = smoke
    names = {r.name for rows in GRIDS.values() for r in rows}
    assert names <= {p.stem for p in results.glob("*.json")}
    row = json.loads((results / "ranknet-g112-l56.json").read_text())
    for key in ("top1", "pmr", "gmac", "train_seconds", "epochs_to_best", "history"):
        assert key in row, key
    assert row["budget"]["name"] == "smoke"
    assert row["data"]["test"]["seed"] == SEEDS["test"]
    assert 0.0 <= row["top1"] <= 1.0 and row["test_states"] > 0
    assert row["latency_ms"]["onnxruntime"] > 0
    # FLOPs grow with the resolution as in the paper's Table 2.
    gmac = {g: json.loads((results / f"ranknet-g{g}-l56.json").read_text())["gmac"]
            for g in (56, 112, 224)}  # fmt: skip
    assert gmac[56] < gmac[112] < gmac[224]


def test_a_cached_row_is_not_trained_again(smoke):
    root, results = smoke
    path = results / "mse-g56-l56.json"
    before = path.read_text()
    data = datasets("smoke", root / "data")
    again = run_row(Row("mse"), "smoke", data, root / "runs", results)
    assert path.read_text() == before
    assert again["top1"] == json.loads(before)["top1"]


def test_a_row_trained_but_not_scored_is_scored_without_training_again(smoke):
    """A run stopped after training (killed while scoring) resumes at the scoring."""
    root, results = smoke
    path = results / "listnet-g56-l56.json"
    before = json.loads(path.read_text())
    path.unlink()
    metrics = root / "runs" / "listnet-g56-l56" / "metrics.json"
    trained = metrics.read_text()
    data = datasets("smoke", root / "data")
    again = run_row(Row("listnet"), "smoke", data, root / "runs", results)
    assert metrics.read_text() == trained  # not trained again
    assert again["top1"] == before["top1"] and again["train_seconds"] == before["train_seconds"]
    assert json.loads(path.read_text())["top1"] == before["top1"]


def test_row_selects_rows_of_a_grid_and_refuses_unknown_ones(smoke):
    root, results = smoke
    common = ["--budget", "smoke", "--data-root", str(root / "data"), "--runs", str(root / "runs")]
    with pytest.raises(SystemExit, match="no such row in table1: nope"):
        main(["table1", *common, "--results", str(results), "--row", "nope"])


def test_report_has_every_section_with_paper_numbers_beside_ours(smoke):
    _, results = smoke
    text = (results / "results.md").read_text()
    titles = ("Table 1", "Table 2", "Losses", "Ablation", "Closed-loop", "Robustness", "Training")
    for title in titles:
        assert f"## {title}" in text, title
    assert "| ranknet-g56-l56 | 56 | 56 | ranknet |" in text
    assert "| 0.950 | 0.970 |" in text  # the paper's 56/56 RankNet row
    assert "not run yet" not in text
    assert "| 224/224 |" in text  # the cost table projects every resolution
    for fig in ("fig4_training_loss.png", "fig5_validation.png", "fig8_global_resolution.png"):
        assert (results / "results_figures" / fig).stat().st_size > 1000


def test_closed_loop_rule_never_makes_an_avoidable_blocked_pick(smoke):
    _, results = smoke
    doc = json.loads((results / "closedloop.json").read_text())
    pol = doc["policies"]
    assert set(pol) == {"model", "rule", *BASELINES}
    assert len({p["picks"] for p in pol.values()}) == 1  # every policy clears every cluster
    assert pol["rule"]["avoidable_blocked_picks"] == 0
    for p in pol.values():
        assert 0 <= p["avoidable_blocked_picks"] <= p["blocked_picks"] <= p["picks"]
        assert p["blocked_pick_rate"] == p["blocked_picks"] / p["picks"]


def test_robustness_covers_jitter_and_the_shifted_set(smoke):
    _, results = smoke
    doc = json.loads((results / "robustness.json").read_text())
    assert list(doc["sets"]) == [
        "jitter 0.00",
        "jitter 0.05",
        "jitter 0.10",
        "jitter 0.20",
        "shifted",
    ]
    assert all("reddest_first" in s["baselines"] for s in doc["sets"].values())


def test_a_missing_row_is_reported_as_not_run(tmp_path):
    (tmp_path / "r").mkdir()
    text = report(tmp_path / "r", tmp_path / "results.md")
    assert text.count("not run yet") == sum(len(g) for g in GRIDS.values())
