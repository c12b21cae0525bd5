"""The dynamic bicycle model of the paper's eq. (1), one definition for numpy
(the plant) and casadi (the MPC).

State x = [px, py, phi, vx, vy, omega] (map frame position of the centre of
mass [m], yaw [rad] counter-clockwise from +x, body-frame velocities [m/s],
yaw rate [rad/s]); input u = [a, delta] (longitudinal acceleration [m/s^2],
front-wheel steering angle [rad]).

The discrete update is the numerically stable form of Ge et al. (IV 2021):
it stays finite as vx -> 0, which a continuous-time bicycle model does not.
Cornering stiffnesses use the NEGATIVE sign convention
(shared/reference/controllers.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from enum import IntEnum
from typing import Any, Callable

import numpy as np


class StateIndex(IntEnum):
    """Named indices into the state vector x."""

    PX = 0
    PY = 1
    PHI = 2
    VX = 3
    VY = 4
    OMEGA = 5


class InputIndex(IntEnum):
    """Named indices into the input vector u."""

    ACCEL = 0
    STEER = 1


@dataclass(frozen=True)
class VehicleParams:
    """Vehicle parameters. Defaults: the same lab's CARLA fit (UDMC) of a
    Lincoln MKZ, the ego CARLA's leaderboard agents drive."""

    mass_kg: float = 1700.0
    """m: vehicle mass [kg]"""
    yaw_inertia_kgm2: float = 2700.0
    """I_z: polar moment of inertia [kg m^2]"""
    lf_m: float = 1.287
    """l_f: centre of mass to front axle [m]"""
    lr_m: float = 1.603
    """l_r: centre of mass to rear axle [m]"""
    kf_npr: float = -102130.0
    """k_f: front cornering stiffness [N/rad], negative convention"""
    kr_npr: float = -90000.0
    """k_r: rear cornering stiffness [N/rad], negative convention"""
    length_m: float = 4.9
    """overall length of the body [m]"""
    width_m: float = 2.0
    """overall width of the body [m]"""
    height_m: float = 1.5
    """overall height [m]"""
    front_overhang_m: float = 0.96
    """front bumper ahead of the front axle [m]"""
    accel_min_mps2: float = -6.0
    """strongest braking [m/s^2]"""
    accel_max_mps2: float = 3.0
    """strongest acceleration [m/s^2]"""
    steer_max_rad: float = 0.6
    """largest front-wheel angle [rad]"""
    steer_rate_max_radps: float = 1.2
    """fastest steering-angle change [rad/s]"""
    accel_tau_s: float = 0.20
    """first-order lag of the longitudinal actuator [s]"""
    steer_tau_s: float = 0.10
    """first-order lag of the steering actuator [s]"""
    speed_max_mps: float = 30.0
    """top speed [m/s]"""

    @property
    def wheelbase_m(self) -> float:
        return self.lf_m + self.lr_m

    @property
    def cog_to_front_m(self) -> float:
        """Distance from the centre of mass to the front bumper [m]."""
        return self.lf_m + self.front_overhang_m

    @property
    def cog_to_centre_m(self) -> float:
        """Signed distance from the centre of mass forward to the box centre [m]."""
        return self.cog_to_front_m - self.length_m / 2.0

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> "VehicleParams":
        known = {f.name for f in fields(cls)}
        unknown = set(data) - known
        if unknown:
            raise KeyError(f"unknown vehicle parameter(s): {sorted(unknown)}")
        return cls(**{k: float(v) for k, v in data.items()})


def _update(x: Any, u: Any, dt: float, p: VehicleParams, cos: Callable, sin: Callable) -> tuple:
    """eq. (1): one discrete step, written once for any array library."""
    px, py, phi, vx, vy, w = x[0], x[1], x[2], x[3], x[4], x[5]
    a, d = u[0], u[1]
    m, iz, lf, lr, kf, kr = p.mass_kg, p.yaw_inertia_kgm2, p.lf_m, p.lr_m, p.kf_npr, p.kr_npr
    big_l = lf * kf - lr * kr
    return (
        px + (vx * cos(phi) - vy * sin(phi)) * dt,
        py + (vy * cos(phi) + vx * sin(phi)) * dt,
        phi + w * dt,
        vx + a * dt,
        (m * vx * vy + big_l * w * dt - kf * d * vx * dt - m * vx**2 * w * dt) / (m * vx - (kf + kr) * dt),
        (iz * vx * w + big_l * vy * dt - lf * kf * d * vx * dt) / (iz * vx - (lf**2 * kf + lr**2 * kr) * dt),
    )


def step_numpy(x: np.ndarray, u: np.ndarray, dt: float, p: VehicleParams) -> np.ndarray:
    """eq. (1) on numpy arrays (float64)."""
    return np.array(_update(x, u, dt, p, math.cos, math.sin), dtype=np.float64)


def step_casadi(x: Any, u: Any, dt: float, p: VehicleParams) -> Any:
    """eq. (1) on casadi symbols (SX/MX), for the MPC's dynamics constraint."""
    import casadi as ca  # lazy: loads casadi

    return ca.vertcat(*_update(x, u, dt, p, ca.cos, ca.sin))
