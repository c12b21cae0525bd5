"""Data collection: deterministic under a seed, resumable, the labels
consistent with the recorded drive, never on an evaluation route."""

from __future__ import annotations

import json

import numpy as np
import pytest

from fusionassurance.model.dataset import CAMERA_ORDER, FRAME_ARRAYS, INDEX_FILE, read_index
from fusionassurance.running.collect import collect, training_routes
from fusionassurance.core.planner_output import Pose2D, map_to_ego


def _arrays(folder):
    return {p.stem: np.load(p) for p in sorted(folder.glob("*.npy"))}


def test_shards_and_index(tiny_dataset, tiny_routes):
    index = read_index(tiny_dataset)
    assert [s["name"] for s in index["shards"]] == [r.id for r in tiny_routes]
    assert index["frames"] == sum(s["frames"] for s in index["shards"]) == 8
    a = _arrays(tiny_dataset / tiny_routes[0].id)
    assert a["cameras"].shape == (4, len(CAMERA_ORDER), 120, 160, 3) and a["cameras"].dtype == np.uint8
    assert a["lidar_offsets"][0] == 0 and a["lidar_offsets"][-1] == len(a["lidar"]) and len(a["lidar"]) > 1000
    for k, (dtype, shape) in FRAME_ARRAYS.items():
        assert a[k].shape == (4,) + shape and a[k].dtype == dtype, k
    np.testing.assert_allclose(np.diff(a["t_s"]), 0.5)  # 2 Hz


def test_future_waypoints_follow_the_recorded_poses(tiny_dataset, tiny_routes):
    # frames are 0.5 s apart, as the waypoints: waypoint k of frame i is the pose of frame i + k + 1
    a = _arrays(tiny_dataset / tiny_routes[0].id)
    for i in range(3):
        now = Pose2D(*a["pose"][i])
        later = map_to_ego(a["pose"][i + 1:, :2], now)
        np.testing.assert_allclose(a["waypoints_m"][i, : len(later)], later, atol=1e-3)


def test_deterministic_under_a_seed(tmp_path, tiny_routes, tiny_dataset):
    collect(tmp_path / "again", routes=tiny_routes[:1], frames_per_route=4, seed=0, progress=False)
    a, b = _arrays(tiny_dataset / tiny_routes[0].id), _arrays(tmp_path / "again" / tiny_routes[0].id)
    assert a.keys() == b.keys()
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)


def test_resume_skips_finished_shards_and_caps_frames(tmp_path, tiny_routes):
    lines = []
    out = tmp_path / "d"
    collect(out, routes=tiny_routes[:1], frames_per_route=2, seed=0, progress=lines.append)
    first = (out / tiny_routes[0].id / "cameras.npy").stat().st_mtime_ns
    index = collect(out, routes=tiny_routes, frames=3, frames_per_route=2, seed=0, progress=lines.append)
    assert (out / tiny_routes[0].id / "cameras.npy").stat().st_mtime_ns == first  # not redone
    assert index["frames"] == 3 and [s["frames"] for s in index["shards"]] == [2, 1]  # the cap cuts the last route
    assert json.loads((out / INDEX_FILE).read_text()) == index
    assert len(lines) == 2 and "total 3/3" in lines[-1]


def test_training_routes_avoid_evaluation_routes_and_cycle_presets():
    from fusionassurance.world.route import load_routes, preset_names

    specs = training_routes(6, seed=0)
    eval_ids = {s.id for s in load_routes()}
    assert not eval_ids & {s.id for s in specs}
    assert len({s.id for s in specs}) == len(specs)
    assert {s.weather for s in specs} == set(preset_names("weather"))
    assert {s.daylight for s in specs} == set(preset_names("daylight"))
    assert training_routes(6, seed=0) == specs


def test_training_routes_carry_events_and_varied_density():
    """Training routes get scripted events that fit them (control_loss among
    the kinds: recovery data) and densities from sparse to dense traffic."""
    from fusionassurance.running.collect import CollectConfig
    from fusionassurance.world.network import RoadNetwork
    from fusionassurance.world.route import plan_route

    specs = training_routes(6, seed=3, towns=("train01", "train02", "town03"))
    with_events = [s for s in specs if s.events]
    assert len(with_events) >= len(specs) // 2
    assert {s.density for s in specs} == set(CollectConfig.densities)
    lo, hi = CollectConfig.event_window_m
    nets: dict = {}
    for s in with_events:
        assert all(lo <= e["at_m"] <= hi for e in s.events)
        net = nets.setdefault(str(s.net_path), RoadNetwork(s.net_path))
        assert len(plan_route(s, net).events) == len(s.events)  # every event resolves on its route


