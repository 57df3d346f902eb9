"""Exact blocked flags in synthetic datasets, and RankNet's (blocked, free) pair weight."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from export.dataset import inpainted_copy, load_states
from export.proxy import blocked_flags
from export.train import TrainConfig, blocked_tensor, train
from export.training.losses import blocked_pair_weights, ranknet_loss


def test_generated_states_carry_the_rules_blocked_flags(tiny_dataset):
    rule = blocked_flags(tiny_dataset)
    states = load_states(tiny_dataset)
    assert states and all(st.blocked is not None for st in states)
    for st in states:
        expected = [rule[(st.cluster_id, st.index)][fid] for fid in st.ids]
        assert st.blocked.tolist() == expected
    assert any(st.blocked.any() for st in states)  # the set holds blocked fruit at all


def test_inpainted_harvests_keep_each_states_own_flags(tiny_dataset, tmp_path):
    copy = inpainted_copy(tiny_dataset, tmp_path / "inpainted")
    exact = {(st.cluster_id, st.index): st for st in load_states(tiny_dataset)}
    painted = load_states(copy)
    assert len(painted) == len(exact)
    for st in painted:
        ref = exact[(st.cluster_id, st.index)]
        by_id = dict(zip(ref.ids, ref.blocked.tolist(), strict=True))
        assert st.blocked is not None
        assert st.blocked.tolist() == [by_id[i] for i in st.ids]


def test_imported_fruit_without_flags_give_none(tiny_dataset, tmp_path):
    import shutil

    copy = tmp_path / "noflags"
    shutil.copytree(tiny_dataset, copy)
    for ann_path in copy.glob("*/annotations.json"):
        ann = json.loads(ann_path.read_text())
        for st in ann["states"]:
            st["fruits"][0].pop("blocked")
        ann_path.write_text(json.dumps(ann))
    states = load_states(copy)
    assert all(st.blocked is None for st in states)
    flags = blocked_tensor(states[:2], 9)
    assert (flags == -1).all()


def test_pair_weight_scales_only_blocked_free_pairs():
    blocked = torch.tensor([[0, 1, 0, -1]])
    w = blocked_pair_weights(blocked, 4.0)[0]
    assert w[0, 1] == w[1, 0] == w[1, 2] == 4.0
    assert w[0, 2] == 1.0  # free, free
    assert w[1, 3] == w[3, 0] == 1.0  # unknown fruit


def test_both_blocked_weight_scales_only_pairs_of_two_blocked_fruit():
    blocked = torch.tensor([[1, 1, 0, -1]])
    w = blocked_pair_weights(blocked, 3.0, both_blocked=2.0)[0]
    assert w[0, 1] == w[1, 0] == 2.0  # blocked, blocked
    assert w[0, 2] == w[2, 1] == 3.0  # blocked, free
    assert w[0, 3] == w[3, 1] == w[2, 3] == 1.0  # an unknown fruit


def test_both_free_weight_scales_only_pairs_of_two_free_fruit():
    blocked = torch.tensor([[0, 0, 1, -1]])
    w = blocked_pair_weights(blocked, 1.0, both_free=3.0)[0]
    assert w[0, 1] == w[1, 0] == 3.0  # free, free
    assert w[0, 2] == w[2, 1] == 1.0  # free, blocked
    assert w[0, 3] == w[3, 1] == w[2, 3] == 1.0  # an unknown fruit


def test_weighted_ranknet_leans_on_the_blocked_pair():
    ranks = torch.tensor([[1, 2, 3]])  # fruit 0 and 1 free, fruit 2 blocked
    mask = torch.ones(1, 3)
    flags = torch.tensor([[0, 0, 1]])
    # The blocked fruit scores first: only its pairs are wrong.
    scores = torch.tensor([[0.0, -1.0, 2.0]])
    plain = ranknet_loss(scores, ranks, mask)
    same = ranknet_loss(scores, ranks, mask, blocked_pair_weights(flags, 1.0))
    heavy = ranknet_loss(scores, ranks, mask, blocked_pair_weights(flags, 5.0))
    assert torch.isclose(plain, same)
    assert heavy > plain
    # A swap of the two free fruit weighs less against the blocked pairs once they are right.
    swapped = torch.tensor([[-1.0, 0.0, -3.0]])
    assert ranknet_loss(swapped, ranks, mask, blocked_pair_weights(flags, 5.0)) < ranknet_loss(
        swapped, ranks, mask
    )


def test_a_run_with_blocked_weight_trains_and_records_it(tiny_dataset, tmp_path):
    out = tmp_path / "run"
    config = TrainConfig(
        data=[tiny_dataset],
        val=tiny_dataset,
        out=out,
        epochs=1,
        max_steps=2,
        batch_size=4,
        threads=1,
        quiet=True,
        blocked_weight=3.0,
        both_blocked_weight=2.0,
    )
    train(config)
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["blocked_weight"] == 3.0
    assert metrics["both_blocked_weight"] == 2.0
    assert np.isfinite(metrics["history"][0]["train_loss"])


def test_blocked_weight_needs_ranknet(tiny_dataset, tmp_path):
    config = TrainConfig(
        data=[tiny_dataset],
        val=tiny_dataset,
        out=tmp_path / "r",
        loss="listnet",
        blocked_weight=2.0,
    )
    with pytest.raises(SystemExit, match="--loss ranknet"):
        train(config)


def test_inpainted_copy_at_the_service_hole_size_is_the_harvest_the_service_paints(
    tiny_dataset, tmp_path
):
    """``--hole-px 24`` trains on the states a harvest without a new image makes: each state
    is the first image with every fruit picked so far painted out by ``remove_fruit`` at the
    service's hole size, pixel for pixel (a PNG, so nothing is lost on the way)."""
    from export.data.images import read_bgr
    from service.runtime.inpaint import MAX_HOLE_PX, remove_fruit

    copy = inpainted_copy(tiny_dataset, tmp_path / "served", max_hole_px=MAX_HOLE_PX)
    full = inpainted_copy(tiny_dataset, tmp_path / "full")
    assert json.loads((copy / "dataset.json").read_text())["inpaint_max_hole_px"] == MAX_HOLE_PX
    differs = 0
    for ann_path in sorted(copy.glob("*/annotations.json")):
        states = json.loads(ann_path.read_text())["states"]
        image = read_bgr(ann_path.parent / states[0]["image"])
        first = {f["id"]: f["box"] for f in states[0]["fruits"]}
        for k in range(1, len(states)):
            image = remove_fruit(image, first[states[k - 1]["harvested"]], max_hole_px=MAX_HOLE_PX)
            written = read_bgr(ann_path.parent / states[k]["image"])
            assert np.array_equal(written, image), (ann_path.parent.name, k)
            other = read_bgr(full / ann_path.parent.name / states[k]["image"])
            differs += not np.array_equal(other, written)
    assert differs > 0  # the tiny set's fruit are wider than 24 px: full resolution differs


