"""Training: the run folder, a loss that goes down, and checkpoints that rebuild the model."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from export.dataset import load_states
from export.train import StateSet, collate, parse_args, split_datasets
from export.training.checkpoint import load_checkpoint, save_checkpoint
from export.training.losses import ranknet_loss
from export.training.model import GLSeqNet
from service.runtime.preprocess import PreprocessConfig


def test_tiny_run_writes_checkpoints_metrics_and_curves(tiny_run):
    for name in ("best.pt", "last.pt", "metrics.json", "curves.png"):
        assert (tiny_run / name).is_file(), name
        assert (tiny_run / name).stat().st_size > 0, name
    assert (tiny_run / "curves.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    metrics = json.loads((tiny_run / "metrics.json").read_text())
    assert len(metrics["history"]) == 1
    entry = metrics["history"][0]
    assert entry["epoch"] == 1 and entry["step"] == 3  # --max-steps stops the epoch
    assert np.isfinite(entry["train_loss"])
    assert 0.0 <= entry["val"]["top1"] <= 1.0 and 0.0 <= entry["val"]["pmr"] <= 1.0
    assert entry["val"]["n"] == metrics["val_data"]["states"] == metrics["train_data"]["states"]
    assert metrics["train_data"]["generator"]["seed"] == 123


def test_checkpoint_holds_the_preprocessing_it_was_trained_with(tiny_run):
    model, pcfg, ckpt = load_checkpoint(tiny_run / "best.pt")
    assert pcfg == PreprocessConfig(global_size=112, local_size=56)
    assert not model.training
    assert ckpt["epoch"] == 1 and ckpt["loss"] == "ranknet"


def test_loss_goes_down_on_one_fixed_batch(tiny_dataset):
    torch.manual_seed(0)
    pcfg = PreprocessConfig(global_size=112, local_size=56)
    states = [s for s in load_states(tiny_dataset) if len(s.ranks) >= 3][:4]
    assert len(states) == 4
    data = StateSet(states, pcfg)
    g, loc, mask, ranks, _ = collate([data.sample(i, None, None) for i in range(4)], pcfg)
    assert mask.sum(1).tolist() == [float(len(s.ranks)) for s in states]
    model = GLSeqNet().train()
    opt = torch.optim.AdamW(model.parameters(), lr=3e-3)
    losses = []
    for _ in range(15):
        loss = ranknet_loss(model(g, loc, mask), ranks, mask)
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(loss.item())
    assert losses[-1] < losses[0], losses
    assert min(losses[-3:]) < 0.8 * losses[0], losses


def test_load_checkpoint_rebuilds_a_model_with_identical_eval_outputs(tmp_path):
    torch.manual_seed(1)
    model = GLSeqNet()
    model.train()
    with torch.no_grad():  # move the batch-norm running statistics off their defaults
        model(torch.randn(2, 3, 48, 48) * 3 + 1, torch.randn(2, 4, 3, 32, 32) * 2, torch.ones(2, 4))
    model.eval()
    pcfg = PreprocessConfig(global_size=48, local_size=32, box_margin=0.2)
    save_checkpoint(tmp_path / "m.pt", model, pcfg, {"loss": "listnet", "epoch": 7})
    loaded, loaded_pcfg, ckpt = load_checkpoint(tmp_path / "m.pt")
    assert loaded_pcfg == pcfg
    assert ckpt["loss"] == "listnet" and ckpt["epoch"] == 7
    assert not loaded.training
    g, loc = torch.randn(3, 3, 48, 48), torch.randn(3, 5, 3, 32, 32)
    mask = torch.tensor([[1, 1, 1, 1, 1], [1, 1, 1, 0, 0], [1, 0, 0, 0, 0]], dtype=torch.float32)
    with torch.no_grad():
        want = model(g, loc, mask)
        got = loaded(g, loc, mask)
    assert torch.equal(want, got)
    fresh = GLSeqNet().eval()
    with torch.no_grad():
        assert not torch.allclose(fresh(g, loc, mask), want)


def test_help_shows_the_examples_and_every_default(capsys):
    with pytest.raises(SystemExit):
        parse_args(["--help"])
    out = capsys.readouterr().out
    assert "--out runs/main \\\n" in out  # the example's line continuation survives
    assert "default: 0.003" in out and "default: 30" in out and "default: ranknet" in out


def test_a_validation_split_of_one_cluster_is_warned(tiny_dataset, caplog):
    with caplog.at_level("WARNING", logger="export.train"):
        split_datasets([tiny_dataset], None, None, 0.01, 0)
    assert "holds out 1 cluster for validation" in caplog.text
    caplog.clear()
    with caplog.at_level("WARNING", logger="export.train"):
        split_datasets([tiny_dataset], None, tiny_dataset, 0.2, 0)
    assert "holds out" not in caplog.text


def test_training_refuses_datasets_labelled_by_two_picking_rules(tiny_dataset, tmp_path):
    import shutil

    from export.synth import RULE_VERSION
    from export.train import TrainConfig, train

    old = tmp_path / "rule1"
    shutil.copytree(tiny_dataset, old)
    doc = json.loads((old / "dataset.json").read_text())
    del doc["generator"]["rule"]  # as export.synth wrote it before rule 2
    (old / "dataset.json").write_text(json.dumps(doc))
    config = TrainConfig(
        data=[tiny_dataset, old], val=tiny_dataset, out=tmp_path / "run", epochs=1, max_steps=1
    )
    with pytest.raises(SystemExit, match="labelled by different picking rules") as err:
        train(config)
    assert f"{old} (rule 1)" in str(err.value) and f"(rule {RULE_VERSION})" in str(err.value)
    assert not (tmp_path / "run").exists()  # refused before anything was written


def test_strides_train_from_a_checkpoint_of_other_strides(tiny_run, tiny_dataset, tmp_path):
    """--strides 1 2 2 2 --init: every tensor of the old model carries over, the backbones
    halve their maps one block earlier, and the run's checkpoint rebuilds that model."""
    from export.train import TrainConfig, build_model, train

    old, pcfg, _ = load_checkpoint(tiny_run / "best.pt")
    config = parse_args(
        [
            "--data",
            str(tiny_dataset),
            "--out",
            str(tmp_path / "run"),
            "--strides",
            "1",
            "2",
            "2",
            "2",
        ]
    )
    assert config.strides == (1, 2, 2, 2)
    config = TrainConfig(**{**config.__dict__, "init": tiny_run / "best.pt"})
    new = build_model(config, pcfg)
    assert new.cfg.strides == (1, 2, 2, 2)
    assert all(torch.equal(v, new.state_dict()[k]) for k, v in old.state_dict().items())
    x = torch.zeros(1, 3, 56, 56)
    assert old.global_backbone.feature_map(x).shape[-1] == 14
    assert new.global_backbone.feature_map(x).shape[-1] == 7

    quick = TrainConfig(
        **{
            **config.__dict__,
            "val": tiny_dataset,
            "epochs": 1,
            "max_steps": 1,
            "batch_size": 4,
            "threads": 1,
            "quiet": True,
        }
    )
    train(quick)
    rebuilt, _, _ = load_checkpoint(tmp_path / "run" / "last.pt")
    assert rebuilt.cfg.strides == (1, 2, 2, 2)


