"""Two scored runs compared pair by pair (export.compare), on clusters written here."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from export.compare import compare, decisions, main, near_ties
from export.data.realdata import load_clusters

FRUITS = [
    {"id": "r1", "box": [0, 0, 40, 40]},
    {"id": "r2", "box": [30, 0, 70, 40]},
    {"id": "r3", "box": [60, 50, 90, 90]},
]
ENTRY = {  # r2 hangs behind r1; r3 is riper than r1
    "image": "p.jpg",
    "crop": [0, 0, 100, 100],
    "fruits": FRUITS,
    "blocked": {"r2": ["r1"]},
    "first_in": ["r1", "r3"],
    "before": [["r1", "r2"]],
    "ripe_before": [["r3", "r1"]],
}
ALL_FREE = ENTRY | {"image": "q.jpg", "blocked": {}, "first_in": ["r1", "r2", "r3"], "before": []}


def write_clusters(tmp_path: Path) -> Path:
    path = tmp_path / "clusters.json"
    path.write_text(json.dumps({"clusters": [ENTRY, ALL_FREE]}))
    return path


def write_scores(tmp_path: Path, name: str, clusters: Path, scores) -> Path:
    path = tmp_path / f"{name}.json"
    path.write_text(json.dumps({"clusters": [str(clusters)], "folds": [0, 1], "scores": scores}))
    return path


def test_a_decision_margin_is_positive_when_right_and_the_first_pick_needs_a_blocked_fruit(
    tmp_path,
):
    one, free = load_clusters(write_clusters(tmp_path))
    got = {d.kind: d for d in decisions(one, np.array([2.0, 2.5, 1.5]))}
    assert got["first"].pair == ("r1", "r2") and got["first"].margin == pytest.approx(-0.5)
    assert got["occlusion"].margin == pytest.approx(-0.5)  # the blocked r2 over its front r1
    assert got["ripeness"].margin == pytest.approx(-0.5)
    # where every candidate is free the first pick is free whatever the scores: no decision
    assert [d.kind for d in decisions(free, np.array([0.0, 1.0, 2.0]))] == ["ripeness"]


def test_compare_lists_each_pair_the_runs_answer_differently_with_both_margins(tmp_path):
    clusters = load_clusters(write_clusters(tmp_path))
    a = [np.array([3.0, 1.0, 3.05]), np.array([1.0, 0.0, 2.0])]
    b = [np.array([3.0, 1.0, 2.0]), np.array([1.0, 0.0, 2.0])]
    got = compare(clusters, a, b)
    assert got["right"] == {"first": [1, 1], "occlusion": [1, 1], "ripeness": [2, 1]}
    assert [(d["kind"], d["pair"]) for d in got["differ"]] == [("ripeness", "r3 before r1")]
    assert got["differ"][0]["margins"] == pytest.approx([0.05, -1.0])
    ties = near_ties(got["all"][0], 0.1)
    assert [(t.kind, t.margin) for t in ties] == [("ripeness", pytest.approx(0.05))]
    with pytest.raises(SystemExit, match="did not score the same clusters"):
        compare(clusters, a[:1], b)


def test_the_command_reads_two_runs_scores_and_prints_what_differs(tmp_path, capsys):
    clusters = write_clusters(tmp_path)
    a = write_scores(tmp_path, "a", clusters, [[3.0, 1.0, 3.05], [1.0, 0.0, 2.0]])
    b = write_scores(tmp_path, "b", clusters, [[3.0, 1.0, 2.0], [1.0, 0.0, 2.0]])
    out = tmp_path / "compare.json"
    main([str(a), str(b), "--json", str(out)])
    printed = capsys.readouterr().out
    assert "answered differently: 1" in printed
    assert "p@0,0 ripeness r3 before r1: A +0.050, B -1.000" in printed
    doc = json.loads(out.read_text())
    assert doc["right"]["ripeness"] == [2, 1] and len(doc["near_ties"][0]) == 1
    # export.real's --json holds one list per model and names no cluster file
    real = tmp_path / "real.json"
    rows = {"model (onnxruntime)": [[1, 2, 3], [1, 2, 3]], "other": [[1, 3, 0.5], [1, 2, 3]]}
    real.write_text(json.dumps({"scores": rows}))
    main([str(real), str(real), "--clusters", str(clusters), "--method", "model (onnxruntime)"])
    assert "answered differently: 0" in capsys.readouterr().out
    main(
        [
            str(real),
            str(real),
            "--clusters",
            str(clusters),
            "--method",
            "other",
            "model (onnxruntime)",
        ]
    )
    printed = capsys.readouterr().out  # A puts the blocked r2 first, B the free r3
    assert "p@0,0 first r1 (free) over r2 | r3 (free) over r2: A -2.000, B +1.000" in printed
    with pytest.raises(SystemExit, match="give --clusters"):
        main([str(real), str(a)])
    with pytest.raises(SystemExit, match="no model 'x'"):
        main([str(real), str(a), "--clusters", str(clusters), "--method", "x"])
