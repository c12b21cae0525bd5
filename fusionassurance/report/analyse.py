"""Analyses of a batch folder's records and traces: ``runner.py analyse
speed|standstill|lateral|failures|kernels|ablation DIR``.

Each analysis is a function returning plain data (what ``--json`` prints) and
a ``format_*`` function turning it into the Markdown table README and the
results folders quote. They read only what a batch writes: ``records/*.json``
and, where traces were kept, ``traces/*.parquet`` (git keeps no traces: drive
the folder's routes first, the folder's README says with which command).

- ``speed``: wall time per simulated second, per agent and per CPU model.
- ``standstill``: how long each agent stands while its planner sees no reason
  to (no red light, no stop sign, no object) and its waypoints say stand.
- ``lateral``: how far from the route's centre the ego drives while moving.
- ``failures``: per route, why it did not complete, its first infraction, and
  for a stuck route the last 30 s of planner and controller state.
- ``kernels``: how much outcomes move when only the numerical kernels change
  (records without a numerics fingerprint at an old commit against today's).
- ``ablation``: every row against a base row on the pairs both drove; a row
  ``BASE+mpc_pf-no-SWITCH`` names the switch it turned off (issue 28).
"""

from __future__ import annotations

import collections
import json
import subprocess
from pathlib import Path

import numpy as np

from ..core.errors import ConfigError
from ..scoring.records import read_records

STANDING_MPS = 0.1
"""below this speed the ego stands"""
PLANNED_STAND_MPS = 0.4
"""waypoints implying less than this speed say stand (2nd waypoint gap / 0.5 s)"""
MOVING_MPS = 1.0
"""lateral offsets count while the ego moves faster than this"""
FAR_LATERAL_M = 3.0
"""an offset beyond this is off the route's lane (a lane is about 3.5 m wide)"""
STUCK_WINDOW_S = 30.0
"""failures: the window before a stuck route's end whose state is summarised"""
STUCK = ("blocked", "deadlock", "timeout")
MOVED_DS = 10.0
"""ablation: a run whose DS differs from the base's by this much or more is listed (``moved``) [DS points]"""


def _folder(d: str | Path) -> Path:
    d = Path(d)
    if not (d / "records").is_dir():
        raise ConfigError(d, "records", "not a batch folder: it has no records/ directory")
    return d


def _records(d: Path, agent: str | None = None, seed: int | None = None) -> list[dict]:
    recs = [r for r in read_records(d) if agent is None or r.get("agent") == agent]
    return [r for r in recs if seed is None or paper_seed(r.get("seed")) == seed]


def paper_seed(traffic_seed) -> int | None:
    """The paper seed K (1-based) a traffic seed belongs to: runs of seed K use
    route index + 1000 (K - 1) (``batch.seeds_for``)."""
    return None if traffic_seed is None else int(traffic_seed) // 1000 + 1


def trace_path(d: Path, rec: dict) -> Path:
    return d / "traces" / f"{rec['route_id']}__{rec['agent']}__s{rec['seed']}.parquet"


def _read_trace(path: Path, columns: list[str]):
    """The trace's columns that exist (missing ones, e.g. a non-network agent's
    planner fields, are NaN); None when the file is absent."""
    import pyarrow.parquet as pq  # lazy: loads pyarrow

    if not path.is_file():
        return None
    have = set(pq.read_schema(path).names)
    t = pq.read_table(path, columns=[c for c in columns if c in have]).to_pandas()
    for c in columns:
        if c not in t:
            t[c] = np.nan
    return t


def _dt(t) -> np.ndarray:
    """Each row's share of simulated time (the step before it)."""
    ts = t["t"].to_numpy(float)
    return np.diff(ts, prepend=ts[0] - (ts[1] - ts[0] if len(ts) > 1 else 0.0)) if len(ts) else ts


# --- speed -----------------------------------------------------------------------------------------------------

