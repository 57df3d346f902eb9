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


def by_line(root):
    """``root``'s first states as a YOLO round trip gives them back: YOLO labels carry no
    ids, so a fruit is named by its label line."""
    return {
        cid: [(str(n), box, rank) for n, (_, box, rank) in enumerate(fruits)]
        for cid, fruits in first_states(root).items()
    }


def test_yolo_export_import_round_trips_boxes_and_ranks_without_order(tiny_dataset, tmp_path):
    from export.dataset import main

    yolo, back = tmp_path / "yolo", tmp_path / "back"
    assert main(["export", str(tiny_dataset), "--to", "yolo", "--out", str(yolo)]) == 0
    # No --order: the order.json the export wrote beside data.yaml is read.
    assert main(["import", str(yolo), "--from", "yolo", "--out", str(back)]) == 0
    assert first_states(back) == by_line(tiny_dataset)
    # data.yaml itself named as the source finds it too.
    assert import_annotations("yolo", yolo / "data.yaml", tmp_path / "again") == []
    assert first_states(tmp_path / "again") == by_line(tiny_dataset)


def test_yolo_import_order_option_wins_over_the_order_beside(tiny_dataset, tmp_path):
    yolo = tmp_path / "yolo"
    export_annotations(tiny_dataset, "yolo", yolo)
    beside = json.loads((yolo / "order.json").read_text())
    (yolo / "order.json").write_text(json.dumps({k: v[::-1] for k, v in beside.items()}))
    given = tmp_path / "given.json"
    given.write_text(json.dumps(beside))
    assert import_annotations("yolo", yolo, tmp_path / "back", order=given) == []
    assert first_states(tmp_path / "back") == by_line(tiny_dataset)


def write_label(path, lines):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n")


def test_yolo_import_reads_splits_classes_segments_and_the_order_file(tmp_path):
    root = tmp_path / "yolo"
    for split in ("train", "val", "test"):
        (root / "images" / split).mkdir(parents=True)
        cv2.imwrite(
            str(root / "images" / split / f"{split}.jpg"), np.zeros((100, 200, 3), np.uint8)
        )
    (root / "data.yaml").write_text(
        "path: .\ntrain: images/train\nval: images/val\nnames: [leaf, ripe]\n"
    )
    write_label(
        root / "labels/train/train.txt",
        ["1 0.25 0.5 0.1 0.2", "0 0.5 0.5 0.2 0.2", "1 0.75 0.5 0.1 0.4"],
    )
    write_label(root / "labels/val/val.txt", ["1 0.1 0.1 0.3 0.1 0.3 0.3 0.1 0.3"])  # a segment
    # test.jpg has no label file: a background image, left out
    order = tmp_path / "order.json"
    order.write_text(json.dumps({"images/train/train.jpg": [2, 0], "val.jpg": [0]}))
    out = tmp_path / "out"
    assert import_annotations("yolo", root, out, category="ripe", order=order) == []
    assert first_states(out) == {
        "c00000": [("0", [40.0, 40.0, 60.0, 60.0], 2), ("2", [140.0, 30.0, 160.0, 70.0], 1)],
        "c00001": [("0", [20.0, 10.0, 60.0, 30.0], 1)],
    }
    ann = json.loads((out / "c00001" / "annotations.json").read_text())
    assert ann["source_image"] == "images/val/val.jpg"
    assert ann["states"][0]["fruits"][0]["polygon"] == [
        [20.0, 10.0],
        [60.0, 10.0],
        [60.0, 30.0],
        [20.0, 30.0],
    ]


def unranked_coco(tiny_dataset, tmp_path):
    """A COCO export with no rank, as annotation tools write it."""
    coco = tmp_path / "coco" / "ann.json"
    export_annotations(tiny_dataset, "coco", coco)
    doc = json.loads(coco.read_text())
    for ann in doc["annotations"]:
        ann["attributes"].pop("rank")
    coco.write_text(json.dumps(doc))
    return coco


def test_import_without_ranks_writes_nothing_and_says_how_to_give_them(
    tiny_dataset, tmp_path, capsys
):
    from export.dataset import main

    coco = unranked_coco(tiny_dataset, tmp_path)
    out = tmp_path / "mine"
    assert main(["import", str(coco), "--from", "coco", "--out", str(out)]) == 1
    text = capsys.readouterr().out
    assert f"{out / 'c00000' / 'annotations.json'}: states[0]: fruits[0].rank: missing" in text
    assert "--order FILE (COCO, YOLO, VOC); see docs/annotating.md" in text
    last = text.strip().splitlines()[-2:]
    assert last[0] == f"nothing written to {out}" and last[1].endswith(" problem(s)")
    assert not out.exists()
    assert not list(tmp_path.glob(".*importing"))


