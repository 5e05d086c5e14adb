/* Unit tests of the friction module (furuta/friction.h; MODEL.md, "Friction
 * on the arm joint" and "Exact stick-slip").
 *
 * Written against the contract only: root functions are identified by what
 * they do (which one changes sign across a mode boundary), never by their
 * index. Checked, for every friction model:
 * - the right-hand side of each mode is eq. (24) with tau_phi = tau_u - tau_F
 *   and tau_theta = -b_theta thetadot; STUCK gives phi' = phidot' = 0 exactly
 *   and the simple pendulum;
 * - the friction torque of each mode;
 * - inside a mode no root function has fired (its sign is the opposite of
 *   its crossing direction); just past each mode boundary exactly one has,
 *   in its direction, and fu_friction_switch gives the documented next mode,
 *   cause and state (phidot = 0 exactly on sticking);
 * - the initial mode rules, the mode column, the names. */
#include "check.h"
#include "rng.h"
#include "furuta/friction.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846

static const fu_params lund = {0.0033472, 0.003885234375, 0.002487890625,
                               0.097624828125, 0.003885234375};

static const fu_friction_model all_models[] = {
    FU_FRICTION_NONE, FU_FRICTION_VISCOUS, FU_FRICTION_COULOMB,
    FU_FRICTION_STICTION, FU_FRICTION_KARNOPP};

static uint64_t rng_state = 0x853C49E6748FEA9BULL;

static double uniform(double lo, double hi)
{
    return lo + (hi - lo) * rng_unit(rng_splitmix64(&rng_state));
}

/* Table 3 levels. For coulomb tau_s = tau_c, as the scenario loader sets
 * it; test_coulomb_ignores_tau_s checks the header's stronger promise. */
static fu_friction make_friction(fu_friction_model model, double tau_v)
{
    fu_friction fr = {model, 0.01, 0.015, tau_v, 0.02};
    if (model == FU_FRICTION_COULOMB)
        fr.tau_s = fr.tau_c;
    return fr;
}

static fu_forces make_forces(const fu_friction *fr, double b_theta,
                             double tau_u)
{
    fu_forces f = {&lund, fr, b_theta, tau_u, NULL, FU_MODE_SMOOTH};
    return f;
}

/* The friction torque each slipping mode must apply. */
static double slip_torque(const fu_friction *fr, fu_mode m, double phidot)
{
    switch (m) {
    case FU_MODE_SMOOTH:
        return fr->model == FU_FRICTION_VISCOUS ? fr->tau_v * phidot : 0.0;
    case FU_MODE_FORWARD:
        return fr->tau_c + fr->tau_v * phidot;
    case FU_MODE_BACKWARD:
        return -fr->tau_c + fr->tau_v * phidot;
    default:
        return NAN;
    }
}

/* ydot[1], ydot[3] against eq. (24) with tau_phi = tau_u - F. The tolerance
 * covers rounding tau_u - F differently (a few eps of each torque, times
 * the sensitivities of eq. (24) to tau_phi). */
static void check_rhs_is_eq24(const fu_forces *f, fu_mode m, const double y[4],
                              double F, const char *what)
{
    double ydot[4];
    fu_friction_rhs(f, m, y, ydot);
    double tau_theta = -f->b_theta * y[3];
    double phiddot, thetaddot;
    fu_model_accel(f->p, y[1], y[2], y[3], f->tau_u - F, tau_theta, &phiddot,
                   &thetaddot);
    const fu_params *p = f->p;
    double s = sin(y[2]), c = cos(y[2]);
    double den = p->alpha * p->beta - p->gamma * p->gamma
                 + (p->beta * p->beta + p->gamma * p->gamma) * s * s;
    double dtau = 4 * DBL_EPSILON * (fabs(f->tau_u) + fabs(F) + fabs(tau_theta));
    double tol1 = 8 * DBL_EPSILON * fabs(phiddot)
                  + dtau * (p->beta + fabs(p->gamma * c)) / den;
    double tol3 = 8 * DBL_EPSILON * fabs(thetaddot)
                  + dtau * (fabs(p->gamma * c) + p->alpha + p->beta * s * s) / den;
    if (!(ydot[0] == y[1] && ydot[2] == y[3]
          && fabs(ydot[1] - phiddot) <= tol1
          && fabs(ydot[3] - thetaddot) <= tol3)) {
        fprintf(stderr, "%s: rhs (%.17g %.17g %.17g %.17g), want eq. (24) "
                "(%.17g %.17g %.17g %.17g)\n", what, ydot[0], ydot[1], ydot[2],
                ydot[3], y[1], phiddot, y[3], thetaddot);
        check_failures++;
    }
}

static void random_y(double y[4], double phidot)
{
    y[0] = uniform(-10, 10);
    y[1] = phidot;
    y[2] = uniform(-7, 7);
    y[3] = uniform(-8, 8);
}

/* ---- right-hand sides and torques --------------------------------------- */

static void test_slipping_rhs(void)
{
    for (size_t k = 0; k < sizeof all_models / sizeof all_models[0]; k++) {
        fu_friction fr = make_friction(all_models[k], 0.002);
        fu_mode modes[2];
        int nmodes;
        if (fr.model == FU_FRICTION_NONE || fr.model == FU_FRICTION_VISCOUS) {
            modes[0] = FU_MODE_SMOOTH;
            nmodes = 1;
        } else {
            modes[0] = FU_MODE_FORWARD;
            modes[1] = FU_MODE_BACKWARD;
            nmodes = 2;
        }
        for (int i = 0; i < 200; i++) {
            fu_mode m = modes[i % nmodes];
            /* slipping modes continue smoothly a little past phidot = 0 */
            double phidot = uniform(-0.01, 6);
            if (m == FU_MODE_BACKWARD || (m == FU_MODE_SMOOTH && i % 2))
                phidot = -phidot;
            double y[4];
            random_y(y, phidot);
            fu_forces f = make_forces(&fr, i % 3 ? 1e-4 : 0.0,
                                      uniform(-0.05, 0.05));
            double F = slip_torque(&fr, m, y[1]);
            char what[96];
            snprintf(what, sizeof what, "%s mode %d case %d",
                     fu_friction_model_name(fr.model), (int)m, i);
            check_rhs_is_eq24(&f, m, y, F, what);
            CHECK_CLOSE(fu_friction_torque(&f, m, y), F, 4 * DBL_EPSILON,
                        4 * DBL_EPSILON * fr.tau_c);
        }
    }
}

static void test_stuck_rhs(void)
{
    fu_friction_model stuck_models[] = {FU_FRICTION_COULOMB,
                                        FU_FRICTION_STICTION};
    for (int k = 0; k < 2; k++) {
        fu_friction fr = make_friction(stuck_models[k], 0.002);
        for (int i = 0; i < 200; i++) {
            double y[4];
            random_y(y, 0.0);
            if (i == 0) { y[2] = PI; y[3] = 0; }
            double b_theta = i % 2 ? 2e-4 : 0.0;
            fu_forces f = make_forces(&fr, b_theta, uniform(-0.05, 0.05));
            double ydot[4];
            fu_friction_rhs(&f, FU_MODE_STUCK, y, ydot);
            CHECK(ydot[0] == 0.0);
            CHECK(ydot[1] == 0.0);
            CHECK(ydot[2] == y[3]);
            double tau_theta = -b_theta * y[3];
            double want = fu_model_stuck_thetaddot(&lund, y[2], tau_theta);
            CHECK_CLOSE(ydot[3], want, 4 * DBL_EPSILON,
                        4 * DBL_EPSILON * (lund.delta + fabs(tau_theta)) / lund.beta);
            /* the friction torque is the constraint torque */
            double stick = fu_model_stick_torque(&lund, y[2], y[3], f.tau_u,
                                                 tau_theta);
            CHECK_CLOSE(fu_friction_torque(&f, FU_MODE_STUCK, y), stick,
                        4 * DBL_EPSILON, 4 * DBL_EPSILON * 0.1);
        }
    }
}

