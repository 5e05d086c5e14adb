/* Unit tests of furuta/linalg.h against closed forms and long double
 * references: solves, exp (rotations, nilpotent and diagonalisable
 * matrices, a Taylor series in long double), ZOH, eigenvalues of companion
 * matrices with known roots (complex pairs and repeated roots included),
 * characteristic polynomials, and Ackermann's formula on random
 * controllable pairs. Prints the largest error of each group. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "rng.h"
#include "furuta/linalg.h"

#define NM FU_LINALG_MAX

/* A small deterministic generator (xorshift64*), uniform in [lo, hi). */
static uint64_t rng_state = 0x9E3779B97F4A7C15ull;

static double uniform(double lo, double hi)
{
    return lo + (hi - lo) * rng_unit(rng_xorshift64star(&rng_state));
}

static void random_matrix(int n, int m, double *a, double lo, double hi)
{
    for (int i = 0; i < n * m; i++)
        a[i] = uniform(lo, hi);
}

/* |x - y|_1 / |y|_1 for n x n matrices, y in long double. */
static double rel_err_ld(int n, const double *x, const long double *y)
{
    long double num = 0, den = 0;
    for (int j = 0; j < n; j++) {
        long double sn = 0, sd = 0;
        for (int i = 0; i < n; i++) {
            sn += fabsl((long double)x[i * n + j] - y[i * n + j]);
            sd += fabsl(y[i * n + j]);
        }
        num = fmaxl(num, sn);
        den = fmaxl(den, sd);
    }
    return (double)(num / den);
}

static void mul_ld(int n, const long double *a, const long double *b,
                   long double *c)
{
    long double t[NM * NM];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            long double s = 0;
            for (int k = 0; k < n; k++)
                s += a[i * n + k] * b[k * n + j];
            t[i * n + j] = s;
        }
    memcpy(c, t, (size_t)(n * n) * sizeof *c);
}

/* exp(a) in long double: scaled to a 1-norm <= 1/16, 30 Taylor terms,
 * squared back. */
static void expm_taylor_ld(int n, const double *a, long double *e)
{
    long double as[NM * NM], term[NM * NM];
    const double norm = fu_linalg_norm1(n, n, a);
    int s = 0;
    while (ldexp(norm, -s) > 1.0 / 16)
        s++;
    for (int i = 0; i < n * n; i++)
        as[i] = ldexpl((long double)a[i], -s);
    for (int i = 0; i < n * n; i++)
        e[i] = term[i] = (i % (n + 1) == 0) ? 1.0L : 0.0L;
    for (int k = 1; k <= 30; k++) {
        mul_ld(n, term, as, term);
        for (int i = 0; i < n * n; i++) {
            term[i] /= k;
            e[i] += term[i];
        }
    }
    for (int k = 0; k < s; k++)
        mul_ld(n, e, e, e);
}

static void test_solve(void)
{
    double worst = 0.0;
    for (int trial = 0; trial < 200; trial++) {
        const int n = 1 + trial % NM;
        double a[NM * NM], x[NM * 2], b[NM * 2], r[NM * 2], inv[NM * NM];
        double prod[NM * NM];
        random_matrix(n, n, a, -1, 1);
        random_matrix(n, 2, x, -1, 1);
        fu_linalg_mul(n, n, 2, a, x, b);
        CHECK(fu_linalg_solve(n, 2, a, b, r) == 0);
        const double rc = fu_linalg_rcond(n, a);
        CHECK(rc > 0.0 && rc <= 1.0 + 1e-15);
        for (int i = 0; i < 2 * n; i++)
            worst = fmax(worst, fabs(r[i] - x[i]) * rc);
        CHECK(fu_linalg_inverse(n, a, inv) == 0);
        fu_linalg_mul(n, n, n, a, inv, prod);
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                CHECK_CLOSE(prod[i * n + j], i == j ? 1.0 : 0.0, 0,
                            1e-12 / rc);
        /* aliasing: the solution over the right-hand side */
        CHECK(fu_linalg_solve(n, 2, a, b, b) == 0);
        for (int i = 0; i < 2 * n; i++)
            CHECK(b[i] == r[i]);
    }
    /* error * rcond: the forward error bound is ~ eps / rcond */
    CHECK(worst < 1e-14);
    const double sing[9] = { 1, 2, 3, 2, 4, 6, 1, 0, 1 };
    double x[3];
    const double rhs[3] = { 1, 1, 1 };
    CHECK(fu_linalg_solve(3, 1, sing, rhs, x) != 0);
    CHECK(fu_linalg_rcond(3, sing) == 0.0);
    printf("solve: max forward error * rcond %.3g\n", worst);
}

