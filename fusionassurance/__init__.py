"""FusionAssurance-SUMO: a SUMO-coupled testbed for safety controllers behind
end-to-end driving planners. Each sub-package is one role:

- ``world``      SUMO session, networks, traffic, ego plant and coupling, ground truth
- ``sensors``    synthetic cameras, lidar and BEV rendered from the world
- ``model``      the planner network (torch)
- ``control``    vehicle model, controllers (MPC + potential fields, PID, InterFuser)
- ``agents``     named compositions of the above, looked up in one registry
- ``evaluation`` scoring, route records and the batch evaluator
"""

__version__ = "0.1.0"

from . import numerics as _numerics

_numerics.pin()  # before numpy or torch loads: the same kernels on every machine (numerics.py)
