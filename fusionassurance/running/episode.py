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

from ..agents import plugins
from ..agents.base import settings_of
from ..agents.registry import make_agent
from ..control import codegen
from ..core import numerics
from ..core.command import Command
from ..scoring.abilities import score_events
from ..scoring.leaderboard import SCORER_REVISION
from ..scoring.metrics import comfort
from ..scoring.monitor import FAILED, MonitorConfig, RouteMonitor
from ..scoring.settings import scoring_overrides
from ..scoring.records import json_safe, route_sha256, software_versions, source_sha256
from ..world.network import RoadNetwork
from ..world.observation import Observation
from ..world.route import PlannedRoute, RouteSpec, plan_route
from ..world.settings import WorldConfig
from ..world.simulation import SumoError, World, world_signature
from ..world.town import TownInfo, load_town, town_for_net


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
        main = set(net.car_components[0])  # the part background trips use (world.traffic, "trips")
        car_len = sum(l.shape.shape[0] and float(np.hypot(*np.diff(l.shape, axis=0).T).sum())
                      for l in net.lanes.values() if l.allows_cars and not l.internal and l.edge_id in main)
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
def agent_config(agent, kwargs: dict | None = None) -> dict:
    """What defines an agent's behaviour: its class, the keyword arguments it
    was made with, and the dataclass settings it (or its parts) hold; an agent
    may define config() to say it exactly. An agent made of plug-ins
    (``fusionassurance.agents.plugins``) lists them under ``plugins``, each with
    the SHA-256 of its file, so a changed plug-in is another configuration."""
    cfg = {"class": f"{type(agent).__module__}.{type(agent).__qualname__}", "kwargs": kwargs or {}}
    if callable(getattr(agent, "config", None)):
        cfg["config"] = agent.config()
    else:
        cfg["config"] = settings_of(agent)
    prints = plugins.fingerprint(agent)
    if prints:  # a user's code (plug-in agent or controller): its file's content hash is part of the configuration
        cfg["plugins"] = prints
        if prints[0]["role"] == "agent":  # its module's name is made up (plugins._load_module): name the file
            cfg["class"] = f"{prints[0]['file']}:{type(agent).__qualname__}"
    return json.loads(json.dumps(cfg, sort_keys=True, default=str))


def config_hash(cfg: dict) -> str:
    return hashlib.sha256(json.dumps(cfg, sort_keys=True, default=str).encode()).hexdigest()[:16]


#: the one-line subclasses the registered oracle and network rows had until they became compositions
#: (``PlannerAgent``: a planner + a controller, the row's keyword arguments in the registry). A record
#: made by one is of the same agent as the composed class: its settings (controller, checkpoint) are in
#: its configuration, which the key compares.
RETIRED_CLASSES = {
    **{f"fusionassurance.agents.oracle.{c}": "fusionassurance.agents.oracle.OracleAgent"
       for c in ("OraclePidAgent", "OracleInterfuserAgent", "OracleMpcAgent", "OracleMpcPfAgent")},
    **{f"fusionassurance.agents.network.{c}": "fusionassurance.agents.network.NetworkAgent"
       for c in ("FusionAssuranceAgent", "InterfuserNetworkAgent", "NetworkPidAgent", "NetworkMpcAgent",
                 "HistogramPidAgent", "HistogramMpcAgent", "HistogramMpcPfAgent")},
}


#: settings added after records were made, with the value those records' agents behaved by: a record's
#: configuration without the key, and one with the key at this value, are the same agent (matched by field name
#: anywhere in the configuration: keep these names unique to their field)
LATER_DEFAULTS: dict[str, object] = {"predict_motion": True, "speed_bound": False, "speed_bound_margin_mps": 0.5,
                                     "speed_bound_stand_mps": 0.05, "user_net_limit_share": 0.9,
                                     "user_net_nudge_past_walkers": False, "user_net_link_foes": True,
                                     "user_net_nudge_past_merging": True, "user_net_steer_lat_accel_mps2": 3.0,
                                     "user_net_steer_min_mps": 2.0, "user_net_own_arc": True,
                                     "user_net_curve_brake": True, "user_net_arc_s": 1.5,
                                     "user_net_ignore_followers": True, "user_net_curve_brake_min_mps2": 1.5}


