r"""Train GL-SeqNet on a dataset folder.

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
from collections.abc import Callable
from dataclasses import MISSING, dataclass, field, fields, replace
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from export.data.images import decode_bgr
from export.dataset import State, load_states, read_manifest
from export.evaluation.metrics import ranking_metrics
from export.synth import dataset_rule
from export.training.checkpoint import (
    load_checkpoint,
    read_checkpoint,
    save_checkpoint,
    transfer_weights,
)
from export.training.losses import LOSSES, blocked_pair_weights, distill_loss, ranknet_loss
from export.training.model import GLSeqNet, GLSeqNetConfig
from service.core.harvest import uncovered_prior
from service.runtime.preprocess import PreprocessConfig, crop_all, global_boxes, normalize

log = logging.getLogger(__name__)

SEED = 1024  # as in the paper, for python, numpy and torch


@dataclass(frozen=True)
class TrainConfig:
    """One training run; ``python -m export.train`` builds it from its options."""

    data: list[Path]  # training dataset folder(s), mixed by data_weight
    out: Path  # run folder: best.pt, last.pt, metrics.json, curves.png, summary.json
    data_weight: list[float] | None = None  # sampling weight of each data folder (None: equal)
    val: Path | None = None  # validation dataset (None: val_fraction of each data's clusters)
    val_fraction: float = 0.2  # share of each dataset's clusters held out when val is None
    loss: str = "ranknet"  # a name of export.training.losses.LOSSES
    # RankNet weight of a (blocked, free) pair, the pick a gripper cannot make, against 1 for
    # the others; it needs datasets with exact blocked flags (the generator writes them).
    blocked_weight: float = 1.0
    # RankNet weight of a pair of two blocked fruit: their order is most of what PMR misses.
    both_blocked_weight: float = 1.0
    # The harvest prior's weight (``service.core.harvest.uncovered_prior``), added to the scores of
    # an inpainted copy's states after a pick before the loss, as the service adds it: the
    # network learns what the prior leaves to it. 0: none.
    harvest_prior: float = 0.0
    global_size: int = 112  # side of the global view, px
    local_size: int = 56  # side of each fruit's crop, px
    streams: str = "both"  # "both", "global" or "local" (the paper's ablation)
    fusion: str = "concat"  # "concat" or "sum" of the two streams' features
    box_margin: float = PreprocessConfig.box_margin  # context around each box in its crop
    local_mask: bool = False  # mark the target's box in its crop (4th channel)
    geometry: bool = False  # box geometry features
    attention: int = 0  # candidate self-attention layers
    # stride of each residual block of both backbones; a stride of 2 earlier costs less
    strides: tuple[int, ...] = GLSeqNetConfig.strides
    # Distillation: a trained checkpoint (same preprocessing) whose scores of each augmented
    # batch the student also learns, by distill_weight against 1 - distill_weight for the
    # labels' loss; a cheaper architecture learns the teacher's margins, not only its order.
    teacher: Path | None = None
    distill_weight: float = 0.5
    resume: bool = False  # continue the run in out from its last.pt
    epochs: int = 30  # passes over the training states
    batch_size: int = 32  # states per optimizer step
    lr: float = 3e-3  # peak learning rate of the one-cycle schedule
    weight_decay: float = 1e-4  # AdamW weight decay
    box_jitter: float = 0.1  # each box edge moves by up to this fraction of the box size
    color_jitter: float = 0.15  # brightness/contrast/channel gains vary by up to this much
    max_steps: int = 0  # stop after this many optimizer steps (0: every step of every epoch)
    init: Path | None = None  # start from this checkpoint's weights
    threads: int = 0  # torch threads (0: torch's default)
    fp32: bool = False  # no bf16 autocast
    seed: int = SEED  # python, numpy and torch seed; also the validation split's
    quiet: bool = False  # no progress bar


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
        image = decode_bgr(self.jpegs[i])
        boxes = st.boxes.astype(np.float64)
        if aug is not None and rng is None:
            raise ValueError("augmenting a sample needs an rng")
        if aug is not None and rng is not None and aug.box_jitter > 0:
            wh = np.tile(boxes[:, 2:] - boxes[:, :2], 2)
            boxes = boxes + rng.uniform(-aug.box_jitter, aug.box_jitter, boxes.shape) * wh
        g, locs = crop_all(image, boxes, self.pcfg)
        gbox = global_boxes(image.shape, boxes)
        if aug is not None:
            g, locs, gbox = photometric(g, locs, gbox, rng, aug)
        return g, locs, st.ranks, gbox


def photometric(g: np.ndarray, locs: np.ndarray, gbox: np.ndarray, rng, aug: Augment):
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


def pair_weighted(config: TrainConfig) -> bool:
    """Whether RankNet's pairs are weighted by the fruits' blocked flags."""
    return config.blocked_weight != 1.0 or config.both_blocked_weight != 1.0


def blocked_tensor(states: list[State], n: int) -> torch.Tensor:
    """[len(states), n] blocked flags of the states' fruit, padded like ``collate`` pads:
    1 blocked, 0 free, -1 padding or a state without flags."""
    out = torch.full((len(states), n), -1, dtype=torch.long)
    for k, st in enumerate(states):
        if st.blocked is not None:
            out[k, : len(st.blocked)] = torch.from_numpy(st.blocked.astype(np.int64))
    return out


def prior_tensor(states: list[State], n: int, weight: float) -> torch.Tensor:
    """[len(states), n] what the harvest prior adds to each fruit's score (0 for padding and
    for states without a painted pick), padded like ``collate`` pads."""
    out = torch.zeros(len(states), n)
    for k, st in enumerate(states):
        if st.picked is not None:
            add = uncovered_prior(weight, st.boxes.astype(np.float64), st.picked)
            out[k, : len(add)] = torch.from_numpy(add.astype(np.float32))
    return out


def bf16_autocast(enabled: bool):
    """bf16 autocast on the CPU when ``enabled``, else a context that does nothing."""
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
        with bf16_autocast(bf16):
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


def picking_rules(paths: list[Path]) -> dict[str, int]:
    """{dataset: the picking rule that labelled it} for the generator's datasets among
    ``paths``; an imported dataset has none (``synth.dataset_rule``)."""
    rules = {str(path): dataset_rule(path) for path in paths}
    return {path: rule for path, rule in rules.items() if rule is not None}


def check_one_rule(paths: list[Path]) -> None:
    """Refuses synthetic datasets labelled by different picking rules: training would learn
    two orders for one look, and validation would score against the wrong one."""
    rules = picking_rules(paths)
    if len(set(rules.values())) > 1:
        listed = ", ".join(f"{path} (rule {rule})" for path, rule in rules.items())
        raise SystemExit(
            f"datasets labelled by different picking rules: {listed}; make the older ones "
            "again with the generator that made them (export.synth: make data; "
            "export.hardcases) so one rule labels them all"
        )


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
            if n_held <= 1:
                log.warning(
                    "%s: --val-fraction %g of %d clusters holds out %d cluster for validation, "
                    "so the best epoch is picked on noise: give --val or more clusters",
                    path,
                    val_fraction,
                    len(clusters),
                    n_held,
                )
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


@dataclass
class Run:
    """What the steps of one training run share."""

    config: TrainConfig
    pcfg: PreprocessConfig
    train_set: StateSet
    val_set: StateSet
    probs: np.ndarray | None  # sampling probability of each training state, None: uniform
    aug: Augment
    model: GLSeqNet
    loss_fn: Callable
    bf16: bool  # autocast in bf16 (a CPU with native bf16, and no --fp32)
    opt: torch.optim.Optimizer
    sched: torch.optim.lr_scheduler.OneCycleLR
    steps_per_epoch: int
    total: int  # optimizer steps of the whole run (--max-steps caps it)
    meta: dict  # what every checkpoint and metrics.json say about the run
    rng: np.random.Generator  # batches and augmentation; saved in last.pt for --resume
    teacher: GLSeqNet | None = None  # --teacher, in eval mode


@dataclass
class Progress:
    """Where a run is: restored from ``last.pt`` on --resume."""

    history: list[dict] = field(default_factory=list)  # one entry per finished epoch
    best: tuple[float, float] | None = None  # (Top-1, PMR) of best.pt
    step: int = 0  # optimizer steps taken
    first: int = 1  # the first epoch still to run


def build_model(config: TrainConfig, pcfg: PreprocessConfig) -> GLSeqNet:
    """The architecture of ``config``, from --init's weights where it names a checkpoint."""
    cfg = GLSeqNetConfig(
        streams=config.streams,
        fusion=config.fusion,
        local_mask=config.local_mask,
        geometry=config.geometry,
        attention=config.attention,
        strides=tuple(config.strides),
        crop_margin=pcfg.box_margin,
    )
    model = GLSeqNet(cfg)
    if not config.init:
        return model
    init, init_pcfg, _ = load_checkpoint(config.init)
    # Another input size is allowed: the backbones pool globally, so every tensor carries
    # over; crop margin, normalization and channel order must be the checkpoint's.
    if replace(init_pcfg, global_size=pcfg.global_size, local_size=pcfg.local_size) != pcfg:
        raise SystemExit(f"--init {config.init} was trained with other preprocessing")
    if (init_pcfg.global_size, init_pcfg.local_size) != (pcfg.global_size, pcfg.local_size):
        log.info(
            "--init: trained at %d / %d px, going on at %d / %d px",
            init_pcfg.global_size, init_pcfg.local_size, pcfg.global_size, pcfg.local_size,
        )  # fmt: skip
    if init.cfg == cfg:
        return init.train()
    # A new architecture starts from the matching parts of the old one.
    fresh = transfer_weights(model, init.state_dict())
    log.info("--init: %d tensors start fresh (%s ...)", len(fresh), ", ".join(fresh[:4]))
    return model


