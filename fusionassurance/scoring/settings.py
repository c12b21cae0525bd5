"""The scorer's settings, in one place: the route's terminating rules
(``MonitorConfig``), the infraction tests (``CriteriaConfig``) and nuPlan's
metric thresholds (``MetricBounds``). The defaults are Leaderboard 1.0's and
nuPlan's; each field has its unit and bounds. ``load_scoring_settings``
reads a TOML table (``runner.py settings scoring`` prints the defaults as
TOML). A record signs the values that differ from the defaults
(``scoring_signature``), so records scored by other rules never pass for
the leaderboard's."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..core.schema import build_dataclass, load_toml_table, non_default, setting


@dataclass(frozen=True)
class CriteriaConfig:
    """Thresholds of the infraction tests; defaults are Leaderboard 1.0's
    (scenario_runner 0.9.10, srunner/scenariomanager/scenarioatomics/atomic_criteria.py)."""

    collision_min_area_m: float = setting(3.0, lo=0.0, hi=100.0)
    """CollisionTest.MIN_AREA_OF_COLLISION: a contact with the ego within this of where a remembered
    collision was registered is not registered, whoever the actor [m]"""
    collision_max_area_m: float = setting(5.0, lo=0.0, hi=100.0)
    """CollisionTest.MAX_AREA_OF_COLLISION: a registered location is forgotten once the ego is farther [m]"""
    collision_id_time_s: float = setting(5.0, lo=0.0, hi=600.0)
    """CollisionTest.MAX_ID_TIME: the last registered actor is ignored until this long after it [s]"""
    fault_stopped_mps: float = setting(0.05, lo=0.0, hi=5.0)
    """nuPlan's stopped_speed_threshold for the fault categories (ego and actor) [m/s]"""
    fault_rear_deg: float = setting(150.0, lo=0.0, hi=180.0)
    """nuPlan's is_agent_behind angle_tolerance, seen from the ego's rear axle [deg]"""
    rear_axle_share: float = setting(1.461 / 5.176, lo=0.0, hi=0.5)
    """rear axle this share of the ego's length behind its box centre (nuPlan's Pacifica)"""
    light_lateral_m: float = setting(3.5, lo=0.0, hi=50.0)
    """a route stop line only counts when the ego is this close to the route [m]"""
    light_tail_close: float = setting(0.8, lo=0.0, hi=1.0)
    """RunningRedLightTest: the tail segment runs from centre - this * half length ..."""
    light_tail_far_m: float = setting(1.0, lo=0.0, hi=10.0)
    """... to centre - half length - this [m]; a red light is run when it cuts the stop line"""
    stop_speed_mps: float = setting(0.1, lo=0.0, hi=5.0, lo_open=True)
    """'stopped' at a stop sign: below this speed [m/s]"""
    stop_zone_m: float = setting(5.0, lo=0.0, hi=50.0)
    """the stop must happen with the front bumper at most this far before the line [m]"""
    stop_past_m: float = setting(1.0, lo=0.0, hi=50.0)
    """... or up to this far past it; the verdict falls when the bumper leaves the zone [m]"""
    lane_tolerance_m: float = setting(1.3, lo=0.0, hi=10.0)
    """OutsideRouteLanesTest.ALLOWED_OUT_DISTANCE: outside when the centre is more than lane_width/2 + this
    from the nearest car lane's centre, sidewalk or not [m]"""
    wrong_way_exit_deg: float = setting(120.0, lo=0.0, hi=180.0)
    """OutsideRouteLanesTest.MAX_ALLOWED_VEHICLE_ANGLE: on leaving a junction, wrong way when the ego's
    heading differs from its new lane's by this or more [deg]"""
    wrong_way_flip_deg: float = setting(150.0, lo=0.0, hi=180.0)
    """OutsideRouteLanesTest.MAX_ALLOWED_WAYPOINT_ANGLE: elsewhere a lane change to a lane turned by this or
    more (the other direction's lane) flips the wrong-way state [deg]"""


