"""Checkpoints round-trip through ``torch.load(weights_only=True)`` with their
config; a damaged or mismatched one gives one clear error naming the file."""

from __future__ import annotations

import dataclasses

import pytest
import torch

from fusionassurance.model.network import PlannerNet
from fusionassurance.model.train import CheckpointError, load_checkpoint, save_checkpoint


def test_round_trip(tmp_path, tiny_cfg, synthetic_batch):
    model = PlannerNet(tiny_cfg).eval()
    path = save_checkpoint(tmp_path / "m.pt", model, epoch=3, metrics={"val_wp_l2_mean": 1.5, "note": "x"})
    raw = torch.load(path, weights_only=True)
    assert raw["model_config"]["d_model"] == tiny_cfg.d_model and isinstance(raw["model_config"], dict)
    loaded, meta = load_checkpoint(path)
    assert loaded.cfg == tiny_cfg and meta["epoch"] == 3 and meta["metrics"] == {"val_wp_l2_mean": 1.5}
    batch, _ = synthetic_batch(2)
    with torch.no_grad():
        a, b = model(batch), loaded(batch)
    for k in a:
        torch.testing.assert_close(a[k], b[k])


def test_corrupt_file(tmp_path, tiny_cfg):
    path = save_checkpoint(tmp_path / "m.pt", PlannerNet(tiny_cfg))
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    with pytest.raises(CheckpointError, match="m.pt: not a readable checkpoint"):
        load_checkpoint(path)


def test_missing_and_foreign_files(tmp_path):
    with pytest.raises(CheckpointError, match="nope.pt: checkpoint not found"):
        load_checkpoint(tmp_path / "nope.pt")
    torch.save({"weights": torch.zeros(2)}, tmp_path / "other.pt")
    with pytest.raises(CheckpointError, match="other.pt: not a fusionassurance-planner checkpoint"):
        load_checkpoint(tmp_path / "other.pt")


def test_weights_not_matching_the_config(tmp_path, tiny_cfg):
    path = save_checkpoint(tmp_path / "m.pt", PlannerNet(tiny_cfg))
    data = torch.load(path, weights_only=True)
    data["model_config"]["d_model"] = 64  # the weights are for 32
    torch.save(data, path)
    with pytest.raises(CheckpointError, match="m.pt: weights do not match the model config"):
        load_checkpoint(path)
    data["model_config"]["lidar_encoder"] = "sonar"
    torch.save(data, path)
    with pytest.raises(CheckpointError, match="m.pt: weights do not match"):
        load_checkpoint(path)


def test_histogram_variant_round_trips(tmp_path, tiny_cfg):
    cfg = dataclasses.replace(tiny_cfg, lidar_encoder="histogram")
    loaded, _ = load_checkpoint(save_checkpoint(tmp_path / "h.pt", PlannerNet(cfg)))
    assert loaded.cfg.lidar_encoder == "histogram"
