"""Plug-ins: a user's ``Agent`` or ``Controller`` class, named by a spec string.

    path/to/file.py:ClassName      a Python file anywhere (loaded from its bytes)
    package.module:ClassName       an importable module

``--agent SPEC`` drives a user's agent (``make_agent``); ``--agent oracle|network
--controller SPEC`` puts a user's controller behind the oracle or the planner
network (``make_controller``; a ``.toml`` controller preset needs no plug-in).
Each loaded class is remembered with the SHA-256 of the file that defines it:
an agent's configuration (``running.episode.agent_config``) lists its
plug-ins (``fingerprint``), so its hash, and with it ``--resume``, follow the
plug-in's code. A spec that cannot be loaded, or names a class of the wrong
kind, is one ``ConfigError`` naming the file; an exception a plug-in raises
while a route is driven ends that route (failed) with the traceback's last
line and the plug-in file's line (``error_site``). The interfaces:
``docs/plugins.md``."""

from __future__ import annotations

import hashlib
import importlib
import importlib.util
import inspect
import re
import sys
import traceback
from dataclasses import dataclass
from pathlib import Path

from ..control.base import Controller
from ..control.factory import make_controller as preset_controller
from ..core.errors import ConfigError
from ..core.vehicle import VehicleParams
from .base import Agent


_SPEC = re.compile(r"^(?P<target>.+):(?P<attr>[A-Za-z_][A-Za-z0-9_]*)$")
_MODULE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*$")
_UNSAFE = re.compile(r"[^A-Za-z0-9_.-]+")


@dataclass(frozen=True)
class PluginInfo:
    """What a loaded plug-in class is."""

    spec: str
    """the spec as given ('dir/file.py:Class' or 'pkg.mod:Class')"""
    file: str
    """the file that defines the class (resolved)"""
    cls: str
    """the class's name"""
    sha256: str
    """SHA-256 of that file's bytes"""
    role: str
    """'agent' or 'controller'"""

    def as_dict(self) -> dict:
        """What an agent's configuration stores of it (``fingerprint``)."""
        return {"role": self.role, "spec": self.spec, "file": self.file, "class": self.cls, "sha256": self.sha256}


_INFO: dict[type, PluginInfo] = {}
"""every plug-in class loaded in this process -> its info"""
_FILES: dict[str, str] = {}
"""resolved plug-in file -> its spec (for error_site)"""
_MODULES: dict[tuple[str, str], object] = {}
"""(resolved file, sha256) -> the module loaded from it"""


# ------------------------------------------------------------------- specs
def is_spec(text) -> bool:
    """Whether ``text`` names a plug-in ('file.py:Class' or 'pkg.mod:Class'), not an agent name or a preset."""
    if not isinstance(text, str):
        return False
    m = _SPEC.match(text.strip())
    if m is None:
        return False
    target = m.group("target")
    return target.endswith(".py") or bool(_MODULE.match(target))


def parse_spec(text: str) -> tuple[str, str]:
    """'target:Class' -> (target, 'Class'); ConfigError when it is not a spec."""
    m = _SPEC.match(str(text).strip())
    if m is None or not is_spec(text):
        raise ConfigError(str(text), None, "not a plug-in spec: expected path/to/file.py:ClassName or "
                                           "package.module:ClassName")
    return m.group("target"), m.group("attr")


def label_of(spec: str) -> str:
    """The name records carry for a plug-in: 'stem.Class' for a file, 'module.Class' for a module
    (characters other than letters, digits, '_', '.', '-' replaced by '_')."""
    target, attr = parse_spec(spec)
    base = Path(target).stem if target.endswith(".py") else target
    return _UNSAFE.sub("_", f"{base}.{attr}")


def portable(value):
    """A spec without the folder of its file ('a/b/x.py:C' -> 'x.py:C'), other values unchanged: what a
    resume compares (a clone in another folder, a path given another way, is the same plug-in)."""
    if is_spec(value):
        target, attr = parse_spec(value)
        if target.endswith(".py"):
            return f"{Path(target).name}:{attr}"
    return value


