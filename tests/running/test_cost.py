"""A batch's expected cost, from the records on disk: per task, the agent's
own time on the route, else its factor times the route's simulated time,
else the median factor, else a default; longest first; described in words."""

from __future__ import annotations

import json
from types import SimpleNamespace

import pytest

from fusionassurance.running import cost


def _rec(folder, agent, route, wall, sim, seed=1, **kw):
    (folder / "records").mkdir(parents=True, exist_ok=True)
    (folder / "records" / f"{route}__{agent}__s{seed}.json").write_text(json.dumps(
        {"agent": agent, "route_id": route, "wall_time_s": wall, "sim_time_s": sim, "error": None, **kw}))


def _task(agent, route):
    return SimpleNamespace(agent=agent, spec=SimpleNamespace(id=route))


def test_estimates_fall_back_in_order(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    _rec(a, "fast", "r1", 10.0, 100.0)
    _rec(a, "fast", "r1", 30.0, 100.0, seed=2)
    _rec(b, "fast", "r2", 20.0, 200.0)
    _rec(b, "slow", "r1", 90.0, 300.0)
    _rec(b, "slow", "r3", 0.0, 0.0, error="worker process died")  # a failed record measures nothing
    t = cost.cost_table([a, b])
    assert t.records == 4
    assert t.estimate("fast", "r1") == 20.0  # the median of its two drives of r1
    assert t.source("fast", "r1") == "records"
    # fast: 60 s wall over 400 s simulated; r2's median simulated time is 200 s (only fast drove it)
    assert t.estimate("slow", "r2") == pytest.approx(0.3 * 200.0)
    assert t.source("slow", "r2") == "factor"
    # an agent without records: the median of the agents' factors (0.15 and 0.3) times r1's median 100 s
    assert t.estimate("new", "r1") == pytest.approx(0.225 * 100.0)
    assert t.source("new", "r1") == "median factor"
    assert t.estimate("fast", "r9") == cost.DEFAULT_ROUTE_WALL_S and t.source("fast", "r9") == "default"
    tasks = [_task("fast", "r1"), _task("slow", "r1"), _task("fast", "r9")]
    costs = cost.estimates(tasks, t)
    assert costs == [20.0, 90.0, 120.0]
    ordered, oc = cost.longest_first(tasks, costs)
    assert [x.spec.id + x.agent for x in ordered] == ["r9fast", "r1slow", "r1fast"] and oc == [120.0, 90.0, 20.0]


def test_describe_bounds_the_wall_time_by_the_longest_task():
    assert cost.describe([3600.0, 3600.0, 1800.0, 1800.0], 2) == (
        "4 run(s), about 3.0 worker-hour(s) from the records' wall times, about 1h30m on 2 worker(s)")
    assert cost.describe([7200.0, 60.0], 4).endswith("about 2h00m on 4 worker(s)")


def test_committed_results_give_every_benchmark_route_an_estimate():
    from fusionassurance.core.paths import ROUTES_DIR
    from fusionassurance.world.route import load_routes

    t = cost.cost_table()
    routes = [s.id for s in load_routes(ROUTES_DIR)]
    assert len(routes) == 42
    assert all(t.source("fusionassurance", r) == "records" for r in routes)
    assert all(t.source("expert", r) == "records" for r in routes)
    # the network agent costs more than the expert on every route (sensors and inference)
    assert sum(t.estimate("fusionassurance", r) for r in routes) > sum(t.estimate("expert", r) for r in routes)


def test_row_costs_cheapest_first(tmp_path):
    a = tmp_path / "a"
    _rec(a, "fast", "r1", 10.0, 100.0)
    _rec(a, "slow", "r1", 90.0, 100.0)
    t = cost.cost_table([a])
    tasks = [_task("slow", "r1"), _task("slow", "r2"), _task("fast", "r1")]
    rows = cost.row_costs(tasks, t)
    assert [r["agent"] for r in rows] == ["fast", "slow"]
    # slow: 90 s on r1 from its record, 120 s on r2 (no record drove r2: the default)
    assert rows[1] == {"agent": "slow", "runs": 2, "wall_s": 210.0, "from_records": 1, "worker_hours": 0.06,
                       "s_per_run": 105.0}
    md = cost.format_row_costs(rows, 2)
    assert "| slow | 2 | 0.06 | 105 | 1 of 2 |" in md and "| all | 3 | 0.06 | | |" in md


def test_paper_estimate_drives_nothing(cli, tmp_path):
    p = cli("paper", "--seeds", "2", "--routes", "town01_01", "--estimate", "--out", tmp_path / "p")
    assert p.returncode == 0, p.stderr
    assert "| fusionassurance | 2 |" in p.stdout and "| expert | 2 |" in p.stdout
    assert not (tmp_path / "p").exists()
