/* Small dense real linear algebra (see furuta/linalg.h for the contracts).
 *
 * Sizes are at most FU_LINALG_MAX, so every work array lives on the stack
 * and the algorithms are the plain textbook ones: LU with partial pivoting,
 * Higham's scaling and squaring for exp, EISPACK's balanc / hqr for
 * eigenvalues, Ackermann's formula for pole placement. */
#include "furuta/linalg.h"

#include <float.h>
#include <math.h>
#include <string.h>

#define NMAX FU_LINALG_MAX

void fu_linalg_identity(int n, double *a)
{
    for (int i = 0; i < n * n; i++)
        a[i] = 0.0;
    for (int i = 0; i < n; i++)
        a[i * n + i] = 1.0;
}

void fu_linalg_mul(int n, int m, int p, const double *a, const double *b,
                   double *c)
{
    double t[NMAX * NMAX];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < p; j++) {
            double s = 0.0;
            for (int k = 0; k < m; k++)
                s += a[i * m + k] * b[k * p + j];
            t[i * p + j] = s;
        }
    memcpy(c, t, (size_t)(n * p) * sizeof *c);
}

double fu_linalg_norm1(int n, int m, const double *a)
{
    double best = 0.0;
    for (int j = 0; j < m; j++) {
        double s = 0.0;
        for (int i = 0; i < n; i++)
            s += fabs(a[i * m + j]);
        if (s > best || isnan(s))
            best = s;
    }
    return best;
}

static int all_finite(int count, const double *a)
{
    for (int i = 0; i < count; i++)
        if (!isfinite(a[i]))
            return 0;
    return 1;
}

/* In-place LU factorisation P a = L U with partial pivoting; piv[k] is the
 * row swapped with row k at step k. -1 on an exactly zero pivot. */
static int lu_factor(int n, double *a, int *piv)
{
    for (int k = 0; k < n; k++) {
        int p = k;
        for (int i = k + 1; i < n; i++)
            if (fabs(a[i * n + k]) > fabs(a[p * n + k]))
                p = i;
        piv[k] = p;
        if (!(a[p * n + k] != 0.0))
            return -1;
        if (p != k)
            for (int j = 0; j < n; j++) {
                const double t = a[k * n + j];
                a[k * n + j] = a[p * n + j];
                a[p * n + j] = t;
            }
        for (int i = k + 1; i < n; i++) {
            const double f = a[i * n + k] /= a[k * n + k];
            for (int j = k + 1; j < n; j++)
                a[i * n + j] -= f * a[k * n + j];
        }
    }
    return 0;
}

/* Solves with the factors of lu_factor; x (n x nrhs) is overwritten. */
static void lu_solve(int n, const double *lu, const int *piv, int nrhs,
                     double *x)
{
    for (int k = 0; k < n; k++)
        if (piv[k] != k)
            for (int j = 0; j < nrhs; j++) {
                const double t = x[k * nrhs + j];
                x[k * nrhs + j] = x[piv[k] * nrhs + j];
                x[piv[k] * nrhs + j] = t;
            }
    for (int j = 0; j < nrhs; j++) {
        for (int i = 1; i < n; i++)
            for (int k = 0; k < i; k++)
                x[i * nrhs + j] -= lu[i * n + k] * x[k * nrhs + j];
        for (int i = n - 1; i >= 0; i--) {
            for (int k = i + 1; k < n; k++)
                x[i * nrhs + j] -= lu[i * n + k] * x[k * nrhs + j];
            x[i * nrhs + j] /= lu[i * n + i];
        }
    }
}

int fu_linalg_solve(int n, int nrhs, const double *a, const double *b,
                    double *x)
{
    double lu[NMAX * NMAX];
    int piv[NMAX];
    memcpy(lu, a, (size_t)(n * n) * sizeof *lu);
    if (lu_factor(n, lu, piv) != 0)
        return -1;
    memmove(x, b, (size_t)(n * nrhs) * sizeof *x);
    lu_solve(n, lu, piv, nrhs, x);
    return all_finite(n * nrhs, x) ? 0 : -1;
}

int fu_linalg_inverse(int n, const double *a, double *ainv)
{
    double id[NMAX * NMAX];
    fu_linalg_identity(n, id);
    return fu_linalg_solve(n, n, a, id, ainv);
}

