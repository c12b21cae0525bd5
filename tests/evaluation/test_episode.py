"""run_episode (in this process: one World at a time), records and summaries."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

import batch_test_agents  # noqa: F401  (registers test_raiser)
from fusionassurance.evaluation.episode import TRACE_COLUMNS, run_episode, setup_route, trace_digest
from fusionassurance.evaluation.records import read_records, record_name, write_json_atomic
from fusionassurance.evaluation.summary import COLUMNS, global_summary, records_frame, write_summary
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
    assert rec["outcome"] == "completed", rec
    assert rec["route_completion"] == 100.0
    assert rec["error"] is None and rec["collisions"] == []
    assert rec["density"] == 0.0  # the argument overrides the route's 1.0
    assert rec["route_length_m"] == pytest.approx(short_setup.route.length_m, abs=1e-3)
    assert rec["sim_time_s"] == pytest.approx(rec["steps"] * 0.05)
    # well inside the timeout (0.8 s/m + 5 s), at a sensible speed
    assert rec["sim_time_s"] < 0.8 * rec["route_length_m"] + 5.0
    assert 3.0 < rec["mean_speed_mps"] < 14.0
    df = pd.read_parquet(trace_path)
    assert tuple(df.columns) == TRACE_COLUMNS
    assert trace_digest(df.to_numpy()) == rec["trace_sha256"]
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
    assert rec["outcome"] == "error"
    assert rec["error"].startswith("RuntimeError: agent bug at t=1")
    assert "Traceback" in rec["error"]
    assert rec["sim_time_s"] == pytest.approx(1.0)
    assert 0.0 < rec["route_completion"] < 5.0
    # the world was closed: the next episode in this process starts fine
    rec2 = run_episode(short_setup, "expert", seed=3, density=0.0, max_sim_s=2.0)
    assert rec2["sim_time_s"] == pytest.approx(2.0)
    assert "max_sim_s" in rec2["reason"] and rec2["outcome"] != "completed"


def test_records_atomic_write_and_read(tmp_path):
    assert record_name("town01_01", "expert", 7) == "town01_01__expert__s7.json"
    p = tmp_path / "records" / record_name("r", "expert", 1)
    write_json_atomic(p, {"b": 2, "a": [1, 2]})
    write_json_atomic(p, {"b": 3, "a": [1]})  # overwrite in place
    assert json.loads(p.read_text()) == {"a": [1], "b": 3}
    assert [x.name for x in p.parent.iterdir()] == [p.name]  # no temporary left
    write_json_atomic(tmp_path / "records" / "q.json", {"x": 1})
    assert read_records(tmp_path) == [{"x": 1}, {"a": [1], "b": 3}]  # sorted by file name


def _rec(route_id, seed, outcome, rc, collisions=(), **kw):
    return {"route_id": route_id, "town": "town01", "seed": seed, "density": 1.0, "weather": "clear",
            "daylight": "noon", "route_length_m": 500.0, "outcome": outcome, "route_completion": rc,
            "collisions": list(collisions), "sim_time_s": 10.0, "mean_speed_mps": 5.0, "wall_time_s": 1.0, **kw}


def test_summary_tables(tmp_path):
    recs = [_rec("b", 0, "completed", 100.0, [{"ego_at_fault": True}, {"ego_at_fault": False}]),
            _rec("a", 1000, "blocked", 40.0), _rec("a", 0, "error", 0.0, wall_time_s=None)]
    df = records_frame(recs)
    assert list(df.columns) == COLUMNS
    assert list(zip(df["route_id"], df["seed"])) == [("a", 0), ("a", 1000), ("b", 0)]
    assert list(df["collisions"]) == [0, 0, 2] and list(df["collisions_at_fault"]) == [0, 0, 1]
    g = global_summary(df)
    assert g["n"] == 3
    assert g["route_completion_mean"] == pytest.approx(140.0 / 3, abs=1e-3)
    assert g["completed_share"] == pytest.approx(1 / 3, abs=1e-4)
    assert g["collisions_total"] == 2 and g["collisions_at_fault_total"] == 1
    assert g["outcomes"] == {"blocked": 1, "completed": 1, "error": 1}
    assert g["wall_time_s_total"] == pytest.approx(2.0)
    assert global_summary(records_frame([])) == {"n": 0}
    for r in recs:
        write_json_atomic(tmp_path / "records" / f"{r['route_id']}_{r['seed']}.json", r)
    out = write_summary(tmp_path, title="t")
    assert out == g
    assert (tmp_path / "summary.md").read_text().startswith("# t\n")
    assert pd.read_csv(tmp_path / "summary.csv")["route_id"].tolist() == ["a", "a", "b"]
