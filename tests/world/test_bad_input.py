"""Bad input is refused before any simulation, with one line naming the file
and the field: ConfigError from the library, `error: FILE: field 'F': ...`
on stderr and exit code 2 from the CLI."""

from __future__ import annotations

import subprocess
import textwrap
from pathlib import Path

import pytest

from fusionassurance.core.errors import ConfigError
from fusionassurance.running.episode import setup_route
from fusionassurance.core.paths import sumo_binary
from fusionassurance.world.random_routes import random_routes
from fusionassurance.world.route import load_route_file, load_routes

GOOD = 'town = "town01"\nvia_edges = ["sw_s", "s_c"]\n'

# (case, file stem, file text, field named, words in the message)
CASES = [
    ("malformed_toml", "r_bad", 'id = "r_bad"\ntown = "town01\nvia_edges = [\n', None, "not valid TOML"),
    ("missing_id", "r_noid", GOOD, "id", "missing required field"),
    ("wrong_type", "r_type", 'id = "r_type"\n' + GOOD + 'density = "high"\n', "density", "expected"),
    ("unknown_field", "r_unk", 'id = "r_unk"\n' + GOOD + 'colour = "red"\n', "colour", "unknown field"),
    ("density_high", "r_dhi", 'id = "r_dhi"\n' + GOOD + "density = 11.0\n", "density", "must be in [0, 10"),
    ("density_negative", "r_dlo", 'id = "r_dlo"\n' + GOOD + "density = -0.5\n", "density", "must be in [0, 10"),
    ("negative_seed", "r_seed", 'id = "r_seed"\n' + GOOD + "seed = -1\n", "seed", "must be >= 0"),
    ("unknown_weather", "r_wx", 'id = "r_wx"\n' + GOOD + 'weather = "sandstorm"\n', "weather", "unknown preset 'sandstorm'"),
    ("unknown_daylight", "r_day", 'id = "r_day"\n' + GOOD + 'daylight = "midnight_sun"\n', "daylight", "unknown preset"),
    ("unknown_town", "r_town", 'id = "r_town"\ntown = "town99"\nvia_edges = ["a"]\n', "town", "unknown town 'town99'"),
    ("town_and_net", "r_both", 'id = "r_both"\nnet = "x.net.xml"\n' + GOOD, "town", "exactly one of 'town' or 'net'"),
    ("id_not_stem", "r_stem", 'id = "something_else"\n' + GOOD, "id", "must equal the file name 'r_stem'"),
    ("empty_via", "r_via", 'id = "r_via"\ntown = "town01"\nvia_edges = []\n', "via_edges", "non-empty"),
    ("bad_event", "r_ev", 'id = "r_ev"\n' + GOOD + '[[events]]\ntype = "meteor"\n', "events[0].type", "unknown event type"),
    ("missing_net_file", "r_net", 'id = "r_net"\nnet = "/nonexistent/x.net.xml"\nvia_edges = ["a", "b"]\n', "net",
     "network file not found"),
    # only visible on the network (planning):
    ("edge_not_in_net", "r_edge", 'id = "r_edge"\ntown = "town01"\nvia_edges = ["sw_s", "no_such_edge", "c_n"]\n',
     "via_edges[1]", "'no_such_edge' is not in town01.net.xml"),
    ("via_point_off_net", "r_pt", 'id = "r_pt"\ntown = "town01"\nvia_points = [[0.0, -2.0], [5000.0, 5000.0]]\n',
     "via_points[1]", "no drivable edge within 20 m"),
]


