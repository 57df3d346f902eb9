"""What /rank and the session routes do, without HTTP: decode, rank, open, harvest."""

from __future__ import annotations

import time
from dataclasses import dataclass

import cv2
import numpy as np

from service.errors import BadInput, Conflict
from service.inpaint import remove_fruit
from service.ranker import Ranker
from service.requests import ClusterInput, Fruit
from service.sessions import (
    Session,
    SessionStore,
    conflict_for_retry,
    decode_image,
    encode_image,
    order_with_failures,
    working_scale,
)


@dataclass
class Limits:
    max_fruits: int
    max_image_bytes: int
    max_image_pixels: int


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
    ) -> Ranked:
        boxes = np.stack([f.box for f in fruits]) * scale
        cb = None if cluster_box is None else np.asarray(cluster_box) * scale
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
            "timing_ms": r.timing,
        }

    # ----------------------------------------------------------------------------- sessions

    def _working_image(self, r: Ranked) -> tuple[np.ndarray, float]:
        """The decoded image scaled down to what the model needs, and its scale to client px."""
        cfg = self.ranker.cfg
        h, w = r.image.shape[:2]
        cb = r.cluster_box
        side = max(w, h) if cb is None else float(max(cb[2] - cb[0], cb[3] - cb[1])) * r.scale
        boxes = np.stack([f.box for f in r.fruits]) * r.scale
        s = working_scale(side, boxes, cfg.global_size, cfg.local_size, cfg.box_margin)
        if s >= 1.0:
            return r.image, r.scale
        size = (max(1, round(w * s)), max(1, round(h * s)))
        return cv2.resize(r.image, size, interpolation=cv2.INTER_AREA), r.scale * s

    def open(self, cluster: ClusterInput, t_start: float) -> dict:
        r = self.rank(cluster, t_start)
        work, scale = self._working_image(r)
        doc = {
            "scale": scale,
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
        s = self.store.insert(doc, encode_image(work))
        r.timing["total"] = _ms(t_start)
        return self.state(s, r.timing)

    def get(self, sid: str) -> dict:
        return self.state(self.store.get(sid), None)

    def delete(self, sid: str) -> None:
        self.store.delete(sid)

    @staticmethod
    def state(s: Session, timing: dict | None) -> dict:
        doc = s.doc
        fruits = []
        for k, fid in enumerate(doc["remaining"]):
            f = doc["fruits"][fid]
            fruits.append(
                {
                    "id": fid,
                    "box": [round(v, 2) for v in f["box"]],
                    "score": f["score"],
                    "rank": k + 1,
                    "clipped": f["clipped"],
                    "failed_picks": f["failed"],
                }
            )
        return {
            "session_id": s.id,
            "step": s.step,
            "order": list(doc["remaining"]),
            "next": doc["remaining"][0] if doc["remaining"] else None,
            "fruits": fruits,
            "remaining": len(doc["remaining"]),
            "harvested": list(doc["harvested"]),
            "history": [{k: h[k] for k in ("step", "fruit_id", "outcome")} for h in doc["history"]],
            "done": not doc["remaining"],
            "expires_at": round(s.expires, 3),
            "model": doc["model"],
            "timing_ms": timing,
        }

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
            return conflict_for_retry(s.doc["history"], step, fruit_id, outcome)
        if step > s.step:
            raise Conflict(f"step {step} is ahead of the session, which is at step {s.step}")
        doc = s.doc
        if not doc["remaining"]:
            raise Conflict("nothing left to harvest")
        if fruit_id not in doc["remaining"]:
            raise BadInput(f"fruit_id: {fruit_id!r} is not on the cluster")
        doc, work_blob = self._apply(s, fruit_id, outcome, cluster, t_start)
        new = self.store.advance(s, doc, work_blob)
        if new is None:  # another request applied this step first
            latest = self.store.get(sid)
            return conflict_for_retry(latest.doc["history"], step, fruit_id, outcome)
        # The answer is the stored one, so a retry gets it byte for byte; its total timing
        # stops before the session write.
        return new.doc["history"][-1]["response"]

    def _apply(
        self, s: Session, fruit_id: str, outcome: str, cluster: ClusterInput | None, t_start: float
    ):
        doc = {**s.doc, "fruits": {k: dict(v) for k, v in s.doc["fruits"].items()}}
        fruits = doc["fruits"]
        remaining = [f for f in doc["remaining"] if outcome == "failed" or f != fruit_id]
        if outcome == "failed":
            fruits[fruit_id]["failed"] += 1
        timing = {"decode": 0.0, "preprocess": 0.0, "inference": 0.0, "total": 0.0}
        work_blob = s.image
        if cluster is not None and cluster.image is not None:
            remaining, work_blob, timing = self._rerank_new_image(
                doc, fruit_id, outcome, remaining, cluster, t_start
            )
        elif outcome == "picked" and remaining:
            t0 = time.perf_counter()
            work = decode_image(s.image)
            scale = doc["scale"]
            box = np.array(fruits[fruit_id]["box"]) * scale
            work = remove_fruit(work, box)
            work_blob = encode_image(work)
            inpaint_ms = _ms(t0)
            live = [Fruit(fid, np.array(fruits[fid]["box"])) for fid in remaining]
            cb = None if doc["cluster_box"] is None else np.array(doc["cluster_box"])
            r = self._score(work, scale, live, cb, 0.0, t_start)
            for fid, sc in r.scores.items():
                fruits[fid]["score"] = sc
            timing = {"inpaint": inpaint_ms, **r.timing}
        failed = {fid: fruits[fid]["failed"] for fid in remaining}
        doc["remaining"] = order_with_failures(
            {fid: fruits[fid]["score"] for fid in remaining}, failed
        )
        if outcome == "picked":
            doc["harvested"] = [*doc["harvested"], fruit_id]
        timing["total"] = _ms(t_start)
        entry = {"step": s.step, "fruit_id": fruit_id, "outcome": outcome}
        doc["history"] = [*doc["history"], entry]
        after = Session(s.id, s.step + 1, time.time() + self.store.ttl_s, doc, work_blob)
        entry["response"] = self.state(after, timing)
        return doc, work_blob

    def _rerank_new_image(
        self,
        doc: dict,
        fruit_id: str,
        outcome: str,
        remaining: list[str],
        cluster: ClusterInput,
        t_start: float,
    ):
        fruits = doc["fruits"]
        if cluster.fruits is not None:
            for i, f in enumerate(cluster.fruits):
                if f.id not in fruits or f.id in doc["harvested"]:
                    raise BadInput(f"fruits[{i}].id: {f.id!r} is not on the cluster")
                if f.id == fruit_id and outcome == "picked":
                    raise BadInput(f"fruits[{i}].id: {f.id!r} was just picked")
            live = cluster.fruits
        else:
            if not remaining:
                raise BadInput("fruits: nothing is left to rank on the new image")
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
        work, doc["scale"] = self._working_image(r)
        return [f.id for f in live], encode_image(work), r.timing
