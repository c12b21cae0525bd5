"""The oracle adapter (Observation -> PlannerOutput) and the oracle agents."""

import math

import numpy as np
import pytest

from fusionassurance.agents.oracle import DegradeConfig, OracleAdapter, OracleAgent
from fusionassurance.agents.registry import make_agent
from fusionassurance.core.errors import ConfigError
from fusionassurance.world.observation import Actor, EgoState, LightAhead, Observation, StopAhead


def observation(speed=6.0, yaw=0.0, actors=(), lights=(), stops=(), in_junction=False):
    c, s = math.cos(yaw), math.sin(yaw)
    ego = EgoState(x=100.0, y=50.0, yaw=yaw, vx=speed, vy=0.0, omega=0.0, accel=0.0, steer=0.0, length=4.9,
                   width=2.0, height=1.5, cx=100.0 - 0.2 * c, cy=50.0 - 0.2 * s)
    d = np.arange(0.0, 80.0)
    route = np.stack([100.0 + d * c, 50.0 + d * s], axis=1)
    return Observation(t=0.0, ego=ego, route_s=0.0, route_length_m=80.0, route_ahead=route, lateral_offset_m=0.0,
                       heading_error_rad=0.0, speed_limit_mps=13.9, actors=list(actors), lights=list(lights),
                       stops=list(stops), in_junction=in_junction)


def car_at(x_ego, y_ego, yaw=0.0, speed=0.0, ego_yaw=0.0, cls="vehicle"):
    c, s = math.cos(ego_yaw), math.sin(ego_yaw)
    return Actor("a", cls, 100.0 + c * x_ego - s * y_ego, 50.0 + s * x_ego + c * y_ego, ego_yaw + yaw, 4.6, 1.9, 1.5,
                 speed)


def test_free_road_waypoints_at_cruise_speed():
    plan = OracleAdapter().plan(observation(yaw=0.7))
    np.testing.assert_allclose(plan.planned_speeds_mps(), 6.0, atol=1e-6)
    np.testing.assert_allclose(plan.waypoints_m[:, 1], 0.0, atol=1e-6)  # ego frame: straight ahead
    assert (plan.p_red_light, plan.p_stop_sign, plan.p_junction) == (0.0, 0.0, 0.0)
    assert plan.obstacles() == []


def test_red_light_sets_probability_and_stops_waypoints_before_the_line():
    light = LightAhead("tls", 0, "r", 12.0, 112.0, 50.0)
    plan = OracleAdapter().plan(observation(lights=[light]))
    assert plan.p_red_light == 1.0
    assert plan.waypoints_m[-1, 0] <= 12.0 - 1.0 + 0.05  # front bumper 1 m before the line
    far = OracleAdapter().plan(observation(lights=[LightAhead("tls", 0, "r", 30.0, 130.0, 50.0)]))
    assert far.p_red_light == 0.0 and far.waypoints_m[-1, 0] < 30.0
    green = OracleAdapter().plan(observation(lights=[LightAhead("tls", 0, "G", 12.0, 112.0, 50.0)]))
    assert green.p_red_light == 0.0 and green.waypoints_m[-1, 0] > 25.0


def test_stop_sign_and_junction_probabilities():
    ad = OracleAdapter()
    plan = ad.plan(observation(stops=[StopAhead("j1", False, 6.0, 106.0, 50.0)], in_junction=True))
    assert plan.p_stop_sign == 1.0 and plan.p_junction == 1.0 and plan.p_on_road == 0.0
    stopped = ad.plan(observation(speed=0.0, stops=[StopAhead("j1", False, 1.5, 101.5, 50.0)]))
    assert stopped.p_stop_sign == 0.0  # served: a full stop at the line
    assert stopped.waypoints_m[-1, 0] > 5.0  # and it may go on


def test_leading_actor_stops_waypoints_behind_it_and_appears_in_bev():
    plan = OracleAdapter().plan(observation(yaw=-1.0, actors=[car_at(15.0, 0.3, ego_yaw=-1.0)]))
    assert plan.waypoints_m[-1, 0] < 15.0 - 2.3 - 2.2
    (ob,) = plan.obstacles()
    assert (ob.x, ob.y, ob.yaw) == pytest.approx((15.0, 0.3, 0.0), abs=1e-4)
    beside = OracleAdapter().plan(observation(actors=[car_at(15.0, 3.5)]))
    assert beside.waypoints_m[-1, 0] > 25.0  # a car in the next lane does not stop the plan


def test_degradation_is_seeded():
    obs = observation(actors=[car_at(8.0, 3.5), car_at(14.0, -3.5)])
    deg = DegradeConfig(position_noise_m=0.3, yaw_noise_rad=0.05, ghost_rate=2.0, drop_rate=0.3)
    a = OracleAdapter(degrade=deg, seed=3).plan(obs)
    b = OracleAdapter(degrade=deg, seed=3).plan(obs)
    c = OracleAdapter(degrade=deg, seed=4).plan(obs)
    np.testing.assert_array_equal(a.bev, b.bev)
    assert not np.array_equal(a.bev, c.bev)
    assert OracleAdapter(degrade=DegradeConfig(drop_rate=1.0)).plan(obs).obstacles() == []
    ghosts = [len(OracleAdapter(degrade=DegradeConfig(ghost_rate=3.0), seed=s).plan(observation()).obstacles())
              for s in range(20)]
    assert 1.5 < np.mean(ghosts) < 4.5


def test_anomalous_trajectory_case1():
    deg = DegradeConfig(anomalous_trajectory=True)
    plan = OracleAdapter(degrade=deg).plan(observation(speed=4.0, actors=[car_at(8.0, 2.5)]))
    wp = plan.waypoints_m
    assert np.hypot(*wp[0]) == pytest.approx(4.0)  # first waypoint 4 m ahead
    assert np.all(wp[:, 1] > 0.0)  # skewed towards the vehicle (on the left)
    nominal = OracleAdapter(degrade=deg).plan(observation(speed=4.0))
    np.testing.assert_allclose(nominal.waypoints_m[:, 1], 0.0, atol=1e-6)  # no vehicle near: unchanged


def test_bad_degrade_field_names_it():
    with pytest.raises(ConfigError) as err:
        OracleAgent(preset="mpc_pf", planner="rules", degrade={"drop_rat": 0.1})
    assert err.value.field == "drop_rat" and err.value.source == "degrade"
    with pytest.raises(ConfigError):
        make_agent("rules-oracle-pid", degrade={"drop_rate": 2.0})


@pytest.mark.parametrize("name", ["rules-oracle-pid", "rules-oracle-interfuser", "rules-oracle-mpc", "rules-oracle-mpc-pf"])
def test_agents_act_and_brake_for_red(name):
    agent = make_agent(name)
    agent.reset(None, seed=0)
    go = agent.act(observation(speed=3.0))
    assert math.isfinite(go.accel) and abs(go.steer) < 0.05 and go.accel > -0.5
    agent.reset(None, seed=0)
    red = agent.act(observation(speed=6.0, lights=[LightAhead("tls", 0, "r", 10.0, 110.0, 50.0)]))
    assert red.accel < -1.0
    assert agent.debug_info()["p_red_light"] == 1.0
