"""An independent contact audit from SUMO's own floating-car data (FCD).

The monitor scores contacts from the world's observation; this module reads
what SUMO itself wrote (``--fcd-output``, see ``episode.fcd_args``) and finds
every contact of the ego again, from nothing but that file:

* each road user's box per time step: SUMO writes a vehicle's x, y at its
  FRONT-BUMPER centre and a person's at its centre, the angle in navigational
  degrees (0 = north, clockwise); FCD carries no sizes, so they come from
  the vehicle types (``world.traffic``: car, van, bike, walker; the ego's from
  ``VehicleParams``), SUMO's defaults for any other type;
* a contact is an episode of consecutive time steps during which the ego's
  oriented box overlaps another road user's box (separating-axis test,
  ``world.geometry.overlap_depths``);
* a pass-through is a contact during which the ego travels more than
  ``PASS_THROUGH_M`` (its box centre's path, summed over the overlapping
  steps): it drove through the other party rather than touching and stopping.

Times are SUMO's: a timestep's time is the start of the step whose result
it shows (the world's ``t`` after that step is one step later, e.g. a
record's infraction at t = 54.25 s is the FCD's timestep 54.20).

The file is read as a stream (``xml.etree.ElementTree.iterparse``, one time
step in memory at a time), plain or gzip-compressed (a name ending in .gz).
A file that ends early (a crashed run) is audited up to where it breaks and
says so: ``complete`` is False and ``error`` holds the parser's message.
"""

from __future__ import annotations

import gzip
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..core.vehicle import VehicleParams
from ..world.geometry import boxes_corners, overlap_depths
from ..world.traffic import PEDESTRIAN_TYPE, VEHICLE_TYPES

EGO_ID = "ego"
PASS_THROUGH_M = 1.5
"""a contact during which the ego travels more than this [m] is a pass-through"""
DEPTH_EPS_M = 1e-6
"""boxes overlap when one penetrates the other by more than this [m] (touching edges do not count)"""

VEHICLE, BICYCLE, PEDESTRIAN = "vehicle", "bicycle", "pedestrian"

#: SUMO's own defaults (length, width) [m] for types this project does not define
_SUMO_DEFAULTS = {"DEFAULT_VEHTYPE": (5.0, 1.8), "DEFAULT_BIKETYPE": (1.6, 0.65), "DEFAULT_PEDTYPE": (0.215, 0.478)}


def default_sizes(ego: VehicleParams = VehicleParams()) -> dict[str, tuple[float, float]]:
    """Vehicle type id -> (length, width) [m]: the project's types, the ego's
    from ``ego``, SUMO's defaults for the base types."""
    sizes = dict(_SUMO_DEFAULTS)
    for tid, (base, attrs) in VEHICLE_TYPES.items():
        b = _SUMO_DEFAULTS.get(base, (5.0, 1.8))
        sizes[tid] = (float(attrs.get("length", b[0])), float(attrs.get("width", b[1])))
    pid, base, attrs = PEDESTRIAN_TYPE
    sizes[pid] = (float(attrs["length"]), float(attrs["width"]))
    sizes["ego"] = (float(ego.length_m), float(ego.width_m))
    return sizes


def actor_class(tag: str, vtype: str) -> str:
    """pedestrian (a person), bicycle (a bike type) or vehicle."""
    if tag == "person":
        return PEDESTRIAN
    t = vtype.lower()
    if "bike" in t or "bicycle" in t or "cycl" in t:
        return BICYCLE
    return VEHICLE


