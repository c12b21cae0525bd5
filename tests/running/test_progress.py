"""The batch progress display: plain lines off a terminal, a live bar with
the running routes and an ETA on one."""

from __future__ import annotations

import io

from fusionassurance.running.progress import Progress, fmt_s


def test_plain_lines_when_not_a_terminal():
    buf = io.StringIO()
    p = Progress(2, stream=buf)
    assert not p.tty
    p.started("a", "r1 expert seed 1")
    p.tick()
    p.finished("a", "r1 expert seed 1: completed")
    p.close()
    assert buf.getvalue() == "[1/2] r1 expert seed 1: completed | ETA 0s\n"  # no control characters


def test_terminal_bar_with_running_routes_and_eta():
    buf = io.StringIO()
    p = Progress(4, stream=buf, tty=True)
    p.started("a", "r1 expert seed 1")
    p.started("b", "r2 expert seed 2")
    assert "ETA --" in p.status() and "running: r1 expert seed 1 0s, r2 expert seed 2 0s" in p.status()
    p.t0 -= 30.0  # 30 s in, one of four done: 90 s to go
    p.finished("a", "r1 expert seed 1: completed")
    s = p.status()
    assert s.startswith("[######------------------] 1/4") and "ETA 1m30s" in s and "r1" not in s.split("|")[1]
    out = buf.getvalue()
    assert "\r\x1b[2K[1/4] r1 expert seed 1: completed | ETA 1m30s\n" in out  # printed above the bar
    p.close()
    assert buf.getvalue().endswith("\r\x1b[2K")
    assert fmt_s(3725) == "1h02m" and fmt_s(65) == "1m05s" and fmt_s(4.4) == "4s"


def test_eta_from_expected_costs_scaled_by_the_finished_routes(monkeypatch):
    import fusionassurance.running.progress as progress

    now = [1000.0]
    monkeypatch.setattr(progress.time, "monotonic", lambda: now[0])
    lines: list[str] = []
    p = Progress(3, line=lines.append, costs={"a": 100.0, "b": 300.0, "c": 200.0}, workers=2)
    assert p.eta_s() == 300.0  # before any route ends: the expected work over two workers
    p.started("a", "r1")
    p.started("b", "r2")
    now[0] += 50.0
    assert p.eta_s() == (50.0 + 250.0 + 200.0) / 2  # what the running ones still need, plus the queued one
    now[0] += 150.0  # a took 200 s against its 100 s: this machine runs at half the estimate's speed
    p.finished("a", "r1: completed")
    assert p.scale() == 2.0
    assert p.eta_s() == ((600.0 - 200.0) + 400.0) / 2  # b: 600 s scaled, 200 s run; c: 400 s scaled
    assert lines == ["[1/3] r1: completed | ETA 6m40s"]
    p.started("c", "r3")
    now[0] += 1000.0  # overdue routes still count a little, never negative
    assert p.eta_s() == (0.05 * 600.0 + 0.05 * 400.0) / 2
