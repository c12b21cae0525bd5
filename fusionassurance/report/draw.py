"""Shared drawing for figures and replays (matplotlib, headless): lanes of a
SUMO network, oriented boxes, one colour per controller."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")  # files only, never a window
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f")


def box_corners(x: float, y: float, yaw: float, length: float, width: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    hl, hw = length / 2.0, width / 2.0
    local = np.array([[hl, hw], [hl, -hw], [-hl, -hw], [-hl, hw]])
    return local @ np.array([[c, s], [-s, c]]) + np.array([x, y])


def draw_box(ax, x, y, yaw, length, width, colour, alpha=0.35, fill=True, ls="-", lw=1.0, zorder=3):
    ax.add_patch(Polygon(box_corners(x, y, yaw, length, width), closed=True, fc=colour if fill else "none",
                         ec=colour, alpha=alpha if fill else 1.0, ls=ls, lw=lw, zorder=zorder))


def draw_lanes(ax, network, bbox: tuple[float, float, float, float], sidewalks: bool = True) -> None:
    """Lane surfaces (grey) and centre lines (dashed) of the lanes inside
    bbox = (xmin, ymin, xmax, ymax)."""
    xmin, ymin, xmax, ymax = bbox
    for lane in network.lanes.values():
        pts = lane.shape
        if len(pts) < 2:
            continue
        if pts[:, 0].max() < xmin or pts[:, 0].min() > xmax or pts[:, 1].max() < ymin or pts[:, 1].min() > ymax:
            continue
        if lane.sidewalk and not sidewalks:
            continue
        colour = "#e3ddd0" if lane.sidewalk else "#cfcfcf" if lane.allows_cars else "#d8e6d0"
        ax.plot(pts[:, 0], pts[:, 1], color=colour, solid_capstyle="butt", zorder=0,
                **_width_in_data(ax, lane.width_m))
        if lane.allows_cars and not lane.internal:
            ax.plot(pts[:, 0], pts[:, 1], color="white", lw=0.6, ls=(0, (4, 4)), zorder=1)


def _width_in_data(ax, width_m: float) -> dict:
    """Line width in points for a width in metres (the axes must already
    have their limits and aspect set)."""
    fig = ax.figure
    ax.apply_aspect()
    x0, x1 = ax.get_xlim()
    w_in = fig.get_size_inches()[0] * ax.get_position().width
    pts_per_m = 72.0 * w_in / max(abs(x1 - x0), 1e-6)
    return {"linewidth": max(0.5, width_m * pts_per_m)}


def setup_bev(ax, bbox, title: str = "") -> None:
    xmin, ymin, xmax, ymax = bbox
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal", adjustable="box")
    ax.set_facecolor("#f4f1ea")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if title:
        ax.set_title(title, fontsize=10)


def save(fig, path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return str(path)
