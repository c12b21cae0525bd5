"""Controller parameters as typed dataclasses, loaded from TOML presets
(``control/presets/*.toml``) and validated on load.

Every number a controller uses lives in one of these dataclasses, with its
unit in the name or the docstring. A preset names its controller with the
top-level key ``controller`` ("pid", "interfuser" or "mpc") and fills the
sections of that controller's dataclass; anything missing keeps the default
written here. A misspelt or unknown key, a wrong type or a value out of range
raises ``ConfigError(file, field, message)`` naming the dotted field.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

from ..core.errors import ConfigError
from ..core.schema import build_dataclass, setting as _f
from . import switches

PRESETS_DIR = Path(__file__).resolve().parent / "presets"


# ------------------------------------------------------------------ shared parts
@dataclass(frozen=True)
class PidGains:
    """One PID with InterFuser's moving-window integral (mean of the last
    ``window`` errors) and one-step derivative."""

    kp: float = _f(1.0, lo=0.0)
    """proportional gain [output / error]"""
    ki: float = _f(0.0, lo=0.0)
    """gain on the window mean of the error"""
    kd: float = _f(0.0, lo=0.0)
    """gain on the last error difference (per control step)"""
    window: int = _f(20, lo=2)
    """integral window [control steps]"""


@dataclass(frozen=True)
class NormalisedCommandMap:
    """How throttle/brake/steer in normalised units become a ``Command``:
    accel = throttle * throttle_accel_mps2 (no brake, throttle > 0),
    accel = brake * brake_accel_mps2 (brake), accel = coast_accel_mps2
    (neither); steer_rad = steer * VehicleParams.steer_max_rad."""

    throttle_accel_mps2: float = _f(3.0, lo=0.0, lo_open=True)
    """acceleration at full throttle [m/s^2] (VehicleParams.accel_max_mps2)"""
    brake_accel_mps2: float = _f(-6.0, hi=0.0)
    """acceleration at full brake [m/s^2] (VehicleParams.accel_min_mps2)"""
    coast_accel_mps2: float = _f(-0.3, hi=0.0)
    """acceleration with neither pedal, rolling resistance and drag [m/s^2]"""


@dataclass(frozen=True)
class CreepConfig:
    """Creeping: after a long stop, a short burst of throttle (InterFuser's fix
    for false-positive stops). The stop timer decays while moving."""

    enabled: bool = _f(True)
    """whether creeping is used"""
    stopped_speed_mps: float = _f(0.2, lo=0.0)
    """below this speed the ego counts as stopped [m/s]"""
    stopped_time_s: float = _f(60.0, lo=0.0, lo_open=True)
    """stopped this long triggers a creep [s]"""
    timer_decay: float = _f(10.0, lo=0.0)
    """seconds taken off the stop timer per second of moving"""
    duration_s: float = _f(0.6, lo=0.0)
    """length of one creep [s]"""
    throttle: float = _f(0.8, lo=0.0, hi=1.0)
    """throttle while creeping [normalised]"""


# ------------------------------------------------------------------------ PID
@dataclass(frozen=True)
class PidConfig:
    """TransFuser-style PID baseline: lateral PID on the aim point, longitudinal
    PID on the waypoint-implied speed, rule-based brake, creeping."""

    controller: str = _f("pid", choices=("pid",))
    """controller kind"""
    lateral: PidGains = _f(PidGains(kp=1.25, ki=0.75, kd=0.3, window=40))
    """steering PID on the aim-point angle (angle / 90 deg)"""
    longitudinal: PidGains = _f(PidGains(kp=5.0, ki=0.5, kd=1.0, window=40))
    """throttle PID on the clipped speed error [m/s]"""
    max_throttle: float = _f(0.75, lo=0.0, hi=1.0)
    """throttle ceiling [normalised]"""
    brake_speed_mps: float = _f(0.4, lo=0.0)
    """desired speed below this means brake [m/s]"""
    brake_ratio: float = _f(1.1, lo=1.0)
    """brake when speed > brake_ratio * desired speed"""
    clip_delta_mps: float = _f(0.25, lo=0.0, lo_open=True)
    """speed error fed to the PID is clipped to [0, clip_delta] [m/s]"""
    speed_from_waypoints: tuple[int, int] = _f((0, 1))
    """desired speed = distance between these waypoints / waypoint dt"""
    max_speed_mps: float = _f(8.0, lo=0.0, lo_open=True)
    """cap on the desired speed [m/s]"""
    obstacle_threshold: float = _f(0.5, lo=0.0, hi=1.0)
    """BEV cells with P above this are obstacles"""
    corridor_half_width_m: float = _f(1.3, lo=0.0, lo_open=True)
    """half-width of the emergency-brake corridor ahead of the ego [m]"""
    corridor_min_length_m: float = _f(4.0, lo=0.0)
    """corridor length at standstill, measured from the front bumper [m]"""
    corridor_headway_s: float = _f(1.0, lo=0.0)
    """corridor grows by speed * headway [m]"""
    red_light_threshold: float = _f(0.5, lo=0.0, hi=1.0)
    """brake when P(red light) exceeds this"""
    stop_sign_threshold: float = _f(0.5, lo=0.0, hi=1.0)
    """P(stop sign) above this arms a full stop"""
    stop_sign_stopped_mps: float = _f(0.1, lo=0.0)
    """a stop sign is served once the speed falls below this [m/s]"""
    creep: CreepConfig = _f(CreepConfig())
    """creeping after a long stop"""
    command: NormalisedCommandMap = _f(NormalisedCommandMap())
    """throttle/brake/steer -> Command"""


# ------------------------------------------------------------------ InterFuser
@dataclass(frozen=True)
class InterfuserConfig:
    """InterFuser's rule-based safety controller (shared/reference/controllers.md)."""

    controller: str = _f("interfuser", choices=("interfuser",))
    """controller kind"""
    lateral: PidGains = _f(PidGains(kp=1.25, ki=0.75, kd=0.3, window=40))
    """steering PID on the aim-point angle (angle / 90 deg)"""
    longitudinal: PidGains = _f(PidGains(kp=5.0, ki=0.5, kd=1.0, window=40))
    """throttle PID on the clipped speed error [m/s]"""
    max_throttle: float = _f(0.75, lo=0.0, hi=1.0)
    """throttle ceiling [normalised]"""
    brake_ratio: float = _f(1.1, lo=1.0)
    """brake when speed > brake_ratio * desired speed"""
    clip_delta_mps: float = _f(0.35, lo=0.0, lo_open=True)
    """speed error fed to the PID is clipped to [0, clip_delta] [m/s]"""
    max_speed_mps: float = _f(5.0, lo=0.0, lo_open=True)
    """cap on the desired speed [m/s]"""
    ego_half_extent_m: tuple[float, float] = _f((2.45, 1.0))
    """half length, half width of the swept ego box [m]"""
    collision_buffer_m: tuple[float, float] = _f((2.5, 1.2))
    """added to the half extents of the swept box [m]"""
    sweep_step_m: float = _f(0.2, lo=0.01)
    """spacing of the swept-box positions along the waypoints [m]"""
    overlap_ratio_threshold: float = _f(0.04, lo=0.0, hi=1.0)
    """a swept box collides when overlap area / box area reaches this"""
    obstacle_threshold: float = _f(0.5, lo=0.0, hi=1.0)
    """BEV cells with P above this are objects"""
    prediction_times_s: tuple[float, ...] = _f((0.0, 0.5, 0.75, 1.0, 1.5, 2.0))
    """objects are extrapolated at constant speed to these times [s]"""
    distance_margin_m: float = _f(2.0, lo=0.0)
    """subtracted from each safe distance [m]"""
    min_brake_distance_m: float = _f(3.0, lo=0.0)
    """brake if d0 < max(this, speed [m/s] * 1 s) [m]"""
    red_light_threshold: float = _f(0.3, lo=0.0, hi=1.0)
    """brake when P(red light) exceeds this"""
    red_light_block_after_s: float = _f(50.0, lo=0.0, lo_open=True)
    """P(red) > 0.7 for this long is taken as a false positive [s]"""
    red_light_block_s: float = _f(4.0, lo=0.0)
    """then red lights are ignored this long [s]"""
    stop_sign_threshold: float = _f(0.4, lo=0.0, hi=1.0)
    """P(stop sign) above this triggers a stop (InterFuser: P(not stop) < 0.6)"""
    stop_sign_stopped_mps: float = _f(0.06, lo=0.0)
    """hold the brake until the speed falls below this [m/s]"""
    stop_sign_block_m: float = _f(2.0, lo=0.0)
    """after a stop, distance driven before a stop sign can trigger again [m]"""
    stop_sign_retriggers: int = _f(3, lo=0)
    """InterFuser re-arms the stop this many times while at the junction"""
    junction_reset_p_on_road: float = _f(0.3, lo=0.0, hi=1.0)
    """P(on road) below this cancels pending re-triggers"""
    creep: CreepConfig = _f(CreepConfig())
    """creeping after a long stop"""
    command: NormalisedCommandMap = _f(NormalisedCommandMap())
    """throttle/brake/steer -> Command"""


