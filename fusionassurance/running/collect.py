"""Training data: the expert drives training routes and every
``record_period_s`` (0.5 s = 2 Hz, the paper's rate) a frame is recorded:
the three cameras, the lidar (cropped to the network's reach), the ego
measurements (speed, pose, compass), the goal point and the labels of
``sensors.labels`` plus the expert's future waypoints (from the ego poses
recorded after the frame).

Routes: random routes on the training towns (train01, train02) and on
town01..06, with weather and daylight cycling through every preset; a
random route that coincides with one of the 42 evaluation routes (same
network, same first and last edge) is never used.

The shards' format is ``model.dataset``'s.

libsumo runs one simulation per process: routes are driven one after the
other, each world closed before the next starts."""

from __future__ import annotations

import dataclasses
import sys
import time
from contextlib import closing
from pathlib import Path
from typing import Callable, Iterable, Sequence

import numpy as np

from ..core.errors import ConfigError
from ..core.paths import SUMO_NETS_DIR
from ..core.planner_output import WAYPOINT_COUNT, WAYPOINT_DT_S, Pose2D
from ..model.dataset import (CAMERA_ORDER, FORMAT_VERSION, FRAME_ARRAYS, INDEX_FILE, OPTIONAL_ARRAYS, RECORD_PERIOD_S,
                             crop_lidar, died_driving, read_index, write_json_atomic, write_shard)
from ..world.network import RoadNetwork
from ..world.random_routes import random_routes
from ..world.route import load_routes, plan_route, preset_names


TRAIN_TOWNS = ("train01", "train02")
"""training-only towns (no evaluation route uses them)"""
EVAL_TOWNS = ("town01", "town02", "town03", "town04", "town05", "town06")
"""evaluation towns: only random routes on them are used for training"""

@dataclasses.dataclass(frozen=True)
class CollectConfig:
    """How frames are recorded (every default in one place)."""

    record_period_s: float = RECORD_PERIOD_S
    """time between recorded frames [s] (2 Hz, the paper's rate)"""
    frames_per_route: int = 120
    """at most this many frames per route (60 s of driving at 2 Hz)"""
    skip_start_s: float = 1.0
    """no frame before this much simulation time (the ego is being inserted) [s]"""
    routes_per_town: int = 25
    """random routes per town when ``routes`` is a count per town"""
    min_route_m: float = 300.0
    max_route_m: float = 1200.0
    density: float = 1.0
    """traffic density of the random routes (when ``densities`` is empty)"""
    densities: tuple[float, ...] = (0.5, 1.0, 1.0, 2.0, 3.0)
    """traffic density cycled over the routes (sparse to dense traffic)"""
    event_rate: float = 0.75
    """fraction of routes that get one or two scripted events in their recorded part"""
    event_types: tuple[str, ...] = ("pedestrian_dash", "cyclist_crossing", "lead_brake", "blocked_lane",
                                    "cut_in", "control_loss", "oncoming_in_lane", "red_light_runner",
                                    "crossing_traffic")
    """event types drawn for training routes (``control_loss`` gives recovery data: the ego is
    perturbed and the expert brings it back to the lane)"""
    event_window_m: tuple[float, float] = (30.0, 260.0)
    """route distances [m] where events are placed (the part of a route that is recorded)"""


# ------------------------------------------------------------------ routes
def _eval_keys() -> set[tuple[str, str, str]]:
    keys = set()
    for s in load_routes():
        if s.via_edges:
            keys.add((str(Path(s.net_path).resolve()), s.via_edges[0], s.via_edges[-1]))
    return keys


