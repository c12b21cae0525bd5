"""The numpy twins of torch's kernels compiled: PointPillars' point stage
(``points.PillarStage``) and the decoding's sigmoid and atan2
(``kernels.sigmoid``, ``kernels.atan2``), the same float32 operations in the
same order as the numpy twins, in C with ``fmaf`` where they fuse and nothing
contracted elsewhere (``-ffp-contract=off``), glibc's ``expf`` and ``atan2f``
where torch calls them, so the same numbers bit for bit, in a fraction of
numpy's time (numpy spends it on the exact fused multiply-adds and on calling
glibc element by element).

``library()`` builds the library once per machine with the system C
compiler into ``core.paths.cache_root() / 'native'`` (keyed by the source and
flags; atomic, so concurrent workers never load half a file) and returns it,
or None without a compiler, when the build fails, or under
``FUSIONASSURANCE_NO_CODEGEN=1``: then the numpy twin runs (same numbers,
slower). ``last_status()`` says which."""

from __future__ import annotations

import ctypes
import hashlib
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from ..core.paths import cache_root

FLAGS = ("-O2", "-mfma", "-ffp-contract=off", "-fno-fast-math")
"""``-mfma``: ``fmaf`` as one instruction (the twins are used only on CPUs with FMA, ``kernels.twins_unusable``)"""

