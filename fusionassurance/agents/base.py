"""The interfaces: ``Agent`` (what every agent implements: an Observation
in, a Command out) and ``Planner`` (an Observation in, a PlannerOutput out:
the network, the oracle), and ``PlannerAgent``, a Planner and a Controller
composed as the paper's Fig. 2: plan -> controller -> Command."""

from __future__ import annotations

import dataclasses
import math
import time
from abc import ABC, abstractmethod
from typing import TYPE_CHECKING

from ..control.base import Controller, EgoMeasurement
from ..core.command import Command
from ..core.planner_output import PlannerOutput, Pose2D, carry_plan

if TYPE_CHECKING:  # pragma: no cover
    from ..world.observation import Observation
    from ..world.route import PlannedRoute


class Agent(ABC):
    """Acts at 10 Hz on an Observation; returns a Command."""

    name: str = "agent"

    def reset(self, route: "PlannedRoute", seed: int) -> None:
        """Called once before the route starts."""

    @abstractmethod
    def act(self, obs: "Observation") -> Command:
        """One agent step (every 0.1 s of simulation time)."""

    def debug_info(self) -> dict:
        """Optional per-step diagnostics recorded in the trace."""
        return {}

    def timings_ms(self) -> dict[str, float]:
        """Wall time of the parts of the last ``act`` [ms] (e.g. ``sensor_lidar``,
        ``inference``, ``controller``): summed over a drive by ``bench sim``,
        never recorded (a record holds what the seed decides, not the machine)."""
        return {}

    def close(self) -> None:
        """Release resources at the end of a route."""


class Planner(ABC):
    """One agent step's Observation -> a PlannerOutput (ego frame): waypoints,
    the BEV obstacle map, P(red light), P(stop sign), P(junction). The seam
    of the system: the network (``network.NetworkPlanner``) and the oracle
    (``oracle.OracleAdapter``) are planners, and any controller drives
    behind either."""

    def reset(self, route: "PlannedRoute | None", seed: int) -> None:
        """Called once before the route starts."""

    @abstractmethod
    def plan(self, obs: "Observation") -> PlannerOutput:
        """The plan of this agent step."""

    def timings_ms(self) -> dict[str, float]:
        """Wall time of the parts of the last ``plan`` [ms] (empty: ``PlannerAgent``
        times the whole plan as ``planner``)."""
        return {}

    def close(self) -> None:
        """Release resources at the end of a route."""


NAN_BRAKE = Command(-3.0, 0.0)
"""what a PlannerAgent sends instead of a command that is not finite"""


class PlannerAgent(Agent):
    """A Planner and a Controller, composed (Fig. 2): ``planner.plan(obs)``,
    then ``controller.step(plan, the measured ego)``. The controller sees only
    the plan and the ego's measured state (pose, velocities), as the paper's
    does. A controller that returns no Command fails the route with one clear
    line; a command that is not finite is replaced by braking (counted in
    ``debug_info``'s ``nan_guard``)."""

    def __init__(self, planner: Planner, controller: Controller, plan_period: int = 1):
        self.planner = planner
        self.controller = controller
        self.plan_period = max(1, int(plan_period))
        """plan every this many agent steps; in between the controller reads the last plan as it reads from
        where the ego is then (``planner_output.carry_plan``); 1: a plan every step"""
        self._planned: tuple | None = None  # (plan, pose, t) of the last plan made
        self._steps = 0
        self.last_plan: PlannerOutput | None = None
        self._nan_guard = 0
        self._timings: dict[str, float] = {}

    def reset(self, route: "PlannedRoute | None" = None, seed: int = 0) -> None:
        self.controller.reset()
        self.planner.reset(route, seed)
        self.last_plan = None
        self._planned, self._steps = None, 0

    def act(self, obs: "Observation") -> Command:
        t0 = time.perf_counter()
        e = obs.ego
        if self._planned is None or self._steps % self.plan_period == 0:
            plan = self.planner.plan(obs)  # sense -> plan (ego frame)
            self._planned = (plan, Pose2D(e.x, e.y, e.yaw), float(obs.t))
            planner_ms = self.planner.timings_ms() or {"planner": (time.perf_counter() - t0) * 1e3}
        else:  # the last plan, read from here
            made, pose, t_made = self._planned
            plan = carry_plan(made, pose, Pose2D(e.x, e.y, e.yaw), float(obs.t) - t_made)
            planner_ms = {"carry_plan": (time.perf_counter() - t0) * 1e3}
        self._steps += 1
        self.last_plan = plan
        t1 = time.perf_counter()
        cmd = self.controller.step(plan, EgoMeasurement(e.x, e.y, e.yaw, e.vx, e.vy, e.omega))  # transform -> control
        self._timings = {**planner_ms, "controller": (time.perf_counter() - t1) * 1e3}
        if not isinstance(cmd, Command):  # a user's controller (plug-in) with the wrong interface
            raise TypeError(f"{type(self.controller).__name__}.step returned {type(cmd).__name__}, not a Command")
        if not (math.isfinite(cmd.accel) and math.isfinite(cmd.steer)):  # never pass a NaN on
            self._nan_guard += 1
            return NAN_BRAKE
        return cmd

    def timings_ms(self) -> dict[str, float]:
        return self._timings

    def debug_info(self) -> dict:
        """The controller's diagnostics (``ctrl_*``), the MPC solver's ``solve_ms``,
        ``iters``, ``status``, ``fallback`` unprefixed, and ``nan_guard``."""
        ctrl = self.controller.debug_info()
        info = {f"ctrl_{k}": v for k, v in ctrl.items()}
        for key in ("solve_ms", "iters", "status", "fallback"):
            if key in ctrl:
                info[key] = ctrl[key]
        return info

    def nan_guard_info(self) -> dict:
        return {"nan_guard": float(self._nan_guard)} if self._nan_guard else {}

    def close(self) -> None:
        self.planner.close()


def settings_of(obj, depth: int = 0) -> dict:
    """The dataclass settings ``obj`` holds, and those of the package objects it
    holds one level down: what an agent's record signs as its configuration
    when the agent does not say it (``config()``)."""
    out = {}
    for key, val in sorted(vars(obj).items()):
        if dataclasses.is_dataclass(val) and not isinstance(val, type):
            out[key] = dataclasses.asdict(val)
        elif depth < 1 and type(val).__module__.startswith("fusionassurance") and hasattr(val, "__dict__"):
            sub = settings_of(val, depth + 1)
            if sub:
                out[key] = sub
    return out