static void test_karnopp_band(void)
{
    fu_friction fr = make_friction(FU_FRICTION_KARNOPP, 0.0);
    for (int i = 0; i < 100; i++) {
        double y[4];
        random_y(y, uniform(-0.0199, 0.0199));
        double tau_u;
        fu_mode m;
        double F;
        switch (i % 3) {
        case 0:
            m = FU_MODE_BAND_HOLD;
            tau_u = uniform(-0.0149, 0.0149);
            F = tau_u;
            break;
        case 1:
            m = FU_MODE_BAND_PUSH_FWD;
            tau_u = uniform(0.015, 0.05);
            F = fr.tau_s;
            break;
        default:
            m = FU_MODE_BAND_PUSH_BWD;
            tau_u = uniform(-0.05, -0.015);
            F = -fr.tau_s;
            break;
        }
        fu_forces f = make_forces(&fr, 0.0, tau_u);
        /* HOLD cancels tau_u exactly: the arm coasts with tau_phi = 0 */
        CHECK(fu_friction_torque(&f, m, y) == F);
        char what[64];
        snprintf(what, sizeof what, "karnopp band mode %d case %d", (int)m, i);
        check_rhs_is_eq24(&f, m, y, F, what);
        if (m == FU_MODE_BAND_HOLD) {
            double ydot[4], phiddot, thetaddot;
            fu_friction_rhs(&f, m, y, ydot);
            fu_model_accel(&lund, y[1], y[2], y[3], 0.0, 0.0, &phiddot,
                           &thetaddot);
            CHECK_CLOSE(ydot[1], phiddot, 4 * DBL_EPSILON, 1e-15);
            CHECK_CLOSE(ydot[3], thetaddot, 4 * DBL_EPSILON, 1e-15);
        }
    }
    /* outside the band karnopp slips like coulomb, with viscous friction */
    fr.tau_v = 0.002;
    fu_forces f = make_forces(&fr, 0.0, 0.003);
    double y[4] = {0.1, 0.5, 1.0, -2.0};
    CHECK_CLOSE(fu_friction_torque(&f, FU_MODE_FORWARD, y),
                fr.tau_c + fr.tau_v * 0.5, 4 * DBL_EPSILON, 0.0);
    check_rhs_is_eq24(&f, FU_MODE_FORWARD, y, fr.tau_c + fr.tau_v * 0.5,
                      "karnopp forward");
    y[1] = -0.5;
    CHECK_CLOSE(fu_friction_torque(&f, FU_MODE_BACKWARD, y),
                -fr.tau_c - fr.tau_v * 0.5, 4 * DBL_EPSILON, 0.0);
    check_rhs_is_eq24(&f, FU_MODE_BACKWARD, y, -fr.tau_c - fr.tau_v * 0.5,
                      "karnopp backward");
}

/* ---- root functions and switching ----------------------------------------- */

static int sign(double x)
{
    return (x > 0) - (x < 0);
}

/* Every root of mode m at an interior state y: not fired, i.e. its sign is
 * opposite to its crossing direction (non-zero for direction 0). */
static void check_interior(const fu_forces *f, fu_mode m, const double y[4],
                           const char *what)
{
    int n = fu_friction_nroots(f->fr, m);
    CHECK(n >= 0 && n <= FU_FRICTION_MAX_ROOTS);
    double g[FU_FRICTION_MAX_ROOTS];
    int dir[FU_FRICTION_MAX_ROOTS];
    fu_friction_roots(f, m, y, g);
    fu_friction_root_dirs(f->fr, m, dir);
    for (int j = 0; j < n; j++) {
        int ok = (dir[j] == 0 ? g[j] != 0 : sign(g[j]) == -dir[j])
                 && isfinite(g[j]) && dir[j] >= -1 && dir[j] <= 1;
        if (!ok) {
            fprintf(stderr, "%s: mode %d root %d = %.17g with direction %d "
                    "at an interior state\n", what, (int)m, j, g[j], dir[j]);
            check_failures++;
        }
    }
}

/* The index of the one root of mode m that changes sign from state y_in
 * (forces f_in) to y_past (forces f_past), in its crossing direction;
 * -1 (and a failure) unless there is exactly one. */
static int fired_root(const fu_forces *f_in, const fu_forces *f_past, fu_mode m,
                      const double y_in[4], const double y_past[4],
                      const char *what)
{
    int n = fu_friction_nroots(f_in->fr, m);
    double g0[FU_FRICTION_MAX_ROOTS], g1[FU_FRICTION_MAX_ROOTS];
    int dir[FU_FRICTION_MAX_ROOTS];
    fu_friction_roots(f_in, m, y_in, g0);
    fu_friction_roots(f_past, m, y_past, g1);
    fu_friction_root_dirs(f_in->fr, m, dir);
    int which = -1, count = 0;
    for (int j = 0; j < n; j++) {
        if (sign(g0[j]) != sign(g1[j])) {
            count++;
            which = j;
            if (dir[j] != 0 && sign(g1[j]) != dir[j]) {
                fprintf(stderr, "%s: root %d goes %g -> %g against its "
                        "direction %d\n", what, j, g0[j], g1[j], dir[j]);
                check_failures++;
            }
        }
    }
    if (count != 1) {
        fprintf(stderr, "%s: %d roots of mode %d changed sign, want 1\n", what,
                count, (int)m);
        check_failures++;
        return -1;
    }
    return which;
}

/* What a switch may do to phidot: sticking sets it to exactly 0; a
 * reversal may leave the tiny value past the crossing or zero it; at a
 * karnopp band edge it may be put on the edge, +-phidot_eps exactly. */
typedef enum { PHIDOT_KEPT, PHIDOT_ZERO, PHIDOT_KEPT_OR_ZERO,
               PHIDOT_KEPT_OR_EDGE } phidot_rule;

