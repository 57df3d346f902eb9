"""Static int8 quantization of the ONNX model, gated against fp32 like every reduced
precision backend: onnxruntime QDQ, or an OpenVINO IR made by NNCF (``--runtime openvino``).

    python -m export.quantize --model weights/glseqnet.onnx --data data/gh-val \
        --calibration-data data/gh-train [--runtime openvino] [--card]

Calibrates on the first ``--calibration`` states of ``--calibration-data`` (the service's own
preprocessing), writes the int8 model beside the fp32 one (``glseqnet-int8.onnx`` or
``glseqnet-int8.xml`` + ``.bin``, where the ``onnxruntime-int8`` and ``openvino-int8``
backends look for it), runs the export's precision gate on every state of ``--data`` and
times both models on the paper's input (one 112 global, five 56 local, batch 1; and the
boxes for a model that takes them). ``--card`` records the files, their digests and the gate
in ``model.json``, so that ``GLSEQ_BACKEND=auto`` may choose it. ``python -m export.export``
does the onnxruntime one on every export. The last line printed is one JSON object.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path

from export.dataset import load_states
from export.gates import precision_gates, state_inputs
from service.runtime.card import ModelCard, PrecisionGate, Quantization, file_sha256
from service.runtime.preprocess import PreprocessConfig
from service.runtime.selection import OPENVINO_INT8, int8_path, load_backend, openvino_int8_path
from service.runtime.timing import median_ms

CALIBRATION_STATES = 200
# NNCF's recipe that passed the gate on the shipped weights (docs/latency.md): int8
# convolutions only. The default (CNN) recipe also quantizes the residual adds and the
# attention and head matmuls, and made another first choice than fp32 on 5% of the states.
OPENVINO_METHOD = "nncf transformer preset mixed, convolutions only"


def calibration_inputs(
    data: Path, pcfg: PreprocessConfig, with_boxes: bool = False, n: int = CALIBRATION_STATES
) -> list[dict]:
    """Model inputs of the first ``n`` states of ``data``."""
    return state_inputs(load_states(data)[:n], pcfg, with_boxes)


def quantize(model: Path, out: Path, inputs: list[dict]) -> None:
    """QDQ int8: per-channel signed weights, unsigned activations calibrated on ``inputs``
    (named model inputs, as ``state_inputs`` makes them)."""
    from onnxruntime.quantization import (
        CalibrationDataReader,
        QuantFormat,
        QuantType,
        quantize_static,
    )
    from onnxruntime.quantization.shape_inference import quant_pre_process

    class Reader(CalibrationDataReader):
        def __init__(self):
            self.it = iter(inputs)

        def get_next(self):
            return next(self.it, None)

    out.parent.mkdir(parents=True, exist_ok=True)
    pre = out.with_name(out.stem + ".pre.onnx")
    quant_pre_process(str(model), str(pre))
    try:
        quantize_static(
            str(pre),
            str(out),
            Reader(),
            quant_format=QuantFormat.QDQ,
            activation_type=QuantType.QUInt8,
            weight_type=QuantType.QInt8,
            per_channel=True,
        )
    finally:
        pre.unlink(missing_ok=True)


def quantize_openvino(model: Path, out: Path, inputs: list[dict]) -> None:
    """NNCF post-training int8 of the ONNX ``model`` as an OpenVINO IR (``out``, an .xml,
    with its .bin beside it): int8 convolutions, activations calibrated on ``inputs`` (named
    model inputs, as ``state_inputs`` makes them); the rest stays fp32."""
    from service.runtime.backends import import_openvino

    ov = import_openvino()  # before nncf, which imports openvino too
    import nncf

    quantized = nncf.quantize(
        ov.Core().read_model(str(model)),
        nncf.Dataset(inputs),
        preset=nncf.QuantizationPreset.MIXED,
        model_type=nncf.ModelType.TRANSFORMER,  # residual adds are left in float
        subset_size=len(inputs),
        ignored_scope=nncf.IgnoredScope(types=["MatMul"]),
    )
    out.parent.mkdir(parents=True, exist_ok=True)
    ov.save_model(quantized, str(out), compress_to_fp16=False)


RUNTIMES = {  # --runtime: (backend kind, where it lies, how it is made, card artifact)
    "onnxruntime": ("onnxruntime-int8", int8_path, quantize, "onnx_int8"),
    "openvino": (OPENVINO_INT8, openvino_int8_path, quantize_openvino, "openvino_int8"),
}


def recorded(
    card: ModelCard, runtime: str, out: Path, quantization: Quantization, gate: PrecisionGate
) -> ModelCard:
    """``card`` with the int8 model of ``runtime`` (its files, digests, calibration, gate)."""
    kind, _, _, artifact = RUNTIMES[runtime]
    card = card.with_artifact(artifact, out)
    gates = {**card.precision_gates, kind: gate}
    if runtime == "onnxruntime":
        return dataclasses.replace(card, quantization=quantization, precision_gates=gates)
    weights = out.with_suffix(".bin")
    return dataclasses.replace(
        card,
        openvino_quantization=quantization,
        precision_gates=gates,
        sha256={**card.sha256, weights.name: file_sha256(weights)},
    )


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--model", type=Path, default=Path("weights/glseqnet.onnx"))
    ap.add_argument("--data", type=Path, required=True, help="states the gate runs on")
    ap.add_argument("--calibration-data", type=Path, default=None, help="default: --data")
    ap.add_argument("--calibration", type=int, default=CALIBRATION_STATES)
    ap.add_argument("--runtime", choices=sorted(RUNTIMES), default="onnxruntime")
    ap.add_argument("--card", action="store_true", help="record the int8 model in model.json")
    ap.add_argument("--runs", type=int, default=300)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args(argv)
    card_path = args.model.parent / "model.json"
    card = ModelCard.load(card_path)
    pcfg = card.preprocess
    calibration = args.calibration_data or args.data
    inputs = calibration_inputs(calibration, pcfg, card.needs_boxes, args.calibration)
    kind, where, make, _ = RUNTIMES[args.runtime]
    out = where(args.model)
    make(args.model, out, inputs)
    gate = precision_gates(args.model, pcfg, args.data, (kind,))[kind]
    paper = card.dummy_inputs()
    report = {
        "model": str(args.model),
        "int8": str(out),
        "backend": kind,
        "threads": args.threads,
        "gate": gate.to_dict(),
    }
    for name, backend_kind in (("fp32", "onnxruntime"), ("int8", kind)):
        backend = load_backend(backend_kind, args.model, args.threads)
        report[f"{name}_p50_ms"] = median_ms(backend, paper, args.runs, 30)
    if args.card:
        method = OPENVINO_METHOD if args.runtime == "openvino" else None
        quantization = Quantization(str(calibration), len(inputs), method)
        recorded(card, args.runtime, out, quantization, gate).save(card_path)
    print(
        f"fp32 {report['fp32_p50_ms']:.2f} ms, {kind} {report['int8_p50_ms']:.2f} ms; gate "
        f"{'passed' if gate.passed else 'FAILED'}: first choice as fp32 on "
        f"{gate.top1_agreement:.3f} of {gate.states} states, Top-1 {gate.top1:.3f} "
        f"(fp32 {gate.top1_fp32:.3f}), PMR {gate.pmr:.3f} (fp32 {gate.pmr_fp32:.3f})"
    )
    print(json.dumps(report))


if __name__ == "__main__":
    main()
