"""Inference runtimes behind one small interface: scores = backend.run(global, local, mask).

``onnxruntime`` is the default and needs no torch; ``torchscript`` needs the ``train`` extra.
``backend.lanes(n)`` gives n one-thread runners of the same model that may run at once: on a
small CPU, two requests that overlap each take one core instead of queueing for both.
"""

from __future__ import annotations

from pathlib import Path
from typing import Protocol

import numpy as np

INPUT_NAMES = ("global", "local", "mask")
OUTPUT_NAMES = ("scores",)


class BackendError(RuntimeError):
    """A model file that cannot be loaded by the chosen runtime."""


class Backend(Protocol):
    name: str

    def run(self, global_img: np.ndarray, local_imgs: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """float32 [B, 3, G, G], [B, N, 3, L, L], [B, N] -> scores float32 [B, N]."""
        ...

    def lanes(self, n: int) -> list[Backend]:
        """n one-thread runners of the same model that may run at the same time (or none)."""
        ...


class OnnxRuntimeBackend:
    name = "onnxruntime"

    SPIN = ("off", "run", "always")

    def __init__(self, path: str | Path, intra_threads: int = 0, spin: str = "run"):
        """``spin``: whether worker threads wait for the next operator by spinning. "run":
        during a run only, they sleep once it ends (spinning saves the wake-up of every
        operator; spinning between requests would take the cores the HTTP server needs)."""
        import onnxruntime as ort

        if spin not in self.SPIN:
            raise ValueError(f"spin must be one of {self.SPIN}, not {spin!r}")
        self.path, self.spin = Path(path), spin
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
        if names != INPUT_NAMES:
            raise BackendError(f"ONNX model {path} has inputs {names}, expected {INPUT_NAMES}")

    def run(self, global_img: np.ndarray, local_imgs: np.ndarray, mask: np.ndarray) -> np.ndarray:
        feeds = {"global": global_img, "local": local_imgs, "mask": mask}
        return self.session.run(OUTPUT_NAMES, feeds)[0]

    def lanes(self, n: int) -> list[Backend]:
        """n sessions of one thread each (onnxruntime sessions run concurrently)."""
        out = []
        for _ in range(n):
            lane = OnnxRuntimeBackend(self.path, intra_threads=1, spin=self.spin)
            lane.name = self.name
            out.append(lane)
        return out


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

    def run(self, global_img: np.ndarray, local_imgs: np.ndarray, mask: np.ndarray) -> np.ndarray:
        t = self.torch
        with t.inference_mode():
            out = self.module(
                t.from_numpy(global_img), t.from_numpy(local_imgs), t.from_numpy(mask)
            )
        return out.float().numpy()

    def lanes(self, n: int) -> list[Backend]:
        """None: torch's thread pool is process-wide, so runs cannot be given a core each."""
        return []


class OpenVinoBackend:
    """OpenVINO on the CPU; ``precision="bf16"`` runs on AMX / AVX512-BF16 where present."""

    def __init__(self, path: str | Path, precision: str = "f32", threads: int = 0):
        try:
            import openvino as ov
        except ImportError as exc:
            raise BackendError(
                "the openvino backend needs openvino (pip install '.[openvino]')"
            ) from exc
        self.name = "openvino" if precision == "f32" else f"openvino-{precision}"
        self.path, self.precision = Path(path), precision
        self.core = ov.Core()
        try:
            self.model = self.core.read_model(str(path))  # read once, compiled per use
        except Exception as exc:  # openvino raises RuntimeError and its own types
            raise BackendError(f"cannot read {path} with OpenVINO: {exc}") from exc
        config = {"INFERENCE_PRECISION_HINT": precision, "PERFORMANCE_HINT": "LATENCY"}
        if threads:
            config["INFERENCE_NUM_THREADS"] = threads
        self.compiled = self._compile(config)
        self.request = self.compiled.create_infer_request()
        self.output = self.compiled.output(OUTPUT_NAMES[0])

    def _compile(self, config: dict):
        try:
            return self.core.compile_model(self.model, "CPU", config)
        except Exception as exc:  # openvino raises RuntimeError and its own types
            raise BackendError(f"cannot compile {self.path} with OpenVINO: {exc}") from exc

    def run(self, global_img: np.ndarray, local_imgs: np.ndarray, mask: np.ndarray) -> np.ndarray:
        out = self.request.infer({"global": global_img, "local": local_imgs, "mask": mask})
        return np.asarray(out[self.output], dtype=np.float32)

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
        return [_OpenVinoLane(self.name, compiled) for _ in range(n)]


class _OpenVinoLane:
    """One infer request (one stream) of a model compiled for throughput."""

    def __init__(self, name: str, compiled):
        self.name = name
        self.request = compiled.create_infer_request()
        self.output = compiled.output(OUTPUT_NAMES[0])

    run = OpenVinoBackend.run

    def lanes(self, n: int) -> list[Backend]:
        return []
