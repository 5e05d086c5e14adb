/* Unit tests of the model module (furuta/model.h, MODEL.md).
 *
 * (a) eq. (24), E and p_phi against the 40-digit vectors in data/eq24.csv
 *     (path given as argv[1]): each value within 8 ulps of the correctly
 *     rounded expectation, plus 8 ulps of the largest term of its sum (the
 *     only error a correct double evaluation cannot avoid when terms cancel).
 * (b) eq. (24) against an independent D^-1 (tau - C qdot - G) built from the
 *     matrix form (19) and solved by Cramer's rule in long double, at random
 *     states and random valid parameter sets: within 1e-12 of the scale of
 *     the terms (relative error for results that do not cancel).
 * (c) eq. (17) on Table 1 reproduces the lumped values of MODEL.md.
 * (d) fu_model_check / fu_model_check_physical accept and reject.
 * (e) energy balance dE/dt = phidot tau_phi + thetadot tau_theta by the chain
 *     rule from fu_model_accel (follows from the skew symmetry (21-22)).
 * (f) the stuck-mode torque and pendulum acceleration against an affine
 *     solve of eq. (24) for the tau_phi that gives phiddot = 0;
 * (g) the holding torque at any phidot, the same way;
 * (h) the general model (beta_s != beta): eq. (24), E, p_phi, the holding
 *     torque, the stuck pendulum's thetaddot and the stick torque against
 *     data/eq24_general.csv (argv[2]; tests/unit/gen_eq24_general.py makes
 *     it from the Lagrangian with sympy and 40-digit mpmath), with the
 *     tolerance of (a).
 * (b), (e), (f), (g) run on random sets with beta_s != beta too: half of
 * random_params()'s sets have beta_s anywhere in (-alpha, 3 beta). */
#include "check.h"
#include "rng.h"
#include "furuta/model.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NRANDOM 2000
#define PI 3.14159265358979323846

static const fu_params lund = {0.0033472, 0.003885234375, 0.002487890625,
                               0.097624828125, 0.003885234375};

/* splitmix64: a fixed, portable sequence so that failures reproduce. */
static uint64_t rng_state = 0x2545F4914F6CDD1DULL;

static double rnd(void)
{
    return rng_unit(rng_splitmix64(&rng_state));   /* [0, 1) */
}

static double uniform(double lo, double hi)
{
    return lo + (hi - lo) * rnd();
}

/* A valid lumped set: alpha, beta, delta > 0 over several decades and
 * |gamma| < 0.99 sqrt(alpha beta), so alpha beta - gamma^2 is not tiny. */
static fu_params random_params(void)
{
    fu_params p;
    double scale = pow(10.0, uniform(-3.0, 1.0));
    p.alpha = scale * uniform(0.2, 3.0);
    p.beta = scale * uniform(0.2, 3.0);
    p.gamma = uniform(-0.99, 0.99) * sqrt(p.alpha * p.beta);
    p.delta = scale * uniform(0.1, 30.0);
    /* half Gäfvert's model, half the general one, beta_s of either sign
     * (alpha + beta_s > 0) */
    p.beta_s = rnd() < 0.5 ? p.beta
                           : uniform(-0.95 * p.alpha, 3.0 * p.beta);
    return p;
}

static double ulp(double x)
{
    x = fabs(x);
    return nextafter(x, INFINITY) - x;
}

/* ---- (a) the 40-digit vectors ------------------------------------------ */

enum { V_ALPHA, V_BETA, V_GAMMA, V_DELTA, V_PHIDOT, V_THETA, V_THETADOT,
       V_TAU_PHI, V_TAU_THETA, V_PHIDDOT, V_THETADDOT, V_ENERGY, V_P_PHI,
       V_NCOLS };

/* Splits a data line into V_NCOLS numbers; 0 on success. */
static int parse_vector_line(char *line, double v[V_NCOLS])
{
    char *p = line;
    for (int i = 0; i < V_NCOLS; i++) {
        char *end;
        v[i] = strtod(p, &end);
        if (end == p)
            return -1;
        if (i < V_NCOLS - 1) {
            if (*end != ',')
                return -1;
            p = end + 1;
        } else {
            while (*end == '\r' || *end == '\n' || *end == ' ')
                end++;
            if (*end != '\0')
                return -1;
        }
    }
    return 0;
}

