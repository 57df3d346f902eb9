"""Which backend serves: build one by name, or choose the fastest the model card allows.

``GLSEQ_BACKEND=auto`` times fp32 onnxruntime and every reduced-precision backend that is
installed and passed its precision gate in the card, on synthetic states and on real
clusters (``PrecisionGate.serves``), and keeps the fastest (fp32 onnxruntime alone is served
untimed).

Every ONNX kind is named by the fp32 ONNX file; its reduced-precision model lies beside it
(``int8_path``, ``openvino_int8_path``)."""

from __future__ import annotations

import logging
from pathlib import Path

from service.runtime.backends import (
    Backend,
    BackendError,
    OnnxRuntimeBackend,
    OpenVinoBackend,
    TorchScriptBackend,
)
from service.runtime.card import ModelCard
from service.runtime.timing import median_ms

log = logging.getLogger(__name__)

# Used only after passing the export's precision gate against fp32 onnxruntime.
REDUCED_PRECISION = ("openvino-bf16", "onnxruntime-int8")
# Made and gated by ``python -m export.quantize --runtime openvino`` only, not every export.
OPENVINO_INT8 = "openvino-int8"
# Medians of 12 runs after 3: 35 runs took 0.86 s (fp32 onnxruntime) and 0.61 s (OpenVINO
# int8) of a 4.3 to 4.7 s start on the AMD EPYC; there the two differ by more than a third
# (22.26 against 13.85 ms p50, docs/latency.md), far beyond the spread of 12 runs.
AUTO_RUNS, AUTO_WARMUP = 12, 3


def int8_path(onnx_path: str | Path) -> Path:
    """Where the int8 (QDQ) model of an fp32 ONNX file lives: beside it, ``-int8`` added."""
    p = Path(onnx_path)
    return p.with_name(f"{p.stem}-int8{p.suffix}")


def openvino_int8_path(onnx_path: str | Path) -> Path:
    """Where the OpenVINO int8 IR of an fp32 ONNX file lives: beside it, ``-int8.xml`` (and
    its weights, ``-int8.bin``)."""
    p = Path(onnx_path)
    return p.with_name(f"{p.stem}-int8.xml")


def load_backend(kind: str, model_path: str | Path, threads: int = 0, spin: str = "run") -> Backend:
    """The backend ``kind`` on ``model_path`` (the fp32 ONNX file for every ONNX kind)."""
    if kind == "onnxruntime":
        return OnnxRuntimeBackend(model_path, intra_threads=threads, spin=spin)
    if kind == "torchscript":
        return TorchScriptBackend(model_path, threads=threads)
    if kind == "onnxruntime-int8":
        path = int8_path(model_path)
        if not path.is_file():
            raise BackendError(f"no int8 model {path} (python -m export.quantize makes it)")
        return OnnxRuntimeBackend(path, intra_threads=threads, spin=spin, name=kind)
    if kind == "openvino":
        return OpenVinoBackend(model_path, "f32", threads)
    if kind == "openvino-bf16":
        return OpenVinoBackend(model_path, "bf16", threads)
    if kind == OPENVINO_INT8:
        path = openvino_int8_path(model_path)
        if not path.is_file():
            raise BackendError(
                f"no OpenVINO int8 model {path} (python -m export.quantize --runtime openvino)"
            )
        # The layers left in float run in fp32, as the precision gate measured them.
        return OpenVinoBackend(path, "f32", threads, name=kind)
    raise ValueError(f"unknown backend {kind!r}")


def not_reduced(kind: str, backend) -> str | None:
    """Why ``backend`` would not run ``kind``'s reduced precision on this CPU, or None: a
    gate measured on full-precision arithmetic says nothing about the reduced one, and
    ``auto`` has no reason to time it."""
    want = {"openvino-bf16": "bf16"}.get(kind)
    got = getattr(backend, "computes_in", None)
    if want is None or got is None or got == want:
        return None
    return (
        f"this CPU runs {kind} in {got} (no AVX512-BF16 or AMX): gate it on a CPU with native "
        f"{want}"
    )


def auto_candidates(
    card: ModelCard, onnx_path: Path, threads: int, spin: str = "run"
) -> list[Backend]:
    """fp32 onnxruntime, then each installed reduced-precision backend whose precision gate
    in the model card passed. OpenVINO bf16 is left out on a CPU that computes it in f32 (no
    AVX512-BF16 or AMX): not what its gate measured, and timing it only delays the start."""
    candidates: list[Backend] = [OnnxRuntimeBackend(onnx_path, intra_threads=threads, spin=spin)]
    for kind in (*REDUCED_PRECISION, OPENVINO_INT8):
        gate = card.gate(kind)
        if gate is None or not gate.serves:
            if gate is not None and gate.passed:
                log.info("auto: %s left out: not gated on real clusters without a change", kind)
            continue
        try:
            backend = load_backend(kind, onnx_path, threads, spin)
        except BackendError as exc:  # not installed here, or its compiler refused the graph
            lines = [line for line in str(exc).splitlines() if line.strip()] or [repr(exc)]
            reason = lines[0] if len(lines) == 1 else f"{lines[0]} ... {lines[-1]}"
            log.info("auto: %s left out: %s", kind, reason)
            continue
        why = not_reduced(kind, backend)
        if why is not None:
            log.info("auto: %s left out: %s", kind, why)
            continue
        candidates.append(backend)
    return candidates


def auto_backend(card: ModelCard, onnx_path: Path, threads: int, spin: str = "run") -> Backend:
    """The fastest of ``auto_candidates`` on the paper's input; fp32 onnxruntime untimed
    when it is the only one (the serving install, or no gate passed)."""
    candidates = auto_candidates(card, onnx_path, threads, spin)
    if len(candidates) == 1:
        log.info("auto chose onnxruntime: no reduced-precision backend passed its gates here")
        return candidates[0]
    x = card.dummy_inputs()
    timings = {b.name: median_ms(b, x, AUTO_RUNS, AUTO_WARMUP) for b in candidates}
    chosen = min(candidates, key=lambda b: timings[b.name])
    # Backends that passed every gate answer alike, but a timing race may pick another one at
    # the next start: the log says which served and why, and GLSEQ_BACKEND pins it.
    log.info(
        "auto chose %s (median ms: %s); set GLSEQ_BACKEND=%s to keep it",
        chosen.name,
        ", ".join(f"{k} {v:.2f}" for k, v in timings.items()),
        chosen.name,
    )
    return chosen


def open_backend(
    card: ModelCard, model_path: str | Path, kind: str | None, threads: int = 0, spin: str = "run"
) -> Backend:
    """The backend ``kind`` (default: the one ``model_path``'s suffix names; "auto": the
    fastest allowed), on the card's file for that format when ``model_path`` is the other's."""
    path = Path(model_path)
    kind = kind or ("torchscript" if path.suffix == ".ts" else "onnxruntime")
    wanted, suffix = ("torchscript", ".ts") if kind == "torchscript" else ("onnx", ".onnx")
    artifact = getattr(card.artifacts, wanted)
    if artifact and path.suffix != suffix:
        path = path.parent / artifact
    if kind == "auto":
        return auto_backend(card, path, threads, spin)
    return load_backend(kind, path, threads, spin)
