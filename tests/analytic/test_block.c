/* Closed forms for the arm with friction, through fu_sim_run at the default
 * tolerances (rtol 1e-10, atol 1e-12).
 *
 * With gamma = 0 the pendulum does not push on the arm (tau_stick = tau_u),
 * and hanging at rest (theta = pi, thetadot = 0) it stays there: sin(pi) in
 * double is 1.2e-16, so the arm's inertia alpha + beta sin^2 is alpha to
 * double precision, and with |phidot| < sqrt(delta/beta) = 5.01 rad/s the
 * hanging position is stable (MODEL.md, eqs. 25-26). The arm is then a block
 * of inertia alpha:
 *     alpha phiddot = tau_u - sigma tau_c - tau_v phidot,  sigma = sgn(phidot).
 * (1) slipping to a stop under a constant torque, |tau_u| below the
 *     breakaway level. With tau_v = 0, a = (tau_u - sigma tau_c)/alpha:
 *         phidot = phidot0 + a t,  t_stop = -phidot0/a,  phi_stop = phi0 + phidot0 t_stop/2.
 *     With tau_v > 0, lambda = tau_v/alpha, w = (tau_u - sigma tau_c)/tau_v:
 *         phidot = w + (phidot0 - w) e^(-lambda t)
 *         phi    = phi0 + w t + (phidot0 - w) (1 - e^(-lambda t))/lambda
 *         t_stop     = ln((phidot0 - w)/(-w))/lambda
 *                = (alpha/tau_v) ln((tau_v phidot0 + tau_c - tau_u)/(tau_c - tau_u))
 *     (sigma = +1), phi_stop = phi(t_stop) = phi0 + alpha phidot0/tau_v + w t_stop.
 *     The stick event at t_stop, and from then on phi == phi_stop, phidot == 0
 *     exactly at every row, and no further event.
 * (2) breakaway under a ramp tau_u = slope (t - start) from rest: at
 *     t_b = start + L/slope (L the breakaway level: tau_s for stiction,
 *     tau_c for coulomb), then with tau_v = 0 and sigma = sgn(slope)
 *         phi = phi0 + (slope (t - t_b)^3/6 + sigma (L - tau_c) (t - t_b)^2/2)/alpha.
 * (3) the Lund rig (gamma != 0), stiction so strong that |tau_stick| < tau_s
 *     throughout: phi and phidot stay exactly at their initial values, no
 *     event, and the pendulum is a simple pendulum: beta thetadot^2/2 +
 *     delta cos(theta) stays constant (to 200 rtol of delta over 20 s of a
 *     swing through the bottom, thetadot up to 8.8 rad/s).
 * (4) coulomb from phidot0 with no input and tau_v = 0 sticks at
 *     t_stop = alpha phidot0/tau_c; with [output] events the row written at the
 *     event has phidot == 0 and mode 0.
 * (5) the Lund rig released from horizontal with Table 3 stiction: no creep
 *     (phi constant and phidot == 0 across every stuck stretch), E never
 *     grows (friction only dissipates), events strictly ordered. */
#include "record.h"

#include <float.h>
#include <math.h>
#include <string.h>

static const fu_params block = {0.0033472, 0.003885234375, 0.0,
                                0.097624828125, 0.003885234375};

#define REL 1e-9

typedef struct slip_case {
    const char *name;
    fu_friction_model model;
    double tau_c, tau_s, tau_v, tau_u, phi0, phidot0, t_end;
} slip_case;

/* The closed-form slipping block of (1): phi and phidot at t. */
static void block_slip(const slip_case *c, long double t, long double *phi,
                       long double *phidot)
{
    long double alpha = block.alpha, sigma = c->phidot0 > 0 ? 1 : -1;
    long double drive = c->tau_u - sigma * c->tau_c;
    if (c->tau_v == 0) {
        long double a = drive / alpha;
        *phidot = c->phidot0 + a * t;
        *phi = c->phi0 + c->phidot0 * t + a * t * t / 2;
    } else {
        long double lambda = c->tau_v / alpha, w = drive / c->tau_v;
        long double decay = -expm1l(-lambda * t);    /* 1 - e^(-lambda t) */
        *phidot = c->phidot0 - (c->phidot0 - w) * decay;
        *phi = c->phi0 + w * t + (c->phidot0 - w) * decay / lambda;
    }
}

