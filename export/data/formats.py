"""Annotation formats annotators already use, read into (and written from) one record type.

COCO instance JSON: every annotation of the ripe-fruit category is a fruit; its box is
``bbox`` [x, y, w, h], its polygon the first ``segmentation`` ring, its rank
``attributes.rank`` (CVAT's COCO export) or ``rank``, or its position in an order file
``{"<file_name>": [annotation ids, first pick first]}``. Fruit ids are ``attributes.id`` when
set, else the annotation ids.

LabelMe JSON (one file per image): each ``rectangle`` or ``polygon`` shape is a fruit; its
rank is ``group_id``; its id is ``description`` when set, else its index.

CVAT for images 1.1 XML: each ``<box>`` or ``<polygon>`` is a fruit with
``<attribute name="rank">`` and optionally ``<attribute name="id">``. It is parsed with
``defusedxml``: entity declarations (a "billion laughs" file) and external references are
refused.

YOLO (the default export of Ultralytics and Roboflow): a folder with ``data.yaml`` (``names``:
a list, or a map from class number to name) and images in folders named ``images``, each with
its label file where ``images`` is replaced by ``labels`` and the suffix by ``.txt``
(``images/train/a.jpg`` -> ``labels/train/a.txt``; Roboflow's ``train/images`` works alike).
Each line ``class cx cy w h`` (normalized to the image's size) is a fruit, or ``class x1 y1 x2
y2 ...`` (a segment), whose box is its polygon's. YOLO labels carry neither ids nor order: a
fruit's id is its line number (0-based, blank lines not counted) and its rank comes from an
order file ``{"<image>": [line numbers, first pick first]}``, the image named by its path in the
folder (``images/train/a.jpg``) or its file name; without one given, ``order.json`` beside
``data.yaml`` (what an export writes) is read when there. Images without fruit are left out.

Pascal VOC XML (one file per image, as VOC's ``Annotations`` folder holds them): each
``<object>`` is a fruit, its class ``<name>``, its box ``<bndbox>`` xmin ymin xmax ymax in
VOC's 1-based pixels with xmax and ymax the last pixels inside (turned into pixel edges from 0:
see ``_voc_box``); ``difficult``, ``truncated``, ``occluded`` and ``pose`` are ignored. Its
rank is the ``rank`` attribute as CVAT's VOC export writes attributes
(``<attributes><attribute><name>rank</name><value>1</value></attribute></attributes>``) or a
``<rank>`` child, or its position in an order file ``{"<filename>": [object numbers, first pick
first]}``; its id the ``id`` attribute (or ``<id>``) when set, else its object number, counted
from 0 over every ``<object>`` of the file whatever its class. The image is ``<filename>``
beside the XML file or in the images folder given. Parsed with ``defusedxml``, as CVAT's.

Boxes are in the pixels of the image as displayed, its EXIF orientation applied (what the
service, training and evaluation decode; LabelMe, and CVAT since 2022, show images that
way). ``dataset check`` flags a size that matches the image only turned.
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET  # writing only; reading goes through defusedxml
from dataclasses import dataclass, field
from pathlib import Path


class FormatError(ValueError):
    """An annotation file that cannot be read safely or at all."""


@dataclass
class Fruit:
    id: str | None
    box: list[float] | None  # x1 y1 x2 y2
    rank: int | None
    polygon: list[list[float]] | None = None
    where: str = ""  # file and field, for error messages

    def xyxy(self) -> list[float]:
        """The box, for a writer: a fruit without one cannot be written."""
        if self.box is None:
            raise FormatError(f"{self.where}: fruit {self.id} has no box")
        return self.box


@dataclass
class Annotated:
    name: str  # image file name
    image: Path  # where the image is
    width: int | None
    height: int | None
    fruits: list[Fruit] = field(default_factory=list)
    where: str = ""

    def size(self) -> tuple[int, int]:
        """(width, height), for a writer that scales boxes by them."""
        if self.width is None or self.height is None:
            raise FormatError(f"{self.where}: {self.name} has no image size")
        return self.width, self.height


def _poly_box(points: list[list[float]]) -> list[float]:
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    return [min(xs), min(ys), max(xs), max(ys)]


def _int_or_none(v):
    try:
        return int(v)
    except (TypeError, ValueError):
        return None


# ------------------------------------------------------------------------------------ COCO


def read_coco(
    src: Path,
    images_dir: Path | None = None,
    category: str | None = None,
    order_file: Path | None = None,
) -> list[Annotated]:
    doc = json.loads(src.read_text())
    images_dir = images_dir or src.parent
    cats = {c["id"]: c["name"] for c in doc.get("categories", [])}
    wanted = {cid for cid, name in cats.items() if category is None or name == category}
    orders = json.loads(order_file.read_text()) if order_file else {}
    out = {}
    for img in doc.get("images", []):
        out[img["id"]] = Annotated(
            img["file_name"],
            images_dir / img["file_name"],
            img.get("width"),
            img.get("height"),
            where=f"{src.name}: image {img['id']}",
        )
    for ann in doc.get("annotations", []):
        if ann.get("category_id") not in wanted or ann.get("image_id") not in out:
            continue
        target = out[ann["image_id"]]
        seg = ann.get("segmentation")
        poly = None
        if isinstance(seg, list) and seg and isinstance(seg[0], list) and len(seg[0]) >= 6:
            ring = seg[0]
            poly = [[float(ring[i]), float(ring[i + 1])] for i in range(0, len(ring) - 1, 2)]
        bbox = ann.get("bbox")
        box: list[float] | None
        if bbox and len(bbox) == 4:
            box = [bbox[0], bbox[1], bbox[0] + bbox[2], bbox[1] + bbox[3]]
        else:
            box = _poly_box(poly) if poly else None
        rank = _int_or_none((ann.get("attributes") or {}).get("rank", ann.get("rank")))
        order = orders.get(target.name)
        if order is not None and ann.get("id") in order:
            rank = order.index(ann["id"]) + 1
        fid = (ann.get("attributes") or {}).get("id", ann.get("id"))
        fid = None if fid is None else str(fid)
        target.fruits.append(
            Fruit(fid, box, rank, poly, where=f"{src.name}: annotation {ann.get('id')}")
        )
    return list(out.values())


def write_coco(items: list[Annotated], out: Path, category: str = "ripe_tomato") -> None:
    images: list[dict] = []
    anns: list[dict] = []
    for k, item in enumerate(items, 1):
        images.append({"id": k, "file_name": item.name, "width": item.width, "height": item.height})
        for f in item.fruits:
            x1, y1, x2, y2 = f.xyxy()
            ann = {
                "id": int(f.id) if f.id and f.id.isdigit() else len(anns) + 1,
                "image_id": k,
                "category_id": 1,
                "bbox": [x1, y1, x2 - x1, y2 - y1],
                "area": (x2 - x1) * (y2 - y1),
                "iscrowd": 0,
                "attributes": {"rank": f.rank, "id": f.id},
            }
            if f.polygon:
                ann["segmentation"] = [[v for p in f.polygon for v in p]]
            anns.append(ann)
    out.write_text(
        json.dumps(
            {"images": images, "annotations": anns, "categories": [{"id": 1, "name": category}]},
            indent=1,
        )
    )


# --------------------------------------------------------------------------------- LabelMe


def read_labelme(src: Path) -> list[Annotated]:
    files = sorted(src.glob("*.json")) if src.is_dir() else [src]
    out = []
    for path in files:
        doc = json.loads(path.read_text())
        item = Annotated(
            Path(doc.get("imagePath", "")).name,
            path.parent / doc.get("imagePath", ""),
            doc.get("imageWidth"),
            doc.get("imageHeight"),
            where=path.name,
        )
        for k, shape in enumerate(doc.get("shapes", [])):
            pts = [[float(x), float(y)] for x, y in shape.get("points", [])]
            kind = shape.get("shape_type", "polygon")
            if kind not in ("rectangle", "polygon") or len(pts) < 2:
                continue
            fid = shape.get("description") or str(k)
            item.fruits.append(
                Fruit(
                    fid,
                    _poly_box(pts),
                    _int_or_none(shape.get("group_id")),
                    pts if kind == "polygon" else None,
                    where=f"{path.name}: shapes[{k}]",
                )
            )
        out.append(item)
    return out


def write_labelme(items: list[Annotated], out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    for item in items:
        shapes: list[dict] = []
        for f in item.fruits:
            x1, y1, x2, y2 = f.xyxy()
            pts, kind = (f.polygon, "polygon") if f.polygon else ([[x1, y1], [x2, y2]], "rectangle")
            shapes.append(
                {
                    "label": "ripe_tomato",
                    "points": pts,
                    "group_id": f.rank,
                    "description": f.id,
                    "shape_type": kind,
                    "flags": {},
                }
            )
        doc: dict[str, object] = {
            "version": "5.4.1",
            "flags": {},
            "shapes": shapes,
            "imagePath": item.name,
            "imageData": None,
            "imageWidth": item.width,
            "imageHeight": item.height,
        }
        (out / (Path(item.name).stem + ".json")).write_text(json.dumps(doc, indent=1))


# ------------------------------------------------------------------------------------ CVAT


def _parse_xml(src: Path) -> ET.Element:
    from defusedxml import DefusedXmlException
    from defusedxml.ElementTree import parse

    try:
        return parse(src).getroot()
    except DefusedXmlException as exc:
        raise FormatError(f"{src.name}: refused, XML entities or external references") from exc
    except ET.ParseError as exc:
        raise FormatError(f"{src.name}: not well-formed XML ({exc})") from exc


def _xml_attr(el: ET.Element, name: str, where: str) -> str:
    value = el.get(name)
    if value is None:
        raise FormatError(f"{where}: <{el.tag}> has no {name!r}")
    return value


def read_cvat(src: Path, images_dir: Path | None = None) -> list[Annotated]:
    root = _parse_xml(src)
    images_dir = images_dir or src.parent
    out = []
    for img in root.iter("image"):
        name = _xml_attr(img, "name", f"{src.name}: image {img.get('id')}")
        item = Annotated(
            name,
            images_dir / name,
            _int_or_none(img.get("width")),
            _int_or_none(img.get("height")),
            where=f"{src.name}: image {img.get('id')}",
        )
        for k, el in enumerate(e for e in img if e.tag in ("box", "polygon")):
            attrs = {a.get("name"): (a.text or "").strip() for a in el.iter("attribute")}
            if el.tag == "box":
                box = [float(_xml_attr(el, c, item.where)) for c in ("xtl", "ytl", "xbr", "ybr")]
                poly = None
            else:
                poly = [
                    [float(v) for v in p.split(",")] for p in el.get("points", "").split(";") if p
                ]
                box = _poly_box(poly)
            item.fruits.append(
                Fruit(
                    attrs.get("id") or str(k),
                    box,
                    _int_or_none(attrs.get("rank")),
                    poly,
                    where=f"{src.name}: image {img.get('id')} {el.tag} {k}",
                )
            )
        out.append(item)
    return out


def write_cvat(items: list[Annotated], out: Path) -> None:
    root = ET.Element("annotations")
    ET.SubElement(root, "version").text = "1.1"
    for k, item in enumerate(items):
        img = ET.SubElement(
            root, "image", id=str(k), name=item.name, width=str(item.width), height=str(item.height)
        )
        for f in item.fruits:
            if f.polygon:
                el = ET.SubElement(
                    img,
                    "polygon",
                    label="ripe_tomato",
                    points=";".join(f"{x},{y}" for x, y in f.polygon),
                )
            else:
                x1, y1, x2, y2 = f.xyxy()
                el = ET.SubElement(
                    img,
                    "box",
                    label="ripe_tomato",
                    xtl=str(x1),
                    ytl=str(y1),
                    xbr=str(x2),
                    ybr=str(y2),
                )
            ET.SubElement(el, "attribute", name="rank").text = str(f.rank)
            ET.SubElement(el, "attribute", name="id").text = str(f.id)
    ET.ElementTree(root).write(out, encoding="utf-8", xml_declaration=True)


# ------------------------------------------------------------------------------------ YOLO

IMAGE_SUFFIXES = {".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".webp"}


YOLO_ORDER = "order.json"  # the order file an export writes, and an import reads unasked


def _yolo_names(src: Path) -> tuple[Path, dict[int, str]]:
    """The dataset folder and the class names of ``data.yaml`` (``src`` is it or its folder)."""
    import yaml

    doc_path = src if src.is_file() else src / "data.yaml"
    if not doc_path.is_file():
        return src, {}
    try:
        doc = yaml.safe_load(doc_path.read_text()) or {}
    except yaml.YAMLError as exc:
        raise FormatError(f"{doc_path.name}: not valid YAML ({exc.__class__.__name__})") from exc
    names = doc.get("names") or {}
    if isinstance(names, list):
        names = dict(enumerate(names))
    root = doc_path.parent / doc["path"] if doc.get("path") else doc_path.parent
    return root, {int(k): str(v) for k, v in names.items()}


def _yolo_box(values: list[float], width: int, height: int) -> tuple[list, list | None]:
    """(box, polygon) in pixels of one label line's numbers after the class."""
    if len(values) == 4:
        cx, cy, w, h = values
        box = [(cx - w / 2) * width, (cy - h / 2) * height]
        return [*box, box[0] + w * width, box[1] + h * height], None
    poly = [[values[i] * width, values[i + 1] * height] for i in range(0, len(values) - 1, 2)]
    return _poly_box(poly), poly