def speed(d: str | Path, agent: str | None = None, seed: int | None = None) -> dict:
    """Wall seconds per simulated second per (agent, CPU): wall_time_s summed
    over sim_time_s, so long routes weigh by their length."""
    d = _folder(d)
    sums: dict = collections.defaultdict(lambda: [0, 0.0, 0.0])
    for r in _records(d, agent, seed):
        if not r.get("sim_time_s"):
            continue  # a failed record drove nothing
        s = sums[(r["agent"], str((r.get("numerics") or {}).get("cpu")))]
        s[0] += 1
        s[1] += float(r.get("wall_time_s") or 0.0)
        s[2] += float(r["sim_time_s"])
    rows = [{"agent": a, "cpu": cpu, "runs": n, "wall_s": round(w, 1), "sim_s": round(t, 1),
             "wall_s_per_sim_s": round(w / t, 3)} for (a, cpu), (n, w, t) in sorted(sums.items())]
    return {"folder": str(d), "agent": agent, "seed": seed, "rows": rows}


def format_speed(res: dict) -> str:
    md = ["| agent | CPU | runs | wall s | sim s | wall s per sim s |", "| --- | --- | --- | --- | --- | --- |"]
    md += [f"| {r['agent']} | {r['cpu']} | {r['runs']} | {r['wall_s']:.0f} | {r['sim_s']:.0f} | "
           f"{r['wall_s_per_sim_s']:.3f} |" for r in res["rows"]]
    return "\n".join(md)


# --- standstill ------------------------------------------------------------------------------------------------

_STAND_COLS = ["t", "vx", "dbg_p_red_light", "dbg_p_stop_sign", "dbg_objects", "dbg_planned_speed_mps"]


def standstill(d: str | Path, agent: str | None = None, seed: int | None = None) -> dict:
    """Per agent, shares of simulated time: standing; standing with waypoints
    that say stand; the same with no red light or stop sign seen (p < 0.5); and
    "for nothing", with no object in the planner's BEV either. Only agents whose
    traces carry the planner's fields (network and oracle rows) are counted."""
    d = _folder(d)
    rows: dict = collections.defaultdict(lambda: np.zeros(6))  # traces, sim, standing, slow, no sign, nothing
    missing = 0
    for r in _records(d, agent, seed):
        t = _read_trace(trace_path(d, r), _STAND_COLS)
        if t is None:
            missing += 1
            continue
        if t["dbg_planned_speed_mps"].isna().all() or not len(t):
            continue
        dt = _dt(t)
        standing = (t["vx"].abs() < STANDING_MPS).to_numpy()
        slow = standing & (t["dbg_planned_speed_mps"] < PLANNED_STAND_MPS).to_numpy()
        no_sign = slow & ((t["dbg_p_red_light"] < 0.5) & (t["dbg_p_stop_sign"] < 0.5)).to_numpy()
        nothing = no_sign & (t["dbg_objects"] == 0).to_numpy()
        rows[r["agent"]] += [1, dt.sum(), dt[standing].sum(), dt[slow].sum(), dt[no_sign].sum(), dt[nothing].sum()]
    out = []
    for a, (n, sim, st, slow, no_sign, nothing) in sorted(rows.items()):
        pct = (lambda x: round(100.0 * x / sim, 1)) if sim else (lambda x: 0.0)
        out.append({"agent": a, "traces": int(n), "sim_s": round(float(sim), 1), "standing_pct": pct(st),
                    "standing_planned_stop_pct": pct(slow), "no_sign_pct": pct(no_sign),
                    "for_nothing_pct": pct(nothing)})
    return {"folder": str(d), "seed": seed, "records_without_trace": missing, "rows": out}


def format_standstill(res: dict) -> str:
    md = ["| agent | traces | sim time (s) | standing | standing, waypoints < 0.4 m/s | the same, no red light or "
          "stop sign | standing for nothing (no object either) |", "| --- | --- | --- | --- | --- | --- | --- |"]
    md += [f"| {r['agent']} | {r['traces']} | {r['sim_s']:.0f} | {r['standing_pct']:.0f} % | "
           f"{r['standing_planned_stop_pct']:.0f} % | {r['no_sign_pct']:.0f} % | {r['for_nothing_pct']:.0f} % |"
           for r in res["rows"]]
    if res["records_without_trace"]:
        md.append(f"\n{res['records_without_trace']} record(s) have no trace and are not counted.")
    return "\n".join(md)


# --- lateral ---------------------------------------------------------------------------------------------------

