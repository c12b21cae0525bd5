"""Static road geometry of one SUMO network, read once with sumolib and
shared read-only by the world, agents, sensors and the scorer."""

from __future__ import annotations

import heapq
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from ..core.errors import ConfigError

#: vehicle class the ego and its routes use
EGO_VCLASS = "passenger"


@dataclass(frozen=True)
class LaneInfo:
    id: str
    edge_id: str
    index: int
    shape: np.ndarray
    """(N, 2) centreline"""
    width_m: float
    speed_mps: float
    internal: bool
    allows_cars: bool
    sidewalk: bool


class RoadNetwork:
    """A SUMO .net.xml, with internal (junction) lanes."""

    def __init__(self, net_path: str | Path):
        import sumolib  # lazy: loads sumolib

        self.path = Path(net_path)
        if not self.path.is_file():
            raise ConfigError(self.path, None, "network file not found")
        try:
            self.net = sumolib.net.readNet(str(self.path), withInternal=True)
        except Exception as exc:  # sumolib raises assorted parse errors
            raise ConfigError(self.path, None, f"cannot read SUMO network: {exc}") from exc
        self.lanes: dict[str, LaneInfo] = {}
        for edge in self.net.getEdges(withInternal=True):
            internal = edge.getFunction() == "internal"
            for lane in edge.getLanes():
                self.lanes[lane.getID()] = LaneInfo(
                    id=lane.getID(),
                    edge_id=edge.getID(),
                    index=lane.getIndex(),
                    shape=np.asarray(lane.getShape(), dtype=np.float64),
                    width_m=float(lane.getWidth()),
                    speed_mps=float(lane.getSpeed()),
                    internal=internal,
                    allows_cars=lane.allows(EGO_VCLASS),
                    sidewalk=lane.allows("pedestrian") and not lane.allows(EGO_VCLASS) and not lane.allows("bicycle"),
                )

    # ----------------------------------------------------------- edges
    def has_edge(self, edge_id: str) -> bool:
        return self.net.hasEdge(edge_id)

    def edge(self, edge_id: str):
        return self.net.getEdge(edge_id)

    @cached_property
    def drivable_edges(self) -> list[str]:
        """Normal (non-internal) edges a passenger car may use, sorted."""
        out = []
        for e in self.net.getEdges(withInternal=False):
            if e.getFunction() == "" and e.allows(EGO_VCLASS):
                out.append(e.getID())
        return sorted(out)

    @cached_property
    def sidewalk_edges(self) -> list[str]:
        """Normal edges with a lane pedestrians can walk on, sorted."""
        out = []
        for e in self.net.getEdges(withInternal=False):
            if e.getFunction() == "" and any(l.allows("pedestrian") for l in e.getLanes()):
                out.append(e.getID())
        return sorted(out)

    @cached_property
    def dedicated_sidewalk_edges(self) -> list[str]:
        """Normal edges with a lane only pedestrians may use (a sidewalk; a road lane open to all is none),
        sorted."""
        return sorted({la.edge_id for la in self.lanes.values() if la.sidewalk and not la.internal
                       and self.edge(la.edge_id).getFunction() == ""})

    @cached_property
    def dedicated_bike_edges(self) -> list[str]:
        """Normal edges with a lane bicycles may use and cars may not (a bike lane or path), sorted."""
        return sorted({la.edge_id for la in self.lanes.values() if not la.internal and not la.allows_cars
                       and self.net.getLane(la.id).allows("bicycle") and self.edge(la.edge_id).getFunction() == ""})

    @cached_property
    def car_successors(self) -> dict[str, list[str]]:
        """Each drivable edge -> the drivable edges a passenger car may turn into from it (a connection whose
        lanes both allow it), sorted."""
        drivable = set(self.drivable_edges)
        out: dict[str, list[str]] = {}
        for eid in self.drivable_edges:
            nxt = set()
            for to_edge, conns in self.edge(eid).getOutgoing().items():
                if to_edge.getID() in drivable and any(
                        c.getFromLane().allows(EGO_VCLASS) and c.getToLane().allows(EGO_VCLASS) for c in conns):
                    nxt.add(to_edge.getID())
            out[eid] = sorted(nxt)
        return out

    @cached_property
    def car_components(self) -> list[list[str]]:
        """The strongly connected parts of the drivable edges (a passenger car can drive from any edge of one
        part to any other of it), largest (by car-lane length) first, each sorted."""
        comps = _strongly_connected(self.car_successors)
        length = {e: self.edge(e).getLength() * self.edge(e).getLaneNumber() for e in self.drivable_edges}
        return sorted((sorted(c) for c in comps), key=lambda c: (-sum(length[e] for e in c), c[0]))

    def is_u_turn(self, a: str, b: str) -> bool:
        """Edge b runs back along edge a (a turnaround: the same two nodes, reversed)."""
        ea, eb = self.edge(a), self.edge(b)
        return (ea.getFromNode().getID() == eb.getToNode().getID()
                and ea.getToNode().getID() == eb.getFromNode().getID())

    def car_path(self, from_edge: str, to_edge: str) -> list[str] | None:
        """The shortest drivable path from one edge to another without a U-turn (a turnaround onto the edge
        back is no way to drive a car within its lanes on a single carriageway; SUMO's router takes them), by
        edge length; None where there is none."""
        succ, length = self.car_successors, {}
        best = {from_edge: 0.0}
        prev: dict[str, str] = {}
        heap = [(0.0, from_edge)]
        while heap:
            d, e = heapq.heappop(heap)
            if e == to_edge:
                path = [e]
                while path[-1] in prev:
                    path.append(prev[path[-1]])
                return path[::-1]
            if d > best.get(e, float("inf")):
                continue
            for n in succ.get(e, []):
                if self.is_u_turn(e, n):
                    continue
                if n not in length:
                    length[n] = self.edge(n).getLength()
                nd = d + length[n]
                if nd < best.get(n, float("inf")):
                    best[n], prev[n] = nd, e
                    heapq.heappush(heap, (nd, n))
        return None

    # ------------------------------------------------ right of way
    @cached_property
    def _links(self) -> tuple[dict, dict, dict]:
        """SUMO's junction links (the request index of a connection, the bit its ``<request>`` foes and response
        strings keep for it): internal lane -> (junction, index) for every part of the link's way through the
        junction; normal lane -> [(junction, index)] of the links leaving it; lane -> [(lane before it, metres
        between the end of that lane and this lane's start)]."""
        internal: dict[str, tuple[str, int]] = {}
        leaving: dict[str, list[tuple[str, int]]] = {}
        before: dict[str, list[tuple[str, float]]] = {}
        for node in self.net.getNodes():
            jid = node.getID()
            for c in node.getConnections():
                via = c.getViaLaneID()
                if not via or c.getFrom().getFunction() == "internal":
                    continue
                edge_part, lane_part = via.rsplit("_", 1)
                # netconvert names a link's first internal lane :<junction>_<k>_<i>, link k + i (checked against
                # sumolib's Connection.getJunctionIndex on the towns and three OSM networks)
                k = int(edge_part.rsplit("_", 1)[1]) + int(lane_part)
                src, dst = c.getFromLane().getID(), c.getToLane().getID()
                leaving.setdefault(src, []).append((jid, k))
                lane, through = via, 0.0
                while lane is not None and lane.startswith(":") and lane not in internal:
                    internal[lane] = (jid, k)
                    before.setdefault(dst, []).append((lane, 0.0))
                    info = self.net.getLane(lane)
                    through += info.getLength()
                    nxt = [o.getViaLaneID() for o in info.getOutgoing() if o.getViaLaneID()]
                    lane = nxt[0] if nxt else None
                before.setdefault(dst, []).append((src, through))
        return internal, leaving, before

    def link_of(self, internal_lane: str) -> tuple[str, int] | None:
        """(junction, link index) of the link an internal lane is part of; None for any other lane."""
        return self._links[0].get(internal_lane)

    def must_yield(self, junction_id: str, mine: int, other: int) -> bool:
        """SUMO's right of way: link ``mine`` of the junction waits for link ``other`` (its response bit)."""
        resp = self.net.getNode(junction_id)._prohibits.get(mine, "")
        return other < len(resp) and resp[-(other + 1)] == "1"

    def are_foes(self, junction_id: str, a: int, b: int) -> bool:
        """Links a and b of the junction cross or merge (SUMO's foes bit)."""
        foes = self.net.getNode(junction_id)._foes.get(a, "")
        return b < len(foes) and foes[-(b + 1)] == "1"

    def approach_links(self, junction_id: str, within_m: float) -> dict[str, frozenset[int]]:
        """Lanes from which a vehicle reaches the junction within ``within_m`` of lane (the end of the lane
        it is on counted from its start) -> the junction's links it may take there: its incoming lanes, the
        lanes and junction lanes before them."""
        key = (junction_id, round(within_m, 1))
        cache = self.__dict__.setdefault("_approach_cache", {})
        if key in cache:
            return cache[key]
        _, leaving, before = self._links
        out: dict[str, set[int]] = {}
        frontier: list[tuple[float, str, frozenset[int]]] = []
        for lane, links in leaving.items():
            mine = frozenset(k for j, k in links if j == junction_id)
            if mine:
                frontier.append((0.0, lane, mine))
        seen: dict[tuple[str, frozenset[int]], float] = {}
        while frontier:
            d, lane, links = frontier.pop()
            if seen.get((lane, links), float("inf")) <= d:
                continue
            seen[(lane, links)] = d
            out.setdefault(lane, set()).update(links)
            if lane.startswith(":") and self._links[0].get(lane, ("",))[0] == junction_id:
                continue
            length = self.net.getLane(lane).getLength() if not lane.startswith(":") else 0.0
            for prev, gap in before.get(lane, []):
                nd = d + length + gap
                if nd < within_m and not self._links[0].get(prev, ("",))[0] == junction_id:
                    frontier.append((nd, prev, links))
        cache[key] = result = {lane: frozenset(v) for lane, v in out.items()}
        return result

    def shortest_path(self, from_edge: str, to_edge: str) -> list[str] | None:
        path, _ = self.net.getShortestPath(self.edge(from_edge), self.edge(to_edge), vClass=EGO_VCLASS)
        return [e.getID() for e in path] if path else None

    # -------------------------------------------------------- geometry
    @cached_property
    def bounds(self) -> tuple[float, float, float, float]:
        (xmin, ymin), (xmax, ymax) = self.net.getBBoxXY()
        return float(xmin), float(ymin), float(xmax), float(ymax)

    @cached_property
    def _lane_index(self) -> tuple[np.ndarray, np.ndarray, list[str]]:
        """Segment arrays of every lane for nearest-lane queries."""
        a, b, ids = [], [], []
        for lane in self.lanes.values():
            if len(lane.shape) < 2:
                continue
            a.append(lane.shape[:-1])
            b.append(lane.shape[1:])
            ids.extend([lane.id] * (len(lane.shape) - 1))
        return np.concatenate(a), np.concatenate(b), ids

    def lanes_near(self, x: float, y: float, radius: float) -> list[str]:
        """Ids of lanes with a segment within radius of (x, y)."""
        a, b, ids = self._lane_index
        p = np.array([x, y])
        ab = b - a
        t = np.clip(((p - a) * ab).sum(1) / np.maximum((ab**2).sum(1), 1e-12), 0, 1)
        d = np.hypot(*(a + ab * t[:, None] - p).T)
        return sorted({ids[i] for i in np.nonzero(d <= radius)[0]})

    def junction_shape(self, junction_id: str) -> np.ndarray:
        return np.asarray(self.net.getNode(junction_id).getShape(), dtype=np.float64)


def _strongly_connected(succ: dict[str, list[str]]) -> list[list[str]]:
    """Tarjan's strongly connected components of a directed graph (node -> successors), iteratively (a real
    network is deeper than Python's recursion limit)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on_stack: set[str] = set()
    stack: list[str] = []
    comps: list[list[str]] = []
    counter = 0
    for root in succ:
        if root in index:
            continue
        work = [(root, 0)]
        while work:
            node, i = work.pop()
            if i == 0:
                index[node] = low[node] = counter
                counter += 1
                stack.append(node)
                on_stack.add(node)
            nexts = succ.get(node, [])
            for j in range(i, len(nexts)):
                m = nexts[j]
                if m not in index:
                    work.append((node, j + 1))
                    work.append((m, 0))
                    break
                if m in on_stack:
                    low[node] = min(low[node], index[m])
            else:
                if low[node] == index[node]:
                    comp = []
                    while True:
                        m = stack.pop()
                        on_stack.discard(m)
                        comp.append(m)
                        if m == node:
                            break
                    comps.append(comp)
                if work:
                    parent = work[-1][0]
                    low[parent] = min(low[parent], low[node])
    return comps
