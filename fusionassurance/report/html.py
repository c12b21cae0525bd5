"""``runner.py report DIR --html``: one static HTML page per run directory,
readable straight from disk (no server; images by relative path, tables
and bars inline): the summary tables, one outcome bar per route, the
corner cases' figures when there are any, and for each route a BEV replay
(animated GIF: the ego's trajectory, the actors, the potential field)."""

from __future__ import annotations

import json
import os
from html import escape
from pathlib import Path

from ..core.paths import RESULTS_DIR, SUMO_NETS_DIR
from ..scoring.leaderboard import INFRACTION_TYPES
from ..scoring.records import read_records
from ..world.network import RoadNetwork
from .summary import write_summary


STATUS_COLOURS = {"completed": "#55a868", "blocked": "#dd8452", "deadlock": "#c44e52", "timeout": "#8172b3",
                  "deviated": "#937860", "failed": "#222222", "stopped": "#8c8c8c"}

CSS = """
body{font-family:system-ui,sans-serif;margin:24px auto;max-width:1200px;color:#222}
h1{font-size:22px}h2{font-size:18px;margin-top:28px;border-bottom:1px solid #ccc}
table{border-collapse:collapse;font-size:12px;margin:8px 0}
td,th{border:1px solid #ddd;padding:3px 6px;text-align:right}th{background:#f3f3f3}
td:first-child,th:first-child{text-align:left}
.bars td{border:none;padding:1px 4px}.bar{height:12px;display:inline-block;vertical-align:middle}
.replays{display:flex;flex-wrap:wrap;gap:10px}.replay{font-size:11px;width:270px}
.replay img{width:260px;height:260px;border:1px solid #ccc}
figure{display:inline-block;margin:6px}figure img{max-width:1150px;border:1px solid #eee}
.note{color:#666;font-size:12px}
.warn{color:#a40}
details.commands{font-size:12px;color:#666;margin:6px 0}details.commands summary{cursor:pointer}
details.commands ol{margin:4px 0;padding-left:22px}
.filters{font-size:12px;margin:6px 0}.filters label{margin-right:10px}#route-count{color:#666}
"""


def _rel(target: Path, page_dir: Path) -> str:
    return Path(os.path.relpath(Path(target).resolve(), Path(page_dir).resolve())).as_posix()


def _table(header: list[str], rows: list[list], cls: str = "") -> str:
    out = [f'<table class="{cls}">' if cls else "<table>",
           "<tr>" + "".join(f"<th>{escape(str(h))}</th>" for h in header) + "</tr>"]
    for r in rows:
        out.append("<tr>" + "".join(f"<td>{_cell(v)}</td>" for v in r) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def _cell(v) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.3f}" if abs(v) < 10 else f"{v:.1f}"
    return escape(str(v))


def summary_section(summary: dict) -> str:
    rows = []
    for agent, g in summary["agents"].items():
        if not g.get("n"):
            continue
        rows.append([agent, g["n"], f"{g['route_completion']:.2f} ± {g['route_completion_std']:.2f}",
                     f"{g['infraction_score']:.3f} ± {g['infraction_score_std']:.3f}",
                     f"{g['driving_score']:.2f} ± {g['driving_score_std']:.2f}", f"{100 * g['success_rate']:.1f}%",
                     ", ".join(f"{k} {v}" for k, v in g["outcomes"].items() if v),
                     "; ".join(f"{w} ({n})" for w, n in g.get("worlds", {}).items()),
                     "; ".join(f"{k} ({n})" for k, n in g.get("numerics", {}).items())])
    html = "<h2>Summary</h2>\n" + _table(["agent", "runs", "RC", "IS", "DS", "success", "outcomes", "world (records)",
                                          "numerical kernels (records)"], rows, "summary")
    kernels = {k for g in summary["agents"].values() if g.get("n") for k in g.get("numerics", {})}
    if len(kernels) > 1:
        html += ("<p class='note warn'>These records were made under more than one set of numerical kernels (or "
                 "unknown ones): the same seed need not give the same drive across them (<code>runner.py reproduce "
                 "DIR</code> checks; <code>evaluate --resume</code> reruns those not of this machine's).</p>\n")
    inf_rows = [[a, *[g["infractions"].get(t, 0) for t in INFRACTION_TYPES]] for a, g in summary["agents"].items()
                if g.get("n")]
    html += "<h3>Infractions</h3>\n" + _table(["agent", *INFRACTION_TYPES], inf_rows, "infractions")
    return html


