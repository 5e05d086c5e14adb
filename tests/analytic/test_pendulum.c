/* Friction on the pendulum joint, and both joints together, through
 * fu_sim_run at the default tolerances (rtol 1e-10, atol 1e-12).
 *
 * (1) Coulomb decay of the pendulum alone (gamma = 0: the arm at rest feels
 *     nothing, phiddot = 0 exactly, and beta psi'' = -delta sin(psi) - F_p
 *     with psi = theta - pi). Linearised, each half swing is a harmonic
 *     half period pi/omega, omega = sqrt(delta/beta), about the shifted
 *     centre -sgn(psi') tau_c/delta, so the turning points are exactly
 *         psi_k = (-1)^k (A - k d),  t_k = k pi/omega,  d = 2 tau_c/delta,
 *     and with coulomb the pendulum sticks at the first turning point with
 *     |delta sin(psi_k)| <= tau_c. At A = 1e-4 the nonlinear correction to
 *     the period (A^2/16) is below 1e-9. The solver's error is relative to
 *     theta ~ pi, not to psi: rtol pi = 3e-10 rad on psi ~ 1e-4, so psi_k
 *     is checked to 1e-4 d (1e-9 rad) and t_k, where thetadot crosses 0
 *     with slope omega^2 |psi_k -+ d/2|, to 1e-7 relative.
 * (2) The same at A = 0.6 (nonlinear) with stiction: between turning points
 *     psi_a, psi_b the energy beta psi'^2/2 - delta cos(psi) falls by
 *     tau_c |psi_a - psi_b|, so delta (cos psi_b - cos psi_a) =
 *     tau_c (|psi_a| + |psi_b|) fixes each next turning point exactly (solved
 *     by Newton in long double); the pendulum sticks at the first one where
 *     |delta sin(psi)| <= tau_s and stays there bit for bit. Checked to
 *     1e-8 rad (30 times rtol pi, over up to a dozen restarts).
 * (3) Both joints stuck (the Lund rig at rest, pendulum near hanging), a
 *     ramp on the arm: the arm's constraint torque is tau_u (eq. S4), so it
 *     breaks away at t_b = tau_s/slope exactly; the pendulum stays stuck
 *     (theta and thetadot exactly constant) and the arm moves alone,
 *     D11 phiddot = tau_u - tau_c (eq. S1, D11 = alpha + beta_s sin^2 theta0
 *     constant), phi = phi0 + (slope (t-t_b)^3/6 + (tau_s - tau_c)
 *     (t-t_b)^2/2)/D11, until the pendulum's constraint torque (S3)
 *     F_p(t) = delta s + beta_s c s phidot^2 - gamma c phiddot reaches
 *     tau_s_theta (its root found by bisection here): breakaway_theta there.
 *     And the case where the arm's breakaway itself lifts |F_p| over the
 *     level: both break away at t_b, the arm's event first.
 * (4) Invariant: the Lund rig with stiction on both joints under a sine
 *     torque sticks and slips on both joints; throughout,
 *     E(t) - E(0) = work_u - work_f (to 2e-9 J), work_f never decreases,
 *     and every stuck stretch holds its joint exactly still; also with
 *     beta_s = 0.6 beta (the general model: (S1) and (S3) take beta_s). */
#include "record.h"

#include <float.h>
#include <math.h>
#include <string.h>

static const fu_params decoupled = {0.0033472, 0.003885234375, 0.0,
                                    0.097624828125, 0.003885234375};

static fu_scenario pendulum_scenario(const fu_params *p,
                                     fu_friction_model model, double tau_c,
                                     double tau_s, double theta0,
                                     double t_end)
{
    fu_scenario sc = base_scenario();
    sc.p = *p;
    sc.frp.model = model;
    sc.frp.tau_c = tau_c;
    sc.frp.tau_s = model == FU_FRICTION_COULOMB ? tau_c : tau_s;
    sc.y0[2] = theta0;
    sc.t_end = t_end;
    sc.events = 1;
    const char *why;
    if (fu_csv_parse_columns("t,phi,phidot,theta,thetadot,tau_u,tau_f,mode,"
                             "energy,tau_f_theta,mode_theta,work_f,work_u",
                             sc.cols, &sc.ncols, &why) != 0) {
        fprintf(stderr, "columns rejected: %s\n", why);
        check_failures++;
    }
    return sc;
}

