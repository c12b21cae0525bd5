"""Cameras: boxes where the pinhole model puts them in each of the three
views, occlusion (incl. buildings drawn after what they hide), lane
markings, signal colours, and what each preset does to the image."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from sensor_scenes import LightAhead, actor_at, ego_at, make_obs

from fusionassurance.sensors import SensorSuite, daylight_preset, weather_preset
from fusionassurance.sensors.camera import Camera
from fusionassurance.sensors.settings import CameraConfig
from fusionassurance.sensors.scene import Kind, Material, Prisms, StaticScene, scene_for

EGO = ego_at(-40.0, 25.0, -0.9)


def expected_px(cam_cfg: CameraConfig, ex: float, ey: float, ez: float) -> tuple[int, int]:
    """Pinhole projection written out independently of the renderer (ego frame in, pixel out)."""
    f = (cam_cfg.width_px / 2) / math.tan(math.radians(cam_cfg.fov_deg) / 2)
    yaw = math.radians(cam_cfg.yaw_deg)
    dx, dy, dz = ex - cam_cfg.x_m, ey - cam_cfg.y_m, ez - cam_cfg.z_m
    fwd = math.cos(yaw) * dx + math.sin(yaw) * dy
    left = -math.sin(yaw) * dx + math.cos(yaw) * dy
    return (int(round((cam_cfg.width_px - 1) / 2 - f * left / fwd)),
            int(round((cam_cfg.height_px - 1) / 2 - f * dz / fwd)))


def cams(suite: SensorSuite) -> dict[str, CameraConfig]:
    return {c.name: c for c in suite.config.cameras}


def render(suite, obs, weather="clear", daylight="noon", seed=0, **kw):
    return suite.render(obs, weather, daylight, rng=seed, **kw)


def is_blue(px):
    r, g, b = (int(v) for v in px)
    return b > 120 and b > r + 60 and b > g + 30


def test_three_cameras_in_the_interfuser_layout(suite):
    c = cams(suite)
    assert set(c) == {"front", "left", "right"}
    assert c["front"].yaw_deg == 0 and c["left"].yaw_deg == 60 and c["right"].yaw_deg == -60
    assert all(v.fov_deg == 100 for v in c.values())
    frame = render(suite, make_obs(EGO))
    for name, img in frame.cameras.items():
        assert img.shape == (c[name].height_px, c[name].width_px, 3) and img.dtype == np.uint8


@pytest.mark.parametrize("cam, where, cls, check", [
    ("front", (15.0, 0.0), "vehicle", lambda p: is_blue(p)),
    ("left", (1.3 + 10 * math.cos(math.radians(60)), 10 * math.sin(math.radians(60))), "pedestrian",
     lambda p: int(p[0]) > int(p[1]) + 60 and int(p[2]) > int(p[1]) + 50),
    ("right", (1.3 + 10 * math.cos(math.radians(-60)), 10 * math.sin(math.radians(-60))), "bicycle",
     lambda p: p[0] > 170 and 80 < p[1] < 190 and p[2] < 80),
])
def test_box_at_known_pose_appears_where_the_pinhole_model_puts_it(suite, cam, where, cls, check):
    size = {"vehicle": (4.0, 2.0, 1.5), "pedestrian": (0.6, 0.6, 1.75), "bicycle": (1.8, 0.65, 1.7)}[cls]
    rel = 0.0 if cls == "vehicle" else math.atan2(where[1], where[0])
    actor = actor_at(EGO, where[0], where[1], rel, cls=cls, size=size)
    frame = render(suite, make_obs(EGO, [actor]))
    cfg = cams(suite)[cam]
    # the near face's centre, at 40 % of the box height
    r = math.hypot(where[0] - cfg.x_m, where[1] - cfg.y_m)
    k = (r - size[0 if cls == "vehicle" else 1] / 2) / r
    near = (cfg.x_m + (where[0] - cfg.x_m) * k, cfg.y_m + (where[1] - cfg.y_m) * k)
    u, v = expected_px(cfg, near[0], near[1], 0.4 * size[2])
    assert check(frame.cameras[cam][v, u]), frame.cameras[cam][v, u]
    # and not in a camera that does not look that way
    empty = render(suite, make_obs(EGO))
    others = [n for n in ("front", "left", "right") if n != cam and not (cam == "front")]
    for other in others:
        diff = np.abs(frame.cameras[other].astype(int) - empty.cameras[other].astype(int)).sum(2)
        if other == "front":  # left/right objects at 60 deg are outside the front's 50 deg half-FOV
            assert (diff > 40).sum() == 0


def test_front_object_is_outside_the_side_cameras(suite):
    obs = make_obs(EGO, [actor_at(EGO, 15.0, 0.0)])
    a, b = render(suite, obs), render(suite, make_obs(EGO))
    for side in ("left", "right"):
        assert (np.abs(a.cameras[side].astype(int) - b.cameras[side].astype(int)).sum(2) > 40).sum() == 0
    assert (np.abs(a.cameras["front"].astype(int) - b.cameras["front"].astype(int)).sum(2) > 40).sum() > 100


def test_nearer_box_hides_the_one_behind(suite):
    wall = actor_at(EGO, 8.0, 0.0, cls="static", size=(0.5, 4.0, 3.0))
    car = actor_at(EGO, 20.0, 0.0)
    cfg = cams(suite)["front"]
    u, v = expected_px(cfg, 18.0, 0.0, 0.75)
    seen = render(suite, make_obs(EGO, [car])).cameras["front"][v, u]
    hidden = render(suite, make_obs(EGO, [car, wall])).cameras["front"][v, u]
    hidden_rev = render(suite, make_obs(EGO, [wall, car])).cameras["front"][v, u]  # order of actors is irrelevant
    assert is_blue(seen)
    for px in (hidden, hidden_rev):
        assert px[0] > 150 and px[1] > 140 and px[2] < 90, px  # the yellow static obstacle


def _building_scene(ego) -> StaticScene:
    scene = StaticScene(None)
    # a 30 m long building along the left of the road, 6..16 m left of the ego, 5..35 m ahead
    cx, cy = 20.0, 11.0
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    x, y = ego.x + c * cx - s * cy, ego.y + s * cx + c * cy
    scene.prisms = Prisms.from_rows([(x, y, ego.yaw, 30.0, 10.0, 0.0, 12.0, Material.BUILDING, Kind.BUILDING,
                                      (176.0, 150.0, 128.0), -1)])
    scene._build_index()
    return scene


def test_buildings_hide_what_is_behind_them_and_not_what_is_in_front(suite):
    scene = _building_scene(EGO)
    cfg = cams(suite)["front"]
    behind = actor_at(EGO, 28.0, 20.0, math.pi / 2)  # behind the facade as seen from the camera
    front = actor_at(EGO, 30.0, 3.0)  # on the road, in front of the far end of the facade
    frame = render(suite, make_obs(EGO, [behind, front]), scene=scene)
    img = frame.cameras["front"]
    u, v = expected_px(cfg, 28.0, 3.0, 0.7)
    assert is_blue(img[v, u]), img[v, u]
    u2, v2 = expected_px(cfg, 28.0, 19.0, 0.7)
    assert not is_blue(img[v2, u2]) and img[v2, u2][0] > 100, img[v2, u2]


def test_lane_markings_are_where_the_network_puts_them(suite, town01_net):
    ego = ego_at(100.0, -1.75, 0.0)  # south street, eastbound lane (centre line at y = 0)
    img = render(suite, make_obs(ego, network=town01_net)).cameras["front"]
    cfg = cams(suite)["front"]
    u, v = expected_px(cfg, 8.0, 1.75 - 0.1, 0.0)  # yellow centre line
    r, g, b = (int(x) for x in img[v, u])
    assert r > 150 and g > 120 and b < 90, (r, g, b)
    u, v = expected_px(cfg, 8.0, -1.75 + 0.3, 0.0)  # white edge line (0.2 m inside the lane)
    assert min(int(x) for x in img[v, u]) > 170, img[v, u]
    u, v = expected_px(cfg, 8.0, 0.0, 0.0)  # plain asphalt in the lane
    assert max(int(x) for x in img[v, u]) < 130 and abs(int(img[v, u][0]) - int(img[v, u][2])) < 25


def _lamp_px(suite, scene, ego, head: int):
    cam = suite.cameras[0]
    xyz = scene.signals.xyz[head]
    c, s = math.cos(scene.signals.facing[head]), math.sin(scene.signals.facing[head])
    pts = np.array([[xyz[0] + 0.02 * c, xyz[1] + 0.02 * s, xyz[2] + dz] for dz in (0.36, 0.0, -0.36)])
    uv, _ = cam.project_map(ego, pts)
    return [tuple(int(round(x)) for x in p) for p in uv]


@pytest.mark.parametrize("state, lamp", [("r", 0), ("y", 1), ("G", 2)])
def test_signal_heads_show_the_route_light_colour(suite, town01_net, state, lamp):
    scene = scene_for(town01_net)
    ego = ego_at(173.0, -1.75, 0.0)  # 14 m before the signalised T 's', lane sw_s_1
    head = next(i for i, (lane, z) in enumerate(zip(scene.signals.lane_id, scene.signals.xyz[:, 2]))
                if lane == "sw_s_1" and z > 4.0)
    lights = [LightAhead("s", 5, state, 187.5 - 173.0 - 2.25, 187.5, -1.75)]
    img = render(suite, make_obs(ego, network=town01_net, lights=lights)).cameras["front"]
    px = _lamp_px(suite, scene, ego, head)
    colours = [img[v, u].astype(int) for u, v in px]
    lit = colours[lamp]
    if lamp == 0:
        assert lit[0] > 180 and lit[1] < 110
    elif lamp == 1:
        assert lit[0] > 180 and lit[1] > 140 and lit[2] < 110
    else:
        assert lit[1] > 180 and lit[0] < 120
    for j, c in enumerate(colours):
        if j != lamp:
            assert c.max() < 120, (j, c)


def test_signals_off_the_route_use_the_full_states(suite, town01_net):
    scene = scene_for(town01_net)
    ego = ego_at(173.0, -1.75, 0.0)
    obs = make_obs(ego, network=town01_net)  # no route light: heads stay dark without tls_states
    heads = SensorSuite.signal_states(scene, obs)
    assert not heads.any()
    states = {"s": "G" * 10, "c": "r" * 12}
    heads = SensorSuite.signal_states(scene, obs, states)
    on_s = [i for i, t in enumerate(scene.signals.tls_id) if t == "s"]
    on_c = [i for i, t in enumerate(scene.signals.tls_id) if t == "c"]
    assert heads[on_s, 2].all() and not heads[on_s, 0].any()
    assert heads[on_c, 0].all()


def test_fog_lowers_contrast(suite, town01_net):
    ego = ego_at(100.0, -1.75, 0.0)
    obs = make_obs(ego, [actor_at(ego, 25.0, 0.0)], network=town01_net)
    clear = render(suite, obs, "clear").cameras["front"].astype(float)
    fog = render(suite, obs, "fog").cameras["front"].astype(float)
    assert fog.mean(2).std() < 0.8 * clear.mean(2).std()
    # a car 25 m ahead against the road beside it: the contrast falls by more than half
    cfg = cams(suite)["front"]
    u, v = expected_px(cfg, 23.0, 0.0, 0.6)
    u2, v2 = expected_px(cfg, 23.0, -1.5, 0.0)
    contrast = lambda img: np.abs(img[v, u] - img[v2 + 1, u2]).sum()
    assert contrast(fog) < 0.5 * contrast(clear)
    # and the far scene (just below the horizon) is nearly uniform
    band = slice(int(cfg.height_px / 2) + 1, int(cfg.height_px / 2) + 4)
    assert fog[band].std() < 0.5 * clear[band].std()


def test_night_darkens_except_headlights_and_lit_signals(suite, town01_net):
    scene = scene_for(town01_net)
    ego = ego_at(173.0, -1.75, 0.0)
    lights = [LightAhead("s", 5, "r", 12.25, 187.5, -1.75)]
    obs = make_obs(ego, network=town01_net, lights=lights)
    day = render(suite, obs, "clear", "noon").cameras
    night = render(suite, obs, "clear", "night").cameras
    assert night["left"].mean() < 0.25 * day["left"].mean()
    img = night["front"].astype(int)
    h, w = img.shape[:2]
    # the road lit by the headlights vs. the unlit verge at the image's bottom corners
    assert img[int(h * 0.85):, w // 2 - 10:w // 2 + 10].mean() > 3 * img[int(h * 0.85):, :10].mean()
    head = next(i for i, (lane, z) in enumerate(zip(scene.signals.lane_id, scene.signals.xyz[:, 2]))
                if lane == "sw_s_1" and z > 4.0)
    u, v = _lamp_px(suite, scene, ego, head)[0]
    assert img[v, u, 0] > 180  # the red lamp still glows


def test_daylight_presets_order_brightness(suite, town01_net):
    obs = make_obs(ego_at(100.0, -1.75, 0.0), network=town01_net)
    mean = {d: render(suite, obs, "clear", d).cameras["front"].mean() for d in
            ("noon", "morning", "dawn", "twilight", "night")}
    assert mean["noon"] > mean["dawn"] > mean["twilight"] > mean["night"]
    assert mean["morning"] > mean["twilight"]


def test_wet_road_is_darker(suite, town01_net):
    obs = make_obs(ego_at(100.0, -1.75, 0.0), network=town01_net)
    cfg = cams(suite)["front"]
    u, v = expected_px(cfg, 6.0, 0.0, 0.0)
    dry = render(suite, obs, "clear").cameras["front"][v - 2:v + 3, u - 5:u + 5].mean()
    wet = render(suite, obs, "wet").cameras["front"][v - 2:v + 3, u - 5:u + 5].mean()
    assert wet < 0.85 * dry


def test_rain_adds_noise_and_streaks_deterministically(suite, town01_net):
    obs = make_obs(ego_at(100.0, -1.75, 0.0), network=town01_net)
    a = render(suite, obs, "hard_rain", seed=5).cameras
    b = render(suite, obs, "hard_rain", seed=5).cameras
    c = render(suite, obs, "hard_rain", seed=6).cameras
    for k in a:
        np.testing.assert_array_equal(a[k], b[k])
        assert not np.array_equal(a[k], c[k])
    # same geometry without rain: the rain frame differs noticeably from the clear one
    clear = render(suite, obs, replace(weather_preset("hard_rain"), rain=0.0, camera_noise=0.0, lens_blur_px=0)).cameras
    assert np.abs(a["front"].astype(int) - clear["front"].astype(int)).mean() > 3.0


def test_camera_config_changes_resolution_and_fov():
    wide = CameraConfig("front", width_px=320, height_px=180, fov_deg=120.0)
    cam = Camera(wide)
    assert cam.f == pytest.approx(160 / math.tan(math.radians(60)))
    img = cam.render(scene_for(None), EGO, None, None, weather_preset("clear"), daylight_preset("noon"), None)
    assert img.shape == (180, 320, 3)
    # the horizon of a level camera is the middle row: sky above, ground below
    assert img[10, 160, 2] > img[170, 160, 2]


def test_stop_sign_is_a_red_octagon_facing_its_approach(suite, town01_net):
    scene = scene_for(town01_net)
    i = next(k for k, (j, xyz) in enumerate(zip(scene.stop_signs.junction_id, scene.stop_signs.xyz))
             if j == "n" and abs(xyz[0] - 206.0) < 0.1)  # the sign of the northbound approach c_n_1
    ego = ego_at(201.75, 375.0, math.pi / 2)
    img = render(suite, make_obs(ego, network=town01_net)).cameras["front"]
    (u, v), = suite.cameras[0].project_map(ego, scene.stop_signs.xyz[i][None, :])[0]
    r, g, b = (int(x) for x in img[int(round(v)), int(round(u))])
    assert r > 100 and r > 3 * g and r > 3 * b, (r, g, b)
    # seen from behind (driving away from it) the plate is grey, not red
    back = ego_at(206.0 - 1.0, 395.0, -math.pi / 2)
    img = render(suite, make_obs(back, network=town01_net)).cameras["left"]
    cam = suite.cameras[1]
    (u, v), = cam.project_map(back, scene.stop_signs.xyz[i][None, :])[0]
    if 0 <= u < img.shape[1] and 0 <= v < img.shape[0]:
        r, g, b = (int(x) for x in img[int(round(v)), int(round(u))])
        assert not (r > 100 and r > 3 * g and r > 3 * b), (r, g, b)
