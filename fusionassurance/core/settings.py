"""Settings as documented dataclasses, loaded from TOML and checked on load:
one helper for every part (world, sensors, control, agents, scoring), so that
each part's defaults sit in its own dataclasses and none imports another
part's loader.

``setting(default, lo=, hi=, choices=)`` declares a field with its bounds;
``build_dataclass(cls, data, source)`` builds ``cls`` from a (TOML) dict,
checking names, types and bounds, and raises ``ConfigError(source, field,
message)`` naming the dotted field."""

from __future__ import annotations

import dataclasses
from dataclasses import field
from typing import Any, get_type_hints

from .errors import ConfigError


def setting(default: Any, lo: float | None = None, hi: float | None = None, choices: tuple | None = None,
            lo_open: bool = False) -> Any:
    """A dataclass field with validation limits (inclusive unless lo_open)."""
    meta = {"lo": lo, "hi": hi, "choices": choices, "lo_open": lo_open}
    if isinstance(default, (list, dict)) or dataclasses.is_dataclass(default):
        return field(default_factory=lambda: default, metadata=meta)
    return field(default=default, metadata=meta)


def _coerce(value: Any, typ: Any, source: str, name: str) -> Any:
    origin = getattr(typ, "__origin__", None)
    if dataclasses.is_dataclass(typ):
        if not isinstance(value, dict):
            raise ConfigError(source, name, f"expected a table, got {type(value).__name__}")
        return build_dataclass(typ, value, source, name + ".")
    if origin is tuple:
        args = typ.__args__
        if not isinstance(value, (list, tuple)):
            raise ConfigError(source, name, f"expected an array, got {type(value).__name__}")
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_coerce(v, args[0], source, name) for v in value)
        if len(value) != len(args):
            raise ConfigError(source, name, f"expected {len(args)} values, got {len(value)}")
        return tuple(_coerce(v, a, source, name) for v, a in zip(value, args))
    if typ is bool:
        if not isinstance(value, bool):
            raise ConfigError(source, name, f"expected true/false, got {value!r}")
        return value
    if typ is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(source, name, f"expected an integer, got {value!r}")
        return value
    if typ is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(source, name, f"expected a number, got {value!r}")
        return float(value)
    if typ is str:
        if not isinstance(value, str):
            raise ConfigError(source, name, f"expected a string, got {value!r}")
        return value
    raise TypeError(f"unsupported config type {typ} for {name}")


def _check_limits(value: Any, meta: dict, source: str, name: str) -> None:
    if meta.get("choices") is not None and value not in meta["choices"]:
        raise ConfigError(source, name, f"must be one of {list(meta['choices'])}, got {value!r}")
    values = value if isinstance(value, tuple) else (value,)
    for v in values:
        if not isinstance(v, (int, float)) or isinstance(v, bool):
            continue
        lo, hi = meta.get("lo"), meta.get("hi")
        if lo is not None and (v <= lo if meta.get("lo_open") else v < lo):
            raise ConfigError(source, name, f"must be {'>' if meta.get('lo_open') else '>='} {lo}, got {v}")
        if hi is not None and v > hi:
            raise ConfigError(source, name, f"must be <= {hi}, got {v}")


def build_dataclass(cls: type, data: dict, source: str = "<dict>", prefix: str = "") -> Any:
    """Build ``cls`` from a (TOML) dict, validating names, types and limits."""
    hints = get_type_hints(cls)
    known = {f.name: f for f in dataclasses.fields(cls)}
    for key in data:
        if key not in known:
            raise ConfigError(source, prefix + key, f"unknown field; known: {', '.join(sorted(known))}")
    kwargs = {}
    for key, value in data.items():
        v = _coerce(value, hints[key], source, prefix + key)
        _check_limits(v, known[key].metadata, source, prefix + key)
        kwargs[key] = v
    return cls(**kwargs)
