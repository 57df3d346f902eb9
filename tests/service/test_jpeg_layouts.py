"""JPEG layouts that cameras and libraries write (issue 30), through the check the service runs
on every image (service.runtime.decode.decode_image under the settings' limits): each whole
layout is accepted with the pixels a standard decoder gives, and each cut short at several points is
refused; every real photo under ../shared/real is accepted, and a phone camera's photo ranks
through POST /rank. Frames whose coding the check cannot verify (arithmetic, lossless,
hierarchical) are refused by name.

The layouts are made here with OpenCV (and Pillow for CMYK and MPO, where it is installed) or
spliced by hand where no encoder writes them: the extra restart marker before the end marker,
an Exif thumbnail, trailers after the end marker."""

from __future__ import annotations

import io
import json
import struct
from collections.abc import Callable
from functools import cache
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pytest
from fastapi.testclient import TestClient

from service.core.domain import Limits
from service.core.errors import BadInput, ServiceError
from service.http.app import create_app
from service.runtime.decode import decode_image
from service.runtime.imageio import CORRUPT, UNCHECKED_CODING, declared_size
from tests.live import MOTION_VIDEO, make_settings, stored_for

ROOT = Path(__file__).resolve().parents[2]
REAL = ROOT.parent / "shared" / "real"
REAL_ABSENT = "../shared/real is absent: real photos not available"
CAMERA_PHOTO = REAL / "camera" / "images" / "20260322_145207.jpg"  # EXIF orientation 6
EOI = b"\xff\xd9"
REDUCED = {1: cv2.IMREAD_COLOR, 8: cv2.IMREAD_REDUCED_COLOR_8}  # the service decodes at both
# A record like the one the camera photos carry after their end marker (a capture time).
PHONE_TRAILER = b"\x00\x00\x01\x0a\x0e\x00\x00\x00Image_UTC_Data1774171269197" + bytes(60)


@pytest.fixture(scope="module")
def limits() -> Limits:
    return make_settings().limits()


def accepts(data: bytes, limits: Limits, reduce: int = 1) -> np.ndarray:
    return decode_image(data, limits.max_image_bytes, limits.max_image_pixels, reduce)


# ------------------------------------------------------------------------------ the corpus


@cache
def picture() -> np.ndarray:
    """203 x 157 (no multiple of 8 or 16, as 3000 is not of 16): a gradient under blurred
    noise, so every block codes data, and the last block, far from mid-grey, shows a cut."""
    h, w = 157, 203
    yy, xx = np.mgrid[0:h, 0:w]
    base = np.stack([40 + 150 * xx / w, 60 + 120 * yy / h, 200 - 100 * xx / w], axis=-1)
    noise = cv2.GaussianBlur(np.random.default_rng(30).normal(0, 40, (h, w, 3)), (0, 0), 1.5)
    return np.clip(base + noise, 0, 255).astype(np.uint8)


def grey_picture() -> np.ndarray:
    return cv2.cvtColor(picture(), cv2.COLOR_BGR2GRAY)


def encode(image: np.ndarray, *params: int) -> bytes:
    ok, buf = cv2.imencode(".jpg", image, [cv2.IMWRITE_JPEG_QUALITY, 92, *params])
    assert ok
    return buf.tobytes()


def scans(data: bytes) -> list[tuple[int, int, int]]:
    """(header, start, stop) of each scan up to the first end marker: the offset of its SOS
    marker and the span of its entropy-coded data."""
    out, i = [], 2
    while data[i + 1] != 0xD9:
        marker, (length,) = data[i + 1], struct.unpack(">H", data[i + 2 : i + 4])
        header, i = i, i + 2 + length
        if marker != 0xDA:
            continue
        start = i
        while data[i] != 0xFF or data[i + 1] in (0x00, 0xFF, *range(0xD0, 0xD8)):
            i += 1  # stuffed bytes, restart markers and fill bytes are inside the scan
        out.append((header, start, i))
    return out


def restart_markers(data: bytes, start: int, stop: int) -> list[int]:
    return [k for k in range(start, stop - 1) if data[k] == 0xFF and 0xD0 <= data[k + 1] <= 0xD7]


def with_final_restart(data: bytes, fill: bytes = b"") -> bytes:
    """``data`` with each scan closed by one restart marker more (numbered on from the last),
    as the camera photos' scan is, then ``fill`` bytes 0xFF: libjpeg reads past both."""
    for _, start, stop in reversed(scans(data)):
        n = len(restart_markers(data, start, stop))
        data = data[:stop] + bytes([0xFF, 0xD0 + n % 8]) + fill + data[stop:]
    return data