@dataclass
class _Open:
    """A contact in progress."""

    actor: str
    cls: str
    vtype: str
    start_t: float
    end_t: float
    last_xy: tuple[float, float]
    travel_m: float = 0.0
    steps: int = 1
    max_depth_m: float = 0.0
    ego_speed_max: float = 0.0
    actor_speed_max: float = 0.0
    ego_lane: str = ""
    actor_lane: str = ""

    def as_dict(self) -> dict:
        return {"actor": self.actor, "class": self.cls, "type": self.vtype, "start_t": round(self.start_t, 3),
                "end_t": round(self.end_t, 3), "steps": self.steps, "ego_travel_m": round(self.travel_m, 3),
                "max_depth_m": round(self.max_depth_m, 3), "ego_speed_max_mps": round(self.ego_speed_max, 3),
                "actor_speed_max_mps": round(self.actor_speed_max, 3), "ego_lane": self.ego_lane,
                "actor_lane": self.actor_lane, "pass_through": self.travel_m > PASS_THROUGH_M}


@dataclass
class _Auditor:
    sizes: dict[str, tuple[float, float]]
    ego_id: str = EGO_ID
    steps: int = 0
    ego_steps: int = 0
    first_t: float | None = None
    last_t: float | None = None
    seen: set = field(default_factory=set)
    open: dict[str, _Open] = field(default_factory=dict)
    done: list[_Open] = field(default_factory=list)

    def size(self, vtype: str, tag: str) -> tuple[float, float]:
        s = self.sizes.get(vtype)
        if s is None:
            s = self.sizes["DEFAULT_PEDTYPE" if tag == "person" else "DEFAULT_VEHTYPE"]
        return s

    def step(self, t: float, rows: list[tuple[str, str, float, float, float, str, float, str]]) -> None:
        """One time step: rows of (tag, id, x, y, angle, type, speed, lane or edge)."""
        self.steps += 1
        if self.first_t is None:
            self.first_t = t
        self.last_t = t
        ego = next((r for r in rows if r[0] == "vehicle" and r[1] == self.ego_id), None)
        hits: dict[str, tuple[float, tuple]] = {}
        if ego is not None:
            self.ego_steps += 1
            others = [r for r in rows if not (r[0] == "vehicle" and r[1] == self.ego_id)]
            self.seen.update(r[1] for r in others)
            ex, ey, eyaw, (el, ew) = *self._centre(ego), self.size(ego[5], "vehicle")
            if others:
                sz = np.array([self.size(r[5], r[0]) for r in others])
                cen = np.array([self._centre(r) for r in others])
                reach = 0.5 * (math.hypot(el, ew) + np.hypot(sz[:, 0], sz[:, 1]))
                near = np.flatnonzero(np.hypot(cen[:, 0] - ex, cen[:, 1] - ey) <= reach + 1e-6)
                if len(near):
                    a = boxes_corners(ex, ey, eyaw, el, ew)[0]
                    bs = boxes_corners(cen[near, 0], cen[near, 1], cen[near, 2], sz[near, 0], sz[near, 1])
                    depth = overlap_depths(a, bs)
                    for k, d in zip(near, depth):
                        if d > DEPTH_EPS_M:
                            hits[others[k][1]] = (float(d), others[k])
        for aid in [a for a in self.open if a not in hits]:  # the overlap ended (or the actor left)
            self.done.append(self.open.pop(aid))
        for aid, (depth, r) in hits.items():
            c = self.open.get(aid)
            if c is None:
                c = self.open[aid] = _Open(aid, actor_class(r[0], r[5]), r[5], t, t, (ex, ey),
                                           ego_lane=ego[7], actor_lane=r[7])
            else:
                c.travel_m += math.hypot(ex - c.last_xy[0], ey - c.last_xy[1])
                c.last_xy = (ex, ey)
                c.end_t = t
                c.steps += 1
            c.max_depth_m = max(c.max_depth_m, depth)
            c.ego_speed_max = max(c.ego_speed_max, ego[6])
            c.actor_speed_max = max(c.actor_speed_max, r[6])

    def _centre(self, r) -> tuple[float, float, float]:
        tag, _, x, y, angle, vtype = r[:6]
        yaw = math.radians(90.0 - angle)
        if tag == "person":
            return x, y, yaw
        half = 0.5 * self.size(vtype, tag)[0]
        return x - half * math.cos(yaw), y - half * math.sin(yaw), yaw

    def result(self) -> list[dict]:
        contacts = sorted(self.done + list(self.open.values()), key=lambda c: (c.start_t, c.actor))
        return [c.as_dict() for c in contacts]


