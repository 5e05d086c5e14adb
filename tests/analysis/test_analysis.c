/* Unit tests of furuta/analysis.h (MODEL.md eqs. (25)-(41)):
 * - equilibria: the spinning one solves eq. (25) and eq. (24) to rounding;
 * - the closed-form linearisations (31)/(33) against the numerical
 *   Jacobian of eq. (24), for the Lund rig and random valid parameters;
 * - their eigenvalues {0, 0, +-omega} and {0, 0, +-i omega}, omega of the
 *   Lund rig 6.92447 rad/s, and the limit (35);
 * - ZOH Phi, Gamma against their closed forms;
 * - the gains of eqs. (40)/(41) against pole placement on (A, B[:, 0])
 *   (an independent check of the symbolic formulas) and against 50-digit
 *   references (mp_reference.py), closed-loop eigenvalues of A - B L and
 *   Phi - Gamma L at the requested poles;
 * - the report's claim that at H = 1 ms the discrete gains differ from the
 *   continuous ones by less than 1 %: measured for several designs, and
 *   checked against the first-order law found here, max relative
 *   difference ~ H (zeta1 omega1 + zeta2 omega2). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "rng.h"
#include "furuta/analysis.h"
#include "furuta/linalg.h"
#include "furuta/model.h"

static const double pi = 3.14159265358979323846;

/* MODEL.md, Lund rig with g = 9.81 */
static const fu_params lund = { 0.0033472, 0.003885234375, 0.002487890625,
                                0.097624828125, 0.003885234375 };

static uint64_t rng_state = 0x2545F4914F6CDD1Dull;

static double uniform(double lo, double hi)
{
    return lo + (hi - lo) * rng_unit(rng_xorshift64star(&rng_state));
}

/* A random valid parameter set: physical for even i (masses and lengths of
 * a bench-top rig to a large one), lumped with either sign of gamma and
 * alpha beta - gamma^2 down to 1e-3 alpha beta for odd i. */
static fu_params random_params(int i)
{
    fu_params p;
    if (i % 2 == 0) {
        fu_physical ph;
        ph.m_p = uniform(0.001, 0.5);
        ph.l_p = uniform(0.05, 1.0);
        ph.m_a = uniform(0.0, 1.0);
        ph.l_a = uniform(0.05, 1.0);
        ph.M = uniform(0.0, 0.3);
        ph.J = uniform(0.0, 0.01);
        ph.g = 9.81;
        fu_model_lump(&ph, &p);
    } else {
        p.alpha = exp(uniform(log(1e-4), log(10.0)));
        p.beta = exp(uniform(log(1e-4), log(10.0)));
        p.delta = exp(uniform(log(1e-3), log(100.0)));
        const double frac = 1.0 - exp(uniform(log(1e-3), 0.0));
        p.gamma = (uniform(0, 1) < 0.5 ? -1 : 1)
                  * sqrt(frac * p.alpha * p.beta);
        if (p.gamma == 0.0)
            p.gamma = 0.1 * sqrt(p.alpha * p.beta);
        p.beta_s = p.beta;
    }
    CHECK(fu_model_check(&p) == NULL);
    return p;
}

/* k / (alpha beta) = 1 - gamma^2 / (alpha beta) of p. */
static double k_fraction(const fu_params *p)
{
    return 1.0 - p->gamma * p->gamma / (p->alpha * p->beta);
}

/* A random set with k / (alpha beta) >= kmin. Near kmin -> 0 the mass
 * matrix is nearly singular: B ~ 1/k grows, and a closed loop with poles
 * of moderate size is A - B L with |B L| >> |poles|, whose eigenvalues and
 * characteristic polynomial carry rounding errors ~ eps |B L| / |pole|. The
 * Lund rig has k / (alpha beta) = 0.52. */
static fu_params random_params_k(int i, double kmin)
{
    fu_params p;
    do
        p = random_params(i);
    while (k_fraction(&p) < kmin);
    return p;
}

/* ---- equilibria ---- */