def lateral(dirs: list[str | Path], agent: str | None = None) -> dict:
    """Per folder and agent: the median |lateral offset| from the route's centre
    while moving, and the share of moving time beyond FAR_LATERAL_M."""
    out = []
    for d in dirs:
        d = _folder(d)
        per: dict = collections.defaultdict(list)
        for r in _records(d, agent):
            t = _read_trace(trace_path(d, r), ["t", "lateral_m", "vx"])
            if t is not None:
                per[r["agent"]].append(np.abs(t["lateral_m"].to_numpy(float)[t["vx"].to_numpy(float) > MOVING_MPS]))
        if not per:
            out.append({"folder": str(d), "agent": agent, "traces": 0})
        for a, parts in sorted(per.items()):
            lat = np.concatenate(parts) if parts else np.zeros(0)
            out.append({"folder": str(d), "agent": a, "traces": len(parts),
                        "median_abs_lateral_m": round(float(np.median(lat)), 3) if lat.size else None,
                        "beyond_3m_pct": round(100.0 * float((lat > FAR_LATERAL_M).mean()), 1) if lat.size else None})
    return {"rows": out}


def format_lateral(res: dict) -> str:
    md = ["| folder | agent | traces | median abs lateral while moving (m) | beyond 3 m (share of moving time) |",
          "| --- | --- | --- | --- | --- |"]
    for r in res["rows"]:
        if not r["traces"]:
            md.append(f"| {r['folder']} | {r['agent'] or '-'} | 0 (no traces: drive the routes first) | - | - |")
        elif r["median_abs_lateral_m"] is None:
            md.append(f"| {r['folder']} | {r['agent']} | {r['traces']} | (never moving) | - |")
        else:
            md.append(f"| {r['folder']} | {r['agent']} | {r['traces']} | {r['median_abs_lateral_m']:.2f} | "
                      f"{r['beyond_3m_pct']:.0f} % |")
    return "\n".join(md)


# --- failures --------------------------------------------------------------------------------------------------

_STUCK_COLS = ["t", "vx", "lateral_m", "dbg_planned_speed_mps", "dbg_p_red_light", "dbg_ctrl_obstacles_in_field",
               "dbg_ctrl_front_gap_m"]


def _blocker(b) -> str:
    return str(b.get("id", b)) if isinstance(b, dict) else str(b)


def _infraction_key(i: dict) -> str:
    if i.get("type", "").startswith("collision"):
        d = i.get("detail") or {}
        fault = {True: "at fault", False: "not at fault"}.get(d.get("ego_at_fault"), "fault unknown")
        moving = "ego standing" if (d.get("ego_speed_mps") is not None and d["ego_speed_mps"] < 0.5) else "ego moving"
        return f"{i['type']} ({fault}, {moving})"
    kind = (i.get("detail") or {}).get("kind")
    return f"{i.get('type')} ({kind})" if kind else str(i.get("type"))


def _stuck_state(t, end_t: float) -> dict:
    m = (t["t"] > end_t - STUCK_WINDOW_S).to_numpy()

    def med(c):
        v = t[c].to_numpy(float)[m]
        v = v[np.isfinite(v)]
        return round(float(np.median(v)), 2) if v.size else None

    return {"planned_speed_mps": med("dbg_planned_speed_mps"), "p_red_light": med("dbg_p_red_light"),
            "obstacles_in_field": med("dbg_ctrl_obstacles_in_field"), "front_gap_m": med("dbg_ctrl_front_gap_m"),
            "abs_lateral_m": round(float(np.abs(t["lateral_m"].to_numpy(float)[m]).mean()), 2) if m.any() else None}