def _order_beside(src: Path) -> Path | None:
    """``order.json`` beside ``data.yaml``, where ``write_yolo`` puts it: an export imports
    back with its order without naming the file again."""
    path = (src.parent if src.is_file() else src) / YOLO_ORDER
    return path if path.is_file() else None


def read_yolo(
    src: Path, category: str | None = None, order_file: Path | None = None
) -> list[Annotated]:
    import cv2

    root, names = _yolo_names(src)
    if category is not None and category not in names.values():
        raise FormatError(f"data.yaml: no class {category!r} among {sorted(names.values())}")
    order_file = order_file or _order_beside(src)
    orders = json.loads(order_file.read_text()) if order_file else {}
    out = []
    for image in sorted(p for p in root.rglob("*") if p.suffix.lower() in IMAGE_SUFFIXES):
        rel = image.relative_to(root)
        folders = [i for i, part in enumerate(rel.parts[:-1]) if part == "images"]
        if not folders:
            continue
        k = folders[-1]
        label = root.joinpath(*rel.parts[:k], "labels", *rel.parts[k + 1 :]).with_suffix(".txt")
        lines = label.read_text().split("\n") if label.is_file() else []
        rows = [line.split() for line in lines if line.strip()]
        if not rows:
            continue
        shown = cv2.imread(str(image), cv2.IMREAD_COLOR)  # EXIF orientation applied
        height, width = shown.shape[:2] if shown is not None else (None, None)
        order = orders.get(rel.as_posix(), orders.get(image.name, []))
        item = Annotated(rel.as_posix(), image, width, height, where=str(rel))
        for n, row in enumerate(rows):
            where = f"{label.relative_to(root)}: line {n + 1}"
            try:
                cls, values = int(row[0]), [float(v) for v in row[1:]]
            except ValueError as exc:
                raise FormatError(f"{where}: expected 'class cx cy w h'") from exc
            if len(values) != 4 and (len(values) < 6 or len(values) % 2):
                raise FormatError(f"{where}: expected 'class cx cy w h' or a polygon")
            if category is not None and names.get(cls) != category:
                continue
            box, poly = _yolo_box(values, width, height) if width and height else (None, None)
            rank = order.index(n) + 1 if n in order else None
            item.fruits.append(Fruit(str(n), box, rank, poly, where=where))
        out.append(item)
    return out


