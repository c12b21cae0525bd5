"""Where the ego is with respect to the lanes of the network, for the
outside-route-lanes rule and drivable-area compliance: a uniform grid over
lane centreline segments, built once per network and queried at 10-20 Hz.
Pure numpy on the static RoadNetwork geometry; no SUMO."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

CELL_M = 8.0
"""grid cell size [m]"""
PAD_M = 4.0
"""every segment within half its lane width + PAD_M of a cell is listed in it:
queries answer exactly up to that distance beyond a lane edge"""


@dataclass(frozen=True)
class LaneQuery:
    """Answer of LaneIndex.query at one point."""

    edge_gap_m: float
    """distance from the point to the nearest lane's edge, 0 inside a lane;
    inf when no lane is within PAD_M"""
    inside_headings: np.ndarray
    """directions [rad] of the lane segments whose lane contains the point"""
    inside_internal: bool
    """one of the lanes containing the point is a junction (internal) lane"""
    nearest_width_m: float
    """width of the nearest lane [m] (nan when none near)"""


class LaneIndex:
    """Segments of a set of lanes, bucketed on a grid."""

    def __init__(self, lanes):
        a, b, hw, internal = [], [], [], []
        for lane in lanes:
            if len(lane.shape) < 2:
                continue
            a.append(lane.shape[:-1])
            b.append(lane.shape[1:])
            k = len(lane.shape) - 1
            hw.append(np.full(k, lane.width_m / 2.0))
            internal.append(np.full(k, bool(lane.internal)))
        if not a:
            self.a = self.b = np.zeros((0, 2))
            self.hw = np.zeros(0)
            self.internal = np.zeros(0, dtype=bool)
            self._cells: dict = {}
            return
        self.a, self.b = np.concatenate(a), np.concatenate(b)
        self.hw, self.internal = np.concatenate(hw), np.concatenate(internal)
        d = self.b - self.a
        self.heading = np.arctan2(d[:, 1], d[:, 0])
        cells: dict[tuple[int, int], list[int]] = {}
        for i in range(len(self.a)):
            r = self.hw[i] + PAD_M
            x0, x1 = sorted((self.a[i, 0], self.b[i, 0]))
            y0, y1 = sorted((self.a[i, 1], self.b[i, 1]))
            for cx in range(math.floor((x0 - r) / CELL_M), math.floor((x1 + r) / CELL_M) + 1):
                for cy in range(math.floor((y0 - r) / CELL_M), math.floor((y1 + r) / CELL_M) + 1):
                    cells.setdefault((cx, cy), []).append(i)
        self._cells = {k: np.array(v, dtype=np.int64) for k, v in cells.items()}

    def _near(self, x: float, y: float) -> tuple[np.ndarray, np.ndarray]:
        """(segment indices in the point's cell, their distances to the point)"""
        idx = self._cells.get((math.floor(x / CELL_M), math.floor(y / CELL_M)))
        if idx is None:
            return np.zeros(0, dtype=np.int64), np.zeros(0)
        a, ab = self.a[idx], self.b[idx] - self.a[idx]
        px, py = x - a[:, 0], y - a[:, 1]
        t = np.clip((px * ab[:, 0] + py * ab[:, 1]) / np.maximum(ab[:, 0] ** 2 + ab[:, 1] ** 2, 1e-12), 0.0, 1.0)
        return idx, np.hypot(px - t * ab[:, 0], py - t * ab[:, 1])

    def edge_gap(self, x: float, y: float) -> float:
        """Distance to the nearest lane edge (0 inside a lane, inf if none near)."""
        idx, d = self._near(x, y)
        if not len(idx):
            return math.inf
        return float(max(0.0, (d - self.hw[idx]).min()))

    def query(self, x: float, y: float) -> LaneQuery:
        idx, d = self._near(x, y)
        if not len(idx):
            return LaneQuery(math.inf, np.zeros(0), False, math.nan)
        gap = d - self.hw[idx]
        k = int(np.argmin(gap))
        inside = gap <= 0.0
        return LaneQuery(float(max(0.0, gap[k])), self.heading[idx[inside]], bool(self.internal[idx[inside]].any()),
                         float(2.0 * self.hw[idx[k]]))


_CACHE: dict[int, tuple[object, LaneIndex, LaneIndex]] = {}


def indices_for(network) -> tuple[LaneIndex, LaneIndex]:
    """(car lanes incl. junction lanes, sidewalks outside junctions) of a
    RoadNetwork, built once per network object in this process (the cache
    holds the network, so its id cannot be reused by another)."""
    hit = _CACHE.get(id(network))
    if hit is None or hit[0] is not network:
        lanes = list(network.lanes.values())
        # crossings and walking areas (':' ids) lie on the road or are polygons, not walkways beside it
        hit = _CACHE[id(network)] = (network, LaneIndex([l for l in lanes if l.allows_cars]),
                                     LaneIndex([l for l in lanes if l.sidewalk and not l.id.startswith(":")]))
    return hit[1], hit[2]
