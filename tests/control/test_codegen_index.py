"""The codegen index: a run after the first loads the compiled libraries
without generating their C source again, and only while they exist."""

from __future__ import annotations

import casadi as ca
import pytest

from fusionassurance.control import codegen

pytestmark = pytest.mark.skipif(codegen.compiler() is None, reason="no C compiler")


def test_an_indexed_library_loads_without_building(tmp_path, monkeypatch):
    monkeypatch.setenv("FUSIONASSURANCE_CACHE", str(tmp_path))
    x = ca.SX.sym("x")
    f = ca.Function("fa_idx_square", [x], [x * x + 1.0])
    key = codegen.index_key("test", "structure 1")
    assert codegen.indexed(key) is None  # nothing noted yet
    (built,) = codegen.compiled([f], "fa_idx_test")
    assert codegen.last_status("fa_idx_test") == "compiled"
    codegen.remember(key, {"square": ("fa_idx_test", f.name())})
    found = codegen.indexed(key)
    assert set(found) == {"square"} and float(found["square"](3.0)) == float(built(3.0)) == 10.0
    assert codegen.indexed(codegen.index_key("test", "structure 2")) is None  # another structure: another key
    for lib in tmp_path.glob("fa_idx_test_*.so"):
        lib.unlink()
    assert codegen.indexed(key) is None  # the library is gone: build again


def test_the_mpc_finds_its_functions_through_the_index(tmp_path, monkeypatch):
    """Two builds of the MPC's functions in one cache: the second comes from the index and gives the same
    numbers."""
    import numpy as np

    from fusionassurance.control import fast_mpc
    from fusionassurance.control.settings import load_preset
    from fusionassurance.control.mpc import MpcProblemSpec
    from fusionassurance.core.vehicle import VehicleParams

    monkeypatch.setenv("FUSIONASSURANCE_CACHE", str(tmp_path))
    spec = MpcProblemSpec.from_config(load_preset("mpc"), VehicleParams())
    first, status = fast_mpc.compiled_functions.__wrapped__(spec)
    assert status == "compiled" and len(list((tmp_path / "index").glob("*.json"))) == 1
    second, status = fast_mpc.compiled_functions.__wrapped__(spec)
    assert status == "compiled" and set(second) == set(first)
    x0, u = np.linspace(0.1, 0.6, 6), np.full(first["rollout"].size1_in(1), 0.1)
    assert np.array_equal(np.asarray(first["rollout"](x0, u)), np.asarray(second["rollout"](x0, u)))
