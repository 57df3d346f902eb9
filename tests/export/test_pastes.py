"""Composites of real fruit (export.data.pastes) and the fine-tuning that mixes them in."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from export.data.pastes import Background, Patch, compose, lone_fruit, skin_share

# Pure BGR colours, one per pasted fruit, so that a pixel tells which fruit it shows (where
# two meet, their blend is none of them).
HUES = [(0, 0, 255), (0, 255, 0), (255, 0, 0)]


# What lies around a fruit in its photo, never pasted: white, which no blend of the fruit's
# colours with each other or with the grey background makes.
CORNER = (255, 255, 255)


def disc(colour, w: int = 40, h: int = 40, corner=CORNER) -> np.ndarray:
    out = np.empty((h, w, 3), np.uint8)
    out[:] = corner
    yy, xx = np.mgrid[0:h, 0:w]
    inside = ((xx + 0.5 - w / 2) / (w / 2)) ** 2 + ((yy + 0.5 - h / 2) / (h / 2)) ** 2 <= 1
    out[inside] = colour
    return out


def owner(image: np.ndarray) -> np.ndarray:
    """Per pixel, the index of the HUES colour it shows (len(HUES) for CORNER), -1 for the
    grey background and the dark rim where a fruit's soft edge meets what lies behind it."""
    px = image.astype(np.float64)
    norm = np.linalg.norm(px, axis=-1, keepdims=True).clip(1e-6)
    ref = np.array(HUES, np.float64)
    ref /= np.linalg.norm(ref, axis=-1, keepdims=True)
    sim = (px / norm) @ ref.T  # [H, W, K]
    grey = (px.std(-1) < 20) | (px.max(-1) < 40) | (sim.max(-1) < 0.98)
    return np.where(px.min(-1) > 170, len(HUES), np.where(grey, -1, sim.argmax(-1)))


def iou(a, b) -> float:
    w = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
    h = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - w * h
    return w * h / union


def test_lone_fruit_keeps_round_fruit_that_no_other_box_touches():
    photo = np.full((200, 300, 3), 90, np.uint8)
    boxes = {
        "r1": (20.0, 20.0, 60.0, 60.0),  # alone: kept
        "r2": (100.0, 20.0, 140.0, 60.0),  # touched by r3
        "r3": (130.0, 40.0, 170.0, 80.0),
        "r4": (0.0, 120.0, 40.0, 160.0),  # on the photo's edge: may be cut
        "r5": (200.0, 120.0, 240.0, 160.0),  # a leaf fills it
        "r6": (60.0, 150.0, 140.0, 175.0),  # long and flat: not a whole fruit
        "g1": (250.0, 20.0, 290.0, 60.0),  # green: not a candidate
    }
    for fid, (x1, y1, x2, y2) in boxes.items():
        colour = (40, 160, 60) if fid in ("r5", "g1") else (40, 40, 210)
        photo[int(y1) : int(y2), int(x1) : int(x2)] = disc(colour, int(x2 - x1), int(y2 - y1))
    got = lone_fruit(photo, boxes)
    assert len(got) == 1 and got[0].bgr.shape == (40, 40, 3)
    assert skin_share(got[0].bgr) > 0.9 and skin_share(disc((40, 160, 60))) < 0.1


