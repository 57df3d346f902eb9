"""Train GL-SeqNet on a dataset folder.

    python -m export.train --data data/train --val data/val --out runs/main \
        --loss ranknet --global-size 112 --local-size 56 --epochs 14
    python -m export.train --init weights/glseqnet.pt --data data/mine data/train \
        --data-weight 3 1 --out runs/mine --epochs 4    # fine-tune on your own clusters

Writes into ``--out``: ``best.pt`` (best validation Top-1, then PMR), ``last.pt``,
``metrics.json`` (one entry per epoch) and ``curves.png`` (loss and validation metrics).
A checkpoint holds the model config and the preprocessing config, so every loader rebuilds
the model from it.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import logging
import random
import time
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import torch
from tqdm import tqdm

from export.dataset import State, load_states, read_manifest
from export.losses import LOSSES
from export.metrics import ranking_metrics
from export.model import GLSeqNet, GLSeqNetConfig
from service.preprocess import PreprocessConfig, crop_all, global_boxes, normalize

log = logging.getLogger(__name__)

SEED = 1024  # as in the paper, for python, numpy and torch


def seed_everything(seed: int) -> None:
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)


def bf16_supported() -> bool:
    """True on CPUs with native bf16 (AVX512-BF16 or AMX), where autocast pays off."""
    cpu = getattr(torch, "cpu", None)
    checks = ("_is_amx_tile_supported", "_is_avx512_bf16_supported")
    return any(getattr(cpu, name, lambda: False)() for name in checks)


@dataclass(frozen=True)
class Augment:
    box_jitter: float = 0.1  # each box edge moves by up to this fraction of the box size
    color_jitter: float = 0.15  # brightness/contrast/channel gains vary by up to this much
    flip: bool = True  # mirror the whole state left-right


class StateSet:
    """States of a dataset, kept as JPEG bytes in memory and cropped on demand."""

    def __init__(self, states: list[State], pcfg: PreprocessConfig):
        self.states = states
        self.pcfg = pcfg
        self.jpegs = [np.frombuffer(s.image.read_bytes(), np.uint8) for s in states]

    def __len__(self) -> int:
        return len(self.states)

    def sample(self, i: int, rng: np.random.Generator | None, aug: Augment | None):
        """(global uint8 [G,G,3], locals uint8 [N,L,L,3], ranks [N], boxes [N,4]) for state
        ``i``; the boxes are fractions of the global view (for the global-stream ablation)."""
        st = self.states[i]
        image = cv2.imdecode(self.jpegs[i], cv2.IMREAD_COLOR)
        boxes = st.boxes.astype(np.float64)
        if aug is not None and aug.box_jitter > 0:
            wh = np.tile(boxes[:, 2:] - boxes[:, :2], 2)
            boxes = boxes + rng.uniform(-aug.box_jitter, aug.box_jitter, boxes.shape) * wh
        g, locs = crop_all(image, boxes, self.pcfg)
        gbox = global_boxes(image.shape, boxes)
        if aug is not None:
            g, locs, gbox = _photometric(g, locs, gbox, rng, aug)
        return g, locs, st.ranks, gbox


def _photometric(g: np.ndarray, locs: np.ndarray, gbox: np.ndarray, rng, aug: Augment):
    """One colour change and one optional flip, applied alike to all views of a state."""
    j = aug.color_jitter
    gain = rng.uniform(1 - j, 1 + j) * rng.uniform(1 - j / 2, 1 + j / 2, 3)
    contrast = rng.uniform(1 - j, 1 + j)

    def apply(x: np.ndarray) -> np.ndarray:
        y = x.astype(np.float32) * gain
        mean = y.mean()
        y = (y - mean) * contrast + mean
        return np.clip(y, 0, 255).astype(np.uint8)

    g, locs = apply(g), apply(locs)
    if aug.flip and rng.random() < 0.5:
        g, locs = g[:, ::-1], locs[:, :, ::-1]
        gbox = np.stack([1 - gbox[:, 2], gbox[:, 1], 1 - gbox[:, 0], gbox[:, 3]], 1)
    return g, locs, gbox


def collate(samples, pcfg: PreprocessConfig):
    """Pads candidates to the longest list: tensors global, local, mask, ranks, boxes."""
    n = max(len(s[2]) for s in samples)
    b, size = len(samples), pcfg.local_size
    g = torch.from_numpy(np.stack([normalize(s[0], pcfg) for s in samples]))
    loc = torch.zeros(b, n, 3, size, size)
    mask = torch.zeros(b, n)
    ranks = torch.zeros(b, n, dtype=torch.long)
    boxes = torch.zeros(b, n, 4)
    for k, (_, locs, r, gbox) in enumerate(samples):
        m = len(r)
        loc[k, :m] = torch.from_numpy(normalize(locs, pcfg))
        mask[k, :m] = 1
        ranks[k, :m] = torch.from_numpy(r)
        boxes[k, :m] = torch.from_numpy(gbox)
    return g, loc, mask, ranks, boxes


def _autocast(enabled: bool):
    if enabled:
        return torch.autocast("cpu", dtype=torch.bfloat16)
    return contextlib.nullcontext()


@torch.no_grad()
def evaluate_set(model: GLSeqNet, data: StateSet, loss_fn, bf16: bool, batch: int = 64) -> dict:
    """Loss, Top-1 and PMR over every state; ``batch`` states at a time up to 112 px views,
    fewer for larger ones: the activations grow with the side squared, and 64 states at
    224x224 took over 13 GB."""
    model.eval()
    side = max(data.pcfg.global_size, data.pcfg.local_size)
    batch = max(1, min(batch, batch * 112**2 // side**2))
    pairs, losses = [], []
    for start in range(0, len(data), batch):
        samples = [data.sample(i, None, None) for i in range(start, min(start + batch, len(data)))]
        g, loc, mask, ranks, boxes = collate(samples, data.pcfg)
        with _autocast(bf16):
            g = g.contiguous(memory_format=torch.channels_last)
            scores = model(g, loc, mask, boxes).float()
        losses.append(float(loss_fn(scores, ranks, mask)) * len(samples))
        for k, s in enumerate(samples):
            pairs.append((scores[k, : len(s[2])].numpy(), s[2]))
    out = ranking_metrics(pairs)
    out["loss"] = sum(losses) / max(len(data), 1)
    return out


def plot_curves(history: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ep = [h["epoch"] for h in history]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    a.plot(ep, [h["train_loss"] for h in history], label="train")
    a.plot(ep, [h["val"]["loss"] for h in history], label="validation")
    a.set_xlabel("epoch")
    a.set_ylabel("loss")
    a.set_title("Loss")
    a.legend()
    b.plot(ep, [h["val"]["top1"] for h in history], label="Top-1")
    b.plot(ep, [h["val"]["pmr"] for h in history], label="PMR")
    b.set_xlabel("epoch")
    b.set_ylim(0, 1.01)
    b.set_title("Validation")
    b.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def save_checkpoint(path: Path, model: GLSeqNet, pcfg: PreprocessConfig, meta: dict) -> None:
    """Written beside ``path`` and renamed over it, so a run killed while saving keeps the
    previous checkpoint whole (``--resume`` reads it)."""
    tmp = path.with_name(path.name + ".tmp")
    torch.save(
        {
            "model": model.state_dict(),
            "config": model.cfg.to_dict(),
            "preprocess": pcfg.to_dict(),
            **meta,
        },
        tmp,
    )
    tmp.replace(path)


def transfer_weights(model: GLSeqNet, state: dict) -> list[str]:
    """Copies every tensor of ``state`` whose name and shape match into ``model``; a stem
    that gained the box-mask channel keeps the RGB filters, the new channel starting at zero.
    Returns the names of the model's tensors left as initialized."""
    own = model.state_dict()
    fresh = []
    for name, value in own.items():
        src = state.get(name)
        if src is not None and src.shape == value.shape:
            own[name] = src
        elif src is not None and src.dim() == 4 and src.shape[1] < value.shape[1]:
            grown = torch.zeros_like(value)
            grown[:, : src.shape[1]] = src
            own[name] = grown
        else:
            fresh.append(name)
    model.load_state_dict(own)
    return fresh


