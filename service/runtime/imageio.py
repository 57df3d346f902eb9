"""Image bytes -> what they hold, read from the file's structure alone: refusing what is not
a whole JPEG or PNG within the limits, before anything is decoded. The decode itself, which
takes the layout read here, is ``service.runtime.decode``.

The declared size is read from the header before anything is decoded, so a small file that
claims a huge picture (a decompression bomb) is refused without allocating it.

Orientation: the EXIF orientation (a JPEG's APP1 Exif segment, a PNG's eXIf chunk) is
applied, as OpenCV's ``imread``/``imdecode``, Pillow's ``exif_transpose`` and detector
pipelines apply it: sizes and boxes are in the image as displayed. OpenCV applies it while
decoding, here as in training and evaluation, so all of them see the same pixels; the header
is read for it only to know the displayed size before decoding.

Completeness: the file is walked up to its end marker (JPEG EOI, PNG IEND); what follows
it (a motion photo's video) is ignored, a file that stops before it is refused. A JPEG cut
short and given an end marker back decodes without an error (libjpeg fills the missing
blocks with grey): its restart markers are counted here, and the decode probes for the
rest (``service.runtime.decode``). A scan may end with one restart marker more than its
intervals need (some phone cameras write one after the last interval, which libjpeg reads
past): only a whole scan can hold it.

Coding: only Huffman-coded baseline, extended and progressive JPEGs are accepted. Arithmetic
(SOF9-SOF15), lossless (SOF3) and hierarchical (SOF5-SOF7) frames are refused by name: the
checks above rest on Huffman coding, and libjpeg decodes a Huffman scan under an arithmetic
frame header without an error, into noise.
"""

from __future__ import annotations

import base64
import binascii
import re
import struct
from dataclasses import dataclass, field

from service.core.errors import BadInput, ServiceError, TooLarge, UnsupportedMedia

JPEG_MAGIC = b"\xff\xd8\xff"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
_SOF = {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF}
_SEQUENTIAL_HUFFMAN = {0xC0, 0xC1}  # baseline and extended: the last-block test holds
_PROGRESSIVE = 0xC2  # the one progressive coding accepted (Huffman, not hierarchical)
_CHECKED = _SEQUENTIAL_HUFFMAN | {_PROGRESSIVE}  # the codings the truncation checks verify
_ALL = (1 << 64) - 1  # coefficients 0..63 of a block
_SCAN_END = re.compile(rb"\xff(?=[^\x00\xd0-\xd7\xff])")  # the marker after a scan's data
_RESTART = re.compile(rb"\xff[\xd0-\xd7]")
CORRUPT = "image is corrupt or truncated"
UNCHECKED_CODING = (
    "image must be a baseline or progressive JPEG (not arithmetic, lossless or hierarchical)"
)
IMAGE_FRAME = "exif-oriented"  # the frame of every box, in requests and answers


def image_kind(data: bytes) -> str:
    if data.startswith(JPEG_MAGIC):
        return "jpeg"
    if data.startswith(PNG_MAGIC):
        return "png"
    raise UnsupportedMedia("image must be JPEG or PNG")


@dataclass(frozen=True)
class Layout:
    """What the walk over a file's segments or chunks found."""

    kind: str  # "jpeg" or "png"
    width: int  # as stored, before the orientation
    height: int
    orientation: int = 1  # EXIF orientation 1..8; 5 to 8 swap width and height
    end: int = 0  # offset just past the end marker; 0: not walked that far
    # JPEG: a cut shows as a flat grey last block. So for one sequential Huffman scan of one
    # or three components (most cameras' output), unless its last restart interval is one MCU
    # (decoded from zero bits when cut); a missing CMYK block decodes to another grey.
    grey_if_cut: bool = True
    # JPEG: progressive (several scans, the last ones refining detail that a 1/8 decode, DC
    # only, does not show; the cut check then compares full decodes).
    progressive: bool = False
    # (width, height) as displayed, the frame boxes are in: set with the layout, so that the
    # decode reads it without a call back into this module.
    size: tuple[int, int] = field(init=False)

    def __post_init__(self) -> None:
        turned = self.orientation >= 5
        size = (self.height, self.width) if turned else (self.width, self.height)
        object.__setattr__(self, "size", size)  # frozen: set once, here


def _exif_orientation(tiff: bytes) -> int:
    """The orientation tag (0x0112) of IFD0 of a TIFF-structured Exif block; 1 if absent."""
    order = {b"II": "<", b"MM": ">"}.get(tiff[:2])
    if order is None or len(tiff) < 8:
        return 1
    magic, ifd = struct.unpack(order + "HI", tiff[2:8])
    if magic != 42 or ifd + 2 > len(tiff):
        return 1
    (count,) = struct.unpack(order + "H", tiff[ifd : ifd + 2])
    for k in range(count):
        at = ifd + 2 + 12 * k
        if at + 10 > len(tiff):
            break
        tag, _, _, value = struct.unpack(order + "HHIH", tiff[at : at + 10])
        if tag == 0x0112:
            return value if 1 <= value <= 8 else 1
    return 1


