"""Constructed scenes for the sensor tests (no SUMO): an ego and actors at
known poses, on an empty world (flat grass, no structures) or on town01."""

from __future__ import annotations

import math

import numpy as np
from fusionassurance.world.observation import Actor, EgoState, LightAhead, Observation, StopAhead


def ego_at(x: float = 0.0, y: float = 0.0, yaw: float = 0.0, speed: float = 0.0) -> EgoState:
    """An ego (4.9 x 2.0 x 1.5 m) whose centre of mass is at (x, y); box centre 0.2 m behind."""
    back = 0.2
    return EgoState(x, y, yaw, speed, 0.0, 0.0, 0.0, 0.0, 4.9, 2.0, 1.5,
                    x - back * math.cos(yaw), y - back * math.sin(yaw))


def to_map(ego: EgoState, ex: float, ey: float) -> tuple[float, float]:
    """Ego-frame point -> map frame."""
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    return ego.x + c * ex - s * ey, ego.y + s * ex + c * ey


def actor_at(ego: EgoState, ex: float, ey: float, rel_yaw: float = 0.0, cls: str = "vehicle",
             size=(4.0, 2.0, 1.5), aid: str | None = None, speed: float = 0.0) -> Actor:
    """An actor whose box centre is at ego-frame (ex, ey)."""
    x, y = to_map(ego, ex, ey)
    return Actor(aid or f"{cls}_{ex:.1f}_{ey:.1f}", cls, x, y, ego.yaw + rel_yaw, size[0], size[1], size[2], speed)


def make_obs(ego: EgoState | None = None, actors=(), network=None, lights=(), stops=(), in_junction=False,
             route_ahead: np.ndarray | None = None, t: float = 0.0) -> Observation:
    ego = ego or ego_at()
    if route_ahead is None:
        route_ahead = np.array([to_map(ego, float(k), 0.0) for k in range(0, 60)])
    return Observation(t=t, ego=ego, route_s=0.0, route_length_m=100.0, route_ahead=route_ahead,
                       lateral_offset_m=0.0, heading_error_rad=0.0, speed_limit_mps=10.0, actors=list(actors),
                       lights=list(lights), stops=list(stops), in_junction=in_junction, network=network)