def run_meta(config: TrainConfig, sources: list[dict], val_states: list[State], aug, bf16) -> dict:
    val_path = config.val or config.data[0]
    return {
        "loss": config.loss,
        "blocked_weight": config.blocked_weight,
        "both_blocked_weight": config.both_blocked_weight,
        "harvest_prior": config.harvest_prior,
        "train_data": sources[0] if len(sources) == 1 else sources,
        "val_data": {
            "path": str(val_path),
            "states": len(val_states),
            "generator": read_manifest(val_path).get("generator"),
            "held_out_clusters": None if config.val else sorted({s.cluster_id for s in val_states}),
        },
        "augment": {
            "box_jitter": aug.box_jitter,
            "color_jitter": aug.color_jitter,
            "flip": aug.flip,
        },
        "seed": config.seed,
        "bf16": bf16,
        "init": str(config.init) if config.init else None,
        "teacher": str(config.teacher) if config.teacher else None,
        "distill_weight": config.distill_weight if config.teacher else None,
    }


def setup(config: TrainConfig) -> Run:
    """Seeds, data, model, optimizer and schedule, in the order that fixes the random draws."""
    seed_everything(config.seed)
    torch.set_num_threads(config.threads or torch.get_num_threads())
    pcfg = PreprocessConfig(
        global_size=config.global_size, local_size=config.local_size, box_margin=config.box_margin
    )
    check_one_rule([*map(Path, config.data), *([Path(config.val)] if config.val else [])])
    with torch.random.fork_rng():  # building the teacher draws no number of this run's
        teacher = load_teacher(config, pcfg)  # refused before anything is written
    train_states, probs, val_states, sources = split_datasets(
        config.data, config.data_weight, config.val, config.val_fraction, config.seed
    )
    if pair_weighted(config):
        if config.loss != "ranknet":
            raise SystemExit(
                "--blocked-weight and --both-blocked-weight weigh RankNet's pairs: "
                "they need --loss ranknet"
            )
        flagged = sum(s.blocked is not None for s in train_states)
        if not flagged:
            raise SystemExit(
                "--blocked-weight, --both-blocked-weight: no training state has blocked flags"
            )
        log.info("blocked flags on %d of %d training states", flagged, len(train_states))
    train_set = StateSet(train_states, pcfg)
    val_set = StateSet(val_states, pcfg)
    aug = Augment(box_jitter=config.box_jitter, color_jitter=config.color_jitter)
    # torch's stubs list no memory_format for Module.to, which takes it at run time.
    model = build_model(config, pcfg).to(memory_format=torch.channels_last)  # type: ignore[call-overload]
    bf16 = bf16_supported() and not config.fp32
    loss_fn = LOSSES[config.loss]
    steps_per_epoch = (len(train_set) + config.batch_size - 1) // config.batch_size
    total = steps_per_epoch * config.epochs
    if config.max_steps:
        total = min(total, config.max_steps)
    opt = torch.optim.AdamW(model.parameters(), lr=config.lr, weight_decay=config.weight_decay)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, config.lr, total_steps=total, pct_start=0.1)
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "summary.json").unlink(missing_ok=True)  # written again when this run completes
    meta = run_meta(config, sources, val_states, aug, bf16)
    if config.init and not config.resume:  # where fine-tuning starts, on the validation states
        start = evaluate_set(model, val_set, loss_fn, bf16)
        meta["init_val"] = start
        log.info("--init on validation: top1 %.4f pmr %.4f", start["top1"], start["pmr"])
    rng = np.random.default_rng(config.seed)
    return Run(
        config, pcfg, train_set, val_set, probs, aug, model, loss_fn, bf16, opt, sched,
        steps_per_epoch, total, meta, rng, teacher,
    )  # fmt: skip


