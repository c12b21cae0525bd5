"""InterFuser's rule-based safety controller, the paper's baseline
(shared/reference/controllers.md).

It steers with a PID towards the mean of the first two waypoints and picks a
desired speed from "safe distances": an enlarged ego box is swept along the
waypoints (from the ego, 0.2 m steps) until it overlaps the objects of the
BEV map extrapolated to t in {0, 0.5, 0.75, 1, 1.5, 2} s. InterFuser renders
both into images and compares pixels; here the overlap is computed exactly
on the boxes (overlap area / swept-box area, same threshold). Time-based
counters of the original (20 Hz steps) are expressed in seconds.
"""

from __future__ import annotations

import math

import numpy as np

from ..core.planner_output import Obstacle, PlannerOutput
from .base import CONTROL_DT_S, Controller, Creeper, EgoMeasurement, WindowPid, aim_angle, normalised_to_command
from ..core.command import Command
from .settings import InterfuserConfig
from .geometry import box_corners, convex_overlap_area, quads_overlap
from ..core.vehicle import VehicleParams


def sweep_points(waypoints_m: np.ndarray, step_m: float) -> np.ndarray:
    """The ego origin, then the waypoints with points inserted every
    ``step_m`` between consecutive ones (InterFuser's downsample)."""
    out = [np.zeros(2)]
    last = np.zeros(2)
    for wp in np.asarray(waypoints_m, dtype=np.float64):
        d = float(np.linalg.norm(wp - last))
        if d > step_m:
            n = int(d / step_m)
            move = (wp - last) / (n + 1)
            out.extend(last + move * (j + 1) for j in range(n))
        out.append(wp)
        last = wp
    return np.array(out)


def sweep_boxes(points: np.ndarray, half_extent_m: tuple[float, float]) -> np.ndarray:
    """(N-2, 4, 2) corners of the swept ego box at each sweep position but
    the last two, each facing the mean of the next two positions."""
    hl, hw = half_extent_m
    loc = points[:-2]
    ori = 0.5 * (points[1:-1] + points[2:]) - loc
    yaw = np.arctan2(ori[:, 1], ori[:, 0])
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    lx, ly = np.array([hl, -hl, -hl, hl]), np.array([hw, hw, -hw, -hw])
    return np.stack([loc[:, :1] + c * lx - s * ly, loc[:, 1:] + s * lx + c * ly], axis=-1)


def max_safe_distance(points: np.ndarray, objects: list[Obstacle], half_extent_m: tuple[float, float],
                      ratio_threshold: float) -> float:
    """Distance from the ego to the farthest sweep position reached before
    the swept box overlaps the objects by ``ratio_threshold`` of its area.
    The near test (bounding circles) and the separating-axis test run on all
    positions x objects at once; overlap areas only for the pairs that touch,
    position by position up to the first that is blocked."""
    if not objects:
        return float(np.linalg.norm(points[-3])) if len(points) >= 3 else 0.0
    m = len(points) - 2
    if m <= 0:
        return 0.0
    hl, hw = half_extent_m
    box_area = 4.0 * hl * hw
    box_r = math.hypot(hl, hw)
    loc = points[:m]
    obj_xy = np.array([[o.x, o.y] for o in objects])
    obj_r = np.array([0.5 * math.hypot(o.length, o.width) for o in objects])
    obj_boxes = np.array([box_corners(o.x, o.y, o.yaw, o.length, o.width) for o in objects])
    near = np.hypot(obj_xy[None, :, 0] - loc[:, None, 0], obj_xy[None, :, 1] - loc[:, None, 1]) < obj_r + box_r
    ii, kk = np.nonzero(near)  # by position, then object
    stop = m
    if len(ii):
        ego_boxes = sweep_boxes(points, half_extent_m)
        touch = quads_overlap(ego_boxes[ii], obj_boxes[kk])
        ii, kk = ii[touch], kk[touch]
        for i in np.unique(ii):
            overlap = sum(convex_overlap_area(ego_boxes[i], obj_boxes[k]) for k in kk[ii == i])
            if overlap / box_area >= ratio_threshold:
                stop = int(i)
                break
    return float(np.linalg.norm(loc[:stop], axis=1).max()) if stop > 0 else 0.0