SOURCE = r"""
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#define K 9

/* MKL's sgemm tiles (kernels.mkl_linear) */
static void seq_rows(const float *x, const float *w, float *out, int64_t from, int64_t to, int64_t ch) {
    for (int64_t i = from; i < to; i++) {
        const float *xi = x + K * i;
        for (int64_t j = 0; j < ch; j++) {
            const float *wj = w + K * j;
            float acc = xi[0] * wj[0];
            for (int k = 1; k < K; k++) acc = fmaf(xi[k], wj[k], acc);
            out[i * ch + j] = acc;
        }
    }
}

static void two_lanes(const float *x, const float *w, float *out, int64_t from, int64_t to, int64_t ch, int fuse) {
    for (int64_t i = from; i < to; i++) {
        const float *xi = x + K * i;
        for (int64_t j = 0; j < ch; j++) {
            const float *wj = w + K * j;
            float even = xi[0] * wj[0], odd = xi[1] * wj[1];
            for (int k = 2; k < 8; k += 2) {
                if (fuse) { even = fmaf(xi[k], wj[k], even); odd = fmaf(xi[k + 1], wj[k + 1], odd); }
                else { even = xi[k] * wj[k] + even; odd = xi[k + 1] * wj[k + 1] + odd; }
            }
            float sum = even + odd;
            out[i * ch + j] = fuse ? fmaf(xi[8], wj[8], sum) : xi[8] * wj[8] + sum;
        }
    }
}

static void block_tail(const float *x, const float *w, float *out, int64_t start, int64_t size, int64_t ch) {
    int64_t left = size % 6;
    if (left >= 1 && left <= 3) two_lanes(x, w, out, start + size - left, start + size, ch, left == 3);
}

static void mkl_linear(const float *x, const float *w, float *out, int64_t rows, int64_t ch) {
    if (rows == 1) {
        for (int64_t j = 0; j < ch; j++) {
            const float *wj = w + K * j;
            float v[8];
            for (int k = 0; k < 8; k++) v[k] = x[k] * wj[k];
            v[0] = fmaf(x[8], wj[8], v[0]);
            float p0 = v[0] + v[1], p1 = v[2] + v[3], p2 = v[4] + v[5], p3 = v[6] + v[7];
            out[j] = (p0 + p2) + (p1 + p3);
        }
        return;
    }
    seq_rows(x, w, out, 0, rows, ch);
    int64_t q = rows / 96, rem = rows % 96;
    if (!rem) return;
    if (rem > 48 && q) {
        int64_t merged = 96 + rem, a = (merged + 1) / 2, start = (q - 1) * 96;
        block_tail(x, w, out, start, a, ch);
        block_tail(x, w, out, start + a, merged / 2, ch);
    } else {
        block_tail(x, w, out, q * 96, rem, ch);
    }
}

/* ATen's LayerNorm (kernels.layer_norm), then ReLU */
static void layer_norm_relu(float *h, const float *g, const float *b, float eps, int64_t rows, int64_t ch) {
    int64_t vectors = ch / 8;
    for (int64_t i = 0; i < rows; i++) {
        float *x = h + i * ch;
        float m1[8] = {0}, m2[8] = {0};
        for (int64_t j = 0; j < vectors; j++) {
            float c = 1.0f / (float)(j + 1);
            for (int l = 0; l < 8; l++) {
                float xj = x[j * 8 + l], delta = xj - m1[l];
                m1[l] = fmaf(c, delta, m1[l]);
                m2[l] = fmaf(delta, xj - m1[l], m2[l]);
            }
        }
        int64_t n = 0;
        float mean = 0.0f, m2_sum = 0.0f;
        for (int l = 0; l < 8; l++) {
            int64_t total = n + vectors;
            float c = (float)vectors / (float)total, delta = m1[l] - mean;
            mean = fmaf(c, delta, mean);
            m2_sum = m2_sum + fmaf((delta * delta) * c, (float)n, m2[l]);
            n = total;
        }
        float rstd = 1.0f / sqrtf(m2_sum / (float)ch + eps);
        for (int64_t k = 0; k < ch; k++) {
            float y = fmaf((x[k] - mean) * rstd, g[k], b[k]);
            x[k] = (y < 0.0f) ? 0.0f : y;  /* np.maximum(y, 0): NaN stays */
        }
    }
}

/* points.PillarStage.__call__: img (ch, rows, cols) zeroed by the caller; 0, or -1 without memory */
int pillar_image(const float *pts, int64_t n, const float *w, const float *g, const float *b, float eps, int64_t ch,
                 float x1, float y1, float z0, float z1, float cell, int64_t rows, int64_t cols, float *img) {
    int64_t cells = rows * cols;
    int64_t *flat = malloc(sizeof(int64_t) * (n ? n : 1)), *count = calloc(cells, sizeof(int64_t));
    int64_t *rr = malloc(sizeof(int64_t) * (n ? n : 1)), *cc = malloc(sizeof(int64_t) * (n ? n : 1));
    float *sums = calloc(cells * 3, sizeof(float)), *feats = malloc(sizeof(float) * K * (n ? n : 1));
    float *h = malloc(sizeof(float) * ch * (n ? n : 1));
    unsigned char *seen = calloc(cells, 1);
    int64_t *kept = malloc(sizeof(int64_t) * (n ? n : 1));
    int status = -1;
    if (!flat || !count || !rr || !cc || !sums || !feats || !h || !seen || !kept) goto done;
    int64_t m = 0;
    for (int64_t i = 0; i < n; i++) {
        const float *p = pts + 4 * i;
        float fr = floorf((x1 - p[0]) / cell), fc = floorf((y1 - p[1]) / cell);
        if (!(fr >= 0.0f && fr < (float)rows && fc >= 0.0f && fc < (float)cols && p[2] >= z0 && p[2] < z1)) continue;
        rr[m] = (int64_t)fr; cc[m] = (int64_t)fc; flat[m] = rr[m] * cols + cc[m]; kept[m] = i;
        count[flat[m]]++;
        for (int d = 0; d < 3; d++) sums[flat[m] * 3 + d] += p[d];  /* index_add_: point after point */
        m++;
    }
    for (int64_t i = 0; i < m; i++) {
        const float *p = pts + 4 * kept[i];
        float cnt = (float)(count[flat[i]] > 1 ? count[flat[i]] : 1);
        float *f = feats + K * i;
        float cx = x1 - ((float)rr[i] + 0.5f) * cell, cy = y1 - ((float)cc[i] + 0.5f) * cell;
        for (int d = 0; d < 3; d++) f[d] = p[d] / 10.0f;
        f[3] = p[3];
        for (int d = 0; d < 3; d++) f[4 + d] = (p[d] - sums[flat[i] * 3 + d] / cnt) / cell;
        f[7] = (p[0] - cx) / cell;
        f[8] = (p[1] - cy) / cell;
    }
    if (m) {
        mkl_linear(feats, w, h, m, ch);
        layer_norm_relu(h, g, b, eps, m, ch);
    }
    for (int64_t i = 0; i < m; i++) {  /* scatter_reduce 'amax' without the zeros */
        int64_t f = flat[i];
        for (int64_t j = 0; j < ch; j++) {
            float v = h[i * ch + j], *o = img + j * cells + f;
            if (!seen[f] || v > *o || isnan(v)) *o = (seen[f] && isnan(*o)) ? *o : v;
        }
        seen[f] = 1;
    }
    status = 0;
done:
    free(flat); free(count); free(rr); free(cc); free(sums); free(feats); free(h); free(seen); free(kept);
    return status;
}

/* kernels.sleef_expf: SLEEF's expf8_u10, one lane */
static float pow2i(int32_t q) {
    uint32_t bits = ((uint32_t)(q + 0x7f)) << 23;
    float f;
    __builtin_memcpy(&f, &bits, sizeof f);
    return f;
}

static float sleef_expf(float d) {
    if (d < -104.0f) return 0.0f;
    if (100.0f < d) return INFINITY;
    if (isnan(d)) return d;
    int32_t q = (int32_t)rintf(d * 1.442695040888963407359924681001892137426645954152985934135449406931f);
    float qf = (float)q;
    float s = fmaf(qf, -0.693145751953125f, d);
    s = fmaf(qf, -1.428606765330187045e-06f, s);
    float u = 0.000198527617612853646278381f;
    u = fmaf(u, s, 0.00139304355252534151077271f);
    u = fmaf(u, s, 0.00833336077630519866943359f);
    u = fmaf(u, s, 0.0416664853692054748535156f);
    u = fmaf(u, s, 0.166666671633720397949219f);
    u = fmaf(u, s, 0.5f);
    u = 1.0f + fmaf(s * s, u, s);
    return u * pow2i(q >> 1) * pow2i(q - (q >> 1));
}

/* kernels.sigmoid: torch.sigmoid of a contiguous array, SLEEF for whole blocks of 16, glibc for the rest */
void sigmoid_aten(const float *x, float *out, int64_t n) {
    int64_t split = n - n % 16;
    for (int64_t i = 0; i < split; i++) out[i] = 1.0f / (1.0f + sleef_expf(0.0f - x[i]));
    for (int64_t i = split; i < n; i++) out[i] = 1.0f / (1.0f + expf(-x[i]));
}

/* kernels.atan2: glibc's atan2f element by element */
void atan2_each(const float *y, const float *x, float *out, int64_t n) {
    for (int64_t i = 0; i < n; i++) out[i] = atan2f(y[i], x[i]);
}
"""