double fu_linalg_rcond(int n, const double *a)
{
    double inv[NMAX * NMAX];
    if (!all_finite(n * n, a) || fu_linalg_inverse(n, a, inv) != 0)
        return 0.0;
    const double r = 1.0 / (fu_linalg_norm1(n, n, a)
                            * fu_linalg_norm1(n, n, inv));
    return isfinite(r) ? r : 0.0;
}

/* Parlett-Reinsch balancing (EISPACK balanc without permutations): a
 * diagonal similarity by powers of 2 that makes each row and column of
 * similar norm, so that rounding errors, which are relative to the matrix
 * norm, are smaller (for the eigenvalues, and for exp: fewer squarings).
 * Afterwards a = D^-1 a_old D with D = diag(d). */
static void balance(int n, double *a, double *d)
{
    for (int i = 0; i < n; i++)
        d[i] = 1.0;
    for (int sweep = 0, done = 0; !done && sweep < 100; sweep++) {
        done = 1;
        for (int i = 0; i < n; i++) {
            double c = 0.0, r = 0.0;
            for (int j = 0; j < n; j++)
                if (j != i) {
                    c += fabs(a[j * n + i]);
                    r += fabs(a[i * n + j]);
                }
            if (c == 0.0 || r == 0.0)
                continue;
            const double s = c + r;
            double f = 1.0;
            double g = r / 2.0;
            while (c < g) {
                f *= 2.0;
                c *= 4.0;
            }
            g = r * 2.0;
            while (c > g) {
                f /= 2.0;
                c /= 4.0;
            }
            if ((c + r) / f < 0.95 * s) {
                done = 0;
                for (int j = 0; j < n; j++)
                    a[i * n + j] /= f;
                for (int j = 0; j < n; j++)
                    a[j * n + i] *= f;
                d[i] *= f;
            }
        }
    }
}

/* ---- matrix exponential ------------------------------------------------ */

/* Largest 1-norms for which the [m/m] Pade approximant of degree m =
 * 3, 5, 7, 9, 13 has a backward error below 2^-53 (Higham 2005, Table 2.3). */
static const int pade_degree[] = { 3, 5, 7, 9, 13 };
static const double pade_theta[] = {
    1.495585217958292e-2, 2.539398330063230e-1, 9.504178996162932e-1,
    2.097847961257068e0, 5.371920351148152e0
};

/* Coefficients of the numerator p_m(x) = sum_j c[j] x^j of the [m/m]
 * approximant, c[j] = (2m - j)! m! / ((2m)! j! (m - j)!); the denominator is
 * p_m(-x). */
static void pade_coefficients(int m, double *c)
{
    c[0] = 1.0;
    for (int j = 1; j <= m; j++)
        c[j] = c[j - 1] * (double)(m - j + 1) / ((double)j * (2 * m - j + 1));
}

/* acc += f * x, for n x n matrices. */
static void add_scaled(int n, double *acc, double f, const double *x)
{
    for (int i = 0; i < n * n; i++)
        acc[i] += f * x[i];
}

/* The even and odd parts of the approximant: p_m(a) = v + u, p_m(-a) = v - u,
 * for m <= 9 by explicit even powers (Higham's Algorithm 2.3). */
static void pade_low(int n, int m, const double *a, double *u, double *v)
{
    double c[14], pw[NMAX * NMAX], a2[NMAX * NMAX], uo[NMAX * NMAX];
    pade_coefficients(m, c);
    fu_linalg_mul(n, n, n, a, a, a2);
    fu_linalg_identity(n, pw);            /* a^(2k), k = 0 first */
    memset(uo, 0, (size_t)(n * n) * sizeof *uo);
    memset(v, 0, (size_t)(n * n) * sizeof *v);
    for (int k = 0; 2 * k < m; k++) {
        if (k > 0)
            fu_linalg_mul(n, n, n, pw, a2, pw);
        add_scaled(n, v, c[2 * k], pw);
        add_scaled(n, uo, c[2 * k + 1], pw);
    }
    fu_linalg_mul(n, n, n, a, uo, u);
}