class InterfuserController(Controller):
    name = "interfuser"

    def __init__(self, cfg: InterfuserConfig | None = None, vehicle: VehicleParams | None = None):
        super().__init__(vehicle)
        self.cfg = cfg or InterfuserConfig()
        self.turn = WindowPid(self.cfg.lateral)
        self.speed_pid = WindowPid(self.cfg.longitudinal)
        self.creeper = Creeper(self.cfg.creep)
        self._reset_counters()

    def _reset_counters(self) -> None:
        self.red_light_s = 0.0
        self.red_block_left_s = 0.0
        self.in_stop_sign_effect = False
        self.stop_block_m = 0.0
        self.stop_retriggers_left = 0

    def reset(self) -> None:
        super().reset()
        self.turn.reset()
        self.speed_pid.reset()
        self.creeper.reset()
        self._reset_counters()

    def safe_distances(self, plan: PlannerOutput) -> dict[float, float]:
        """t [s] -> max safe distance [m] along the waypoints."""
        c = self.cfg
        half = (c.ego_half_extent_m[0] + c.collision_buffer_m[0], c.ego_half_extent_m[1] + c.collision_buffer_m[1])
        pts = sweep_points(plan.waypoints_m, c.sweep_step_m)
        objects = [o for o in plan.obstacles(c.obstacle_threshold) if o.x > 0.0]  # InterFuser crops to ahead
        return {t: max_safe_distance(pts, [o.predicted(t) for o in objects], half, c.overlap_ratio_threshold)
                for t in c.prediction_times_s}

    def step(self, plan: PlannerOutput, ego: EgoMeasurement, dt_s: float = CONTROL_DT_S) -> Command:
        c, v = self.cfg, ego.speed
        p_red, p_stop, p_on_road = plan.p_red_light, plan.p_stop_sign, plan.p_on_road
        # 1. stop-sign and red-light bookkeeping
        if v < c.stop_sign_stopped_mps and self.in_stop_sign_effect:
            self.in_stop_sign_effect = False
        if p_on_road < c.junction_reset_p_on_road:
            self.stop_retriggers_left = 0
        self.red_light_s = self.red_light_s + dt_s if p_red > 0.7 else 0.0
        if self.red_light_s > c.red_light_block_after_s:  # a red this long is taken for a false positive
            self.red_block_left_s, self.red_light_s = c.red_light_block_s, 0.0
        if self.red_block_left_s > 0.0:
            self.red_block_left_s -= dt_s
            p_red = 0.01
        if p_stop > c.stop_sign_threshold and self.stop_block_m < 0.1:
            self.in_stop_sign_effect = True
            self.stop_block_m, self.stop_retriggers_left = c.stop_sign_block_m, c.stop_sign_retriggers
        self.stop_block_m = max(0.0, self.stop_block_m - v * dt_s)
        if self.stop_block_m < 0.1 and self.stop_retriggers_left > 0:
            self.stop_block_m = c.stop_sign_block_m
            self.stop_retriggers_left -= 1
            self.in_stop_sign_effect = True
        # 2. steering: PID on the angle to the mean of waypoints 0 and 1
        angle = aim_angle(plan) if v >= 0.01 else 0.0
        steer = float(np.clip(self.turn.step(angle), -1.0, 1.0))
        # 3. safe distances of the swept ego box against the predicted objects
        d = self.safe_distances(plan)
        times = sorted(d)
        d_0 = d[times[0]]
        d_05 = min(d.get(t, np.inf) for t in times if t <= 0.75)
        d_1 = min([d_05] + [d.get(t, np.inf) for t in times if t >= 0.75])
        d_0, d_05, d_1 = (max(0.0, x - c.distance_margin_m) for x in (d_0, d_05, d_1))
        # 4. desired speed
        brake = False
        if d_0 < max(c.min_brake_distance_m, v):
            brake, v_des = True, 0.0
        else:
            v_des = max(0.0, min(4 * d_05 - v - max(0.0, v - 2.5), c.max_speed_mps,
                                 2 * d_1 - 0.5 * v - max(0.0, v - 2.5)))
            if p_red > c.red_light_threshold:
                brake, v_des = True, 0.0
        # 5. speed PID, brake when too fast
        delta = float(np.clip(v_des - v, 0.0, c.clip_delta_mps))
        throttle = float(np.clip(self.speed_pid.step(delta), 0.0, c.max_throttle))
        if v > v_des * c.brake_ratio:
            brake = True
        # 6. creeping, then the stop sign overrides everything
        if self.creeper.update(v, dt_s):
            throttle, brake = c.creep.throttle, False
        if self.in_stop_sign_effect:
            throttle, brake = 0.0, True
        self._debug = {"v_des_mps": v_des, "d0_m": d_0, "d05_m": d_05, "d1_m": d_1, "throttle": throttle,
                       "brake": float(brake), "steer_norm": steer, "in_stop_sign": float(self.in_stop_sign_effect)}
        return normalised_to_command(throttle if not brake else 0.0, brake, steer, c.command, self.vehicle)
