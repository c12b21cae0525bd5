"""nuPlan-style secondary metrics and per-ability success (pure)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fusionassurance.evaluation.abilities import score_events, success_table
from fusionassurance.evaluation.metrics import MetricBounds, SafetyMetrics, box_gap, comfort, time_to_collision
from fusionassurance.world import geometry
from fusionassurance.world.observation import Actor, EgoState

L_EGO, W_EGO = 4.9, 2.0


def ego(cx, cy=0.0, yaw=0.0, v=10.0):
    return EgoState(cx, cy, yaw, v, 0.0, 0.0, 0.0, 0.0, L_EGO, W_EGO, 1.5, cx, cy)


def car(aid, x, y=0.0, yaw=0.0, v=0.0):
    return Actor(aid, "vehicle", x, y, yaw, 4.6, 1.8, 1.5, v)


def test_box_gap():
    a = geometry.box_corners(0, 0, 0, 4.0, 2.0)
    assert box_gap(a, geometry.box_corners(10, 0, 0, 4.0, 2.0)) == pytest.approx(6.0)
    assert box_gap(a, geometry.box_corners(0, 5, 0, 4.0, 2.0)) == pytest.approx(3.0)
    assert box_gap(a, geometry.box_corners(1, 0.5, 0.3, 4.0, 2.0)) == 0.0  # overlapping
    # corner to corner on the diagonal: (5 - 2 - 2, 4 - 1 - 1) = (1, 2)
    assert box_gap(a, geometry.box_corners(5, 4, 0, 4.0, 2.0)) == pytest.approx(math.hypot(1, 2))


def test_time_to_collision_known_answers():
    # 20 m bumper gap to a standing car at 10 m/s: 2 s
    gap = 20.0
    assert time_to_collision(ego(0.0), [car("a", L_EGO / 2 + gap + 2.3)]) == pytest.approx(2.0, abs=1e-9)
    # head-on, both at 10 m/s: 1 s
    assert time_to_collision(ego(0.0), [car("b", L_EGO / 2 + gap + 2.3, yaw=math.pi, v=10.0)]) == pytest.approx(1.0)
    # a leader at our speed never closes; one beside us in the next lane is no threat; one behind is not ours
    assert time_to_collision(ego(0.0), [car("c", 10.0, v=10.0)]) == math.inf
    assert time_to_collision(ego(0.0), [car("d", 10.0, y=3.5)]) == math.inf
    assert time_to_collision(ego(0.0), [car("e", -10.0, v=20.0)]) == math.inf
    # beyond the horizon
    assert time_to_collision(ego(0.0), [car("f", 60.0)], horizon_s=3.0) == math.inf
    # a crossing car that reaches our path as we do: (x, y) = (20, -20) northbound at 10 m/s
    t = time_to_collision(ego(0.0), [car("g", 20.0, -20.0, yaw=math.pi / 2, v=10.0)])
    assert 1.5 < t < 2.0


def test_safety_accumulator():
    m = SafetyMetrics(MetricBounds())
    m.update(0.0, ego(0.0), [car("far", 25.0), car("near", 10.0, y=3.5)])
    m.update(0.1, ego(1.0, v=0.0), [car("close", 1.0 + L_EGO / 2 + 2.3 + 0.5)])  # standing: no TTC
    d = m.as_dict()
    assert d["min_distance_m"] == pytest.approx(0.5)
    assert d["min_distance_actor"] == "close"
    assert d["min_ttc_s"] == pytest.approx((25.0 - 2.3 - L_EGO / 2) / 10.0)
    assert d["ttc_within_bound"] is True


def test_comfort_bounds():
    t = np.arange(0.0, 20.0, 0.1)
    smooth = comfort(t, 5.0 + 0.5 * t, np.zeros_like(t), np.zeros_like(t))
    assert smooth["comfortable"] and smooth["max_lon_accel_mps2"] == pytest.approx(0.5, abs=1e-6)
    assert smooth["max_abs_lon_jerk_mps3"] == pytest.approx(0.0, abs=1e-6)
    vx = np.where(t < 10.0, 10.0, np.maximum(10.0 - 6.0 * (t - 10.0), 0.0))  # a 6 m/s^2 stop
    hard = comfort(t, vx, np.zeros_like(t), np.zeros_like(t))
    assert not hard["comfortable"]
    assert hard["min_lon_accel_mps2"] == pytest.approx(-6.0, abs=0.05)
    assert 0.0 < hard["comfort_violation_share"] < 0.2
    turning = comfort(t, np.full_like(t, 10.0), np.zeros_like(t), np.full_like(t, 0.6))  # 6 m/s^2 lateral
    assert turning["max_abs_lat_accel_mps2"] == pytest.approx(6.0) and not turning["comfortable"]


EVENTS = [{"id": "cut_in_0", "type": "cut_in", "ability": "merging", "trigger_m": 100.0, "triggered_t": 20.0},
          {"id": "lead_brake_1", "type": "lead_brake", "ability": "emergency_brake", "trigger_m": 300.0,
           "triggered_t": 50.0},
          {"id": "pedestrian_dash_2", "type": "pedestrian_dash", "ability": "emergency_brake", "trigger_m": 600.0,
           "triggered_t": None}]


def test_event_success():
    infs = [{"type": "collision_vehicle", "t": 58.0}, {"type": "red_light", "t": 80.0}]
    out = score_events(EVENTS, infs, "completed", 120.0)
    assert [e["success"] for e in out] == [True, False, False]
    assert out[1]["why"] == "infraction: collision_vehicle" and out[2]["why"] == "never triggered"
    # the route ended (blocked) by a standstill that began in the first event's window
    ended = score_events(EVENTS[:1], [], "blocked", 214.0, standing_since_t=34.0)
    assert ended[0]["success"] is False and ended[0]["why"] == "route ended: blocked"
    # ... but a standstill long after it does not fail it
    assert score_events(EVENTS[:1], [], "blocked", 300.0, standing_since_t=120.0)[0]["success"]
    table = success_table([{"events": out}, {"events": score_events(EVENTS, [], "completed", 90.0)}])
    assert table["merging"] == {"events": 2, "triggered": 2, "passed": 2, "success_rate": 1.0}
    assert table["emergency_brake"] == {"events": 4, "triggered": 2, "passed": 1, "success_rate": 0.25}
    assert set(success_table([{"events": out}], "type")) == {"cut_in", "lead_brake", "pedestrian_dash"}
