"""The options the world gives SUMO are one table (``SUMO_FLAGS``), and the
manual's "SUMO options" table lists each of them with its value."""

from __future__ import annotations

import re
from pathlib import Path

from fusionassurance.world.simulation import SUMO_FLAGS, World, WorldConfig

MANUAL = Path(__file__).resolve().parents[2] / "docs" / "reference.md"


def _manual_rows() -> dict[str, str]:
    text = MANUAL.read_text()
    section = text[text.index("### SUMO options"):]
    section = section[: section.index("\n## ")]
    return dict(re.findall(r"^\| `(--[\w.-]+)` \| `([^`]*)` \|", section, re.M))


def test_the_manual_lists_every_option_with_its_value():
    assert _manual_rows() == {flag: value for flag, value, _why in SUMO_FLAGS}
    assert all(why.strip() for _f, _v, why in SUMO_FLAGS)


def test_the_command_carries_the_table_with_the_config_filled_in(town01_net, town01_info):
    world = World.__new__(World)  # the command only: no SUMO started
    world.cfg, world.net, world.seed, world.town = WorldConfig(contact_stop_s=7.5), town01_net, 3, town01_info
    world.signals_rebuilt = []  # a town: its signals as given
    cmd = world.sumo_command()
    assert cmd[1:5] == ["-n", str(town01_net.path), "--seed", "3"]
    pairs = dict(zip(cmd[5::2], cmd[6::2]))
    assert pairs["--collision.stoptime"] == "7.5" and pairs["--step-length"] == "0.05"
    assert pairs["--ignore-junction-blocker"] == "-1.0" and pairs["--time-to-teleport"] == "-1"
    assert all(flag in pairs for flag, _v, _w in SUMO_FLAGS)