static void test_expm_rotation(void)
{
    const double angles[] = { 1e-8, 1e-3, 0.5, 1, 3, 10, 100, 1000 };
    double worst = 0.0;
    for (size_t k = 0; k < sizeof angles / sizeof angles[0]; k++) {
        const double t = angles[k];
        const double a[4] = { 0, -t, t, 0 };
        const double want[4] = { cos(t), -sin(t), sin(t), cos(t) };
        double e[4];
        CHECK(fu_linalg_expm(2, a, e) == 0);
        for (int i = 0; i < 4; i++) {
            const double err = fabs(e[i] - want[i]) / fmax(1.0, t);
            worst = fmax(worst, err);
            CHECK(err < 1e-14);
        }
    }
    printf("expm rotation: max error / max(1, angle) %.3g\n", worst);
}

static void test_expm_nilpotent(void)
{
    double worst = 0.0;
    for (int trial = 0; trial < 50; trial++) {
        const int n = 2 + trial % (NM - 1);
        const double scale = trial < 25 ? 1.0 : 10.0;
        double a[NM * NM], e[NM * NM];
        long double al[NM * NM], term[NM * NM], want[NM * NM];
        memset(a, 0, sizeof a);
        for (int i = 0; i < n; i++)
            for (int j = i + 1; j < n; j++)
                a[i * n + j] = uniform(-scale, scale);
        /* exp(N) = sum_{k < n} N^k / k! exactly */
        for (int i = 0; i < n * n; i++) {
            al[i] = a[i];
            want[i] = term[i] = (i % (n + 1) == 0) ? 1.0L : 0.0L;
        }
        for (int k = 1; k < n; k++) {
            mul_ld(n, term, al, term);
            for (int i = 0; i < n * n; i++) {
                term[i] /= k;
                want[i] += term[i];
            }
        }
        CHECK(fu_linalg_expm(n, a, e) == 0);
        const double err = rel_err_ld(n, e, want);
        worst = fmax(worst, err);
        CHECK(err < 1e-13);
    }
    printf("expm nilpotent: max relative error %.3g\n", worst);
}

/* V D V^-1 with V = I + U (U strictly upper, integer) and dyadic D: every
 * entry of a is exact, and V^-1 = I - U + U^2 - U^3 is integer. */
static void test_expm_diagonalisable(void)
{
    const double u[16] = { 0, 1, 2, -1, 0, 0, 3, 1, 0, 0, 0, -2, 0, 0, 0, 0 };
    const double d[4] = { -3.5, -1, 0.25, 2 };
    double v[16], vinv[16], u2[16], u3[16], t[16], a[16], e[16];
    long double want[16];
    fu_linalg_identity(4, v);
    fu_linalg_mul(4, 4, 4, u, u, u2);
    fu_linalg_mul(4, 4, 4, u2, u, u3);
    for (int i = 0; i < 16; i++) {
        v[i] += u[i];
        vinv[i] = (i % 5 == 0 ? 1.0 : 0.0) - u[i] + u2[i] - u3[i];
    }
    fu_linalg_mul(4, 4, 4, v, vinv, t);
    for (int i = 0; i < 16; i++)
        CHECK(t[i] == (i % 5 == 0 ? 1.0 : 0.0));
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            t[i * 4 + j] = v[i * 4 + j] * d[j];
    fu_linalg_mul(4, 4, 4, t, vinv, a);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            long double s = 0;
            for (int k = 0; k < 4; k++)
                s += (long double)v[i * 4 + k] * expl(d[k]) * vinv[k * 4 + j];
            want[i * 4 + j] = s;
        }
    CHECK(fu_linalg_expm(4, a, e) == 0);
    const double err = rel_err_ld(4, e, want);
    CHECK(err < 1e-13);
    printf("expm diagonalisable: relative error %.3g\n", err);
}

