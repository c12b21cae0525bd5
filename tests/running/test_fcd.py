"""SUMO's FCD output (--fcd): whole on real routes, and the contact audit on it
(scoring/fcd_audit.py) on hand-built files."""

from __future__ import annotations

import gzip
import json
import math
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET

import pytest

from fusionassurance.core.vehicle import VehicleParams
from fusionassurance.running.episode import fcd_args
from fusionassurance.scoring.fcd_audit import BICYCLE, PASS_THROUGH_M, PEDESTRIAN, VEHICLE, audit_fcd, default_sizes

from fusionassurance.core.paths import REPO_ROOT

EGO_L = VehicleParams().length_m  # 4.9
EGO_W = VehicleParams().width_m  # 2.0


# ------------------------------------------------------------------ helpers
def _fcd(steps: list[tuple[float, list[str]]]) -> str:
    """An FCD document: steps of (time, [element lines])."""
    body = "".join(f'    <timestep time="{t:.2f}">\n' + "".join(f"        {e}\n" for e in els) + "    </timestep>\n"
                   for t, els in steps)
    return f'<?xml version="1.0" encoding="UTF-8"?>\n<fcd-export>\n{body}</fcd-export>\n'


def _veh(vid: str, x: float, y: float, angle: float, vtype: str, speed: float = 0.0, lane: str = "e_1") -> str:
    return (f'<vehicle id="{vid}" x="{x:.3f}" y="{y:.3f}" angle="{angle:.2f}" type="{vtype}" speed="{speed:.2f}" '
            f'pos="0.00" lane="{lane}" slope="0.00"/>')


def _person(pid: str, x: float, y: float, angle: float, speed: float = 0.0) -> str:
    return f'<person id="{pid}" x="{x:.3f}" y="{y:.3f}" angle="{angle:.2f}" type="walker" speed="{speed:.2f}"/>'


def _write(tmp_path, text: str, name: str = "f.fcd.xml"):
    p = tmp_path / name
    if name.endswith(".gz"):
        with gzip.open(p, "wt") as fh:
            fh.write(text)
    else:
        p.write_text(text)
    return p


# ------------------------------------------------------------ audit, unit
def test_sizes_come_from_the_types():
    s = default_sizes()
    assert s["ego"] == (EGO_L, EGO_W)
    assert s["car"] == (4.6, 1.8) and s["van"] == (5.4, 2.0) and s["bike"] == (1.8, 0.65)
    assert s["walker"] == (0.5, 0.6)


def test_pass_through_is_counted(tmp_path):
    """The ego (east, 1 m per step) drives through a standing car: one contact, a pass-through."""
    steps = [(0.1 * k, [_veh("ego", float(k), 0.0, 90.0, "ego", 10.0),
                        _veh("veh1", 12.3, 0.0, 90.0, "car", lane="w_0")]) for k in range(25)]
    res = audit_fcd(_write(tmp_path, _fcd(steps), "p.fcd.xml.gz"))  # gzip on the way
    assert res["complete"] and res["error"] is None
    assert res["steps"] == 25 and res["ego_steps"] == 25 and res["actors"] == 1
    assert len(res["contacts"]) == 1 and res["pass_throughs"] == 1
    c = res["contacts"][0]
    assert c["actor"] == "veh1" and c["class"] == VEHICLE and c["type"] == "car" and c["pass_through"]
    assert c["ego_lane"] == "e_1" and c["actor_lane"] == "w_0"
    assert c["ego_speed_max_mps"] == pytest.approx(10.0) and c["actor_speed_max_mps"] == 0.0
    # the car's box spans x 7.7..12.3 (its front bumper at 12.3); the ego's, front k, spans k-4.9..k: they overlap
    # for fronts 8..17: 10 steps, 9 m travelled
    assert c["steps"] == 10 and c["ego_travel_m"] == pytest.approx(9.0)
    assert c["start_t"] == pytest.approx(0.8) and c["end_t"] == pytest.approx(1.7)
    assert c["max_depth_m"] == pytest.approx(1.8, abs=1e-6)  # the car lies across the ego's width: its 1.8 m
    assert res["contacts_by_class"] == {VEHICLE: 1}


