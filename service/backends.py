"""Inference runtimes behind one small interface: scores = backend.run(global, local, mask).

``onnxruntime`` is the default and needs no torch; ``torchscript`` needs the ``train`` extra.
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


class OnnxRuntimeBackend:
    name = "onnxruntime"

    def __init__(
        self,
        path: str | Path,
        intra_threads: int = 0,
        inter_threads: int = 1,
        spin_wait: bool = False,
    ):
        import onnxruntime as ort

        opts = ort.SessionOptions()
        opts.intra_op_num_threads = intra_threads
        opts.inter_op_num_threads = inter_threads
        opts.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
        opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        # Spinning threads burn the cores the HTTP server needs between requests.
        opts.add_session_config_entry("session.intra_op.allow_spinning", "1" if spin_wait else "0")
        opts.add_session_config_entry("session.inter_op.allow_spinning", "1" if spin_wait else "0")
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
        config = {"INFERENCE_PRECISION_HINT": precision, "PERFORMANCE_HINT": "LATENCY"}
        if threads:
            config["INFERENCE_NUM_THREADS"] = threads
        try:
            core = ov.Core()
            self.compiled = core.compile_model(core.read_model(str(path)), "CPU", config)
        except Exception as exc:  # openvino raises RuntimeError and its own types
            raise BackendError(f"cannot compile {path} with OpenVINO: {exc}") from exc
        self.request = self.compiled.create_infer_request()
        self.output = self.compiled.output(OUTPUT_NAMES[0])

    def run(self, global_img: np.ndarray, local_imgs: np.ndarray, mask: np.ndarray) -> np.ndarray:
        out = self.request.infer({"global": global_img, "local": local_imgs, "mask": mask})
        return np.asarray(out[self.output], dtype=np.float32)
