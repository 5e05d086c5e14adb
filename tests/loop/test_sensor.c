/* The loop's sensor and a sampled law's output path, against their
 * definitions (furuta/measure.h, furuta/control.h):
 *
 * - an inactive sensor reads the exact state, bit for bit;
 * - the encoders of the loop are the rows' (fu_measure_apply with the same
 *   seed gives the same angles, read by read);
 * - the velocity estimators on a ramp q_k = a k T against their closed
 *   forms: difference 0 then a; tustin and backward_euler
 *   v_k = a (1 - rho^k), rho = (2 - wT)/(2 + wT) and 1/(1 + wT); on
 *   quantised angles the difference is a whole number of counts per T;
 * - the amplifier: rounding to the resolution, the dead zone, the limit;
 * - the delay: whole periods shift the held u by exactly n samples (0
 *   before), a fraction leaves the samples alone and applies u_j at
 *   j T + delay. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "furuta/control.h"
#include "furuta/measure.h"

static const double two_pi = 6.28318530717958647692;

static void inactive_copies(void)
{
    fu_sensor s = { { 0, 0.0, 1 }, FU_VEL_EXACT, 50.0 };
    fu_sensor_state st;
    CHECK(!fu_sensor_active(&s));
    fu_sensor_init(&st, &s, 0.001);
    const double y[4] = { 0.1, -2.5, 3.0, 1e-300 };
    double m[4];
    for (int k = 0; k < 3; k++) {
        fu_sensor_read(&st, y, m);
        CHECK(memcmp(m, y, sizeof m) == 0);
    }
}

static void encoders_are_the_rows(void)
{
    const fu_measure enc = { 4096, 0.002, 7 };
    fu_sensor s = { enc, FU_VEL_EXACT, 50.0 };
    fu_sensor_state st;
    fu_measure_state rows;
    CHECK(fu_sensor_active(&s));
    fu_sensor_init(&st, &s, 0.001);
    fu_measure_init(&rows, &enc);
    for (int k = 0; k < 1000; k++) {
        const double y[4] = { 0.01 * k, 0.3, 1.0 - 0.002 * k, -0.7 };
        double m[4], phi = y[0], theta = y[2];
        fu_sensor_read(&st, y, m);
        fu_measure_apply(&rows, &phi, &theta);
        CHECK(m[0] == phi && m[2] == theta);
        CHECK(m[1] == y[1] && m[3] == y[3]);   /* exact velocities */
        /* a whole number of counts */
        const double q = two_pi / 4096;
        CHECK(m[0] == nearbyint(m[0] / q) * q);
    }
}

/* The estimator `v` on the ramp phi_k = a k T, theta_k = -a k T: v_k of
 * both joints against want(k). */
static void ramp(fu_velocity v, double w, double T, double a,
                 double (*want)(int k, double a, double rho), double rho)
{
    fu_sensor s = { { 0, 0.0, 1 }, v, w };
    fu_sensor_state st;
    fu_sensor_init(&st, &s, T);
    for (int k = 0; k < 400; k++) {
        const double y[4] = { a * k * T, 123.0, -a * k * T, 456.0 };
        double m[4];
        fu_sensor_read(&st, y, m);
        CHECK(m[0] == y[0] && m[2] == y[2]);
        CHECK_CLOSE(m[1], want(k, a, rho), 1e-12, 1e-12);
        CHECK_CLOSE(m[3], -want(k, a, rho), 1e-12, 1e-12);
    }
}

static double want_difference(int k, double a, double rho)
{
    (void)rho;
    return k == 0 ? 0.0 : a;
}

static double want_filter(int k, double a, double rho)
{
    return a * (1.0 - pow(rho, k));
}

static void estimators(void)
{
    const double T = 0.001, a = 2.5;
    ramp(FU_VEL_DIFFERENCE, 50.0, T, a, want_difference, 0.0);
    for (int i = 0; i < 3; i++) {
        const double w = (double[]){ 50.0, 500.0, 5000.0 }[i];
        ramp(FU_VEL_TUSTIN, w, T, a, want_filter,
             (2.0 - w * T) / (2.0 + w * T));
        ramp(FU_VEL_BACKWARD_EULER, w, T, a, want_filter, 1.0 / (1.0 + w * T));
    }
}