FILTER_KEYS = ("agent", "town", "status")

# filters the per-route table: the rows whose data-agent / data-town / data-status match
# every select not at "all"; the state is kept in the URL hash (#agent=..&town=..&status=..),
# so a filtered view can be linked to and a page opened with such a hash starts filtered
FILTER_JS = """(function(){var t=document.getElementById('route-table');if(!t)return;
var sels=[].slice.call(document.querySelectorAll('#route-filters select')),
rows=[].slice.call(t.querySelectorAll('tr.route-row')),count=document.getElementById('route-count');
function apply(keep){var n=0,h=[];sels.forEach(function(s){if(s.value!=='all')h.push(s.getAttribute('data-key')+'='+
encodeURIComponent(s.value))});rows.forEach(function(r){var ok=sels.every(function(s){return s.value==='all'||
r.getAttribute('data-'+s.getAttribute('data-key'))===s.value});r.hidden=!ok;if(ok)n++});
count.textContent=n+' of '+rows.length+' rows shown';if(keep)return;
try{history.replaceState(null,'',h.length?'#'+h.join('&'):location.pathname+location.search)}catch(e){location.hash=h.join('&')}}
function fromHash(){var q={};location.hash.replace(/^#/,'').split('&').forEach(function(p){var i=p.indexOf('=');
if(i>0)try{q[p.slice(0,i)]=decodeURIComponent(p.slice(i+1))}catch(e){}});sels.forEach(function(s){
var v=q[s.getAttribute('data-key')];s.value=v!==undefined&&[].some.call(s.options,function(o){return o.value===v})?v:'all'});
apply(true)}
sels.forEach(function(s){s.addEventListener('change',function(){apply(false)})});
window.addEventListener('hashchange',fromHash);fromHash()})();"""


def _filters(records: list[dict]) -> str:
    """A select per FILTER_KEYS ("all" and each value the records hold) and the count of rows shown."""
    out = ['<div class="filters" id="route-filters">filter: ']
    for key in FILTER_KEYS:
        values = sorted({str(r.get(key)) for r in records})
        opts = "".join(f'<option value="{escape(v)}">{escape(v)}</option>' for v in values)
        out.append(f'<label>{key} <select id="filter-{key}" data-key="{key}"><option value="all">all</option>'
                   f"{opts}</select></label>")
    out.append(f'<span id="route-count">{len(records)} of {len(records)} rows shown</span></div>')
    return "".join(out)


def outcome_bars(records: list[dict]) -> str:
    """One row per (route, agent, seed): a bar as long as RC, coloured by the
    outcome, with the DS drawn inside it; filtered by agent, town and status."""
    rows = ['<table class="bars" id="route-table">', "<tr><th>route</th><th>town</th><th>agent</th><th>seed</th>"
            "<th>status</th><th>RC / DS (bar 0..100)</th><th>infractions</th></tr>"]
    for r in sorted(records, key=lambda r: (r.get("route_id"), r.get("agent"), r.get("seed"))):
        rc, ds = float(r.get("route_completion") or 0.0), float(r.get("driving_score") or 0.0)
        colour = STATUS_COLOURS.get(r.get("status"), "#999")
        kinds: dict[str, int] = {}
        for i in r.get("infractions") or []:
            kinds[i["type"]] = kinds.get(i["type"], 0) + 1
        bar = (f'<span class="bar" style="width:{2.4 * rc:.0f}px;background:{colour}" title="RC {rc:.1f}">'
               f'<span class="bar" style="width:{2.4 * ds:.0f}px;background:rgba(0,0,0,.35)" title="DS {ds:.1f}">'
               f"</span></span> {rc:.1f} / {ds:.1f}")
        data = "".join(f' data-{k}="{escape(str(r.get(k)))}"' for k in FILTER_KEYS)
        rows.append(f'<tr class="route-row" data-route="{escape(str(r.get("route_id")))}"{data}>'
                    f"<td>{escape(str(r.get('route_id')))}</td><td>{escape(str(r.get('town')))}</td>"
                    f"<td>{escape(str(r.get('agent')))}</td><td>{r.get('seed')}</td>"
                    f'<td style="color:{colour}">{escape(str(r.get("status")))}</td><td style="text-align:left">{bar}</td>'
                    f"<td>{escape(', '.join(f'{k} {v}' for k, v in sorted(kinds.items())) or '-')}</td></tr>")
    rows.append("</table>")
    rows.append(f"<script>{FILTER_JS}</script>")
    legend = " ".join(f'<span class="bar" style="width:10px;background:{c}"></span> {s}' for s, c in STATUS_COLOURS.items())
    return ("<h2>Per-route outcomes</h2>\n<p class='note'>bar length: RC; dark part: DS; colour: " + legend + "</p>\n"
            + _filters(records) + "\n" + "\n".join(rows))


