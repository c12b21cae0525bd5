"""The paper's corner cases (section IV-B) as deterministic scenes:
``runner.py case 1|2|3 [--out DIR]``.

A case file (``scenarios/cases/caseN.toml``, data only) holds one route
(the same table as a route file, usually on ``sumo_nets/cases``), the
scripted actors of the scene, the oracle settings every controller gets
(e.g. case 1's anomalous trajectory), the termination rules, and the list
of controllers to drive through it. Every controller meets the same scene:
the actors move by time since their trigger (never per controller), and a
rule-based actor (``yield_m``) waits while the ego stands in front of it,
the way SUMO's drivers and CARLA's background agents give way.

Each controller runs as one evaluation episode (the same loop, monitor and
record as ``evaluate``); the case writes ``DIR/case.json`` (one entry per
controller: controller, status, min_distance_m, infractions, ...), the
records and traces, the actors' poses and the figures of
``fusionassurance.report.case_figures``."""

from __future__ import annotations

import dataclasses
import json
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..agents.registry import check_name, controller_preset_of
from ..control.settings import load_preset, preset_path
from ..core.errors import ConfigError
from ..core.paths import SCENARIOS_DIR
from ..scoring.monitor import MonitorConfig
from ..scoring.records import write_json_atomic
from ..world.events import ACTOR_KINDS
from ..world.route import parse_route
from ..world.scripted_events import EventRunner, ScriptedActor


CASES_DIR = SCENARIOS_DIR / "cases"
ACTOR_FIELDS = {"id", "kind", "at_m", "frame", "keys", "facing", "yield_m", "yield_cone_rad"}


# ------------------------------------------------------------- the file
@dataclass(frozen=True)
class CaseActor:
    """A scripted road user of a case (all of it data in the case file)."""

    id: str
    kind: str = "car"
    """car | van | bike | walker"""
    at_m: float = 0.0
    """it appears when the ego has driven this far along the route [m]"""
    frame: str = "route"
    """keys in the route frame (s [m] along the ego's route, d [m] left of it) or the map frame (x, y [m])"""
    keys: tuple[tuple[float, float, float], ...] = ()
    """(t [s] after the trigger, s or x, d or y), piecewise linear, held after the last"""
    facing: str = "motion"
    """heading while it stands: 'motion' (its last direction), 'route' (the route's), 'oncoming' (against it)"""
    yield_m: float = 0.0
    """rule-based give way: while the ego's box centre is within this distance ahead of it
    (inside yield_cone_rad of its heading), it waits (0 = it never waits) [m]"""
    yield_cone_rad: float = 0.8
    """half angle of the cone ahead of it in which the ego makes it wait [rad]"""


@dataclass(frozen=True)
class CaseController:
    label: str
    agent: str
    preset_override: dict = field(default_factory=dict)
    """tables merged into the agent's controller preset (e.g. {weights = {w_pos = 6.67}})"""


@dataclass(frozen=True)
class Case:
    number: int
    title: str
    paper: str
    description: str
    route: dict
    actors: tuple[CaseActor, ...]
    controllers: tuple[CaseController, ...]
    agent: dict
    """keyword arguments every controller's agent gets (oracle / degrade settings)"""
    monitor: dict
    """MonitorConfig overrides"""
    paper_outcome: dict
    """what the paper reports, per controller label (for the figures and the report)"""
    figures: dict
    source: str


def case_path(number: int | str) -> Path:
    p = Path(str(number))
    if p.suffix == ".toml":
        return p
    return CASES_DIR / f"case{number}.toml"


