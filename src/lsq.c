/* Householder least squares and the Jacobi SVD of its R factor (see
 * furuta/lsq.h). */
#include "furuta/lsq.h"

#include <float.h>
#include <math.h>
#include <string.h>

/* The 2-norm of x[0..n-1], scaled so that squares neither overflow nor
 * underflow. */
static double norm2(int n, const double *x)
{
    double big = 0.0;
    for (int i = 0; i < n; i++)
        big = fmax(big, fabs(x[i]));
    if (big == 0.0 || !isfinite(big))
        return big;
    double sum = 0.0;
    for (int i = 0; i < n; i++) {
        const double q = x[i] / big;
        sum += q * q;
    }
    return big * sqrt(sum);
}

/* Applies the reflection I - v v^T / (v^T v) * 2, v of length len, to x. */
static void reflect(int len, const double *v, double vtv, double *x)
{
    double dot = 0.0;
    for (int i = 0; i < len; i++)
        dot += v[i] * x[i];
    const double f = 2.0 * dot / vtv;
    for (int i = 0; i < len; i++)
        x[i] -= f * v[i];
}

void fu_lsq_qr(int m, int n, double *a, double *y, double *r)
{
    for (int j = 0; j < n; j++) {
        double *col = a + (long)j * m + j;   /* a[j.., j] */
        const int len = m - j;
        const double nx = norm2(len, col);
        if (nx > 0.0) {
            /* v = x - beta e1 with beta = -sign(x0) |x|: no cancellation */
            const double beta = col[0] > 0.0 ? -nx : nx;
            /* v^T v = |x|^2 - 2 beta x0 + beta^2 = 2 |x| (|x| + |x0|) */
            const double vv = 2.0 * nx * (nx + fabs(col[0]));
            col[0] -= beta;
            for (int k = j + 1; k < n; k++)
                reflect(len, col, vv, a + (long)k * m + j);
            reflect(len, col, vv, y + j);
            col[0] = beta;   /* R[j][j]; the reflector is no longer needed */
        }
    }
    for (int i = 0; i < n; i++)
        for (int k = 0; k < n; k++)
            r[i * n + k] = k >= i ? a[(long)k * m + i] : 0.0;
}

int fu_lsq_solve_r(int n, const double *r, const double *qty, double *x)
{
    for (int i = n - 1; i >= 0; i--) {
        double s = qty[i];
        for (int k = i + 1; k < n; k++)
            s -= r[i * n + k] * x[k];
        if (r[i * n + i] == 0.0)
            return -1;
        x[i] = s / r[i * n + i];
        if (!isfinite(x[i]))
            return -1;
    }
    return 0;
}

int fu_lsq_solve_rtr(int n, const double *r, const double *b, double *x)
{
    double w[FU_LSQ_MAX];
    for (int i = 0; i < n; i++) {
        double s = b[i];
        for (int k = 0; k < i; k++)
            s -= r[k * n + i] * w[k];
        if (r[i * n + i] == 0.0)
            return -1;
        w[i] = s / r[i * n + i];
    }
    return fu_lsq_solve_r(n, r, w, x);
}

int fu_lsq_inverse_diag(int n, const double *r, double *d)
{
    /* column k of R^-1 solves R z = e_k; z is zero below k */
    double inv[FU_LSQ_MAX * FU_LSQ_MAX] = { 0 };
    for (int k = 0; k < n; k++) {
        for (int i = k; i >= 0; i--) {
            double s = i == k ? 1.0 : 0.0;
            for (int j = i + 1; j <= k; j++)
                s -= r[i * n + j] * inv[j * n + k];
            if (r[i * n + i] == 0.0)
                return -1;
            inv[i * n + k] = s / r[i * n + i];
        }
    }
    for (int i = 0; i < n; i++) {
        d[i] = 0.0;
        for (int k = i; k < n; k++)
            d[i] += inv[i * n + k] * inv[i * n + k];
        if (!isfinite(d[i]))
            return -1;
    }
    return 0;
}

int fu_lsq_svd(int n, const double *r, double *s, double *v)
{
    double w[FU_LSQ_MAX * FU_LSQ_MAX];   /* row-major; columns rotated */
    memcpy(w, r, sizeof(double) * (size_t)(n * n));
    for (int i = 0; i < n * n; i++)
        if (!isfinite(w[i]))
            return -1;
    for (int i = 0; i < n; i++)
        for (int k = 0; k < n; k++)
            v[i * n + k] = i == k;
    int converged = 0;
    for (int sweep = 0; sweep < 60 && !converged; sweep++) {
        converged = 1;
        for (int p = 0; p < n - 1; p++) {
            for (int q = p + 1; q < n; q++) {
                double app = 0.0, aqq = 0.0, apq = 0.0;
                for (int i = 0; i < n; i++) {
                    app += w[i * n + p] * w[i * n + p];
                    aqq += w[i * n + q] * w[i * n + q];
                    apq += w[i * n + p] * w[i * n + q];
                }
                if (fabs(apq) <= DBL_EPSILON * sqrt(app * aqq) || apq == 0.0)
                    continue;
                converged = 0;
                /* the rotation that makes columns p and q orthogonal
                 * (Rutishauser's formulas, the smaller angle) */
                const double zeta = (aqq - app) / (2.0 * apq);
                const double t = (zeta >= 0 ? 1.0 : -1.0)
                                 / (fabs(zeta) + sqrt(1.0 + zeta * zeta));
                const double c = 1.0 / sqrt(1.0 + t * t), sn = c * t;
                for (int i = 0; i < n; i++) {
                    const double wp = w[i * n + p], wq = w[i * n + q];
                    w[i * n + p] = c * wp - sn * wq;
                    w[i * n + q] = sn * wp + c * wq;
                    const double vp = v[i * n + p], vq = v[i * n + q];
                    v[i * n + p] = c * vp - sn * vq;
                    v[i * n + q] = sn * vp + c * vq;
                }
            }
        }
    }
    if (!converged)
        return -1;
    double col[FU_LSQ_MAX];
    for (int k = 0; k < n; k++) {
        for (int i = 0; i < n; i++)
            col[i] = w[i * n + k];
        s[k] = norm2(n, col);
    }
    /* sort descending, carrying the columns of v (selection sort: n <= 8) */
    for (int k = 0; k < n; k++) {
        int best = k;
        for (int j = k + 1; j < n; j++)
            if (s[j] > s[best])
                best = j;
        if (best == k)
            continue;
        const double ts = s[k];
        s[k] = s[best];
        s[best] = ts;
        for (int i = 0; i < n; i++) {
            const double tv = v[i * n + k];
            v[i * n + k] = v[i * n + best];
            v[i * n + best] = tv;
        }
    }
    return 0;
}
