"""Tables from a batch directory's records: one row per (agent, route, seed),
then per agent in the paper's format (RC, IS, DS as plain means over route x
seed, with their spread over seeds), success rate, infraction counts and
per km, outcome counts, per town and per ability."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..core.numerics import mkl_branch_of, signature_of
from ..scoring.abilities import success_table
from ..scoring.records import read_records, source_counts, source_line
from ..scoring.leaderboard import INFRACTION_TYPES, STATUSES, global_scores, infraction_at_fault

COLUMNS = ["agent", "route_id", "town", "seed", "repetition", "density", "weather", "daylight", "route_length_m",
           "status", "route_completion", "infraction_score", "driving_score", "infractions",
           *INFRACTION_TYPES, "collisions_not_at_fault", "outside_lanes_pct", "completed_km", "min_ttc_s", "min_distance_m",
           "ttc_within_bound", "nuplan_at_fault_collisions", "drivable_area_compliant", "comfortable", "events", "events_passed", "sim_time_s", "wall_time_s"]


def records_frame(records: list[dict]) -> pd.DataFrame:
    rows = []
    for r in records:
        infs = r.get("infractions") or []
        m = r.get("metrics") or {}
        length = r.get("route_length_m") or 0.0
        rc = float(r.get("route_completion") or 0.0)
        row = {k: r.get(k) for k in ("agent", "route_id", "town", "seed", "repetition", "density", "weather",
                                     "daylight", "route_length_m", "status", "route_completion",
                                     "infraction_score", "driving_score", "outside_lanes_pct",
                                     "sim_time_s", "wall_time_s")}
        row.update({"infractions": len(infs), **{k: sum(1 for i in infs if i.get("type") == k) for k in INFRACTION_TYPES},
                    # contacts whose nuPlan category puts them on the other road user (the leaderboard counts
                    # them all); a record without categories (before scorer revision 2) has none
                    "collisions_not_at_fault": sum(1 for i in infs if infraction_at_fault(i) is False),
                    "completed_km": rc / 100.0 * float(length) / 1000.0,
                    "min_ttc_s": m.get("min_ttc_s"), "min_distance_m": m.get("min_distance_m"),
                    "ttc_within_bound": m.get("ttc_within_bound"),
                    "nuplan_at_fault_collisions": m.get("nuplan_at_fault_collisions"),
                    "drivable_area_compliant": m.get("drivable_area_compliant"), "comfortable": m.get("comfortable"),
                    "events": len(r.get("events") or []),
                    "events_passed": sum(1 for e in r.get("events") or [] if e.get("success"))})
        if row["repetition"] is None:
            row["repetition"] = 0
        rows.append(row)
    df = pd.DataFrame(rows, columns=COLUMNS)
    return df.sort_values(["agent", "route_id", "seed"]).reset_index(drop=True) if len(df) else df


def _spread(df: pd.DataFrame, col: str) -> float:
    """Standard deviation over repetitions of the per-repetition mean (0 with one repetition)."""
    per_rep = df.groupby("repetition")[col].mean()
    return float(per_rep.std(ddof=1)) if len(per_rep) > 1 else 0.0


def _share(flags: pd.Series, known: pd.Series | None = None) -> float | None:
    """Share of the routes where ``flags`` holds, among those that report it (None when none does)."""
    known = flags.notna() if known is None else known
    if not known.any():
        return None
    return round(float(flags[known].astype(bool).mean()), 4)


def group_summary(df: pd.DataFrame) -> dict:
    """Scores and counts of one group of route records (an agent, a town)."""
    if df.empty:
        return {"n": 0}
    recs = df.to_dict("records")
    g = global_scores(recs)  # plain means over (route, seed): the leaderboard's rule
    km = float(df["completed_km"].sum())
    counts = {k: int(df[k].sum()) for k in INFRACTION_TYPES}
    ttc = pd.to_numeric(df["min_ttc_s"], errors="coerce")
    dist = pd.to_numeric(df["min_distance_m"], errors="coerce")
    return {
        "n": int(len(df)), "routes": int(df["route_id"].nunique()), "repetitions": int(df["repetition"].nunique()),
        "route_completion": round(g["route_completion"], 3), "route_completion_std": round(_spread(df, "route_completion"), 3),
        "infraction_score": round(g["infraction_score"], 4), "infraction_score_std": round(_spread(df, "infraction_score"), 4),
        "driving_score": round(g["driving_score"], 3), "driving_score_std": round(_spread(df, "driving_score"), 3),
        "success_rate": round(float(((df["status"] == "completed") & (df["infractions"] == 0)).mean()), 4),
        "completed_km": round(km, 3),
        "infractions": counts,
        "collisions_not_at_fault": int(df["collisions_not_at_fault"].sum()),
        "infractions_per_km": {k: (round(v / km, 4) if km > 0 else None) for k, v in counts.items()},
        "outcomes": {k: int(v) for k, v in df["status"].value_counts().sort_index().items()},
        # as nuPlan aggregates over scenarios: per-route statistics, then their share or median (a minimum over
        # all routes would be 0 as soon as one route has a contact, and say nothing)
        "median_min_ttc_s": None if ttc.isna().all() else round(float(ttc.median()), 3),
        "ttc_within_bound_rate": _share(df["ttc_within_bound"]),
        "median_min_distance_m": None if dist.isna().all() else round(float(dist.median()), 3),
        "no_at_fault_collision_rate": _share(pd.to_numeric(df["nuplan_at_fault_collisions"], errors="coerce") == 0,
                                             df["nuplan_at_fault_collisions"].notna()),
        "drivable_area_compliance": round(float(df["drivable_area_compliant"].fillna(False).astype(bool).mean()), 4),
        "comfort_rate": round(float(df["comfortable"].fillna(False).astype(bool).mean()), 4),
        "sim_time_s_total": round(float(pd.to_numeric(df["sim_time_s"], errors="coerce").fillna(0).sum()), 1),
        "wall_time_s_total": round(float(pd.to_numeric(df["wall_time_s"], errors="coerce").fillna(0).sum()), 1),
    }


def build_summary(records: list[dict]) -> dict:
    """Everything summary.json holds: per agent, per agent x town, per
    agent x ability and x event type."""
    df = records_frame(records)
    out: dict = {"n": int(len(df)), "agents": {}}
    if records:  # how many records were driven by other source than this tree's (records.source_counts)
        out["source"] = source_counts(records)
    for agent in sorted(df["agent"].dropna().unique()) if len(df) else []:
        part = df[df["agent"] == agent]
        recs = [r for r in records if r.get("agent") == agent]
        out["agents"][agent] = {
            **group_summary(part),
            "towns": {town: group_summary(part[part["town"] == town]) for town in sorted(part["town"].dropna().unique())},
            "abilities": success_table(recs, "ability"),
            "event_types": success_table(recs, "type"),
            "worlds": world_counts(recs),
            "numerics": numerics_counts(recs),
        }
    return out


def world_label(rec: dict) -> str:
    """The world a record was made in, in words, and the scorer's settings where they are not the
    leaderboard's (records before the world signature existed are revision 1: SUMO's drivers alone, no
    yielding)."""
    w = rec.get("world")
    if not w:
        return "world revision 1 (SUMO's drivers only)"
    label = f"world revision {w.get('revision')}"
    if not w.get("traffic_yields_to_ego", False):
        label += ", no yielding to the ego"
    if w.get("junction_blocker_s", -1.0) != -1.0:
        label += f", junction blocker {w['junction_blocker_s']} s"
    if w.get("contact_stop_s", 10.0) != 10.0:
        label += f", contact stop {w['contact_stop_s']} s"
    if w.get("static_obstacles") is False:
        label += ", no static obstacles"
    # settings that are not the defaults (runner.py evaluate --settings): the world's, the scorer's
    if w.get("settings"):
        label += ", world settings " + ", ".join(f"{k}={v}" for k, v in sorted(w["settings"].items()))
    if rec.get("scoring_settings"):
        label += ", scoring settings " + ", ".join(f"{k}={v}" for k, v in sorted(rec["scoring_settings"].items()))
    return label


def world_counts(records: list[dict]) -> dict[str, int]:
    out: dict[str, int] = {}
    for r in records:
        out[world_label(r)] = out.get(world_label(r), 0) + 1
    return dict(sorted(out.items()))


def numerics_label(rec: dict) -> str:
    """The numerical kernels a record was made under (``numerics.fingerprint``),
    in words; records before fingerprints are of unknown kernels."""
    if signature_of(rec) is None:
        return "unknown kernels (before numerics fingerprints)"
    mkl = mkl_branch_of(rec)
    return (f"kernels {signature_of(rec)} (numpy {'+'.join(rec['numerics'].get('numpy_simd') or []) or '?'}"
            f"{'' if mkl is None else ', MKL ' + mkl})")


def numerics_counts(records: list[dict]) -> dict[str, int]:
    out: dict[str, int] = {}
    for r in records:
        out[numerics_label(r)] = out.get(numerics_label(r), 0) + 1
    return dict(sorted(out.items()))


# ------------------------------------------------------------- markdown
def _pm(mean, std, digits: int) -> str:
    if mean is None:
        return ""
    return f"{mean:.{digits}f} ± {std:.{digits}f}" if std else f"{mean:.{digits}f}"


def markdown_table(header: list[str], rows: list[list]) -> str:
    def fmt(v):
        if isinstance(v, float):
            return "" if math.isnan(v) else f"{v:.3f}"
        return "" if v is None else str(v)

    head = "| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n"
    return head + "".join("| " + " | ".join(fmt(v) for v in row) + " |\n" for row in rows)


def score_rows(groups: dict[str, dict]) -> list[list]:
    """label -> group summary  =>  rows of the paper's table (+ success, outcomes)."""
    rows = []
    for label, g in groups.items():
        if not g.get("n"):
            continue
        per_km = sum(v for v in g["infractions_per_km"].values() if v is not None) if g["completed_km"] else None
        rows.append([label, g["n"], _pm(g["route_completion"], g["route_completion_std"], 3),
                     _pm(g["infraction_score"], g["infraction_score_std"], 3),
                     _pm(g["driving_score"], g["driving_score_std"], 3), f"{100 * g['success_rate']:.1f}%",
                     f"{per_km:.3f}" if per_km is not None else "",
                     ", ".join(f"{k} {v}" for k, v in g["outcomes"].items())])
    return rows