def test_import_with_an_order_file_gives_the_ranks(tiny_dataset, tmp_path):
    coco = unranked_coco(tiny_dataset, tmp_path)
    doc = json.loads(coco.read_text())
    names = {img["id"]: img["file_name"] for img in doc["images"]}
    order = {}
    for ann in doc["annotations"]:
        order.setdefault(names[ann["image_id"]], []).append(ann["id"])
    (tmp_path / "order.json").write_text(json.dumps(order))
    out = tmp_path / "mine"
    assert import_annotations("coco", coco, out, order=tmp_path / "order.json") == []
    for fruits in first_states(out).values():
        assert [rank for _, _, rank in fruits] == list(range(1, len(fruits) + 1))


def test_reimport_replaces_the_earlier_import_with_its_states(tiny_dataset, tmp_path):
    src = tmp_path / "cvat" / "ann.xml"
    export_annotations(tiny_dataset, "cvat", src)
    out = tmp_path / "real"
    assert import_annotations("cvat", src, out) == []
    build_states(out)
    assert list(out.glob("c00000/state_01.*"))
    assert import_annotations("cvat", src, out) == []
    assert sorted(p.name for p in (out / "c00000").iterdir()) == [
        "annotations.json",
        "state_00.jpg",
    ]
    assert check(out) == []


def test_import_does_not_replace_a_dataset_it_did_not_make(tiny_dataset, tmp_path):
    from export.dataset import DatasetError

    src = tmp_path / "cvat" / "ann.xml"
    export_annotations(tiny_dataset, "cvat", src)
    synthetic = tmp_path / "synthetic"
    shutil.copytree(tiny_dataset, synthetic)
    with pytest.raises(DatasetError, match="holds a 'synthetic' dataset, not an import"):
        import_annotations("cvat", src, synthetic)
    (tmp_path / "notes").mkdir()
    (tmp_path / "notes" / "todo.txt").write_text("mine")
    with pytest.raises(DatasetError, match="exists and is not a dataset"):
        import_annotations("cvat", src, tmp_path / "notes")
    assert first_states(synthetic) == first_states(tiny_dataset)


def test_states_skips_clusters_without_a_full_order(tiny_dataset, tmp_path):
    src = tmp_path / "cvat" / "ann.xml"
    export_annotations(tiny_dataset, "cvat", src)
    out = tmp_path / "real"
    assert import_annotations("cvat", src, out) == []
    path = out / "c00001" / "annotations.json"
    ann = json.loads(path.read_text())
    ann["states"][0]["fruits"][0]["rank"] = None  # as an unranked import would leave it
    path.write_text(json.dumps(ann))
    assert build_states(out) == {"clusters_built": 5, "clusters_skipped": 1}
    assert len(json.loads(path.read_text())["states"]) == 1


def test_states_records_the_hole_size_it_painted_with(tiny_dataset, tmp_path):
    from export.dataset import main

    src = tmp_path / "cvat" / "ann.xml"
    export_annotations(tiny_dataset, "cvat", src)
    out = tmp_path / "real"
    assert import_annotations("cvat", src, out) == []
    manifest = out / "dataset.json"
    assert "inpaint_max_hole_px" not in json.loads(manifest.read_text())  # no states yet
    assert main(["states", str(out), "--hole-px", "24"]) == 0
    assert json.loads(manifest.read_text())["inpaint_max_hole_px"] == 24
    build_states(out)  # painted again at full resolution
    assert json.loads(manifest.read_text())["inpaint_max_hole_px"] is None


def test_yolo_import_reads_what_supervision_writes(tmp_path):
    sv = pytest.importorskip("supervision")
    image = str(tmp_path / "row3.jpg")
    cv2.imwrite(image, np.zeros((100, 200, 3), np.uint8))
    det = sv.Detections(
        xyxy=np.array([[10, 20, 40, 60.5], [50, 10, 90, 45]]), class_id=np.array([1, 0])
    )
    yolo = tmp_path / "yolo"
    sv.DetectionDataset(["leaf", "ripe"], [image], {image: det}).as_yolo(
        images_directory_path=str(yolo / "train/images"),  # Roboflow's layout
        annotations_directory_path=str(yolo / "train/labels"),
        data_yaml_path=str(yolo / "data.yaml"),
    )
    (tmp_path / "order.json").write_text(json.dumps({"row3.jpg": [0]}))
    out = tmp_path / "out"
    assert (
        import_annotations("yolo", yolo, out, category="ripe", order=tmp_path / "order.json") == []
    )
    assert first_states(out) == {"c00000": [("0", [10.0, 20.0, 40.0, 60.5], 1)]}


# ------------------------------------------------------------------------------ Pascal VOC


def voc_object(name, box, extra=""):
    xmin, ymin, xmax, ymax = box
    return (
        f"<object><name>{name}</name><pose>Unspecified</pose><truncated>1</truncated>"
        f"<difficult>1</difficult><bndbox><xmin>{xmin}</xmin><ymin>{ymin}</ymin>"
        f"<xmax>{xmax}</xmax><ymax>{ymax}</ymax></bndbox>{extra}</object>"
    )


def voc_rank(rank, fid=None):
    """Attributes as CVAT's Pascal VOC export writes them."""
    pairs = [("rank", rank)] + ([("id", fid)] if fid else [])
    attrs = "".join(f"<attribute><name>{n}</name><value>{v}</value></attribute>" for n, v in pairs)
    return f"<attributes>{attrs}</attributes>"


