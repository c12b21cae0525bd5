"""Actors (and the ego) as prisms, with plausible heights and class colours."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Iterable

import numpy as np

from ..world.observation import BICYCLE, PEDESTRIAN, STATIC, VEHICLE
from ..world.statics import hash01 as _hash01
from .scene import Kind, Material, Prisms

if TYPE_CHECKING:  # pragma: no cover
    from ..world.observation import Actor, EgoState

DEFAULT_HEIGHT_M = {VEHICLE: 1.5, BICYCLE: 1.7, PEDESTRIAN: 1.75, STATIC: 1.0}
"""used when SUMO reports no height [m]"""
CLASS_RGB = {
    VEHICLE: (40.0, 90.0, 210.0),
    BICYCLE: (245.0, 140.0, 20.0),
    PEDESTRIAN: (225.0, 40.0, 200.0),
    STATIC: (235.0, 215.0, 40.0),
}
"""class colours: a network tells classes apart by hue (vehicles blue,
bicycles orange, pedestrians magenta, static obstacles yellow)"""
CLASS_MATERIAL = {VEHICLE: Material.VEHICLE, BICYCLE: Material.BICYCLE, PEDESTRIAN: Material.PEDESTRIAN,
                  STATIC: Material.STATIC}


_RGB_CACHE: dict[tuple[str, str], tuple[float, float, float]] = {}


def actor_rgb(actor_id: str, cls: str) -> tuple[float, float, float]:
    """Class colour with a small per-actor brightness variation (deterministic)."""
    key = (actor_id, cls)
    rgb = _RGB_CACHE.get(key)
    if rgb is None:
        if len(_RGB_CACHE) > 100_000:
            _RGB_CACHE.clear()
        rgb = _RGB_CACHE[key] = _actor_rgb(actor_id, cls)
    return rgb


def _actor_rgb(actor_id: str, cls: str) -> tuple[float, float, float]:
    base = np.asarray(CLASS_RGB.get(cls, CLASS_RGB[STATIC]))
    k = 0.8 + 0.35 * _hash01(actor_id, "shade")
    return tuple(float(v) for v in np.clip(base * k, 0, 255))


def actor_prisms(actors: Iterable["Actor"], x: float, y: float, radius: float) -> tuple[Prisms, list[str]]:
    """Prisms of the actors whose box comes within radius of (x, y), and their ids."""
    rows, ids = [], []
    for a in actors:
        r = 0.5 * math.hypot(a.length, a.width)
        if math.hypot(a.x - x, a.y - y) > radius + r:
            continue
        h = a.height if a.height and a.height > 0.05 else DEFAULT_HEIGHT_M.get(a.cls, 1.5)
        rows.append((a.x, a.y, a.yaw, max(a.length, 0.1), max(a.width, 0.1), 0.0, h,
                     CLASS_MATERIAL.get(a.cls, Material.STATIC), Kind.ACTOR, actor_rgb(a.id, a.cls), len(ids)))
        ids.append(a.id)
    return Prisms.from_rows(rows), ids


def ego_prism(ego: "EgoState") -> Prisms:
    """The ego's own body (blocks the lidar's lowest rays; returns nothing)."""
    h = ego.height if ego.height > 0.05 else 1.5
    return Prisms.from_rows([(ego.cx, ego.cy, ego.yaw, ego.length, ego.width, 0.0, h, Material.SELF, Kind.EGO,
                              (200.0, 30.0, 30.0), -1)])
