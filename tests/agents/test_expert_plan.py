"""The expert-plan oracle (issue 28): the expert's intended trajectory in the network's waypoint format and
timing, and the frame's training labels, as a perfect network would output them."""

from __future__ import annotations

import numpy as np
import pytest

from fusionassurance.agents.expert import ExpertAgent
from fusionassurance.agents.expert_plan import ExpertPlanner
from fusionassurance.agents.oracle import OracleAdapter, OracleAgent
from fusionassurance.agents.registry import make_agent
from fusionassurance.core.errors import ConfigError
from fusionassurance.core.planner_output import WAYPOINT_COUNT, Pose2D
from fusionassurance.running.episode import Episode, run_episode, setup_route
from fusionassurance.sensors.labels import frame_labels, future_waypoints
from fusionassurance.world.route import parse_route


@pytest.fixture(scope="module")
def short_setup(town01_net):
    spec = parse_route({"id": "short", "town": "town01", "via_edges": ["sw_s", "s_c"], "depart_pos_m": 120.0,
                        "density": 0.0, "seed": 3}, "<short>")
    return setup_route(spec, town01_net)


def test_the_waypoints_are_the_path_the_expert_then_drives(short_setup):
    """The expert drives a short route through a turn; at every step the planner (its own expert fed the same
    observations) rolls out what the expert means to do. The driven path, turned into waypoints as the
    training labels are (``future_waypoints``), is where those waypoints said it would be."""
    ep = Episode(short_setup, 3, 0.0, max_sim_s=60.0)
    expert, planner = ExpertAgent(), ExpertPlanner()
    expert.reset(short_setup.route, 3)
    planner.reset(short_setup.route, 3)
    ep.start()
    poses, plans, labels, left = [], [], [], []
    while not ep.done:
        obs = ep.observe()
        out = planner.plan(obs)
        plans.append(out)
        labels.append(frame_labels(obs))
        poses.append((obs.ego.x, obs.ego.y, obs.ego.yaw))
        left.append(obs.route_length_m - obs.route_s)
        ep.step(expert.act(obs))
    ep.close()
    assert ep.outcome == "completed"
    poses = np.array(poses)
    # steps with 5 s of driven future, before the route's end is in sight (the plan runs on past the end,
    # where the expert stops)
    steps = [k for k in range(len(poses) - 51) if left[k] > 60.0]
    err = np.array([np.hypot(*(plans[k].waypoints_m - future_waypoints(Pose2D(*poses[k]), poses[k + 1:, :2],
                                                                        0.1)).T) for k in steps])
    assert err.shape == (len(steps), WAYPOINT_COUNT) and len(steps) > 150
    mean = err.mean(axis=0)
    # the plan's error grows with its horizon (the plant's actuator lag, the turn), within a metre at 5 s
    assert mean[0] < 0.1 and mean[4] < 0.5 and mean[-1] < 1.0, np.round(mean, 3)
    # the rest of the output is the frame's training labels
    for out, lab in zip(plans, labels):
        assert np.array_equal(out.bev, lab["bev_objects"])
        assert (out.p_red_light, out.p_stop_sign, out.p_junction) == (lab["red_light"], lab["stop_sign"],
                                                                      lab["junction"])
    assert any(p.p_junction == 1.0 for p in plans)  # the route turns through a junction


def test_the_oracle_rows_are_the_expert_plan_and_the_rules_rows_keep_the_rule_based_planner(short_setup):
    assert isinstance(make_agent("rules-oracle-mpc-pf").planner, OracleAdapter)
    assert isinstance(make_agent("oracle").planner, ExpertPlanner)
    agent = make_agent("oracle-pid")
    assert isinstance(agent.planner, ExpertPlanner)
    rec = run_episode(short_setup, "oracle-pid", seed=3, density=0.0)
    assert rec["status"] == "completed" and rec["driving_score"] == 100.0, rec["reason"]
    with pytest.raises(ConfigError, match="planner"):
        OracleAgent(preset="pid", planner="nope")
    with pytest.raises(ConfigError) as exc:
        OracleAgent(preset="pid", planner="expert", degrade={"drop_rate": 0.1})
    assert exc.value.source == "degrade"



def test_the_path_label_leads_back_to_the_lane_from_a_pose_beside_it(short_setup):
    """``plan_path`` (the path label of every recorded frame, on-policy frames included): from the ego's pose it
    follows the route; from a pose 1 m to the left of it, the expert's steering law brings the path back to the
    lane's centre within 8 m."""
    import dataclasses

    from fusionassurance.agents.expert_plan import plan_path
    from fusionassurance.core.planner_output import PATH_COUNT, PATH_SPACING_M
    from fusionassurance.world import geometry

    ep = Episode(short_setup, 3, 0.0, max_sim_s=10.0)
    ep.start()
    obs = ep.observe()
    ep.close()
    expert = ExpertAgent()
    expert.reset(short_setup.route, 3)
    e = obs.ego
    route = np.asarray(obs.route_ahead)
    s_route = geometry.polyline_length(route)

    def offsets(o):
        path, valid = plan_path(o, expert.intent(o))
        assert path.shape == (PATH_COUNT, 2) and valid.all()
        steps = np.hypot(*np.diff(np.vstack([[0.0, 0.0], path]), axis=0).T)
        np.testing.assert_allclose(steps[1:], PATH_SPACING_M, atol=0.05)  # 2 m apart along the path
        c, s = np.cos(o.ego.yaw), np.sin(o.ego.yaw)
        world_pts = np.stack([o.ego.x + c * path[:, 0] - s * path[:, 1], o.ego.y + s * path[:, 0] + c * path[:, 1]], 1)
        return np.array([abs(geometry.project(route, s_route, p)[1]) for p in world_pts])

    on_lane = offsets(obs)
    assert on_lane.max() < 0.1, on_lane
    left = dataclasses.replace(obs, ego=dataclasses.replace(e, x=e.x - np.sin(e.yaw), y=e.y + np.cos(e.yaw),
                                                            cx=e.cx - np.sin(e.yaw), cy=e.cy + np.cos(e.yaw)))
    back = offsets(left)
    # back towards the centre over the first 8 m, then on it (pure pursuit's overshoot: a few centimetres)
    assert back[0] < 1.0 and np.all(np.diff(back[:4]) < 0.0) and back[3:].max() < 0.1, np.round(back, 3)