/* Fires the root between the two states and checks the switch. */
static void check_switch(const fu_forces *f_in, const fu_forces *f_past,
                         fu_mode m, const double y_in[4],
                         const double y_past[4], fu_mode want_mode,
                         fu_cause want_cause, phidot_rule phidot_rule,
                         const char *what)
{
    int j = fired_root(f_in, f_past, m, y_in, y_past, what);
    if (j < 0)
        return;
    double y[4];
    memcpy(y, y_past, sizeof y);
    fu_cause cause = FU_CAUSE_NONE;
    fu_mode next = fu_friction_switch(f_past, m, j, y, &cause);
    if (next != want_mode || cause != want_cause) {
        fprintf(stderr, "%s: switch gives mode %d cause %s, want mode %d "
                "cause %s\n", what, (int)next, fu_friction_cause_name(cause),
                (int)want_mode, fu_friction_cause_name(want_cause));
        check_failures++;
    }
    CHECK(y[0] == y_past[0] && y[2] == y_past[2] && y[3] == y_past[3]);
    if (phidot_rule == PHIDOT_ZERO)
        CHECK(y[1] == 0.0);
    else if (phidot_rule == PHIDOT_KEPT)
        CHECK(y[1] == y_past[1]);
    else if (phidot_rule == PHIDOT_KEPT_OR_ZERO)
        CHECK(y[1] == y_past[1] || y[1] == 0.0);
    else
        CHECK(y[1] == y_past[1]
              || y[1] == copysign(f_past->fr->phidot_eps, y_past[1]));
}

/* A state whose sticking torque (with b_theta = 1e-4) is tau_stick: the
 * pendulum swings (gamma != 0 couples it), and tau_u makes up the rest. */
static fu_forces forces_for_stick(const fu_friction *fr, double y[4],
                                  double tau_stick)
{
    double tau_theta = -1e-4 * y[3];
    double from_pendulum = fu_model_stick_torque(&lund, y[2], y[3], 0.0,
                                                 tau_theta);
    fu_forces f = make_forces(fr, 1e-4, tau_stick - from_pendulum);
    return f;
}

static void test_roots_exact(fu_friction_model model)
{
    fu_friction fr = make_friction(model, 0.002);
    const char *name = fu_friction_model_name(model);
    double level = model == FU_FRICTION_COULOMB ? fr.tau_c : fr.tau_s;
    char what[128];

    for (int i = 0; i < 50; i++) {
        double y[4], y_past[4];
        random_y(y, 0.0);

        /* FORWARD: phidot falls through 0 */
        y[1] = uniform(0.01, 5);
        fu_forces f = forces_for_stick(&fr, y, uniform(-0.9, 0.9) * level);
        snprintf(what, sizeof what, "%s forward case %d", name, i);
        check_interior(&f, FU_MODE_FORWARD, y, what);
        CHECK(fu_friction_nroots(&fr, FU_MODE_FORWARD) >= 1);
        memcpy(y_past, y, sizeof y);
        y_past[1] = -1e-13;
        check_switch(&f, &f, FU_MODE_FORWARD, y, y_past, FU_MODE_STUCK,
                     FU_CAUSE_STICK, PHIDOT_ZERO, what);
        /* reversal: the sticking torque beyond the level, backwards */
        f = forces_for_stick(&fr, y, -level * uniform(1.001, 3));
        snprintf(what, sizeof what, "%s forward reversal case %d", name, i);
        check_switch(&f, &f, FU_MODE_FORWARD, y, y_past, FU_MODE_BACKWARD,
                     FU_CAUSE_REVERSAL, PHIDOT_KEPT_OR_ZERO, what);

        /* BACKWARD: phidot rises through 0 */
        y[1] = -uniform(0.01, 5);
        f = forces_for_stick(&fr, y, uniform(-0.9, 0.9) * level);
        snprintf(what, sizeof what, "%s backward case %d", name, i);
        check_interior(&f, FU_MODE_BACKWARD, y, what);
        memcpy(y_past, y, sizeof y);
        y_past[1] = 1e-13;
        check_switch(&f, &f, FU_MODE_BACKWARD, y, y_past, FU_MODE_STUCK,
                     FU_CAUSE_STICK, PHIDOT_ZERO, what);
        f = forces_for_stick(&fr, y, level * uniform(1.001, 3));
        snprintf(what, sizeof what, "%s backward reversal case %d", name, i);
        check_switch(&f, &f, FU_MODE_BACKWARD, y, y_past, FU_MODE_FORWARD,
                     FU_CAUSE_REVERSAL, PHIDOT_KEPT_OR_ZERO, what);

        /* STUCK: |tau_stick| reaches the breakaway level */
        y[1] = 0.0;
        memcpy(y_past, y, sizeof y);
        double inside = uniform(-0.99, 0.99) * level;
        fu_forces f_in = forces_for_stick(&fr, y, inside);
        snprintf(what, sizeof what, "%s stuck case %d", name, i);
        check_interior(&f_in, FU_MODE_STUCK, y, what);
        fu_forces f_past = forces_for_stick(&fr, y, level * (1 + 1e-9));
        check_switch(&f_in, &f_past, FU_MODE_STUCK, y, y_past, FU_MODE_FORWARD,
                     FU_CAUSE_BREAKAWAY, PHIDOT_ZERO, what);
        f_past = forces_for_stick(&fr, y, -level * (1 + 1e-9));
        check_switch(&f_in, &f_past, FU_MODE_STUCK, y, y_past,
                     FU_MODE_BACKWARD, FU_CAUSE_BREAKAWAY, PHIDOT_ZERO, what);
    }

    /* FORWARD's root is phidot scaled: zero at phidot = 0, proportional to
     * it, falling (and BACKWARD's the same, rising) */
    fu_forces f = make_forces(&fr, 0.0, 0.0);
    fu_mode slip[2] = {FU_MODE_FORWARD, FU_MODE_BACKWARD};
    for (int k = 0; k < 2; k++) {
        int n = fu_friction_nroots(&fr, slip[k]);
        int dir[FU_FRICTION_MAX_ROOTS], found = 0;
        fu_friction_root_dirs(&fr, slip[k], dir);
        for (int j = 0; j < n; j++) {
            double y0[4] = {0.2, 0.0, 1.0, 2.0}, y1[4] = {0.2, 0.3, 1.0, 2.0},
                   y2[4] = {0.2, 0.6, 1.0, 2.0};
            double g0[FU_FRICTION_MAX_ROOTS], g1[FU_FRICTION_MAX_ROOTS],
                   g2[FU_FRICTION_MAX_ROOTS];
            fu_friction_roots(&f, slip[k], y0, g0);
            fu_friction_roots(&f, slip[k], y1, g1);
            fu_friction_roots(&f, slip[k], y2, g2);
            if (g0[j] == 0.0 && g1[j] != 0.0
                && fabs(g2[j] - 2 * g1[j]) <= 1e-14 * fabs(g1[j])) {
                found++;
                CHECK(dir[j] == (k == 0 ? -1 : 1) * sign(g1[j]));
            }
        }
        if (found != 1) {
            fprintf(stderr, "%s: mode %d has %d root(s) proportional to "
                    "phidot, want 1\n", name, (int)slip[k], found);
            check_failures++;
        }
    }

}

/* friction.h: COULOMB is "eq. (42), exact switching, breakaway at tau_c",
 * whatever tau_s holds. Between tau_c and tau_s the stuck coulomb arm has
 * broken away already, a stuck stiction arm holds; and a coulomb arm coming
 * to rest with |tau_stick| between the two slips on (reverses). */
