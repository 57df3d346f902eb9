"""The annotator's tool: contact sheets, entry skeletons and the check of a clusters file."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import pytest

from export import annotate

ROOT = Path(__file__).resolve().parents[2]
REAL = ROOT.parent / "shared" / "real" / "tomato_plant"

pytestmark = pytest.mark.skipif(
    not (REAL / "annotations.json").is_file(),
    reason=f"the real photos are not at {REAL} (docs/annotating.md says where they come from)",
)

PHOTO = REAL / "images" / "0011.jpg"
COCO = REAL / "annotations.json"


def _run(capsys, *argv: str) -> tuple[int, str]:
    code = annotate.main(list(argv))
    return code, capsys.readouterr().out


def test_sheet_writes_the_region_times_the_zoom(tmp_path, capsys):
    out = tmp_path / "sheet.png"
    region = ["100", "300", "500", "560"]
    code, _ = _run(capsys, "sheet", "--photo", str(PHOTO), "--coco", str(COCO), "--region",
                   *region, "--zoom", "2", "--out", str(out))  # fmt: skip
    image = cv2.imread(str(out))
    assert code == 0
    assert image.shape[:2] == (2 * 260, 2 * 400)


def test_new_fills_the_boxes_of_the_ids_from_coco(capsys):
    code, out = _run(capsys, "new", "--photo", str(PHOTO), "--coco", str(COCO),
                     "--ids", "r1", "r5", "--crop", "0", "335", "815", "840")  # fmt: skip
    entry = json.loads(out)
    assert code == 0
    assert entry["image"] == "images/0011.jpg"
    assert [f["id"] for f in entry["fruits"]] == ["r1", "r5"]
    assert entry["fruits"][1]["box"] == [0.4, 471.8, 134.5, 635.3]


def test_check_passes_on_the_shared_clusters(capsys):
    code, out = _run(capsys, "check", str(REAL / "clusters.json"))
    assert code == 0, out
    assert out.strip().endswith("0 problems")


@pytest.mark.parametrize(
    "name", json.loads((ROOT / "weights" / "recipe.json").read_text())["real_clusters"]
)
def test_check_passes_on_every_clusters_file_the_recipe_trains_on(name, capsys):
    # camera.json's boxes come from YOLO labels in the frame the photo's EXIF orientation
    # gives; an entry whose box is not its id's box there is a problem.
    code, out = _run(capsys, "check", str(ROOT / name))
    assert code == 0, out
    assert out.strip().endswith("0 problems")


def _one_entry(tmp_path: Path, **change) -> Path:
    entry = json.loads((REAL / "clusters.json").read_text())["probes"][0] | change
    path = tmp_path / "clusters.json"
    path.write_text(json.dumps({"root": str(REAL), "clusters": [entry]}))
    return path


def test_check_fails_on_an_id_the_photo_does_not_have(tmp_path, capsys):
    path = _one_entry(tmp_path, blocked={"r5": ["r1"], "r4": ["r7", "g99"]})
    code, out = _run(capsys, "check", str(path))
    assert code == 1
    assert "PROBLEM r4 blocked by g99: no such box" in out


def test_check_fails_on_a_candidate_whose_box_is_another_id(tmp_path, capsys):
    entry = json.loads((REAL / "clusters.json").read_text())["probes"][0]
    fruits = [f | {"id": "r3"} if f["id"] == "r6" else f for f in entry["fruits"]]
    path = _one_entry(tmp_path, fruits=fruits, first_in=["r1", "r12", "r7", "r3"],
                      ripe_before=[])  # fmt: skip
    code, out = _run(capsys, "check", str(path))
    assert code == 1
    assert "PROBLEM r3: box" in out


def test_check_fails_on_a_before_pair_the_blocked_list_does_not_hold(tmp_path, capsys):
    path = _one_entry(tmp_path, before=[["r1", "r5"], ["r4", "r7"]])
    code, out = _run(capsys, "check", str(path))
    assert code == 1
    assert "before r4>r7: r7 is not listed as blocked by r4" in out