static void test_equilibria(void)
{
    fu_equilibrium eq[4];
    const double w0 = fu_analysis_spin_threshold(&lund);
    CHECK_CLOSE(w0, 5.0127, 0, 5e-5);   /* MODEL.md */
    CHECK(fu_analysis_equilibria(&lund, 0.0, eq) == 2);
    CHECK(eq[0].kind == FU_EQ_HANGING && eq[0].theta == pi);
    CHECK(eq[1].kind == FU_EQ_UPRIGHT && eq[1].theta == 0.0);
    CHECK(fu_analysis_equilibria(&lund, 0.999999 * w0, eq) == 2);
    CHECK(fu_analysis_equilibria(&lund, w0, eq) >= 3);
    CHECK_CLOSE(eq[2].theta, pi, 0, 1e-6);
    double worst = 0.0, worst_acc = 0.0;
    for (int i = 0; i < 200; i++) {
        const fu_params p = i == 0 ? lund : random_params(i);
        const double t = fu_analysis_spin_threshold(&p);
        const double w = (i % 2 ? -1 : 1) * t * uniform(1.0001, 10.0);
        const int n = fu_analysis_equilibria(&p, w, eq);
        CHECK(n == 4);
        CHECK(eq[2].kind == FU_EQ_SPINNING && eq[3].kind == FU_EQ_SPINNING);
        CHECK(eq[2].theta > pi / 2 && eq[2].theta < pi);
        CHECK(eq[3].theta == -eq[2].theta);
        for (int k = 0; k < n; k++) {
            CHECK(eq[k].phidot == w);
            /* eq. (25) relative to the size of its terms */
            const double r = fabs(fu_analysis_eq25_residual(&p, w,
                                                            eq[k].theta))
                             / (p.delta + p.beta * w * w);
            worst = fmax(worst, r);
            CHECK(r < 1e-14);
            if (eq[k].kind != FU_EQ_SPINNING) {
                /* theta = 0 or fl(pi): the accelerations are those of
                 * sin(theta) = 0 or 1.2e-16 */
                CHECK(fabs(sin(eq[k].theta)) < DBL_EPSILON);
                continue;
            }
            /* the spinning state is at rest in eq. (24): each acceleration
             * relative to the size of the terms that cancel in it */
            double pdd, tdd;
            fu_model_accel(&p, w, eq[k].theta, 0.0, 0.0, 0.0, &pdd, &tdd);
            const double sn = sin(eq[k].theta);
            const double den = p.alpha * p.beta - p.gamma * p.gamma
                               + (p.beta * p.beta + p.gamma * p.gamma) * sn
                                 * sn;
            const double ab = p.alpha + p.beta * sn * sn;
            const double asn = fabs(sn);
            /* (theta0 itself is rounded, and d/dtheta of the terms is
             * ~ beta phidot^2, not beta cos(theta0) phidot^2) */
            const double phi_terms = fabs(p.gamma) * asn
                * (p.beta * w * w + p.delta) / den;
            const double theta_terms = ab * asn
                * (p.beta * w * w + p.delta) / den;
            const double acc = fmax(fabs(pdd) / fmax(phi_terms, 1e-300),
                                    fabs(tdd) / fmax(theta_terms, 1e-300));
            worst_acc = fmax(worst_acc, acc);
            CHECK(acc < 1e-14);
        }
    }
    printf("equilibria: eq. (25) residual / (delta + beta phidot^2) %.3g, "
           "eq. (24) "
           "accelerations relative to their terms %.3g\n", worst,
           worst_acc);
}

/* ---- linearisation ---- */

/* max |x - y| / max |y| over n entries */
static double normwise(const double *x, const double *y, int n)
{
    double d = 0.0, m = 0.0;
    for (int i = 0; i < n; i++) {
        d = fmax(d, fabs(x[i] - y[i]));
        m = fmax(m, fabs(y[i]));
    }
    return d / m;
}

static double jacobian_error(const fu_params *p, fu_about about)
{
    fu_linear cf, jac;
    double x0[4];
    const double u0[2] = { 0.0, 0.0 };
    fu_analysis_x0(about, x0);
    fu_analysis_linearize(p, about, &cf);
    fu_analysis_jacobian(p, x0, u0, &jac);
    /* f does not depend on phi (cyclic) */
    for (int i = 0; i < 4; i++)
        CHECK(jac.a[i * 4] == 0.0);
    return fmax(normwise(jac.a, cf.a, 16), normwise(jac.b, cf.b, 8));
}

static void test_linearisation(void)
{
    const double lund_up = jacobian_error(&lund, FU_ABOUT_UPRIGHT);
    const double lund_down = jacobian_error(&lund, FU_ABOUT_HANGING);
    double worst = 0.0;
    for (int i = 0; i < 500; i++) {
        const fu_params p = random_params(i);
        worst = fmax(worst, jacobian_error(&p, FU_ABOUT_UPRIGHT));
        worst = fmax(worst, jacobian_error(&p, FU_ABOUT_HANGING));
    }
    printf("linearisation: closed form vs Jacobian, normwise relative: Lund "
           "upright %.3g, hanging %.3g; 500 random sets %.3g\n", lund_up,
           lund_down, worst);
    /* the stated bound (README): 1e-9 relative */
    CHECK(lund_up < 1e-11 && lund_down < 1e-11);
    CHECK(worst < 1e-9);

    /* (31) entries, written out */
    fu_linear lin;
    const double k = lund.alpha * lund.beta - lund.gamma * lund.gamma;
    fu_analysis_linearize(&lund, FU_ABOUT_UPRIGHT, &lin);
    CHECK(lin.a[1] == 1.0 && lin.a[11] == 1.0);
    CHECK_CLOSE(lin.a[6], -lund.delta * lund.gamma / k, 1e-15, 0);
    CHECK_CLOSE(lin.a[14], lund.alpha * lund.delta / k, 1e-15, 0);
    CHECK_CLOSE(lin.b[2], lund.beta / k, 1e-15, 0);
    CHECK_CLOSE(lin.b[3], -lund.gamma / k, 1e-15, 0);
    CHECK_CLOSE(lin.b[6], -lund.gamma / k, 1e-15, 0);
    CHECK_CLOSE(lin.b[7], lund.alpha / k, 1e-15, 0);
    fu_analysis_linearize(&lund, FU_ABOUT_HANGING, &lin);
    CHECK_CLOSE(lin.a[14], -lund.alpha * lund.delta / k, 1e-15, 0);
    CHECK_CLOSE(lin.b[3], lund.gamma / k, 1e-15, 0);
    CHECK_CLOSE(lin.b[6], lund.gamma / k, 1e-15, 0);
}

