"""Import from annotation formats, checks, and post-harvest states by inpainting."""

from __future__ import annotations

import json
import shutil

import cv2
import numpy as np
import pytest

from export.dataset import build_states, check, export_annotations, import_annotations, load_states

OUT = {"coco": "ann.json", "labelme": "", "cvat": "ann.xml"}


def first_states(root):
    out = {}
    for cid in json.loads((root / "dataset.json").read_text())["clusters"]:
        st = json.loads((root / cid / "annotations.json").read_text())["states"][0]
        out[cid] = [(f["id"], f["box"], f["rank"]) for f in st["fruits"]]
    return out


@pytest.mark.parametrize("fmt", ["coco", "labelme", "cvat"])
def test_import_round_trips_boxes_ranks_and_ids(tiny_dataset, tmp_path, fmt):
    src = tmp_path / fmt / OUT[fmt] if OUT[fmt] else tmp_path / fmt
    export_annotations(tiny_dataset, fmt, src)
    problems = import_annotations(fmt, src, tmp_path / "back")
    assert problems == []
    assert first_states(tmp_path / "back") == first_states(tiny_dataset)


@pytest.fixture
def broken(tiny_dataset, tmp_path):
    root = tmp_path / "broken"
    shutil.copytree(tiny_dataset, root)
    path = root / "c00000" / "annotations.json"
    ann = json.loads(path.read_text())
    st = ann["states"][0]
    f = st["fruits"]
    assert len(f) >= 2
    f[0]["box"] = [-50, 10, 20, 40]  # outside the image
    f[1]["box"] = [30, 30, 30, 60]  # zero width
    f[1]["rank"] = f[0]["rank"]  # duplicate rank
    ann["states"][1]["fruits"][0].pop("rank")  # missing rank
    ann["states"][1]["fruits"][0]["id"] = ""  # missing id
    st2 = ann["states"][-1]
    st2["fruits"][0]["rank"] = 3  # a gap (1 fruit ranked 3)
    path.write_text(json.dumps(ann))
    (root / "c00001" / ann["states"][0]["image"]).unlink()  # missing image
    (root / "c00002" / "state_00.jpg").write_bytes(b"not a jpeg")  # unreadable image
    return root


def test_check_lists_every_problem_with_file_and_field(broken):
    problems = check(broken)
    text = "\n".join(problems)
    for needle in (
        "fruits[0].box: outside the image",
        "fruits[1].box: zero or negative size",
        "rank: duplicate ranks",
        "fruits[0].rank: missing",
        "fruits[0].id: missing",
        "rank: gaps",
        "image: missing file state_00.jpg",
        "image: unreadable file state_00.jpg",
    ):
        assert needle in text, needle
    assert all("annotations.json: states[" in p for p in problems)


def test_check_cli_exits_non_zero_on_problems(broken, repo_env):
    import subprocess
    import sys

    p = subprocess.run(
        [sys.executable, "-m", "export.dataset", "check", str(broken)],
        capture_output=True,
        text=True,
        env=repo_env,
        timeout=60,
    )
    assert p.returncode == 1 and p.stdout.strip().endswith("problem(s)")


def test_states_remove_each_pick_by_inpainting(tiny_dataset, tmp_path):
    src = tmp_path / "single"
    export_annotations(tiny_dataset, "cvat", src / "ann.xml")
    assert import_annotations("cvat", src / "ann.xml", tmp_path / "real") == []
    summary = build_states(tmp_path / "real")
    assert summary["clusters_built"] == 6
    states = [s for s in load_states(tmp_path / "real") if s.cluster_id == "c00000"]
    assert [len(s.ids) for s in states] == list(range(len(states[0].ids), 0, -1))
    first, second = states[0], states[1]
    picked = first.ids[int(np.argmin(first.ranks))]
    assert picked not in second.ids
    a = cv2.imread(str(first.image)).astype(int)
    b = cv2.imread(str(second.image)).astype(int)
    x1, y1, x2, y2 = first.boxes[list(first.ids).index(picked)].astype(int)
    inside = np.abs(a[y1:y2, x1:x2] - b[y1:y2, x1:x2]).mean()
    outside = np.abs(a[: max(1, y1 - 40)] - b[: max(1, y1 - 40)]).mean()
    assert inside > 5 * max(outside, 0.5)
    assert check(tmp_path / "real") == []
