/* Unit tests of furuta/lsq.h: Householder least squares against exact
 * solutions and against the normal equations solved in long double, the
 * R factor (R^T R = A^T A, |R^T Q^T y| = |A^T y|), the diagonal of
 * (R^T R)^-1 against an explicit inverse, and the Jacobi SVD against
 * matrices with known singular values, including singular ones. */
#include "check.h"
#include "furuta/lsq.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* A small deterministic generator (the tests must not depend on rand()). */
static uint64_t rng_state = 0x9e3779b97f4a7c15u;

static double uniform(void)
{
    rng_state = rng_state * 6364136223846793005u + 1442695040888963407u;
    return (double)(rng_state >> 11) * 0x1.0p-53 * 2.0 - 1.0;
}

enum { M = 200, N = 6 };

/* y = A x exactly solvable: the solution is recovered to rounding, the
 * residual part of Q^T y is 0. */
static void test_exact(void)
{
    double a[M * N], a0[M * N], y[M], x[N], want[N], r[N * N];
    for (int trial = 0; trial < 20; trial++) {
        for (int j = 0; j < N; j++)
            want[j] = uniform() * 10.0;
        for (int i = 0; i < M; i++) {
            y[i] = 0.0;
            for (int j = 0; j < N; j++) {
                /* columns of very different scales */
                a0[j * M + i] = uniform() * pow(10.0, j - 3);
                y[i] += a0[j * M + i] * want[j];
            }
        }
        memcpy(a, a0, sizeof a);
        fu_lsq_qr(M, N, a, y, r);
        CHECK(fu_lsq_solve_r(N, r, y, x) == 0);
        /* the columns' scales span 1e5: so may the errors, relative to
         * the column (a backward-stable solve, not a scaling-invariant
         * one) */
        for (int j = 0; j < N; j++)
            CHECK_CLOSE(x[j], want[j], 1e-9, 1e-12);
        double tail = 0.0, head = 0.0;
        for (int i = N; i < M; i++)
            tail += y[i] * y[i];
        for (int i = 0; i < N; i++)
            head += y[i] * y[i];
        CHECK(sqrt(tail) <= 1e-12 * sqrt(head));
        /* R is upper triangular, and R^T R = A^T A */
        for (int i = 0; i < N; i++)
            for (int k = 0; k < i; k++)
                CHECK(r[i * N + k] == 0.0);
        double colnorm[N];
        for (int p = 0; p < N; p++) {
            colnorm[p] = 0.0;
            for (int i = 0; i < M; i++)
                colnorm[p] += a0[p * M + i] * a0[p * M + i];
            colnorm[p] = sqrt(colnorm[p]);
        }
        for (int p = 0; p < N; p++) {
            for (int q = 0; q < N; q++) {
                long double ata = 0.0L, rtr = 0.0L;
                for (int i = 0; i < M; i++)
                    ata += (long double)a0[p * M + i] * a0[q * M + i];
                for (int k = 0; k < N; k++)
                    rtr += (long double)r[k * N + p] * r[k * N + q];
                CHECK_CLOSE((double)rtr, (double)ata, 0.0,
                            1e-14 * colnorm[p] * colnorm[q]);
            }
        }
    }
}

/* Gaussian elimination in long double on the normal equations: an
 * independent reference for a well-conditioned problem. */
static void normal_equations(const double *a, const double *y, double *x)
{
    long double g[N][N + 1];
    for (int p = 0; p < N; p++) {
        for (int q = 0; q < N; q++) {
            g[p][q] = 0.0L;
            for (int i = 0; i < M; i++)
                g[p][q] += (long double)a[p * M + i] * a[q * M + i];
        }
        g[p][N] = 0.0L;
        for (int i = 0; i < M; i++)
            g[p][N] += (long double)a[p * M + i] * y[i];
    }
    for (int k = 0; k < N; k++)
        for (int i = k + 1; i < N; i++) {
            const long double f = g[i][k] / g[k][k];
            for (int j = k; j <= N; j++)
                g[i][j] -= f * g[k][j];
        }
    for (int i = N - 1; i >= 0; i--) {
        long double s = g[i][N];
        for (int j = i + 1; j < N; j++)
            s -= g[i][j] * x[j];
        x[i] = (double)(s / g[i][i]);
    }
}

