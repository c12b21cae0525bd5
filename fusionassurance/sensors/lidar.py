"""A spinning lidar cast against the scene, vectorised in numpy.

Every ray is a (beam, azimuth) pair. The scene is 2.5-D: oriented boxes
extruded between two heights (actors, the ego's own body, buildings, poles,
signal heads) over a ground plane whose label raster says where the road,
markings and raised sidewalks (kerb height) are.

1. cull: boxes within range (static ones from the scene's grid index);
2. each box covers a span of azimuth columns: one (box, column) pair each,
   intersected in 2-D with the slab method -> entry / exit distance;
3. the beams whose 3-D ray meets the box's (distance x height) rectangle
   form a contiguous index range (beams are sorted by elevation): one
   (box, column, beam) entry each, with its hit distance (face or roof);
4. the ground: each downward beam meets the kerb-height plane or the road;
5. nearest hit wins per ray (one ``np.minimum.at`` on packed
   distance | material keys), then range, intensity and weather effects.

Points: (x, y, z, intensity) in the ego frame (origin at the centre of mass,
x forward, y left), z up from the road surface [m]."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import cv2
import numpy as np

from .settings import LidarConfig
from .presets import WeatherPreset
from .scene import GROUND_MATERIAL, RAISED, REFLECTIVITY, SIDEWALK_HEIGHT_M, Material, Prisms, StaticScene

if TYPE_CHECKING:  # pragma: no cover
    from ..world.observation import EgoState

_MM = 1000.0
_MAT_BITS = 5
_NO_HIT = np.iinfo(np.int64).max


class Lidar:
    """Casts ``cfg.beams x cfg.azimuth_steps`` rays per frame."""

    def __init__(self, cfg: LidarConfig = LidarConfig()):
        if cfg.fov_up_deg <= cfg.fov_down_deg and cfg.beams > 1:
            raise ValueError("lidar fov_up_deg must exceed fov_down_deg")
        self.cfg = cfg
        self.elevation = np.radians(np.linspace(cfg.fov_down_deg, cfg.fov_up_deg, cfg.beams))
        self.tan = np.tan(self.elevation)
        a = cfg.azimuth_steps
        self.d_az = 2.0 * math.pi / a
        self.azimuth = -math.pi + (np.arange(a) + 0.5) * self.d_az
        """sensor-frame azimuth of each column [rad], ccw from forward"""
        self._cos_az, self._sin_az = np.cos(self.azimuth), np.sin(self.azimuth)
        h = cfg.z_m
        down = self.tan < -1e-6
        self._d_road = np.where(down, -h / np.where(down, self.tan, -1.0), np.inf)
        raised = self.tan < -1e-6
        self._d_kerb = np.where(raised & (h > SIDEWALK_HEIGHT_M),
                                (SIDEWALK_HEIGHT_M - h) / np.where(raised, self.tan, -1.0), np.inf)
        self._cos_el = np.cos(self.elevation)
        self._descends_i = (self.tan < 0.0).astype(np.int32)
        self._inv_tan32 = None
        with np.errstate(divide="ignore"):
            self._inv_tan32 = np.where(self.tan == 0.0, np.inf, 1.0 / self.tan).astype(np.float32)
        graze = 0.25 + 0.75 * np.sqrt(np.abs(np.sin(self.elevation)))  # ground returns weaken at grazing incidence
        grid = lambda v: np.repeat(np.asarray(v, np.float32), a)
        self._graze_m1 = grid(graze - 1.0)
        self._inv_cos_el = grid(1.0 / self._cos_el)
        self._cos_el_flat = grid(self._cos_el)
        self._tan_flat = grid(self.tan)
        self._cos_az_flat = np.tile(self._cos_az.astype(np.float32), cfg.beams)
        self._sin_az_flat = np.tile(self._sin_az.astype(np.float32), cfg.beams)
        self._ground_cache: dict = {}
        self._lut_cache: dict = {}
        self._bounds_cache: dict = {}

    # --------------------------------------------------------- pose
    def pose(self, ego: "EgoState") -> tuple[float, float, float]:
        """Sensor position (map) and yaw."""
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        return ego.x + c * self.cfg.x_m - s * self.cfg.y_m, ego.y + s * self.cfg.x_m + c * self.cfg.y_m, ego.yaw

    # --------------------------------------------------------- rays
    def _box_entries(self, p: Prisms, sx: float, sy: float, yaw: float):
        """(ray index, packed key) for every ray that meets a box."""
        A = self.cfg.azimuth_steps
        h = self.cfg.z_m
        if not len(p):
            return np.zeros(0, np.int64), np.zeros(0, np.int64)
        # 2. azimuth span of each box
        cor = p.corners_xy() - (sx, sy)
        ang = np.arctan2(cor[..., 1], cor[..., 0])
        ac = np.arctan2(p.cy - sy, p.cx - sx)
        dl = (ang - ac[:, None] + math.pi) % (2 * math.pi) - math.pi
        c, s = np.cos(p.yaw), np.sin(p.yaw)
        ox = c * (sx - p.cx) + s * (sy - p.cy)  # sensor in each box's frame
        oy = -s * (sx - p.cx) + c * (sy - p.cy)
        inside = (np.abs(ox) <= p.hl) & (np.abs(oy) <= p.hw)
        lo = ac + dl.min(1) - yaw
        hi = ac + dl.max(1) - yaw
        k0 = np.ceil((lo + math.pi) / self.d_az - 0.5).astype(np.int64)
        k1 = np.floor((hi + math.pi) / self.d_az - 0.5).astype(np.int64)
        k0 = np.where(inside, 0, k0)
        k1 = np.where(inside, A - 1, k1)
        n = np.maximum(k1 - k0 + 1, 0)
        total = int(n.sum())
        if total == 0:
            return np.zeros(0, np.int64), np.zeros(0, np.int64)
        pi = np.repeat(np.arange(len(p)), n)
        start = np.repeat(np.cumsum(n) - n, n)
        col = (np.repeat(k0, n) + np.arange(total) - start) % A
        # slab intersection in each box's frame (column directions rotated, no trig per pair)
        dcx, dcy = np.cos(yaw + self.azimuth), np.sin(yaw + self.azimuth)
        cp, sp = c[pi], s[pi]
        dx, dy = dcx[col], dcy[col]
        with np.errstate(divide="ignore", invalid="ignore"):
            ix = 1.0 / (cp * dx + sp * dy)
            iy = 1.0 / (cp * dy - sp * dx)
            oxp, oyp, hl, hw = ox[pi], oy[pi], p.hl[pi], p.hw[pi]
            tx1, tx2 = (-hl - oxp) * ix, (hl - oxp) * ix
            ty1, ty2 = (-hw - oyp) * iy, (hw - oyp) * iy
        d_in = np.maximum(np.minimum(tx1, tx2), np.minimum(ty1, ty2))
        d_out = np.minimum(np.maximum(tx1, tx2), np.maximum(ty1, ty2))
        ok = np.nonzero(d_out > np.maximum(d_in, 0.0))[0]
        pi, col, d_in, d_out = pi[ok], col[ok], np.maximum(d_in[ok], 1e-3), d_out[ok]
        # 3. beams meeting the (d, z) rectangle: a contiguous range per pair (beams sorted by
        # elevation). Most hit the face at d_in (one key per pair); the rest enter through
        # the roof (descending) or the underside (ascending) at their own distance.
        z0, z1 = p.z0[pi] - h, p.z1[pi] - h
        with np.errstate(divide="ignore", invalid="ignore"):
            f_lo, f_hi = z0 / d_in, z1 / d_in
            t_lo = np.minimum(f_lo, z0 / d_out)
            t_hi = np.maximum(f_hi, z1 / d_out)
        tan = self.tan
        b0 = np.searchsorted(tan, t_lo, "left")
        b1 = np.searchsorted(tan, t_hi, "right")
        f0 = np.clip(np.searchsorted(tan, f_lo, "left"), b0, b1)
        f1 = np.clip(np.searchsorted(tan, f_hi, "right"), f0, b1)
        mat = p.mat.astype(np.int64)[pi]
        face_key = ((d_in * _MM + 0.5).astype(np.int64) << _MAT_BITS) | mat
        ray_face, key_face = _expand(f0, f1 - f0, col, face_key, A)
        # roof / underside beams: [b0, f0) and [f1, b1)
        starts = np.concatenate([b0, f1])
        counts = np.concatenate([f0 - b0, b1 - f1])
        which = np.concatenate([np.arange(len(pi)), np.arange(len(pi))])
        keep = np.flatnonzero(counts > 0)
        if not len(keep):
            return ray_face, key_face
        starts, counts, which = starts[keep], counts[keep], which[keep]
        e = np.repeat(which, counts)
        beam = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts - starts, counts)
        with np.errstate(invalid="ignore", divide="ignore"):
            d_enter = np.where(self._descends_i[beam] == 1, z1[e], z0[e]) * self._inv_tan32[beam]
        d_hit = np.fmax(d_in[e], d_enter)
        key_rest = ((d_hit * _MM + 0.5).astype(np.int64) << _MAT_BITS) | mat[e]
        return (np.concatenate([ray_face, beam.astype(np.int64) * A + col[e]]),
                np.concatenate([key_face, key_rest]))

    def _ground_tables(self, range_m: float):
        """Per-(beam, column) ground geometry of the downward beams in the
        sensor frame: road-plane and kerb-plane hit points, cached per range."""
        tab = self._ground_cache.get(range_m)
        if tab is None:
            beams = np.nonzero(self._d_road <= range_m * 1.05)[0]  # 0..k: elevation ascends
            d0 = self._d_road[beams]
            d1 = np.where(np.isfinite(self._d_kerb[beams]), self._d_kerb[beams], d0)
            ca, sa = self._cos_az, self._sin_az
            road = np.stack([d0[:, None] * ca, d0[:, None] * sa], -1).astype(np.float32)
            kerb = np.stack([d1[:, None] * ca, d1[:, None] * sa], -1).astype(np.float32)
            q0 = (np.round(d0 * _MM).astype(np.int64) << _MAT_BITS)[:, None]
            q1 = (np.round(d1 * _MM).astype(np.int64) << _MAT_BITS)[:, None]
            tab = self._ground_cache[range_m] = (len(beams), road, kerb, q0, q1)
        return tab

    def _ground_keys(self, scene: StaticScene, sx: float, sy: float, yaw: float, range_m: float,
                     out: np.ndarray) -> None:
        """Write the packed ground hit of every downward ray into ``out`` (B, A).
        A ray meets the kerb-height plane over a raised label (sidewalk top),
        else the road plane; a road-plane hit under a raised label is the kerb face."""
        nb, road, kerb, q0, q1 = self._ground_tables(range_m)
        if nb == 0:
            return
        win = scene.window_at(sx, sy)
        c, s = math.cos(yaw), math.sin(yaw)
        m = (win.world_to_px() @ np.array([[c, -s, sx], [s, c, sy], [0.0, 0.0, 1.0]]))[:2].astype(np.float32)
        lab0 = cv2.remap(win.labels, cv2.transform(road, m), None, cv2.INTER_NEAREST, borderValue=0)
        lab1 = cv2.remap(win.labels, cv2.transform(kerb, m), None, cv2.INTER_NEAREST, borderValue=0)
        top = cv2.LUT(lab1, _RAISED_U8).view(bool)
        mat = np.where(top, cv2.LUT(lab1, _GROUND_MAT_U8), cv2.LUT(lab0, _GROUND_FACE_U8))
        # beams are sorted by elevation: the downward ones are the first rows
        out[:nb] = np.where(top, q1, q0) | mat

    # --------------------------------------------------------- scan
    def scan(self, scene: StaticScene, ego: "EgoState", prisms: Prisms, weather: WeatherPreset,
             rng: np.random.Generator | None) -> np.ndarray:
        """(N, 4) float32 points (x, y, z, intensity), ego frame.

        ``prisms``: the dynamic boxes (actors and the ego body); static
        structures come from ``scene``."""
        cfg = self.cfg
        h = cfg.z_m
        sx, sy, yaw = self.pose(ego)
        range_m = min(cfg.range_m, weather.lidar_max_range_m)
        # 1. cull
        static = scene.prisms.take(scene.prisms_near(sx, sy, range_m)) if len(scene.prisms) else Prisms.empty()
        dyn = prisms
        if len(dyn):
            r = np.hypot(dyn.hl, dyn.hw)
            dyn = dyn.take(np.nonzero(np.hypot(dyn.cx - sx, dyn.cy - sy) <= range_m + r)[0])
        boxes = Prisms.concat([static, dyn])
        # 2-4. the ground, then the boxes: nearest packed key wins
        best = np.full((cfg.beams, cfg.azimuth_steps), _NO_HIT, np.int64)
        self._ground_keys(scene, sx, sy, yaw, range_m, best)
        best = best.reshape(-1)
        idx, key = self._box_entries(boxes, sx, sy, yaw)
        if len(idx):
            np.minimum.at(best, idx, key)
        # 5. decode: rays within range (a per-beam bound on the packed key), then
        # intensity (reflectivity, grazing ground, wet asphalt, fog) on those only
        lo_key, hi_key = self._key_bounds(range_m)
        sel = np.flatnonzero((best <= hi_key) & (best >= lo_key))
        kb = best[sel]
        mat = kb & ((1 << _MAT_BITS) - 1)
        d = (kb >> _MAT_BITS).astype(np.float32) * np.float32(1.0 / _MM)
        lut = self._intensity_lut(weather)
        inten = lut[mat] * (1.0 + _IS_GROUND[mat] * self._graze_m1[sel])
        if weather.extinction_per_m > 0.0:
            inten *= np.exp(np.float32(-2.0 * weather.extinction_per_m) * d * self._inv_cos_el[sel])
        keep = np.flatnonzero(inten >= cfg.min_intensity)
        # weather: random dropout, range noise (uniform with the preset's std)
        if rng is not None and weather.lidar_dropout > 0.0 and len(keep):
            keep = keep[rng.random(len(keep), dtype=np.float32) >= weather.lidar_dropout]
        sel, d, inten = sel[keep], d[keep], inten[keep]
        tz = self._tan_flat[sel]
        if rng is not None and weather.lidar_range_noise_m > 0.0 and len(sel):
            u = rng.random(len(sel), dtype=np.float32) - np.float32(0.5)
            d = d + u * np.float32(weather.lidar_range_noise_m * math.sqrt(12.0)) * self._cos_el_flat[sel]
        pts = np.empty((len(sel), 4), np.float32)
        pts[:, 0] = cfg.x_m + d * self._cos_az_flat[sel]
        pts[:, 1] = cfg.y_m + d * self._sin_az_flat[sel]
        pts[:, 2] = h + d * tz
        pts[:, 3] = inten
        # rain: spurious near-range returns from drops
        if rng is not None and weather.lidar_clutter > 0.0:
            k = int(rng.poisson(weather.lidar_clutter))
            if k:
                az = rng.uniform(-math.pi, math.pi, k)
                el = rng.uniform(self.elevation[0], self.elevation[-1], k)
                r = rng.uniform(1.0, 8.0, k)
                rain = np.stack([cfg.x_m + r * np.cos(el) * np.cos(az), cfg.y_m + r * np.cos(el) * np.sin(az),
                                 h + r * np.sin(el), rng.uniform(0.01, 0.06, k)], axis=1).astype(np.float32)
                pts = np.vstack([pts, rain[rain[:, 2] > 0.0]])
        return pts

    def _key_bounds(self, range_m: float) -> tuple[np.ndarray, np.ndarray]:
        """Per-ray packed-key bounds of [min_range, range] (3-D range = d / cos(elevation))."""
        kb = self._bounds_cache.get(range_m)
        if kb is None:
            def key(r):
                return ((np.floor(r * self._cos_el * _MM)).astype(np.int64) << _MAT_BITS)
            lo = np.repeat(key(self.cfg.min_range_m), self.cfg.azimuth_steps)
            hi = np.repeat(key(range_m) | ((1 << _MAT_BITS) - 1), self.cfg.azimuth_steps)
            kb = self._bounds_cache[range_m] = (lo, hi)
        return kb

    def _intensity_lut(self, weather: WeatherPreset) -> np.ndarray:
        lut = self._lut_cache.get(weather.wetness)
        if lut is None:
            lut = REFLECTIVITY.copy()
            lut[Material.ASPHALT] *= 1.0 - 0.75 * weather.wetness
            lut[Material.MARKING] *= 1.0 - 0.45 * weather.wetness
            lut[Material.SELF] = 0.0
            self._lut_cache[weather.wetness] = lut = np.append(lut, np.zeros(32 - len(lut), np.float32))
        return lut


def _expand(start: np.ndarray, count: np.ndarray, col: np.ndarray, key: np.ndarray, columns: int):
    """Ray indices (beam * columns + col) and keys of beams start..start+count-1 per pair."""
    count = np.maximum(count, 0)
    total = int(count.sum())
    if total == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    # ray = (start + j) * columns + col for j < count: one repeat of the first ray, plus j * columns
    first = start.astype(np.int64) * columns + col
    offs = np.arange(total, dtype=np.int64) - np.repeat(np.cumsum(count) - count, count)
    return np.repeat(first, count) + offs * columns, np.repeat(key, count)


_RAISED_U8 = RAISED.astype(np.uint8)
_GROUND_MAT_U8 = GROUND_MATERIAL.astype(np.uint8)
_GROUND_FACE_U8 = np.where(RAISED, Material.KERB, GROUND_MATERIAL).astype(np.uint8)
"""road-plane hit under a raised label: the kerb face"""
_IS_GROUND = np.zeros(32, np.float32)
_IS_GROUND[[Material.ASPHALT, Material.MARKING, Material.SIDEWALK, Material.GRASS, Material.KERB]] = 1.0