SCORE_HEADER = ["", "n", "RC", "IS", "DS", "success", "infractions/km", "outcomes"]


def summary_markdown(summary: dict, title: str) -> str:
    agents = summary["agents"]
    md = f"# {title}\n\nRC, IS, DS: plain means over route x seed (± spread of the per-seed means when there are " \
         f"several seeds); success: completed with no infraction.\n\n"
    md += markdown_table(["agent", *SCORE_HEADER[1:]], score_rows(agents)) + "\n"
    worlds = {a: g.get("worlds", {}) for a, g in agents.items()}
    md += "Made in: " + "; ".join(f"{a}: " + ", ".join(f"{w} ({n} records)" for w, n in ws.items())
                                  for a, ws in worlds.items()) + ".\n\n"
    if len({w for ws in worlds.values() for w in ws}) > 1:
        md += ("**These records come from more than one world revision: their rows are not comparable** "
               "(`evaluate --resume` reruns the older ones).\n\n")
    if summary.get("source", {}).get("records"):
        md += source_line(summary["source"]) + "\n\n"
    kernels = {a: g.get("numerics", {}) for a, g in agents.items()}
    md += "Numerics: " + "; ".join(f"{a}: " + ", ".join(f"{k} ({n} records)" for k, n in ks.items())
                                   for a, ks in kernels.items()) + ".\n\n"
    if len({k for ks in kernels.values() for k in ks}) > 1:
        md += ("**These records were made under more than one set of numerical kernels (or unknown ones): the same "
               "seed need not give the same drive across them** (`evaluate --resume` reruns those of unknown kernels, "
               "with `--same-kernels` those not of this machine's; `runner.py reproduce DIR` checks).\n\n")
    md += "## Infractions (count, per km)\n\n"
    md += markdown_table(["agent", "km", *INFRACTION_TYPES, "collisions the ego did not cause"],
                         [[a, g["completed_km"], *[f"{g['infractions'][k]} ({g['infractions_per_km'][k] or 0:.3f})"
                                                   for k in INFRACTION_TYPES], g["collisions_not_at_fault"]]
                          for a, g in agents.items()]) + "\n"
    md += ("The last column counts the collisions whose nuPlan category (`detail.category`) puts them on the other "
           "road user: the ego stood (`stopped_ego_collision`), was hit from behind (`active_rear_collision`), or was "
           "touched from the side while it kept to one lane (`active_lateral_collision`); they are in the collision "
           "columns too, as the leaderboard counts them all. Collisions recorded without a category are not "
           "counted there.\n\n")
    md += "## Outcomes\n\n" + markdown_table(["agent", *STATUSES],
                                             [[a, *[g["outcomes"].get(s, 0) for s in STATUSES]] for a, g in agents.items()]) + "\n"
    pct = lambda v: "n/a" if v is None else f"{100 * v:.1f}%"
    md += "## Safety and comfort (nuPlan-style)\n\n" + markdown_table(
        ["agent", "no at-fault collision", "TTC within bound", "median min TTC [s]", "median min distance [m]",
         "drivable-area compliance", "comfortable routes"],
        [[a, pct(g.get("no_at_fault_collision_rate")), pct(g.get("ttc_within_bound_rate")), g.get("median_min_ttc_s"),
          g.get("median_min_distance_m"), pct(g["drivable_area_compliance"]), pct(g["comfort_rate"])]
         for a, g in agents.items()]) + "\n"
    md += ("Per route, as nuPlan scores a scenario (`scoring/metrics.py`): no collision nuPlan puts on the ego; "
           "min TTC (towards actors in the ego's projected path, while it moves) above 0.95 s; no box corner 0.3 m "
           "or more off the car lanes and junction areas; every comfort signal within nuPlan's bounds all route "
           "long. The medians are over the routes' own minima (TTC to actors the ego never touched, distance "
           "likewise).\n\n")
    for key, name in (("abilities", "ability"), ("event_types", "event type")):
        rows = [[a, k, v["events"], v["triggered"], v["passed"], f"{100 * v['success_rate']:.1f}%"]
                for a, g in agents.items() for k, v in g[key].items()]
        if rows:
            md += f"## Per {name}\n\n" + markdown_table(["agent", name, "events", "triggered", "passed", "success"],
                                                        rows) + "\n"
    for a, g in agents.items():
        md += f"## Per town: {a}\n\n" + markdown_table(["town", *SCORE_HEADER[1:]], score_rows(g["towns"])) + "\n"
    return md


def write_summary(out_dir: Path, title: str = "") -> dict:
    """summary.csv (one row per record), summary.md and summary.json next to
    the records; returns the summary."""
    out_dir = Path(out_dir)
    records = read_records(out_dir)
    df = records_frame(records)
    summary = build_summary(records)
    df.to_csv(out_dir / "summary.csv", index=False)
    (out_dir / "summary.json").write_text(json.dumps(summary, indent=1, sort_keys=True, default=_json) + "\n")
    md = summary_markdown(summary, title or out_dir.name)
    md += "## Routes\n\n" + markdown_table(
        ["agent", "route", "seed", "status", "RC", "IS", "DS", "infractions", "sim s"],
        [[r.agent, r.route_id, r.seed, r.status, r.route_completion, r.infraction_score, r.driving_score,
          r.infractions, r.sim_time_s] for r in df.itertuples()])
    (out_dir / "summary.md").write_text(md)
    return summary


def _json(v):
    if isinstance(v, (np.integer,)):
        return int(v)
    if isinstance(v, (np.floating,)):
        return float(v)
    return str(v)