def without_jfif(data: bytes) -> bytes:
    """Cameras write no JFIF segment: the Exif one comes first."""
    (length,) = struct.unpack(">H", data[4:6])
    return data[:2] + data[4 + length :] if data[2:4] == b"\xff\xe0" else data


def exif_segment(orientation: int, thumbnail: bytes) -> bytes:
    """APP1 Exif as phone cameras write it: IFD0 with the orientation, IFD1 pointing at a JPEG
    thumbnail, whose own start and end markers sit inside the segment."""
    ifd1 = 8 + 2 + 12 + 4
    thumb_at = ifd1 + 2 + 3 * 12 + 4
    tiff = b"II*\x00" + struct.pack("<IH", 8, 1)
    tiff += struct.pack("<HHIHHI", 0x0112, 3, 1, orientation, 0, ifd1)
    tiff += struct.pack("<HHHIHH", 3, 0x0103, 3, 1, 6, 0)  # compression: JPEG
    tiff += struct.pack("<HHII", 0x0201, 4, 1, thumb_at)
    tiff += struct.pack("<HHIII", 0x0202, 4, 1, len(thumbnail), 0)
    payload = b"Exif\x00\x00" + tiff + thumbnail
    return b"\xff\xe1" + struct.pack(">H", len(payload) + 2) + payload


def after_soi(data: bytes, segment: bytes) -> bytes:
    return data[:2] + segment + data[2:]


def thumbnail() -> bytes:
    return encode(cv2.resize(picture(), (40, 30), interpolation=cv2.INTER_AREA))