static void test_coulomb_ignores_tau_s(void)
{
    fu_friction_model models[2] = {FU_FRICTION_COULOMB, FU_FRICTION_STICTION};
    for (int k = 0; k < 2; k++) {
        fu_friction fr = {models[k], 0.01, 0.015, 0.0, 0.02};
        double y[4] = {0.0, 0.0, 0.0, 0.0};
        fu_forces between = make_forces(&fr, 0.0, 0.5 * (fr.tau_c + fr.tau_s));
        double g[FU_FRICTION_MAX_ROOTS];
        int dir[FU_FRICTION_MAX_ROOTS], fired = 0;
        fu_friction_roots(&between, FU_MODE_STUCK, y, g);
        fu_friction_root_dirs(&fr, FU_MODE_STUCK, dir);
        for (int j = 0; j < fu_friction_nroots(&fr, FU_MODE_STUCK); j++)
            fired += dir[j] != 0 && sign(g[j]) == dir[j];
        int coulomb = models[k] == FU_FRICTION_COULOMB;
        if (fired != coulomb) {
            fprintf(stderr, "%s with tau_c %g, tau_s %g, stuck at tau_stick "
                    "%g: %d breakaway root(s) fired, want %d\n",
                    fu_friction_model_name(fr.model), fr.tau_c, fr.tau_s,
                    between.tau_u, fired, coulomb);
            check_failures++;
        }
        CHECK(fu_friction_initial_mode(&between, y)
              == (coulomb ? FU_MODE_FORWARD : FU_MODE_STUCK));
        /* coming to rest from forward with tau_stick = -0.012 */
        double y_in[4] = {0.0, 0.1, 0.0, 0.0}, y_past[4] = {0.0, -1e-13, 0.0, 0.0};
        fu_forces back = make_forces(&fr, 0.0, -0.012);
        check_switch(&back, &back, FU_MODE_FORWARD, y_in, y_past,
                     coulomb ? FU_MODE_BACKWARD : FU_MODE_STUCK,
                     coulomb ? FU_CAUSE_REVERSAL : FU_CAUSE_STICK,
                     coulomb ? PHIDOT_KEPT_OR_ZERO : PHIDOT_ZERO,
                     fu_friction_model_name(fr.model));
    }
}

/* MODEL.md, "Exact stick-slip": slipping, phidot reaches 0, and the arm
 * sticks if |tau_stick| <= tau_s, the tie included; one ulp beyond it
 * slips on the way tau_stick pushes (a reversal, or on in the same
 * direction). The tie is reached exactly: at theta = 0, thetadot = 0
 * (no b_theta) and, for any pendulum state, with gamma = 0, tau_stick is
 * tau_u with no rounding, so tau_u = +-level is the tie. */
static void test_tie_sticks(void)
{
    static const fu_params uncoupled = {0.00390625, 0.00390625, 0.0, 0.0625,
                                        0.00390625};
    fu_friction_model models[2] = {FU_FRICTION_COULOMB, FU_FRICTION_STICTION};
    const fu_params *params[2] = {&lund, &uncoupled};
    char what[128];
    for (int k = 0; k < 2; k++) {
        fu_friction fr = make_friction(models[k], 0.002);
        double level = models[k] == FU_FRICTION_COULOMB ? fr.tau_c : fr.tau_s;
        for (int q = 0; q < 2; q++) {
            for (int i = 0; i < 20; i++) {
                /* the state where phidot reaches 0 */
                double y[4] = {0.3, 0.0, 0.0, 0.0};
                if (q == 1 && i > 0) {
                    y[2] = uniform(-7, 7);
                    y[3] = uniform(-8, 8);
                }
                for (int from = 0; from < 2; from++) {
                    fu_mode m = from == 0 ? FU_MODE_FORWARD : FU_MODE_BACKWARD;
                    double y_in[4], y_past[4];
                    memcpy(y_in, y, sizeof y);
                    memcpy(y_past, y, sizeof y);
                    y_in[1] = from == 0 ? 0.5 : -0.5;
                    y_past[1] = from == 0 ? -1e-13 : 1e-13;
                    for (int sg = -1; sg <= 1; sg += 2) {
                        fu_forces tie = {params[q], &fr, 0.0, sg * level,
                                         NULL, FU_MODE_SMOOTH};
                        double ts = fu_model_stick_torque(params[q], y[2], y[3],
                                                          tie.tau_u, 0.0);
                        /* the premise: the tie is exact */
                        CHECK(ts == sg * level);
                        snprintf(what, sizeof what, "%s %s tie tau_u = %+g "
                                 "(%s) case %d",
                                 fu_friction_model_name(fr.model),
                                 from == 0 ? "forward" : "backward",
                                 tie.tau_u, q ? "gamma = 0" : "upright", i);
                        check_switch(&tie, &tie, m, y_in, y_past,
                                     FU_MODE_STUCK, FU_CAUSE_STICK,
                                     PHIDOT_ZERO, what);
                        /* one ulp beyond the level: it slips the way
                         * tau_stick pushes */
                        fu_forces past = tie;
                        past.tau_u = sg * nextafter(level, 1.0);
                        fu_mode want = sg > 0 ? FU_MODE_FORWARD
                                              : FU_MODE_BACKWARD;
                        double yy[4];
                        memcpy(yy, y_past, sizeof yy);
                        fu_cause cause = FU_CAUSE_NONE;
                        int j = fired_root(&past, &past, m, y_in, y_past, what);
                        if (j >= 0) {
                            fu_mode next = fu_friction_switch(&past, m, j, yy,
                                                              &cause);
                            CHECK(next == want);
                            CHECK(cause == (want == m ? FU_CAUSE_NONE
                                                      : FU_CAUSE_REVERSAL));
                        }
                        /* and the stuck arm at the tie holds: no breakaway
                         * root has fired (they fire when |tau_stick| rises
                         * through the level, not at it) */
                        double g[FU_FRICTION_MAX_ROOTS];
                        int dir[FU_FRICTION_MAX_ROOTS], fired = 0;
                        fu_friction_roots(&tie, FU_MODE_STUCK, y, g);
                        fu_friction_root_dirs(&fr, FU_MODE_STUCK, dir);
                        for (int r = 0; r < fu_friction_nroots(&fr, FU_MODE_STUCK);
                             r++)
                            fired += sign(g[r]) == dir[r];
                        CHECK(fired == 0);
                    }
                }
            }
        }
    }
}

/* The friction torque of each karnopp mode, as eq. (43) defines it. */
static double karnopp_torque(const fu_friction *fr, fu_mode m, double phidot,
                             double tau_u)
{
    switch (m) {
    case FU_MODE_BAND_HOLD:
        return tau_u;
    case FU_MODE_BAND_PUSH_FWD:
        return fr->tau_s;
    case FU_MODE_BAND_PUSH_BWD:
        return -fr->tau_s;
    default:
        return slip_torque(fr, m, phidot);
    }
}

static double arm_accel(const fu_forces *f, const double y[4], double F)
{
    double phiddot, thetaddot;
    fu_model_accel(f->p, y[1], y[2], y[3], f->tau_u - F, -f->b_theta * y[3],
                   &phiddot, &thetaddot);
    return phiddot;
}

/* Draws a state at phidot = phidot_at and tau_u in [tau_lo, tau_hi] where
 * the arm accelerates with sign acc_from under the friction of mode `from`
 * and with sign acc_to under that of mode `to` (0: either): a crossing of
 * the band edge that the classical solution continues into `to` (a state
 * where it would slide along the edge instead is never drawn). */