static void test_expm_taylor(void)
{
    const double norms[] = { 1e-3, 0.05, 0.5, 2, 6, 20, 60 };
    double worst[sizeof norms / sizeof norms[0]] = { 0 };
    for (size_t k = 0; k < sizeof norms / sizeof norms[0]; k++)
        for (int trial = 0; trial < 20; trial++) {
            const int n = trial % 2 ? 4 : (trial % 4 == 0 ? 8 : 5);
            double a[NM * NM], e[NM * NM];
            long double want[NM * NM];
            random_matrix(n, n, a, -1, 1);
            const double f = norms[k] / fu_linalg_norm1(n, n, a);
            for (int i = 0; i < n * n; i++)
                a[i] *= f;
            CHECK(fu_linalg_expm(n, a, e) == 0);
            expm_taylor_ld(n, a, want);
            const double err = rel_err_ld(n, e, want);
            worst[k] = fmax(worst[k], err);
            /* the exponential's own condition grows with the norm */
            CHECK(err < 1e-14 * fmax(1.0, norms[k]));
        }
    for (size_t k = 0; k < sizeof norms / sizeof norms[0]; k++)
        printf("expm vs long double Taylor, |A|_1 = %g: max relative error "
               "%.3g\n", norms[k], worst[k]);
    const double bad[4] = { 0, NAN, 0, 0 };
    double e[4];
    CHECK(fu_linalg_expm(2, bad, e) != 0);
    const double huge[1] = { 1000 };
    CHECK(fu_linalg_expm(1, huge, e) != 0);   /* e^1000 overflows */
    const double small[1] = { -700 };
    CHECK(fu_linalg_expm(1, small, e) == 0);
    /* the scalar's condition number is 700: a relative error ~ 700 eps */
    CHECK_CLOSE(e[0], exp(-700.0), 1e-12, 0);
}

static void test_zoh(void)
{
    const double h = 0.01;
    /* double integrator: phi = [1 h; 0 1], gamma = (h^2/2, h) */
    const double a[4] = { 0, 1, 0, 0 }, b[2] = { 0, 1 };
    double phi[4], gam[2];
    CHECK(fu_linalg_zoh(2, 1, a, b, h, phi, gam) == 0);
    CHECK_CLOSE(phi[0], 1, 0, 1e-16);
    CHECK_CLOSE(phi[1], h, 1e-15, 0);
    CHECK_CLOSE(phi[2], 0, 0, 1e-16);
    CHECK_CLOSE(phi[3], 1, 0, 1e-16);
    CHECK_CLOSE(gam[0], h * h / 2, 1e-15, 0);
    CHECK_CLOSE(gam[1], h, 1e-15, 0);
    /* scalar: phi = e^{ah}, gamma = (e^{ah} - 1)/a b */
    const double as[1] = { -3 }, bs[2] = { 2, -1 };
    double ps[1], gs[2];
    CHECK(fu_linalg_zoh(1, 2, as, bs, 0.5, ps, gs) == 0);
    CHECK_CLOSE(ps[0], exp(-1.5), 1e-15, 0);
    CHECK_CLOSE(gs[0], expm1(-1.5) / -3 * 2, 1e-15, 0);
    CHECK_CLOSE(gs[1], expm1(-1.5) / -3 * -1, 1e-15, 0);
    /* too large an augmented matrix */
    double big[64] = { 0 }, bb[64] = { 0 }, o1[64], o2[64];
    CHECK(fu_linalg_zoh(7, 2, big, bb, h, o1, o2) != 0);
}

/* The companion matrix of the monic polynomial c (c[n] = 1). */
static void companion(int n, const double *c, double *m)
{
    memset(m, 0, (size_t)(n * n) * sizeof *m);
    for (int i = 0; i + 1 < n; i++)
        m[i * n + i + 1] = 1.0;
    for (int j = 0; j < n; j++)
        m[(n - 1) * n + j] = -c[j];
}

/* Eigenvalues of the companion matrix of roots (re, im) against them;
 * returns the largest relative error. */
static double companion_case(int n, const double *re, const double *im)
{
    double c[NM + 1], m[NM * NM], gre[NM], gim[NM];
    CHECK(fu_linalg_poly_from_roots(n, re, im, c) == 0);
    companion(n, c, m);
    CHECK(fu_linalg_eig(n, m, gre, gim) == 0);
    for (int k = 0; k + 1 < n; k++)   /* the documented order */
        CHECK(gre[k] < gre[k + 1]
              || (gre[k] == gre[k + 1] && gim[k] >= gim[k + 1])
              || fabs(gre[k] - gre[k + 1]) < 1e-6);
    for (int k = 0; k < n; k++)
        if (gim[k] != 0.0) {          /* exact conjugates */
            int found = 0;
            for (int j = 0; j < n; j++)
                found |= gre[j] == gre[k] && gim[j] == -gim[k];
            CHECK(found);
        }
    return fu_linalg_match_roots(n, re, im, gre, gim, NULL);
}