def _drop_later_defaults(d):
    if isinstance(d, dict):
        return {k: _drop_later_defaults(v) for k, v in d.items()
                if not (k in LATER_DEFAULTS and v == LATER_DEFAULTS[k])}
    return d


def resume_key(cfg: dict) -> str:
    """What a resumed batch compares to keep a record: the hash of the agent
    configuration without where its checkpoint file lies (its path, absolute,
    differs between clones; its content hash ``checkpoint_sha256`` stays), so a
    fresh clone in any folder, or a candidate checkpoint copied to the shipped
    path, keeps the records of the same weights and settings."""
    cfg = json_safe(json.loads(json.dumps(cfg, default=str)))  # as a record stores it (inf -> 'inf')
    cfg = _drop_later_defaults(cfg)
    if cfg.get("class") in RETIRED_CLASSES:
        cfg["class"] = RETIRED_CLASSES[cfg["class"]]
    for part in ("config", "kwargs"):
        if isinstance(cfg.get(part), dict):
            cfg[part].pop("checkpoint", None)
    if cfg.get("plugins"):  # a plug-in is its class and its file's content, wherever the file lies
        for p in cfg["plugins"]:
            p.pop("file", None)
            p["spec"] = plugins.portable(p.get("spec"))
        cfg.pop("class", None)
        for part, keys in (("kwargs", ("plugin", "preset", "controller")), ("config", ("controller_preset",))):
            if isinstance(cfg.get(part), dict):
                for key in keys:
                    if key in cfg[part]:
                        cfg[part][key] = plugins.portable(cfg[part][key])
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
    """The observed actors of a step, compact, for replays (report.replay):
    [[x, y, yaw, length, width, class initial, speed], ...]."""
    return json.dumps([[round(a.x, 2), round(a.y, 2), round(a.yaw, 3), round(a.length, 2), round(a.width, 2),
                        a.cls[:1], round(a.speed, 2)] for a in actors], separators=(",", ":"))


