"""Closed-loop safety and comfort figures beside the leaderboard score, as
nuPlan reports them (nuplan-devkit, nuplan/planning/metrics/evaluation_
metrics/common): time_to_collision_within_bound, the closest approach to
the other road users, drivable_area_compliance, ego_is_comfortable and
its within-bound dynamics metrics, progress. Pure numpy functions plus one
small accumulator.

What follows nuPlan and where it departs:

* TTC (time_to_collision_within_bound.py). Only while the ego moves
  (speed > ttc_stopped_speed_mps, nuPlan's 5e-3 m/s). Candidates: actors
  whose centre lies within 30 deg of the ego's heading seen from the ego's
  reference point (nuPlan's is_agent_ahead; nuPlan measures from the rear
  axle, we from the centre of mass the plant reports), and, while the ego
  is in a junction or not within common or connected lanes, also those not
  behind it (< 150 deg). Of those only the relevant ones count: the ego box
  stretched along its heading over the horizon at its speed must overlap
  the actor's box stretched the same way (the ego's projected path). Each
  relevant actor and the ego are then moved at constant velocity along
  their headings and the first contact within ttc_horizon_s (3 s) is the
  TTC; we solve the contact time exactly where nuPlan steps in 0.1 s.
  Actors the ego has touched are left out from then on (nuPlan removes
  collided tracks), and the sample of a new collision the ego is at fault
  for has TTC 0 (nuPlan's timestamps_at_fault_collisions). The route's
  figure is the minimum; within bound when every sample is > 0.95 s.
* Collisions and fault (no_ego_at_fault_collisions.py): a new overlap of
  the boxes with an actor not touched before; with the ego stopped
  (<= stopped_speed_mps) it is not the ego's fault; with the actor stopped,
  or hit with the ego's front bumper, it is; an actor behind (> 150 deg)
  that runs into the ego is not; a lateral contact is when the ego is not
  within common or connected lanes.
* Closest approach: nuPlan has no such metric; ours is the smallest gap
  between the ego's box and the box of an actor the ego never touched on
  the route (touching actors are collisions, counted as such: nuplan_
  collisions here and the infractions of the score). Before, any contact
  made it 0 and it said nothing beyond "there was a collision".
* Drivable area (drivable_area_compliance.py): compliant while no corner of
  the ego's box is 0.3 m or more outside the drivable area, which is the
  car lanes (junction lanes included) and the junction polygons
  (lanes.DrivableIndex): nuPlan's DRIVABLE_AREA layer holds the
  intersections, and a turn that cuts across a junction is on the road.
* Comfort (ego_is_comfortable.py and the ego_lon/lat_acceleration,
  ego_lon_jerk, ego_jerk, ego_yaw_rate, ego_yaw_acceleration metrics,
  state_extractors.py): every metric within its bound at every sample of
  the route (WithinBoundMetricBase), each a Savitzky-Golay-filtered signal:
  accelerations smoothed over ~0.9 s (nuPlan 8 samples; we use 9, an odd
  window does not shift the signal by half a sample), jerks as the
  derivative over 1.5 s (15 samples) of the smoothed accelerations, yaw
  rate and yaw acceleration as the first and second derivative over 5
  samples of the unwrapped heading. nuPlan reads the acceleration off the
  state; we derive it from the speed trace, so a car standing on its brake
  has zero acceleration (the plant's applied acceleration stays at the
  brake command while standing, and jumped at every restart). Before, jerk
  came from a 5-sample derivative of a 5-sample derivative of the speed:
  at 10 Hz the ordinary first-order lag of the brakes read as 6-12 m/s^3,
  so not one route of any agent, the expert included, was comfortable.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..world import geometry
from ..world.observation import Actor, EgoState
from .lanes import drivable_index_of
from .settings import MetricBounds




# ---------------------------------------------------------------- boxes
def _point_segment_dist(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(..., P, 2) points vs (..., S, 2) segments a->b: distances (..., P, S)."""
    ab = b[..., None, :, :] - a[..., None, :, :]
    ap = p[..., :, None, :] - a[..., None, :, :]
    t = np.clip((ap * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-12), 0.0, 1.0)
    return np.linalg.norm(ap - t[..., None] * ab, axis=-1)


