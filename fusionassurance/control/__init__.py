"""Control: the vehicle model of eq. (1) and the controllers that consume a
PlannerOutput plus the ego's measured state."""
