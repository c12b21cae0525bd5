"""The checkpoints the project ships (``model/checkpoints``), one per lidar
encoder: what a network agent loads when it is given none."""

from __future__ import annotations

from pathlib import Path

from ..core.paths import CHECKPOINTS_DIR

DEFAULT_CHECKPOINTS = {"pointpillars": CHECKPOINTS_DIR / "planner_pointpillars.pt",
                       "histogram": CHECKPOINTS_DIR / "planner_histogram.pt"}
"""the shipped checkpoint of each lidar encoder"""


def default_checkpoint(lidar_encoder: str) -> Path:
    return DEFAULT_CHECKPOINTS[lidar_encoder]
