"""The leaderboard's infraction tests, one small incremental class each
(scoring.md). Each reads plain values (ego box, progress, actors, signal
states, lane geometry) and returns the Infractions it found this step.
No simulator is touched: every rule is tested on constructed sequences."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from ..world import geometry
from ..world.observation import Actor, EgoState
from .lanes import LaneIndex
from .metrics import box_gap
from .scoring import COLLISION_TYPE, OUTSIDE_ROUTE_LANES, RED_LIGHT, STOP_SIGN, Infraction


@dataclass(frozen=True)
class CriteriaConfig:
    """Thresholds of the infraction tests; defaults are Leaderboard 1.0's."""

    collision_repeat_s: float = 5.0
    """a contact with the same actor within this of the last counts once [s]"""
    collision_repeat_m: float = 3.0
    """... or with the ego within this of where that last contact was [m]"""
    light_lateral_m: float = 3.5
    """a route stop line only counts when the ego is this close to the route [m]"""
    stop_speed_mps: float = 0.1
    """'stopped' at a stop sign: below this speed [m/s]"""
    stop_zone_m: float = 5.0
    """the stop must happen with the front bumper at most this far before the line [m]"""
    stop_past_m: float = 1.0
    """... or up to this far past it; the verdict falls when the bumper leaves the zone [m]"""
    lane_tolerance_m: float = 1.3
    """outside the lanes: centre more than lane_width/2 + this from every car lane [m]"""
    wrong_way_rad: float = math.radians(120.0)
    """wrong way: heading differs from every lane containing the ego by more than this"""
    wrong_way_junction_rad: float = math.radians(150.0)
    """... the same inside junctions, where lanes cross at any angle"""


# ------------------------------------------------------------ collisions
@dataclass
class Collision:
    t: float
    actor_id: str
    actor_class: str
    x: float
    y: float
    ego_speed_mps: float
    actor_speed_mps: float
    ego_at_fault: bool
    """heuristic: the other actor was ahead of the ego's centre line of travel
    and the ego was moving; a rear-end by a follower is not the ego's fault"""


class CollisionRule:
    """Our own oriented-box overlap of the ego against every actor (never
    SUMO's collision detection). Repeated contacts with one actor count
    once (scoring.md): a contact within 5 s of that actor's last contact,
    or with the ego within 3 m of where that last contact was, is the same
    one (a lasting contact is one)."""

    def __init__(self, cfg: CriteriaConfig):
        self.cfg = cfg
        self.collisions: list[Collision] = []
        self._last_contact: dict[str, tuple[float, float, float]] = {}

    def update(self, t: float, ego: EgoState, actors: list[Actor]) -> list[Infraction]:
        cfg = self.cfg
        reach = math.hypot(ego.length, ego.width) / 2.0
        mine = None
        out = []
        for a in actors:
            r = reach + math.hypot(a.length, a.width) / 2.0  # circumscribed circles
            if abs(a.x - ego.cx) > r or abs(a.y - ego.cy) > r:
                continue
            if mine is None:
                mine = geometry.box_corners(ego.cx, ego.cy, ego.yaw, ego.length, ego.width)
            if not geometry.boxes_overlap(mine, geometry.box_corners(a.x, a.y, a.yaw, a.length, a.width)):
                continue
            last = self._last_contact.get(a.id)
            self._last_contact[a.id] = (t, ego.cx, ego.cy)
            if last is not None and (t - last[0] <= cfg.collision_repeat_s
                                     or math.hypot(ego.cx - last[1], ego.cy - last[2]) <= cfg.collision_repeat_m):
                continue  # the same contact
            rel = np.array([a.x - ego.cx, a.y - ego.cy])
            ahead = float(rel @ np.array([math.cos(ego.yaw), math.sin(ego.yaw)])) > ego.length / 4.0
            c = Collision(round(t, 3), a.id, a.cls, round(a.x, 3), round(a.y, 3), round(ego.speed, 3),
                          round(a.speed, 3), bool(ahead and ego.speed > 0.3))
            self.collisions.append(c)
            out.append(Infraction(COLLISION_TYPE.get(a.cls, COLLISION_TYPE["vehicle"]), c.t, round(ego.cx, 3),
                                  round(ego.cy, 3), a.id, a.cls,
                                  {"ego_speed_mps": c.ego_speed_mps, "actor_speed_mps": c.actor_speed_mps,
                                   "ego_at_fault": c.ego_at_fault, "actor_x": c.x, "actor_y": c.y,
                                   "actor_type": a.type_id}))
        return out


