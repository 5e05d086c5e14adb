/* Unit tests of the pendulum joint's friction modes and of both joints
 * together (furuta/friction.h; the derivation (S1)-(S4) in src/friction.c).
 *
 * Checked on random states and parameter sets (beta_s != beta included):
 * - pendulum stuck: the right-hand side is (S1) with thetadot' = theta' = 0,
 *   and with its friction torque F_p as tau_theta = -F_p, eq. (24)
 *   (fu_model_accel, an independent route through D^-1) gives thetaddot = 0
 *   to rounding and the same phiddot;
 * - both stuck: F_a = tau_u, F_p = delta sin(theta), all derivatives 0;
 * - pendulum slipping: eq. (24) with tau_theta = -(+-tau_c + b_theta
 *   thetadot), and with the arm stuck MODEL.md's simple pendulum;
 * - at thetadot = 0, thetaddot > 0 exactly when F_p is below the stuck
 *   constraint torque (the basis of the stick and breakaway rules);
 * - root functions: inside a mode none has fired; the events give the
 *   documented next modes and causes, and a joint's switch re-decides a
 *   stuck other one;
 * - the pendulum smooth: fu_friction_event and fu_friction_restart_modes
 *   are fu_friction_switch and fu_friction_restart. */
#include "check.h"
#include "rng.h"
#include "furuta/friction.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846

static const fu_params lund = {0.0033472, 0.003885234375, 0.002487890625,
                               0.097624828125, 0.003885234375};

static uint64_t rng_state = 0x9E3779B97F4A7C15ULL;

static double uniform(double lo, double hi)
{
    return lo + (hi - lo) * rng_unit(rng_splitmix64(&rng_state));
}

/* A random valid parameter set, beta_s in [0.3, 1.7] beta. */
static fu_params random_params(void)
{
    fu_params p;
    do {
        p.alpha = uniform(0.001, 0.01);
        p.beta = uniform(0.001, 0.01);
        p.gamma = uniform(-1, 1) * sqrt(p.alpha * p.beta);
        p.delta = uniform(0.02, 0.5);
        p.beta_s = p.beta * uniform(0.3, 1.7);
    } while (fu_model_check(&p) != NULL);
    return p;
}

static fu_friction arm_stiction = {FU_FRICTION_STICTION, 0.01, 0.015, 0.0005,
                                   0.0};
static fu_friction pend_stiction = {FU_FRICTION_STICTION, 0.002, 0.003, 0.0,
                                    0.0};

static fu_forces forces(const fu_params *p, const fu_friction *fr,
                        const fu_friction *frp, fu_mode pend, double tau_u)
{
    fu_forces f = {p, fr, 0.0001, tau_u, frp, pend};
    return f;
}

static const fu_mode arm_modes[] = {FU_MODE_FORWARD, FU_MODE_BACKWARD,
                                    FU_MODE_STUCK};

/* (S1)-(S3) against eq. (24) */
static void test_pendulum_stuck(void)
{
    double worst_thetaddot = 0, worst_phiddot = 0;
    for (int n = 0; n < 2000; n++) {
        const fu_params p = n == 0 ? lund : random_params();
        const fu_mode arm = arm_modes[n % 3];
        double y[4] = {uniform(-3, 3), arm == FU_MODE_STUCK ? 0.0
                                                            : uniform(-8, 8),
                       uniform(-PI, PI), 0.0};
        if (arm == FU_MODE_FORWARD)
            y[1] = fabs(y[1]);
        if (arm == FU_MODE_BACKWARD)
            y[1] = -fabs(y[1]);
        const double tau_u = uniform(-0.05, 0.05);
        const fu_forces f = forces(&p, &arm_stiction, &pend_stiction,
                                   FU_MODE_STUCK, tau_u);
        double ydot[4];
        fu_friction_rhs(&f, arm, y, ydot);
        CHECK(ydot[2] == 0.0 && ydot[3] == 0.0 && ydot[0] == y[1]);
        const double Fa = fu_friction_torque(&f, arm, y);
        const double Fp = fu_friction_pend_torque(&f, arm, y);
        const double s = sin(y[2]);
        if (arm == FU_MODE_STUCK) {   /* (S4) */
            CHECK(ydot[1] == 0.0);
            CHECK(Fa == tau_u);
            CHECK_CLOSE(Fp, p.delta * s, 0, 1e-17);
            continue;
        }
        CHECK_CLOSE(Fa, (arm == FU_MODE_FORWARD ? 1 : -1) * arm_stiction.tau_c
                    + arm_stiction.tau_v * y[1], 1e-15, 0);
        double phiddot, thetaddot;
        fu_model_accel(&p, y[1], y[2], y[3], tau_u - Fa, -Fp, &phiddot,
                       &thetaddot);
        /* thetaddot's scale: the size of the torques over beta */
        const double scale = (fabs(p.delta) + p.beta_s * y[1] * y[1]
                              + fabs(tau_u - Fa)) / p.beta;
        worst_thetaddot = fmax(worst_thetaddot, fabs(thetaddot) / scale);
        worst_phiddot = fmax(worst_phiddot, fabs(phiddot - ydot[1])
                             / (fabs(ydot[1]) + scale));
        CHECK_CLOSE(ydot[1], (tau_u - Fa) / (p.alpha + p.beta_s * s * s),
                    1e-15, 0);
    }
    fprintf(stderr, "pendulum stuck: eq. (24) gives |thetaddot| <= %.3g, "
            "phiddot within %.3g (relative to the torque scale)\n",
            worst_thetaddot, worst_phiddot);
    CHECK(worst_thetaddot < 1e-12);
    CHECK(worst_phiddot < 1e-12);
}

