"""The CARLA Leaderboard 1.0 score (shared/reference/scoring.md), as pure
functions: infraction score of one route, driving score, and the global
aggregation over (route, repetition) pairs.

    DS_route = RC_route * IS_route,   IS_route = prod(penalty_i) * (1 - pct_out / 100)
    DS_global = mean_k DS_route_k     (never mean(RC) * mean(IS))
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Iterable, Mapping

#: the revision of the scorer's rules (criteria, penalties, metrics): bumped with every change that changes a
#: score or a metric of the same trace, so that a resumed batch scores its records again.
#: 2: Leaderboard 1.0's collision bookkeeping, bicycles as vehicles, fault categories, nuPlan metrics (issue 26)
SCORER_REVISION = 2

# ----------------------------------------------------------------- names
COLLISION_PEDESTRIAN = "collision_pedestrian"
COLLISION_VEHICLE = "collision_vehicle"
COLLISION_STATIC = "collision_static"
RED_LIGHT = "red_light"
STOP_SIGN = "stop_sign"
OUTSIDE_ROUTE_LANES = "outside_route_lanes"
"""one entry per stretch driven outside the route lanes; its penalty is the
share of the completed distance, applied once for the route"""

#: multiplicative penalty of each discrete infraction (Leaderboard 1.0)
PENALTY: dict[str, float] = {
    COLLISION_PEDESTRIAN: 0.50,
    COLLISION_VEHICLE: 0.60,
    COLLISION_STATIC: 0.65,
    RED_LIGHT: 0.70,
    STOP_SIGN: 0.80,
}
INFRACTION_TYPES: tuple[str, ...] = (*PENALTY, OUTSIDE_ROUTE_LANES)

#: actor class (world.observation.ACTOR_CLASSES) -> collision infraction. Bicycles are ``vehicle.*``
#: actors in CARLA 0.9.10 (CollisionTest: 'vehicle' in type_id -> COLLISION_VEHICLE), so a cyclist costs 0.60;
#: only ``walker.*`` actors cost 0.50. Buildings and parked cars are class "static" (map geometry in CARLA: 0.65).
COLLISION_TYPE: dict[str, str] = {
    "pedestrian": COLLISION_PEDESTRIAN,
    "bicycle": COLLISION_VEHICLE,
    "vehicle": COLLISION_VEHICLE,
    "static": COLLISION_STATIC,
}

# ------------------------------------------------------ fault categories
#: nuPlan's collision types (nuplan-devkit, metrics/utils/collision_utils.py CollisionType), one per registered
#: contact in ``detail["category"]``; the fault follows no_ego_at_fault_collisions.classify_at_fault_collisions.
#: They are for reading the records only: CARLA's penalty applies to every contact whatever its category.
STOPPED_EGO_COLLISION = "stopped_ego_collision"
"""the ego stood (<= 0.05 m/s): not the ego's fault"""
STOPPED_TRACK_COLLISION = "stopped_track_collision"
"""the ego moved into a standing actor or a static obstacle: the ego's fault"""
ACTIVE_FRONT_COLLISION = "active_front_collision"
"""both moved, the ego's front edge touches the actor: the ego's fault"""
ACTIVE_REAR_COLLISION = "active_rear_collision"
"""both moved, the actor is behind the ego (> 150 deg off its heading, seen from the rear axle): not its fault"""
ACTIVE_LATERAL_COLLISION = "active_lateral_collision"
"""both moved, a side contact: the ego's fault when it was in several lanes or off the lanes (a lane change)"""
COLLISION_CATEGORIES: tuple[str, ...] = (STOPPED_EGO_COLLISION, STOPPED_TRACK_COLLISION, ACTIVE_FRONT_COLLISION,
                                         ACTIVE_REAR_COLLISION, ACTIVE_LATERAL_COLLISION)
EGO_OFF_ONE_LANE = "ego_in_multiple_lanes_or_off_lanes"
"""detail key: at contact, the ego's four corners were not all in one lane (or a lane and its successor), as
nuPlan's ego_lane_change timestamps_in_common_or_connected_route_objs; None where no lane geometry was known"""


