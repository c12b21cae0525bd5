"""On-policy data (issue 29, ``running.dagger``): the network drives, the expert takes over by the mixing rule,
and every frame carries the expert's labels for the state the network reached."""

from __future__ import annotations

import dataclasses
from types import SimpleNamespace

import numpy as np
import pytest

from fusionassurance import cli
from fusionassurance.core.planner_output import Pose2D
from fusionassurance.model.dataset import FRAME_ARRAYS, OPTIONAL_ARRAYS, read_index
from fusionassurance.model.train import train
from fusionassurance.running.dagger import DaggerConfig, Mixer, dagger, round_summary
from fusionassurance.sensors.labels import future_waypoints


def _obs(t, lateral=0.0, heading=0.0, v=5.0):
    return SimpleNamespace(t=t, lateral_offset_m=lateral, heading_error_rad=heading, ego=SimpleNamespace(vx=v))


def test_the_expert_takes_over_beyond_recovery_and_hands_back_once_the_ego_is_back():
    cfg = DaggerConfig()
    m = Mixer(cfg, np.random.default_rng(0))
    assert not m.expert_drives(_obs(1.0, lateral=1.0), 8.0)  # astray, but within recovery: the network drives
    assert m.expert_drives(_obs(1.1, lateral=1.6), 8.0) and m.takeovers == 1  # beyond: the expert takes over
    assert m.expert_drives(_obs(2.0, lateral=0.1), 8.0)  # back on the lane, but for less than handback_s
    assert m.expert_drives(_obs(4.2, lateral=0.8), 8.0)  # handback_s passed, still too far out
    assert not m.expert_drives(_obs(4.3, lateral=0.2), 8.0) and m.takeovers == 1  # handed back
    assert m.expert_drives(_obs(5.0, heading=0.6), 8.0) and m.takeovers == 2  # across the route
    # standing while the expert would drive: a takeover after takeover_stuck_s; standing where it would too, none
    s = Mixer(cfg, np.random.default_rng(0))
    assert not any(s.expert_drives(_obs(10.0 + 0.1 * k, v=0.0), 0.0) for k in range(100))
    assert not s.expert_drives(_obs(20.0, v=0.0), 5.0)
    assert s.expert_drives(_obs(20.0 + cfg.takeover_stuck_s, v=0.0), 5.0) and s.takeovers == 1
    # beta: the share of 5 s windows the expert drives from their start
    share = lambda beta: np.mean([Mixer(dataclasses.replace(cfg, beta=beta), np.random.default_rng(k))
                                  .expert_drives(_obs(0.0), 8.0) for k in range(400)])
    assert share(0.0) == 0.0 and share(1.0) == 1.0 and 0.2 < share(0.3) < 0.4


@pytest.fixture(scope="module")
def tiny_checkpoint(tiny_dataset, tmp_path_factory, tiny_model_dict):
    out = tmp_path_factory.mktemp("dagger_ck")
    train({"model": {**tiny_model_dict, "path_head": True, "speed_head": True},
           "train": {"epochs": 1, "batch_size": 4, "num_threads": 1, "device": "cpu", "val_fraction": 0.0}},
          tiny_dataset, out, progress=False)
    return out / "best.pt"


def test_a_round_records_the_network_driven_frames_with_the_experts_labels(tiny_checkpoint, tiny_routes, tmp_path,
                                                                          monkeypatch):
    monkeypatch.setenv("FUSIONASSURANCE_CACHE", str(tmp_path / "cache"))
    out = tmp_path / "round"
    index = dagger(out, tiny_checkpoint, tiny_routes[:1], seed=3, cfg=DaggerConfig(frames_per_route=20),
                   progress=False)
    shard = index["shards"][0]
    assert shard["frames"] == 20 and shard["on_policy"] and "error" not in shard
    assert shard["network_m"] + shard["expert_m"] > 0.0 and shard["end"] == "frames"
    a = {p.stem: np.load(p) for p in (out / shard["name"]).glob("*.npy")}
    for k, (dtype, shape) in {**FRAME_ARRAYS, **OPTIONAL_ARRAYS}.items():
        assert a[k].shape == (20,) + shape and a[k].dtype == dtype, k
    assert a["cameras"].shape == (20, 3, 120, 160, 3) and a["lidar_offsets"][-1] == len(a["lidar"]) > 1000
    assert int((~a["expert_drives"]).sum()) > 0  # the untrained network drove some of it
    assert index["dagger"]["summary"] == round_summary(index["shards"])
    assert read_index(out)["dagger"]["checkpoint"] == str(tiny_checkpoint)
    # resumed with the same checkpoint and seed: nothing is driven again
    again = dagger(out, tiny_checkpoint, tiny_routes[:1], seed=3, cfg=DaggerConfig(frames_per_route=20),
                   progress=False)
    assert again["shards"] == index["shards"]