# ------------------------------------------------------ lights and stops
@dataclass(frozen=True)
class StopLine:
    """A stop line on the route: s of the line, and what controls it."""

    s: float
    """route distance of the line [m]"""
    control_id: str
    """signal id (lights) or junction id (stop signs)"""
    link_index: int = -1
    xy: tuple[float, float] = (math.nan, math.nan)


class RedLightRule:
    """Crossing a route stop line with the front bumper while its signal is
    red ('r', or red-amber 'u') is one red-light infraction per line. The
    signal state is the latest the caller reported (the ground truth of the
    last agent step, <= 0.1 s old). The leaderboard tests the car's tail
    against the line; the front bumper is the moment the car commits, and
    a car that entered on amber is not penalised for its tail."""

    RED = ("r", "u")

    def __init__(self, lines: list[StopLine], cfg: CriteriaConfig):
        self.lines = sorted(lines, key=lambda l: l.s)
        self.cfg = cfg
        self.signals: dict[tuple[str, int], str] = {}
        self.crossed: list[tuple[StopLine, str]] = []

    def update(self, t: float, ego: EgoState, front_prev: float, front_s: float, lateral_m: float,
               signals: Mapping | None = None) -> list[Infraction]:
        if signals:
            self.signals.update(signals)
        out = []
        if front_s <= front_prev:
            return out
        for line in self.lines:
            if line.s > front_s:
                break
            if line.s <= front_prev or abs(lateral_m) > self.cfg.light_lateral_m:
                continue
            state = self.signals.get((line.control_id, line.link_index), "?")
            self.crossed.append((line, state))
            if state in self.RED:
                out.append(Infraction(RED_LIGHT, round(t, 3), round(ego.cx, 3), round(ego.cy, 3), line.control_id,
                                      "traffic_light", {"link_index": line.link_index, "state": state,
                                                        "speed_mps": round(ego.speed, 3),
                                                        "stop_x": line.xy[0], "stop_y": line.xy[1]}))
        return out


class StopSignRule:
    """Passing a stop-sign line without having stood (< 0.1 m/s) with the
    front bumper in its zone (stop_zone_m before to stop_past_m after the
    line) is one stop infraction. The verdict falls when the bumper leaves
    the zone past the line."""

    def __init__(self, lines: list[StopLine], cfg: CriteriaConfig):
        self.lines = sorted(lines, key=lambda l: l.s)
        self.cfg = cfg
        self._stood: set[int] = set()
        self._done: set[int] = set()
        self.passed: list[tuple[StopLine, bool]] = []

    def update(self, t: float, ego: EgoState, front_prev: float, front_s: float, lateral_m: float) -> list[Infraction]:
        cfg = self.cfg
        out = []
        for i, line in enumerate(self.lines):
            if i in self._done:
                continue
            if line.s - front_s > cfg.stop_zone_m:
                break
            if front_s - line.s <= cfg.stop_past_m and ego.speed < cfg.stop_speed_mps and abs(lateral_m) <= cfg.light_lateral_m:
                self._stood.add(i)
            if front_s - line.s > cfg.stop_past_m >= front_prev - line.s:
                self._done.add(i)
                if abs(lateral_m) > cfg.light_lateral_m:
                    continue
                stood = i in self._stood
                self.passed.append((line, stood))
                if not stood:
                    out.append(Infraction(STOP_SIGN, round(t, 3), round(ego.cx, 3), round(ego.cy, 3),
                                          line.control_id, "stop_sign",
                                          {"speed_mps": round(ego.speed, 3), "stop_x": line.xy[0],
                                           "stop_y": line.xy[1]}))
            elif front_s - line.s > cfg.stop_past_m:
                self._done.add(i)  # passed before the rule saw it (started beyond the line)
        return out


