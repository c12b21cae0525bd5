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
from ..world.observation import STATIC, Actor, EgoState
from .lanes import LaneIndex, LaneLocator, LanePoint, locator_for  # noqa: F401 - the rules' lane ids
from .metrics import box_gap
from .leaderboard import ACTIVE_FRONT_COLLISION, ACTIVE_LATERAL_COLLISION, ACTIVE_REAR_COLLISION, COLLISION_PEDESTRIAN, COLLISION_STATIC, COLLISION_TYPE, COLLISION_VEHICLE, EGO_OFF_ONE_LANE, OUTSIDE_ROUTE_LANES, RED_LIGHT, STOP_SIGN, STOPPED_EGO_COLLISION, STOPPED_TRACK_COLLISION, Infraction, collision_at_fault
from .settings import CriteriaConfig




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
    category: str
    """nuPlan's collision type (scoring.COLLISION_CATEGORIES)"""
    ego_off_one_lane: bool | None
    """the ego's corners were not in one lane (or connected lanes); None without lane geometry"""
    ego_at_fault: bool | None
    """scoring.collision_at_fault(category, ego_off_one_lane)"""


def _segment_hits_box(p: np.ndarray, q: np.ndarray, box: np.ndarray) -> bool:
    """Does segment p-q touch convex quad ``box`` (separating axes: the box's two edge normals and the
    segment's normal)."""
    seg = np.stack([p, q])
    for edge in (box[1] - box[0], box[2] - box[1], q - p):
        axis = np.array([-edge[1], edge[0]])
        ps, pb = seg @ axis, box @ axis
        if ps.max() < pb.min() or pb.max() < ps.min():
            return False
    return True


EPS = 1e-6
"""[s] or [m]: float noise of times and places summed over steps"""


