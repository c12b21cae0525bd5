"""The oracle agents: a planner on ground truth (no network) + each controller
preset. Their planner is the expert's own plan (``agents.expert_plan``: the
``oracle-*`` rows, a perfect network) or the rule-based oracle adapter of this
module, optionally degraded (the ``rules-oracle-*`` rows and the corner cases).

The rule-based adapter:

Waypoints follow ``obs.route_ahead`` at a speed profile that respects red
lights, stop signs (one full stop each) and actors on the route (a simple
"stop behind it, plus its speed times a headway" rule); the BEV map holds
``obs.actors``; P(red) comes from lights within ``red_light_range_m``,
P(stop) from stop signs within ``stop_sign_range_m``, P(junction) from
``obs.in_junction``.

Degradation (seeded): position / yaw noise, missed objects, ghost objects,
and the anomalous trajectory of the paper's case 1 (first waypoint 4 m
ahead, the trajectory skewed towards the nearest vehicle)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import SimpleNamespace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..core.command import Command
from ..core.schema import build_dataclass, setting as _f
from .plugins import any_controller
from ..core.vehicle import VehicleParams
from ..core.errors import ConfigError
from ..core.planner_output import BEV_X_MAX_M, WAYPOINT_COUNT, WAYPOINT_DT_S, Obstacle, PlannerOutput, Pose2D, encode_obstacles, map_to_ego, wrap_angle
from .base import Planner, PlannerAgent, settings_of
from .expert_plan import ExpertPlanner

if TYPE_CHECKING:  # pragma: no cover
    from ..world.observation import Observation
    from ..world.route import PlannedRoute


# --------------------------------------------------------------- settings
@dataclass(frozen=True)
class OracleConfig:
    """How the oracle plans (all ground truth)."""

    target_speed_mps: float = _f(6.0, lo=0.0, lo_open=True)
    """cruise speed, capped by the speed limit [m/s]"""
    accel_mps2: float = _f(2.0, lo=0.0, lo_open=True)
    """planned acceleration [m/s^2]"""
    decel_mps2: float = _f(2.5, lo=0.0, lo_open=True)
    """planned comfortable deceleration towards stop points [m/s^2]"""
    stop_margin_m: float = _f(1.0, lo=0.0)
    """front bumper stops this far before a stop line [m]"""
    follow_gap_m: float = _f(3.0, lo=0.0)
    """bumper gap kept behind an actor on the route [m]"""
    follow_headway_s: float = _f(1.0, lo=0.0)
    """plus the actor's speed along the route times this [s]"""
    path_half_width_m: float = _f(1.6, lo=0.0)
    """an actor whose box reaches within this of the route centreline is on the route
    (ego half width plus a margin) [m]"""
    lookahead_m: float = _f(40.0, lo=1.0)
    """how far along the route actors and signals are considered [m]"""
    red_light_range_m: float = _f(15.0, lo=0.0)
    """P(red) = 1 for a red (or stoppable yellow) light this close [m]"""
    stop_sign_range_m: float = _f(10.0, lo=0.0)
    """P(stop sign) = 1 for a stop line this close [m]"""
    stop_served_mps: float = _f(0.1, lo=0.0)
    """a stop sign is served ("cleared", P(stop sign) back to 0) once the ego
    has stood still (speed below this) while the sign was visible, i.e. its
    line within ``stop_sign_range_m`` ahead [m/s]"""
    standing_mps: float = _f(0.5, lo=0.0)
    """an actor slower than this stands [m/s]"""
    standing_wait_s: float = _f(3.0, lo=0.0)
    """a vehicle standing alone in the route this long is not planned around:
    the waypoints go on along the route and the controller decides to stop
    behind it or to pass it [s]"""
    queue_free_m: float = _f(40.0, lo=0.0)
    """... alone: nothing else within this far ahead of it in its lane [m]"""
    signal_clear_m: float = _f(30.0, lo=0.0)
    """... and no signal, stop line or junction entry from this far before the
    standing vehicle (and 50 m past it): a vehicle waiting there is queued,
    and the plan waits behind it [m]"""


