"""The oracle adapter and the MPC's field in closed loop: the three fixes of
issue 5's integration (what weighs the potential field, who decides to pass
a standing car, when a stop sign is cleared). Each test drives or plans a
situation that failed before the fix."""

import dataclasses
import math

import numpy as np
import pytest

from fusionassurance.agents.oracle import OracleAdapter, OracleConfig, box_distance
from fusionassurance.agents.registry import make_agent
from fusionassurance.control.settings import load_preset
from fusionassurance.control.factory import make_controller
from fusionassurance.control.mpc_controller import MpcController, relevant_obstacles
from fusionassurance.control.scripted import ScriptedActor, ScriptedScene, run_closed_loop, straight_route
from fusionassurance.core.planner_output import Obstacle
from fusionassurance.world.observation import Actor, EgoState, JunctionAhead, Observation, StopAhead

FRONT_M = 2.45  # centre of mass to front bumper of the default vehicle (approximately)


def road_observation(x=0.0, speed=6.0, t=0.0, actors=(), stops=(), junctions=(), in_junction=False, length=300.0):
    """Ego at (x, 0) heading +x on a straight road along the x axis."""
    ego = EgoState(x=x, y=0.0, yaw=0.0, vx=speed, vy=0.0, omega=0.0, accel=0.0, steer=0.0, length=4.9,
                   width=2.0, height=1.5, cx=x - 0.2, cy=0.0)
    d = np.arange(0.0, max(length - x, 2.0))
    route = np.stack([x + d, np.zeros_like(d)], axis=1)
    return Observation(t=t, ego=ego, route_s=x, route_length_m=length, route_ahead=route, lateral_offset_m=0.0,
                       heading_error_rad=0.0, speed_limit_mps=13.9, actors=list(actors), stops=list(stops),
                       junctions=list(junctions), in_junction=in_junction)


def car(aid, x, y=0.0, yaw=0.0, speed=0.0, cls="vehicle", length=4.6, width=1.9):
    return Actor(aid, cls, x, y, yaw, length, width, 1.5, speed)


def planned_stop_m(plan):
    """How far ahead the plan's last waypoint lies [m]."""
    return float(plan.waypoints_m[-1, 0])


# ------------------------------------------- fix 1: what weighs the field
def _reference(speed=6.0, n=21, dt=0.1):
    s = speed * dt * np.arange(n)
    return np.stack([s, np.zeros(n), np.zeros(n)], axis=1), dt * np.arange(n)


def test_field_keeps_only_obstacles_in_the_way():
    path, times = _reference()
    obs = {
        "standing_in_lane": Obstacle(8.0, 0.0, 0.0, 4.6, 1.9),
        "oncoming_cutting_in": Obstacle(25.0, 1.0, math.pi, 4.6, 1.9, 6.0),
        "next_lane_alongside": Obstacle(2.0, 3.3, 0.0, 4.6, 1.9, 6.0),
        "next_lane_oncoming": Obstacle(20.0, 3.3, math.pi, 4.6, 1.9, 6.0),
        "following_behind": Obstacle(-9.0, 0.0, 0.0, 4.6, 1.9, 8.0),
        "parked_beyond_kerb": Obstacle(10.0, -3.2, 0.0, 4.6, 1.9),
        "crossing_gone_before_we_get_there": Obstacle(15.0, 3.0, math.pi / 2, 4.6, 1.9, 8.0),
    }
    keep = relevant_obstacles(list(obs.values()), path, times, 1.0, 0.8, (0.0, 0.0, 0.0), 2.45)
    got = {k for k, v in zip(obs, keep) if v}
    assert got == {"standing_in_lane", "oncoming_cutting_in"}


@pytest.mark.parametrize("p_junction", [0.0, 1.0])
def test_mpc_pf_stays_in_lane_with_traffic_beside_and_behind(p_junction):
    # a car alongside in the next lane, one oncoming in its own lane, one
    # following us: none is in the way, so the field must not push the ego out
    # of its lane, not even in a junction where eq. (7)-(8) triple K_o and
    # weaken the tracking
    actors = [ScriptedActor(-1.0, 3.3, 0.0, speed=6.0), ScriptedActor(60.0, 3.3, math.pi, speed=6.0),
              ScriptedActor(-11.0, 0.0, 0.0, speed=6.5)]
    scene = ScriptedScene(straight_route(200), start_speed_mps=6.0, actors=actors,
                          p_junction=lambda t: p_junction)
    r = run_closed_loop(make_controller("mpc_pf"), scene, 6.0)
    assert np.abs(r.states[:, 1]).max() < 0.3
    assert r.states[:, 3].min() > 5.0