def training_routes(per_town: int = CollectConfig.routes_per_town, seed: int = 0,
                    towns: Sequence[str] = TRAIN_TOWNS + EVAL_TOWNS, cfg: CollectConfig = CollectConfig()) -> list:
    """Random routes on ``towns`` (``per_town`` each), weather and daylight
    cycling through every preset over the whole list; never an evaluation
    route. Deterministic in ``seed``."""
    weathers, days = preset_names("weather"), preset_names("daylight")
    banned = _eval_keys()
    rng = np.random.default_rng(seed + 7919)
    # every (weather, daylight) pair once per len(pairs) routes, in a seeded order
    pairs = [(w, d) for w in weathers for d in days]
    pairs = [pairs[i] for i in np.random.default_rng(seed).permutation(len(pairs))]
    out = []
    for ti, town in enumerate(towns):
        net = SUMO_NETS_DIR / town / f"{town}.net.xml"
        road = RoadNetwork(net) if cfg.event_rate > 0 else None
        specs = random_routes(net, per_town, seed=seed * 100 + ti, min_m=cfg.min_route_m, max_m=cfg.max_route_m,
                              density=cfg.density, distinct=False)  # the generator the data were collected with
        for spec in specs:
            if (str(net.resolve()), spec.via_edges[0], spec.via_edges[-1]) in banned:
                continue
            k = len(out)
            w, d = pairs[k % len(pairs)]
            density = cfg.densities[k % len(cfg.densities)] if cfg.densities else spec.density
            spec = dataclasses.replace(spec, id=f"{town}_r{seed}_{k:04d}", weather=w, daylight=d, density=density)
            if road is not None and rng.random() < cfg.event_rate:
                spec = _with_events(spec, road, rng, cfg)
            out.append(spec)
    return out


def _with_events(spec, road, rng: np.random.Generator, cfg: CollectConfig):
    """``spec`` with one or two random events that fit its route (types whose
    place does not fit, e.g. no signalised junction ahead, are skipped)."""
    events: list[dict] = []
    lo, hi = cfg.event_window_m
    for _ in range(int(rng.integers(1, 3))):
        for _try in range(4):
            ev = {"type": str(rng.choice(cfg.event_types)), "at_m": round(float(rng.uniform(lo, hi)), 1)}
            if ev["type"] == "control_loss":  # recovery data: both directions, varying strength
                ev["steer_noise_rad"] = round(float(rng.uniform(0.06, 0.15)), 3)
            trial = sorted(events + [ev], key=lambda e: e["at_m"])
            if any(abs(a["at_m"] - b["at_m"]) < 50.0 for a, b in zip(trial, trial[1:])):
                continue
            try:
                plan_route(dataclasses.replace(spec, events=tuple(trial)), road)
            except ConfigError:
                continue
            events = trial
            break
    return dataclasses.replace(spec, events=tuple(events)) if events else spec


# ------------------------------------------------------------------ one route
def record_route(spec, cfg: CollectConfig = CollectConfig(), max_frames: int | None = None,
                 sensor_seed: int | None = None) -> dict[str, np.ndarray]:
    """Drive ``spec`` with the expert and return the shard's arrays
    (``cameras``, ``lidar``, ``lidar_offsets``, ``FRAME_ARRAYS`` and ``OPTIONAL_ARRAYS``)."""
    from ..agents.expert import ExpertAgent  # lazy: loads the world
    from ..sensors.labels import future_waypoints  # lazy: loads cv2
    from ..sensors.suite import SensorSuite  # lazy: loads cv2
    from .drive import drive  # lazy: loads casadi, cv2, traci

    max_frames = cfg.frames_per_route if max_frames is None else int(max_frames)
    suite = SensorSuite(seed=spec.seed if sensor_seed is None else int(sensor_seed))
    horizon_s = WAYPOINT_COUNT * WAYPOINT_DT_S
    poses: list[tuple[float, float, float, float]] = []  # t, x, y, yaw at every agent step
    frames: list[dict] = []
    next_t = cfg.skip_start_s
    t_stop = None
    expert = ExpertAgent()
    pending = None  # the frame whose obs the expert acts on after this yield: its plan is read at the next one
    with closing(drive(spec, agent=expert)) as run:
        for obs, _world in run:
            if pending is not None:
                label_plan(pending, expert)
                pending = None
            e = obs.ego
            poses.append((float(obs.t), e.x, e.y, e.yaw))
            if t_stop is not None and obs.t >= t_stop - 1e-9:
                break
            if t_stop is None and obs.t >= next_t - 1e-9:
                pending = record_frame(suite, obs)
                frames.append(pending)
                next_t += cfg.record_period_s
                if len(frames) >= max_frames:
                    t_stop = obs.t + horizon_s  # drive on to see every recorded frame's future
    frames = [f for f in frames if "target_speed" in f]  # (a route that ended right after a frame)
    if not frames:
        return {}
    ts = np.array([p[0] for p in poses])
    xy = np.array([p[1:3] for p in poses])
    agent_dt = float(np.median(np.diff(ts))) if len(ts) > 1 else 0.1
    for f in frames:
        k = int(np.searchsorted(ts, f["t"] - 1e-9))
        f["waypoints"] = future_waypoints(Pose2D(*f["pose"]), xy[k + 1:], agent_dt)
    return shard_arrays(frames)


