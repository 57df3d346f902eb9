"""ListMLE / LambdaLoss, the single-stream and sum-fusion ablations, roi_mean, global_boxes."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from export.training.losses import LOSSES, lambda_loss, listmle_loss
from export.training.model import GLSeqNet, GLSeqNetConfig, roi_mean
from service.runtime.preprocess import crop_global, global_boxes

G, L = 48, 32


def test_new_losses_are_registered():
    assert LOSSES["listmle"] is listmle_loss
    assert LOSSES["lambda"] is lambda_loss


def test_listmle_matches_hand_computed_plackett_luce_nll():
    s = [0.5, -1.0, 2.0, 0.3]
    ranks = [2, 4, 1, 3]
    ordered = [x for _, x in sorted(zip(ranks, s, strict=True))]
    want = sum(
        math.log(sum(math.exp(y) for y in ordered[i:])) - ordered[i] for i in range(len(ordered))
    )
    got = listmle_loss(torch.tensor([s]), torch.tensor([ranks]), torch.ones(1, 4)).item()
    assert got == pytest.approx(want, rel=1e-6)


@pytest.mark.parametrize("fn", [listmle_loss, lambda_loss])
def test_annotated_order_scores_lower_than_reversed(fn):
    ranks = torch.tensor([[2, 4, 1, 3, 5]])
    mask = torch.ones(1, 5)
    right = -ranks.float()  # highest score for rank 1
    wrong = ranks.float()
    assert fn(right, ranks, mask).item() < fn(wrong, ranks, mask).item()


@pytest.mark.parametrize("fn", [listmle_loss, lambda_loss])
def test_gradient_pushes_the_first_pick_up(fn):
    ranks = torch.tensor([[3, 1, 4, 2]])  # the first pick is at index 1
    scores = torch.tensor([[1.0, 0.0, 0.5, -0.5]], requires_grad=True)
    fn(scores, ranks, torch.ones(1, 4)).backward()
    assert scores.grad[0, 1] < 0  # gradient descent raises its score


def test_lambda_loss_counts_a_mistake_at_the_top_more_than_at_the_bottom():
    ranks = torch.tensor([[1, 2, 3, 4, 5]])
    mask = torch.ones(1, 5)
    for base in ([5.0, 4.0, 3.0, 2.0, 1.0], [1.0, 0.8, 0.6, 0.4, 0.2]):
        top = torch.tensor([base])
        top[0, [0, 1]] = top[0, [1, 0]]
        bottom = torch.tensor([base])
        bottom[0, [3, 4]] = bottom[0, [4, 3]]
        assert lambda_loss(top, ranks, mask).item() > lambda_loss(bottom, ranks, mask).item()


def _inputs(b: int, n: int, seed: int = 0):
    gen = torch.Generator().manual_seed(seed)
    return (
        torch.randn(b, 3, G, G, generator=gen),
        torch.randn(b, n, 3, L, L, generator=gen),
        torch.ones(b, n),
        torch.tensor([[0.1, 0.1, 0.4, 0.5], [0.5, 0.2, 0.9, 0.6], [0.0, 0.6, 0.3, 1.0]])
        .repeat(b, 1, 1)[:, :n]
        .contiguous(),
    )


def _net(**kw) -> GLSeqNet:
    torch.manual_seed(0)
    return GLSeqNet(GLSeqNetConfig(**kw)).eval()


def test_local_model_ignores_the_global_view():
    net = _net(streams="local")
    g, loc, mask, _ = _inputs(2, 3)
    with torch.no_grad():
        a = net(g, loc, mask)
        b = net(torch.randn_like(g) * 5, loc, mask)
        c = net(g, torch.randn_like(loc), mask)
    assert a.shape == (2, 3)
    torch.testing.assert_close(a, b, atol=0, rtol=0)
    assert not torch.allclose(a, c)  # it does look at the crops


def test_global_model_needs_boxes():
    net = _net(streams="global")
    g, loc, mask, _ = _inputs(1, 3)
    with pytest.raises(ValueError):
        net(g, loc, mask)


@pytest.mark.parametrize("fusion", ["concat", "sum"])
def test_global_model_ignores_the_crops_and_uses_the_boxes(fusion):
    net = _net(streams="global", fusion=fusion)
    g, loc, mask, boxes = _inputs(2, 3)
    with torch.no_grad():
        a = net(g, loc, mask, boxes)
        b = net(g, torch.randn_like(loc) * 5, mask, boxes)
        c = net(g, loc, mask, boxes.flip(1))
    assert a.shape == (2, 3)
    torch.testing.assert_close(a, b, atol=0, rtol=0)
    torch.testing.assert_close(c, a.flip(1), atol=1e-5, rtol=0)  # the boxes pick the scores
    assert not torch.allclose(a, c)


ABLATIONS = [("both", "concat"), ("both", "sum"), ("global", "concat"), ("global", "sum")]


@pytest.mark.parametrize(("streams", "fusion"), [*ABLATIONS, ("local", "sum")])
def test_every_ablation_scores_and_pads(streams, fusion):
    net = _net(streams=streams, fusion=fusion)
    g, loc, _, boxes = _inputs(2, 3, seed=4)
    mask = torch.tensor([[1.0, 1.0, 0.0], [1.0, 0.0, 0.0]])
    with torch.no_grad():
        out = net(g, loc, mask, boxes)
    assert out.shape == (2, 3)
    assert torch.isfinite(out).all()
    assert torch.all(out[mask == 0] == GLSeqNet.PAD_SCORE)
    assert torch.all(out[mask > 0] != GLSeqNet.PAD_SCORE)


@pytest.mark.parametrize("kw", [{"streams": "neither"}, {"fusion": "product"}, {"streams": ""}])
def test_invalid_ablation_raises(kw):
    with pytest.raises(ValueError):
        GLSeqNet(GLSeqNetConfig(**kw))


@pytest.mark.parametrize(("streams", "fusion"), [("global", "sum"), ("local", "concat")])
def test_config_round_trips_streams_and_fusion(streams, fusion):
    cfg = GLSeqNetConfig(streams=streams, fusion=fusion)
    assert GLSeqNetConfig.from_dict(cfg.to_dict()) == cfg


def test_config_from_an_older_checkpoint_defaults_to_the_paper_model():
    d = GLSeqNetConfig().to_dict()
    del d["streams"], d["fusion"]
    cfg = GLSeqNetConfig.from_dict(d)
    assert (cfg.streams, cfg.fusion) == ("both", "concat")


def test_roi_mean_averages_the_cells_whose_centres_lie_in_the_box():
    h, w = 4, 6
    cells = torch.arange(h * w, dtype=torch.float32).view(h, w)
    fmap = torch.stack([cells, -2 * cells]).unsqueeze(0)  # [1, 2, h, w]
    boxes = [(0.0, 0.0, 1.0, 1.0), (0.1, 0.2, 0.5, 0.7), (0.55, 0.0, 0.95, 0.4)]
    got = roi_mean(fmap, torch.tensor([boxes]))
    assert got.shape == (1, 3, 2)
    for i, (x1, y1, x2, y2) in enumerate(boxes):
        inside = [
            cells[r, c].item()
            for r in range(h)
            for c in range(w)
            if x1 <= (c + 0.5) / w <= x2 and y1 <= (r + 0.5) / h <= y2
        ]
        assert inside, "each box here holds at least one cell centre"
        want = sum(inside) / len(inside)
        assert got[0, i].tolist() == pytest.approx([want, -2 * want], rel=1e-6)


def test_roi_mean_of_a_box_smaller_than_a_cell_is_the_cell_holding_its_centre():
    h, w = 4, 4
    cells = torch.arange(h * w, dtype=torch.float32).view(1, 1, h, w)
    box = torch.tensor([[[0.30, 0.55, 0.32, 0.57]]])  # centre (0.31, 0.56): column 1, row 2
    assert roi_mean(cells, box)[0, 0, 0].item() == cells[0, 0, 2, 1].item()


@pytest.mark.parametrize(
    ("shape", "box", "cluster_box"),
    [
        ((200, 400), (100, 40, 300, 120), None),
        ((400, 200), (20, 250, 120, 390), None),
        ((151, 401), (0, 0, 60, 151), None),
        ((300, 500), (150, 100, 260, 140), (100, 50, 400, 250)),
    ],
)
def test_global_boxes_land_on_the_pixels_of_crop_global(shape, box, cluster_box):
    size = 112
    image = np.zeros((*shape, 3), dtype=np.uint8)
    x1, y1, x2, y2 = box
    image[y1:y2, x1:x2] = 255
    patch = crop_global(image, size, cluster_box)
    ys, xs = np.nonzero(patch[..., 0] > 127)
    white = np.array([xs.min(), ys.min(), xs.max() + 1, ys.max() + 1], dtype=np.float32)
    frac = global_boxes(shape, [box], cluster_box)
    assert frac.shape == (1, 4)
    np.testing.assert_allclose(frac[0] * size, white, atol=1.5)
