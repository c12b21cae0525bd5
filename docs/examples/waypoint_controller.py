"""An example plug-in controller (docs/plugins.md): waypoint following with a
safety brake, behind the oracle or the planner network.

    runner.py evaluate --agent oracle --controller docs/examples/waypoint_controller.py:WaypointController
    runner.py evaluate --agent network --controller docs/examples/waypoint_controller.py:WaypointController

Each step it gets the planner's ``PlannerOutput`` (ego frame: waypoints 0.5 s
apart, the BEV obstacle map, P(red light), P(stop sign), P(junction)) and the
ego's ``EgoMeasurement``, and returns a ``Command``: steering by pure pursuit
on the waypoints, speed from their spacing, a full brake when the plan says
red light or an obstacle sits in the corridor ahead. Tested by
tests/test_plugins.py."""

from __future__ import annotations

import math

import numpy as np

from fusionassurance.control.base import CONTROL_DT_S, Controller, EgoMeasurement
from fusionassurance.core.command import Command
from fusionassurance.core.planner_output import PlannerOutput


class WaypointController(Controller):
    """(PlannerOutput, EgoMeasurement) -> Command."""

    name = "waypoint"

    def __init__(self, vehicle=None, speed_gain: float = 1.0, corridor_half_width_m: float = 1.3):
        super().__init__(vehicle)  # self.vehicle: VehicleParams (limits, wheelbase)
        self.speed_gain = speed_gain
        """accel = gain * (planned speed - speed) [1/s]"""
        self.corridor_half_width_m = corridor_half_width_m
        """obstacles within this of the ego's x axis, ahead, brake [m]"""

    def reset(self) -> None:
        """A new route."""
        super().reset()

    def step(self, plan: PlannerOutput, ego: EgoMeasurement, dt_s: float = CONTROL_DT_S) -> Command:
        """One control step (every 0.1 s)."""
        veh = self.vehicle
        wp = plan.waypoints_m  # (10, 2), ego frame: x forward, y left, origin at the centre of mass
        aim = wp[min(1, len(wp) - 1)]
        dist = max(float(np.hypot(*aim)), 1.0)
        alpha = math.atan2(aim[1], aim[0])
        steer = math.atan2(2.0 * veh.wheelbase_m * math.sin(alpha), dist)
        v_plan = float(plan.planned_speeds_mps()[1])  # speed over waypoints 0 -> 1
        reach = 3.0 + ego.speed * 1.5
        blocked = any(0.0 < o.x < reach and abs(o.y) < self.corridor_half_width_m + o.width / 2.0
                      for o in plan.obstacles())
        brake = plan.p_red_light > 0.5 or plan.p_stop_sign > 0.5 and ego.speed > 0.1 or blocked
        accel = veh.accel_min_mps2 if brake and ego.speed > 0.05 else self.speed_gain * (v_plan - ego.speed)
        if brake and ego.speed <= 0.05:
            accel = -2.0  # standing: hold
        self._debug = {"v_plan": v_plan, "blocked": float(blocked), "brake": float(brake)}
        return Command(float(np.clip(accel, veh.accel_min_mps2, veh.accel_max_mps2)),
                       float(np.clip(steer, -veh.steer_max_rad, veh.steer_max_rad)))
