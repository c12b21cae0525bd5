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


# ------------------------------------------------------- drivable area
JUNCTION_PAD_M = PAD_M
"""junction polygons are listed in every cell within this distance of their bounding box"""
CONNECT_TOL_M = 0.5
"""two lanes are connected (one continues the other) when one's end lies this close to the other's start [m]"""


def _in_polygon(x: float, y: float, poly: np.ndarray) -> bool:
    """Even-odd ray casting; poly (N, 2), closed or not, convex or not."""
    px, py = poly[:, 0], poly[:, 1]
    qx, qy = np.roll(px, -1), np.roll(py, -1)
    cross = (py > y) != (qy > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xs = px + (y - py) * (qx - px) / (qy - py)
    return bool(np.count_nonzero(cross & (x < xs)) % 2)


def _polygon_gap(x: float, y: float, poly: np.ndarray) -> float:
    """Distance from a point to a polygon's area (0 inside)."""
    if _in_polygon(x, y, poly):
        return 0.0
    a, b = poly, np.roll(poly, -1, axis=0)
    ab = b - a
    px, py = x - a[:, 0], y - a[:, 1]
    t = np.clip((px * ab[:, 0] + py * ab[:, 1]) / np.maximum(ab[:, 0] ** 2 + ab[:, 1] ** 2, 1e-12), 0.0, 1.0)
    return float(np.hypot(px - t * ab[:, 0], py - t * ab[:, 1]).min())


class DrivableIndex:
    """The drivable area of a network as nuPlan's drivable_area_compliance
    and ego_lane_change see it: the car lanes (normal and junction lanes,
    each its centreline +- half its width) and the junction polygons (the
    area of an intersection counts as drivable, nuPlan's INTERSECTION
    layer is part of its DRIVABLE_AREA). Besides the distance to that area
    it answers which lanes contain a point, whether a point is in a
    junction, and whether the four corners of a box lie in common or
    connected lanes (nuPlan's route_extractor.extract_common_or_connecting_
    route_objs: False while straddling two side-by-side lanes or with a
    corner off every lane).

    ``lanes``: objects with id, shape (N, 2), width_m, internal (LaneInfo);
    ``junctions``: (id, (N, 2) polygon) pairs."""

    def __init__(self, lanes, junctions=()):
        lanes = [l for l in lanes if len(l.shape) >= 2]
        self.lanes = LaneIndex(lanes)
        self.lane_ids = [l.id for l in lanes]
        self.lane_internal = np.array([bool(l.internal) for l in lanes], dtype=bool)
        # segment -> lane number, in LaneIndex's segment order
        self.seg_lane = (np.concatenate([np.full(len(l.shape) - 1, i) for i, l in enumerate(lanes)])
                         if lanes else np.zeros(0, dtype=np.int64))
        self.junction_ids: list[str] = []
        self.polygons: list[np.ndarray] = []
        for jid, poly in junctions:
            poly = np.asarray(poly, dtype=np.float64).reshape(-1, 2)
            if len(poly) >= 3:
                self.junction_ids.append(str(jid))
                self.polygons.append(poly)
        self._poly_cells: dict[tuple[int, int], list[int]] = {}
        for k, poly in enumerate(self.polygons):
            (x0, y0), (x1, y1) = poly.min(axis=0) - JUNCTION_PAD_M, poly.max(axis=0) + JUNCTION_PAD_M
            for cx in range(math.floor(x0 / CELL_M), math.floor(x1 / CELL_M) + 1):
                for cy in range(math.floor(y0 / CELL_M), math.floor(y1 / CELL_M) + 1):
                    self._poly_cells.setdefault((cx, cy), []).append(k)
        self.neighbours = self._connect(lanes)

    @staticmethod
    def _connect(lanes) -> list[frozenset[int]]:
        """lane number -> itself and the lanes that continue it or that it continues"""
        starts: dict[tuple[int, int], list[int]] = {}
        for i, l in enumerate(lanes):
            starts.setdefault((math.floor(l.shape[0][0]), math.floor(l.shape[0][1])), []).append(i)
        nb = [{i} for i in range(len(lanes))]
        for i, l in enumerate(lanes):
            ex, ey = float(l.shape[-1][0]), float(l.shape[-1][1])
            for cx in (math.floor(ex) - 1, math.floor(ex), math.floor(ex) + 1):
                for cy in (math.floor(ey) - 1, math.floor(ey), math.floor(ey) + 1):
                    for j in starts.get((cx, cy), ()):
                        if j != i and math.hypot(lanes[j].shape[0][0] - ex, lanes[j].shape[0][1] - ey) <= CONNECT_TOL_M:
                            nb[i].add(j)
                            nb[j].add(i)
        return [frozenset(s) for s in nb]

    def _junctions_near(self, x: float, y: float) -> list[int]:
        return self._poly_cells.get((math.floor(x / CELL_M), math.floor(y / CELL_M)), [])

    def junction_at(self, x: float, y: float) -> str | None:
        """id of the junction polygon containing the point, or None"""
        for k in self._junctions_near(x, y):
            if _in_polygon(x, y, self.polygons[k]):
                return self.junction_ids[k]
        return None

    def gap(self, x: float, y: float) -> float:
        """Distance from the point to the drivable area: 0 inside a car lane
        or a junction polygon; inf when nothing drivable is within PAD_M."""
        g = self.lanes.edge_gap(x, y)
        if g > 0.0:
            for k in self._junctions_near(x, y):
                g = min(g, _polygon_gap(x, y, self.polygons[k]))
                if g == 0.0:
                    break
        return g

    def lanes_at(self, x: float, y: float) -> frozenset[int]:
        """numbers of the lanes whose area contains the point"""
        idx, d = self.lanes._near(x, y)
        if not len(idx):
            return frozenset()
        return frozenset(self.seg_lane[idx[d <= self.lanes.hw[idx]]].tolist())

    def in_junction(self, x: float, y: float) -> bool:
        """the point is in a junction polygon or on a junction (internal) lane"""
        if self.junction_at(x, y) is not None:
            return True
        on = self.lanes_at(x, y)
        return bool(on) and bool(self.lane_internal[list(on)].any())

    def box_query(self, corners: np.ndarray, centre) -> tuple[float, bool, bool]:
        """For a box (corners (4, 2), centre (x, y)) in one pass: (the largest
        distance of a corner from the drivable area (gap), whether the corners
        lie in common or connected lanes (in_common_or_connected_lanes),
        whether the centre is in a junction (in_junction))."""
        pts = np.vstack([np.asarray(corners, dtype=np.float64).reshape(-1, 2), np.asarray(centre, dtype=np.float64)])
        li = self.lanes
        cells = [li._cells.get((math.floor(x / CELL_M), math.floor(y / CELL_M))) for x, y in pts]
        sizes = [0 if c is None else len(c) for c in cells]
        ends = np.cumsum(sizes)
        sets: list[frozenset[int]] = []
        gaps: list[float] = []
        if ends[-1]:
            idx = np.concatenate([c for c in cells if c is not None])
            owner = np.repeat(np.arange(len(pts)), sizes)
            a, ab = li.a[idx], li.b[idx] - li.a[idx]
            px, py = pts[owner, 0] - a[:, 0], pts[owner, 1] - a[:, 1]
            t = np.clip((px * ab[:, 0] + py * ab[:, 1]) / np.maximum(ab[:, 0] ** 2 + ab[:, 1] ** 2, 1e-12), 0.0, 1.0)
            over = np.hypot(px - t * ab[:, 0], py - t * ab[:, 1]) - li.hw[idx]
        for k in range(len(pts)):
            lo, hi = ends[k] - sizes[k], ends[k]
            if lo == hi:
                sets.append(frozenset())
                gaps.append(math.inf)
                continue
            o = over[lo:hi]
            sets.append(frozenset(self.seg_lane[idx[lo:hi][o <= 0.0]].tolist()))
            gaps.append(max(0.0, float(o.min())))
        for k in range(len(pts) - 1):  # a corner off the lanes may still be in a junction
            if gaps[k] > 0.0:
                x, y = float(pts[k, 0]), float(pts[k, 1])
                for j in self._junctions_near(x, y):
                    gaps[k] = min(gaps[k], _polygon_gap(x, y, self.polygons[j]))
                    if gaps[k] == 0.0:
                        break
        corner_sets = sets[:-1]
        if not all(corner_sets):
            one = False
        elif frozenset.intersection(*corner_sets):
            one = True
        else:
            one = any(all(s & self.neighbours[l] for s in corner_sets) for l in frozenset.union(*corner_sets))
        cx, cy = float(pts[-1, 0]), float(pts[-1, 1])
        centre_lanes = sets[-1]
        junction = ((bool(centre_lanes) and bool(self.lane_internal[list(centre_lanes)].any()))
                    or self.junction_at(cx, cy) is not None)
        return max(gaps[:-1]), one, junction

    def in_common_or_connected_lanes(self, corners: np.ndarray) -> bool:
        """All corners (4, 2) lie in one lane, or in lanes one of which
        continues (or is continued by) all the others' lanes: False while
        the box straddles two side-by-side lanes or a corner is off every
        lane (nuPlan: the ego is "in multiple lanes or a non-drivable area")."""
        sets = [self.lanes_at(float(x), float(y)) for x, y in corners]
        if not all(sets):
            return False
        if frozenset.intersection(*sets):
            return True
        return any(all(s & self.neighbours[l] for s in sets) for l in frozenset.union(*sets))


_DRIVABLE: dict[int, tuple[object, DrivableIndex]] = {}


def _junction_polygons(network) -> list[tuple[str, np.ndarray]]:
    """(id, shape) of the junctions of a RoadNetwork that a car lane enters or leaves"""
    net = getattr(network, "net", None)
    if net is None:
        return []
    out = []
    for node in net.getNodes():
        shape = node.getShape()
        if len(shape) < 3:
            continue
        edges = list(node.getIncoming()) + list(node.getOutgoing())
        if edges and not any(e.allows("passenger") for e in edges):
            continue  # a junction of walkways only
        out.append((node.getID(), np.asarray(shape, dtype=np.float64)[:, :2]))
    return out


def drivable_index_for(network) -> DrivableIndex:
    """The DrivableIndex of a RoadNetwork (its car lanes, junction lanes
    included, and its junction polygons), built once per network object in
    this process."""
    hit = _DRIVABLE.get(id(network))
    if hit is None or hit[0] is not network:
        lanes = [l for l in network.lanes.values() if l.allows_cars]
        hit = _DRIVABLE[id(network)] = (network, DrivableIndex(lanes, _junction_polygons(network)))
    return hit[1]


def drivable_index_of(car_lanes) -> DrivableIndex | None:
    """The DrivableIndex of the network whose car-lane index (the first
    LaneIndex of indices_for) is ``car_lanes``; None when car_lanes did
    not come from indices_for."""
    if isinstance(car_lanes, DrivableIndex):
        return car_lanes
    for net, cars, _ in list(_CACHE.values()):
        if cars is car_lanes:
            return drivable_index_for(net)
    return None


# ------------------------------------------------------------ lane ids
@dataclass(frozen=True)
class LanePoint:
    """LaneLocator.locate: the car lane CARLA's map.get_waypoint(project_to_road=True) would give."""

    lane: int
    """index into LaneLocator.ids"""
    junction: bool
    """an internal (junction) lane"""
    heading: float
    """direction of the lane at the projection [rad]"""
    gap_m: float
    """distance from the point to the lane's edge, 0 inside"""
    width_m: float


class LaneLocator:
    """Which car lane a point is on, by lane id (scoring.lanes.LaneIndex
    answers distances and headings only): a uniform grid over the
    centreline segments of the network's car lanes, with each lane's
    successors (lanes starting where it ends) for nuPlan's 'connected'
    lanes. Pure numpy on the static geometry."""

    CELL_M = 8.0
    PAD_M = 4.0
    """exact up to this beyond a lane's edge; farther the point is on no lane"""
    JOIN_M = 0.3
    """a lane starting within this of another's end follows it [m]"""

    def __init__(self, lanes):
        lanes = [l for l in lanes if len(l.shape) >= 2]
        self.ids = [l.id for l in lanes]
        self.internal = np.array([bool(l.internal) for l in lanes], dtype=bool)
        a, b, hw, owner = [], [], [], []
        for k, l in enumerate(lanes):
            shape = np.asarray(l.shape, float)
            a.append(shape[:-1])
            b.append(shape[1:])
            hw.append(np.full(len(shape) - 1, l.width_m / 2.0))
            owner.append(np.full(len(shape) - 1, k))
        self.a = np.concatenate(a) if a else np.zeros((0, 2))
        self.b = np.concatenate(b) if b else np.zeros((0, 2))
        self.hw = np.concatenate(hw) if hw else np.zeros(0)
        self.owner = np.concatenate(owner) if owner else np.zeros(0, dtype=np.int64)
        d = self.b - self.a
        self.heading = np.arctan2(d[:, 1], d[:, 0])
        by_start: dict[tuple[int, int], list[int]] = {}
        for k, l in enumerate(lanes):
            x, y = np.asarray(l.shape, float)[0]
            by_start.setdefault((math.floor(x / self.JOIN_M), math.floor(y / self.JOIN_M)), []).append(k)
        succ: list[set[int]] = [set() for _ in lanes]
        pred: list[set[int]] = [set() for _ in lanes]
        for k, l in enumerate(lanes):
            x, y = np.asarray(l.shape, float)[-1]
            gx, gy = math.floor(x / self.JOIN_M), math.floor(y / self.JOIN_M)
            for key in ((gx + i, gy + j) for i in (-1, 0, 1) for j in (-1, 0, 1)):
                for n in by_start.get(key, ()):
                    if n != k and math.hypot(*(np.asarray(lanes[n].shape, float)[0] - (x, y))) <= self.JOIN_M:
                        succ[k].add(n)
                        pred[n].add(k)
        self.succ = [frozenset(v) for v in succ]
        self.pred = [frozenset(v) for v in pred]
        cells: dict[tuple[int, int], list[int]] = {}
        for i in range(len(self.a)):
            r = self.hw[i] + self.PAD_M
            x0, x1 = sorted((self.a[i, 0], self.b[i, 0]))
            y0, y1 = sorted((self.a[i, 1], self.b[i, 1]))
            for cx in range(math.floor((x0 - r) / self.CELL_M), math.floor((x1 + r) / self.CELL_M) + 1):
                for cy in range(math.floor((y0 - r) / self.CELL_M), math.floor((y1 + r) / self.CELL_M) + 1):
                    cells.setdefault((cx, cy), []).append(i)
        self._cells = {k: np.array(v, dtype=np.int64) for k, v in cells.items()}

    def _near(self, x: float, y: float):
        idx = self._cells.get((math.floor(x / self.CELL_M), math.floor(y / self.CELL_M)))
        if idx is None:
            return None
        a, ab = self.a[idx], self.b[idx] - self.a[idx]
        px, py = x - a[:, 0], y - a[:, 1]
        t = np.clip((px * ab[:, 0] + py * ab[:, 1]) / np.maximum(ab[:, 0] ** 2 + ab[:, 1] ** 2, 1e-12), 0.0, 1.0)
        return idx, np.hypot(px - t * ab[:, 0], py - t * ab[:, 1]) - self.hw[idx]

    def locate(self, x: float, y: float) -> LanePoint | None:
        """The lane whose edge is nearest (the deepest one when inside several); None when no lane is
        within PAD_M of the point."""
        near = self._near(x, y)
        if near is None:
            return None
        idx, gap = near
        k = int(np.argmin(gap))
        if gap[k] > self.PAD_M:
            return None
        i = int(idx[k])
        lane = int(self.owner[i])
        return LanePoint(lane, bool(self.internal[lane]), float(self.heading[i]), float(max(0.0, gap[k])),
                         float(2.0 * self.hw[i]))

    def lanes_at(self, x: float, y: float) -> frozenset[int]:
        """The lanes containing the point."""
        near = self._near(x, y)
        if near is None:
            return frozenset()
        idx, gap = near
        return frozenset(self.owner[idx[gap <= 0.0]].tolist())

    def in_one_lane(self, corners: np.ndarray) -> bool:
        """nuPlan's extract_common_or_connecting_route_objs for a box's corners (FL, RL, RR, FR, as
        world.geometry.box_corners): every corner on a lane, and one lane holding all four, or the rear
        corners in a lane (or it and its successor) that the front corners' lanes continue."""
        fl, rl, rr, fr = (self.lanes_at(float(x), float(y)) for x, y in corners)
        if not (fl and rl and rr and fr):
            return False  # a corner off the lanes: not in the drivable area
        if fl & rl & rr & fr:
            return True
        out = lambda s: s.union(*(self.succ[k] for k in s))  # noqa: E731
        inc = lambda s: s.union(*(self.pred[k] for k in s))  # noqa: E731
        rr_o, rl_o = out(rr), out(rl)
        if not ((rl & rr_o) | (rr & rl_o)):
            return False
        return bool((inc(fl) & rr_o) & (inc(fr) & rl_o))


_LOCATORS: dict[int, tuple[object, LaneLocator]] = {}


def locator_for(network) -> LaneLocator:
    """The LaneLocator of a RoadNetwork's car lanes (junction lanes included), built once per network
    object in this process (the cache holds the network, so its id cannot be reused by another)."""
    hit = _LOCATORS.get(id(network))
    if hit is None or hit[0] is not network:
        hit = _LOCATORS[id(network)] = (network, LaneLocator([l for l in network.lanes.values() if l.allows_cars]))
    return hit[1]
