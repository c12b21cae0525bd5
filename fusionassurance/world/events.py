"""Scripted adversarial events, triggered by the ego's progress along its
route, mirroring CARLA's scenario types. Each event is data in the route
file:

    [[events]]
    type = "pedestrian_dash"   # one of EVENT_TYPES
    at_m = 320.0               # trigger when the ego's route progress reaches this [m]
    ahead_m = 22.0             # optional, per-type parameters (see PARAMS)

Actors an event adds are real SUMO vehicles / persons moved kinematically
with moveToXY every step (so SUMO traffic reacts to them), on paths given in
the route frame: arc length s along the route and lateral offset d (left +).
All randomness comes from the world's seeded generator.

This module is the catalog: the types, their parameters, validation and
resolution onto a planned route. ``world.scripted_events`` runs them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


from ..core.errors import ConfigError

#: event type -> Bench2Drive ability it tests
EVENT_TYPES: dict[str, str] = {
    "control_loss": "emergency_brake",
    "lead_brake": "emergency_brake",
    "pedestrian_dash": "emergency_brake",
    "cyclist_crossing": "emergency_brake",
    "blocked_lane": "overtaking",
    "oncoming_in_lane": "give_way",
    "red_light_runner": "traffic_signs",
    "crossing_traffic": "give_way",
    "cut_in": "merging",
}

#: per-type optional parameters with their defaults (units in the name)
PARAMS: dict[str, dict[str, Any]] = {
    "control_loss": {"duration_s": 1.2, "steer_noise_rad": 0.12, "accel_noise_mps2": 1.5},
    "lead_brake": {"gap_m": 18.0, "brake_after_s": 2.0, "decel_mps2": 7.0, "stand_s": 4.0},
    "pedestrian_dash": {"ahead_m": 24.0, "speed_mps": 2.5, "side": "right", "occluder": True},
    "cyclist_crossing": {"ahead_m": 26.0, "speed_mps": 4.0, "side": "right"},
    "blocked_lane": {"ahead_m": 40.0, "speed_mps": 0.0, "kind": "van"},
    "oncoming_in_lane": {"ahead_m": 55.0, "speed_mps": 6.0, "intrusion_m": 1.6, "length_m": 40.0},
    "red_light_runner": {"speed_mps": 9.0, "side": "left"},
    "crossing_traffic": {"speed_mps": 8.0, "side": "left"},
    "cut_in": {"ahead_m": 6.0, "side": "right", "speed_gain_mps": 2.0, "merge_s": 2.5},
}

#: events that happen at the first junction after at_m
JUNCTION_EVENTS = {"red_light_runner": True, "crossing_traffic": False}

ACTOR_KINDS = {  # SUMO type, length, width
    "car": ("car", 4.6, 1.8), "van": ("van", 5.4, 2.0), "bike": ("bike", 1.8, 0.65), "walker": ("walker", 0.5, 0.6),
}


def validate_event(ev: Any, source: str, where: str) -> None:
    """Structure and parameter types (places on the route: ``resolve``)."""
    if not isinstance(ev, dict):
        raise ConfigError(source, where, "an event must be a table")
    etype = ev.get("type")
    if not isinstance(etype, str):
        raise ConfigError(source, f"{where}.type", "missing or not a string")
    if etype not in EVENT_TYPES:
        raise ConfigError(source, f"{where}.type", f"unknown event type '{etype}' (known: {', '.join(sorted(EVENT_TYPES))})")
    at = ev.get("at_m")
    if isinstance(at, bool) or not isinstance(at, (int, float)) or at < 0:
        raise ConfigError(source, f"{where}.at_m", "missing, or not a non-negative number of metres along the route")
    params = PARAMS[etype]
    for key, val in ev.items():
        if key in ("type", "at_m"):
            continue
        if key not in params:
            raise ConfigError(source, f"{where}.{key}", f"unknown parameter for '{etype}' (known: {', '.join(params) or 'none'})")
        want = type(params[key])
        ok = isinstance(val, want) if want is not float else (isinstance(val, (int, float)) and not isinstance(val, bool))
        if not ok:
            raise ConfigError(source, f"{where}.{key}", f"expected {want.__name__}, got {val!r}")
    if "side" in ev and ev["side"] not in ("left", "right"):
        raise ConfigError(source, f"{where}.side", "must be 'left' or 'right'")
    if "kind" in ev and ev["kind"] not in ("car", "van"):
        raise ConfigError(source, f"{where}.kind", "must be 'car' or 'van'")


@dataclass
class EventPlan:
    """An event resolved onto a planned route."""

    id: str
    type: str
    ability: str
    trigger_m: float
    params: dict
    place_m: float
    """route distance where the event happens (conflict point, obstacle, ...)"""
    junction_id: str = ""


def resolve(events: tuple[dict, ...], route, source: str) -> list[EventPlan]:
    """Place each event on the route; an event that does not fit the route
    (beyond its end, no junction of the right kind after it) is an error."""
    plans = []
    for i, ev in enumerate(events):
        where = f"events[{i}]"
        etype = ev["type"]
        params = {**PARAMS[etype], **{k: v for k, v in ev.items() if k not in ("type", "at_m")}}
        at = float(ev["at_m"])
        if at > route.length_m - 10.0:
            raise ConfigError(source, f"{where}.at_m", f"{at} m is beyond the route ({route.length_m:.0f} m)")
        place = at + float(params.get("ahead_m", params.get("gap_m", 0.0)))
        junction = ""
        if etype in JUNCTION_EVENTS:
            want_tls = JUNCTION_EVENTS[etype]
            js = [j for j in route.junctions if j.s_entry > at + 15.0 and j.tls == want_tls]
            if not js:
                kind = "signalised" if want_tls else "unsignalised"
                raise ConfigError(source, f"{where}.at_m", f"no {kind} junction on the route after {at} m")
            j = js[0]
            place, junction = (j.s_entry + j.s_exit) / 2.0, j.junction_id
        if place > route.length_m - 2.0:
            raise ConfigError(source, f"{where}.at_m", f"the event's place ({place:.0f} m) is beyond the route end")
        plans.append(EventPlan(f"{etype}_{i}", etype, EVENT_TYPES[etype], at, params, place, junction))
    return plans
