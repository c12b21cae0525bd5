"""The network agent: sensors -> planner network -> PlannerOutput (ego
frame) -> a controller preset -> Command; the paper's full pipeline (Fig. 2).

``NetworkAgent(checkpoint, controller='mpc_pf')``; the named variants pair a
checkpoint with each controller (``FusionAssuranceAgent`` = MPC with
potential fields, ``InterfuserNetworkAgent`` = InterFuser's controller, and
``pid`` / ``mpc``). The sensors are rendered from the Observation the agent
receives, exactly as the collection rendered them (so signal heads off the
route stay dark in both)."""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import torch

from ..control.base import EgoMeasurement
from ..control.command import Command
from ..control.factory import make_controller
from ..control.vehicle_model import VehicleParams
from ..planner_output import PlannerOutput
from ..sensors.labels import target_point
from ..sensors.suite import SensorSuite
from .base import Agent

if TYPE_CHECKING:  # pragma: no cover
    from ..world.observation import Observation
    from ..world.route import PlannedRoute

CAMERA_ORDER = ("front", "left", "right")
"""the order the network was trained on (``model.collect.CAMERA_ORDER``)"""


class NetworkAgent(Agent):
    """Planner network + a controller preset.

    ``checkpoint``: a file written by ``model.train`` (``CheckpointError``
    naming it when unusable); ``controller``: a preset name of
    ``control/presets`` or a TOML path; ``threads``: torch CPU threads for
    inference; ``device``: 'cpu' or 'cuda'."""

    name = "network"
    default_controller = "mpc_pf"

    def __init__(self, checkpoint: str | Path, controller: str | Path | None = None, threads: int = 1,
                 device: str = "cpu", vehicle: VehicleParams | None = None):
        from ..model.train import load_checkpoint

        if device == "cpu" and threads > 0:
            torch.set_num_threads(int(threads))
        self.device = torch.device(device)
        self.model, self.meta = load_checkpoint(checkpoint, self.device)
        self.checkpoint = str(checkpoint)
        self.vehicle = vehicle or VehicleParams()
        self.controller = make_controller(controller or self.default_controller, self.vehicle)
        self.sensors = SensorSuite(seed=0)
        self._last_plan: PlannerOutput | None = None
        self._infer_ms = 0.0
        self._nan_guard = 0

    def reset(self, route: "PlannedRoute | None" = None, seed: int = 0) -> None:
        self.controller.reset()
        self.sensors.reset(seed)
        self._last_plan = None

    # ------------------------------------------------------------ steps
    def perceive(self, obs: "Observation") -> PlannerOutput:
        """1. render the sensors, 2. run the network -> PlannerOutput (ego frame)."""
        from ..model.collect import crop_lidar
        from ..model.network import make_batch

        frame = self.sensors.render(obs)
        # the same crop (and float16 rounding) as the training frames, so the point density matches
        sample = {"cameras": np.stack([frame.cameras[k] for k in CAMERA_ORDER]), "lidar": crop_lidar(frame.lidar),
                  "speed_mps": obs.ego.vx, "target_point_m": target_point(obs, self.sensors.config.labels.target_point_m)}
        t0 = time.perf_counter()
        batch = make_batch([sample], self.model.cfg.max_points, device=self.device)
        plan = self.model.planner_outputs(batch)[0]
        self._infer_ms = (time.perf_counter() - t0) * 1e3
        return plan

    def act(self, obs: "Observation") -> Command:
        plan = self.perceive(obs)
        self._last_plan = plan
        e = obs.ego
        # 3. the controller sees only the plan and the measured ego state
        cmd = self.controller.step(plan, EgoMeasurement(e.x, e.y, e.yaw, e.vx, e.vy, e.omega))
        if not (math.isfinite(cmd.accel) and math.isfinite(cmd.steer)):  # never pass a NaN on
            self._nan_guard += 1
            return Command(-3.0, 0.0)
        return cmd

    def debug_info(self) -> dict:
        ctrl = self.controller.debug_info()
        info = {f"ctrl_{k}": v for k, v in ctrl.items()}
        for key in ("solve_ms", "iters", "status", "fallback"):
            if key in ctrl:
                info[key] = ctrl[key]
        info["infer_ms"] = self._infer_ms
        if self._last_plan is not None:
            p = self._last_plan
            info.update({"p_red_light": p.p_red_light, "p_stop_sign": p.p_stop_sign, "p_junction": p.p_junction,
                         "objects": float(len(p.obstacles(peaks_only=True))),
                         "planned_speed_mps": float(p.planned_speeds_mps()[1])})
        if self._nan_guard:
            info["nan_guard"] = float(self._nan_guard)
        return info


class FusionAssuranceAgent(NetworkAgent):
    """network + MPC with potential fields (the paper's agent)."""

    name, default_controller = "fusionassurance", "mpc_pf"


class InterfuserNetworkAgent(NetworkAgent):
    """network + InterFuser's rule-based controller."""

    name, default_controller = "interfuser", "interfuser"


class NetworkPidAgent(NetworkAgent):
    name, default_controller = "network-pid", "pid"


class NetworkMpcAgent(NetworkAgent):
    name, default_controller = "network-mpc", "mpc"
