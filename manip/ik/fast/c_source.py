"""The C source of the compiled batch DLS kernel: the traced pose + Jacobian as straight-line
code (:func:`manip.codegen.c_emit.c_point_statements`), log3, the clamped Levenberg–Marquardt
step with a fixed-size LDLᵀ solve, the integration of the frame's joints and the row checks:
the iteration of :mod:`manip.ik.fast.numpy_backend`, row by row.

Entry points of the library: ``manip_dls`` (N rows), ``manip_dls_targets`` (N targets, each
from its start and then from a table of restart seeds until one converges: the one-target path
of :func:`manip.ik.solve` and the batch path of :func:`manip.ik.solve_batch`), ``manip_dls_fkj``
and ``manip_dls_log3`` (for verification) and ``manip_dls_abi`` (:data:`ABI`).
"""

from __future__ import annotations

from string import Template

from manip.codegen.c_emit import c_literal, c_point_statements
from manip.ik.fast.log3 import LOG3_SYMMETRIC_BELOW
from manip.ik.fast.options import RIGID_TOLERANCE
from manip.ik.fast.plan import Plan, limited_velocities
from manip.ik.fast.result import CONVERGED, GROUP_SOLVED, MAX_ITER, STALLED
from manip.spatial import ROTATION_TOL

__all__ = ["ABI", "ABI_SYMBOL", "TARGET_STATS", "c_source"]

#: Bumped whenever the generated C or its calling convention changes.
ABI = 7
#: The library function ``int f(void)`` that returns :data:`ABI`.
ABI_SYMBOL = "manip_dls_abi"
#: Statistics per target of ``manip_dls_targets``: position error [m], orientation angle [rad]
#: (both from the kernel's FK at the returned q), iterations (summed over the starts run),
#: status (of the converged start, else of the best one), restarts (seeds started) and the
#: start that gave q (0: the target's own start, k: seed k − 1).
TARGET_STATS = 6