@pytest.mark.parametrize("offset_m", [0.0, -0.5])
def test_mpc_pf_passes_a_standing_car_when_the_next_lane_is_free(offset_m):
    # the planner's waypoints run along the route through the standing car
    # (fix 2): the field steers the ego round it, on the left, and it goes on
    scene = ScriptedScene(straight_route(200), start_speed_mps=5.0, actors=[ScriptedActor(30.0, offset_m, 0.0)])
    r = run_closed_loop(make_controller("mpc_pf"), scene, 14.0)
    assert not r.collided and r.min_gap_m > (0.3 if offset_m else 0.03)
    assert r.states[:, 1].max() > 1.5 and r.states[:, 1].min() > -0.3  # round it on the left
    assert r.states[-1, 0] > 45.0  # past the car
    assert abs(r.states[-1, 1]) < 1.0  # and back in its lane


def test_a_car_centred_in_the_lane_needs_the_second_start():
    # eq. (2) is symmetric about a car centred in the lane: its gradient never
    # picks a side, and a warm-started solve stays behind the car for good
    cfg = load_preset("mpc_pf")
    cfg = dataclasses.replace(cfg, potential_field=dataclasses.replace(cfg.potential_field, pass_multistart=False))
    scene = ScriptedScene(straight_route(200), start_speed_mps=5.0, actors=[ScriptedActor(30.0, 0.0, 0.0)])
    r = run_closed_loop(MpcController(cfg), scene, 14.0)
    assert not r.collided and r.final_speed_mps < 0.2 and r.states[-1, 0] < 30.0 - 2.3 - 2.0


def test_no_pass_start_while_the_next_lane_is_busy():
    # an oncoming car in the next lane, inside the BEV map: the controller does not
    # start a pass (it may still be pushed by the field, but never to the left into it)
    scene = ScriptedScene(straight_route(200), start_speed_mps=5.0,
                          actors=[ScriptedActor(30.0, 0.0, 0.0), ScriptedActor(47.0, 3.3, math.pi, speed=6.0)])
    r = run_closed_loop(make_controller("mpc_pf"), scene, 6.0)
    assert not r.collided and r.states[:, 1].max() < 0.5


@pytest.mark.parametrize("preset", ["pid", "interfuser"])
def test_rule_based_controllers_stop_behind_a_standing_car(preset):
    # their published rule: stop behind an obstacle in the path, whatever the waypoints say
    scene = ScriptedScene(straight_route(200), start_speed_mps=5.0, actors=[ScriptedActor(30.0, 0.0, 0.0)])
    r = run_closed_loop(make_controller(preset), scene, 12.0)
    assert not r.collided and r.final_speed_mps < 0.2 and r.states[-1, 0] < 30.0 - 2.3 - 2.0


# ----------------------------------- fix 2: who decides to pass a standing car
def test_box_distance():
    pts = np.array([[0.0, 0.0], [0.0, 3.0], [5.0, 0.0], [10.0, 10.0]])
    d = box_distance(pts, Obstacle(0.0, 0.0, math.pi / 2, 4.0, 2.0))  # 2 x 4 m box, long along y
    np.testing.assert_allclose(d, [0.0, 1.0, 4.0, math.hypot(9.0, 8.0)])


def test_plan_goes_on_past_a_car_standing_alone_but_waits_for_a_queue():
    ad = OracleAdapter()
    parked = car("p", 30.0)
    first = ad.plan(road_observation(t=0.0, actors=[parked]))
    assert planned_stop_m(first) < 30.0 - 2.3 - 3.0  # just stopped: it may drive off; the plan waits
    later = ad.plan(road_observation(t=5.0, actors=[parked]))
    assert planned_stop_m(later) > 25.0  # standing alone 5 s: waypoints along the route
    assert ad.limit == ""
    near = OracleAdapter()
    for t in (0.0, 5.0):
        plan = near.plan(road_observation(t=t, actors=[car("p", 12.0)]))
    assert planned_stop_m(plan) > 20.0
    (ob,) = plan.obstacles()  # the controller still sees it on the BEV map
    assert ob.x == pytest.approx(12.0, abs=1e-3)

    queue = OracleAdapter()
    for t in (0.0, 5.0):
        plan = queue.plan(road_observation(t=t, actors=[parked, car("q", 38.0)]))
    assert planned_stop_m(plan) < 30.0 - 2.3 - 3.0  # something stands beyond it: a queue, wait

    signal = OracleAdapter()
    stop = StopAhead("j", False, 36.0, 38.5, 0.0)
    for t in (0.0, 5.0):
        plan = signal.plan(road_observation(t=t, speed=0.0, actors=[parked], stops=[stop]))
    assert planned_stop_m(plan) < 30.0 - 2.3 - 3.0  # waiting at a stop line: wait

    walker = OracleAdapter()
    for t in (0.0, 5.0):
        plan = walker.plan(road_observation(t=t, actors=[car("w", 20.0, cls="pedestrian", length=0.6, width=0.6)]))
    assert planned_stop_m(plan) < 20.0  # never plan through a pedestrian


def test_plan_follows_a_moving_leader():
    ad = OracleAdapter()
    for t in (0.0, 5.0):
        plan = ad.plan(road_observation(t=t, actors=[car("l", 20.0, speed=3.0)]))
    # the stop point behind it: its rear, the bumper gap, plus its speed x the headway
    assert planned_stop_m(plan) < 20.0 - 2.3 - 2.2 - 3.0 + 3.0 * 1.0 + 0.5
    assert OracleAdapter().plan(road_observation()).waypoints_m[-1, 0] > 25.0