def test_with_beta_one_the_expert_drives_and_its_plans_are_where_it_then_goes(tiny_checkpoint, tiny_routes, tmp_path,
                                                                               monkeypatch):
    """beta = 1: the expert drives every window, so its plan at each frame (the waypoint label) must match the
    poses it then drove, as the expert-plan oracle's do (within a few centimetres at 0.5 s)."""
    monkeypatch.setenv("FUSIONASSURANCE_CACHE", str(tmp_path / "cache"))
    out = tmp_path / "expert"
    index = dagger(out, tiny_checkpoint, tiny_routes[:1], seed=4,
                   cfg=DaggerConfig(frames_per_route=12, beta=1.0), progress=False)
    shard = index["shards"][0]
    a = {k: np.load(out / shard["name"] / f"{k}.npy") for k in ("expert_drives", "waypoints_m", "pose")}
    assert a["expert_drives"].all() and shard["network_m"] == 0.0
    for k in range(len(a["pose"]) - 2):
        later = future_waypoints(Pose2D(*a["pose"][k]), a["pose"][k + 1:, :2], 0.5)
        assert np.hypot(*(a["waypoints_m"][k, 0] - later[0])) < 0.1


def test_the_command_line_names_a_missing_checkpoint(capsys, tmp_path):
    assert cli.main(["dagger", "--checkpoint", str(tmp_path / "nope.pt"), "--out", str(tmp_path / "d")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "nope.pt" in err[0] and not (tmp_path / "d").exists()


def test_the_speed_head_runs_on_onnx_runtime_as_in_torch(tiny_checkpoint, tiny_dataset, tmp_path, monkeypatch):
    import torch

    from fusionassurance.agents.network import _sha256
    from fusionassurance.model.network import decode_outputs, make_batch
    from fusionassurance.model.runtime import TOLERANCE, OnnxPlanner
    from fusionassurance.model.train import FrameDataset, load_checkpoint

    monkeypatch.setenv("FUSIONASSURANCE_CACHE", str(tmp_path / "cache"))
    model, meta = load_checkpoint(tiny_checkpoint)
    onnx = OnnxPlanner(model, _sha256(tiny_checkpoint), meta=meta)
    sample = FrameDataset(tiny_dataset)[0]
    batch = make_batch([sample], model.cfg.max_points)
    raw = onnx.raw({k: v.numpy() for k, v in batch.items()})
    with torch.inference_mode():
        ref = model(batch)
    # the waypoint head is not exported: the decoded waypoints are the path at the target speed
    assert "speed_logits" in raw and "path" in raw and "waypoints" not in raw
    for k in ("speed_logits", "path"):
        assert np.abs(raw[k] - ref[k].numpy()).max() < TOLERANCE[k], k
    got, want = decode_outputs({k: torch.from_numpy(v) for k, v in raw.items()})[0], decode_outputs(ref)[0]
    assert abs(got.target_speed_mps - want.target_speed_mps) < 1e-3
    np.testing.assert_allclose(got.waypoints_m, want.waypoints_m, atol=1e-2)


def test_rounds_are_scored_on_held_out_training_town_routes_no_collection_drives():
    from fusionassurance.running.collect import TRAIN_TOWNS, training_routes
    from fusionassurance.running.dagger import VALIDATION_SEED, validation_routes

    held = validation_routes(2)
    assert len(held) == 2 * len(TRAIN_TOWNS) and all(s.id.split("_")[0] in TRAIN_TOWNS for s in held)
    key = lambda s: (str(s.net_path), s.via_edges[0], s.via_edges[-1])
    used = {key(s) for seed in (0, 1, 2, 11, 12, 101, 102) for s in training_routes(2, seed, towns=TRAIN_TOWNS)}
    assert not {key(s) for s in held} & used
    with pytest.raises(Exception, match=str(VALIDATION_SEED)):
        dagger("/nonexistent/never", None, 1, seed=VALIDATION_SEED, progress=False)
