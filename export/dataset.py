"""The project's dataset format, read back for training and evaluation.

A dataset is a folder with ``dataset.json`` (format, format_version, source, generator,
clusters) and one folder per cluster holding its state images and ``annotations.json``:
``{"cluster_id", "states": [{"state", "image", "width", "height", "harvested",
"fruits": [{"id", "box": [x1, y1, x2, y2], "rank"}]}], "scene": {...}}`` (``scene`` only
for synthetic clusters). State images are JPEG (the generator's, and imported photos) or PNG
(``states``, lossless on top of the photo). See docs/training.md, section "Dataset format".
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from export.synth import FORMAT_NAME, FORMAT_VERSION

EXPORT_FORMATS = ["coco", "labelme", "cvat", "yolo"]
FORMATS = [*EXPORT_FORMATS, "voc"]  # Pascal VOC is read, not written
UNRANKED_HINT = (
    "every fruit needs its rank in the picking order: a rank attribute (COCO, CVAT, VOC),"
    " group_id (LabelMe) or --order FILE (COCO, YOLO, VOC); see docs/annotating.md"
)


class DatasetError(ValueError):
    """A dataset folder that does not follow the format."""


@dataclass(frozen=True)
class State:
    cluster_id: str
    index: int  # state number within the cluster, 0 = before any harvest
    image: Path
    ids: tuple[str, ...]
    boxes: np.ndarray  # [N, 4] float32, x1 y1 x2 y2 in the image's pixels
    ranks: np.ndarray  # [N] int64, 1 = pick first
    # [N] bool, whether each fruit is blocked by the picking rule: exact for synthetic data
    # (written by the generator), None where a dataset does not say (imported annotations).
    blocked: np.ndarray | None = None
    # [4] in an inpainted copy (``inpainted_copy``), the box of the fruit painted out last
    # before this state, in the image's pixels: what a harvest without a new image adds a
    # prior for (``service.core.harvest.uncovered_prior``); None for a first or an exact state.
    picked: np.ndarray | None = None


def read_manifest(root: Path) -> dict:
    path = Path(root) / "dataset.json"
    if not path.is_file():
        raise DatasetError(f"{path}: missing")
    doc = json.loads(path.read_text())
    if doc.get("format") != FORMAT_NAME or doc.get("format_version") != FORMAT_VERSION:
        raise DatasetError(f"{path}: not a {FORMAT_NAME} v{FORMAT_VERSION} dataset")
    return doc


def load_states(root: str | Path) -> list[State]:
    """Every state of every cluster listed in ``dataset.json``, in order."""
    root = Path(root)
    states = []
    manifest = read_manifest(root)
    inpainted = str(manifest.get("source", "")).startswith("inpainted from")
    for cid in manifest["clusters"]:
        ann = json.loads((root / cid / "annotations.json").read_text())
        for k, st in enumerate(ann["states"]):
            fruits = st["fruits"]
            picked = _painted_before(ann["states"], k) if inpainted else None
            states.append(
                State(
                    cluster_id=cid,
                    index=int(st["state"]),
                    image=root / cid / st["image"],
                    ids=tuple(f["id"] for f in fruits),
                    boxes=np.array([f["box"] for f in fruits], np.float32).reshape(-1, 4),
                    ranks=np.array([f["rank"] for f in fruits], np.int64),
                    blocked=_blocked_flags(fruits),
                    picked=picked,
                )
            )
    return states


def _painted_before(states: list[dict], k: int) -> np.ndarray | None:
    """The box of the fruit harvested just before state ``k`` (in state ``k - 1``)."""
    if k == 0:
        return None
    before = states[k - 1]
    found = [f["box"] for f in before["fruits"] if f["id"] == before.get("harvested")]
    return np.array(found[0], np.float64) if found else None


def _blocked_flags(fruits: list[dict]) -> np.ndarray | None:
    """Every fruit's ``blocked`` flag, or None unless all of them have one."""
    flags = [f.get("blocked") for f in fruits]
    if not flags or not all(isinstance(b, bool) for b in flags):
        return None
    return np.array(flags, bool)


# ------------------------------------------------------------------------------- checking