/* Largest magnitude among the terms of the numerators of eq. (24) divided
 * by den, in long double: the scale of the cancellation in each sum. */
static void eq24_term_scale(const fu_params *p, double phidot, double theta,
                            double thetadot, double tau_phi, double tau_theta,
                            long double *scale1, long double *scale2)
{
    long double a = p->alpha, b = p->beta, g = p->gamma, d = p->delta;
    long double bs = p->beta_s;
    long double s = sinl(theta), c = cosl(theta), s2 = s * s;
    long double w = phidot, v = thetadot;
    long double den = a * b - g * g + (b * bs + g * g) * s2;
    long double inertia = a + bs * s2;
    long double t1[6] = {bs * g * (s2 - 1) * s * w * w,
                         2 * b * bs * c * s * w * v,
                         b * g * s * v * v, g * d * c * s, b * tau_phi,
                         g * c * tau_theta};
    long double t2[6] = {bs * inertia * c * s * w * w,
                         2 * bs * g * (1 - s2) * s * w * v, g * g * c * s * v * v,
                         d * inertia * s, g * c * tau_phi, inertia * tau_theta};
    *scale1 = *scale2 = 0;
    for (int i = 0; i < 6; i++) {
        if (fabsl(t1[i]) > *scale1)
            *scale1 = fabsl(t1[i]);
        if (fabsl(t2[i]) > *scale2)
            *scale2 = fabsl(t2[i]);
    }
    *scale1 /= den;
    *scale2 /= den;
}

/* Error in ulps of want; prints and counts a failure past 8 ulps of want
 * plus 8 ulps of `scale`. */
static const char *vector_file = "eq24.csv";

static double check_ulps(const char *what, int row, double got, double want,
                         double scale, double *worst, double *worst_scale)
{
    double err = fabs(got - want);
    double ulps = err / ulp(want);
    double tol = 8.0 * ulp(want) + 8.0 * ulp(scale);
    if (!(err <= tol)) {
        fprintf(stderr, "%s row %d: %s = %.17g, want %.17g "
                "(%.1f ulps, tolerance %.3g)\n", vector_file, row, what, got,
                want, ulps, tol);
        check_failures++;
    }
    if (ulps > *worst)
        *worst = ulps;
    if (err / ulp(fmax(fabs(want), scale)) > *worst_scale)
        *worst_scale = err / ulp(fmax(fabs(want), scale));
    return ulps;
}

static void test_vectors(const char *path)
{
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        fprintf(stderr, "%s: cannot open\n", path);
        check_failures++;
        return;
    }
    char line[2048];
    int lineno = 0, rows = 0;
    double worst[4] = {0, 0, 0, 0}, worst_scale[4] = {0, 0, 0, 0};
    while (fgets(line, sizeof line, f)) {
        lineno++;
        if (line[0] == '#' || line[0] == '\n' || strncmp(line, "alpha,", 6) == 0)
            continue;
        double v[V_NCOLS];
        if (parse_vector_line(line, v) != 0) {
            fprintf(stderr, "%s:%d: malformed vector line\n", path, lineno);
            check_failures++;
            continue;
        }
        rows++;
        fu_params p = {v[V_ALPHA], v[V_BETA], v[V_GAMMA], v[V_DELTA],
                       v[V_BETA]};
        double phiddot, thetaddot;
        fu_model_accel(&p, v[V_PHIDOT], v[V_THETA], v[V_THETADOT],
                       v[V_TAU_PHI], v[V_TAU_THETA], &phiddot, &thetaddot);
        long double sc1, sc2;
        eq24_term_scale(&p, v[V_PHIDOT], v[V_THETA], v[V_THETADOT],
                        v[V_TAU_PHI], v[V_TAU_THETA], &sc1, &sc2);
        check_ulps("phiddot", lineno, phiddot, v[V_PHIDDOT], (double)sc1,
                   &worst[0], &worst_scale[0]);
        check_ulps("thetaddot", lineno, thetaddot, v[V_THETADDOT], (double)sc2,
                   &worst[1], &worst_scale[1]);

        /* E and p_phi: the largest term bounds the cancellation. */
        double s = sin(v[V_THETA]), c = cos(v[V_THETA]);
        double w = v[V_PHIDOT], th = v[V_THETADOT];
        double escale = fmax(fmax(fabs(0.5 * (p.alpha + p.beta * s * s) * w * w),
                                  fabs(p.gamma * c * w * th)),
                             fmax(fabs(0.5 * p.beta * th * th),
                                  fabs(p.delta * c)));
        double pscale = fmax(fabs((p.alpha + p.beta * s * s) * w),
                             fabs(p.gamma * c * th));
        check_ulps("energy", lineno,
                   fu_model_energy(&p, v[V_PHIDOT], v[V_THETA], v[V_THETADOT]),
                   v[V_ENERGY], escale, &worst[2], &worst_scale[2]);
        check_ulps("p_phi", lineno,
                   fu_model_p_phi(&p, v[V_PHIDOT], v[V_THETA], v[V_THETADOT]),
                   v[V_P_PHI], pscale, &worst[3], &worst_scale[3]);
    }
    fclose(f);
    CHECK(rows == 60);
    printf("eq24.csv: %d rows; worst error in ulps of the expected value: "
           "phiddot %.1f, thetaddot %.1f, energy %.1f, p_phi %.1f\n",
           rows, worst[0], worst[1], worst[2], worst[3]);
    printf("eq24.csv: worst error in ulps of max(|expected|, largest term): "
           "phiddot %.2f, thetaddot %.2f, energy %.2f, p_phi %.2f\n",
           worst_scale[0], worst_scale[1], worst_scale[2], worst_scale[3]);
}

