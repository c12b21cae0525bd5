"""The world's settings, in one place: the SUMO session (``WorldConfig``),
how background road users yield to the ego (``YieldSettings``, used by
``world.yielding``) and what a contact does (``ContactSettings``, used by
``world.contact``). Each field has its unit and bounds; ``load_world_settings``
reads them from a TOML table (``runner.py settings world`` prints the defaults
as TOML, ``runner.py evaluate --settings FILE`` drives with a file's values).

The defaults are the world of ``WORLD_REVISION`` (world.simulation): a record
signs the values that differ from them (``world_signature``), so a resumed
batch never mixes records of two settings."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..core.schema import build_dataclass, load_toml_table, non_default, setting
from ..core.vehicle import VehicleParams

EGO_ID = "ego"
STEP_S = 0.05
"""SUMO step, 20 Hz as the leaderboard"""
AGENT_PERIOD_STEPS = 2
"""the agent acts every 2 steps = 10 Hz"""
SENSE_RADIUS_M = 60.0
"""actors further than this from the ego are not observed"""
LOOKAHEAD_M = 100.0
"""route, lights, stops and junctions reported this far ahead"""


@dataclass(frozen=True)
class YieldSettings:
    """Background drivers and walkers yielding to the ego's box (world/yielding.py)."""

    brake_mps2: float = setting(4.5, lo=0.5, hi=12.0)
    """the deceleration a yielding driver plans with [m/s^2] (SUMO's car decel is 4.5)"""
    reaction_s: float = setting(0.8, lo=0.0, hi=5.0)
    """reaction time added to the stopping distance [s]"""
    stop_gap_m: float = setting(2.0, lo=0.0, hi=20.0)
    """gap left to the ego when stopped [m]"""
    lateral_margin_m: float = setting(0.3, lo=0.0, hi=5.0)
    """lateral clearance beyond half the vehicle's width that counts as on its path [m]"""
    samples: int = setting(32, lo=2, hi=512)
    """path samples per vehicle"""
    max_curvature: float = setting(0.25, lo=0.0, hi=2.0)
    """the largest path curvature projected [1/m] (0.25: a 4 m radius)"""
    walker_lookahead_s: float = setting(1.0, lo=0.0, hi=10.0)
    """a pedestrian looks this long ahead along its walk [s] (plus walker_gap_m)"""
    walker_gap_m: float = setting(0.5, lo=0.0, hi=10.0)
    """... and stops this far from the ego's box [m]"""
    walker_remove_s: float = setting(60.0, lo=0.0, hi=3600.0)
    """the longest a pedestrian waits for the ego [s]; then it is removed (never walked through the ego)"""


@dataclass(frozen=True)
class ContactSettings:
    """What a contact does (world/contact.py); how long the parties stand is ``WorldConfig.contact_stop_s``."""

    touch_m: float = setting(0.05, lo=0.0, hi=0.5, lo_open=True)
    """how deep a contact the ego's move is cut at [m]: enough for any box test to see the overlap"""
    separate_ratio: float = setting(0.5, lo=0.0, hi=1.0)
    """while in contact, a move of the ego must reduce the overlap by at least this share of its length"""
    press_m: float = setting(0.02, lo=0.0, hi=1.0)
    """a party let go that presses this much deeper into the ego in one step is stopped again [m]"""
    leave_mps: float = setting(1.5, lo=0.0, hi=10.0, lo_open=True)
    """speed at which a released SUMO vehicle that SUMO's lane model holds behind the ego is driven off it [m/s]"""
    leave_max_s: float = setting(4.0, lo=0.0, hi=60.0)
    """... for at most this long [s]"""
    clear_m: float = setting(0.5, lo=0.0, hi=5.0)
    """... until its box is this far clear of the ego's [m]"""
    probe_m: float = setting(0.3, lo=0.0, hi=5.0, lo_open=True)
    """how far forward an actor's next motion is probed when deciding whether it may go on [m]"""
    separation_gap_m: float = setting(0.02, lo=0.0, hi=1.0)
    """after a contact the ego is pushed this far clear of what it touched [m]"""


