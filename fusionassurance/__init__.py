"""FusionAssurance-SUMO: a SUMO-coupled testbed for safety controllers behind
end-to-end driving planners. Each sub-package is one role:

- ``world``      SUMO session, networks, traffic, ego plant and coupling, ground truth
- ``sensors``    synthetic cameras, lidar and BEV rendered from the world
- ``model``      the planner network (torch)
- ``control``    vehicle model, controllers (MPC + potential fields, PID, InterFuser)
- ``agents``     named compositions of the above, looked up in one registry
- ``evaluation`` scoring, route records and the batch evaluator

The Python API (``api``; imported when first used, so that ``import
fusionassurance`` stays cheap): ``evaluate``, ``make_world``, ``load_routes``.
Plug-ins: ``plugins``; the command line: ``cli`` (``fusionassurance ...``,
``python -m fusionassurance ...``, ``runner.py ...``). With gymnasium
installed, importing the package registers the environment
``fusionassurance/Route-v0`` (``gym_env``) with it: at once when gymnasium is
imported already, else when it is (nothing is imported here for it).
Interfaces: ``docs/plugins.md``, ``docs/gym.md``.
"""

__version__ = "0.1.0"

from .core import numerics as _numerics

_numerics.pin()  # before numpy or torch loads: the same kernels on every machine (numerics.py)

_API = {"evaluate": "api", "make_world": "api", "load_routes": "api"}
__all__ = ["evaluate", "make_world", "load_routes", "__version__"]


def __getattr__(name):  # PEP 562: the API's modules load on first use
    if name in _API:
        from importlib import import_module

        value = getattr(import_module(f"{__name__}.{_API[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


from . import _gym_hook as _gym_hook  # noqa: E402

_gym_hook.install()