/* The same for m = 13 with six products (Higham's Algorithm 2.3). */
static void pade_13(int n, const double *a, double *u, double *v)
{
    double c[14], a2[NMAX * NMAX], a4[NMAX * NMAX], a6[NMAX * NMAX];
    double t[NMAX * NMAX], w[NMAX * NMAX];
    const int nn = n * n;
    pade_coefficients(13, c);
    fu_linalg_mul(n, n, n, a, a, a2);
    fu_linalg_mul(n, n, n, a2, a2, a4);
    fu_linalg_mul(n, n, n, a4, a2, a6);
    /* u = a [a6 (c13 a6 + c11 a4 + c9 a2) + c7 a6 + c5 a4 + c3 a2 + c1 I] */
    for (int i = 0; i < nn; i++)
        t[i] = c[13] * a6[i] + c[11] * a4[i] + c[9] * a2[i];
    fu_linalg_mul(n, n, n, a6, t, w);
    for (int i = 0; i < nn; i++)
        w[i] += c[7] * a6[i] + c[5] * a4[i] + c[3] * a2[i];
    for (int i = 0; i < n; i++)
        w[i * n + i] += c[1];
    fu_linalg_mul(n, n, n, a, w, u);
    /* v = a6 (c12 a6 + c10 a4 + c8 a2) + c6 a6 + c4 a4 + c2 a2 + c0 I */
    for (int i = 0; i < nn; i++)
        t[i] = c[12] * a6[i] + c[10] * a4[i] + c[8] * a2[i];
    fu_linalg_mul(n, n, n, a6, t, v);
    for (int i = 0; i < nn; i++)
        v[i] += c[6] * a6[i] + c[4] * a4[i] + c[2] * a2[i];
    for (int i = 0; i < n; i++)
        v[i * n + i] += c[0];
}

int fu_linalg_expm(int n, const double *a, double *e)
{
    const int nn = n * n;
    if (!all_finite(nn, a))
        return -1;
    double ab[NMAX * NMAX], d[NMAX];
    double as[NMAX * NMAX], u[NMAX * NMAX], v[NMAX * NMAX];
    double num[NMAX * NMAX], den[NMAX * NMAX];
    /* exp(D^-1 a D) = D^-1 exp(a) D: balance when that lowers the norm */
    memcpy(ab, a, (size_t)nn * sizeof *ab);
    balance(n, ab, d);
    double norm = fu_linalg_norm1(n, n, ab);
    if (!(norm < fu_linalg_norm1(n, n, a))) {
        memcpy(ab, a, (size_t)nn * sizeof *ab);
        for (int i = 0; i < n; i++)
            d[i] = 1.0;
        norm = fu_linalg_norm1(n, n, a);
    }
    int s = 0;
    int which = 0;
    while (which < 4 && norm > pade_theta[which])
        which++;
    memcpy(as, ab, (size_t)nn * sizeof *as);
    if (which == 4 && norm > pade_theta[4]) {
        /* the smallest s with |a / 2^s|_1 <= theta_13; ldexp is exact */
        s = (int)ceil(log2(norm / pade_theta[4]));
        while (ldexp(norm, -s) > pade_theta[4])
            s++;
        for (int i = 0; i < nn; i++)
            as[i] = ldexp(ab[i], -s);
    }
    if (pade_degree[which] == 13)
        pade_13(n, as, u, v);
    else
        pade_low(n, pade_degree[which], as, u, v);
    for (int i = 0; i < nn; i++) {
        num[i] = v[i] + u[i];
        den[i] = v[i] - u[i];
    }
    if (fu_linalg_solve(n, n, den, num, e) != 0)
        return -1;
    for (int k = 0; k < s; k++)
        fu_linalg_mul(n, n, n, e, e, e);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            e[i * n + j] *= d[i] / d[j];
    return all_finite(nn, e) ? 0 : -1;
}

