"""How a target-speed head's classes become one speed: each decoding's mean error and stop precision / recall
on a run's validation routes (the run's own split, ``train.split_shards``).

    python -m fusionassurance.model.speed_decodings CHECKPOINT DATA_DIR [--val-fraction 0.1] [--seed 0]

prints one JSON line per decoding: the expectation over the classes, the most likely class, the median, and the
expectation with a stop where the 0 m/s class has more than ``planner_output.STOP_CLASS_PROB`` (the one
``planner_output.target_speed`` decodes with). A stop is a speed below 0.5 m/s."""

from __future__ import annotations

import argparse
import json

import numpy as np
import torch

from ..core.planner_output import STOP_CLASS_PROB, TARGET_SPEED_BINS_MPS
from .train import Collate, FrameDataset, load_checkpoint, split_shards


def decodings(probs: np.ndarray) -> dict[str, np.ndarray]:
    """(N, classes) probabilities -> each decoding's (N,) speeds [m/s]."""
    bins = np.asarray(TARGET_SPEED_BINS_MPS)
    cdf = np.cumsum(probs, 1)
    mean = probs @ bins
    return {"expectation": mean, "argmax": bins[probs.argmax(1)],
            "median": np.array([np.interp(0.5, c, bins) for c in cdf]),
            "expectation, stop if P(0 m/s) > 0.5": np.where(probs[:, 0] > STOP_CLASS_PROB, 0.0, mean)}


def evaluate(checkpoint: str, data_dir: str, val_fraction: float = 0.1, seed: int = 0) -> list[dict]:
    model, _meta = load_checkpoint(checkpoint)
    if model.speed_head is None:
        raise SystemExit(f"{checkpoint}: no target-speed head")
    _, val = split_shards(data_dir, val_fraction, seed)
    loader = torch.utils.data.DataLoader(FrameDataset(data_dir, val), 64, collate_fn=Collate(model.cfg.max_points))
    probs, target = [], []
    with torch.inference_mode():
        for batch, tgt in loader:
            probs.append(torch.softmax(model(batch)["speed_logits"], -1).numpy())
            target.append(tgt["target_speed_mps"].numpy())
    p, t = np.concatenate(probs), np.concatenate(target)
    rows = []
    for name, v in decodings(p).items():
        ps, ts = v < 0.5, t < 0.5
        rows.append({"decode": name, "mae_mps": round(float(np.abs(v - t).mean()), 3),
                     "stop_precision": round(float((ps & ts).sum() / max(ps.sum(), 1)), 3),
                     "stop_recall": round(float((ps & ts).sum() / max(ts.sum(), 1)), 3),
                     "frames": int(len(t)), "stop_share": round(float(ts.mean()), 3)})
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("checkpoint")
    ap.add_argument("data_dir")
    ap.add_argument("--val-fraction", type=float, default=0.1)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    torch.set_num_threads(2)
    for row in evaluate(a.checkpoint, a.data_dir, a.val_fraction, a.seed):
        print(json.dumps(row))


if __name__ == "__main__":
    main()