def paper_section(run_dir: Path, page_dir: Path) -> str:
    """The paper's tables and claims of a ``runner.py paper`` folder (paper.json), with its figure."""
    f = Path(run_dir) / "paper.json"
    if not f.is_file():
        return ""
    d = json.loads(f.read_text())
    html = ["<h2>The paper's tables</h2>",
            f"<p class='note'>{len(d['routes'])} route(s) x {d['seeds']} seed(s); {d.get('runs_per_row', '?')} runs "
            f"planned per row{'; partial rows: ' + ', '.join(d['partial_rows']) if d.get('partial_rows') else ''}.</p>"]
    if (Path(run_dir) / "paper.svg").is_file():
        html.append(f'<figure><img src="{escape(_rel(Path(run_dir) / "paper.svg", page_dir))}" alt="paper.svg">'
                    "<figcaption>DS and RC: the paper's (CARLA) and ours</figcaption></figure>")
    for title, key in (("Table I: comparison with the state of the art", "table_i"),
                       ("Table II: ablation", "table_ii"), ("Rows of this testbed beyond the paper's", "testbed_rows")):
        html += [f"<h3>{escape(title)}</h3>", _table(d["header"], d[key], "paper")]
    for title, key in (("The paper's claims, checked", "claims"), ("The controller claims on oracle perception",
                                                                   "oracle_claims")):
        rows = [[c["claim"], f"{c['a']} vs {c['b']} ({c['metric']})", f"{c['paper_a']:.3f} / {c['paper_b']:.3f}",
                 "-" if "diff" not in c else f"{c['mean_a']:.3f} / {c['mean_b']:.3f}",
                 "-" if "diff" not in c else f"{c['diff']:+.3f} " + (
                     "(one run)" if c["ci95"] is None else "[{:+.3f}, {:+.3f}]".format(*c["ci95"])),
                 c["runs"], c["verdict"]] for c in d.get(key, [])]
        if rows:
            html += [f"<h3>{escape(title)}</h3>", _table(["claim", "rows", "paper a / b", "ours a / b",
                                                          "a - b [95 %]", "runs", "verdict"], rows, "claims")]
    return "\n".join(html)


def _commands(run_dir: Path) -> list[str]:
    """The commands that wrote the folder: each distinct one its audit trail
    (``runs.jsonl``) says was started, in order; else ``config.json``'s."""
    out: list[str] = []
    log = run_dir / "runs.jsonl"
    for line in (log.read_text().splitlines() if log.is_file() else []):
        try:
            entry = json.loads(line)
        except ValueError:
            continue
        cmd = " ".join(entry.get("command") or [])
        if entry.get("event") == "start" and cmd and cmd not in out:
            out.append(cmd)
    cfg = run_dir / "config.json"
    if not out and cfg.is_file():
        out.append(" ".join(json.loads(cfg.read_text()).get("command", [])))
    return out


def _case_dirs(run_dir: Path, cases: list[Path] | None) -> list[Path]:
    found = []
    for d in ([run_dir] + sorted(run_dir.glob("case*/")) + list(cases or [])):
        if (Path(d) / "case.json").is_file() and Path(d) not in found:
            found.append(Path(d))
    return found


def cases_section(case_dirs: list[Path], page_dir: Path) -> str:
    if not case_dirs:
        return ""
    html = ["<h2>Corner cases</h2>"]
    for d in case_dirs:
        c = json.loads((d / "case.json").read_text())
        html.append(f"<h3>Case {c['case']}: {escape(c['title'])}</h3><p class='note'>{escape(c.get('paper', ''))}; "
                    f"<code>{escape(c.get('source', ''))}</code></p>")
        rows = [[e["controller"], e["status"], e["min_distance_m"],
                 ", ".join(sorted({i["type"] for i in e["infractions"]})) or "-",
                 ", ".join(e.get("actors_waiting_at_end") or []) or "-", e.get("paper") or ""]
                for e in c["controllers"]]
        html.append(_table(["controller", "status", "min distance [m]", "infractions", "waiting for the ego at the end",
                            "the paper"], rows, "case"))
        page = d / "report.html"
        if page.is_file() and page.resolve() != (page_dir / "report.html").resolve():
            html.append(f"<p><a href='{escape(_rel(page, page_dir))}'>this case's page, with the replays</a></p>")
        for f in c.get("figures", []):
            html.append(f'<figure><img class="case-figure" src="{escape(_rel(d / f, page_dir))}" alt="{escape(f)}">'
                        f"<figcaption class='note'>{escape(f)}</figcaption></figure>")
    return "\n".join(html)


