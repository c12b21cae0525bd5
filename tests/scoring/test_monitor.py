"""RouteMonitor on synthetic sequences (pure, no SUMO)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fusionassurance.scoring.monitor import BLOCKED, COMPLETED, DEVIATED, FAILED, TIMEOUT, MonitorConfig, RouteMonitor
from fusionassurance.world.observation import Actor, EgoState

DT = 0.05
L_EGO, W_EGO = 4.9, 2.0


def ego(cx: float, cy: float = 0.0, yaw: float = 0.0, v: float = 5.0) -> EgoState:
    return EgoState(cx, cy, yaw, v, 0.0, 0.0, 0.0, 0.0, L_EGO, W_EGO, 1.5, cx, cy)


def car(aid: str, x: float, y: float = 0.0, yaw: float = 0.0, v: float = 0.0, length=4.6, width=1.8) -> Actor:
    return Actor(aid, "vehicle", x, y, yaw, length, width, 1.5, v)


def test_route_completion_monotone_and_100_at_end():
    m = RouteMonitor(200.0)
    # progress with a backwards wobble (projection noise, a reversing glitch)
    s_seq = list(np.linspace(0, 120, 100)) + list(np.linspace(120, 100, 20)) + list(np.linspace(100, 196, 100))
    rcs = []
    for k, s in enumerate(s_seq):
        assert m.update(k * DT, ego(s), s, 0.0, []) is None
        rcs.append(m.route_completion)
    assert all(b >= a for a, b in zip(rcs, rcs[1:]))
    assert rcs[130] == pytest.approx(60.0)  # still the max reached, not the current 100 m
    assert rcs[-1] == pytest.approx(98.0)
    # the end counts once RC > 99 % and within 10 m of it: 2 m of a 200 m route
    assert m.update(19.95, ego(197.5), 197.5, 0.0, []) is None
    assert m.update(20.0, ego(198.1), 198.1, 0.0, []) == COMPLETED
    assert m.route_completion == 100.0
    d = m.as_dict()
    assert d["status"] == COMPLETED and d["route_completion"] == 100.0 and d["infractions"] == []
    assert d["infraction_score"] == 1.0 and d["driving_score"] == 100.0 and d["end_t"] == 20.0
    # finished: later updates change nothing
    assert m.update(21.0, ego(0.0), 0.0, 50.0, []) == COMPLETED
    assert m.outcome == COMPLETED


def test_long_route_completes_within_10_m():
    m = RouteMonitor(2000.0)
    assert m.update(1.0, ego(1989.0), 1989.0, 0.0, []) is None
    assert m.update(1.05, ego(1990.5), 1990.5, 0.0, []) == COMPLETED


def _drive(m: RouteMonitor, t0: float, t1: float, x0: float, v: float, actor_at, s_offset=0.0):
    """Ego along +x at speed v from x0; actor_at(t, ego_x) -> list of actors."""
    t = t0
    while t <= t1 + 1e-9:
        x = x0 + v * (t - t0)
        m.update(t, ego(x, v=v), s_offset + x, 0.0, actor_at(t, x))
        t = round(t + DT, 6)


def test_repeated_contact_within_5_s_counts_once():
    m = RouteMonitor(1000.0)
    # a car glued to the ego's nose (overlapping by 0.5 m) from t=10 to t=12
    touching = lambda t, x: [car("veh1", x + (L_EGO + 4.6) / 2 - 0.5)] if 10.0 <= t <= 12.0 or 14.0 <= t <= 14.5 else []
    _drive(m, 0.0, 20.0, 0.0, 2.0, touching)
    assert len(m.collisions) == 1
    c = m.collisions[0]
    assert c.t == pytest.approx(10.0) and c.actor_id == "veh1" and c.actor_class == "vehicle"
    assert c.ego_at_fault  # it was ahead of us and we were moving
    assert c.ego_speed_mps == pytest.approx(2.0)


def test_contacts_6_s_apart_and_far_apart_count_twice():
    m = RouteMonitor(1000.0)
    # ego at 2 m/s: contacts at t=10 (x=20) and t=16 (x=32): 6 s and 12 m apart
    touching = lambda t, x: [car("veh1", x + 4.0)] if abs(t - 10.0) < 1e-6 or abs(t - 16.0) < 1e-6 else []
    _drive(m, 0.0, 20.0, 0.0, 2.0, touching)
    assert [c.t for c in m.collisions] == [pytest.approx(10.0), pytest.approx(16.0)]
    assert [c.x for c in m.collisions] == [pytest.approx(24.0), pytest.approx(36.0)]


def test_contacts_6_s_apart_at_the_same_place_count_once():
    m = RouteMonitor(1000.0)
    # a standing ego touched twice by the same car, 6 s apart: the same contact (within 3 m)
    touching = lambda t, x: [car("veh1", x + 4.0)] if abs(t - 10.0) < 1e-6 or abs(t - 16.0) < 1e-6 else []
    _drive(m, 0.0, 20.0, 0.0, 0.0, touching)
    assert len(m.collisions) == 1


def test_contacts_within_5_s_but_far_apart_count_once():
    m = RouteMonitor(1000.0)
    # 4 s apart, 40 m apart (10 m/s): still one collision (the 5 s rule)
    touching = lambda t, x: [car("veh1", x + 4.0)] if abs(t - 10.0) < 1e-6 or abs(t - 14.0) < 1e-6 else []
    _drive(m, 0.0, 20.0, 0.0, 10.0, touching)
    assert len(m.collisions) == 1


def test_two_actors_at_one_place_count_once_apart_twice():
    """CollisionTest: a contact within 3 m of the last registered one is not registered, whoever the actor
    (this test encoded per-actor bookkeeping before: two actors touched in one step counted twice)."""
    m = RouteMonitor(1000.0)
    ahead = car("lead", 4.0, v=0.0)  # overlaps our nose
    behind = car("follower", -4.0, v=6.0)  # runs into our back
    m.update(1.0, ego(0.0, v=3.0), 0.0, 0.0, [ahead, behind])
    assert [c.actor_id for c in m.collisions] == ["follower"]  # the same place: one (vehicles by id)
    # the ego 4 m on, 1 s later: another actor there is a second collision
    m.update(2.0, ego(4.0, v=3.0), 4.0, 0.0, [car("other", 8.0, v=0.0)])
    assert [c.actor_id for c in m.collisions] == ["follower", "other"]
    # the fault categories (nuPlan)
    assert [(c.category, c.ego_at_fault) for c in m.collisions] == [("active_rear_collision", False),
                                                                   ("stopped_track_collision", True)]
    # a standing ego is not at fault even for something ahead
    m2 = RouteMonitor(1000.0)
    m2.update(1.0, ego(0.0, v=0.0), 0.0, 0.0, [car("lead", 4.0)])
    assert len(m2.collisions) == 1 and m2.collisions[0].category == "stopped_ego_collision"
    assert m2.collisions[0].ego_at_fault is False


def _hits(*actors) -> list[str]:
    """actor ids the ego (standing at the origin, fresh monitor per actor) collides with"""
    out = []
    for a in actors:
        m = RouteMonitor(1000.0)
        m.update(1.0, ego(0.0), 0.0, 0.0, [a])
        out += [c.actor_id for c in m.collisions]
    return out


def test_overlap_is_oriented_box_not_distance():
    # 10 cm clear of the nose: no collision; beside us in the next lane, 0.2 m clear: none
    assert _hits(car("a", (L_EGO + 4.6) / 2 + 0.1), car("b", 0.0, y=(W_EGO + 1.8) / 2 + 0.2)) == []
    # a 1.8 m square turned 45 deg off our front-left corner: its axis-aligned
    # bounds overlap our box (offset 0.95 < half-diagonal 1.27) but the box
    # itself is 0.44 m clear (offset > half-diagonal / 2)
    assert _hits(car("c", L_EGO / 2 + 0.95, W_EGO / 2 + 0.95, yaw=math.pi / 4, length=1.8, width=1.8)) == []
    assert _hits(car("c2", L_EGO / 2 + 0.5, W_EGO / 2 + 0.5, yaw=math.pi / 4, length=1.8, width=1.8)) == ["c2"]
    # rotated 90 deg across our nose, 0.1 m into it: a collision
    assert _hits(car("d", L_EGO / 2 + 0.9 - 0.1, yaw=math.pi / 2)) == ["d"]
    # pedestrian class passes through
    m = RouteMonitor(1000.0)
    m.update(1.2, ego(0.0), 0.0, 0.0, [Actor("ped1", "pedestrian", 2.6, 0.0, 0.0, 0.5, 0.6, 1.75, 1.0)])
    assert m.collisions[-1].actor_class == "pedestrian"


def test_blocked_after_180_s_standing():
    m = RouteMonitor(1000.0)  # timeout 805 s
    for k in range(200):  # drive 10 s, then stand
        m.update(k * DT, ego(k * 0.25), k * 0.25, 0.0, [])
    t_stop = 200 * DT
    out = None
    k = 0
    while out is None and k < 5000:
        t = round(t_stop + k * DT, 6)
        out = m.update(t, ego(50.0, v=0.0), 50.0, 0.0, [])
        k += 1
    assert out == BLOCKED
    assert t == pytest.approx(t_stop + 180.0)
    assert f"since t={t_stop:.1f}s" in m.reason
    assert m.route_completion == pytest.approx(5.0)


def test_standing_clock_resets_when_moving():
    m = RouteMonitor(1000.0)
    t = 0.0
    for _ in range(3):  # 150 s standing, a short move, repeated: never blocked
        for _ in range(3000):
            assert m.update(t, ego(0.0, v=0.0), 0.0, 0.0, []) is None
            t = round(t + DT, 6)
        assert m.update(t, ego(0.0, v=1.0), 0.0, 0.0, []) is None
        t = round(t + DT, 6)
    assert m.outcome is None


def test_timeout():
    m = RouteMonitor(100.0)
    assert m.timeout_s == pytest.approx(0.8 * 100 + 5.0)
    out, t = None, 0.0
    while out is None and t < 200:
        out = m.update(t, ego(0.0, v=0.5), min(50.0, t * 0.5), 0.0, [])  # crawling, never blocked
        t = round(t + DT, 6)
    assert out == TIMEOUT
    assert t - DT == pytest.approx(85.0)
    assert m.route_completion == pytest.approx(42.5)


def test_deviation_beyond_30_m():
    m = RouteMonitor(500.0)
    assert m.update(1.0, ego(0.0), 10.0, 29.9, []) is None
    assert m.update(1.05, ego(0.0), 10.0, -29.99, []) is None
    assert m.update(1.1, ego(0.0), 10.0, -30.5, []) == DEVIATED
    assert "30.5 m" in m.reason
    assert m.route_completion == pytest.approx(2.0)


def test_fail_and_config():
    m = RouteMonitor(500.0, MonitorConfig(deviation_m=5.0))
    assert m.update(1.0, ego(0.0), 0.0, 6.0, []) == DEVIATED
    m2 = RouteMonitor(500.0)
    assert m2.fail("SUMO died") == FAILED
    assert m2.as_dict()["status"] == FAILED and m2.as_dict()["reason"] == "SUMO died"


def test_wide_actor_overlap_detected():
    # a 12 m wide, 0.5 m long barrier centred 6.5 m to our left: it reaches y = 0.5, into our box (|y| <= 1)
    rotated = RouteMonitor(100.0)
    rotated.update(1.0, ego(0.0, v=0.0), 0.0, 0.0, [Actor("wall", "static", 0.0, 6.5, math.pi / 2, 12.0, 0.5, 1.0, 0.0)])
    assert len(rotated.collisions) == 1  # described along its long side: found
    m = RouteMonitor(100.0)
    m.update(1.0, ego(0.0, v=0.0), 0.0, 0.0, [Actor("wall", "static", 0.0, 6.5, 0.0, 0.5, 12.0, 1.0, 0.0)])
    assert len(m.collisions) == 1
