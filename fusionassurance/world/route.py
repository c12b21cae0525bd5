"""Routes: the TOML route file (a validated dataclass) and the planned route
on a network (a 1 m polyline with its lights, stops and junctions)."""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..core.errors import ConfigError
from ..core.paths import PRESETS_DIR, ROUTES_DIR, SUMO_NETS_DIR
from . import geometry
from .events import resolve, validate_event
from .network import EGO_VCLASS, RoadNetwork

DENSITY_MAX = 10.0
ROUTE_SPACING_M = 1.0


def preset_names(kind: str) -> list[str]:
    """Names of the weather or daylight presets (scenarios/presets/KIND.toml)."""
    path = PRESETS_DIR / f"{kind}.toml"
    with open(path, "rb") as fh:
        return list(tomllib.load(fh))


@dataclass(frozen=True)
class RouteSpec:
    """One route file. Exactly one of ``town`` / ``net`` names the network."""

    id: str
    source: str
    """the file it came from (or '<generated>')"""
    town: str | None
    net: str | None
    via_edges: tuple[str, ...] = ()
    via_points: tuple[tuple[float, float], ...] = ()
    density: float = 1.0
    seed: int = 0
    weather: str = "clear"
    daylight: str = "noon"
    description: str = ""
    events: tuple[dict, ...] = ()
    depart_pos_m: float = 5.0
    """start of the route along its first edge [m]"""
    arrival_margin_m: float = 5.0
    """the route ends this far before the end of its last edge [m]"""

    @property
    def net_path(self) -> Path:
        if self.net:
            return Path(self.net)
        return SUMO_NETS_DIR / str(self.town) / f"{self.town}.net.xml"


_FIELDS: dict[str, tuple[type | tuple, bool]] = {
    "id": (str, True), "town": (str, False), "net": (str, False),
    "via_edges": (list, False), "via_points": (list, False),
    "density": ((int, float), False), "seed": (int, False),
    "weather": (str, False), "daylight": (str, False), "description": (str, False),
    "events": (list, False), "depart_pos_m": ((int, float), False),
    "arrival_margin_m": ((int, float), False),
}


def parse_route(data: dict[str, Any], source: str) -> RouteSpec:
    """Validate a route table (from TOML or generated) into a RouteSpec.
    Checks types and names; network checks happen in ``validate_on_network``."""
    for key in data:
        if key not in _FIELDS:
            raise ConfigError(source, key, f"unknown field (known: {', '.join(_FIELDS)})")
    for key, (typ, required) in _FIELDS.items():
        if key not in data:
            if required:
                raise ConfigError(source, key, "missing required field")
            continue
        val = data[key]
        if isinstance(val, bool) or not isinstance(val, typ):
            raise ConfigError(source, key, f"expected {getattr(typ, '__name__', 'a number')}, got {type(val).__name__} {val!r}")
    if ("town" in data) == ("net" in data):
        raise ConfigError(source, "town", "give exactly one of 'town' or 'net'")
    if ("via_edges" in data) == ("via_points" in data):
        raise ConfigError(source, "via_edges", "give exactly one of 'via_edges' or 'via_points'")
    via_edges = tuple(data.get("via_edges", ()))
    if "via_edges" in data and (not via_edges or not all(isinstance(e, str) for e in via_edges)):
        raise ConfigError(source, "via_edges", "must be a non-empty list of edge ids")
    via_points: tuple = ()
    if "via_points" in data:
        try:
            via_points = tuple((float(p[0]), float(p[1])) for p in data["via_points"] if len(p) == 2)
        except (TypeError, ValueError, IndexError):
            via_points = ()
        if len(via_points) < 2 or len(via_points) != len(data["via_points"]):
            raise ConfigError(source, "via_points", "must be a list of at least two [x, y] pairs")
    density = float(data.get("density", 1.0))
    if not 0.0 <= density <= DENSITY_MAX:
        raise ConfigError(source, "density", f"must be in [0, {DENSITY_MAX}], got {density}")
    seed = data.get("seed", 0)
    if seed < 0:
        raise ConfigError(source, "seed", f"must be >= 0, got {seed}")
    for kind in ("weather", "daylight"):
        name = data.get(kind, RouteSpec.__dataclass_fields__[kind].default)
        names = preset_names(kind)
        if name not in names:
            raise ConfigError(source, kind, f"unknown preset '{name}' (known: {', '.join(names)})")
    events = data.get("events", [])


    for i, ev in enumerate(events):
        validate_event(ev, source, f"events[{i}]")
    if "town" in data and not (SUMO_NETS_DIR / data["town"] / "town.toml").is_file():
        known = sorted(p.name for p in SUMO_NETS_DIR.iterdir() if (p / "town.toml").is_file())
        raise ConfigError(source, "town", f"unknown town '{data['town']}' (known: {', '.join(known)})")
    if "net" in data and not Path(data["net"]).is_file():
        raise ConfigError(source, "net", f"network file not found: {data['net']}")
    return RouteSpec(
        id=data["id"], source=source, town=data.get("town"), net=data.get("net"),
        via_edges=via_edges, via_points=via_points, density=density, seed=int(seed),
        weather=data.get("weather", "clear"), daylight=data.get("daylight", "noon"),
        description=data.get("description", ""), events=tuple(events),
        depart_pos_m=float(data.get("depart_pos_m", 5.0)),
        arrival_margin_m=float(data.get("arrival_margin_m", 5.0)),
    )