# ----------------------------------------------------------------- loading
def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _import_error(source: str, exc: BaseException, file: str | None) -> ConfigError:
    """One line for a plug-in that cannot be imported: the exception and the line of the plug-in it came from."""
    line = None
    if isinstance(exc, SyntaxError) and exc.lineno and (file is None or str(exc.filename) == file):
        line = exc.lineno
    elif file is not None:
        for fr in reversed(traceback.extract_tb(exc.__traceback__)):
            if fr.filename == file:
                line = fr.lineno
                break
    where = f" (line {line})" if line else ""
    msg = exc.msg if isinstance(exc, SyntaxError) else str(exc)
    return ConfigError(source, None, f"cannot be imported: {type(exc).__name__}: {msg}{where}")


def _load_module(target: str) -> tuple[object, Path]:
    """The module of a spec's target and the file that holds it."""
    if target.endswith(".py"):
        path = Path(target).expanduser().resolve()
        if not path.is_file():
            raise ConfigError(target, None, "no such plug-in file")
        sha = _sha256(path)
        key = (str(path), sha)
        if key in _MODULES:
            return _MODULES[key], path
        name = "fa_plugin_" + _UNSAFE.sub("_", path.stem) + "_" + sha[:12]
        spec = importlib.util.spec_from_file_location(name, path)
        if spec is None or spec.loader is None:
            raise ConfigError(target, None, "cannot be imported: not a Python file")
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module  # dataclasses, pickling and typing look classes up by their module
        folder = str(path.parent)
        sys.path.insert(0, folder)  # the plug-in may import modules that lie beside it
        try:
            spec.loader.exec_module(module)
        except Exception as exc:  # noqa: BLE001 - anything a user's file raises is one error naming it
            sys.modules.pop(name, None)
            raise _import_error(target, exc, str(path)) from None
        finally:
            try:
                sys.path.remove(folder)
            except ValueError:
                pass
        _MODULES[key] = module
        return module, path
    try:
        found = importlib.util.find_spec(target)
    except ModuleNotFoundError:  # a parent package is missing
        found = None
    except (ImportError, ValueError) as exc:
        raise ConfigError(target, None, f"cannot be imported: {type(exc).__name__}: {exc}") from None
    if found is None:
        raise ConfigError(target, None, f"no module named '{target}' (is it installed, or on PYTHONPATH?)")
    origin = found.origin if found.origin and found.origin not in ("built-in", "frozen") else None
    try:
        module = importlib.import_module(target)
    except Exception as exc:  # noqa: BLE001
        raise _import_error(origin or target, exc, origin) from None
    file = getattr(module, "__file__", None) or origin
    if not file:
        raise ConfigError(target, None, "the module has no file to fingerprint (a namespace or built-in module)")
    return module, Path(file).resolve()


