"""Compile casadi Functions to C once and cache the shared library.

``compiled(fn, key)`` writes ``fn`` as C with casadi's code generator,
builds it with the system C compiler (``cc``/``gcc``, ``-O2``) into a
per-user cache directory, keyed by a hash of the generated source, and
loads it back with ``casadi.external``. The next process finds the library
and loads it in milliseconds. Without a compiler (or when the build fails)
the casadi Function itself is returned, which gives the same numbers,
only slower; ``last_status()`` says which happened. (Checked: oracle-mpc
routes driven interpreted, ``FUSIONASSURANCE_NO_CODEGEN=1 runner.py reproduce``,
give the compiled runs' trace hashes bit for bit.) ``note_use`` /
``used()``: which kind the solvers built since ``forget_use()`` ran on, for the
evaluation record's ``numerics``.

Generating the C source takes seconds (casadi builds the symbolic graph
first), so a builder can skip it on the next run: ``indexed(key)`` finds the
libraries an earlier ``remember(key, ...)`` noted under a key of everything
that determines the source (the problem's structure, the source files that
build it, casadi's version), and loads them without building anything.

Cache directory: ``$FUSIONASSURANCE_CACHE`` or ``$XDG_CACHE_HOME`` /
``~/.cache``, then ``fusionassurance/codegen``. ``FUSIONASSURANCE_NO_CODEGEN=1``
disables compilation (the interpreted Function is used).
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import casadi as ca

_STATUS: dict[str, str] = {}
_USED: list[str] = []
_LIBS: dict[str, Path] = {}
"""library name -> the shared library ``compiled`` built or found for it"""


def cache_dir() -> Path:
    root = os.environ.get("FUSIONASSURANCE_CACHE")
    if root:
        return Path(root)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "fusionassurance" / "codegen"


def compiler() -> str | None:
    for name in (os.environ.get("CC"), "cc", "gcc", "clang"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def last_status(name: str) -> str:
    """'compiled', 'cached', 'interpreted (<why>)' for the Function ``name``."""
    return _STATUS.get(name, "unknown")


def note_use(status: str) -> None:
    """A solver built on generated code with this status ('compiled' or 'interpreted (why)')."""
    _USED.append(status)


def forget_use() -> None:
    _USED.clear()


def used() -> str:
    """'none' (no generated code since ``forget_use``), 'compiled', or the
    interpreted statuses (one per kind, joined by '; ')."""
    if not _USED:
        return "none"
    if all(st == "compiled" for st in _USED):
        return "compiled"
    return "; ".join(dict.fromkeys(st for st in _USED if st != "compiled"))


def compiled(fns: list[ca.Function], name: str, flags: tuple[str, ...] = ("-O2",)) -> list[ca.Function]:
    """The Functions ``fns`` compiled into one library ``name`` (cached)."""
    if os.environ.get("FUSIONASSURANCE_NO_CODEGEN"):
        _STATUS[name] = "interpreted (FUSIONASSURANCE_NO_CODEGEN)"
        return fns
    cc = compiler()
    if cc is None:
        _STATUS[name] = "interpreted (no C compiler)"
        return fns
    try:
        with tempfile.TemporaryDirectory() as tmp:
            gen = ca.CodeGenerator(f"{name}.c", {"with_header": False, "casadi_real": "double"})
            for f in fns:
                gen.add(f)
            src_path = Path(gen.generate(tmp + os.sep))
            source = src_path.read_bytes()
        digest = hashlib.sha256(source + " ".join(flags).encode() + ca.__version__.encode()).hexdigest()[:16]
        out_dir = cache_dir()
        lib = out_dir / f"{name}_{digest}.so"
        if lib.is_file():
            _STATUS[name] = "cached"
        else:
            out_dir.mkdir(parents=True, exist_ok=True)
            with tempfile.TemporaryDirectory(dir=out_dir) as tmp:
                c_file = Path(tmp) / f"{name}.c"
                c_file.write_bytes(source)
                tmp_lib = Path(tmp) / lib.name
                subprocess.run([cc, *flags, "-fPIC", "-shared", str(c_file), "-o", str(tmp_lib), "-lm"],
                               check=True, capture_output=True, timeout=600)
                os.replace(tmp_lib, lib)  # atomic: concurrent processes never see half a library
            _STATUS[name] = "compiled"
        _LIBS[name] = lib
        return [ca.external(f.name(), str(lib)) for f in fns]
    except (OSError, subprocess.SubprocessError, RuntimeError) as err:
        _STATUS[name] = f"interpreted ({type(err).__name__}: {str(err)[:200]})"
        return fns


# ------------------------------------------------- skipping the source generation
def index_key(*parts: str | bytes) -> str:
    """A key of everything that determines a set of generated sources."""
    h = hashlib.sha256(ca.__version__.encode())
    for part in parts:
        h.update(part if isinstance(part, bytes) else str(part).encode())
        h.update(b"\0")
    return h.hexdigest()[:24]


def _index_path(key: str) -> Path:
    return cache_dir() / "index" / f"{key}.json"


def remember(key: str, entries: dict[str, tuple[str, str]]) -> None:
    """Note, under ``key``, which library holds each function: ``entries`` is
    {what the builder calls it: (library name given to ``compiled``, the
    Function's name)}; only when every library was built or found."""
    if os.environ.get("FUSIONASSURANCE_NO_CODEGEN") or not all(lib in _LIBS for lib, _fn in entries.values()):
        return
    path = _index_path(key)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f"{path.name}.tmp{os.getpid()}")
        tmp.write_text(json.dumps({k: [str(_LIBS[lib]), fn] for k, (lib, fn) in entries.items()}))
        os.replace(tmp, path)
    except OSError:
        pass  # no index: the next run generates the source again


def indexed(key: str) -> dict[str, ca.Function] | None:
    """The functions ``remember(key, ...)`` noted, loaded from their libraries;
    None when there is no such note, a library is gone or does not load."""
    if os.environ.get("FUSIONASSURANCE_NO_CODEGEN"):
        return None
    try:
        entries = json.loads(_index_path(key).read_text())
        if not all(Path(lib).is_file() for lib, _fn in entries.values()):
            return None
        return {k: ca.external(fn, lib) for k, (lib, fn) in entries.items()}
    except (OSError, ValueError, RuntimeError):
        return None
