"""Scripted events along a route. The catalog of event types (with their
triggers and actors) comes with the towns issue; this module validates the
structure every event shares so a route file fails early and clearly."""

from __future__ import annotations

from typing import Any

from ..errors import ConfigError

#: event types the world can run: name -> Bench2Drive ability it tests
EVENT_TYPES: dict[str, str] = {}


def validate_event(ev: Any, source: str, where: str) -> None:
    if not isinstance(ev, dict):
        raise ConfigError(source, where, "an event must be a table")
    etype = ev.get("type")
    if not isinstance(etype, str):
        raise ConfigError(source, f"{where}.type", "missing or not a string")
    if etype not in EVENT_TYPES:
        known = ", ".join(sorted(EVENT_TYPES)) or "none yet"
        raise ConfigError(source, f"{where}.type", f"unknown event type '{etype}' (known: {known})")