static void test_eig(void)
{
    const double r1[4] = { -3, -1, 2, 5 }, i1[4] = { 0, 0, 0, 0 };
    const double r2[4] = { -1, -1, 0.5, 0.5 }, i2[4] = { 2, -2, 0.5, -0.5 };
    const double r3[4] = { -1, -1, 2, 2 }, i3[4] = { 0, 0, 0, 0 };
    const double r4[4] = { 0, 0, 0, 0 }, i4[4] = { 1, -1, 1, -1 };
    const double r5[4] = { -2, -2, -2, -2 }, i5[4] = { 0, 0, 0, 0 };
    const double r6[8] = { 1, 2, 3, 4, 5, 6, 7, 8 }, i6[8] = { 0 };
    const double r7[6] = { -5.6, -5.6, -8.4, -8.4, 3, -0.1 };
    const double i7[6] = { 5.7, -5.7, 8.57, -8.57, 0, 0 };
    double e;
    e = companion_case(4, r1, i1);
    printf("eig: distinct real roots %.3g\n", e);
    CHECK(e < 1e-13);
    e = companion_case(4, r2, i2);
    printf("eig: two complex pairs %.3g\n", e);
    CHECK(e < 1e-13);
    e = companion_case(6, r7, i7);
    printf("eig: complex pairs and real roots (6x6) %.3g\n", e);
    CHECK(e < 1e-12);
    e = companion_case(8, r6, i6);
    printf("eig: roots 1..8 (8x8) %.3g\n", e);
    CHECK(e < 1e-9);
    /* a root of multiplicity m moves by ~ eps^(1/m) */
    e = companion_case(4, r3, i3);
    printf("eig: two double real roots %.3g\n", e);
    CHECK(e < 1e-6);
    e = companion_case(4, r4, i4);
    printf("eig: double pair +-i %.3g\n", e);
    CHECK(e < 1e-6);
    e = companion_case(4, r5, i5);
    printf("eig: quadruple root -2 %.3g\n", e);
    CHECK(e < 1e-3);

    /* a block-diagonal similarity with 2x2 rotation-scaling blocks */
    const double blk[16] = { -1, 3, 0, 0, -3, -1, 0, 0, 0, 0, 0.5, 0.25,
                             0, 0, -0.25, 0.5 };
    double v[16], vinv[16], t[16], m[16], gre[4], gim[4];
    for (int i = 0; i < 16; i++)
        v[i] = uniform(-1, 1) + (i % 5 == 0 ? 2.0 : 0.0);
    CHECK(fu_linalg_inverse(4, v, vinv) == 0);
    fu_linalg_mul(4, 4, 4, v, blk, t);
    fu_linalg_mul(4, 4, 4, t, vinv, m);
    CHECK(fu_linalg_eig(4, m, gre, gim) == 0);
    const double wre[4] = { -1, -1, 0.5, 0.5 }, wim[4] = { 3, -3, 0.25,
                                                           -0.25 };
    e = fu_linalg_match_roots(4, wre, wim, gre, gim, NULL);
    printf("eig: similarity of rotation-scaling blocks %.3g\n", e);
    CHECK(e < 1e-13);

    /* structurally easy cases: zero, triangular, 1x1 */
    double z[16] = { 0 };
    CHECK(fu_linalg_eig(4, z, gre, gim) == 0);
    for (int k = 0; k < 4; k++)
        CHECK(gre[k] == 0.0 && gim[k] == 0.0);
    const double tri[9] = { 3, 1, 2, 0, -1, 5, 0, 0, 2 };
    CHECK(fu_linalg_eig(3, tri, gre, gim) == 0);
    CHECK(gre[0] == -1 && gre[1] == 2 && gre[2] == 3);
    const double one[1] = { 7 };
    CHECK(fu_linalg_eig(1, one, gre, gim) == 0 && gre[0] == 7);
    const double nan4[4] = { 1, NAN, 0, 1 };
    CHECK(fu_linalg_eig(2, nan4, gre, gim) != 0);
    /* random matrices: the eigenvalues' sum and product are the trace and
     * the determinant */
    double worst = 0.0;
    for (int trial = 0; trial < 200; trial++) {
        const int n = 2 + trial % (NM - 1);
        double a[NM * NM], re[NM], im[NM], c[NM + 1];
        random_matrix(n, n, a, -2, 2);
        CHECK(fu_linalg_eig(n, a, re, im) == 0);
        fu_linalg_charpoly(n, a, c);
        double tr = 0, sr = 0, si = 0;
        for (int k = 0; k < n; k++) {
            tr += a[k * n + k];
            sr += re[k];
            si += im[k];
        }
        worst = fmax(worst, fabs(sr - tr) / (1 + fabs(tr)));
        CHECK_CLOSE(sr, tr, 1e-12, 1e-12);
        CHECK_CLOSE(si, 0.0, 0, 1e-12);
        CHECK_CLOSE(c[n - 1], -tr, 1e-12, 1e-12);
        /* each eigenvalue is a root of the characteristic polynomial */
        for (int k = 0; k < n; k++) {
            double pr = 1, pi_ = 0, mag = 0;   /* Horner, complex */
            for (int j = n - 1; j >= 0; j--) {
                const double nr = pr * re[k] - pi_ * im[k] + c[j];
                pi_ = pr * im[k] + pi_ * re[k];
                pr = nr;
                mag = mag * hypot(re[k], im[k]) + fabs(c[j]);
            }
            CHECK(hypot(pr, pi_) < 1e-10 * (1 + mag));
        }
    }
    printf("eig: random matrices, trace vs sum of eigenvalues %.3g\n", worst);
}

