"""Plug-ins (fusionassurance.agents.plugins, agents.registry.resolve): a user's Agent from a file or a module, a
user's controller behind the oracle or the network, the examples of docs/examples/, one clear error for a
plug-in that cannot be used, a failed record (and the other routes driven) for one that raises mid-drive,
and an agent configuration hash that follows the plug-in's code (so --resume drives a changed one again).
Real SUMO, on a short route at density 0."""

from __future__ import annotations

import hashlib
import json
import shutil
import textwrap
from pathlib import Path

import pytest

from fusionassurance.agents import plugins
from fusionassurance.agents.registry import check_choice, make_agent, resolve
from fusionassurance.core.errors import ConfigError
from fusionassurance.running import batch
from fusionassurance.running.episode import agent_config, config_hash, resume_key, run_episode, setup_route
from fusionassurance.scoring.records import write_json_atomic
from fusionassurance.world.route import parse_route

REPO_ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = REPO_ROOT / "docs" / "examples"
AGENT_FILE = EXAMPLES / "cautious_agent.py"
AGENT_SPEC = f"{AGENT_FILE}:CautiousAgent"
CONTROLLER_FILE = EXAMPLES / "waypoint_controller.py"
CONTROLLER_SPEC = f"{CONTROLLER_FILE}:WaypointController"
PRESET = EXAMPLES / "gentle_pid.toml"


def _spec(route_id: str = "short", **extra):
    return parse_route({"id": route_id, "town": "town01", "via_edges": ["sw_s", "s_c"], "depart_pos_m": 120.0,
                        "density": 0.0, "seed": 3, **extra}, f"<{route_id}>")


@pytest.fixture(scope="module")
def short_setup(town01_net):
    return setup_route(_spec(), town01_net)


