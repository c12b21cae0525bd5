"""The Python API: what ``runner.py evaluate`` does, from Python, and a world
to drive in a loop of one's own.

    from fusionassurance import evaluate, load_routes, make_world

    summary = evaluate(agent="expert", routes="town01_01", seeds=1, out="results/mine")
    summary = evaluate(agent="my_agent.py:MyAgent", routes=load_routes()[:3])
    with make_world("town01_01", seed=1) as world:
        obs = world.observe()
        while not world.done:
            world.step(my_policy(obs))   # a Command: [acceleration m/s^2, steering rad]
            obs = world.observe()
        print(world.score())

``evaluate`` plans and drives exactly as the command line does
(``running.batch.plan_batch`` and ``run_batch``), so the folder it writes
is the same batch folder (records, traces, summary, config.json,
runs.jsonl), and ``--resume`` / ``resume=True`` continue each other's
batches. The agent interfaces are in ``docs/plugins.md``.

The running layer (libsumo, casadi) is imported inside each function, so
that ``import fusionassurance`` stays cheap."""

from __future__ import annotations

import inspect
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Iterable

from .core.errors import ConfigError
from .core.paths import RESULTS_DIR, ROUTES_DIR

if TYPE_CHECKING:  # pragma: no cover
    from .running.episode import Episode
    from .world.route import RouteSpec

__all__ = ["evaluate", "make_world", "load_routes", "agent_spec", "route_specs"]


def load_routes(directory: str | Path = ROUTES_DIR) -> list["RouteSpec"]:
    """Every route file (``*.toml``) below ``directory`` (default: the 42 benchmark routes), sorted by id
    (``world.route.load_routes``; ConfigError naming a bad file)."""
    from .world.route import load_routes as _load

    return _load(directory)


def agent_spec(agent) -> str:
    """What ``--agent`` would say for ``agent``: a name or spec string as it is; an ``Agent``
    subclass as its plug-in spec ('package.module:Class', or 'file.py:Class' for a class whose module
    cannot be imported by name, such as a script's ``__main__``). An Agent instance is refused: each
    route is driven in a process of its own, which makes its own agent from the class."""
    from .agents.base import Agent

    if isinstance(agent, str):
        return agent
    if isinstance(agent, Agent):
        raise ConfigError("agent", None, f"an Agent instance ({type(agent).__name__}) cannot be sent to the worker "
                                         "processes (each route is driven in its own, with a fresh agent): pass "
                                         "its class, or a 'file.py:Class' string")
    if not (inspect.isclass(agent) and issubclass(agent, Agent)):
        raise ConfigError("agent", None, f"expected an agent name, a 'file.py:Class' spec or an Agent subclass, "
                                         f"got {agent!r}")
    from .agents import plugins

    info = plugins._INFO.get(agent)
    if info is not None:  # loaded from a plug-in spec already
        return info.spec
    if "." in agent.__qualname__ or "<" in agent.__qualname__:
        raise ConfigError("agent", None, f"{agent.__qualname__} is not defined at the top level of its module: "
                                         "a worker process could not find it")
    module = agent.__module__
    if module not in ("__main__", "__mp_main__") and not module.startswith("fa_plugin_"):
        return f"{module}:{agent.__qualname__}"
    file = inspect.getsourcefile(agent)
    if not file:
        raise ConfigError("agent", None, f"{agent.__qualname__} has no source file to load it from in a worker")
    return f"{Path(file).resolve()}:{agent.__qualname__}"


def route_specs(routes="all", scenarios: str | Path | None = None) -> list["RouteSpec"]:
    """Routes from what ``evaluate`` and ``make_world`` accept: 'all', 'ID,ID,...' or a town name
    (as ``--routes``), a list of ids, a ``RouteSpec`` or a list of them, or a route file path."""
    from .world.route import RouteSpec, load_route_file, select_routes

    if isinstance(routes, RouteSpec):
        return [routes]
    if isinstance(routes, (str, Path)) and str(routes).endswith(".toml"):
        return [load_route_file(routes)]
    specs = None if scenarios is None else load_routes(scenarios)
    if isinstance(routes, str):
        return select_routes(specs if specs is not None else load_routes(), routes)
    items = list(routes)
    if all(isinstance(r, RouteSpec) for r in items):
        return items
    if all(isinstance(r, str) for r in items):
        return select_routes(specs if specs is not None else load_routes(), ",".join(items))
    raise ConfigError("routes", None, "expected 'all', ids or town names, RouteSpec objects, or a route file")


def _command(**kw) -> list[str]:
    """How a batch folder's config.json and runs.jsonl name an API call."""
    return ["fusionassurance.evaluate", *(f"{k}={v!r}" for k, v in kw.items() if v is not None)]