@dataclass(frozen=True)
class DegradeConfig:
    """Seeded corruption of the oracle's output (all off by default)."""

    position_noise_m: float = _f(0.0, lo=0.0)
    """std of the noise on object centres [m]"""
    yaw_noise_rad: float = _f(0.0, lo=0.0)
    """std of the noise on object headings [rad]"""
    waypoint_noise_m: float = _f(0.0, lo=0.0)
    """std of the noise on each waypoint [m]"""
    drop_rate: float = _f(0.0, lo=0.0, hi=1.0)
    """probability that an object is missed at a step"""
    ghost_rate: float = _f(0.0, lo=0.0)
    """mean number of ghost objects per step (Poisson)"""
    anomalous_trajectory: bool = _f(False)
    """the paper's case 1 whenever a vehicle is near ahead"""
    anomaly_first_waypoint_m: float = _f(4.0, lo=0.0)
    """case 1: the first waypoint lies this far ahead [m]"""
    anomaly_skew_rad: float = _f(1.05, lo=0.0, hi=math.pi / 2)
    """case 1: the trajectory turns by this towards the nearest vehicle's side [rad]"""
    anomaly_range_m: float = _f(12.0, lo=0.0)
    """case 1: only vehicles this close ahead trigger it [m]"""


def _config(cls: type, data: dict | None, source: str) -> Any:
    if data is None:
        return cls()
    if not isinstance(data, dict):
        raise ConfigError(source, None, f"expected a table of settings, got {type(data).__name__}")
    return build_dataclass(cls, data, source)


# ----------------------------------------------------------- case 1 anomaly
def anomalous_waypoints(waypoints_m: np.ndarray, obstacles_ego: list[Obstacle], first_m: float = 4.0,
                        skew_rad: float = 1.05, range_m: float = 12.0, side: float | None = None) -> np.ndarray:
    """The paper's case 1: the first waypoint is ``first_m`` ahead and the
    trajectory leaves at ``skew_rad`` towards the side of the nearest vehicle
    ahead (ego frame; ``side`` = +1 left / -1 right overrides the side).
    Unchanged when no vehicle is within ``range_m``."""
    ahead = [o for o in obstacles_ego if o.cls == "vehicle" and o.x > 0.0 and math.hypot(o.x, o.y) < range_m]
    if not ahead:
        return waypoints_m
    target = min(ahead, key=lambda o: math.hypot(o.x, o.y))
    if side is None:
        side = 1.0 if target.y >= 0.0 else -1.0
    angle = math.copysign(skew_rad, side)
    wp = np.asarray(waypoints_m, dtype=np.float64)
    step = max(float(np.mean(np.hypot(*np.diff(np.vstack([np.zeros((1, 2)), wp]), axis=0).T))), 0.5)
    s = first_m + step * np.arange(len(wp))
    return np.stack([s * math.cos(angle), s * math.sin(angle)], axis=1)


class AnomalyLatch:
    """Keeps case 1's side fixed while the same episode of it lasts (the
    nearest vehicle's side flips as the ego turns towards it)."""

    def __init__(self) -> None:
        self.side: float | None = None

    def __call__(self, waypoints_m: np.ndarray, obstacles_ego: list[Obstacle], first_m: float = 4.0,
                 skew_rad: float = 1.05, range_m: float = 12.0) -> np.ndarray:
        ahead = [o for o in obstacles_ego if o.cls == "vehicle" and o.x > 0.0 and math.hypot(o.x, o.y) < range_m]
        if not ahead:
            self.side = None
            return waypoints_m
        if self.side is None:
            target = min(ahead, key=lambda o: math.hypot(o.x, o.y))
            self.side = 1.0 if target.y >= 0.0 else -1.0
        return anomalous_waypoints(waypoints_m, obstacles_ego, first_m, skew_rad, range_m, self.side)


# ---------------------------------------------------------------- adapter
def box_distance(points: np.ndarray, ob: Obstacle) -> np.ndarray:
    """(M,) distance [m] from each of (M, 2) points to the box of ``ob``
    (same frame; 0 inside it)."""
    c, s = math.cos(ob.yaw), math.sin(ob.yaw)
    ex, ey = points[:, 0] - ob.x, points[:, 1] - ob.y
    dx = np.maximum(np.abs(c * ex + s * ey) - 0.5 * ob.length, 0.0)
    dy = np.maximum(np.abs(-s * ex + c * ey) - 0.5 * ob.width, 0.0)
    return np.hypot(dx, dy)


