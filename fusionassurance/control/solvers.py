"""The MPC's solver state for a configuration: ``make_problem`` picks the
casadi NLP (``mpc.MpcProblem``: ipopt or sqpmethod) or the fast SQP
(``fast_mpc.FastMpcProblem``) by ``cfg.solver.name``."""

from __future__ import annotations

import dataclasses

from ..core.vehicle import VehicleParams
from .settings import MpcConfig
from .fast_mpc import FastMpcProblem
from .mpc import MpcProblem, MpcProblemSpec, cached_problem


def make_problem(cfg: MpcConfig, vehicle: VehicleParams, solver: str | None = None):
    """A fresh solver state on a cached problem structure (building the NLP
    takes far longer than a solve). ``solver`` overrides ``cfg.solver.name``:
    ``sqp_fast`` gives a ``fast_mpc.FastMpcProblem``, ``ipopt`` /
    ``sqpmethod`` an ``MpcProblem``; both have the same ``solve``."""
    spec = MpcProblemSpec.from_config(cfg, vehicle)
    if solver is not None:
        spec = dataclasses.replace(spec, solver=solver)
    if spec.solver == "sqp_fast":
        return FastMpcProblem(spec, spec.max_time_ms)
    base = cached_problem(spec)
    prob = object.__new__(MpcProblem)
    prob.__dict__.update(base.__dict__)
    prob._warm = None
    return prob
