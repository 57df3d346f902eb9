"""Pictures of a dataset and of what a model decided.

    python -m export.visualize sheet --data data/val --out docs/synthetic_examples.png
    python -m export.visualize rankings --model weights/glseqnet.onnx --data data/val \
        --out runs/pictures
    python -m export.visualize styles --data data/proxy --out docs/generator_styles.png
    python -m export.visualize hard --model weights/glseqnet.onnx --data data/proxy/hard \
        --out docs/hard_cases.png
    python -m export.visualize composites --clusters annotations/tomato_plant.json \
        annotations/field_farm1.json --out docs/composites.jpg
    python -m export.visualize blocked-first --model weights/glseqnet.onnx \
        --than runs/base/glseqnet.onnx --data data/proxy --out docs/blocked_first.jpg

``sheet``: each strip is one cluster, left to right its states (a fruit is harvested between
two states); every mature fruit carries its box and its annotated rank (1 = pick first).
``rankings``: as the paper's Figs. 6-7, per state the global image with each fruit's predicted
(P) and ground-truth (G) rank, beside the local crops the model saw; one PNG per state and
``worst.png``, a contact sheet of the states with the most misplaced fruit.
``styles``: one row per generator style (the first states of the proxy's sets of
``export.proxy``), annotated ranks. ``hard``: one row per hard-case family, each state with
the model's predicted (P) and the rule's (G) rank of every fruit; a red box is misplaced.
``composites``: composites of real fruit as ``export.realtune --paste-batch`` trains on them
(``export.data.pastes``), from the photos of the clusters files: each fruit's visible box,
green where free, red where blocked, and the [front, back] pairs.
``blocked-first``: the states of the proxy's sets (``export.proxy``) where the model's first
pick is a blocked fruit though a free one hangs there (with ``--than``: and the other model's
first pick is free), each with the model's ranks; prints per set how many, and of those how
many picked a blocked fruit riper than the rule's first (the skin's ripeness the rule reads).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import cv2
import numpy as np

from export.data.images import decode_bgr, read_bgr
from export.dataset import load_states, read_manifest
from export.evaluate import score_encoded
from export.proxy import build_sets
from export.synth import skin_ripeness
from service.runtime.preprocess import crop_all
from service.runtime.ranker import Ranker

TILE = 150
CAPTION = 20


def _tile(image: np.ndarray, fruits: list[dict], caption: str) -> np.ndarray:
    h, w = image.shape[:2]
    s = TILE / max(h, w)
    img = cv2.resize(
        image, (max(1, round(w * s)), max(1, round(h * s))), interpolation=cv2.INTER_AREA
    )
    canvas = np.full((TILE + CAPTION, TILE, 3), 255, np.uint8)
    oy, ox = (TILE - img.shape[0]) // 2, (TILE - img.shape[1]) // 2
    canvas[oy : oy + img.shape[0], ox : ox + img.shape[1]] = img
    for f in fruits:
        x1, y1, x2, y2 = (round(v * s) for v in f["box"])
        first = f["rank"] == 1
        color = (0, 255, 255) if first else (255, 255, 255)
        cv2.rectangle(canvas, (x1 + ox, y1 + oy), (x2 + ox, y2 + oy), color, 2 if first else 1)
        org = (x1 + ox + 2, y1 + oy + 13)
        cv2.putText(canvas, str(f["rank"]), org, cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 3)
        cv2.putText(canvas, str(f["rank"]), org, cv2.FONT_HERSHEY_SIMPLEX, 0.45, color, 1)
    cv2.putText(canvas, caption, (4, TILE + 15), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (40, 40, 40), 1)
    return canvas


def contact_sheet(
    data: Path, out: Path, clusters: int = 12, states: int = 5, per_row: int = 2
) -> Path:
    ids = read_manifest(data)["clusters"][:clusters]
    strips = []
    for cid in ids:
        ann = json.loads((data / cid / "annotations.json").read_text())
        tiles = []
        for st in ann["states"][:states]:
            image = read_bgr(data / cid / st["image"])
            tiles.append(_tile(image, st["fruits"], f"{cid} state {st['state']}"))
        while len(tiles) < states:
            tiles.append(np.full((TILE + CAPTION, TILE, 3), 255, np.uint8))
        strip = np.hstack([np.pad(t, ((2, 2), (2, 2), (0, 0)), constant_values=255) for t in tiles])
        strips.append(np.pad(strip, ((0, 0), (0, 16), (0, 0)), constant_values=255))
    while len(strips) % per_row:
        strips.append(np.full_like(strips[0], 255))
    rows = [np.hstack(strips[i : i + per_row]) for i in range(0, len(strips), per_row)]
    sheet = np.vstack(rows)
    out.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(out), sheet, [cv2.IMWRITE_PNG_COMPRESSION, 9])
    return out


def ranking_picture(
    image: np.ndarray, boxes: np.ndarray, pred: np.ndarray, true: np.ndarray, locals_: np.ndarray
) -> np.ndarray:
    """Global image with P/G ranks (red P, green G) and the local crops beside it, in P order."""
    h, w = image.shape[:2]
    s = 360 / max(h, w)
    img = cv2.resize(image, (round(w * s), round(h * s)), interpolation=cv2.INTER_AREA)
    for b, p, g in zip(boxes, pred, true, strict=True):
        x1, y1, x2, y2 = (round(v * s) for v in b)
        ok = p == g
        cv2.rectangle(img, (x1, y1), (x2, y2), (255, 255, 255) if ok else (0, 0, 255), 1)
        cv2.putText(img, f"P{p}", (x1 + 2, y1 + 13), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (0, 0, 0), 3)
        cv2.putText(
            img, f"P{p}", (x1 + 2, y1 + 13), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (40, 40, 255), 1
        )
        cv2.putText(img, f"G{g}", (x1 + 2, y1 + 27), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (0, 0, 0), 3)
        cv2.putText(
            img, f"G{g}", (x1 + 2, y1 + 27), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (60, 220, 60), 1
        )
    tile = 64
    crops = np.full((max(img.shape[0], tile), tile * 2 + 6, 3), 255, np.uint8)
    for k, i in enumerate(np.argsort(pred)):
        r, c = divmod(k, 2)
        if (r + 1) * (tile + 14) > crops.shape[0]:
            break
        crop = cv2.resize(locals_[i], (tile - 4, tile - 4))
        y, x = r * (tile + 14), c * (tile + 2)
        crops[y : y + tile - 4, x : x + tile - 4] = crop
        cv2.putText(
            crops,
            f"P{pred[i]} G{true[i]}",
            (x, y + tile + 6),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.35,
            (0, 0, 0),
            1,
        )
    canvas = np.full(
        (max(img.shape[0], crops.shape[0]), img.shape[1] + crops.shape[1] + 8, 3), 255, np.uint8
    )
    canvas[: img.shape[0], : img.shape[1]] = img
    canvas[: crops.shape[0], img.shape[1] + 8 :] = crops
    return canvas


def _state_picture(ranker, st) -> tuple[np.ndarray, np.ndarray]:
    """(predicted ranks, ranking picture) of one state, scored as POST /rank scores it."""
    blob = st.image.read_bytes()
    scores, boxes = score_encoded(ranker, blob, st.ids, st.boxes.astype(np.float64))
    pred = np.empty(len(scores), np.int64)
    pred[np.argsort(-scores, kind="stable")] = np.arange(1, len(scores) + 1)
    image = decode_bgr(blob)
    _, locs = crop_all(image, boxes, ranker.cfg)
    return pred, ranking_picture(image, boxes, pred, st.ranks, locs)


def rankings(model: Path, data: Path, out: Path, worst: int = 12) -> dict:
    ranker = Ranker.from_files(model)
    out.mkdir(parents=True, exist_ok=True)
    scored = []
    for st in load_states(data):
        pred, picture = _state_picture(ranker, st)
        name = f"{st.cluster_id}_state{st.index:02d}.png"
        cv2.imwrite(str(out / name), picture)
        scored.append((int((pred != st.ranks).sum()), name, picture))
    scored.sort(key=lambda t: -t[0])
    bad = [t for t in scored[:worst] if t[0] > 0]
    if bad:
        width = max(p.shape[1] for _, _, p in bad)
        rows = [
            np.pad(p, ((0, 8), (0, width - p.shape[1]), (0, 0)), constant_values=255)
            for _, _, p in bad
        ]
        cv2.imwrite(str(out / "worst.png"), np.vstack(rows))
    return {
        "states": len(scored),
        "misranked_states": sum(t[0] > 0 for t in scored),
        "worst": [n for _, n, _ in bad],
    }


def styles_sheet(data: Path, out: Path, per_style: int = 6) -> Path:
    """Rows: classic, greenhouse, held-out style; the first state of ``per_style`` clusters."""
    rows = []
    for name in ("classic", "greenhouse", "heldout_style"):
        tiles = []
        for cid in read_manifest(data / name)["clusters"][:per_style]:
            st = json.loads((data / name / cid / "annotations.json").read_text())["states"][0]
            image = read_bgr(data / name / cid / st["image"])
            tiles.append(_tile(image, st["fruits"], f"{name} {cid}"))
        rows.append(
            np.hstack([np.pad(t, ((2, 2), (2, 2), (0, 0)), constant_values=255) for t in tiles])
        )
    return _write(out, np.vstack(rows))


def _write(out: Path, image: np.ndarray) -> Path:
    out.parent.mkdir(parents=True, exist_ok=True)
    png = out.suffix.lower() == ".png"
    cv2.imwrite(
        str(out), image, [cv2.IMWRITE_PNG_COMPRESSION, 9] if png else [cv2.IMWRITE_JPEG_QUALITY, 85]
    )
    return out


def hard_sheet(model: Path, data: Path, out: Path, per_family: int = 4) -> Path:
    """One row per hard-case family under ``data``: each state with predicted and true ranks."""
    ranker = Ranker.from_files(model)
    rows = []
    for family in sorted(p.name for p in data.iterdir() if (p / "dataset.json").is_file()):
        tiles = []
        for st in load_states(data / family)[:per_family]:
            _, tile = _state_picture(ranker, st)
            tile = cv2.resize(tile, (tile.shape[1] * 220 // tile.shape[0], 220))
            label = np.full((18, tile.shape[1], 3), 255, np.uint8)
            cv2.putText(label, f"{family} {st.cluster_id}", (4, 13), cv2.FONT_HERSHEY_SIMPLEX,
                        0.4, (40, 40, 40), 1)  # fmt: skip
            tiles.append(
                np.pad(np.vstack([tile, label]), ((3, 3), (3, 3), (0, 0)), constant_values=255)
            )
        width = sum(t.shape[1] for t in tiles)
        rows.append((np.hstack(tiles), width))
    widest = max(w for _, w in rows)
    return _write(
        out,
        np.vstack(
            [np.pad(r, ((0, 0), (0, widest - w), (0, 0)), constant_values=255) for r, w in rows]
        ),
    )


def composites_sheet(clusters: list[Path], out: Path, n: int = 4, seed: int = 11) -> Path:
    """``n`` composites with an occlusion pair each, side by side, 320 px tiles."""
    from export.data.pastes import compose
    from export.data.realdata import load_clusters
    from export.real import read_photos
    from export.realtune import paint_stem, paste_sources

    found = [c for path in clusters for c in load_clusters(path)]
    patches, backgrounds = paste_sources(found, read_photos(found))
    rng = np.random.default_rng(seed)
    tiles: list[np.ndarray] = []
    while len(tiles) < n:
        cluster, image = compose(patches, backgrounds, rng, stem=paint_stem)
        if not cluster.before:
            continue
        scale = 320 / max(image.shape[:2])
        small = cv2.resize(image, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
        tile = np.zeros((320, 320, 3), np.uint8)
        tile[: small.shape[0], : small.shape[1]] = small
        for fid, box in zip(cluster.ids, cluster.boxes * scale, strict=True):
            colour = (80, 255, 80) if fid in cluster.first_in else (60, 60, 255)
            x1, y1, x2, y2 = (int(v) for v in box)
            cv2.rectangle(tile, (x1, y1), (x2, y2), colour, 1)
            cv2.putText(tile, fid, (x1 + 2, y1 + 13), cv2.FONT_HERSHEY_SIMPLEX, 0.45, colour, 1,
                        cv2.LINE_AA)  # fmt: skip
        pairs = " ".join(f"{a}>{b}" for a, b in cluster.before)
        cv2.putText(tile, f"front first: {pairs}", (4, 314), cv2.FONT_HERSHEY_SIMPLEX, 0.42,
                    (255, 255, 255), 1, cv2.LINE_AA)  # fmt: skip
        tiles.append(tile)
    return _write(out, np.hstack(tiles))


def _ripeness(root: Path, cluster: str, cache: dict) -> dict[str, float]:
    """{fruit id: the ripeness its skin shows} of a generated cluster's scene."""
    if cluster not in cache:
        scene = json.loads((root / cluster / "annotations.json").read_text())["scene"]
        cache[cluster] = {f["id"]: skin_ripeness(f) for f in scene["fruits"]}
    return cache[cluster]