def evaluate(agent="fusionassurance", routes="all", seeds: int = 1, out: str | Path | None = None, *,
             controller: str | None = None, checkpoint: str | None = None, density: float | None = None,
             scenarios: str | Path | None = None, workers: int | None = None, resume: bool = False,
             overwrite: bool = False, reuse: Iterable[str | Path] | None = None, same_kernels: bool = False,
             traces: bool = True, fcd: bool = False, backend: str = "local", address: str | None = None,
             route_wall_s: float = 3600.0, progress: Callable[[str], None] | None = None,
             settings: str | Path | None = None) -> dict:
    """Drive ``agent`` on ``routes`` x ``seeds`` into the batch folder ``out`` and return its summary
    (``summary.json``'s content), as ``runner.py evaluate`` does with the same options.

    ``agent``: a registered name, a plug-in spec ('file.py:Class', 'package.module:Class'), an
    ``Agent`` subclass (``agent_spec``), or a list of these; ``controller``: a user's controller behind
    oracle / network agents (a preset TOML or a plug-in spec); ``routes``: see ``route_specs``;
    ``out``: default ``results/AGENT[_AGENT...]``. ``resume`` / ``overwrite`` / ``reuse`` /
    ``same_kernels`` / ``backend`` / ``address`` / ``workers`` / ``fcd`` / ``traces`` /
    ``route_wall_s`` / ``settings`` (a TOML file: ``runner.py evaluate --settings``) as the command
    line's options; ``progress`` receives the lines the command line
    prints (default: stdout). Bad input raises ``ConfigError`` (or ``CheckpointError``) before any
    simulation; a route that fails is its failed record, as on the command line."""
    from .agents.registry import resolve
    from .running import batch

    items = agent if isinstance(agent, (list, tuple)) else [agent]
    agents = batch.agent_list([a for item in items for a in batch.agent_list(agent_spec(item))])
    if not agents:
        raise ConfigError("agent", None, "no agent given")
    specs = route_specs(routes, scenarios)
    labels = [resolve(a, checkpoint, controller).label for a in agents]
    out = Path(out) if out is not None else RESULTS_DIR / "_".join(labels)
    reuse_dirs = [Path(d) for d in (reuse or [])]
    for d in reuse_dirs:
        if not (d / "records").is_dir():
            raise ConfigError("reuse", None, f"{d} is not a batch folder (it has no records/)")
    tasks = batch.plan_batch(specs, agents, out, seeds, density, checkpoint=checkpoint, controller=controller,
                             traces=traces, fcd=fcd, settings=settings)
    command = _command(agent=",".join(agents), routes=",".join(s.id for s in specs), seeds=seeds, out=str(out),
                       controller=controller, checkpoint=checkpoint, density=density, resume=resume or None,
                       overwrite=overwrite or None, settings=str(settings) if settings is not None else None)
    return batch.run_batch(tasks, out, command, workers=workers, backend=backend, address=address, resume=resume,
                           overwrite=overwrite, reuse=reuse_dirs, same_kernels=same_kernels, route_wall_s=route_wall_s,
                           progress=progress)


def make_world(route, seed: int | None = None, *, density: float | None = None, max_sim_s: float | None = None,
               scenarios: str | Path | None = None) -> "Episode":
    """A started world on one route for a loop of one's own: an ``running.episode.Episode``
    (the loop ``run_episode`` drives: the same seed and commands give the same trace).

    ``route``: an id (of ``scenarios``, default the benchmark routes), a ``RouteSpec`` or a route
    file; ``seed``: default the route's own (the one ``runner.py evaluate`` drives first);
    ``density``: default the route's. Use it as a context manager (``with make_world(...) as w``),
    or ``close()`` it: libsumo hosts one simulation per process.

    ``observe()`` -> the ``Observation`` of the current agent step (10 Hz); ``step(Command)`` applies
    a command for 0.1 s and returns the outcome once the route has ended; ``done``; ``score()`` -> the
    score so far (status, RC, IS, DS, infractions); ``trace()`` -> the rows of ``TRACE_COLUMNS``."""
    from .running.episode import Episode, setup_route

    specs = route_specs(route, scenarios)
    if len(specs) != 1:
        raise ConfigError("route", None, f"make_world drives one route; {route!r} names {len(specs)}")
    spec = specs[0]
    ep = Episode(setup_route(spec), spec.seed if seed is None else int(seed), density, max_sim_s=max_sim_s)
    try:
        ep.start()
    except BaseException:
        ep.close()
        raise
    return ep
