"""What a batch will cost before it starts: expected wall seconds per task,
from the records already on disk (the committed ``results/*/records`` and
the batch folder's own).

For a task (agent, route) the estimate is, in this order:
1. the median ``wall_time_s`` of that agent's records on that route;
2. the agent's wall seconds per simulated second (summed over its records)
   times the route's median ``sim_time_s`` over every agent's records;
3. the median factor of all agents times the route's simulated time;
4. ``DEFAULT_ROUTE_WALL_S`` for a route no record has driven (random routes).

The records were made on these 2-core machines with one worker per core, so
the estimate is of a loaded worker's time. It orders the work (longest routes
first, so that the last worker is not left alone with a long route; the
paper's cheapest rows first) and seeds the progress bar's ETA, which then
scales it by how fast this machine proves to be."""

from __future__ import annotations

import json
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable

import numpy as np

from ..core.paths import RESULTS_DIR
from .progress import fmt_s


DEFAULT_ROUTE_WALL_S = 120.0
"""the estimate for a route that no record has driven [s]"""
DEFAULT_FACTOR = 0.3
"""wall seconds per simulated second when no record exists at all"""


@dataclass
class CostTable:
    by_task: dict[tuple[str, str], float] = field(default_factory=dict)
    """(agent, route id) -> median wall_time_s"""
    factor: dict[str, float] = field(default_factory=dict)
    """agent -> wall s per simulated s"""
    route_sim_s: dict[str, float] = field(default_factory=dict)
    """route id -> median sim_time_s"""
    records: int = 0

    def estimate(self, agent: str, route_id: str) -> float:
        if (agent, route_id) in self.by_task:
            return self.by_task[(agent, route_id)]
        sim = self.route_sim_s.get(route_id)
        if sim is None:
            return DEFAULT_ROUTE_WALL_S
        f = self.factor.get(agent)
        if f is None:
            f = float(np.median(list(self.factor.values()))) if self.factor else DEFAULT_FACTOR
        return f * sim

    def source(self, agent: str, route_id: str) -> str:
        if (agent, route_id) in self.by_task:
            return "records"
        if route_id not in self.route_sim_s:
            return "default"
        return "factor" if agent in self.factor else "median factor"


def _fields(path: Path) -> tuple | None:
    try:
        r = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    wall, sim = r.get("wall_time_s"), r.get("sim_time_s")
    if not (isinstance(wall, (int, float)) and isinstance(sim, (int, float))) or sim <= 0 or r.get("error"):
        return None  # a failed record measures no drive
    return r.get("agent"), r.get("route_id"), float(wall), float(sim)


def cost_table(folders: Iterable[Path] | None = None) -> CostTable:
    """The table of the records under ``folders`` (default: every
    ``results/*`` folder with records)."""
    if folders is None:
        folders = sorted(p.parent for p in Path(RESULTS_DIR).glob("**/records") if p.is_dir())
    walls: dict = defaultdict(list)
    sums: dict = defaultdict(lambda: [0.0, 0.0])
    sims: dict = defaultdict(list)
    n = 0
    for d in folders:
        for p in sorted(Path(d).glob("records/*.json")):
            f = _fields(p)
            if f is None or not f[0] or not f[1]:
                continue
            agent, route, wall, sim = f
            n += 1
            walls[(agent, route)].append(wall)
            sums[agent][0] += wall
            sums[agent][1] += sim
            sims[route].append(sim)
    return CostTable({k: float(np.median(v)) for k, v in walls.items()},
                     {a: w / s for a, (w, s) in sums.items() if s > 0},
                     {r: float(np.median(v)) for r, v in sims.items()}, n)


_CACHED: CostTable | None = None


def cached_table() -> CostTable:
    """``cost_table()`` of the committed results, read once per process."""
    global _CACHED
    if _CACHED is None:
        _CACHED = cost_table()
    return _CACHED


def estimates(tasks: list, table: CostTable | None = None) -> list[float]:
    """Expected wall seconds of each task (``batch.Task``: its agent and route)."""
    table = table or cost_table()
    return [table.estimate(t.agent, t.spec.id) for t in tasks]


def longest_first(tasks: list, costs: list[float]) -> tuple[list, list[float]]:
    """Tasks (and their costs) ordered by expected cost, longest first: with
    a few workers the batch then ends with short routes, not one long one."""
    order = sorted(range(len(tasks)), key=lambda i: -costs[i])
    return [tasks[i] for i in order], [costs[i] for i in order]


def describe(costs: list[float], workers: int) -> str:
    """'N runs, about X worker-hours, about Y on W workers'."""
    total = float(sum(costs))
    w = max(1, int(workers))
    # the longest task bounds the wall time from below however many workers there are
    wall = max(total / w, max(costs, default=0.0))
    return (f"{len(costs)} run(s), about {total / 3600:.1f} worker-hour(s) from the records' wall times, "
            f"about {fmt_s(wall)} on {w} worker(s)")


def row_costs(tasks: list, table: CostTable | None = None) -> list[dict]:
    """Per agent (a paper row): runs, expected worker-hours, mean seconds per
    run and how many of its estimates come from its own records; cheapest first."""
    table = table or cached_table()
    rows: dict[str, dict] = {}
    for t, c in zip(tasks, estimates(tasks, table)):
        r = rows.setdefault(t.agent, {"agent": t.agent, "runs": 0, "wall_s": 0.0, "from_records": 0})
        r["runs"] += 1
        r["wall_s"] += c
        r["from_records"] += table.source(t.agent, t.spec.id) == "records"
    out = sorted(rows.values(), key=lambda r: r["wall_s"])
    for r in out:
        r["worker_hours"] = round(r["wall_s"] / 3600.0, 2)
        r["s_per_run"] = round(r["wall_s"] / max(r["runs"], 1), 1)
        r["wall_s"] = round(r["wall_s"], 1)
    return out


def format_row_costs(rows: list[dict], workers: int) -> str:
    md = ["| row | runs | expected worker-hours | s per run | estimates from its own records |",
          "| --- | --- | --- | --- | --- |"]
    md += [f"| {r['agent']} | {r['runs']} | {r['worker_hours']:.2f} | {r['s_per_run']:.0f} | {r['from_records']} of "
           f"{r['runs']} |" for r in rows]
    total = sum(r["wall_s"] for r in rows)
    md.append(f"| all | {sum(r['runs'] for r in rows)} | {total / 3600:.2f} | | |")
    md += ["", f"On {max(1, workers)} worker(s): about {total / 3600 / max(1, workers):.1f} hours (the records' wall "
               "times, made with one worker per core on these 2-core machines)."]
    return "\n".join(md)
