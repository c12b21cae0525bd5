"""Presets load into typed dataclasses; bad input names the file and field."""

import pytest

from fusionassurance.control.settings import InterfuserConfig, MpcConfig, PidConfig, available_presets, load_preset
from fusionassurance.core.errors import ConfigError


def test_every_shipped_preset_loads():
    assert set(available_presets()) >= {"pid", "interfuser", "mpc", "mpc_pf"}
    assert isinstance(load_preset("pid"), PidConfig)
    assert isinstance(load_preset("interfuser"), InterfuserConfig)
    mpc, pf = load_preset("mpc"), load_preset("mpc_pf")
    assert isinstance(mpc, MpcConfig) and not mpc.potential_field.enabled
    assert pf.potential_field.enabled and pf.horizon.steps == 20 and pf.potential_field.max_obstacles == 20 and pf.horizon.dt_s == pytest.approx(0.1)


def test_shipped_mpc_pf_matches_defaults():
    assert load_preset("mpc_pf") == MpcConfig()  # one source of truth for the numbers


@pytest.mark.parametrize("text, field, words", [
    ('controller = "mpc"\n[horizon]\nstep = 10\n', "horizon.step", "unknown field"),
    ('controller = "mpc"\n[horizon]\nsteps = 1\n', "horizon.steps", ">= 2"),
    ('controller = "mpc"\n[weights]\nw_pos = "high"\n', "weights.w_pos", "number"),
    ('controller = "mpc"\n[solver]\nname = "snopt"\n', "solver.name", "one of"),
    ('controller = "pid"\nmax_throttle = 1.5\n', "max_throttle", "<= 1.0"),
    ('controller = "pid"\n[lateral]\nwindow = 2.5\n', "lateral.window", "integer"),
    ('controller = "interfuser"\ncollision_buffer_m = [1.0]\n', "collision_buffer_m", "2 values"),
    ('controller = "lqr"\n', "controller", "one of"),
])
def test_bad_fields_raise_config_error(tmp_path, text, field, words):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(ConfigError) as err:
        load_preset(path)
    assert err.value.field == field and str(path) in str(err.value) and words in str(err.value)


def test_unknown_preset_and_bad_toml(tmp_path):
    with pytest.raises(ConfigError, match="known presets"):
        load_preset("no_such_preset")
    bad = tmp_path / "x.toml"
    bad.write_text("controller = ")
    with pytest.raises(ConfigError, match="invalid TOML"):
        load_preset(bad)