static void test_eigenvalues(void)
{
    const double w = fu_analysis_omega(&lund);
    CHECK_CLOSE(w, 6.92447, 0, 5e-6);   /* MODEL.md */
    double worst = 0.0;
    for (int i = 0; i < 200; i++) {
        const fu_params p = i == 0 ? lund : random_params(i);
        const double om = fu_analysis_omega(&p);
        for (int about = 0; about < 2; about++) {
            fu_linear lin;
            double re[4], im[4];
            fu_analysis_linearize(&p, (fu_about)about, &lin);
            CHECK(fu_linalg_eig(4, lin.a, re, im) == 0);
            const int up = about == FU_ABOUT_UPRIGHT;
            const double wre[4] = { 0, 0, up ? om : 0, up ? -om : 0 };
            const double wim[4] = { 0, 0, up ? 0 : om, up ? 0 : -om };
            int perm[4];
            fu_linalg_match_roots(4, wre, wim, re, im, perm);
            for (int k = 0; k < 4; k++) {
                const double e = hypot(re[perm[k]] - wre[k],
                                       im[perm[k]] - wim[k]) / om;
                worst = fmax(worst, e);
                CHECK(e < 1e-14);
            }
        }
    }
    printf("eigenvalues of A vs {0, 0, +-omega}, {0, 0, +-i omega}: %.3g "
           "relative to omega\n", worst);
    /* (35): J, m_a -> inf, m_p -> 0 gives sqrt(g / l_p) */
    const fu_physical ph = { 1e-9, 0.4125, 1e6, 0.25, 0.02025, 1e6, 9.81 };
    fu_params p;
    fu_model_lump(&ph, &p);
    CHECK_CLOSE(fu_analysis_omega(&p), sqrt(9.81 / 0.4125), 1e-8, 0);
}

/* ---- ZOH ---- */

/* sum_{k >= k0} sigma^k x^(2k + odd) / (2k + odd)! in long double */
static long double series(long double x, int sigma, int k0, int odd)
{
    long double term = 1.0L, sum = 0.0L;
    /* term_k = sigma^k x^(2k+odd) / (2k+odd)! built from k = 0 */
    if (odd)
        term = x;
    for (int k = 0; k < 80; k++) {
        if (k >= k0)
            sum += term;
        const int n = 2 * k + odd;
        term *= sigma * x * x / ((long double)(n + 1) * (n + 2));
    }
    return sum;
}

static void test_zoh(void)
{
    const double periods[] = { 1e-4, 1e-3, 1e-2, 0.1, 0.5 };
    double worst = 0.0;
    for (int i = 0; i < 40; i++) {
        const fu_params p = i == 0 ? lund : random_params(i);
        for (int about = 0; about < 2; about++)
            for (size_t ih = 0; ih < sizeof periods / sizeof periods[0];
                 ih++) {
                const double h = periods[ih];
                fu_linear lin;
                double phi[16], gam[4], want_phi[16] = { 0 }, want_gam[4];
                fu_analysis_linearize(&p, (fu_about)about, &lin);
                const double a23 = lin.a[6], a43 = lin.a[14];
                const double b2 = lin.b[2], b4 = lin.b[6];
                const int sg = a43 > 0 ? 1 : -1;
                const long double om = sqrtl(fabsl((long double)a43));
                const long double x = om * h;
                if (x > 5.0)
                    continue;   /* the series loses digits beyond */
                if (fu_analysis_zoh(&p, (fu_about)about, h, phi, gam, NULL)
                    != 0) {
                    CHECK(0);
                    continue;
                }
                const long double c0 = series(x, sg, 0, 0);
                const long double c1 = series(x, sg, 1, 0);
                const long double c2 = series(x, sg, 2, 0);
                const long double s0 = series(x, sg, 0, 1);
                const long double s1 = series(x, sg, 1, 1);
                want_phi[0] = 1;
                want_phi[1] = h;
                want_phi[2] = (double)(a23 * c1 / (sg * om * om));
                want_phi[3] = (double)(a23 * s1 / (sg * om * om * om));
                want_phi[5] = 1;
                want_phi[6] = (double)(a23 * s0 / om);
                want_phi[7] = (double)(a23 * c1 / (sg * om * om));
                want_phi[10] = (double)c0;
                want_phi[11] = (double)(s0 / om);
                want_phi[14] = (double)(sg * om * s0);
                want_phi[15] = (double)c0;
                want_gam[0] = (double)(b2 * (long double)h * h / 2
                                       + a23 * b4 * c2 / (om * om * om * om));
                want_gam[1] = (double)(b2 * (long double)h
                                       + a23 * b4 * s1 / (sg * om * om * om));
                want_gam[2] = (double)(b4 * c1 / (sg * om * om));
                want_gam[3] = (double)(b4 * s0 / om);
                for (int k = 0; k < 16; k++) {
                    const double e = fabs(phi[k] - want_phi[k])
                                     / fmax(fabs(want_phi[k]), 1e-300);
                    if (want_phi[k] == 0.0)
                        CHECK(fabs(phi[k]) < 1e-15);
                    else {
                        worst = fmax(worst, e);
                        CHECK(e < 1e-11);
                    }
                }
                for (int k = 0; k < 4; k++) {
                    const double e = fabs(gam[k] - want_gam[k])
                                     / fabs(want_gam[k]);
                    worst = fmax(worst, e);
                    CHECK(e < 1e-11);
                }
            }
    }
    printf("ZOH Phi, Gamma vs closed forms: max entrywise relative error "
           "%.3g\n", worst);
}

