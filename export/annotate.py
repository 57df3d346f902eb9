r"""The annotator's tool for clusters files (docs/annotating.md, "Picking annotations").

    python -m export.annotate sheet --photo ../shared/real/tomato_plant/images/0131.jpg \
        --coco ../shared/real/tomato_plant/annotations.json --region 300 200 900 700 --zoom 2 \
        --out runs/0131.png
    python -m export.annotate new --photo ../shared/real/tomato_plant/images/0131.jpg \
        --coco ../shared/real/tomato_plant/annotations.json --ids r3 r5 r7 --crop 300 200 900 700
    python -m export.annotate check annotations/tomato_plant.json

``sheet``: the photo (or a region of it, zoomed) with every box numbered by its id: r1..rN the
photo's ripe boxes, g1..gM its green ones, each in the order of the annotation file. ``new``:
the JSON skeleton of an entry, its boxes copied from the annotations, for a person to complete.
``check``: loads the file as the benchmark does and lists, per cluster, its candidates, its
pairs and what is wrong with it; exits 1 when anything is.

Boxes come from a COCO file (category 1 red, 2 green) or, without ``--coco``, from the YOLO
labels of the photo (``labels/<stem>.txt`` beside ``images/``; classes 1 and 2, half and fully
ripe, are red, class 0 green), numbered in line order. ``check`` reads ``annotations.json`` in
the file's image root when there, else the YOLO labels.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
from functools import cache
from pathlib import Path

import cv2
import numpy as np

from export.data.images import read_bgr
from export.data.realdata import RealCluster, RealDataError, load_clusters

log = logging.getLogger(__name__)

Box = tuple[float, float, float, float]
BOX_TOLERANCE = 1.0  # px: entry boxes are the annotation's, rounded to 0.1 px
COLOURS = {"r": (0, 230, 255), "g": (255, 200, 0)}  # BGR: ripe yellow, green cyan
YOLO_RED = {1, 2}  # b_half_ripened, b_fully_ripened


def _xyxy(x1: float, y1: float, x2: float, y2: float) -> Box:
    return (round(x1, 1), round(y1, 1), round(x2, 1), round(y2, 1))


def _numbered(boxes: list[tuple[bool, Box]]) -> dict[str, Box]:
    """``{"r1": box, ..., "g1": box, ...}`` from (ripe, box) in file order."""
    out: dict[str, Box] = {}
    counts = {"r": 0, "g": 0}
    for ripe, box in boxes:
        kind = "r" if ripe else "g"
        counts[kind] += 1
        out[f"{kind}{counts[kind]}"] = box
    return out


@cache
def _coco(path: Path) -> dict:
    return json.loads(path.read_text())


def coco_boxes(coco: Path, photo: Path) -> dict[str, Box]:
    """The numbered boxes of ``photo`` in a COCO file (matched by path, else by file name)."""
    doc = _coco(coco.resolve())
    images = doc["images"]
    match = [im for im in images if (coco.parent / im["file_name"]).resolve() == photo.resolve()]
    match = match or [im for im in images if Path(im["file_name"]).name == photo.name]
    if not match:
        raise RealDataError(f"{coco}: no image {photo.name}")
    ripe_boxes = []
    for ann in doc["annotations"]:
        if ann["image_id"] == match[0]["id"]:
            x, y, w, h = ann["bbox"]
            ripe_boxes.append((ann["category_id"] == 1, _xyxy(x, y, x + w, y + h)))
    return _numbered(ripe_boxes)


# The YOLO lines already named by a warning: each is named once a process.
_WARNED: set[tuple[Path, int]] = set()


def _yolo(photo: Path, shape: tuple[int, ...] | None) -> list[tuple[int, Box]]:
    """(class, box in photo pixels) of each line of ``photo``'s YOLO label file, in order;
    ``shape`` (height, width, ...) where the photo has been read already. A line whose box
    has no width or height marks no fruit: it is left out (and numbers none), with a
    warning that names it the first time it is read."""
    labels = photo.parent.parent / "labels" / f"{photo.stem}.txt"
    if not labels.is_file():
        raise RealDataError(f"{photo}: no --coco given and no YOLO labels at {labels}")
    h, w = (shape or read_bgr(photo).shape)[:2]
    out = []
    for n, line in enumerate(labels.read_text().splitlines(), 1):
        if not line.strip():
            continue
        c, x, y, bw, bh = line.split()[:5]
        if float(bw) <= 0 or float(bh) <= 0:
            if (labels, n) not in _WARNED:  # a fine-tuning reads the labels once per fold
                _WARNED.add((labels, n))
                log.warning("%s line %d: a box of no size (%s x %s), left out", labels, n, bw, bh)
            continue
        cx, cy, hw, hh = float(x) * w, float(y) * h, float(bw) * w / 2, float(bh) * h / 2
        out.append((int(c), _xyxy(cx - hw, cy - hh, cx + hw, cy + hh)))
    return out


def yolo_labels(
    photo: Path, shape: tuple[int, ...] | None = None
) -> tuple[dict[str, Box], dict[str, int]]:
    """The numbered boxes of ``photo`` from its YOLO label file, in photo pixels, and each
    one's YOLO class; ``shape`` (height, width, ...) where the photo has been read already."""
    lines = _yolo(photo, shape)
    boxes = _numbered([(c in YOLO_RED, box) for c, box in lines])
    return boxes, {fid: c for fid, (c, _) in zip(boxes, lines, strict=True)}


