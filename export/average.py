"""Weight averaging: one checkpoint whose tensors are a weighted mean of several.

Checkpoints fine-tuned from one another (each phase of ``make train2 train3 train4`` starts
from the previous one's best) usually lie in one basin of the loss, so the mean of their
weights is itself a working model and often keeps what each learnt ("model soups",
Wortsman et al. 2022). Usage::

    python -m export.average --checkpoint a.pt b.pt --weight 0.5 0.5 --out soup.pt

Every checkpoint must have the same model config and preprocessing; floating-point tensors
are averaged (batch-norm running statistics included), integer ones (batch counters) are
taken from the first checkpoint. The output is an ordinary checkpoint that
``export.export --checkpoint`` reads: its training facts (datasets, augmentation, seed)
are those of the heaviest-weighted checkpoint that has them, so the export calibrates int8
on that run's training data, and ``averaged_from`` names every part. With ``--val DATA``
it is scored on those states (Top-1, PMR), as a training run scores its best epoch.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import torch

from export.dataset import load_states
from export.train import StateSet, evaluate_set
from export.training.checkpoint import read_checkpoint
from export.training.losses import LOSSES
from export.training.model import GLSeqNet, GLSeqNetConfig
from service.runtime.preprocess import PreprocessConfig

# A run's facts that the export puts on the model card (export.export.build_card).
TRAINING_FIELDS = ("loss", "train_data", "val_data", "augment", "seed", "bf16")


def average_states(states: list[dict], weights: list[float]) -> dict:
    """The weighted mean of state dicts with the same keys and shapes (weights sum to 1)."""
    if len(states) != len(weights) or not states:
        raise ValueError("give one weight per checkpoint")
    total = float(sum(weights))
    if total <= 0 or any(w < 0 for w in weights):
        raise ValueError("weights must be non-negative with a positive sum")
    keys = list(states[0])
    for s in states[1:]:
        if list(s) != keys:
            raise ValueError("checkpoints have different tensors")
    out = {}
    for k in keys:
        first = states[0][k]
        if any(s[k].shape != first.shape for s in states[1:]):
            raise ValueError(f"tensor {k} has different shapes")
        if not first.is_floating_point():
            out[k] = first.clone()
            continue
        acc = torch.zeros_like(first, dtype=torch.float64)
        for s, w in zip(states, weights, strict=True):
            acc += s[k].to(torch.float64) * (w / total)
        out[k] = acc.to(first.dtype)
    return out


def score(ckpt: dict, val: Path) -> dict:
    """{"top1", "pmr", "n", "data"} of a checkpoint dict on the states of ``val``, in fp32."""
    model = GLSeqNet(GLSeqNetConfig.from_dict(ckpt["config"]))
    model.load_state_dict(ckpt["model"])
    pcfg = PreprocessConfig.from_dict(ckpt["preprocess"])
    # Only the validation loss depends on it: a fine-tuning on real pairs (export.realtune)
    # names its mixed loss in words, and is scored with RankNet, as it scores itself.
    loss_fn = LOSSES.get(ckpt.get("loss") or "ranknet", LOSSES["ranknet"])
    m = evaluate_set(model, StateSet(load_states(val), pcfg), loss_fn, bf16=False)
    return {"top1": m["top1"], "pmr": m["pmr"], "n": m["n"], "data": str(val)}


def average_checkpoints(
    paths: list[Path],
    weights: list[float],
    out: Path,
    val: Path | None = None,
    facts_of: int | None = None,
) -> dict:
    """Writes the averaged checkpoint to ``out`` and returns it; its training facts are
    those of ``paths[facts_of]`` where given, else of the heaviest that has them."""
    ckpts = [read_checkpoint(p) for p in paths]
    for p, c in zip(paths[1:], ckpts[1:], strict=True):
        for field in ("config", "preprocess"):
            if c[field] != ckpts[0][field]:
                raise ValueError(f"{p}: its {field} differs from {paths[0]}'s")
    state = average_states([c["model"] for c in ckpts], weights)
    total = float(sum(weights))
    by_weight = sorted(zip(weights, range(len(ckpts)), strict=True), reverse=True)
    facts = next((ckpts[i] for _, i in by_weight if ckpts[i].get("train_data")), ckpts[0])
    if facts_of is not None:
        facts = ckpts[facts_of]
    averaged = {
        "model": state,
        "config": ckpts[0]["config"],
        "preprocess": ckpts[0]["preprocess"],
        **{k: facts[k] for k in TRAINING_FIELDS if k in facts},
        "averaged_from": [
            {"checkpoint": str(p), "weight": w / total} for p, w in zip(paths, weights, strict=True)
        ],
    }
    out.parent.mkdir(parents=True, exist_ok=True)
    if val is not None:
        averaged["val"] = score(averaged, val)
    tmp = out.with_name(out.name + ".tmp")
    torch.save(averaged, tmp)
    tmp.replace(out)
    return averaged


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--checkpoint", type=Path, nargs="+", required=True)
    ap.add_argument("--weight", type=float, nargs="+", help="one per checkpoint (default equal)")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--val", type=Path, help="score the average on these states")
    args = ap.parse_args(argv)
    weights = args.weight or [1.0] * len(args.checkpoint)
    try:
        averaged = average_checkpoints(args.checkpoint, weights, args.out, args.val)
    except ValueError as e:
        ap.error(str(e))
    shares = ", ".join(
        f"{p} x {w / sum(weights):.3f}" for p, w in zip(args.checkpoint, weights, strict=True)
    )
    print(f"wrote {args.out}: {shares}")
    if "val" in averaged:
        v = averaged["val"]
        print(f"on {args.val}: top1 {v['top1']:.4f} pmr {v['pmr']:.4f} ({v['n']} states)")


if __name__ == "__main__":
    main()