_C_TEMPLATE = Template(
    r"""/* manip.ik.fast generated code (ABI $abi); $structure */
#include <stddef.h>
#include <stdint.h>
#include <math.h>

#define NQ $nq
#define NV $nv

int manip_dls_abi(void) { return $abi; }

/* Coordinate of each velocity that has joint limits (revolute, prismatic and translation
 * joints that support the frame), or -1. */
static const int manip_vq[NV] = {$vq};

/* First coordinate of each (cos, sin) pair (continuous and planar joints). */
#define NPAIRS $npairs
static const int manip_pairs[NPAIRS + 1] = {$pairs};

/* sin and cos of one angle for the pose: Cody-Waite reduction by pi/2 (fdlibm's 33-bit split
 * of pi/2, exact products for |n| < 2^20; n rounded by adding 1.5 * 2^52) and fdlibm's
 * kernels on [-pi/4, pi/4], within 1.2e-16 of libm's; libm itself from |x| = 1e5 on (and for
 * NaN). Inline, so that the sin and cos of one angle share the work. */
static inline void manip_sincos(double x, double *restrict s, double *restrict c)
{
    if (!(fabs(x) < 1e5)) { *s = sin(x); *c = cos(x); return; }
    const double fn = (x * 6.36619772367581382433e-01 + 6755399441055744.0) - 6755399441055744.0;
    const double r = (x - fn * 1.57079632673412561417e+00) - fn * 6.07710050650619224932e-11;
    const double z = r * r;
    const double ps = r + (z * r) * (-1.66666666666666324348e-01
        + z * (8.33333333332248946124e-03 + z * (-1.98412698298579493134e-04
        + z * (2.75573137070700676789e-06 + z * (-2.50507602534068634195e-08
        + z * 1.58969099521155010221e-10)))));
    const double hz = 0.5 * z, w = 1.0 - hz;
    const double pc = w + (((1.0 - w) - hz) + z * z * (4.16666666666666019037e-02
        + z * (-1.38888888888741095749e-03 + z * (2.48015872894767294178e-05
        + z * (-2.75573143513906633035e-07 + z * (2.08757232129817482790e-09
        + z * -1.13596475577881948265e-11))))));
    const long n = (long)fn & 3;
    *s = n == 0 ? ps : n == 1 ? pc : n == 2 ? -ps : -pc;
    *c = n == 0 ? pc : n == 1 ? -ps : n == 2 ? -pc : ps;
}

static inline double manip_sin(double x) { double s, c; manip_sincos(x, &s, &c); return s; }
static inline double manip_cos(double x) { double s, c; manip_sincos(x, &s, &c); return c; }

/* Pose (row-major 4x4) and LOCAL_WORLD_ALIGNED Jacobian (row-major 6 x NV) at q. */
static inline void manip_fkj(const double *restrict q, double *restrict T, double *restrict J)
{
$fkj
}

/* Rotation vector of R (row-major 3x3) into w; returns the angle in [0, pi]. */
static inline double manip_log3(const double *restrict R, double *restrict w)
{
    const double vx = R[7] - R[5], vy = R[2] - R[6], vz = R[3] - R[1];
    double c = 0.5 * (R[0] + R[4] + R[8] - 1.0);
    c = c > 1.0 ? 1.0 : (c < -1.0 ? -1.0 : c);
    const double s = 0.5 * sqrt(vx * vx + vy * vy + vz * vz);
    const double theta = atan2(s, c);
    if (c > $log3_branch) {
        const double k = s > 0.0 ? 0.5 * theta / s : 0.5;
        w[0] = k * vx; w[1] = k * vy; w[2] = k * vz;
    } else {
        int k = 0;
        if (R[4] > R[0]) k = 1;
        if (R[8] > R[4 * k]) k = 2;
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        const double d = 1.0 - c;
        const double ak2 = (R[4 * k] - c) / d;
        double a[3];
        a[k] = sqrt(ak2 > 0.0 ? ak2 : 0.0);
        a[i] = (R[3 * k + i] + R[3 * i + k]) / (2.0 * d * a[k]);
        a[j] = (R[3 * k + j] + R[3 * j + k]) / (2.0 * d * a[k]);
        const double dot = a[0] * vx + a[1] * vy + a[2] * vz;
        const double norm = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        const double g = (dot < 0.0 ? -theta : theta) / norm;
        w[0] = g * a[0]; w[1] = g * a[1]; w[2] = g * a[2];
    }
    return theta;
}

/* Task error e = [p_t - p; log3(R_t R^T)] (first m entries) and the angle (m == 6). */
static inline double manip_error(const double *restrict Tt, const double *restrict T,
                                 double *restrict e, int m)
{
    e[0] = Tt[3] - T[3]; e[1] = Tt[7] - T[7]; e[2] = Tt[11] - T[11];
    if (m == 3) return 0.0;
    double Re[9];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            Re[3 * r + c] = Tt[4 * r] * T[4 * c] + Tt[4 * r + 1] * T[4 * c + 1]
                            + Tt[4 * r + 2] * T[4 * c + 2];
    return manip_log3(Re, e + 3);
}

static inline double manip_angle(const double *restrict Tt, const double *restrict T)
{
    double e[6];
    return manip_error(Tt, T, e, 6);
}

/* q (+) dq over the frame's joints, clipped to [lo, hi]. */
static inline void manip_integrate(const double *restrict q, const double *restrict dq,
                                   const double *restrict lo, const double *restrict hi,
                                   double *restrict out)
{
    for (int k = 0; k < NQ; ++k) out[k] = q[k];
$integrate
}

$rows
/* Check a target (finite rigid transform) and a start configuration (finite), then project
 * the configuration: clip to [lo, hi] (+-inf where a coordinate has no limits) and normalise
 * the (cos, sin) pairs. 0 when fine, else the kind of problem (see ROW_PROBLEMS). */
static int manip_prepare(const double *restrict t, double *restrict q,
                         const double *restrict lo, const double *restrict hi)
{
    for (int k = 0; k < 16; ++k)
        if (!isfinite(t[k])) return 1;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const double g = t[4 * r] * t[4 * c] + t[4 * r + 1] * t[4 * c + 1]
                             + t[4 * r + 2] * t[4 * c + 2] - (r == c ? 1.0 : 0.0);
            if (!(fabs(g) <= $rigid_tol)) return 2;
        }
    const double det = t[0] * (t[5] * t[10] - t[6] * t[9]) - t[1] * (t[4] * t[10] - t[6] * t[8])
                       + t[2] * (t[4] * t[9] - t[5] * t[8]);
    if (!(det > 0.0)) return 2;
    if (!(fabs(t[12]) <= 1e-9 && fabs(t[13]) <= 1e-9 && fabs(t[14]) <= 1e-9
          && fabs(t[15] - 1.0) <= 1e-9)) return 2;
    for (int k = 0; k < NQ; ++k) {
        if (!isfinite(q[k])) return 3;
        const double y = q[k] > lo[k] ? q[k] : lo[k];
        q[k] = y < hi[k] ? y : hi[k];
    }
    for (int p = 0; p < NPAIRS; ++p) {
        const int i = manip_pairs[p];
        const double r = hypot(q[i], q[i + 1]);
        if (!(r > 0.0)) return 4;
        q[i] /= r;
        q[i + 1] /= r;
    }
    return 0;
}

/* N rows: targets Tt (N x 16), configurations Q (N x NQ, in/out), parameters P, optional
 * group labels (-1: none) with one flag per label in solved, statistics st (N x 4).
 * Every row is checked and projected first: returns -1, or 8 * row + problem for the first
 * bad row (nothing solved then). */
ptrdiff_t manip_dls(const double *restrict Tt, double *restrict Q, const double *restrict P,
                    const int64_t *restrict group, uint8_t *restrict solved,
                    double *restrict st, ptrdiff_t n, int position_only)
{
    for (ptrdiff_t i = 0; i < n; ++i) {
        const int problem = manip_prepare(Tt + 16 * i, Q + i * NQ, P, P + NQ);
        if (problem) return 8 * i + problem;
    }
    for (ptrdiff_t i = 0; i < n; ++i) {
        const int64_t g = group ? group[i] : -1;
        double *q = Q + i * NQ, *s = st + 4 * i;
        const double *t = Tt + 16 * i;
        if (g >= 0 && solved[g]) {  /* not started: errors not evaluated */
            s[0] = s[1] = NAN;
            s[2] = 0.0;
            s[3] = $group_solved;
            continue;
        }
        if (position_only) manip_row3(t, q, P, s);
        else manip_row6(t, q, P, s);
        if (g >= 0 && s[3] == $converged) solved[g] = 1;
    }
    return -1;
}

/* The target checks of manip.spatial.check_transform: finite (1); last row 0 0 0 1,
 * max |R^T R - I| and |det R - 1| within ROTATION_TOL, det R >= 0 (2). 0 when fine. */
static int manip_check_transform(const double *restrict t)
{
    for (int k = 0; k < 16; ++k)
        if (!isfinite(t[k])) return 1;
    if (!(fabs(t[12]) <= $rotation_tol && fabs(t[13]) <= $rotation_tol
          && fabs(t[14]) <= $rotation_tol && fabs(t[15] - 1.0) <= $rotation_tol)) return 2;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const double g = t[r] * t[c] + t[4 + r] * t[4 + c] + t[8 + r] * t[8 + c]
                             - (r == c ? 1.0 : 0.0);
            if (!(fabs(g) <= $rotation_tol)) return 2;
        }
    const double det = t[0] * (t[5] * t[10] - t[6] * t[9]) - t[1] * (t[4] * t[10] - t[6] * t[8])
                       + t[2] * (t[4] * t[9] - t[5] * t[8]);
    return det >= 0.0 && fabs(det - 1.0) <= $rotation_tol ? 0 : 2;
}

/* Clip q to [lo, hi] and normalise its (cos, sin) pairs: 0, 3 (not finite) or 4 (a zero pair). */
static int manip_project(double *restrict q, const double *restrict lo, const double *restrict hi)
{
    for (int k = 0; k < NQ; ++k) {
        if (!isfinite(q[k])) return 3;
        const double y = q[k] > lo[k] ? q[k] : lo[k];
        q[k] = y < hi[k] ? y : hi[k];
    }
    for (int p = 0; p < NPAIRS; ++p) {
        const int i = manip_pairs[p];
        const double r = hypot(q[i], q[i + 1]);
        if (!(r > 0.0)) return 4;
        q[i] /= r;
        q[i + 1] /= r;
    }
    return 0;
}

/* N targets Tt (N x 16), each from its start (Q0 + i * q0_step: q0_step 0 shares one start)
 * and then, until a start converges inside the limits, from seeds[0], seeds[1], ... (nseeds
 * rows of NQ). Q (N x NQ) receives the converged configuration, else the best one (smallest
 * position + orientation error, position only with position_only); st (N x 6) the statistics
 * of TARGET_STATS. Every target and start is checked first: returns -1, or 8 * i + problem
 * for the first bad target i (1, 2: the target; 3, 4: its start), nothing solved then. */
ptrdiff_t manip_dls_targets(const double *restrict Tt, const double *restrict Q0,
                            ptrdiff_t q0_step, const double *restrict seeds, ptrdiff_t nseeds,
                            const double *restrict P, int position_only, double *restrict Q,
                            double *restrict st, ptrdiff_t n)
{
    const double *lo = P, *hi = P + NQ;
    for (ptrdiff_t i = 0; i < n; ++i) {
        int problem = manip_check_transform(Tt + 16 * i);
        if (!problem) {
            double *q = Q + i * NQ;
            const double *q0 = Q0 + i * q0_step;
            for (int k = 0; k < NQ; ++k) q[k] = q0[k];
            problem = manip_project(q, lo, hi);
        }
        if (problem) return 8 * i + problem;
    }
    for (ptrdiff_t i = 0; i < n; ++i) {
        const double *t = Tt + 16 * i;
        double *q = Q + i * NQ, *out = st + $target_stats * i;
        double work[NQ], s[4], best_cost = INFINITY, iterations = 0.0;
        double best[4] = {NAN, NAN, 0.0, $max_iter_status}, best_row = 0.0;
        ptrdiff_t r = 0;
        for (; r <= nseeds; ++r) {
            const double *from = r ? seeds + (r - 1) * NQ : q;
            for (int k = 0; k < NQ; ++k) work[k] = from[k];
            if (r && manip_project(work, lo, hi)) continue;  /* an unusable seed: skipped */
            if (position_only) manip_row3(t, work, P, s);
            else manip_row6(t, work, P, s);
            iterations += s[2];
            int converged = s[3] == $converged;
            for (int k = 0; k < NQ && converged; ++k)  /* inside the limits, as returned */
                if (!(work[k] >= lo[k] && work[k] <= hi[k])) converged = 0;
            if (!converged && s[3] == $converged) s[3] = $stalled;
            const double cost = s[0] + (position_only ? 0.0 : s[1]);
            if (converged || cost < best_cost) {
                best_cost = cost;
                for (int k = 0; k < 4; ++k) best[k] = s[k];
                best_row = (double)r;
                for (int k = 0; k < NQ; ++k) q[k] = work[k];
            }
            if (converged) break;
        }
        out[0] = best[0];
        out[1] = best[1];
        out[2] = iterations;
        out[3] = best[3];
        out[4] = (double)(r < nseeds ? r : nseeds);
        out[5] = best_row;
    }
    return -1;
}

/* Pose and Jacobian at N configurations (for verification). */
void manip_dls_fkj(const double *restrict Q, double *restrict T, double *restrict J,
                   ptrdiff_t n)
{
    for (ptrdiff_t i = 0; i < n; ++i) manip_fkj(Q + i * NQ, T + 16 * i, J + 6 * NV * i);
}

/* log3 of N rotations (row-major 3x3) into w (N x 3) and theta (N), for verification. */
void manip_dls_log3(const double *restrict R, double *restrict w, double *restrict theta,
                    ptrdiff_t n)
{
    for (ptrdiff_t i = 0; i < n; ++i) theta[i] = manip_log3(R + 9 * i, w + 3 * i);
}
"""
)


