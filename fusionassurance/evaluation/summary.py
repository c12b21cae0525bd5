"""Tables from a batch directory's records: per route and global."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from .records import read_records

COLUMNS = ["route_id", "town", "seed", "density", "weather", "daylight", "route_length_m", "outcome",
           "route_completion", "collisions", "collisions_at_fault", "sim_time_s", "mean_speed_mps", "wall_time_s"]


def records_frame(records: list[dict]) -> pd.DataFrame:
    rows = []
    for r in records:
        cols = r.get("collisions", [])
        rows.append({
            **{k: r.get(k) for k in COLUMNS if k not in ("collisions", "collisions_at_fault")},
            "collisions": len(cols), "collisions_at_fault": sum(1 for c in cols if c.get("ego_at_fault")),
        })
    return pd.DataFrame(rows, columns=COLUMNS).sort_values(["route_id", "seed"]).reset_index(drop=True)


def global_summary(df: pd.DataFrame) -> dict:
    """Plain means over (route, seed) pairs."""
    if df.empty:
        return {"n": 0}
    return {
        "n": int(len(df)),
        "route_completion_mean": round(float(df["route_completion"].mean()), 3),
        "completed_share": round(float((df["outcome"] == "completed").mean()), 4),
        "collisions_total": int(df["collisions"].sum()),
        "collisions_at_fault_total": int(df["collisions_at_fault"].sum()),
        "outcomes": {k: int(v) for k, v in df["outcome"].value_counts().sort_index().items()},
        "sim_time_s_total": round(float(df["sim_time_s"].fillna(0).sum()), 1),
        "wall_time_s_total": round(float(df["wall_time_s"].fillna(0).sum()), 1),
    }


def markdown_table(df: pd.DataFrame) -> str:
    def fmt(v):
        if isinstance(v, float):
            return f"{v:.2f}"
        return "" if v is None else str(v)

    head = "| " + " | ".join(df.columns) + " |\n|" + "---|" * len(df.columns) + "\n"
    return head + "".join("| " + " | ".join(fmt(v) for v in row) + " |\n" for row in df.itertuples(index=False))


def write_summary(out_dir: Path, title: str = "") -> dict:
    """summary.csv, summary.md and summary.json next to the records."""
    out_dir = Path(out_dir)
    df = records_frame(read_records(out_dir))
    glob = global_summary(df)
    df.to_csv(out_dir / "summary.csv", index=False)
    (out_dir / "summary.json").write_text(json.dumps(glob, indent=1, sort_keys=True) + "\n")
    md = f"# {title or out_dir.name}\n\n" + markdown_table(df) + "\n## Global (means over route x seed)\n\n"
    md += "".join(f"- {k}: {v}\n" for k, v in glob.items())
    (out_dir / "summary.md").write_text(md)
    return glob
