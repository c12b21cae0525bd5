"""Build the towns' .net.xml from their plain-XML sources with netconvert,
and check that a committed network matches its sources."""

from __future__ import annotations

import re
import subprocess
import tempfile
from pathlib import Path

from ..core.errors import ConfigError
from ..core.paths import SUMO_NETS_DIR, sumo_binary

_HEADER = re.compile(r"<!-- generated on .*?-->", re.S)


def town_names() -> list[str]:
    return sorted(p.name for p in SUMO_NETS_DIR.iterdir() if (p / f"{p.name}.netccfg").is_file())


def build_town(name: str, output: Path | None = None) -> Path:
    """Run netconvert on sumo_nets/NAME/NAME.netccfg; returns the net path."""
    folder = SUMO_NETS_DIR / name
    cfg = folder / f"{name}.netccfg"
    if not cfg.is_file():
        raise ConfigError(cfg, None, "netconvert configuration not found")
    out = output or folder / f"{name}.net.xml"
    cmd = [sumo_binary("netconvert"), "-c", cfg.name, "-o", str(Path(out).resolve())]
    proc = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=300)
    if proc.returncode != 0:
        raise ConfigError(cfg, None, f"netconvert failed: {proc.stderr.strip()[-2000:]}")
    return Path(out)


def normalised(net_xml: str) -> str:
    """Network text without netconvert's header (date, paths)."""
    return _HEADER.sub("", net_xml, count=1).strip()


def check_town(name: str) -> bool:
    """True when the committed net equals a fresh build from the sources."""
    committed = SUMO_NETS_DIR / name / f"{name}.net.xml"
    if not committed.is_file():
        return False
    with tempfile.TemporaryDirectory() as tmp:
        fresh = build_town(name, Path(tmp) / f"{name}.net.xml")
        return normalised(fresh.read_text()) == normalised(committed.read_text())
