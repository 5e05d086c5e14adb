/* The compiled vector arithmetic (furuta/nvec.h) against SUNDIALS' own
 * serial operations, bit for bit: for every replaced operation, lengths 1
 * to 9, scalars that hit each special case of the serial code (+-1, 0,
 * a == b, a == -b) and random ones, every aliasing pattern CVODE uses (z is
 * x, z is y, X[0] is z, Y is Z), on random data spread over 600 binades
 * with zeros of both signs, subnormals and exact small integers. The plain
 * vectors run SUNDIALS' code (fused operations enabled, as the driver
 * had them before), the tuned ones this module's; both start from the same
 * bits and must end with the same bits. Also: clones inherit the tuning,
 * and a non-serial vector is refused. */
#include "check.h"
#include "rng.h"

#include <stdint.h>
#include <string.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_version.h>

#include "furuta/nvec.h"

#if SUNDIALS_VERSION_MAJOR >= 7
#define COMM_NULL SUN_COMM_NULL
#else
#define COMM_NULL NULL
#endif

enum { NV = 9, MAXLEN = 9, TRIALS = 400 };

static uint64_t rng_state = 0x9e3779b97f4a7c15u;

static uint64_t next(void)
{
    return rng_splitmix64(&rng_state);
}

static double uniform(void)
{
    return rng_unit(next());
}

static double value(void)
{
    switch (next() % 16) {
    case 0: return 0.0;
    case 1: return -0.0;
    case 2: return 4.9e-324 * (double)(next() % 1000);
    case 3: return (double)(int)(next() % 21) - 10.0;
    default: {
        const double mag = ldexp(1.0 + uniform(), (int)(next() % 600) - 300);
        return next() & 1 ? -mag : mag;
    }
    }
}

static double scalar(void)
{
    static const double special[] = {1.0, -1.0, 0.0, 2.0, -0.5, 3.0};
    return next() % 3 ? special[next() % 6] : value();
}

/* the two sets of vectors: [0] SUNDIALS' operations, [1] ours */
static N_Vector vec[2][NV];

static void fill(sunindextype n)
{
    for (int k = 0; k < NV; k++) {
        NV_LENGTH_S(vec[0][k]) = n;
        NV_LENGTH_S(vec[1][k]) = n;
        for (sunindextype i = 0; i < MAXLEN; i++) {
            const double x = value();
            NV_Ith_S(vec[0][k], i) = x;
            NV_Ith_S(vec[1][k], i) = x;
        }
    }
}

static int same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0 || (isnan(a) && isnan(b));
}

static int failures_at_op;

static void compare_vectors(const char *op, sunindextype n)
{
    for (int k = 0; k < NV; k++)
        for (sunindextype i = 0; i < MAXLEN; i++) {
            const double a = NV_Ith_S(vec[0][k], i);
            const double b = NV_Ith_S(vec[1][k], i);
            if (!same_bits(a, b) && failures_at_op++ < 20) {
                fprintf(stderr, "%s (n = %ld): vector %d [%ld]: sundials "
                        "%a, ours %a\n", op, (long)n, k, (long)i, a, b);
                check_failures++;
            }
        }
}

static void compare_scalars(const char *op, double a, double b)
{
    if (!same_bits(a, b) && failures_at_op++ < 20) {
        fprintf(stderr, "%s: sundials %a, ours %a\n", op, a, b);
        check_failures++;
    }
}

/* picks vector indices for (x, y, z) in one of the aliasing patterns */
static void pick3(int *x, int *y, int *z)
{
    *x = 0;
    *y = 1;
    *z = 2;
    switch (next() % 5) {
    case 1: *z = 0; break;            /* z is x */
    case 2: *z = 1; break;            /* z is y */
    case 3: *y = 0; *z = 0; break;    /* all the same */
    case 4: *y = 0; break;            /* x is y */
    default: break;
    }
}

