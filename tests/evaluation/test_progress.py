"""The batch progress display: plain lines off a terminal, a live bar with
the running routes and an ETA on one."""

from __future__ import annotations

import io

from fusionassurance.evaluation.progress import Progress, fmt_s


def test_plain_lines_when_not_a_terminal():
    buf = io.StringIO()
    p = Progress(2, stream=buf)
    assert not p.tty
    p.started("a", "r1 expert seed 1")
    p.tick()
    p.finished("a", "r1 expert seed 1: completed")
    p.close()
    assert buf.getvalue() == "[1/2] r1 expert seed 1: completed\n"  # no control characters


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
    assert "\r\x1b[2K[1/4] r1 expert seed 1: completed\n" in out  # the line is printed above the bar
    p.close()
    assert buf.getvalue().endswith("\r\x1b[2K")
    assert fmt_s(3725) == "1h02m" and fmt_s(65) == "1m05s" and fmt_s(4.4) == "4s"
