"""Traffic-density stress test: ``runner.py stress --agent A[,B]
--densities 0.5,1,2,3 --routes ...``. One batch evaluation per density
(``DIR/d<density>/``, the same records and traces as ``evaluate``), then
one row per agent x density: DS, RC, deadlock, blocked and collision
rates, and the compute per step from the records' wall-time split and the
traces (SUMO step, ground-truth observation, agent step, the MPC's solve,
the network's inference, the actors seen and the obstacles the MPC's field
holds). Written as stress.md, stress.json and stress.png."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from ..running.batch import plan_tasks, run_local
from ..running.sensor_bench import run_benchmark
from ..scoring.records import read_records, write_json_atomic


COLLISIONS = ("collision_vehicle", "collision_pedestrian", "collision_static")


def density_dir(out: Path, density: float) -> Path:
    return Path(out) / f"d{density:g}"


def run_stress(specs: list, agents: list[str], densities: list[float], out: Path, seeds: int = 1,
               workers: int = 1, resume: bool = True, sensor_frames: int = 0, progress=None) -> dict:
    """Run (or resume) one batch per density, then write the tables."""
    out = Path(out)
    for d in densities:
        dd = density_dir(out, d)
        tasks = plan_tasks(specs, agents, seeds, d, dd, traces=True)
        run_local(tasks, workers, overwrite=not resume, progress=progress)
    sensors = None
    if sensor_frames > 0:
        sensors = run_benchmark(densities=tuple(densities), frames=sensor_frames, route_id=specs[0].id)
    return write_stress(out, agents, densities, sensors=sensors, route_ids=[s.id for s in specs])


def _trace_stats(trace_paths: list[Path]) -> dict:
    import pandas as pd  # lazy: loads pandas

    cols = {"solve": "dbg_solve_ms", "infer": "dbg_infer_ms", "agent": "wall_agent_ms", "observe": "wall_observe_ms",
            "actors": "n_actors", "field": "dbg_ctrl_obstacles_in_field", "objects": "dbg_objects"}
    vals: dict[str, list[np.ndarray]] = {k: [] for k in cols}
    for p in trace_paths:
        if not p.is_file():
            continue
        df = pd.read_parquet(p, columns=None)
        for k, c in cols.items():
            if c in df:
                v = pd.to_numeric(df[c], errors="coerce").to_numpy(dtype=np.float64)
                vals[k].append(v[np.isfinite(v)])
    out = {}
    for k, parts in vals.items():
        v = np.concatenate(parts) if parts else np.zeros(0)
        if k in ("actors", "field", "objects"):
            out[f"{k}_mean"] = round(float(v.mean()), 2) if len(v) else None
            out[f"{k}_max"] = round(float(v.max()), 1) if len(v) else None
        else:
            out[f"{k}_median_ms"] = round(float(np.median(v)), 3) if len(v) else None
            out[f"{k}_p95_ms"] = round(float(np.percentile(v, 95)), 3) if len(v) else None
    return out


def stress_row(records: list[dict], trace_paths: list[Path]) -> dict:
    n = len(records)
    if n == 0:
        return {"n": 0}
    status = [r.get("status") for r in records]
    km = sum(float(r.get("metrics", {}).get("distance_driven_m", 0.0) or 0.0) for r in records) / 1000.0
    coll = [sum(1 for i in r.get("infractions", []) if i.get("type") in COLLISIONS) for r in records]
    sumo_ms, obs_ms, agent_ms, score_ms = [], [], [], []
    for r in records:
        w = r.get("wall_split_s") or {}
        steps, asteps = w.get("steps") or 0, w.get("agent_steps") or 0
        if steps:
            sumo_ms.append(1e3 * w.get("sumo_s", 0.0) / steps)
            score_ms.append(1e3 * w.get("scoring_s", 0.0) / steps)
        if asteps:
            obs_ms.append(1e3 * w.get("observation_s", 0.0) / asteps)
            agent_ms.append(1e3 * w.get("agent_s", 0.0) / asteps)
    mean = lambda xs: round(float(np.mean(xs)), 3) if xs else None  # noqa: E731
    row = {
        "n": n,
        "driving_score": round(float(np.mean([r.get("driving_score", 0.0) for r in records])), 2),
        "route_completion": round(float(np.mean([r.get("route_completion", 0.0) for r in records])), 2),
        "infraction_score": round(float(np.mean([r.get("infraction_score", 1.0) for r in records])), 3),
        "completed_rate": round(status.count("completed") / n, 3),
        "deadlock_rate": round(status.count("deadlock") / n, 3),
        "blocked_rate": round(status.count("blocked") / n, 3),
        "timeout_rate": round(status.count("timeout") / n, 3),
        "failed": status.count("failed"),
        "collision_rate": round(sum(c > 0 for c in coll) / n, 3),
        "collisions": int(sum(coll)),
        "collisions_per_km": round(sum(coll) / km, 3) if km > 0 else None,
        "km": round(km, 3),
        "sumo_ms_per_step": mean(sumo_ms), "scoring_ms_per_step": mean(score_ms),
        "observation_ms_per_agent_step": mean(obs_ms), "agent_ms_per_agent_step": mean(agent_ms),
    }
    row.update(_trace_stats(trace_paths))
    return row


def write_stress(out: Path, agents: list[str], densities: list[float], sensors: dict | None = None,
                 route_ids: list[str] | None = None) -> dict:
    out = Path(out)
    rows = []
    for d in densities:
        dd = density_dir(out, d)
        recs = [r for r in read_records(dd) if not route_ids or r.get("route_id") in route_ids]
        for a in agents:
            mine = [r for r in recs if r.get("agent") == a]
            traces = [dd / "traces" / f"{r['route_id']}__{a}__s{r['seed']}.parquet" for r in mine]
            row = {"agent": a, "density": d, **stress_row(mine, traces)}
            if sensors is not None:
                dens = sensors.get("densities", {})
                s = dens.get(f"{d:g}") or dens.get(str(d)) or dens.get(d) or {}
                row["sensors_ms"] = _sensor_total(s)
            rows.append(row)
    data = {"agents": agents, "densities": densities, "routes": route_ids, "rows": rows, "sensor_bench": sensors}
    write_json_atomic(out / "stress.json", data)
    (out / "stress.md").write_text(stress_markdown(data))
    try:
        stress_plot(data, out / "stress.png")
    except Exception as exc:  # noqa: BLE001 - a plot must not lose the tables
        data["plot_error"] = str(exc)
    return data


def _sensor_total(s: dict) -> float | None:
    """Median CPU time of one frame of all sensors (the bench's 'total'; CPU
    rather than wall time, which on a shared machine counts other processes) [ms]."""
    total = s.get("total") if isinstance(s, dict) else None
    if not isinstance(total, dict):
        return None
    v = total.get("cpu_median_ms", total.get("median_ms"))
    return round(float(v), 2) if v is not None else None


def _fmt(v, digits=2) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, float):
        return f"{v:.{digits}f}"
    return str(v)


def stress_markdown(data: dict) -> str:
    md = ["# Traffic-density stress test", "",
          f"Routes: {', '.join(data.get('routes') or [])}; one batch evaluation per density "
          "(`d<density>/`). Rates are shares of the route runs; compute per step from the records' wall-time "
          "split (SUMO per 0.05 s step, observation and agent per 0.1 s agent step) and the traces "
          "(the MPC's solve, the network's inference: median / p95). Sensors: the median CPU time of one frame of all sensors (cameras, "
          "lidar, BEV) at that density, timed by `bench sensors` on the first route with the expert (the oracle agents and "
          "the expert do not render sensors; a network agent renders them every agent step).", "",
          "| agent | density | n | DS | RC | completed | deadlock | blocked | timeout | collision rate | collisions/km "
          "| SUMO ms/step | observe ms | agent ms | MPC solve ms (med / p95) | inference ms | actors seen (mean / max) "
          "| obstacles near the path (mean / max) |" + (" sensors CPU ms/frame |" if any("sensors_ms" in r for r in data["rows"]) else ""),
          "|" + " --- |" * (18 + any("sensors_ms" in r for r in data["rows"]))]
    for r in data["rows"]:
        if not r.get("n"):
            md.append(f"| {r['agent']} | {r['density']:g} | 0 |" + " - |" * 15)
            continue
        line = (f"| {r['agent']} | {r['density']:g} | {r['n']} | {_fmt(r['driving_score'], 1)} | "
                f"{_fmt(r['route_completion'], 1)} | {_fmt(r['completed_rate'])} | {_fmt(r['deadlock_rate'])} | "
                f"{_fmt(r['blocked_rate'])} | {_fmt(r['timeout_rate'])} | {_fmt(r['collision_rate'])} | "
                f"{_fmt(r['collisions_per_km'])} | "
                f"{_fmt(r['sumo_ms_per_step'])} | {_fmt(r['observation_ms_per_agent_step'])} | "
                f"{_fmt(r['agent_ms_per_agent_step'])} | {_fmt(r.get('solve_median_ms'), 3)} / "
                f"{_fmt(r.get('solve_p95_ms'), 3)} | {_fmt(r.get('infer_median_ms'))} | "
                f"{_fmt(r.get('actors_mean'), 1)} / {_fmt(r.get('actors_max'), 0)} | "
                f"{_fmt(r.get('field_mean'), 1)} / {_fmt(r.get('field_max'), 0)} |")
        if "sensors_ms" in r:
            line += f" {_fmt(r['sensors_ms'])} |"
        md.append(line)
    md += ["", "Obstacles near the path: those the MPC's relevance gating keeps (its `obstacles_in_field`); the "
               "solver's problem has a fixed number of obstacle slots (`max_obstacles` of the preset, 20) and takes "
               "the nearest of them, so its size and its solve time do not grow with the actors seen "
               "(tests/experiments/test_stress.py checks the slots; the solve time is measured above).", ""]
    return "\n".join(md)


def stress_plot(data: dict, path: Path) -> str:
    from ..report.draw import COLOURS, plt, save  # lazy: loads matplotlib

    fig, axes = plt.subplots(1, 4, figsize=(16, 3.6))
    for k, a in enumerate(data["agents"]):
        rows = [r for r in data["rows"] if r["agent"] == a and r.get("n")]
        if not rows:
            continue
        d = [r["density"] for r in rows]
        c = COLOURS[k % len(COLOURS)]
        axes[0].plot(d, [r["driving_score"] for r in rows], "o-", color=c, label=f"{a} DS")
        axes[0].plot(d, [r["route_completion"] for r in rows], "s--", color=c, alpha=0.6, label=f"{a} RC")
        axes[1].plot(d, [r["deadlock_rate"] + r["blocked_rate"] for r in rows], "o-", color=c, label=f"{a} deadlock+blocked")
        axes[1].plot(d, [r["collision_rate"] for r in rows], "x--", color=c, label=f"{a} collision")
        axes[2].plot(d, [r["sumo_ms_per_step"] for r in rows], "o-", color=c, label=f"{a} SUMO / step")
        axes[2].plot(d, [r["agent_ms_per_agent_step"] for r in rows], "s--", color=c, label=f"{a} agent / step")
        if any(r.get("solve_median_ms") is not None for r in rows):
            axes[2].plot(d, [r.get("solve_median_ms") for r in rows], "^:", color=c, label=f"{a} MPC solve (median)")
        axes[3].plot(d, [r.get("actors_mean") for r in rows], "o-", color=c, label=f"{a} actors seen")
        if any(r.get("field_mean") is not None for r in rows):
            axes[3].plot(d, [r.get("field_mean") for r in rows], "^:", color=c, label=f"{a} obstacles near the MPC's path")
    titles = ("DS and RC", "rates per route run", "compute [ms]", "actors (mean per agent step)")
    for ax, t in zip(axes, titles):
        ax.set_title(t, fontsize=10)
        ax.set_xlabel("traffic density")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    axes[0].set_ylim(0, 105)
    axes[1].set_ylim(-0.02, 1.02)
    return save(fig, path)


def load(out: Path) -> dict:
    return json.loads((Path(out) / "stress.json").read_text())
