"""The console command (issue 30 item 4): ``fusionassurance`` (pyproject's [project.scripts]),
``python -m fusionassurance``, ``python -m fusionassurance.cli`` and ``runner.py`` are one command line
(fusionassurance/cli.py); runner.py is a shim."""

from __future__ import annotations

import importlib.metadata
import subprocess
import sys
import tomllib
from pathlib import Path

import fusionassurance
from fusionassurance import cli

REPO_ROOT = Path(fusionassurance.__file__).resolve().parents[1]
COMMANDS = ("routes", "agents", "evaluate", "build-nets", "bench", "collect", "train", "render", "case", "stress",
            "paper", "reproduce", "summarize", "report", "audit-fcd")


def _run(*args):
    return subprocess.run([sys.executable, *args], cwd=REPO_ROOT, capture_output=True, text=True, timeout=120)


def test_the_package_module_and_the_cli_module_print_the_same_help():
    by_package = _run("-m", "fusionassurance", "--help")
    by_module = _run("-m", "fusionassurance.cli", "--help")
    assert by_package.returncode == 0 and by_module.returncode == 0, by_package.stderr + by_module.stderr
    assert by_package.stdout.startswith("usage: fusionassurance ")
    assert by_package.stdout == by_module.stdout
    assert all(c in by_package.stdout for c in COMMANDS)
    evaluate = _run("-m", "fusionassurance", "evaluate", "--help")
    assert "--controller" in evaluate.stdout and "FILE.py:Class" in evaluate.stdout


def test_runner_py_is_a_shim_of_the_same_command_line():
    text = (REPO_ROOT / "runner.py").read_text()
    assert len(text.splitlines()) <= 3 and "from fusionassurance.cli import main" in text
    proc = _run("runner.py", "--help")
    assert proc.returncode == 0 and proc.stdout.startswith("usage: runner.py ")
    words = proc.stdout.replace("runner.py", "fusionassurance").split()  # the same, but for the name (and indents)
    assert words == _run("-m", "fusionassurance", "--help").stdout.split()


def test_the_console_script_entry_point_resolves_to_the_command_line():
    project = tomllib.loads((REPO_ROOT / "pyproject.toml").read_text())["project"]
    value = project["scripts"]["fusionassurance"]
    ep = importlib.metadata.EntryPoint(name="fusionassurance", value=value, group="console_scripts")
    assert ep.load() is cli.main
    # what the installed script runs: main() with no arguments reads sys.argv; its exit status is the return
    assert cli.main(["agents"]) == 0


def test_main_returns_2_with_one_line_for_bad_input(capsys):
    assert cli.main(["evaluate", "--agent", "nope", "--routes", "town01_01"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: --agent: unknown agent 'nope'")
