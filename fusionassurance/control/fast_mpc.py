"""A structure-exploiting solver for the MPC of eq. (5)-(6): a condensed
sequential quadratic programming (SQP) method on generated C code.

The NLP is the one ``mpc.MpcProblem`` hands to IPOPT (same cost, same
bounds, same rate limits), written in the inputs U only: the states follow
from x0 and U by eq. (1) (the dynamics constraints are eliminated, which is
exact). What makes it fast:

* **structure**: the cost is a sum of stage terms, each a function of one
  state x_k (tracking, F_O) and one input (ACC term, eq. (4)), plus terms
  quadratic in U (input magnitude and rate). One compiled function returns
  the cost, its exact gradient and a positive semidefinite Hessian,
  condensed through the sensitivities S_k = dx_k/dU (S_{k+1} = A_k S_k +
  B_k E_k) in one pass;
* **constant constraints**: every bound of the problem (inputs, input
  rates, 0 <= vx <= v_max, where vx_k = vx_0 + dt sum a_j) is linear in U,
  so each step is a small dense QP (2N variables) with a fixed constraint
  matrix: when the Newton step -H^-1 g (Cholesky) satisfies every bound it
  is the QP's solution (most steps); otherwise DAQP (a dense active-set
  solver, exact; its point is checked for stationarity), with OSQP as the
  backup;
* **generated code**: casadi writes the functions as C, compiled once with
  the system compiler and cached (``codegen.compiled``);
* **warm start**: the shifted previous solution (as for IPOPT), so a closed
  loop needs one to three iterations a step.

The Hessian is Gauss-Newton-like and positive semidefinite by construction:
exact for the quadratic terms; for each obstacle term of eq. (2),
F = K / (q + eps) with q the ellipse distance, the curvature along the
ellipse radius r = sqrt(q), d2F/dr2 grad(r) grad(r)^T (the term that is
negative in the directions around the obstacle is left out, as an eigenvalue
projection would); for eq. (4) the curvature in the throttle; the
curvature of the dynamics is left out. The gradient is exact, and a line
search on the exact cost makes every iteration a descent step, so the
solver converges to a KKT point of the same NLP as IPOPT.
"""

from __future__ import annotations

import math
import time
from functools import lru_cache
from pathlib import Path

import casadi as ca
import numpy as np
import osqp
import scipy.linalg
import scipy.sparse as sp

from . import codegen
from .mpc import NU, NW, NX, MpcProblemSpec, MpcSolution, WeightIndex
from .potential_field import ACC_EPS_M, OBSTACLE_PARAMS, THROTTLE_SMOOTHING_MPS2, ObstacleParam, acc_potential
from ..core.vehicle import InputIndex, StateIndex, step_casadi

_GN_TINY = 1e-9


