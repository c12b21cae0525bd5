"""Network and training settings: every default in one place, with its unit.

``ModelConfig`` / ``TrainConfig`` load from a TOML file (tables ``[model]``
and ``[train]``) or a plain dict, validated field by field with an error
that names the source and the field (``ConfigError``). A checkpoint carries
both as plain dicts (``to_dict``)."""

from __future__ import annotations

import dataclasses
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..core.errors import ConfigError

CONFIG_DIR = Path(__file__).resolve().parent / "configs"
DEFAULT_CONFIG = CONFIG_DIR / "default.toml"


@dataclass(frozen=True)
class ModelConfig:
    """The planner network (section III-A), sized for a CPU."""

    lidar_encoder: str = "pointpillars"
    """'pointpillars' (the paper's) or 'histogram' (the 2-D histogram ablation)"""
    d_model: int = 96
    """token width of the transformer"""
    camera_channels: tuple[int, int, int] = (24, 48, 96)
    """ResNet-style stages: stem (1/4 after its max pool), 1/4, 1/8 of the image"""
    camera_token_pool: int = 2
    """average pooling of the 1/8 camera features before they become tokens (CPU budget; 1 = none)"""
    bev_query_block: int = 1
    """each BEV query of the decoder predicts a block of this many x this many map cells
    (1 = one query per cell, InterFuser's 400; 2 = 100 queries, a quarter of the decoder's cost)"""
    side_camera_downsample: int = 1
    """the left and right images are average-pooled by this factor before the backbone (CPU
    budget; the front camera, which sees the traffic lights, keeps its full resolution; 1 = none)"""
    lidar_x_range_m: tuple[float, float] = (0.0, 28.0)
    """lidar crop along ego x, [0, l_x] [m]"""
    lidar_y_range_m: tuple[float, float] = (-14.0, 14.0)
    """lidar crop along ego y, [-l_y, l_y] [m]"""
    lidar_z_range_m: tuple[float, float] = (-1.0, 4.0)
    """lidar crop along z (up from the road) [m]"""
    pillar_m: float = 0.25
    """pillar size [m] (the paper's 0.25 m)"""
    pointnet_channels: int = 32
    """width of the simplified PointNet (per-point linear layer + max)"""
    lidar_cnn_channels: tuple[int, int, int] = (32, 64, 96)
    """the 3-layer CNN on the pseudo-image, each layer stride 2 (112 -> 14 cells)"""
    histogram_split_z_m: float = 0.3
    """histogram variant: points below / above this height [m]"""
    histogram_max_count: float = 5.0
    """histogram variant: counts are clipped here and scaled to [0, 1]"""
    max_points: int = 16000
    """at most this many lidar points per frame (random subset when training)"""
    encoder_layers: int = 2
    decoder_layers: int = 2
    heads: int = 4
    ff_dim: int = 192
    dropout: float = 0.0
    """transformer dropout (its random masks cost ~10 % of a CPU training step)"""
    gru_hidden: int = 64
    """hidden size of the waypoint GRU"""
    speed_input: bool = True
    """feed the measured ego speed to the ego token and the waypoint GRU; false: the
    network sees only the sensors and the goal point (TransFuser's choice; a cure for
    the inertia problem, where a network that stands predicts that it keeps standing)"""
    path_head: bool = False
    """also predict the path ahead: 10 points 2 m apart along it (TransFuser++'s checkpoints), from the
    waypoint queries through a second GRU; its shape does not depend on how fast the ego goes, which the
    time-spaced waypoints of a network without the speed input can only guess (the MPC then follows the
    path and takes only the speed from the waypoints)"""
    speed_head: bool = False
    """also predict the target speed, classified into ``planner_output.TARGET_SPEED_BINS_MPS`` (TransFuser++):
    the expert's desired speed at the frame, which depends on the scene and not on how fast the ego goes;
    the decoded waypoints are then the path (the path head's, else the waypoint head's) at that speed"""
    image_height_px: int = 120
    image_width_px: int = 160
    cameras: int = 3


@dataclass(frozen=True)
class TrainConfig:
    """The training loop."""

    epochs: int = 20
    batch_size: int = 16
    lr: float = 3e-4
    """AdamW learning rate"""
    weight_decay: float = 1e-2
    grad_clip: float = 5.0
    val_fraction: float = 0.1
    """shards (whole routes) held out for validation"""
    waypoint_weight: float = 1.0
    """weight of the waypoint L1 loss"""
    bev_weight: float = 1.0
    """weight of the BEV map losses (focal + regression on positives)"""
    traffic_weight: float = 0.5
    """weight of the light / stop / junction BCE losses"""
    path_weight: float = 1.0
    """weight of the path L1 loss (a model with ``path_head``; labelled points only)"""
    speed_weight: float = 0.5
    """weight of the target-speed cross-entropy (a model with ``speed_head``)"""
    focal_gamma: float = 2.0
    focal_alpha: float = 0.75
    """focal loss weight of positive cells (objects are rare in the 400 cells)"""
    num_threads: int = 2
    """torch CPU threads"""
    seed: int = 0
    device: str = "auto"
    """'auto' (a GPU when present), 'cpu' or 'cuda'"""
    max_frames: int = 0
    """use at most this many frames (0 = all)"""
    time_limit_s: float = 0.0
    """stop after the epoch that passes this much wall time (0 = none) [s]"""