int fu_linalg_zoh(int n, int m, const double *a, const double *b, double h,
                  double *phi, double *gamma)
{
    const int q = n + m;
    double big[NMAX * NMAX], e[NMAX * NMAX];
    if (q > NMAX)
        return -1;
    memset(big, 0, (size_t)(q * q) * sizeof *big);
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            big[i * q + j] = a[i * n + j] * h;
        for (int j = 0; j < m; j++)
            big[i * q + n + j] = b[i * m + j] * h;
    }
    if (fu_linalg_expm(q, big, e) != 0)
        return -1;
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            phi[i * n + j] = e[i * q + j];
        for (int j = 0; j < m; j++)
            gamma[i * m + j] = e[i * q + n + j];
    }
    return 0;
}

/* ---- eigenvalues --------------------------------------------------------- */

/* Householder reduction to upper Hessenberg form, a similarity (EISPACK
 * orthes). Entries below the subdiagonal are set to exactly zero. */
static void hessenberg(int n, double *a)
{
    for (int k = 0; k + 2 < n; k++) {
        double v[NMAX];
        const int len = n - k - 1;
        double scale = 0.0;
        for (int i = 0; i < len; i++)
            scale = fmax(scale, fabs(a[(k + 1 + i) * n + k]));
        if (scale == 0.0)
            continue;
        double ss = 0.0;
        for (int i = 0; i < len; i++) {
            v[i] = a[(k + 1 + i) * n + k] / scale;
            ss += v[i] * v[i];
        }
        const double alpha = copysign(sqrt(ss), v[0]);
        v[0] += alpha;
        const double beta = 1.0 / (alpha * v[0]);   /* 2 / (v^T v) */
        /* from the left, on rows k+1..n-1 */
        for (int j = k; j < n; j++) {
            double w = 0.0;
            for (int i = 0; i < len; i++)
                w += v[i] * a[(k + 1 + i) * n + j];
            w *= beta;
            for (int i = 0; i < len; i++)
                a[(k + 1 + i) * n + j] -= w * v[i];
        }
        /* from the right, on columns k+1..n-1 */
        for (int i = 0; i < n; i++) {
            double w = 0.0;
            for (int j = 0; j < len; j++)
                w += a[i * n + k + 1 + j] * v[j];
            w *= beta;
            for (int j = 0; j < len; j++)
                a[i * n + k + 1 + j] -= w * v[j];
        }
        a[(k + 1) * n + k] = -alpha * scale;
        for (int i = k + 2; i < n; i++)
            a[i * n + k] = 0.0;
    }
}

/* The eigenvalues of the upper Hessenberg h (destroyed) by the shifted QR
 * algorithm with Francis double shifts: EISPACK hqr as in Numerical
 * Recipes, 1-based through the macro H, with LAPACK's (dlahqr) iteration
 * budget and an exceptional shift every 10 iterations without deflation:
 * a defective or nearly defective eigenvalue (a repeated closed-loop pole)
 * makes the subdiagonal converge only linearly, and may need ~100
 * iterations. -1 when one deflation takes more than MAX_ITS iterations. */