static fu_forces draw_crossing(const fu_friction *fr, double y[4],
                               double phidot_at, double tau_lo, double tau_hi,
                               fu_mode from, int acc_from, fu_mode to,
                               int acc_to)
{
    for (int tries = 0; tries < 100000; tries++) {
        random_y(y, phidot_at);
        fu_forces f = make_forces(fr, 0.0, uniform(tau_lo, tau_hi));
        double a_from = arm_accel(&f, y, karnopp_torque(fr, from, y[1], f.tau_u));
        double a_to = arm_accel(&f, y, karnopp_torque(fr, to, y[1], f.tau_u));
        if ((acc_from == 0 || sign(a_from) == acc_from)
            && (acc_to == 0 || sign(a_to) == acc_to))
            return f;
    }
    fprintf(stderr, "draw_crossing: no state found\n");
    check_failures++;
    return make_forces(fr, 0.0, 0.0);
}

/* One band-edge crossing: from an interior state of `from` (phidot_in) to
 * just past the edge (phidot_past), both at the drawn state. */
static void check_edge_crossing(const fu_friction *fr, fu_mode from,
                                double phidot_in, double phidot_past,
                                double tau_lo, double tau_hi, int acc_from,
                                fu_mode to, int acc_to, fu_cause cause,
                                const char *what)
{
    double y[4], y_past[4];
    fu_forces f = draw_crossing(fr, y, phidot_past, tau_lo, tau_hi, from,
                                acc_from, to, acc_to);
    memcpy(y_past, y, sizeof y);
    y[1] = phidot_in;
    check_interior(&f, from, y, what);
    check_switch(&f, &f, from, y, y_past, to, cause, PHIDOT_KEPT_OR_EDGE,
                 what);
}

static void test_roots_karnopp(void)
{
    fu_friction fr = make_friction(FU_FRICTION_KARNOPP, 0.002);
    const double eps = fr.phidot_eps, ts = fr.tau_s;
    const double in = 1 - 1e-9, out = 1 + 1e-9;   /* just inside, outside */
    char what[128];
    for (int i = 0; i < 50; i++) {
        double inside = uniform(-0.99, 0.99) * eps;
        double outside = uniform(1.01 * eps, 5);
        double y[4], y_past[4];

        /* slipping, |phidot| falls into the band */
        snprintf(what, sizeof what, "karnopp forward -> hold case %d", i);
        check_edge_crossing(&fr, FU_MODE_FORWARD, outside, eps * in,
                            -0.99 * ts, 0.99 * ts, -1, FU_MODE_BAND_HOLD, -1,
                            FU_CAUSE_BAND_ENTER, what);
        snprintf(what, sizeof what, "karnopp forward -> push case %d", i);
        check_edge_crossing(&fr, FU_MODE_FORWARD, outside, eps * in,
                            1.01 * ts, 3 * ts, -1, FU_MODE_BAND_PUSH_FWD, -1,
                            FU_CAUSE_BAND_ENTER, what);
        snprintf(what, sizeof what, "karnopp backward -> hold case %d", i);
        check_edge_crossing(&fr, FU_MODE_BACKWARD, -outside, -eps * in,
                            -0.99 * ts, 0.99 * ts, 1, FU_MODE_BAND_HOLD, 1,
                            FU_CAUSE_BAND_ENTER, what);
        snprintf(what, sizeof what, "karnopp backward -> push case %d", i);
        check_edge_crossing(&fr, FU_MODE_BACKWARD, -outside, -eps * in,
                            -3 * ts, -1.01 * ts, 1, FU_MODE_BAND_PUSH_BWD, 1,
                            FU_CAUSE_BAND_ENTER, what);

        /* in the band, |phidot| rises out of it */
        snprintf(what, sizeof what, "karnopp hold -> forward case %d", i);
        check_edge_crossing(&fr, FU_MODE_BAND_HOLD, inside, eps * out,
                            -0.99 * ts, 0.99 * ts, 1, FU_MODE_FORWARD, 1,
                            FU_CAUSE_BAND_EXIT, what);
        snprintf(what, sizeof what, "karnopp hold -> backward case %d", i);
        check_edge_crossing(&fr, FU_MODE_BAND_HOLD, inside, -eps * out,
                            -0.99 * ts, 0.99 * ts, -1, FU_MODE_BACKWARD, -1,
                            FU_CAUSE_BAND_EXIT, what);
        snprintf(what, sizeof what, "karnopp push_fwd -> forward case %d", i);
        check_edge_crossing(&fr, FU_MODE_BAND_PUSH_FWD, inside, eps * out,
                            1.01 * ts, 3 * ts, 1, FU_MODE_FORWARD, 1,
                            FU_CAUSE_BAND_EXIT, what);
        snprintf(what, sizeof what, "karnopp push_bwd -> backward case %d", i);
        check_edge_crossing(&fr, FU_MODE_BAND_PUSH_BWD, inside, -eps * out,
                            -3 * ts, -1.01 * ts, -1, FU_MODE_BACKWARD, -1,
                            FU_CAUSE_BAND_EXIT, what);

        /* in the band, |tau_u| crosses tau_s (the state does not move) */
        random_y(y, inside);
        memcpy(y_past, y, sizeof y);
        fu_forces hold = make_forces(&fr, 0.0, uniform(-0.99, 0.99) * ts);
        fu_forces up = make_forces(&fr, 0.0, ts * out);
        fu_forces down = make_forces(&fr, 0.0, -ts * out);
        fu_forces push_fwd = make_forces(&fr, 0.0, uniform(1.01, 3) * ts);
        fu_forces push_bwd = make_forces(&fr, 0.0, -uniform(1.01, 3) * ts);
        fu_forces below = make_forces(&fr, 0.0, ts * in);
        fu_forces above = make_forces(&fr, 0.0, -ts * in);
        snprintf(what, sizeof what, "karnopp band torque case %d", i);
        check_interior(&hold, FU_MODE_BAND_HOLD, y, what);
        check_interior(&push_fwd, FU_MODE_BAND_PUSH_FWD, y, what);
        check_interior(&push_bwd, FU_MODE_BAND_PUSH_BWD, y, what);
        check_switch(&hold, &up, FU_MODE_BAND_HOLD, y, y_past,
                     FU_MODE_BAND_PUSH_FWD, FU_CAUSE_BAND_PUSH, PHIDOT_KEPT,
                     what);
        check_switch(&hold, &down, FU_MODE_BAND_HOLD, y, y_past,
                     FU_MODE_BAND_PUSH_BWD, FU_CAUSE_BAND_PUSH, PHIDOT_KEPT,
                     what);
        check_switch(&push_fwd, &below, FU_MODE_BAND_PUSH_FWD, y, y_past,
                     FU_MODE_BAND_HOLD, FU_CAUSE_BAND_HOLD, PHIDOT_KEPT, what);
        check_switch(&push_bwd, &above, FU_MODE_BAND_PUSH_BWD, y, y_past,
                     FU_MODE_BAND_HOLD, FU_CAUSE_BAND_HOLD, PHIDOT_KEPT, what);
    }
}

/* Karnopp's sliding along a band edge (friction.h, EDGE_*). Near theta =
 * pi/2 with thetadot = 0 the pendulum pushes the arm with the holding torque
 * hold ~ gamma delta cos sin / beta (model.h, fu_model_hold_torque), small
 * and of either sign: at theta = pi/2 + 0.05 and phidot = eps, tau_u = 0,
 * the band's friction (tau_u = 0) lets the arm accelerate out, the friction
 * outside (tau_c + tau_v eps) pushes it back: it slides with friction
 * F = tau_u - hold, strictly between the two. */