def test_a_composites_labels_are_what_its_pixels_show():
    shapes = [(52, 38), (38, 52), (44, 44)]  # wide, tall, round
    patches = [Patch(disc(c, w, h)) for c, (w, h) in zip(HUES, shapes, strict=True)]
    grey = [Background(np.full((600, 600, 3), 128, np.uint8), np.zeros((0, 4)))]
    rng = np.random.default_rng(3)
    pairs = 0
    for k in range(40):
        cluster, image = compose(patches, grey, rng, blur=0.0)
        assert image.shape[:2] == (cluster.crop[3], cluster.crop[2])
        assert cluster.first_in and not cluster.first_in & cluster.blocked.keys()
        who = owner(image)
        assert not (who == len(HUES)).any(), f"composite {k}: a crop's corner shows"
        regions = {}  # colour -> the box around its pixels
        for c in set(np.unique(who)) - {-1, len(HUES)}:
            ys, xs = np.nonzero(who == c)
            if len(xs):
                regions[c] = np.array([xs.min(), ys.min(), xs.max() + 1, ys.max() + 1])
        colour = {}
        for fid, box in zip(cluster.ids, cluster.boxes, strict=True):
            # a box is its fruit's visible part: the box around one colour's pixels
            c = max(regions, key=lambda c: iou(regions[c], box))
            assert iou(regions[c], box) > 0.8, f"composite {k}: {fid} {box}"
            colour[fid] = c
        assert len(set(colour.values())) == len(colour)
        yy, xx = np.mgrid[0 : image.shape[0], 0 : image.shape[1]] + 0.5
        for fid in cluster.first_in:
            # a free fruit shows (nearly) whole: its colour fills its outline, bar a sliver
            x1, y1, x2, y2 = cluster.boxes[cluster.index(fid)]
            ax, ay = (x2 - x1) / 2 - 2, (y2 - y1) / 2 - 2
            inner = ((xx - (x1 + x2) / 2) / ax) ** 2 + ((yy - (y1 + y2) / 2) / ay) ** 2 <= 1
            assert (who[inner] == colour[fid]).mean() > 0.9, f"composite {k}: {fid} covered"
        for front, back in cluster.before:
            assert front in cluster.blocked[back]
            # the fruit behind is cut where the one in front meets it: the two touch
            f = np.argwhere(who == colour[front])
            b = np.argwhere(who == colour[back])
            gap = np.abs(f[::7, None, :] - b[None, ::7, :]).max(-1).min()
            assert gap <= 8, f"composite {k}: {front} is not in front of {back}"
            pairs += 1
    assert pairs >= 20  # composites hold occlusion pairs, the lesson they are for


def test_a_composites_ripeness_pairs_put_the_riper_of_two_free_fruit_first():
    # Three fruit of classes 2 (fully ripe), 1 (half-ripe) and unknown: a pair only where
    # both are free and both classes are known, the riper first.
    ripeness = [2, 1, None]
    patches = [Patch(disc(c), ripeness=r) for c, r in zip(HUES, ripeness, strict=True)]
    grey = [Background(np.full((600, 600, 3), 128, np.uint8), np.zeros((0, 4)))]
    rng = np.random.default_rng(5)
    pairs = 0
    for _ in range(40):
        cluster, image = compose(patches, grey, rng, blur=0.0)
        who = owner(image)
        cls = {}  # id -> the class of the fruit whose colour fills its box
        for fid, (x1, y1, x2, y2) in zip(cluster.ids, cluster.boxes, strict=True):
            inner = who[int(y1) : int(y2), int(x1) : int(x2)]
            cls[fid] = ripeness[int(np.bincount(inner[inner >= 0]).argmax())]
        want = {
            (a, b)
            for a in cluster.first_in
            for b in cluster.first_in
            if cls[a] is not None and cls[b] is not None and cls[a] > cls[b]
        }
        assert set(cluster.ripe_before) == want
        pairs += len(want)
    assert pairs >= 5  # the two known fruit are both free often enough to teach colour


def test_composites_hung_by_colour_put_the_redder_fruit_in_front():
    # Three fruit of redness 3, 2, 1: hung by colour, every occlusion pair's front fruit is
    # the redder; drawn apart from colour, some are not.
    patches = [Patch(disc(c), redness=float(3 - k)) for k, c in enumerate(HUES)]
    grey = [Background(np.full((600, 600, 3), 128, np.uint8), np.zeros((0, 4)))]

    def fronts(redder_front: float) -> list[bool]:
        rng, out = np.random.default_rng(3), []
        for _ in range(40):
            cluster, image = compose(patches, grey, rng, blur=0.0, redder_front=redder_front)
            who, colour = owner(image), {}
            # a fruit's colour: the most of its box that is no colour of a fruit in front of
            # it (a crescent's box holds much of the fruit that hides the rest of it)
            while len(colour) < len(cluster.ids):
                for fid, (x1, y1, x2, y2) in zip(cluster.ids, cluster.boxes, strict=True):
                    ahead = cluster.blocked.get(fid, ())
                    if fid in colour or any(f not in colour for f in ahead):
                        continue
                    inner = who[int(y1) : int(y2), int(x1) : int(x2)].ravel()
                    keep = (inner >= 0) & ~np.isin(inner, [colour[f] for f in ahead])
                    colour[fid] = int(np.bincount(inner[keep]).argmax())
            red = {fid: patches[k].redness for fid, k in colour.items()}
            out += [red[front] > red[back] for front, back in cluster.before]
        return out

    by_colour, apart = fronts(1.0), fronts(0.0)
    assert len(by_colour) >= 10 and all(by_colour)
    assert len(apart) >= 10 and not all(apart)


