"""The Python API (issue 30 item 2): ``from fusionassurance import evaluate, load_routes, make_world``.
``evaluate`` writes the batch folder the command line writes (and continues it), ``make_world`` is the
evaluation's own loop, step by step, and ``import fusionassurance`` stays cheap. Real SUMO, density 0."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

import fusionassurance
from fusionassurance import evaluate, load_routes, make_world
from fusionassurance.agents.base import Agent
from fusionassurance.agents.expert import ExpertAgent
from fusionassurance.api import agent_spec, route_specs
from fusionassurance.core.command import Command
from fusionassurance.core.errors import ConfigError

REPO_ROOT = Path(fusionassurance.__file__).resolve().parents[1]
AGENT_REL = "docs/examples/cautious_agent.py:CautiousAgent"
SHORT = """id = "short"
town = "town01"
via_edges = ["sw_s", "s_c"]
depart_pos_m = 120.0
density = 0.0
seed = 3
"""
#: record fields that measure the machine or the call, not the drive
MACHINE = {"wall_time_s", "wall_split_s", "versions", "agent_config", "agent_config_hash"}


class Braker(Agent):
    """A top-level agent class of an importable module: its spec is 'module:Class'."""

    def act(self, obs):
        return Command(-1.0, 0.0)


@pytest.fixture(scope="module")
def scenarios(tmp_path_factory):
    d = tmp_path_factory.mktemp("routes")
    (d / "short.toml").write_text(SHORT)
    return d


def test_import_is_cheap_and_the_api_is_lazy():
    code = ("import sys, json, fusionassurance; a = set(sys.modules); "
            "from fusionassurance import evaluate, load_routes, make_world; b = set(sys.modules); "
            "print(json.dumps({'import': sorted(m for m in a if m.split('.')[0] in "
            "('torch', 'libsumo', 'traci', 'numpy', 'gymnasium', 'pandas')), "
            "'api': sorted(m for m in b if m.split('.')[0] in ('torch', 'libsumo', 'traci', 'gymnasium'))}))")
    proc = subprocess.run([sys.executable, "-c", code], cwd=REPO_ROOT, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    loaded = json.loads(proc.stdout)
    assert loaded == {"import": [], "api": []}


def test_agent_specs_from_names_classes_and_instances():
    assert agent_spec("expert") == "expert" and agent_spec(AGENT_REL) == AGENT_REL
    assert agent_spec(Braker) == f"{__name__}:Braker"
    assert agent_spec(ExpertAgent) == "fusionassurance.agents.expert:ExpertAgent"
    with pytest.raises(ConfigError, match="an Agent instance .* cannot be sent to the worker processes"):
        agent_spec(ExpertAgent())

    class Local(Agent):
        def act(self, obs):
            return Command(0.0, 0.0)

    with pytest.raises(ConfigError, match="not defined at the top level"):
        agent_spec(Local)
    with pytest.raises(ConfigError, match="expected an agent name"):
        agent_spec(3)


def test_route_specs_take_ids_towns_files_and_specs(scenarios):
    routes = load_routes()
    assert len(routes) == 42 and [s.id for s in route_specs("town01_01")] == ["town01_01"]
    assert [s.id for s in route_specs(["town01_01", "town02_01"])] == ["town01_01", "town02_01"]
    assert {s.town for s in route_specs("town03")} == {"town03"}
    assert route_specs(routes[0]) == [routes[0]] and route_specs(routes[:2]) == routes[:2]
    assert [s.id for s in route_specs(scenarios / "short.toml")] == ["short"]
    assert [s.id for s in route_specs("all", scenarios)] == ["short"]
    with pytest.raises(ConfigError, match="unknown route or town 'nowhere'"):
        route_specs("nowhere")


def test_evaluate_writes_the_folder_the_command_line_writes_and_continues_its_batches(scenarios, tmp_path, cli):
    by_cli, by_api = tmp_path / "cli", tmp_path / "api"
    proc = cli("evaluate", "--agent", f"expert,{AGENT_REL}", "--scenarios", scenarios, "--routes", "all",
               "--out", by_cli, "--workers", "2", "--no-traces", timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    from fusionassurance.agents import plugins

    cautious = plugins.load_class(str(REPO_ROOT / AGENT_REL), "agent")[0]  # the class, as a user holds it
    lines: list[str] = []
    summary = evaluate(agent=["expert", cautious], routes="all", scenarios=scenarios, out=by_api, workers=2,
                       traces=False, progress=lines.append)
    assert summary == json.loads((by_api / "summary.json").read_text())
    names = sorted(p.name for p in (by_cli / "records").glob("*.json"))
    assert names == ["short__cautious_agent.CautiousAgent__s3.json", "short__expert__s3.json"]
    assert sorted(p.name for p in (by_api / "records").glob("*.json")) == names
    for name in names:
        a = json.loads((by_cli / "records" / name).read_text())
        b = json.loads((by_api / "records" / name).read_text())
        assert {k: v for k, v in a.items() if k not in MACHINE} == {k: v for k, v in b.items() if k not in MACHINE}
        assert a["status"] == "completed" and a["trace_sha256"] == b["trace_sha256"]
    assert sorted(p.name for p in by_cli.iterdir()) == sorted(p.name for p in by_api.iterdir())
    for folder in (by_cli, by_api):
        assert {"config.json", "runs.jsonl", "summary.md", "summary.csv", "summary.json"} <= {p.name for p in
                                                                                          folder.iterdir()}
    cfg = json.loads((by_api / "config.json").read_text())
    assert cfg["command"][0] == "fusionassurance.evaluate" and cfg["tasks"] == json.loads(
        (by_cli / "config.json").read_text())["tasks"]
    assert [json.loads(l)["event"] for l in (by_api / "runs.jsonl").read_text().splitlines()] == ["start", "end"]
    # the API continues the command line's batch: the same plug-in (its class here, a path there) is finished
    with pytest.raises(ConfigError, match="already holds 2 record"):
        evaluate(agent=["expert", cautious], routes="all", scenarios=scenarios, out=by_cli, traces=False)
    again: list[str] = []
    evaluate(agent=["expert", cautious], routes="all", scenarios=scenarios, out=by_cli, traces=False, resume=True,
             progress=again.append)
    assert any("2 record(s) finished already; running 0" in line for line in again), again


def test_evaluate_stops_on_bad_input_before_driving(tmp_path):
    with pytest.raises(ConfigError, match="unknown agent 'nope'"):
        evaluate(agent="nope", routes="town01_01", out=tmp_path / "x")
    with pytest.raises(ConfigError, match="no agent given"):
        evaluate(agent=[], routes="town01_01", out=tmp_path / "x")
    assert not (tmp_path / "x").exists()


def test_make_world_is_the_evaluation_loop_step_by_step(scenarios, tmp_path):
    from fusionassurance.running.episode import run_episode, setup_route

    spec = route_specs(scenarios / "short.toml")[0]
    expert = ExpertAgent()
    expert.reset(None, 3)
    rc = []
    with make_world(spec, seed=3) as world:
        assert world.score()["status"] is None and world.t == pytest.approx(0.1)
        while not world.done:
            world.step(expert.act(world.observe()))
            rc.append(world.score()["route_completion"])
        score = world.score()
        trace = world.trace()
    assert score["status"] == "completed" and score["driving_score"] == 100.0 and score["infractions"] == []
    assert rc[10] < rc[len(rc) // 2] < rc[-1] == 100.0  # the score so far, as it grows
    with pytest.raises(RuntimeError, match="not running"):
        world.step(Command(0.0, 0.0))
    rec = run_episode(setup_route(spec), "expert", 3, trace_path=tmp_path / "t.parquet")
    from fusionassurance.running.episode import trace_digest

    assert rec["status"] == "completed" and trace_digest(trace) == rec["trace_sha256"]
    # a route id and max_sim_s: cut short, as the evaluation cuts it
    with make_world("town01_01", seed=5, density=0.0, max_sim_s=1.0) as w:
        while not w.done:
            w.step(Command(1.0, 0.0))
        assert w.score()["status"] == "stopped" and w.t == pytest.approx(1.0)
