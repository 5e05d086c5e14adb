/* What a run computes that the loader does not (issue 12, "the loader
 * loads"):
 * - fu_control_resolve: designed gains equal eq. (40)/(41) typed here from
 *   MODEL.md in long double (test_control.c checks the poles they place);
 *   with a motor the voltage gains give, through the motor, exactly the
 *   torque of the designed gains (back-EMF compensated); given gains stay
 *   as given; resolving twice gives the same L.
 * - the loader stores the poles and leaves L zero; a run resolves its own
 *   copy (its rows are those of the resolved gains given as gains, bit for
 *   bit, and not those of L = 0), leaving the scenario unchanged.
 * - the loader leaves a multisine unprepared (no extrema) however long
 *   t_end is, and describe works on it; a run prepares its own copy: the
 *   solver stops at each extremum (at least as many steps as extrema), the
 *   rows equal those of a run of an input the test prepared itself, and
 *   the scenario still has no extrema afterwards. A delayed sine's rows
 *   before the delay hold u(0-), which only its preparation provides. */
#include "record.h"

#include "furuta/control.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The QUBE-Servo 2's motor (scenarios/qube-servo2.ini). */
#define R_M 8.4
#define K_T 0.042
#define K_M 0.042

typedef struct pole_case {
    fu_about about;
    double w1, zeta1, w2, zeta2;
} pole_case;

static const pole_case pole_cases[] = {
    {FU_ABOUT_UPRIGHT, 10, 0.7, 5, 0.9},
    {FU_ABOUT_HANGING, 5, 0.5, 9, 0.8},
    {FU_ABOUT_UPRIGHT, 3, 0.0, 12, 1.0},
};

/* Eqs. (40) upright and (41) hanging, as MODEL.md writes them. */
static void eq40_41(const fu_params *p, const pole_case *pc, long double L[4])
{
    const long double a = p->alpha, b = p->beta, g = p->gamma, d = p->delta;
    const long double k = a * b - g * g;
    const long double w1 = pc->w1, z1 = pc->zeta1, w2 = pc->w2, z2 = pc->zeta2;
    const long double s = pc->about == FU_ABOUT_UPRIGHT ? 1 : -1;
    L[0] = -s * (k / d) * w1 * w1 * w2 * w2;
    L[1] = -s * 2 * (k / d) * w1 * w2 * (w1 * z2 + w2 * z1);
    L[2] = -a * d / g
           - s * (k / g) * (s * (b / d) * w1 * w1 * w2 * w2 + w1 * w1
                            + w2 * w2 + 4 * w1 * w2 * z1 * z2);
    L[3] = -s * 2 * (k / g) * (s * (b / d) * w1 * w1 * w2 * z2
                               + s * (b / d) * w1 * w2 * w2 * z1 + w1 * z1
                               + w2 * z2);
}

static fu_control designed_control(const pole_case *pc)
{
    fu_control c;
    memset(&c, 0, sizeof c);
    c.law = FU_LAW_FEEDBACK;
    c.about = pc->about;
    c.designed = 1;
    c.w1 = pc->w1;
    c.zeta1 = pc->zeta1;
    c.w2 = pc->w2;
    c.zeta2 = pc->zeta2;
    return c;
}

static double rel_max_diff(const double *got, const long double *want)
{
    double err = 0, norm = 0;
    for (int j = 0; j < 4; j++) {
        err = fmax(err, fabs((double)(got[j] - want[j])));
        norm = fmax(norm, fabs((double)want[j]));
    }
    return err / norm;
}

static void test_resolve_torque_gains(void)
{
    for (size_t n = 0; n < sizeof pole_cases / sizeof *pole_cases; n++) {
        const pole_case *pc = &pole_cases[n];
        const int up = pc->about == FU_ABOUT_UPRIGHT;
        fu_control c = designed_control(pc);
        fu_control_resolve(&c, &lund);
        long double want[4];
        eq40_41(&lund, pc, want);
        const double gain_err = rel_max_diff(c.L, want);

        printf("resolve %s (%g %g %g %g): gains vs eq. (%s) %.3g\n",
               up ? "upright" : "hanging", pc->w1, pc->zeta1, pc->w2,
               pc->zeta2, up ? "40" : "41", gain_err);
        CHECK(gain_err < 1e-14);

        /* resolving again computes the same L, not a rescaled one */
        fu_control again = c;
        fu_control_resolve(&again, &lund);
        CHECK(memcmp(again.L, c.L, sizeof c.L) == 0);
    }
}

/* With a motor, u = -L_volts x through tau_u = k_t (u - k_m phidot) / R_m
 * is the designed torque -L x, at any state. */
