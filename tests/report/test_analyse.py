"""`runner.py analyse speed|standstill|lateral|failures|kernels DIR`: each on a
real driven record and trace (the columns it reads exist), and on hand-made
traces whose answers are known to the second."""

from __future__ import annotations

import copy
import json
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from fusionassurance.core.errors import ConfigError
from fusionassurance.report import analyse
from fusionassurance.running import batch
from fusionassurance.world.route import parse_route


@pytest.fixture(scope="module")
def driven(tmp_path_factory):
    """One real short route driven by rules-oracle-pid with its trace: a batch folder."""
    out = tmp_path_factory.mktemp("batch")
    spec = parse_route({"id": "short", "town": "town01", "via_edges": ["sw_s", "s_c"], "depart_pos_m": 120.0,
                        "density": 0.3, "seed": 4}, "<short>")
    task, = batch.plan_tasks([spec], "rules-oracle-pid", 1, None, out)
    rec = batch.execute(task)
    Path(task.record_path).parent.mkdir(parents=True, exist_ok=True)
    Path(task.record_path).write_text(json.dumps(rec))
    assert rec["status"] == "completed" and Path(task.trace_path).is_file()
    return out, rec


def _write(folder: Path, rec: dict, trace: pd.DataFrame | None = None) -> None:
    (folder / "records").mkdir(parents=True, exist_ok=True)
    (folder / "records" / f"{rec['route_id']}__{rec['agent']}__s{rec['seed']}.json").write_text(json.dumps(rec))
    if trace is not None:
        (folder / "traces").mkdir(exist_ok=True)
        trace.to_parquet(analyse.trace_path(folder, rec), index=False)


def _record(**kw) -> dict:
    base = {"agent": "a", "route_id": "r1", "seed": 1, "status": "completed", "route_completion": 100.0,
            "driving_score": 100.0, "infraction_score": 1.0, "infractions": [], "sim_time_s": 10.0,
            "wall_time_s": 5.0, "numerics": {"cpu": "cpu-x"}, "end_t": 10.0}
    return {**base, **kw}


def test_real_trace_has_every_column_the_analyses_read(driven):
    folder, rec = driven
    sp = analyse.speed(folder)
    assert sp["rows"] == [{"agent": "rules-oracle-pid", "cpu": str(rec["numerics"]["cpu"]), "runs": 1,
                           "wall_s": round(rec["wall_time_s"], 1), "sim_s": round(rec["sim_time_s"], 1),
                           "wall_s_per_sim_s": round(rec["wall_time_s"] / rec["sim_time_s"], 3)}]
    st = analyse.standstill(folder)
    row, = st["rows"]  # counted: the oracle's trace carries the planner's fields
    assert row["agent"] == "rules-oracle-pid" and row["traces"] == 1 and st["records_without_trace"] == 0
    assert abs(row["sim_s"] - rec["sim_time_s"]) < 0.2
    assert 100 >= row["standing_pct"] >= row["standing_planned_stop_pct"] >= row["no_sign_pct"] >= \
        row["for_nothing_pct"] >= 0
    lat, = analyse.lateral([folder])["rows"]
    assert lat["traces"] == 1 and 0 <= lat["median_abs_lateral_m"] < 1.0  # the oracle keeps to its lane
    fl = analyse.failures(folder)
    assert fl["routes"] == [] and fl["agents"]["rules-oracle-pid"]["status"] == {"completed": 1}
    assert "Every route completed." in analyse.format_failures(fl)
    assert [r["route_id"] for r in analyse.failures(folder, include_completed=True)["routes"]] == ["short"]


def test_standstill_and_lateral_shares_on_known_trace(tmp_path):
    # 10 steps of 1 s: standing in 6 (vx 0); of those the waypoints say stand in 5; a red light in 1 of them, an
    # object in 1 other: 4 s standing with no sign, 3 s for nothing
    t = pd.DataFrame({"t": np.arange(1.0, 11.0), "vx": [0, 0, 0, 0, 0, 0, 5, 5, 5, 5],
                      "dbg_planned_speed_mps": [0, 0, 0, 0, 0, 2, 5, 5, 5, 5],
                      "dbg_p_red_light": [0.9, 0, 0, 0, 0, 0, 0, 0, 0, 0], "dbg_p_stop_sign": 0.0,
                      "dbg_objects": [0, 1, 0, 0, 0, 0, 0, 0, 0, 0],
                      "lateral_m": [0, 0, 0, 0, 0, 0, 0.5, -1.0, 4.0, -3.5]})
    _write(tmp_path, _record(), t)
    _write(tmp_path, _record(route_id="r2"))  # no trace
    row, = analyse.standstill(tmp_path)["rows"]
    assert row == {"agent": "a", "traces": 1, "sim_s": 10.0, "standing_pct": 60.0, "standing_planned_stop_pct": 50.0,
                   "no_sign_pct": 40.0, "for_nothing_pct": 30.0}
    assert "1 record(s) have no trace" in analyse.format_standstill(analyse.standstill(tmp_path))
    # moving rows' |lateral|: 0.5, 1.0, 4.0, 3.5 -> median 2.25, beyond 3 m half the time
    lat, = analyse.lateral([tmp_path])["rows"]
    assert lat["median_abs_lateral_m"] == 2.25 and lat["beyond_3m_pct"] == 50.0
    # paper seed filter: traffic seed 1 is seed K=1, 1001 is K=2
    _write(tmp_path, _record(route_id="r3", seed=1001, wall_time_s=30.0))
    assert analyse.speed(tmp_path, seed=2)["rows"][0]["runs"] == 1
    assert analyse.speed(tmp_path, seed=1)["rows"][0] == {"agent": "a", "cpu": "cpu-x", "runs": 2, "wall_s": 10.0,
                                                          "sim_s": 20.0, "wall_s_per_sim_s": 0.5}


