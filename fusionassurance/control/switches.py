"""What the ``mpc_pf`` preset adds to the paper, one named switch each (issue 28).

The paper (section III-B and III-C) gives the controller's equations: the
vehicle model (1), the elliptic obstacle field (2)-(3) with larger gains for
cyclists and pedestrians, the ACC term (4), the cost and constraints (5)-(6),
the gains and weights scaled by P(on road) (7)-(8), a red light that brakes
with the throttle off, and a stop junction that slows the ego. It gives none
of its numbers. Everything else that ``mpc_pf`` does is ours (or the same
lab's public code), and is a switch here: its fields, and the values that
turn it off.

- ``paper_config(cfg)`` turns every switch that is not the paper's off: the
  ``mpc_pf_paper`` preset is ``paper_config(mpc_pf)`` (a test holds them
  equal).
- A derived preset name ``BASE-no-SWITCH[-no-SWITCH...]`` (``mpc_pf-no-relevance_gating``) is
  ``BASE`` with those switches off: the ablation's rows, by name
  (``control.settings.load_preset``; ``--agent oracle-mpc-pf+mpc_pf-no-relevance_gating``), and
  ``BASE-with-SWITCH`` (``mpc_pf_paper-with-relevance_gating``) turns one on at ``mpc_pf``'s values: the paper's
  controller plus one addition.
"""

from __future__ import annotations

import dataclasses
import re
from dataclasses import dataclass

from ..core.errors import ConfigError


@dataclass(frozen=True)
class Switch:
    """One addition to (or one named part of) the paper's controller."""

    name: str
    paper: bool
    """the paper has it (then ``paper_config`` leaves it on; it is a switch for the ablation only)"""
    source: str
    """where it comes from"""
    what: str
    """what it does, on"""
    off: dict
    """dotted ``MpcConfig`` field -> its value with the switch off"""


SWITCHES: tuple[Switch, ...] = (
    Switch("class_gains", True, "section III-B (\"bigger PF gain K_o\" for cyclists and pedestrians); the values are ours",
           "K_o x2.5 for cyclists, x4 for pedestrians",
           {"potential_field.class_gain_vehicle": 1.0, "potential_field.class_gain_bicycle": 1.0,
            "potential_field.class_gain_pedestrian": 1.0}),
    Switch("on_road_modulation", True, "eq. (7)-(8)",
           "K_o = K / (P_on_road + 0.5) and w_pos, w_yaw x (P_on_road + 0.5)",
           {"traffic.on_road_modulation": False}),
    Switch("ellipse_margins", False, "ours (eq. (2): a and b are the obstacle's half length and half width)",
           "the ellipse's half axes grow by 1.5 m along and 1.4 m across (the ego's half width and a margin)",
           {"potential_field.axis_a_per_length": 0.5, "potential_field.axis_a_margin_m": 0.0,
            "potential_field.axis_b_per_width": 0.5, "potential_field.axis_b_margin_m": 0.0}),
    Switch("ego_points", False, "ours (eq. (2) at the ego's position)",
           "F_O averaged over three points on the ego's axis (rear, centre, front)",
           {"potential_field.ego_points_m": (0.0,)}),
    Switch("motion_prediction", False, "ours (eq. (2) at each obstacle's position now)",
           "each ellipse moves on at its obstacle's speed over the horizon",
           {"potential_field.predict_motion": False}),
    Switch("relevance_gating", False, "ours",
           "F_O only for obstacles whose prediction comes near the reference point of the same step, "
           "and none wholly behind the ego",
           {"potential_field.relevance_gating": False}),
    Switch("pass_multistart", False, "ours",
           "behind a standing vehicle, a second solve from a swerve past it; the cheaper optimum is kept",
           {"potential_field.pass_multistart": False}),
    Switch("acc_follow", False, "ours (eq. (4) is the paper's ACC)",
           "behind a moving leader the reference speed is capped by a 1 s time gap",
           {"potential_field.acc_follow": False}),
    Switch("speed_cap", False, "ours",
           "the reference speed is at most 6 m/s (mpc_pf), whatever the waypoints' speed",
           {"reference.target_speed_mps": 1000.0}),
    Switch("speed_ramp", False, "ours",
           "the reference speed moves from the current speed towards the waypoints' at most 1.5 m/s^2 up, 3 down",
           {"reference.ramp_accel_mps2": 1000.0, "reference.ramp_decel_mps2": 1000.0}),
    Switch("input_rate_bounds", False, "the same lab's public code (eq. (6) bounds inputs and states only)",
           "the inputs change by at most 0.9 m/s^2 and 0.2 rad per horizon step (mpc_pf)",
           {"accel_rate_max_mps2_per_step": 1000.0, "steer_rate_max_rad_per_step": 1000.0}),
    Switch("stop_full_stop", False, "ours (section III-C: the stop junction slows the ego)",
           "one full stop (below 0.1 m/s) per stop sign before the 2 m/s cap, as the leaderboard's stop rule asks",
           {"traffic.stop_sign_full_stop": False}),
)

