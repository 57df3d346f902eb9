"""Ranking losses against hand-computed values; padding never counts."""

from __future__ import annotations

import math

import pytest
import torch

from export.training.losses import LOSSES, gains_from_ranks, listnet_loss, mse_loss, ranknet_loss

SCORES = torch.tensor([[2.0, 1.0, 0.0]])
RANKS = torch.tensor([[1, 2, 3]])
MASK = torch.ones(1, 3)


def _softplus(x: float) -> float:
    return math.log1p(math.exp(x))


def test_gains_are_list_length_minus_rank():
    ranks = torch.tensor([[2, 1, 3, 7]])
    mask = torch.tensor([[1.0, 1.0, 1.0, 0.0]])
    assert gains_from_ranks(ranks, mask).tolist() == [[1.0, 2.0, 0.0, 0.0]]


def test_ranknet_matches_hand_computed_value():
    want = (2 * _softplus(-1.0) + _softplus(-2.0)) / 3
    assert ranknet_loss(SCORES, RANKS, MASK).item() == pytest.approx(want, rel=1e-6)


def test_ranknet_punishes_a_reversed_order_more():
    reversed_scores = SCORES.flip(1)
    want = (2 * _softplus(1.0) + _softplus(2.0)) / 3
    got = ranknet_loss(reversed_scores, RANKS, MASK).item()
    assert got == pytest.approx(want, rel=1e-6)
    assert got > ranknet_loss(SCORES, RANKS, MASK).item()


def test_listnet_matches_manual_softmax_cross_entropy():
    s = [0.5, -1.0, 2.0]
    ranks = [2, 3, 1]
    gains = [3 - r for r in ranks]
    q = [math.exp(x) / sum(math.exp(y) for y in gains) for x in gains]
    log_p = [x - math.log(sum(math.exp(y) for y in s)) for x in s]
    want = -sum(qi * lp for qi, lp in zip(q, log_p, strict=True))
    got = listnet_loss(torch.tensor([s]), torch.tensor([ranks]), MASK).item()
    assert got == pytest.approx(want, rel=1e-6)


def test_mse_matches_manual():
    s = [0.5, -1.0, 2.0]
    ranks = [2, 3, 1]
    want = sum((x - (3 - r)) ** 2 for x, r in zip(s, ranks, strict=True)) / 3
    got = mse_loss(torch.tensor([s]), torch.tensor([ranks]), MASK).item()
    assert got == pytest.approx(want, rel=1e-6)


@pytest.mark.parametrize("name", sorted(LOSSES))
def test_padded_slots_do_not_change_the_loss(name):
    fn = LOSSES[name]
    base = fn(SCORES, RANKS, MASK)
    for pad_score, pad_rank in ((37.0, 1), (-5.0, 9), (0.0, 0)):
        scores = torch.tensor([[2.0, 1.0, 0.0, pad_score]])
        ranks = torch.tensor([[1, 2, 3, pad_rank]])
        mask = torch.tensor([[1.0, 1.0, 1.0, 0.0]])
        assert fn(scores, ranks, mask).item() == pytest.approx(base.item(), rel=1e-6)


@pytest.mark.parametrize("name", sorted(LOSSES))
def test_batch_loss_ignores_a_padded_second_list_row(name):
    """A batch of two lists, one padded: each real pair or item counts the same."""
    fn = LOSSES[name]
    scores = torch.tensor([[2.0, 1.0, 0.0], [0.3, -0.7, 99.0]])
    ranks = torch.tensor([[1, 2, 3], [2, 1, 5]])
    mask = torch.tensor([[1.0, 1.0, 1.0], [1.0, 1.0, 0.0]])
    unpadded_second = fn(scores[1:, :2], ranks[1:, :2], mask[1:, :2])
    first = fn(scores[:1], ranks[:1], mask[:1])
    got = fn(scores, ranks, mask).item()
    if name == "ranknet":  # mean over pairs: 3 + 1
        want = (3 * first.item() + unpadded_second.item()) / 4
    elif name in ("listnet", "listmle", "lambda"):  # mean over lists
        want = (first.item() + unpadded_second.item()) / 2
    else:  # mean over real fruit: 3 + 2
        want = (3 * first.item() + 2 * unpadded_second.item()) / 5
    assert got == pytest.approx(want, rel=1e-6)


def test_single_real_fruit_gives_zero_ranknet_and_still_backpropagates():
    scores = torch.tensor([[0.3, 9.0]], requires_grad=True)
    ranks = torch.tensor([[1, 0]])
    mask = torch.tensor([[1.0, 0.0]])
    loss = ranknet_loss(scores, ranks, mask)
    assert loss.item() == 0.0
    loss.backward()
    assert scores.grad is not None
    assert torch.all(scores.grad == 0)


def test_single_real_fruit_gives_zero_listnet():
    scores = torch.tensor([[0.3, 9.0]], requires_grad=True)
    loss = listnet_loss(scores, torch.tensor([[1, 0]]), torch.tensor([[1.0, 0.0]]))
    assert loss.item() == pytest.approx(0.0, abs=1e-6)
    loss.backward()
    assert torch.isfinite(scores.grad).all()


def test_ranknet_gradient_pushes_the_first_pick_up():
    scores = torch.zeros(1, 3, requires_grad=True)
    ranknet_loss(scores, RANKS, MASK).backward()
    # Descending the gradient raises rank 1, lowers rank 3.
    assert scores.grad[0, 0] < 0 < scores.grad[0, 2]


def test_distillation_is_zero_on_the_teachers_scores_and_grows_with_disagreement():
    from export.training.losses import distill_loss

    teacher = torch.tensor([[3.0, 1.0, -2.0, 0.0]])
    mask = torch.tensor([[1.0, 1.0, 1.0, 0.0]])
    assert distill_loss(teacher.clone(), teacher, mask).item() == pytest.approx(0.0, abs=1e-6)
    flat = distill_loss(torch.zeros(1, 4), teacher, mask).item()
    reversed_ = distill_loss(-teacher, teacher, mask).item()
    assert 0 < flat < reversed_
    # the padded slot's score is free: changing it changes nothing
    moved = teacher.clone()
    moved[0, 3] = 50.0
    assert distill_loss(moved, teacher, mask).item() == pytest.approx(0.0, abs=1e-6)


def test_distillation_gradient_moves_the_student_toward_the_teachers_order():
    from export.training.losses import distill_loss

    teacher = torch.tensor([[2.0, 0.0]])
    student = torch.tensor([[0.0, 1.0]], requires_grad=True)
    distill_loss(student, teacher, torch.ones(1, 2)).backward()
    assert student.grad is not None
    assert student.grad[0, 0] < 0 < student.grad[0, 1]  # descent raises fruit 0, lowers 1
