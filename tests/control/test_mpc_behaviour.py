"""The MPC safety controller: failure handling (shifted previous solution,
then a controlled brake, never a NaN), the effect of eq. (7)-(8), following
a leader at a safe gap, and every preset building a working controller."""

import dataclasses
import math

import numpy as np
import pytest

from fusionassurance.control.base import EgoMeasurement
from fusionassurance.control.settings import available_presets, load_preset
from fusionassurance.control.factory import make_controller
from fusionassurance.control.mpc import MpcSolution, WeightIndex
from fusionassurance.control.potential_field import ObstacleParam, obstacle_rows
from fusionassurance.control.mpc_controller import MpcController, acc_follow_speed
from fusionassurance.control.scripted import ScriptedActor, ScriptedScene, ideal_plan, run_closed_loop, straight_route
from fusionassurance.core.planner_output import Obstacle


def _scene():
    return ScriptedScene(straight_route(), start_speed_mps=6.0, name="straight")


class _Broken:
    """Wraps a problem: solves normally for ``good`` calls, then fails in ``mode``."""

    def __init__(self, problem, good: int, mode: str):
        self.problem, self.good, self.mode, self.calls = problem, good, mode, 0
        self.spec = problem.spec

    def reset(self):
        self.problem.reset()

    def translate_warm_start(self, dx, dy):
        self.problem.translate_warm_start(dx, dy)

    def solve(self, *args, **kwargs):
        self.calls += 1
        if self.calls <= self.good:
            return self.problem.solve(*args, **kwargs)
        n = self.spec.steps
        if self.mode == "raise":
            raise RuntimeError("solver crashed")
        nan = np.full((n, 2), np.nan)
        ok = self.mode == "nan_but_success"  # a solver that claims success with NaN values
        return MpcSolution(u0=nan[0], x=np.full((n + 1, 6), np.nan), u=nan, cost=math.nan, success=ok,
                           iterations=3, solve_time_ms=1.0, status="Infeasible_Problem_Detected")


def _drive(ctrl, steps, scene=None):
    scene = scene or _scene()
    pose = scene.start_pose
    ego = EgoMeasurement(pose.x, pose.y, pose.yaw, scene.start_speed_mps)
    out = []
    for k in range(steps):
        ego = EgoMeasurement(ego.x + ego.speed * 0.1, ego.y, ego.yaw, ego.speed)
        cmd = ctrl.step(ideal_plan(scene, ego.pose, 0.1 * k), ego)
        out.append((cmd, dict(ctrl.debug_info())))
    return out


@pytest.mark.parametrize("mode", ["fail", "raise", "nan_but_success"])
def test_failure_falls_back_to_shifted_solution_then_brakes(mode):
    ctrl = make_controller("mpc_pf")
    n = ctrl.cfg.horizon.steps
    ctrl.problem = _Broken(ctrl.problem, good=5, mode=mode)
    out = _drive(ctrl, 5 + n + 3)
    plan = ctrl.plan
    assert [d["fallback"] for _, d in out[:5]] == ["none"] * 5
    shifted = out[5:5 + n - 1]
    assert all(d["fallback"] == "shifted" for _, d in shifted)
    assert all(d["fallback"] == "brake" for _, d in out[5 + n - 1:])
    assert all(math.isfinite(c.accel) and math.isfinite(c.steer) for c, _ in out)
    assert all(c.accel == pytest.approx(-ctrl.cfg.solver.fallback_brake_mps2) for c, _ in out[5 + n - 1:])
    assert plan is None  # used up
    for _, d in out[5:]:
        assert d["solver_ok"] == 0.0 and d["status"] and "solve_ms" in d and "iters" in d


def test_shifted_solution_replays_the_last_plan():
    ctrl = make_controller("mpc_pf")
    ctrl.problem = _Broken(ctrl.problem, good=3, mode="fail")
    out = _drive(ctrl, 3)
    last = ctrl.plan.copy()
    nxt = _drive(ctrl, 2)
    assert nxt[0][0].accel == pytest.approx(np.clip(last[1, 0], -6, 3))
    assert nxt[1][0].steer == pytest.approx(last[2, 1])
    assert out[-1][1]["fallback"] == "none"


@pytest.mark.parametrize("preset", ["mpc", "mpc_pf"])
def test_commands_do_not_depend_on_how_fast_the_machine_solves(preset, monkeypatch):
    """Same inputs, same commands, however slow the solves: the shipped presets
    set no wall-clock limit (a loaded machine must not change a record)."""
    import fusionassurance.control.fast_mpc as fast_mpc

    quick = _drive(make_controller(preset), 6)
    clock = {"t": 0.0}

    def slow_clock():  # every reading 80 ms after the last: each solve "takes" hundreds of ms
        clock["t"] += 0.08
        return clock["t"]

    monkeypatch.setattr(fast_mpc.time, "perf_counter", slow_clock)
    slow = _drive(make_controller(preset), 6)
    assert [d["status"] for _, d in slow] == [d["status"] for _, d in quick]
    assert all(d["fallback"] == "none" for _, d in slow)
    assert [(c.accel, c.steer) for c, _ in slow] == [(c.accel, c.steer) for c, _ in quick]


