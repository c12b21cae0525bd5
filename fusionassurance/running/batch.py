"""Batch evaluation: every (route, agent, seed) in its own process (libsumo
hosts one simulation per process), a few at a time, on this machine or on a
Ray cluster. A crash, a hang or an error in one route is that route's
'failed' record; the other records are kept. Records are written
atomically, so an interrupted batch loses nothing that had finished, and a
rerun with resume skips what finished and reruns what failed or is missing.
A batch asked to stop (SIGTERM or Ctrl-C to the runner, or a worker stopped
by a signal) is not a failure: the routes it interrupts get no record, and a
resume drives them."""

from __future__ import annotations

import json
import multiprocessing as mp
import os
import platform
import signal
import sys
import threading
import time
from contextlib import contextmanager
from dataclasses import asdict
from pathlib import Path
from typing import Callable, Iterable

from ..core import numerics
from ..core.errors import ConfigError
from ..scoring.records import read_records, software_versions, write_json_atomic
from ..world.route import RouteSpec
from . import cost
from .progress import Progress
from .ray_backend import run_ray as run
from .settings import load_run_settings
from .tasks import (DEFAULT_ROUTE_WALL_S, Task, adopt, agent_config_hashes, agent_list, begin, error_record, execute,
                    finished, kernels_ok, plan_tasks, progress_line, record_state, seeds_for, to_run, validate)


POLL_S = 0.05
STOP_SIGNALS = (signal.SIGTERM, signal.SIGINT, signal.SIGHUP)
"""a worker that one of these ended was stopped from outside (a user, a
shell, a scheduler), not a route that crashed: the batch stops"""


class Stopped(KeyboardInterrupt):
    """The batch was asked to stop: finished records stay, interrupted routes
    get none (a resume drives them). A KeyboardInterrupt, so that no
    ``except Exception`` takes it for a route's error."""

    def __init__(self, signame: str, why: str):
        super().__init__(why)
        self.signame = signame