def test_touch_and_stop_is_a_contact_not_a_pass_through(tmp_path):
    """The ego creeps into a standing car's rear by 0.3 m and stays: one contact, no pass-through."""
    rear = 10.0 - 2.3  # the car (centre x=10) ends at 7.7
    fronts = [rear - 3.0 + 0.5 * k for k in range(7)] + [rear + 0.3] * 10
    steps = [(0.05 * k, [_veh("ego", f, 0.0, 90.0, "ego"), _veh("veh7", 12.3, 0.0, 90.0, "car")])
             for k, f in enumerate(fronts)]
    res = audit_fcd(_write(tmp_path, _fcd(steps)))
    assert len(res["contacts"]) == 1 and res["pass_throughs"] == 0
    c = res["contacts"][0]
    assert not c["pass_through"] and c["ego_travel_m"] < PASS_THROUGH_M
    assert c["max_depth_m"] == pytest.approx(0.3, abs=1e-6)
    assert c["steps"] == 10  # the approach ends bumper on bumper (a touch, no overlap), then 10 steps 0.3 m inside


def test_no_overlap_no_contacts(tmp_path):
    """Beside a car (2.5 m between centres > 1.0 + 0.9), bumper to bumper with 0.5 m gaps, a person just clear:
    nothing. The front-bumper convention and the angle are what keep these apart."""
    steps = []
    for k in range(20):
        els = [_veh("ego", float(k), 0.0, 90.0, "ego", 10.0),
               _veh("side", 30.0, 2.5, 270.0, "car"),  # oncoming in the next lane
               _veh("ahead", 19.0 + 0.5 + 4.6, 0.0, 90.0, "car"),  # its rear 0.5 m ahead of the last ego front (19)
               _veh("behind", -4.9 - 0.5, 0.0, 90.0, "van")]  # its front 0.5 m behind the first ego rear (-4.9)
        steps.append((0.05 * k, els))
    # bumper to bumper, facing each other, 0.5 m apart: ego front at 40, the other's front at 40.5 heading west
    steps.append((1.0, [_veh("ego", 40.0, 0.0, 90.0, "ego"), _veh("nose", 40.5, 0.0, 270.0, "car"),
                        _person("ped1", 40.0 - EGO_L / 2, EGO_W / 2 + 0.3 + 0.05, 90.0)]))
    res = audit_fcd(_write(tmp_path, _fcd(steps)))
    assert res["complete"] and res["contacts"] == [] and res["pass_throughs"] == 0
    assert res["actors"] == 5


def test_person_and_bicycle_classes_and_separate_episodes(tmp_path):
    """A person (x, y its centre) inside the ego's front, then clear, then inside again: two contacts; a bike
    crossing: class bicycle."""
    inside = [True, True, False, True]
    steps = []
    for k, yes in enumerate(inside):
        px = 10.0 - 0.2 if yes else 10.0 + 0.3 + 0.01  # the person's box is 0.6 wide along x (it walks north)
        steps.append((0.05 * k, [_veh("ego", 10.0, 0.0, 90.0, "ego"), _person("ped9", px, 0.0, 0.0, 1.2),
                                 _veh("bike3", 8.0, 0.9 + 0.9, 0.0, "bike", 4.0)]))  # front 1.8, rear 0.0: y 0..1.8
    res = audit_fcd(_write(tmp_path, _fcd(steps)))
    peds = [c for c in res["contacts"] if c["actor"] == "ped9"]
    bikes = [c for c in res["contacts"] if c["actor"] == "bike3"]
    assert [(c["start_t"], c["end_t"], c["class"]) for c in peds] == [(0.0, 0.05, PEDESTRIAN), (0.15, 0.15, PEDESTRIAN)]
    assert len(bikes) == 1 and bikes[0]["class"] == BICYCLE and bikes[0]["steps"] == 4
    assert bikes[0]["actor_speed_max_mps"] == pytest.approx(4.0)
    assert res["pass_throughs"] == 0


def test_a_broken_file_is_audited_up_to_the_break(tmp_path):
    steps = [(0.05 * k, [_veh("ego", float(k), 0.0, 90.0, "ego")]) for k in range(10)]
    text = _fcd(steps)
    cut = text[: text.index('<timestep time="0.35"') + 40]  # mid-element, as a crashed SUMO leaves it
    res = audit_fcd(_write(tmp_path, cut))
    assert not res["complete"] and "ParseError" in res["error"]
    assert res["steps"] == 7 and res["last_t"] == pytest.approx(0.3)
    res = audit_fcd(_write(tmp_path, "<routes></routes>", "r.xml"))
    assert not res["complete"] and "not an FCD file" in res["error"]