/* ---- (h) the general model's vectors ----------------------------------- */

enum { G_ALPHA, G_BETA, G_BETA_S, G_GAMMA, G_DELTA, G_PHIDOT, G_THETA,
       G_THETADOT, G_TAU_PHI, G_TAU_THETA, G_PHIDDOT, G_THETADDOT, G_ENERGY,
       G_P_PHI, G_HOLD, G_STUCK, G_STICK, G_NCOLS };

static int parse_numbers(char *line, double *v, int n)
{
    char *p = line;
    for (int i = 0; i < n; i++) {
        char *end;
        v[i] = strtod(p, &end);
        if (end == p || *end != (i < n - 1 ? ',' : *end))
            return -1;
        p = end + 1;
        if (i == n - 1) {
            while (*end == '\r' || *end == '\n' || *end == ' ')
                end++;
            if (*end != '\0')
                return -1;
        }
    }
    return 0;
}

static void test_general_vectors(const char *path)
{
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        fprintf(stderr, "%s: cannot open\n", path);
        check_failures++;
        return;
    }
    vector_file = "eq24_general.csv";
    char line[2048];
    int lineno = 0, rows = 0, general = 0;
    double worst[7] = {0}, worst_scale[7] = {0};
    while (fgets(line, sizeof line, f)) {
        lineno++;
        if (line[0] == '#' || line[0] == '\n' || strncmp(line, "alpha,", 6) == 0)
            continue;
        double v[G_NCOLS];
        if (parse_numbers(line, v, G_NCOLS) != 0) {
            fprintf(stderr, "%s:%d: malformed vector line\n", path, lineno);
            check_failures++;
            continue;
        }
        rows++;
        const fu_params p = {v[G_ALPHA], v[G_BETA], v[G_GAMMA], v[G_DELTA],
                             v[G_BETA_S]};
        general += p.beta_s != p.beta;
        CHECK(fu_model_check(&p) == NULL);
        const double w = v[G_PHIDOT], th = v[G_THETA], dth = v[G_THETADOT];
        const double tp = v[G_TAU_PHI], tt = v[G_TAU_THETA];
        double phiddot, thetaddot;
        fu_model_accel(&p, w, th, dth, tp, tt, &phiddot, &thetaddot);
        long double sc1, sc2;
        eq24_term_scale(&p, w, th, dth, tp, tt, &sc1, &sc2);
        check_ulps("phiddot", lineno, phiddot, v[G_PHIDDOT], (double)sc1,
                   &worst[0], &worst_scale[0]);
        check_ulps("thetaddot", lineno, thetaddot, v[G_THETADDOT], (double)sc2,
                   &worst[1], &worst_scale[1]);

        const double s = sin(th), c = cos(th);
        const double d11 = p.alpha + p.beta_s * s * s;
        const double escale = fmax(fmax(fabs(0.5 * d11 * w * w),
                                        fabs(p.gamma * c * w * dth)),
                                   fmax(fabs(0.5 * p.beta * dth * dth),
                                        fabs(p.delta * c)));
        const double pscale = fmax(fabs(d11 * w), fabs(p.gamma * c * dth));
        check_ulps("energy", lineno, fu_model_energy(&p, w, th, dth),
                   v[G_ENERGY], escale, &worst[2], &worst_scale[2]);
        check_ulps("p_phi", lineno, fu_model_p_phi(&p, w, th, dth), v[G_P_PHI],
                   pscale, &worst[3], &worst_scale[3]);

        /* the holding torque: the numerator of phiddot without beta
         * tau_phi, over beta; its terms scaled the same way */
        const double hscale = (double)sc1 * fabs(
            (p.alpha * p.beta - p.gamma * p.gamma
             + (p.beta * p.beta_s + p.gamma * p.gamma) * s * s) / p.beta);
        check_ulps("hold", lineno, fu_model_hold_torque(&p, w, th, dth, tt),
                   v[G_HOLD], hscale, &worst[4], &worst_scale[4]);
        const double stuck = fu_model_stuck_thetaddot(&p, th, tt);
        check_ulps("stuck_thetaddot", lineno, stuck, v[G_STUCK],
                   fmax(fabs(p.delta * s), fabs(tt)) / p.beta, &worst[5],
                   &worst_scale[5]);
        const double kscale = fmax(fmax(fabs(tp), fabs(p.gamma * c * stuck)),
                                   fabs(p.gamma * s * dth * dth));
        check_ulps("stick", lineno, fu_model_stick_torque(&p, th, dth, tp, tt),
                   v[G_STICK], kscale, &worst[6], &worst_scale[6]);
    }
    fclose(f);
    CHECK(rows == 48);
    CHECK(general == rows);
    printf("eq24_general.csv: %d rows, beta_s != beta; worst error in ulps "
           "of the expected value: phiddot %.1f, thetaddot %.1f, energy %.1f, "
           "p_phi %.1f, hold %.1f, stuck_thetaddot %.1f, stick %.1f\n", rows,
           worst[0], worst[1], worst[2], worst[3], worst[4], worst[5],
           worst[6]);
    printf("eq24_general.csv: worst error in ulps of max(|expected|, largest "
           "term): phiddot %.2f, thetaddot %.2f, energy %.2f, p_phi %.2f, "
           "hold %.2f, stuck_thetaddot %.2f, stick %.2f\n", worst_scale[0],
           worst_scale[1], worst_scale[2], worst_scale[3], worst_scale[4],
           worst_scale[5], worst_scale[6]);
    vector_file = "eq24.csv";
}

