"""The MPC's reference trajectory x_ref,k of eq. (5): a spline through the
planner's waypoints, sampled along the horizon at a speed profile.

Pure numpy. Positions in whatever frame the waypoints are given (the MPC
passes map-frame waypoints, section III-C)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core.vehicle import StateIndex


class PathSpline:
    """Natural cubic spline x(s), y(s) over chord length s [m]."""

    def __init__(self, points_xy: np.ndarray, min_spacing_m: float = 0.05):
        pts = np.asarray(points_xy, dtype=np.float64).reshape(-1, 2)
        keep = [pts[0]]
        for p in pts[1:]:
            if np.hypot(*(p - keep[-1])) > min_spacing_m:
                keep.append(p)
        self.points = np.array(keep)
        self.s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(self.points, axis=0).T))])
        self.length_m = float(self.s[-1])
        self._m = [self._second_derivatives(self.points[:, d]) for d in (0, 1)]

    def _second_derivatives(self, y: np.ndarray) -> np.ndarray:
        n = len(y)
        if n < 3:
            return np.zeros(n)
        h = np.diff(self.s)
        a = np.zeros((n, n))
        rhs = np.zeros(n)
        a[0, 0] = a[-1, -1] = 1.0  # natural end conditions
        for i in range(1, n - 1):
            a[i, i - 1], a[i, i], a[i, i + 1] = h[i - 1], 2.0 * (h[i - 1] + h[i]), h[i]
            rhs[i] = 6.0 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1])
        return np.linalg.solve(a, rhs)

    def _eval(self, s: np.ndarray, d: int, deriv: int) -> np.ndarray:
        y, m = self.points[:, d], self._m[d]
        if len(y) == 1:
            return np.full_like(s, y[0] if deriv == 0 else 0.0)
        i = np.clip(np.searchsorted(self.s, s, side="right") - 1, 0, len(y) - 2)
        h = self.s[i + 1] - self.s[i]
        t0, t1 = s - self.s[i], self.s[i + 1] - s
        if deriv == 0:
            return (m[i] * t1**3 + m[i + 1] * t0**3) / (6 * h) + (y[i] / h - m[i] * h / 6) * t1 \
                + (y[i + 1] / h - m[i + 1] * h / 6) * t0
        return (-m[i] * t1**2 + m[i + 1] * t0**2) / (2 * h) - (y[i] / h - m[i] * h / 6) \
            + (y[i + 1] / h - m[i + 1] * h / 6)

    def position(self, s: np.ndarray) -> np.ndarray:
        """(M, 2) points at arc lengths s, clamped to [0, length]."""
        s = np.clip(np.atleast_1d(np.asarray(s, dtype=np.float64)), 0.0, self.length_m)
        return np.stack([self._eval(s, 0, 0), self._eval(s, 1, 0)], axis=1)

    def heading(self, s: np.ndarray) -> np.ndarray:
        """Tangent direction [rad] at arc lengths s (clamped)."""
        s = np.clip(np.atleast_1d(np.asarray(s, dtype=np.float64)), 0.0, self.length_m)
        return np.arctan2(self._eval(s, 1, 1), self._eval(s, 0, 1))

    def project(self, xy: np.ndarray, step_m: float = 0.1) -> float:
        """Arc length of the spline point nearest ``xy`` [m]."""
        if self.length_m <= 0.0:
            return 0.0
        s = np.linspace(0.0, self.length_m, max(2, int(self.length_m / step_m) + 1))
        d = np.sum((self.position(s) - np.asarray(xy)) ** 2, axis=1)
        return float(s[int(np.argmin(d))])


@dataclass(frozen=True)
class SpeedProfile:
    """Reference speed along the horizon: from the current speed towards the
    planned speed at comfortable rates."""

    accel_mps2: float = 1.5
    decel_mps2: float = 3.0


def reference_speeds(v0_mps: float, v_plan_mps: np.ndarray, dt_s: float, profile: SpeedProfile) -> np.ndarray:
    """(N+1,) reference speeds: v_0 = current speed, then stepping towards
    ``v_plan_mps[k]`` by at most accel*dt up / decel*dt down per step."""
    v = np.empty(len(v_plan_mps))
    cur = max(0.0, float(v0_mps))
    for k, target in enumerate(v_plan_mps):
        if k > 0:
            cur = min(target, cur + profile.accel_mps2 * dt_s) if target >= cur \
                else max(target, cur - profile.decel_mps2 * dt_s)
        v[k] = cur
    return v


def build_reference(spline: PathSpline, ego_xy: np.ndarray, ego_yaw: float, v_ref_mps: np.ndarray,
                    dt_s: float) -> np.ndarray:
    """(N+1, 6) reference states along the spline: positions spaced by the
    reference speeds from the ego's projection, yaw from the tangent
    (unwrapped near the ego's yaw), vx = reference speed, vy = omega = 0."""
    n1 = len(v_ref_mps)
    s0 = spline.project(ego_xy)
    s = s0 + np.concatenate([[0.0], np.cumsum(v_ref_mps[:-1] * dt_s)])
    xy = spline.position(s)
    if spline.length_m > 1e-6:
        phi = spline.heading(s)
        phi = ego_yaw + (phi - ego_yaw + np.pi) % (2 * np.pi) - np.pi
    else:
        phi = np.full(n1, ego_yaw)
    ref = np.zeros((n1, len(StateIndex)))
    ref[:, StateIndex.PX], ref[:, StateIndex.PY] = xy[:, 0], xy[:, 1]
    ref[:, StateIndex.PHI] = phi
    at_end = s >= spline.length_m - 1e-6
    ref[:, StateIndex.VX] = np.where(at_end & (np.arange(n1) > 0), 0.0, v_ref_mps)
    return ref
