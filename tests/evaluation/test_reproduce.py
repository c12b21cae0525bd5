"""runner.py reproduce: a record is driven again and its trace hash compared;
one that no longer comes out of today's code is named stale."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from fusionassurance import numerics
from fusionassurance.errors import ConfigError
from fusionassurance.evaluation import batch
from fusionassurance.evaluation.reproduce import reproduce
from fusionassurance.paths import REPO_ROOT
from fusionassurance.world.route import load_routes

ROUTE = """
id = "short"
town = "town01"
via_edges = ["sw_s", "s_c"]
depart_pos_m = 120.0
density = 0.0
seed = 4
"""


@pytest.fixture(scope="module")
def batch_dir(tmp_path_factory):
    root = tmp_path_factory.mktemp("repro")
    (root / "scen").mkdir()
    (root / "scen" / "short.toml").write_text(ROUTE)
    tasks = batch.plan_tasks(load_routes(root / "scen"), "expert,oracle-pid", 1, None, root / "made", traces=False)
    batch.run_local(tasks, workers=2, progress=lambda _: None)
    assert batch.expected_complete(tasks)
    return root


def test_todays_records_reproduce_and_a_changed_one_is_named_stale(batch_dir, tmp_path):
    res = reproduce(batch_dir / "made", tmp_path / "a", scenarios=batch_dir / "scen", workers=2)
    assert (res["checked"], res["reproduced"], res["stale"], res["not_comparable"]) == (2, 2, [], [])
    assert {r["agent"] for r in res["records"]} == {"expert", "oracle-pid"}
    assert all(r["same_scores"] and r["comparable"] for r in res["records"])
    assert json.loads((tmp_path / "a" / "reproduce.json").read_text())["reproduced"] == 2
    # a record whose drive today's code does not give (here: another trace hash) is stale;
    # one of unknown kernels (no numerics fingerprint, as before records carried one) differs but is not called stale
    made = batch_dir / "made" / "records"
    changed = tmp_path / "changed"
    (changed / "records").mkdir(parents=True)
    for p in made.glob("*.json"):
        rec = json.loads(p.read_text())
        if rec["agent"] == "expert":
            rec["trace_sha256"] = "0" * 64
        else:
            rec["trace_sha256"], rec["numerics"] = "0" * 64, None
        (changed / "records" / p.name).write_text(json.dumps(rec))
    res = reproduce(changed, tmp_path / "b", scenarios=batch_dir / "scen", workers=2)
    assert res["reproduced"] == 0
    assert res["stale"] == ["short__expert__s4.json"]
    assert res["not_comparable"] == ["short__oracle-pid__s4.json"]
    (pid,) = [r for r in res["records"] if r["agent"] == "oracle-pid"]
    assert pid["same"] == {"agent_config": True, "world": True, "numerics": False}


def test_bad_input_names_the_record_and_field(batch_dir, tmp_path):
    with pytest.raises(ConfigError, match="no such record"):
        reproduce(batch_dir / "made", tmp_path / "x", names=["nope"], scenarios=batch_dir / "scen")
    bad = tmp_path / "bad" / "records"
    bad.mkdir(parents=True)
    rec = json.loads(next((batch_dir / "made" / "records").glob("*expert*.json")).read_text())
    (bad / "r.json").write_text(json.dumps({**rec, "route_id": "elsewhere"}))
    with pytest.raises(ConfigError) as exc:
        reproduce(tmp_path / "bad", tmp_path / "y", scenarios=batch_dir / "scen")
    assert exc.value.field == "route_id" and "r.json" in str(exc.value)
    with pytest.raises(ConfigError, match="another folder"):
        reproduce(batch_dir / "made", batch_dir / "made", scenarios=batch_dir / "scen")


def _fingerprint_in_fresh_process(**env) -> dict:
    clean = {k: v for k, v in os.environ.items() if k not in numerics.PINNED_VARS}
    code = "import fusionassurance, numpy, json; from fusionassurance import numerics; print(json.dumps(numerics.fingerprint()))"
    out = subprocess.run([sys.executable, "-c", code], env={**clean, **env}, cwd=REPO_ROOT, capture_output=True,
                         text=True, check=True)
    return json.loads(out.stdout)


def test_the_package_caps_the_kernels_before_numpy_loads_and_keeps_a_users_setting():
    fp = _fingerprint_in_fresh_process()
    assert fp["env"] == {k: numerics.caps().get(k) for k in numerics.PINNED_VARS}
    assert fp["signature"] == numerics.signature()  # the test process is capped the same way
    if "X86_V3" not in fp["numpy_simd"]:
        pytest.skip("this CPU has no AVX2 dispatch in numpy to turn off")
    # a variable the user set stays, and the fingerprint says what numpy then uses
    mine = _fingerprint_in_fresh_process(NPY_DISABLE_CPU_FEATURES="X86_V3")
    assert mine["env"]["NPY_DISABLE_CPU_FEATURES"] == "X86_V3"
    assert "X86_V3" not in mine["numpy_simd"] and mine["signature"] != fp["signature"]