def load_route_file(path: str | Path) -> RouteSpec:
    path = Path(path)
    try:
        with open(path, "rb") as fh:
            data = tomllib.load(fh)
    except FileNotFoundError:
        raise ConfigError(path, None, "route file not found") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(path, None, f"not valid TOML: {exc}") from None
    spec = parse_route(data, str(path))
    if spec.id != path.stem:
        raise ConfigError(path, "id", f"'{spec.id}' must equal the file name '{path.stem}'")
    return spec


def load_routes(directory: str | Path = ROUTES_DIR) -> list[RouteSpec]:
    """Every *.toml below directory, sorted by id; ids must be unique."""
    directory = Path(directory)
    if not directory.is_dir():
        raise ConfigError(directory, None, "scenario folder not found")
    specs = [load_route_file(p) for p in sorted(directory.rglob("*.toml"))]
    seen: dict[str, str] = {}
    for s in specs:
        if s.id in seen:
            raise ConfigError(s.source, "id", f"duplicate route id '{s.id}' (also in {seen[s.id]})")
        seen[s.id] = s.source
    return sorted(specs, key=lambda s: s.id)


def select_routes(specs: list[RouteSpec], selector: str) -> list[RouteSpec]:
    """'all', or a comma-separated list of ids / town names."""
    if selector == "all":
        return list(specs)
    by_id = {s.id: s for s in specs}
    out: list[RouteSpec] = []
    for tok in [t.strip() for t in selector.split(",") if t.strip()]:
        if tok in by_id:
            out.append(by_id[tok])
        elif any(s.town == tok for s in specs):
            out.extend(s for s in specs if s.town == tok)
        else:
            raise ConfigError("--routes", None, f"unknown route or town '{tok}'")
    unique: dict[str, RouteSpec] = {}
    for s in out:  # a route named twice (or by id and town) runs once
        unique.setdefault(s.id, s)
    return list(unique.values())


# --------------------------------------------------------------- planning
@dataclass(frozen=True)
class RouteLight:
    s: float
    """route distance of the stop line [m]"""
    tls_id: str
    link_index: int
    xy: tuple[float, float]


@dataclass(frozen=True)
class RouteStop:
    s: float
    junction_id: str
    allway: bool
    xy: tuple[float, float]


@dataclass(frozen=True)
class RouteJunction:
    s_entry: float
    s_exit: float
    junction_id: str
    link_state: str
    """SUMO link state of the route's connection (M, m, =, s, w, o ...)"""
    tls: bool
    tls_id: str = ""
    link_index: int = -1
    via_lane: str = ""
    """the connection's first internal lane (``RoadNetwork.link_of`` gives its junction link)"""


@dataclass
class PlannedRoute:
    """A route on a network: edges, a 1 m polyline and what lies along it."""

    spec: RouteSpec
    edges: list[str]
    points: np.ndarray
    """(N, 2) map frame, ROUTE_SPACING_M apart"""
    s: np.ndarray
    """(N,) arc length [m]"""
    lane_ids: list[str]
    """lane at each point"""
    speed_mps: np.ndarray
    """lane speed limit at each point"""
    lights: list[RouteLight] = field(default_factory=list)
    stops: list[RouteStop] = field(default_factory=list)
    junctions: list[RouteJunction] = field(default_factory=list)
    events: list = field(default_factory=list)
    """scripted events resolved onto the route (world.events.EventPlan)"""

    @property
    def length_m(self) -> float:
        return float(self.s[-1])

    @property
    def yaw(self) -> np.ndarray:
        d = np.diff(self.points, axis=0)
        yaw = np.arctan2(d[:, 1], d[:, 0])
        return np.append(yaw, yaw[-1])

    def index_at(self, s: float) -> int:
        return int(np.clip(np.searchsorted(self.s, s), 0, len(self.s) - 1))

    def in_junction(self, s: float) -> bool:
        return any(j.s_entry <= s <= j.s_exit for j in self.junctions)


