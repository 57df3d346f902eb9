"""The lighting study (export.experiments.lighting): cross-validated runs under other light."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import torch

from export.experiments.lighting import (
    CHANGES,
    fold_models,
    format_table,
    grayworld,
    lowres,
    main,
    run_and_share,
)
from export.training.checkpoint import read_checkpoint

ROOT = Path(__file__).resolve().parents[2]
CLUSTERS = ROOT.parent / "shared" / "real" / "tomato_plant" / "clusters.json"
BASE = ROOT / "weights" / "base" / "glseqnet-base.pt"


def test_grayworld_balances_a_cast_and_lowres_keeps_the_photo_size():
    rng = np.random.default_rng(0)
    pink = (rng.uniform(60, 120, (40, 60, 3)) * np.array([1.3, 0.7, 1.4])).astype(np.uint8)
    means = grayworld(pink).reshape(-1, 3).mean(0)
    assert means.max() - means.min() < 2.0  # one grey, where the LED cast spread them by ~60
    assert lowres(pink).shape == pink.shape
    assert set(CHANGES) == {"none", "grayworld", "warm", "dark", "lowres"}


def test_a_run_at_a_base_share_mixes_the_base_into_each_fold_as_the_recipe_soup_does(tmp_path):
    ckpt = read_checkpoint(BASE)
    moved = {**ckpt, "model": {k: v + 1.0 if v.is_floating_point() else v
                               for k, v in ckpt["model"].items()}}  # fmt: skip
    (tmp_path / "run" / "fold-0").mkdir(parents=True)
    torch.save(moved, tmp_path / "run" / "fold-0" / "last.pt")
    assert run_and_share(tmp_path / "run") == (tmp_path / "run", 0.0)
    assert run_and_share(Path(f"{tmp_path / 'run'}@0.25")) == (tmp_path / "run", 0.25)
    plain = fold_models(tmp_path / "run", [0], BASE)[0][0].state_dict()
    mixed = fold_models(Path(f"{tmp_path / 'run'}@0.25"), [0], BASE)[0][0].state_dict()
    name = next(k for k, v in ckpt["model"].items() if v.is_floating_point())
    base = ckpt["model"][name]
    assert torch.allclose(plain[name], base + 1.0)
    assert torch.allclose(mixed[name], base + 0.75, atol=1e-5)  # a quarter of the way back


@pytest.mark.skipif(not CLUSTERS.is_file(), reason=f"{CLUSTERS} is absent: no real photos here")
def test_a_run_of_the_base_weights_scores_as_the_base_under_every_change(tmp_path, capsys):
    doc = json.loads(CLUSTERS.read_text())
    small = tmp_path / "clusters.json"
    small.write_text(json.dumps({"root": str(CLUSTERS.parent), "clusters": doc["probes"][:4]}))
    run = tmp_path / "run-cv"
    for k in (0, 1):  # each fold's model: the base's weights, as if trained for no step
        (run / f"fold-{k}").mkdir(parents=True)
        shutil.copy(BASE, run / f"fold-{k}" / "last.pt")
    scores = {"clusters": [str(small)], "folds": [0, 1, 0, 1], "scores": []}
    (run / "scores.json").write_text(json.dumps(scores))
    main([str(run), "--base", str(BASE), "--json", str(tmp_path / "out.json")])
    result = json.loads((tmp_path / "out.json").read_text())
    assert list(result) == list(CHANGES)
    for row in result.values():
        assert row[str(run)] == row["base"]  # each cluster scored by its fold's weights
        assert row["base"]["first"][1] == 4 and "reddest_first" in row
    table = capsys.readouterr().out
    assert table == format_table(result) + "\n" and "| dark |" in table

    other = tmp_path / "other-cv"
    shutil.copytree(run, other)
    (other / "scores.json").write_text(json.dumps(scores | {"folds": [1, 0, 1, 0]}))
    with pytest.raises(SystemExit, match="other clusters or folds"):
        main([str(run), str(other)])
