"""Static int8 (QDQ) quantization of the ONNX model, gated against fp32 like every reduced
precision backend.

    python -m export.quantize --model weights/glseqnet.onnx --data data/val \
        --calibration-data data/train [--card]

Calibrates on the first ``--calibration`` states of ``--calibration-data`` (the service's own
preprocessing), writes the QDQ model beside the fp32 one (``glseqnet-int8.onnx``, where the
``onnxruntime-int8`` backend looks for it), runs the export's parity gate on every state of
``--data`` and times both models on the paper's input (one 112 global, five 56 local, batch
1; and the boxes for a model that takes them). ``--card`` records the file, its digest and
the gate in ``model.json``, so that ``GLSEQ_BACKEND=auto`` may choose it. ``python -m
export.export`` does the same on every export. The last line printed is one JSON object.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path

from export.dataset import load_states
from export.gates import precision_gates, state_inputs
from service.backends import OnnxRuntimeBackend
from service.card import ModelCard, Quantization
from service.preprocess import PreprocessConfig
from service.selection import int8_path
from service.timing import median_ms

CALIBRATION_STATES = 200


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


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--model", type=Path, default=Path("weights/glseqnet.onnx"))
    ap.add_argument("--data", type=Path, required=True, help="states the gate runs on")
    ap.add_argument("--calibration-data", type=Path, default=None, help="default: --data")
    ap.add_argument("--calibration", type=int, default=CALIBRATION_STATES)
    ap.add_argument("--card", action="store_true", help="record the int8 model in model.json")
    ap.add_argument("--runs", type=int, default=300)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args(argv)
    card_path = args.model.parent / "model.json"
    card = ModelCard.load(card_path)
    pcfg = card.preprocess
    calibration = args.calibration_data or args.data
    inputs = calibration_inputs(calibration, pcfg, card.needs_boxes, args.calibration)
    out = int8_path(args.model)
    quantize(args.model, out, inputs)
    gate = precision_gates(args.model, pcfg, args.data, ("onnxruntime-int8",))["onnxruntime-int8"]
    paper = card.dummy_inputs()
    report = {
        "model": str(args.model),
        "int8": str(out),
        "threads": args.threads,
        "gate": gate.to_dict(),
    }
    for name, path in (("fp32", args.model), ("int8", out)):
        backend = OnnxRuntimeBackend(path, intra_threads=args.threads)
        report[f"{name}_p50_ms"] = median_ms(backend, paper, args.runs, 30)
    if args.card:
        card = dataclasses.replace(
            card.with_artifact("onnx_int8", out),
            quantization=Quantization(str(calibration), len(inputs)),
            precision_gates={**card.precision_gates, "onnxruntime-int8": gate},
        )
        card.save(card_path)
    print(
        f"fp32 {report['fp32_p50_ms']:.2f} ms, int8 {report['int8_p50_ms']:.2f} ms; gate "
        f"{'passed' if gate.passed else 'FAILED'}: first choice as fp32 on "
        f"{gate.top1_agreement:.3f} of {gate.states} states, Top-1 {gate.top1:.3f} "
        f"(fp32 {gate.top1_fp32:.3f}), PMR {gate.pmr:.3f} (fp32 {gate.pmr_fp32:.3f})"
    )
    print(json.dumps(report))


if __name__ == "__main__":
    main()
