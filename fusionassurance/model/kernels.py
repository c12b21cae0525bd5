"""Torch's CPU kernels of the network's point stage and decoding, in numpy,
bit for bit: what lets a network agent on ONNX Runtime drive without
importing torch (``model.points``, ``model.arrays``).

Each twin repeats its kernel's operations in the kernel's order, in float32,
a fused multiply-add where the kernel fuses (``fma32``, exact):

- ``mkl_linear``: ``F.linear(x, w)`` (no bias, 9 input features) as MKL's
  sgemm computes it on its AVX2 branch with one thread: rows in tiles of 6,
  each output a sequential fused sum over the features; a block of rows
  whose size leaves 1 to 3 rows over computes those with two accumulators
  (even and odd features) and adds the last feature to their sum, all fused
  for 3 rows, none for 1 or 2; one row is a dot product (8 lanes, the 9th
  feature fused into lane 0, lanes summed as ``hadd`` does). Blocks of 96
  rows, the last one merged with a remainder over 48 and halved
  (``_tail_rows``);
- ``layer_norm``: ``nn.LayerNorm`` of ATen's AVX2 kernels: Welford's
  moments over 8 lanes (``RowwiseMoments``), the lanes combined in order, then
  ``fma((x - mean) * rstd, weight, bias)``;
- ``sigmoid``: ``torch.sigmoid`` of a contiguous float32 tensor: SLEEF's
  ``expf8_u10`` for each full block of 16, glibc's ``expf`` for the rest;
- ``atan2``: ``torch.atan2`` of strided views (``bev_map``): glibc's
  ``atan2f`` per element.

They were found and are checked against torch ``VERIFIED_TORCH`` on an Intel
Xeon (``tests/model/test_twins.py``: every row count up to 16,000 for the
tiles, and drives' inputs), and are used only where torch would run those
kernels (``twins_unusable``): torch's version, ATen's AVX2 kernels
(``ATEN_CPU_CAPABILITY=avx2``, the package's cap), MKL's AVX2 branch (an
Intel CPU under ``MKL_CBWR=AVX2``, ``core.numerics``) and one thread;
elsewhere the agent runs torch as before."""

from __future__ import annotations

import ctypes
import ctypes.util
import importlib.metadata
import os

import numpy as np

from ..core import numerics
from . import native

VERIFIED_TORCH = ("2.13.0+cpu",)
"""the torch builds (and so MKL and SLEEF versions) the twins were checked against"""
POINT_FEATURES = 9
"""the inputs of the one linear layer the twins compute (``PointPillars.POINT_FEATURES``)"""
LINEAR_WIDTHS = (16, 32)
"""output widths of the linear layer whose MKL kernels the twin repeats (8 and 64 take others)"""
LAYER_NORM_WIDTHS = (8, 16, 32, 64)
"""LayerNorm widths the twin covers (whole 8-lane vectors, one chunk of Welford's cascade)"""

f32, f64 = np.float32, np.float64
_MIDPOINT_BITS, _MIDPOINT = 0x1FFFFFFF, 0x10000000
_NORMAL_MIN = 2.0 ** -126


def torch_version() -> str | None:
    """The installed torch's version, read without importing it (None: not installed)."""
    try:
        return importlib.metadata.version("torch")
    except importlib.metadata.PackageNotFoundError:
        return None


def twins_unusable(threads: int = 1, pointnet_channels: int | None = None) -> str | None:
    """Why torch's kernels would not be those the twins repeat in this
    process (None: they are): the decoding's (SLEEF, glibc) for any network,
    and MKL's and LayerNorm's for a PointNet of ``pointnet_channels`` (None: a
    histogram encoder, whose point stage is integer counting)."""
    version = torch_version()
    if version not in VERIFIED_TORCH:
        return f"torch {version} is not a verified build ({', '.join(VERIFIED_TORCH)})"
    if os.environ.get("ATEN_CPU_CAPABILITY") != "avx2" or not {"avx2", "fma"} <= numerics.cpu_flags():
        return f"ATen's kernels are not AVX2 (ATEN_CPU_CAPABILITY={os.environ.get('ATEN_CPU_CAPABILITY')})"
    if pointnet_channels is None:
        return None
    if pointnet_channels not in LINEAR_WIDTHS:
        return f"a PointNet of {pointnet_channels} channels (the twin covers {', '.join(map(str, LINEAR_WIDTHS))})"
    branch = numerics.mkl_branch_here()
    if branch != "AVX2":
        return f"MKL takes its {branch} branch, not AVX2"
    if int(threads) != 1:
        return f"{threads} threads (the twin repeats one thread's blocking)"
    return None


# ------------------------------------------------------------------ exact float32 arithmetic
def fma32(a, b, c) -> np.ndarray:
    """float32 ``a * b + c`` rounded once (IEEE fused multiply-add)."""
    return _round_sum(np.multiply(a, b, dtype=f64), c)