static void test_poly(void)
{
    const double re[3] = { 1, 2, -3 }, im[3] = { 0, 0, 0 };
    double c[NM + 1];
    CHECK(fu_linalg_poly_from_roots(3, re, im, c) == 0);
    /* (s - 1)(s - 2)(s + 3) = s^3 - 7 s + 6 */
    CHECK(c[3] == 1 && c[2] == 0 && c[1] == -7 && c[0] == 6);
    const double re2[4] = { -1, 0, -1, 0 }, im2[4] = { 2, 0, -2, 0 };
    CHECK(fu_linalg_poly_from_roots(4, re2, im2, c) == 0);
    /* (s^2 + 2 s + 5) s^2 */
    CHECK(c[4] == 1 && c[3] == 2 && c[2] == 5 && c[1] == 0 && c[0] == 0);
    const double re3[2] = { -1, -1 }, im3[2] = { 2, 1 };
    CHECK(fu_linalg_poly_from_roots(2, re3, im3, c) != 0);
    /* charpoly of a companion matrix gives its coefficients back */
    const double want[6] = { 3, -1, 0.5, 2, -4, 1 };
    double m[25];
    companion(5, want, m);
    fu_linalg_charpoly(5, m, c);
    for (int k = 0; k <= 5; k++)
        CHECK_CLOSE(c[k], want[k], 1e-14, 1e-14);
    /* and of a triangular matrix, the product of its diagonal factors */
    const double tri[9] = { 2, 5, -1, 0, 3, 7, 0, 0, -1 };
    fu_linalg_charpoly(3, tri, c);
    /* (s - 2)(s - 3)(s + 1) = s^3 - 4 s^2 + s + 6 */
    CHECK_CLOSE(c[2], -4, 1e-15, 1e-15);
    CHECK_CLOSE(c[1], 1, 1e-15, 1e-15);
    CHECK_CLOSE(c[0], 6, 1e-15, 1e-15);
    const double wre[3] = { 1, 2, 3 }, wim[3] = { 0, 0, 0 };
    const double gre[3] = { 3.001, 1, 2.0 }, gim[3] = { 0, 0, 0 };
    int perm[3];
    const double e = fu_linalg_match_roots(3, wre, wim, gre, gim, perm);
    CHECK(perm[0] == 1 && perm[1] == 2 && perm[2] == 0);
    CHECK_CLOSE(e, 0.001 / 3, 1e-12, 0);
}

