"""The planner network on ONNX Runtime (``model.runtime``): the shipped
checkpoints' outputs within ``TOLERANCE`` of torch's on a rendered frame,
the export cached and reused, a damaged cache file exported again, and the
network agent's record signing the runtime."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
import torch

from fusionassurance.agents.network import _sha256, default_checkpoint, load_planner
from fusionassurance.model import runtime
from fusionassurance.model.network import make_batch


def _frame(seed: int) -> dict:
    # a frame as the agent feeds it: three camera images, lidar points rounded to float16 as crop_lidar does
    rng = np.random.default_rng(seed)
    n = 9000
    pts = np.c_[rng.uniform(0, 28, n), rng.uniform(-14, 14, n), rng.uniform(-1.5, 4.5, n), rng.uniform(0, 1, n)]
    return {"cameras": rng.integers(0, 255, (3, 120, 160, 3), dtype=np.uint8), "lidar": pts.astype(np.float16),
            "speed_mps": float(rng.uniform(0, 12)), "target_point_m": rng.uniform(-20, 20, 2)}


@pytest.mark.parametrize("encoder", ["pointpillars", "histogram"])
def test_onnx_matches_torch_on_the_shipped_checkpoints(encoder, onnx_cache, tmp_path, monkeypatch):
    # the session's export (shared: an export takes minutes), then a copy of it to damage
    shutil.copytree(onnx_cache.warm(encoder), tmp_path, dirs_exist_ok=True)
    monkeypatch.setenv("FUSIONASSURANCE_CACHE", str(tmp_path))
    ck = default_checkpoint(encoder)
    model, meta = load_planner(ck, encoder)
    planner = runtime.OnnxPlanner(model, _sha256(ck), meta=meta)
    assert planner.path.parent == tmp_path / "onnx" and planner.path.is_file()
    assert runtime.cached(_sha256(ck))[1] == meta  # the checkpoint's metadata beside the graph
    for seed in range(3):
        batch = make_batch([_frame(seed)], model.cfg.max_points)
        with torch.inference_mode():
            ref = model(batch)
        got = planner.raw(batch)
        assert set(got) == set(ref)
        for k, v in got.items():
            assert v.shape == tuple(ref[k].shape), k
            assert np.abs(v - ref[k].numpy()).max() <= runtime.TOLERANCE[k], k
    # cached: a second planner reuses the file; a damaged file is exported again
    stamp = planner.path.stat().st_mtime_ns
    assert runtime.OnnxPlanner(model, _sha256(ck)).path.stat().st_mtime_ns == stamp
    planner.path.write_bytes(b"not an onnx graph")
    assert runtime.OnnxPlanner.from_cache(_sha256(ck)) is None  # a damaged graph: not driven from the cache
    planner.path.write_bytes(b"not an onnx graph")
    again = runtime.OnnxPlanner(model, _sha256(ck))
    batch = make_batch([_frame(0)], model.cfg.max_points)
    with torch.inference_mode():
        ref = model(batch)
    assert np.abs(again.raw(batch)["waypoints"] - ref["waypoints"].numpy()).max() <= runtime.TOLERANCE["waypoints"]


def test_network_agent_signs_its_runtime():
    from fusionassurance.core import numerics
    from fusionassurance.agents.registry import make_agent

    numerics.forget_torch()
    onnx = make_agent("fusionassurance")
    assert onnx.planner.runtime == "onnx" and onnx.config()["runtime"] == runtime.runtime_signature()
    fp = numerics.fingerprint()
    assert fp["onnxruntime"] and fp["onnx_isa"] in ("avx512", "avx2", "sse")
    numerics.forget_torch()
    plain = make_agent("fusionassurance", runtime="torch")
    assert "runtime" not in plain.config()  # a torch record's configuration is as it was before ONNX Runtime
    assert "onnxruntime" not in numerics.fingerprint()
    assert numerics.signature() != fp["signature"]
    with pytest.raises(Exception, match="unknown runtime"):
        make_agent("fusionassurance", runtime="tflite")
