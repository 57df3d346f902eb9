"""Multiply-accumulate count of GL-SeqNet, counted the way thop and fvcore count it.

    python -m export.flops

Counted: convolutions (k*k*Cin/groups MACs per output element, no bias), linear layers
(in_features MACs per output element) and batch norm (one per element, as fvcore counts it).
Activations, pooling, dropout and concatenation count zero. The last line printed is a JSON
object ``{"56/56": G, "112/56": G, "224/56": G, ...}`` for one global and five local images.
"""

from __future__ import annotations

import argparse
import json

import torch
from torch import nn

from export.training.model import GLSeqNet, GLSeqNetConfig
from service.runtime.card import dummy_inputs
from service.runtime.preprocess import PreprocessConfig, input_names

PAPER_GMAC = {"56/56": 0.734, "112/56": 1.100, "224/56": 2.567}  # Table 2 of the paper


def count_macs(model: nn.Module, *inputs: torch.Tensor) -> int:
    """MACs of one forward pass of ``model`` on ``inputs`` (eval mode)."""
    total = 0

    def hook(mod, args, out):
        nonlocal total
        if isinstance(mod, nn.Conv2d):
            k = mod.kernel_size[0] * mod.kernel_size[1] * mod.in_channels // mod.groups
            total += out.numel() * k
        elif isinstance(mod, nn.Linear):
            total += out.numel() * mod.in_features
        elif isinstance(mod, nn.BatchNorm2d):
            total += out.numel()

    handles = [
        m.register_forward_hook(hook)
        for m in model.modules()
        if isinstance(m, nn.Conv2d | nn.Linear | nn.BatchNorm2d)
    ]
    try:
        was_training = model.training
        model.eval()
        with torch.no_grad():
            model(*inputs)
        model.train(was_training)
    finally:
        for h in handles:
            h.remove()
    return total


def gmacs(cfg: GLSeqNetConfig, global_size: int, local_size: int, n_local: int = 5) -> float:
    """GMACs of one global view and ``n_local`` fruit (and their boxes, where ``cfg`` needs
    them), batch 1."""
    model = GLSeqNet(cfg)
    pcfg = PreprocessConfig(global_size=global_size, local_size=local_size)
    x = dummy_inputs(pcfg, input_names(cfg.needs_boxes), 1, n_local)
    return count_macs(model, *(torch.from_numpy(a) for a in x.values())) / 1e9


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--candidates", type=int, default=5, help="local images per cluster")
    args = ap.parse_args(argv)
    cfg = GLSeqNetConfig()
    params = sum(p.numel() for p in GLSeqNet(cfg).parameters())
    out = {}
    for key, paper in PAPER_GMAC.items():
        g, loc = (int(v) for v in key.split("/"))
        out[key] = round(gmacs(cfg, g, loc, args.candidates), 4)
        print(
            f"global {g:>3} local {loc}: {out[key]:.3f} GMAC (paper {paper:.3f} G, "
            f"{100 * (out[key] / paper - 1):+.1f}%)"
        )
    out["params"] = params
    print(json.dumps(out))


if __name__ == "__main__":
    main()
