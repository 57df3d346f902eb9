"""Static int8 quantization of the ONNX model, gated against fp32 like every reduced
precision backend: onnxruntime QDQ, or an OpenVINO IR made by NNCF (``--runtime openvino``).

    python -m export.quantize --model weights/glseqnet.onnx --data data/gh-val \
        --calibration-data data/gh-train [--calibration-real annotations/*.json] \
        [--real-holdout 2] [--runtime openvino] [--card]

Calibrates on the first ``--calibration`` states of ``--calibration-data`` (the service's own
preprocessing) and, with ``--calibration-real``, on the real clusters of those files as well,
each cropped and prepared as ``POST /rank`` prepares it (``export.real.views``): activations
of real photos under LED or daylight span other ranges than the generator's. Writes the int8
model beside the fp32 one (``glseqnet-int8.onnx`` or ``glseqnet-int8.xml`` + ``.bin``, where
the ``onnxruntime-int8`` and ``openvino-int8`` backends look for it), runs the export's
precision gate on every state of ``--data`` and times both models on the paper's input (one
112 global, five 56 local, batch 1; and the boxes for a model that takes them). ``--card``
records the files, their digests and the gate in ``model.json``, so that
``GLSEQ_BACKEND=auto`` may choose it. ``python -m export.export`` does the onnxruntime one,
on synthetic states only, on every export. The last line printed is one JSON object.

The real gate (``export.gates --real-clusters``) then ranks clusters the calibration saw.
``--real-holdout K`` says what that is worth: it quantizes K times more, each time with the
real clusters of all photo folds but one, and counts the first picks changed and annotated
pairs flipped against fp32 on the fold left out (in the card too, with ``--card``).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import shutil
import tempfile
from collections.abc import Sequence
from pathlib import Path

from export.data.realdata import load_clusters, photo_folds
from export.dataset import load_states
from export.gates import precision_gates, state_inputs
from export.real import View, disagreement, service_scores, views
from service.runtime.backends import OnnxRuntimeBackend
from service.runtime.card import ModelCard, PrecisionGate, Quantization
from service.runtime.preprocess import PreprocessConfig, model_inputs
from service.runtime.ranker import Ranker
from service.runtime.selection import OPENVINO_INT8, int8_path, load_backend, openvino_int8_path
from service.runtime.timing import median_ms

CALIBRATION_STATES = 200
ONNXRUNTIME_METHOD = "onnxruntime QDQ, convolutions only, the two stems in fp32, 7-bit weights"
# NNCF's recipe that passed the gate on the shipped weights (docs/latency.md): int8
# convolutions only. The default (CNN) recipe also quantizes the residual adds and the
# attention and head matmuls, and made another first choice than fp32 on 5% of the states.
OPENVINO_METHOD = "nncf transformer preset mixed, convolutions only"


def calibration_inputs(
    data: Path, pcfg: PreprocessConfig, with_boxes: bool = False, n: int = CALIBRATION_STATES
) -> list[dict]:
    """Model inputs of the first ``n`` states of ``data``."""
    return state_inputs(load_states(data)[:n], pcfg, with_boxes)


def real_inputs(vs: Sequence[View], pcfg: PreprocessConfig, with_boxes: bool = False) -> list[dict]:
    """Model inputs of real cluster views (``export.real.views``), as the service makes them."""
    return [model_inputs(v.image, v.boxes, pcfg, with_boxes=with_boxes) for v in vs]


def stem_convolutions(model: Path) -> list[str]:
    """The names of the convolutions of the two backbones' stems, which see the pixels."""
    import onnx

    graph = onnx.load(str(model)).graph
    return [n.name for n in graph.node if n.op_type == "Conv" and "/stem/" in n.name]


def quantize(model: Path, out: Path, inputs: list[dict]) -> None:
    """QDQ int8 of the convolutions but the stems (``ONNXRUNTIME_METHOD``): per-channel signed
    weights, unsigned activations calibrated on ``inputs`` (named model inputs, as
    ``state_inputs`` makes them). On the shipped weights and the real clusters, quantizing
    every operator (the attention and head matmuls and the adds among them too) moved the
    scores by 0.54 on average and changed first picks; the convolutions alone by 0.24, with
    the stems in fp32 by 0.19 (8-bit weights, synthetic calibration; docs/latency.md).
    The weights keep 7 bits (``reduce_range``): on a CPU without VNNI, onnxruntime multiplies
    uint8 by int8 in pairs summed into 16 bits, which 8-bit weights can overflow (saturate),
    so int8 would answer there otherwise than on the CPU it was gated on; 7 bits cannot."""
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
            reduce_range=True,
            op_types_to_quantize=["Conv"],
            nodes_to_exclude=stem_convolutions(pre),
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


