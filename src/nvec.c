/* Compiled serial vector arithmetic (see furuta/nvec.h).
 *
 * Each operation reproduces the arithmetic of SUNDIALS' serial vector, not
 * just its mathematical result: z = a x + b y is x - y, y - x and -y - x
 * for a, b = +-1 (these differ from a (x - y) in the sign of a zero), and
 * otherwise a (x + y) when a == b and a (x - y) when a == -b, as there
 * (every other special case of the serial code, such as y += a x, rounds
 * as a x + b y does, because multiplying by +-1 is exact); sums are taken
 * in index order; the multi-vector operations loop over vectors outside
 * and elements inside, so that aliased arguments read what the serial code
 * reads (a linear combination of 4-element vectors sums each element in a
 * register instead, in the same order, when nothing is aliased). No FMA
 * contraction (the project builds with -ffp-contract=off), which would
 * round differently. */
#include "furuta/nvec.h"

#include <math.h>

#include <nvector/nvector_serial.h>

/* stmt for i = 0..n-1; spelled out for the model's n = 4, where a loop
 * costs more than its body (the vectoriser's alias checks and remainder
 * handling) */
#define EACH(n, stmt) \
    do { \
        if ((n) == 4) { \
            sunindextype i = 0; stmt; i = 1; stmt; i = 2; stmt; i = 3; stmt; \
        } else { \
            for (sunindextype i = 0; i < (n); i++) { stmt; } \
        } \
    } while (0)

/* z = a x + b y (z may be x or y) */
static void linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y,
                       N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype *xd = NV_DATA_S(x);
    const sunrealtype *yd = NV_DATA_S(y);
    sunrealtype *zd = NV_DATA_S(z);
    /* x + y first: CVODE's prediction step is q (q + 1) / 2 of these. The
     * differences are the serial code's: a (x - y) or -(x + y) would give
     * -0 where these give +0. */
    if (a == 1.0 && b == 1.0) {
        EACH(n, zd[i] = xd[i] + yd[i]);
    } else if (a == b) {
        if (a == -1.0)
            EACH(n, zd[i] = -yd[i] - xd[i]);
        else
            EACH(n, zd[i] = a * (xd[i] + yd[i]));
    } else if (a == -b) {
        if (a == 1.0)
            EACH(n, zd[i] = xd[i] - yd[i]);
        else if (a == -1.0)
            EACH(n, zd[i] = yd[i] - xd[i]);
        else
            EACH(n, zd[i] = a * (xd[i] - yd[i]));
    } else {
        EACH(n, zd[i] = a * xd[i] + b * yd[i]);
    }
}

static void set_const(sunrealtype c, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(z);
    sunrealtype *zd = NV_DATA_S(z);
    EACH(n, zd[i] = c);
}

static void prod(N_Vector x, N_Vector y, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype *xd = NV_DATA_S(x), *yd = NV_DATA_S(y);
    sunrealtype *zd = NV_DATA_S(z);
    EACH(n, zd[i] = xd[i] * yd[i]);
}

static void divide(N_Vector x, N_Vector y, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype *xd = NV_DATA_S(x), *yd = NV_DATA_S(y);
    sunrealtype *zd = NV_DATA_S(z);
    EACH(n, zd[i] = xd[i] / yd[i]);
}

static void scale(sunrealtype c, N_Vector x, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype *xd = NV_DATA_S(x);
    sunrealtype *zd = NV_DATA_S(z);
    EACH(n, zd[i] = c * xd[i]);
}

static void absolute(N_Vector x, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype *xd = NV_DATA_S(x);
    sunrealtype *zd = NV_DATA_S(z);
    EACH(n, zd[i] = fabs(xd[i]));
}

static void inverse(N_Vector x, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype *xd = NV_DATA_S(x);
    sunrealtype *zd = NV_DATA_S(z);
    EACH(n, zd[i] = 1.0 / xd[i]);
}

static void add_const(N_Vector x, sunrealtype b, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype *xd = NV_DATA_S(x);
    sunrealtype *zd = NV_DATA_S(z);
    EACH(n, zd[i] = xd[i] + b);
}

static sunrealtype max_norm(N_Vector x)
{
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype *xd = NV_DATA_S(x);
    sunrealtype max = 0.0;
    for (sunindextype i = 0; i < n; i++)
        if (fabs(xd[i]) > max)
            max = fabs(xd[i]);
    return max;
}

static sunrealtype wsqr_sum(N_Vector x, N_Vector w)
{
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype *xd = NV_DATA_S(x), *wd = NV_DATA_S(w);
    sunrealtype sum = 0.0;
    for (sunindextype i = 0; i < n; i++) {
        const sunrealtype p = xd[i] * wd[i];
        sum += p * p;
    }
    return sum;
}

static sunrealtype wrms_norm(N_Vector x, N_Vector w)
{
    return sqrt(wsqr_sum(x, w) / (sunrealtype)NV_LENGTH_S(x));
}

static sunrealtype min_entry(N_Vector x)
{
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype *xd = NV_DATA_S(x);
    sunrealtype min = xd[0];
    for (sunindextype i = 1; i < n; i++)
        if (xd[i] < min)
            min = xd[i];
    return min;
}

static void compare(sunrealtype c, N_Vector x, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype *xd = NV_DATA_S(x);
    sunrealtype *zd = NV_DATA_S(z);
    EACH(n, zd[i] = fabs(xd[i]) >= c ? 1.0 : 0.0);
}

