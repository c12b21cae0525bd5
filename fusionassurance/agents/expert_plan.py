"""The expert-plan oracle: a perfect network (issue 28).

The planner network is trained to output the expert's future waypoints and
the ground-truth labels of its frame (sensors.labels). This planner outputs
exactly what a perfect network would: at every step it asks the expert
(agents.expert) what it means to do (``ExpertAgent.intent``: the path it
steers along, every speed constraint ahead) and rolls that plan out over
the network's horizon (``WAYPOINT_COUNT`` waypoints ``WAYPOINT_DT_S``
apart, the labels' format and timing): pure pursuit on the expert's path
and the expert's speed law towards its constraints, on a kinematic bicycle
of the ego's geometry, constraints fixed where they are at this step (a
leader's moving on at its speed). One departure: the route's end is not a
stop. The expert stands with its bumper on the end; a controller tracking
that plan stops a metre or two short, below the leaderboard's 99 %
completion, so the plan runs on along the route past its end, as the rule
oracle's does (the leaderboard ends a route there, not at a standstill). The
BEV map, P(red light), P(stop sign) and P(junction) are the training
labels of the frame (``sensors.labels.frame_labels``).

Behind a controller it gives the ladder of the paper's claim: expert minus
oracle-X is the controller's cost, oracle-X minus network-X the network's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..core.planner_output import WAYPOINT_COUNT, WAYPOINT_DT_S, PlannerOutput, Pose2D, map_to_ego
from ..core.schema import setting
from ..core.vehicle import VehicleParams
from ..sensors.labels import frame_labels
from ..sensors.settings import LabelConfig
from ..world import geometry
from .base import Planner
from .expert import ExpertAgent, ExpertConfig, ExpertIntent

if TYPE_CHECKING:  # pragma: no cover
    from ..world.observation import Observation
    from ..world.route import PlannedRoute


@dataclass(frozen=True)
class RolloutConfig:
    """How the expert's plan is rolled out into waypoints."""

    dt_s: float = setting(0.1, lo=0.01, hi=WAYPOINT_DT_S)
    """integration step of the rollout [s] (the agent's period)"""


class ExpertPlanner(Planner):
    """Observation -> the expert's intended trajectory and the frame's labels, as a PlannerOutput."""

    def __init__(self, expert: ExpertConfig | None = None, vehicle: VehicleParams | None = None,
                 labels: LabelConfig | None = None, rollout: RolloutConfig | None = None):
        self.vehicle = vehicle or VehicleParams()
        self.expert = ExpertAgent(expert, self.vehicle)
        self.labels = labels or LabelConfig()
        self.rollout_cfg = rollout or RolloutConfig()
        self.last_intent: ExpertIntent | None = None
        self.limit = ""
        """what limits the expert's speed at the last plan ('' = cruise; 'leader', 'red_light', ...)"""
        self.limit_actor: tuple | None = None
        """(as ``OracleAdapter.limit_actor``; the expert's plan names no actor position)"""

    def reset(self, route: "PlannedRoute | None" = None, seed: int = 0) -> None:
        self.expert.reset(route, seed)
        self.last_intent = None

    def plan(self, obs: "Observation") -> PlannerOutput:
        intent = self.expert.intent(obs)
        self.last_intent = intent
        self.limit = "" if intent.why == "cruise" else intent.why.split(":")[0]
        lab = frame_labels(obs, self.labels)
        return PlannerOutput(waypoints_m=self.waypoints(obs, intent), bev=lab["bev_objects"],
                             p_red_light=float(lab["red_light"]), p_stop_sign=float(lab["stop_sign"]),
                             p_junction=float(lab["junction"]))

    # ------------------------------------------------------------ rollout
    def _path(self, obs: "Observation", intent: ExpertIntent) -> np.ndarray:
        path = intent.path if intent.off_route else obs.route_ahead
        path = np.asarray(path, dtype=np.float64).reshape(-1, 2)
        return path if len(path) >= 2 else np.vstack([path, path]) if len(path) else np.zeros((2, 2))

    def waypoints(self, obs: "Observation", intent: ExpertIntent) -> np.ndarray:
        """(WAYPOINT_COUNT, 2) the ego's centre of mass every WAYPOINT_DT_S from now, ego frame [m]."""
        veh, dt = self.vehicle, self.rollout_cfg.dt_s
        path = self._path(obs, intent)
        s_path = geometry.polyline_length(path)
        ego = obs.ego
        yaw, v = ego.yaw, max(0.0, ego.vx)
        rx, ry = ego.x - veh.lr_m * math.cos(yaw), ego.y - veh.lr_m * math.sin(yaw)  # rear axle
        per = int(round(WAYPOINT_DT_S / dt))
        travelled, out = 0.0, []
        steer = intent.steer_rad
        for k in range(WAYPOINT_COUNT * per):
            if k > 0:  # the expert's steering law at the rolled-out pose (step 0: its own command)
                steer = self._pursuit(path, s_path, rx, ry, yaw, v)
            v_des, _, stop_d = self.expert._binding(intent.constraints, travelled, k * dt, skip=("route_end",))
            accel = self.expert.accel_for(v_des, stop_d, v)
            v_next = max(0.0, v + accel * dt)
            step = 0.5 * (v + v_next) * dt
            steer = max(-veh.steer_max_rad, min(veh.steer_max_rad, steer))
            yaw_mid = yaw + 0.5 * step * math.tan(steer) / veh.wheelbase_m
            rx, ry = rx + step * math.cos(yaw_mid), ry + step * math.sin(yaw_mid)
            yaw += step * math.tan(steer) / veh.wheelbase_m
            v, travelled = v_next, travelled + step
            if (k + 1) % per == 0:
                out.append((rx + veh.lr_m * math.cos(yaw), ry + veh.lr_m * math.sin(yaw)))
        return map_to_ego(np.asarray(out, dtype=np.float64), Pose2D(ego.x, ego.y, ego.yaw))

    def _pursuit(self, path: np.ndarray, s_path: np.ndarray, rx: float, ry: float, yaw: float, v: float) -> float:
        """The expert's pure pursuit (``ExpertAgent._steer``) from the rear axle at (rx, ry, yaw) [rad]."""
        cfg, veh = self.expert.cfg, self.vehicle
        ld = max(cfg.lookahead_min_m, cfg.lookahead_gain_s * v)
        s_rear, _, _ = geometry.project(path, s_path, np.array([rx, ry]))
        s_t = min(float(s_rear) + ld, float(s_path[-1]))
        target = np.array([np.interp(s_t, s_path, path[:, 0]), np.interp(s_t, s_path, path[:, 1])])
        if s_t >= s_path[-1] - 1e-9 and s_rear + ld > s_path[-1]:  # past the path's end: straight on along it
            d_end = path[-1] - path[-2]
            norm = max(float(np.hypot(*d_end)), 1e-9)
            target = path[-1] + d_end / norm * (s_rear + ld - s_path[-1])
        dx, dy = target[0] - rx, target[1] - ry
        alpha = math.atan2(dy, dx) - yaw
        dist = max(math.hypot(dx, dy), 1.0)
        return math.atan2(2.0 * veh.wheelbase_m * math.sin(alpha), dist)
