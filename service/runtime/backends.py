"""Inference runtimes behind one small interface: scores = backend.run(inputs).

``inputs`` maps the model's input names to arrays (``service.runtime.preprocess.model_inputs`` makes
them for one cluster, under the names ``preprocess.input_names`` lists: ``global``, ``local``,
``mask``, and ``boxes`` for a model that needs the fruit boxes); each backend reads the names
its model file takes and feeds those. ``onnxruntime`` is the default and needs no torch;
``torchscript`` needs the ``train`` extra.
``backend.lanes(n)`` gives n one-thread runners of the same model that may run at once: on a
small CPU, two requests that overlap each take one core instead of queueing for both.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from service.runtime.preprocess import input_names

OUTPUT_NAMES = ("scores",)


class BackendError(RuntimeError):
    """A model file that cannot be loaded by the chosen runtime."""


def _checked_names(names: tuple[str, ...], path) -> tuple[str, ...]:
    if names not in (input_names(False), input_names(True)):
        expected = " or ".join(str(input_names(b)) for b in (False, True))
        raise BackendError(f"model {path} has inputs {names}, expected {expected}")
    return names


def _feeds(names: tuple[str, ...], inputs: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
    missing = [n for n in names if n not in inputs]
    if missing:
        raise BackendError(f"the model takes {names}; missing {missing}")
    return {n: inputs[n] for n in names}


class Backend(Protocol):
    name: str
    input_names: tuple[str, ...]  # what the model file takes; ``run`` feeds only these

    def run(self, inputs: Mapping[str, np.ndarray]) -> np.ndarray:
        """float32 global [B, 3, G, G], local [B, N, 3, L, L], mask [B, N] (and boxes
        [B, N, 4]) by name -> scores float32 [B, N]."""
        ...

    def lanes(self, n: int) -> list[Backend]:
        """n one-thread runners of the same model that may run at the same time (or none)."""
        ...


class OnnxRuntimeBackend:
    SPIN = ("off", "run", "always")

    def __init__(
        self, path: str | Path, intra_threads: int = 0, spin: str = "run", name: str = "onnxruntime"
    ):
        """``spin``: whether worker threads wait for the next operator by spinning. "run":
        during a run only, they sleep once it ends (spinning saves the wake-up of every
        operator; spinning between requests would take the cores the HTTP server needs).
        ``name``: what the service reports (``onnxruntime-int8`` for the int8 file)."""
        import onnxruntime as ort

        if spin not in self.SPIN:
            raise ValueError(f"spin must be one of {self.SPIN}, not {spin!r}")
        self.name, self.path, self.spin = name, Path(path), spin
        opts = ort.SessionOptions()
        opts.intra_op_num_threads = intra_threads
        opts.inter_op_num_threads = 1  # unused: the graph runs sequentially
        opts.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
        opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        opts.add_session_config_entry("session.intra_op.allow_spinning", str(int(spin != "off")))
        opts.add_session_config_entry("session.inter_op.allow_spinning", "0")
        opts.add_session_config_entry("session.force_spinning_stop", str(int(spin == "run")))
        try:
            self.session = ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])
        except Exception as exc:  # onnxruntime raises several unrelated types
            raise BackendError(f"cannot load ONNX model {path}: {exc}") from exc
        names = tuple(i.name for i in self.session.get_inputs())
        self.input_names = _checked_names(names, path)

    def run(self, inputs: Mapping[str, np.ndarray]) -> np.ndarray:
        return self.session.run(OUTPUT_NAMES, _feeds(self.input_names, inputs))[0]

    def lanes(self, n: int) -> list[Backend]:
        """n sessions of one thread each (onnxruntime sessions run concurrently)."""
        return [
            OnnxRuntimeBackend(self.path, intra_threads=1, spin=self.spin, name=self.name)
            for _ in range(n)
        ]


class TorchScriptBackend:
    name = "torchscript"

    def __init__(self, path: str | Path, threads: int = 0):
        try:
            import torch
        except ImportError as exc:
            raise BackendError(
                "the torchscript backend needs torch (pip install '.[train]')"
            ) from exc
        if threads:
            torch.set_num_threads(threads)
        self.torch = torch
        try:
            self.module = torch.jit.load(str(path), map_location="cpu").eval()
        except Exception as exc:  # torch.jit raises RuntimeError and others
            raise BackendError(f"cannot load TorchScript model {path}: {exc}") from exc
        # A traced module's arguments are positional, in the order of GLSeqNet.forward.
        n_args = len(self.module.forward.schema.arguments) - 1  # less self
        self.input_names = _checked_names(input_names(True)[:n_args], path)

    def run(self, inputs: Mapping[str, np.ndarray]) -> np.ndarray:
        t = self.torch
        feeds = _feeds(self.input_names, inputs)
        with t.inference_mode():
            out = self.module(*(t.from_numpy(feeds[n]) for n in self.input_names))
        return out.float().numpy()

    def lanes(self, n: int) -> list[Backend]:
        """None: torch's thread pool is process-wide, so runs cannot be given a core each."""
        return []


