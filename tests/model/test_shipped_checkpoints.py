"""The checkpoints the network agents load by default are in the repository,
small, loadable with ``weights_only``, made with the shipped configuration of
their lidar encoder, and trained (their own validation metrics say so)."""

from __future__ import annotations

import pytest
import torch

from fusionassurance.agents.network import DEFAULT_CHECKPOINTS
from fusionassurance.model.settings import CONFIG_DIR, load_config
from fusionassurance.model.train import load_checkpoint

CONFIGS = {"pointpillars": CONFIG_DIR / "default.toml", "histogram": CONFIG_DIR / "histogram.toml"}


@pytest.mark.parametrize("encoder", sorted(DEFAULT_CHECKPOINTS))
def test_shipped_checkpoint(encoder):
    path = DEFAULT_CHECKPOINTS[encoder]
    assert path.is_file(), f"{path} is not shipped"
    assert path.stat().st_size < 50e6
    assert isinstance(torch.load(path, map_location="cpu", weights_only=True), dict)
    model, meta = load_checkpoint(path)
    assert model.cfg.lidar_encoder == encoder
    # made with the configuration file that README names for it (settings added since at their defaults)
    assert model.cfg == load_config(CONFIGS[encoder])[0]
    m = meta["metrics"]
    assert m["val_frames"] > 1000  # validated on held-out routes
    assert m["val_wp_l2_0.5s"] < 1.0 and m["val_wp_l2_5.0s"] < 8.0
    assert m["val_bev_recall"] > 0.5 and m["val_bev_precision"] > 0.5
    assert m["val_red_light_accuracy"] > 0.9 and m["val_junction_accuracy"] > 0.9
