"""Checkpoint files: what training writes and every loader (export, experiments) reads.

A checkpoint is one ``torch.save`` dict: ``model`` (the state dict), ``config`` (the
``GLSeqNetConfig``), ``preprocess`` (the ``PreprocessConfig``) and the run's other fields
(``loss``, ``epoch``, ``val``, ``history``, ``resume`` ...), so a loader rebuilds the model
from the file alone.
"""

from __future__ import annotations

from pathlib import Path

import torch

from export.training.model import CandidateAttention, GLSeqNet, GLSeqNetConfig
from service.runtime.preprocess import PreprocessConfig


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


def read_checkpoint(path: str | Path) -> dict:
    """The raw checkpoint dict (tensors on the CPU)."""
    return torch.load(path, map_location="cpu", weights_only=False)


def load_checkpoint(path: str | Path) -> tuple[GLSeqNet, PreprocessConfig, dict]:
    """The model (eval mode), its preprocessing and the checkpoint's other fields."""
    ckpt = read_checkpoint(path)
    model = GLSeqNet(GLSeqNetConfig.from_dict(ckpt["config"]))
    model.load_state_dict(ckpt["model"])
    model.eval()
    return model, PreprocessConfig.from_dict(ckpt["preprocess"]), ckpt


def transfer_weights(model: GLSeqNet, state: dict) -> list[str]:
    """Copies every tensor of ``state`` whose name and shape match into ``model``; a stem
    that gained the box-mask channel keeps the RGB filters, the new channel starting at zero;
    a candidate-attention layer it lacked starts as the identity. Returns the names of the
    model's tensors left as initialized."""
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
    if model.cfg.attention:  # an attention layer the old model lacked starts as the identity
        for k, layer in enumerate(model.attention):
            if isinstance(layer, CandidateAttention) and not any(
                name.startswith(f"attention.{k}.") for name in state
            ):
                layer.start_as_identity()
    return fresh
