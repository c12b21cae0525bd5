"""A short training run on a few collected frames works end to end, and the
network agent drives with its checkpoint."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from fusionassurance.model.train import load_checkpoint, split_shards, train

@pytest.fixture(scope="module")
def short_run(tiny_dataset, tmp_path_factory, tiny_model_dict):
    TINY_MODEL = tiny_model_dict
    out = tmp_path_factory.mktemp("run")
    summary = train({"model": TINY_MODEL, "train": {"epochs": 2, "batch_size": 4, "val_fraction": 0.5,
                                                   "num_threads": 1, "device": "cpu"}},
                    tiny_dataset, out, progress=False)
    return out, summary


def test_training_logs_validation_metrics(short_run):
    out, summary = short_run
    rows = [json.loads(l) for l in (out / "log.jsonl").read_text().splitlines()]
    assert [r["epoch"] for r in rows] == [1, 2] and summary["epochs"] == 2
    assert summary["train_frames"] == 4 and summary["val_frames"] == 4  # one route each
    r = rows[-1]
    for key in ["val_wp_l2_0.5s", "val_wp_l2_5.0s", "val_bev_precision", "val_bev_recall",
                "val_red_light_accuracy", "val_junction_accuracy", "val_stop_sign_accuracy", "train_total"]:
        assert key in r, key
    assert r["val_wp_l2_5.0s"] >= 0.0 and math.isfinite(r["train_total"])
    assert 0.0 <= r["val_junction_accuracy"] <= 1.0
    header = (out / "log.csv").read_text().splitlines()[0].split(",")
    assert header == list(rows[0])
    table = (out / "log.md").read_text().splitlines()
    assert len(table) == 2 + len(rows) and table[0].startswith("| epoch |") and "BEV recall" in table[0]


def test_checkpoints_load(short_run, tiny_model_dict):
    TINY_MODEL = tiny_model_dict
    out, _ = short_run
    for name in ("best.pt", "last.pt"):
        model, meta = load_checkpoint(out / name)
        assert meta["model_config"]["d_model"] == TINY_MODEL["d_model"]
        assert meta["train_config"]["epochs"] == 2


def test_validation_split_is_by_route(tiny_dataset):
    tr, va = split_shards(tiny_dataset, 0.5, 0)
    assert len(tr) == len(va) == 1 and not set(tr) & set(va)


def test_network_agent_acts(short_run, tiny_routes):
    from contextlib import closing

    from fusionassurance.agents.network import NetworkAgent
    from fusionassurance.running.drive import drive

    out, _ = short_run
    agent = NetworkAgent(out / "best.pt", controller="pid")
    agent.reset(None, 0)
    with closing(drive(tiny_routes[0])) as run:
        for k, (obs, _world) in enumerate(run):
            cmd = agent.act(obs)
            assert np.isfinite(cmd.accel) and np.isfinite(cmd.steer)
            if k >= 2:
                break
    info = agent.debug_info()
    assert info["infer_ms"] > 0.0 and 0.0 <= info["p_junction"] <= 1.0


def test_network_agents_are_registered_and_check_their_checkpoint(short_run, tmp_path):
    from fusionassurance.agents.registry import agent_kwargs_for, available, check_agent, lidar_encoder_of
    from fusionassurance.model.train import CheckpointError

    out, _ = short_run
    names = set(available())
    assert {"fusionassurance", "interfuser", "pointpillars-pid", "pointpillars-mpc", "histogram-pid",
            "histogram-mpc", "histogram-mpc-pf"} <= names
    check_agent("fusionassurance", str(out / "best.pt"))  # a pointpillars checkpoint: accepted
    with pytest.raises(CheckpointError, match="histogram"):  # the wrong lidar encoder is refused, naming the file
        check_agent("histogram-mpc-pf", str(out / "best.pt"))
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a checkpoint")
    with pytest.raises(CheckpointError, match="bad.pt"):
        check_agent("interfuser", str(bad))
    assert agent_kwargs_for("fusionassurance", "x.pt") == {"checkpoint": "x.pt"}
    assert agent_kwargs_for("expert", "x.pt") == {}  # only network agents take one
    assert {n: lidar_encoder_of(n) for n in names if lidar_encoder_of(n)} == {
        "fusionassurance": "pointpillars", "fusionassurance-5hz": "pointpillars", "interfuser": "pointpillars",
        "pointpillars-pid": "pointpillars",
        "pointpillars-mpc": "pointpillars", "histogram-pid": "histogram", "histogram-mpc": "histogram",
        "histogram-mpc-pf": "histogram"}  # each network agent's class says its encoder; the others have none


def test_batch_drives_a_network_agent_with_its_checkpoint(short_run, tmp_path):
    """runner.py evaluate --agent interfuser --checkpoint: the task carries the
    checkpoint into the worker and the record names it in the agent's config."""
    from fusionassurance.running import batch
    from fusionassurance.world.route import load_routes, select_routes

    out, _ = short_run
    spec = select_routes(load_routes(), "town01_01")[0]
    tasks = batch.plan_tasks([spec], "interfuser,expert", 1, None, tmp_path, traces=False,
                             checkpoint=str(out / "best.pt"))
    assert tasks[0].agent_kwargs == {"checkpoint": str(out / "best.pt")} and tasks[1].agent_kwargs is None
    from fusionassurance.running.episode import run_episode, setup_route

    rec = run_episode(setup_route(spec), "interfuser", spec.seed, agent_kwargs=tasks[0].agent_kwargs, max_sim_s=2.0)
    assert rec["agent"] == "interfuser" and rec["steps"] > 0
    from fusionassurance.core import numerics

    # the network ran: the record signs torch's MKL branch, and a resume on this machine would keep it
    assert rec["numerics"]["torch"] is True and rec["numerics"]["signature"] == numerics.signature(torch=True)
    assert numerics.same_kernels(rec) and numerics.signature_of(rec) == rec["numerics"]["signature"]
    assert rec["agent_config"]["config"]["checkpoint"] == str(out / "best.pt")


