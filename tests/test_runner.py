"""runner.py end to end, as a user calls it (subprocess from the repo root)."""

from __future__ import annotations

import csv
import json
import time
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parent.parent
TOWN01_NET = REPO_ROOT / "sumo_nets" / "town01" / "town01.net.xml"


def test_routes_json_lists_town01(cli):
    proc = cli("routes", "--routes", "town01", "--json")
    assert proc.returncode == 0, proc.stderr
    rows = json.loads(proc.stdout)
    assert [r["id"] for r in rows] == [f"town01_0{i}" for i in range(1, 8)]
    for r in rows:
        assert {"id", "town", "length_m", "weather", "daylight", "events"} <= set(r)
        assert r["town"] == "town01"
        assert 400.0 <= r["length_m"] <= 2000.0, r
        assert isinstance(r["events"], list)
    # seven routes, seven weathers (one each)
    assert len({r["weather"] for r in rows}) == 7
    # the plain listing has the same ids, one per line after the header
    plain = cli("routes", "--routes", "town01")
    assert plain.returncode == 0
    assert [l.split()[0] for l in plain.stdout.strip().splitlines()[1:]] == [r["id"] for r in rows]


def test_routes_all_includes_town01(cli):
    proc = cli("routes", "--json")
    assert proc.returncode == 0, proc.stderr
    ids = [r["id"] for r in json.loads(proc.stdout)]
    assert {f"town01_0{i}" for i in range(1, 8)} <= set(ids)
    assert len(ids) == len(set(ids))


def test_agents_lists_expert(cli):
    proc = cli("agents")
    assert proc.returncode == 0
    names = [l.split()[0] for l in proc.stdout.strip().splitlines()]
    assert "expert" in names


def test_build_nets_check_town01(cli):
    proc = cli("build-nets", "--check", "town01")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stdout.strip() == "town01: matches its sources"


def test_unknown_agent_exits_2_before_any_simulation(cli, tmp_path):
    out = tmp_path / "out"
    t0 = time.monotonic()
    proc = cli("evaluate", "--agent", "nope", "--routes", "town01_01", "--out", out)
    wall = time.monotonic() - t0
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1
    assert lines[0].startswith("error: --agent: unknown agent 'nope'")
    assert "expert" in lines[0]  # the known names are listed
    assert not out.exists()  # nothing was written, nothing ran
    assert proc.stdout == ""
    assert wall < 20.0


def test_unknown_route_id(cli):
    proc = cli("routes", "--routes", "town01_99")
    assert proc.returncode == 2
    assert proc.stderr.strip() == "error: --routes: unknown route or town 'town01_99'"


def test_random_routes_on_user_net(cli):
    proc = cli("routes", "--net", TOWN01_NET, "--random-routes", "3", "--json")
    assert proc.returncode == 0, proc.stderr
    rows = json.loads(proc.stdout)
    assert [r["id"] for r in rows] == ["town01_rand000", "town01_rand001", "town01_rand002"]
    assert all(r["town"] == "town01" and r["length_m"] > 50.0 for r in rows)
    again = cli("routes", "--net", TOWN01_NET, "--random-routes", "3", "--json")
    assert json.loads(again.stdout) == rows