def _stage_function(spec: MpcProblemSpec, with_derivatives: bool) -> ca.Function:
    """One stage's cost l_k(x_k, u_k) (tracking, F_O, F_C) and, with
    derivatives, its exact gradient and PSD Hessian blocks (derivatives
    written out by hand: half the operations of automatic differentiation)."""
    m, eps = spec.obstacle_slots, spec.eps
    x, u = ca.SX.sym("x", NX), ca.SX.sym("u", NU)
    xr, w = ca.SX.sym("xref", NX), ca.SX.sym("w", NW)
    obs, front = ca.SX.sym("obs", OBSTACLE_PARAMS, m), ca.SX.sym("front", OBSTACLE_PARAMS)
    t, fac, pot_on, acc_on = ca.SX.sym("t"), ca.SX.sym("fac"), ca.SX.sym("pot_on"), ca.SX.sym("acc_on")
    q = ca.vertcat(w[WeightIndex.PX], w[WeightIndex.PY], w[WeightIndex.PHI], w[WeightIndex.VX], w[WeightIndex.VY],
                   w[WeightIndex.OMEGA])
    e = x - xr
    l_track = fac * ca.sum1(q * e**2)  # eq. (5): ||x_ref,k - x_k||^2
    gx = 2 * fac * q * e
    h_xx = ca.diag(2 * fac * q)
    # eq. (2)-(3), F_O averaged over the ego points, obstacles moved to time t
    l_pot = 0
    g_pose = [0, 0, 0]
    h_pot = [[0] * 3 for _ in range(3)]
    npts = len(spec.ego_points_m)
    phi = x[StateIndex.PHI]
    cphi, sphi = ca.cos(phi), ca.sin(phi)
    for j in range(m):
        row = obs[:, j]
        gain = row[ObstacleParam.GAIN] / npts
        c, s = ca.cos(row[ObstacleParam.YAW]), ca.sin(row[ObstacleParam.YAW])
        ox = row[ObstacleParam.X] + row[ObstacleParam.SPEED] * t * c
        oy = row[ObstacleParam.Y] + row[ObstacleParam.SPEED] * t * s
        ia2, ib2 = 1.0 / row[ObstacleParam.A] ** 2, 1.0 / row[ObstacleParam.B] ** 2
        for d in spec.ego_points_m:
            ex = x[StateIndex.PX] + d * cphi - ox
            ey = x[StateIndex.PY] + d * sphi - oy
            dx, dy = ex * c + ey * s, -ex * s + ey * c  # eq. (3)
            qd = dx**2 * ia2 + dy**2 * ib2
            den = qd + eps
            l_pot += gain / den  # eq. (2)
            if with_derivatives:
                gq_x = 2 * (dx * ia2 * c - dy * ib2 * s)
                gq_y = 2 * (dx * ia2 * s + dy * ib2 * c)
                gq = (gq_x, gq_y, d * (gq_y * cphi - gq_x * sphi))
                df = -gain / den**2
                # curvature along r = sqrt(q): d2F/dr2 = K (6 q - 2 eps) / (q + eps)^3, grad r = grad q / (2 r)
                coef = ca.fmax(gain * (6 * qd - 2 * eps) / den**3, 0) / (4 * qd + _GN_TINY)
                for i in range(3):
                    g_pose[i] += df * gq[i]
                    for k in range(i, 3):
                        h_pot[i][k] += coef * gq[i] * gq[k]
    # eq. (4), D_safety measured at the start of the horizon
    l_acc, g_a, g_v, h_aa = 0, 0, 0, 0
    if spec.with_acc:
        a, vx = u[InputIndex.ACCEL], x[StateIndex.VX]
        scale = front[ObstacleParam.GAIN] / (front[ObstacleParam.A] + ACC_EPS_M)
        l_acc = acc_potential(a, vx, front[ObstacleParam.A], front[ObstacleParam.GAIN], ca.sqrt)
        root = ca.sqrt(a**2 + THROTTLE_SMOOTHING_MPS2**2)
        g_a = scale * 0.5 * (1 + a / root) * vx
        g_v = scale * 0.5 * (a + root)
        h_aa = scale * 0.5 * THROTTLE_SMOOTHING_MPS2**2 / root**3 * ca.fmax(vx, 0)
    cost = l_track + pot_on * l_pot + acc_on * l_acc
    ins = [x, u, xr, w, obs, front, t, fac, pot_on, acc_on]
    names = ["x", "u", "xref", "w", "obs", "front", "t", "fac", "pot_on", "acc_on"]
    if not with_derivatives:
        return ca.Function("fmpc_stage_cost", ins, [ca.densify(cost)], names, ["l"])
    if m:
        for i in range(3):
            gx[i] += pot_on * g_pose[i]
            for k in range(i, 3):
                h_xx[i, k] += pot_on * h_pot[i][k]
                if k != i:
                    h_xx[k, i] += pot_on * h_pot[i][k]
    gx[StateIndex.VX] += acc_on * g_v
    gu = ca.vertcat(acc_on * g_a, 0) if InputIndex.ACCEL == 0 else ca.vertcat(0, acc_on * g_a)
    h_uu = ca.SX.zeros(NU, NU)
    h_uu[InputIndex.ACCEL, InputIndex.ACCEL] = acc_on * h_aa
    outs = [ca.densify(v) for v in (cost, gx, gu, h_xx, h_uu)]  # buffers hold dense arrays
    return ca.Function("fmpc_stage", ins, outs, names, ["l", "gx", "gu", "hxx", "huu"])


