"""Batch progress: one line per finished route (with the ETA), and on a
terminal a live status line with the routes running, how long each has run,
and the ETA. With ``costs`` (each task's expected wall seconds,
``cost.estimates``) the ETA exists from the start and is the expected work
left, scaled by how the finished routes compared with their estimates;
without, it is the batch's throughput so far."""

from __future__ import annotations

import shutil
import sys
import time
from typing import Callable, TextIO


def fmt_s(s: float) -> str:
    s = int(round(max(s, 0.0)))
    h, rem = divmod(s, 3600)
    m, sec = divmod(rem, 60)
    return f"{h}h{m:02d}m" if h else (f"{m}m{sec:02d}s" if m else f"{sec}s")


class Progress:
    """``line`` (if given) receives every message instead of the stream, and
    no bar is drawn: tests and callers that log use it."""

    BAR = 24

    def __init__(self, total: int, line: Callable[[str], None] | None = None, stream: TextIO | None = None,
                 tty: bool | None = None, min_redraw_s: float = 0.5, costs: dict[str, float] | None = None,
                 workers: int = 1):
        self.total = total
        self.costs = dict(costs or {})
        """task key -> expected wall seconds"""
        self.workers = max(1, int(workers))
        self.expected = ""
        """the line saying what the batch is expected to cost (``batch.reporter``)"""
        self._est_done = 0.0
        self._wall_done = 0.0
        self.line = line
        self.stream = stream or sys.stdout
        self.tty = (line is None and bool(getattr(self.stream, "isatty", lambda: False)())) if tty is None else tty
        self.t0 = time.monotonic()
        self.done = 0
        self.running: dict[str, tuple[str, float]] = {}
        self.min_redraw_s = min_redraw_s
        self._last_draw = 0.0
        self._drawn = False

    # ------------------------------------------------------------ events
    def message(self, text: str) -> None:
        if self.line is not None:
            self.line(text)
            return
        self._clear()
        print(text, file=self.stream, flush=True)
        self._draw(force=True)

    def started(self, key: str, label: str) -> None:
        self.running[key] = (label, time.monotonic())
        self._draw(force=True)

    def finished(self, key: str, text: str) -> None:
        run = self.running.pop(key, None)
        self.done += 1
        if key in self.costs:
            self._est_done += self.costs.pop(key)
            self._wall_done += time.monotonic() - run[1] if run else 0.0
        eta = self.eta_s()
        left = f" | ETA {fmt_s(eta)}" if eta is not None and self.done < self.total else ""
        self.message(f"[{self.done}/{self.total}] {text}{left}")

    def tick(self) -> None:
        self._draw()

    def close(self) -> None:
        if self.tty and self._drawn:
            self._clear()

    # -------------------------------------------------------------- view
    def scale(self) -> float:
        """How long the finished routes took against their estimates (1 before any)."""
        return self._wall_done / self._est_done if self._est_done > 0 and self._wall_done > 0 else 1.0

    def eta_s(self) -> float | None:
        if self.costs:
            now, r = time.monotonic(), self.scale()
            left = 0.0
            for key, cost in self.costs.items():  # the queued and the running ones
                ran = now - self.running[key][1] if key in self.running else 0.0
                left += max(cost * r - ran, 0.05 * cost * r)
            return left / self.workers
        if not self.done:
            return None
        return (time.monotonic() - self.t0) / self.done * (self.total - self.done)

    def status(self) -> str:
        frac = self.done / self.total if self.total else 1.0
        fill = int(round(frac * self.BAR))
        eta = self.eta_s()
        now = time.monotonic()
        runs = ", ".join(f"{label} {fmt_s(now - t0)}" for label, t0 in sorted(self.running.values(), key=lambda v: v[1]))
        return (f"[{'#' * fill}{'-' * (self.BAR - fill)}] {self.done}/{self.total} "
                f"elapsed {fmt_s(now - self.t0)} ETA {fmt_s(eta) if eta is not None else '--'}"
                + (f" | running: {runs}" if runs else ""))

    def _draw(self, force: bool = False) -> None:
        if not self.tty:
            return
        now = time.monotonic()
        if not force and now - self._last_draw < self.min_redraw_s:
            return
        self._last_draw = now
        width = shutil.get_terminal_size((120, 20)).columns
        self.stream.write("\r\x1b[2K" + self.status()[: max(20, width - 1)])
        self.stream.flush()
        self._drawn = True

    def _clear(self) -> None:
        if self.tty and self._drawn:
            self.stream.write("\r\x1b[2K")
            self.stream.flush()
