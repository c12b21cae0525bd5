"""An example plug-in agent (docs/plugins.md): a cautious ground-truth driver.

    runner.py evaluate --agent docs/examples/cautious_agent.py:CautiousAgent --routes town01_01

It follows the route with pure pursuit, drives at a set speed capped by the
lane's limit, and stops for red lights, stop signs (one full stop each) and
any road user in a corridor along its path. It uses only the public
interfaces: ``Agent`` (reset / act / debug_info / close), the
``Observation`` it receives and the ``Command`` it returns. Tested by
tests/test_plugins.py."""

from __future__ import annotations

import math

import numpy as np

from fusionassurance.agents.base import Agent
from fusionassurance.core.command import Command
from fusionassurance.core.vehicle import VehicleParams


class CautiousAgent(Agent):
    """Pure pursuit + a speed controller that brakes for whatever lies ahead."""

    name = "cautious"

    def __init__(self, cruise_mps: float = 7.0, corridor_half_width_m: float = 1.8, look_m: float = 25.0):
        self.cruise_mps = cruise_mps
        """set speed on open road [m/s] (the lane's limit caps it)"""
        self.corridor_half_width_m = corridor_half_width_m
        """an actor whose centre lies within this of the route ahead blocks it [m]"""
        self.look_m = look_m
        """how far ahead actors, lights and stop signs are heeded [m]"""
        self.vehicle = VehicleParams()
        self._served: set[str] = set()
        self._why = ""

    def reset(self, route, seed: int) -> None:
        """A new route: forget the stop signs served."""
        self._served = set()
        self._why = ""

    def act(self, obs) -> Command:
        """One step (10 Hz): steer onto the route, then choose the speed."""
        e = obs.ego
        # lateral: pure pursuit on the route point one look-ahead from the rear axle
        pts = np.asarray(obs.route_ahead, dtype=float).reshape(-1, 2)
        rear = np.array([e.x - self.vehicle.lr_m * math.cos(e.yaw), e.y - self.vehicle.lr_m * math.sin(e.yaw)])
        ld = max(4.0, 0.6 * e.vx)
        if len(pts):
            d = np.hypot(*(pts - rear).T)
            target = pts[min(int(np.searchsorted(d > ld, True)), len(pts) - 1)] if (d > ld).any() else pts[-1]
            alpha = math.atan2(target[1] - rear[1], target[0] - rear[0]) - e.yaw
            steer = math.atan2(2.0 * self.vehicle.wheelbase_m * math.sin(alpha), max(float(np.hypot(*(target - rear))), 1.0))
        else:
            steer = 0.0
        # longitudinal: the tightest of the stopping distances ahead
        stop_m = math.inf
        self._why = "cruise"
        for light in obs.lights:
            if -0.5 <= light.distance_m <= self.look_m and (light.is_red or light.is_yellow):
                stop_m, self._why = min(stop_m, light.distance_m - 1.0), "red_light"
        for stop in obs.stops:
            if stop.junction_id in self._served or not -0.5 <= stop.distance_m <= self.look_m:
                continue
            if e.vx < 0.1 and stop.distance_m < 3.0:
                self._served.add(stop.junction_id)
            else:
                stop_m, self._why = min(stop_m, stop.distance_m - 1.0), "stop_sign"
        blocker = self._blocker_m(obs, pts)
        if blocker is not None and blocker < stop_m:
            stop_m, self._why = blocker, "actor"
        v_want = min(self.cruise_mps, obs.speed_limit_mps)
        accel = 1.5 * (v_want - e.vx)
        if math.isfinite(stop_m):
            v_want = min(v_want, math.sqrt(2.0 * 2.5 * max(stop_m, 0.0)))
            accel = 1.5 * (v_want - e.vx)
            if e.vx > 0.1:  # at least the deceleration that stops us in time
                accel = min(accel, -e.vx * e.vx / (2.0 * max(stop_m, 0.2)))
            if stop_m < 0.5:
                accel = -4.0  # stand (and hold the brake)
        accel = min(max(accel, self.vehicle.accel_min_mps2), 2.0)
        return Command(accel, steer)

    def _blocker_m(self, obs, pts: np.ndarray) -> float | None:
        """Distance from the front bumper to the first actor in the corridor ahead, less a gap [m]."""
        if len(pts) < 2 or not obs.actors:
            return None
        s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
        near = s <= self.look_m + obs.ego.length
        best = None
        for a in obs.actors:
            d = np.hypot(pts[near, 0] - a.x, pts[near, 1] - a.y)
            k = int(np.argmin(d))
            if d[k] - a.width / 2.0 > self.corridor_half_width_m:
                continue
            gap = s[k] - obs.ego.length / 2.0 - a.length / 2.0 - 3.0  # keep 3 m
            if gap > -obs.ego.length:  # ahead of us, not beside or behind
                best = gap if best is None else min(best, gap)
        return best

    def debug_info(self) -> dict:
        """What limits the speed (recorded per step in the trace as dbg_reason)."""
        return {"reason": self._why}