def import_openvino():
    """The ``openvino`` module, its usage telemetry off: importing it otherwise starts
    threads that send usage data to Google Analytics and writes a client id under
    ``~/intel``, which a robot's offline network should never see.
    ``OPENVINO_TELEMETRY_OPTOUT=0`` in the environment keeps OpenVINO's own default."""
    os.environ.setdefault("OPENVINO_TELEMETRY_OPTOUT", "1")
    import openvino

    return openvino


class _OpenVinoRequest:
    """Runs one infer request of a compiled model (``request``, ``output``)."""

    input_names: tuple[str, ...]
    request: Any
    output: Any

    def run(self, inputs: Mapping[str, np.ndarray]) -> np.ndarray:
        # OpenVINO reads the caller's arrays in place and writes into its own output tensor,
        # which the next run reuses, so the scores are copied out (2 % off a run's p50 against
        # copying the inputs in, docs/latency.md).
        feeds = _feeds(self.input_names, inputs)
        out = self.request.infer(feeds, share_inputs=True, share_outputs=True)
        return np.array(out[self.output], dtype=np.float32)


class OpenVinoBackend(_OpenVinoRequest):
    """OpenVINO on the CPU, from an ONNX file or an OpenVINO IR (.xml); ``precision="bf16"``
    runs on AMX / AVX512-BF16 where present. An int8 IR (``export.quantize``) runs its
    quantized layers in int8 (AMX / VNNI) whatever ``precision``, the rest in ``precision``."""

    def __init__(
        self, path: str | Path, precision: str = "f32", threads: int = 0, name: str | None = None
    ):
        try:
            ov = import_openvino()
        except ImportError as exc:
            raise BackendError(
                "the openvino backend needs openvino (pip install '.[openvino]')"
            ) from exc
        self.name = name or ("openvino" if precision == "f32" else f"openvino-{precision}")
        self.path, self.precision = Path(path), precision
        self.core = ov.Core()
        try:
            self.model = self.core.read_model(str(path))  # read once, compiled per use
        except Exception as exc:  # openvino raises RuntimeError and its own types
            raise BackendError(f"cannot read {path} with OpenVINO: {exc}") from exc
        names = tuple(i.get_any_name() for i in self.model.inputs)
        self.input_names = _checked_names(names, path)
        config: dict[str, str | int] = {
            "INFERENCE_PRECISION_HINT": precision,
            "PERFORMANCE_HINT": "LATENCY",
        }
        if threads:
            config["INFERENCE_NUM_THREADS"] = threads
        self.compiled = self._compile(config)
        self.request = self.compiled.create_infer_request()
        self.output = self.compiled.output(OUTPUT_NAMES[0])

    @property
    def computes_in(self) -> str:
        """The precision OpenVINO compiled the model to run in on this CPU ("bf16", "f32",
        ...): a bf16 request runs in f32 on a CPU without AVX512-BF16 or AMX."""
        return self.compiled.get_property("INFERENCE_PRECISION_HINT").get_type_name()

    def _compile(self, config: dict):
        try:
            return self.core.compile_model(self.model, "CPU", config)
        except Exception as exc:  # openvino raises RuntimeError and its own types
            raise BackendError(f"cannot compile {self.path} with OpenVINO: {exc}") from exc

    def lanes(self, n: int) -> list[Backend]:
        """n streams of one thread each, from one model compiled for throughput. (n models
        compiled apart with a thread each were pinned to the same core and ran in turn.)"""
        compiled = self._compile(
            {
                "INFERENCE_PRECISION_HINT": self.precision,
                "PERFORMANCE_HINT": "THROUGHPUT",
                "NUM_STREAMS": n,
                "INFERENCE_NUM_THREADS": n,
            }
        )
        return [_OpenVinoLane(self.name, self.input_names, compiled) for _ in range(n)]


class _OpenVinoLane(_OpenVinoRequest):
    """One infer request (one stream) of a model compiled for throughput."""

    def __init__(self, name: str, names: tuple[str, ...], compiled):
        self.name, self.input_names = name, names
        self.request = compiled.create_infer_request()
        self.output = compiled.output(OUTPUT_NAMES[0])

    def lanes(self, n: int) -> list[Backend]:
        return []