static void test_binary_ops(sunindextype n)
{
    int x, y, z;
    double a = scalar(), b = scalar();
    if (next() % 4 == 0)
        b = a;
    else if (next() % 4 == 0)
        b = -a;

    pick3(&x, &y, &z);
    for (int s = 0; s < 2; s++)
        N_VLinearSum(a, vec[s][x], b, vec[s][y], vec[s][z]);
    compare_vectors("N_VLinearSum", n);

    for (int s = 0; s < 2; s++)
        N_VProd(vec[s][x], vec[s][y], vec[s][z]);
    compare_vectors("N_VProd", n);

    for (int s = 0; s < 2; s++)
        N_VDiv(vec[s][x], vec[s][y], vec[s][z]);
    compare_vectors("N_VDiv", n);

    pick3(&x, &y, &z);
    for (int s = 0; s < 2; s++)
        N_VScale(a, vec[s][x], vec[s][z]);
    compare_vectors("N_VScale", n);

    for (int s = 0; s < 2; s++)
        N_VAbs(vec[s][x], vec[s][z]);
    compare_vectors("N_VAbs", n);

    for (int s = 0; s < 2; s++)
        N_VInv(vec[s][y], vec[s][z]);
    compare_vectors("N_VInv", n);

    for (int s = 0; s < 2; s++)
        N_VAddConst(vec[s][x], b, vec[s][z]);
    compare_vectors("N_VAddConst", n);

    for (int s = 0; s < 2; s++)
        N_VCompare(fabs(a), vec[s][x], vec[s][z]);
    compare_vectors("N_VCompare", n);

    sunbooleantype ok[2];
    for (int s = 0; s < 2; s++)
        ok[s] = N_VInvTest(vec[s][x], vec[s][z]);
    compare_vectors("N_VInvTest", n);
    compare_scalars("N_VInvTest result", ok[0], ok[1]);

    for (int s = 0; s < 2; s++)
        N_VConst(a, vec[s][z]);
    compare_vectors("N_VConst", n);
}

static void test_reductions(void)
{
    double r[2];
    for (int s = 0; s < 2; s++)
        r[s] = N_VMaxNorm(vec[s][0]);
    compare_scalars("N_VMaxNorm", r[0], r[1]);
    for (int s = 0; s < 2; s++)
        r[s] = N_VWrmsNorm(vec[s][0], vec[s][1]);
    compare_scalars("N_VWrmsNorm", r[0], r[1]);
    for (int s = 0; s < 2; s++)
        r[s] = N_VWSqrSumLocal(vec[s][2], vec[s][3]);
    compare_scalars("N_VWSqrSumLocal", r[0], r[1]);
    for (int s = 0; s < 2; s++)
        r[s] = N_VMin(vec[s][1]);
    compare_scalars("N_VMin", r[0], r[1]);
    for (int s = 0; s < 2; s++)
        r[s] = N_VMaxNormLocal(vec[s][3]);
    compare_scalars("N_VMaxNormLocal", r[0], r[1]);
    for (int s = 0; s < 2; s++)
        r[s] = N_VMinLocal(vec[s][4]);
    compare_scalars("N_VMinLocal", r[0], r[1]);
}

