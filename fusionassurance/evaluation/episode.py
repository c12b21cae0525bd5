"""One route, one agent, one seed: the closed loop and its record."""

from __future__ import annotations

import hashlib
import math
import time
import traceback
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..agents.registry import make_agent
from ..control.command import Command
from ..world.network import RoadNetwork
from ..world.route import PlannedRoute, RouteSpec, plan_route
from ..world.simulation import SumoError, World, WorldConfig
from ..world.town import TownInfo, load_town, town_for_net
from .monitor import ERROR, RouteMonitor

TRACE_COLUMNS = ("t", "x", "y", "yaw", "vx", "vy", "omega", "accel", "steer", "cmd_accel", "cmd_steer",
                 "route_s", "lateral_m", "n_actors")
RECORD_VERSION = 1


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


def run_episode(setup: EpisodeSetup, agent_name: str, seed: int, density: float | None = None,
                gui: bool = False, trace_path: Path | None = None, agent_kwargs: dict | None = None,
                max_sim_s: float | None = None) -> dict:
    """Drive the route; never raises for a SUMO or agent failure mid-route:
    the record says what happened."""
    spec, route = setup.spec, setup.route
    density = spec.density if density is None else float(density)
    wall0 = time.perf_counter()
    agent = make_agent(agent_name, **(agent_kwargs or {}))
    monitor = RouteMonitor(route.length_m)
    rows: list[tuple] = []
    debug_reasons: dict[str, int] = {}
    world = World(route, setup.network, setup.town, seed, density, WorldConfig(gui=gui))
    error = None
    try:
        agent.reset(route, seed)
        world.start()
        cmd = Command(0.0, 0.0)
        limit = monitor.timeout_s if max_sim_s is None else min(max_sim_s, monitor.timeout_s)
        while True:
            if world.step_count % world.cfg.agent_period_steps == 0:
                obs = world.observe()
                cmd = agent.act(obs)
                info = agent.debug_info()
                reason = str(info.get("reason", "")).split(":")[0]
                if reason:
                    debug_reasons[reason] = debug_reasons.get(reason, 0) + 1
                e = obs.ego
                rows.append((obs.t, e.x, e.y, e.yaw, e.vx, e.vy, e.omega, e.accel, e.steer, cmd.accel, cmd.steer,
                             obs.route_s, obs.lateral_offset_m, float(len(obs.actors))))
            world.step(cmd)
            ego = world.ego_state()
            if monitor.update(world.t, ego, world.route_s, world.lateral_m, world.actors):
                break
            if world.t >= limit:
                monitor.fail(f"stopped at max_sim_s={limit}") if max_sim_s is not None else None
                break
    except SumoError as exc:
        error = str(exc)
        monitor.fail(error)
    except Exception as exc:  # an agent bug must not lose the batch
        error = f"{type(exc).__name__}: {exc}"
        monitor.fail(error)
        error += "\n" + traceback.format_exc(limit=8)
    finally:
        world.close()
        agent.close()
    trace = np.array(rows, dtype=np.float64).reshape(-1, len(TRACE_COLUMNS))
    if trace_path is not None and len(trace):
        import pandas as pd

        trace_path.parent.mkdir(parents=True, exist_ok=True)
        pd.DataFrame(trace, columns=TRACE_COLUMNS).to_parquet(trace_path, index=False)
    speeds = trace[:, 4] if len(trace) else np.zeros(1)
    rec = {
        "version": RECORD_VERSION,
        "route_id": spec.id, "town": setup.town.name, "agent": agent_name, "seed": int(seed),
        "density": density, "weather": spec.weather, "daylight": spec.daylight,
        "route_length_m": round(route.length_m, 3),
        **monitor.as_dict(),
        "sim_time_s": round(world.t, 3), "steps": world.step_count,
        "wall_time_s": round(time.perf_counter() - wall0, 3),
        "mean_speed_mps": round(float(np.mean(speeds)), 4),
        "trace_sha256": trace_digest(trace),
        "agent_reasons": dict(sorted(debug_reasons.items())),
        "error": error,
    }
    if monitor.outcome == ERROR and not error:
        rec["error"] = monitor.reason
    return rec
