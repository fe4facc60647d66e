"""The C of the closed forms themselves (part of :func:`~manip.ik.analytic.c_source.c_source`):
the plan read from the packed array, ``a cos θ + b sin θ = c``, Newton polishing, polynomial
roots (Aberth–Ehrlich), joint 3's roots, the Pieper branches and the planar branches, each the
line-by-line counterpart of the numpy function named in its comment."""

from __future__ import annotations

__all__ = ["CLOSED_FORM"]

CLOSED_FORM = r"""
/* ------------------------------------------------------------------ the plan */
typedef struct {
    int kind, pieper_case, nq, degree, branches, prismatic, position_only;
    double scale_x, left[16], right[16];
    double alpha1, a1, d2, alpha2, a2, d3, theta3, alpha3, a3, d4, alpha4, alpha5;
    double ca1, sa1, ca2, sa2, ca3, sa3, ca4, sa4, ca5, sa5, c3, s3;
    double free[3], offset[NQMAX], planar[6], lower[NQMAX], upper[NQMAX];
    int wrap[NQMAX];
} Plan;

static void load_plan(const double *K, Plan *P)
{
    P->kind = (int)K[K_KIND];
    P->pieper_case = (int)K[K_CASE];
    P->nq = (int)K[K_NQ];
    P->degree = (int)K[K_DEGREE];
    P->scale_x = K[K_SCALE_X];
    P->prismatic = P->kind == 1;
    P->position_only = P->kind == 2;
    P->branches = P->kind <= 1 ? 8 : 2;
    memcpy(P->left, K + K_LEFT, sizeof(P->left));
    memcpy(P->right, K + K_RIGHT, sizeof(P->right));
    P->alpha1 = K[K_ALPHA1]; P->a1 = K[K_A1]; P->d2 = K[K_D2]; P->alpha2 = K[K_ALPHA2];
    P->a2 = K[K_A2]; P->d3 = K[K_D3]; P->theta3 = K[K_THETA3]; P->alpha3 = K[K_ALPHA3];
    P->a3 = K[K_A3]; P->d4 = K[K_D4]; P->alpha4 = K[K_ALPHA4]; P->alpha5 = K[K_ALPHA5];
    P->ca1 = cos(P->alpha1); P->sa1 = sin(P->alpha1);
    P->ca2 = cos(P->alpha2); P->sa2 = sin(P->alpha2);
    P->ca3 = cos(P->alpha3); P->sa3 = sin(P->alpha3);
    P->ca4 = cos(P->alpha4); P->sa4 = sin(P->alpha4);
    P->ca5 = cos(P->alpha5); P->sa5 = sin(P->alpha5);
    P->c3 = cos(P->theta3); P->s3 = sin(P->theta3);
    for (int i = 0; i < 3; ++i) P->free[i] = K[K_FREE + i];
    for (int i = 0; i < 6; ++i) P->planar[i] = K[K_PLANAR + i];
    for (int i = 0; i < NQMAX; ++i) {
        P->offset[i] = K[K_OFFSET + i];
        P->lower[i] = K[K_LOWER + i];
        P->upper[i] = K[K_UPPER + i];
        P->wrap[i] = (int)K[K_WRAP + i];
    }
}

/* ------------------------------------------------------------------ elementary equations */
/* vector_roots.solve_trig_batch */
static void solve_trig(double a, double b, double c, double out[2])
{
    out[0] = out[1] = NAN;
    const double rho = hypot(a, b);
    if (!(rho > 0.0)) return;
    const double ratio = c / rho;
    if (!(fabs(ratio) <= 1.0 + TAN_TOL)) return;
    const double base = atan2(b, a);
    const double rc = rho * rho - c * c;
    const double half = atan2(sqrt(rc > 0.0 ? rc : 0.0), c);
    if (fabs(ratio) >= 1.0 || half <= 1e-15 || PI - half <= 1e-15) {
        out[0] = base + (c > 0 ? 0.0 : PI);
        return;
    }
    out[0] = base + half;
    out[1] = base - half;
}

/* PieperArm.h with cos and sin of θ3 given (and d3). */
static void arm_h_cs(const Plan *P, double c, double s, double d, double h[3])
{
    const double p1 = P->a3, p2 = -P->sa3 * P->d4, p3 = P->ca3 * P->d4 + d;
    const double v1 = c * p1 - s * p2 + P->a2, v2 = s * p1 + c * p2;
    h[0] = v1;
    h[1] = P->ca2 * v2 - P->sa2 * p3;
    h[2] = P->sa2 * v2 + P->ca2 * p3 + P->d2;
}

/* PieperArm.h: the wrist centre seen from joint 2, as a function of joint 3's total value. */
static void arm_h(const Plan *P, double x, double h[3])
{
    if (P->prismatic) arm_h_cs(P, P->c3, P->s3, x, h);
    else arm_h_cs(P, cos(x), sin(x), P->d3, h);
}

/* PieperArm.residual, from h */
static double residual_h(const Plan *P, const double h[3], double r, double z)
{
    const double hh = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
    if (P->pieper_case == 0) return hh - r;
    if (P->pieper_case == 1) return P->ca1 * h[2] - z;
    const double rho = r - P->a1 * P->a1 - hh, zeta = z - P->ca1 * h[2];
    return rho * rho / (4.0 * P->a1 * P->a1) + zeta * zeta / (P->sa1 * P->sa1)
           - (h[0] * h[0] + h[1] * h[1]);
}

/* PieperArm.residual */
static double residual(const Plan *P, double x, double r, double z)
{
    double h[3];
    arm_h(P, x, h);
    return residual_h(P, h, r, z);
}

typedef struct {
    const Plan *P;
    double r, z, ac1, bs1, ac2, bs2; /* revolute: the Fourier coefficients */
    double dc[4];                    /* prismatic: derivative coefficients, highest first */
} Equation;

static double d_residual(const Equation *e, double x)
{
    if (!e->P->prismatic)
        return -e->ac1 * sin(x) + e->bs1 * cos(x) - 2.0 * e->ac2 * sin(2 * x)
               + 2.0 * e->bs2 * cos(2 * x);
    const double t = x / e->P->scale_x;
    double acc = e->dc[0];
    for (int j = 1; j < e->P->degree; ++j) acc = acc * t + e->dc[j];
    return acc / e->P->scale_x;
}

/* vector_roots.polish_batch */
static double polish(const Equation *e, double x, double accept)
{
    if (!isfinite(x)) return NAN;
    double fx = residual(e->P, x, e->r, e->z);
    for (int it = 0; it < POLISH_STEPS; ++it) {
        const double d = d_residual(e, x);
        const double step = fx / d, x_new = x - step;
        const double f_new = residual(e->P, x_new, e->r, e->z);
        if (!(d != 0.0 && isfinite(d) && fabs(f_new) < fabs(fx))) break;
        x = x_new;
        fx = f_new;
        if (fabs(step) <= 1e-16 * (1.0 + fabs(x))) break;
    }
    return fabs(fx) <= accept ? x : NAN;
}

/* Roots of c[0] u^d + ... + c[d] (c[0] != 0, 1 <= d <= 4): Aberth-Ehrlich iteration; the real
 * parts of the roots that count as real (vector_roots.real_parts) into out, NaN elsewhere. */
static void real_roots(const double *c, int d, double *out)
{
    double complex z[4];
    double a[5];
    for (int i = 0; i <= d; ++i) a[i] = c[i] / c[0];
    if (d == 1) {
        z[0] = -a[1];
    } else {
        double radius = 0.0;
        for (int i = 1; i <= d; ++i) {
            const double bound = pow(fabs(a[i]), 1.0 / i);
            radius = bound > radius ? bound : radius;
        }
        radius = radius > 0.0 ? radius : 1.0;
        for (int k = 0; k < d; ++k) z[k] = radius * cexp(I * (TWO_PI * k / d + 0.4));
        int converged = 0;
        for (int it = 0; it < 100; ++it) {
            double worst = 0.0;
            for (int k = 0; k < d; ++k) {
                double complex p = a[0], dp = 0.0;
                for (int i = 1; i <= d; ++i) {
                    dp = dp * z[k] + p;
                    p = p * z[k] + a[i];
                }
                if (p == 0.0) continue;
                double complex s = 0.0;
                for (int j = 0; j < d; ++j)
                    if (j != k) s += 1.0 / (z[k] - z[j]);
                const double complex w = p / dp;
                const double complex step = w / (1.0 - w * s);
                if (!isfinite(creal(step)) || !isfinite(cimag(step))) continue;
                z[k] -= step;
                const double rel = cabs(step) / (cabs(z[k]) + 1e-300);
                worst = rel > worst ? rel : worst;
            }
            if (converged) break; /* one more sweep after convergence, to rounding */
            converged = worst <= 1e-14;
        }
    }
    for (int k = 0; k < d; ++k)
        out[k] = fabs(cimag(z[k])) <= REAL_TOL * (1.0 + cabs(z[k])) ? creal(z[k]) : NAN;
}

/* vector_roots.merge_sorted, on k values */
static void merge_sorted(double *x, int k)
{
    for (int i = 1; i < k; ++i) /* insertion sort, NaN last */
        for (int j = i; j > 0 && (isnan(x[j - 1]) ? !isnan(x[j]) : x[j] < x[j - 1]); --j) {
            const double t = x[j]; x[j] = x[j - 1]; x[j - 1] = t;
        }
    double last = x[0];
    for (int j = 1; j < k; ++j) {
        if (fabs(x[j] - last) <= MERGE) x[j] = NAN;
        if (!isnan(x[j])) last = x[j];
    }
    for (int i = 1; i < k; ++i)
        for (int j = i; j > 0 && (isnan(x[j - 1]) ? !isnan(x[j]) : x[j] < x[j - 1]); --j) {
            const double t = x[j]; x[j] = x[j - 1]; x[j - 1] = t;
        }
}

/* vector_pieper.joint3_roots: k3 = 2 or 4 slots */
static void joint3_roots(const Plan *P, double r, double z, double *x3, int k3)
{
    Equation e;
    memset(&e, 0, sizeof(e));
    e.P = P; e.r = r; e.z = z;
    for (int i = 0; i < k3; ++i) x3[i] = NAN;
    if (P->prismatic) {
        const int degree = P->degree;
        if (degree == 0) return;
        double f[5];
        for (int i = 0; i < 5; ++i) f[i] = residual(P, (i - 2) * P->scale_x, r, z);
        const double asc[5] = {
            f[2],
            (f[0] - 8.0 * f[1] + 8.0 * f[3] - f[4]) / 12.0,
            (-f[0] + 16.0 * f[1] - 30.0 * f[2] + 16.0 * f[3] - f[4]) / 24.0,
            (-f[0] + 2.0 * f[1] - 2.0 * f[3] + f[4]) / 12.0,
            (f[0] - 4.0 * f[1] + 6.0 * f[2] - 4.0 * f[3] + f[4]) / 24.0,
        };
        double c[5], scale = 1e-300, u[4];
        for (int i = 0; i <= degree; ++i) {
            c[i] = asc[degree - i];
            scale = fabs(c[i]) > scale ? fabs(c[i]) : scale;
        }
        for (int i = 0; i < degree; ++i) e.dc[i] = c[i] * (degree - i);
        real_roots(c, degree, u);
        for (int i = 0; i < degree; ++i) u[i] = polish(&e, u[i] * P->scale_x, ACCEPT * scale);
        merge_sorted(u, degree);
        for (int i = 0; i < degree && i < k3; ++i) x3[i] = u[i];
        return;
    }
    double values[8], a0 = 0.0, ac[2] = {0.0, 0.0}, bs[2] = {0.0, 0.0};
    int kmax = 0;
    for (int k = 0; k < 8; ++k) {
        double h[3];
        arm_h_cs(P, SAMPLE_COS[0][k], SAMPLE_SIN[0][k], P->d3, h);
        values[k] = residual_h(P, h, r, z);
        a0 += values[k];
        for (int m = 0; m < 2; ++m) {
            ac[m] += values[k] * SAMPLE_COS[m][k];
            bs[m] += values[k] * SAMPLE_SIN[m][k];
        }
        if (fabs(values[k]) > fabs(values[kmax])) kmax = k;
    }
    a0 /= 8.0;
    double scale = 1e-300;
    for (int m = 0; m < 2; ++m) {
        ac[m] *= 2.0 / 8.0;
        bs[m] *= 2.0 / 8.0;
        scale = fabs(ac[m]) > scale ? fabs(ac[m]) : scale;
        scale = fabs(bs[m]) > scale ? fabs(bs[m]) : scale;
    }
    scale = fabs(a0) > scale ? fabs(a0) : scale;
    e.ac1 = ac[0]; e.bs1 = bs[0]; e.ac2 = ac[1]; e.bs2 = bs[1];
    if (P->pieper_case != 2) {
        solve_trig(ac[0], bs[0], -a0, x3);
        for (int i = 0; i < 2; ++i) x3[i] = polish(&e, x3[i], ACCEPT * scale);
        if (fabs(x3[1] - x3[0]) <= MERGE) x3[1] = NAN;
        return;
    }
    const double theta0 = TWO_PI * kmax / 8.0 - PI;
    const double c1 = cos(theta0), s1 = sin(theta0), c2 = cos(2 * theta0), s2 = sin(2 * theta0);
    const double A1 = ac[0] * c1 + bs[0] * s1, B1 = bs[0] * c1 - ac[0] * s1;
    const double A2 = ac[1] * c2 + bs[1] * s2, B2 = bs[1] * c2 - ac[1] * s2;
    const double c[5] = {a0 - A1 + A2, 2.0 * B1 - 4.0 * B2, 2.0 * a0 - 6.0 * A2,
                         2.0 * B1 + 4.0 * B2, a0 + A1 + A2};
    double u[4];
    real_roots(c, 4, u);
    for (int i = 0; i < 4; ++i) x3[i] = polish(&e, theta0 + 2.0 * atan(u[i]), ACCEPT * scale);
    merge_sorted(x3, 4);
}

static void mat3_mul(const double *A, const double *B, double *C)
{
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
}

static void rot_z_cs(double c, double s, double *R)
{
    R[0] = c; R[1] = -s; R[2] = 0.0; R[3] = s; R[4] = c; R[5] = 0.0;
    R[6] = 0.0; R[7] = 0.0; R[8] = 1.0;
}

static void rot_x(double c, double s, double *R)
{
    R[0] = 1.0; R[1] = 0.0; R[2] = 0.0; R[3] = 0.0; R[4] = c; R[5] = -s;
    R[6] = 0.0; R[7] = s; R[8] = c;
}

/* vector_pieper._wrist: two slots of (θ4, θ5, θ6) */
static void wrist(const Plan *P, const double *N, double out[2][3])
{
    const double nx = N[2], ny = N[5], nz = N[8];
    const double a = -P->sa4 * ny, b = P->sa4 * nx, c = P->ca5 - P->ca4 * nz;
    double t4[2];
    solve_trig(a, b, c, t4);
    if (hypot(a, b) <= DEG_TOL) { t4[0] = P->free[2]; t4[1] = NAN; }
    double Rx4[9], Rx5[9];
    rot_x(P->ca4, P->sa4, Rx4);
    rot_x(P->ca5, P->sa5, Rx5);
    for (int w = 0; w < 2; ++w) {
        const double c4 = cos(t4[w]), s4 = sin(t4[w]);
        const double m0 = c4 * nx + s4 * ny, v1 = -s4 * nx + c4 * ny;
        const double m1 = P->ca4 * v1 + P->sa4 * nz;
        const double t5 = atan2(P->sa5 * m0, -P->sa5 * m1);
        double Rz4[9], Rz5[9], X[9], Y[9], W[9];
        rot_z_cs(c4, s4, Rz4);
        rot_z_cs(cos(t5), sin(t5), Rz5);
        mat3_mul(Rz4, Rx4, X);
        mat3_mul(X, Rz5, Y);
        mat3_mul(Y, Rx5, W);
        const double M00 = W[0] * N[0] + W[3] * N[3] + W[6] * N[6];
        const double M10 = W[1] * N[0] + W[4] * N[3] + W[7] * N[6];
        out[w][0] = t4[w];
        out[w][1] = t5;
        out[w][2] = atan2(M10, M00);
    }
}

static void transform_target(const Plan *P, const double *T, double *Tn)
{
    double X[16];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0.0;
            for (int k = 0; k < 4; ++k) s += P->left[4 * i + k] * T[4 * k + j];
            X[4 * i + j] = s;
        }
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0.0;
            for (int k = 0; k < 4; ++k) s += X[4 * i + k] * P->right[4 * k + j];
            Tn[4 * i + j] = s;
        }
}

/* vector_pieper.pieper_branches, one target: Q has 8 rows of 6 */
static void pieper_branches(const Plan *P, const double *Tn, double *Q)
{
    for (int i = 0; i < 8 * 6; ++i) Q[i] = NAN;
    const double px = Tn[3], py = Tn[7], pz = Tn[11];
    const double R[9] = {Tn[0], Tn[1], Tn[2], Tn[4], Tn[5], Tn[6], Tn[8], Tn[9], Tn[10]};
    const double r = px * px + py * py + pz * pz, z = pz;
    const int general = P->pieper_case == 2, k3 = general ? 4 : 2, k2 = general ? 1 : 2;
    double x3[4];
    joint3_roots(P, r, z, x3, k3);
    double Rx1[9], Rx2[9], Rx3[9];
    rot_x(P->ca1, P->sa1, Rx1);
    rot_x(P->ca2, P->sa2, Rx2);
    rot_x(P->ca3, P->sa3, Rx3);
    for (int i3 = 0; i3 < k3; ++i3) {
        if (isnan(x3[i3])) continue;
        double h[3];
        const double t3 = P->prismatic ? P->theta3 : x3[i3];
        const double c3 = P->prismatic ? P->c3 : cos(t3), s3 = P->prismatic ? P->s3 : sin(t3);
        arm_h_cs(P, c3, s3, P->prismatic ? x3[i3] : P->d3, h);
        const double hh = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
        double t2s[2] = {NAN, NAN};
        if (P->pieper_case == 0)
            solve_trig(h[1], h[0], (z - P->ca1 * h[2]) / P->sa1, t2s);
        else if (P->pieper_case == 1)
            solve_trig(h[0], -h[1], (r - P->a1 * P->a1 - hh) / (2.0 * P->a1), t2s);
        else {
            const double X = (r - P->a1 * P->a1 - hh) / (2.0 * P->a1);
            const double Y = (z - P->ca1 * h[2]) / P->sa1;
            t2s[0] = atan2(h[0] * Y - h[1] * X, h[0] * X + h[1] * Y);
        }
        if (hypot(h[0], h[1]) <= DEG_TOL) { t2s[0] = P->free[1]; t2s[1] = NAN; }
        for (int i2 = 0; i2 < k2; ++i2) {
            const double t2 = t2s[i2];
            if (isnan(t2)) continue;
            const double c2 = cos(t2), s2 = sin(t2);
            const double g0 = c2 * h[0] - s2 * h[1] + P->a1;
            const double g1 = P->ca1 * (s2 * h[0] + c2 * h[1]) - P->sa1 * h[2];
            const double t1 = hypot(g0, g1) <= DEG_TOL ? P->free[0] : atan2(py, px) - atan2(g1, g0);
            double A[9], Bm[9], C[9], D[9];
            rot_z_cs(cos(t1), sin(t1), A);
            mat3_mul(A, Rx1, Bm);
            rot_z_cs(c2, s2, A);
            mat3_mul(Bm, A, C);
            mat3_mul(C, Rx2, D);
            rot_z_cs(c3, s3, A);
            mat3_mul(D, A, C);
            mat3_mul(C, Rx3, D); /* D = R03 */
            double N[9];
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    N[3 * i + j] = D[i] * R[j] + D[3 + i] * R[3 + j] + D[6 + i] * R[6 + j];
            double w[2][3];
            wrist(P, N, w);
            for (int iw = 0; iw < 2; ++iw) {
                const double q[6] = {t1 - P->offset[0], t2 - P->offset[1], x3[i3] - P->offset[2],
                                     w[iw][0] - P->offset[3], w[iw][1] - P->offset[4],
                                     w[iw][2] - P->offset[5]};
                int finite = 1;
                for (int j = 0; j < 6; ++j) finite &= isfinite(q[j]) != 0;
                if (finite) memcpy(Q + 6 * ((i3 * k2 + i2) * 2 + iw), q, sizeof(q));
            }
        }
    }
}

/* vector_planar.planar_branches, one target: Q has 2 rows of nq */
static void planar_branches(const Plan *P, const double *Tn, double *Q)
{
    const int nq = P->nq;
    for (int i = 0; i < 2 * nq; ++i) Q[i] = NAN;
    const double l1 = P->planar[0], l2 = P->planar[1], s2 = P->planar[2], s3 = P->planar[3];
    const double beta = P->planar[4];
    if (nq == 2 && l2 <= STRUCT_TOL) return;
    const double px = Tn[3], py = Tn[7];
    double c = (px * px + py * py - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
    if (!(fabs(c) <= 1.0 + 1e-12)) return;
    c = c < -1.0 ? -1.0 : (c > 1.0 ? 1.0 : c);
    double g[2];
    if (1.0 - fabs(c) <= 1e-12) {
        g[0] = c > 0 ? 0.0 : PI;
        g[1] = NAN;
    } else {
        const double s = sqrt(1.0 - c * c);
        g[0] = atan2(s, c);
        g[1] = atan2(-s, c);
    }
    const double phi = atan2(Tn[4], Tn[0]);
    for (int k = 0; k < 2; ++k) {
        if (isnan(g[k])) continue;
        const double k1 = l1 + l2 * cos(g[k]), k2 = l2 * sin(g[k]);
        const double t1 = hypot(px, py) <= DEG_TOL ? 0.0 : atan2(py, px) - atan2(k2, k1);
        double *q = Q + k * nq;
        q[0] = t1 - P->offset[0];
        if (nq == 2) {
            q[1] = s2 * (g[k] - beta) - P->offset[1];
        } else {
            q[1] = s2 * g[k] - P->offset[1];
            q[2] = s2 * s3 * (phi - t1 - g[k]) - P->offset[2];
        }
    }
}

static void branches(const Plan *P, const double *T, double *Q)
{
    double Tn[16];
    transform_target(P, T, Tn);
    if (P->kind <= 1) pieper_branches(P, Tn, Q);
    else planar_branches(P, Tn, Q);
}
"""