# ---------------------------------------------------------------- episode
class Episode:
    """One route driven step by step: the world, the scorer and the trace,
    with the agent left to the caller (``run_episode`` is this loop with an
    agent; ``api.make_world`` and the gymnasium environment hand it to a
    user's own loop).

    ``start()`` starts SUMO and runs the world to its first agent step (one
    0.05 s step with a zero command, as every evaluated route begins);
    ``observe()`` gives that step's ``Observation``; ``step(cmd)`` applies
    ``cmd`` for one agent period (``WorldConfig.agent_period_steps`` SUMO
    steps, 0.1 s), scoring every SUMO step, and returns the route's outcome
    once it has ended (None before). A SUMO failure ends the route as
    'failed' (``error`` says why) instead of raising. ``score()`` is the
    score so far; ``close()`` (or the ``with`` block) ends SUMO.

    ``max_sim_s`` cuts the route short (status 'stopped'); ``monitor_config``,
    ``world_config`` (world.settings; None: the default world), ``fcd_path``,
    ``gui`` and ``world_hook(world)`` (called once before SUMO
    starts) are as for ``run_episode``."""

    def __init__(self, setup: EpisodeSetup, seed: int, density: float | None = None, *, gui: bool = False,
                 max_sim_s: float | None = None, fcd_path: Path | None = None,
                 monitor_config: MonitorConfig | None = None, world_hook=None,
                 world_config: WorldConfig | None = None):
        self.setup = setup
        route = setup.route
        self.seed = int(seed)
        self.density = setup.spec.density if density is None else float(density)
        self.max_sim_s = max_sim_s
        self.monitor = RouteMonitor(route.length_m, monitor_config or MonitorConfig(), route=route,
                                    network=setup.network)
        if fcd_path is not None:
            Path(fcd_path).parent.mkdir(parents=True, exist_ok=True)
        self.world = _EvalWorld(route, setup.network, setup.town, self.seed, self.density, dataclasses.replace(world_config or WorldConfig(), gui=gui),
                                extra_sumo_args=fcd_args(Path(fcd_path)) if fcd_path is not None else ())
        if world_hook is not None:
            world_hook(self.world)
        self.limit_s = self.monitor.timeout_s if max_sim_s is None else min(max_sim_s, self.monitor.timeout_s)
        """the simulated time at which the route ends at the latest [s]"""
        self.rows: list[tuple] = []
        """one ``TRACE_COLUMNS`` row per agent step"""
        self.split = {"sumo_s": 0.0, "scoring_s": 0.0}
        """wall time spent in SUMO (world.step) and in the scorer [s]"""
        self.error: str | None = None
        """why SUMO failed, when it did"""
        self.event_log: list[dict] = []
        self.contact_log: list = []
        self.walkers_removed: list = []
        self.gridlock_removed: list = []
        self.signals_rebuilt: list[str] = []
        self.demand = "town"
        self.route_traffic: dict = {}
        self._obs: Observation | None = None
        self._ended = False
        self._started = False
        self._closed = False

    # ------------------------------------------------------------ views
    @property
    def done(self) -> bool:
        """The route has ended (any outcome), or the episode is closed."""
        return self._ended or self._closed

    @property
    def outcome(self) -> str | None:
        """The route's status once it ended ('completed', 'blocked', ...), else None."""
        return self.monitor.outcome

    @property
    def t(self) -> float:
        """simulation time [s]"""
        return self.world.t

    def trace(self) -> np.ndarray:
        """The trace so far: (agent steps, ``len(TRACE_COLUMNS)``) float64."""
        return np.array(self.rows, dtype=np.float64).reshape(-1, len(TRACE_COLUMNS))

    def score(self) -> dict:
        """The score so far: status (None while running), reason, t, route_s,
        route_completion [%], infraction_score, driving_score, infractions
        (dicts, with their penalties), outside_lanes_pct."""
        m = self.monitor
        return {"status": m.outcome, "reason": m.reason, "t": float(self.world.t), "route_s": float(m.max_s),
                "route_completion": float(m.route_completion), "infraction_score": float(m.infraction_score),
                "driving_score": float(m.driving_score), "infractions": [i.as_dict() for i in m.infractions],
                "outside_lanes_pct": float(m.outside_lanes_pct)}

    # ------------------------------------------------------------ steps
    def start(self) -> Observation | None:
        """Start SUMO and run to the first agent step; its observation (None
        when the route ended at once)."""
        if self._started:
            raise RuntimeError("the episode has started already")
        self._started = True
        try:
            self.world.start()
        except SumoError as exc:
            self.fail(str(exc))
            return None
        if self.world.step_count % self.world.cfg.agent_period_steps != 0:
            self._advance(Command(0.0, 0.0), None)  # every route begins so (the world starts with one step)
        return None if self.done else self.observe()

    def observe(self) -> Observation:
        """The ground truth of the current agent step (made once per step)."""
        if self._obs is None:
            self._obs = self.world.observe()
        return self._obs

    def step(self, cmd: Command) -> str | None:
        """Apply ``cmd`` until the next agent step (or the route's end);
        returns the outcome once the route has ended, else None."""
        if not self._started or self.done:
            raise RuntimeError("the episode is not running (start it; a route that has ended takes no steps)")
        obs = self.observe()
        signals = {(l.tls_id, l.link_index): l.state for l in obs.lights}
        e = obs.ego
        self.rows.append((obs.t, e.x, e.y, e.yaw, e.vx, e.vy, e.omega, e.accel, e.steer, cmd.accel, cmd.steer,
                          obs.route_s, obs.lateral_offset_m, float(len(obs.actors))))
        self._obs = None
        return self._advance(cmd, signals)

    def _advance(self, cmd: Command, signals) -> str | None:
        """SUMO steps with ``cmd`` (the scorer after each; ``signals`` only
        for the first) until the next agent step or the route's end."""
        world, monitor, pc = self.world, self.monitor, time.perf_counter
        try:
            while True:
                t0 = pc()
                world.step(cmd)
                t1 = pc()
                out = monitor.update(world.t, world.ego_state(), world.route_s, world.lateral_m,
                                     world.scored_actors(), signals)
                self.split["sumo_s"] += t1 - t0
                self.split["scoring_s"] += pc() - t1
                signals = None
                if out:
                    self._ended = True
                    return out
                if world.t >= self.limit_s - 1e-9:
                    if self.max_sim_s is not None and world.t < monitor.timeout_s:
                        monitor.stop(f"stopped at max_sim_s={self.max_sim_s}", world.t)
                    self._ended = True
                    return monitor.outcome
                if world.step_count % world.cfg.agent_period_steps == 0:
                    return None
        except SumoError as exc:
            return self.fail(str(exc))

    def fail(self, reason: str) -> str:
        """End the route as failed (an agent or SUMO error)."""
        if self.error is None:
            self.error = reason
        self._ended = True
        return self.monitor.fail(reason, self.world.t)

    def close(self) -> None:
        """End SUMO (idempotent); keeps the event log, the contacts and the
        walkers removed for the record."""
        if self._closed:
            return
        self._closed = True
        try:
            self.event_log = [dict(e) for e in getattr(self.world, "event_log", lambda: [])()]
            self.contact_log = list(self.world.contacts.log)
            self.walkers_removed = list(self.world.yielding.removed) if self.world.yielding is not None else []
            if self.world.traffic is not None:
                self.demand = self.world.traffic.mode
                self.gridlock_removed = list(self.world.traffic.removed)
            self.route_traffic = self.world.route_traffic_speed()
            self.signals_rebuilt = list(self.world.signals_rebuilt)
        except Exception:  # noqa: BLE001 - a broken event log must not lose the record
            self.event_log, self.contact_log, self.walkers_removed = [], [], []
        self.world.close()

    def __enter__(self) -> "Episode":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _error_line(exc: BaseException, agent=None) -> str:
    """The last line of ``exc``'s traceback, 'Type: message', and for a
    plug-in (``fusionassurance.agents.plugins``) the file and line it raised in."""
    return plugins.describe_error(exc, agent)


