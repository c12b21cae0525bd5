"""The planner network of section III-A (DETR / InterFuser-like), in torch:

1. camera backbone: a small ResNet-style CNN, trained from scratch (no
   pretrained weights can be downloaded here), shared by the three cameras,
   features at 1/8 of the image resolution;
2. lidar: PointPillars (0.25 m pillars, a simplified PointNet, scatter to a
   pseudo-image of 8 l_y x 4 l_x cells, a 3-layer CNN down to l_y x l_x / 2),
   or the 2-D histogram encoder of the ablation (``ModelConfig.lidar_encoder``);
3. tokens: each modality's feature map flattened, plus a modality-type
   embedding (ViLT) and a 2-D sinusoidal positional encoding, plus one ego
   token (speed and goal point);
4. a transformer encoder over all tokens;
5. a transformer decoder whose queries are the BEV queries (read from the
   lidar grid at the 20 x 20 map cells), one traffic query and the waypoint
   queries;
6. heads: a GRU that emits the waypoints autoregressively conditioned on the
   goal point, the 20 x 20 x 7 BEV map, a 2-layer MLP for the red light and
   the stop sign, and the junction probability.

Input batch (``make_batch``): ``cameras`` (B, 3, H, W, 3) uint8 in
``collect.CAMERA_ORDER``, ``points`` (P, 4) float32 (ego frame), ``points_batch``
(P,) int64 sample index of each point, ``speed`` (B,) [m/s], ``target_point``
(B, 2) ego frame [m]."""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from ..core.planner_output import (BEV_CELL_M, BEV_CELLS_X, BEV_CELLS_Y, BEV_X_MIN_M, BEV_Y_MIN_M, PATH_COUNT,
                                   TARGET_SPEED_BINS_MPS, WAYPOINT_COUNT, BevChannel, PlannerOutput, decode_plan)
from .arrays import stack_samples, subsample_points  # noqa: F401 - subsample_points re-exported
from .points import Grid
from .settings import ModelConfig

BEV_RAW = 8
"""raw BEV head outputs per cell: logit, offset x, offset y, sin yaw, cos yaw, length, width, speed"""


class RawBev:
    """Indices of the raw BEV head output."""

    LOGIT, OFF_X, OFF_Y, SIN, COS, LENGTH, WIDTH, SPEED = range(BEV_RAW)


# ------------------------------------------------------------------ helpers
def sine_encoding_2d(rows: int, cols: int, dim: int) -> torch.Tensor:
    """(rows * cols, dim) sinusoidal encoding: half the channels for the row,
    half for the column (DETR)."""
    half = dim // 2
    freqs = torch.exp(-math.log(10000.0) * torch.arange(0, half, 2, dtype=torch.float32) / half)

    def enc(n: int) -> torch.Tensor:
        pos = torch.arange(n, dtype=torch.float32)[:, None] * freqs[None]
        return torch.cat([pos.sin(), pos.cos()], 1)  # (n, half)

    r, c = enc(rows), enc(cols)
    return torch.cat([r[:, None].expand(rows, cols, half), c[None].expand(rows, cols, half)], 2).reshape(-1, dim)


def _norm(ch: int) -> nn.Module:
    # batch norm: at inference it is one multiply-add per channel (group norm costs as much as the
    # convolutions of this small backbone on a CPU); training batches hold 32 frames x 3 cameras
    return nn.BatchNorm2d(ch)


class BasicBlock(nn.Module):
    """ResNet's basic block (two 3x3 convolutions and a shortcut)."""

    def __init__(self, cin: int, cout: int, stride: int = 1):
        super().__init__()
        self.conv1 = nn.Conv2d(cin, cout, 3, stride, 1, bias=False)
        self.n1 = _norm(cout)
        self.conv2 = nn.Conv2d(cout, cout, 3, 1, 1, bias=False)
        self.n2 = _norm(cout)
        self.short = (nn.Identity() if stride == 1 and cin == cout
                      else nn.Sequential(nn.Conv2d(cin, cout, 1, stride, bias=False), _norm(cout)))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = F.relu(self.n1(self.conv1(x)))
        return F.relu(self.n2(self.conv2(y)) + self.short(x))


