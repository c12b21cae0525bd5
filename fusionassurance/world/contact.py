"""Contacts with consequences.

SUMO runs with ``--collision.action warn``: left alone, nothing would
respond to a contact and the ego and SUMO's road users would drive through
each other. This module gives a contact its physical consequence, as a
crash in CARLA has:

- **No pass-through for the ego.** Before the plant's new pose is pushed
  into SUMO it is checked against the boxes of every road user near the ego
  and the static obstacles (buildings, parked vehicles). A move that starts
  a contact is cut at the moment of touching (the boxes overlap by at most
  ``touch_m``, so the scorer sees the contact); a move while in contact is
  allowed only if it separates the two, by at least half the distance moved
  (``separate_ratio``), so the ego cannot push on or scrape along.
- **Both parties at rest.** On contact the ego stops (speed, yaw rate and
  lateral speed zero) and stands for ``stop_s``; the other party stands as
  long: a SUMO vehicle or bicycle is stopped at once (speed mode 0, speed 0),
  a pedestrian stops walking (world.yielding holds it), a scripted event actor stops on its path. SUMO
  stops its own colliding vehicles for the same time (``--collision.stoptime``).
- **Then on, once it is clear.** After ``stop_s`` the other party goes on as
  soon as its own forward motion does not deepen the overlap (a car that was
  hit from behind drives off, a crossing car hit in its side slides clear;
  one that drove into the ego waits until the ego has moved away), and is
  stopped again if it presses deeper. Static obstacles never move.

The scorer (evaluation) finds collisions on its own, from the boxes; this
module only makes them physical. Its settings are
``world.settings.ContactSettings``."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import geometry
from .observation import PEDESTRIAN, STATIC, Actor
from .settings import ContactSettings

EPS = 1e-6


def near_mask(boxes: list[np.ndarray], obstacles: list[Actor]) -> np.ndarray:
    """Which obstacles can overlap any of the ego's ``boxes`` ((4, 2) corners each; a move's start and end):
    those whose bounding circle reaches the circle around all the boxes. An obstacle left out overlaps none of
    them (its overlap depth is 0), so testing only the others gives the same contacts, for a fraction of the
    cost (most road users are far from the ego)."""
    if not obstacles:
        return np.zeros(0, dtype=bool)
    pts = np.concatenate(boxes)
    centre = pts.mean(axis=0)
    reach = float(np.sqrt(((pts - centre) ** 2).sum(axis=1).max()))
    dims = np.array([(a.x, a.y, a.length, a.width) for a in obstacles], dtype=np.float64)
    d = np.hypot(dims[:, 0] - centre[0], dims[:, 1] - centre[1])
    return d <= reach + 0.5 * np.hypot(dims[:, 2], dims[:, 3]) + 1e-3


@dataclass
class Hold:
    """A road user stopped by a contact."""

    until: float
    """simulation time [s] before which it stands whatever happens"""
    kind: str
    """'vehicle' (SUMO vehicle or bicycle), 'person' or 'scripted'"""
    speed_mode: int = -1
    """the SUMO speed mode to give back (vehicles)"""


@dataclass
class ContactPhysics:
    """The contact state of one world. ``sim`` is libsumo (or traci)."""

    sim: object
    stop_s: float
    cfg: ContactSettings = field(default_factory=ContactSettings)
    """how deep a move is cut, how released vehicles leave (world.settings.ContactSettings)"""
    holds: dict[str, Hold] = field(default_factory=dict)
    ego_until: float = -math.inf
    """the ego stands until this time [s]"""
    log: list[dict] = field(default_factory=list)
    """one entry per contact the world responded to: t, actor id and class, who moved into whom"""
    ego_id: str = "ego"
    leaving: dict[str, tuple[int, float]] = field(default_factory=dict)
    """vehicle id -> (speed mode to give back, until when) of the released vehicles being driven off the ego"""
    _touching: dict[str, float] = field(default_factory=dict)
    """actor id -> overlap depth with the ego after the last step [m]"""

    # ---------------------------------------------------------------- ego
    def ego_held(self, t: float) -> bool:
        return t < self.ego_until - EPS

    def constrain_ego(self, t: float, box_prev: np.ndarray, box_new: np.ndarray, obstacles: list[Actor]
                      ) -> tuple[float, list[Actor]]:
        """How much of the move box_prev -> box_new the ego may make, as a
        fraction in [0, 1] (1: all of it; 0: it stays), and the obstacles it
        touches by the end of that fraction for the first time (new contacts)."""
        obstacles = [a for a, m in zip(obstacles, near_mask([box_prev, box_new], obstacles)) if m]
        if not obstacles:
            return 1.0, []
        corners = geometry.boxes_corners([a.x for a in obstacles], [a.y for a in obstacles],
                                         [a.yaw for a in obstacles], [a.length for a in obstacles],
                                         [a.width for a in obstacles])
        d0 = geometry.overlap_depths(box_prev, corners)
        d1 = geometry.overlap_depths(box_new, corners)
        disp = float(np.hypot(*(box_new.mean(0) - box_prev.mean(0))))
        in_contact = d0 > EPS
        bad_old = in_contact & (d1 > EPS) & (d1 > d0 - self.cfg.separate_ratio * disp + EPS)
        if bad_old.any():
            return 0.0, []  # it would push on into (or along) a contact: it stays where it is
        new = (~in_contact) & (d1 > self.cfg.touch_m)
        touched = (~in_contact) & (d1 > EPS)
        if not new.any():
            return 1.0, [obstacles[i] for i in np.flatnonzero(touched)]
        # cut the move where the deepest new overlap is touch_m (bisection on the straight-line move)
        lo, hi = 0.0, 1.0
        sub = corners[new]
        for _ in range(12):
            mid = 0.5 * (lo + hi)
            if geometry.overlap_depths(box_prev + mid * (box_new - box_prev), sub).max() > self.cfg.touch_m:
                hi = mid
            else:
                lo = mid
        frac = lo if geometry.overlap_depths(box_prev + lo * (box_new - box_prev), sub).max() > EPS else hi
        d = geometry.overlap_depths(box_prev + frac * (box_new - box_prev), corners)
        return frac, [obstacles[i] for i in np.flatnonzero((~in_contact) & (d > EPS))]

    # ------------------------------------------------------------ actors
    def respond(self, t: float, ego_box: np.ndarray, actors: list[Actor], statics: list[Actor],
                scripted: set[str], by_ego: set[str] = frozenset()) -> list[str]:
        """After a SUMO step: start a hold for every new contact (both
        parties), keep holding the parties still pressed into the ego, and
        let the others go. Returns the ids of the new contacts."""
        everything = actors + statics
        depth = np.zeros(len(everything))
        near = np.flatnonzero(near_mask([ego_box], everything))
        if len(near):
            sub = [everything[i] for i in near]
            depth[near] = geometry.overlap_depths(ego_box, geometry.boxes_corners(
                [a.x for a in sub], [a.y for a in sub], [a.yaw for a in sub], [a.length for a in sub],
                [a.width for a in sub]))
        touching = {everything[i].id: i for i in np.flatnonzero(depth > EPS)}
        new = [aid for aid in touching if aid not in self._touching]
        for aid in new:
            a = everything[touching[aid]]
            self.log.append({"t": round(t, 3), "actor_id": aid, "actor_class": a.cls,
                             "moved_in": "ego" if aid in by_ego else "actor"})
            self.ego_until = max(self.ego_until, t + self.stop_s)
            if a.cls != STATIC and aid not in self.holds:
                self._hold(aid, a, t, scripted)
            elif aid in self.holds:
                self.holds[aid].until = max(self.holds[aid].until, t + self.stop_s)
        # a party let go that presses deeper into the ego is stopped again (the same contact)
        for aid, i in touching.items():
            a = everything[i]
            if (aid not in new and aid not in self.holds and a.cls != STATIC
                    and depth[i] > self._touching.get(aid, 0.0) + self.cfg.press_m):
                self._hold(aid, a, t, scripted, 0.0)
        self._touching = {aid: float(depth[i]) for aid, i in touching.items()}
        by_id = {a.id: a for a in actors}
        self._drive_off(t, ego_box, by_id)
        # release the held ones whose time is up and whose next motion does not press further into the ego
        for aid, h in list(self.holds.items()):
            if t < h.until - EPS:
                continue
            a = by_id.get(aid)
            if a is not None and aid in touching:
                c, s = math.cos(a.yaw), math.sin(a.yaw)
                ahead = geometry.box_corners(a.x + self.cfg.probe_m * c, a.y + self.cfg.probe_m * s, a.yaw, a.length, a.width)
                if geometry.overlap_depths(ego_box, ahead[None])[0] > depth[touching[aid]] + EPS:
                    continue  # going on would press further into the ego: it waits
            self._release(aid, h, t, pressed=a is not None and aid in touching)
        return new

    def _drive_off(self, t: float, ego_box: np.ndarray, by_id: dict[str, Actor]) -> None:
        """Hand the vehicles being driven off the ego back to SUMO once clear of it (or after leave_max_s)."""
        for aid, (mode, until) in list(self.leaving.items()):
            a = by_id.get(aid)
            clear = a is None or geometry.overlap_depths(
                ego_box, geometry.box_corners(a.x, a.y, a.yaw, a.length + 2 * self.cfg.clear_m, a.width + 2 * self.cfg.clear_m)[None])[0] <= 0
            if clear or t >= until - EPS:
                del self.leaving[aid]
                try:
                    self.sim.vehicle.setSpeed(aid, -1.0)
                    self.sim.vehicle.setSpeedMode(aid, mode)
                except self.sim.TraCIException:
                    pass  # it has left

    def frozen(self) -> set[str]:
        """Scripted actors that stand this step."""
        return {aid for aid, h in self.holds.items() if h.kind == "scripted"}

    def touching_ids(self) -> set[str]:
        """The road users overlapping the ego after the last step: this
        module decides whether they may move (world.yielding leaves them)."""
        return set(self._touching)

    def held_ids(self, kind: str | None = None) -> set[str]:
        """The parties this module controls now (of one kind); vehicles include those being driven off the ego."""
        out = {aid for aid, h in self.holds.items() if kind is None or h.kind == kind}
        return out | set(self.leaving) if kind in (None, "vehicle") else out

    def _hold(self, aid: str, a: Actor, t: float, scripted: set[str], stop_s: float | None = None) -> None:
        sim = self.sim
        until = t + (self.stop_s if stop_s is None else stop_s)
        if aid in scripted:
            self.holds[aid] = Hold(until, "scripted")
            return
        try:
            if a.cls == PEDESTRIAN:  # world.yielding stops it (one owner of a walker's speed): see world.step
                self.holds[aid] = Hold(until, "person", -1)
            else:
                mode = int(sim.vehicle.getSpeedMode(aid))
                sim.vehicle.setSpeedMode(aid, 0)  # stop at once, whatever its deceleration limits:
                sim.vehicle.setPreviousSpeed(aid, 0.0)  # (setSpeed alone still brakes at most at emergencyDecel)
                sim.vehicle.setSpeed(aid, 0.0)
                self.holds[aid] = Hold(until, "vehicle", mode)
        except sim.TraCIException:
            pass  # it left the simulation

    def _release(self, aid: str, h: Hold, t: float = 0.0, pressed: bool = False) -> None:
        """Give a held party back. A SUMO vehicle still touching the ego whose
        lane model has the ego as its leader (moveToXY maps the ego onto lanes
        by its front bumper, so SUMO can see it ahead of a car it stands
        behind) would wait for the ego for ever, while the ego cannot move
        into it: it is driven off the ego at leave_mps until clear."""
        del self.holds[aid]
        sim = self.sim
        mode = h.speed_mode if h.speed_mode >= 0 else 31
        try:
            if h.kind == "vehicle":
                leader = sim.vehicle.getLeader(aid, 5.0) if pressed else None
                if leader and leader[0] == self.ego_id:
                    sim.vehicle.setSpeed(aid, self.cfg.leave_mps)  # speed mode 0 still: its lane model would not let it go
                    self.leaving[aid] = (mode, t + self.cfg.leave_max_s)
                    return
                sim.vehicle.setSpeed(aid, -1.0)
                sim.vehicle.setSpeedMode(aid, mode)
        except sim.TraCIException:
            pass  # it has left
