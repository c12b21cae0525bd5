"""The planner's output: the seam between the network (or the oracle adapter)
and every safety controller.

It holds exactly what the paper's network decodes (section III-A, following
InterFuser):

- ``waypoints_m``: (10, 2) future ego positions in the EGO frame, one every
  ``WAYPOINT_DT_S`` = 0.5 s (waypoint k is where the ego should be at
  t + 0.5 (k + 1) s), so the spacing of consecutive waypoints encodes the
  planned speed (TransFuser/InterFuser convention);
- ``bev``: a 20 x 20 x 7 BEV obstacle map, 1 m cells covering x in [-2, 18) m
  (2 m behind, 18 m ahead) and y in [-10, 10) m, channels ``BevChannel``;
- ``p_red_light``, ``p_stop_sign``, ``p_junction`` (P(on road) = 1 - P(junction));
- optionally ``path_m``: (10, 2) points of the path ahead, ego frame, ``PATH_SPACING_M``
  = 2 m apart along it, whatever the speed (a network with a path head,
  TransFuser++'s idea); a controller that has it follows its shape and takes
  only the speed from the waypoints;
- optionally ``target_speed_mps``: the speed to drive at now (a network with a target-speed head); its
  waypoints are then the path sampled at that speed (``speed_waypoints``).

Frames (one place for the transforms, ``map_to_ego`` / ``ego_to_map``):
the ego frame has its origin at the ego's measured position (the centre of
mass, where GPS is taken and where the plant state of eq. (1) lives), x
forward, y left; the map frame is SUMO x/y. Yaw is counter-clockwise from +x.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import IntEnum
from typing import Iterable, Sequence

import numpy as np

# --------------------------------------------------------------------- layout
WAYPOINT_COUNT = 10
"""number of predicted waypoints"""
WAYPOINT_DT_S = 0.5
"""time between consecutive waypoints [s] (waypoint k at 0.5 (k + 1) s)"""
PATH_COUNT = 10
"""number of path points of a path head"""
PATH_SPACING_M = 2.0
"""arc length between consecutive path points [m] (point k at 2 (k + 1) m along the path)"""
TARGET_SPEED_BINS_MPS = (0.0, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0)
"""the classes of a target-speed head [m/s] (TransFuser++'s target speed, classified; a label between two bins is
split between them, and the decoded speed is the expectation over the classes)"""

BEV_CELLS_X = 20
"""rows: cells along the ego's x (forward) axis"""
BEV_CELLS_Y = 20
"""columns: cells along the ego's y (left) axis"""
BEV_CELL_M = 1.0
"""cell size [m]"""
BEV_X_MIN_M = -2.0
"""rear edge of the map (row 0 covers x in [-2, -1)) [m]"""
BEV_Y_MIN_M = -10.0
"""right edge of the map (column 0 covers y in [-10, -9)) [m]"""
BEV_X_MAX_M = BEV_X_MIN_M + BEV_CELLS_X * BEV_CELL_M
BEV_Y_MAX_M = BEV_Y_MIN_M + BEV_CELLS_Y * BEV_CELL_M

DEFAULT_PROB_THRESHOLD = 0.5
"""cells with P(object) above this decode into obstacles"""


class BevChannel(IntEnum):
    """Channels of the BEV obstacle map (InterFuser's 7)."""

    PROB = 0
    """P(an object's centre lies in this cell)"""
    OFFSET_X = 1
    """object centre minus cell centre, ego x [m]"""
    OFFSET_Y = 2
    """object centre minus cell centre, ego y [m]"""
    YAW = 3
    """object heading relative to the ego [rad]"""
    LENGTH = 4
    """object length [m]"""
    WIDTH = 5
    """object width [m]"""
    SPEED = 6
    """object speed along its heading [m/s]"""


BEV_CHANNELS = len(BevChannel)

# The map carries no class channel; classes are read back from the box size,
# which is what the paper's controller has (its network outputs this map).
PEDESTRIAN_MAX_LENGTH_M = 1.2
BICYCLE_MAX_WIDTH_M = 1.1
BICYCLE_MAX_LENGTH_M = 2.5


def class_from_size(length_m: float, width_m: float) -> str:
    """'pedestrian', 'bicycle' or 'vehicle' from a box size [m]."""
    if length_m <= PEDESTRIAN_MAX_LENGTH_M and width_m <= PEDESTRIAN_MAX_LENGTH_M:
        return "pedestrian"
    if length_m <= BICYCLE_MAX_LENGTH_M and width_m <= BICYCLE_MAX_WIDTH_M:
        return "bicycle"
    return "vehicle"