def box_gap(a: np.ndarray, b: np.ndarray) -> float:
    """Distance between two convex quads (4, 2); 0 when they overlap."""
    return float(box_gaps(a, b[None])[0])


def box_gaps(a: np.ndarray, bs: np.ndarray) -> np.ndarray:
    """Distances from quad a (4, 2) to quads bs (N, 4, 2); 0 for overlaps."""
    if not len(bs):
        return np.zeros(0)
    a_n = np.broadcast_to(a, bs.shape)
    ra, rb = np.roll(a_n, -1, axis=1), np.roll(bs, -1, axis=1)
    d = np.minimum(_point_segment_dist(a_n, bs, rb).min(axis=(1, 2)), _point_segment_dist(bs, a_n, ra).min(axis=(1, 2)))
    return np.where(_overlap(a, bs), 0.0, d)


def _axes(corners: np.ndarray) -> np.ndarray:
    """(..., 2, 2) unit normals of the two edge directions of quads (..., 4, 2)."""
    e = np.stack([corners[..., 1, :] - corners[..., 0, :], corners[..., 2, :] - corners[..., 1, :]], axis=-2)
    return e / np.maximum(np.linalg.norm(e, axis=-1, keepdims=True), 1e-12)


def _overlap(a: np.ndarray, bs: np.ndarray) -> np.ndarray:
    lo, hi = _contact_interval(a, bs, np.zeros((len(bs), 2)), 0.0)
    return lo <= hi


