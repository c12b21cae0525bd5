"""Networks a user brings (issue 32): the network check, random routes worth driving, randomTrips-style demand
and background gridlocks resolved without touching a wait that involves the ego. Real netconvert, real SUMO."""

from __future__ import annotations

import json
import subprocess
import textwrap
from pathlib import Path

import numpy as np
import pytest

from fusionassurance.core.command import Command
from fusionassurance.core.paths import SUMO_NETS_DIR, sumo_binary
from fusionassurance.world.netcheck import check_network
from fusionassurance.world.network import RoadNetwork
from fusionassurance.world.random_routes import MAX_SHARED, _shared, random_routes
from fusionassurance.world.route import parse_route, plan_route
from fusionassurance.world.settings import WorldConfig
from fusionassurance.world.simulation import World
from fusionassurance.world.town import TownInfo
from fusionassurance.world.traffic import GRIDLOCK_KEEP_M, TrafficCounts, TrafficManager

TOWN01 = SUMO_NETS_DIR / "town01" / "town01.net.xml"


def _netconvert(d: Path, nodes: str, edges: str, name: str, *extra: str) -> Path:
    (d / "n.nod.xml").write_text(textwrap.dedent(nodes))
    (d / "e.edg.xml").write_text(textwrap.dedent(edges))
    proc = subprocess.run([sumo_binary("netconvert"), "-n", "n.nod.xml", "-e", "e.edg.xml", "-o", name, *extra],
                          cwd=d, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    return d / name


@pytest.fixture(scope="module")
def small_net(tmp_path_factory) -> Path:
    """A two-way road a-b-c (turnarounds at its ends), two one-way streets into dead ends (b->d, c->e) and a
    one-way road f->g that touches nothing; no sidewalks, no signals."""
    return _netconvert(tmp_path_factory.mktemp("smallnet"), """\
        <nodes>
            <node id="a" x="0" y="0"/> <node id="b" x="200" y="0"/> <node id="c" x="400" y="0"/>
            <node id="d" x="200" y="200"/> <node id="e" x="600" y="0"/>
            <node id="f" x="0" y="400"/> <node id="g" x="300" y="400"/>
        </nodes>""", """\
        <edges>
            <edge id="ab" from="a" to="b" numLanes="1" speed="13.89"/>
            <edge id="ba" from="b" to="a" numLanes="1" speed="13.89"/>
            <edge id="bc" from="b" to="c" numLanes="1" speed="13.89"/>
            <edge id="cb" from="c" to="b" numLanes="1" speed="13.89"/>
            <edge id="bd" from="b" to="d" numLanes="1" speed="8.33"/>
            <edge id="ce" from="c" to="e" numLanes="1" speed="8.33"/>
            <edge id="fg" from="f" to="g" numLanes="1" speed="13.89"/>
        </edges>""", "small.net.xml")


@pytest.fixture(scope="module")
def footpath_net(tmp_path_factory) -> Path:
    """Only footpaths: nothing a car may drive on."""
    return _netconvert(tmp_path_factory.mktemp("footnet"), """\
        <nodes> <node id="a" x="0" y="0"/> <node id="b" x="100" y="0"/> <node id="c" x="200" y="0"/> </nodes>""",
                       """\
        <edges>
            <edge id="ab" from="a" to="b" numLanes="1" speed="2" allow="pedestrian"/>
            <edge id="bc" from="b" to="c" numLanes="1" speed="2" allow="pedestrian"/>
        </edges>""", "foot.net.xml")


MAIN = ["ab", "ba", "bc", "cb"]


# ------------------------------------------------------------------ check-net
def test_the_parts_a_car_can_drive_between(small_net):
    net = RoadNetwork(small_net)
    assert net.car_components[0] == MAIN
    assert sorted(map(tuple, net.car_components[1:])) == [("bd",), ("ce",), ("fg",)]
    assert net.car_successors["bd"] == [] and "ce" in net.car_successors["bc"]


def test_check_net_names_what_a_broken_network_lacks(small_net):
    found = {f.part: f for f in check_network(small_net)}
    assert found["drivable"].level == "ok" and found["drivable"].count == 7
    assert found["connectivity"].level == "warning" and found["connectivity"].count == 4
    assert "largest (4 of 7 edges)" in found["connectivity"].message
    assert all(e in found["connectivity"].message for e in ("bd", "ce", "fg"))
    assert found["dead_ends"].level == "warning" and found["dead_ends"].count == 3
    assert found["sidewalks"].level == "warning" and found["signals"].level == "warning"
    assert not any(f.level == "error" for f in found.values())


def test_check_net_finds_a_signal_that_holds_links_red_and_the_world_rebuilds_it(tmp_path, monkeypatch):
    """A signal program meant to be switched by hand (SUMO's game networks: one 1000 s phase, most links never
    green) is a warning naming the links; the program netconvert builds is fine. On a user's network the world
    runs netconvert's rebuilt program for it instead (the network file unchanged), unless told not to."""
    monkeypatch.setenv("FUSIONASSURANCE_CACHE", str(tmp_path / "cache"))
    import re

    net_path = _netconvert(tmp_path, """\
        <nodes>
            <node id="w" x="-200" y="0"/> <node id="c" x="0" y="0" type="traffic_light"/> <node id="e" x="200" y="0"/>
            <node id="s" x="0" y="-200"/> <node id="n" x="0" y="200"/>
        </nodes>""", """\
        <edges>
            <edge id="wc" from="w" to="c" numLanes="1"/> <edge id="cw" from="c" to="w" numLanes="1"/>
            <edge id="ec" from="e" to="c" numLanes="1"/> <edge id="ce" from="c" to="e" numLanes="1"/>
            <edge id="sc" from="s" to="c" numLanes="1"/> <edge id="cs" from="c" to="s" numLanes="1"/>
            <edge id="nc" from="n" to="c" numLanes="1"/> <edge id="cn" from="c" to="n" numLanes="1"/>
        </edges>""", "tls.net.xml")
    signals = [f for f in check_network(net_path) if f.part == "signals"]
    assert [f.level for f in signals] == ["ok"]
    text = net_path.read_text()
    n_links = len(re.search(r'<phase duration="[0-9.]+"\s+state="([^"]+)"', text).group(1))
    stuck = "G" * 2 + "r" * (n_links - 2)
    text = re.sub(r'(<tlLogic id="c"[^>]*>).*?(</tlLogic>)', rf'\1<phase duration="1000" state="{stuck}"/>\2', text,
                  flags=re.S)
    net_path.write_text(text)
    signals = [f for f in check_network(net_path) if f.part == "signals"]
    assert [f.level for f in signals] == ["warning", "ok"]
    msg = signals[0].message
    assert f"c program 0: {n_links - 2} of its {n_links} links never green (2-{n_links - 1}), a 1000 s phase" in msg
    assert "--tls.rebuild" in msg and "user_net_rebuild_stuck_signals" in msg
    route, net = _route(net_path, ("wc", "ce"))
    before = net_path.read_bytes()

    def program(town, cfg):
        with World(route, net, town, 1, 0.0, cfg) as w:
            w.start()
            tl = w.sim.trafficlight
            states = set()
            for _ in range(int(120 / 0.05)):  # two minutes: every phase of a rebuilt program
                w.step(Command(-4.0, 0.0))
                states.add(tl.getRedYellowGreenState("c"))
            green = {i for st in states for i, ch in enumerate(st) if ch in "Gg"}
            return tl.getProgram("c"), w.signals_rebuilt, green

    pid, rebuilt, green = program(_user_town(net_path, 0), WorldConfig())
    assert pid == "fa_rebuilt" and rebuilt == ["c"] and green == set(range(n_links))
    assert net_path.read_bytes() == before
    pid, rebuilt, green = program(_user_town(net_path, 0), WorldConfig(user_net_rebuild_stuck_signals=False))
    assert pid == "0" and rebuilt == [] and green == {0, 1}
    town = TownInfo(name="tls", net_path=net_path, vehicles=0, cyclists=0, pedestrians=0)  # a town: as given
    assert program(town, WorldConfig())[:2] == ("0", [])


def test_check_net_errors_and_exit_codes(cli, small_net, footpath_net):
    found = check_network(footpath_net)
    assert [(f.level, f.part) for f in found] == [("error", "drivable")]
    proc = cli("check-net", footpath_net)
    assert proc.returncode == 1 and "error    drivable" in proc.stdout and "NOT usable" in proc.stdout
    proc = cli("check-net", small_net, TOWN01, "--json")
    assert proc.returncode == 0, proc.stderr
    docs = json.loads(proc.stdout)
    assert [d["level"] for d in docs] == ["warning", "ok"]  # town01 is whole: sidewalks, crossings, signals
    assert {f["part"] for f in docs[1]["findings"]} >= {"drivable", "connectivity", "sidewalks", "crossings",
                                                         "signals", "connections", "dead_ends"}
    proc = cli("check-net", "/nonexistent.net.xml")
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == ["error: /nonexistent.net.xml: network file not found"]


# -------------------------------------------------------------- random routes
def test_random_routes_are_distinct_spread_and_drivable():
    notes: list[str] = []
    specs = random_routes(TOWN01, 8, seed=3, notes=notes)
    assert notes == [] and len(specs) == 8
    net = RoadNetwork(TOWN01)
    paths = [plan_route(s, net).edges for s in specs]  # each plans lane by lane without error
    assert len({tuple(p) for p in paths}) == 8
    length = {e: net.edge(e).getLength() for e in net.drivable_edges}
    for i, a in enumerate(paths):
        for b in paths[i + 1:]:
            assert _shared(a, b, length) <= MAX_SHARED
    for s in specs:
        assert 400.0 <= plan_route(s, net).length_m <= 2000.0


def test_random_routes_say_why_when_the_network_cannot_give_them(small_net):
    """Without U-turns the small net's drivable part has two routes, a-b-c and c-b-a (about 390 m each)."""
    net = RoadNetwork(small_net)
    for min_m in (300.0, 450.0):
        notes: list[str] = []
        specs = random_routes(small_net, 10, seed=0, min_m=min_m, notes=notes)
        paths = [tuple(plan_route(s, net).edges) for s in specs]
        assert sorted(paths) == [("ab", "bc"), ("cb", "ba")]  # never the same twice, no U-turn, in the main part
        assert any("only 2 distinct" in n for n in notes)
        if min_m == 450.0:  # shorter than the bounds: they fill in, and the note says so
            assert any("2 of the 2 routes are shorter than 450 m" in n for n in notes)


def test_random_routes_share_at_most_half_or_say_so(tmp_path):
    """On a one-way ring every longer route contains a shorter one: the four two-edge routes (sharing half each
    with the next) are all, and the note says so."""
    ring = _netconvert(tmp_path, """\
        <nodes> <node id="a" x="0" y="0"/> <node id="b" x="300" y="0"/> <node id="c" x="300" y="300"/>
                <node id="d" x="0" y="300"/> </nodes>""", """\
        <edges>
            <edge id="ab" from="a" to="b" numLanes="1" speed="13.89"/>
            <edge id="bc" from="b" to="c" numLanes="1" speed="13.89"/>
            <edge id="cd" from="c" to="d" numLanes="1" speed="13.89"/>
            <edge id="da" from="d" to="a" numLanes="1" speed="13.89"/>
        </edges>""", "ring.net.xml")
    notes: list[str] = []
    specs = random_routes(ring, 6, seed=0, min_m=500.0, notes=notes)
    paths = [list(s.via_edges) for s in specs]
    assert sorted(map(tuple, paths)) == [("ab", "bc"), ("bc", "cd"), ("cd", "da"), ("da", "ab")]
    length = {e: RoadNetwork(ring).edge(e).getLength() for e in ("ab", "bc", "cd", "da")}
    assert all(_shared(a, b, length) <= MAX_SHARED for i, a in enumerate(paths) for b in paths[i + 1:])
    assert any("only 4 distinct" in n for n in notes)


def test_routes_lists_them_with_the_notes(cli, small_net):
    proc = cli("routes", "--net", small_net, "--random-routes", "10", "--route-length-m", "300,2000", "--json")
    assert proc.returncode == 0, proc.stderr
    assert len(json.loads(proc.stdout)) < 10
    assert "note: " in proc.stderr and "distinct" in proc.stderr
    proc = cli("routes", "--net", small_net, "--route-length-m", "900,100")
    assert proc.returncode == 2 and "--route-length-m" in proc.stderr


def test_random_routes_on_the_data_collection_generator_are_unchanged():
    """``distinct=False`` is the generator the training data were drawn with: repeats allowed, edge lengths."""
    a = random_routes(TOWN01, 6, seed=5, distinct=False)
    assert a == random_routes(TOWN01, 6, seed=5, distinct=False)
    assert [s.id for s in a] == [f"town01_rand{k:03d}" for k in range(6)]


# ---------------------------------------------------------------------- demand
def _user_town(net_path: Path, vehicles: int, pedestrians: int = 0, cyclists: int = 0) -> TownInfo:
    return TownInfo(name=net_path.name.split(".")[0], net_path=net_path, vehicles=vehicles, cyclists=cyclists,
                    pedestrians=pedestrians, split="user")


def _route(net_path: Path, edges=("ab", "bc")):
    spec = parse_route({"id": "u", "net": str(net_path), "via_edges": list(edges)}, "<test>")
    net = RoadNetwork(net_path)
    return plan_route(spec, net), net


def test_trips_stay_in_the_drivable_part_and_favour_the_fringe(small_net):
    route, net = _route(small_net)
    with World(route, net, _user_town(small_net, 14, pedestrians=6, cyclists=4), 7, 1.0, WorldConfig()) as w:
        w.start()
        tm = w.traffic
        assert tm.mode == "trips" and tm._car_edges == MAIN
        assert tm.counts.cyclists == 0 and not tm._bikes  # no bike lane: no cyclists on the car lanes
        fringe = [e for e in MAIN if net.edge(e).is_fringe()]
        assert fringe and len(fringe) < len(MAIN)
        ratio = {e: tm._car_entry_w[i] / tm._car_w[i] for i, e in enumerate(MAIN)}
        inner = [r for e, r in ratio.items() if e not in fringe]
        assert all(ratio[e] == pytest.approx(10.0 * inner[0]) for e in fringe)
        seen = set()
        for _ in range(int(20.0 / 0.05)):
            w.step(Command(-4.0, 0.0))
            for v in w.sim.vehicle.getIDList():
                if v != "ego":
                    seen.add(v)
                    assert set(w.sim.vehicle.getRoute(v)) <= set(MAIN), v
        assert len(seen) >= 10
        assert w.sim.person.getIDList() == ()  # no sidewalks, no crossings: no walkers on the road


def test_cyclists_ride_between_the_edges_with_a_bike_lane(tmp_path):
    """A two-way road a-b-c with a bike lane on ab and ba only: cyclists start and end there."""
    road = _netconvert(tmp_path, """\
        <nodes> <node id="a" x="0" y="0"/> <node id="b" x="300" y="0"/> <node id="c" x="600" y="0"/> </nodes>""",
                       """\
        <edges>
            <edge id="ab" from="a" to="b" numLanes="2" speed="13.89"><lane index="0" allow="bicycle"/></edge>
            <edge id="ba" from="b" to="a" numLanes="2" speed="13.89"><lane index="0" allow="bicycle"/></edge>
            <edge id="bc" from="b" to="c" numLanes="1" speed="13.89"/>
            <edge id="cb" from="c" to="b" numLanes="1" speed="13.89"/>
        </edges>""", "bike.net.xml")
    route, net = _route(road, ("cb", "ba"))  # the ego starts at c, far from the bike lanes
    assert net.dedicated_bike_edges == ["ab", "ba"]
    with World(route, net, _user_town(road, 4, cyclists=3), 2, 1.0, WorldConfig()) as w:
        w.start()
        w.step(Command(-4.0, 0.0))
        bikes = sorted(w.traffic._bikes)
        assert len(bikes) == 3 and w.traffic.counts.cyclists == 3
        for b in bikes:
            edges = w.sim.vehicle.getRoute(b)
            assert edges[0] in ("ab", "ba") and edges[-1] in ("ab", "ba"), edges


def test_the_towns_keep_their_demand(town01_net):
    tm = TrafficManager(None, town01_net, TrafficCounts(1, 1, 1), np.random.default_rng(0))
    assert tm.mode == "town" and tm.gridlock_s == 0.0
    assert tm._car_edges == town01_net.drivable_edges and tm._walk_edges == town01_net.sidewalk_edges


def test_a_background_gridlock_is_resolved_and_the_egos_wait_kept(small_net):
    """As SUMO's teleport: a car standing the gridlock time at the front of its lane is taken out, the one
    behind it on the same lane only after it (it waits its turn); a car standing near the ego never (its wait
    may be the ego's), unless it is the ego's leader (the ego queues behind it)."""
    route, net = _route(small_net)
    cfg = WorldConfig(user_net_gridlock_s=5.0)
    with World(route, net, _user_town(small_net, 0), 3, 1.0, cfg) as w:
        w.start()
        veh = w.sim.vehicle
        w.sim.route.add("r_abc", ["ab", "bc"])
        w.sim.route.add("r_cb", ["cb", "ba"])
        w.sim.route.add("r_ba", ["ba"])
        placed = {"near": ("r_abc", 18.0), "back": ("r_abc", 120.0), "front": ("r_abc", 140.0),
                  "far": ("r_cb", 60.0), "beside": ("r_ba", net.edge("ba").getLength() - 8.0)}
        for vid, (rid, pos) in placed.items():
            veh.add(vid, rid, typeID="car", depart="now", departPos=f"{pos}", departSpeed="0")
        w.step(Command(-4.0, 0.0))
        for vid in placed:  # in SUMO now: background vehicles of the traffic manager's, held standing
            w.traffic._vehicles.add(vid)
            veh.setSpeed(vid, 0.0)
        ego_xy = np.array(w.sim.vehicle.getPosition("ego"))
        dist = {v: float(np.hypot(*(np.array(veh.getPosition(v)) - ego_xy))) for v in placed}
        assert max(dist["near"], dist["beside"]) < GRIDLOCK_KEEP_M < min(dist["back"], dist["front"], dist["far"])
        assert veh.getLeader("back", 50.0)[0] == "front" and veh.getLeader("near", 50.0)[0] == "back"
        assert veh.getLeader("ego", 50.0)[0] == "near" and not veh.getLeader("beside", 50.0)
        while w.t < 12.0:
            w.step(Command(-4.0, 0.0))
        out = {v: t for t, v, _ in w.traffic.removed}
        assert set(out) == {"far", "front", "back", "near"}
        assert "beside" in veh.getIDList()  # near the ego, not ahead of it: it stays
        order = [v for _, v, _ in w.traffic.removed]
        assert out["back"] > out["front"]  # the lane's front first, then the one that was behind it
        assert order.index("near") > order.index("back")  # the ego's leader: once the car ahead of it is out
        stood = {v: s for _, v, s in w.traffic.removed}
        assert 5.0 < stood["far"] <= 6.5 and 5.0 < stood["front"] <= 6.5  # within a top-up of the gridlock time


# --------------------------------------------------------------- the expert's pace
@pytest.fixture(scope="module")
def fast_road(tmp_path_factory) -> Path:
    """A straight 900 m road limited to 80 km/h."""
    return _netconvert(tmp_path_factory.mktemp("fastroad"), """\
        <nodes> <node id="a" x="0" y="0"/> <node id="b" x="450" y="0"/> <node id="c" x="900" y="0"/> </nodes>""",
                       """\
        <edges>
            <edge id="ab" from="a" to="b" numLanes="1" speed="22.22"/>
            <edge id="bc" from="b" to="c" numLanes="1" speed="22.22"/>
        </edges>""", "fast.net.xml")


def _top_speed(net_path: Path, config) -> float:
    from fusionassurance.agents.expert import ExpertAgent
    from fusionassurance.running.episode import Episode, setup_route

    spec = parse_route({"id": "fast", "net": str(net_path), "via_edges": ["ab", "bc"], "density": 0.0, "seed": 1},
                       "<fast>")
    setup = setup_route(spec)
    ep = Episode(setup, 1, 0.0, max_sim_s=20.0)
    expert = ExpertAgent(config)
    expert.reset(setup.route, 1)
    ep.start()
    top = 0.0
    while not ep.done:
        obs = ep.observe()
        top = max(top, obs.ego.vx)
        ep.step(expert.act(obs))
    ep.close()
    return top


def test_on_a_users_network_the_expert_keeps_the_pace_of_traffic(fast_road):
    """On a network a user brings the expert's free speed is 0.9 of the limit, at most what it can stop from
    within its 50 m horizon at 3 m/s^2 (16.6 m/s); the towns' rule (10 m/s) where the share is 0."""
    from fusionassurance.agents.expert import ExpertConfig

    v_stop = float(np.sqrt(2 * 3.0 * (50.0 - 4.0)))
    assert _top_speed(fast_road, ExpertConfig()) == pytest.approx(v_stop, abs=0.3)
    assert _top_speed(fast_road, ExpertConfig(user_net_limit_share=0.0)) == pytest.approx(10.0, abs=0.3)


def test_the_traffic_probe_sees_free_flow_on_an_open_road(cli, tmp_path):
    """`runner.py traffic`: on a straight two-way road without junctions SUMO's cars drive near the limit and
    none stands; a density that is no number is one clear error."""
    road = _netconvert(tmp_path, """\
        <nodes> <node id="a" x="0" y="0"/> <node id="b" x="450" y="0"/> <node id="c" x="900" y="0"/> </nodes>""",
                       """\
        <edges>
            <edge id="ab" from="a" to="b" numLanes="1" speed="22.22"/> <edge id="ba" from="b" to="a" numLanes="1" speed="22.22"/>
            <edge id="bc" from="b" to="c" numLanes="1" speed="22.22"/> <edge id="cb" from="c" to="b" numLanes="1" speed="22.22"/>
        </edges>""", "road.net.xml")
    proc = cli("traffic", road, "--density", "1", "--sim-s", "60", "--warmup-s", "20", "--json")
    assert proc.returncode == 0, proc.stderr
    row = json.loads(proc.stdout.strip().splitlines()[-1])
    assert row["samples"] > 20 and 20.0 < row["mean_limit_mps"] <= 22.23  # turnarounds are slower
    assert row["speed_share_of_limit"] > 0.5 and row["share_standing"] < 0.05 and row["gridlock_removed"] == 0
    proc = cli("traffic", road, "--density", "0,x")
    assert proc.returncode == 2 and "--density" in proc.stderr


def test_on_a_users_network_the_expert_waits_for_a_walker_instead_of_edging_past():
    """Both standing in a junction, a walker in its swept path: on the towns the expert edges past after
    ``deadlock_wait_s`` (world revision 3's expert), on a user's network it waits (the walker gives up)."""
    from types import SimpleNamespace

    from fusionassurance.agents.expert import ExpertAgent, ExpertConfig
    from fusionassurance.world.observation import PEDESTRIAN, VEHICLE, Actor

    ahead = np.stack([np.linspace(0.0, 24.0, 25), np.zeros(25)], axis=1)
    s_ahead = ahead[:, 0].copy()

    def nudge(town, cls, config=None):
        expert = ExpertAgent(config)
        expert.reset(SimpleNamespace(spec=SimpleNamespace(town=town)), 0)
        blocker = Actor("b", cls, 10.0, 0.6, 0.0, 0.5 if cls == PEDESTRIAN else 4.6, 0.6 if cls == PEDESTRIAN else 1.8,
                        1.7, 0.0)
        ego = SimpleNamespace(length=4.8, width=1.9)
        obs = SimpleNamespace(t=20.0, in_junction=True, actors=[blocker], ego=ego, lateral_offset_m=0.0)
        expert._still_since = 10.0  # standing for 10 s
        expert.last = {"reason": "obstacle:b"}
        return expert._nudge_for_deadlock(obs, ahead, s_ahead)

    assert nudge("town01", PEDESTRIAN) is not None  # the towns: it edges past
    assert nudge(None, PEDESTRIAN) is None  # a user's network: it waits for the walker
    assert nudge(None, VEHICLE) is not None  # ... and still edges past a standing car
    assert nudge(None, PEDESTRIAN, ExpertConfig(user_net_nudge_past_walkers=True)) is not None


def test_on_a_users_network_the_expert_edges_past_a_car_merging_in_the_junction():
    """Both standing in a junction, a car on another junction lane whose way merges into ours 'leads' the expert,
    while SUMO's driver in it waits for the ego as its leader: on a user's network the expert edges past after
    ``deadlock_wait_s`` (bs_tls_rand005 stood 180 s so); a leader on its own lane stays a leader, as on the towns."""
    from types import SimpleNamespace

    from fusionassurance.agents.expert import ExpertAgent, ExpertConfig
    from fusionassurance.world.observation import VEHICLE, Actor

    ahead = np.stack([np.linspace(0.0, 24.0, 25), np.zeros(25)], axis=1)
    s_ahead = ahead[:, 0].copy()

    def nudge(town, lane, config=None):
        expert = ExpertAgent(config)
        expert.reset(SimpleNamespace(spec=SimpleNamespace(town=town)), 0)
        car = Actor("b", VEHICLE, 7.0, -1.2, 0.3, 4.6, 1.8, 1.5, 0.0, lane_id=lane)
        obs = SimpleNamespace(t=20.0, in_junction=True, actors=[car], ego=SimpleNamespace(length=4.8, width=1.9),
                              lateral_offset_m=0.0, lane_id=":J_3_0")
        expert._still_since = 10.0
        expert.last = {"reason": "leader:b"}
        return expert._nudge_for_deadlock(obs, ahead, s_ahead)

    assert nudge(None, ":J_1_0") is not None  # merging from another junction lane: edge past
    assert nudge(None, ":J_3_0") is None  # on our lane: a queue
    assert nudge("town01", ":J_1_0") is None  # the towns: world revision 3's expert
    assert nudge(None, ":J_1_0", ExpertConfig(user_net_nudge_past_merging=False)) is None


def test_the_osm_city_example_converts_and_passes_the_check(tmp_path):
    """docs/examples/networks/osm_city.py writes OSM XML and converts it with netconvert: a network the testbed can
    drive, with sidewalks, crossings, signals and several speed limits."""
    import sys

    script = Path(__file__).resolve().parents[2] / "docs" / "examples" / "networks" / "osm_city.py"
    proc = subprocess.run([sys.executable, str(script), str(tmp_path)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    net = tmp_path / "osm_city.net.xml"
    assert (tmp_path / "osm_city.osm").read_text().count("<way ") > 10
    found = {f.part: f for f in check_network(net)}
    assert all(f.level == "ok" for f in found.values()), found
    assert found["signals"].count >= 4 and found["crossings"].count > 0
    assert "30-70 km/h" in found["speeds"].message
    assert len(random_routes(net, 4, seed=0)) == 4


# --------------------------------------------------------------- giving way by SUMO's right of way
@pytest.fixture(scope="module")
def t_junction(tmp_path_factory) -> Path:
    """A main road w-c-e (priority 3, both ways) and a minor road from the south s-c (priority 1) at an
    unsignalled priority junction c; one more edge u-w before the main road's west end."""
    return _netconvert(tmp_path_factory.mktemp("tjunction"), """\
        <nodes>
            <node id="u" x="-300" y="0"/> <node id="w" x="-100" y="0"/> <node id="c" x="0" y="0" type="priority"/>
            <node id="e" x="200" y="0"/> <node id="s" x="0" y="-200"/>
        </nodes>""", """\
        <edges>
            <edge id="uw" from="u" to="w" numLanes="1" speed="13.89" priority="3"/>
            <edge id="wc" from="w" to="c" numLanes="1" speed="13.89" priority="3"/>
            <edge id="cw" from="c" to="w" numLanes="1" speed="13.89" priority="3"/>
            <edge id="ce" from="c" to="e" numLanes="1" speed="13.89" priority="3"/>
            <edge id="ec" from="e" to="c" numLanes="1" speed="13.89" priority="3"/>
            <edge id="sc" from="s" to="c" numLanes="1" speed="13.89" priority="1"/>
            <edge id="cs" from="c" to="s" numLanes="1" speed="13.89" priority="1"/>
        </edges>""", "t.net.xml", "--no-turnarounds")


def _via(net: RoadNetwork, src: str, dst: str) -> str:
    return next(c.getViaLaneID() for c in net.edge(src).getConnections(net.edge(dst)))


def test_junction_links_follow_sumos_right_of_way(t_junction):
    """Turning right from the minor road onto ce, the ego waits for a car from the west going on to ce (they
    merge) and for one from the east turning left into ce... but not for one from the east going straight on
    to cw (their paths never meet)."""
    net = RoadNetwork(t_junction)
    mine = net.link_of(_via(net, "sc", "ce"))
    west_straight = net.link_of(_via(net, "wc", "ce"))
    east_straight = net.link_of(_via(net, "ec", "cw"))
    assert mine[0] == west_straight[0] == east_straight[0] == "c"
    # netconvert's naming agrees with sumolib's own index of the connection
    for src, dst in (("sc", "ce"), ("wc", "ce"), ("ec", "cw"), ("ec", "cs")):
        conn = next(iter(net.edge(src).getConnections(net.edge(dst))))
        assert net.link_of(conn.getViaLaneID())[1] == conn.getJunctionIndex()
    assert net.must_yield("c", mine[1], west_straight[1]) and net.are_foes("c", mine[1], west_straight[1])
    assert not net.must_yield("c", west_straight[1], mine[1])  # the main road does not wait for us
    assert not net.must_yield("c", mine[1], east_straight[1])
    assert not net.are_foes("c", mine[1], east_straight[1])
    near = net.approach_links("c", 40.0)
    assert {"wc_0", "ec_0", "sc_0"} <= set(near) and "uw_0" not in near  # wc is 100 m long
    assert net.link_of(_via(net, "uw", "wc")) is not None and "uw_0" in net.approach_links("c", 150.0)
    assert west_straight[1] in near["wc_0"]


def test_on_a_users_network_the_expert_gives_way_only_to_its_foes(t_junction):
    """At the minor road's line, a car 20 m east of the junction driving west at 10 m/s: the towns' rule waits
    for it (any vehicle approaching within 5 s), on a user's network the expert goes (SUMO's junction logic says
    that car's links never cross ours); a car from the west is waited for under both rules."""
    from types import SimpleNamespace

    from fusionassurance.agents.expert import ExpertAgent
    from fusionassurance.world.observation import VEHICLE, Actor, JunctionAhead

    net = RoadNetwork(t_junction)
    junction = JunctionAhead("c", "m", 2.0, 12.0, False, _via(net, "sc", "ce"))

    def gives_way(town, car):
        expert = ExpertAgent()
        expert.reset(SimpleNamespace(spec=SimpleNamespace(town=town)), 0)
        obs = SimpleNamespace(t=5.0, network=net, actors=[car], lane_id="sc_0")
        return [c.actor for c in expert._junction_yield(obs, junction)]

    def on(lane, back_m):  # a point on the lane back_m before its end (netconvert moves the origin)
        end, before = net.lanes[lane].shape[-1], net.lanes[lane].shape[-2]
        return end + (before - end) / np.linalg.norm(before - end) * back_m

    from_east = Actor("east", VEHICLE, *on("ec_0", 18.0), np.pi, 4.6, 1.8, 1.5, 10.0, lane_id="ec_0")
    from_west = Actor("west", VEHICLE, *on("wc_0", 18.0), 0.0, 4.6, 1.8, 1.5, 10.0, lane_id="wc_0")
    assert gives_way("town01", from_east) == ["east"]
    assert gives_way(None, from_east) == []
    assert gives_way("town01", from_west) == gives_way(None, from_west) == ["west"]


def test_on_a_users_network_the_expert_steers_clear_of_a_car_on_its_way():
    """0.8 m left of its route with a car standing where pure pursuit would take it, the expert on a user's network
    takes a shorter lookahead (tighter to the route) whose way is clear; where none is (a car on the route itself)
    it stops short of the car; a moving car is left to the route's sweep; its steering caps its speed; off
    (``user_net_own_arc=False``) it keeps pure pursuit's steering; a curve's brake beats the speed law."""
    import math
    from types import SimpleNamespace

    from fusionassurance.agents.expert import ExpertAgent, ExpertConfig
    from fusionassurance.world.observation import VEHICLE, Actor

    route = np.stack([np.linspace(-1.0, 40.0, 42), np.full(42, -0.8)], axis=1)  # 0.8 m to the ego's right

    def plan(actors, config=None, steer=0.0):
        expert = ExpertAgent(config)
        expert.reset(SimpleNamespace(spec=SimpleNamespace(town=None)), 0)
        ego = SimpleNamespace(x=-0.3, y=0.0, cx=0.0, cy=0.0, yaw=0.0, vx=4.0, length=4.8, width=1.9)
        obs = SimpleNamespace(ego=ego, actors=actors, lateral_offset_m=0.8, route_ahead=route)
        steer, cons = expert._steering_constraints(obs, steer)
        return steer, [c for c in cons if c.name == "arc_obstacle"], cons

    left = Actor("c", VEHICLE, 8.0, 1.2, math.pi, 4.6, 1.8, 1.5, 0.0)  # standing, oncoming, at the lane's edge
    steer, stops, _ = plan([left])
    assert steer < -0.1 and not stops  # tighter to the route, clear of it
    assert plan([left], ExpertConfig(user_net_own_arc=False))[:2] == (0.0, [])
    assert plan([Actor("c", VEHICLE, 8.0, 0.6, math.pi, 4.6, 1.8, 1.5, 0.0)])[1]  # further in: no way is clear
    on_route = Actor("r", VEHICLE, 7.0, -0.8, 0.0, 4.6, 1.8, 1.5, 0.0)
    steer, stops, _ = plan([on_route])
    assert steer == 0.0 and len(stops) == 1 and 1.0 < stops[0].distance_m < 3.0 and stops[0].target_mps == 0.0
    assert plan([Actor("m", VEHICLE, 8.0, 1.2, math.pi, 4.6, 1.8, 1.5, 5.0)])[:2] == (0.0, [])
    cap = next(c for c in plan([], steer=0.5)[2] if c.name == "steer")
    assert cap.target_mps == pytest.approx(math.sqrt(3.0 * ExpertAgent().veh.wheelbase_m / math.tan(0.5)))
    expert = ExpertAgent()
    assert expert.accel_for(10.0, None, 10.0, brake_mps2=2.5) == -2.5
    assert expert.accel_for(10.0, None, 10.0) == 0.0
