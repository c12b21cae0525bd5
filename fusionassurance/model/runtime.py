"""The planner network on ONNX Runtime, for driving (``runtime='onnx'``,
the network agents' default); training and the torch reference stay in
``model.network``.

The network splits in two at the lidar (``PlannerNet.dense``):
1. the lidar's point stage stays in torch (``lidar.points_to_image``: points
   -> pillars -> the simplified PointNet -> max per pillar, or the histogram):
   a few thousand points of scatter and gather, which ONNX expresses only as a
   chain of small nodes (slower on ONNX Runtime than in torch, and slower
   again in numpy, measured);
2. everything after it (cameras, the lidar CNN, the transformer, the heads),
   whose input shapes are fixed: an ONNX graph exported from the checkpoint
   with ``torch.onnx.export`` and run by ONNX Runtime on one thread.

Outputs match the torch model within ``TOLERANCE`` (float32 rounding of other
kernels; ``tests/model/test_runtime.py`` checks it on the shipped checkpoints).
The export is cached on disk, keyed by the checkpoint's content, the export
code's revision and the torch and onnxruntime versions
(``cache_dir()``: ``~/.cache/fusionassurance/onnx`` by default), and made once
under a file lock when several workers start together."""

from __future__ import annotations

import fcntl
import hashlib
import logging
import os
import warnings
from pathlib import Path

import numpy as np


EXPORT_REVISION = 1
"""bumped when the exported graph or the split changes"""
TOLERANCE = {"waypoints": 1e-3, "bev_logit": 1e-3, "bev_reg": 1e-3, "red_light_logit": 1e-3,
             "stop_sign_logit": 1e-3, "junction_logit": 1e-3, "path": 1e-3}
"""largest absolute difference to the torch model's raw outputs accepted (waypoints in metres, logits)"""
OUTPUTS = ("waypoints", "bev_logit", "bev_reg", "red_light_logit", "stop_sign_logit", "junction_logit", "path")


def runtime_signature() -> str:
    """What an agent's configuration signs of the runtime (a new version drives its records again)."""
    import onnxruntime  # lazy: loads onnxruntime

    return f"onnxruntime {onnxruntime.__version__}, export revision {EXPORT_REVISION}"


def cache_dir() -> Path:
    """``$FUSIONASSURANCE_CACHE``, else ``$XDG_CACHE_HOME`` or ``~/.cache``, then ``fusionassurance``
    (the exports go to its ``onnx`` folder; the controller's compiled code beside, ``control.codegen``)."""
    root = os.environ.get("FUSIONASSURANCE_CACHE")
    if root:
        return Path(root)
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "fusionassurance"


def _versions() -> str:
    import onnxruntime  # lazy: loads onnxruntime
    import torch  # lazy: loads torch

    return f"torch{torch.__version__}-ort{onnxruntime.__version__}-r{EXPORT_REVISION}"


# ------------------------------------------------------------------ the dense part on ONNX Runtime
def _export(model, path: Path, image_shape: tuple[int, ...]) -> None:
    import torch  # lazy: loads torch
    from torch import nn  # lazy: loads torch

    class Dense(nn.Module):
        def __init__(self, m):
            super().__init__()
            self.m = m

        def forward(self, cameras, lidar_image, speed, target_point):
            out = self.m.dense(cameras, lidar_image, speed, target_point)
            return tuple(out[k] for k in OUTPUTS if k in out)

    cfg = model.cfg
    args = (torch.zeros(1, cfg.cameras, cfg.image_height_px, cfg.image_width_px, 3, dtype=torch.uint8),
            torch.zeros(image_shape, dtype=torch.float32), torch.zeros(1), torch.zeros(1, 2))
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        logging.getLogger("torch.onnx").setLevel(logging.ERROR)
        torch.onnx.export(Dense(model).eval(), args, str(tmp), dynamo=True, verbose=False,
                          input_names=["cameras", "lidar_image", "speed", "target_point"],
                          output_names=[k for k in OUTPUTS if k != "path" or model.path is not None])
    data = tmp.with_name(tmp.name + ".data")
    if data.exists():  # weights kept beside the graph: fold them in (the file is one artefact)
        import onnx  # lazy: loads onnx

        onnx.save_model(onnx.load(str(tmp)), str(tmp), save_as_external_data=False)
        data.unlink()
    os.replace(tmp, path)


def exported(model, checkpoint_sha256: str) -> Path:
    """The ONNX file of ``model``'s dense part, exported once and cached."""
    g = model.lidar.grid
    shape = (1, getattr(model.lidar, "channels", 2), g.rows, g.cols)
    key = hashlib.sha256(f"{checkpoint_sha256}-{_versions()}".encode()).hexdigest()[:20]
    d = cache_dir() / "onnx"
    d.mkdir(parents=True, exist_ok=True)
    path = d / f"planner-{key}.onnx"
    if path.is_file():
        return path
    with open(d / f"planner-{key}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # another worker may be exporting it now: wait for it
        if not path.is_file():
            _export(model, path, shape)
    return path


class OnnxPlanner:
    """``raw(batch)`` as ``PlannerNet.forward``: the point stage in torch,
    the rest on ONNX Runtime (``threads``); numpy outputs."""

    def __init__(self, model, checkpoint_sha256: str, threads: int = 1):
        import onnxruntime as ort  # lazy: loads onnxruntime

        self.model = model
        self.path = exported(model, checkpoint_sha256)
        so = ort.SessionOptions()
        so.intra_op_num_threads = max(1, int(threads))
        so.inter_op_num_threads = 1
        so.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
        so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        so.log_severity_level = 3
        try:
            self.session = ort.InferenceSession(str(self.path), so, providers=["CPUExecutionProvider"])
        except Exception:  # noqa: BLE001 - a cached file cut short or damaged: export it again, once
            self.path.unlink(missing_ok=True)
            self.path = exported(model, checkpoint_sha256)
            self.session = ort.InferenceSession(str(self.path), so, providers=["CPUExecutionProvider"])
        self.outputs = [o.name for o in self.session.get_outputs()]

    def raw(self, batch: dict) -> dict[str, np.ndarray]:
        """``batch``: ``network.make_batch`` of one frame."""
        import torch  # lazy: loads torch

        with torch.inference_mode():
            image = self.model.lidar.points_to_image(batch["points"].float(), batch["points_batch"], 1)
        feed = {"cameras": batch["cameras"].numpy(), "lidar_image": image.numpy(),
                "speed": batch["speed"].numpy().astype(np.float32),
                "target_point": batch["target_point"].numpy().astype(np.float32)}
        return dict(zip(self.outputs, self.session.run(self.outputs, feed)))
