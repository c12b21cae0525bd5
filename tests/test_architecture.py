"""The package's layers, read from its source (docs/reference.md, "Layout"):
every import points to a lower layer, function-local imports included; no
module imports itself back through others; no private name crosses parts;
no module is longer than 600 lines."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "fusionassurance"

LAYERS = {
    "core": 0,
    "world": 1, "control": 1,
    "sensors": 2, "scoring": 2,
    "model": 3, "report": 3,
    "agents": 4,
    "running": 5,
    "experiments": 6,
}
INTERFACE = 7
"""the modules directly in fusionassurance/ (cli, api, gym_env, ...): they may import any part and each other"""
MAX_LINES = 600


def part_of(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ""


def layer_of(module: str) -> int:
    name = part_of(module)
    return LAYERS.get(name, INTERFACE) if (PACKAGE / name).is_dir() else INTERFACE


def _module_name(path: Path) -> tuple[str, str]:
    rel = path.relative_to(PACKAGE.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        return ".".join(parts[:-1]), ".".join(parts[:-1])
    return ".".join(parts), ".".join(parts[:-1])


def _is_module(name: str) -> bool:
    p = PACKAGE.parent / name.replace(".", "/")
    return p.with_suffix(".py").is_file() or (p / "__init__.py").is_file()


def imports_of(source: str, module: str, package: str) -> list[tuple[str, str, int]]:
    """(imported module, imported name or '', line) of every import of the
    package in ``source``, wherever it stands (module level, function,
    ``if TYPE_CHECKING``)."""
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            out += [(a.name, "", node.lineno) for a in node.names if a.name.split(".")[0] == "fusionassurance"]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] != "fusionassurance":
                continue
            for a in node.names:
                full = f"{target}.{a.name}"
                out.append((full, "", node.lineno) if _is_module(full) else (target, a.name, node.lineno))
    return out


def graph() -> dict[str, list[tuple[str, str, int]]]:
    edges = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        module, package = _module_name(path)
        edges[module] = imports_of(path.read_text(), module, package)
    return edges


def cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one node (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


@pytest.fixture(scope="module")
def edges():
    return graph()


def test_every_import_points_to_a_lower_layer(edges):
    assert set(LAYERS) == {p.name for p in PACKAGE.iterdir() if (p / "__init__.py").is_file()}, \
        "a part without a layer (or a layer without its folder): add it to LAYERS and docs/reference.md"
    wrong = [f"{m} (layer {layer_of(m)}) -> {t} (layer {layer_of(t)}), line {line}"
             for m, targets in edges.items() for t, _name, line in targets
             if part_of(t) != part_of(m) and layer_of(m) != INTERFACE and layer_of(t) >= layer_of(m)]
    assert not wrong, "imports that point up or sideways:\n" + "\n".join(wrong)


def test_no_module_imports_itself_back(edges):
    modules = {m: {t for t, _n, _l in targets if t in edges and t != m} for m, targets in edges.items()}
    assert cycles(modules) == []


def test_no_private_name_crosses_parts(edges):
    private = [f"{m} takes {t}.{name}" for m, targets in edges.items() for t, name, _l in targets
               if name.startswith("_") and part_of(t) != part_of(m)]
    assert not private


def test_no_module_is_longer_than_the_limit():
    long = {str(p.relative_to(PACKAGE)): n for p in PACKAGE.rglob("*.py")
            if (n := len(p.read_text().splitlines())) > MAX_LINES}
    assert not long


def test_the_checks_see_what_they_should():
    """The checker itself, on known source: a function-local import counts,
    a relative import resolves, a cycle is found."""
    src = "from ..world.route import RouteSpec\ndef f():\n    from ..running import batch\n    from . import _x\n"
    got = imports_of(src, "fusionassurance.agents.thing", "fusionassurance.agents")
    assert ("fusionassurance.world.route", "RouteSpec", 1) in got
    assert ("fusionassurance.running.batch", "", 3) in got
    assert ("fusionassurance.agents", "_x", 4) in got
    assert layer_of("fusionassurance.running.batch") == 5 > layer_of("fusionassurance.agents.thing") == 4
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def function_local_imports(source: str) -> list[tuple[int, str]]:
    """(line, text) of every import inside a function."""
    lines = source.splitlines()
    out = []
    for fn in ast.walk(ast.parse(source)):
        if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
            out += [(n.lineno, lines[n.lineno - 1].strip()) for n in ast.walk(fn) if isinstance(n, (ast.Import, ast.ImportFrom))]
    return sorted(set(out))


def test_function_local_imports_say_why():
    """Below the interfaces, an import inside a function is there because what
    it loads is heavy or optional (torch, casadi, libsumo, ray, pandas, ...),
    and its line says so (``# lazy: ...``); every other import is at the top of
    its module. The interfaces (cli, api, gym_env) import lazily to start fast,
    as their docstrings say."""
    silent = []
    for path in sorted(PACKAGE.rglob("*.py")):
        module, _package = _module_name(path)
        if layer_of(module) == INTERFACE:
            continue
        silent += [f"{path.relative_to(PACKAGE)}:{line}: {text}" for line, text in function_local_imports(path.read_text())
                   if "# lazy" not in text]
    assert not silent, "function-local imports without a reason:\n" + "\n".join(silent)
    assert function_local_imports("def f():\n    import torch  # lazy: loads torch\n") == [(2, "import torch  # lazy: loads torch")]
