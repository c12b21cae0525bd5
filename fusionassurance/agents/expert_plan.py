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

import bisect
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..core.planner_output import (PATH_COUNT, PATH_SPACING_M, WAYPOINT_COUNT, WAYPOINT_DT_S, PlannerOutput, Pose2D,
                                   map_to_ego, path_points)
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
        path = _PathCursor(self._path(obs, intent))
        ego = obs.ego
        yaw, v = ego.yaw, max(0.0, ego.vx)
        rx, ry = ego.x - veh.lr_m * math.cos(yaw), ego.y - veh.lr_m * math.sin(yaw)  # rear axle
        per = int(round(WAYPOINT_DT_S / dt))
        travelled, out = 0.0, []
        steer, key = intent.steer_rad, None
        cons = [c for c in intent.constraints if c.name != "route_end"]
        for k in range(WAYPOINT_COUNT * per):
            if k > 0 and (rx, ry, yaw, v) != key:  # the expert's steering law at the rolled-out pose (step 0:
                # its own command; a pose and speed that have not changed keep their steering)
                key = (rx, ry, yaw, v)
                steer = self._pursuit(path, rx, ry, yaw, v)
            v_des, _, stop_d = self.expert._binding(cons, travelled, k * dt)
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

    def _pursuit(self, path: "_PathCursor", rx: float, ry: float, yaw: float, v: float) -> float:
        """The expert's pure pursuit (``ExpertAgent._steer``) from the rear axle at (rx, ry, yaw) [rad]."""
        return pursuit(self.expert.cfg, self.vehicle, path, rx, ry, yaw, v)


def pursuit(cfg: ExpertConfig, veh: VehicleParams, path: "_PathCursor", rx: float, ry: float, yaw: float,
            v: float) -> float:
    """The expert's pure pursuit (``ExpertAgent._steer``) on ``path`` from the rear axle at (rx, ry, yaw), at speed
    v: the front-wheel angle [rad]."""
    ld = max(cfg.lookahead_min_m, cfg.lookahead_gain_s * v)
    s_rear = path.project(rx, ry)
    s_end = path.s[-1]
    s_t = min(s_rear + ld, s_end)
    if s_t >= s_end - 1e-9 and s_rear + ld > s_end:  # past the path's end: straight on along it
        (ax, ay), (bx, by) = path.pts[-2], path.pts[-1]
        norm = max(math.hypot(bx - ax, by - ay), 1e-9)
        over = s_rear + ld - s_end
        tx, ty = bx + (bx - ax) / norm * over, by + (by - ay) / norm * over
    else:
        tx, ty = path.at(s_t)
    dx, dy = tx - rx, ty - ry
    alpha = math.atan2(dy, dx) - yaw
    dist = max(math.hypot(dx, dy), 1.0)
    return math.atan2(2.0 * veh.wheelbase_m * math.sin(alpha), dist)


PATH_LABEL_SPEED_MPS = 5.0
"""the speed whose pure-pursuit lookahead the path label is rolled out with [m/s] (a fixed one: the label's
shape does not depend on how fast the ego goes, which a network without the speed input cannot see)"""
PATH_LABEL_STEP_M = 0.25
"""arc-length step of the path label's rollout [m]"""