def test_merge_links_parallel_collections(tmp_path, tiny_dataset):
    from fusionassurance.core.errors import ConfigError
    from fusionassurance.model.dataset import merge
    from fusionassurance.model.train import FrameDataset

    idx = merge(tmp_path / "all", [tiny_dataset])
    assert idx["frames"] == read_index(tiny_dataset)["frames"] and (tmp_path / "all" / "index.json").is_file()
    assert len(FrameDataset(tmp_path / "all")) == idx["frames"]
    with pytest.raises(ConfigError, match="shards"):  # the same shard twice
        merge(tmp_path / "twice", [tiny_dataset, tiny_dataset])


def test_a_failing_route_does_not_stop_the_collection(tmp_path, tiny_routes, monkeypatch):
    from fusionassurance.running import collect as collect_mod

    real = collect_mod.record_route

    def flaky(spec, *a, **kw):
        if spec.id == tiny_routes[0].id:
            raise RuntimeError("SUMO step failed at t=13.80s: Disconnected walk for person 'ped465'.")
        return real(spec, *a, **kw)

    monkeypatch.setattr(collect_mod, "record_route", flaky)
    idx = collect_mod.collect(tmp_path / "d", routes=tiny_routes, frames_per_route=2, seed=0, progress=False)
    first, second = idx["shards"]
    assert first["frames"] == 0 and "Disconnected walk" in first["error"]
    assert second["frames"] == 2 and "error" not in second and idx["frames"] == 2


def test_a_route_whose_process_died_is_recorded_failed_and_skipped_on_resume(tmp_path, tiny_routes):
    """libsumo runs in the collecting process: a crash inside SUMO ends it mid-route. The index names the route
    being driven, so the resumed collection records it as failed and goes on with the next."""
    out = tmp_path / "d"
    collect(out, routes=tiny_routes[:1], frames_per_route=2, seed=0, progress=False)
    index = json.loads((out / INDEX_FILE).read_text())
    assert index["driving"] is None  # a clean end
    index["driving"] = tiny_routes[1].id  # as a process that died driving the second route leaves it
    (out / INDEX_FILE).write_text(json.dumps(index))
    again = collect(out, routes=tiny_routes, frames_per_route=2, seed=0, progress=False)
    died = [s for s in again["shards"] if s["name"] == tiny_routes[1].id]
    assert len(died) == 1 and died[0]["frames"] == 0 and "died" in died[0]["error"]
    assert not (out / tiny_routes[1].id).exists() and again["frames"] == 2


def _crash_on_second_route(out, routes, **kw):
    """``collect``, but the process dies (as by a segfault inside libsumo) when it starts the second route the
    first time."""
    import os
    import signal

    from fusionassurance.running import collect as mod

    real = mod.record_route
    marker = out / "crashed-once"

    def record(spec, *a, **k):
        if spec.id == routes[1].id and not marker.exists():
            marker.write_text("")
            os.kill(os.getpid(), signal.SIGSEGV)
        return real(spec, *a, **k)

    mod.record_route = record
    return collect(out, routes=routes, **kw)


def test_a_collection_whose_process_crashes_is_started_again_past_the_route(tmp_path, tiny_routes):
    from fusionassurance.running.collect import until_done

    out = tmp_path / "d"
    out.mkdir()
    said = []
    index = until_done(_crash_on_second_route, out, tiny_routes, frames_per_route=2, seed=0, progress=False,
                       say=said.append)
    assert len(said) == 1 and "died" in said[0]
    assert [s["frames"] for s in index["shards"]] == [2, 0] and "died" in index["shards"][1]["error"]
    from fusionassurance.core.errors import ConfigError

    broken = tmp_path / "e"
    broken.mkdir()
    (broken / INDEX_FILE).write_text("{not json")
    with pytest.raises(ConfigError, match="unreadable dataset index"):  # the collection's own error, as raised
        until_done(collect, broken, routes=tiny_routes, frames_per_route=2, seed=0, progress=False)