def load_teacher(config: TrainConfig, pcfg: PreprocessConfig) -> GLSeqNet | None:
    """--teacher in eval mode, or None; refused when it was trained on other inputs."""
    if config.teacher is None:
        if config.distill_weight != TrainConfig.distill_weight:
            raise SystemExit("--distill-weight needs --teacher")
        return None
    if not 0.0 <= config.distill_weight <= 1.0:
        raise SystemExit(f"--distill-weight must lie in 0..1, not {config.distill_weight}")
    teacher, teacher_pcfg, _ = load_checkpoint(config.teacher)
    if teacher_pcfg != pcfg:
        raise SystemExit(f"--teacher {config.teacher} was trained with other preprocessing")
    for p in teacher.parameters():
        p.requires_grad_(False)
    return teacher.to(memory_format=torch.channels_last)  # type: ignore[call-overload]


def train_epoch(run: Run, epoch: int, progress: Progress) -> float:
    """One pass over the training states (or up to the run's last step): the mean loss."""
    config, model = run.config, run.model
    model.train()
    if run.probs is None:
        perm = run.rng.permutation(len(run.train_set))
    else:  # several datasets mixed by weight
        perm = run.rng.choice(len(run.train_set), size=len(run.train_set), p=run.probs)
    running, seen = 0.0, 0
    bar = tqdm(
        range(run.steps_per_epoch),
        desc=f"epoch {epoch}/{config.epochs}",
        unit="batch",
        disable=config.quiet,
    )
    for k in bar:
        idx = perm[k * config.batch_size : (k + 1) * config.batch_size]
        samples = [run.train_set.sample(int(i), run.rng, run.aug) for i in idx]
        g, loc, mask, ranks, boxes = collate(samples, run.pcfg)
        g = g.contiguous(memory_format=torch.channels_last)
        with bf16_autocast(run.bf16):
            scores = model(g, loc, mask, boxes)
        ranked = scores.float()
        batch_states = [run.train_set.states[int(i)] for i in idx]
        if config.harvest_prior:
            ranked = ranked + prior_tensor(batch_states, mask.shape[1], config.harvest_prior)
        if pair_weighted(config):
            flags = blocked_tensor(batch_states, mask.shape[1])
            weight = blocked_pair_weights(flags, config.blocked_weight, config.both_blocked_weight)
            loss = ranknet_loss(ranked, ranks, mask, weight)
        else:
            loss = run.loss_fn(ranked, ranks, mask)
        if run.teacher is not None:
            with torch.no_grad(), bf16_autocast(run.bf16):
                target = run.teacher(g, loc, mask, boxes)
            a = config.distill_weight
            loss = (1 - a) * loss + a * distill_loss(scores.float(), target.float(), mask)
        run.opt.zero_grad(set_to_none=True)
        loss.backward()
        run.opt.step()
        run.sched.step()
        progress.step += 1
        running += loss.item() * len(idx)
        seen += len(idx)
        bar.set_postfix(loss=f"{running / seen:.4f}")
        if progress.step >= run.total:
            break
    return running / max(seen, 1)


