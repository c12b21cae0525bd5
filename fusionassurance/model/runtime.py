"""The planner network on ONNX Runtime, for driving (``runtime='onnx'``,
the network agents' default); training and the torch reference stay in
``model.network``.

The network splits in two at the lidar (``PlannerNet.dense``):
1. the lidar's point stage (``lidar.points_to_image``: points -> pillars ->
   the simplified PointNet -> max per pillar, or the histogram): a few
   thousand points of scatter and gather, which ONNX expresses only as a
   chain of small nodes (slower on ONNX Runtime than in torch, measured). It
   runs as ``model.points``' twin of torch's kernels (the same pseudo-image
   bit for bit, compiled by ``model.native``) where those kernels are the
   ones the twin repeats (``kernels.twins_unusable``), else in torch;
2. everything after it (cameras, the lidar CNN, the transformer, the heads),
   whose input shapes are fixed: an ONNX graph exported from the checkpoint
   with ``torch.onnx.export`` and run by ONNX Runtime on one thread.

Outputs match the torch model within ``TOLERANCE`` (float32 rounding of other
kernels; ``tests/model/test_runtime.py`` checks it on the shipped checkpoints).
The export is cached on disk, keyed by the checkpoint's content, the export
code's revision and the torch and onnxruntime versions
(``cache_dir()``: ``~/.cache/fusionassurance/onnx`` by default), and made once
under a file lock when several workers start together. Beside it, under the
same key, what driving needs of the checkpoint besides the graph: its
metadata (the model config, the epoch) and the point stage's weights; with
those, ``OnnxPlanner.from_cache`` drives without importing torch (torch is
loaded only to export, the first time, or where the twins cannot stand in)."""

from __future__ import annotations

import fcntl
import hashlib
import json
import logging
import os
import warnings
from pathlib import Path

import numpy as np

from ..core.paths import cache_root
from . import kernels, points
from .settings import ModelConfig, model_config


EXPORT_REVISION = 1
"""bumped when the exported graph or the split changes"""
SIDECAR_REVISION = 1
"""bumped when what is cached beside the graph (``_sidecars``) changes"""
TOLERANCE = {"waypoints": 1e-3, "bev_logit": 1e-3, "bev_reg": 1e-3, "red_light_logit": 1e-3,
             "stop_sign_logit": 1e-3, "junction_logit": 1e-3, "path": 1e-3, "speed_logits": 1e-3}
"""largest absolute difference to the torch model's raw outputs accepted (waypoints in metres, logits)"""
OUTPUTS = ("waypoints", "bev_logit", "bev_reg", "red_light_logit", "stop_sign_logit", "junction_logit", "path",
           "speed_logits")


def exported_outputs(model) -> tuple[str, ...]:
    """The raw outputs the export computes: the model's heads, less the waypoint head's where a target-speed head
    and a path head make the decoded waypoints (``planner_output.decode_plan`` never reads it there; ONNX Runtime
    then skips its GRU)."""
    drop = {"path"} if model.path is None else set()
    drop |= {"speed_logits"} if getattr(model, "speed_head", None) is None else {"waypoints"}
    return tuple(k for k in OUTPUTS if k not in drop)


def runtime_signature() -> str:
    """What an agent's configuration signs of the runtime (a new version drives its records again)."""
    import onnxruntime  # lazy: loads onnxruntime

    return f"onnxruntime {onnxruntime.__version__}, export revision {EXPORT_REVISION}"


def cache_dir() -> Path:
    """``$FUSIONASSURANCE_CACHE``, else ``$XDG_CACHE_HOME`` or ``~/.cache``, then ``fusionassurance``
    (``core.paths.cache_root``: the exports go to its ``onnx`` folder; the controller's compiled code
    beside, ``control.codegen``, and the compiled point stage, ``model.native``)."""
    return cache_root()


def _versions() -> str:
    import onnxruntime  # lazy: loads onnxruntime

    return f"torch{kernels.torch_version()}-ort{onnxruntime.__version__}-r{EXPORT_REVISION}"


def _files(checkpoint_sha256: str) -> tuple[Path, Path, Path]:
    """The export of a checkpoint and its two sidecars (metadata, point-stage weights), one key."""
    key = hashlib.sha256(f"{checkpoint_sha256}-{_versions()}".encode()).hexdigest()[:20]
    d = cache_dir() / "onnx"
    return d / f"planner-{key}.onnx", d / f"planner-{key}.json", d / f"planner-{key}.npz"


def cached(checkpoint_sha256: str) -> tuple[Path, dict, dict[str, np.ndarray]] | None:
    """(ONNX file, checkpoint metadata, point-stage weights) of a checkpoint exported before, read without
    torch; None where any of them is missing or unreadable."""
    path, meta_path, weights_path = _files(checkpoint_sha256)
    try:
        side = json.loads(meta_path.read_text())
        if side.get("revision") != SIDECAR_REVISION or not path.is_file():
            return None
        with np.load(weights_path) as data:
            weights = {k: data[k] for k in data.files}
    except (OSError, ValueError, KeyError):
        return None
    return path, side["meta"], weights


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
            return tuple(out[k] for k in names)

    cfg = model.cfg
    names = exported_outputs(model)
    args = (torch.zeros(1, cfg.cameras, cfg.image_height_px, cfg.image_width_px, 3, dtype=torch.uint8),
            torch.zeros(image_shape, dtype=torch.float32), torch.zeros(1), torch.zeros(1, 2))
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        logging.getLogger("torch.onnx").setLevel(logging.ERROR)
        torch.onnx.export(Dense(model).eval(), args, str(tmp), dynamo=True, verbose=False,
                          input_names=["cameras", "lidar_image", "speed", "target_point"],
                          output_names=list(names))
    data = tmp.with_name(tmp.name + ".data")
    if data.exists():  # weights kept beside the graph: fold them in (the file is one artefact)
        import onnx  # lazy: loads onnx

        onnx.save_model(onnx.load(str(tmp)), str(tmp), save_as_external_data=False)
        data.unlink()
    os.replace(tmp, path)


