"""Route planning on town01: the 1 m polyline and what lies along it."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fusionassurance.world import geometry
from fusionassurance.world.route import heading_at, load_route_file, load_routes, parse_route, plan_route, select_routes
from fusionassurance.core.paths import ROUTES_DIR


@pytest.fixture(scope="module")
def r01(town01_net):
    return plan_route(load_route_file(ROUTES_DIR / "town01" / "town01_01.toml"), town01_net)


@pytest.fixture(scope="module")
def r03(town01_net):
    return plan_route(load_route_file(ROUTES_DIR / "town01" / "town01_03.toml"), town01_net)


def test_edges_and_polyline(r01, town01_net):
    assert r01.edges == ["sw_s", "s_c", "c_n", "n_ne"]
    d = np.hypot(*np.diff(r01.points, axis=0).T)
    # 1 m of arc length apart (chords at the sharpest junction corners are a few cm shorter)
    assert np.allclose(d[:-1], 1.0, atol=0.05) and 0.0 < d[-1] <= 1.0 + 1e-9
    assert np.allclose(np.diff(r01.s)[:-1], 1.0)
    assert r01.s[0] == 0.0 and np.all(np.diff(r01.s) > 0) and r01.length_m == r01.s[-1]
    assert len(r01.points) == len(r01.s) == len(r01.lane_ids) == len(r01.speed_mps)
    # starts depart_pos_m (5 m) along the first car lane, ends arrival_margin_m (5 m) before the last one's end
    first = town01_net.lanes["sw_s_1"].shape
    last = town01_net.lanes["n_ne_1"].shape
    s_first = geometry.polyline_length(first)
    start_target = np.array([np.interp(5.0, s_first, first[:, 0]), np.interp(5.0, s_first, first[:, 1])])
    assert np.hypot(*(r01.points[0] - start_target)) < 0.05
    s_last = geometry.polyline_length(last)
    end_target = np.array([np.interp(s_last[-1] - 5.0, s_last, last[:, 0]), np.interp(s_last[-1] - 5.0, s_last, last[:, 1])])
    assert np.hypot(*(r01.points[-1] - end_target)) < 0.26  # trimmed on a 0.25 m grid
    # right-hand traffic: eastbound on the south street is south of the centreline (y < 0)
    assert r01.points[len(r01.points) // 8][1] < 0
    # the route is the sum of its lanes: 3 edges ~ 175-182 m + 3 junctions
    assert 700.0 < r01.length_m < 800.0


def test_lights_stops_junctions(r01, r03):
    assert [(l.tls_id) for l in r01.lights] == ["s", "c"]
    assert [j.junction_id for j in r01.junctions] == ["s", "c", "n"]
    assert [j.tls for j in r01.junctions] == [True, True, False]
    assert r01.junctions[2].link_state == "w"  # all-way stop
    assert [(x.junction_id, x.allway) for x in r01.stops] == [("n", True)]
    for light, j in zip(r01.lights, r01.junctions):
        assert light.s == pytest.approx(j.s_entry)  # the stop line is the junction entry
        assert 15.0 < j.s_exit - j.s_entry < 35.0
    # stop lines lie at the junction edges, ~12.5 m from the node centres (s=(200,0), c=(200,200))
    assert math.hypot(r01.lights[0].xy[0] - 200.0, r01.lights[0].xy[1]) == pytest.approx(12.6, abs=0.5)
    assert r01.in_junction(r01.junctions[0].s_entry + 1.0) and not r01.in_junction(100.0)
    # town01_03 comes off the minor approach c_w into the stop-controlled T at w
    w = next(j for j in r03.junctions if j.junction_id == "w")
    assert w.link_state == "s"
    assert ("w", False) in [(x.junction_id, x.allway) for x in r03.stops]
    assert next(x for x in r03.stops if x.junction_id == "w").s == pytest.approx(w.s_entry)


def test_heading_and_index(r01):
    assert heading_at(r01, 50.0) == pytest.approx(0.0, abs=1e-6)  # east
    assert heading_at(r01, 300.0) == pytest.approx(math.pi / 2, abs=1e-3)  # north on s_c
    assert r01.index_at(10.4) == 11 and r01.index_at(-5) == 0 and r01.index_at(1e9) == len(r01.s) - 1
    assert r01.yaw.shape == (len(r01.points),)


def test_via_points_give_the_same_route(town01_net, r01):
    # a point on sw_s and one on n_ne: the same edges as town01_01's via_edges
    spec = parse_route({"id": "vp", "town": "town01", "via_points": [[90.0, -1.75], [300.0, 398.25]]}, "<vp>")
    route = plan_route(spec, town01_net)
    assert route.edges == r01.edges
    assert route.length_m == pytest.approx(r01.length_m)


def test_select_routes():
    specs = load_routes()
    ids = [s.id for s in specs]
    assert ids == sorted(ids)
    assert [s.id for s in select_routes(specs, "town01_02, town01_05")] == ["town01_02", "town01_05"]
    assert [s.id for s in select_routes(specs, "town01")] == [f"town01_0{i}" for i in range(1, 8)]
    assert select_routes(specs, "all") == specs


def _dist_to_lane(net, point, lane_id) -> float:
    shape = net.lanes[lane_id].shape
    _, lat, _ = geometry.project(shape, geometry.polyline_length(shape), point)
    return abs(lat)


def test_polyline_stays_on_car_lanes(r01, town01_net):
    # every point lies on (within 0.2 m of) some car lane of the route's edges/junctions
    for p in r01.points[::7]:
        near = town01_net.lanes_near(p[0], p[1], 0.2)
        assert any(town01_net.lanes[l].allows_cars for l in near), p


def test_lane_ids_and_speeds_match_the_geometry(r01, town01_net):
    # the lane each point is labelled with passes through that point
    worst = max(_dist_to_lane(town01_net, p, l) for p, l in zip(r01.points, r01.lane_ids))
    assert worst < 0.5
    i = r01.index_at(300.0)  # middle of s_c, a 50 km/h street
    assert r01.lane_ids[i] == "s_c_1"
    assert r01.speed_mps[i] == pytest.approx(13.89)


def test_select_routes_no_duplicates():
    specs = load_routes()
    assert [s.id for s in select_routes(specs, "town01_01,town01_01")] == ["town01_01"]
    assert len(select_routes(specs, "town01,town01_03")) == 7
