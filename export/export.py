"""Export a trained checkpoint to TorchScript and ONNX, with a parity check and a model card.

    python -m export.export --checkpoint runs/main/best.pt --out weights/

Writes ``glseqnet.ts``, ``glseqnet.onnx`` and ``model.json`` into ``--out``. The export fails
(non-zero exit, no model card written) unless eager PyTorch, TorchScript and onnxruntime give
the same output names and shapes, scores within ``--atol`` and identical orders, on random
inputs and on real states of ``--data``. A model whose config needs the fruit boxes
(``GLSeqNetConfig.needs_boxes``) is exported with a fourth input ``boxes`` and its card lists
it; every other model keeps the three inputs ``global``, ``local``, ``mask``.
"""

from __future__ import annotations

import argparse
import datetime as dt
import hashlib
import json
import logging
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from export.dataset import load_states
from export.flops import gmacs
from export.metrics import ranking_metrics
from export.model import GLSeqNet
from export.train import load_checkpoint, save_checkpoint
from service.backends import (
    BOXES_INPUT,
    OUTPUT_NAMES,
    BackendError,
    OnnxRuntimeBackend,
    TorchScriptBackend,
    input_names,
)
from service.preprocess import PreprocessConfig, model_inputs
from service.ranker import REDUCED_PRECISION, dummy_inputs, int8_path, load_backend

log = logging.getLogger(__name__)

OPSET = 17
MODEL_NAME = "glseqnet"
# A reduced-precision backend is used only if, against fp32 onnxruntime on a validation set,
# it makes the same first choice on this share of states and moves Top-1 and PMR this little.
GATE_AGREEMENT = 0.995
GATE_MAX_DELTA = 0.005


class ParityError(RuntimeError):
    """Exported models that disagree with the eager model."""


@dataclass
class ParityReport:
    atol: float
    cases: int = 0
    max_abs_diff: dict = field(default_factory=dict)  # per runtime, over all cases
    failures: list = field(default_factory=list)

    def to_dict(self) -> dict:
        return {
            "atol": self.atol,
            "cases": self.cases,
            "max_abs_diff": self.max_abs_diff,
            "passed": not self.failures,
        }


