"""The one place where SUMO's conventions meet ours.

SUMO reports a vehicle's position at the FRONT-BUMPER centre and its angle
in navigational degrees (0 = north, clockwise). We use box centres (or the
ego's centre of mass) and yaw in radians counter-clockwise from +x.
Persons are positioned at their centre in SUMO... but with the same angle
convention."""

from __future__ import annotations

import math


def yaw_to_sumo_angle(yaw: float) -> float:
    """Mathematical yaw [rad] -> SUMO angle [deg], in [0, 360)."""
    return (90.0 - math.degrees(yaw)) % 360.0


def sumo_angle_to_yaw(angle_deg: float) -> float:
    """SUMO angle [deg] -> mathematical yaw [rad], in [-pi, pi)."""
    return (math.radians(90.0 - angle_deg) + math.pi) % (2.0 * math.pi) - math.pi


def front_to_point(x: float, y: float, yaw: float, back_m: float) -> tuple[float, float]:
    """A point back_m behind the front bumper (x, y) along yaw."""
    return x - back_m * math.cos(yaw), y - back_m * math.sin(yaw)


def point_to_front(x: float, y: float, yaw: float, ahead_m: float) -> tuple[float, float]:
    """The front bumper, ahead_m ahead of the point (x, y) along yaw."""
    return x + ahead_m * math.cos(yaw), y + ahead_m * math.sin(yaw)


def sumo_vehicle_to_centre(x: float, y: float, angle_deg: float, length_m: float) -> tuple[float, float, float]:
    """SUMO vehicle pose (front bumper, navigational degrees) -> box centre
    (x, y) and yaw [rad]."""
    yaw = sumo_angle_to_yaw(angle_deg)
    cx, cy = front_to_point(x, y, yaw, length_m / 2.0)
    return cx, cy, yaw


def ego_cog_to_sumo(x: float, y: float, yaw: float, cog_to_front_m: float) -> tuple[float, float, float]:
    """Ego centre of mass pose -> SUMO front-bumper position and angle, for
    ``vehicle.moveToXY``."""
    fx, fy = point_to_front(x, y, yaw, cog_to_front_m)
    return fx, fy, yaw_to_sumo_angle(yaw)
