"""BEV raster: static layers from the network, actors, route and signal
states where they belong; the lidar histogram."""

from __future__ import annotations

import math

import numpy as np
import pytest
from sensor_scenes import LightAhead, actor_at, ego_at, make_obs

from fusionassurance.sensors import BEV_LAYERS, BevConfig, BevLayer, bev_rgb, lidar_histogram
from fusionassurance.sensors.bev import bev_px_to_ego, bev_shape, ego_to_bev_px


def px(cfg, ex, ey):
    c, r = ego_to_bev_px(cfg, np.array([[ex, ey]]))[0]
    return int(round(r)), int(round(c))


def test_layout_and_pixel_transforms():
    cfg = BevConfig()
    assert bev_shape(cfg) == (144, 112)
    # row 0 is the front edge, column 0 the left edge
    assert px(cfg, cfg.x_max_m - 0.125, cfg.y_max_m - 0.125) == (0, 0)
    assert px(cfg, cfg.x_min_m + 0.125, cfg.y_min_m + 0.125) == (143, 111)
    pts = np.array([[3.3, -2.1], [-7.9, 13.9]])
    np.testing.assert_allclose(bev_px_to_ego(cfg, ego_to_bev_px(cfg, pts)), pts, atol=1e-9)


def test_actors_are_drawn_in_their_class_layer_at_their_pose(suite):
    ego = ego_at(12.0, -30.0, 1.1)
    car = actor_at(ego, 10.0, 4.0, 0.3)
    ped = actor_at(ego, 6.0, -5.0, cls="pedestrian", size=(0.6, 0.6, 1.75))
    bike = actor_at(ego, 15.0, -2.0, cls="bicycle", size=(1.8, 0.65, 1.7))
    far = actor_at(ego, 45.0, 0.0)  # outside the raster
    bev = suite.render(make_obs(ego, [car, ped, bike, far])).bev
    cfg = suite.config.bev
    assert bev.shape == (BEV_LAYERS, 144, 112) and bev.dtype == np.uint8
    assert bev[BevLayer.VEHICLE][px(cfg, 10.0, 4.0)] == 1
    assert bev[BevLayer.PEDESTRIAN][px(cfg, 6.0, -5.0)] == 1
    assert bev[BevLayer.BICYCLE][px(cfg, 15.0, -2.0)] == 1
    assert bev[BevLayer.EGO][px(cfg, 0.0, 0.0)] == 1
    # footprints have the right area (4 x 2 m at 0.25 m cells = 128 cells)
    assert int(bev[BevLayer.VEHICLE].sum()) == pytest.approx(128, rel=0.25)  # boundary cells count
    assert int(bev[BevLayer.PEDESTRIAN].sum()) == pytest.approx(0.36 / 0.0625, abs=4)
    # the car's long axis is turned 0.3 rad: cells 1.8 m along it are set, 1.8 m across are not
    along = (10.0 + 1.8 * math.cos(0.3), 4.0 + 1.8 * math.sin(0.3))
    across = (10.0 - 1.8 * math.sin(0.3), 4.0 + 1.8 * math.cos(0.3))
    assert bev[BevLayer.VEHICLE][px(cfg, *along)] == 1 and bev[BevLayer.VEHICLE][px(cfg, *across)] == 0


def test_static_layers_route_and_lights_on_town01(suite, town01_net):
    ego = ego_at(175.0, -1.75, 0.0)  # 12.5 m before the signalised T, eastbound lane
    lights = [LightAhead("s", 5, "r", 10.25, 187.5, -1.75)]
    bev = suite.render(make_obs(ego, network=town01_net, lights=lights)).bev
    cfg = suite.config.bev
    assert bev[BevLayer.DRIVABLE][px(cfg, 5.0, 0.0)] == 1
    assert bev[BevLayer.DRIVABLE][px(cfg, 5.0, -9.0)] == 0
    assert bev[BevLayer.SIDEWALK][px(cfg, 5.0, -2.75)] == 1  # the 2 m sidewalk right of the 3.5 m lane
    assert bev[BevLayer.LANE_LINE][px(cfg, 5.0, 1.75)] == 1  # centre line
    assert bev[BevLayer.ROUTE][px(cfg, 8.0, 0.0)] == 1 and bev[BevLayer.ROUTE][px(cfg, 8.0, 3.5)] == 0
    # the red light on the ego's stop line (x = 187.5 - 0.4 in map = 12.1 m ahead)
    red = np.argwhere(bev[BevLayer.LIGHT_RED])
    assert len(red) > 0
    xy = bev_px_to_ego(cfg, red[:, ::-1])
    assert np.abs(xy[:, 0] - 12.1).max() < 0.6 and np.abs(xy[:, 1]).max() < 1.75 + 0.7  # lane half width + line
    assert bev[BevLayer.STOP_LINE][px(cfg, 12.1, 0.0)] == 1
    rgb = bev_rgb(bev, 2)
    assert rgb.shape == (288, 224, 3)


def test_lidar_histogram_counts_points_below_and_above():
    pts = np.array([[5.1, 1.1, 0.0, 0.2], [5.1, 1.1, 0.05, 0.2], [5.1, 1.1, 1.2, 0.2], [40.0, 0.0, 0.0, 0.1],
                    [-1.0, 0.0, 0.0, 0.1]], np.float32)
    h = lidar_histogram(pts, max_count=5.0)
    assert h.shape == (2, 112, 112)
    r, c = int((28.0 - 5.1) / 0.25), int((14.0 - 1.1) / 0.25)
    assert h[0, r, c] == pytest.approx(2 / 5) and h[1, r, c] == pytest.approx(1 / 5)
    assert h.sum() == pytest.approx(3 / 5)
