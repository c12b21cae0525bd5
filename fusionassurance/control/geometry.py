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


def convex_overlap_area(a, b) -> float:
    """Area [m^2] of the intersection of two convex counter-clockwise
    polygons given as sequences of (x, y): Sutherland-Hodgman on plain floats
    (a tenth of the cost of the numpy version on quads), no overlap test first."""
    poly = [(float(x), float(y)) for x, y in a]
    clip = [(float(x), float(y)) for x, y in b]
    n = len(clip)
    for i in range(n):
        ax, ay = clip[i]
        bx, by = clip[(i + 1) % n]
        ex, ey = bx - ax, by - ay
        out = []
        px, py = poly[-1]
        pin = ex * (py - ay) - ey * (px - ax) >= 0.0
        for cx, cy in poly:
            cin = ex * (cy - ay) - ey * (cx - ax) >= 0.0
            if cin != pin:
                dx, dy = cx - px, cy - py
                den = dx * ey - dy * ex
                if abs(den) > 1e-12:
                    t = ((ax - px) * ey - (ay - py) * ex) / den
                    out.append((px + t * dx, py + t * dy))
            if cin:
                out.append((cx, cy))
            px, py, pin = cx, cy, cin
        poly = out
        if not poly:
            return 0.0
    if len(poly) < 3:
        return 0.0
    twice = 0.0
    qx, qy = poly[-1]
    for x, y in poly:
        twice += qx * y - qy * x
        qx, qy = x, y
    return 0.5 * abs(twice)


def quads_overlap(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``boxes_overlap`` for many pairs at once: (P, 4, 2) and (P, 4, 2)
    corners -> (P,) bool (separating-axis test on every edge normal)."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    ok = np.ones(len(a), dtype=bool)
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=1) - poly
        axes = np.stack([-edges[..., 1], edges[..., 0]], axis=-1)  # (P, 4 axes, 2)
        pa = np.einsum("pcd,pad->pac", a, axes)  # (P, 4 axes, 4 corners)
        pb = np.einsum("pcd,pad->pac", b, axes)
        ok &= ~((pa.max(-1) < pb.min(-1)) | (pb.max(-1) < pa.min(-1))).any(-1)
    return ok


def overlap_area(a: np.ndarray, b: np.ndarray) -> float:
    """Area [m^2] of the intersection of two convex counter-clockwise quads."""
    if not boxes_overlap(a, b):
        return 0.0
    return convex_overlap_area(a, b)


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