def _write(folder: Path, stem: str, text: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{stem}.toml"
    path.write_text(text)
    return path


def _load_and_plan(path: Path):
    spec = load_route_file(path)
    return setup_route(spec)


@pytest.mark.parametrize("case,stem,text,field,words", CASES, ids=[c[0] for c in CASES])
def test_library_error_names_file_and_field(tmp_path, case, stem, text, field, words):
    path = _write(tmp_path, stem, text)
    with pytest.raises(ConfigError) as exc:
        _load_and_plan(path)
    err = exc.value
    assert err.source == str(path)
    assert err.field == field
    assert words in err.message
    expected_head = f"{path}: field '{field}': " if field else f"{path}: "
    assert str(err).startswith(expected_head)
    assert "\n" not in str(err)


CLI_CASES = [c for c in CASES if c[0] in ("malformed_toml", "missing_id", "wrong_type", "unknown_field", "density_high",
                                           "unknown_weather", "unknown_town", "id_not_stem", "edge_not_in_net",
                                           "missing_net_file")]


@pytest.mark.parametrize("case,stem,text,field,words", CLI_CASES, ids=[c[0] for c in CLI_CASES])
def test_cli_routes_prints_one_line_and_exits_2(tmp_path, cli, case, stem, text, field, words):
    path = _write(tmp_path / "scen", stem, text)
    proc = cli("routes", "--scenarios", tmp_path / "scen", "--json")
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    head = f"error: {path}: field '{field}': " if field else f"error: {path}: "
    assert lines[0].startswith(head), lines[0]
    assert words in lines[0]
    assert proc.stdout == ""


def test_duplicate_route_ids(tmp_path):
    _write(tmp_path / "a", "r_dup", 'id = "r_dup"\n' + GOOD)
    second = _write(tmp_path / "b", "r_dup", 'id = "r_dup"\n' + GOOD)
    with pytest.raises(ConfigError) as exc:
        load_routes(tmp_path)
    assert exc.value.field == "id" and exc.value.source == str(second)
    assert "duplicate route id 'r_dup'" in exc.value.message


def test_missing_scenario_folder_and_route_file(tmp_path):
    with pytest.raises(ConfigError) as exc:
        load_routes(tmp_path / "nope")
    assert exc.value.source == str(tmp_path / "nope")
    with pytest.raises(ConfigError) as exc:
        load_route_file(tmp_path / "nope.toml")
    assert "route file not found" in exc.value.message


# ---------------------------------------------------------------- networks
@pytest.fixture(scope="module")
def split_net(tmp_path_factory) -> Path:
    """Two one-way roads that do not touch: a->b and c->d."""
    d = tmp_path_factory.mktemp("splitnet")
    (d / "n.nod.xml").write_text(textwrap.dedent("""\
        <nodes>
            <node id="a" x="0" y="0"/> <node id="b" x="150" y="0"/>
            <node id="c" x="300" y="100"/> <node id="d" x="450" y="100"/>
        </nodes>"""))
    (d / "e.edg.xml").write_text(textwrap.dedent("""\
        <edges>
            <edge id="ab" from="a" to="b" numLanes="1" speed="13.89"/>
            <edge id="cd" from="c" to="d" numLanes="1" speed="13.89"/>
        </edges>"""))
    out = d / "split.net.xml"
    proc = subprocess.run([sumo_binary("netconvert"), "-n", "n.nod.xml", "-e", "e.edg.xml", "-o", out.name],
                          cwd=d, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    return out


def test_route_through_unconnected_edges(tmp_path, split_net, cli):
    path = _write(tmp_path / "scen", "r_split", f'id = "r_split"\nnet = "{split_net}"\nvia_edges = ["ab", "cd"]\n')
    with pytest.raises(ConfigError) as exc:
        _load_and_plan(path)
    assert exc.value.source == str(path) and exc.value.field == "via_edges[1]"
    assert "no drivable path from 'ab' to 'cd'" in exc.value.message
    # the CLI refuses it before any simulation: exit 2, one line, no batch folder
    out = tmp_path / "out"
    proc = cli("evaluate", "--agent", "expert", "--scenarios", tmp_path / "scen", "--out", out)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert lines == [f"error: {path}: field 'via_edges[1]': no drivable path from 'ab' to 'cd' (unconnected edges)"]
    assert not out.exists()


def test_random_routes_on_unconnected_net(split_net):
    with pytest.raises(ConfigError) as exc:
        random_routes(split_net, 2, seed=0)
    assert exc.value.source == str(split_net)
    assert "no two drivable edges are connected" in exc.value.message


def test_missing_network_file_cli(cli):
    proc = cli("routes", "--net", "/nonexistent.net.xml", "--random-routes", "2")
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == ["error: /nonexistent.net.xml: network file not found"]
    proc = cli("evaluate", "--agent", "expert", "--net", "/nonexistent.net.xml", "--random-routes", "2")
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == ["error: /nonexistent.net.xml: network file not found"]


def test_unreadable_network_file(tmp_path):
    from fusionassurance.world.network import RoadNetwork

    bad = tmp_path / "garbage.net.xml"
    bad.write_text("<net><edge id='x'")
    with pytest.raises(ConfigError) as exc:
        RoadNetwork(bad)
    assert exc.value.source == str(bad) and "cannot read SUMO network" in exc.value.message