class StepLog:
    """What ``run_episode`` keeps of each agent step beside the trace: the
    wall time of observing and of acting, the agent's debug values (the
    trace's ``dbg_*`` columns and the record's ``agent_reasons``) and, when
    profiling, the agent's own split (``Agent.timings_ms``)."""

    def __init__(self, agent, with_parts: bool = False):
        self.agent = agent
        self.with_parts = with_parts
        self.split = {"observation_s": 0.0, "agent_s": 0.0}
        self.parts: dict[str, float] = {}
        """the agent's own split, summed [ms]"""
        self.rows: list[dict] = []
        """one row of extra trace columns per agent step"""
        self.reasons: dict[str, int] = {}
        self._last: dict[str, float] = {}

    def timed(self, key: str, fn, *args):
        """``fn(*args)``, its wall time added to ``split[key]``."""
        t0 = time.perf_counter()
        out = fn(*args)
        self._last[key] = dt = time.perf_counter() - t0
        self.split[key] += dt
        return out

    def after_act(self, obs: Observation) -> None:
        info = self.agent.debug_info() or {}
        if self.with_parts:
            for k, v in self.agent.timings_ms().items():
                self.parts[k] = self.parts.get(k, 0.0) + v
        reason = str(info.get("reason", "")).split(":")[0]
        if reason:
            self.reasons[reason] = self.reasons.get(reason, 0) + 1
        row = {"speed_limit_mps": obs.speed_limit_mps, "lane_id": obs.lane_id,
               "wall_observe_ms": 1e3 * self._last["observation_s"], "wall_agent_ms": 1e3 * self._last["agent_s"],
               "actors_json": _actors_json(obs.actors)}
        for k, v in info.items():
            sv = _scalar(v)
            if sv is not None:
                row[f"dbg_{k}"] = sv
        self.rows.append(row)