def test_timeout_counts_as_failure():
    cfg = load_preset("mpc_pf")
    cfg = dataclasses.replace(cfg, solver=dataclasses.replace(cfg.solver, max_time_ms=1e-6))
    ctrl = MpcController(cfg)
    out = _drive(ctrl, 2)
    assert out[0][1]["status"] == "Maximum_WallTime_Exceeded" and out[0][1]["fallback"] == "brake"
    assert all(math.isfinite(c.accel) for c, _ in out)


def test_ipopt_timeout_counts_as_failure():
    cfg = load_preset("mpc_pf")
    cfg = dataclasses.replace(cfg, horizon=dataclasses.replace(cfg.horizon, steps=8),
                              solver=dataclasses.replace(cfg.solver, name="ipopt", max_time_ms=1e-6))
    out = _drive(MpcController(cfg), 1)
    assert out[0][1]["solver_ok"] == 0.0 and out[0][1]["fallback"] == "brake"


def test_nan_input_never_reaches_the_plant():
    ctrl = make_controller("mpc_pf")
    plan = ideal_plan(_scene(), _scene().start_pose, 0.0)
    plan.waypoints_m[3] = np.nan
    cmd = ctrl.step(plan, EgoMeasurement(0.0, 0.0, 0.0, 5.0))
    assert math.isfinite(cmd.accel) and math.isfinite(cmd.steer) and cmd.accel < 0.0
    assert ctrl.debug_info()["fallback"] == "brake"
    cmd = ctrl.step(ideal_plan(_scene(), _scene().start_pose, 0.0), EgoMeasurement(0.0, 0.0, math.nan, 5.0))
    assert math.isfinite(cmd.accel) and math.isfinite(cmd.steer)


def test_always_failing_solver_stops_the_car_in_closed_loop():
    ctrl = make_controller("mpc_pf")
    ctrl.problem = _Broken(ctrl.problem, good=0, mode="fail")
    r = run_closed_loop(ctrl, _scene(), 4.0)
    assert np.isfinite(r.commands).all() and r.final_speed_mps < 0.1


def test_debug_info_carries_solver_fields():
    ctrl = make_controller("mpc_pf")
    _, d = _drive(ctrl, 1)[0]
    assert d["fallback"] == "none" and d["status"] == "Solve_Succeeded" and d["iters"] >= 1 and d["solve_ms"] > 0


# ---------------------------------------------------------------- eq. (7)-(8)
def test_eq7_eq8_weights_and_gains_follow_p_on_road():
    ctrl = make_controller("mpc_pf")
    w_road, w_junction = ctrl._weights(1.0), ctrl._weights(0.0)
    w = ctrl.cfg.weights
    assert w_road[WeightIndex.PX] == pytest.approx(1.5 * w.w_pos) and w_junction[WeightIndex.PX] == pytest.approx(
        0.5 * w.w_pos)
    assert w_junction[WeightIndex.PHI] == pytest.approx(0.5 * w.w_yaw)
    assert w_road[WeightIndex.VX] == w_junction[WeightIndex.VX]  # speed tracking is not modulated
    pf = ctrl.cfg.potential_field
    ob = [Obstacle(10.0, 0.0, 0.0, 4.6, 1.9)]
    k_road = obstacle_rows(ob, np.zeros(2), 1.0, pf)[0, ObstacleParam.GAIN]
    k_junction = obstacle_rows(ob, np.zeros(2), 0.0, pf)[0, ObstacleParam.GAIN]
    assert k_road == pytest.approx(pf.gain_k / 1.5) and k_junction == pytest.approx(pf.gain_k / 0.5)


def test_eq7_eq8_junction_gives_obstacles_a_wider_berth():
    # the same parked car, 0.8 m into the lane: in a junction (P_on_road = 0) the
    # field is 3x stronger and the tracking 3x weaker, so the ego swerves further
    def run(p_junction):
        scene = ScriptedScene(straight_route(), start_speed_mps=6.0, actors=[ScriptedActor(30.0, 1.2, 0.0)],
                              p_junction=lambda t: p_junction)
        return run_closed_loop(make_controller("mpc_pf"), scene, 8.0)
    road, junction = run(0.0), run(1.0)
    assert not road.collided and not junction.collided
    assert junction.min_gap_m > road.min_gap_m + 0.2
    assert junction.states[:, 1].min() < road.states[:, 1].min()


