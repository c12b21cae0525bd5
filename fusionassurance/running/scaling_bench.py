"""`runner.py bench batch`: how a batch's throughput scales with workers.

The same routes are driven as whole batches (``plan_batch`` + ``run_batch``,
what ``runner.py evaluate`` runs) once per configuration, each into a fresh
temporary folder: by default 1 local worker, 2 local workers, and a local
Ray with 2 workers. Each configuration's wall time runs from the batch's
start to its summary (a Ray's start and stop included), and its speed-up is
its throughput (routes an hour) over the first configuration's. The records
of every configuration are compared with the first's: the same seed must
give the same trace whatever runs it."""

from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path

from ..core.errors import ConfigError
from ..core.paths import ROUTES_DIR
from ..scoring.records import read_records
from ..world.route import load_routes, select_routes
from .batch import plan_batch, run_batch

DEFAULT_ROUTES = "town01_03,town02_04,town03_06,town04_03"
"""four of the network agent's cheapest benchmark routes (3-6 simulated minutes each)"""
DEFAULT_CONFIGS = "local:1,local:2,ray:2"


def parse_configs(text: str) -> list[tuple[str, int]]:
    """'local:1,local:2,ray:2' -> [('local', 1), ('local', 2), ('ray', 2)]."""
    out = []
    for item in [t.strip() for t in text.split(",") if t.strip()]:
        backend, _, workers = item.partition(":")
        if backend not in ("local", "ray") or not workers.isdigit() or int(workers) < 1:
            raise ConfigError("--configs", None, f"'{item}' is not BACKEND:WORKERS (BACKEND local or ray, WORKERS >= 1)")
        out.append((backend, int(workers)))
    if not out:
        raise ConfigError("--configs", None, "no configuration given")
    return out


def bench_batch(routes: str = DEFAULT_ROUTES, agent: str = "fusionassurance", configs: str = DEFAULT_CONFIGS,
                scenarios: str | Path = ROUTES_DIR, progress=None) -> dict:
    specs = select_routes(load_routes(scenarios), routes)
    plan = parse_configs(configs)
    say = progress or (lambda line: None)
    rows: list[dict] = []
    first: dict | None = None
    for backend, workers in plan:
        with tempfile.TemporaryDirectory(prefix="fa-bench-batch-") as tmp:
            out = Path(tmp) / "batch"
            tasks = plan_batch(specs, agent, out, seeds=1, traces=False)
            say(f"{backend} x {workers}: {len(tasks)} route(s)")
            load = os.getloadavg()[0]
            t0 = time.monotonic()
            run_batch(tasks, out, command=["runner.py", "bench", "batch"], workers=workers, backend=backend,
                      progress=say)
            wall = time.monotonic() - t0
            recs = {r["route_id"]: r for r in read_records(out)}
        traces = {k: r.get("trace_sha256") for k, r in recs.items()}
        row = {"backend": backend, "workers": workers, "routes": len(recs), "wall_s": round(wall, 2),
               "routes_per_hour": round(3600 * len(recs) / wall, 2),
               "route_wall_s_sum": round(sum(r.get("wall_time_s") or 0.0 for r in recs.values()), 2),
               "sim_s_sum": round(sum(r.get("sim_time_s") or 0.0 for r in recs.values()), 2),
               "statuses": {k: r["status"] for k, r in sorted(recs.items())},
               "traces": {k: (v or "")[:16] for k, v in sorted(traces.items())},
               "load_average_before": round(load, 2)}
        if first is None:
            first = {"traces": traces, "rate": row["routes_per_hour"]}
        row["speedup_vs_first"] = round(row["routes_per_hour"] / first["rate"], 3)
        row["same_traces_as_first"] = traces == first["traces"]
        rows.append(row)
    return {"agent": agent, "routes": [s.id for s in specs], "cpu_count": os.cpu_count(), "configs": rows}
