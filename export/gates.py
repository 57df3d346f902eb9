"""The checks an exported model must pass before the card lets the service use it.

Parity (``parity_check``): eager PyTorch, TorchScript and onnxruntime give the same output
names and shapes, scores within ``atol`` and identical orders; any miss raises one
``ParityError`` listing every failure. Precision gates (``precision_gates``): each
reduced-precision backend against fp32 onnxruntime on every state of a validation set; the
card records the result and ``GLSEQ_BACKEND=auto`` uses only a backend that passed.
``export.export`` and ``export.quantize`` both run them from here.

A gate can only be measured where the reduced precision runs: weights exported on a CPU
without bf16 record the bf16 gate as not run. Gate them again on the machine that will
serve them, which rewrites only the gates it measured::

    python -m export.gates --weights weights --data data/gh-val --real-clusters \
        annotations/tomato_plant.json annotations/field_farm1.json annotations/camera.json

With ``--real-clusters`` a gate also ranks those real clusters through the service's path and
passes only where it changed no first pick and flipped no annotated pair against fp32: on
synthetic states alone, backends that answered real photos differently passed.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import logging
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from export.data.images import read_bgr
from export.dataset import load_states
from export.evaluation.metrics import ranking_metrics
from export.training.model import GLSeqNet
from service.runtime.backends import (
    OUTPUT_NAMES,
    BackendError,
    OnnxRuntimeBackend,
    TorchScriptBackend,
)
from service.runtime.card import ModelCard, Parity, PrecisionGate, dummy_inputs, file_sha256
from service.runtime.preprocess import BOXES_INPUT, PreprocessConfig, input_names, model_inputs
from service.runtime.selection import OPENVINO_INT8, REDUCED_PRECISION, load_backend
from service.runtime.selection import not_reduced as _not_reduced

log = logging.getLogger(__name__)

# A reduced-precision backend is used only if, against fp32 onnxruntime on a validation set,
# it makes the same first choice on this share of states and moves Top-1 and PMR this little.
GATE_AGREEMENT = 0.995
GATE_MAX_DELTA = 0.005
GATE_RULE = f"agreement >= {GATE_AGREEMENT}, |dTop-1|, |dPMR| <= {GATE_MAX_DELTA}"
RANDOM_CASES = ((1, 1), (1, 5), (2, 3), (3, 8), (1, 32))  # (batch, candidates)


class ParityError(RuntimeError):
    """Exported models that disagree with the eager model."""


@dataclass
class ParityReport:
    atol: float
    cases: int = 0
    max_abs_diff: dict = field(default_factory=dict)  # per runtime, over all cases
    failures: list = field(default_factory=list)

    def summary(self) -> Parity:
        """What the model card records."""
        return Parity(self.atol, self.cases, dict(self.max_abs_diff), not self.failures)

    def raise_failures(self) -> None:
        if self.failures:
            raise ParityError(
                f"{len(self.failures)} parity failures:\n  " + "\n  ".join(self.failures)
            )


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
    names = input_names(model.cfg.needs_boxes)
    report = ParityReport(atol=atol)
    outputs = tuple(o.name for o in ort_backend.session.get_outputs())
    if outputs != OUTPUT_NAMES:
        report.failures.append(f"onnx output names {outputs} != {OUTPUT_NAMES}")
    for runtime, backend in (("torchscript", ts), ("onnxruntime", ort_backend)):
        if backend.input_names != names:
            report.failures.append(f"{runtime} input names {backend.input_names} != {names}")
    report.raise_failures()  # the runs below could not feed the model what it takes
    cases = [
        (f"random b={b} n={n}", dummy_inputs(pcfg, names, b, n, seed=b * n))
        for b, n in RANDOM_CASES
    ]
    if data is not None:
        states = load_states(data)[:real_states]
        inputs = state_inputs(states, pcfg, BOXES_INPUT in names)
        labels = (f"{st.cluster_id}/state {st.index}" for st in states)
        cases.extend(zip(labels, inputs, strict=True))
    for label, x in cases:
        with torch.no_grad():
            ref = model(*(torch.from_numpy(x[n]) for n in names))
        got = {"torchscript": ts.run(x), "onnxruntime": ort_backend.run(x)}
        _compare(report, label, ref.numpy(), got, x["mask"])
    report.raise_failures()
    return report


def state_inputs(states, pcfg: PreprocessConfig, with_boxes: bool = False) -> list[dict]:
    """Named model inputs of each state, through the service's preprocessing; ``with_boxes``
    for a model that takes the fruit boxes."""
    return [
        model_inputs(read_bgr(st.image), st.boxes, pcfg, with_boxes=with_boxes) for st in states
    ]


def precision_gates(
    onnx_path: Path, pcfg: PreprocessConfig, data: Path, kinds=REDUCED_PRECISION
) -> dict[str, PrecisionGate]:
    """Each reduced-precision backend against fp32 onnxruntime on every state of ``data``."""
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
            out[kind] = PrecisionGate(installed=False, passed=False, reason=str(exc))
            continue
        reason = _not_reduced(kind, backend)
        if reason:
            log.warning("gate %s not run: %s", kind, reason)
            out[kind] = PrecisionGate(installed=True, passed=False, reason=reason)
            continue
        got = [backend.run(x)[0] for x in inputs]
        m = ranking_metrics((s, st.ranks) for s, st in zip(got, states, strict=True))
        agree = float(
            np.mean([np.argmax(a) == np.argmax(b) for a, b in zip(got, ref, strict=True)])
        )
        passed = meets_gate_rule(agree, m["top1"], ref_m["top1"], m["pmr"], ref_m["pmr"])
        out[kind] = PrecisionGate(
            installed=True,
            passed=bool(passed),
            states=len(states),
            top1_agreement=agree,
            top1=m["top1"],
            pmr=m["pmr"],
            top1_fp32=ref_m["top1"],
            pmr_fp32=ref_m["pmr"],
            rule=GATE_RULE,
        )
        log.info("gate %s: %s", kind, out[kind])
    return out


REAL_RULE = "on real clusters: no first pick changed, no annotated pair flipped"


def synthetic_passed(gate: PrecisionGate) -> bool:
    """Whether ``gate``'s synthetic measures meet ``GATE_RULE`` (whatever the real check said)."""
    values = (gate.top1_agreement, gate.top1, gate.top1_fp32, gate.pmr, gate.pmr_fp32)
    if any(v is None for v in values):
        return False
    return meets_gate_rule(*(float(v) for v in values))  # type: ignore[arg-type]


