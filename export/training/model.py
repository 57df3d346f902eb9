"""GL-SeqNet (section 2.3.1): a global stream, a local stream, fusion by concatenation, a head.

Both backbones are a 3x3 stem and four cascaded residual blocks (two 3x3 conv + BN +
LeakyReLU each, a 1x1 projection on the skip where the width or stride changes), widths
16, 16, 32, 64, 64 and strides 1, 1, 1, 2, 2, then global average pooling to D = 64.
At 56/56, 112/56 and 224/56 this costs 0.730, 1.095 and 2.554 GMAC for one global and five
local images (``python -m export.flops``), against the paper's 0.734, 1.100 and 2.567 G.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
from torch import nn


@dataclass
class GLSeqNetConfig:
    widths: tuple[int, ...] = (16, 16, 32, 64, 64)  # stem width, then each block's width
    strides: tuple[int, ...] = (1, 1, 2, 2)  # stride of each residual block
    head_hidden: int = 64  # hidden units of the ranking head
    dropout: float = 0.2  # dropout before the ranking head, as in the paper
    negative_slope: float = 0.1  # LeakyReLU slope
    streams: str = "both"  # "both" (the paper's), or an ablation: "global" or "local" only
    fusion: str = "concat"  # "concat" (the paper's) or "sum" of the two stream features
    # Past the paper (all off reproduces it); each needs the fruit boxes as a model input.
    local_mask: bool = False  # a 4th local channel marks the target fruit's box in its crop
    geometry: bool = False  # box position, size and overlap with the other boxes as features
    attention: int = 0  # candidate self-attention layers: a fruit's score sees its neighbours
    crop_margin: float = 0.15  # the preprocessing's box margin (where the box lies in a crop)

    @property
    def feature_dim(self) -> int:
        return self.widths[-1]

    def to_dict(self) -> dict:
        return {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}

    @classmethod
    def from_dict(cls, d: dict) -> GLSeqNetConfig:
        return cls(
            widths=tuple(d["widths"]),
            strides=tuple(d["strides"]),
            head_hidden=int(d["head_hidden"]),
            dropout=float(d["dropout"]),
            negative_slope=float(d["negative_slope"]),
            streams=str(d.get("streams", "both")),
            fusion=str(d.get("fusion", "concat")),
            local_mask=bool(d.get("local_mask", False)),
            geometry=bool(d.get("geometry", False)),
            attention=int(d.get("attention", 0)),
            crop_margin=float(d.get("crop_margin", 0.15)),
        )

    @property
    def needs_boxes(self) -> bool:
        """Whether the model takes the fruit boxes (fractions of the global view) as input."""
        return self.streams == "global" or self.local_mask or self.geometry or self.attention > 0


def conv_bn(cin: int, cout: int, k: int, stride: int) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(cin, cout, k, stride, k // 2, bias=False), nn.BatchNorm2d(cout))


class ResidualBlock(nn.Module):
    def __init__(self, cin: int, cout: int, stride: int, slope: float):
        super().__init__()
        self.conv1 = conv_bn(cin, cout, 3, stride)
        self.conv2 = conv_bn(cout, cout, 3, 1)
        self.act = nn.LeakyReLU(slope, inplace=True)
        self.skip = conv_bn(cin, cout, 1, stride) if (cin != cout or stride != 1) else nn.Identity()

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self.act(self.conv1(x))
        y = self.conv2(y)
        return self.act(y + self.skip(x))


class Backbone(nn.Module):
    """[M, 3, H, W] -> [M, D]."""

    def __init__(self, cfg: GLSeqNetConfig, in_channels: int = 3):
        super().__init__()
        w = cfg.widths
        self.stem = nn.Sequential(
            conv_bn(in_channels, w[0], 3, 1), nn.LeakyReLU(cfg.negative_slope, True)
        )
        self.blocks = nn.Sequential(
            *[
                ResidualBlock(w[i], w[i + 1], s, cfg.negative_slope)
                for i, s in enumerate(cfg.strides)
            ]
        )
        self.pool = nn.AdaptiveAvgPool2d(1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.pool(self.feature_map(x)).flatten(1)

    def feature_map(self, x: torch.Tensor) -> torch.Tensor:
        return self.blocks(self.stem(x))


def roi_mean(fmap: torch.Tensor, boxes: torch.Tensor) -> torch.Tensor:
    """Mean of ``fmap`` [B, D, h, w] over each box [B, N, 4] (0..1 of the map) -> [B, N, D].

    A cell counts when its centre lies in the box; a box smaller than a cell takes the cell
    that holds its centre."""
    h, w = fmap.shape[-2:]
    ys = (torch.arange(h, device=fmap.device, dtype=torch.float32) + 0.5) / h
    xs = (torch.arange(w, device=fmap.device, dtype=torch.float32) + 0.5) / w
    b = boxes.float()
    inx = (xs >= b[..., 0:1]) & (xs <= b[..., 2:3])  # [B, N, w]
    iny = (ys >= b[..., 1:2]) & (ys <= b[..., 3:4])  # [B, N, h]
    cx = ((b[..., 0] + b[..., 2]) / 2 * w).long().clamp(0, w - 1)
    cy = ((b[..., 1] + b[..., 3]) / 2 * h).long().clamp(0, h - 1)
    inx = inx | torch.nn.functional.one_hot(cx, w).bool()
    iny = iny | torch.nn.functional.one_hot(cy, h).bool()
    cells = (iny.unsqueeze(-1) & inx.unsqueeze(-2)).float()  # [B, N, h, w]
    cells = cells / cells.sum((-2, -1), keepdim=True)
    return torch.einsum("bnhw,bdhw->bnd", cells, fmap.float())


def _needed(boxes: torch.Tensor | None) -> torch.Tensor:
    """The boxes, for the parts of the model that need them (``cfg.needs_boxes``)."""
    if boxes is None:
        raise ValueError("this model needs the fruit boxes")
    return boxes


def crop_box_mask(boxes: torch.Tensor, size: int, margin: float) -> torch.Tensor:
    """Where each fruit's own box lies in its local crop: [B, N, 4] -> [B, N, 1, L, L] of 0/1.

    The crop is the square of side max(w, h) * (1 + 2 * margin) centred on the box
    (``service.runtime.preprocess.crop_fruit``), so the box fills the crop's centre, its longer side
    1 / (1 + 2 * margin) of the crop's; the box's aspect is all the mask needs."""
    b = boxes.float()
    w = (b[..., 2] - b[..., 0]).clamp(min=1e-6)
    h = (b[..., 3] - b[..., 1]).clamp(min=1e-6)
    side = torch.maximum(w, h) * (1 + 2 * margin)
    half_w, half_h = w / side / 2, h / side / 2  # [B, N], fractions of the crop
    grid = (torch.arange(size, device=b.device, dtype=torch.float32) + 0.5) / size - 0.5
    inx = grid.abs() <= half_w.unsqueeze(-1)  # [B, N, L]
    iny = grid.abs() <= half_h.unsqueeze(-1)
    return (iny.unsqueeze(-1) & inx.unsqueeze(-2)).float().unsqueeze(2)


def _intersections(b: torch.Tensor) -> torch.Tensor:
    """Pairwise intersection areas [B, N, N] of boxes [B, N, 4]."""
    ix = torch.minimum(b[..., None, 2], b[..., None, :, 2]) - torch.maximum(
        b[..., None, 0], b[..., None, :, 0]
    )
    iy = torch.minimum(b[..., None, 3], b[..., None, :, 3]) - torch.maximum(
        b[..., None, 1], b[..., None, :, 1]
    )
    return ix.clamp(min=0) * iy.clamp(min=0)


GEOMETRY_FEATURES = 8
PAIR_FEATURES = 5


def box_geometry(boxes: torch.Tensor, mask: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Per-fruit features [B, N, 8] and pairwise features [B, N, N, 5] of the boxes.

    Per fruit: centre, size, log area relative to the largest box, and how much of the box
    the other boxes overlap (in sum and the most by one) and how much of the others it
    overlaps. Per pair (i, j): the share of i's box inside j's, of j's inside i's, the
    offset of j's centre from i's in i's sizes, and the log area ratio. Padded slots
    (``mask`` 0) overlap nothing."""
    b = boxes.float()
    real = (mask > 0).float()
    w = (b[..., 2] - b[..., 0]).clamp(min=1e-4)
    h = (b[..., 3] - b[..., 1]).clamp(min=1e-4)
    area = w * h  # [B, N]
    cx, cy = (b[..., 0] + b[..., 2]) / 2, (b[..., 1] + b[..., 3]) / 2
    eye = torch.eye(b.shape[1], device=b.device, dtype=b.dtype)
    pair_real = real.unsqueeze(-1) * real.unsqueeze(-2) * (1 - eye)
    inter = _intersections(b) * pair_real  # [B, N, N]
    in_other = inter / area.unsqueeze(-1)  # share of i's box inside j's
    other_in = inter / area.unsqueeze(-2)  # share of j's box inside i's
    largest = (area * real).amax(-1, keepdim=True).clamp(min=1e-4)
    per_fruit = torch.stack(
        [
            cx,
            cy,
            w,
            h,
            torch.log(area / largest),
            in_other.sum(-1).clamp(max=2.0),
            in_other.amax(-1),
            other_in.sum(-1).clamp(max=2.0),
        ],
        -1,
    )
    dx = (cx.unsqueeze(-2) - cx.unsqueeze(-1)) / w.unsqueeze(-1)
    dy = (cy.unsqueeze(-2) - cy.unsqueeze(-1)) / h.unsqueeze(-1)
    ratio = torch.log(area.unsqueeze(-2) / area.unsqueeze(-1))
    pairs = torch.stack(
        [in_other, other_in, dx.clamp(-4, 4), dy.clamp(-4, 4), ratio.clamp(-4, 4)], -1
    )
    return per_fruit * real.unsqueeze(-1), pairs * pair_real.unsqueeze(-1)


