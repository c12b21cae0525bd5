"""The lidar's point stage (``PointPillars.points_to_image``,
``HistogramLidar.points_to_image``) in numpy, the same float32 operations
in the same order as the torch modules, so the same pseudo-image bit for
bit (the PointNet's linear layer and LayerNorm through ``model.kernels``).

``point_stage(cfg, weights)`` makes it from the model config and the
PointNet's weights (``weights_of(model)``, which ``model.runtime`` caches
beside the ONNX export); ``stage(points)`` takes one frame's (P, 4) float32
points (ego frame) and returns the (1, C, rows, cols) image ``dense`` reads."""

from __future__ import annotations

import numpy as np

from . import kernels, native
from .settings import ModelConfig

f32 = np.float32


class Grid:
    """The lidar crop as an image, row 0 at x_max, column 0 at y_max: its geometry (``network.LidarGrid`` is this
    with torch's cells) and the cells of one frame's points in numpy."""

    def __init__(self, cfg: ModelConfig):
        self.x0, self.x1 = cfg.lidar_x_range_m
        self.y0, self.y1 = cfg.lidar_y_range_m
        self.z0, self.z1 = cfg.lidar_z_range_m
        self.cell = cfg.pillar_m
        self.rows = int(round((self.x1 - self.x0) / self.cell))
        self.cols = int(round((self.y1 - self.y0) / self.cell))

    def cells(self, p: np.ndarray):
        """Points inside the crop, their row, column and flat cell index (one frame: batch index 0)."""
        r = np.floor((f32(self.x1) - p[:, 0]) / f32(self.cell)).astype(np.int64)
        c = np.floor((f32(self.y1) - p[:, 1]) / f32(self.cell)).astype(np.int64)
        ok = ((r >= 0) & (r < self.rows) & (c >= 0) & (c < self.cols) & (p[:, 2] >= f32(self.z0))
              & (p[:, 2] < f32(self.z1)))
        r, c = r[ok], c[ok]
        return p[ok], r, c, r * self.cols + c


class PillarStage:
    """PointPillars' point stage: pillars, the simplified PointNet (linear,
    LayerNorm, ReLU), the maximum per pillar; compiled (``model.native``)
    unless ``compiled=False`` or no library can be built."""

    def __init__(self, cfg: ModelConfig, weights: dict[str, np.ndarray], compiled: bool = True):
        self.grid = Grid(cfg)
        self.linear = np.ascontiguousarray(weights["pointnet.0.weight"], f32)
        self.norm_weight = np.ascontiguousarray(weights["pointnet.1.weight"], f32)
        self.norm_bias = np.ascontiguousarray(weights["pointnet.1.bias"], f32)
        self.eps = float(weights["pointnet.1.eps"])
        self.channels = len(self.linear)
        self.lib = native.library() if compiled else None

    def __call__(self, points: np.ndarray) -> np.ndarray:
        if self.lib is not None:
            return self._compiled(np.ascontiguousarray(points, f32))
        g = self.grid
        p, r, c, flat = g.cells(np.asarray(points, f32))
        cells = g.rows * g.cols
        img = np.zeros((cells, self.channels), f32)
        if len(p):
            count = np.maximum(np.bincount(flat, minlength=cells), 1).astype(f32)
            mean = np.zeros((cells, 3), f32)
            np.add.at(mean, flat, p[:, :3])  # index_add_: point after point
            mean = mean[flat] / count[flat, None]
            cx = f32(g.x1) - (r.astype(f32) + f32(0.5)) * f32(g.cell)
            cy = f32(g.y1) - (c.astype(f32) + f32(0.5)) * f32(g.cell)
            feats = np.concatenate([p[:, :3] / f32(10.0), p[:, 3:4], (p[:, :3] - mean) / f32(g.cell),
                                    np.stack([p[:, 0] - cx, p[:, 1] - cy], 1) / f32(g.cell)], 1)
            h = kernels.layer_norm(kernels.mkl_linear(feats, self.linear), self.norm_weight, self.norm_bias, self.eps)
            h = np.maximum(h, f32(0))
            order = np.argsort(flat, kind="stable")
            sorted_flat = flat[order]
            starts = np.flatnonzero(np.r_[True, sorted_flat[1:] != sorted_flat[:-1]])
            img[sorted_flat[starts]] = np.maximum.reduceat(h[order], starts, axis=0)  # scatter_reduce 'amax'
        return np.ascontiguousarray(img.reshape(1, g.rows, g.cols, self.channels).transpose(0, 3, 1, 2))

    def _compiled(self, points: np.ndarray) -> np.ndarray:
        g = self.grid
        img = np.zeros((1, self.channels, g.rows, g.cols), f32)
        status = self.lib.pillar_image(points.reshape(-1, 4), len(points), self.linear, self.norm_weight,
                                       self.norm_bias, self.eps, self.channels, g.x1, g.y1, g.z0, g.z1, g.cell,
                                       g.rows, g.cols, img)
        if status:
            raise MemoryError("the compiled point stage found no memory")
        return img


class HistogramStage:
    """The histogram encoder's point stage: points below / above a height per cell, capped and scaled."""

    def __init__(self, cfg: ModelConfig):
        self.grid = Grid(cfg)
        self.split_z = cfg.histogram_split_z_m
        self.max_count = cfg.histogram_max_count

    def __call__(self, points: np.ndarray) -> np.ndarray:
        g = self.grid
        p, _r, _c, flat = g.cells(np.asarray(points, f32))
        cells = g.rows * g.cols
        above = (p[:, 2] > f32(self.split_z)).astype(np.int64)
        h = np.bincount(above * cells + flat, minlength=2 * cells).astype(f32)
        return (np.minimum(h, f32(self.max_count)) / f32(self.max_count)).reshape(1, 2, g.rows, g.cols)


def point_stage(cfg: ModelConfig, weights: dict[str, np.ndarray] | None):
    """The numpy point stage of a model of ``cfg`` (``weights``: ``weights_of``, PointPillars only)."""
    if cfg.lidar_encoder == "pointpillars":
        return PillarStage(cfg, weights or {})
    return HistogramStage(cfg)


def weights_of(model) -> dict[str, np.ndarray]:
    """The point stage's weights of a ``PlannerNet`` (none for the histogram encoder)."""
    lidar = model.lidar
    if not hasattr(lidar, "pointnet"):
        return {}
    linear, norm = lidar.pointnet[0], lidar.pointnet[1]
    return {"pointnet.0.weight": linear.weight.detach().cpu().numpy().copy(),
            "pointnet.1.weight": norm.weight.detach().cpu().numpy().copy(),
            "pointnet.1.bias": norm.bias.detach().cpu().numpy().copy(),
            "pointnet.1.eps": np.float64(norm.eps)}
