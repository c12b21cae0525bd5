"""The event catalog: validation, placement on the route, and each event
type run in SUMO doing what it is for."""

from __future__ import annotations

import pytest

from fusionassurance.core.errors import ConfigError
from fusionassurance.world.events import EVENT_TYPES, PARAMS
from fusionassurance.world.network import RoadNetwork
from fusionassurance.world.route import parse_route, plan_route

BASE = {"id": "ev", "town": "town01", "via_edges": ["sw_s", "s_c", "c_n", "n_ne"], "density": 0.0, "seed": 3}


@pytest.fixture(scope="module")
def net():
    return RoadNetwork(parse_route(BASE, "x").net_path)


def _spec(events):
    return parse_route({**BASE, "events": events}, "ev.toml")


def test_every_type_has_an_ability_and_parameters():
    abilities = {"merging", "overtaking", "emergency_brake", "give_way", "traffic_signs"}
    assert set(EVENT_TYPES.values()) <= abilities
    assert set(EVENT_TYPES) == set(PARAMS)


@pytest.mark.parametrize("event, field", [
    ({"type": "meteor", "at_m": 10.0}, "events[0].type"),
    ({"at_m": 10.0}, "events[0].type"),
    ({"type": "lead_brake"}, "events[0].at_m"),
    ({"type": "lead_brake", "at_m": -5.0}, "events[0].at_m"),
    ({"type": "lead_brake", "at_m": 10.0, "gap": 3.0}, "events[0].gap"),
    ({"type": "lead_brake", "at_m": 10.0, "gap_m": "near"}, "events[0].gap_m"),
    ({"type": "pedestrian_dash", "at_m": 10.0, "side": "up"}, "events[0].side"),
])
def test_bad_events_name_the_field(event, field):
    with pytest.raises(ConfigError) as err:
        _spec([event])
    assert err.value.field == field and "ev.toml" in str(err.value)


def test_events_must_fit_the_route(net):
    with pytest.raises(ConfigError) as err:
        plan_route(_spec([{"type": "lead_brake", "at_m": 5000.0}]), net)
    assert err.value.field == "events[0].at_m"
    # the route's only unsignalised junction ("n", all-way stop) lies before 700 m
    with pytest.raises(ConfigError) as err:
        plan_route(_spec([{"type": "crossing_traffic", "at_m": 650.0}]), net)
    assert "unsignalised junction" in str(err.value)


def test_junction_events_are_placed_in_their_junction(net):
    route = plan_route(_spec([{"type": "red_light_runner", "at_m": 250.0},
                              {"type": "crossing_traffic", "at_m": 450.0}]), net)
    red, cross = route.events
    assert red.junction_id == "c" and cross.junction_id == "n"
    j = {x.junction_id: x for x in route.junctions}
    assert j["c"].s_entry <= red.place_m <= j["c"].s_exit
    assert j["n"].s_entry <= cross.place_m <= j["n"].s_exit


def _drive(spec, net, until_s=None):
    """Drive with the expert; returns (event log, min distance to event actors,
    route progress, sim time)."""
    import math

    from fusionassurance.agents.expert import ExpertAgent
    from fusionassurance.core.command import Command
    from fusionassurance.world.simulation import World
    from fusionassurance.world.town import load_town

    route = plan_route(spec, net)
    agent = ExpertAgent()
    agent.reset(route, spec.seed)
    dmin = math.inf
    with World(route, net, load_town("town01"), spec.seed, spec.density) as w:
        w.start()
        cmd = Command(0.0, 0.0)
        while w.t < (until_s or 0.8 * route.length_m) and w.route_s < route.length_m - 5.0:
            if w.step_count % 2 == 0:
                cmd = agent.act(w.observe())
            w.step(cmd)
            e = w.ego_state()
            for a in w.actors:
                if a.id.startswith("ev"):
                    dmin = min(dmin, math.hypot(a.x - e.cx, a.y - e.cy))
        return w.event_log(), dmin, w.route_s, w.t


@pytest.mark.parametrize("etype", sorted(t for t in EVENT_TYPES if t != "control_loss"))
def test_each_event_puts_an_actor_near_the_ego_and_the_expert_copes(net, etype):
    at = 450.0 if etype == "crossing_traffic" else 250.0
    spec = _spec([{"type": etype, "at_m": at}])
    log, dmin, progress, _ = _drive(spec, net, until_s=110.0)
    assert log[0]["triggered_t"] is not None and log[0]["actors"]
    assert dmin < 15.0, "the event's actor never came near the ego"
    assert progress > at + 60.0, "the expert did not get past the event"


def test_control_loss_perturbs_the_command(net):
    from fusionassurance.core.command import Command
    from fusionassurance.world.simulation import World
    from fusionassurance.world.town import load_town

    route = plan_route(_spec([{"type": "control_loss", "at_m": 0.0, "duration_s": 1.0}]), net)
    with World(route, net, load_town("town01"), 3, 0.0) as w:
        w.start()
        w.step(Command(0.0, 0.0))
        assert w.event_log()[0]["triggered_t"] is not None
        noisy = w.events.perturb(w, 0.0, 0.0)
        assert noisy != (0.0, 0.0)
        while w.t < 1.2:
            w.step(Command(0.0, 0.0))
        assert w.events.perturb(w, 0.0, 0.0) == (0.0, 0.0)


_DASH_FROM_A_PARKING_LOT = """
import dataclasses
from contextlib import closing
from fusionassurance.running.collect import training_routes
from fusionassurance.running.drive import drive
spec = next(s for s in training_routes(16, seed=11) if s.id == "town05_r11_0111")
assert spec.via_edges[0] == "pk_e_lot_b", spec.via_edges[0]
spec = dataclasses.replace(spec, events=({"type": "pedestrian_dash", "at_m": 40.0},), density=0.3)
walkers = set()
with closing(drive(spec, until_s=25.0)) as run:
    for obs, world in run:
        walkers |= {a.id for a in obs.actors if a.cls == "pedestrian" and a.id.startswith("ev")}
print(sorted(walkers))
"""


def test_a_walker_is_added_where_walkers_may_go_when_the_route_starts_where_they_may_not():
    """A route that starts on a parking lot's access road (town05's pk_e_lot_b: no pedestrian lane): SUMO added
    the scripted walker there and its first moveToXY segfaulted (three collections died so). The walker is
    added on an edge that allows walkers, then placed by its script; run in a child process, as a segfault
    would end the test session."""
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-c", _DASH_FROM_A_PARKING_LOT], capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "ev0_walker" in done.stdout