def write_yolo(items: list[Annotated], out: Path, category: str = "ripe_tomato") -> None:
    """Labels beside ``out/images`` (where the images must be), ``data.yaml`` and the order
    file ``order.json``; a fruit's id becomes its line number."""
    import yaml

    (out / "labels").mkdir(parents=True, exist_ok=True)
    orders = {}
    for item in items:
        lines, ranked = [], []
        for n, f in enumerate(item.fruits):
            x1, y1, x2, y2 = f.xyxy()
            w, h = item.size()
            cx, cy, bw, bh = (x1 + x2) / 2 / w, (y1 + y2) / 2 / h, (x2 - x1) / w, (y2 - y1) / h
            lines.append(f"0 {cx:.8g} {cy:.8g} {bw:.8g} {bh:.8g}")
            if f.rank is not None:
                ranked.append((f.rank, n))
        (out / "labels" / Path(item.name).with_suffix(".txt").name).write_text(
            "\n".join(lines) + "\n"
        )
        orders[f"images/{Path(item.name).name}"] = [n for _, n in sorted(ranked)]
    doc = {"path": ".", "train": "images", "val": "images", "names": {0: category}}
    (out / "data.yaml").write_text(yaml.safe_dump(doc, sort_keys=False))
    (out / YOLO_ORDER).write_text(json.dumps(orders, indent=1))