_C_ROW = Template(
    r"""$ldl

/* One row, $m task equations: Levenberg-Marquardt from q (in/out). P: lo[NQ], hi[NQ], w[6],
 * max_iter, tol_p, tol_o, lambda0, scale, lambda_min, lambda_max. st: position error, angle,
 * iterations, status. */
static void manip_row$m(const double *restrict Tt, double *restrict q,
                        const double *restrict P, double *restrict st)
{
    const double *lo = P, *hi = P + NQ, *wt = P + 2 * NQ;
    const double max_iter = P[2 * NQ + 6], tol_p = P[2 * NQ + 7], tol_o = P[2 * NQ + 8];
    const double scale = P[2 * NQ + 10], lam_min = P[2 * NQ + 11], lam_max = P[2 * NQ + 12];
    double lam = P[2 * NQ + 9];
    /* The current point and the trial, swapped (not copied) when a trial is accepted. */
    double Ta[16], Ja[6 * NV], ea[6], Tb[16], Jb[6 * NV], eb[6], qn[NQ];
    double *T = Ta, *J = Ja, *e = ea, *Tn = Tb, *Jn = Jb, *en = eb;
    manip_fkj(q, T, J);
    double theta = manip_error(Tt, T, e, $m);
    double f = 0.0;
    for (int r = 0; r < $m; ++r) f += (wt[r] * e[r]) * (wt[r] * e[r]);
    double it = 0.0;
    int status = $max_iter_status;
    for (;;) {
        const double pos = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
        if (pos <= tol_p && ($m == 3 || theta <= tol_o)) { status = $converged; break; }
        if (it >= max_iter) { status = $max_iter_status; break; }
        if (!(lam <= lam_max)) { status = $stalled; break; }
        it += 1.0;
        double Jw[$m * NV], G[36], A[36], b[$m], y[$m], dq[NV];
        unsigned char fixed[NV];
        for (int c = 0; c < NV; ++c) fixed[c] = 0;
        for (int r = 0; r < $m; ++r) {
            for (int c = 0; c < NV; ++c) Jw[NV * r + c] = wt[r] * J[NV * r + c];
            b[r] = wt[r] * e[r];
        }
        for (int r = 0; r < $m; ++r)  /* G = Jw Jw^T (lower triangle) */
            for (int s = 0; s <= r; ++s) {
                double a = 0.0;
                for (int c = 0; c < NV; ++c) a += Jw[NV * r + c] * Jw[NV * s + c];
                G[6 * r + s] = a;
            }
        const double lam2 = lam * lam;
        int ok = 1;
        for (;;) {  /* clamping loop: pin joints that would cross a limit, re-solve the rest */
            for (int r = 0; r < $m; ++r) {
                for (int s = 0; s < r; ++s) A[6 * r + s] = G[6 * r + s];
                A[6 * r + r] = G[6 * r + r] + lam2;
                y[r] = b[r];
            }
            if (!manip_ldl_solve$m(A, y)) { ok = 0; break; }
            for (int c = 0; c < NV; ++c) {
                if (fixed[c]) continue;
                double s = 0.0;
                for (int r = 0; r < $m; ++r) s += Jw[NV * r + c] * y[r];
                dq[c] = s;
            }
            int clamped = 0;
            for (int c = 0; c < NV; ++c) {
                const int k = manip_vq[c];
                if (k < 0 || fixed[c]) continue;
                const double x = q[k] + dq[c];
                if (x < lo[k] || x > hi[k]) {
                    dq[c] = (x < lo[k] ? lo[k] : hi[k]) - q[k];
                    fixed[c] = 1;
                    ++clamped;
                    for (int r = 0; r < $m; ++r) {  /* drop the column from G and b */
                        const double jr = Jw[NV * r + c];
                        b[r] -= jr * dq[c];
                        for (int s = 0; s <= r; ++s) G[6 * r + s] -= jr * Jw[NV * s + c];
                    }
                    for (int r = 0; r < $m; ++r) Jw[NV * r + c] = 0.0;
                }
            }
            if (!clamped) break;
        }
        if (!ok) { lam *= scale; continue; }
        manip_integrate(q, dq, lo, hi, qn);
        manip_fkj(qn, Tn, Jn);
        const double thetan = manip_error(Tt, Tn, en, $m);
        double fn = 0.0;
        for (int r = 0; r < $m; ++r) fn += (wt[r] * en[r]) * (wt[r] * en[r]);
        if (fn < f) {
            double *x;
            for (int k = 0; k < NQ; ++k) q[k] = qn[k];
            x = T; T = Tn; Tn = x;
            x = J; J = Jn; Jn = x;
            x = e; e = en; en = x;
            theta = thetan;
            f = fn;
            lam /= scale;
            if (lam < lam_min) lam = lam_min;
        } else {
            lam *= scale;
        }
    }
    st[0] = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    st[1] = $m == 3 ? manip_angle(Tt, T) : theta;
    st[2] = it;
    st[3] = status;
}
"""
)


