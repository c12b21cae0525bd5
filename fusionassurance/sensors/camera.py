"""Pinhole RGB cameras rendered with OpenCV.

Per frame and camera:

1. the ground (road, markings, sidewalks, crossings, grass) is one
   ``cv2.warpPerspective`` of the scene's ground texture through the
   ground-plane homography, then lit and fogged by per-pixel gain / offset
   maps that depend only on the camera mount and the presets (cached);
2. the sky fills the rows above the horizon;
3. boxes (buildings, poles, signal heads, stop signs, actors) are drawn
   back to front (painter's algorithm on each box's nearest distance, with a
   fix-up for boxes a building hides), faces lit by the sun, ambient light
   and the ego's headlights, then faded by fog with their distance; signal
   lamps and vehicle lamps are emissive (they stay bright at night);
4. weather on the image: contrast, rain streaks, lens blur, sensor noise
   (from a fixed noise bank picked by the seeded generator), low-sun glare.

Images are RGB uint8 (H, W, 3). Camera frame: x right, y down, z forward."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import cv2
import numpy as np

from .settings import CameraConfig
from .presets import DaylightPreset, WeatherPreset
from .scene import LAMP_DZ, LAMP_R, SIGN_R, Kind, Prisms, StaticScene

if TYPE_CHECKING:  # pragma: no cover
    from ..world.observation import EgoState

NEAR_M = 0.15
"""near clipping plane [m]"""
HAZE_START_M, HAZE_END_M = 40.0, 55.0
"""ground fades into the horizon colour over this distance (the texture window ends at 56 m) [m]"""

_GAIN_ONE = 64.0
"""fixed point of the ground gain map (gains up to 4)"""

LAMP_RGB = {"red": (255.0, 40.0, 30.0), "yellow": (255.0, 200.0, 20.0), "green": (40.0, 255.0, 110.0)}
LAMP_OFF_RGB = (38.0, 34.0, 32.0)
LAMP_ORDER = ("red", "yellow", "green")
"""top to bottom"""


def lamps_lit(state: str) -> tuple[bool, bool, bool]:
    """Which of (red, yellow, green) a SUMO signal character lights."""
    if state in ("r",):
        return True, False, False
    if state == "u":  # red-yellow
        return True, True, False
    if state in ("y", "Y"):
        return False, True, False
    if state in ("g", "G", "s"):
        return False, False, True
    return False, False, False


# box faces: indices into the 8 corners (0-3 bottom, 4-7 top; footprint order
# (+l,+w), (-l,+w), (-l,-w), (+l,-w)); outward normals in the box frame
_FACES = np.array([[3, 0, 4, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [4, 5, 6, 7], [3, 2, 1, 0]])
_FRONT, _LEFT, _BACK, _RIGHT, _TOP, _BOTTOM = range(6)


@dataclass
class _Lighting:
    """Cached per (camera, weather, daylight): ground gain/offset maps, sky,
    colours for faces."""

    gain: np.ndarray
    """(Hg, W, 3) uint8, in units of 1 / _GAIN_ONE"""
    add: np.ndarray
    """(Hg, W, 3) uint8"""
    sky: np.ndarray
    """(H0, W, 3) uint8"""
    fog_rgb: np.ndarray
    """lit fog colour (3,)"""


class Camera:
    """One camera of the suite."""

    def __init__(self, cfg: CameraConfig):
        self.cfg = cfg
        w, h = cfg.width_px, cfg.height_px
        self.f = (w / 2.0) / math.tan(math.radians(cfg.fov_deg) / 2.0)
        self.cx, self.cy = (w - 1) / 2.0, (h - 1) / 2.0
        self.K = np.array([[self.f, 0.0, self.cx], [0.0, self.f, self.cy], [0.0, 0.0, 1.0]])
        pitch = math.radians(cfg.pitch_deg)
        # first ground row: just below the horizon
        self.horizon_v = self.cy - self.f * math.tan(pitch)
        self.v0 = int(min(h, max(0, math.floor(self.horizon_v) + 1)))
        # ego (forward f, left l, up u) -> camera (x right, y down, z forward), relative to the mount
        cy_, sy_ = math.cos(math.radians(cfg.yaw_deg)), math.sin(math.radians(cfg.yaw_deg))
        cp, sp = math.cos(pitch), math.sin(pitch)
        fwd = np.array([cy_ * cp, sy_ * cp, -sp])
        left = np.array([-sy_, cy_, 0.0])
        up = np.cross(fwd, left)
        self.R_ego = np.stack([-left, -up, fwd])  # rows: camera axes in ego coordinates
        self.t_ego = np.array([cfg.x_m, cfg.y_m, cfg.z_m])
        self._ground_pts = self._ground_points()
        self._light_cache: dict = {}
        self._noise_cache: dict = {}
        self._streaks: np.ndarray | None = None

    # ---------------------------------------------------------- geometry
    def extrinsics(self, ego: "EgoState") -> tuple[np.ndarray, np.ndarray]:
        """(R, t): camera coordinates = R @ (map point) + t."""
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        R_map_ego = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        R = self.R_ego @ R_map_ego.T
        pos = np.array([ego.x, ego.y, 0.0]) + R_map_ego @ self.t_ego
        return R, -R @ pos

    def position(self, ego: "EgoState") -> np.ndarray:
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        return np.array([ego.x + c * self.cfg.x_m - s * self.cfg.y_m, ego.y + s * self.cfg.x_m + c * self.cfg.y_m,
                         self.cfg.z_m])

    def project_map(self, ego: "EgoState", pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Map-frame (N, 3) -> pixels (N, 2) and camera depth z (N,)."""
        R, t = self.extrinsics(ego)
        pc = np.asarray(pts, np.float64).reshape(-1, 3) @ R.T + t
        z = pc[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            uv = np.stack([self.f * pc[:, 0] / z + self.cx, self.f * pc[:, 1] / z + self.cy], axis=1)
        return uv, z

    def _ground_points(self) -> np.ndarray:
        """(Hg, W, 3): ego-frame ground point (x, y) and camera distance of every ground pixel."""
        w, h = self.cfg.width_px, self.cfg.height_px
        v, u = np.mgrid[self.v0:h, 0:w].astype(np.float64)
        rays_c = np.stack([(u - self.cx) / self.f, (v - self.cy) / self.f, np.ones_like(u)], -1)
        rays_e = rays_c @ self.R_ego  # camera -> ego directions
        down = np.minimum(rays_e[..., 2], -1e-6)
        k = -self.cfg.z_m / down
        gx = self.t_ego[0] + k * rays_e[..., 0]
        gy = self.t_ego[1] + k * rays_e[..., 1]
        dist = k * np.linalg.norm(rays_e, axis=-1)
        return np.stack([gx, gy, dist], -1)

    # ---------------------------------------------------------- lighting
    @staticmethod
    def light_rgb(daylight: DaylightPreset, weather: WeatherPreset, normal: np.ndarray) -> np.ndarray:
        """(N, 3) light on surfaces with map-frame unit normals (N, 3)."""
        s = daylight.sun_strength * (1.0 - 0.85 * weather.cloud) * (1.0 if daylight.sun_elevation_deg > 0 else 0.0)
        sun = np.asarray(daylight.sun_dir)
        lam = np.maximum(0.0, normal @ sun)
        amb = daylight.ambient * (1.0 - 0.25 * weather.cloud)
        level = amb * ((1.0 - s) * 0.85 + s * (0.35 + 0.9 * lam))
        return level[:, None] * np.asarray(daylight.tint_rgb)[None, :]

    @staticmethod
    def headlight(daylight: DaylightPreset, x_ego: np.ndarray, y_ego: np.ndarray, dist: np.ndarray) -> np.ndarray:
        """Light the ego's headlights throw on points ahead (ego frame) [0..]."""
        if not daylight.headlights or daylight.headlight_gain <= 0.0:
            return np.zeros_like(np.asarray(x_ego, np.float64))
        dx = np.asarray(x_ego) - 2.2
        ang = np.arctan2(np.asarray(y_ego), np.maximum(dx, 1e-3))
        fall = np.clip(1.0 - (np.asarray(dist) - 4.0) / 45.0, 0.0, 1.0) * np.clip(12.0 / np.maximum(dist, 1.0), 0, 1.6)
        return daylight.headlight_gain * np.exp(-(ang / 0.42) ** 2) * fall * (dx > 0.3)

    def lighting(self, weather: WeatherPreset, daylight: DaylightPreset) -> _Lighting:
        key = (weather, daylight)
        lit = self._light_cache.get(key)
        if lit is not None:
            return lit
        g = self._ground_pts
        up = self.light_rgb(daylight, weather, np.array([[0.0, 0.0, 1.0]]))[0]
        hl = self.headlight(daylight, g[..., 0], g[..., 1], g[..., 2])
        light = up[None, None, :] + hl[..., None] * np.array([1.0, 0.96, 0.85])[None, None, :]
        beta = weather.extinction_per_m
        fog_f = 1.0 - np.exp(-beta * g[..., 2])
        horizon = np.asarray(daylight.sky_horizon_rgb)
        fog_rgb = np.asarray(weather.fog_rgb) * min(1.0, daylight.ambient * (1.0 - 0.25 * weather.cloud) + 0.02)
        far_rgb = fog_rgb * min(1.0, beta * 150.0) + horizon * (1.0 - min(1.0, beta * 150.0))
        haze = np.clip((g[..., 2] - HAZE_START_M) / (HAZE_END_M - HAZE_START_M), 0.0, 1.0)
        gain = light * ((1.0 - fog_f) * (1.0 - haze))[..., None]
        add = (fog_rgb[None, None, :] * (fog_f * (1.0 - haze))[..., None] + far_rgb[None, None, :] * haze[..., None])
        if weather.wetness > 0.0:  # a wet road mirrors the sky, more so at grazing angles
            gloss = weather.wetness * 0.35 * np.clip(1.0 - g[..., 2] ** -0.5 * 2.0, 0.0, 1.0)
            add = add + (horizon * min(1.0, daylight.ambient + 0.05))[None, None, :] * (gloss * (1.0 - haze))[..., None]
        # sky: gradient from the horizon up, faded towards the fog colour
        h0 = self.v0
        t = np.clip((self.horizon_v - np.arange(h0)) / max(self.cfg.height_px / 2.0, 1.0), 0.0, 1.0)[:, None]
        sky = horizon[None, :] * (1.0 - t) + np.asarray(daylight.sky_top_rgb)[None, :] * t
        if weather.cloud > 0.0:
            grey = np.full(3, 150.0) * min(1.0, daylight.ambient + 0.05)
            sky = sky * (1.0 - 0.8 * weather.cloud) + grey[None, :] * 0.8 * weather.cloud
        fs = min(1.0, 1.0 - math.exp(-beta * 150.0))
        sky = sky * (1.0 - fs) + fog_rgb[None, :] * fs
        sky_img = np.repeat(np.clip(sky, 0, 255).astype(np.uint8)[:, None, :], self.cfg.width_px, axis=1)
        lit = _Lighting(np.clip(np.round(gain * _GAIN_ONE), 0, 255).astype(np.uint8),
                        np.clip(np.round(add), 0, 255).astype(np.uint8), sky_img, fog_rgb)
        self._light_cache[key] = lit
        return lit

    # ---------------------------------------------------------- render
    def render(self, scene: StaticScene, ego: "EgoState", faces: "FaceBatch | None", signal_lamps: np.ndarray | None,
               weather: WeatherPreset, daylight: DaylightPreset, rng: np.random.Generator | None) -> np.ndarray:
        """The RGB image. ``faces``: the boxes to draw (``FaceBatch.build``,
        shared by cameras on one mount); ``signal_lamps``: (n_heads, 3) bool
        lit (red, yellow, green) per scene signal head."""
        cfg = self.cfg
        W, H = cfg.width_px, cfg.height_px
        lit = self.lighting(weather, daylight)
        img = np.empty((H, W, 3), np.uint8)
        img[: self.v0] = lit.sky
        R, t = self.extrinsics(ego)
        # 1. ground: dst pixel -> map (inverse homography) -> texel
        if self.v0 < H:
            win = scene.window_at(*self.position(ego)[:2])
            tex = win.colour(weather.wetness, scene.grain)
            Hmap = self.K @ np.stack([R[:, 0], R[:, 1], t], axis=1)  # map (x, y, 1) -> pixel
            shift = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, self.v0], [0.0, 0.0, 1.0]])
            M = win.world_to_px() @ np.linalg.inv(Hmap) @ shift
            ground = cv2.warpPerspective(tex, M, (W, H - self.v0), flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
                                         borderMode=cv2.BORDER_CONSTANT, borderValue=(88, 118, 66))
            # lit and fogged: ground * gain + add, in saturating uint8 fixed point (gain in 1/64)
            img[self.v0:] = cv2.add(cv2.multiply(ground, lit.gain, scale=1.0 / _GAIN_ONE), lit.add)
        # 2. boxes back to front
        if faces is not None and faces.n_faces:
            self._draw_faces(img, R, t, faces, signal_lamps, daylight, weather, lit)
        # 3. weather on the image
        return self._post(img, ego, weather, daylight, rng)

    def _draw_faces(self, img, R, t, fb: "FaceBatch", signal_lamps, daylight, weather, lit) -> None:
        W, H = self.cfg.width_px, self.cfg.height_px
        pc = fb.verts @ R.T + t  # (F, 4, 3)
        z = pc[..., 2]
        front = z >= NEAR_M
        any_front = front.any(1)
        zc = np.maximum(z, NEAR_M)
        u = self.f * pc[..., 0] / zc + self.cx
        v = self.f * pc[..., 1] / zc + self.cy
        # faces straddling the near plane are clipped below; others culled on their pixel box
        partial = any_front & ~front.all(1)
        inside = (u.max(1) >= 0) & (u.min(1) < W) & (v.max(1) >= 0) & (v.min(1) < H)
        draw = any_front & (inside | partial)
        uv = np.round(np.stack([u, v], -1) * 16.0).astype(np.int32)
        cols = fb.colours
        extra = fb.extra_after
        part = partial.tolist()
        fill = cv2.fillConvexPoly
        for k in np.flatnonzero((draw & ~fb.placeholder) | fb.has_extra).tolist():
            if draw[k] and not fb.placeholder[k]:
                if part[k]:
                    pts = self._clip_face(pc[k])
                    if pts is not None:
                        fill(img, np.round(pts * 16.0).astype(np.int32), cols[k], cv2.LINE_8, 4)
                else:
                    fill(img, uv[k], cols[k], cv2.LINE_8, 4)
            e = extra[k]
            if e >= 0:  # this box's last face: its lamps or plate go on top
                if fb.kind[e] == _HEAD:
                    self._draw_lamps(img, R, t, fb, e, signal_lamps, daylight)
                else:
                    self._draw_sign(img, R, t, fb, e, daylight, weather, lit)

    def _clip_face(self, pc: np.ndarray) -> np.ndarray | None:
        """Clip a camera-frame polygon against the near plane; pixels or None."""
        out = []
        m = len(pc)
        for j in range(m):
            a, b = pc[j], pc[(j + 1) % m]
            ina, inb = a[2] >= NEAR_M, b[2] >= NEAR_M
            if ina:
                out.append(a)
            if ina != inb:
                tt = (NEAR_M - a[2]) / (b[2] - a[2])
                out.append(a + tt * (b - a))
        if len(out) < 3:
            return None
        o = np.asarray(out)
        return np.stack([self.f * o[:, 0] / o[:, 2] + self.cx, self.f * o[:, 1] / o[:, 2] + self.cy], 1)

    def _project(self, R, t, pts: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
        pc = pts @ R.T + t
        if (pc[:, 2] < NEAR_M).any():
            return None
        return np.stack([self.f * pc[:, 0] / pc[:, 2] + self.cx, self.f * pc[:, 1] / pc[:, 2] + self.cy], 1), pc[:, 2]

    def _draw_lamps(self, img, R, t, fb: "FaceBatch", i: int, signal_lamps, daylight) -> None:
        pc = fb.lamp_xyz[i] @ R.T + t
        if pc[2, 2] < NEAR_M or pc[0, 2] < NEAR_M:
            return
        z = pc[:, 2]
        u = (self.f * pc[:, 0] / z + self.cx) * 16.0
        v = (self.f * pc[:, 1] / z + self.cy) * 16.0
        r = np.maximum(self.f * LAMP_R / z, 1.2) * 16.0
        for j, (rgb, halo) in enumerate(fb.lamp_rgb[i]):
            centre = (int(u[j] + 0.5), int(v[j] + 0.5))
            if halo is not None:  # a halo around a lit lamp in the dark
                cv2.circle(img, centre, int(r[j] * 2.2 + 0.5), halo, -1, cv2.LINE_AA, 4)
            cv2.circle(img, centre, int(r[j] + 0.5), rgb, -1, cv2.LINE_AA, 4)

    def _draw_sign(self, img, R, t, fb: "FaceBatch", i: int, daylight, weather, lit) -> None:
        pr = self._project(R, t, fb.sign_xyz[i])
        if pr is None:
            return
        poly = np.round(pr[0] * 16).astype(np.int32)
        if not fb.sign_front[i]:
            cv2.fillConvexPoly(img, poly, (np.asarray(fb.back_rgb[i]) * 0.6).tolist(), cv2.LINE_8, 4)
            return
        cv2.fillConvexPoly(img, poly, fb.sign_rgb[i][0], cv2.LINE_AA, 4)
        cv2.polylines(img, [poly], True, fb.sign_rgb[i][1], 1, cv2.LINE_AA, 4)

    # ------------------------------------------------------------- post
    def _post(self, img: np.ndarray, ego, weather: WeatherPreset, daylight: DaylightPreset,
              rng: np.random.Generator | None) -> np.ndarray:
        if weather.camera_contrast != 1.0:
            a = weather.camera_contrast
            img = cv2.convertScaleAbs(img, alpha=a, beta=128.0 * (1.0 - a) * min(1.0, daylight.ambient + 0.1))
        if daylight.glare > 0.0 and daylight.sun_elevation_deg > -2.0:
            img = self._glare(img, ego, daylight, weather)
        if weather.rain > 0.0 and rng is not None:
            img = cv2.add(img, self._rain_layer(weather.rain, daylight, rng))
        if weather.lens_blur_px > 0:
            k = 2 * weather.lens_blur_px + 1
            img = cv2.blur(img, (k, k))
        std = math.hypot(weather.camera_noise, daylight.camera_noise)
        if std > 0.0 and rng is not None:
            pos, neg = self._noise(std)
            H, W = img.shape[:2]
            oy, ox = (int(v) for v in rng.integers(0, [pos.shape[0] - H, pos.shape[1] - W]))
            img = cv2.subtract(cv2.add(img, pos[oy:oy + H, ox:ox + W]), neg[oy:oy + H, ox:ox + W])
        return img

    def _noise(self, std: float) -> tuple[np.ndarray, np.ndarray]:
        key = round(std, 2)
        bank = self._noise_cache.get(key)
        if bank is None:
            H, W = self.cfg.height_px, self.cfg.width_px
            g = np.random.default_rng(7).standard_normal((2 * H, 2 * W, 3)) * std
            bank = self._noise_cache[key] = (np.clip(g, 0, 255).astype(np.uint8), np.clip(-g, 0, 255).astype(np.uint8))
        return bank

    def _rain_layer(self, rain: float, daylight: DaylightPreset, rng: np.random.Generator) -> np.ndarray:
        H, W = self.cfg.height_px, self.cfg.width_px
        if self._streaks is None:
            g = np.random.default_rng(11)
            layer = np.zeros((2 * H, 2 * W), np.uint8)
            n = int(0.02 * layer.size / 10)
            x = g.integers(0, 2 * W, n)
            y = g.integers(0, 2 * H, n)
            ln = g.integers(3, 9, n)
            lvl = g.integers(40, 110, n)
            for xi, yi, li, vi in zip(x, y, ln, lvl):
                cv2.line(layer, (int(xi), int(yi)), (int(xi + li // 3), int(yi + li)), int(vi), 1, cv2.LINE_AA)
            self._streaks = layer
        oy, ox = (int(v) for v in rng.integers(0, [H, W]))
        crop = self._streaks[oy:oy + H, ox:ox + W]
        scale = rain * min(1.0, 0.35 + daylight.ambient)
        layer = cv2.convertScaleAbs(crop, alpha=scale)
        return cv2.merge([layer, layer, layer])

    def _glare(self, img: np.ndarray, ego, daylight: DaylightPreset, weather: WeatherPreset) -> np.ndarray:
        el = math.radians(daylight.sun_elevation_deg)
        sun_map = np.array(daylight.sun_dir)
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        sun_ego = np.array([c * sun_map[0] + s * sun_map[1], -s * sun_map[0] + c * sun_map[1], sun_map[2]])
        sc = self.R_ego @ sun_ego
        if sc[2] <= 0.05:
            return img
        u = self.f * sc[0] / sc[2] + self.cx
        v = self.f * sc[1] / sc[2] + self.cy
        H, W = img.shape[:2]
        strength = daylight.glare * (1.0 - weather.cloud) * max(0.0, math.cos(el))
        if strength <= 0.01:
            return img
        yy, xx = np.ogrid[:H, :W]
        r2 = ((xx - u) ** 2 + (yy - v) ** 2) / (0.35 * W) ** 2
        blob = (255.0 * strength * np.exp(-r2)).astype(np.float32)
        sun_rgb = np.asarray(daylight.sky_horizon_rgb, np.float32) / 255.0
        add = np.clip(blob[..., None] * (0.5 + 0.5 * sun_rgb[None, None, :]), 0, 255).astype(np.uint8)
        return cv2.add(img, add)


_HEAD, _SIGN, _ACTOR, _BUILDING = int(Kind.HEAD), int(Kind.SIGN), int(Kind.ACTOR), int(Kind.BUILDING)


class FaceBatch:
    """The visible faces of every box near one camera mount, lit, fogged and
    in painter's order; shared by the cameras on that mount (the InterFuser
    cameras share one)."""

    def __init__(self) -> None:
        self.n_faces = 0

    @classmethod
    def build(cls, p: Prisms, ego: "EgoState", cam: np.ndarray, weather: WeatherPreset, daylight: DaylightPreset,
              fog_rgb: np.ndarray, draw_range_m: float = 60.0, signal_lamps: np.ndarray | None = None) -> "FaceBatch":
        """``p``: candidate boxes (map frame); ``cam``: the mount position (3,), map frame;
        ``signal_lamps``: (n_heads, 3) bool lit (red, yellow, green) per scene signal head."""
        fb = cls()
        fb.fog_rgb = np.asarray(fog_rgb, np.float64)
        if not len(p):
            return fb
        # 1. range cull (the field of view is culled per camera on pixels)
        rad = np.hypot(p.hl, p.hw)
        dist_c = np.hypot(p.cx - cam[0], p.cy - cam[1])
        q = p.take(np.nonzero(dist_c < draw_range_m + rad)[0])
        n = len(q)
        if not n:
            return fb
        c, s = np.cos(q.yaw), np.sin(q.yaw)
        # 2. visible faces: the camera is outside the face's plane
        lx = c * (cam[0] - q.cx) + s * (cam[1] - q.cy)
        ly = -s * (cam[0] - q.cx) + c * (cam[1] - q.cy)
        vis = np.stack([lx > q.hl, ly > q.hw, lx < -q.hl, ly < -q.hw, cam[2] > q.z1, cam[2] < q.z0], 1)
        is_sign = q.kind == _SIGN
        vis[is_sign] = False  # a stop-sign plate is drawn as an octagon (an 'extra') instead
        # 3. painter's key: nearest distance of each box, fixed up for buildings
        dx = np.maximum(np.abs(lx) - q.hl, 0.0)
        dy = np.maximum(np.abs(ly) - q.hw, 0.0)
        dz = np.maximum(np.maximum(q.z0 - cam[2], cam[2] - q.z1), 0.0)
        near = _fix_order(q, cam, np.sqrt(dx * dx + dy * dy + dz * dz))
        # 4. colours: sun + ambient + ego headlights, then fog with distance
        z0 = np.zeros(n)
        normals = np.stack([np.stack([c, s, z0], 1), np.stack([-s, c, z0], 1), np.stack([-c, -s, z0], 1),
                            np.stack([s, -c, z0], 1), np.tile([0.0, 0.0, 1.0], (n, 1)),
                            np.tile([0.0, 0.0, -1.0], (n, 1))], 1)
        light = Camera.light_rgb(daylight, weather, normals.reshape(-1, 3)).reshape(n, 6, 3)
        if daylight.headlights and daylight.headlight_gain > 0.0:
            ce, se = math.cos(ego.yaw), math.sin(ego.yaw)
            ex = ce * (q.cx - ego.x) + se * (q.cy - ego.y)
            ey = -se * (q.cx - ego.x) + ce * (q.cy - ego.y)
            hl = Camera.headlight(daylight, ex, ey, np.hypot(ex, ey))
            light = light + (hl[:, None] * vis)[..., None] * 0.9  # faces turned to the ego catch its lamps
        dist = np.sqrt(np.hypot(q.cx - cam[0], q.cy - cam[1]) ** 2 + ((q.z0 + q.z1) / 2 - cam[2]) ** 2)
        fog = 1.0 - np.exp(-weather.extinction_per_m * dist)
        col = q.rgb[:, None, :] * light * (1.0 - fog)[:, None, None] + fb.fog_rgb[None, None, :] * fog[:, None, None]
        col = np.clip(col, 0, 255)
        # 5. vertices of every visible face, boxes far to near; vehicle lamps after their box
        xy = q.corners_xy()
        corners = np.concatenate([np.concatenate([xy, np.repeat(q.z0[:, None, None], 4, 1)], 2),
                                  np.concatenate([xy, np.repeat(q.z1[:, None, None], 4, 1)], 2)], 1)
        order = np.argsort(-near, kind="stable")
        rank = np.empty(n, np.int64)
        rank[order] = np.arange(n)
        pi, fi = np.nonzero(vis)
        verts = corners[pi[:, None], _FACES[fi]]
        colours = col[pi, fi]
        sub = fi.astype(np.int64)
        lamp_v, lamp_c, lamp_p, lamp_s = _vehicle_lamps(q, vis, daylight, fog, fb.fog_rgb)
        signs = np.nonzero(is_sign)[0]
        if len(signs):  # one degenerate placeholder face per plate, so the plate has a slot in the order
            cen = np.stack([q.cx[signs], q.cy[signs], (q.z0[signs] + q.z1[signs]) / 2.0], 1)
            lamp_v = np.concatenate([lamp_v, np.repeat(cen[:, None, :], 4, 1)])
            lamp_c = np.concatenate([lamp_c, col[signs, _BACK]])
            lamp_p = np.concatenate([lamp_p, signs])
            lamp_s = np.concatenate([lamp_s, np.zeros(len(signs), np.int64)])
        if len(lamp_p):
            pi = np.concatenate([pi, lamp_p])
            verts = np.concatenate([verts, lamp_v])
            colours = np.concatenate([colours, lamp_c])
            sub = np.concatenate([sub, lamp_s])
        o = np.lexsort((sub, rank[pi]))
        fb.verts = verts[o]
        fb.placeholder = np.isin(pi[o], signs) & (sub[o] == 0) if len(signs) else np.zeros(len(o), bool)
        fb.colours = [tuple(x) for x in colours[o].tolist()]
        fpi = pi[o]
        fb.n_faces = len(o)
        # boxes with something drawn on top: mark their last face
        fb.kind = q.kind.astype(np.int64).tolist()
        fb.ref = q.ref
        fb.fog = fog
        extra = np.full(len(o), -1, np.int64)
        special = np.nonzero((q.kind == _HEAD) | (q.kind == _SIGN))[0]
        if len(special):
            last = np.full(n, -1, np.int64)
            last[fpi] = np.arange(len(o))  # the last occurrence wins
            for i in special:
                if last[i] >= 0:
                    extra[last[i]] = i
        fb.lamp_xyz, fb.lamp_rgb, fb.sign_xyz, fb.sign_front, fb.sign_rgb, fb.back_rgb = {}, {}, {}, {}, {}, {}
        for i in special:
            ci, si = math.cos(q.yaw[i]), math.sin(q.yaw[i])
            face = np.array([q.cx[i] - ci * q.hl[i], q.cy[i] - si * q.hl[i], (q.z0[i] + q.z1[i]) / 2.0])
            if q.kind[i] == _HEAD:
                if vis[i, _BACK]:  # the lamps face -x of the head box
                    fb.lamp_xyz[i] = np.array([face + (-ci * 0.02, -si * 0.02, dz) for dz in (LAMP_DZ, 0.0, -LAMP_DZ)])
                    fb.lamp_rgb[i] = _lamp_colours(signal_lamps, int(q.ref[i]), float(fog[i]), fb.fog_rgb, daylight)
                elif last[i] >= 0:
                    extra[last[i]] = -1
                continue
            nrm = np.array([-ci, -si, 0.0])
            side = np.array([-si, ci, 0.0])
            a = np.radians(22.5 + 45.0 * np.arange(8))
            fb.sign_xyz[i] = face[None, :] + nrm * 0.01 + SIGN_R * (np.cos(a)[:, None] * side[None, :]
                                                                  + np.sin(a)[:, None] * np.array([0, 0, 1.0]))
            fb.sign_front[i] = bool(lx[i] < -q.hl[i])
            light_f = Camera.light_rgb(daylight, weather, nrm[None, :])[0]
            light_f = np.maximum(light_f, 0.35 if daylight.headlights else 0.0)  # retroreflective plate
            red = np.array([215.0, 25.0, 30.0]) * light_f * (1.0 - fog[i]) + fb.fog_rgb * fog[i]
            white = np.array([240.0, 240.0, 240.0]) * light_f * (1.0 - fog[i]) + fb.fog_rgb * fog[i]
            fb.sign_rgb[i] = (np.clip(red, 0, 255).tolist(), np.clip(white, 0, 255).tolist())
            fb.back_rgb[i] = col[i, _BACK].tolist()
        fb.has_extra = extra >= 0
        fb.extra_after = extra.tolist()
        return fb


def _lamp_colours(signal_lamps, ref: int, fog_f: float, fog_rgb: np.ndarray, daylight: DaylightPreset) -> list:
    """[(lamp rgb, halo rgb or None)] for the red, yellow and green lamps of a head."""
    lit = signal_lamps[ref] if signal_lamps is not None and 0 <= ref < len(signal_lamps) else (False, False, False)
    out = []
    for j, name in enumerate(LAMP_ORDER):
        if lit[j]:  # emissive: bright at night, only fog dims it
            rgb = np.asarray(LAMP_RGB[name]) * (1.0 - 0.6 * fog_f) + fog_rgb * 0.6 * fog_f
            halo = (np.asarray(LAMP_RGB[name]) * 0.35 * (1.0 - 0.5 * fog_f)).tolist() if daylight.headlights else None
        else:
            rgb = np.asarray(LAMP_OFF_RGB) * max(daylight.ambient, 0.15) * (1.0 - fog_f) + fog_rgb * fog_f
            halo = None
        out.append((np.clip(rgb, 0, 255).tolist(), halo))
    return out


def _vehicle_lamps(q: Prisms, vis: np.ndarray, daylight: DaylightPreset, fog: np.ndarray, fog_rgb: np.ndarray):
    """Head lamps (front face) and tail lamps (back face) of the vehicles whose
    face is visible: (K, 4, 3) vertices, (K, 3) colours, (K,) box index,
    (K,) draw order after the faces. Lit (emissive) when ``daylight.headlights``."""
    veh = (q.kind == _ACTOR) & (q.hl * 2.0 > 2.6)
    sel = [(i, side) for side, face in ((1.0, _FRONT), (-1.0, _BACK)) for i in np.nonzero(veh & vis[:, face])[0]]
    if not sel:
        return np.zeros((0, 4, 3)), np.zeros((0, 3)), np.zeros(0, np.int64), np.zeros(0, np.int64)
    idx = np.array([i for i, _ in sel])
    sgn = np.array([sd for _, sd in sel])
    c, s = np.cos(q.yaw[idx]), np.sin(q.yaw[idx])
    fwd = np.stack([c, s, 0 * c], 1)
    side = np.stack([-s, c, 0 * c], 1)
    centre = np.stack([q.cx[idx], q.cy[idx], 0 * c], 1)
    h = q.z1[idx]
    on = daylight.headlights
    head = np.array([255.0, 250.0, 220.0]) if on else np.array([200.0, 200.0, 190.0]) * min(1.0, daylight.ambient)
    tail = np.array([255.0, 20.0, 20.0]) if on else np.array([150.0, 20.0, 20.0]) * min(1.0, daylight.ambient)
    rgb = np.where(sgn[:, None] > 0, head[None, :], tail[None, :])
    f = fog[idx][:, None]
    rgb = np.clip(rgb * (1.0 - f) + fog_rgb[None, :] * f, 0, 255)
    verts, cols, owner, sub = [], [], [], []
    for lr in (1.0, -1.0):
        base = centre + fwd * (sgn * (q.hl[idx] + 0.02))[:, None] + side * (lr * (q.hw[idx] - 0.25))[:, None]
        zlo, zhi = (0.42 * h)[:, None], (0.52 * h)[:, None]
        up = np.array([0.0, 0.0, 1.0])
        quad = np.stack([base + side * 0.18 + up * zlo, base - side * 0.18 + up * zlo,
                         base - side * 0.18 + up * zhi, base + side * 0.18 + up * zhi], 1)
        verts.append(quad)
        cols.append(rgb)
        owner.append(idx)
        sub.append(np.full(len(idx), 6 + (lr > 0)))
    return np.concatenate(verts), np.concatenate(cols), np.concatenate(owner), np.concatenate(sub)


def _fix_order(q: Prisms, cam: np.ndarray, near: np.ndarray) -> np.ndarray:
    """A building between the camera and a box is drawn after that box, one
    that is not is drawn before it (nearest-distance order fails for long facades)."""
    b = np.nonzero(q.kind == _BUILDING)[0]
    o = np.nonzero(q.kind != _BUILDING)[0]
    if not len(b) or not len(o):
        return near
    near = near.copy()
    # segment camera -> centre of each other box, against each building footprint (slab test)
    dxy = np.stack([q.cx[o] - cam[0], q.cy[o] - cam[1]], 1)
    cb, sb = np.cos(q.yaw[b]), np.sin(q.yaw[b])
    ox = cb * (cam[0] - q.cx[b]) + sb * (cam[1] - q.cy[b])
    oy = -sb * (cam[0] - q.cx[b]) + cb * (cam[1] - q.cy[b])
    ux = cb[:, None] * dxy[None, :, 0] + sb[:, None] * dxy[None, :, 1]
    uy = -sb[:, None] * dxy[None, :, 0] + cb[:, None] * dxy[None, :, 1]
    ux = np.where(np.abs(ux) < 1e-9, 1e-9, ux)
    uy = np.where(np.abs(uy) < 1e-9, 1e-9, uy)
    hl, hw = q.hl[b][:, None], q.hw[b][:, None]
    t1, t2 = (-hl - ox[:, None]) / ux, (hl - ox[:, None]) / ux
    t3, t4 = (-hw - oy[:, None]) / uy, (hw - oy[:, None]) / uy
    tin = np.maximum(np.minimum(t1, t2), np.minimum(t3, t4))
    tout = np.minimum(np.maximum(t1, t2), np.maximum(t3, t4))
    hides = (tout > np.maximum(tin, 0.0)) & (tin < 1.0)  # (nb, no): crossed before reaching the box
    bi, oi = np.nonzero(hides)
    if len(bi):
        np.minimum.at(near, b[bi], near[o[oi]] - 1e-3)
    free = ~hides & (near[b][:, None] <= near[o][None, :])
    bi, oi = np.nonzero(free)
    if len(bi):
        np.minimum.at(near, o[oi], near[b[bi]] - 1e-3)
    return near
