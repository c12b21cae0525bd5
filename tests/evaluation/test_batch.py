"""The batch runner: one spawned process per (route, seed); a crash, a hang or
an error in one route is that route's record, the others' records are kept."""

from __future__ import annotations

import dataclasses
import json
import time
from pathlib import Path

import pytest

import batch_test_agents
from fusionassurance.errors import ConfigError
from fusionassurance.evaluation import batch
from fusionassurance.world.route import parse_route


def _spec(route_id: str, **extra):
    base = parse_route({"id": route_id, "town": "town01", "via_edges": ["sw_s", "s_c"], "depart_pos_m": 120.0,
                        "density": 0.0, "seed": 4, **extra}, f"<{route_id}>")
    return batch_test_agents.WorkerSpec(**{f.name: getattr(base, f.name) for f in dataclasses.fields(base)})


def test_seeds_and_task_plan(tmp_path):
    spec = _spec("a")
    assert batch.seeds_for(spec, 3) == [4, 1004, 2004]
    tasks = batch.plan_tasks([spec, _spec("b")], "expert", 2, 0.5, tmp_path)
    assert [(t.spec.id, t.seed, t.repetition) for t in tasks] == [("a", 4, 0), ("a", 1004, 1), ("b", 4, 0),
                                                                  ("b", 1004, 1)]
    assert tasks[1].record_path == str(tmp_path / "records" / "a__expert__s1004.json")
    assert tasks[1].trace_path == str(tmp_path / "traces" / "a__expert__s1004.parquet")
    assert all(t.density == 0.5 for t in tasks)
    assert all(t.trace_path is None for t in batch.plan_tasks([spec], "expert", 1, None, tmp_path, traces=False))
    assert not batch.expected_complete(tasks)


def test_validate_rejects_unknown_agent_and_bad_route():
    with pytest.raises(ConfigError, match="unknown agent 'nope'"):
        batch.validate([_spec("a")], "nope")
    bad = dataclasses.replace(_spec("a"), via_edges=("sw_s", "zz"))
    with pytest.raises(ConfigError) as exc:
        batch.validate([bad], "expert")
    assert exc.value.field == "via_edges[1]"


def test_crash_and_hang_are_recorded_and_other_routes_kept(tmp_path):
    good, crash, hang = _spec("good"), _spec("crash"), _spec("hang")
    tasks = (batch.plan_tasks([good], "expert", 1, None, tmp_path, traces=False)
             + batch.plan_tasks([crash], "test_crasher", 1, None, tmp_path, traces=False)
             + batch.plan_tasks([hang], "test_hanger", 1, None, tmp_path, traces=False))
    lines: list[str] = []
    t0 = time.monotonic()
    # the good route takes ~1 s of wall time (spawn + import + 25 s of simulation at density 0)
    batch.run_local(tasks, workers=3, route_wall_s=6.0, progress=lines.append)
    wall = time.monotonic() - t0
    assert batch.expected_complete(tasks)
    recs = {json.loads(Path(t.record_path).read_text())["route_id"]: json.loads(Path(t.record_path).read_text())
            for t in tasks}
    assert recs["good"]["outcome"] == "completed" and recs["good"]["route_completion"] == 100.0
    assert recs["crash"]["outcome"] == "error"
    assert recs["crash"]["error"] == "worker process died (exit code 7)"
    assert recs["crash"]["agent"] == "test_crasher" and recs["crash"]["route_completion"] == 0.0
    assert recs["hang"]["outcome"] == "error"
    assert recs["hang"]["error"] == "killed after 6 s wall time"
    assert 6.0 <= wall < 60.0
    assert len(lines) == 3 and any("crash seed 4: error" in l for l in lines)


def test_error_record_town_matches_episode_record_town(tmp_path):
    from fusionassurance.world.town import town_for_net

    net = tmp_path / "mynet.net.xml"
    net.write_text("<net/>")
    spec = dataclasses.replace(_spec("u"), town=None, net=str(net))
    task = batch.plan_tasks([spec], "expert", 1, None, tmp_path)[0]
    assert batch._error_record(task, "boom")["town"] == town_for_net(net, 1000.0).name == "mynet"
