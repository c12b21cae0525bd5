"""The inference benchmark reports sane timings for a config or a checkpoint."""

from __future__ import annotations

from fusionassurance.model.inference_bench import bench_inference
from fusionassurance.model.network import PlannerNet
from fusionassurance.model.train import save_checkpoint


def test_bench_config_and_checkpoint(tmp_path, tiny_model_dict, tiny_cfg):
    r = bench_inference(config={"model": tiny_model_dict}, frames=3, warmup=1)
    assert 0.0 < r["median_ms"] <= r["p99_ms"] and r["frames"] == 3 and r["threads"] == 1
    path = save_checkpoint(tmp_path / "m.pt", PlannerNet(tiny_cfg))
    r = bench_inference(checkpoint=path, frames=2, warmup=1)
    assert r["checkpoint"] == str(path) and r["parameters"] > 0