BY_NAME: dict[str, Switch] = {s.name: s for s in SWITCHES}

DERIVED_SEP = "-no-"
"""``BASE-no-A-no-B``: preset BASE with switches A and B off"""
WITH_SEP = "-with-"
"""``BASE-with-A``: preset BASE with switch A on, at ``ON_PRESET``'s values (``mpc_pf_paper-with-A``: the paper's
controller plus one of our additions)"""
ON_PRESET = "mpc_pf"
"""the preset whose values a switch has when on"""

def _set(cfg, dotted: str, value):
    head, _, rest = dotted.partition(".")
    if not rest:
        return dataclasses.replace(cfg, **{head: value})
    return dataclasses.replace(cfg, **{head: _set(getattr(cfg, head), rest, value)})


def _get(cfg, dotted: str):
    for part in dotted.split("."):
        cfg = getattr(cfg, part)
    return cfg


def check_names(names, source: str = "switch") -> list[Switch]:
    out = []
    for n in names:
        if n not in BY_NAME:
            raise ConfigError(source, None, f"unknown controller switch '{n}'; known switches: {', '.join(BY_NAME)}")
        out.append(BY_NAME[n])
    return out


def turn_off(cfg, names, source: str = "switch"):
    """``cfg`` (an ``MpcConfig``) with the named switches off."""
    if not hasattr(cfg, "potential_field"):  # an MpcConfig (control.settings, which imports this module)
        raise ConfigError(source, "controller", "controller switches apply to an MPC preset (controller = \"mpc\")")
    for sw in check_names(names, source):
        for field, value in sw.off.items():
            cfg = _set(cfg, field, value)
    return cfg


def is_on(cfg, name: str) -> bool:
    """Whether switch ``name`` is on in ``cfg`` (any of its fields away from its off value)."""
    return any(_get(cfg, f) != v for f, v in BY_NAME[name].off.items())


def paper_config(cfg):
    """``cfg`` with every switch that the paper does not have turned off."""
    return turn_off(cfg, [s.name for s in SWITCHES if not s.paper])


def split_derived(name: str) -> tuple[str, list[tuple[str, str]]] | None:
    """'mpc_pf-no-a-with-b' -> ('mpc_pf', [('no', 'a'), ('with', 'b')]); None for a name without a separator."""
    parts = re.split(r"-(no|with)-", str(name))
    if len(parts) < 3 or not parts[0] or not all(parts[2::2]):
        return None
    return parts[0], list(zip(parts[1::2], parts[2::2]))


def turn_on(cfg, names, on_cfg, source: str = "switch"):
    """``cfg`` with the named switches on, at their values in ``on_cfg`` (the ``ON_PRESET`` preset)."""
    if not hasattr(cfg, "potential_field"):
        raise ConfigError(source, "controller", "controller switches apply to an MPC preset (controller = \"mpc\")")
    for sw in check_names(names, source):
        for field in sw.off:
            cfg = _set(cfg, field, _get(on_cfg, field))
    return cfg


def derive(base_cfg, steps: list[tuple[str, str]], on_cfg, source: str):
    """``base_cfg`` with each ('no' | 'with', switch) step applied in order."""
    for op, name in steps:
        base_cfg = turn_off(base_cfg, [name], source) if op == "no" else turn_on(base_cfg, [name], on_cfg, source)
    return base_cfg


def markdown_table(cfg=None) -> str:
    """The switches as a markdown table (with ``cfg``: whether each is on in it)."""
    head = "| switch | in the paper | source | what it does, on |" + (" on |" if cfg is not None else "")
    lines = [head, "|" + " --- |" * (5 if cfg is not None else 4)]
    for s in SWITCHES:
        row = f"| `{s.name}` | {'yes' if s.paper else 'no'} | {s.source} | {s.what} |"
        if cfg is not None:
            row += f" {'yes' if is_on(cfg, s.name) else 'no'} |"
        lines.append(row)
    return "\n".join(lines) + "\n"
