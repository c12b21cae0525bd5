"""Controllers by preset: ``make_controller('mpc_pf')`` or a path to a TOML
file. A user's Controller class (``'file.py:Class'``) is loaded one layer
up, by ``plugins.make_controller``."""

from __future__ import annotations

from pathlib import Path

from .base import Controller
from .config import InterfuserConfig, MpcConfig, PidConfig, load_preset
from ..core.vehicle import VehicleParams


def make_controller(preset: str | Path, vehicle: VehicleParams | None = None) -> Controller:
    """Load a preset (validated) and build its controller."""
    cfg = load_preset(preset)
    if isinstance(cfg, PidConfig):
        from .pid import PidController

        return PidController(cfg, vehicle)
    if isinstance(cfg, InterfuserConfig):
        from .interfuser import InterfuserController

        return InterfuserController(cfg, vehicle)
    if isinstance(cfg, MpcConfig):
        from .safety_controller import MpcController

        return MpcController(cfg, vehicle)
    raise TypeError(f"no controller for {type(cfg).__name__}")  # pragma: no cover