def test_cli_audit_fcd(tmp_path, cli):
    steps = [(0.1 * k, [_veh("ego", float(k), 0.0, 90.0, "ego", 10.0), _veh("veh1", 12.3, 0.0, 90.0, "car")])
             for k in range(25)]
    p = _write(tmp_path, _fcd(steps))
    r = cli("audit-fcd", p, "--json", timeout=60)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert len(out) == 1 and out[0]["pass_throughs"] == 1
    r = cli("audit-fcd", p, timeout=60)
    assert r.returncode == 0 and "1 pass-throughs" in r.stdout and "PASS-THROUGH" in r.stdout
    broken = _write(tmp_path, _fcd(steps)[:-30], "b.fcd.xml")
    assert cli("audit-fcd", p, broken, timeout=60).returncode == 1


# -------------------------------------------------------- real episodes
_EPISODE = textwrap.dedent("""
    import json, sys
    from pathlib import Path
    from fusionassurance.world.route import load_routes, select_routes
    from fusionassurance.running.episode import run_episode, setup_route
    route, agent, max_s, path = sys.argv[1], sys.argv[2], float(sys.argv[3]), Path(sys.argv[4])
    spec = select_routes(load_routes(), route)[0]
    rec = run_episode(setup_route(spec), agent, 1, fcd_path=path, max_sim_s=max_s)
    print(json.dumps({k: rec[k] for k in ("status", "error", "sim_time_s", "steps")}))
""")

#: (route, agent, max_sim_s): each once crashed SUMO in its FCD output (issue 26): a scripted event vehicle placed
#: off every lane before it was ever on one (town04_01: the crossing car at ~44.5 s; town01_01: the pedestrian
#: dash's parked van at ~194.9 s), and town02_01 (a cut-in) as the control
FCD_ROUTES = [("town04_01", "rules-oracle-pid", 50.0), ("town02_01", "expert", 30.0), ("town01_01", "expert", 197.0)]


@pytest.mark.parametrize("route,agent,max_s", FCD_ROUTES, ids=[f"{r}-{a}" for r, a, _ in FCD_ROUTES])
def test_fcd_is_whole_on_real_routes(tmp_path, route, agent, max_s):
    """The episode runs in a child process (a SUMO crash must fail this test, not end pytest); its FCD (gzip,
    as the batch writes it) is a whole document to its last step, with the ego in every step."""
    path = tmp_path / f"{route}.fcd.xml.gz"
    proc = subprocess.run([sys.executable, "-c", _EPISODE, route, agent, str(max_s), str(path)], cwd=REPO_ROOT,
                          capture_output=True, text=True, timeout=400)
    assert proc.returncode == 0, f"episode process died ({proc.returncode}): {proc.stderr[-2000:]}"
    rec = json.loads(proc.stdout.strip().splitlines()[-1])
    assert rec["error"] is None and rec["status"] != "failed", rec
    assert rec["sim_time_s"] == pytest.approx(max_s, abs=0.051) or rec["status"] != "stopped", rec
    with gzip.open(path, "rb") as fh:  # the whole XML parses (a closed gzip stream, a closed document)
        root_tag, times = None, []
        for event, elem in ET.iterparse(fh, events=("start", "end")):
            if event == "start" and root_tag is None:
                root_tag = elem.tag
            elif event == "end" and elem.tag == "timestep":
                times.append(float(elem.get("time")))
                elem.clear()
    assert root_tag == "fcd-export"
    assert times and abs(times[-1] - rec["sim_time_s"]) <= 0.1, (times[-1], rec)
    assert all(math.isclose(b - a, 0.05, abs_tol=1e-6) for a, b in zip(times, times[1:]))
    res = audit_fcd(path)
    assert res["complete"] and res["steps"] == len(times) and res["ego_steps"] == len(times)


def test_fcd_args():
    args = fcd_args(REPO_ROOT / "x.fcd.xml.gz")
    assert args[:2] == ("--fcd-output", str(REPO_ROOT / "x.fcd.xml.gz"))
    assert dict(zip(args[::2], args[1::2]))["--fcd-output.geo"] == "false"
