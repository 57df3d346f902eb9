r"""Which of two overlapping fruit is in front, told from a crop of the pair alone.

    python -m export.experiments.frontback --synthetic data/gh-tune data/gh-prior \
        data/classic-prior --clusters annotations/tomato_plant.json annotations/field_farm1.json \
        --out runs/frontback [--real-cv] [--scores runs/weights-cv/scores.json --lam 0.5 1 2]

A study, not a shipped model. Where two boxes overlap, the ranking network must see which
fruit is whole where they meet; this asks whether a small network given only the pair can.
The input is the square crop around the union of both boxes (``preprocess.crop_fruit``, at
``SIZE`` px, normalized as the model's crops are) with the ellipse of each box as two more
channels. The network is antisymmetric (``logit(a, b) = f(a, b) - f(b, a)``), so swapping
the two fruit flips its answer exactly. Synthetic pairs are exact: the generator's scene
knows each fruit's depth, and the nearer of two overlapping fruit is drawn over the other.

It prints how many of the real clusters' occlusion pairs (``before``, front first) it orders
right: trained on synthetic pairs only (every real pair held out), and with ``--real-cv``
fine-tuned per fold of photos on the other folds' pairs (the folds of every real figure).
``--scores`` adds ``lam * sum(2 p - 1)`` over each fruit's overlapping neighbours to a
cross-validated run's scores (``export.realtune`` or ``make cv``'s scores.json) and scores
the result with ``export.real``'s rules. ``<out>/frontback.json`` keeps every pair's answer.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import cv2
import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from export.data.images import read_bgr
from export.data.realdata import load_clusters, photo_folds
from export.evaluate import jitter_boxes
from export.evaluation.baselines import overlaps
from export.real import outcome, rate, read_photos, views
from export.train import seed_everything
from service.runtime.preprocess import PreprocessConfig, crop_fruit, normalize

SIZE = 64  # side of a pair's crop
MARGIN = 0.1  # context around the union of the two boxes, per side
MIN_OVERLAP = 0.05  # a pair counts where its boxes share this much of the smaller box
CFG = PreprocessConfig()  # the model's normalization


def shared(a, b) -> float:
    """The area two boxes share, as a share of the smaller one."""
    area = overlaps(np.array([a, b], np.float64))[0, 1]
    smaller = min((a[2] - a[0]) * (a[3] - a[1]), (b[2] - b[0]) * (b[3] - b[1]))
    return float(area / smaller) if smaller > 0 else 0.0


def _ellipse(box, region, size: int) -> np.ndarray:
    """The ellipse inscribed in ``box``, in the pixels of ``crop_fruit``'s square of ``region``."""
    x1, y1, x2, y2 = region
    side = max(x2 - x1, y2 - y1) * (1 + 2 * MARGIN)
    s, ox, oy = size / side, (x1 + x2 - side) / 2, (y1 + y2 - side) / 2
    mask = np.zeros((size, size), np.float32)
    centre = (
        round(((box[0] + box[2]) / 2 - ox) * s * 4),
        round(((box[1] + box[3]) / 2 - oy) * s * 4),
    )
    axes = (max(1, round((box[2] - box[0]) * s * 2)), max(1, round((box[3] - box[1]) * s * 2)))
    cv2.ellipse(mask, centre, axes, 0, 0, 360, 1.0, -1, cv2.LINE_8, 2)
    return mask


def pair_input(image: np.ndarray, a, b) -> np.ndarray:
    """[5, SIZE, SIZE] float32: the pair's crop (model channels) and the ellipses of a, b."""
    region = (min(a[0], b[0]), min(a[1], b[1]), max(a[2], b[2]), max(a[3], b[3]))
    x = normalize(crop_fruit(image, region, SIZE, MARGIN), CFG)
    return np.concatenate([x, _ellipse(a, region, SIZE)[None], _ellipse(b, region, SIZE)[None]])


