"""Solve-time benchmark of every controller preset on scripted scenes
(straight road, curve, obstacles), closed loop on the plant of eq. (1).

``run_benchmark(n_steps=200, seed=0)`` returns, per preset, the wall time of
``Controller.step`` (median, p95, max in ms) over ``n_steps`` agent steps
split across the scenes, plus the MPC solver's own time. This is a
benchmark, not a test; ``runner.py bench controller --json`` prints it."""

from __future__ import annotations

import dataclasses
import math
import platform
import time

import numpy as np

from ..core.vehicle import StateIndex, VehicleParams, step_numpy
from .base import CONTROL_DT_S, EgoMeasurement
from .settings import available_presets, load_preset
from .factory import make_controller
from .scripted import ScriptedActor, ScriptedScene, curve_route, ideal_plan, run_closed_loop, straight_route


def benchmark_scenes(seed: int = 0) -> list[ScriptedScene]:
    """Straight road, a 20 m-radius curve, a straight road with a parked car
    half in the lane, a slower leader and a crossing pedestrian; the
    obstacles' positions are jittered by ``seed``."""
    rng = np.random.default_rng(seed)
    j = lambda s: float(rng.normal(0.0, s))  # noqa: E731
    return [
        ScriptedScene(straight_route(), start_speed_mps=5.0, name="straight"),
        ScriptedScene(curve_route(20.0), start_speed_mps=5.0, name="curve"),
        ScriptedScene(straight_route(), start_speed_mps=6.0, name="obstacles",
                      actors=[ScriptedActor(25.0 + j(1.0), 1.3 + j(0.1), 0.0),
                              ScriptedActor(12.0 + j(1.0), 3.4, 0.0, speed=6.0),
                              ScriptedActor(30.0 + j(1.0), -6.0, math.pi / 2, 0.6, 0.6, 1.2, "pedestrian"),
                              ScriptedActor(40.0 + j(1.0), 0.0, 0.0, speed=3.0)]),
    ]


def _stats(ms: list[float]) -> dict:
    a = np.asarray(ms, dtype=np.float64)
    if a.size == 0:
        return {"n": 0, "median_ms": float("nan"), "p95_ms": float("nan"), "max_ms": float("nan")}
    return {"n": int(a.size), "median_ms": float(np.median(a)), "p95_ms": float(np.percentile(a, 95)),
            "max_ms": float(a.max())}


