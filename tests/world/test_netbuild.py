"""Every committed town network equals a fresh netconvert build of its sources."""

from __future__ import annotations

import pytest

from fusionassurance.core.errors import ConfigError
from fusionassurance.world import netbuild

TOWNS = netbuild.town_names()


def test_towns_found():
    assert "town01" in TOWNS
    assert TOWNS == sorted(TOWNS)


@pytest.mark.parametrize("name", TOWNS)
def test_check_town(name):
    assert netbuild.check_town(name) is True


def test_check_detects_a_change(tmp_path, monkeypatch):
    # a copy of town01 whose committed net differs from its sources by one speed
    import shutil

    src = netbuild.SUMO_NETS_DIR / "town01"
    dst = tmp_path / "town01"
    shutil.copytree(src, dst)
    net = dst / "town01.net.xml"
    text = net.read_text()
    assert 'speed="13.89"' in text
    net.write_text(text.replace('speed="13.89"', 'speed="13.90"', 1))
    monkeypatch.setattr(netbuild, "SUMO_NETS_DIR", tmp_path)
    assert netbuild.town_names() == ["town01"]
    assert netbuild.check_town("town01") is False
    net.unlink()
    assert netbuild.check_town("town01") is False  # no committed net: not OK either
    built = netbuild.build_town("town01")
    assert built == net and netbuild.check_town("town01") is True


def test_normalised_drops_the_header():
    a = '<?xml version="1.0"?>\n<!-- generated on 2024-01-01 by Eclipse SUMO netconvert\n paths -->\n<net/>'
    b = '<?xml version="1.0"?>\n<!-- generated on 2025-06-30 elsewhere -->\n<net/>'
    assert netbuild.normalised(a) == netbuild.normalised(b)
    assert netbuild.normalised(a) != netbuild.normalised(b.replace("<net/>", "<net x='1'/>"))


def test_unknown_town_build():
    with pytest.raises(ConfigError, match="netconvert configuration not found"):
        netbuild.build_town("no_such_town")