class OracleAdapter(Planner):
    """Observation (ground truth) -> PlannerOutput: the oracle's planner."""

    def __init__(self, cfg: OracleConfig | None = None, degrade: DegradeConfig | None = None,
                 vehicle: VehicleParams | None = None, seed: int = 0):
        self.cfg = cfg or OracleConfig()
        self.degrade = degrade or DegradeConfig()
        self.vehicle = vehicle or VehicleParams()
        self.reset(seed=seed)

    def reset(self, route: "PlannedRoute | None" = None, seed: int = 0) -> None:
        self.rng = np.random.default_rng(seed)
        self.stops_served: set[str] = set()
        self.standing_since: dict[str, float] = {}
        self.anomaly = AnomalyLatch()
        self.stop_kinds: list[str] = []
        self.limit = ""
        """what limits the planned speed at the last plan ('' = cruise)"""
        self.limit_actor: tuple | None = None
        """(id, ego x, ego y, speed) of the actor that limits it, if one does"""
        self.stop_actors: dict[int, tuple] = {}

    # ------------------------------------------------------------ pieces
    @staticmethod
    def _path_ahead(obs: "Observation", pose: Pose2D) -> np.ndarray:
        pts = np.asarray(obs.route_ahead, dtype=np.float64).reshape(-1, 2)
        if len(pts) == 0:
            return np.zeros((1, 2))
        ego = map_to_ego(pts, pose)
        i = int(np.argmin(np.hypot(*ego.T)))
        ego = ego[i:]
        return ego[1:] if len(ego) > 1 and ego[0, 0] < 0.0 else ego

    def _stop_points(self, obs: "Observation", path: np.ndarray, s: np.ndarray, speed: float) -> list[float]:
        """Arc lengths [m] (from the centre of mass) where it must stand still
        (``self.stop_kinds`` names each: route_end, red_light, stop_sign, actor)."""
        c, front = self.cfg, self.vehicle.cog_to_front_m
        stops = [float(s[-1])]  # end of the route
        kinds = ["route_end"]
        self.stop_actors: dict[int, tuple] = {}
        for light in obs.lights:
            stoppable = light.is_yellow and speed**2 / (2 * c.decel_mps2) < light.distance_m - c.stop_margin_m
            if (light.is_red or stoppable) and light.distance_m < c.lookahead_m:
                stops.append(light.distance_m - c.stop_margin_m)
                kinds.append("red_light")
        present = {st.junction_id for st in obs.stops}
        self.stops_served &= present
        for st in obs.stops:
            if st.junction_id in self.stops_served or st.distance_m > c.lookahead_m:
                continue
            if speed < c.stop_served_mps and st.distance_m <= c.stop_sign_range_m:
                self.stops_served.add(st.junction_id)  # stopped at it while it was visible: cleared
                continue
            stops.append(st.distance_m - c.stop_margin_m)
            kinds.append("stop_sign")
        pose = Pose2D(obs.ego.x, obs.ego.y, obs.ego.yaw)
        on_route = []
        for actor in obs.actors:
            ob = Obstacle(actor.x, actor.y, actor.yaw, actor.length, actor.width, actor.speed).to_ego(pose)
            if ob.x <= 0.0 or math.hypot(ob.x, ob.y) > c.lookahead_m:
                continue
            gap = box_distance(path, ob)
            i = int(np.argmin(gap))
            if gap[i] > c.path_half_width_m:  # its box stays clear of the ego's corridor
                continue
            seg = path[min(i + 1, len(path) - 1)] - path[max(i - 1, 0)]
            rel = ob.yaw - math.atan2(seg[1], seg[0]) if np.hypot(*seg) > 1e-9 else ob.yaw
            along_half = 0.5 * (ob.length * abs(math.cos(rel)) + ob.width * abs(math.sin(rel)))
            on_route.append((float(s[i]), along_half, rel, actor, ob))
        signals = [l.distance_m for l in obs.lights] + [x.distance_m for x in obs.stops] + \
                  [j.entry_m for j in obs.junctions]
        for s_i, along_half, rel, actor, ob in on_route:
            if self._stands_alone(obs, actor, s_i, along_half, on_route, signals):
                continue  # the planner's waypoints go on; the controller decides
            v_along = max(0.0, ob.speed * math.cos(rel))
            stops.append(s_i - along_half - front - c.follow_gap_m + v_along * c.follow_headway_s)
            kinds.append(f"actor:{actor.cls}")
            self.stop_actors[len(kinds) - 1] = (actor.id, ob.x, ob.y, actor.speed)
        self.stop_kinds = kinds
        return stops

    def _track_standing(self, obs: "Observation") -> None:
        c = self.cfg
        seen = {}
        for a in obs.actors:
            if a.speed < c.standing_mps:
                seen[a.id] = self.standing_since.get(a.id, obs.t)
        self.standing_since = seen

    def _stands_alone(self, obs: "Observation", actor, s_i: float, along_half: float, on_route: list,
                      signals: list[float]) -> bool:
        """A vehicle standing (for ``standing_wait_s``) in the route, not in a
        queue and not waiting at a signal, stop line or junction: a parked or
        broken-down car (the blocked_lane event). An expert-trained planner's
        waypoints go on along the route past it (the expert passes it); the
        controller decides whether to stop behind it or to go around."""
        c = self.cfg
        if actor.cls != "vehicle" or obs.in_junction:
            return False
        since = self.standing_since.get(actor.id)
        if since is None or obs.t - since < c.standing_wait_s:
            return False
        if any(0.0 < s2 - s_i < c.queue_free_m for s2, *_ in on_route if s2 != s_i):
            return False  # something else in the route just beyond it: a queue
        gap = s_i - along_half - self.vehicle.cog_to_front_m
        if any(-c.signal_clear_m < d < gap + 2 * along_half + 50.0 for d in signals):
            return False
        return True

    def _waypoints(self, obs: "Observation", pose: Pose2D) -> np.ndarray:
        c = self.cfg
        path = self._path_ahead(obs, pose)
        path = np.vstack([np.zeros((1, 2)), path]) if np.hypot(*path[0]) > 1e-6 else path
        s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])
        speed = max(0.0, obs.ego.vx)
        stops = self._stop_points(obs, path, s, speed)
        v_cruise = min(c.target_speed_mps, obs.speed_limit_mps) if obs.speed_limit_mps > 0 else c.target_speed_mps

        def v_allowed(x: float) -> float:
            v = v_cruise
            for st in stops:
                v = min(v, math.sqrt(2.0 * c.decel_mps2 * max(0.0, st - x)))
            return v

        # what limits the planned speed now (for the agent's reason)
        limits = [math.sqrt(2.0 * c.decel_mps2 * max(0.0, st)) for st in stops]
        k = int(np.argmin(limits)) if limits else -1
        self.limit = self.stop_kinds[k] if k >= 0 and limits[k] < v_cruise else ""
        self.limit_actor = self.stop_actors.get(k) if self.limit else None

        dt, sub = 0.1, int(round(WAYPOINT_DT_S / 0.1))
        pos, v, s_wp = 0.0, speed, []
        for _ in range(WAYPOINT_COUNT):
            for _ in range(sub):
                v = min(v_allowed(pos), v + c.accel_mps2 * dt)
                pos += v * dt
            s_wp.append(pos)
        s_wp = np.minimum(np.array(s_wp), s[-1])
        return np.stack([np.interp(s_wp, s, path[:, 0]), np.interp(s_wp, s, path[:, 1])], axis=1)

    def _obstacles(self, obs: "Observation", pose: Pose2D) -> list[Obstacle]:
        d, rng = self.degrade, self.rng
        out = []
        for a in obs.actors:
            if d.drop_rate > 0.0 and rng.random() < d.drop_rate:
                continue
            ob = Obstacle(a.x, a.y, a.yaw, a.length, a.width, a.speed, 1.0, a.cls).to_ego(pose)
            if d.position_noise_m > 0.0 or d.yaw_noise_rad > 0.0:
                dx, dy = rng.normal(0.0, d.position_noise_m, 2) if d.position_noise_m > 0 else (0.0, 0.0)
                dyaw = rng.normal(0.0, d.yaw_noise_rad) if d.yaw_noise_rad > 0 else 0.0
                ob = Obstacle(ob.x + dx, ob.y + dy, float(wrap_angle(ob.yaw + dyaw)), ob.length, ob.width,
                              ob.speed, ob.prob, ob.cls)
            out.append(ob)
        for _ in range(rng.poisson(d.ghost_rate) if d.ghost_rate > 0.0 else 0):
            ped = rng.random() < 0.3
            out.append(Obstacle(float(rng.uniform(0.0, BEV_X_MAX_M)), float(rng.uniform(-6.0, 6.0)),
                                float(rng.uniform(-math.pi, math.pi)), 0.6 if ped else 4.5, 0.6 if ped else 1.9,
                                0.0, 1.0, "pedestrian" if ped else "vehicle"))
        return out

    # -------------------------------------------------------------- plan
    def plan(self, obs: "Observation") -> PlannerOutput:
        c, d = self.cfg, self.degrade
        pose = Pose2D(obs.ego.x, obs.ego.y, obs.ego.yaw)
        self._track_standing(obs)
        obstacles = self._obstacles(obs, pose)
        wp = self._waypoints(obs, pose)
        if d.waypoint_noise_m > 0.0:
            wp = wp + self.rng.normal(0.0, d.waypoint_noise_m, wp.shape)
        if d.anomalous_trajectory:
            wp = self.anomaly(wp, obstacles, d.anomaly_first_waypoint_m, d.anomaly_skew_rad, d.anomaly_range_m)
        speed = max(0.0, obs.ego.vx)
        p_red = 0.0
        for light in obs.lights:
            stoppable = light.is_yellow and speed**2 / (2 * c.decel_mps2) < light.distance_m - c.stop_margin_m
            if (light.is_red or stoppable) and light.distance_m <= c.red_light_range_m:
                p_red = 1.0
        p_stop = 1.0 if any(st.distance_m <= c.stop_sign_range_m and st.junction_id not in self.stops_served
                            for st in obs.stops) else 0.0
        return PlannerOutput(waypoints_m=wp, bev=encode_obstacles(obstacles), p_red_light=p_red,
                             p_stop_sign=p_stop, p_junction=1.0 if obs.in_junction else 0.0)