# ------------------------------------------------------------------ cameras
class CameraBackbone(nn.Module):
    """(N, 3, H, W) float in [0, 1] -> (N, d_model, H/8 / pool, W/8 / pool)."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        c1, c2, c3 = cfg.camera_channels
        # ResNet's stem: a strided convolution and a max pool take the image to 1/4
        self.stem = nn.Sequential(nn.Conv2d(3, c1, 5, 2, 2, bias=False), _norm(c1), nn.ReLU(),
                                  nn.MaxPool2d(3, 2, 1))
        self.layer1 = BasicBlock(c1, c2, 1)  # 1/4
        self.layer2 = nn.Sequential(BasicBlock(c2, c3, 2), BasicBlock(c3, c3))  # 1/8
        self.proj = nn.Conv2d(c3, cfg.d_model, 1)
        self.pool = cfg.camera_token_pool

    def features(self, x: torch.Tensor) -> torch.Tensor:
        """The 1/8-resolution feature map (before token pooling)."""
        return self.layer2(self.layer1(self.stem(x)))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        f = self.proj(self.features(x))
        return F.avg_pool2d(f, self.pool) if self.pool > 1 else f


# ------------------------------------------------------------------ lidar
class LidarGrid(Grid):
    """The lidar crop [-l_y, 0, l_y, l_x] as an image: row 0 at x_max,
    column 0 at y_max (the layout of ``sensors.lidar_histogram``); the
    geometry is ``points.Grid``'s, the cells torch's."""

    def cells(self, points: torch.Tensor, batch: torch.Tensor, n: int):
        """Points inside the crop and their flat cell index b * rows * cols + r * cols + c."""
        p = points
        r = torch.floor((self.x1 - p[:, 0]) / self.cell).long()
        c = torch.floor((self.y1 - p[:, 1]) / self.cell).long()
        ok = (r >= 0) & (r < self.rows) & (c >= 0) & (c < self.cols) & (p[:, 2] >= self.z0) & (p[:, 2] < self.z1)
        r, c, p, b = r[ok], c[ok], p[ok], batch[ok]
        return p, r, c, (b * self.rows + r) * self.cols + c


def _lidar_cnn(cin: int, channels: Sequence[int]) -> nn.Sequential:
    layers: list[nn.Module] = []
    for cout in channels:  # 3 layers, each stride 2: 8 l_y -> l_y cells
        layers += [nn.Conv2d(cin, cout, 3, 2, 1, bias=False), _norm(cout), nn.ReLU()]
        cin = cout
    return nn.Sequential(*layers)


class PointPillars(nn.Module):
    """Points -> pillars of ``pillar_m`` -> simplified PointNet (per-point
    linear + norm + ReLU, max over the pillar) -> scatter to a pseudo-image
    (B, C, 8 l_y, 4 l_x) -> 3-layer CNN -> (B, d_model, l_y, l_x / 2)."""

    POINT_FEATURES = 9
    """x, y, z, intensity, offsets from the pillar's point mean (3), from its centre (2)"""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        self.grid = LidarGrid(cfg)
        c = cfg.pointnet_channels
        self.pointnet = nn.Sequential(nn.Linear(self.POINT_FEATURES, c, bias=False), nn.LayerNorm(c), nn.ReLU())
        self.cnn = _lidar_cnn(c, cfg.lidar_cnn_channels)
        self.proj = nn.Conv2d(cfg.lidar_cnn_channels[-1], cfg.d_model, 1)
        self.channels = c

    def pseudo_image(self, points: torch.Tensor, batch: torch.Tensor, n: int) -> torch.Tensor:
        g = self.grid
        p, r, c, flat = g.cells(points, batch, n)
        cells = n * g.rows * g.cols
        count = torch.bincount(flat, minlength=cells).clamp(min=1).to(p.dtype)
        mean = torch.zeros(cells, 3, dtype=p.dtype, device=p.device).index_add_(0, flat, p[:, :3])
        mean = mean[flat] / count[flat, None]
        cx = g.x1 - (r.to(p.dtype) + 0.5) * g.cell
        cy = g.y1 - (c.to(p.dtype) + 0.5) * g.cell
        feats = torch.cat([p[:, :3] / 10.0, p[:, 3:4], (p[:, :3] - mean) / g.cell,
                           torch.stack([p[:, 0] - cx, p[:, 1] - cy], 1) / g.cell], 1)
        h = self.pointnet(feats)
        img = torch.zeros(cells, self.channels, dtype=h.dtype, device=h.device)
        img = img.scatter_reduce(0, flat[:, None].expand(-1, self.channels), h, "amax", include_self=False)
        return img.view(n, g.rows, g.cols, self.channels).permute(0, 3, 1, 2)

    def points_to_image(self, points: torch.Tensor, batch: torch.Tensor, n: int) -> torch.Tensor:
        """The point stage: (B, C, rows, cols) pseudo-image."""
        return self.pseudo_image(points, batch, n)

    def encode(self, image: torch.Tensor) -> torch.Tensor:
        """The dense stage: pseudo-image -> (B, d_model, l_y, l_x / 2)."""
        return self.proj(self.cnn(image))

    def forward(self, points: torch.Tensor, batch: torch.Tensor, n: int) -> torch.Tensor:
        return self.encode(self.points_to_image(points, batch, n))


