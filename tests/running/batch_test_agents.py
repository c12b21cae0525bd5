"""Test-only agents for the batch runner (not a test module).

The batch runs every route in a spawned process that knows only the agents
registered at import time. Unpickling a ``WorkerSpec`` (a RouteSpec
subclass defined here) imports this module in the worker, which registers
the agents below there as well."""

from __future__ import annotations

import os
import time
from dataclasses import dataclass

from fusionassurance.agents.base import Agent
from fusionassurance.agents.registry import register
from fusionassurance.core.command import Command
from fusionassurance.world.route import RouteSpec


class CrashingAgent(Agent):
    """Dies like a native extension that segfaults: no exception, no cleanup."""

    name = "test_crasher"

    def act(self, obs):
        os._exit(7)


class HangingAgent(Agent):
    name = "test_hanger"

    def act(self, obs):
        time.sleep(3600)
        return Command(0.0, 0.0)


class RaisingAgent(Agent):
    name = "test_raiser"

    def __init__(self):
        self.calls = 0

    def act(self, obs):
        self.calls += 1
        if obs.t >= 1.0:
            raise RuntimeError("agent bug at t=1")
        return Command(1.0, 0.0)


class CruiserAgent(Agent):
    """Follows the route (the expert's pure pursuit) at a set speed from
    go_t_s on, blind to everything: it runs red lights and stop signs and
    drives into whatever stands in its lane. offset_m moves it sideways
    (left +) over the route's first offset_after_m metres."""

    name = "test_cruiser"

    def __init__(self, speed_mps: float = 8.0, go_t_s: float = 0.0, offset_m: float = 0.0,
                 offset_from_m: float = 0.0, offset_to_m: float = 1e9):
        from fusionassurance.agents.expert import ExpertAgent

        self._pp = ExpertAgent()
        self.speed_mps, self.go_t_s = speed_mps, go_t_s
        self.offset_m, self.offset_from_m, self.offset_to_m = offset_m, offset_from_m, offset_to_m

    def act(self, obs):
        import math

        v = obs.ego.vx
        if obs.t < self.go_t_s:
            return Command(-4.0, 0.0)
        steer = self._pp._steer(obs)
        if self.offset_m and self.offset_from_m <= obs.route_s <= self.offset_to_m:
            err = self.offset_m - obs.lateral_offset_m  # P control on the lateral offset, on top of pursuit
            steer = max(-0.5, min(0.5, 0.12 * err - 0.8 * math.sin(obs.heading_error_rad)))
        return Command(max(-6.0, min(2.5, 1.5 * (self.speed_mps - v))), steer)

    def debug_info(self):
        return {"target_mps": self.speed_mps, "mode": "cruise"}


register("test_cruiser", __name__, "CruiserAgent", "test only: blind constant-speed route follower")
register("test_crasher", __name__, "CrashingAgent", "test only: kills its process")
register("test_hanger", __name__, "HangingAgent", "test only: never returns")
register("test_raiser", __name__, "RaisingAgent", "test only: raises after 1 s")


@dataclass(frozen=True)
class WorkerSpec(RouteSpec):
    """A RouteSpec that brings this module (and its agents) into the worker."""