def failures(d: str | Path, agent: str | None = None, include_completed: bool = False) -> dict:
    """Per route that did not complete (every route with ``include_completed``):
    its status and reason, RC, its first infraction, what blocked it, how many
    contacts the world logged, and for a stuck route (blocked, deadlock,
    timeout) with a trace the medians of its last STUCK_WINDOW_S: the planned
    speed, the red-light probability, the obstacles the MPC kept, the front gap
    and |lateral|. Also the outcome and infraction counts per agent."""
    d = _folder(d)
    recs = _records(d, agent)
    routes, per_agent = [], {}
    for r in sorted(recs, key=lambda r: (r.get("agent", ""), r.get("route_id", ""), r.get("seed", 0))):
        a = per_agent.setdefault(r.get("agent"), {"runs": 0, "status": collections.Counter(),
                                                 "infractions": collections.Counter()})
        a["runs"] += 1
        a["status"][r.get("status")] += 1
        infs = sorted(r.get("infractions") or [], key=lambda i: i.get("t", 0.0))
        a["infractions"].update(_infraction_key(i) for i in infs)
        if r.get("status") == "completed" and not include_completed:
            continue
        first = infs[0] if infs else None
        row = {"agent": r.get("agent"), "route_id": r.get("route_id"), "seed": r.get("seed"),
               "status": r.get("status"), "route_completion": r.get("route_completion"),
               "driving_score": r.get("driving_score"),
               "why": r.get("error") or r.get("reason") or "", "standing_since_t": r.get("standing_since_t"),
               "blocked_by": [_blocker(b) for b in (r.get("blocked_by") or [])][:3],
               "contacts": len((r.get("world_log") or {}).get("contacts") or []),
               "first_infraction": None if first is None else {
                   "type": first.get("type"), "t": first.get("t"), "actor": first.get("actor_id") or None,
                   "what": _infraction_key(first)},
               "last_30s": None}
        if r.get("status") in STUCK:
            t = _read_trace(trace_path(d, r), _STUCK_COLS)
            if t is not None and len(t):
                row["last_30s"] = _stuck_state(t, float(r.get("end_t") or t["t"].iloc[-1]))
        routes.append(row)
    agents = {k: {"runs": v["runs"], "status": dict(v["status"]), "infractions": dict(sorted(v["infractions"].items()))}
              for k, v in sorted(per_agent.items(), key=lambda kv: str(kv[0]))}
    return {"folder": str(d), "agents": agents, "routes": routes}


def _f(x, fmt="{:.1f}") -> str:
    return "-" if x is None else fmt.format(x)