def collision_at_fault(category: str | None, ego_off_one_lane: bool | None = None) -> bool | None:
    """nuPlan's at-fault rule for one contact: True (front, or into a standing actor), False (the ego stood,
    or hit from behind), for a lateral contact whether the ego was in several lanes or off them; None where
    that is not known (no category: a record scored before revision 2; lateral without lane geometry)."""
    if category in (STOPPED_TRACK_COLLISION, ACTIVE_FRONT_COLLISION):
        return True
    if category in (STOPPED_EGO_COLLISION, ACTIVE_REAR_COLLISION):
        return False
    if category == ACTIVE_LATERAL_COLLISION and ego_off_one_lane is not None:
        return bool(ego_off_one_lane)
    return None


def infraction_at_fault(inf: Mapping) -> bool | None:
    """collision_at_fault of a recorded infraction (a dict), from its category; None for non-collisions and
    for collisions recorded without a category."""
    if not str(inf.get("type", "")).startswith("collision"):
        return None
    d = inf.get("detail") or {}
    return collision_at_fault(d.get("category"), d.get(EGO_OFF_ONE_LANE))

# ---------------------------------------------------------------- status
COMPLETED, BLOCKED, DEADLOCK, TIMEOUT, DEVIATED, FAILED, STOPPED = (
    "completed", "blocked", "deadlock", "timeout", "deviated", "failed", "stopped")
STATUSES: tuple[str, ...] = (COMPLETED, BLOCKED, DEADLOCK, TIMEOUT, DEVIATED, FAILED, STOPPED)
"""how a route ended: completed; the three terminating rules of the
leaderboard (blocked, timeout, deviated) plus deadlock (blocked while another
actor stood blocking the ego); failed = crash, hang or SUMO error; stopped =
cut short by the caller's max_sim_s (benchmarks, debugging)"""


@dataclass
class Infraction:
    """One infraction event, with what an auditor needs to find it again."""

    type: str
    """one of INFRACTION_TYPES"""
    t: float
    """simulation time [s] (start of the stretch for outside_route_lanes)"""
    x: float
    """ego box centre [m], map frame"""
    y: float
    actor_id: str = ""
    """the other actor (collisions); the signal / junction id (lights, stops)"""
    actor_class: str = ""
    detail: dict = field(default_factory=dict)
    """type-specific facts (speeds, light state, distance driven ...)"""

    @property
    def penalty(self) -> float | None:
        return PENALTY.get(self.type)

    def as_dict(self) -> dict:
        d = asdict(self)
        d["penalty"] = self.penalty
        return d


def infraction_score(infractions: Iterable[Infraction | Mapping], outside_lanes_pct: float = 0.0) -> float:
    """IS in [0, 1]: the product of the discrete penalties, times
    (1 - pct/100) for the share of the completed route driven outside the
    route lanes (scoring.md, 'Per-route score')."""
    score = 1.0
    for inf in infractions:
        kind = inf["type"] if isinstance(inf, Mapping) else inf.type
        score *= PENALTY.get(kind, 1.0)
    score *= 1.0 - min(max(outside_lanes_pct, 0.0), 100.0) / 100.0
    return score


def driving_score(route_completion: float, infraction_score_: float) -> float:
    """DS = max(RC * IS, 0), RC in percent."""
    return max(route_completion * infraction_score_, 0.0)


def global_scores(records: Iterable[Mapping]) -> dict:
    """Plain means of RC, IS and DS over all (route, repetition) records
    (a failed route counts with its zeros, as on the leaderboard)."""
    rows = list(records)
    if not rows:
        return {"n": 0, "route_completion": 0.0, "infraction_score": 0.0, "driving_score": 0.0}
    n = len(rows)
    return {
        "n": n,
        "route_completion": sum(float(r.get("route_completion") or 0.0) for r in rows) / n,
        "infraction_score": sum(float(r.get("infraction_score") if r.get("infraction_score") is not None else 0.0)
                                for r in rows) / n,
        "driving_score": sum(float(r.get("driving_score") or 0.0) for r in rows) / n,
    }


def counts_by_type(infractions: Iterable[Mapping]) -> dict[str, int]:
    """Number of infraction events of each type (every type present, 0 if none)."""
    out = {k: 0 for k in INFRACTION_TYPES}
    for inf in infractions:
        out[inf["type"]] = out.get(inf["type"], 0) + 1
    return out