def yolo_boxes(photo: Path) -> dict[str, Box]:
    """The numbered boxes of ``photo`` from its YOLO label file, in photo pixels."""
    return yolo_labels(photo)[0]


def photo_boxes(photo: Path, coco: Path | None) -> dict[str, Box]:
    return coco_boxes(coco, photo) if coco else yolo_boxes(photo)


def sheet(photo: np.ndarray, boxes: dict[str, Box], region: Box | None, zoom: float) -> np.ndarray:
    """``photo`` cut to ``region`` (clipped to the photo), scaled by ``zoom``, every box drawn
    with its id: ripe and green in two colours, labels sized to the box, on a filled tag."""
    h, w = photo.shape[:2]
    x1, y1, x2, y2 = region or (0, 0, w, h)
    x1, y1, x2, y2 = max(int(x1), 0), max(int(y1), 0), min(int(x2), w), min(int(y2), h)
    if x2 <= x1 or y2 <= y1:
        raise RealDataError(f"region {region} lies outside the {w}x{h} photo")
    size = (round((x2 - x1) * zoom), round((y2 - y1) * zoom))
    interp = cv2.INTER_CUBIC if zoom > 1 else cv2.INTER_AREA
    out = cv2.resize(photo[y1:y2, x1:x2], size, interpolation=interp)
    line = max(1, round(2 * zoom))
    for fid, box in boxes.items():
        bx1, by1, bx2, by2 = ((np.array(box) - [x1, y1, x1, y1]) * zoom).round().astype(int)
        if bx2 <= 0 or by2 <= 0 or bx1 >= size[0] or by1 >= size[1]:
            continue
        colour = COLOURS[fid[0]]
        cv2.rectangle(out, (int(bx1), int(by1)), (int(bx2), int(by2)), colour, line)
        # Ripe tags at the top-left corner, green at the bottom-left: overlapping boxes
        # of the two kinds do not stack their tags.
        scale = float(np.clip(min(bx2 - bx1, by2 - by1) / 110, 0.5, 1.6))
        thick = max(1, round(2 * scale))
        (tw, th), base = cv2.getTextSize(fid, cv2.FONT_HERSHEY_SIMPLEX, scale, thick)
        tx = int(np.clip(bx1, 0, size[0] - tw - 4))
        ty = int(np.clip(by1 + th + 4 if fid[0] == "r" else by2 - base - 2, th + 2, size[1] - 4))
        cv2.rectangle(out, (tx, ty - th - 3), (tx + tw + 4, ty + base), colour, -1)
        cv2.putText(out, fid, (tx + 2, ty), cv2.FONT_HERSHEY_SIMPLEX, scale, (0, 0, 0), thick)
    return out


def skeleton(image: str, boxes: dict[str, Box], ids: list[str], crop: Box) -> dict:
    """An entry with the candidates' boxes filled in; all free until a person says otherwise."""
    missing = [fid for fid in ids if fid not in boxes or not fid.startswith("r")]
    if missing:
        raise RealDataError(f"{image}: {missing} are not ripe boxes of this photo")
    return {
        "image": image,
        "crop": [round(v) for v in crop],
        "fruits": [{"id": fid, "box": list(boxes[fid])} for fid in ids],
        "blocked": {},
        "first_in": list(ids),
        "before": [],
        "ripe_before": [],
        "confidence": "medium",
        "why": "",
    }


def problems(cluster: RealCluster, boxes: dict[str, Box]) -> list[str]:
    """What is wrong with ``cluster`` given its photo's numbered ``boxes``."""
    out = []
    for fid, box in zip(cluster.ids, cluster.boxes, strict=True):
        if not fid.startswith("r") or fid not in boxes:
            out.append(f"candidate {fid} is not a ripe box of the photo")
        elif np.abs(box - boxes[fid]).max() > BOX_TOLERANCE:
            out.append(f"{fid}: box {box.tolist()} is not the annotation's {list(boxes[fid])}")
    for back, fronts in cluster.blocked.items():
        if back not in cluster.ids:
            out.append(f"blocked {back} is not a candidate")
        out += [f"{back} blocked by {f}: no such box" for f in fronts if f not in boxes]
    for front, back in cluster.before:
        if front not in cluster.blocked.get(back, ()):
            out.append(f"before {front}>{back}: {back} is not listed as blocked by {front}")
    out += [
        f"ripe_before {a}>{b}: {m} is blocked"
        for a, b in cluster.ripe_before
        for m in (a, b)
        if m in cluster.blocked
    ]
    loose = [fid for fid in cluster.ids if fid not in cluster.first_in | cluster.blocked.keys()]
    if loose:
        out.append(f"{loose} are neither in first_in nor blocked")
    return out