#define MAX_ITS (30 * (n > 10 ? n : 10))
#define H(i, j) h[((i) - 1) * n + ((j) - 1)]
static int hqr(int n, double *h, double *wr, double *wi)
{
    double anorm = 0.0;
    for (int i = 1; i <= n; i++)
        for (int j = (i > 1 ? i - 1 : 1); j <= n; j++)
            anorm += fabs(H(i, j));
    int nn = n;
    double t = 0.0;   /* the accumulated exceptional shifts */
    while (nn >= 1) {
        int its = 0, l;
        do {
            /* look for a negligible subdiagonal element */
            for (l = nn; l >= 2; l--) {
                double s = fabs(H(l - 1, l - 1)) + fabs(H(l, l));
                if (s == 0.0)
                    s = anorm;
                if (fabs(H(l, l - 1)) <= DBL_EPSILON * s) {
                    H(l, l - 1) = 0.0;
                    break;
                }
            }
            if (l < 1)
                l = 1;
            double x = H(nn, nn);
            if (l == nn) {                 /* one root found */
                wr[nn - 1] = x + t;
                wi[nn - 1] = 0.0;
                nn--;
            } else {
                double y = H(nn - 1, nn - 1);
                double w = H(nn, nn - 1) * H(nn - 1, nn);
                if (l == nn - 1) {         /* two roots found */
                    const double p = 0.5 * (y - x);
                    const double q = p * p + w;
                    double z = sqrt(fabs(q));
                    x += t;
                    if (q >= 0.0) {        /* a real pair */
                        z = p + copysign(z, p);
                        wr[nn - 2] = wr[nn - 1] = x + z;
                        if (z != 0.0)
                            wr[nn - 1] = x - w / z;
                        wi[nn - 2] = wi[nn - 1] = 0.0;
                    } else {               /* a complex pair */
                        wr[nn - 2] = wr[nn - 1] = x + p;
                        wi[nn - 2] = z;
                        wi[nn - 1] = -z;
                    }
                    nn -= 2;
                } else {                   /* no roots yet: a QR step */
                    if (its == MAX_ITS)
                        return -1;
                    if (its > 0 && its % 10 == 0) {
                        /* exceptional shift */
                        t += x;
                        for (int i = 1; i <= nn; i++)
                            H(i, i) -= x;
                        const double s = fabs(H(nn, nn - 1))
                                         + fabs(H(nn - 1, nn - 2));
                        y = x = 0.75 * s;
                        w = -0.4375 * s * s;
                    }
                    its++;
                    int m;
                    double p = 0.0, q = 0.0, r = 0.0, z = 0.0;
                    /* two consecutive small subdiagonal elements */
                    for (m = nn - 2; m >= l; m--) {
                        z = H(m, m);
                        r = x - z;
                        double s = y - z;
                        p = (r * s - w) / H(m + 1, m) + H(m, m + 1);
                        q = H(m + 1, m + 1) - z - r - s;
                        r = H(m + 2, m + 1);
                        s = fabs(p) + fabs(q) + fabs(r);
                        p /= s;
                        q /= s;
                        r /= s;
                        if (m == l)
                            break;
                        const double u = fabs(H(m, m - 1))
                                         * (fabs(q) + fabs(r));
                        const double v = fabs(p) * (fabs(H(m - 1, m - 1))
                                         + fabs(z) + fabs(H(m + 1, m + 1)));
                        if (u <= DBL_EPSILON * v)
                            break;
                    }
                    for (int i = m + 2; i <= nn; i++) {
                        H(i, i - 2) = 0.0;
                        if (i != m + 2)
                            H(i, i - 3) = 0.0;
                    }
                    /* the double QR step on rows l..nn, columns m..nn */
                    for (int k = m; k <= nn - 1; k++) {
                        if (k != m) {
                            p = H(k, k - 1);
                            q = H(k + 1, k - 1);
                            r = 0.0;
                            if (k != nn - 1)
                                r = H(k + 2, k - 1);
                            x = fabs(p) + fabs(q) + fabs(r);
                            if (x != 0.0) {
                                p /= x;
                                q /= x;
                                r /= x;
                            }
                        }
                        const double s = copysign(sqrt(p * p + q * q + r * r),
                                                  p);
                        if (s == 0.0)
                            continue;
                        if (k == m) {
                            if (l != m)
                                H(k, k - 1) = -H(k, k - 1);
                        } else {
                            H(k, k - 1) = -s * x;
                        }
                        p += s;
                        x = p / s;
                        y = q / s;
                        z = r / s;
                        q /= p;
                        r /= p;
                        for (int j = k; j <= nn; j++) {       /* rows */
                            p = H(k, j) + q * H(k + 1, j);
                            if (k != nn - 1) {
                                p += r * H(k + 2, j);
                                H(k + 2, j) -= p * z;
                            }
                            H(k + 1, j) -= p * y;
                            H(k, j) -= p * x;
                        }
                        const int imax = nn < k + 3 ? nn : k + 3;
                        for (int i = l; i <= imax; i++) {     /* columns */
                            p = x * H(i, k) + y * H(i, k + 1);
                            if (k != nn - 1) {
                                p += z * H(i, k + 2);
                                H(i, k + 2) -= p * r;
                            }
                            H(i, k + 1) -= p * q;
                            H(i, k) -= p;
                        }
                    }
                }
            }
        } while (l < nn - 1);
    }
    return 0;
}
#undef H

