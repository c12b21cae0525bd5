"""Training labels on constructed scenes: the BEV object map (via
planner_output's encoding), light / stop sign / junction flags, the target
point and the expert's future waypoints."""

from __future__ import annotations

import math

import numpy as np
import pytest
from sensor_scenes import LightAhead, StopAhead, actor_at, ego_at, make_obs, to_map

from fusionassurance.core.planner_output import BevChannel, Pose2D, decode_obstacles
from fusionassurance.sensors import future_waypoints
from fusionassurance.sensors.labels import LIGHT_GREEN, LIGHT_NONE, LIGHT_RED, LIGHT_YELLOW, frame_labels


def test_bev_object_map_holds_each_actor_in_its_cell():
    ego = ego_at(50.0, 20.0, 2.0)
    car = actor_at(ego, 5.3, -2.6, 0.4, speed=3.0)
    ped = actor_at(ego, 12.7, 6.2, cls="pedestrian", size=(0.5, 0.6, 1.75), speed=1.2)
    out = frame_labels(make_obs(ego, [car, ped, actor_at(ego, 25.0, 0.0)]))  # the last is outside the map
    bev = out["bev_objects"]
    assert bev.shape == (20, 20, 7)
    i, j = int(math.floor(5.3 + 2.0)), int(math.floor(-2.6 + 10.0))
    assert bev[i, j, BevChannel.PROB] == 1.0
    assert bev[i, j, BevChannel.OFFSET_X] == pytest.approx(5.3 - (i - 2.0 + 0.5), abs=1e-5)
    assert bev[i, j, BevChannel.OFFSET_Y] == pytest.approx(-2.6 - (j - 10.0 + 0.5), abs=1e-5)
    assert bev[i, j, BevChannel.YAW] == pytest.approx(0.4, abs=1e-5)
    assert bev[i, j, BevChannel.SPEED] == pytest.approx(3.0)
    obs = decode_obstacles(bev)
    assert len(obs) == 2
    assert (obs[0].x, obs[0].y) == pytest.approx((5.3, -2.6), abs=1e-5) and obs[0].cls == "vehicle"
    assert (obs[1].x, obs[1].y) == pytest.approx((12.7, 6.2), abs=1e-5) and obs[1].cls == "pedestrian"


@pytest.mark.parametrize("state, dist, red, cls", [
    ("r", 10.0, 1.0, LIGHT_RED), ("y", 14.0, 1.0, LIGHT_YELLOW), ("G", 5.0, 0.0, LIGHT_GREEN),
    ("r", 30.0, 0.0, LIGHT_RED), ("u", 3.0, 1.0, LIGHT_RED)])
def test_light_labels(state, dist, red, cls):
    out = frame_labels(make_obs(lights=[LightAhead("t", 0, state, dist, 0.0, 0.0)]))
    assert out["red_light"] == red and out["light_state"] == cls and out["light_distance_m"] == dist


def test_nearest_light_wins_and_no_light_is_none():
    lights = [LightAhead("a", 0, "G", 40.0, 0, 0), LightAhead("b", 1, "r", 8.0, 0, 0)]
    out = frame_labels(make_obs(lights=lights))
    assert out["light_state"] == LIGHT_RED and out["red_light"] == 1.0
    none = frame_labels(make_obs())
    assert none["light_state"] == LIGHT_NONE and none["red_light"] == 0.0 and math.isinf(none["light_distance_m"])


def test_stop_sign_and_junction_flags():
    near = frame_labels(make_obs(stops=[StopAhead("j", False, 6.0, 0, 0)], in_junction=True))
    far = frame_labels(make_obs(stops=[StopAhead("j", False, 25.0, 0, 0)]))
    assert near["stop_sign"] == 1.0 and far["stop_sign"] == 0.0
    assert near["junction"] == 1.0 and far["junction"] == 0.0


def test_target_point_is_in_the_ego_frame():
    ego = ego_at(10.0, 10.0, math.pi / 2)  # facing +y
    route = np.array([[10.0, 10.0 + k] for k in range(40)])
    tp = frame_labels(make_obs(ego, route_ahead=route))["target_point_m"]
    assert tp == pytest.approx([20.0, 0.0], abs=1e-5)


def test_future_waypoints_at_the_planner_spacing():
    now = Pose2D(5.0, -3.0, math.pi / 2)
    # recorded at 10 Hz, driving straight along the heading at 4 m/s
    future = np.array([[5.0, -3.0 + 0.4 * (k + 1)] for k in range(60)])
    wp = future_waypoints(now, future, dt_s=0.1)
    assert wp.shape == (10, 2)
    np.testing.assert_allclose(wp[:, 0], 2.0 * (np.arange(10) + 1), atol=1e-9)  # 0.5 s apart at 4 m/s
    np.testing.assert_allclose(wp[:, 1], 0.0, atol=1e-9)
    # objects with .x / .y work too, and a short recording repeats its last position
    class P:
        def __init__(self, x, y):
            self.x, self.y = x, y
    short = future_waypoints(now, [P(*p) for p in future[:22]], dt_s=0.1)
    np.testing.assert_allclose(short[:4, 0], wp[:4, 0])
    np.testing.assert_allclose(short[5:, 0], 0.4 * 22, atol=1e-9)


def test_future_waypoints_interpolate_in_time_and_turn_with_the_ego():
    now = Pose2D(0.0, 0.0, 0.0)
    # a left curve recorded every 0.25 s
    t = 0.25 * (np.arange(30) + 1)
    future = np.stack([10 * np.sin(0.2 * t), 10 * (1 - np.cos(0.2 * t))], 1)
    wp = future_waypoints(now, future, dt_s=0.25)
    exp_t = 0.5 * (np.arange(10) + 1)
    np.testing.assert_allclose(wp[:, 0], 10 * np.sin(0.2 * exp_t), atol=1e-9)
    assert (wp[:, 1] > 0).all()