def run_benchmark(n_steps: int = 200, seed: int = 0, presets: list[str] | None = None) -> dict:
    """Per-preset step-time statistics [ms] over ``n_steps`` closed-loop steps."""
    scenes = benchmark_scenes(seed)
    per_scene = max(1, n_steps // len(scenes))
    out: dict = {"n_steps": per_scene * len(scenes), "seed": seed, "control_dt_s": CONTROL_DT_S,
                 "machine": platform.processor() or platform.machine(), "controllers": {}}
    for name in presets or available_presets():
        ctrl = make_controller(name)
        step_ms: list[float] = []
        solver_ms: list[float] = []
        for scene in scenes:
            ctrl.reset()
            pose = scene.start_pose
            x = np.array([pose.x, pose.y, pose.yaw, scene.start_speed_mps, 0.0, 0.0])
            for k in range(per_scene):
                ego = EgoMeasurement(*x[[StateIndex.PX, StateIndex.PY, StateIndex.PHI, StateIndex.VX,
                                         StateIndex.VY, StateIndex.OMEGA]])
                plan = ideal_plan(scene, ego.pose, k * CONTROL_DT_S)
                t0 = time.perf_counter()
                cmd = ctrl.step(plan, ego)
                step_ms.append(1e3 * (time.perf_counter() - t0))
                if "solve_ms" in ctrl.debug_info():
                    solver_ms.append(ctrl.debug_info()["solve_ms"])
                for _ in range(2):  # plant at 0.05 s, no actuator lag (timing only)
                    u = np.array([max(cmd.accel, -x[StateIndex.VX] / 0.05), cmd.steer])
                    x = step_numpy(x, u, 0.05, ctrl.vehicle)
                    x[StateIndex.VX] = max(0.0, x[StateIndex.VX])
        entry = {"step": _stats(step_ms)}
        if solver_ms:
            entry["solver"] = _stats(solver_ms)
        out["controllers"][name] = entry
    return out




# ------------------------------------------------------------ MPC solvers
def mpc_benchmark_scenes(seed: int = 0) -> list[tuple[ScriptedScene, float]]:
    """(scene, duration [s]) for the solver benchmark: straight road, a
    20 m-radius curve, a parked car half in the lane (avoidance), a slower
    leader (following) and a busy street whose BEV map holds more objects
    than the solver has slots, so all of them are filled (parked cars on
    both kerbs, a crowd on both pavements, oncoming traffic, a cyclist).
    Positions jittered by ``seed``."""
    rng = np.random.default_rng(seed)
    j = lambda s: float(rng.normal(0.0, s))  # noqa: E731
    busy = []
    for k in range(12):  # parked cars, both kerbs
        busy.append(ScriptedActor(6.0 + 7.0 * k + j(0.5), (4.2 if k % 2 else -4.2) + j(0.1), j(0.05)))
    for k in range(30):  # a crowd on both pavements, two files each, walking both ways
        for y in (-8.5, -6.5, 6.5, 8.5):
            busy.append(ScriptedActor(2.0 * k + j(0.3), y + j(0.2), 0.0 if y > 0 else math.pi, 0.6, 0.6,
                                      max(0.0, 1.2 + j(0.2)), "pedestrian"))
    for k in range(3):  # oncoming cars in the opposite lane
        busy.append(ScriptedActor(30.0 + 25.0 * k + j(1.0), 3.5, math.pi, speed=5.0))
    busy.append(ScriptedActor(20.0 + j(1.0), -1.0, 0.0, 1.8, 0.7, 4.0, "bicycle"))  # a cyclist ahead
    return [
        (ScriptedScene(straight_route(), start_speed_mps=5.0, name="straight"), 6.0),
        (ScriptedScene(curve_route(20.0), start_speed_mps=5.0, name="curve"), 8.0),
        (ScriptedScene(straight_route(), start_speed_mps=6.0, name="avoidance",
                       actors=[ScriptedActor(28.0 + j(1.0), 1.2 + j(0.1), 0.0)]), 8.0),
        (ScriptedScene(straight_route(200.0), start_speed_mps=6.0, name="lead_vehicle",
                       actors=[ScriptedActor(20.0 + j(1.0), 0.0, 0.0, speed=3.0)]), 8.0),
        (ScriptedScene(straight_route(200.0), start_speed_mps=5.0, name="busy_street", actors=busy), 8.0),
    ]


def record_mpc_problems(cfg, scenes: list[tuple[ScriptedScene, float]]) -> list[tuple[str, tuple, dict]]:
    """Drive the MPC controller ``cfg`` closed loop on the scenes and record
    every solve's arguments: [(scene name, args, kwargs), ...]."""
    from .mpc_controller import MpcController  # lazy: loads casadi, osqp, scipy

    problems: list[tuple[str, tuple, dict]] = []
    for scene, duration in scenes:
        ctrl = MpcController(cfg)
        solve = ctrl.problem.solve

        def recording(*args, _solve=solve, _name=scene.name, **kwargs):
            problems.append((_name, tuple(np.array(a, dtype=np.float64, copy=True) for a in args), dict(kwargs)))
            return _solve(*args, **kwargs)

        ctrl.problem.solve = recording
        run_closed_loop(ctrl, scene, duration)
    return problems


def _violation(problem, sol, args, kwargs) -> float:
    """Largest bound / rate violation of a solution's inputs and speeds."""
    spec = problem.spec
    p = spec.vehicle
    u = np.asarray(sol.u)
    if not np.isfinite(u).all():
        return math.inf
    hi_a = p.accel_max_mps2 if kwargs.get("accel_max_mps2") is None else max(kwargs["accel_max_mps2"],
                                                                              p.accel_min_mps2)
    v = args[0][StateIndex.VX] + spec.dt_s * np.cumsum(u[:, 0])
    parts = [p.accel_min_mps2 - u[:, 0], u[:, 0] - hi_a, np.abs(u[:, 1]) - p.steer_max_rad,
             np.abs(np.diff(u[:, 0])) - spec.accel_rate_max, np.abs(np.diff(u[:, 1])) - spec.steer_rate_max,
             -v, v - p.speed_max_mps]
    return float(max(0.0, max(float(np.max(q)) for q in parts)))


def run_mpc_benchmark(preset: str = "mpc_pf", steps: int = 20, obstacles: int = 20, seed: int = 0,
                      repeats: int = 3, duration_scale: float = 1.0) -> dict:
    """IPOPT (the reference) and the fast solver (``sqp_fast``) on the same
    recorded closed-loop problem sequence, in this process.

    The sequence is recorded by driving the preset (with IPOPT, horizon
    ``steps``, ``obstacles`` slots) on ``mpc_benchmark_scenes``; then each
    solver solves it in order, warm-started from its own previous solution
    (reset at every scene), ``repeats`` times; a problem's time is its
    median over the repeats. Costs are the NLP's objective evaluated the
    same way for both (inputs -> states by eq. (1)), so ``cost_gap`` =
    mean over problems of (J_fast - J_ipopt) / max(|J_ipopt|, 1) (positive:
    the fast solver is worse). ``duration_scale`` shortens the scenes (a
    quick check; the published numbers use 1). Relevance gating is off, so
    the busy street really fills every obstacle slot (the worst case; with
    gating the pavement crowd would be left out of F_O)."""
    from .fast_mpc import FastMpcProblem  # lazy: loads casadi, osqp, scipy
    from .mpc import MpcProblem, MpcProblemSpec  # lazy: loads casadi

    cfg = load_preset(preset)
    cfg = dataclasses.replace(
        cfg, horizon=dataclasses.replace(cfg.horizon, steps=steps),
        potential_field=dataclasses.replace(cfg.potential_field, max_obstacles=obstacles, relevance_gating=False),
        solver=dataclasses.replace(cfg.solver, name="ipopt", max_time_ms=math.inf))
    vehicle = VehicleParams()
    scenes = [(sc, max(0.2, d * duration_scale)) for sc, d in mpc_benchmark_scenes(seed)]
    problems = record_mpc_problems(cfg, scenes)
    spec = MpcProblemSpec.from_config(cfg, vehicle)
    t0 = time.perf_counter()
    fast = FastMpcProblem(dataclasses.replace(spec, solver="sqp_fast"))
    build_s = time.perf_counter() - t0
    ipopt = MpcProblem(spec)
    solvers = {"ipopt": ipopt, "fast": fast}
    times = {k: np.zeros((repeats, len(problems))) for k in solvers}
    sols: dict[str, list] = {k: [None] * len(problems) for k in solvers}
    for r in range(repeats):
        for key, solver in solvers.items():
            last_scene = None
            for i, (scene, args, kwargs) in enumerate(problems):
                if scene != last_scene:
                    solver.reset()
                    last_scene = scene
                sol = solver.solve(*args, **kwargs)
                times[key][r, i] = sol.solve_time_ms
                if r == 0:
                    sols[key][i] = sol
    med = {k: np.median(v, axis=0) for k, v in times.items()}
    j_ip = np.array([fast.cost(s.u, *p[1][:6]) for s, p in zip(sols["ipopt"], problems)])
    j_fa = np.array([fast.cost(s.u, *p[1][:6]) for s, p in zip(sols["fast"], problems)])
    rel = (j_fa - j_ip) / np.maximum(np.abs(j_ip), 1.0)
    viol = {k: np.array([_violation(solvers[k], s, p[1], p[2]) for s, p in zip(sols[k], problems)])
            for k in solvers}
    rows = np.array([p[1][4] for p in problems])  # (P, slots, 7)
    filled = (rows[:, :, 6] > 0).sum(axis=1) if rows.ndim == 3 and rows.shape[1] else np.zeros(len(problems))
    u0_diff = np.array([np.abs(a.u0 - b.u0).max() for a, b in zip(sols["ipopt"], sols["fast"])])
    per_scene = {}
    for scene, _ in scenes:
        idx = np.array([i for i, p in enumerate(problems) if p[0] == scene.name])
        per_scene[scene.name] = {
            "n": int(len(idx)), "ipopt_median_ms": float(np.median(med["ipopt"][idx])),
            "fast_median_ms": float(np.median(med["fast"][idx])), "fast_p99_ms": float(np.percentile(med["fast"][idx], 99)),
            "cost_gap": float(np.mean(rel[idx])), "obstacles_filled_mean": float(np.mean(filled[idx]))}
    ipopt_median, fast_median = float(np.median(med["ipopt"])), float(np.median(med["fast"]))
    return {
        "preset": preset, "relevance_gating": False, "horizon_steps": steps, "horizon_dt_s": cfg.horizon.dt_s, "obstacle_slots": obstacles,
        "obstacles_filled_mean": float(np.mean(filled)), "obstacles_filled_max": int(np.max(filled)),
        "n_problems": len(problems), "repeats": repeats, "seed": seed, "duration_scale": duration_scale,
        "ipopt_median_ms": ipopt_median, "ipopt_p99_ms": float(np.percentile(med["ipopt"], 99)),
        "fast_median_ms": fast_median, "fast_p99_ms": float(np.percentile(med["fast"], 99)),
        "fast_max_ms": float(np.max(med["fast"])), "speedup": ipopt_median / fast_median,
        "cost_gap": float(np.mean(rel)), "cost_gap_p95": float(np.percentile(rel, 95)),
        "cost_gap_max": float(np.max(rel)), "cost_gap_aggregate": float((j_fa.sum() - j_ip.sum()) / j_ip.sum()),
        "fast_worse_than_1pct_share": float(np.mean(rel > 0.01)),
        "first_input_max_abs_diff": float(np.max(u0_diff)),
        "ipopt_success_share": float(np.mean([s.success for s in sols["ipopt"]])),
        "fast_success_share": float(np.mean([s.success for s in sols["fast"]])),
        "ipopt_max_violation": float(np.max(viol["ipopt"])), "fast_max_violation": float(np.max(viol["fast"])),
        "ipopt_iterations_mean": float(np.mean([s.iterations for s in sols["ipopt"]])),
        "fast_iterations_mean": float(np.mean([s.iterations for s in sols["fast"]])),
        "fast_iterations_max": int(np.max([s.iterations for s in sols["fast"]])),
        "fast_solver": "sqp_fast: condensed SQP, generated C, unconstrained Newton step or DAQP active set (OSQP as backup)", "fast_codegen": fast.codegen_status,
        "fast_build_s": build_s, "per_scene": per_scene,
        "machine": platform.processor() or platform.machine(), "python": platform.python_version(),
        "targets": {"fast_median_ms": 2.0, "fast_p99_ms": 8.0, "speedup": 5.0, "cost_gap": 0.01},
    }


if __name__ == "__main__":  # pragma: no cover
    # python -m fusionassurance.control.solve_bench [controller|mpc]  (JSON on stdout)
    import json
    import sys

    which = sys.argv[1] if len(sys.argv) > 1 else "controller"
    print(json.dumps(run_mpc_benchmark() if which == "mpc" else run_benchmark(), indent=2))
