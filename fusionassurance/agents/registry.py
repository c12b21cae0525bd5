"""One registry of agents by name; ``runner.py agents`` prints it and
``runner.py evaluate --agent NAME`` accepts every name in it."""

from __future__ import annotations

import importlib
from typing import Callable

from ..errors import ConfigError
from .base import Agent

#: name -> (module, factory attribute, one-line description)
_AGENTS: dict[str, tuple[str, str, str]] = {
    "expert": ("fusionassurance.agents.expert", "ExpertAgent",
               "privileged rule-based driver on ground truth (data collection, reference row)"),
    "oracle-pid": ("fusionassurance.agents.oracle", "OraclePidAgent",
                   "oracle perception (ground truth -> PlannerOutput) + TransFuser-style PID"),
    "oracle-interfuser": ("fusionassurance.agents.oracle", "OracleInterfuserAgent",
                          "oracle perception + InterFuser's rule-based safety controller"),
    "oracle-mpc": ("fusionassurance.agents.oracle", "OracleMpcAgent",
                   "oracle perception + MPC without potential fields"),
    "oracle-mpc-pf": ("fusionassurance.agents.oracle", "OracleMpcPfAgent",
                      "oracle perception + MPC with potential fields and ACC (the paper's controller)"),
}


def register(name: str, module: str, attr: str, description: str) -> None:
    """Add an agent; modules are imported only when the agent is made."""
    _AGENTS[name] = (module, attr, description)


def available() -> dict[str, str]:
    """name -> description, sorted by name."""
    return {k: v[2] for k, v in sorted(_AGENTS.items())}


def check_name(name: str) -> None:
    if name not in _AGENTS:
        raise ConfigError("--agent", None, f"unknown agent '{name}'; known agents: {', '.join(sorted(_AGENTS))}")


def make_agent(name: str, **kwargs) -> Agent:
    check_name(name)
    module, attr, _ = _AGENTS[name]
    factory: Callable[..., Agent] = getattr(importlib.import_module(module), attr)
    return factory(**kwargs)
