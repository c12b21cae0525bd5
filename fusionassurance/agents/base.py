"""The interface every agent implements."""

from __future__ import annotations

import dataclasses
from abc import ABC, abstractmethod
from typing import TYPE_CHECKING

from ..core.command import Command

if TYPE_CHECKING:  # pragma: no cover
    from ..world.observation import Observation
    from ..world.route import PlannedRoute


class Agent(ABC):
    """Acts at 10 Hz on an Observation; returns a Command."""

    name: str = "agent"

    def reset(self, route: "PlannedRoute", seed: int) -> None:
        """Called once before the route starts."""

    @abstractmethod
    def act(self, obs: "Observation") -> Command:
        """One agent step (every 0.1 s of simulation time)."""

    def debug_info(self) -> dict:
        """Optional per-step diagnostics recorded in the trace."""
        return {}

    def timings_ms(self) -> dict[str, float]:
        """Wall time of the parts of the last ``act`` [ms] (e.g. ``sensor_lidar``,
        ``inference``, ``controller``): summed over a drive by ``bench sim``,
        never recorded (a record holds what the seed decides, not the machine)."""
        return {}

    def close(self) -> None:
        """Release resources at the end of a route."""


def settings_of(obj, depth: int = 0) -> dict:
    """The dataclass settings ``obj`` holds, and those of the package objects it
    holds one level down: what an agent's record signs as its configuration
    when the agent does not say it (``config()``)."""
    out = {}
    for key, val in sorted(vars(obj).items()):
        if dataclasses.is_dataclass(val) and not isinstance(val, type):
            out[key] = dataclasses.asdict(val)
        elif depth < 1 and type(val).__module__.startswith("fusionassurance") and hasattr(val, "__dict__"):
            sub = settings_of(val, depth + 1)
            if sub:
                out[key] = sub
    return out
