"""Training the planner network on collected shards (``collect``).

``train(config, data_dir, out_dir)``: whole routes are held out for
validation; losses are the waypoint L1, the BEV map's focal loss plus an L1
regression on the object cells, and BCE for the red light, the stop sign and
the junction; AdamW; after every epoch the validation metrics (waypoint L2
error at each horizon, BEV detection precision / recall, light, stop-sign and
junction accuracy) go to ``log.jsonl`` and ``log.csv``; ``last.pt`` and
``best.pt`` (lowest validation loss) are written atomically. A GPU is used
when present (``TrainConfig.device = 'auto'``).

Checkpoints are plain dicts that load with ``torch.load(..., weights_only=True)``:
``{"format", "version", "model_config", "train_config", "state_dict", "epoch", "metrics"}``;
``load_checkpoint`` rebuilds the model and names the file in one
``CheckpointError`` when it is corrupt or does not match."""

from __future__ import annotations

import csv
import json
import math
import os
import sys
import time
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np
import torch
import torch.nn.functional as F

from ..core.errors import CheckpointError  # (model.train.CheckpointError, as before)
from ..core.planner_output import (BEV_CHANNELS, PATH_SPACING_M, TARGET_SPEED_BINS_MPS, WAYPOINT_COUNT, BevChannel, Pose2D,
                                   ego_to_map, map_to_ego, path_points)
from .dataset import FRAME_ARRAYS, OPTIONAL_ARRAYS, read_index
from .settings import ModelConfig, TrainConfig, load_config, model_config, to_dict, train_config
from .network import PlannerNet, make_batch

CHECKPOINT_FORMAT = "fusionassurance-planner"
CHECKPOINT_VERSION = 1