def _c_integrate(plan: Plan) -> list[str]:
    """C statements of ``q ⊕ dq`` and the clipping, joint by joint."""
    lines: list[str] = []
    for joint in plan.path:
        iq, iv = joint.idx_q, joint.idx_v
        if joint.family in ("revolute", "prismatic", "translation"):
            for k in range(3 if joint.family == "translation" else 1):
                lines += [
                    f"    {{ const double x = q[{iq + k}] + dq[{iv + k}];",
                    f"      const double y = x > lo[{iq + k}] ? x : lo[{iq + k}];",
                    f"      out[{iq + k}] = y < hi[{iq + k}] ? y : hi[{iq + k}]; }}",
                ]
        elif joint.family == "continuous":
            lines += [
                f"    {{ const double c = q[{iq}], s = q[{iq + 1}];",
                f"      const double ca = cos(dq[{iv}]), sa = sin(dq[{iv}]);",
                "      const double c2 = ca * c - sa * s, s2 = sa * c + ca * s;",
                "      const double k = (3.0 - (c2 * c2 + s2 * s2)) / 2.0;",
                f"      out[{iq}] = k * c2; out[{iq + 1}] = k * s2; }}",
            ]
        else:  # planar
            lines += [
                f"    {{ const double x = q[{iq}], y = q[{iq + 1}];",
                f"      const double c0 = q[{iq + 2}], s0 = q[{iq + 3}];",
                f"      const double vx = dq[{iv}], vy = dq[{iv + 1}], om = dq[{iv + 2}];",
                "      const double cv = cos(om), sv = sin(om);",
                "      const int big = fabs(om) > 1e-14;",
                "      const double t0 = big ? (vx * sv - vy * (1.0 - cv)) / om : vx;",
                "      const double t1 = big ? (vy * sv + vx * (1.0 - cv)) / om : vy;",
                f"      out[{iq}] = c0 * t0 - s0 * t1 + x;",
                f"      out[{iq + 1}] = s0 * t0 + c0 * t1 + y;",
                f"      out[{iq + 2}] = c0 * cv - s0 * sv;",
                f"      out[{iq + 3}] = s0 * cv + c0 * sv; }}",
            ]
    return lines or ["    (void)dq; (void)lo; (void)hi;"]