# ------------------------------------------------------------------------------ Pascal VOC


def _voc_attributes(obj: ET.Element) -> dict[str, str]:
    """An ``<object>``'s attributes: its ``<rank>`` and ``<id>`` children (a file written by
    hand or a script), then ``<attributes>`` as CVAT's VOC export writes them, which win."""
    attrs = {tag: text.strip() for tag in ("rank", "id") if (text := obj.findtext(tag))}
    for a in obj.findall("attributes/attribute"):
        name, value = (a.findtext("name") or "").strip(), (a.findtext("value") or "").strip()
        if name and value:
            attrs[name] = value
    return attrs


def _voc_number(obj: ET.Element, tag: str, where: str) -> float:
    text = obj.findtext(f"bndbox/{tag}")
    try:
        return float(text or "")
    except ValueError:
        raise FormatError(f"{where}: <bndbox> has no number <{tag}>") from None


def _voc_box(obj: ET.Element, where: str) -> list[float]:
    """x1 y1 x2 y2 in pixel edges from 0 (the project's, COCO's) of VOC's xmin ymin xmax ymax,
    which number pixels from 1 and name the last pixel inside as xmax, ymax: a box from (1, 1)
    to (W, H) is the whole image, [0, 0, W, H]. So xmin and ymin lose 1, but the shift never
    takes them below 0: files written with pixels from 0 put a box at the image's edge at 0,
    which stays there (a value below 0 to begin with stays, and check refuses it)."""
    xmin, ymin, xmax, ymax = (_voc_number(obj, t, where) for t in ("xmin", "ymin", "xmax", "ymax"))
    return [max(xmin - 1, min(xmin, 0)), max(ymin - 1, min(ymin, 0)), xmax, ymax]


