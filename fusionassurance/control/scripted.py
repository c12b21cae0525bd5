"""Scripted scenes and a closed loop on the plant of eq. (1), without SUMO:
for the controller tests and the solve-time benchmark.

A scene is a route polyline in the map frame, actors moving at constant
speed along their heading, and traffic signals as functions of time. An
"ideal planner" turns it into a PlannerOutput each agent step (waypoints
along the route at the target speed, the BEV map of the actors); an optional
``waypoint_hook`` rewrites the waypoints (the anomalous trajectory of the
paper's case 1). The plant integrates eq. (1) at 0.05 s with the first-order
actuator lags of ``VehicleParams``; the controller acts every 0.1 s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ..core.planner_output import Obstacle, PlannerOutput, Pose2D, encode_obstacles, map_to_ego, waypoints_along_path
from .base import CONTROL_DT_S, Controller, EgoMeasurement
from .geometry import box_corners, box_gap
from ..core.vehicle import StateIndex, VehicleParams, step_numpy

PLANT_DT_S = 0.05


@dataclass(frozen=True)
class ScriptedActor:
    """An actor moving at constant speed along its heading (map frame)."""

    x: float
    y: float
    yaw: float
    length: float = 4.6
    width: float = 1.9
    speed: float = 0.0
    cls: str = "vehicle"

    def at(self, t_s: float) -> Obstacle:
        return Obstacle(self.x + self.speed * t_s * math.cos(self.yaw), self.y + self.speed * t_s * math.sin(self.yaw),
                        self.yaw, self.length, self.width, self.speed, 1.0, self.cls)


@dataclass
class ScriptedScene:
    route_xy: np.ndarray
    """(N, 2) map-frame route, about 1 m apart"""
    start_speed_mps: float = 0.0
    target_speed_mps: float = 6.0
    actors: list[ScriptedActor] = field(default_factory=list)
    p_red_light: Callable[[float], float] = lambda t: 0.0
    p_stop_sign: Callable[[float], float] = lambda t: 0.0
    p_junction: Callable[[float], float] = lambda t: 0.0
    waypoint_hook: Callable[[np.ndarray, list[Obstacle]], np.ndarray] | None = None
    """(waypoints_ego, obstacles_ego) -> waypoints_ego"""
    name: str = "scene"

    @property
    def start_pose(self) -> Pose2D:
        d = self.route_xy[1] - self.route_xy[0]
        return Pose2D(float(self.route_xy[0, 0]), float(self.route_xy[0, 1]), math.atan2(d[1], d[0]))


# ------------------------------------------------------------------- scenes
def straight_route(length_m: float = 120.0, heading_rad: float = 0.0, origin=(0.0, 0.0)) -> np.ndarray:
    s = np.arange(0.0, length_m + 1e-9, 1.0)
    return np.stack([origin[0] + s * math.cos(heading_rad), origin[1] + s * math.sin(heading_rad)], axis=1)


def curve_route(radius_m: float = 20.0, angle_rad: float = math.pi / 2, lead_m: float = 10.0,
                tail_m: float = 40.0, left: bool = True) -> np.ndarray:
    """Straight lead-in, a circular arc of ``radius_m`` turning left (or
    right) by ``angle_rad``, straight tail; 1 m spacing, starting at (0, 0)
    heading +x."""
    pts = [np.array([s, 0.0]) for s in np.arange(0.0, lead_m, 1.0)]
    sign = 1.0 if left else -1.0
    centre = np.array([lead_m, sign * radius_m])
    n = max(2, int(radius_m * angle_rad))
    for th in np.linspace(0.0, angle_rad, n + 1):
        pts.append(centre + radius_m * np.array([math.sin(th), -sign * math.cos(th)]))
    end, head = pts[-1], sign * angle_rad
    for s in np.arange(1.0, tail_m + 1e-9, 1.0):
        pts.append(end + s * np.array([math.cos(head), math.sin(head)]))
    return np.array(pts)


def ideal_plan(scene: ScriptedScene, pose: Pose2D, t_s: float) -> PlannerOutput:
    """What a perfect planner would output at pose and time t."""
    route_ego = map_to_ego(scene.route_xy, pose)
    i = int(np.argmin(np.hypot(*route_ego.T)))
    ahead = route_ego[i:]
    ahead = ahead[1:] if len(ahead) > 1 and ahead[0, 0] < 0.0 else ahead
    wp = waypoints_along_path(ahead, scene.target_speed_mps)
    obstacles = [a.at(t_s).to_ego(pose) for a in scene.actors]
    if scene.waypoint_hook is not None:
        wp = scene.waypoint_hook(wp, obstacles)
    return PlannerOutput(waypoints_m=wp, bev=encode_obstacles(obstacles), p_red_light=scene.p_red_light(t_s),
                         p_stop_sign=scene.p_stop_sign(t_s), p_junction=scene.p_junction(t_s))


# --------------------------------------------------------------- closed loop
@dataclass
class ClosedLoopResult:
    t_s: np.ndarray
    states: np.ndarray
    """(T, 6) plant states at each control step"""
    commands: np.ndarray
    """(T, 2) commanded [accel, steer]"""
    min_gap_m: float
    """smallest box-to-box distance to any actor [m] (0 = collision)"""
    collided: bool
    max_cross_track_m: float
    """largest distance of the centre of mass from the route [m]"""
    solve_ms: list[float]

    @property
    def final_speed_mps(self) -> float:
        return float(self.states[-1, StateIndex.VX])

    @property
    def distance_m(self) -> float:
        return float(np.sum(np.hypot(*np.diff(self.states[:, :2], axis=0).T)))


def ego_box(x: np.ndarray, p: VehicleParams) -> np.ndarray:
    yaw = x[StateIndex.PHI]
    off = p.cog_to_centre_m
    return box_corners(x[StateIndex.PX] + off * math.cos(yaw), x[StateIndex.PY] + off * math.sin(yaw), yaw,
                       p.length_m, p.width_m)


def cross_track_m(route_xy: np.ndarray, xy: np.ndarray) -> float:
    a, b = route_xy[:-1], route_xy[1:]
    d = b - a
    t = np.clip(np.sum((xy - a) * d, axis=1) / np.maximum(np.sum(d * d, axis=1), 1e-12), 0.0, 1.0)
    return float(np.min(np.hypot(*(a + t[:, None] * d - xy).T)))


def run_closed_loop(controller: Controller, scene: ScriptedScene, duration_s: float,
                    vehicle: VehicleParams | None = None, actuator_lag: bool = True) -> ClosedLoopResult:
    """Drive ``controller`` on ``scene`` for ``duration_s``."""
    p = vehicle or controller.vehicle
    controller.reset()
    pose = scene.start_pose
    x = np.array([pose.x, pose.y, pose.yaw, scene.start_speed_mps, 0.0, 0.0])
    applied = np.zeros(2)
    ts, xs, us, solve = [], [], [], []
    min_gap, max_ct = math.inf, 0.0
    sub = int(round(CONTROL_DT_S / PLANT_DT_S))
    steps = int(round(duration_s / CONTROL_DT_S))
    for k in range(steps):
        t = k * CONTROL_DT_S
        ego = EgoMeasurement(x[StateIndex.PX], x[StateIndex.PY], x[StateIndex.PHI], x[StateIndex.VX],
                             x[StateIndex.VY], x[StateIndex.OMEGA])
        plan = ideal_plan(scene, ego.pose, t)
        cmd = controller.step(plan, ego, CONTROL_DT_S)
        if "solve_ms" in controller.debug_info():
            solve.append(controller.debug_info()["solve_ms"])
        ts.append(t), xs.append(x.copy()), us.append([cmd.accel, cmd.steer])
        target = np.array([cmd.accel, cmd.steer])
        for j in range(sub):
            if actuator_lag:
                applied += (target - applied) * np.array([PLANT_DT_S / max(p.accel_tau_s, PLANT_DT_S),
                                                          PLANT_DT_S / max(p.steer_tau_s, PLANT_DT_S)])
            else:
                applied = target.copy()
            u = applied.copy()
            u[0] = max(u[0], -x[StateIndex.VX] / PLANT_DT_S)  # no reversing: the model is forward-only
            x = step_numpy(x, u, PLANT_DT_S, p)
            x[StateIndex.VX] = max(0.0, x[StateIndex.VX])
            tt = t + (j + 1) * PLANT_DT_S
            box = ego_box(x, p)
            for a in scene.actors:
                o = a.at(tt)
                min_gap = min(min_gap, box_gap(box, box_corners(o.x, o.y, o.yaw, o.length, o.width)))
        max_ct = max(max_ct, cross_track_m(scene.route_xy, x[:2][None, :]))
    return ClosedLoopResult(np.array(ts), np.array(xs), np.array(us), min_gap, min_gap <= 0.0, max_ct, solve)
