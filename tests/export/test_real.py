"""The real-photo benchmark and the fine-tuning on real clusters (export.real, export.realtune).

The tests that read photos use ``../shared/real`` beside the repository and skip where it is
absent; the scoring rules are checked on clusters written here."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from export.data.realdata import RealCluster, RealDataError, load_clusters, photo_folds
from export.evaluation.featurebase import fit_pairs
from export.real import benchmark, format_table, main, outcome, random_outcome, views

ROOT = Path(__file__).resolve().parents[2]
REAL = ROOT.parent / "shared" / "real"
CLUSTERS = REAL / "tomato_plant" / "clusters.json"
MODEL = ROOT / "weights" / "glseqnet.onnx"

needs_real = pytest.mark.skipif(
    not CLUSTERS.is_file(), reason=f"{CLUSTERS} is absent: the real photos are not here"
)


def cluster(**kw) -> RealCluster:
    base = dict(
        photo=Path("p.jpg"),
        crop=(0, 0, 100, 100),
        ids=("r1", "r2", "r3"),
        boxes=np.array([[0, 0, 40, 40], [30, 0, 70, 40], [60, 50, 90, 90]], np.float64),
        blocked={"r2": ("r1",)},
        first_in=frozenset({"r1", "r3"}),
        before=(("r1", "r2"),),
        ripe_before=(("r3", "r1"),),
    )
    return RealCluster(**(base | kw))  # type: ignore[arg-type]


def test_outcome_scores_first_pick_and_each_pair():
    c = cluster()
    right = outcome(c, np.array([2.0, 1.0, 3.0]))
    assert (right.first, right.occlusion, right.ripeness) == (1.0, [1.0], [1.0])
    wrong = outcome(c, np.array([1.0, 3.0, 0.0]))  # the blocked r2 first, r1 before r3
    assert (wrong.first, wrong.occlusion, wrong.ripeness) == (0.0, [0.0], [0.0])
    assert wrong.free == [0.0, 0.0]  # r1 and r3 are both after the blocked r2


def test_outcome_counts_a_tie_as_half():
    got = outcome(cluster(), np.array([1.0, 1.0, 1.0]))
    assert got.first == pytest.approx(2 / 3) and got.occlusion == [0.5]


def test_random_outcome_is_the_free_share():
    got = random_outcome(cluster())
    assert got.first == pytest.approx(2 / 3) and got.pairs == [0.5, 0.5]


def test_photo_folds_keep_every_cluster_of_a_photo_together():
    clusters = [cluster(photo=Path(f"{k % 7}.jpg"), crop=(k, 0, 100, 100)) for k in range(20)]
    folds = photo_folds(clusters, 3)
    by_photo: dict[str, set[int]] = {}
    for c, f in zip(clusters, folds, strict=True):
        by_photo.setdefault(c.photo.name, set()).add(f)
    assert all(len(v) == 1 for v in by_photo.values())
    assert set(folds) == {0, 1, 2}


def test_fitted_baseline_learns_which_feature_orders_the_pairs():
    rng = np.random.default_rng(0)
    feats = [rng.normal(size=(4, 3)) for _ in range(30)]
    pairs = [[(i, j) for i in range(4) for j in range(4) if f[i, 1] > f[j, 1]] for f in feats]
    fit = fit_pairs(feats, pairs)
    test = rng.normal(size=(6, 3))
    assert list(np.argsort(fit.score(test))) == list(np.argsort(test[:, 1]))


def test_load_clusters_refuses_a_pair_of_unknown_candidates(tmp_path):
    entry = {
        "image": "x.jpg",
        "crop": [0, 0, 10, 10],
        "fruits": [{"id": "r1", "box": [0, 0, 5, 5]}, {"id": "r2", "box": [4, 4, 9, 9]}],
        "first_in": ["r1"],
        "blocked": {"r2": ["r1"]},
        "before": [["r1", "r9"]],
    }
    path = tmp_path / "clusters.json"
    path.write_text(json.dumps({"clusters": [entry]}))
    with pytest.raises(RealDataError, match=r"before\[0\]"):
        load_clusters(path)


@needs_real
def test_benchmark_scores_a_few_real_clusters_through_the_service():
    clusters = load_clusters(CLUSTERS, limit=8)
    result = benchmark(views(clusters), MODEL, kinds=("onnxruntime",), k=3)
    methods = result["methods"]
    assert {"model (onnxruntime)", "largest_first", "random (expected)"} <= methods.keys()
    assert any(name.startswith("fitted") for name in methods)
    pairs = sum(len(c.before) + len(c.ripe_before) for c in clusters)
    for figs in methods.values():
        assert figs["first"]["n"] == 8 and figs["pairs"]["n"] == pairs
        lo, hi = figs["pairs"]["ci95"]
        assert 0 <= lo <= figs["pairs"]["rate"] <= hi <= 1
    assert "gain over" in format_table(result)


@needs_real
def test_real_command_writes_figures_and_a_contact_sheet(tmp_path, capsys):
    out, sheet = tmp_path / "real.json", tmp_path / "misses.jpg"
    main(
        ["--clusters", str(CLUSTERS), "--model", str(MODEL), "--backends", "onnxruntime",
         "--limit", "6", "--json", str(out), "--sheet", str(sheet)]
    )  # fmt: skip
    printed = capsys.readouterr().out
    assert "| model (onnxruntime) |" in printed
    assert json.loads(out.read_text())["clusters"] == 6
    assert "got wrong somewhere" in printed


def small_tune(tmp_path: Path, clusters: int, folds: int):
    """A one-epoch, one-thread fine-tuning of the shipped weights on the first ``clusters``
    shared clusters, written to a clusters file under ``tmp_path``."""
    from export.realtune import TuneConfig

    doc = json.loads(CLUSTERS.read_text())
    small = tmp_path / "clusters.json"
    entries = doc["probes"][:clusters]
    small.write_text(json.dumps({"root": str(CLUSTERS.parent), "clusters": entries}))
    return TuneConfig(
        init=ROOT / "weights" / "glseqnet.pt", clusters=[small], out=tmp_path / "run",
        synthetic=[], folds=folds, epochs=1, real_batch=3, threads=1,
    )  # fmt: skip


@needs_real
def test_realtune_trains_each_fold_scores_its_photos_and_resumes(tmp_path):
    from export.realtune import tune

    cfg = small_tune(tmp_path, 6, folds=2)
    result = tune(cfg)
    assert len(result["scores"]) == 6 and all(len(s) >= 2 for s in result["scores"])
    assert (tmp_path / "run" / "fold-0" / "last.pt").is_file()
    stamp = (tmp_path / "run" / "fold-1" / "last.pt").stat().st_mtime_ns
    assert tune(cfg)["scores"] == result["scores"]  # finished folds are not trained again
    assert (tmp_path / "run" / "fold-1" / "last.pt").stat().st_mtime_ns == stamp
    # a finished fold trained with other options is not taken for this run's
    changed = r"trained with other options \(occlusion_weight 2.0 -> 8.0\)"
    with pytest.raises(SystemExit, match=changed):
        tune(replace(cfg, occlusion_weight=8.0))


@needs_real
def test_gates_on_real_clusters_record_changes_and_refuse_any():
    from export.gates import synthetic_passed, with_real_checks
    from service.runtime.card import ModelCard

    card = ModelCard.load(ROOT / "weights" / "model.json")
    checked = with_real_checks(card, MODEL, [CLUSTERS])
    measured = {k: g for k, g in checked.precision_gates.items() if g.real is not None}
    assert measured, "no reduced-precision backend could be measured here"
    for gate in measured.values():
        real = gate.real or {}
        assert real["clusters"] == len(load_clusters(CLUSTERS))
        unchanged = real["first_picks_changed"] == 0 and real["pairs_flipped"] == 0
        assert gate.passed is (synthetic_passed(gate) and unchanged)
        assert gate.serves is gate.passed


def test_photo_folds_keep_photos_of_one_scene_together(tmp_path):
    entry = {
        "crop": [0, 0, 10, 10],
        "fruits": [{"id": "r1", "box": [0, 0, 5, 5]}, {"id": "r2", "box": [4, 4, 9, 9]}],
        "first_in": ["r1", "r2"],
    }
    photos = [f"{k}.jpg" for k in range(12)]
    path = tmp_path / "clusters.json"
    doc = {"same_scene": [["0.jpg", "5.jpg", "9.jpg"]], "clusters": []}
    doc["clusters"] = [entry | {"image": p} for p in photos]
    path.write_text(json.dumps(doc))
    clusters = load_clusters(path)
    folds = dict(zip((c.photo.name for c in clusters), photo_folds(clusters, 4), strict=True))
    assert folds["0.jpg"] == folds["5.jpg"] == folds["9.jpg"]
    assert len(set(folds.values())) == 4


@needs_real
def test_realtune_goes_on_from_its_last_epoch(tmp_path):
    from export.realtune import tune

    cfg = small_tune(tmp_path, 3, folds=0)
    tune(cfg)
    last = tmp_path / "run" / "all" / "metrics.json"
    first = json.loads(last.read_text())
    tune(replace(cfg, epochs=2))  # as after an interruption: the run goes on, not over
    history = json.loads(last.read_text())
    assert [h["epoch"] for h in history] == [1, 2] and history[0] == first[0]
    # but not with another learning rate: that would be neither run
    with pytest.raises(SystemExit, match=r"all/last.pt was trained with other options \(lr"):
        tune(replace(cfg, epochs=3, lr=1e-3))
    assert [h["epoch"] for h in json.loads(last.read_text())] == [1, 2]


@needs_real
def test_a_fine_tuning_at_other_input_sizes_trains_and_records_them(tmp_path):
    from export.realtune import tune
    from export.training.checkpoint import load_checkpoint

    start = load_checkpoint(ROOT / "weights" / "glseqnet.pt")[1]
    tune(replace(small_tune(tmp_path, 3, folds=0), global_size=96, local_size=80))
    _, pcfg, _ = load_checkpoint(tmp_path / "run" / "all" / "last.pt")
    assert pcfg == replace(start, global_size=96, local_size=80)  # what export and serving read


@needs_real
def test_soup_is_the_mean_of_its_parts_and_scores_every_held_out_cluster(tmp_path):
    import torch

    from export.realtune import soup, tune
    from export.training.checkpoint import read_checkpoint

    cfg = small_tune(tmp_path, 6, folds=2)
    one = tune(replace(cfg, out=tmp_path / "part-0"))
    tune(replace(cfg, out=tmp_path / "part-1", lr=1e-3, folds=2))
    # a part averaged with itself is that part: the same held-out scores
    alone = soup([tmp_path / "part-0"] * 2, replace(cfg, out=tmp_path / "alone"))
    for got, want in zip(alone["scores"], one["scores"], strict=True):
        assert np.allclose(got, want, atol=1e-5)
    both = soup([tmp_path / "part-0", tmp_path / "part-1"], replace(cfg, out=tmp_path))
    assert json.loads((tmp_path / "scores.json").read_text())["scores"] == both["scores"]
    assert len(both["scores"]) == 6 and both["scores"] != one["scores"]
    # the weights shipped: <out>/soup.pt, each tensor the mean of the parts'
    for k in (0, 1):
        tune(replace(cfg, out=tmp_path / f"part-{k}", folds=0, lr=[3e-4, 1e-3][k]))
    soup([tmp_path / "part-0", tmp_path / "part-1"], replace(cfg, out=tmp_path, folds=0))
    a, b = (read_checkpoint(tmp_path / f"part-{k}" / "all" / "last.pt")["model"] for k in (0, 1))
    mean = read_checkpoint(tmp_path / "soup.pt")["model"]
    name = next(k for k, v in mean.items() if v.is_floating_point() and not torch.equal(a[k], b[k]))
    assert torch.allclose(mean[name], (a[name] + b[name]) / 2, atol=1e-6)
    # a base share: a quarter each part, half the init; the card still tells the fine-tuning
    soup([tmp_path / "part-0", tmp_path / "part-1"], replace(cfg, out=tmp_path, folds=0), 0.5)
    init = read_checkpoint(cfg.init)
    back = read_checkpoint(tmp_path / "soup.pt")
    want = (a[name] + b[name]) / 4 + init["model"][name] / 2
    assert torch.allclose(back["model"][name], want, atol=1e-6)
    assert not torch.allclose(back["model"][name], mean[name])
    part = read_checkpoint(tmp_path / "part-0" / "all" / "last.pt")
    assert "augment" in part and "augment" not in init  # the shipped weights: an average
    assert back["augment"] == part["augment"]


def test_recipe_refuses_a_soup_part_with_an_unknown_option(tmp_path):
    from export.recipe import load_recipe, parts

    recipe = json.loads((ROOT / "weights" / "recipe.json").read_text())
    assert [p["lr"] for p in parts(recipe)] == [p["lr"] for p in recipe["soup"]]
    path = tmp_path / "recipe.json"
    path.write_text(json.dumps(recipe | {"soup": [{"lr": 1e-3}, {"learning_rate": 1e-3}]}))
    with pytest.raises(SystemExit, match="soup has no option"):
        load_recipe(path)


def test_a_painted_stem_crosses_its_fruit_and_leaves_the_rest_of_the_crop():
    from export.realtune import paint_stem

    crop = np.zeros((300, 300, 3), np.uint8)
    crop[:] = (40, 40, 200)  # red fruit everywhere, BGR
    before = crop.copy()
    box = np.array([130.0, 130.0, 170.0, 170.0])
    for seed in range(5):
        out = paint_stem(crop, box, np.random.default_rng(seed))
        assert np.array_equal(crop, before)  # a copy: the photo itself is not drawn on
        diff = np.abs(out.astype(int) - crop.astype(int)).sum(-1)
        changed = diff > 30
        assert changed[130:170, 130:170].mean() > 0.02  # across the fruit
        assert not changed[:40, :40].any() and not changed[-40:, -40:].any()
        stem = out[diff > 0.8 * diff.max()]  # its core, not the soft edge over the fruit
        assert stem[:, 1].mean() > stem[:, 2].mean() + 10  # green over red where it is drawn


@needs_real
def test_a_fine_tuning_that_follows_its_own_start_as_teacher_has_nothing_to_learn(tmp_path):
    import shutil

    from export.real import read_photos
    from export.realtune import Tuner, load_teacher

    cfg = small_tune(tmp_path, 3, folds=0)
    with pytest.raises(SystemExit, match="run the teacher's recipe first"):
        load_teacher(tmp_path / "teacher", "all")
    for k in (0, 1):
        (tmp_path / "teacher" / f"part-{k}" / "all").mkdir(parents=True)
        shutil.copy(cfg.init, tmp_path / "teacher" / f"part-{k}" / "all" / "last.pt")
    clusters = load_clusters(cfg.clusters[0])
    folder = tmp_path / "run" / "all"
    folder.mkdir(parents=True)
    photos = read_photos(clusters)
    smaller = replace(cfg, teacher=tmp_path / "teacher", global_size=64)
    with pytest.raises(SystemExit, match="trained on 112/56 px inputs and would see this fine"):
        Tuner(smaller, clusters, photos, folder)  # its answers would be on inputs it never saw
    plain = Tuner(cfg, clusters, photos, folder)
    follows = replace(cfg, teacher=tmp_path / "teacher", distill_weight=1.0, lr=0.0)
    taught = Tuner(follows, clusters, photos, folder)
    for tuner in (plain, taught):
        tuner.model.dropout.p = 0.0  # the student computes what its teacher does
    # the annotated pairs alone leave a loss to learn from; the teacher's order is its own
    assert plain.step(plain.samples)[0] > 1e-3
    assert abs(taught.step(taught.samples)[0]) < 1e-5


def test_a_recipe_with_a_teacher_distils_the_teachers_run_of_the_same_folds(tmp_path):
    from export.recipe import tune_config

    recipe = json.loads((ROOT / "weights" / "recipe.json").read_text())
    teacher = tmp_path / "teacher.json"
    teacher.write_text(json.dumps(recipe | {"run": "runs/big"}))
    student = recipe | {"teacher": str(teacher)}
    assert tune_config(student, tmp_path, 0).teacher == Path("runs/big")
    assert tune_config(student, tmp_path, 5).teacher == Path("runs/big-cv")
    assert tune_config(recipe, tmp_path, 5).teacher is None


@needs_real
def test_synthetic_states_anchored_to_the_start_have_nothing_to_learn_from_it(
    tmp_path, tiny_dataset
):
    from export.real import read_photos
    from export.realtune import Tuner

    cfg = replace(small_tune(tmp_path, 3, folds=0), synthetic=[tiny_dataset], synth_batch=4)
    clusters = load_clusters(cfg.clusters[0])
    folder = tmp_path / "run" / "all"
    folder.mkdir(parents=True)
    photos = read_photos(clusters)
    plain = Tuner(replace(cfg, lr=0.0), clusters, photos, folder)
    anchored = Tuner(replace(cfg, lr=0.0, anchor_weight=1.0), clusters, photos, folder)
    assert plain.anchor is None and anchored.anchor is not None
    for tuner in (plain, anchored):
        tuner.model.dropout.p = 0.0  # the model at its start computes what its anchor does
    # the synthetic ranks leave a loss; the start's own answers on the same states do not
    assert plain.step(plain.samples)[1] > 1e-3
    assert abs(anchored.step(anchored.samples)[1]) < 1e-5


def test_an_occlusion_pair_whose_front_fruit_is_paler_weighs_more():
    from export.realtune import TuneConfig, weighted_pairs

    photo = np.zeros((100, 100, 3), np.uint8)
    photo[0:40, 0:40] = (40, 160, 170)  # r1, in front: yellow (BGR), R - G = 10
    photo[0:40, 40:70] = (30, 40, 200)  # r2, behind it: red, R - G = 160
    photo[50:90, 60:90] = (30, 40, 200)
    c = cluster(boxes=np.array([[0, 0, 40, 40], [40, 0, 70, 40], [60, 50, 90, 90]], np.float64))
    cfg = TuneConfig(
        init=Path("x.pt"),
        clusters=[],
        out=Path("o"),
        synthetic=[],
        occlusion_weight=4.0,
        paler_front_weight=3.0,
    )
    weights = {(i, j): w for i, j, w in weighted_pairs(c, cfg, photo)}
    assert weights[(0, 1)] == 12.0  # the yellow front r1 before the red r2: 4 x 3
    assert weights[(2, 0)] == 1.0  # the ripeness pair keeps its weight
    assert {(i, j): w for i, j, w in weighted_pairs(c, cfg)}[(0, 1)] == 4.0  # no photo
    red_front = photo.copy()
    red_front[0:40, 0:40] = (30, 40, 220)
    assert {(i, j): w for i, j, w in weighted_pairs(c, cfg, red_front)}[(0, 1)] == 4.0


@needs_real
def test_a_frozen_part_keeps_its_starting_weights_while_the_rest_learn(tmp_path):
    import torch

    from export.real import read_photos
    from export.realtune import Tuner

    cfg = replace(small_tune(tmp_path, 3, folds=0), freeze="global_backbone", lr=1e-3)
    clusters = load_clusters(cfg.clusters[0])
    folder = tmp_path / "run" / "all"
    folder.mkdir(parents=True)
    photos = read_photos(clusters)
    tuner = Tuner(cfg, clusters, photos, folder)
    start = {k: v.clone() for k, v in tuner.model.state_dict().items()}
    tuner.step(tuner.samples)
    moved = {k for k, v in tuner.model.state_dict().items() if not torch.equal(v, start[k])}
    assert moved and all(not k.startswith("global_backbone.") for k in moved)
    assert any(k.startswith("local_backbone.") for k in moved)
    early = Tuner(replace(cfg, freeze="local_backbone.stem"), clusters, photos, folder)
    assert not any(p.requires_grad for p in early.model.local_backbone.stem.parameters())
    assert all(p.requires_grad for p in early.model.local_backbone.blocks.parameters())
    with pytest.raises(SystemExit, match="no part 'globl'"):
        Tuner(replace(cfg, freeze="globl"), clusters, photos, folder)
