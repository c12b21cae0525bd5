"""The network can fit a tiny batch: the training loss falls by an order of magnitude."""

from __future__ import annotations

import torch

from fusionassurance.model.settings import TrainConfig
from fusionassurance.model.network import PlannerNet
from fusionassurance.model.train import losses


def test_overfits_a_tiny_batch(tiny_cfg, synthetic_batch):
    model = PlannerNet(tiny_cfg)
    batch, tgt = synthetic_batch(2)
    cfg = TrainConfig()
    opt = torch.optim.AdamW(model.parameters(), lr=3e-3, weight_decay=0.0)
    first = None
    for step in range(130):
        loss = losses(model(batch), tgt, cfg)
        if first is None:
            first = {k: float(v.detach()) for k, v in loss.items()}
        opt.zero_grad()
        loss["total"].backward()
        opt.step()
    last = {k: float(v.detach()) for k, v in losses(model(batch), tgt, cfg).items()}
    assert last["total"] < 0.1 * first["total"], (first, last)
    assert last["waypoint_l1"] < 0.1 * first["waypoint_l1"]
