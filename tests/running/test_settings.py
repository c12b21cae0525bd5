"""Settings in one place per part (issue 31): documented dataclasses with units and bounds, loaded from
TOML; a batch's settings file ([world], [scoring]) travels with its tasks, its records sign what differs
from the defaults, and a resume drives again a record of other settings."""

from __future__ import annotations

import dataclasses
import json
import math
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

import batch_test_agents
from fusionassurance.core import numerics
from fusionassurance.core.errors import ConfigError
from fusionassurance.core.schema import build_dataclass, describe, non_default
from fusionassurance.running import batch
from fusionassurance.running.episode import run_episode, setup_route
from fusionassurance.running.settings import (SKIP, load_run_settings, monitor_config_of, settings_parts, settings_text,
                                              world_config_of)
from fusionassurance.scoring.leaderboard import SCORER_REVISION
from fusionassurance.scoring.records import source_sha256, write_json_atomic
from fusionassurance.scoring.settings import MonitorConfig
from fusionassurance.world.observation import VEHICLE, Actor
from fusionassurance.world.route import parse_route
from fusionassurance.world.settings import WorldConfig, YieldSettings
from fusionassurance.world.simulation import WORLD_REVISION, world_signature
from fusionassurance.world.yielding import EgoYield

REPO_ROOT = Path(__file__).resolve().parents[2]


def _spec(route_id: str):
    base = parse_route({"id": route_id, "town": "town01", "via_edges": ["sw_s", "s_c"], "depart_pos_m": 120.0,
                        "density": 0.0, "seed": 4}, f"<{route_id}>")
    return batch_test_agents.WorkerSpec(**{f.name: getattr(base, f.name) for f in dataclasses.fields(base)})


