/* Tests of the number formatter (furuta/fmt.h): fu_fmt_g must write what
 * glibc's snprintf("%.*g") writes, byte for byte, and so must its fast path
 * wherever it does not decline; at precision 17 strtod must give back the
 * same bits. One section per run, chosen by the first argument:
 *   random   random bit patterns (all exponents, subnormals), precisions 1..17
 *   sim      simulation-like magnitudes 1e-12..1e3 and output times k/1000
 *   cases    powers of ten and of two with their neighbours, decimal ties
 *            (x exactly halfway between two prec-digit decimals) with theirs,
 *            integers near 2^53, DBL_MAX, DBL_MIN, DBL_TRUE_MIN, zeros,
 *            inf and nan, precisions out of range
 * A second argument scales the random counts (e.g. 0.01 under valgrind);
 * "long" instead, or FU_FMT_LONG=1 in the environment, runs 10^8 random
 * bit patterns (random section) at precision 17 and at one other random
 * precision each. FU_FMT_SEED=N changes the random seed. */
#include "check.h"
#include "rng.h"
#include "furuta/fmt.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846
#define E 2.71828182845904523536

static long values_tested, formats_tested, fast_declined;

static uint64_t rng_state = 0x2545f4914f6cdd1dull;

static uint64_t next_random(void)
{
    return rng_splitmix64(&rng_state);
}

static double from_bits(uint64_t bits)
{
    double x;
    memcpy(&x, &bits, sizeof x);
    return x;
}

static uint64_t to_bits(double x)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    return bits;
}

static void report_mismatch(const char *what, double x, int prec,
                            const char *want, const char *got, int n)
{
    if (check_failures++ < 20)
        fprintf(stderr, "%s: x = %a (bits %016llx), %%.%dg: want \"%s\", "
                "got \"%s\" (length %d)\n", what, x,
                (unsigned long long)to_bits(x), prec, want, got, n);
}

/* x at one precision: fu_fmt_g and its fast path against snprintf. */
static void check_format(double x, int prec)
{
    char want[64], got[FU_FMT_BUF], fast[FU_FMT_BUF];
    const int wn = snprintf(want, sizeof want, "%.*g", prec, x);
    const int gn = fu_fmt_g(got, x, prec);
    if (gn != wn || strcmp(got, want) != 0)
        report_mismatch("fu_fmt_g", x, prec, want, got, gn);
    const int fn = fu_fmt_g_fast(fast, x, prec);
    if (fn < 0)
        fast_declined++;
    else if (fn != wn || strcmp(fast, want) != 0)
        report_mismatch("fu_fmt_g_fast", x, prec, want, fast, fn);
    formats_tested++;
}

/* strtod of the 17-digit text gives x back, bit for bit. */
static void check_round_trip(double x)
{
    char buf[FU_FMT_BUF];
    fu_fmt_g(buf, x, 17);
    if (isnan(x))
        return;
    const double back = strtod(buf, NULL);
    if (to_bits(back) != to_bits(x)) {
        if (check_failures++ < 20)
            fprintf(stderr, "round trip: %a -> \"%s\" -> %a\n", x, buf,
                    back);
    }
}

static void check_all_precisions(double x)
{
    for (int prec = 1; prec <= 17; prec++)
        check_format(x, prec);
    check_round_trip(x);
    values_tested++;
}

/* x and its nearest neighbours below and above. */
static void check_with_neighbours(double x)
{
    check_all_precisions(x);
    check_all_precisions(nextafter(x, -INFINITY));
    check_all_precisions(nextafter(x, INFINITY));
}

static long scaled(double scale, long n)
{
    const long s = (long)(scale * (double)n);
    return s > 0 ? s : 1;
}

/* --- random --- */

static double random_finite(void)
{
    uint64_t bits;
    do
        bits = next_random();
    while ((bits >> 52 & 0x7ff) == 0x7ff);
    return from_bits(bits);
}

/* A subnormal with a random number of significant bits, so that the
 * smallest ones (a few bits) are as common as full ones. */
static double random_subnormal(void)
{
    const int nbits = 1 + (int)(next_random() % 52);
    uint64_t frac = next_random() >> (64 - nbits);
    if (frac == 0)
        frac = 1;
    return from_bits(frac | (next_random() & 1ull << 63));
}

