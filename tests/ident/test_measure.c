/* Unit tests of furuta/measure.h: the generator against reference values
 * (splitmix64 seeding and xoshiro256**, computed independently), the same
 * stream for the same seed and different streams for different seeds, the
 * uniform and Gaussian deviates' statistics, and the encoder: quantised
 * values are whole multiples of the step, within half a step of the input,
 * and noise then quantisation in that order. */
#include "check.h"
#include "furuta/measure.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#define TWO_PI 6.28318530717958647692

static void test_reference_values(void)
{
    /* splitmix64 of seed 0 then xoshiro256**: Python big integers
     * (tests/ident/meson.build says how) */
    const struct { long seed; uint64_t s0, out[3]; } ref[] = {
        { 0, 0xe220a8397b1dcdafu,
          { 0x99ec5f36cb75f2b4u, 0xbf6e1f784956452au, 0x1a5f849d4933e6e0u } },
        { 1, 0x910a2dec89025cc1u,
          { 0xb3f2af6d0fc710c5u, 0x853b559647364ceau, 0x92f89756082a4514u } },
        { 12345, 0x22118258a9d111a0u,
          { 0xbe6a36374160d49bu, 0x214aaa0637a688c6u, 0xf69d16de9954d388u } },
    };
    for (size_t k = 0; k < sizeof ref / sizeof ref[0]; k++) {
        const fu_measure m = { 0, 0.0, ref[k].seed };
        fu_measure_state st;
        fu_measure_init(&st, &m);
        CHECK(st.s[0] == ref[k].s0);
        for (int i = 0; i < 3; i++)
            CHECK(fu_measure_next(&st) == ref[k].out[i]);
    }
}

static void test_determinism(void)
{
    const fu_measure a = { 0, 1.0, 7 }, b = { 0, 1.0, 8 };
    fu_measure_state s1, s2, s3;
    fu_measure_init(&s1, &a);
    fu_measure_init(&s2, &a);
    fu_measure_init(&s3, &b);
    int differ = 0;
    for (int i = 0; i < 1000; i++) {
        double x1 = 0, y1 = 0, x2 = 0, y2 = 0, x3 = 0, y3 = 0;
        fu_measure_apply(&s1, &x1, &y1);
        fu_measure_apply(&s2, &x2, &y2);
        fu_measure_apply(&s3, &x3, &y3);
        CHECK(memcmp(&x1, &x2, sizeof x1) == 0);
        CHECK(memcmp(&y1, &y2, sizeof y1) == 0);
        differ += x1 != x3;
    }
    CHECK(differ == 1000);
}

static void test_statistics(void)
{
    const fu_measure m = { 0, 0.0, 1 };
    fu_measure_state st;
    fu_measure_init(&st, &m);
    enum { N = 200000 };
    double su = 0.0, suu = 0.0, umin = 1.0, umax = 0.0;
    for (int i = 0; i < N; i++) {
        const double u = fu_measure_uniform(&st);
        CHECK(u >= 0.0 && u < 1.0);
        su += u;
        suu += u * u;
        umin = fmin(umin, u);
        umax = fmax(umax, u);
    }
    CHECK_CLOSE(su / N, 0.5, 0.0, 4.0 * sqrt(1.0 / 12.0 / N));
    CHECK_CLOSE(suu / N - (su / N) * (su / N), 1.0 / 12.0, 0.01, 0.0);
    CHECK(umin < 1e-4 && umax > 1.0 - 1e-4);

    double s1 = 0.0, s2 = 0.0, s3 = 0.0, s4 = 0.0, corr = 0.0;
    long beyond3 = 0;
    for (int i = 0; i < N; i++) {
        double z1, z2;
        fu_measure_gauss_pair(&st, &z1, &z2);
        s1 += z1 + z2;
        s2 += z1 * z1 + z2 * z2;
        s3 += z1 * z1 * z1 + z2 * z2 * z2;
        s4 += z1 * z1 * z1 * z1 + z2 * z2 * z2 * z2;
        corr += z1 * z2;
        beyond3 += (fabs(z1) > 3.0) + (fabs(z2) > 3.0);
    }
    const double n = 2.0 * N;
    CHECK_CLOSE(s1 / n, 0.0, 0.0, 4.0 / sqrt(n));
    CHECK_CLOSE(s2 / n, 1.0, 0.0, 4.0 * sqrt(2.0 / n));
    CHECK_CLOSE(s3 / n, 0.0, 0.0, 4.0 * sqrt(15.0 / n));
    CHECK_CLOSE(s4 / n, 3.0, 0.0, 4.0 * sqrt(96.0 / n));
    CHECK_CLOSE(corr / N, 0.0, 0.0, 4.0 / sqrt((double)N));
    /* P(|z| > 3) = 0.0026998 */
    CHECK_CLOSE(beyond3 / n, 0.0026998, 0.0, 4.0 * sqrt(0.0027 / n));
}

