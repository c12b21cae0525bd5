"""The controller's switches (issue 28, control/switches.py): the paper preset is mpc_pf with every addition
beyond the paper turned off and nothing else, each switch's derived preset differs from mpc_pf in that
switch's fields only, and each switch changes what it says it does, on known geometry."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from fusionassurance.control import switches
from fusionassurance.control.base import EgoMeasurement
from fusionassurance.control.mpc import WeightIndex
from fusionassurance.control.mpc_controller import MpcController
from fusionassurance.control.potential_field import ObstacleParam, ellipse_axes, obstacle_rows
from fusionassurance.control.scripted import ScriptedActor, ScriptedScene, ideal_plan, straight_route
from fusionassurance.control.settings import MpcConfig, load_preset
from fusionassurance.core.errors import ConfigError
from fusionassurance.core.planner_output import Obstacle


def _flat(cfg, prefix=""):
    out = {}
    for f in dataclasses.fields(cfg):
        v = getattr(cfg, f.name)
        if dataclasses.is_dataclass(v):
            out.update(_flat(v, f"{prefix}{f.name}."))
        else:
            out[prefix + f.name] = tuple(v) if isinstance(v, (list, tuple)) else v
    return out


def _diff(a, b) -> set[str]:
    fa, fb = _flat(a), _flat(b)
    return {k for k in fa if fa[k] != fb[k]}


def test_the_paper_preset_is_mpc_pf_without_its_additions_and_nothing_else():
    full, paper = load_preset("mpc_pf"), load_preset("mpc_pf_paper")
    assert paper == switches.paper_config(full)
    ours = [s for s in switches.SWITCHES if not s.paper]
    # every field it changes is a field of a switch that is not the paper's, at that switch's off value
    changed = _diff(full, paper)
    assert changed == {f for s in ours for f in s.off if _flat(full)[f] != _flat(switches.turn_off(full, [s.name]))[f]}
    assert all(_flat(paper)[f] == (tuple(v) if isinstance(v, (list, tuple)) else v) for s in ours for f, v in s.off.items())
    # the paper's own parts stay on: eq. (7)-(8), the class gains, eq. (4)'s ACC term, the potential field
    assert all(switches.is_on(paper, s.name) for s in switches.SWITCHES if s.paper)
    assert not any(switches.is_on(paper, s.name) for s in ours)
    assert paper.potential_field.enabled and paper.potential_field.acc_gain_kc > 0.0
    assert paper.traffic.on_road_modulation
    assert all(switches.is_on(full, s.name) for s in switches.SWITCHES)  # mpc_pf has every switch on


@pytest.mark.parametrize("name", [s.name for s in switches.SWITCHES])
def test_a_derived_preset_turns_off_one_switch_and_only_its_fields(name):
    full = load_preset("mpc_pf")
    derived = load_preset(f"mpc_pf-no-{name}")
    assert isinstance(derived, MpcConfig) and not switches.is_on(derived, name)
    assert _diff(full, derived) and _diff(full, derived) <= set(switches.BY_NAME[name].off)
    assert all(switches.is_on(derived, s.name) for s in switches.SWITCHES if s.name != name)


def test_with_turns_one_switch_on_at_mpc_pf_values():
    paper, full = load_preset("mpc_pf_paper"), load_preset("mpc_pf")
    one = load_preset("mpc_pf_paper-with-relevance_gating")
    assert switches.is_on(one, "relevance_gating") and _diff(paper, one) == {"potential_field.relevance_gating"}
    both = load_preset("mpc_pf_paper-with-ellipse_margins-with-motion_prediction")
    assert all(_flat(both)[f] == _flat(full)[f] for s in ("ellipse_margins", "motion_prediction")
               for f in switches.BY_NAME[s].off)
    assert not switches.is_on(both, "relevance_gating")
    # every switch of ours on again: mpc_pf itself
    ours = "".join(f"-with-{s.name}" for s in switches.SWITCHES if not s.paper)
    assert load_preset("mpc_pf_paper" + ours) == full
    assert load_preset("mpc_pf-no-acc_follow-with-acc_follow") == full  # in order


def test_derived_names_chain_and_bad_ones_say_why():
    two = load_preset("mpc_pf-no-acc_follow-no-speed_cap")
    assert not switches.is_on(two, "acc_follow") and not switches.is_on(two, "speed_cap")
    with pytest.raises(ConfigError, match="unknown controller switch 'bogus'") as exc:
        load_preset("mpc_pf-no-bogus")
    assert exc.value.source == "mpc_pf-no-bogus"
    with pytest.raises(ConfigError, match="MPC preset"):
        load_preset("pid-no-acc_follow")
    with pytest.raises(ConfigError, match="no such controller preset"):
        load_preset("nope-no-acc_follow")


# ------------------------------------------------ each switch does what it says
def _pair(name):
    return load_preset("mpc_pf"), load_preset(f"mpc_pf-no-{name}")


def _step(cfg, scene, speed=6.0, steps=1):
    ctrl = MpcController(cfg)
    pose = scene.start_pose
    ego = EgoMeasurement(pose.x, pose.y, pose.yaw, speed)
    cmd = None
    for k in range(steps):
        cmd = ctrl.step(ideal_plan(scene, ego.pose, 0.1 * k), ego)
        ego = EgoMeasurement(ego.x + ego.speed * 0.1, ego.y, ego.yaw, ego.speed)
    return ctrl, cmd


def test_class_gains():
    on, off = _pair("class_gains")
    obs = [Obstacle(10.0, 0.0, 0.0, 4.6, 1.9, cls="vehicle"), Obstacle(10.0, 0.0, 0.0, 0.5, 0.6, cls="pedestrian"),
           Obstacle(10.0, 0.0, 0.0, 1.8, 0.7, cls="bicycle")]
    for cfg, want in ((on, (1.0, 4.0, 2.5)), (off, (1.0, 1.0, 1.0))):
        rows = obstacle_rows(obs, np.zeros(2), 1.0, cfg.potential_field)[:3]
        gains = sorted(rows[:, ObstacleParam.GAIN] / rows[0, ObstacleParam.GAIN])
        assert gains == pytest.approx(sorted(want))


def test_on_road_modulation():
    on, off = _pair("on_road_modulation")
    a, b = MpcController(on), MpcController(off)
    assert a._weights(0.0)[WeightIndex.PX] == pytest.approx(a._weights(1.0)[WeightIndex.PX] / 3.0)
    assert b._weights(0.0)[WeightIndex.PX] == b._weights(1.0)[WeightIndex.PX] == off.weights.w_pos


def test_ellipse_margins():
    on, off = _pair("ellipse_margins")
    assert ellipse_axes(4.6, 1.9, on.potential_field) == pytest.approx((2.3 + 1.5, 0.95 + 1.4))
    assert ellipse_axes(4.6, 1.9, off.potential_field) == pytest.approx((2.3, 0.95))  # eq. (2): half length, half width


def test_ego_points():
    on, off = _pair("ego_points")
    assert len(MpcController(on).problem.spec.ego_points_m) == 3
    assert len(MpcController(off).problem.spec.ego_points_m) == 1


def test_motion_prediction():
    on, off = _pair("motion_prediction")
    ob = [Obstacle(10.0, 3.0, math.pi, 4.6, 1.9, speed=5.0)]
    assert obstacle_rows(ob, np.zeros(2), 1.0, on.potential_field)[0, ObstacleParam.SPEED] == 5.0
    assert obstacle_rows(ob, np.zeros(2), 1.0, off.potential_field)[0, ObstacleParam.SPEED] == 0.0


def test_relevance_gating():
    # a pedestrian walking along the pavement, 2 m clear of the ego's side
    on, off = _pair("relevance_gating")
    scene = ScriptedScene(straight_route(200), start_speed_mps=6.0,
                          actors=[ScriptedActor(12.0, -3.35, 0.0, 0.5, 0.6, 1.2, "pedestrian")])
    d_on, d_off = _step(on, scene)[0].debug_info(), _step(off, scene)[0].debug_info()
    assert d_on["obstacles"] == d_off["obstacles"] == 1.0  # in the BEV map either way
    assert d_on["obstacles_in_field"] == 0.0 and d_off["obstacles_in_field"] == 1.0


def test_pass_multistart():
    # a car standing centred in the lane ahead, the next lane free: the second start is solved only when on
    on, off = _pair("pass_multistart")
    scene = ScriptedScene(straight_route(200), start_speed_mps=5.0, actors=[ScriptedActor(15.0, 0.0, 0.0)])
    assert _step(on, scene, 5.0)[0]._pass_problem is not None
    assert _step(off, scene, 5.0)[0]._pass_problem is None


def test_acc_follow():
    on, off = _pair("acc_follow")
    scene = ScriptedScene(straight_route(200), start_speed_mps=6.0, actors=[ScriptedActor(15.0, 0.0, 0.0, speed=3.0)])
    d_on, d_off = _step(on, scene)[0].debug_info(), _step(off, scene)[0].debug_info()
    assert math.isfinite(d_on["follow_cap_mps"]) and d_on["follow_cap_mps"] < 6.0
    assert d_off["follow_cap_mps"] == math.inf and d_off["front_gap_m"] == d_on["front_gap_m"]  # eq. (4) still sees it


def test_speed_cap_and_speed_ramp():
    scene = ScriptedScene(straight_route(300), start_speed_mps=10.0, target_speed_mps=10.0)
    on, off = _pair("speed_cap")
    v_on = MpcController(on)._reference(ideal_plan(scene, scene.start_pose, 0.0), *_ref_args(on, scene, 10.0))[1]
    v_off = MpcController(off)._reference(ideal_plan(scene, scene.start_pose, 0.0), *_ref_args(off, scene, 10.0))[1]
    assert v_on[-1] == pytest.approx(6.0) and v_off[-1] == pytest.approx(10.0, abs=0.3)
    on, off = _pair("speed_ramp")
    scene = ScriptedScene(straight_route(300), start_speed_mps=0.0, target_speed_mps=6.0)
    v_on = MpcController(on)._reference(ideal_plan(scene, scene.start_pose, 0.0), *_ref_args(on, scene, 0.0))[1]
    v_off = MpcController(off)._reference(ideal_plan(scene, scene.start_pose, 0.0), *_ref_args(off, scene, 0.0))[1]
    assert v_on[1] == pytest.approx(on.reference.ramp_accel_mps2 * on.horizon.dt_s) and v_off[1] > 3.0


def _ref_args(cfg, scene, speed):
    ctrl = MpcController(cfg)
    pose = scene.start_pose
    ego = EgoMeasurement(pose.x, pose.y, pose.yaw, speed)
    plan = ideal_plan(scene, pose, 0.0)
    f = ctrl._to_map(plan, ego)
    sig = ctrl._signals(plan, speed)
    return f, speed, sig, ctrl._leader(plan, f)


def test_input_rate_bounds():
    # standing, a free road at 3 m/s, no rate penalty in the cost: the solver accelerates hard, then stops
    # accelerating at once, unless the bounds hold each step's change
    on, off = _pair("input_rate_bounds")
    scene = ScriptedScene(straight_route(200), start_speed_mps=0.0, target_speed_mps=3.0)
    changes = []
    for cfg in (on, off):
        cfg = dataclasses.replace(cfg, reference=dataclasses.replace(cfg.reference, ramp_accel_mps2=1000.0),
                                  weights=dataclasses.replace(cfg.weights, rd_accel=0.0, rd_steer=0.0))
        ctrl = _step(cfg, scene, 0.0)[0]
        changes.append(float(np.abs(np.diff(ctrl.last_solution.u[:, 0])).max()))
    assert changes[0] <= on.accel_rate_max_mps2_per_step + 1e-6 and changes[1] > 2.0


def test_stop_full_stop():
    on, off = _pair("stop_full_stop")
    assert MpcController(on)._stop_sign_cap(1.0, 2.0) == (0.0, True)  # stop first
    assert MpcController(off)._stop_sign_cap(1.0, 2.0) == (off.traffic.stop_sign_speed_mps, False)  # slow down


def test_every_switch_has_its_own_test():
    tested = {n[len("test_"):] for n in globals() if n.startswith("test_")}
    tested |= {"speed_cap", "speed_ramp"}
    assert {s.name for s in switches.SWITCHES} <= tested
