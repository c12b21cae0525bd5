"""Route records: one JSON file per (route, agent, seed), written atomically."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path


def record_name(route_id: str, agent: str, seed: int) -> str:
    return f"{route_id}__{agent}__s{seed}.json"


def write_json_atomic(path: Path, data: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=path.name, suffix=".tmp", dir=path.parent)
    with os.fdopen(fd, "w") as fh:
        json.dump(data, fh, indent=1, sort_keys=True)
        fh.write("\n")
    os.replace(tmp, path)


def read_records(directory: Path) -> list[dict]:
    out = []
    for p in sorted(Path(directory).glob("records/*.json")):
        with open(p) as fh:
            out.append(json.load(fh))
    return out