def _check_fruits(fruits, where: str, width, height) -> list[str]:
    problems, ids = [], set()
    ranks = []
    for k, f in enumerate(fruits):
        here = f"{where}: fruits[{k}]"
        fid = f.get("id")
        if not isinstance(fid, str) or not fid:
            problems.append(f"{here}.id: missing")
        elif fid in ids:
            problems.append(f"{here}.id: duplicate id {fid!r}")
        else:
            ids.add(fid)
        box = f.get("box")
        ok = (
            isinstance(box, list)
            and len(box) == 4
            and all(isinstance(v, int | float) and np.isfinite(v) for v in box)
        )
        if not ok:
            problems.append(f"{here}.box: expected 4 finite numbers")
        elif box[2] <= box[0] or box[3] <= box[1]:
            problems.append(f"{here}.box: zero or negative size")
        elif (
            width
            and height
            and (box[0] < -0.5 or box[1] < -0.5 or box[2] > width + 0.5 or box[3] > height + 0.5)
        ):
            problems.append(f"{here}.box: outside the image ({width}x{height})")
        rank = f.get("rank")
        if not isinstance(rank, int) or isinstance(rank, bool):
            problems.append(f"{here}.rank: missing")
        else:
            ranks.append(rank)
    dup = sorted({r for r in ranks if ranks.count(r) > 1})
    if dup:
        problems.append(f"{where}: rank: duplicate ranks {dup}")
    if ranks and not dup and sorted(ranks) != list(range(1, len(ranks) + 1)):
        problems.append(f"{where}: rank: gaps, ranks are {sorted(ranks)} not 1..{len(ranks)}")
    return problems


def _size_problems(st: dict, width, height, where: str) -> list[str]:
    """The annotated size against the image's, as displayed (its EXIF orientation applied)."""
    size = (st.get("width"), st.get("height"))
    if width is None or None in size or size == (width, height):
        return []
    turned = size == (height, width)
    why = ": its EXIF orientation turns it, boxes must be in the turned frame" if turned else ""
    return [f"{where}: size {size[0]}x{size[1]} differs from the image's {width}x{height}{why}"]


def check(root: str | Path) -> list[str]:
    """Every problem of a dataset folder, as 'file: field: message' lines. Images are
    decoded as the service decodes them: whole files only, EXIF orientation applied."""
    from service.core.errors import ServiceError
    from service.runtime.decode import decode_image

    root = Path(root)
    try:
        manifest = read_manifest(root)
    except (DatasetError, ValueError) as exc:
        return [str(exc)]
    problems = []
    for cid in manifest.get("clusters", []):
        ann_path = root / cid / "annotations.json"
        try:
            ann = json.loads(ann_path.read_text())
        except (OSError, ValueError) as exc:
            problems.append(f"{ann_path}: unreadable ({exc.__class__.__name__})")
            continue
        for s, st in enumerate(ann.get("states", [])):
            where = f"{ann_path}: states[{s}]"
            image = root / cid / str(st.get("image"))
            if not image.is_file():
                problems.append(f"{where}.image: missing file {image.name}")
                w = h = None
            else:
                try:
                    h, w = decode_image(image.read_bytes(), 1 << 40, 1 << 40).shape[:2]
                except ServiceError as exc:
                    problems.append(f"{where}.image: unreadable file {image.name} ({exc.detail})")
                    w = h = None
                problems += _size_problems(st, w, h, where)
            problems += _check_fruits(st.get("fruits", []), where, w, h)
    return problems


# ------------------------------------------------------------------- import / export / states


def _write_dataset(items, out: Path, source: str, origin: dict) -> list[str]:
    import shutil

    out.mkdir(parents=True, exist_ok=True)
    ids = []
    for k, item in enumerate(items):
        cid = f"c{k:05d}"
        folder = out / cid
        folder.mkdir(exist_ok=True)
        name = f"state_00{Path(item.name).suffix.lower() or '.jpg'}"
        if item.image.is_file():
            shutil.copy(item.image, folder / name)
        fruits = []
        for f in item.fruits:
            d = {
                "id": f.id,
                "box": [round(float(v), 2) for v in f.box] if f.box else f.box,
                "rank": f.rank,
            }
            if f.polygon:
                d["polygon"] = [[round(float(x), 2), round(float(y), 2)] for x, y in f.polygon]
            fruits.append(d)
        first = next((f["id"] for f in fruits if f["rank"] == 1), None)
        state = {
            "state": 0,
            "image": name,
            "width": item.width,
            "height": item.height,
            "harvested": first,
            "fruits": fruits,
            "source": item.where,
        }
        (folder / "annotations.json").write_text(
            json.dumps({"cluster_id": cid, "source_image": item.name, "states": [state]}, indent=1)
        )
        ids.append(cid)
    doc = {
        "format": FORMAT_NAME,
        "format_version": FORMAT_VERSION,
        "source": source,
        "generator": origin,
        "clusters": ids,
    }
    (out / "dataset.json").write_text(json.dumps(doc, indent=1))
    return ids