def exported(model, checkpoint_sha256: str, meta: dict | None = None) -> Path:
    """The ONNX file of ``model``'s dense part, exported once and cached (with its sidecars where
    ``meta``, the checkpoint's metadata, is given)."""
    g = model.lidar.grid
    shape = (1, getattr(model.lidar, "channels", 2), g.rows, g.cols)
    path, meta_path, weights_path = _files(checkpoint_sha256)
    d = path.parent
    d.mkdir(parents=True, exist_ok=True)
    if path.is_file() and (meta is None or cached(checkpoint_sha256) is not None):
        return path
    with open(path.with_suffix(".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # another worker may be exporting it now: wait for it
        if meta is not None and cached(checkpoint_sha256) is None:
            _sidecars(model, meta, meta_path, weights_path)  # before the graph: a graph in place has its sidecars
        if not path.is_file():
            _export(model, path, shape)
    return path


def _sidecars(model, meta: dict, meta_path: Path, weights_path: Path) -> None:
    tmp = f".{os.getpid()}.tmp"
    weights = points.weights_of(model)
    with open(weights_path.with_name(weights_path.name + tmp), "wb") as fh:
        np.savez(fh, **weights)
    os.replace(weights_path.with_name(weights_path.name + tmp), weights_path)
    meta_path.with_name(meta_path.name + tmp).write_text(json.dumps({"revision": SIDECAR_REVISION, "meta": meta},
                                                                    sort_keys=True))
    os.replace(meta_path.with_name(meta_path.name + tmp), meta_path)


def _session(path: Path, threads: int):
    import onnxruntime as ort  # lazy: loads onnxruntime

    so = ort.SessionOptions()
    so.intra_op_num_threads = max(1, int(threads))
    so.inter_op_num_threads = 1
    so.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    so.log_severity_level = 3
    return ort.InferenceSession(str(path), so, providers=["CPUExecutionProvider"])


def _channels(cfg: ModelConfig) -> int | None:
    return cfg.pointnet_channels if cfg.lidar_encoder == "pointpillars" else None


class OnnxPlanner:
    """``raw(batch)`` as ``PlannerNet.forward``: the point stage in numpy
    (``twins``: ``model.points``, where ``kernels.twins_unusable`` allows) or
    in torch, the rest on ONNX Runtime (``threads``); numpy outputs.

    ``OnnxPlanner(model, sha)`` exports ``model`` (a ``PlannerNet``) if need
    be; ``OnnxPlanner.from_cache(sha)`` takes an earlier export and needs no
    torch. ``meta``: the checkpoint's metadata (cached beside the export)."""

    def __init__(self, model, checkpoint_sha256: str, threads: int = 1, meta: dict | None = None,
                 _cache: tuple[Path, dict, dict] | None = None):
        self.model = model
        self.threads = max(1, int(threads))
        if _cache is None:
            self.path = exported(model, checkpoint_sha256, meta)
            self.meta, self.cfg = meta, model.cfg
            weights = points.weights_of(model)
        else:
            self.path, self.meta, weights = _cache
            self.cfg = model_config(self.meta["model_config"], f"{self.path} model_config")
        self.unusable = kernels.twins_unusable(threads, _channels(self.cfg))
        """why the point stage and the decoding run in torch (None: numpy's twins run them)"""
        self.twins = self.unusable is None
        self.stage = points.point_stage(self.cfg, weights) if self.twins else None
        try:
            self.session = _session(self.path, self.threads)
        except Exception:  # noqa: BLE001 - a cached file cut short or damaged: export it again, once
            self.path.unlink(missing_ok=True)
            if model is None:
                raise
            self.path = exported(model, checkpoint_sha256, meta)
            self.session = _session(self.path, self.threads)
        self.outputs = [o.name for o in self.session.get_outputs()]

    @classmethod
    def from_cache(cls, checkpoint_sha256: str, threads: int = 1) -> "OnnxPlanner | None":
        """The planner of an earlier export, without torch; None where the cache lacks it (or it is
        damaged), or where the point stage or the decoding would need torch here."""
        found = cached(checkpoint_sha256)
        if found is None:
            return None
        try:
            cfg = model_config(found[1]["model_config"], "cached model_config")
        except Exception:  # noqa: BLE001 - a sidecar of another version: export again
            return None
        if kernels.twins_unusable(threads, _channels(cfg)) is not None:
            return None
        try:
            return cls(None, checkpoint_sha256, threads, _cache=found)
        except Exception:  # noqa: BLE001 - a damaged graph (removed): the caller exports again
            return None

    def raw(self, batch: dict) -> dict[str, np.ndarray]:
        """``batch``: ``arrays.stack_samples`` (or ``network.make_batch``) of one frame."""
        if self.stage is not None:
            image = self.stage(np.asarray(batch["points"], np.float32))
        else:
            import torch  # lazy: loads torch

            with torch.inference_mode():
                pts = torch.as_tensor(np.asarray(batch["points"], np.float32))
                image = self.model.lidar.points_to_image(pts, torch.as_tensor(np.asarray(batch["points_batch"])),
                                                         1).numpy()
        feed = {"cameras": np.asarray(batch["cameras"]), "lidar_image": image,
                "speed": np.asarray(batch["speed"]).astype(np.float32),
                "target_point": np.asarray(batch["target_point"]).astype(np.float32)}
        return dict(zip(self.outputs, self.session.run(self.outputs, feed)))