@dataclass(frozen=True)
class WorldConfig:
    """One SUMO session with our ego (world/simulation.py)."""

    step_s: float = setting(STEP_S, lo=0.001, hi=0.5)
    """SUMO's step [s]: 0.05, the leaderboard's 20 Hz"""
    agent_period_steps: int = setting(AGENT_PERIOD_STEPS, lo=1, hi=20)
    """the agent acts every this many SUMO steps (2: 10 Hz)"""
    sense_radius_m: float = setting(SENSE_RADIUS_M, lo=1.0, hi=500.0)
    """actors further than this from the ego are not observed [m]"""
    lookahead_m: float = setting(LOOKAHEAD_M, lo=1.0, hi=1000.0)
    """route, lights, stops and junctions reported this far ahead [m]"""
    gui: bool = False
    """run sumo-gui over TraCI instead of libsumo (``runner.py gui``)"""
    vehicle: VehicleParams = VehicleParams()
    """the ego's vehicle parameters (eq. (1); core/vehicle.py)"""
    junction_blocker_s: float = setting(-1.0, lo=-1.0, hi=3600.0)
    """SUMO's --ignore-junction-blocker [s]: background vehicles stop waiting
    for one that has stood inside a junction this long, which dissolves
    background gridlocks but also lets them drive into a standing ego;
    -1 (default) never ignores a blocker"""
    contact_stop_s: float = setting(10.0, lo=0.0, hi=600.0)
    """on a contact both parties stand this long [s] (world.contact), and SUMO's
    own colliding vehicles too (``--collision.stoptime``): a minor crash, in
    which the drivers stop, look and move on; in CARLA the physics leaves a
    crashed car at rest or wedged, here it stands this long and is then free
    to move only away from what it hit"""
    static_obstacles: bool = True
    """the buildings of world.statics (what the lidar sees) are solid, and the
    scorer counts hitting them, or a parked vehicle, as collision_static"""
    traffic_yields_to_ego: bool = True
    """background vehicles and bicycles brake for the ego's box on their path
    and pedestrians stop before walking into it (world/yielding.py), also where
    SUMO's lane model does not see it: off its lane, diagonal in a junction;
    False leaves them to SUMO alone"""
    user_net_fringe_factor: float = setting(10.0, lo=1.0, hi=1000.0)
    """on a network a user brings (not the handcrafted towns, whose traffic is world revision 3's): background
    vehicles entering during the run start, and all end, on fringe edges (no way in or no way out: where a
    cut-out city's traffic enters and leaves) this many times more often than elsewhere (randomTrips.py's
    --fringe-factor)"""
    user_net_gridlock_s: float = setting(120.0, lo=0.0, hi=3600.0)
    """on a network a user brings: a background vehicle that has stood this long at the front of its lane is taken
    out (SUMO's teleport, as removal; another is inserted elsewhere) unless its wait may be the ego's: the ego its
    leader, standing within 25 m of it, braking for its box [s]; 0 never"""
    user_net_rebuild_stuck_signals: bool = True
    """on a network a user brings: a signal whose running program never gives a link green or holds a fixed phase
    over 300 s (a program switched by hand, as in SUMO's game networks; ``runner.py check-net`` names them) runs
    the program ``netconvert --tls.rebuild`` builds for it instead, loaded beside the network (which is not
    changed); the record's ``world_log.signals_rebuilt`` names them. False: as given"""
    yielding: YieldSettings = setting(YieldSettings())
    """how they yield (with traffic_yields_to_ego)"""
    contact: ContactSettings = setting(ContactSettings())
    """what a contact does"""


SIGNED_FIELDS = ("traffic_yields_to_ego", "junction_blocker_s", "contact_stop_s", "static_obstacles")
"""WorldConfig fields every world signature names (world.simulation.world_signature); any other field is named
only where it differs from its default, under "settings", so that the records of the default world keep their
signature"""

UNSIGNED_FIELDS = ("gui",)
"""fields that do not change a drive"""


def world_overrides(config: WorldConfig) -> dict[str, Any]:
    """The fields of ``config`` (dotted, nested ones included) that differ from the defaults, besides
    ``SIGNED_FIELDS`` and ``UNSIGNED_FIELDS``."""
    diff = non_default(config, WorldConfig())
    return {k: v for k, v in diff.items() if k.split(".")[0] not in SIGNED_FIELDS + UNSIGNED_FIELDS}


def world_config_from(data: dict, source: str = "<dict>", prefix: str = "", **fixed) -> WorldConfig:
    """A WorldConfig from a (TOML) table, checked (``ConfigError`` names the source and the dotted field,
    after ``prefix``); ``fixed`` fields (e.g. ``gui``) are set after it."""
    cfg = build_dataclass(WorldConfig, data, source, prefix)
    return dataclasses.replace(cfg, **fixed) if fixed else cfg


def load_world_settings(path: str | Path, table: str | None = "world") -> WorldConfig:
    """The ``[world]`` table of a TOML file (``table=None``: the whole file) as a WorldConfig."""
    return world_config_from(load_toml_table(path, table), str(path), f"{table}." if table else "")
