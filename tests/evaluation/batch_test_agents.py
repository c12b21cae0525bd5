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
from fusionassurance.control.command import Command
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


register("test_crasher", __name__, "CrashingAgent", "test only: kills its process")
register("test_hanger", __name__, "HangingAgent", "test only: never returns")
register("test_raiser", __name__, "RaisingAgent", "test only: raises after 1 s")


@dataclass(frozen=True)
class WorkerSpec(RouteSpec):
    """A RouteSpec that brings this module (and its agents) into the worker."""