def load_checkpoint(path: str | Path) -> tuple[GLSeqNet, PreprocessConfig, dict]:
    """The model (eval mode), its preprocessing and the checkpoint's other fields."""
    ckpt = torch.load(path, map_location="cpu", weights_only=False)
    model = GLSeqNet(GLSeqNetConfig.from_dict(ckpt["config"]))
    model.load_state_dict(ckpt["model"])
    model.eval()
    return model, PreprocessConfig.from_dict(ckpt["preprocess"]), ckpt


def split_datasets(
    paths: list[Path], weights: list[float] | None, val: Path | None, val_fraction: float, seed: int
):
    """(train states, sampling probabilities or None, validation states, sources).

    Without ``val``, each dataset gives ``val_fraction`` of its clusters (whole clusters,
    never states of a cluster split between the two) to validation."""
    weights = weights or [1.0] * len(paths)
    if len(weights) != len(paths):
        raise SystemExit("--data-weight needs one weight per --data")
    train_states, per_state, val_states, sources = [], [], [], []
    for k, (path, w) in enumerate(zip(paths, weights, strict=True)):
        states = load_states(path)
        if val is None:
            clusters = sorted({s.cluster_id for s in states})
            n_held = min(len(clusters) - 1, max(1, round(len(clusters) * val_fraction)))
            rng = np.random.default_rng([seed, k])
            held = set(rng.choice(clusters, size=n_held, replace=False)) if n_held > 0 else set()
            val_states += [s for s in states if s.cluster_id in held]
            states = [s for s in states if s.cluster_id not in held]
        train_states += states
        per_state += [w / max(1, len(states))] * len(states)
        sources.append(
            {
                "path": str(path),
                "states": len(states),
                "weight": w,
                "generator": read_manifest(path).get("generator"),
            }
        )
    if val is not None:
        val_states = load_states(val)
    probs = None
    if len(paths) > 1 or len(set(weights)) > 1:
        probs = np.asarray(per_state) / np.sum(per_state)
    if len(sources) == 1:
        sources[0].pop("weight")
    return train_states, probs, val_states, sources


