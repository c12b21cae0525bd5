"""The network's input batch and its decoded outputs as numpy arrays,
without torch: ``stack_samples`` is ``network.make_batch`` before its
tensors (the same arrays), ``decode_arrays`` is ``network.decode_outputs`` of
raw numpy outputs (ONNX Runtime's), its sigmoid and atan2 those of torch's
CPU kernels bit for bit (``model.kernels``; usable where
``kernels.twins_unusable()`` is None)."""

from __future__ import annotations

from typing import Sequence

import numpy as np

from ..core.planner_output import BevChannel, PlannerOutput, decode_plan
from . import kernels


def subsample_points(points: np.ndarray, max_points: int, rng: np.random.Generator | None = None) -> np.ndarray:
    """At most ``max_points`` points: a random subset with ``rng``, else an even stride (deterministic)."""
    if len(points) <= max_points:
        return points
    if rng is None:
        idx = np.linspace(0, len(points) - 1, max_points).astype(np.int64)
    else:
        idx = np.sort(rng.choice(len(points), max_points, replace=False))
    return points[idx]


def stack_samples(samples: Sequence[dict], max_points: int | None = None,
                  rng: np.random.Generator | None = None) -> dict[str, np.ndarray]:
    """Stack samples (``cameras`` (3, H, W, 3) uint8, ``lidar`` (N, 4),
    ``speed_mps``, ``target_point_m`` (2,)) into the network's input arrays:
    ``cameras`` (B, 3, H, W, 3) uint8, ``points`` (P, 4) float32,
    ``points_batch`` (P,) int64, ``speed`` (B,) float32, ``target_point`` (B, 2) float32."""
    pts, bidx = [], []
    for i, s in enumerate(samples):
        p = np.asarray(s["lidar"], np.float32).reshape(-1, 4)
        if max_points is not None:
            p = subsample_points(p, max_points, rng)
        pts.append(p)
        bidx.append(np.full(len(p), i, np.int64))
    return {
        "cameras": np.stack([np.asarray(s["cameras"], np.uint8) for s in samples]),
        "points": np.concatenate(pts) if pts else np.zeros((0, 4), np.float32),
        "points_batch": np.concatenate(bidx) if bidx else np.zeros(0, np.int64),
        "speed": np.array([float(s["speed_mps"]) for s in samples], np.float32),
        "target_point": np.stack([np.asarray(s["target_point_m"], np.float32) for s in samples]),
    }


def bev_map(logit: np.ndarray, reg: np.ndarray) -> np.ndarray:
    """``network.bev_map`` of float32 arrays: (..., 20, 20) logits and (..., 20, 20, 7) regression -> (..., 20, 20, 7)."""
    out = np.zeros((*logit.shape, 7), reg.dtype)
    out[..., BevChannel.PROB] = kernels.sigmoid(logit)
    out[..., BevChannel.OFFSET_X] = reg[..., 0]
    out[..., BevChannel.OFFSET_Y] = reg[..., 1]
    out[..., BevChannel.YAW] = kernels.atan2(reg[..., 2], reg[..., 3])
    out[..., BevChannel.LENGTH] = reg[..., 4]
    out[..., BevChannel.WIDTH] = reg[..., 5]
    out[..., BevChannel.SPEED] = reg[..., 6]
    return out


def decode_arrays(pred: dict[str, np.ndarray]) -> list[PlannerOutput]:
    """Raw float32 outputs -> one ``PlannerOutput`` (ego frame) per sample, as ``network.decode_outputs``."""
    bev = bev_map(pred["bev_logit"], pred["bev_reg"])
    wp = pred.get("waypoints")  # (absent from an export whose waypoints are its path at its target speed)
    red, stop, junc = (kernels.sigmoid(pred[k]) for k in ("red_light_logit", "stop_sign_logit", "junction_logit"))
    path, speed = pred.get("path"), pred.get("speed_logits")
    return [decode_plan(None if wp is None else wp[i], None if path is None else path[i],
                        None if speed is None else speed[i], bev=bev[i], p_red_light=float(red[i]),
                        p_stop_sign=float(stop[i]), p_junction=float(junc[i]))
            for i in range(len(bev))]
