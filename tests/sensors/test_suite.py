"""The suite's entry point: one call per agent step, frame layout, seeded
noise, and a live SUMO frame (render_route writes the PNGs)."""

from __future__ import annotations

import numpy as np
import pytest
from sensor_scenes import actor_at, ego_at, make_obs

from fusionassurance.sensors import BEV_LAYERS, SensorConfig, SensorFrame, SensorSuite


def test_frame_layout(suite, town01_net):
    ego = ego_at(100.0, -1.75, 0.0)
    frame = suite.render(make_obs(ego, [actor_at(ego, 10.0, 0.0)], network=town01_net, t=3.4))
    assert isinstance(frame, SensorFrame) and frame.t == 3.4
    assert set(frame.cameras) == {"front", "left", "right"}
    assert all(img.shape == (120, 160, 3) and img.dtype == np.uint8 for img in frame.cameras.values())
    assert frame.lidar.dtype == np.float32 and frame.lidar.shape[1] == 4
    assert frame.bev.shape == (BEV_LAYERS, 144, 112)
    assert {"lidar", "camera_front", "camera_left", "camera_right", "bev", "total"} <= set(frame.timings_ms)
    assert frame.cpu_ms == {}  # the thread-CPU clock is read only when asked for
    obs = make_obs(ego, [actor_at(ego, 10.0, 0.0)], network=town01_net, t=3.4)
    plain, timed = SensorSuite(seed=5).render(obs), SensorSuite(seed=5, measure_cpu=True).render(obs)
    assert set(timed.cpu_ms) == set(timed.timings_ms) and timed.cpu_ms["total"] > 0
    assert all(np.array_equal(timed.cameras[k], plain.cameras[k]) for k in plain.cameras)  # timing changes nothing
    assert np.array_equal(timed.lidar, plain.lidar)
    labels = suite.labels(make_obs(ego, [actor_at(ego, 10.0, 0.0)], network=town01_net))
    assert labels["bev_objects"].shape == (20, 20, 7)


def test_presets_default_to_the_route_and_noise_follows_the_suite_seed(town01_net):
    obs = make_obs(ego_at(100.0, -1.75, 0.0), network=town01_net)
    a = SensorSuite(seed=3).render(obs, "soft_rain")
    b = SensorSuite(seed=3).render(obs, "soft_rain")
    c = SensorSuite(seed=4).render(obs, "soft_rain")
    assert a.weather == "soft_rain" and a.daylight == "noon"
    np.testing.assert_array_equal(a.lidar, b.lidar)
    np.testing.assert_array_equal(a.cameras["front"], b.cameras["front"])
    assert not np.array_equal(a.cameras["front"], c.cameras["front"])
    # consecutive frames draw fresh noise
    s = SensorSuite(seed=3)
    f1, f2 = s.render(obs, "soft_rain"), s.render(obs, "soft_rain")
    assert not np.array_equal(f1.cameras["front"], f2.cameras["front"])


def test_smaller_sensors_by_config(town01_net):
    from fusionassurance.sensors import CameraConfig, LidarConfig

    cfg = SensorConfig(cameras=(CameraConfig("front", width_px=64, height_px=48),), lidar=LidarConfig(beams=16))
    frame = SensorSuite(cfg).render(make_obs(ego_at(100.0, -1.75, 0.0), network=town01_net))
    assert list(frame.cameras) == ["front"] and frame.cameras["front"].shape == (48, 64, 3)
    assert len(frame.lidar) <= 16 * 720


def test_live_frame_from_sumo(tmp_path):
    """A short live run: render_route drives town01_01 for 3 s and writes the PNGs."""
    import cv2

    from fusionassurance.running.drive import render_route

    paths = render_route("town01_01", 3.0, tmp_path, seed=1)
    names = {p.name for p in paths}
    for part in ("front", "left", "right", "cameras", "lidar_top", "lidar_side", "bev"):
        assert f"town01_01_t3_{part}.png" in names
    front = cv2.imread(str(tmp_path / "town01_01_t3_front.png"))
    assert front.shape == (120, 160, 3) and front.std() > 10
    top = cv2.imread(str(tmp_path / "town01_01_t3_lidar_top.png"))
    assert (top.sum(2) > 0).sum() > 1000
