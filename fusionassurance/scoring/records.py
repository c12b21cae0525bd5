"""Route records: one JSON file per (route, agent, seed), written atomically."""

from __future__ import annotations

import dataclasses
import hashlib
import importlib.metadata as md
import json
import math
import os
import platform
import subprocess
import tempfile
from pathlib import Path

from ..core.paths import REPO_ROOT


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
             "casadi", "osqp", "ray", "onnxruntime")


def software_versions() -> dict:
    """Versions of what produced a record: Python, the packages that shape a
    run, and the git commit of the tree (with '-dirty' when it has local
    changes outside results/). Computed once per process."""
    global _VERSIONS
    if _VERSIONS is None:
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


# ------------------------------------------------------------ what a record signs
_SOURCE_SHA256: str | None = None


def tree_sha256(package: Path) -> str:
    """sha256 over the sorted relative paths (``package/...``, from the
    package's parent) and the bytes of every ``*.py`` file below ``package``,
    each path and its content's length framed so that no two trees hash
    alike by moving bytes between files or names."""
    package = Path(package)
    h = hashlib.sha256()
    for rel, p in sorted((p.relative_to(package.parent).as_posix(), p) for p in package.rglob("*.py")):
        data = p.read_bytes()
        h.update(rel.encode() + b"\0" + str(len(data)).encode() + b"\0")
        h.update(data)
    return h.hexdigest()


def source_sha256() -> str:
    """A fingerprint of the package's source (``tree_sha256`` of the
    ``fusionassurance`` folder this was imported from). Computed once per
    process (a batch's workers are fresh processes: each reads the tree it
    imported from)."""
    global _SOURCE_SHA256
    if _SOURCE_SHA256 is None:
        _SOURCE_SHA256 = tree_sha256(Path(__file__).resolve().parents[1])
    return _SOURCE_SHA256


def route_sha256(spec) -> str:
    """What a record signs of its route: the sha256 of the route file's bytes
    when ``spec.source`` names a readable file (``world.route.load_route_file``),
    else (a generated route, a test's) the sha256 of the spec's canonical
    content: its fields but ``source`` as sorted, compact JSON."""
    src = getattr(spec, "source", None)
    if src and not str(src).startswith("<"):
        try:
            return hashlib.sha256(Path(src).read_bytes()).hexdigest()
        except OSError:
            pass
    content = {f.name: getattr(spec, f.name) for f in dataclasses.fields(spec) if f.name != "source"}
    text = json.dumps(json_safe(content), sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def source_counts(records: list[dict]) -> dict:
    """How many records were driven by this tree's source (``source_sha256``)
    and how many by other source: another fingerprint, or none (made before
    records carried one; counted in ``other_source`` too, and apart in
    ``unknown_source``)."""
    here = source_sha256()
    unknown = sum(1 for r in records if not r.get("source_sha256"))
    other = sum(1 for r in records if r.get("source_sha256") and r.get("source_sha256") != here)
    return {"records": len(records), "this_source": len(records) - other - unknown,
            "other_source": other + unknown, "unknown_source": unknown, "source_sha256": here}


def source_line(counts: dict) -> str:
    """The sentence summary.md and paper.md carry about ``source_counts``."""
    n, m, unknown = counts.get("other_source", 0), counts.get("records", 0), counts.get("unknown_source", 0)
    return (f"{n} of {m} records were driven by other source (source_sha256 differs from this tree's"
            + (f"; {unknown} of them carry none: made before records signed their source" if unknown else "")
            + "). A resume keeps such a record when its world signature, scorer revision, route file and agent "
              "configuration are this tree's.")
