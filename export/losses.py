"""Ranking losses of section 2.3.2, masked so that padded candidate slots never count.

Tensors: ``scores`` [B, N] (higher = pick earlier), ``ranks`` [B, N] (1 = pick first; any
value in padded slots), ``mask`` [B, N] (1 real, 0 padding).

Rank to gain: in a list of L real fruit, the fruit ranked r has gain ``g = L - r``, so the
first pick has gain L - 1 and the last 0. RankNet only uses the sign of gain differences;
ListNet and MSE use the gains themselves.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F


def gains_from_ranks(ranks: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    valid = mask > 0
    n_real = valid.sum(dim=1, keepdim=True)
    return torch.where(valid, (n_real - ranks).to(torch.float32), torch.zeros_like(ranks).float())


def ranknet_loss(scores: torch.Tensor, ranks: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Mean of log(1 + exp(-y_ij (s_i - s_j))) over pairs i < j of real fruit with g_i != g_j."""
    g = gains_from_ranks(ranks, mask)
    s = scores.float()
    valid = mask > 0
    n = s.shape[1]
    upper = torch.triu(torch.ones(n, n, dtype=torch.bool, device=s.device), diagonal=1)
    dg = g.unsqueeze(2) - g.unsqueeze(1)  # [B, N, N]
    pairs = valid.unsqueeze(2) & valid.unsqueeze(1) & upper & (dg != 0)
    if not pairs.any():
        return s.sum() * 0.0
    ds = s.unsqueeze(2) - s.unsqueeze(1)
    return F.softplus(-torch.sign(dg) * ds)[pairs].mean()


def listnet_loss(scores: torch.Tensor, ranks: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Mean over lists of the cross-entropy between softmax(gains) and softmax(scores)."""
    g = gains_from_ranks(ranks, mask)
    valid = mask > 0
    neg = torch.finfo(torch.float32).min
    q = torch.softmax(g.masked_fill(~valid, neg), dim=1)
    log_p = torch.log_softmax(scores.float().masked_fill(~valid, neg), dim=1)
    per_list = -(q * log_p.masked_fill(~valid, 0.0)).sum(dim=1)
    return per_list[valid.any(dim=1)].mean()


def mse_loss(scores: torch.Tensor, ranks: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Mean squared error between scores and gains over real fruit."""
    g = gains_from_ranks(ranks, mask)
    valid = mask > 0
    return ((scores.float() - g) ** 2)[valid].mean()


LOSSES = {"ranknet": ranknet_loss, "listnet": listnet_loss, "mse": mse_loss}
