"""Closed-loop safety and comfort figures beside the leaderboard score, as
nuPlan reports them (nuplan/planning/metrics): minimum time-to-collision,
minimum distance to any actor, drivable-area compliance, comfort bounds,
progress. Pure numpy functions plus one small accumulator."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..world import geometry
from ..world.observation import Actor, EgoState


@dataclass(frozen=True)
class MetricBounds:
    """nuPlan's thresholds (ego_is_comfortable, time_to_collision_within_bound,
    drivable_area_compliance)."""

    min_lon_accel_mps2: float = -4.05
    max_lon_accel_mps2: float = 2.40
    max_abs_lat_accel_mps2: float = 4.89
    max_abs_yaw_rate_rps: float = 0.95
    max_abs_yaw_accel_rps2: float = 1.93
    max_abs_lon_jerk_mps3: float = 4.13
    max_abs_mag_jerk_mps3: float = 8.37
    least_min_ttc_s: float = 0.95
    """time_to_collision_within_bound holds when min TTC >= this [s]"""
    ttc_horizon_s: float = 3.0
    """constant-velocity look-ahead of the TTC [s] (nuPlan: 1 s; longer shows the margin)"""
    max_drivable_violation_m: float = 0.3
    """drivable_area_compliance: no box corner further than this off the car lanes [m]"""
    stopped_speed_mps: float = 0.05
    """no TTC while the ego stands (nuPlan's stopped-ego rule) [m/s]"""
    distance_radius_m: float = 30.0
    """actors whose centres are further than this are not measured [m]"""
    savgol_window: int = 5
    """samples (10 Hz) of the Savitzky-Golay derivative filter"""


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


def time_to_collision(ego: EgoState, actors: list[Actor], horizon_s: float = 3.0) -> float:
    """Earliest contact time [s] of the ego box with any actor ahead of it
    (centre in front of the ego's centre: the ego would hit it), both
    extrapolated at constant velocity along their headings; inf if none
    within horizon_s. 0 for an actor already in contact ahead."""
    if not actors:
        return math.inf
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    v_e = np.array([ego.vx * c - ego.vy * s, ego.vx * s + ego.vy * c])
    xs = np.array([[a.x, a.y, a.yaw, a.length, a.width, a.speed] for a in actors], dtype=np.float64)
    rel = xs[:, :2] - (ego.cx, ego.cy)
    ahead = rel @ np.array([c, s]) > 0.0
    v_a = xs[:, 5:6] * np.stack([np.cos(xs[:, 2]), np.sin(xs[:, 2])], axis=1)
    rel_v = v_a - v_e
    reach = (np.linalg.norm(rel_v, axis=1) * horizon_s + math.hypot(ego.length, ego.width) / 2.0
             + np.hypot(xs[:, 3], xs[:, 4]) / 2.0)
    keep = ahead & (np.linalg.norm(rel, axis=1) <= reach)
    if not keep.any():
        return math.inf
    xs, rel_v = xs[keep], rel_v[keep]
    mine = geometry.box_corners(ego.cx, ego.cy, ego.yaw, ego.length, ego.width)
    theirs = np.stack([geometry.box_corners(*row[:5]) for row in xs])
    lo, hi = _contact_interval(mine, theirs, rel_v, horizon_s)
    hit = lo <= hi
    return float(lo[hit].min()) if hit.any() else math.inf


# --------------------------------------------------------- accumulator
@dataclass
class SafetyMetrics:
    """Running minima over a route, updated at agent steps."""

    bounds: MetricBounds = field(default_factory=MetricBounds)
    min_ttc_s: float = math.inf
    min_ttc_t: float | None = None
    min_distance_m: float = math.inf
    min_distance_actor: str = ""
    max_drivable_violation_m: float = 0.0
    drivable_violation_t: float | None = None
    samples: int = 0

    def update(self, t: float, ego: EgoState, actors: list[Actor], car_lanes=None) -> None:
        self.samples += 1
        b = self.bounds
        near = [a for a in actors if abs(a.x - ego.cx) <= b.distance_radius_m and abs(a.y - ego.cy) <= b.distance_radius_m]
        mine = geometry.box_corners(ego.cx, ego.cy, ego.yaw, ego.length, ego.width)
        if near:
            # only actors whose bounding circles could beat the minimum so far need the exact gap
            r_e = math.hypot(ego.length, ego.width) / 2.0
            cand = [a for a in near
                    if math.hypot(a.x - ego.cx, a.y - ego.cy) - r_e - math.hypot(a.length, a.width) / 2.0 < self.min_distance_m]
            if cand:
                gaps = box_gaps(mine, np.stack([geometry.box_corners(a.x, a.y, a.yaw, a.length, a.width) for a in cand]))
                k = int(np.argmin(gaps))
                if gaps[k] < self.min_distance_m:
                    self.min_distance_m, self.min_distance_actor = float(gaps[k]), cand[k].id
            if ego.speed > b.stopped_speed_mps:
                ttc = time_to_collision(ego, near, b.ttc_horizon_s)
                if ttc < self.min_ttc_s:
                    self.min_ttc_s, self.min_ttc_t = ttc, round(t, 3)
        if car_lanes is not None:
            worst = max(car_lanes.edge_gap(float(x), float(y)) for x, y in mine)
            if worst > self.max_drivable_violation_m:
                self.max_drivable_violation_m, self.drivable_violation_t = worst, round(t, 3)

    def as_dict(self) -> dict:
        b = self.bounds
        fin = lambda v: None if not math.isfinite(v) else round(v, 3)  # noqa: E731
        viol = self.max_drivable_violation_m
        return {
            "min_ttc_s": fin(self.min_ttc_s), "min_ttc_t": self.min_ttc_t,
            "ttc_within_bound": bool(self.min_ttc_s >= b.least_min_ttc_s),
            "min_distance_m": fin(self.min_distance_m), "min_distance_actor": self.min_distance_actor,
            "drivable_max_violation_m": round(viol, 3) if math.isfinite(viol) else None,
            "drivable_violation_t": self.drivable_violation_t,
            "drivable_area_compliant": bool(viol <= b.max_drivable_violation_m),
        }


# -------------------------------------------------------------- comfort
def _derivative(x: np.ndarray, dt: float, window: int) -> np.ndarray:
    """First derivative by a centred Savitzky-Golay filter of order 2 (its
    quadratic term does not change the slope at the centre, so the kernel is
    k / sum(k^2)); np.gradient at the ends."""
    x = np.asarray(x, dtype=np.float64)
    if len(x) < 3:
        return np.zeros_like(x)
    half = max(1, window // 2)
    out = np.gradient(x, dt)
    if len(x) > 2 * half:
        k = np.arange(-half, half + 1, dtype=np.float64)
        out[half:-half] = np.convolve(x, k[::-1] / (k @ k * dt), mode="valid")
    return out


def comfort(t: np.ndarray, vx: np.ndarray, vy: np.ndarray, omega: np.ndarray,
            bounds: MetricBounds = MetricBounds()) -> dict:
    """nuPlan's ego_is_comfortable on a 10 Hz trace: longitudinal and
    lateral acceleration, yaw rate and yaw acceleration, longitudinal and
    total jerk, their extremes, whether all stay within bounds, and the share
    of samples outside any bound."""
    if len(t) < 3:
        return {"comfortable": True, "comfort_violation_share": 0.0}
    dt = float(np.median(np.diff(t))) or 0.1
    w = bounds.savgol_window
    lon = _derivative(vx, dt, w)
    lat = vx * omega + _derivative(vy, dt, w)
    yaw_acc = _derivative(omega, dt, w)
    jerk_lon = _derivative(lon, dt, w)
    jerk = np.hypot(jerk_lon, _derivative(lat, dt, w))
    bad = ((lon < bounds.min_lon_accel_mps2) | (lon > bounds.max_lon_accel_mps2)
           | (np.abs(lat) > bounds.max_abs_lat_accel_mps2) | (np.abs(omega) > bounds.max_abs_yaw_rate_rps)
           | (np.abs(yaw_acc) > bounds.max_abs_yaw_accel_rps2) | (np.abs(jerk_lon) > bounds.max_abs_lon_jerk_mps3)
           | (jerk > bounds.max_abs_mag_jerk_mps3))
    r = lambda v: round(float(v), 3)  # noqa: E731
    return {
        "min_lon_accel_mps2": r(lon.min()), "max_lon_accel_mps2": r(lon.max()),
        "max_abs_lat_accel_mps2": r(np.abs(lat).max()), "max_abs_yaw_rate_rps": r(np.abs(omega).max()),
        "max_abs_yaw_accel_rps2": r(np.abs(yaw_acc).max()), "max_abs_lon_jerk_mps3": r(np.abs(jerk_lon).max()),
        "max_abs_mag_jerk_mps3": r(jerk.max()),
        "comfortable": bool(not bad.any()), "comfort_violation_share": round(float(bad.mean()), 4),
    }
