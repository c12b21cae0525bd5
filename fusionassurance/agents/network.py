"""The network agent: sensors -> planner network -> PlannerOutput (ego
frame) -> a controller preset -> Command; the paper's full pipeline (Fig. 2).

``NetworkAgent(checkpoint=None, controller='mpc_pf', lidar_encoder='pointpillars')``
is ``NetworkPlanner`` + a controller (``base.PlannerAgent``); the registry's
rows pair a lidar encoder with each controller (``fusionassurance`` =
PointPillars + MPC with potential fields, ``interfuser`` = InterFuser's
controller, and the ablation rows: pointpillars / histogram x pid / mpc /
mpc_pf). Without ``checkpoint`` an agent loads the shipped one of its lidar
encoder (``default_checkpoint``); a checkpoint whose encoder is not the
agent's is refused, naming the file. The sensors are rendered from the Observation the agent
receives, exactly as the collection rendered them (so signal heads off the
route stay dark in both).

On ONNX Runtime (the default) with the checkpoint exported before
(``model.runtime``'s cache), a planner needs no torch: the checkpoint's
metadata comes from the cache, the point stage and the decoding from numpy's
twins of torch's kernels (``model.points``, ``model.arrays``; the same
numbers bit for bit). Torch is imported to export (the first time), for
``runtime='torch'`` or a GPU, and where the twins cannot stand in
(``kernels.twins_unusable``: another torch build, other kernels, more than
one thread)."""

from __future__ import annotations

import hashlib
import time
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..core import numerics
from ..core.errors import CheckpointError, ConfigError
from ..core.planner_output import PlannerOutput
from ..core.vehicle import VehicleParams
from ..model.arrays import decode_arrays, stack_samples
from ..model.settings import model_config
from ..model.dataset import CAMERA_ORDER, crop_lidar  # CAMERA_ORDER: the order the network was trained on
from ..model.runtime import OnnxPlanner, cached, runtime_signature
from ..model.shipped import DEFAULT_CHECKPOINTS, default_checkpoint  # noqa: F401 - re-exported
from ..sensors.labels import target_point
from ..sensors.suite import SensorSuite
from .base import Planner, PlannerAgent, settings_of
from .plugins import any_controller


if TYPE_CHECKING:  # pragma: no cover
    from ..world.observation import Observation
    from ..world.route import PlannedRoute


DEFAULT_CONTROLLER = "mpc_pf"
"""the controller behind the network when none is named (the paper's)"""
RUNTIMES = ("onnx", "torch")
"""how the network runs: ONNX Runtime (the default) or torch"""


def load_planner(path: str | Path, lidar_encoder: str | None = None, device="cpu"):
    """(model, metadata) of ``path``; ``CheckpointError`` naming it when
    unusable, or when its lidar encoder is not ``lidar_encoder``."""
    from ..model.train import load_checkpoint  # lazy: loads torch

    model, meta = load_checkpoint(path, device)
    _check_encoder(path, model.cfg.lidar_encoder, lidar_encoder)
    return model, meta


def _check_encoder(path: str | Path, found: str, wanted: str | None) -> None:
    if wanted is not None and found != wanted:
        raise CheckpointError(path, f"model_config.lidar_encoder is '{found}', this agent needs a '{wanted}' checkpoint")


def check_checkpoint(path: str | Path, lidar_encoder: str | None = None) -> dict:
    """Load ``path`` once, as the agent will (see ``load_planner``); returns its metadata. A
    checkpoint exported before (``model.runtime``'s cache, keyed by its content) was loaded then:
    its cached metadata is checked, without torch."""
    if Path(path).is_file():
        found = cached(_sha256(path))
        if found is not None:
            meta = found[1]
            _check_encoder(path, model_config(meta["model_config"], f"{path} model_config").lidar_encoder,
                           lidar_encoder)
            return meta
    return load_planner(path, lidar_encoder)[1]


