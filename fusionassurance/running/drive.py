"""Drive a route with the expert and look at it: ``drive`` yields every
agent step's observation (data collection, sensor benchmarks), and
``render_route`` writes the sensors at a time as PNGs
(``python runner.py render --route ID --t S --out DIR``).

Files (``<route>_t<seconds>_*.png``): ``front``, ``left``, ``right`` (native
resolution), ``cameras`` (the three side by side, 2x), ``lidar_top`` (bird's
eye, coloured by height), ``lidar_side`` (side view, coloured by intensity),
``bev`` (the BEV raster, 3x)."""

from __future__ import annotations

import math
from contextlib import closing
from pathlib import Path
from typing import Iterator

from ..agents.expert import ExpertAgent
from ..core.command import Command
from ..sensors.render import write_frame
from ..sensors.suite import SensorSuite
from ..world.route import find_route
from ..world.simulation import World
from .episode import setup_route


def drive(spec, seed: int | None = None, density: float | None = None, until_s: float = 1e9,
          agent: ExpertAgent | None = None) -> Iterator[tuple]:
    """Drive ``spec`` with the expert (``agent``: default a new one); yield (observation, world) at every
    agent step (10 Hz) until ``until_s`` of simulation time or the route ends.
    The world is closed when the generator finishes or is closed."""
    setup = setup_route(spec)
    seed = spec.seed if seed is None else int(seed)
    world = World(setup.route, setup.network, setup.town, seed, spec.density if density is None else density)
    agent = agent or ExpertAgent()
    try:
        agent.reset(setup.route, seed)
        world.start()
        cmd = Command(0.0, 0.0)
        while world.t <= until_s + 1e-9:
            if world.step_count % world.cfg.agent_period_steps == 0:
                obs = world.observe()
                yield obs, world
                cmd = agent.act(obs)
                if obs.route_s >= obs.route_length_m - 1.0:
                    return
            world.step(cmd)
    finally:
        world.close()


def tls_states(world) -> dict[str, str]:
    """Every signal's current SUMO state string (tls id -> 'rGgy...')."""
    tl = world.sim.trafficlight
    return {t: tl.getRedYellowGreenState(t) for t in tl.getIDList()}


# ------------------------------------------------------------------ pictures


def render_route(route_id: str, t_s: float, out_dir: Path, seed: int | None = None,
                 weather: str | None = None, daylight: str | None = None, density: float | None = None) -> list[Path]:
    """Drive ``route_id`` with the expert up to ``t_s`` seconds and write the
    three cameras, the lidar (top-down and side) and the BEV as PNGs in
    ``out_dir``; returns the paths. ``weather`` / ``daylight`` override the
    route's presets."""
    spec = find_route(route_id)
    suite = SensorSuite(seed=spec.seed if seed is None else int(seed))
    obs, states = None, {}
    with closing(drive(spec, seed, density, until_s=t_s + 1.0)) as run:  # closes SUMO on exit
        for obs, world in run:
            if world.t >= t_s - 1e-6 or obs.route_s >= obs.route_length_m - 1.0:
                states = tls_states(world)
                break
    if obs is None:
        raise RuntimeError(f"route '{spec.id}' produced no observation")
    frame = suite.render(obs, weather, daylight, tls_states=states)
    e = obs.ego
    c, s = math.cos(e.yaw), math.sin(e.yaw)
    box = (c * (e.cx - e.x) + s * (e.cy - e.y), -s * (e.cx - e.x) + c * (e.cy - e.y), e.length, e.width)
    stem = f"{spec.id}_t{t_s:g}" + (f"_{weather}" if weather else "") + (f"_{daylight}" if daylight else "")
    return write_frame(frame, Path(out_dir), stem, ego_box=box)
