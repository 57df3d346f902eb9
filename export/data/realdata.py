"""Hand-annotated clusters of real photos (the ``clusters.json`` format of docs/annotating.md).

A robot photographs one cluster at a time and sends its ripe fruit; each entry is such a
cluster in a larger photo: the crop a robot's camera would frame (``crop``), the candidate
boxes in photo pixels, and what a person could tell from the photo: which candidates are
blocked and by what (``blocked``), the free ones (``first_in``, any of them is a right first
pick), [front, back] pairs that must be picked in that order (``before``) and [riper, less
ripe] pairs of free fruit (``ripe_before``).

Folds are drawn over photos, never clusters, so no cluster of a test photo is trained on;
photos a file lists as one scene (``same_scene``: the same truss from nearly the same spot)
share a fold.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, replace
from pathlib import Path

import cv2
import numpy as np

from export.data.images import read_bgr

# The folds every real-photo figure is cross-validated with (models, the fitted baseline).
FOLDS, FOLD_SEED = 5, 31
JPEG_QUALITY = 95  # the crop is sent to the service as a robot's camera would: a JPEG


class RealDataError(ValueError):
    """A clusters file that does not follow the format."""


@dataclass(frozen=True)
class RealCluster:
    photo: Path  # the whole photo the cluster was annotated in
    crop: tuple[int, int, int, int]  # the cluster image, photo pixels x1 y1 x2 y2
    ids: tuple[str, ...]  # candidate ids (r1..rN: the photo's ripe boxes)
    boxes: np.ndarray  # [N, 4] float64, photo pixels
    blocked: dict[str, tuple[str, ...]]  # candidate -> what covers it in front
    first_in: frozenset[str]  # the free candidates
    before: tuple[tuple[str, str], ...]  # (front, back): front must be picked first
    ripe_before: tuple[tuple[str, str], ...]  # (riper, less ripe), both free
    confidence: str = "medium"
    # Photos of one scene (the same truss from nearly the same spot) share a group, so that
    # folds never split them; by default each photo is its own group.
    group: str = ""

    @property
    def scene(self) -> str:
        return self.group or self.photo.name

    @property
    def name(self) -> str:
        return f"{self.photo.stem}@{self.crop[0]},{self.crop[1]}"

    @property
    def free_pairs(self) -> tuple[tuple[str, str], ...]:
        """(free, blocked) candidate pairs: a free fruit goes before a blocked one."""
        blocked = [fid for fid in self.ids if fid in self.blocked]
        return tuple((f, b) for f in self.ids if f in self.first_in for b in blocked)

    def index(self, fid: str) -> int:
        return self.ids.index(fid)


def _pairs(raw, ids: set[str], where: str) -> tuple[tuple[str, str], ...]:
    out = []
    for k, pair in enumerate(raw or []):
        if len(pair) != 2 or not set(pair) <= ids or pair[0] == pair[1]:
            raise RealDataError(f"{where}[{k}]: {pair} is not a pair of two candidates")
        out.append((str(pair[0]), str(pair[1])))
    return tuple(out)


def parse_cluster(entry: dict, root: Path, where: str) -> RealCluster:
    """One entry of a clusters file; image paths are relative to ``root``."""
    try:
        fruits = entry["fruits"]
        ids = tuple(str(f["id"]) for f in fruits)
        boxes = np.array([f["box"] for f in fruits], np.float64).reshape(-1, 4)
        crop = tuple(round(float(v)) for v in entry["crop"])
        image = root / entry["image"]
    except (KeyError, TypeError, ValueError) as exc:
        raise RealDataError(f"{where}: {exc!r}") from exc
    if len(set(ids)) != len(ids) or len(ids) < 2:
        raise RealDataError(f"{where}: needs two or more candidates with distinct ids")
    if len(crop) != 4 or crop[2] <= crop[0] or crop[3] <= crop[1]:
        raise RealDataError(f"{where}: crop {list(crop)} is not x1 y1 x2 y2")
    if np.any(boxes[:, 2:] <= boxes[:, :2]):
        raise RealDataError(f"{where}: a box is not x1 y1 x2 y2")
    first_in = frozenset(str(f) for f in entry.get("first_in", []))
    if not first_in or not first_in <= set(ids):
        raise RealDataError(f"{where}: first_in must name one or more candidates")
    blocked = {str(k): tuple(str(v) for v in vs) for k, vs in entry.get("blocked", {}).items()}
    if first_in & blocked.keys():
        raise RealDataError(f"{where}: {sorted(first_in & blocked.keys())} free and blocked")
    return RealCluster(
        photo=image,
        crop=(crop[0], crop[1], crop[2], crop[3]),
        ids=ids,
        boxes=boxes,
        blocked=blocked,
        first_in=first_in,
        before=_pairs(entry.get("before"), set(ids), f"{where}: before"),
        ripe_before=_pairs(entry.get("ripe_before"), set(ids), f"{where}: ripe_before"),
        confidence=str(entry.get("confidence", "medium")),
    )


def load_clusters(path: str | Path, limit: int | None = None) -> list[RealCluster]:
    """The clusters of a clusters file (``probes`` or ``clusters`` list, or a bare list);
    image paths are relative to the file's folder, or to its ``root`` (itself relative to the
    file's folder) where it names one: a project's own annotations of photos kept elsewhere."""
    path = Path(path)
    if not path.is_file():
        raise RealDataError(f"{path}: no such clusters file")
    doc = json.loads(path.read_text())
    entries = doc if isinstance(doc, list) else doc.get("clusters", doc.get("probes"))
    if not isinstance(entries, list):
        raise RealDataError(f"{path}: no list of clusters")
    root = path.parent / (doc.get("root", ".") if isinstance(doc, dict) else ".")
    clusters = [parse_cluster(e, root, f"{path}: [{k}]") for k, e in enumerate(entries)]
    scenes = scene_groups(doc.get("same_scene", []) if isinstance(doc, dict) else [], path)
    clusters = [replace(c, group=scenes.get(c.photo.name, "")) for c in clusters]
    return clusters[:limit] if limit else clusters


def scene_groups(groups, path: Path) -> dict[str, str]:
    """{photo file name: group name} from a file's ``same_scene`` lists of photo names."""
    out = {}
    for k, names in enumerate(groups):
        if not isinstance(names, list) or len(names) < 2:
            raise RealDataError(f"{path}: same_scene[{k}] must list two or more photos")
        for name in names:
            out[str(name)] = "+".join(sorted(str(n) for n in names))
    return out