def test_yolo_classes_give_each_numbered_box_its_class(tmp_path):
    import cv2

    from export.annotate import yolo_labels

    (tmp_path / "images").mkdir()
    (tmp_path / "labels").mkdir()
    cv2.imwrite(str(tmp_path / "images" / "a.jpg"), np.zeros((100, 200, 3), np.uint8))
    lines = ["2 0.1 0.1 0.1 0.1", "0 0.5 0.5 0.1 0.1", "1 0.8 0.5 0.1 0.2", ""]
    (tmp_path / "labels" / "a.txt").write_text("\n".join(lines))
    photo = tmp_path / "images" / "a.jpg"
    boxes, classes = yolo_labels(photo)
    assert classes == {"r1": 2, "g1": 0, "r2": 1}
    assert boxes["r2"] == (150.0, 40.0, 170.0, 60.0)
    assert yolo_labels(photo, (100, 200, 3)) == (boxes, classes)  # the photo's size given


def test_a_yolo_box_of_no_size_is_left_out_and_named(tmp_path, caplog):
    import cv2

    from export.annotate import yolo_labels

    (tmp_path / "images").mkdir()
    (tmp_path / "labels").mkdir()
    cv2.imwrite(str(tmp_path / "images" / "a.jpg"), np.zeros((100, 200, 3), np.uint8))
    lines = ["2 0.1 0.1 0.1 0.1", "2 0.37 0.08 0.000000 0.000000", "1 0.8 0.5 0.1 0.2"]
    (tmp_path / "labels" / "a.txt").write_text("\n".join(lines))
    boxes, classes = yolo_labels(tmp_path / "images" / "a.jpg")
    assert classes == {"r1": 2, "r2": 1}  # the point numbers no fruit
    assert boxes["r2"] == (150.0, 40.0, 170.0, 60.0)
    assert "a.txt line 2: a box of no size" in caplog.text
    caplog.clear()
    assert yolo_labels(tmp_path / "images" / "a.jpg") == (boxes, classes)
    assert "no size" not in caplog.text  # named once, not once per fold that reads it


def test_compose_refuses_a_single_fruit():
    one = [Patch(disc(HUES[0]))]
    with pytest.raises(ValueError, match="two or more fruit"):
        compose(one, [Background(np.zeros((100, 100, 3), np.uint8), np.zeros((0, 4)))],
                np.random.default_rng(0))  # fmt: skip


from tests.export.test_real import CLUSTERS, needs_real, small_tune  # noqa: E402


@needs_real
def test_a_fine_tuning_with_composites_pastes_only_its_training_photos_fruit(tmp_path):
    from export.data.realdata import load_clusters
    from export.real import read_photos
    from export.realtune import paste_sources, tune
    from export.training.checkpoint import read_checkpoint

    train = load_clusters(CLUSTERS)[:8]
    photos = read_photos(load_clusters(CLUSTERS)[:12])
    patches, backgrounds = paste_sources(train, photos)
    used = {c.photo for c in train}
    # no other photo's pixels: neither a fruit nor a background
    assert patches and {p.source for p in patches} <= used
    assert {id(b.bgr) for b in backgrounds} == {id(photos[p]) for p in used}
    # a folder of more photos: only those of no cluster held out of training give fruit
    extra = CLUSTERS.parent / "images"
    more, _ = paste_sources(train, photos, extra)
    held = {c.photo.resolve() for c in load_clusters(CLUSTERS)[:12]} - {p.resolve() for p in used}
    sources = {p.source.resolve() for p in more if p.source is not None}
    assert len(more) > len(patches) and not sources & held
    tune(replace(small_tune(tmp_path, 8, folds=0), paste_batch=2))
    meta = read_checkpoint(tmp_path / "run" / "all" / "last.pt")
    assert meta["augment"]["paste_batch"] == 2


@needs_real
def test_the_composites_picture_shows_one_tile_per_composite(tmp_path):
    import cv2

    from export.visualize import composites_sheet

    clusters = small_tune(tmp_path, 8, folds=0).clusters
    out = composites_sheet(clusters, tmp_path / "composites.jpg", n=2)
    image = cv2.imread(str(out))
    assert image.shape == (320, 640, 3) and image.std() > 20  # two photos' worth, not blank
