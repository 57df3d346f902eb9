"""What a model's score of a fruit rests on: its own box or the neighbours around it.

    python -m export.attribution --checkpoint weights/glseqnet.pt --data data/proxy/hard/sliver

For every fruit of every state, the fruit's local crop is occluded twice (set to the
normalization mean, i.e. zero input): once inside the fruit's own box (``target``), once
around it (``context``: the margin, where the neighbours are). The change of the fruit's
score under each tells how much the score rests on each region; ``context_share`` is
|d context| / (|d context| + |d target|), averaged over fruit. A model fooled by the colour of
the fruit in front of a hidden one reads mostly the context. Prints one JSON object, split by
blocked and free fruit (the picking rule's label, from each cluster's scene).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch

from export.data.images import read_bgr
from export.dataset import load_states
from export.proxy import blocked_flags
from export.training.checkpoint import load_checkpoint
from export.training.model import crop_box_mask
from service.runtime.preprocess import global_boxes, prepare


@torch.no_grad()
def occlusion(checkpoint: Path, data: Path) -> dict:
    model, pcfg, _ = load_checkpoint(checkpoint)
    flags = blocked_flags(data)
    rows: dict[str, list[tuple[float, float]]] = {"blocked": [], "free": []}
    for st in load_states(data):
        image = read_bgr(st.image)
        g, loc = (torch.from_numpy(a) for a in prepare(image, st.boxes, pcfg))
        n = loc.shape[1]
        boxes = torch.from_numpy(global_boxes(image.shape, st.boxes)).float()[None]
        mask = torch.ones(1, n)
        base = model(g, loc, mask, boxes)[0]
        inside = crop_box_mask(boxes, pcfg.local_size, pcfg.box_margin)[0]  # [N, 1, L, L]
        blocked = flags.get((st.cluster_id, st.index), {})
        for i in range(n):
            deltas = []
            for region in (inside[i], 1 - inside[i]):
                occluded = loc.clone()
                occluded[0, i] = loc[0, i] * (1 - region)
                deltas.append(abs(float(model(g, occluded, mask, boxes)[0, i] - base[i])))
            target, context = deltas
            kind = "blocked" if blocked.get(st.ids[i]) else "free"
            rows[kind].append((target, context))
    out: dict[str, object] = {"checkpoint": str(checkpoint), "data": str(data)}
    for kind, vals in rows.items():
        if not vals:
            continue
        a = np.array(vals)
        share = a[:, 1] / np.maximum(a.sum(1), 1e-9)
        out[kind] = {
            "fruit": len(a),
            "mean_abs_change_target": round(float(a[:, 0].mean()), 4),
            "mean_abs_change_context": round(float(a[:, 1].mean()), 4),
            "context_share": round(float(share.mean()), 3),
        }
    return out


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--checkpoint", type=Path, required=True)
    ap.add_argument("--data", type=Path, required=True)
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    print(json.dumps(occlusion(args.checkpoint, args.data)))


if __name__ == "__main__":
    main()
