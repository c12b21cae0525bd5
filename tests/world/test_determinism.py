"""Same route + seed => the same run, bit for bit, across processes; a
different seed => a different run. Density 1 (background traffic on), 40 s."""

from __future__ import annotations

import json
import subprocess
import sys

from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]

SCRIPT = """
import json, sys
from fusionassurance.world.route import load_route_file
from fusionassurance.running.episode import setup_route, run_episode
spec = load_route_file("scenarios/routes/town01/town01_02.toml")
rec = run_episode(setup_route(spec), "expert", int(sys.argv[1]), density=1.0, max_sim_s=40)
print("RECORD " + json.dumps(rec, sort_keys=True))
"""


@pytest.fixture(scope="module")
def records():
    seeds = [2, 2, 3]
    procs = [subprocess.Popen([sys.executable, "-c", SCRIPT, str(s)], cwd=REPO_ROOT, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True) for s in seeds]
    out = []
    for p in procs:
        stdout, stderr = p.communicate(timeout=180)
        assert p.returncode == 0, stderr[-2000:]
        line = next(l for l in stdout.splitlines() if l.startswith("RECORD "))
        out.append(json.loads(line[len("RECORD "):]))
    return out


def test_same_seed_same_record(records):
    a, b, _ = records
    assert a["trace_sha256"] == b["trace_sha256"]
    assert {k: v for k, v in a.items() if k != "wall_time_s"} == {k: v for k, v in b.items() if k != "wall_time_s"}
    # the run was long enough to mean something: 40 s, the ego moved, traffic was near
    assert a["sim_time_s"] == pytest.approx(40.0)
    assert a["steps"] == 800
    assert a["route_completion"] > 10.0
    assert a["density"] == 1.0
    # one agent step every 0.1 s (the first 0.05 s step after start() runs a zero command)
    assert sum(a["agent_reasons"].values()) in (399, 400)


def test_different_seed_different_trace(records):
    a, _, c = records
    assert c["seed"] == 3
    assert c["trace_sha256"] != a["trace_sha256"]