static long double block_stop_time(const slip_case *c)
{
    long double alpha = block.alpha, sigma = c->phidot0 > 0 ? 1 : -1;
    long double drive = c->tau_u - sigma * c->tau_c;
    if (c->tau_v == 0)
        return -c->phidot0 * alpha / drive;
    long double lambda = c->tau_v / alpha, w = drive / c->tau_v;
    return log1pl(c->phidot0 / -w) / lambda;   /* ln((phidot0 - w)/(-w)) */
}

static fu_scenario block_scenario(fu_friction_model model, double tau_c,
                                  double tau_s, double tau_v, double phi0,
                                  double phidot0, double t_end)
{
    fu_scenario sc = base_scenario();
    sc.p = block;
    set_friction(&sc, model, tau_c, tau_s, tau_v);
    sc.y0[0] = phi0;
    sc.y0[1] = phidot0;
    sc.y0[2] = PI;
    sc.y0[3] = 0.0;
    sc.t_end = t_end;
    return sc;
}

/* The hanging pendulum stays put: exactly it would move by 1e-16, the
 * integrator lets it wander by its absolute tolerance (atol = 1e-12) per
 * step; 1e-9 is far below anything that could change the arm's inertia
 * (beta sin^2 ~ 1e-21) or couple to it. */
static void check_hanging(const recording *r, const char *what)
{
    double worst = 0;
    for (size_t i = 0; i < r->nrows; i++)
        worst = fmax(worst, fabs(r->rows[i].y[2] - PI) + fabs(r->rows[i].y[3]));
    if (!(worst < 1e-9)) {
        fprintf(stderr, "%s: the hanging pendulum moved by %.3g\n", what, worst);
        check_failures++;
    }
}

/* Every row from index `from` on holds phi == phi_stop, phidot == 0,
 * mode 0 exactly. */
static void check_stays_stuck(const recording *r, size_t from, double phi_stop,
                              const char *what)
{
    size_t bad = 0;
    for (size_t i = from; i < r->nrows; i++) {
        const fu_sample *s = &r->rows[i];
        if (!(s->y[0] == phi_stop && s->y[1] == 0.0 && s->mode == 0)) {
            if (bad++ < 3)
                fprintf(stderr, "%s: t = %.17g: phi %.17g (stuck at %.17g), "
                        "phidot %.3g, mode %d: the stuck arm moved\n", what,
                        s->t, s->y[0], phi_stop, s->y[1], s->mode);
            check_failures++;
        }
    }
}

