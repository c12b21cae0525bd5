"""Settings as documented dataclasses, loaded from TOML and checked on load:
one helper for every part (world, sensors, control, agents, scoring), so that
each part's defaults sit in its own dataclasses and none imports another
part's loader.

``setting(default, lo=, hi=, choices=)`` declares a field with its bounds;
``build_dataclass(cls, data, source)`` builds ``cls`` from a (TOML) dict,
checking names, types and bounds, and raises ``ConfigError(source, field,
message)`` naming the dotted field. ``load_toml_table`` reads one table of a
TOML file; ``non_default`` lists what differs from the defaults;
``describe`` gives each field's documentation, bounds and default (what
``runner.py settings`` prints)."""

from __future__ import annotations

import ast
import dataclasses
import inspect
import textwrap
import tomllib
from dataclasses import field
from pathlib import Path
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


def load_toml_table(path: str | Path, table: str | None = None) -> dict:
    """The table ``table`` of a TOML file (``None``: the whole file; an absent table: ``{}``); a missing or
    malformed file, or a key that is not a table, raises ``ConfigError`` naming the file (and the table)."""
    try:
        data = tomllib.loads(Path(path).read_text())
    except FileNotFoundError:
        raise ConfigError(str(path), None, "settings file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(str(path), None, f"cannot read it: {exc}") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(str(path), None, f"invalid TOML: {exc}") from None
    if table is None:
        return data
    part = data.get(table, {})
    if not isinstance(part, dict):
        raise ConfigError(str(path), table, f"expected a table, got {type(part).__name__}")
    return part


def non_default(obj: Any, default: Any, prefix: str = "") -> dict[str, Any]:
    """The dotted fields of dataclass ``obj`` whose values differ from ``default``'s (nested dataclasses are
    compared field by field), as JSON-ready values (tuples become lists)."""
    out: dict[str, Any] = {}
    for f in dataclasses.fields(obj):
        mine, theirs = getattr(obj, f.name), getattr(default, f.name)
        if dataclasses.is_dataclass(mine) and dataclasses.is_dataclass(theirs):
            out.update(non_default(mine, theirs, prefix + f.name + "."))
        elif mine != theirs:
            out[prefix + f.name] = list(mine) if isinstance(mine, tuple) else mine
    return out


def field_docs(cls: type) -> dict[str, str]:
    """The attribute docstrings of a dataclass (the string literal under each field; fields listed without
    one share the next field's), by field name."""
    try:
        tree = ast.parse(textwrap.dedent(inspect.getsource(cls)))
    except (OSError, TypeError):
        return {}
    body = tree.body[0].body if tree.body and isinstance(tree.body[0], ast.ClassDef) else []
    docs: dict[str, str] = {}
    pending: list[str] = []  # fields above a docstring that documents them together ("a ... / b ...")
    for node, nxt in zip(body, [*body[1:], None]):
        if not (isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name)):
            continue
        pending.append(node.target.id)
        if (isinstance(nxt, ast.Expr) and isinstance(nxt.value, ast.Constant)
                and isinstance(nxt.value.value, str)):
            for name in pending:
                docs[name] = " ".join(nxt.value.value.split())
            pending = []
    return docs


def describe(cls: type, prefix: str = "", skip: tuple[str, ...] = (), default: Any = None) -> list[dict]:
    """One row per (dotted) field of dataclass ``cls``, nested ones expanded: name, default (``default``'s
    values; None: ``cls()``'s), the bounds or choices, and its documentation (units in brackets); ``skip``:
    top-level fields left out."""
    docs = field_docs(cls)
    default = cls() if default is None else default
    rows: list[dict] = []
    for f in dataclasses.fields(cls):
        if f.name in skip:
            continue
        value = getattr(default, f.name)
        if dataclasses.is_dataclass(value):
            rows.extend(describe(type(value), prefix + f.name + ".", default=value))
            continue
        meta = f.metadata
        lo, hi = meta.get("lo"), meta.get("hi")
        bounds = ""
        if meta.get("choices") is not None:
            bounds = "one of " + ", ".join(repr(c) for c in meta["choices"])
        elif lo is not None or hi is not None:
            bounds = f"{'(' if meta.get('lo_open') else '['}{'-inf' if lo is None else lo}, {'inf' if hi is None else hi}]"
        rows.append({"name": prefix + f.name, "default": list(value) if isinstance(value, tuple) else value,
                     "bounds": bounds, "doc": docs.get(f.name, "")})
    return rows


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    return repr(v)


def to_toml(cls: type, table: str, skip: tuple[str, ...] = ()) -> str:
    """The defaults of dataclass ``cls`` as a commented TOML table ``[table]`` (nested dataclasses as
    sub-tables), which ``build_dataclass`` reads back to the defaults; ``skip`` as for ``describe``."""
    groups: dict[str, list[dict]] = {}
    for row in describe(cls, skip=skip):
        head, _, name = row["name"].rpartition(".")
        groups.setdefault(head, []).append({**row, "name": name})
    lines: list[str] = []
    for head, rows in groups.items():
        lines.append(f"[{table}{'.' + head if head else ''}]")
        for row in rows:
            note = row["doc"] + (f" (bounds {row['bounds']})" if row["bounds"] else "")
            for chunk in textwrap.wrap(note, 116):
                lines.append("# " + chunk)
            lines.append(f"{row['name']} = {_toml_value(row['default'])}")
        lines.append("")
    return "\n".join(lines)