def record_frame(suite, obs) -> dict:
    """One frame's sensors and labels (``sensors.labels``), as the network sees them: cameras and lidar from
    the observation alone (heads off the route stay dark, as an agent sees them)."""
    sf = suite.render(obs)
    e = obs.ego
    return {"t": float(obs.t), "cams": np.stack([sf.cameras[k] for k in CAMERA_ORDER]), "lidar": crop_lidar(sf.lidar),
            "pose": (e.x, e.y, e.yaw), "lab": suite.labels(obs), "speed": float(e.vx), "obs": obs}


def label_plan(frame: dict, expert, expert_drives: bool = True) -> None:
    """Add the expert's plan at the frame (its last ``act`` was on the frame's observation): the target speed
    and the path label (``expert_plan.plan_path``)."""
    from ..agents.expert_plan import plan_path  # lazy: loads the world

    intent = expert.last_intent
    frame["target_speed"] = float(intent.v_des_mps)
    frame["path"], frame["path_valid"] = plan_path(frame.pop("obs"), intent, expert.cfg, expert.veh)
    frame["expert_drives"] = bool(expert_drives)


def shard_arrays(frames: list[dict]) -> dict[str, np.ndarray]:
    """Recorded frames (``record_frame`` + ``label_plan`` + ``waypoints``) -> a shard's arrays."""
    out: dict[str, list] = {k: [] for k in (*FRAME_ARRAYS, *OPTIONAL_ARRAYS)}
    for f in frames:
        lab = f["lab"]
        out["t_s"].append(f["t"])
        out["pose"].append(f["pose"])
        out["speed_mps"].append(f["speed"])
        out["compass_rad"].append(f["pose"][2])
        out["target_point_m"].append(lab["target_point_m"])
        out["waypoints_m"].append(f["waypoints"])
        for key in ("bev_objects", "red_light", "light_state", "stop_sign", "junction"):
            out[key].append(lab[key])
        out["target_speed_mps"].append(f["target_speed"])
        out["path_m"].append(f["path"])
        out["path_valid"].append(f["path_valid"])
        out["expert_drives"].append(f["expert_drives"])
    spec = {**FRAME_ARRAYS, **OPTIONAL_ARRAYS}
    arrays = {k: np.asarray(v, dtype=spec[k][0]).reshape((len(frames),) + spec[k][1]) for k, v in out.items()}
    arrays["cameras"] = np.stack([f["cams"] for f in frames])
    lens = [len(f["lidar"]) for f in frames]
    arrays["lidar_offsets"] = np.concatenate([[0], np.cumsum(lens)]).astype(np.int64)
    arrays["lidar"] = (np.concatenate([f["lidar"] for f in frames]) if sum(lens)
                       else np.zeros((0, 4), np.float16))
    return arrays


MAX_RESTARTS = 200
"""``until_done`` gives up after this many crashed child processes"""


def until_done(fn: Callable[..., dict], *args, restarts: int = MAX_RESTARTS,
               say: Callable[[str], None] | None = None, **kwargs) -> dict:
    """``fn(*args, **kwargs)`` (a resumable ``collect`` or ``dagger``) in a child process, started again whenever
    it dies by a signal: libsumo runs inside the process, and a crash inside SUMO (a segfault) ends it mid-route.
    The index names the route being driven (``dataset.died_driving``), so the next child records that route as
    failed and goes on. Returns the index; an exception of ``fn`` is raised here, as ``fn`` raised it."""
    import multiprocessing  # lazy: only the command line runs collections in a child

    say = say or (lambda line: sys.stderr.write(line + "\n"))
    ctx = multiprocessing.get_context("fork")  # the parent has not loaded libsumo, torch or ONNX Runtime
    for attempt in range(restarts + 1):
        parent, child = ctx.Pipe(duplex=False)
        proc = ctx.Process(target=_child, args=(child, fn, args, kwargs))
        proc.start()
        child.close()
        try:
            result = parent.recv()
        except EOFError:  # the child died before it could answer
            result = None
        proc.join()
        if result is not None:
            ok, value = result
            if ok:
                return value
            raise value
        say(f"the collecting process died (exit {proc.exitcode}: a crash inside SUMO); resuming past its route "
            f"({attempt + 1} of at most {restarts} restarts)")
    raise RuntimeError(f"the collecting process crashed {restarts + 1} times")


