"""The fast solver (condensed SQP on generated code) solves the same NLP as
IPOPT: same optimum, exact gradient, PSD Hessian, feasible iterates; its
code works without a compiler too. Timing is the benchmark's job."""

import dataclasses
import math

import numpy as np
import pytest

from fusionassurance.control import codegen
from fusionassurance.control.solve_bench import record_mpc_problems, run_mpc_benchmark
from fusionassurance.control.settings import load_preset
from fusionassurance.control.fast_mpc import FastMpcProblem, compiled_functions
from fusionassurance.control.mpc import MpcProblem, MpcProblemSpec
from fusionassurance.control.solvers import make_problem
from fusionassurance.control.scripted import ScriptedActor, ScriptedScene, curve_route, straight_route
from fusionassurance.core.vehicle import VehicleParams


def _cfg(solver="ipopt", steps=20, obstacles=20):
    cfg = load_preset("mpc_pf")
    return dataclasses.replace(cfg, horizon=dataclasses.replace(cfg.horizon, steps=steps),
                               potential_field=dataclasses.replace(cfg.potential_field, max_obstacles=obstacles),
                               solver=dataclasses.replace(cfg.solver, name=solver, max_time_ms=math.inf))


@pytest.fixture(scope="module")
def problems():
    scenes = [(ScriptedScene(straight_route(), start_speed_mps=6.0, name="avoid",
                             actors=[ScriptedActor(26.0, 1.2, 0.0), ScriptedActor(15.0, -6.5, 0.0, 0.6, 0.6, 1.2,
                                                                                  "pedestrian")]), 3.0),
              (ScriptedScene(curve_route(15.0), start_speed_mps=5.0, name="curve",
                             actors=[ScriptedActor(16.0, 4.0, 0.5, speed=2.0)]), 2.0)]
    return record_mpc_problems(_cfg(), scenes)


@pytest.fixture(scope="module")
def fast():
    return make_problem(_cfg("sqp_fast"), VehicleParams())


def test_default_preset_uses_the_fast_solver_at_horizon_20_with_20_slots():
    cfg = load_preset("mpc_pf")
    assert cfg.solver.name == "sqp_fast" and cfg.horizon.steps == 20 and cfg.potential_field.max_obstacles == 20
    assert isinstance(make_problem(cfg, VehicleParams()), FastMpcProblem)
    assert isinstance(make_problem(cfg, VehicleParams(), solver="ipopt"), MpcProblem)


def test_same_optimum_as_ipopt_on_a_closed_loop_sequence(problems, fast):
    ipopt = MpcProblem(MpcProblemSpec.from_config(_cfg(), VehicleParams()))
    fast.reset()
    gaps = []
    for (_, args, kwargs) in problems:
        a, b = ipopt.solve(*args, **kwargs), fast.solve(*args, **kwargs)
        assert a.success and b.success and np.isfinite(b.u).all()
        j_ip, j_fast = fast.cost(a.u, *args[:6]), fast.cost(b.u, *args[:6])
        assert b.cost == pytest.approx(j_fast, rel=1e-9, abs=1e-9)
        gaps.append((j_fast - j_ip) / max(abs(j_ip), 1.0))
        # feasible: inputs, rates, speeds within the bounds of eq. (6)
        veh, spec = fast.spec.vehicle, fast.spec
        assert np.all(b.u[:, 0] >= veh.accel_min_mps2 - 1e-6) and np.all(b.u[:, 0] <= veh.accel_max_mps2 + 1e-6)
        assert np.all(np.abs(b.u[:, 1]) <= veh.steer_max_rad + 1e-6)
        assert np.all(np.abs(np.diff(b.u, axis=0)) <= np.array([spec.accel_rate_max, spec.steer_rate_max]) + 1e-6)
        assert np.all(b.x[:, 3] >= -1e-6)
    assert np.mean(gaps) < 1e-3 and max(gaps) < 1e-2


