"""What /rank and the session routes do, without HTTP: decode, rank, open, harvest."""

from __future__ import annotations

import time
from dataclasses import dataclass

import cv2
import numpy as np

from service.errors import BadInput, Conflict
from service.imageio import IMAGE_FRAME, check_aspect, check_image
from service.inpaint import remove_fruit
from service.ranker import Ranker
from service.requests import ClusterInput, Fruit
from service.sessions import (
    Session,
    SessionStore,
    answer,
    answer_record,
    check_retry,
    decode_image,
    encode_image,
    fingerprint,
    order_with_failures,
    working_region,
    working_scale,
)


@dataclass
class Limits:
    max_fruits: int
    max_image_bytes: int
    max_image_pixels: int
    steps_per_fruit: int  # harvest reports a session takes, per fruit it opened with
    image_max_side: int  # longest side of a session's working image, pixels
    max_image_aspect: float = 8.0  # longest image side over its shortest


@dataclass
class Ranked:
    fruits: list[Fruit]  # boxes in the client's pixels
    scores: dict[str, float]
    timing: dict[str, float]
    image: np.ndarray  # as decoded, maybe at reduced scale
    scale: float  # decoded pixels per client pixel
    cluster_box: np.ndarray | None  # client pixels


def _ms(t0: float) -> float:
    return round((time.perf_counter() - t0) * 1e3, 3)


