"""Ground truth the world hands to agents, sensors and the scorer each agent
step. Map frame = SUMO x/y [m]; yaw [rad] counter-clockwise from +x; every
pose here is a box CENTRE (SUMO's front-bumper positions are converted in
``world.coupling`` only)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from .network import RoadNetwork
    from .route import PlannedRoute

#: actor classes, as the scorer and the BEV map distinguish them
VEHICLE, BICYCLE, PEDESTRIAN, STATIC = "vehicle", "bicycle", "pedestrian", "static"
ACTOR_CLASSES = (VEHICLE, BICYCLE, PEDESTRIAN, STATIC)


@dataclass(frozen=True)
class EgoState:
    """True state of the ego (from the plant), at the centre of mass."""

    x: float
    y: float
    yaw: float
    vx: float
    """longitudinal body-frame speed [m/s]"""
    vy: float
    """lateral body-frame speed [m/s]"""
    omega: float
    """yaw rate [rad/s]"""
    accel: float
    """applied (lagged) acceleration [m/s^2]"""
    steer: float
    """applied (lagged) front-wheel angle [rad]"""
    length: float
    width: float
    height: float
    cx: float
    """box centre x [m]"""
    cy: float
    """box centre y [m]"""

    @property
    def speed(self) -> float:
        return float(np.hypot(self.vx, self.vy))


@dataclass(frozen=True)
class Actor:
    """Another road user (or a static obstacle), as a 3D box."""

    id: str
    cls: str
    """one of ACTOR_CLASSES"""
    x: float
    """box centre [m]"""
    y: float
    yaw: float
    length: float
    width: float
    height: float
    speed: float
    """[m/s] along yaw"""
    type_id: str = ""
    lane_id: str = ""


@dataclass(frozen=True)
class LightAhead:
    """A traffic light controlling the ego's route ahead."""

    tls_id: str
    link_index: int
    state: str
    """SUMO signal char: r/y/g/G/u/o/s ... (lower 'r','y' = stop)"""
    distance_m: float
    """along the route, from the ego's front bumper to the stop line"""
    stop_x: float
    stop_y: float

    @property
    def is_red(self) -> bool:
        return self.state in ("r", "u")

    @property
    def is_yellow(self) -> bool:
        return self.state == "y"


@dataclass(frozen=True)
class StopAhead:
    """A stop sign (priority_stop 's' or all-way stop 'w' link) on the route."""

    junction_id: str
    allway: bool
    distance_m: float
    """along the route, from the ego's front bumper to the stop line"""
    stop_x: float
    stop_y: float


@dataclass(frozen=True)
class JunctionAhead:
    """The next junction the route crosses, with the ego's right of way."""

    junction_id: str
    link_state: str
    """SUMO link state of the ego's connection: M major, m minor, = equal,
    s stop, w all-way stop; at a signal the current colour G/g/y/r"""
    entry_m: float
    """route distance from the ego's front bumper to the junction entry"""
    exit_m: float
    """route distance from the ego's front bumper to the junction exit"""
    tls: bool = False
    """signal-controlled"""
    via_lane: str = ""
    """the route's first lane inside the junction (``RoadNetwork.link_of`` gives its link)"""


@dataclass
class Observation:
    """Everything privileged about the scene at one agent step."""

    t: float
    """simulation time [s]"""
    ego: EgoState
    route_s: float
    """ego progress along the route [m] (projection of the box centre)"""
    route_length_m: float
    route_ahead: np.ndarray
    """(N, 2) route points ahead of the ego in the map frame, 1 m apart"""
    lateral_offset_m: float
    """signed distance of the ego centre from the route centreline (left +)"""
    heading_error_rad: float
    """ego yaw minus route direction, wrapped to [-pi, pi]"""
    speed_limit_mps: float
    actors: list[Actor] = field(default_factory=list)
    lights: list[LightAhead] = field(default_factory=list)
    stops: list[StopAhead] = field(default_factory=list)
    junctions: list[JunctionAhead] = field(default_factory=list)
    in_junction: bool = False
    lane_id: str = ""
    """SUMO lane the ego is mapped onto ('' when off the network)"""
    lane_width_m: float = 0.0
    network: "RoadNetwork | None" = None
    """static geometry: lanes, junctions (shared, read-only)"""
    route: "PlannedRoute | None" = None
    """the full planned route (shared, read-only)"""

    @property
    def goal_xy(self) -> np.ndarray:
        return self.route_ahead[-1] if len(self.route_ahead) else np.array([self.ego.x, self.ego.y])
