"""The same record on every machine: numerical libraries pick their kernels
by the CPU they find (numpy's SIMD dispatch, PyTorch's ATen capability,
MKL, oneDNN, OpenBLAS), and a kernel of another instruction set rounds
differently. A closed-loop drive amplifies one ulp into another route
(measured: the same pointpillars-mpc route with ATen's 'default' kernels
instead of AVX2, or with MKL and oneDNN capped at SSE4, ends with another
trace). So every process of this package caps those libraries at one
instruction set, AVX2 (x86-64-v3), before they load, and each record
carries the resulting ``fingerprint``: a resumed batch keeps records of
known kernels, and with ``same_kernels`` only those of this machine's
(``running.tasks.finished``).

``pin()`` runs when the package is imported (``fusionassurance/__init__``);
it must come before numpy or torch is imported to act on them, which
runner.py, the batch's spawned workers and the Ray tasks guarantee. A
variable already set in the environment is left as it is (and recorded).
A machine without AVX2 gets no caps and a fingerprint of its own.

MKL (PyTorch's BLAS: the network's linear layers and attention) honours
``MKL_CBWR=AVX2`` on Intel CPUs only; on any other vendor it takes its AUTO
branch, the kernels that CPU picks (MKL's "Specifying code branches": other
settings than AUTO and COMPATIBLE are for Intel processors). Measured: the
network rows' records of an AMD EPYC do not reproduce on an Intel Xeon under
the same caps, the expert's and the oracle rows' do. So a record whose agent
ran the network (``note_torch``) signs the MKL branch it ran on as well
(``mkl_branch``); a record that did not keeps the signature it had before.
A network agent on ONNX Runtime that drives without importing torch
(``model.kernels``' twins of the point stage's kernels) signs the same: the
twins repeat MKL's AVX2 branch bit for bit and stand in only where that is
the branch torch would take (an Intel CPU under ``MKL_CBWR=AVX2``), so its
records are signed as those of a run with torch loaded, and resume together.
``MKL_CBWR=COMPATIBLE`` would give one branch on every vendor (SSE2 kernels),
for a slower network (README, "What a batch directory holds")."""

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


def cpu_flags() -> set[str]:
    """This CPU's /proc/cpuinfo flags (empty where there is none)."""
    return set(_cpu_flags())


def _cpu_model() -> str:
    return _cpuinfo("model name") or platform.processor() or platform.machine()


def _cpu_vendor() -> str:
    return _cpuinfo("vendor_id") or platform.machine()


def mkl_branch(cbwr: str | None, vendor: str, avx512: bool) -> str:
    """The code branch MKL takes under ``MKL_CBWR=cbwr`` on a CPU of
    ``vendor`` (/proc/cpuinfo's vendor_id): the branch named, on an Intel CPU;
    COMPATIBLE on any; otherwise AUTO, whose kernels depend on the CPU."""
    branch = (cbwr or "").split(",")[0].strip().upper().removeprefix("BRANCH=")
    if branch == "COMPATIBLE" or (branch and branch != "AUTO" and vendor == "GenuineIntel"):
        return branch
    return f"AUTO ({vendor}{', AVX-512' if avx512 else ''})"


def mkl_branch_here() -> str:
    """The branch MKL takes in this process (``mkl_branch`` of this CPU under this environment's
    ``MKL_CBWR``), known without loading torch."""
    return mkl_branch(os.environ.get("MKL_CBWR"), _cpu_vendor(), "avx512f" in _cpu_flags())


_TORCH_USED: list[bool] = []


def note_torch() -> None:
    """An agent that runs the network says so (its record then signs the MKL branch)."""
    _TORCH_USED[:] = [True]


def forget_torch() -> None:
    """Before an episode makes its agent (forgets ONNX Runtime too)."""
    _TORCH_USED.clear()
    _ONNX_USED.clear()


_ONNX_USED: list[bool] = []


def note_onnx() -> None:
    """An agent that runs the network on ONNX Runtime says so: its record then
    signs the instruction set ONNX Runtime's kernels (MLAS) dispatch on, which
    no environment variable caps."""
    _ONNX_USED[:] = [True]


def onnx_isa() -> str:
    """The widest instruction set MLAS picks its float kernels by on this CPU."""
    flags = _cpu_flags()
    if {"avx512f", "avx512bw", "avx512dq", "avx512vl"} <= flags:
        return "avx512"
    return "avx2" if {"avx2", "fma"} <= flags else "sse"