def _voc_item(
    path: Path, root: ET.Element, images_dir: Path, category: str | None, orders: dict
) -> Annotated:
    name = (root.findtext("filename") or "").strip()
    if not name:
        raise FormatError(f"{path.name}: <annotation> has no <filename>")
    item = Annotated(
        name,
        images_dir / name,
        _int_or_none(root.findtext("size/width")),
        _int_or_none(root.findtext("size/height")),
        where=path.name,
    )
    order = orders.get(name, [])
    for k, obj in enumerate(root.findall("object")):
        if category is not None and (obj.findtext("name") or "").strip() != category:
            continue
        where = f"{path.name}: object {k}"
        attrs = _voc_attributes(obj)
        rank = order.index(k) + 1 if k in order else _int_or_none(attrs.get("rank"))
        item.fruits.append(
            Fruit(attrs.get("id") or str(k), _voc_box(obj, where), rank, where=where)
        )
    return item


def read_voc(
    src: Path,
    images_dir: Path | None = None,
    category: str | None = None,
    order_file: Path | None = None,
) -> list[Annotated]:
    """``src``: one VOC XML file or a folder of them (not searched below)."""
    files = sorted(src.glob("*.xml")) if src.is_dir() else [src]
    if not files:
        raise FormatError(f"{src}: no .xml file (a VOC folder keeps them in Annotations/)")
    docs = [(path, _parse_xml(path)) for path in files]
    for path, root in docs:
        if root.tag != "annotation":
            raise FormatError(f"{path.name}: not Pascal VOC (<{root.tag}>, not <annotation>)")
    names = {(o.findtext("name") or "").strip() for _, root in docs for o in root.findall("object")}
    if category is not None and category not in names:
        # a misspelt class would import every image without fruit
        raise FormatError(f"{src.name}: no object named {category!r} among {sorted(names)}")
    orders = json.loads(order_file.read_text()) if order_file else {}
    return [_voc_item(p, root, images_dir or p.parent, category, orders) for p, root in docs]


READERS = {
    "coco": read_coco,
    "labelme": read_labelme,
    "cvat": read_cvat,
    "yolo": read_yolo,
    "voc": read_voc,
}
WRITERS = {"coco": write_coco, "labelme": write_labelme, "cvat": write_cvat, "yolo": write_yolo}
