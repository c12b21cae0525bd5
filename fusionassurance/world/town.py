"""Town metadata (sumo_nets/<town>/town.toml): traffic counts and split."""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path

from ..core.errors import ConfigError
from ..core.paths import SUMO_NETS_DIR

#: background traffic per metre of car lane for networks without a town.toml: a quarter of town01's (100
#: vehicles on ~4.8 km of car lanes), where SUMO's own traffic still flows on OSM networks, whose junctions
#: (joined clusters, actuated signals with turn phases) are far denser than the towns': `runner.py traffic NET
#: --density 1,0.5,0.25` at town01's rate gave SUMO's cars 18-42 % of the limit and 33-66 % of them standing on
#: osm_city, bs (signals rebuilt) and DRT, a quarter of it 51-88 % and 5-34 % (results/user-nets/README.md)
VEHICLES_PER_M = 1.0 / 192.0
CYCLISTS_PER_VEHICLE = 0.12
PEDESTRIANS_PER_VEHICLE = 0.4


@dataclass(frozen=True)
class TownInfo:
    name: str
    net_path: Path
    vehicles: int
    """background cars and vans at density 1"""
    cyclists: int
    pedestrians: int
    split: str = "eval"
    title: str = ""
    character: str = ""
    additional: Path | None = None


def load_town(name: str) -> TownInfo:
    path = SUMO_NETS_DIR / name / "town.toml"
    if not path.is_file():
        raise ConfigError(path, None, f"town '{name}' not found")
    with open(path, "rb") as fh:
        data = tomllib.load(fh)
    for key in ("vehicles", "cyclists", "pedestrians"):
        if not isinstance(data.get(key), int) or data[key] < 0:
            raise ConfigError(path, key, "must be a non-negative integer")
    add = data.get("additional")
    return TownInfo(
        name=name, net_path=path.parent / f"{name}.net.xml", vehicles=data["vehicles"],
        cyclists=data["cyclists"], pedestrians=data["pedestrians"], split=data.get("split", "eval"),
        title=data.get("title", ""), character=data.get("character", ""),
        additional=(path.parent / add) if add else None,
    )


def net_name(net_path: Path) -> str:
    """A user network's name: its file name without .net.xml."""
    return Path(net_path).name.split(".")[0]


def town_for_net(net_path: Path, car_lane_length_m: float) -> TownInfo:
    """Traffic counts for a user's network, scaled by its car-lane length."""
    veh = max(5, int(round(car_lane_length_m * VEHICLES_PER_M)))
    return TownInfo(name=net_name(net_path), net_path=net_path, vehicles=veh,
                    cyclists=int(round(veh * CYCLISTS_PER_VEHICLE)),
                    pedestrians=int(round(veh * PEDESTRIANS_PER_VEHICLE)), split="user")