/* pendulum slipping: eq. (24) with its Coulomb torque; with the arm stuck,
 * the simple pendulum */
static void test_pendulum_slipping(void)
{
    for (int n = 0; n < 500; n++) {
        const fu_params p = random_params();
        const fu_mode pm = n % 2 ? FU_MODE_FORWARD : FU_MODE_BACKWARD;
        const double sg = pm == FU_MODE_FORWARD ? 1 : -1;
        double y[4] = {0, uniform(0.1, 5), uniform(-PI, PI),
                       sg * uniform(0.01, 5)};
        const double tau_u = uniform(-0.05, 0.05);
        const fu_forces f = forces(&p, &arm_stiction, &pend_stiction, pm,
                                   tau_u);
        const double Fp = fu_friction_pend_torque(&f, FU_MODE_FORWARD, y);
        CHECK(Fp == sg * pend_stiction.tau_c + f.b_theta * y[3]);
        double ydot[4], phiddot, thetaddot;
        fu_friction_rhs(&f, FU_MODE_FORWARD, y, ydot);
        fu_model_accel(&p, y[1], y[2], y[3],
                       tau_u - fu_friction_torque(&f, FU_MODE_FORWARD, y),
                       -Fp, &phiddot, &thetaddot);
        CHECK(ydot[1] == phiddot && ydot[3] == thetaddot);
        y[1] = 0.0;
        fu_friction_rhs(&f, FU_MODE_STUCK, y, ydot);
        CHECK(ydot[1] == 0.0);
        CHECK_CLOSE(ydot[3], (p.delta * sin(y[2]) - Fp) / p.beta, 1e-14, 0);
    }
}

/* thetaddot at thetadot = 0 changes sign where F_p crosses the stuck
 * constraint torque */
static void test_stick_rule(void)
{
    for (int n = 0; n < 500; n++) {
        const fu_params p = random_params();
        const fu_mode arm = arm_modes[n % 3];
        double y[4] = {0, arm == FU_MODE_STUCK ? 0.0 : uniform(0.1, 5),
                       uniform(-PI, PI), 0.0};
        if (arm == FU_MODE_BACKWARD)
            y[1] = -y[1];
        const fu_forces held = forces(&p, &arm_stiction, &pend_stiction,
                                      FU_MODE_STUCK, uniform(-0.05, 0.05));
        const double hold = fu_friction_pend_torque(&held, arm, y);
        for (int side = -1; side <= 1; side += 2) {
            /* a pendulum friction F just below / above hold, as a slipping
             * mode with tau_c chosen to give it */
            const double F = hold + side * 1e-3;
            fu_friction frp = pend_stiction;
            frp.tau_c = fabs(F);
            fu_forces f = held;
            f.frp = &frp;
            f.b_theta = 0.0;
            f.pend = F > 0 ? FU_MODE_FORWARD : FU_MODE_BACKWARD;
            double ydot[4];
            fu_friction_rhs(&f, arm, y, ydot);
            CHECK(side < 0 ? ydot[3] > 0 : ydot[3] < 0);
        }
    }
}