/* ---- (b) eq. (24) against D^-1 (tau - C qdot - G) of (19) ---------------- */

/* Solves (19) by Cramer's rule in long double. scale1/scale2 bound the
 * magnitude of the terms of each solution component. */
static void matrix_form_accel(const fu_params *p, double phidot, double theta,
                              double thetadot, double tau_phi, double tau_theta,
                              long double *phiddot, long double *thetaddot,
                              long double *scale1, long double *scale2)
{
    long double a = p->alpha, b = p->beta, g = p->gamma, d = p->delta;
    long double bs = p->beta_s;
    long double s = sinl(theta), c = cosl(theta);
    long double w = phidot, v = thetadot;
    /* D(theta), general: D11 = alpha + beta_s s^2 */
    long double d11 = a + bs * s * s, d12 = g * c, d22 = b;
    /* C(theta, phidot, thetadot): the terms of d D11 / d theta take beta_s */
    long double c11 = bs * c * s * v, c12 = bs * c * s * w - g * s * v;
    long double c21 = -bs * c * s * w, c22 = 0;
    /* G(theta) */
    long double g1 = 0, g2 = -d * s;
    long double r1 = tau_phi - (c11 * w + c12 * v) - g1;
    long double r2 = tau_theta - (c21 * w + c22 * v) - g2;
    long double r1abs = fabsl(tau_phi) + fabsl(c11 * w) + fabsl(bs * c * s * w * v)
                        + fabsl(g * s * v * v);
    long double r2abs = fabsl(tau_theta) + fabsl(c21 * w) + fabsl(g2);
    long double det = d11 * d22 - d12 * d12;
    *phiddot = (d22 * r1 - d12 * r2) / det;
    *thetaddot = (d11 * r2 - d12 * r1) / det;
    *scale1 = (fabsl(d22) * r1abs + fabsl(d12) * r2abs) / det;
    *scale2 = (fabsl(d11) * r2abs + fabsl(d12) * r1abs) / det;
}

