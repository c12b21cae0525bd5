"""EgoPlant: eq. (1) with actuator clipping, first-order lag and rate limit."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fusionassurance.core.command import Command
from fusionassurance.core.vehicle import StateIndex as S
from fusionassurance.core.vehicle import VehicleParams
from fusionassurance.world.plant import EgoPlant

DT = 0.05
P = VehicleParams()


def make(speed: float = 0.0, yaw: float = 0.0) -> EgoPlant:
    plant = EgoPlant(P)
    plant.reset(0.0, 0.0, yaw, speed)
    return plant


def lagged_speed(a: float, t: float, tau: float) -> float:
    """v(t) from rest under a step a through a first-order lag tau."""
    return a * (t - tau * (1.0 - math.exp(-t / tau)))


def test_straight_acceleration_matches_a_t_within_lag():
    plant = make()
    a = 2.0
    for k in range(1, 81):  # 4 s
        plant.step(Command(a, 0.0), DT)
        t = k * DT
        v = plant.state.x[S.VX]
        assert v == pytest.approx(lagged_speed(a, t, P.accel_tau_s), abs=0.03), t
        # never ahead of the ideal a*t, never behind it by more than a*tau
        assert a * t - a * P.accel_tau_s - 0.03 <= v <= a * t + 1e-9
    # straight: no lateral motion, heading unchanged
    assert abs(plant.state.x[S.PY]) < 1e-9
    assert abs(plant.state.x[S.PHI]) < 1e-12
    assert plant.state.x[S.VX] == pytest.approx(8.0 - 0.4, abs=0.03)
    # distance = integral of the lagged speed: a t^2/2 - a tau t + a tau^2 (1 - e^-t/tau)
    t, tau = 4.0, P.accel_tau_s
    x_exp = a * t * t / 2 - a * tau * t + a * tau * tau * (1 - math.exp(-t / tau))
    assert plant.state.x[S.PX] == pytest.approx(x_exp, abs=0.1)


def test_braking_never_reverses():
    plant = make(speed=5.0)
    speeds, xs = [], []
    for _ in range(80):  # 4 s of full braking from 5 m/s
        plant.step(Command(-6.0, 0.0), DT)
        speeds.append(plant.state.x[S.VX])
        xs.append(plant.state.x[S.PX])
    assert min(speeds) >= 0.0
    assert speeds[-1] == 0.0 and plant.speed == 0.0
    # it stopped within about v^2 / (2 a) plus the lag distance (v tau)
    assert xs[-1] == pytest.approx(5.0**2 / 12.0 + 5.0 * P.accel_tau_s, abs=0.3)
    # once stopped it stays put (no creeping backwards)
    x_stop = xs[-1]
    for _ in range(40):
        plant.step(Command(-6.0, 0.3), DT)
        assert plant.state.x[S.VX] == 0.0
    assert plant.state.x[S.PX] == pytest.approx(x_stop, abs=1e-12)


@pytest.mark.parametrize("accel,steer", [(100.0, 5.0), (-100.0, -5.0)])
def test_commands_clipped_to_actuator_limits(accel, steer):
    plant = make(speed=10.0)
    accels, steers = [], []
    for _ in range(40):
        plant.step(Command(accel, steer), DT)
        accels.append(plant.state.accel)
        steers.append(plant.state.steer)
    assert P.accel_min_mps2 - 1e-9 <= min(accels) and max(accels) <= P.accel_max_mps2 + 1e-9
    assert max(abs(s) for s in steers) <= P.steer_max_rad + 1e-9
    # and the limits are reached (the lag converges on the clipped value)
    lim_a = P.accel_max_mps2 if accel > 0 else P.accel_min_mps2
    assert accels[-1] == pytest.approx(lim_a, rel=1e-3)
    assert abs(steers[-1]) == pytest.approx(P.steer_max_rad, rel=1e-3)


def test_first_order_lag_one_tau_about_63_percent():
    # acceleration: 4 steps = 0.2 s = one accel tau
    plant = make(speed=5.0)
    for _ in range(round(P.accel_tau_s / DT)):
        plant.step(Command(2.0, 0.0), DT)
    assert plant.state.accel / 2.0 == pytest.approx(1 - math.exp(-1), abs=0.03)
    # steering (small step so the rate limit does not bind): 2 steps = 0.1 s = one steer tau
    plant = make(speed=5.0)
    for _ in range(round(P.steer_tau_s / DT)):
        plant.step(Command(0.0, 0.1), DT)
    assert plant.state.steer / 0.1 == pytest.approx(1 - math.exp(-1), abs=0.03)


def test_steering_rate_limited():
    plant = make(speed=5.0)
    steers = []
    for _ in range(10):  # 0.5 s towards full lock
        plant.step(Command(0.0, P.steer_max_rad), DT)
        steers.append(plant.state.steer)
    rates = np.diff([0.0, *steers]) / DT
    assert rates.max() <= P.steer_rate_max_radps + 1e-9
    # the lag alone would give ~0.6 * (1 - e^-1) after 0.1 s; the rate limit caps it at 0.12
    assert steers[1] == pytest.approx(P.steer_rate_max_radps * 0.1, abs=1e-9)


def test_steady_turn_radius_is_kinematic_at_low_speed():
    delta, v = 0.15, 3.0
    plant = make(speed=v)
    pts = []
    for k in range(400):  # 20 s: settle, then record more than a full circle
        plant.step(Command(0.0, delta), DT)
        if k >= 100:
            pts.append(plant.state.x[[S.PX, S.PY]].copy())
    pts = np.array(pts)
    # least-squares circle fit: x^2 + y^2 = 2 a x + 2 b y + c
    A = np.column_stack([2 * pts[:, 0], 2 * pts[:, 1], np.ones(len(pts))])
    sol, *_ = np.linalg.lstsq(A, (pts**2).sum(axis=1), rcond=None)
    r_fit = math.sqrt(sol[2] + sol[0] ** 2 + sol[1] ** 2)
    r_kin = P.wheelbase_m / math.tan(delta)
    assert r_fit == pytest.approx(r_kin, rel=0.05)
    assert plant.state.x[S.VX] / plant.state.x[S.OMEGA] == pytest.approx(r_kin, rel=0.05)
    assert plant.state.x[S.OMEGA] > 0  # positive steer turns left (counter-clockwise)


@pytest.mark.parametrize("cmd", [Command(float("nan"), 0.0), Command(1.0, float("nan")),
                                 Command(float("nan"), float("nan"))])
def test_nan_command_brakes(cmd):
    plant = make(speed=10.0)
    plant.step(Command(0.0, 0.05), DT)
    steer_before = plant.state.steer
    v0 = plant.state.x[S.VX]
    for _ in range(20):  # 1 s
        plant.step(cmd, DT)
        assert math.isfinite(plant.state.accel) and math.isfinite(plant.state.steer)
        assert np.all(np.isfinite(plant.state.x))
    # full braking (through the lag): v drops by about 6 * (1 - tau)
    assert plant.state.accel == pytest.approx(P.accel_min_mps2, abs=0.1)
    assert plant.state.x[S.VX] == pytest.approx(v0 - 6.0 * (1.0 - P.accel_tau_s), abs=0.15)
    # the steering is held where it was
    assert plant.state.steer == pytest.approx(steer_before, abs=1e-12)


def test_infinite_accel_command_brakes():
    plant = make(speed=10.0)
    for _ in range(20):
        plant.step(Command(float("inf"), 0.0), DT)
    assert plant.state.x[S.VX] < 10.0
