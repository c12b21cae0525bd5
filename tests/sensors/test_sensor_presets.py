"""Presets are data: every name the routes use has numbers, bad keys are
reported with their file and field, and each preset changes what it should."""

from __future__ import annotations

import numpy as np
import pytest
from sensor_scenes import actor_at, ego_at, make_obs

from fusionassurance.core.errors import ConfigError
from fusionassurance.sensors import load_presets, weather_preset
from fusionassurance.world.route import preset_names

WEATHERS = preset_names("weather")
DAYLIGHTS = preset_names("daylight")


def test_names_match_the_world_and_the_paper():
    assert WEATHERS == ["clear", "cloudy", "wet", "wet_cloudy", "soft_rain", "hard_rain", "fog"]
    assert DAYLIGHTS == ["dawn", "morning", "noon", "sunset", "twilight", "night"]
    assert list(load_presets("weather")) == WEATHERS and list(load_presets("daylight")) == DAYLIGHTS
    for p in list(load_presets("weather").values()) + list(load_presets("daylight").values()):
        assert p.description


def test_bad_keys_name_the_file_and_field(tmp_path):
    bad = tmp_path / "weather.toml"
    bad.write_text('[clear]\ndescription = "x"\nrian = 0.5\n')
    with pytest.raises(ConfigError, match=r"weather.toml.*clear\.rian"):
        load_presets("weather", bad)
    bad.write_text('[clear]\nrain = 2.0\n')
    with pytest.raises(ConfigError, match=r"clear\.rain"):
        load_presets("weather", bad)
    with pytest.raises(ConfigError, match="unknown weather"):
        weather_preset("drizzle")


def test_weather_severity_is_ordered():
    w = load_presets("weather")
    assert w["hard_rain"].lidar_dropout > w["soft_rain"].lidar_dropout > w["clear"].lidar_dropout
    assert w["fog"].visibility_m < w["hard_rain"].visibility_m < w["clear"].visibility_m
    assert w["wet"].wetness > w["clear"].wetness and w["wet"].rain == 0.0
    assert w["night" if "night" in w else "clear"].name == "clear"
    d = load_presets("daylight")
    assert d["night"].ambient < d["twilight"].ambient < d["dawn"].ambient < d["noon"].ambient
    assert d["night"].headlights and not d["noon"].headlights


@pytest.mark.parametrize("weather", WEATHERS)
@pytest.mark.parametrize("daylight", ["noon", "night"])
def test_every_preset_renders_a_valid_deterministic_frame(suite, town01_net, weather, daylight):
    ego = ego_at(100.0, -1.75, 0.0)
    obs = make_obs(ego, [actor_at(ego, 12.0, 0.0)], network=town01_net)
    a = suite.render(obs, weather, daylight, rng=1)
    b = suite.render(obs, weather, daylight, rng=1)
    assert a.weather == weather and a.daylight == daylight
    for k in a.cameras:
        np.testing.assert_array_equal(a.cameras[k], b.cameras[k])
    np.testing.assert_array_equal(a.lidar, b.lidar)
    assert len(a.lidar) > 2000 and np.isfinite(a.lidar).all()
    # the car 12 m ahead is in the lidar in every weather
    car = a.lidar[(np.abs(a.lidar[:, 0] - 10.5) < 1.0) & (np.abs(a.lidar[:, 1]) < 1.0) & (a.lidar[:, 2] > 0.3)]
    assert len(car) > 5
