"""The static scene every sensor sees, built once per road network and cached:

- ground: a label raster (bit flags ``Ground``) of road, sidewalks, lane
  markings, stop lines, crossings and bike lanes, rendered lazily into
  windows snapped to a fixed grid (so a texel's value never depends on the
  ego's history), with a colour texture per weather;
- structures: extruded oriented boxes (``Prisms``) for buildings behind the
  sidewalks, signal poles, mast arms and heads, and stop-sign posts,
  synthesised deterministically from the network (hash of the edge id);
- signals and stop signs: where each head / sign stands and which SUMO
  links it shows.

Frames: map = SUMO x/y [m], z up from the road [m]."""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass, field
from enum import IntEnum, IntFlag
from typing import TYPE_CHECKING

import cv2
import numpy as np

from ..world import statics
from ..world.statics import lane_polygon, offset_polyline
from .prisms import Prisms

if TYPE_CHECKING:  # pragma: no cover
    from ..world.network import RoadNetwork

SIDEWALK_HEIGHT_M = 0.15
"""kerb height: sidewalks stand this far above the road [m]"""
MARKING_WIDTH_M = 0.2
DASH_M, GAP_M = 3.0, 5.0
"""lane-divider dashes [m]"""
GRID_CELL_M = 32.0
"""spatial index cell for structures [m]"""


class Ground(IntFlag):
    """Bits of the ground label raster."""

    DRIVABLE = 1
    SIDEWALK = 2
    LANE_WHITE = 4
    """lane dividers and edge lines"""
    LANE_YELLOW = 8
    """centre line between opposite directions"""
    STOP_LINE = 16
    CROSSING = 32
    """zebra stripe"""
    BIKE = 64
    KERB = 128
    """the kerb edge of a sidewalk"""


class Material(IntEnum):
    """Lidar materials (reflectivity in ``REFLECTIVITY``)."""

    NONE = 0
    ASPHALT = 1
    MARKING = 2
    SIDEWALK = 3
    GRASS = 4
    KERB = 5
    BUILDING = 6
    POLE = 7
    SIGN = 8
    VEHICLE = 9
    BICYCLE = 10
    PEDESTRIAN = 11
    STATIC = 12
    SELF = 13
    """the ego's own body: blocks rays, returns nothing"""
    RAIN = 14


REFLECTIVITY = np.zeros(16, np.float32)
REFLECTIVITY[[Material.ASPHALT, Material.MARKING, Material.SIDEWALK, Material.GRASS, Material.KERB,
              Material.BUILDING, Material.POLE, Material.SIGN, Material.VEHICLE, Material.BICYCLE,
              Material.PEDESTRIAN, Material.STATIC, Material.RAIN]] = [
    0.12, 0.55, 0.25, 0.18, 0.3, 0.35, 0.5, 0.9, 0.45, 0.4, 0.3, 0.35, 0.05]


class Kind(IntEnum):
    """What a prism is (how the camera draws it)."""

    BUILDING = 0
    POLE = 1
    HEAD = 2
    """a signal head (the camera draws its lamps)"""
    SIGN = 3
    """a stop-sign plate (the camera draws an octagon)"""
    ACTOR = 4
    EGO = 5


def _ground_material_lut() -> np.ndarray:
    lut = np.full(256, Material.GRASS, np.uint8)
    for v in range(256):
        g = Ground(v)
        if g & (Ground.LANE_WHITE | Ground.LANE_YELLOW | Ground.STOP_LINE | Ground.CROSSING):
            lut[v] = Material.MARKING
        elif g & Ground.KERB:
            lut[v] = Material.KERB
        elif g & Ground.SIDEWALK:
            lut[v] = Material.SIDEWALK
        elif g & (Ground.DRIVABLE | Ground.BIKE):
            lut[v] = Material.ASPHALT
    return lut


GROUND_MATERIAL = _ground_material_lut()
RAISED = np.array([bool(Ground(v) & (Ground.SIDEWALK | Ground.KERB)) and not (Ground(v) & Ground.CROSSING)
                   for v in range(256)])
"""label values standing at the kerb height"""