# ----------------------------------------------------------------- agents
DEFAULT_PRESET = "mpc_pf"
"""the controller behind the oracle when none is named (the paper's)"""


PLANNERS = ("expert", "rules")
"""the oracle's planners: the expert's own plan (``agents.expert_plan``, a perfect network: the ``oracle-*``
rows) or the rule-based adapter of this module (``OracleAdapter``: the ``rules-oracle-*`` rows and the corner
cases' degradations)"""


class OracleAgent(PlannerAgent):
    """Oracle perception (ground truth -> PlannerOutput) + a controller preset.
    The registry's ``oracle-*`` rows are this class with their preset and the
    expert's plan (``planner="expert"``: ``expert_plan.ExpertPlanner``), its
    ``rules-oracle-*`` rows the rule-based ``OracleAdapter``
    (``planner="rules"``).

    kwargs: ``preset`` (name in control/presets, a TOML path or a plug-in
    spec), ``planner`` (``PLANNERS``), ``degrade`` (dict of ``DegradeConfig``
    fields) and ``oracle`` (dict of ``OracleConfig`` fields) for the rules
    planner, ``vehicle`` (``VehicleParams``)."""

    name = "oracle"
    default_controller = DEFAULT_PRESET

    def __init__(self, preset: str | Path | None = None, degrade: dict | None = None, oracle: dict | None = None,
                 vehicle: VehicleParams | None = None, planner: str = "expert"):
        self.vehicle = vehicle or VehicleParams()
        if planner not in PLANNERS:
            raise ConfigError("planner", None, f"must be one of {list(PLANNERS)}, got {planner!r}")
        controller = any_controller(preset or DEFAULT_PRESET, self.vehicle)
        if planner == "expert":
            if degrade or oracle:
                raise ConfigError("degrade" if degrade else "oracle", None,
                                  "settings of the rule-based oracle planner (planner='rules', the rules-oracle-* agents), "
                                  "not of the expert's plan")
            self.adapter = ExpertPlanner(vehicle=self.vehicle)
        else:
            self.adapter = OracleAdapter(_config(OracleConfig, oracle, "oracle"),
                                         _config(DegradeConfig, degrade, "degrade"), self.vehicle)
        super().__init__(self.adapter, controller)
        self._speed = 0.0

    def config(self) -> dict:
        """The adapter's settings, the controller's and the vehicle's."""
        return settings_of(SimpleNamespace(adapter=self.adapter, controller=self.controller, vehicle=self.vehicle))

    def act(self, obs: "Observation") -> Command:
        self._speed = obs.ego.vx
        return super().act(obs)

    def debug_info(self) -> dict:
        """The controller's diagnostics (``PlannerAgent.debug_info``), the
        plan's probabilities, and ``reason``: why the ego stands or brakes
        ('fallback:brake', 'red_light', 'stop_sign', 'actor:vehicle', ...,
        'controller' when the plan says go; '' while moving freely)."""
        info = super().debug_info()  # the controller's diagnostics, asked once per step
        reason = ""
        if info.get("fallback", "none") != "none":
            reason = f"fallback:{info['fallback']}"
        if self.last_plan is not None:
            p = self.last_plan
            planned = float(p.planned_speeds_mps()[1])
            info.update({"p_red_light": p.p_red_light, "p_stop_sign": p.p_stop_sign, "p_junction": p.p_junction,
                         "objects": float(len(p.obstacles())), "planned_speed_mps": planned,
                         "plan_limit": self.adapter.limit})
            if self.adapter.limit_actor is not None:
                aid, ax, ay, av = self.adapter.limit_actor
                info.update({"plan_actor": aid, "plan_actor_x": ax, "plan_actor_y": ay, "plan_actor_v": av})
            if not reason and self._speed < 0.5:
                reason = self.adapter.limit or ("controller" if planned > 1.0 else "planner")
        info.update(self.nan_guard_info())
        info["reason"] = reason
        return info
