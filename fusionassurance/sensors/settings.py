"""Sensor settings: every default in one place, with its unit.

Mounts are given in the EGO frame of ``planner_output`` (origin at the ego's
centre of mass, x forward, y left) with z up from the road surface."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..core.schema import setting as _f


@dataclass(frozen=True)
class CameraConfig:
    """One pinhole camera (no distortion, zero roll and pitch)."""

    name: str = "front"
    width_px: int = _f(160, lo=16, hi=4096)
    height_px: int = _f(120, lo=16, hi=4096)
    fov_deg: float = _f(100.0, lo=10.0, hi=170.0)
    """horizontal field of view [deg]"""
    yaw_deg: float = _f(0.0, lo=-180.0, hi=180.0)
    """viewing direction in the ego frame, ccw (left) positive [deg]"""
    x_m: float = 1.3
    """mount, ego frame [m]"""
    y_m: float = 0.0
    z_m: float = _f(1.7, lo=0.1)
    """mount height above the road [m]"""
    pitch_deg: float = _f(0.0, lo=-30.0, hi=30.0)
    """downward tilt, positive looks down [deg]"""


def _interfuser_cameras() -> tuple[CameraConfig, ...]:
    # InterFuser's layout: front, and left/right turned by 60 deg, all 100 deg FOV
    return (CameraConfig("front", yaw_deg=0.0), CameraConfig("left", yaw_deg=60.0),
            CameraConfig("right", yaw_deg=-60.0))


@dataclass(frozen=True)
class LidarConfig:
    """A spinning lidar: ``beams`` channels evenly spread over
    [fov_down_deg, fov_up_deg], ``azimuth_steps`` columns over 360 deg."""

    beams: int = _f(32, lo=1, hi=256)
    azimuth_steps: int = _f(720, lo=8, hi=8192)
    """columns per revolution (720 = 0.5 deg)"""
    fov_up_deg: float = _f(2.0, lo=-90.0, hi=90.0)
    fov_down_deg: float = _f(-25.0, lo=-90.0, hi=90.0)
    range_m: float = _f(40.0, lo=1.0)
    """maximum range [m] (the network crops [-l_y, 0, l_y, l_x] = 14/28 m)"""
    min_range_m: float = _f(0.5, lo=0.0)
    x_m: float = 0.0
    """mount, ego frame [m]"""
    y_m: float = 0.0
    z_m: float = _f(2.1, lo=0.1)
    """mount height above the road [m]"""
    min_intensity: float = _f(0.015, lo=0.0)
    """returns weaker than this are lost (fog, dark wet asphalt)"""


@dataclass(frozen=True)
class BevConfig:
    """The ego-centred BEV raster (rows along ego x, columns along ego y)."""

    x_min_m: float = -8.0
    x_max_m: float = 28.0
    y_min_m: float = -14.0
    y_max_m: float = 14.0
    cell_m: float = _f(0.25, lo=0.02)


@dataclass(frozen=True)
class LabelConfig:
    """How training labels are read from ground truth."""

    light_range_m: float = _f(15.0, lo=0.0)
    """a red / yellow light this close ahead sets ``red_light`` [m] (the oracle's)"""
    stop_sign_range_m: float = _f(10.0, lo=0.0)
    """a stop line this close ahead sets ``stop_sign`` [m]"""
    target_point_m: float = _f(20.0, lo=1.0)
    """the goal point the network is conditioned on, this far along the route [m]"""


@dataclass(frozen=True)
class SensorConfig:
    """The whole sensor suite."""

    cameras: tuple[CameraConfig, ...] = field(default_factory=_interfuser_cameras)
    lidar: LidarConfig = LidarConfig()
    bev: BevConfig = BevConfig()
    labels: LabelConfig = LabelConfig()
    draw_range_m: float = _f(60.0, lo=5.0)
    """cameras draw objects and structures this close [m]"""
    texture_m: float = _f(0.125, lo=0.02, hi=1.0)
    """ground texture resolution [m / texel]"""
    opencv_threads: int = _f(1, lo=0)
    """OpenCV worker threads, set process-wide when a suite is made (its thread pool
    costs more than it gains on these small images: one core is the budget);
    0 leaves OpenCV's setting alone"""