# ------------------------------------------------------------------------ MPC
@dataclass(frozen=True)
class HorizonConfig:
    steps: int = _f(20, lo=2, hi=60)
    """N, the receding horizon [steps]"""
    dt_s: float = _f(0.1, lo=0.01, hi=0.5)
    """time per horizon step [s]"""


@dataclass(frozen=True)
class WeightConfig:
    """Weights of eq. (5). Position and yaw weights are the paper's w, scaled
    by (P_on_road + 0.5) when ``traffic.on_road_modulation`` is on (eq. (8))."""

    w_pos: float = _f(10.0, lo=0.0)
    """w_{px,py}: position tracking [1/m^2]"""
    w_yaw: float = _f(8.0, lo=0.0)
    """w_phi: yaw tracking [1/rad^2]"""
    w_vx: float = _f(1.5, lo=0.0)
    """longitudinal speed tracking [s^2/m^2]"""
    w_vy: float = _f(0.1, lo=0.0)
    """lateral speed (reference 0) [s^2/m^2]"""
    w_omega: float = _f(0.1, lo=0.0)
    """yaw rate (reference 0) [s^2/rad^2]"""
    w_terminal: float = _f(2.0, lo=0.0)
    """multiplier of the state terms at the last horizon step"""
    r_accel: float = _f(0.1, lo=0.0)
    """input magnitude, acceleration [s^4/m^2]"""
    r_steer: float = _f(0.1, lo=0.0)
    """input magnitude, steering [1/rad^2]"""
    rd_accel: float = _f(1.0, lo=0.0)
    """input rate, acceleration change per step [s^4/m^2]"""
    rd_steer: float = _f(1000.0, lo=0.0)
    """input rate, steering change per step [1/rad^2]"""


