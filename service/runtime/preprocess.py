"""The one crop / resize / normalize used by training, export, evaluation and the service.

Images are OpenCV arrays: uint8, HxWx3, BGR. Boxes are ``[x1, y1, x2, y2]`` in that image's
pixels. The model sees RGB float32 NCHW, normalized with ``mean``/``std`` (0..1 scale).

Global view: the cluster region (the whole image, or ``cluster_box`` when the image is a
camera frame) is letterboxed onto a black square, so fruit keep their shape, and resized
to ``global_size``. A camera frame sent without ``cluster_box`` whose fruit cover a small part
of it (small fruit) is framed around them first (``service.runtime.decode.frame_cluster``).

Local view: each fruit box is grown to a square of side ``max(w, h) * (1 + 2 * margin)``
around its centre (the margin shows the neighbours that block or are blocked by it);
pixels outside the image are black; the square is resized to ``local_size``.

The views, a mask and maybe the boxes become the model's named inputs (``model_inputs``,
under the names ``input_names`` lists), which every backend feeds by those names.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import cv2
import numpy as np


@dataclass(frozen=True)
class PreprocessConfig:
    global_size: int = 112  # side of the global (cluster) view, pixels
    local_size: int = 56  # side of each fruit crop, pixels
    box_margin: float = 0.15  # fraction of the box side added on each side of a fruit crop
    mean: tuple[float, float, float] = (0.485, 0.456, 0.406)  # RGB mean on the 0..1 scale
    std: tuple[float, float, float] = (0.229, 0.224, 0.225)  # RGB std on the 0..1 scale
    channel_order: str = "RGB"  # order of channels the model receives

    def to_dict(self) -> dict:
        d = asdict(self)
        d["mean"] = list(self.mean)
        d["std"] = list(self.std)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> PreprocessConfig:
        return cls(
            global_size=int(d["global_size"]),
            local_size=int(d["local_size"]),
            box_margin=float(d["box_margin"]),
            mean=_rgb(d["mean"], "mean"),
            std=_rgb(d["std"], "std"),
            channel_order=str(d.get("channel_order", "RGB")),
        )


def _rgb(values, name: str) -> tuple[float, float, float]:
    """One value per RGB channel, from a model card."""
    if len(values) != 3:
        raise ValueError(f"preprocess {name} needs 3 values (RGB), got {list(values)}")
    r, g, b = (float(v) for v in values)
    return r, g, b


PAD_FIRST_PIXELS = 1 << 20  # a padded square this small is cheap, whatever the image


def _square_crop(image: np.ndarray, cx: float, cy: float, side: float, size: int) -> np.ndarray:
    """The square of ``side`` px centred on (cx, cy), black outside the image, as size x size.

    Padding the square first (what the shipped weights were trained on) is kept while the
    padded square costs at most twice the part inside the image, or a megapixel. Past that
    (a 512 x 32768 image padded to 3 GB) the part inside the image is resized at the
    square's scale and placed on the black output, within half an output pixel of where
    padding puts it: memory follows the image and the output, never side x side."""
    s = max(1, round(side))
    x0, y0 = round(cx - s / 2), round(cy - s / 2)
    h, w = image.shape[:2]
    ix0, iy0, ix1, iy1 = max(x0, 0), max(y0, 0), min(x0 + s, w), min(y0 + s, h)
    if ix1 <= ix0 or iy1 <= iy0:
        return np.zeros((size, size, 3), dtype=np.uint8)
    roi = image[iy0:iy1, ix0:ix1]
    interp = cv2.INTER_AREA if s > size else cv2.INTER_LINEAR
    pad = (ix0 - x0, iy0 - y0, x0 + s - ix1, y0 + s - iy1)
    if pad == (0, 0, 0, 0):
        return cv2.resize(roi, (size, size), interpolation=interp)
    if s * s <= max(2 * roi.shape[0] * roi.shape[1], PAD_FIRST_PIXELS):
        roi = cv2.copyMakeBorder(roi, pad[1], pad[3], pad[0], pad[2], cv2.BORDER_CONSTANT, value=0)
        return cv2.resize(roi, (size, size), interpolation=interp)
    scale = size / s
    pw, ph = round((ix1 - ix0) * scale), round((iy1 - iy0) * scale)
    if pw >= 1 and ph >= 1:  # the exact scale, so the part keeps its shape
        part = cv2.resize(roi, None, fx=scale, fy=scale, interpolation=interp)
    else:  # a sliver thinner than an output pixel
        part = cv2.resize(roi, (max(pw, 1), max(ph, 1)), interpolation=interp)
    out = np.zeros((size, size, 3), dtype=np.uint8)
    px, py = min(round(pad[0] * scale), size - 1), min(round(pad[1] * scale), size - 1)
    part = part[: size - py, : size - px]
    out[py : py + part.shape[0], px : px + part.shape[1]] = part
    return out


def crop_global(image: np.ndarray, size: int, cluster_box=None) -> np.ndarray:
    """The cluster region letterboxed to a ``size`` x ``size`` uint8 BGR patch."""
    if cluster_box is None:
        x1, y1, x2, y2 = 0.0, 0.0, float(image.shape[1]), float(image.shape[0])
    else:
        x1, y1, x2, y2 = (float(v) for v in cluster_box)
    return _square_crop(image, (x1 + x2) / 2, (y1 + y2) / 2, max(x2 - x1, y2 - y1), size)


def global_boxes(shape, boxes, cluster_box=None) -> np.ndarray:
    """Fruit boxes [N, 4] as fractions (0..1) of the global view that ``crop_global`` makes."""
    if cluster_box is None:
        x1, y1, x2, y2 = 0.0, 0.0, float(shape[1]), float(shape[0])
    else:
        x1, y1, x2, y2 = (float(v) for v in cluster_box)
    side = max(1, round(max(x2 - x1, y2 - y1)))
    x0, y0 = round((x1 + x2) / 2 - side / 2), round((y1 + y2) / 2 - side / 2)
    b = np.asarray(boxes, dtype=np.float32).reshape(-1, 4)
    return (b - np.array([x0, y0, x0, y0], np.float32)) / side


def crop_fruit(image: np.ndarray, box, size: int, margin: float) -> np.ndarray:
    """One fruit's square crop with ``margin`` context, as a ``size`` x ``size`` uint8 patch."""
    x1, y1, x2, y2 = (float(v) for v in box)
    side = max(x2 - x1, y2 - y1) * (1 + 2 * margin)
    return _square_crop(image, (x1 + x2) / 2, (y1 + y2) / 2, side, size)


