"""The expert: a privileged rule-based driver on ground truth. It follows
the route (pure pursuit), keeps its distance (car following), obeys lights
and stop signs, and yields to pedestrians, cyclists and crossing traffic.
It is the data-collection policy and the privileged row in every table."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..core.command import Command
from ..core.vehicle import VehicleParams
from ..world import geometry
from ..world.observation import PEDESTRIAN, VEHICLE, Observation
from .base import Agent
from .expert_settings import ExpertConfig


@dataclass
class ExpertIntent:
    """The expert's plan at one step (``ExpertAgent.intent``)."""

    path: np.ndarray
    """(N, 2) the polyline it steers along, map frame [m]: the route ahead, shifted sideways to pass or evade"""
    constraints: list
    """every speed constraint ahead (``_Constraint``: name, distance from the front bumper [m], target speed)"""
    steer_rad: float
    """this step's front-wheel angle [rad]"""
    v_des_mps: float
    """this step's desired speed [m/s]"""
    why: str
    """what binds it ('cruise', 'leader:ID', 'red_light:ID', ...)"""
    stop_m: float | None
    """distance to the stop that binds it, when one does [m]"""
    off_route: bool
    """it steers along ``path`` rather than the route (an offset is planned or held)"""
    brake_mps2: float = 0.0
    """the least deceleration that reaches the curves ahead at their speeds [m/s^2] (``user_net_curve_brake``;
    0 on the towns)"""


@dataclass
class _Constraint:
    name: str
    distance_m: float
    """distance from the front bumper to the point where speed must be target"""
    target_mps: float = 0.0
    actor: str = ""
    moving_mps: float = 0.0
    """how fast the point moves along the route (a leader's speed) [m/s]; only a rollout of the plan reads it"""


