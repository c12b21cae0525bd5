"""The physics-informed safety controller (section III-B and III-C): the
planner's output, transformed into the map frame, drives the MPC of
eq. (5)-(6) with the potential fields of eq. (2)-(4); P(red light),
P(stop sign) and P(on road) act as in section III-C (eq. (7)-(8)).

With ``potential_field.enabled = false`` (preset ``mpc``) it is the plain
MPC of the paper's ablation."""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from ..core.planner_output import Obstacle, PlannerOutput, Pose2D, ego_to_map, wrap_angle
from .base import CONTROL_DT_S, Controller, EgoMeasurement
from ..core.command import Command
from .settings import MpcConfig
from .mpc import NW, MpcSolution, WeightIndex
from .solvers import make_problem
from .potential_field import OBSTACLE_PARAMS, ObstacleParam, field_value, obstacle_rows
from .reference import PathSpline, SpeedProfile, build_reference, reference_speeds
from ..core.vehicle import InputIndex, StateIndex, VehicleParams


def front_obstacle(obstacles_ego: list[Obstacle], path_ego: np.ndarray, half_width_m: float,
                   range_m: float, min_rear_x_m: float = -math.inf) -> tuple[Obstacle, float] | None:
    """The obstacle on the ego's path (ego frame): centre within
    ``half_width_m`` (plus its own half width) of the path, extended
    straight past its end, nearest along the path within ``range_m``, and
    its rear end ahead of ``min_rear_x_m`` (an obstacle the ego is already
    beside, e.g. while passing it, is not in front of it any more).
    Returns (obstacle, arc length to its projection [m])."""
    if not obstacles_ego:
        return None
    path = np.vstack([np.zeros((1, 2)), np.asarray(path_ego).reshape(-1, 2)])
    seg = np.diff(path, axis=0)
    keep = np.hypot(*seg.T) > 1e-3
    path = np.vstack([path[:1], path[1:][keep]])
    if len(path) < 2:
        path = np.array([[0.0, 0.0], [1.0, 0.0]])
    tail = path[-1] - path[-2]
    path = np.vstack([path, path[-1] + tail / np.linalg.norm(tail) * range_m])
    dense = [path[0]]
    for a, b in zip(path[:-1], path[1:]):
        n = max(1, int(np.linalg.norm(b - a) / 0.25))
        dense.extend(a + (b - a) * (j + 1) / n for j in range(n))
    dense = np.array(dense)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(dense, axis=0).T))])
    best: tuple[Obstacle, float] | None = None
    for ob in obstacles_ego:
        d = np.hypot(dense[:, 0] - ob.x, dense[:, 1] - ob.y)
        i = int(np.argmin(d))
        if ob.x <= 0.0 or d[i] > half_width_m + 0.5 * ob.width or s[i] > range_m:
            continue
        rear_x = ob.x - 0.5 * (ob.length * abs(math.cos(ob.yaw)) + ob.width * abs(math.sin(ob.yaw)))
        if rear_x < min_rear_x_m:
            continue
        if best is None or s[i] < best[1]:
            best = (ob, float(s[i]))
    return best


