"""Export a trained checkpoint to TorchScript and ONNX, with a parity check and a model card.

    python -m export.export --checkpoint runs/main/best.pt --out weights/

Writes ``glseqnet.ts``, ``glseqnet.onnx`` and ``model.json`` into ``--out``. The export fails
(non-zero exit, no model card written) unless eager PyTorch, TorchScript and onnxruntime give
the same output names and shapes, scores within ``--atol`` and identical orders, on random
inputs and on real states of ``--data`` (``export.gates``). A model whose config needs the
fruit boxes (``GLSeqNetConfig.needs_boxes``) is exported with a fourth input ``boxes`` and its
card (``service.runtime.card.ModelCard``) lists it; every other model keeps the three inputs
``global``, ``local``, ``mask``.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import logging
from pathlib import Path

import torch

from export.flops import gmacs
from export.gates import parity_check, precision_gates
from export.quantize import ONNXRUNTIME_METHOD, RUNTIMES, calibration_inputs, quantize
from export.training.checkpoint import load_checkpoint, save_checkpoint
from export.training.model import GLSeqNet
from service.runtime.backends import OUTPUT_NAMES
from service.runtime.card import (
    Artifacts,
    ModelCard,
    Parity,
    PrecisionGate,
    Quantization,
    Training,
    Validation,
    dummy_inputs,
    file_sha256,
    files_version,
    input_specs,
    output_specs,
)
from service.runtime.preprocess import PreprocessConfig, input_names
from service.runtime.selection import REDUCED_PRECISION, int8_path

OPSET = 17
MODEL_NAME = "glseqnet"


# The card records the arithmetic at these fruit counts: the local stream's share grows with
# each fruit, so a cluster of 16 costs several times one of 5.
FRUIT_COUNTS = {"one": 1, "five": 5, "sixteen": 16}


def model_input_names(model: GLSeqNet) -> tuple[str, ...]:
    """The exported model's inputs: ``boxes`` as a fourth only where the config needs it."""
    return input_names(model.cfg.needs_boxes)


def example_inputs(
    model: GLSeqNet, pcfg: PreprocessConfig, batch: int, n: int, seed: int = 0
) -> tuple[torch.Tensor, ...]:
    """``dummy_inputs`` for ``model``, as tensors in the order of its ``forward``."""
    x = dummy_inputs(pcfg, model_input_names(model), batch, n, seed)
    return tuple(torch.from_numpy(a) for a in x.values())


def export_torchscript(model: GLSeqNet, pcfg: PreprocessConfig, path: Path) -> None:
    with torch.no_grad():
        inputs = example_inputs(model, pcfg, 1, 5)
        model(*inputs)  # warm-up
        traced = torch.jit.trace(model, inputs, check_trace=False)
    traced = torch.jit.freeze(traced)
    traced.save(str(path))


def export_onnx(model: GLSeqNet, pcfg: PreprocessConfig, path: Path) -> None:
    import onnx

    names = model_input_names(model)
    inputs = example_inputs(model, pcfg, 1, 5)
    dynamic = {spec.name: spec.dynamic_axes for spec in input_specs(pcfg, names)}
    with torch.no_grad():
        model(*inputs)  # warm-up
        torch.onnx.export(
            model,
            inputs,
            str(path),
            input_names=list(names),
            output_names=list(OUTPUT_NAMES),
            dynamic_axes={**dynamic, "scores": {0: "batch", 1: "candidates"}},
            opset_version=OPSET,
            dynamo=False,
        )
    onnx.checker.check_model(onnx.load(str(path)), full_check=True)


def _training_data(ckpt: dict) -> Path | None:
    """The checkpoint's (first) training dataset, when it is still on this machine."""
    train = ckpt.get("train_data")
    train = train[0] if isinstance(train, list) and train else train
    path = Path(train["path"]) if isinstance(train, dict) and train.get("path") else None
    return path if path is not None and (path / "dataset.json").is_file() else None


