"""What every controller shares: the measured ego state it receives, the
interface, InterFuser's windowed PID, creeping, and the mapping from
normalised throttle/brake/steer to a ``Command``."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections import deque
from dataclasses import dataclass

import numpy as np

from ..core.planner_output import PlannerOutput, Pose2D, path_points
from ..core.command import Command
from .settings import CreepConfig, NormalisedCommandMap, PidGains
from ..core.vehicle import VehicleParams

CONTROL_DT_S = 0.1
"""agents (and so controllers) act every 0.1 s of simulation time"""


@dataclass(frozen=True)
class EgoMeasurement:
    """What the controller measures of the ego: GPS-like pose of the centre
    of mass, compass yaw, speedometer, and (IMU) yaw rate / lateral speed."""

    x: float
    """map frame [m]"""
    y: float
    """map frame [m]"""
    yaw: float
    """[rad], counter-clockwise from +x"""
    speed: float
    """longitudinal speed [m/s]"""
    vy: float = 0.0
    """lateral body-frame speed [m/s]"""
    omega: float = 0.0
    """yaw rate [rad/s]"""

    @property
    def pose(self) -> Pose2D:
        return Pose2D(self.x, self.y, self.yaw)


class Controller(ABC):
    """(PlannerOutput, EgoMeasurement) -> Command, once per agent step."""

    name: str = "controller"

    def __init__(self, vehicle: VehicleParams | None = None):
        self.vehicle = vehicle or VehicleParams()
        self._debug: dict = {}

    def reset(self) -> None:
        """Forget all internal state (new route)."""
        self._debug = {}

    @abstractmethod
    def step(self, plan: PlannerOutput, ego: EgoMeasurement, dt_s: float = CONTROL_DT_S) -> Command:
        """One control step."""

    def debug_info(self) -> dict:
        """Diagnostics of the last step (floats / strings only)."""
        return dict(self._debug)


class WindowPid:
    """PID whose integral is the mean of the last ``window`` errors and whose
    derivative is the last difference (InterFuser/TransFuser form)."""

    def __init__(self, gains: PidGains):
        self.gains = gains
        self._window: deque[float] = deque([0.0] * gains.window, maxlen=gains.window)

    def reset(self) -> None:
        self._window = deque([0.0] * self.gains.window, maxlen=self.gains.window)

    def step(self, error: float) -> float:
        self._window.append(float(error))
        integral = float(np.mean(self._window))
        derivative = self._window[-1] - self._window[-2]
        return self.gains.kp * error + self.gains.ki * integral + self.gains.kd * derivative


class Creeper:
    """After ``stopped_time_s`` at standstill, ``duration_s`` of creep throttle."""

    def __init__(self, cfg: CreepConfig):
        self.cfg = cfg
        self.stopped_s = 0.0
        self.creep_left_s = 0.0

    def reset(self) -> None:
        self.stopped_s = self.creep_left_s = 0.0

    def update(self, speed_mps: float, dt_s: float) -> bool:
        """Advance the timers; True while creeping."""
        if not self.cfg.enabled:
            return False
        if speed_mps < self.cfg.stopped_speed_mps:
            self.stopped_s += dt_s
        else:
            self.stopped_s = max(0.0, self.stopped_s - self.cfg.timer_decay * dt_s)
        if self.stopped_s > self.cfg.stopped_time_s:
            self.creep_left_s, self.stopped_s = self.cfg.duration_s, 0.0
        if self.creep_left_s > 1e-9:
            self.creep_left_s -= dt_s
            return True
        return False


def normalised_to_command(throttle: float, brake: bool | float, steer: float, cmap: NormalisedCommandMap,
                          vehicle: VehicleParams) -> Command:
    """Throttle in [0, 1], brake in [0, 1] (or bool), steer in [-1, 1]
    (positive = left) -> Command(accel [m/s^2], steer [rad]):
    brake -> brake * brake_accel; else throttle -> throttle * throttle_accel;
    neither -> coast_accel; steer -> steer * steer_max."""
    b = float(brake)
    if b > 0.0:
        accel = b * cmap.brake_accel_mps2
    elif throttle > 0.0:
        accel = float(np.clip(throttle, 0.0, 1.0)) * cmap.throttle_accel_mps2
    else:
        accel = cmap.coast_accel_mps2
    accel = float(np.clip(accel, vehicle.accel_min_mps2, vehicle.accel_max_mps2))
    return Command(accel=accel, steer=float(np.clip(steer, -1.0, 1.0)) * vehicle.steer_max_rad)


def aim_angle_normalised(waypoints_m: np.ndarray) -> float:
    """Angle to the aim point (mean of waypoints 0 and 1) over 90 degrees,
    positive to the left (ego frame)."""
    aim = 0.5 * (waypoints_m[0] + waypoints_m[1])
    return float(np.arctan2(aim[1], aim[0]) / (np.pi / 2))


def aim_angle(plan: PlannerOutput, min_reach_m: float = 2.0) -> float:
    """``aim_angle_normalised`` of the plan's waypoints; with a path head's
    ``path_m``, of the point on that path as far along it as the waypoints'
    aim point is from the ego (at least ``min_reach_m``): the path gives the
    direction, the waypoints how far ahead to look (as before)."""
    wp = plan.waypoints_m
    if plan.path_m is None or not np.isfinite(plan.path_m).all() or len(plan.path_m) == 0:
        return aim_angle_normalised(wp)
    reach = max(min_reach_m, float(np.hypot(*(0.5 * (wp[0] + wp[1])))))
    aim = path_points(plan.path_m, count=1, spacing_m=reach)[0][0]  # the point `reach` along the path
    return float(np.arctan2(aim[1], aim[0]) / (np.pi / 2))
