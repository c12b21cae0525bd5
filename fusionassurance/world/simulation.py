"""The closed-loop world: one SUMO simulation (libsumo, or TraCI for the
GUI) with background traffic and an ego whose motion comes from our plant,
pushed into SUMO with moveToXY every 0.05 s step."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import traci
import traci.constants as tc

from ..core.command import Command
from ..core.paths import sumo_binary
from ..core.vehicle import StateIndex as S
from . import coupling, geometry, statics
from .contact import ContactPhysics
from .network import RoadNetwork
from .observation import (BICYCLE, PEDESTRIAN, STATIC, VEHICLE, Actor, EgoState, JunctionAhead, LightAhead, Observation,
                          StopAhead)
from .plant import EgoPlant
from .route import PlannedRoute, route_to_map
from .scripted_events import EventRunner
from .settings import EGO_ID, WorldConfig, world_overrides
from .signals import rebuilt_programs, stuck_signals
from .town import TownInfo
from .traffic import TrafficManager, counts_for
from .yielding import EgoYield


class SumoError(RuntimeError):
    """SUMO failed mid-route; the route ends with this error recorded."""


#: every option the world gives SUMO besides the network, the seed and the town's additional file:
#: (flag, value, why); ``{field}`` in a value is that WorldConfig field. docs/reference.md's table "SUMO
#: options" lists them (tests/world/test_sumo_options.py keeps the two the same).
SUMO_FLAGS: tuple[tuple[str, str, str], ...] = (
    ("--step-length", "{step_s}", "20 Hz, the leaderboard's rate; the agent acts every second step (10 Hz)"),
    ("--default.action-step-length", "{step_s}", "SUMO's drivers decide every step, not every second"),
    ("--time-to-teleport", "-1", "never teleport a stuck vehicle: a jam stays a jam, a blocked ego stays blocked"),
    ("--ignore-junction-blocker", "{junction_blocker_s}",
     "-1: background vehicles never drive into one standing in a junction (the ego included)"),
    ("--collision.action", "warn", "SUMO reports contacts and keeps the parties; world/contact.py gives them "
     "consequences (no pass-through, both at rest), the scorer counts them"),
    ("--collision.mingap-factor", "0", "a contact is an overlap of the boxes, not a violated minimum gap"),
    ("--collision.stoptime", "{contact_stop_s}", "SUMO's own colliding vehicles stand as long as the ego does "
     "after a contact (WorldConfig.contact_stop_s, a minor crash)"),
    ("--collision.check-junctions", "true", "contacts inside junctions count too"),
    ("--device.rerouting.threads", "0", "rerouting in the simulation thread: the same seed, the same run"),
    ("--pedestrian.model", "striping", "walkers on sidewalks and crossings, with lateral positions"),
    ("--ignore-route-errors", "true", "a walk SUMO cannot follow across a junction (findIntermodalRoute returns "
     "some) would raise 'Disconnected walk for person', fatal to the whole libsumo simulation: move on instead"),
    ("--no-step-log", "true", "quiet"),
    ("--no-warnings", "true", "quiet: collision warnings come every step of a contact"),
    ("--duration-log.disable", "true", "quiet"),
)

#: the revision of what the world does on a route (SUMO options, background behaviour): bumped with every
#: change that changes a run, so that a resumed batch runs again the records of an older world.
#: 2: background vehicles brake for the ego's box on their path, pedestrians stop before it (yielding.py)
#: 3: contacts with consequences (both parties at rest, no pass-through, static obstacles), walkers never walk into
#:    the ego (they wait, and are removed when stuck) (issue 26)
WORLD_REVISION = 3


def world_signature(config: WorldConfig = WorldConfig()) -> dict:
    """What a record stores of the world that produced it."""
    return {"revision": WORLD_REVISION, "traffic_yields_to_ego": bool(config.traffic_yields_to_ego),
            "junction_blocker_s": float(config.junction_blocker_s), "contact_stop_s": float(config.contact_stop_s),
            "static_obstacles": bool(config.static_obstacles),
            # any other setting only where it is not the default (world.settings), so the default world's
            # records keep their signature
            **({"settings": over} if (over := world_overrides(config)) else {})}


def _load_sim(gui: bool):
    if gui:
        return traci
    import libsumo  # lazy: loads libsumo

    return libsumo


class World:
    """Owns one SUMO run. Use as a context manager."""

    def __init__(self, route: PlannedRoute, network: RoadNetwork, town: TownInfo, seed: int,
                 density: float, config: WorldConfig = WorldConfig()):
        self.route = route
        self.net = network
        self.town = town
        self.seed = int(seed)
        self.density = float(density)
        self.cfg = config
        self.sim = _load_sim(config.gui)
        self.plant = EgoPlant(config.vehicle)
        self.rng = np.random.default_rng(self.seed)
        self.t = 0.0
        self.step_count = 0
        self.route_s = 0.0
        self.lateral_m = 0.0
        self._route_idx = 0  # route point index of the last projection
        self._edge_idx = 0  # index into route.edges SUMO has the ego on
        self.actors: list[Actor] = []
        self._person_dims: dict[str, tuple[float, float, float]] = {}
        self.traffic: TrafficManager | None = None
        self.yielding = EgoYield(self.sim, config.yielding) if config.traffic_yields_to_ego else None
        self.events = EventRunner(list(route.events))
        self.contacts = ContactPhysics(self.sim, float(config.contact_stop_s), config.contact)
        self.buildings = statics.buildings(network) if config.static_obstacles else None
        self._building_actors: dict[int, Actor] = {}
        self._route_edge_ids = tuple(sorted(set(route.edges)))  # sorted: the same sum order on every run
        self.route_traffic = {"speed_sum_mps": 0.0, "samples": 0}
        """background cars' and vans' speeds on the route's edges, sampled once a second (``route_traffic_speed``)"""
        self._by_ego: set[str] = set()
        self._started = False
        self.signals_rebuilt: list[str] = (
            [x.tls_id for x in stuck_signals(network.path)]
            if town.split == "user" and config.user_net_rebuild_stuck_signals else [])
        """signals whose stuck program runs as netconvert rebuilds it (``WorldConfig.user_net_rebuild_stuck_signals``)"""

    # ------------------------------------------------------------ setup
    def sumo_command(self) -> list[str]:
        cmd = [
            sumo_binary("sumo-gui" if self.cfg.gui else "sumo"),
            "-n", str(self.net.path),
            "--seed", str(self.seed),
        ] + [part for flag, value, _why in SUMO_FLAGS for part in (flag, value.format_map(vars(self.cfg)))]
        extra = [str(self.town.additional)] if self.town.additional is not None else []
        if self.signals_rebuilt:
            extra.append(str(rebuilt_programs(self.net.path, self.signals_rebuilt)))
        if extra:
            cmd += ["-a", ",".join(extra)]
        if self.cfg.gui:
            cmd += ["--start", "--quit-on-end", "--delay", "50"]
        return cmd

    def start(self) -> Observation:
        try:
            if self.cfg.gui:
                self.sim.start(self.sumo_command(), label=f"fa_{id(self)}")
            else:
                self.sim.start(self.sumo_command())
        except Exception as exc:
            raise SumoError(f"SUMO failed to start: {exc}") from exc
        self._started = True
        p = self.cfg.vehicle
        user = self.town.split == "user"  # a network a user brings: randomTrips-style demand (world.traffic)
        self.traffic = TrafficManager(self.sim, self.net, counts_for(self.town, self.density), self.rng,
                                      mode="trips" if user else "town",
                                      fringe_factor=self.cfg.user_net_fringe_factor,
                                      gridlock_s=self.cfg.user_net_gridlock_s)
        self.traffic.add_types()
        vt = self.sim.vehicletype
        vt.setLength("ego", p.length_m)
        vt.setWidth("ego", p.width_m)
        vt.setHeight("ego", p.height_m)
        vt.setColor("ego", (220, 30, 30, 255))
        # ego: at the route start, centre of mass placed so the box sits on the route
        x0, y0 = self.route.points[0]
        yaw0 = float(math.atan2(*(self.route.points[1] - self.route.points[0])[::-1]))
        back = p.cog_to_centre_m
        self.plant.reset(x0 - back * math.cos(yaw0), y0 - back * math.sin(yaw0), yaw0, 0.0)
        self.sim.route.add("ego_route", self.route.edges)
        self.sim.vehicle.add(EGO_ID, "ego_route", typeID="ego", depart="now", departPos="0")
        self.sim.vehicle.setSpeedMode(EGO_ID, 0)
        self.sim.vehicle.setLaneChangeMode(EGO_ID, 0)
        self._push_ego()
        self.traffic.populate(np.array([x0, y0]))
        self._subscribe()
        self._sumo_step()
        return self.observe()

    def _subscribe(self) -> None:
        s, c = self.sim, tc  # traci keeps its constants in traci.constants (libsumo at its top level too)
        vvars = [c.VAR_POSITION, c.VAR_ANGLE, c.VAR_SPEED, c.VAR_LENGTH, c.VAR_WIDTH, c.VAR_HEIGHT,
                 c.VAR_VEHICLECLASS, c.VAR_TYPE, c.VAR_LANE_ID]
        s.vehicle.subscribeContext(EGO_ID, c.CMD_GET_VEHICLE_VARIABLE, self.cfg.sense_radius_m, vvars)
        pvars = [c.VAR_POSITION, c.VAR_ANGLE, c.VAR_SPEED, c.VAR_LENGTH, c.VAR_WIDTH, c.VAR_HEIGHT, c.VAR_TYPE]
        s.vehicle.subscribeContext(EGO_ID, c.CMD_GET_PERSON_VARIABLE, self.cfg.sense_radius_m, pvars)

    def close(self) -> None:
        if self._started:
            try:
                self.sim.close()
            except Exception:
                pass
            self._started = False

    def __enter__(self) -> "World":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # ------------------------------------------------------------- step
    def _push_ego(self) -> None:
        """Plant -> SUMO: front bumper + navigational angle, every step."""
        x = self.plant.state.x
        fx, fy, angle = coupling.ego_cog_to_sumo(x[S.PX], x[S.PY], x[S.PHI], self.cfg.vehicle.cog_to_front_m)
        self.sim.vehicle.moveToXY(EGO_ID, "", -1, fx, fy, angle, keepRoute=2)
        self.sim.vehicle.setSpeed(EGO_ID, max(0.0, float(x[S.VX])))

    def _sumo_step(self) -> None:
        try:
            self.sim.simulationStep()
        except Exception as exc:
            raise SumoError(f"SUMO step failed at t={self.t:.2f}s: {exc}") from exc
        self.step_count += 1
        self.t = round(self.step_count * self.cfg.step_s, 6)
        if EGO_ID not in self.sim.vehicle.getIDList():
            raise SumoError(f"the ego left the SUMO simulation at t={self.t:.2f}s")
        self._sync_route()
        self._read_actors()
        self._update_progress()

    def step(self, cmd: Command) -> None:
        """One SUMO step (0.05 s): plant (cut short by contacts), moveToXY,
        events, traffic, SUMO, then the response to new contacts."""
        accel, steer = self.events.perturb(self, cmd.accel, cmd.steer)
        self._separate()
        prev = self.plant.state.x.copy()
        if self.contacts.ego_held(self.t):
            self._stand()  # a contact: it stands for the contact's stop time
        else:
            self.plant.step(Command(accel, steer) if (accel, steer) != (cmd.accel, cmd.steer) else cmd,
                            self.cfg.step_s)
            self._constrain(prev)
        self._push_ego()
        self.events.update(self, frozen=self.contacts.frozen())
        x0, y0 = self.plant.box_centre()
        if self.yielding is not None:
            p = self.cfg.vehicle
            # the parties of a contact are the contact's (world.contact): yielding's brake would hold one that
            # touches the ego's side for ever, though driving on takes it away
            skip = ({a.sumo_id for a in self.events.actors} | self.contacts.held_ids("vehicle")
                    | self.contacts.touching_ids())
            self.yielding.update(self.actors, (x0, y0), float(self.plant.state.x[S.PHI]), p.length_m, p.width_m,
                                 self.cfg.step_s, skip=skip, t=self.t, hold=self.contacts.held_ids("person"))
        self.traffic.topup(self.t, np.array([x0, y0]), self._waiting_for_ego)
        if self.step_count % max(1, int(round(1.0 / self.cfg.step_s))) == 0:
            self._sample_route_traffic()
        self._sumo_step()
        self._respond()

    def _waiting_for_ego(self) -> set[str]:
        """Background vehicles whose wait is the ego's: braking for its box, held by or touching in a contact,
        scripted (asked for only when a gridlock is looked for, once a second)."""
        return ((set(self.yielding.capped) if self.yielding is not None else set())
                | self.contacts.held_ids("vehicle") | self.contacts.touching_ids()
                | {a.sumo_id for a in self.events.actors})

    def _sample_route_traffic(self) -> None:
        veh = self.sim.vehicle
        for eid in self._route_edge_ids:
            for v in self.sim.edge.getLastStepVehicleIDs(eid):
                if v != EGO_ID and veh.getTypeID(v) in ("car", "van"):
                    self.route_traffic["speed_sum_mps"] += veh.getSpeed(v)
                    self.route_traffic["samples"] += 1

    def route_traffic_speed(self) -> dict:
        """The mean speed of SUMO's cars and vans on the route's edges over the run, the pace of its drivers on
        the same roads (standing at lights and in queues included), and how many samples it averages."""
        n = self.route_traffic["samples"]
        return {"mean_speed_mps": round(self.route_traffic["speed_sum_mps"] / n, 3) if n else None, "samples": n}

    # ---------------------------------------------------------- contacts
    def _ego_box(self, x: np.ndarray | None = None) -> np.ndarray:
        x = self.plant.state.x if x is None else x
        p = self.cfg.vehicle
        d = p.cog_to_centre_m
        return geometry.box_corners(x[S.PX] + d * math.cos(x[S.PHI]), x[S.PY] + d * math.sin(x[S.PHI]), x[S.PHI],
                                    p.length_m, p.width_m)

    def _separate(self) -> None:
        """Push the ego out of what it overlaps (the scorer has seen the
        contact on the last step), as a physics engine resolves penetration:
        along the shortest way out, just clear, unless that pushes it into
        something else. A road user that drove into the ego's side, or that the
        ego ran into, then touches it no more, and either may drive away."""
        touching = self.contacts.touching_ids()
        if not touching:
            return
        obstacles = self.actors + self.static_obstacles()
        mine = [a for a in obstacles if a.id in touching]
        if not mine:
            return
        box = self._ego_box()
        push = np.zeros(2)
        for a in mine:
            depth, n = geometry.separation(box + push, geometry.box_corners(a.x, a.y, a.yaw, a.length, a.width))
            if depth > 0.0:
                push = push + n * (depth + self.cfg.contact.separation_gap_m)
        if not push.any():
            return
        corners = geometry.boxes_corners([a.x for a in obstacles], [a.y for a in obstacles], [a.yaw for a in obstacles],
                                         [a.length for a in obstacles], [a.width for a in obstacles])
        if (geometry.overlap_depths(box + push, corners) > geometry.overlap_depths(box, corners) + 1e-9).any():
            return  # wedged between two: it stays
        self.plant.state.x[S.PX] += push[0]
        self.plant.state.x[S.PY] += push[1]

    def _stand(self) -> None:
        st = self.plant.state
        st.x[S.VX] = st.x[S.VY] = st.x[S.OMEGA] = 0.0
        st.accel = 0.0

    def _constrain(self, prev: np.ndarray) -> None:
        """Cut the plant's move where it would start or push into a contact."""
        new = self.plant.state.x
        box0, box1 = self._ego_box(prev), self._ego_box(new)
        frac, touched = self.contacts.constrain_ego(self.t, box0, box1, self.actors + self.static_obstacles())
        if frac < 1.0:
            x = new.copy()
            x[S.PX] = prev[S.PX] + frac * (new[S.PX] - prev[S.PX])
            x[S.PY] = prev[S.PY] + frac * (new[S.PY] - prev[S.PY])
            x[S.PHI] = float(geometry.wrap_angle(prev[S.PHI] + frac * geometry.wrap_angle(new[S.PHI] - prev[S.PHI])))
            self.plant.state.x = x
        if frac < 1.0 and not touched:
            self._stand()  # it pushed on into a contact: it does not move
        # a new contact keeps this step's speed (the scorer sees the impact); the hold stops it from the next step
        self._by_ego = {a.id for a in touched}

    def _respond(self) -> None:
        new = self.contacts.respond(self.t, self._ego_box(), self.actors, self.static_obstacles(),
                                    {a.sumo_id for a in self.events.actors}, self._by_ego)
        self._by_ego = set()

    def static_obstacles(self, radius: float = 4.0) -> list[Actor]:
        """Buildings within ``radius`` of the ego's box, as boxes of class 'static'."""
        if self.buildings is None or not len(self.buildings):
            return []
        p = self.cfg.vehicle
        cx, cy = self.plant.box_centre()
        out = []
        b = self.buildings
        for i in self.buildings.near(cx, cy, radius + math.hypot(p.length_m, p.width_m) / 2.0):
            a = self._building_actors.get(int(i))
            if a is None:
                a = self._building_actors[int(i)] = Actor(f"building_{int(i)}", STATIC, float(b.cx[i]), float(b.cy[i]),
                                                          float(b.yaw[i]), float(b.length[i]), float(b.width[i]),
                                                          float(b.height[i]), 0.0, "building", "")
            out.append(a)
        return out

    def scored_actors(self) -> list[Actor]:
        """What the scorer checks collisions against: the road users, with
        parked vehicles as static obstacles, and the buildings near the ego."""
        parked = self.events.parked() if self.events.actors else set()
        out = [a if a.id not in parked else dataclasses.replace(a, cls=STATIC) for a in self.actors]
        return out + self.static_obstacles()

    def _sync_route(self) -> None:
        """Keep SUMO's ego route = remaining route edges, so junction foes see
        where the ego goes (moveToXY re-maps it onto whatever edge is nearest)."""
        road = self.sim.vehicle.getRoadID(EGO_ID)
        if not road or road.startswith(":"):
            return
        edges = self.route.edges
        if road == edges[self._edge_idx]:
            return
        try:
            idx = edges.index(road, self._edge_idx)
        except ValueError:
            return  # off route: keep the plan; the scorer sees the deviation
        self._edge_idx = idx
        if tuple(self.sim.vehicle.getRoute(EGO_ID)[self.sim.vehicle.getRouteIndex(EGO_ID):]) != tuple(edges[idx:]):
            try:
                self.sim.vehicle.setRoute(EGO_ID, edges[idx:])
            except self.sim.TraCIException:
                pass  # SUMO still holds the ego on the previous edge; retried on the next change

    def _read_actors(self) -> None:
        """Actors near the ego from the context subscription (vehicles and
        persons come back in one map)."""
        s = self.sim
        out: list[Actor] = []
        res = s.vehicle.getContextSubscriptionResults(EGO_ID) or {}
        scripted = self.events.observed() if self.events.actors else []
        scripted_ids = {a.id for a in scripted}
        for aid in sorted(res):
            if aid == EGO_ID or aid in scripted_ids:
                continue
            r = res[aid]
            if tc.VAR_POSITION not in r:
                continue  # announced but not yet on the network
            (px, py) = r[tc.VAR_POSITION]
            if tc.VAR_VEHICLECLASS in r:
                length, width, height = r[tc.VAR_LENGTH], r[tc.VAR_WIDTH], r[tc.VAR_HEIGHT]
                cls = BICYCLE if r[tc.VAR_VEHICLECLASS] == "bicycle" else VEHICLE
                lane = r.get(tc.VAR_LANE_ID, "")
            else:  # a person: its size does not change, ask once
                dims = self._person_dims.get(aid)
                if dims is None:
                    dims = self._person_dims[aid] = (s.person.getLength(aid), s.person.getWidth(aid),
                                                     s.person.getHeight(aid))
                length, width, height = dims
                cls, lane = PEDESTRIAN, ""
            cx, cy, yaw = coupling.sumo_vehicle_to_centre(px, py, r[tc.VAR_ANGLE], length)
            out.append(Actor(aid, cls, cx, cy, yaw, length, width, height, r[tc.VAR_SPEED], r[tc.VAR_TYPE], lane))
        ex, ey = self.plant.box_centre()
        r2 = self.cfg.sense_radius_m ** 2
        out.extend(a for a in scripted if (a.x - ex) ** 2 + (a.y - ey) ** 2 <= r2)
        self.actors = out

    def _update_progress(self) -> None:
        cx, cy = self.plant.box_centre()
        lo = max(0, self._route_idx - 5)
        hi = self._route_idx + 40
        s, lat, seg = geometry.project(self.route.points, self.route.s, np.array([cx, cy]), lo, hi)
        self._route_idx = seg
        self.route_s = s
        self.lateral_m = lat

    def route_frame_to_map(self, s: float, d: float) -> tuple[float, float, float]:
        return route_to_map(self.route, s, d)

    def event_log(self) -> list[dict]:
        """One entry per scripted event: id, type, ability, trigger_m,
        place_m, triggered_t (None until triggered), actors (SUMO ids)."""
        return self.events.log

    # ------------------------------------------------------ observation
    def ego_state(self) -> EgoState:
        x = self.plant.state.x
        p = self.cfg.vehicle
        cx, cy = self.plant.box_centre()
        return EgoState(float(x[S.PX]), float(x[S.PY]), float(x[S.PHI]), float(x[S.VX]), float(x[S.VY]),
                        float(x[S.OMEGA]), float(self.plant.state.accel), float(self.plant.state.steer),
                        p.length_m, p.width_m, p.height_m, cx, cy)

    def observe(self) -> Observation:
        ego = self.ego_state()
        r = self.route
        i0 = self._route_idx
        i1 = r.index_at(self.route_s + self.cfg.lookahead_m) + 1
        ahead = r.points[i0:i1]
        heading_err = float(geometry.wrap_angle(ego.yaw - r.yaw[i0]))
        front_s = self.route_s + ego.length / 2.0
        horizon = front_s + self.cfg.lookahead_m
        lights = []
        tls_states: dict[str, str] = {}
        for l in r.lights:
            if front_s - 1.0 <= l.s <= horizon:  # just past the line still counts (red-light check)
                st = tls_states.get(l.tls_id)
                if st is None:
                    st = tls_states[l.tls_id] = self.sim.trafficlight.getRedYellowGreenState(l.tls_id)
                state = st[l.link_index] if l.link_index < len(st) else "o"
                lights.append(LightAhead(l.tls_id, l.link_index, state, float(l.s - front_s), float(l.xy[0]), float(l.xy[1])))
        stops = [StopAhead(x.junction_id, x.allway, float(x.s - front_s), float(x.xy[0]), float(x.xy[1]))
                 for x in r.stops if front_s - 1.0 <= x.s <= horizon]
        junctions = []
        for j in r.junctions:
            if j.s_exit >= front_s - ego.length and j.s_entry <= horizon:
                state = j.link_state
                if j.tls:  # a signal: the link's current colour (G, g, y, r)
                    st = tls_states.get(j.tls_id)
                    if st is None:
                        st = tls_states[j.tls_id] = self.sim.trafficlight.getRedYellowGreenState(j.tls_id)
                    state = st[j.link_index] if 0 <= j.link_index < len(st) else "o"
                junctions.append(JunctionAhead(j.junction_id, state, float(j.s_entry - front_s),
                                               float(j.s_exit - front_s), j.tls, j.via_lane))
        lane_id = self.sim.vehicle.getLaneID(EGO_ID)
        lane = self.net.lanes.get(lane_id)
        return Observation(
            t=self.t, ego=ego, route_s=float(self.route_s), route_length_m=r.length_m, route_ahead=ahead,
            lateral_offset_m=float(self.lateral_m), heading_error_rad=heading_err,
            speed_limit_mps=float(r.speed_mps[i0]), actors=list(self.actors), lights=lights, stops=stops,
            junctions=junctions, in_junction=bool(r.in_junction(self.route_s) or lane_id.startswith(":")),
            lane_id=lane_id, lane_width_m=lane.width_m if lane else 0.0, network=self.net, route=r,
        )