def ground_colours(wetness: float = 0.0) -> np.ndarray:
    """(256, 3) float32 RGB albedo of every ground label value (0-255 scale);
    wet asphalt is darker and its markings lose contrast."""
    asphalt = np.array([92, 92, 96], np.float32) * (1.0 - 0.45 * wetness)
    colours = {
        "grass": np.array([88, 118, 66], np.float32) * (1.0 - 0.2 * wetness),
        "sidewalk": np.array([170, 166, 158], np.float32) * (1.0 - 0.3 * wetness),
        "kerb": np.array([205, 205, 200], np.float32) * (1.0 - 0.25 * wetness),
        "bike": np.array([150, 80, 70], np.float32) * (1.0 - 0.4 * wetness),
        "white": np.array([235, 235, 230], np.float32) * (1.0 - 0.25 * wetness),
        "yellow": np.array([235, 190, 40], np.float32) * (1.0 - 0.25 * wetness),
    }
    lut = np.empty((256, 3), np.float32)
    for v in range(256):
        g = Ground(v)
        if g & (Ground.STOP_LINE | Ground.CROSSING | Ground.LANE_WHITE):
            c = colours["white"]
        elif g & Ground.LANE_YELLOW:
            c = colours["yellow"]
        elif g & Ground.BIKE:
            c = colours["bike"]
        elif g & Ground.KERB:
            c = colours["kerb"]
        elif g & Ground.SIDEWALK:
            c = colours["sidewalk"]
        elif g & Ground.DRIVABLE:
            c = asphalt
        else:
            c = colours["grass"]
        lut[v] = c
    return lut


# ------------------------------------------------------------------ geometry
# offset_polyline and lane_polygon live with the buildings in world.statics (imported above)


def dashes(points: np.ndarray, dash: float = DASH_M, gap: float = GAP_M) -> list[np.ndarray]:
    """Split a polyline into dash pieces (each an (K, 2) polyline)."""
    p = np.asarray(points, dtype=np.float64)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(p, axis=0).T))])
    out = []
    start = gap / 2.0
    while start < s[-1]:
        end = min(start + dash, s[-1])
        ss = np.concatenate([[start], s[(s > start) & (s < end)], [end]])
        out.append(np.stack([np.interp(ss, s, p[:, 0]), np.interp(ss, s, p[:, 1])], axis=1))
        start += dash + gap
    return out


# ------------------------------------------------------------------- signals
@dataclass
class SignalTable:
    """Signal heads: one row each (map frame)."""

    tls_id: list[str] = field(default_factory=list)
    lane_id: list[str] = field(default_factory=list)
    link_indices: list[tuple[int, ...]] = field(default_factory=list)
    """the SUMO link indices of the lane this head shows"""
    rep_link: list[int] = field(default_factory=list)
    """the link shown when no route-specific state is known (straight if any)"""
    xyz: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    """centre of the head's face [m]"""
    facing: np.ndarray = field(default_factory=lambda: np.zeros(0))
    """direction the lamps face (towards approaching traffic) [rad]"""
    stop_line: np.ndarray = field(default_factory=lambda: np.zeros((0, 2, 2)))
    """the stop line the head controls: two map points across its lane"""


@dataclass
class StopSignTable:
    junction_id: list[str] = field(default_factory=list)
    xyz: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    """centre of the octagon [m]"""
    facing: np.ndarray = field(default_factory=lambda: np.zeros(0))


HEAD_W, HEAD_H, HEAD_D = 0.5, 1.2, 0.3
"""signal head box [m] (lamps slightly exaggerated so a small camera reads them)"""
LAMP_R = 0.17
"""lamp radius [m]"""
LAMP_DZ = 0.36
"""red lamp above, green below the centre [m]"""
SIGN_R = 0.45
"""stop-sign octagon radius [m]"""