def _num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def load_case(number: int | str) -> Case:
    """Read and validate a case file (ConfigError names the file and field)."""
    path = case_path(number)
    src = str(path)
    if not path.is_file():
        known = sorted(p.stem for p in CASES_DIR.glob("case*.toml"))
        raise ConfigError(src, None, f"no such case; known: {', '.join(known)}")
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as err:
        raise ConfigError(src, None, f"invalid TOML: {err}") from None
    for key in ("number", "title", "route", "controllers"):
        if key not in data:
            raise ConfigError(src, key, "missing required field")
    route = dict(data["route"])
    parse_route(route, src)  # the route table is a route file's
    actors = []
    for i, a in enumerate(data.get("actors", [])):
        where = f"actors[{i}]"
        unknown = set(a) - ACTOR_FIELDS
        if unknown:
            raise ConfigError(src, f"{where}.{sorted(unknown)[0]}", f"unknown field; known: {', '.join(sorted(ACTOR_FIELDS))}")
        if a.get("kind", "car") not in ACTOR_KINDS:
            raise ConfigError(src, f"{where}.kind", f"must be one of {', '.join(ACTOR_KINDS)}")
        if a.get("frame", "route") not in ("route", "map"):
            raise ConfigError(src, f"{where}.frame", "must be 'route' or 'map'")
        if a.get("facing", "motion") not in ("motion", "route", "oncoming"):
            raise ConfigError(src, f"{where}.facing", "must be 'motion', 'route' or 'oncoming'")
        keys = a.get("keys")
        if not isinstance(keys, list) or not keys or not all(
                isinstance(k, list) and len(k) == 3 and all(_num(v) for v in k) for k in keys):
            raise ConfigError(src, f"{where}.keys", "must be a non-empty list of [t_s, s_or_x_m, d_or_y_m]")
        ts = [k[0] for k in keys]
        if ts[0] < 0 or any(b < a_ for a_, b in zip(ts, ts[1:])):
            raise ConfigError(src, f"{where}.keys", "times must start at >= 0 and never decrease")
        for name in ("at_m", "yield_m", "yield_cone_rad"):
            if name in a and (not _num(a[name]) or a[name] < 0):
                raise ConfigError(src, f"{where}.{name}", "must be a non-negative number")
        actors.append(CaseActor(id=str(a.get("id", f"actor{i}")), kind=a.get("kind", "car"),
                                at_m=float(a.get("at_m", 0.0)), frame=a.get("frame", "route"),
                                keys=tuple(tuple(float(v) for v in k) for k in keys),
                                facing=a.get("facing", "motion"), yield_m=float(a.get("yield_m", 0.0)),
                                yield_cone_rad=float(a.get("yield_cone_rad", 0.8))))
    ctrls = []

    for i, c in enumerate(data["controllers"]):
        if "agent" not in c:
            raise ConfigError(src, f"controllers[{i}].agent", "missing required field")
        try:
            check_name(c["agent"])
        except ConfigError as err:
            raise ConfigError(src, f"controllers[{i}].agent", err.args[-1] if err.args else str(err)) from None
        ctrls.append(CaseController(label=str(c.get("label", c["agent"])), agent=c["agent"],
                                    preset_override=dict(c.get("preset_override", {}))))
    monitor = dict(data.get("monitor", {}))
    known = {f.name for f in dataclasses.fields(MonitorConfig)}
    for key in monitor:
        if key not in known:
            raise ConfigError(src, f"monitor.{key}", f"unknown field; known: {', '.join(sorted(known))}")
    return Case(number=int(data["number"]), title=data["title"], paper=data.get("paper", ""),
                description=data.get("description", ""), route=route, actors=tuple(actors),
                controllers=tuple(ctrls), agent=dict(data.get("agent", {})), monitor=monitor,
                paper_outcome=dict(data.get("paper_outcome", {})), figures=dict(data.get("figures", {})),
                source=src)


# ------------------------------------------------------- preset overrides
def _merge(base: dict, over: dict) -> dict:
    out = dict(base)
    for k, v in over.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")


def dump_toml(data: dict, prefix: str = "") -> str:
    """A nested dict of scalars, lists and tables as TOML (enough for presets)."""
    plain = [f"{k} = {_toml_value(v)}" for k, v in data.items() if not isinstance(v, dict)]
    out = "\n".join(plain) + ("\n" if plain else "")
    for k, v in data.items():
        if isinstance(v, dict):
            name = f"{prefix}.{k}" if prefix else k
            out += f"\n[{name}]\n" + dump_toml(v, name)
    return out


def overridden_preset(agent_name: str, override: dict, dest: Path) -> Path | None:
    """The agent's default preset with ``override`` merged in, validated and
    written to ``dest`` (a TOML file); None when there is nothing to override."""
    if not override:
        return None

    base_name = controller_preset_of(agent_name)
    if base_name is None:
        raise ConfigError("preset_override", None, f"agent '{agent_name}' has no controller preset to override")
    base = tomllib.loads(preset_path(base_name).read_text())
    dest.parent.mkdir(parents=True, exist_ok=True)
    dest.write_text(f"# {base_name} with the case's override {json.dumps(override)}\n" + dump_toml(_merge(base, override)))
    load_preset(dest)  # validated like any preset
    return dest


# ------------------------------------------------------ the scene actors
@dataclass
class _LiveActor(ScriptedActor):
    spec: CaseActor | None = None
    paused_s: float = 0.0
    waiting: bool = False


