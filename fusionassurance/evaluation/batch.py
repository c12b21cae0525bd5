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
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Callable, Iterable

from .. import numerics
from ..errors import ConfigError
from ..world.route import RouteSpec
from ..world.town import net_name
from ..world.simulation import world_signature
from .episode import RECORD_VERSION, resume_key, run_episode, setup_route
from .progress import Progress
from .records import read_records, record_name, route_sha256, software_versions, source_sha256, write_json_atomic
from .scoring import FAILED, SCORER_REVISION, counts_by_type

DEFAULT_ROUTE_WALL_S = 3600.0
"""a route still running after this much wall time is killed and recorded failed [s]"""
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


@dataclass(frozen=True)
class Task:
    spec: RouteSpec
    agent: str
    seed: int
    repetition: int
    density: float | None
    record_path: str
    trace_path: str | None
    fcd_path: str | None = None
    agent_kwargs: dict | None = None
    """keyword arguments the agent is made with (a network agent's ``checkpoint``)"""
    route_sha256: str | None = None
    """the route's hash when the batch was planned (``records.route_sha256``): what the worker drives (the spec
    travels with the task) and what a resume compares; None: computed from ``spec`` when asked"""

    @property
    def route_hash(self) -> str:
        return self.route_sha256 or route_sha256(self.spec)

    @property
    def label(self) -> str:
        return f"{self.spec.id} {self.agent} seed {self.seed}"


def agent_list(agents: str | Iterable[str]) -> list[str]:
    """'a,b' or ['a', 'b'] -> ['a', 'b'] (order kept, duplicates dropped)."""
    items = agents.split(",") if isinstance(agents, str) else list(agents)
    out: list[str] = []
    for a in (x.strip() for x in items):
        if a and a not in out:
            out.append(a)
    return out


def seeds_for(spec: RouteSpec, n: int) -> list[int]:
    """Repetition k of a route runs with the route's seed + 1000 k."""
    return [spec.seed + 1000 * k for k in range(n)]


def plan_tasks(specs: list[RouteSpec], agent: str | Iterable[str], n_seeds: int, density: float | None,
               out_dir: Path, traces: bool = True, fcd: bool = False, checkpoint: str | None = None,
               controller: str | None = None) -> list[Task]:
    """One task per (agent, route, seed). ``agent``: names or plug-in specs
    ('a,b' or a list; ``agents.registry.resolve``: each task carries the name
    its record gets and the keyword arguments its agent is made with);
    ``controller``: a user's controller behind each of them."""
    from ..agents.registry import resolve

    out_dir = Path(out_dir)
    tasks = []
    hashes = {id(spec): route_sha256(spec) for spec in specs}
    for text in agent_list(agent):
        choice = resolve(text, checkpoint, controller)
        name = choice.label
        for spec in specs:
            for k, seed in enumerate(seeds_for(spec, n_seeds)):
                rec = record_name(spec.id, name, seed)
                stem = rec[:-len(".json")]
                tasks.append(Task(spec, name, seed, k, density, str(out_dir / "records" / rec),
                                  str(out_dir / "traces" / f"{stem}.parquet") if traces else None,
                                  str(out_dir / "fcd" / f"{stem}.fcd.xml.gz") if fcd else None,
                                  dict(choice.kwargs) or None, hashes[id(spec)]))
    return tasks


def validate(specs: list[RouteSpec], agent: str | Iterable[str], checkpoint: str | None = None,
             controller: str | None = None) -> None:
    """Everything that can be checked before a simulation starts: the agent
    names, plug-ins (imported, checked and made once) and a user's
    controller, a network agent's checkpoint, each network and each route on
    it (ConfigError / CheckpointError name file and field)."""
    from ..agents.registry import check_choice, resolve

    for text in agent_list(agent) or [""]:
        check_choice(resolve(text, checkpoint, controller))
    nets: dict = {}
    for spec in specs:
        key = str(spec.net_path)
        setup = setup_route(spec, nets.get(key))
        nets[key] = setup.network


