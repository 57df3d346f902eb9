"""Export a trained checkpoint to TorchScript and ONNX, with a parity check and a model card.

    python -m export.export --checkpoint runs/main/best.pt --out weights/

Writes ``glseqnet.ts``, ``glseqnet.onnx`` and ``model.json`` into ``--out``. The export fails
(non-zero exit, no model card written) unless eager PyTorch, TorchScript and onnxruntime give
the same output names and shapes, scores within ``--atol`` and identical orders, on random
inputs and on real states of ``--data``.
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
    INPUT_NAMES,
    OUTPUT_NAMES,
    BackendError,
    OnnxRuntimeBackend,
    TorchScriptBackend,
)
from service.preprocess import PreprocessConfig, prepare
from service.ranker import REDUCED_PRECISION, int8_path, load_backend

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


def example_inputs(pcfg: PreprocessConfig, batch: int, n: int, seed: int = 0):
    gen = torch.Generator().manual_seed(seed)
    g = torch.randn(batch, 3, pcfg.global_size, pcfg.global_size, generator=gen)
    loc = torch.randn(batch, n, 3, pcfg.local_size, pcfg.local_size, generator=gen)
    return g, loc, torch.ones(batch, n)


def export_torchscript(model: GLSeqNet, pcfg: PreprocessConfig, path: Path) -> None:
    with torch.no_grad():
        inputs = example_inputs(pcfg, 1, 5)
        model(*inputs)  # warm-up
        traced = torch.jit.trace(model, inputs, check_trace=False)
    traced = torch.jit.freeze(traced)
    traced.save(str(path))


def export_onnx(model: GLSeqNet, pcfg: PreprocessConfig, path: Path) -> None:
    import onnx

    inputs = example_inputs(pcfg, 1, 5)
    with torch.no_grad():
        model(*inputs)  # warm-up
        torch.onnx.export(
            model,
            inputs,
            str(path),
            input_names=list(INPUT_NAMES),
            output_names=list(OUTPUT_NAMES),
            dynamic_axes={
                "global": {0: "batch"},
                "local": {0: "batch", 1: "candidates"},
                "mask": {0: "batch", 1: "candidates"},
                "scores": {0: "batch", 1: "candidates"},
            },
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
    """Eager vs TorchScript vs onnxruntime; raises ParityError listing every failure."""
    ts = TorchScriptBackend(ts_path)
    ort_backend = OnnxRuntimeBackend(onnx_path)
    names = tuple(o.name for o in ort_backend.session.get_outputs())
    report = ParityReport(atol=atol)
    if names != OUTPUT_NAMES:
        report.failures.append(f"onnx output names {names} != {OUTPUT_NAMES}")
    cases = [
        (f"random b={b} n={n}", [t.numpy() for t in example_inputs(pcfg, b, n, seed=b * n)])
        for b, n in ((1, 1), (1, 5), (2, 3), (3, 8), (1, 32))
    ]
    if data is not None:
        import cv2

        for st in load_states(data)[:real_states]:
            g, loc = prepare(cv2.imread(str(st.image)), st.boxes, pcfg)
            cases.append(
                (
                    f"{st.cluster_id}/state {st.index}",
                    [g, loc, np.ones((1, loc.shape[1]), np.float32)],
                )
            )
    for label, (g, loc, mask) in cases:
        with torch.no_grad():
            ref = model(torch.from_numpy(g), torch.from_numpy(loc), torch.from_numpy(mask))
        got = {"torchscript": ts.run(g, loc, mask), "onnxruntime": ort_backend.run(g, loc, mask)}
        _compare(report, label, ref.numpy(), got, mask)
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
    inputs = state_inputs(states, pcfg)
    ref_backend = OnnxRuntimeBackend(onnx_path)
    ref = [ref_backend.run(*x)[0] for x in inputs]
    ref_m = ranking_metrics((s, st.ranks) for s, st in zip(ref, states, strict=True))
    out = {}
    for kind in kinds:
        try:
            backend = load_backend(kind, onnx_path)
        except BackendError as exc:
            out[kind] = {"installed": False, "passed": False, "reason": str(exc)}
            continue
        got = [backend.run(*x)[0] for x in inputs]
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

        inputs = calibration_inputs(calibration, pcfg)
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
        "inputs": [
            {"name": "global", "shape": ["batch", 3, g, g], "dtype": "float32"},
            {"name": "local", "shape": ["batch", "candidates", 3, loc, loc], "dtype": "float32"},
            {"name": "mask", "shape": ["batch", "candidates"], "dtype": "float32"},
        ],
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
