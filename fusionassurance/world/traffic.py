"""Background traffic: cars, vans, cyclists and pedestrians on random
routes, scaled by the route's density and topped up so the density holds
for the whole route. All randomness comes from one seeded generator.

Two demand models:
- ``town`` (the handcrafted towns, world revision 3): trips between any two
  edges the class may use, starts weighted by length, goals uniform; a jam
  stays a jam.
- ``trips`` (a network a user brings, issue 32), as SUMO's randomTrips.py
  makes demand: trips inside the largest part a car can drive between
  (every trip routable), starts and goals weighted by length and, for the
  vehicles that enter during the run, fringe edges (where traffic enters
  and leaves a cut-out of a city) ``fringe_factor`` times more; cyclists
  only between edges with a bike lane (none without: on a car lane SUMO's
  cars never pass one); walkers only on dedicated sidewalks, and only where
  the network has crossings; and a
  background vehicle that has stood ``gridlock_s`` at the front of its lane
  is taken out (SUMO's teleport, as removal: the top-up inserts another
  elsewhere) unless its wait may be the ego's (the ego its leader, standing
  near the ego, braking for its box), so a wait that involves the ego stays
  a ``blocked`` or ``deadlock`` outcome."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .network import RoadNetwork
from .settings import EGO_ID
from .town import TownInfo

#: vehicle types added to every simulation: id -> (base type, attributes)
VEHICLE_TYPES: dict[str, tuple[str, dict]] = {
    "car": ("DEFAULT_VEHTYPE", {"length": 4.6, "width": 1.8, "height": 1.5, "accel": 2.6, "decel": 4.5, "imperfection": 0.5, "minGap": 2.5}),
    "van": ("DEFAULT_VEHTYPE", {"length": 5.4, "width": 2.0, "height": 2.2, "accel": 2.0, "decel": 4.0, "imperfection": 0.5, "minGap": 2.5}),
    "bike": ("DEFAULT_BIKETYPE", {"length": 1.8, "width": 0.65, "height": 1.7, "maxSpeed": 5.5}),
    "ego": ("DEFAULT_VEHTYPE", {}),  # size set from VehicleParams by the world
}
PEDESTRIAN_TYPE = ("walker", "DEFAULT_PEDTYPE", {"length": 0.5, "width": 0.6, "height": 1.75})
#: no background vehicle is inserted closer than this to the ego [m]
SPAWN_CLEARANCE_M = 40.0
TOPUP_PERIOD_S = 1.0
GRIDLOCK_KEEP_M = 25.0
"""(trips) a standing vehicle this close to the ego is never taken out: its wait may be the ego's [m]"""
LEADER_LOOKAHEAD_M = 50.0
"""(trips) how far ahead a standing vehicle's leader is looked for"""


@dataclass
class TrafficCounts:
    vehicles: int
    cyclists: int
    pedestrians: int


def counts_for(town: TownInfo, density: float) -> TrafficCounts:
    return TrafficCounts(
        vehicles=int(round(town.vehicles * density)),
        cyclists=int(round(town.cyclists * density)),
        pedestrians=int(round(town.pedestrians * density)),
    )


