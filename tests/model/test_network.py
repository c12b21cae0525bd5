"""Tensor shapes through every module of the planner network, and the
geometry that ties its grids to the sensors and the BEV map."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from fusionassurance.model.network import BEV_RAW, CameraBackbone, HistogramLidar, LidarGrid, PlannerNet, PointPillars, WaypointGru, bev_cell_centres, decode_outputs, sine_encoding_2d
from fusionassurance.core.planner_output import PlannerOutput
from fusionassurance.sensors.bev import lidar_histogram


def test_camera_backbone_eighth_resolution(tiny_cfg):
    cam = CameraBackbone(tiny_cfg)
    x = torch.rand(2, 3, 120, 160)
    assert cam.features(x).shape == (2, tiny_cfg.camera_channels[-1], 15, 20)  # H/8 x W/8
    assert cam(x).shape == (2, tiny_cfg.d_model, 7, 10)  # pooled 2x2 into tokens


def test_pointpillars_shapes_and_scatter(tiny_cfg):
    pp = PointPillars(tiny_cfg)
    # one point at ego (10.1, 3.1): row floor((28 - 10.1) / 0.25) = 71, column floor((14 - 3.1) / 0.25) = 43
    pts = torch.tensor([[10.1, 3.1, 0.5, 0.2], [100.0, 0.0, 0.0, 0.0]])  # the second is outside the crop
    img = pp.pseudo_image(pts, torch.tensor([1, 1]), 2)
    assert img.shape == (2, tiny_cfg.pointnet_channels, 112, 112)  # 8 l_y x 4 l_x pillars
    nz = torch.nonzero(img.abs().sum(1))
    assert nz.tolist() == [[1, 71, 43]]
    out = pp(pts, torch.tensor([0, 1]), 2)
    assert out.shape == (2, tiny_cfg.d_model, 14, 14)  # l_y x l_x / 2


def test_histogram_matches_the_sensor_histogram(tiny_cfg):
    rng = np.random.default_rng(0)
    pts = rng.uniform([-2, -15, -0.5, 0], [30, 15, 3, 1], (5000, 4)).astype(np.float32)
    enc = HistogramLidar(tiny_cfg)
    h = enc.histogram(torch.from_numpy(pts), torch.zeros(len(pts), dtype=torch.long), 1)[0].numpy()
    assert h.shape == (2, 112, 112)
    np.testing.assert_allclose(h, lidar_histogram(pts[pts[:, 2] >= -1.0]), atol=1e-6)
    assert enc(torch.from_numpy(pts), torch.zeros(len(pts), dtype=torch.long), 1).shape == (1, tiny_cfg.d_model, 14, 14)


def test_sine_encoding_distinct_positions():
    pe = sine_encoding_2d(14, 14, 32)
    assert pe.shape == (196, 32)
    d = torch.cdist(pe, pe) + torch.eye(196) * 1e3
    assert float(d.min()) > 1e-3


def test_waypoint_gru_is_autoregressive():
    gru = WaypointGru(32, 16)
    q, goal = torch.randn(3, 10, 32), torch.randn(3, 2)
    wp = gru(q, goal, torch.tensor([1.0, 2.0, 3.0]))
    assert wp.shape == (3, 10, 2)
    # step k only sees queries 0..k: changing a later query leaves the earlier waypoints alone
    q2 = q.clone()
    q2[:, 6] += 1.0
    wp2 = gru(q2, goal, torch.tensor([1.0, 2.0, 3.0]))
    torch.testing.assert_close(wp[:, :6], wp2[:, :6])
    assert not torch.allclose(wp[:, 6:], wp2[:, 6:])


def test_bev_queries_read_the_lidar_grid_at_the_map_cells(tiny_cfg):
    model = PlannerNet(tiny_cfg)
    g = LidarGrid(tiny_cfg)
    bx, by = bev_cell_centres()
    fmap = torch.zeros(1, 1, 14, 14)  # 2 m cells of the lidar grid at 1/8
    fmap[0, 0, 13 - 3, 7 - 2] = 1.0  # x in [6, 8), y in [2, 4)
    s = torch.nn.functional.grid_sample(fmap, model.bev_grid, mode="nearest", align_corners=False)[0, 0].numpy()
    hot = (bx >= 6) & (bx < 8) & (by >= 2) & (by < 4)
    assert np.array_equal(s > 0.5, hot)
    assert g.rows == g.cols == 112


@pytest.mark.parametrize("lidar", ["pointpillars", "histogram"])
def test_planner_net_outputs(tiny_cfg, synthetic_batch, lidar):
    import dataclasses

    model = PlannerNet(dataclasses.replace(tiny_cfg, lidar_encoder=lidar)).eval()
    batch, _ = synthetic_batch(3)
    with torch.no_grad():
        out = model(batch)
    assert out["waypoints"].shape == (3, 10, 2)
    assert out["bev_logit"].shape == (3, 20, 20)
    assert out["bev_reg"].shape == (3, 20, 20, 7)
    for k in ("red_light_logit", "stop_sign_logit", "junction_logit"):
        assert out[k].shape == (3,)
    plans = decode_outputs(out)
    assert len(plans) == 3 and all(isinstance(p, PlannerOutput) for p in plans)
    p = plans[0]
    assert p.bev.shape == (20, 20, 7) and 0.0 <= p.p_red_light <= 1.0 and 0.0 <= p.p_junction <= 1.0
    assert np.all(p.bev[..., 4:6] >= 0.0)  # lengths and widths are positive
    assert BEV_RAW == 8


@pytest.mark.parametrize("speed_input", [True, False])
def test_speed_input_switch(tiny_cfg, synthetic_batch, speed_input):
    """speed_input = false: the outputs do not depend on the measured speed
    (the inertia problem's cure); true: they do."""
    import dataclasses

    torch.manual_seed(0)
    model = PlannerNet(dataclasses.replace(tiny_cfg, speed_input=speed_input)).eval()
    batch, _ = synthetic_batch(2)
    still = {**batch, "speed": torch.zeros_like(batch["speed"])}
    fast = {**batch, "speed": torch.full_like(batch["speed"], 8.0)}
    with torch.no_grad():
        a, b = model(still), model(fast)
    same = all(torch.equal(a[k], b[k]) for k in ("waypoints", "bev_logit", "red_light_logit"))
    assert same is (not speed_input)


def test_default_model_is_cpu_sized():
    from fusionassurance.model.settings import load_config
    from fusionassurance.model.network import parameter_count

    n = parameter_count(PlannerNet(load_config()[0]))
    assert 2e5 < n < 5e6


def test_path_head_outputs_and_loss(tiny_cfg, synthetic_batch):
    """path_head = true: 10 path points per sample, in the PlannerOutput and in
    the loss (labelled points only); false: neither."""
    import dataclasses

    from fusionassurance.model.settings import TrainConfig
    from fusionassurance.model.train import losses

    batch, tgt = synthetic_batch(3)
    assert "path_m" not in tgt  # synthetic frames carry no path label
    off = PlannerNet(tiny_cfg).eval()
    on = PlannerNet(dataclasses.replace(tiny_cfg, path_head=True)).eval()
    with torch.no_grad():
        a, b = off(batch), on(batch)
    assert "path" not in a and b["path"].shape == (3, 10, 2)
    assert decode_outputs(a)[0].path_m is None
    np.testing.assert_allclose(decode_outputs(b)[1].path_m, b["path"][1].numpy(), atol=1e-6)
    tgt = dict(tgt, path_m=torch.zeros(3, 10, 2), path_valid=torch.zeros(3, 10, dtype=torch.bool))
    tgt["path_valid"][0, :4] = True
    loss = losses(b, tgt, TrainConfig())
    want = (b["path"][0, :4]).abs().mean()
    assert torch.allclose(loss["path_l1"], want)
    assert torch.allclose(loss["total"], losses(b, {k: v for k, v in tgt.items() if not k.startswith("path")},
                                                TrainConfig())["total"] + want)