def test_eq7_eq8_off_switch():
    cfg = load_preset("mpc_pf")
    cfg = dataclasses.replace(cfg, traffic=dataclasses.replace(cfg.traffic, on_road_modulation=False))
    ctrl = MpcController(cfg)
    assert ctrl._weights(0.0)[WeightIndex.PX] == pytest.approx(cfg.weights.w_pos)


# -------------------------------------------------------------- following
def test_follows_a_lead_vehicle_at_a_safe_gap():
    scene = ScriptedScene(straight_route(200), start_speed_mps=6.0, actors=[ScriptedActor(20.0, 0.0, 0.0, speed=3.0)])
    r = run_closed_loop(make_controller("mpc_pf"), scene, 12.0)
    pf = load_preset("mpc_pf").potential_field
    assert not r.collided and r.min_gap_m > pf.acc_min_gap_m
    assert r.final_speed_mps == pytest.approx(3.0, abs=0.3)
    lead_x = 20.0 + 3.0 * r.t_s[-1]
    gap = lead_x - r.states[-1, 0] - 0.5 * 4.6 - 2.45 + 0.0
    assert gap == pytest.approx(pf.acc_min_gap_m + pf.acc_time_gap_s * 3.0, abs=1.2)  # the time-gap policy


def test_follow_speed_policy():
    assert acc_follow_speed(5.0, 3.0, 2.0, 1.0, 2.0) == pytest.approx(3.0)
    assert acc_follow_speed(2.0, 3.0, 2.0, 1.0, 2.0) == 0.0
    assert acc_follow_speed(3.5, 3.0, 2.0, 1.0, 2.0) == pytest.approx(1.5)
    assert acc_follow_speed(14.0, 3.0, 2.0, 1.0, 2.0) == pytest.approx(math.sqrt(9 + 36))


def test_stops_behind_a_stopped_car_when_the_planner_does():
    # a car standing in the lane; the planner's waypoints stop 3 m behind it
    def hook(wp, obs):
        ahead = [o for o in obs if o.x > 0 and abs(o.y) < 1.5]
        if not ahead:
            return wp
        stop = min(o.x for o in ahead) - 2.3 - 2.45 - 3.0
        return np.column_stack([np.minimum(wp[:, 0], max(stop, 0.0)), wp[:, 1]])
    scene = ScriptedScene(straight_route(), start_speed_mps=6.0, actors=[ScriptedActor(35.0, 0.0, 0.0)],
                          waypoint_hook=hook)
    r = run_closed_loop(make_controller("mpc_pf"), scene, 10.0)
    assert not r.collided and r.final_speed_mps < 0.2 and r.min_gap_m > 1.5


# ---------------------------------------------------------------- presets
@pytest.mark.parametrize("name", available_presets())
def test_every_preset_builds_a_controller_that_drives(name):
    ctrl = make_controller(name)
    out = _drive(ctrl, 3, ScriptedScene(straight_route(), start_speed_mps=4.0))
    assert all(math.isfinite(c.accel) and math.isfinite(c.steer) for c, _ in out)
    assert out[-1][0].accel > -1.0  # free road: no braking


# ------------------------------------------------------- relevance gating
@pytest.mark.parametrize("gating", [True, False])
def test_pavement_pedestrian_does_not_slow_the_ego_but_a_crossing_one_is_avoided(gating):
    cfg = load_preset("mpc_pf")
    cfg = dataclasses.replace(cfg, potential_field=dataclasses.replace(cfg.potential_field, relevance_gating=gating))
    along = ScriptedScene(straight_route(200), start_speed_mps=6.0,
                          actors=[ScriptedActor(20.0, -3.35, 0.0, 0.5, 0.6, 1.2, "pedestrian")])
    r = run_closed_loop(MpcController(cfg), along, 8.0)
    if gating:  # walking along the pavement, 2 m clear of the ego's side: ignored
        assert r.states[:, 3].min() > 5.9 and np.abs(r.states[:, 1]).max() < 0.05
    else:  # the long tail of eq. (2) alone slows the ego and pushes it out of its lane
        assert r.states[:, 3].min() < 5.5 and np.abs(r.states[:, 1]).max() > 0.5
    crossing = ScriptedScene(straight_route(200), start_speed_mps=6.0,
                             actors=[ScriptedActor(22.0, -6.0, math.pi / 2, 0.5, 0.6, 1.2, "pedestrian")])
    r = run_closed_loop(MpcController(cfg), crossing, 8.0)
    assert not r.collided and r.min_gap_m > 1.0 and r.states[:, 3].min() < 5.0


