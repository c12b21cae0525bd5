"""runner.py stress: one batch per density and its table; and the MPC's
cost stays flat as actors grow beyond the obstacle slots it considers."""

from __future__ import annotations

import json
import time

import numpy as np
import pytest

from fusionassurance.control.base import EgoMeasurement
from fusionassurance.control.factory import make_controller
from fusionassurance.experiments.stress import run_stress, write_stress
from fusionassurance.control.potential_field import ObstacleParam
from fusionassurance.core.planner_output import Obstacle, PlannerOutput, encode_obstacles
from fusionassurance.world.route import parse_route


def _plan(n_obstacles: int, rng) -> PlannerOutput:
    """Straight waypoints at 5 m/s and n obstacles scattered over the BEV map
    (some near the path, all inside the map)."""
    wp = np.stack([np.arange(1, 11) * 2.5, np.zeros(10)], axis=1)
    obs = [Obstacle(float(rng.uniform(4.0, 19.0)), float(rng.uniform(-9.0, 9.0)), float(rng.uniform(-3, 3)),
                    4.5, 1.9, float(rng.uniform(0, 3)), 1.0, "vehicle") for _ in range(n_obstacles)]
    return PlannerOutput(waypoints_m=wp, bev=encode_obstacles(obs), p_red_light=0.0, p_stop_sign=0.0,
                         p_junction=0.0)


def _solve_stats(n_obstacles: int, steps: int = 40) -> tuple[float, float, int]:
    rng = np.random.default_rng(n_obstacles)
    ctrl = make_controller("mpc_pf")
    ctrl.reset()
    times, in_field, seen = [], [], []
    solve = ctrl.problem.solve

    def spy(x0, u_prev, xref, weights, rows, front, **kw):  # what the solver is given
        in_field.append(int((rows[:, ObstacleParam.GAIN] > 0).sum()))
        assert rows.shape[0] == ctrl.cfg.potential_field.max_obstacles
        return solve(x0, u_prev, xref, weights, rows, front, **kw)

    ctrl.problem.solve = spy
    for _ in range(steps):
        ctrl.step(_plan(n_obstacles, rng), EgoMeasurement(0.0, 0.0, 0.0, 5.0, 0.0, 0.0))
        d = ctrl.debug_info()
        times.append(d["solve_ms"])
        seen.append(d["obstacles"])
    return float(np.median(times)), float(np.mean(seen)), int(max(in_field))


def test_mpc_problem_does_not_grow_with_actors_beyond_its_slots():
    ctrl = make_controller("mpc_pf")
    slots = ctrl.cfg.potential_field.max_obstacles
    _solve_stats(slots, steps=5)  # warm: generated code loaded
    t_full, _, field_full = _solve_stats(slots)
    t_many, seen_many, field_many = _solve_stats(10 * slots)
    # the solver never holds more obstacles than its slots, however many the map holds
    assert field_full <= slots and field_many <= slots
    assert seen_many > slots, "the map must hold more obstacles than the solver has slots"
    # the solve time itself is measured by `runner.py stress` (MPC solve per density), not asserted here:
    # a timed assertion fails on a loaded machine (brief: targets are benchmarks, never timed tests)
    print(f"solve median: {slots} obstacles {t_full:.3f} ms, {10 * slots} obstacles {t_many:.3f} ms "
          f"(mean {seen_many:.0f} in the map)")


def test_stress_runs_one_batch_per_density_and_writes_the_table(tmp_path):
    spec = parse_route({"id": "stress_t", "town": "town01", "via_edges": ["sw_s"], "density": 1.0, "seed": 3,
                        "arrival_margin_m": 120.0}, "stress_t.toml")
    data = run_stress([spec], ["expert"], [0.5, 3.0], tmp_path, workers=1)
    rows = {r["density"]: r for r in data["rows"]}
    assert set(rows) == {0.5, 3.0}
    for r in rows.values():
        assert r["n"] == 1 and r["sumo_ms_per_step"] > 0 and r["agent_ms_per_agent_step"] > 0
    assert rows[3.0]["actors_mean"] > rows[0.5]["actors_mean"], "more traffic must be seen at density 3"
    assert (tmp_path / "d0.5" / "records").is_dir() and (tmp_path / "d3" / "records").is_dir()
    md = (tmp_path / "stress.md").read_text()
    assert "| expert | 0.5 | 1 |" in md and "| expert | 3 | 1 |" in md
    assert (tmp_path / "stress.png").stat().st_size > 10_000
    assert json.loads((tmp_path / "stress.json").read_text())["densities"] == [0.5, 3.0]
    # rebuilt from the records alone (resume writes the same table)
    again = write_stress(tmp_path, ["expert"], [0.5, 3.0])
    assert [r["driving_score"] for r in again["rows"]] == [r["driving_score"] for r in data["rows"]]