@contextmanager
def stop_on_sigterm():
    """Within the block, SIGTERM raises ``Stopped`` (as Ctrl-C raises
    KeyboardInterrupt), so the batch's ``finally`` ends its workers rather
    than the runner dying and leaving them to run on. Only the main thread
    can take signals; elsewhere this does nothing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum, _frame):
        raise Stopped(signal.Signals(signum).name, f"stopped by {signal.Signals(signum).name}")

    old = signal.signal(signal.SIGTERM, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)


def _run_task(task: Task) -> None:
    """Child process body: the record on disk is the only output. Ctrl-C
    (which reaches the whole process group) ends the worker by the signal
    itself, so the parent reads it as a stop and not as a crash; an ignored
    SIGINT (a background job's) stays ignored."""
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        signal.signal(signal.SIGINT, signal.SIG_DFL)
    write_json_atomic(Path(task.record_path), execute(task))


# ---------------------------------------------------------------- local
def run_local(tasks: list[Task], workers: int, overwrite: bool = False, route_wall_s: float = DEFAULT_ROUTE_WALL_S,
              progress: Callable[[str], None] | None = None, same_kernels: bool = False) -> list[dict]:
    """Run tasks in spawned processes, at most `workers` at once; returns
    the records written. ``progress`` receives one line per finished route
    (default: stdout, with a live bar and ETA when it is a terminal).
    Raises ``Stopped`` (SIGTERM to this process, or a worker ended by one of
    ``STOP_SIGNALS``) or KeyboardInterrupt after ending the other workers;
    the routes they were driving get no record."""
    todo, rep = begin(tasks, overwrite, progress, same_kernels, workers)
    ctx = mp.get_context("spawn")
    running: list[tuple[Task, mp.Process, float, tuple[int, int] | None]] = []
    queue = list(todo)
    out = []
    with stop_on_sigterm():
        try:
            _drive(queue, running, out, rep, workers, route_wall_s, ctx)
        finally:
            for _, proc, _, _ in running:  # a stop: no orphan simulations
                if proc.is_alive():
                    proc.kill()
                    proc.join()
            rep.close()
    return out


def _drive(queue: list[Task], running: list, out: list[dict], rep: Progress, workers: int, route_wall_s: float,
           ctx) -> None:
    """run_local's loop. ``running`` is changed in place, so that the
    caller's ``finally`` sees the workers still alive when this raises."""
    while queue or running:
        while queue and len(running) < max(1, workers):
            task = queue.pop(0)
            # a stale record stays until the worker replaces it (a batch stopped half way keeps it)
            before = _file_stamp(task.record_path)
            proc = ctx.Process(target=_run_task, args=(task,), daemon=False)
            running.append((task, proc, time.monotonic(), before))  # before start: a stop now still ends it
            proc.start()
            rep.started(task.record_path, task.label)
        time.sleep(POLL_S)
        for entry in list(running):
            task, proc, t0, before = entry
            if proc.is_alive() and time.monotonic() - t0 > route_wall_s:
                proc.kill()
                proc.join()
                write_json_atomic(Path(task.record_path),
                                  error_record(task, f"killed after {route_wall_s:.0f} s wall time"))
            elif proc.is_alive():
                continue
            else:
                proc.join()
                if _file_stamp(task.record_path) in (None, before):  # the worker wrote no record
                    if proc.exitcode is not None and -proc.exitcode in STOP_SIGNALS:
                        running.remove(entry)
                        name = signal.Signals(-proc.exitcode).name
                        raise Stopped(name, f"worker of {task.label} stopped by {name}")
                    write_json_atomic(Path(task.record_path),
                                      error_record(task, f"worker process died (exit code {proc.exitcode})"))
            running.remove(entry)
            rec = json.loads(Path(task.record_path).read_text())
            out.append(rec)
            rep.finished(task.record_path, progress_line(task, rec, time.monotonic() - t0))
        rep.tick()


def _file_stamp(path: str) -> tuple[int, int] | None:
    """(inode, mtime) of a file, None when absent: an atomic write (a rename)
    gives the record a new inode, so a record the worker wrote differs from
    the one that was there when it started."""
    try:
        st = os.stat(path)
    except OSError:
        return None
    return st.st_ino, st.st_mtime_ns


# ------------------------------------------------------------------ ray
def run_ray(tasks: list[Task], workers: int | None = None, address: str | None = None, overwrite: bool = False,
            **kwargs) -> list[dict]:
    """``ray_backend.run_ray``: the same batch on a Ray cluster (Ray, heavy and optional, is imported only here)."""
    return run(tasks, workers, address=address, overwrite=overwrite, **kwargs)


# -------------------------------------------------------------- bookkeeping
def run_config(argv: list[str], tasks: list[Task], workers: int, backend: str = "local",
               command: list[str] | None = None) -> dict:
    """A batch folder's ``config.json``: the command (``command``, else
    ``runner.py ARGV``), versions, machine, workers and every task."""
    return {"command": list(command) if command is not None else ["runner.py", *argv],
            "versions": software_versions(), "python": sys.version.split()[0],
            "platform": platform.platform(), "workers": workers, "cpu_count": os.cpu_count(), "backend": backend,
            "tasks": [{"route_id": t.spec.id, "seed": t.seed, "agent": t.agent, "density": t.density,
                       "repetition": t.repetition, "source": t.spec.source, "route_sha256": t.route_sha256,
                       **({"settings": t.settings} if t.settings else {})}
                      for t in tasks]}


def expected_complete(tasks: list[Task]) -> bool:
    return all(Path(t.record_path).exists() for t in tasks)


def _log_run(out: Path, entry: dict) -> None:
    with open(out / "runs.jsonl", "a") as fh:
        fh.write(json.dumps(entry) + "\n")


@contextmanager
def audit(out: Path, command: list[str], backend: str, workers):
    """The audit trail of a folder (``runs.jsonl``): a line when a command
    that writes it starts, one more when it ends or is stopped (SIGTERM,
    Ctrl-C: a ``stopped`` line naming the signal; a killed one leaves the
    first only). The body may add fields to the end line."""
    started, t0 = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), time.monotonic()
    _log_run(out, {"event": "start", "command": command, "versions": software_versions(), "backend": backend,
                   "workers": workers, "numerics": numerics.fingerprint(), "started_utc": started})
    end: dict = {}
    try:
        yield end
    except KeyboardInterrupt as exc:
        _log_run(out, {"event": "stopped", "command": command, "started_utc": started,
                       "wall_s": round(time.monotonic() - t0, 1), "signal": getattr(exc, "signame", "SIGINT"),
                       "why": str(exc) or "stopped by SIGINT"})
        raise
    _log_run(out, {"event": "end", "command": command, "started_utc": started,
                   "wall_s": round(time.monotonic() - t0, 1), **end})


