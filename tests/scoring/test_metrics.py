"""nuPlan-style secondary metrics and per-ability success (pure)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fusionassurance.scoring.abilities import score_events, success_table
from fusionassurance.scoring.lanes import DrivableIndex, LaneIndex, drivable_index_of, indices_for
from fusionassurance.scoring.metrics import MetricBounds, SafetyMetrics, box_gap, collision_type, comfort, savgol, time_to_collision, time_to_collision_with
from fusionassurance.world import geometry
from fusionassurance.world.network import LaneInfo
from fusionassurance.world.observation import Actor, EgoState

L_EGO, W_EGO = 4.9, 2.0


def ego(cx, cy=0.0, yaw=0.0, v=10.0):
    return EgoState(cx, cy, yaw, v, 0.0, 0.0, 0.0, 0.0, L_EGO, W_EGO, 1.5, cx, cy)


def car(aid, x, y=0.0, yaw=0.0, v=0.0):
    return Actor(aid, "vehicle", x, y, yaw, 4.6, 1.8, 1.5, v)


def lane(lid, pts, width=3.5, internal=False):
    return LaneInfo(lid, lid.rsplit("_", 1)[0], 0, np.asarray(pts, dtype=np.float64), width, 13.9, internal,
                    True, False)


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
    # a crossing car that reaches our path as we do: (x, y) = (20, -20) northbound at 10 m/s. It is 45 deg
    # off our heading, outside nuPlan's 30 deg "ahead" cone: it counts only where lateral actors do (the ego
    # in a junction or between lanes); the old TTC took every actor in front of the ego's centre
    crossing = car("g", 20.0, -20.0, yaw=math.pi / 2, v=10.0)
    assert time_to_collision(ego(0.0), [crossing]) == math.inf
    t = time_to_collision(ego(0.0), [crossing], lateral=True)
    assert 1.5 < t < 2.0
    # ... and once it is inside the cone it counts anyway: (20, -10), 26.6 deg
    assert 0.5 < time_to_collision(ego(0.0), [car("h", 20.0, -10.0, yaw=math.pi / 2, v=5.0)]) < 3.0


def test_ttc_only_in_the_projected_path():
    # a standing car in our lane 15 m ahead (bumper gap 11.25 m at 10 m/s): in the path
    ttc, who = time_to_collision_with(ego(0.0), [car("lead", 15.0)])
    assert who == "lead" and ttc == pytest.approx((15.0 - 2.3 - L_EGO / 2) / 10.0)
    # one beside the path, within the 30 deg cone (11 deg) but 4 m to the side: the stretched ego box
    # (y in [-1, 1]) never meets it, so no TTC, however close
    assert time_to_collision_with(ego(0.0), [car("beside", 15.0, 4.0)]) == (math.inf, "")
    # oncoming traffic in the next lane passes us
    assert time_to_collision(ego(0.0), [car("oncoming", 30.0, 3.5, yaw=math.pi, v=10.0)]) == math.inf
    # the same oncoming car in our lane: head-on in (30 - 2.3 - 2.45) / 20 s
    assert time_to_collision(ego(0.0), [car("head_on", 30.0, 0.0, yaw=math.pi, v=10.0)]) == pytest.approx(
        (30.0 - 2.3 - L_EGO / 2) / 20.0)
    # the nearest of several in the path wins, the others do not matter
    several = [car("far", 25.0), car("beside", 12.0, 4.0), car("lead", 15.0)]
    assert time_to_collision_with(ego(0.0), several)[1] == "lead"


def test_no_ttc_while_the_ego_stands():
    threat = car("head_on", 12.0, 0.0, yaw=math.pi, v=10.0)
    assert time_to_collision(ego(0.0, v=0.0), [threat]) == math.inf
    assert time_to_collision(ego(0.0, v=0.004), [threat]) == math.inf  # nuPlan's 5e-3 m/s noise floor
    assert time_to_collision(ego(0.0, v=1.0), [threat]) < 1.0
    m = SafetyMetrics()
    m.update(0.0, ego(0.0, v=0.0), [threat])
    assert m.as_dict()["min_ttc_s"] is None and m.as_dict()["ttc_within_bound"] is True


def test_collisions_fault_and_closest_approach():
    b = MetricBounds()
    # classification (nuPlan's no_ego_at_fault_collisions)
    assert collision_type(ego(0.0, v=0.0), car("a", -4.0, v=5.0), b) == "stopped_ego"
    assert collision_type(ego(0.0, v=5.0), car("a", 4.0), b) == "stopped_track"
    assert collision_type(ego(0.0, v=5.0), car("a", -4.0, v=8.0), b) == "active_rear"
    assert collision_type(ego(0.0, v=5.0), car("a", 4.0, v=2.0), b) == "active_front"
    assert collision_type(ego(0.0, v=5.0), car("a", -1.0, 1.6, v=5.0), b) == "active_lateral"
    # running into a standing car: the ego's fault, TTC 0 at that sample; the car leaves the closest approach
    m = SafetyMetrics()
    m.update(0.0, ego(0.0, v=5.0), [car("hit", 6.0), car("passed", 0.0, 3.0)])
    m.update(0.1, ego(0.5, v=5.0), [car("hit", 4.0), car("passed", 0.0, 3.0)])
    d = m.as_dict()
    assert d["nuplan_collisions"] == 1 and d["nuplan_at_fault_collisions"] == 1
    assert d["min_ttc_s"] == 0.0 and d["min_ttc_actor"] == "hit" and d["ttc_within_bound"] is False
    assert d["min_distance_actor"] == "passed" and d["min_distance_m"] == pytest.approx(3.0 - 1.0 - 0.9)
    # rear-ended while standing: not the ego's fault, no TTC 0, and that car is out of the distances
    m = SafetyMetrics()
    m.update(0.0, ego(0.0, v=0.0), [car("behind", -6.0, v=3.0)])
    m.update(0.1, ego(0.0, v=0.0), [car("behind", -4.5, v=3.0)])
    d = m.as_dict()
    assert d["nuplan_collisions"] == 1 and d["nuplan_at_fault_collisions"] == 0
    assert d["min_ttc_s"] is None and d["min_distance_m"] is None


def test_safety_accumulator():
    m = SafetyMetrics(MetricBounds())
    m.update(0.0, ego(0.0), [car("far", 25.0), car("near", 10.0, y=3.5)])
    m.update(0.1, ego(1.0, v=0.0), [car("close", 1.0 + L_EGO / 2 + 2.3 + 0.5)])  # standing: no TTC
    d = m.as_dict()
    assert d["min_distance_m"] == pytest.approx(0.5)
    assert d["min_distance_actor"] == "close" and d["min_distance_t"] == 0.1
    assert d["min_ttc_s"] == pytest.approx((25.0 - 2.3 - L_EGO / 2) / 10.0) and d["min_ttc_actor"] == "far"
    assert d["ttc_within_bound"] is True
    assert d["nuplan_collisions"] == 0 and d["drivable_area_compliant"] is True


def test_savgol_matches_scipy():
    signal = pytest.importorskip("scipy.signal")
    x = np.random.default_rng(0).normal(size=40)
    for w, p, d in ((5, 2, 1), (9, 2, 0), (15, 2, 1), (5, 3, 2)):
        np.testing.assert_allclose(savgol(x, w, p, d, 0.1), signal.savgol_filter(x, w, p, deriv=d, delta=0.1),
                                   atol=1e-9)
    np.testing.assert_allclose(savgol(x[:7], 15, 2, 1, 0.1), signal.savgol_filter(x[:7], 7, 2, deriv=1, delta=0.1),
                               atol=1e-9)


def _lagged(t, a_cmd, v0, tau=0.3):
    """speed of a car whose acceleration follows the command with a first-order lag (the plant's brakes)"""
    v, a, out = v0, 0.0, []
    for k in range(len(t)):
        out.append(v)
        a += (a_cmd[k] - a) * 0.1 / tau
        v = max(0.0, v + a * 0.1)
        if v == 0.0:
            a = min(a, 0.0) if a_cmd[k] <= 0.0 else a
    return np.array(out)


def test_comfort_bounds():
    t = np.arange(0.0, 20.0, 0.1)
    z = np.zeros_like(t)
    smooth = comfort(t, 5.0 + 0.5 * t, z, z)
    assert smooth["comfortable"] and smooth["max_lon_accel_mps2"] == pytest.approx(0.5, abs=1e-6)
    assert smooth["max_abs_lon_jerk_mps3"] == pytest.approx(0.0, abs=1e-6) and smooth["comfort_failed"] == []
    vx = np.where(t < 10.0, 10.0, np.maximum(10.0 - 6.0 * (t - 10.0), 0.0))  # a 6 m/s^2 stop
    hard = comfort(t, vx, z, z)
    assert not hard["comfortable"] and "lon_accel" in hard["comfort_failed"]
    # the 0.9 s quadratic smoothing of the acceleration (nuPlan's) overshoots the 6 m/s^2 corner a little
    assert hard["min_lon_accel_mps2"] == pytest.approx(-6.0, abs=0.3)
    assert 0.0 < hard["comfort_violation_share"] < 0.2
    turning = comfort(t, np.full_like(t, 10.0), z, np.full_like(t, 0.6))  # 6 m/s^2 lateral
    assert turning["max_abs_lat_accel_mps2"] == pytest.approx(6.0) and not turning["comfortable"]
    assert "lat_accel" in turning["comfort_failed"]


def test_comfort_of_ordinary_driving():
    """What a careful driver does is comfortable; the old 5-sample derivative of a 5-sample derivative
    read the brakes' lag at 10 Hz as 6-12 m/s^3 of jerk, so that no route was."""
    t = np.arange(0.0, 60.0, 0.1)
    z = np.zeros_like(t)
    # a constant-speed curve: 10 m/s on a 50 m radius (2 m/s^2 lateral, 0.2 rad/s), heading wrapping past pi,
    # with a 3 s transition into the curve
    omega = 0.2 * np.clip(t / 3.0, 0.0, 1.0)
    yaw = geometry.wrap_angle(np.concatenate([[0.0], np.cumsum(0.5 * (omega[1:] + omega[:-1]) * 0.1)]) + 2.5)
    curve = comfort(t, np.full_like(t, 10.0), z, omega, yaw=yaw)
    assert curve["comfortable"], curve
    assert curve["max_abs_lat_accel_mps2"] == pytest.approx(2.0, abs=0.01)
    assert curve["max_abs_yaw_rate_rps"] == pytest.approx(0.2, abs=0.01)
    assert comfort(t, np.full_like(t, 10.0), z, omega)["comfortable"]  # heading integrated from omega
    # a stop at a light and the start after it: -2.5 m/s^2, 8 s standing on the brake, +1.5 m/s^2
    a_cmd = np.select([(t >= 5) & (t < 9), (t >= 9) & (t < 17), (t >= 17) & (t < 23)], [-2.5, -2.5, 1.5], 0.0)
    vx = _lagged(t, a_cmd, 10.0)
    stop = comfort(t, vx, z, z)
    assert stop["comfortable"], stop
    assert -2.7 < stop["min_lon_accel_mps2"] < -2.2 and stop["max_abs_lon_jerk_mps3"] < 4.13
    # an emergency stop from 10 m/s at 6 m/s^2 with the same brakes is not
    vx = _lagged(t, np.where((t >= 5) & (t < 12), -6.0, 0.0), 10.0)
    harsh = comfort(t, vx, z, z)
    assert not harsh["comfortable"] and set(harsh["comfort_failed"]) >= {"lon_accel", "lon_jerk"}


# ---------------------------------------------------------- drivable area
def _cross():
    """A four-way junction: the polygon [-7, 7]^2; an eastbound lane up to it, a northbound lane after it,
    the left-turn junction lane between (a quarter circle), and a westbound lane beside the eastbound one."""
    r = np.linspace(0.0, math.pi / 2, 12)
    turn = np.stack([-7.0 + 5.25 * np.sin(r), -1.75 + 5.25 * (1 - np.cos(r))], axis=1)
    turn[-1] = (-1.75, 3.5)
    lanes = [lane("w_c_0", [(-60.0, -1.75), (-7.0, -1.75)]),
             lane("c_w_0", [(-7.0, 1.75), (-60.0, 1.75)]),
             lane(":c_0_0", turn, internal=True),
             lane("c_n_0", [(-1.75, 3.5), (-1.75, 7.0), (-1.75, 60.0)])]
    square = [(-7.0, -7.0), (7.0, -7.0), (7.0, 7.0), (-7.0, 7.0)]
    return lanes, DrivableIndex(lanes, [("c", square)])


def test_junction_area_is_drivable():
    lanes, area = _cross()
    box = geometry.box_corners(4.0, -4.0, 0.3, L_EGO, W_EGO)  # in the junction, on no lane
    assert max(LaneIndex(lanes).edge_gap(float(x), float(y)) for x, y in box) > 1.0  # off the lanes ...
    assert max(area.gap(float(x), float(y)) for x, y in box) == 0.0  # ... on the drivable area
    assert area.junction_at(4.0, -4.0) == "c" and area.in_junction(4.0, -4.0)
    assert area.gap(9.0, -4.0) == pytest.approx(2.0)  # 2 m beyond the polygon's edge
    m = SafetyMetrics(drivable=area)
    m.update(0.0, ego(4.0, -4.0, yaw=0.3), [])
    assert m.as_dict()["drivable_area_compliant"] is True
    m.update(0.1, ego(-20.0, -5.0), [])  # beside the eastbound lane, on the verge
    d = m.as_dict()
    assert d["drivable_area_compliant"] is False and d["drivable_max_violation_m"] == pytest.approx(5.0 + 1.0 - 3.5)


def test_lanes_common_or_connected():
    _, area = _cross()
    box = lambda x, y, yaw=0.0: geometry.box_corners(x, y, yaw, L_EGO, W_EGO)  # noqa: E731
    assert area.in_common_or_connected_lanes(box(-20.0, -1.75))  # in its lane
    assert not area.in_common_or_connected_lanes(box(-20.0, 0.0))  # straddling the centre line
    assert area.in_common_or_connected_lanes(box(-7.5, -1.75))  # from the lane into the junction lane after it
    worst, one, junction = area.box_query(box(-20.0, 0.0), (-20.0, 0.0))
    assert worst == 0.0 and not one and not junction
    # straddling lanes, a lateral contact is the ego's fault; in its lane it is not
    m = SafetyMetrics(drivable=area)
    m.update(0.0, ego(-20.0, 0.0, v=5.0), [car("side", -21.5, 1.8, yaw=math.pi, v=5.0)])
    m.update(0.1, ego(-40.0, -1.75, v=5.0), [car("other", -41.5, 0.1, v=5.0)])
    assert [(c["actor"], c["type"], c["at_fault"]) for c in m.collisions] == [
        ("side", "active_lateral", True), ("other", "active_lateral", False)]


def test_drivable_index_found_from_the_car_lanes():
    lanes, _ = _cross()

    class Node:
        def __init__(self, nid, shape):
            self.nid, self.shape = nid, shape

        def getID(self):
            return self.nid

        def getShape(self):
            return self.shape

        def getIncoming(self):
            return []

        def getOutgoing(self):
            return []

    class Net:
        def getNodes(self):
            return [Node("c", [(-7.0, -7.0), (7.0, -7.0), (7.0, 7.0), (-7.0, 7.0)])]

    class Network:
        def __init__(self):
            self.net = Net()
            self.lanes = {l.id: l for l in lanes}

    network = Network()
    cars, _ = indices_for(network)
    area = drivable_index_of(cars)
    assert area is not None and area.junction_ids == ["c"] and drivable_index_of(cars) is area
    assert drivable_index_of(LaneIndex(lanes)) is None
    # the monitor's call, update(t, ego, actors, car_lanes), finds it
    m = SafetyMetrics()
    m.update(0.0, ego(4.0, -4.0, yaw=0.3), [], cars)
    assert m.as_dict()["drivable_area_compliant"] is True
    m = SafetyMetrics()
    m.update(0.0, ego(4.0, -4.0, yaw=0.3), [], LaneIndex(lanes))  # a bare lane index: lanes only
    assert m.as_dict()["drivable_area_compliant"] is False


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