def _replaceable(out: Path) -> None:
    """Refuses an ``out`` that import must not replace: anything but an earlier import."""
    if not out.exists() or (out.is_dir() and not any(out.iterdir())):
        return
    try:
        source = read_manifest(out).get("source", "")
    except (DatasetError, ValueError):
        raise DatasetError(f"{out}: exists and is not a dataset; not replaced") from None
    if not str(source).startswith("import:"):
        raise DatasetError(f"{out}: holds a {source!r} dataset, not an import; not replaced")


def import_annotations(
    fmt: str,
    src: Path,
    out: Path,
    images: Path | None = None,
    category: str | None = None,
    order: Path | None = None,
) -> list[str]:
    """Writes the project's format from COCO, LabelMe, CVAT, YOLO or Pascal VOC; returns check()'s
    problems. Only a dataset without problems is written: it replaces an earlier import at
    ``out`` whole (no state image of it is left); with problems ``out`` is left as it was."""
    import shutil

    from export.data.formats import read_coco, read_cvat, read_labelme, read_voc, read_yolo

    if fmt == "coco":
        items = read_coco(src, images, category, order)
    elif fmt == "cvat":
        items = read_cvat(src, images)
    elif fmt == "yolo":
        items = read_yolo(src, category, order)
    elif fmt == "labelme":
        items = read_labelme(src)
    elif fmt == "voc":
        items = read_voc(src, images, category, order)
    else:
        raise KeyError(fmt)
    out = Path(out)
    _replaceable(out)
    staging = out.with_name(f".{out.name}.importing")
    shutil.rmtree(staging, ignore_errors=True)
    origin = {"name": f"export.dataset import --from {fmt}", "source": str(src)}
    try:
        _write_dataset(items, staging, f"import:{fmt}", origin)
        problems = [p.replace(str(staging), str(out)) for p in check(staging)]
        if not problems:
            shutil.rmtree(out, ignore_errors=True)
            staging.rename(out)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return problems


def export_annotations(root: Path, fmt: str, out: Path) -> None:
    """The first state of every cluster in an annotation format, images copied beside it."""
    import shutil

    from export.data.formats import WRITERS, Annotated, Fruit

    items = []
    img_dir = {"labelme": out, "yolo": out / "images"}.get(fmt, out.parent)
    img_dir.mkdir(parents=True, exist_ok=True)
    for cid in read_manifest(root)["clusters"]:
        ann = json.loads((root / cid / "annotations.json").read_text())
        st = ann["states"][0]
        name = f"{cid}{Path(st['image']).suffix}"
        shutil.copy(root / cid / st["image"], img_dir / name)
        fruits = [Fruit(f["id"], f["box"], f["rank"], f.get("polygon")) for f in st["fruits"]]
        items.append(Annotated(name, img_dir / name, st.get("width"), st.get("height"), fruits))
    WRITERS[fmt](items, out)