/* The row written at event i (rows at events follow the switch). */
static const fu_sample *event_row(const recording *r, size_t i)
{
    for (size_t k = 0; k < r->nrows; k++)
        if (r->rows[k].t == r->events[i].t)
            return &r->rows[k];
    return NULL;
}

static int is_cause(const rec_event *e, const char *cause)
{
    return strcmp(e->cause, cause) == 0;
}

/* Rows from the first at or after t0 hold theta == theta_stop, thetadot ==
 * 0, mode_theta 0 exactly (up to t1). */
static void check_pendulum_still(const recording *r, double t0, double t1,
                                 double theta_stop, const char *what)
{
    size_t bad = 0;
    for (size_t i = 0; i < r->nrows; i++) {
        const fu_sample *s = &r->rows[i];
        if (s->t < t0 || s->t > t1)
            continue;
        if (!(s->y[2] == theta_stop && s->y[3] == 0.0 && s->mode_theta == 0)
            && bad++ < 3) {
            fprintf(stderr, "%s: t = %.17g: theta %.17g (stuck at %.17g), "
                    "thetadot %.3g, mode_theta %d\n", what, s->t, s->y[2],
                    theta_stop, s->y[3], s->mode_theta);
            check_failures++;
        }
    }
}

/* (1) */
static void test_linear_decay(void)
{
    const double delta = decoupled.delta, beta = decoupled.beta;
    const double A = 1e-4, d = A / 10.3, tau_c = d * delta / 2;
    const double omega = sqrt(delta / beta);
    fu_scenario sc = pendulum_scenario(&decoupled, FU_FRICTION_COULOMB, tau_c,
                                       0, PI + A, 8.0);
    recording r;
    if (run(&sc, &r, "linear decay") != 0)
        return;
    check_row_count(&sc, &r, "linear decay");
    /* 9 reversals, then it sticks at the 10th turning point, 0.3 d out */
    CHECK(r.nevents == 10);
    for (size_t k = 1; k <= r.nevents && k <= 10; k++) {
        const rec_event *e = &r.events[k - 1];
        const fu_sample *s = event_row(&r, k - 1);
        CHECK(is_cause(e, k < 10 ? "reversal_theta" : "stick_theta"));
        CHECK_CLOSE(e->t, k * PI / omega, 1e-7, 0);
        const double psi = (k % 2 ? -1.0 : 1.0) * (A - (double)k * d);
        CHECK(s != NULL);
        if (s != NULL)
            CHECK_CLOSE(s->y[2] - PI, psi, 0, 1e-4 * d);
        CHECK(s == NULL || s->y[3] == 0.0);
    }
    if (r.nevents == 10) {
        const fu_sample *s = event_row(&r, 9);
        check_pendulum_still(&r, r.events[9].t, sc.t_end, s->y[2],
                             "linear decay");
    }
    /* the arm never moves: gamma = 0 */
    for (size_t i = 0; i < r.nrows; i++)
        CHECK(r.rows[i].y[0] == 0.0 && r.rows[i].y[1] == 0.0);
    rec_free(&r);
}

/* The next turning point after psi_a: delta (cos psi_b - cos psi_a) =
 * tau_c (|psi_a| + |psi_b|), psi_b of the other sign. */
static long double next_turn(long double psi_a, long double delta,
                             long double tau_c)
{
    const long double sg = psi_a > 0 ? -1 : 1;
    long double x = -psi_a;   /* |psi_b| = x * sg ... Newton on b = sg x */
    long double b = sg * fabsl(psi_a);
    for (int i = 0; i < 60; i++) {
        const long double f = delta * (cosl(b) - cosl(psi_a))
                              - tau_c * (fabsl(psi_a) + fabsl(b));
        const long double df = -delta * sinl(b) - tau_c * sg;
        const long double step = f / df;
        b -= step;
        if (fabsl(step) < 1e-30L)
            break;
    }
    (void)x;
    return b;
}

