"""The static scene built from a network: geometry helpers, deterministic
structures that keep off the roads, signals and stop signs where SUMO has
them, and ground windows that agree wherever they overlap."""

from __future__ import annotations

import numpy as np
import pytest

from fusionassurance.sensors.scene import Ground, Kind, StaticScene, dashes, lane_polygon, offset_polyline, scene_for


def test_offset_polyline_and_lane_polygon():
    line = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])
    left = offset_polyline(line, 1.0)
    np.testing.assert_allclose(left[0], [0.0, 1.0])
    np.testing.assert_allclose(left[1], [9.0, 1.0], atol=1e-9)  # mitred inner corner
    np.testing.assert_allclose(left[2], [9.0, 10.0])
    poly = lane_polygon(np.array([[0.0, 0.0], [20.0, 0.0]]), 3.5)
    x, y = poly[:, 0], poly[:, 1]
    area = 0.5 * abs(np.dot(x, np.roll(y, 1)) - np.dot(y, np.roll(x, 1)))
    assert area == pytest.approx(70.0)
    d = dashes(np.array([[0.0, 0.0], [40.0, 0.0]]), 3.0, 5.0)
    assert len(d) == 5 and all(np.hypot(*(p[-1] - p[0])) == pytest.approx(3.0) for p in d)


def test_scene_is_a_function_of_the_network(town01_net):
    a, b = StaticScene(town01_net), StaticScene(town01_net)
    np.testing.assert_array_equal(a.prisms.cx, b.prisms.cx)
    np.testing.assert_array_equal(a.prisms.z1, b.prisms.z1)
    assert scene_for(town01_net) is scene_for(town01_net)  # cached


def test_buildings_stand_off_the_roads_and_sidewalks(town01_net):
    scene = scene_for(town01_net)
    p = scene.prisms
    b = np.nonzero(p.kind == Kind.BUILDING)[0]
    assert len(b) > 40
    assert (p.z1[b] >= 4.0).all() and (p.z1[b] <= 16.0).all()
    # every building corner and centre lies on plain ground (no road, sidewalk or marking)
    corners = p.take(b).corners_xy()
    for k, i in enumerate(b):
        for x, y in np.vstack([corners[k], [[p.cx[i], p.cy[i]]]]):
            win = scene.window_at(x, y)
            c, r = (win.world_to_px() @ np.array([x, y, 1.0]))[:2]
            assert win.labels[int(round(r)), int(round(c))] == 0, (i, x, y)
    # and no two buildings overlap: a building's centre is inside no other footprint
    from fusionassurance.world.geometry import boxes_overlap

    for k in range(len(b)):
        for j in range(k + 1, len(b)):
            assert not boxes_overlap(corners[k], corners[j])


def test_signals_and_stop_signs_follow_sumo(town01_net):
    scene = scene_for(town01_net)
    sig = scene.signals
    tls_lanes = {(t, l) for t, l in zip(sig.tls_id, sig.lane_id)}
    # every incoming car lane of each signal has a head; town01: T 's' (3 arms) and crossroads 'c' (4)
    assert {t for t, _ in tls_lanes} == {"s", "c"}
    assert sum(t == "s" for t, _ in tls_lanes) == 3 and sum(t == "c" for t, _ in tls_lanes) == 4
    assert len(sig.tls_id) == 14  # an overhead head per lane plus a low one on the pole
    # heads stand just past the stop line, facing the approaching traffic
    i = sig.lane_id.index("sw_s_1")
    assert sig.xyz[i][0] == pytest.approx(187.5 + 0.8, abs=0.01) and sig.xyz[i][1] == pytest.approx(-1.75)
    assert np.cos(sig.facing[i]) == pytest.approx(-1.0)
    assert scene.tls_links[("s", 5)] == "sw_s_1"
    # stop signs at the stop-controlled approaches (all-way 'n' has three, the minor arm at 'w' one)
    assert sorted(scene.stop_signs.junction_id) == ["n", "n", "n", "w"]
    assert (scene.prisms.kind == Kind.SIGN).sum() == 4


def test_ground_labels_and_windows_agree(town01_net):
    scene = scene_for(town01_net)
    pts = np.array([[100.0, -1.75], [100.0, -4.5], [100.0, 0.0], [100.0, -20.0], [200.0, 200.0]])
    expect = [Ground.DRIVABLE, Ground.SIDEWALK, Ground.LANE_YELLOW, 0, Ground.DRIVABLE]
    w1, w2 = scene.window_at(90.0, 0.0), scene.window_at(120.0, 10.0)
    assert (w1.x0, w1.y1) != (w2.x0, w2.y1)
    for (x, y), bits in zip(pts, expect):
        vals = []
        for w in (w1, w2, scene.window_at(x, y)):
            c, r = (w.world_to_px() @ np.array([x, y, 1.0]))[:2]
            r, c = int(round(r)), int(round(c))
            if 0 <= r < w.labels.shape[0] and 0 <= c < w.labels.shape[1]:
                vals.append(int(w.labels[r, c]))
        assert len(set(vals)) == 1, (x, y, vals)
        assert (vals[0] & int(bits)) == int(bits) if bits else vals[0] == 0


def test_every_town_builds(town01_net):
    from fusionassurance.core.paths import SUMO_NETS_DIR
    from fusionassurance.world.network import RoadNetwork

    for town in ("town02", "town04", "train01"):
        scene = StaticScene(RoadNetwork(SUMO_NETS_DIR / town / f"{town}.net.xml"))
        assert len(scene.prisms) > 10
        assert len(scene.prisms_near(float(scene.prisms.cx[0]), float(scene.prisms.cy[0]), 5.0)) >= 1
        win = scene.window_at(float(scene.prisms.cx[0]), float(scene.prisms.cy[0]))
        assert (win.labels & Ground.DRIVABLE).any()
