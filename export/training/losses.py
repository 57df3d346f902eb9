"""Ranking losses of section 2.3.2, masked so that padded candidate slots never count.

Tensors: ``scores`` [B, N] (higher = pick earlier), ``ranks`` [B, N] (1 = pick first; any
value in padded slots), ``mask`` [B, N] (1 real, 0 padding).

Rank to gain: in a list of L real fruit, the fruit ranked r has gain ``g = L - r``, so the
first pick has gain L - 1 and the last 0. RankNet only uses the sign of gain differences;
ListNet and MSE use the gains themselves.

Beyond the paper: ListMLE (the likelihood of the annotated order under a Plackett-Luce
model of the scores) and LambdaLoss (RankNet's pairs, each weighted by how much swapping the
pair would change the NDCG of the current predicted order, so the first picks count most).
"""

from __future__ import annotations

import torch
import torch.nn.functional as F


def gains_from_ranks(ranks: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    valid = mask > 0
    n_real = valid.sum(dim=1, keepdim=True)
    return torch.where(valid, (n_real - ranks).to(torch.float32), torch.zeros_like(ranks).float())


def real_pairs(mask: torch.Tensor) -> torch.Tensor:
    """[B, N, N]: True for each pair i < j of real fruit (``mask`` [B, N], 1 real)."""
    valid = mask > 0
    n = valid.shape[1]
    upper = torch.triu(torch.ones(n, n, dtype=torch.bool, device=mask.device), diagonal=1)
    return valid.unsqueeze(2) & valid.unsqueeze(1) & upper


def blocked_pair_weights(
    blocked: torch.Tensor, weight: float, both_blocked: float = 1.0, both_free: float = 1.0
) -> torch.Tensor:
    """[B, N, N] pair weights: ``weight`` for a (blocked, free) pair, ``both_blocked`` for a
    pair of two blocked fruit, ``both_free`` for a pair of two free ones, 1 for any other.

    ``blocked`` [B, N]: 1 blocked, 0 free, -1 not known (such a fruit's pairs weigh 1)."""
    b, f = blocked == 1, blocked == 0
    mixed = (b.unsqueeze(2) & f.unsqueeze(1)) | (f.unsqueeze(2) & b.unsqueeze(1))
    two = b.unsqueeze(2) & b.unsqueeze(1)
    free = f.unsqueeze(2) & f.unsqueeze(1)
    return (
        1.0
        + (weight - 1.0) * mixed.float()
        + (both_blocked - 1.0) * two.float()
        + (both_free - 1.0) * free.float()
    )


def ranknet_loss(
    scores: torch.Tensor,
    ranks: torch.Tensor,
    mask: torch.Tensor,
    pair_weight: torch.Tensor | None = None,
) -> torch.Tensor:
    """Mean of log(1 + exp(-y_ij (s_i - s_j))) over pairs i < j of real fruit with g_i != g_j;
    weighted by ``pair_weight`` [B, N, N] where given (see ``blocked_pair_weights``)."""
    g = gains_from_ranks(ranks, mask)
    s = scores.float()
    dg = g.unsqueeze(2) - g.unsqueeze(1)  # [B, N, N]
    pairs = real_pairs(mask) & (dg != 0)
    if not pairs.any():
        return s.sum() * 0.0
    ds = s.unsqueeze(2) - s.unsqueeze(1)
    per_pair = F.softplus(-torch.sign(dg) * ds)
    if pair_weight is None:
        return per_pair[pairs].mean()
    w = pair_weight[pairs]
    return (per_pair[pairs] * w).sum() / w.sum()


def distill_loss(scores: torch.Tensor, teacher: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """RankNet with a teacher's soft pair targets: over every pair i < j of real fruit, the
    cross-entropy between sigmoid(t_i - t_j) and sigmoid(s_i - s_j), less the teacher's own
    entropy (so a student that copies the teacher's order and margins scores 0)."""
    s, t = scores.float(), teacher.float()
    pairs = real_pairs(mask)
    if not pairs.any():
        return s.sum() * 0.0
    ds = (s.unsqueeze(2) - s.unsqueeze(1))[pairs]
    dt = (t.unsqueeze(2) - t.unsqueeze(1))[pairs]
    q = torch.sigmoid(dt)
    student = F.binary_cross_entropy_with_logits(ds, q, reduction="none")
    own = F.binary_cross_entropy_with_logits(dt, q, reduction="none")
    return (student - own).mean()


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


def listmle_loss(scores: torch.Tensor, ranks: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Mean over lists of -log P(annotated order | scores) under Plackett-Luce."""
    valid = mask > 0
    big = torch.iinfo(torch.int32).max
    order = torch.argsort(ranks.masked_fill(~valid, big), dim=1, stable=True)
    s = torch.gather(scores.float(), 1, order)
    v = torch.gather(valid, 1, order)
    s = s.masked_fill(~v, torch.finfo(torch.float32).min)
    # log of the sum of exp over the fruit still unpicked at each position (suffix sums)
    tail = torch.logcumsumexp(s.flip(1), dim=1).flip(1)
    per_pos = (tail - s).masked_fill(~v, 0.0)
    keep = valid.any(dim=1)
    return per_pos.sum(dim=1)[keep].mean()


def lambda_loss(scores: torch.Tensor, ranks: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Pairwise logistic loss weighted by |delta NDCG| of swapping the pair (LambdaRank);
    a weighted mean within each list, then the mean over lists.

    Gains 2^g - 1, discounts 1 / log2(1 + position) with positions taken from the current
    scores (no gradient through the weights), normalized by each list's ideal DCG."""
    g = gains_from_ranks(ranks, mask)
    s = scores.float()
    valid = mask > 0
    n = s.shape[1]
    with torch.no_grad():
        masked = s.masked_fill(~valid, torch.finfo(torch.float32).min)
        pos = torch.argsort(torch.argsort(masked, dim=1, descending=True), dim=1) + 1
        disc = 1.0 / torch.log2(1.0 + pos.float())
        gain = (2.0**g - 1.0) * valid
        ideal_disc = 1.0 / torch.log2(2.0 + torch.arange(n, dtype=torch.float32))
        ideal = (torch.sort(gain, dim=1, descending=True).values * ideal_disc).sum(1)
        weight = (gain.unsqueeze(2) - gain.unsqueeze(1)).abs() * (
            disc.unsqueeze(2) - disc.unsqueeze(1)
        ).abs()
        weight = weight / ideal.clamp_min(1e-9).view(-1, 1, 1)
    dg = g.unsqueeze(2) - g.unsqueeze(1)
    pairs = real_pairs(mask) & (dg != 0)
    if not pairs.any():
        return s.sum() * 0.0
    ds = s.unsqueeze(2) - s.unsqueeze(1)
    weight = weight * pairs
    per_list = (F.softplus(-torch.sign(dg) * ds) * weight).sum((1, 2))
    norm = weight.sum((1, 2))
    keep = norm > 0
    if not keep.any():  # only pairs the current order already has at equal discount
        return F.softplus(-torch.sign(dg) * ds)[pairs].mean()
    return (per_list[keep] / norm[keep]).mean()


LOSSES = {
    "ranknet": ranknet_loss,
    "listnet": listnet_loss,
    "mse": mse_loss,
    "listmle": listmle_loss,
    "lambda": lambda_loss,
}
