"""`--gui`: the same world through sumo-gui (TraCI over a socket) instead of
libsumo, on a virtual X display (xvfb-run; CI installs it). The two drive the
same simulation step for step: the traces are identical."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]
DRIVE = """
import json, sys
from pathlib import Path
from fusionassurance.running.episode import run_episode, setup_route
from fusionassurance.world.route import parse_route
spec = parse_route({"id": "gui_t", "town": "town01", "via_edges": ["sw_s"], "density": 0.5, "seed": 4,
                    "arrival_margin_m": 150.0}, "gui_t.toml")
rec = run_episode(setup_route(spec), "expert", 4, None, gui=sys.argv[1] == "gui", trace_path=Path(sys.argv[2]))
print("RECORD " + json.dumps({k: rec.get(k) for k in ("status", "route_completion", "steps", "trace_sha256", "error")}))
"""


def _drive(tmp_path: Path, mode: str) -> dict:
    cmd = [sys.executable, "-c", DRIVE, mode, str(tmp_path / f"{mode}.parquet")]
    if mode == "gui":
        cmd = ["xvfb-run", "-a"] + cmd
    proc = subprocess.run(cmd, cwd=REPO_ROOT, capture_output=True, text=True, timeout=300)
    lines = [l for l in proc.stdout.splitlines() if l.startswith("RECORD ")]
    assert proc.returncode == 0 and lines, proc.stdout[-2000:] + proc.stderr[-2000:]
    return json.loads(lines[-1][len("RECORD "):])


def test_sumo_gui_drives_the_same_simulation_as_libsumo(tmp_path):
    if shutil.which("xvfb-run") is None:
        if os.environ.get("CI"):
            pytest.fail("xvfb-run is missing (.ci/run installs Debian's xvfb)")
        pytest.skip("xvfb-run is not installed (apt-get install xvfb xauth)")
    gui, lib = _drive(tmp_path, "gui"), _drive(tmp_path, "lib")
    assert gui["error"] is None and gui["steps"] > 100, gui
    assert gui == lib
