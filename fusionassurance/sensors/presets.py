"""Weather and daylight presets: data in ``scenarios/presets/{weather,daylight}.toml``,
read here into validated dataclasses. A route file names one of each; the
world reads only the names, the sensors read the numbers."""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from ..core.schema import build_dataclass, setting as _f
from ..core.errors import ConfigError
from ..core.paths import PRESETS_DIR

RGB = tuple[float, float, float]


@dataclass(frozen=True)
class WeatherPreset:
    """What the weather does to the sensors (fields documented in weather.toml)."""

    name: str = "clear"
    description: str = ""
    cloud: float = _f(0.0, lo=0.0, hi=1.0)
    """sky cover [0..1]"""
    wetness: float = _f(0.0, lo=0.0, hi=1.0)
    """road wetness [0..1]"""
    rain: float = _f(0.0, lo=0.0, hi=1.0)
    """rain intensity [0..1]"""
    visibility_m: float = _f(2000.0, lo=1.0)
    """meteorological visibility (5 % contrast) [m]"""
    fog_rgb: RGB = _f((190.0, 205.0, 220.0), lo=0.0, hi=255.0)
    """colour the scene fades to (RGB 0-255)"""
    lidar_dropout: float = _f(0.0, lo=0.0, hi=1.0)
    """fraction of lidar returns lost at random"""
    lidar_range_noise_m: float = _f(0.01, lo=0.0)
    """std of the lidar range noise [m]"""
    lidar_clutter: float = _f(0.0, lo=0.0)
    """mean number of spurious near-range returns per frame (Poisson)"""
    lidar_max_range_m: float = _f(100.0, lo=0.0)
    """hard cap on the lidar range in this weather [m]"""
    camera_noise: float = _f(1.5, lo=0.0)
    """std of the camera pixel noise [grey levels]"""
    camera_contrast: float = _f(1.0, lo=0.0, hi=2.0)
    """contrast multiplier about mid-grey"""
    lens_blur_px: int = _f(0, lo=0, hi=9)
    """box blur radius [px], 0 = none"""

    @property
    def extinction_per_m(self) -> float:
        """Koschmieder: contrast falls to 5 % at the visibility, exp(-beta V) = 0.05."""
        return 3.0 / self.visibility_m


@dataclass(frozen=True)
class DaylightPreset:
    """Scene lighting (fields documented in daylight.toml)."""

    name: str = "noon"
    description: str = ""
    ambient: float = _f(1.0, lo=0.0, hi=1.5)
    """overall brightness [0..1]"""
    tint_rgb: RGB = _f((1.0, 1.0, 1.0), lo=0.0, hi=2.0)
    """colour of the light (RGB multipliers)"""
    sky_top_rgb: RGB = _f((80.0, 135.0, 215.0), lo=0.0, hi=255.0)
    sky_horizon_rgb: RGB = _f((185.0, 210.0, 235.0), lo=0.0, hi=255.0)
    sun_elevation_deg: float = _f(65.0, lo=-90.0, hi=90.0)
    sun_azimuth_deg: float = _f(120.0, lo=-360.0, hi=360.0)
    """map frame, ccw from +x [deg]"""
    sun_strength: float = _f(0.6, lo=0.0, hi=1.0)
    """weight of direct sun in the face shading"""
    glare: float = _f(0.0, lo=0.0, hi=1.0)
    """low-sun glare strength"""
    headlights: bool = _f(False)
    """vehicles' lamps lit"""
    headlight_gain: float = _f(0.0, lo=0.0, hi=2.0)
    """light the ego's headlights add on the road ahead"""
    camera_noise: float = _f(0.0, lo=0.0)
    """extra sensor noise in this light [grey levels]"""

    @property
    def sun_dir(self) -> tuple[float, float, float]:
        """Unit vector towards the sun, map frame (x, y, z up)."""
        el, az = math.radians(self.sun_elevation_deg), math.radians(self.sun_azimuth_deg)
        return (math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el))


_KINDS = {"weather": WeatherPreset, "daylight": DaylightPreset}


@lru_cache(maxsize=None)
def _load_all(kind: str, path: str) -> dict:
    cls = _KINDS[kind]
    try:
        data = tomllib.loads(Path(path).read_text())
    except FileNotFoundError:
        raise ConfigError(path, None, f"{kind} presets file not found") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(path, None, f"invalid TOML: {exc}") from None
    out = {}
    for name, table in data.items():
        if not isinstance(table, dict):
            raise ConfigError(path, name, "each preset must be a table")
        if "name" in table:
            raise ConfigError(path, f"{name}.name", "the table name is the preset name")
        out[name] = build_dataclass(cls, {"name": name, **table}, path, prefix=f"{name}.")
    return out


def preset_file(kind: str) -> Path:
    return PRESETS_DIR / f"{kind}.toml"


def load_presets(kind: str, path: str | Path | None = None) -> dict:
    """All presets of ``kind`` ('weather' or 'daylight'), by name."""
    if kind not in _KINDS:
        raise ValueError(f"kind must be one of {list(_KINDS)}, got {kind!r}")
    return dict(_load_all(kind, str(path or preset_file(kind))))


def weather_preset(name: "str | WeatherPreset | None" = None) -> WeatherPreset:
    """A weather preset by name (None: 'clear'); a preset object passes through."""
    if isinstance(name, WeatherPreset):
        return name
    presets = load_presets("weather")
    key = name or "clear"
    if key not in presets:
        raise ConfigError(str(preset_file("weather")), None, f"unknown weather '{key}' (known: {', '.join(presets)})")
    return presets[key]


def daylight_preset(name: "str | DaylightPreset | None" = None) -> DaylightPreset:
    """A daylight preset by name (None: 'noon'); a preset object passes through."""
    if isinstance(name, DaylightPreset):
        return name
    presets = load_presets("daylight")
    key = name or "noon"
    if key not in presets:
        raise ConfigError(str(preset_file("daylight")), None, f"unknown daylight '{key}' (known: {', '.join(presets)})")
    return presets[key]