/* (1) and (4) */
static void test_slip_to_stop(const slip_case *c, int events)
{
    fu_scenario sc = block_scenario(c->model, c->tau_c, c->tau_s, c->tau_v,
                                    c->phi0, c->phidot0, c->t_end);
    if (c->tau_u != 0) {
        sc.in.type = FU_INPUT_CONSTANT;
        sc.in.value = c->tau_u;
    }
    sc.events = events;
    recording r;
    if (run(&sc, &r, c->name) != 0)
        return;
    check_row_count(&sc, &r, c->name);
    check_hanging(&r, c->name);

    long double t_stop = block_stop_time(c), phi_stop, v_stop;
    block_slip(c, t_stop, &phi_stop, &v_stop);
    int sigma = c->phidot0 > 0 ? 1 : -1;
    CHECK(t_stop > 0 && t_stop < c->t_end);
    if (r.nevents != 1) {
        fprintf(stderr, "%s: %zu events, want 1 (the stick)\n", c->name,
                r.nevents);
        check_failures++;
        rec_free(&r);
        return;
    }
    const rec_event *ev = &r.events[0];
    CHECK(ev->from == sigma && ev->to == 0 && strcmp(ev->cause, "stick") == 0);
    double t_err = fabs(ev->t - (double)t_stop) / (double)t_stop;
    CHECK(t_err <= REL);

    /* slipping: the closed form; stuck: exactly still, at phi_stop */
    double worst_phi = 0, worst_v = 0;
    double phi_scale = fabs(c->phi0) + fabs(c->phidot0) * (double)t_stop;
    size_t first_stuck = r.nrows;
    for (size_t i = 0; i < r.nrows; i++) {
        const fu_sample *s = &r.rows[i];
        if (s->t > ev->t || (s->t == ev->t && s->mode == 0)) {
            first_stuck = i;
            break;
        }
        long double phi, v;
        block_slip(c, s->t, &phi, &v);
        worst_phi = fmax(worst_phi, (double)(fabsl(s->y[0] - phi) / phi_scale));
        worst_v = fmax(worst_v, (double)(fabsl(s->y[1] - v) / fabs(c->phidot0)));
        CHECK(s->mode == sigma);
        double tau_f = sigma * c->tau_c + c->tau_v * s->y[1];
        CHECK_CLOSE(s->tau_f, tau_f, 1e-14, 1e-17);
    }
    CHECK(worst_phi <= REL);
    CHECK(worst_v <= REL);
    double phi_err = INFINITY;
    if (first_stuck < r.nrows) {
        double phi_after = r.rows[first_stuck].y[0];
        phi_err = (double)(fabsl(phi_after - phi_stop) / fabsl(phi_stop));
        CHECK(phi_err <= REL);
        check_stays_stuck(&r, first_stuck, phi_after, c->name);
        /* the friction holds tau_u exactly (gamma = 0) */
        for (size_t i = first_stuck; i < r.nrows; i += 101)
            CHECK_CLOSE(r.rows[i].tau_f, c->tau_u, 1e-15, 1e-18);
    } else {
        fprintf(stderr, "%s: no row after the stop\n", c->name);
        check_failures++;
    }
    if (events) {
        /* the row written at the event: phidot exactly 0, mode 0 */
        int found = 0;
        for (size_t i = 0; i < r.nrows; i++)
            if (r.rows[i].t == ev->t) {
                found++;
                CHECK(r.rows[i].y[1] == 0.0);
                CHECK(r.rows[i].mode == 0);
            }
        CHECK(found == 1);
    }
    printf("%s: stop at %.15Lg, event error %.3g, phi_stop error %.3g, slipping "
           "phi error %.3g, phidot error %.3g (relative)\n", c->name, t_stop,
           t_err, phi_err, worst_phi, worst_v);
    rec_free(&r);
}

/* (2) */
typedef struct ramp_case {
    const char *name;
    fu_friction_model model;
    double tau_c, tau_s, start, slope, phi0, t_end;
} ramp_case;

static void test_ramp_breakaway(const ramp_case *c)
{
    fu_scenario sc = block_scenario(c->model, c->tau_c, c->tau_s, 0.0, c->phi0,
                                    0.0, c->t_end);
    sc.in.type = FU_INPUT_RAMP;
    sc.in.start = c->start;
    sc.in.slope = c->slope;
    recording r;
    if (run(&sc, &r, c->name) != 0)
        return;
    check_row_count(&sc, &r, c->name);
    check_hanging(&r, c->name);

    long double level = c->model == FU_FRICTION_COULOMB ? c->tau_c : c->tau_s;
    long double sigma = c->slope > 0 ? 1 : -1;
    long double t_b = c->start + level / fabsl(c->slope);
    if (r.nevents != 1) {
        fprintf(stderr, "%s: %zu events, want 1 (the breakaway)\n", c->name,
                r.nevents);
        check_failures++;
        rec_free(&r);
        return;
    }
    const rec_event *ev = &r.events[0];
    CHECK(ev->from == 0 && ev->to == (int)sigma
          && strcmp(ev->cause, "breakaway") == 0);
    double t_err = (double)(fabsl(ev->t - t_b) / t_b);
    CHECK(t_err <= REL);

    double worst = 0;
    int checked = 0;
    for (size_t i = 0; i < r.nrows; i++) {
        const fu_sample *s = &r.rows[i];
        if (s->t < ev->t) {
            /* stuck: not a bit of creep */
            CHECK(s->y[0] == c->phi0 && s->y[1] == 0.0 && s->mode == 0);
            continue;
        }
        long double u = s->t - t_b;
        if (u < 0.25)
            continue;   /* close to t_b phi - phi0 is tiny: time error rules */
        long double moved = (c->slope * u * u * u / 6
                             + sigma * (level - c->tau_c) * u * u / 2)
                            / block.alpha;
        double err = (double)(fabsl((s->y[0] - c->phi0) - moved) / fabsl(moved));
        worst = fmax(worst, err);
        checked++;
        CHECK(s->mode == (int)sigma);
    }
    CHECK(checked > 100);
    CHECK(worst <= REL);
    printf("%s: breakaway at %.15Lg, event error %.3g, phi - phi0 error %.3g "
           "(relative, t - t_b >= 0.25)\n", c->name, t_b, t_err, worst);
    rec_free(&r);
}