def meets_gate_rule(agree: float, top1: float, top1_ref: float, pmr: float, pmr_ref: float) -> bool:
    """``GATE_RULE``: first choices agree with fp32 often enough, Top-1 and PMR stay close."""
    return (
        agree >= GATE_AGREEMENT
        and abs(top1 - top1_ref) <= GATE_MAX_DELTA
        and abs(pmr - pmr_ref) <= GATE_MAX_DELTA
    )


def real_checks(card: ModelCard, onnx_path: Path, clusters: list[Path], kinds) -> dict[str, dict]:
    """Each reduced-precision backend of ``kinds`` against fp32 onnxruntime on the real
    clusters of the ``clusters`` files, ranked through the service's path (``export.real``): first
    picks changed and annotated pairs flipped. A backend not installed or not computing its
    reduced precision on this CPU is left out."""
    from export.data.realdata import load_clusters
    from export.real import disagreement, service_scores, views
    from service.runtime.ranker import Ranker

    vs = views([c for path in clusters for c in load_clusters(path)])
    ref_ranker = Ranker(card, OnnxRuntimeBackend(onnx_path))
    ref = [service_scores(ref_ranker, v) for v in vs]
    out = {}
    for kind in kinds:
        try:
            backend = load_backend(kind, onnx_path)
        except BackendError:
            continue
        if _not_reduced(kind, backend):
            continue
        ranker = Ranker(card, backend)
        d = disagreement([service_scores(ranker, v) for v in vs], ref, vs)
        passed = d["first_picks_changed"] == 0 and d["pairs_flipped"] == 0
        out[kind] = {
            "clusters": len(vs),
            **d,
            "files": [p.name for p in clusters],
            "rule": REAL_RULE,
            "passed": passed,
        }
        log.info("real gate %s: %s", kind, out[kind])
    return out