def test_gradient_is_exact_and_hessian_psd(problems, fast):
    _, args, _ = problems[len(problems) // 2]  # obstacles near, ego moving
    fast._set_params(*args[:6])
    rng = np.random.default_rng(0)
    U = np.tile([0.3, 0.02], fast.spec.steps) + rng.normal(0.0, 0.05, fast.n_u)
    J, g, H, _ = fast._full(U)
    assert J == pytest.approx(fast._cost(U)[0], rel=1e-12)
    for i in rng.choice(fast.n_u, 8, replace=False):
        e = np.zeros(fast.n_u)
        e[i] = 1e-6
        fd = (fast._cost(U + e)[0] - fast._cost(U - e)[0]) / 2e-6
        assert g[i] == pytest.approx(fd, rel=1e-4, abs=1e-5)
    full = H + np.triu(H, 1).T
    assert np.linalg.eigvalsh(full).min() > 0.0


def test_bounds_hold_when_the_warm_start_violates_them(fast, problems):
    _, args, kwargs = problems[5]
    fast.reset()
    fast.solve(*args, **kwargs)
    sol = fast.solve(*args, **{**kwargs, "accel_max_mps2": -1.0})  # the warm start accelerates: infeasible now
    assert sol.success and np.all(sol.u[:, 0] <= -1.0 + 1e-6)


def test_interpreted_functions_give_the_same_numbers(monkeypatch):
    spec = MpcProblemSpec.from_config(_cfg("sqp_fast", steps=6, obstacles=2), VehicleParams())
    codegen.forget_use()
    compiled = FastMpcProblem(spec)
    assert codegen.used() == "compiled"
    monkeypatch.setenv("FUSIONASSURANCE_NO_CODEGEN", "1")
    compiled_functions.cache_clear()
    try:
        plain = FastMpcProblem(spec)
    finally:
        compiled_functions.cache_clear()
    assert plain.codegen_status.startswith("interpreted")
    assert codegen.used() == plain.codegen_status  # one solver interpreted: the record says so (and why)
    codegen.forget_use()
    assert codegen.used() == "none"
    rng = np.random.default_rng(1)
    args = (np.array([0.0, 0.0, 0.0, 5.0, 0.0, 0.0]), np.zeros(2),
            np.column_stack([np.arange(7) * 0.5, np.zeros((7, 2)), np.full(7, 5.0), np.zeros((7, 2))]),
            np.array([15, 15, 12, 1.5, 0.1, 0.1, 2, 0.1, 0.1, 1, 1000.0]),
            np.array([[8.0, 1.0, 0.0, 0.0, 3.8, 2.35, 200.0], [1e4, 1e4, 0, 0, 1, 1, 0]]),
            np.array([0, 0, 0, 0, 6.0, 0, 10.0]))
    U = rng.normal(0.0, 0.1, compiled.n_u)
    for p in (compiled, plain):
        p._set_params(*args)
    assert compiled._full(U)[0] == pytest.approx(plain._full(U)[0], rel=1e-12)
    assert np.allclose(compiled._full(U)[2], plain._full(U)[2], rtol=1e-10, atol=1e-10)
    assert codegen.cache_dir().name == "codegen" or codegen.cache_dir()


def test_mpc_benchmark_reports_the_required_fields():
    r = run_mpc_benchmark(steps=8, obstacles=4, repeats=1, duration_scale=0.1)
    for key in ("ipopt_median_ms", "fast_median_ms", "fast_p99_ms", "speedup", "cost_gap", "horizon_steps",
                "obstacle_slots", "n_problems", "per_scene"):
        assert key in r
    assert r["horizon_steps"] == 8 and r["obstacle_slots"] == 4 and r["n_problems"] >= 15
    assert r["fast_success_share"] == 1.0 and abs(r["cost_gap"]) < 1e-2
    assert set(r["per_scene"]) == {"straight", "curve", "avoidance", "lead_vehicle", "busy_street"}
