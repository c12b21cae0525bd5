"""The one place SUMO's conventions meet ours, checked on paper and live.

Tolerance of the live checks: libsumo hands moveToXY's doubles straight
back from getPosition/getAngle when keepRoute bit 1 (exact position) is set;
measured here the difference is exactly 0.0 (no 0.01 m rounding: that only
happens in TraCI/XML outputs with limited precision). 1e-6 m / 1e-6 deg
leaves room for float noise and would catch any real offset (a centre vs
front-bumper mix-up is metres; a degree/radian mix-up is tens of degrees)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fusionassurance.agents.expert import ExpertAgent
from fusionassurance.core.command import Command
from fusionassurance.core.vehicle import StateIndex as S
from fusionassurance.core.vehicle import VehicleParams
from fusionassurance.world import coupling
from fusionassurance.world.simulation import EGO_ID, World, WorldConfig

P = VehicleParams()


@pytest.mark.parametrize("yaw,angle", [(0.0, 90.0), (math.pi / 2, 0.0), (math.pi, 270.0), (-math.pi, 270.0),
                                       (-math.pi / 2, 180.0), (math.pi / 4, 45.0), (3 * math.pi / 4, 315.0)])
def test_known_angles(yaw, angle):
    # east = 90, north = 0, west = 270, south = 180 (navigational, clockwise)
    assert coupling.yaw_to_sumo_angle(yaw) == pytest.approx(angle, abs=1e-9)
    back = coupling.sumo_angle_to_yaw(angle)
    assert math.cos(back) == pytest.approx(math.cos(yaw), abs=1e-12)
    assert math.sin(back) == pytest.approx(math.sin(yaw), abs=1e-12)


def test_angle_round_trips_and_ranges():
    for yaw in np.linspace(-math.pi, math.pi, 73, endpoint=False):
        a = coupling.yaw_to_sumo_angle(yaw)
        assert 0.0 <= a < 360.0
        assert coupling.sumo_angle_to_yaw(a) == pytest.approx(yaw, abs=1e-9)
    for a in np.linspace(0.0, 360.0, 91, endpoint=False):
        y = coupling.sumo_angle_to_yaw(a)
        assert -math.pi <= y < math.pi
        assert coupling.yaw_to_sumo_angle(y) == pytest.approx(a, abs=1e-9)
    # unwrapped inputs are wrapped
    assert coupling.yaw_to_sumo_angle(2 * math.pi + 0.1) == pytest.approx(coupling.yaw_to_sumo_angle(0.1))
    assert coupling.sumo_angle_to_yaw(450.0) == pytest.approx(0.0, abs=1e-12)
    assert coupling.sumo_angle_to_yaw(-90.0) == pytest.approx(-math.pi, abs=1e-12)


def test_front_bumper_and_centre_conversions():
    # heading north-east, 4.6 m vehicle with its bumper at (10, 20)
    yaw = math.radians(45.0)
    cx, cy, y2 = coupling.sumo_vehicle_to_centre(10.0, 20.0, 45.0, 4.6)
    assert y2 == pytest.approx(yaw)
    assert (cx, cy) == pytest.approx((10.0 - 2.3 / math.sqrt(2), 20.0 - 2.3 / math.sqrt(2)))
    # heading east: the centre is half a length west of the bumper
    assert coupling.sumo_vehicle_to_centre(0.0, 0.0, 90.0, 4.0)[:2] == pytest.approx((-2.0, 0.0), abs=1e-12)
    # heading south
    assert coupling.sumo_vehicle_to_centre(0.0, 0.0, 180.0, 4.0)[:2] == pytest.approx((0.0, 2.0), abs=1e-12)
    # point_to_front and front_to_point are inverse
    for yaw in (0.3, -2.0, 3.1):
        fx, fy = coupling.point_to_front(1.0, 2.0, yaw, 2.243)
        assert math.hypot(fx - 1.0, fy - 2.0) == pytest.approx(2.243)
        assert coupling.front_to_point(fx, fy, yaw, 2.243) == pytest.approx((1.0, 2.0))
    # ego cog -> SUMO: bumper cog_to_front ahead, angle converted
    fx, fy, ang = coupling.ego_cog_to_sumo(5.0, 5.0, math.pi / 2, P.cog_to_front_m)
    assert (fx, fy, ang) == pytest.approx((5.0, 5.0 + P.cog_to_front_m, 0.0), abs=1e-12)


def test_vehicle_geometry_constants():
    assert P.cog_to_front_m == pytest.approx(P.lf_m + P.front_overhang_m)
    # the box centre is cog_to_centre ahead of the cog, half a length behind the bumper
    assert P.cog_to_front_m - P.cog_to_centre_m == pytest.approx(P.length_m / 2)


def _bumper(plant):
    x = plant.state.x
    return (x[S.PX] + P.cog_to_front_m * math.cos(x[S.PHI]), x[S.PY] + P.cog_to_front_m * math.sin(x[S.PHI]))


def test_live_pose_and_route_sync(town01_net, town01_info, plan_town01):
    """Drive sw_s -> s_c -> c_n (left turn at s, straight over c) with the
    expert at density 0. Every step: SUMO's ego position is the plant's
    front bumper, its angle the converted yaw, its speed the plant's.
    SUMO's route is cut to one edge right after the start (as a moveToXY
    re-map does); the world must restore the remaining route edges when the
    ego crosses onto the next one, and keep them in sync from then on."""
    route = plan_town01(["sw_s", "s_c", "c_n"], depart_pos_m=120.0)
    assert route.edges == ["sw_s", "s_c", "c_n"]
    agent = ExpertAgent()
    agent.reset(route, 0)
    max_pos_err = max_ang_err = max_speed_err = 0.0
    roads_seen: list[str] = []
    synced_checks = 0
    yaws = []
    with World(route, town01_net, town01_info, seed=0, density=0.0, config=WorldConfig()) as world:
        world.start()
        sim = world.sim
        assert tuple(sim.vehicle.getRoute(EGO_ID)) == tuple(route.edges)
        sim.vehicle.setRoute(EGO_ID, ["sw_s"])  # the collapse moveToXY causes
        cmd = Command(0.0, 0.0)
        for k in range(900):  # 45 s
            if k % 2 == 0:
                cmd = agent.act(world.observe())
            world.step(cmd)
            fx, fy = _bumper(world.plant)
            px, py = sim.vehicle.getPosition(EGO_ID)
            max_pos_err = max(max_pos_err, math.hypot(px - fx, py - fy))
            yaw = world.plant.state.x[S.PHI]
            yaws.append(yaw)
            d_ang = (sim.vehicle.getAngle(EGO_ID) - coupling.yaw_to_sumo_angle(yaw) + 180.0) % 360.0 - 180.0
            max_ang_err = max(max_ang_err, abs(d_ang))
            max_speed_err = max(max_speed_err, abs(sim.vehicle.getSpeed(EGO_ID) - world.plant.state.x[S.VX]))
            road = sim.vehicle.getRoadID(EGO_ID)
            if road.startswith(":"):
                continue
            if not roads_seen or roads_seen[-1] != road:
                roads_seen.append(road)
            if road != "sw_s":  # after the first edge change the world must have re-synced
                idx = route.edges.index(road)
                remaining = sim.vehicle.getRoute(EGO_ID)[sim.vehicle.getRouteIndex(EGO_ID):]
                assert tuple(remaining) == tuple(route.edges[idx:]), (world.t, road, remaining)
                synced_checks += 1
        final_s = world.route_s
    assert max_pos_err < 1e-6
    assert max_ang_err < 1e-6
    assert max_speed_err < 1e-6
    assert roads_seen == ["sw_s", "s_c", "c_n"]
    assert synced_checks > 100  # both later edges were checked over many steps
    # it really turned left (east -> north) and got well onto c_n
    assert math.cos(yaws[0]) > 0.99 and math.sin(yaws[-1]) > 0.99
    assert final_s > 300.0


def test_a_disconnected_walk_does_not_end_the_simulation(town01_net, town01_info, plan_town01):
    """SUMO's striping model raises "Disconnected walk for person" (fatal to a
    libsumo simulation) when a walk's next edge cannot be reached across a
    junction; findIntermodalRoute returns such walks now and then. The world
    runs SUMO with --ignore-route-errors: the person moves on and the route
    goes on."""
    route = plan_town01(["sw_s", "s_c", "c_n"], depart_pos_m=120.0)
    with World(route, town01_net, town01_info, seed=0, density=0.0, config=WorldConfig()) as world:
        world.start()
        sim = world.sim
        sim.person.add("lost", "c_e", 0.0, depart=-3)
        sim.person.appendWalkingStage("lost", ["c_e", "nw_n"], arrivalPos=-1)  # c_e and nw_n do not meet
        t_end = sim.simulation.getTime() + 300.0  # the walk reaches the gap at about 130 s
        sim.simulationStep(t_end)  # raised FatalTraCIError before
        assert sim.simulation.getTime() == pytest.approx(t_end)
        world.step(Command(0.0, 0.0))  # and the world still steps
