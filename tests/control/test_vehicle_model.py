"""eq. (1): numpy and casadi forms agree and behave physically."""

import math

import casadi as ca
import numpy as np
import pytest

from fusionassurance.core.vehicle import StateIndex, VehicleParams, step_casadi, step_numpy

P = VehicleParams()


def test_numpy_and_casadi_agree():
    rng = np.random.default_rng(0)
    xs, us = ca.SX.sym("x", 6), ca.SX.sym("u", 2)
    f = ca.Function("f", [xs, us], [step_casadi(xs, us, 0.05, P)])
    for _ in range(20):
        x = np.array([rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-3, 3), rng.uniform(0, 20),
                      rng.uniform(-1, 1), rng.uniform(-0.5, 0.5)])
        u = np.array([rng.uniform(-6, 3), rng.uniform(-0.6, 0.6)])
        np.testing.assert_allclose(np.asarray(f(x, u)).ravel(), step_numpy(x, u, 0.05, P), rtol=1e-12, atol=1e-12)


def test_straight_line_acceleration():
    x = np.zeros(6)
    for _ in range(40):  # 2 s at 2 m/s^2
        x = step_numpy(x, np.array([2.0, 0.0]), 0.05, P)
    assert x[StateIndex.VX] == pytest.approx(4.0, abs=1e-9)
    assert x[StateIndex.PX] == pytest.approx(0.5 * 2.0 * 2.0**2, abs=0.15)  # forward Euler
    assert abs(x[StateIndex.PY]) < 1e-12 and abs(x[StateIndex.PHI]) < 1e-12


def test_low_speed_turn_radius_is_kinematic():
    delta, v = 0.2, 3.0
    x = np.array([0.0, 0.0, 0.0, v, 0.0, 0.0])
    for _ in range(400):  # settle to steady state
        x = step_numpy(x, np.array([0.0, delta]), 0.01, P)
    radius = x[StateIndex.VX] / x[StateIndex.OMEGA]
    kinematic = P.wheelbase_m / math.tan(delta)
    assert radius == pytest.approx(kinematic, rel=0.05)


def test_finite_at_standstill():
    x = np.zeros(6)
    for u in ([0.0, 0.6], [-6.0, -0.6], [3.0, 0.3]):
        y = step_numpy(x, np.array(u), 0.1, P)
        assert np.isfinite(y).all()
    y = step_numpy(x, np.array([0.0, 0.6]), 0.1, P)
    assert abs(y[StateIndex.VY]) < 1e-12 and abs(y[StateIndex.OMEGA]) < 1e-12  # no motion, no yaw
