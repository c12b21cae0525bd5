"""The command every agent returns and the plant consumes."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Command:
    """[acceleration, steering], the paper's u = [a, delta]."""

    accel: float
    """desired longitudinal acceleration [m/s^2] (negative = brake)"""
    steer: float
    """desired front-wheel angle [rad], positive = left"""
