"""TransFuser++'s targets (issue 29): a target speed classified into bins, decoded into the waypoints every
controller reads, and trained from the expert's desired speed; fine-tuning from an earlier checkpoint."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from fusionassurance.core.planner_output import (TARGET_SPEED_BINS_MPS, WAYPOINT_DT_S, decode_plan, speed_waypoints,
                                                 target_speed)
from fusionassurance.model.train import load_checkpoint, speed_classes, train


def test_a_target_speed_is_split_between_its_two_bins_and_decodes_back():
    v = torch.tensor([0.0, 0.5, 2.0, 5.0, 13.0, 30.0, -1.0])
    p = speed_classes(v)
    assert p.shape == (7, len(TARGET_SPEED_BINS_MPS))
    np.testing.assert_allclose(p.sum(1).numpy(), 1.0, atol=1e-6)
    assert (p > 0).sum(1).tolist() == [1, 2, 1, 2, 2, 1, 1]  # on a bin: one class; between: two
    expect = (p @ torch.tensor(TARGET_SPEED_BINS_MPS)).numpy()
    np.testing.assert_allclose(expect, [0.0, 0.5, 2.0, 5.0, 13.0, TARGET_SPEED_BINS_MPS[-1], 0.0], atol=1e-5)
    # an uncertain stop is a stop: 60 % on 0 m/s and 40 % on 10 m/s is 0, not a 4 m/s creep; 40 % on it, 6 m/s
    p_stop = np.log(np.where(np.arange(len(TARGET_SPEED_BINS_MPS)) == 0, 0.6, 0.0)
                    + np.where(np.asarray(TARGET_SPEED_BINS_MPS) == 10.0, 0.4, 0.0) + 1e-12)
    assert target_speed(p_stop)[0] == 0.0 and target_speed(p_stop[::-1][::-1])[1] == pytest.approx(0.6)
    p_go = np.log(np.where(np.arange(len(TARGET_SPEED_BINS_MPS)) == 0, 0.4, 0.0)
                  + np.where(np.asarray(TARGET_SPEED_BINS_MPS) == 10.0, 0.6, 0.0) + 1e-12)
    assert target_speed(p_go)[0] == pytest.approx(6.0, abs=1e-6)
    # otherwise the decoding is the expectation: logits that are the log of these classes give the speed back
    for row, want in zip(p.numpy(), expect):
        got, conf = target_speed(np.log(np.maximum(row, 1e-12)))
        assert got == pytest.approx(want, abs=1e-4) and conf == pytest.approx(row.max(), abs=1e-6)


def test_the_waypoints_of_a_target_speed_head_are_its_path_at_that_speed():
    path = np.stack([2.0 * np.arange(1, 11), 0.05 * (2.0 * np.arange(1, 11)) ** 2 / 10], 1)  # a gentle left curve
    logits = np.full(len(TARGET_SPEED_BINS_MPS), -30.0)
    logits[TARGET_SPEED_BINS_MPS.index(6.0)] = 0.0
    out = decode_plan(np.zeros((10, 2)), path, logits)
    assert out.target_speed_mps == pytest.approx(6.0) and out.target_speed_confidence == pytest.approx(1.0)
    np.testing.assert_array_equal(out.path_m, path)
    # 6 m/s: 3 m per waypoint along the path (and straight on past its 20 m), the speed every controller reads
    np.testing.assert_allclose(out.planned_speeds_mps(), 6.0, atol=0.05)
    np.testing.assert_allclose(out.waypoints_m, speed_waypoints(path, 6.0))
    assert np.hypot(*out.waypoints_m[2]) == pytest.approx(3 * 3.0, abs=0.1) and out.waypoints_m[2, 1] > 0.0
    stand = decode_plan(np.zeros((10, 2)), path, np.where(np.arange(len(logits)) == 0, 0.0, -30.0))
    assert stand.target_speed_mps == pytest.approx(0.0, abs=1e-6) and np.abs(stand.waypoints_m).max() < 1e-6
    # without the head, the waypoints are the network's own
    wp = np.cumsum(np.full((10, 2), [1.0, 0.0]), 0)
    plain = decode_plan(wp, None, None)
    assert plain.target_speed_mps is None and np.array_equal(plain.waypoints_m, wp)
    assert WAYPOINT_DT_S == 0.5


def test_the_collected_frames_carry_the_experts_target_speed_and_path(tiny_dataset):
    from fusionassurance.model.dataset import OPTIONAL_ARRAYS, read_index

    for shard in read_index(tiny_dataset)["shards"]:
        a = {k: np.load(tiny_dataset / shard["name"] / f"{k}.npy") for k in OPTIONAL_ARRAYS}
        for k, (dtype, shape) in OPTIONAL_ARRAYS.items():
            assert a[k].shape == (4,) + shape and a[k].dtype == dtype, k
        assert a["expert_drives"].all()
        assert np.all(a["target_speed_mps"] >= 0.0) and np.all(a["target_speed_mps"] <= 20.0)
        # the expert is about to drive off from its start: it wants to go faster than it goes
        speeds = np.load(tiny_dataset / shard["name"] / "speed_mps.npy")
        assert a["target_speed_mps"][0] > speeds[0]


def test_a_speed_head_trains_and_a_run_can_start_from_a_checkpoint(tiny_dataset, tmp_path, tiny_model_dict):
    cfg = {"model": {**tiny_model_dict, "path_head": True, "speed_head": True},
           "train": {"epochs": 1, "batch_size": 4, "val_fraction": 0.5, "num_threads": 1, "device": "cpu"}}
    first = tmp_path / "first"
    train(cfg, tiny_dataset, first, progress=False)
    row = json.loads((first / "log.jsonl").read_text().splitlines()[-1])
    assert np.isfinite(row["train_speed_ce"]) and row["val_speed_mae_mps"] >= 0.0
    assert "target speed MAE" in (first / "log.md").read_text()
    model, meta = load_checkpoint(first / "best.pt")
    assert model.speed_head is not None and meta["model_config"]["speed_head"] is True
    # a run started from it with a vanishing learning rate keeps its weights; one from scratch does not
    lines = []
    again = tmp_path / "again"
    train({**cfg, "train": {**cfg["train"], "lr": 1e-12}}, tiny_dataset, again, progress=lines.append,
          init=first / "best.pt")
    assert any(f"weights from {first / 'best.pt'}" in l for l in lines)
    start, end = model.state_dict(), load_checkpoint(again / "best.pt")[0].state_dict()
    moved = [k for k in start if not torch.allclose(start[k].float(), end[k].float(), atol=1e-5)]
    assert all("running" in k or "num_batches" in k for k in moved), moved  # (batch norm statistics move)
    assert json.loads((again / "config.json").read_text())["init"] == str(first / "best.pt")
    scratch = tmp_path / "scratch"
    train({**cfg, "train": {**cfg["train"], "lr": 1e-12, "seed": 5}}, tiny_dataset, scratch, progress=False)
    other = load_checkpoint(scratch / "best.pt")[0].state_dict()
    assert not torch.allclose(start["speed_head.2.weight"], other["speed_head.2.weight"])


def test_the_decodings_compared_on_validation_routes_agree_with_the_one_driven():
    from fusionassurance.model.speed_decodings import decodings

    rng = np.random.default_rng(0)
    logits = rng.normal(0.0, 2.0, (50, len(TARGET_SPEED_BINS_MPS)))
    probs = np.exp(logits) / np.exp(logits).sum(1, keepdims=True)
    d = decodings(probs)
    np.testing.assert_allclose(d["expectation, stop if P(0 m/s) > 0.5"], [target_speed(l)[0] for l in logits],
                               atol=1e-9)
    assert set(d["argmax"]) <= set(TARGET_SPEED_BINS_MPS)
    assert np.all(d["median"] >= 0.0) and np.all(d["median"] <= TARGET_SPEED_BINS_MPS[-1])