def _condense_function(spec: MpcProblemSpec) -> ca.Function:
    """Stage derivatives -> gradient and upper-triangular Hessian in vec(U),
    plus the input magnitude / rate terms of eq. (5) (quadratic in U).

    With S_k = dx_k/dU and P_k = H_k + A_k^T P_{k+1} A_k (P_N = H_N), the
    block column j of the Hessian is S_{j+1}^T P_{j+1} B_j (rows 0..j), and
    the gradient g_j = gu_j + B_j^T lambda_{j+1}, lambda_k = gx_k + A_k^T
    lambda_{k+1}: O(N^2) work, written out flat."""
    n = spec.steps
    A, B = ca.SX.sym("A", NX, NX * n), ca.SX.sym("B", NX, NU * n)
    hxx, gx = ca.SX.sym("hxx", NX, NX * (n + 1)), ca.SX.sym("gx", NX, n + 1)
    gu, huu = ca.SX.sym("gu", NU, n + 1), ca.SX.sym("huu", NU, NU * (n + 1))
    U, u_prev, w = ca.SX.sym("U", NU * n), ca.SX.sym("u_prev", NU), ca.SX.sym("w", NW)
    Ak = [A[:, NX * k:NX * (k + 1)] for k in range(n)]
    Bk = [B[:, NU * k:NU * (k + 1)] for k in range(n)]
    Hk = [hxx[:, NX * k:NX * (k + 1)] for k in range(n + 1)]
    # input magnitude and rate terms
    r = [w[WeightIndex.R_ACCEL], w[WeightIndex.R_STEER]]
    rd = [w[WeightIndex.RD_ACCEL], w[WeightIndex.RD_STEER]]
    Hm = ca.SX.zeros(NU * n, NU * n)
    g = ca.SX.zeros(NU * n, 1)
    jq = 0
    for k in range(n):
        for i in range(NU):
            idx = NU * k + i
            before = u_prev[i] if k == 0 else U[idx - NU]
            du = U[idx] - before
            jq += r[i] * U[idx] ** 2 + rd[i] * du**2
            g[idx] += 2 * r[i] * U[idx] + 2 * rd[i] * du
            Hm[idx, idx] += 2 * r[i] + 2 * rd[i]
            if k > 0:
                g[idx - NU] -= 2 * rd[i] * du
                Hm[idx - NU, idx - NU] += 2 * rd[i]
                Hm[idx - NU, idx] -= 2 * rd[i]
        g[NU * k:NU * (k + 1)] += gu[:, k]
        Hm[NU * k:NU * (k + 1), NU * k:NU * (k + 1)] += huu[:, NU * k:NU * (k + 1)]
    # backward: P_k, lambda_k
    P = [None] * (n + 1)
    lam = [None] * (n + 1)
    P[n], lam[n] = Hk[n], gx[:, n]
    for k in range(n - 1, 0, -1):
        P[k] = Hk[k] + ca.mtimes(Ak[k].T, ca.mtimes(P[k + 1], Ak[k]))
        lam[k] = gx[:, k] + ca.mtimes(Ak[k].T, lam[k + 1])
    # forward: S_{j+1} = [A_j S_j, B_j]; block column j of H
    S = None
    for j in range(n):
        S = Bk[j] if S is None else ca.horzcat(ca.mtimes(Ak[j], S), Bk[j])
        M = ca.mtimes(P[j + 1], Bk[j])
        Hm[: NU * (j + 1), NU * j:NU * (j + 1)] += ca.mtimes(S.T, M)
        g[NU * j:NU * (j + 1)] += ca.mtimes(Bk[j].T, lam[j + 1])
    H = ca.triu(Hm)
    return ca.Function("fmpc_condense", [A, B, hxx, gx, gu, huu, U, u_prev, w],
                       [ca.densify(jq), ca.densify(g), ca.densify(H)],
                       ["A", "B", "hxx", "gx", "gu", "huu", "U", "u_prev", "w"], ["jq", "g", "H"])


