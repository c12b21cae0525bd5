"""Controllers by preset: ``make_controller('mpc_pf')``, a path to a TOML file,
or a user's Controller class (``'file.py:Class'`` / ``'package.module:Class'``,
``fusionassurance.plugins``)."""

from __future__ import annotations

from pathlib import Path

from .base import Controller
from .config import InterfuserConfig, MpcConfig, PidConfig, load_preset
from .vehicle_model import VehicleParams


def make_controller(preset: str | Path, vehicle: VehicleParams | None = None) -> Controller:
    """Load a preset (validated) and build its controller; a plug-in spec
    makes the user's class (``plugins.make_controller``)."""
    from .. import plugins

    if plugins.is_spec(preset):
        return plugins.make_controller(str(preset), vehicle or VehicleParams())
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