def test_strides_other_than_one_or_two_are_refused(capsys):
    with pytest.raises(SystemExit):
        parse_args(["--data", "d", "--out", "o", "--strides", "1", "3", "2", "2"])
    assert "invalid choice" in capsys.readouterr().err


def test_a_student_learns_from_a_teacher_and_the_run_says_which(
    tiny_run, tiny_dataset, tmp_path, monkeypatch
):
    import export.train as train_module
    from export.train import TrainConfig, train

    saved, _, _ = load_checkpoint(tiny_run / "best.pt")
    calls, teachers = [], []

    def spy(scores, target, mask):
        calls.append(target.detach().clone())
        return real(scores, target, mask)

    real = train_module.distill_loss
    monkeypatch.setattr(train_module, "distill_loss", spy)
    real_load = train_module.load_teacher

    def keep(*args):
        teachers.append(real_load(*args))
        return teachers[-1]

    monkeypatch.setattr(train_module, "load_teacher", keep)
    config = TrainConfig(
        data=[tiny_dataset], val=tiny_dataset, out=tmp_path / "student", epochs=1,
        max_steps=2, batch_size=4, threads=1, quiet=True, strides=(2, 2, 2, 1),
        teacher=tiny_run / "best.pt", distill_weight=1.0,
    )  # fmt: skip
    train(config)
    assert len(calls) == 2  # one distillation term a step, on the teacher's eval-mode scores
    assert all(torch.isfinite(c).all() and c.abs().sum() > 0 for c in calls)
    (teacher,) = teachers  # stayed in eval mode, its weights and statistics untouched
    assert not teacher.training
    assert all(torch.equal(v, teacher.state_dict()[k]) for k, v in saved.state_dict().items())
    ckpt = torch.load(tmp_path / "student" / "last.pt", weights_only=False)
    assert ckpt["teacher"] == str(tiny_run / "best.pt")
    assert ckpt["distill_weight"] == 1.0
    assert ckpt["config"]["strides"] == [2, 2, 2, 1]