static void section_random(double scale)
{
    const long n = scaled(scale, 300000), nsub = scaled(scale, 20000);
    for (long i = 0; i < n; i++)
        check_all_precisions(random_finite());
    for (long i = 0; i < nsub; i++)
        check_all_precisions(random_subnormal());
}

static void section_random_long(long n)
{
    for (long i = 0; i < n; i++) {
        const double x = i % 64 ? random_finite() : random_subnormal();
        check_format(x, 17);
        check_format(x, 1 + (int)(next_random() % 16));
        check_round_trip(x);
        values_tested++;
        if (i % 10000000 == 9999999)
            fprintf(stderr, "  %ld values, %d failure(s)\n", i + 1,
                    check_failures);
    }
}

/* --- simulation-like values --- */

static void section_sim(double scale)
{
    const long n = scaled(scale, 200000);
    for (long i = 0; i < n; i++) {
        const double u = (double)(next_random() >> 11) * 0x1p-53;
        const double x = pow(10, -12 + 15 * u);
        check_all_precisions(next_random() & 1 ? -x : x);
    }
    /* output times: k * dt and k / rate as a driver computes them */
    for (int k = 0; k <= 30000; k++) {
        check_all_precisions(k * 0.001);
        check_all_precisions(k / 1000.0);
    }
}

/* --- special cases --- */

static void powers_of_ten(void)
{
    for (int j = -323; j <= 308; j++) {
        char text[16];
        snprintf(text, sizeof text, "1e%d", j);
        check_with_neighbours(strtod(text, NULL));
    }
}

static void powers_of_two(void)
{
    for (int j = -1074; j <= 1023; j++)
        check_with_neighbours(ldexp(1.0, j));
}

static int decimal_digits(uint64_t n)
{
    int d = 1;
    while (n >= 10) {
        n /= 10;
        d++;
    }
    return d;
}

static long ties_found;
static int fast_path_present;   /* not on targets without 128-bit integers */

/* x, whose exact decimal value has ndigits significant digits, the last a
 * 5: a tie at precision ndigits - 1. */
static void check_tie(double x, int ndigits)
{
    const long declined = fast_declined;
    check_with_neighbours(x);
    if (ndigits >= 2 && ndigits <= 18)
        ties_found++;
    /* ties and their neighbours are all decided by the fast path */
    if (fast_path_present && fast_declined != declined
        && check_failures++ < 20)
        fprintf(stderr, "tie %a: the fast path declined\n", x);
}

/* Every double is c * 2^-t, c odd. With t >= 1 its decimal value is
 * c 5^t 10^-t, which ends in 5: a tie at precision digits(c 5^t) - 1.
 * With t <= 0 it is a tie only when c = o 5^(j+1) and t = -j: the
 * integer 5 o 10^j. These are all the ties at precisions 1..17. */
static void decimal_ties(double scale)
{
    uint64_t five = 1;
    for (int t = 1; t <= 25; t++) {
        five *= 5;                              /* 5^t */
        const uint64_t cmax = 1000000000000000000ull / five;
        for (uint64_t c = 1; c < 4096 && c < cmax; c += 2)
            check_tie(ldexp((double)c, -t), decimal_digits(c * five));
        const long n = scaled(scale, 2000);
        for (long i = 0; i < n && cmax > 4096; i++) {
            uint64_t c = next_random() % cmax | 1;
            if (c >= 1ull << 53)
                c = (c >> 11) | 1;
            check_tie(ldexp((double)c, -t), decimal_digits(c * five));
        }
    }
    uint64_t pow10 = 1;
    five = 5;
    for (int j = 0; j <= 21; j++, pow10 *= 10, five *= 5) {
        /* 5 o 10^j = o 5^(j+1) 2^j, exact while o 5^(j+1) < 2^53 */
        const uint64_t omax = (1ull << 53) / five;
        for (uint64_t o = 3; o < 2000 && o < omax; o += 2)
            check_tie(ldexp((double)(o * five), j), decimal_digits(5 * o));
        const long n = scaled(scale, 500);
        for (long i = 0; i < n && omax > 2000; i++) {
            const uint64_t o = next_random() % omax | 1;
            check_tie(ldexp((double)(o * five), j), decimal_digits(5 * o));
        }
    }
}