# ------------------------------------------------------------------ data
class Shard:
    """One route's arrays, memory-mapped."""

    def __init__(self, folder: Path):
        self.folder = folder
        self.arrays = {k: np.load(folder / f"{k}.npy", mmap_mode="r") for k in FRAME_ARRAYS}
        self.arrays.update({k: np.load(folder / f"{k}.npy", mmap_mode="r") for k in OPTIONAL_ARRAYS
                            if (folder / f"{k}.npy").is_file()})
        self.cameras = np.load(folder / "cameras.npy", mmap_mode="r")
        self.lidar = np.load(folder / "lidar.npy", mmap_mode="r")
        self.offsets = np.load(folder / "lidar_offsets.npy")
        self.frames = len(self.cameras)
        # the path the expert drove (map frame): every frame's position, then the last frame's waypoints
        pose = np.asarray(self.arrays["pose"], np.float64)
        if self.frames:
            last = Pose2D(*pose[-1])
            self.driven = np.vstack([pose[:, :2], ego_to_map(np.asarray(self.arrays["waypoints_m"][-1]), last)])
        else:
            self.driven = np.zeros((0, 2))

    def path_label(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        """Frame k's path label: the one recorded with the frame (the expert's path from its pose,
        ``expert_plan.plan_path``), else (a dataset collected before it) ``planner_output.path_points`` of the
        path driven after it, ego frame: (points (10, 2), valid (10,)); points past the end of the recording
        are not valid."""
        if "path_m" in self.arrays:
            return np.asarray(self.arrays["path_m"][k], np.float64), np.asarray(self.arrays["path_valid"][k], bool)
        pose = Pose2D(*np.asarray(self.arrays["pose"][k], np.float64))
        return path_points(map_to_ego(self.driven[k + 1:], pose))

    def sample(self, k: int) -> dict:
        s = {key: np.array(a[k]) for key, a in self.arrays.items()}
        s["cameras"] = np.array(self.cameras[k])
        s["lidar"] = np.array(self.lidar[self.offsets[k]:self.offsets[k + 1]], np.float32)
        path, valid = self.path_label(k)
        s["path_m"], s["path_valid"] = path.astype(np.float32), valid
        return s


class FrameDataset(torch.utils.data.Dataset):
    """Frames of the listed shards of a dataset folder."""

    def __init__(self, data_dir: str | Path, shard_names: Sequence[str] | None = None, max_frames: int = 0):
        self.data_dir = Path(data_dir)
        index = read_index(self.data_dir)
        names = [s["name"] for s in index["shards"] if s["frames"] > 0]
        if shard_names is not None:
            keep = set(shard_names)
            names = [n for n in names if n in keep]
        self.shards = [Shard(self.data_dir / n) for n in names]
        self.items = [(i, k) for i, sh in enumerate(self.shards) for k in range(sh.frames)]
        if max_frames:
            self.items = self.items[:max_frames]

    def __len__(self) -> int:
        return len(self.items)

    def __getitem__(self, i: int) -> dict:
        s, k = self.items[i]
        return self.shards[s].sample(k)


def split_shards(data_dir: str | Path, val_fraction: float, seed: int = 0) -> tuple[list[str], list[str]]:
    """(train, validation) shard names: whole routes, chosen by ``seed``; at
    least one validation route when there are two or more."""
    names = [s["name"] for s in read_index(data_dir)["shards"] if s["frames"] > 0]
    if not names:
        raise ValueError(f"{data_dir}: the dataset holds no frames")
    order = [names[i] for i in np.random.default_rng(seed).permutation(len(names))]
    n_val = 0 if val_fraction <= 0 or len(names) < 2 else max(1, int(round(val_fraction * len(names))))
    return sorted(order[n_val:]), sorted(order[:n_val])


class Collate:
    """Samples -> (network input, targets); lidar subsampled at random when ``rng`` is given."""

    def __init__(self, max_points: int, seed: int | None = None):
        self.max_points = max_points
        self.rng = None if seed is None else np.random.default_rng(seed)

    def __call__(self, samples: list[dict]) -> tuple[dict, dict]:
        batch = make_batch(samples, self.max_points, self.rng)
        keys = ["waypoints_m", "bev_objects", "red_light", "stop_sign", "junction", "light_state"]
        keys += [k for k in ("path_m", "path_valid", "target_speed_mps") if all(k in s for s in samples)]
        targets = {k: torch.from_numpy(np.stack([np.asarray(s[k]) for s in samples])) for k in keys}
        return batch, targets


# ------------------------------------------------------------------ losses
def focal_loss(logit: torch.Tensor, target: torch.Tensor, gamma: float, alpha: float) -> torch.Tensor:
    """Sigmoid focal loss (RetinaNet): summed over cells and divided by the
    number of object cells in the batch (at least one).

    Objects are about 1.3 of the 400 cells of a frame; a mean over all cells
    lets the empty cells drown them (the first shipped checkpoint, trained
    that way, never put a cell above P = 0.5: BEV recall 0)."""
    ce = F.binary_cross_entropy_with_logits(logit, target, reduction="none")
    p = torch.sigmoid(logit)
    pt = p * target + (1 - p) * (1 - target)
    w = alpha * target + (1 - alpha) * (1 - target)
    return (w * (1 - pt) ** gamma * ce).sum() / target.sum().clamp(min=1.0)


def bev_targets(bev: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(B, 20, 20, 7) label map -> occupancy (B, 20, 20) and the 7 regression
    targets of ``network.bev_regression``."""
    occ = (bev[..., BevChannel.PROB] > 0.5).float()
    yaw = bev[..., BevChannel.YAW]
    reg = torch.stack([bev[..., BevChannel.OFFSET_X], bev[..., BevChannel.OFFSET_Y], torch.sin(yaw), torch.cos(yaw),
                       bev[..., BevChannel.LENGTH], bev[..., BevChannel.WIDTH], bev[..., BevChannel.SPEED]], -1)
    return occ, reg


def losses(pred: dict, tgt: dict, cfg: TrainConfig) -> dict[str, torch.Tensor]:
    """Every loss term and their weighted sum ``total``."""
    wp = F.l1_loss(pred["waypoints"], tgt["waypoints_m"].float())
    occ, reg = bev_targets(tgt["bev_objects"].float())
    bev_cls = focal_loss(pred["bev_logit"], occ, cfg.focal_gamma, cfg.focal_alpha)
    pos = occ > 0.5
    bev_reg = F.l1_loss(pred["bev_reg"][pos], reg[pos]) if pos.any() else pred["bev_reg"].sum() * 0.0
    red = F.binary_cross_entropy_with_logits(pred["red_light_logit"], tgt["red_light"].float())
    stop = F.binary_cross_entropy_with_logits(pred["stop_sign_logit"], tgt["stop_sign"].float())
    junc = F.binary_cross_entropy_with_logits(pred["junction_logit"], tgt["junction"].float())
    total = (cfg.waypoint_weight * wp + cfg.bev_weight * (bev_cls + bev_reg)
             + cfg.traffic_weight * (red + stop + junc))
    out = {"waypoint_l1": wp, "bev_focal": bev_cls, "bev_reg_l1": bev_reg, "red_light_bce": red,
           "stop_sign_bce": stop, "junction_bce": junc}
    if "path" in pred and "path_m" in tgt:
        valid = tgt["path_valid"].bool()
        path = (F.l1_loss(pred["path"][valid], tgt["path_m"].float()[valid]) if valid.any()
                else pred["path"].sum() * 0.0)
        total = total + cfg.path_weight * path
        out["path_l1"] = path
    if "speed_logits" in pred and "target_speed_mps" in tgt:
        speed = -(speed_classes(tgt["target_speed_mps"]) * F.log_softmax(pred["speed_logits"], -1)).sum(-1).mean()
        total = total + cfg.speed_weight * speed
        out["speed_ce"] = speed
    return {"total": total, **out}


def speed_classes(speed_mps: torch.Tensor) -> torch.Tensor:
    """(B,) target speeds [m/s] -> (B, classes) soft labels over ``TARGET_SPEED_BINS_MPS``: a speed between two
    bins split between them in proportion (its expectation is the speed), outside the bins the end class."""
    bins = torch.tensor(TARGET_SPEED_BINS_MPS, dtype=torch.float32, device=speed_mps.device)
    v = speed_mps.float().clamp(bins[0], bins[-1])
    hi = torch.searchsorted(bins, v, right=False).clamp(1, len(bins) - 1)
    lo = hi - 1
    w_hi = ((v - bins[lo]) / (bins[hi] - bins[lo])).clamp(0.0, 1.0)
    out = torch.zeros(len(v), len(bins), dtype=torch.float32, device=speed_mps.device)
    out.scatter_add_(1, lo[:, None], (1.0 - w_hi)[:, None])
    out.scatter_add_(1, hi[:, None], w_hi[:, None])
    return out


# ------------------------------------------------------------------ metrics
class Metrics:
    """Validation metrics accumulated over batches."""

    def __init__(self, threshold: float = 0.5):
        self.threshold = threshold
        self.n = 0
        self.l2 = np.zeros(WAYPOINT_COUNT)
        self.tp = self.fp = self.fn = 0
        self.correct = {"red_light": 0, "stop_sign": 0, "junction": 0}
        self.path_err = np.zeros(WAYPOINT_COUNT)
        self.path_n = np.zeros(WAYPOINT_COUNT)
        self.speed_abs = 0.0
        self.speed_n = 0
        self.stop_tp = self.stop_fp = self.stop_fn = 0
        self.loss_sum: dict[str, float] = {}
        self.batches = 0

    def add(self, pred: dict, tgt: dict, loss: dict | None = None) -> None:
        b = len(tgt["waypoints_m"])
        self.n += b
        err = torch.linalg.norm(pred["waypoints"].float().cpu() - tgt["waypoints_m"].float(), dim=-1)
        self.l2 += err.sum(0).numpy()
        if "path" in pred and "path_m" in tgt:  # path points: L2 over the labelled ones
            valid = tgt["path_valid"].bool()
            perr = torch.linalg.norm(pred["path"].float().cpu() - tgt["path_m"].float(), dim=-1)
            self.path_err += (perr * valid).sum(0).numpy()
            self.path_n += valid.sum(0).numpy()
        if "speed_logits" in pred and "target_speed_mps" in tgt:  # target speed: error, and "stop" (< 0.5 m/s)
            bins = torch.tensor(TARGET_SPEED_BINS_MPS)
            v = torch.softmax(pred["speed_logits"].float().cpu(), -1) @ bins
            t = tgt["target_speed_mps"].float()
            self.speed_abs += float((v - t).abs().sum())
            self.speed_n += len(t)
            ps, ts = v < 0.5, t < 0.5
            self.stop_tp += int((ps & ts).sum())
            self.stop_fp += int((ps & ~ts).sum())
            self.stop_fn += int((~ps & ts).sum())
        # BEV detection: a predicted object cell is a hit when a labelled object lies within one cell of it
        prob = torch.sigmoid(pred["bev_logit"].float().cpu())
        det = prob > self.threshold
        occ = tgt["bev_objects"][..., BevChannel.PROB].float() > 0.5
        near_occ = F.max_pool2d(occ.float()[:, None], 3, 1, 1)[:, 0] > 0
        near_det = F.max_pool2d(det.float()[:, None], 3, 1, 1)[:, 0] > 0
        self.tp += int((det & near_occ).sum())
        self.fp += int((det & ~near_occ).sum())
        self.fn += int((occ & ~near_det).sum())
        for key in self.correct:
            p = torch.sigmoid(pred[f"{key}_logit"].float().cpu()) > 0.5
            self.correct[key] += int((p == (tgt[key].float() > 0.5)).sum())
        if loss is not None:
            for k, v in loss.items():
                self.loss_sum[k] = self.loss_sum.get(k, 0.0) + float(v)
            self.batches += 1

    def result(self) -> dict[str, Any]:
        n = max(self.n, 1)
        l2 = self.l2 / n
        out: dict[str, Any] = {f"wp_l2_{0.5 * (k + 1):.1f}s": float(l2[k]) for k in range(WAYPOINT_COUNT)}
        out["wp_l2_mean"] = float(l2.mean())
        if self.path_n.any():
            pe = self.path_err / np.maximum(self.path_n, 1)
            for k in (0, 4, 9):
                out[f"path_l2_{PATH_SPACING_M * (k + 1):.0f}m"] = float(pe[k])
            out["path_l2_mean"] = float(self.path_err.sum() / self.path_n.sum())
        if self.speed_n:
            out["speed_mae_mps"] = self.speed_abs / self.speed_n
            sp = self.stop_tp + self.stop_fp
            sr = self.stop_tp + self.stop_fn
            out["stop_precision"] = self.stop_tp / sp if sp else float("nan")
            out["stop_recall"] = self.stop_tp / sr if sr else float("nan")
        out["bev_precision"] = self.tp / (self.tp + self.fp) if self.tp + self.fp else float("nan")
        out["bev_recall"] = self.tp / (self.tp + self.fn) if self.tp + self.fn else float("nan")
        for k, c in self.correct.items():
            out[f"{k}_accuracy"] = c / n
        for k, v in self.loss_sum.items():
            out[f"loss_{k}"] = v / max(self.batches, 1)
        out["frames"] = self.n
        return out


@torch.no_grad()
def evaluate(model: PlannerNet, loader, cfg: TrainConfig, device: torch.device) -> dict:
    model.eval()
    m = Metrics()
    for batch, tgt in loader:
        batch = {k: v.to(device) for k, v in batch.items()}
        pred = model(batch)
        tgt_d = {k: v.to(device) for k, v in tgt.items()}
        m.add({k: v.cpu() for k, v in pred.items()}, tgt, losses(pred, tgt_d, cfg))
    return m.result()


# ------------------------------------------------------------------ checkpoints
def save_checkpoint(path: str | Path, model: PlannerNet, train_cfg: TrainConfig | None = None, epoch: int = 0,
                    metrics: dict | None = None) -> Path:
    """Write atomically (temporary file, then rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    data = {"format": CHECKPOINT_FORMAT, "version": CHECKPOINT_VERSION, "model_config": to_dict(model.cfg),
            "train_config": to_dict(train_cfg or TrainConfig()), "epoch": int(epoch),
            "metrics": {k: float(v) for k, v in (metrics or {}).items() if isinstance(v, (int, float))},
            "state_dict": {k: v.detach().cpu() for k, v in model.state_dict().items()}}
    tmp = path.with_name(path.name + f".tmp{os.getpid()}")
    torch.save(data, tmp)
    os.replace(tmp, path)
    return path


def load_checkpoint(path: str | Path, device: str | torch.device = "cpu") -> tuple[PlannerNet, dict]:
    """(model in eval mode, the checkpoint dict without its weights). Any
    problem (missing, corrupt, not ours, weights not matching the config)
    raises one ``CheckpointError`` naming the file."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(path, "checkpoint not found")
    try:
        data = torch.load(path, map_location=device, weights_only=True)
    except Exception as exc:  # torch raises many kinds for a damaged file
        raise CheckpointError(path, f"not a readable checkpoint ({type(exc).__name__}: {exc})") from None
    if not isinstance(data, dict) or data.get("format") != CHECKPOINT_FORMAT:
        raise CheckpointError(path, f"not a {CHECKPOINT_FORMAT} checkpoint")
    if data.get("version") != CHECKPOINT_VERSION:
        raise CheckpointError(path, f"checkpoint version {data.get('version')}, expected {CHECKPOINT_VERSION}")
    try:
        cfg = model_config(data["model_config"], f"{path} model_config")
        model = PlannerNet(cfg)
        model.load_state_dict(data["state_dict"])
    except Exception as exc:
        raise CheckpointError(path, f"weights do not match the model config ({type(exc).__name__}: "
                              f"{str(exc).splitlines()[0][:300]})") from None
    model.to(device).eval()
    meta = {k: v for k, v in data.items() if k != "state_dict"}
    return model, meta


# ------------------------------------------------------------------ the loop
def pick_device(name: str) -> torch.device:
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if name == "cuda" and not torch.cuda.is_available():
        raise RuntimeError("device 'cuda' asked for but no GPU is available")
    return torch.device(name)


def _log(out_dir: Path, row: dict) -> None:
    with open(out_dir / "log.jsonl", "a") as fh:
        fh.write(json.dumps(row) + "\n")
    path = out_dir / "log.csv"
    new = not path.exists()
    with open(path, "a", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(row))
        if new:
            w.writeheader()
        w.writerow(row)


def train(config: str | Path | dict | None, data_dir: str | Path, out_dir: str | Path,
          overrides: dict | None = None, progress: bool | Callable[[str], None] = True,
          init: str | Path | None = None) -> dict:
    """Train on ``data_dir`` into ``out_dir`` (``config.toml``, ``log.jsonl``,
    ``log.csv``, ``last.pt``, ``best.pt``, ``summary.json``); returns the summary.

    ``config``: a TOML path, a dict with ``model`` / ``train`` tables, or None
    (``configs/default.toml``); ``overrides``: ``{"model": {...}, "train": {...}}``
    applied on top (e.g. a short run's ``epochs``); ``init``: a checkpoint whose weights start the
    run (a DAgger round fine-tunes the round before; heads the checkpoint lacks start fresh)."""
    mcfg, tcfg = load_config(config)
    if overrides:
        m = {**to_dict(mcfg), **overrides.get("model", {})}
        t = {**to_dict(tcfg), **overrides.get("train", {})}
        mcfg, tcfg = model_config(m, "overrides [model]"), train_config(t, "overrides [train]")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for name in ("log.jsonl", "log.csv"):
        (out / name).unlink(missing_ok=True)
    (out / "config.json").write_text(json.dumps({"model": to_dict(mcfg), "train": to_dict(tcfg),
                                                 "data_dir": str(data_dir)}, indent=1))
    say = progress if callable(progress) else ((lambda s: print(s, file=sys.stderr, flush=True))
                                              if progress else (lambda _s: None))
    device = pick_device(tcfg.device)
    if device.type == "cpu":
        torch.set_num_threads(tcfg.num_threads)
    torch.manual_seed(tcfg.seed)
    train_names, val_names = split_shards(data_dir, tcfg.val_fraction, tcfg.seed)
    train_set = FrameDataset(data_dir, train_names, tcfg.max_frames)
    val_set = FrameDataset(data_dir, val_names) if val_names else None
    gen = torch.Generator().manual_seed(tcfg.seed)
    train_loader = torch.utils.data.DataLoader(train_set, tcfg.batch_size, shuffle=True, generator=gen,
                                               collate_fn=Collate(mcfg.max_points, tcfg.seed), drop_last=False)
    val_loader = (torch.utils.data.DataLoader(val_set, tcfg.batch_size, collate_fn=Collate(mcfg.max_points))
                  if val_set is not None and len(val_set) else None)
    model = PlannerNet(mcfg).to(device)
    fresh: list[str] = []
    if init is not None:
        start, _meta = load_checkpoint(init)
        try:
            fresh = list(model.load_state_dict(start.state_dict(), strict=False).missing_keys)
        except RuntimeError as exc:
            raise CheckpointError(init, f"its weights do not fit this model config ({str(exc).splitlines()[0][:200]})"
                                  ) from None
        say(f"train: weights from {init}" + (f"; new: {', '.join(sorted({k.split('.')[0] for k in fresh}))}"
                                             if fresh else ""))
    (out / "config.json").write_text(json.dumps({"model": to_dict(mcfg), "train": to_dict(tcfg),
                                                 "data_dir": str(data_dir), "init": None if init is None else str(init)},
                                                indent=1))
    opt = torch.optim.AdamW(model.parameters(), lr=tcfg.lr, weight_decay=tcfg.weight_decay)
    steps = tcfg.epochs * max(1, math.ceil(len(train_set) / tcfg.batch_size))
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, tcfg.lr, total_steps=steps, pct_start=0.1)
    say(f"train: {len(train_set)} frames in {len(train_names)} routes, validation "
        f"{len(val_set) if val_set else 0} frames in {len(val_names)} routes, "
        f"{sum(p.numel() for p in model.parameters())} parameters, {device}")
    best = float("inf")
    t0 = time.perf_counter()
    history = []
    epoch = 0
    for epoch in range(1, tcfg.epochs + 1):
        model.train()
        te = time.perf_counter()
        sums: dict[str, float] = {}
        nb = 0
        for batch, tgt in train_loader:
            batch = {k: v.to(device) for k, v in batch.items()}
            tgt = {k: v.to(device) for k, v in tgt.items()}
            loss = losses(model(batch), tgt, tcfg)
            opt.zero_grad(set_to_none=True)
            loss["total"].backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), tcfg.grad_clip)
            opt.step()
            sched.step()
            for k, v in loss.items():
                sums[k] = sums.get(k, 0.0) + float(v.detach())
            nb += 1
            if nb % 50 == 0:
                el = time.perf_counter() - te
                say(f"epoch {epoch}/{tcfg.epochs}: batch {nb}/{len(train_loader)}, loss {sums['total'] / nb:.3f}, "
                    f"{nb * tcfg.batch_size / el:.1f} frames/s")
        row: dict[str, Any] = {"epoch": epoch, "time_s": round(time.perf_counter() - t0, 1),
                               "epoch_s": round(time.perf_counter() - te, 1), "lr": sched.get_last_lr()[0]}
        row.update({f"train_{k}": v / max(nb, 1) for k, v in sums.items()})
        if val_loader is not None:
            row.update({f"val_{k}": v for k, v in evaluate(model, val_loader, tcfg, device).items()})
        history.append(row)
        _log(out, row)
        score = row.get("val_loss_total", row["train_total"])
        save_checkpoint(out / "last.pt", model, tcfg, epoch, row)
        if score < best:
            best = score
            save_checkpoint(out / "best.pt", model, tcfg, epoch, row)
        say(f"epoch {epoch}/{tcfg.epochs}: train loss {row['train_total']:.3f}"
            + (f", val loss {row['val_loss_total']:.3f}, wp L2 mean {row['val_wp_l2_mean']:.2f} m, "
               + (f"path L2 mean {row['val_path_l2_mean']:.2f} m, " if "val_path_l2_mean" in row else "")
               + (f"speed MAE {row['val_speed_mae_mps']:.2f} m/s, " if "val_speed_mae_mps" in row else "")
               + f"BEV P/R {row['val_bev_precision']:.2f}/{row['val_bev_recall']:.2f}, "
               f"light acc {row['val_red_light_accuracy']:.2f}, junction acc {row['val_junction_accuracy']:.2f}"
               if val_loader is not None else "") + f" ({row['epoch_s']} s)")
        if tcfg.time_limit_s and time.perf_counter() - t0 > tcfg.time_limit_s:
            say(f"train: time limit {tcfg.time_limit_s:g} s reached after epoch {epoch}")
            break
    summary = {"epochs": epoch, "best_score": best, "train_frames": len(train_set),
               "val_frames": len(val_set) if val_set else 0, "device": str(device),
               "wall_s": round(time.perf_counter() - t0, 1), "last": history[-1] if history else {}}
    (out / "summary.json").write_text(json.dumps(summary, indent=1))
    write_log_table(out)
    return summary


def write_log_table(run_dir: str | Path) -> Path:
    """``RUN/log.md``: one row per epoch of ``log.jsonl`` (losses and the validation metrics)."""
    run = Path(run_dir)
    rows = [json.loads(l) for l in (run / "log.jsonl").read_text().splitlines() if l.strip()]
    cols = [("epoch", "epoch", "{:d}"), ("epoch_s", "time [s]", "{:.0f}"), ("train_total", "train loss", "{:.3f}"),
            ("val_loss_total", "val loss", "{:.3f}"), ("val_wp_l2_0.5s", "wp L2 0.5 s [m]", "{:.2f}"),
            ("val_wp_l2_1.0s", "1 s", "{:.2f}"), ("val_wp_l2_2.0s", "2 s", "{:.2f}"), ("val_wp_l2_5.0s", "5 s", "{:.2f}"),
            ("val_wp_l2_mean", "mean", "{:.2f}"), ("val_path_l2_2m", "path L2 2 m [m]", "{:.2f}"),
            ("val_path_l2_10m", "10 m", "{:.2f}"), ("val_path_l2_20m", "20 m", "{:.2f}"),
            ("val_bev_precision", "BEV precision", "{:.2f}"),
            ("val_bev_recall", "BEV recall", "{:.2f}"), ("val_red_light_accuracy", "red light acc", "{:.3f}"),
            ("val_stop_sign_accuracy", "stop sign acc", "{:.3f}"), ("val_junction_accuracy", "junction acc", "{:.3f}"),
            ("val_speed_mae_mps", "target speed MAE [m/s]", "{:.2f}"), ("val_stop_precision", "stop precision", "{:.2f}"),
            ("val_stop_recall", "stop recall", "{:.2f}")]
    cols = [c for c in cols if rows and c[0] in rows[0]]
    lines = ["| " + " | ".join(c[1] for c in cols) + " |", "|" + "---|" * len(cols)]
    for r in rows:
        cells = []
        for key, _, fmt in cols:
            v = r.get(key)
            cells.append("-" if v is None or (isinstance(v, float) and math.isnan(v)) else fmt.format(v))
        lines.append("| " + " | ".join(cells) + " |")
    path = run / "log.md"
    path.write_text("\n".join(lines) + "\n")
    return path