/* ---- gains ---- */

typedef struct design_case {
    fu_about about;
    fu_pole_spec ps;
} design_case;

static const design_case designs[] = {
    { FU_ABOUT_UPRIGHT, { 8, 0.7, 12, 0.7 } },
    { FU_ABOUT_UPRIGHT, { 3, 0.7, 5, 0.7 } },
    { FU_ABOUT_UPRIGHT, { 10, 0.5, 20, 0.9 } },
    { FU_ABOUT_UPRIGHT, { 6, 1.5, 15, 0.2 } },    /* a real pair */
    { FU_ABOUT_UPRIGHT, { 7, 1, 9, 1 } },         /* two double roots */
    { FU_ABOUT_HANGING, { 5, 0.5, 9, 0.8 } },
    { FU_ABOUT_HANGING, { 4, 0.3, 6, 0 } },       /* undamped pair */
    { FU_ABOUT_HANGING, { 2, 2, 3, 0.9 } },
};
#define NDESIGNS (int)(sizeof designs / sizeof designs[0])

/* The design dc for the parameter set p: its frequencies scaled by the
 * pendulum's own rate relative to the Lund rig's, so that the closed loop
 * is as well conditioned as it is for the rig (a design at 3 rad/s for a
 * pendulum of 3000 rad/s asks for gains whose rounding alone moves the
 * poles by more than any test tolerance). */
static fu_pole_spec scaled_design(const fu_params *p, const design_case *dc,
                                  double *rate)
{
    const double r = fu_analysis_omega(p) / fu_analysis_omega(&lund);
    fu_pole_spec ps = dc->ps;
    ps.omega1 *= r;
    ps.omega2 *= r;
    if (rate != NULL)
        *rate = r;
    return ps;
}

static int has_repeated_roots(const fu_pole_spec *ps)
{
    return ps->zeta1 == 1.0 || ps->zeta2 == 1.0
           || (ps->omega1 == ps->omega2 && ps->zeta1 == ps->zeta2);
}

/* Worst errors of a group of designs: [0] the Lund rig, [1] random sets. */
typedef struct worst_errors {
    double gain, eig, eig_repeated, poly;
} worst_errors;

static void test_gains_vs_placement(void)
{
    /* bounds: Lund rig, random sets */
    static const worst_errors bound[2] = { { 1e-12, 1e-12, 1e-5, 1e-12 },
                                           { 1e-10, 1e-9, 1e-4, 1e-9 } };
    worst_errors w[2];
    memset(w, 0, sizeof w);
    for (int i = 0; i < 100; i++) {
        const fu_params p = i == 0 ? lund : random_params_k(i, 0.05);
        worst_errors *wi = &w[i > 0];
        const worst_errors *bi = &bound[i > 0];
        for (int k = 0; k < NDESIGNS; k++) {
            fu_design d;
            fu_error err;
            fu_error_clear(&err);
            const fu_pole_spec ps = scaled_design(&p, &designs[k], NULL);
            CHECK(fu_analysis_design(&p, designs[k].about, &ps, 0.0, &d,
                                     &err) == 0);
            if (err.set)
                fprintf(stderr, "%s\n", err.msg);
            wi->gain = fmax(wi->gain, d.placed_rel_diff);
            CHECK(d.placed_rel_diff < bi->gain);
            wi->poly = fmax(wi->poly, d.cl_poly_err);
            CHECK(d.cl_poly_err < bi->poly);
            if (!has_repeated_roots(&designs[k].ps)) {
                wi->eig = fmax(wi->eig, d.cl_err);
                CHECK(d.cl_err < bi->eig);
            } else {
                /* a double root of a non-derogatory matrix moves by
                 * ~ sqrt(eps |A - B L| / |pole|) */
                wi->eig_repeated = fmax(wi->eig_repeated, d.cl_err);
                CHECK(d.cl_err < bi->eig_repeated);
            }
        }
    }
    for (int g = 0; g < 2; g++)
        printf("gains (40)/(41) vs Ackermann, %s: max relative difference "
               "%.3g; eig(A - B L) vs poles %.3g (distinct), %.3g (double "
               "poles); characteristic polynomial %.3g\n",
               g ? "99 random sets" : "Lund rig", w[g].gain, w[g].eig,
               w[g].eig_repeated, w[g].poly);
}

/* The controller's own design (furuta/control.h, what `[input] type =
 * feedback` with poles uses) is the same transcription of (40)/(41). */
static void test_control_design(void)
{
    double worst = 0.0;
    for (int i = 0; i < 100; i++) {
        const fu_params p = i == 0 ? lund : random_params_k(i, 0.05);
        for (int k = 0; k < NDESIGNS; k++) {
            const design_case *dc = &designs[k];
            double la[4], lc[4];
            CHECK(fu_analysis_gains(&p, dc->about, &dc->ps, la, NULL) == 0);
            fu_control_design(&p, dc->about, dc->ps.omega1, dc->ps.zeta1,
                              dc->ps.omega2, dc->ps.zeta2, lc);
            worst = fmax(worst, normwise(lc, la, 4));
        }
    }
    printf("fu_control_design vs fu_analysis_gains: %.3g\n", worst);
    CHECK(worst < 1e-14);
}

