"""Exact blocked flags in synthetic datasets, and RankNet's (blocked, free) pair weight."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from export.dataset import inpainted_copy, load_states
from export.losses import blocked_pair_weights, ranknet_loss
from export.proxy import blocked_flags
from export.train import TrainConfig, blocked_tensor, train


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