static void integers(void)
{
    for (int i = 0; i <= 100000; i++)
        check_all_precisions(i);
    for (int i = -2000; i <= 2000; i++) {
        check_all_precisions(9007199254740992.0 + i);       /* 2^53 */
        check_all_precisions(9007199254740992.0 + 2.0 * i);
        check_all_precisions(18014398509481984.0 + 4.0 * i); /* 2^54 */
    }
    for (int j = 0; j <= 22; j++) {
        const double p = pow(10, j);
        for (int i = -100; i <= 100; i++)
            check_all_precisions(p + i);
    }
}

static void extremes(void)
{
    const double xs[] = {
        DBL_MAX, DBL_MIN, DBL_TRUE_MIN, 2 * DBL_TRUE_MIN, 3 * DBL_TRUE_MIN,
        DBL_MIN - DBL_TRUE_MIN, DBL_EPSILON, 0.1, 0.2, 0.3, 1.0 / 3,
        2.0 / 3, PI, E, 9.5, 99.5, 0.95, 0.995, 9.9999999999999995,
        0.99999999999999994, 1e-5, 1e-4, 0.5, 1.5, 2.5, 0.125, 0.375,
        123456.5, 1e16, 1e17, 1e21, 1e22, 1e23,
    };
    for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++) {
        check_with_neighbours(xs[i]);
        check_with_neighbours(-xs[i]);
    }
    const double zeros_and_more[] = {0.0, -0.0, INFINITY, -INFINITY, NAN,
                                     -NAN};
    for (size_t i = 0; i < sizeof zeros_and_more / sizeof zeros_and_more[0];
         i++)
        check_all_precisions(zeros_and_more[i]);

    /* precisions outside 1..17 are taken as 1 and 17 */
    char a[FU_FMT_BUF], b[FU_FMT_BUF];
    fu_fmt_g(a, PI, 0);
    fu_fmt_g(b, PI, 1);
    CHECK(strcmp(a, b) == 0 && strcmp(a, "3") == 0);
    fu_fmt_g(a, -PI, -5);
    CHECK(strcmp(a, "-3") == 0);
    fu_fmt_g(a, PI, 40);
    fu_fmt_g(b, PI, 17);
    CHECK(strcmp(a, b) == 0 && strcmp(a, "3.1415926535897931") == 0);
    /* the longest texts fit */
    CHECK(fu_fmt_g(a, -nextafter(DBL_MIN, 1), 17) == 24);
    CHECK(strcmp(a, "-2.2250738585072019e-308") == 0);
    CHECK(fu_fmt_g(a, -0.00012345678901234567, 17) == 23);
}

static void section_cases(double scale)
{
    powers_of_ten();
    powers_of_two();
    decimal_ties(scale);
    integers();
    extremes();
    printf("decimal ties constructed: %ld\n", ties_found);
    /* None of these is within 2^-64 of a tie without being one, so the
     * fast path decides them all (a wrong exponent estimate would show
     * here as a decline). */
    if (fast_path_present)
        CHECK(fast_declined == 0);
}

int main(int argc, char **argv)
{
    const char *section = argc > 1 ? argv[1] : "";
    const char *env_long = getenv("FU_FMT_LONG");
    const int long_mode = (argc > 2 && strcmp(argv[2], "long") == 0)
                          || (env_long && strcmp(env_long, "1") == 0);
    const double scale = argc > 2 && !long_mode ? atof(argv[2]) : 1.0;
    const char *seed = getenv("FU_FMT_SEED");
    if (seed)
        rng_state = strtoull(seed, NULL, 0);
    char probe[FU_FMT_BUF];
    fast_path_present = fu_fmt_g_fast(probe, 1.0, 17) >= 0;

    if (strcmp(section, "random") == 0) {
        if (long_mode)
            section_random_long(100000000);
        else
            section_random(scale);
    } else if (strcmp(section, "sim") == 0) {
        section_sim(scale);
    } else if (strcmp(section, "cases") == 0) {
        section_cases(scale);
    } else {
        fprintf(stderr, "usage: %s random|sim|cases [SCALE|long]\n",
                argv[0]);
        return 2;
    }
    printf("%s: %ld values, %ld formats compared, fast path declined %ld "
           "(%.2g%%)\n", section, values_tested, formats_tested,
           fast_declined, 100.0 * (double)fast_declined
                          / (double)(formats_tested ? formats_tested : 1));
    return check_done();
}