def plan_path(obs: "Observation", intent: ExpertIntent, cfg: ExpertConfig | None = None,
              vehicle: VehicleParams | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The path label of a frame (TransFuser++'s checkpoints, ``planner_output.path_points``): where the expert's
    steering law takes the ego's centre of mass from where it stands, along the path it steers by (the route, or
    the shifted path of a pass), rolled out on the kinematic bicycle at ``PATH_LABEL_SPEED_MPS``'s lookahead
    whatever the speed, so that from a pose off the lane (on-policy data, DAgger) it leads back to it. Ego frame:
    (points (PATH_COUNT, 2), valid (PATH_COUNT,))."""
    cfg, veh = cfg or ExpertConfig(), vehicle or VehicleParams()
    raw = intent.path if intent.off_route else obs.route_ahead
    raw = np.asarray(raw, dtype=np.float64).reshape(-1, 2)
    ego = obs.ego
    if len(raw) < 2:
        return path_points(np.zeros((0, 2)))
    path = _PathCursor(raw)
    yaw = ego.yaw
    rx, ry = ego.x - veh.lr_m * math.cos(yaw), ego.y - veh.lr_m * math.sin(yaw)
    step, out = PATH_LABEL_STEP_M, []
    for _ in range(int(round((PATH_COUNT * PATH_SPACING_M + 2.0) / step))):
        steer = max(-veh.steer_max_rad, min(veh.steer_max_rad,
                                            pursuit(cfg, veh, path, rx, ry, yaw, PATH_LABEL_SPEED_MPS)))
        yaw_mid = yaw + 0.5 * step * math.tan(steer) / veh.wheelbase_m
        rx, ry = rx + step * math.cos(yaw_mid), ry + step * math.sin(yaw_mid)
        yaw += step * math.tan(steer) / veh.wheelbase_m
        out.append((rx + veh.lr_m * math.cos(yaw), ry + veh.lr_m * math.sin(yaw)))
    return path_points(map_to_ego(np.asarray(out), Pose2D(ego.x, ego.y, ego.yaw)))


class _PathCursor:
    """A polyline the rollout runs along, in plain floats: the rear axle's projection searched near the
    last one (the rolled-out pose moves on continuously; ``geometry.project`` over the whole path cost most of
    the rollout), and interpolation by arc length as ``np.interp`` does it."""

    WINDOW_M = 4.0
    """search segments starting up to this far ahead of the last projection's segment, and one behind [m]"""

    def __init__(self, path: np.ndarray):
        self.pts = [(float(x), float(y)) for x, y in path]
        self.s = [float(v) for v in geometry.polyline_length(path)]
        self.seg: int | None = None

    def project(self, px: float, py: float) -> float:
        """Arc length of (px, py) on the path, as ``geometry.project`` (whole path the first time, then the
        window around the last segment)."""
        pts, s, n_seg = self.pts, self.s, len(self.pts) - 1
        if self.seg is None:
            s_p, _, self.seg = geometry.project(np.asarray(self.pts), np.asarray(self.s), np.array([px, py]))
            return float(s_p)
        lo = max(0, self.seg - 1)
        reach = s[self.seg] + self.WINDOW_M
        best, best_k, best_t = math.inf, lo, 0.0
        k = lo
        while k < n_seg and (k <= self.seg + 1 or s[k] <= reach):
            (ax, ay), (bx, by) = pts[k], pts[k + 1]
            abx, aby = bx - ax, by - ay
            l2 = max(abx * abx + aby * aby, 1e-12)
            t = min(1.0, max(0.0, ((px - ax) * abx + (py - ay) * aby) / l2))
            qx, qy = ax + abx * t, ay + aby * t
            d2 = (px - qx) ** 2 + (py - qy) ** 2
            if d2 < best:
                best, best_k, best_t = d2, k, t
            k += 1
        self.seg = best_k
        return s[best_k] + best_t * (s[best_k + 1] - s[best_k])

    def at(self, s_t: float) -> tuple[float, float]:
        """The point at arc length s_t (clamped to the path's ends), as ``np.interp`` gives it."""
        pts, s = self.pts, self.s
        if s_t <= s[0]:
            return pts[0]
        if s_t >= s[-1]:
            return pts[-1]
        j = bisect.bisect_right(s, s_t) - 1
        (ax, ay), (bx, by) = pts[j], pts[j + 1]
        ds = s[j + 1] - s[j]
        if ds <= 0.0:
            return bx, by
        f = (s_t - s[j]) / ds
        return ax + (bx - ax) * f, ay + (by - ay) * f
