"""Shared fixtures for the world / evaluation / runner tests.

libsumo hosts ONE simulation per process: every test that starts a World
closes it (``with World(...) as w``) before the next one starts."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parent.parent
if str(REPO_ROOT) not in sys.path:
    sys.path.insert(0, str(REPO_ROOT))

# the package caps the numerical kernels when it is imported, and numpy takes them only if it loads after: this
# conftest is imported before any test module (an AVX-512 machine would otherwise test under numpy's AVX-512)
import fusionassurance  # noqa: E402,F401

TOWN01_NET = REPO_ROOT / "sumo_nets" / "town01" / "town01.net.xml"


@pytest.fixture(scope="session")
def town01_net():
    """town01's RoadNetwork, read once (read-only, shared)."""
    from fusionassurance.world.network import RoadNetwork

    return RoadNetwork(TOWN01_NET)


@pytest.fixture(scope="session")
def town01_info():
    from fusionassurance.world.town import load_town

    return load_town("town01")


@pytest.fixture(scope="session")
def plan_town01(town01_net):
    """plan_town01(via_edges, **fields) -> PlannedRoute on town01."""
    from fusionassurance.world.route import parse_route, plan_route

    def plan(via_edges, **fields):
        data = {"id": "test_route", "town": "town01", "via_edges": list(via_edges), **fields}
        return plan_route(parse_route(data, "<test>"), town01_net)

    return plan


@pytest.fixture(scope="session")
def cli():
    """cli(*args, timeout=...) -> CompletedProcess of `python runner.py ARGS`
    run from the repository root."""

    def run(*args, timeout=120):
        return subprocess.run([sys.executable, "runner.py", *map(str, args)], cwd=REPO_ROOT,
                              capture_output=True, text=True, timeout=timeout)

    return run