static void random_state(double *phidot, double *theta, double *thetadot,
                         double *tau_phi, double *tau_theta, double tscale)
{
    *phidot = uniform(-10.0, 10.0);
    *theta = uniform(-7.0, 7.0);
    *thetadot = uniform(-10.0, 10.0);
    *tau_phi = tscale * uniform(-1.0, 1.0);
    *tau_theta = tscale * uniform(-1.0, 1.0);
}

static void test_matrix_form(void)
{
    double worst_scaled = 0, worst_rel = 0;
    for (int i = 0; i < NRANDOM; i++) {
        fu_params p = i < NRANDOM / 4 ? lund : random_params();
        double w, th, v, tp, tt;
        random_state(&w, &th, &v, &tp, &tt, 10.0 * p.delta);
        /* a few exact special angles */
        if (i % 50 == 1) th = 0.0;
        if (i % 50 == 2) th = PI / 2;
        if (i % 50 == 3) th = PI;
        double phiddot, thetaddot;
        fu_model_accel(&p, w, th, v, tp, tt, &phiddot, &thetaddot);
        long double e1, e2, sc1, sc2;
        matrix_form_accel(&p, w, th, v, tp, tt, &e1, &e2, &sc1, &sc2);
        double err1 = (double)(fabsl(phiddot - e1) / sc1);
        double err2 = (double)(fabsl(thetaddot - e2) / sc2);
        if (!(err1 <= 1e-12) || !(err2 <= 1e-12)) {
            fprintf(stderr, "matrix form, case %d: params %.17g %.17g %.17g "
                    "%.17g state %.17g %.17g %.17g tau %.17g %.17g: "
                    "phiddot %.17g want %.17Lg, thetaddot %.17g want %.17Lg "
                    "(beta_s %.17g)\n",
                    i, p.alpha, p.beta, p.gamma, p.delta, w, th, v, tp, tt,
                    phiddot, e1, thetaddot, e2, p.beta_s);
            check_failures++;
        }
        worst_scaled = fmax(worst_scaled, fmax(err1, err2));
        if (fabsl(e1) > 1e-3L * sc1)
            worst_rel = fmax(worst_rel, (double)fabsl((phiddot - e1) / e1));
        if (fabsl(e2) > 1e-3L * sc2)
            worst_rel = fmax(worst_rel, (double)fabsl((thetaddot - e2) / e2));
    }
    printf("matrix form (19), %d states: worst error %.3g of the term scale, "
           "%.3g relative (where no cancellation below 1e-3)\n",
           NRANDOM, worst_scaled, worst_rel);
}

/* ---- (c) eq. (17) on Table 1 ------------------------------------------- */

static const fu_physical table1 = {0.00775, 0.4125, 0.072, 0.250, 0.02025,
                                   0.0000972, 9.81};

static void test_lump(void)
{
    fu_params p;
    fu_model_lump(&table1, &p);
    CHECK_CLOSE(p.alpha, 0.0033472, 1e-15, 0.0);
    CHECK_CLOSE(p.beta, 0.003885234375, 1e-15, 0.0);
    CHECK_CLOSE(p.gamma, 0.002487890625, 1e-15, 0.0);
    CHECK_CLOSE(p.delta, 0.097624828125, 1e-15, 0.0);
    printf("Table 1 lumped: alpha %.17g beta %.17g gamma %.17g delta %.17g\n",
           p.alpha, p.beta, p.gamma, p.delta);

    /* the limit of (35): J, m_a large, m_p -> 0 gives sqrt(alpha delta/k)
     * -> sqrt(g/l_p) */
    fu_physical big = {0.0, 0.5, 1e6, 0.25, 0.1, 1e6, 9.81};
    fu_model_lump(&big, &p);
    double k = p.alpha * p.beta - p.gamma * p.gamma;
    CHECK_CLOSE(sqrt(p.alpha * p.delta / k), sqrt(9.81 / 0.5), 1e-6, 0.0);
}