def train(args: argparse.Namespace) -> dict:
    seed_everything(args.seed)
    torch.set_num_threads(args.threads or torch.get_num_threads())
    pcfg = PreprocessConfig(
        global_size=args.global_size, local_size=args.local_size, box_margin=args.box_margin
    )
    train_states, probs, val_states, sources = split_datasets(
        args.data, args.data_weight, args.val, args.val_fraction, args.seed
    )
    train_set = StateSet(train_states, pcfg)
    val_set = StateSet(val_states, pcfg)
    aug = Augment(box_jitter=args.box_jitter, color_jitter=args.color_jitter)
    cfg = GLSeqNetConfig(
        streams=args.streams,
        fusion=args.fusion,
        local_mask=args.local_mask,
        geometry=args.geometry,
        attention=args.attention,
        crop_margin=pcfg.box_margin,
    )
    model = GLSeqNet(cfg)
    if args.init:
        init, init_pcfg, _ = load_checkpoint(args.init)
        if init_pcfg != pcfg:
            raise SystemExit(f"--init {args.init} was trained with other preprocessing")
        if init.cfg == cfg:
            model = init.train()
        else:  # a new architecture starts from the matching parts of the old one
            fresh = transfer_weights(model, init.state_dict())
            log.info("--init: %d tensors start fresh (%s ...)", len(fresh), ", ".join(fresh[:4]))
    model = model.to(memory_format=torch.channels_last)
    bf16 = bf16_supported() and not args.fp32
    loss_fn = LOSSES[args.loss]
    steps_per_epoch = (len(train_set) + args.batch_size - 1) // args.batch_size
    total = steps_per_epoch * args.epochs
    if args.max_steps:
        total = min(total, args.max_steps)
    opt = torch.optim.AdamW(model.parameters(), lr=args.lr, weight_decay=args.weight_decay)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, args.lr, total_steps=total, pct_start=0.1)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "summary.json").unlink(missing_ok=True)  # written again when this run completes
    meta = {
        "loss": args.loss,
        "train_data": sources[0] if len(sources) == 1 else sources,
        "val_data": {
            "path": str(args.val or args.data[0]),
            "states": len(val_set),
            "generator": read_manifest(args.val or args.data[0]).get("generator"),
            "held_out_clusters": None if args.val else sorted({s.cluster_id for s in val_states}),
        },
        "augment": {
            "box_jitter": aug.box_jitter,
            "color_jitter": aug.color_jitter,
            "flip": aug.flip,
        },
        "seed": args.seed,
        "bf16": bf16,
        "init": str(args.init) if args.init else None,
    }
    if args.init and not args.resume:  # where fine-tuning starts, on the validation states
        start = evaluate_set(model, val_set, loss_fn, bf16)
        meta["init_val"] = start
        log.info("--init on validation: top1 %.4f pmr %.4f", start["top1"], start["pmr"])
    rng = np.random.default_rng(args.seed)
    history, best, step, first = [], None, 0, 1
    t0 = time.perf_counter()
    if args.resume:
        history, best, step, first = _resume(out / "last.pt", model, opt, sched, rng, meta)
        t0 -= history[-1]["elapsed_s"] if history else 0.0
        log.info("resumed after epoch %d (step %d)", first - 1, step)
    for epoch in range(first, args.epochs + 1):
        model.train()
        if probs is None:
            perm = rng.permutation(len(train_set))
        else:  # several datasets mixed by weight
            perm = rng.choice(len(train_set), size=len(train_set), p=probs)
        running, seen = 0.0, 0
        bar = tqdm(
            range(steps_per_epoch),
            desc=f"epoch {epoch}/{args.epochs}",
            unit="batch",
            disable=args.quiet,
        )
        for k in bar:
            idx = perm[k * args.batch_size : (k + 1) * args.batch_size]
            samples = [train_set.sample(int(i), rng, aug) for i in idx]
            g, loc, mask, ranks, boxes = collate(samples, pcfg)
            with _autocast(bf16):
                scores = model(g.contiguous(memory_format=torch.channels_last), loc, mask, boxes)
            loss = loss_fn(scores.float(), ranks, mask)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            sched.step()
            step += 1
            running += loss.item() * len(idx)
            seen += len(idx)
            bar.set_postfix(loss=f"{running / seen:.4f}")
            if step >= total:
                break
        val = evaluate_set(model, val_set, loss_fn, bf16)
        entry = {
            "epoch": epoch,
            "step": step,
            "train_loss": running / max(seen, 1),
            "val": val,
            "elapsed_s": round(time.perf_counter() - t0, 1),
        }
        history.append(entry)
        log.info(
            "epoch %d: train loss %.4f, val top1 %.4f pmr %.4f",
            epoch,
            entry["train_loss"],
            val["top1"],
            val["pmr"],
        )
        key = (val["top1"], val["pmr"])
        state = {**meta, "epoch": epoch, "val": val, "history": history}
        if best is None or key > best:
            best = key
            save_checkpoint(out / "best.pt", model, pcfg, state)
        resume = {
            "optimizer": opt.state_dict(),
            "scheduler": sched.state_dict(),
            "numpy_rng": rng.bit_generator.state,
            "torch_rng": torch.get_rng_state(),
            "best": list(best),
            "step": step,
            "total_steps": total,
        }
        save_checkpoint(out / "last.pt", model, pcfg, {**state, "resume": resume})
        (out / "metrics.json").write_text(json.dumps({**meta, "history": history}, indent=1))
        plot_curves(history, out / "curves.png")
        if step >= total:
            break
    summary = {
        "best_top1": best[0],
        "best_pmr": best[1],
        "epochs": len(history),
        "steps": step,
        "train_seconds": round(time.perf_counter() - t0, 1),
        "bf16": bf16,
    }
    if "init_val" in meta:
        summary["init_top1"] = meta["init_val"]["top1"]
        summary["init_pmr"] = meta["init_val"]["pmr"]
    (out / "summary.json").write_text(json.dumps(summary, indent=1))
    return summary


