r"""Fine-tune on hand-annotated real clusters, mixed with synthetic states, cross-validated.

    python -m export.realtune --init weights/glseqnet.pt \
        --clusters ../shared/real/tomato_plant/clusters.json --synthetic data/gh-tune \
        --out runs/real-cv --folds 5          # one model per fold, scored on its held-out photos
    python -m export.realtune ... --out runs/real-all --folds 0   # every cluster: the weights

A real cluster has no full order, only what a person could tell from the photo, so its loss
is RankNet on those pairs alone: [front, back] (``before``), [riper, less ripe]
(``ripe_before``) and each free candidate before each blocked one. Every step also takes a
batch of synthetic states (exact full orders, plain RankNet), so what the generator taught
(the hard occlusion families, harvests) is not forgotten while the real photos teach their
look. A real cluster is cut from its photo with the crop moved and scaled a little each time
(a robot never frames a cluster twice alike), its boxes jittered, colours and mirror as in
``export.train``.

With ``--folds K`` the clusters are split by photo (``export.data.realdata.photo_folds``, the folds
of every real-photo figure); fold k trains on the other folds and scores its own clusters
with the service's crops (``scores.json``: ``python -m export.real --fold-scores`` reads it).
Resumable: a fold that finished is skipped, one cut short continues from its ``last.pt``
(saved after every epoch, one pass over the fold's real training clusters).
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import time
from collections import Counter
from dataclasses import MISSING, asdict, dataclass, fields, replace
from pathlib import Path

import cv2
import numpy as np
import torch
import torch.nn.functional as F

from export.annotate import coco_boxes, yolo_labels
from export.average import average_checkpoints, average_states
from export.data.formats import IMAGE_SUFFIXES
from export.data.images import read_bgr
from export.data.pastes import Background, Patch, compose, lone_fruit
from export.data.realdata import FOLDS, RealCluster, cut, load_clusters, photo_folds
from export.dataset import load_states
from export.evaluation.baselines import reddest_first
from export.real import View, read_photos, views
from export.train import (
    Augment,
    StateSet,
    bf16_autocast,
    bf16_supported,
    blocked_tensor,
    collate,
    evaluate_set,
    photometric,
    seed_everything,
)
from export.training.checkpoint import load_checkpoint, save_checkpoint
from export.training.losses import blocked_pair_weights, distill_loss, ranknet_loss
from export.training.model import GLSeqNet
from service.runtime.preprocess import PreprocessConfig, crop_all, global_boxes, model_inputs

log = logging.getLogger(__name__)

# Options a run cut short may go on with changed: more epochs, another folder or thread count.
# Any other option changed since ``last.pt`` was written is refused (``Tuner``).
RESUMABLE = frozenset({"epochs", "out", "threads"})


@dataclass(frozen=True)
class TuneConfig:
    """One fine-tuning run; ``python -m export.realtune`` builds it from its options."""

    init: Path  # the checkpoint to start from
    clusters: list[Path]  # clusters.json files of real photos
    out: Path  # run folder: fold-K/ (or all/) with last.pt, metrics.json; scores.json
    synthetic: list[Path]  # synthetic dataset folders mixed into every step ([] for none)
    folds: int = FOLDS  # 0: train on every cluster (the weights to ship)
    epochs: int = 40  # passes over the real training clusters
    real_batch: int = 8  # real clusters per step
    synth_batch: int = 8  # synthetic states per step
    synth_weight: float = 1.0  # weight of the synthetic loss against the real one
    # RankNet weight of a synthetic (blocked, free) pair against 1 for the others: the
    # generator knows exactly which fruit is in front, the lesson the real pairs have least of.
    synth_blocked_weight: float = 1.0
    # RankNet weight of a synthetic pair of two free fruit (which the picking rule orders by
    # ripeness and how much of each shows) against 1 for the others.
    synth_free_weight: float = 1.0
    occlusion_weight: float = 2.0  # a [front, back] pair, the order a gripper needs
    # A [front, back] pair whose front fruit is the less red (``reddest_first``'s measure on
    # the photo) weighs this many times ``occlusion_weight``: the pairs where "the redder
    # first" is wrong, which most real pairs do not teach (the front fruit is the redder in
    # most of them).
    paler_front_weight: float = 1.0
    ripeness_weight: float = 1.0  # a [riper, less ripe] pair
    free_weight: float = 1.0  # a (free, blocked) pair
    lr: float = 3e-4  # peak AdamW learning rate (cosine decay after a short warm-up)
    weight_decay: float = 1e-4
    freeze_bn: bool = True  # keep batch-norm statistics as trained (a few real photos a step)
    # The model's parts left as ``init`` has them, their names comma-separated (for example
    # "global_backbone" or "global_backbone,local_backbone.stem"; GLSeqNet's submodules):
    # the fine-tuning moves the rest only. "": every part is trained.
    freeze: str = ""
    crop_jitter: float = 0.08  # each crop edge moves by up to this fraction of the crop side
    box_jitter: float = 0.05  # each box edge moves by up to this fraction of the box side
    color_jitter: float = 0.2
    # Chance that a crop is defocused (a Gaussian blur of 0.3 to 1.5 % of its short side) and
    # that a stem is painted across one of its fruit: neither changes a label (a stem in front
    # does not block a fruit), so the network learns to look past both. 0: off.
    blur: float = 0.0
    stems: float = 0.0
    # Composites of real fruit per step (export.data.pastes: fruit that hang alone in the
    # fold's training photos, laid over each other with exact front and back; 0: off), and
    # the weight of their pair loss against the real clusters'.
    paste_batch: int = 0
    paste_weight: float = 1.0
    # The weight of a composite's (free, blocked) pairs, against 1 for its [front, back] ones:
    # 0 keeps only the lesson of which of two overlapping fruit is in front.
    paste_free_weight: float = 1.0
    # A folder of more photos (with their COCO file or YOLO labels) whose lone fruit are
    # pasted too; a photo of a cluster that the fold does not train on is left out. "": none.
    paste_photos: str = ""
    # Share of composites whose fruit hang the redder in front (by ``reddest_first``'s
    # measure), the rest at depths drawn apart from colour. In the real clusters the front
    # fruit is the redder in 30 of the 38 occlusion pairs; composites drawn apart from colour
    # teach that colour says nothing of depth. By that measure on the composites' own boxes
    # (300 of them), the front fruit is the redder in 47 % of pairs at 0, 72 % at 0.58, 76 %
    # at 0.8, 81 % at 0.9 and 83 % at 1 (two fruit of one colour differ by noise alone).
    paste_redder_front: float = 0.0
    # A recipe's run folder whose model each fine-tuning also follows (export.train's
    # distillation): its parts' mean of the same fold, so a fold's teacher never saw its photos.
    teacher: Path | None = None
    distill_weight: float = 0.5  # share of each loss (real and synthetic) following the teacher
    # Share of the synthetic loss that follows ``init``'s own answers on the same states (its
    # pair targets, kept frozen), so that what the fine-tuning unlearns of the generator's
    # clusters is held back: the synthetic sets are those ``init`` was trained and chosen on.
    anchor_weight: float = 0.0
    # Sides of the cluster view and of each fruit's crop, px; 0: the checkpoint's. The
    # backbones pool globally, so a checkpoint goes on at other sides (as export.train's --init).
    global_size: int = 0
    local_size: int = 0
    seed: int = 1024
    threads: int = 0  # torch threads (0: torch's default)
    val: Path | None = None  # a synthetic set scored after training (Top-1, PMR), or none


@dataclass
class RealSample:
    """A real cluster's crop, its candidates' boxes in it and its weighted pairs."""

    cluster: RealCluster
    photo: np.ndarray
    pairs: list[tuple[int, int, float]]  # (first, second, weight)


def weighted_pairs(
    c: RealCluster, cfg: TuneConfig, photo: np.ndarray | None = None
) -> list[tuple[int, int, float]]:
    """(first, second, weight) index pairs; a pair listed twice keeps its largest weight.
    With the cluster's ``photo``, an occlusion pair whose front fruit is the less red weighs
    ``cfg.paler_front_weight`` times more."""
    weigh = cfg.paler_front_weight != 1.0
    red = reddest_first(photo, c.boxes) if photo is not None and weigh else None
    out: dict[tuple[int, int], float] = {}
    for pairs, w, front in (
        (c.free_pairs, cfg.free_weight, False),
        (c.ripe_before, cfg.ripeness_weight, False),
        (c.before, cfg.occlusion_weight, True),
    ):
        for a, b in pairs:
            key = (c.index(a), c.index(b))
            pale = front and red is not None and red[key[0]] < red[key[1]]
            out[key] = max(out.get(key, 0.0), w * (cfg.paler_front_weight if pale else 1.0))
    return [(i, j, w) for (i, j), w in sorted(out.items()) if w > 0]


def jittered_view(s: RealSample, rng: np.random.Generator, jitter: float):
    """(crop, boxes in it): the cluster's crop with each edge moved by up to ``jitter`` of
    its side, kept inside the photo."""
    x1, y1, x2, y2 = (float(v) for v in s.cluster.crop)
    side = np.array([x2 - x1, y2 - y1, x2 - x1, y2 - y1])
    box = np.array([x1, y1, x2, y2]) + rng.uniform(-jitter, jitter, 4) * side
    h, w = s.photo.shape[:2]
    bx1, by1 = int(np.clip(box[0], 0, w - 2)), int(np.clip(box[1], 0, h - 2))
    bx2, by2 = int(np.clip(box[2], bx1 + 2, w)), int(np.clip(box[3], by1 + 2, h))
    return cut(s.photo, (bx1, by1, bx2, by2), s.cluster.boxes)


def real_sample(s: RealSample, pcfg: PreprocessConfig, rng: np.random.Generator, cfg: TuneConfig):
    """(global, locals, dummy ranks, global boxes) as ``collate`` takes them."""
    crop, boxes = jittered_view(s, rng, cfg.crop_jitter)
    if cfg.stems and rng.random() < cfg.stems:
        crop = paint_stem(crop, boxes[rng.integers(len(boxes))], rng)
    if cfg.blur and rng.random() < cfg.blur:
        sigma = rng.uniform(0.003, 0.015) * min(crop.shape[:2])
        crop = cv2.GaussianBlur(crop, (0, 0), sigma)
    wh = np.tile(boxes[:, 2:] - boxes[:, :2], 2)
    boxes = boxes + rng.uniform(-cfg.box_jitter, cfg.box_jitter, boxes.shape) * wh
    g, locs = crop_all(crop, boxes, pcfg)
    gbox = global_boxes(crop.shape, boxes)
    aug = Augment(box_jitter=0.0, color_jitter=cfg.color_jitter)
    g, locs, gbox = photometric(g, locs, gbox, rng, aug)
    return g, locs, np.zeros(len(boxes), np.int64), gbox


def paint_stem(crop: np.ndarray, box: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """A copy of ``crop`` with a gently curved green-grey stem drawn across the fruit ``box``
    (x1 y1 x2 y2 in the crop's pixels), 10 to 25 % of its side wide, soft-edged and mottled."""
    h, w = crop.shape[:2]
    side = float(max(box[2] - box[0], box[3] - box[1], 4.0))
    centre = (box[:2] + box[2:]) / 2 + rng.uniform(-0.3, 0.3, 2) * side
    angle = rng.uniform(0, np.pi)
    along = np.array([np.cos(angle), np.sin(angle)])
    half = rng.uniform(0.75, 1.5) * side
    bend = np.array([-along[1], along[0]]) * rng.uniform(-0.25, 0.25) * side
    t = np.linspace(-1, 1, 24)[:, None]
    pts = centre + t * half * along + (1 - t**2) * bend  # a quadratic curve through the fruit
    mask = np.zeros((h, w), np.float32)
    width = max(2, round(rng.uniform(0.1, 0.25) * side))
    cv2.polylines(mask, [np.round(pts * 4).astype(np.int32)], False, 1.0, width, cv2.LINE_AA, 2)
    alpha = cv2.GaussianBlur(mask, (0, 0), max(0.6, width / 8))[..., None]
    green = rng.uniform(100, 170)  # stems' green to grey-green: green over red over blue
    bgr = green * np.array([rng.uniform(0.4, 0.8), 1.0, rng.uniform(0.65, 0.95)])
    mottle = 1 + rng.normal(0, 0.08, (h, w, 1)).astype(np.float32)
    out = crop.astype(np.float32) * (1 - alpha) + (bgr * mottle) * alpha
    return np.clip(out, 0, 255).astype(np.uint8)


def pair_loss(scores: torch.Tensor, batch: list[RealSample]) -> torch.Tensor:
    """Weighted RankNet over each sample's annotated pairs (scores [B, N])."""
    terms, weights = [], []
    for k, s in enumerate(batch):
        for i, j, w in s.pairs:
            terms.append(F.softplus(-(scores[k, i] - scores[k, j])) * w)
            weights.append(w)
    if not terms:
        return scores.sum() * 0.0
    return torch.stack(terms).sum() / sum(weights)


def load_teacher(run: Path, part: str, pcfg: PreprocessConfig | None = None) -> GLSeqNet:
    """The weight mean of ``<run>/part-*/<part>/last.pt`` (``part`` is ``all`` or ``fold-K``):
    the model a recipe's run made from the same real clusters as the run that distils it.
    Refused where it was trained at other input sides than ``pcfg``'s: it follows the
    student's inputs."""
    files = sorted(run.glob(f"part-*/{part}/last.pt"))
    if not files:
        raise SystemExit(f"no {run}/part-*/{part}/last.pt: run the teacher's recipe first")
    model, own = mean_model(files)
    sides = (own.global_size, own.local_size)
    if pcfg is not None and sides != (pcfg.global_size, pcfg.local_size):
        raise SystemExit(
            f"{run}: the teacher was trained on {sides[0]}/{sides[1]} px inputs and would see "
            f"this fine-tuning's {pcfg.global_size}/{pcfg.local_size} px ones: a teacher at "
            "the same sides"
        )
    return frozen(model)


def frozen(model: GLSeqNet) -> GLSeqNet:
    """``model`` in eval mode with no gradients: a fixed target that a fine-tuning follows."""
    for p in model.parameters():
        p.requires_grad_(False)
    return model.eval()


def mean_model(
    files: list[Path], weights: list[float] | None = None
) -> tuple[GLSeqNet, PreprocessConfig]:
    """The model whose weights are the mean of the checkpoints ``files`` (eval mode; equal
    weights unless ``weights`` are given), and their preprocessing."""
    loaded = [load_checkpoint(f) for f in files]
    model, pcfg, _ = loaded[0]
    model.load_state_dict(
        average_states([m.state_dict() for m, _, _ in loaded], weights or [1.0] * len(files))
    )
    return model.eval(), pcfg


def freeze_batch_norm(model: torch.nn.Module) -> None:
    for m in model.modules():
        if isinstance(m, torch.nn.modules.batchnorm._BatchNorm):
            m.eval()


@torch.no_grad()
def score_views(model: GLSeqNet, pcfg: PreprocessConfig, views: list[View]) -> list[list[float]]:
    """Each view's scores, from the inputs the service builds for its decoded JPEG."""
    model.eval()
    out = []
    for v in views:
        x = model_inputs(v.image, v.boxes, pcfg, None, model.cfg.needs_boxes)
        t = {k: torch.from_numpy(a) for k, a in x.items()}
        out.append(model(t["global"], t["local"], t["mask"], t.get("boxes"))[0].float().tolist())
    return out


def options(cfg: TuneConfig) -> dict[str, str]:
    """``cfg``'s options as text, as a checkpoint's ``tune`` and ``scores.json`` record them."""
    return {k: str(v) for k, v in asdict(cfg).items()}


def trained_parameters(model: GLSeqNet, freeze: str) -> list[torch.nn.Parameter]:
    """The parameters a fine-tuning moves: all but those of the parts named in ``freeze``
    (comma-separated submodules of ``model``, such as ``local_backbone.blocks.0``), which
    stop taking gradients."""
    names = [n.strip() for n in freeze.split(",") if n.strip()]
    for name in names:
        try:
            part = model.get_submodule(name)
        except AttributeError:
            have = ", ".join(n for n, _ in model.named_children())
            raise SystemExit(f"--freeze: the model has no part {name!r} (it has {have})") from None
        for p in part.parameters():
            p.requires_grad_(False)
    return [p for p in model.parameters() if p.requires_grad]


def same_options(path: Path, ckpt: dict, cfg: TuneConfig) -> None:
    """Refuses to go on from (or to keep) the checkpoint ``ckpt`` read from ``path`` where it
    was trained with options other than ``cfg``'s (those of ``RESUMABLE`` aside)."""
    now = options(cfg)
    then = ckpt.get("tune", {})
    changed = sorted(k for k, v in then.items() if k not in RESUMABLE and now.get(k) != v)
    if changed:
        diff = ", ".join(f"{k} {then[k]} -> {now.get(k)}" for k in changed)
        raise SystemExit(
            f"{path} was trained with other options ({diff}): give the run another folder, "
            "or delete that one to train it again"
        )


class Tuner:
    """One fine-tuning of ``init`` on some real clusters (and the synthetic sets)."""

    def __init__(self, cfg: TuneConfig, train: list[RealCluster], photos, folder: Path):
        self.cfg, self.folder = cfg, folder
        self.model, self.pcfg, _ = load_checkpoint(cfg.init)
        self.pcfg = replace(
            self.pcfg,
            global_size=cfg.global_size or self.pcfg.global_size,
            local_size=cfg.local_size or self.pcfg.local_size,
        )
        self.samples = [
            RealSample(c, photos[c.photo], weighted_pairs(c, cfg, photos[c.photo])) for c in train
        ]
        self.patches: list[Patch] = []
        self.backgrounds: list[Background] = []
        if cfg.paste_batch:
            extra = Path(cfg.paste_photos) if cfg.paste_photos else None
            self.patches, self.backgrounds = paste_sources(train, photos, extra)
            if len(self.patches) < 2:
                raise SystemExit(
                    f"--paste-batch: {len(self.patches)} fruit hang alone in the training "
                    "photos, composites need two or more"
                )
        states = [st for p in cfg.synthetic for st in load_states(p)]
        self.synth = StateSet(states, self.pcfg) if states else None
        self.steps_per_epoch = math.ceil(len(self.samples) / cfg.real_batch)
        self.total = self.steps_per_epoch * cfg.epochs
        self.opt = torch.optim.AdamW(
            trained_parameters(self.model, cfg.freeze), lr=cfg.lr, weight_decay=cfg.weight_decay
        )
        warm = max(1, self.total // 20)
        self.sched = torch.optim.lr_scheduler.LambdaLR(
            self.opt,
            lambda t: min(1.0, (t + 1) / warm) * 0.5 * (1 + math.cos(math.pi * t / self.total)),
        )
        self.rng = np.random.default_rng(cfg.seed)
        self.bf16 = bf16_supported()
        self.teacher = None
        if cfg.teacher is not None:
            self.teacher = load_teacher(cfg.teacher, folder.name, self.pcfg)
        self.anchor = frozen(load_checkpoint(cfg.init)[0]) if cfg.anchor_weight else None
        self.epoch = 0
        self.history: list[dict] = []
        self._resume()

    def _resume(self) -> None:
        path = self.folder / "last.pt"
        if not path.is_file():
            return
        ckpt = torch.load(path, map_location="cpu", weights_only=False)
        same_options(path, ckpt, self.cfg)
        self.model.load_state_dict(ckpt["model"])
        self.opt.load_state_dict(ckpt["optimizer"])
        self.sched.load_state_dict(ckpt["scheduler"])
        self.rng.bit_generator.state = ckpt["rng"]
        self.epoch, self.history = ckpt["epoch"], ckpt["history"]
        log.info("%s: resumed after epoch %d", self.folder, self.epoch)

    def _save(self) -> None:
        meta = {
            "optimizer": self.opt.state_dict(),
            "scheduler": self.sched.state_dict(),
            "rng": self.rng.bit_generator.state,
            "epoch": self.epoch,
            "history": self.history,
            "tune": options(self.cfg),
            "loss": "ranknet on annotated real pairs + synthetic ranknet",
            **self._card_meta(),
        }
        save_checkpoint(self.folder / "last.pt", self.model, self.pcfg, meta)
        (self.folder / "metrics.json").write_text(json.dumps(self.history, indent=1))

    def _card_meta(self) -> dict:
        """What the model card's training and validation sections record (export.export)."""
        cfg = self.cfg
        real = [{"path": str(p), "kind": "real clusters"} for p in cfg.clusters]
        synth = [{"path": str(p), "kind": "synthetic"} for p in cfg.synthetic]
        val = self.history[-1].get("val") if self.history else None
        out = {
            "train_data": [*real, *synth],
            "real_clusters": len(self.samples),
            "augment": {
                "crop_jitter": cfg.crop_jitter,
                "box_jitter": cfg.box_jitter,
                "color_jitter": cfg.color_jitter,
                "blur": cfg.blur,
                "stems": cfg.stems,
                "paste_batch": cfg.paste_batch,
                "paste_weight": cfg.paste_weight,
                "paste_free_weight": cfg.paste_free_weight,
                "paste_photos": cfg.paste_photos,
                "paste_redder_front": cfg.paste_redder_front,
                "flip": True,
            },
            "seed": cfg.seed,
            "bf16": self.bf16,
            "init": str(cfg.init),
        }
        if cfg.val is not None and val is not None:
            out |= {"val_data": {"path": str(cfg.val), "states": val["n"]}, "val": val}
        return out

    def step(self, batch: list[RealSample]) -> tuple[float, float, float]:
        cfg = self.cfg
        self.model.train()
        if cfg.freeze_bn:
            freeze_batch_norm(self.model)
        g, loc, mask, _, boxes = collate(
            [real_sample(s, self.pcfg, self.rng, cfg) for s in batch], self.pcfg
        )
        with bf16_autocast(self.bf16):
            scores = self.model(g.contiguous(memory_format=torch.channels_last), loc, mask, boxes)
        real = self.followed(pair_loss(scores.float(), batch), scores, (g, loc, mask, boxes))
        synth = real * 0.0
        if self.synth is not None and cfg.synth_batch:
            idx = self.rng.integers(0, len(self.synth), cfg.synth_batch)
            aug = Augment(color_jitter=cfg.color_jitter)
            samples = [self.synth.sample(int(i), self.rng, aug) for i in idx]
            g, loc, mask, ranks, boxes = collate(samples, self.pcfg)
            with bf16_autocast(self.bf16):
                s = self.model(g.contiguous(memory_format=torch.channels_last), loc, mask, boxes)
            flags = blocked_tensor([self.synth.states[int(i)] for i in idx], mask.shape[1])
            weight = blocked_pair_weights(
                flags, cfg.synth_blocked_weight, both_free=cfg.synth_free_weight
            )
            synth = ranknet_loss(s.float(), ranks, mask, weight)
            synth = self.followed(synth, s, (g, loc, mask, boxes), anchor=True)
            synth = self.followed(synth, s, (g, loc, mask, boxes))
        loss = real + cfg.synth_weight * synth
        paste = real * 0.0
        if cfg.paste_batch:
            pasted = [self.composite() for _ in range(cfg.paste_batch)]
            g, loc, mask, _, boxes = collate(
                [real_sample(s, self.pcfg, self.rng, cfg) for s in pasted], self.pcfg
            )
            with bf16_autocast(self.bf16):
                s = self.model(g.contiguous(memory_format=torch.channels_last), loc, mask, boxes)
            paste = self.followed(pair_loss(s.float(), pasted), s, (g, loc, mask, boxes))
            loss = loss + cfg.paste_weight * paste
        self.opt.zero_grad(set_to_none=True)
        loss.backward()
        self.opt.step()
        self.sched.step()
        return real.item(), synth.item(), paste.item()

    def composite(self) -> RealSample:
        cluster, image = compose(
            self.patches,
            self.backgrounds,
            self.rng,
            stem=paint_stem,
            redder_front=self.cfg.paste_redder_front,
        )
        cfg = replace(self.cfg, free_weight=self.cfg.paste_free_weight)
        return RealSample(cluster, image, weighted_pairs(cluster, cfg))

    def followed(
        self, loss: torch.Tensor, scores: torch.Tensor, inputs, anchor: bool = False
    ) -> torch.Tensor:
        """``loss`` blended with the teacher's pair targets on the same inputs, its
        ``distill_weight`` of it (with ``anchor``: the anchor's, ``anchor_weight``); ``loss``
        itself where there is no such model."""
        model = self.anchor if anchor else self.teacher
        share = self.cfg.anchor_weight if anchor else self.cfg.distill_weight
        if model is None:
            return loss
        with torch.no_grad(), bf16_autocast(self.bf16):
            target = model(*inputs)
        return (1 - share) * loss + share * distill_loss(scores.float(), target.float(), inputs[2])

    def run(self) -> GLSeqNet:
        self._train()
        if self.cfg.val is not None and "val" not in self.history[-1]:
            data = StateSet(load_states(self.cfg.val), self.pcfg)
            got = evaluate_set(self.model, data, ranknet_loss, self.bf16)
            self.history[-1]["val"] = got
            log.info(
                "%s: %s Top-1 %.4f PMR %.4f",
                self.folder.name,
                self.cfg.val,
                got["top1"],
                got["pmr"],
            )
        self._save()  # also where a finished run is loaded again: the card's fields are current
        return self.model.eval()

    def _train(self) -> None:
        while self.epoch < self.cfg.epochs:
            t0 = time.perf_counter()
            perm = self.rng.permutation(len(self.samples))
            losses = []
            for k in range(self.steps_per_epoch):
                idx = perm[k * self.cfg.real_batch : (k + 1) * self.cfg.real_batch]
                losses.append(self.step([self.samples[int(i)] for i in idx]))
            self.epoch += 1
            real, synth, paste = np.mean(losses, 0)
            self.history.append(
                {
                    "epoch": self.epoch,
                    "real_loss": float(real),
                    "synth_loss": float(synth),
                    "paste_loss": float(paste),
                    "seconds": round(time.perf_counter() - t0, 1),
                }
            )
            log.info(
                "%s epoch %d: real %.4f synth %.4f paste %.4f (%.0f s)",
                self.folder.name,
                self.epoch,
                real,
                synth,
                paste,
                time.perf_counter() - t0,
            )
            self._save()


def paste_sources(
    train: list[RealCluster], photos, extra: Path | None = None
) -> tuple[list[Patch], list[Background]]:
    """(fruit to paste, backgrounds) for composites: the lone ripe fruit of each photo the
    clusters ``train`` come from and of each photo in the folder ``extra`` that holds no
    other cluster of ``photos`` (every box of a photo from the COCO file beside its images
    folder or its YOLO labels, whose classes give each fruit's ripeness), and the training
    photos with their boxes as backgrounds."""
    used = sorted({c.photo for c in train})
    clustered = {p.resolve() for p in photos} | {p.resolve() for p in used}
    found = [] if extra is None else sorted(extra.iterdir())
    more = [p for p in found if p.suffix.lower() in IMAGE_SUFFIXES and p.resolve() not in clustered]
    patches: list[Patch] = []
    backgrounds = []
    for path in [*used, *more]:
        image = photos[path] if path in photos else read_bgr(path)
        coco = path.parent.parent / "annotations.json"
        if coco.is_file():
            boxes, ripeness = coco_boxes(coco, path), None
        else:
            boxes, ripeness = yolo_labels(path, image.shape)
        patches += [
            replace(p, redness=float(reddest_first(p.bgr, [[0, 0, *p.bgr.shape[1::-1]]])[0]))
            for p in lone_fruit(image, boxes, path, ripeness)
        ]
        if path in photos:  # a training photo: no photo of ``more`` is one of ``photos``
            arr = np.array(list(boxes.values()), np.float64).reshape(-1, 4)
            backgrounds.append(Background(image, arr))
    ripe = Counter(p.ripeness for p in patches)
    log.info(
        "composites: %d lone fruit from %d photos (ripeness classes %s)",
        len(patches),
        len(used) + len(more),
        dict(sorted(ripe.items(), key=str)),
    )
    return patches, backgrounds


def tune(cfg: TuneConfig) -> dict:
    """Runs every fold (or the one run on all clusters) and writes ``scores.json``."""
    seed_everything(cfg.seed)
    if cfg.threads:
        torch.set_num_threads(cfg.threads)
    clusters = [c for path in cfg.clusters for c in load_clusters(path)]
    photos = read_photos(clusters)
    cfg.out.mkdir(parents=True, exist_ok=True)
    if cfg.folds == 0:
        folder = cfg.out / "all"
        folder.mkdir(exist_ok=True)
        Tuner(cfg, clusters, photos, folder).run()
        return {"clusters": len(clusters)}
    folds = photo_folds(clusters, cfg.folds)

    def score_fold(k: int, test: list[View]) -> list[list[float]]:
        folder = cfg.out / f"fold-{k}"
        folder.mkdir(exist_ok=True)
        done = folder / "scores.json"
        last = folder / "last.pt"
        if done.is_file() and last.is_file():  # finished: kept if trained with these options
            same_options(last, torch.load(last, map_location="cpu", weights_only=False), cfg)
        else:
            train = [c for c, f in zip(clusters, folds, strict=True) if f != k]
            tuner = Tuner(cfg, train, photos, folder)
            done.write_text(json.dumps(score_views(tuner.run(), tuner.pcfg, test)))
        return json.loads(done.read_text())

    scores = held_out_scores(views(clusters, photos), folds, score_fold)
    return write_scores(cfg, folds, scores, config=options(cfg))


def held_out_scores(test_views: list[View], folds: list[int], score_fold) -> list:
    """Each cluster's scores from ``score_fold(k, views of fold k's clusters)``, fold by fold
    (``test_views`` and ``folds``: one per cluster): every cluster scored by the model of the
    fold that never saw its photo."""
    scores: list[list[float] | None] = [None] * len(test_views)
    for k in sorted(set(folds)):
        test = [i for i, f in enumerate(folds) if f == k]
        for i, s in zip(test, score_fold(k, [test_views[i] for i in test]), strict=True):
            scores[i] = s
    return scores


def write_scores(cfg: TuneConfig, folds: list[int], scores: list, **extra) -> dict:
    """``<cfg.out>/scores.json``, what ``python -m export.real --fold-scores`` reads."""
    result = {"clusters": [str(p) for p in cfg.clusters], "folds": folds, "scores": scores, **extra}
    (cfg.out / "scores.json").write_text(json.dumps(result, indent=1))
    return result


def soup_weights(parts: int, base_share: float) -> list[float]:
    """Each of ``parts`` fine-tunings' weight in a soup, and last, where ``base_share`` is not
    0, the starting checkpoint's: that share of the mean, the parts sharing the rest."""
    if not 0.0 <= base_share < 1.0:
        raise ValueError(f"base_share {base_share}: give a share from 0 up to, not including, 1")
    return [(1.0 - base_share) / parts] * parts + ([base_share] if base_share else [])


def soup(parts: list[Path], cfg: TuneConfig, base_share: float = 0.0) -> dict:
    """The weight mean of several fine-tunings of one init (``export.average``, a "model
    soup"), each a run of ``tune`` with other options in a folder of ``parts``.

    ``base_share`` of the mean is ``cfg.init`` itself and the parts share the rest equally:
    a point on the line from the fine-tunings' mean back to the checkpoint they started
    from, which keeps more of what that checkpoint knew of the synthetic clusters.

    With ``cfg.folds`` 0 it is ``<cfg.out>/soup.pt``, from each part's ``all/last.pt``,
    scored on ``cfg.val``. Otherwise each fold's mean (of the parts' ``fold-K/last.pt``)
    scores that fold's held-out photos into ``<cfg.out>/scores.json`` as ``tune`` writes it,
    with its ``cfg.val`` figures beside."""
    weights = soup_weights(len(parts), base_share)
    cfg.out.mkdir(parents=True, exist_ok=True)
    base = [cfg.init] if base_share else []
    if cfg.folds == 0:
        checkpoints = [p / "all" / "last.pt" for p in parts] + base
        # the card describes the fine-tuning (its data, its augmentation), not the base
        averaged = average_checkpoints(checkpoints, weights, cfg.out / "soup.pt", cfg.val, 0)
        return {"soup": str(cfg.out / "soup.pt"), "val": averaged.get("val")}
    clusters = [c for path in cfg.clusters for c in load_clusters(path)]
    folds = photo_folds(clusters, cfg.folds)
    val: list[dict] = []
    val_set: list[StateSet] = []  # read once, at the first fold

    def score_fold(k: int, test: list[View]) -> list[list[float]]:
        model, pcfg = mean_model([p / f"fold-{k}" / "last.pt" for p in parts] + base, weights)
        if cfg.val is not None:
            if not val_set:
                val_set.append(StateSet(load_states(cfg.val), pcfg))
            got = evaluate_set(model.eval(), val_set[0], ranknet_loss, False)
            val.append({"fold": k, "top1": got["top1"], "pmr": got["pmr"], "n": got["n"]})
            log.info("soup fold-%d: %s Top-1 %.4f PMR %.4f", k, cfg.val, got["top1"], got["pmr"])
        return score_views(model, pcfg, test)

    scores = held_out_scores(views(clusters), folds, score_fold)
    return write_scores(
        cfg, folds, scores, soup_of=[str(p) for p in parts], base_share=base_share, val=val
    )


def parse_args(argv: list[str] | None = None) -> TuneConfig:
    """The command line as a TuneConfig; an option not given keeps the dataclass default."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--init", type=Path, required=True)
    p.add_argument("--clusters", type=Path, nargs="+", required=True)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--synthetic", type=Path, nargs="*", default=[])
    p.add_argument("--freeze-bn", action=argparse.BooleanOptionalAction, default=None)
    p.add_argument("--val", type=Path, default=None)
    p.add_argument("--teacher", type=Path, default=None)
    skip = {"init", "clusters", "out", "synthetic", "freeze_bn", "val", "teacher"}
    for f in fields(TuneConfig):
        if f.name not in skip:
            p.add_argument("--" + f.name.replace("_", "-"), type=type(f.default), default=None)
    args = vars(p.parse_args(argv))
    given = {k: v for k, v in args.items() if v is not None}
    defaults = {f.name: f.default for f in fields(TuneConfig) if f.default is not MISSING}
    return TuneConfig(**(defaults | given))


def main(argv: list[str] | None = None) -> None:
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(message)s")
    cfg = parse_args(argv)
    result = tune(cfg)
    log.info("done: %s", cfg.out)
    if "scores" in result:
        log.info(
            "python -m export.real --clusters %s --fold-scores %s/scores.json",
            " ".join(result["clusters"]),
            cfg.out,
        )


if __name__ == "__main__":
    main()
