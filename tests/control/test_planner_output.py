"""PlannerOutput: frames, BEV encode/decode, waypoint sampling."""

import math

import numpy as np
import pytest

from fusionassurance.core.planner_output import BEV_CELLS_X, BEV_CELLS_Y, BevChannel, Obstacle, PlannerOutput, Pose2D, class_from_size, decode_obstacles, ego_to_map, encode_obstacles, map_to_ego, waypoints_along_path


def test_frame_round_trip_and_convention():
    pose = Pose2D(100.0, -20.0, math.pi / 2)  # facing +y
    ego = map_to_ego(np.array([[100.0, -15.0], [95.0, -20.0]]), pose)
    np.testing.assert_allclose(ego, [[5.0, 0.0], [0.0, 5.0]], atol=1e-12)  # ahead, then left
    pts = np.random.default_rng(1).uniform(-30, 30, (10, 2))
    np.testing.assert_allclose(ego_to_map(map_to_ego(pts, pose), pose), pts, atol=1e-9)
    ob = Obstacle(3.0, 1.0, 0.3, 4.6, 1.9, 2.0).to_map(pose)
    back = ob.to_ego(pose)
    assert (back.x, back.y, back.yaw) == pytest.approx((3.0, 1.0, 0.3))


def test_bev_round_trip():
    obs = [Obstacle(10.3, -2.7, 0.4, 4.6, 1.9, 5.0), Obstacle(4.1, 6.2, -1.2, 0.6, 0.6, 1.3, cls="pedestrian"),
           Obstacle(-1.5, 0.2, 3.0, 1.8, 0.7, 4.0, cls="bicycle")]
    bev = encode_obstacles(obs + [Obstacle(30.0, 0.0, 0.0, 4.6, 1.9)])  # outside the map: dropped
    assert bev.shape == (BEV_CELLS_X, BEV_CELLS_Y, 7)
    assert int((bev[:, :, BevChannel.PROB] > 0).sum()) == 3
    dec = decode_obstacles(bev)
    assert len(dec) == 3
    for want in obs:
        got = min(dec, key=lambda o: math.hypot(o.x - want.x, o.y - want.y))
        assert (got.x, got.y, got.yaw, got.length, got.width, got.speed) == pytest.approx(
            (want.x, want.y, want.yaw, want.length, want.width, want.speed), abs=1e-5)
        assert got.cls == want.cls


def test_decode_threshold_and_peaks():
    bev = encode_obstacles([Obstacle(5.2, 0.3, 0.0, 4.6, 1.9, prob=0.9), Obstacle(8.5, 5.5, 0.0, 4.6, 1.9, prob=0.3)])
    assert len(decode_obstacles(bev, threshold=0.5)) == 1
    assert len(decode_obstacles(bev, threshold=0.2)) == 2
    i, j = 7, 10  # the cell of (5.2, 0.3): x in [5, 6), y in [0, 1)
    assert bev[i, j, BevChannel.PROB] == pytest.approx(0.9)
    bev2 = encode_obstacles([Obstacle(5.2, 0.3, 0.0, 4.6, 1.9, prob=0.9)])  # plus a blurred neighbour:
    bev2[i + 1, j, BevChannel.PROB] = 0.7
    assert len(decode_obstacles(bev2, 0.5)) == 2 and len(decode_obstacles(bev2, 0.5, peaks_only=True)) == 1


def test_classes_from_size():
    assert class_from_size(0.6, 0.6) == "pedestrian"
    assert class_from_size(1.8, 0.7) == "bicycle"
    assert class_from_size(4.6, 1.9) == "vehicle"


def test_waypoints_spacing_encodes_speed():
    path = np.stack([np.arange(1.0, 60.0), np.zeros(59)], axis=1)
    wp = waypoints_along_path(path, 6.0)
    plan = PlannerOutput(wp)
    np.testing.assert_allclose(plan.planned_speeds_mps(), 6.0, atol=1e-9)
    assert wp[0, 0] == pytest.approx(3.0) and wp[-1, 0] == pytest.approx(30.0)
    with pytest.raises(ValueError):
        PlannerOutput(wp, bev=np.zeros((10, 10, 7)))


def test_path_points_are_spaced_along_the_path_not_in_time():
    from fusionassurance.core.planner_output import PATH_COUNT, path_points

    # a path with a long stand (repeated points) and a left turn; points every 2 m along it
    straight = np.stack([np.linspace(0.0, 10.0, 11), np.zeros(11)], 1)
    stand = np.repeat(straight[-1:], 30, axis=0)
    a = np.linspace(0.0, np.pi / 2, 40)
    turn = np.stack([10.0 + 10.0 * np.sin(a), 10.0 * (1.0 - np.cos(a))], 1)
    pts, valid = path_points(np.vstack([straight[1:], stand, turn]))
    assert pts.shape == (PATH_COUNT, 2) and valid.all()  # 10 + 15.7 m long: 20 m are covered
    np.testing.assert_allclose(pts[:5], np.stack([2.0 * np.arange(1, 6), np.zeros(5)], 1), atol=1e-9)
    r = np.hypot(pts[5:, 0] - 10.0, pts[5:, 1] - 10.0)
    np.testing.assert_allclose(r, 10.0, atol=0.01)  # on the arc (chords of 0.4 m)
    seg = np.hypot(*np.diff(pts, axis=0).T)
    assert np.all(seg <= 2.0 + 1e-9) and np.all(seg > 1.95)
    short, ok = path_points(np.array([[5.0, 0.0]]))
    assert ok.tolist() == [True, True] + [False] * 8  # a 5 m path labels the points at 2 and 4 m only
    np.testing.assert_allclose(short[2:], [[5.0, 0.0]] * 8)
    assert not path_points(np.zeros((0, 2)))[1].any()