def _ceil(a: int, b: int) -> int:
    return -(-a // b)


def _scan_units(sof: bytes, scan_components: list[int]) -> int:
    """MCUs of a scan (blocks, for a one-component scan), from the frame header ``sof``."""
    h, w = struct.unpack(">HH", sof[1:5])
    comps = {sof[6 + 3 * k]: (sof[7 + 3 * k] >> 4, sof[7 + 3 * k] & 15) for k in range(sof[5])}
    hmax = max(c[0] for c in comps.values())
    vmax = max(c[1] for c in comps.values())
    if len(scan_components) > 1:
        return _ceil(w, 8 * hmax) * _ceil(h, 8 * vmax)
    hi, vi = comps.get(scan_components[0], (hmax, vmax))
    return _ceil(_ceil(w * hi, hmax), 8) * _ceil(_ceil(h * vi, vmax), 8)


def _restarts_whole(data: bytes, start: int, stop: int, units: int, interval: int) -> bool:
    """Whether the scan data ``data[start:stop]`` holds a restart marker between every two of
    its ``units`` MCUs' intervals. A JPEG cut just before a marker and given an end marker back
    has fewer, and the filler probe cannot see that cut: libjpeg skips filler where it expects
    a marker."""
    expected = _ceil(units, interval) - 1
    found = len(_RESTART.findall(data, start, stop))
    if found == expected:
        return True
    # Some phone cameras (issue 30) write one more marker after the last interval, right
    # before the end marker, and libjpeg reads past it. A file cut short keeps only the
    # markers before its cut: one more than expected, closing the scan, is a whole scan.
    last = stop
    while last > start and data[last - 1] == 0xFF:  # fill bytes before the next marker
        last -= 1
    at_end = last - start >= 2 and data[last - 2] == 0xFF and 0xD0 <= data[last - 1] <= 0xD7
    return found == expected + 1 and at_end


def _jpeg_layout(data: bytes, header_only: bool) -> Layout:
    n = len(data)
    i, frame, coding, orientation, restart, scans, exif_seen = 2, b"", 0, 1, 0, 0, False
    components: set[int] = set()
    scanned: set[int] = set()
    lone_last = False  # the last restart interval is one MCU
    final: dict[int, int] = {}  # coefficients sent in full (a bit mask), per component id
    while i + 2 <= n:
        if data[i] != 0xFF:  # stray bytes between segments, which libjpeg skips too
            i += 1
            continue
        marker = data[i + 1]
        if marker == 0xFF:
            i += 1
            continue
        if marker == 0x01 or 0xD0 <= marker <= 0xD7:
            i += 2
            continue
        if marker in (0xD8, 0xD9):
            if marker == 0xD8 or not scans or not components <= scanned:
                break
            if coding == _PROGRESSIVE and any(final.get(c) != _ALL for c in components):
                break  # a scan is missing: cut between two, and an end marker appended
            h, w = struct.unpack(">HH", frame[1:5])
            grey = scans == 1 and coding in _SEQUENTIAL_HUFFMAN and len(components) in (1, 3)
            grey = grey and not lone_last
            return Layout("jpeg", w, h, orientation, i + 2, grey, coding == _PROGRESSIVE)
        if i + 4 > n:
            break
        (length,) = struct.unpack(">H", data[i + 2 : i + 4])
        seg = data[i + 4 : i + 2 + length]
        if length < 2 or len(seg) != length - 2:
            break
        if marker in _SOF and not frame:
            if len(seg) < 6 or not seg[5] or len(seg) < 6 + 3 * seg[5]:
                break
            if not all(1 <= f >> 4 <= 4 and 1 <= f & 15 <= 4 for f in seg[7 : 6 + 3 * seg[5] : 3]):
                break  # sampling factors outside 1..4
            if marker not in _CHECKED:
                raise BadInput(UNCHECKED_CODING)
            frame, coding = seg, marker
            components = {seg[6 + 3 * k] for k in range(seg[5])}
            if header_only:
                h, w = struct.unpack(">HH", frame[1:5])
                return Layout("jpeg", w, h)
        elif marker == 0xE1 and seg.startswith(b"Exif\x00\x00") and not (exif_seen or scans):
            exif_seen = True  # the first Exif segment before the first scan, as OpenCV reads
            orientation = _exif_orientation(seg[6:])
        elif marker == 0xDD and len(seg) >= 2:
            (restart,) = struct.unpack(">H", seg[:2])
        elif marker == 0xDA:
            if not frame or not seg or len(seg) < 1 + 2 * seg[0]:
                break
            ids = [seg[1 + 2 * k] for k in range(seg[0])]
            scanned.update(ids)
            ss, se, approx = seg[1 + 2 * len(ids) : 4 + 2 * len(ids)].ljust(3, b"\x00")
            if approx & 15 == 0:  # the last bit of coefficients ss..se
                for c in ids:
                    final[c] = final.get(c, 0) | ((1 << (se + 1)) - (1 << ss))
            scans += 1
            start = i + 2 + length
            found = _SCAN_END.search(data, start)
            if found is None:
                break
            units = _scan_units(frame, ids)
            if restart and not _restarts_whole(data, start, found.start(), units, restart):
                break  # restart intervals missing: cut at one, and an end marker appended
            # libjpeg decodes the first MCU past a cut from zero bits, not grey: a cut at the
            # last marker before a one-MCU interval leaves no grey block.
            lone_last = bool(restart) and (units - 1) % restart == 0
            i = found.start()
            continue
        i += 2 + length
    raise BadInput(CORRUPT)


def _png_layout(data: bytes, header_only: bool) -> Layout:
    if len(data) < 33 or data[12:16] != b"IHDR":
        raise BadInput(CORRUPT)
    w, h = struct.unpack(">II", data[16:24])
    if header_only:
        return Layout("png", w, h)
    i, n, orientation, exif_seen = 8, len(data), 1, False
    while i + 12 <= n:
        length, ctype = struct.unpack(">I4s", data[i : i + 8])
        end = i + 12 + length
        if end > n:
            break
        if ctype == b"IEND":
            return Layout("png", w, h, orientation, end)
        if ctype == b"eXIf" and not exif_seen:
            exif_seen = True
            tiff = data[i + 8 : end - 4]
            orientation = _exif_orientation(tiff[6:] if tiff.startswith(b"Exif\x00\x00") else tiff)
        i = end
    raise BadInput(CORRUPT)


def layout(data: bytes, header_only: bool = False) -> Layout:
    """The file's structure; ``header_only`` stops at the stored size (no orientation, no
    end). A file that does not reach its end marker is BadInput."""
    if image_kind(data) == "png":
        return _png_layout(data, header_only)
    return _jpeg_layout(data, header_only)


def declared_size(data: bytes) -> tuple[int, int]:
    """(width, height) as displayed (EXIF orientation applied), without decoding."""
    return layout(data).size


def check_aspect(data: bytes, max_aspect: float) -> None:
    """Refuses an image whose long side exceeds ``max_aspect`` times its short side, from its
    header alone; every other problem is left to ``check_image``."""
    try:
        lay = layout(data, header_only=True)
    except ServiceError:
        return
    short, long = sorted((lay.width, lay.height))
    if short > 0 and long > max_aspect * short:
        raise BadInput(f"image aspect ratio exceeds {max_aspect:g}:1")


def check_image(data: bytes, max_bytes: int, max_pixels: int) -> tuple[str, int, int]:
    """(kind, width, height) of a whole JPEG/PNG within the limits, read from its header;
    width and height are as displayed (EXIF orientation applied)."""
    lay = read_checked(data, max_bytes, max_pixels)
    w, h = lay.size
    return lay.kind, w, h


def read_checked(
    data: bytes, max_bytes: int, max_pixels: int, max_aspect: float | None = None
) -> Layout:
    """The layout of a whole JPEG/PNG within the limits (``size``: as displayed); with
    ``max_aspect``, the aspect is checked first (``check_aspect``)."""
    if max_aspect is not None:
        check_aspect(data, max_aspect)
    if not data:
        raise BadInput("image is empty")
    if len(data) > max_bytes:
        raise TooLarge(f"image exceeds {max_bytes} bytes")
    lay = layout(data)
    w, h = lay.size
    if w <= 0 or h <= 0:
        raise BadInput(CORRUPT)
    if w * h > max_pixels:
        raise TooLarge(f"image exceeds {max_pixels} pixels")
    return lay


# Line breaks (MIME wraps at 76 columns) and spaces go; the URL-safe alphabet maps to the
# standard one; padding is restored.
_BASE64_FORMS = str.maketrans({"\n": None, "\r": None, " ": None, "\t": None, "-": "+", "_": "/"})


def decode_base64(text: str, max_bytes: int) -> bytes:
    """Bytes of a base64 image: standard or URL-safe, wrapped or not, padded or not, or a
    ``data:`` URL."""
    if not isinstance(text, str) or not text:
        raise BadInput("image must be a non-empty base64 string")
    if text.startswith("data:") and "," in text:
        text = text.split(",", 1)[1]
    if len(text) > (max_bytes * 4) // 3 + 8:  # the line breaks of wrapped text included
        text = text.translate(_BASE64_FORMS)
        if len(text) > (max_bytes * 4) // 3 + 8:
            raise TooLarge(f"image exceeds {max_bytes} bytes")
    try:
        return base64.b64decode(text, validate=True)
    except (binascii.Error, ValueError):
        pass  # the other forms cost a second pass
    text = text.translate(_BASE64_FORMS).rstrip("=")
    if len(text) % 4 == 1:
        raise BadInput("image is not valid base64")
    try:
        return base64.b64decode(text + "=" * (-len(text) % 4), validate=True)
    except (binascii.Error, ValueError) as exc:
        raise BadInput("image is not valid base64") from exc
