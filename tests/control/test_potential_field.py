"""eq. (2)-(4) and (7): values, gradients, classes."""

import numpy as np
import pytest

from fusionassurance.control.settings import PotentialFieldConfig
from fusionassurance.control.potential_field import ObstacleParam, acc_potential, field_gradient, field_value, obstacle_gain, obstacle_row
from fusionassurance.core.planner_output import Obstacle

CFG = PotentialFieldConfig()
CAR = Obstacle(0.0, 0.0, 0.0, 4.6, 1.9, 0.0, cls="vehicle")


def test_larger_ahead_than_beside():
    row = obstacle_row(CAR, 1.0, CFG)
    ahead, beside = field_value(np.array([[4.0, 0.0], [0.0, 4.0]]), row, 0.0, CFG.epsilon)
    assert ahead > 1.5 * beside


def test_aligned_with_heading():
    turned = obstacle_row(Obstacle(0.0, 0.0, np.pi / 2, 4.6, 1.9), 1.0, CFG)
    along, across = field_value(np.array([[0.0, 4.0], [4.0, 0.0]]), turned, 0.0, CFG.epsilon)
    assert along > 1.5 * across


def test_pedestrians_and_cyclists_weigh_more():
    p = np.array([[0.0, 2.5]])
    ped = field_value(p, obstacle_row(Obstacle(0, 0, 0, 4.6, 1.9, cls="pedestrian"), 1.0, CFG), 0.0, CFG.epsilon)
    bike = field_value(p, obstacle_row(Obstacle(0, 0, 0, 4.6, 1.9, cls="bicycle"), 1.0, CFG), 0.0, CFG.epsilon)
    car = field_value(p, obstacle_row(CAR, 1.0, CFG), 0.0, CFG.epsilon)
    assert ped > bike > car
    assert obstacle_gain("pedestrian", 1.0, CFG) == pytest.approx(CFG.gain_k / 1.5 * CFG.class_gain_pedestrian)


def test_eq7_gain_rises_off_road():
    assert obstacle_gain("vehicle", 0.0, CFG) == pytest.approx(CFG.gain_k / 0.5)  # eq. (7)
    assert obstacle_gain("vehicle", 1.0, CFG) == pytest.approx(CFG.gain_k / 1.5)


def test_gradient_points_away_and_matches_finite_differences():
    row = obstacle_row(CAR, 1.0, CFG)
    pts = np.array([[3.0, 1.0], [-2.0, -1.5], [0.5, 2.2]])
    g = field_gradient(pts, row, 0.0, CFG.epsilon)
    h = 1e-6
    for d in (0, 1):
        e = np.zeros(2)
        e[d] = h
        fd = (field_value(pts + e, row, 0.0, CFG.epsilon) - field_value(pts - e, row, 0.0, CFG.epsilon)) / (2 * h)
        np.testing.assert_allclose(g[:, d], fd, rtol=1e-5)
    assert np.all(np.sum(g * pts, axis=1) < 0)  # descending the field moves away from the obstacle


def test_moving_obstacle_is_extrapolated():
    row = obstacle_row(Obstacle(0.0, 0.0, 0.0, 4.6, 1.9, speed=5.0), 1.0, CFG)
    at_1s = field_value(np.array([[5.0, 0.0]]), row, 1.0, CFG.epsilon)
    still = obstacle_row(Obstacle(5.0, 0.0, 0.0, 4.6, 1.9), 1.0, CFG)
    assert at_1s == pytest.approx(field_value(np.array([[5.0, 0.0]]), still, 0.0, CFG.epsilon))
    assert row[ObstacleParam.GAIN] > 0


def test_acc_term_penalises_throttle_at_speed_near_obstacles():
    near, far = acc_potential(2.0, 8.0, 2.0, 10.0), acc_potential(2.0, 8.0, 20.0, 10.0)
    assert near > 9 * far > 0
    assert acc_potential(-3.0, 8.0, 2.0, 10.0) == pytest.approx(0.0, abs=0.05)  # braking is not rewarded
    assert acc_potential(2.0, 0.0, 2.0, 10.0) == 0.0
