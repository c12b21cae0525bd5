"""On-policy data (DAgger, Ross et al. 2011) with the privileged expert (issue 29).

The network agent drives training routes (never the 42 benchmark routes:
``collect.training_routes``). At every agent step the expert looks at the
same observation and says what it would do from there (``ExpertAgent.act``
keeps its own state: stop signs it has stood at, actors' speeds, a pass it
is making); every ``record_period_s`` a frame is recorded with the sensors
the network saw and the expert's labels **for the state the network
reached**: the expert's plan rolled out from there as the waypoints
(``ExpertPlanner.waypoints``), its desired speed as the target speed, its
steering law from the ego's pose as the path (``expert_plan.plan_path``:
from a pose off the lane it leads back), and the frame's ground truth as the
BEV map, light, stop sign and junction labels. The shards are
``model.dataset``'s, so they merge with the expert's (``collect --merge``)
and train as they do.

The mixing rule: the expert takes the wheel when the ego strays beyond
recovery (``takeover_lateral_m`` off the route or ``takeover_heading_rad``
across it) or stands for ``takeover_stuck_s`` while the expert would drive,
and hands it back after ``handback_s`` once the ego is back within
``handback_lateral_m``; ``beta`` is the share of ``beta_window_s`` windows
the expert drives from the start (DAgger's beta_i; 0 = the network drives
wherever it can). A contact ends the route's recording (what follows is a
crash's aftermath). Each shard's meta counts the takeovers, the share of
frames the expert drove and the metres driven by each: the round's
closed-loop measure on the training routes, beside the held-out score."""

from __future__ import annotations

import dataclasses
import math
import sys
import time
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from ..core.command import Command
from ..model.dataset import (CAMERA_ORDER, FORMAT_VERSION, INDEX_FILE, died_driving, read_index, write_json_atomic,
                             write_shard)
from ..core.errors import ConfigError
from .collect import TRAIN_TOWNS, label_plan, shard_arrays, training_routes

VALIDATION_SEED = 9001
"""the seed of the held-out training-town routes a round is scored on (``validation_routes``); no collection
or round may use it"""


@dataclasses.dataclass(frozen=True)
class DaggerConfig:
    """How a DAgger round drives and records (every default in one place)."""

    record_period_s: float = 0.5
    """time between recorded frames [s] (2 Hz, as the expert's data)"""
    frames_per_route: int = 160
    skip_start_s: float = 1.0
    """no frame before this much simulation time [s]"""
    max_sim_s: float = 180.0
    """a route's recording ends here at the latest [s]"""
    controller: str = "mpc_pf"
    """the controller behind the network (the paper's)"""
    takeover_lateral_m: float = 1.5
    """the expert takes over beyond this distance from the route's centre line [m]"""
    takeover_heading_rad: float = 0.5
    """... or beyond this heading error against the route [rad]"""
    takeover_stuck_s: float = 6.0
    """... or when the ego has stood this long while the expert wants at least 2 m/s [s]"""
    handback_s: float = 3.0
    """the expert drives at least this long after a takeover [s]"""
    handback_lateral_m: float = 0.5
    """... and until the ego is back within this distance of the route [m]"""
    beta: float = 0.0
    """share of ``beta_window_s`` windows the expert drives from their start (DAgger's beta_i)"""
    beta_window_s: float = 5.0


