"""BEV replays of a route as animated GIFs, from its parquet trace: the lanes
of the network, the ego's trajectory so far, the observed actors of each
step (the trace's ``actors_json``) and the obstacle potential field F_O of
eq. (2)-(3) they raise (the mpc_pf preset's parameters, on road), drawn with
Pillow (fast; no plotting library in the frame loop)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from ..control.settings import load_preset
from ..control.potential_field import field_value, obstacle_rows
from ..core.planner_output import Obstacle

CLASSES = {"v": "vehicle", "b": "bicycle", "p": "pedestrian", "s": "static"}
ACTOR_FILL = {"vehicle": (70, 110, 200), "bicycle": (40, 160, 90), "pedestrian": (230, 140, 20), "static": (90, 90, 90)}
EGO_FILL = (220, 30, 30)


class Camera:
    """Map metres -> pixels of a square window centred on a point (north up)."""

    def __init__(self, cx: float, cy: float, half_m: float, px: int):
        self.cx, self.cy, self.half, self.px = cx, cy, half_m, px
        self.scale = px / (2.0 * half_m)

    def __call__(self, x, y):
        return ((np.asarray(x) - self.cx + self.half) * self.scale, (self.half - (np.asarray(y) - self.cy)) * self.scale)

    def points(self, xy: np.ndarray) -> list[tuple[float, float]]:
        u, v = self(xy[:, 0], xy[:, 1])
        return list(zip(u.tolist(), v.tolist()))


def _box(x, y, yaw, length, width) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    loc = np.array([[length / 2, width / 2], [length / 2, -width / 2], [-length / 2, -width / 2], [-length / 2, width / 2]])
    return loc @ np.array([[c, s], [-s, c]]) + np.array([x, y])


def _lanes(network, bbox):
    xmin, ymin, xmax, ymax = bbox
    out = []
    for lane in network.lanes.values():
        p = lane.shape
        if len(p) < 2 or p[:, 0].max() < xmin or p[:, 0].min() > xmax or p[:, 1].max() < ymin or p[:, 1].min() > ymax:
            continue
        out.append((p, lane.width_m, lane.sidewalk, lane.allows_cars, lane.internal))
    return out


def field_image(actors: list[list], cam: Camera, pf_cfg, grid: int = 48) -> np.ndarray | None:
    """F_O on a grid x grid raster over the camera window (None when no actor
    is near); values are log-scaled to 0..1 for colouring."""
    obs = [Obstacle(a[0], a[1], a[2], a[3], a[4], a[6] if len(a) > 6 else 0.0, 1.0, CLASSES.get(a[5], "vehicle"))
           for a in actors]
    if not obs:
        return None
    rows = obstacle_rows(obs, np.array([cam.cx, cam.cy]), 1.0, pf_cfg, True)
    xs = cam.cx - cam.half + (np.arange(grid) + 0.5) * (2 * cam.half / grid)
    ys = cam.cy + cam.half - (np.arange(grid) + 0.5) * (2 * cam.half / grid)
    gx, gy = np.meshgrid(xs, ys)
    val = field_value(np.stack([gx.ravel(), gy.ravel()], axis=1), rows, 0.0, pf_cfg.epsilon).reshape(grid, grid)
    if not np.isfinite(val).any() or val.max() <= 1e-6:
        return None
    return np.clip(np.log1p(val) / np.log1p(max(float(np.nanmax(val)), 1.0)), 0.0, 1.0)


def render_frames(trace, network=None, half_m: float = 25.0, px: int = 260, max_frames: int = 60,
                  field: bool = True) -> list[Image.Image]:
    """Frames evenly spaced over the trace (at most ``max_frames``)."""
    n = len(trace)
    if n == 0:
        return []
    idx = np.unique(np.linspace(0, n - 1, min(max_frames, n)).astype(int))
    xs, ys = trace["x"].to_numpy(), trace["y"].to_numpy()
    pad = half_m + 10.0
    lanes = _lanes(network, (xs.min() - pad, ys.min() - pad, xs.max() + pad, ys.max() + pad)) if network else []
    pf_cfg = load_preset("mpc_pf").potential_field if field else None
    has_actors = "actors_json" in trace
    frames = []
    for i in idx:
        row = trace.iloc[i]
        cam = Camera(float(row["x"]), float(row["y"]), half_m, px)
        img = Image.new("RGB", (px, px), (238, 234, 224))
        draw = ImageDraw.Draw(img)
        for pts, width, sidewalk, cars, internal in lanes:
            colour = (222, 214, 198) if sidewalk else (190, 190, 190) if cars else (206, 222, 198)
            draw.line(cam.points(pts), fill=colour, width=max(1, int(width * cam.scale)), joint="curve")
        actors = json.loads(row["actors_json"]) if has_actors and isinstance(row["actors_json"], str) else []
        if pf_cfg is not None and actors:
            f = field_image(actors, cam, pf_cfg)
            if f is not None:
                heat = np.zeros((f.shape[0], f.shape[1], 4), dtype=np.uint8)
                heat[..., 0], heat[..., 1], heat[..., 2] = 255, (200 * (1 - f)).astype(np.uint8), 0
                heat[..., 3] = (170 * f).astype(np.uint8)
                overlay = Image.fromarray(heat, "RGBA").resize((px, px), Image.BILINEAR)
                img.paste(overlay, (0, 0), overlay)
                draw = ImageDraw.Draw(img)
        past = np.stack([xs[: i + 1], ys[: i + 1]], axis=1)
        if len(past) > 1:
            draw.line(cam.points(past), fill=(200, 40, 40), width=2)
        for a in actors:
            cls = CLASSES.get(a[5], "vehicle")
            draw.polygon(cam.points(_box(a[0], a[1], a[2], max(a[3], 0.5), max(a[4], 0.5))),
                         fill=ACTOR_FILL[cls], outline=(30, 30, 30))
        back = -0.203  # cog -> box centre (VehicleParams.cog_to_centre_m)
        yaw = float(row["yaw"])
        ego = _box(row["x"] + back * math.cos(yaw), row["y"] + back * math.sin(yaw), yaw, 4.9, 2.0)
        draw.polygon(cam.points(ego), fill=EGO_FILL, outline=(0, 0, 0))
        speed = math.hypot(float(row["vx"]), float(row["vy"]))
        draw.rectangle((0, 0, px, 14), fill=(255, 255, 255))
        draw.text((4, 2), f"t={row['t']:6.1f}s  v={speed:4.1f}m/s  s={row['route_s']:6.0f}m  actors={len(actors)}",
                  fill=(0, 0, 0))
        frames.append(img)
    return frames


def write_gif(trace_path: Path, out_path: Path, network=None, max_frames: int = 60, fps: float = 6.0,
              **kw) -> Path | None:
    """Render a trace to an animated GIF; None when the trace is empty."""
    import pandas as pd  # lazy: loads pandas

    trace = pd.read_parquet(trace_path)
    frames = render_frames(trace, network, max_frames=max_frames, **kw)
    if not frames:
        return None
    out_path.parent.mkdir(parents=True, exist_ok=True)
    pal = [f.convert("P", palette=Image.ADAPTIVE, colors=96) for f in frames]
    pal[0].save(out_path, save_all=True, append_images=pal[1:], duration=int(1000 / fps), loop=0, optimize=True)
    return out_path
