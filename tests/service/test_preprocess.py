"""The one crop / resize / normalize shared by training, export, evaluation and the service."""

from __future__ import annotations

import json

import numpy as np
import pytest

from service.runtime.decode import MIN_FRUIT_SIDE, frame_cluster, grown_union
from service.runtime.preprocess import (
    PreprocessConfig,
    crop_all,
    crop_fruit,
    crop_global,
    normalize,
    prepare,
)


def _noise_image(h: int = 120, w: int = 160) -> np.ndarray:
    return np.random.default_rng(0).integers(30, 255, (h, w, 3), dtype=np.uint8)


def test_crop_all_returns_global_and_local_patch_shapes():
    cfg = PreprocessConfig(global_size=64, local_size=40)
    boxes = [[10, 10, 50, 60], [70, 20, 100, 40], [0, 0, 160, 120]]
    g, locs = crop_all(_noise_image(), boxes, cfg)
    assert g.shape == (64, 64, 3) and g.dtype == np.uint8
    assert locs.shape == (3, 40, 40, 3) and locs.dtype == np.uint8


def test_crop_all_with_no_boxes_gives_empty_locals():
    g, locs = crop_all(_noise_image(), [], PreprocessConfig())
    assert g.shape == (112, 112, 3)
    assert locs.shape == (0, 56, 56, 3)


def test_box_partly_outside_the_image_is_padded_black():
    image = np.full((100, 100, 3), 255, np.uint8)
    # A 40 px box centred on the left edge: its left half lies outside the image.
    crop = crop_fruit(image, [-20, 30, 20, 70], size=56, margin=0.0)
    assert crop.shape == (56, 56, 3)
    assert np.all(crop[:, :24] == 0)
    assert np.all(crop[:, 32:] == 255)


def test_box_fully_outside_the_image_is_all_black():
    image = np.full((100, 100, 3), 255, np.uint8)
    crop = crop_fruit(image, [300, 300, 340, 340], size=32, margin=0.15)
    assert crop.shape == (32, 32, 3)
    assert not crop.any()


def test_global_view_letterboxes_a_wide_image_with_black_bars():
    image = np.full((100, 200, 3), 200, np.uint8)
    g = crop_global(image, 64)
    assert g.shape == (64, 64, 3)
    assert np.all(g[:14] == 0) and np.all(g[-14:] == 0)  # a quarter above and below
    assert np.all(g[18:46] == 200)


def test_normalize_gives_float32_nchw_in_rgb_order():
    blue_bgr = np.zeros((2, 8, 8, 3), np.uint8)
    blue_bgr[..., 0] = 255
    x = normalize(blue_bgr, PreprocessConfig())
    assert x.dtype == np.float32
    assert x.shape == (2, 3, 8, 8)
    assert x.flags["C_CONTIGUOUS"]
    per_channel = x.mean(axis=(0, 2, 3))
    assert int(np.argmax(per_channel)) == 2  # blue is the last RGB channel


def test_normalize_keeps_bgr_order_when_asked():
    blue_bgr = np.zeros((8, 8, 3), np.uint8)
    blue_bgr[..., 0] = 255
    x = normalize(blue_bgr, PreprocessConfig(channel_order="BGR"))
    assert x.shape == (3, 8, 8)
    assert int(np.argmax(x.mean(axis=(1, 2)))) == 0


def test_normalize_applies_mean_and_std_on_the_0_1_scale():
    cfg = PreprocessConfig()
    gray = np.full((4, 4, 3), 128, np.uint8)
    x = normalize(gray, cfg)
    want = (128 / 255 - np.array(cfg.mean)) / np.array(cfg.std)
    np.testing.assert_allclose(x.mean(axis=(1, 2)), want, rtol=1e-5)


@pytest.mark.parametrize("order", ["RGB", "BGR"])
def test_normalize_gives_exactly_the_values_the_shipped_model_was_trained_on(order):
    """The per-plane normalize must match converting the whole array and then normalizing,
    bit for bit (the shipped weights were trained on inputs made that way)."""
    cfg = PreprocessConfig(channel_order=order)
    patches = np.random.default_rng(5).integers(0, 256, (3, 9, 7, 3), dtype=np.uint8)
    x = patches.astype(np.float32)
    x = x[..., ::-1] if order == "RGB" else x
    mean = np.asarray(cfg.mean, np.float32) * 255.0
    want = np.moveaxis((x - mean) * (1.0 / (np.asarray(cfg.std, np.float32) * 255.0)), -1, -3)
    assert np.array_equal(normalize(patches, cfg), want)
    assert np.array_equal(normalize(patches[0], cfg), want[0])


def test_prepare_adds_the_batch_axis():
    cfg = PreprocessConfig(global_size=32, local_size=16)
    g, loc = prepare(_noise_image(), [[10, 10, 50, 60], [70, 20, 100, 40]], cfg)
    assert g.shape == (1, 3, 32, 32) and g.dtype == np.float32
    assert loc.shape == (1, 2, 3, 16, 16) and loc.dtype == np.float32


def test_preprocess_config_round_trips_through_json():
    cfg = PreprocessConfig(
        global_size=224,
        local_size=48,
        box_margin=0.3,
        mean=(0.1, 0.2, 0.3),
        std=(0.4, 0.5, 0.6),
        channel_order="BGR",
    )
    back = PreprocessConfig.from_dict(json.loads(json.dumps(cfg.to_dict())))
    assert back == cfg
    assert PreprocessConfig.from_dict(PreprocessConfig().to_dict()) == PreprocessConfig()


def test_training_uses_the_service_preprocessing():
    import export.train
    import service.runtime.preprocess

    assert export.train.crop_all is service.runtime.preprocess.crop_all
    assert export.train.normalize is service.runtime.preprocess.normalize
    assert export.train.PreprocessConfig is service.runtime.preprocess.PreprocessConfig


def test_grown_union_adds_the_margin_of_the_clusters_own_width_and_height():
    boxes = [[100, 200, 180, 260], [160, 240, 300, 300]]  # union 200 x 100
    assert grown_union(boxes, 0.15).tolist() == [70.0, 185.0, 330.0, 315.0]


def test_camera_frame_is_framed_around_its_fruit_clipped_to_the_image():
    """80 px fruit in a 4000 x 3000 frame: the cluster box is their grown union; at the
    frame's edge it stops at the image."""
    boxes = [[1000, 1000, 1080, 1080], [1070, 1010, 1150, 1090]]
    assert frame_cluster(boxes, 4000, 3000, 0.15).tolist() == [977.5, 986.5, 1172.5, 1103.5]
    at_edge = [[0, 2940, 80, 3000], [70, 2920, 150, 3000]]
    assert frame_cluster(at_edge, 4000, 3000, 0.15).tolist() == [0.0, 2908.0, 172.5, 3000.0]


def test_cluster_photo_is_not_framed():
    """A fruit box of 5 % of the image's longer side or more: the whole image, as before
    (every training image's largest fruit is over 0.11 of its longer side)."""
    side = MIN_FRUIT_SIDE * 4000
    assert frame_cluster([[10, 10, 10 + side, 50], [900, 900, 940, 940]], 4000, 3000, 0.15) is None
    assert frame_cluster([[10, 10, 10 + side - 1, 50]], 4000, 3000, 0.15) is not None
    assert frame_cluster([[40, 60, 160, 150]], 400, 300, 0.15) is None  # a 30 % fruit