class NetworkPlanner(Planner):
    """Sensors -> the planner network -> PlannerOutput (ego frame): the
    cameras and the lidar rendered from the Observation (``SensorSuite``),
    cropped as the training frames were, and the network's outputs decoded.

    ``checkpoint``: a file written by ``model.train`` (``CheckpointError``
    naming it when unusable, or when its lidar encoder is not
    ``lidar_encoder``); ``threads``: CPU threads for inference; ``device``:
    'cpu' or 'cuda'; ``runtime``: 'onnx' (the default on the CPU: the
    network after the lidar's point stage on ONNX Runtime, ``model.runtime``,
    outputs within ``runtime.TOLERANCE`` of torch's) or 'torch' (the model as
    trained, the records made before ONNX Runtime)."""

    def __init__(self, checkpoint: str | Path, lidar_encoder: str | None = None, threads: int = 1,
                 device: str = "cpu", runtime: str = "onnx"):
        numerics.note_torch()  # the record signs torch's MKL branch (numerics.py), the twins' too (kernels.py)
        self.checkpoint = str(checkpoint)
        self.device = str(device)
        self.onnx = None
        self.model = None
        on_cpu = self.device.split(":")[0] == "cpu"
        if runtime == "onnx" and on_cpu and Path(checkpoint).is_file():
            self.checkpoint_sha256 = _sha256(checkpoint)
            self.onnx = OnnxPlanner.from_cache(self.checkpoint_sha256, threads=max(1, int(threads)))
        if self.onnx is not None:  # exported before: no torch
            self.meta, self.cfg = self.onnx.meta, self.onnx.cfg
            _check_encoder(checkpoint, self.cfg.lidar_encoder, lidar_encoder)
        else:
            import torch  # lazy: loads torch

            if device == "cpu" and threads > 0:
                torch.set_num_threads(int(threads))
            self.device = torch.device(device)
            self.model, self.meta = load_planner(checkpoint, lidar_encoder, self.device)
            self.cfg = self.model.cfg
            self.checkpoint_sha256 = _sha256(checkpoint)
        if runtime not in RUNTIMES:
            raise ConfigError("runtime", None, f"unknown runtime {runtime!r}; one of {', '.join(RUNTIMES)}")
        if runtime == "onnx" and not on_cpu:
            runtime = "torch"  # ONNX Runtime's CPU build only: a GPU runs torch
        self.runtime = runtime
        if runtime == "onnx" and self.onnx is None:
            self.onnx = OnnxPlanner(self.model, self.checkpoint_sha256, threads=max(1, int(threads)), meta=self.meta)
        if runtime == "onnx":
            numerics.note_onnx()
        self.sensors = SensorSuite(seed=0)
        self.infer_ms = 0.0
        self.last_sample: dict | None = None
        self._timings: dict[str, float] = {}

    def config(self) -> dict:
        """The checkpoint (path and content hash), its epoch and model, and the runtime."""
        cfg = {"checkpoint": self.checkpoint, "checkpoint_sha256": self.checkpoint_sha256,
               "checkpoint_epoch": self.meta.get("epoch"), "model_config": self.meta.get("model_config")}
        if self.runtime != "torch":  # (absent: torch, as every record before ONNX Runtime)
            cfg["runtime"] = runtime_signature()
        return cfg

    def reset(self, route: "PlannedRoute | None" = None, seed: int = 0) -> None:
        self.sensors.reset(seed)

    def plan(self, obs: "Observation") -> PlannerOutput:
        """1. render the sensors, 2. run the network -> PlannerOutput (ego frame)."""
        pc = time.perf_counter
        frame = self.sensors.render(obs, bev=False)  # the network reads cameras and lidar, not the BEV raster
        t0 = pc()
        # the same crop (and float16 rounding) as the training frames, so the point density matches
        sample = {"cameras": np.stack([frame.cameras[k] for k in CAMERA_ORDER]), "lidar": crop_lidar(frame.lidar),
                  "speed_mps": obs.ego.vx, "target_point_m": target_point(obs, self.sensors.config.labels.target_point_m)}
        self.last_sample = sample  # (on-policy data records what the network saw: running.dagger)
        batch = stack_samples([sample], self.cfg.max_points)
        t1 = pc()
        if self.onnx is not None and self.onnx.twins:
            raw = self.onnx.raw(batch)
            t2 = pc()
            plan = decode_arrays(raw)[0]
        else:
            plan, t2 = self._plan_torch(batch, pc)
        t3 = pc()
        self.infer_ms = (t3 - t1) * 1e3
        timings = {f"sensor_{k}": v for k, v in frame.timings_ms.items() if k not in ("cameras", "total", "bev")}
        timings.update({"preprocess": (t1 - t0) * 1e3, "inference": (t2 - t1) * 1e3, "decode": (t3 - t2) * 1e3})
        self._timings = timings
        return plan

    def _plan_torch(self, batch: dict, pc) -> tuple[PlannerOutput, float]:
        """The network and the decoding in torch (the point stage too, without ONNX Runtime)."""
        import torch  # lazy: loads torch

        from ..model.network import decode_outputs  # lazy: loads torch

        if self.onnx is not None:
            raw = {k: torch.from_numpy(v) for k, v in self.onnx.raw(batch).items()}
        else:
            with torch.inference_mode():
                raw = self.model({k: torch.from_numpy(v).to(self.device) for k, v in batch.items()})
        t2 = pc()
        return decode_outputs(raw)[0], t2

    def timings_ms(self) -> dict[str, float]:
        return self._timings


