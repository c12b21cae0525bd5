"""The same record on every machine: numerical libraries pick their kernels
by the CPU they find (numpy's SIMD dispatch, PyTorch's ATen capability,
MKL, oneDNN, OpenBLAS), and a kernel of another instruction set rounds
differently. A closed-loop drive amplifies one ulp into another route
(measured: the same pointpillars-mpc route with ATen's 'default' kernels
instead of AVX2, or with MKL and oneDNN capped at SSE4, ends with another
trace). So every process of this package caps those libraries at one
instruction set, AVX2 (x86-64-v3), before they load, and each record
carries the resulting ``fingerprint``: a resumed batch keeps only records
of the same fingerprint (``evaluation.batch.finished``).

``pin()`` runs when the package is imported (``fusionassurance/__init__``);
it must come before numpy or torch is imported to act on them, which
runner.py, the batch's spawned workers and the Ray tasks guarantee. A
variable already set in the environment is left as it is (and recorded).
A machine without AVX2 gets no caps and a fingerprint of its own."""

from __future__ import annotations

import functools
import hashlib
import json
import os
import platform
import sys

_CAPS_AVX2 = {
    "NPY_DISABLE_CPU_FEATURES": "X86_V4 AVX512_ICL AVX512_SPR",  # numpy 2.x dispatch groups above x86-64-v3
    "ATEN_CPU_CAPABILITY": "avx2",  # PyTorch's vectorised ATen kernels
    "MKL_CBWR": "AVX2",  # MKL's conditional numerical reproducibility: AVX2 code paths on every AVX2 machine
    "ONEDNN_MAX_CPU_ISA": "AVX2",  # oneDNN (torch's mkldnn) kernels
    "OPENBLAS_CORETYPE": "Haswell",  # OpenBLAS (numpy, scipy) kernels: AVX2 + FMA
}
PINNED_VARS = tuple(_CAPS_AVX2)


@functools.lru_cache(maxsize=None)
def _cpuinfo(field: str) -> str | None:
    """The first ``field`` line of /proc/cpuinfo (read once per process)."""
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith(field):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return None


def _cpu_flags() -> set[str]:
    return set((_cpuinfo("flags") or "").split())


def _cpu_model() -> str:
    return _cpuinfo("model name") or platform.processor() or platform.machine()


def caps() -> dict[str, str]:
    """The caps this machine takes: the AVX2 set where the CPU has AVX2 and
    FMA on x86-64, none elsewhere."""
    if platform.machine() in ("x86_64", "AMD64") and {"avx2", "fma"} <= _cpu_flags():
        return dict(_CAPS_AVX2)
    return {}


def pin() -> None:
    """Set the caps in this process's environment (child processes inherit
    them); variables the user set stay."""
    for key, value in caps().items():
        os.environ.setdefault(key, value)


def fingerprint() -> dict:
    """What decides the kernels of this process: the pinned variables as they
    are, numpy's SIMD features in use, and the machine. ``signature`` hashes
    the parts that decide the numbers (the variables and numpy's features),
    not the CPU model: two AVX2 machines under the same caps share it."""
    env = {k: os.environ.get(k) for k in PINNED_VARS}
    simd: list[str] = []
    if "numpy" in sys.modules:
        try:
            from numpy._core import _multiarray_umath as umath
        except ImportError:  # numpy 1.x
            from numpy.core import _multiarray_umath as umath  # type: ignore[no-redef]
        # the baseline and the dispatch targets in use (not every flag: those do not pick kernels)
        feats = umath.__cpu_features__
        simd = list(umath.__cpu_baseline__) + [k for k in umath.__cpu_dispatch__ if feats.get(k)]
    decides = {"env": env, "numpy_simd": simd, "machine": platform.machine()}
    sig = hashlib.sha256(json.dumps(decides, sort_keys=True).encode()).hexdigest()[:16]
    return {"signature": sig, **decides, "cpu": _cpu_model(),
            "avx512": "avx512f" in _cpu_flags()}


def signature() -> str:
    return fingerprint()["signature"]


def signature_of(rec: dict) -> str | None:
    """The signature a record was made under (None: a record from before
    records carried a fingerprint, of unknown kernels)."""
    n = rec.get("numerics")
    return n.get("signature") if isinstance(n, dict) else None
