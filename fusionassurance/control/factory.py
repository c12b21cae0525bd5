"""Controllers by preset: ``make_controller('mpc_pf')`` or a path to a TOML
file. A user's Controller class (``'file.py:Class'``) is loaded one layer
up, by ``plugins.make_controller``."""

from __future__ import annotations

from pathlib import Path

from ..core.vehicle import VehicleParams
from .base import Controller
from .settings import InterfuserConfig, MpcConfig, PidConfig, load_preset
from .interfuser import InterfuserController
from .pid import PidController


def make_controller(preset: str | Path, vehicle: VehicleParams | None = None) -> Controller:
    """Load a preset (validated) and build its controller."""
    cfg = load_preset(preset)
    if isinstance(cfg, PidConfig):
        return PidController(cfg, vehicle)
    if isinstance(cfg, InterfuserConfig):
        return InterfuserController(cfg, vehicle)
    if isinstance(cfg, MpcConfig):
        from .mpc_controller import MpcController  # lazy: loads casadi, osqp, scipy

        return MpcController(cfg, vehicle)
    raise TypeError(f"no controller for {type(cfg).__name__}")  # pragma: no cover
