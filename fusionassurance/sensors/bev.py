"""The ego-centred BEV raster (layers ``BevLayer``) and the lidar histogram.

Raster layout (image convention, forward up): row 0 is the front edge
(ego x = x_max), column 0 the left edge (ego y = y_max); the cell of row i,
column j has its centre at x = x_max - (i + .5) cell, y = y_max - (j + .5) cell.
``ego_to_bev_px`` / ``bev_px_to_ego`` convert."""

from __future__ import annotations

import math
from enum import IntEnum
from typing import TYPE_CHECKING

import cv2
import numpy as np

from ..world.observation import BICYCLE, PEDESTRIAN, STATIC, VEHICLE
from .settings import BevConfig
from .scene import Ground, Prisms, StaticScene

if TYPE_CHECKING:  # pragma: no cover
    from ..world.observation import Observation


class BevLayer(IntEnum):
    """Layers of the BEV raster (uint8 0/1 each)."""

    DRIVABLE = 0
    SIDEWALK = 1
    LANE_LINE = 2
    STOP_LINE = 3
    CROSSING = 4
    ROUTE = 5
    VEHICLE = 6
    BICYCLE = 7
    PEDESTRIAN = 8
    STATIC = 9
    EGO = 10
    LIGHT_RED = 11
    """stop lines of lanes whose signal shows red (or red-yellow)"""
    LIGHT_YELLOW = 12
    LIGHT_GREEN = 13


BEV_LAYERS = len(BevLayer)
_CLASS_LAYER = {VEHICLE: BevLayer.VEHICLE, BICYCLE: BevLayer.BICYCLE, PEDESTRIAN: BevLayer.PEDESTRIAN,
                STATIC: BevLayer.STATIC}
_GROUND_LAYERS = ((BevLayer.DRIVABLE, Ground.DRIVABLE), (BevLayer.SIDEWALK, Ground.SIDEWALK | Ground.KERB),
                  (BevLayer.LANE_LINE, Ground.LANE_WHITE | Ground.LANE_YELLOW), (BevLayer.STOP_LINE, Ground.STOP_LINE),
                  (BevLayer.CROSSING, Ground.CROSSING))

_GROUND_LUTS = [(layer, ((np.arange(256) & int(bits)) != 0).astype(np.uint8)) for layer, bits in _GROUND_LAYERS]

LAYER_RGB = [
    (BevLayer.DRIVABLE, (70, 70, 75)), (BevLayer.SIDEWALK, (150, 145, 135)), (BevLayer.CROSSING, (200, 200, 200)),
    (BevLayer.LANE_LINE, (235, 235, 235)), (BevLayer.STOP_LINE, (255, 255, 255)), (BevLayer.ROUTE, (60, 140, 60)),
    (BevLayer.LIGHT_GREEN, (40, 230, 90)), (BevLayer.LIGHT_YELLOW, (255, 200, 0)), (BevLayer.LIGHT_RED, (255, 30, 30)),
    (BevLayer.STATIC, (235, 215, 40)), (BevLayer.VEHICLE, (50, 110, 255)), (BevLayer.BICYCLE, (245, 140, 20)),
    (BevLayer.PEDESTRIAN, (225, 40, 200)), (BevLayer.EGO, (220, 30, 30)),
]
"""colours for ``bev_rgb``, painted in this order"""


def bev_shape(cfg: BevConfig) -> tuple[int, int]:
    """(rows, columns) of the raster."""
    return int(round((cfg.x_max_m - cfg.x_min_m) / cfg.cell_m)), int(round((cfg.y_max_m - cfg.y_min_m) / cfg.cell_m))


def ego_to_bev_px(cfg: BevConfig, xy_ego: np.ndarray) -> np.ndarray:
    """(N, 2) ego (x, y) -> continuous (col, row), pixel centres at integers."""
    p = np.asarray(xy_ego, np.float64).reshape(-1, 2)
    return np.stack([(cfg.y_max_m - p[:, 1]) / cfg.cell_m - 0.5, (cfg.x_max_m - p[:, 0]) / cfg.cell_m - 0.5], 1)


def bev_px_to_ego(cfg: BevConfig, col_row: np.ndarray) -> np.ndarray:
    """(N, 2) (col, row) -> ego (x, y) of the pixel centres."""
    p = np.asarray(col_row, np.float64).reshape(-1, 2)
    return np.stack([cfg.x_max_m - (p[:, 1] + 0.5) * cfg.cell_m, cfg.y_max_m - (p[:, 0] + 0.5) * cfg.cell_m], 1)