class HistogramLidar(nn.Module):
    """The ablation: a 2-D histogram (points below / above a height per cell,
    as ``sensors.lidar_histogram``) -> the same 3-layer CNN."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        self.grid = LidarGrid(cfg)
        self.split_z = cfg.histogram_split_z_m
        self.max_count = cfg.histogram_max_count
        self.cnn = _lidar_cnn(2, cfg.lidar_cnn_channels)
        self.proj = nn.Conv2d(cfg.lidar_cnn_channels[-1], cfg.d_model, 1)

    def histogram(self, points: torch.Tensor, batch: torch.Tensor, n: int) -> torch.Tensor:
        g = self.grid
        p, _r, _c, flat = g.cells(points, batch, n)
        above = (p[:, 2] > self.split_z).long()
        b = flat // (g.rows * g.cols)
        idx = (b * 2 + above) * (g.rows * g.cols) + flat % (g.rows * g.cols)
        h = torch.bincount(idx, minlength=n * 2 * g.rows * g.cols).to(points.dtype)
        return (h.clamp(max=self.max_count) / self.max_count).view(n, 2, g.rows, g.cols)

    def points_to_image(self, points: torch.Tensor, batch: torch.Tensor, n: int) -> torch.Tensor:
        """The point stage: (B, 2, rows, cols) histogram."""
        return self.histogram(points, batch, n)

    def encode(self, image: torch.Tensor) -> torch.Tensor:
        """The dense stage: histogram -> (B, d_model, l_y, l_x / 2)."""
        return self.proj(self.cnn(image))

    def forward(self, points: torch.Tensor, batch: torch.Tensor, n: int) -> torch.Tensor:
        return self.encode(self.points_to_image(points, batch, n))


# ------------------------------------------------------------------ transformer
class Attention(nn.Module):
    """Multi-head attention on ``F.scaled_dot_product_attention`` (the fused
    kernel also for cross-attention, which ``nn.MultiheadAttention`` runs as
    separate matrix products and a softmax on the CPU)."""

    def __init__(self, d: int, heads: int, dropout: float):
        super().__init__()
        if d % heads:
            raise ValueError(f"d_model {d} is not a multiple of heads {heads}")
        self.heads, self.dropout = heads, dropout
        self.q = nn.Linear(d, d)
        self.kv = nn.Linear(d, 2 * d)
        self.out = nn.Linear(d, d)

    def forward(self, x: torch.Tensor, mem: torch.Tensor) -> torch.Tensor:
        n, lq, d = x.shape
        h = self.heads
        q = self.q(x).view(n, lq, h, d // h).transpose(1, 2)
        k, v = self.kv(mem).view(n, mem.shape[1], 2, h, d // h).permute(2, 0, 3, 1, 4)
        y = F.scaled_dot_product_attention(q, k, v, dropout_p=self.dropout if self.training else 0.0)
        return self.out(y.transpose(1, 2).reshape(n, lq, d))


class DecoderLayer(nn.Module):
    """A pre-norm transformer decoder layer (DETR): self-attention over the
    queries, cross-attention to the encoder's memory, a feed-forward block."""

    def __init__(self, d: int, heads: int, ff: int, dropout: float):
        super().__init__()
        self.self_attn, self.cross_attn = Attention(d, heads, dropout), Attention(d, heads, dropout)
        self.n1, self.n2, self.n3 = nn.LayerNorm(d), nn.LayerNorm(d), nn.LayerNorm(d)
        self.ff = nn.Sequential(nn.Linear(d, ff), nn.ReLU(), nn.Dropout(dropout), nn.Linear(ff, d))

    def forward(self, x: torch.Tensor, mem: torch.Tensor) -> torch.Tensor:
        y = self.n1(x)
        x = x + self.self_attn(y, y)
        x = x + self.cross_attn(self.n2(x), mem)
        return x + self.ff(self.n3(x))


