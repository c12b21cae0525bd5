"""Does a batch folder's record still come out of today's code on this
machine? Drive again the (route, agent, seed, density) of chosen records
into another folder and compare: the trace hash first (the drive, bit for
bit), then the scores. A record that does not reproduce under the same
agent configuration, world and numerics is stale: a resumed batch would
keep it (its resume key matches) while today's code drives otherwise."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Callable

from ..core import numerics
from ..core.errors import ConfigError
from ..core.paths import ROUTES_DIR
from ..world.route import load_routes
from ..world.simulation import world_signature
from .batch import run_local
from .tasks import Task, agent_config_hashes
from .episode import resume_key
from ..scoring.records import record_name, write_json_atomic
from ..scoring.leaderboard import FAILED

COMPARED = ("status", "route_completion", "infraction_score", "driving_score", "sim_time_s", "steps")


def select(folder: Path, names: list[str] | None = None, per_agent: int = 1,
           agents: list[str] | None = None) -> list[tuple[Path, dict]]:
    """The records to drive again: those named (file names, with or without
    .json), else per agent the ``per_agent`` quickest finished ones (by wall
    time), optionally of ``agents`` only."""
    rec_dir = Path(folder) / "records"
    if not rec_dir.is_dir():
        raise ConfigError(folder, None, "not a batch folder (it has no records/)")
    chosen: list[tuple[Path, dict]] = []
    if names:
        for n in names:
            p = rec_dir / (n if n.endswith(".json") else f"{n}.json")
            if not p.is_file():
                raise ConfigError(p, None, "no such record")
            chosen.append((p, _read(p)))
        return chosen
    by_agent: dict[str, list[tuple[float, Path, dict]]] = {}
    for p in sorted(rec_dir.glob("*.json")):
        rec = _read(p)
        if rec.get("status") in (None, FAILED) or (agents and rec.get("agent") not in agents):
            continue
        by_agent.setdefault(rec["agent"], []).append((float(rec.get("wall_time_s") or 1e12), p, rec))
    for agent in sorted(by_agent):
        chosen.extend((p, rec) for _, p, rec in sorted(by_agent[agent], key=lambda x: (x[0], x[1].name))[:per_agent])
    return chosen


def _read(p: Path) -> dict:
    try:
        rec = json.loads(p.read_text())
    except (OSError, ValueError) as exc:
        raise ConfigError(p, None, f"unreadable record: {exc}") from exc
    for field in ("route_id", "agent", "seed", "density"):
        if field not in rec:
            raise ConfigError(p, field, "missing")
    return rec


def tasks_for(chosen: list[tuple[Path, dict]], out: Path, scenarios: Path = ROUTES_DIR) -> list[Task]:
    """One task per chosen record, as the batch that wrote it planned it:
    the route of that id, the record's agent, seed, density and the keyword
    arguments its agent was made with."""
    specs = {s.id: s for s in load_routes(scenarios)}
    tasks = []
    for p, rec in chosen:
        spec = specs.get(rec["route_id"])
        if spec is None:
            raise ConfigError(p, "route_id", f"no route '{rec['route_id']}' under {scenarios}")
        kwargs = (rec.get("agent_config") or {}).get("kwargs") or None
        cfg = (rec.get("agent_config") or {}).get("config") or {}
        if "checkpoint_sha256" in cfg and "runtime" not in cfg and "plugin" not in (kwargs or {}):
            kwargs = {**(kwargs or {}), "runtime": "torch"}  # a network record from before ONNX Runtime
        name = record_name(spec.id, rec["agent"], int(rec["seed"]))
        tasks.append(Task(spec, rec["agent"], int(rec["seed"]), int(rec.get("repetition") or 0),
                          float(rec["density"]), str(out / "records" / name),
                          str(out / "traces" / name.replace(".json", ".parquet")), None, kwargs))
    return tasks


def compare(old: dict, new: dict, key_now: str | None) -> dict:
    """One record against its rerun. ``reproduces``: the same trace hash;
    ``comparable``: the rerun had the old record's agent configuration,
    world and numerics (otherwise a difference is expected, not stale)."""
    old_key = resume_key(old["agent_config"]) if isinstance(old.get("agent_config"), dict) else None
    same = {"agent_config": old_key is not None and old_key == key_now,
            "world": old.get("world") == world_signature(),
            "numerics": numerics.same_kernels(old)}
    out = {"record": record_name(old["route_id"], old["agent"], int(old["seed"])), "agent": old["agent"],
           "made_by": (old.get("versions") or {}).get("git_commit"),
           "reproduces": new.get("status") != FAILED and old.get("trace_sha256") == new.get("trace_sha256"),
           "comparable": all(same.values()), "same": same,
           "recorded": {k: old.get(k) for k in COMPARED}, "rerun": {k: new.get(k) for k in COMPARED}}
    out["same_scores"] = all(old.get(k) == new.get(k) for k in COMPARED if k != "sim_time_s")
    if new.get("status") == FAILED:
        out["error"] = new.get("reason")
    return out


def reproduce(folder: Path, out: Path, names: list[str] | None = None, per_agent: int = 1,
              agents: list[str] | None = None, workers: int = 1, scenarios: Path = ROUTES_DIR,
              progress: Callable[[str], None] | None = None) -> dict:
    """Drive the chosen records of ``folder`` again into ``out`` and compare;
    writes ``out/reproduce.json`` and returns it."""
    out = Path(out)
    if out.resolve() == Path(folder).resolve():
        raise ConfigError("--out", None, "must be another folder than the one checked")
    chosen = select(Path(folder), names, per_agent, agents)
    tasks = tasks_for(chosen, out, scenarios)
    run_local(tasks, workers, overwrite=True, progress=progress)
    keys = agent_config_hashes(tasks)
    rows = []
    for (_, old), task, key in zip(chosen, tasks, keys):
        new = json.loads(Path(task.record_path).read_text())
        rows.append(compare(old, new, key))
    stale = [r["record"] for r in rows if r["comparable"] and not r["reproduces"]]
    result = {"folder": str(folder), "out": str(out), "numerics": numerics.fingerprint(), "checked": len(rows),
              "reproduced": sum(r["reproduces"] for r in rows),
              "not_comparable": [r["record"] for r in rows if not r["comparable"]],
              "stale": stale, "records": rows}
    write_json_atomic(out / "reproduce.json", result)
    return result