def _round_sum(p: np.ndarray, c) -> np.ndarray:
    """float32 of ``p + c`` rounded once; ``p`` an exact float64 (a product of float32s), ``c`` float32.
    The float64 sum rounds once more than the fused operation, which changes the float32 result only
    where that sum lands exactly on a float32 midpoint (or in the subnormal range): those are redone."""
    s = np.add(p, c, dtype=f64)
    r = s.astype(f32)
    v = s.view(np.int64)
    odd = np.flatnonzero(((v & _MIDPOINT_BITS) == _MIDPOINT) | ((np.abs(s) < _NORMAL_MIN) & (s != 0.0)))
    if odd.size:
        r.flat[odd] = _round_sum_exact(np.broadcast_to(p, s.shape).flat[odd], np.broadcast_to(c, s.shape).flat[odd])
    return r


def _round_sum_exact(p: np.ndarray, c: np.ndarray) -> np.ndarray:
    """The sum rounded to odd in float64 (TwoSum's error picks the side), then to float32: exact."""
    c = np.asarray(c, f64)
    s = p + c
    z = s - p
    e = (p - (s - z)) + (c - z)
    fix = (e != 0.0) & ((s.view(np.int64) & 1) == 0)
    s = np.where(fix, np.nextafter(s, np.where(e > 0.0, np.inf, -np.inf)), s)
    return s.astype(f32)