def _convert(cls: type, data: dict[str, Any], source: str) -> Any:
    fields = {f.name: f for f in dataclasses.fields(cls)}
    defaults = cls()
    out = {}
    for key, value in data.items():
        if key not in fields:
            raise ConfigError(source, key, f"unknown setting (known: {', '.join(sorted(fields))})")
        ref = getattr(defaults, key)
        try:
            if isinstance(ref, bool):
                if not isinstance(value, bool):
                    raise TypeError
                v = value
            elif isinstance(ref, tuple):
                if not isinstance(value, (list, tuple)) or len(value) != len(ref):
                    raise TypeError
                v = tuple(type(r)(x) for r, x in zip(ref, value))
            elif isinstance(ref, int):
                if isinstance(value, bool) or not isinstance(value, int):
                    raise TypeError
                v = value
            elif isinstance(ref, float):
                if isinstance(value, bool) or not isinstance(value, (int, float)):
                    raise TypeError
                v = float(value)
            else:
                if not isinstance(value, str):
                    raise TypeError
                v = value
        except (TypeError, ValueError):
            raise ConfigError(source, key, f"expected {type(ref).__name__} like {ref!r}, got {value!r}") from None
        out[key] = v
    cfg = cls(**out)
    _validate(cfg, source)
    return cfg


def _validate(cfg: Any, source: str) -> None:
    if isinstance(cfg, ModelConfig):
        if cfg.lidar_encoder not in ("pointpillars", "histogram"):
            raise ConfigError(source, "lidar_encoder", "must be 'pointpillars' or 'histogram'")
        if cfg.d_model % cfg.heads or cfg.d_model % 4:
            raise ConfigError(source, "d_model", "must be a multiple of 4 and of 'heads'")
        if cfg.camera_channels[-1] <= 0 or cfg.camera_token_pool < 1:
            raise ConfigError(source, "camera_token_pool", "must be >= 1")
        if cfg.bev_query_block not in (1, 2, 4, 5):
            raise ConfigError(source, "bev_query_block", "must divide the 20 x 20 map (1, 2, 4 or 5)")
        if cfg.side_camera_downsample < 1:
            raise ConfigError(source, "side_camera_downsample", "must be >= 1")
        for key in ("lidar_x_range_m", "lidar_y_range_m"):
            lo, hi = getattr(cfg, key)
            cells = (hi - lo) / cfg.pillar_m
            if hi <= lo or abs(cells - round(cells)) > 1e-6 or round(cells) % 8:
                raise ConfigError(source, key, "the range must hold a multiple of 8 pillars")
    if isinstance(cfg, TrainConfig):
        for key in ("epochs", "batch_size"):
            if getattr(cfg, key) < 1:
                raise ConfigError(source, key, "must be >= 1")
        if not 0.0 <= cfg.val_fraction < 1.0:
            raise ConfigError(source, "val_fraction", "must be in [0, 1)")
        if cfg.device not in ("auto", "cpu", "cuda"):
            raise ConfigError(source, "device", "must be 'auto', 'cpu' or 'cuda'")


def model_config(data: dict | None, source: str = "model") -> ModelConfig:
    return ModelConfig() if data is None else _convert(ModelConfig, dict(data), source)


def train_config(data: dict | None, source: str = "train") -> TrainConfig:
    return TrainConfig() if data is None else _convert(TrainConfig, dict(data), source)


def load_config(path_or_dict: str | Path | dict | None = None) -> tuple[ModelConfig, TrainConfig]:
    """(ModelConfig, TrainConfig) from a TOML file with ``[model]`` and
    ``[train]`` tables, a dict of the same shape, or None (the defaults)."""
    if path_or_dict is None:
        path_or_dict = DEFAULT_CONFIG
    if isinstance(path_or_dict, dict):
        data, source = path_or_dict, "<config dict>"
    else:
        source = str(path_or_dict)
        try:
            with open(path_or_dict, "rb") as fh:
                data = tomllib.load(fh)
        except OSError as exc:
            raise ConfigError(source, None, f"cannot read: {exc}") from exc
        except tomllib.TOMLDecodeError as exc:
            raise ConfigError(source, None, f"not valid TOML: {exc}") from exc
    extra = set(data) - {"model", "train"}
    if extra:
        raise ConfigError(source, sorted(extra)[0], "unknown table (expected [model] and [train])")
    return (model_config(data.get("model"), f"{source} [model]"),
            train_config(data.get("train"), f"{source} [train]"))


def to_dict(cfg: Any) -> dict:
    """A plain dict (lists for tuples) that ``torch.load(weights_only=True)`` accepts."""
    return {k: list(v) if isinstance(v, tuple) else v for k, v in dataclasses.asdict(cfg).items()}