/* 50-digit references from mp_reference.py (Lund rig): continuous gains
 * and ZOH gains. */
typedef struct mp_case {
    fu_about about;
    fu_pole_spec ps;
    double h;
    double lc[4], ld[4];
} mp_case;

static const mp_case mp_cases[] = {
    /* generated by tests/analysis/mp_reference.py */
    { FU_ABOUT_UPRIGHT, { 8.0, 0.7, 12.0, 0.7 }, 0.001,
      { -6.4335645044445500784e-1, -1.8764563137963271062e-1, -2.2212444723873509812, -3.6973845906902227451e-1 },
      { -6.3440946104604819304e-1, -1.8535477782723658047e-1, -2.1958302302105863016, -3.6569781126656627324e-1 } },
    { FU_ABOUT_UPRIGHT, { 3.0, 0.7, 5.0, 0.7 }, 0.001,
      { -1.570694459092907734e-2, -1.1727851961227044414e-2, -3.2954406222839908762e-1, -4.8994954933232285939e-2 },
      { -1.5619168232566972973e-2, -1.1670136442328108019e-2, -3.2866573893876277773e-1, -4.8885470574011548738e-2 } },
    { FU_ABOUT_UPRIGHT, { 7.0, 1.0, 7.0, 1.0 }, 0.001,
      { -1.6761055094586984308e-1, -9.5777457683354196046e-2, -1.1984460851571770503, -2.2627178781483396212e-1 },
      { -1.6528104206276935399e-1, -9.4529335926635162533e-2, -1.1854773685693091811, -2.2372125692902048557e-1 } },
    { FU_ABOUT_UPRIGHT, { 10.0, 0.5, 20.0, 0.9 }, 0.01,
      { -2.7923457050540581938, -5.3054568396027105682e-1, -6.847823601397891915, -9.5453832050194661411e-1 },
      { -2.2213891325194174208, -4.3402236813127393293e-1, -5.5645480693626584818, -7.8890923433638338399e-1 } },
    { FU_ABOUT_HANGING, { 5.0, 0.5, 9.0, 0.8 }, 0.01,
      { 1.4136250131836169606e-1, 5.3403611609158862956e-2, 1.3548980884661028398e-1, -3.0255930907385913445e-2 },
      { 1.283565554603962244e-1, 4.9152789398928113722e-2, 1.2080748050554809254e-1, -2.6841019386285099003e-2 } },
    { FU_ABOUT_HANGING, { 4.0, 0.3, 6.0, 0.0 }, 0.001,
      { 4.020977815277843799e-2, 6.0314667229167656985e-3, -5.1694911874338970001e-2, -2.8447897191042133758e-3 },
      { 4.0161551436767780939e-2, 6.0443215235494931341e-3, -5.1672067167439182981e-2, -2.8672110689947644834e-3 } },
    { FU_ABOUT_UPRIGHT, { 8.0, 0.7, 12.0, 0.7 }, 0.0001,
      { -6.4335645044445500784e-1, -1.8764563137963271062e-1, -2.2212444723873509812, -3.6973845906902227451e-1 },
      { -6.4245635371131641364e-1, -1.8741524097413473075e-1, -2.2186884066823748153, -3.6933213916581094267e-1 } },
    { FU_ABOUT_UPRIGHT, { 3.0, 0.7, 5.0, 0.7 }, 1.0e-5,
      { -1.570694459092907734e-2, -1.1727851961227044414e-2, -3.2954406222839908762e-1, -4.8994954933232285939e-2 },
      { -1.5706065020295365117e-2, -1.17272737469448735e-2, -3.2953526418632797482e-1, -4.8993858947615550997e-2 } },
};

static void test_references(void)
{
    double worst_c = 0.0, worst_d = 0.0;
    for (size_t i = 0; i < sizeof mp_cases / sizeof mp_cases[0]; i++) {
        const mp_case *m = &mp_cases[i];
        double lc[4], ld[4];
        CHECK(fu_analysis_gains(&lund, m->about, &m->ps, lc, NULL) == 0);
        CHECK(fu_analysis_gains_discrete(&lund, m->about, &m->ps, m->h, ld,
                                         NULL) == 0);
        worst_c = fmax(worst_c, normwise(lc, m->lc, 4));
        worst_d = fmax(worst_d, normwise(ld, m->ld, 4));
        for (int j = 0; j < 4; j++) {
            CHECK_CLOSE(lc[j], m->lc[j], 1e-13, 0);
            CHECK_CLOSE(ld[j], m->ld[j], 1e-11, 0);
        }
    }
    printf("gains vs 50-digit references: continuous %.3g, discrete %.3g "
           "(normwise relative)\n", worst_c, worst_d);
}

/* Ackermann directly on (Phi, Gamma) with the poles z: the textbook route
 * that fu_analysis_gains_discrete avoids, for comparison. */