def _open_stream(path: Path):
    path = Path(path)
    return gzip.open(path, "rb") if path.name.endswith(".gz") else open(path, "rb")


def audit_fcd(path: str | Path, sizes: dict[str, tuple[float, float]] | None = None, ego_id: str = EGO_ID,
              ego: VehicleParams = VehicleParams()) -> dict:
    """Every contact of the ego in the FCD file ``path`` (plain or .gz).

    Returns {"path", "complete", "error", "steps", "first_t", "last_t",
    "ego_steps", "actors", "contacts": [{actor, class, type, start_t, end_t,
    steps, ego_travel_m, max_depth_m, ego_speed_max_mps, actor_speed_max_mps,
    ego_lane, actor_lane (SUMO's lane, a person's edge, at the start),
    pass_through}, ...], "contacts_by_class", "pass_throughs"}.
    ``sizes`` (type id -> (length, width) [m]) adds to or overrides
    ``default_sizes(ego)``. A file that is not a whole FCD document is
    audited up to where it breaks: complete False, error its reason."""
    aud = _Auditor({**default_sizes(ego), **(sizes or {})}, ego_id)
    complete, error = False, None
    rows: list[tuple] = []
    t = None
    root = root_tag = None
    try:
        with _open_stream(path) as fh:
            for event, elem in ET.iterparse(fh, events=("start", "end")):
                tag = elem.tag
                if event == "start":
                    if root is None:
                        root, root_tag = elem, tag
                        if tag != "fcd-export":
                            raise ValueError(f"not an FCD file (root element <{tag}>)")
                    elif tag == "timestep":
                        t = float(elem.get("time"))
                        rows = []
                    continue
                if tag in ("vehicle", "person") and t is not None:
                    g = elem.get
                    rows.append((tag, g("id"), float(g("x", "nan")), float(g("y", "nan")), float(g("angle", "0")),
                                 g("type", ""), float(g("speed", "0")), g("lane") or g("edge") or ""))
                elif tag == "timestep":
                    aud.step(t, [r for r in rows if math.isfinite(r[2]) and math.isfinite(r[3])])
                    t = None
                    root.clear()  # one time step in memory at a time
                elif elem is root:
                    complete = True
                    elem.clear()
    except (ET.ParseError, EOFError, OSError, ValueError, gzip.BadGzipFile) as exc:
        error = f"{type(exc).__name__}: {exc}"
    if root_tag is None and error is None:
        error = "empty file"
    contacts = aud.result()
    by_class: dict[str, int] = {}
    for c in contacts:
        by_class[c["class"]] = by_class.get(c["class"], 0) + 1
    return {"path": str(path), "complete": complete and error is None, "error": error, "steps": aud.steps,
            "first_t": aud.first_t, "last_t": aud.last_t, "ego_steps": aud.ego_steps, "actors": len(aud.seen),
            "contacts": contacts, "contacts_by_class": by_class,
            "pass_throughs": sum(1 for c in contacts if c["pass_through"])}


def format_audit(res: dict) -> str:
    """A few human-readable lines of one audit."""
    head = (f"{res['path']}: {'complete' if res['complete'] else 'INCOMPLETE (' + str(res['error']) + ')'}, "
            f"{res['steps']} steps, t {res['first_t']}..{res['last_t']} s, {res['actors']} other road users, "
            f"{len(res['contacts'])} contacts, {res['pass_throughs']} pass-throughs")
    lines = [head]
    for c in res["contacts"]:
        lines.append(f"  {c['start_t']:>8.2f}-{c['end_t']:<8.2f} {c['class']:<10} {c['actor']:<16} "
                     f"ego travel {c['ego_travel_m']:6.2f} m  depth {c['max_depth_m']:5.2f} m"
                     f"{'  PASS-THROUGH' if c['pass_through'] else ''}")
    return "\n".join(lines)
