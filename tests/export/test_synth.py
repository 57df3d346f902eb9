"""The synthetic generator: determinism, the dataset format and the picking rule."""

from __future__ import annotations

import copy
import itertools
import json
from pathlib import Path

import cv2
import pytest

from export.synth import (
    FORMAT_NAME,
    FORMAT_VERSION,
    Renderer,
    SynthParams,
    generate,
    make_cluster,
    picking_order,
    skin_ripeness,
)


def _clusters(root: Path) -> list[str]:
    return json.loads((root / "dataset.json").read_text())["clusters"]


def _annotations(root: Path, cid: str) -> dict:
    return json.loads((root / cid / "annotations.json").read_text())


def _order(state: dict) -> list[str]:
    return [f["id"] for f in sorted(state["fruits"], key=lambda f: f["rank"])]


def _fruit(fid, cx, depth, ripeness, kind="m", r=20.0):
    return {
        "id": fid,
        "kind": kind,
        "cx": float(cx),
        "cy": 50.0,
        "r": r,
        "aspect": 1.0,
        "angle": 0.0,
        "depth": depth,
        "ripeness": ripeness,
    }


@pytest.fixture()
def blocked_scene() -> dict:
    """f0 (the ripest) sits behind f1 and is covered by a third of itself; f2 is alone."""
    return {
        "width": 220,
        "height": 100,
        "leaves": [],
        "fruits": [
            _fruit("f0", 50, depth=0.9, ripeness=1.0),
            _fruit("f1", 72, depth=0.1, ripeness=0.7),
            _fruit("f2", 170, depth=0.5, ripeness=0.65),
            _fruit("g0", 120, depth=0.5, ripeness=0.2, kind="g", r=12.0),
        ],
    }


# ---------------------------------------------------------------------------------------------
# Determinism


def test_generate_is_identical_for_the_same_seed(tiny_dataset, tmp_path):
    again = tmp_path / "again"
    generate(again, clusters=6, seed=123, params=SynthParams(), workers=1)
    assert (again / "dataset.json").read_text() == (tiny_dataset / "dataset.json").read_text()
    for cid in _clusters(tiny_dataset):
        a, b = tiny_dataset / cid, again / cid
        assert (a / "annotations.json").read_text() == (b / "annotations.json").read_text()
        jpgs = sorted(p.name for p in a.glob("*.jpg"))
        assert jpgs and jpgs == sorted(p.name for p in b.glob("*.jpg"))
        for name in jpgs:
            assert (a / name).read_bytes() == (b / name).read_bytes(), f"{cid}/{name}"


def test_generate_differs_for_a_different_seed(tiny_dataset, tmp_path):
    other = tmp_path / "other"
    generate(other, clusters=2, seed=124, params=SynthParams(), workers=1)
    for cid in _clusters(other):
        assert _annotations(other, cid) != _annotations(tiny_dataset, cid)
        assert (other / cid / "state_00.jpg").read_bytes() != (
            tiny_dataset / cid / "state_00.jpg"
        ).read_bytes()


# ---------------------------------------------------------------------------------------------
# Format


def test_dataset_json_has_format_fields(tiny_dataset):
    doc = json.loads((tiny_dataset / "dataset.json").read_text())
    assert doc["format"] == FORMAT_NAME
    assert doc["format_version"] == FORMAT_VERSION
    assert doc["source"] == "synthetic"
    assert doc["generator"]["seed"] == 123
    assert doc["generator"]["clusters"] == 6
    assert len(doc["clusters"]) == 6
    assert len(set(doc["clusters"])) == 6
    for cid in doc["clusters"]:
        assert (tiny_dataset / cid / "annotations.json").is_file()


def test_states_list_fruits_with_ids_boxes_inside_image_and_permutation_ranks(tiny_dataset):
    for cid in _clusters(tiny_dataset):
        ann = _annotations(tiny_dataset, cid)
        assert ann["cluster_id"] == cid
        assert ann["states"], cid
        for st in ann["states"]:
            w, h = st["width"], st["height"]
            image = cv2.imread(str(tiny_dataset / cid / st["image"]))
            assert image is not None and image.shape == (h, w, 3)
            ids = [f["id"] for f in st["fruits"]]
            assert len(set(ids)) == len(ids)
            for f in st["fruits"]:
                x1, y1, x2, y2 = f["box"]
                assert len(f["box"]) == 4
                assert 0 <= x1 < x2 <= w and 0 <= y1 < y2 <= h, (cid, st["state"], f)
            assert sorted(f["rank"] for f in st["fruits"]) == list(range(1, len(ids) + 1))


def test_each_state_removes_the_previous_rank1_fruit(tiny_dataset):
    for cid in _clusters(tiny_dataset):
        states = _annotations(tiny_dataset, cid)["states"]
        for st in states:
            assert st["harvested"] == _order(st)[0]
        for prev, nxt in itertools.pairwise(states):
            prev_ids = {f["id"] for f in prev["fruits"]}
            next_ids = {f["id"] for f in nxt["fruits"]}
            assert len(next_ids) == len(prev_ids) - 1
            assert next_ids == prev_ids - {prev["harvested"]}
        # Harvesting goes on until no mature fruit is left.
        assert len(states[-1]["fruits"]) == 1


