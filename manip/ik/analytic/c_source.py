"""The C source of the compiled closed forms: the same steps as the numpy form
(:mod:`~manip.ik.analytic.vector_roots`, :mod:`~manip.ik.analytic.vector_pieper`,
:mod:`~manip.ik.analytic.vector_planar`, :func:`~manip.ik.analytic.branches.finish_branches`),
target by target, in the same branch slots. One source for every robot: the robot's numbers come
in the packed array of its plan (:data:`~manip.ik.analytic.plan.FIELDS`).

Entry points: ``manip_analytic_solve`` (targets checked, every branch solved, wrapped into the
limits, put through the frame's compiled forward kinematics, checked and deduplicated),
``manip_analytic_branches`` (the raw branches, for verification), ``manip_analytic_abi``.
Polynomial roots come from the Aberth–Ehrlich iteration (the numpy form uses companion
eigenvalues: an independent root finder; both are polished on the exact equation). The pieces of
the source are in :mod:`~manip.ik.analytic.c_closed_form`."""

from __future__ import annotations

import math
from collections.abc import Callable
from string import Template

import numpy as np

from manip.codegen.c_emit import c_literal
from manip.ik.analytic.branches import DUPLICATE_TOL, ORIENTATION_TOL, POSITION_TOL
from manip.ik.analytic.c_closed_form import CLOSED_FORM
from manip.ik.analytic.elementary import DEGENERATE_TOL, TANGENT_TOL
from manip.ik.analytic.plan import FIELDS, MAX_NQ, OFFSETS
from manip.ik.analytic.structure import STRUCTURE_TOL
from manip.ik.analytic.vector_roots import (
    ACCEPT_RESIDUAL,
    MERGE_TOL,
    POLISH_STEPS,
    REAL_ROOT_TOL,
    SAMPLE_ANGLES,
)
from manip.model.robot import LIMIT_TOLERANCE

__all__ = ["ABI", "ABI_SYMBOL", "SOLVE", "BRANCHES", "CHUNK", "c_source"]

#: Bumped whenever the C or its calling convention changes.
ABI = 1
#: ``int f(void)`` returning :data:`ABI`.
ABI_SYMBOL = "manip_analytic_abi"
#: ``ptrdiff_t f(const double *K, const double *T, ptrdiff_t n, fk_fn fk, int within,
#: int check, double tol, double *Q, unsigned char *valid, int compact)``.
SOLVE = "manip_analytic_solve"
#: ``void f(const double *K, const double *T, ptrdiff_t n, double *Q)``.
BRANCHES = "manip_analytic_branches"
#: Targets per call of the forward kinematics.
CHUNK = 16

_HEAD = Template(
    r"""/* manip.ik.analytic compiled closed forms (ABI $abi) */
#include <complex.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

$fields
#define K_SIZE $k_size
#define NQMAX $nqmax
#define MAXB 8
#define CHUNK $chunk
#define PI $pi
#define TWO_PI $two_pi
#define DEG_TOL $deg_tol
#define TAN_TOL $tan_tol
#define ACCEPT $accept
#define REAL_TOL $real_tol
#define MERGE $merge
#define POLISH_STEPS $polish_steps
#define DUP_TOL $dup_tol
#define POS_TOL $pos_tol
#define ORI_TOL $ori_tol
#define LIMIT_TOL $limit_tol
#define STRUCT_TOL $struct_tol

/* cos and sin of m θ at the eight sample angles θ = 2πk/8 (m = 1, 2), as numpy computes them */
static const double SAMPLE_COS[2][8] = {$sample_cos};
static const double SAMPLE_SIN[2][8] = {$sample_sin};

typedef void (*fk_fn)(const double *Q, double *out, ptrdiff_t n);

int manip_analytic_abi(void) { return $abi; }
"""
)

