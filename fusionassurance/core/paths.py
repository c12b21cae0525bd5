"""Where the project's data lives, and where SUMO is installed."""

from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]  # fusionassurance/core/paths.py
SUMO_NETS_DIR = REPO_ROOT / "sumo_nets"
SCENARIOS_DIR = REPO_ROOT / "scenarios"
ROUTES_DIR = SCENARIOS_DIR / "routes"
PRESETS_DIR = SCENARIOS_DIR / "presets"
RESULTS_DIR = REPO_ROOT / "results"
CHECKPOINTS_DIR = REPO_ROOT / "fusionassurance" / "model" / "checkpoints"
"""the shipped planner checkpoints (trained by ``runner.py train``; see the README there)"""


def cache_root() -> Path:
    """``$FUSIONASSURANCE_CACHE``, else ``$XDG_CACHE_HOME`` or ``~/.cache``, then ``fusionassurance``:
    what the package builds once per machine (``model.runtime``'s ONNX exports, ``model.native``)."""
    root = os.environ.get("FUSIONASSURANCE_CACHE")
    if root:
        return Path(root)
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "fusionassurance"


@lru_cache(maxsize=1)
def sumo_home() -> Path:
    """SUMO_HOME of the pip-installed eclipse-sumo (or the environment's)."""
    try:
        import sumo  # lazy: loads sumo; eclipse-sumo wheel

        home = Path(sumo.SUMO_HOME)
    except ImportError:
        env = os.environ.get("SUMO_HOME")
        if not env:
            raise RuntimeError("SUMO not found: pip install eclipse-sumo, or set SUMO_HOME")
        home = Path(env)
    os.environ.setdefault("SUMO_HOME", str(home))
    return home


def sumo_binary(name: str) -> str:
    """Path of a SUMO executable (sumo, sumo-gui, netconvert, ...)."""
    path = sumo_home() / "bin" / name
    if not path.exists():
        raise RuntimeError(f"SUMO binary '{name}' not found under {path.parent}")
    return str(path)
