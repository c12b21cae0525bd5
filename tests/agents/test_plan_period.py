"""An agent that plans less often than it controls (issue 27): between two plans the controller reads the last
one as it reads from where the ego is then (``planner_output.carry_plan``)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from fusionassurance.agents.base import Planner, PlannerAgent
from fusionassurance.control.factory import make_controller
from fusionassurance.core.planner_output import (Obstacle, PlannerOutput, Pose2D, carry_plan, encode_obstacles,
                                                 speed_waypoints)


def _straight(v: float, **kw) -> PlannerOutput:
    t = 0.5 * np.arange(1, 11)
    return PlannerOutput(waypoints_m=np.stack([v * t, np.zeros(10)], 1), **kw)


def test_a_constant_speed_plan_read_after_the_ego_drove_along_it_is_the_same_plan():
    plan = _straight(5.0, bev=encode_obstacles([Obstacle(10.2, 0.3, 0.0, 4.5, 1.9, 0.0)]), p_red_light=0.7)
    later = carry_plan(plan, Pose2D(0.0, 0.0, 0.0), Pose2D(0.5, 0.0, 0.0), 0.1)
    np.testing.assert_allclose(later.waypoints_m, plan.waypoints_m, atol=1e-9)
    (ob,) = later.obstacles()
    assert (ob.x, ob.y) == pytest.approx((9.7, 0.3)) and later.p_red_light == 0.7
    # a plan that slows down: the new first waypoint is where the old trajectory is 0.6 s after it was made
    t = np.concatenate([[0.0], 0.5 * np.arange(1, 11)])
    s = 6.0 * t - 0.3 * t**2  # from 6 m/s at 0.6 m/s^2
    slowing = PlannerOutput(waypoints_m=np.stack([s[1:], np.zeros(10)], 1))
    moved = carry_plan(slowing, Pose2D(0.0, 0.0, 0.0), Pose2D(0.6, 0.0, 0.0), 0.1)
    want = np.interp(t[1:] + 0.1, t, s) - 0.6
    want[-1] = s[-1] + 0.1 * (s[-1] - s[-2]) / 0.5 - 0.6  # past the end: on at the last interval's speed
    np.testing.assert_allclose(moved.waypoints_m[:, 0], want, atol=1e-9)


def test_a_carried_plan_is_in_the_ego_frame_of_now_and_its_objects_where_they_are_predicted():
    car = Obstacle(8.0, -2.0, 0.0, 4.5, 1.9, 2.0)  # driving along the ego's x at 2 m/s
    plan = _straight(4.0, bev=encode_obstacles([car]))
    # the ego turned left by 90 degrees on the spot (yaw pi/2): ego x is the old y
    later = carry_plan(plan, Pose2D(10.0, 5.0, 0.0), Pose2D(10.0, 5.0, math.pi / 2), 0.5)
    (ob,) = later.obstacles()
    assert (ob.x, ob.y) == pytest.approx((-2.0, -9.0), abs=1e-3)  # (8 + 2 * 0.5, -2) seen from the turned ego
    assert ob.yaw == pytest.approx(-math.pi / 2, abs=1e-3) and ob.speed == pytest.approx(2.0)
    assert later.waypoints_m[0] == pytest.approx((0.0, -4.0 * (0.5 + 0.5)))  # 0.5 s of the plan later
    # a target-speed plan keeps its speed and samples its path at it from the new pose
    path = np.stack([2.0 * np.arange(1, 11), np.zeros(10)], 1)
    sp = PlannerOutput(waypoints_m=speed_waypoints(path, 3.0), path_m=path, target_speed_mps=3.0,
                       target_speed_confidence=0.9)
    on = carry_plan(sp, Pose2D(0.0, 0.0, 0.0), Pose2D(0.3, 0.0, 0.0), 0.1)
    # (resampled 2 m apart from the ego, as the path format is; its last point the old end)
    assert on.target_speed_mps == 3.0 and on.path_m[0] == pytest.approx((2.0, 0.0)) and on.path_m[-1, 0] == pytest.approx(19.7)
    np.testing.assert_allclose(on.waypoints_m, speed_waypoints(on.path_m, 3.0))


class _Counting(Planner):
    def __init__(self):
        self.calls = 0

    def plan(self, obs):
        self.calls += 1
        return _straight(5.0)


def _obs(t, x):
    ego = SimpleNamespace(x=x, y=0.0, yaw=0.0, vx=5.0, vy=0.0, omega=0.0)
    return SimpleNamespace(t=t, ego=ego)


@pytest.mark.parametrize("period", [1, 2, 3])
def test_the_planner_runs_every_plan_period_steps(period):
    planner = _Counting()
    agent = PlannerAgent(planner, make_controller("pid"), plan_period=period)
    agent.reset()
    for k in range(6):
        agent.act(_obs(0.1 * k, 0.5 * k))
        assert "carry_plan" in agent.timings_ms() or k % period == 0
    assert planner.calls == -(-6 // period)
    # between plans it reads the last one from where the ego is: still 5 m/s straight ahead
    np.testing.assert_allclose(agent.last_plan.planned_speeds_mps(), 5.0, atol=1e-9)