# ------------------------------------------------------------- one task
def execute(task: Task) -> dict:
    """Run one task in this process and return its record (never raises)."""
    t0 = time.perf_counter()
    try:
        setup = setup_route(task.spec)
        profile: dict = {}
        rec = run_episode(setup, task.agent, task.seed, task.density,
                          trace_path=Path(task.trace_path) if task.trace_path else None,
                          fcd_path=Path(task.fcd_path) if task.fcd_path else None, profile=profile,
                          agent_kwargs=task.agent_kwargs)
        rec["wall_split_s"] = profile
    except Exception as exc:  # noqa: BLE001 - anything here is this route's error
        rec = error_record(task, f"{type(exc).__name__}: {exc}")
        rec["wall_time_s"] = round(time.perf_counter() - t0, 3)
    rec["repetition"] = task.repetition
    if task.route_sha256:  # the planner's file, whose spec this drove (a Ray node need not have the file)
        rec["route_sha256"] = task.route_sha256
    return rec


def _run_task(task: Task) -> None:
    """Child process body: the record on disk is the only output. Ctrl-C
    (which reaches the whole process group) ends the worker by the signal
    itself, so the parent reads it as a stop and not as a crash; an ignored
    SIGINT (a background job's) stays ignored."""
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        signal.signal(signal.SIGINT, signal.SIG_DFL)
    write_json_atomic(Path(task.record_path), execute(task))


def error_record(task: Task, error: str) -> dict:
    """The record of a route that could not be driven to its end by the
    evaluator (crash, hang, SUMO error): RC 0, DS 0, its events failed."""
    from ..world.events import EVENT_TYPES

    events = [{"id": f"{e.get('type')}_{i}", "type": e.get("type"), "ability": EVENT_TYPES.get(e.get("type")),
               "trigger_m": e.get("at_m"), "triggered_t": None, "actors": [], "success": False,
               "why": "route failed"} for i, e in enumerate(task.spec.events)]
    return {"version": RECORD_VERSION, "route_id": task.spec.id,
            "town": task.spec.town or net_name(task.spec.net_path), "agent": task.agent,
            "agent_config_hash": None, "world": world_signature(), "seed": task.seed, "repetition": task.repetition,
            "density": task.spec.density if task.density is None else task.density,
            "weather": task.spec.weather, "daylight": task.spec.daylight, "route_length_m": None,
            "status": FAILED, "reason": error, "route_completion": 0.0, "infraction_score": 1.0,
            "driving_score": 0.0, "infractions": [], "infraction_counts": counts_by_type([]),
            "outside_lanes_pct": 0.0, "blocked_by": [], "metrics": {}, "events": events,
            "sim_time_s": None, "steps": None, "wall_time_s": None, "versions": software_versions(),
            "numerics": numerics.fingerprint(torch=False),  # nothing ran (a failed record is driven again)
            "route_sha256": task.route_hash, "scorer_revision": SCORER_REVISION, "source_sha256": source_sha256(),
            "error": error}


# --------------------------------------------------------------- resume
STALE_WHY = {
    "agent_config": "another agent configuration (checkpoint or settings)",
    "world": "another world signature (world revision or traffic behaviour)",
    "scorer": "another scorer revision (or none)",
    "route": "another route file (route_sha256, or none)",
    "kernels": "unknown numerical kernels (numerics fingerprint)",
    "other_kernels": "other numerical kernels than this machine's (numerics fingerprint)",
}
"""why a finished record of a task is driven again by a resume (``record_state``)"""


