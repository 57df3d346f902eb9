"""The sim-to-real work: the greenhouse style, hard cases, the proxy, resuming a run."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import torch

from export import hardcases
from export.evaluation.baselines import BASELINES
from export.proxy import (
    blocked_flags,
    blocked_order_accuracy,
    build_sets,
    first_free_rate,
    markdown,
    pair_accuracy,
    score_set,
)
from export.synth import MIN_VISIBLE, SynthParams, current_rule, generate, make_cluster
from export.training.model import GLSeqNet, GLSeqNetConfig, box_geometry, crop_box_mask
from export.visualize import blocked_first
from service.runtime.ranker import Ranker


def _first_states(style: str, n: int = 40) -> list[dict]:
    return [make_cluster(5, i, SynthParams(style=style))[1][0] for i in range(n)]


def test_greenhouse_style_holds_slivers_the_classic_style_filters_out():
    slivers = [
        m
        for st in _first_states("greenhouse")
        for m in st["priorities"].values()
        if m["visible"] < MIN_VISIBLE
    ]
    assert slivers, "no mostly hidden fruit in 40 greenhouse clusters"
    assert all(m["blocked"] for m in slivers if m["visible"] < 0.2)
    classic = [m for st in _first_states("classic") for m in st["priorities"].values()]
    assert min(m["visible"] for m in classic) >= MIN_VISIBLE


def test_styles_are_recorded_and_an_unknown_one_is_refused(tmp_path):
    generate(tmp_path / "h", clusters=2, seed=3, params=SynthParams(style="heldout"), workers=1)
    ann = json.loads((tmp_path / "h" / "c00000" / "annotations.json").read_text())
    assert ann["scene"]["style"] == "heldout"
    assert ann["scene"]["background"]["kind"] in ("sky", "concrete")
    with pytest.raises(ValueError, match="style must be one of"):
        make_cluster(1, 0, SynthParams(style="photoreal"))


@pytest.mark.parametrize("family", hardcases.FAMILIES)
def test_hard_case_holds_its_configuration(family):
    scene, first, _ = hardcases.make_case(family, seed=7, index=0)
    pr = first["priorities"]
    blocked = [k for k, m in pr.items() if m["blocked"]]
    free = [k for k, m in pr.items() if not m["blocked"]]
    assert blocked and free
    # Every free fruit is picked before every blocked one.
    order = first["order"]
    assert max(order.index(k) for k in free) < min(order.index(k) for k in blocked)
    if family == "sliver":
        hidden = min(blocked, key=lambda k: pr[k]["visible"])
        assert pr[hidden]["visible"] < 0.3
        ripeness = {f["id"]: f["ripeness"] for f in scene["fruits"]}
        assert ripeness[hidden] == max(ripeness[k] for k in pr)  # the reddest is hidden


def test_blocked_flags_and_pair_accuracy_on_a_hard_case_set(tmp_path):
    hardcases.generate(tmp_path, per_family=3, seed=7, families=["sliver"])
    flags = blocked_flags(tmp_path / "sliver")
    assert len(flags) == 3
    for by_fruit in flags.values():
        assert any(by_fruit.values()) and not all(by_fruit.values())
    # Scores that put every free fruit first get every pair right, the reverse none.
    ranked = [
        (np.array([1.0, 0.0]), [False, True]),
        (np.array([3.0, 2.0, 1.0]), [False] * 2 + [True]),
    ]
    assert pair_accuracy(ranked) == (1.0, 3)
    reversed_ = [(-s, b) for s, b in ranked]
    assert pair_accuracy(reversed_) == (0.0, 3)


def test_blocked_order_counts_only_pairs_of_two_blocked_fruit():
    # Fruit 0 free; 1, 2 and 3 blocked, ranked 2, 3, 4. Swapping 2 and 3 costs one pair of
    # three; the free fruit's place does not count.
    blocked = [False, True, True, True]
    ranks = np.array([1, 2, 3, 4])
    assert blocked_order_accuracy([(np.array([0.0, 3.0, 2.0, 1.0]), blocked, ranks)]) == (1.0, 3)
    swapped = np.array([9.0, 2.0, 3.0, 1.0])
    acc, n = blocked_order_accuracy([(swapped, blocked, ranks)])
    assert (acc, n) == (pytest.approx(2 / 3), 3)
    assert blocked_order_accuracy([(np.array([1.0, 0.0]), [False, True], ranks[:2])])[1] == 0


def test_first_pick_free_counts_only_states_that_hold_both_kinds():
    # A riper blocked fruit scored first is the gripper's error; a state of free fruit only
    # (or of blocked only) has no wrong first pick of that kind and does not count.
    right = (np.array([2.0, 3.0]), [True, False])
    wrong = (np.array([3.0, 2.0, 1.0]), [True, False, False])
    all_free = (np.array([1.0, 0.0]), [False, False])
    assert first_free_rate([right, wrong, all_free]) == (0.5, 2)
    rate, n = first_free_rate([all_free, (np.array([0.0]), [True])])
    assert n == 0 and np.isnan(rate)


def test_the_proxy_table_shows_both_pair_kinds_for_a_model_and_every_heuristic(
    tmp_path, exported_weights
):
    hardcases.generate(tmp_path, per_family=3, seed=7, families=["big_blocked"])
    model = Ranker.from_files(exported_weights / "glseqnet.onnx")
    rows = score_set({"model": model}, tmp_path / "big_blocked")
    assert set(rows) == {"model", *BASELINES}
    assert rows and all(r["states"] > 0 and r["pairs"] > 0 for r in rows.values())
    table = markdown({"sets": {"big_blocked": rows}, "inpainted": {}})
    assert "blocked/blocked order" in table and "first pick free" in table
    assert all(r["first_free_states"] > 0 for r in rows.values())  # big blocked: both kinds
    for name, r in rows.items():
        assert f"| {name} | {r['top1']:.3f} | {r['pmr']:.3f} | {r['first_free']:.3f} |" in table


def test_blocked_first_sheet_counts_the_states_the_proxy_counts(tmp_path, exported_weights):
    hardcases.generate(tmp_path, per_family=4, seed=7, families=["big_blocked"])
    model = exported_weights / "glseqnet.onnx"
    data = tmp_path / "big_blocked"
    counts = blocked_first(model, data, tmp_path / "sheet.jpg")["big_blocked"]
    row = score_set({"model": Ranker.from_files(model)}, data)["model"]
    assert counts["states"] == row["first_free_states"] > 0
    assert counts["blocked_first"] == round((1 - row["first_free"]) * counts["states"])
    assert 0 <= counts["riper"] <= counts["blocked_first"]
    assert (tmp_path / "sheet.jpg").exists() == (counts["blocked_first"] > 0)
    # Against itself a model never picks free where it picks blocked.
    same = blocked_first(model, data, tmp_path / "none.jpg", than=model)["big_blocked"]
    assert same["blocked_first"] == 0 and not (tmp_path / "none.jpg").exists()


def test_box_mask_marks_the_box_inside_its_crop():
    boxes = torch.tensor([[[0.1, 0.1, 0.3, 0.2]]])  # twice as wide as tall
    m = crop_box_mask(boxes, 56, 0.15)[0, 0, 0]
    width, height = m.sum(1).max().item(), m.sum(0).max().item()  # cells per row, per column
    assert width == pytest.approx(56 / 1.3, abs=2)  # the long side spans 1 / (1 + 2 * margin)
    assert height == pytest.approx(56 / 1.3 / 2, abs=2)


def test_geometry_sees_which_box_lies_inside_another():
    boxes = torch.tensor([[[0.0, 0.0, 0.5, 0.5], [0.4, 0.4, 0.5, 0.5], [0.8, 0.8, 0.9, 0.9]]])
    per_fruit, pairs = box_geometry(boxes, torch.ones(1, 3))
    in_others = per_fruit[0, :, 5]
    assert in_others[1] == pytest.approx(1.0)  # the small box lies wholly in the big one
    assert in_others[2] == 0.0
    assert pairs[0, 1, 0, 0] == pytest.approx(1.0) and pairs[0, 0, 1, 1] == pytest.approx(1.0)


def test_candidates_change_each_others_scores_only_with_attention():
    torch.manual_seed(0)
    g, loc = torch.randn(1, 3, 112, 112), torch.randn(1, 3, 3, 56, 56)
    boxes = torch.tensor([[[0.1, 0.1, 0.3, 0.3], [0.25, 0.2, 0.45, 0.4], [0.6, 0.6, 0.8, 0.8]]])
    for attention, changes in ((0, False), (1, True)):
        model = GLSeqNet(GLSeqNetConfig(local_mask=True, geometry=True, attention=attention))
        model.eval()
        with torch.no_grad():
            full = model(g, loc, torch.ones(1, 3), boxes)[0, 0]
            moved = boxes.clone()
            moved[0, 2] = torch.tensor([0.7, 0.1, 0.9, 0.3])  # another fruit moves
            # Geometry alone still reads the moved fruit's overlap with the first: none
            # either way, so only attention lets the first fruit's score change.
            again = model(g, loc, torch.ones(1, 3), moved)[0, 0]
        assert (abs(float(full - again)) > 1e-6) == changes


def _train_argv(data, out, *extra) -> list[str]:
    return [
        "--data",
        str(data),
        "--val",
        str(data),
        "--out",
        str(out),
        "--epochs",
        "3",
        "--batch-size",
        "4",
        "--threads",
        "1",
        "--quiet",
        "--local-mask",
        "--geometry",
        "--attention",
        "1",
        *extra,
    ]


def test_a_run_killed_and_resumed_ends_where_an_uninterrupted_one_does(
    tiny_dataset, tmp_path, repo_env
):
    from export.train import parse_args, train

    whole = tmp_path / "whole"
    train(parse_args(_train_argv(tiny_dataset, whole)))
    cut = tmp_path / "cut"
    cmd = [sys.executable, "-m", "export.train", *_train_argv(tiny_dataset, cut)]
    proc = subprocess.Popen(cmd, env=repo_env, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 600
        while not (cut / "last.pt").exists() and proc.poll() is None:
            assert time.monotonic() < deadline
            time.sleep(0.05)
        proc.send_signal(signal.SIGKILL)  # during the second epoch (or later)
    finally:
        proc.wait()
    done = torch.load(cut / "last.pt", weights_only=False)["epoch"]
    summary = train(parse_args(_train_argv(tiny_dataset, cut, "--resume")))
    assert summary["epochs"] == 3
    a = torch.load(whole / "last.pt", weights_only=False)
    b = torch.load(cut / "last.pt", weights_only=False)
    assert [h["val"] for h in a["history"]] == [h["val"] for h in b["history"]], f"cut at {done}"
    for name, value in a["model"].items():
        assert torch.equal(value, b["model"][name]), name


def test_resume_refuses_another_schedule(tiny_dataset, tmp_path):
    from export.train import parse_args, train

    out = tmp_path / "run"
    train(parse_args(_train_argv(tiny_dataset, out, "--epochs", "1")))
    with pytest.raises(SystemExit, match="give the same --epochs"):
        train(parse_args(_train_argv(tiny_dataset, out, "--epochs", "5", "--resume")))


def test_the_proxy_replaces_sets_labelled_by_an_older_rule(tmp_path):
    sets = build_sets(tmp_path, clusters=2, per_family=1)
    assert all(current_rule(p) for p in sets.values())
    doc_path = sets["greenhouse"] / "dataset.json"
    doc = json.loads(doc_path.read_text())
    doc["generator"].pop("rule")  # as rule 1 wrote it
    doc_path.write_text(json.dumps(doc))
    (sets["greenhouse"] / "stale.txt").write_text("from the old set")
    kept = (sets["classic"] / "dataset.json").stat().st_mtime_ns
    again = build_sets(tmp_path, clusters=2, per_family=1)
    assert current_rule(again["greenhouse"])
    assert not (again["greenhouse"] / "stale.txt").exists()
    assert (again["classic"] / "dataset.json").stat().st_mtime_ns == kept  # current: reused


def test_an_attention_layer_added_on_a_trained_model_keeps_its_scores():
    from export.training.checkpoint import transfer_weights

    torch.manual_seed(0)
    one = GLSeqNet(GLSeqNetConfig(local_mask=True, geometry=True, attention=1)).eval()
    two = GLSeqNet(GLSeqNetConfig(local_mask=True, geometry=True, attention=2)).eval()
    fresh = transfer_weights(two, one.state_dict())
    assert fresh and all(name.startswith("attention.1.") for name in fresh)
    g, loc = torch.randn(2, 3, 112, 112), torch.randn(2, 4, 3, 56, 56)
    mask = torch.tensor([[1.0, 1, 1, 0], [1, 1, 1, 1]])
    boxes = torch.tensor([[0.1, 0.1, 0.4, 0.4], [0.3, 0.2, 0.6, 0.5], [0.6, 0.6, 0.9, 0.9]] * 2)
    boxes = torch.cat([boxes.view(2, 3, 4), torch.full((2, 1, 4), 0.5)], 1)
    boxes[:, 3, 2:] = 0.7
    with torch.no_grad():
        assert torch.allclose(one(g, loc, mask, boxes), two(g, loc, mask, boxes), atol=1e-5)
        # Trained away from zero, the new layer changes them.
        torch.nn.init.normal_(two.attention[1].out.weight)
        assert not torch.allclose(one(g, loc, mask, boxes), two(g, loc, mask, boxes), atol=1e-3)


def test_the_proxy_without_a_model_says_so(tmp_path):
    with pytest.raises(ValueError, match="at least one model"):
        score_set({}, tmp_path)