def _network_for(record: dict):
    town = record.get("town")
    path = SUMO_NETS_DIR / str(town) / f"{town}.net.xml"
    return RoadNetwork(path) if path.is_file() else None


def replays_section(run_dir: Path, records: list[dict], page_dir: Path, max_frames: int = 40,
                    rebuild: bool = False) -> str:
    from .replay import write_gif  # lazy: loads PIL

    nets: dict = {}
    items = []
    for p in sorted((run_dir / "records").glob("*.json")):
        r = json.loads(p.read_text())
        stem = p.stem  # traces/ and replays/ are named like the record
        trace = run_dir / "traces" / f"{stem}.parquet"
        gif = run_dir / "replays" / f"{stem}.gif"
        # a replay older than its trace (the route was driven again) is drawn again
        if trace.is_file() and (rebuild or not gif.is_file() or gif.stat().st_mtime < trace.stat().st_mtime):
            town = r.get("town")
            if town not in nets:
                nets[town] = _network_for(r)
            write_gif(trace, gif, nets[town], max_frames=max_frames)
        who = r.get("controller_label") or r.get("agent")
        label = f"{r.get('route_id')} / {who} / seed {r.get('seed')}: {r.get('status')}"
        if gif.is_file():
            items.append(f'<div class="replay"><img class="replay-gif" src="{escape(_rel(gif, page_dir))}" '
                         f'alt="replay {escape(stem)}"><br>{escape(label)}</div>')
        else:
            items.append(f'<div class="replay no-trace">{escape(label)}<br>(no trace: run evaluate with traces)</div>')
    return ("<h2>Replays</h2>\n<p class='note'>BEV around the ego (50 m square, north up): ego red with its trajectory, "
            "vehicles blue, cyclists green, pedestrians orange, the obstacle potential field F_O of eq. (2)-(3) "
            "(mpc_pf preset) in red shades.</p>\n<div class='replays'>" + "\n".join(items) + "</div>")


def write_html(run_dir: Path, out: Path | None = None, cases: list[Path] | None = None, replays: bool = True,
               max_frames: int = 40, title: str | None = None) -> Path:
    """Write run_dir/report.html (or out) and the replays under run_dir/replays/."""
    run_dir = Path(run_dir)
    page = Path(out) if out else run_dir / "report.html"
    page.parent.mkdir(parents=True, exist_ok=True)
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{escape(title or run_dir.name)}</title>"
             f"<style>{CSS}</style></head><body>", f"<h1>{escape(title or f'Run: {run_dir}')}</h1>"]
    commands = _commands(run_dir)
    if commands:  # folded: a folder resumed many times has a long log
        parts.append(f"<details class='commands'><summary>made by {len(commands)} command"
                     f"{'' if len(commands) == 1 else 's'}</summary><ol>"
                     + "".join(f"<li><code>{escape(c)}</code></li>" for c in commands) + "</ol></details>")
    records = read_records(run_dir) if (run_dir / "records").is_dir() else []
    if records and not (run_dir / "case.json").is_file():
        summary = write_summary(run_dir)
        parts.append(summary_section(summary))
        parts.append(outcome_bars(records))
    parts.append(paper_section(run_dir, page.parent))
    parts.append(cases_section(_case_dirs(run_dir, cases), page.parent))
    if records and replays:
        parts.append(replays_section(run_dir, records, page.parent, max_frames=max_frames))
    # after load, the page notes how many of its images decoded (a headless browser's DOM dump shows it)
    parts.append("<script>window.addEventListener('load',function(){var im=[].slice.call(document.images);"
                 "document.body.setAttribute('data-images',im.length);document.body.setAttribute('data-images-loaded',"
                 "im.filter(function(i){return i.complete&&i.naturalWidth>0}).length)});</script>")
    parts.append("</body></html>\n")
    page.write_text("\n".join(p for p in parts if p))
    return page


def default_cases() -> list[Path]:
    """The committed corner-case folders (results/cases/case*), if any."""
    return sorted(p for p in (RESULTS_DIR / "cases").glob("case*") if (p / "case.json").is_file())