/* Insertion sort: real part ascending, then imaginary part descending. */
static void sort_roots(int n, double *re, double *im)
{
    for (int i = 1; i < n; i++) {
        const double r = re[i], m = im[i];
        int j = i - 1;
        while (j >= 0 && (re[j] > r || (re[j] == r && im[j] < m))) {
            re[j + 1] = re[j];
            im[j + 1] = im[j];
            j--;
        }
        re[j + 1] = r;
        im[j + 1] = m;
    }
}

int fu_linalg_eig(int n, const double *a, double *re, double *im)
{
    double h[NMAX * NMAX];
    if (!all_finite(n * n, a))
        return -1;
    double d[NMAX];
    memcpy(h, a, (size_t)(n * n) * sizeof *h);
    balance(n, h, d);
    hessenberg(n, h);
    if (hqr(n, h, re, im) != 0)
        return -1;
    sort_roots(n, re, im);
    return all_finite(n, re) && all_finite(n, im) ? 0 : -1;
}

/* ---- polynomials ---------------------------------------------------------- */

void fu_linalg_charpoly(int n, const double *a, double *c)
{
    double h[NMAX * NMAX];
    double p[NMAX + 1][NMAX + 1];   /* p[k]: det(s I - h_k), degree k */
    memcpy(h, a, (size_t)(n * n) * sizeof *h);
    hessenberg(n, h);
    memset(p, 0, sizeof p);
    p[0][0] = 1.0;
    for (int k = 1; k <= n; k++) {
        /* (s - h_kk) p_{k-1} */
        const double hkk = h[(k - 1) * n + (k - 1)];
        for (int j = 0; j <= k; j++)
            p[k][j] = (j > 0 ? p[k - 1][j - 1] : 0.0)
                      - (j < k ? hkk * p[k - 1][j] : 0.0);
        /* - sum_i h_ik (prod_{j=i+1..k} h_{j,j-1}) p_{i-1}, 1-based */
        double prod = 1.0;
        for (int i = k - 1; i >= 1; i--) {
            prod *= h[i * n + (i - 1)];
            const double f = h[(i - 1) * n + (k - 1)] * prod;
            for (int j = 0; j <= i - 1; j++)
                p[k][j] -= f * p[i - 1][j];
        }
    }
    for (int j = 0; j <= n; j++)
        c[j] = p[n][j];
}

/* c (degree deg, deg + 1 entries) *= (s^2 + b1 s + b0) or (s + b0). */
static void poly_mul_quadratic(double *c, int deg, double b1, double b0)
{
    for (int j = deg + 2; j >= 0; j--) {
        const double cj = j <= deg ? c[j] : 0.0;
        const double cj1 = j - 1 >= 0 && j - 1 <= deg ? c[j - 1] : 0.0;
        const double cj2 = j - 2 >= 0 ? c[j - 2] : 0.0;
        c[j] = cj2 + b1 * cj1 + b0 * cj;
    }
}

static void poly_mul_linear(double *c, int deg, double b0)
{
    for (int j = deg + 1; j >= 0; j--) {
        const double cj = j <= deg ? c[j] : 0.0;
        const double cj1 = j - 1 >= 0 ? c[j - 1] : 0.0;
        c[j] = cj1 + b0 * cj;
    }
}

int fu_linalg_poly_from_roots(int n, const double *re, const double *im,
                              double *c)
{
    int used[NMAX] = { 0 };
    int deg = 0;
    c[0] = 1.0;
    for (int k = 0; k < n; k++) {
        if (used[k])
            continue;
        used[k] = 1;
        if (im[k] == 0.0) {
            poly_mul_linear(c, deg, -re[k]);
            deg += 1;
            continue;
        }
        int partner = -1;
        for (int j = k + 1; j < n && partner < 0; j++)
            if (!used[j] && re[j] == re[k] && im[j] == -im[k])
                partner = j;
        if (partner < 0)
            return -1;
        used[partner] = 1;
        poly_mul_quadratic(c, deg, -2.0 * re[k],
                           re[k] * re[k] + im[k] * im[k]);
        deg += 2;
    }
    return 0;
}

/* ---- root matching ---------------------------------------------------------- */

typedef struct match_state {
    int n;
    double err[NMAX][NMAX];   /* err[k][j]: wanted k given got j */
    int perm[NMAX], best_perm[NMAX];
    int used[NMAX];
    double best;
} match_state;