/* Noise only: the added noise has the requested standard deviation. */
static void test_noise(void)
{
    const fu_measure m = { 0, 0.003, 42 };
    fu_measure_state st;
    fu_measure_init(&st, &m);
    CHECK(fu_measure_active(&m));
    enum { N = 100000 };
    double sp = 0.0, spp = 0.0, st2 = 0.0;
    for (int i = 0; i < N; i++) {
        double phi = 1.0, theta = -2.0;
        fu_measure_apply(&st, &phi, &theta);
        sp += phi - 1.0;
        spp += (phi - 1.0) * (phi - 1.0);
        st2 += (theta + 2.0) * (theta + 2.0);
    }
    CHECK_CLOSE(sp / N, 0.0, 0.0, 4.0 * 0.003 / sqrt((double)N));
    CHECK_CLOSE(sqrt(spp / N), 0.003, 0.02, 0.0);
    CHECK_CLOSE(sqrt(st2 / N), 0.003, 0.02, 0.0);
}

static void test_quantise(void)
{
    const fu_measure m = { 2048, 0.0, 1 };
    const fu_measure none = { 0, 0.0, 1 };
    CHECK(fu_measure_active(&m));
    CHECK(!fu_measure_active(&none));
    fu_measure_state st;
    fu_measure_init(&st, &m);
    const double q = TWO_PI / 2048.0;
    CHECK(st.step == q);
    /* whole multiples, within half a step, the nearest one */
    for (int i = -5000; i <= 5000; i++) {
        const double x = 0.01237 * i + 1e-3 * sin(i);
        double phi = x, theta = -x;
        fu_measure_apply(&st, &phi, &theta);
        const double k = phi / q;
        CHECK(fabs(k - nearbyint(k)) <= 1e-9);
        CHECK(fabs(phi - x) <= 0.5 * q * (1.0 + 1e-12));
        CHECK(theta == -phi || fabs(fabs(theta) - fabs(phi)) <= q);
        CHECK(fu_measure_quantise(x, q) == phi);
    }
    /* the steps themselves are fixed points */
    for (int k = -3000; k <= 3000; k += 7)
        CHECK(fu_measure_quantise(k * q, q) == k * q);
    /* pi, hanging: 1024 counts */
    CHECK(fu_measure_quantise(3.141592653589793, q) == 1024 * q);
    /* without noise nothing random is drawn: the output is a function of
     * the input */
    double a = 0.3, b = 0.3;
    fu_measure_apply(&st, &a, &b);
    CHECK(a == b);
}

/* Noise, then quantisation: the result is on the grid, and its error
 * against the exact angle has the combined spread. */
static void test_noise_then_quantise(void)
{
    const fu_measure m = { 2048, 0.001, 3 };
    fu_measure_state st;
    fu_measure_init(&st, &m);
    const double q = TWO_PI / 2048.0;
    enum { N = 100000 };
    double s = 0.0, ss = 0.0;
    for (int i = 0; i < N; i++) {
        const double x = 1e-4 * i;   /* sweeps many steps */
        double phi = x, theta = x;
        fu_measure_apply(&st, &phi, &theta);
        CHECK(fabs(phi / q - nearbyint(phi / q)) <= 1e-9);
        s += phi - x;
        ss += (phi - x) * (phi - x);
    }
    /* var = noise^2 + q^2 / 12 (the quantiser is dithered by the noise) */
    CHECK_CLOSE(s / N, 0.0, 0.0, 4.0 * 0.0014 / sqrt((double)N));
    CHECK_CLOSE(sqrt(ss / N), sqrt(1e-6 + q * q / 12.0), 0.02, 0.0);
}

int main(void)
{
    test_reference_values();
    test_determinism();
    test_statistics();
    test_noise();
    test_quantise();
    test_noise_then_quantise();
    return check_done();
}
