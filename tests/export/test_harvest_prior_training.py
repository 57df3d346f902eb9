"""Training with the harvest prior: an inpainted copy's states after a pick name the box
painted out before them, and ``--harvest-prior`` adds the service's prior to their scores
before the loss, so the network learns what the prior leaves."""

from __future__ import annotations

import json

import numpy as np
import torch

from export.dataset import inpainted_copy, load_states
from export.train import TrainConfig, prior_tensor, train
from service.core.harvest import uncovered_prior


def test_an_inpainted_copys_states_name_the_fruit_painted_out_before_them(tiny_dataset, tmp_path):
    copy = inpainted_copy(tiny_dataset, tmp_path / "inpainted")
    exact = {(st.cluster_id, st.index): st for st in load_states(tiny_dataset)}
    assert all(st.picked is None for st in exact.values())  # rendered again: nothing painted
    painted = load_states(copy)
    assert any(st.picked is not None for st in painted)
    for st in painted:
        if st.index == 0:
            assert st.picked is None
            continue
        before = exact[(st.cluster_id, st.index - 1)]
        gone = set(before.ids) - set(st.ids)  # the fruit harvested in the state before
        assert len(gone) == 1
        first = exact[(st.cluster_id, 0)]
        box = first.boxes[first.ids.index(gone.pop())]
        assert np.allclose(st.picked, box)  # the first photo's box, where it was painted


def test_the_prior_tensor_is_the_services_prior_padded(tiny_dataset, tmp_path):
    painted = load_states(inpainted_copy(tiny_dataset, tmp_path / "inpainted"))
    states = [*[st for st in painted if st.picked is not None][:3], painted[0]]
    n = max(len(st.ids) for st in states) + 1
    out = prior_tensor(states, n, 7.25)
    assert out.shape == (4, n)
    for k, st in enumerate(states[:3]):
        want = uncovered_prior(7.25, st.boxes.astype(np.float64), st.picked)
        assert torch.allclose(out[k, : len(st.ids)], torch.from_numpy(want).float())
        assert (out[k, len(st.ids) :] == 0).all()  # padding
    assert (out[3] == 0).all()  # a first photo gets nothing


def test_a_run_with_the_harvest_prior_trains_and_records_it(tiny_dataset, tmp_path):
    copy = inpainted_copy(tiny_dataset, tmp_path / "inpainted")
    out = tmp_path / "run"
    config = TrainConfig(
        data=[tiny_dataset, copy],
        val=tiny_dataset,
        out=out,
        epochs=1,
        max_steps=2,
        batch_size=4,
        threads=1,
        quiet=True,
        harvest_prior=7.25,
    )
    train(config)
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["harvest_prior"] == 7.25
    assert np.isfinite(metrics["history"][0]["train_loss"])