@dataclass(frozen=True)
class MetricBounds:
    """nuPlan's thresholds (ego_is_comfortable, time_to_collision_within_bound,
    drivable_area_compliance, no_ego_at_fault_collisions)."""

    min_lon_accel_mps2: float = setting(-4.05, lo=-50.0, hi=0.0)
    max_lon_accel_mps2: float = setting(2.40, lo=0.0, hi=50.0)
    max_abs_lat_accel_mps2: float = setting(4.89, lo=0.0, hi=50.0)
    max_abs_yaw_rate_rps: float = setting(0.95, lo=0.0, hi=10.0)
    max_abs_yaw_accel_rps2: float = setting(1.93, lo=0.0, hi=50.0)
    max_abs_lon_jerk_mps3: float = setting(4.13, lo=0.0, hi=100.0)
    max_abs_mag_jerk_mps3: float = setting(8.37, lo=0.0, hi=100.0)
    least_min_ttc_s: float = setting(0.95, lo=0.0, hi=30.0)
    """time_to_collision_within_bound holds when every TTC > this [s]"""
    ttc_horizon_s: float = setting(3.0, lo=0.0, hi=30.0, lo_open=True)
    """constant-velocity look-ahead of the TTC [s] (nuPlan's time_horizon)"""
    max_drivable_violation_m: float = setting(0.3, lo=0.0, hi=10.0)
    """drivable_area_compliance: no box corner this far or further off the drivable area [m]"""
    stopped_speed_mps: float = setting(0.05, lo=0.0, hi=5.0)
    """collisions: an ego or actor at or below this speed stands (nuPlan's stopped-ego /
    stopped-track collision types) [m/s]"""
    ttc_stopped_speed_mps: float = setting(5e-3, lo=0.0, hi=5.0)
    """no TTC while the ego is at or below this speed (nuPlan's stopped_speed_threshold) [m/s]"""
    ahead_angle_deg: float = setting(30.0, lo=0.0, hi=180.0)
    """an actor is ahead when its centre is within this angle of the ego's heading [deg]"""
    behind_angle_deg: float = setting(150.0, lo=0.0, hi=180.0)
    """... and behind beyond this one [deg]"""
    distance_radius_m: float = setting(30.0, lo=0.0, hi=500.0, lo_open=True)
    """closest approach: actors whose centres are further than this are not measured [m]"""
    savgol_window: int = setting(5, lo=3, hi=101)
    """samples (10 Hz) of the derivative filters of speed and heading (nuPlan's approximate_derivatives)"""
    accel_window: int = setting(9, lo=1, hi=101)
    """samples of the smoothing of the accelerations (nuPlan: 8)"""
    jerk_window: int = setting(15, lo=3, hi=101)
    """samples of the derivative filter of the smoothed accelerations (jerks)"""


@dataclass(frozen=True)
class MonitorConfig:
    """Termination rules (Leaderboard 1.0 values) and the tests' settings."""

    blocked_speed_mps: float = setting(0.1, lo=0.0, hi=5.0, lo_open=True)
    blocked_time_s: float = setting(180.0, lo=0.0, hi=3600.0, lo_open=True)
    """agent blocked: speed below blocked_speed_mps this long [s]"""
    timeout_s_per_m: float = setting(0.8, lo=0.0, hi=100.0, lo_open=True)
    timeout_extra_s: float = setting(5.0, lo=0.0, hi=3600.0)
    """route timeout = timeout_s_per_m * route length + timeout_extra_s [s]"""
    deviation_m: float = setting(30.0, lo=0.0, hi=1000.0, lo_open=True)
    """route deviation: ego centre this far from the route [m]"""
    deviation_far_m: float = setting(15.0, lo=0.0, hi=1000.0, lo_open=True)
    deviation_far_share: float = setting(0.3, lo=0.0, hi=1.0)
    """... or driving more than deviation_far_m from it for this share of the route length"""
    completion_min_pct: float = setting(99.0, lo=0.0, hi=100.0)
    completion_tol_m: float = setting(10.0, lo=0.0, hi=100.0)
    """the route is complete once RC > completion_min_pct and the ego is within completion_tol_m of its end"""
    deadlock_corridor_m: float = setting(8.0, lo=0.0, hi=100.0)
    """deadlock: a standing actor reaching into this much road ahead of the ego's bumper, straight
    ahead or along the route [m]; the safety controllers stop 4-6 m short of an obstacle that
    faces them (case 2: InterFuser's controller waits 4.8 m from the car waiting for it)"""
    deadlock_min_share: float = setting(0.5, lo=0.0, hi=1.0)
    """... that has stood there for at least this share of blocked_time_s"""
    metrics_every: int = setting(2, lo=1, hi=100)
    """safety minima every n-th update (2 = 10 Hz at 20 Hz steps)"""
    criteria: CriteriaConfig = setting(CriteriaConfig())
    """the infraction tests (scoring.criteria)"""
    bounds: MetricBounds = setting(MetricBounds())
    """nuPlan's metric thresholds (scoring.metrics)"""


def scoring_overrides(config: MonitorConfig) -> dict[str, Any]:
    """The dotted fields of ``config`` that differ from the leaderboard's defaults (empty: the leaderboard's
    rules); ``metrics_every``, which only thins the safety minima's sampling, counts too."""
    return non_default(config, MonitorConfig())


def monitor_config_from(data: dict, source: str = "<dict>", prefix: str = "") -> MonitorConfig:
    """A MonitorConfig from a (TOML) table, checked (``ConfigError`` names the source and the dotted field,
    after ``prefix``)."""
    return build_dataclass(MonitorConfig, data, source, prefix)


def load_scoring_settings(path: str | Path, table: str | None = "scoring") -> MonitorConfig:
    """The ``[scoring]`` table of a TOML file (``table=None``: the whole file) as a MonitorConfig."""
    return monitor_config_from(load_toml_table(path, table), str(path), f"{table}." if table else "")