def test_failures_first_infraction_and_last_30s(tmp_path):
    infs = [{"type": "red_light", "t": 50.0, "actor_id": "tl3", "detail": {}},
            {"type": "collision_vehicle", "t": 20.0, "actor_id": "veh7",
             "detail": {"ego_at_fault": True, "ego_speed_mps": 3.0}}]
    t = pd.DataFrame({"t": np.arange(0.5, 100.5, 0.5), "vx": 0.0, "lateral_m": -1.5, "dbg_planned_speed_mps": 0.2,
                      "dbg_p_red_light": 0.1, "dbg_ctrl_obstacles_in_field": 2.0, "dbg_ctrl_front_gap_m": 4.5})
    t.loc[t.t <= 70, "dbg_planned_speed_mps"] = 8.0  # outside the last 30 s: must not move the median
    _write(tmp_path, _record(status="blocked", route_completion=40.0, reason="standing since t=60.0s",
                             infractions=infs, end_t=100.0, blocked_by=[{"id": "veh7"}],
                             world_log={"contacts": [{"t": 20.0}, {"t": 31.0}]}), t)
    _write(tmp_path, _record(route_id="r0", agent="b"))
    _write(tmp_path, _record(route_id="r9", agent="b", status="failed", error="worker process died (exit code 7)"))
    res = analyse.failures(tmp_path)
    assert [(r["agent"], r["route_id"], r["status"]) for r in res["routes"]] == [("a", "r1", "blocked"),
                                                                                  ("b", "r9", "failed")]
    blocked, failed = res["routes"]
    assert blocked["first_infraction"] == {"type": "collision_vehicle", "t": 20.0, "actor": "veh7",
                                           "what": "collision_vehicle (at fault, ego moving)"}
    assert blocked["blocked_by"] == ["veh7"] and blocked["contacts"] == 2
    assert blocked["last_30s"] == {"planned_speed_mps": 0.2, "p_red_light": 0.1, "obstacles_in_field": 2.0,
                                   "front_gap_m": 4.5, "abs_lateral_m": 1.5}
    assert failed["why"] == "worker process died (exit code 7)" and failed["last_30s"] is None
    assert res["agents"]["b"]["status"] == {"completed": 1, "failed": 1}
    assert res["agents"]["a"]["infractions"] == {"collision_vehicle (at fault, ego moving)": 1, "red_light": 1}
    md = analyse.format_failures(res)
    assert "| a | r1 | 1 | blocked | 40.0 | standing since t=60.0s; blocked by veh7 |" in md
    assert "0.20 m/s, 0.10, 2, 4.5 m, 1.5 m" in md
    assert [r["route_id"] for r in analyse.failures(tmp_path, agent="b")["routes"]] == ["r9"]


def test_kernels_pairs_old_commit_with_fingerprinted_records(tmp_path):
    git = lambda *a: subprocess.run(["git", *a], cwd=tmp_path, check=True, capture_output=True, text=True)
    git("init", "-q")
    git("config", "user.email", "t@t")
    git("config", "user.name", "t")
    folder = tmp_path / "results" / "paper"
    old = [_record(route_id="r1", driving_score=50.0, trace_sha256="h1", numerics=None),
           _record(route_id="r2", driving_score=80.0, trace_sha256="h2", numerics=None)]
    for r in old:
        _write(folder, r)
    git("add", ".")
    git("commit", "-q", "-m", "old")
    commit = git("rev-parse", "HEAD").stdout.strip()
    _write(folder, _record(route_id="r1", driving_score=50.0, trace_sha256="h1"))  # identical
    _write(folder, _record(route_id="r2", driving_score=60.0, status="blocked", trace_sha256="h3"))
    row, = analyse.kernels(folder, old=commit)["rows"]
    assert row == {"agent": "a", "pairs": 2, "identical_traces": 1, "outcome_changed": 1, "mean_abs_ds_change": 10.0,
                   "ds_old": 65.0, "ds_new": 55.0, "rc_old": 100.0, "rc_new": 100.0}
    with pytest.raises(ConfigError, match="no such commit"):
        analyse.kernels(folder, old="0" * 12)


