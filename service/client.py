"""A small client for robot controllers.

    from service.client import Client
    client = Client("http://127.0.0.1:8000")
    session = client.open_session(jpeg_bytes, [{"id": "a", "box": [120, 80, 210, 170]}, ...])
    while session.next is not None:
        ok = robot.pick(session.next)                      # the controller's own code
        session.report(session.next, "picked" if ok else "failed")

Every harvest report carries the session's step, so a report retried after a time-out or a
dropped connection is applied at most once: the service answers a repeated step with the
answer it gave the first time. Likewise ``open_session`` sends an ``Idempotency-Key``, so a
retried opening opens one session.

Fruit dicts go to the service as given: ``box`` in the call's ``box_format`` (default ``xyxy``
pixels; ``xywh``, ``cxcywh`` and their normalized ``n`` forms too), or a ROS 2 Detection2D
``bbox``; the service checks them and names a bad field in its 422.

``fruits_from_ultralytics``, ``fruits_from_supervision`` and ``fruits_from_coco`` turn a
detector's output into the ``fruits`` list, without importing the detector's package. The
client needs ``httpx``: ``pip install 'glseqnet[client]'`` (the serving install lacks it).
"""

from __future__ import annotations

import json
import secrets
import time
from collections.abc import Callable, Iterable, Mapping, Sequence

try:
    import httpx
except ImportError as exc:  # the serving install has no httpx; say what to install
    raise ImportError("service.client needs httpx: pip install 'glseqnet[client]'") from exc

RETRYABLE = (httpx.TimeoutException, httpx.NetworkError, httpx.RemoteProtocolError)


class ServiceError(RuntimeError):
    """The service refused a request (4xx) or kept failing (5xx)."""

    def __init__(self, status: int, detail: str):
        super().__init__(f"{status}: {detail}")
        self.status = status
        self.detail = detail


def _plain(value):
    """``value`` as JSON can write it: arrays, tensors and NumPy numbers as Python lists and
    numbers, inside dicts and lists too (no numpy import)."""
    if isinstance(value, Mapping):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if hasattr(value, "tolist"):  # numpy arrays and scalars, torch tensors
        return _plain(value.tolist())
    if value is None or isinstance(value, str | int | float):
        return value
    raise TypeError(
        f"cannot send a {type(value).__name__} in a fruit or box: give numbers, strings, "
        "lists, dicts or arrays"
    )


def _body(
    image: bytes | None,
    fruits: Sequence[Mapping] | None,
    cluster_box=None,
    box_format: str | None = None,
    **fields,
) -> dict:
    """httpx keyword arguments of a request: multipart when it carries an image (the raw bytes,
    a third smaller than base64 and parsed off the event loop), else JSON. ``box_format``
    None leaves the service's default, ``xyxy`` pixels."""
    # Each fruit goes as given, ``box`` or ``bbox`` (and ``id``, and any other field, which
    # the service ignores): the service reads and checks it, and names a bad field in a 422.
    listed = None if fruits is None else [_plain(f) for f in fruits]
    box = _plain(cluster_box)
    if image is None:
        body = {**fields, "fruits": listed, "cluster_box": box, "box_format": box_format}
        return {"json": {k: v for k, v in body.items() if v is not None}}
    data = {k: str(v) for k, v in fields.items()}
    if listed is not None:
        data["fruits"] = json.dumps(listed)
    if box is not None:
        data["cluster_box"] = json.dumps(box)
    if box_format is not None:
        data["box_format"] = box_format
    return {"files": {"image": ("image", image, "application/octet-stream")}, "data": data}


