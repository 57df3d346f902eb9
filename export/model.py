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
        )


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

    def __init__(self, cfg: GLSeqNetConfig):
        super().__init__()
        w = cfg.widths
        self.stem = nn.Sequential(conv_bn(3, w[0], 3, 1), nn.LeakyReLU(cfg.negative_slope, True))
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


class GLSeqNet(nn.Module):
    """Scores [B, N] for a global view [B, 3, G, G] and N fruit crops [B, N, 3, L, L].

    ``mask`` [B, N] (1 real, 0 padding) marks padded candidate slots; their scores are set to
    ``PAD_SCORE`` so they sort last. Candidates are scored independently given the global
    feature, so permuting the candidates permutes the scores.

    Ablations (``cfg.streams``): "local" scores each crop alone, without the global view;
    "global" never looks at the crops and pools the global feature map inside each fruit's
    box instead (``boxes`` [B, N, 4], 0..1 of the global view, is then required).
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
            self.local_backbone = Backbone(self.cfg)
        self.dropout = nn.Dropout(self.cfg.dropout)
        single = self.cfg.streams == "local" or self.cfg.fusion == "sum"
        self.head = nn.Sequential(
            nn.Linear(d if single else 2 * d, self.cfg.head_hidden),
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
        if streams == "global":
            if boxes is None:
                raise ValueError("a global-stream-only model needs the boxes")
            fmap = self.global_backbone.feature_map(global_img)
            g = fmap.float().mean((-2, -1))
            fused = self._fuse(g.unsqueeze(1).expand(-1, n, -1), roi_mean(fmap, boxes))
        elif streams == "local":
            fused = self._local(local_imgs, mask, b, n)
        else:
            g = self.global_backbone(global_img)  # [B, D]
            loc = self._local(local_imgs, mask, b, n)
            fused = self._fuse(g.unsqueeze(1).expand(-1, n, -1).to(loc.dtype), loc)
        scores = self.head(self.dropout(fused)).squeeze(-1)  # [B, N]
        return scores.masked_fill(mask <= 0, self.PAD_SCORE)

    def _fuse(self, g: torch.Tensor, loc: torch.Tensor) -> torch.Tensor:
        g = g.to(loc.dtype)
        return g + loc if self.cfg.fusion == "sum" else torch.cat([g, loc], dim=-1)

    def _local(self, local_imgs: torch.Tensor, mask: torch.Tensor, b: int, n: int):
        flat = local_imgs.flatten(0, 1)  # [B*N, 3, L, L]
        if self.training:
            # Padding never reaches the batch-norm statistics.
            keep = mask.flatten() > 0
            feats = flat.new_zeros(b * n, self.cfg.feature_dim)
            feats[keep] = self.local_backbone(flat[keep]).to(feats.dtype)
            return feats.view(b, n, -1)  # [B, N, D]
        return self.local_backbone(flat).view(b, n, -1)  # [B, N, D]