def phone_camera() -> tuple[bytes, np.ndarray]:
    """The camera photos' layout: Exif first (orientation 6, a thumbnail), no JFIF, restart
    intervals that divide the MCUs, one more marker before the end marker, a trailer."""
    stored = np.ascontiguousarray(stored_for(picture(), 6))
    rows = -(-stored.shape[1] // 16)  # 10 MCUs a row
    data = with_final_restart(without_jfif(encode(stored, cv2.IMWRITE_JPEG_RST_INTERVAL, rows)))
    return after_soi(data, exif_segment(6, thumbnail())) + PHONE_TRAILER, picture()


def pillow(save: Callable[[Any, io.BytesIO], None]) -> bytes:
    image_module = pytest.importorskip("PIL.Image", reason="Pillow makes the CMYK and MPO files")
    buf = io.BytesIO()
    save(image_module.fromarray(np.ascontiguousarray(picture()[..., ::-1])), buf)
    return buf.getvalue()


def cmyk(progressive: bool) -> tuple[bytes, np.ndarray]:
    """CMYK with Adobe's APP14 segment, as Pillow (and print workflows) write it."""
    data = pillow(lambda im, buf: im.convert("CMYK").save(buf, "JPEG", progressive=progressive))
    assert data[2:4] == b"\xff\xee" and data[6:11] == b"Adobe"
    return data, picture()


def mpo() -> tuple[bytes, np.ndarray]:
    """A Multi-Picture file: MPF in APP2, a second JPEG after the first one's end marker."""

    def save(im: Any, buf: io.BytesIO) -> None:
        im.save(buf, "MPO", save_all=True, append_images=[im.resize((80, 60))])

    data = pillow(save)
    assert b"MPF\x00" in data[:200] and data.count(b"\xff\xd8\xff") >= 2
    return data, picture()


RST = cv2.IMWRITE_JPEG_RST_INTERVAL
PROGRESSIVE = (cv2.IMWRITE_JPEG_PROGRESSIVE, 1)
LAYOUTS: dict[str, Callable[[], tuple[bytes, np.ndarray]]] = {
    "baseline-420": lambda: (encode(picture()), picture()),
    "baseline-422": lambda: (
        encode(picture(), cv2.IMWRITE_JPEG_SAMPLING_FACTOR, cv2.IMWRITE_JPEG_SAMPLING_FACTOR_422),
        picture(),
    ),
    "baseline-444": lambda: (
        encode(picture(), cv2.IMWRITE_JPEG_SAMPLING_FACTOR, cv2.IMWRITE_JPEG_SAMPLING_FACTOR_444),
        picture(),
    ),
    "baseline-411": lambda: (
        encode(picture(), cv2.IMWRITE_JPEG_SAMPLING_FACTOR, cv2.IMWRITE_JPEG_SAMPLING_FACTOR_411),
        picture(),
    ),
    "optimized-huffman": lambda: (encode(picture(), cv2.IMWRITE_JPEG_OPTIMIZE, 1), picture()),
    "grayscale": lambda: (encode(grey_picture()), grey_picture()),
    "grayscale-restarts": lambda: (encode(grey_picture(), RST, 5), grey_picture()),
    "progressive": lambda: (encode(picture(), *PROGRESSIVE), picture()),
    "progressive-grayscale": lambda: (encode(grey_picture(), *PROGRESSIVE), grey_picture()),
    "progressive-restarts": lambda: (encode(picture(), *PROGRESSIVE, RST, 4), picture()),
    "progressive-restarts-final-rst": lambda: (
        with_final_restart(encode(picture(), *PROGRESSIVE, RST, 4)),
        picture(),
    ),
    "restarts-short-last-interval": lambda: (encode(picture(), RST, 3), picture()),
    "restarts-every-mcu": lambda: (encode(picture(), RST, 1), picture()),
    "restarts-per-row": lambda: (encode(picture(), RST, 13), picture()),
    "restarts-per-row-final-rst": lambda: (
        with_final_restart(encode(picture(), RST, 13)),
        picture(),
    ),
    "restarts-final-rst-and-fill": lambda: (
        with_final_restart(encode(picture(), RST, 3), fill=b"\xff\xff"),
        picture(),
    ),
    "exif-thumbnail": lambda: (
        after_soi(encode(picture()), exif_segment(1, thumbnail())),
        picture(),
    ),
    "phone-camera": phone_camera,
    "mpf-second-jpeg": mpo,
    "second-jpeg-after-eoi": lambda: (encode(picture()) + thumbnail(), picture()),
    "motion-photo-trailer": lambda: (encode(picture()) + MOTION_VIDEO, picture()),
    "cmyk-adobe": lambda: cmyk(progressive=False),
    "cmyk-adobe-progressive": lambda: cmyk(progressive=True),
}


@cache
def layout_bytes(name: str) -> tuple[bytes, np.ndarray]:
    """The file and the picture it shows (BGR or grey, as displayed)."""
    return LAYOUTS[name]()


def is_progressive(data: bytes) -> bool:
    return data.find(b"\xff\xc2", 0, scans(data)[0][0]) >= 0


def cut_points(data: bytes) -> list[int]:
    """Where to cut a layout short: inside each segment before the first scan (the Exif
    thumbnail among them), at and inside each scan's header, a tenth, half and nine tenths
    into each scan's data, and just before and after restart markers between two intervals
    (the last one among them)."""
    found = scans(data)
    points, i = [], 2
    while i < found[0][0]:  # the segments before the first scan
        (length,) = struct.unpack(">H", data[i + 2 : i + 4])
        points += [i + 2 + length // 2] + ([i] if i > 2 else [])
        i += 2 + length
    points += [at for header, _, _ in found for at in (header, header + 6)]
    for _, start, stop in found:
        points += [start + (stop - start) * k // 10 for k in (1, 5, 9)]
        end = len(data[:stop].rstrip(b"\xff"))  # fill bytes before the next marker
        inner = [k for k in restart_markers(data, start, stop) if k + 2 < end]  # not closing
        for k in {*inner[:1], *inner[len(inner) // 2 : len(inner) // 2 + 1], *inner[-2:]}:
            points += [k, k + 2]
    return sorted(set(points))


def test_corpus_holds_the_layouts_issue_30_names(record_property):
    named = ["baseline", "progressive", "restarts", "final-rst", "exif-thumbnail", "mpf"]
    named += ["after-eoi", "trailer", "cmyk-adobe", "grayscale", "phone-camera"]
    assert all(any(n in name for name in LAYOUTS) for n in named)
    record_property("jpeg_layouts_tested", len(LAYOUTS))
    print(f"{len(LAYOUTS)} JPEG layouts tested, each whole and cut short")


@pytest.mark.parametrize("name", LAYOUTS)
def test_accept_layout_when_whole(name, limits):
    """The service's pixels are a standard decoder's, and show the picture, not noise."""
    data, shown = layout_bytes(name)
    for reduce, flag in REDUCED.items():
        got = accepts(data, limits, reduce)
        assert np.array_equal(got, cv2.imdecode(np.frombuffer(data, np.uint8), flag)), reduce
    want = shown if shown.ndim == 3 else cv2.cvtColor(shown, cv2.COLOR_GRAY2BGR)
    assert np.abs(accepts(data, limits).astype(int) - want).mean() < 8


@pytest.mark.parametrize("name", LAYOUTS)
def test_refuse_layout_when_cut_short(name, limits):
    """Cut at each point, with nothing after (no end marker) and with an end marker put
    back (what libjpeg decodes without an error), at both decode scales. A cut that loses
    no pixel (a last refinement scan of two bytes that refines nothing) may be accepted."""
    data, _ = layout_bytes(name)
    points = cut_points(data)
    assert len(points) >= 8
    whole = {reduce: accepts(data, limits, reduce) for reduce in REDUCED}
    passed = []
    for at in points:
        for cut in (data[:at], data[:at] + EOI):
            for reduce in REDUCED:
                try:
                    got = accepts(cut, limits, reduce)
                except BadInput as err:
                    assert err.detail == CORRUPT
                else:
                    if not np.array_equal(got, whole[reduce]):
                        passed.append((at, cut.endswith(EOI), reduce))
    assert not passed, f"{len(passed)} of {4 * len(points)} cuts accepted: {passed[:6]}"


def test_refuse_progressive_cut_inside_its_last_scan(limits):
    """Its last scan refines the luma AC coefficients: every coefficient is there when it
    stops, only fine detail is lost, which a 1/8 decode (DC only) cannot show."""
    data, _ = layout_bytes("progressive")
    _, start, stop = scans(data)[-1]
    try:
        accepts(data[: (start + stop) // 2] + EOI, limits)
    except BadInput as err:
        assert err.detail == CORRUPT
    else:
        pytest.fail("accepted")


def with_frame_marker(data: bytes, sof: int) -> bytes:
    at = data.index(b"\xff\xc0")
    return data[: at + 1] + bytes([sof]) + data[at + 2 :]


@pytest.mark.parametrize(
    "sof",
    [0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF],
    ids=lambda m: f"SOF{m - 0xC0}",
)
def test_refuse_frame_coding_the_check_cannot_verify(sof, limits):
    """A baseline file whose SOF0 says another coding: libjpeg decodes it under SOF9 into
    noise without an error, so it is refused by name before decoding."""
    with pytest.raises(BadInput) as err:
        accepts(with_frame_marker(encode(picture()), sof), limits)
    assert err.value.detail == UNCHECKED_CODING


# ---------------------------------------------------------------------------- real photos


def real_photos() -> list[Path]:
    return sorted(p for p in REAL.rglob("*") if p.suffix.lower() in {".jpg", ".jpeg", ".png"})


def test_accept_every_real_photo(limits, record_property):
    """Every photo under ../shared/real, phone cameras' included, at both decode scales, with
    the pixels a standard decoder gives."""
    if not REAL.is_dir():
        pytest.skip(REAL_ABSENT)
    photos = real_photos()
    assert photos, f"no photos under {REAL}"
    refused = []
    for path in photos:
        data = path.read_bytes()
        for reduce, flag in REDUCED.items():
            try:
                got = accepts(data, limits, reduce)
            except ServiceError as err:
                refused.append(f"{path.relative_to(REAL)} at 1/{reduce}: {err.detail}")
                continue
            assert np.array_equal(got, cv2.imdecode(np.frombuffer(data, np.uint8), flag))
    assert not refused
    record_property("real_photos_accepted", len(photos))
    print(f"{len(photos)} real photos accepted")


def yolo_boxes(path: Path, width: int, height: int) -> list[dict]:
    """Boxes of a YOLO label file in pixels; the camera labels are in the photo as displayed
    (EXIF-turned): checked by eye on crops, where they frame the fruit."""
    fruits = []
    for k, line in enumerate(path.read_text().split("\n")):
        if line.strip():
            _, x, y, w, h = map(float, line.split())
            box = [(x - w / 2) * width, (y - h / 2) * height, (x + w / 2) * width]
            fruits.append({"id": f"f{k}", "box": [*box, (y + h / 2) * height]})
    return fruits


@pytest.fixture(scope="module")
def client():
    with TestClient(create_app(make_settings())) as c:
        yield c


def rank(client: TestClient, data: bytes, fruits: list[dict]):
    return client.post(
        "/rank",
        files={"image": ("photo.jpg", data, "image/jpeg")},
        data={"fruits": json.dumps(fruits)},
    )


def test_rank_phone_camera_photo_answers_200(client):
    """A 4000 x 3000 phone photo (orientation 6, restart markers, a trailer) with its own
    labelled boxes, as a robot would send it."""
    if not CAMERA_PHOTO.is_file():
        pytest.skip(REAL_ABSENT)
    data = CAMERA_PHOTO.read_bytes()
    label = CAMERA_PHOTO.parents[1] / "labels" / f"{CAMERA_PHOTO.stem}.txt"
    fruits = yolo_boxes(label, *declared_size(data))
    r = rank(client, data, fruits)
    assert r.status_code == 200, r.text
    assert sorted(r.json()["order"]) == sorted(f["id"] for f in fruits)
    assert not any(f["clipped"] for f in r.json()["fruits"])  # the boxes fit 3000 x 4000


def test_rank_arithmetic_jpeg_answers_422(client):
    r = rank(
        client, with_frame_marker(encode(picture()), 0xC9), [{"id": "a", "box": [9, 9, 60, 60]}]
    )
    assert (r.status_code, r.json()["detail"]) == (422, UNCHECKED_CODING)
