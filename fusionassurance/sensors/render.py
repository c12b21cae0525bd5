"""Images of what the network sees: one SensorFrame's cameras, lidar and
BEV as PNGs (``running.drive.render_route`` drives a route up to a time and
writes them: ``python runner.py render --route ID --t S --out DIR``).

Files (``<route>_t<seconds>_*.png``): ``front``, ``left``, ``right`` (native
resolution), ``cameras`` (the three side by side, 2x), ``lidar_top`` (bird's
eye, coloured by height), ``lidar_side`` (side view, coloured by intensity),
``bev`` (the BEV raster, 3x)."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from .bev import bev_rgb
from .suite import SensorFrame


def lidar_top_image(points: np.ndarray, x_range=(-20.0, 40.0), y_range=(-25.0, 25.0), res_m: float = 0.1,
                    z_range=(-1.0, 3.5), ego_box: tuple[float, float, float, float] | None = None) -> np.ndarray:
    """Bird's eye view of a point cloud (forward up), coloured by height; RGB."""
    h = int(round((x_range[1] - x_range[0]) / res_m))
    w = int(round((y_range[1] - y_range[0]) / res_m))
    img = np.zeros((h, w, 3), np.uint8)
    p = np.asarray(points)
    r = ((x_range[1] - p[:, 0]) / res_m).astype(np.int64)
    c = ((y_range[1] - p[:, 1]) / res_m).astype(np.int64)
    ok = (r >= 0) & (r < h) & (c >= 0) & (c < w)
    z = np.clip((p[ok, 2] - z_range[0]) / (z_range[1] - z_range[0]), 0, 1)
    lut = cv2.applyColorMap(np.arange(256, dtype=np.uint8).reshape(-1, 1), cv2.COLORMAP_TURBO)[:, 0, ::-1]
    # brightness follows the return's intensity, so markings and kerbs stand out on the road
    shade = 0.45 + 0.55 * np.clip(p[ok, 3] / 0.35, 0.0, 1.0)
    colours = (lut[(z * 255).astype(np.uint8)] * shade[:, None]).astype(np.uint8)
    img[r[ok], c[ok]] = colours
    img = cv2.dilate(img, np.ones((2, 2), np.uint8))
    # range rings every 10 m and the ego
    o = (int(round(y_range[1] / res_m)), int(round(x_range[1] / res_m)))
    for rad in range(10, 60, 10):
        cv2.circle(img, o, int(rad / res_m), (60, 60, 60), 1, cv2.LINE_AA)
    if ego_box is not None:
        cx, cy, length, width = ego_box
        p0 = (int((y_range[1] - cy - width / 2) / res_m), int((x_range[1] - cx - length / 2) / res_m))
        p1 = (int((y_range[1] - cy + width / 2) / res_m), int((x_range[1] - cx + length / 2) / res_m))
        cv2.rectangle(img, p0, p1, (220, 30, 30), -1)
    return img


def lidar_side_image(points: np.ndarray, x_range=(-10.0, 40.0), z_range=(-0.5, 8.0), res_m: float = 0.05,
                     y_range=(-14.0, 14.0)) -> np.ndarray:
    """Side view (x to the right, z up) of the points with |y| in range, coloured by intensity; RGB."""
    w = int(round((x_range[1] - x_range[0]) / res_m))
    h = int(round((z_range[1] - z_range[0]) / res_m))
    img = np.zeros((h, w, 3), np.uint8)
    p = np.asarray(points)
    p = p[(p[:, 1] >= y_range[0]) & (p[:, 1] <= y_range[1])]
    c = ((p[:, 0] - x_range[0]) / res_m).astype(np.int64)
    r = ((z_range[1] - p[:, 2]) / res_m).astype(np.int64)
    ok = (r >= 0) & (r < h) & (c >= 0) & (c < w)
    inten = np.clip(p[ok, 3] / 0.6, 0, 1)
    lut = cv2.applyColorMap(np.arange(256, dtype=np.uint8).reshape(-1, 1), cv2.COLORMAP_VIRIDIS)[:, 0, ::-1]
    img[r[ok], c[ok]] = lut[(inten * 255).astype(np.uint8)]
    ground = int(round(z_range[1] / res_m))
    cv2.line(img, (0, ground), (w - 1, ground), (70, 70, 70), 1)
    x0 = int(round(-x_range[0] / res_m))
    cv2.line(img, (x0, 0), (x0, h - 1), (120, 40, 40), 1)
    return img


def camera_strip(frame: SensorFrame, scale: int = 2) -> np.ndarray:
    """left | front | right, upscaled, with a caption; RGB."""
    cams = [frame.cameras[k] for k in ("left", "front", "right") if k in frame.cameras]
    strip = np.hstack(cams)
    strip = cv2.resize(strip, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
    cv2.putText(strip, f"{frame.weather} / {frame.daylight}  t={frame.t:.1f}s", (6, 16), cv2.FONT_HERSHEY_SIMPLEX,
                0.45, (255, 255, 255), 1, cv2.LINE_AA)
    return strip


def write_rgb(path: Path, rgb: np.ndarray) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)):
        raise OSError(f"cannot write {path}")
    return path


def write_frame(frame: SensorFrame, out_dir: Path, stem: str, ego_box=None) -> list[Path]:
    out_dir = Path(out_dir)
    paths = [write_rgb(out_dir / f"{stem}_{name}.png", img) for name, img in frame.cameras.items()]
    paths.append(write_rgb(out_dir / f"{stem}_cameras.png", camera_strip(frame)))
    paths.append(write_rgb(out_dir / f"{stem}_lidar_top.png", lidar_top_image(frame.lidar, ego_box=ego_box)))
    paths.append(write_rgb(out_dir / f"{stem}_lidar_side.png", lidar_side_image(frame.lidar)))
    paths.append(write_rgb(out_dir / f"{stem}_bev.png", bev_rgb(frame.bev, 3)))
    return paths
