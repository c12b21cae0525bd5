"""Leaderboard 1.0's rules where the scorer used to diverge (issue 26),
on hand-built traces (pure: no SUMO): CollisionTest's bookkeeping,
nuPlan's fault categories, OutsideRouteLanesTest's wrong-way state and
RunningRedLightTest's tail. Ego along +x unless said otherwise."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from fusionassurance.scoring.criteria import CollisionRule, CriteriaConfig, LaneLocator, OutsideLanesRule, locator_for
from fusionassurance.scoring.lanes import LaneIndex
from fusionassurance.scoring.monitor import RouteMonitor
from fusionassurance.scoring.leaderboard import ACTIVE_FRONT_COLLISION, ACTIVE_LATERAL_COLLISION, ACTIVE_REAR_COLLISION, EGO_OFF_ONE_LANE, STOPPED_EGO_COLLISION, STOPPED_TRACK_COLLISION, collision_at_fault, infraction_at_fault
from fusionassurance.report.summary import records_frame
from fusionassurance.world.network import LaneInfo
from fusionassurance.world.observation import Actor, EgoState
from fusionassurance.world.route import RouteLight

DT = 0.05
L_EGO, W_EGO = 4.9, 2.0


def ego(cx, cy=0.0, yaw=0.0, v=5.0):
    return EgoState(cx, cy, yaw, v, 0.0, 0.0, 0.0, 0.0, L_EGO, W_EGO, 1.5, cx, cy)


def actor(aid, x, y=0.0, cls="vehicle", yaw=0.0, v=0.0, length=4.6, width=1.8):
    return Actor(aid, cls, x, y, yaw, length, width, 1.5, v)


def lane(lid, pts, width=3.5, cars=True, sidewalk=False, internal=False):
    return LaneInfo(lid, lid.rsplit("_", 1)[0], 0, np.array(pts, float), width, 13.9, internal, cars, sidewalk)


def nose(x):
    """an actor standing with its tail 0.5 m inside the nose of an ego centred at x"""
    return x + L_EGO / 2 + 2.3 - 0.5


def run(rule, steps, lanes=None):
    """steps: (t, ego, actors) -> all registered collisions"""
    for t, e, acts in steps:
        rule.update(t, e, acts, lanes)
    return rule.collisions


# ------------------------------------------------- CollisionTest bookkeeping
def test_the_same_actor_is_ignored_for_5_s_after_its_registration_not_after_its_last_contact():
    # the ego pushes a car along at 2 m/s for 12 s: registered at t = 0, the id is forgotten after 5 s (strictly
    # more), and the ego is then 10 m from the first place: registered again; so at t = 10.1
    rule = CollisionRule(CriteriaConfig())
    steps = [(round(k * DT, 3), ego(2.0 * k * DT, v=2.0), [actor("car", nose(2.0 * k * DT), v=2.0)])
             for k in range(241)]
    assert [c.t for c in run(rule, steps)] == [0.0, 5.05, 10.1]


def test_a_contact_at_exactly_5_s_is_still_the_same_one():
    rule = CollisionRule(CriteriaConfig())
    hit = lambda t, x: (t, ego(x), [actor("car", nose(x), v=1.0)])  # noqa: E731
    run(rule, [hit(0.0, 0.0), (1.0, ego(20.0), []), hit(5.0, 40.0)])
    assert len(rule.collisions) == 1
    run(rule, [hit(5.05, 40.2)])
    assert [c.t for c in rule.collisions] == [0.0, 5.05]


def test_within_3_m_of_the_last_place_whoever_the_actor():
    rule = CollisionRule(CriteriaConfig())
    run(rule, [(0.0, ego(0.0), [actor("a", nose(0.0))]),
               (1.0, ego(2.9), [actor("b", nose(2.9))]),  # another actor, 2.9 m on: not registered
               (2.0, ego(3.1), [actor("c", nose(3.1))])])  # 3.1 m on: registered
    assert [c.actor_id for c in rule.collisions] == ["a", "c"]


def test_the_place_is_forgotten_once_the_ego_is_5_m_away():
    # the ego goes 4.9 m away and back: the place is remembered, a new actor there is not registered
    near = CollisionRule(CriteriaConfig())
    run(near, [(0.0, ego(0.0), [actor("a", nose(0.0))]), (1.0, ego(4.9), []), (2.0, ego(1.0), [actor("b", nose(1.0))])])
    assert [c.actor_id for c in near.collisions] == ["a"]
    # 5.1 m away and back: forgotten, registered
    far = CollisionRule(CriteriaConfig())
    run(far, [(0.0, ego(0.0), [actor("a", nose(0.0))]), (1.0, ego(5.1), []), (2.0, ego(1.0), [actor("b", nose(1.0))])])
    assert [c.actor_id for c in far.collisions] == ["a", "b"]


def test_only_the_last_registered_actor_is_remembered():
    rule = CollisionRule(CriteriaConfig())
    run(rule, [(0.0, ego(0.0), [actor("a", nose(0.0))]), (1.0, ego(4.0), [actor("b", nose(4.0))]),
               (2.0, ego(8.0), [actor("a", nose(8.0))])])  # "a" again, 2 s after it: "b" was the last
    assert [c.actor_id for c in rule.collisions] == ["a", "b", "a"]


def test_scraping_a_static_wall_registers_every_3_m_a_vehicle_every_5_s():
    # CARLA's map geometry has actor id 0, which CollisionTest never remembers: only the 3 m rule holds
    def scrape(cls):
        rule = CollisionRule(CriteriaConfig())
        wall = actor("w", 10.0, y=W_EGO / 2 + 0.2, cls=cls, length=40.0, width=0.5)  # 0.05 m into our left side
        return [c.t for c in run(rule, [(round(k * DT, 3), ego(k * DT, v=1.0), [wall]) for k in range(201)])]

    assert scrape("static") == [0.0, 3.05, 6.1, 9.15]
    assert scrape("vehicle") == [0.0, 5.05]  # a parked car that is a vehicle actor: the id, then 5.05 m on


def test_two_contacts_in_one_step_register_the_worst():
    rule = CollisionRule(CriteriaConfig())
    run(rule, [(0.0, ego(0.0), [actor("car", nose(0.0)), actor("ped", -L_EGO / 2, cls="pedestrian", length=0.5,
                                                                 width=0.5, v=1.0)])])
    assert [(c.actor_id, c.actor_class) for c in rule.collisions] == [("ped", "pedestrian")]


# --------------------------------------------------------- fault categories
def two_lanes():
    """two eastbound lanes, y = -1.75 (right, '_0') and +1.75 (left, '_1'), x from -100 to 100, and the right
    lane's successor from x = 100 on"""
    return LaneLocator([lane("e_0", [(-100, -1.75), (100, -1.75)]), lane("e_1", [(-100, 1.75), (100, 1.75)]),
                        lane("f_0", [(100, -1.75), (200, -1.75)])])


