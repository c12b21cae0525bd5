"""The CLI's commands about routes and networks: `routes` (the routes of a
folder, or random routes on a user's network) and `check-net` (what the
testbed needs from a network, world.netcheck)."""

from __future__ import annotations

import json
import sys

from .core.errors import ConfigError


def route_specs(args) -> list:
    from .world.random_routes import random_routes
    from .world.route import load_routes, select_routes

    if getattr(args, "net", None):
        n = args.random_routes or 5
        lo, hi = _length_bounds(args.route_length_m)
        notes: list[str] = []
        specs = random_routes(args.net, n, seed=args.route_seed, min_m=lo, max_m=hi, notes=notes,
                              density=1.0 if args.density is None else args.density)
        for line in notes:
            print(f"note: {line}", file=sys.stderr)
        from .world.signals import stuck_signals

        for sig in stuck_signals(args.net):
            print(f"note: signal {sig.why()}: the world runs the program netconvert --tls.rebuild builds for it "
                  f"([world] user_net_rebuild_stuck_signals; the record's world_log.signals_rebuilt)", file=sys.stderr)
        return specs
    return select_routes(load_routes(args.scenarios), getattr(args, "routes", "all") or "all")


def _length_bounds(text: str) -> tuple[float, float]:
    try:
        lo, hi = (float(x) for x in text.split(","))
    except ValueError:
        raise ConfigError("--route-length-m", None, f"'{text}' is not MIN,MAX in metres") from None
    if not 0.0 <= lo < hi:
        raise ConfigError("--route-length-m", None, f"'{text}': need 0 <= MIN < MAX")
    return lo, hi


def cmd_routes(args) -> int:
    from .running.episode import setup_route

    rows, nets = [], {}
    for spec in route_specs(args):
        setup = setup_route(spec, nets.get(str(spec.net_path)))
        nets[str(spec.net_path)] = setup.network
        rows.append({"id": spec.id, "town": setup.town.name, "length_m": round(setup.route.length_m, 1),
                     "weather": spec.weather, "daylight": spec.daylight, "density": spec.density, "seed": spec.seed,
                     "events": [e.get("type") for e in spec.events], "description": spec.description})
    if args.json:
        print(json.dumps(rows, indent=1))
    else:
        print(f"{'id':<20} {'town':<10} {'length_m':>9} {'weather':<11} {'daylight':<9} events")
        for r in rows:
            print(f"{r['id']:<20} {r['town']:<10} {r['length_m']:>9.1f} {r['weather']:<11} {r['daylight']:<9} "
                  f"{','.join(r['events']) or '-'}")
    return 0


def cmd_check_net(args) -> int:
    from .world import netcheck

    worst, docs = "ok", []
    for path in args.nets:
        findings = netcheck.check_network(path)  # ConfigError (missing, unreadable): main prints it
        worst = max(worst, netcheck.worst(findings), key=netcheck.LEVELS.index)
        if args.json:
            docs.append(netcheck.as_json(path, findings))
        else:
            print(netcheck.report(path, findings))
    if args.json:
        print(json.dumps(docs, indent=1))
    return 1 if worst == "error" else 0


def cmd_traffic(args) -> int:
    """How SUMO's background traffic flows on each network at each density (running.traffic_probe), as JSON
    lines or a table."""
    from .running.traffic_probe import probe_traffic

    try:
        densities = [float(x) for x in args.density.split(",")]
    except ValueError:
        raise ConfigError("--density", None, f"'{args.density}' is not a comma-separated list of numbers") from None
    if not densities or any(d <= 0.0 for d in densities):
        raise ConfigError("--density", None, f"'{args.density}': densities must be > 0")
    if not args.json:
        print(f"{'network':<24} {'density':>7} {'vehicles':>8} {'mean m/s':>8} {'limit m/s':>9} {'share':>6} "
              f"{'standing':>8} {'removed':>7}")
    for path in args.nets:
        for d in densities:
            row = probe_traffic(path, d, sim_s=args.sim_s, warmup_s=args.warmup_s, seed=args.seed)
            if args.json:
                print(json.dumps(row), flush=True)
            else:
                name = str(path).rsplit("/", 1)[-1]
                print(f"{name:<24} {d:>7.2f} {round(row['vehicles_at_density_1'] * d):>8} "
                      f"{row['mean_speed_mps']:>8.2f} {row['mean_limit_mps']:>9.2f} "
                      f"{row['speed_share_of_limit']:>6.2f} {row['share_standing']:>8.2f} "
                      f"{row['gridlock_removed']:>7}", flush=True)
    return 0