class EncoderLayer(nn.Module):
    """A pre-norm transformer encoder layer: self-attention, feed-forward."""

    def __init__(self, d: int, heads: int, ff: int, dropout: float):
        super().__init__()
        self.attn = Attention(d, heads, dropout)
        self.n1, self.n2 = nn.LayerNorm(d), nn.LayerNorm(d)
        self.ff = nn.Sequential(nn.Linear(d, ff), nn.ReLU(), nn.Dropout(dropout), nn.Linear(ff, d))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self.n1(x)
        x = x + self.attn(y, y)
        return x + self.ff(self.n2(x))


class Encoder(nn.Module):
    def __init__(self, d: int, heads: int, ff: int, layers: int, dropout: float):
        super().__init__()
        self.layers = nn.ModuleList(EncoderLayer(d, heads, ff, dropout) for _ in range(layers))

    def forward(self, tokens: torch.Tensor) -> torch.Tensor:
        for layer in self.layers:
            tokens = layer(tokens)
        return tokens


class Decoder(nn.Module):
    def __init__(self, d: int, heads: int, ff: int, layers: int, dropout: float):
        super().__init__()
        self.layers = nn.ModuleList(DecoderLayer(d, heads, ff, dropout) for _ in range(layers))
        self.norm = nn.LayerNorm(d)

    def forward(self, queries: torch.Tensor, memory: torch.Tensor) -> torch.Tensor:
        for layer in self.layers:
            queries = layer(queries, memory)
        return self.norm(queries)


# ------------------------------------------------------------------ heads
class WaypointGru(nn.Module):
    """A single-layer GRU that emits the waypoints one after the other: step
    k reads the k-th waypoint query, the previous waypoint, the goal point and
    the measured speed, and adds a displacement (InterFuser's generator; the
    speed input makes the first waypoints' spacing easy to learn)."""

    def __init__(self, d_model: int, hidden: int):
        super().__init__()
        self.init = nn.Linear(3, hidden)
        self.cell = nn.GRUCell(d_model + 5, hidden)
        self.out = nn.Linear(hidden, 2)

    def forward(self, queries: torch.Tensor, goal: torch.Tensor, speed: torch.Tensor | None = None) -> torch.Tensor:
        goal_n = goal / 20.0  # the goal point is ~20 m ahead
        if speed is None:
            speed = torch.zeros(queries.shape[0], dtype=queries.dtype, device=queries.device)
        cond = torch.cat([goal_n, speed[:, None] / 10.0], 1)
        h = torch.tanh(self.init(cond))
        x = torch.zeros(queries.shape[0], 2, dtype=queries.dtype, device=queries.device)
        out = []
        for k in range(queries.shape[1]):
            h = self.cell(torch.cat([queries[:, k], x / 20.0, cond], 1), h)
            x = x + self.out(h)
            out.append(x)
        return torch.stack(out, 1)