def export_all(
    checkpoint: Path, out: Path, data: Path | None, atol: float = 1e-4, int8: bool = True
) -> ModelCard:
    """Writes the artifacts and model.json; returns the model card. Without ``int8`` no
    onnxruntime int8 model is calibrated here (nor gated): ``export.quantize`` makes it."""
    model, pcfg, ckpt = load_checkpoint(checkpoint)
    # torch's stubs list no memory_format for Module.to, which takes it at run time.
    model = model.float().to(memory_format=torch.contiguous_format).eval()  # type: ignore[call-overload]
    out.mkdir(parents=True, exist_ok=True)
    ts_path, onnx_path = out / f"{MODEL_NAME}.ts", out / f"{MODEL_NAME}.onnx"
    export_torchscript(model, pcfg, ts_path)
    export_onnx(model, pcfg, onnx_path)
    if data is None and ckpt.get("val_data", {}).get("path"):
        candidate = Path(ckpt["val_data"]["path"])
        data = candidate if (candidate / "dataset.json").is_file() else None
    report = parity_check(model, pcfg, ts_path, onnx_path, data, atol)
    calibration = (_training_data(ckpt) or data) if int8 else None
    quantization = None
    if calibration is not None:
        inputs = calibration_inputs(calibration, pcfg, model.cfg.needs_boxes)
        quantize(onnx_path, int8_path(onnx_path), inputs)
        quantization = Quantization(str(calibration), len(inputs), ONNXRUNTIME_METHOD)
    made = quantization is not None
    kinds = [k for k in REDUCED_PRECISION if made or k != RUNTIMES["onnxruntime"][0]]
    gates = precision_gates(onnx_path, pcfg, data, kinds) if data is not None else {}
    pt_path = out / f"{MODEL_NAME}.pt"  # the weights alone, to fine-tune from (--init)
    save_checkpoint(pt_path, model, pcfg, {"loss": ckpt.get("loss"), "val": ckpt.get("val")})
    files = {"onnx": onnx_path, "torchscript": ts_path, "checkpoint": pt_path}
    if made:
        files["onnx_int8"] = int8_path(onnx_path)
    card = build_card(model, pcfg, ckpt, files, report.summary(), quantization, gates)
    card.save(out / "model.json")
    return card


def build_card(
    model: GLSeqNet,
    pcfg: PreprocessConfig,
    ckpt: dict,
    files: dict[str, Path],
    parity: Parity,
    quantization: Quantization | None,
    gates: dict[str, PrecisionGate],
) -> ModelCard:
    """The card of an exported ``model``: ``files`` per artifact kind, with their digests."""
    digests = {p.name: file_sha256(p) for p in files.values()}
    g, loc = pcfg.global_size, pcfg.local_size
    val = ckpt.get("val")
    return ModelCard(
        name=MODEL_NAME,
        version=files_version(digests),
        created=dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
        architecture=model.cfg.to_dict(),
        preprocess=pcfg,
        inputs=input_specs(pcfg, model_input_names(model)),
        outputs=output_specs(GLSeqNet.PAD_SCORE),
        opset=OPSET,
        loss=ckpt.get("loss"),
        training=Training(
            data=ckpt.get("train_data"),
            validation_data=ckpt.get("val_data"),
            augment=ckpt.get("augment"),
            epoch=ckpt.get("epoch"),
            seed=ckpt.get("seed"),
            bf16=ckpt.get("bf16"),
            # export.average's parts, where the weights are a mean of several checkpoints
            extra={"averaged_from": ckpt["averaged_from"]} if "averaged_from" in ckpt else {},
        ),
        validation=Validation(val["top1"], val["pmr"], val["n"]) if val is not None else None,
        flops_gmac={
            f"one_global_{word}_local": round(gmacs(model.cfg, g, loc, n), 4)
            for word, n in FRUIT_COUNTS.items()
        },
        params=sum(p.numel() for p in model.parameters()),
        artifacts=Artifacts.from_dict({kind: p.name for kind, p in files.items()}),
        quantization=quantization,
        sha256=digests,
        parity=parity,
        precision_gates=gates,
    )


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--checkpoint", type=Path, required=True)
    ap.add_argument("--out", type=Path, default=Path("weights"))
    ap.add_argument(
        "--data",
        type=Path,
        default=None,
        help="dataset for the parity check (default: the checkpoint's validation set)",
    )
    ap.add_argument("--atol", type=float, default=1e-4)
    ap.add_argument(
        "--no-int8",
        dest="int8",
        action="store_false",
        help="no onnxruntime int8 model here: export.quantize makes it (as make weights does, "
        "calibrated on the real clusters too)",
    )
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    card = export_all(args.checkpoint, args.out, args.data, args.atol, args.int8)
    summary = {k: card.to_dict()[k] for k in ("version", "parity", "validation")}
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