/* (2) */
static void test_nonlinear_decay(void)
{
    const double delta = decoupled.delta;
    const double tau_c = 0.004, tau_s = 0.02, A = 0.6;
    fu_scenario sc = pendulum_scenario(&decoupled, FU_FRICTION_STICTION,
                                       tau_c, tau_s, PI + A, 20.0);
    recording r;
    if (run(&sc, &r, "nonlinear decay") != 0)
        return;
    /* the predicted turning points: stop where |delta sin| <= tau_s */
    long double psi = A;
    size_t n = 0;
    long double turns[64];
    while (n < 64) {
        psi = next_turn(psi, delta, tau_c);
        turns[n++] = psi;
        if (fabsl(delta * sinl(psi)) <= tau_s)
            break;
    }
    CHECK(n > 3 && n < 64);
    CHECK(r.nevents == n);
    for (size_t k = 0; k < n && k < r.nevents; k++) {
        const fu_sample *s = event_row(&r, k);
        CHECK(is_cause(&r.events[k], k + 1 < n ? "reversal_theta"
                                               : "stick_theta"));
        if (s != NULL)
            CHECK_CLOSE(s->y[2] - PI, (double)turns[k], 0, 1e-8);
    }
    if (r.nevents == n && n > 0) {
        const fu_sample *s = event_row(&r, n - 1);
        check_pendulum_still(&r, r.events[n - 1].t, sc.t_end, s->y[2],
                             "nonlinear decay");
        /* stuck with gravity below the breakaway level, but above the
         * Coulomb level at the turning point before */
        CHECK(fabs(delta * sin(s->y[2])) <= tau_s);
        CHECK(fabsl(delta * sinl(turns[n - 2])) > tau_s);
    }
    rec_free(&r);
}

/* (3): F_p(t) of (S3) with the arm slipping forward from t_b. */
typedef struct ramp_case {
    double slope, tau_c, tau_s, tau_c_p, tau_s_p, theta0;
} ramp_case;

static long double ramp_phidot(const ramp_case *c, long double D11,
                               long double t_b, long double t)
{
    const long double u = t - t_b;
    return (c->slope * u * u / 2 + (c->tau_s - c->tau_c) * u) / D11;
}

static long double ramp_pend_torque(const ramp_case *c, long double t_b,
                                    long double t)
{
    const long double s = sinl(c->theta0), co = cosl(c->theta0);
    const long double D11 = lund.alpha + lund.beta * s * s;
    const long double phiddot = (c->slope * t - c->tau_c) / D11;
    const long double w = ramp_phidot(c, D11, t_b, t);
    return lund.delta * s + lund.beta * co * s * w * w
           - lund.gamma * co * phiddot;
}

static void test_both_stuck_ramp(const ramp_case *c, int both_at_once,
                                 const char *what)
{
    fu_params p = lund;
    p.beta_s = p.beta;
    fu_scenario sc = pendulum_scenario(&p, FU_FRICTION_STICTION, c->tau_c_p,
                                       c->tau_s_p, c->theta0, 3.0);
    set_friction(&sc, FU_FRICTION_STICTION, c->tau_c, c->tau_s, 0);
    sc.in.type = FU_INPUT_RAMP;
    sc.in.start = 0;
    sc.in.slope = c->slope;
    recording r;
    if (run(&sc, &r, what) != 0)
        return;
    const long double t_b = (long double)c->tau_s / c->slope;
    /* the pendulum's breakaway: F_p reaches tau_s_p, by bisection */
    long double lo = t_b, hi = sc.t_end, t_p = -1;
    if (!both_at_once && ramp_pend_torque(c, t_b, hi) > c->tau_s_p) {
        for (int i = 0; i < 200; i++) {
            const long double mid = (lo + hi) / 2;
            if (ramp_pend_torque(c, t_b, mid) > c->tau_s_p)
                hi = mid;
            else
                lo = mid;
        }
        t_p = (lo + hi) / 2;
    }
    CHECK(r.nevents >= 2);
    if (r.nevents < 2) {
        rec_free(&r);
        return;
    }
    CHECK(is_cause(&r.events[0], "breakaway") && r.events[0].to == 1);
    CHECK_CLOSE(r.events[0].t, (double)t_b, 1e-12, 0);
    CHECK(is_cause(&r.events[1], "breakaway_theta"));
    CHECK(r.events[1].to == 1);
    if (both_at_once)
        CHECK(r.events[1].t == r.events[0].t);
    else
        CHECK_CLOSE(r.events[1].t, (double)t_p, 1e-9, 0);
    /* before t_b nothing moves; until the pendulum's breakaway it is
     * still and the arm follows the closed form */
    check_pendulum_still(&r, 0, r.events[1].t - 1e-12, c->theta0, what);
    const long double s = sinl(c->theta0);
    const long double D11 = lund.alpha + lund.beta * s * s;
    double worst = 0;
    for (size_t i = 0; i < r.nrows; i++) {
        const fu_sample *row = &r.rows[i];
        if (row->t < (double)t_b) {
            CHECK(row->y[0] == 0.0 && row->y[1] == 0.0 && row->mode == 0);
            CHECK_CLOSE(row->tau_f, row->tau_u, 0, 0);   /* (S4) */
            CHECK_CLOSE(row->tau_f_theta, lund.delta * sin(c->theta0),
                        0, 1e-17);
        } else if (row->t < r.events[1].t) {
            const long double u = row->t - t_b;
            const long double phi = (c->slope * u * u * u / 6
                                     + (c->tau_s - c->tau_c) * u * u / 2)
                                    / D11;
            worst = fmax(worst, fabs(row->y[0] - (double)phi));
            CHECK_CLOSE(row->tau_f_theta,
                        (double)ramp_pend_torque(c, t_b, row->t), 0, 1e-12);
        }
    }
    if (!(worst < 1e-9)) {
        fprintf(stderr, "%s: phi off the closed form by %.3g\n", what, worst);
        check_failures++;
    }
    rec_free(&r);
}