@dataclass(frozen=True)
class ReferenceConfig:
    target_speed_mps: float = _f(6.0, lo=0.0, lo_open=True)
    """cruise speed; the reference speed is min(this, waypoint-implied speed) [m/s]"""
    min_path_length_m: float = _f(0.5, lo=0.0)
    """waypoints spanning less than this mean 'stand still' [m]"""
    ramp_accel_mps2: float = _f(1.5, lo=0.0, lo_open=True)
    """the reference speed rises from the current speed at most this fast [m/s^2]"""
    ramp_decel_mps2: float = _f(3.0, lo=0.0, lo_open=True)
    """and falls at most this fast [m/s^2]"""
    speed_bound: bool = _f(False)
    """the predicted speed at every horizon step is at most the reference speed plus ``speed_bound_margin_mps``
    (and 0 where the reference stands): the field may slow and steer the ego, never take it faster than the plan
    (eq. (2)'s gradient otherwise makes the ego escape a road user coming at it by accelerating away, out of
    its lane)"""
    speed_bound_margin_mps: float = _f(0.5, lo=0.0)
    """how much faster than the reference the prediction may go [m/s]"""
    speed_bound_stand_mps: float = _f(0.05, lo=0.0)
    """a reference speed at most this stands: the bound there is 0 [m/s]"""