def test_a_teacher_of_other_preprocessing_is_refused(tiny_run, tiny_dataset, tmp_path):
    from export.train import TrainConfig, train

    config = TrainConfig(
        data=[tiny_dataset], val=tiny_dataset, out=tmp_path / "student", epochs=1,
        max_steps=1, batch_size=4, threads=1, quiet=True, global_size=96,
        teacher=tiny_run / "best.pt",
    )  # fmt: skip
    with pytest.raises(SystemExit, match="other preprocessing"):
        train(config)
    assert not (tmp_path / "student").exists()


def test_a_distill_weight_without_a_teacher_is_refused(tiny_dataset, tmp_path):
    with pytest.raises(SystemExit, match="needs --teacher"):
        from export.train import train

        train(parse_args(["--data", str(tiny_dataset), "--out", str(tmp_path / "o"),
                          "--distill-weight", "0.8", "--quiet"]))  # fmt: skip
    assert not (tmp_path / "o").exists()


def test_resume_refuses_another_teacher(tiny_run, tiny_dataset, tmp_path):
    from export.train import TrainConfig, train

    base = dict(data=[tiny_dataset], val=tiny_dataset, out=tmp_path / "run", epochs=2,
                max_steps=2, batch_size=4, threads=1, quiet=True)  # fmt: skip
    train(TrainConfig(**base, teacher=tiny_run / "best.pt"))
    with pytest.raises(SystemExit, match="teacher"):
        train(TrainConfig(**base, resume=True))


def test_init_goes_on_at_another_crop_size_and_refuses_another_normalization(
    tiny_run, tiny_dataset, tmp_path
):
    """--init with --local-size 80: every tensor carries over (the backbones pool
    globally) and the run's checkpoint records the new size; another crop margin is
    other preprocessing, refused before anything is written."""
    from export.train import TrainConfig, train

    old, _, _ = load_checkpoint(tiny_run / "best.pt")
    common = dict(
        data=[tiny_dataset], val=tiny_dataset, epochs=1, max_steps=1, batch_size=4, threads=1,
        quiet=True, init=tiny_run / "best.pt", lr=0.0, weight_decay=0.0,
    )  # fmt: skip
    train(TrainConfig(out=tmp_path / "big", local_size=80, **common))
    new, pcfg, _ = load_checkpoint(tmp_path / "big" / "last.pt")
    assert pcfg.local_size == 80
    # At lr 0 a step moves only batch-norm statistics: every weight is the checkpoint's.
    params = dict(new.named_parameters())
    assert all(torch.equal(v, params[k]) for k, v in old.named_parameters())
    with pytest.raises(SystemExit, match="other preprocessing"):
        train(TrainConfig(out=tmp_path / "margin", box_margin=0.3, **common))
    assert not (tmp_path / "margin").exists()
