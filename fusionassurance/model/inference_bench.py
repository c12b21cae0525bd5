"""Inference time of the planner network on one frame (``runner.py bench model``).

The frame is a recorded one when a dataset folder is given (its first
frame), else a synthetic one with the point count of a typical cropped
recording; the network runs on ``threads`` CPU threads after a warm-up."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import torch

from .settings import load_config
from .network import PlannerNet, make_batch, parameter_count
from .shipped import default_checkpoint
from .train import FrameDataset, load_checkpoint


TYPICAL_POINTS = 9000
"""lidar points of a typical frame after the collection's crop"""


def _frame(data_dir: str | Path | None, seed: int) -> dict:
    if data_dir is not None:
        return FrameDataset(data_dir)[0]
    rng = np.random.default_rng(seed)
    pts = rng.uniform([-2, -15, -0.5, 0], [30, 15, 3, 1], (TYPICAL_POINTS, 4)).astype(np.float32)
    return {"cameras": rng.integers(0, 255, (3, 120, 160, 3), dtype=np.uint8), "lidar": pts, "speed_mps": 5.0,
            "target_point_m": np.array([20.0, 0.0], np.float32)}


def bench_inference(checkpoint: str | Path | None = None, config: str | Path | dict | None = None,
                    data_dir: str | Path | None = None, frames: int = 100, warmup: int = 10,
                    threads: int = 1, seed: int = 0) -> dict:
    """Median and p99 wall time [ms] of one frame through the network
    (batching included, sensors excluded): the checkpoint's model (default:
    the shipped one), or a freshly initialised one of ``config`` (same cost)."""
    torch.set_num_threads(int(threads))
    if checkpoint is None and config is None:  # the shipped model when there is one
        shipped = default_checkpoint("pointpillars")
        checkpoint = shipped if shipped.is_file() else None
    if checkpoint is not None:
        model, _ = load_checkpoint(checkpoint)
    else:
        model = PlannerNet(load_config(config)[0]).eval()
    sample = _frame(data_dir, seed)
    times = []
    with torch.no_grad():
        for i in range(warmup + frames):
            t0 = time.perf_counter()
            model(make_batch([sample], model.cfg.max_points))
            if i >= warmup:
                times.append((time.perf_counter() - t0) * 1e3)
    t = np.array(times)
    return {"median_ms": float(np.median(t)), "p99_ms": float(np.percentile(t, 99)), "mean_ms": float(t.mean()),
            "frames": int(frames), "threads": int(threads), "points": int(len(sample["lidar"])),
            "parameters": int(parameter_count(model)), "lidar_encoder": model.cfg.lidar_encoder,
            "checkpoint": str(checkpoint) if checkpoint is not None else None}
