"""Routes generated on any SUMO network a user brings (e.g. from OSM)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..core.errors import ConfigError
from .network import RoadNetwork
from .route import RouteSpec, parse_route, preset_names


def random_routes(net_path: str | Path, n: int, seed: int = 0, min_m: float = 400.0, max_m: float = 2000.0,
                  density: float = 1.0) -> list[RouteSpec]:
    """n routes between random drivable edges, each min_m..max_m long where
    the network allows (shorter networks get their longest routes)."""
    net_path = Path(net_path)
    net = RoadNetwork(net_path)
    edges = net.drivable_edges
    if len(edges) < 2:
        raise ConfigError(net_path, None, "network has fewer than two edges a passenger car may use")
    rng = np.random.default_rng(seed)
    weathers, days = preset_names("weather"), preset_names("daylight")
    out: list[RouteSpec] = []
    best: list[tuple[float, list[str]]] = []
    tries = 0
    while len(out) < n and tries < 200 * n:
        tries += 1
        a, b = rng.choice(len(edges), 2, replace=False)
        path = net.shortest_path(edges[a], edges[b])
        if not path or len(path) != len(set(path)):
            continue
        length = sum(net.edge(e).getLength() for e in path)
        if length > max_m:
            continue
        if length < min_m:
            best.append((length, path))
            continue
        out.append(_spec(net_path, len(out), path, seed, density, weathers, days))
    for length, path in sorted(best, key=lambda x: -x[0]):
        if len(out) >= n:
            break
        if length >= 50.0:
            out.append(_spec(net_path, len(out), path, seed, density, weathers, days))
    if not out:
        raise ConfigError(net_path, None, "could not generate any route on this network")
    return out


def _spec(net_path: Path, k: int, path: list[str], seed: int, density: float, weathers, days) -> RouteSpec:
    stem = net_path.name.split(".")[0]
    return parse_route({
        "id": f"{stem}_rand{k:03d}", "net": str(net_path), "via_edges": [path[0], path[-1]],
        "density": density, "seed": int(seed * 1000 + k), "weather": weathers[k % len(weathers)],
        "daylight": days[k % len(days)], "description": f"random route {k} on {net_path.name}",
    }, f"<random route {k} on {net_path}>")
