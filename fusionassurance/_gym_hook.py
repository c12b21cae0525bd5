"""Registers ``fusionassurance/Route-v0`` with gymnasium without importing it:
``install()`` registers at once when gymnasium is imported already, else puts
a finder on ``sys.meta_path`` that registers right after gymnasium's own
import finishes (and then leaves). Where gymnasium is not installed, nothing
ever happens. Costs no import at ``import fusionassurance``."""

from __future__ import annotations

import sys

ENV_ID = "fusionassurance/Route-v0"
ENTRY_POINT = "fusionassurance.gym_env:RouteEnv"


def register() -> None:
    """Register the environment with gymnasium (imports gymnasium; idempotent)."""
    from gymnasium.envs.registration import register as gym_register, registry

    if ENV_ID not in registry:
        gym_register(id=ENV_ID, entry_point=ENTRY_POINT, nondeterministic=False)


class _AfterGymnasium:
    """A meta-path finder that only watches for 'gymnasium': it lets the normal finders find it and
    wraps the loader's exec_module so that ``register()`` runs once gymnasium is whole."""

    def find_spec(self, name, path=None, target=None):
        if name != "gymnasium":
            return None
        uninstall()
        from importlib.util import find_spec

        spec = find_spec(name)
        loader = getattr(spec, "loader", None)
        if spec is None or loader is None or not hasattr(loader, "exec_module"):
            return spec
        exec_module = loader.exec_module

        def exec_then_register(module):
            exec_module(module)
            try:
                register()
            except Exception:  # noqa: BLE001 - a gymnasium without the registry we know: no environment
                pass

        loader.exec_module = exec_then_register
        return spec


_HOOK = _AfterGymnasium()


def install() -> None:
    """Register now (gymnasium imported already) or when gymnasium is imported."""
    if "gymnasium.envs.registration" in sys.modules:
        register()
    elif "gymnasium" not in sys.modules and _HOOK not in sys.meta_path:
        sys.meta_path.insert(0, _HOOK)


def uninstall() -> None:
    try:
        sys.meta_path.remove(_HOOK)
    except ValueError:
        pass