/* z = 1/x where x != 0 (z untouched elsewhere); false if some x is 0 */
static sunbooleantype inv_test(N_Vector x, N_Vector z)
{
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype *xd = NV_DATA_S(x);
    sunrealtype *zd = NV_DATA_S(z);
    sunbooleantype no_zero = SUNTRUE;
    for (sunindextype i = 0; i < n; i++) {
        if (xd[i] == 0.0)
            no_zero = SUNFALSE;
        else
            zd[i] = 1.0 / xd[i];
    }
    return no_zero;
}

/* linear_combination for n = 4, nvec <= 16: each element summed in a
 * register, in the same order as the serial code's passes over z.
 * Returns 1 when done; 0, having written nothing, when some X[k], k >= 1,
 * is z (the serial passes read it half updated; the caller does too). */
static int by_element(int nvec, const sunrealtype *c, N_Vector *X,
                      sunrealtype *zd)
{
    const sunrealtype *xd[16];
    for (int k = 0; k < nvec; k++) {
        xd[k] = NV_DATA_S(X[k]);
        if (k > 0 && xd[k] == zd)
            return 0;
    }
    sunrealtype acc[4];
    for (int i = 0; i < 4; i++)
        acc[i] = xd[0] == zd && c[0] == 1.0 ? zd[i] : c[0] * xd[0][i];
    for (int k = 1; k < nvec; k++)
        for (int i = 0; i < 4; i++)
            acc[i] += c[k] * xd[k][i];
    for (int i = 0; i < 4; i++)
        zd[i] = acc[i];
    return 1;
}

/* z = sum c[i] X[i]: CVODE's interpolation (CVodeGetDky) and corrector */
static int linear_combination(int nvec, sunrealtype *c, N_Vector *X, N_Vector z)
{
    if (nvec < 1)
        return -1;
    if (nvec == 1) {
        scale(c[0], X[0], z);
        return 0;
    }
    if (nvec == 2) {
        linear_sum(c[0], X[0], c[1], X[1], z);
        return 0;
    }
    const sunindextype n = NV_LENGTH_S(z);
    sunrealtype *zd = NV_DATA_S(z);
    if (n == 4 && nvec <= 16 && by_element(nvec, c, X, zd))
        return 0;
    if (X[0] == z) {
        if (c[0] != 1.0)
            EACH(n, zd[i] *= c[0]);
    } else {
        const sunrealtype *xd = NV_DATA_S(X[0]);
        EACH(n, zd[i] = c[0] * xd[i]);
    }
    for (int k = 1; k < nvec; k++) {
        const sunrealtype *xd = NV_DATA_S(X[k]);
        EACH(n, zd[i] += c[k] * xd[i]);
    }
    return 0;
}

/* Z[i] = a[i] x + Y[i] */
static int scale_add_multi(int nvec, sunrealtype *a, N_Vector x, N_Vector *Y,
                           N_Vector *Z)
{
    if (nvec < 1)
        return -1;
    if (nvec == 1) {
        linear_sum(a[0], x, 1.0, Y[0], Z[0]);
        return 0;
    }
    const sunindextype n = NV_LENGTH_S(x);
    const sunrealtype *xd = NV_DATA_S(x);
    for (int k = 0; k < nvec; k++) {
        const sunrealtype *yd = NV_DATA_S(Y[k]);
        sunrealtype *zd = NV_DATA_S(Z[k]);
        EACH(n, zd[i] = a[k] * xd[i] + yd[i]);
    }
    return 0;
}

static int linear_sum_array(int nvec, sunrealtype a, N_Vector *X, sunrealtype b,
                            N_Vector *Y, N_Vector *Z)
{
    if (nvec < 1)
        return -1;
    for (int i = 0; i < nvec; i++)
        linear_sum(a, X[i], b, Y[i], Z[i]);
    return 0;
}

/* Z[i] = c[i] X[i]: CVODE's rescaling of its history after a change of h */
static int scale_array(int nvec, sunrealtype *c, N_Vector *X, N_Vector *Z)
{
    if (nvec < 1)
        return -1;
    for (int i = 0; i < nvec; i++)
        scale(c[i], X[i], Z[i]);
    return 0;
}

static int const_array(int nvec, sunrealtype c, N_Vector *Z)
{
    if (nvec < 1)
        return -1;
    for (int i = 0; i < nvec; i++)
        set_const(c, Z[i]);
    return 0;
}

static int wrms_norm_array(int nvec, N_Vector *X, N_Vector *W, sunrealtype *nrm)
{
    if (nvec < 1)
        return -1;
    for (int i = 0; i < nvec; i++)
        nrm[i] = wrms_norm(X[i], W[i]);
    return 0;
}

int fu_nvec_tune(N_Vector v)
{
    if (v == NULL || v->ops == NULL || v->ops->nvgetvectorid == NULL
        || N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL)
        return -1;
    N_Vector_Ops ops = v->ops;
    ops->nvlinearsum = linear_sum;
    ops->nvconst = set_const;
    ops->nvprod = prod;
    ops->nvdiv = divide;
    ops->nvscale = scale;
    ops->nvabs = absolute;
    ops->nvinv = inverse;
    ops->nvaddconst = add_const;
    ops->nvmaxnorm = max_norm;
    ops->nvwrmsnorm = wrms_norm;
    ops->nvmin = min_entry;
    ops->nvcompare = compare;
    ops->nvinvtest = inv_test;
    ops->nvlinearcombination = linear_combination;
    ops->nvscaleaddmulti = scale_add_multi;
    ops->nvlinearsumvectorarray = linear_sum_array;
    ops->nvscalevectorarray = scale_array;
    ops->nvconstvectorarray = const_array;
    ops->nvwrmsnormvectorarray = wrms_norm_array;
    ops->nvwsqrsumlocal = wsqr_sum;
    ops->nvmaxnormlocal = max_norm;
    ops->nvminlocal = min_entry;
    ops->nvinvtestlocal = inv_test;
    return 0;
}
