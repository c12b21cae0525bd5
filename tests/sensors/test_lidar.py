"""Lidar geometry (boxes where they are, occlusion, range, ego body, kerbs
and buildings), noise determinism and the weather presets' effects."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from sensor_scenes import actor_at, ego_at, make_obs

from fusionassurance.sensors import LidarConfig, weather_preset
from fusionassurance.sensors.actors import actor_prisms, ego_prism
from fusionassurance.sensors.lidar import Lidar
from fusionassurance.sensors.scene import Prisms, scene_for

EMPTY = scene_for(None)
CLEAR = weather_preset("clear")
EGO = ego_at(30.0, -20.0, 0.6)  # off the origin and turned: every frame transform is exercised


def scan(actors=(), ego=EGO, cfg=LidarConfig(), weather=CLEAR, seed=0, scene=EMPTY):
    lidar = Lidar(cfg)
    boxes, _ = actor_prisms(actors, ego.x, ego.y, 100.0)
    return lidar.scan(scene, ego, Prisms.concat([boxes, ego_prism(ego)]), weather, np.random.default_rng(seed))


def above_ground(pts, z=0.05):
    return pts[pts[:, 2] > z]


def test_points_are_ego_frame_xyzi_float32():
    pts = scan()
    assert pts.dtype == np.float32 and pts.ndim == 2 and pts.shape[1] == 4
    assert len(pts) > 5000
    # empty world: every return is flat ground
    assert np.abs(pts[:, 2]).max() < 0.02
    assert (pts[:, 3] > 0).all()


def test_box_at_known_pose_appears_where_it_is():
    # a 4 x 2 x 1.5 m car whose centre is 12 m ahead, 3 m left, parallel to the ego
    pts = above_ground(scan([actor_at(EGO, 12.0, 3.0, size=(4.0, 2.0, 1.5))]))
    assert len(pts) > 80
    tol = 0.06  # range noise
    assert pts[:, 0].min() == pytest.approx(10.0, abs=tol)  # the rear face faces the sensor
    assert pts[:, 0].max() <= 14.0 + tol
    assert pts[:, 1].min() >= 2.0 - tol and pts[:, 1].max() <= 4.0 + tol
    assert pts[:, 2].max() <= 1.5 + tol
    # the roof is seen from the 2.1 m mount
    assert (np.abs(pts[:, 2] - 1.5) < tol).sum() > 10


@pytest.mark.parametrize("rel_yaw", [0.0, 0.8, math.pi / 2])
def test_rotated_box_points_lie_inside_its_footprint(rel_yaw):
    a = actor_at(EGO, 9.0, -4.0, rel_yaw, size=(4.6, 1.8, 1.5))
    pts = above_ground(scan([a]))
    c, s = math.cos(rel_yaw), math.sin(rel_yaw)
    dx, dy = pts[:, 0] - 9.0, pts[:, 1] + 4.0
    along, across = c * dx + s * dy, -s * dx + c * dy
    assert len(pts) > 50
    assert np.abs(along).max() <= 2.3 + 0.08 and np.abs(across).max() <= 0.9 + 0.08


def test_heights_by_class():
    ped = actor_at(EGO, 8.0, 0.0, cls="pedestrian", size=(0.5, 0.6, 1.75))
    pts = above_ground(scan([ped]))
    assert pts[:, 2].max() == pytest.approx(1.75, abs=0.12)
    # an actor that reports no height gets its class default
    zero = actor_at(EGO, 8.0, 0.0, cls="pedestrian", size=(0.5, 0.6, 0.0))
    assert above_ground(scan([zero]))[:, 2].max() == pytest.approx(1.75, abs=0.12)


def test_nearer_box_hides_the_one_behind_it():
    wall = actor_at(EGO, 10.0, 0.0, cls="static", size=(1.0, 5.0, 3.0))
    car = actor_at(EGO, 20.0, 0.0, size=(4.0, 2.0, 1.5))
    alone = above_ground(scan([car]))
    assert (alone[:, 0] > 17.0).sum() > 30
    both = above_ground(scan([wall, car]))
    assert (both[:, 0] > 12.0).sum() == 0  # nothing behind the wall is seen
    assert both[:, 0].min() == pytest.approx(9.5, abs=0.06)
    # the ground behind the wall is in its shadow
    ground = scan([wall])
    behind = ground[(ground[:, 0] > 11.0) & (ground[:, 0] < 30.0) & (np.abs(ground[:, 1]) < 1.0)]
    assert len(behind) == 0


def test_points_beyond_range_are_dropped():
    cfg = LidarConfig(range_m=30.0)
    pts = scan(cfg=cfg)
    r = np.sqrt(pts[:, 0] ** 2 + pts[:, 1] ** 2 + (pts[:, 2] - cfg.z_m) ** 2)
    assert r.max() <= 30.0 + 0.1
    far = actor_at(EGO, 35.0, 0.0, cls="static", size=(1.0, 6.0, 4.0))
    assert len(above_ground(scan([far], cfg=cfg))) == 0
    assert len(above_ground(scan([far], cfg=LidarConfig(range_m=50.0)))) > 20


def test_beam_and_column_counts_are_configurable():
    few = scan(cfg=LidarConfig(beams=8, azimuth_steps=90))
    many = scan(cfg=LidarConfig(beams=32, azimuth_steps=720))
    assert len(few) <= 8 * 90 < len(many) <= 32 * 720
    # columns are evenly spread over 360 degrees
    az = np.arctan2(few[:, 1], few[:, 0])
    assert len(np.unique(np.round(az, 4))) == 90


def test_the_ego_body_blocks_the_lowest_rays():
    pts = scan()
    e = EGO
    # no return from inside the ego's own box (ego frame: box centre 0.2 m behind the origin)
    inside = (np.abs(pts[:, 0] + 0.2) < 2.45) & (np.abs(pts[:, 1]) < 1.0)
    assert inside.sum() == 0
    assert np.hypot(pts[:, 0], pts[:, 1]).min() > 3.0
    assert e.length == 4.9


def test_noise_is_deterministic_under_a_seed():
    rain = weather_preset("hard_rain")
    car = [actor_at(EGO, 10.0, 2.0)]
    a, b = scan(car, weather=rain, seed=3), scan(car, weather=rain, seed=3)
    np.testing.assert_array_equal(a, b)
    c = scan(car, weather=rain, seed=4)
    assert len(a) != len(c) or not np.array_equal(a, c)


def test_rain_drops_points_and_adds_near_clutter():
    clear = scan()
    rain = scan(weather=weather_preset("hard_rain"))
    assert len(rain) < 0.85 * len(clear)
    near = rain[np.hypot(rain[:, 0], rain[:, 1]) < 3.0]  # nothing real is this close (the ego blocks it)
    assert len(near) > 20
    assert len(clear[np.hypot(clear[:, 0], clear[:, 1]) < 3.0]) == 0


def test_fog_shortens_the_range():
    clear, fog = scan(), scan(weather=weather_preset("fog"))
    rc, rf = np.hypot(clear[:, 0], clear[:, 1]), np.hypot(fog[:, 0], fog[:, 1])
    assert rf.max() < 26.0 < rc.max()
    # a car at 22 m: seen clearly, lost (or nearly) in fog
    car = [actor_at(EGO, 22.0, 0.0, cls="static", size=(2.0, 3.0, 2.0))]

    def on_car(p):
        p = above_ground(p)
        return (p[:, 0] > 20.5).sum()

    assert on_car(scan(car)) > 50
    assert on_car(scan(car, weather=weather_preset("fog"))) < 0.3 * on_car(scan(car))
    # intensities fall with distance in fog
    band_f, band_c = (rf > 7) & (rf < 10), (rc > 7) & (rc < 10)
    assert fog[band_f, 3].mean() < 0.5 * clear[band_c, 3].mean()
    # weak ground returns are lost first: the road beyond 15 m is gone in fog
    assert (rf > 15).sum() == 0 and (rc > 15).sum() > 3000


def test_wet_asphalt_loses_distant_ground_returns(town01_net):
    scene = scene_for(town01_net)
    ego = ego_at(100.0, -1.75, 0.0)  # on the south street, heading east
    dry = scan(ego=ego, scene=scene)
    wet = scan(ego=ego, scene=scene, weather=replace(CLEAR, wetness=1.0))

    def road_far(p):
        return ((np.abs(p[:, 1]) < 2.5) & (p[:, 0] > 15.0) & (p[:, 2] < 0.05)).sum()

    assert road_far(wet) < 0.5 * road_far(dry)


def test_kerbs_sidewalks_and_buildings_on_town01(town01_net):
    scene = scene_for(town01_net)
    ego = ego_at(100.0, -1.75, 0.0)
    pts = scan(ego=ego, scene=scene)
    # sidewalk top (kerb height) beside the road on both sides
    side = pts[(np.abs(pts[:, 2] - 0.15) < 0.03) & (np.abs(pts[:, 0]) < 15.0)]
    assert (side[:, 1] < -1.5).sum() > 50 and (side[:, 1] > 3.0).sum() > 50
    # roadside structures: tall returns
    assert (pts[:, 2] > 3.0).sum() > 100
