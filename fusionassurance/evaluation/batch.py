"""Batch evaluation: every (route, seed) in its own process (libsumo hosts
one simulation per process), a few at a time. A crash or hang in one route
is recorded as that route's error; the others' records are kept."""

from __future__ import annotations

import json
import multiprocessing as mp
import os
import platform
import subprocess
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

from ..agents.registry import check_name
from ..paths import REPO_ROOT
from ..world.route import RouteSpec
from ..world.town import net_name
from .episode import run_episode, setup_route
from .records import read_records, record_name, write_json_atomic

DEFAULT_ROUTE_WALL_S = 3600.0


@dataclass(frozen=True)
class Task:
    spec: RouteSpec
    agent: str
    seed: int
    repetition: int
    density: float | None
    record_path: str
    trace_path: str | None


def seeds_for(spec: RouteSpec, n: int) -> list[int]:
    """Repetition k of a route runs with the route's seed + 1000 k."""
    return [spec.seed + 1000 * k for k in range(n)]


def plan_tasks(specs: list[RouteSpec], agent: str, n_seeds: int, density: float | None, out_dir: Path,
               traces: bool = True) -> list[Task]:
    tasks = []
    for spec in specs:
        for k, seed in enumerate(seeds_for(spec, n_seeds)):
            name = record_name(spec.id, agent, seed)
            tasks.append(Task(spec, agent, seed, k, density, str(out_dir / "records" / name),
                              str(out_dir / "traces" / name.replace(".json", ".parquet")) if traces else None))
    return tasks


def validate(specs: list[RouteSpec], agent: str) -> None:
    """Everything that can be checked before a simulation starts: the agent
    name, each network and each route on it (ConfigError names file/field)."""
    check_name(agent)
    nets: dict = {}
    for spec in specs:
        key = str(spec.net_path)
        setup = setup_route(spec, nets.get(key))
        nets[key] = setup.network


def _run_task(task: Task) -> None:
    """Child process body."""
    try:
        setup = setup_route(task.spec)
        rec = run_episode(setup, task.agent, task.seed, task.density,
                          trace_path=Path(task.trace_path) if task.trace_path else None)
    except Exception as exc:  # noqa: BLE001 - anything here is this route's error
        rec = _error_record(task, f"{type(exc).__name__}: {exc}")
    rec["repetition"] = task.repetition
    write_json_atomic(Path(task.record_path), rec)


def _error_record(task: Task, error: str) -> dict:
    return {"version": 1, "route_id": task.spec.id, "town": task.spec.town or net_name(task.spec.net_path),
            "agent": task.agent, "seed": task.seed, "repetition": task.repetition,
            "density": task.spec.density if task.density is None else task.density,
            "weather": task.spec.weather, "daylight": task.spec.daylight, "outcome": "error", "reason": error,
            "route_completion": 0.0, "collisions": [], "error": error}


def run_local(tasks: list[Task], workers: int, overwrite: bool = False, route_wall_s: float = DEFAULT_ROUTE_WALL_S,
              progress=print) -> None:
    """Run tasks in spawned processes, at most `workers` at once."""
    todo = [t for t in tasks if overwrite or not Path(t.record_path).exists()]
    if len(todo) < len(tasks):
        progress(f"{len(tasks) - len(todo)} record(s) exist already; running {len(todo)}")
    ctx = mp.get_context("spawn")
    running: list[tuple[Task, mp.Process, float]] = []
    done = 0
    queue = list(todo)
    while queue or running:
        while queue and len(running) < max(1, workers):
            task = queue.pop(0)
            Path(task.record_path).unlink(missing_ok=True)
            proc = ctx.Process(target=_run_task, args=(task,), daemon=False)
            proc.start()
            running.append((task, proc, time.monotonic()))
        time.sleep(0.05)
        still = []
        for task, proc, t0 in running:
            if proc.is_alive() and time.monotonic() - t0 > route_wall_s:
                proc.kill()
                proc.join()
                write_json_atomic(Path(task.record_path), _error_record(task, f"killed after {route_wall_s:.0f} s wall time"))
            elif proc.is_alive():
                still.append((task, proc, t0))
                continue
            else:
                proc.join()
                if not Path(task.record_path).exists():
                    write_json_atomic(Path(task.record_path),
                                      _error_record(task, f"worker process died (exit code {proc.exitcode})"))
            done += 1
            rec = json.loads(Path(task.record_path).read_text())
            progress(f"[{done}/{len(todo)}] {task.spec.id} seed {task.seed}: {rec['outcome']} "
                     f"RC {rec['route_completion']:.1f}% collisions {len(rec.get('collisions', []))}"
                     f" ({time.monotonic() - t0:.1f} s)")
        running = still


def run_config(argv: list[str], tasks: list[Task], workers: int) -> dict:
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO_ROOT, capture_output=True, text=True).stdout.strip()
    except OSError:
        commit = ""
    return {"command": ["runner.py", *argv], "git_commit": commit, "python": sys.version.split()[0],
            "platform": platform.platform(), "workers": workers, "cpu_count": os.cpu_count(),
            "tasks": [{"route_id": t.spec.id, "seed": t.seed, "agent": t.agent, "density": t.density,
                       "source": t.spec.source} for t in tasks]}


def expected_complete(tasks: list[Task]) -> bool:
    return all(Path(t.record_path).exists() for t in tasks)


__all__ = ["Task", "plan_tasks", "run_local", "validate", "read_records", "run_config", "asdict"]