class Client:
    def __init__(
        self,
        base_url: str,
        timeout: float = 5.0,
        retries: int = 3,
        backoff_s: float = 0.2,
        api_key: str | None = None,
        transport: httpx.BaseTransport | None = None,
    ):
        headers = {"Authorization": f"Bearer {api_key}"} if api_key else {}
        self.http = httpx.Client(
            base_url=base_url, timeout=timeout, headers=headers, transport=transport
        )
        self.retries = retries
        self.backoff_s = backoff_s

    def close(self) -> None:
        self.http.close()

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def request(self, method: str, path: str, **kwargs) -> dict | None:
        """One call, retried on time-outs, dropped connections and 503."""
        for attempt in range(self.retries + 1):
            try:
                r = self.http.request(method, path, **kwargs)
            except RETRYABLE:
                if attempt == self.retries:
                    raise
            else:
                if r.status_code == 503 and attempt < self.retries:
                    pass
                elif r.status_code >= 400:
                    try:
                        detail = r.json().get("detail", r.text)
                    except ValueError:
                        detail = r.text
                    raise ServiceError(r.status_code, str(detail))
                else:
                    return r.json() if r.content else None
            time.sleep(self.backoff_s * (2**attempt))
        raise AssertionError("unreachable")

    def document(self, method: str, path: str, **kwargs) -> dict:
        """``request`` for a route that answers with a JSON object."""
        doc = self.request(method, path, **kwargs)
        if not isinstance(doc, dict):
            raise ValueError(f"{method} {path}: expected a JSON object, got {doc!r}")
        return doc

    def rank(
        self,
        image: bytes,
        fruits: Sequence[Mapping],
        cluster_box=None,
        box_format: str | None = None,
    ) -> dict:
        """Scores and order for one cluster image and its fruit: each a ``box`` in
        ``box_format`` (default ``xyxy`` pixels) or a Detection2D ``bbox``."""
        return self.document("POST", "/rank", **_body(image, fruits, cluster_box, box_format))

    def open_session(
        self,
        image: bytes,
        fruits: Sequence[Mapping],
        cluster_box=None,
        box_format: str | None = None,
    ) -> Session:
        """A new session; its retries carry one Idempotency-Key, so they open it only once."""
        headers = {"Idempotency-Key": secrets.token_urlsafe(16)}
        body = _body(image, fruits, cluster_box, box_format)
        return Session(self, self.document("POST", "/sessions", headers=headers, **body))

    def resume(self, session_id: str) -> Session:
        """A session opened earlier (for instance before the controller restarted)."""
        return Session(self, self.document("GET", f"/sessions/{session_id}"))


class Session:
    """A picking session's state as the service last reported it."""

    def __init__(self, client: Client, state: dict):
        self.client = client
        self.state = state

    @property
    def id(self) -> str:
        return self.state["session_id"]

    @property
    def next(self) -> str | None:
        return self.state["next"]

    @property
    def step(self) -> int:
        return self.state["step"]

    def report(
        self,
        fruit_id: str,
        outcome: str = "picked",
        image: bytes | None = None,
        fruits: Sequence[Mapping] | None = None,
        cluster_box=None,
        box_format: str | None = None,
    ) -> dict:
        """Report the pick of ``fruit_id`` at the current step; retries reuse the step. A new
        photo's ``fruits`` and ``cluster_box`` are in ``box_format`` (default ``xyxy``)."""
        fields = {"fruit_id": fruit_id, "step": self.step, "outcome": outcome}
        body = _body(image, fruits, cluster_box, box_format, **fields)
        self.state = self.client.document("POST", f"/sessions/{self.id}/harvest", **body)
        return self.state

    def refresh(self) -> dict:
        self.state = self.client.document("GET", f"/sessions/{self.id}")
        return self.state

    def close(self) -> None:
        self.client.request("DELETE", f"/sessions/{self.id}")


def pick_all(
    session: Session,
    pick: Callable[[str, dict], tuple[str, bytes | None, list | None]],
    max_steps: int = 100,
    box_format: str | None = None,
) -> dict:
    """Runs rank -> pick -> report -> re-rank until nothing remains.

    ``pick(fruit_id, state)`` does the physical pick and returns ``(outcome, new_image,
    new_boxes)``; ``new_image`` None lets the service remove the fruit from its own image.
    ``new_boxes`` are in ``box_format`` (default ``xyxy``), or Detection2D ``bbox`` fruit.
    ``state["next_touches"]`` names the fruit that painting the one to pick out would reach:
    a new image with that report lets the service see what the pick uncovered.
    """
    for _ in range(max_steps):
        if session.next is None:
            break
        outcome, image, fruits = pick(session.next, session.state)
        session.report(session.next, outcome, image, fruits, box_format=box_format)
    return session.state


# ------------------------------------------------------------------ detector output -> fruits


def _rows(values) -> list | None:
    """A tensor's, an array's or a list's values as Python lists (no torch or numpy import)."""
    if values is None:
        return None
    return values.tolist() if hasattr(values, "tolist") else list(values)


