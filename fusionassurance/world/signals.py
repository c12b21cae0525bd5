"""The signal programs a network runs, checked for ones that hold links red for ever or for minutes (a program
meant to be switched by hand, as in SUMO's game networks), and the programs netconvert rebuilds for them.

SUMO runs the last program loaded for a signal. ``stuck_signals`` reads the programs and the links they control
straight from the .net.xml (no sumolib parse: it runs once per route setup); ``check-net`` reports what it finds.
On a network a user brings the world replaces each stuck program by the one ``netconvert --tls.rebuild`` builds
for it (``WorldConfig.user_net_rebuild_stuck_signals``), loaded as an additional file with its own program id,
so SUMO runs it; the network file itself is never changed, and the record names the signals replaced."""

from __future__ import annotations

import hashlib
import os
import re
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from ..core.errors import ConfigError
from ..core.paths import cache_root, sumo_binary

MAX_PHASE_S = 300.0
"""a fixed-time phase longer than this holds the other links red for minutes [s]"""
REBUILT_PROGRAM = "fa_rebuilt"
"""the program id the rebuilt programs load under"""


@dataclass(frozen=True)
class StuckSignal:
    tls_id: str
    program_id: str
    """the program SUMO runs (the last loaded)"""
    links: int
    """links it controls"""
    never_green: tuple[int, ...]
    """links no phase of it gives green"""
    longest_phase_s: float
    """its longest fixed-time phase [s] (0 for an actuated program)"""

    def why(self) -> str:
        parts = []
        if self.never_green:
            parts.append(f"{len(self.never_green)} of its {self.links} links never green ({_ranges(self.never_green)})")
        if self.longest_phase_s > MAX_PHASE_S:
            parts.append(f"a {self.longest_phase_s:.0f} s phase")
        return f"{self.tls_id} program {self.program_id}: {', '.join(parts)}"


def stuck_signals(net_path: str | Path) -> list[StuckSignal]:
    """The signals whose running program never gives a link it controls green, or holds a fixed-time phase over
    MAX_PHASE_S, sorted by id."""
    p = Path(net_path)
    st = p.stat()
    return list(_stuck(str(p.resolve()), st.st_mtime_ns, st.st_size))


@lru_cache(maxsize=8)
def _stuck(path: str, _mtime_ns: int, _size: int) -> tuple[StuckSignal, ...]:
    programs: dict[str, tuple[str, str, list[tuple[float, str]]]] = {}
    links: dict[str, set[int]] = {}
    current: list[tuple[float, str]] | None = None
    try:
        for event, el in ET.iterparse(path, events=("start", "end")):
            if event == "start" and el.tag == "tlLogic":
                current = []
                programs[el.get("id", "")] = (el.get("programID", ""), el.get("type", "static"), current)
            elif event == "start" and el.tag == "phase" and current is not None:
                current.append((float(el.get("duration", "0")), el.get("state", "")))
            elif event == "end" and el.tag == "tlLogic":
                current = None
            elif event == "start" and el.tag == "connection" and el.get("tl"):
                links.setdefault(el.get("tl", ""), set()).add(int(el.get("linkIndex", "-1")))
            if event == "end" and el.tag in ("edge", "junction", "connection"):
                el.clear()
    except (ET.ParseError, ValueError) as exc:
        raise ConfigError(path, None, f"cannot read signal programs: {exc}") from exc
    out = []
    for tls_id, (pid, kind, phases) in sorted(programs.items()):
        controlled = sorted(i for i in links.get(tls_id, ()) if i >= 0)
        never = tuple(i for i in controlled if not any(i < len(s) and s[i] in "Gg" for _, s in phases))
        longest = max((d for d, _ in phases), default=0.0) if kind == "static" else 0.0
        if never or longest > MAX_PHASE_S:
            out.append(StuckSignal(tls_id, pid, len(controlled), never, longest))
    return tuple(out)


def rebuilt_programs(net_path: str | Path, tls_ids: list[str]) -> Path:
    """An additional file with the programs ``netconvert --tls.rebuild`` builds for these signals of the network
    (program id ``REBUILT_PROGRAM``; the link indices are the network's own), cached by the network's content."""
    net_path = Path(net_path)
    digest = hashlib.sha256(net_path.read_bytes()).hexdigest()[:16]
    out = cache_root() / "signals" / f"{net_path.name.split('.')[0]}-{digest}-{_ids_digest(tls_ids)}.add.xml"
    if out.is_file():
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        rebuilt = Path(tmp) / "rebuilt.net.xml"
        proc = subprocess.run([sumo_binary("netconvert"), "-s", str(net_path), "--tls.rebuild", "--no-warnings",
                               "-o", str(rebuilt)], capture_output=True, text=True, timeout=600)
        if proc.returncode != 0:
            raise ConfigError(net_path, None, f"netconvert --tls.rebuild failed: {proc.stderr.strip()[-300:]}")
        text = rebuilt.read_text()
    logics = []
    for tls_id in tls_ids:
        m = re.search(r'<tlLogic id="' + re.escape(tls_id) + r'"[^>]*>.*?</tlLogic>', text, flags=re.S)
        if m is None:
            raise ConfigError(net_path, None, f"netconvert --tls.rebuild gave no program for signal '{tls_id}'")
        logics.append(re.sub(r'programID="[^"]*"', f'programID="{REBUILT_PROGRAM}"', m.group(0), count=1))
    tmp_out = out.with_suffix(f".{os.getpid()}.tmp")
    tmp_out.write_text("<additional>\n    " + "\n    ".join(logics) + "\n</additional>\n")
    os.replace(tmp_out, out)  # workers of a batch may race: each writes the same file whole
    return out


def _ids_digest(ids: list[str]) -> str:
    return hashlib.sha256("\n".join(sorted(ids)).encode()).hexdigest()[:8]


def _ranges(ints) -> str:
    ints = list(ints)
    out, start = [], None
    for i, k in enumerate(ints):
        if start is None:
            start = k
        if i + 1 == len(ints) or ints[i + 1] != k + 1:
            out.append(f"{start}" if start == k else f"{start}-{k}")
            start = None
    return ",".join(out)
