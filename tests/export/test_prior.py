"""export.prior: the harvest prior's weight is the grid's best on the states it is fitted on,
and the command records it in the model card, where the service reads it."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from export import prior
from service.runtime.card import ModelCard


def _state(uncovered_first: bool):
    # The model scores fruit 0 first; fruit 1 lay half inside the pick's painted box.
    scores, shares = np.array([1.0, 0.0, -1.0]), np.array([0.0, 0.5, 0.0])
    ranks = np.array([2, 1, 3]) if uncovered_first else np.array([1, 2, 3])
    return scores, shares, ranks


def test_the_fit_takes_the_smallest_weight_that_orders_most_states_right():
    rows = [_state(True)] * 3 + [_state(False)]
    weight, curve = prior.fit(rows, grid=(0.0, 1.0, 2.0, 3.0, 4.0))
    # 0.5 of the share must beat a score gap of 1: weights over 2 lift fruit 1 first.
    assert weight == 3.0 and curve == [0.25, 0.25, 0.25, 0.75, 0.75]


def test_no_weight_is_fitted_where_the_uncovered_fruit_is_never_first():
    weight, curve = prior.fit([_state(False)] * 4, grid=(0.0, 1.0, 4.0))
    assert weight == 0.0 and curve == [1.0, 1.0, 0.0]


def test_fitting_on_nothing_is_refused():
    with pytest.raises(ValueError, match="no state after a pick"):
        prior.fit([])


def test_the_command_records_the_prior_in_the_card(
    exported_weights, tiny_dataset, tmp_path, capsys
):
    weights = shutil.copytree(exported_weights, tmp_path / "weights")  # the shared one stays
    model = weights / "glseqnet.onnx"
    assert prior.main(["--model", str(model), "--data", str(tiny_dataset), "--card"]) == 0
    printed = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    card = ModelCard.load(weights / "model.json")
    assert card.harvest is not None and card.harvest.to_dict() == printed
    assert card.uncovered_weight in prior.GRID
    # Fitted on every state after a pick of the dataset: all but each cluster's first.
    doc = json.loads((tiny_dataset / "dataset.json").read_text())
    states = sum(
        len(json.loads((tiny_dataset / c / "annotations.json").read_text())["states"]) - 1
        for c in doc["clusters"]
    )
    assert card.harvest.states == states and card.harvest.data == (str(tiny_dataset),)
