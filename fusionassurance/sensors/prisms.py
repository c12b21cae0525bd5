"""Boxes standing on the ground (buildings, poles, signal heads, actors): the
one shape the camera, the lidar and the BEV draw, as columns of arrays."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Prisms:
    """Oriented boxes extruded from z0 to z1 (map frame), one row each."""

    cx: np.ndarray
    cy: np.ndarray
    yaw: np.ndarray
    hl: np.ndarray
    """half length (along yaw) [m]"""
    hw: np.ndarray
    """half width [m]"""
    z0: np.ndarray
    z1: np.ndarray
    mat: np.ndarray
    """``Material`` (int8)"""
    kind: np.ndarray
    """``Kind`` (int8)"""
    rgb: np.ndarray
    """(P, 3) float32 albedo 0-255"""
    ref: np.ndarray
    """(P,) int32: row into the signals / stop-sign tables for HEAD / SIGN, else -1"""

    FIELDS = ("cx", "cy", "yaw", "hl", "hw", "z0", "z1", "mat", "kind", "rgb", "ref")

    @classmethod
    def empty(cls) -> "Prisms":
        z = np.zeros(0)
        return cls(z, z, z, z, z, z, z, np.zeros(0, np.int8), np.zeros(0, np.int8), np.zeros((0, 3), np.float32),
                   np.zeros(0, np.int32))

    @classmethod
    def from_rows(cls, rows: list[tuple]) -> "Prisms":
        """rows of (cx, cy, yaw, length, width, z0, z1, mat, kind, (r, g, b), ref)."""
        if not rows:
            return cls.empty()
        cols = list(zip(*rows))
        f = lambda i: np.asarray(cols[i], np.float64)
        return cls(f(0), f(1), f(2), f(3) / 2.0, f(4) / 2.0, f(5), f(6), np.asarray(cols[7], np.int8),
                   np.asarray(cols[8], np.int8), np.asarray(cols[9], np.float32).reshape(-1, 3),
                   np.asarray(cols[10], np.int32))

    def __len__(self) -> int:
        return len(self.cx)

    def take(self, idx: np.ndarray) -> "Prisms":
        return Prisms(*(getattr(self, k)[idx] for k in self.FIELDS))

    @staticmethod
    def concat(parts: list["Prisms"]) -> "Prisms":
        parts = [p for p in parts if len(p)]
        if not parts:
            return Prisms.empty()
        if len(parts) == 1:
            return parts[0]
        return Prisms(*(np.concatenate([getattr(p, k) for p in parts]) for k in Prisms.FIELDS))

    def corners_xy(self) -> np.ndarray:
        """(P, 4, 2) footprint corners, counter-clockwise."""
        c, s = np.cos(self.yaw), np.sin(self.yaw)
        lx = np.array([1, -1, -1, 1])[None, :] * self.hl[:, None]
        ly = np.array([1, 1, -1, -1])[None, :] * self.hw[:, None]
        x = self.cx[:, None] + c[:, None] * lx - s[:, None] * ly
        y = self.cy[:, None] + s[:, None] * lx + c[:, None] * ly
        return np.stack([x, y], axis=2)