@dataclass(frozen=True)
class PotentialFieldConfig:
    """Obstacle potential of eq. (2)-(3) and the ACC term of eq. (4)."""

    enabled: bool = _f(True)
    """include F_O and F_C in the cost"""
    gain_k: float = _f(300.0, lo=0.0)
    """K of eq. (7) (K_o when P_on_road = 0.5) [cost]"""
    class_gain_vehicle: float = _f(1.0, lo=0.0)
    """K_o multiplier for vehicles and static objects"""
    class_gain_bicycle: float = _f(2.5, lo=0.0)
    """K_o multiplier for cyclists (more vulnerable)"""
    class_gain_pedestrian: float = _f(4.0, lo=0.0)
    """K_o multiplier for pedestrians (more vulnerable)"""
    axis_a_per_length: float = _f(0.5, lo=0.0, lo_open=True)
    """a = axis_a_per_length * length + axis_a_margin_m"""
    axis_a_margin_m: float = _f(1.5, lo=0.0)
    """[m] (the ego points' radius, half the ego width, plus a margin)"""
    axis_b_per_width: float = _f(0.5, lo=0.0, lo_open=True)
    """b = axis_b_per_width * width + axis_b_margin_m"""
    axis_b_margin_m: float = _f(1.4, lo=0.0)
    """[m]"""
    ego_points_m: tuple[float, ...] = _f((-1.45, 0.0, 1.45))
    """F_O is the mean of eq. (2) at these points on the ego's axis, measured
    forward from the box centre [m]; (0.0,) is the paper's single point. Three
    points cover the ego's length, so a body that is turned towards an
    obstacle feels its field (one point at the centre does not)"""
    epsilon: float = _f(0.05, lo=0.0, lo_open=True)
    """added to the ellipse distance so F_O stays finite at the centre"""
    range_m: float = _f(30.0, lo=0.0, lo_open=True)
    """obstacles farther than this from the ego are left out [m]"""
    predict_motion: bool = _f(True)
    """each obstacle's ellipse moves on at its speed along its heading over
    the horizon (eq. (2) places it where it is now, for every step)"""
    relevance_gating: bool = _f(True)
    """leave out of F_O the obstacles that are no threat: those whose
    prediction never comes within ``relevance_clearance_m`` of the reference
    point of the same horizon step (a pedestrian walking along the pavement,
    a car parked beyond the kerb, traffic in the next lane, a crossing car
    that is gone before we get there), and those wholly behind the ego (a car
    following us). The 1/q tail of eq. (2) is long, and such objects
    otherwise slow the ego or push it out of its lane
    (``mpc_controller.relevant_obstacles``)"""
    relevance_clearance_m: float = _f(0.8, lo=0.0)
    """edge-to-edge clearance below which an obstacle is relevant [m]"""
    pass_multistart: bool = _f(True)
    """for a vehicle standing on the path, also solve from a swerve past it
    and keep the cheaper local optimum (``MpcController._solve_passing``)"""
    pass_standing_mps: float = _f(0.5, lo=0.0)
    """... a vehicle slower than this stands [m/s]"""
    pass_range_m: float = _f(20.0, lo=0.0)
    """... within this bumper gap [m]"""
    pass_lane_offset_m: float = _f(3.3, lo=0.0)
    """... which weighs also the obstacles near the route shifted this far to
    the passing side (the next lane) [m]"""
    pass_steer_rad: float = _f(0.3, lo=0.0)
    """... the initial swerve: one sine period of steer of this amplitude over the horizon [rad]"""
    max_obstacles: int = _f(20, lo=0, hi=64)
    """the solver's obstacle slots (nearest first)"""
    acc_gain_kc: float = _f(10.0, lo=0.0)
    """K_c of eq. (4)"""
    acc_corridor_half_width_m: float = _f(1.8, lo=0.0)
    """an obstacle whose centre is within this of the reference path is 'on the path' [m]"""
    acc_range_m: float = _f(30.0, lo=0.0)
    """ACC looks this far along the path [m]"""
    acc_follow: bool = _f(True)
    """cap the reference speed behind a MOVING obstacle on the path, so the
    ego keeps a time gap even when the waypoints run into the leader
    (static obstacles are left to F_O: go around or stop)"""
    acc_min_gap_m: float = _f(2.0, lo=0.0)
    """bumper gap kept at standstill behind the leader [m]"""
    acc_time_gap_s: float = _f(1.0, lo=0.0, lo_open=True)
    """plus the leader's speed times this [s]"""
    acc_decel_mps2: float = _f(2.0, lo=0.0, lo_open=True)
    """the cap lets the ego close a larger gap at a speed it can brake from
    at this rate to the leader's speed: v <= sqrt(v_lead^2 + 2 b (gap - d_safe)) [m/s^2]"""
    acc_min_lead_speed_mps: float = _f(1.0, lo=0.0)
    """obstacles moving slower than this along the path are not followed [m/s]"""
    obstacle_threshold: float = _f(0.5, lo=0.0, hi=1.0)
    """BEV cells with P above this are obstacles"""


@dataclass(frozen=True)
class TrafficConfig:
    """Section III-C: how P(red), P(stop) and P(on road) act."""

    red_light_threshold: float = _f(0.5, lo=0.0, hi=1.0)
    """above this: throttle disabled, brake"""
    red_light_brake_mps2: float = _f(3.0, lo=0.0)
    """at least this deceleration while red and moving [m/s^2]"""
    stop_sign_threshold: float = _f(0.5, lo=0.0, hi=1.0)
    """above this the stop junction slows the ego"""
    stop_sign_speed_mps: float = _f(2.0, lo=0.0)
    """speed cap while approaching a stop junction, after the stop [m/s]"""
    stop_sign_full_stop: bool = _f(True)
    """come to a full stop once per stop sign before proceeding"""
    stop_sign_stopped_mps: float = _f(0.1, lo=0.0)
    """the stop is served below this speed [m/s]"""
    stop_sign_brake_mps2: float = _f(2.5, lo=0.0)
    """deceleration used to serve the stop [m/s^2]"""
    on_road_modulation: bool = _f(True)
    """apply eq. (7)-(8)"""