def test_mature_fruit_count_is_within_params(tiny_dataset):
    lo, hi = SynthParams().mature
    for cid in _clusters(tiny_dataset):
        ann = _annotations(tiny_dataset, cid)
        n_first = len(ann["states"][0]["fruits"])
        assert lo <= n_first <= hi
        assert len(ann["states"]) == n_first
        assert sum(f["kind"] == "m" for f in ann["scene"]["fruits"]) == n_first


# ---------------------------------------------------------------------------------------------
# The picking rule


def test_picking_order_ranks_blocked_fruit_after_unblocked(blocked_scene):
    present = {f["id"] for f in blocked_scene["fruits"]}
    # f0 is the ripest, but the nearer f1 covers it: it goes last; green fruit never appear.
    assert picking_order(blocked_scene, present) == ["f1", "f2", "f0"]


def test_picking_order_frees_fruit_once_the_blocker_is_removed(blocked_scene):
    present = {f["id"] for f in blocked_scene["fruits"]}
    assert picking_order(blocked_scene, present - {"f1"}) == ["f0", "f2"]


def test_picking_order_is_pure(blocked_scene):
    before = copy.deepcopy(blocked_scene)
    present = {"f0", "f1", "f2", "g0"}
    first = picking_order(blocked_scene, present)
    assert picking_order(blocked_scene, set(present)) == first
    assert blocked_scene == before
    assert present == {"f0", "f1", "f2", "g0"}


def test_picking_order_reproduces_the_annotated_ranks(tiny_dataset):
    for cid in _clusters(tiny_dataset):
        ann = _annotations(tiny_dataset, cid)
        scene = ann["scene"]
        present = {f["id"] for f in scene["fruits"]}
        for st in ann["states"]:
            assert picking_order(scene, present) == _order(st), (cid, st["state"])
            present -= {st["harvested"]}


def test_removing_a_fruit_reorders_the_rest_in_some_generated_cluster():
    params = SynthParams()
    for index in range(40):
        scene, *_ = make_cluster(123, index, params)
        present = {f["id"] for f in scene["fruits"]}
        while True:
            order = picking_order(scene, present)
            if len(order) < 2:
                break
            present = present - {order[0]}
            if picking_order(scene, present) != order[1:]:
                return
    pytest.fail("no generated cluster of 40 re-ranks its fruit after a harvest")


# ---------------------------------------------------------------------------------------------
# Noise


def test_noise_is_off_by_default():
    assert SynthParams().label_noise == 0.0
    assert SynthParams().box_noise == 0.0


def test_label_noise_swaps_ranks_but_keeps_boxes_and_harvest(tiny_dataset, tmp_path):
    noisy = tmp_path / "noisy"
    generate(noisy, clusters=2, seed=123, params=SynthParams(label_noise=1.0), workers=1)
    changed = 0
    for cid in _clusters(noisy):
        clean, dirty = _annotations(tiny_dataset, cid), _annotations(noisy, cid)
        assert dirty["scene"] == clean["scene"]
        for a, b in zip(clean["states"], dirty["states"], strict=True):
            assert [f["box"] for f in a["fruits"]] == [f["box"] for f in b["fruits"]]
            assert a["harvested"] == b["harvested"]
            if len(a["fruits"]) > 1:
                assert _order(a) != _order(b)
                changed += 1
    assert changed > 0


def test_box_noise_moves_boxes_but_keeps_ranks(tiny_dataset, tmp_path):
    noisy = tmp_path / "boxnoise"
    generate(noisy, clusters=2, seed=123, params=SynthParams(box_noise=0.1), workers=1)
    for cid in _clusters(noisy):
        clean, dirty = _annotations(tiny_dataset, cid), _annotations(noisy, cid)
        for a, b in zip(clean["states"], dirty["states"], strict=True):
            assert [f["rank"] for f in a["fruits"]] == [f["rank"] for f in b["fruits"]]
            assert [f["box"] for f in a["fruits"]] != [f["box"] for f in b["fruits"]]


def test_the_rule_reads_the_ripeness_the_skin_shows():
    """Two free fruit whose drawn ripeness and colour spread (tint) disagree: the one that looks
    riper is picked first, and it is drawn redder (its red share of the skin is larger)."""
    scene, *_ = make_cluster(3, 0, SynthParams())
    scene = copy.deepcopy(scene)
    template = next(f for f in scene["fruits"] if f["kind"] == "m")
    cy = float(scene["height"]) / 2
    scene["fruits"] = []
    for fid, cx, ripeness, tint in (("f0", 60.0, 0.80, -0.08), ("f1", 160.0, 0.78, 0.08)):
        f = {**template, "id": fid, "cx": cx, "cy": cy, "r": 30.0, "ripeness": ripeness}
        f.update(tint=tint, shade=1.0, ribs=0, rib_depth=0.0, pedicel=[cx, cy - 60])
        scene["fruits"].append(f)
    scene["leaves"] = []
    assert skin_ripeness(scene["fruits"][0]) < skin_ripeness(scene["fruits"][1])
    assert picking_order(scene, {"f0", "f1"}) == ["f1", "f0"]
    image = Renderer(scene).render({"f0", "f1"}).astype(float)

    def red_share(cx: int) -> float:
        y = int(cy)
        b, g, r = image[y - 8 : y + 8, cx - 8 : cx + 8].reshape(-1, 3).mean(0)
        return r / (b + g + r)

    assert red_share(160) > red_share(60)