static void test_karnopp_edges(void)
{
    fu_friction fr = make_friction(FU_FRICTION_KARNOPP, 0.002);
    const double eps = fr.phidot_eps;
    char what[128];
    for (int side = 1; side >= -1; side -= 2) {
        fu_mode edge = side > 0 ? FU_MODE_EDGE_FWD : FU_MODE_EDGE_BWD;
        fu_mode slip = side > 0 ? FU_MODE_FORWARD : FU_MODE_BACKWARD;
        double theta = PI / 2 + side * 0.05;
        double y[4] = {0.7, side * eps, theta, 0.0};
        fu_forces f = make_forces(&fr, 0.0, 0.0);
        double hold = fu_model_hold_torque(&lund, y[1], theta, 0.0, 0.0);
        double F = f.tau_u - hold;
        double out = side * (fr.tau_c + fr.tau_v * eps);
        /* the test's own premise: a sliding state */
        CHECK(side > 0 ? (0.0 < F && F < out) : (out < F && F < 0.0));
        snprintf(what, sizeof what, "karnopp edge %+d", side);

        /* the sliding motion: phidot held, friction between the two */
        CHECK(fu_friction_initial_mode(&f, y) == edge);
        CHECK_CLOSE(fu_friction_torque(&f, edge, y), F, 1e-12, 1e-17);
        double ydot[4], phiddot, thetaddot;
        fu_friction_rhs(&f, edge, y, ydot);
        fu_model_accel(&lund, y[1], theta, 0.0, hold, 0.0, &phiddot, &thetaddot);
        CHECK(ydot[0] == y[1]);
        CHECK(ydot[1] == 0.0);
        CHECK(ydot[2] == y[3]);
        CHECK_CLOSE(ydot[3], thetaddot, 1e-14, 1e-15);
        check_interior(&f, edge, y, what);
        /* ... and at many sliding states (phidot' is 0 exactly, not the
         * round-off of eq. (24)) */
        int sliding = 0;
        for (int i = 0; i < 400; i++) {
            double ys[4] = {0.7, side * eps, PI / 2 + side * uniform(0.005, 0.06),
                            uniform(-0.1, 0.1)};
            fu_forces fs = make_forces(&fr, 1e-4, uniform(-0.005, 0.005));
            double tt = -1e-4 * ys[3];
            double hs = fu_model_hold_torque(&lund, ys[1], ys[2], ys[3], tt);
            double Fs = fs.tau_u - hs, in_s = fs.tau_u;
            if (!(side > 0 ? (in_s < Fs && Fs < out) : (out < Fs && Fs < in_s)))
                continue;
            sliding++;
            CHECK(fu_friction_initial_mode(&fs, ys) == edge);
            fu_friction_rhs(&fs, edge, ys, ydot);
            fu_model_accel(&lund, ys[1], ys[2], ys[3], hs, tt, &phiddot,
                           &thetaddot);
            CHECK(ydot[0] == ys[1] && ydot[1] == 0.0 && ydot[2] == ys[3]);
            CHECK_CLOSE(ydot[3], thetaddot, 1e-14, 1e-15);
            CHECK_CLOSE(fu_friction_torque(&fs, edge, ys), Fs, 1e-12, 1e-17);
            check_interior(&fs, edge, ys, what);
        }
        CHECK(sliding > 100);

        /* slipping or in the band, the arm reaches the edge and slides */
        double y_from[4], y_past[4];
        memcpy(y_from, y, sizeof y);
        memcpy(y_past, y, sizeof y);
        y_from[1] = side * 1.0;
        y_past[1] = side * eps * (1 - 1e-9);
        int j = fired_root(&f, &f, slip, y_from, y_past, what);
        if (j >= 0) {
            double yy[4];
            memcpy(yy, y_past, sizeof yy);
            fu_cause cause;
            CHECK(fu_friction_switch(&f, slip, j, yy, &cause) == edge);
            CHECK(cause == FU_CAUSE_SLIDE);
            CHECK(yy[1] == side * eps);
        }
        y_from[1] = 0.0;
        y_past[1] = side * eps * (1 + 1e-9);
        j = fired_root(&f, &f, FU_MODE_BAND_HOLD, y_from, y_past, what);
        if (j >= 0) {
            double yy[4];
            memcpy(yy, y_past, sizeof yy);
            fu_cause cause;
            CHECK(fu_friction_switch(&f, FU_MODE_BAND_HOLD, j, yy, &cause)
                  == edge);
            CHECK(cause == FU_CAUSE_SLIDE);
            CHECK(yy[1] == side * eps);
        }

        /* the sliding ends: the pendulum's push turns (theta passes pi/2)
         * and the arm falls back into the band ... */
        memcpy(y_past, y, sizeof y);
        y_past[2] = PI / 2 - side * 1e-7;
        check_switch(&f, &f, edge, y, y_past, FU_MODE_BAND_HOLD,
                     FU_CAUSE_BAND_ENTER, PHIDOT_KEPT, what);
        /* ... or tau_u grows until the friction outside cannot hold it */
        memcpy(y_past, y, sizeof y);
        fu_forces more = make_forces(&fr, 0.0, out + hold + side * 1e-9);
        CHECK(fabs(more.tau_u) < fr.tau_s);
        check_switch(&f, &more, edge, y, y_past, slip, FU_CAUSE_SLIDE_END,
                     PHIDOT_KEPT, what);
    }
}

/* Just outside the band edge karnopp's friction is eq. (42) at
 * phidot = +-eps: side (tau_c + tau_v eps), the viscous part included.
 * With tau_v eps a tenth of tau_c, a holding friction F between tau_c and
 * tau_c + tau_v eps (beyond the band's friction) is within what the
 * friction outside can hold: the arm slides along the edge; beyond
 * tau_c + tau_v eps it slips out. Reached from a slipping arm, from the
 * edge itself, and at the start of a run. */
