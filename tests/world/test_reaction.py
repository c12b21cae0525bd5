"""SUMO traffic reacts to the moveToXY ego: followers brake behind it, a
junction foe on the minor (stop) approach waits for it, and the world's
yielding drivers and walkers stop for it where SUMO's lane model misses it."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fusionassurance.core.command import Command
from fusionassurance.world import geometry
from fusionassurance.world.settings import YieldSettings
from fusionassurance.world.simulation import EGO_ID, World, WorldConfig

WALKER_REMOVE_S = YieldSettings().walker_remove_s


def _pure_pursuit(obs, lookahead_m: float = 6.0) -> float:
    """Front-wheel angle that steers the rear axle onto the route point
    lookahead_m ahead (the ego's own geometry from VehicleParams)."""
    from fusionassurance.core.vehicle import VehicleParams

    p = VehicleParams()
    e = obs.ego
    rx, ry = e.x - p.lr_m * math.cos(e.yaw), e.y - p.lr_m * math.sin(e.yaw)
    route = obs.route
    tx, ty = route.points[route.index_at(obs.route_s - p.cog_to_centre_m - p.lr_m + lookahead_m)]
    alpha = math.atan2(ty - ry, tx - rx) - e.yaw
    return math.atan2(2.0 * p.wheelbase_m * math.sin(alpha), max(math.hypot(tx - rx, ty - ry), 1.0))


def _overlap(world, actor) -> bool:
    e = world.ego_state()
    mine = geometry.box_corners(e.cx, e.cy, e.yaw, e.length, e.width)
    return geometry.boxes_overlap(mine, geometry.box_corners(actor.x, actor.y, actor.yaw, actor.length, actor.width))


def test_follower_stops_behind_standing_ego(town01_net, town01_info, plan_town01):
    route = plan_town01(["sw_s", "s_c"], depart_pos_m=120.0)
    with World(route, town01_net, town01_info, seed=0, density=0.0, config=WorldConfig()) as world:
        world.start()
        sim = world.sim
        ego_lane = sim.vehicle.getLaneID(EGO_ID)
        sim.route.add("follower_route", ["sw_s", "s_c"])
        sim.vehicle.add("follower", "follower_route", typeID="car", depart="now", departPos="10",
                        departSpeed="10", departLane="best")
        speeds, gaps, lanes = [], [], set()
        for _ in range(300):  # 15 s, ego held standing
            world.step(Command(-6.0, 0.0))
            assert "follower" in sim.vehicle.getIDList()
            ego_front = sim.vehicle.getLanePosition(EGO_ID)
            f_front = sim.vehicle.getLanePosition("follower")
            gaps.append(ego_front - sim.vehicle.getLength(EGO_ID) - f_front)
            speeds.append(sim.vehicle.getSpeed("follower"))
            lanes.add(sim.vehicle.getLaneID("follower"))
            for a in world.actors:
                assert not _overlap(world, a), (world.t, a)
        ego_speed = world.plant.speed
        seen = {a.id for a in world.actors}
    assert lanes == {ego_lane}  # it stayed behind on the ego's lane (one lane each way)
    assert max(speeds) > 9.0  # it really came at speed
    assert min(gaps) > 0.5  # never touched the ego (bumper to bumper, SUMO lengths)
    assert gaps[-1] < 10.0  # ... and closed up behind it
    assert speeds[-1] < 0.05  # standing
    assert ego_speed == 0.0
    assert "follower" in seen  # and the world reports it as an actor


def _run_junction(town01_net, town01_info, plan_town01, ego_speed: float, steps: int):
    """Ego southbound on the main road nw_w -> w_sw straight through the
    priority_stop junction w; a car comes from the minor approach c_w and
    turns left onto w_sw (it has to cross and merge into the ego's lane),
    timed to reach its stop line ~2 s before the ego reaches the junction."""
    route = plan_town01(["nw_w", "w_sw"], depart_pos_m=110.0)
    jct = next(j for j in route.junctions if j.junction_id == "w")
    assert jct.link_state == "M"  # the ego has the major link
    log = []
    with World(route, town01_net, town01_info, seed=0, density=0.0, config=WorldConfig()) as world:
        world.start()
        sim = world.sim
        sim.route.add("foe_route", ["c_w", "w_sw"])
        sim.vehicle.add("foe", "foe_route", typeID="car", depart="now", departPos="100", departSpeed="8",
                        departLane="best")
        cmd = Command(0.0, 0.0)
        for k in range(steps):
            if k % 2 == 0:
                obs = world.observe()
                cmd = Command(float(np.clip(1.5 * (ego_speed - obs.ego.vx), -6.0, 3.0)), _pure_pursuit(obs))
            world.step(cmd)
            foe = next((a for a in world.actors if a.id == "foe"), None)
            overlap = foe is not None and _overlap(world, foe)
            log.append(dict(t=world.t, ego_s=world.route_s, ego_v=world.plant.speed, overlap=overlap,
                            foe_lane=sim.vehicle.getLaneID("foe"), foe_v=sim.vehicle.getSpeed("foe"),
                            foe_pos=sim.vehicle.getLanePosition("foe"), ego_lane=sim.vehicle.getLaneID(EGO_ID),
                            ego_pos=sim.vehicle.getLanePosition(EGO_ID)))
    return jct, log


def test_junction_foe_yields_to_ego_on_major_road(town01_net, town01_info, plan_town01):
    jct, log = _run_junction(town01_net, town01_info, plan_town01, ego_speed=8.0, steps=500)
    ego_len = 4.9
    before = [r for r in log if r["ego_s"] < jct.s_entry]
    passing = [r for r in log if jct.s_entry - 10.0 <= r["ego_s"] <= jct.s_exit + ego_len]
    assert before and passing
    # the foe arrives first and stands at its stop line while the ego approaches
    assert min(r["foe_v"] for r in before) < 0.05
    t_stand = next(r["t"] for r in before if r["foe_v"] < 0.05)
    t_ego_entry = before[-1]["t"]
    assert t_ego_entry - t_stand > 2.0  # it waited longer than a stop sign's own halt
    # it stays on its approach while the ego is within 10 m of / inside the junction
    assert all(r["foe_lane"].startswith("c_w_") for r in before)
    assert all(r["foe_lane"].startswith("c_w_") or r["foe_lane"].startswith(":w_") for r in passing)
    assert all(r["foe_lane"].startswith("c_w_") for r in passing if r["ego_s"] < jct.s_entry + 5.0)
    # no contact at any step
    assert not any(r["overlap"] for r in log)
    # the ego was not slowed (it never braked for the foe)
    assert min(r["ego_v"] for r in passing) > 7.5
    # the foe went after the ego: it ends up behind it on w_sw
    last = log[-1]
    assert last["foe_lane"] == last["ego_lane"] == "w_sw_1"
    assert last["ego_pos"] - ego_len - last["foe_pos"] > 2.0


def test_junction_control_foe_goes_when_ego_stands_far(town01_net, town01_info, plan_town01):
    """Control for the yield test: with the ego standing ~60 m before the
    junction, the same foe only halts at its stop line and then turns."""
    jct, log = _run_junction(town01_net, town01_info, plan_town01, ego_speed=0.0, steps=300)
    assert max(r["ego_s"] for r in log) < 1.0
    t_stand = next(r["t"] for r in log if r["foe_v"] < 0.05 and r["foe_lane"].startswith("c_w_"))
    t_enter = next(r["t"] for r in log if r["foe_lane"].startswith(":w_"))
    assert t_enter - t_stand < 2.0
    assert log[-1]["foe_lane"] == "w_sw_1"
    assert not any(r["overlap"] for r in log)


def test_rear_ending_a_standing_car_is_one_collision_at_contact(town01_net, town01_info, plan_town01):
    """The ego (held at ~5 m/s, no braking) runs into a car standing on its
    lane: the world reports the car's box centre (SUMO bumper minus half a
    length) and the monitor counts one collision, at the step the bumpers
    meet, although the ego keeps pushing through it."""
    from fusionassurance.scoring.monitor import RouteMonitor

    route = plan_town01(["sw_s", "s_c"], depart_pos_m=40.0)
    monitor = RouteMonitor(route.length_m)
    contact_t = None
    with World(route, town01_net, town01_info, seed=0, density=0.0, config=WorldConfig()) as world:
        world.start()
        sim = world.sim
        sim.route.add("blocker_route", ["sw_s", "s_c"])
        sim.vehicle.add("blocker", "blocker_route", typeID="car", depart="now", departPos="90", departSpeed="0",
                        departLane="best")
        sim.vehicle.setSpeedMode("blocker", 0)
        sim.vehicle.setSpeed("blocker", 0.0)
        for _ in range(300):
            v = world.plant.speed
            world.step(Command(float(np.clip(2.0 * (5.0 - v), -6, 3)), 0.0))
            monitor.update(world.t, world.ego_state(), world.route_s, world.lateral_m, world.actors)
            bx, by = sim.vehicle.getPosition("blocker")
            ex, _ = sim.vehicle.getPosition(EGO_ID)
            blen = sim.vehicle.getLength("blocker")
            if contact_t is None and ex >= bx - blen:  # our bumper reached its tail (both eastbound)
                contact_t = world.t
            b = next((a for a in world.actors if a.id == "blocker"), None)
            if b is not None:  # the centre is half a length behind SUMO's front bumper
                assert math.hypot(b.x - (bx - blen / 2.0), b.y - by) < 1e-9
                assert abs(b.yaw) < 1e-9 and b.length == pytest.approx(4.6)
    assert contact_t is not None and contact_t < 14.0
    assert len(monitor.collisions) == 1
    c = monitor.collisions[0]
    assert c.actor_id == "blocker" and c.actor_class == "vehicle" and c.ego_at_fault
    assert abs(c.t - contact_t) <= 0.051  # within one step of the geometric contact
    assert c.ego_speed_mps > 4.0 and c.actor_speed_mps < 0.05


def _oncoming_into_offlane_ego(town01_net, town01_info, plan_town01, yields: bool):
    """The ego stands on sw_s 1.8 m left of its lane centre, turned 20 degrees
    to the right: SUMO maps it (its front bumper) onto its own lane, but its rear corner reaches
    into the oncoming lane. A car comes down the oncoming lane s_sw at 10 m/s.
    Returns (closest approach [m] between the two boxes over 20 s, the car's
    final speed [m/s], whether the boxes ever overlapped)."""
    route = plan_town01(["sw_s", "s_c"], depart_pos_m=120.0)
    with World(route, town01_net, town01_info, seed=0, density=0.0,
               config=WorldConfig(traffic_yields_to_ego=yields)) as world:
        world.start()
        sim = world.sim
        e = world.ego_state()
        left = e.yaw + math.pi / 2.0
        world.plant.reset(e.x + 1.8 * math.cos(left), e.y + 1.8 * math.sin(left), e.yaw - math.radians(20.0), 0.0)
        world.step(Command(-6.0, 0.0))
        assert sim.vehicle.getLaneID(EGO_ID).startswith("sw_s")  # SUMO still has it on its own lane
        sim.route.add("oncoming_route", ["s_sw"])
        sim.vehicle.add("oncoming", "oncoming_route", typeID="car", depart="now", departPos="20",
                        departSpeed="10")
        closest, overlapped, speed = math.inf, False, None
        for _ in range(400):  # 20 s, the ego held standing
            world.step(Command(-6.0, 0.0))
            for a in world.actors:
                if a.id != "oncoming":
                    continue
                overlapped |= _overlap(world, a)
                e = world.ego_state()
                mine = geometry.box_corners(e.cx, e.cy, e.yaw, e.length, e.width)
                theirs = geometry.box_corners(a.x, a.y, a.yaw, a.length, a.width)
                closest = min(closest, _box_gap(mine, theirs))
                speed = a.speed
    return closest, speed, overlapped


def _box_gap(a, b) -> float:
    """Smallest corner-to-edge distance between two quads (0 when they overlap)."""
    if geometry.boxes_overlap(a, b):
        return 0.0

    def seg_dist(p, q0, q1):
        d = q1 - q0
        t = np.clip(np.dot(p - q0, d) / np.dot(d, d), 0.0, 1.0)
        return float(np.linalg.norm(p - (q0 + t * d)))

    return min(min(seg_dist(p, q[i], q[(i + 1) % 4]) for p in P for i in range(4)) for P, q in ((a, b), (b, a)))


def test_traffic_brakes_for_an_ego_across_its_lane(town01_net, town01_info, plan_town01):
    # SUMO alone does not see the ego's corner in the oncoming lane: the car drives into it
    _, _, overlapped = _oncoming_into_offlane_ego(town01_net, town01_info, plan_town01, yields=False)
    assert overlapped
    # with the world's yielding drivers it stops short of it and waits
    closest, speed, overlapped = _oncoming_into_offlane_ego(town01_net, town01_info, plan_town01, yields=True)
    assert not overlapped
    assert 0.3 < closest < 4.0, closest
    assert speed is not None and speed < 0.05


def _walker_into_ego_on_sidewalk(town01_net, town01_info, plan_town01, yields: bool, steps: int):
    """The ego stands on the sidewalk of sw_s (3.3 m right of its lane centre); a person walks along that
    sidewalk towards it. Returns, per step, (t, the person overlaps the ego, the person's speed)."""
    route = plan_town01(["sw_s", "s_c"], depart_pos_m=120.0)
    out = []
    with World(route, town01_net, town01_info, seed=0, density=0.0,
               config=WorldConfig(traffic_yields_to_ego=yields)) as world:
        world.start()
        sim = world.sim
        e = world.ego_state()
        right = e.yaw - math.pi / 2.0
        world.plant.reset(e.x + 3.3 * math.cos(right), e.y + 3.3 * math.sin(right), e.yaw, 0.0)
        world.step(Command(-6.0, 0.0))
        sim.person.add("walker", "sw_s", 100.0)  # the ego's box spans about 120-125 m along sw_s
        sim.person.appendWalkingStage("walker", ["sw_s"], 150.0)
        for _ in range(steps):
            world.step(Command(-6.0, 0.0))
            for a in world.actors:
                if a.id == "walker":
                    out.append((world.t, _overlap(world, a), a.speed))
    return out


def test_a_pedestrian_stops_for_an_ego_on_the_sidewalk_and_never_walks_through_it(town01_net, town01_info,
                                                                                   plan_town01):
    alone = _walker_into_ego_on_sidewalk(town01_net, town01_info, plan_town01, yields=False, steps=600)
    assert any(o for _, o, _ in alone)  # SUMO alone walks it through the ego
    steps = int((WALKER_REMOVE_S + 25.0) / 0.05)
    held = _walker_into_ego_on_sidewalk(town01_net, town01_info, plan_town01, yields=True, steps=steps)
    assert not any(o for _, o, _ in held)  # it never reaches the ego
    standing = [t for t, _, v in held if v < 0.01 and t > 1.0]
    # it stops short of the ego and waits, then is removed (as CARLA removes stuck actors), never walked through
    assert standing and standing[-1] - standing[0] >= WALKER_REMOVE_S - 1.0
    assert held[-1][0] < steps * 0.05 - 5.0, "the stuck walker was not removed"