def test_cli_analyse(cli, driven, tmp_path):
    folder, _ = driven
    p = cli("analyse", "failures", folder)
    assert p.returncode == 0, p.stderr
    assert "**rules-oracle-pid**: 1 run(s), 1 completed" in p.stdout
    p = cli("analyse", "speed", folder, "--json")
    assert p.returncode == 0 and json.loads(p.stdout)["rows"][0]["agent"] == "rules-oracle-pid"
    p = cli("analyse", "standstill", tmp_path)  # not a batch folder: one line naming it
    assert p.returncode == 2 and str(tmp_path) in p.stderr and "records" in p.stderr
    p = cli("analyse", "speed", folder, folder)
    assert p.returncode == 2 and "takes one batch folder" in p.stderr


def test_nothing_executable_under_results():
    """The analyses live in the package; results/ holds data, tables and figures only."""
    results = Path(__file__).resolve().parents[2] / "results"
    scripts = [p.relative_to(results).as_posix() for p in results.rglob("*")
               if p.is_file() and (p.suffix in (".py", ".sh") or p.stat().st_mode & 0o111)]
    assert scripts == []


def test_ablation_compares_each_row_with_the_base_on_the_pairs_both_drove(tmp_path):
    base, off = "oracle-mpc-pf", "oracle-mpc-pf+mpc_pf-no-acc_follow-no-speed_cap"
    hit = {"type": "collision_vehicle", "detail": {"ego_at_fault": True}}
    for rec in (_record(agent=base, route_id="r1", driving_score=80.0),
                _record(agent=base, route_id="r2", driving_score=60.0, status="deadlock"),
                _record(agent=base, route_id="r3", driving_score=10.0),  # the ablation row did not drive r3
                _record(agent=off, route_id="r1", driving_score=50.0, infractions=[hit]),
                _record(agent=off, route_id="r2", driving_score=70.0),
                _record(agent="expert", route_id="r1", driving_score=100.0)):
        _write(tmp_path, rec)
    res = analyse.ablation(tmp_path, base)
    rows = {r["agent"]: r for r in res["rows"]}
    a = rows[off]
    assert a["switches_off"] == ["acc_follow", "speed_cap"] and "time gap" in a["what"]
    assert (a["n"], a["driving_score"], a["base_driving_score"], a["delta_driving_score"]) == (2, 60.0, 70.0, -10.0)
    assert (a["completed"], a["at_fault_collisions"]) == (2, 1)
    assert (a["better"], a["worse"]) == (1, 1) and [m["route_id"] for m in a["moved"]] == ["r1", "r2"]  # worst first
    assert (rows["expert"]["n"], rows["expert"]["delta_driving_score"]) == (1, 20.0)  # on r1 only
    assert rows[base]["n"] == 3 and rows[base]["delta_driving_score"] == 0.0
    md = analyse.format_ablation(res)
    assert f"| `{off}` | `acc_follow` off, `speed_cap` off | 2 |" in md and "| -10.0 | 1 / 1 |" in md
    with pytest.raises(ConfigError, match="no records of the base row"):
        analyse.ablation(tmp_path, "oracle-pid")


def test_nets_sets_the_pace_against_sumos_cars_per_network(tmp_path):
    def rec(rid, town, rc, length, t, v_tr, n_tr, removed=0, status="completed"):
        return _record(route_id=rid, town=town, agent="expert", route_completion=rc, route_length_m=length,
                       sim_time_s=t, status=status,
                       world_log={"route_traffic": {"mean_speed_mps": v_tr, "samples": n_tr},
                                  "gridlock_removed": [{"t": 1.0, "vehicle_id": f"v{k}", "stood_s": 121.0}
                                                       for k in range(removed)]})
    a, b = tmp_path / "a", tmp_path / "b"
    _write(a, rec("n1_r0", "n1", 100.0, 600.0, 100.0, 4.0, 100, removed=2))  # 6 m/s against 4: pace 1.5
    _write(a, rec("n1_r1", "n1", 50.0, 800.0, 200.0, 2.0, 300, status="timeout"))  # 2 m/s against 2: 1.0
    _write(b, rec("n2_r0", "n2", 100.0, 500.0, 50.0, None, 0))  # no car on its edges
    res = analyse.nets([a, b])
    rows = {r["net"]: r for r in res["rows"]}
    n1 = rows["n1"]
    assert (n1["runs"], n1["completed"], n1["outcomes"]) == (2, 1, {"completed": 1, "timeout": 1})
    assert n1["ego_mean_speed_mps"] == pytest.approx(1000.0 / 300.0, abs=0.01)
    assert n1["traffic_mean_speed_mps"] == pytest.approx((4.0 * 100 + 2.0 * 300) / 400, abs=0.01)  # by samples
    assert n1["median_route_pace"] == pytest.approx(1.25) and n1["gridlock_removed"] == 2
    assert n1["longest_removed_stand_s"] == 121.0
    assert rows["n2"]["traffic_mean_speed_mps"] is None and rows["n2"]["pace"] is None
    assert rows["n2"]["longest_removed_stand_s"] is None
    md = analyse.format_nets(res)
    assert "| n1 | expert | 2 | 1 (50%) | completed 1, timeout 1 |" in md and "| n2 |" in md
    assert "| 2 | 121 |" in md and md.rstrip().endswith("| 0 | — |")