def act(agent, obs: Observation) -> Command:
    """The agent's command for ``obs``: for the paper's agent, sensors ->
    planner network -> waypoints into the map frame -> PF-MPC (inside its
    ``act``); a user's agent (plug-in) that returns anything else fails the
    route with one clear line."""
    cmd = agent.act(obs)
    if not isinstance(cmd, Command):
        raise TypeError(f"{type(agent).__name__}.act returned {type(cmd).__name__}, not a Command")
    return cmd


def run_episode(setup: EpisodeSetup, agent_name: str, seed: int, density: float | None = None,
                gui: bool = False, trace_path: Path | None = None, agent_kwargs: dict | None = None,
                max_sim_s: float | None = None, fcd_path: Path | None = None,
                monitor_config: MonitorConfig | None = None, profile: dict | None = None,
                world_hook=None, world_config: WorldConfig | None = None) -> dict:
    """Drive the route; never raises for a SUMO or agent failure mid-route:
    the record says what happened. ``profile``, if given, is filled with the
    wall-time split (sumo, observation, agent, scoring) [s] and the
    real-time factor; it is kept out of the record so that the same seed
    gives the same record. ``world_config`` / ``monitor_config``: the world's
    and the scorer's settings (None: the defaults; the record signs what
    differs). ``world_hook(world)``, if given, is called once
    on the world before it starts (a corner case adds its actors there).
    The loop is ``Episode``'s: observe, ``agent.act``, ``Episode.step``."""
    wall0 = time.perf_counter()
    codegen.forget_use()
    numerics.forget_torch()
    agent = make_agent(agent_name, **(agent_kwargs or {}))
    a_cfg = agent_config(agent, agent_kwargs)  # before the drive: what the agent was made as, not what it holds after
    wall_agent = time.perf_counter()
    ep = Episode(setup, seed, density, gui=gui, max_sim_s=max_sim_s, fcd_path=fcd_path,
                 monitor_config=monitor_config, world_hook=world_hook, world_config=world_config)
    log = StepLog(agent, with_parts=profile is not None)
    wall_start = None
    try:
        agent.reset(setup.route, seed)
        ep.start()
        wall_start = time.perf_counter()
        while not ep.done:
            obs = log.timed("observation_s", ep.observe)  # SUMO's ground truth at this agent step
            cmd = log.timed("agent_s", act, agent, obs)  # sense -> plan -> transform -> PF-MPC
            log.after_act(obs)  # debug columns, reasons, the agent's own split
            ep.step(cmd)  # plant (eq. 1) -> moveToXY -> SUMO steps -> the scorer after each
        error = ep.error
    except SumoError as exc:
        error = str(exc)
        ep.fail(error)
    except Exception as exc:  # an agent bug must not lose the batch
        error = _error_line(exc, agent)
        ep.fail(error)
        error += "\n" + traceback.format_exc(limit=8)
    finally:
        ep.close()
        agent.close()
    trace = ep.trace()
    if trace_path is not None and len(trace):
        _write_trace(Path(trace_path), trace, log.rows)
    wall = time.perf_counter() - wall0
    rec = episode_record(ep, agent_name, a_cfg, trace, log.reasons, error, wall)
    if profile is not None:
        split = {"sumo_s": ep.split["sumo_s"], **log.split, "scoring_s": ep.split["scoring_s"]}
        profile.update({k: round(v, 4) for k, v in split.items()})
        profile.update({"wall_s": round(wall, 4), "sim_s": round(ep.world.t, 3), "steps": ep.world.step_count,
                        "agent_steps": len(ep.rows),
                        # start-up: the agent (model load, controller code generation), then SUMO's start
                        "agent_setup_s": round(wall_agent - wall0, 4),
                        "world_start_s": round((wall_start or wall_agent) - wall_agent, 4),
                        "agent_parts_s": {k: round(v / 1e3, 4) for k, v in log.parts.items()},
                        "real_time_factor": round(ep.world.t / wall, 3) if wall > 0 else math.inf})
    return rec


