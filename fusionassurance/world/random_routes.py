"""Routes generated on any SUMO network a user brings (e.g. from OSM)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..core.errors import ConfigError
from .network import RoadNetwork
from .route import RouteSpec, parse_route, plan_route, preset_names


MAX_SHARED = 0.5
"""two routes share at most this share of the shorter one's length (spread over the network)"""
MIN_M = 50.0
"""no route shorter than this, whatever the bounds"""


def random_routes(net_path: str | Path, n: int, seed: int = 0, min_m: float = 400.0, max_m: float = 2000.0,
                  density: float = 1.0, notes: list[str] | None = None, distinct: bool = True) -> list[RouteSpec]:
    """n routes between random drivable edges of the network's largest connected part, without a U-turn (each
    names all its edges), each planned (lane by lane, as the ego drives it) without error, min_m..max_m long, none the same edges as another and no two
    sharing more than ``MAX_SHARED`` of their length. Where the network cannot give n such routes the longest
    shorter ones (at least ``MIN_M``) or ones that overlap more fill in, and ``notes`` (a list) gets a line
    saying why.

    ``distinct=False`` is the generator the training data were collected with (running.collect): any two
    drivable edges, bounds on the edges' length, repeats allowed, no lane-level check; kept so that a
    collection command gives the data it gave."""
    if not distinct:
        return _collection_routes(Path(net_path), n, seed, min_m, max_m, density)
    net_path = Path(net_path)
    net = RoadNetwork(net_path)
    if len(net.drivable_edges) < 2:
        raise ConfigError(net_path, None, "network has fewer than two edges a passenger car may use")
    edges = net.car_components[0]
    if len(edges) < 2:
        raise ConfigError(net_path, None, "no two drivable edges are connected for a passenger car "
                                          "(runner.py check-net shows the network's parts)")
    length = {e: net.edge(e).getLength() for e in edges}
    rng = np.random.default_rng(seed)
    weathers, days = preset_names("weather"), preset_names("daylight")
    chosen: list[tuple[list[str], float]] = []
    short: list[tuple[float, list[str]]] = []
    overlapping: list[tuple[float, list[str]]] = []
    seen: set[tuple[str, ...]] = set()
    tries = 0
    while len(chosen) < n and tries < 200 * n:
        tries += 1
        a, b = rng.choice(len(edges), 2, replace=False)
        path = net.car_path(edges[a], edges[b])  # no U-turn on the way
        if not path or len(path) != len(set(path)) or tuple(path) in seen:
            continue
        seen.add(tuple(path))
        total = sum(length[e] for e in path)
        if total > max_m or total < MIN_M:
            continue
        try:
            planned = plan_route(_spec(net_path, 0, path, seed, density, weathers, days, full=True), net).length_m
        except ConfigError:
            continue  # the lanes do not connect for a car along it
        if planned < min_m:
            short.append((planned, path))
            continue
        shared = max((_shared(path, other, length) for other, _ in chosen), default=0.0)
        if shared > MAX_SHARED:
            overlapping.append((shared, path))
            continue
        chosen.append((path, planned))
    in_bounds = len(chosen)
    for _, path in sorted(overlapping, key=lambda x: x[0]):
        if len(chosen) >= n:
            break
        if max((_shared(path, other, length) for other, _ in chosen), default=0.0) < 1.0:
            chosen.append((path, 0.0))
    n_overlap = len(chosen) - in_bounds
    for planned, path in sorted(short, key=lambda x: -x[0]):
        if len(chosen) >= n:
            break
        chosen.append((path, planned))
    n_short = len(chosen) - in_bounds - n_overlap
    if not chosen:
        raise ConfigError(net_path, None, f"could not generate any route of {MIN_M:.0f} m or more on this network")
    if notes is not None:
        if n_overlap:
            notes.append(f"{net_path}: {n_overlap} of the {len(chosen)} routes share more than "
                         f"{MAX_SHARED:.0%} of their length with another (too few distinct routes found)")
        if n_short:
            notes.append(f"{net_path}: {n_short} of the {len(chosen)} routes are shorter than {min_m:.0f} m "
                         f"(the longest this network gave in {tries} draws)")
        if len(chosen) < n:
            notes.append(f"{net_path}: only {len(chosen)} distinct drivable routes of {MIN_M:.0f}-{max_m:.0f} m "
                         f"found in {tries} draws, not {n}")
    return [_spec(net_path, k, path, seed, density, weathers, days, full=True) for k, (path, _) in enumerate(chosen)]


def _collection_routes(net_path: Path, n: int, seed: int, min_m: float, max_m: float,
                       density: float) -> list[RouteSpec]:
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
        if length >= MIN_M:
            out.append(_spec(net_path, len(out), path, seed, density, weathers, days))
    if not out:
        raise ConfigError(net_path, None, "could not generate any route on this network")
    return out


def _shared(a: list[str], b: list[str], length: dict[str, float]) -> float:
    """The share of the shorter route's length that lies on edges of the other."""
    common = set(a) & set(b)
    if not common:
        return 0.0
    la, lb = sum(length[e] for e in a), sum(length[e] for e in b)
    return sum(length[e] for e in common) / max(min(la, lb), 1e-9)


def _spec(net_path: Path, k: int, path: list[str], seed: int, density: float, weathers, days,
          full: bool = False) -> RouteSpec:
    """``full``: the route names every edge of its path (so planning it keeps a path without U-turns); else
    its two ends (the collection generator's routes, planned by SUMO's shortest path)."""
    stem = net_path.name.split(".")[0]
    return parse_route({
        "id": f"{stem}_rand{k:03d}", "net": str(net_path), "via_edges": list(path) if full else [path[0], path[-1]],
        "density": density, "seed": int(seed * 1000 + k), "weather": weathers[k % len(weathers)],
        "daylight": days[k % len(days)], "description": f"random route {k} on {net_path.name}",
    }, f"<random route {k} on {net_path}>")