class ExpertAgent(Agent):
    name = "expert"

    def __init__(self, config: ExpertConfig | None = None, vehicle: VehicleParams | None = None):
        self.cfg = config or ExpertConfig()
        self.veh = vehicle or VehicleParams()
        self._stopped_at: dict[str, float] = {}
        self._still_since: float | None = None
        self._prev_yaw: dict[str, tuple[float, float]] = {}
        self._standing_since: dict[str, float] = {}
        self._last_speeds: dict[str, tuple[float, float]] = {}
        self._decels: dict[str, float] = {}
        self._offset_target = 0.0
        self._passing: str | None = None
        self._nudge: tuple[float, float] | None = None
        self._user_net = False
        """the route lies on a network a user brings (``ExpertConfig.user_net_limit_share``)"""
        self._path: np.ndarray | None = None
        self.last: dict = {}
        self.last_intent: ExpertIntent | None = None
        """the plan of the last ``act`` (data collection labels a frame with it)"""

    def reset(self, route, seed: int) -> None:
        self._prev_yaw = {}
        self._standing_since = {}
        self._last_speeds, self._decels = {}, {}
        self._offset_target = 0.0
        self._passing = None
        self._nudge = None
        self._stopped_at = {}
        self._still_since = None
        self._user_net = route is not None and getattr(getattr(route, "spec", None), "town", "") is None

    # ------------------------------------------------------------------
    def act(self, obs: Observation) -> Command:
        plan = self.last_intent = self.intent(obs)
        accel = self.accel_for(plan.v_des_mps, plan.stop_m, obs.ego.vx, plan.brake_mps2)
        self.last = {"v_des": round(plan.v_des_mps, 3), "reason": plan.why, "offset_m": round(self._offset_target, 2)}
        return Command(accel, plan.steer_rad)

    def intent(self, obs: Observation) -> "ExpertIntent":
        """What the expert means to do at this step (it updates the expert's own state, as ``act`` does; ``act``
        is this plus ``accel_for``): the path it steers along, every speed constraint ahead, and the steering,
        desired speed and reason of this step."""
        if obs.ego.vx < 0.1:
            self._still_since = obs.t if self._still_since is None else self._still_since
        else:
            self._still_since = None
        self._track_speeds(obs)
        self._path = self._lateral_plan(obs)
        steer = self._steer(obs)
        cons = self._constraints(obs)
        brake = 0.0
        if self._user_net:
            steer, more = self._steering_constraints(obs, steer)
            cons += more
            if self.cfg.user_net_curve_brake:
                v = obs.ego.vx
                brake = max([(v * v - c.target_mps ** 2) / (2.0 * max(c.distance_m, 0.5)) for c in cons
                             if c.name == "curve" and c.target_mps < v] + [0.0])
                brake = brake if brake >= self.cfg.user_net_curve_brake_min_mps2 else 0.0
        v_des, why, stop_d = self._binding(cons)
        return ExpertIntent(self._path, cons, steer, v_des, why, stop_d, abs(self._offset_target) + abs(
            obs.lateral_offset_m) > 0.05, brake)

    def accel_for(self, v_des: float, stop_d: float | None, v: float, brake_mps2: float = 0.0) -> float:
        """The expert's longitudinal command [m/s^2] for desired speed ``v_des`` at speed ``v``, braking to stand
        at ``stop_d`` ahead when the binding constraint is a stop, and by at least ``brake_mps2``."""
        if v_des < 0.05 and v < 0.5:
            return -4.0  # hold the brake while waiting
        accel = self.cfg.speed_gain * (v_des - v)
        if stop_d is not None and v > 0.1:  # the deceleration that stops us in time
            accel = min(accel, -v * v / (2.0 * max(stop_d, 0.2)))
        if brake_mps2 > 0.0:
            accel = min(accel, -brake_mps2)
        return min(max(accel, self.veh.accel_min_mps2), self.cfg.accel_max_mps2)

    def _waited_s(self, obs: Observation) -> float:
        return 0.0 if self._still_since is None else obs.t - self._still_since

    def debug_info(self) -> dict:
        return dict(self.last)

    # ----------------------------------------------------------- lateral
    def _steer(self, obs: Observation) -> float:
        ego, route = obs.ego, obs.route
        ld = max(self.cfg.lookahead_min_m, self.cfg.lookahead_gain_s * ego.vx)
        rear = np.array([ego.x - self.veh.lr_m * math.cos(ego.yaw), ego.y - self.veh.lr_m * math.sin(ego.yaw)])
        s_rear = obs.route_s - self.veh.cog_to_centre_m - self.veh.lr_m
        if self._path is not None and len(self._path) > 2 and abs(self._offset_target) + abs(obs.lateral_offset_m) > 0.05:
            s0 = float(route.s[route.index_at(obs.route_s)]) - 1.0  # route_ahead starts about here
            k = int(np.clip(round(s_rear + ld - s0), 0, len(self._path) - 1))
            target = self._path[k]
        else:
            target = route.points[route.index_at(s_rear + ld)]
        d = target - rear
        return _pursuit(float(d[0]), float(d[1]), ego.yaw, self.veh.wheelbase_m)

    # ------------------------------------------------------ longitudinal
    def _constraints(self, obs: Observation) -> list[_Constraint]:
        cfg = self.cfg
        v_free = min(cfg.cruise_mps, obs.speed_limit_mps)
        if self._user_net and cfg.user_net_limit_share > 0.0:  # keep the pace of SUMO's drivers
            v_stop = math.sqrt(2.0 * cfg.decel_mps2 * max(cfg.horizon_m - cfg.follow_gap_m, 0.0))
            v_free = max(v_free, min(cfg.user_net_limit_share * obs.speed_limit_mps, v_stop))
        cons = [_Constraint("cruise", 0.0, v_free)]
        cons += self._curve_constraints(obs)
        cons.append(_Constraint("route_end", obs.route_length_m - obs.route_s - obs.ego.length / 2.0))
        cons += self._sign_constraints(obs)
        cons += self._actor_constraints(obs)
        return cons

    def _binding(self, cons: list[_Constraint], travelled_m: float = 0.0, after_s: float = 0.0,
                 skip: tuple[str, ...] = ()) -> tuple[float, str, float | None]:
        """The desired speed, its reason and (for a stop) the distance to it, ``after_s`` from now with
        ``travelled_m`` more metres driven (a rollout of the plan): the constraints stay where they are now, a
        leader's moves on at its speed, and a curve point passed no longer binds; constraints named in ``skip``
        are left out."""
        best, why, stop_d = math.inf, "cruise", None
        for c in cons:
            if c.name in skip:
                continue
            if c.name == "cruise":
                d = c.distance_m
            elif travelled_m == 0.0 and after_s == 0.0:
                d = c.distance_m  # now: the expert's own command
            else:
                d = c.distance_m - travelled_m + c.moving_mps * after_s
                if c.name == "curve" and d < 0.0:
                    continue
            v = self._speed_for(c, d)
            if v < best:
                best, why = v, c.name + (f":{c.actor}" if c.actor else "")
                stop_d = d if c.target_mps == 0.0 else None
        return max(0.0, best), why, stop_d

    def _speed_for(self, c: _Constraint, distance_m: float | None = None) -> float:
        """Largest speed now from which target is reachable at distance d
        (default: the constraint's) with the planning deceleration."""
        d = max(0.0, c.distance_m if distance_m is None else distance_m)
        return math.sqrt(c.target_mps**2 + 2.0 * self.cfg.decel_mps2 * d) if d > 0 else c.target_mps

    def _curve_constraints(self, obs: Observation) -> list[_Constraint]:
        pts = obs.route_ahead[:: 3][: 15]  # every 3 m, 45 m ahead
        if len(pts) < 3:
            return []
        d1 = np.diff(pts, axis=0)
        h = np.arctan2(d1[:, 1], d1[:, 0])
        dh = np.abs(geometry.wrap_angle(np.diff(h)))
        kappa = dh / 3.0
        out = []
        for i, k in enumerate(kappa):
            if k > 1e-3:
                out.append(_Constraint("curve", 3.0 * (i + 1) - 2.0, math.sqrt(self.cfg.lat_accel_mps2 / k)))
        return out

    def _sign_constraints(self, obs: Observation) -> list[_Constraint]:
        cfg = self.cfg
        out = []
        v = obs.ego.vx
        for light in obs.lights:
            d = light.distance_m - cfg.stop_margin_m
            if light.distance_m < -0.5:
                continue
            if light.is_red or (light.is_yellow and d > v * v / (2 * 4.0)):
                out.append(_Constraint("red_light", d, 0.0, light.tls_id))
        for stop in obs.stops:
            if stop.distance_m < -0.5:
                continue
            t_stop = self._stopped_at.get(stop.junction_id)
            if t_stop is None:
                if stop.distance_m < cfg.stop_margin_m + 2.5 and v < 0.1:
                    self._stopped_at[stop.junction_id] = obs.t
                    t_stop = obs.t
            if t_stop is None or obs.t - t_stop < cfg.stop_hold_s:
                out.append(_Constraint("stop_sign", stop.distance_m - cfg.stop_margin_m, 0.0, stop.junction_id))
        return out

    def _actor_constraints(self, obs: Observation) -> list[_Constraint]:
        """Sweep the ego's box along the route ahead against each actor's box
        (now, and extrapolated at constant velocity for moving actors)."""
        cfg = self.cfg
        ego = obs.ego
        ahead = (self._path if self._path is not None else obs.route_ahead)[: int(cfg.horizon_m) + 1]
        out: list[_Constraint] = []
        junction = next((j for j in obs.junctions if j.exit_m > -ego.length), None)
        # minor link (give way), or a permissive green 'g' (turn across traffic)
        minor = junction is not None and junction.link_state in ("m", "s", "w", "=", "g")
        if len(ahead) >= 2 and obs.actors:
            sweep = _Sweep(ahead, ego.length, ego.width + 2 * cfg.corridor_margin_m)
            tight = _Sweep(ahead, ego.length, ego.width + 2 * cfg.standing_margin_m)
            for a in obs.actors:
                c = self._actor_constraint(obs, a, sweep if a.speed > 0.3 else tight, minor)
                if c is not None:
                    out.append(c)
        if minor and junction is not None and junction.entry_m > -1.0:
            out += self._junction_yield(obs, junction)
        return out

    def _actor_constraint(self, obs: Observation, a, sweep: "_Sweep", minor: bool) -> _Constraint | None:
        cfg = self.cfg
        ego = obs.ego
        moving = a.speed > 0.3
        times = cfg.predict_s if moving else (0.0,)
        omega = self._yaw_rate(obs.t, a)
        for t in times:
            px, py, pyaw = _ctrv(a.x, a.y, a.yaw, a.speed, omega, t)
            k = sweep.first_hit(px, py, pyaw, a.length, a.width)
            if k is None:
                continue
            if k == 0:
                along_ego = (px - ego.cx) * math.cos(ego.yaw) + (py - ego.cy) * math.sin(ego.yaw)
                # a vehicle beside or behind us: braking cannot help; a walker
                # anywhere ahead of our centre: stop for it
                if along_ego < (0.0 if a.cls != VEHICLE else ego.length / 2.0 - 0.3):
                    continue
            gap = max(0.0, sweep.s[k] - 1.0)
            rel = abs(geometry.wrap_angle(a.yaw - sweep.yaw[k]))
            if t == 0.0:
                if rel < math.radians(40):  # a leader: keep a speed-dependent gap
                    along = max(0.0, a.speed * math.cos(rel))
                    want = cfg.follow_gap_m + cfg.time_gap_s * along
                    return _Constraint("leader", gap - want + along**2 / (2 * cfg.decel_mps2), 0.0, a.id, along)
                return _Constraint("obstacle", gap - cfg.stop_margin_m, 0.0, a.id)
            if self._user_net and cfg.user_net_ignore_followers and a.cls == VEHICLE:
                back = (a.x - ego.cx) * math.cos(ego.yaw) + (a.y - ego.cy) * math.sin(ego.yaw)
                if back < -ego.length / 2.0 and abs(geometry.wrap_angle(a.yaw - ego.yaw)) < math.radians(90):
                    return None  # behind us and coming our way: it brakes for us; braking for it gets us hit
            crossing = math.radians(40) < rel < math.radians(140)
            if crossing and a.cls == VEHICLE and not minor and not a.lane_id.startswith(":"):
                dist = max(math.hypot(px - a.x, py - a.y) - a.length / 2.0, 0.5)
                need = a.speed * a.speed / (2.0 * dist)  # deceleration it needs to stop short of us
                if need < 4.5 and (need < 1.5 or self._decel(a) > 0.5 * need):
                    return None  # we have the right of way, and it is (or can still start) braking for us
            if rel < math.radians(40):
                return None  # moving the same way: the t=0 check handles it
            if gap / max(ego.vx, 1.0) < t + 2.0:  # we would meet it there
                return _Constraint("yield", gap - cfg.follow_gap_m, 0.0, a.id)
            return None
        return None

    def _steering_constraints(self, obs: Observation, steer: float) -> tuple[float, list[_Constraint]]:
        """On a user's network: the standing vehicles on the way pure pursuit drives from where the ego stands
        (``user_net_own_arc``): where it meets one, a shorter lookahead (tighter to the path) whose way is clear
        replaces it, else the expert stops short of the car; then the speed cap of the steering it keeps
        (``user_net_steer_lat_accel_mps2``). Returns (steering, constraints)."""
        cfg, ego = self.cfg, obs.ego
        out: list[_Constraint] = []
        reach = max(4.0, ego.vx * cfg.user_net_arc_s) + ego.length + 5.0  # the rollout's and the boxes' reach
        standing = [a for a in obs.actors if a.cls == VEHICLE and a.speed <= 0.3
                    and math.hypot(a.x - ego.cx, a.y - ego.cy) < reach]
        path = self._path if self._path is not None else obs.route_ahead
        if cfg.user_net_own_arc and standing and len(path) >= 2:
            ld = max(cfg.lookahead_min_m, cfg.lookahead_gain_s * ego.vx)
            hits = self._rollout_hits(ego, path, ld, standing)[0]
            if hits:
                for shorter in (ld - 1.0, ld - 2.0, ld - 3.0):
                    if shorter < 1.5:
                        break
                    alt_hits, alt_steer = self._rollout_hits(ego, path, shorter, standing)
                    if not alt_hits:
                        steer, hits = alt_steer, []
                        break
            for k, a in hits:
                # up to 0.5 m short: pure pursuit's way from a step on may turn clear
                out.append(_Constraint("arc_obstacle", max(0.0, k - 0.5), 0.0, a.id))
        kappa = math.tan(steer) / self.veh.wheelbase_m
        if cfg.user_net_steer_lat_accel_mps2 > 0.0 and abs(kappa) > 1e-4:
            cap = max(cfg.user_net_steer_min_mps, math.sqrt(cfg.user_net_steer_lat_accel_mps2 / abs(kappa)))
            out.append(_Constraint("steer", 0.0, cap))
        return steer, out

    def _rollout_hits(self, ego, path: np.ndarray, ld: float, actors: list) -> tuple[list, float]:
        """Pure pursuit of ``path`` with lookahead ``ld`` on a kinematic bicycle from where the ego stands, in
        0.5 m steps for ``user_net_arc_s`` at its speed (at least 4 m): (distance along it [m], actor) of each
        actor the ego's box meets on the way (one it touches already is left out: only a move apart helps
        there), and the first step's steering."""
        veh = self.veh
        wb, back = veh.wheelbase_m, veh.cog_to_centre_m + veh.lr_m  # rear axle -> box centre
        s_path = geometry.polyline_length(path)
        x, y, yaw = ego.x - veh.lr_m * math.cos(ego.yaw), ego.y - veh.lr_m * math.sin(ego.yaw), ego.yaw
        reach = max(4.0, ego.vx * self.cfg.user_net_arc_s)
        pts, first = [(x + back * math.cos(yaw), y + back * math.sin(yaw))], None
        for _ in range(int(reach / 0.5 + 0.5)):
            s_here = geometry.project(path, s_path, np.array([x, y]))[0]
            s_t = min(s_here + ld, float(s_path[-1]))
            tx, ty = float(np.interp(s_t, s_path, path[:, 0])), float(np.interp(s_t, s_path, path[:, 1]))
            st = max(-veh.steer_max_rad, min(veh.steer_max_rad, _pursuit(tx - x, ty - y, yaw, wb)))
            first = st if first is None else first
            yaw += 0.5 * math.tan(st) / wb
            x, y = x + 0.5 * math.cos(yaw), y + 0.5 * math.sin(yaw)
            pts.append((x + back * math.cos(yaw), y + back * math.sin(yaw)))
        way = _Sweep(np.array(pts), ego.length, ego.width + 2 * self.cfg.standing_margin_m)
        out = []
        for a in actors:
            k = way.first_hit(a.x, a.y, a.yaw, a.length, a.width)
            if k is not None and k > 0:
                out.append((float(way.s[k]), a))
        return out, 0.0 if first is None else first

    # ----------------------------------------------------- lateral plan
    def _lateral_plan(self, obs: Observation) -> np.ndarray:
        """Route ahead shifted sideways: to pass a vehicle standing in our
        lane (away from signals and junctions) through the opposite lane when
        it is free, or to move right for a vehicle coming at us in our lane."""
        cfg, ego = self.cfg, obs.ego
        ahead = obs.route_ahead
        if len(ahead) < 3:
            return ahead
        s_ahead = geometry.polyline_length(ahead)
        front = ego.length / 2.0
        lane_w = obs.lane_width_m or 3.3
        blockers, oncoming_near, opposite_busy = [], False, False
        for a in obs.actors:
            if a.cls == PEDESTRIAN:
                continue
            s_a, lat, seg = geometry.project(ahead, s_ahead, np.array([a.x, a.y]))
            if s_a <= 0.0:
                back = (a.x - ego.cx) * math.cos(ego.yaw) + (a.y - ego.cy) * math.sin(ego.yaw)
                side = -(a.x - ego.cx) * math.sin(ego.yaw) + (a.y - ego.cy) * math.cos(ego.yaw)
                if -30.0 < back and lane_w / 2.0 < side < 1.5 * lane_w and a.speed > 0.5:
                    opposite_busy = a.id  # coming up behind us on the left
                continue
            if s_a >= s_ahead[-1] - 1e-6:
                continue
            d = np.diff(ahead[seg:seg + 2], axis=0)[0]
            rel = abs(geometry.wrap_angle(a.yaw - math.atan2(d[1], d[0])))
            if a.speed < 0.5:
                self._standing_since.setdefault(a.id, obs.t)
            else:
                self._standing_since.pop(a.id, None)
            in_lane = abs(lat) < lane_w / 2.0
            if in_lane and a.speed < 0.5 and obs.t - self._standing_since[a.id] >= cfg.overtake_wait_s:
                blockers.append((s_a, a))
            if rel > math.radians(140) and a.speed > 0.5:
                if -lane_w / 2.0 - 0.5 < lat < lane_w / 2.0 + 0.3 + 0.5 * lane_w and s_a < 40.0:
                    oncoming_near = oncoming_near or lat < lane_w - a.width / 2.0 - 0.2 and s_a < 40.0
                if lat > 0.0 and s_a < cfg.overtake_clear_m:
                    opposite_busy = a.id
            elif lane_w / 2.0 < lat < 1.5 * lane_w and s_a < cfg.overtake_clear_m and a.speed > 0.5:
                opposite_busy = a.id  # someone overtaking or in the opposite lane
        target = 0.0
        blockers.sort(key=lambda b: b[0])
        signals = [l.distance_m for l in obs.lights] + [x.distance_m for x in obs.stops] + \
                  [j.entry_m for j in obs.junctions]
        if self._passing is not None:
            b = next((a for a in obs.actors if a.id == self._passing), None)
            d0 = ahead[min(1, len(ahead) - 1)] - ahead[0]
            heading = math.atan2(d0[1], d0[0])
            along = None if b is None else (b.x - ego.cx) * math.cos(heading) + (b.y - ego.cy) * math.sin(heading)
            if along is None or along < -(ego.length + b.length) / 2.0 - 4.0 or b.speed > 2.0:
                self._passing = None  # passed (or it drove off): back to our lane
            else:
                target = lane_w
        elif blockers and not opposite_busy and self._left_lane(obs) is not None:
            s_b, b = blockers[0]
            gap = s_b - front - b.length / 2.0
            # never pass a queue: something else standing just ahead of the blocker,
            # or a signal, stop line or junction shortly before or after it
            queued = any(0.0 < s - s_b < cfg.overtake_free_m for s, _ in blockers[1:]) or any(
                a.id != b.id and a.cls != PEDESTRIAN
                and 0.0 < (a.x - b.x) * math.cos(b.yaw) + (a.y - b.y) * math.sin(b.yaw) < cfg.overtake_free_m
                and abs(-(a.x - b.x) * math.sin(b.yaw) + (a.y - b.y) * math.cos(b.yaw)) < lane_w / 2.0
                for a in obs.actors)
            near_signal = any(-30.0 < d < gap + b.length + 50.0 for d in signals)
            if gap < 25.0 and not near_signal and not queued and not obs.in_junction:
                self._passing = b.id
                target = lane_w
        if oncoming_near and self._passing is None and self._single_carriageway(obs):
            target = -cfg.evade_offset_m
        nudge = self._nudge_for_deadlock(obs, ahead, s_ahead)
        if nudge is not None and self._passing is None:
            target = nudge
        self._offset_target = target
        self.last_plan = {"blockers": [b[1].id for b in blockers], "opposite_busy": opposite_busy,
                          "oncoming_near": oncoming_near}
        cur = obs.lateral_offset_m
        ramp = max(6.0 if (self._passing or nudge is not None) else 12.0, 1.5 * ego.vx)
        w = np.clip(s_ahead / ramp, 0.0, 1.0)
        w = w * w * (3 - 2 * w)
        offs = cur + (target - cur) * w
        seg = np.diff(ahead, axis=0)
        seg = np.vstack([seg, seg[-1:]])
        n = np.stack([-seg[:, 1], seg[:, 0]], axis=1) / np.maximum(np.hypot(seg[:, 0], seg[:, 1]), 1e-9)[:, None]
        return ahead + n * offs[:, None]

    @staticmethod
    def _left_lane(obs: Observation) -> str | None:
        """What lies left of our lane: 'same' (another lane our way), 'opposite'
        (a single carriageway: the oncoming lane), or None (don't go there)."""
        net = obs.network
        lane = net.lanes.get(obs.lane_id) if net is not None else None
        if lane is None or lane.internal:
            return None
        car = sorted(l.getIndex() for l in net.edge(lane.edge_id).getLanes() if l.allows("passenger"))
        if lane.index < car[-1]:
            return "same"
        return "opposite" if len(car) == 1 else None

    @classmethod
    def _single_carriageway(cls, obs: Observation) -> bool:
        return cls._left_lane(obs) == "opposite"

    def _nudge_for_deadlock(self, obs: Observation, ahead: np.ndarray, s_ahead: np.ndarray) -> float | None:
        """Both we and the actor in our swept path stand still inside a
        junction (each waiting for the other): edge past it sideways, by
        the smallest offset whose swept path clears it."""
        cfg, ego = self.cfg, obs.ego
        if self._nudge is not None and obs.t < self._nudge[1]:
            return self._nudge[0]
        self._nudge = None
        why = self.last.get("reason", "")
        merging = self._user_net and cfg.user_net_nudge_past_merging and why.startswith("leader:")
        if (not obs.in_junction or self._waited_s(obs) < cfg.deadlock_wait_s
                or not (why.startswith(("obstacle:", "arc_obstacle:")) or merging)):
            return None
        blocker = next((a for a in obs.actors if a.id == why.split(":", 1)[1]), None)
        if blocker is None or blocker.speed > 0.3:
            return None
        if why.startswith("leader:") and (blocker.lane_id == obs.lane_id or not blocker.lane_id.startswith(":")):
            return None  # a leader on our own lane, or past the junction: a queue, not a merge
        if blocker.cls == PEDESTRIAN and self._user_net and not cfg.user_net_nudge_past_walkers:
            return None  # it waits: a walker waiting for the ego gives up (world.yielding, walker_remove_s)
        seg = np.diff(ahead, axis=0)
        seg = np.vstack([seg, seg[-1:]])
        n = np.stack([-seg[:, 1], seg[:, 0]], axis=1) / np.maximum(np.hypot(seg[:, 0], seg[:, 1]), 1e-9)[:, None]
        for off in (0.5, -0.5, 1.0, -1.0, 1.5, -1.5, 2.0, -2.0, 2.5, -2.5, 3.0, -3.0):
            w = np.clip(s_ahead / 6.0, 0.0, 1.0)
            path = ahead + n * (obs.lateral_offset_m + (off - obs.lateral_offset_m) * w)[:, None]
            sweep = _Sweep(path[:25], ego.length, ego.width + 2 * cfg.standing_margin_m)
            if sweep.first_hit(blocker.x, blocker.y, blocker.yaw, blocker.length, blocker.width) is None:
                self._nudge = (off, obs.t + 8.0)
                return off
        return None

    def _decel(self, a) -> float:
        """Observed deceleration of an actor since the previous agent step [m/s^2]."""
        return self._decels.get(a.id, 0.0)

    def _track_speeds(self, obs: Observation) -> None:
        prev = self._last_speeds
        self._decels = {a.id: (prev[a.id][1] - a.speed) / max(obs.t - prev[a.id][0], 1e-3)
                        for a in obs.actors if a.id in prev}
        self._last_speeds = {a.id: (obs.t, a.speed) for a in obs.actors}

    def _yaw_rate(self, t: float, a) -> float:
        """Actor yaw rate from the previous observation (turning vehicles)."""
        prev = self._prev_yaw.get(a.id)
        self._prev_yaw[a.id] = (t, a.yaw)
        if prev is None or t - prev[0] <= 0 or t - prev[0] > 0.5:
            return 0.0
        w = float(geometry.wrap_angle(a.yaw - prev[1])) / (t - prev[0])
        return max(-0.8, min(0.8, w))

    def _junction_yield(self, obs: Observation, junction) -> list[_Constraint]:
        """On a minor link: wait at the entry while a foe vehicle is inside the
        junction or will arrive within yield_eta_s."""
        net = obs.network
        if net is None or junction.entry_m > 25.0:
            return []
        centre = net.junction_shape(junction.junction_id).mean(axis=0)
        radius = float(np.max(np.hypot(*(net.junction_shape(junction.junction_id) - centre).T)))
        my_lane = obs.lane_id
        mine = net.link_of(junction.via_lane) if self._user_net and self.cfg.user_net_link_foes else None
        feeders = net.approach_links(junction.junction_id, 40.0) if mine is not None else {}
        for a in obs.actors:
            if a.cls != VEHICLE and a.cls != "bicycle":
                continue
            d = math.hypot(a.x - centre[0], a.y - centre[1]) - radius
            if a.lane_id == my_lane:
                continue
            inside = a.lane_id.startswith(":" + junction.junction_id + "_")
            if mine is not None and not self._link_foe(net, junction.junction_id, mine[1], a.lane_id, inside,
                                                       feeders):
                continue
            to_centre = math.atan2(centre[1] - a.y, centre[0] - a.x)
            approaching = abs(geometry.wrap_angle(to_centre - a.yaw)) < math.radians(60)
            if a.speed < 0.3 and self._waited_s(obs) > 2.0:
                continue  # a standing foe is giving way to us (the swept-box check still guards contact)
            if junction.entry_m < -0.5 and not inside:
                continue  # we are committed: past our line, only foes already inside count
            if junction.link_state == "w" and not inside:
                continue  # all-way stop: foes arriving must stop too; first come, first go
            if inside or (approaching and d < 40.0 and d / max(a.speed, 0.1) < self.cfg.yield_eta_s):
                return [_Constraint("give_way", junction.entry_m - self.cfg.stop_margin_m, 0.0, a.id)]
        return []


    @staticmethod
    def _link_foe(net, junction_id: str, mine: int, lane_id: str, inside: bool, feeders: dict) -> bool:
        """SUMO's right of way for a vehicle on ``lane_id`` against our link ``mine``: inside the junction, its
        link crosses or merges with ours; before it, a link it may take there is one ours waits for."""
        if inside:
            link = net.link_of(lane_id)
            return link is None or net.are_foes(junction_id, mine, link[1])
        return any(net.must_yield(junction_id, mine, k) for k in feeders.get(lane_id, ()))


