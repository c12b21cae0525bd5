"""One registry of agents by name; ``runner.py agents`` prints it and
``runner.py evaluate --agent NAME`` accepts every name in it, and plug-ins
(``fusionassurance.agents.plugins``): ``--agent FILE.py:Class`` or
``--agent package.module:Class`` (a user's Agent), and ``--agent BASE
--controller FILE.toml|FILE.py:Class|package.module:Class`` (a user's
controller behind ``oracle``, ``network`` or any registered oracle or network
agent). ``resolve`` turns what the command line names into the name a record
carries and the keyword arguments ``make_agent`` builds it with; both travel
to a batch's worker processes as plain strings."""

from __future__ import annotations

import importlib
import inspect
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from ..control.settings import load_preset
from ..core.errors import ConfigError
from ..core.vehicle import VehicleParams
from . import plugins
from .base import Agent
from .oracle import OracleAgent


EXPERT, ORACLE, NETWORK = "fusionassurance.agents.expert", "fusionassurance.agents.oracle", "fusionassurance.agents.network"

#: name -> (module, class, the keyword arguments it is made with, one-line description). An oracle or
#: network row is its composition (``base.PlannerAgent``: the oracle's or the network's planner + a
#: controller): the class of the planner's kind with the row's controller and lidar encoder.
_AGENTS: dict[str, tuple[str, str, dict, str]] = {
    "expert": (EXPERT, "ExpertAgent", {},
               "privileged rule-based driver on ground truth (data collection, reference row)"),
    "oracle-pid": (ORACLE, "OracleAgent", {"preset": "pid"},
                   "the expert's own plan as a perfect network's output (agents/expert_plan.py) + TransFuser-style PID"),
    "oracle-interfuser": (ORACLE, "OracleAgent", {"preset": "interfuser"},
                          "the expert's plan + InterFuser's rule-based safety controller"),
    "oracle-mpc": (ORACLE, "OracleAgent", {"preset": "mpc"},
                   "the expert's plan + MPC without potential fields"),
    "oracle-mpc-pf": (ORACLE, "OracleAgent", {"preset": "mpc_pf"},
                      "the expert's plan + MPC with potential fields and ACC (the paper's controller, with our additions)"),
    "oracle-mpc-pf-paper": (ORACLE, "OracleAgent", {"preset": "mpc_pf_paper"},
                            "the expert's plan + the paper's MPC+PF, eq. (1)-(8) and nothing else (control/switches.py)"),
    "rules-oracle-pid": (ORACLE, "OracleAgent", {"preset": "pid", "planner": "rules"},
                         "the rule-based oracle planner (ground truth -> PlannerOutput, agents/oracle.py) + PID"),
    "rules-oracle-interfuser": (ORACLE, "OracleAgent", {"preset": "interfuser", "planner": "rules"},
                                "the rule-based oracle planner + InterFuser's rule-based safety controller"),
    "rules-oracle-mpc": (ORACLE, "OracleAgent", {"preset": "mpc", "planner": "rules"},
                         "the rule-based oracle planner + MPC without potential fields"),
    "rules-oracle-mpc-pf": (ORACLE, "OracleAgent", {"preset": "mpc_pf", "planner": "rules"},
                            "the rule-based oracle planner + MPC with potential fields and ACC"),
    "fusionassurance": (NETWORK, "NetworkAgent", {"controller": "mpc_pf"},
                        "planner network (cameras + PointPillars lidar) + MPC with potential fields (the paper)"),
    "fusionassurance-5hz": (NETWORK, "NetworkAgent", {"controller": "mpc_pf", "plan_period": 2},
                            "the same, the network planning at 5 Hz: the MPC (10 Hz) reads the last plan in between "
                            "from where the ego is (a throughput lever, issue 27)"),
    "interfuser": (NETWORK, "NetworkAgent", {"controller": "interfuser"},
                   "the same planner network + InterFuser's rule-based safety controller"),
    "pointpillars-pid": (NETWORK, "NetworkAgent", {"controller": "pid"},
                         "ablation: planner network (PointPillars) + TransFuser-style PID"),
    "pointpillars-mpc": (NETWORK, "NetworkAgent", {"controller": "mpc"},
                         "ablation: planner network (PointPillars) + MPC without potential fields"),
    "histogram-pid": (NETWORK, "NetworkAgent", {"controller": "pid", "lidar_encoder": "histogram"},
                      "ablation: planner network (2-D histogram lidar) + TransFuser-style PID"),
    "histogram-mpc": (NETWORK, "NetworkAgent", {"controller": "mpc", "lidar_encoder": "histogram"},
                      "ablation: planner network (2-D histogram lidar) + MPC without potential fields"),
    "histogram-mpc-pf": (NETWORK, "NetworkAgent", {"controller": "mpc_pf", "lidar_encoder": "histogram"},
                         "ablation: planner network (2-D histogram lidar) + MPC with potential fields"),
}

