/* Invariants of the integrated trajectory (MODEL.md, "Invariants"), through
 * the library's driver fu_sim_run:
 * - no friction, no input, b_theta = 0: E and p_phi are constant (also in
 *   the general model, beta_s != beta). Over
 *   100 s their largest drift, relative to the scale of their terms, stays
 *   below 100 rtol = 1e-8 at the default rtol = 1e-10 released from
 *   horizontal, and below 1000 rtol from an energetic state (phidot0 = 3,
 *   thetadot0 = -5: plain CVODE, Adams, same tolerances, no driver, drifts
 *   2.1e-8 in E there, so no driver can do much better); at rtol = 1e-7
 *   the drift grows with rtol (more than 30 times), so the bounds are real;
 * - viscous friction on both joints: E(t) - E(0) = -int (tau_v phidot^2 +
 *   b_theta thetadot^2) dt, integrated from the rows by Simpson's rule;
 * - a sine torque, no friction: p_phi(t) - p_phi(0) = int tau_u dt in
 *   closed form, and E(t) - E(0) = int phidot tau_u dt by Simpson. */
#include "record.h"

#include <math.h>

/* Largest |E - E0| and |p_phi - p_phi0|, each relative to the largest
 * magnitude its terms reach along the run. */
static void drift(const fu_params *p, const recording *r, double *e_drift,
                  double *p_drift)
{
    const fu_sample *r0 = &r->rows[0];
    double e0 = fu_model_energy(p, r0->y[1], r0->y[2], r0->y[3]);
    double p0 = fu_model_p_phi(p, r0->y[1], r0->y[2], r0->y[3]);
    double e_scale = p->delta, p_scale = 0, de = 0, dp = 0;
    for (size_t i = 0; i < r->nrows; i++) {
        const double *y = r->rows[i].y;
        double s = sin(y[2]), c = cos(y[2]);
        double kin_arm = (p->alpha + p->beta_s * s * s) * y[1];
        double kin_pend = p->gamma * c * y[3];
        e_scale = fmax(e_scale, 0.5 * fabs(kin_arm * y[1])
                                + fabs(kin_pend * y[1])
                                + 0.5 * p->beta * y[3] * y[3]);
        p_scale = fmax(p_scale, fabs(kin_arm) + fabs(kin_pend));
        de = fmax(de, fabs(fu_model_energy(p, y[1], y[2], y[3]) - e0));
        dp = fmax(dp, fabs(fu_model_p_phi(p, y[1], y[2], y[3]) - p0));
    }
    *e_drift = de / e_scale;
    *p_drift = dp / p_scale;
}

static void conservation_run_p(const fu_params *p, const double y0[4],
                               fu_method method, double rtol, double atol,
                               double t_end, double *e_drift, double *p_drift,
                               const char *what)
{
    fu_scenario sc = base_scenario();
    sc.p = *p;
    memcpy(sc.y0, y0, sizeof sc.y0);
    sc.method = method;
    sc.rtol = rtol;
    sc.atol = atol;
    sc.t_end = t_end;
    sc.dt = 0.01;
    recording r;
    *e_drift = *p_drift = INFINITY;
    if (run(&sc, &r, what) == 0) {
        check_row_count(&sc, &r, what);
        CHECK(r.nevents == 0);
        drift(&sc.p, &r, e_drift, p_drift);
        printf("%s: over %g s, drift of E %.3g, of p_phi %.3g (%ld steps)\n",
               what, t_end, *e_drift, *p_drift, r.stats.steps);
    }
    rec_free(&r);
}

static void conservation_run(const double y0[4], fu_method method, double rtol,
                             double atol, double t_end, double *e_drift,
                             double *p_drift, const char *what)
{
    conservation_run_p(&lund, y0, method, rtol, atol, t_end, e_drift, p_drift,
                       what);
}

/* The general model (beta_s != beta): E and p_phi of the general form are
 * conserved as tightly as Gäfvert's; the same trajectory measured with
 * beta_s = beta drifts by orders of magnitude more, so the runs do use
 * beta_s. Quanser's workbook QUBE-Servo 2 (beta_s = 3/4 beta) and a lumped
 * set with beta_s < 0 (the Lund rig's alpha, beta, gamma, delta). */
