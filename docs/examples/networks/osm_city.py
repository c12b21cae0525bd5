"""Write a small OpenStreetMap city and convert it with netconvert, as a user converts an OSM extract.

    python docs/examples/networks/osm_city.py OUT_DIR [--seed N]

writes OUT_DIR/osm_city.osm (OSM XML: nodes with lat/lon, ways tagged highway=..., lanes, oneway, maxspeed,
traffic signals on nodes, a footway) and OUT_DIR/osm_city.net.xml (netconvert with the options SUMO's
osmWebWizard uses, plus sidewalks and crossings). The city is irregular on purpose: jittered blocks, one-way
streets, a dead-end spur, a diagonal arterial, 30-70 km/h limits, signals at the arterials' junctions.
Deterministic in the seed."""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
from pathlib import Path

import numpy as np

LAT0, LON0 = 52.5200, 13.4000
BLOCK_M = 140.0
N = 6
"""nodes per side of the grid"""

NETCONVERT_OPTIONS = (
    "--geometry.remove", "--ramps.guess", "--junctions.join", "--tls.guess-signals", "--tls.discard-simple",
    "--tls.join", "--tls.default-type", "actuated", "--edges.join", "--roundabouts.guess",
    "--sidewalks.guess", "--crossings.guess", "--output.street-names", "--no-warnings",
)


def _latlon(x_m: float, y_m: float) -> tuple[float, float]:
    lat = LAT0 + y_m / 111_320.0
    lon = LON0 + x_m / (111_320.0 * math.cos(math.radians(LAT0)))
    return lat, lon


def write_osm(path: Path, seed: int = 0) -> Path:
    rng = np.random.default_rng(seed)
    nodes: dict[int, tuple[float, float]] = {}
    signals: set[int] = set()
    ways: list[tuple[list[int], dict[str, str]]] = []

    def nid(i: int, j: int) -> int:
        return 1 + i * N + j

    for i in range(N):
        for j in range(N):
            jx, jy = rng.uniform(-25.0, 25.0, 2)
            nodes[nid(i, j)] = (j * BLOCK_M + jx, i * BLOCK_M + jy)
    mid = N // 2
    for i in range(N):  # east-west streets
        tags = {"highway": "residential", "maxspeed": "30", "name": f"Row {i}"}
        if i == mid:
            tags = {"highway": "secondary", "maxspeed": "50", "lanes": "4", "name": "Main Street"}
        elif i in (1, N - 2):
            tags = {**tags, "oneway": "yes" if i == 1 else "-1"}
        ways.append(([nid(i, j) for j in range(N)], tags))
    for j in range(N):  # north-south streets
        tags = {"highway": "tertiary", "maxspeed": "50", "name": f"Avenue {j}"}
        if j == mid:
            tags = {"highway": "secondary", "maxspeed": "50", "lanes": "2", "name": "Cross Avenue"}
        elif j == 1:
            tags = {**tags, "highway": "residential", "maxspeed": "30", "oneway": "yes"}
        ways.append(([nid(i, j) for i in range(N)], tags))
    # the diagonal arterial, with its own nodes between the grid's, joined to the grid at its ends
    diag = []
    for k in range(N):
        x, y = nodes[nid(k, k)]
        diag.append(nid(k, k))
        if k + 1 < N:
            nx, ny = nodes[nid(k + 1, k + 1)]
            new = 1000 + k
            nodes[new] = (0.5 * (x + nx) + rng.uniform(-10, 10), 0.5 * (y + ny) + rng.uniform(-10, 10))
            diag.append(new)
    ways.append((diag, {"highway": "primary", "maxspeed": "70", "lanes": "2", "name": "Diagonal"}))
    # a dead-end spur off the east edge and a footway through the middle block
    x, y = nodes[nid(2, N - 1)]
    nodes[2000] = (x + 160.0, y + 20.0)
    ways.append(([nid(2, N - 1), 2000], {"highway": "residential", "maxspeed": "30", "name": "Spur"}))
    ax, ay = nodes[nid(1, 1)]
    bx, by = nodes[nid(2, 2)]
    nodes[3000] = (0.5 * (ax + bx) + 30.0, 0.5 * (ay + by) - 30.0)
    ways.append(([nid(1, 1), 3000, nid(2, 2)], {"highway": "footway", "name": "Park path"}))
    for i in range(N):  # signals where the arterials cross
        signals.add(nid(i, mid))
        signals.add(nid(mid, i))
    signals.discard(nid(0, mid))
    signals.discard(nid(mid, 0))

    lines = ['<?xml version="1.0" encoding="UTF-8"?>', '<osm version="0.6" generator="fusionassurance osm_city">']
    for k, (x, y) in sorted(nodes.items()):
        lat, lon = _latlon(x, y)
        tag = '<tag k="highway" v="traffic_signals"/>' if k in signals else ""
        lines.append(f'  <node id="{k}" visible="true" version="1" lat="{lat:.7f}" lon="{lon:.7f}">{tag}</node>')
    for w, (refs, tags) in enumerate(ways, start=1):
        lines.append(f'  <way id="{w}" visible="true" version="1">')
        lines += [f'    <nd ref="{r}"/>' for r in refs]
        lines += [f'    <tag k="{k}" v="{v}"/>' for k, v in tags.items()]
        lines.append("  </way>")
    lines.append("</osm>")
    path.write_text("\n".join(lines) + "\n")
    return path


def convert(osm: Path, out: Path) -> Path:
    from fusionassurance.core.paths import sumo_binary

    cmd = [sumo_binary("netconvert"), "--osm-files", str(osm), "-o", str(out), *NETCONVERT_OPTIONS]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if proc.returncode != 0:
        sys.exit(f"netconvert failed: {proc.stderr.strip()[-2000:]}")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out_dir")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    d = Path(args.out_dir)
    d.mkdir(parents=True, exist_ok=True)
    net = convert(write_osm(d / "osm_city.osm", args.seed), d / "osm_city.net.xml")
    print(net)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
