"""TransFuser-style PID baseline: lateral PID on the aim point, longitudinal
PID on the speed the waypoint spacing implies, rule-based brake (obstacle in
a corridor ahead, red light, stop sign) and creeping after a long stop."""

from __future__ import annotations

import numpy as np

from ..core.planner_output import PlannerOutput
from .base import CONTROL_DT_S, Controller, Creeper, EgoMeasurement, WindowPid, aim_angle, normalised_to_command
from ..core.command import Command
from .settings import PidConfig
from .geometry import box_corners, boxes_overlap
from ..core.vehicle import VehicleParams


class PidController(Controller):
    name = "pid"

    def __init__(self, cfg: PidConfig | None = None, vehicle: VehicleParams | None = None):
        super().__init__(vehicle)
        self.cfg = cfg or PidConfig()
        self.turn = WindowPid(self.cfg.lateral)
        self.speed_pid = WindowPid(self.cfg.longitudinal)
        self.creeper = Creeper(self.cfg.creep)
        self.stop_armed = True
        self.in_stop = False

    def reset(self) -> None:
        super().reset()
        self.turn.reset()
        self.speed_pid.reset()
        self.creeper.reset()
        self.stop_armed, self.in_stop = True, False

    def obstacle_in_corridor(self, plan: PlannerOutput, speed_mps: float) -> bool:
        """Any decoded obstacle overlapping a box from the front bumper
        forward by max(min_length, v * headway), ego frame."""
        c = self.cfg
        front = self.vehicle.cog_to_front_m
        length = c.corridor_min_length_m + speed_mps * c.corridor_headway_s
        corridor = box_corners(front + 0.5 * length, 0.0, 0.0, length, 2 * c.corridor_half_width_m)
        return any(boxes_overlap(corridor, box_corners(o.x, o.y, o.yaw, o.length, o.width))
                   for o in plan.obstacles(c.obstacle_threshold))

    def step(self, plan: PlannerOutput, ego: EgoMeasurement, dt_s: float = CONTROL_DT_S) -> Command:
        c, v = self.cfg, ego.speed
        wp = plan.waypoints_m
        # 1. lateral: PID on the angle to the aim point
        steer = float(np.clip(self.turn.step(aim_angle(plan) if v > 0.01 else 0.0), -1.0, 1.0))
        # 2. desired speed from the waypoint spacing
        i, j = c.speed_from_waypoints
        v_des = min(float(np.linalg.norm(wp[j] - wp[i])) / plan.waypoint_dt_s, c.max_speed_mps)
        # 3. rules: obstacle corridor, red light, stop sign
        obstacle = self.obstacle_in_corridor(plan, v)
        red = plan.p_red_light > c.red_light_threshold
        if plan.p_stop_sign > c.stop_sign_threshold and self.stop_armed:
            self.in_stop, self.stop_armed = True, False
        if plan.p_stop_sign <= c.stop_sign_threshold:
            self.stop_armed = True
        if self.in_stop and v < c.stop_sign_stopped_mps:
            self.in_stop = False
        if obstacle or red or self.in_stop:
            v_des = 0.0
        # 4. longitudinal PID; brake when too slow a target or too fast
        brake = v_des < c.brake_speed_mps or v > c.brake_ratio * v_des
        delta = float(np.clip(v_des - v, 0.0, c.clip_delta_mps))
        throttle = float(np.clip(self.speed_pid.step(delta), 0.0, c.max_throttle))
        if brake:
            throttle = 0.0
        # 5. creeping after a long stop (not through a red light or a known obstacle)
        if self.creeper.update(v, dt_s) and not (red or obstacle):
            throttle, brake = c.creep.throttle, False
        self._debug = {"v_des_mps": v_des, "obstacle": float(obstacle), "red": float(red),
                       "throttle": throttle, "brake": float(brake), "steer_norm": steer}
        return normalised_to_command(throttle, brake, steer, c.command, self.vehicle)