class CaseEventRunner(EventRunner):
    """The world's event runner plus the case's actors: triggered by route
    progress, moved along their keys by their own clock, which stops while a
    rule-based actor waits for the ego. Logs every actor's pose at 10 Hz."""

    def __init__(self, plans, actors: tuple[CaseActor, ...]):
        super().__init__(plans)
        self.case_actors = list(actors)
        self._waiting = list(range(len(actors)))
        self._frames: dict = {}
        self.poses: list[tuple] = []
        """(t, id, x, y, yaw, speed, length, width, waiting)"""
        self._n = 0

    def update(self, world, frozen: set[str] = frozenset()) -> None:
        for i in list(self._waiting):
            spec = self.case_actors[i]
            if world.route_s >= spec.at_m:
                self._waiting.remove(i)
                keys = np.array(spec.keys, dtype=np.float64)
                keys[:, 0] += world.t
                a = _LiveActor(spec.id, spec.kind, keys, hold=True, spec=spec)
                self._spawn(world, a)
                self.actors.append(a)
        ex, ey = world.plant.box_centre()
        for a in self.actors:
            if isinstance(a, _LiveActor) and a.spec.yield_m > 0 and a.last_xy is not None and not a.gone:
                dx, dy = ex - a.last_xy[0], ey - a.last_xy[1]
                ang = abs(math.atan2(math.sin(math.atan2(dy, dx) - a.last_yaw), math.cos(math.atan2(dy, dx) - a.last_yaw)))
                a.waiting = math.hypot(dx, dy) <= a.spec.yield_m and ang <= a.spec.yield_cone_rad
                if a.waiting:
                    a.paused_s += world.cfg.step_s
        super().update(world, frozen)
        if self._n % 2 == 0:
            for a in self.actors:
                if isinstance(a, _LiveActor) and a.last_xy is not None and not a.gone:
                    _, length, width = ACTOR_KINDS[a.kind]
                    self.poses.append((round(world.t, 3), a.sumo_id, round(a.last_xy[0], 3), round(a.last_xy[1], 3),
                                       round(a.last_yaw, 4), round(a.speed, 3), length, width, int(a.waiting)))
        self._n += 1

    def _route_to_map(self, route, s: float, d: float) -> tuple[float, float, float]:
        """Route frame -> map with the normal of the heading interpolated
        along the route (the world's segment-wise frame jumps at polyline
        vertices, which makes an offset path jerk around corners)."""
        key = id(route)
        if key not in self._frames:
            yaw = np.unwrap(np.asarray(route.yaw, dtype=np.float64))
            self._frames = {key: (np.asarray(route.points, dtype=np.float64), np.asarray(route.s, dtype=np.float64),
                                  yaw)}
        pts, ss, yaw = self._frames[key]
        # heading at s: the mean of the adjacent segments' headings, blended linearly
        mid = 0.5 * (ss[:-1] + ss[1:])
        h = float(np.interp(s, mid, yaw[:-1]))
        if s < ss[0] or s > ss[-1]:  # beyond the ends: straight on
            end = 0 if s < ss[0] else -1
            h = float(yaw[0] if end == 0 else yaw[-2])
            x = pts[end, 0] + (s - ss[end]) * math.cos(h)
            y = pts[end, 1] + (s - ss[end]) * math.sin(h)
        else:
            x, y = float(np.interp(s, ss, pts[:, 0])), float(np.interp(s, ss, pts[:, 1]))
        return x - d * math.sin(h), y + d * math.cos(h), h

    def _pose(self, world, a):
        if not isinstance(a, _LiveActor):
            return super()._pose(world, a)
        keys, spec = a.keys, a.spec
        t = world.t - a.paused_s

        def at(tt):
            u = float(np.interp(tt, keys[:, 0], keys[:, 1]))
            v = float(np.interp(tt, keys[:, 0], keys[:, 2]))
            if spec.frame == "map":
                return u, v, None
            return self._route_to_map(world.route, u, v)

        x, y, yaw_route = at(t)
        dt = 0.1
        x2, y2, _ = at(t + dt)
        speed = 0.0 if a.waiting else math.hypot(x2 - x, y2 - y) / dt
        if speed > 0.05:
            yaw = math.atan2(y2 - y, x2 - x)
        elif a.last_xy is not None and spec.facing == "motion":
            yaw = a.last_yaw
        else:
            base = yaw_route if yaw_route is not None else 0.0
            yaw = base + (math.pi if spec.facing == "oncoming" else 0.0)
            yaw = math.atan2(math.sin(yaw), math.cos(yaw))
        return x, y, yaw, speed