static void test_conservation_general(void)
{
    const double m_r = 0.095, L_r = 0.085, m_p = 0.024, L_p = 0.129;
    fu_params qube;
    qube.alpha = m_r * L_r * L_r / 12 + m_p * L_r * L_r;
    qube.beta = m_p * L_p * L_p / 12 + m_p * L_p * L_p / 4;
    qube.beta_s = m_p * L_p * L_p / 4;
    qube.gamma = m_p * L_p * L_r / 2;
    qube.delta = m_p * 9.81 * L_p / 2;
    fu_params neg = lund;
    neg.beta_s = -0.5 * lund.alpha;
    const fu_params *sets[2] = { &qube, &neg };
    const char *names[2] = { "general model, Quanser's QUBE, energetic",
                             "general model, beta_s < 0, energetic" };
    const double energetic[4] = {0.4, 3.0, 2.0, -5.0};
    for (int k = 0; k < 2; k++) {
        double e, pp;
        conservation_run_p(sets[k], energetic, FU_METHOD_ADAMS, 1e-10, 1e-12,
                           20.0, &e, &pp, names[k]);
        CHECK(e < 1000 * 1e-10);
        CHECK(pp < 1000 * 1e-10);
        /* the same run, its invariants taken with beta_s = beta */
        fu_scenario sc = base_scenario();
        sc.p = *sets[k];
        memcpy(sc.y0, energetic, sizeof sc.y0);
        sc.t_end = 20.0;
        sc.dt = 0.01;
        recording r;
        if (run(&sc, &r, names[k]) == 0) {
            fu_params wrong = *sets[k];
            wrong.beta_s = wrong.beta;
            double ew, pw;
            drift(&wrong, &r, &ew, &pw);
            printf("%s: with beta_s = beta instead, drift of E %.3g, of "
                   "p_phi %.3g\n", names[k], ew, pw);
            CHECK(ew > 1e4 * e && pw > 1e4 * pp);
        }
        rec_free(&r);
    }
}

static void test_conservation(void)
{
    const double released[4] = {0.0, 0.0, PI / 2, 0.0};
    const double energetic[4] = {0.4, 3.0, 2.0, -5.0};
    double e1, p1, e2, p2, e3, p3, e4, p4, e5, p5;

    conservation_run(released, FU_METHOD_ADAMS, 1e-10, 1e-12, 100.0, &e1, &p1,
                     "released from horizontal, adams, rtol 1e-10");
    CHECK(e1 < 100 * 1e-10);
    CHECK(p1 < 100 * 1e-10);
    conservation_run(energetic, FU_METHOD_ADAMS, 1e-10, 1e-12, 100.0, &e2, &p2,
                     "energetic, adams, rtol 1e-10");
    CHECK(e2 < 1000 * 1e-10);
    CHECK(p2 < 1000 * 1e-10);
    conservation_run(energetic, FU_METHOD_BDF, 1e-10, 1e-12, 20.0, &e3, &p3,
                     "energetic, bdf, rtol 1e-10");
    CHECK(e3 < 1000 * 1e-10);
    CHECK(p3 < 1000 * 1e-10);

    /* looser tolerances must show: the drift tracks rtol */
    conservation_run(energetic, FU_METHOD_ADAMS, 1e-7, 1e-9, 100.0, &e4, &p4,
                     "energetic, adams, rtol 1e-7");
    CHECK(e4 > 30 * e2);
    CHECK(p4 > 30 * p2);
    conservation_run(released, FU_METHOD_ADAMS, 1e-7, 1e-9, 100.0, &e5, &p5,
                     "released from horizontal, adams, rtol 1e-7");
    CHECK(e5 > 30 * e1);
    CHECK(p5 > 30 * p1);
}

/* Composite Simpson over rows 0..2m of f(row) (uniform spacing h). */
typedef double (*row_fn)(const fu_scenario *sc, const fu_sample *s);

static double dissipation(const fu_scenario *sc, const fu_sample *s)
{
    return sc->fr.tau_v * s->y[1] * s->y[1] + sc->b_theta * s->y[3] * s->y[3];
}

static double input_power(const fu_scenario *sc, const fu_sample *s)
{
    (void)sc;
    return s->y[1] * s->tau_u;
}

/* Checks E(t_k) - E(0) = sign * int_0^t_k f at every even row k; returns
 * the largest error relative to delta. */
