"""``export.average``: the mean of two checkpoints' weights is a checkpoint the export reads.

Small untrained models with the shipped architecture's options (box mask, geometry,
attention), so the averaged tensors include batch-norm statistics and attention weights."""

from __future__ import annotations

import pytest
import torch

from export.average import average_checkpoints, main
from export.training.checkpoint import load_checkpoint, save_checkpoint
from export.training.model import GLSeqNet, GLSeqNetConfig
from service.runtime.preprocess import PreprocessConfig

PCFG = PreprocessConfig(global_size=56, local_size=28)
CFG = GLSeqNetConfig(
    widths=(8, 8, 8, 16, 16), head_hidden=16, local_mask=True, geometry=True, attention=1
)


def _checkpoint(path, seed: int, cfg: GLSeqNetConfig = CFG) -> GLSeqNet:
    torch.manual_seed(seed)
    model = GLSeqNet(cfg)
    with torch.no_grad():  # batch-norm statistics that differ between the two models
        for m in model.modules():
            if isinstance(m, torch.nn.BatchNorm2d):
                assert m.running_mean is not None and m.running_var is not None
                assert m.num_batches_tracked is not None
                m.running_mean.uniform_(-1, 1)
                m.running_var.uniform_(0.5, 2)
                m.num_batches_tracked.fill_(seed + 10)
    save_checkpoint(path, model.eval(), PCFG, {"loss": "ranknet"})
    return model


def test_weighted_mean_of_every_float_tensor(tmp_path):
    a = _checkpoint(tmp_path / "a.pt", 1).state_dict()
    b = _checkpoint(tmp_path / "b.pt", 2).state_dict()
    average_checkpoints([tmp_path / "a.pt", tmp_path / "b.pt"], [3, 1], tmp_path / "m.pt")
    model, pcfg, meta = load_checkpoint(tmp_path / "m.pt")
    state = model.state_dict()
    assert pcfg == PCFG and meta["loss"] == "ranknet"
    assert [d["weight"] for d in meta["averaged_from"]] == [0.75, 0.25]
    for k, v in state.items():
        if v.is_floating_point():
            torch.testing.assert_close(v, 0.75 * a[k] + 0.25 * b[k])
        else:  # batch counters come from the first checkpoint
            assert torch.equal(v, a[k])
    assert not torch.equal(state["head.0.weight"], a["head.0.weight"])


def test_one_weight_gives_the_checkpoint_back_and_it_scores(tmp_path):
    a = _checkpoint(tmp_path / "a.pt", 1).eval()
    _checkpoint(tmp_path / "b.pt", 2)
    average_checkpoints([tmp_path / "a.pt", tmp_path / "b.pt"], [1, 0], tmp_path / "m.pt")
    model, _, _ = load_checkpoint(tmp_path / "m.pt")
    g = torch.rand(1, 3, 56, 56)
    local = torch.rand(1, 3, 3, 28, 28)
    boxes = torch.tensor([[[0.1, 0.1, 0.4, 0.5], [0.3, 0.2, 0.7, 0.6], [0.5, 0.5, 0.9, 0.9]]])
    mask = torch.ones(1, 3, dtype=torch.bool)
    with torch.no_grad():
        torch.testing.assert_close(model(g, local, mask, boxes), a(g, local, mask, boxes))


def test_refuses_checkpoints_of_different_models(tmp_path, capsys):
    _checkpoint(tmp_path / "a.pt", 1)
    other = GLSeqNetConfig(widths=(8, 8, 8, 16, 16), head_hidden=16)
    _checkpoint(tmp_path / "b.pt", 2, other)
    with pytest.raises(SystemExit):
        main(
            [
                "--checkpoint",
                str(tmp_path / "a.pt"),
                str(tmp_path / "b.pt"),
                "--out",
                str(tmp_path / "m.pt"),
            ]
        )
    assert "config differs" in capsys.readouterr().err
    assert not (tmp_path / "m.pt").exists()
    with pytest.raises(SystemExit):  # a weight per checkpoint
        main(
            [
                "--checkpoint",
                str(tmp_path / "a.pt"),
                "--weight",
                "1",
                "2",
                "3",
                "--out",
                str(tmp_path / "m.pt"),
            ]
        )


def test_carries_the_training_facts_and_scores_on_val(tmp_path, tiny_dataset):
    _checkpoint(tmp_path / "a.pt", 1)  # weights only, as an exported glseqnet.pt
    model = _checkpoint(tmp_path / "b.pt", 2)
    facts = {"loss": "ranknet", "train_data": [{"path": "data/x"}], "seed": 5}
    save_checkpoint(tmp_path / "b.pt", model, PCFG, facts)
    averaged = average_checkpoints(
        [tmp_path / "a.pt", tmp_path / "b.pt"], [2, 1], tmp_path / "m.pt", val=tiny_dataset
    )
    assert averaged["train_data"] == facts["train_data"] and averaged["seed"] == 5
    v = averaged["val"]
    assert v["n"] > 0 and 0 <= v["pmr"] <= 1 and 0 <= v["top1"] <= 1
    assert torch.load(tmp_path / "m.pt", weights_only=False)["val"] == v
