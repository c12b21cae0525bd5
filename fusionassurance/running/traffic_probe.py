"""How SUMO's background traffic flows on a network at a density, without the ego: the probe behind the
default demand of a network a user brings (``runner.py traffic``; docs/user-networks.md)."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from ..world.random_routes import random_routes
from ..world.settings import EGO_ID, WorldConfig
from ..world.simulation import World
from .episode import setup_route

def probe_traffic(net_path: str | Path, density: float, sim_s: float = 400.0, warmup_s: float = 100.0,
                  seed: int = 1, sample_s: float = 5.0) -> dict:
    """Run the world's background traffic alone on the network for ``sim_s`` (the world starts as for the first
    random route, then the ego leaves: parked, it would hold a queue behind it for ever) and sample every background car's and van's speed each ``sample_s`` after ``warmup_s``: their
    mean speed against the mean limit of the lanes they are on, the share standing (< 0.3 m/s: at signals, in
    queues, in gridlocks) and the vehicles taken out of gridlocks."""
    spec = random_routes(net_path, 1, seed=0)[0]
    setup = setup_route(spec)
    t0 = time.perf_counter()
    speeds: list[float] = []
    limits: list[float] = []
    every = max(1, int(round(sample_s / WorldConfig().step_s)))
    import traci.constants as tc  # lazy: the subscription ids, beside libsumo's own lazy load

    far = np.array([np.inf, np.inf])  # no ego: nothing is too close to it to spawn
    with World(setup.route, setup.network, setup.town, seed, density, WorldConfig()) as w:
        w.start()
        veh = w.sim.vehicle
        veh.unsubscribeContext(EGO_ID, tc.CMD_GET_VEHICLE_VARIABLE, w.cfg.sense_radius_m)
        veh.unsubscribeContext(EGO_ID, tc.CMD_GET_PERSON_VARIABLE, w.cfg.sense_radius_m)
        veh.remove(EGO_ID)
        steps = 0
        while steps * w.cfg.step_s < sim_s - 1e-9:
            steps += 1
            t = round(steps * w.cfg.step_s, 6)
            w.traffic.topup(t, far)
            w.sim.simulationStep()
            if t >= warmup_s and steps % every == 0:
                for v in veh.getIDList():
                    if v != EGO_ID and veh.getTypeID(v) in ("car", "van"):
                        speeds.append(veh.getSpeed(v))
                        limits.append(veh.getAllowedSpeed(v))
        removed = len(w.traffic.removed)
        counts = w.traffic.active
    sp = np.asarray(speeds)
    return {
        "net": str(net_path), "density": density, "seed": seed, "sim_s": sim_s, "warmup_s": warmup_s,
        "vehicles_at_density_1": setup.town.vehicles, "active_at_end": {"vehicles": counts.vehicles,
                                                                       "cyclists": counts.cyclists,
                                                                       "pedestrians": counts.pedestrians},
        "samples": int(sp.size),
        "mean_speed_mps": round(float(sp.mean()), 3) if sp.size else None,
        "mean_limit_mps": round(float(np.mean(limits)), 3) if sp.size else None,
        "speed_share_of_limit": round(float(sp.mean() / np.mean(limits)), 3) if sp.size else None,
        "share_standing": round(float(np.mean(sp < 0.3)), 3) if sp.size else None,
        "gridlock_removed": removed,
        "wall_s": round(time.perf_counter() - t0, 1),
    }
