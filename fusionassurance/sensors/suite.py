"""The sensor suite: one call per agent step turns the ground-truth
``Observation`` into what the network sees (three cameras, lidar, BEV),
with the route's weather and daylight; ``labels`` gives the training
targets for the same frame."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Mapping

import cv2
import numpy as np

from .actors import actor_prisms, ego_prism
from .bev import BevRenderer
from .camera import Camera, FaceBatch, lamps_lit
from .settings import SensorConfig
from .labels import frame_labels
from .lidar import Lidar
from .presets import DaylightPreset, WeatherPreset, daylight_preset, weather_preset
from .scene import Prisms, StaticScene, scene_for


if TYPE_CHECKING:  # pragma: no cover
    from ..world.observation import Observation


@dataclass
class SensorFrame:
    """What the sensors deliver for one agent step."""

    t: float
    """simulation time [s]"""
    cameras: dict[str, np.ndarray]
    """name -> (H, W, 3) uint8 RGB ('front', 'left', 'right')"""
    lidar: np.ndarray
    """(N, 4) float32 x, y, z, intensity; ego frame (centre of mass, x forward,
    y left), z up from the road [m]"""
    bev: np.ndarray
    """(BEV_LAYERS, rows, cols) uint8 0/1, layers ``bev.BevLayer``, forward up ((0, 0, 0) when not rendered)"""
    weather: str = "clear"
    daylight: str = "noon"
    timings_ms: dict[str, float] = field(default_factory=dict)
    """wall time of each sensor for this frame [ms]"""
    cpu_ms: dict[str, float] = field(default_factory=dict)
    """CPU time of this thread for each sensor [ms] (excludes time the OS gave to other processes); only
    from a suite made with ``measure_cpu=True``, else empty"""


class _Clock:
    """Wall and (with ``cpu``) thread-CPU laps [ms]. The thread-CPU clock is
    a system call that costs about 0.3 ms inside a running episode on these
    machines (about 7 % of a network agent's wall time at 9 laps a frame), so
    it is read only when asked for (the sensor benchmark)."""

    def __init__(self, cpu: bool = False) -> None:
        self.wall: dict[str, float] = {}
        self.cpu: dict[str, float] = {}
        self._cpu_time = time.thread_time if cpu else None
        self._w, self._c = time.perf_counter(), self._cpu_time() if cpu else 0.0
        self._w0, self._c0 = self._w, self._c

    def lap(self, name: str, add: bool = False) -> None:
        w = time.perf_counter()
        self.wall[name] = (self.wall.get(name, 0.0) if add else 0.0) + (w - self._w) * 1e3
        self._w = w
        if self._cpu_time is not None:
            c = self._cpu_time()
            self.cpu[name] = (self.cpu.get(name, 0.0) if add else 0.0) + (c - self._c) * 1e3
            self._c = c

    def total(self, name: str, prefix: str) -> None:
        """``name`` = the sum of the laps starting with ``prefix``; with no prefix, everything so far."""
        if not prefix:
            self.wall[name] = (time.perf_counter() - self._w0) * 1e3
            if self._cpu_time is not None:
                self.cpu[name] = (self._cpu_time() - self._c0) * 1e3
            return
        for d in (self.wall, self.cpu) if self._cpu_time is not None else (self.wall,):
            d[name] = sum(v for k, v in d.items() if k.startswith(prefix) and k != name)


class SensorSuite:
    """``SensorSuite(config, seed).render(obs) -> SensorFrame``.

    The static scene of a network is built on first use and cached. Noise is
    drawn from the suite's generator (seeded) unless ``rng`` is passed."""

    def __init__(self, config: SensorConfig | None = None, seed: int = 0, measure_cpu: bool = False):
        self.config = config or SensorConfig()
        self.measure_cpu = measure_cpu
        """also fill ``SensorFrame.cpu_ms`` (thread-CPU time per sensor; costs a system call per lap)"""
        if self.config.opencv_threads > 0:
            cv2.setNumThreads(self.config.opencv_threads)
        self.cameras = [Camera(c) for c in self.config.cameras]
        self.lidar = Lidar(self.config.lidar)
        self.bev = BevRenderer(self.config.bev)
        self.rng = np.random.default_rng(seed)

    def reset(self, seed: int) -> None:
        self.rng = np.random.default_rng(seed)

    def scene(self, obs: "Observation") -> StaticScene:
        return scene_for(obs.network, self.config.texture_m)

    # ---------------------------------------------------------- signals
    @staticmethod
    def signal_states(scene: StaticScene, obs: "Observation", tls_states: Mapping[str, str] | None = None,
                      near_m: float | None = None) -> np.ndarray:
        """(n_heads, 3) bool: lit (red, yellow, green) of every signal head.

        A head over a lane the ego's route uses shows the route's link
        (``obs.lights``); other heads show their straight link from
        ``tls_states`` (tls id -> SUMO state string) when given, else stay dark."""
        sig = scene.signals
        n = len(sig.tls_id)
        out = np.zeros((n, 3), bool)
        if not n:
            return out
        route = {(l.tls_id, l.link_index): l.state for l in obs.lights}
        if near_m is not None:
            e = obs.ego
            idx = np.nonzero(np.hypot(sig.xyz[:, 0] - e.x, sig.xyz[:, 1] - e.y) <= near_m)[0]
        else:
            idx = range(n)
        for i in idx:
            tls = sig.tls_id[i]
            state = next((route[(tls, k)] for k in sig.link_indices[i] if (tls, k) in route), None)
            if state is None and tls_states is not None and tls in tls_states:
                st = tls_states[tls]
                state = st[sig.rep_link[i]] if sig.rep_link[i] < len(st) else "o"
            if state is not None:
                out[i] = lamps_lit(state)
        return out

    # ----------------------------------------------------------- render
    def render(self, obs: "Observation", weather: str | WeatherPreset | None = None,
               daylight: str | DaylightPreset | None = None, rng: np.random.Generator | int | None = None,
               tls_states: Mapping[str, str] | None = None, scene: StaticScene | None = None,
               bev: bool = True) -> SensorFrame:
        """All sensors for one frame. ``weather`` / ``daylight``: preset names
        or objects (default: the route's, else clear / noon); ``tls_states``:
        optional full signal states (tls id -> SUMO state string) so heads off
        the route show their colour too; ``scene``: a static scene to use
        instead of the network's cached one (tests, custom worlds); ``bev``:
        False skips the BEV raster (the network agents do not read it; it
        draws no noise, so the other sensors' frames are the same)."""
        cfg = self.config
        spec = getattr(getattr(obs, "route", None), "spec", None)
        w = weather_preset(weather if weather is not None else getattr(spec, "weather", None))
        d = daylight_preset(daylight if daylight is not None else getattr(spec, "daylight", None))
        if rng is None:
            rng = self.rng
        elif not isinstance(rng, np.random.Generator):
            rng = np.random.default_rng(rng)
        clock = _Clock(cpu=self.measure_cpu)
        scene = scene or self.scene(obs)
        e = obs.ego
        reach = max(cfg.draw_range_m, cfg.lidar.range_m, 40.0)
        actors, ids = actor_prisms(obs.actors, e.x, e.y, reach)
        keep = set(ids)
        cls = [a.cls for a in obs.actors if a.id in keep]
        heads = self.signal_states(scene, obs, tls_states, near_m=cfg.draw_range_m + 10.0)
        clock.lap("prepare")
        # lidar: dynamic boxes are the actors and the ego's own body
        points = self.lidar.scan(scene, e, Prisms.concat([actors, ego_prism(e)]), w, rng)
        clock.lap("lidar")
        # cameras: static structures near the ego plus the actors
        static = scene.prisms.take(scene.prisms_near(e.x, e.y, cfg.draw_range_m)) if len(scene.prisms) else Prisms.empty()
        boxes = Prisms.concat([static, actors])
        images = {}
        batches: dict[tuple, FaceBatch] = {}  # one per mount position: faces, colours and order are shared
        for cam in self.cameras:
            pos = cam.position(e)
            key = tuple(np.round(pos, 6))
            if key not in batches:
                batches[key] = FaceBatch.build(boxes, e, pos, w, d, cam.lighting(w, d).fog_rgb, cfg.draw_range_m, heads)
                clock.lap("camera_faces", add=True)
            images[cam.cfg.name] = cam.render(scene, e, batches[key], heads, w, d, rng)
            clock.lap(f"camera_{cam.cfg.name}")
        clock.total("cameras", "camera_")
        raster = self.bev.render(scene, obs, actors, cls, heads) if bev else np.zeros((0, 0, 0), np.uint8)
        clock.lap("bev")
        clock.total("total", "")
        frame = SensorFrame(float(obs.t), images, points, raster, w.name, d.name, clock.wall, clock.cpu)
        return frame


    def labels(self, obs: "Observation") -> dict:
        """Training labels for the same frame (``labels.frame_labels``)."""
        return frame_labels(obs, self.config.labels)