def with_real_checks(card: ModelCard, onnx_path: Path, clusters: list[Path]) -> ModelCard:
    """``card`` with each gate it records checked on real clusters too: a gate passes only if
    it meets ``GATE_RULE`` and changed nothing there (``REAL_RULE``)."""
    checks = real_checks(card, onnx_path, clusters, list(card.precision_gates))
    gates = dict(card.precision_gates)
    for kind, real in checks.items():
        gate = gates[kind]
        gates[kind] = dataclasses.replace(
            gate,
            real=real,
            passed=synthetic_passed(gate) and real["passed"],
        )
    return dataclasses.replace(card, precision_gates=gates)


def regate(
    weights: Path, data: Path, kinds=None, real: list[Path] | None = None
) -> tuple[ModelCard, dict[str, str]]:
    """Runs the precision gates of the card in ``weights`` on ``data`` on this machine and
    writes the card back. A gate this machine cannot measure (``_not_reduced``, backend not
    installed) keeps the card's earlier result when that one was measured. ``kinds``: the
    gates the card records (default; ``REDUCED_PRECISION`` when it records none). Every file
    the card has a digest for must match it. With ``real`` (a clusters file), each gate is
    also checked on those real clusters (``with_real_checks``). Returns the card and, per
    gate, what happened ("measured", "kept" or "not run")."""
    card_path = weights / "model.json"
    card = ModelCard.load(card_path)
    for name, want in card.sha256.items():
        path = weights / name
        if path.is_file() and file_sha256(path) != want:
            raise ValueError(f"{path} is not the file its card describes (sha256 differs)")
    onnx_path = weights / card.artifacts.onnx
    if kinds is None:
        kinds = [k for k in (*REDUCED_PRECISION, OPENVINO_INT8) if k in card.precision_gates]
        kinds = kinds or list(REDUCED_PRECISION)
    fresh = precision_gates(onnx_path, card.preprocess, data, tuple(kinds))
    gates = dict(card.precision_gates)
    what = {}
    for kind, gate in fresh.items():
        old = gates.get(kind)
        if gate.states is None and old is not None and old.states is not None:
            what[kind] = "kept"
        else:
            gates[kind] = gate
            what[kind] = "measured" if gate.states is not None else "not run"
    card = dataclasses.replace(card, precision_gates=gates)
    if real:
        card = with_real_checks(card, onnx_path, real)
    card.save(card_path)
    return card, what


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--weights", type=Path, default=Path("weights"), help="folder of model.json")
    ap.add_argument("--data", type=Path, required=True, help="states the gates run on")
    ap.add_argument(
        "--kind",
        action="append",
        choices=[*REDUCED_PRECISION, OPENVINO_INT8],
        help="a backend to gate, repeatable (default: the card's gates)",
    )
    ap.add_argument(
        "--real-clusters",
        type=Path,
        nargs="+",
        help="clusters.json files of real photos: a gate also needs no change on them",
    )
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    try:
        card, what = regate(args.weights, args.data, args.kind, args.real_clusters)
    except ValueError as exc:  # ModelCardError included
        ap.error(str(exc))
    for kind, done in what.items():
        print(json.dumps({"gate": kind, "result": done, **card.precision_gates[kind].to_dict()}))


if __name__ == "__main__":
    main()