static int naive_discrete(const fu_params *p, const design_case *dc,
                          double h, double l[4])
{
    double phi[16], gam[4], zre[4], zim[4], c[5];
    if (fu_analysis_zoh(p, dc->about, h, phi, gam, NULL) != 0)
        return -1;
    fu_analysis_poles_discrete(&dc->ps, h, zre, zim);
    if (fu_linalg_poly_from_roots(4, zre, zim, c) != 0)
        return -1;
    return fu_linalg_place(4, phi, gam, c, l);
}

static void test_discrete(void)
{
    const double periods[] = { 1e-4, 1e-3, 1e-2, 0.05 };
    double worst_z = 0.0, worst_w = 0.0, worst_poly = 0.0;
    double naive[sizeof periods / sizeof periods[0]] = { 0 };
    for (int i = 0; i < 50; i++) {
        const fu_params p = i == 0 ? lund : random_params_k(i, 0.05);
        for (int k = 0; k < NDESIGNS; k++)
            for (size_t ih = 0; ih < sizeof periods / sizeof periods[0];
                 ih++) {
                double rate;
                const fu_pole_spec ps = scaled_design(&p, &designs[k], &rate);
                const double h = periods[ih] / rate;
                fu_design d;
                fu_error err;
                fu_error_clear(&err);
                if (fu_analysis_design(&p, designs[k].about, &ps, h, &d,
                                       &err) != 0) {
                    /* hanging: controllability is lost near multiples of
                     * pi / omega; nothing else may fail */
                    fprintf(stderr, "set %d design %d h %g: %s\n", i, k, h,
                            err.msg);
                    CHECK(designs[k].about == FU_ABOUT_HANGING);
                    continue;
                }
                worst_poly = fmax(worst_poly, d.zcl_poly_err);
                CHECK(d.zcl_poly_err < 1e-9);
                if (!has_repeated_roots(&designs[k].ps)) {
                    worst_z = fmax(worst_z, d.zcl_err);
                    CHECK(d.zcl_err < 1e-9);
                    /* and in the delta domain, w = (z - 1)/h */
                    double zre[4], zim[4], wre[4], wim[4], gre[4], gim[4];
                    fu_analysis_poles_discrete(&ps, h, zre, zim);
                    for (int j = 0; j < 4; j++) {
                        wre[j] = (zre[j] - 1) / h;
                        wim[j] = zim[j] / h;
                        gre[j] = (d.zcl_re[j] - 1) / h;
                        gim[j] = d.zcl_im[j] / h;
                    }
                    const double ew = fu_linalg_match_roots(4, wre, wim, gre,
                                                            gim, NULL);
                    worst_w = fmax(worst_w, ew);
                    CHECK(ew < 1e-8);
                }
                double ln[4];
                const design_case dc = { designs[k].about, ps };
                if (naive_discrete(&p, &dc, h, ln) == 0)
                    naive[ih] = fmax(naive[ih], normwise(ln, d.ld, 4));
            }
    }
    printf("discrete design: eig(Phi - Gamma L) vs z = e^{sh} %.3g "
           "(distinct poles); in w = (z - 1)/h %.3g; delta-form "
           "characteristic polynomial %.3g\n", worst_z, worst_w, worst_poly);
    for (size_t ih = 0; ih < sizeof periods / sizeof periods[0]; ih++)
        printf("  Ackermann on (Phi, Gamma) instead, h = %g: gains differ "
               "by %.3g (normwise)\n", periods[ih], naive[ih]);
}

/* The report: "for a 1 ms sampling period the gains of the discrete-time
 * design differ by less than 1 % from the continuous ones". */
static void test_one_ms_claim(void)
{
    static const fu_pole_spec tried[] = {
        { 2, 0.5, 4, 0.5 }, { 3, 0.7, 5, 0.7 }, { 4, 0.7, 6, 0.7 },
        { 5, 0.7, 7, 0.7 }, { 5, 1, 5, 1 }, { 7, 0.7, 7, 0.7 },
        { 5, 0.7, 10, 0.7 }, { 7, 1, 7, 1 }, { 8, 0.7, 12, 0.7 },
        { 10, 0.7, 15, 0.7 }, { 8, 0.9, 12, 0.9 }, { 20, 0.7, 30, 0.7 },
    };
    const double h = 1e-3;
    printf("H = 1 ms, Lund rig, upright: largest relative gain difference\n");
    for (size_t i = 0; i < sizeof tried / sizeof tried[0]; i++) {
        const fu_pole_spec *ps = &tried[i];
        fu_design d;
        CHECK(fu_analysis_design(&lund, FU_ABOUT_UPRIGHT, ps, h, &d, NULL)
              == 0);
        const double law = h * (ps->zeta1 * ps->omega1
                                + ps->zeta2 * ps->omega2);
        int worst = 0;
        for (int j = 1; j < 4; j++)
            if (fabs(d.rel_diff[j]) > fabs(d.rel_diff[worst]))
                worst = j;
        printf("  omega %g, %g zeta %g, %g: %.4f %% (in gain %d; "
               "H (zeta1 omega1 + zeta2 omega2) = %.4f %%): %s\n",
               ps->omega1, ps->omega2, ps->zeta1, ps->zeta2,
               100 * d.max_rel_diff, worst + 1, 100 * law,
               d.max_rel_diff < 0.01 ? "below 1 %" : "NOT below 1 %");
        /* the first-order law, to 3 % of itself */
        CHECK_CLOSE(d.max_rel_diff, law, 0.03, 0);
        /* the claim holds exactly where the law says so */
        if (law < 0.0095)
            CHECK(d.max_rel_diff < 0.01);
        if (law > 0.0105)
            CHECK(d.max_rel_diff > 0.01);
    }
}

