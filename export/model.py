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
        return self.pool(self.blocks(self.stem(x))).flatten(1)


class GLSeqNet(nn.Module):
    """Scores [B, N] for a global view [B, 3, G, G] and N fruit crops [B, N, 3, L, L].

    ``mask`` [B, N] (1 real, 0 padding) marks padded candidate slots; their scores are set to
    ``PAD_SCORE`` so they sort last. Candidates are scored independently given the global
    feature, so permuting the candidates permutes the scores.
    """

    PAD_SCORE = -1.0e4

    def __init__(self, cfg: GLSeqNetConfig | None = None):
        super().__init__()
        self.cfg = cfg or GLSeqNetConfig()
        d = self.cfg.feature_dim
        self.global_backbone = Backbone(self.cfg)
        self.local_backbone = Backbone(self.cfg)
        self.dropout = nn.Dropout(self.cfg.dropout)
        self.head = nn.Sequential(
            nn.Linear(2 * d, self.cfg.head_hidden),
            nn.LeakyReLU(self.cfg.negative_slope, True),
            nn.Linear(self.cfg.head_hidden, 1),
        )

    def forward(
        self, global_img: torch.Tensor, local_imgs: torch.Tensor, mask: torch.Tensor
    ) -> torch.Tensor:
        b, n = local_imgs.shape[:2]
        g = self.global_backbone(global_img)  # [B, D]
        flat = local_imgs.flatten(0, 1)  # [B*N, 3, L, L]
        if self.training:
            # Padding never reaches the batch-norm statistics.
            keep = mask.flatten() > 0
            feats = flat.new_zeros(b * n, g.shape[1])
            feats[keep] = self.local_backbone(flat[keep]).to(feats.dtype)
            loc = feats.view(b, n, -1)  # [B, N, D]
        else:
            loc = self.local_backbone(flat).view(b, n, -1)  # [B, N, D]
        fused = torch.cat([g.unsqueeze(1).expand(-1, n, -1).to(loc.dtype), loc], dim=-1)
        scores = self.head(self.dropout(fused)).squeeze(-1)  # [B, N]
        return scores.masked_fill(mask <= 0, self.PAD_SCORE)
