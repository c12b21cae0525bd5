"""runner.py report DIR --html: the page opens from disk in headless
Chromium with its tables, outcome bars, case figures and GIF replays; its
command log is folded and its per-route table filters by agent, town, status."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
from html import unescape

import pytest

from fusionassurance.running.batch import plan_tasks, run_local
from fusionassurance.experiments.cases import run_case
from fusionassurance.report.html import write_html
from fusionassurance.world.route import parse_route


def _chromium() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    if os.environ.get("CI"):
        pytest.fail("chromium is not installed (.ci/run installs Debian's chromium package)")
    pytest.skip("chromium is not installed (apt-get install chromium)")


def _dom(page, hash_: str = "") -> str:
    proc = subprocess.run([_chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
                           "--virtual-time-budget=10000", "--dump-dom", page.resolve().as_uri() + hash_],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    specs = [parse_route({"id": f"html_{k}", "town": "town01", "via_edges": ["sw_s"], "density": 0.5, "seed": k,
                          "arrival_margin_m": 150.0}, f"html_{k}.toml") for k in (1, 2)]
    run_local(plan_tasks(specs, ["expert"], 1, None, out), workers=1, progress=lambda line: None)
    case = out / "case3"
    run_case(3, case, controllers=["MPC+PF"], figures=True)
    return out, case


def test_html_report_opens_from_disk_with_tables_bars_cases_and_replays(run_dir):
    out, case = run_dir
    page = write_html(out, cases=[case], max_frames=12)
    assert page == out / "report.html"
    dom = _dom(page)
    assert re.search(r'<table class="summary">.*?<td>expert</td>', dom, re.S), "summary table with the agent row"
    from fusionassurance.core import numerics

    assert f"kernels {numerics.signature(torch=False)}" in dom and "(2)" in dom, "which kernels made the records"
    assert "more than one set of numerical kernels" not in dom
    assert len(re.findall(r'class="route-row"', dom)) == 2, "one outcome bar per route"
    assert len(re.findall(r'class="replay-gif"', dom)) == 2, "one replay per route"
    assert len(re.findall(r'class="case-figure"', dom)) >= 2, "the case's figures"
    assert "Case 3:" in dom
    n = int(re.search(r'data-images="(\d+)"', dom).group(1))
    loaded = int(re.search(r'data-images-loaded="(\d+)"', dom).group(1))
    assert n >= 4 and loaded == n, f"{loaded} of {n} images decoded from disk"
    for gif in (out / "replays").glob("*.gif"):
        assert gif.read_bytes()[:6] == b"GIF89a"


def test_html_report_of_a_case_folder_shows_its_replays(run_dir):
    _, case = run_dir
    dom = _dom(write_html(case, max_frames=8))
    assert len(re.findall(r'class="replay-gif"', dom)) == 1 and "MPC+PF" in dom
    loaded = int(re.search(r'data-images-loaded="(\d+)"', dom).group(1))
    assert loaded == int(re.search(r'data-images="(\d+)"', dom).group(1)) >= 3


def test_a_replay_is_drawn_again_when_its_route_was_driven_again(run_dir):
    import time

    from fusionassurance.report.html import replays_section

    out, _ = run_dir
    stem = sorted((out / "records").glob("*.json"))[0].stem
    replays_section(out, [], out)
    gif, trace = out / "replays" / f"{stem}.gif", out / "traces" / f"{stem}.parquet"
    t = time.time()
    os.utime(trace, (t - 100, t - 100))
    os.utime(gif, (t - 50, t - 50))
    replays_section(out, [], out)
    assert gif.stat().st_mtime == pytest.approx(t - 50)  # newer than its trace: kept
    os.utime(trace, (t - 10, t - 10))  # the route was driven again
    replays_section(out, [], out)
    assert gif.stat().st_mtime >= t - 1  # drawn anew


def test_html_report_of_a_paper_folder_shows_its_tables_claims_and_figure(run_dir, tmp_path):
    from fusionassurance.experiments.paper import write_paper

    out, _ = run_dir
    paper = tmp_path / "paper"
    shutil.copytree(out / "records", paper / "records")
    specs = [parse_route({"id": f"html_{k}", "town": "town01", "via_edges": ["sw_s"], "density": 0.5, "seed": k,
                          "arrival_margin_m": 150.0}, f"html_{k}.toml") for k in (1, 2)]
    for rec in (out / "records").glob("*__expert__*.json"):  # the same runs as two oracle rows of a claim
        for agent in ("oracle-mpc", "oracle-pid"):
            r = json.loads(rec.read_text())
            (paper / "records" / rec.name.replace("__expert__", f"__{agent}__")).write_text(json.dumps({**r, "agent": agent}))
    write_paper(paper, ["expert", "oracle-mpc", "oracle-pid"], specs[:1], 1)  # one route: one shared run
    dom = _dom(write_html(paper, replays=False))
    assert re.search(r'<table class="claims">.*?MPC beats PID.*?\(one run\)', dom, re.S), "a one-run claim, no interval"
    assert "<h2>The paper's tables</h2>" in dom and "Table I: comparison with the state of the art" in dom
    assert re.search(r'<table class="paper">.*?<td>expert</td>', dom, re.S), "the testbed rows with the expert"
    assert re.search(r'<table class="claims">.*?not measured', dom, re.S), "the claims, unmeasured without their rows"
    assert 'src="paper.svg"' in dom
    n = int(re.search(r'data-images="(\d+)"', dom).group(1))
    assert n >= 1 and int(re.search(r'data-images-loaded="(\d+)"', dom).group(1)) == n, "paper.svg decodes"


def test_the_summary_warns_when_records_come_from_several_kernel_sets(run_dir):
    from fusionassurance.report.summary import build_summary
    from fusionassurance.report.html import summary_section

    out, _ = run_dir
    recs = [json.loads(p.read_text()) for p in sorted((out / "records").glob("*.json"))]
    assert "more than one set" not in summary_section(build_summary(recs))
    recs[1]["numerics"] = None  # a record from before fingerprints
    html = summary_section(build_summary(recs))
    assert "unknown kernels (before numerics fingerprints) (1)" in html
    assert "more than one set of numerical kernels" in html


# a page under test gets this script appended: after load it sets the filters named in
# ACTIONS the way a reader does (select a value, a change event), then marks on each
# route row, and on the body for the command log, whether Chromium renders it
PROBE = """<script>window.addEventListener('load',function(){
ACTIONS.forEach(function(a){var s=document.getElementById('filter-'+a[0]);s.value=a[1];
s.dispatchEvent(new Event('change'))});
function vis(e){return e.checkVisibility?e.checkVisibility():e.getClientRects().length>0}
[].forEach.call(document.querySelectorAll('tr.route-row'),function(r){r.setAttribute('data-probe',vis(r)?'shown':'gone')});
var codes=[].slice.call(document.querySelectorAll('details.commands code'));
var det=document.querySelector('details.commands');document.body.setAttribute('data-probe-commands-open',det.open);
document.body.setAttribute('data-probe-commands-rendered',codes.filter(vis).length);det.open=true;
document.body.setAttribute('data-probe-commands-rendered-open',codes.filter(vis).length);
document.body.setAttribute('data-probe-hash',location.hash)});</script>"""

MIXED = [("html_1", "expert", "town01", "completed"), ("html_1", "oracle-mpc", "town01", "blocked"),
         ("html_1", "oracle-pid", "town01", "completed"), ("html_2", "expert", "town02", "completed"),
         ("html_2", "oracle-mpc", "town02", "blocked"), ("html_2", "oracle-pid", "town02", "timeout")]


@pytest.fixture
def mixed_page(run_dir, tmp_path):
    """A folder of six records (the driven ones relabelled: 3 agents x 2 towns, 3 statuses)
    and a command log of three commands; its report.html without replays."""
    out, _ = run_dir
    d = tmp_path / "mixed"
    (d / "records").mkdir(parents=True)
    base = {json.loads(p.read_text())["route_id"]: json.loads(p.read_text()) for p in (out / "records").glob("*.json")}
    for route, agent, town, status in MIXED:
        r = {**base[route], "agent": agent, "town": town, "status": status}
        (d / "records" / f"{route}__{agent}__s{r['seed']}.json").write_text(json.dumps(r))
    cmds = [["runner.py", "evaluate", "--agent", "expert", "--out", str(d)],
            ["runner.py", "evaluate", "--agent", "oracle-mpc", "--resume"], ["runner.py", "summarize", str(d)]]
    lines = [{"event": "start", "command": cmds[0]}, {"event": "end", "command": cmds[0]},
             {"event": "start", "command": cmds[1]}, {"event": "start", "command": cmds[0]},  # a rerun: listed once
             {"event": "start", "command": cmds[2]}]
    (d / "runs.jsonl").write_text("".join(json.dumps(x) + "\n" for x in lines))
    return write_html(d, replays=False), [" ".join(c) for c in cmds]


def _probe(page, actions=(), hash_=""):
    """The DOM of page after PROBE ran with these filter actions, opened at page#hash_:
    {(route, agent): 'shown'|'gone'} per route row, the count text, the body's attributes."""
    probe = page.with_name("probe.html")
    probe.write_text(page.read_text().replace("</body>", PROBE.replace("ACTIONS", json.dumps(list(actions)))
                                              + "</body>"))
    dom = _dom(probe, hash_)
    rows = {}
    for tr in re.findall(r'<tr class="route-row"[^>]*>', dom):
        a = {k: unescape(v) for k, v in re.findall(r'([\w-]+)="([^"]*)"', tr)}
        rows[(a["data-route"], a["data-agent"], a["data-town"], a["data-status"])] = \
            (a["data-probe"], "hidden" in re.sub(r'"[^"]*"', "", tr))
    body = {k: unescape(v) for k, v in re.findall(r'([\w-]+)="([^"]*)"', re.search(r"<body[^>]*>", dom).group(0))}
    return rows, re.search(r'<span id="route-count">([^<]*)</span>', dom).group(1), body, dom