/* Random wanted roots: complex pairs and real roots of modulus 0.5..3. */
static void random_roots(int n, double *re, double *im)
{
    int k = 0;
    while (k < n) {
        if (k + 1 < n && uniform(0, 1) < 0.6) {
            re[k] = re[k + 1] = uniform(-3, -0.2);
            im[k] = uniform(0.2, 3);
            im[k + 1] = -im[k];
            k += 2;
        } else {
            re[k] = uniform(-3, -0.5);
            im[k++] = 0.0;
        }
    }
}

/* rcond of the controllability matrix [b, a b, ...] with its columns
 * scaled to a largest entry of 1 (as fu_linalg_place judges it). */
static double ctrb_rcond(int n, const double *a, const double *b)
{
    double ctrb[NM * NM], col[NM];
    memcpy(col, b, (size_t)n * sizeof *col);
    for (int j = 0; j < n; j++) {
        double big = 0;
        for (int i = 0; i < n; i++)
            big = fmax(big, fabs(col[i]));
        for (int i = 0; i < n; i++)
            ctrb[i * n + j] = col[i] / big;
        fu_linalg_mul(n, n, 1, a, col, col);
    }
    return fu_linalg_rcond(n, ctrb);
}

static void test_place(void)
{
    double worst_poly = 0.0, worst_scaled = 0.0;
    double worst_poly4 = 0.0, worst_eig4 = 0.0;
    for (int trial = 0; trial < 300; trial++) {
        const int n = 1 + trial % 6;
        double a[NM * NM], b[NM], l[NM], cl[NM * NM], re[NM], im[NM];
        double c[NM + 1], got[NM + 1], gre[NM], gim[NM];
        random_matrix(n, n, a, -1, 1);
        random_matrix(n, 1, b, -1, 1);
        random_roots(n, re, im);
        CHECK(fu_linalg_poly_from_roots(n, re, im, c) == 0);
        if (fu_linalg_place(n, a, b, c, l) != 0) {
            /* only a pair that is numerically uncontrollable may fail */
            CHECK(ctrb_rcond(n, a, b) < n * DBL_EPSILON);
            continue;
        }
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                cl[i * n + j] = a[i * n + j] - b[i] * l[j];
        fu_linalg_charpoly(n, cl, got);
        double rho = 0;
        for (int k = 0; k < n; k++)
            rho = fmax(rho, hypot(re[k], im[k]));
        /* Ackermann's formula is not backward stable: its error grows
         * with the condition of the controllability matrix */
        const double rc = ctrb_rcond(n, a, b);
        double pe = 0;
        for (int k = 0; k < n; k++)
            pe = fmax(pe, fabs(got[k] - c[k]) * pow(rho, k - n));
        worst_poly = fmax(worst_poly, pe);
        worst_scaled = fmax(worst_scaled, pe * rc);
        CHECK(pe * rc < 1e-10);
        CHECK(fu_linalg_eig(n, cl, gre, gim) == 0);
        const double e = fu_linalg_match_roots(n, re, im, gre, gim, NULL);
        if (n <= 4) {
            worst_poly4 = fmax(worst_poly4, pe);
            worst_eig4 = fmax(worst_eig4, e);
            CHECK(pe < 1e-9);
            CHECK(e < 1e-8);
        }
    }
    printf("place: random pairs n = 1..6: characteristic polynomial error "
           "%.3g, times rcond(C) %.3g; n <= 4: polynomial %.3g, eigenvalues "
           "%.3g\n", worst_poly, worst_scaled, worst_poly4, worst_eig4);
    /* an uncontrollable pair: b does not reach the second state */
    const double a[4] = { -1, 0, 0, -2 }, b[2] = { 1, 0 }, c[3] = { 2, 3, 1 };
    double l[2];
    CHECK(fu_linalg_place(2, a, b, c, l) != 0);
    /* the double integrator, by hand: l = (w^2, 2 zeta w) */
    const double ai[4] = { 0, 1, 0, 0 }, bi[2] = { 0, 1 };
    const double ci[3] = { 9, 4.2, 1 };   /* w = 3, zeta = 0.7 */
    CHECK(fu_linalg_place(2, ai, bi, ci, l) == 0);
    CHECK_CLOSE(l[0], 9, 1e-15, 0);
    CHECK_CLOSE(l[1], 4.2, 1e-15, 0);
}

int main(void)
{
    test_solve();
    test_expm_rotation();
    test_expm_nilpotent();
    test_expm_diagonalisable();
    test_expm_taylor();
    test_zoh();
    test_eig();
    test_poly();
    test_place();
    return check_done();
}