# ------------------------------------------------- fix 3: stop sign cleared
def test_stop_sign_is_visible_while_approaching_and_cleared_after_a_stop():
    ad = OracleAdapter()
    stop = lambda d: StopAhead("j1", False, d, 0.0, 0.0)  # noqa: E731
    assert ad.plan(road_observation(stops=[stop(20.0)])).p_stop_sign == 0.0  # not yet visible
    assert ad.plan(road_observation(stops=[stop(9.0)])).p_stop_sign == 1.0
    assert planned_stop_m(ad.plan(road_observation(speed=2.0, stops=[stop(6.0)]))) < 6.0
    # stood still 6 m before the line (InterFuser brakes as the waypoints shorten): cleared
    stood = ad.plan(road_observation(speed=0.0, stops=[stop(6.0)]))
    assert stood.p_stop_sign == 0.0 and planned_stop_m(stood) > 15.0
    assert ad.plan(road_observation(speed=1.0, stops=[stop(4.0)])).p_stop_sign == 0.0  # stays cleared
    assert OracleAdapter().plan(road_observation(speed=0.0, stops=[stop(14.0)])).p_stop_sign == 0.0
    assert "j1" not in OracleAdapter().stops_served


@pytest.mark.parametrize("name", ["rules-oracle-interfuser", "rules-oracle-pid", "rules-oracle-mpc-pf"])
def test_oracle_agents_stop_at_a_stop_sign_then_go_on(name):
    """Point-mass loop: the ego approaches a stop line 40 m ahead; each agent
    must stand still before it and cross it within 40 s (before the fix,
    InterFuser's controller stood 5-6 m short of the line for good: its
    safe distance from the converging waypoints fell below 3 m, and the
    adapter cleared the sign only within 3 m of the line)."""
    agent = make_agent(name)
    agent.reset(None, seed=0)
    x, v, line, dt = 0.0, 5.0, 40.0, 0.1
    stood_at, crossed_t = None, None
    for k in range(400):
        d = line - (x + FRONT_M)
        stops = [StopAhead("j1", False, d, line, 0.0)] if d > -1.0 else []
        cmd = agent.act(road_observation(x=x, speed=v, t=k * dt, stops=stops))
        v = max(0.0, v + cmd.accel * dt)
        x += v * dt
        if v < 0.05 and stood_at is None and d < 15.0:
            stood_at = d
        if x + FRONT_M > line and crossed_t is None:
            crossed_t = k * dt
            break
    assert stood_at is not None and stood_at < 10.0
    assert crossed_t is not None and crossed_t < 40.0


def test_d_safety_only_for_an_obstacle_ahead_of_the_front_bumper():
    # eq. (4)'s D_safety is the gap to the obstacle in the ego's moving
    # trajectory: a car the ego is already beside (passing it) is not in front
    # of it, and a zero gap to it must not lock the throttle
    from fusionassurance.control.mpc_controller import front_obstacle
    path = np.stack([np.arange(1.0, 31.0), np.zeros(30)], axis=1)
    ahead = Obstacle(12.0, 0.5, 0.0, 4.6, 1.9)
    beside = Obstacle(1.0, 1.5, 0.0, 4.6, 1.9)
    hit = front_obstacle([beside, ahead], path, 1.8, 30.0, min_rear_x_m=1.95)
    assert hit is not None and hit[0] is ahead
    assert front_obstacle([beside, ahead], path, 1.8, 30.0)[0] is beside  # without the rule


def test_a_planner_and_a_controller_compose_into_an_agent():
    """``PlannerAgent`` as docs/plugins.md shows it: a planner of one's own in front of a shipped
    controller; the controller gets the plan, a plan that says stop brakes, a non-finite command is
    replaced by braking and counted."""
    from fusionassurance.agents.base import Planner, PlannerAgent
    from fusionassurance.core.command import Command
    from fusionassurance.core.planner_output import WAYPOINT_COUNT, PlannerOutput

    class Standing(Planner):
        def plan(self, obs):
            return PlannerOutput(waypoints_m=np.zeros((WAYPOINT_COUNT, 2)))

    class MyAgent(PlannerAgent):
        def __init__(self):
            super().__init__(Standing(), make_controller("pid"))

    agent = MyAgent()
    agent.reset(None, 0)
    cmd = agent.act(road_observation(speed=6.0))
    assert isinstance(cmd, Command) and cmd.accel < 0.0  # a plan that stands: brake from 6 m/s
    assert isinstance(agent.last_plan, PlannerOutput) and set(agent.timings_ms()) == {"planner", "controller"}

    class Broken:
        def reset(self):
            pass

        def step(self, plan, ego):
            return Command(float("nan"), 0.0)

        def debug_info(self):
            return {}

    bad = PlannerAgent(Standing(), Broken())
    assert bad.act(road_observation()) == Command(-3.0, 0.0) and bad.nan_guard_info() == {"nan_guard": 1.0}