def category(e, a, lanes=None):
    rule = CollisionRule(CriteriaConfig())
    (inf,) = rule.update(1.0, e, [a], lanes)
    c = rule.collisions[0]
    assert inf.detail["category"] == c.category and inf.detail["ego_at_fault"] is c.ego_at_fault
    assert inf.detail[EGO_OFF_ONE_LANE] is c.ego_off_one_lane
    assert c.ego_at_fault is collision_at_fault(c.category, c.ego_off_one_lane)
    assert infraction_at_fault(inf.as_dict()) is c.ego_at_fault
    return c.category, c.ego_at_fault


def test_fault_categories_follow_nuplan():
    lanes = two_lanes()
    y0 = -1.75
    # the ego stands: not its fault, whatever hits it
    assert category(ego(0.0, y0, v=0.0), actor("a", nose(0.0), y0, v=5.0), lanes) == (STOPPED_EGO_COLLISION, False)
    # the ego moves into a standing car, or a static obstacle (whose speed field does not matter): its fault
    assert category(ego(0.0, y0), actor("a", nose(0.0), y0, v=0.0), lanes) == (STOPPED_TRACK_COLLISION, True)
    assert category(ego(0.0, y0), actor("w", nose(0.0), y0, cls="static", v=3.0), lanes) == (STOPPED_TRACK_COLLISION,
                                                                                              True)
    # both move: a follower runs into the ego's back: not its fault
    assert category(ego(0.0, y0), actor("f", -4.0, y0, v=8.0), lanes) == (ACTIVE_REAR_COLLISION, False)
    # the ego's front edge on a slower car: its fault
    assert category(ego(0.0, y0), actor("l", nose(0.0), y0, v=2.0), lanes) == (ACTIVE_FRONT_COLLISION, True)
    # side contact, the ego inside its lane (a car cutting in from the left lane): not its fault
    cut_in = actor("c", -0.5, y0 + 1.85, yaw=-0.2, v=5.0)
    assert category(ego(0.0, y0), cut_in, lanes) == (ACTIVE_LATERAL_COLLISION, False)
    # the same contact while the ego straddles both lanes (changing lane): its fault
    assert category(ego(0.0, -0.6), actor("c", -0.5, 1.2, v=5.0), lanes) == (ACTIVE_LATERAL_COLLISION, True)
    # ... or with its right corners 0.1 m off the lanes: its fault
    assert category(ego(0.0, -2.6), actor("c", -0.5, -0.8, v=5.0), lanes) == (ACTIVE_LATERAL_COLLISION, True)
    # and inside its lane the same side contact is not
    assert category(ego(0.0, -1.75), actor("c", -0.5, 0.05, v=5.0), lanes) == (ACTIVE_LATERAL_COLLISION, False)
    # no lane geometry: the lateral fault is unknown
    assert category(ego(0.0, y0), cut_in) == (ACTIVE_LATERAL_COLLISION, None)


