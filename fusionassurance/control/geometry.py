"""Oriented boxes in the plane: corners, overlap test and overlap area.

Pure numpy, frame-agnostic (every argument in one frame)."""

from __future__ import annotations

import numpy as np


def box_corners(x: float, y: float, yaw: float, length: float, width: float) -> np.ndarray:
    """(4, 2) corners of a box centred at (x, y) [m], counter-clockwise."""
    c, s = np.cos(yaw), np.sin(yaw)
    hl, hw = 0.5 * length, 0.5 * width
    local = np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]])
    return np.stack([x + c * local[:, 0] - s * local[:, 1], y + s * local[:, 0] + c * local[:, 1]], axis=1)


def boxes_overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Separating-axis test for two convex quads given as (4, 2) corners."""
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=0) - poly
        for ex, ey in edges:
            axis = np.array([-ey, ex])
            pa, pb = a @ axis, b @ axis
            if pa.max() < pb.min() or pb.max() < pa.min():
                return False
    return True


def _clip(subject: list[np.ndarray], a: np.ndarray, b: np.ndarray) -> list[np.ndarray]:
    """Sutherland-Hodgman: keep the part of ``subject`` left of edge a->b."""
    def inside(p: np.ndarray) -> bool:
        return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) >= 0.0

    out: list[np.ndarray] = []
    for i, cur in enumerate(subject):
        prev = subject[i - 1]
        cin, pin = inside(cur), inside(prev)
        if cin != pin:
            d1, d2 = cur - prev, b - a
            den = d1[0] * d2[1] - d1[1] * d2[0]
            if abs(den) > 1e-12:
                t = ((a[0] - prev[0]) * d2[1] - (a[1] - prev[1]) * d2[0]) / den
                out.append(prev + t * d1)
        if cin:
            out.append(cur)
    return out


def polygon_area(poly: np.ndarray | list) -> float:
    p = np.asarray(poly)
    if len(p) < 3:
        return 0.0
    return 0.5 * abs(float(np.dot(p[:, 0], np.roll(p[:, 1], -1)) - np.dot(p[:, 1], np.roll(p[:, 0], -1))))


def overlap_area(a: np.ndarray, b: np.ndarray) -> float:
    """Area [m^2] of the intersection of two convex counter-clockwise quads."""
    if not boxes_overlap(a, b):
        return 0.0
    poly = [p for p in a]
    for i in range(len(b)):
        poly = _clip(poly, b[i], b[(i + 1) % len(b)])
        if not poly:
            return 0.0
    return polygon_area(poly)


def box_gap(a: np.ndarray, b: np.ndarray) -> float:
    """Smallest distance between two boxes' edges [m]; 0 when they overlap."""
    if boxes_overlap(a, b):
        return 0.0

    def point_seg(p: np.ndarray, s0: np.ndarray, s1: np.ndarray) -> float:
        d = s1 - s0
        t = np.clip(np.dot(p - s0, d) / max(np.dot(d, d), 1e-12), 0.0, 1.0)
        return float(np.hypot(*(p - (s0 + t * d))))

    best = np.inf
    for P, Q in ((a, b), (b, a)):
        for p in P:
            for i in range(4):
                best = min(best, point_seg(p, Q[i], Q[(i + 1) % 4]))
    return best