def end_epoch(run: Run, epoch: int, train_loss: float, progress: Progress, t0: float) -> None:
    """Validation, then best.pt (when it improved), last.pt, metrics.json and curves.png."""
    val = evaluate_set(run.model, run.val_set, run.loss_fn, run.bf16)
    entry = {
        "epoch": epoch,
        "step": progress.step,
        "train_loss": train_loss,
        "val": val,
        "elapsed_s": round(time.perf_counter() - t0, 1),
    }
    progress.history.append(entry)
    log.info(
        "epoch %d: train loss %.4f, val top1 %.4f pmr %.4f",
        epoch,
        train_loss,
        val["top1"],
        val["pmr"],
    )
    out = Path(run.config.out)
    key = (val["top1"], val["pmr"])
    state = {**run.meta, "epoch": epoch, "val": val, "history": progress.history}
    if progress.best is None or key > progress.best:
        progress.best = key
        save_checkpoint(out / "best.pt", run.model, run.pcfg, state)
    resume = {
        "optimizer": run.opt.state_dict(),
        "scheduler": run.sched.state_dict(),
        "numpy_rng": run.rng.bit_generator.state,
        "torch_rng": torch.get_rng_state(),
        "best": list(progress.best),
        "step": progress.step,
        "total_steps": run.total,
    }
    save_checkpoint(out / "last.pt", run.model, run.pcfg, {**state, "resume": resume})
    (out / "metrics.json").write_text(
        json.dumps({**run.meta, "history": progress.history}, indent=1)
    )
    plot_curves(progress.history, out / "curves.png")