def test_a_lane_and_its_successor_are_one_lane():
    lanes = two_lanes()
    corners = lambda x, y: np.array([[x + 2.45, y + 1.0], [x - 2.45, y + 1.0], [x - 2.45, y - 1.0],  # noqa: E731
                                     [x + 2.45, y - 1.0]])
    assert lanes.in_one_lane(corners(100.0, -1.75))  # rear corners in e_0, front in its successor f_0
    assert not lanes.in_one_lane(corners(0.0, 0.0))  # across e_0 and e_1
    assert not lanes.in_one_lane(corners(150.0, 0.0))  # left corners beside f_0: off the lanes
    assert lanes.in_one_lane(corners(50.0, 1.75))


def test_the_summary_says_not_at_fault_only_where_the_category_does():
    cat = lambda c, off=None, fault=None: {"type": "collision_vehicle", "t": 1.0,  # noqa: E731
                                           "detail": {"category": c, EGO_OFF_ONE_LANE: off, "ego_at_fault": fault}}
    rec = {"agent": "x", "route_id": "r", "seed": 0, "route_length_m": 100.0, "route_completion": 100.0,
           "infractions": [cat(STOPPED_EGO_COLLISION), cat(ACTIVE_REAR_COLLISION), cat(ACTIVE_LATERAL_COLLISION, False),
                           cat(ACTIVE_LATERAL_COLLISION, True), cat(ACTIVE_LATERAL_COLLISION, None),
                           cat(ACTIVE_FRONT_COLLISION), cat(STOPPED_TRACK_COLLISION),
                           # a record of scorer revision 1: the old heuristic's word alone does not count
                           {"type": "collision_vehicle", "t": 2.0, "detail": {"ego_at_fault": False}},
                           {"type": "red_light", "t": 3.0, "detail": {"category": STOPPED_EGO_COLLISION}}]}
    assert records_frame([rec])["collisions_not_at_fault"].tolist() == [3]


# ------------------------------------------------------- wrong way, junctions
def crossing():
    """An eastbound road into a junction at x in [0, 20] and out of it, with the westbound road beside it
    (y = +1.75), and a 2 m sidewalk along the south edge (y = -4.5)."""
    lanes = [lane("in_0", [(-200, -1.75), (0, -1.75)]), lane(":J_0_0", [(0, -1.75), (20, -1.75)], internal=True),
             lane("out_0", [(20, -1.75), (300, -1.75)]),
             lane("-out_0", [(300, 1.75), (20, 1.75)]), lane(":J_1_0", [(20, 1.75), (0, 1.75)], internal=True),
             lane("-in_0", [(0, 1.75), (-200, 1.75)]),
             lane("walk_0", [(-200, -4.5), (300, -4.5)], width=2.0, cars=False, sidewalk=True)]
    return SimpleNamespace(lanes={l.id: l for l in lanes}, path="<crossing>")


def drive(m, pts, v=5.0, t0=0.0):
    """pts: (x, y, yaw) of the ego centre, route s = x, lateral = y + 1.75"""
    t = t0
    for x, y, yaw in pts:
        m.update(t, ego(x, y, yaw, v), float(x), y + 1.75, [])
        t = round(t + DT, 6)
    return t