#: the bases a user's controller can go behind besides the registered oracle / network agents:
#: name -> (module, class, keyword arguments, one-line description)
CONTROLLER_BASES: dict[str, tuple[str, str, dict, str]] = {
    "oracle": (ORACLE, "OracleAgent", {}, "the expert-plan oracle (a perfect network's output)"),
    "rules-oracle": (ORACLE, "OracleAgent", {"planner": "rules"}, "the rule-based oracle planner (ground truth -> PlannerOutput)"),
    "network": (NETWORK, "NetworkAgent", {}, "the planner network (cameras + PointPillars lidar; --checkpoint applies)"),
}


def _entry(name: str) -> tuple[str, str, dict]:
    """(module, class, keyword arguments) of a registered name, a controller base, or 'BASE+LABEL' (a
    base with a user's controller)."""
    if name in _AGENTS:
        return _AGENTS[name][:3]
    if name in CONTROLLER_BASES:
        return CONTROLLER_BASES[name][:3]
    base = name.split("+", 1)[0] if "+" in name else None
    if base is not None and (base in _AGENTS or base in CONTROLLER_BASES):
        return (_AGENTS.get(base) or CONTROLLER_BASES[base])[:3]
    check_name(name)
    raise AssertionError  # pragma: no cover - check_name raised


def agent_class(name: str) -> Callable[..., Agent]:
    """The class a registered name (or 'BASE+CONTROLLER') makes; imports its module."""
    module, attr, _kwargs = _entry(name)
    return getattr(importlib.import_module(module), attr)


def lidar_encoder_of(name: str) -> str | None:
    """The lidar encoder a registered agent's planner network needs (its row's
    ``lidar_encoder``, else its class's default), or None for an agent without
    one: the network agents, which take a ``checkpoint``. Imports the agent's
    module."""
    param = inspect.signature(agent_class(name)).parameters.get("lidar_encoder")
    if param is None:
        return None
    return str(_entry(name)[2].get("lidar_encoder", param.default))


def controller_kwarg(name: str) -> str | None:
    """The keyword argument by which agent ``name`` takes its controller: 'preset' for the oracle
    agents, 'controller' for the network agents, None for an agent without a replaceable controller."""
    factory = agent_class(name)
    if isinstance(factory, type) and issubclass(factory, OracleAgent):
        return "preset"
    if lidar_encoder_of(name):
        return "controller"
    return None


def controller_preset_of(name: str) -> str | None:
    """The controller preset a registered oracle or network agent drives with (its row's, else its
    class's default); None for an agent without a replaceable controller."""
    kw = controller_kwarg(name)
    if kw is None:
        return None
    return str(_entry(name)[2].get(kw) or agent_class(name).default_controller)


def controller_label(controller: str) -> str:
    """How a record names a user's controller: 'stem.Class' / 'module.Class' for a plug-in, the
    file's stem for a TOML preset, the name of a shipped preset."""
    if plugins.is_spec(controller):
        return plugins.label_of(controller)
    return plugins._UNSAFE.sub("_", Path(str(controller)).stem)