def train(config: TrainConfig) -> dict:
    """One training run into ``config.out``; returns what it writes as summary.json."""
    run = setup(config)
    progress = Progress()
    t0 = time.perf_counter()
    if config.resume:
        progress = _resume(Path(config.out) / "last.pt", run)
        t0 -= progress.history[-1]["elapsed_s"] if progress.history else 0.0
        log.info("resumed after epoch %d (step %d)", progress.first - 1, progress.step)
    for epoch in range(progress.first, config.epochs + 1):
        train_loss = train_epoch(run, epoch, progress)
        end_epoch(run, epoch, train_loss, progress, t0)
        if progress.step >= run.total:
            break
    if progress.best is None:
        raise RuntimeError(f"no epoch ran (epochs={config.epochs}): nothing to summarise")
    summary = {
        "best_top1": progress.best[0],
        "best_pmr": progress.best[1],
        "epochs": len(progress.history),
        "steps": progress.step,
        "train_seconds": round(time.perf_counter() - t0, 1),
        "bf16": run.bf16,
    }
    if "init_val" in run.meta:
        summary["init_top1"] = run.meta["init_val"]["top1"]
        summary["init_pmr"] = run.meta["init_val"]["pmr"]
    (Path(config.out) / "summary.json").write_text(json.dumps(summary, indent=1))
    return summary


def _resume(path: Path, run: Run) -> Progress:
    """Restores model, optimizer, schedule and random state from ``last.pt``, and into
    ``run.meta`` the --init score measured when the run began. The run's other arguments
    must be the same as before."""
    if not path.is_file():
        raise SystemExit(f"--resume: {path} does not exist")
    ckpt = read_checkpoint(path)
    if ckpt["config"] != run.model.cfg.to_dict():
        raise SystemExit(f"--resume: {path} holds another architecture")
    state = ckpt["resume"]
    for key in ("teacher", "distill_weight"):
        if ckpt.get(key) != run.meta[key]:
            raise SystemExit(
                f"--resume: {path} was a run with {key} {ckpt.get(key)}, not {run.meta[key]}"
            )
    if state["total_steps"] != run.sched.total_steps:
        raise SystemExit(
            f"--resume: {path} was a run of {state['total_steps']} steps, not "
            f"{run.sched.total_steps}: give the same --epochs, --batch-size and data"
        )
    run.model.load_state_dict(ckpt["model"])
    run.opt.load_state_dict(state["optimizer"])
    run.sched.load_state_dict(state["scheduler"])
    run.rng.bit_generator.state = state["numpy_rng"]
    torch.set_rng_state(state["torch_rng"])
    if "init_val" in ckpt:
        run.meta["init_val"] = ckpt["init_val"]
    return Progress(ckpt["history"], tuple(state["best"]), state["step"], ckpt["epoch"] + 1)


