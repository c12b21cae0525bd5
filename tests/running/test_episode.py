"""run_episode (in this process: one World at a time), records and summaries."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

import batch_test_agents  # noqa: F401  (registers test_raiser)
from fusionassurance.running.episode import TRACE_COLUMNS, WALL_FIELDS, run_episode, setup_route, trace_digest
from fusionassurance.scoring.records import read_records, record_name, write_json_atomic
from fusionassurance.report.summary import COLUMNS, build_summary, records_frame, write_summary
from fusionassurance.world.route import parse_route


@pytest.fixture(scope="module")
def short_setup(town01_net):
    spec = parse_route({"id": "short", "town": "town01", "via_edges": ["sw_s", "s_c"], "depart_pos_m": 120.0,
                        "density": 1.0, "seed": 3}, "<short>")
    return setup_route(spec, town01_net)


def test_setup_route(short_setup, town01_net):
    assert short_setup.network is town01_net
    assert short_setup.town.name == "town01"
    assert short_setup.route.edges == ["sw_s", "s_c"]


def test_expert_completes_short_route_with_trace(short_setup, tmp_path):
    trace_path = tmp_path / "t.parquet"
    rec = run_episode(short_setup, "expert", seed=3, density=0.0, trace_path=trace_path)
    assert rec["status"] == "completed", rec
    assert rec["route_completion"] == 100.0 and rec["infraction_score"] == 1.0 and rec["driving_score"] == 100.0
    assert rec["error"] is None and rec["infractions"] == []
    assert rec["density"] == 0.0  # the argument overrides the route's 1.0
    assert rec["numerics"]["codegen"] == "none"  # the expert builds no solver
    assert rec["numerics"]["torch"] is False  # ... and runs no network: its signature leaves MKL out
    assert rec["route_length_m"] == pytest.approx(short_setup.route.length_m, abs=1e-3)
    assert rec["sim_time_s"] == pytest.approx(rec["steps"] * 0.05)
    # well inside the timeout (0.8 s/m + 5 s), at a sensible speed
    assert rec["sim_time_s"] < 0.8 * rec["route_length_m"] + 5.0
    assert 3.0 < rec["metrics"]["mean_speed_mps"] < 14.0
    df = pd.read_parquet(trace_path)
    assert tuple(df.columns[:len(TRACE_COLUMNS)]) == TRACE_COLUMNS
    assert {"speed_limit_mps", "lane_id", "wall_agent_ms", "dbg_v_des", "dbg_reason"} <= set(df.columns)
    assert trace_digest(df[list(TRACE_COLUMNS)].to_numpy()) == rec["trace_sha256"]
    t = df["t"].to_numpy()
    assert np.allclose(np.diff(t), 0.1)  # the agent acts at 10 Hz
    assert t[-1] <= rec["sim_time_s"]
    assert np.all(np.diff(df["route_s"]) > -0.5)  # progress (nearly) monotone
    assert df["route_s"].iloc[-1] > short_setup.route.length_m - 15.0
    assert df["lateral_m"].abs().max() < 1.0  # it followed the lane
    assert df["vx"].min() >= 0.0
    assert (df["n_actors"] == 0).all()  # density 0


def test_agent_exception_is_recorded_not_raised(short_setup):
    rec = run_episode(short_setup, "test_raiser", seed=3, density=0.0)
    assert rec["status"] == "failed"
    assert rec["error"].startswith("RuntimeError: agent bug at t=1")
    assert "Traceback" in rec["error"]
    assert rec["sim_time_s"] == pytest.approx(1.0)
    assert 0.0 < rec["route_completion"] < 5.0
    # the world was closed: the next episode in this process starts fine
    rec2 = run_episode(short_setup, "expert", seed=3, density=0.0, max_sim_s=2.0)
    assert rec2["sim_time_s"] == pytest.approx(2.0)
    assert "max_sim_s" in rec2["reason"] and rec2["status"] == "stopped"


def test_records_atomic_write_and_read(tmp_path):
    assert record_name("town01_01", "expert", 7) == "town01_01__expert__s7.json"
    p = tmp_path / "records" / record_name("r", "expert", 1)
    write_json_atomic(p, {"b": 2, "a": [1, 2]})
    write_json_atomic(p, {"b": 3, "a": [1]})  # overwrite in place
    assert json.loads(p.read_text()) == {"a": [1], "b": 3}
    assert [x.name for x in p.parent.iterdir()] == [p.name]  # no temporary left
    write_json_atomic(tmp_path / "records" / "q.json", {"x": 1})
    assert read_records(tmp_path) == [{"x": 1}, {"a": [1], "b": 3}]  # sorted by file name


def test_records_are_standard_json_even_with_non_finite_numbers(tmp_path):
    p = tmp_path / "r.json"
    write_json_atomic(p, {"solver": {"max_time_ms": float("inf")}, "ttc": [float("nan"), 1.5, -float("inf")]})
    text = p.read_text()
    assert "Infinity" not in text and "NaN" not in text
    assert json.loads(text, parse_constant=lambda c: pytest.fail(f"non-standard JSON constant {c}")) == {
        "solver": {"max_time_ms": "inf"}, "ttc": ["nan", 1.5, "-inf"]}


def _rec(agent, route_id, seed, status, rc, is_, infractions=(), rep=0, town="town01", **kw):
    return {"agent": agent, "route_id": route_id, "town": town, "seed": seed, "repetition": rep, "density": 1.0,
            "weather": "clear", "daylight": "noon", "route_length_m": 500.0, "status": status,
            "route_completion": rc, "infraction_score": is_, "driving_score": rc * is_,
            "infractions": [{"type": t, "t": 1.0} for t in infractions], "sim_time_s": 10.0, "wall_time_s": 1.0,
            "metrics": {"min_ttc_s": 2.0, "min_distance_m": 1.0, "drivable_area_compliant": True,
                        "comfortable": True}, **kw}


def test_summary_tables(tmp_path):
    recs = [_rec("expert", "b", 0, "completed", 100.0, 0.6, ["collision_vehicle"]),
            _rec("expert", "a", 1000, "blocked", 40.0, 1.0, rep=1),
            _rec("expert", "a", 0, "completed", 100.0, 1.0),
            _rec("expert", "b", 1000, "failed", 0.0, 1.0, rep=1, wall_time_s=None),
            _rec("other", "a", 0, "completed", 100.0, 0.7, ["red_light"], town="town02",
                 events=[{"id": "e", "type": "cut_in", "ability": "merging", "triggered_t": 3.0, "success": True}])]
    df = records_frame(recs)
    assert list(df.columns) == COLUMNS
    assert list(zip(df["agent"], df["route_id"], df["seed"])) == [("expert", "a", 0), ("expert", "a", 1000),
                                                                  ("expert", "b", 0), ("expert", "b", 1000),
                                                                  ("other", "a", 0)]
    assert list(df["collision_vehicle"]) == [0, 0, 1, 0, 0] and list(df["red_light"]) == [0, 0, 0, 0, 1]
    s = build_summary(recs)
    e = s["agents"]["expert"]
    assert e["n"] == 4 and e["routes"] == 2 and e["repetitions"] == 2
    # plain means over route x seed
    assert e["route_completion"] == pytest.approx(60.0)
    assert e["infraction_score"] == pytest.approx(0.9)
    assert e["driving_score"] == pytest.approx((60.0 + 40.0 + 100.0 + 0.0) / 4)
    # spread: the per-repetition means are DS 80 (rep 0) and 20 (rep 1)
    assert e["driving_score_std"] == pytest.approx(np.std([80.0, 20.0], ddof=1), abs=1e-3)
    assert e["success_rate"] == pytest.approx(0.25)  # one route completed with no infraction
    assert e["outcomes"] == {"blocked": 1, "completed": 2, "failed": 1}
    km = (1.0 + 0.4 + 1.0) * 0.5
    assert e["completed_km"] == pytest.approx(km)
    assert e["infractions"]["collision_vehicle"] == 1
    assert e["infractions_per_km"]["collision_vehicle"] == pytest.approx(1 / km, abs=1e-4)
    assert set(e["towns"]) == {"town01"}
    o = s["agents"]["other"]
    assert o["abilities"] == {"merging": {"events": 1, "triggered": 1, "passed": 1, "success_rate": 1.0}}
    assert set(o["towns"]) == {"town02"}
    assert build_summary([]) == {"n": 0, "agents": {}}
    for r in recs:
        write_json_atomic(tmp_path / "records" / f"{r['agent']}_{r['route_id']}_{r['seed']}.json", r)
    out = write_summary(tmp_path, title="t")
    assert out["agents"]["expert"]["driving_score"] == e["driving_score"]
    md = (tmp_path / "summary.md").read_text()
    assert md.startswith("# t\n")
    assert "| expert | 4 | 60.000 ± " in md and "| other | 1 | 100.000 | 0.700 | 70.000 | 0.0% |" in md
    assert "## Per ability" in md and "## Per town: expert" in md
    assert pd.read_csv(tmp_path / "summary.csv")["route_id"].tolist() == ["a", "a", "b", "b", "a"]


def test_summary_counts_the_collisions_the_ego_did_not_cause():
    cat = {False: {"category": "active_rear_collision"}, True: {"category": "active_front_collision"}, None: {}}
    hit = lambda at_fault: {"type": "collision_vehicle", "t": 1.0, "detail": {"ego_at_fault": at_fault, **cat[at_fault]}}
    recs = [_rec("expert", "a", 0, "completed", 100.0, 0.36, infractions=()),
            _rec("expert", "b", 0, "completed", 100.0, 0.6)]
    recs[0]["infractions"] = [hit(False), hit(True), hit(None),
                              {"type": "collision_pedestrian", "t": 2.0,
                               "detail": {"ego_at_fault": False, "category": "stopped_ego_collision"}},
                              {"type": "collision_vehicle", "t": 2.5, "detail": {"ego_at_fault": False}},
                              {"type": "red_light", "t": 3.0, "detail": {"ego_at_fault": False}}]
    df = records_frame(recs)
    # unknown fault (None), a contact without nuPlan's category (a world revision 1-2 record) and a red light do not count
    assert list(df["collisions_not_at_fault"]) == [2, 0]
    e = build_summary(recs)["agents"]["expert"]
    assert e["collisions_not_at_fault"] == 2 and e["infractions"]["collision_vehicle"] == 4  # all still count


def test_summary_says_which_world_made_the_records(tmp_path):
    from fusionassurance.world.simulation import WORLD_REVISION, world_signature

    recs = [_rec("expert", "a", 0, "completed", 100.0, 1.0, world=world_signature()),
            _rec("expert", "b", 0, "completed", 100.0, 1.0, world=world_signature())]
    for r in recs:
        write_json_atomic(tmp_path / "records" / f"{r['route_id']}.json", r)
    write_summary(tmp_path)
    md = (tmp_path / "summary.md").read_text()
    assert f"expert: world revision {WORLD_REVISION} (2 records)" in md and "more than one world revision" not in md
    older = {k: v for k, v in recs[1].items() if k != "world"}  # a record from before the signature
    write_json_atomic(tmp_path / "records" / "b.json", older)
    assert build_summary([recs[0], older])["agents"]["expert"]["worlds"] == {
        "world revision 1 (SUMO's drivers only)": 1, f"world revision {WORLD_REVISION}": 1}
    write_summary(tmp_path)
    assert "more than one world revision" in (tmp_path / "summary.md").read_text()


def test_summary_says_which_kernels_made_the_records(tmp_path):
    from fusionassurance.core import numerics
    from fusionassurance.world.simulation import world_signature

    here = numerics.fingerprint(torch=False)
    recs = [_rec("expert", r, 0, "completed", 100.0, 1.0, world=world_signature(), numerics=here) for r in "ab"]
    for r in recs:
        write_json_atomic(tmp_path / "records" / f"{r['route_id']}.json", r)
    write_summary(tmp_path)
    md = (tmp_path / "summary.md").read_text()
    assert f"expert: kernels {here['signature']}" in md and "(2 records)" in md
    assert "more than one set of numerical kernels" not in md
    write_json_atomic(tmp_path / "records" / "b.json", {**recs[1], "numerics": None})  # a record from before
    write_summary(tmp_path)
    md = (tmp_path / "summary.md").read_text()
    assert "unknown kernels (before numerics fingerprints) (1 records)" in md
    assert "more than one set of numerical kernels" in md