@dataclass(frozen=True)
class SolverConfig:
    """How eq. (6) is solved, and what happens when a solve fails."""

    name: str = _f("sqp_fast", choices=("sqp_fast", "ipopt", "sqpmethod"))
    """``sqp_fast``: condensed SQP on generated C code (control/fast_mpc.py);
    ``ipopt`` (the reference) or ``sqpmethod``: casadi nlpsol plugins"""
    max_iter: int = _f(30, lo=1)
    """iteration cap per solve"""
    tol: float = _f(1e-4, lo=0.0, lo_open=True)
    """convergence tolerance (sqp_fast: relative cost decrease of a full step)"""
    warm_start: bool = _f(True)
    """initialise from the shifted previous solution"""
    max_time_ms: float = _f(math.inf, lo=0.0, lo_open=True)
    """a solve that takes longer than this counts as failed [ms]; inf (the
    default) sets no wall-clock limit, so a record does not depend on how
    loaded the machine was (``max_iter`` bounds the work). A finite value
    (e.g. 50: the agent acts every 100 ms) emulates a real-time deadline, and
    makes records vary with load."""
    fallback_brake_mps2: float = _f(3.0, lo=0.0, lo_open=True)
    """with no usable solution (failed, timed out or non-finite, and the
    previous solution used up) brake at this rate, steering held [m/s^2]"""


@dataclass(frozen=True)
class MpcConfig:
    """The physics-informed safety controller: eq. (5)-(6) with eq. (2)-(4),
    integrated per section III-C. ``potential_field.enabled = false`` is the
    plain MPC of the ablation."""

    controller: str = _f("mpc", choices=("mpc",))
    """controller kind"""
    horizon: HorizonConfig = _f(HorizonConfig())
    weights: WeightConfig = _f(WeightConfig())
    reference: ReferenceConfig = _f(ReferenceConfig())
    potential_field: PotentialFieldConfig = _f(PotentialFieldConfig())
    traffic: TrafficConfig = _f(TrafficConfig())
    solver: SolverConfig = _f(SolverConfig())
    accel_rate_max_mps2_per_step: float = _f(0.9, lo=0.0, lo_open=True)
    """|a_k - a_{k-1}| bound per horizon step [m/s^2]"""
    steer_rate_max_rad_per_step: float = _f(0.2, lo=0.0, lo_open=True)
    """|delta_k - delta_{k-1}| bound per horizon step [rad]"""


ControllerConfig = PidConfig | InterfuserConfig | MpcConfig
CONFIG_TYPES: dict[str, type] = {"pid": PidConfig, "interfuser": InterfuserConfig, "mpc": MpcConfig}


def preset_path(preset: str | Path) -> Path:
    """A preset name ('mpc_pf') or a path to a TOML file -> its path."""
    p = Path(preset)
    if p.suffix == ".toml" or p.exists():
        return p
    return PRESETS_DIR / f"{preset}.toml"


def load_preset(preset: str | Path) -> ControllerConfig:
    """Load and validate a preset by name or path; a name ``BASE-no-SWITCH[-no-SWITCH...]`` is preset BASE
    with those switches off, ``BASE-with-SWITCH`` with one on at ``mpc_pf``'s values (``control.switches``)."""
    derived = switches.split_derived(str(preset)) if not str(preset).endswith(".toml") else None
    if derived is not None and not preset_path(preset).is_file():
        base, steps = derived
        on_cfg = load_preset(switches.ON_PRESET) if any(op == "with" for op, _ in steps) else None
        return switches.derive(load_preset(base), steps, on_cfg, str(preset))
    path = preset_path(preset)
    if not path.is_file():
        known = sorted(q.stem for q in PRESETS_DIR.glob("*.toml"))
        raise ConfigError(str(path), None, f"no such controller preset; known presets: {', '.join(known)}")
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as err:
        raise ConfigError(str(path), None, f"invalid TOML: {err}") from None
    kind = data.get("controller")
    if kind not in CONFIG_TYPES:
        raise ConfigError(str(path), "controller", f"must be one of {sorted(CONFIG_TYPES)}, got {kind!r}")
    return build_dataclass(CONFIG_TYPES[kind], data, str(path))


def available_presets() -> list[str]:
    return sorted(q.stem for q in PRESETS_DIR.glob("*.toml"))