def sha256(path: Path) -> str:
    h = hashlib.sha256()
    with path.open("rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def model_input_names(model: GLSeqNet) -> tuple[str, ...]:
    """The exported model's inputs: ``boxes`` as a fourth only where the config needs it."""
    return input_names(model.cfg.needs_boxes)


def input_specs(pcfg: PreprocessConfig, names: tuple[str, ...]) -> list[dict]:
    """The model card's ``inputs``; a string in a shape is a dynamic axis of the export."""
    g, loc = pcfg.global_size, pcfg.local_size
    shapes = {
        "global": ["batch", 3, g, g],
        "local": ["batch", "candidates", 3, loc, loc],
        "mask": ["batch", "candidates"],
        BOXES_INPUT: ["batch", "candidates", 4],
    }
    specs = [{"name": n, "shape": shapes[n], "dtype": "float32"} for n in names]
    for spec in specs:
        if spec["name"] == BOXES_INPUT:
            spec["meaning"] = "fruit boxes x1, y1, x2, y2 as fractions (0..1) of the global view"
    return specs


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
    dynamic = {
        spec["name"]: {i: d for i, d in enumerate(spec["shape"]) if isinstance(d, str)}
        for spec in input_specs(pcfg, names)
    }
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


def _compare(report: ParityReport, label: str, ref: np.ndarray, got: dict, mask: np.ndarray):
    report.cases += 1
    for runtime, out in got.items():
        if out.shape != ref.shape:
            report.failures.append(f"{label}: {runtime} shape {out.shape} != {ref.shape}")
            continue
        diff = float(np.abs(out - ref).max())
        report.max_abs_diff[runtime] = max(report.max_abs_diff.get(runtime, 0.0), diff)
        if diff > report.atol:
            report.failures.append(f"{label}: {runtime} max |diff| {diff:.3g} > {report.atol}")
        for b in range(ref.shape[0]):
            n = int(mask[b].sum())
            want = np.argsort(-ref[b, :n], kind="stable")
            have = np.argsort(-out[b, :n], kind="stable")
            if not np.array_equal(want, have):
                report.failures.append(f"{label}[{b}]: {runtime} order {have} != {want}")


def parity_check(
    model: GLSeqNet,
    pcfg: PreprocessConfig,
    ts_path: Path,
    onnx_path: Path,
    data: Path | None,
    atol: float = 1e-4,
    real_states: int = 64,
) -> ParityReport:
    """Eager vs TorchScript vs onnxruntime; raises ParityError listing every failure.

    Inputs are named as the model takes them (``boxes`` too where its config needs them):
    random ones, and ``model_inputs`` of the first ``real_states`` states of ``data``."""
    ts = TorchScriptBackend(ts_path)
    ort_backend = OnnxRuntimeBackend(onnx_path)
    names = model_input_names(model)
    report = ParityReport(atol=atol)
    outputs = tuple(o.name for o in ort_backend.session.get_outputs())
    if outputs != OUTPUT_NAMES:
        report.failures.append(f"onnx output names {outputs} != {OUTPUT_NAMES}")
    for runtime, backend in (("torchscript", ts), ("onnxruntime", ort_backend)):
        if backend.input_names != names:
            report.failures.append(f"{runtime} input names {backend.input_names} != {names}")
    if report.failures:  # the runs below could not feed the model what it takes
        raise ParityError(
            f"{len(report.failures)} parity failures:\n  " + "\n  ".join(report.failures)
        )
    cases = [
        (f"random b={b} n={n}", dummy_inputs(pcfg, names, b, n, seed=b * n))
        for b, n in ((1, 1), (1, 5), (2, 3), (3, 8), (1, 32))
    ]
    if data is not None:
        import cv2

        with_boxes = BOXES_INPUT in names
        for st in load_states(data)[:real_states]:
            x = model_inputs(cv2.imread(str(st.image)), st.boxes, pcfg, with_boxes=with_boxes)
            cases.append((f"{st.cluster_id}/state {st.index}", x))
    for label, x in cases:
        with torch.no_grad():
            ref = model(*(torch.from_numpy(x[n]) for n in names))
        got = {"torchscript": ts.run(x), "onnxruntime": ort_backend.run(x)}
        _compare(report, label, ref.numpy(), got, x["mask"])
    if report.failures:
        raise ParityError(
            f"{len(report.failures)} parity failures:\n  " + "\n  ".join(report.failures)
        )
    return report


def precision_gates(
    onnx_path: Path, pcfg: PreprocessConfig, data: Path, kinds=REDUCED_PRECISION
) -> dict:
    """Each reduced-precision backend against fp32 onnxruntime on every state of ``data``."""
    from export.quantize import state_inputs

    states = load_states(data)
    ref_backend = OnnxRuntimeBackend(onnx_path)
    inputs = state_inputs(states, pcfg, BOXES_INPUT in ref_backend.input_names)
    ref = [ref_backend.run(x)[0] for x in inputs]
    ref_m = ranking_metrics((s, st.ranks) for s, st in zip(ref, states, strict=True))
    out = {}
    for kind in kinds:
        try:
            backend = load_backend(kind, onnx_path)
        except BackendError as exc:
            out[kind] = {"installed": False, "passed": False, "reason": str(exc)}
            continue
        got = [backend.run(x)[0] for x in inputs]
        m = ranking_metrics((s, st.ranks) for s, st in zip(got, states, strict=True))
        agree = float(
            np.mean([np.argmax(a) == np.argmax(b) for a, b in zip(got, ref, strict=True)])
        )
        passed = (
            agree >= GATE_AGREEMENT
            and abs(m["top1"] - ref_m["top1"]) <= GATE_MAX_DELTA
            and abs(m["pmr"] - ref_m["pmr"]) <= GATE_MAX_DELTA
        )
        out[kind] = {
            "installed": True,
            "passed": bool(passed),
            "states": len(states),
            "top1_agreement": agree,
            "top1": m["top1"],
            "pmr": m["pmr"],
            "top1_fp32": ref_m["top1"],
            "pmr_fp32": ref_m["pmr"],
            "rule": f"agreement >= {GATE_AGREEMENT}, |dTop-1|, |dPMR| <= {GATE_MAX_DELTA}",
        }
        log.info("gate %s: %s", kind, out[kind])
    return out


def _training_data(ckpt: dict) -> Path | None:
    """The checkpoint's (first) training dataset, when it is still on this machine."""
    train = ckpt.get("train_data")
    train = train[0] if isinstance(train, list) and train else train
    path = Path(train["path"]) if isinstance(train, dict) and train.get("path") else None
    return path if path is not None and (path / "dataset.json").is_file() else None


def export_all(checkpoint: Path, out: Path, data: Path | None, atol: float = 1e-4) -> dict:
    """Writes the artifacts and model.json; returns the model card."""
    model, pcfg, ckpt = load_checkpoint(checkpoint)
    model = model.float().to(memory_format=torch.contiguous_format).eval()
    out.mkdir(parents=True, exist_ok=True)
    ts_path, onnx_path = out / f"{MODEL_NAME}.ts", out / f"{MODEL_NAME}.onnx"
    export_torchscript(model, pcfg, ts_path)
    export_onnx(model, pcfg, onnx_path)
    if data is None and ckpt.get("val_data", {}).get("path"):
        candidate = Path(ckpt["val_data"]["path"])
        data = candidate if (candidate / "dataset.json").is_file() else None
    report = parity_check(model, pcfg, ts_path, onnx_path, data, atol)
    calibration = _training_data(ckpt) or data
    quantization = None
    if calibration is not None:
        from export.quantize import calibration_inputs, quantize

        inputs = calibration_inputs(calibration, pcfg, model.cfg.needs_boxes)
        quantize(onnx_path, int8_path(onnx_path), inputs)
        quantization = {"calibration": str(calibration), "states": len(inputs)}
    gates = precision_gates(onnx_path, pcfg, data) if data is not None else {}
    pt_path = out / f"{MODEL_NAME}.pt"  # the weights alone, to fine-tune from (--init)
    save_checkpoint(pt_path, model, pcfg, {"loss": ckpt.get("loss"), "val": ckpt.get("val")})
    files = [ts_path, onnx_path, pt_path]
    if quantization is not None:
        files.append(int8_path(onnx_path))
    digests = {p.name: sha256(p) for p in files}
    g, loc = pcfg.global_size, pcfg.local_size
    card = {
        "name": MODEL_NAME,
        "version": f"{dt.date.today():%Y.%m.%d}+{digests[onnx_path.name][:8]}",
        "created": dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
        "architecture": model.cfg.to_dict(),
        "preprocess": pcfg.to_dict(),
        "inputs": input_specs(pcfg, model_input_names(model)),
        "outputs": [
            {
                "name": "scores",
                "shape": ["batch", "candidates"],
                "dtype": "float32",
                "meaning": f"higher is picked first; padded slots get {GLSeqNet.PAD_SCORE:g}",
            }
        ],
        "opset": OPSET,
        "loss": ckpt.get("loss"),
        "training": {
            "data": ckpt.get("train_data"),
            "validation_data": ckpt.get("val_data"),
            "augment": ckpt.get("augment"),
            "epoch": ckpt.get("epoch"),
            "seed": ckpt.get("seed"),
            "bf16": ckpt.get("bf16"),
        },
        "validation": {k: ckpt["val"][k] for k in ("top1", "pmr", "n")} if "val" in ckpt else None,
        "flops_gmac": {"one_global_five_local": round(gmacs(model.cfg, g, loc, 5), 4)},
        "params": sum(p.numel() for p in model.parameters()),
        "artifacts": {
            "onnx": onnx_path.name,
            "torchscript": ts_path.name,
            "checkpoint": pt_path.name,
            **({"onnx_int8": int8_path(onnx_path).name} if quantization else {}),
        },
        "quantization": quantization,
        "sha256": digests,
        "parity": report.to_dict(),
        "precision_gates": gates,
    }
    (out / "model.json").write_text(json.dumps(card, indent=1) + "\n")
    return card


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
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    card = export_all(args.checkpoint, args.out, args.data, args.atol)
    print(
        json.dumps(
            {"version": card["version"], "parity": card["parity"], "validation": card["validation"]}
        )
    )


if __name__ == "__main__":
    main()
