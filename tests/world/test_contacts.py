"""Contacts with consequences (world/contact.py): no pass-through, both
parties at rest for the stop time, the ego cannot push on into the overlap,
and static obstacles are solid. Pure cases on boxes, then real SUMO."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fusionassurance.core.command import Command
from fusionassurance.world import geometry
from fusionassurance.world.contact import ContactPhysics
from fusionassurance.world.settings import ContactSettings

TOUCH_M = ContactSettings().touch_m
from fusionassurance.world.network import RoadNetwork
from fusionassurance.world.observation import STATIC, VEHICLE, Actor
from fusionassurance.world.route import parse_route, plan_route
from fusionassurance.world.simulation import World, WorldConfig
from fusionassurance.world.town import load_town


def _box(x, y=0.0, yaw=0.0, length=4.8, width=2.0):
    return geometry.box_corners(x, y, yaw, length, width)


def test_overlap_depth_is_the_separating_distance():
    a = _box(0.0)
    bs = geometry.boxes_corners([4.3, 0.0, 10.0], [0.0, 1.7, 0.0], [0.0, 0.0, 0.0], [4.0, 4.0, 4.0], [2.0, 2.0, 2.0])
    assert np.allclose(geometry.overlap_depths(a, bs), [0.1, 0.3, 0.0])


WALL = Actor("building_0", STATIC, 10.0, 0.0, 0.0, 4.0, 10.0, 8.0, 0.0)  # its near face at x = 8


def test_a_move_into_an_obstacle_is_cut_at_the_touch():
    cp = ContactPhysics(None, 10.0)
    frac, touched = cp.constrain_ego(0.0, _box(5.0), _box(6.0), [WALL])  # front bumper 7.4 -> 8.4
    assert [a.id for a in touched] == ["building_0"]
    front = 5.0 + frac * 1.0 + 2.4
    assert 8.0 < front <= 8.0 + TOUCH_M + 1e-6  # cut where it touches, by at most TOUCH_M
    assert cp.constrain_ego(0.0, _box(4.0), _box(5.0), [WALL]) == (1.0, [])  # free space: all of the move


def test_in_contact_the_ego_may_only_move_away():
    cp = ContactPhysics(None, 10.0)
    touching = _box(5.6 + TOUCH_M / 2)  # front bumper just inside the wall
    assert cp.constrain_ego(0.0, touching, _box(5.7), [WALL])[0] == 0.0  # deeper: it stays
    sideways = geometry.box_corners(5.6 + TOUCH_M / 2, 0.5, 0.0, 4.8, 2.0)
    assert cp.constrain_ego(0.0, touching, sideways, [WALL])[0] == 0.0  # scraping along: it stays
    back = _box(5.0)
    assert cp.constrain_ego(0.0, touching, back, [WALL])[0] == 1.0  # away from it: free


class _Sim:
    class TraCIException(Exception):
        pass

    def __init__(self):
        self.calls = []
        sim = self

        class vehicle:
            @staticmethod
            def getSpeedMode(vid):
                return 31

            @staticmethod
            def setSpeedMode(vid, m):
                sim.calls.append(("mode", vid, m))

            @staticmethod
            def setSpeed(vid, v):
                sim.calls.append(("speed", vid, v))

            @staticmethod
            def setPreviousSpeed(vid, v):
                sim.calls.append(("previous", vid, v))

            @staticmethod
            def getLeader(vid, dist):
                return None

        self.vehicle = vehicle


def test_both_parties_stand_for_the_stop_time_then_the_other_goes_on_when_clear():
    sim = _Sim()
    cp = ContactPhysics(sim, 10.0)
    ego = _box(0.0)
    ahead = Actor("veh1", VEHICLE, 4.65, 0.0, 0.0, 4.6, 1.8, 1.5, 0.0)  # rear-ended by the ego (0.05 m overlap)
    assert cp.respond(1.0, ego, [ahead], [], set(), {"veh1"}) == ["veh1"]
    assert sim.calls == [("mode", "veh1", 0), ("previous", "veh1", 0.0), ("speed", "veh1", 0.0)]  # stopped at once
    assert cp.ego_held(1.0) and cp.ego_held(10.9) and not cp.ego_held(11.0)
    assert cp.log[0]["moved_in"] == "ego"
    cp.respond(5.0, ego, [ahead], [], set())
    assert "veh1" in cp.holds  # within the stop time
    cp.respond(11.0, ego, [ahead], [], set())  # driving on takes it away from the ego: it goes
    assert "veh1" not in cp.holds and sim.calls[-2:] == [("speed", "veh1", -1.0), ("mode", "veh1", 31)]


def test_a_party_that_would_press_on_into_the_ego_waits():
    sim = _Sim()
    cp = ContactPhysics(sim, 10.0)
    ego = _box(0.0)
    behind = Actor("veh2", VEHICLE, -4.6, 0.0, 0.0, 4.6, 1.8, 1.5, 3.0)  # drove into the ego's rear
    cp.respond(1.0, ego, [behind], [], set())
    cp.respond(20.0, ego, [behind], [], set())
    assert "veh2" in cp.holds  # its way on is through the ego
    cp.respond(21.0, _box(3.0), [behind], [], set())  # the ego has moved off
    assert "veh2" not in cp.holds


def test_a_static_contact_stops_the_ego_and_nothing_else():
    sim = _Sim()
    cp = ContactPhysics(sim, 10.0)
    cp.respond(2.0, _box(5.6 + TOUCH_M / 2), [], [WALL], set(), {"building_0"})
    assert cp.ego_held(2.0) and cp.holds == {} and sim.calls == []


# ------------------------------------------------------------- real SUMO
BASE = {"id": "contact", "town": "town01", "via_edges": ["sw_s", "s_c", "c_n", "n_ne"], "density": 0.0, "seed": 3,
        "events": [{"type": "blocked_lane", "at_m": 20.0, "ahead_m": 50.0, "speed_mps": 0.0, "kind": "van"}]}


@pytest.fixture(scope="module")
def route_and_net():
    spec = parse_route(BASE, "contact.toml")
    net = RoadNetwork(spec.net_path)
    return spec, plan_route(spec, net), net


def test_the_ego_driven_flat_out_into_a_parked_van_stops_at_it_and_never_gets_through(route_and_net):
    spec, route, net = route_and_net
    cfg = WorldConfig(contact_stop_s=4.0)
    depths, speeds, van_xy, progress = [], [], [], []
    with World(route, net, load_town("town01"), 3, 0.0, cfg) as w:
        w.start()
        t_contact = None
        while w.t < 40.0:
            e = w.ego_state()
            # full throttle, steering along the route: the van stands in the ego's lane
            steer = float(np.clip(-0.5 * w.lateral_m - 1.5 * math.sin(e.yaw - route.yaw[w._route_idx]), -0.5, 0.5))
            w.step(Command(3.0, steer))
            van = next((a for a in w.actors if a.id.endswith("_blocker")), None)
            if van is None:
                continue
            box = geometry.box_corners(van.x, van.y, van.yaw, van.length, van.width)
            d = float(geometry.overlap_depths(w._ego_box(), box[None])[0])
            depths.append(d)
            speeds.append(w.ego_state().speed)
            van_xy.append((van.x, van.y))
            progress.append(w.route_s)
            if d > 0 and t_contact is None:
                t_contact = w.t
        assert t_contact is not None, "the ego never reached the van"
        assert max(depths) <= TOUCH_M + 0.02  # it never went into the van
        k = depths.index(next(d for d in depths if d > 0))
        held = speeds[k + 1:k + 1 + int(4.0 / 0.05) - 2]
        assert max(held) == 0.0  # at rest for the stop time
        # after it, pushed just clear, it bumps into the van again and again but never gets on: no pass-through
        assert max(progress[k:]) - progress[k] < TOUCH_M + 0.05
        assert np.ptp(np.array(van_xy), axis=0).max() < 1e-6  # the parked van never moved
        assert {c["actor_id"] for c in w.contacts.log} == set(w.event_log()[0]["actors"])  # the van, every bump
        # the scorer sees the parked van as a static obstacle
        assert any(a.cls == STATIC and a.id.endswith("_blocker") for a in w.scored_actors())


def test_the_shortest_way_out_of_an_overlap():
    depth, n = geometry.separation(_box(0.0), _box(4.7))  # 0.1 m into a box ahead: out backwards
    assert depth == pytest.approx(0.1) and np.allclose(n, [-1.0, 0.0])
    depth, n = geometry.separation(_box(0.0, 1.9), _box(0.0))  # 0.1 m into the one beside: out sideways
    assert depth == pytest.approx(0.1) and np.allclose(n, [0.0, 1.0])
    assert geometry.separation(_box(0.0), _box(10.0))[0] == 0.0


def test_the_near_prefilter_never_leaves_out_an_overlapping_box():
    """``contact.near_mask`` skips the overlap test for road users far from the ego: every box it leaves out
    overlaps none of the ego's boxes (random boxes around a move), so the contacts are the same."""
    import numpy as np

    from fusionassurance.world import geometry
    from fusionassurance.world.contact import near_mask
    from fusionassurance.world.observation import Actor

    rng = np.random.default_rng(7)
    kept_overlapping = left_out = 0
    for _ in range(200):
        b0 = geometry.box_corners(0.0, 0.0, rng.uniform(-3, 3), 4.9, 2.1)
        b1 = geometry.box_corners(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, 3), 4.9, 2.1)
        actors = [Actor(f"a{i}", "vehicle", float(x), float(y), float(yaw), float(ln), float(w), 1.5, 0.0, "car", "")
                  for i, (x, y, yaw, ln, w) in enumerate(zip(rng.uniform(-9, 9, 30), rng.uniform(-9, 9, 30),
                                                             rng.uniform(-3, 3, 30), rng.uniform(0.4, 12, 30),
                                                             rng.uniform(0.4, 3, 30)))]
        mask = near_mask([b0, b1], actors)
        corners = geometry.boxes_corners([a.x for a in actors], [a.y for a in actors], [a.yaw for a in actors],
                                         [a.length for a in actors], [a.width for a in actors])
        depth = np.maximum(geometry.overlap_depths(b0, corners), geometry.overlap_depths(b1, corners))
        assert not (depth[~mask] > 0.0).any()
        kept_overlapping += int((depth[mask] > 0).sum())
        left_out += int((~mask).sum())
    assert kept_overlapping > 100 and left_out > 1000  # both sides of the filter were exercised