def _contact_interval(a: np.ndarray, bs: np.ndarray, rel_v: np.ndarray, horizon_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Times [lo, hi] within [0, horizon] during which quad a (4, 2) and quads
    bs (N, 4, 2) moving at rel_v (N, 2) relative to a overlap: separating-axis
    test with projections linear in time (exact for translating boxes)."""
    n = len(bs)
    axes = np.concatenate([np.broadcast_to(_axes(a), (n, 2, 2)), _axes(bs)], axis=1)  # (N, 4, 2)
    pa = np.einsum("pk,nak->nap", a, axes)  # (N, 4 axes, 4 pts)
    pb = np.einsum("npk,nak->nap", bs, axes)
    a_min, a_max = pa.min(-1), pa.max(-1)
    b_min, b_max = pb.min(-1), pb.max(-1)
    c = np.einsum("nk,nak->na", rel_v, axes)  # (N, 4)
    # overlap on an axis: b_min + c t <= a_max and b_max + c t >= a_min
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (a_max - b_min) / c
        t2 = (a_min - b_max) / c
    moving = np.abs(c) > 1e-9
    lo = np.where(moving, np.minimum(t1, t2), np.where((b_min <= a_max) & (b_max >= a_min), -np.inf, np.inf))
    hi = np.where(moving, np.maximum(t1, t2), np.where((b_min <= a_max) & (b_max >= a_min), np.inf, -np.inf))
    return np.maximum(lo.max(axis=1), 0.0), np.minimum(hi.min(axis=1), horizon_s)


def _relative_angle(x: float, y: float, yaw: float, px: np.ndarray, py: np.ndarray) -> np.ndarray:
    """Angles [rad, 0..pi] between the heading yaw at (x, y) and the
    directions to the points (nuPlan's get_agent_relative_angle)."""
    dx, dy = np.asarray(px, dtype=np.float64) - x, np.asarray(py, dtype=np.float64) - y
    n = np.maximum(np.hypot(dx, dy), 1e-9)
    return np.arccos(np.clip((dx * math.cos(yaw) + dy * math.sin(yaw)) / n, -1.0, 1.0))


def _corners(rows: np.ndarray) -> np.ndarray:
    """(N, 4, 2) corners of the boxes rows (x, y, yaw, length, width, ...), in
    geometry.box_corners' order (front left, rear left, rear right, front right)."""
    c, s = np.cos(rows[:, 2:3]), np.sin(rows[:, 2:3])
    hl, hw = rows[:, 3:4] / 2.0, rows[:, 4:5] / 2.0
    lx = np.concatenate([hl, -hl, -hl, hl], axis=1)
    ly = np.concatenate([hw, hw, -hw, -hw], axis=1)
    return np.stack([rows[:, 0:1] + lx * c - ly * s, rows[:, 1:2] + lx * s + ly * c], axis=-1)


def _stretched(rows: np.ndarray, horizon_s: float) -> np.ndarray:
    """(N, 4, 2) boxes of rows (x, y, yaw, length, width, speed) swept along
    their headings at their speeds over the horizon (nuPlan's elongated boxes)."""
    d = rows[:, 5] * horizon_s
    out = rows[:, :5].copy()
    out[:, 0] += 0.5 * d * np.cos(rows[:, 2])
    out[:, 1] += 0.5 * d * np.sin(rows[:, 2])
    out[:, 3] += np.abs(d)
    return _corners(out)


def _rows(actors: list[Actor]) -> np.ndarray:
    return np.array([[a.x, a.y, a.yaw, a.length, a.width, a.speed] for a in actors],
                    dtype=np.float64).reshape(-1, 6)


def _ttc(ego: EgoState, xs: np.ndarray, horizon_s: float, lateral: bool, b: MetricBounds) -> tuple[float, int]:
    """time_to_collision_with on rows (x, y, yaw, length, width, speed): (TTC, row index or -1)"""
    v = ego.speed
    if not len(xs) or v <= b.ttc_stopped_speed_mps or horizon_s <= 0.0:
        return math.inf, -1
    ang = _relative_angle(ego.x, ego.y, ego.yaw, xs[:, 0], xs[:, 1])
    keep = ang < math.radians(b.ahead_angle_deg)
    if lateral:
        keep |= ang <= math.radians(b.behind_angle_deg)
    # nothing further than both can travel in the horizon can be reached
    reach = ((v + np.abs(xs[:, 5])) * horizon_s + math.hypot(ego.length, ego.width) / 2.0
             + np.hypot(xs[:, 3], xs[:, 4]) / 2.0)
    keep &= np.hypot(xs[:, 0] - ego.cx, xs[:, 1] - ego.cy) <= reach
    if not keep.any():
        return math.inf, -1
    idx = np.nonzero(keep)[0]
    me = np.array([[ego.cx, ego.cy, ego.yaw, ego.length, ego.width, v]])
    relevant = _overlap(_stretched(me, horizon_s)[0], _stretched(xs[idx], horizon_s))
    if not relevant.any():
        return math.inf, -1
    idx = idx[relevant]
    sel = xs[idx]
    v_e = v * np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
    rel_v = sel[:, 5:6] * np.stack([np.cos(sel[:, 2]), np.sin(sel[:, 2])], axis=1) - v_e
    lo, hi = _contact_interval(_corners(me)[0], _corners(sel), rel_v, horizon_s)
    hit = (lo <= hi) & (lo < horizon_s)
    if not hit.any():
        return math.inf, -1
    k = int(np.argmin(np.where(hit, lo, np.inf)))
    return float(lo[k]), int(idx[k])


def time_to_collision_with(ego: EgoState, actors: list[Actor], horizon_s: float = 3.0, lateral: bool = False,
                           bounds: MetricBounds | None = None) -> tuple[float, str]:
    """(TTC [s], actor id) of the ego against the actors in its projected
    path, nuPlan's way (module docstring): actors ahead (within
    ahead_angle_deg of the heading; with ``lateral`` also those beside,
    not beyond behind_angle_deg) whose swept boxes overlap the ego's swept
    box over the horizon, then the first contact when all move at constant
    velocity along their headings; (inf, "") if none within horizon_s or
    the ego stands. An actor already overlapping the ego gives 0."""
    ttc, k = _ttc(ego, _rows(actors), horizon_s, lateral, bounds or MetricBounds())
    return ttc, (actors[k].id if k >= 0 else "")


def time_to_collision(ego: EgoState, actors: list[Actor], horizon_s: float = 3.0, lateral: bool = False,
                      bounds: MetricBounds | None = None) -> float:
    """TTC [s] of time_to_collision_with (inf if none)."""
    return time_to_collision_with(ego, actors, horizon_s, lateral, bounds)[0]


def collision_type(ego: EgoState, actor: Actor, bounds: MetricBounds | None = None) -> str:
    """nuPlan's classification of a collision (no_ego_at_fault_collisions.
    _get_collision_type): stopped_ego, stopped_track, active_rear,
    active_front (the actor's box meets the ego's front bumper) or
    active_lateral."""
    b = bounds or MetricBounds()
    if ego.speed <= b.stopped_speed_mps:
        return "stopped_ego"
    if abs(actor.speed) <= b.stopped_speed_mps:
        return "stopped_track"
    if _relative_angle(ego.x, ego.y, ego.yaw, actor.x, actor.y) > math.radians(b.behind_angle_deg):
        return "active_rear"
    mine = geometry.box_corners(ego.cx, ego.cy, ego.yaw, ego.length, ego.width)
    back = 1e-3 * np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
    bumper = np.stack([mine[0], mine[0] - back, mine[3] - back, mine[3]])  # the front edge, 1 mm deep
    if _overlap(bumper, geometry.box_corners(actor.x, actor.y, actor.yaw, actor.length, actor.width)[None])[0]:
        return "active_front"
    return "active_lateral"


def at_fault(kind: str, ego_in_one_lane: bool) -> bool:
    """nuPlan's classify_at_fault_collisions: front and stopped-track
    collisions, and lateral ones while the ego is in multiple lanes or off
    the drivable area."""
    return kind in ("active_front", "stopped_track") or (kind == "active_lateral" and not ego_in_one_lane)


# --------------------------------------------------------- accumulator
@dataclass
class SafetyMetrics:
    """Running figures over a route, updated at agent steps (10 Hz).

    ``update(t, ego, actors, car_lanes)``: car_lanes is the car-lane
    LaneIndex of lanes.indices_for(network) (what the monitor holds); the
    drivable area with the junction polygons (lanes.DrivableIndex) is found
    from it, or given as ``drivable`` here or to update. A car-lane index
    that is not from indices_for is used as it is (its edge_gap; no
    junction polygons, no lane-membership test)."""

    bounds: MetricBounds = field(default_factory=MetricBounds)
    drivable: object = None
    """a lanes.DrivableIndex; found from car_lanes when None"""
    min_ttc_s: float = math.inf
    min_ttc_t: float | None = None
    min_ttc_actor: str = ""
    min_distance_m: float = math.inf
    """closest approach to an actor not touched so far (as_dict: never touched on the route)"""
    min_distance_actor: str = ""
    max_drivable_violation_m: float = 0.0
    drivable_violation_t: float | None = None
    samples: int = 0
    moving_samples: int = 0
    collisions: list[dict] = field(default_factory=list)
    """new contacts: t, actor, class, nuPlan type, at_fault"""
    _closest: dict = field(default_factory=dict, init=False, repr=False)
    """actor id -> (smallest gap [m], t)"""
    _lanes_seen: object = field(default=None, init=False, repr=False)
    _found: object = field(default=None, init=False, repr=False)
    _touched: set = field(default_factory=set, init=False, repr=False)
    _box_key: tuple = field(default=(), init=False, repr=False)
    _box_answer: tuple = field(default=(0.0, True, False), init=False, repr=False)

    def _drivable_for(self, car_lanes):
        if self.drivable is not None or car_lanes is None:
            return self.drivable
        if self._lanes_seen is not car_lanes:
            self._lanes_seen = car_lanes
            self._found = drivable_index_of(car_lanes)
        return self._found

    def update(self, t: float, ego: EgoState, actors: list[Actor], car_lanes=None, drivable=None) -> None:
        self.samples += 1
        b = self.bounds
        area = drivable if drivable is not None else self._drivable_for(car_lanes)
        mine = geometry.box_corners(ego.cx, ego.cy, ego.yaw, ego.length, ego.width)
        one_lane, in_junction = True, False
        if area is not None:
            key = (id(area), round(ego.cx, 3), round(ego.cy, 3), round(ego.yaw, 4))
            if self._box_key != key:  # the same answer while the ego stands
                self._box_key, self._box_answer = key, area.box_query(mine, (ego.cx, ego.cy))
            worst, one_lane, in_junction = self._box_answer
        elif car_lanes is not None:
            worst = max(car_lanes.edge_gap(float(x), float(y)) for x, y in mine)
        else:
            worst = 0.0
        if worst > self.max_drivable_violation_m:
            self.max_drivable_violation_m, self.drivable_violation_t = worst, round(t, 3)
        if ego.speed > b.ttc_stopped_speed_mps:
            self.moving_samples += 1
        touched = self._touched
        rows = _rows(actors)
        free = np.array([a.id not in touched for a in actors], dtype=bool)
        new_at_fault = ""
        if len(rows):
            dx, dy = rows[:, 0] - ego.cx, rows[:, 1] - ego.cy
            # a lower bound of the box gap (circumscribed circles), to skip the exact gap where it cannot matter
            lb = np.hypot(dx, dy) - math.hypot(ego.length, ego.width) / 2.0 - np.hypot(rows[:, 3], rows[:, 4]) / 2.0
            best = np.array([self._closest.get(a.id, (math.inf,))[0] for a in actors])
            need = free & (np.abs(dx) <= b.distance_radius_m) & (np.abs(dy) <= b.distance_radius_m) & (lb < best)
            if need.any():
                idx = np.nonzero(need)[0]
                gaps = box_gaps(mine, _corners(rows[idx]))
                for k, g in zip(idx.tolist(), gaps.tolist()):
                    a = actors[k]
                    if g <= 0.0:  # a new collision: the actor is out of the TTC and the closest approach from now on
                        kind = collision_type(ego, a, b)
                        fault = at_fault(kind, one_lane)
                        if fault and not new_at_fault:
                            new_at_fault = a.id
                        self.collisions.append({"t": round(t, 3), "actor": a.id, "cls": a.cls, "type": kind,
                                                "at_fault": fault})
                        touched.add(a.id)
                        free[k] = False
                    elif g < best[k]:
                        self._closest[a.id] = (g, round(t, 3))
                        if g < self.min_distance_m:
                            self.min_distance_m, self.min_distance_actor = g, a.id
        if new_at_fault:
            ttc, who = 0.0, new_at_fault
        else:
            ttc, k = _ttc(ego, rows[free], b.ttc_horizon_s, in_junction or not one_lane, b)
            who = actors[int(np.nonzero(free)[0][k])].id if k >= 0 else ""
        if ttc < self.min_ttc_s:
            self.min_ttc_s, self.min_ttc_t, self.min_ttc_actor = ttc, round(t, 3), who

    def closest_untouched(self) -> tuple[float, str, float | None]:
        """(gap [m], actor, t) of the closest approach to an actor the ego never touched"""
        best = (math.inf, "", None)
        for aid, (g, t) in self._closest.items():
            if aid not in self._touched and g < best[0]:
                best = (g, aid, t)
        return best

    def as_dict(self) -> dict:
        b = self.bounds
        fin = lambda v: None if not math.isfinite(v) else round(v, 3)  # noqa: E731
        viol = self.max_drivable_violation_m
        gap, who, gap_t = self.closest_untouched()
        return {
            "min_ttc_s": fin(self.min_ttc_s), "min_ttc_t": self.min_ttc_t, "min_ttc_actor": self.min_ttc_actor,
            "ttc_within_bound": bool(self.min_ttc_s > b.least_min_ttc_s),
            "min_distance_m": fin(gap), "min_distance_actor": who, "min_distance_t": gap_t,
            "nuplan_collisions": len(self.collisions),
            "nuplan_at_fault_collisions": sum(1 for c in self.collisions if c["at_fault"]),
            "drivable_max_violation_m": round(viol, 3) if math.isfinite(viol) else None,
            "drivable_violation_t": self.drivable_violation_t,
            "drivable_area_compliant": bool(viol < b.max_drivable_violation_m),
        }


# -------------------------------------------------------------- comfort
def savgol(x: np.ndarray, window: int, order: int, deriv: int = 0, delta: float = 1.0) -> np.ndarray:
    """Savitzky-Golay filter (scipy.signal.savgol_filter, mode 'interp',
    odd windows): the deriv-th derivative of the least-squares polynomial
    of the given order over each window of samples spaced delta; the first
    and last half-windows from the polynomial of the first and last full
    window. A window longer than the signal shrinks to it (nuPlan's
    min(window_length, len(x)))."""
    x = np.asarray(x, dtype=np.float64)
    n = len(x)
    w = min(int(window), n if n % 2 else n - 1)
    if w % 2 == 0:
        w -= 1
    if w <= order:
        return x.copy() if deriv == 0 else (np.gradient(x, delta) if deriv == 1 and n >= 2 else np.zeros_like(x))
    h = w // 2
    off = np.arange(-h, h + 1, dtype=np.float64)
    fit = np.linalg.pinv(np.vander(off, order + 1, increasing=True))  # (order + 1, w): samples -> coefficients
    scale = 1.0 / delta ** deriv

    def value(coef: np.ndarray, at: np.ndarray) -> np.ndarray:
        return np.polynomial.polynomial.polyval(at, np.polynomial.polynomial.polyder(coef, deriv)) * scale

    out = np.empty(n)
    kernel = fit[deriv] * math.factorial(deriv) * scale if deriv <= order else np.zeros(w)
    out[h:n - h] = np.correlate(x, kernel, mode="valid")
    out[:h] = value(fit @ x[:w], off[:h])
    out[n - h:] = value(fit @ x[n - w:], off[h + 1:])
    return out


def comfort(t: np.ndarray, vx: np.ndarray, vy: np.ndarray, omega: np.ndarray,
            bounds: MetricBounds = MetricBounds(), yaw: np.ndarray | None = None) -> dict:
    """nuPlan's ego_is_comfortable on a 10 Hz trace (module docstring):
    longitudinal and lateral acceleration, longitudinal jerk, jerk of the
    acceleration's magnitude, yaw rate and yaw acceleration, each filtered
    as nuPlan filters it; their extremes, which of them leave their bounds
    at some sample (comfort_failed), whether none does (comfortable), and
    the share of samples outside any bound. ``yaw`` [rad] is the heading
    (wraps allowed); without it the heading is the integral of omega."""
    t = np.asarray(t, dtype=np.float64)
    if len(t) < 3:
        return {"comfortable": True, "comfort_failed": [], "comfort_violation_share": 0.0}
    vx, vy, omega = (np.asarray(v, dtype=np.float64) for v in (vx, vy, omega))
    dt = float(np.median(np.diff(t))) or 0.1
    w, wa, wj = bounds.savgol_window, bounds.accel_window, bounds.jerk_window
    if yaw is None:
        heading = np.concatenate([[0.0], np.cumsum(0.5 * (omega[1:] + omega[:-1]) * np.diff(t))])
    else:
        heading = np.unwrap(np.asarray(yaw, dtype=np.float64))
    # body-frame accelerations of the reference point, then nuPlan's smoothing
    lon = savgol(savgol(vx, w, 2, 1, dt) - vy * omega, wa, 2)
    lat = savgol(savgol(vy, w, 2, 1, dt) + vx * omega, wa, 2)
    jerk_lon = savgol(lon, wj, 2, 1, dt)
    jerk_mag = savgol(np.hypot(lon, lat), wj, 2, 1, dt)
    yaw_rate = savgol(heading, w, 2, 1, dt)
    yaw_acc = savgol(heading, w, 3, 2, dt)
    out_of = {  # nuPlan's within_bound: strictly inside (min, max) at every sample
        "lon_accel": (lon <= bounds.min_lon_accel_mps2) | (lon >= bounds.max_lon_accel_mps2),
        "lat_accel": np.abs(lat) >= bounds.max_abs_lat_accel_mps2,
        "lon_jerk": np.abs(jerk_lon) >= bounds.max_abs_lon_jerk_mps3,
        "jerk": np.abs(jerk_mag) >= bounds.max_abs_mag_jerk_mps3,
        "yaw_rate": np.abs(yaw_rate) >= bounds.max_abs_yaw_rate_rps,
        "yaw_accel": np.abs(yaw_acc) >= bounds.max_abs_yaw_accel_rps2,
    }
    bad = np.logical_or.reduce(list(out_of.values()))
    r = lambda v: round(float(v), 3)  # noqa: E731
    return {
        "min_lon_accel_mps2": r(lon.min()), "max_lon_accel_mps2": r(lon.max()),
        "max_abs_lat_accel_mps2": r(np.abs(lat).max()), "max_abs_yaw_rate_rps": r(np.abs(yaw_rate).max()),
        "max_abs_yaw_accel_rps2": r(np.abs(yaw_acc).max()), "max_abs_lon_jerk_mps3": r(np.abs(jerk_lon).max()),
        "max_abs_mag_jerk_mps3": r(np.abs(jerk_mag).max()),
        "comfortable": bool(not bad.any()), "comfort_failed": [k for k, v in out_of.items() if v.any()],
        "comfort_violation_share": round(float(bad.mean()), 4),
    }