/* ---- (d) validation ----------------------------------------------------- */

static void check_rejects(fu_params p, const char *what)
{
    const char *why = fu_model_check(&p);
    if (why == NULL || why[0] == '\0') {
        fprintf(stderr, "fu_model_check accepted %s (%g %g %g %g)\n", what,
                p.alpha, p.beta, p.gamma, p.delta);
        check_failures++;
    }
}

static void check_rejects_physical(fu_physical ph, const char *what)
{
    const char *why = fu_model_check_physical(&ph);
    if (why == NULL || why[0] == '\0') {
        fprintf(stderr, "fu_model_check_physical accepted %s\n", what);
        check_failures++;
    }
}

static void test_check(void)
{
    CHECK(fu_model_check(&lund) == NULL);
    fu_params p = lund;
    p.gamma = -p.gamma;
    CHECK(fu_model_check(&p) == NULL);
    for (int i = 0; i < 100; i++) {
        p = random_params();
        CHECK(fu_model_check(&p) == NULL);
    }

    check_rejects((fu_params){1, 1, 1, 1, 1}, "alpha=beta=gamma=delta=1");
    check_rejects((fu_params){1, 1, -1, 1, 1}, "gamma^2 = alpha beta (gamma < 0)");
    check_rejects((fu_params){1, 4, 2.5, 1, 4}, "gamma^2 > alpha beta");
    p = lund;
    p.gamma = sqrt(p.alpha * p.beta) * 1.0000001;
    check_rejects(p, "gamma just above sqrt(alpha beta)");
    p = lund; p.alpha = 0;     check_rejects(p, "alpha = 0");
    p = lund; p.alpha = -1e-3; check_rejects(p, "alpha < 0");
    p = lund; p.beta = 0;      check_rejects(p, "beta = 0");
    p = lund; p.beta = -1e-3;  check_rejects(p, "beta < 0");
    p = lund; p.delta = 0;     check_rejects(p, "delta = 0");
    p = lund; p.delta = -0.1;  check_rejects(p, "delta < 0");
    p = lund; p.alpha = NAN;   check_rejects(p, "alpha = NaN");
    p = lund; p.gamma = NAN;   check_rejects(p, "gamma = NaN");
    /* both negative: alpha beta > gamma^2, still not a pendulum */
    check_rejects((fu_params){-1, -1, 0, 1, -1}, "alpha, beta < 0");

    CHECK(fu_model_check_physical(&table1) == NULL);
    fu_physical ph = table1;
    ph.m_a = 0; ph.J = 0;
    CHECK(fu_model_check_physical(&ph) == NULL);  /* >= 0 is allowed */
    ph = table1; ph.m_p = -0.001;  check_rejects_physical(ph, "m_p < 0");
    ph = table1; ph.m_a = -0.001;  check_rejects_physical(ph, "m_a < 0");
    ph = table1; ph.M = -0.001;    check_rejects_physical(ph, "M < 0");
    ph = table1; ph.J = -1e-6;     check_rejects_physical(ph, "J < 0");
    ph = table1; ph.l_p = 0;       check_rejects_physical(ph, "l_p = 0");
    ph = table1; ph.l_p = -0.4;    check_rejects_physical(ph, "l_p < 0");
    ph = table1; ph.l_a = 0;       check_rejects_physical(ph, "l_a = 0");
    ph = table1; ph.l_a = -0.25;   check_rejects_physical(ph, "l_a < 0");
    ph = table1; ph.g = 0;         check_rejects_physical(ph, "g = 0");
    ph = table1; ph.m_p = NAN;     check_rejects_physical(ph, "m_p = NaN");
    ph = table1; ph.l_a = NAN;     check_rejects_physical(ph, "l_a = NaN");
    /* every physical set lumps to a valid pendulum */
    fu_model_lump(&table1, &p);
    CHECK(fu_model_check(&p) == NULL);
}

/* ---- (e) energy balance ------------------------------------------------- */

