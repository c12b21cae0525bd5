"""A batch's settings file (``runner.py evaluate --settings FILE``): a TOML
file with a ``[world]`` table (world.settings.WorldConfig: yielding,
contacts, SUMO's session) and a ``[scoring]`` table
(scoring.settings.MonitorConfig: the terminating rules, the infraction
tests, nuPlan's bounds). Either may be left out; a field left out keeps its
default. The file is checked whole before any simulation starts; every task
of the batch carries its tables, every record signs what differs from the
defaults, and a resume drives again a record made with other settings.

The controllers' settings are their presets (control/presets/*.toml,
``--controller FILE.toml``), the sensors' the weather and daylight presets
(scenarios/), the network's its model TOML (model/configs/)."""

from __future__ import annotations

from pathlib import Path

from ..control.settings import InterfuserConfig, MpcConfig, PidConfig, load_preset
from ..core.errors import ConfigError
from ..core.schema import describe, load_toml_table, to_toml
from ..scoring.settings import MonitorConfig, monitor_config_from
from ..world.settings import WorldConfig, world_config_from

TABLES = ("world", "scoring")
"""the tables a batch's settings file may hold"""


def load_run_settings(path: str | Path) -> dict:
    """The file's tables, checked (``ConfigError`` names the file and the dotted field); ``{}`` when it holds
    none. ``gui`` cannot be set here (``runner.py gui`` / ``--gui``)."""
    data = load_toml_table(path)
    for key in data:
        if key not in TABLES:
            raise ConfigError(str(path), key, f"unknown table; a settings file holds {', '.join(TABLES)}")
        if not isinstance(data[key], dict):
            raise ConfigError(str(path), key, f"expected a table, got {type(data[key]).__name__}")
    out = {k: data[k] for k in TABLES if data.get(k)}
    if "gui" in out.get("world", {}):
        raise ConfigError(str(path), "world.gui", "not a setting of a batch: use runner.py gui or --gui")
    world_config_from(out.get("world", {}), str(path), prefix="world.")
    monitor_config_from(out.get("scoring", {}), str(path), prefix="scoring.")
    return out


def world_config_of(settings: dict | None, gui: bool = False) -> WorldConfig:
    """The world of a task's settings (None: the default world)."""
    return world_config_from((settings or {}).get("world", {}), "settings", gui=gui)


def monitor_config_of(settings: dict | None) -> MonitorConfig:
    """The scorer of a task's settings (None: the leaderboard's)."""
    return monitor_config_from((settings or {}).get("scoring", {}), "settings")


# ---------------------------------------------------------- runner.py settings
SKIP = {"world": ("gui",)}
"""fields ``runner.py settings`` leaves out: not settings of a batch (``runner.py gui``, ``--gui``)"""


def settings_parts() -> dict[str, tuple[type, str | None, str]]:
    """``runner.py settings``' parts: name -> (dataclass, TOML table or None for a whole file, where it is set)."""
    return {
        "world": (WorldConfig, "world", "runner.py evaluate --settings FILE.toml: its [world] table"),
        "scoring": (MonitorConfig, "scoring", "runner.py evaluate --settings FILE.toml: its [scoring] table"),
        "pid": (PidConfig, None, 'a controller preset (--controller FILE.toml; controller = "pid")'),
        "interfuser": (InterfuserConfig, None, 'a controller preset (--controller FILE.toml; controller = "interfuser")'),
        "mpc": (MpcConfig, None, 'a controller preset (--controller FILE.toml; controller = "mpc"); the shipped '
                                 "presets: fusionassurance/control/presets/"),
    }


def settings_text(part: str | None = None, markdown: bool = False) -> str:
    """Each part's (or ``part``'s) defaults as commented TOML that reads back to them, or (``markdown``) as a
    table per part: field, default, bounds, meaning and unit."""
    parts = settings_parts()
    out: list[str] = []
    for name in list(parts) if part in (None, "all") else [part]:
        cls, table, where = parts[name]
        if markdown:
            out += [f"### `{name}`: `{cls.__module__}.{cls.__name__}`", "", f"Set in {where}.", "",
                    "| field | default | bounds | meaning [unit] |", "| --- | --- | --- | --- |"]
            for row in describe(cls, skip=SKIP.get(name, ())):
                doc = row["doc"].replace("|", "\\|")
                out.append(f"| `{row['name']}` | `{row['default']!r}` | {row['bounds']} | {doc} |")
            out.append("")
            continue
        out.append(f"# {name}: {cls.__module__}.{cls.__name__}; set in {where}")
        if table is None:  # a preset is a whole file: its top-level keys first, its sub-tables as [name]
            out.append(to_toml(cls, "_", SKIP.get(name, ())).replace("[_]\n", "", 1).replace("[_.", "["))
        else:
            out.append(to_toml(cls, table, SKIP.get(name, ())))
    return "\n".join(out)


def check_settings_file(path: str | Path) -> str:
    """One line on a settings file (``--settings``) or a controller preset (``--controller``), checked;
    ``ConfigError`` names the file and the field."""
    if "controller" in load_toml_table(path):
        cfg = load_preset(path)
        return f"{path}: a valid {type(cfg).__name__} preset (--controller {path})"
    tables = load_run_settings(path)
    return f"{path}: valid; " + (", ".join(f"[{t}] {len(v)} key(s)" for t, v in tables.items())
                                 or "no tables (the defaults)")