static int count_fired(const double *before, const double *after,
                       const int *dir, int n, int *which)
{
    int fired = 0;
    for (int i = 0; i < n; i++) {
        const int crossed = dir[i] > 0 ? before[i] < 0 && after[i] >= 0
                                       : before[i] > 0 && after[i] <= 0;
        if (crossed) {
            fired++;
            *which = i;
        }
    }
    return fired;
}

/* The pendulum's own switches, the arm slipping (gamma = 0: no coupling,
 * so the rules are the simple pendulum's) and with the Lund rig. */
static void test_pendulum_events(void)
{
    const fu_params p = lund;
    int dir[2];
    double g0[2], g1[2];
    /* slipping forward, thetadot falls through 0; gravity (S3) = delta s
     * with the arm stuck */
    for (int k = 0; k < 4; k++) {
        const double theta = (const double[]){PI + 0.01, PI + 0.025, PI - 0.01,
                                              PI - 0.05}[k];
        double y0[4] = {0, 0, theta, 1e-6}, y1[4] = {0, 0, theta, -1e-12};
        fu_forces f = forces(&p, &arm_stiction, &pend_stiction,
                             FU_MODE_FORWARD, 0.0);
        CHECK(fu_friction_pend_nroots(FU_MODE_FORWARD) == 1);
        fu_friction_pend_root_dirs(FU_MODE_FORWARD, dir);
        fu_friction_pend_roots(&f, FU_MODE_STUCK, y0, g0);
        fu_friction_pend_roots(&f, FU_MODE_STUCK, y1, g1);
        int which = -1;
        CHECK(count_fired(g0, g1, dir, 1, &which) == 1);
        const int na = fu_friction_nroots(&arm_stiction, FU_MODE_STUCK);
        const fu_transition tr = fu_friction_event(&f, FU_MODE_STUCK,
                                                   na + which, y1);
        CHECK(y1[3] == 0.0);
        const double grav = p.delta * sin(theta);
        const fu_mode want = fabs(grav) <= pend_stiction.tau_s
                             ? FU_MODE_STUCK
                             : grav > 0 ? FU_MODE_FORWARD : FU_MODE_BACKWARD;
        CHECK(tr.pend == want);
        CHECK(tr.pend_cause == (want == FU_MODE_STUCK ? FU_CAUSE_STICK
                                : want == FU_MODE_BACKWARD ? FU_CAUSE_REVERSAL
                                                           : FU_CAUSE_NONE));
        /* the arm was stuck with tau_u = 0 and stays stuck */
        CHECK(tr.arm == FU_MODE_STUCK && tr.arm_cause == FU_CAUSE_NONE);
    }
    /* stuck; both roots silent inside, one fires when F_p passes tau_s */
    {
        double y[4] = {0, 0, PI - 0.02, 0};
        fu_forces f = forces(&p, &arm_stiction, &pend_stiction, FU_MODE_STUCK,
                             0.0);
        CHECK(fu_friction_pend_nroots(FU_MODE_STUCK) == 2);
        fu_friction_pend_root_dirs(FU_MODE_STUCK, dir);
        fu_friction_pend_roots(&f, FU_MODE_STUCK, y, g0);
        CHECK(g0[0] < 0 && g0[1] > 0);
        /* the arm slipping forward with a large drive: phiddot lifts F_p
         * (-gamma cos(theta) phiddot > 0 near hanging) above tau_s */
        double ys[4] = {0, 1e-9, PI - 0.02, 0};
        f.tau_u = 0.02;
        fu_friction_pend_roots(&f, FU_MODE_FORWARD, ys, g1);
        int which = -1;
        CHECK(count_fired(g0, g1, dir, 2, &which) == 1 && which == 0);
        const int na = fu_friction_nroots(&arm_stiction, FU_MODE_FORWARD);
        const fu_transition tr = fu_friction_event(&f, FU_MODE_FORWARD,
                                                   na + which, ys);
        CHECK(tr.pend == FU_MODE_FORWARD && tr.pend_cause == FU_CAUSE_BREAKAWAY);
        CHECK(tr.arm == FU_MODE_FORWARD && tr.arm_cause == FU_CAUSE_NONE);
    }
    /* both stuck, tau_u passes tau_s: the arm breaks away; near hanging
     * at PI - 0.02 the jump of F_p (S3) breaks the pendulum away too, at
     * PI + 0.02 it stays */
    for (int k = 0; k < 2; k++) {
        double y[4] = {0, 0, k ? PI + 0.02 : PI - 0.02, 0};
        fu_forces f = forces(&p, &arm_stiction, &pend_stiction, FU_MODE_STUCK,
                             0.0150001);
        const fu_transition tr = fu_friction_event(&f, FU_MODE_STUCK, 0, y);
        CHECK(tr.arm == FU_MODE_FORWARD && tr.arm_cause == FU_CAUSE_BREAKAWAY);
        if (k == 0)
            CHECK(tr.pend == FU_MODE_FORWARD
                  && tr.pend_cause == FU_CAUSE_BREAKAWAY);
        else
            CHECK(tr.pend == FU_MODE_STUCK && tr.pend_cause == FU_CAUSE_NONE);
    }
    CHECK(strcmp(fu_friction_pend_cause_name(FU_CAUSE_STICK), "stick_theta")
          == 0);
    CHECK(strcmp(fu_friction_pend_cause_name(FU_CAUSE_BREAKAWAY),
                 "breakaway_theta") == 0);
    CHECK(strcmp(fu_friction_pend_cause_name(FU_CAUSE_REVERSAL),
                 "reversal_theta") == 0);
}