def test_focal_loss_weighs_each_object_cell_the_same_however_many_empty_cells_surround_it():
    """Normalised by the object cells (RetinaNet), not averaged over all cells:
    with the mean, the ~1.3 object cells of a 400-cell map drowned and the first
    checkpoint never detected anything (BEV recall 0)."""
    import torch

    from fusionassurance.model.train import focal_loss

    def one_object(cells):
        logit = torch.full((1, cells), -6.0)  # confident empty cells: almost no loss
        target = torch.zeros((1, cells))
        logit[0, 0], target[0, 0] = 0.0, 1.0  # one object cell at P = 0.5
        return focal_loss(logit, target, gamma=2.0, alpha=0.75)

    small, large = float(one_object(400)), float(one_object(4000))
    # the object's term: alpha (1 - p)^gamma * ln 2 = 0.75 * 0.25 * 0.693
    assert small == pytest.approx(0.75 * 0.25 * math.log(2.0), rel=0.02)
    assert large == pytest.approx(small, rel=0.05)
    empty = focal_loss(torch.full((2, 400), -6.0), torch.zeros((2, 400)), 2.0, 0.75)
    assert float(empty) < 1e-3  # no objects: the sum over cells divided by one


def test_path_labels_follow_the_path_the_expert_drove(tiny_dataset):
    """A dataset collected before the recorded path labels (no ``path_m`` array) derives them from the path the
    expert drove after each frame; the recorded labels (the expert's path from the frame's pose,
    ``expert_plan.plan_path``) lie within a few centimetres of it."""
    from fusionassurance.model.dataset import read_index
    from fusionassurance.model.train import Shard
    from fusionassurance.core.planner_output import Pose2D, ego_to_map

    name = read_index(tiny_dataset)["shards"][0]["name"]
    sh = Shard(tiny_dataset / name)
    recorded = [sh.sample(k) for k in range(sh.frames)]
    for key in ("path_m", "path_valid"):
        del sh.arrays[key]  # as a dataset collected before them
    for k in range(sh.frames):
        s = sh.sample(k)
        path, valid = s["path_m"], s["path_valid"]
        assert path.shape == (10, 2) and valid.dtype == bool
        # every labelled point lies on the driven polyline (map frame), 2 m further along than the one before
        pts = ego_to_map(path[valid].astype(np.float64), Pose2D(*s["pose"]))
        seg_a, seg_b = sh.driven[:-1], sh.driven[1:]
        for p in pts:
            d = seg_b - seg_a
            t = np.clip(np.einsum("ij,ij->i", p - seg_a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-12), 0, 1)
            assert np.min(np.hypot(*(seg_a + t[:, None] * d - p).T)) < 1e-3
        assert np.all(np.hypot(*np.diff(np.vstack([[0.0, 0.0], path[valid]]), axis=0).T) <= 2.0 + 1e-4)
        rec = recorded[k]
        both = valid & rec["path_valid"]
        assert both[:3].all() and np.hypot(*(rec["path_m"][both] - path[both]).T).max() < 0.25
    # a frame's valid points reach as far as the recording goes (the last frame: its 5 s of waypoints)
    last = sh.sample(sh.frames - 1)
    reach = np.sum(np.hypot(*np.diff(np.vstack([[0.0, 0.0], last["waypoints_m"]]), axis=0).T))
    assert int(last["path_valid"].sum()) == min(10, int(reach // 2.0 + 1e-6))


def test_short_training_run_with_the_path_head(tiny_dataset, tmp_path, tiny_model_dict):
    out = tmp_path / "run"
    train({"model": {**tiny_model_dict, "path_head": True},
           "train": {"epochs": 1, "batch_size": 4, "val_fraction": 0.5, "num_threads": 1, "device": "cpu"}},
          tiny_dataset, out, progress=False)
    row = json.loads((out / "log.jsonl").read_text().splitlines()[-1])
    assert row["val_path_l2_mean"] >= 0.0 and math.isfinite(row["train_path_l1"])
    model, meta = load_checkpoint(out / "best.pt")
    assert meta["model_config"]["path_head"] is True and model.path is not None
    assert "path L2 2 m" in (out / "log.md").read_text()
