"""The InterFuser safety distance, vectorised, against the straightforward
per-position loop it replaced (overlap by Sutherland-Hodgman on numpy quads),
on random scenes: same distances, same overlap areas."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fusionassurance.control.geometry import box_corners, boxes_overlap, convex_overlap_area, overlap_area, quads_overlap
from fusionassurance.control.interfuser import max_safe_distance, sweep_points
from fusionassurance.core.planner_output import Obstacle


def _clip(subject, a, b):
    def inside(p):
        return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) >= 0.0

    out = []
    for i, cur in enumerate(subject):
        prev = subject[i - 1]
        if inside(cur) != inside(prev):
            d1, d2 = cur - prev, b - a
            den = d1[0] * d2[1] - d1[1] * d2[0]
            if abs(den) > 1e-12:
                t = ((a[0] - prev[0]) * d2[1] - (a[1] - prev[1]) * d2[0]) / den
                out.append(prev + t * d1)
        if inside(cur):
            out.append(cur)
    return out


def reference_overlap(a, b):
    if not boxes_overlap(a, b):
        return 0.0
    poly = list(a)
    for i in range(4):
        poly = _clip(poly, b[i], b[(i + 1) % 4])
        if not poly:
            return 0.0
    p = np.asarray(poly)
    if len(p) < 3:
        return 0.0
    return 0.5 * abs(float(np.dot(p[:, 0], np.roll(p[:, 1], -1)) - np.dot(p[:, 1], np.roll(p[:, 0], -1))))


def reference_safe_distance(points, objects, half, thr):
    if not objects:
        return float(np.linalg.norm(points[-3])) if len(points) >= 3 else 0.0
    hl, hw = half
    obj_xy = np.array([[o.x, o.y] for o in objects])
    obj_r = np.array([0.5 * math.hypot(o.length, o.width) for o in objects])
    boxes = [box_corners(o.x, o.y, o.yaw, o.length, o.width) for o in objects]
    safe = 0.0
    for i in range(len(points) - 2):
        loc = points[i]
        ori = 0.5 * (points[i + 1] + points[i + 2]) - loc
        near = np.nonzero(np.hypot(*(obj_xy - loc).T) < obj_r + math.hypot(hl, hw))[0]
        if len(near):
            ego = box_corners(loc[0], loc[1], math.atan2(ori[1], ori[0]), 2 * hl, 2 * hw)
            if sum(reference_overlap(ego, boxes[k]) for k in near) / (4 * hl * hw) >= thr:
                break
        safe = max(safe, float(np.linalg.norm(loc)))
    return safe


def _scene(rng):
    n = int(rng.integers(2, 12))
    heading = np.cumsum(rng.normal(0.0, 0.15, n))
    step = rng.uniform(0.5, 3.0, n)
    wps = np.cumsum(np.stack([step * np.cos(heading), step * np.sin(heading)], 1), axis=0)
    objects = [Obstacle(x=float(rng.uniform(-2, 25)), y=float(rng.uniform(-5, 5)), yaw=float(rng.uniform(-math.pi, math.pi)),
                        length=float(rng.uniform(0.5, 5)), width=float(rng.uniform(0.5, 2.2)), speed=0.0)
               for _ in range(int(rng.integers(0, 8)))]
    return wps, objects


@pytest.mark.parametrize("seed", range(6))
def test_safe_distance_matches_the_per_position_loop(seed):
    rng = np.random.default_rng(seed)
    blocked = 0
    for _ in range(60):
        wps, objects = _scene(rng)
        pts = sweep_points(wps, 0.2)
        half = (4.95, 2.2)  # InterfuserConfig: ego half extent + collision buffer
        fast = max_safe_distance(pts, objects, half, 0.04)
        ref = reference_safe_distance(pts, objects, half, 0.04)
        assert fast == pytest.approx(ref, abs=1e-9)
        blocked += fast < float(np.linalg.norm(pts[-3])) - 1e-9
    assert blocked > 5  # the scenes do block the sweep, so the overlap path is exercised


def test_overlap_area_and_batch_test_match_the_reference():
    rng = np.random.default_rng(7)
    a_all, b_all, hits = [], [], 0
    for _ in range(400):
        a = box_corners(*rng.uniform(-2, 2, 2), rng.uniform(-3, 3), *rng.uniform(0.5, 5, 2))
        b = box_corners(*rng.uniform(-2, 2, 2), rng.uniform(-3, 3), *rng.uniform(0.5, 5, 2))
        assert overlap_area(a, b) == pytest.approx(reference_overlap(a, b), abs=1e-9)
        if boxes_overlap(a, b):
            assert convex_overlap_area(a, b) == pytest.approx(reference_overlap(a, b), abs=1e-9)
            hits += 1
        a_all.append(a)
        b_all.append(b)
    assert 50 < hits < 400
    assert quads_overlap(np.array(a_all), np.array(b_all)).tolist() == [boxes_overlap(a, b) for a, b in zip(a_all, b_all)]
    # a unit square inside a 2x2 one: area 1
    assert convex_overlap_area(box_corners(0, 0, 0.3, 1, 1), box_corners(0, 0, 0.3, 2, 2)) == pytest.approx(1.0)
