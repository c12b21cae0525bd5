"""Plain 2-D geometry on numpy arrays: polylines and oriented boxes.
Pure functions, no SUMO."""

from __future__ import annotations

import math

import numpy as np


def wrap_angle(a: float | np.ndarray) -> float | np.ndarray:
    """Wrap to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi if isinstance(a, np.ndarray) else (a + math.pi) % (2.0 * math.pi) - math.pi


def polyline_length(points: np.ndarray) -> np.ndarray:
    """Cumulative arc length (N,) of an (N, 2) polyline, starting at 0."""
    if len(points) < 2:
        return np.zeros(len(points))
    seg = np.hypot(*np.diff(points, axis=0).T)
    return np.concatenate([[0.0], np.cumsum(seg)])


def dedupe(points: np.ndarray, eps: float = 1e-3) -> np.ndarray:
    """Drop consecutive points closer than eps."""
    if len(points) < 2:
        return points
    keep = [0]
    for i in range(1, len(points)):
        if np.hypot(*(points[i] - points[keep[-1]])) > eps:
            keep.append(i)
    return points[keep]


def resample(points: np.ndarray, spacing: float) -> tuple[np.ndarray, np.ndarray]:
    """Resample a polyline at a fixed spacing; returns (points, s)."""
    s = polyline_length(points)
    n = max(2, int(math.floor(s[-1] / spacing)) + 1)
    s_new = np.linspace(0.0, (n - 1) * spacing, n)
    if s_new[-1] < s[-1] - 1e-6:
        s_new = np.append(s_new, s[-1])
    x = np.interp(s_new, s, points[:, 0])
    y = np.interp(s_new, s, points[:, 1])
    return np.stack([x, y], axis=1), s_new


def project(points: np.ndarray, s: np.ndarray, p: np.ndarray, lo: int = 0, hi: int | None = None) -> tuple[float, float, int]:
    """Project p onto the polyline segments [lo, hi). Returns
    (arc length s, signed lateral offset (left +), segment index)."""
    hi = len(points) - 1 if hi is None else min(hi, len(points) - 1)
    lo = max(0, min(lo, hi - 1))
    a = points[lo:hi]
    b = points[lo + 1:hi + 1]
    ab = b - a
    l2 = np.maximum((ab**2).sum(axis=1), 1e-12)
    t = np.clip(((p - a) * ab).sum(axis=1) / l2, 0.0, 1.0)
    q = a + ab * t[:, None]
    d2 = ((p - q) ** 2).sum(axis=1)
    k = int(np.argmin(d2))
    cross = ab[k, 0] * (p[1] - a[k, 1]) - ab[k, 1] * (p[0] - a[k, 0])
    lat = math.copysign(math.sqrt(d2[k]), cross)
    seg = lo + k
    return float(s[seg] + t[k] * (s[seg + 1] - s[seg])), lat, seg


def box_corners(x: float, y: float, yaw: float, length: float, width: float) -> np.ndarray:
    """(4, 2) corners of an oriented box centred at (x, y)."""
    c, s_ = math.cos(yaw), math.sin(yaw)
    hl, hw = length / 2.0, width / 2.0
    local = np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]])
    rot = np.array([[c, -s_], [s_, c]])
    return local @ rot.T + np.array([x, y])


def boxes_overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Separating-axis test for two convex quads given as (4, 2) corners."""
    for poly in (a, b):
        for i in range(4):
            edge = poly[(i + 1) % 4] - poly[i]
            axis = np.array([-edge[1], edge[0]])
            pa = a @ axis
            pb = b @ axis
            if pa.max() < pb.min() or pb.max() < pa.min():
                return False
    return True


def boxes_corners(x: np.ndarray, y: np.ndarray, yaw: np.ndarray, length: np.ndarray, width: np.ndarray) -> np.ndarray:
    """(N, 4, 2) corners of N oriented boxes, in ``box_corners``' order."""
    x, y, yaw, length, width = (np.asarray(v, np.float64).reshape(-1) for v in (x, y, yaw, length, width))
    c, s_ = np.cos(yaw), np.sin(yaw)
    lx = np.array([1.0, -1.0, -1.0, 1.0])[None, :] * (length / 2.0)[:, None]
    ly = np.array([1.0, 1.0, -1.0, -1.0])[None, :] * (width / 2.0)[:, None]
    return np.stack([x[:, None] + lx * c[:, None] - ly * s_[:, None], y[:, None] + lx * s_[:, None] + ly * c[:, None]],
                    axis=-1)


def overlap_depths(a: np.ndarray, bs: np.ndarray) -> np.ndarray:
    """Penetration depth [m] of convex quad ``a`` (4, 2) into each of the
    quads ``bs`` (N, 4, 2): the smallest overlap of their projections over
    the four edge normals (separating-axis theorem), 0 where they do not
    overlap. It is the shortest translation that separates the pair."""
    bs = np.asarray(bs, np.float64).reshape(-1, 4, 2)
    if not len(bs):
        return np.zeros(0)
    ea = np.stack([a[1] - a[0], a[2] - a[1]])  # (2, 2)
    eb = np.stack([bs[:, 1] - bs[:, 0], bs[:, 2] - bs[:, 1]], axis=1)  # (N, 2, 2)
    axes = np.concatenate([np.broadcast_to(ea, (len(bs), 2, 2)), eb], axis=1)  # (N, 4, 2)
    axes = axes / np.maximum(np.linalg.norm(axes, axis=-1, keepdims=True), 1e-12)
    pa = np.einsum("kd,nad->nak", a, axes)  # (N, 4 axes, 4 corners)
    pb = np.einsum("nkd,nad->nak", bs, axes)
    ov = np.minimum(pa.max(-1), pb.max(-1)) - np.maximum(pa.min(-1), pb.min(-1))  # (N, 4)
    return np.maximum(ov.min(axis=1), 0.0)


def separation(a: np.ndarray, b: np.ndarray) -> tuple[float, np.ndarray]:
    """The smallest translation that takes convex quad ``a`` (4, 2) out of
    quad ``b``: its length (the penetration depth, 0 when they do not
    overlap) and unit direction (a push on ``a``, away from ``b``)."""
    best, axis_best = math.inf, np.zeros(2)
    for poly in (a, b):
        for i in range(2):
            e = poly[i + 1] - poly[i]
            n = np.array([-e[1], e[0]])
            n = n / max(float(np.hypot(*n)), 1e-12)
            pa, pb = a @ n, b @ n
            ov = min(pa.max(), pb.max()) - max(pa.min(), pb.min())
            if ov <= 0.0:
                return 0.0, np.zeros(2)
            if ov < best:
                best, axis_best = ov, (n if (a.mean(0) - b.mean(0)) @ n >= 0.0 else -n)
    return float(best), axis_best
