"""Background drivers brake for the ego's body.

SUMO's drivers see another vehicle only through SUMO's lane model: a leader on
their lane, or a foe registered on a conflicting junction link. The ego is
placed with moveToXY wherever the plant puts it, so when it stands half off
its lane, diagonally inside a junction or across a lane it does not occupy in
SUMO's model, the traffic on that lane drives into it (``--collision.action
warn`` keeps both going). In the traces of results/network 186 of 276 contacts
were such: a background car or bike running into an ego that stood still.

A real driver brakes for a car across its path. Each step, for every SUMO
vehicle and bicycle near the ego, this projects the path it is about to sweep
(an arc of its current curvature from its front bumper, over the distance it
needs to stop plus a reaction time) and, when the ego's box lies on that path,
caps the vehicle's speed at what lets it stop short of the ego
(``vehicle.setSpeed``); once the path is clear, control goes back to SUMO's
car-following (``setSpeed(-1)``). It is a brake only: a capped vehicle never
goes faster than SUMO would drive it, and a vehicle the ego cuts in front of
too late still hits it (it brakes at most at ``brake_mps2``); the settings are ``world.settings.YieldSettings``).

Pedestrians do the same on foot: one about to walk into the ego's box
(within a second of walking) stops (``person.setSpeed(0)``) and walks on at
its own speed once its way is clear. It never walks through the ego: a
person cannot step around a car in SUMO's pedestrian model, so one that has
waited ``walker_remove_s`` is removed from the simulation, as CARLA removes
stuck actors. A walker in a contact (world.contact) is held the same way for
the contact's stop time. Scripted event actors are moved by moveToXY and are
left alone: their danger is the ego's to avoid.
"""

from __future__ import annotations

import math

import numpy as np

from .geometry import wrap_angle
from .observation import BICYCLE, PEDESTRIAN, VEHICLE, Actor
from .settings import YieldSettings