def bev_cell_centres() -> tuple[np.ndarray, np.ndarray]:
    """Ego x, y [m] of the 20 x 20 BEV map cells (row i along x, column j along y)."""
    i, j = np.meshgrid(np.arange(BEV_CELLS_X), np.arange(BEV_CELLS_Y), indexing="ij")
    return BEV_X_MIN_M + (i + 0.5) * BEV_CELL_M, BEV_Y_MIN_M + (j + 0.5) * BEV_CELL_M


# ------------------------------------------------------------------ the model
class PlannerNet(nn.Module):
    """Three cameras + lidar (+ speed, goal point) -> waypoints, BEV map,
    P(red light), P(stop sign), P(junction). ``forward`` returns raw outputs
    (dict), ``planner_outputs`` the decoded ``PlannerOutput`` per sample."""

    N_TYPES = 5
    """modality types: front, left, right camera, lidar, ego"""
    LIDAR_TYPE, EGO_TYPE = 3, 4

    def __init__(self, cfg: ModelConfig | None = None):
        super().__init__()
        self.cfg = cfg = cfg or ModelConfig()
        d = cfg.d_model
        self.camera = CameraBackbone(cfg)
        self.lidar = PointPillars(cfg) if cfg.lidar_encoder == "pointpillars" else HistogramLidar(cfg)
        self.type_embed = nn.Embedding(self.N_TYPES, d)
        self.ego = nn.Sequential(nn.Linear(3, d), nn.ReLU(), nn.Linear(d, d))
        self.encoder = Encoder(d, cfg.heads, cfg.ff_dim, cfg.encoder_layers, cfg.dropout)
        self.decoder = Decoder(d, cfg.heads, cfg.ff_dim, cfg.decoder_layers, cfg.dropout)
        blk = self.bev_block = cfg.bev_query_block
        self.bev_rows, self.bev_cols = BEV_CELLS_X // blk, BEV_CELLS_Y // blk
        self.bev_query = nn.Parameter(torch.zeros(self.bev_rows * self.bev_cols, d))
        self.traffic_query = nn.Parameter(torch.randn(1, d) * 0.02)
        self.waypoint_query = nn.Parameter(torch.randn(WAYPOINT_COUNT, d) * 0.02)
        # each BEV query predicts a block of bev_query_block x bev_query_block map cells
        self.bev_head = nn.Sequential(nn.Linear(d, d), nn.ReLU(), nn.Linear(d, blk * blk * BEV_RAW))
        self.traffic_head = nn.Sequential(nn.Linear(d, d), nn.ReLU(), nn.Linear(d, 2))  # red light, stop sign
        self.junction_head = nn.Linear(d, 1)
        self.waypoints = WaypointGru(d, cfg.gru_hidden)
        # the path head reads the same decoded waypoint queries (no extra decoder cost): one point per query
        assert PATH_COUNT == WAYPOINT_COUNT
        self.path = WaypointGru(d, cfg.gru_hidden) if cfg.path_head else None
        # the target-speed head (TransFuser++): one more decoder query, an MLP to the speed classes
        self.speed_query = nn.Parameter(torch.randn(1, d) * 0.02) if cfg.speed_head else None
        self.speed_head = (nn.Sequential(nn.Linear(d, d), nn.ReLU(), nn.Linear(d, len(TARGET_SPEED_BINS_MPS)))
                           if cfg.speed_head else None)
        # the BEV queries read the lidar grid at the map's cells (grid_sample coordinates)
        g = LidarGrid(cfg)
        bx, by = bev_cell_centres()
        u = (g.y1 - by) / (g.y1 - g.y0) * 2.0 - 1.0  # columns run from y_max
        v = (g.x1 - bx) / (g.x1 - g.x0) * 2.0 - 1.0  # rows run from x_max
        self.register_buffer("bev_grid", torch.tensor(np.stack([u, v], -1), dtype=torch.float32)[None], False)
        self.register_buffer("bev_pos", sine_encoding_2d(self.bev_rows, self.bev_cols, d), False)
        with torch.no_grad():  # objects are rare: start the map at P ~ 1 %
            self.bev_head[-1].bias.view(blk * blk, BEV_RAW)[:, RawBev.LOGIT] = -4.6
        self._pos_cache: dict[tuple[int, int], torch.Tensor] = {}

    def _pos(self, rows: int, cols: int, ref: torch.Tensor) -> torch.Tensor:
        key = (rows, cols)
        if key not in self._pos_cache:
            self._pos_cache[key] = sine_encoding_2d(rows, cols, self.cfg.d_model)
        return self._pos_cache[key].to(ref.device, ref.dtype)

    def _tokens(self, fmap: torch.Tensor, type_id: int) -> torch.Tensor:
        n, d, h, w = fmap.shape
        t = fmap.flatten(2).transpose(1, 2)
        return t + self._pos(h, w, t)[None] + self.type_embed.weight[type_id]

    def forward(self, batch: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        n = batch["cameras"].shape[0]
        image = self.lidar.points_to_image(batch["points"].float(), batch["points_batch"], n)
        return self.dense(batch["cameras"], image, batch["speed"], batch["target_point"])

    def dense(self, cams: torch.Tensor, lidar_image: torch.Tensor, speed: torch.Tensor,
              target_point: torch.Tensor) -> dict[str, torch.Tensor]:
        """Everything after the lidar's point stage (``lidar.points_to_image``):
        the part with fixed input shapes, which ``model.runtime`` exports to ONNX."""
        n, k = cams.shape[:2]
        x = cams.permute(0, 1, 4, 2, 3).float() / 255.0 - 0.5  # (n, k, 3, H, W)
        down = self.cfg.side_camera_downsample
        if down > 1 and k == 3:
            # the front camera at full resolution; the side cameras pooled and placed side by side
            # in one image (one backbone pass instead of two), their feature maps split again
            front = self.camera(x[:, 0])
            sides = F.avg_pool2d(x[:, 1:].reshape(n * 2, *x.shape[2:]), down).view(n, 2, 3, -1, x.shape[4] // down)
            sides = self.camera(torch.cat([sides[:, 0], sides[:, 1]], 3))
            half = sides.shape[3] // 2
            cam_f = [front, sides[..., :half], sides[..., half:]]
        else:
            f = self.camera(x.reshape(n * k, *x.shape[2:]))
            f = f.view(n, k, *f.shape[1:])
            cam_f = [f[:, i] for i in range(k)]
        lidar_f = self.lidar.encode(lidar_image)
        speed = speed.float() if self.cfg.speed_input else torch.zeros_like(speed.float())
        ego_in = torch.cat([speed[:, None] / 10.0, target_point.float() / 20.0], 1)
        tokens = [self._tokens(cam_f[i], i) for i in range(k)]
        tokens.append(self._tokens(lidar_f, self.LIDAR_TYPE))
        tokens.append((self.ego(ego_in) + self.type_embed.weight[self.EGO_TYPE])[:, None])
        memory = self.encoder(torch.cat(tokens, 1))
        bev_q = F.grid_sample(lidar_f, self.bev_grid.expand(n, -1, -1, -1), align_corners=False)
        if self.bev_block > 1:  # one query per block of cells: the mean of its cells' features
            bev_q = F.avg_pool2d(bev_q, self.bev_block)
        bev_q = bev_q.flatten(2).transpose(1, 2) + self.bev_query + self.bev_pos
        nb = bev_q.shape[1]
        q = [bev_q, self.traffic_query.expand(n, -1, -1), self.waypoint_query.expand(n, -1, -1)]
        if self.speed_query is not None:
            q.append(self.speed_query.expand(n, -1, -1))
        out = self.decoder(torch.cat(q, 1), memory)
        bev, traffic, wq = out[:, :nb], out[:, nb], out[:, nb + 1:nb + 1 + WAYPOINT_COUNT]
        blk = self.bev_block
        bev_raw = (self.bev_head(bev).view(n, self.bev_rows, self.bev_cols, blk, blk, BEV_RAW)
                   .permute(0, 1, 3, 2, 4, 5).reshape(n, BEV_CELLS_X, BEV_CELLS_Y, BEV_RAW))
        tl = self.traffic_head(traffic)
        extra = {} if self.path is None else {"path": self.path(wq, target_point.float())}
        if self.speed_head is not None:
            extra["speed_logits"] = self.speed_head(out[:, -1])
        return {
            **extra,
            "waypoints": self.waypoints(wq, target_point.float(), speed),
            "bev_logit": bev_raw[..., RawBev.LOGIT],
            "bev_reg": bev_regression(bev_raw),
            "red_light_logit": tl[:, 0],
            "stop_sign_logit": tl[:, 1],
            "junction_logit": self.junction_head(traffic)[:, 0],
        }

    @torch.no_grad()
    def planner_outputs(self, batch: dict[str, torch.Tensor]) -> list[PlannerOutput]:
        return decode_outputs(self(batch))


def bev_regression(raw: torch.Tensor) -> torch.Tensor:
    """Raw head output -> (..., 7) regression targets: offset x, y in half a
    cell, sin and cos of the yaw, length and width (positive), speed."""
    half = 0.5 * BEV_CELL_M
    return torch.stack([half * torch.tanh(raw[..., RawBev.OFF_X]), half * torch.tanh(raw[..., RawBev.OFF_Y]),
                        raw[..., RawBev.SIN], raw[..., RawBev.COS], F.softplus(raw[..., RawBev.LENGTH]),
                        F.softplus(raw[..., RawBev.WIDTH]), raw[..., RawBev.SPEED]], -1)


def bev_map(logit: torch.Tensor, reg: torch.Tensor) -> torch.Tensor:
    """(..., 20, 20) logits and (..., 20, 20, 7) regression -> the planner's
    (..., 20, 20, 7) map (channels ``BevChannel``)."""
    out = torch.zeros(*logit.shape, 7, dtype=reg.dtype, device=reg.device)
    out[..., BevChannel.PROB] = torch.sigmoid(logit)
    out[..., BevChannel.OFFSET_X] = reg[..., 0]
    out[..., BevChannel.OFFSET_Y] = reg[..., 1]
    out[..., BevChannel.YAW] = torch.atan2(reg[..., 2], reg[..., 3])
    out[..., BevChannel.LENGTH] = reg[..., 4]
    out[..., BevChannel.WIDTH] = reg[..., 5]
    out[..., BevChannel.SPEED] = reg[..., 6]
    return out


def decode_outputs(pred: dict[str, torch.Tensor]) -> list[PlannerOutput]:
    """Raw outputs -> one ``PlannerOutput`` (ego frame) per sample."""
    bev = bev_map(pred["bev_logit"], pred["bev_reg"]).float().cpu().numpy()
    wp = pred["waypoints"].float().cpu().numpy() if "waypoints" in pred else None
    red = torch.sigmoid(pred["red_light_logit"]).float().cpu().numpy()
    stop = torch.sigmoid(pred["stop_sign_logit"]).float().cpu().numpy()
    junc = torch.sigmoid(pred["junction_logit"]).float().cpu().numpy()
    path = pred["path"].float().cpu().numpy() if "path" in pred else None
    speed = pred["speed_logits"].float().cpu().numpy() if "speed_logits" in pred else None
    return [decode_plan(None if wp is None else wp[i], None if path is None else path[i],
                        None if speed is None else speed[i], bev=bev[i], p_red_light=float(red[i]),
                        p_stop_sign=float(stop[i]), p_junction=float(junc[i]))
            for i in range(len(bev))]


# ------------------------------------------------------------------ batching
def make_batch(samples: Sequence[dict], max_points: int | None = None, rng: np.random.Generator | None = None,
               device: torch.device | str = "cpu") -> dict[str, torch.Tensor]:
    """Stack samples (``cameras`` (3, H, W, 3) uint8, ``lidar`` (N, 4),
    ``speed_mps``, ``target_point_m`` (2,)) into the network's input batch
    (``arrays.stack_samples`` as tensors)."""
    return {k: torch.from_numpy(v).to(device) for k, v in stack_samples(samples, max_points, rng).items()}


def parameter_count(model: nn.Module) -> int:
    return sum(p.numel() for p in model.parameters())