def _route_edges(spec: RouteSpec, net: RoadNetwork) -> list[str]:
    src = spec.source
    if spec.via_points:
        via = []
        for i, (x, y) in enumerate(spec.via_points):
            cands = net.net.getNeighboringEdges(x, y, r=20.0)
            cands = [(d, e) for e, d in cands if e.getFunction() == "" and e.allows(EGO_VCLASS)]
            if not cands:
                raise ConfigError(src, f"via_points[{i}]", f"no drivable edge within 20 m of ({x}, {y})")
            via.append(min(cands, key=lambda c: c[0])[1].getID())
    else:
        via = list(spec.via_edges)
    for i, e in enumerate(via):
        if not net.has_edge(e):
            raise ConfigError(src, f"via_edges[{i}]", f"edge '{e}' is not in {net.path.name}")
        if not net.edge(e).allows(EGO_VCLASS):
            raise ConfigError(src, f"via_edges[{i}]", f"edge '{e}' does not allow passenger cars")
    edges = [via[0]]
    for i in range(1, len(via)):
        if via[i] == edges[-1]:
            continue
        path = net.shortest_path(edges[-1], via[i])
        if not path:
            raise ConfigError(src, f"via_edges[{i}]", f"no drivable path from '{edges[-1]}' to '{via[i]}' (unconnected edges)")
        edges.extend(path[1:])
    return edges


def _internal_chain(net: RoadNetwork, via_lane_id: str) -> list[str]:
    """Internal lanes of one connection, in driving order."""
    chain = []
    lane_id = via_lane_id
    while lane_id:
        chain.append(lane_id)
        outs = net.net.getLane(lane_id).getOutgoing()
        lane_id = outs[0].getViaLaneID() if outs and outs[0].getViaLaneID() else ""
        if len(chain) > 10:
            break
    return chain