def test_inpainted_copy_with_other_holes_is_made_again_and_a_dataset_is_never_replaced(
    tiny_dataset, tmp_path
):
    import shutil

    from export.dataset import main

    copy = inpainted_copy(tiny_dataset, tmp_path / "copy")  # full resolution
    assert json.loads((copy / "dataset.json").read_text())["inpaint_max_hole_px"] is None
    inpainted_copy(tiny_dataset, copy, max_hole_px=24)
    assert json.loads((copy / "dataset.json").read_text())["inpaint_max_hole_px"] == 24
    theirs = tmp_path / "theirs"  # a dataset of the user's, named as --out by mistake
    shutil.copytree(tiny_dataset, theirs)
    with pytest.raises(ValueError, match="no inpainted copy"):
        inpainted_copy(tiny_dataset, theirs, max_hole_px=24)
    assert sorted(p.name for p in theirs.iterdir()) == sorted(
        p.name for p in tiny_dataset.iterdir()
    )
    assert (
        main(["inpaint", "--from", str(tiny_dataset), "--out", str(theirs), "--hole-px", "24"]) == 2
    )
    # Nor is it once its own states were painted at those holes, or with no hole limit.
    assert main(["states", str(theirs), "--hole-px", "24"]) == 0
    for holes in (24, None):
        with pytest.raises(ValueError, match="no inpainted copy"):
            inpainted_copy(tiny_dataset, theirs, max_hole_px=holes)
    with pytest.raises(SystemExit):
        main(["inpaint", "--from", str(tiny_dataset), "--out", str(copy), "--hole-px", "0"])