static void test_energy_balance(void)
{
    double worst = 0;
    for (int i = 0; i < NRANDOM; i++) {
        fu_params p = i < NRANDOM / 4 ? lund : random_params();
        double w, th, v, tp, tt;
        random_state(&w, &th, &v, &tp, &tt, 10.0 * p.delta);
        double phiddot, thetaddot;
        fu_model_accel(&p, w, th, v, tp, tt, &phiddot, &thetaddot);
        long double e1, e2, sc1, sc2;
        matrix_form_accel(&p, w, th, v, tp, tt, &e1, &e2, &sc1, &sc2);

        long double a = p.alpha, b = p.beta, g = p.gamma, d = p.delta;
        long double bs = p.beta_s;
        long double s = sinl(th), c = cosl(th);
        /* partial derivatives of E */
        long double dE_dphidot = (a + bs * s * s) * w + g * c * v;
        long double dE_dthetadot = g * c * w + b * v;
        long double dE_dtheta = bs * s * c * w * w - g * s * w * v - d * s;
        long double dEdt = dE_dphidot * phiddot + dE_dtheta * v
                           + dE_dthetadot * thetaddot;
        long double power = (long double)w * tp + (long double)v * tt;
        long double scale = fabsl(dE_dphidot) * sc1 + fabsl(dE_dthetadot) * sc2
                            + fabsl(dE_dtheta * v) + fabsl(power);
        double err = (double)(fabsl(dEdt - power) / scale);
        if (!(err <= 1e-12)) {
            fprintf(stderr, "energy balance, case %d: dE/dt = %.17Lg, "
                    "power = %.17Lg (error %.3g of scale)\n", i, dEdt, power, err);
            check_failures++;
        }
        worst = fmax(worst, err);
    }
    printf("energy balance, %d states: worst |dE/dt - power| %.3g of the "
           "term scale\n", NRANDOM, worst);
}

/* ---- (f) the stuck mode -------------------------------------------------- */

static void test_stick(void)
{
    double worst = 0;
    for (int i = 0; i < NRANDOM; i++) {
        fu_params p = i < NRANDOM / 4 ? lund : random_params();
        double w, th, v, tau_u, tt;
        random_state(&w, &th, &v, &tau_u, &tt, 10.0 * p.delta);
        if (i % 50 == 1) th = 0.0;
        if (i % 50 == 2) th = PI / 2;
        if (i % 50 == 3) { th = PI; tt = 0; }

        /* eq. (24) at phidot = 0 is affine in tau_phi with slope beta/den:
         * phiddot = a0 + (beta/den) tau_phi. Solve for phiddot = 0. */
        double a0, dummy;
        fu_model_accel(&p, 0.0, th, v, 0.0, tt, &a0, &dummy);
        long double s = sinl(th);
        long double den = (long double)p.alpha * p.beta
                          - (long double)p.gamma * p.gamma
                          + ((long double)p.beta * p.beta_s
                             + (long double)p.gamma * p.gamma) * s * s;
        long double slope = p.beta / den;
        long double tau_phi_hold = -a0 / slope;
        /* tau_phi = tau_u - tau_F, the friction torque being tau_stick */
        long double want = tau_u - tau_phi_hold;

        double got = fu_model_stick_torque(&p, th, v, tau_u, tt);
        long double thdd = ((long double)p.delta * s + tt) / p.beta;
        long double scale = fabsl(tau_u) + fabsl(p.gamma * cosl(th) * thdd)
                            + fabsl(p.gamma * s * v * v) + fabsl(tt);
        double err = (double)(fabsl(got - want) / scale);
        if (!(err <= 1e-12)) {
            fprintf(stderr, "stick torque, case %d: %.17g, want %.17Lg\n", i,
                    got, want);
            check_failures++;
        }
        worst = fmax(worst, err);

        /* the stuck pendulum's acceleration is eq. (24)'s at the holding
         * torque, and it is the simple pendulum's */
        double stuck = fu_model_stuck_thetaddot(&p, th, tt);
        CHECK_CLOSE(stuck, (double)thdd, 1e-14, 1e-14 * fabs(tt / p.beta));
        double phdd, thdd24;
        fu_model_accel(&p, 0.0, th, v, tau_u - got, tt, &phdd, &thdd24);
        long double sc1, sc2, e1, e2;
        matrix_form_accel(&p, 0.0, th, v, tau_u - got, tt, &e1, &e2, &sc1, &sc2);
        /* tau_u - got cancels: its rounding, eps |tau_u|, is an input
         * error of the test, so the scales include |tau_u| */
        long double det = den;   /* det D(theta) is den of eq. (24) */
        sc1 += fabsl(p.beta * tau_u) / det;
        sc2 += fabsl(p.gamma * cosl(th) * tau_u) / det;
        CHECK_CLOSE(phdd, 0.0, 0.0, 1e-12 * (double)sc1);
        CHECK_CLOSE(thdd24, stuck, 0.0, 1e-12 * (double)sc2);

        /* model.h: slipping at phidot = 0 with friction F, phiddot has the
         * sign of tau_stick - F */
        double F = got + (i % 2 ? 1 : -1) * (0.01 * fabs(got) + 1e-3 * scale);
        fu_model_accel(&p, 0.0, th, v, tau_u - F, tt, &phdd, &thdd24);
        CHECK((phdd > 0) == (got - F > 0));
    }
    printf("stick torque, %d states: worst error %.3g of the term scale\n",
           NRANDOM, worst);

    /* gamma = 0: the pendulum does not push on the arm, tau_stick = tau_u */
    fu_params p = lund;
    p.gamma = 0;
    CHECK(fu_model_stick_torque(&p, 1.0, 3.0, 0.0123, 0.01) == 0.0123);
    /* upright at rest: nothing pushes either */
    CHECK(fu_model_stick_torque(&lund, 0.0, 0.0, -0.007, 0.0) == -0.007);
}

