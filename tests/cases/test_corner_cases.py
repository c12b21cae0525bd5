"""The paper's corner cases (runner.py case N) on real SUMO with the real
controllers: the outcomes this testbed measures (README, "Corner cases")."""

from __future__ import annotations

import json

import pandas as pd
import pytest

from fusionassurance.core.errors import ConfigError
from fusionassurance.experiments.cases import dump_toml, load_case, overridden_preset, run_case


def _by_label(result):
    return {e["controller"]: e for e in result["controllers"]}


def _collisions(entry):
    return [i for i in entry["infractions"] if i["type"].startswith("collision")]


@pytest.fixture(scope="module")
def case1(tmp_path_factory):
    return run_case(1, tmp_path_factory.mktemp("case1"), controllers=["InterFuser", "MPC+PF"], figures=False)


@pytest.fixture(scope="module")
def case2(tmp_path_factory):
    out = tmp_path_factory.mktemp("case2")
    return out, run_case(2, out, controllers=["InterFuser", "MPC+PF"], figures=True)


@pytest.fixture(scope="module")
def case3(tmp_path_factory):
    out = tmp_path_factory.mktemp("case3")
    return out, run_case(3, out, figures=True)


def test_case1_interfuser_never_passes_the_car_mpc_pf_passes_without_collision(case1):
    e = _by_label(case1)
    pf, itf = e["MPC+PF"], e["InterFuser"]
    assert pf["status"] == "completed" and not _collisions(pf)
    assert pf["min_distance_m"] > 0.5
    # InterFuser's controller brakes for the car beside its anomalous trajectory and stands next to it
    # (0.9 m away) until the route times out: it never gets past.
    assert itf["status"] != "completed"
    assert itf["min_distance_m"] < pf["min_distance_m"]
    assert itf["route_completion"] < 60.0


def test_case2_rule_based_stands_face_to_face_mpc_pf_swerves_and_completes(case2):
    out, result = case2
    e = _by_label(result)
    itf, pf = e["InterFuser"], e["MPC+PF"]
    assert itf["status"] == "deadlock"  # the car it waits for stands on its turn: a standoff, not a plain block
    assert [b["actor_id"] for b in itf["blocked_by"]] == ["target"]
    poses = pd.read_csv(out / itf["actors"])
    last = poses.iloc[-1]
    assert last["waiting"] == 1 and last["speed"] == 0.0, "the target must be waiting for the ego at the end"
    assert itf["actors_waiting_at_end"] == ["target"] and pf["actors_waiting_at_end"] == []
    assert itf["min_distance_m"] < 6.0
    assert pf["status"] == "completed" and not _collisions(pf)
    trace = pd.read_parquet(out / pf["trace"])
    assert trace["dbg_ctrl_potential"].max() > 10.0, "the target's potential must rise"
    assert trace["cmd_accel"].min() < -2.0, "MPC+PF decelerates"
    assert (out / "potential_control.png").stat().st_size > 10_000
    assert "potential_control.png" in json.loads((out / "case.json").read_text())["figures"]
    # each record says how its solver ran: MPC+PF on generated C (gcc is there), InterFuser's controller on none
    recs = {k: json.loads((out / e[k]["record"]).read_text()) for k in ("MPC+PF", "InterFuser")}
    assert recs["MPC+PF"]["numerics"]["codegen"] == "compiled"
    assert recs["InterFuser"]["numerics"]["codegen"] == "none"


def test_case3_potential_field_and_lower_position_weight_keep_more_distance(case3):
    out, result = case3
    e = _by_label(result)
    mpc, pf, low = e["MPC"], e["MPC+PF"], e["MPC+PF (w_pos 10)"]
    for x in (mpc, pf, low):
        assert x["status"] == "completed" and not _collisions(x)
    assert mpc["min_distance_m"] < pf["min_distance_m"] < low["min_distance_m"]
    # the same scene for every controller: the oncoming car drives the same poses
    paths = [pd.read_csv(out / x["actors"])[["t", "x", "y"]].to_numpy() for x in (mpc, pf, low)]
    n = min(len(p) for p in paths)
    assert n > 100
    assert all((p[:n] == paths[0][:n]).all() for p in paths)
    assert {"trajectories.png", "lateral.png"} <= set(result["figures"])


def test_case_files_load_and_bad_fields_are_named(tmp_path):
    for n in (1, 2, 3):
        case = load_case(n)
        assert case.number == n and case.actors and case.controllers
    bad = tmp_path / "bad.toml"
    text = (load_case(3).source and open(load_case(3).source).read())
    bad.write_text(text.replace('kind = "car"', 'kind = "tank"'))
    with pytest.raises(ConfigError, match=r"actors\[0\]\.kind"):
        load_case(str(bad))
    bad.write_text(text.replace("[[controllers]]\nlabel = \"MPC\"\nagent = \"rules-oracle-mpc\"",
                                "[[controllers]]\nlabel = \"MPC\"\nagent = \"no-such-agent\""))
    with pytest.raises(ConfigError, match=r"controllers\[0\]\.agent"):
        load_case(str(bad))


def test_preset_override_is_merged_and_validated(tmp_path):
    path = overridden_preset("rules-oracle-mpc-pf", {"weights": {"w_pos": 6.667}}, tmp_path / "p.toml")
    from fusionassurance.control.settings import load_preset

    cfg = load_preset(path)
    assert cfg.weights.w_pos == pytest.approx(6.667) and cfg.potential_field.enabled
    assert cfg.weights.w_yaw == load_preset("mpc_pf").weights.w_yaw
    with pytest.raises(ConfigError):
        overridden_preset("rules-oracle-mpc-pf", {"weights": {"w_pos": -1.0}}, tmp_path / "q.toml")
    assert "[weights]" in dump_toml({"a": 1, "weights": {"w": 2.0}})
