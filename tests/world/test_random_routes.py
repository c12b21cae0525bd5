"""Random routes on any network a user brings (here: town01's net file)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from fusionassurance.world.random_routes import random_routes
from fusionassurance.world.route import plan_route, preset_names

NET = Path(__file__).resolve().parents[2] / "sumo_nets" / "town01" / "town01.net.xml"


@pytest.fixture(scope="module")
def routes0():
    return random_routes(NET, 3, seed=0)


def test_valid_specs(routes0, town01_net):
    assert [s.id for s in routes0] == ["town01_rand000", "town01_rand001", "town01_rand002"]
    for k, s in enumerate(routes0):
        assert s.net == str(NET) and s.town is None and s.net_path == NET
        assert len(s.via_edges) >= 2 and s.via_edges[0] != s.via_edges[-1]
        assert s.seed == k and s.density == 1.0
        assert s.weather in preset_names("weather") and s.daylight in preset_names("daylight")
        route = plan_route(s, town01_net)  # plans without error on the net
        assert route.edges == list(s.via_edges)  # every edge named: the path is the one drawn, no U-turn
        assert not any(town01_net.is_u_turn(a, b) for a, b in zip(route.edges, route.edges[1:]))
        assert len(route.edges) == len(set(route.edges))  # no loops
        edge_len = sum(town01_net.edge(e).getLength() for e in route.edges)
        assert 400.0 <= edge_len <= 2000.0
        assert 390.0 <= route.length_m <= 2100.0
        # consecutive edges are connected
        for a, b in zip(route.edges, route.edges[1:]):
            assert town01_net.edge(a).getConnections(town01_net.edge(b))
    # different presets across the routes
    assert len({s.weather for s in routes0}) == 3


def test_deterministic_for_a_seed(routes0):
    assert random_routes(NET, 3, seed=0) == routes0
    other = random_routes(NET, 3, seed=1)
    assert [s.via_edges for s in other] != [s.via_edges for s in routes0]
    assert [s.seed for s in other] == [1000, 1001, 1002]


def test_density_and_count(routes0):
    specs = random_routes(NET, 5, seed=0, density=0.25)
    assert len(specs) == 5 and all(s.density == 0.25 for s in specs)
    # the first three are the same draws as without the density
    assert [s.via_edges for s in specs[:3]] == [s.via_edges for s in routes0]


def test_cli_routes_on_user_net(cli, routes0, town01_net):
    proc = cli("routes", "--net", NET, "--random-routes", "3", "--json")
    assert proc.returncode == 0, proc.stderr
    rows = json.loads(proc.stdout)
    assert [r["id"] for r in rows] == [s.id for s in routes0]
    for r, s in zip(rows, routes0):
        assert r["town"] == "town01"
        assert r["weather"] == s.weather and r["daylight"] == s.daylight
        assert r["length_m"] == pytest.approx(plan_route(s, town01_net).length_m, abs=0.06)