# -------------------------------------------------------------- running
def run_case(number: int | str, out: Path, controllers: list[str] | None = None, traces: bool = True,
             figures: bool = True) -> dict:
    """Drive every controller of the case through its scene; write
    DIR/case.json (+ records/, traces/, actors/, figures). ``controllers``
    picks some labels or agent names (default: all of the case's)."""
    from ..running.episode import run_episode, setup_route  # lazy: loads casadi, cv2, traci

    case = load_case(number)
    out = Path(out)
    spec = parse_route(case.route, case.source)
    setup = setup_route(spec)
    mcfg = MonitorConfig(**case.monitor)
    chosen = [c for c in case.controllers if not controllers or c.label in controllers or c.agent in controllers]
    if controllers and not chosen:
        raise ConfigError("--controllers", None, f"none of {controllers} in case {case.number} "
                                                 f"(it has: {', '.join(c.label for c in case.controllers)})")
    entries = []
    for c in chosen:
        slug = "".join(ch if ch.isalnum() else "_" for ch in c.label.lower()).strip("_")
        kwargs = json.loads(json.dumps(case.agent))
        preset = overridden_preset(c.agent, c.preset_override, out / "presets" / f"{slug}.toml")
        if preset is not None:
            kwargs["preset"] = str(preset)
        runners: list[CaseEventRunner] = []

        def hook(world, _runners=runners):
            world.events = CaseEventRunner(world.events.plans, case.actors)
            _runners.append(world.events)

        trace = out / "traces" / f"case{case.number}__{slug}.parquet" if traces else None
        rec = run_episode(setup, c.agent, spec.seed, spec.density, trace_path=trace, agent_kwargs=kwargs,
                          monitor_config=mcfg, world_hook=hook)
        rec["case"], rec["controller_label"] = case.number, c.label
        write_json_atomic(out / "records" / f"case{case.number}__{slug}.json", rec)
        poses = runners[0].poses if runners else []
        _write_poses(out / "actors" / f"case{case.number}__{slug}.csv", poses)
        m = rec["metrics"]
        entries.append({
            "controller": c.label, "agent": c.agent, "preset_override": c.preset_override,
            "status": rec["status"], "reason": rec["reason"],
            "min_distance_m": None if m.get("min_distance_m") in (None, math.inf) else round(float(m["min_distance_m"]), 3),
            "min_distance_actor": m.get("min_distance_actor"),
            "min_ttc_s": m.get("min_ttc_s"),
            "infractions": [{k: i.get(k) for k in ("type", "t", "actor_id", "actor_class", "penalty")}
                            for i in rec["infractions"]],
            "route_completion": rec["route_completion"], "driving_score": rec["driving_score"],
            "sim_time_s": rec["sim_time_s"], "blocked_by": rec.get("blocked_by", []),
            "record": f"records/case{case.number}__{slug}.json",
            "trace": f"traces/case{case.number}__{slug}.parquet" if traces else None,
            "actors": f"actors/case{case.number}__{slug}.csv",
            "paper": case.paper_outcome.get(c.label),
            "actors_waiting_at_end": _waiting_at_end(out / "actors" / f"case{case.number}__{slug}.csv"),
        })
    result = {"case": case.number, "title": case.title, "paper": case.paper, "description": case.description,
              "source": str(Path(case.source).resolve().relative_to(SCENARIOS_DIR.parent))
              if Path(case.source).resolve().is_relative_to(SCENARIOS_DIR.parent) else case.source,
              "route": case.route["id"], "route_length_m": round(setup.route.length_m, 2),
              "monitor": case.monitor, "agent_settings": case.agent, "controllers": entries}
    write_json_atomic(out / "case.json", result)
    if figures:
        result = redraw(out)
    return result


def redraw(out: Path) -> dict:
    """(Re)draw the figures of a finished case folder from its case.json,
    traces and actor logs; returns the updated case.json."""
    from ..report.case_figures import case_figures  # lazy: loads matplotlib
    from ..running.episode import setup_route  # lazy: loads casadi, cv2, traci

    out = Path(out)
    result = json.loads((out / "case.json").read_text())
    case = load_case(SCENARIOS_DIR.parent / result["source"] if not Path(result["source"]).is_absolute()
                     else result["source"])
    setup = setup_route(parse_route(case.route, case.source))
    for e in result["controllers"]:
        e.setdefault("actors_waiting_at_end", _waiting_at_end(out / e["actors"]))
    result["figures"] = case_figures(case, result, out, setup.route)
    write_json_atomic(out / "case.json", result)
    return result


def _waiting_at_end(path: Path) -> list[str]:
    """The rule-based case actors that were standing, waiting for the ego, at
    the end of the run (with the ego standing too: a mutual standstill)."""
    import pandas as pd  # lazy: loads pandas

    if not Path(path).is_file():
        return []
    df = pd.read_csv(path)
    if df.empty:
        return []
    last = df[df["t"] == df["t"].max()]
    return sorted(last.loc[last["waiting"] == 1, "id"].astype(str))


def _write_poses(path: Path, poses: list[tuple]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    lines = ["t,id,x,y,yaw,speed,length,width,waiting"]
    lines += [",".join(str(v) for v in p) for p in poses]
    path.write_text("\n".join(lines) + "\n")


def read_poses(path: Path):
    import pandas as pd  # lazy: loads pandas

    return pd.read_csv(path)
