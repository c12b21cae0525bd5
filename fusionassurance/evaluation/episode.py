"""One route, one agent, one seed: the closed loop and its record.

    every 0.05 s:  [agent step every 2nd]  observe -> agent.act -> trace row
                   world.step(command)     plant, moveToXY, traffic, SUMO
                   monitor.update(...)     infractions, termination, safety
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import time
import traceback
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..agents.registry import make_agent
from ..control import codegen
from ..control.command import Command
from ..world.network import RoadNetwork
from ..world.route import PlannedRoute, RouteSpec, plan_route
from ..world.simulation import SumoError, World, WorldConfig, world_signature
from ..world.town import TownInfo, load_town, town_for_net
from .abilities import score_events
from .metrics import comfort
from .monitor import FAILED, MonitorConfig, RouteMonitor
from .. import numerics
from .records import route_sha256, software_versions, source_sha256
from .scoring import SCORER_REVISION

TRACE_COLUMNS = ("t", "x", "y", "yaw", "vx", "vy", "omega", "accel", "steer", "cmd_accel", "cmd_steer",
                 "route_s", "lateral_m", "n_actors")
"""the trace's deterministic core (hashed into trace_sha256); the parquet file
adds speed_limit_mps, lane_id, wall_*_ms timings and dbg_* agent debug fields"""
RECORD_VERSION = 2
WALL_FIELDS = ("wall_time_s", "wall_split_s")
"""record fields that measure the machine, not the run: excluded when two
runs of the same seed are compared"""


@dataclass
class EpisodeSetup:
    spec: RouteSpec
    network: RoadNetwork
    route: PlannedRoute
    town: TownInfo


def setup_route(spec: RouteSpec, network: RoadNetwork | None = None) -> EpisodeSetup:
    """Load the network and plan the route (raises ConfigError on bad input)."""
    net = network or RoadNetwork(spec.net_path)
    route = plan_route(spec, net)
    if spec.town:
        town = load_town(spec.town)
    else:
        car_len = sum(l.shape.shape[0] and float(np.hypot(*np.diff(l.shape, axis=0).T).sum())
                      for l in net.lanes.values() if l.allows_cars and not l.internal)
        town = town_for_net(net.path, car_len)
    return EpisodeSetup(spec, net, route, town)


def trace_digest(trace: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(trace, dtype=np.float64).tobytes()).hexdigest()


class _EvalWorld(World):
    """The World with extra SUMO options (e.g. --fcd-output) on its command."""

    def __init__(self, *args, extra_sumo_args: tuple[str, ...] = (), **kwargs):
        super().__init__(*args, **kwargs)
        self.extra_sumo_args = tuple(extra_sumo_args)

    def sumo_command(self) -> list[str]:
        return super().sumo_command() + list(self.extra_sumo_args)


def fcd_args(path: Path) -> tuple[str, ...]:
    """SUMO's own floating-car-data output of every vehicle and person at
    every step (the ego's id is 'ego'); a name ending in .gz is compressed.

    No FCD option can make this output survive a SUMO vehicle without a lane (issue 26): SUMO 1.28's
    MSFCDExport::write reads veh->getLane() of every vehicle it shows (on the road, parked, or moved by
    moveToXY), for the lane attribute and, whatever --fcd-output.attributes says, for the persons it may
    carry (also with --person-fcd-output), so a vehicle that moveToXY puts off every lane before it was ever
    on one (myLane is then null) crashes SUMO (SIGSEGV) in the next step's output. The world must never
    leave one so: scripted event vehicles are first inserted on a lane (world/events.py)."""
    return ("--fcd-output", str(path), "--fcd-output.geo", "false")


# ----------------------------------------------------------- agent config
def _config_of(obj, depth: int = 0) -> dict:
    out = {}
    for key, val in sorted(vars(obj).items()):
        if dataclasses.is_dataclass(val) and not isinstance(val, type):
            out[key] = dataclasses.asdict(val)
        elif depth < 1 and type(val).__module__.startswith("fusionassurance") and hasattr(val, "__dict__"):
            sub = _config_of(val, depth + 1)
            if sub:
                out[key] = sub
    return out


def agent_config(agent, kwargs: dict | None = None) -> dict:
    """What defines an agent's behaviour: its class, the keyword arguments it
    was made with, and the dataclass settings it (or its parts) hold; an agent
    may define config() to say it exactly."""
    cfg = {"class": f"{type(agent).__module__}.{type(agent).__qualname__}", "kwargs": kwargs or {}}
    if callable(getattr(agent, "config", None)):
        cfg["config"] = agent.config()
    else:
        cfg["config"] = _config_of(agent)
    return json.loads(json.dumps(cfg, sort_keys=True, default=str))


def config_hash(cfg: dict) -> str:
    return hashlib.sha256(json.dumps(cfg, sort_keys=True, default=str).encode()).hexdigest()[:16]


def resume_key(cfg: dict) -> str:
    """What a resumed batch compares to keep a record: the hash of the agent
    configuration without where its checkpoint file lies (its path, absolute,
    differs between clones; its content hash ``checkpoint_sha256`` stays), so a
    fresh clone in any folder, or a candidate checkpoint copied to the shipped
    path, keeps the records of the same weights and settings."""
    from .records import json_safe

    cfg = json_safe(json.loads(json.dumps(cfg, default=str)))  # as a record stores it (inf -> 'inf')
    for part in ("config", "kwargs"):
        if isinstance(cfg.get(part), dict):
            cfg[part].pop("checkpoint", None)
    return config_hash(cfg)


def _scalar(v):
    if isinstance(v, (bool, np.bool_)):
        return float(v)
    if isinstance(v, (int, float, np.integer, np.floating)):
        return float(v)
    if isinstance(v, str):
        return v
    return None


def _actors_json(actors) -> str:
    """The observed actors of a step, compact, for replays (viz.replay):
    [[x, y, yaw, length, width, class initial, speed], ...]."""
    return json.dumps([[round(a.x, 2), round(a.y, 2), round(a.yaw, 3), round(a.length, 2), round(a.width, 2),
                        a.cls[:1], round(a.speed, 2)] for a in actors], separators=(",", ":"))


# ---------------------------------------------------------------- episode
def run_episode(setup: EpisodeSetup, agent_name: str, seed: int, density: float | None = None,
                gui: bool = False, trace_path: Path | None = None, agent_kwargs: dict | None = None,
                max_sim_s: float | None = None, fcd_path: Path | None = None,
                monitor_config: MonitorConfig | None = None, profile: dict | None = None,
                world_hook=None) -> dict:
    """Drive the route; never raises for a SUMO or agent failure mid-route:
    the record says what happened. ``profile``, if given, is filled with the
    wall-time split (sumo, observation, agent, scoring) [s] and the
    real-time factor; it is kept out of the record so that the same seed
    gives the same record. ``world_hook(world)``, if given, is called once
    on the world before it starts (a corner case adds its actors there)."""
    spec, route = setup.spec, setup.route
    density = spec.density if density is None else float(density)
    wall0 = time.perf_counter()
    codegen.forget_use()
    numerics.forget_torch()
    agent = make_agent(agent_name, **(agent_kwargs or {}))
    a_cfg = agent_config(agent, agent_kwargs)
    monitor = RouteMonitor(route.length_m, monitor_config or MonitorConfig(), route=route, network=setup.network)
    rows: list[tuple] = []
    extra: list[dict] = []
    debug_reasons: dict[str, int] = {}
    split = {"sumo_s": 0.0, "observation_s": 0.0, "agent_s": 0.0, "scoring_s": 0.0}
    if fcd_path is not None:
        Path(fcd_path).parent.mkdir(parents=True, exist_ok=True)
    world = _EvalWorld(route, setup.network, setup.town, seed, density, WorldConfig(gui=gui),
                       extra_sumo_args=fcd_args(Path(fcd_path)) if fcd_path is not None else ())
    if world_hook is not None:
        world_hook(world)
    error = None
    events: list[dict] = []
    pc = time.perf_counter
    try:
        agent.reset(route, seed)
        world.start()
        cmd = Command(0.0, 0.0)
        limit = monitor.timeout_s if max_sim_s is None else min(max_sim_s, monitor.timeout_s)
        signals = None
        while True:
            if world.step_count % world.cfg.agent_period_steps == 0:
                t0 = pc()
                obs = world.observe()
                t1 = pc()
                cmd = agent.act(obs)
                info = agent.debug_info() or {}
                t2 = pc()
                split["observation_s"] += t1 - t0
                split["agent_s"] += t2 - t1
                signals = {(l.tls_id, l.link_index): l.state for l in obs.lights}
                reason = str(info.get("reason", "")).split(":")[0]
                if reason:
                    debug_reasons[reason] = debug_reasons.get(reason, 0) + 1
                e = obs.ego
                rows.append((obs.t, e.x, e.y, e.yaw, e.vx, e.vy, e.omega, e.accel, e.steer, cmd.accel, cmd.steer,
                             obs.route_s, obs.lateral_offset_m, float(len(obs.actors))))
                row = {"speed_limit_mps": obs.speed_limit_mps, "lane_id": obs.lane_id,
                       "wall_observe_ms": 1e3 * (t1 - t0), "wall_agent_ms": 1e3 * (t2 - t1),
                       "actors_json": _actors_json(obs.actors)}
                for k, v in info.items():
                    sv = _scalar(v)
                    if sv is not None:
                        row[f"dbg_{k}"] = sv
                extra.append(row)
            t0 = pc()
            world.step(cmd)
            t1 = pc()
            out = monitor.update(world.t, world.ego_state(), world.route_s, world.lateral_m, world.scored_actors(),
                                 signals)
            split["sumo_s"] += t1 - t0
            split["scoring_s"] += pc() - t1
            signals = None
            if out:
                break
            if world.t >= limit - 1e-9:
                if max_sim_s is not None and world.t < monitor.timeout_s:
                    monitor.stop(f"stopped at max_sim_s={max_sim_s}", world.t)
                break
    except SumoError as exc:
        error = str(exc)
        monitor.fail(error, world.t)
    except Exception as exc:  # an agent bug must not lose the batch
        error = f"{type(exc).__name__}: {exc}"
        monitor.fail(error, world.t)
        error += "\n" + traceback.format_exc(limit=8)
    finally:
        try:
            events = [dict(e) for e in getattr(world, "event_log", lambda: [])()]
            contact_log = list(world.contacts.log)
            walkers_removed = list(world.yielding.removed) if world.yielding is not None else []
        except Exception:  # noqa: BLE001 - a broken event log must not lose the record
            events, contact_log, walkers_removed = [], [], []
        world.close()
        agent.close()
    trace = np.array(rows, dtype=np.float64).reshape(-1, len(TRACE_COLUMNS))
    if trace_path is not None and len(trace):
        _write_trace(Path(trace_path), trace, extra)
    m = monitor.as_dict()
    speeds = np.hypot(trace[:, 4], trace[:, 5]) if len(trace) else np.zeros(1)
    metrics = {
        **m.pop("safety"),
        **comfort(trace[:, 0], trace[:, 4], trace[:, 5], trace[:, 6], monitor.cfg.bounds, yaw=trace[:, 3]),
        "progress_m": m.pop("progress_m"), "progress_ratio": round(monitor.max_s / max(route.length_m, 1e-9), 4),
        "distance_driven_m": m.pop("distance_driven_m"), "mean_speed_mps": round(float(np.mean(speeds)), 4),
    }
    wall = time.perf_counter() - wall0
    rec = {
        "version": RECORD_VERSION,
        "route_id": spec.id, "town": setup.town.name, "agent": agent_name,
        "agent_config_hash": config_hash(a_cfg), "agent_config": a_cfg, "world": world_signature(world.cfg),
        "seed": int(seed),
        "density": density, "weather": spec.weather, "daylight": spec.daylight,
        "route_length_m": round(route.length_m, 3),
        **m,
        "metrics": metrics,
        "events": score_events(events, m["infractions"], m["status"], m["end_t"], m["standing_since_t"]),
        "sim_time_s": round(world.t, 3), "steps": world.step_count,
        "wall_time_s": round(wall, 3),
        "trace_sha256": trace_digest(trace),
        "agent_reasons": dict(sorted(debug_reasons.items())),
        "versions": software_versions(),
        "numerics": {**numerics.fingerprint(), "codegen": codegen.used()},
        # what the record signs: a resume drives it again when its route file or scorer revision is not the tree's
        "route_sha256": route_sha256(spec), "scorer_revision": SCORER_REVISION, "source_sha256": source_sha256(),
        "world_log": {"contacts": contact_log,
                      "walkers_removed": [{"t": t, "person_id": pid} for t, pid in walkers_removed]},
        "error": error,
    }
    if monitor.outcome == FAILED and not error:
        rec["error"] = monitor.reason
    if profile is not None:
        profile.update({k: round(v, 4) for k, v in split.items()})
        profile.update({"wall_s": round(wall, 4), "sim_s": round(world.t, 3), "steps": world.step_count,
                        "agent_steps": len(rows),
                        "real_time_factor": round(world.t / wall, 3) if wall > 0 else math.inf})
    return rec


def _write_trace(path: Path, trace: np.ndarray, extra: list[dict]) -> None:
    import pandas as pd

    path.parent.mkdir(parents=True, exist_ok=True)
    df = pd.DataFrame(trace, columns=TRACE_COLUMNS)
    if extra:
        df = pd.concat([df, pd.DataFrame(extra)], axis=1)
    tmp = path.with_name(path.name + ".tmp")
    df.to_parquet(tmp, index=False)
    tmp.replace(path)