# ------------------------------------------------------- one whole batch
def plan_batch(specs: list[RouteSpec], agent: str | Iterable[str], out: Path, seeds: int = 1,
               density: float | None = None, checkpoint: str | None = None, controller: str | None = None,
               traces: bool = True, fcd: bool = False, settings: str | Path | None = None) -> list[Task]:
    """``runner.py evaluate``'s plan (and ``fusionassurance.evaluate``'s):
    everything checked before any simulation (``validate``: ConfigError /
    CheckpointError naming file and field; the settings file, ``running.settings``), then the tasks
    (``plan_tasks``)."""
    tables = load_run_settings(settings) if settings is not None else None
    validate(specs, agent, checkpoint, controller)  # bad input stops here, before any simulation
    return plan_tasks(specs, agent, seeds, density, Path(out), traces=traces, fcd=fcd, checkpoint=checkpoint,
                      controller=controller, settings=tables)


def run_batch(tasks: list[Task], out: Path, command: list[str], workers: int | None = None,
              backend: str = "local", address: str | None = None, resume: bool = False, overwrite: bool = False,
              reuse: Iterable[Path] = (), same_kernels: bool = False, route_wall_s: float = DEFAULT_ROUTE_WALL_S,
              progress: Callable[[str], None] | None = None, title: str | None = None) -> dict:
    """Drive planned tasks into the batch folder ``out`` as ``runner.py
    evaluate`` does (and ``fusionassurance.evaluate``): refuse a folder that
    holds records of this batch unless ``resume`` or ``overwrite``, write
    ``config.json`` (with ``command``) and the ``runs.jsonl`` audit lines,
    adopt the records ``reuse`` folders hold, drive the rest (this machine's
    processes, or Ray with ``backend='ray'``), write the summary tables and
    return the summary (``summary.write_summary``). ``progress`` gets the
    lines the command line prints (default: stdout)."""
    from ..report.summary import write_summary  # lazy: loads pandas

    out = Path(out)
    say = progress or (lambda line: print(line, flush=True))
    existing = [t for t in tasks if Path(t.record_path).exists()]
    if existing and not (resume or overwrite):
        raise ConfigError("--out", None, f"{out} already holds {len(existing)} record(s) of this batch; pass --resume "
                                         "to finish it (failed and missing routes rerun) or --overwrite to rerun all")
    agents = agent_list(t.agent for t in tasks)
    local_workers = workers or os.cpu_count() or 1
    out.mkdir(parents=True, exist_ok=True)
    cfg = run_config([], tasks, local_workers, backend, command=command)
    write_json_atomic(out / "config.json", cfg)
    n_routes = len({t.spec.id for t in tasks})
    n_seeds = len({t.repetition for t in tasks})
    say(f"evaluating {n_routes} route(s) x {n_seeds} seed(s) with {', '.join(agents)} -> {out}")
    run = dict(overwrite=overwrite, route_wall_s=route_wall_s, same_kernels=same_kernels, progress=progress)

    # the longest routes first: the batch then ends on short ones instead of one worker left with a long one
    tasks, _ = cost.longest_first(tasks, cost.estimates(tasks, cost.cached_table()))
    with audit(out, cfg["command"], cfg["backend"], cfg["workers"]) as end:
        if reuse and not overwrite:
            adopt(tasks, list(reuse), progress=say, same_kernels=same_kernels)
        if backend == "ray":
            ran = run_ray(tasks, workers, address=address, **run)
        else:
            ran = run_local(tasks, local_workers, **run)
        end.update(tasks=len(tasks), ran=len(ran))
    return write_summary(out, title=title or f"{', '.join(agents)} ({out.name})")


# the batch's API: planning and bookkeeping live in ``tasks`` (shared with the Ray backend), re-exported here
__all__ = ["Task", "plan_tasks", "run_local", "run_ray", "validate", "read_records", "run_config", "asdict",
           "execute", "finished", "record_state", "to_run", "error_record", "agent_list", "plan_batch", "run_batch",
           "audit", "adopt", "seeds_for", "agent_config_hashes", "kernels_ok", "DEFAULT_ROUTE_WALL_S"]