def synthetic_pairs(folders: list[Path]) -> tuple[np.ndarray, np.ndarray]:
    """Every overlapping pair of every state of the datasets; label 1 where the first is nearer."""
    xs, ys = [], []
    for folder in folders:
        for cdir in sorted(p for p in folder.iterdir() if (p / "annotations.json").is_file()):
            ann = json.loads((cdir / "annotations.json").read_text())
            depth = {f["id"]: f["depth"] for f in ann["scene"]["fruits"]}
            for st in ann["states"]:
                image: np.ndarray | None = None
                fr = st["fruits"]
                for i in range(len(fr)):
                    for j in range(i + 1, len(fr)):
                        a, b = fr[i]["box"], fr[j]["box"]
                        da, db = depth[fr[i]["id"]], depth[fr[j]["id"]]
                        if da == db or shared(a, b) < MIN_OVERLAP:
                            continue
                        if image is None:
                            image = read_bgr(cdir / st["image"])
                        xs.append(pair_input(image, a, b))
                        ys.append(float(da < db))
    return np.stack(xs), np.array(ys, np.float32)


class PairNet(nn.Module):
    """logit that the fruit of channel 3 is in front of the fruit of channel 4."""

    def __init__(self, width: int = 32):
        super().__init__()

        def block(i: int, o: int, stride: int) -> nn.Module:
            conv = nn.Conv2d(i, o, 3, stride, 1, bias=False)
            return nn.Sequential(conv, nn.BatchNorm2d(o), nn.ReLU(inplace=True))

        w = width
        self.features = nn.Sequential(
            block(5, w, 2), block(w, w, 1), block(w, 2 * w, 2), block(2 * w, 2 * w, 1),
            block(2 * w, 4 * w, 2), block(4 * w, 4 * w, 1), block(4 * w, 4 * w, 2),
        )  # fmt: skip
        self.head = nn.Linear(4 * w, 1)

    def _one(self, x: torch.Tensor) -> torch.Tensor:
        return self.head(self.features(x).mean((2, 3)))[:, 0]

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        swapped = torch.cat([x[:, :3], x[:, 4:5], x[:, 3:4]], 1)
        return self._one(x) - self._one(swapped)


