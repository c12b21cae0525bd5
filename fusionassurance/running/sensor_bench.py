"""Sensor timing on a live SUMO run (``python runner.py bench sensors --json``):
per-sensor median and 90th-percentile wall time [ms] for consecutive agent
steps of a town01 route, at each traffic density. A benchmark, not a test:
run it more than once on a shared machine."""

from __future__ import annotations

import platform
import time
from contextlib import closing

import numpy as np

from ..sensors.settings import SensorConfig
from ..world.route import find_route
from .drive import drive, tls_states
from ..sensors.suite import SensorSuite


def run_benchmark(densities=(1.0, 3.0), frames: int = 50, route_id: str = "town01_01", warmup_s: float = 45.0,
                  weather: str | None = None, daylight: str | None = None, seed: int = 1,
                  config: SensorConfig | None = None) -> dict:
    """{'route', 'frames', 'config', 'densities': {density: {sensor: {'median_ms', 'p90_ms',
    'cpu_median_ms'}, 'actors_mean', 'lidar_points_mean'}}}: wall-clock median and 90th
    percentile, and the median CPU time of the rendering thread (on a shared
    machine the wall time includes time the OS gave to other processes).

    Each density drives the route with the expert (one SUMO run each, one
    after the other), skips ``warmup_s`` of simulation (traffic fills in,
    the scene cache is built; at 45 s the ego on town01_01 turns left at the
    signalised T among traffic), then times ``frames`` consecutive agent steps."""
    spec = find_route(route_id)
    out = {"route": spec.id, "frames": frames, "warmup_s": warmup_s, "python": platform.python_version(),
           "densities": {}}
    for density in densities:
        suite = SensorSuite(config, seed=seed, measure_cpu=True)
        rows: list[dict] = []
        cpu_rows: list[dict] = []
        actors, points = [], []
        t_end = warmup_s + frames * 0.1 + 120.0
        with closing(drive(spec, seed, float(density), until_s=t_end)) as run:  # closes SUMO on exit
            for obs, world in run:
                if obs.t < warmup_s:
                    if obs.t > warmup_s - 1.0:  # warm the caches on the same stretch
                        suite.render(obs, weather, daylight)
                    continue
                frame = suite.render(obs, weather, daylight, tls_states=tls_states(world))
                rows.append(frame.timings_ms)
                cpu_rows.append(frame.cpu_ms)
                actors.append(len(obs.actors))
                points.append(len(frame.lidar))
                if len(rows) >= frames:
                    break
        res = {key: {"median_ms": round(float(np.median([r[key] for r in rows])), 3),
                     "p90_ms": round(float(np.percentile([r[key] for r in rows], 90)), 3),
                     "cpu_median_ms": round(float(np.median([r[key] for r in cpu_rows])), 3)}
               for key in (rows[0] if rows else {})}
        res["frames"] = len(rows)
        res["actors_mean"] = round(float(np.mean(actors)), 1) if actors else 0.0
        res["lidar_points_mean"] = round(float(np.mean(points)), 1) if points else 0.0
        out["densities"][f"{float(density):g}"] = res
    cfg = (config or SensorConfig())
    out["config"] = {"cameras": {c.name: [c.width_px, c.height_px, c.fov_deg] for c in cfg.cameras},
                     "lidar": [cfg.lidar.beams, cfg.lidar.azimuth_steps, cfg.lidar.range_m],
                     "bev": [cfg.bev.x_min_m, cfg.bev.x_max_m, cfg.bev.y_min_m, cfg.bev.y_max_m, cfg.bev.cell_m]}
    return out


if __name__ == "__main__":  # pragma: no cover
    import json

    t0 = time.perf_counter()
    print(json.dumps(run_benchmark(), indent=2))
    print(f"# {time.perf_counter() - t0:.1f} s")