def record_state(task: Task, config_hash: str | None = None, same_kernels: bool = False) -> str:
    """What a resume makes of the task's record: 'missing' (none, or not
    readable), 'failed', 'other task' (another agent, seed or density),
    'finished' (a resumed batch skips it) or, with ``config_hash``, why a
    record of this task is stale (a key of ``STALE_WHY``): another agent
    configuration (``episode.resume_key``, which ``agent_config_hashes``
    gives), world signature (``world_signature``), scorer revision
    (``scoring.SCORER_REVISION``), route file (``records.route_sha256``) or
    unknown kernels (no numerics fingerprint; with ``same_kernels``: not the
    kernels this machine runs, ``numerics.same_kernels``). A record lacking
    one of these fields is stale. The package source (``source_sha256``) is
    not compared: a record of other source whose world, scorer, route and
    agent configuration are this tree's is kept (the batch summary counts
    them)."""
    p = Path(task.record_path)
    if not p.is_file():
        return "missing"
    try:
        rec = json.loads(p.read_text())
    except (OSError, ValueError):
        return "missing"
    if rec.get("status") in (None, FAILED):
        return "failed"
    want_density = task.spec.density if task.density is None else task.density
    if rec.get("agent") != task.agent or rec.get("seed") != task.seed or rec.get("density") != want_density:
        return "other task"
    if config_hash is None:
        return "finished"
    key = resume_key(rec["agent_config"]) if isinstance(rec.get("agent_config"), dict) else rec.get("agent_config_hash")
    if key != config_hash:
        return "agent_config"
    if rec.get("world") != world_signature():
        return "world"
    if rec.get("scorer_revision") != SCORER_REVISION:
        return "scorer"
    if rec.get("route_sha256") != task.route_hash:
        return "route"
    if not kernels_ok(rec, same_kernels):
        return "other_kernels" if same_kernels else "kernels"
    return "finished"


def finished(task: Task, config_hash: str | None = None, same_kernels: bool = False) -> bool:
    """The task's record exists, is readable, is of this task (density,
    agent, seed and, when ``config_hash`` is given, the agent configuration,
    world signature, scorer revision, route file and known kernels, as
    ``record_state`` checks them) and did not fail: a resumed batch skips it.
    A record of other known kernels is kept by default: it reproduces on a
    machine of its kind (a network record: of its CPU vendor), and a batch
    spread over unlike machines (sessions, a Ray cluster) would otherwise
    never finish."""
    return record_state(task, config_hash, same_kernels) == "finished"


def kernels_ok(rec: dict, same_kernels: bool = False) -> bool:
    """The record's kernels are known (or, with ``same_kernels``, this machine's)."""
    return numerics.same_kernels(rec) if same_kernels else numerics.signature_of(rec) is not None



def agent_config_hashes(tasks: list[Task]) -> list[str]:
    """The resume key (``episode.resume_key``: the agent configuration's hash
    without the checkpoint's path) of each task's agent: one agent is built per
    (agent, keyword arguments)."""
    from ..agents.registry import make_agent
    from .episode import agent_config

    by_agent: dict[str, str] = {}
    out = []
    for t in tasks:
        key = json.dumps([t.agent, t.agent_kwargs or {}], sort_keys=True, default=str)
        if key not in by_agent:
            by_agent[key] = resume_key(agent_config(make_agent(t.agent, **(t.agent_kwargs or {})), t.agent_kwargs))
        out.append(by_agent[key])
    return out


def to_run(tasks: list[Task], overwrite: bool = False, progress: Callable[[str], None] | None = None,
           same_kernels: bool = False) -> list[Task]:
    """The tasks a batch must run: all with ``overwrite``, else those without
    a finished record made by the same agent configuration (a record of
    another checkpoint or other controller settings is run again)."""
    if overwrite:
        return list(tasks)
    done = [t for t in tasks if finished(t)]
    # agents are built only for tasks with a finished record (a fresh batch builds none)
    hashes = dict(zip(map(id, done), agent_config_hashes(done)))
    todo, stale = [], {}
    for t in tasks:
        state = record_state(t, hashes[id(t)], same_kernels) if id(t) in hashes else "missing"
        if state == "finished":
            continue
        if id(t) in hashes:
            stale[state] = stale.get(state, 0) + 1
        todo.append(t)
    if stale and progress is not None:
        progress(f"{sum(stale.values())} record(s) are stale, running them again: "
                 + ", ".join(f"{n} of {STALE_WHY[k]}" for k, n in stale.items()))
    return todo


