"""How much does a route's outcome depend on the numerical kernels it ran on?

The records of results/paper made before the numerics fingerprint (commit
1c82a3f, machines of unknown kernels) against the same tasks driven again
under the AVX2 caps (records with a `numerics` field): the same code (up to
changes that do not alter driving), the same seeds, only the rounding differs.
Per row: traces that came out identical, outcome flips, the mean |DS| change
per route and the row means either way.

    .venv/bin/python results/paper/kernels.py [OLD_COMMIT]
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
OLD = sys.argv[1] if len(sys.argv) > 1 else "1c82a3f"


def old_record(name: str) -> dict | None:
    out = subprocess.run(["git", "show", f"{OLD}:results/paper/records/{name}"], cwd=REPO, capture_output=True,
                         text=True)
    return json.loads(out.stdout) if out.returncode == 0 else None


rows: dict[str, list[tuple[dict, dict]]] = {}
for p in sorted((HERE / "records").glob("*.json")):
    new = json.loads(p.read_text())
    if not isinstance(new.get("numerics"), dict):
        continue  # not driven again yet
    old = old_record(p.name)
    if old is None or isinstance(old.get("numerics"), dict):
        continue
    rows.setdefault(new["agent"], []).append((old, new))

print(f"old records: {OLD}; new: results/paper/records with a numerics fingerprint\n")
print("| row | pairs | identical traces | outcome changed | mean abs DS change per route | DS old -> new | RC old -> new |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for agent, pairs in rows.items():
    n = len(pairs)
    same = sum(o["trace_sha256"] == w["trace_sha256"] for o, w in pairs)
    flips = sum(o["status"] != w["status"] for o, w in pairs)
    dds = sum(abs(o["driving_score"] - w["driving_score"]) for o, w in pairs) / n
    ds_o, ds_n = (sum(r["driving_score"] for r in side) / n for side in zip(*pairs))
    rc_o, rc_n = (sum(r["route_completion"] for r in side) / n for side in zip(*pairs))
    print(f"| {agent} | {n} | {same} | {flips} | {dds:.1f} | {ds_o:.1f} -> {ds_n:.1f} | {rc_o:.1f} -> {rc_n:.1f} |")
