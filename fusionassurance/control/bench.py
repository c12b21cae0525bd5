"""Solve-time benchmark of every controller preset on scripted scenes
(straight road, curve, obstacles), closed loop on the plant of eq. (1).

``run_benchmark(n_steps=200, seed=0)`` returns, per preset, the wall time of
``Controller.step`` (median, p95, max in ms) over ``n_steps`` agent steps
split across the scenes, plus the MPC solver's own time. This is a
benchmark, not a test; ``runner.py bench controller --json`` prints it."""

from __future__ import annotations

import math
import platform
import time

import numpy as np

from .config import available_presets
from .factory import make_controller
from .scripted import ScriptedActor, ScriptedScene, curve_route, ideal_plan, straight_route
from .base import CONTROL_DT_S, EgoMeasurement
from .vehicle_model import StateIndex, step_numpy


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


if __name__ == "__main__":  # pragma: no cover
    import json

    print(json.dumps(run_benchmark(), indent=2))