# ------------------------------------------------------------------ MKL's sgemm
def _tail_rows(rows: int, block: int = 96, tile: int = 6) -> tuple[list[int], list[int]]:
    """Rows MKL computes with its two-accumulator kernels: (unfused, fused)."""
    q, rem = divmod(rows, block)
    sizes = [block] * q
    if rem:
        if rem > block // 2 and q:
            merged = sizes.pop() + rem
            sizes += [(merged + 1) // 2, merged // 2]
        else:
            sizes.append(rem)
    unfused: list[int] = []
    fused: list[int] = []
    start = 0
    for size in sizes:
        left = size % tile
        if left in (1, 2):
            unfused += range(start + size - left, start + size)
        elif left == 3:
            fused += range(start + size - left, start + size)
        start += size
    return unfused, fused


def mkl_linear(x: np.ndarray, w: np.ndarray) -> np.ndarray:
    """``F.linear(x, w)``: x (P, 9) float32, w (C, 9) float32 -> (P, C)."""
    x = np.ascontiguousarray(x, f32)
    w = np.ascontiguousarray(w, f32)
    if x.shape[1] != POINT_FEATURES or w.shape[1] != POINT_FEATURES or len(w) not in LINEAR_WIDTHS:
        raise ValueError(f"the twin covers {POINT_FEATURES} inputs and {LINEAR_WIDTHS} outputs, not {w.shape}")
    rows = len(x)
    if rows == 0:
        return np.zeros((0, len(w)), f32)
    x64, w64 = x.astype(f64), w.T.astype(f64)  # (P, 9), (9, C)
    if rows == 1:
        return _dot_row(x, w)
    acc = (x64[:, 0:1] * w64[0]).astype(f32)
    for k in range(1, POINT_FEATURES):
        acc = _round_sum(x64[:, k:k + 1] * w64[k], acc)
    unfused, fused = _tail_rows(rows)
    for idx, fuse in ((unfused, False), (fused, True)):
        if idx:
            acc[idx] = _two_lanes(x[idx], w, fuse)
    return acc


def _two_lanes(x: np.ndarray, w: np.ndarray, fuse: bool) -> np.ndarray:
    wt = w.T
    step = fma32 if fuse else (lambda a, b, c: a * b + c)
    even, odd = x[:, 0:1] * wt[0], x[:, 1:2] * wt[1]
    for k in (2, 4, 6):
        even = step(x[:, k:k + 1], wt[k], even)
    for k in (3, 5, 7):
        odd = step(x[:, k:k + 1], wt[k], odd)
    return step(x[:, 8:9], wt[8], even + odd)


def _dot_row(x: np.ndarray, w: np.ndarray) -> np.ndarray:
    wt = w.T
    v = [x[:, k:k + 1] * wt[k] for k in range(8)]
    v[0] = fma32(x[:, 8:9], wt[8], v[0])
    pairs = [v[0] + v[1], v[2] + v[3], v[4] + v[5], v[6] + v[7]]
    return (pairs[0] + pairs[2]) + (pairs[1] + pairs[3])


# ------------------------------------------------------------------ ATen's LayerNorm
def layer_norm(x: np.ndarray, weight: np.ndarray, bias: np.ndarray, eps: float) -> np.ndarray:
    """``F.layer_norm(x, (C,), weight, bias, eps)`` over the last axis, x (P, C) float32."""
    rows, width = x.shape
    if width not in LAYER_NORM_WIDTHS:
        raise ValueError(f"the twin covers LayerNorm widths {LAYER_NORM_WIDTHS}, not {width}")
    vectors = width // 8
    lanes = x.reshape(rows, vectors, 8)
    m1 = np.zeros((rows, 8), f32)
    m2 = np.zeros((rows, 8), f32)
    for j in range(vectors):  # Welford per lane, c_j = 1 / (j + 1)
        xj = lanes[:, j]
        delta = xj - m1
        m1 = fma32(f32(1) / f32(j + 1), delta, m1)
        m2 = fma32(delta, xj - m1, m2)
    n, mean, m2_sum = 0, np.zeros(rows, f32), np.zeros(rows, f32)
    for lane in range(8):  # AddMoments, lane after lane (its products fused as GCC contracts them)
        total = n + vectors
        c = f32(vectors) / f32(total)
        delta = m1[:, lane] - mean
        mean = fma32(c, delta, mean)
        m2_sum = m2_sum + fma32((delta * delta) * c, f32(n), m2[:, lane])
        n = total
    rstd = f32(1) / np.sqrt(m2_sum / f32(width) + f32(eps))
    return fma32((x - mean[:, None]) * rstd[:, None], np.asarray(weight, f32), np.asarray(bias, f32))


# ------------------------------------------------------------------ SLEEF and glibc
def _libm():
    try:
        return ctypes.CDLL("libm.so.6")  # glibc's (find_library runs ldconfig: only where this name is not it)
    except OSError:
        return ctypes.CDLL(ctypes.util.find_library("m"))


_LIBM = _libm()
_LIBM.expf.restype = ctypes.c_float
_LIBM.expf.argtypes = [ctypes.c_float]
_LIBM.atan2f.restype = ctypes.c_float
_LIBM.atan2f.argtypes = [ctypes.c_float, ctypes.c_float]
_EXPF = np.frompyfunc(_LIBM.expf, 1, 1)
_ATAN2F = np.frompyfunc(_LIBM.atan2f, 2, 1)
_SLEEF_EXPF_POLY = (0.00139304355252534151077271, 0.00833336077630519866943359, 0.0416664853692054748535156,
                    0.166666671633720397949219, 0.5)


def sleef_expf(d: np.ndarray) -> np.ndarray:
    """SLEEF's ``expf8_u10`` (ATen's ``Vectorized<float>::exp`` under AVX2) of float32 ``d``."""
    d = np.asarray(d, f32)
    with np.errstate(invalid="ignore", over="ignore"):
        q = np.rint(d * f32(1.442695040888963407359924681001892137426645954152985934135449406931)).astype(np.int32)
        qf = q.astype(f32)
        s = fma32(qf, f32(-0.693145751953125), d)
        s = fma32(qf, f32(-1.428606765330187045e-06), s)
        u = np.full(d.shape, f32(0.000198527617612853646278381))
        for coef in _SLEEF_EXPF_POLY:
            u = fma32(u, s, f32(coef))
        u = f32(1.0) + fma32(s * s, u, s)
        u = u * _pow2i(q >> 1) * _pow2i(q - (q >> 1))
    u = np.where(d < f32(-104), f32(0), u)
    return np.where(f32(100) < d, f32(np.inf), u).astype(f32)


def _pow2i(q: np.ndarray) -> np.ndarray:
    return ((q + np.int32(0x7F)) << np.int32(23)).astype(np.int32).view(f32)


def sigmoid(x: np.ndarray, compiled: bool = True) -> np.ndarray:
    """``torch.sigmoid`` of a contiguous float32 array: ``1 / (1 + exp(-x))``, SLEEF's exp for each
    block of 16 (two AVX2 vectors, ATen's vectorised loop), glibc's for the elements left over
    (``model.native``'s where it is built, unless ``compiled=False``)."""
    x = np.ascontiguousarray(x, f32)
    lib = native.library() if compiled else None
    if lib is not None:
        out = np.empty_like(x)
        lib.sigmoid_aten(x.reshape(-1), out.reshape(-1), x.size)
        return out
    flat = x.reshape(-1)
    e = np.empty_like(flat)
    split = len(flat) - len(flat) % 16
    e[:split] = sleef_expf(f32(0) - flat[:split])
    if split < len(flat):
        with np.errstate(over="ignore", under="ignore"):  # glibc's flags, not numpy's business
            e[split:] = _EXPF(-flat[split:]).astype(f32)
    return (f32(1) / (f32(1) + e)).reshape(x.shape)


def atan2(y: np.ndarray, x: np.ndarray, compiled: bool = True) -> np.ndarray:
    """``torch.atan2`` of strided float32 views: glibc's ``atan2f`` per element (called from
    ``model.native`` where it is built, unless ``compiled=False``)."""
    lib = native.library() if compiled else None
    if lib is not None:
        y, x = np.broadcast_arrays(np.asarray(y, f32), np.asarray(x, f32))
        y, x = np.ascontiguousarray(y), np.ascontiguousarray(x)
        out = np.empty(y.shape, f32)
        lib.atan2_each(y.reshape(-1), x.reshape(-1), out.reshape(-1), y.size)
        return out
    with np.errstate(under="ignore"):
        return _ATAN2F(np.asarray(y, f32), np.asarray(x, f32)).astype(f32)