def _augment(x: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    x = x[:, :, ::-1] if rng.random() < 0.5 else x
    gain = rng.uniform(0.8, 1.2, (3, 1, 1)).astype(np.float32)
    shift = rng.uniform(-0.2, 0.2, (3, 1, 1)).astype(np.float32)
    return np.ascontiguousarray(np.concatenate([x[:3] * gain + shift, x[3:]]))


def train(
    x: np.ndarray, y: np.ndarray, epochs: int, lr: float, seed: int, model: PairNet | None = None
) -> PairNet:
    """Binary cross-entropy, AdamW with cosine decay, batches of 64, mirrors and colours."""
    rng = np.random.default_rng(seed)
    model = model or PairNet()
    opt = torch.optim.AdamW(model.parameters(), lr=lr, weight_decay=1e-4)
    steps = epochs * math.ceil(len(x) / 64)
    sched = torch.optim.lr_scheduler.LambdaLR(
        opt, lambda t: 0.5 * (1 + math.cos(math.pi * t / steps))
    )
    for _ in range(epochs):
        model.train()
        perm = rng.permutation(len(x))
        for k in range(0, len(x), 64):
            idx = perm[k : k + 64]
            xb = torch.from_numpy(np.stack([_augment(x[i], rng) for i in idx]))
            loss = F.binary_cross_entropy_with_logits(model(xb), torch.from_numpy(y[idx]))
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            sched.step()
    return model.eval()


@torch.no_grad()
def front_probability(model: PairNet, x: np.ndarray) -> np.ndarray:
    return torch.sigmoid(model.eval()(torch.from_numpy(x))).numpy()


def real_training_pairs(vs, rng: np.random.Generator, copies: int):
    """Each occlusion pair of the views ``copies`` times, boxes jittered, in a random order."""
    xs, ys = [], []
    for v in vs:
        c = v.cluster
        for front, back in c.before:
            i, j = c.index(front), c.index(back)
            for _ in range(copies):
                a, b, y = (i, j, 1.0) if rng.random() < 0.5 else (j, i, 0.0)
                # each box's edges moved by up to 5 % of its side
                ja, jb = jitter_boxes(v.boxes[[a, b]].astype(np.float64), 0.05, rng)
                xs.append(pair_input(v.image, ja, jb))
                ys.append(y)
    return np.stack(xs), np.array(ys, np.float32)


def neighbour_terms(model: PairNet, v) -> np.ndarray:
    """Per fruit, the sum of (2 p - 1) over its overlapping neighbours: + in front of them."""
    n = len(v.boxes)
    terms = np.zeros(n)
    idx = [
        (i, j)
        for i in range(n)
        for j in range(i + 1, n)
        if shared(v.boxes[i], v.boxes[j]) >= MIN_OVERLAP
    ]
    if idx:
        p = front_probability(
            model, np.stack([pair_input(v.image, v.boxes[i], v.boxes[j]) for i, j in idx])
        )
        for (i, j), q in zip(idx, p, strict=True):
            terms[i] += 2 * q - 1
            terms[j] -= 2 * q - 1
    return terms


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--synthetic", type=Path, nargs="+", required=True)
    ap.add_argument("--clusters", type=Path, nargs="+", required=True)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--epochs", type=int, default=6)
    ap.add_argument("--lr", type=float, default=2e-3)
    ap.add_argument("--real-cv", action="store_true", help="fine-tune per fold on real pairs")
    ap.add_argument("--scores", type=Path, help="a cross-validated run's scores.json to combine")
    ap.add_argument("--lam", type=float, nargs="+", default=[0.5, 1.0, 2.0])
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    seed_everything(args.seed)
    args.out.mkdir(parents=True, exist_ok=True)
    x, y = synthetic_pairs(args.synthetic)
    held = len(x) // 10
    base = train(x[held:], y[held:], args.epochs, args.lr, args.seed)
    synth_right = float(((front_probability(base, x[:held]) > 0.5) == (y[:held] > 0.5)).mean())
    print(f"synthetic pairs: {len(x)}; held-out tenth right: {synth_right:.3f}")
    clusters = [c for p in args.clusters for c in load_clusters(p)]
    vs = views(clusters, read_photos(clusters))
    folds = photo_folds(clusters)
    models = {k: base for k in set(folds)}
    if args.real_cv:
        rng = np.random.default_rng(args.seed)
        for k in sorted(models):
            xr, yr = real_training_pairs(
                [v for v, f in zip(vs, folds, strict=True) if f != k], rng, 8
            )
            pick = rng.choice(len(x), min(len(x), 3 * len(xr)), replace=False)
            tuned = PairNet()
            tuned.load_state_dict(base.state_dict())
            xs, ys = np.concatenate([xr, x[pick]]), np.concatenate([yr, y[pick]])
            models[k] = train(xs, ys, 4, 5e-4, args.seed + k, tuned)
    pairs, probs = [], []
    for v, f in zip(vs, folds, strict=True):
        c = v.cluster
        for front, back in c.before:
            i, j = c.index(front), c.index(back)
            p = float(
                front_probability(models[f], pair_input(v.image, v.boxes[i], v.boxes[j])[None])[0]
            )
            pairs.append({"cluster": c.name, "front": front, "back": back, "p_front": round(p, 4)})
            probs.append(p)
    right = sum(p > 0.5 for p in probs)
    how = (
        "fine-tuned per fold on the other folds' pairs" if args.real_cv else "synthetic pairs only"
    )
    print(f"real occlusion pairs ordered right ({how}): {right} of {len(pairs)}")
    doc = {
        "synthetic_pairs": len(x),
        "synthetic_right": synth_right,
        "real_cv": args.real_cv,
        "pairs": pairs,
    }
    if args.scores is not None:
        runs = json.loads(args.scores.read_text())
        terms = [neighbour_terms(models[f], v) for v, f in zip(vs, folds, strict=True)]
        doc["combined"] = {}
        for lam in args.lam:
            got = [
                outcome(v.cluster, np.asarray(s) + lam * t)
                for v, s, t in zip(vs, runs["scores"], terms, strict=True)
            ]
            rates = {m: rate(got, m) for m in ("first", "occlusion", "ripeness", "pairs")}
            doc["combined"][str(lam)] = rates
            print(
                f"scores + {lam} x neighbour terms: "
                + ", ".join(f"{m} {r:.3f}" for m, r in rates.items())
            )
    (args.out / "frontback.json").write_text(json.dumps(doc, indent=1))


if __name__ == "__main__":
    main()