def load_class(spec: str, role: str) -> tuple[type, PluginInfo]:
    """The class a spec names, checked to be an ``Agent`` (role 'agent') or a ``Controller``
    (role 'controller') subclass that defines the abstract methods; ConfigError naming the file."""
    base, method = {"agent": (Agent, "act(obs) -> Command"),
                    "controller": (Controller, "step(plan, ego, dt_s) -> Command")}[role]
    target, attr = parse_spec(spec)
    module, path = _load_module(target)
    source = target if target.endswith(".py") else str(path)
    cls = getattr(module, attr, None)
    if cls is None:
        kinds = sorted(k for k, v in vars(module).items()
                       if inspect.isclass(v) and issubclass(v, base) and v is not base and v.__module__ == module.__name__)
        hint = f"; its {role} classes: {', '.join(kinds)}" if kinds else f"; it defines no {base.__name__} subclass"
        raise ConfigError(source, attr, f"no class '{attr}' in it{hint}")
    if not inspect.isclass(cls) or not issubclass(cls, base):
        what = type(cls).__name__ if not inspect.isclass(cls) else f"class {cls.__name__}"
        raise ConfigError(source, attr, f"'{attr}' ({what}) is not a {base.__module__}.{base.__name__} "
                                        f"subclass; a plug-in {role} subclasses it and defines {method} "
                                        "(docs/plugins.md)")
    missing = sorted(getattr(cls, "__abstractmethods__", ()))
    if missing:
        raise ConfigError(source, attr, f"'{attr}' does not define {', '.join(missing)} ({method}; docs/plugins.md)")
    file = inspect.getsourcefile(cls) or str(path)
    file_path = Path(file).resolve()
    sha = _sha256(file_path) if file_path.is_file() else _sha256(path)
    info = PluginInfo(spec=str(spec), file=str(file_path), cls=attr, sha256=sha, role=role)
    _INFO[cls] = info
    _FILES[str(file_path)] = str(spec)
    return cls, info


def _construct(cls: type, info: PluginInfo, kwargs: dict):
    try:
        return cls(**kwargs)
    except Exception as exc:  # noqa: BLE001
        site = error_site(exc)
        raise ConfigError(info.file, info.cls, f"cannot be made: {type(exc).__name__}: {exc}"
                                               + (f" ({site})" if site else "")) from None


def make_agent(spec: str, **kwargs):
    """A plug-in agent: its class made with ``kwargs`` (none from the command line)."""
    cls, info = load_class(spec, "agent")
    return _construct(cls, info, kwargs)


def make_controller(spec: str, vehicle=None):
    """A plug-in controller, made as ``Cls(vehicle=VehicleParams)`` when its constructor takes
    ``vehicle`` (as ``Controller``'s does), else ``Cls()``."""
    cls, info = load_class(spec, "controller")
    try:
        params = inspect.signature(cls).parameters
    except (TypeError, ValueError):
        params = {}
    takes = "vehicle" in params or any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params.values())
    return _construct(cls, info, {"vehicle": vehicle} if takes else {})


def any_controller(spec, vehicle=None):
    """The controller an agent is given: a plug-in spec (``file.py:Class``,
    ``package.module:Class``) makes the user's class, anything else is a
    preset name or TOML file (``control.factory.make_controller``)."""
    if is_spec(spec):
        return make_controller(str(spec), vehicle or VehicleParams())
    return preset_controller(spec, vehicle)


# -------------------------------------------------------- what a record signs
def fingerprint(agent) -> list[dict]:
    """The plug-ins an agent is made of: itself, and the controller it holds (``agent.controller``);
    [] for the shipped agents with shipped controllers (their configuration stays as it was)."""
    out = []
    for obj in (agent, getattr(agent, "controller", None)):
        info = _INFO.get(type(obj)) if obj is not None else None
        if info is not None:
            out.append(info.as_dict())
    return out


def owner_of(agent) -> str | None:
    """The plug-in file of an agent, or of its controller ('file (spec)'), when it has one."""
    prints = fingerprint(agent)
    return prints[0]["file"] if prints else None


def error_site(exc: BaseException) -> str | None:
    """'FILE, line N, in FUNC' of the innermost traceback frame that lies in a plug-in file, or None."""
    tb = traceback.extract_tb(exc.__traceback__)
    for fr in reversed(tb):
        if fr.filename in _FILES:
            return f"{fr.filename}, line {fr.lineno}, in {fr.name}"
    return None


def describe_error(exc: BaseException, agent=None) -> str:
    """The traceback's last line ('Type: message'), with the plug-in file and line it came from (or the
    agent's plug-in file when no frame lies in one)."""
    line = f"{type(exc).__name__}: {exc}"
    site = error_site(exc)
    if site is not None:
        return f"{line} ({site})"
    owner = owner_of(agent) if agent is not None else None
    return f"{line} (plug-in {owner})" if owner else line