def _sha(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(textwrap.dedent(text))
    return path


# ----------------------------------------------------------------- the examples drive
def test_the_example_agent_drives_a_route_and_its_record_names_it_and_its_code(short_setup):
    choice = resolve(AGENT_SPEC)
    assert choice.label == "cautious_agent.CautiousAgent" and choice.kwargs == {"plugin": AGENT_SPEC}
    rec = run_episode(short_setup, choice.label, 3, 0.0, agent_kwargs=choice.kwargs)
    assert rec["status"] == "completed", rec["reason"]
    assert rec["agent"] == "cautious_agent.CautiousAgent" and rec["driving_score"] == 100.0
    cfg = rec["agent_config"]
    assert cfg["kwargs"] == {"plugin": AGENT_SPEC}
    assert cfg["plugins"] == [{"role": "agent", "spec": AGENT_SPEC, "file": str(AGENT_FILE), "class": "CautiousAgent",
                               "sha256": _sha(AGENT_FILE)}]
    assert cfg["class"] == f"{AGENT_FILE}:CautiousAgent"
    assert cfg["config"]["vehicle"]["steer_max_rad"] == 0.6  # its dataclass settings, as for the shipped agents
    assert rec["agent_reasons"]["cruise"] > 0  # its debug_info reached the trace


def test_the_example_controller_drives_behind_the_oracle(short_setup):
    choice = resolve("oracle", controller=CONTROLLER_SPEC)
    assert choice.label == "oracle+waypoint_controller.WaypointController"
    assert choice.kwargs == {"preset": CONTROLLER_SPEC}
    rec = run_episode(short_setup, choice.label, 3, 0.0, agent_kwargs=choice.kwargs)
    assert rec["status"] == "completed", rec["reason"]
    assert rec["agent"] == choice.label
    assert rec["agent_config"]["class"] == "fusionassurance.agents.oracle.OracleAgent"
    assert rec["agent_config"]["plugins"] == [{"role": "controller", "spec": CONTROLLER_SPEC,
                                               "file": str(CONTROLLER_FILE), "class": "WaypointController",
                                               "sha256": _sha(CONTROLLER_FILE)}]


def test_the_example_preset_drives_behind_the_oracle_and_names_the_record(short_setup):
    choice = resolve("oracle", controller=str(PRESET))
    assert (choice.label, choice.kwargs) == ("oracle+gentle_pid", {"preset": str(PRESET)})
    check_choice(choice)  # validated as a preset
    rec = run_episode(short_setup, choice.label, 3, 0.0, agent_kwargs=choice.kwargs, max_sim_s=6.0)
    assert rec["status"] == "stopped" and rec["route_completion"] > 5.0
    ctrl = rec["agent_config"]["config"]["controller"]["cfg"]
    assert ctrl["max_speed_mps"] == 6.0 and ctrl["corridor_headway_s"] == 1.5  # the file's settings
    assert "plugins" not in rec["agent_config"]  # a preset is data: its settings are the configuration
    # a registered oracle agent is a base too, with its keyword; a network agent takes 'controller'
    assert resolve("oracle-pid", controller=str(PRESET)).kwargs == {"preset": str(PRESET)}
    net = resolve("network", checkpoint="x.pt", controller=CONTROLLER_SPEC)
    assert (net.label, net.kwargs) == ("network+waypoint_controller.WaypointController",
                                       {"controller": CONTROLLER_SPEC, "checkpoint": "x.pt"})


def test_an_agent_named_as_its_records_name_it_is_the_base_with_that_controller():
    """``--agent BASE+PRESET`` (the label a record of ``--agent BASE --controller PRESET`` carries) resolves to
    the same choice, so one batch can drive an ablation's rows side by side."""
    named = resolve("oracle-mpc-pf+mpc_pf-no-acc_follow")
    assert named == resolve("oracle-mpc-pf", controller="mpc_pf-no-acc_follow")
    assert (named.label, named.kwargs) == ("oracle-mpc-pf+mpc_pf-no-acc_follow", {"preset": "mpc_pf-no-acc_follow"})
    check_choice(named)
    with pytest.raises(ConfigError, match="unknown controller switch 'nope'"):
        check_choice(resolve("oracle-mpc-pf+mpc_pf-no-nope"))
    with pytest.raises(ConfigError, match="unknown agent"):
        resolve("nobody+mpc_pf")


def test_a_user_controller_behind_the_planner_network(short_setup):
    from fusionassurance.core.command import Command
    from fusionassurance.running.episode import Episode

    agent = make_agent("network+waypoint_controller.WaypointController", controller=CONTROLLER_SPEC)
    assert type(agent.controller).__name__ == "WaypointController"
    assert [p["role"] for p in plugins.fingerprint(agent)] == ["controller"]
    with Episode(short_setup, 3, 0.0) as ep:  # one step of the whole pipeline: sensors, network, the user's step
        obs = ep.start()
        agent.reset(short_setup.route, 3)
        cmd = agent.act(obs)
    assert isinstance(cmd, Command) and agent.controller.debug_info()["v_plan"] >= 0.0


def test_an_agent_from_a_module(tmp_path, monkeypatch):
    _write(tmp_path / "my_pkg" / "__init__.py", "")
    mod = _write(tmp_path / "my_pkg" / "drivers.py", """
        from fusionassurance.agents.base import Agent
        from fusionassurance.core.command import Command

        class Still(Agent):
            def __init__(self, brake=-1.0):
                self.brake = brake

            def act(self, obs):
                return Command(self.brake, 0.0)
        """)
    monkeypatch.syspath_prepend(str(tmp_path))
    choice = resolve("my_pkg.drivers:Still")
    assert choice.label == "my_pkg.drivers.Still"
    agent = make_agent(choice.label, **choice.kwargs)
    cfg = agent_config(agent, choice.kwargs)
    assert cfg["plugins"][0]["file"] == str(mod.resolve()) and cfg["plugins"][0]["sha256"] == _sha(mod)
    assert cfg["config"] == {} and agent.act(None).accel == -1.0


# --------------------------------------------------------------- errors: one, naming the file
BAD_AGENTS = {
    "syntax": ("def act(self, obs)\n    return 1\n", "cannot be imported: SyntaxError", "line 1"),
    "raises on import": ("import math\nraise RuntimeError('no licence')\n", "RuntimeError: no licence", "line 2"),
    "missing import": ("import no_such_module_here\n", "ModuleNotFoundError", "line 1"),
    "no such class": ("from fusionassurance.agents.base import Agent\nclass Other(Agent):\n"
                      "    def act(self, obs):\n        pass\n", "no class 'Driver' in it; its agent classes: Other", None),
    "not an agent": ("class Driver:\n    def act(self, obs):\n        pass\n", "is not a fusionassurance.agents.base.Agent "
                                                                        "subclass", None),
    "no act": ("from fusionassurance.agents.base import Agent\nclass Driver(Agent):\n    pass\n",
               "'Driver' does not define act", None),
    "constructor raises": ("from fusionassurance.agents.base import Agent\nclass Driver(Agent):\n"
                           "    def __init__(self):\n        raise ValueError('needs a model file')\n"
                           "    def act(self, obs):\n        pass\n", "cannot be made: ValueError: needs a model file",
                           "line 4, in __init__"),
}


@pytest.mark.parametrize("case", sorted(BAD_AGENTS))
def test_a_plugin_agent_that_cannot_be_used_is_one_error_naming_its_file(tmp_path, case):
    text, what, where = BAD_AGENTS[case]
    path = _write(tmp_path / "bad_agent.py", text)
    with pytest.raises(ConfigError) as err:
        batch.validate([_spec()], f"{path}:Driver")
    msg = str(err.value)
    assert "bad_agent.py" in msg and what in msg, msg
    assert where is None or where in msg, msg
    assert "\n" not in msg


def test_plugin_specs_that_cannot_be_used_name_what_is_wrong(tmp_path):
    with pytest.raises(ConfigError, match="nowhere.py: no such plug-in file"):
        batch.validate([_spec()], f"{tmp_path}/nowhere.py:Driver")
    with pytest.raises(ConfigError, match="no module named 'no_such_pkg.mod'"):
        batch.validate([_spec()], "no_such_pkg.mod:Driver")
    # an Agent where a controller belongs, and the reverse
    with pytest.raises(ConfigError, match=r"cautious_agent.py: field 'CautiousAgent'.*not a "
                                          r"fusionassurance.control.base.Controller subclass"):
        batch.validate([_spec()], "oracle", controller=AGENT_SPEC)
    with pytest.raises(ConfigError, match="not a fusionassurance.agents.base.Agent subclass"):
        batch.validate([_spec()], CONTROLLER_SPEC)
    # --controller needs an agent with a controller to replace
    with pytest.raises(ConfigError, match="agent 'expert' has no controller to replace"):
        resolve("expert", controller=CONTROLLER_SPEC)
    with pytest.raises(ConfigError, match="is a plug-in agent: it brings its own controller"):
        resolve(AGENT_SPEC, controller=str(PRESET))
    with pytest.raises(ConfigError, match="no such controller preset"):
        batch.validate([_spec()], "oracle", controller=str(tmp_path / "nope.toml"))


def test_the_command_line_prints_one_line_for_a_broken_plugin_and_drives_nothing(cli, tmp_path):
    path = _write(tmp_path / "broken.py", "from fusionassurance.agents.base import Agent\n\nclass Driver(Agent)\n")
    out = tmp_path / "batch"
    proc = cli("evaluate", "--agent", f"{path}:Driver", "--routes", "town01_01", "--out", out)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: {path}: cannot be imported: SyntaxError")
    assert "(line 3)" in lines[0]
    assert not out.exists()


def test_wrong_return_types_fail_the_route_naming_the_plugin(tmp_path, short_setup):
    agent = _write(tmp_path / "tuple_agent.py", """
        from fusionassurance.agents.base import Agent

        class Tuple(Agent):
            def act(self, obs):
                return (1.0, 0.0)
        """)
    rec = run_episode(short_setup, "tuple_agent.Tuple", 3, 0.0, agent_kwargs={"plugin": f"{agent}:Tuple"},
                      max_sim_s=2.0)
    assert rec["status"] == "failed"
    assert rec["reason"] == f"TypeError: Tuple.act returned tuple, not a Command (plug-in {agent})"
    ctrl = _write(tmp_path / "tuple_controller.py", """
        from fusionassurance.control.base import Controller

        class Tuple(Controller):
            def step(self, plan, ego, dt_s=0.1):
                return (1.0, 0.0)
        """)
    rec = run_episode(short_setup, "oracle+tuple_controller.Tuple", 3, 0.0,
                      agent_kwargs={"preset": f"{ctrl}:Tuple"}, max_sim_s=2.0)
    assert rec["status"] == "failed"
    assert rec["reason"] == f"TypeError: Tuple.step returned tuple, not a Command (plug-in {ctrl})"


# ------------------------------------------------------- a raise mid-drive: that route's failed record
def test_a_plugin_that_raises_mid_drive_fails_that_route_and_the_others_are_driven(tmp_path):
    shutil.copy(AGENT_FILE, tmp_path / "cautious_agent.py")  # a plug-in may import the modules beside it
    flaky = _write(tmp_path / "flaky.py", """
        from cautious_agent import CautiousAgent


        class Flaky(CautiousAgent):
            def act(self, obs):
                if obs.route.spec.id == "bad" and obs.t >= 1.0:
                    raise ValueError(f"no plan on route {obs.route.spec.id}")
                return super().act(obs)
        """)
    specs = [_spec("bad"), _spec("good")]
    tasks = batch.plan_tasks(specs, f"{flaky}:Flaky", 1, None, tmp_path / "batch", traces=False)
    assert [t.agent for t in tasks] == ["flaky.Flaky", "flaky.Flaky"]
    lines: list[str] = []
    batch.run_local(tasks, workers=2, route_wall_s=120.0, progress=lines.append)
    recs = {t.spec.id: json.loads(Path(t.record_path).read_text()) for t in tasks}
    bad, good = recs["bad"], recs["good"]
    assert bad["status"] == "failed"
    assert bad["reason"] == f"ValueError: no plan on route bad ({flaky}, line 8, in act)"
    assert bad["error"].startswith(bad["reason"]) and "Traceback" in bad["error"]
    assert bad["sim_time_s"] == pytest.approx(1.0)
    assert good["status"] == "completed" and good["driving_score"] == 100.0
    assert any(bad["reason"] in l for l in lines), lines  # the progress line says why


# ------------------------------------------------ the configuration follows the code; --resume reruns it
def test_the_configuration_hash_follows_the_plugin_code_and_a_resume_drives_a_changed_one_again(tmp_path):
    a = tmp_path / "a" / "mine.py"
    a.parent.mkdir()
    shutil.copy(AGENT_FILE, a)
    out = tmp_path / "batch"
    spec = _spec()
    tasks = batch.plan_tasks([spec], f"{a}:CautiousAgent", 1, None, out, traces=False)
    rec = batch.execute(tasks[0])
    assert rec["status"] == "completed", rec["reason"]
    write_json_atomic(Path(tasks[0].record_path), rec)
    assert batch.to_run(tasks) == []  # finished, same code
    # the same file in another folder (another clone) is the same configuration
    b = tmp_path / "b" / "mine.py"
    b.parent.mkdir()
    shutil.copy(AGENT_FILE, b)
    moved = batch.plan_tasks([spec], f"{b}:CautiousAgent", 1, None, out, traces=False)
    assert moved[0].record_path == tasks[0].record_path and batch.to_run(moved) == []
    # a change to the code is another configuration: the resume drives it again
    a.write_text(a.read_text().replace("cruise_mps: float = 7.0", "cruise_mps: float = 7.5"))
    cfg_now = agent_config(make_agent(tasks[0].agent, **tasks[0].agent_kwargs), tasks[0].agent_kwargs)
    assert cfg_now["plugins"][0]["sha256"] == _sha(a) != rec["agent_config"]["plugins"][0]["sha256"]
    assert config_hash(cfg_now) != rec["agent_config_hash"] and resume_key(cfg_now) != resume_key(rec["agent_config"])
    assert batch.record_state(tasks[0], batch.agent_config_hashes(tasks)[0]) == "agent_config"
    assert batch.to_run(tasks) == tasks
    # a change of a comment only is still another file: driven again too (the hash is of the bytes)
    a.write_text(a.read_text().replace("cruise_mps: float = 7.5", "cruise_mps: float = 7.0") + "# a comment\n")
    assert batch.to_run(tasks) == tasks


def test_shipped_agents_keep_their_configuration(short_setup):
    """No plug-in, no change: a shipped agent's configuration has no 'plugins' and its resume key is what
    the records of before plug-ins carry (they are kept by a resume)."""
    agent = make_agent("oracle-pid")
    cfg = agent_config(agent, {})
    assert "plugins" not in cfg and plugins.fingerprint(agent) == []
    assert cfg["class"] == "fusionassurance.agents.oracle.OracleAgent"
    # a record of the one-line class the row had before it became a composition keeps its key
    retired = {**cfg, "class": "fusionassurance.agents.oracle.OraclePidAgent"}
    assert resume_key(retired) == resume_key(cfg)
    assert resume_key({**cfg, "class": "fusionassurance.agents.oracle.SomethingElse"}) != resume_key(cfg)


def test_the_documented_examples_are_the_tested_ones():
    """docs/plugins.md names every example and each spec it names loads as what it says it is."""
    import re

    text = (REPO_ROOT / "docs" / "plugins.md").read_text()
    specs = set(re.findall(r"docs/examples/[a-z_]+\.py:[A-Za-z]+", text))
    assert specs == {"docs/examples/cautious_agent.py:CautiousAgent",
                     "docs/examples/waypoint_controller.py:WaypointController"}
    assert {p.name for p in EXAMPLES.iterdir() if p.suffix in (".py", ".toml")} == {
        "cautious_agent.py", "waypoint_controller.py", "gentle_pid.toml"}
    assert "docs/examples/gentle_pid.toml" in text
    for spec in specs:
        role = "controller" if "controller" in spec else "agent"
        cls, info = plugins.load_class(str(REPO_ROOT / spec), role)
        assert cls.__doc__ and info.sha256 == _sha(REPO_ROOT / spec.split(":")[0])
