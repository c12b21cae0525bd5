"""The training dataset's format: shards of frames recorded by the expert
(``running.collect`` drives and records them), the index, and reading,
merging and summarising them.

On disk (``out_dir``)::

    index.json                 # {"version", "seed", "shards": [{"name", "route_id", "frames", ...}], "frames"}
    <route_id>/cameras.npy     # (F, 3, H, W, 3) uint8, cameras in CAMERA_ORDER
    <route_id>/lidar.npy       # (P, 4) float16 x, y, z, intensity (ego frame), all frames concatenated
    <route_id>/lidar_offsets.npy  # (F + 1,) int64: frame k is lidar[offsets[k]:offsets[k+1]]
    <route_id>/<label>.npy     # one array per entry of FRAME_ARRAYS
    <route_id>/meta.json

A shard is written to a temporary folder and renamed, and the index is
rewritten (atomically) after each shard, so an interrupted collection
resumes where it stopped (``resume=True`` skips finished shards)."""

from __future__ import annotations

import json
import os
import shutil
from collections import Counter
from pathlib import Path
from typing import Sequence

import numpy as np

from ..core.errors import ConfigError
from ..core.planner_output import PATH_COUNT, WAYPOINT_COUNT

CAMERA_ORDER = ("front", "left", "right")
"""camera order along axis 1 of ``cameras.npy``"""
INDEX_FILE = "index.json"
FORMAT_VERSION = 1

RECORD_PERIOD_S = 0.5
"""time between recorded frames [s] (2 Hz, the paper's rate)"""

LIDAR_X_RANGE_M = (-2.0, 30.0)
"""lidar points kept, ego x [m] (the network crops [0, 28])"""
LIDAR_Y_RANGE_M = (-15.0, 15.0)
"""lidar points kept, ego y [m] (the network crops [-14, 14])"""

FRAME_ARRAYS = {
    # name: (dtype, shape per frame)
    "t_s": (np.float64, ()),
    "pose": (np.float64, (3,)),            # map x, y [m], yaw [rad] (centre of mass)
    "speed_mps": (np.float32, ()),         # longitudinal speed [m/s]
    "compass_rad": (np.float32, ()),       # heading [rad] (= yaw; the compass the controller reads)
    "target_point_m": (np.float32, (2,)),  # goal point, ego frame [m]
    "waypoints_m": (np.float32, (WAYPOINT_COUNT, 2)),  # expert's future positions, ego frame [m]
    "bev_objects": (np.float32, (20, 20, 7)),
    "red_light": (np.float32, ()),
    "light_state": (np.int64, ()),
    "stop_sign": (np.float32, ()),
    "junction": (np.float32, ()),
}
OPTIONAL_ARRAYS = {
    # recorded since issue 29 (a dataset collected before has none; training then derives the path from the
    # driven poses and trains no speed head)
    "target_speed_mps": (np.float32, ()),  # the expert's desired speed at the frame [m/s] (TransFuser++'s target speed)
    "path_m": (np.float32, (PATH_COUNT, 2)),  # the expert's path from the frame's pose, 2 m apart, ego frame [m]
    "path_valid": (np.bool_, (PATH_COUNT,)),  # which path points are known
    "expert_drives": (np.bool_, ()),       # the expert drove at this frame (on-policy data: False, the network did)
}


def crop_lidar(points: np.ndarray) -> np.ndarray:
    p = np.asarray(points)
    ok = ((p[:, 0] >= LIDAR_X_RANGE_M[0]) & (p[:, 0] < LIDAR_X_RANGE_M[1])
          & (p[:, 1] >= LIDAR_Y_RANGE_M[0]) & (p[:, 1] < LIDAR_Y_RANGE_M[1]))
    return p[ok].astype(np.float16)


def write_json_atomic(path: Path, data) -> None:
    tmp = path.with_name(path.name + f".tmp{os.getpid()}")
    tmp.write_text(json.dumps(data, indent=1))
    os.replace(tmp, path)


def write_shard(out_dir: Path, name: str, arrays: dict[str, np.ndarray], meta: dict) -> Path:
    """Write one shard folder atomically (temporary folder, then rename)."""
    final = out_dir / name
    tmp = out_dir / f".{name}.tmp{os.getpid()}"
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    for k, v in arrays.items():
        np.save(tmp / f"{k}.npy", v)
    (tmp / "meta.json").write_text(json.dumps(meta, indent=1))
    if final.exists():
        shutil.rmtree(final)
    os.replace(tmp, final)
    return final


def died_driving(index: dict) -> dict | None:
    """The shard entry of the route a collection was driving when its process died (libsumo runs in the
    process: a crash inside SUMO ends it), recorded as failed so that a resumed collection goes on past it;
    None when the last run ended cleanly. ``index["driving"]`` names the route being driven."""
    name = index.get("driving")
    if not name or name in {s["name"] for s in index.get("shards", [])}:
        return None
    return {"name": name, "route_id": name, "frames": 0,
            "error": "the collecting process died while driving this route (a crash inside SUMO); skipped on resume"}


def read_index(data_dir: str | Path) -> dict:
    """The index of a dataset folder (``ConfigError`` naming it when missing or broken)."""
    path = Path(data_dir) / INDEX_FILE
    if not path.is_file():
        raise ConfigError(path, None, "no dataset index here (run the collection first)")
    try:
        index = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise ConfigError(path, None, f"unreadable dataset index: {exc}") from exc
    if index.get("version") != FORMAT_VERSION or not isinstance(index.get("shards"), list):
        raise ConfigError(path, "version", f"expected dataset format {FORMAT_VERSION}")
    return index


def merge(out_dir: str | Path, sources: Sequence[str | Path]) -> dict:
    """One dataset folder from several collected in parallel (one process
    each, different seeds): the shards are linked (symlinks, relative), not
    copied, and the index lists them all. A shard name seen twice is an
    error naming both folders."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    shards, origin = [], {}
    for src in sources:
        src = Path(src)
        for s in read_index(src)["shards"]:
            if s["name"] in origin:
                raise ConfigError(src / INDEX_FILE, "shards", f"shard {s['name']} is also in {origin[s['name']]}")
            origin[s["name"]] = src
            if s["frames"]:
                link = out / s["name"]
                if link.is_symlink() or link.exists():
                    if link.is_symlink():
                        link.unlink()
                    else:
                        shutil.rmtree(link)
                link.symlink_to(os.path.relpath((src / s["name"]).resolve(), out.resolve()))
            shards.append(s)
    index = {"version": FORMAT_VERSION, "seed": None, "sources": [str(s) for s in sources], "cameras": list(CAMERA_ORDER),
             "record_period_s": RECORD_PERIOD_S, "shards": shards,
             "frames": int(sum(s["frames"] for s in shards)), "summary": dataset_summary(shards)}
    write_json_atomic(out / INDEX_FILE, index)
    return index


def dataset_summary(shards: Sequence[dict]) -> dict:
    """Frames by town, weather, daylight and density; routes with events."""
    def by(key) -> dict:
        c: Counter = Counter()
        for s in shards:
            c[str(key(s))] += s["frames"]
        return dict(sorted(c.items()))

    return {"routes": len(shards), "frames": int(sum(s["frames"] for s in shards)),
            "frames_by_town": by(lambda s: Path(s.get("net", "unknown")).name.split(".")[0]),
            "frames_by_weather": by(lambda s: s.get("weather")), "frames_by_daylight": by(lambda s: s.get("daylight")),
            "frames_by_density": by(lambda s: s.get("density")),
            "frames_by_event": by(lambda s: "not recorded" if "events" not in s else (",".join(sorted(s["events"])) or "none"))}