static void test_overdetermined(void)
{
    double a[M * N], a0[M * N], y[M], y0[M], x[N], want[N], r[N * N];
    double d[N];
    for (int trial = 0; trial < 20; trial++) {
        for (int i = 0; i < M * N; i++)
            a0[i] = uniform();
        for (int i = 0; i < M; i++)
            y0[i] = uniform();
        memcpy(a, a0, sizeof a);
        memcpy(y, y0, sizeof y);
        fu_lsq_qr(M, N, a, y, r);
        CHECK(fu_lsq_solve_r(N, r, y, x) == 0);
        normal_equations(a0, y0, want);
        for (int j = 0; j < N; j++)
            CHECK_CLOSE(x[j], want[j], 1e-12, 1e-14);
        /* the residual is orthogonal to every column */
        for (int j = 0; j < N; j++) {
            double dot = 0.0, norm = 0.0;
            for (int i = 0; i < M; i++) {
                double e = y0[i];
                for (int k = 0; k < N; k++)
                    e -= a0[k * M + i] * x[k];
                dot += a0[j * M + i] * e;
                norm += a0[j * M + i] * a0[j * M + i];
            }
            CHECK(fabs(dot) <= 1e-12 * norm);
        }
        /* diag (R^T R)^-1 against an explicit inverse of R by solves */
        CHECK(fu_lsq_inverse_diag(N, r, d) == 0);
        for (int j = 0; j < N; j++) {
            double e[N] = { 0 }, col[N];
            e[j] = 1.0;
            CHECK(fu_lsq_solve_rtr(N, r, e, col) == 0);
            CHECK_CLOSE(d[j], col[j], 1e-12, 0.0);
        }
        /* solve_rtr solves the normal equations */
        double aty[N], z[N];
        for (int j = 0; j < N; j++) {
            aty[j] = 0.0;
            for (int i = 0; i < M; i++)
                aty[j] += a0[j * M + i] * y0[i];
        }
        CHECK(fu_lsq_solve_rtr(N, r, aty, z) == 0);
        for (int j = 0; j < N; j++)
            CHECK_CLOSE(z[j], x[j], 1e-11, 1e-13);
    }
}

/* A zero column gives R[j][j] = 0, and the solve refuses it. */
static void test_zero_column(void)
{
    double a[M * N], y[M], x[N], r[N * N], d[N];
    for (int i = 0; i < M * N; i++)
        a[i] = uniform();
    for (int i = 0; i < M; i++) {
        a[3 * M + i] = 0.0;
        y[i] = uniform();
    }
    fu_lsq_qr(M, N, a, y, r);
    CHECK(r[3 * N + 3] == 0.0);
    CHECK(fu_lsq_solve_r(N, r, y, x) == -1);
    CHECK(fu_lsq_inverse_diag(N, r, d) == -1);
}

/* r = U diag(s) V^T with random orthogonal U, V (products of Givens
 * rotations): the SVD gives s back, sorted, and r v_k = s_k u_k with
 * orthonormal v. */
static void rotate_rows(double *m, int n)
{
    for (int p = 0; p < n; p++)
        for (int q = p + 1; q < n; q++) {
            const double th = 3.0 * uniform(), c = cos(th), s = sin(th);
            for (int k = 0; k < n; k++) {
                const double a = m[p * n + k], b = m[q * n + k];
                m[p * n + k] = c * a - s * b;
                m[q * n + k] = s * a + c * b;
            }
        }
}

static void transpose(double *m, int n)
{
    for (int i = 0; i < n; i++)
        for (int k = i + 1; k < n; k++) {
            const double t = m[i * n + k];
            m[i * n + k] = m[k * n + i];
            m[k * n + i] = t;
        }
}

static void test_svd(void)
{
    const double sets[][N] = {
        { 3, 2, 1, 0.5, 0.25, 0.125 },
        { 1e3, 1, 1e-3, 1e-6, 1e-9, 1e-12 },
        { 1, 1, 1, 1, 1, 1 },
        { 5, 4, 3, 2, 1, 0 },          /* singular */
        { 2, 0, 0, 0, 0, 0 },          /* rank 1 */
    };
    for (size_t t = 0; t < sizeof sets / sizeof sets[0]; t++) {
        double m[N * N] = { 0 }, s[N], v[N * N];
        for (int i = 0; i < N; i++)
            m[i * N + i] = sets[t][i];
        rotate_rows(m, N);           /* U diag(s) */
        transpose(m, N);
        rotate_rows(m, N);
        transpose(m, N);             /* U diag(s) V^T */
        CHECK(fu_lsq_svd(N, m, s, v) == 0);
        for (int k = 0; k < N; k++) {
            CHECK_CLOSE(s[k], sets[t][k], 1e-12, 1e-14 * sets[t][0]);
            if (k > 0)
                CHECK(s[k] <= s[k - 1]);
        }
        /* V orthonormal; |m v_k| = s_k */
        for (int p = 0; p < N; p++) {
            for (int q = 0; q < N; q++) {
                double dot = 0.0;
                for (int i = 0; i < N; i++)
                    dot += v[i * N + p] * v[i * N + q];
                CHECK_CLOSE(dot, p == q ? 1.0 : 0.0, 0.0, 1e-14);
            }
            double mv2 = 0.0;
            for (int i = 0; i < N; i++) {
                double mv = 0.0;
                for (int k = 0; k < N; k++)
                    mv += m[i * N + k] * v[k * N + p];
                mv2 += mv * mv;
            }
            CHECK_CLOSE(sqrt(mv2), s[p], 1e-12, 1e-14 * sets[t][0]);
        }
    }
    double bad[N * N] = { 0 }, s[N], v[N * N];
    bad[7] = NAN;
    CHECK(fu_lsq_svd(N, bad, s, v) == -1);
}

int main(void)
{
    test_exact();
    test_overdetermined();
    test_zero_column();
    test_svd();
    return check_done();
}
