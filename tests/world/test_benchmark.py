"""The benchmark content: 42 routes in 6 towns, weather x daylight pairs,
events, and the junction kinds each town claims."""

from __future__ import annotations

import re
from collections import Counter

import pytest

from fusionassurance.core.paths import SUMO_NETS_DIR
from fusionassurance.world.events import EVENT_TYPES
from fusionassurance.world.network import RoadNetwork
from fusionassurance.world.route import load_routes, plan_route, preset_names

ROUTES = load_routes()
_NETS: dict = {}


def _net(spec):
    return _NETS.setdefault(spec.town, RoadNetwork(spec.net_path))


def test_42_routes_7_per_town_all_weather_daylight_pairs_once():
    towns = Counter(s.town for s in ROUTES)
    assert towns == {f"town0{i}": 7 for i in range(1, 7)}
    pairs = Counter((s.weather, s.daylight) for s in ROUTES)
    assert len(pairs) == 42 == len(preset_names("weather")) * len(preset_names("daylight"))
    assert set(pairs.values()) == {1}
    assert len({s.seed for s in ROUTES}) == 42


@pytest.mark.parametrize("spec", ROUTES, ids=[s.id for s in ROUTES])
def test_route_loads_connects_and_its_events_resolve(spec):
    route = plan_route(spec, _net(spec))
    assert 400.0 <= route.length_m <= 2000.0
    assert route.edges[0] == spec.via_edges[0] and route.edges[-1] == spec.via_edges[-1]
    assert spec.events, "every route has at least one event"
    assert len(route.events) == len(spec.events)
    for ev in route.events:
        assert 0.0 <= ev.trigger_m < ev.place_m + 1e-6 <= route.length_m


def test_every_event_type_appears_on_several_routes():
    counts = Counter(e["type"] for s in ROUTES for e in s.events)
    assert set(counts) == set(EVENT_TYPES)
    assert min(counts.values()) >= 3


CLAIMS = {  # junction / feature kinds each town is built to have
    "town01": {"traffic_light", "priority_stop", "allway_stop"},
    "town02": {"traffic_light"},
    "town03": {"roundabout"},
    "town04": {"traffic_light", "motorway"},
    "town05": {"priority_stop", "allway_stop", "parking"},
    "town06": {"traffic_light", "priority_stop"},
}


@pytest.mark.parametrize("town", sorted(CLAIMS))
def test_town_holds_the_junction_kinds_claimed(town):
    text = (SUMO_NETS_DIR / town / f"{town}.net.xml").read_text()
    kinds = set(re.findall(r'<junction id="[^"]+" type="([a-z_]+)"', text))
    if "<roundabout " in text:
        kinds.add("roundabout")
    if re.search(r'<lane [^>]*speed="(2[5-9]|3\d)\.', text):
        kinds.add("motorway")
    add = SUMO_NETS_DIR / town / f"{town}.add.xml"
    if add.is_file() and "<parkingArea" in add.read_text():
        kinds.add("parking")
    assert CLAIMS[town] <= kinds, f"{town} lacks {CLAIMS[town] - kinds}"
    if town in ("town01", "town02", "town05"):
        assert "crossing" in text  # sidewalks with pedestrian crossings
