"""runner.py bench batch: the same routes as whole batches, once per
(backend, workers), with the wall time, the throughput against the first
configuration's, and whether every configuration drove the same traces."""

from __future__ import annotations

import pytest

from fusionassurance.core.errors import ConfigError
from fusionassurance.running.scaling_bench import bench_batch, parse_configs
from short_route import SHORT_ROUTE_TOML

def test_configs_parse_and_bad_ones_name_the_option():
    assert parse_configs("local:1, local:2,ray:2") == [("local", 1), ("local", 2), ("ray", 2)]
    for bad in ("local", "gpu:2", "local:0", "local:x", ""):
        with pytest.raises(ConfigError, match="--configs"):
            parse_configs(bad)


def test_two_configurations_drive_the_same_records(tmp_path):
    (tmp_path / "short.toml").write_text(SHORT_ROUTE_TOML)
    res = bench_batch("short", "expert", "local:1,local:2", scenarios=tmp_path)
    assert res["routes"] == ["short"]
    one, two = res["configs"]
    assert (one["backend"], one["workers"], two["workers"]) == ("local", 1, 2)
    for row in (one, two):
        assert row["routes"] == 1 and row["statuses"] == {"short": "completed"}
        assert row["wall_s"] > 0 and row["routes_per_hour"] == pytest.approx(3600 / row["wall_s"], rel=0.01)
        assert row["same_traces_as_first"] is True and len(row["traces"]["short"]) == 16
    assert one["speedup_vs_first"] == 1.0
    assert two["speedup_vs_first"] == pytest.approx(two["routes_per_hour"] / one["routes_per_hour"], rel=1e-3)