/* (3) */
static void test_stuck_swing(int with_input)
{
    const char *what = with_input ? "stuck arm, swinging pendulum, sine input"
                                  : "stuck arm, swinging pendulum";
    fu_scenario sc = base_scenario();
    set_friction(&sc, FU_FRICTION_STICTION, 0.4, 0.5, 0.0);
    /* |tau_stick| = gamma |s (thetadot^2 - c delta/beta)| <= 5 gamma delta/beta
     * = 0.31 here; the input adds at most 0.05 */
    if (with_input) {
        sc.in.type = FU_INPUT_SINE;
        sc.in.amplitude = 0.05;
        sc.in.frequency = 0.5;
    }
    sc.y0[0] = 0.3;
    sc.y0[1] = 0.0;
    sc.y0[2] = 1.0;
    sc.y0[3] = 0.0;
    sc.t_end = 20.0;
    recording r;
    if (run(&sc, &r, what) != 0)
        return;
    check_row_count(&sc, &r, what);
    if (r.nevents != 0) {
        fprintf(stderr, "%s: %zu events, want none (first at t = %.17g)\n",
                what, r.nevents, r.events[0].t);
        check_failures++;
    }
    check_stays_stuck(&r, 0, 0.3, what);
    double e0 = sc.p.delta * cos(1.0), worst = 0, max_stick = 0;
    double theta_min = INFINITY, theta_max = -INFINITY;
    for (size_t i = 0; i < r.nrows; i++) {
        const fu_sample *s = &r.rows[i];
        double e = 0.5 * sc.p.beta * s->y[3] * s->y[3]
                   + sc.p.delta * cos(s->y[2]);
        worst = fmax(worst, fabs(e - e0) / sc.p.delta);
        double stick = fu_model_stick_torque(&sc.p, s->y[2], s->y[3], s->tau_u,
                                             0.0);
        CHECK_CLOSE(s->tau_f, stick, 1e-12, 1e-15);
        max_stick = fmax(max_stick, fabs(stick));
        theta_min = fmin(theta_min, s->y[2]);
        theta_max = fmax(theta_max, s->y[2]);
    }
    CHECK(max_stick < sc.fr.tau_s);
    /* it really swings: from theta0 = 1 through pi to 2 pi - 1 */
    CHECK(theta_min < 1.0 + 1e-6 && theta_max > 2 * PI - 1.0 - 1e-3);
    /* 200 rtol: plain CVODE (Adams, the same tolerances, no driver) drifts
     * 5.6e-9 of delta on this swing over 20 s */
    CHECK(worst <= 200 * sc.rtol);
    printf("%s: pendulum energy drift %.3g of delta, max |tau_stick| %.3g\n",
           what, worst, max_stick);
    rec_free(&r);
}