def format_failures(res: dict) -> str:
    md = []
    for a, s in res["agents"].items():
        done = s["status"].get("completed", 0)
        md.append(f"**{a}**: {s['runs']} run(s), {done} completed; "
                  + ", ".join(f"{k} {v}" for k, v in sorted(s["status"].items()) if k != "completed"))
        if s["infractions"]:
            md.append("infractions: " + "; ".join(f"{k} {v}" for k, v in s["infractions"].items()))
        md.append("")
    if not res["routes"]:
        md.append("Every route completed.")
        return "\n".join(md)
    md += ["| agent | route | seed | status | RC | why | first infraction | contacts | last 30 s: planned v, "
           "p(red), obstacles in field, front gap, abs lateral |", "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in res["routes"]:
        why = r["why"] + (f"; blocked by {', '.join(r['blocked_by'])}" if r["blocked_by"] and "blocked by" not in
                          r["why"] else "")
        fi = r["first_infraction"]
        fi_s = "-" if fi is None else f"{fi['what']} at t={fi['t']:.1f}s" + (f" ({fi['actor']})" if fi["actor"] else "")
        s = r["last_30s"]
        s_s = "-" if s is None else (f"{_f(s['planned_speed_mps'], '{:.2f}')} m/s, {_f(s['p_red_light'], '{:.2f}')}, "
                                     f"{_f(s['obstacles_in_field'], '{:.0f}')}, {_f(s['front_gap_m'])} m, "
                                     f"{_f(s['abs_lateral_m'])} m")
        md.append(f"| {r['agent']} | {r['route_id']} | {r['seed']} | {r['status']} | {_f(r['route_completion'])} | "
                  f"{why} | {fi_s} | {r['contacts']} | {s_s} |")
    return "\n".join(md)


# --- kernels ---------------------------------------------------------------------------------------------------

def _git(repo: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(["git", *args], cwd=repo, capture_output=True, text=True)


def kernels(d: str | Path, old: str = "1c82a3f") -> dict:
    """The folder's records made before the numerics fingerprint (as committed
    at ``old``) against the same records driven again with one (a ``numerics``
    field): same tasks, same seeds, only the kernels' rounding differs. Per
    agent: pairs, identical traces, outcome flips, mean |DS change| per route,
    and the row's DS and RC means either way."""
    d = _folder(d).resolve()
    top = _git(d, "rev-parse", "--show-toplevel")
    if top.returncode:
        raise ConfigError(d, None, "not inside a git checkout: the old records come from git history")
    repo = Path(top.stdout.strip())
    if _git(repo, "rev-parse", "--verify", f"{old}^{{commit}}").returncode:
        raise ConfigError("--old", None, f"no such commit {old!r}")
    rel = d.relative_to(repo).as_posix()
    rows: dict = collections.defaultdict(list)
    for p in sorted((d / "records").glob("*.json")):
        new = json.loads(p.read_text())
        if not isinstance(new.get("numerics"), dict):
            continue  # not driven again with a fingerprint yet
        shown = _git(repo, "show", f"{old}:{rel}/records/{p.name}")
        if shown.returncode:
            continue
        was = json.loads(shown.stdout)
        if isinstance(was.get("numerics"), dict):
            continue
        rows[new["agent"]].append((was, new))
    out = []
    for a, pairs in sorted(rows.items()):
        n = len(pairs)
        mean = (lambda side, k: round(sum(float(r[k]) for r in side) / n, 2))
        olds, news = [p[0] for p in pairs], [p[1] for p in pairs]
        out.append({"agent": a, "pairs": n, "identical_traces": sum(o.get("trace_sha256") == w.get("trace_sha256")
                                                                     for o, w in pairs),
                    "outcome_changed": sum(o.get("status") != w.get("status") for o, w in pairs),
                    "mean_abs_ds_change": round(sum(abs(o["driving_score"] - w["driving_score"]) for o, w in pairs)
                                                / n, 2),
                    "ds_old": mean(olds, "driving_score"), "ds_new": mean(news, "driving_score"),
                    "rc_old": mean(olds, "route_completion"), "rc_new": mean(news, "route_completion")})
    return {"folder": str(d), "old": old, "rows": out}


def format_kernels(res: dict) -> str:
    md = [f"old records: {res['old']}; new: {res['folder']}/records with a numerics fingerprint", "",
          "| row | pairs | identical traces | outcome changed | mean abs DS change per route | DS old -> new | "
          "RC old -> new |", "| --- | --- | --- | --- | --- | --- | --- |"]
    md += [f"| {r['agent']} | {r['pairs']} | {r['identical_traces']} | {r['outcome_changed']} | "
           f"{r['mean_abs_ds_change']:.1f} | {r['ds_old']:.1f} -> {r['ds_new']:.1f} | {r['rc_old']:.1f} -> "
           f"{r['rc_new']:.1f} |" for r in res["rows"]]
    if not res["rows"]:
        md.append("| (no pairs: no record here has a numerics fingerprint and an old version without one) | | | | | | |")
    return "\n".join(md)


# ------------------------------------------------------------------- ablation
def ablation(d: str | Path, base: str = "oracle-mpc-pf") -> dict:
    """Every row of a batch folder against ``base`` on the (route, seed) pairs both drove: the row's RC, IS, DS,
    completed count and at-fault contacts there, the base's DS on the same pairs, and the difference. A row
    ``BASE+PRESET-no-A-no-B`` (``control.switches``) is the base with switches A and B off (``-with-A``: on): its
    line names them,
    so the table is the ablation of the base's additions (and ``oracle-mpc-pf-paper``, all of ours off, is one
    more line); the expert's line is the ladder's top."""
    from ..control import switches  # lazy: only this analysis reads the controller switches

    recs = _records(_folder(d))
    by_agent: dict[str, dict] = collections.defaultdict(dict)
    for r in recs:
        by_agent[r.get("agent")][(r.get("route_id"), r.get("seed"))] = r
    if base not in by_agent:
        raise ConfigError(d, "agent", f"no records of the base row '{base}' (rows here: {', '.join(sorted(by_agent))})")
    ref = by_agent[base]

    def stats(rows: list[dict]) -> dict:
        n = len(rows)
        mean = (lambda k: round(float(np.mean([float(r.get(k) or 0.0) for r in rows])), 3)) if n else (lambda k: None)
        at_fault = sum(1 for r in rows for i in r.get("infractions") or []
                       if str(i.get("type", "")).startswith("collision") and (i.get("detail") or {}).get("ego_at_fault"))
        return {"n": n, "route_completion": mean("route_completion"), "infraction_score": mean("infraction_score"),
                "driving_score": mean("driving_score"),
                "completed": sum(1 for r in rows if r.get("status") == "completed"), "at_fault_collisions": at_fault}

    out = []
    for agent in sorted(by_agent):
        pairs = sorted(set(by_agent[agent]) & set(ref), key=str)
        row = stats([by_agent[agent][p] for p in pairs])
        base_row = stats([ref[p] for p in pairs])
        preset = agent.split("+", 1)[1] if agent.startswith(base + "+") else None
        split = switches.split_derived(preset) if preset else None
        off = [n for op, n in split[1] if op == "no"] if split else []
        on = [n for op, n in split[1] if op == "with"] if split else []
        moved = [{"route_id": p[0], "seed": p[1], "status": by_agent[agent][p].get("status"),
                  "driving_score": round(float(by_agent[agent][p].get("driving_score") or 0.0), 1),
                  "base_status": ref[p].get("status"), "base_driving_score": round(float(ref[p].get("driving_score") or 0.0), 1)}
                 for p in pairs if abs(float(by_agent[agent][p].get("driving_score") or 0.0)
                                       - float(ref[p].get("driving_score") or 0.0)) >= MOVED_DS]
        out.append({"agent": agent, "switches_off": off, "switches_on": on,
                    "what": "; ".join(switches.BY_NAME[n].what for n in off + on if n in switches.BY_NAME),
                    **row, "base_driving_score": base_row["driving_score"],
                    "delta_driving_score": None if row["driving_score"] is None else
                    round(row["driving_score"] - base_row["driving_score"], 3),
                    "better": sum(1 for m in moved if m["driving_score"] > m["base_driving_score"]),
                    "worse": sum(1 for m in moved if m["driving_score"] < m["base_driving_score"]),
                    "moved": sorted(moved, key=lambda m: m["driving_score"] - m["base_driving_score"])})
    return {"dir": str(d), "base": base, "rows": out}


def format_ablation(res: dict) -> str:
    head = (f"Each row against `{res['base']}` on the (route, seed) pairs both drove "
            "(`runner.py analyse ablation DIR --base AGENT`):\n\n"
            f"| row | switches | pairs | RC | IS | DS | base DS, same pairs | DS - base | better / worse by {MOVED_DS:.0f}+ DS "
            "| completed | at-fault contacts |\n"
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n")
    lines = []
    for r in res["rows"]:
        if not r["n"]:
            continue
        f = (lambda v: "—" if v is None else f"{v:.1f}")
        named = [f"`{n}` off" for n in r["switches_off"]] + [f"`{n}` on" for n in r["switches_on"]]
        lines.append(f"| `{r['agent']}` | {', '.join(named) or '—'} | {r['n']} | "
                     f"{f(r['route_completion'])} | {r['infraction_score']:.3f} | {f(r['driving_score'])} | "
                     f"{f(r['base_driving_score'])} | {r['delta_driving_score']:+.1f} | {r['better']} / {r['worse']} | "
                     f"{r['completed']} | "
                     f"{r['at_fault_collisions']} |")
    return head + "\n".join(lines) + "\n"


def nets(dirs: list[str | Path], agent: str | None = None) -> dict:
    """Per network of the folders' records (random routes on networks users bring, issue 32): routes driven,
    completed, the outcomes, the agent's mean speed (distance along the route / time driven) against the mean
    speed of SUMO's cars and vans on the route's edges over the same runs (``world_log.route_traffic``, weighted
    by its samples), and the background vehicles taken out of gridlocks."""
    by_net: dict[str, list[dict]] = collections.defaultdict(list)
    for d in dirs:
        for r in _records(_folder(d), agent):
            by_net[str(r.get("town"))].append(r)
    rows = []
    for net, recs in sorted(by_net.items()):
        dist = sum(float(r.get("route_completion") or 0.0) / 100.0 * float(r.get("route_length_m") or 0.0)
                   for r in recs)
        time = sum(float(r.get("sim_time_s") or 0.0) for r in recs)
        tr = [(r.get("world_log") or {}).get("route_traffic") or {} for r in recs]
        n_tr = sum(int(t.get("samples") or 0) for t in tr)
        v_tr = (sum(float(t["mean_speed_mps"]) * int(t["samples"]) for t in tr if t.get("samples")) / n_tr
                if n_tr else None)
        v_ego = dist / time if time else None
        removed = [len((r.get("world_log") or {}).get("gridlock_removed") or []) for r in recs]
        per_route = [float(r.get("route_completion") or 0.0) / 100.0 * float(r.get("route_length_m") or 0.0)
                     / float(r["sim_time_s"]) / float(t["mean_speed_mps"]) for r, t in zip(recs, tr)
                     if t.get("mean_speed_mps") and r.get("sim_time_s")]
        rows.append({"net": net, "agents": sorted({str(r.get("agent")) for r in recs}), "runs": len(recs),
                     "completed": sum(1 for r in recs if r.get("status") == "completed"),
                     "outcomes": dict(collections.Counter(str(r.get("status")) for r in recs)),
                     "driving_score": round(float(np.mean([float(r.get("driving_score") or 0.0) for r in recs])), 1),
                     "ego_mean_speed_mps": None if v_ego is None else round(v_ego, 2),
                     "traffic_mean_speed_mps": None if v_tr is None else round(v_tr, 2),
                     "pace": None if not (v_ego and v_tr) else round(v_ego / v_tr, 3),
                     "median_route_pace": round(float(np.median(per_route)), 3) if per_route else None,
                     "gridlock_removed": sum(removed),
                     "longest_removed_stand_s": max((float(g.get("stood_s") or 0.0) for r in recs for g in
                                                     (r.get("world_log") or {}).get("gridlock_removed") or []),
                                                    default=None),
                     "longest_stand_s": max((float(r.get("sim_time_s") or 0) - float(r["standing_since_t"])
                                             for r in recs if r.get("standing_since_t") is not None), default=0.0)})
    return {"dirs": [str(d) for d in dirs], "rows": rows}


def format_nets(res: dict) -> str:
    head = ("| network | agent | runs | completed | outcomes | DS | its mean speed m/s | SUMO cars' on the same edges "
            "m/s | pace | median pace of a route | background vehicles taken out of gridlocks | the longest they had "
            "stood s |\n"
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n")
    f = (lambda v, fmt="{:.2f}": "—" if v is None else fmt.format(v))
    lines = [f"| {r['net']} | {', '.join(r['agents'])} | {r['runs']} | {r['completed']} ({r['completed'] / r['runs']:.0%}) | "
             f"{', '.join(f'{k} {v}' for k, v in sorted(r['outcomes'].items()))} | {r['driving_score']:.1f} | "
             f"{f(r['ego_mean_speed_mps'])} | {f(r['traffic_mean_speed_mps'])} | {f(r['pace'], '{:.0%}')} | "
             f"{f(r['median_route_pace'], '{:.0%}')} | "
             f"{r['gridlock_removed']} | {f(r.get('longest_removed_stand_s'), '{:.0f}')} |" for r in res["rows"]]
    return head + "\n".join(lines) + "\n"


ANALYSES = ("speed", "standstill", "lateral", "failures", "kernels", "ablation", "nets")


def run(name: str, dirs: list[str], agent: str | None = None, seed: int | None = None, old: str = "1c82a3f",
        include_completed: bool = False, base: str = "oracle-mpc-pf") -> tuple[dict, str]:
    """One analysis by name: (data, Markdown)."""
    if name == "lateral":
        res = lateral(dirs, agent)
        return res, format_lateral(res)
    if name == "nets":
        res = nets(dirs, agent)
        return res, format_nets(res)
    if len(dirs) != 1:
        raise ConfigError("DIR", None, f"analyse {name} takes one batch folder, got {len(dirs)}")
    if name == "speed":
        res = speed(dirs[0], agent, seed)
        return res, format_speed(res)
    if name == "standstill":
        res = standstill(dirs[0], agent, seed)
        return res, format_standstill(res)
    if name == "failures":
        res = failures(dirs[0], agent, include_completed)
        return res, format_failures(res)
    if name == "kernels":
        res = kernels(dirs[0], old)
        return res, format_kernels(res)
    if name == "ablation":
        res = ablation(dirs[0], base)
        return res, format_ablation(res)
    raise ConfigError("analysis", None, f"unknown analysis {name!r}; one of {', '.join(ANALYSES)}")