static void test_rejects(void)
{
    double l[4];
    fu_error err;
    const fu_pole_spec bad[] = {
        { 0, 0.7, 5, 0.7 }, { 3, -0.1, 5, 0.7 }, { 3, 0.7, NAN, 0.7 },
        { 3, 0.7, 5, INFINITY }, { -3, 0.7, 5, 0.7 },
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        CHECK(fu_analysis_check_poles(&bad[i]) != NULL);
        fu_error_clear(&err);
        CHECK(fu_analysis_gains(&lund, FU_ABOUT_UPRIGHT, &bad[i], l, &err)
              != 0 && err.set);
    }
    const fu_pole_spec ok = { 3, 0.7, 5, 0.7 };
    fu_params nog = lund;
    nog.gamma = 0.0;
    fu_error_clear(&err);
    CHECK(fu_analysis_gains(&nog, FU_ABOUT_UPRIGHT, &ok, l, &err) != 0);
    CHECK(strstr(err.msg, "gamma = 0") != NULL);
    fu_error_clear(&err);
    CHECK(fu_analysis_gains_placed(&nog, FU_ABOUT_UPRIGHT, &ok, l, &err)
          != 0);
    const double hs[] = { 0.0, -1e-3, NAN, INFINITY };
    for (size_t i = 0; i < sizeof hs / sizeof hs[0]; i++) {
        fu_error_clear(&err);
        CHECK(fu_analysis_gains_discrete(&lund, FU_ABOUT_UPRIGHT, &ok, hs[i],
                                         l, &err) != 0 && err.set);
    }
    /* hanging, sampled at the oscillation's period: the pendulum mode is
     * invisible at the samples (e^{+-i omega h} = 1), not controllable */
    const double h = 2 * pi / fu_analysis_omega(&lund);
    fu_error_clear(&err);
    CHECK(fu_analysis_gains_discrete(&lund, FU_ABOUT_HANGING, &ok, h, l,
                                     &err) != 0);
    CHECK(strstr(err.msg, "not controllable") != NULL);
    /* continuous design only with h = 0 */
    fu_design d;
    CHECK(fu_analysis_design(&lund, FU_ABOUT_UPRIGHT, &ok, -1.0, &d, NULL)
          != 0);
}

static void test_poles(void)
{
    double re[4], im[4];
    const fu_pole_spec ps = { 3, 0.6, 2, 1.25 };
    fu_analysis_poles(&ps, re, im);
    CHECK_CLOSE(re[0], -1.8, 1e-15, 0);
    CHECK_CLOSE(im[0], 2.4, 1e-15, 0);
    CHECK(re[1] == re[0] && im[1] == -im[0]);
    /* s^2 + 5 s + 4 = (s + 1)(s + 4) */
    CHECK_CLOSE(re[2], -1, 1e-15, 0);
    CHECK_CLOSE(re[3], -4, 1e-15, 0);
    CHECK(im[2] == 0 && im[3] == 0);
    double zre[4], zim[4];
    fu_analysis_poles_discrete(&ps, 0.1, zre, zim);
    CHECK_CLOSE(zre[0], exp(-0.18) * cos(0.24), 1e-15, 0);
    CHECK_CLOSE(zim[0], exp(-0.18) * sin(0.24), 1e-15, 0);
    CHECK(zre[1] == zre[0] && zim[1] == -zim[0]);
    CHECK_CLOSE(zre[3], exp(-0.4), 1e-15, 0);
}

/* ---- the general model, beta_s != beta ---- */

/* A random set of the general model: a rigid body (even i: a pendulum
 * with J_pz up to half of J_px, J_py within the triangle inequalities) or a
 * lumped set with beta_s in (-alpha, 3 beta), of either sign. */
static fu_params random_general(int i)
{
    fu_params p;
    if (i % 2 == 0) {
        fu_rigid rb;
        rb.m_p = uniform(0.01, 0.5);
        rb.l_cm = uniform(0.03, 0.5);
        rb.l_a = uniform(0.05, 0.5);
        rb.J_arm = uniform(0.0, 0.01);
        rb.J_px = rb.m_p * rb.l_cm * rb.l_cm * uniform(0.05, 1.0);
        rb.J_pz = rb.J_px * uniform(0.0, 0.5);
        /* |J_px - J_pz| <= J_py <= J_px + J_pz: the triangle inequalities */
        rb.J_py = rb.J_px + rb.J_pz * uniform(-1.0, 1.0);
        rb.g = 9.81;
        CHECK(fu_model_check_rigid(&rb) == NULL);
        fu_model_lump_rigid(&rb, &p);
    } else {
        p = random_params(i);
        p.beta_s = uniform(-0.95 * p.alpha, 3.0 * p.beta);
    }
    CHECK(fu_model_check(&p) == NULL);
    return p;
}

/* Equilibria against eq. (26) of the general model, cos(theta0) =
 * -delta / (beta_s phidot0^2); accelerations of eq. (24) zero there; the
 * linearisation at rest (closed forms without beta_s) against the Jacobian
 * of the general eq. (24); Quanser's workbook set written out. */