def build_states(root: str | Path, max_hole_px: int | None = None) -> dict:
    """Post-harvest states by inpainting, for clusters annotated with one full order.

    State k+1 is state k with its rank-1 fruit painted out (``service.runtime.inpaint``, the
    service's own removal: the fruit's polygon where given, else the ellipse in its box,
    dilated). The remaining fruit keep their annotated order, unless ``ranks_override.json``
    in the cluster folder gives ``{"<state>": {"<fruit id>": rank, ...}}`` for that state. A
    fruit's ``blocked`` flag is kept only where ``blocked_override.json`` gives it for that
    state (``{"<state>": {"<fruit id>": bool}}``): a harvest can free the fruit behind.

    ``max_hole_px``: None paints at full resolution (a training image is made once); the
    service's ``service.runtime.inpaint.MAX_HOLE_PX`` (24) paints as a harvest without a new image
    does (on the full image, where the service paints its scaled-down working image). It is
    recorded as ``inpaint_max_hole_px`` in ``dataset.json`` once a cluster is built."""
    import cv2

    from export.data.images import read_bgr
    from service.runtime.inpaint import remove_fruit

    root = Path(root)
    built = skipped = 0
    for cid in read_manifest(root)["clusters"]:
        path = root / cid / "annotations.json"
        ann = json.loads(path.read_text())
        first = ann["states"][0]
        ranks = [f.get("rank") for f in first["fruits"]]
        full = all(isinstance(r, int) for r in ranks) and sorted(ranks) == list(
            range(1, len(ranks) + 1)
        )
        if not ranks or not full:  # no fruit, or not one full order: nothing to harvest
            skipped += 1
            continue
        for stale in (root / cid).glob("state_*"):
            if stale.name != first["image"]:  # an earlier run's states
                stale.unlink()
        overrides_path = root / cid / "ranks_override.json"
        overrides = json.loads(overrides_path.read_text()) if overrides_path.is_file() else {}
        blocked_path = root / cid / "blocked_override.json"
        blocked = json.loads(blocked_path.read_text()) if blocked_path.is_file() else {}
        image = read_bgr(root / cid / first["image"])
        fruits = sorted(first["fruits"], key=lambda f: f["rank"])
        states = [first]
        for k in range(1, len(fruits)):
            picked = fruits[0]
            image = remove_fruit(
                image, picked["box"], picked.get("polygon"), max_hole_px=max_hole_px
            )
            fruits = fruits[1:]
            override = overrides.get(str(k), {})
            if override:
                fruits = sorted(fruits, key=lambda f: override.get(f["id"], 1 << 30))
            name = f"state_{k:02d}.png"
            cv2.imwrite(str(root / cid / name), image)
            states[-1]["harvested"] = picked["id"]
            states.append(
                {
                    "state": k,
                    "image": name,
                    "width": first.get("width"),
                    "height": first.get("height"),
                    "harvested": None,
                    "fruits": [
                        _harvested_fruit(f, r + 1, blocked.get(str(k), {}))
                        for r, f in enumerate(fruits)
                    ],
                }
            )
        states[-1]["harvested"] = fruits[0]["id"]
        ann["states"] = states
        path.write_text(json.dumps(ann, indent=1))
        built += 1
    if built:  # the states' holes, as an inpainted copy records them
        doc = json.loads((root / "dataset.json").read_text())
        doc["inpaint_max_hole_px"] = max_hole_px
        (root / "dataset.json").write_text(json.dumps(doc, indent=1))
    return {"clusters_built": built, "clusters_skipped": skipped}


def _harvested_fruit(f: dict, rank: int, blocked: dict) -> dict:
    out = {k: v for k, v in f.items() if k != "blocked"}
    out["rank"] = rank
    if f["id"] in blocked:
        out["blocked"] = bool(blocked[f["id"]])
    return out


def inpainted_copy(src: Path, dst: Path, max_hole_px: int | None = None) -> Path:
    """``src`` rebuilt from its first states by inpainting, with the exact ranks kept as
    annotator overrides (so only the images differ from the exact renders); ``max_hole_px``
    as ``build_states`` takes and records it."""
    import shutil

    made = dst / "dataset.json"
    if made.is_file():
        old = json.loads(made.read_text())
        same_source = old.get("source") == f"inpainted from {src.name}"
        if same_source and old.get("inpaint_max_hole_px") == max_hole_px:
            return dst  # made before, with the same holes
        if not str(old.get("source", "")).startswith("inpainted from"):
            raise ValueError(
                f"{dst} holds a dataset that is no inpainted copy: choose another --out"
            )
        # an inpainted copy with other holes: made again
    if dst.exists():
        shutil.rmtree(dst)
    doc = json.loads((src / "dataset.json").read_text())
    dst.mkdir(parents=True)
    for cid in doc["clusters"]:
        ann = json.loads((src / cid / "annotations.json").read_text())
        (dst / cid).mkdir()
        shutil.copy(src / cid / ann["states"][0]["image"], dst / cid)
        overrides = {
            str(st["state"]): {f["id"]: f["rank"] for f in st["fruits"]} for st in ann["states"][1:]
        }
        (dst / cid / "ranks_override.json").write_text(json.dumps(overrides))
        flags = {
            str(st["state"]): {f["id"]: f["blocked"] for f in st["fruits"] if "blocked" in f}
            for st in ann["states"][1:]
        }
        if any(flags.values()):
            (dst / cid / "blocked_override.json").write_text(json.dumps(flags))
        ann["states"] = ann["states"][:1]
        ann.pop("scene", None)
        (dst / cid / "annotations.json").write_text(json.dumps(ann))
    doc["source"] = f"inpainted from {src.name}"
    (dst / "dataset.json").write_text(json.dumps(doc, indent=1))
    build_states(dst, max_hole_px)  # records the holes in dataset.json
    return dst


