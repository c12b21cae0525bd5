"""Numpy's twins of torch's kernels (``model.kernels``, ``model.points``,
``model.native``, ``model.arrays``) give torch's numbers bit for bit: MKL's
tiles for every row count a frame can have, the linear layer, LayerNorm,
sigmoid and atan2 on random inputs, the point stages and the decoding on a
drive's frames; and a network route driven from a warm ONNX cache never
imports torch, under the kernels signature a torch-loaded run records."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest
import torch
import torch.nn.functional as F

from fusionassurance.core import numerics
from fusionassurance.core.paths import REPO_ROOT
from fusionassurance.model import arrays, kernels, native, points
from fusionassurance.model.network import decode_outputs, make_batch

UNUSABLE = kernels.twins_unusable(1, 16)
needs_twins = pytest.mark.skipif(UNUSABLE is not None, reason=f"the twins do not stand in here: {UNUSABLE}")
BRANCH_ROWS = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 13, 47, 48, 49, 95, 96, 97, 98, 99, 143, 144, 145, 146, 147, 149, 151,
               157, 192, 193, 240, 241, 243, 280, 283, 289, 337, 433, 4997, 4998, 4999, 5000, 5001, 5002, 6000]
"""row counts through every branch of the tiling (blocks of 96, a remainder over 48 merged and halved, tiles of 6)"""


@pytest.fixture(autouse=True)
def _one_thread():
    torch.set_num_threads(1)


@needs_twins
@pytest.mark.parametrize("width, most", [(16, 6000), (32, 1500)])
def test_mkl_tiles_as_the_twin_says_for_every_row_count(width, most):
    # rows [2^25, -2^25, 1 x 7] against ones: a sequential sum keeps the seven ones (7), the two-lane kernels
    # cancel the big pair last and keep one (1); the shipped checkpoints' frames have at most 6000 points
    w = torch.ones(width, kernels.POINT_FEATURES)
    rows = np.ones((most, kernels.POINT_FEATURES), np.float32)
    rows[:, 0], rows[:, 1] = 2.0 ** 25, -(2.0 ** 25)
    base = torch.from_numpy(rows)
    for n in range(2, most + 1):
        got = F.linear(base[:n].clone(), w)[:, 0].numpy()
        unfused, fused = kernels._tail_rows(n)
        want = np.full(n, 7.0, np.float32)
        want[unfused + fused] = 1.0
        assert np.array_equal(got, want), n


@needs_twins
@pytest.mark.parametrize("width", [16, 32])
def test_linear_and_layer_norm_twins_equal_torch(width):
    rng = np.random.default_rng(width)
    w = (rng.standard_normal((width, 9)) * 0.3).astype(np.float32)
    gamma = (1 + 0.2 * rng.standard_normal(width)).astype(np.float32)
    beta = (0.1 * rng.standard_normal(width)).astype(np.float32)
    for n in BRANCH_ROWS:
        x = (rng.standard_normal((n, 9)) * rng.uniform(0.01, 3, (1, 9))).astype(np.float32)
        x[rng.random((n, 9)) < 0.05] = 0.0  # empty offsets, as a one-point pillar has
        with torch.inference_mode():
            y = F.linear(torch.from_numpy(x).clone(), torch.from_numpy(w))
            norm = F.layer_norm(y, (width,), torch.from_numpy(gamma), torch.from_numpy(beta), 1e-5).numpy()
        assert np.array_equal(kernels.mkl_linear(x, w), y.numpy()), n
        assert np.array_equal(kernels.layer_norm(y.numpy(), gamma, beta, 1e-5), norm), n


@needs_twins
def test_layer_norm_twin_equals_torch_at_every_width_it_covers():
    rng = np.random.default_rng(1)
    for width in kernels.LAYER_NORM_WIDTHS:
        x = (rng.standard_normal((3000, width)) * rng.uniform(0.1, 3, (3000, 1)) + rng.uniform(-2, 2, (3000, 1)))
        x = x.astype(np.float32)
        g, b = (1 + 0.3 * rng.standard_normal(width)).astype(np.float32), rng.standard_normal(width).astype(np.float32)
        with torch.inference_mode():
            ref = F.layer_norm(torch.from_numpy(x), (width,), torch.from_numpy(g), torch.from_numpy(b), 1e-5).numpy()
        assert np.array_equal(kernels.layer_norm(x, g, b, 1e-5), ref), width


@needs_twins
@pytest.mark.parametrize("compiled", [True, False])
def test_sigmoid_and_atan2_twins_equal_torch(compiled):
    rng = np.random.default_rng(2)
    x = (rng.standard_normal(40000) * 8).astype(np.float32)
    x[:24] = [0, -0.0, 88, -88, 100, -100, 103.9, -103.9, 104.1, -104.1, 1e-30, -1e-30, 87.3, -87.3, 20, -20,
              1e-8, -1e-8, 16.6, -16.6, 120, -120, np.inf, -np.inf]
    for n in (1, 3, 16, 17, 400, 401):  # ATen's vectorised blocks of 16 and its scalar rest
        for row in x[: (len(x) // n) * n].reshape(-1, n)[:50]:
            assert np.array_equal(kernels.sigmoid(row, compiled), torch.sigmoid(torch.from_numpy(row.copy())).numpy()), n
    logits = x.reshape(-1, 1, 20, 20)
    assert np.array_equal(np.stack([kernels.sigmoid(v, compiled) for v in logits]),
                          torch.sigmoid(torch.from_numpy(logits)).numpy())
    reg = rng.standard_normal((100, 1, 20, 20, 7)).astype(np.float32)
    reg[0, 0, 0, :4, 2:4] = [[0.0, -1.0], [-0.0, -1.0], [0.0, 0.0], [-0.0, 0.0]]
    t = torch.from_numpy(reg)
    assert np.array_equal(kernels.atan2(reg[..., 2], reg[..., 3], compiled), torch.atan2(t[..., 2], t[..., 3]).numpy())


def _stages(encoder: str):
    from fusionassurance.agents.network import default_checkpoint, load_planner

    model, _ = load_planner(default_checkpoint(encoder), encoder)
    weights = points.weights_of(model)
    stages = [points.point_stage(model.cfg, weights)]
    if encoder == "pointpillars":
        stages.append(points.PillarStage(model.cfg, weights, compiled=False))
    return model, stages


def _torch_image(model, pts: np.ndarray) -> np.ndarray:
    with torch.inference_mode():
        p = torch.from_numpy(np.ascontiguousarray(pts, np.float32))
        return model.lidar.points_to_image(p, torch.zeros(len(p), dtype=torch.int64), 1).numpy()


@needs_twins
@pytest.mark.parametrize("encoder", ["pointpillars", "histogram"])
def test_point_stages_equal_torch_on_random_clouds(encoder):
    model, stages = _stages(encoder)
    rng = np.random.default_rng(3)
    for n in BRANCH_ROWS[:30]:
        # inside the crop for the most part, on a grid of float16 values (crop_lidar), a few points per pillar
        pts = np.c_[rng.uniform(-1, 29, n), rng.uniform(-15, 15, n), rng.uniform(-1.5, 4.5, n), rng.uniform(0, 1, n)]
        pts = pts.astype(np.float16).astype(np.float32)
        ref = _torch_image(model, pts)
        for stage in stages:
            got = stage(pts)
            assert got.dtype == ref.dtype and np.array_equal(got, ref), (n, stage)


@needs_twins
def test_point_stages_and_decoding_equal_torch_on_a_drive(onnx_cache, monkeypatch):
    from fusionassurance.agents import network as agent_network
    from fusionassurance.model import runtime
    from fusionassurance.running.sim_bench import bench_sim

    monkeypatch.setenv("FUSIONASSURANCE_CACHE", str(onnx_cache.warm("pointpillars")))
    frames, samples = [], []
    raw, stack = runtime.OnnxPlanner.raw, agent_network.stack_samples

    def recording_raw(self, batch):
        out = raw(self, batch)
        frames.append((np.array(batch["points"]), {k: v.copy() for k, v in out.items()}))
        return out

    monkeypatch.setattr(runtime.OnnxPlanner, "raw", recording_raw)
    monkeypatch.setattr(agent_network, "stack_samples", lambda s, *a: samples.append(s[0]) or stack(s, *a))
    bench_sim("town01_01", "fusionassurance", sim_s=3.0)
    assert len(frames) >= 20 and len(samples) == len(frames)
    for sample in samples[:5]:  # the batch: the same arrays as make_batch's tensors
        mine, theirs = arrays.stack_samples([sample], 6000), make_batch([sample], 6000)
        assert all(np.array_equal(v, theirs[k].numpy()) and v.dtype == theirs[k].numpy().dtype for k, v in mine.items())
    for encoder in ("pointpillars", "histogram"):
        model, stages = _stages(encoder)
        for pts, _out in frames:
            ref = _torch_image(model, pts)
            assert all(np.array_equal(stage(pts), ref) for stage in stages), encoder
    for _pts, out in frames:  # the decoding of ONNX Runtime's outputs
        a, b = arrays.decode_arrays(out)[0], decode_outputs({k: torch.from_numpy(v) for k, v in out.items()})[0]
        assert np.array_equal(a.waypoints_m, b.waypoints_m) and np.array_equal(a.bev, b.bev)
        assert (a.p_red_light, a.p_stop_sign, a.p_junction) == (b.p_red_light, b.p_stop_sign, b.p_junction)
        assert (a.path_m is None) == (b.path_m is None)
    assert native.last_status() in ("compiled", "cached")


@needs_twins
def test_a_warm_cache_drives_a_network_route_without_torch(onnx_cache):
    cache = onnx_cache.warm("pointpillars")
    script = ("import json, sys\n"
              "from fusionassurance.agents.registry import check_agent\n"
              "from fusionassurance.running.sim_bench import bench_sim\n"
              "check_agent('fusionassurance')\n"
              "res = bench_sim('town01_01', 'fusionassurance', sim_s=2.0)\n"
              "print(json.dumps({'torch': sorted(m for m in sys.modules if m.split('.')[0] == 'torch'),"
              " 'kernels': res['kernels'], 'steps': res['agent_steps']}))\n")
    # no compiled code: the session's cache holds no MPC build (casadi's code generation takes seconds), and
    # the numpy twins stand in for the compiled point stage (same numbers, slower; model.native)
    env = {**os.environ, "FUSIONASSURANCE_CACHE": str(cache), "FUSIONASSURANCE_NO_CODEGEN": "1"}
    done = subprocess.run([sys.executable, "-c", script], cwd=REPO_ROOT, env=env, capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]
    got = json.loads(done.stdout.strip().splitlines()[-1])
    assert got["torch"] == [] and got["steps"] > 0
    # the record signs the kernels as a run with torch loaded does (the MKL branch included)
    numerics.forget_torch()
    numerics.note_torch()
    numerics.note_onnx()
    try:
        assert got["kernels"] == numerics.signature()
    finally:
        numerics.forget_torch()