_TAIL = r"""
/* ------------------------------------------------------------------ checks of the targets */
/* Stricter than (or as strict as) manip.spatial.check_transform with tolerance tol. */
static int bad_target(const double *T, double tol)
{
    for (int i = 0; i < 16; ++i)
        if (!isfinite(T[i])) return 1;
    const double last[4] = {0.0, 0.0, 0.0, 1.0};
    for (int i = 0; i < 4; ++i)
        if (!(fabs(T[12 + i] - last[i]) <= tol)) return 1;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double s = T[4 * 0 + i] * T[4 * 0 + j] + T[4 * 1 + i] * T[4 * 1 + j]
                     + T[4 * 2 + i] * T[4 * 2 + j];
            if (!(fabs(s - (i == j ? 1.0 : 0.0)) <= tol)) return 1;
        }
    double det = T[0] * (T[5] * T[10] - T[6] * T[9]) - T[1] * (T[4] * T[10] - T[6] * T[8])
               + T[2] * (T[4] * T[9] - T[5] * T[8]);
    return !(det >= 0.0) || !(fabs(det - 1.0) <= tol);
}

/* ------------------------------------------------------------- wrapping, checks, duplicates */
static void wrap_row(const Plan *P, double *q)
{
    for (int j = 0; j < P->nq; ++j) {
        if (P->wrap[j] == 2) {
            double m = fmod(q[j] + PI, TWO_PI);
            if (m != 0.0 && m < 0.0) m += TWO_PI;
            q[j] = m - PI;
        } else if (P->wrap[j] == 1) {
            const double value = q[j];
            const double base = value - TWO_PI * nearbyint(value / TWO_PI);
            const double k_lo = ceil((P->lower[j] - LIMIT_TOL - base) / TWO_PI);
            const double k_hi = floor((P->upper[j] + LIMIT_TOL - base) / TWO_PI);
            const double k = fmin(fmax(k_lo, 0.0), k_hi);
            q[j] = k_lo <= k_hi ? base + TWO_PI * k : base;
        }
    }
}

static int within(const Plan *P, const double *q)
{
    for (int j = 0; j < P->nq; ++j)
        if (!(q[j] >= P->lower[j] - LIMIT_TOL) || !(q[j] <= P->upper[j] + LIMIT_TOL)) return 0;
    return 1;
}

static int pose_ok(const Plan *P, const double *F, const double *T)
{
    const double dx = F[3] - T[3], dy = F[7] - T[7], dz = F[11] - T[11];
    if (!(sqrt(dx * dx + dy * dy + dz * dz) <= POS_TOL)) return 0;
    if (P->position_only) return 1;
    double E[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            E[i][j] = T[i] * F[j] + T[4 + i] * F[4 + j] + T[8 + i] * F[8 + j];
    const double a = E[2][1] - E[1][2], b = E[0][2] - E[2][0], c = E[1][0] - E[0][1];
    const double s = 0.5 * sqrt(a * a + b * b + c * c);
    const double co = 0.5 * ((E[0][0] + E[1][1] + E[2][2]) - 1.0);
    return atan2(s, co) <= ORI_TOL;
}

static int same(const Plan *P, const double *a, const double *b)
{
    for (int j = 0; j < P->nq; ++j) {
        double d = a[j] - b[j];
        if (P->wrap[j]) {
            d = fmod(d, TWO_PI);
            d = d > PI ? d - TWO_PI : (d < -PI ? d + TWO_PI : d);
        }
        if (!(fabs(d) <= DUP_TOL)) return 0;
    }
    return 1;
}

static int row_finite(const Plan *P, const double *q)
{
    for (int j = 0; j < P->nq; ++j)
        if (!isfinite(q[j])) return 0;
    return 1;
}

/* ------------------------------------------------------------------ entry points */
void manip_analytic_branches(const double *K, const double *Ts, ptrdiff_t n, double *Q)
{
    Plan P;
    load_plan(K, &P);
    for (ptrdiff_t i = 0; i < n; ++i) branches(&P, Ts + 16 * i, Q + i * P.branches * P.nq);
}

/* Returns the number of valid solutions, or -(i + 1) when target i fails the check. */
ptrdiff_t manip_analytic_solve(const double *K, const double *Ts, ptrdiff_t n, fk_fn fk,
                               int within_limits, int check, double tol, double *Q,
                               unsigned char *valid, int compact)
{
    if (check)
        for (ptrdiff_t i = 0; i < n; ++i)
            if (bad_target(Ts + 16 * i, tol)) return -(i + 1);
    Plan P;
    load_plan(K, &P);
    const int B = P.branches, nq = P.nq;
    double F[CHUNK * MAXB * 16];
    ptrdiff_t total = 0;
    for (ptrdiff_t start = 0; start < n; start += CHUNK) {
        const ptrdiff_t m = n - start < CHUNK ? n - start : CHUNK;
        double *Qc = Q + start * B * nq;
        unsigned char *vc = valid + start * B;
        for (ptrdiff_t i = 0; i < m; ++i) branches(&P, Ts + 16 * (start + i), Qc + i * B * nq);
        for (ptrdiff_t r = 0; r < m * B; ++r) {
            double *q = Qc + r * nq;
            vc[r] = (unsigned char)row_finite(&P, q);
            if (vc[r]) wrap_row(&P, q);
            else
                for (int j = 0; j < nq; ++j) q[j] = 0.0; /* a harmless configuration */
        }
        fk(Qc, F, m * B);
        for (ptrdiff_t i = 0; i < m; ++i) {
            const double *T = Ts + 16 * (start + i);
            double *Qi = Qc + i * B * nq;
            unsigned char *vi = vc + i * B;
            int kept = 0;
            for (int b = 0; b < B; ++b) {
                const double *q = Qi + b * nq;
                int ok = vi[b] && (!within_limits || within(&P, q))
                         && pose_ok(&P, F + 16 * (i * B + b), T);
                for (int e = 0; ok && e < b; ++e)
                    if (vi[e] && same(&P, Qi + e * nq, q)) ok = 0;
                vi[b] = (unsigned char)ok;
                kept += ok;
            }
            for (int b = 0; b < B; ++b)
                if (!vi[b])
                    for (int j = 0; j < nq; ++j) Qi[b * nq + j] = NAN;
            if (compact) {
                int at = 0;
                for (int b = 0; b < B; ++b)
                    if (vi[b]) {
                        if (at != b) memcpy(Qi + at * nq, Qi + b * nq, sizeof(double) * nq);
                        vi[at++] = 1;
                    }
                for (int b = at; b < B; ++b) {
                    vi[b] = 0;
                    for (int j = 0; j < nq; ++j) Qi[b * nq + j] = NAN;
                }
            }
            total += kept;
        }
    }
    return total;
}
"""


