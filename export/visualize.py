"""Pictures of a dataset: a contact sheet of clusters and their harvest states.

    python -m export.visualize sheet --data data/val --out docs/synthetic_examples.png

Each strip is one cluster, left to right its states (a fruit is harvested between two
states); every mature fruit carries its box and its annotated rank (1 = pick first).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import cv2
import numpy as np

from export.dataset import read_manifest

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
            image = cv2.imread(str(data / cid / st["image"]))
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


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    sh = sub.add_parser("sheet", help="contact sheet of clusters and their states")
    sh.add_argument("--data", type=Path, required=True)
    sh.add_argument("--out", type=Path, required=True)
    sh.add_argument("--clusters", type=int, default=12)
    sh.add_argument("--states", type=int, default=5)
    args = ap.parse_args(argv)
    print(contact_sheet(args.data, args.out, args.clusters, args.states))


if __name__ == "__main__":
    main()
