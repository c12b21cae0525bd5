"""Training labels from ground truth, for the same frame the sensors see
(what the paper's network decodes, section III-A):

- ``bev_objects``: the 20 x 20 x 7 BEV object map (``planner_output.encode_obstacles``);
- ``red_light`` / ``light_state`` / ``light_distance_m``: the traffic light ahead;
- ``stop_sign``: a stop line ahead;
- ``junction``: the ego is in a junction;
- ``target_point_m``: the route goal the network is conditioned on (ego frame);
- the expert's future waypoints come from a recorded sequence:
  ``future_waypoints`` turns future ego poses into the planner's waypoints."""

from __future__ import annotations

from typing import TYPE_CHECKING, Sequence

import numpy as np

from ..core.planner_output import WAYPOINT_COUNT, WAYPOINT_DT_S, Obstacle, Pose2D, encode_obstacles, map_to_ego
from .settings import LabelConfig

if TYPE_CHECKING:  # pragma: no cover
    from ..world.observation import Observation

LIGHT_NONE, LIGHT_RED, LIGHT_YELLOW, LIGHT_GREEN = 0, 1, 2, 3
"""classes of ``light_state``"""


def light_class(state: str) -> int:
    """SUMO signal character -> LIGHT_* class."""
    if state in ("r", "u"):
        return LIGHT_RED
    if state in ("y", "Y"):
        return LIGHT_YELLOW
    if state in ("g", "G", "s"):
        return LIGHT_GREEN
    return LIGHT_NONE


def ego_pose(obs: "Observation") -> Pose2D:
    """The ego frame of the planner (centre of mass)."""
    return Pose2D(obs.ego.x, obs.ego.y, obs.ego.yaw)


def frame_labels(obs: "Observation", cfg: LabelConfig = LabelConfig()) -> dict:
    """All per-frame labels (see the module docstring); numbers are float32
    arrays or python floats / ints."""
    pose = ego_pose(obs)
    obstacles = [Obstacle(a.x, a.y, a.yaw, a.length, a.width, a.speed, 1.0, a.cls).to_ego(pose) for a in obs.actors]
    ahead = sorted((l for l in obs.lights if l.distance_m >= -1.0), key=lambda l: l.distance_m)
    nearest = ahead[0] if ahead else None
    red = any(light_class(l.state) in (LIGHT_RED, LIGHT_YELLOW) and l.distance_m <= cfg.light_range_m for l in ahead)
    stop = any(-1.0 <= s.distance_m <= cfg.stop_sign_range_m for s in obs.stops)
    return {
        "bev_objects": encode_obstacles(obstacles),
        "red_light": 1.0 if red else 0.0,
        "light_state": light_class(nearest.state) if nearest is not None else LIGHT_NONE,
        "light_distance_m": float(nearest.distance_m) if nearest is not None else float("inf"),
        "stop_sign": 1.0 if stop else 0.0,
        "junction": 1.0 if obs.in_junction else 0.0,
        "target_point_m": target_point(obs, cfg.target_point_m),
        "speed_mps": float(obs.ego.vx),
    }


def target_point(obs: "Observation", ahead_m: float = 20.0) -> np.ndarray:
    """(2,) float32: the route point ``ahead_m`` along the route ahead, ego frame
    (the last one when the route ends sooner)."""
    pts = np.asarray(obs.route_ahead, np.float64).reshape(-1, 2)
    if not len(pts):
        return np.zeros(2, np.float32)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    i = min(int(np.searchsorted(s, ahead_m)), len(pts) - 1)
    return map_to_ego(pts[i:i + 1], ego_pose(obs))[0].astype(np.float32)


def future_waypoints(now: Pose2D, future_xy: Sequence | np.ndarray, dt_s: float,
                     count: int = WAYPOINT_COUNT, waypoint_dt_s: float = WAYPOINT_DT_S) -> np.ndarray:
    """The expert's future waypoints in the ego frame of ``now``.

    ``future_xy``: the recorded ego positions (centre of mass, map frame)
    after ``now``, ``dt_s`` apart (the first at t + dt_s); an (N, 2) array,
    or ``EgoState`` / ``Pose2D`` objects. Returns (count, 2): waypoint k is
    the position at t + waypoint_dt_s (k + 1), linearly interpolated in time
    (the spacing ``planner_output`` documents); past the end of the recording
    the last position repeats (as ``waypoints_along_path`` does)."""
    if len(future_xy) and hasattr(future_xy[0], "x"):
        xy = np.array([[p.x, p.y] for p in future_xy], np.float64)
    else:
        xy = np.asarray(future_xy, np.float64).reshape(-1, 2)
    if not len(xy):
        return np.zeros((count, 2))
    t_rec = dt_s * np.arange(len(xy) + 1)
    path = np.vstack([[now.x, now.y], xy])
    t_wp = waypoint_dt_s * (np.arange(count) + 1)
    wp = np.stack([np.interp(t_wp, t_rec, path[:, 0]), np.interp(t_wp, t_rec, path[:, 1])], 1)
    return map_to_ego(wp, now)