def parse_args(argv: list[str] | None = None) -> TrainConfig:
    """The command line as a TrainConfig; an option not given keeps the dataclass default."""
    ap = argparse.ArgumentParser(
        description=__doc__,
        formatter_class=argparse.RawTextHelpFormatter,
        argument_default=argparse.SUPPRESS,
    )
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
        help="sampling weight of each --data (default: equal)",
    )
    ap.add_argument(
        "--val",
        type=Path,
        help="validation dataset (default: --val-fraction of each --data's clusters)",
    )
    ap.add_argument("--val-fraction", type=float)
    ap.add_argument("--out", type=Path, required=True, help="run folder")
    ap.add_argument("--loss", choices=sorted(LOSSES))
    ap.add_argument(
        "--blocked-weight",
        type=float,
        help="RankNet weight of each (blocked, free) fruit pair against 1 for other pairs",
    )
    ap.add_argument(
        "--both-blocked-weight",
        type=float,
        help="RankNet weight of each pair of two blocked fruit against 1 for other pairs",
    )
    ap.add_argument(
        "--harvest-prior",
        type=float,
        help="the harvest prior's weight, added to the scores of inpainted states after a pick",
    )
    ap.add_argument("--global-size", type=int)
    ap.add_argument("--local-size", type=int)
    ap.add_argument("--streams", choices=["both", "global", "local"])
    ap.add_argument("--fusion", choices=["concat", "sum"])
    ap.add_argument("--box-margin", type=float)
    ap.add_argument(
        "--local-mask", action="store_true", help="mark the target's box in its crop (4th channel)"
    )
    ap.add_argument("--geometry", action="store_true", help="box geometry features")
    ap.add_argument("--attention", type=int, help="candidate self-attention layers")
    ap.add_argument(
        "--strides",
        type=int,
        nargs=4,
        choices=[1, 2],
        help="stride of each residual block of both backbones, 1 or 2",
    )
    ap.add_argument(
        "--teacher", type=Path, help="distil this checkpoint's scores (same preprocessing)"
    )
    ap.add_argument(
        "--distill-weight",
        type=float,
        help="share of the loss that follows --teacher; the rest follows the labels",
    )
    ap.add_argument(
        "--resume", action="store_true", help="continue the run in --out from its last.pt"
    )
    ap.add_argument("--epochs", type=int)
    ap.add_argument("--batch-size", type=int)
    ap.add_argument("--lr", type=float)
    ap.add_argument("--weight-decay", type=float)
    ap.add_argument("--box-jitter", type=float)
    ap.add_argument("--color-jitter", type=float)
    ap.add_argument("--max-steps", type=int, help="stop after this many steps")
    ap.add_argument("--init", type=Path, help="start from this checkpoint's weights")
    ap.add_argument("--threads", type=int)
    ap.add_argument("--fp32", action="store_true", help="no bf16 autocast")
    ap.add_argument("--seed", type=int)
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    defaults = {f.name: f.default for f in fields(TrainConfig)}
    for action in ap._actions:  # show the dataclass's defaults, which argparse does not hold
        value = defaults.get(action.dest, MISSING)
        if value is MISSING or value is None or isinstance(value, bool):
            continue
        action.help = f"{action.help} (default: {value})" if action.help else f"default: {value}"
    args = vars(ap.parse_args(argv))
    if "strides" in args:
        args["strides"] = tuple(args["strides"])
    return TrainConfig(**args)


def main(argv: list[str] | None = None) -> None:
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    print(json.dumps(train(parse_args(argv))))


if __name__ == "__main__":
    main()
