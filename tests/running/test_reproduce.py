"""runner.py reproduce: a record is driven again and its trace hash compared;
one that no longer comes out of today's code is named stale."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from fusionassurance.core import numerics
from fusionassurance.core.errors import ConfigError
from fusionassurance.running import batch
from fusionassurance.running.reproduce import reproduce
from fusionassurance.core.paths import REPO_ROOT
from fusionassurance.world.route import load_routes

from short_route import SHORT_ROUTE_TOML as ROUTE


@pytest.fixture(scope="module")
def batch_dir(tmp_path_factory):
    root = tmp_path_factory.mktemp("repro")
    (root / "scen").mkdir()
    (root / "scen" / "short.toml").write_text(ROUTE)
    tasks = batch.plan_tasks(load_routes(root / "scen"), "expert,rules-oracle-pid", 1, None, root / "made", traces=False)
    batch.run_local(tasks, workers=2, progress=lambda _: None)
    assert batch.expected_complete(tasks)
    return root


def test_todays_records_reproduce_and_a_changed_one_is_named_stale(batch_dir, tmp_path):
    res = reproduce(batch_dir / "made", tmp_path / "a", scenarios=batch_dir / "scen", workers=2)
    assert (res["checked"], res["reproduced"], res["stale"], res["not_comparable"]) == (2, 2, [], [])
    assert {r["agent"] for r in res["records"]} == {"expert", "rules-oracle-pid"}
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
    assert res["not_comparable"] == ["short__rules-oracle-pid__s4.json"]
    (pid,) = [r for r in res["records"] if r["agent"] == "rules-oracle-pid"]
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
    code = "import fusionassurance, numpy, json; from fusionassurance.core import numerics; print(json.dumps(numerics.fingerprint()))"
    out = subprocess.run([sys.executable, "-c", code], env={**clean, **env}, cwd=REPO_ROOT, capture_output=True,
                         text=True, check=True)
    return json.loads(out.stdout)


def test_the_package_caps_the_kernels_before_numpy_loads_and_keeps_a_users_setting():
    fp = _fingerprint_in_fresh_process()
    assert fp["env"] == {k: numerics.caps().get(k) for k in numerics.PINNED_VARS}
    assert fp["signature"] == numerics.signature(torch=False)  # the test process is capped the same way
    if "X86_V3" not in fp["numpy_simd"]:
        pytest.skip("this CPU has no AVX2 dispatch in numpy to turn off")
    # a variable the user set stays, and the fingerprint says what numpy then uses
    mine = _fingerprint_in_fresh_process(NPY_DISABLE_CPU_FEATURES="X86_V3")
    assert mine["env"]["NPY_DISABLE_CPU_FEATURES"] == "X86_V3"
    assert "X86_V3" not in mine["numpy_simd"] and mine["signature"] != fp["signature"]


def test_mkl_takes_the_capped_branch_on_intel_only():
    assert numerics.mkl_branch("AVX2", "GenuineIntel", True) == "AVX2"
    assert numerics.mkl_branch("BRANCH=AVX2,STRICT", "GenuineIntel", False) == "AVX2"
    # other vendors: only COMPATIBLE is honoured, everything else is MKL's AUTO, whose kernels the CPU decides
    assert numerics.mkl_branch("AVX2", "AuthenticAMD", False) == "AUTO (AuthenticAMD)"
    assert numerics.mkl_branch("COMPATIBLE", "AuthenticAMD", True) == "COMPATIBLE"
    assert numerics.mkl_branch(None, "GenuineIntel", True) == "AUTO (GenuineIntel, AVX-512)"


def _old_record(agent_config: dict, cpu: str, avx512: bool) -> dict:
    """A record signed as before the MKL branch was part of the signature (no 'torch' field): by this process's
    caps, numpy features and machine, on the CPU named."""
    decides = {k: numerics.fingerprint(torch=False)[k] for k in ("env", "numpy_simd", "machine")}
    return {"agent_config": agent_config,
            "numerics": {"signature": numerics._sign(decides), **decides, "cpu": cpu, "avx512": avx512}}


def test_a_network_record_signs_the_mkl_branch_and_an_old_one_is_signed_again_from_its_cpu(monkeypatch):
    monkeypatch.setenv("MKL_CBWR", "AVX2")  # as the caps set it on an AVX2 machine
    monkeypatch.setattr(numerics, "_cpu_flags", lambda: {"avx2", "fma"})
    network = {"class": "x.NetworkAgent", "config": {"checkpoint_sha256": "ab", "controller_preset": "mpc"}}
    expert = {"class": "x.ExpertAgent", "config": {"target_speed": 8.0}}
    amd, intel = _old_record(network, "AMD EPYC", False), _old_record(network, "Intel(R) Xeon(R) Processor", True)
    old_expert = _old_record(expert, "AMD EPYC", False)
    # a record that ran no network keeps its signature; network records of the two vendors part
    assert numerics.signature_of(old_expert) == old_expert["numerics"]["signature"]
    assert len({numerics.signature_of(amd), numerics.signature_of(intel), old_expert["numerics"]["signature"]}) == 3
    assert numerics.mkl_branch_of(amd) == "AUTO (AuthenticAMD)" and numerics.mkl_branch_of(intel) == "AVX2"
    assert numerics.mkl_branch_of(old_expert) is None
    # this process as an AMD and as an Intel machine under the same caps: the AMD network record is kept on AMD
    # only, the Intel one on Intel only, the expert's on both
    for vendor, keeps_amd in (("AuthenticAMD", True), ("GenuineIntel", False)):
        monkeypatch.setattr(numerics, "_cpu_vendor", lambda v=vendor: v)
        assert numerics.same_kernels(amd) is keeps_amd and numerics.same_kernels(intel) is not keeps_amd
        assert numerics.same_kernels(old_expert)
        assert numerics.fingerprint(torch=False)["signature"] == old_expert["numerics"]["signature"]
        fp = numerics.fingerprint(torch=True)
        assert fp["signature"] == numerics.signature_of({"agent_config": network, "numerics": fp})
        assert fp["signature"] == numerics.signature_of(amd if keeps_amd else intel)