static void test_general(void)
{
    fu_equilibrium eq[4];
    double worst_cos = 0.0, worst_acc = 0.0, worst_jac = 0.0;
    int below = 0, above = 0;
    for (int i = 0; i < 400; i++) {
        const fu_params p = random_general(i);
        const double t = fu_analysis_spin_threshold(&p);
        CHECK_CLOSE(t, sqrt(p.delta / fabs(p.beta_s)), 1e-15, 0);
        CHECK(fu_analysis_equilibria(&p, 0.999 * t, eq) == 2);
        const double w = (i % 3 ? -1 : 1) * t * uniform(1.0001, 10.0);
        const int n = fu_analysis_equilibria(&p, w, eq);
        CHECK(n == 4);
        CHECK(eq[3].theta == -eq[2].theta);
        /* which side of the horizontal: below (beta_s > 0), above */
        if (p.beta_s > 0) {
            CHECK(eq[2].theta > pi / 2 && eq[2].theta < pi);
            below++;
        } else {
            CHECK(eq[2].theta > 0 && eq[2].theta < pi / 2);
            above++;
        }
        const double want = -p.delta / (p.beta_s * w * w);
        worst_cos = fmax(worst_cos, fabs(cos(eq[2].theta) - want));
        CHECK_CLOSE(cos(eq[2].theta), want, 0, 1e-14);
        for (int k = 2; k < 4; k++) {
            double pdd, tdd;
            fu_model_accel(&p, w, eq[k].theta, 0.0, 0.0, 0.0, &pdd, &tdd);
            /* relative to the terms that cancel: |beta_s| w^2 ~ delta */
            const double sn = fabs(sin(eq[k].theta));
            const double den = p.alpha * p.beta - p.gamma * p.gamma
                               + (p.beta * p.beta_s + p.gamma * p.gamma)
                                 * sn * sn;
            const double terms = (fabs(p.gamma) + p.alpha + fabs(p.beta_s))
                                 * sn * (fabs(p.beta_s) * w * w + p.delta)
                                 / den;
            const double acc = fmax(fabs(pdd), fabs(tdd)) / terms;
            worst_acc = fmax(worst_acc, acc);
            CHECK(acc < 1e-14);
            CHECK(fabs(fu_analysis_eq25_residual(&p, w, eq[k].theta))
                  < 1e-14 * (p.delta + fabs(p.beta_s) * w * w));
        }
        worst_jac = fmax(worst_jac, jacobian_error(&p, FU_ABOUT_UPRIGHT));
        worst_jac = fmax(worst_jac, jacobian_error(&p, FU_ABOUT_HANGING));
    }
    CHECK(below > 100 && above > 50);
    CHECK(worst_jac < 1e-9);
    printf("general model, 400 sets (%d with beta_s > 0, %d < 0): spinning "
           "|cos(theta0) - eq. (26)| %.3g, eq. (24) accelerations there %.3g "
           "of their terms, Jacobian at rest vs closed form %.3g\n", below,
           above, worst_cos, worst_acc, worst_jac);

    /* beta_s = 0: no spinning equilibrium at any speed */
    fu_params flat = lund;
    flat.beta_s = 0.0;
    CHECK(fu_analysis_equilibria(&flat, 1e6, eq) == 2);
    CHECK(isinf(fu_analysis_spin_threshold(&flat)));

    /* Quanser's workbook model of the QUBE-Servo 2 (scenario
     * qube-servo2-quanser.ini): beta_s = m_p L_p^2 / 4 = 3/4 beta, so the
     * threshold is sqrt(4/3) times Gäfvert's sqrt(delta / beta), and at
     * 30 rad/s cos(theta0) = -delta / (beta_s 30^2) */
    const double m_r = 0.095, L_r = 0.085, m_p = 0.024, L_p = 0.129;
    fu_params q;
    q.alpha = m_r * L_r * L_r / 12 + m_p * L_r * L_r;
    q.beta = m_p * L_p * L_p / 12 + m_p * L_p * L_p / 4;
    q.beta_s = m_p * L_p * L_p / 4;
    q.gamma = m_p * L_p * L_r / 2;
    q.delta = m_p * 9.81 * L_p / 2;
    CHECK(fu_model_check(&q) == NULL);
    CHECK_CLOSE(fu_analysis_spin_threshold(&q),
                sqrt(4.0 / 3.0) * sqrt(q.delta / q.beta), 1e-15, 0);
    /* sqrt(2 g / L_p) = sqrt(delta / beta_s): 12.3329... rad/s */
    CHECK_CLOSE(fu_analysis_spin_threshold(&q), sqrt(2 * 9.81 / L_p), 1e-15,
                0);
    CHECK(fu_analysis_equilibria(&q, 30.0, eq) == 4);
    CHECK_CLOSE(cos(eq[2].theta), -2 * 9.81 / (L_p * 900.0), 1e-15, 0);
}

int main(void)
{
    test_equilibria();
    test_general();
    test_linearisation();
    test_eigenvalues();
    test_zoh();
    test_poles();
    test_gains_vs_placement();
    test_control_design();
    test_references();
    test_discrete();
    test_one_ms_claim();
    test_rejects();
    return check_done();
}
