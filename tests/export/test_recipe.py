"""The recipe's stages (export.recipe.Stages): what runs again after a recipe changes."""

from __future__ import annotations

import json

import pytest

from export.recipe import Stages, make_data


def test_a_stage_runs_again_where_its_arguments_changed_and_so_do_the_stages_after_it(tmp_path):
    calls: list[str] = []
    path = tmp_path / "stages.json"

    def recipe(share: float) -> None:
        stages = Stages(path)
        stages.run("tune", calls.append, "tune")
        stages.run("soup", lambda s: calls.append(f"soup {s}"), share)
        stages.run("score", calls.append, "score")

    recipe(0.0)
    recipe(0.0)  # the same recipe again: nothing runs
    assert calls == ["tune", "soup 0.0", "score"]
    recipe(0.25)  # a new base share: a new soup, scored again; the fine-tuning is kept
    assert calls == ["tune", "soup 0.0", "score", "soup 0.25", "score"]
    assert set(json.loads(path.read_text())) == {"tune", "soup", "score"}


def test_a_stage_recorded_without_its_arguments_runs_again(tmp_path):
    path = tmp_path / "stages.json"
    path.write_text(json.dumps({"soup": 152.0}))  # a time alone, as before fingerprints
    calls: list[int] = []
    Stages(path).run("soup", calls.append, 1)
    Stages(path).run("soup", calls.append, 1)
    assert calls == [1]
    assert json.loads(path.read_text())["soup"]["key"]


def test_a_synthetic_set_whose_settings_changed_is_made_again_and_a_foreign_one_is_kept(tmp_path):
    out = tmp_path / "gh"
    spec = {"style": "greenhouse", "clusters": 2, "seed": 3}
    make_data({"synthetic": {str(out): spec}})
    (out / "mine.txt").write_text("kept while the settings stay")
    make_data({"synthetic": {str(out): spec}})
    assert (out / "mine.txt").is_file()
    make_data({"synthetic": {str(out): spec | {"clusters": 3}}})
    doc = json.loads((out / "dataset.json").read_text())
    assert len(doc["clusters"]) == 3 and not (out / "mine.txt").exists()

    imported = tmp_path / "own"
    imported.mkdir()
    (imported / "dataset.json").write_text(json.dumps({"source": "annotated", "clusters": []}))
    with pytest.raises(SystemExit, match="did not make, and the recipe"):
        make_data({"synthetic": {str(imported): spec}})
    assert (imported / "dataset.json").is_file()


def test_a_hard_case_family_is_made_in_its_folder_and_made_again_for_another_seed(tmp_path):
    out = tmp_path / "hard" / "big_blocked"
    spec = {"style": "hard/big_blocked", "clusters": 2, "seed": 71}
    make_data({"synthetic": {str(out): spec}})
    doc = json.loads((out / "dataset.json").read_text())
    assert doc["generator"]["family"] == "big_blocked" and len(doc["clusters"]) == 2
    first = sorted(p.name for p in out.iterdir())
    (out / "mine.txt").write_text("kept while the settings stay")
    make_data({"synthetic": {str(out): spec}})
    assert (out / "mine.txt").is_file()
    make_data({"synthetic": {str(out): spec | {"seed": 72}}})
    assert not (out / "mine.txt").exists()
    assert json.loads((out / "dataset.json").read_text())["generator"]["seed"] == 72
    assert sorted(p.name for p in out.iterdir()) == first  # the same clusters, drawn again

    for name, style in [("edge", "hard/corner"), ("sliver", "hard/edge")]:
        with pytest.raises(SystemExit, match="must be one of hard/sliver"):
            make_data({"synthetic": {str(tmp_path / name): spec | {"style": style}}})
    assert not (tmp_path / "edge").exists() and not (tmp_path / "sliver").exists()