# --------------------------------------------------------------------- scene
@dataclass
class GroundWindow:
    """One snapped window of the ground label raster."""

    x0: float
    """map x of the left edge [m]"""
    y1: float
    """map y of the top edge [m]"""
    res: float
    labels: np.ndarray
    """(N, N) uint8 ``Ground`` bits; row r at y1 - (r + .5) res, column c at x0 + (c + .5) res"""
    colours: dict = field(default_factory=dict)
    """wetness -> (N, N, 3) uint8 RGB texture"""

    def world_to_px(self) -> np.ndarray:
        """3x3 affine: map (x, y, 1) -> continuous texel (col, row, 1) (centres at integers)."""
        r = self.res
        return np.array([[1.0 / r, 0.0, -self.x0 / r - 0.5], [0.0, -1.0 / r, self.y1 / r - 0.5], [0.0, 0.0, 1.0]])

    def colour(self, wetness: float, grain: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
        """The RGB texture for a wetness (cached): albedo LUT plus a fixed grain."""
        key = round(float(wetness), 3)
        tex = self.colours.get(key)
        if tex is None:
            lut = np.clip(ground_colours(key), 0, 255).astype(np.uint8).reshape(1, 256, 3)
            tex = cv2.LUT(cv2.merge([self.labels] * 3), lut)
            pos, neg = grain
            n = self.labels.shape[0]
            reps = (n + pos.shape[0] - 1) // pos.shape[0]
            tex = cv2.subtract(cv2.add(tex, np.tile(pos, (reps, reps, 1))[:n, :n]), np.tile(neg, (reps, reps, 1))[:n, :n])
            self.colours[key] = tex
        return tex


class StaticScene:
    """Everything static a sensor needs, for one network (or none: flat grass)."""

    WINDOW_TEXELS = 1024
    SNAP_TEXELS = 128

    def __init__(self, network: "RoadNetwork | None", texture_m: float = 0.125, buildings: bool = True):
        self.network = network
        self.res = float(texture_m)
        self._windows: dict[tuple[int, int], GroundWindow] = {}
        self._window_order: list[tuple[int, int]] = []
        rng = np.random.default_rng(12345)  # fixed: the scene is a function of the network only
        g = 7.0 * rng.standard_normal((64, 64, 1)).repeat(3, axis=2)
        self.grain = (np.clip(g, 0, 255).astype(np.uint8), np.clip(-g, 0, 255).astype(np.uint8))
        """a fixed texture grain (+, -) tiled over the ground, aligned with the snap grid"""
        self._polys: list[tuple[int, np.ndarray]] = []  # (ground bits, polygon) in draw order
        self._lines: list[tuple[int, np.ndarray, float]] = []  # (bits, polyline, width)
        self.signals = SignalTable()
        self.stop_signs = StopSignTable()
        self.route_lanes: dict = {}
        self.tls_links: dict[tuple[str, int], str] = {}
        """(tls id, link index) -> the incoming lane id"""
        rows: list[tuple] = []
        if network is not None:
            self._build_ground(network)
            rows += self._build_signals(network)
            rows += self._build_stop_signs(network)
            if buildings:
                rows += self._build_buildings(network)
        self.prisms = Prisms.from_rows(rows)
        self._build_index()

    # -------------------------------------------------------- ground
    def _build_ground(self, net: "RoadNetwork") -> None:
        sn = net.net
        func = {e.getID(): e.getFunction() for e in sn.getEdges(withInternal=True)}
        polys, lines = self._polys, self._lines
        # 1. junction areas (drivable)
        for node in sn.getNodes():
            shp = node.getShape()
            if shp is not None and len(shp) >= 3:
                polys.append((Ground.DRIVABLE, np.asarray(shp, np.float64)))
        # 2. lanes: car lanes drivable, bike lanes, sidewalks raised with a kerb line
        walk, cross, side = [], [], []
        for lane in net.lanes.values():
            f = func.get(lane.edge_id, "")
            if len(lane.shape) < 2:
                continue
            if f == "walkingarea":
                if len(lane.shape) >= 3:
                    walk.append(np.asarray(lane.shape))
                continue
            if f == "crossing":
                cross.append(lane)
                continue
            poly = lane_polygon(lane.shape, lane.width_m)
            if lane.allows_cars:
                polys.append((Ground.DRIVABLE, poly))
            elif lane.sidewalk:
                side.append(poly)
            elif not lane.internal:
                sl = sn.getLane(lane.id)
                if sl.allows("bicycle"):
                    polys.append((Ground.DRIVABLE | Ground.BIKE, poly))
                else:
                    polys.append((Ground.DRIVABLE, poly))
        for poly in side + walk:
            polys.append((Ground.SIDEWALK, poly))
        for poly in side + walk:
            lines.append((Ground.SIDEWALK | Ground.KERB, np.vstack([poly, poly[:1]]), 0.15))
        # 3. zebra crossings: stripes across the walking direction
        for lane in cross:
            p = lane.shape
            length = float(np.hypot(*(p[-1] - p[0])))
            if length < 1.0:
                continue
            d = (p[-1] - p[0]) / length
            n = np.array([-d[1], d[0]])
            k = int(length / 1.0)
            for i in range(k):
                c = p[0] + d * (i + 0.5) * (length / k)
                a, b = c - d * 0.25, c + d * 0.25
                w = lane.width_m * 0.45
                polys.append((Ground.DRIVABLE | Ground.CROSSING, np.array([a + n * w, b + n * w, b - n * w, a - n * w])))
        # 4. lane markings on normal edges
        for edge in sn.getEdges(withInternal=False):
            if edge.getFunction() != "":
                continue
            lanes = sorted(edge.getLanes(), key=lambda l: l.getIndex())
            car = [l for l in lanes if l.allows("passenger")]
            if not car:
                continue
            infos = [net.lanes[l.getID()] for l in car]
            for a, b in zip(infos[:-1], infos[1:]):
                if b.index == a.index + 1:
                    for piece in dashes(offset_polyline(a.shape, a.width_m / 2.0)):
                        lines.append((Ground.DRIVABLE | Ground.LANE_WHITE, piece, MARKING_WIDTH_M))
            top = infos[-1]
            opposite = any(o.getToNode() is edge.getFromNode() for o in edge.getToNode().getOutgoing()
                           if o.getFunction() == "")
            left = offset_polyline(top.shape, top.width_m / 2.0 - MARKING_WIDTH_M / 2.0)
            lines.append((Ground.DRIVABLE | (Ground.LANE_YELLOW if opposite else Ground.LANE_WHITE), left,
                          MARKING_WIDTH_M))
            low = infos[0]
            lines.append((Ground.DRIVABLE | Ground.LANE_WHITE,
                          offset_polyline(low.shape, -low.width_m / 2.0 + MARKING_WIDTH_M), MARKING_WIDTH_M))
            # stop lines where the lane's links are signalised or stop-controlled
            for l in car:
                outs = l.getOutgoing()
                if not outs or not any(c.getTLSID() or c.getState() in ("s", "w") for c in outs):
                    continue
                info = net.lanes[l.getID()]
                end, prev = info.shape[-1], info.shape[-2]
                dvec = (end - prev) / max(np.hypot(*(end - prev)), 1e-9)
                nvec = np.array([-dvec[1], dvec[0]])
                c = end - dvec * 0.4
                hw = info.width_m / 2.0
                lines.append((Ground.DRIVABLE | Ground.STOP_LINE, np.array([c + nvec * hw, c - nvec * hw]), 0.4))
        self._poly_bbox = np.array([[p[:, 0].min(), p[:, 1].min(), p[:, 0].max(), p[:, 1].max()]
                                    for _, p in polys]) if polys else np.zeros((0, 4))
        self._line_bbox = np.array([[p[:, 0].min(), p[:, 1].min(), p[:, 0].max(), p[:, 1].max()]
                                    for _, p, _ in lines]) if lines else np.zeros((0, 4))

    # ------------------------------------------------------- signals
    def _build_signals(self, net: "RoadNetwork") -> list[tuple]:
        sn = net.net
        rows: list[tuple] = []
        per_lane: dict[str, tuple[str, list[tuple[int, str]]]] = {}
        for tls in sn.getTrafficLights():
            for in_lane, _out, idx in tls.getConnections():
                if not in_lane.allows("passenger") or in_lane.getEdge().getFunction() != "":
                    continue
                self.tls_links[(tls.getID(), int(idx))] = in_lane.getID()
                conn = next((c for c in in_lane.getOutgoing() if c.getTLLinkIndex() == idx), None)
                direction = conn.getDirection() if conn is not None else "s"
                per_lane.setdefault(in_lane.getID(), (tls.getID(), []))[1].append((int(idx), direction))
        by_edge: dict[str, list[str]] = {}
        for lane_id in sorted(per_lane):
            by_edge.setdefault(net.lanes[lane_id].edge_id, []).append(lane_id)
        heads_xyz, facing, stop_lines = [], [], []
        pole_rgb, head_rgb = (95, 95, 100), (30, 30, 32)
        for edge_id in sorted(by_edge):
            lane_ids = sorted(by_edge[edge_id], key=lambda i: net.lanes[i].index)
            infos = [net.lanes[i] for i in lane_ids]
            low = infos[0]
            end, prev = low.shape[-1], low.shape[-2]
            d = (end - prev) / max(np.hypot(*(end - prev)), 1e-9)
            n = np.array([-d[1], d[0]])
            yaw = math.atan2(d[1], d[0])
            # pole at the right roadside just past the stop line
            edge = sn.getEdge(edge_id)
            right = low.width_m / 2.0 + sum(l.getWidth() for l in edge.getLanes() if l.getIndex() < low.index) + 0.6
            pole = end + d * 0.8 - n * right
            rows.append((pole[0], pole[1], yaw, 0.22, 0.22, 0.0, 5.8, Material.POLE, Kind.POLE, pole_rgb, -1))
            # mast arm over the car lanes
            far = infos[-1]
            reach = right + float(np.dot(far.shape[-1] - end, n)) + 0.3
            arm_c = pole + n * reach / 2.0
            rows.append((arm_c[0], arm_c[1], yaw + math.pi / 2.0, reach, 0.15, 5.75, 5.9, Material.POLE, Kind.POLE,
                         pole_rgb, -1))
            for k, info in enumerate(infos):
                links = per_lane[info.id][1]
                rep = next((i for i, dirn in links if dirn == "s"), links[0][0])
                e2 = info.shape[-1]
                hw = info.width_m / 2.0
                sl = np.array([e2 + n * hw - d * 0.4, e2 - n * hw - d * 0.4])
                places = [np.array([e2[0] + d[0] * 0.8, e2[1] + d[1] * 0.8, 5.1])]
                if k == 0:  # a second, low head on the pole for a car at the line
                    places.append(np.array([pole[0] + n[0] * 0.45, pole[1] + n[1] * 0.45, 3.0]))
                for xyz in places:
                    ref = len(heads_xyz)
                    heads_xyz.append(xyz)
                    facing.append(yaw + math.pi)
                    stop_lines.append(sl)
                    self.signals.tls_id.append(per_lane[info.id][0])
                    self.signals.lane_id.append(info.id)
                    self.signals.link_indices.append(tuple(i for i, _ in links))
                    self.signals.rep_link.append(rep)
                    # head box centred a half depth behind its face
                    c = xyz[:2] + d * HEAD_D / 2.0
                    rows.append((c[0], c[1], yaw, HEAD_D, HEAD_W, xyz[2] - HEAD_H / 2.0, xyz[2] + HEAD_H / 2.0,
                                 Material.SIGN, Kind.HEAD, head_rgb, ref))
        if heads_xyz:
            self.signals.xyz = np.asarray(heads_xyz)
            self.signals.facing = np.asarray(facing)
            self.signals.stop_line = np.asarray(stop_lines)
        return rows

    def _build_stop_signs(self, net: "RoadNetwork") -> list[tuple]:
        sn = net.net
        rows: list[tuple] = []
        xyz, facing = [], []
        for edge in sorted(sn.getEdges(withInternal=False), key=lambda e: e.getID()):
            if edge.getFunction() != "":
                continue
            car = [l for l in edge.getLanes() if l.allows("passenger")]
            if not any(c.getState() in ("s", "w") for l in car for c in l.getOutgoing()):
                continue
            low = net.lanes[min(car, key=lambda l: l.getIndex()).getID()]
            end, prev = low.shape[-1], low.shape[-2]
            d = (end - prev) / max(np.hypot(*(end - prev)), 1e-9)
            n = np.array([-d[1], d[0]])
            yaw = math.atan2(d[1], d[0])
            right = low.width_m / 2.0 + sum(l.getWidth() for l in edge.getLanes() if l.getIndex() < low.index) + 0.5
            p = end - d * 0.5 - n * right
            rows.append((p[0], p[1], yaw, 0.08, 0.08, 0.0, 2.0, Material.POLE, Kind.POLE, (150, 150, 150), -1))
            ref = len(xyz)
            xyz.append((p[0] - d[0] * 0.06, p[1] - d[1] * 0.06, 2.0 + SIGN_R))
            facing.append(yaw + math.pi)
            self.stop_signs.junction_id.append(edge.getToNode().getID())
            c = p - d * 0.03
            rows.append((c[0], c[1], yaw, 0.04, 2 * SIGN_R, 2.0, 2.0 + 2 * SIGN_R, Material.SIGN, Kind.SIGN,
                         (200, 30, 30), ref))
        if xyz:
            self.stop_signs.xyz = np.asarray(xyz)
            self.stop_signs.facing = np.asarray(facing)
        return rows

    # ----------------------------------------------------- buildings
    def _build_buildings(self, net: "RoadNetwork") -> list[tuple]:
        """Prisms of the network's buildings (world.statics: the same boxes the ego collides with)."""
        palette = [(176, 150, 128), (150, 120, 100), (196, 186, 170), (128, 112, 110), (170, 170, 160),
                   (140, 150, 165), (190, 160, 120), (120, 125, 120)]
        b = statics.buildings(net)
        return [(b.cx[i], b.cy[i], b.yaw[i], b.length[i], b.width[i], 0.0, b.height[i], Material.BUILDING,
                 Kind.BUILDING, palette[int(b.shade[i] * len(palette)) % len(palette)], -1) for i in range(len(b))]

    # --------------------------------------------------------- index
    def _build_index(self) -> None:
        p = self.prisms
        self._cells: dict[tuple[int, int], np.ndarray] = {}
        if not len(p):
            self._radius = np.zeros(0)
            return
        self._radius = np.hypot(p.hl, p.hw)
        lo_i = np.floor((p.cx - self._radius) / GRID_CELL_M).astype(int)
        hi_i = np.floor((p.cx + self._radius) / GRID_CELL_M).astype(int)
        lo_j = np.floor((p.cy - self._radius) / GRID_CELL_M).astype(int)
        hi_j = np.floor((p.cy + self._radius) / GRID_CELL_M).astype(int)
        cells: dict[tuple[int, int], list[int]] = {}
        for k in range(len(p)):
            for i in range(lo_i[k], hi_i[k] + 1):
                for j in range(lo_j[k], hi_j[k] + 1):
                    cells.setdefault((i, j), []).append(k)
        self._cells = {key: np.asarray(v, np.int64) for key, v in cells.items()}

    def prisms_near(self, x: float, y: float, radius: float) -> np.ndarray:
        """Indices of the static prisms whose bounding circle comes within radius of (x, y)."""
        if not self._cells:
            return np.zeros(0, np.int64)
        i0, i1 = int(math.floor((x - radius) / GRID_CELL_M)), int(math.floor((x + radius) / GRID_CELL_M))
        j0, j1 = int(math.floor((y - radius) / GRID_CELL_M)), int(math.floor((y + radius) / GRID_CELL_M))
        parts = [self._cells[(i, j)] for i in range(i0, i1 + 1) for j in range(j0, j1 + 1) if (i, j) in self._cells]
        if not parts:
            return np.zeros(0, np.int64)
        idx = np.unique(np.concatenate(parts))
        p = self.prisms
        near = np.hypot(p.cx[idx] - x, p.cy[idx] - y) <= radius + self._radius[idx]
        return idx[near]

    # --------------------------------------------------------- windows
    def window_at(self, x: float, y: float) -> GroundWindow:
        """The ground window whose centre is the snap-grid point nearest (x, y):
        it reaches at least WINDOW/2 - SNAP/2 texels (56 m at 0.125 m) from (x, y)."""
        snap = self.SNAP_TEXELS * self.res
        key = (int(round(x / snap)), int(round(y / snap)))
        win = self._windows.get(key)
        if win is None:
            half = self.WINDOW_TEXELS * self.res / 2.0
            cx, cy = key[0] * snap, key[1] * snap
            win = GroundWindow(cx - half, cy + half, self.res, self._rasterise(cx - half, cy + half))
            self._windows[key] = win
            self._window_order.append(key)
            if len(self._window_order) > 6:
                self._windows.pop(self._window_order.pop(0), None)
        return win

    def _rasterise(self, x0: float, y1: float) -> np.ndarray:
        n, r = self.WINDOW_TEXELS, self.res
        lab = np.zeros((n, n), np.uint8)
        if not self._polys and not self._lines:
            return lab
        x1, y0 = x0 + n * r, y1 - n * r
        to_px = lambda p: np.round(np.stack([(p[:, 0] - x0) / r - 0.5, (y1 - p[:, 1]) / r - 0.5], 1) * 8).astype(np.int32)
        inside = lambda bb: (bb[:, 2] >= x0) & (bb[:, 0] <= x1) & (bb[:, 3] >= y0) & (bb[:, 1] <= y1)
        for k in np.nonzero(inside(self._poly_bbox))[0]:
            bits, poly = self._polys[k]
            cv2.fillPoly(lab, [to_px(poly)], int(bits), shift=3)  # later items overwrite earlier ones
        for k in np.nonzero(inside(self._line_bbox))[0]:
            bits, line, width = self._lines[k]
            t = max(1, int(round(width / r)))
            cv2.polylines(lab, [to_px(line)], False, int(bits), thickness=t, shift=3)
        return lab


_SCENES: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()
_EMPTY: dict[float, StaticScene] = {}


def scene_for(network: "RoadNetwork | None", texture_m: float = 0.125) -> StaticScene:
    """The cached StaticScene of a network (built on first use, ~0.1-1 s)."""
    if network is None:
        if texture_m not in _EMPTY:
            _EMPTY[texture_m] = StaticScene(None, texture_m)
        return _EMPTY[texture_m]
    per = _SCENES.setdefault(network, {})
    if texture_m not in per:
        per[texture_m] = StaticScene(network, texture_m)
    return per[texture_m]
