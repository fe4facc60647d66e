"""The C source of the compiled TOPP: the two passes, and the dense loop around them.

``manip_topp`` is :func:`~manip.trajectory.timing.passes.numpy_passes` in C: the same static
bounds, backward and forward passes, with a loop over the slab pairs instead of numpy arrays
and without the envelope pruning (the loops are short).

``manip_topp_dense`` is :func:`~manip.trajectory.timing.tighten.tighten` with
:func:`~manip.trajectory.timing.peaks.numpy_peaks` in C: solve, find every interval's peak per
limit (``SEARCH + 1`` samples of the limit's polynomial, then Newton steps in every sample
spacing that holds a peak), cut where a peak breaks its limit (at the peak, and at ``EDGE``
from a grid point at its limit), and solve again; a stage's static bounds are computed again
only when it got a cut. Each step is written in the same order of operations as its numpy
twin.

Both are built by :mod:`manip.trajectory.timing.compiled` and checked against the numpy code
before first use.
"""

from __future__ import annotations

__all__ = ["ABI", "C_SOURCE"]

#: ABI number of :data:`C_SOURCE` (returned by ``manip_topp_abi``).
ABI = 4

#: The passes and the dense loop in C.
C_SOURCE = r"""
#include <math.h>

#define MANIP_TOPP_ABI 4
int manip_topp_abi(void) { return MANIP_TOPP_ABI; }

/* Stage i has count[i] slabs (W when count is 0) |a x + b y + c| <= l in row i of (N, W)
   arrays (b >= 0, hypot(a, b) = 1 or a = b = 0). Static bounds of the stages with dirty[i]
   (all when dirty is 0) go to Xlo, Xhi. Returns -1, or 3 * stage + kind on failure. */
#define COUNT(i) (count ? count[i] : W)
static long static_bounds(long N, long W, const long *count, const char *dirty,
                          const double *a, const double *b, const double *c,
                          const double *l, const double *xv, double *Xlo, double *Xhi)
{
    for (long i = 0; i < N; ++i) {
        if (dirty && !dirty[i]) continue;
        long K = COUNT(i);
        const double *ai = a + i * W, *bi = b + i * W, *ci = c + i * W, *li = l + i * W;
        double H = xv[i], L = 0.0, scale = 0.0;
        int bad = 0;
        for (long k = 0; k < K; ++k) {
            double s = li[k] + fabs(ci[k]);
            if (s > scale) scale = s;
        }
        for (long k1 = 0; k1 < K; ++k1) {
            double a1 = ai[k1], b1 = bi[k1], p1 = li[k1] + ci[k1];
            if (b1 == 0.0) {
                if (a1 > 0.0) {
                    double r1 = (li[k1] - ci[k1]) / a1, r2 = (-li[k1] - ci[k1]) / a1;
                    if (r1 < H) H = r1;
                    if (r2 > L) L = r2;
                } else if (a1 < 0.0) {
                    double r1 = (li[k1] - ci[k1]) / a1, r2 = (-li[k1] - ci[k1]) / a1;
                    if (r2 < H) H = r2;
                    if (r1 > L) L = r1;
                } else if (fabs(ci[k1]) > li[k1] * (1.0 + 1e-9)) {
                    bad = 1;
                }
            }
            for (long k2 = 0; k2 < K; ++k2) {
                double D = b1 * ai[k2] - bi[k2] * a1;
                double E = bi[k2] * p1 + b1 * (li[k2] - ci[k2]);
                if (fabs(D) <= 1e-12) {
                    if (E < -1e-9 * scale) bad = 1;
                } else if (D > 0.0) {
                    double r = E / D;
                    if (r < H) H = r;
                } else {
                    double r = E / D;
                    if (r > L) L = r;
                }
            }
        }
        Xlo[i] = L;
        Xhi[i] = H;
        if (bad || L > H * (1.0 + 1e-9) + 1e-300) return 3 * i;
    }
    return -1;
}

static long sweep(long N, long W, const long *count, const double *a, const double *b,
                  const double *c, const double *l, double x_start, double x_end,
                  double *lo, double *hi, double *xs, const double *Xlo, const double *Xhi)
{
    double h = x_end, w = x_end;
    lo[N] = w;
    hi[N] = h;
    for (long i = N - 1; i >= 0; --i) {
        const double *ai = a + i * W, *bi = b + i * W, *ci = c + i * W, *li = l + i * W;
        double H = Xhi[i], L = Xlo[i];
        for (long k = 0; k < COUNT(i); ++k) {
            double ak = ai[k], bk = bi[k];
            if (!(bk > 0.0)) continue;
            double up = li[k] + ci[k] + bk * h; /* -a x <= up */
            double dn = li[k] - ci[k] - bk * w; /*  a x <= dn */
            if (ak < 0.0) {
                double r = up / -ak, r2 = dn / ak;
                if (r < H) H = r;
                if (r2 > L) L = r2;
            } else if (ak > 0.0) {
                double r = -up / ak, r2 = dn / ak;
                if (r > L) L = r;
                if (r2 < H) H = r2;
            } else if (up < 0.0 || dn < 0.0) {
                return 3 * i + 1;
            }
        }
        if (L > H * (1.0 + 1e-9) + 1e-300) return 3 * i + 1;
        h = H;
        w = L < H ? L : H;
        lo[i] = w;
        hi[i] = h;
    }
    if (!(lo[0] * (1.0 - 1e-9) - 1e-300 <= x_start && x_start <= hi[0] * (1.0 + 1e-9) + 1e-300))
        return 2;
    double x = x_start;
    xs[0] = x;
    for (long i = 0; i < N; ++i) {
        const double *ai = a + i * W, *bi = b + i * W, *ci = c + i * W, *li = l + i * W;
        double y = hi[i + 1];
        for (long k = 0; k < COUNT(i); ++k) {
            if (bi[k] > 0.0) {
                double v = (li[k] - ci[k] - ai[k] * x) / bi[k];
                if (v < y) y = v;
            }
        }
        if (y < lo[i + 1]) y = lo[i + 1];
        if (y < 0.0) y = 0.0;
        x = y;
        xs[i + 1] = x;
    }
    return -1;
}

/* The passes on N stages of K slabs each (row-major (N, K)). xv: (N + 1) velocity bounds on
   x. Outputs: lo, hi, xs (N + 1), Xlo, Xhi (N). Returns -1, or 3 * stage + kind on failure
   (kind 0: no x at the stage, 1: the end cannot be reached at rest from it, 2: start
   outside K_0). */
long manip_topp(long N, long K, const double *a, const double *b, const double *c,
                const double *l, const double *xv, double x_start, double x_end,
                double *lo, double *hi, double *xs, double *Xlo, double *Xhi)
{
    long status = static_bounds(N, K, 0, 0, a, b, c, l, xv, Xlo, Xhi);
    if (status >= 0) return status;
    return sweep(N, K, 0, a, b, c, l, x_start, x_end, lo, hi, xs, Xlo, Xhi);
}

static double horner(const double *c, long m, double x)
{
    double v = 0.0;
    for (long j = m - 1; j >= 0; --j) v = v * x + c[j];
    return v;
}

/* Peaks of the limits' values v(theta) = alpha u + beta x(theta) + gamma per interval and
   limit: polynomials alpha, beta, gamma (N, K, P), lowest power first; usage |v| / lam and
   theta out (N, K); the columns with upper[k] count v, not |v|. Where sum |v_j| < skip lam
   the bound is the usage (theta 0). Else g = |v| is sampled at j / S, and in every spacing
   where g rises at its start and falls at its end (same sign of v) Newton steps on +-v go
   from where the two tangents meet; the largest value seen is the peak. */
static void peaks(long N, long K, long P, const double *pa, const double *pb, const double *pg,
                  const double *lam, const double *upper, const double *xs,
                  const double *delta, long S, long newton, double skip, double *usage,
                  double *theta)
{
    double v[16], d1[16], d2[16], sc[16], s1[16], s2[16];
    double g[65], slope[65], sgn[65];
    long m = P + 1;
    if (S > 64) S = 64;
    double h = 1.0 / (double)S;
    for (long i = 0; i < N; ++i) {
        double x0 = xs[i], dx = xs[i + 1] - xs[i];
        double u = dx / (2.0 * delta[i]);
        for (long k = 0; k < K; ++k) {
            const double *al = pa + (i * K + k) * P, *be = pb + (i * K + k) * P;
            const double *ga = pg + (i * K + k) * P;
            for (long j = 0; j < P; ++j) v[j] = u * al[j] + x0 * be[j] + ga[j];
            v[P] = 0.0;
            for (long j = 1; j < m; ++j) v[j] = v[j] + dx * be[j - 1];
            double bound = 0.0; /* |v| <= sum |v_j| on [0, 1] */
            for (long j = 0; j < m; ++j) bound = bound + fabs(v[j]);
            if (bound < skip * lam[k]) {
                usage[i * K + k] = bound / lam[k];
                theta[i * K + k] = 0.0;
                continue;
            }
            for (long j = 0; j + 1 < m; ++j) d1[j] = v[j + 1] * (double)(j + 1);
            for (long j = 0; j + 2 < m; ++j) d2[j] = d1[j + 1] * (double)(j + 1);
            int one_sided = upper[k] != 0.0;
            long top = 0;
            for (long j = 0; j <= S; ++j) {
                double th = (double)j / (double)S;
                double f = horner(v, m, th);
                sgn[j] = (one_sided || f >= 0.0) ? 1.0 : -1.0;
                g[j] = sgn[j] * f;
                slope[j] = sgn[j] * horner(d1, m - 1, th);
                if (g[j] > g[top]) top = j;
            }
            double best = g[top], best_t = (double)top / (double)S;
            for (long j = 0; j < S; ++j) {
                double rise = slope[j], fall = slope[j + 1];
                if (!(rise > 0.0 && fall < 0.0 && sgn[j] == sgn[j + 1])) continue;
                double tau = (g[j + 1] - g[j] - fall * h) / (rise - fall);
                if (tau < 0.0) tau = 0.0;
                if (tau > h) tau = h;
                double lo = (double)j / (double)S, hi = (double)(j + 1) / (double)S;
                double t = lo + tau, s = sgn[j];
                for (long q = 0; q < m; ++q) sc[q] = v[q] * s;
                for (long q = 0; q + 1 < m; ++q) s1[q] = d1[q] * s;
                for (long q = 0; q + 2 < m; ++q) s2[q] = d2[q] * s;
                double f = horner(sc, m, t);
                if (f > best) {
                    best = f;
                    best_t = t;
                }
                for (long n = 0; n < newton; ++n) {
                    double g1 = horner(s1, m - 1, t), g2 = horner(s2, m - 2, t);
                    if (!(g2 < 0.0)) break;
                    t = t - g1 / g2;
                    if (t < lo) t = lo;
                    if (t > hi) t = hi;
                    f = horner(sc, m, t);
                    if (f > best) {
                        best = f;
                        best_t = t;
                    }
                }
            }
            usage[i * K + k] = best / lam[k];
            theta[i * K + k] = best_t;
        }
    }
}

/* A cut at th in stage i: the limit's row there, its broken side moved in by the excess:
   |v + sign excess lam / 2| <= lam (1 - excess / 2). */
static void add_cut(long i, long W, double th, double excess, long P, const double *al,
                    const double *be, const double *ga, double lam, int one_sided,
                    double delta, double x0, double dx, double *a, double *b, double *c,
                    double *l, long *count)
{
    double alpha = horner(al, P, th), beta = horner(be, P, th), gamma = horner(ga, P, th);
    if (one_sided && beta < 0.0) beta = 0.0;
    double two_d = 2.0 * delta;
    double sign = alpha * (dx / (2.0 * delta)) + beta * (x0 + dx * th) + gamma >= 0.0 ? 1.0 : -1.0;
    double half = 0.5 * excess * lam;
    double ca = two_d * beta * (1.0 - th) - alpha, cb = alpha + two_d * beta * th;
    double cc = two_d * (gamma + sign * half), cl = two_d * (lam - half);
    double norm = hypot(ca, cb);
    if (cb < 0.0) norm = -norm;
    if (norm == 0.0) norm = 1.0;
    long at = i * W + count[i];
    a[at] = ca / norm;
    b[at] = cb / norm;
    c[at] = cc / norm;
    l[at] = cl / fabs(norm);
    count[i] += 1;
}

/* The dense loop. a, b, c, l: (N, W) slabs, the grid's K0 first in each row (count[i] = K0
   on entry), room for cuts after them (W - K0 = most cuts per stage); on return count[i]
   slabs per stage. Polynomials pa, pb, pg (N, K, P) and lam (K) of the limits between grid
   points. Returns -1 or the failure code of the passes; rounds[0] = solves done, and the
   last solution's peaks in usage, theta (N, K). */
long manip_topp_dense(long N, long W, long *count, double *a, double *b, double *c, double *l,
                      const double *xv, double x_start, double x_end, long K, long P,
                      const double *pa, const double *pb, const double *pg, const double *lam,
                      const double *upper, const double *delta, const double *params, long S,
                      long newton, long max_rounds, double *lo, double *hi, double *xs,
                      double *Xlo, double *Xhi, double *usage, double *theta, char *dirty,
                      long *rounds)
{
    double tol = params[0], active_end = params[1], overshoot = params[2], edge = params[3];
    double skip = params[4];
    if (P > 15) return -2;
    long status = static_bounds(N, W, count, 0, a, b, c, l, xv, Xlo, Xhi);
    for (long r = 1; r <= max_rounds; ++r) {
        rounds[0] = r;
        if (status < 0)
            status = sweep(N, W, count, a, b, c, l, x_start, x_end, lo, hi, xs, Xlo, Xhi);
        if (status >= 0) return status;
        peaks(N, K, P, pa, pb, pg, lam, upper, xs, delta, S, newton, skip, usage, theta);
        if (r == max_rounds) return -1;
        long added = 0;
        for (long i = 0; i < N; ++i) {
            dirty[i] = 0;
            double x0 = xs[i], dx = xs[i + 1] - xs[i];
            double u = dx / (2.0 * delta[i]);
            long first = count[i];
            for (long k = 0; k < K; ++k) {
                double e = usage[i * K + k] - 1.0;
                if (!(e > tol) || count[i] >= W) continue;
                const double *al = pa + (i * K + k) * P, *be = pb + (i * K + k) * P;
                const double *ga = pg + (i * K + k) * P;
                add_cut(i, W, theta[i * K + k], e < overshoot ? e : overshoot, P, al, be, ga,
                        lam[k], upper[k] != 0.0, delta[i], x0, dx, a, b, c, l, count);
            }
            for (long k = 0; k < K; ++k) {
                double e = usage[i * K + k] - 1.0;
                if (!(e > tol) || count[i] >= W) continue;
                double th = theta[i * K + k];
                double end = th < 0.5 ? 0.0 : 1.0;
                const double *al = pa + (i * K + k) * P, *be = pb + (i * K + k) * P;
                const double *ga = pg + (i * K + k) * P;
                double alpha = horner(al, P, end), beta = horner(be, P, end);
                double gamma = horner(ga, P, end);
                if (upper[k] != 0.0 && beta < 0.0) beta = 0.0;
                double v = alpha * u + beta * (x0 + dx * end) + gamma;
                double size = upper[k] != 0.0 ? v : fabs(v);
                if (size >= active_end * lam[k] && fabs(th - end) > 2.0 * edge)
                    add_cut(i, W, fabs(end - edge), 0.0, P, al, be, ga, lam[k],
                            upper[k] != 0.0, delta[i], x0, dx, a, b, c, l, count);
            }
            if (count[i] > first) {
                dirty[i] = 1;
                added += count[i] - first;
            }
        }
        if (!added) return -1;
        status = static_bounds(N, W, count, dirty, a, b, c, l, xv, Xlo, Xhi);
    }
    return -1;
}
"""