def adopt(tasks: list[Task], sources: Iterable[Path], progress: Callable[[str], None] | None = None,
          same_kernels: bool = False) -> dict:
    """Copy into the batch the finished records of other batch folders that
    are exactly these tasks' records: same route, agent, seed, density, agent
    configuration hash (checkpoint and settings), world signature, scorer
    revision and route file, as a resume would accept them (``finished``). The copy is the file as it was
    written, plus ``adopted_from`` (the folder it came from); its trace comes
    along when the source has it. Tasks that already have a finished record
    are left alone. Returns {source folder: records adopted}."""
    import shutil

    sources = [Path(s) for s in sources]
    for s in sources:
        if not (s / "records").is_dir():
            raise FileNotFoundError(f"{s}: no records/ folder to adopt records from")
    if not tasks or not sources:
        return {}
    hashes = dict(zip(map(id, tasks), agent_config_hashes(tasks)))
    pending = [t for t in tasks if not finished(t, hashes[id(t)], same_kernels)]
    adopted: dict[str, int] = {}
    for t in pending:
        name = Path(t.record_path).name
        for src in sources:
            cand = src / "records" / name
            if not finished(replace(t, record_path=str(cand)), hashes[id(t)], same_kernels):
                continue
            rec = json.loads(cand.read_text())
            rec["adopted_from"] = str(src)
            if t.trace_path:
                trace = src / "traces" / Path(t.trace_path).name
                if trace.is_file():
                    Path(t.trace_path).parent.mkdir(parents=True, exist_ok=True)
                    shutil.copyfile(trace, t.trace_path)
            write_json_atomic(Path(t.record_path), rec)
            adopted[str(src)] = adopted.get(str(src), 0) + 1
            break
    if progress is not None:
        for src, n in adopted.items():
            progress(f"adopted {n} finished record(s) of the same agent configuration, world, scorer revision and "
                     f"route file from {src}")
    return adopted


def progress_line(task: Task, rec: dict, wall_s: float) -> str:
    n_inf = len(rec.get("infractions") or [])
    why = f": {rec.get('reason')}" if rec.get("status") == FAILED and rec.get("reason") else ""
    return (f"{task.label}: {rec.get('status')} RC {rec.get('route_completion', 0.0):.1f}% "
            f"DS {rec.get('driving_score', 0.0):.1f} infractions {n_inf} ({wall_s:.1f} s){why}")


def reporter(tasks: list[Task], progress, workers: int = 1) -> Progress:
    """The progress display of ``tasks``, its ETA seeded by each task's
    expected wall time (``cost``); ``.expected`` is the line that says the
    batch's expected cost."""
    from . import cost

    costs = cost.estimates(tasks, cost.cached_table()) if tasks else []
    rep = Progress(len(tasks), line=progress, costs={t.record_path: c for t, c in zip(tasks, costs)}, workers=workers)
    rep.expected = f"expected: {cost.describe(costs, workers)}" if tasks else ""
    return rep


def begin(tasks: list[Task], overwrite: bool, progress, same_kernels: bool, workers: int) -> tuple[list[Task], Progress]:
    """A backend's start: the tasks to drive (``to_run``), their progress
    display, and the lines saying how many are finished and what the rest costs."""
    todo = to_run(tasks, overwrite, progress or print, same_kernels)
    rep = reporter(todo, progress, workers)
    if len(todo) < len(tasks):
        rep.message(f"{len(tasks) - len(todo)} record(s) finished already; running {len(todo)}")
    if rep.expected:
        rep.message(rep.expected)
    return todo, rep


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
    from .ray_backend import run_ray as run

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
                       "repetition": t.repetition, "source": t.spec.source, "route_sha256": t.route_sha256}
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
               traces: bool = True, fcd: bool = False) -> list[Task]:
    """``runner.py evaluate``'s plan (and ``fusionassurance.evaluate``'s):
    everything checked before any simulation (``validate``: ConfigError /
    CheckpointError naming file and field), then the tasks (``plan_tasks``)."""
    validate(specs, agent, checkpoint, controller)  # bad input stops here, before any simulation
    return plan_tasks(specs, agent, seeds, density, Path(out), traces=traces, fcd=fcd, checkpoint=checkpoint,
                      controller=controller)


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
    from .summary import write_summary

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
    from . import cost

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


__all__ = ["Task", "plan_tasks", "run_local", "run_ray", "validate", "read_records", "run_config", "asdict",
           "execute", "finished", "record_state", "to_run", "error_record", "agent_list", "plan_batch", "run_batch",
           "audit"]