def _own_sincos(line: str) -> str:
    """A statement of the traced pose with ``sin``/``cos`` of an angle as ``manip_sin`` /
    ``manip_cos`` (the statements are ``const double t<k> = sin(t<j>);``)."""
    return line.replace("= sin(t", "= manip_sin(t").replace("= cos(t", "= manip_cos(t")


def _c_ldl_solve(m: int) -> str:
    """C of ``manip_ldl_solve<m>``: solve the ``m × m`` SPD system ``A x = b`` in place by
    ``A = L D Lᵀ`` (``b`` becomes ``x``, A's strict lower triangle ``L``; row stride 6), no
    square roots, one division per pivot, unrolled; 0 if a pivot is not positive. The
    operations of :func:`~manip.ik.fast.numpy_backend.ldl_solve` (sums in another order)."""
    lines = [
        f"/* A x = b by A = L D L^T, in place ({m} x {m}, row stride 6); 0 if a pivot is not",
        " * positive (see manip.ik.fast.c_source._c_ldl_solve). */",
        f"static inline int manip_ldl_solve{m}(double *restrict A, double *restrict b)",
        "{",
    ]
    for j in range(m):
        for k in range(j):
            lines.append(f"    const double v{j}_{k} = A[{6 * j + k}] * d{k};")
        pivot = f"A[{7 * j}]" + "".join(f" - A[{6 * j + k}] * v{j}_{k}" for k in range(j))
        lines += [
            f"    const double d{j} = {pivot};",
            f"    if (!(d{j} > 0.0)) return 0;",
            f"    const double i{j} = 1.0 / d{j};",
        ]
        for i in range(j + 1, m):
            dot = f"A[{6 * i + j}]" + "".join(f" - A[{6 * i + k}] * v{j}_{k}" for k in range(j))
            lines.append(f"    A[{6 * i + j}] = ({dot}) * i{j};")
    for i in range(m):
        rhs = f"b[{i}]" + "".join(f" - A[{6 * i + k}] * y{k}" for k in range(i))
        lines.append(f"    const double y{i} = {rhs};")
    for i in range(m - 1, -1, -1):
        rhs = f"y{i} * i{i}" + "".join(f" - A[{6 * k + i}] * x{k}" for k in range(i + 1, m))
        lines.append(f"    const double x{i} = {rhs};")
    lines += [f"    b[{i}] = x{i};" for i in range(m)]
    return "\n".join([*lines, "    return 1;", "}"])


