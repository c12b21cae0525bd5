"""The Leaderboard 1.0 score on small constructed situations with known
answers (pure: no SUMO). Ego along +x at y = 0 unless said otherwise."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from fusionassurance.scoring.criteria import DeadlockWatch
from fusionassurance.scoring.monitor import BLOCKED, DEADLOCK, DEVIATED, MonitorConfig, RouteMonitor
from fusionassurance.scoring.leaderboard import PENALTY, driving_score, global_scores, infraction_score
from fusionassurance.world.geometry import box_corners, boxes_overlap
from fusionassurance.world.network import LaneInfo
from fusionassurance.world.observation import Actor, EgoState
from fusionassurance.world.route import RouteLight, RouteStop

DT = 0.05
L_EGO, W_EGO = 4.9, 2.0


def ego(cx, cy=0.0, yaw=0.0, v=5.0):
    return EgoState(cx, cy, yaw, v, 0.0, 0.0, 0.0, 0.0, L_EGO, W_EGO, 1.5, cx, cy)


def actor(aid, x, y=0.0, cls="vehicle", yaw=0.0, v=0.0, length=4.6, width=1.8):
    return Actor(aid, cls, x, y, yaw, length, width, 1.5, v)


def route(length=200.0, lights=(), stops=()):
    return SimpleNamespace(length_m=length, lights=list(lights), stops=list(stops))


def lane(lid, x0, y0, x1, y1, width=3.5, cars=True, sidewalk=False, internal=False):
    return LaneInfo(lid, lid.rsplit("_", 1)[0], 0, np.array([[x0, y0], [x1, y1]], float), width, 13.9, internal,
                    cars, sidewalk)


def two_way_road():
    """x from -50 to 400: eastbound lane at y = -1.75, westbound at +1.75,
    a 2 m sidewalk at y = -4.5 (1 m beyond the eastbound lane's edge)."""
    lanes = [lane("east_0", -50, -1.75, 400, -1.75), lane("west_0", 400, 1.75, -50, 1.75),
             lane("walk_0", -50, -4.5, 400, -4.5, width=2.0, cars=False, sidewalk=True)]
    return SimpleNamespace(lanes={l.id: l for l in lanes}, path="<two_way_road>")


def drive(m, xs, y=-1.75, v=5.0, t0=0.0, actors=lambda t, x: [], signals=lambda t: None, yaw=0.0):
    """Ego centre along xs (route s = x), one 0.05 s step per point."""
    t = t0
    out = None
    for x in xs:
        out = m.update(t, ego(x, y, yaw=yaw, v=v), float(x), y + 1.75, actors(t, x), signals(t))
        if out:
            break
        t = round(t + DT, 6)
    return out, t


# ------------------------------------------------------------- formulas
def test_penalties_are_the_leaderboard_values():
    assert PENALTY == {"collision_pedestrian": 0.50, "collision_vehicle": 0.60, "collision_static": 0.65,
                       "red_light": 0.70, "stop_sign": 0.80}
    infs = [{"type": "collision_vehicle"}, {"type": "red_light"}, {"type": "red_light"}]
    assert infraction_score(infs) == pytest.approx(0.6 * 0.7 * 0.7)
    assert infraction_score(infs, outside_lanes_pct=25.0) == pytest.approx(0.6 * 0.49 * 0.75)
    assert infraction_score([]) == 1.0
    assert driving_score(80.0, 0.5) == 40.0


def test_global_score_is_mean_of_route_scores_not_product_of_means():
    recs = [{"route_completion": 100.0, "infraction_score": 0.5, "driving_score": 50.0},
            {"route_completion": 50.0, "infraction_score": 1.0, "driving_score": 50.0}]
    g = global_scores(recs)
    assert g == {"n": 2, "route_completion": 75.0, "infraction_score": 0.75, "driving_score": 50.0}
    assert g["driving_score"] != pytest.approx(g["route_completion"] * g["infraction_score"])  # 56.25


# ------------------------------------------------------------ collisions
@pytest.mark.parametrize("cls, kind, factor", [("vehicle", "vehicle", 0.60), ("pedestrian", "pedestrian", 0.50),
                                               ("bicycle", "vehicle", 0.60), ("static", "static", 0.65)])
def test_driving_into_a_standing_actor(cls, kind, factor):
    """Bicycles are vehicle.* actors in CARLA (0.60, this test had 0.50 before); a static obstacle 0.65."""
    m = RouteMonitor(200.0)
    # a standing actor whose tail is at x = 52: the ego's nose (x + 2.45) reaches it at x = 49.55
    ln = 4.6 if cls != "pedestrian" else 0.5
    standing = lambda t, x: [actor("it", 52.0 + ln / 2.0, cls=cls, length=ln)]
    drive(m, np.arange(0.0, 50.0, 0.25), y=0.0, actors=standing)  # into it, then held there (the world's contact)
    drive(m, [50.0] * 100, y=0.0, v=0.0, t0=20.0, actors=standing)
    assert [i.type for i in m.infractions] == [f"collision_{kind}"]
    assert m.infraction_score == pytest.approx(factor)
    inf = m.as_dict()["infractions"][0]
    assert inf["actor_id"] == "it" and inf["actor_class"] == cls and inf["penalty"] == factor
    assert inf["detail"]["category"] == "stopped_track_collision" and inf["detail"]["ego_at_fault"] is True
    assert m.driving_score == pytest.approx(m.route_completion * factor)


def test_collision_and_red_light_multiply():
    light = RouteLight(100.0, "J", 2, (100.0, 0.0))
    m = RouteMonitor(200.0, route=route(lights=[light]))
    standing = lambda t, x: [actor("car", 40.0)] if x < 45 else []
    drive(m, np.arange(0.0, 120.0, 0.25), y=0.0, actors=standing, signals=lambda t: {("J", 2): "r"})
    assert sorted(i.type for i in m.infractions) == ["collision_vehicle", "red_light"]
    assert m.infraction_score == pytest.approx(0.6 * 0.7)


# ---------------------------------------------------------- red lights
@pytest.mark.parametrize("state, n", [("r", 1), ("u", 1), ("y", 0), ("G", 0), ("g", 0)])
def test_crossing_a_stop_line(state, n):
    light = RouteLight(80.0, "J", 0, (80.0, 0.0))
    m = RouteMonitor(200.0, route=route(lights=[light]))
    # the signal state is reported at agent steps only (every other step)
    drive(m, np.arange(0.0, 150.0, 0.4), y=0.0, signals=lambda t: {("J", 0): state} if round(t / DT) % 2 == 0 else None)
    assert len(m.infractions) == n
    assert m.infraction_score == pytest.approx(0.7 ** n)
    if n:
        inf = m.infractions[0]
        assert inf.type == "red_light" and inf.actor_id == "J" and inf.detail["state"] == state
        # RunningRedLightTest: the tail segment's front end (centre - 0.8 * 2.45 m) reached the line at x = 80
        assert 80.0 + 0.8 * 2.45 <= inf.x <= 80.0 + 0.8 * 2.45 + 0.4


def test_red_light_counted_once_and_standing_before_the_line_is_fine():
    light = RouteLight(80.0, "J", 0, (80.0, 0.0))
    m = RouteMonitor(400.0, route=route(length=400.0, lights=[light]))
    red = lambda t: {("J", 0): "r"}
    drive(m, np.arange(0.0, 77.0, 0.2), y=0.0, signals=red)  # stops with its nose 0.55 m before the line
    drive(m, [76.9] * 100, y=0.0, v=0.0, t0=20.0, signals=red)
    assert m.infractions == []
    drive(m, np.arange(77.0, 200.0, 0.2), y=0.0, t0=30.0, signals=red)  # then runs it
    drive(m, np.arange(150.0, 200.0, 0.2), y=0.0, t0=60.0, signals=red)  # a projection glitch back and forth
    assert [i.type for i in m.infractions] == ["red_light"]


@pytest.mark.parametrize("green_until, n", [(6.0, 1), (6.65, 1), (6.75, 0)])
def test_red_while_the_tail_is_over_the_line_is_an_infraction(green_until, n):
    """CARLA tests the tail segment (centre - 0.8 * half length back to 1 m behind the rear bumper) against
    the stop line every tick: at 8 m/s the nose crosses x = 50 at t = 5.94 s, the segment reaches the line
    at t = 6.5 s and leaves it after t = 6.68 s. (This test said before that a car whose nose crossed on
    green is never penalised: the front-bumper rule.)"""
    light = RouteLight(50.0, "J", 0, (50.0, 0.0))
    m = RouteMonitor(200.0, route=route(lights=[light]))
    drive(m, np.arange(0.0, 150.0, 0.4), y=0.0, signals=lambda t: {("J", 0): "G" if t < green_until else "r"})
    assert [i.type for i in m.infractions] == ["red_light"] * n


def test_nose_over_the_line_at_red_is_not_running_it():
    light = RouteLight(50.0, "J", 0, (50.0, 0.0))
    m = RouteMonitor(200.0, route=route(lights=[light]))
    red = lambda t: {("J", 0): "r"}
    drive(m, np.arange(0.0, 50.0, 0.2), y=0.0, signals=red)  # stops with the nose 2.25 m past the line
    drive(m, [49.8] * 100, y=0.0, v=0.0, t0=20.0, signals=red)
    assert m.infractions == []
    drive(m, np.arange(49.8, 52.0, 0.2), y=0.0, t0=30.0, signals=red)  # the tail's close end reaches it at 51.96
    assert [i.type for i in m.infractions] == ["red_light"]


# ----------------------------------------------------------- stop signs
def _stop_route():
    return route(stops=[RouteStop(100.0, "X", False, (100.0, 0.0))])


def test_rolling_through_a_stop_sign():
    m = RouteMonitor(200.0, route=_stop_route())
    xs = np.arange(0.0, 150.0, 0.1)
    drive(m, xs, y=0.0, v=0.5)  # slow, but never below 0.1 m/s
    assert [i.type for i in m.infractions] == ["stop_sign"]
    assert m.infraction_score == pytest.approx(0.8)
    assert m.infractions[0].actor_id == "X"


def test_stopping_at_the_line_is_fine_but_not_10_m_before_it():
    ok = RouteMonitor(200.0, route=_stop_route())
    drive(ok, np.arange(0.0, 96.5, 0.25), y=0.0)
    drive(ok, [96.5] * 40, y=0.0, v=0.0, t0=30.0)  # nose at 98.95: 1 m before the line
    drive(ok, np.arange(96.5, 150.0, 0.25), y=0.0, t0=40.0)
    assert ok.infractions == []
    early = RouteMonitor(200.0, route=_stop_route())
    drive(early, np.arange(0.0, 87.5, 0.25), y=0.0)
    drive(early, [87.5] * 40, y=0.0, v=0.0, t0=30.0)  # nose 10 m before the line: outside the zone
    drive(early, np.arange(87.5, 150.0, 0.25), y=0.0, t0=40.0)
    assert [i.type for i in early.infractions] == ["stop_sign"]


# ------------------------------------------------------- outside lanes
def test_in_lane_scores_nothing():
    m = RouteMonitor(300.0, network=two_way_road())
    drive(m, np.arange(0.0, 300.0, 0.5))
    assert m.infractions == [] and m.outside_lanes_pct == 0.0 and m.infraction_score == 1.0


def test_wrong_way_for_half_the_completed_distance():
    m = RouteMonitor(300.0, network=two_way_road())
    drive(m, np.arange(0.0, 50.0, 0.5))  # own lane
    drive(m, np.arange(50.0, 100.0, 0.5), y=1.75, t0=10.0)  # eastbound in the westbound lane
    assert m.outside_lanes_pct == pytest.approx(50.0, abs=1.5)
    assert m.infraction_score == pytest.approx(0.5, abs=0.015)
    (inf,) = m.infractions
    assert inf.type == "outside_route_lanes" and inf.detail["kind"] == "wrong_way"
    assert inf.detail["distance_m"] == pytest.approx(50.0, abs=1.0)
    drive(m, np.arange(100.0, 200.0, 0.5), t0=20.0)  # back: the share falls to 50 / 200
    assert m.outside_lanes_pct == pytest.approx(25.0, abs=1.0)
    # overtaking on the oncoming lane is wrong-way; the same lane driven westbound is not
    w = RouteMonitor(300.0, network=two_way_road())
    drive(w, np.arange(0.0, 100.0, 0.5), y=1.75, yaw=math.pi)
    assert w.outside_lanes_pct == 0.0


def test_sidewalk_and_off_road_count_but_the_1_3_m_tolerance_does_not():
    """OutsideRouteLanesTest: the 1.3 m beyond the lane edge hold on a sidewalk too (this test had a centre
    1 m onto the sidewalk count before)."""
    near = RouteMonitor(300.0, network=two_way_road())
    drive(near, np.arange(0.0, 100.0, 0.5), y=-4.5)  # centre on the sidewalk, 1.0 m past the lane edge
    assert near.infractions == [] and near.outside_lanes_pct == 0.0
    side = RouteMonitor(300.0, network=two_way_road())
    drive(side, np.arange(0.0, 100.0, 0.5), y=-5.0)  # 1.5 m past the lane edge, on the sidewalk
    assert [i.detail["kind"] for i in side.infractions] == ["sidewalk"]
    assert side.outside_lanes_pct == pytest.approx(100.0, abs=1.0)
    road = two_way_road()
    road.lanes.pop("walk_0")  # no sidewalk: the shoulder
    tol = RouteMonitor(300.0, network=road)
    drive(tol, np.arange(0.0, 100.0, 0.5), y=-1.75 - 1.75 - 1.2)  # 1.2 m past the lane edge: tolerated
    assert tol.infractions == []
    off = RouteMonitor(300.0, network=road)
    drive(off, np.arange(0.0, 100.0, 0.5), y=-1.75 - 1.75 - 1.5)  # 1.5 m past it: outside
    assert [i.detail["kind"] for i in off.infractions] == ["off_road"]


# ----------------------------------------------------- terminating rules
def test_standing_180_s_is_blocked():
    m = RouteMonitor(1000.0)
    out, _ = drive(m, np.arange(0.0, 50.0, 0.25))
    assert out is None
    out, t = drive(m, [50.0] * 4000, v=0.0, t0=10.0)
    assert out == BLOCKED and t == pytest.approx(190.0)
    assert m.as_dict()["blocked_by"] == [] and m.as_dict()["standing_since_t"] == 10.0


def test_standing_nose_to_nose_with_a_standing_car_is_a_deadlock():
    m = RouteMonitor(1000.0)
    drive(m, np.arange(0.0, 50.0, 0.25), y=0.0)
    # a car facing us, 2 m from our nose, both waiting for the other
    facing = lambda t, x: [actor("other", 50.0 + 2.45 + 2.0 + 2.3, yaw=math.pi), actor("far", 50.0 + 30.0)]
    out, t = drive(m, [50.0] * 4000, y=0.0, v=0.0, t0=10.0, actors=facing)
    assert out == DEADLOCK and t == pytest.approx(190.0)
    (b,) = m.blocked_by
    assert b["actor_id"] == "other" and b["relation"] == "mutual" and b["gap_m"] == pytest.approx(2.0, abs=0.01)
    assert b["standing_s"] == pytest.approx(180.0, abs=0.6)
    assert "blocked by other (mutual)" in m.reason
    # the route ended with no penalty: RC 5 %, IS 1
    assert m.route_completion == pytest.approx(5.0) and m.infraction_score == 1.0


def test_a_car_standing_on_the_route_inside_a_turn_is_a_deadlock_not_blocked():
    """The paper's case 2: the ego stands at the start of a tight left turn,
    still facing east; the car it waits for stands on the turn, facing the ego,
    outside the straight corridor ahead of the bumper."""
    r = 6.0  # a left turn of 6 m radius around (50, 6), starting at (50, 0)
    a = np.linspace(0.0, math.pi / 2.0, 40)
    turn = np.stack([50.0 + r * np.sin(a), r - r * np.cos(a)], 1)
    points = np.concatenate([np.stack([np.arange(0.0, 50.0), np.zeros(50)], 1), turn])
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    curve = SimpleNamespace(points=points, s=s, lights=[], stops=[])
    phi = 7.0 / r  # the car's centre 7 m of route past the ego's bumper (its nose 4.7 m), facing the ego
    cx, cy, cyaw = 50.0 + r * math.sin(phi), r - r * math.cos(phi), phi + math.pi
    car = lambda t, x: [actor("oncoming", cx, cy, yaw=cyaw)]
    straight = DeadlockWatch._corridor(50.0 - L_EGO / 2.0, 0.0, 0.0, L_EGO, W_EGO, MonitorConfig().deadlock_corridor_m)
    assert not boxes_overlap(straight, box_corners(cx, cy, cyaw, 4.6, 1.8))  # a straight-ahead test misses it
    for rt, expect in ((None, BLOCKED), (curve, DEADLOCK)):
        m = RouteMonitor(1000.0, route=rt)
        drive(m, np.arange(0.0, 50.0 - L_EGO / 2.0, 0.25), y=0.0)
        out, _ = drive(m, [50.0 - L_EGO / 2.0] * 4000, y=0.0, v=0.0, t0=10.0, actors=car)
        assert out == expect
    (b,) = m.blocked_by
    assert b["actor_id"] == "oncoming" and b["relation"] == "ahead"


def test_a_car_that_just_arrived_does_not_make_a_deadlock():
    m = RouteMonitor(1000.0, MonitorConfig(blocked_time_s=20.0))
    drive(m, np.arange(0.0, 50.0, 0.25), y=0.0)
    late = lambda t, x: [actor("late", 50.0 + 7.0)] if t > 25.0 else []  # only the last 5 of 20 s
    out, _ = drive(m, [50.0] * 1000, y=0.0, v=0.0, t0=10.0, actors=late)
    assert out == BLOCKED


def test_far_from_route_for_30_percent_is_deviated():
    m = RouteMonitor(100.0)
    t = 0.0
    out = None
    for k in range(1000):  # 20 m off the route at 10 m/s: 30 m driven after 3 s
        out = m.update(t, ego(0.0, 20.0, v=10.0), 0.0, 20.0, [])
        if out:
            break
        t = round(t + DT, 6)
    assert out == DEVIATED and t == pytest.approx(3.05, abs=0.06)
    assert "driven more than 15 m" in m.reason