static void test_resolve_volts(void)
{
    for (size_t n = 0; n < sizeof pole_cases / sizeof *pole_cases; n++) {
        const pole_case *pc = &pole_cases[n];
        fu_control torque = designed_control(pc);
        fu_control_resolve(&torque, &lund);
        fu_control volts = designed_control(pc);
        volts.R_m = R_M;
        volts.k_t = K_T;
        volts.k_m = K_M;
        fu_control_resolve(&volts, &lund);

        /* the conversion, gain by gain */
        for (int j = 0; j < 4; j++) {
            const double want = torque.L[j] * R_M / K_T - (j == 1 ? K_M : 0);
            CHECK_CLOSE(volts.L[j], want, 4 * DBL_EPSILON, 0.0);
        }

        /* the torque through the motor, at states around the equilibrium */
        const double theta0 = pc->about == FU_ABOUT_UPRIGHT ? 0.0 : PI;
        double worst = 0;
        for (int s = 0; s < 16; s++) {
            const double y[4] = {0.3 * sin(s), 2.0 * cos(3.0 * s),
                                 theta0 + 0.2 * sin(5.0 * s),
                                 1.5 * cos(7.0 * s)};
            fu_ctl_state st;
            fu_control_init(&volts, &st, &lund, y, 0.0);
            const double u = fu_control_u(&volts, &st, &lund, 0.0, y);
            const double tau = fu_control_torque(&volts, u, y[1]);
            const long double dx[4] = {y[0], y[1], y[2] - theta0, y[3]};
            long double want = 0, scale = 0;
            for (int j = 0; j < 4; j++) {
                want -= torque.L[j] * dx[j];
                scale += fabsl(torque.L[j] * dx[j]);
            }
            worst = fmax(worst, fabs((double)((tau - want) / scale)));
        }
        printf("resolve volts (%g %g %g %g): torque through the motor vs "
               "the designed torque %.3g\n", pc->w1, pc->zeta1, pc->w2,
               pc->zeta2, worst);
        CHECK(worst < 1e-13);
    }

    /* given gains are already in u's units: left alone, with a motor too */
    fu_control given;
    memset(&given, 0, sizeof given);
    given.law = FU_LAW_FEEDBACK;
    const double L[4] = {-1.5, -2.25, -30.125, -3.0625};
    memcpy(given.L, L, sizeof L);
    given.w1 = 10;   /* poles ignored when not designed */
    given.zeta1 = 0.7;
    given.w2 = 5;
    given.zeta2 = 0.9;
    given.R_m = R_M;
    given.k_t = K_T;
    given.k_m = K_M;
    fu_control_resolve(&given, &lund);
    CHECK(memcmp(given.L, L, sizeof L) == 0);
}

static int load_text(const char *text, const char *const *sets, int nsets,
                     fu_scenario *sc)
{
    FILE *in = fmemopen((void *)text, strlen(text), "r");
    if (in == NULL) {
        perror("fmemopen");
        check_failures++;
        return -1;
    }
    fu_error err;
    fu_error_clear(&err);
    const int rc = fu_scenario_load_stream(in, "case.ini", sets, nsets, sc,
                                           &err);
    fclose(in);
    if (rc != 0) {
        fprintf(stderr, "loading failed: %s\n", err.msg);
        check_failures++;
    }
    return rc;
}

static int same_rows(const recording *a, const recording *b)
{
    if (a->nrows != b->nrows)
        return 0;
    for (size_t i = 0; i < a->nrows; i++) {
        const fu_sample *x = &a->rows[i], *y = &b->rows[i];
        if (x->t != y->t || x->tau_u != y->tau_u || x->u != y->u
            || memcmp(x->y, y->y, sizeof x->y) != 0)
            return 0;
    }
    return 1;
}

#define LUND_MODEL "[model]\nalpha = 0.0033472\nbeta = 0.003885234375\n" \
                   "gamma = 0.002487890625\ndelta = 0.097624828125\n"

/* A designed feedback with a motor: the loader leaves L zero, the run
 * resolves its own copy. */
static void test_loaded_gains(void)
{
    static const char text[] = LUND_MODEL
        "[initial]\ntheta = 0.05\n"
        "[input]\ntype = feedback\nomega1 = 10\nzeta1 = 0.7\nomega2 = 5\n"
        "zeta2 = 0.9\n"
        "[motor]\nR_m = 8.4\nk_t = 0.042\nk_m = 0.042\n"
        "[solver]\nt_end = 0.5\n[output]\ndt = 0.01\n";
    fu_scenario sc;
    if (load_text(text, NULL, 0, &sc) != 0)
        return;
    CHECK(sc.ctl.designed == 1);
    CHECK(sc.ctl.L[0] == 0 && sc.ctl.L[1] == 0 && sc.ctl.L[2] == 0
          && sc.ctl.L[3] == 0);
    CHECK(sc.ctl.w1 == 10 && sc.ctl.zeta1 == 0.7 && sc.ctl.w2 == 5
          && sc.ctl.zeta2 == 0.9);

    /* the same controller given its resolved gains */
    fu_scenario given = sc;
    fu_control_resolve(&given.ctl, &given.p);
    given.ctl.designed = 0;
    fu_control by_hand = designed_control(&pole_cases[0]);
    by_hand.R_m = R_M;
    by_hand.k_t = K_T;
    by_hand.k_m = K_M;
    fu_control_resolve(&by_hand, &lund);
    CHECK(memcmp(given.ctl.L, by_hand.L, sizeof by_hand.L) == 0);
    /* what the loaded L (zero) would do */
    fu_scenario unresolved = sc;
    unresolved.ctl.designed = 0;

    recording r, rg, ru;
    const int ok = run(&sc, &r, "designed, loaded") == 0;
    const int okg = run(&given, &rg, "resolved gains given") == 0;
    const int oku = run(&unresolved, &ru, "L = 0") == 0;
    if (ok && okg && oku) {
        CHECK(same_rows(&r, &rg));
        CHECK(!same_rows(&r, &ru));
        /* balanced: the pendulum is back near upright */
        CHECK(fabs(r.rows[r.nrows - 1].y[2]) < 0.01);
    }
    /* the run worked on its own copy */
    CHECK(sc.ctl.L[0] == 0 && sc.ctl.L[1] == 0 && sc.ctl.L[2] == 0
          && sc.ctl.L[3] == 0);
    rec_free(&r);
    rec_free(&rg);
    rec_free(&ru);
    fu_scenario_free(&sc);
}

