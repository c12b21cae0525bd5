"""`runner.py bench sim`: how fast the closed loop runs on one fixed route,
and where a step's wall time goes: SUMO, observation, agent, scoring, and
inside the agent each sensor (cameras, lidar, BEV), preprocessing, network
inference, decoding and the controller (``Agent.timings_ms``), plus the
route's start-up (agent construction, SUMO's start)."""

from __future__ import annotations

from pathlib import Path

from ..core.paths import ROUTES_DIR
from ..world.route import load_routes, select_routes
from .episode import run_episode, setup_route


def bench_sim(route_id: str = "town01_01", agent: str = "expert", density: float = 1.0, sim_s: float = 60.0,
              seed: int | None = None, scenarios: str | Path = ROUTES_DIR, agent_kwargs: dict | None = None) -> dict:
    spec = select_routes(load_routes(scenarios), route_id)[0]
    setup = setup_route(spec)
    prof: dict = {}
    rec = run_episode(setup, agent, spec.seed if seed is None else seed, density, max_sim_s=sim_s, profile=prof,
                      agent_kwargs=agent_kwargs)
    parts = ("sumo_s", "observation_s", "agent_s", "scoring_s")
    wall = prof["wall_s"]
    loop = sum(prof[k] for k in parts)
    steps = max(prof["steps"], 1)
    return {
        "route": spec.id, "agent": agent, "agent_kwargs": agent_kwargs or {}, "density": density, "seed": rec["seed"], "status": rec["status"],
        "sim_s": prof["sim_s"], "wall_s": wall, "real_time_factor": prof["real_time_factor"],
        "steps": prof["steps"], "agent_steps": prof["agent_steps"],
        # the drive itself (same seed, same hash): to compare kernels or settings, not to time them
        "trace_sha256": rec["trace_sha256"], "kernels": rec["numerics"]["signature"],
        "split_s": {k[:-2]: prof[k] for k in parts} | {"setup_and_other": round(wall - loop, 4)},
        "split_share": {k[:-2]: round(prof[k] / wall, 4) for k in parts},
        "per_step_ms": {k[:-2]: round(1e3 * prof[k] / steps, 4) for k in parts},
        "per_agent_step_ms": {k[:-2]: round(1e3 * prof[k] / max(prof["agent_steps"], 1), 4)
                              for k in ("observation_s", "agent_s")},
        # inside the agent: its own parts per agent step, and what they leave out
        "agent_split_ms": _agent_split(prof),
        "startup_s": {"agent": prof["agent_setup_s"], "world": prof["world_start_s"]},
    }


def _agent_split(prof: dict) -> dict:
    n = max(prof["agent_steps"], 1)
    parts = {k: round(1e3 * v / n, 4) for k, v in prof.get("agent_parts_s", {}).items()}
    if parts:
        parts["other"] = round(1e3 * prof["agent_s"] / n - sum(parts.values()), 4)
    return parts
