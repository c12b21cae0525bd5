"""The static obstacles of a network: the buildings behind the sidewalks,
synthesised deterministically from the network (a hash of each edge id), as
oriented boxes. The world collides the ego with them and the sensors draw
them (sensors.scene takes its building prisms from here), so what the lidar
sees is what the ego can hit.

Built once per network and cached on it."""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import cv2
import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from .network import RoadNetwork

OCCUPANCY_RES_M = 1.0
"""raster of the road area that buildings keep clear of [m]"""
CLEARANCE_M = 1.5
"""buildings stand at least this far from any road, sidewalk or junction area [m]"""


# ------------------------------------------------------------------ geometry
def hash01(*keys) -> float:
    """A number in [0, 1) that depends on the keys only (stable across runs and machines)."""
    h = hashlib.blake2b(repr(keys).encode(), digest_size=8).digest()
    return int.from_bytes(h, "little") / 2.0**64


def offset_polyline(points: np.ndarray, d: float) -> np.ndarray:
    """The polyline shifted sideways by d [m] (left +), mitred at vertices."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    if len(p) < 2:
        return p.copy()
    seg = np.diff(p, axis=0)
    ln = np.hypot(*seg.T)
    keep = np.concatenate([[True], ln > 1e-6])
    p = p[keep]
    if len(p) < 2:
        return p.copy()
    seg = np.diff(p, axis=0)
    seg /= np.hypot(*seg.T)[:, None]
    nrm = np.stack([-seg[:, 1], seg[:, 0]], axis=1)
    vn = np.empty_like(p)
    vn[0], vn[-1] = nrm[0], nrm[-1]
    if len(p) > 2:
        m = nrm[:-1] + nrm[1:]
        m /= np.maximum(np.hypot(*m.T), 1e-9)[:, None]
        cos_half = np.clip((m * nrm[1:]).sum(1), 0.3, 1.0)
        vn[1:-1] = m / cos_half[:, None]
    return p + d * vn


def lane_polygon(shape: np.ndarray, width: float) -> np.ndarray:
    """(M, 2) outline of a lane of the given width around its centreline."""
    return np.vstack([offset_polyline(shape, width / 2.0), offset_polyline(shape, -width / 2.0)[::-1]])


def road_polygons(net: "RoadNetwork") -> list[np.ndarray]:
    """Every paved area of the network: junction shapes, lanes (car, bike,
    sidewalk), walking areas and the zebra stripes of crossings."""
    sn = net.net
    func = {e.getID(): e.getFunction() for e in sn.getEdges(withInternal=True)}
    out: list[np.ndarray] = []
    for node in sn.getNodes():
        shp = node.getShape()
        if shp is not None and len(shp) >= 3:
            out.append(np.asarray(shp, np.float64))
    for lane in net.lanes.values():
        f = func.get(lane.edge_id, "")
        if len(lane.shape) < 2:
            continue
        if f == "walkingarea":
            if len(lane.shape) >= 3:
                out.append(np.asarray(lane.shape))
            continue
        if f == "crossing":
            p = lane.shape
            length = float(np.hypot(*(p[-1] - p[0])))
            if length < 1.0:
                continue
            d = (p[-1] - p[0]) / length
            n = np.array([-d[1], d[0]])
            k = int(length / 1.0)
            w = lane.width_m * 0.45
            for i in range(k):
                c = p[0] + d * (i + 0.5) * (length / k)
                a, b = c - d * 0.25, c + d * 0.25
                out.append(np.array([a + n * w, b + n * w, b - n * w, a - n * w]))
            continue
        out.append(lane_polygon(lane.shape, lane.width_m))
    return out


# ----------------------------------------------------------------- buildings
@dataclass(frozen=True)
class Buildings:
    """Building footprints as oriented boxes (one row each)."""

    cx: np.ndarray
    cy: np.ndarray
    yaw: np.ndarray
    length: np.ndarray
    """along the street [m]"""
    width: np.ndarray
    """depth, away from the street [m]"""
    height: np.ndarray
    shade: np.ndarray
    """a number in [0, 1) that picks the facade colour"""

    def __len__(self) -> int:
        return len(self.cx)

    def near(self, x: float, y: float, radius: float) -> np.ndarray:
        """Indices of the buildings whose circumscribed circle comes within radius of (x, y)."""
        if not len(self.cx):
            return np.zeros(0, np.int64)
        r = np.hypot(self.length, self.width) / 2.0 + radius
        return np.flatnonzero((self.cx - x) ** 2 + (self.cy - y) ** 2 <= r * r)


def _box_px(ox, oy, res, c, yaw, length, width) -> np.ndarray:
    cs, sn = math.cos(yaw), math.sin(yaw)
    local = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1]]) * (length / 2.0, width / 2.0)
    pts = local @ np.array([[cs, sn], [-sn, cs]]) + c
    return np.round((pts - (ox, oy)) / res * 8).astype(np.int32)


def _occupancy(net: "RoadNetwork", res: float = OCCUPANCY_RES_M, margin_m: float = CLEARANCE_M):
    xmin, ymin, xmax, ymax = net.bounds
    xmin, ymin = xmin - 60.0, ymin - 60.0
    w = int(math.ceil((xmax + 60.0 - xmin) / res))
    h = int(math.ceil((ymax + 60.0 - ymin) / res))
    occ = np.zeros((h, w), np.uint8)
    to_px = lambda p: np.round(((p - (xmin, ymin)) / res) * 8).astype(np.int32)
    for poly in road_polygons(net):
        cv2.fillPoly(occ, [to_px(poly)], 1, lineType=cv2.LINE_8, shift=3)
    for lane in net.lanes.values():
        if len(lane.shape) >= 2:
            cv2.polylines(occ, [to_px(lane.shape)], False, 1, thickness=max(1, int(round(lane.width_m / res))),
                          shift=3)
    k = int(math.ceil(margin_m / res))
    occ = cv2.dilate(occ, np.ones((2 * k + 1, 2 * k + 1), np.uint8))
    return occ, xmin, ymin, res


def _footprint_free(occ, taken, ox, oy, res, c, yaw, length, width) -> bool:
    px = _box_px(ox, oy, res, c, yaw, length, width)
    lo = px.min(0) // 8 - 1
    hi = px.max(0) // 8 + 2
    if (lo < 0).any() or hi[0] >= occ.shape[1] or hi[1] >= occ.shape[0]:
        return False  # off the occupancy grid (beyond the network's margin)
    mask = np.zeros((hi[1] - lo[1], hi[0] - lo[0]), np.uint8)
    cv2.fillPoly(mask, [px - lo * 8], 1, shift=3)
    sub = (occ[lo[1]:hi[1], lo[0]:hi[0]] | taken[lo[1]:hi[1], lo[0]:hi[0]])
    return not bool((sub & mask).any())


def _build(net: "RoadNetwork") -> Buildings:
    occ, ox, oy, res = _occupancy(net)
    taken = np.zeros_like(occ)
    rows: list[tuple] = []
    for edge in sorted(net.net.getEdges(withInternal=False), key=lambda e: e.getID()):
        if edge.getFunction() != "" or edge.getSpeed() > 22.0:  # no houses along motorways
            continue
        lanes = sorted(edge.getLanes(), key=lambda l: l.getIndex())
        outer = net.lanes[lanes[0].getID()]
        shape = offset_polyline(outer.shape, -outer.width_m / 2.0)
        s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(shape, axis=0).T))])
        if s[-1] < 12.0:
            continue
        pos = 4.0 + 6.0 * hash01(edge.getID(), "start")
        k = 0
        while pos < s[-1] - 6.0:
            u = [hash01(edge.getID(), k, j) for j in range(6)]
            k += 1
            front = 8.0 + 12.0 * u[0]
            depth = 8.0 + 8.0 * u[1]
            setback = 1.0 + 3.0 * u[2]
            height = 4.0 + 12.0 * u[3] ** 1.5
            mid = min(pos + front / 2.0, s[-1])
            i = min(int(np.searchsorted(s, mid)), len(shape) - 1)
            i = max(i, 1)
            d = shape[i] - shape[i - 1]
            d /= max(np.hypot(*d), 1e-9)
            n = np.array([-d[1], d[0]])
            base = np.array([np.interp(mid, s, shape[:, 0]), np.interp(mid, s, shape[:, 1])])
            c = base - n * (setback + depth / 2.0)
            yaw = math.atan2(d[1], d[0])
            if u[4] > 0.12 and _footprint_free(occ, taken, ox, oy, res, c, yaw, front, depth):
                rows.append((c[0], c[1], yaw, front, depth, height, u[5]))
                cv2.fillPoly(taken, [_box_px(ox, oy, res, c, yaw, front + 1.0, depth + 1.0)], 1, shift=3)
            pos += front + 1.0 + 4.0 * u[4]
    cols = [np.asarray(c, np.float64) for c in zip(*rows)] if rows else [np.zeros(0)] * 7
    return Buildings(*cols)


def buildings(net: "RoadNetwork") -> Buildings:
    """The network's buildings (computed once per network object)."""
    cached = getattr(net, "_fa_buildings", None)
    if cached is None:
        cached = _build(net)
        try:
            net._fa_buildings = cached
        except AttributeError:  # a network object without a __dict__: no cache
            pass
    return cached