def c_source(plan: Plan) -> str:
    """C source of the IK kernel for a plan with a trace."""
    trace = plan.trace
    assert trace is not None
    fkj = [_own_sincos(line) for line in c_point_statements(trace, "q", ("T", "J"))]
    return _C_TEMPLATE.substitute(
        abi=ABI,
        structure=trace.structure,
        nq=plan.nq,
        nv=max(plan.nv, 1),
        vq=", ".join(str(k) for k in limited_velocities(plan)),
        npairs=len(plan.pairs),
        pairs=", ".join(str(k) for k in [*plan.pairs, -1]),
        rigid_tol=c_literal(RIGID_TOLERANCE),
        fkj="\n".join(fkj or ["    (void)q;"]),
        integrate="\n".join(_c_integrate(plan)),
        log3_branch=c_literal(LOG3_SYMMETRIC_BELOW),
        rows="\n".join(
            _C_ROW.substitute(
                m=m, converged=CONVERGED, max_iter_status=MAX_ITER, stalled=STALLED,
                ldl=_c_ldl_solve(m),
            )
            for m in (6, 3)
        ),
        converged=CONVERGED,
        group_solved=GROUP_SOLVED,
        max_iter_status=MAX_ITER,
        stalled=STALLED,
        rotation_tol=c_literal(ROTATION_TOL),
        target_stats=TARGET_STATS,
    )