class Mixer:
    """Who drives at each agent step: the network, or the expert after a takeover or in a beta window."""

    def __init__(self, cfg: DaggerConfig, rng: np.random.Generator):
        self.cfg, self.rng = cfg, rng
        self.until = -math.inf  # the expert drives at least until then
        self.taking_over = False
        self.stood_since: float | None = None
        self.window = -1
        self.window_expert = False
        self.takeovers = 0

    def expert_drives(self, obs, expert_v_des: float) -> bool:
        cfg, t = self.cfg, float(obs.t)
        w = int(t // cfg.beta_window_s)
        if w != self.window:
            self.window, self.window_expert = w, bool(cfg.beta > 0 and self.rng.random() < cfg.beta)
        if obs.ego.vx < 0.2 and expert_v_des >= 2.0:
            self.stood_since = t if self.stood_since is None else self.stood_since
        else:
            self.stood_since = None
        astray = (abs(obs.lateral_offset_m) > cfg.takeover_lateral_m or abs(obs.heading_error_rad) > cfg.takeover_heading_rad
                  or (self.stood_since is not None and t - self.stood_since >= cfg.takeover_stuck_s))
        if astray and not self.taking_over:
            self.takeovers += 1
            self.taking_over, self.until = True, t + cfg.handback_s
        if self.taking_over and t >= self.until and abs(obs.lateral_offset_m) <= cfg.handback_lateral_m \
                and abs(obs.heading_error_rad) <= cfg.takeover_heading_rad / 2:
            self.taking_over = False
            self.stood_since = None
        return self.taking_over or self.window_expert


def record_dagger_route(spec, checkpoint: str | Path | None, cfg: DaggerConfig = DaggerConfig(),
                        max_frames: int | None = None, rng_seed: int = 0) -> tuple[dict[str, np.ndarray], dict]:
    """Drive ``spec`` with the network agent (the expert taking over by ``Mixer``'s rule) and return the shard's
    arrays and its closed-loop statistics (takeovers, frames the expert drove, metres each drove, how it ended)."""
    from ..agents.expert_plan import ExpertPlanner  # lazy: loads the world
    from ..agents.network import NetworkAgent  # lazy: loads ONNX Runtime
    from ..world.simulation import World  # lazy: loads libsumo
    from .episode import setup_route  # lazy: loads the world

    max_frames = cfg.frames_per_route if max_frames is None else int(max_frames)
    setup = setup_route(spec)
    world = World(setup.route, setup.network, setup.town, spec.seed, spec.density)
    agent = NetworkAgent(checkpoint, controller=cfg.controller)
    labeller = ExpertPlanner()
    expert = labeller.expert
    mixer = Mixer(cfg, np.random.default_rng(rng_seed))
    frames: list[dict] = []
    stats = {"expert_frames": 0, "network_m": 0.0, "expert_m": 0.0, "end": "frames"}
    next_t = cfg.skip_start_s
    try:
        agent.reset(setup.route, spec.seed)
        labeller.reset(setup.route, spec.seed)
        world.start()
        agent_dt = world.cfg.agent_period_steps * world.cfg.step_s
        cmd = Command(0.0, 0.0)
        while True:
            if world.step_count % world.cfg.agent_period_steps == 0:
                obs = world.observe()
                end = ("route end" if obs.route_s >= obs.route_length_m - 1.0 else
                       "contact" if world.contacts.ego_held(world.t) else "time" if obs.t > cfg.max_sim_s else "")
                if end:
                    stats["end"] = end
                    break
                expert_cmd = expert.act(obs)
                net_cmd = agent.act(obs)
                by_expert = mixer.expert_drives(obs, expert.last_intent.v_des_mps)
                cmd = expert_cmd if by_expert else net_cmd
                stats["expert_m" if by_expert else "network_m"] += max(0.0, obs.ego.vx) * agent_dt
                if obs.t >= next_t - 1e-9:
                    frames.append(_frame(agent, labeller, obs, by_expert))
                    stats["expert_frames"] += int(by_expert)
                    next_t += cfg.record_period_s
                    if len(frames) >= max_frames:
                        break
            world.step(cmd)
    finally:
        world.close()
    stats.update(takeovers=mixer.takeovers, frames=len(frames), network_m=round(stats["network_m"], 1),
                 expert_m=round(stats["expert_m"], 1))
    return (shard_arrays(frames) if frames else {}), stats


def _frame(agent, labeller, obs, by_expert: bool) -> dict:
    """One frame: the sensors the network saw at this step, the labels of the state it reached."""
    sample = agent.planner.last_sample
    e = obs.ego
    frame = {"t": float(obs.t), "cams": sample["cameras"], "lidar": sample["lidar"], "pose": (e.x, e.y, e.yaw),
             "lab": agent.planner.sensors.labels(obs), "speed": float(e.vx), "obs": obs}
    frame["waypoints"] = labeller.waypoints(obs, labeller.expert.last_intent)
    label_plan(frame, labeller.expert, expert_drives=by_expert)
    return frame


def _say(line: str) -> None:
    sys.stderr.write("\r" + line.ljust(110))
    sys.stderr.flush()


def dagger(out_dir: str | Path, checkpoint: str | Path | None, routes: int | Sequence = 4, seed: int = 100,
           cfg: DaggerConfig | None = None, frames: int | None = None, resume: bool = True,
           progress: bool | Callable[[str], None] = True) -> dict:
    """One DAgger round into ``out_dir`` (a dataset folder, ``model.dataset``'s format): the network agent of
    ``checkpoint`` (None: the shipped one) drives ``routes`` (a count of random training routes per town,
    ``collect.training_routes(routes, seed)``, or a list of ``RouteSpec``) and every frame carries the expert's
    labels for the state it reached. ``frames``: stop once the folder holds this many. Returns the index, whose
    ``dagger`` entry sums the round's closed-loop statistics."""
    cfg = cfg or DaggerConfig()
    if int(seed) == VALIDATION_SEED:
        raise ConfigError("--seed", None, f"{VALIDATION_SEED} is the seed of the held-out routes rounds are scored on")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    specs = training_routes(int(routes), seed) if isinstance(routes, int) else list(routes)
    index = {"version": FORMAT_VERSION, "seed": int(seed), "cameras": list(CAMERA_ORDER),
             "record_period_s": cfg.record_period_s, "shards": [], "frames": 0,
             "dagger": {"checkpoint": None if checkpoint is None else str(checkpoint), "config": dataclasses.asdict(cfg)}}
    if resume and (out / INDEX_FILE).is_file():
        old = read_index(out)
        if old.get("seed") == int(seed) and old.get("dagger", {}).get("checkpoint") == index["dagger"]["checkpoint"]:
            index["shards"] = [s for s in old["shards"] if s["frames"] == 0 or (out / s["name"]).is_dir()]
            index["shards"] += [c for c in [died_driving(old)] if c]
    done = {s["name"] for s in index["shards"]}
    total = sum(s["frames"] for s in index["shards"])
    say = progress if callable(progress) else (_say if progress else (lambda _l: None))
    t0 = time.perf_counter()
    for i, spec in enumerate(specs):
        if frames is not None and total >= frames:
            break
        if spec.id in done:
            continue
        cap = cfg.frames_per_route if frames is None else min(cfg.frames_per_route, int(frames) - total)
        error = None
        index["driving"] = spec.id
        write_json_atomic(out / INDEX_FILE, index)
        try:
            arrays, stats = record_dagger_route(spec, checkpoint, cfg, cap, rng_seed=seed * 100003 + i)
        except Exception as exc:  # noqa: BLE001 - one route's failure must not lose the others
            arrays, stats, error = {}, {}, f"{type(exc).__name__}: {exc}"
        n = len(arrays.get("t_s", ()))
        meta = {"route_id": spec.id, "net": str(spec.net_path), "weather": spec.weather, "daylight": spec.daylight,
                "seed": spec.seed, "density": spec.density, "events": [e["type"] for e in spec.events], "frames": n,
                "on_policy": True, **stats}
        if error:
            meta["error"] = error
        if n:
            write_shard(out, spec.id, arrays, meta)
        index["shards"].append({"name": spec.id, **meta})
        total += n
        index["frames"] = total
        index["dagger"]["summary"] = round_summary(index["shards"])
        write_json_atomic(out / INDEX_FILE, index)
        say(f"dagger: route {i + 1}/{len(specs)} {spec.id}: {n} frames, {stats.get('takeovers', 0)} takeovers, "
            f"ended by {stats.get('end', error)}; total {total} ({total / max(time.perf_counter() - t0, 1e-9):.1f} "
            f"frames/s)")
    index["dagger"]["summary"] = round_summary(index["shards"])
    index["driving"] = None
    write_json_atomic(out / INDEX_FILE, index)
    if progress is True:
        sys.stderr.write("\n")
    return index


def round_summary(shards: Sequence[dict]) -> dict:
    """A round's closed-loop statistics over its routes: takeovers per km driven by the network, the share of
    frames the expert drove, routes ended by a contact."""
    driven = [s for s in shards if "takeovers" in s]
    net_m = sum(s["network_m"] for s in driven)
    frames = sum(s["frames"] for s in driven)
    return {"routes": len(driven), "frames": frames,
            "takeovers": sum(s["takeovers"] for s in driven),
            "takeovers_per_km": round(sum(s["takeovers"] for s in driven) / max(net_m / 1000.0, 1e-9), 2),
            "expert_frame_share": round(sum(s["expert_frames"] for s in driven) / max(frames, 1), 3),
            "network_km": round(net_m / 1000.0, 2), "expert_km": round(sum(s["expert_m"] for s in driven) / 1000.0, 2),
            "contact_routes": sum(1 for s in driven if s.get("end") == "contact"),
            "failed_routes": sum(1 for s in shards if s.get("error"))}


def validation_routes(per_town: int = 4) -> list:
    """The held-out routes a round's network is scored on in closed loop: random routes on the training towns
    (``collect.TRAIN_TOWNS``; never a benchmark route), seed ``VALIDATION_SEED``, which ``dagger`` refuses (the
    expert's collections use other seeds; tests/model/test_dagger.py checks the seeds used so far do not meet them)."""
    return training_routes(per_town, VALIDATION_SEED, towns=TRAIN_TOWNS)


def score_round(checkpoint: str | Path | None, out: str | Path, per_town: int = 4, workers: int | None = None,
                agent: str = "fusionassurance") -> dict:
    """Drive ``agent`` with ``checkpoint`` on ``validation_routes(per_town)`` into the batch folder ``out`` (as
    ``runner.py evaluate`` does; it resumes) and return its summary: a DAgger round's closed-loop score."""
    from .batch import plan_batch, run_batch  # lazy: loads the batch machinery (Ray's backend among it)

    ck = None if checkpoint is None else str(checkpoint)
    specs = validation_routes(per_town)
    tasks = plan_batch(specs, agent, Path(out), 1, checkpoint=ck)
    command = ["runner.py", "dagger", "--score", str(per_town), "--out", str(out)] + (["--checkpoint", ck] if ck else [])
    return run_batch(tasks, Path(out), command, workers=workers, resume=True)