class Picker:
    def __init__(self, ranker: Ranker, store: SessionStore, limits: Limits):
        self.ranker = ranker
        self.store = store
        self.limits = limits

    # ------------------------------------------------------------------------------ ranking

    def decode(self, data: bytes, fruits: list[Fruit], cluster_box):
        """(image, scale, clipped cluster box, (w, h), ms): boxes are clipped in place."""
        t0 = time.perf_counter()
        lim = self.limits
        check_aspect(data, lim.max_image_aspect)
        image, scale, cb, size = self.ranker.load_cluster(
            data, fruits, cluster_box, lim.max_image_bytes, lim.max_image_pixels
        )
        return image, scale, cb, size, _ms(t0)

    def rank(self, cluster: ClusterInput, t_start: float) -> Ranked:
        image, scale, cb, _, decode_ms = self.decode(
            cluster.image, cluster.fruits, cluster.cluster_box
        )
        return self._score(image, scale, cluster.fruits, cb, decode_ms, t_start)

    def _score(
        self,
        image,
        scale: float,
        fruits: list[Fruit],
        cluster_box,
        decode_ms: float,
        t_start: float,
        origin=(0.0, 0.0),
    ) -> Ranked:
        """Scores for boxes in client pixels; ``image`` pixel = (client - origin) * scale."""
        shift = np.array([*origin, *origin], np.float64)
        boxes = (np.stack([f.box for f in fruits]) - shift) * scale
        cb = None if cluster_box is None else (np.asarray(cluster_box) - shift) * scale
        scores, pre_ms, inf_ms = self.ranker.timed_score(image, boxes, cb)
        timing = {
            "decode": decode_ms,
            "preprocess": round(pre_ms, 3),
            "inference": round(inf_ms, 3),
            "total": _ms(t_start),
        }
        return Ranked(
            fruits,
            {f.id: float(s) for f, s in zip(fruits, scores, strict=True)},
            timing,
            image,
            scale,
            cluster_box,
        )

    @staticmethod
    def rank_response(r: Ranked, model: dict) -> dict:
        order = order_with_failures(r.scores, {})
        rank = {fid: k + 1 for k, fid in enumerate(order)}
        fruits = [
            {
                "id": f.id,
                "box": [round(float(v), 2) for v in f.box],
                "score": r.scores[f.id],
                "rank": rank[f.id],
                "clipped": f.clipped,
            }
            for f in sorted(r.fruits, key=lambda f: rank[f.id])
        ]
        return {
            "order": order,
            "next": order[0],
            "fruits": fruits,
            "model": model,
            "image_frame": IMAGE_FRAME,
            "timing_ms": r.timing,
        }

    # ----------------------------------------------------------------------------- sessions

    def _working_image(self, r: Ranked) -> tuple[np.ndarray, float, list[float]]:
        """(working image, its pixels per client pixel, its top-left in client pixels): the
        part of the decoded image the model reads, scaled down to what the model needs."""
        cfg = self.ranker.cfg
        h, w = r.image.shape[:2]
        boxes = np.stack([f.box for f in r.fruits]) * r.scale
        cb = None if r.cluster_box is None else np.asarray(r.cluster_box) * r.scale
        x0, y0, x1, y1 = working_region(boxes, cb, w, h, cfg.box_margin)
        side = max(w, h) if cb is None else float(max(cb[2] - cb[0], cb[3] - cb[1]))
        s = working_scale(
            side,
            boxes,
            cfg.global_size,
            cfg.local_size,
            cfg.box_margin,
            max(x1 - x0, y1 - y0),
            self.limits.image_max_side,
        )
        work = r.image[y0:y1, x0:x1]
        if s < 1.0:
            size = (max(1, round((x1 - x0) * s)), max(1, round((y1 - y0) * s)))
            work = cv2.resize(work, size, interpolation=cv2.INTER_AREA)
        return np.ascontiguousarray(work), r.scale * s, [x0 / r.scale, y0 / r.scale]

    def open(
        self, cluster: ClusterInput, t_start: float, client: str, key: str | None = None
    ) -> tuple[dict, bool]:
        """(first answer, True) of a new session; (the first answer of the session this
        client opened with ``key``, False) for the same key and body again. Room is checked
        before the inference, and again as the session is written."""
        fp = None
        if key is not None:
            fp = fingerprint(cluster.image, cluster.fruits, cluster.cluster_box)
            sid = self.store.find_key(client, key, fp)
            if sid is not None:
                return self._first_answer(self.store.get(sid)), False
        self.store.check_room(client)
        r = self.rank(cluster, t_start)
        work, scale, origin = self._working_image(r)
        doc = {
            "scale": scale,
            "origin": origin,
            "size": [round(r.image.shape[1] / r.scale), round(r.image.shape[0] / r.scale)],
            "cluster_box": None if r.cluster_box is None else r.cluster_box.tolist(),
            "fruits": {
                f.id: {
                    "box": f.box.tolist(),
                    "clipped": f.clipped,
                    "failed": 0,
                    "score": r.scores[f.id],
                }
                for f in r.fruits
            },
            "remaining": order_with_failures(r.scores, {}),
            "harvested": [],
            "history": [],
            "model": self.ranker.info,
        }

        def first(s: Session) -> dict:
            r.timing["total"] = _ms(t_start)  # stops before the session write
            return answer_record(s.doc, s.expires, r.timing)

        s, created = self.store.insert(doc, encode_image(work), first, client, key, fp)
        return self._first_answer(s), created

    def _first_answer(self, s: Session) -> dict:
        return answer(s.id, 0, self.store.answer(s.id, 0), s.doc)

    def get(self, sid: str) -> dict:
        s = self.store.get(sid)
        return answer(s.id, s.step, answer_record(s.doc, s.expires, None), s.doc)

    def delete(self, sid: str) -> None:
        self.store.delete(sid)

    def harvest(
        self,
        sid: str,
        fruit_id: str,
        step: int,
        outcome: str,
        cluster: ClusterInput | None,
        t_start: float,
    ) -> dict:
        s = self.store.get(sid)
        if step < s.step:
            return self._retry(s, step, fruit_id, outcome)
        if step > s.step:
            raise Conflict(f"step {step} is ahead of the session, which is at step {s.step}")
        doc = s.doc
        if not doc["remaining"]:
            raise Conflict("nothing left to harvest")
        limit = self.limits.steps_per_fruit * len(doc["fruits"])
        if s.step >= limit:
            raise Conflict(f"session reached its limit of {limit} steps")
        if fruit_id not in doc["remaining"]:
            raise BadInput(f"fruit_id: {fruit_id!r} is not on the cluster")
        doc, image, timing = self._apply(s, fruit_id, outcome, cluster, t_start)
        expires = time.time() + self.store.ttl_s
        record = answer_record(doc, expires, timing)
        if not self.store.advance(s, doc, image, expires, record):
            # Another request applied this step first.
            return self._retry(self.store.get(sid), step, fruit_id, outcome)
        # A retry rebuilds this answer from the stored record, byte for byte; its total
        # timing stops before the session write.
        return answer(sid, s.step + 1, record, doc)

    def _retry(self, s: Session, step: int, fruit_id: str, outcome: str) -> dict:
        kept = check_retry(s.doc["history"], step, fruit_id, outcome)
        return kept or answer(s.id, step + 1, self.store.answer(s.id, step + 1), s.doc)

    def _apply(
        self, s: Session, fruit_id: str, outcome: str, cluster: ClusterInput | None, t_start: float
    ) -> tuple[dict, bytes | None, dict]:
        """(doc, working image or None to keep the stored one, timing) after one step."""
        doc = {**s.doc, "fruits": {k: dict(v) for k, v in s.doc["fruits"].items()}}
        fruits = doc["fruits"]
        remaining = [f for f in doc["remaining"] if outcome == "failed" or f != fruit_id]
        if outcome == "failed":
            fruits[fruit_id]["failed"] += 1
        timing = {"decode": 0.0, "preprocess": 0.0, "inference": 0.0, "total": 0.0}
        new_frame = cluster is not None and cluster.image is not None
        if new_frame and cluster.fruits is not None:
            self._check_frame(doc, fruit_id, outcome, remaining, cluster.fruits)
        image = None  # a failed pick leaves the stored image as it is
        if not remaining:
            image = b""  # nothing is ranked again; a last photo is checked, not kept
            if new_frame:
                lim = self.limits
                check_image(cluster.image, lim.max_image_bytes, lim.max_image_pixels)
        elif new_frame:
            remaining, image, timing = self._rerank_new_image(doc, remaining, cluster, t_start)
        elif outcome == "picked":
            t0 = time.perf_counter()
            scale, origin = doc["scale"], doc.get("origin", [0.0, 0.0])  # none: a whole image
            box = (np.array(fruits[fruit_id]["box"]) - [*origin, *origin]) * scale
            work = remove_fruit(decode_image(s.image), box)
            image = encode_image(work)
            inpaint_ms = _ms(t0)
            live = [Fruit(fid, np.array(fruits[fid]["box"])) for fid in remaining]
            cb = None if doc["cluster_box"] is None else np.array(doc["cluster_box"])
            r = self._score(work, scale, live, cb, 0.0, t_start, origin)
            for fid, sc in r.scores.items():
                fruits[fid]["score"] = sc
            timing = {"inpaint": inpaint_ms, **r.timing}
        failed = {fid: fruits[fid]["failed"] for fid in remaining}
        doc["remaining"] = order_with_failures(
            {fid: fruits[fid]["score"] for fid in remaining}, failed
        )
        if outcome == "picked":
            doc["harvested"] = [*doc["harvested"], fruit_id]
        doc["history"] = [
            *doc["history"],
            {"step": s.step, "fruit_id": fruit_id, "outcome": outcome},
        ]
        timing["total"] = _ms(t_start)
        return doc, image, timing

    @staticmethod
    def _check_frame(
        doc: dict, fruit_id: str, outcome: str, remaining: list[str], frame: list[Fruit]
    ) -> None:
        """A new image's fruits name, by id, exactly the fruit still on the truss."""
        for i, f in enumerate(frame):
            if not f.named:
                raise BadInput(f"fruits[{i}].id: required with a new image")
            if f.id not in doc["fruits"] or f.id in doc["harvested"]:
                raise BadInput(f"fruits[{i}].id: {f.id!r} is not on the cluster")
            if f.id == fruit_id and outcome == "picked":
                raise BadInput(f"fruits[{i}].id: {f.id!r} was just picked")
        seen = {f.id for f in frame}
        missing = [fid for fid in remaining if fid not in seen]
        if missing:
            raise BadInput(f"fruits: missing from the new image: {', '.join(map(repr, missing))}")

    def _rerank_new_image(
        self, doc: dict, remaining: list[str], cluster: ClusterInput, t_start: float
    ) -> tuple[list[str], bytes, dict]:
        fruits = doc["fruits"]
        if cluster.fruits is not None:
            live = cluster.fruits
        else:
            live = [Fruit(fid, np.array(fruits[fid]["box"])) for fid in remaining]
        cb = cluster.cluster_box
        if cb is None and doc["cluster_box"] is not None:
            cb = np.array(doc["cluster_box"])
        image, scale, cb, (w, h), decode_ms = self.decode(cluster.image, live, cb)
        if cluster.fruits is None and [w, h] != doc["size"]:
            raise BadInput("fruits: required when the new image has another size")
        r = self._score(image, scale, live, cb, decode_ms, t_start)
        for f in live:
            fruits[f.id].update(box=f.box.tolist(), clipped=f.clipped, score=r.scores[f.id])
        doc["size"] = [w, h]
        doc["cluster_box"] = None if cb is None else [float(v) for v in cb]
        work, doc["scale"], doc["origin"] = self._working_image(r)
        return [f.id for f in live], encode_image(work), r.timing