def _table(f: Callable[[np.ndarray], np.ndarray]) -> str:
    rows = [", ".join(c_literal(v) for v in f(m * SAMPLE_ANGLES)) for m in (1, 2)]
    return ", ".join("{" + row + "}" for row in rows)


def c_source() -> str:
    """The whole C source (one for every robot)."""
    fields = "\n".join(f"#define K_{name.upper()} {OFFSETS[name]}" for name, _ in FIELDS)
    head = _HEAD.substitute(
        abi=ABI,
        fields=fields,
        k_size=sum(size for _, size in FIELDS),
        nqmax=MAX_NQ,
        chunk=CHUNK,
        pi=c_literal(math.pi),
        two_pi=c_literal(2.0 * math.pi),
        deg_tol=c_literal(DEGENERATE_TOL),
        tan_tol=c_literal(TANGENT_TOL),
        accept=c_literal(ACCEPT_RESIDUAL),
        real_tol=c_literal(REAL_ROOT_TOL),
        merge=c_literal(MERGE_TOL),
        polish_steps=POLISH_STEPS,
        dup_tol=c_literal(DUPLICATE_TOL),
        pos_tol=c_literal(POSITION_TOL),
        ori_tol=c_literal(ORIENTATION_TOL),
        limit_tol=c_literal(LIMIT_TOLERANCE),
        struct_tol=c_literal(STRUCTURE_TOL),
        sample_cos=_table(np.cos),
        sample_sin=_table(np.sin),
    )
    return head + CLOSED_FORM + _TAIL