class NetworkAgent(PlannerAgent):
    """The planner network (``NetworkPlanner``) + a controller: the paper's
    full pipeline when the controller is ``mpc_pf``.

    ``checkpoint``: default the shipped one of ``lidar_encoder``
    ('pointpillars' or 'histogram'); ``controller``: a preset name of
    ``control/presets``, a TOML path or a plug-in spec; ``threads``,
    ``device``, ``runtime``: as ``NetworkPlanner``'s; ``plan_period``: the
    network plans every this many agent steps, the controller reading the last
    plan from where the ego is in between (``PlannerAgent``). The registry's network
    rows (``fusionassurance``, ``interfuser``, the ablations) are this class
    with their controller and lidar encoder."""

    name = "network"
    default_controller = DEFAULT_CONTROLLER

    def __init__(self, checkpoint: str | Path | None = None, controller: str | Path | None = None, threads: int = 1,
                 device: str = "cpu", vehicle: VehicleParams | None = None, runtime: str = "onnx",
                 lidar_encoder: str = "pointpillars", plan_period: int = 1):
        planner = NetworkPlanner(checkpoint or default_checkpoint(lidar_encoder), lidar_encoder, threads, device,
                                 runtime)
        self.controller_preset = str(controller or DEFAULT_CONTROLLER)
        self.vehicle = vehicle or VehicleParams()
        super().__init__(planner, any_controller(self.controller_preset, self.vehicle), plan_period)

    def config(self) -> dict:
        """What defines this agent (its record's agent_config_hash): the
        checkpoint (path and content hash), the model and the controller."""
        cfg = self.planner.config()
        cfg.update({"controller_preset": self.controller_preset, "controller": settings_of(self.controller)})
        if self.plan_period != 1:  # (absent: a plan every step, as every record before it)
            cfg["plan_period"] = self.plan_period
        return cfg

    def debug_info(self) -> dict:
        info = super().debug_info()
        info["infer_ms"] = self.planner.infer_ms
        if self.last_plan is not None:
            p = self.last_plan
            info.update({"p_red_light": p.p_red_light, "p_stop_sign": p.p_stop_sign, "p_junction": p.p_junction,
                         "objects": float(len(p.obstacles(peaks_only=True))),
                         "planned_speed_mps": float(p.planned_speeds_mps()[1])})
        info.update(self.nan_guard_info())
        return info


def _sha256(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]
