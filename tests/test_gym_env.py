"""The gymnasium environment (issue 30 item 3): ``gymnasium.make("fusionassurance/Route-v0", ...)``
passes gymnasium's own ``check_env`` in both observation modes, drives exactly the evaluation's loop (the
expert's commands through the env give run_episode's trace and score), and pays the documented reward.
Real SUMO; short episodes (density 0, or seconds at density 1)."""

from __future__ import annotations

import subprocess
import sys
import tomllib
import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pandas as pd
import pytest
from gymnasium.utils.env_checker import check_env

import fusionassurance
from fusionassurance.agents.expert import ExpertAgent
from fusionassurance.running.episode import TRACE_COLUMNS, run_episode, trace_digest
from fusionassurance.scoring.leaderboard import PENALTY, STATUSES
from fusionassurance.gym_env import TERMINAL, TRUNCATING, RouteEnv

REPO_ROOT = Path(fusionassurance.__file__).resolve().parents[1]
ENV_ID = "fusionassurance/Route-v0"
SHORT = {"id": "short", "town": "town01", "via_edges": ["sw_s", "s_c"], "depart_pos_m": 120.0, "density": 0.0,
         "seed": 3}


def _short():
    from fusionassurance.world.route import parse_route

    return parse_route(SHORT, "<short>")


def test_importing_the_package_registers_the_environment_whatever_the_order():
    code = ("import sys; {first}; {second}; import gymnasium; "
            "print(int('fusionassurance/Route-v0' in gymnasium.registry), int(gym_before))")
    for first, second in (("import fusionassurance", "gym_before = 'gymnasium' in sys.modules"),
                          ("import gymnasium", "import fusionassurance; gym_before = True")):
        proc = subprocess.run([sys.executable, "-c", code.format(first=first, second=second)], cwd=REPO_ROOT,
                              capture_output=True, text=True, timeout=60)
        assert proc.returncode == 0, proc.stderr
        registered, gym_before = proc.stdout.split()
        assert registered == "1"
        if first == "import fusionassurance":
            assert gym_before == "0"  # importing the package did not import gymnasium


def test_gymnasium_is_a_pinned_dependency():
    deps = tomllib.loads((REPO_ROOT / "pyproject.toml").read_text())["project"]["dependencies"]
    assert "gymnasium==1.4.0" in [d.split(";")[0].strip() for d in deps]
    assert gymnasium.__version__ == "1.4.0"