/* (5) */
static void test_lund_release(void)
{
    const char *what = "Lund rig released from horizontal, stiction";
    fu_scenario sc = base_scenario();
    set_friction(&sc, FU_FRICTION_STICTION, 0.01, 0.015, 0.0);
    sc.y0[2] = PI / 2;
    sc.t_end = 10.0;
    recording r;
    if (run(&sc, &r, what) != 0)
        return;
    check_row_count(&sc, &r, what);
    CHECK(r.nevents >= 2);   /* it does stick and break away */
    for (size_t k = 1; k < r.nevents; k++)
        CHECK(r.events[k].t > r.events[k - 1].t);
    size_t stuck_rows = 0, creep = 0;
    double e_prev = INFINITY, e_rise = 0;
    for (size_t i = 0; i < r.nrows; i++) {
        const fu_sample *s = &r.rows[i];
        if (s->mode == 0) {
            stuck_rows++;
            if (s->y[1] != 0.0)
                creep++;
            if (i > 0 && r.rows[i - 1].mode == 0 && s->y[0] != r.rows[i - 1].y[0])
                creep++;
        }
        double e = fu_model_energy(&sc.p, s->y[1], s->y[2], s->y[3]);
        if (e > e_prev)
            e_rise = fmax(e_rise, (e - e_prev) / sc.p.delta);
        e_prev = e;
    }
    /* a stuck stretch holds phi across rows unless an event lies between
     * (then the mode left 0 and came back, and the rows say so) */
    CHECK(stuck_rows > 0);
    CHECK(creep == 0);
    CHECK(e_rise <= 1e-9);
    printf("%s: %zu events, %zu stuck rows, largest rise of E %.3g of delta\n",
           what, r.nevents, stuck_rows, e_rise);
    rec_free(&r);
}

int main(void)
{
    static const slip_case slips[] = {
        {"(1) stiction, tau_v = 0, tau_u = 0.004", FU_FRICTION_STICTION,
         0.01, 0.015, 0.0, 0.004, 0.25, 2.0, 3.0},
        {"(1) stiction, tau_v = 2e-3, tau_u = 0.004", FU_FRICTION_STICTION,
         0.01, 0.015, 2e-3, 0.004, 0.25, 2.0, 3.0},
        {"(1) coulomb backward, tau_v = 1e-3, tau_u = -0.003",
         FU_FRICTION_COULOMB, 0.01, 0.01, 1e-3, -0.003, -0.5, -1.5, 3.0},
        {"(1) stiction backward, tau_v = 0, tau_u = 0.012",
         FU_FRICTION_STICTION, 0.01, 0.015, 0.0, 0.012, 1.0, -1.0, 3.0},
    };
    for (size_t i = 0; i < sizeof slips / sizeof slips[0]; i++)
        test_slip_to_stop(&slips[i], 0);

    static const ramp_case ramps[] = {
        {"(2) stiction ramp", FU_FRICTION_STICTION, 0.01, 0.015, 0.5, 0.01,
         0.25, 4.0},
        {"(2) stiction ramp backward", FU_FRICTION_STICTION, 0.01, 0.015, 0.5,
         -0.02, 0.25, 3.0},
        {"(2) coulomb ramp", FU_FRICTION_COULOMB, 0.01, 0.01, 0.5, 0.01, -0.1,
         3.5},
    };
    for (size_t i = 0; i < sizeof ramps / sizeof ramps[0]; i++)
        test_ramp_breakaway(&ramps[i]);

    test_stuck_swing(0);
    test_stuck_swing(1);

    static const slip_case coulomb = {
        "(4) coulomb, no input, events rows", FU_FRICTION_COULOMB, 0.01, 0.01,
        0.0, 0.0, 0.0, 1.2, 1.0};
    test_slip_to_stop(&coulomb, 1);
    /* (4) the closed form itself: t_stop = alpha phidot0 / tau_c */
    CHECK_CLOSE((double)block_stop_time(&coulomb), 0.0033472 * 1.2 / 0.01,
                1e-15, 0.0);

    test_lund_release();
    return check_done();
}