/* A multisine of 32 components up to 16 Hz, the pendulum hanging at rest
 * and a tiny amplitude: the state stays far below atol, so without stops
 * the solver would take a few long steps. */
#define MULTISINE LUND_MODEL \
    "[initial]\ntheta = 3.141592653589793\n" \
    "[input]\ntype = multisine\namplitude = 1e-15\nfrequencies = " \
    "0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, " \
    "8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, " \
    "15.5, 16\n" \
    "[solver]\nrtol = 1e-6\natol = 1e-6\n"

static void test_loaded_multisine(void)
{
    /* the longest run the limit allows: 2 * 16 Hz * 312500 s = 1e7
     * extrema, which loading does not compute */
    static const char text[] = MULTISINE "t_end = 312500\n";
    fu_scenario sc;
    if (load_text(text, NULL, 0, &sc) != 0)
        return;
    CHECK(sc.in.extrema == NULL && sc.in.nextrema == 0);
    char *buf = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&buf, &len);
    CHECK(out != NULL);
    if (out) {
        CHECK(fu_scenario_describe(out, &sc) == 0);
        CHECK(fclose(out) == 0);
        CHECK(buf != NULL && strstr(buf, "t_end = 312500\n") != NULL);
        CHECK(buf != NULL && strstr(buf, "type = multisine\n") != NULL);
    }
    free(buf);
    fu_scenario_free(&sc);

    /* a run of 10 s prepares its own copy */
    static const char short_run[] = MULTISINE "t_end = 10\n[output]\ndt = 1\n";
    if (load_text(short_run, NULL, 0, &sc) != 0)
        return;
    CHECK(sc.in.extrema == NULL && sc.in.nextrema == 0);
    fu_scenario prepared = sc;
    fu_error err;
    fu_error_clear(&err);
    prepared.in.extrema = NULL;
    CHECK(fu_input_prepare(&prepared.in, prepared.t_end, &err) == 0);
    recording r, rp;
    const int ok = run(&sc, &r, "multisine, loaded") == 0;
    const int okp = run(&prepared, &rp, "multisine, prepared here") == 0;
    if (ok && okp) {
        printf("multisine on [0, 10]: %zu extrema, %ld solver steps\n",
               prepared.in.nextrema, r.stats.steps);
        CHECK(prepared.in.nextrema > 100);
        CHECK(r.stats.steps >= (long)prepared.in.nextrema);
        CHECK(r.stats.steps == rp.stats.steps);
        CHECK(same_rows(&r, &rp));
    }
    CHECK(sc.in.extrema == NULL && sc.in.nextrema == 0);
    rec_free(&r);
    rec_free(&rp);
    free(prepared.in.extrema);
    fu_scenario_free(&sc);
}

/* A delayed sine: before t = delay the run applies u(0-) = sin(phase),
 * which the delay's preparation sets up (unprepared, the sine would be
 * evaluated at t - delay < 0). */
static void test_loaded_delay(void)
{
    static const char text[] = LUND_MODEL
        "[initial]\ntheta = 3.141592653589793\n"
        "[input]\ntype = sine\namplitude = 0.01\nfrequency = 2\n"
        "phase = 0.5\ndelay = 0.25\n"
        "[solver]\nt_end = 0.5\n[output]\ndt = 0.0625\n"
        "columns = t,tau_u\n";
    fu_scenario sc;
    if (load_text(text, NULL, 0, &sc) != 0)
        return;
    recording r;
    if (run(&sc, &r, "delayed sine, loaded") == 0) {
        size_t before = 0;
        for (size_t i = 0; i < r.nrows; i++) {
            const double t = r.rows[i].t;
            const double want = t < 0.25
                ? 0.01 * sin(0.5)
                : 0.01 * sin(2.0 * PI * 2.0 * (t - 0.25) + 0.5);
            before += t < 0.25;
            CHECK_CLOSE(r.rows[i].tau_u, want, 1e-12, 1e-17);
        }
        CHECK(before == 4);
    }
    rec_free(&r);
    fu_scenario_free(&sc);
}

int main(void)
{
    test_resolve_torque_gains();
    test_resolve_volts();
    test_loaded_gains();
    test_loaded_multisine();
    test_loaded_delay();
    return check_done();
}