class CandidateAttention(nn.Module):
    """One self-attention layer over a cluster's candidates, [B, N, D] -> [B, N, D].

    Permutation-equivariant: no positions, only the candidates' features and a learnt bias
    per head from the pair's box geometry, so "the fruit in front of me" can lower a score.
    Padded candidates are never attended to."""

    def __init__(self, dim: int, heads: int, slope: float):
        super().__init__()
        self.heads = heads
        self.qkv = nn.Linear(dim, 3 * dim)
        self.pair_bias = nn.Linear(PAIR_FEATURES, heads)
        self.out = nn.Linear(dim, dim)
        self.norm1 = nn.LayerNorm(dim)
        self.norm2 = nn.LayerNorm(dim)
        self.ffn = nn.Sequential(
            nn.Linear(dim, 2 * dim), nn.LeakyReLU(slope, True), nn.Linear(2 * dim, dim)
        )

    def start_as_identity(self) -> None:
        """Zero what each residual branch adds, so a layer put on a trained model leaves its
        scores as they were until training moves it."""
        last = self.ffn[2]
        assert isinstance(last, nn.Linear)
        for layer in (self.out, last):
            nn.init.zeros_(layer.weight)
            nn.init.zeros_(layer.bias)

    def forward(self, x: torch.Tensor, pairs: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        b, n, d = x.shape
        hd = d // self.heads
        q, k, v = self.qkv(self.norm1(x)).view(b, n, 3, self.heads, hd).permute(2, 0, 3, 1, 4)
        logits = q @ k.transpose(-1, -2) / hd**0.5  # [B, H, N, N]
        logits = logits + self.pair_bias(pairs.to(x.dtype)).permute(0, 3, 1, 2)
        logits = logits + ((mask[:, None, None, :] <= 0).to(logits.dtype) * -1e4)
        att = torch.softmax(logits.float(), -1).to(v.dtype)
        y = (att @ v).transpose(1, 2).reshape(b, n, d)
        x = x + self.out(y)
        return x + self.ffn(self.norm2(x))


class GLSeqNet(nn.Module):
    """Scores [B, N] for a global view [B, 3, G, G] and N fruit crops [B, N, 3, L, L].

    ``mask`` [B, N] (1 real, 0 padding) marks padded candidate slots; their scores are set to
    ``PAD_SCORE`` so they sort last. Permuting the candidates permutes the scores.

    The paper's model scores each candidate independently given the global feature. Past
    it (each needs ``boxes`` [B, N, 4], 0..1 of the global view): ``cfg.local_mask`` adds a
    channel marking the target's box to its crop, so a neighbour's colour filling the crop
    is told apart from the target; ``cfg.geometry`` adds box position, size and overlap;
    ``cfg.attention`` lets each candidate's feature attend to the others'.

    Ablations (``cfg.streams``): "local" scores each crop alone, without the global view;
    "global" never looks at the crops and pools the global feature map inside each fruit's
    box instead.
    ``cfg.fusion="sum"`` adds the two features instead of concatenating them.
    """

    PAD_SCORE = -1.0e4

    def __init__(self, cfg: GLSeqNetConfig | None = None):
        super().__init__()
        self.cfg = cfg or GLSeqNetConfig()
        d = self.cfg.feature_dim
        if self.cfg.streams not in ("both", "global", "local"):
            raise ValueError(f"streams must be both, global or local, not {self.cfg.streams!r}")
        if self.cfg.fusion not in ("concat", "sum"):
            raise ValueError(f"fusion must be concat or sum, not {self.cfg.fusion!r}")
        if self.cfg.streams != "local":
            self.global_backbone = Backbone(self.cfg)
        if self.cfg.streams != "global":
            self.local_backbone = Backbone(self.cfg, 3 + int(self.cfg.local_mask))
        self.dropout = nn.Dropout(self.cfg.dropout)
        single = self.cfg.streams == "local" or self.cfg.fusion == "sum"
        width = d if single else 2 * d
        if self.cfg.geometry:
            self.geometry = nn.Sequential(
                nn.Linear(GEOMETRY_FEATURES, d), nn.LeakyReLU(self.cfg.negative_slope, True)
            )
            width += d
        if self.cfg.attention:
            self.project = nn.Linear(width, 2 * d)
            width = 2 * d
            self.attention = nn.ModuleList(
                CandidateAttention(width, 4, self.cfg.negative_slope)
                for _ in range(self.cfg.attention)
            )
        self.head = nn.Sequential(
            nn.Linear(width, self.cfg.head_hidden),
            nn.LeakyReLU(self.cfg.negative_slope, True),
            nn.Linear(self.cfg.head_hidden, 1),
        )

    def forward(
        self,
        global_img: torch.Tensor,
        local_imgs: torch.Tensor,
        mask: torch.Tensor,
        boxes: torch.Tensor | None = None,
    ) -> torch.Tensor:
        b, n = local_imgs.shape[:2]
        streams = self.cfg.streams
        if self.cfg.local_mask:
            target = crop_box_mask(_needed(boxes), int(local_imgs.shape[-1]), self.cfg.crop_margin)
            local_imgs = torch.cat([local_imgs, (2 * target - 1).to(local_imgs.dtype)], 2)
        if streams == "global":
            fmap = self.global_backbone.feature_map(global_img)
            g = fmap.float().mean((-2, -1))
            fused = self._fuse(g.unsqueeze(1).expand(-1, n, -1), roi_mean(fmap, _needed(boxes)))
        elif streams == "local":
            fused = self._local(local_imgs, mask, b, n)
        else:
            g = self.global_backbone(global_img)  # [B, D]
            loc = self._local(local_imgs, mask, b, n)
            fused = self._fuse(g.unsqueeze(1).expand(-1, n, -1).to(loc.dtype), loc)
        if self.cfg.geometry or self.cfg.attention:
            per_fruit, pairs = box_geometry(_needed(boxes), mask)
            if self.cfg.geometry:
                geo = self.geometry(per_fruit.to(fused.dtype)).to(fused.dtype)
                fused = torch.cat([fused, geo], -1)  # [B, N, W]
            if self.cfg.attention:
                fused = self.project(fused)
                for layer in self.attention:
                    fused = layer(fused, pairs, mask)
        scores = self.head(self.dropout(fused)).squeeze(-1)  # [B, N]
        return scores.masked_fill(mask <= 0, self.PAD_SCORE)

    def _fuse(self, g: torch.Tensor, loc: torch.Tensor) -> torch.Tensor:
        g = g.to(loc.dtype)
        return g + loc if self.cfg.fusion == "sum" else torch.cat([g, loc], dim=-1)

    def _local(self, local_imgs: torch.Tensor, mask: torch.Tensor, b: int, n: int):
        flat = local_imgs.flatten(0, 1)  # [B*N, C, L, L]
        if self.training:
            # Padding never reaches the batch-norm statistics.
            keep = mask.flatten() > 0
            feats = flat.new_zeros(b * n, self.cfg.feature_dim)
            feats[keep] = self.local_backbone(flat[keep]).to(feats.dtype)
            return feats.view(b, n, -1)  # [B, N, D]
        return self.local_backbone(flat).view(b, n, -1)  # [B, N, D]
