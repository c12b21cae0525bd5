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
    "fusionassurance": ("fusionassurance.agents.network", "FusionAssuranceAgent",
                        "planner network (cameras + PointPillars lidar) + MPC with potential fields (the paper)"),
    "interfuser": ("fusionassurance.agents.network", "InterfuserNetworkAgent",
                   "the same planner network + InterFuser's rule-based safety controller"),
    "pointpillars-pid": ("fusionassurance.agents.network", "NetworkPidAgent",
                         "ablation: planner network (PointPillars) + TransFuser-style PID"),
    "pointpillars-mpc": ("fusionassurance.agents.network", "NetworkMpcAgent",
                         "ablation: planner network (PointPillars) + MPC without potential fields"),
    "histogram-pid": ("fusionassurance.agents.network", "HistogramPidAgent",
                      "ablation: planner network (2-D histogram lidar) + TransFuser-style PID"),
    "histogram-mpc": ("fusionassurance.agents.network", "HistogramMpcAgent",
                      "ablation: planner network (2-D histogram lidar) + MPC without potential fields"),
    "histogram-mpc-pf": ("fusionassurance.agents.network", "HistogramMpcPfAgent",
                         "ablation: planner network (2-D histogram lidar) + MPC with potential fields"),
}

def lidar_encoder_of(name: str) -> str | None:
    """The lidar encoder a registered agent's planner network needs (its
    class's ``lidar_encoder``), or None for an agent without one: the network
    agents, which take a ``checkpoint``. Imports the agent's module."""
    check_name(name)
    module, attr, _ = _AGENTS[name]
    factory = getattr(importlib.import_module(module), attr)
    enc = getattr(factory, "lidar_encoder", None)
    return enc if isinstance(enc, str) else None


def register(name: str, module: str, attr: str, description: str) -> None:
    """Add an agent; modules are imported only when the agent is made."""
    _AGENTS[name] = (module, attr, description)


def available() -> dict[str, str]:
    """name -> description, sorted by name."""
    return {k: v[2] for k, v in sorted(_AGENTS.items())}


def check_name(name: str) -> None:
    if name not in _AGENTS:
        raise ConfigError("--agent", None, f"unknown agent '{name}'; known agents: {', '.join(sorted(_AGENTS))}")


def agent_kwargs_for(name: str, checkpoint: str | None = None) -> dict:
    """The keyword arguments ``name`` is made with for a ``--checkpoint``
    option (only the network agents take one)."""
    return {"checkpoint": str(checkpoint)} if checkpoint and lidar_encoder_of(name) else {}


def check_agent(name: str, checkpoint: str | None = None) -> None:
    """The name, and for a network agent its checkpoint (the given one or
    the shipped default): loaded once, ``CheckpointError`` naming the file."""
    enc = lidar_encoder_of(name)
    if enc:
        from .network import check_checkpoint, default_checkpoint

        check_checkpoint(checkpoint or default_checkpoint(enc), enc)


def make_agent(name: str, **kwargs) -> Agent:
    check_name(name)
    module, attr, _ = _AGENTS[name]
    factory: Callable[..., Agent] = getattr(importlib.import_module(module), attr)
    return factory(**kwargs)