def _positive(text: str) -> int:
    import argparse

    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return int(text)


def main(argv: list[str] | None = None) -> int:
    import argparse

    ap = argparse.ArgumentParser(description="Import, check and extend datasets.")
    sub = ap.add_subparsers(dest="cmd", required=True)
    im = sub.add_parser(
        "import",
        help="COCO, LabelMe, CVAT, YOLO or Pascal VOC -> the project's format (written only "
        "without problems)",
    )
    im.add_argument(
        "src", type=Path, help="annotation file; LabelMe or YOLO: the folder; VOC: either"
    )
    im.add_argument("--from", dest="fmt", choices=FORMATS, required=True)
    im.add_argument("--out", type=Path, required=True, help="replaces an earlier import there")
    im.add_argument("--images", type=Path, default=None, help="image folder (COCO, CVAT, VOC)")
    im.add_argument("--category", default=None, help="class of ripe fruit (COCO, YOLO, VOC)")
    im.add_argument(
        "--order",
        type=Path,
        default=None,
        help='order file (COCO: {"<file_name>": [annotation ids]}, YOLO: '
        '{"<image>": [label line numbers]}, VOC: {"<filename>": [object numbers]}, first pick '
        "first; YOLO default: order.json beside data.yaml, if there)",
    )
    ck = sub.add_parser("check", help="list every problem; exit 1 if any")
    ck.add_argument("dir", type=Path)
    from service.runtime.inpaint import MAX_HOLE_PX

    holes = (
        "fill holes wider than this at the scale that makes them this wide, as the service's "
        f"harvest without a new image does ({MAX_HOLE_PX}); default: full resolution"
    )
    st = sub.add_parser("states", help="post-harvest states by inpainting")
    st.add_argument("dir", type=Path)
    st.add_argument("--hole-px", type=_positive, default=None, help=holes)
    ip = sub.add_parser("inpaint", help="a synthetic dataset's harvests made by inpainting")
    ip.add_argument("--from", dest="src", type=Path, required=True)
    ip.add_argument("--out", type=Path, required=True)
    ip.add_argument("--hole-px", type=_positive, default=None, help=holes)
    ex = sub.add_parser("export", help="first states -> an annotation format")
    ex.add_argument("dir", type=Path)
    ex.add_argument("--to", choices=EXPORT_FORMATS, required=True)
    ex.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    if args.cmd == "export":
        export_annotations(args.dir, args.to, args.out)
        return 0
    if args.cmd == "states":
        print(json.dumps(build_states(args.dir, args.hole_px)))
        return 0
    if args.cmd == "inpaint":
        try:
            print(inpainted_copy(args.src, args.out, args.hole_px))
        except ValueError as exc:
            print(f"error: {exc}")
            return 2
        return 0
    if args.cmd == "check":
        problems = check(args.dir)
        for p in problems:
            print(p)
        print(f"{len(problems)} problem(s)")
        return 1 if problems else 0
    from export.data.formats import FormatError

    try:
        problems = import_annotations(
            args.fmt, args.src, args.out, args.images, args.category, args.order
        )
    except (FormatError, DatasetError) as exc:
        print(exc)
        return 1
    for p in problems:
        print(p)
    if any("rank: " in p for p in problems):
        print(UNRANKED_HINT)
    if problems:
        print(f"nothing written to {args.out}")
    print(f"{len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main())