def _check(env) -> list[str]:
    """check_env on the raw environment; the warnings it gave."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    return [str(w.message) for w in caught]


def test_check_env_passes_on_ground_truth_observations():
    env = gymnasium.make(ENV_ID, route="town01_01", observation="ground_truth", density=0.0, max_sim_s=3.0)
    try:
        said = _check(env)
        # the one warning: the actions are the plant's units and limits, not [-1, 1] (the issue asks for them)
        assert len(said) == 1 and "symmetric and normalized" in said[0], said
        assert env.action_space.low.tolist() == [-6.0, -0.6] and env.action_space.high.tolist() == [3.0, 0.6]
        assert set(env.observation_space.spaces) == {"ego", "route", "actors", "signals"}
    finally:
        env.close()


def test_check_env_passes_on_sensor_observations():
    env = gymnasium.make(ENV_ID, route="town01_01", observation="sensors", density=0.0, max_sim_s=2.0)
    try:
        said = _check(env)
        assert len(said) == 1 and "symmetric and normalized" in said[0], said
        obs, _ = env.reset(seed=4)
        assert obs["cameras"].shape == (3, 120, 160, 3) and obs["cameras"].dtype == np.uint8
        n = int(obs["lidar_points"])
        assert 100 < n <= obs["lidar"].shape[0] and not obs["lidar"][n:].any() and obs["lidar"][:n].any()
        assert obs["target_point_m"][0] > 5.0  # the route point 20 m ahead lies ahead
    finally:
        env.close()


def test_the_experts_commands_through_the_env_give_the_evaluations_trace_and_score(tmp_path):
    """Density 1, 12 s on town01_01: the env's trace is run_episode's (runner.py evaluate's loop) row for row."""
    max_sim_s, seed = 12.0, 1
    env = gymnasium.make(ENV_ID, route="town01_01", density=1.0, max_sim_s=max_sim_s)
    u = env.unwrapped
    expert = ExpertAgent()
    try:
        env.reset(seed=seed)
        expert.reset(u.setup.route, seed)
        total, steps, done = 0.0, 0, False
        while not done:
            cmd = expert.act(u.observation)
            _, reward, terminated, truncated, info = env.step(np.array([cmd.accel, cmd.steer]))
            total += reward
            steps += 1
            done = terminated or truncated
        trace = u.episode.trace()
    finally:
        env.close()
    assert truncated and not terminated and info["status"] == "stopped"
    rec = run_episode(u.setup, "expert", seed, 1.0, max_sim_s=max_sim_s, trace_path=tmp_path / "t.parquet")
    ref = pd.read_parquet(tmp_path / "t.parquet")[list(TRACE_COLUMNS)].to_numpy()
    assert steps == len(ref) == len(trace)
    assert np.array_equal(trace, ref) and trace_digest(trace) == rec["trace_sha256"]
    assert trace[:, TRACE_COLUMNS.index("n_actors")].max() > 0  # traffic was there
    assert info["route_completion"] == pytest.approx(rec["route_completion"], abs=1e-4)
    assert info["driving_score"] == pytest.approx(rec["driving_score"], abs=1e-4)
    length = u.setup.route.length_m
    assert rec["infractions"] == []  # so the return is the route metres completed (the record's RC is rounded)
    assert total == pytest.approx(length * info["route_completion"] / 100.0, rel=1e-9)


def test_the_reward_is_progress_minus_the_leaderboard_penalties_in_route_metres():
    """Full throttle and hard left on town01_01: into a building (collision_static, factor 0.65) and off the
    route lanes; every step's reward is its progress less L (1 - p) per infraction and the metres gained
    outside the route lanes; the return is L RC / 100 less those."""
    env = gymnasium.make(ENV_ID, route="town01_01", density=0.0, max_sim_s=5.0)
    u = env.unwrapped
    try:
        obs, info = env.reset(seed=1)
        assert info["route_completion"] == 0.0 and info["infraction_score"] == 1.0
        length = u.setup.route.length_m
        total, costs, kinds, done = 0.0, 0.0, [], False
        while not done:
            obs, reward, terminated, truncated, info = env.step(np.array([2.0, 0.5]))
            factors = [PENALTY[i["type"]] for i in info["infractions"] if i["type"] in PENALTY]
            kinds += [i["type"] for i in info["infractions"]]
            assert info["progress_m"] - info["penalty_m"] == pytest.approx(reward)
            assert info["penalty_m"] >= length * sum(1.0 - p for p in factors) - 1e-9
            if factors:
                assert reward < -0.3 * length  # a building costs 0.35 L at once
            total, costs = total + reward, costs + info["penalty_m"]
            done = terminated or truncated
            score = u.episode.score()
            assert (info["route_completion"], info["infraction_score"], info["driving_score"]) == (
                score["route_completion"], score["infraction_score"], score["driving_score"])
        outside_m = u.episode.monitor.outside_lanes_m
    finally:
        env.close()
    assert "collision_static" in kinds and "outside_route_lanes" in kinds
    expected = length * (info["route_completion"] / 100.0 - sum(1.0 - PENALTY[k] for k in kinds if k in PENALTY))
    assert total == pytest.approx(expected - outside_m, rel=1e-9, abs=1e-6)
    assert outside_m > 0.0 and costs == pytest.approx(length * info["route_completion"] / 100.0 - total, abs=1e-6)


def test_terminated_at_the_routes_end_and_seeds(monkeypatch):
    env = RouteEnv(route=_short())
    expert = ExpertAgent()
    try:
        env.reset()
        assert env.episode.seed == 3  # the first reset without a seed drives the route's own
        env.reset(seed=11)
        assert env.episode.seed == 11
        env.reset(seed=3)
        expert.reset(env.setup.route, 3)
        done, steps = False, 0
        while not done:
            cmd = expert.act(env.observation)
            _, _, terminated, truncated, info = env.step([cmd.accel, cmd.steer])
            done, steps = terminated or truncated, steps + 1
        assert terminated and not truncated and info["status"] == "completed"
        assert info["route_completion"] == 100.0 and info["driving_score"] == 100.0
        with pytest.raises(RuntimeError, match="not running"):
            env.step([0.0, 0.0])
    finally:
        env.close()
    env.close()  # twice is fine
    assert set(TERMINAL) | set(TRUNCATING) == set(STATUSES) and not set(TERMINAL) & set(TRUNCATING)


def test_bad_arguments_are_refused():
    with pytest.raises(ValueError, match="observation must be"):
        RouteEnv(route=_short(), observation="pixels")
    with pytest.raises(ValueError, match="one route per environment"):
        RouteEnv(route="town01")
    env = RouteEnv(route=_short())
    with pytest.raises(RuntimeError, match="reset"):
        env.step([0.0, 0.0])
    env.reset(seed=3)
    try:
        with pytest.raises(ValueError, match="acceleration, steering"):
            env.step([1.0])
    finally:
        env.close()