# ----------------------------------------------------------- evaluate
@pytest.fixture(scope="module")
def batch_dir(tmp_path_factory, cli):
    out = tmp_path_factory.mktemp("batch") / "expert"
    proc = cli("evaluate", "--agent", "expert", "--routes", "town01_01", "--out", out, "--density", "0.5",
               "--workers", "1", timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return out, proc


def test_evaluate_writes_record(batch_dir):
    out, _ = batch_dir
    recs = sorted((out / "records").glob("*.json"))
    assert [p.name for p in recs] == ["town01_01__expert__s1.json"]
    rec = json.loads(recs[0].read_text())
    assert rec["route_id"] == "town01_01" and rec["agent"] == "expert" and rec["seed"] == 1
    assert rec["density"] == 0.5  # the command line overrides the route's 1.0
    assert rec["status"] in ("completed", "blocked", "deadlock", "timeout", "deviated", "failed")
    assert rec["status"] != "failed", rec.get("error")
    assert 0.0 <= rec["route_completion"] <= 100.0
    assert rec["route_completion"] > 50.0  # the expert gets well along a 770 m route
    assert rec["driving_score"] == pytest.approx(rec["route_completion"] * rec["infraction_score"], abs=1e-3)
    assert rec["sim_time_s"] > 0 and rec["steps"] == round(rec["sim_time_s"] / 0.05)
    assert isinstance(rec["infractions"], list) and isinstance(rec["events"], list)
    assert {"min_ttc_s", "min_distance_m", "drivable_area_compliant", "comfortable", "progress_m"} <= set(rec["metrics"])
    assert len(rec["trace_sha256"]) == 64
    assert (out / "traces" / "town01_01__expert__s1.parquet").is_file()
    # no temporary files left from the atomic write
    assert not list((out / "records").glob("*.tmp"))


def test_evaluate_writes_summaries(batch_dir):
    out, proc = batch_dir
    rec = json.loads(next((out / "records").glob("*.json")).read_text())
    with open(out / "summary.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 1
    row = rows[0]
    assert row["route_id"] == "town01_01" and row["status"] == rec["status"]
    assert float(row["route_completion"]) == pytest.approx(rec["route_completion"])
    assert int(row["infractions"]) == len(rec["infractions"])
    md = (out / "summary.md").read_text()
    assert "| agent | n | RC | IS | DS |" in md and "town01_01" in md and "## Per town: expert" in md
    summary = json.loads((out / "summary.json").read_text())
    g = summary["agents"]["expert"]
    assert summary["n"] == 1 and g["route_completion"] == pytest.approx(rec["route_completion"], abs=1e-3)
    assert g["driving_score"] == pytest.approx(rec["driving_score"], abs=1e-3)
    cfg = json.loads((out / "config.json").read_text())
    assert [t["route_id"] for t in cfg["tasks"]] == ["town01_01"] and cfg["tasks"][0]["density"] == 0.5
    assert f"town01_01 expert seed 1: {rec['status']}" in proc.stdout


def test_evaluate_reuse_adopts_the_same_agents_records_instead_of_driving(batch_dir, cli, tmp_path):
    src, _ = batch_dir
    out = tmp_path / "again"
    proc = cli("evaluate", "--agent", "expert", "--routes", "town01_01", "--out", out, "--density", "0.5",
               "--workers", "1", "--reuse", src)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "adopted 1 finished record(s) of the same agent configuration, world, scorer revision and" in proc.stdout
    assert str(src) in proc.stdout
    assert "record(s) finished already; running 0" in proc.stdout  # nothing was driven
    name = "town01_01__expert__s1.json"
    rec = json.loads((out / "records" / name).read_text())
    assert rec.pop("adopted_from") == str(src) and rec == json.loads((src / "records" / name).read_text())
    # another density is another task: nothing to adopt, so it is driven
    other = cli("evaluate", "--agent", "expert", "--routes", "town01_01", "--out", tmp_path / "d0", "--density", "0",
                "--workers", "1", "--reuse", src, "--no-traces", timeout=300)
    assert other.returncode == 0 and "adopted" not in other.stdout


def test_evaluate_resumes_only_when_asked(batch_dir, cli):
    out, _ = batch_dir
    rec_path = next((out / "records").glob("*.json"))
    before = rec_path.read_text()
    args = ("evaluate", "--agent", "expert", "--routes", "town01_01", "--out", out, "--density", "0.5", "--workers", "1")
    proc = cli(*args)
    assert proc.returncode == 2
    assert "already holds 1 record(s) of this batch; pass --resume" in proc.stderr
    proc = cli(*args, "--resume")
    assert proc.returncode == 0
    assert "1 record(s) finished already; running 0" in proc.stdout
    assert rec_path.read_text() == before


def _broken_net(folder: Path) -> Path:
    """town01's net with the first phase of signal 's' cut to 4 of its 9
    signals: sumolib reads it (and the route plans on it), SUMO refuses it
    ('Invalid linkIndex ... in connection controlled by 's'')."""
    text = TOWN01_NET.read_text()
    first = text.index('<tlLogic id="s"')
    start = text.index('state="', first) + len('state="')
    end = text.index('"', start)
    assert end - start == 9
    path = folder / "broken.net.xml"
    path.write_text(text[:start] + text[start:start + 4] + text[end:])
    return path


def test_batch_keeps_other_records_when_a_route_fails(tmp_path, cli):
    scen = tmp_path / "scen"
    scen.mkdir()
    broken = _broken_net(tmp_path)
    (scen / "ok_short.toml").write_text('id = "ok_short"\ntown = "town01"\nvia_edges = ["sw_s", "s_c"]\n'
                                        'depart_pos_m = 120.0\ndensity = 0.0\nseed = 5\n')
    (scen / "broken.toml").write_text(f'id = "broken"\nnet = "{broken}"\nvia_edges = ["sw_s", "s_c"]\n'
                                      'density = 0.0\n')
    out = tmp_path / "out"
    proc = cli("evaluate", "--agent", "expert", "--scenarios", scen, "--out", out, "--workers", "2",
               "--no-traces", timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr  # every expected record exists
    recs = {json.loads(p.read_text())["route_id"]: json.loads(p.read_text()) for p in (out / "records").glob("*.json")}
    assert set(recs) == {"ok_short", "broken"}
    assert recs["broken"]["status"] == "failed"
    assert "SUMO failed to start" in recs["broken"]["error"]
    assert recs["broken"]["route_completion"] == 0.0
    assert recs["ok_short"]["status"] == "completed", recs["ok_short"]
    assert recs["ok_short"]["route_completion"] == 100.0
    with open(out / "summary.csv") as fh:
        outcomes = {r["route_id"]: r["status"] for r in csv.DictReader(fh)}
    assert outcomes == {"broken": "failed", "ok_short": "completed"}
    assert not (out / "traces").exists()


def test_summarize_rewrites_tables(batch_dir, cli):
    out, _ = batch_dir
    (out / "summary.csv").unlink()
    proc = cli("summarize", out)
    assert proc.returncode == 0
    assert json.loads(proc.stdout)["n"] == 1 and "expert" in json.loads(proc.stdout)["agents"]
    assert (out / "summary.csv").is_file()


def test_density_zero_on_user_net(cli):
    proc = cli("routes", "--net", TOWN01_NET, "--random-routes", "1", "--density", "0", "--json")
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)[0]["density"] == 0.0


def _short_routes(folder: Path, n: int) -> Path:
    folder.mkdir()
    for i in range(n):
        (folder / f"short{i}.toml").write_text(f'id = "short{i}"\ntown = "town01"\nvia_edges = ["sw_s", "s_c"]\n'
                                               f'depart_pos_m = 120.0\ndensity = 0.0\nseed = {i}\n')
    return folder


def test_resume_after_kill_loses_nothing(tmp_path, cli):
    """kill -9 of the whole batch (runner and its worker) mid-run; the
    finished records survive intact and --resume runs only the rest."""
    import os
    import signal
    import subprocess
    import sys

    scen, out = _short_routes(tmp_path / "scen", 4), tmp_path / "out"
    args = ["evaluate", "--agent", "expert", "--scenarios", str(scen), "--out", str(out), "--workers", "1",
            "--no-traces"]
    proc = subprocess.Popen([sys.executable, "runner.py", *args], cwd=REPO_ROOT, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    t0 = time.monotonic()
    while len(list((out / "records").glob("*.json"))) < 2 and time.monotonic() - t0 < 120:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    done = {p.name: p.read_text() for p in (out / "records").glob("*.json")}
    assert 2 <= len(done) < 4, "the batch must be killed mid-run"
    assert all(json.loads(t)["status"] == "completed" for t in done.values())  # whole, valid records
    resumed = cli(*args, "--resume", timeout=300)
    assert resumed.returncode == 0, resumed.stdout + resumed.stderr
    assert f"{len(done)} record(s) finished already; running {4 - len(done)}" in resumed.stdout
    after = {p.name: p.read_text() for p in (out / "records").glob("*.json")}
    assert len(after) == 4 and all(after[k] == v for k, v in done.items())
    assert not list((out / "records").glob("*.tmp"))
    # the audit trail: the killed batch's start, the resumed batch's start and end (with its wall time)
    log = [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines()]
    assert [e["event"] for e in log] == ["start", "start", "end"]
    assert log[2]["tasks"] == 4 and log[2]["ran"] == 4 - len(done) and log[2]["wall_s"] > 0


def _workers_of(pid: int) -> list[int]:
    """The batch's worker processes: children of ``pid`` that multiprocessing spawned (not its resource tracker)."""
    try:
        kids = Path(f"/proc/{pid}/task/{pid}/children").read_text().split()
    except OSError:
        return []
    out = []
    for kid in map(int, kids):
        try:
            if b"spawn_main" in Path(f"/proc/{kid}/cmdline").read_bytes():
                out.append(kid)
        except OSError:
            pass
    return out


def _group_gone(pgid: int, within_s: float = 15.0) -> bool:
    import os

    t0 = time.monotonic()
    while time.monotonic() - t0 < within_s:
        try:
            os.killpg(pgid, 0)
        except ProcessLookupError:
            return True
        time.sleep(0.1)
    return False


def test_sigterm_stops_a_batch_cleanly_and_a_resume_finishes_it(tmp_path, cli):
    """SIGTERM to the runner alone (how a background batch is stopped) ends
    its workers, writes no record for the routes they were driving, logs the
    stop and exits 128 + 15; a worker ended by SIGTERM stops the batch the
    same way, and is not recorded as a failed route. A resume then drives
    what is left."""
    import os
    import signal
    import subprocess
    import sys

    scen, out = _short_routes(tmp_path / "scen", 4), tmp_path / "out"
    args = ["evaluate", "--agent", "expert", "--scenarios", str(scen), "--out", str(out), "--workers", "2",
            "--no-traces"]

    def records():
        return {p.name: json.loads(p.read_text()) for p in (out / "records").glob("*.json")}

    def start(*extra, records_at_least=0):
        proc = subprocess.Popen([sys.executable, "runner.py", *args, *extra], cwd=REPO_ROOT, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, start_new_session=True)
        t0 = time.monotonic()
        while ((len(records()) < records_at_least or not _workers_of(proc.pid))
               and time.monotonic() - t0 < 120):
            time.sleep(0.05)
        workers = _workers_of(proc.pid)
        assert workers, "the batch must have a worker running"
        return proc, workers

    # 1. SIGTERM to the runner only (its workers get nothing from us), once a route has finished
    proc, workers = start(records_at_least=1)
    os.kill(proc.pid, signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 128 + signal.SIGTERM, err
    assert "stopped: stopped by SIGTERM" in err and "Traceback" not in err
    assert _group_gone(proc.pid), "no worker may outlive the stopped runner"
    first = records()
    assert 1 <= len(first) < 4 and all(r["status"] == "completed" for r in first.values()), first

    # 2. a resumed batch whose worker is ended by SIGTERM stops too, with no failed record for that route
    proc, workers = start("--resume")
    os.kill(workers[0], signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 128 + signal.SIGTERM, err
    assert "stopped by SIGTERM" in err and "worker of" in err and "Traceback" not in err
    assert _group_gone(proc.pid)
    second = records()
    assert len(first) <= len(second) < 4 and all(r["status"] == "completed" for r in second.values()), second

    # 3. the resume finishes exactly the rest, and the audit trail tells the story
    done = cli(*args, "--resume", timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    assert f"{len(second)} record(s) finished already; running {4 - len(second)}" in done.stdout
    final = records()
    assert len(final) == 4 and all(r["status"] == "completed" for r in final.values())
    log = [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines()]
    assert [e["event"] for e in log] == ["start", "stopped", "start", "stopped", "start", "end"]
    assert log[1]["signal"] == log[3]["signal"] == "SIGTERM" and "worker of" in log[3]["why"]


def test_reproduce_drives_a_record_again_and_finds_the_same_drive(batch_dir, tmp_path, cli):
    out, _ = batch_dir
    proc = cli("reproduce", out, "--out", tmp_path / "again", timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "town01_01__expert__s1.json" in proc.stdout and "reproduces" in proc.stdout
    res = json.loads((tmp_path / "again" / "reproduce.json").read_text())
    (row,) = res["records"]
    assert res["reproduced"] == 1 and row["comparable"] and row["same_scores"]
    again = json.loads((tmp_path / "again" / "records" / "town01_01__expert__s1.json").read_text())
    assert again["density"] == 0.5  # the record's density, not the route file's


def test_report_compares_runs(batch_dir, tmp_path, cli):
    out, _ = batch_dir
    scen = _short_routes(tmp_path / "scen", 1)
    other = tmp_path / "cruise"
    proc = cli("evaluate", "--agent", "expert,rules-oracle-pid", "--scenarios", scen, "--out", other, "--workers", "2",
               "--no-traces", timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert len(list((other / "records").glob("*.json"))) == 2
    rep = tmp_path / "rep"
    proc = cli("report", out, other, "--out", rep)
    assert proc.returncode == 0, proc.stderr
    assert "| expert / expert | 1 |" in proc.stdout and "| cruise / rules-oracle-pid | 1 |" in proc.stdout
    assert "| cruise / rules-oracle-pid | 1 |" in (rep / "report.md").read_text()
    data = json.loads((rep / "report.json").read_text())
    assert set(data) == {"expert", "cruise"} and set(data["cruise"]["agents"]) == {"expert", "rules-oracle-pid"}
    assert (rep / "ds.svg").read_text().startswith("<svg") and (rep / "ds_per_town.svg").is_file()
    assert cli("report", tmp_path / "nope").returncode == 2
    # --keep-summaries: the same comparison, and the folders' summary files are not written
    (other / "summary.md").write_text("kept\n")
    proc2 = cli("report", out, other, "--out", tmp_path / "rep2", "--keep-summaries")
    assert proc2.returncode == 0, proc2.stderr
    assert (other / "summary.md").read_text() == "kept\n"
    assert json.loads((tmp_path / "rep2" / "report.json").read_text()) == data


def test_bench_sim_json(cli):
    proc = cli("bench", "sim", "--sim-s", "5", "--density", "0.5", "--json", timeout=120)
    assert proc.returncode == 0, proc.stderr
    res = json.loads(proc.stdout)
    assert res["route"] == "town01_01" and res["sim_s"] == pytest.approx(5.0) and res["steps"] == 100
    assert res["real_time_factor"] > 0
    assert set(res["split_s"]) == {"sumo", "observation", "agent", "scoring", "setup_and_other"}
    assert sum(res["split_share"].values()) <= 1.0
    # the drive's hash: the same seed drives the same trace (the benchmark compares kernels or settings with it)
    again = json.loads(cli("bench", "sim", "--sim-s", "5", "--density", "0.5", "--json", timeout=120).stdout)
    assert len(res["trace_sha256"]) == 64 and again["trace_sha256"] == res["trace_sha256"]
    assert res["kernels"] == again["kernels"]
    assert res["agent_split_ms"] == {}  # the expert reports no parts of its own
    assert set(res["startup_s"]) == {"agent", "world"}


def test_bench_sim_splits_the_network_agents_step(cli):
    proc = cli("bench", "sim", "--agent", "fusionassurance", "--sim-s", "2", "--density", "0.5", "--json", timeout=300)
    assert proc.returncode == 0, proc.stderr
    res = json.loads(proc.stdout)
    split = res["agent_split_ms"]
    for part in ("sensor_lidar", "sensor_camera_front", "sensor_camera_left", "sensor_camera_right",
                 "preprocess", "inference", "decode", "controller", "other"):
        assert part in split, part
    assert all(v >= 0 for k, v in split.items() if k != "other")
    # the parts and what they leave out add up to the agent's time per agent step
    assert sum(split.values()) == pytest.approx(res["per_agent_step_ms"]["agent"], abs=0.01)
    assert split["inference"] > 0 and split["controller"] > 0
    assert "sensor_bev" not in split  # the network reads no BEV raster: none is drawn


def test_paper_reuse_of_a_folder_without_records_is_one_error(cli, tmp_path):
    proc = cli("paper", "--routes", "town01_01", "--seeds", "1", "--reuse", tmp_path / "nowhere",
               "--out", tmp_path / "paper")
    assert proc.returncode == 2
    assert proc.stderr.strip() == f"error: --reuse: {tmp_path / 'nowhere'} is not a batch folder (it has no records/)"
    assert not (tmp_path / "paper").exists()


def test_paper_leaves_its_command_in_the_folders_audit_trail_and_the_report_names_it(cli, tmp_path):
    out = tmp_path / "paper"
    proc = cli("paper", "--routes", "town01_01", "--seeds", "1", "--tables-only", "--out", out)
    assert proc.returncode == 0, proc.stderr
    start, end = (json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines())
    assert start["event"] == "start" and end["event"] == "end" and start["command"] == end["command"]
    assert start["command"][:2] == ["runner.py", "paper"] and "--tables-only" in start["command"]
    assert start["versions"]["python"] and end["wall_s"] >= 0
    proc = cli("report", out, "--html", "--no-replays")
    assert proc.returncode == 0, proc.stderr
    page = (out / "report.html").read_text()
    assert "<summary>made by 1 command</summary><ol><li><code>runner.py paper --routes town01_01 --seeds 1 " \
           "--tables-only --out " in page  # the folded command log (tests/report: it opens in the browser)
