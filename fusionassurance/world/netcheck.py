"""`runner.py check-net X.net.xml`: what the testbed needs from a network a
user brings, one finding per need (issue 32).

- drivable edges for a passenger car (none: an error; the ego cannot drive);
- the parts a car can drive between (random routes and background trips are
  drawn inside the largest; the others are named);
- sidewalks and crossings (walkers spawn only where there are sidewalks, and
  cross roads only at crossings);
- traffic-light programs (a junction of type traffic_light without one is an
  error SUMO itself would raise; one that never gives a link green, or holds
  a fixed phase for minutes, a warning: world.signals);
- junctions without connections (roads meet there but nothing may turn);
- dead ends (a car that reaches one can only stand);
- speed limits, for the expert's pace.

Each finding has a level: ``error`` (the testbed cannot drive on it),
``warning`` (it drives, with something missing) or ``ok``."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path

from ..core.errors import ConfigError
from .network import EGO_VCLASS, RoadNetwork
from .signals import stuck_signals

LEVELS = ("ok", "warning", "error")
NAMED = 5
"""ids named in a finding at most"""


@dataclass(frozen=True)
class Finding:
    level: str
    """ok, warning or error"""
    part: str
    """which need: drivable, connectivity, sidewalks, crossings, signals, connections, dead_ends, speeds"""
    message: str
    count: int | None = None


def _ids(items: list[str]) -> str:
    head = ", ".join(items[:NAMED])
    return head + (f" and {len(items) - NAMED} more" if len(items) > NAMED else "")


def check_network(net_path: str | Path) -> list[Finding]:
    """The findings of one network file (``ConfigError`` where the file is missing or not a SUMO network)."""
    net = RoadNetwork(net_path)  # raises ConfigError naming the file
    sn = net.net
    out: list[Finding] = []
    drivable = net.drivable_edges
    car_len = sum(net.edge(e).getLength() * sum(1 for la in net.edge(e).getLanes() if la.allows(EGO_VCLASS))
                  for e in drivable)
    if not drivable:
        out.append(Finding("error", "drivable", "no edge a passenger car may use: the ego cannot drive here", 0))
        return out
    out.append(Finding("ok", "drivable", f"{len(drivable)} edges a passenger car may use, "
                                         f"{car_len / 1000.0:.1f} km of car lanes", len(drivable)))

    comps = net.car_components
    main = comps[0]
    if len(main) < 2:
        out.append(Finding("error", "connectivity", "no two drivable edges are connected for a passenger car: "
                                                    "no route can be drawn", len(comps)))
    elif len(comps) > 1:
        rest = sorted(e for c in comps[1:] for e in c)
        out.append(Finding("warning", "connectivity",
                           f"{len(comps)} parts a car cannot drive between; routes and background trips use the "
                           f"largest ({len(main)} of {len(drivable)} edges); left out: {_ids(rest)}", len(comps)))
    else:
        out.append(Finding("ok", "connectivity", "every drivable edge reaches every other", 1))

    walk = net.dedicated_sidewalk_edges
    if walk:
        out.append(Finding("ok", "sidewalks", f"{len(walk)} edges with a sidewalk", len(walk)))
    else:
        out.append(Finding("warning", "sidewalks", "no sidewalk (a lane only pedestrians may use): a route on "
                                                   "it has no walkers (netconvert --sidewalks.guess adds them)", 0))
    crossings = [e.getID() for e in sn.getEdges(withInternal=True) if e.getFunction() == "crossing"]
    if crossings:
        out.append(Finding("ok", "crossings", f"{len(crossings)} pedestrian crossings", len(crossings)))
    elif walk:
        out.append(Finding("warning", "crossings", "sidewalks but no crossings: a route on it has no walkers "
                                                   "(netconvert --crossings.guess adds them)", 0))

    import sumolib  # lazy: loads sumolib

    tls = sumolib.net.readNet(str(net_path), withPrograms=True).getTrafficLights()  # programs: a second read
    programmed = [t for t in tls if t.getPrograms()]
    controlled = {c[0].getEdge().getToNode().getID() for t in programmed for c in t.getConnections()}
    unprogrammed = sorted(n.getID() for n in sn.getNodes()
                          if n.getType().startswith("traffic_light") and n.getID() not in controlled
                          and n.getConnections())
    if unprogrammed:
        out.append(Finding("error", "signals", f"junctions of type traffic_light without a program: "
                                               f"{_ids(unprogrammed)}", len(unprogrammed)))
    stuck = [x.why() for x in stuck_signals(net_path)]
    if stuck:
        out.append(Finding("warning", "signals", f"signals that hold links red for ever or for minutes (the program "
                                                 f"SUMO runs, its last): {'; '.join(stuck[:NAMED])}"
                                                 f"{' ...' if len(stuck) > NAMED else ''}; the world runs the "
                                                 f"program `netconvert --tls.rebuild` builds for each instead "
                                                 f"(`[world] user_net_rebuild_stuck_signals`; off, vehicles there "
                                                 f"wait until their routes time out)", len(stuck)))
    if programmed:
        out.append(Finding("ok", "signals", f"{len(programmed)} traffic-light programs", len(programmed)))
    else:
        out.append(Finding("warning", "signals", "no traffic-light program: the red-light rules never apply", 0))

    dead_junctions = []
    for node in sn.getNodes():
        if node.getType() in ("dead_end", "internal") or not node.getIncoming() or not node.getOutgoing():
            continue
        cars_in = [e for e in node.getIncoming() if e.getID() in net.car_successors]
        if cars_in and not node.getConnections():
            dead_junctions.append(node.getID())
    if dead_junctions:
        out.append(Finding("warning", "connections", f"junctions where roads meet but no connection leads on: "
                                                     f"{_ids(sorted(dead_junctions))}", len(dead_junctions)))
    else:
        out.append(Finding("ok", "connections", "every junction where roads meet has connections", 0))

    dead_ends = sorted(e for e, nxt in net.car_successors.items() if not nxt)
    if dead_ends:
        out.append(Finding("warning", "dead_ends", f"{len(dead_ends)} drivable edges a car cannot leave (dead "
                                                   f"ends): {_ids(dead_ends)}", len(dead_ends)))
    else:
        out.append(Finding("ok", "dead_ends", "no dead end", 0))

    speeds = sorted({round(net.edge(e).getSpeed() * 3.6) for e in drivable})
    out.append(Finding("ok", "speeds", f"speed limits {speeds[0]}-{speeds[-1]} km/h", len(speeds)))
    return out


def worst(findings: list[Finding]) -> str:
    return max((f.level for f in findings), key=LEVELS.index, default="ok")


def report(net_path: str | Path, findings: list[Finding]) -> str:
    lines = [f"{net_path}:"]
    lines += [f"  {f.level:<8} {f.part:<13} {f.message}" for f in findings]
    n_err = sum(f.level == "error" for f in findings)
    n_warn = sum(f.level == "warning" for f in findings)
    lines.append(f"  {'usable' if not n_err else 'NOT usable'}: {n_err} error(s), {n_warn} warning(s)")
    return "\n".join(lines)


def as_json(net_path: str | Path, findings: list[Finding]) -> dict:
    return {"net": str(net_path), "level": worst(findings), "findings": [asdict(f) for f in findings]}


__all__ = ["ConfigError", "Finding", "as_json", "check_network", "report", "worst"]