def relevant_obstacles(obstacles: list[Obstacle], path_xyphi: np.ndarray, times_s: np.ndarray,
                       ego_half_width_m: float, clearance_m: float, ego_xyphi: tuple[float, float, float] | None = None,
                       ego_rear_m: float = math.inf) -> list[bool]:
    """Which obstacles are a threat to the ego's planned motion: the
    constant-speed prediction of the obstacle at ``times_s[k]`` comes within
    ``clearance_m`` (edge to edge, across the path) of the reference point
    ``path_xyphi[k]`` ((N+1, 3) x, y, heading; same frame) at the SAME time
    k, and (with ``ego_xyphi``) the obstacle is not wholly behind the ego's
    rear bumper (``ego_rear_m`` behind its centre of mass).

    Left out, so that they never push the ego out of its lane: a car that
    follows us, traffic in the next lane (3 m or more to the side), a car
    parked beyond the kerb, and a crossing vehicle that is past (or not yet
    at) our path when we get there."""
    if not obstacles:
        return []
    pts, phi = path_xyphi[:, :2], path_xyphi[:, 2]
    t = np.asarray(times_s, dtype=np.float64)[:len(pts)]
    pts, phi = pts[:len(t)], phi[:len(t)]
    out = []
    for ob in obstacles:
        c, s = math.cos(ob.yaw), math.sin(ob.yaw)
        if ego_xyphi is not None:
            ex, ey, eyaw = ego_xyphi
            ce, se = math.cos(eyaw), math.sin(eyaw)
            x_e = ce * (ob.x - ex) + se * (ob.y - ey)
            rel_e = ob.yaw - eyaw
            reach = 0.5 * (ob.length * abs(math.cos(rel_e)) + ob.width * abs(math.sin(rel_e)))
            if x_e + reach < -ego_rear_m:  # wholly behind the ego: not in its way
                out.append(False)
                continue
        pred = np.stack([ob.x + ob.speed * t * c, ob.y + ob.speed * t * s], axis=1)
        d = np.hypot(*(pred - pts).T)  # (N+1,) same-time distances
        rel = ob.yaw - phi
        across = 0.5 * (ob.width * np.abs(np.cos(rel)) + ob.length * np.abs(np.sin(rel)))
        out.append(bool(np.min(d - ego_half_width_m - across) <= clearance_m))
    return out


def acc_follow_speed(gap_m: float, v_lead_mps: float, min_gap_m: float, time_gap_s: float,
                     decel_mps2: float) -> float:
    """Reference-speed cap behind a moving leader (constant time-gap policy):
    d_safe = min_gap + time_gap * v_lead; beyond it the ego may close at a
    speed it can brake from to v_lead within the excess gap; inside it the
    cap falls linearly from v_lead (at d_safe) to 0 (at min_gap)."""
    d_safe = min_gap_m + time_gap_s * v_lead_mps
    if gap_m >= d_safe:
        return math.sqrt(v_lead_mps**2 + 2.0 * decel_mps2 * (gap_m - d_safe))
    return v_lead_mps * max(0.0, gap_m - min_gap_m) / max(d_safe - min_gap_m, 1e-6)


def _failed(n: int, status: str) -> MpcSolution:
    nan = math.nan
    return MpcSolution(u0=np.full(2, nan), x=np.full((n + 1, len(StateIndex)), nan), u=np.full((n, 2), nan),
                       cost=nan, success=False, iterations=0, solve_time_ms=0.0, status=status)