def _rollout_function(spec: MpcProblemSpec, with_jacobians: bool) -> ca.Function:
    """(x0, vec U) -> X (6, N+1) by eq. (1) [, A_k, B_k stacked]."""
    n, dt, veh = spec.steps, spec.dt_s, spec.vehicle
    x0, U = ca.SX.sym("x0", NX), ca.SX.sym("U", NU * n)
    cols, As, Bs = [x0], [], []
    for k in range(n):
        xk, uk = cols[-1], U[NU * k:NU * (k + 1)]
        xs, us = ca.SX.sym("xs", NX), ca.SX.sym("us", NU)
        xn = step_casadi(xs, us, dt, veh)
        f = ca.Function("f", [xs, us], [xn, ca.jacobian(xn, xs), ca.jacobian(xn, us)] if with_jacobians else [xn])
        out = f(xk, uk)
        if with_jacobians:
            cols.append(out[0])
            As.append(out[1])
            Bs.append(out[2])
        else:
            cols.append(out)
    outs = [ca.densify(ca.horzcat(*v)) for v in ([cols, As, Bs] if with_jacobians else [cols])]
    return ca.Function("fmpc_rollout_jac" if with_jacobians else "fmpc_rollout", [x0, U], outs)


def _quad_function(spec: MpcProblemSpec) -> ca.Function:
    """(vec U, u_prev, w) -> the input magnitude and rate terms of eq. (5)."""
    n = spec.steps
    U, u_prev, w = ca.SX.sym("U", NU * n), ca.SX.sym("u_prev", NU), ca.SX.sym("w", NW)
    r = ca.repmat(ca.vertcat(w[WeightIndex.R_ACCEL], w[WeightIndex.R_STEER]), n, 1)
    rd = ca.repmat(ca.vertcat(w[WeightIndex.RD_ACCEL], w[WeightIndex.RD_STEER]), n, 1)
    du = U - ca.vertcat(u_prev, U[:-NU])
    return ca.Function("fmpc_quad", [U, u_prev, w], [ca.densify(ca.sum1(r * U**2) + ca.sum1(rd * du**2))])


def _builder_sources() -> bytes:
    """The source files whose code builds the generated functions (this module, the MPC's spec and
    constants, the potential fields, the vehicle model of eq. (1)): part of the index key."""
    here = Path(__file__).resolve().parent
    files = [here / "fast_mpc.py", here / "mpc.py", here / "potential_field.py", here.parent / "core" / "vehicle.py"]
    return b"".join(f.read_bytes() for f in files)


@lru_cache(maxsize=16)
def compiled_functions(spec: MpcProblemSpec) -> tuple[dict[str, ca.Function], str]:
    """The solver's functions by name, compiled (cached on disk) with flags
    that keep the first build short: the stage terms (loops) at -O3, the
    flat condensing at -O1 (-O2 takes a minute to compile for little gain).
    A run after the first loads the libraries an index notes under the spec
    and the builder's source (``codegen.indexed``), without generating the
    source again (seconds of symbolic work)."""
    tag = f"fmpc_n{spec.steps}_m{spec.obstacle_slots}_p{len(spec.ego_points_m)}"
    groups_flags = (("stage", ("-O3",)), ("condense", ("-O1",)), ("rollout", ("-O2",)))
    key = codegen.index_key(tag, repr(spec), repr(groups_flags), _builder_sources())
    found = codegen.indexed(key)
    if found is not None:
        return found, "compiled"
    n = spec.steps
    shared = [False, False, False, True, True, True, False, False, False, False]  # w, obs, front: once
    stage = _stage_function(spec, True).map(n + 1, shared, [False] * 5, {})
    stage_cost = _stage_function(spec, False).map(n + 1, shared, [False], {})
    members = {
        "stage": {"stage": stage, "stage_cost": stage_cost},
        "condense": {"condense": _condense_function(spec)},
        "rollout": {"rollout_jac": _rollout_function(spec, True), "rollout": _rollout_function(spec, False),
                    "quad": _quad_function(spec)},
    }
    fns: dict[str, ca.Function] = {}
    status, entries = [], {}
    for group, flags in groups_flags:
        funcs = members[group]
        out = codegen.compiled(list(funcs.values()), f"{tag}_{group}", flags)
        status.append(codegen.last_status(f"{tag}_{group}"))
        fns.update(dict(zip(funcs, out)))
        entries.update({k: (f"{tag}_{group}", f.name()) for k, f in funcs.items()})
    ok = all(st in ("compiled", "cached") for st in status)
    if ok:
        codegen.remember(key, entries)
    return fns, "compiled" if ok else "; ".join(status)