/* Depth-first over the permutations, pruned by the best maximum so far. */
static void match_search(match_state *st, int k, double worst)
{
    if (worst >= st->best)
        return;
    if (k == st->n) {
        st->best = worst;
        memcpy(st->best_perm, st->perm, sizeof st->perm);
        return;
    }
    for (int j = 0; j < st->n; j++)
        if (!st->used[j]) {
            st->used[j] = 1;
            st->perm[k] = j;
            match_search(st, k + 1, fmax(worst, st->err[k][j]));
            st->used[j] = 0;
        }
}

double fu_linalg_match_roots(int n, const double *wre, const double *wim,
                             const double *gre, const double *gim, int *perm)
{
    match_state st;
    memset(&st, 0, sizeof st);
    st.n = n;
    for (int k = 0; k < n; k++) {
        const double mag = hypot(wre[k], wim[k]);
        for (int j = 0; j < n; j++) {
            double e = hypot(gre[j] - wre[k], gim[j] - wim[k]);
            if (mag > 0.0)
                e /= mag;
            st.err[k][j] = isnan(e) ? INFINITY : e;
        }
    }
    st.best = INFINITY;
    for (int k = 0; k < n; k++)
        st.best_perm[k] = k;   /* when every error is infinite */
    match_search(&st, 0, 0.0);
    if (st.best == INFINITY) {
        /* every pairing has an infinite error: keep the identity */
        for (int k = 0; k < n; k++)
            st.best_perm[k] = k;
    }
    if (perm != NULL)
        memcpy(perm, st.best_perm, (size_t)n * sizeof *perm);
    return st.best;
}

/* ---- pole placement -------------------------------------------------------- */

int fu_linalg_place(int n, const double *a, const double *b, const double *c,
                    double *l)
{
    double ctrb[NMAX * NMAX], inv[NMAX * NMAX], col[NMAX], ab[NMAX * NMAX];
    double d[NMAX];
    /* The nominal size of column j of C is |b| rho^j, rho the norm of the
     * balanced a (the system's rate): C is judged with its columns scaled
     * by those sizes, so that a column that is small only by cancellation
     * (an uncontrollable mode) shows, while a pair that is merely badly
     * scaled does not. (Scaling columns by their own size would hide the
     * former; LU with partial pivoting is unaffected by either.) */
    if (!all_finite(n * n, a) || !all_finite(n, b))
        return -1;
    memcpy(ab, a, (size_t)(n * n) * sizeof *ab);
    balance(n, ab, d);
    double rho = fu_linalg_norm1(n, n, ab);
    const double bnorm = fu_linalg_norm1(n, 1, b);
    if (!(bnorm > 0.0))
        return -1;
    if (!(rho > 0.0))
        rho = 1.0;
    memcpy(col, b, (size_t)n * sizeof *col);
    double nominal = bnorm;
    for (int j = 0; j < n; j++) {
        if (j > 0) {
            fu_linalg_mul(n, n, 1, a, col, col);
            nominal *= rho;
        }
        if (!isfinite(nominal) || nominal == 0.0)
            return -1;
        for (int i = 0; i < n; i++)
            ctrb[i * n + j] = col[i] / nominal;
    }
    if (fu_linalg_inverse(n, ctrb, inv) != 0)
        return -1;
    const double rc = 1.0 / (fu_linalg_norm1(n, n, ctrb)
                             * fu_linalg_norm1(n, n, inv));
    if (!(rc >= n * DBL_EPSILON))
        return -1;
    /* y = e_n^T C^-1 = (last row of the scaled inverse) / nominal_(n-1) */
    double y[NMAX];
    for (int j = 0; j < n; j++)
        y[j] = inv[(n - 1) * n + j] / nominal;
    /* l = y p(a) = sum_k c[k] y a^k, with c[n] = 1 */
    for (int j = 0; j < n; j++)
        l[j] = c[0] * y[j];
    for (int k = 1; k <= n; k++) {
        fu_linalg_mul(1, n, n, y, a, y);
        const double ck = k == n ? 1.0 : c[k];
        for (int j = 0; j < n; j++)
            l[j] += ck * y[j];
    }
    return all_finite(n, l) ? 0 : -1;
}