class CollisionRule:
    """Our own oriented-box overlap of the ego against every actor (never
    SUMO's collision detection), registered as scenario_runner 0.9.10's
    CollisionTest registers the contacts its sensor reports:

    - every step the locations of registered collisions farther than 5 m
      from the ego are forgotten, and the last registered actor is
      forgotten 5 s (strictly more) after its registration;
    - a contact with the last registered actor is ignored, and so is any
      contact while the ego is within 3 m of a remembered location,
      whoever the actor;
    - a registered contact remembers the ego's location and, unless the
      actor is static (CARLA's map geometry, id 0), the actor.

    Contacts starting in the same step are taken pedestrian first, then
    vehicles, then static, each by actor id (CARLA takes the physics
    engine's order); the first one registered hides the rest (same place).
    Each registered contact gets nuPlan's collision category and fault."""

    def __init__(self, cfg: CriteriaConfig):
        self.cfg = cfg
        self.collisions: list[Collision] = []
        self._places: list[tuple[float, float]] = []
        self._last_id: str | None = None
        self._last_t = -math.inf

    _ORDER = {COLLISION_PEDESTRIAN: 0, COLLISION_VEHICLE: 1, COLLISION_STATIC: 2}

    def update(self, t: float, ego: EgoState, actors: list[Actor],
               lanes: LaneLocator | None = None) -> list[Infraction]:
        """``lanes``: the car lanes, for the lateral-contact fault (None: unknown)."""
        cfg = self.cfg
        # CollisionTest.update(): forget far places and an old id (EPS: the comparisons are CARLA's, to the step)
        self._places = [p for p in self._places
                        if math.hypot(ego.cx - p[0], ego.cy - p[1]) <= cfg.collision_max_area_m + EPS]
        if self._last_id is not None and t - self._last_t > cfg.collision_id_time_s + EPS:
            self._last_id = None
        reach = math.hypot(ego.length, ego.width) / 2.0
        mine = None
        contacts = []
        for a in actors:
            r = reach + math.hypot(a.length, a.width) / 2.0  # circumscribed circles
            if abs(a.x - ego.cx) > r or abs(a.y - ego.cy) > r:
                continue
            if mine is None:
                mine = geometry.box_corners(ego.cx, ego.cy, ego.yaw, ego.length, ego.width)
            box = geometry.box_corners(a.x, a.y, a.yaw, a.length, a.width)
            if geometry.boxes_overlap(mine, box):
                kind = COLLISION_TYPE.get(a.cls, COLLISION_VEHICLE)
                contacts.append((self._ORDER.get(kind, 1), a.id, kind, a, box))
        out = []
        for _, _, kind, a, box in sorted(contacts, key=lambda c: c[:2]):
            # CollisionTest._count_collisions()
            if a.id == self._last_id:
                continue
            if any(math.hypot(ego.cx - p[0], ego.cy - p[1]) <= cfg.collision_min_area_m + EPS for p in self._places):
                continue
            self._last_t = t
            self._places.append((ego.cx, ego.cy))
            if a.cls != STATIC:
                self._last_id = a.id
            category = self.category(ego, a, mine, box)
            off = None if lanes is None else not lanes.in_one_lane(mine)  # the fault needs it for lateral contacts
            c = Collision(round(t, 3), a.id, a.cls, round(a.x, 3), round(a.y, 3), round(ego.speed, 3),
                          round(a.speed, 3), category, off, collision_at_fault(category, off))
            self.collisions.append(c)
            out.append(Infraction(kind, c.t, round(ego.cx, 3), round(ego.cy, 3), a.id, a.cls,
                                  {"ego_speed_mps": c.ego_speed_mps, "actor_speed_mps": c.actor_speed_mps,
                                   "category": category, EGO_OFF_ONE_LANE: off, "ego_at_fault": c.ego_at_fault,
                                   "actor_x": c.x, "actor_y": c.y, "actor_type": a.type_id}))
        return out

    def category(self, ego: EgoState, a: Actor, mine: np.ndarray, box: np.ndarray) -> str:
        """nuPlan's _get_collision_type: the ego stood; the actor stood (static obstacles always stand);
        the actor is behind the ego; the ego's front edge touches it; else a lateral contact."""
        cfg = self.cfg
        if ego.speed <= cfg.fault_stopped_mps:
            return STOPPED_EGO_COLLISION
        if a.cls == STATIC or a.speed <= cfg.fault_stopped_mps:
            return STOPPED_TRACK_COLLISION
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        back = cfg.rear_axle_share * ego.length
        rx, ry = a.x - (ego.cx - back * c), a.y - (ego.cy - back * s)
        norm = math.hypot(rx, ry)
        if norm > 1e-9 and math.acos(max(-1.0, min(1.0, (rx * c + ry * s) / norm))) > math.radians(cfg.fault_rear_deg):
            return ACTIVE_REAR_COLLISION
        if _segment_hits_box(mine[0], mine[3], box):
            return ACTIVE_FRONT_COLLISION
        return ACTIVE_LATERAL_COLLISION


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
    """scenario_runner 0.9.10's RunningRedLightTest on the route: the ego
    runs a red light when, in a step where the line's signal is red ('r',
    or SUMO's red-amber 'u'), the stop line lies on its tail segment, from
    0.8 half-lengths behind the centre to 1 m behind the rear bumper
    (CARLA intersects that segment with the stop line every tick: a car
    whose rear is still over the line when the light turns red has run
    it, one that stopped with its nose over the line has not). The light
    last run is not counted again (CARLA's _last_red_light_id). The signal
    state is the latest the caller reported (the ground truth of the last
    agent step, <= 0.1 s old); the line counts only when the ego is within
    light_lateral_m of the route (CARLA: the tail on the light's lane)."""

    RED = ("r", "u")

    def __init__(self, lines: list[StopLine], cfg: CriteriaConfig):
        self.lines = sorted(lines, key=lambda l: l.s)
        self.cfg = cfg
        self.signals: dict[tuple[str, int], str] = {}
        self.crossed: list[tuple[StopLine, str]] = []
        """every line the tail segment reached, with its state then (the first step it did)"""
        self._last_red: StopLine | None = None
        self._reached: set[int] = set()

    def tail(self, ego: EgoState, route_s: float) -> tuple[float, float]:
        """route s of the tail segment's ends (far, close)"""
        half = ego.length / 2.0
        return route_s - half - self.cfg.light_tail_far_m, route_s - self.cfg.light_tail_close * half

    def update(self, t: float, ego: EgoState, route_s: float, lateral_m: float,
               signals: Mapping | None = None) -> list[Infraction]:
        """``route_s``: route distance of the ego's box centre."""
        if signals:
            self.signals.update(signals)
        out = []
        far, close = self.tail(ego, route_s)
        if abs(lateral_m) > self.cfg.light_lateral_m:
            return out
        for i, line in enumerate(self.lines):
            if line.s > close:
                break
            if line.s < far or line is self._last_red:
                continue
            state = self.signals.get((line.control_id, line.link_index), "?")
            if i not in self._reached:
                self._reached.add(i)
                self.crossed.append((line, state))
            if state in self.RED:
                self._last_red = line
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
    """Share of the completed route driven outside the route lanes, as
    scenario_runner 0.9.10's OutsideRouteLanesTest: the distance counted
    is route progress (metres of route newly completed), and a metre
    counts as 'outside' when, at that step, the ego's centre is

    - outside the lanes: more than lane_width/2 + 1.3 m from the nearest
      car lane's centreline (_is_outside_driving_lanes), on a sidewalk
      (kind SIDEWALK) or not (OFF_ROAD);
    - or the wrong way (_is_at_wrong_lane), a state kept between steps
      and updated when the nearest car lane changes: inside a junction it
      is off; on leaving a junction it is on when the ego's heading is 120
      deg or more from its new lane's; on any other lane change it flips
      when the new lane runs 150 deg or more from the previous one (the
      other direction's lane) and is off otherwise (a lane of the same
      direction)."""

    lanes: LaneLocator
    walks: LaneIndex
    cfg: CriteriaConfig
    total_m: float = 0.0
    outside_m: float = 0.0
    state: str = ""
    """'' inside the route lanes, else OFF_ROAD / SIDEWALK / WRONG_WAY"""
    _wrong: bool = False
    _last_lane: int | None = None
    _pre: LanePoint | None = None
    _open: Infraction | None = None
    stretches: list[Infraction] = field(default_factory=list)

    @property
    def pct(self) -> float:
        return 100.0 * self.outside_m / self.total_m if self.total_m > 0 else 0.0

    def classify(self, ego: EgoState) -> str:
        cfg = self.cfg
        cur = self.lanes.locate(ego.cx, ego.cy)
        if cur is not None:
            if self._pre is None:
                self._pre = cur  # CARLA: the waypoint where the ego starts
            if cur.junction:
                self._wrong = False  # 'lanes and roads are too chaotic at junctions'
            elif cur.lane != self._last_lane:
                if self._pre.junction:
                    diff = abs(float(geometry.wrap_angle(cur.heading - ego.yaw)))
                    self._wrong = diff >= math.radians(cfg.wrong_way_exit_deg)
                else:
                    turn = abs(float(geometry.wrap_angle(self._pre.heading - cur.heading)))
                    self._wrong = (not self._wrong) if turn >= math.radians(cfg.wrong_way_flip_deg) else False
            self._last_lane, self._pre = cur.lane, cur
        # no car lane within LaneLocator.PAD_M: the ego is outside anyway, the wrong-way state holds
        if cur is None or cur.gap_m > cfg.lane_tolerance_m + 1e-3:  # 1 mm: a driver held at the limit is inside
            return SIDEWALK if self.walks.query(ego.cx, ego.cy).edge_gap_m <= 0.0 else OFF_ROAD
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