def _pairs(pairs) -> str:
    return " ".join(f"{a}>{b}" for a, b in pairs) or "-"


def report(cluster: RealCluster, boxes: dict[str, Box]) -> list[str]:
    """The lines ``check`` prints for one cluster; problems start with ``PROBLEM``."""
    blocked = "; ".join(f"{b} by {' '.join(fs)}" for b, fs in cluster.blocked.items()) or "-"
    x1, y1, x2, y2 = cluster.crop
    unlisted = [
        fid
        for fid, (bx1, by1, bx2, by2) in boxes.items()
        if fid.startswith("r")
        and fid not in cluster.ids
        and bx1 >= x1
        and by1 >= y1
        and bx2 <= x2
        and by2 <= y2
    ]
    lines = [
        f"{cluster.name} ({cluster.confidence}): {' '.join(cluster.ids)}",
        f"  free {' '.join(f for f in cluster.ids if f in cluster.first_in)}; blocked {blocked}",
        f"  before {_pairs(cluster.before)}; ripe_before {_pairs(cluster.ripe_before)};"
        f" {len(cluster.free_pairs)} free/blocked pairs",
    ]
    if unlisted:
        lines.append(f"  ripe boxes inside the crop not listed: {' '.join(unlisted)}")
    return lines + [f"  PROBLEM {p}" for p in problems(cluster, boxes)]


def _root_coco(path: Path) -> Path | None:
    doc = json.loads(path.read_text())
    root = path.parent / (doc.get("root", ".") if isinstance(doc, dict) else ".")
    coco = root / "annotations.json"
    return coco if coco.is_file() else None


def check(path: Path, coco: Path | None = None) -> int:
    """Print every cluster of ``path`` and its problems; the number of problems."""
    try:
        clusters = load_clusters(path)
    except RealDataError as exc:
        print(f"PROBLEM {exc}")
        return 1
    coco = coco or _root_coco(path)
    found = 0
    for cluster in clusters:
        try:
            lines = report(cluster, photo_boxes(cluster.photo, coco))
        except RealDataError as exc:
            lines = [cluster.name, f"  PROBLEM {exc}"]
        found += sum(line.startswith("  PROBLEM") for line in lines)
        print("\n".join(lines))
    pairs = [sum(len(getattr(c, k)) for c in clusters) for k in ("before", "ripe_before")]
    free = sum(len(c.free_pairs) for c in clusters)
    print(
        f"{len(clusters)} clusters in {len({c.photo for c in clusters})} photos: "
        f"{pairs[0]} occlusion, {pairs[1]} ripeness, {free} free/blocked pairs; {found} problems"
    )
    return found


def _relative(photo: Path, coco: Path | None) -> str:
    root = coco.parent if coco else photo.parent.parent
    try:
        return photo.resolve().relative_to(root.resolve()).as_posix()
    except ValueError:
        return str(photo)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    for name in ("sheet", "new"):
        s = sub.add_parser(name)
        s.add_argument("--photo", type=Path, required=True)
        s.add_argument("--coco", type=Path, help="a COCO file; without it the YOLO labels")
    sheet_p, new_p = sub.choices["sheet"], sub.choices["new"]
    sheet_p.add_argument("--region", type=float, nargs=4, metavar=("X1", "Y1", "X2", "Y2"))
    sheet_p.add_argument("--zoom", type=float, default=1.0)
    sheet_p.add_argument("--out", type=Path, required=True, help="a PNG")
    new_p.add_argument("--ids", nargs="+", required=True, help="the candidates: r3 r5 ...")
    new_p.add_argument(
        "--crop", type=float, nargs=4, required=True, metavar=("X1", "Y1", "X2", "Y2")
    )
    check_p = sub.add_parser("check")
    check_p.add_argument("file", type=Path)
    check_p.add_argument("--coco", type=Path, help="default: annotations.json in the file's root")
    args = p.parse_args(argv)
    if args.command == "sheet" and args.zoom <= 0:
        p.error("--zoom must be positive")
    try:
        if args.command == "check":
            return 1 if check(args.file, args.coco) else 0
        boxes = photo_boxes(args.photo, args.coco)
        if args.command == "new":
            entry = skeleton(_relative(args.photo, args.coco), boxes, args.ids, tuple(args.crop))
            print(json.dumps(entry, indent=1))
            return 0
        image = sheet(read_bgr(args.photo), boxes, args.region, args.zoom)
    except (RealDataError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    args.out.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(args.out), image):
        p.error(f"cannot write {args.out}")
    print(f"{args.out}: {image.shape[1]}x{image.shape[0]}, {len(boxes)} boxes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