def plan_route(spec: RouteSpec, net: RoadNetwork) -> PlannedRoute:
    """Edges -> lane-level polyline through the junctions' internal lanes,
    with the lights, stop lines and junctions along it."""
    edges = _route_edges(spec, net)
    if len(edges) != len(set(edges)):
        pass  # loops are allowed; progress tracking is windowed
    pieces: list[tuple[np.ndarray, str]] = []  # (shape, lane id)
    marks: list[tuple[str, int, Any]] = []  # (kind, piece index, connection)
    entry_lane = None
    for i, eid in enumerate(edges):
        edge = net.edge(eid)
        car_lanes = [l for l in edge.getLanes() if l.allows(EGO_VCLASS)]
        conn = None
        if i + 1 < len(edges):
            conns = [c for c in edge.getConnections(net.edge(edges[i + 1])) if c.getFromLane().allows(EGO_VCLASS)]
            if not conns:
                raise ConfigError(spec.source, "via_edges", f"no lane connection from '{eid}' to '{edges[i + 1]}'")
            same = [c for c in conns if entry_lane is not None and c.getFromLane().getID() == entry_lane]
            conn = same[0] if same else min(conns, key=lambda c: c.getFromLane().getIndex())
            exit_lane = conn.getFromLane()
        else:
            exit_lane = next((l for l in car_lanes if l.getID() == entry_lane), car_lanes[0])
        entry = net.lanes.get(entry_lane) if entry_lane else None
        shape = net.lanes[exit_lane.getID()].shape
        if entry is not None and entry.id != exit_lane.getID():
            shape = _blend(entry.shape, shape)  # lane change along the edge
        pieces.append((shape, exit_lane.getID()))
        if conn is not None:
            marks.append(("edge_end", len(pieces) - 1, conn))
            chain = _internal_chain(net, conn.getViaLaneID()) if conn.getViaLaneID() else []
            for lid in chain:
                pieces.append((net.lanes[lid].shape, lid))
            marks.append(("junction_end", len(pieces) - 1, conn))
            entry_lane = conn.getToLane().getID()

    # concatenate, remembering where each piece ends
    pts, lane_of_pt, piece_end_s = [], [], []
    s_total = 0.0
    last = None
    for shape, lid in pieces:
        shape = shape if last is None else np.vstack([last[None, :], shape])
        shape = geometry.dedupe(shape)
        seg_s = geometry.polyline_length(shape)
        start = 0 if last is None else 1
        pts.append(shape[start:])
        lane_of_pt.extend([lid] * (len(shape) - start))
        s_total += seg_s[-1]
        piece_end_s.append(s_total)
        last = shape[-1]
    raw = np.vstack(pts)
    raw_s = geometry.polyline_length(raw)
    # trim to depart / arrival positions
    first_len = net.lanes[pieces[0][1]].shape
    s0 = min(spec.depart_pos_m, max(0.0, geometry.polyline_length(first_len)[-1] - 1.0))
    s1 = max(s0 + 1.0, raw_s[-1] - spec.arrival_margin_m)
    fine, fine_s = geometry.resample(raw, ROUTE_SPACING_M / 4)
    keep = (fine_s >= s0) & (fine_s <= s1)
    trimmed = fine[keep]
    points, s = geometry.resample(trimmed, ROUTE_SPACING_M)
    # lane id / speed at each resampled point
    raw_idx = np.clip(np.searchsorted(raw_s, s + s0 - 1e-9, side="left"), 0, len(raw) - 1)  # the vertex ending the point's segment
    lane_ids = [lane_of_pt[i] for i in raw_idx]
    speed = np.array([net.lanes[l].speed_mps for l in lane_ids])

    route = PlannedRoute(spec=spec, edges=edges, points=points, s=s, lane_ids=lane_ids, speed_mps=speed)
    for kind, pidx, conn in marks:
        end_s = piece_end_s[pidx] - s0
        if kind == "edge_end":
            xy = tuple(pieces[pidx][0][-1])
            junction = conn.getFrom().getToNode().getID() if hasattr(conn, "getFrom") else ""
            if conn.getTLSID():
                route.lights.append(RouteLight(end_s, conn.getTLSID(), conn.getTLLinkIndex(), xy))
            if conn.getState() in ("s", "w"):
                route.stops.append(RouteStop(end_s, junction, conn.getState() == "w", xy))
            jstart = end_s
        else:
            junction = conn.getFrom().getToNode().getID()
            route.junctions.append(RouteJunction(jstart, end_s, junction, conn.getState(), bool(conn.getTLSID()),
                                                 conn.getTLSID() or "", conn.getTLLinkIndex() if conn.getTLSID() else -1,
                                                 conn.getViaLaneID() or ""))
    route.lights = [l for l in route.lights if 0 <= l.s <= route.length_m + 1]
    route.stops = [x for x in route.stops if 0 <= x.s <= route.length_m + 1]


    route.events = resolve(spec.events, route, spec.source)
    return route


def _blend(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Move from polyline a to polyline b over the middle of their length."""
    n = 50
    pa, _ = geometry.resample(a, max(geometry.polyline_length(a)[-1] / n, 0.05))
    pb, _ = geometry.resample(b, max(geometry.polyline_length(b)[-1] / n, 0.05))
    m = min(len(pa), len(pb))
    f = np.linspace(0, 1, m)
    w = np.clip((f - 0.2) / 0.5, 0, 1)
    w = w * w * (3 - 2 * w)
    return pa[:m] * (1 - w[:, None]) + pb[:m] * w[:, None]


def route_length_m(spec: RouteSpec, net: RoadNetwork) -> float:
    return plan_route(spec, net).length_m


def route_to_map(route: PlannedRoute, s: float, d: float) -> tuple[float, float, float]:
    """Route frame (arc length s, lateral offset d, left +) -> map x, y and
    the route's heading there. Beyond the ends the route is extended straight."""
    pts, ss = route.points, route.s
    i = int(np.clip(np.searchsorted(ss, s) - 1, 0, len(ss) - 2))
    seg = pts[i + 1] - pts[i]
    length = float(np.hypot(*seg)) or 1e-9
    u = seg / length
    base = pts[i] + u * (s - ss[i])
    return float(base[0] - d * u[1]), float(base[1] + d * u[0]), math.atan2(u[1], u[0])


def heading_at(route: PlannedRoute, s: float) -> float:
    i = route.index_at(s)
    j = min(i + 1, len(route.points) - 1)
    i = j - 1 if j > 0 else 0
    d = route.points[j] - route.points[i]
    return math.atan2(d[1], d[0])


def find_route(route_id: str):
    """A RouteSpec by id (scenarios/routes) or by a path to a route file."""
    p = Path(route_id)
    if p.suffix == ".toml" and p.is_file():
        return load_route_file(p)
    for spec in load_routes():
        if spec.id == route_id:
            return spec
    raise ConfigError("--route", None, f"unknown route '{route_id}'")
