"""The background drivers' braking for the ego's body (world/yielding.py),
as a pure function of the actors and the ego's box."""

from __future__ import annotations

import math

from fusionassurance.world.observation import BICYCLE, PEDESTRIAN, VEHICLE, Actor
from fusionassurance.world.settings import YieldSettings
from fusionassurance.world.yielding import EgoYield

BRAKE_MPS2, STOP_GAP_M, WALKER_REMOVE_S = (YieldSettings().brake_mps2, YieldSettings().stop_gap_m,
                                           YieldSettings().walker_remove_s)

EGO = dict(ego_xy=(0.0, 0.0), ego_yaw=math.pi / 2.0, ego_length=4.8, ego_width=2.0, step_s=0.05)


def _car(x, y, yaw=0.0, v=10.0, cls=VEHICLE, aid="c"):
    return Actor(aid, cls, x, y, yaw, 4.6, 1.8, 1.5, v)


def test_a_car_heading_at_the_ego_is_capped_to_stop_short():
    y = EgoYield(None)
    far, near = y.caps([_car(-40.0, 0.0)], **EGO), EgoYield(None).caps([_car(-12.0, 0.0)], **EGO)
    assert far == {}  # beyond its stopping distance: drives on
    # 12 m away: its front bumper is 9.7 m from the ego's side, the path touches the ego's box at ~8.5 m
    cap = near["c"]
    free = 12.0 - 2.3 - 1.0 - (0.9 + 0.3)
    assert abs(cap - math.sqrt(2 * BRAKE_MPS2 * (free - STOP_GAP_M))) < 0.6
    assert cap < 10.0
    assert EgoYield(None).caps([_car(-4.5, 0.0)], **EGO) == {"c": 0.0}  # within the stop gap: stand


def test_a_car_passing_beside_or_away_is_left_alone():
    assert EgoYield(None).caps([_car(-15.0, 3.6)], **EGO) == {}  # the next lane over
    assert EgoYield(None).caps([_car(8.0, 0.0)], **EGO) == {}  # moving away, in front of the ego
    assert EgoYield(None).caps([_car(-12.0, 0.0, yaw=math.pi)], **EGO) == {}  # heading away from it


def test_a_turning_car_projects_its_arc():
    # a car 6 m south-west of the ego heading east, turning left (north) on a 5 m radius: straight on, it
    # passes 3.6 m south of the ego's box; on its arc it comes up into it
    start = _car(-6.0, -6.0, yaw=0.0, v=6.0)
    straight = EgoYield(None)
    straight.caps([start], **EGO)
    assert straight.caps([start], **EGO) == {}
    turning = EgoYield(None)
    turning.caps([start], **EGO)  # the yaw history: 0.2 rad/m at 6 m/s over one 0.05 s step
    moved = _car(-6.0 + 0.3, -6.0, yaw=0.2 * 6.0 * 0.05, v=6.0)
    assert turning.caps([moved], **EGO)["c"] < 6.0


class _Sim:
    """Records what the world would tell SUMO."""

    class TraCIException(Exception):
        pass

    def __init__(self):
        self.calls = []
        sim = self

        class vehicle:
            @staticmethod
            def setSpeed(vid, v):
                sim.calls.append(("vehicle", vid, v))

        class person:
            @staticmethod
            def getMaxSpeed(pid):
                return 1.4

            @staticmethod
            def setSpeed(pid, v):
                sim.calls.append(("person", pid, v))

            @staticmethod
            def remove(pid):
                sim.calls.append(("person.remove", pid))

        self.vehicle, self.person = vehicle, person


def test_bicycles_are_capped_and_handed_back():
    bike = _car(-10.0, 0.0, v=5.0, cls=BICYCLE, aid="b")
    sim = _Sim()
    y = EgoYield(sim)
    y.update([bike], **EGO)
    assert [c[:2] for c in sim.calls] == [("vehicle", "b")] and set(y.capped) == {"b"}
    y.update([], **EGO)  # the bike has gone past: handed back to SUMO
    assert sim.calls[-1] == ("vehicle", "b", -1.0) and y.capped == {}


def test_a_pedestrian_waits_for_the_ego_and_never_walks_through_it():
    walker = Actor("p", PEDESTRIAN, -2.0, 0.0, 0.0, 0.5, 0.6, 1.75, 1.3)  # 1 m from the ego's side, walking at it
    beside = Actor("q", PEDESTRIAN, -2.0, 3.5, 0.0, 0.5, 0.6, 1.75, 1.3)  # passes north of the ego's box
    assert EgoYield.blocked_walkers([walker, beside], **{k: v for k, v in EGO.items() if k != "step_s"}) == ["p"]
    sim = _Sim()
    y = EgoYield(sim)
    y.update([walker, beside], **EGO, t=0.0)
    assert sim.calls == [("person", "p", 0.0)] and set(y.held) == {"p"}
    stopped = Actor("p", PEDESTRIAN, -2.0, 0.0, 0.0, 0.5, 0.6, 1.75, 0.0)
    for t in (5.0, 10.0, 30.0, WALKER_REMOVE_S - 0.05):
        y.update([stopped], **EGO, t=t)
        assert len(sim.calls) == 1 and set(y.held) == {"p"}, t  # it waits, however long the ego stands
    y.update([stopped], **EGO, t=WALKER_REMOVE_S)  # stuck for long: removed, as CARLA removes stuck actors
    assert sim.calls[-1] == ("person.remove", "p") and y.held == {} and y.removed == [(WALKER_REMOVE_S, "p")]


def test_a_waiting_pedestrian_walks_on_once_its_way_is_clear():
    walker = Actor("p", PEDESTRIAN, -2.0, 0.0, 0.0, 0.5, 0.6, 1.75, 1.3)
    sim = _Sim()
    y = EgoYield(sim)
    y.update([walker], **EGO, t=0.0)
    assert set(y.held) == {"p"}
    y.update([walker], **{**EGO, "ego_xy": (0.0, 12.0)}, t=3.0)  # the ego has driven on
    assert sim.calls[-1] == ("person", "p", 1.4) and y.held == {}


def test_a_pedestrian_touching_the_ego_may_walk_away_but_not_into_it():
    kw = {k: v for k, v in EGO.items() if k != "step_s"}
    away = Actor("p", PEDESTRIAN, -1.1, 0.0, math.pi, 0.5, 0.6, 1.75, 1.3)  # touching the ego's west side, facing west
    into = Actor("p", PEDESTRIAN, -1.1, 0.0, 0.0, 0.5, 0.6, 1.75, 1.3)  # touching it, facing east (into the car)
    assert EgoYield.blocked_walkers([away], **kw) == []
    assert EgoYield.blocked_walkers([into], **kw) == ["p"]


def test_a_contact_holds_a_walker_whatever_its_way():
    beside = Actor("q", PEDESTRIAN, -2.0, 3.5, 0.0, 0.5, 0.6, 1.75, 1.3)
    sim = _Sim()
    y = EgoYield(sim)
    y.update([beside], **EGO, t=0.0, hold={"q"})
    assert sim.calls == [("person", "q", 0.0)]
    y.update([beside], **EGO, t=10.0)  # the contact's stop time is over and its way is clear
    assert sim.calls[-1] == ("person", "q", 1.4) and y.held == {}
