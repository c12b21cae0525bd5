"""The scorer in the closed loop on town01 (density 0, so only what the test
places is there): a blind constant-speed agent runs a red light, drives into
a parked van, takes the oncoming lane; records are deterministic and the
FCD output is SUMO's own."""

from __future__ import annotations

import gzip

import pytest

import batch_test_agents  # noqa: F401  (registers test_cruiser)
from fusionassurance.running.episode import WALL_FIELDS, run_episode, setup_route
from fusionassurance.world.route import parse_route

# sw_s -> s_c from 120 m along sw_s: 255 m, signal 's' (link 5) at s = 62 m:
# green 0-42 s, amber 42-45 s, red 45-82 s
SHORT = {"town": "town01", "via_edges": ["sw_s", "s_c"], "depart_pos_m": 120.0, "density": 0.0, "seed": 3}


def _setup(town01_net, route_id, **extra):
    return setup_route(parse_route({"id": route_id, **SHORT, **extra}, f"<{route_id}>"), town01_net)


def test_running_the_red_light_scores_0_70(town01_net):
    # stands 50 s, then 8 m/s: its bumper reaches the line at ~58 s, in the red phase
    rec = run_episode(_setup(town01_net, "red"), "test_cruiser", seed=3, density=0.0,
                      agent_kwargs={"speed_mps": 8.0, "go_t_s": 50.0})
    assert rec["status"] == "completed", rec["reason"]
    assert [i["type"] for i in rec["infractions"]] == ["red_light"]
    inf = rec["infractions"][0]
    assert inf["actor_id"] == "s" and inf["detail"]["state"] in ("r", "u") and 45.0 < inf["t"] < 82.0
    assert rec["infraction_score"] == pytest.approx(0.70)
    assert rec["driving_score"] == pytest.approx(70.0)
    assert rec["infraction_counts"]["red_light"] == 1


def test_crossing_on_green_scores_nothing(town01_net):
    rec = run_episode(_setup(town01_net, "green"), "test_cruiser", seed=3, density=0.0,
                      agent_kwargs={"speed_mps": 8.0})
    assert rec["status"] == "completed" and rec["infractions"] == [] and rec["driving_score"] == 100.0


def test_driving_into_a_parked_van_scores_0_65_and_fails_the_event(town01_net):
    """A parked vehicle is a static obstacle (world revision 3; CARLA's parked cars are map geometry:
    collision_static, 0.65); moving into it is the ego's fault (nuPlan: stopped track)."""
    setup = _setup(town01_net, "van", events=[{"type": "blocked_lane", "at_m": 80.0}])
    rec = run_episode(setup, "test_cruiser", seed=3, density=0.0, agent_kwargs={"speed_mps": 8.0})
    assert [i["type"] for i in rec["infractions"]] == ["collision_static"], rec["infractions"]
    assert rec["infraction_score"] == pytest.approx(0.65)
    inf = rec["infractions"][0]
    assert inf["actor_class"] == "static"
    assert inf["detail"]["category"] == "stopped_track_collision" and inf["detail"]["ego_at_fault"] is True
    (ev,) = rec["events"]
    assert ev["type"] == "blocked_lane" and ev["ability"] == "overtaking" and ev["triggered_t"] is not None
    assert ev["success"] is False and ev["why"] == "infraction: collision_static"
    assert ev["actors"] == [rec["infractions"][0]["actor_id"]]


def test_the_oncoming_lane_is_outside_the_route_lanes(town01_net):
    # 3.5 m left of the route (the oncoming lane of s_c) from s = 100 to 180 m
    rec = run_episode(_setup(town01_net, "wrongway"), "test_cruiser", seed=3, density=0.0,
                      agent_kwargs={"speed_mps": 8.0, "offset_m": 3.5, "offset_from_m": 100.0,
                                    "offset_to_m": 180.0})
    kinds = [i["detail"]["kind"] for i in rec["infractions"] if i["type"] == "outside_route_lanes"]
    assert kinds == ["wrong_way"], rec["infractions"]
    # ~70 of the ~250 m completed (the lane changes take some of the 80 m)
    assert 15.0 < rec["outside_lanes_pct"] < 35.0
    assert rec["infraction_score"] == pytest.approx(1.0 - rec["outside_lanes_pct"] / 100.0, abs=1e-5)


def test_same_seed_same_record_and_fcd(town01_net, tmp_path):
    setup = _setup(town01_net, "det", density=1.0)
    fcd = tmp_path / "fcd.xml.gz"
    a = run_episode(setup, "expert", seed=11, density=1.0, max_sim_s=25.0, fcd_path=fcd)
    b = run_episode(setup, "expert", seed=11, density=1.0, max_sim_s=25.0)
    strip = lambda r: {k: v for k, v in r.items() if k not in WALL_FIELDS}  # noqa: E731
    assert strip(a) == strip(b)
    assert a["status"] == "stopped" and a["sim_time_s"] == pytest.approx(25.0)
    assert len(a["agent_config_hash"]) == 16 and a["agent_config"]["class"].endswith("ExpertAgent")
    assert {"python", "eclipse-sumo", "libsumo", "numpy", "git_commit"} <= set(a["versions"])
    # SUMO's own trajectory of the ego, every step
    text = gzip.open(fcd, "rt").read()
    assert text.count('<vehicle id="ego"') == 500
    assert text.count("<timestep ") == 500 and '<timestep time="24.95">' in text