_STATUS: list[str] = []
_LIB: list = []


def compiler() -> str | None:
    for name in (os.environ.get("CC"), "cc", "gcc", "clang"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def last_status() -> str:
    """'compiled', 'cached', 'numpy (<why>)', or 'unknown' before the first ``library()``."""
    return _STATUS[-1] if _STATUS else "unknown"


def library():
    """The compiled twins (ctypes), built once; None where they cannot be (see the module)."""
    if _LIB:
        return _LIB[0]
    lib = None
    if os.environ.get("FUSIONASSURANCE_NO_CODEGEN"):
        _STATUS.append("numpy (FUSIONASSURANCE_NO_CODEGEN)")
    elif (cc := compiler()) is None:
        _STATUS.append("numpy (no C compiler)")
    else:
        try:
            lib = _load(_build(cc))
        except (OSError, subprocess.SubprocessError) as err:
            _STATUS.append(f"numpy ({type(err).__name__}: {str(err)[:200]})")
    _LIB.append(lib)
    return lib


def _build(cc: str) -> Path:
    digest = hashlib.sha256((SOURCE + " ".join(FLAGS) + cc).encode()).hexdigest()[:16]
    out_dir = cache_root() / "native"
    lib = out_dir / f"twins_{digest}.so"
    if lib.is_file():
        _STATUS.append("cached")
        return lib
    out_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out_dir) as tmp:
        c_file = Path(tmp) / "twins.c"
        c_file.write_text(SOURCE)
        tmp_lib = Path(tmp) / lib.name
        subprocess.run([cc, *FLAGS, "-fPIC", "-shared", str(c_file), "-o", str(tmp_lib), "-lm"],
                       check=True, capture_output=True, timeout=120)
        os.replace(tmp_lib, lib)  # atomic: concurrent processes never see half a library
    _STATUS.append("compiled")
    return lib


def _load(path: Path):
    lib = ctypes.CDLL(str(path))
    f = lib.pillar_image
    f.restype = ctypes.c_int
    fp = np.ctypeslib.ndpointer(np.float32, flags="C_CONTIGUOUS")
    i64, f32 = ctypes.c_int64, ctypes.c_float
    f.argtypes = [fp, i64, fp, fp, fp, f32, i64, f32, f32, f32, f32, f32, i64, i64, fp]
    lib.sigmoid_aten.restype = None
    lib.sigmoid_aten.argtypes = [fp, fp, i64]
    lib.atan2_each.restype = None
    lib.atan2_each.argtypes = [fp, fp, fp, i64]
    return lib
