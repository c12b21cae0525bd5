"""Per-route bookkeeping at every SUMO step: route completion, collisions
(our own oriented-box overlap, never SUMO's), and the terminating events of
the CARLA Leaderboard 1.0 (shared/reference/scoring.md). Pure: it reads the
ego box, the actors and the progress, and touches no simulator."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from ..world import geometry
from ..world.observation import Actor, EgoState

COMPLETED, BLOCKED, TIMEOUT, DEVIATION, ERROR = "completed", "blocked", "timeout", "deviation", "error"


@dataclass(frozen=True)
class MonitorConfig:
    blocked_speed_mps: float = 0.1
    blocked_time_s: float = 180.0
    """agent blocked: speed below blocked_speed_mps this long [s]"""
    timeout_s_per_m: float = 0.8
    timeout_extra_s: float = 5.0
    deviation_m: float = 30.0
    """route deviation: ego centre this far from the route [m]"""
    completion_tol_m: float = 10.0
    """the route counts complete within this of its end (RC > 99 %)"""
    collision_repeat_s: float = 5.0
    collision_repeat_m: float = 3.0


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


@dataclass
class RouteMonitor:
    route_length_m: float
    cfg: MonitorConfig = field(default_factory=MonitorConfig)
    max_s: float = 0.0
    collisions: list[Collision] = field(default_factory=list)
    still_since: float | None = None
    outcome: str | None = None
    reason: str = ""
    _last_contact: dict = field(default_factory=dict)

    @property
    def timeout_s(self) -> float:
        return self.cfg.timeout_s_per_m * self.route_length_m + self.cfg.timeout_extra_s

    @property
    def route_completion(self) -> float:
        """RC in percent; 100 when the end was reached (RC > 99 % rule)."""
        if self.outcome == COMPLETED:
            return 100.0
        return float(min(100.0, 100.0 * self.max_s / max(self.route_length_m, 1e-9)))

    def update(self, t: float, ego: EgoState, route_s: float, lateral_m: float, actors: list[Actor]) -> str | None:
        """One step; returns the outcome when the route ends."""
        if self.outcome:
            return self.outcome
        self.max_s = max(self.max_s, route_s)
        self._check_collisions(t, ego, actors)
        if self.route_length_m - self.max_s <= min(self.cfg.completion_tol_m, 0.01 * self.route_length_m + 1.0):
            return self._end(COMPLETED, "reached the end of the route")
        if abs(lateral_m) > self.cfg.deviation_m:
            return self._end(DEVIATION, f"{abs(lateral_m):.1f} m from the route")
        if ego.speed < self.cfg.blocked_speed_mps:
            self.still_since = t if self.still_since is None else self.still_since
            if t - self.still_since >= self.cfg.blocked_time_s:
                return self._end(BLOCKED, f"standing since t={self.still_since:.1f}s")
        else:
            self.still_since = None
        if t >= self.timeout_s:
            return self._end(TIMEOUT, f"route timeout {self.timeout_s:.1f}s")
        return None

    def fail(self, reason: str) -> str:
        return self._end(ERROR, reason)

    def _end(self, outcome: str, reason: str) -> str:
        self.outcome, self.reason = outcome, reason
        return outcome

    def _check_collisions(self, t: float, ego: EgoState, actors: list[Actor]) -> None:
        reach = math.hypot(ego.length, ego.width) / 2.0
        mine = None
        for a in actors:
            r = reach + math.hypot(a.length, a.width) / 2.0  # circumscribed circles
            if abs(a.x - ego.cx) > r or abs(a.y - ego.cy) > r:
                continue
            if mine is None:
                mine = geometry.box_corners(ego.cx, ego.cy, ego.yaw, ego.length, ego.width)
            theirs = geometry.box_corners(a.x, a.y, a.yaw, a.length, a.width)
            if not geometry.boxes_overlap(mine, theirs):
                continue
            last = self._last_contact.get(a.id)
            self._last_contact[a.id] = (t, ego.cx, ego.cy)
            if last is not None and (t - last[0] <= self.cfg.collision_repeat_s
                                     or math.hypot(ego.cx - last[1], ego.cy - last[2]) <= self.cfg.collision_repeat_m):
                continue  # the same contact, counted once
            rel = np.array([a.x - ego.cx, a.y - ego.cy])
            fwd = np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
            ahead = float(rel @ fwd) > ego.length / 4.0
            self.collisions.append(Collision(round(t, 3), a.id, a.cls, round(a.x, 3), round(a.y, 3), round(ego.speed, 3),
                                             round(a.speed, 3), bool(ahead and ego.speed > 0.3)))

    def as_dict(self) -> dict:
        return {
            "outcome": self.outcome, "reason": self.reason, "route_completion": round(self.route_completion, 4),
            "collisions": [asdict(c) for c in self.collisions],
        }