# --------------------------------------------------------------------- frames
@dataclass(frozen=True)
class Pose2D:
    """A planar pose in the map frame: position [m], yaw [rad]."""

    x: float
    y: float
    yaw: float


def wrap_angle(a: np.ndarray | float) -> np.ndarray | float:
    """Wrap to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi


def map_to_ego(points_xy: np.ndarray, pose: Pose2D) -> np.ndarray:
    """(N, 2) map-frame points -> ego frame of ``pose``."""
    p = np.asarray(points_xy, dtype=np.float64).reshape(-1, 2) - (pose.x, pose.y)
    c, s = np.cos(pose.yaw), np.sin(pose.yaw)
    return np.stack([c * p[:, 0] + s * p[:, 1], -s * p[:, 0] + c * p[:, 1]], axis=1)


def ego_to_map(points_xy: np.ndarray, pose: Pose2D) -> np.ndarray:
    """(N, 2) ego-frame points of ``pose`` -> map frame."""
    p = np.asarray(points_xy, dtype=np.float64).reshape(-1, 2)
    c, s = np.cos(pose.yaw), np.sin(pose.yaw)
    return np.stack([pose.x + c * p[:, 0] - s * p[:, 1], pose.y + s * p[:, 0] + c * p[:, 1]], axis=1)


# ------------------------------------------------------------------ obstacles
@dataclass(frozen=True)
class Obstacle:
    """One object box: centre [m], yaw [rad], size [m], speed [m/s] along yaw.

    Frame-agnostic: ``BevObstacles`` decode into the ego frame and
    ``Obstacle.to_map`` moves one into the map frame."""

    x: float
    y: float
    yaw: float
    length: float
    width: float
    speed: float = 0.0
    prob: float = 1.0
    cls: str = "vehicle"
    """'vehicle', 'bicycle' or 'pedestrian' (decoded from the size)"""

    def to_map(self, pose: Pose2D) -> "Obstacle":
        xy = ego_to_map(np.array([[self.x, self.y]]), pose)[0]
        return Obstacle(float(xy[0]), float(xy[1]), float(wrap_angle(self.yaw + pose.yaw)),
                        self.length, self.width, self.speed, self.prob, self.cls)

    def to_ego(self, pose: Pose2D) -> "Obstacle":
        xy = map_to_ego(np.array([[self.x, self.y]]), pose)[0]
        return Obstacle(float(xy[0]), float(xy[1]), float(wrap_angle(self.yaw - pose.yaw)),
                        self.length, self.width, self.speed, self.prob, self.cls)

    def predicted(self, t_s: float) -> "Obstacle":
        """Constant-speed extrapolation along the heading to time t [s]."""
        return Obstacle(self.x + self.speed * t_s * np.cos(self.yaw), self.y + self.speed * t_s * np.sin(self.yaw),
                        self.yaw, self.length, self.width, self.speed, self.prob, self.cls)


def _cell_of(x: float, y: float) -> tuple[int, int] | None:
    i = int(np.floor((x - BEV_X_MIN_M) / BEV_CELL_M))
    j = int(np.floor((y - BEV_Y_MIN_M) / BEV_CELL_M))
    if 0 <= i < BEV_CELLS_X and 0 <= j < BEV_CELLS_Y:
        return i, j
    return None


def cell_centre(i: int, j: int) -> tuple[float, float]:
    """Ego-frame centre [m] of row i, column j."""
    return BEV_X_MIN_M + (i + 0.5) * BEV_CELL_M, BEV_Y_MIN_M + (j + 0.5) * BEV_CELL_M


def encode_obstacles(obstacles_ego: Iterable[Obstacle]) -> np.ndarray:
    """Ego-frame obstacles -> (20, 20, 7) BEV map (InterFuser labels).

    Each object writes the cell holding its centre; when two objects share a
    cell the one nearer the ego is kept (it matters more to every controller).
    Objects whose centre is outside the map are not represented."""
    bev = np.zeros((BEV_CELLS_X, BEV_CELLS_Y, BEV_CHANNELS), dtype=np.float32)
    best_d2 = np.full((BEV_CELLS_X, BEV_CELLS_Y), np.inf)
    for ob in obstacles_ego:
        cell = _cell_of(ob.x, ob.y)
        if cell is None:
            continue
        i, j = cell
        d2 = ob.x**2 + ob.y**2
        if d2 >= best_d2[i, j]:
            continue
        best_d2[i, j] = d2
        cx, cy = cell_centre(i, j)
        bev[i, j, BevChannel.PROB] = ob.prob
        bev[i, j, BevChannel.OFFSET_X] = ob.x - cx
        bev[i, j, BevChannel.OFFSET_Y] = ob.y - cy
        bev[i, j, BevChannel.YAW] = float(wrap_angle(ob.yaw))
        bev[i, j, BevChannel.LENGTH] = ob.length
        bev[i, j, BevChannel.WIDTH] = ob.width
        bev[i, j, BevChannel.SPEED] = ob.speed
    return bev


def decode_obstacles(bev: np.ndarray, threshold: float = DEFAULT_PROB_THRESHOLD,
                     peaks_only: bool = False) -> list[Obstacle]:
    """(20, 20, 7) BEV map -> ego-frame obstacles with P > threshold.

    ``peaks_only`` keeps only cells that are a 3x3 local maximum of P, which a
    network's blurred probability map needs (InterFuser's find_peak_box); an
    oracle map has one cell per object and needs none."""
    bev = np.asarray(bev)
    if bev.shape != (BEV_CELLS_X, BEV_CELLS_Y, BEV_CHANNELS):
        raise ValueError(f"BEV map must be {(BEV_CELLS_X, BEV_CELLS_Y, BEV_CHANNELS)}, got {bev.shape}")
    prob = bev[:, :, BevChannel.PROB]
    mask = prob > threshold
    if peaks_only:
        padded = np.pad(prob, 1, constant_values=-np.inf)
        neigh = np.max(np.stack([padded[1 + di:1 + di + BEV_CELLS_X, 1 + dj:1 + dj + BEV_CELLS_Y]
                                 for di in (-1, 0, 1) for dj in (-1, 0, 1)]), axis=0)
        mask &= prob >= neigh
    out = []
    for i, j in zip(*np.nonzero(mask)):
        cx, cy = cell_centre(int(i), int(j))
        c = bev[i, j]
        length, width = float(c[BevChannel.LENGTH]), float(c[BevChannel.WIDTH])
        out.append(Obstacle(cx + float(c[BevChannel.OFFSET_X]), cy + float(c[BevChannel.OFFSET_Y]),
                            float(c[BevChannel.YAW]), length, width, float(c[BevChannel.SPEED]),
                            float(c[BevChannel.PROB]), class_from_size(length, width)))
    out.sort(key=lambda o: o.x**2 + o.y**2)
    return out


# ------------------------------------------------------------------ waypoints
def waypoints_along_path(path_ego_m: np.ndarray, speeds_mps: Sequence[float] | float,
                         count: int = WAYPOINT_COUNT, dt_s: float = WAYPOINT_DT_S) -> np.ndarray:
    """Sample a path (ego frame, starting at or near the ego) into time-spaced
    waypoints: waypoint k lies at the arc length the ego covers by
    t = dt (k + 1) driving ``speeds_mps[k]`` over interval k (a scalar is a
    constant speed). Past the end of the path the last point repeats."""
    path = np.asarray(path_ego_m, dtype=np.float64).reshape(-1, 2)
    if len(path) == 0 or not np.isfinite(path).all():
        return np.zeros((count, 2))
    path = np.vstack([np.zeros((1, 2)), path]) if np.hypot(*path[0]) > 1e-6 else path
    seg = np.hypot(*np.diff(path, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    v = np.broadcast_to(np.asarray(speeds_mps, dtype=np.float64), (count,))
    s_wp = np.cumsum(np.maximum(v, 0.0) * dt_s)
    return np.stack([np.interp(s_wp, s, path[:, 0]), np.interp(s_wp, s, path[:, 1])], axis=1)


def path_points(path_ego_m: np.ndarray, count: int = PATH_COUNT,
                spacing_m: float = PATH_SPACING_M) -> tuple[np.ndarray, np.ndarray]:
    """A driven path (ego frame, starting at or near the ego; repeated points,
    where the ego stood, are fine) resampled at arc lengths spacing (k + 1):
    (points (count, 2), valid (count,) bool). Points past the path's end
    repeat its last point and are not valid (a label that is not known)."""
    path = np.asarray(path_ego_m, dtype=np.float64).reshape(-1, 2)
    path = path[np.isfinite(path).all(axis=1)]
    if len(path) == 0:
        return np.zeros((count, 2)), np.zeros(count, dtype=bool)
    path = np.vstack([np.zeros((1, 2)), path]) if np.hypot(*path[0]) > 1e-6 else path
    seg = np.hypot(*np.diff(path, axis=0).T)
    keep = np.concatenate([[True], seg > 1e-6])  # np.interp needs strictly increasing arc lengths
    path = path[keep]
    s = np.concatenate([[0.0], np.cumsum(seg[seg > 1e-6])])
    s_k = spacing_m * np.arange(1, count + 1)
    pts = np.stack([np.interp(s_k, s, path[:, 0]), np.interp(s_k, s, path[:, 1])], axis=1)
    return pts, s_k <= s[-1] + 1e-9


def softmax(logits: np.ndarray) -> np.ndarray:
    """Softmax over the last axis, float64."""
    z = np.asarray(logits, dtype=np.float64)
    e = np.exp(z - z.max(axis=-1, keepdims=True))
    return e / e.sum(axis=-1, keepdims=True)


STOP_CLASS_PROB = 0.5
"""a target-speed head whose class 0 m/s has more than this probability decodes to a stop"""


def target_speed(logits: np.ndarray) -> tuple[float, float]:
    """A target-speed head's logits over ``TARGET_SPEED_BINS_MPS`` -> (speed [m/s], the top class's probability):
    the expected speed, or 0 where the 0 m/s class has more than ``STOP_CLASS_PROB`` (the expectation alone drags
    an uncertain stop up to a creep: on round 1's validation routes it found 46 % of the expert's stops, against
    73 % with the rule, at a lower mean error, 1.08 against 1.14 m/s)."""
    p = softmax(np.asarray(logits).reshape(-1))
    v = 0.0 if p[0] > STOP_CLASS_PROB else float(p @ np.asarray(TARGET_SPEED_BINS_MPS))
    return v, float(p.max())


def speed_waypoints(path_ego_m: np.ndarray, speed_mps: float) -> np.ndarray:
    """A path (ego frame, from the ego on) sampled at a constant speed into the waypoints' format: what a
    target-speed head's plan is for every controller that reads waypoints. Past the path's end it goes on
    straight along its last segment (a path head's 20 m are 2 s at 10 m/s; the waypoints reach 5 s)."""
    path = np.asarray(path_ego_m, dtype=np.float64).reshape(-1, 2)
    if len(path) >= 2:
        d = path[-1] - path[-2]
        d = d / max(float(np.hypot(*d)), 1e-9)
        reach = max(speed_mps, 0.0) * WAYPOINT_COUNT * WAYPOINT_DT_S
        path = np.vstack([path, path[-1] + d * (reach + 1.0)])
    return waypoints_along_path(path, max(float(speed_mps), 0.0))


def decode_plan(waypoints: np.ndarray | None, path: np.ndarray | None, speed_logits: np.ndarray | None,
                **fields) -> "PlannerOutput":
    """One sample's decoded heads -> ``PlannerOutput``: with a target-speed head the waypoints are the path
    (the path head's, else the waypoint head's own points; None where the path makes them) sampled at the
    target speed."""
    if speed_logits is None:
        return PlannerOutput(waypoints_m=waypoints, path_m=path, **fields)
    v, conf = target_speed(speed_logits)
    shape = path if path is not None else waypoints
    return PlannerOutput(waypoints_m=speed_waypoints(shape, v), path_m=path, target_speed_mps=v,
                         target_speed_confidence=conf, **fields)


CARRY_MIN_PROB = 0.1
"""``carry_plan`` moves the BEV map's cells with P(object) above this (every controller's threshold is 0.5 by
default; the cells below become empty)"""


def carry_plan(plan: "PlannerOutput", planned_at: Pose2D, now: Pose2D, dt_s: float) -> "PlannerOutput":
    """A plan made ``dt_s`` ago at pose ``planned_at``, as it reads from pose ``now`` (an agent that plans less
    often than it controls): the waypoints are where the old plan puts the ego at 0.5 (k + 1) s from now (its
    trajectory shifted by ``dt_s``, straight on past its end), the path its points ahead of the ego, the BEV map's
    objects where they are predicted now (their speed along their heading), all in the ego frame of ``now``; a
    target-speed plan keeps its speed and samples its new path at it. The probabilities stay."""
    def move(pts: np.ndarray) -> np.ndarray:
        return map_to_ego(ego_to_map(pts, planned_at), now)

    t = np.concatenate([[0.0], plan.waypoint_dt_s * np.arange(1, len(plan.waypoints_m) + 1)])
    traj = np.vstack([np.zeros((1, 2)), plan.waypoints_m])
    tau = t[1:] + float(dt_s)
    wp = np.stack([np.interp(tau, t, traj[:, 0]), np.interp(tau, t, traj[:, 1])], 1)
    over = tau > t[-1]
    if over.any():  # past the plan's end: on at its last interval's velocity
        vel = (traj[-1] - traj[-2]) / max(t[-1] - t[-2], 1e-9)
        wp[over] = traj[-1] + np.outer(tau[over] - t[-1], vel)
    path = None
    if plan.path_m is not None:
        moved = move(plan.path_m)
        ahead = moved[np.argmax(moved[:, 0] > 0.0):] if (moved[:, 0] > 0.0).any() else moved[-1:]
        path = path_points(ahead, count=len(plan.path_m))[0]
    objects = [Obstacle(*ego_to_map(np.array([[o.x, o.y]]), planned_at)[0], o.yaw + planned_at.yaw, o.length,
                        o.width, o.speed, o.prob, o.cls).predicted(float(dt_s)).to_ego(now)
               for o in decode_obstacles(plan.bev, threshold=CARRY_MIN_PROB)]
    if plan.target_speed_mps is not None and path is not None:
        wp = speed_waypoints(path, plan.target_speed_mps)
    else:
        wp = move(wp)
    return PlannerOutput(waypoints_m=wp, bev=encode_obstacles(objects), p_red_light=plan.p_red_light,
                         p_stop_sign=plan.p_stop_sign, p_junction=plan.p_junction, waypoint_dt_s=plan.waypoint_dt_s,
                         path_m=path, target_speed_mps=plan.target_speed_mps,
                         target_speed_confidence=plan.target_speed_confidence)


# ---------------------------------------------------------------- the output
@dataclass
class PlannerOutput:
    """What the planner hands to the safety controller (ego frame)."""

    waypoints_m: np.ndarray
    """(10, 2) future positions, ego frame [m], ``WAYPOINT_DT_S`` apart"""
    bev: np.ndarray = field(default_factory=lambda: np.zeros((BEV_CELLS_X, BEV_CELLS_Y, BEV_CHANNELS), np.float32))
    """(20, 20, 7) obstacle map, channels ``BevChannel``"""
    p_red_light: float = 0.0
    """P(a red or yellow light ahead applies to the ego)"""
    p_stop_sign: float = 0.0
    """P(a stop sign ahead applies to the ego)"""
    p_junction: float = 0.0
    """P(the ego is at / in a junction)"""
    waypoint_dt_s: float = WAYPOINT_DT_S
    """time between waypoints [s]"""
    path_m: np.ndarray | None = None
    """(10, 2) points of the path ahead, ego frame [m], ``PATH_SPACING_M`` apart along it
    (a network with a path head); None: the path is the waypoints'"""
    target_speed_mps: float | None = None
    """the speed to drive at now [m/s] (a network with a target-speed head; its ``waypoints_m`` are
    ``path_m`` sampled at this speed); None: the waypoints' spacing is the planned speed"""
    target_speed_confidence: float | None = None
    """the probability of the most likely target-speed class (a target-speed head)"""

    def __post_init__(self) -> None:
        self.waypoints_m = np.asarray(self.waypoints_m, dtype=np.float64).reshape(-1, 2)
        if self.path_m is not None:
            self.path_m = np.asarray(self.path_m, dtype=np.float64).reshape(-1, 2)
        self.bev = np.asarray(self.bev, dtype=np.float32)
        if self.bev.shape != (BEV_CELLS_X, BEV_CELLS_Y, BEV_CHANNELS):
            raise ValueError(f"bev must be {(BEV_CELLS_X, BEV_CELLS_Y, BEV_CHANNELS)}, got {self.bev.shape}")

    @property
    def p_on_road(self) -> float:
        """P(on road, not at a junction) = 1 - P(junction), the paper's P_on_road."""
        return 1.0 - float(self.p_junction)

    def obstacles(self, threshold: float = DEFAULT_PROB_THRESHOLD, peaks_only: bool = False) -> list[Obstacle]:
        """Decoded ego-frame obstacles (see ``decode_obstacles``)."""
        return decode_obstacles(self.bev, threshold, peaks_only)

    def planned_speeds_mps(self) -> np.ndarray:
        """Speed over each waypoint interval [m/s] (first from the ego origin)."""
        pts = np.vstack([np.zeros((1, 2)), self.waypoints_m])
        return np.hypot(*np.diff(pts, axis=0).T) / self.waypoint_dt_s
