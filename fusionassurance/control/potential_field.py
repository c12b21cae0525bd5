"""Repulsive potential fields of the MPC cost: the elliptic obstacle field of
eq. (2)-(3) and the ACC term of eq. (4), written once for numpy and casadi
(like ``vehicle_model``), plus the gains of eq. (7).

Each obstacle is an ellipse aligned with its heading, half-axes a (along)
and b (across) linear in its length and width, so a field evaluated at the
ego's centre is larger ahead of / behind an obstacle than beside it; it moves
at constant speed along its heading over the horizon.
"""

from __future__ import annotations

import math
from enum import IntEnum
from typing import Any, Callable, Sequence

import numpy as np

from ..core.planner_output import Obstacle
from .settings import PotentialFieldConfig

ACC_EPS_M = 0.001
"""the 0.001 of eq. (4) [m]"""


class ObstacleParam(IntEnum):
    """Layout of one obstacle's parameter row (map frame, SI units)."""

    X = 0
    Y = 1
    YAW = 2
    SPEED = 3
    A = 4
    """half-axis along the heading [m]"""
    B = 5
    """half-axis across the heading [m]"""
    GAIN = 6
    """K_o of this obstacle (0 = empty slot)"""


OBSTACLE_PARAMS = len(ObstacleParam)


def class_gain(cls: str, cfg: PotentialFieldConfig) -> float:
    """Class multiplier of K_o: larger for the more vulnerable classes."""
    return {"pedestrian": cfg.class_gain_pedestrian, "bicycle": cfg.class_gain_bicycle}.get(
        cls, cfg.class_gain_vehicle)


def obstacle_gain(cls: str, p_on_road: float, cfg: PotentialFieldConfig, modulate: bool = True) -> float:
    """K_o = K / (P_on_road + 0.5) (eq. (7)), times the class multiplier."""
    k = cfg.gain_k / (p_on_road + 0.5) if modulate else cfg.gain_k  # eq. (7)
    return k * class_gain(cls, cfg)


def ellipse_axes(length_m: float, width_m: float, cfg: PotentialFieldConfig) -> tuple[float, float]:
    """(a, b) [m], linear in the obstacle's length and width."""
    return (cfg.axis_a_per_length * length_m + cfg.axis_a_margin_m,
            cfg.axis_b_per_width * width_m + cfg.axis_b_margin_m)


def obstacle_row(ob_map: Obstacle, p_on_road: float, cfg: PotentialFieldConfig, modulate: bool = True) -> np.ndarray:
    """One map-frame obstacle -> its parameter row (``ObstacleParam``)."""
    row = np.zeros(OBSTACLE_PARAMS)
    a, b = ellipse_axes(ob_map.length, ob_map.width, cfg)
    row[ObstacleParam.X], row[ObstacleParam.Y] = ob_map.x, ob_map.y
    row[ObstacleParam.YAW] = ob_map.yaw
    row[ObstacleParam.SPEED] = ob_map.speed if cfg.predict_motion else 0.0  # eq. (2): where it is now
    row[ObstacleParam.A], row[ObstacleParam.B] = a, b
    row[ObstacleParam.GAIN] = obstacle_gain(ob_map.cls, p_on_road, cfg, modulate)
    return row


# ------------------------------------------------------------ the equations
def _ellipse_distance(px: Any, py: Any, row: Any, t_s: Any, cos: Callable, sin: Callable) -> Any:
    """Denominator of eq. (2) with the rotation of eq. (3), the obstacle
    moved to time t at constant speed."""
    yaw = row[ObstacleParam.YAW]
    ox = row[ObstacleParam.X] + row[ObstacleParam.SPEED] * t_s * cos(yaw)
    oy = row[ObstacleParam.Y] + row[ObstacleParam.SPEED] * t_s * sin(yaw)
    dx = (px - ox) * cos(yaw) + (py - oy) * sin(yaw)  # eq. (3): ego position in the ellipse frame
    dy = -(px - ox) * sin(yaw) + (py - oy) * cos(yaw)
    return dx**2 / row[ObstacleParam.A] ** 2 + dy**2 / row[ObstacleParam.B] ** 2