class FastMpcProblem:
    """Same interface as ``mpc.MpcProblem`` (``solve``, ``reset``,
    ``translate_warm_start``); solver name ``"sqp_fast"``."""

    def __init__(self, spec: MpcProblemSpec, max_time_ms: float | None = None):
        self.spec = spec
        self.max_time_ms = float(spec.max_time_ms if max_time_ms is None else max_time_ms)
        n, veh, dt = spec.steps, spec.vehicle, spec.dt_s
        self._fns, self.codegen_status = compiled_functions(spec)
        codegen.note_use(self.codegen_status)
        self.n_u = NU * n
        self._bind_buffers()
        # constant constraint matrix: inputs, input rates (k >= 1), vx_k = vx_0 + dt sum_{j<k} a_j (k = 1..N)
        eye = sp.identity(self.n_u, format="csc")
        rate = (sp.eye(self.n_u, k=NU) - sp.identity(self.n_u)).tocsr()[: NU * (n - 1)]
        cum = np.zeros((n, self.n_u))
        for k in range(1, n + 1):
            cum[k - 1, [NU * j + InputIndex.ACCEL for j in range(k)]] = dt
        self._C = sp.vstack([eye, rate, sp.csc_matrix(cum)], format="csc")
        self._cum = cum
        self._lbu = np.tile([veh.accel_min_mps2, -veh.steer_max_rad], n)
        self._ubu = np.tile([veh.accel_max_mps2, veh.steer_max_rad], n)
        self._rate = np.tile([spec.accel_rate_max, spec.steer_rate_max], n - 1)
        self._vmax = veh.speed_max_mps
        self._vmax_k = np.full(n, self._vmax)
        """the speed bound of each horizon step k = 1..N this solve (``solve``'s ``speed_max_mps``)"""
        self._triu_idx = np.triu_indices(self.n_u)
        order = np.lexsort((self._triu_idx[0], self._triu_idx[1]))  # CSC order: by column, then row
        self._triu_rows, self._triu_cols = self._triu_idx[0][order], self._triu_idx[1][order]
        P0 = sp.csc_matrix((np.ones(len(order)), (self._triu_rows, self._triu_cols)), shape=(self.n_u, self.n_u))
        self._qp = osqp.OSQP()
        self._qp.setup(P0, np.zeros(self.n_u), self._C, -np.ones(self._C.shape[0]), np.ones(self._C.shape[0]),
                       verbose=False, eps_abs=1e-4, eps_rel=1e-4, max_iter=4000, polishing=True,
                       polish_refine_iter=5, adaptive_rho=True, warm_starting=True, check_termination=10)
        self._setup_active_set()
        self._warm: np.ndarray | None = None

    def _setup_active_set(self) -> None:
        """DAQP (dense active-set, exact) through casadi for the steps that
        touch a bound: the inputs' box as simple bounds, rates and speeds as
        rows of a constant matrix; called on numpy buffers."""
        nu = self.n_u
        rows = self._C[nu:].tocsc()
        self._C_rows_T = rows.T.tocsr()
        a_dm = ca.DM(rows)
        self._as_fn = ca.conic("fmpc_qp", "daqp", {"h": ca.Sparsity.dense(nu, nu), "a": a_dm.sparsity()},
                               {"error_on_fail": False})
        self._as_h = np.zeros((nu, nu), order="F")
        self._as_g, self._as_lbx, self._as_ubx = np.zeros(nu), np.zeros(nu), np.zeros(nu)
        self._as_a = np.asarray(a_dm.nonzeros(), dtype=np.float64)
        m = rows.shape[0]
        self._as_lba, self._as_uba = np.zeros(m), np.zeros(m)
        self._as_x0, self._as_lamx, self._as_lama = np.zeros(nu), np.zeros(nu), np.zeros(m)
        self._as_x, self._as_cost = np.zeros(nu), np.zeros(1)
        self._as_lam_a_out, self._as_lam_x_out = np.zeros(m), np.zeros(nu)
        buf, ev = self._as_fn.buffer()
        for i, arr in enumerate((self._as_h, self._as_g, self._as_a, self._as_lba, self._as_uba, self._as_lbx,
                                 self._as_ubx, self._as_x0, self._as_lamx, self._as_lama)):
            buf.set_arg(i, memoryview(arr.reshape(-1, order="A")))
        for i, arr in enumerate((self._as_x, self._as_cost, self._as_lam_a_out, self._as_lam_x_out)):
            buf.set_res(i, memoryview(arr))
        self._as_buf, self._as_eval = buf, ev

    def _active_set_qp(self, H_full: np.ndarray, g: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray | None:
        nu = self.n_u
        self._as_h[:] = H_full
        self._as_g[:] = g
        self._as_lbx[:], self._as_ubx[:] = lo[:nu], hi[:nu]
        self._as_lba[:], self._as_uba[:] = lo[nu:], hi[nu:]
        self._as_x[:] = np.nan
        self._as_eval()
        d = self._as_x.copy()
        if not np.isfinite(d).all():
            return None
        r = self._C @ d
        if np.any(r < lo - 1e-6) or np.any(r > hi + 1e-6):
            return None
        # the buffer call keeps no statistics: accept the point only if it satisfies stationarity
        resid = H_full @ d + g + self._as_lam_x_out + self._C_rows_T @ self._as_lam_a_out
        if not np.isfinite(resid).all() or np.abs(resid).max() > 1e-6 * (1.0 + np.abs(g).max()):
            return None
        return d

    def _bind_buffers(self) -> None:
        """Chain the compiled functions on preallocated numpy memory
        (casadi's FunctionBuffer: a call costs well under a microsecond,
        a regular casadi call spends tens converting its arguments). The
        output arrays of one function are the input arrays of the next."""
        spec = self.spec
        n, m, nu = spec.steps, spec.obstacle_slots, NU * spec.steps
        z = lambda *shape: np.zeros(shape, order="F")  # noqa: E731
        self._x0, self._u_prev, self._w = z(NX), z(NU), z(NW)
        self._uext = z(NU, n + 1)  # (u_0 .. u_{N-1}, 0)
        self._xref, self._obs, self._front = z(NX, n + 1), z(OBSTACLE_PARAMS, m), z(OBSTACLE_PARAMS)
        self._t = np.arange(n + 1) * spec.dt_s
        self._fac = np.ones(n + 1)
        self._pot_on = np.array([0.0] + [1.0] * n)
        self._acc_on = np.array([1.0] * n + [0.0])
        self._X, self._A, self._B = z(NX, n + 1), z(NX, NX * n), z(NX, NU * n)
        self._l, self._gx, self._gu = z(n + 1), z(NX, n + 1), z(NU, n + 1)
        self._hxx, self._huu = z(NX, NX * (n + 1)), z(NU, NU * (n + 1))
        self._jq, self._g, self._H = z(1), z(nu), z(nu, nu)
        self._Xc, self._lc, self._jqc = z(NX, n + 1), z(n + 1), z(1)
        u_vec = self._uext.reshape(-1, order="F")[:nu]
        f = self._fns

        def bind(fn: ca.Function, ins: list[np.ndarray], outs: list[np.ndarray]):
            buf, ev = fn.buffer()
            for i, arr in enumerate(ins):
                buf.set_arg(i, memoryview(arr.reshape(-1, order="A")))
            for i, arr in enumerate(outs):
                buf.set_res(i, memoryview(arr.reshape(-1, order="A")))
            return buf, ev

        stage_in = [self._uext, self._xref, self._w, self._obs, self._front, self._t, self._fac, self._pot_on,
                    self._acc_on]
        self._bufs = [
            bind(f["rollout_jac"], [self._x0, u_vec], [self._X, self._A, self._B]),
            bind(f["stage"], [self._X] + stage_in,
                 [self._l, self._gx, self._gu, self._hxx, self._huu]),
            bind(f["condense"], [self._A, self._B, self._hxx, self._gx, self._gu, self._huu, u_vec,
                                      self._u_prev, self._w], [self._jq, self._g, self._H]),
        ]
        self._cost_bufs = [
            bind(f["rollout"], [self._x0, u_vec], [self._Xc]),
            bind(f["stage_cost"], [self._Xc] + stage_in, [self._lc]),
            bind(f["quad"], [u_vec, self._u_prev, self._w], [self._jqc]),
        ]
        self._u_vec = u_vec

    def _set_params(self, x0, u_prev, xref, weights, obstacles, front) -> None:
        self._x0[:] = x0
        self._u_prev[:] = u_prev
        self._xref[:] = np.asarray(xref).T
        self._w[:] = weights
        if self.spec.obstacle_slots:
            self._obs[:] = np.asarray(obstacles).T
        self._front[:] = front
        self._fac[-1] = weights[WeightIndex.TERMINAL]

    def _full(self, U: np.ndarray) -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:
        """(J, g, upper-triangular H, X) at U (copies)."""
        self._u_vec[:] = U
        for _, ev in self._bufs:
            ev()
        return float(self._l.sum() + self._jq[0]), self._g.copy(), self._H.copy(), self._X.copy()

    def _cost(self, U: np.ndarray) -> tuple[float, np.ndarray]:
        """(J, X) at U (X a copy)."""
        self._u_vec[:] = U
        for _, ev in self._cost_bufs:
            ev()
        return float(self._lc.sum() + self._jqc[0]), self._Xc.copy()

    def cost(self, U: np.ndarray, x0, u_prev, xref, weights, obstacles, front) -> float:
        """The NLP's cost at inputs U ((N, 2) or vec), states by eq. (1)."""
        self._set_params(x0, u_prev, xref, weights, obstacles, front)
        return self._cost(np.asarray(U, dtype=np.float64).ravel())[0]

    # ------------------------------------------------------------------ state
    def reset(self) -> None:
        self._warm = None

    def translate_warm_start(self, dx_m: float, dy_m: float) -> None:
        """Inputs do not depend on the origin; nothing to move."""

    def clone(self) -> "FastMpcProblem":
        """A fresh solver state on the same compiled functions."""
        return FastMpcProblem(self.spec, self.max_time_ms)

    # ------------------------------------------------------------------ pieces
    def _bounds(self, U: np.ndarray, vx0: float, ubu: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Bounds of the QP in the step d = U_new - U."""
        du = U[NU:] - U[:-NU]
        vx = vx0 + self._cum @ U
        lo = np.concatenate([self._lbu - U, -self._rate - du, -vx])
        hi = np.concatenate([ubu - U, self._rate - du, self._vmax_k - vx])
        return lo, hi

    def _qp_step(self, g: np.ndarray, H_triu_dense: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                 prox: float = 0.0) -> tuple[np.ndarray | None, str]:
        Hd = H_triu_dense
        if prox:
            Hd = Hd + prox * np.eye(self.n_u)
        # most steps touch no bound: then the unconstrained Newton step is the QP's solution
        try:
            full = Hd + np.triu(Hd, 1).T
            d = -scipy.linalg.cho_solve(scipy.linalg.cho_factor(full, check_finite=False), g, check_finite=False)
            r = self._C @ d
            if np.isfinite(d).all() and np.all(r >= lo - 1e-9) and np.all(r <= hi + 1e-9):
                return d, "unconstrained"
        except np.linalg.LinAlgError:
            full = Hd + np.triu(Hd, 1).T
        d = self._active_set_qp(full, g, lo, hi)
        if d is not None:
            return d, "active_set"
        self._qp.update(Px=np.ascontiguousarray(Hd[self._triu_rows, self._triu_cols]), q=g, l=lo, u=hi)
        res = self._qp.solve(raise_error=False)
        status = str(res.info.status)
        if res.x is None or not np.isfinite(res.x).all() or "solved" not in status:
            return None, status
        return np.asarray(res.x, dtype=np.float64), status

    def _initial_guess(self, shift: int) -> np.ndarray:
        n = self.spec.steps
        if self._warm is None:
            return np.zeros(self.n_u)
        Um = self._warm.reshape(n, NU)
        s = min(max(shift, 0), n)
        Um = np.concatenate([Um[s:], np.repeat(Um[-1:], s, axis=0)], axis=0)
        return Um.ravel()

    def _make_feasible(self, U: np.ndarray, vx0: float, ubu: np.ndarray) -> np.ndarray:
        """U itself when it satisfies every bound, else its projection onto them."""
        lo, hi = self._bounds(U, vx0, ubu)
        if np.all(lo <= 1e-9) and np.all(hi >= -1e-9):
            return U
        d, _ = self._qp_step(np.zeros(self.n_u), np.eye(self.n_u), lo, hi)
        if d is None:
            return np.clip(np.zeros(self.n_u), self._lbu, ubu)
        return U + d

    # ------------------------------------------------------------------- solve
    def solve(self, x0: np.ndarray, u_prev: np.ndarray, xref: np.ndarray, weights: np.ndarray,
              obstacles: np.ndarray, front: np.ndarray, accel_max_mps2: float | None = None,
              shift: int = 1, warm_start: bool = True, max_iter: int | None = None,
              speed_max_mps: np.ndarray | None = None) -> MpcSolution:
        """One receding-horizon solve (arguments as ``MpcProblem.solve``)."""
        spec, n = self.spec, self.spec.steps
        t0 = time.perf_counter()
        if not warm_start:
            self._warm = None
        self._vmax_k = np.full(n, self._vmax) if speed_max_mps is None else np.minimum(
            self._vmax, np.asarray(speed_max_mps, dtype=np.float64).reshape(n))
        ubu = self._ubu.copy()
        if accel_max_mps2 is not None:
            ubu[InputIndex.ACCEL::NU] = max(float(accel_max_mps2), spec.vehicle.accel_min_mps2)
        self._set_params(x0, u_prev, xref, weights, obstacles, front)
        vx0 = float(x0[StateIndex.VX])
        limit = spec.max_iter if max_iter is None else max_iter
        iters, status, ok = 0, "Maximum_Iterations_Exceeded", True
        U, X, J = None, None, math.nan
        try:
            U = self._make_feasible(self._initial_guess(shift), vx0, ubu)
            for iters in range(1, limit + 1):
                J, g, H, X = self._full(U)
                if not (math.isfinite(J) and np.isfinite(g).all() and np.isfinite(H).all()):
                    status, ok = "NonFinite_Function_Value", False
                    break
                lo, hi = self._bounds(U, vx0, ubu)
                d, qp_status = self._qp_step(g, H, lo, hi)
                if d is None:  # regularise once and retry
                    d, qp_status = self._qp_step(g, H, lo, hi, prox=1e-3 * (1.0 + float(np.abs(np.diag(H)).max())))
                if d is None:
                    status, ok = f"QP_Failed({qp_status})", False
                    break
                slope = float(g @ d)
                if float(np.abs(d).max()) < 1e-4 or slope > -1e-9 * (1.0 + abs(J)):
                    status = "Solve_Succeeded"
                    break
                alpha, J_try, X_try = 1.0, math.nan, None
                while alpha >= 1e-4:  # Armijo on the exact cost (every iterate is feasible)
                    J_try, Xt = self._cost(U + alpha * d)
                    if math.isfinite(J_try) and J_try <= J + 1e-4 * alpha * slope:
                        X_try = Xt
                        break
                    alpha *= 0.5
                if X_try is None:
                    status = "Search_Direction_Becomes_Too_Small"
                    break
                U, X, J_old, J = U + alpha * d, X_try, J, J_try
                if 1e3 * (time.perf_counter() - t0) > self.max_time_ms:
                    status, ok = "Maximum_WallTime_Exceeded", False
                    break
                if alpha == 1.0 and J_old - J <= spec.tol * (1.0 + abs(J)):
                    status = "Solve_Succeeded"
                    break
        except RuntimeError as err:  # a casadi evaluation error
            status, ok = f"Error({str(err)[:80]})", False
        dt_ms = 1e3 * (time.perf_counter() - t0)
        if dt_ms > self.max_time_ms:
            status, ok = "Maximum_WallTime_Exceeded", False
        if U is None or X is None:
            U, X = np.full(self.n_u, np.nan), np.full((NX, n + 1), np.nan)
        Um = U.reshape(n, NU)
        X = np.asarray(X).reshape(NX, n + 1)
        finite = bool(np.isfinite(Um).all() and np.isfinite(X).all() and math.isfinite(J))
        self._warm = Um.ravel().copy() if finite and ok else None
        return MpcSolution(u0=Um[0].copy(), x=X.T.copy(), u=Um.copy(), cost=J, success=ok and finite,
                           iterations=iters, solve_time_ms=dt_ms, status=status)