static void test_karnopp_edge_viscous(void)
{
    fu_friction fr = make_friction(FU_FRICTION_KARNOPP, 0.05);
    const double eps = fr.phidot_eps;
    char what[128];
    for (int side = 1; side >= -1; side -= 2) {
        fu_mode edge = side > 0 ? FU_MODE_EDGE_FWD : FU_MODE_EDGE_BWD;
        fu_mode slip = side > 0 ? FU_MODE_FORWARD : FU_MODE_BACKWARD;
        double y[4] = {0.7, side * eps, PI / 2 + side * 0.05, 0.0};
        double hold = fu_model_hold_torque(&lund, y[1], y[2], 0.0, 0.0);
        double out = side * (fr.tau_c + fr.tau_v * eps);
        CHECK(fabs(fr.tau_v * eps - 0.1 * fr.tau_c) < 1e-15);
        /* tau_u giving the holding friction F = side (tau_c + frac tau_v eps) */
        const double fracs[] = {0.01, 0.5, 0.99};
        for (int i = 0; i < 3; i++) {
            double F = side * (fr.tau_c + fracs[i] * fr.tau_v * eps);
            fu_forces f = make_forces(&fr, 0.0, F + hold);
            snprintf(what, sizeof what, "karnopp edge %+d, F = %.6g", side, F);
            /* the premise: beyond the band's friction (tau_u, unclamped),
             * between tau_c and the friction outside */
            CHECK(fabs(f.tau_u) < fr.tau_s);
            CHECK(side > 0 ? f.tau_u < F : f.tau_u > F);
            CHECK(side > 0 ? (fr.tau_c < F && F < out)
                           : (out < F && F < -fr.tau_c));
            CHECK(fu_friction_initial_mode(&f, y) == edge);
            CHECK_CLOSE(fu_friction_torque(&f, edge, y), F, 1e-12, 1e-17);
            check_interior(&f, edge, y, what);
            /* slipping down to the edge: it slides */
            double y_from[4], y_past[4];
            memcpy(y_from, y, sizeof y);
            memcpy(y_past, y, sizeof y);
            y_from[1] = side * 1.0;
            y_past[1] = side * eps * (1 - 1e-9);
            int j = fired_root(&f, &f, slip, y_from, y_past, what);
            if (j >= 0) {
                fu_cause cause;
                CHECK(fu_friction_switch(&f, slip, j, y_past, &cause) == edge);
                CHECK(cause == FU_CAUSE_SLIDE);
                CHECK(y_past[1] == side * eps);
            }
            /* the friction it needs grows past tau_c + tau_v eps: the
             * slide ends there, not at tau_c */
            memcpy(y_past, y, sizeof y);
            fu_forces beyond = make_forces(&fr, 0.0, out * (1 + 1e-9) + hold);
            check_switch(&f, &beyond, edge, y, y_past, slip,
                         FU_CAUSE_SLIDE_END, PHIDOT_KEPT, what);
        }
        /* beyond tau_c + tau_v eps the arm slips out from the start, and
         * a slipping arm reaching the edge slips on */
        fu_forces f = make_forces(&fr, 0.0, out * (1 + 1e-6) + hold);
        CHECK(fu_friction_initial_mode(&f, y) == slip);
        double y_from[4], y_past[4];
        memcpy(y_from, y, sizeof y);
        memcpy(y_past, y, sizeof y);
        y_from[1] = side * 1.0;
        y_past[1] = side * eps * (1 - 1e-9);
        int j = fired_root(&f, &f, slip, y_from, y_past, "karnopp edge beyond");
        if (j >= 0) {
            fu_cause cause;
            CHECK(fu_friction_switch(&f, slip, j, y_past, &cause) == slip);
            CHECK(cause == FU_CAUSE_NONE);
        }
    }
}

static void test_smooth_roots(void)
{
    for (int k = 0; k < 2; k++) {
        fu_friction fr = make_friction(k ? FU_FRICTION_VISCOUS
                                         : FU_FRICTION_NONE, 0.002);
        CHECK(fu_friction_nroots(&fr, FU_MODE_SMOOTH) == 0);
    }
}

/* ---- initial modes ------------------------------------------------------ */

static void test_initial_mode(void)
{
    for (size_t k = 0; k < sizeof all_models / sizeof all_models[0]; k++) {
        fu_friction fr = make_friction(all_models[k], 0.002);
        double level = fr.model == FU_FRICTION_COULOMB ? fr.tau_c : fr.tau_s;
        /* upright at rest: tau_stick = tau_u exactly (s = 0, thetaddot = 0) */
        double rest[4] = {0.3, 0.0, 0.0, 0.0};
        double fwd[4] = {0.3, 1e-300, 1.0, 2.0};
        double bwd[4] = {0.3, -1e-300, 1.0, 2.0};
        fu_forces f0 = make_forces(&fr, 0.0, 0.0);
        fu_forces at = make_forces(&fr, 0.0, level);
        fu_forces at_neg = make_forces(&fr, 0.0, -level);
        fu_forces below = make_forces(&fr, 0.0, nextafter(level, 0));
        fu_forces below_neg = make_forces(&fr, 0.0, -nextafter(level, 0));
        switch (fr.model) {
        case FU_FRICTION_NONE:
        case FU_FRICTION_VISCOUS:
            CHECK(fu_friction_initial_mode(&f0, rest) == FU_MODE_SMOOTH);
            CHECK(fu_friction_initial_mode(&at, fwd) == FU_MODE_SMOOTH);
            CHECK(fu_friction_initial_mode(&at, bwd) == FU_MODE_SMOOTH);
            break;
        case FU_FRICTION_COULOMB:
        case FU_FRICTION_STICTION:
            CHECK(fu_friction_initial_mode(&f0, fwd) == FU_MODE_FORWARD);
            CHECK(fu_friction_initial_mode(&at_neg, fwd) == FU_MODE_FORWARD);
            CHECK(fu_friction_initial_mode(&f0, bwd) == FU_MODE_BACKWARD);
            CHECK(fu_friction_initial_mode(&at, bwd) == FU_MODE_BACKWARD);
            CHECK(fu_friction_initial_mode(&f0, rest) == FU_MODE_STUCK);
            CHECK(fu_friction_initial_mode(&below, rest) == FU_MODE_STUCK);
            CHECK(fu_friction_initial_mode(&below_neg, rest) == FU_MODE_STUCK);
            /* exactly at the threshold it breaks away */
            CHECK(fu_friction_initial_mode(&at, rest) == FU_MODE_FORWARD);
            CHECK(fu_friction_initial_mode(&at_neg, rest) == FU_MODE_BACKWARD);
            {
                /* the pendulum's push counts, not tau_u alone */
                double swing[4] = {0.0, 0.0, 1.0, 5.0};
                double push = fu_model_stick_torque(&lund, 1.0, 5.0, 0.0, 0.0);
                CHECK(fabs(push) > level);
                CHECK(fu_friction_initial_mode(&f0, swing)
                      == (push > 0 ? FU_MODE_FORWARD : FU_MODE_BACKWARD));
                fu_forces cancel = make_forces(&fr, 0.0, -push);
                CHECK(fu_friction_initial_mode(&cancel, swing) == FU_MODE_STUCK);
            }
            break;
        case FU_FRICTION_KARNOPP: {
            /* (exactly on an edge the mode depends on where the dynamics
             * lead: into the band, out, or along the edge) */
            double in_band[4] = {0.3, 0.5 * fr.phidot_eps, 1.0, 2.0};
            double out[4] = {0.3, 1.5 * fr.phidot_eps, 1.0, 2.0};
            double out_neg[4] = {0.3, -1.5 * fr.phidot_eps, 1.0, 2.0};
            CHECK(fu_friction_initial_mode(&f0, out) == FU_MODE_FORWARD);
            CHECK(fu_friction_initial_mode(&at, out) == FU_MODE_FORWARD);
            CHECK(fu_friction_initial_mode(&f0, out_neg) == FU_MODE_BACKWARD);
            CHECK(fu_friction_initial_mode(&f0, rest) == FU_MODE_BAND_HOLD);
            CHECK(fu_friction_initial_mode(&below, in_band) == FU_MODE_BAND_HOLD);
            CHECK(fu_friction_initial_mode(&below_neg, in_band)
                  == FU_MODE_BAND_HOLD);
            CHECK(fu_friction_initial_mode(&at, in_band)
                  == FU_MODE_BAND_PUSH_FWD);
            CHECK(fu_friction_initial_mode(&at_neg, rest)
                  == FU_MODE_BAND_PUSH_BWD);
            break;
        }
        }
    }
}