def crop_all(
    image: np.ndarray, boxes, cfg: PreprocessConfig, cluster_box=None
) -> tuple[np.ndarray, np.ndarray]:
    """uint8 BGR patches: global [G, G, 3] and local [N, L, L, 3]."""
    g = crop_global(image, cfg.global_size, cluster_box)
    locs = np.empty((len(boxes), cfg.local_size, cfg.local_size, 3), dtype=np.uint8)
    for i, box in enumerate(boxes):
        locs[i] = crop_fruit(image, box, cfg.local_size, cfg.box_margin)
    return g, locs


def normalize(patches: np.ndarray, cfg: PreprocessConfig) -> np.ndarray:
    """uint8 BGR [..., H, W, 3] -> float32 [..., 3, H, W] in the model's channel order.

    Each channel is written straight into its plane of the output, ``(x - mean) / std`` in
    float32: the same values as converting the whole array first, at a fifth of the time."""
    mean = np.asarray(cfg.mean, dtype=np.float32) * np.float32(255.0)
    inv_std = np.float32(1.0) / (np.asarray(cfg.std, dtype=np.float32) * np.float32(255.0))
    planes = np.moveaxis(patches, -1, -3)  # [..., 3, H, W] view, BGR
    out = np.empty(planes.shape, dtype=np.float32)
    for c in range(3):
        src = 2 - c if cfg.channel_order == "RGB" else c
        np.subtract(planes[..., src, :, :], mean[c], out=out[..., c, :, :], dtype=np.float32)
        out[..., c, :, :] *= inv_std[c]
    return out


def prepare(
    image: np.ndarray, boxes, cfg: PreprocessConfig, cluster_box=None
) -> tuple[np.ndarray, np.ndarray]:
    """Model inputs for one cluster: global [1, 3, G, G] and local [1, N, 3, L, L] float32."""
    g, locs = crop_all(image, boxes, cfg, cluster_box)
    return normalize(g, cfg)[None], normalize(locs, cfg)[None]


INPUT_NAMES = ("global", "local", "mask")  # every model's
BOXES_INPUT = "boxes"  # fruit boxes [B, N, 4], 0..1 of the global view: only models that need it


def input_names(with_boxes: bool) -> tuple[str, ...]:
    """A model's input names, in the order of ``GLSeqNet.forward``."""
    return (*INPUT_NAMES, BOXES_INPUT) if with_boxes else INPUT_NAMES


def model_inputs(
    image: np.ndarray, boxes, cfg: PreprocessConfig, cluster_box=None, with_boxes: bool = False
) -> dict[str, np.ndarray]:
    """The named model inputs for one cluster, batch 1: ``prepare``'s global and local views,
    mask [1, N] (all real) and, ``with_boxes`` (a model that needs them), the fruit boxes
    [1, N, 4] as fractions of the global view (``global_boxes``)."""
    g, loc = prepare(image, boxes, cfg, cluster_box)
    arrays = [g, loc, np.ones((1, loc.shape[1]), np.float32)]
    if with_boxes:
        arrays.append(global_boxes(image.shape, boxes, cluster_box)[None])
    return dict(zip(input_names(with_boxes), arrays, strict=True))