/* ---- (g) the holding torque ------------------------------------------------ */

/* fu_model_hold_torque: the tau_phi that makes phiddot = 0, at any phidot.
 * Independently: (19) solved in long double at tau_phi = 0 gives a0, and
 * phiddot is affine in tau_phi with slope beta/den. */
static void test_hold(void)
{
    double worst = 0;
    for (int i = 0; i < NRANDOM; i++) {
        fu_params p = i < NRANDOM / 4 ? lund : random_params();
        double w, th, v, unused, tt;
        random_state(&w, &th, &v, &unused, &tt, 10.0 * p.delta);
        if (i % 4 == 0)
            w = 0.0;
        long double a0, t0, sc1, sc2;
        matrix_form_accel(&p, w, th, v, 0.0, tt, &a0, &t0, &sc1, &sc2);
        long double s = sinl(th);
        long double den = (long double)p.alpha * p.beta
                          - (long double)p.gamma * p.gamma
                          + ((long double)p.beta * p.beta_s
                             + (long double)p.gamma * p.gamma) * s * s;
        long double want = -a0 * den / p.beta;
        long double scale = sc1 * den / p.beta;   /* the terms, as torques */
        double got = fu_model_hold_torque(&p, w, th, v, tt);
        double err = (double)(fabsl(got - want) / scale);
        if (!(err <= 1e-12)) {
            fprintf(stderr, "hold torque, case %d: %.17g, want %.17Lg\n", i,
                    got, want);
            check_failures++;
        }
        worst = fmax(worst, err);
        double phdd, thdd;
        fu_model_accel(&p, w, th, v, got, tt, &phdd, &thdd);
        CHECK_CLOSE(phdd, 0.0, 0.0, 1e-12 * (double)sc1);
        if (w == 0.0) {
            double tau_u = uniform(-1, 1) * p.delta;
            double stick = fu_model_stick_torque(&p, th, v, tau_u, tt);
            CHECK_CLOSE(got, tau_u - stick, 0.0,
                        1e-12 * (double)scale + 4 * DBL_EPSILON * fabs(tau_u));
        }
    }
    printf("hold torque, %d states: worst error %.3g of the term scale\n",
           NRANDOM, worst);
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: %s EQ24.CSV EQ24_GENERAL.CSV\n", argv[0]);
        return 2;
    }
    test_vectors(argv[1]);
    test_general_vectors(argv[2]);
    test_matrix_form();
    test_lump();
    test_check();
    test_energy_balance();
    test_stick();
    test_hold();
    return check_done();
}