/* ---- mode column, names -------------------------------------------------- */

static void test_codes_and_names(void)
{
    CHECK(fu_friction_mode_code(FU_MODE_FORWARD, 0.5) == 1);
    CHECK(fu_friction_mode_code(FU_MODE_FORWARD, -1e-14) == 1);
    CHECK(fu_friction_mode_code(FU_MODE_BACKWARD, -0.5) == -1);
    CHECK(fu_friction_mode_code(FU_MODE_BACKWARD, 1e-14) == -1);
    CHECK(fu_friction_mode_code(FU_MODE_STUCK, 0.0) == 0);
    CHECK(fu_friction_mode_code(FU_MODE_BAND_HOLD, 0.01) == 0);
    CHECK(fu_friction_mode_code(FU_MODE_BAND_PUSH_FWD, 0.01) == 0);
    CHECK(fu_friction_mode_code(FU_MODE_BAND_PUSH_BWD, -0.01) == 0);
    CHECK(fu_friction_mode_code(FU_MODE_SMOOTH, 2.0) == 1);
    CHECK(fu_friction_mode_code(FU_MODE_SMOOTH, -2.0) == -1);
    CHECK(fu_friction_mode_code(FU_MODE_SMOOTH, 0.0) == 0);

    const char *names[] = {"none", "viscous", "coulomb", "stiction", "karnopp"};
    for (int k = 0; k < 5; k++) {
        const char *n = fu_friction_model_name(all_models[k]);
        CHECK(n != NULL && strcmp(n, names[k]) == 0);
        fu_friction_model back = FU_FRICTION_NONE;
        CHECK(fu_friction_model_parse(names[k], &back) == 0);
        CHECK(back == all_models[k]);
    }
    fu_friction_model out = FU_FRICTION_KARNOPP;
    CHECK(fu_friction_model_parse("", &out) == -1);
    CHECK(fu_friction_model_parse("stict", &out) == -1);
    CHECK(fu_friction_model_parse("stiction ", &out) == -1);
    CHECK(fu_friction_model_parse("dahl", &out) == -1);
    CHECK(out == FU_FRICTION_KARNOPP);

    struct { fu_cause c; const char *name; } causes[] = {
        {FU_CAUSE_STICK, "stick"}, {FU_CAUSE_BREAKAWAY, "breakaway"},
        {FU_CAUSE_REVERSAL, "reversal"}, {FU_CAUSE_BAND_ENTER, "band_enter"},
        {FU_CAUSE_BAND_EXIT, "band_exit"}};
    for (int k = 0; k < 5; k++) {
        const char *n = fu_friction_cause_name(causes[k].c);
        CHECK(n != NULL && strcmp(n, causes[k].name) == 0);
    }
    /* every cause and every mode has a distinct, non-empty name */
    for (int a = FU_CAUSE_NONE; a <= FU_CAUSE_SLIDE_END; a++) {
        const char *na = fu_friction_cause_name((fu_cause)a);
        CHECK(na != NULL && na[0] != '\0');
        for (int b = a + 1; b <= FU_CAUSE_SLIDE_END; b++) {
            const char *nb = fu_friction_cause_name((fu_cause)b);
            CHECK(na == NULL || nb == NULL || strcmp(na, nb) != 0);
        }
    }
    const char *mode_names[] = {"smooth", "forward", "backward", "stuck",
                                "band_hold"};
    for (int m = 0; m < 5; m++) {
        const char *n = fu_friction_mode_name((fu_mode)m);
        CHECK(n != NULL && strcmp(n, mode_names[m]) == 0);
    }
    for (int a = FU_MODE_SMOOTH; a <= FU_MODE_EDGE_BWD; a++) {
        const char *na = fu_friction_mode_name((fu_mode)a);
        CHECK(na != NULL && na[0] != '\0');
        for (int b = a + 1; b <= FU_MODE_EDGE_BWD; b++) {
            const char *nb = fu_friction_mode_name((fu_mode)b);
            CHECK(na == NULL || nb == NULL || strcmp(na, nb) != 0);
        }
    }
}

/* ---- restarts at input discontinuities ------------------------------------ */

/* After a jump of tau_u the mode is the initial mode at the new tau_u; the
 * cause is NONE exactly when the mode stays. */
static void test_restart(void)
{
    fu_friction_model models[3] = {FU_FRICTION_COULOMB, FU_FRICTION_STICTION,
                                   FU_FRICTION_KARNOPP};
    for (int k = 0; k < 3; k++) {
        fu_friction fr = make_friction(models[k], 0.002);
        for (int i = 0; i < 300; i++) {
            double y[4];
            random_y(y, 0.0);
            fu_forces before = make_forces(&fr, 1e-4, uniform(-0.03, 0.03));
            if (i % 3 == 0)
                y[1] = uniform(-3, 3);
            else if (i % 3 == 1 && fr.model == FU_FRICTION_KARNOPP)
                y[1] = uniform(-0.99, 0.99) * fr.phidot_eps;
            fu_mode m = fu_friction_initial_mode(&before, y);
            fu_forces after = make_forces(&fr, 1e-4, uniform(-0.03, 0.03));
            fu_cause cause = FU_CAUSE_STICK;
            fu_mode next = fu_friction_restart(&after, m, y, &cause);
            CHECK(next == fu_friction_initial_mode(&after, y));
            CHECK((cause == FU_CAUSE_NONE) == (next == m));
            if (m == FU_MODE_STUCK && next != m)
                CHECK(cause == FU_CAUSE_BREAKAWAY);
        }
    }
    /* a step lifts tau_u of a stuck arm (upright, at rest) to tau_s */
    fu_friction fr = make_friction(FU_FRICTION_STICTION, 0.0);
    double y[4] = {0.5, 0.0, 0.0, 0.0};
    fu_forces step = make_forces(&fr, 0.0, fr.tau_s);
    fu_cause cause;
    CHECK(fu_friction_restart(&step, FU_MODE_STUCK, y, &cause)
          == FU_MODE_FORWARD);
    CHECK(cause == FU_CAUSE_BREAKAWAY);
    step.tau_u = -2 * fr.tau_s;
    CHECK(fu_friction_restart(&step, FU_MODE_STUCK, y, &cause)
          == FU_MODE_BACKWARD);
    CHECK(cause == FU_CAUSE_BREAKAWAY);
    step.tau_u = 0.5 * fr.tau_s;
    CHECK(fu_friction_restart(&step, FU_MODE_STUCK, y, &cause)
          == FU_MODE_STUCK);
    CHECK(cause == FU_CAUSE_NONE);
}

int main(void)
{
    test_slipping_rhs();
    test_stuck_rhs();
    test_karnopp_band();
    test_roots_exact(FU_FRICTION_COULOMB);
    test_roots_exact(FU_FRICTION_STICTION);
    test_coulomb_ignores_tau_s();
    test_tie_sticks();
    test_roots_karnopp();
    test_karnopp_edges();
    test_karnopp_edge_viscous();
    test_smooth_roots();
    test_initial_mode();
    test_codes_and_names();
    test_restart();
    return check_done();
}
