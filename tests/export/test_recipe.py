"""The recipe's stages (export.recipe.Stages): what runs again after a recipe changes."""

from __future__ import annotations

import json

from export.recipe import Stages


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