def _shown(rows):
    shown = {k for k, (state, hidden) in rows.items() if state == "shown"}
    assert all(hidden == (state == "gone") for state, hidden in rows.values()), "a row hidden iff not rendered"
    return shown


def test_the_command_log_is_folded_in_a_closed_details_with_its_count(mixed_page):
    page, cmds = mixed_page
    m = re.search(r"<details class='commands'><summary>made by 3 commands</summary>(.*?)</details>", page.read_text())
    assert m, "the command log folds away, closed, its summary line counting the distinct commands"
    assert re.findall(r"<code>([^<]*)</code>", m.group(1)) == cmds, "each distinct started command once, in order"
    rows, count, body, dom = _probe(page)
    assert len(re.findall(r"<code>", dom)) == 3 and len(re.findall(r"<details", dom)) == 1
    assert body["data-probe-commands-open"] == "false", "closed when the page opens"
    assert body["data-probe-commands-rendered"] == "0", "folded: none of the commands is rendered"
    assert body["data-probe-commands-rendered-open"] == "3", "unfolded: all three are"
    assert len(rows) == 6 and _shown(rows) == set(rows) and count == "6 of 6 rows shown", "no filter: every row"


def test_the_route_table_filters_by_agent_town_and_status_from_the_url_hash(mixed_page):
    page, _ = mixed_page
    dom = page.read_text()
    for key, i in (("agent", 1), ("town", 2), ("status", 3)):
        sel = re.search(rf'<select id="filter-{key}"[^>]*>(.*?)</select>', dom).group(1)
        assert re.findall(r'<option value="([^"]*)"', sel) == ["all", *sorted({m[i] for m in MIXED})]
    everything = {m for m in MIXED}
    for hash_, want in (("#agent=oracle-mpc", {m for m in MIXED if m[1] == "oracle-mpc"}),
                        ("#town=town02&status=blocked", {m for m in MIXED if m[2] == "town02" and m[3] == "blocked"}),
                        ("#agent=oracle-pid&town=town01&status=completed",
                         {m for m in MIXED if m[1:] == ("oracle-pid", "town01", "completed")}),
                        ("#status=deadlock", set()),  # a value no row has: not offered, so "all"
                        ("#agent=expert&town=town03", {m for m in MIXED if m[1] == "expert"})):
        rows, count, _, _ = _probe(page, hash_=hash_)
        assert set(rows) == everything
        if hash_ == "#status=deadlock":
            want = everything
        assert _shown(rows) == want, hash_
        assert count == f"{len(want)} of 6 rows shown", hash_


def test_the_route_table_filters_as_the_reader_picks_in_the_selects_and_keeps_it_in_the_hash(mixed_page):
    page, _ = mixed_page
    rows, count, body, _ = _probe(page, actions=[("town", "town02"), ("status", "completed")])
    assert _shown(rows) == {("html_2", "expert", "town02", "completed")} and count == "1 of 6 rows shown"
    assert body["data-probe-hash"] == "#town=town02&status=completed", "the filtered view can be linked to"
    rows, count, body, _ = _probe(page, actions=[("town", "town02"), ("status", "completed"), ("town", "all"),
                                                 ("agent", "oracle-pid")], hash_="#agent=expert")
    assert _shown(rows) == {("html_1", "oracle-pid", "town01", "completed")} and count == "1 of 6 rows shown"
    assert body["data-probe-hash"] == "#agent=oracle-pid&status=completed"
    rows, count, body, _ = _probe(page, actions=[("agent", "oracle-mpc"), ("agent", "all")], hash_="#agent=expert")
    assert _shown(rows) == set(rows) and count == "6 of 6 rows shown" and body["data-probe-hash"] == ""