def held_out_changes(
    model: Path,
    card: ModelCard,
    runtime: str,
    synthetic: list[dict],
    vs: Sequence[View],
    inputs: list[dict],
    k: int,
) -> dict:
    """First picks changed and annotated pairs flipped against fp32 on each photo fold of
    ``vs``, by an int8 model calibrated on ``synthetic`` and the other folds' ``inputs`` (the
    views' ``real_inputs``), summed over the ``k`` folds. The folds are ``photo_folds``', as
    the cross-validation's."""
    kind, where, make, _ = RUNTIMES[runtime]
    folds = photo_folds([v.cluster for v in vs], k)
    ref = Ranker(card, OnnxRuntimeBackend(model))
    total = {"first_picks_changed": 0, "pairs_flipped": 0, "pairs": 0}
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / model.name
        shutil.copy(model, copy)
        shutil.copy(model.parent / "model.json", copy.parent / "model.json")
        for fold in range(k):
            held = [v for v, f in zip(vs, folds, strict=True) if f == fold]
            seen = [x for x, f in zip(inputs, folds, strict=True) if f != fold]
            make(copy, where(copy), synthetic + seen)
            ranker = Ranker(card, load_backend(kind, copy))
            d = disagreement(
                [service_scores(ranker, v) for v in held],
                [service_scores(ref, v) for v in held],
                held,
            )
            total = {key: total[key] + d[key] for key in total}
    return {"folds": k, "clusters": len(vs), **total}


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
    return dataclasses.replace(
        card.with_file(out.with_suffix(".bin")),  # the IR's weights
        openvino_quantization=quantization,
        precision_gates=gates,
    )


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--model", type=Path, default=Path("weights/glseqnet.onnx"))
    ap.add_argument("--data", type=Path, required=True, help="states the gate runs on")
    ap.add_argument("--calibration-data", type=Path, default=None, help="default: --data")
    ap.add_argument("--calibration", type=int, default=CALIBRATION_STATES)
    ap.add_argument(
        "--calibration-real", type=Path, nargs="+", default=[], metavar="CLUSTERS",
        help="clusters files (docs/annotating.md) whose real views are calibrated on too",
    )  # fmt: skip
    ap.add_argument(
        "--real-holdout", type=int, default=0, metavar="K",
        help="also count what int8 changes on each of K photo folds left out of calibration",
    )  # fmt: skip
    ap.add_argument("--runtime", choices=sorted(RUNTIMES), default="onnxruntime")
    ap.add_argument("--card", action="store_true", help="record the int8 model in model.json")
    ap.add_argument("--runs", type=int, default=300)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args(argv)
    card_path = args.model.parent / "model.json"
    card = ModelCard.load(card_path)
    pcfg = card.preprocess
    calibration = args.calibration_data or args.data
    synthetic = calibration_inputs(calibration, pcfg, card.needs_boxes, args.calibration)
    vs = views([c for path in args.calibration_real for c in load_clusters(path)])
    if args.real_holdout and len(vs) < args.real_holdout:
        ap.error(f"--real-holdout {args.real_holdout} needs that many real clusters at least")
    real = real_inputs(vs, pcfg, card.needs_boxes)
    held_out = None
    if args.real_holdout:
        held_out = held_out_changes(
            args.model, card, args.runtime, synthetic, vs, real, args.real_holdout
        )
    inputs = synthetic + real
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
        "held_out": held_out,
    }
    for name, backend_kind in (("fp32", "onnxruntime"), ("int8", kind)):
        backend = load_backend(backend_kind, args.model, args.threads)
        report[f"{name}_p50_ms"] = median_ms(backend, paper, args.runs, 30)
    if args.card:
        method = OPENVINO_METHOD if args.runtime == "openvino" else ONNXRUNTIME_METHOD
        files = tuple(str(p) for p in args.calibration_real) or None
        quantization = Quantization(str(calibration), len(inputs), method, files, held_out)
        recorded(card, args.runtime, out, quantization, gate).save(card_path)
    print(
        f"fp32 {report['fp32_p50_ms']:.2f} ms, {kind} {report['int8_p50_ms']:.2f} ms; gate "
        f"{'passed' if gate.passed else 'FAILED'}: first choice as fp32 on "
        f"{gate.top1_agreement:.3f} of {gate.states} states, Top-1 {gate.top1:.3f} "
        f"(fp32 {gate.top1_fp32:.3f}), PMR {gate.pmr:.3f} (fp32 {gate.pmr_fp32:.3f})"
    )
    if held_out is not None:
        print(
            f"on {held_out['clusters']} real clusters, each in a fold left out of calibration "
            f"({held_out['folds']} folds by photo): {held_out['first_picks_changed']} first "
            f"picks changed, {held_out['pairs_flipped']} of {held_out['pairs']} pairs flipped"
        )
    print(json.dumps(report))


if __name__ == "__main__":
    main()
