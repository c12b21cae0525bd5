"""A gymnasium environment of one route: ``fusionassurance/Route-v0``.

    import fusionassurance, gymnasium
    env = gymnasium.make("fusionassurance/Route-v0", route="town01_01", observation="ground_truth")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(np.array([1.0, 0.0]))   # [accel m/s^2, steer rad]

One step is one agent step of the evaluation (0.1 s: two 0.05 s SUMO steps),
driven by the same loop as ``runner.py evaluate`` (``running.episode.Episode``):
the same seed and the same commands give the same trace, and the route is
scored by the same ``RouteMonitor``.

Actions: ``Box([accel_min_mps2, -steer_max_rad], [accel_max_mps2, steer_max_rad])``
of ``core.vehicle.VehicleParams`` (-6..3 m/s^2, -0.6..0.6 rad; float64):
the commanded longitudinal acceleration and front-wheel angle (left +). The
plant clips a command outside these limits, lags and rate-limits it, exactly
as it does every agent's (``world.plant.EgoPlant``); a non-finite command brakes.

Observations (``observation=``):

- ``"ground_truth"``: a Dict of float32 boxes, ego frame (centre of mass, x
  forward, y left): ``ego`` (``EGO_FIELDS``), ``route`` (the next
  ``ROUTE_POINTS`` route points, ``ROUTE_SPACING_M`` apart, padded with the
  last), ``actors`` (the ``MAX_ACTORS`` nearest actors within 60 m, nearest
  first: ``ACTOR_FIELDS``, class 0 = no actor), ``signals`` (``SIGNAL_FIELDS``).
- ``"sensors"``: what the planner network sees (``agents.network``):
  ``cameras`` (3, H, W, 3) uint8 in ``model.dataset.CAMERA_ORDER``, ``lidar``
  (``LIDAR_POINTS``, 4) float32 x, y, z, intensity cropped as in training,
  zero-padded, ``lidar_points`` (how many rows are points), ``speed_mps``,
  ``target_point_m`` (the route point 20 m ahead, ego frame).

The full ground truth of the step (``world.observation.Observation``) is
``env.unwrapped.observation`` in both modes.

Reward, in route metres, per step:

    r = progress_m - penalty_m
    progress_m = L * (RC_after - RC_before) / 100        L = route length [m], RC in %
    penalty_m  = L * sum over infractions registered in the step of (1 - p_i)
                 + (route metres gained outside the route lanes in the step)

``p_i`` is the infraction's Leaderboard 1.0 factor (``scoring.leaderboard.PENALTY``:
pedestrian 0.50, vehicle 0.60, static 0.65, red light 0.70, stop sign 0.80):
a collision with a vehicle costs 0.4 L, what its factor takes off the route's
score in route terms. Driving outside the route lanes earns nothing for the
metres so driven (the Leaderboard's factor ``1 - pct/100`` on IS). The return of
an episode is L * RC / 100 minus these costs; ``info`` carries RC, IS and DS
as the scorer has them, so a return of DS * L / 100 is at hand too.

``terminated``: the route ended by its end or by a terminating event of the
scorer (``TERMINAL``: completed, blocked, deadlock, deviated). ``truncated``:
it ended by a time limit or outside the task (``TRUNCATING``: the route timeout
of 0.8 s/m + 5 s, ``max_sim_s``, a SUMO failure, 'failed', whose reason is in
``info['reason']``). Collisions do not end a route (Leaderboard 1.0).

``info``: ``status`` (None while running), ``reason``, ``t``, ``route_s``,
``route_completion`` [%], ``infraction_score``, ``driving_score`` (running,
as the scorer has them), ``outside_lanes_pct``, ``progress_m``, ``penalty_m``,
``infractions`` (those registered in this step, with their penalties).

Seeds: ``reset(seed=S)`` drives SUMO and the traffic with seed S (the seed a
record names); the first ``reset()`` without a seed drives the route's own
seed (the one ``runner.py evaluate`` drives first), later ones a seed drawn
from the environment's ``np_random``. Each reset starts a fresh SUMO; libsumo
hosts one simulation per process, so one environment per process (vectorise
with ``gymnasium.vector.AsyncVectorEnv``). ``docs/gym.md``."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .api import route_specs
from .core.command import Command
from .core.vehicle import VehicleParams
from .running.episode import Episode, setup_route
from .scoring.monitor import BLOCKED, COMPLETED, DEADLOCK, DEVIATED, FAILED, STOPPED, TIMEOUT
from .scoring.leaderboard import PENALTY
from .core.planner_output import Pose2D, map_to_ego
from .world.observation import ACTOR_CLASSES

TERMINAL = (COMPLETED, BLOCKED, DEADLOCK, DEVIATED)
"""outcomes that make ``terminated`` true (the route's end, the scorer's terminating events)"""
TRUNCATING = (TIMEOUT, STOPPED, FAILED)
"""outcomes that make ``truncated`` true (time limits, a SUMO failure)"""

EGO_FIELDS = ("vx_mps", "vy_mps", "yaw_rate_radps", "accel_mps2", "steer_rad", "lateral_offset_m",
              "heading_error_rad", "speed_limit_mps", "route_s_m", "route_left_m")
"""``ego``: body-frame speeds, yaw rate, applied (lagged) acceleration and steering, offset from the route
centreline (left +), heading minus the route's, the lane's speed limit, progress and route left [m]"""
ROUTE_POINTS = 20
ROUTE_SPACING_M = 2.0
MAX_ACTORS = 16
ACTOR_FIELDS = ("class", "x_m", "y_m", "yaw_rad", "speed_mps", "length_m", "width_m")
"""``actors`` rows: class (1 + index in ``world.observation.ACTOR_CLASSES``: 1 vehicle, 2 bicycle,
3 pedestrian, 4 static; 0 = no actor), box centre and heading in the ego frame, speed, size"""
SIGNAL_FIELDS = ("light_m", "light_red", "light_yellow", "stop_sign_m", "in_junction")
"""``signals``: distance from the front bumper to the next signal's stop line on the route and whether it is
red / yellow (0/1), distance to the next stop sign's line, in a junction (0/1); a distance with nothing
ahead within 100 m is ``NONE_AHEAD_M``"""
NONE_AHEAD_M = 100.0
LIDAR_POINTS = 16000
"""rows of the ``sensors`` lidar (the network's ``max_points``); more points are cut"""
_BIG = 1.0e5


def _box(shape, low=-_BIG, high=_BIG, dtype=np.float32) -> spaces.Box:
    return spaces.Box(low=low, high=high, shape=shape, dtype=dtype)


class RouteEnv(gym.Env):
    """One route as a gymnasium environment (module docstring: actions, observations, reward, ends).

    ``route``: a route id (of ``scenarios``, default the benchmark routes), a ``RouteSpec`` or a route
    file; ``observation``: 'ground_truth' or 'sensors'; ``density``: traffic (default the route's);
    ``max_sim_s``: cut episodes short (truncated)."""

    metadata = {"render_modes": []}

    def __init__(self, route="town01_01", observation: str = "ground_truth", density: float | None = None,
                 max_sim_s: float | None = None, scenarios=None, render_mode: str | None = None):
        if observation not in ("ground_truth", "sensors"):
            raise ValueError(f"observation must be 'ground_truth' or 'sensors', got {observation!r}")
        if render_mode is not None:
            raise ValueError(f"render_mode {render_mode!r} is not supported (render modes: none)")
        specs = route_specs(route, scenarios)
        if len(specs) != 1:
            raise ValueError(f"one route per environment; {route!r} names {len(specs)}")
        self.spec_route = specs[0]
        self.setup = setup_route(self.spec_route)  # network read and route planned once
        self.mode = observation
        self.density = density
        self.max_sim_s = max_sim_s
        self.render_mode = None
        veh = VehicleParams()
        self.action_space = spaces.Box(low=np.array([veh.accel_min_mps2, -veh.steer_max_rad]),
                                       high=np.array([veh.accel_max_mps2, veh.steer_max_rad]), dtype=np.float64)
        if observation == "ground_truth":
            self.observation_space = spaces.Dict({
                "ego": _box((len(EGO_FIELDS),)), "route": _box((ROUTE_POINTS, 2)),
                "actors": _box((MAX_ACTORS, len(ACTOR_FIELDS))), "signals": _box((len(SIGNAL_FIELDS),))})
            self._suite = None
        else:
            from .sensors.suite import SensorSuite

            self._suite = SensorSuite(seed=0)
            cams = self._suite.config.cameras
            h, w = cams[0].height_px, cams[0].width_px
            self.observation_space = spaces.Dict({
                "cameras": spaces.Box(0, 255, (len(cams), h, w, 3), np.uint8),
                "lidar": _box((LIDAR_POINTS, 4)),
                "lidar_points": spaces.Box(0, LIDAR_POINTS, (), np.int64),
                "speed_mps": _box((1,)), "target_point_m": _box((2,))})
        self.episode: Episode | None = None
        """the running ``running.episode.Episode`` (world, scorer, trace)"""
        self.observation = None
        """the ground truth (``Observation``) of the last step"""
        self._first = True

    # ------------------------------------------------------------ gym API
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start the route afresh (a new SUMO) with ``seed`` (see the module docstring); ``options``
        may hold 'density' for this episode."""
        super().reset(seed=seed)
        if seed is not None:
            world_seed = int(seed)
        elif self._first:
            world_seed = int(self.spec_route.seed)
        else:
            world_seed = int(self.np_random.integers(0, 2**31 - 1))
        self._first = False
        density = (options or {}).get("density", self.density)
        self._close_episode()
        self.episode = Episode(self.setup, world_seed, density, max_sim_s=self.max_sim_s)
        self.episode.start()
        if self._suite is not None:
            self._suite.reset(world_seed)
        self.observation = self.episode.observe()
        return self._encode(self.observation), self._info(0.0, 0.0, [])

    def step(self, action):
        """Apply [acceleration, steering] for 0.1 s; (observation, reward, terminated, truncated, info)."""
        ep = self.episode
        if ep is None:
            raise RuntimeError("call reset() before step()")
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != (2,):
            raise ValueError(f"an action is [acceleration, steering], got shape {np.shape(action)}")
        m, length = ep.monitor, self.setup.route.length_m
        rc0, n0, out0 = m.route_completion, len(m.infractions), m.outside_lanes_m
        outcome = ep.step(Command(float(a[0]), float(a[1])))
        new = [i.as_dict() for i in m.infractions[n0:]]
        progress = length * (m.route_completion - rc0) / 100.0
        penalty = length * sum(1.0 - PENALTY[i["type"]] for i in new if i["type"] in PENALTY)
        penalty += m.outside_lanes_m - out0
        self.observation = ep.observe()
        terminated = outcome in TERMINAL
        truncated = outcome is not None and not terminated
        return (self._encode(self.observation), float(progress - penalty), bool(terminated), bool(truncated),
                self._info(progress, penalty, new))

    def close(self):
        """End SUMO (idempotent)."""
        self._close_episode()
        super().close()

    # ---------------------------------------------------------- helpers
    def _close_episode(self) -> None:
        if self.episode is not None:
            self.episode.close()
            self.episode = None

    def _info(self, progress: float, penalty: float, new: list[dict]) -> dict:
        s = self.episode.score()
        return {"status": s["status"], "reason": s["reason"], "t": s["t"], "route_s": s["route_s"],
                "route_completion": s["route_completion"], "infraction_score": s["infraction_score"],
                "driving_score": s["driving_score"], "outside_lanes_pct": s["outside_lanes_pct"],
                "progress_m": float(progress), "penalty_m": float(penalty), "infractions": new}

    def _encode(self, obs) -> dict:
        return self._ground_truth(obs) if self._suite is None else self._sensors(obs)

    def _ground_truth(self, obs) -> dict:
        e = obs.ego
        pose = Pose2D(e.x, e.y, e.yaw)
        ego = np.array([e.vx, e.vy, e.omega, e.accel, e.steer, obs.lateral_offset_m, obs.heading_error_rad,
                        obs.speed_limit_mps, obs.route_s, obs.route_length_m - obs.route_s], np.float64)
        pts = np.asarray(obs.route_ahead, np.float64).reshape(-1, 2)
        if not len(pts):
            pts = np.array([[e.x, e.y]])
        step = max(1, int(round(ROUTE_SPACING_M)))  # route_ahead is 1 m apart
        idx = np.minimum(np.arange(ROUTE_POINTS) * step, len(pts) - 1)
        route = map_to_ego(pts[idx], pose)
        actors = np.zeros((MAX_ACTORS, len(ACTOR_FIELDS)))
        near = sorted(obs.actors, key=lambda a: (a.x - e.x) ** 2 + (a.y - e.y) ** 2)[:MAX_ACTORS]
        if near:
            xy = map_to_ego(np.array([[a.x, a.y] for a in near]), pose)
            for k, a in enumerate(near):
                yaw = (a.yaw - e.yaw + math.pi) % (2 * math.pi) - math.pi
                actors[k] = (1 + ACTOR_CLASSES.index(a.cls), xy[k, 0], xy[k, 1], yaw, a.speed, a.length, a.width)
        light = next((l for l in sorted(obs.lights, key=lambda l: l.distance_m) if l.distance_m >= -1.0), None)
        stop = next((x for x in sorted(obs.stops, key=lambda x: x.distance_m) if x.distance_m >= -1.0), None)
        signals = np.array([light.distance_m if light else NONE_AHEAD_M, float(bool(light and light.is_red)),
                            float(bool(light and light.is_yellow)), stop.distance_m if stop else NONE_AHEAD_M,
                            float(obs.in_junction)])
        out = {"ego": ego, "route": route, "actors": actors, "signals": signals}
        return {k: np.clip(v, -_BIG, _BIG).astype(np.float32) for k, v in out.items()}

    def _sensors(self, obs) -> dict:
        from .model.dataset import CAMERA_ORDER, crop_lidar
        from .sensors.labels import target_point

        frame = self._suite.render(obs)
        lidar = np.asarray(crop_lidar(frame.lidar), np.float32)[:LIDAR_POINTS]
        padded = np.zeros((LIDAR_POINTS, 4), np.float32)
        padded[:len(lidar)] = lidar
        return {"cameras": np.stack([frame.cameras[k] for k in CAMERA_ORDER]).astype(np.uint8),
                "lidar": np.clip(padded, -_BIG, _BIG), "lidar_points": np.array(len(lidar), np.int64),
                "speed_mps": np.array([obs.ego.vx], np.float32),
                "target_point_m": target_point(obs, self._suite.config.labels.target_point_m).astype(np.float32)}