def _wanted(classes: Iterable[int | str] | None, names: Mapping[int, str]) -> set[int] | None:
    """Class ids to keep: ``classes`` as ids, or as names looked up in ``names``."""
    if classes is None:
        return None
    by_name = {name: cid for cid, name in names.items()}
    wanted = set()
    for c in [classes] if isinstance(classes, str | int) else classes:
        if isinstance(c, str):
            if not by_name:
                raise ValueError(f"class {c!r} given by name, but no class names are known")
            if c not in by_name:
                raise ValueError(f"class {c!r} is not among the detector's {sorted(by_name)}")
            wanted.add(by_name[c])
        else:
            wanted.add(int(c))
    return wanted


def _fruits(xyxy, class_ids, track_ids, names, classes) -> list[dict]:
    """The request's fruits: id = the track id when tracking is on, else the detection's
    index in the detector's output (so a pick maps back to that detection)."""
    boxes, cls, tracks = _rows(xyxy) or [], _rows(class_ids), _rows(track_ids)
    if not boxes:  # an empty frame: supervision then knows no class names to check against
        return []
    wanted = _wanted(classes, names)
    if wanted is not None and cls is None:
        raise ValueError("classes given, but the detections carry no class ids")
    fruits = []
    for i, box in enumerate(boxes):
        if wanted is not None and cls is not None and int(cls[i]) not in wanted:
            continue
        track = None if tracks is None else tracks[i]
        fid = str(i) if track is None else str(int(track))
        fruits.append({"id": fid, "box": [float(v) for v in box]})
    return fruits


def fruits_from_ultralytics(results, classes: Iterable[int | str] | None = None) -> list[dict]:
    """Fruits of one image's Ultralytics ``Results`` (or the one-item list ``model(image)``
    and ``model.track(image, persist=True)`` return); ``classes`` keeps those class ids or
    names (``results.names``). Boxes are ``boxes.xyxy``; ids are ``boxes.id`` when tracking."""
    if isinstance(results, list | tuple):
        if len(results) != 1:
            raise ValueError(f"one image's results expected, got {len(results)}")
        results = results[0]
    boxes = results.boxes
    if boxes is None:
        return []
    names = dict(getattr(results, "names", None) or {})
    return _fruits(boxes.xyxy, boxes.cls, boxes.id, names, classes)


def fruits_from_supervision(
    detections, classes: Iterable[int | str] | None = None, names: Mapping[int, str] | None = None
) -> list[dict]:
    """Fruits of a ``supervision.Detections``: boxes ``xyxy``, ids ``tracker_id`` when a
    tracker set them. Class names in ``classes`` are looked up in ``names`` or, without it,
    in ``detections.data["class_name"]`` (``Detections.from_ultralytics`` fills it)."""
    if names is None:
        data = getattr(detections, "data", None) or {}
        cls, labels = _rows(detections.class_id), _rows(data.get("class_name"))
        names = dict(zip(map(int, cls), labels, strict=True)) if cls and labels else {}
    return _fruits(detections.xyxy, detections.class_id, detections.tracker_id, names, classes)


def fruits_from_coco(
    annotations: Sequence[Mapping] | Mapping,
    classes: Iterable[int | str] | None = None,
    image_id: int | str | None = None,
    categories: Sequence[Mapping] | None = None,
) -> list[dict]:
    """Fruits of COCO annotations or detection results (``bbox`` = [x, y, width, height]):
    a list of them, or a whole COCO document (its ``categories`` then name the classes).
    ``image_id`` keeps one image's; ids are the annotations' ``id``, else their index."""
    if isinstance(annotations, Mapping):
        categories = categories or annotations.get("categories")
        annotations = annotations.get("annotations", [])
    names = {int(c["id"]): c["name"] for c in categories or []}
    wanted = _wanted(classes, names)
    fruits = []
    for i, ann in enumerate(annotations):
        if image_id is not None and ann.get("image_id") != image_id:
            continue
        if wanted is not None and int(ann["category_id"]) not in wanted:
            continue
        x, y, w, h = (float(v) for v in ann["bbox"])
        fruits.append({"id": str(ann.get("id", i)), "box": [x, y, x + w, y + h]})
    return fruits