def test_runner_py_settings_prints_every_parts_defaults():
    out = subprocess.run([sys.executable, "runner.py", "settings"], cwd=REPO_ROOT, capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == settings_text().strip()


@pytest.mark.parametrize("part", list(settings_parts()))
def test_each_parts_printed_defaults_read_back_to_the_defaults_and_every_field_is_documented(part):
    cls, table, _ = settings_parts()[part]
    data = tomllib.loads(settings_text(part))
    got = build_dataclass(cls, data[table] if table else data, part)
    assert non_default(got, cls()) == {} and non_default(cls(), got) == {}
    rows = describe(cls, skip=SKIP.get(part, ()))
    assert rows and all(r["doc"] for r in rows), [r["name"] for r in rows if not r["doc"]]


def test_the_world_and_scoring_settings_carry_bounds_on_every_number():
    for cls in (WorldConfig, MonitorConfig):
        for row in describe(cls):
            if row["name"].startswith("vehicle."):  # the vehicle model's parameters (core.vehicle) are a fit
                continue
            if isinstance(row["default"], (int, float)) and not isinstance(row["default"], bool):
                assert row["bounds"], f"{cls.__name__}.{row['name']} has no bounds"


def test_a_settings_file_is_checked_whole_and_errors_name_the_file_and_field(tmp_path):
    good = tmp_path / "good.toml"
    good.write_text("[world]\ncontact_stop_s = 4.0\n[world.yielding]\nwalker_remove_s = 30\n"
                    "[scoring]\nblocked_time_s = 90.0\n[scoring.criteria]\nlane_tolerance_m = 1.0\n")
    tables = load_run_settings(good)
    assert world_config_of(tables).contact_stop_s == 4.0
    assert world_config_of(tables).yielding.walker_remove_s == 30.0
    assert monitor_config_of(tables).blocked_time_s == 90.0 and monitor_config_of(tables).criteria.lane_tolerance_m == 1.0
    assert world_config_of(None) == WorldConfig() and monitor_config_of(None) == MonitorConfig()
    cases = {
        "[world]\ncontact_stop_s = -1.0\n": "world.contact_stop_s",
        "[world.yielding]\nsamples = 1\n": "world.yielding.samples",
        "[world.contact]\ntouch = 0.1\n": "world.contact.touch",
        "[scoring]\nblocked_time_s = 0.0\n": "scoring.blocked_time_s",
        "[scoring.bounds]\nleast_min_ttc_s = \"1\"\n": "scoring.bounds.least_min_ttc_s",
        "[sensors]\nx = 1\n": "sensors",
        "[world]\ngui = true\n": "world.gui",
        "world = 3\n": "world",
    }
    for i, (text, field) in enumerate(cases.items()):
        bad = tmp_path / f"bad{i}.toml"
        bad.write_text(text)
        with pytest.raises(ConfigError) as exc:
            load_run_settings(bad)
        assert exc.value.field == field and str(bad) in str(exc.value), (text, str(exc.value))
    broken = tmp_path / "broken.toml"
    broken.write_text("[world\n")
    with pytest.raises(ConfigError, match="invalid TOML"):
        load_run_settings(broken)
    with pytest.raises(ConfigError, match="not found"):
        load_run_settings(tmp_path / "none.toml")
    with pytest.raises(ConfigError) as exc:  # evaluate checks it before any simulation
        batch.plan_batch([_spec("a")], "expert", tmp_path / "b", settings=tmp_path / f"bad{0}.toml")
    assert exc.value.field == "world.contact_stop_s"


def test_the_default_world_keeps_its_signature_and_a_setting_is_signed():
    assert world_signature() == {"revision": WORLD_REVISION, "traffic_yields_to_ego": True, "junction_blocker_s": -1.0,
                                 "contact_stop_s": 10.0, "static_obstacles": True}
    assert world_signature(WorldConfig(gui=True)) == world_signature()  # the GUI does not change a drive
    other = dataclasses.replace(WorldConfig(), yielding=YieldSettings(walker_remove_s=30.0), sense_radius_m=50.0)
    assert world_signature(other)["settings"] == {"yielding.walker_remove_s": 30.0, "sense_radius_m": 50.0}


def test_a_yield_setting_changes_what_the_drivers_do():
    car = Actor("c", VEHICLE, -12.0, 0.0, 0.0, 4.6, 1.8, 1.5, 10.0)
    ego = dict(ego_xy=(0.0, 0.0), ego_yaw=math.pi / 2.0, ego_length=4.8, ego_width=2.0, step_s=0.05)
    near = EgoYield(None).caps([car], **ego)["c"]
    wider_gap = EgoYield(None, YieldSettings(stop_gap_m=5.0)).caps([car], **ego)["c"]
    softer = EgoYield(None, YieldSettings(brake_mps2=2.0)).caps([car], **ego)["c"]
    assert wider_gap < near and softer < near  # it stops further back / plans with a gentler brake
    assert EgoYield(None, YieldSettings(lateral_margin_m=0.0)).caps(
        [dataclasses.replace(car, y=3.45)], **ego) == {}  # 0.15 m beside the box: no margin, not on its path
    assert EgoYield(None).caps([dataclasses.replace(car, y=3.45)], **ego) != {}  # within the default 0.3 m


def test_a_resume_drives_again_a_record_of_other_settings(tmp_path):
    settings = {"world": {"contact_stop_s": 4.0}, "scoring": {"blocked_time_s": 90.0}}
    plain = batch.plan_tasks([_spec("a")], "expert", 1, None, tmp_path, traces=False)
    tuned = batch.plan_tasks([_spec("a")], "expert", 1, None, tmp_path, traces=False, settings=settings)
    assert tuned[0].settings == settings and plain[0].settings is None
    (expert_hash,) = set(batch.agent_config_hashes(plain))
    base = {"status": "completed", "agent": "expert", "seed": 4, "density": 0.0, "agent_config_hash": expert_hash,
            "world": world_signature(), "scorer_revision": SCORER_REVISION, "source_sha256": source_sha256(),
            "numerics": numerics.fingerprint(torch=False), "route_id": "a", "route_sha256": plain[0].route_sha256,
            "repetition": 0}
    write_json_atomic(Path(plain[0].record_path), base)
    assert batch.record_state(plain[0], expert_hash) == "finished"
    assert batch.record_state(tuned[0], expert_hash) == "world"  # made in the default world
    tuned_world = {**base, "world": world_signature(world_config_of(settings))}
    write_json_atomic(Path(plain[0].record_path), tuned_world)
    assert batch.record_state(plain[0], expert_hash) == "world"
    assert batch.record_state(tuned[0], expert_hash) == "scorer"  # scored by the leaderboard's rules
    write_json_atomic(Path(plain[0].record_path), {**tuned_world, "scoring_settings": {"blocked_time_s": 90.0}})
    assert batch.record_state(tuned[0], expert_hash) == "finished"
    cfg = batch.run_config([], tuned, 1)
    assert cfg["tasks"][0]["settings"] == settings and "settings" not in batch.run_config([], plain, 1)["tasks"][0]


def test_a_drive_with_settings_uses_them_and_its_record_signs_them(town01_net):
    setup = setup_route(_spec("a"), town01_net)
    settings = {"world": {"contact_stop_s": 4.0, "yielding": {"reaction_s": 1.0}},
                "scoring": {"bounds": {"least_min_ttc_s": 1.5}}}
    rec = run_episode(setup, "expert", seed=4, density=0.0, max_sim_s=2.0, world_config=world_config_of(settings),
                      monitor_config=monitor_config_of(settings))
    assert rec["status"] == "stopped", rec["error"]
    assert rec["world"] == {**world_signature(), "contact_stop_s": 4.0, "settings": {"yielding.reaction_s": 1.0}}
    assert rec["scoring_settings"] == {"bounds.least_min_ttc_s": 1.5}
    plain = run_episode(setup, "expert", seed=4, density=0.0, max_sim_s=2.0)
    assert plain["world"] == world_signature() and "scoring_settings" not in plain
    json.dumps(rec)  # the record stays JSON


def test_docs_settings_md_holds_the_generated_tables():
    from fusionassurance.running.settings import settings_text

    doc = (REPO_ROOT / "docs" / "settings.md").read_text()
    assert settings_text(markdown=True).strip() in doc, "regenerate: runner.py settings --markdown"