def episode_record(ep: Episode, agent_name: str, a_cfg: dict, trace: np.ndarray, reasons: dict[str, int],
                   error: str | None, wall: float) -> dict:
    """The route's record (``RECORD_VERSION``) of a closed episode."""
    spec, route, monitor, world = ep.setup.spec, ep.setup.route, ep.monitor, ep.world
    m = monitor.as_dict()
    speeds = np.hypot(trace[:, 4], trace[:, 5]) if len(trace) else np.zeros(1)
    metrics = {
        **m.pop("safety"),
        **comfort(trace[:, 0], trace[:, 4], trace[:, 5], trace[:, 6], monitor.cfg.bounds, yaw=trace[:, 3]),
        "progress_m": m.pop("progress_m"), "progress_ratio": round(monitor.max_s / max(route.length_m, 1e-9), 4),
        "distance_driven_m": m.pop("distance_driven_m"), "mean_speed_mps": round(float(np.mean(speeds)), 4),
    }
    rec = {
        "version": RECORD_VERSION,
        "route_id": spec.id, "town": ep.setup.town.name, "agent": agent_name,
        "agent_config_hash": config_hash(a_cfg), "agent_config": a_cfg, "world": world_signature(world.cfg),
        "seed": ep.seed,
        "density": ep.density, "weather": spec.weather, "daylight": spec.daylight,
        "route_length_m": round(route.length_m, 3),
        **m,
        "metrics": metrics,
        "events": score_events(ep.event_log, m["infractions"], m["status"], m["end_t"], m["standing_since_t"]),
        "sim_time_s": round(world.t, 3), "steps": world.step_count,
        "wall_time_s": round(wall, 3),
        "trace_sha256": trace_digest(trace),
        "agent_reasons": dict(sorted(reasons.items())),
        "versions": software_versions(),
        "numerics": {**numerics.fingerprint(), "codegen": codegen.used()},
        # what the record signs: a resume drives it again when its route file or scorer revision is not the tree's
        "route_sha256": route_sha256(spec), "scorer_revision": SCORER_REVISION, "source_sha256": source_sha256(),
        # scored by other rules than the leaderboard's defaults: which (scoring.settings)
        **({"scoring_settings": over} if (over := scoring_overrides(monitor.cfg)) else {}),
        "world_log": {"contacts": ep.contact_log,
                      "walkers_removed": [{"t": t, "person_id": pid} for t, pid in ep.walkers_removed],
                      "route_traffic": ep.route_traffic,
                      **({"gridlock_removed": [{"t": t, "vehicle_id": v, "stood_s": w} for t, v, w in ep.gridlock_removed]}
                         if ep.demand == "trips" else {}),
                      **({"signals_rebuilt": ep.signals_rebuilt} if ep.signals_rebuilt else {})},
        "error": error,
    }
    if monitor.outcome == FAILED and not error:
        rec["error"] = monitor.reason
    return rec


def _write_trace(path: Path, trace: np.ndarray, extra: list[dict]) -> None:
    import pandas as pd  # lazy: loads pandas

    path.parent.mkdir(parents=True, exist_ok=True)
    df = pd.DataFrame(trace, columns=TRACE_COLUMNS)
    if extra:
        df = pd.concat([df, pd.DataFrame(extra)], axis=1)
    tmp = path.with_name(path.name + ".tmp")
    df.to_parquet(tmp, index=False)
    tmp.replace(path)
