"""The ego's true motion: eq. (1) with actuator limits and a first-order
actuator lag, integrated at the SUMO step (0.05 s) in sub-steps."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..core.command import Command
from ..core.vehicle import StateIndex as S
from ..core.vehicle import VehicleParams, step_numpy


@dataclass
class PlantState:
    x: np.ndarray
    """eq. (1) state [px, py, phi, vx, vy, omega] (centre of mass)"""
    accel: float = 0.0
    """applied acceleration after lag [m/s^2]"""
    steer: float = 0.0
    """applied front-wheel angle after lag [rad]"""


class EgoPlant:
    """Integrates the dynamic bicycle model. Commands are clipped to the
    actuator limits, lagged (first order) and rate-limited (steering); the
    speed never goes negative (the model is a forward-speed model)."""

    def __init__(self, params: VehicleParams | None = None, substeps: int = 5):
        self.params = params or VehicleParams()
        self.substeps = substeps
        self.state = PlantState(np.zeros(6))

    def reset(self, x: float, y: float, yaw: float, speed: float = 0.0) -> None:
        self.state = PlantState(np.array([x, y, yaw, speed, 0.0, 0.0], dtype=np.float64))

    def step(self, cmd: Command, dt: float) -> PlantState:
        p = self.params
        a_cmd, d_cmd = float(cmd.accel), float(cmd.steer)
        if not (math.isfinite(a_cmd) and math.isfinite(d_cmd)):
            a_cmd, d_cmd = p.accel_min_mps2, self.state.steer  # a broken command brakes
        a_cmd = min(max(a_cmd, p.accel_min_mps2), p.accel_max_mps2)
        d_cmd = min(max(d_cmd, -p.steer_max_rad), p.steer_max_rad)
        h = dt / self.substeps
        st = self.state
        for _ in range(self.substeps):
            st.accel += (a_cmd - st.accel) * min(1.0, h / p.accel_tau_s)
            d_next = st.steer + (d_cmd - st.steer) * min(1.0, h / p.steer_tau_s)
            rate = p.steer_rate_max_radps * h
            st.steer = min(max(d_next, st.steer - rate), st.steer + rate)
            a = st.accel
            vx = st.x[S.VX]
            if vx <= 0.0 and a < 0.0:
                a = 0.0  # brakes hold a standing car; no reversing
            x_next = step_numpy(st.x, np.array([a, st.steer]), h, p)
            if x_next[S.VX] <= 0.0:
                # standing still: clamp speed, kill lateral motion
                x_next[S.VX] = 0.0
                x_next[S.VY] = 0.0
                x_next[S.OMEGA] = 0.0
            x_next[S.VX] = min(x_next[S.VX], p.speed_max_mps)
            x_next[S.PHI] = (x_next[S.PHI] + math.pi) % (2 * math.pi) - math.pi
            st.x = x_next
        return st

    @property
    def speed(self) -> float:
        return float(math.hypot(self.state.x[S.VX], self.state.x[S.VY]))

    def box_centre(self) -> tuple[float, float]:
        x = self.state.x
        d = self.params.cog_to_centre_m
        return float(x[S.PX] + d * math.cos(x[S.PHI])), float(x[S.PY] + d * math.sin(x[S.PHI]))