def obstacle_potential(px: Any, py: Any, row: Any, t_s: Any, eps: float,
                       cos: Callable = np.cos, sin: Callable = np.sin) -> Any:
    """One obstacle's term of F_O (eq. (2)); ``eps`` keeps it finite at the centre."""
    return row[ObstacleParam.GAIN] / (_ellipse_distance(px, py, row, t_s, cos, sin) + eps)  # eq. (2)


THROTTLE_SMOOTHING_MPS2 = 0.1
"""width of the smooth max(a, 0) that turns the signed acceleration into
eq. (4)'s throttle [m/s^2]"""


def throttle_part(accel: Any, sqrt: Callable = np.sqrt) -> Any:
    """Smooth max(a, 0): the throttle share of a signed acceleration.

    Eq. (4) multiplies the *throttle* by the speed; with a signed
    acceleration the product would reward braking at high speed (the solver
    then plans to drive fast and brake at once), so only the throttle part
    is penalised, as the paper describes ("penalizes acceleration and high
    speed")."""
    return 0.5 * (accel + sqrt(accel**2 + THROTTLE_SMOOTHING_MPS2**2))


def acc_potential(accel: Any, speed: Any, d_safety_m: Any, k_c: Any, sqrt: Callable = np.sqrt) -> Any:
    """F_C = K_c u_throttle v / (D_safety + 0.001) (eq. (4))."""
    return k_c * throttle_part(accel, sqrt) * speed / (d_safety_m + ACC_EPS_M)  # eq. (4)


# ------------------------------------------------------------- numpy helpers
def field_value(points_xy: np.ndarray, rows: np.ndarray, t_s: float, eps: float) -> np.ndarray:
    """F_O at each of (M, 2) points [cost] for obstacle rows (K, 7) at time t."""
    pts = np.asarray(points_xy, dtype=np.float64).reshape(-1, 2)
    total = np.zeros(len(pts))
    for row in np.atleast_2d(rows):
        total += obstacle_potential(pts[:, 0], pts[:, 1], row, t_s, eps)
    return total


def field_gradient(points_xy: np.ndarray, rows: np.ndarray, t_s: float, eps: float) -> np.ndarray:
    """(M, 2) gradient dF_O/d(px, py) (analytic)."""
    pts = np.asarray(points_xy, dtype=np.float64).reshape(-1, 2)
    grad = np.zeros_like(pts)
    for row in np.atleast_2d(rows):
        yaw = row[ObstacleParam.YAW]
        c, s = math.cos(yaw), math.sin(yaw)
        ox = row[ObstacleParam.X] + row[ObstacleParam.SPEED] * t_s * c
        oy = row[ObstacleParam.Y] + row[ObstacleParam.SPEED] * t_s * s
        ex, ey = pts[:, 0] - ox, pts[:, 1] - oy
        dx, dy = ex * c + ey * s, -ex * s + ey * c
        a2, b2 = row[ObstacleParam.A] ** 2, row[ObstacleParam.B] ** 2
        q = dx**2 / a2 + dy**2 / b2
        scale = -row[ObstacleParam.GAIN] / (q + eps) ** 2
        grad[:, 0] += scale * (2 * dx / a2 * c - 2 * dy / b2 * s)
        grad[:, 1] += scale * (2 * dx / a2 * s + 2 * dy / b2 * c)
    return grad


def obstacle_rows(obstacles_map: Sequence[Obstacle], ego_xy: np.ndarray, p_on_road: float,
                  cfg: PotentialFieldConfig, modulate: bool = True) -> np.ndarray:
    """The ``cfg.max_obstacles`` nearest obstacles within range as rows
    (K, 7), padded with empty slots (gain 0, far away, unit axes)."""
    near = sorted((o for o in obstacles_map if math.hypot(o.x - ego_xy[0], o.y - ego_xy[1]) <= cfg.range_m),
                  key=lambda o: math.hypot(o.x - ego_xy[0], o.y - ego_xy[1]))[:cfg.max_obstacles]
    rows = np.zeros((cfg.max_obstacles, OBSTACLE_PARAMS))
    rows[:, ObstacleParam.X] = ego_xy[0] + 1e4
    rows[:, ObstacleParam.Y] = ego_xy[1] + 1e4
    rows[:, ObstacleParam.A] = rows[:, ObstacleParam.B] = 1.0
    for i, ob in enumerate(near):
        rows[i] = obstacle_row(ob, p_on_road, cfg, modulate)
    return rows