def write_voc(path, filename, objects, size=(200, 100), head=""):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(
        f'<?xml version="1.0"?>\n{head}<annotation><folder>VOC</folder>'
        f"<filename>{filename}</filename><size><width>{size[0]}</width>"
        f"<height>{size[1]}</height><depth>3</depth></size><segmented>0</segmented>"
        + "".join(objects)
        + "</annotation>\n"
    )


def test_voc_import_reads_boxes_ranks_ids_and_the_order_file(tmp_path):
    ann, images = tmp_path / "voc" / "Annotations", tmp_path / "voc" / "JPEGImages"
    images.mkdir(parents=True)
    for name in ("a.jpg", "b.jpg"):
        cv2.imwrite(str(images / name), np.zeros((100, 200, 3), np.uint8))
    write_voc(
        ann / "a.xml",
        "a.jpg",
        [
            voc_object("ripe", (41, 41, 60, 60), voc_rank(2, "t7")),  # CVAT's attributes
            voc_object("leaf", (1, 1, 200, 100), voc_rank(1)),  # another class: left out
            voc_object("ripe", (0, 1, 20, 30), "<rank>1</rank>"),  # a rank child; xmin from 0
        ],
    )
    write_voc(
        ann / "b.xml",
        "b.jpg",
        [voc_object("ripe", b) for b in [(11, 21, 40.5, 60), (51, 11, 90, 45)]],
    )
    order = tmp_path / "order.json"
    order.write_text(json.dumps({"b.jpg": [1, 0]}))  # object numbers, first pick first
    out = tmp_path / "out"
    assert import_annotations("voc", ann, out, images, "ripe", order) == []
    # 1-based pixels to pixel edges from 0: xmin and ymin lose 1, never below 0
    assert first_states(out) == {
        "c00000": [("t7", [40.0, 40.0, 60.0, 60.0], 2), ("2", [0.0, 0.0, 20.0, 30.0], 1)],
        "c00001": [("0", [10.0, 20.0, 40.5, 60.0], 2), ("1", [50.0, 10.0, 90.0, 45.0], 1)],
    }
    st = json.loads((out / "c00000" / "annotations.json").read_text())["states"][0]
    assert (st["width"], st["height"], st["harvested"]) == (200, 100, "2")


def test_voc_import_finds_the_image_beside_the_file_and_refuses_a_missing_rank(tmp_path, capsys):
    from export.dataset import main

    voc = tmp_path / "voc"
    voc.mkdir()
    cv2.imwrite(str(voc / "row3.jpg"), np.zeros((100, 200, 3), np.uint8))
    write_voc(
        voc / "row3.xml",
        "row3.jpg",
        [voc_object("ripe", (11, 11, 30, 30), voc_rank(1)), voc_object("ripe", (41, 11, 60, 30))],
    )
    out = tmp_path / "mine"
    assert main(["import", str(voc / "row3.xml"), "--from", "voc", "--out", str(out)]) == 1
    text = capsys.readouterr().out
    assert f"{out / 'c00000' / 'annotations.json'}: states[0]: fruits[1].rank: missing" in text
    assert "--order FILE (COCO, YOLO, VOC)" in text
    assert f"nothing written to {out}" in text and not out.exists()
    (tmp_path / "order.json").write_text(json.dumps({"row3.jpg": [1, 0]}))
    argv = ["import", str(voc), "--from", "voc", "--out", str(out)]
    assert main([*argv, "--order", str(tmp_path / "order.json")]) == 0  # the folder, this time
    assert [f[2] for f in first_states(out)["c00000"]] == [2, 1]  # the order file wins


def test_voc_import_refuses_entities_a_misspelt_class_and_other_xml(tmp_path):
    from export.data.formats import FormatError

    lol = "".join(f'<!ENTITY lol{k} "{f"&lol{k - 1};" * 10}">' for k in range(1, 10))
    bomb = tmp_path / "bomb.xml"
    rank = "<attributes><attribute><name>rank</name><value>&lol9;</value></attribute></attributes>"
    head = f'<!DOCTYPE annotation [<!ENTITY lol0 "lol">{lol}]>\n'
    write_voc(bomb, "a.jpg", [voc_object("ripe", (1, 1, 5, 5), rank)], head=head)
    with pytest.raises(FormatError, match=r"^bomb.xml: refused, XML entities or external refer"):
        import_annotations("voc", bomb, tmp_path / "out")
    good = tmp_path / "voc" / "a.xml"
    write_voc(good, "a.jpg", [voc_object("ripe", (1, 1, 5, 5), voc_rank(1))])
    with pytest.raises(FormatError, match=r"no object named 'Ripe' among \['ripe'\]"):
        import_annotations("voc", good.parent, tmp_path / "out", category="Ripe")
    cvat = tmp_path / "cvat.xml"
    cvat.write_text('<annotations><image id="0" name="a.jpg"/></annotations>')
    with pytest.raises(FormatError, match="not Pascal VOC"):
        import_annotations("voc", cvat, tmp_path / "out")
    assert not (tmp_path / "out").exists()
