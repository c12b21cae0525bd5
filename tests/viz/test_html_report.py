"""runner.py report DIR --html: the page opens from disk in headless
Chromium with its tables, outcome bars, case figures and GIF replays."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess

import pytest

from fusionassurance.evaluation.batch import plan_tasks, run_local
from fusionassurance.evaluation.cases import run_case
from fusionassurance.viz.html import write_html
from fusionassurance.world.route import parse_route


def _chromium() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    if os.environ.get("CI"):
        pytest.fail("chromium is not installed (.ci/run installs Debian's chromium package)")
    pytest.skip("chromium is not installed (apt-get install chromium)")


def _dom(page) -> str:
    proc = subprocess.run([_chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
                           "--virtual-time-budget=10000", "--dump-dom", page.resolve().as_uri()],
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
    from fusionassurance import numerics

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

    from fusionassurance.viz.html import replays_section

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
    from fusionassurance.evaluation.paper import write_paper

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
    from fusionassurance.evaluation.summary import build_summary
    from fusionassurance.viz.html import summary_section

    out, _ = run_dir
    recs = [json.loads(p.read_text()) for p in sorted((out / "records").glob("*.json"))]
    assert "more than one set" not in summary_section(build_summary(recs))
    recs[1]["numerics"] = None  # a record from before fingerprints
    html = summary_section(build_summary(recs))
    assert "unknown kernels (before numerics fingerprints) (1)" in html
    assert "more than one set of numerical kernels" in html