static double check_energy_integral(const fu_scenario *sc, const recording *r,
                                    row_fn f, double sign, double tol,
                                    const char *what)
{
    const fu_params *p = &sc->p;
    const fu_sample *rows = r->rows;
    double e0 = fu_model_energy(p, rows[0].y[1], rows[0].y[2], rows[0].y[3]);
    long double integral = 0;
    double worst = 0;
    for (size_t k = 2; k < r->nrows; k += 2) {
        double h = rows[k].t - rows[k - 2].t;
        integral += (long double)h / 6
                    * (f(sc, &rows[k - 2]) + 4 * f(sc, &rows[k - 1])
                       + f(sc, &rows[k]));
        double e = fu_model_energy(p, rows[k].y[1], rows[k].y[2], rows[k].y[3]);
        double err = fabs((e - e0) - sign * (double)integral) / p->delta;
        if (err > worst)
            worst = err;
    }
    if (!(worst <= tol)) {
        fprintf(stderr, "%s: energy balance error %.3g of delta, want <= %g\n",
                what, worst, tol);
        check_failures++;
    }
    printf("%s: energy balance error %.3g of delta (E changed by %.4g)\n", what,
           worst,
           fu_model_energy(p, rows[r->nrows - 1].y[1], rows[r->nrows - 1].y[2],
                           rows[r->nrows - 1].y[3]) - e0);
    return worst;
}

static void test_viscous_balance(void)
{
    fu_scenario sc = base_scenario();
    set_friction(&sc, FU_FRICTION_VISCOUS, 0.0, 0.0, 5e-4);
    sc.b_theta = 2e-5;
    sc.y0[0] = 0.0;
    sc.y0[1] = 2.0;
    sc.y0[2] = 1.0;
    sc.y0[3] = 0.0;
    sc.t_end = 10.0;
    sc.dt = 1e-3;
    recording r;
    if (run(&sc, &r, "viscous") == 0) {
        check_row_count(&sc, &r, "viscous");
        check_energy_integral(&sc, &r, dissipation, -1.0, 1e-8,
                              "viscous tau_v = 5e-4, b_theta = 2e-5");
        /* the tau_f column is the viscous torque */
        for (size_t i = 0; i < r.nrows; i += 97)
            CHECK_CLOSE(r.rows[i].tau_f, sc.fr.tau_v * r.rows[i].y[1], 1e-15,
                        1e-18);
    }
    rec_free(&r);
}

static void test_sine_input(void)
{
    fu_scenario sc = base_scenario();
    sc.in.type = FU_INPUT_SINE;
    sc.in.amplitude = 0.01;
    sc.in.frequency = 0.7;
    sc.in.phase = 0.3;
    sc.in.offset = 0.002;
    sc.y0[2] = PI - 0.5;
    sc.t_end = 10.0;
    sc.dt = 1e-3;
    recording r;
    if (run(&sc, &r, "sine input") == 0) {
        check_row_count(&sc, &r, "sine input");
        check_energy_integral(&sc, &r, input_power, 1.0, 1e-8,
                              "sine input, no friction");
        /* dp_phi/dt = tau_u: p_phi(t) - p_phi(0) in closed form */
        const fu_sample *r0 = &r.rows[0];
        double p0 = fu_model_p_phi(&sc.p, r0->y[1], r0->y[2], r0->y[3]);
        long double w = 2 * 3.141592653589793238462643383279503L * 0.7L;
        double worst = 0, scale = 0;
        for (size_t i = 0; i < r.nrows; i++) {
            const fu_sample *s = &r.rows[i];
            long double t = s->t;
            long double want = sc.in.amplitude
                               * (cosl(sc.in.phase) - cosl(w * t + sc.in.phase))
                               / w + sc.in.offset * t;
            double got = fu_model_p_phi(&sc.p, s->y[1], s->y[2], s->y[3]) - p0;
            double sv = sin(s->y[2]);
            scale = fmax(scale, fabs((sc.p.alpha + sc.p.beta * sv * sv) * s->y[1])
                                + fabs(sc.p.gamma * cos(s->y[2]) * s->y[3]));
            worst = fmax(worst, fabs(got - (double)want));
            /* the tau_u column is the input */
            CHECK_CLOSE(s->tau_u, sc.in.offset + sc.in.amplitude
                        * sin((double)(w * t) + sc.in.phase), 1e-13, 1e-16);
        }
        printf("sine input: p_phi - p_phi(0) vs closed form, error %.3g of "
               "its scale %.3g\n", worst / scale, scale);
        CHECK(worst <= 1e-8 * scale);
    }
    rec_free(&r);
}

int main(void)
{
    test_conservation();
    test_conservation_general();
    test_viscous_balance();
    test_sine_input();
    return check_done();
}
