"""`runner.py report DIR [DIR ...]`: rebuild each batch directory's summary
from its records, and with several directories a side-by-side comparison
(one row per directory x agent), in markdown and JSON, with SVG figures."""

from __future__ import annotations

import json
from pathlib import Path

from ..core.errors import ConfigError
from ..scoring.leaderboard import INFRACTION_TYPES
from ..scoring.records import read_records
from .figures import ds_bars, town_bars
from .summary import SCORE_HEADER, _json, build_summary, markdown_table, score_rows, write_summary


def _labels(dirs: list[Path]) -> list[str]:
    """Shortest distinguishing names: the folder name, or parent/name when names repeat."""
    names = [d.name for d in dirs]
    if len(set(names)) == len(names):
        return names
    return [f"{d.parent.name}/{d.name}" for d in dirs]


def compare(dirs: list[Path], rewrite: bool = True) -> dict:
    """label -> summary of that directory, built from its records; with
    ``rewrite`` each directory's summary files are written again too."""
    dirs = [Path(d) for d in dirs]
    out = {}
    for d, label in zip(dirs, _labels(dirs)):
        if not (d / "records").is_dir():
            raise ConfigError(d, None, "not a batch directory (no records/ folder)")
        if rewrite:
            write_summary(d)
            out[label] = json.loads((d / "summary.json").read_text())
        else:  # the same summary, as summary.json would hold it, and the folder left as it is
            out[label] = json.loads(json.dumps(build_summary(read_records(d)), sort_keys=True, default=_json))
    return out


def comparison_markdown(summaries: dict[str, dict]) -> str:
    groups = {f"{label} / {agent}" if len(s["agents"]) > 1 or len(summaries) > 1 else agent: g
              for label, s in summaries.items() for agent, g in s["agents"].items()}
    md = "# Comparison\n\nRC, IS, DS: plain means over route x seed (± spread over seeds).\n\n"
    md += markdown_table(["run / agent", *SCORE_HEADER[1:]], score_rows(groups)) + "\n"
    md += "## Infractions per km\n\n" + markdown_table(
        ["run / agent", *INFRACTION_TYPES],
        [[k, *[g["infractions_per_km"][t] for t in INFRACTION_TYPES]] for k, g in groups.items() if g.get("n")]) + "\n"
    abilities = sorted({a for g in groups.values() for a in g.get("abilities", {})})
    if abilities:
        md += "## Success per ability\n\n" + markdown_table(
            ["run / agent", *abilities],
            [[k, *[(f"{100 * g['abilities'][a]['success_rate']:.1f}%" if a in g.get("abilities", {}) else "")
                   for a in abilities]] for k, g in groups.items()]) + "\n"
    towns = sorted({t for g in groups.values() for t in g.get("towns", {})})
    if towns:
        md += "## DS per town\n\n" + markdown_table(
            ["run / agent", *towns],
            [[k, *[g["towns"][t]["driving_score"] if t in g.get("towns", {}) else None for t in towns]]
             for k, g in groups.items()]) + "\n"
    return md


def report(dirs: list[Path], out: Path | None = None, rewrite: bool = True) -> tuple[str, dict]:
    """Rebuild the summaries (``rewrite``: also in each folder); write
    report.md / report.json / ds.svg to out (default: the directory itself
    when there is one). Returns (markdown, data)."""
    summaries = compare(dirs, rewrite)
    md = comparison_markdown(summaries)
    dest = Path(out) if out else (Path(dirs[0]) if len(dirs) == 1 else None)
    if dest is not None:
        dest.mkdir(parents=True, exist_ok=True)
        (dest / "report.md").write_text(md)
        (dest / "report.json").write_text(json.dumps(summaries, indent=1, sort_keys=True) + "\n")
        (dest / "ds.svg").write_text(ds_bars(summaries))
        (dest / "ds_per_town.svg").write_text(town_bars(summaries))
    return md, summaries


__all__ = ["compare", "comparison_markdown", "report", "build_summary"]