# --------------------------------------------------------- route lanes
OFF_ROAD, SIDEWALK, WRONG_WAY = "off_road", "sidewalk", "wrong_way"


@dataclass
class OutsideLanesRule:
    """Share of the completed route driven outside the route lanes, as the
    leaderboard's OutsideRouteLanesTest: the distance counted is route
    progress (metres of route newly completed), and a metre counts as
    'outside' when the ego's centre is

    - off the lanes: more than lane_width/2 + 1.3 m from every car lane;
    - on a sidewalk: inside a sidewalk lane and inside no car lane;
    - the wrong way: inside car lanes none of which runs within 120 deg
      (150 deg in junctions) of the ego's heading. Between lanes the last
      verdict holds, as the leaderboard keeps its wrong-lane state."""

    cars: LaneIndex
    walks: LaneIndex
    cfg: CriteriaConfig
    total_m: float = 0.0
    outside_m: float = 0.0
    state: str = ""
    """'' inside the route lanes, else OFF_ROAD / SIDEWALK / WRONG_WAY"""
    _wrong: bool = False
    _open: Infraction | None = None
    stretches: list[Infraction] = field(default_factory=list)

    @property
    def pct(self) -> float:
        return 100.0 * self.outside_m / self.total_m if self.total_m > 0 else 0.0

    def classify(self, ego: EgoState) -> str:
        q = self.cars.query(ego.cx, ego.cy)
        if q.edge_gap_m > self.cfg.lane_tolerance_m + 1e-3:  # 1 mm: a driver held exactly at the limit is inside
            self._wrong = False
            return OFF_ROAD
        if q.edge_gap_m > 0.0:
            w = self.walks.query(ego.cx, ego.cy)
            if w.edge_gap_m <= 0.0:
                return SIDEWALK
            return WRONG_WAY if self._wrong else ""  # on the shoulder / between lanes: keep the verdict
        tol = self.cfg.wrong_way_junction_rad if q.inside_internal else self.cfg.wrong_way_rad
        diff = np.abs((q.inside_headings - ego.yaw + np.pi) % (2 * np.pi) - np.pi)
        self._wrong = bool(len(diff) and diff.min() > tol)
        return WRONG_WAY if self._wrong else ""

    def update(self, t: float, ego: EgoState, progress_m: float) -> list[Infraction]:
        """progress_m: route metres newly completed this step (>= 0)."""
        self.state = self.classify(ego)
        self.total_m += progress_m
        if self.state:
            self.outside_m += progress_m
            if self._open is None or self._open.detail["kind"] != self.state:
                self._close(t)
                self._open = Infraction(OUTSIDE_ROUTE_LANES, round(t, 3), round(ego.cx, 3), round(ego.cy, 3), "", "",
                                        {"kind": self.state, "t_end": round(t, 3), "distance_m": 0.0})
                self.stretches.append(self._open)
                out = [self._open]
            else:
                out = []
            self._open.detail["distance_m"] = round(self._open.detail["distance_m"] + progress_m, 3)
            self._open.detail["t_end"] = round(t, 3)
            return out
        self._close(t)
        return []

    def _close(self, t: float) -> None:
        self._open = None


# ------------------------------------------------------------- deadlock
@dataclass
class Blocker:
    actor_id: str
    actor_class: str
    relation: str
    """'ahead' (it stands in the ego's path) or 'mutual' (and the ego stands in its path)"""
    since_t: float
    gap_m: float
    x: float
    y: float


