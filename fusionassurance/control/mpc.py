"""The nonlinear MPC of eq. (5)-(6) in casadi: multiple shooting over the
dynamic bicycle model of eq. (1), tracking, input-magnitude and input-rate
terms, the obstacle potential F_O (eq. (2)-(3)) and the ACC term F_C
(eq. (4)), input and state bounds from ``VehicleParams``; warm-started from
the shifted previous solution.

The problem is built once per (horizon, vehicle, obstacle slots, solver) and
cached; each solve only passes numbers. Positions are given relative to an
origin near the ego (the controller passes the map frame shifted by the ego's
position), which keeps the solver's numbers small without changing the
problem."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from enum import IntEnum
from functools import lru_cache

import casadi as ca
import numpy as np

from .settings import MpcConfig
from .potential_field import OBSTACLE_PARAMS, ObstacleParam, acc_potential, obstacle_potential
from ..core.vehicle import InputIndex, StateIndex, VehicleParams, step_casadi

NX, NU = len(StateIndex), len(InputIndex)


class WeightIndex(IntEnum):
    """Layout of the weight parameter vector (eq. (5) with eq. (8) applied)."""

    PX = 0
    PY = 1
    PHI = 2
    VX = 3
    VY = 4
    OMEGA = 5
    TERMINAL = 6
    R_ACCEL = 7
    R_STEER = 8
    RD_ACCEL = 9
    RD_STEER = 10


NW = len(WeightIndex)


@dataclass(frozen=True)
class MpcProblemSpec:
    """Everything that changes the structure of the NLP (hashable)."""

    steps: int
    dt_s: float
    vehicle: VehicleParams
    obstacle_slots: int
    """0 = plain MPC (no potential terms)"""
    with_acc: bool
    eps: float
    solver: str
    max_iter: int
    tol: float
    accel_rate_max: float
    steer_rate_max: float
    ego_points_m: tuple[float, ...] = (0.0,)
    """offsets forward from the centre of mass where F_O is evaluated [m]"""
    max_time_ms: float = math.inf
    """a solve slower than this is a failure (IPOPT also stops at it)"""

    @classmethod
    def from_config(cls, cfg: MpcConfig, vehicle: VehicleParams) -> "MpcProblemSpec":
        pf = cfg.potential_field
        return cls(cfg.horizon.steps, cfg.horizon.dt_s, vehicle, pf.max_obstacles if pf.enabled else 0,
                   pf.enabled and pf.acc_gain_kc > 0.0, pf.epsilon, cfg.solver.name, cfg.solver.max_iter,
                   cfg.solver.tol, cfg.accel_rate_max_mps2_per_step, cfg.steer_rate_max_rad_per_step,
                   tuple(vehicle.cog_to_centre_m + d for d in pf.ego_points_m), cfg.solver.max_time_ms)


@dataclass
class MpcSolution:
    u0: np.ndarray
    """first input [accel m/s^2, steer rad]"""
    x: np.ndarray
    """(N+1, 6) predicted states"""
    u: np.ndarray
    """(N, 2) inputs"""
    cost: float
    success: bool
    iterations: int
    solve_time_ms: float
    status: str


class MpcProblem:
    """The NLP of eq. (6) and its solver."""

    def __init__(self, spec: MpcProblemSpec):
        self.spec = spec
        n, m, dt, p = spec.steps, spec.obstacle_slots, spec.dt_s, spec.vehicle
        X = ca.SX.sym("X", NX, n + 1)
        U = ca.SX.sym("U", NU, n)
        x0 = ca.SX.sym("x0", NX)
        u_prev = ca.SX.sym("u_prev", NU)
        xref = ca.SX.sym("xref", NX, n + 1)
        w = ca.SX.sym("w", NW)
        obs = ca.SX.sym("obs", OBSTACLE_PARAMS, m)
        front = ca.SX.sym("front", OBSTACLE_PARAMS)

        q = [w[WeightIndex.PX], w[WeightIndex.PY], w[WeightIndex.PHI], w[WeightIndex.VX], w[WeightIndex.VY],
             w[WeightIndex.OMEGA]]
        r = [w[WeightIndex.R_ACCEL], w[WeightIndex.R_STEER]]
        rd = [w[WeightIndex.RD_ACCEL], w[WeightIndex.RD_STEER]]

        cost = 0
        g = [X[:, 0] - x0]
        for k in range(n + 1):
            e = X[:, k] - xref[:, k]
            stage = sum(q[i] * e[i] ** 2 for i in range(NX))  # eq. (5): ||x_ref,k - x_k||^2
            cost += stage * (w[WeightIndex.TERMINAL] if k == n else 1.0)
            if k > 0 and m:
                px, py, phi = X[StateIndex.PX, k], X[StateIndex.PY, k], X[StateIndex.PHI, k]
                pts = [(px + d * ca.cos(phi), py + d * ca.sin(phi)) for d in spec.ego_points_m]
                for j in range(m):  # eq. (2): F_O at the predicted ego, obstacle moved to t_k
                    cost += sum(obstacle_potential(qx, qy, obs[:, j], k * dt, spec.eps, ca.cos, ca.sin)
                                for qx, qy in pts) / len(pts)
        for k in range(n):
            u_before = u_prev if k == 0 else U[:, k - 1]
            du = U[:, k] - u_before
            cost += sum(r[i] * U[i, k] ** 2 for i in range(NU))  # eq. (5): ||u_k||^2
            cost += sum(rd[i] * du[i] ** 2 for i in range(NU))  # eq. (5): ||u_k - u_{k-1}||^2
            if spec.with_acc:  # eq. (4): F_C, D_safety measured at the start of the horizon
                cost += acc_potential(U[InputIndex.ACCEL, k], X[StateIndex.VX, k], front[ObstacleParam.A],
                                      front[ObstacleParam.GAIN], ca.sqrt)
            g.append(X[:, k + 1] - step_casadi(X[:, k], U[:, k], dt, p))  # eq. (6): x_{k+1} = f(x_k, u_k)
        for k in range(1, n):
            g.append(U[:, k] - U[:, k - 1])  # actuator rate limits inside the horizon
        self.n_eq = NX * (n + 1)
        self.n_rate = NU * (n - 1)

        self.z = ca.veccat(X, U)
        self.nz = self.z.numel()
        params = ca.veccat(x0, u_prev, xref, w, obs, front)
        self.np_ = params.numel()
        nlp = {"x": self.z, "f": cost, "g": ca.vertcat(*g), "p": params}
        if spec.solver == "ipopt":
            opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                    "ipopt.max_iter": spec.max_iter, "ipopt.tol": spec.tol, "ipopt.acceptable_tol": 10 * spec.tol,
                    "ipopt.acceptable_iter": 3, "ipopt.warm_start_init_point": "yes",
                    "ipopt.warm_start_bound_push": 1e-6, "ipopt.warm_start_mult_bound_push": 1e-6,
                    "ipopt.mu_init": 1e-2, "ipopt.linear_solver": "mumps"}
            if math.isfinite(spec.max_time_ms):
                opts["ipopt.max_wall_time"] = spec.max_time_ms / 1e3
        else:
            opts = {"qpsol": "qrqp", "print_time": False, "print_header": False, "print_iteration": False,
                    "print_status": False, "max_iter": spec.max_iter, "tol_pr": spec.tol, "tol_du": spec.tol,
                    "convexify_strategy": "regularize", "error_on_fail": False,
                    "qpsol_options": {"print_iter": False, "print_header": False, "print_info": False,
                                      "error_on_fail": False}}
        self.solver = ca.nlpsol("mpc", spec.solver, nlp, opts)

        # bounds: eq. (6) input and state bounds
        lbx = -np.inf * np.ones((NX, n + 1))
        ubx = np.inf * np.ones((NX, n + 1))
        lbx[StateIndex.VX, :], ubx[StateIndex.VX, :] = 0.0, p.speed_max_mps  # forward-speed model
        lbu = np.tile(np.array([[p.accel_min_mps2], [-p.steer_max_rad]]), (1, n))
        ubu = np.tile(np.array([[p.accel_max_mps2], [p.steer_max_rad]]), (1, n))
        self._lbx0 = np.concatenate([lbx.ravel(order="F"), lbu.ravel(order="F")])
        self._ubx0 = np.concatenate([ubx.ravel(order="F"), ubu.ravel(order="F")])
        rate = np.tile([spec.accel_rate_max, spec.steer_rate_max], n - 1)
        self._lbg = np.concatenate([np.zeros(self.n_eq), -rate])
        self._ubg = np.concatenate([np.zeros(self.n_eq), rate])
        self._accel_idx = NX * (n + 1) + np.arange(n) * NU + InputIndex.ACCEL
        self._warm: dict | None = None

    # ------------------------------------------------------------------ solve
    def reset(self) -> None:
        self._warm = None

    def translate_warm_start(self, dx_m: float, dy_m: float) -> None:
        """Move the stored solution when the caller's origin moves by (dx, dy)."""
        if self._warm is not None:
            self._warm["X"] = self._warm["X"].copy()
            self._warm["X"][StateIndex.PX] -= dx_m
            self._warm["X"][StateIndex.PY] -= dy_m

    def _initial_guess(self, x0: np.ndarray, xref: np.ndarray, shift: int) -> tuple[np.ndarray, dict]:
        n = self.spec.steps
        if self._warm is None:
            X = xref.T.copy()
            X[:, 0] = x0
            U = np.zeros((NU, n))
            return np.concatenate([X.ravel(order="F"), U.ravel(order="F")]), {}
        X = self._warm["X"]
        U = self._warm["U"]
        s = min(max(shift, 0), n)
        X = np.concatenate([X[:, s:], np.repeat(X[:, -1:], s, axis=1)], axis=1)
        U = np.concatenate([U[:, s:], np.repeat(U[:, -1:], s, axis=1)], axis=1)
        X[:, 0] = x0
        return np.concatenate([X.ravel(order="F"), U.ravel(order="F")]), {
            "lam_x0": self._warm["lam_x"], "lam_g0": self._warm["lam_g"]}

    def solve(self, x0: np.ndarray, u_prev: np.ndarray, xref: np.ndarray, weights: np.ndarray,
              obstacles: np.ndarray, front: np.ndarray, accel_max_mps2: float | None = None,
              shift: int = 1, warm_start: bool = True, speed_max_mps: np.ndarray | None = None) -> MpcSolution:
        """One receding-horizon solve. ``xref`` (N+1, 6), ``weights`` (NW,),
        ``obstacles`` (slots, 7), ``front`` (7,), all positions relative to
        the same origin as ``x0``. ``accel_max_mps2`` lowers the throttle
        bound (0 disables throttle); ``speed_max_mps`` (N,) lowers the speed
        bound of the predicted states 1..N."""
        n, spec = self.spec.steps, self.spec
        if not warm_start:
            self._warm = None
        z0, lam = self._initial_guess(x0, xref, shift)
        ubx = self._ubx0.copy()
        if accel_max_mps2 is not None:
            ubx[self._accel_idx] = max(float(accel_max_mps2), spec.vehicle.accel_min_mps2)
        if speed_max_mps is not None:
            idx = np.arange(1, n + 1) * NX + StateIndex.VX
            ubx[idx] = np.minimum(ubx[idx], np.asarray(speed_max_mps, dtype=np.float64).reshape(n))
        z0 = np.clip(z0, self._lbx0, ubx)
        params = np.concatenate([x0, u_prev, xref.T.ravel(order="F"), weights,
                                 np.asarray(obstacles).T.ravel(order="F") if spec.obstacle_slots else [],
                                 front])
        t0 = time.perf_counter()
        res = self.solver(x0=z0, p=params, lbx=self._lbx0, ubx=ubx, lbg=self._lbg, ubg=self._ubg, **lam)
        dt_ms = 1e3 * (time.perf_counter() - t0)
        stats = self.solver.stats()
        z = np.asarray(res["x"]).ravel()
        X = z[:NX * (n + 1)].reshape((NX, n + 1), order="F")
        U = z[NX * (n + 1):].reshape((NU, n), order="F")
        status = str(stats.get("return_status", ""))
        # an iteration-capped or "acceptable" IPOPT point is used only if it satisfies the dynamics
        g_val = np.asarray(res["g"]).ravel()
        violation = float(np.max(np.maximum(self._lbg - g_val, g_val - self._ubg), initial=0.0))
        ok = (bool(stats.get("success", False)) or status in (
            "Solved_To_Acceptable_Level", "Maximum_Iterations_Exceeded", "SOLVE_SUCCESS",
            "Search_Direction_Becomes_Too_Small")) and violation <= 1e-3
        if dt_ms > spec.max_time_ms:
            ok, status = False, "Maximum_WallTime_Exceeded"
        finite = bool(np.isfinite(z).all())
        if finite:
            self._warm = {"X": X, "U": U, "lam_x": np.asarray(res["lam_x"]).ravel(),
                          "lam_g": np.asarray(res["lam_g"]).ravel()}
        else:
            self._warm = None
        return MpcSolution(u0=U[:, 0].copy(), x=X.T.copy(), u=U.T.copy(), cost=float(res["f"]),
                           success=ok and finite, iterations=int(stats.get("iter_count", -1)),
                           solve_time_ms=dt_ms, status=status)


@lru_cache(maxsize=16)
def cached_problem(spec: MpcProblemSpec) -> MpcProblem:
    return MpcProblem(spec)
