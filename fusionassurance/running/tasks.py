"""A batch's tasks and their bookkeeping, shared by the local and the Ray
backends (``batch.run_local``, ``ray_backend.run_ray``): what a task is,
planning and validating them, driving one (``execute``, in a worker), which
records a resume keeps, adopting records of other folders, and the common
start of a batch (``begin``: what to drive, the progress display, the
finished and expected-cost lines)."""

from __future__ import annotations

import json
import shutil
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable, Iterable

from ..agents.registry import check_choice, make_agent, resolve
from ..core import numerics
from ..scoring.leaderboard import FAILED, SCORER_REVISION, counts_by_type
from ..scoring.records import record_name, route_sha256, software_versions, source_sha256, write_json_atomic
from ..world.events import EVENT_TYPES
from ..world.route import RouteSpec
from ..scoring.settings import scoring_overrides
from ..world.simulation import world_signature
from ..world.town import net_name
from . import cost
from .episode import RECORD_VERSION, agent_config, resume_key, run_episode, setup_route
from .progress import Progress
from .settings import monitor_config_of, world_config_of


DEFAULT_ROUTE_WALL_S = 3600.0
"""a route still running after this much wall time is killed and recorded failed [s]"""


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
    settings: dict | None = None
    """the ``[world]`` and ``[scoring]`` tables of the batch's settings file (``running.settings``; ``--settings``);
    None: the default world and the leaderboard's scorer"""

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
               controller: str | None = None, settings: dict | None = None) -> list[Task]:
    """One task per (agent, route, seed); ``settings``: a settings file's tables (``running.settings``), for
    every task. ``agent``: names or plug-in specs
    ('a,b' or a list; ``agents.registry.resolve``: each task carries the name
    its record gets and the keyword arguments its agent is made with);
    ``controller``: a user's controller behind each of them."""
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
                                  dict(choice.kwargs) or None, hashes[id(spec)], settings or None))
    return tasks


def validate(specs: list[RouteSpec], agent: str | Iterable[str], checkpoint: str | None = None,
             controller: str | None = None) -> None:
    """Everything that can be checked before a simulation starts: the agent
    names, plug-ins (imported, checked and made once) and a user's
    controller, a network agent's checkpoint, each network and each route on
    it (ConfigError / CheckpointError name file and field)."""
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
                          agent_kwargs=task.agent_kwargs, world_config=world_config_of(task.settings),
                          monitor_config=monitor_config_of(task.settings))
        rec["wall_split_s"] = profile
    except Exception as exc:  # noqa: BLE001 - anything here is this route's error
        rec = error_record(task, f"{type(exc).__name__}: {exc}")
        rec["wall_time_s"] = round(time.perf_counter() - t0, 3)
    rec["repetition"] = task.repetition
    if task.route_sha256:  # the planner's file, whose spec this drove (a Ray node need not have the file)
        rec["route_sha256"] = task.route_sha256
    return rec


def error_record(task: Task, error: str) -> dict:
    """The record of a route that could not be driven to its end by the
    evaluator (crash, hang, SUMO error): RC 0, DS 0, its events failed."""
    events = [{"id": f"{e.get('type')}_{i}", "type": e.get("type"), "ability": EVENT_TYPES.get(e.get("type")),
               "trigger_m": e.get("at_m"), "triggered_t": None, "actors": [], "success": False,
               "why": "route failed"} for i, e in enumerate(task.spec.events)]
    return {"version": RECORD_VERSION, "route_id": task.spec.id,
            "town": task.spec.town or net_name(task.spec.net_path), "agent": task.agent,
            "agent_config_hash": None, "world": world_signature(world_config_of(task.settings)), "seed": task.seed, "repetition": task.repetition,
            "density": task.spec.density if task.density is None else task.density,
            "weather": task.spec.weather, "daylight": task.spec.daylight, "route_length_m": None,
            "status": FAILED, "reason": error, "route_completion": 0.0, "infraction_score": 1.0,
            "driving_score": 0.0, "infractions": [], "infraction_counts": counts_by_type([]),
            "outside_lanes_pct": 0.0, "blocked_by": [], "metrics": {}, "events": events,
            "sim_time_s": None, "steps": None, "wall_time_s": None, "versions": software_versions(),
            "numerics": numerics.fingerprint(torch=False),  # nothing ran (a failed record is driven again)
            "route_sha256": task.route_hash, "scorer_revision": SCORER_REVISION, "source_sha256": source_sha256(),
            **_scoring_sign(task), "error": error}


def _scoring_sign(task: Task) -> dict:
    over = scoring_overrides(monitor_config_of(task.settings))
    return {"scoring_settings": over} if over else {}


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
    if rec.get("world") != world_signature(world_config_of(task.settings)):
        return "world"
    if rec.get("scorer_revision") != SCORER_REVISION or rec.get("scoring_settings", {}) != _scoring_sign(task).get(
            "scoring_settings", {}):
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