def _resume(
    path: Path, model: GLSeqNet, opt, sched, rng, meta: dict
) -> tuple[list, tuple, int, int]:
    """Restores model, optimizer, schedule and random state from ``last.pt``, and into
    ``meta`` the --init score measured when the run began: (history, best key, step, first
    epoch to run). The run's other arguments must be the same as before."""
    if not path.is_file():
        raise SystemExit(f"--resume: {path} does not exist")
    ckpt = torch.load(path, map_location="cpu", weights_only=False)
    if ckpt["config"] != model.cfg.to_dict():
        raise SystemExit(f"--resume: {path} holds another architecture")
    state = ckpt["resume"]
    if state["total_steps"] != sched.total_steps:
        raise SystemExit(
            f"--resume: {path} was a run of {state['total_steps']} steps, not "
            f"{sched.total_steps}: give the same --epochs, --batch-size and data"
        )
    model.load_state_dict(ckpt["model"])
    opt.load_state_dict(state["optimizer"])
    sched.load_state_dict(state["scheduler"])
    rng.bit_generator.state = state["numpy_rng"]
    torch.set_rng_state(state["torch_rng"])
    if "init_val" in ckpt:
        meta["init_val"] = ckpt["init_val"]
    return ckpt["history"], tuple(state["best"]), state["step"], ckpt["epoch"] + 1


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument(
        "--data",
        type=Path,
        nargs="+",
        required=True,
        help="training dataset folder(s), mixed by --data-weight",
    )
    ap.add_argument(
        "--data-weight",
        type=float,
        nargs="+",
        default=None,
        help="sampling weight of each --data (default: equal)",
    )
    ap.add_argument(
        "--val",
        type=Path,
        default=None,
        help="validation dataset (default: --val-fraction of each --data's clusters)",
    )
    ap.add_argument("--val-fraction", type=float, default=0.2)
    ap.add_argument("--out", type=Path, required=True, help="run folder")
    ap.add_argument("--loss", choices=sorted(LOSSES), default="ranknet")
    ap.add_argument("--global-size", type=int, default=112)
    ap.add_argument("--local-size", type=int, default=56)
    ap.add_argument("--streams", choices=["both", "global", "local"], default="both")
    ap.add_argument("--fusion", choices=["concat", "sum"], default="concat")
    ap.add_argument("--box-margin", type=float, default=PreprocessConfig.box_margin)
    ap.add_argument(
        "--local-mask", action="store_true", help="mark the target's box in its crop (4th channel)"
    )
    ap.add_argument("--geometry", action="store_true", help="box geometry features")
    ap.add_argument("--attention", type=int, default=0, help="candidate self-attention layers")
    ap.add_argument(
        "--resume", action="store_true", help="continue the run in --out from its last.pt"
    )
    ap.add_argument("--epochs", type=int, default=30)
    ap.add_argument("--batch-size", type=int, default=32)
    ap.add_argument("--lr", type=float, default=3e-3)
    ap.add_argument("--weight-decay", type=float, default=1e-4)
    ap.add_argument("--box-jitter", type=float, default=0.1)
    ap.add_argument("--color-jitter", type=float, default=0.15)
    ap.add_argument("--max-steps", type=int, default=0, help="stop after this many steps")
    ap.add_argument("--init", type=Path, default=None, help="start from this checkpoint's weights")
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--fp32", action="store_true", help="no bf16 autocast")
    ap.add_argument("--seed", type=int, default=SEED)
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    return ap.parse_args(argv)


def main(argv: list[str] | None = None) -> None:
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    print(json.dumps(train(parse_args(argv))))


if __name__ == "__main__":
    main()