/* (4); beta_s_ratio = beta_s / beta (1: Gäfvert's rods) */
static void test_power_balance(double beta_s_ratio)
{
    fu_params p = lund;
    p.beta_s = p.beta * beta_s_ratio;
    fu_scenario sc = pendulum_scenario(&p, FU_FRICTION_STICTION, 0.0015,
                                       0.003, PI - 0.3, 10.0);
    set_friction(&sc, FU_FRICTION_STICTION, 0.01, 0.015, 0.0005);
    sc.b_theta = 0.0001;
    sc.in.type = FU_INPUT_SINE;
    sc.in.amplitude = 0.02;
    sc.in.frequency = 0.7;
    recording r;
    if (run(&sc, &r, "power balance") != 0)
        return;
    int stick[2] = {0, 0}, breakaway[2] = {0, 0};
    for (size_t i = 0; i < r.nevents; i++) {
        stick[0] += is_cause(&r.events[i], "stick");
        stick[1] += is_cause(&r.events[i], "stick_theta");
        breakaway[0] += is_cause(&r.events[i], "breakaway");
        breakaway[1] += is_cause(&r.events[i], "breakaway_theta");
    }
    fprintf(stderr, "power balance: %d/%d arm stick/breakaway, %d/%d "
            "pendulum\n", stick[0], breakaway[0], stick[1], breakaway[1]);
    CHECK(stick[0] >= 2 && breakaway[0] >= 2);
    CHECK(stick[1] >= 1 && breakaway[1] >= 1);
    const double E0 = fu_model_energy(&p, sc.y0[1], sc.y0[2], sc.y0[3]);
    double worst = 0, prev_work = 0;
    for (size_t i = 0; i < r.nrows; i++) {
        const fu_sample *s = &r.rows[i];
        const double E = fu_model_energy(&p, s->y[1], s->y[2], s->y[3]);
        worst = fmax(worst, fabs(E - E0 - (s->work_u - s->work_f)));
        CHECK(s->work_f >= prev_work - 1e-15);
        prev_work = s->work_f;
    }
    fprintf(stderr, "power balance: max |E - E0 - work_u + work_f| = %.3g J "
            "(work_f %.6g J)\n", worst, prev_work);
    CHECK(worst < 2e-9);
    CHECK(prev_work > 1e-3);
    /* stuck stretches hold still: consecutive rows both stuck */
    for (size_t i = 1; i < r.nrows; i++) {
        const fu_sample *a = &r.rows[i - 1], *b = &r.rows[i];
        if (a->mode_theta == 0 && b->mode_theta == 0 && b->t > a->t)
            CHECK(a->y[2] == b->y[2] && b->y[3] == 0.0);
        if (a->mode == 0 && b->mode == 0 && b->t > a->t)
            CHECK(a->y[0] == b->y[0] && b->y[1] == 0.0);
    }
    rec_free(&r);
}

int main(void)
{
    test_linear_decay();
    test_nonlinear_decay();
    const ramp_case later = {0.01, 0.01, 0.015, 0.002, 0.004, PI + 0.02};
    test_both_stuck_ramp(&later, 0, "ramp, pendulum later");
    const ramp_case at_once = {0.01, 0.01, 0.015, 0.002, 0.004, PI - 0.02};
    test_both_stuck_ramp(&at_once, 1, "ramp, both at once");
    test_power_balance(1.0);
    test_power_balance(0.6);   /* a rigid body: D11 = alpha + beta_s s^2 */
    return check_done();
}