static void test_fused_ops(sunindextype n)
{
    const int nvec = 1 + (int)(next() % (NV - 2));
    double c[NV];
    for (int i = 0; i < NV; i++)
        c[i] = scalar();
    const int pattern = (int)(next() % 4);
    if (pattern == 1 && next() % 2)
        c[0] = 1.0;   /* X[0] is z, c[0] == 1: z += ... */

    /* N_VLinearCombination: z = X[NV-1] (distinct), or X[0] */
    for (int s = 0; s < 2; s++) {
        N_Vector X[NV];
        for (int i = 0; i < nvec; i++)
            X[i] = vec[s][i];
        /* z distinct (nvec < NV), X[0], or (not done by CVODE) X[last] */
        N_Vector z = pattern == 1 ? X[0]
                     : pattern == 3 ? X[nvec - 1] : vec[s][NV - 1];
        CHECK(N_VLinearCombination(nvec, c, X, z) == 0);
    }
    compare_vectors("N_VLinearCombination", n);

    /* N_VScaleAddMulti: Z[i] = c[i] x + Y[i], Z == Y or distinct */
    const int m = 1 + (int)(next() % 2);
    for (int s = 0; s < 2; s++) {
        N_Vector Y[2] = {vec[s][1], vec[s][2]};
        N_Vector Zd[2] = {vec[s][3], vec[s][4]};
        CHECK(N_VScaleAddMulti(m, c, vec[s][0], Y, pattern == 2 ? Zd : Y)
              == 0);
    }
    compare_vectors("N_VScaleAddMulti", n);

    /* the vector-array operations, in place and not */
    const int k = 1 + (int)(next() % 3);
    for (int s = 0; s < 2; s++) {
        N_Vector X[3] = {vec[s][0], vec[s][1], vec[s][2]};
        N_Vector Z[3] = {vec[s][6], vec[s][7], vec[s][8]};
        CHECK(N_VScaleVectorArray(k, c, X, pattern ? X : Z) == 0);
    }
    compare_vectors("N_VScaleVectorArray", n);

    const double a = c[0], b = next() % 2 ? c[1] : (next() % 2 ? a : -a);
    for (int s = 0; s < 2; s++) {
        N_Vector X[3] = {vec[s][0], vec[s][1], vec[s][2]};
        N_Vector Y[3] = {vec[s][3], vec[s][4], vec[s][5]};
        N_Vector Zd[3] = {vec[s][6], vec[s][7], vec[s][8]};
        N_Vector *Z = pattern == 0 ? X : pattern == 1 ? Y : Zd;
        CHECK(N_VLinearSumVectorArray(k, a, X, b, Y, Z) == 0);
    }
    compare_vectors("N_VLinearSumVectorArray", n);

    double nrm[2][3];
    for (int s = 0; s < 2; s++) {
        N_Vector X[3] = {vec[s][0], vec[s][1], vec[s][2]};
        N_Vector W[3] = {vec[s][3], vec[s][4], vec[s][5]};
        CHECK(N_VWrmsNormVectorArray(k, X, W, nrm[s]) == 0);
    }
    for (int i = 0; i < k; i++)
        compare_scalars("N_VWrmsNormVectorArray", nrm[0][i], nrm[1][i]);

    for (int s = 0; s < 2; s++) {
        N_Vector Z[3] = {vec[s][0], vec[s][2], vec[s][4]};
        CHECK(N_VConstVectorArray(k, a, Z) == 0);
    }
    compare_vectors("N_VConstVectorArray", n);
}

int main(void)
{
    SUNContext ctx = NULL;
    if (SUNContext_Create(COMM_NULL, &ctx) != 0) {
        fprintf(stderr, "SUNContext_Create failed\n");
        return 1;
    }
    N_Vector plain = N_VNew_Serial(MAXLEN, ctx);
    N_Vector tuned = N_VNew_Serial(MAXLEN, ctx);
    CHECK(plain != NULL && tuned != NULL);
    CHECK(N_VEnableFusedOps_Serial(plain, SUNTRUE) == 0);
    CHECK(N_VEnableFusedOps_Serial(tuned, SUNTRUE) == 0);
    const struct _generic_N_Vector_Ops saved = *tuned->ops;
    CHECK(fu_nvec_tune(tuned) == 0);
    CHECK(tuned->ops->nvlinearsum != saved.nvlinearsum);
    CHECK(tuned->ops->nvclone == saved.nvclone);    /* SUNDIALS' own */
    CHECK(N_VGetVectorID(tuned) == SUNDIALS_NVEC_SERIAL);

    /* every vector of the tuned set is a clone, as CVODE's are */
    for (int k = 0; k < NV; k++) {
        vec[0][k] = N_VClone(plain);
        vec[1][k] = N_VClone(tuned);
        CHECK(vec[1][k]->ops->nvlinearsum == tuned->ops->nvlinearsum);
        CHECK(vec[1][k]->ops->nvlinearcombination
              == tuned->ops->nvlinearcombination);
        CHECK(vec[0][k]->ops->nvlinearsum == saved.nvlinearsum);
    }

    for (sunindextype n = 1; n <= MAXLEN; n++)
        for (int t = 0; t < TRIALS; t++) {
            fill(n);
            test_binary_ops(n);
            test_reductions();
            test_fused_ops(n);
        }

    /* a vector that is not serial is refused and left alone */
    N_Vector empty = N_VNewEmpty(ctx);
    CHECK(empty != NULL);
    if (empty != NULL) {
        CHECK(fu_nvec_tune(empty) == -1);
        N_VFreeEmpty(empty);
    }
    CHECK(fu_nvec_tune(NULL) == -1);

    for (int k = 0; k < NV; k++) {
        N_VDestroy(vec[0][k]);
        N_VDestroy(vec[1][k]);
    }
    N_VDestroy(plain);
    N_VDestroy(tuned);
    SUNContext_Free(&ctx);
    return check_done();
}
