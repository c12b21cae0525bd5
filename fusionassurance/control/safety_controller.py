"""The physics-informed safety controller (section III-B and III-C): the
planner's output, transformed into the map frame, drives the MPC of
eq. (5)-(6) with the potential fields of eq. (2)-(4); P(red light),
P(stop sign) and P(on road) act as in section III-C (eq. (7)-(8)).

With ``potential_field.enabled = false`` (preset ``mpc``) it is the plain
MPC of the paper's ablation."""

from __future__ import annotations

import math

import numpy as np

from ..core.planner_output import Obstacle, PlannerOutput, ego_to_map, wrap_angle
from .base import CONTROL_DT_S, Controller, EgoMeasurement
from ..core.command import Command
from .config import MpcConfig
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
    def _solve(self, x0: np.ndarray, xref: np.ndarray, weights: np.ndarray, rows: np.ndarray, front: np.ndarray,
               accel_cap: float | None, shift: int) -> MpcSolution:
        """One solve; a solver exception or non-finite input is a failed solution."""
        n = self.cfg.horizon.steps
        args = (x0, self.u_prev, xref, weights, rows, front)
        if not all(np.isfinite(np.asarray(a, dtype=np.float64)).all() for a in args):
            return _failed(n, "NonFinite_Input")
        try:
            return self.problem.solve(x0, self.u_prev, xref, weights, rows, front, accel_max_mps2=accel_cap,
                                      shift=shift, warm_start=self.cfg.solver.warm_start)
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
        sol = prob.solve(x0, self.u_prev, xref, weights, rows, front, accel_max_mps2=accel_cap, shift=0,
                         warm_start=True)
        if not (sol.success and np.isfinite(sol.u).all() and np.isfinite(sol.x).all()):
            return None
        return sol

    # ------------------------------------------------------------------- step
    def step(self, plan: PlannerOutput, ego: EgoMeasurement, dt_s: float = CONTROL_DT_S) -> Command:
        cfg, veh = self.cfg, self.vehicle
        n, h_dt = cfg.horizon.steps, cfg.horizon.dt_s
        if not (np.isfinite([ego.x, ego.y, ego.yaw, ego.speed, ego.vy, ego.omega]).all()
                and np.isfinite(plan.waypoints_m).all()):
            return self._fallback_only("NonFinite_Input", dt_s)
        pf, traffic = cfg.potential_field, cfg.traffic
        p_on_road = float(np.clip(plan.p_on_road, 0.0, 1.0))
        speed = max(0.0, ego.speed)

        # 1. ego -> map frame (section III-C), then centre on the ego so the
        #    solver sees small numbers (a translation only)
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

        # 2. traffic signals: red light -> brake with throttle disabled; stop
        #    junction -> slow down (and stop once)
        red = plan.p_red_light > traffic.red_light_threshold
        stop_cap, stop_brake = self._stop_sign_cap(plan.p_stop_sign, speed)
        accel_cap = 0.0 if red or stop_brake else None

        # 3a. the obstacle on the ego's path: D_safety of the ACC term (eq. (4)) and,
        #     behind a moving leader, a time-gap cap on the reference speed
        front = np.zeros(OBSTACLE_PARAMS)  # only A (D_safety [m]) and GAIN (K_c, 0 = none) are used
        front[ObstacleParam.A] = 1e3
        gap_m, follow_cap = math.inf, math.inf
        if pf.enabled:
            hit = front_obstacle(obstacles_ego, plan.waypoints_m, pf.acc_corridor_half_width_m, pf.acc_range_m,
                                 veh.cog_to_front_m - 0.5)
            if hit is not None:
                ob_ego = hit[0]
                ob = obstacles_rel[obstacles_ego.index(ob_ego)]
                # D_safety: bumper-to-bumper euclidean distance now (the paper's simplification)
                gap_m = max(0.0, math.hypot(ob.x, ob.y) - 0.5 * (veh.length_m + ob.length))
                front[ObstacleParam.A] = gap_m
                front[ObstacleParam.GAIN] = pf.acc_gain_kc
                v_lead = ob_ego.speed * math.cos(ob_ego.yaw)  # along the ego's heading
                if pf.acc_follow and v_lead >= pf.acc_min_lead_speed_mps:
                    follow_cap = acc_follow_speed(gap_m, v_lead, pf.acc_min_gap_m, pf.acc_time_gap_s,
                                                  pf.acc_decel_mps2)

        standing_front = None
        if pf.enabled and gap_m < math.inf and abs(hit[0].speed) < pf.pass_standing_mps and gap_m < pf.pass_range_m:
            side = 1.0 if hit[0].y <= 0.05 else -1.0
            lane = side * pf.pass_lane_offset_m
            # the next lane must be free of moving traffic as far as the BEV map reaches
            busy = any(o is not hit[0] and o.speed >= pf.pass_standing_mps and o.x > -2.0
                       and abs(o.y - lane) < 0.5 * pf.pass_lane_offset_m + 0.5 * o.width for o in obstacles_ego)
            if not busy:
                standing_front = hit[0]
        # 3. reference trajectory: spline through the waypoints (eq. (5)'s x_ref,k); with a
        #    path head, through its path points, at the waypoints' speeds
        wp_spline = PathSpline(np.vstack([np.zeros((1, 2)), waypoints_map]))
        spline = wp_spline
        if plan.path_m is not None and np.isfinite(plan.path_m).all() and len(plan.path_m):
            spline = PathSpline(np.vstack([np.zeros((1, 2)), ego_to_map(plan.path_m, pose) - origin]))
        t_k = np.arange(n + 1) * h_dt
        planned = plan.planned_speeds_mps()
        idx = np.minimum((t_k / plan.waypoint_dt_s).astype(int), len(planned) - 1)
        v_plan = np.minimum(planned[idx], cfg.reference.target_speed_mps)
        if wp_spline.length_m < cfg.reference.min_path_length_m:
            v_plan[:] = 0.0
        if red or stop_brake:
            v_plan[:] = 0.0
        elif stop_cap is not None:
            v_plan = np.minimum(v_plan, stop_cap)
        v_plan = np.minimum(v_plan, follow_cap)
        v_ref = reference_speeds(speed, v_plan, h_dt, SpeedProfile(cfg.reference.ramp_accel_mps2,
                                                                   cfg.reference.ramp_decel_mps2))
        xref = build_reference(spline, np.zeros(2), yaw, v_ref, h_dt)

        # 4. eq. (7)-(8): P(on road) scales K_o and the position/yaw weights
        weights = self._weights(p_on_road)
        relevant = obstacles_rel
        times = np.arange(n + 1) * h_dt
        rear = veh.length_m - veh.cog_to_front_m

        def gate(paths: list[np.ndarray]) -> list[Obstacle]:
            if not (pf.enabled and pf.relevance_gating and obstacles_rel):
                return list(obstacles_rel)
            keep = np.zeros(len(obstacles_rel), dtype=bool)
            for path_k in paths:
                keep |= np.array(relevant_obstacles(obstacles_rel, path_k, times, 0.5 * veh.width_m,
                                                    pf.relevance_clearance_m, (0.0, 0.0, yaw), rear))
            return [o for o, k in zip(obstacles_rel, keep) if k]

        ref_path = xref[:, [StateIndex.PX, StateIndex.PY, StateIndex.PHI]]
        gate_paths = [ref_path]
        if self.last_predicted is not None:  # where the last plan goes (e.g. past a standing car), same times
            prev = self.last_predicted - np.array([origin[0], origin[1], 0.0])
            k_sh = max(1, int(round(dt_s / h_dt)))
            prev = np.vstack([prev[k_sh:], np.repeat(prev[-1:], k_sh, axis=0)])
            gate_paths.append(prev)
        relevant = gate(gate_paths)
        rows = obstacle_rows(relevant, np.zeros(2), p_on_road, pf, traffic.on_road_modulation) \
            if pf.enabled and pf.max_obstacles else np.zeros((0, OBSTACLE_PARAMS))
        rows_pass = None
        if standing_front is not None and pf.pass_multistart and pf.max_obstacles:
            # the passing start also weighs whatever is in the lane it would swerve into
            side = 1.0 if standing_front.y <= 0.05 else -1.0  # left of the obstacle unless it sits left
            shifted = ref_path.copy()
            shifted[:, 0] -= side * pf.pass_lane_offset_m * np.sin(ref_path[:, 2])
            shifted[:, 1] += side * pf.pass_lane_offset_m * np.cos(ref_path[:, 2])
            extra = [o for o in gate([shifted]) if not any(o is r for r in relevant)]
            rows_pass = obstacle_rows(relevant + extra, np.zeros(2), p_on_road, pf, traffic.on_road_modulation)

        near_field = (math.nan, math.nan, math.nan)
        if relevant:
            o = min(relevant, key=lambda o: math.hypot(o.x, o.y))
            c_, s_ = math.cos(yaw), math.sin(yaw)
            near_field = (c_ * o.x + s_ * o.y, -s_ * o.x + c_ * o.y, o.speed)  # ego frame
        # 6. solve eq. (6), warm-started from the shifted previous solution
        x0 = np.zeros(len(StateIndex))
        x0[StateIndex.PHI], x0[StateIndex.VX] = yaw, speed
        x0[StateIndex.VY], x0[StateIndex.OMEGA] = ego.vy, ego.omega
        shift = max(1, int(round(dt_s / h_dt)))
        sol = self._solve(x0, xref, weights, rows, front, accel_cap, shift)
        passing = 0.0
        if pf.enabled and pf.pass_multistart and standing_front is not None and sol.success:
            alt = self._solve_passing(x0, xref, weights, rows_pass if rows_pass is not None else rows, front,
                                      accel_cap, standing_front)
            if alt is not None and alt.cost < sol.cost:
                sol, passing = alt, 1.0
                self.problem._warm = self._pass_problem._warm.copy()  # go on from the passing optimum
        self.last_solution = sol

        # 7. command = first input of a usable solution, else the shifted
        #    previous solution, else a controlled brake (never a NaN)
        accel, steer, fallback = self._first_input(sol, shift)
        if fallback == "none":  # map-frame predicted (px, py, phi), for the next step's gating
            self.last_predicted = sol.x[:, [StateIndex.PX, StateIndex.PY, StateIndex.PHI]] + np.array(
                [origin[0], origin[1], 0.0])
        else:
            self.last_predicted = None
        if red:
            accel = min(accel, -traffic.red_light_brake_mps2 if speed > 0.05 else 0.0)
        if stop_brake:
            accel = min(accel, -traffic.stop_sign_brake_mps2)
        accel = float(np.clip(accel, veh.accel_min_mps2, veh.accel_max_mps2))
        steer = float(np.clip(steer, -veh.steer_max_rad, veh.steer_max_rad))
        self.u_prev = np.array([accel, steer])
        self._debug = {
            "solve_ms": sol.solve_time_ms, "iters": float(sol.iterations), "status": sol.status,
            "solver_ok": float(fallback == "none"), "fallback": fallback, "cost": sol.cost,
            "v_ref_mps": float(v_ref[min(1, n)]), "red": float(red),
            "stop_brake": float(stop_brake), "obstacles": float(len(obstacles_rel)),
            "obstacles_in_field": float(len(relevant)), "front_gap_m": gap_m,
            "follow_cap_mps": follow_cap, "passing": passing,
            "field_x": near_field[0], "field_y": near_field[1], "field_v": near_field[2],
            "potential": float(field_value(np.zeros((1, 2)), rows, 0.0, pf.epsilon)[0]) if len(rows) else 0.0,
        }
        return Command(accel=accel, steer=steer)