static void difference_of_counts(void)
{
    const double T = 0.002, q = two_pi / 1024;
    fu_sensor s = { { 1024, 0.0, 1 }, FU_VEL_DIFFERENCE, 50.0 };
    fu_sensor_state st;
    fu_sensor_init(&st, &s, T);
    double last = 0.0;
    for (int k = 0; k < 500; k++) {
        const double y[4] = { sin(0.01 * k), 0.0, 0.5 * cos(0.013 * k), 0.0 };
        double m[4];
        fu_sensor_read(&st, y, m);
        const double counts = m[1] * T / q;
        CHECK_CLOSE(counts, nearbyint(counts), 0, 1e-9);
        if (k > 0)
            CHECK(m[1] == (m[0] - last) / T);
        last = m[0];
    }
}

static fu_control law(double period, double limit)
{
    fu_control c;
    memset(&c, 0, sizeof c);
    c.law = FU_LAW_FEEDBACK;
    c.period = period;
    c.limit = limit;
    return c;
}

static void amplifier(void)
{
    fu_control c = law(0.001, 0.5);
    c.resolution = 0.01;
    c.dead_zone = 0.025;
    for (int i = -2000; i <= 2000; i++) {
        const double u = i * 0.000371;
        double want = nearbyint(u / 0.01) * 0.01;
        want = fabs(want) <= 0.025 ? 0.0 : want - copysign(0.025, want);
        want = fmax(-0.5, fmin(want, 0.5));
        const double got = fu_control_amplify(&c, u);
        CHECK(got == want);
        CHECK(!signbit(got) || got != 0.0);   /* one zero */
    }
    CHECK(fu_control_amplify(&c, 0.021) == 0.0);      /* 0.02: in the zone */
    CHECK_CLOSE(fu_control_amplify(&c, 0.031), 0.005, 1e-13, 0);
    CHECK_CLOSE(fu_control_amplify(&c, 0.046), 0.025, 1e-15, 0);
    CHECK(fu_control_amplify(&c, 7.0) == 0.5);
    CHECK(fu_control_amplify(&c, -7.0) == -0.5);
    fu_control plain = law(0.001, 0.0);
    CHECK(fu_control_amplify(&plain, -1.2345) == -1.2345);
}

static void delays(void)
{
    const double T = 0.00390625;
    fu_control c = law(T, 0.0);
    fu_ctl_state st;
    memset(&st, 0, sizeof st);
    c.delay = 3 * T;
    CHECK(!fu_control_apply_between(&c));
    for (long k = 0; k < 3000; k++) {   /* past the queue's length */
        fu_control_hold(&c, &st, k, 1.0 + k);
        CHECK(st.held == (k >= 3 ? 1.0 + (k - 3) : 0.0));
    }
    c.delay = 0.003 / 0.001 * T;   /* 3.0000000000000004 periods */
    memset(&st, 0, sizeof st);
    CHECK(!fu_control_apply_between(&c));
    fu_control_hold(&c, &st, 0, 5.0);
    CHECK(st.held == 0.0);
    c.delay = 2.5 * T;
    CHECK(fu_control_apply_between(&c));
    CHECK(fu_control_apply_time(&c, 4) == 6.5 * T);
    memset(&st, 0, sizeof st);
    for (long k = 0; k < 2000; k++) {
        fu_control_hold(&c, &st, k, 1.0 + k);
        CHECK(st.held == (k >= 3 ? 1.0 + (k - 3) : 0.0));   /* unchanged */
        if (k >= 2) {   /* u_{k-2} acts at (k + 0.5) T */
            fu_control_apply(&c, &st, k - 2);
            CHECK(st.held == 1.0 + (k - 2));
        }
    }
}

int main(void)
{
    inactive_copies();
    encoders_are_the_rows();
    estimators();
    difference_of_counts();
    amplifier();
    delays();
    return check_done();
}