class TrafficManager:
    """Inserts and re-inserts background actors through the SUMO API."""

    def __init__(self, sim, network: RoadNetwork, counts: TrafficCounts, rng: np.random.Generator,
                 mode: str = "town", fringe_factor: float = 1.0, gridlock_s: float = 0.0):
        if mode not in ("town", "trips"):
            raise ValueError(f"unknown demand mode {mode!r}")
        self.sim = sim
        self.net = network
        self.counts = counts
        self.rng = rng
        self.mode = mode
        self.gridlock_s = float(gridlock_s) if mode == "trips" else 0.0
        self.removed: list[tuple[float, str, float]] = []
        """(t, vehicle id, how long it had stood) of every background vehicle taken out of a gridlock"""
        self._next_id = 0
        if mode == "town":
            self._car_edges = network.drivable_edges
            self._walk_edges = network.sidewalk_edges
        else:
            self._car_edges = network.car_components[0]
            self._walk_edges = self._sidewalks(network)
        if mode == "town":
            self._bike_edges = [e for e in self._car_edges if network.edge(e).allows("bicycle")]
        else:  # cyclists only where there are bike lanes: behind one on a car lane, SUMO's cars queue for ever
            with_bike_lane = set(network.dedicated_bike_edges)
            self._bike_edges = [e for e in self._car_edges if e in with_bike_lane]
            if not self._bike_edges:
                self.counts = TrafficCounts(counts.vehicles, 0, counts.pedestrians)
        # insert on long edges preferably (proportional to length)
        self._car_w = self._weights(self._car_edges)
        self._bike_w = self._weights(self._bike_edges)
        self._walk_w = self._weights(self._walk_edges)
        # trips: the vehicles entering during the run start at the fringe preferably, and all end there
        self._car_entry_w = self._fringe(self._car_edges, self._car_w, fringe_factor)
        self._bike_entry_w = self._fringe(self._bike_edges, self._bike_w, fringe_factor)
        self._vehicles: set[str] = set()
        self._bikes: set[str] = set()
        self._persons: set[str] = set()
        self._last_topup = -math.inf

    @staticmethod
    def _sidewalks(net: RoadNetwork) -> list[str]:
        """Normal edges with a lane only pedestrians may use; none where the network has no crossing."""
        if not any(e.getFunction() == "crossing" for e in net.net.getEdges(withInternal=True)):
            return []
        return net.dedicated_sidewalk_edges

    def _fringe(self, edges: list[str], weights: np.ndarray, factor: float) -> np.ndarray:
        if self.mode == "town" or not edges or factor == 1.0:
            return weights
        w = weights * np.array([factor if self.net.edge(e).is_fringe() else 1.0 for e in edges])
        return w / w.sum()

    def _weights(self, edges: list[str]) -> np.ndarray:
        if not edges:
            return np.zeros(0)
        w = np.array([self.net.edge(e).getLength() for e in edges], dtype=np.float64)
        return w / w.sum()

    def add_types(self) -> None:
        vt = self.sim.vehicletype
        for tid, (base, attrs) in VEHICLE_TYPES.items():
            vt.copy(base, tid)
            for key, val in attrs.items():
                getattr(vt, "set" + key[0].upper() + key[1:])(tid, val)
        pid, base, attrs = PEDESTRIAN_TYPE
        vt.copy(base, pid)
        for key, val in attrs.items():
            getattr(vt, "set" + key[0].upper() + key[1:])(pid, val)

    def _new_id(self, prefix: str) -> str:
        self._next_id += 1
        return f"{prefix}{self._next_id}"

    def _far_edge(self, edges: list[str], weights: np.ndarray, ego_xy: np.ndarray | None, tries: int = 20) -> str | None:
        for _ in range(tries):
            e = edges[int(self.rng.choice(len(edges), p=weights))]
            if ego_xy is None:
                return e
            shape = np.asarray(self.net.edge(e).getShape())
            if np.min(np.hypot(*(shape - ego_xy).T)) > SPAWN_CLEARANCE_M:
                return e
        return None

    def _spawn_vehicle(self, kind: str, ego_xy: np.ndarray | None, initial: bool) -> bool:
        edges, weights = (self._bike_edges, self._bike_w) if kind == "bike" else (self._car_edges, self._car_w)
        if not edges:
            return False
        entry = (self._bike_entry_w if kind == "bike" else self._car_entry_w) if self.mode == "trips" else weights
        start = self._far_edge(edges, weights if initial else entry, ego_xy)
        if start is None:
            return False
        for _ in range(10):
            if self.mode == "trips":
                goal = edges[int(self.rng.choice(len(edges), p=entry))]
            else:
                goal = edges[int(self.rng.integers(len(edges)))]
            if goal == start:
                continue
            stage = self.sim.simulation.findRoute(start, goal, vType=kind)
            if stage.edges:
                break
        else:
            return False
        vid = self._new_id("bike" if kind == "bike" else "veh")
        rid = "r_" + vid
        self.sim.route.add(rid, list(stage.edges))
        length = self.net.edge(start).getLength()
        pos = float(self.rng.uniform(0.0, max(length - 1.0, 0.1))) if initial else 0.0
        vtype = kind if kind == "bike" else ("van" if self.rng.random() < 0.15 else "car")
        self.sim.vehicle.add(vid, rid, typeID=vtype, depart="now", departLane="best",
                             departPos=f"{pos:.2f}", departSpeed="0" if initial else "max")
        (self._bikes if kind == "bike" else self._vehicles).add(vid)
        return True

    def _spawn_person(self, ego_xy: np.ndarray | None) -> bool:
        if not self._walk_edges:
            return False
        start = self._far_edge(self._walk_edges, self._walk_w, ego_xy)
        if start is None:
            return False
        for _ in range(10):
            goal = self._walk_edges[int(self.rng.integers(len(self._walk_edges)))]
            if goal == start:
                continue
            stages = self.sim.simulation.findIntermodalRoute(start, goal, modes="", pType=PEDESTRIAN_TYPE[0])
            if stages and stages[0].edges:
                break
        else:
            return False
        pid = self._new_id("ped")
        length = self.net.edge(start).getLength()
        self.sim.person.add(pid, start, float(self.rng.uniform(0.0, length)), depart=-3, typeID=PEDESTRIAN_TYPE[0])
        for st in stages:
            self.sim.person.appendStage(pid, st)
        self._persons.add(pid)
        return True

    def populate(self, ego_xy: np.ndarray) -> None:
        """Initial traffic, spread over the network (not near the ego)."""
        for _ in range(self.counts.vehicles):
            self._spawn_vehicle("car", ego_xy, initial=True)
        for _ in range(self.counts.cyclists):
            self._spawn_vehicle("bike", ego_xy, initial=True)
        for _ in range(self.counts.pedestrians):
            self._spawn_person(ego_xy)

    def topup(self, t: float, ego_xy: np.ndarray, keep=frozenset) -> None:
        """Replace arrived actors so the density holds (once a second); ``keep()``: the vehicles whose wait is
        the ego's (never taken out of a gridlock), asked for only when a gridlock is looked for."""
        if t - self._last_topup < TOPUP_PERIOD_S:
            return
        self._last_topup = t
        if self.gridlock_s > 0.0:
            self._resolve_gridlock(t, ego_xy, keep())
        live = set(self.sim.vehicle.getIDList()) | set(self.sim.simulation.getPendingVehicles())
        self._vehicles &= live
        self._bikes &= live
        self._persons &= set(self.sim.person.getIDList())
        for _ in range(self.counts.vehicles - len(self._vehicles)):
            self._spawn_vehicle("car", ego_xy, initial=False)
        for _ in range(self.counts.cyclists - len(self._bikes)):
            self._spawn_vehicle("bike", ego_xy, initial=False)
        for _ in range(self.counts.pedestrians - len(self._persons)):
            self._spawn_person(ego_xy)

    def _resolve_gridlock(self, t: float, ego_xy: np.ndarray, keep: set[str]) -> None:
        """(trips) As SUMO's teleport: a background vehicle that has stood ``gridlock_s`` at the front of its
        lane (no vehicle ahead of it on the same lane; behind one it waits its turn) is taken out, unless its
        wait may be the ego's: the ego is its leader, it stands within ``GRIDLOCK_KEEP_M`` of the ego, or it is
        in ``keep`` (braking for the ego's box, held by a contact). The ego's own leader is no such vehicle: the
        ego queues behind it, and what holds it lies ahead of both (the ego would stand behind it for ever)."""
        veh = self.sim.vehicle
        live = set(veh.getIDList())
        ego_leader: str | None = None
        for v in sorted((self._vehicles | self._bikes) & live):
            waited = veh.getWaitingTime(v)
            if waited <= self.gridlock_s or v in keep:
                continue
            x, y = veh.getPosition(v)
            if math.hypot(x - ego_xy[0], y - ego_xy[1]) <= GRIDLOCK_KEEP_M:
                if ego_leader is None:
                    lead = veh.getLeader(EGO_ID, LEADER_LOOKAHEAD_M) if EGO_ID in live else None
                    ego_leader = lead[0] if lead and lead[0] else ""
                if v != ego_leader:
                    continue
            lead = veh.getLeader(v, LEADER_LOOKAHEAD_M)
            if lead and lead[0]:
                if lead[0] == EGO_ID or (lead[0] in live and veh.getLaneID(lead[0]) == veh.getLaneID(v)):
                    continue
            veh.remove(v)
            self._vehicles.discard(v)
            self._bikes.discard(v)
            self.removed.append((round(t, 3), v, round(float(waited), 2)))

    @property
    def active(self) -> TrafficCounts:
        return TrafficCounts(len(self._vehicles), len(self._bikes), len(self._persons))
