"""Every controller closed-loop on the plant of eq. (1), scripted scenes."""

import math

import numpy as np
import pytest

from fusionassurance.agents.oracle import AnomalyLatch
from fusionassurance.control.factory import make_controller
from fusionassurance.control.scripted import ScriptedActor, ScriptedScene, curve_route, run_closed_loop, straight_route

PRESETS = ["pid", "interfuser", "mpc", "mpc_pf"]


@pytest.fixture(scope="module")
def controllers():
    return {name: make_controller(name) for name in PRESETS}


@pytest.mark.parametrize("name", PRESETS)
def test_tracks_straight_road(controllers, name):
    r = run_closed_loop(controllers[name], ScriptedScene(straight_route(), name="straight"), 6.0)
    assert r.max_cross_track_m < 0.05
    assert 4.5 < r.final_speed_mps < 6.6  # InterFuser caps at 5 m/s, the others cruise at 6
    assert r.distance_m > 15.0


@pytest.mark.parametrize("name", PRESETS)
def test_tracks_curve(controllers, name):
    r = run_closed_loop(controllers[name], ScriptedScene(curve_route(20.0), start_speed_mps=5.0), 11.0)
    assert r.max_cross_track_m < (0.5 if name in ("pid", "interfuser") else 0.15)
    heading = r.states[-1, 2]
    assert heading == pytest.approx(math.pi / 2, abs=0.15)  # came out of the 90 degree left turn


def test_mpc_tracks_curve_tighter_than_pid(controllers):
    scene = ScriptedScene(curve_route(15.0), start_speed_mps=5.0)
    mpc = run_closed_loop(controllers["mpc"], scene, 8.0)
    pid = run_closed_loop(controllers["pid"], scene, 8.0)
    assert mpc.max_cross_track_m < pid.max_cross_track_m


@pytest.mark.parametrize("name", PRESETS)
def test_brakes_for_red_light(controllers, name):
    # the planner keeps driving; P(red) = 1 alone must stop the ego
    scene = ScriptedScene(straight_route(), start_speed_mps=6.0, p_red_light=lambda t: 1.0 if t >= 1.0 else 0.0)
    r = run_closed_loop(controllers[name], scene, 7.0)
    assert r.final_speed_mps < 0.1
    x_at_red = r.states[10, 0]
    assert r.states[-1, 0] - x_at_red < 14.0  # stopped within a braking distance
    red = r.t_s >= 1.0
    assert np.all(r.commands[red][1:, 0] <= 0.0)  # throttle disabled while red


def test_case3_mpc_pf_steers_around_static_obstacle_plain_mpc_hits(controllers):
    # a parked car reaching 0.8 m into the lane; the planner's waypoints go straight through it
    scene = ScriptedScene(straight_route(), start_speed_mps=6.0, actors=[ScriptedActor(30.0, 1.2, 0.0)])
    plain = run_closed_loop(controllers["mpc"], scene, 8.0)
    pf = run_closed_loop(controllers["mpc_pf"], scene, 8.0)
    assert plain.collided
    assert not pf.collided and pf.min_gap_m > 0.3
    assert pf.states[-1, 0] > 36.0  # past the car: it went around, it did not stop
    assert pf.states[:, 1].min() < -0.7  # swerved right, away from the car on the left


def test_case1_anomalous_trajectory_mpc_pf_avoids_interfuser_hits(controllers):
    # paper's case 1: first waypoint 4 m ahead, trajectory skewed towards a
    # vehicle ahead-left that is not on the ego's trajectory
    def scene():
        latch = AnomalyLatch()
        return ScriptedScene(straight_route(), start_speed_mps=4.0, actors=[ScriptedActor(9.0, 2.0, 0.0)],
                             waypoint_hook=lambda wp, obs: latch(wp, obs, first_m=4.0, skew_rad=0.8))
    itf = run_closed_loop(controllers["interfuser"], scene(), 4.0)
    pf = run_closed_loop(controllers["mpc_pf"], scene(), 4.0)
    assert itf.collided
    assert not pf.collided and pf.min_gap_m > 0.3


def test_mpc_pf_follows_slower_leader_without_contact(controllers):
    scene = ScriptedScene(straight_route(200), start_speed_mps=6.0, actors=[ScriptedActor(20.0, 0.0, 0.0, speed=3.0)])
    r = run_closed_loop(controllers["mpc_pf"], scene, 10.0)
    assert not r.collided and r.min_gap_m > 0.5
    assert r.final_speed_mps == pytest.approx(3.0, abs=0.6)


def test_mpc_solves_in_real_time(controllers):
    scene = ScriptedScene(straight_route(), start_speed_mps=6.0, actors=[ScriptedActor(30.0, 1.2, 0.0)])
    r = run_closed_loop(controllers["mpc_pf"], scene, 6.0)
    assert np.median(r.solve_ms) < 50.0  # loose: a shared CI core; the benchmark reports real numbers