def _child(conn, fn, args, kwargs) -> None:
    try:
        conn.send((True, fn(*args, **kwargs)))
    except BaseException as exc:  # noqa: BLE001 - handed to the parent, which raises it
        conn.send((False, exc))
    finally:
        conn.close()


def _progress(line: str) -> None:
    sys.stderr.write("\r" + line.ljust(100))
    sys.stderr.flush()


def collect(out_dir: str | Path, routes: int | Iterable | None = None, frames: int | None = None, seed: int = 0,
            resume: bool = True, cfg: CollectConfig | None = None, frames_per_route: int | None = None,
            progress: bool | Callable[[str], None] = True) -> dict:
    """Collect a dataset into ``out_dir``; returns the index.

    ``routes``: a list of ``RouteSpec`` (never the evaluation routes), or a
    number of random routes per town (``training_routes``; default
    ``cfg.routes_per_town``). ``frames``: stop once the dataset holds this
    many frames (the last route is cut short). ``frames_per_route``
    overrides ``cfg.frames_per_route``. ``resume``: keep the shards already
    listed in the index (a different ``seed`` starts over). ``progress``:
    print a progress line on stderr, or a callable taking it."""
    cfg = cfg or CollectConfig()
    if frames_per_route is not None:
        cfg = dataclasses.replace(cfg, frames_per_route=int(frames_per_route))
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    if routes is None or isinstance(routes, int):
        specs = training_routes(cfg.routes_per_town if routes is None else int(routes), seed, cfg=cfg)
    else:
        specs = list(routes)
    index = {"version": FORMAT_VERSION, "seed": int(seed), "cameras": list(CAMERA_ORDER),
             "record_period_s": cfg.record_period_s, "shards": [], "frames": 0}
    if resume and (out / INDEX_FILE).is_file():
        old = read_index(out)
        if old.get("seed") == int(seed):
            index["shards"] = [s for s in old["shards"] if s["frames"] == 0 or (out / s["name"]).is_dir()]
            index["shards"] += [c for c in [died_driving(old)] if c]
    done = {s["name"] for s in index["shards"]}
    total = sum(s["frames"] for s in index["shards"])
    say = progress if callable(progress) else (_progress if progress else (lambda _l: None))
    t0 = time.perf_counter()
    new_frames = 0
    for i, spec in enumerate(specs):
        if frames is not None and total >= frames:
            break
        name = spec.id
        if name in done:
            continue
        cap = cfg.frames_per_route if frames is None else min(cfg.frames_per_route, int(frames) - total)
        error = None
        index["driving"] = name
        write_json_atomic(out / INDEX_FILE, index)
        try:
            arrays = record_route(spec, cfg, cap, sensor_seed=seed * 100003 + i)
        except Exception as exc:  # noqa: BLE001 - a SUMO failure on one route must not lose the others
            arrays, error = {}, f"{type(exc).__name__}: {exc}"
            say(f"collect: route {i + 1}/{len(specs)} {name} failed ({error}); going on")
            if progress is True:
                sys.stderr.write("\n")
        n = len(arrays.get("t_s", ()))
        meta = {"route_id": spec.id, "net": str(spec.net_path), "weather": spec.weather, "daylight": spec.daylight,
                "seed": spec.seed, "density": spec.density, "events": [e["type"] for e in spec.events], "frames": n}
        if error:
            meta["error"] = error
        if n:
            write_shard(out, name, arrays, meta)
        index["shards"].append({"name": name, **meta})
        total += n
        new_frames += n
        index["frames"] = total
        write_json_atomic(out / INDEX_FILE, index)
        rate = new_frames / max(time.perf_counter() - t0, 1e-9)
        say(f"collect: route {i + 1}/{len(specs)} {name} ({spec.weather}/{spec.daylight}): {n} frames, "
            f"total {total}{'/' + str(frames) if frames else ''} ({rate:.1f} frames/s)")
    index["frames"] = total
    index["driving"] = None
    write_json_atomic(out / INDEX_FILE, index)
    if progress is True:
        sys.stderr.write("\n")
    return index


