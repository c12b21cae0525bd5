"""Synthetic sensors rendered from the SUMO world: three RGB cameras (front,
left, right; InterFuser's layout), a spinning lidar and a BEV raster, with the
route's weather and daylight presets, plus training labels from ground truth.

Entry point: ``SensorSuite(config, seed).render(obs) -> SensorFrame`` and
``SensorSuite.labels(obs) -> dict``."""

from .bev import BEV_LAYERS, BevLayer, bev_rgb, lidar_histogram
from .settings import BevConfig, CameraConfig, LabelConfig, LidarConfig, SensorConfig
from .labels import frame_labels, future_waypoints, target_point
from .presets import DaylightPreset, WeatherPreset, daylight_preset, load_presets, weather_preset
from .suite import SensorFrame, SensorSuite

__all__ = [
    "BEV_LAYERS", "BevConfig", "BevLayer", "CameraConfig", "DaylightPreset", "LabelConfig", "LidarConfig",
    "SensorConfig", "SensorFrame", "SensorSuite", "WeatherPreset", "bev_rgb", "daylight_preset", "frame_labels",
    "future_waypoints", "lidar_histogram", "load_presets", "target_point", "weather_preset",
]