def torch_used() -> bool:
    return bool(_TORCH_USED)


def _sign(decides: dict) -> str:
    return hashlib.sha256(json.dumps(decides, sort_keys=True).encode()).hexdigest()[:16]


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


def fingerprint(torch: bool | None = None) -> dict:
    """What decides the kernels of this process: the pinned variables as they
    are, numpy's SIMD features in use, the machine and, for a record whose
    agent ran the network (``torch``; default: ``torch_used()``), the MKL
    branch. ``signature`` hashes those parts, not the CPU model: two AVX2
    machines under the same caps share it (for the network: of one vendor, or
    Intel ones)."""
    torch = torch_used() if torch is None else bool(torch)
    env = {k: os.environ.get(k) for k in PINNED_VARS}
    simd: list[str] = []
    if "numpy" in sys.modules:
        try:
            from numpy._core import _multiarray_umath as umath  # lazy: the module's name differs between numpy versions
        except ImportError:  # numpy 1.x
            from numpy.core import _multiarray_umath as umath  # type: ignore[no-redef]  # lazy: older numpy
        # the baseline and the dispatch targets in use (not every flag: those do not pick kernels)
        feats = umath.__cpu_features__
        simd = list(umath.__cpu_baseline__) + [k for k in umath.__cpu_dispatch__ if feats.get(k)]
    avx512 = "avx512f" in _cpu_flags()
    branch = mkl_branch(env.get("MKL_CBWR"), _cpu_vendor(), avx512)
    decides = {"env": env, "numpy_simd": simd, "machine": platform.machine()}
    signed = {**decides, "mkl_branch": branch} if torch else dict(decides)
    onnx = {}
    if _ONNX_USED:  # (absent without ONNX Runtime: the signatures of earlier records stay as they were)
        import onnxruntime  # lazy: loads onnxruntime

        onnx = {"onnxruntime": onnxruntime.__version__, "onnx_isa": onnx_isa()}
        signed.update(onnx)
    return {"signature": _sign(signed), **decides, "cpu": _cpu_model(), "vendor": _cpu_vendor(), "avx512": avx512,
            "torch": torch, "mkl_branch": branch, **onnx}


def signature(torch: bool | None = None) -> str:
    return fingerprint(torch)["signature"]


def record_used_torch(rec: dict) -> bool:
    """Whether a record's agent ran the network: its fingerprint says so; a
    record from before that field, whether its agent had a checkpoint."""
    n = rec.get("numerics")
    if isinstance(n, dict) and "torch" in n:
        return bool(n["torch"])
    return "checkpoint_sha256" in ((rec.get("agent_config") or {}).get("config") or {})


def _vendor_of(cpu: str) -> str:
    low = cpu.lower()
    return "GenuineIntel" if "intel" in low else "AuthenticAMD" if "amd" in low else cpu


def signature_of(rec: dict) -> str | None:
    """The signature a record was made under (None: a record from before
    records carried a fingerprint, of unknown kernels). A network record
    signed before the MKL branch was part of it is signed again from what it
    holds (its CPU's vendor from the model name, its caps), under today's rule."""
    n = rec.get("numerics")
    if not isinstance(n, dict):
        return None
    if "torch" in n or not isinstance(n.get("env"), dict) or not record_used_torch(rec):
        return n.get("signature")
    return _sign({"env": n["env"], "numpy_simd": n.get("numpy_simd") or [], "machine": n.get("machine"),
                  "mkl_branch": mkl_branch_of(rec)})


def mkl_branch_of(rec: dict) -> str | None:
    """The MKL branch a record's network ran on (None: no network, or unknown kernels)."""
    n = rec.get("numerics")
    if not isinstance(n, dict) or not record_used_torch(rec) or not isinstance(n.get("env"), dict):
        return None
    if "mkl_branch" in n:
        return n["mkl_branch"]
    return mkl_branch(n["env"].get("MKL_CBWR"), _vendor_of(str(n.get("cpu") or "")), bool(n.get("avx512")))


def same_kernels(rec: dict) -> bool:
    """The record was made under the kernels this process would run its agent on."""
    n = rec.get("numerics")
    if isinstance(n, dict) and "onnxruntime" in n:  # ONNX Runtime's record: sign as its agent would here
        saved = list(_ONNX_USED)
        _ONNX_USED[:] = [True]
        try:
            return signature_of(rec) == signature(record_used_torch(rec))
        finally:
            _ONNX_USED[:] = saved
    return signature_of(rec) == signature(record_used_torch(rec))
