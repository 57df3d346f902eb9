"""The front/back study (export.experiments.frontback): its inputs, labels and symmetry."""

from __future__ import annotations

import numpy as np
import torch

from export.experiments.frontback import SIZE, PairNet, pair_input, shared, synthetic_pairs


def test_swapping_the_two_fruit_flips_the_answer_exactly():
    torch.manual_seed(0)
    model = PairNet().eval()
    x = torch.randn(4, 5, SIZE, SIZE)
    swapped = torch.cat([x[:, :3], x[:, 4:5], x[:, 3:4]], 1)
    with torch.no_grad():
        assert torch.allclose(model(x), -model(swapped), atol=1e-5)


def test_pair_input_marks_each_box_where_it_lies():
    image = np.zeros((200, 300, 3), np.uint8)
    a, b = (40.0, 50.0, 120.0, 130.0), (100.0, 60.0, 200.0, 160.0)
    x = pair_input(image, a, b)
    assert x.shape == (5, SIZE, SIZE)
    # the union spans x 40..200: a's ellipse lies left of b's
    cols = np.arange(SIZE)
    centre_a = (x[3].sum(0) * cols).sum() / x[3].sum()
    centre_b = (x[4].sum(0) * cols).sum() / x[4].sum()
    assert centre_a < SIZE / 2 < centre_b
    assert shared(a, b) > 0 and shared(a, (300.0, 0.0, 310.0, 10.0)) == 0


def test_synthetic_pairs_say_which_fruit_the_scene_puts_nearer(tiny_dataset):
    import json

    x, y = synthetic_pairs([tiny_dataset])
    assert len(x) == len(y) > 0 and set(np.unique(y)) <= {0.0, 1.0}
    # counted again from the scenes: overlapping boxes, the first nearer where y is 1
    want = []
    for cid in json.loads((tiny_dataset / "dataset.json").read_text())["clusters"]:
        ann = json.loads((tiny_dataset / cid / "annotations.json").read_text())
        depth = {f["id"]: f["depth"] for f in ann["scene"]["fruits"]}
        for st in ann["states"]:
            fr = st["fruits"]
            for i in range(len(fr)):
                for j in range(i + 1, len(fr)):
                    da, db = depth[fr[i]["id"]], depth[fr[j]["id"]]
                    if da != db and shared(fr[i]["box"], fr[j]["box"]) >= 0.05:
                        want.append(float(da < db))
    assert y.tolist() == want