class EgoYield:
    """Caps SUMO vehicles' speed while the ego's box is on their path."""

    def __init__(self, sim, settings: YieldSettings = YieldSettings()):
        self.sim = sim
        self.cfg = settings
        """the drivers' and walkers' settings (world.settings.YieldSettings)"""
        self._prev_yaw: dict[str, float] = {}
        self.capped: dict[str, float] = {}
        """vehicle id -> the speed cap set on the last step [m/s]"""
        self.held: dict[str, tuple[float, float]] = {}
        """person id -> (its walking speed to give back [m/s], since when it waits [s])"""
        self.removed: list[tuple[float, str]] = []
        """(t, person id) of the walkers removed after waiting walker_remove_s"""

    def update(self, actors: list[Actor], ego_xy: tuple[float, float], ego_yaw: float, ego_length: float,
               ego_width: float, step_s: float, skip: set[str] = frozenset(), t: float = 0.0,
               hold: set[str] = frozenset()) -> None:
        """``skip``: actors left alone (scripted ones, vehicles a contact holds);
        ``hold``: walkers to keep standing whatever their way (a contact's stop time)."""
        walkers = [a for a in actors if a.cls == PEDESTRIAN and a.id not in skip]
        if walkers or self.held:
            self._hold_walkers(walkers, ego_xy, ego_yaw, ego_length, ego_width, t, hold)
        movers = [a for a in actors if a.cls in (VEHICLE, BICYCLE) and a.id not in skip]
        caps = self.caps(movers, ego_xy, ego_yaw, ego_length, ego_width, step_s)
        veh = self.sim.vehicle
        for vid, cap in caps.items():
            try:
                veh.setSpeed(vid, cap)
            except self.sim.TraCIException:
                pass  # it left the simulation on the last step
        for vid in [v for v in self.capped if v not in caps and v not in skip]:
            try:
                veh.setSpeed(vid, -1.0)  # back to SUMO's own driving
            except self.sim.TraCIException:
                pass  # it has left the simulation
        self.capped = caps
        present = {a.id for a in movers}
        self._prev_yaw = {k: v for k, v in self._prev_yaw.items() if k in present}

    def _hold_walkers(self, walkers: list[Actor], ego_xy, ego_yaw, ego_length, ego_width, t: float,
                      hold: set[str] = frozenset()) -> None:
        blocked = set(self.blocked_walkers(walkers, ego_xy, ego_yaw, ego_length, ego_width, self.cfg)) | set(hold)
        person = self.sim.person
        for a in walkers:
            if a.id in blocked and a.id not in self.held:
                try:
                    self.held[a.id] = (person.getMaxSpeed(a.id), t)
                    person.setSpeed(a.id, 0.0)
                except self.sim.TraCIException:
                    self.held.pop(a.id, None)
        for pid, (speed, since) in list(self.held.items()):
            if pid in blocked:
                if t - since >= self.cfg.walker_remove_s:  # stuck for long: removed, never walked through the ego
                    del self.held[pid]
                    try:
                        person.remove(pid)
                        self.removed.append((round(t, 3), pid))
                    except self.sim.TraCIException:
                        pass  # it has arrived
                continue
            del self.held[pid]
            try:
                person.setSpeed(pid, speed)  # its own walking speed again
            except self.sim.TraCIException:
                pass  # it has arrived

    @staticmethod
    def blocked_walkers(walkers: list[Actor], ego_xy, ego_yaw, ego_length, ego_width,
                        settings: YieldSettings = YieldSettings()) -> list[str]:
        """The pedestrians about to walk into the ego's box (or standing held in front of it)."""
        if not walkers:
            return []
        ex, ey = ego_xy
        c, sn = math.cos(ego_yaw), math.sin(ego_yaw)
        out = []
        for a in walkers:
            reach = a.length / 2.0 + settings.walker_gap_m + max(a.speed, 0.0) * settings.walker_lookahead_s
            s = np.linspace(0.0, reach, 8)
            px, py = a.x + s * math.cos(a.yaw), a.y + s * math.sin(a.yaw)
            lx = (px - ex) * c + (py - ey) * sn
            ly = -(px - ex) * sn + (py - ey) * c
            d = np.hypot(np.maximum(np.abs(lx) - ego_length / 2.0, 0.0), np.maximum(np.abs(ly) - ego_width / 2.0, 0.0))
            # in the way: its walk reaches the box; a walker already touching it may still walk away from it
            if (d[1:] <= a.width / 2.0).any() and not (d[0] <= a.width / 2.0 and d[-1] > d[0] + 1e-6):
                out.append(a.id)
        return out

    def caps(self, movers: list[Actor], ego_xy: tuple[float, float], ego_yaw: float, ego_length: float,
             ego_width: float, step_s: float) -> dict[str, float]:
        """Speed caps [m/s] of the vehicles whose path the ego's box is on
        (pure function of the actors, the ego box and the yaw history)."""
        if not movers:
            return {}
        cfg = self.cfg
        n = len(movers)
        x = np.array([a.x for a in movers])
        y = np.array([a.y for a in movers])
        yaw = np.array([a.yaw for a in movers])
        v = np.maximum(np.array([a.speed for a in movers]), 0.0)
        length = np.array([a.length for a in movers])
        width = np.array([a.width for a in movers])
        prev = np.array([self._prev_yaw.get(a.id, a.yaw) for a in movers])
        for a in movers:
            self._prev_yaw[a.id] = a.yaw
        rate = wrap_angle(yaw - prev) / step_s
        k = np.clip(rate / np.maximum(v, 1.0), -cfg.max_curvature, cfg.max_curvature)
        reach = v * cfg.reaction_s + v * v / (2.0 * cfg.brake_mps2) + cfg.stop_gap_m + 1.0  # [m] ahead of the front bumper
        # near enough to matter at all: the ego's far corner within reach of the front bumper
        ex, ey = ego_xy
        near = np.hypot(x - ex, y - ey) <= reach + length / 2.0 + math.hypot(ego_length, ego_width) / 2.0 + 1.0
        if not near.any():
            return {}
        fx = x + np.cos(yaw) * length / 2.0
        fy = y + np.sin(yaw) * length / 2.0
        s = reach[:, None] * np.linspace(0.0, 1.0, cfg.samples)[None, :]  # (n, samples) arc length
        ks = k[:, None] * s
        small = np.abs(k[:, None]) < 1e-6
        safe_k = np.where(small, 1.0, k[:, None])
        px = fx[:, None] + np.where(small, s * np.cos(yaw)[:, None],
                                    (np.sin(yaw[:, None] + ks) - np.sin(yaw)[:, None]) / safe_k)
        py = fy[:, None] + np.where(small, s * np.sin(yaw)[:, None],
                                    (np.cos(yaw)[:, None] - np.cos(yaw[:, None] + ks)) / safe_k)
        # distance of each path point to the ego's box, in the ego's frame
        c, sn = math.cos(ego_yaw), math.sin(ego_yaw)
        lx = (px - ex) * c + (py - ey) * sn
        ly = -(px - ex) * sn + (py - ey) * c
        dx = np.maximum(np.abs(lx) - ego_length / 2.0, 0.0)
        dy = np.maximum(np.abs(ly) - ego_width / 2.0, 0.0)
        hit = (np.hypot(dx, dy) <= width[:, None] / 2.0 + cfg.lateral_margin_m) & near[:, None]
        out: dict[str, float] = {}
        for i in np.flatnonzero(hit.any(axis=1)):
            free = float(s[i, int(np.argmax(hit[i]))])  # path length to the first point on the ego
            out[movers[i].id] = float(math.sqrt(2.0 * cfg.brake_mps2 * max(0.0, free - cfg.stop_gap_m)))
        return out