class _Sweep:
    """The ego's box placed at each route point ahead (route frame)."""

    def __init__(self, pts: np.ndarray, length: float, width: float):
        self.pts = pts
        self.s = geometry.polyline_length(pts)
        d = np.diff(pts, axis=0)
        yaw = np.arctan2(d[:, 1], d[:, 0])
        self.yaw = np.append(yaw, yaw[-1])
        self.length, self.width = length, width
        self.reach = math.hypot(length, width) / 2.0

    def first_hit(self, x: float, y: float, yaw: float, length: float, width: float) -> int | None:
        near = np.hypot(self.pts[:, 0] - x, self.pts[:, 1] - y) < self.reach + math.hypot(length, width) / 2.0
        idx = np.nonzero(near)[0]
        if len(idx) == 0:
            return None
        theirs = geometry.box_corners(x, y, yaw, length, width)
        for k in idx:
            mine = geometry.box_corners(self.pts[k, 0], self.pts[k, 1], self.yaw[k], self.length, self.width)
            if geometry.boxes_overlap(mine, theirs):
                return int(k)
        return None


def _pursuit(dx: float, dy: float, yaw: float, wheelbase_m: float) -> float:
    """Pure pursuit's front-wheel angle [rad] towards a target (dx, dy) from the rear axle at heading ``yaw``."""
    alpha = math.atan2(dy, dx) - yaw
    return float(math.atan2(2.0 * wheelbase_m * math.sin(alpha), max(math.hypot(dx, dy), 1.0)))


def _ctrv(x: float, y: float, yaw: float, v: float, w: float, t: float) -> tuple[float, float, float]:
    """Constant turn rate and velocity extrapolation."""
    if abs(w) < 1e-3:
        return x + v * t * math.cos(yaw), y + v * t * math.sin(yaw), yaw
    yaw_t = yaw + w * t
    return x + v / w * (math.sin(yaw_t) - math.sin(yaw)), y - v / w * (math.cos(yaw_t) - math.cos(yaw)), yaw_t
