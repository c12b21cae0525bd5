"""Scripted events at run time: ``EventRunner`` triggers the events a route
file lists (``world.events``, the catalog) by the ego's progress, and moves
their actors (real SUMO vehicles and persons) with moveToXY every step."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import coupling
from .events import ACTOR_KINDS, EventPlan
from .geometry import box_corners, boxes_corners, overlap_depths
from .observation import BICYCLE, PEDESTRIAN, VEHICLE, Actor


@dataclass
class ScriptedActor:
    """A SUMO actor we move: keyframes (t [s], s [m], d [m]) in the route frame."""

    sumo_id: str
    kind: str
    keys: np.ndarray
    hold: bool = True
    """after the last keyframe: stay there (True) or leave the simulation"""
    yaw: float | None = None
    """fixed heading [rad]; None = direction of motion"""
    last_xy: tuple[float, float] | None = None
    last_yaw: float = 0.0
    speed: float = 0.0
    """current speed along its path [m/s] (SUMO reports 0 for a moved person)"""
    gone: bool = False
    inserting: bool = False
    """a vehicle SUMO inserts on a lane this step (``_spawn``): its script moves it from the next step on"""


@dataclass
class EventRunner:
    """Triggers events and moves their actors; owned by the World."""

    plans: list[EventPlan]
    log: list[dict] = field(default_factory=list)
    actors: list[ScriptedActor] = field(default_factory=list)
    noise_until: float = -1.0
    noise: tuple[float, float] = (0.0, 0.0)

    def __post_init__(self):
        self.log = [{"id": p.id, "type": p.type, "ability": p.ability, "trigger_m": p.trigger_m,
                     "place_m": round(p.place_m, 2), "junction": p.junction_id, "triggered_t": None, "actors": []}
                    for p in self.plans]
        self._pending = list(range(len(self.plans)))
        self._t0: dict[str, float] = {}

    # -------------------------------------------------------------- step
    def update(self, world, frozen: set[str] = frozenset()) -> None:
        """Once per SUMO step, before it: trigger, then move the actors.
        ``frozen``: actors that stand this step (a contact holds them): their
        script waits, to go on from where they stand."""
        for i in list(self._pending):
            if world.route_s >= self.plans[i].trigger_m:
                self._pending.remove(i)
                self._trigger(world, i)
        for a in self.actors:
            stand = a.sumo_id in frozen and not a.gone
            if stand:
                a.keys[:, 0] += world.cfg.step_s
            self._move(world, a)
            if stand:
                a.speed = 0.0

    def parked(self) -> set[str]:
        """Live scripted actors that never move (one keyframe): parked vehicles, static obstacles to the scorer."""
        return {a.sumo_id for a in self.actors if not a.gone and len(a.keys) == 1 and a.hold and a.kind != "walker"}

    def observed(self) -> list:
        """Live scripted actors as observation Actors, from their exact poses
        (SUMO's context subscription misses actors placed off any lane)."""
        out = []
        for a in self.actors:
            if a.gone or a.last_xy is None:
                continue
            vtype, length, width = ACTOR_KINDS[a.kind]
            cls = PEDESTRIAN if a.kind == "walker" else BICYCLE if a.kind == "bike" else VEHICLE
            height = {"walker": 1.75, "bike": 1.7, "van": 2.2}.get(a.kind, 1.5)
            out.append(Actor(a.sumo_id, cls, a.last_xy[0], a.last_xy[1], a.last_yaw, length, width, height,
                             a.speed, vtype))
        return out

    def perturb(self, world, accel: float, steer: float) -> tuple[float, float]:
        """control_loss: actuation noise on the command while active."""
        if world.t < self.noise_until:
            return accel + self.noise[0], steer + self.noise[1]
        return accel, steer

    # ----------------------------------------------------------- trigger
    def _trigger(self, world, i: int) -> None:
        plan, entry = self.plans[i], self.log[i]
        entry["triggered_t"] = round(world.t, 3)
        p = plan.params
        ego_front = world.route_s + world.cfg.vehicle.length_m / 2.0
        v = max(world.plant.speed, 3.0)
        rng = world.rng
        new: list[ScriptedActor] = []
        t = 0.0
        if plan.type == "control_loss":
            self.noise_until = world.t + p["duration_s"]
            self.noise = (float(rng.normal(0.0, p["accel_noise_mps2"])),
                          float(rng.choice([-1.0, 1.0]) * abs(rng.normal(p["steer_noise_rad"], 0.02))))
        elif plan.type == "lead_brake":
            s0 = ego_front + p["gap_m"]
            t_brake = p["brake_after_s"]
            s1 = s0 + v * t_brake
            t_stop = v / p["decel_mps2"]
            keys = [(t, s0, 0.0), (t_brake, s1, 0.0)]
            for k in range(1, 11):  # constant deceleration to a stop
                tk = t_stop * k / 10
                keys.append((t_brake + tk, s1 + v * tk - 0.5 * p["decel_mps2"] * tk * tk, 0.0))
            t_go, s_go = keys[-1][0] + p["stand_s"], keys[-1][1]
            keys.append((t_go, s_go, 0.0))
            for k in range(1, 11):  # then drives off at 1.5 m/s^2 up to v, and away
                tk = (v / 1.5) * k / 10
                keys.append((t_go + tk, s_go + 0.75 * tk * tk, 0.0))
            keys.append((keys[-1][0] + 60.0, keys[-1][1] + 60.0 * v, 0.0))
            new.append(ScriptedActor(f"ev{i}_lead", "car", np.array(keys), hold=False))
        elif plan.type in ("pedestrian_dash", "cyclist_crossing"):
            kind = "walker" if plan.type == "pedestrian_dash" else "bike"
            sign = -1.0 if p["side"] == "right" else 1.0
            eta = max(1.0, (plan.place_m - ego_front) / v)
            d0 = sign * min(12.0, max(4.0, p["speed_mps"] * eta))
            t_cross = abs(d0) / p["speed_mps"]
            start = max(0.0, eta - t_cross)  # reach the lane centre as the ego arrives
            keys = [(0.0, plan.place_m, d0), (start, plan.place_m, d0),
                    (start + 2 * t_cross, plan.place_m, -d0)]
            new.append(ScriptedActor(f"ev{i}_{kind}", kind, np.array(keys), hold=False))
            if plan.type == "pedestrian_dash" and p["occluder"]:
                new.append(ScriptedActor(f"ev{i}_occluder", "van", np.array([(0.0, plan.place_m - 7.0, sign * 3.4)]),
                                         yaw=None))
        elif plan.type == "blocked_lane":
            if p["speed_mps"] > 0:
                s0, u = plan.place_m, p["speed_mps"]
                keys = [(0.0, s0, 0.0), (600.0, s0 + 600.0 * u, 0.0)]
            else:
                keys = [(0.0, plan.place_m, -0.3)]  # parked, slightly towards the kerb
            new.append(ScriptedActor(f"ev{i}_blocker", p["kind"], np.array(keys)))
        elif plan.type == "oncoming_in_lane":
            u, s0, run = p["speed_mps"], plan.place_m, p["length_m"]
            lane_w = 3.3
            # comes towards us from the oncoming lane, intrudes into ours, goes back
            t_run = (s0 + 20.0 - (s0 - run - 20.0)) / u
            keys = [(0.0, s0 + 20.0, lane_w), (10.0 / u, s0 + 10.0, lane_w - p["intrusion_m"]),
                    ((10.0 + run) / u, s0 + 10.0 - run, lane_w - p["intrusion_m"]),
                    (t_run, s0 - run - 20.0, lane_w)]
            new.append(ScriptedActor(f"ev{i}_oncoming", "car", np.array(keys), hold=False))
        elif plan.type in ("red_light_runner", "crossing_traffic"):
            sign = 1.0 if p["side"] == "left" else -1.0
            eta = max(1.5, (plan.place_m - ego_front) / v)
            d0 = sign * p["speed_mps"] * eta
            keys = [(0.0, plan.place_m, d0), (2.0 * eta, plan.place_m, -d0)]
            new.append(ScriptedActor(f"ev{i}_crosser", "car", np.array(keys), hold=False))
        elif plan.type == "cut_in":
            sign = -1.0 if p["side"] == "right" else 1.0
            u = v + p["speed_gain_mps"]
            s0 = ego_front + p["ahead_m"] - 5.0
            tm = p["merge_s"]
            keys = [(0.0, s0, sign * 3.3), (1.0, s0 + u, sign * 3.3), (1.0 + tm, s0 + u * (1 + tm), 0.0),
                    (30.0, s0 + u * (1 + tm) + (30.0 - 1 - tm) * v, 0.0)]
            new.append(ScriptedActor(f"ev{i}_cutin", "car", np.array(keys), hold=False))
        for a in new:
            a.keys[:, 0] += world.t  # absolute times
            self._spawn(world, a, entry)
            entry["actors"].append(a.sumo_id)
        self.actors.extend(new)

    # ------------------------------------------------------------ motion
    def _pose(self, world, a: ScriptedActor) -> tuple[float, float, float, float] | None:
        keys = a.keys
        t = world.t
        if t > keys[-1, 0] and not a.hold:
            return None
        s = float(np.interp(t, keys[:, 0], keys[:, 1]))
        d = float(np.interp(t, keys[:, 0], keys[:, 2]))
        x, y, yaw_route = world.route_frame_to_map(s, d)
        dt = 0.1
        s2 = float(np.interp(t + dt, keys[:, 0], keys[:, 1]))
        d2 = float(np.interp(t + dt, keys[:, 0], keys[:, 2]))
        x2, y2, _ = world.route_frame_to_map(s2, d2)
        speed = math.hypot(x2 - x, y2 - y) / dt
        if a.yaw is not None:
            yaw = a.yaw
        elif speed > 0.05:
            yaw = math.atan2(y2 - y, x2 - x)
        else:
            yaw = a.last_yaw if a.last_xy is not None else yaw_route
        return x, y, yaw, speed

    def _spawn(self, world, a: ScriptedActor, entry: dict | None = None) -> None:
        pose = self._pose(world, a)
        sim = world.sim
        x, y, yaw, speed = pose if pose else (0.0, 0.0, 0.0, 0.0)
        vtype, length, _ = ACTOR_KINDS[a.kind]
        if pose is not None:
            cleared = self._clear_spot(world, a, x, y, yaw)
            if entry is not None and cleared:
                entry.setdefault("cleared", []).extend(cleared)
        if a.kind == "walker":
            # on an edge a walker may use: SUMO (1.28) adds a person to an edge without a pedestrian lane (a
            # parking lot's access road, town05) and its first moveToXY then dereferences no lane: SIGSEGV
            edge = next((e for e in world.route.edges if world.net.edge(e).allows("pedestrian")), None) or next(
                (e.getID() for e in world.net.net.getEdges(withInternal=False) if e.allows("pedestrian")),
                world.route.edges[0])
            sim.person.add(a.sumo_id, edge, 0.0, depart=-3, typeID=vtype)
            sim.person.appendWaitingStage(a.sumo_id, 3600.0)
        else:
            vclass = "bicycle" if a.kind == "bike" else "passenger"
            edge = next((e for e in world.route.edges if world.net.edge(e).allows(vclass)), None) or next(
                e for e in world.net.drivable_edges if world.net.edge(e).allows(vclass))
            rid = f"r_{a.sumo_id}"
            sim.route.add(rid, [edge])  # any edge: moveToXY places it anywhere
            sim.vehicle.add(a.sumo_id, rid, typeID=vtype, depart="now", departPos="0")
            sim.vehicle.setSpeedMode(a.sumo_id, 0)
            sim.vehicle.setLaneChangeMode(a.sumo_id, 0)
            # SUMO (1.28) keeps a vehicle that moveToXY puts off every lane before it was ever on one
            # remote-controlled with no lane at all, and its FCD output (MSFCDExport::write) and
            # vehicle.getRoadID read that lane: SIGSEGV (issue 26). So SUMO first inserts it on a lane of its
            # class near its pose and clear of the ego, in this step; its script places it from the next step
            # on (moved off the lanes later, it keeps its last lane, which is harmless)
            if pose is not None and self._insert_on_lane(world, a, x, y, vclass, length):
                a.last_xy, a.last_yaw, a.speed = (x, y), yaw, speed  # observed where its script has it
                a.inserting = True
                return
        self._move(world, a)

    def _clear_spot(self, world, a: ScriptedActor, x: float, y: float, yaw: float) -> list[str]:
        """Remove the background road users where a scripted actor appears, as
        a scenario spawns its actors on free ground: those inside its box and
        0.5 m around it, and the vehicles that could not stop short of it (the
        straight path of their reaction and braking distance, world.yielding's,
        reaches the box). An actor put on top of a SUMO car, or just in front
        of one, would hold that car overlapping it (its leader) for ever.
        Returns the removed ids."""

        _, length, width = ACTOR_KINDS[a.kind]
        mine = {s.sumo_id for s in self.actors} | {a.sumo_id}
        others = [o for o in world.actors if o.id not in mine]
        if not others:
            return []
        box = box_corners(x, y, yaw, length + 1.0, width + 1.0)
        hit = overlap_depths(box, boxes_corners([o.x for o in others], [o.y for o in others], [o.yaw for o in others],
                                                [o.length for o in others], [o.width for o in others])) > 0
        ys = world.cfg.yielding
        for i, o in enumerate(others):
            if hit[i] or o.cls == "pedestrian" or o.speed <= 0.1:
                continue
            reach = o.speed * ys.reaction_s + o.speed ** 2 / (2.0 * ys.brake_mps2) + 2.0  # ahead of its front bumper
            c, sn = math.cos(o.yaw), math.sin(o.yaw)
            mid = o.length / 2.0 + reach / 2.0
            path = box_corners(o.x + mid * c, o.y + mid * sn, o.yaw, reach, o.width)
            hit[i] = overlap_depths(box, path[None])[0] > 0
        sim = world.sim
        out = []
        for o in (others[i] for i in np.flatnonzero(hit)):
            try:
                (sim.person.remove if o.cls == "pedestrian" else sim.vehicle.remove)(o.id)
                out.append(o.id)
            except sim.TraCIException:
                pass  # it has just left
        return out

    @staticmethod
    def _insert_on_lane(world, a: ScriptedActor, x: float, y: float, vclass: str, length: float) -> bool:
        """moveToXY the vehicle ``a`` (not yet on any lane) onto the lane of ``vclass`` nearest (x, y), at the
        nearest spot along it whose box keeps clear of the ego's (SUMO inserts it there this step); False
        where there is none."""
        sim = world.sim
        try:
            edge, pos0, idx = sim.simulation.convertRoad(x, y, False, vclass)
        except sim.TraCIException:
            return False
        lane = f"{edge}_{idx}"
        lane_len = sim.lane.getLength(lane)
        ex, ey = world.plant.box_centre()
        p = world.cfg.vehicle
        clear = 0.5 * (math.hypot(p.length_m, p.width_m) + math.hypot(length, 2.0)) + 2.0
        for shift in (0.0, 10.0, -10.0, 20.0, -20.0, 30.0, -30.0, 45.0, -45.0, 60.0, -60.0):
            pos = min(max(pos0 + shift, length), lane_len)  # the front bumper; the body on the lane
            fx, fy = sim.simulation.convert2D(edge, pos, idx)
            cx, cy = sim.simulation.convert2D(edge, max(pos - length / 2.0, 0.0), idx)
            if math.hypot(cx - ex, cy - ey) >= clear:
                sim.vehicle.moveToXY(a.sumo_id, "", -1, fx, fy, sim.lane.getAngle(lane, pos), keepRoute=2)
                return True
        return False

    def _move(self, world, a: ScriptedActor) -> None:
        if a.gone:
            return
        if a.inserting:  # SUMO inserts it on a lane in this step (_spawn)
            a.inserting = False
            return
        pose = self._pose(world, a)
        sim = world.sim
        if pose is None:
            try:
                (sim.person.remove if a.kind == "walker" else sim.vehicle.remove)(a.sumo_id)
            except sim.TraCIException:
                pass
            a.gone = True
            return
        x, y, yaw, speed = pose
        a.last_xy, a.last_yaw, a.speed = (x, y), yaw, speed
        _, length, _ = ACTOR_KINDS[a.kind]
        try:
            if a.kind == "walker":
                sim.person.moveToXY(a.sumo_id, "", x, y, coupling.yaw_to_sumo_angle(yaw), 2)
            else:
                fx, fy = coupling.point_to_front(x, y, yaw, length / 2.0)
                sim.vehicle.moveToXY(a.sumo_id, "", -1, fx, fy, coupling.yaw_to_sumo_angle(yaw), keepRoute=2)
                sim.vehicle.setSpeed(a.sumo_id, speed)
        except sim.TraCIException:
            a.gone = True  # SUMO refused the placement: the actor leaves
