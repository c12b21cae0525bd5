"""The scorer of one route, run at every SUMO step: route completion, the
infraction tests of scoring.criteria, the terminating events of the
CARLA Leaderboard 1.0 (shared/reference/scoring.md) plus deadlock, and the
nuPlan-style safety minima. Pure: it reads the ego box, the actors, the
progress and the signal states the caller hands it, and touches no
simulator."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from ..world.observation import Actor, EgoState
from .criteria import Collision, CollisionRule, DeadlockWatch, OutsideLanesRule, RedLightRule, StopLine, StopSignRule, locator_for
from .lanes import indices_for
from .metrics import SafetyMetrics
from .leaderboard import BLOCKED, COMPLETED, DEADLOCK, DEVIATED, FAILED, STOPPED, TIMEOUT, Infraction, counts_by_type, driving_score, infraction_score
from .settings import MonitorConfig

__all__ = ["MonitorConfig", "RouteMonitor", "Collision", "COMPLETED", "BLOCKED", "DEADLOCK", "TIMEOUT", "DEVIATED",
           "FAILED", "STOPPED"]




@dataclass
class RouteMonitor:
    """Feed it every step with update(); read the verdict with as_dict().

    ``route`` (a PlannedRoute: its lights and stops) and ``network`` (a
    RoadNetwork: the lanes) switch on the red-light, stop-sign,
    outside-lanes and drivable-area tests; without them only completion,
    collisions and the terminating rules run."""

    route_length_m: float
    cfg: MonitorConfig = field(default_factory=MonitorConfig)
    route: object = None
    network: object = None
    max_s: float = 0.0
    still_since: float | None = None
    outcome: str | None = None
    reason: str = ""
    end_t: float | None = None
    infractions: list[Infraction] = field(default_factory=list)
    blocked_by: list[dict] = field(default_factory=list)
    distance_driven_m: float = 0.0
    far_m: float = 0.0
    """distance driven more than deviation_far_m from the route [m]"""

    def __post_init__(self):
        c = self.cfg.criteria
        self._collisions = CollisionRule(c)
        lights = [StopLine(l.s, l.tls_id, l.link_index, tuple(map(float, l.xy)))
                  for l in getattr(self.route, "lights", [])]
        stops = [StopLine(x.s, x.junction_id, -1, tuple(map(float, x.xy))) for x in getattr(self.route, "stops", [])]
        self._red = RedLightRule(lights, c)
        self._stop = StopSignRule(stops, c)
        self._lanes = None
        self._car_lanes = None
        self._lane_ids = None
        if self.network is not None:
            cars, walks = indices_for(self.network)
            self._lane_ids = locator_for(self.network)
            self._lanes = OutsideLanesRule(self._lane_ids, walks, c)
            self._car_lanes = cars
        self._deadlock = DeadlockWatch(self.cfg.deadlock_corridor_m, self.cfg.blocked_speed_mps)
        self.safety = SafetyMetrics(self.cfg.bounds)
        self._front_prev: float | None = None
        self._t_prev: float | None = None
        self._n = 0

    # ------------------------------------------------------------ views
    @property
    def collisions(self) -> list[Collision]:
        return self._collisions.collisions

    @property
    def timeout_s(self) -> float:
        return self.cfg.timeout_s_per_m * self.route_length_m + self.cfg.timeout_extra_s

    @property
    def route_completion(self) -> float:
        """RC in percent; 100 once the route counts complete."""
        if self.outcome == COMPLETED:
            return 100.0
        return float(min(100.0, 100.0 * self.max_s / max(self.route_length_m, 1e-9)))

    @property
    def outside_lanes_pct(self) -> float:
        return self._lanes.pct if self._lanes is not None else 0.0

    @property
    def outside_lanes_m(self) -> float:
        """route metres gained while outside the route lanes (what ``outside_lanes_pct`` is the share of) [m]"""
        return self._lanes.outside_m if self._lanes is not None else 0.0

    @property
    def infraction_score(self) -> float:
        return infraction_score(self.infractions, self.outside_lanes_pct)

    @property
    def driving_score(self) -> float:
        return driving_score(self.route_completion, self.infraction_score)

    # ------------------------------------------------------------- step
    def update(self, t: float, ego: EgoState, route_s: float, lateral_m: float, actors: list[Actor],
               signals: Mapping[tuple[str, int], str] | None = None) -> str | None:
        """One step. ``signals``: (tls id, link index) -> SUMO signal char of
        the lights ahead, when known this step (the agent step's ground truth).
        Returns the outcome when the route ends."""
        if self.outcome:
            return self.outcome
        cfg = self.cfg
        dt = 0.0 if self._t_prev is None else max(0.0, t - self._t_prev)
        self._t_prev = t
        progress = max(0.0, route_s - self.max_s)
        self.max_s = max(self.max_s, route_s)
        self.distance_driven_m += ego.speed * dt
        found = self._collisions.update(t, ego, actors, self._lane_ids)
        front_s = route_s + ego.length / 2.0
        front_prev = front_s if self._front_prev is None else self._front_prev
        self._front_prev = front_s
        found += self._red.update(t, ego, route_s, lateral_m, signals)
        found += self._stop.update(t, ego, front_prev, front_s, lateral_m)
        if self._lanes is not None:
            found += self._lanes.update(t, ego, progress)
        self.infractions.extend(found)
        if self._n % max(1, cfg.metrics_every) == 0:
            self.safety.update(t, ego, actors, self._car_lanes)
        self._n += 1
        # terminating rules
        if (self.route_completion > cfg.completion_min_pct
                and self.route_length_m - self.max_s <= cfg.completion_tol_m):
            return self._end(t, COMPLETED, "reached the end of the route")
        if abs(lateral_m) > cfg.deviation_m:
            return self._end(t, DEVIATED, f"{abs(lateral_m):.1f} m from the route")
        if abs(lateral_m) > cfg.deviation_far_m:
            self.far_m += ego.speed * dt
            if self.far_m > cfg.deviation_far_share * self.route_length_m:
                return self._end(t, DEVIATED, f"{self.far_m:.0f} m driven more than {cfg.deviation_far_m:.0f} m "
                                              f"from the route")
        if ego.speed < cfg.blocked_speed_mps:
            self.still_since = t if self.still_since is None else self.still_since
            self._deadlock.update(t, ego, actors, self._path_ahead(front_s))
            if t - self.still_since >= cfg.blocked_time_s:
                self.blocked_by = self._deadlock.blockers(t, cfg.deadlock_min_share * cfg.blocked_time_s)
                if self.blocked_by:
                    who = ", ".join(f"{b['actor_id']} ({b['relation']})" for b in self.blocked_by)
                    return self._end(t, DEADLOCK, f"standing since t={self.still_since:.1f}s, blocked by {who}")
                return self._end(t, BLOCKED, f"standing since t={self.still_since:.1f}s")
        else:
            self.still_since = None
            self._deadlock.update(t, ego, actors)
        if t >= self.timeout_s:
            return self._end(t, TIMEOUT, f"route timeout {self.timeout_s:.1f}s")
        return None

    def _path_ahead(self, front_s: float):
        """route points over [front_s, front_s + deadlock corridor] (None without a route)"""
        pts, s = getattr(self.route, "points", None), getattr(self.route, "s", None)
        if pts is None or s is None or len(pts) < 2:
            return None
        lo = int(np.searchsorted(s, front_s))
        hi = int(np.searchsorted(s, front_s + self.cfg.deadlock_corridor_m, side="right"))
        return pts[max(0, lo - 1):min(len(pts), hi + 1)]

    def fail(self, reason: str, t: float | None = None) -> str:
        return self._end(t, FAILED, reason)

    def stop(self, reason: str, t: float | None = None) -> str:
        """The caller cut the route short (max_sim_s): not the agent's doing."""
        return self._end(t, STOPPED, reason)

    def _end(self, t: float | None, outcome: str, reason: str) -> str:
        self.outcome, self.reason = outcome, reason
        self.end_t = t if t is not None else self._t_prev
        return outcome

    # ----------------------------------------------------------- record
    def as_dict(self) -> dict:
        infs = [i.as_dict() for i in self.infractions]
        return {
            "status": self.outcome, "reason": self.reason,
            "route_completion": round(self.route_completion, 4),
            "infraction_score": round(self.infraction_score, 6),
            "driving_score": round(self.driving_score, 4),
            "infractions": infs, "infraction_counts": counts_by_type(infs),
            "outside_lanes_pct": round(self.outside_lanes_pct, 4),
            "blocked_by": list(self.blocked_by),
            "standing_since_t": self.still_since,
            "end_t": self.end_t,
            "progress_m": round(self.max_s, 3),
            "distance_driven_m": round(self.distance_driven_m, 3),
            "safety": self.safety.as_dict(),
        }
