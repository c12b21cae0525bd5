"""Plain polyline and oriented-box geometry."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fusionassurance.world import geometry as g


def test_wrap_angle():
    assert g.wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)
    assert g.wrap_angle(math.pi) == pytest.approx(-math.pi)
    assert g.wrap_angle(-0.1) == pytest.approx(-0.1)
    arr = g.wrap_angle(np.array([0.0, 2 * math.pi + 0.5, -4.0]))
    assert np.allclose(arr, [0.0, 0.5, -4.0 + 2 * math.pi])


def test_polyline_resample_dedupe():
    pts = np.array([[0.0, 0.0], [3.0, 0.0], [3.0, 0.0005], [3.0, 4.0]])
    assert np.allclose(g.polyline_length(pts), [0.0, 3.0, 3.0005, 7.0])
    dd = g.dedupe(pts)
    assert len(dd) == 3
    res, s = g.resample(dd, 1.0)
    assert np.allclose(s, np.arange(8.0))
    assert np.allclose(res[3], [3.0, 0.0]) and np.allclose(res[-1], [3.0, 4.0])
    res, s = g.resample(np.array([[0.0, 0.0], [2.5, 0.0]]), 1.0)
    assert np.allclose(s, [0.0, 1.0, 2.0, 2.5])  # the end point is kept


def test_project():
    pts = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])
    s = g.polyline_length(pts)
    assert g.project(pts, s, np.array([4.0, 2.0])) == pytest.approx((4.0, 2.0, 0))  # left is +
    assert g.project(pts, s, np.array([12.0, 5.0])) == pytest.approx((15.0, -2.0, 1))  # right is -
    # a window restricts the search
    s_w, lat, seg = g.project(pts, s, np.array([4.0, 2.0]), lo=1, hi=2)
    assert seg == 1 and s_w == pytest.approx(12.0) and lat == pytest.approx(6.0)


def test_boxes():
    c = g.box_corners(1.0, 2.0, math.pi / 2, 4.0, 2.0)
    assert np.allclose(sorted(map(tuple, c.round(9))), sorted([(2.0, 4.0), (0.0, 4.0), (0.0, 0.0), (2.0, 0.0)]))
    a = g.box_corners(0.0, 0.0, 0.0, 4.0, 2.0)
    assert g.boxes_overlap(a, g.box_corners(3.9, 0.0, 0.0, 4.0, 2.0))
    assert not g.boxes_overlap(a, g.box_corners(4.01, 0.0, 0.0, 4.0, 2.0))
    # corner-to-corner diamond: bounding boxes overlap, boxes do not
    assert not g.boxes_overlap(a, g.box_corners(2.0 + 0.9, 1.0 + 0.9, math.pi / 4, 1.8, 1.8))
    assert g.boxes_overlap(a, g.box_corners(2.0 + 0.5, 1.0 + 0.5, math.pi / 4, 1.8, 1.8))
    # symmetric
    b = g.box_corners(1.0, 1.5, 0.3, 2.0, 1.0)
    assert g.boxes_overlap(a, b) == g.boxes_overlap(b, a)