@dataclass(frozen=True)
class AgentChoice:
    """One agent of a batch: the name its records carry and how it is made."""

    label: str
    """the record's ``agent``: a registered name, 'stem.Class' (a plug-in agent) or
    'BASE+CONTROLLER' (a base agent with a user's controller)"""
    kwargs: dict = field(default_factory=dict)
    """``make_agent(label, **kwargs)``: a plug-in's ``plugin`` spec, a controller's ``preset`` /
    ``controller``, a network agent's ``checkpoint``"""
    plugin: str | None = None
    """the agent's plug-in spec, if it is one"""
    controller: str | None = None
    """the user's controller (preset name, TOML path or plug-in spec), if any"""


def resolve(text: str, checkpoint: str | None = None, controller: str | None = None) -> AgentChoice:
    """What ``--agent TEXT [--controller C] [--checkpoint F]`` drives (no file is loaded here;
    ``check_choice`` loads them): a plug-in spec, a registered name, or with ``controller`` a base
    (``oracle``, ``network``, or a registered oracle / network agent) whose controller it replaces.
    ``TEXT = BASE+C`` (the name such a record carries, e.g. ``oracle-mpc-pf+mpc_pf-no-pass_multistart``)
    is ``BASE`` with ``--controller C``."""
    text = str(text).strip()
    if plugins.is_spec(text):
        if controller:
            raise ConfigError("--controller", None, f"'{text}' is a plug-in agent: it brings its own controller "
                                                    "(--controller goes with oracle, network or an oracle / network agent)")
        return AgentChoice(plugins.label_of(text), {"plugin": text}, plugin=text)
    if not controller and "+" in text:  # 'BASE+CONTROLLER' as a record names it: the same as --controller
        base, _, named = text.partition("+")
        if (base in _AGENTS or base in CONTROLLER_BASES) and named:
            return resolve(base, checkpoint, named)
    if not controller:
        check_name(text)
        return AgentChoice(text, agent_kwargs_for(text, checkpoint))
    if text not in _AGENTS and text not in CONTROLLER_BASES:
        check_name(text)
    kw = controller_kwarg(text)
    if kw is None:
        raise ConfigError("--controller", None, f"agent '{text}' has no controller to replace; --controller goes "
                                                f"with {', '.join(CONTROLLER_BASES)} or an oracle / network agent")
    kwargs = {kw: str(controller)}
    if checkpoint and lidar_encoder_of(text):
        kwargs["checkpoint"] = str(checkpoint)
    return AgentChoice(f"{text}+{controller_label(controller)}", kwargs, controller=str(controller))


def check_choice(choice: AgentChoice) -> None:
    """Load what an agent choice needs, once, before any simulation: a plug-in agent (imported, its
    class checked and made), a user's controller (a preset validated, a plug-in made), a network
    agent's checkpoint. ConfigError / CheckpointError name the file."""
    if choice.plugin is not None:
        agent = make_agent(choice.label, **choice.kwargs)
        agent.close()
        return
    base = choice.label.split("+", 1)[0] if choice.controller else choice.label
    check_agent(base, choice.kwargs.get("checkpoint"))
    if choice.controller is not None:
        if plugins.is_spec(choice.controller):
            plugins.make_controller(choice.controller, VehicleParams())
        else:
            load_preset(choice.controller)


def register(name: str, module: str, attr: str, description: str, kwargs: dict | None = None) -> None:
    """Add an agent: ``module.attr(**kwargs)`` makes it; modules are imported only when the agent is made."""
    _AGENTS[name] = (module, attr, dict(kwargs or {}), description)


def available() -> dict[str, str]:
    """name -> description, sorted by name."""
    return {k: v[3] for k, v in sorted(_AGENTS.items())}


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
        from .network import check_checkpoint, default_checkpoint  # lazy: loads cv2 (torch for a checkpoint not exported yet)

        check_checkpoint(checkpoint or default_checkpoint(enc), enc)


def make_agent(name: str, **kwargs) -> Agent:
    """The agent ``name`` made with ``kwargs``: a registered name, 'BASE+LABEL' (a base agent with a
    user's controller in ``kwargs``), or any name with ``plugin=SPEC`` (a user's Agent class)."""
    if "plugin" in kwargs:
        rest = dict(kwargs)
        return plugins.make_agent(rest.pop("plugin"), **rest)
    return agent_class(name)(**{**_entry(name)[2], **kwargs})