@pytest.mark.parametrize("preset", ["mpc", "mpc_pf"])
def test_a_path_head_gives_the_shape_and_the_waypoints_the_speed(preset):
    from fusionassurance.core.planner_output import PlannerOutput, waypoints_along_path

    # waypoints straight ahead at 5 m/s; the path points bend left on a 15 m radius
    s = 2.0 * np.arange(1, 11)
    bend = np.stack([15.0 * np.sin(s / 15.0), 15.0 * (1.0 - np.cos(s / 15.0))], 1)
    straight = waypoints_along_path(np.array([[0.0, 0.0], [40.0, 0.0]]), 5.0)
    ego = EgoMeasurement(0.0, 0.0, 0.0, 5.0)
    plain = make_controller(preset).step(PlannerOutput(straight), ego)
    with_path = make_controller(preset).step(PlannerOutput(straight, path_m=bend), ego)
    assert abs(plain.steer) < 0.01
    assert with_path.steer > 0.05  # the shape comes from the path
    assert abs(with_path.accel - plain.accel) < 0.5  # the speed from the waypoints
    # standing waypoints stop the ego whatever the path says
    standing = make_controller(preset)
    for _ in range(5):
        cmd = standing.step(PlannerOutput(np.zeros((10, 2)), path_m=bend), ego)
    assert cmd.accel < -1.0


@pytest.mark.parametrize("preset", ["pid", "interfuser"])
def test_the_aim_point_controllers_steer_along_a_path_head(preset):
    from fusionassurance.control.base import aim_angle, aim_angle_normalised
    from fusionassurance.core.planner_output import PlannerOutput, waypoints_along_path

    s = 2.0 * np.arange(1, 11)
    bend = np.stack([15.0 * np.sin(s / 15.0), 15.0 * (1.0 - np.cos(s / 15.0))], 1)
    straight = waypoints_along_path(np.array([[0.0, 0.0], [40.0, 0.0]]), 5.0)
    plan = PlannerOutput(straight, path_m=bend)
    assert aim_angle(PlannerOutput(straight)) == aim_angle_normalised(straight) == 0.0
    # the point 3.75 m along the bend (the waypoints' aim is 3.75 m ahead; 2 m chords), over 90 degrees
    a = 3.75 / 15.0
    assert aim_angle(plan) == pytest.approx(np.arctan2(1.0 - np.cos(a), np.sin(a)) / (np.pi / 2), abs=4e-3)
    ego = EgoMeasurement(0.0, 0.0, 0.0, 5.0)
    assert make_controller(preset).step(plan, ego).steer > 0.01 > abs(make_controller(preset).step(
        PlannerOutput(straight), ego).steer)


# ------------------------------------------------------------ speed bound
@pytest.mark.parametrize("solver", ["sqp_fast", "ipopt"])
def test_the_speed_bound_keeps_the_prediction_within_the_reference(solver):
    # a pedestrian walking at the ego, a little to its left: eq. (2)'s gradient takes the prediction faster than
    # the reference (away from it); with reference.speed_bound the predicted speed stays within the margin
    got = {}
    for on in (False, True):
        cfg = load_preset("mpc_pf")
        cfg = dataclasses.replace(cfg, reference=dataclasses.replace(cfg.reference, speed_bound=on),
                                  solver=dataclasses.replace(cfg.solver, name=solver))
        scene = ScriptedScene(straight_route(100), start_speed_mps=3.0, target_speed_mps=3.0,
                              actors=[ScriptedActor(6.0, 0.8, math.pi, 0.5, 0.6, 1.3, "pedestrian")])
        ctrl = MpcController(cfg)
        pose = scene.start_pose
        ctrl.step(ideal_plan(scene, pose, 0.0), EgoMeasurement(pose.x, pose.y, pose.yaw, 3.0))
        assert ctrl.last_solution.success
        got[on] = float(ctrl.last_solution.x[1:, 3].max())
    margin = load_preset("mpc_pf").reference.speed_bound_margin_mps
    assert got[False] > 3.0 + margin + 0.1 and got[True] <= 3.0 + margin + 1e-4


def test_the_speed_bound_is_zero_where_the_reference_stands():
    cfg = load_preset("mpc_pf")
    ctrl = MpcController(dataclasses.replace(cfg, reference=dataclasses.replace(cfg.reference, speed_bound=True)))
    xref = np.zeros((cfg.horizon.steps + 1, 6))
    xref[:, 3] = np.linspace(2.0, 0.0, cfg.horizon.steps + 1)
    bound = ctrl._speed_bound(xref)
    assert bound[-1] == 0.0 and bound[0] == pytest.approx(xref[1, 3] + cfg.reference.speed_bound_margin_mps)
    assert MpcController(cfg)._speed_bound(xref) is None  # off in mpc_pf