class MpcController(Controller):
    """MPC (+ potential fields) safety controller."""

    name = "mpc"

    def __init__(self, cfg: MpcConfig | None = None, vehicle: VehicleParams | None = None):
        super().__init__(vehicle)
        self.cfg = cfg or MpcConfig()
        self.problem = make_problem(self.cfg, self.vehicle)
        self.name = "mpc_pf" if self.cfg.potential_field.enabled else "mpc"
        self.reset()

    def reset(self) -> None:
        super().reset()
        self.problem.reset()
        self.u_prev = np.zeros(len(InputIndex))
        self.origin: np.ndarray | None = None
        self.yaw_unwrapped: float | None = None
        self.stop_served = False
        self.last_solution: MpcSolution | None = None
        self.plan: np.ndarray | None = None
        """(N, 2) inputs of the last usable solution, for the fallback"""
        self.plan_age = 0
        self.last_predicted: np.ndarray | None = None
        self._pass_problem = None

    # ---------------------------------------------------------------- helpers
    def _stop_sign_cap(self, p_stop: float, speed: float) -> tuple[float | None, bool]:
        """Section III-C: a stop junction slows the ego (and, if configured,
        stops it once). Returns (speed cap [m/s] or None, must-brake)."""
        t = self.cfg.traffic
        if p_stop <= t.stop_sign_threshold:
            self.stop_served = False
            return None, False
        if t.stop_sign_full_stop and not self.stop_served:
            if speed < t.stop_sign_stopped_mps:
                self.stop_served = True
            else:
                return 0.0, True
        return t.stop_sign_speed_mps, False

    def _weights(self, p_on_road: float) -> np.ndarray:
        w, t = self.cfg.weights, self.cfg.traffic
        scale = (p_on_road + 0.5) if t.on_road_modulation else 1.0
        out = np.zeros(NW)
        out[WeightIndex.PX] = out[WeightIndex.PY] = w.w_pos * scale  # eq. (8)
        out[WeightIndex.PHI] = w.w_yaw * scale  # eq. (8)
        out[WeightIndex.VX], out[WeightIndex.VY], out[WeightIndex.OMEGA] = w.w_vx, w.w_vy, w.w_omega
        out[WeightIndex.TERMINAL] = w.w_terminal
        out[WeightIndex.R_ACCEL], out[WeightIndex.R_STEER] = w.r_accel, w.r_steer
        out[WeightIndex.RD_ACCEL], out[WeightIndex.RD_STEER] = w.rd_accel, w.rd_steer
        return out

    # --------------------------------------------------------------- solving
    def _speed_bound(self, xref: np.ndarray) -> np.ndarray | None:
        """(N,) the speed bound of horizon steps 1..N (``reference.speed_bound``): the reference speed plus the
        margin, 0 where the reference stands; None when the switch is off."""
        ref = self.cfg.reference
        if not ref.speed_bound:
            return None
        v = xref[1:, StateIndex.VX]
        return np.where(v <= ref.speed_bound_stand_mps, 0.0, v + ref.speed_bound_margin_mps)

    def _solve(self, x0: np.ndarray, xref: np.ndarray, weights: np.ndarray, rows: np.ndarray, front: np.ndarray,
               accel_cap: float | None, shift: int) -> MpcSolution:
        """One solve; a solver exception or non-finite input is a failed solution."""
        n = self.cfg.horizon.steps
        args = (x0, self.u_prev, xref, weights, rows, front)
        if not all(np.isfinite(np.asarray(a, dtype=np.float64)).all() for a in args):
            return _failed(n, "NonFinite_Input")
        bound = self._speed_bound(xref)
        try:
            return self.problem.solve(x0, self.u_prev, xref, weights, rows, front, accel_max_mps2=accel_cap,
                                      shift=shift, warm_start=self.cfg.solver.warm_start,
                                      **({} if bound is None else {"speed_max_mps": bound}))
        except Exception as err:  # noqa: BLE001 - any solver error is handled by the fallback
            return _failed(n, f"Error({type(err).__name__}: {str(err)[:60]})")

    def _first_input(self, sol: MpcSolution, shift: int) -> tuple[float, float, str]:
        """(accel, steer, fallback): 'none' with a usable solution, 'shifted'
        when the previous usable solution still covers this step, 'brake'
        otherwise."""
        usable = sol.success and np.isfinite(sol.u).all() and np.isfinite(sol.x).all()
        if usable:
            self.plan, self.plan_age = sol.u.copy(), 0
            return float(sol.u0[InputIndex.ACCEL]), float(sol.u0[InputIndex.STEER]), "none"
        self.problem.reset()  # never warm-start from a failed solve
        if self.plan is not None and self.plan_age + shift < len(self.plan):
            self.plan_age += shift
            u = self.plan[self.plan_age]
            return float(u[InputIndex.ACCEL]), float(u[InputIndex.STEER]), "shifted"
        self.plan = None
        steer = float(self.u_prev[InputIndex.STEER]) if np.isfinite(self.u_prev).all() else 0.0
        return -self.cfg.solver.fallback_brake_mps2, steer, "brake"

    def _fallback_only(self, status: str, dt_s: float) -> Command:
        """A step without a solve (unusable input): the fallback alone."""
        shift = max(1, int(round(dt_s / self.cfg.horizon.dt_s)))
        sol = _failed(self.cfg.horizon.steps, status)
        accel, steer, fallback = self._first_input(sol, shift)
        veh = self.vehicle
        accel = float(np.clip(accel, veh.accel_min_mps2, veh.accel_max_mps2))
        steer = float(np.clip(steer, -veh.steer_max_rad, veh.steer_max_rad))
        self.u_prev = np.array([accel, steer])
        self._debug = {"solve_ms": 0.0, "iters": 0.0, "status": status, "solver_ok": 0.0, "fallback": fallback}
        return Command(accel=accel, steer=steer)

    def _solve_passing(self, x0, xref, weights, rows, front, accel_cap, ob_ego: Obstacle) -> MpcSolution | None:
        """A second start of the same NLP for a vehicle standing on the path:
        eq. (2)'s field is symmetric about an obstacle centred in the lane, so
        its gradient never says which side to take and a warm-started solve
        stays behind it. This solve starts from a swerve to the side of the
        obstacle with more room (left, the overtaking side, when it is
        centred); the controller keeps whichever local optimum has the lower
        cost of eq. (5), so the cost alone decides to pass or to wait (the
        other obstacles' fields, e.g. oncoming traffic, count in it)."""
        if not hasattr(self.problem, "clone"):
            return None
        if self._pass_problem is None:
            self._pass_problem = self.problem.clone()
        prob, n = self._pass_problem, self.cfg.horizon.steps
        side = -1.0 if ob_ego.y > 0.05 else 1.0
        # one sine period: turn out, then back to the route's heading (within the rate limits)
        steer = side * self.cfg.potential_field.pass_steer_rad * np.sin(2.0 * np.pi * np.arange(n) / n)
        U = np.zeros((n, 2))
        U[:, 1] = steer
        prob._warm = U.ravel().copy()
        bound = self._speed_bound(xref)
        sol = prob.solve(x0, self.u_prev, xref, weights, rows, front, accel_max_mps2=accel_cap, shift=0,
                         warm_start=True, **({} if bound is None else {"speed_max_mps": bound}))
        if not (sol.success and np.isfinite(sol.u).all() and np.isfinite(sol.x).all()):
            return None
        return sol

    # ------------------------------------------------------------------- step
    def step(self, plan: PlannerOutput, ego: EgoMeasurement, dt_s: float = CONTROL_DT_S) -> Command:
        """One control step: the plan into the map frame, the signals, the
        leader, the pass decision, the reference, the field, the solve and the
        command (or the fallback)."""
        if not (np.isfinite([ego.x, ego.y, ego.yaw, ego.speed, ego.vy, ego.omega]).all()
                and np.isfinite(plan.waypoints_m).all()):
            return self._fallback_only("NonFinite_Input", dt_s)
        p_on_road = float(np.clip(plan.p_on_road, 0.0, 1.0))
        speed = max(0.0, ego.speed)
        f = self._to_map(plan, ego)                           # 1. section III-C: the plan in the map frame
        sig = self._signals(plan, speed)                      # 2. red light, stop sign
        lead = self._leader(plan, f)                          # 3a. eq. (4): the obstacle on the path
        standing = self._pass_candidate(lead, f)              # 3b. the pass decision: a standing one, a free lane
        xref, v_ref = self._reference(plan, f, speed, sig, lead)  # 3. eq. (5)'s x_ref
        field = self._field(f, xref, p_on_road, standing, dt_s)   # 4-5. eq. (2)-(3), (7)-(8)
        sol, passing, shift = self._optimise(f, ego, speed, xref, field, lead, sig, standing, dt_s)  # 6. eq. (6)
        cmd, fallback = self._command(sol, f, sig, speed, shift)  # 7. the first input, else the fallback
        self._debug = {
            "solve_ms": sol.solve_time_ms, "iters": float(sol.iterations), "status": sol.status,
            "solver_ok": float(fallback == "none"), "fallback": fallback, "cost": sol.cost,
            "v_ref_mps": float(v_ref[min(1, self.cfg.horizon.steps)]), "red": float(sig.red),
            "stop_brake": float(sig.stop_brake), "obstacles": float(len(f.obstacles_rel)),
            "obstacles_in_field": float(len(field.relevant)), "front_gap_m": lead.gap_m,
            "follow_cap_mps": lead.follow_cap, "passing": passing,
            "field_x": field.near[0], "field_y": field.near[1], "field_v": field.near[2],
            "potential": float(field_value(np.zeros((1, 2)), field.rows, 0.0, self.cfg.potential_field.epsilon)[0])
            if len(field.rows) else 0.0,
        }
        return cmd

    def _to_map(self, plan: PlannerOutput, ego: EgoMeasurement) -> "_Frame":
        """Ego -> map frame (section III-C), centred on the ego so the solver
        sees small numbers (a translation only); the yaw unwrapped."""
        pf = self.cfg.potential_field
        pose = ego.pose
        origin = np.array([ego.x, ego.y])
        if self.origin is not None:
            self.problem.translate_warm_start(*(origin - self.origin))
        self.origin = origin
        yaw = ego.yaw if self.yaw_unwrapped is None else self.yaw_unwrapped + float(
            wrap_angle(ego.yaw - self.yaw_unwrapped))
        self.yaw_unwrapped = yaw
        waypoints_map = ego_to_map(plan.waypoints_m, pose) - origin
        obstacles_ego = plan.obstacles(pf.obstacle_threshold) if pf.enabled else []
        obstacles_map = [o.to_map(pose) for o in obstacles_ego]
        obstacles_rel = [Obstacle(o.x - origin[0], o.y - origin[1], o.yaw, o.length, o.width, o.speed, o.prob, o.cls)
                         for o in obstacles_map]
        return _Frame(pose, origin, yaw, waypoints_map, obstacles_ego, obstacles_rel)

    def _signals(self, plan: PlannerOutput, speed: float) -> "_Signals":
        """Red light -> brake with the throttle off; a stop junction -> slow
        down (and stop once)."""
        red = plan.p_red_light > self.cfg.traffic.red_light_threshold
        stop_cap, stop_brake = self._stop_sign_cap(plan.p_stop_sign, speed)
        return _Signals(red, stop_cap, stop_brake, 0.0 if red or stop_brake else None)

    def _leader(self, plan: PlannerOutput, f: "_Frame") -> "_Leader":
        """The obstacle on the ego's path: D_safety of the ACC term (eq. (4))
        and, behind a moving leader, a time-gap cap on the reference speed."""
        pf, veh = self.cfg.potential_field, self.vehicle
        front = np.zeros(OBSTACLE_PARAMS)  # only A (D_safety [m]) and GAIN (K_c, 0 = none) are used
        front[ObstacleParam.A] = 1e3
        gap_m, follow_cap, hit_ob = math.inf, math.inf, None
        if pf.enabled:
            hit = front_obstacle(f.obstacles_ego, plan.waypoints_m, pf.acc_corridor_half_width_m, pf.acc_range_m,
                                 veh.cog_to_front_m - 0.5)
            if hit is not None:
                hit_ob = ob_ego = hit[0]
                ob = f.obstacles_rel[f.obstacles_ego.index(ob_ego)]
                # D_safety: bumper-to-bumper euclidean distance now (the paper's simplification)
                gap_m = max(0.0, math.hypot(ob.x, ob.y) - 0.5 * (veh.length_m + ob.length))
                front[ObstacleParam.A] = gap_m
                front[ObstacleParam.GAIN] = pf.acc_gain_kc
                v_lead = ob_ego.speed * math.cos(ob_ego.yaw)  # along the ego's heading
                if pf.acc_follow and v_lead >= pf.acc_min_lead_speed_mps:
                    follow_cap = acc_follow_speed(gap_m, v_lead, pf.acc_min_gap_m, pf.acc_time_gap_s,
                                                  pf.acc_decel_mps2)
        return _Leader(front, gap_m, follow_cap, hit_ob)

    def _pass_candidate(self, lead: "_Leader", f: "_Frame") -> Obstacle | None:
        """The pass decision's first half: a standing obstacle ahead within
        ``pass_range_m`` whose next lane is free of moving traffic as far as
        the BEV map reaches (the solve decides the rest, ``_optimise``)."""
        pf = self.cfg.potential_field
        if not (pf.enabled and lead.gap_m < math.inf and abs(lead.obstacle.speed) < pf.pass_standing_mps
                and lead.gap_m < pf.pass_range_m):
            return None
        side = 1.0 if lead.obstacle.y <= 0.05 else -1.0
        lane = side * pf.pass_lane_offset_m
        busy = any(o is not lead.obstacle and o.speed >= pf.pass_standing_mps and o.x > -2.0
                   and abs(o.y - lane) < 0.5 * pf.pass_lane_offset_m + 0.5 * o.width for o in f.obstacles_ego)
        return None if busy else lead.obstacle

    def _reference(self, plan: PlannerOutput, f: "_Frame", speed: float, sig: "_Signals",
                   lead: "_Leader") -> tuple[np.ndarray, np.ndarray]:
        """Eq. (5)'s x_ref,k: a spline through the waypoints (with a path head,
        through its path points) at the waypoints' speeds, capped by the
        signals and the leader; (x_ref, v_ref)."""
        cfg = self.cfg
        n, h_dt = cfg.horizon.steps, cfg.horizon.dt_s
        wp_spline = PathSpline(np.vstack([np.zeros((1, 2)), f.waypoints_map]))
        spline = wp_spline
        if plan.path_m is not None and np.isfinite(plan.path_m).all() and len(plan.path_m):
            spline = PathSpline(np.vstack([np.zeros((1, 2)), ego_to_map(plan.path_m, f.pose) - f.origin]))
        t_k = np.arange(n + 1) * h_dt
        planned = plan.planned_speeds_mps()
        idx = np.minimum((t_k / plan.waypoint_dt_s).astype(int), len(planned) - 1)
        v_plan = np.minimum(planned[idx], cfg.reference.target_speed_mps)
        if wp_spline.length_m < cfg.reference.min_path_length_m:
            v_plan[:] = 0.0
        if sig.red or sig.stop_brake:
            v_plan[:] = 0.0
        elif sig.stop_cap is not None:
            v_plan = np.minimum(v_plan, sig.stop_cap)
        v_plan = np.minimum(v_plan, lead.follow_cap)
        v_ref = reference_speeds(speed, v_plan, h_dt, SpeedProfile(cfg.reference.ramp_accel_mps2,
                                                                   cfg.reference.ramp_decel_mps2))
        return build_reference(spline, np.zeros(2), f.yaw, v_ref, h_dt), v_ref

    def _field(self, f: "_Frame", xref: np.ndarray, p_on_road: float, standing: Obstacle | None,
               dt_s: float) -> "_Field":
        """Eq. (7)-(8): P(on road) scales K_o and the position / yaw weights;
        the obstacles that can meet the reference path (or the last predicted
        one) carry fields (eq. (2)-(3)); a passing start also weighs what is in
        the lane it would swerve into."""
        pf, veh, traffic = self.cfg.potential_field, self.vehicle, self.cfg.traffic
        n, h_dt = self.cfg.horizon.steps, self.cfg.horizon.dt_s
        weights = self._weights(p_on_road)
        times = np.arange(n + 1) * h_dt
        rear = veh.length_m - veh.cog_to_front_m
        obstacles_rel = f.obstacles_rel

        def gate(paths: list[np.ndarray]) -> list[Obstacle]:
            if not (pf.enabled and pf.relevance_gating and obstacles_rel):
                return list(obstacles_rel)
            keep = np.zeros(len(obstacles_rel), dtype=bool)
            for path_k in paths:
                keep |= np.array(relevant_obstacles(obstacles_rel, path_k, times, 0.5 * veh.width_m,
                                                    pf.relevance_clearance_m, (0.0, 0.0, f.yaw), rear))
            return [o for o, k in zip(obstacles_rel, keep) if k]

        ref_path = xref[:, [StateIndex.PX, StateIndex.PY, StateIndex.PHI]]
        gate_paths = [ref_path]
        if self.last_predicted is not None:  # where the last plan goes (e.g. past a standing car), same times
            prev = self.last_predicted - np.array([f.origin[0], f.origin[1], 0.0])
            k_sh = max(1, int(round(dt_s / h_dt)))
            prev = np.vstack([prev[k_sh:], np.repeat(prev[-1:], k_sh, axis=0)])
            gate_paths.append(prev)
        relevant = gate(gate_paths)
        rows = obstacle_rows(relevant, np.zeros(2), p_on_road, pf, traffic.on_road_modulation) \
            if pf.enabled and pf.max_obstacles else np.zeros((0, OBSTACLE_PARAMS))
        rows_pass = None
        if standing is not None and pf.pass_multistart and pf.max_obstacles:
            side = 1.0 if standing.y <= 0.05 else -1.0  # left of the obstacle unless it sits left
            shifted = ref_path.copy()
            shifted[:, 0] -= side * pf.pass_lane_offset_m * np.sin(ref_path[:, 2])
            shifted[:, 1] += side * pf.pass_lane_offset_m * np.cos(ref_path[:, 2])
            extra = [o for o in gate([shifted]) if not any(o is r for r in relevant)]
            rows_pass = obstacle_rows(relevant + extra, np.zeros(2), p_on_road, pf, traffic.on_road_modulation)
        near = (math.nan, math.nan, math.nan)
        if relevant:
            o = min(relevant, key=lambda o: math.hypot(o.x, o.y))
            c_, s_ = math.cos(f.yaw), math.sin(f.yaw)
            near = (c_ * o.x + s_ * o.y, -s_ * o.x + c_ * o.y, o.speed)  # ego frame
        return _Field(weights, relevant, rows, rows_pass, near)

    def _optimise(self, f: "_Frame", ego: EgoMeasurement, speed: float, xref: np.ndarray, field: "_Field",
                  lead: "_Leader", sig: "_Signals", standing: Obstacle | None,
                  dt_s: float) -> tuple[MpcSolution, float, int]:
        """Eq. (6), warm-started from the shifted previous solution; the pass
        decision's second half: with a standing obstacle to pass, a second
        start from a swerve (``_solve_passing``), kept when its cost is lower.
        Returns (solution, passing 0/1, shift)."""
        pf = self.cfg.potential_field
        x0 = np.zeros(len(StateIndex))
        x0[StateIndex.PHI], x0[StateIndex.VX] = f.yaw, speed
        x0[StateIndex.VY], x0[StateIndex.OMEGA] = ego.vy, ego.omega
        shift = max(1, int(round(dt_s / self.cfg.horizon.dt_s)))
        sol = self._solve(x0, xref, field.weights, field.rows, lead.front, sig.accel_cap, shift)
        passing = 0.0
        if pf.enabled and pf.pass_multistart and standing is not None and sol.success:
            alt = self._solve_passing(x0, xref, field.weights, field.rows_pass if field.rows_pass is not None
                                      else field.rows, lead.front, sig.accel_cap, standing)
            if alt is not None and alt.cost < sol.cost:
                sol, passing = alt, 1.0
                self.problem._warm = self._pass_problem._warm.copy()  # go on from the passing optimum
        self.last_solution = sol
        return sol, passing, shift

    def _command(self, sol: MpcSolution, f: "_Frame", sig: "_Signals", speed: float,
                 shift: int) -> tuple[Command, str]:
        """The first input of a usable solution, else the fallback (the shifted
        previous solution, else a controlled brake; never a NaN), with the
        signals' brakes and the vehicle's limits; (command, fallback)."""
        veh, traffic = self.vehicle, self.cfg.traffic
        accel, steer, fallback = self._first_input(sol, shift)
        if fallback == "none":  # map-frame predicted (px, py, phi), for the next step's gating
            self.last_predicted = sol.x[:, [StateIndex.PX, StateIndex.PY, StateIndex.PHI]] + np.array(
                [f.origin[0], f.origin[1], 0.0])
        else:
            self.last_predicted = None
        if sig.red:
            accel = min(accel, -traffic.red_light_brake_mps2 if speed > 0.05 else 0.0)
        if sig.stop_brake:
            accel = min(accel, -traffic.stop_sign_brake_mps2)
        accel = float(np.clip(accel, veh.accel_min_mps2, veh.accel_max_mps2))
        steer = float(np.clip(steer, -veh.steer_max_rad, veh.steer_max_rad))
        self.u_prev = np.array([accel, steer])
        return Command(accel=accel, steer=steer), fallback


class _Frame(NamedTuple):
    """One step's plan in the map frame, centred on the ego (``_to_map``)."""

    pose: Pose2D
    origin: np.ndarray
    yaw: float
    """the ego's yaw, unwrapped over the route [rad]"""
    waypoints_map: np.ndarray
    obstacles_ego: list
    obstacles_rel: list
    """the obstacles in the map frame relative to ``origin``"""


class _Signals(NamedTuple):
    red: bool
    stop_cap: float | None
    stop_brake: bool
    accel_cap: float | None
    """0 (no throttle) at a red light or a stop to make, else None"""


class _Leader(NamedTuple):
    front: np.ndarray
    """the ACC term's parameters (A = D_safety [m], GAIN = K_c)"""
    gap_m: float
    follow_cap: float
    obstacle: Obstacle | None


class _Field(NamedTuple):
    weights: np.ndarray
    relevant: list
    rows: np.ndarray
    rows_pass: np.ndarray | None
    near: tuple[float, float, float]
    """the nearest obstacle in the field, ego frame (x, y, speed)"""