def cut(photo: np.ndarray, region, boxes: np.ndarray):
    """(the ``region`` x1 y1 x2 y2 of ``photo``, whole pixels inside it; ``boxes`` in its
    pixels, clipped to it)."""
    x1, y1, x2, y2 = region
    shifted = boxes - np.array([x1, y1, x1, y1], np.float64)
    shifted[:, [0, 2]] = shifted[:, [0, 2]].clip(0, x2 - x1)
    shifted[:, [1, 3]] = shifted[:, [1, 3]].clip(0, y2 - y1)
    return photo[y1:y2, x1:x2], shifted


def cluster_view(cluster: RealCluster, photo: np.ndarray | None = None):
    """(crop BGR, boxes [N, 4] in the crop's pixels, clipped to it): the image a robot sends."""
    photo = read_bgr(cluster.photo) if photo is None else photo
    h, w = photo.shape[:2]
    x1, y1, x2, y2 = cluster.crop
    crop, boxes = cut(photo, (max(x1, 0), max(y1, 0), min(x2, w), min(y2, h)), cluster.boxes)
    return np.ascontiguousarray(crop), boxes


def encode_view(crop: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".jpg", crop, [cv2.IMWRITE_JPEG_QUALITY, JPEG_QUALITY])
    if not ok:
        raise RealDataError("cannot encode a cluster crop")
    return buf.tobytes()


def photo_folds(clusters: list[RealCluster], k: int = FOLDS, seed: int = FOLD_SEED) -> list[int]:
    """The fold (0..k-1) of each cluster: scenes (a photo, or the photos of one scene, see
    ``RealCluster.group``) shuffled by ``seed`` and dealt round-robin, so every cluster of a
    photo, and of a photo of the same scene, lands in the same fold."""
    scenes = sorted({c.scene for c in clusters})
    order = np.random.default_rng(seed).permutation(len(scenes))
    fold_of = {scenes[i]: n % k for n, i in enumerate(order)}
    return [fold_of[c.scene] for c in clusters]