/* Starting at rest: both stuck when gravity and tau_u are within the
 * levels, each joint by the sign of its velocity otherwise. */
static void test_initial(void)
{
    const fu_params p = lund;
    fu_forces f = forces(&p, &arm_stiction, &pend_stiction, FU_MODE_SMOOTH,
                         0.0);
    double y[4] = {0, 0, PI + 0.01, 0};
    fu_transition tr = fu_friction_initial_modes(&f, y);
    CHECK(tr.arm == FU_MODE_STUCK && tr.pend == FU_MODE_STUCK);
    y[3] = -0.5;
    tr = fu_friction_initial_modes(&f, y);
    CHECK(tr.pend == FU_MODE_BACKWARD && tr.arm == FU_MODE_STUCK);
    y[3] = 0.0;
    y[2] = PI - 0.5;   /* gravity beats tau_s: slips forward */
    tr = fu_friction_initial_modes(&f, y);
    CHECK(tr.pend == FU_MODE_FORWARD);
    /* the result is consistent: the joints at rest that slip accelerate
     * the way they slip */
    fu_forces g = f;
    g.pend = tr.pend;
    double ydot[4];
    fu_friction_rhs(&g, tr.arm, y, ydot);
    CHECK(ydot[3] > 0);
    CHECK(tr.arm == FU_MODE_STUCK || (tr.arm == FU_MODE_FORWARD
                                      ? ydot[1] > 0 : ydot[1] < 0));
}

/* The pendulum smooth: the two-joint functions are the arm's. */
static void test_smooth_pendulum_is_arm_only(void)
{
    const fu_friction none = {FU_FRICTION_NONE, 0, 0, 0, 0};
    for (int n = 0; n < 300; n++) {
        const fu_params p = random_params();
        const fu_mode arm = arm_modes[n % 3];
        double y[4] = {0, arm == FU_MODE_STUCK ? 0.0 : (n % 3 ? -1e-12 : 1e-12),
                       uniform(-PI, PI), uniform(-5, 5)};
        const fu_forces f = forces(&p, &arm_stiction,
                                   n % 2 ? &none : NULL, FU_MODE_SMOOTH,
                                   uniform(-0.03, 0.03));
        double ya[4], yb[4];
        memcpy(ya, y, sizeof y);
        memcpy(yb, y, sizeof y);
        fu_cause cause;
        const fu_mode m = fu_friction_switch(&f, arm, 0, ya, &cause);
        const fu_transition tr = fu_friction_event(&f, arm, 0, yb);
        CHECK(tr.arm == m && tr.arm_cause == cause);
        CHECK(tr.pend == FU_MODE_SMOOTH && tr.pend_cause == FU_CAUSE_NONE);
        CHECK(memcmp(ya, yb, sizeof ya) == 0);
        const fu_mode r = fu_friction_restart(&f, arm, y, &cause);
        const fu_transition rt = fu_friction_restart_modes(&f, arm, y);
        CHECK(rt.arm == r && rt.arm_cause == cause);
        CHECK(fu_friction_initial_modes(&f, y).arm
              == fu_friction_initial_mode(&f, y));
        CHECK(fu_friction_pend_torque(&f, arm, y) == f.b_theta * y[3]);
    }
}

int main(void)
{
    test_pendulum_stuck();
    test_pendulum_slipping();
    test_stick_rule();
    test_pendulum_events();
    test_initial();
    test_smooth_pendulum_is_arm_only();
    return check_done();
}