class BevRenderer:
    def __init__(self, cfg: BevConfig = BevConfig()):
        self.cfg = cfg
        self.shape = bev_shape(cfg)
        c = cfg.cell_m
        # bev pixel (col, row, 1) -> ego (x, y, 1)
        self._px_to_ego = np.array([[0.0, -c, cfg.x_max_m - 0.5 * c], [-c, 0.0, cfg.y_max_m - 0.5 * c], [0, 0, 1.0]])

    def _to_px(self, ego_pose, pts_map: np.ndarray) -> np.ndarray:
        x, y, yaw = ego_pose
        c, s = math.cos(yaw), math.sin(yaw)
        d = np.asarray(pts_map, np.float64).reshape(-1, 2) - (x, y)
        ex, ey = c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]
        cfg = self.cfg
        return np.stack([(cfg.y_max_m - ey) / cfg.cell_m - 0.5, (cfg.x_max_m - ex) / cfg.cell_m - 0.5], 1)

    def render(self, scene: StaticScene, obs: "Observation", actors: Prisms, actor_cls: list[str],
               head_states: np.ndarray | None) -> np.ndarray:
        """(BEV_LAYERS, rows, cols) uint8 0/1."""
        e = obs.ego
        rows, cols = self.shape
        out = np.zeros((BEV_LAYERS, rows, cols), np.uint8)
        # static layers: one nearest-neighbour warp of the ground labels
        win = scene.window_at(e.x, e.y)
        c, s = math.cos(e.yaw), math.sin(e.yaw)
        ego_to_map = np.array([[c, -s, e.x], [s, c, e.y], [0.0, 0.0, 1.0]])
        M = (win.world_to_px() @ ego_to_map @ self._px_to_ego)[:2]
        lab = cv2.warpAffine(win.labels, M, (cols, rows), flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP,
                             borderMode=cv2.BORDER_CONSTANT, borderValue=0)
        for layer, lut in _GROUND_LUTS:
            out[layer] = cv2.LUT(lab, lut)
        pose = (e.x, e.y, e.yaw)
        sh = 16
        # route ahead
        if obs.route_ahead is not None and len(obs.route_ahead) > 1:
            px = np.round(self._to_px(pose, obs.route_ahead[:80]) * sh).astype(np.int32)
            cv2.polylines(out[BevLayer.ROUTE], [px], False, 1, max(1, int(round(1.2 / self.cfg.cell_m))), cv2.LINE_8, 4)
        # actors and the ego
        if len(actors):
            # OpenCV fills every cell a polygon touches: shrink by half a cell each side so the
            # filled area matches the box (cells whose centre lies inside it)
            half = 0.5 * self.cfg.cell_m
            shrunk = Prisms(actors.cx, actors.cy, actors.yaw, np.maximum(actors.hl - half, 0.02),
                            np.maximum(actors.hw - half, 0.02), actors.z0, actors.z1, actors.mat, actors.kind,
                            actors.rgb, actors.ref)
            px = np.round(self._to_px(pose, shrunk.corners_xy().reshape(-1, 2)) * sh).astype(np.int32).reshape(-1, 4, 2)
            inside = (px[..., 0].max(1) >= 0) & (px[..., 0].min(1) < cols * sh) \
                & (px[..., 1].max(1) >= 0) & (px[..., 1].min(1) < rows * sh)
            for k in np.flatnonzero(inside).tolist():
                cv2.fillConvexPoly(out[_CLASS_LAYER.get(actor_cls[k], BevLayer.STATIC)], px[k], 1, cv2.LINE_8, 4)
        ce, se = math.cos(e.yaw), math.sin(e.yaw)
        hl, hw = e.length / 2.0, e.width / 2.0
        local = np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]])
        ego_box = local @ np.array([[ce, se], [-se, ce]]) + (e.cx, e.cy)
        cv2.fillConvexPoly(out[BevLayer.EGO], np.round(self._to_px(pose, ego_box) * sh).astype(np.int32), 1, cv2.LINE_8, 4)
        # signal states on the stop lines they control
        sig = scene.signals
        if head_states is not None and len(sig.tls_id):
            near = np.nonzero((np.hypot(sig.xyz[:, 0] - e.x, sig.xyz[:, 1] - e.y) < 50.0) & head_states.any(1))[0]
            if len(near):
                lines = np.round(self._to_px(pose, sig.stop_line[near].reshape(-1, 2)) * sh).astype(np.int32).reshape(-1, 2, 2)
                thick = max(1, int(round(0.8 / self.cfg.cell_m)))
                for k, i in enumerate(near.tolist()):
                    red, yellow, green = head_states[i]
                    layer = BevLayer.LIGHT_RED if red else BevLayer.LIGHT_YELLOW if yellow else BevLayer.LIGHT_GREEN
                    cv2.polylines(out[layer], [lines[k]], False, 1, thick, cv2.LINE_8, 4)
        return out


def bev_rgb(bev: np.ndarray, scale: int = 1) -> np.ndarray:
    """A colour picture (rows, cols, 3) RGB of a BEV raster."""
    img = np.full(bev.shape[1:] + (3,), (70, 100, 60), np.uint8)
    for layer, rgb in LAYER_RGB:
        img[bev[layer] > 0] = rgb
    if scale > 1:
        img = cv2.resize(img, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
    return img


def lidar_histogram(points: np.ndarray, x_range_m: tuple[float, float] = (0.0, 28.0),
                    y_range_m: tuple[float, float] = (-14.0, 14.0), cell_m: float = 0.25,
                    split_z_m: float = 0.3, max_count: float = 5.0) -> np.ndarray:
    """The histogram lidar variant (TransFuser style): (2, rows, cols) float32
    counts of points below / above ``split_z_m`` per cell, clipped at
    ``max_count`` and scaled to [0, 1]; same image layout as the BEV raster
    (row 0 at x_max, column 0 at y_max). The paper's range [-l_y, 0, l_y, l_x]
    with l_x = 28, l_y = 14 gives 112 x 112 cells of 0.25 m."""
    rows = int(round((x_range_m[1] - x_range_m[0]) / cell_m))
    cols = int(round((y_range_m[1] - y_range_m[0]) / cell_m))
    p = np.asarray(points, np.float32)
    r = np.floor((x_range_m[1] - p[:, 0]) / cell_m).astype(np.int64)
    c = np.floor((y_range_m[1] - p[:, 1]) / cell_m).astype(np.int64)
    ok = (r >= 0) & (r < rows) & (c >= 0) & (c < cols)
    above = (p[:, 2] > split_z_m).astype(np.int64)
    flat = (above[ok] * rows + r[ok]) * cols + c[ok]
    h = np.bincount(flat, minlength=2 * rows * cols).reshape(2, rows, cols).astype(np.float32)
    return np.minimum(h, max_count) / max_count
