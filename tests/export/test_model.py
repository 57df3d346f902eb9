"""GL-SeqNet: output shape, masking, permutation equivariance and batch-norm hygiene."""

from __future__ import annotations

import pytest
import torch

from export.training.model import GLSeqNet, GLSeqNetConfig

G, L = 48, 32  # small views: the backbones are fully convolutional


def _inputs(b: int, n: int, seed: int = 0):
    gen = torch.Generator().manual_seed(seed)
    return (
        torch.randn(b, 3, G, G, generator=gen),
        torch.randn(b, n, 3, L, L, generator=gen),
        torch.ones(b, n),
    )


@pytest.fixture(scope="module")
def model() -> GLSeqNet:
    torch.manual_seed(0)
    return GLSeqNet().eval()


@pytest.mark.parametrize(("b", "n"), [(1, 1), (2, 5), (1, 12), (3, 12)])
def test_forward_returns_one_score_per_candidate(model, b, n):
    with torch.no_grad():
        scores = model(*_inputs(b, n))
    assert scores.shape == (b, n)
    assert torch.isfinite(scores).all()


def test_masked_slots_get_pad_score_and_leave_real_scores_alone(model):
    g, loc, _ = _inputs(2, 3)
    junk = 50 * torch.randn(2, 2, 3, L, L)
    padded = torch.cat([loc, junk], dim=1)
    mask = torch.tensor([[1, 1, 1, 0, 0], [1, 1, 1, 0, 0]], dtype=torch.float32)
    with torch.no_grad():
        ref = model(g, loc, torch.ones(2, 3))
        out = model(g, padded, mask)
    assert torch.all(out[:, 3:] == GLSeqNet.PAD_SCORE)
    torch.testing.assert_close(out[:, :3], ref, atol=1e-5, rtol=0)
    # Padded slots sort last.
    assert out.argsort(dim=1, descending=True)[:, :3].sort(dim=1).values.tolist() == [
        [0, 1, 2],
        [0, 1, 2],
    ]


def test_permuting_candidates_permutes_scores(model):
    g, loc, mask = _inputs(2, 7, seed=3)
    perm = torch.tensor([4, 0, 6, 2, 1, 5, 3])
    with torch.no_grad():
        ref = model(g, loc, mask)
        out = model(g, loc[:, perm], mask[:, perm])
    torch.testing.assert_close(out, ref[:, perm], atol=1e-5, rtol=0)
    assert not torch.allclose(ref, ref[:, perm])  # the check would notice a wrong order


def test_train_mode_padding_does_not_change_real_scores():
    torch.manual_seed(0)
    net = GLSeqNet(GLSeqNetConfig(dropout=0.0)).train()
    g, loc, mask = _inputs(1, 3, seed=5)
    junk = 100 * torch.randn(1, 2, 3, L, L) + 30
    padded = torch.cat([loc, junk], dim=1)
    pmask = torch.tensor([[1, 1, 1, 0, 0]], dtype=torch.float32)
    with torch.no_grad():
        ref = net(g, loc, mask)
        out = net(g, padded, pmask)
    torch.testing.assert_close(out[:, :3], ref, atol=1e-5, rtol=1e-5)
    assert torch.all(out[:, 3:] == GLSeqNet.PAD_SCORE)


def test_train_mode_padding_content_does_not_leak_into_batch_statistics():
    torch.manual_seed(0)
    net = GLSeqNet(GLSeqNetConfig(dropout=0.0)).train()
    g, loc, _ = _inputs(2, 4, seed=7)
    mask = torch.tensor([[1, 1, 1, 1], [1, 1, 0, 0]], dtype=torch.float32)
    zero_pad = loc.clone()
    zero_pad[1, 2:] = 0
    junk_pad = loc.clone()
    junk_pad[1, 2:] = 100 * torch.randn(2, 3, L, L) - 40
    with torch.no_grad():
        a = net(g, zero_pad, mask)
        b = net(g, junk_pad, mask)
    real = mask > 0
    torch.testing.assert_close(a[real], b[real], atol=1e-5, rtol=1e-5)