class DeadlockWatch:
    """While the ego stands, which standing actors block it: a standing
    actor whose box reaches into the corridor ahead of the ego's front
    bumper ('ahead'), and, if the ego also stands in that actor's corridor,
    'mutual' (two road users waiting for each other, the paper's case 2).

    The ego's corridor is the straight box ahead of its bumper and, when the
    route is known, the ego-wide band along the route's next ``corridor_m``
    metres: an ego that stands inside a turn faces across its own path, and
    the actor it waits for stands on the route, not straight ahead."""

    def __init__(self, corridor_m: float = 5.0, speed_mps: float = 0.1, period_s: float = 0.5):
        self.corridor_m = corridor_m
        self.speed_mps = speed_mps
        self.period_s = period_s
        """look every period_s while the ego stands (blockers stand for minutes) [s]"""
        self.current: dict[str, Blocker] = {}
        self._last_t = -math.inf

    @staticmethod
    def _corridor(x, y, yaw, length, width, ahead_m):
        """box in front of a box's front face, ahead_m long"""
        c, s = math.cos(yaw), math.sin(yaw)
        d = length / 2.0 + ahead_m / 2.0
        return geometry.box_corners(x + d * c, y + d * s, yaw, ahead_m, width)

    @staticmethod
    def _band(path: np.ndarray, width: float) -> list[np.ndarray]:
        """boxes, ``width`` wide, over the segments of a polyline"""
        out = []
        for (x0, y0), (x1, y1) in zip(path[:-1], path[1:]):
            seg = math.hypot(x1 - x0, y1 - y0)
            if seg > 1e-6:
                out.append(geometry.box_corners((x0 + x1) / 2.0, (y0 + y1) / 2.0, math.atan2(y1 - y0, x1 - x0),
                                                seg + 0.2, width))
        return out

    def update(self, t: float, ego: EgoState, actors: list[Actor], path_ahead: np.ndarray | None = None) -> None:
        """``path_ahead``: (M, 2) route points from the ego's front bumper
        on, ``corridor_m`` of route (None: the straight corridor only)."""
        if ego.speed >= self.speed_mps:
            self.current = {}
            self._last_t = -math.inf
            return
        if t - self._last_t < self.period_s - 1e-9:
            return
        self._last_t = t
        mine = [self._corridor(ego.cx, ego.cy, ego.yaw, ego.length, ego.width, self.corridor_m)]
        if path_ahead is not None and len(path_ahead) >= 2:
            mine += self._band(np.asarray(path_ahead, float), ego.width)
        ego_box = geometry.box_corners(ego.cx, ego.cy, ego.yaw, ego.length, ego.width)
        reach = ego.length / 2.0 + self.corridor_m + 1.0  # the route band lies within this too
        now: dict[str, Blocker] = {}
        for a in actors:
            if a.speed >= self.speed_mps:
                continue
            if math.hypot(a.x - ego.cx, a.y - ego.cy) > reach + math.hypot(a.length, a.width) / 2.0:
                continue
            box = geometry.box_corners(a.x, a.y, a.yaw, a.length, a.width)
            if not any(geometry.boxes_overlap(m, box) for m in mine):
                continue
            theirs = self._corridor(a.x, a.y, a.yaw, a.length, max(a.width, 0.5), self.corridor_m)
            rel = "mutual" if geometry.boxes_overlap(theirs, ego_box) else "ahead"
            prev = self.current.get(a.id)
            gap = box_gap(ego_box, box)
            now[a.id] = Blocker(a.id, a.cls, rel if prev is None or prev.relation == rel else "mutual",
                                prev.since_t if prev else t, round(gap, 2), round(a.x, 2), round(a.y, 2))
        self.current = now

    def blockers(self, t: float, min_s: float) -> list[dict]:
        """Actors that have blocked the ego for at least min_s, longest first."""
        out = [b for b in self.current.values() if t - b.since_t >= min_s]
        out.sort(key=lambda b: (b.since_t, b.actor_id))
        return [{"actor_id": b.actor_id, "actor_class": b.actor_class, "relation": b.relation,
                 "standing_s": round(t - b.since_t, 2), "gap_m": b.gap_m, "x": b.x, "y": b.y} for b in out]
