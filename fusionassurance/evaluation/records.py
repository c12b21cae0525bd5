"""Route records: one JSON file per (route, agent, seed), written atomically."""

from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path


def record_name(route_id: str, agent: str, seed: int) -> str:
    return f"{route_id}__{agent}__s{seed}.json"


def json_safe(value):
    """``value`` with every non-finite float written as the string 'inf',
    '-inf' or 'nan' (JSON has no such numbers; jq and browsers refuse them)."""
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    return value


def write_json_atomic(path: Path, data: dict) -> None:
    """Standard JSON (see ``json_safe``), written to a temporary file and renamed."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=path.name, suffix=".tmp", dir=path.parent)
    with os.fdopen(fd, "w") as fh:
        json.dump(json_safe(data), fh, indent=1, sort_keys=True, allow_nan=False)
        fh.write("\n")
    os.replace(tmp, path)


def read_records(directory: Path) -> list[dict]:
    out = []
    for p in sorted(Path(directory).glob("records/*.json")):
        with open(p) as fh:
            out.append(json.load(fh))
    return out


_VERSIONS: dict | None = None
_PACKAGES = ("fusionassurance-sumo", "eclipse-sumo", "libsumo", "numpy", "scipy", "pandas", "pyarrow", "torch",
             "casadi", "osqp", "ray")


def software_versions() -> dict:
    """Versions of what produced a record: Python, the packages that shape a
    run, and the git commit of the tree (with '-dirty' when it has local
    changes outside results/). Computed once per process."""
    global _VERSIONS
    if _VERSIONS is None:
        import importlib.metadata as md
        import platform
        import subprocess

        from ..paths import REPO_ROOT

        out = {"python": platform.python_version()}
        for name in _PACKAGES:
            try:
                out[name] = md.version(name)
            except md.PackageNotFoundError:
                out[name] = None
        try:
            commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO_ROOT, capture_output=True, text=True,
                                    timeout=10).stdout.strip()
            # results/ is what batches write: a batch writing into a committed results folder is not a code change
            dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", ".", ":!results"],
                                   cwd=REPO_ROOT, capture_output=True, text=True, timeout=10).stdout.strip()
            out["git_commit"] = commit + ("-dirty" if commit and dirty else "")
        except (OSError, subprocess.SubprocessError):
            out["git_commit"] = ""
        _VERSIONS = out
    return dict(_VERSIONS)