def blocked_first(
    model: Path, data: Path, out: Path, than: Path | None = None, most: int = 12
) -> dict:
    """{set: {"states", "blocked_first", "riper"}} and a sheet of up to ``most`` such states
    (see the module's docstring); ``than`` counts only states whose first pick it gets free.
    ``data``: the proxy's folder (its sets made where missing), or one dataset folder."""
    one = (data / "dataset.json").is_file()
    sets = {data.name: data} if one else build_sets(data)
    ranker = Ranker.from_files(model)
    other = Ranker.from_files(than) if than is not None else None
    counts: dict[str, dict[str, int]] = {}
    tiles: list[tuple[np.ndarray, str]] = []
    for name, root in sets.items():
        row = counts[name] = {"states": 0, "blocked_first": 0, "riper": 0}
        cache: dict = {}
        for st in load_states(root):
            if st.blocked is None or st.blocked.all() or not st.blocked.any():
                continue
            row["states"] += 1
            blob = st.image.read_bytes()
            scores, _ = score_encoded(ranker, blob, st.ids, st.boxes.astype(np.float64))
            pick = int(np.argmax(scores))
            if not st.blocked[pick]:
                continue
            if other is not None:
                theirs, _ = score_encoded(other, blob, st.ids, st.boxes.astype(np.float64))
                if st.blocked[int(np.argmax(theirs))]:
                    continue
            row["blocked_first"] += 1
            ripe = _ripeness(root, st.cluster_id, cache)
            first = st.ids[int(np.argmin(st.ranks))]
            riper = ripe[st.ids[pick]] > ripe[first]
            row["riper"] += int(riper)
            if len(tiles) < most:
                _, picture = _state_picture(ranker, st)
                picture = cv2.resize(picture, (picture.shape[1] * 220 // picture.shape[0], 220))
                text = (
                    f"{name} {st.cluster_id}/{st.index}: P1 blocked, ripeness "
                    f"{ripe[st.ids[pick]]:.2f}; G1 {ripe[first]:.2f}"
                )
                tiles.append((picture, text))
    if tiles:  # two columns, the states in order down the first, then the second
        font = cv2.FONT_HERSHEY_SIMPLEX
        width = max(  # room for the widest picture and the longest caption
            max(p.shape[1] for p, _ in tiles),
            max(cv2.getTextSize(s, font, 0.4, 1)[0][0] + 8 for _, s in tiles),
        )
        rows = []
        for picture, text in tiles:
            label = np.full((26, width + 8, 3), 255, np.uint8)
            cv2.putText(label, text, (4, 14), font, 0.4, (40, 40, 40), 1)
            pad = ((0, 0), (0, width + 8 - picture.shape[1]), (0, 0))
            rows.append(np.vstack([np.pad(picture, pad, constant_values=255), label]))
        if len(rows) % 2:
            rows.append(np.full_like(rows[0], 255))
        half = len(rows) // 2
        _write(out, np.hstack([np.vstack(rows[:half]), np.vstack(rows[half:])]))
    return counts


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    sh = sub.add_parser("sheet", help="contact sheet of clusters and their states")
    sh.add_argument("--data", type=Path, required=True)
    sh.add_argument("--out", type=Path, required=True)
    sh.add_argument("--clusters", type=int, default=12)
    sh.add_argument("--states", type=int, default=5)
    rk = sub.add_parser("rankings", help="predicted vs ground-truth ranks, per state")
    rk.add_argument("--model", type=Path, required=True)
    rk.add_argument("--data", type=Path, required=True)
    rk.add_argument("--out", type=Path, required=True)
    st = sub.add_parser("styles", help="the generator's styles side by side")
    st.add_argument("--data", type=Path, default=Path("data/proxy"))
    st.add_argument("--out", type=Path, required=True)
    hd = sub.add_parser("hard", help="the hard-case families with a model's ranks")
    hd.add_argument("--model", type=Path, required=True)
    hd.add_argument("--data", type=Path, default=Path("data/proxy/hard"))
    hd.add_argument("--out", type=Path, required=True)
    cp = sub.add_parser("composites", help="composites of real fruit, as fine-tuning sees them")
    cp.add_argument("--clusters", type=Path, nargs="+", required=True)
    cp.add_argument("--out", type=Path, required=True)
    bf = sub.add_parser("blocked-first", help="proxy states whose first pick is a blocked fruit")
    bf.add_argument("--model", type=Path, required=True)
    bf.add_argument("--than", type=Path, default=None, help="only where this model picks free")
    bf.add_argument("--data", type=Path, default=Path("data/proxy"))
    bf.add_argument("--out", type=Path, required=True)
    bf.add_argument("--most", type=int, default=12, help="states drawn")
    args = ap.parse_args(argv)
    if args.cmd == "blocked-first":
        print(json.dumps(blocked_first(args.model, args.data, args.out, args.than, args.most)))
    elif args.cmd == "composites":
        print(composites_sheet(args.clusters, args.out))
    elif args.cmd == "sheet":
        print(contact_sheet(args.data, args.out, args.clusters, args.states))
    elif args.cmd == "styles":
        print(styles_sheet(args.data, args.out))
    elif args.cmd == "hard":
        print(hard_sheet(args.model, args.data, args.out))
    else:
        print(json.dumps(rankings(args.model, args.data, args.out)))


if __name__ == "__main__":
    main()