def test_the_wrong_way_is_off_inside_a_junction():
    """The old rule counted heading 150 deg off every junction lane: now a junction is never wrong-way."""
    m = RouteMonitor(300.0, network=crossing())
    xs = np.arange(-50.0, 18.0, 0.5)
    drive(m, [(x, -1.75 if x < 2.0 else 1.75, 0.0) for x in xs])  # into the junction, then on its westbound lane
    assert m.infractions == [] and m.outside_lanes_pct == 0.0


def test_leaving_a_junction_onto_the_other_direction_is_wrong_way():
    m = RouteMonitor(300.0, network=crossing())
    xs = np.arange(-50.0, 100.0, 0.5)
    drive(m, [(x, -1.75 if x < 5.0 else 1.75, 0.0) for x in xs])  # leaves the junction on -out_0, eastbound
    (inf,) = m.infractions
    assert inf.detail["kind"] == "wrong_way" and inf.x == pytest.approx(20.0, abs=0.5)
    assert inf.detail["distance_m"] == pytest.approx(80.0, abs=1.0)
    ok = RouteMonitor(300.0, network=crossing())
    drive(ok, [(x, -1.75, 0.0) for x in xs])
    assert ok.infractions == []


@pytest.mark.parametrize("yaw_deg, wrong", [(119.0, False), (121.0, True), (-121.0, True), (60.0, False)])
def test_the_120_deg_rule_on_leaving_a_junction(yaw_deg, wrong):
    cfg = CriteriaConfig()
    net = crossing()
    rule = OutsideLanesRule(locator_for(net), LaneIndex([net.lanes["walk_0"]]), cfg)
    rule.update(0.0, ego(10.0, -1.75, 0.0), 0.0)  # in the junction
    assert rule.state == ""
    rule.update(0.05, ego(21.0, -1.75, math.radians(yaw_deg)), 1.0)  # out, on out_0 (heading 0)
    assert rule.state == ("wrong_way" if wrong else "")


def test_a_lane_change_outside_junctions_flips_on_the_other_direction_only():
    m = RouteMonitor(400.0, network=crossing())
    t = drive(m, [(x, -1.75, 0.0) for x in np.arange(30.0, 60.0, 0.5)])
    t = drive(m, [(x, 1.75, 0.0) for x in np.arange(60.0, 100.0, 0.5)], t0=t)  # onto -out_0: wrong way
    t = drive(m, [(x, 0.1, 0.0) for x in np.arange(100.0, 120.0, 0.5)], t0=t)  # between lanes: -out_0 nearest still
    t = drive(m, [(x, -1.75, 0.0) for x in np.arange(120.0, 200.0, 0.5)], t0=t)  # back: flipped off
    assert [i.detail["kind"] for i in m.infractions] == ["wrong_way"]
    assert m.infractions[0].detail["distance_m"] == pytest.approx(60.0, abs=1.0)
    assert m.outside_lanes_pct == pytest.approx(100.0 * 60.0 / 199.5, abs=0.5)  # route s from 0


def test_sidewalk_and_off_road_within_1_3_m_of_the_lane_edge_are_inside():
    for y, kind in ((-1.75 - 1.75 - 1.25, ""), (-1.75 - 1.75 - 1.35, "sidewalk"), (1.75 + 1.75 + 1.35, "off_road")):
        m = RouteMonitor(300.0, network=crossing())
        drive(m, [(x, y, 0.0) for x in np.arange(30.0, 60.0, 0.5)])
        assert [i.detail["kind"] for i in m.infractions] == ([kind] if kind else []), y


# ------------------------------------------------------------ red light tail
def test_standing_with_the_tail_over_the_line_when_it_turns_red_is_running_it():
    light = RouteLight(50.0, "J", 0, (50.0, 0.0))
    m = RouteMonitor(200.0, route=SimpleNamespace(length_m=200.0, lights=[light], stops=[]))
    state = lambda t: {("J", 0): "y" if t < 10.0 else "r"}  # noqa: E731
    t = 0.0
    for x in [*np.arange(0.0, 52.5, 0.5), *[52.5] * 300]:  # entered on amber, stands with its tail over the line
        m.update(t, ego(x, v=0.0 if x == 52.5 else 5.0), float(x), 0.0, [], state(t))
        t = round(t + DT, 6)
    (inf,) = m.infractions
    assert inf.type == "red_light" and inf.t == pytest.approx(10.0)  # once, when it turned red
