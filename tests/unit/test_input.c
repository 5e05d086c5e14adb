/* Unit tests of the input module (furuta/input.h): each input type's
 * values, its pieces (where they end, whether the driver must restart
 * there, left limits at piece ends), and fu_input_load_table on temporary
 * files, good and broken (errors must be "path:LINE: ..."). */
#include "check.h"
#include "furuta/input.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define PI 3.14159265358979323846

static fu_input make_input(fu_input_type type)
{
    fu_input in;
    memset(&in, 0, sizeof in);
    in.type = type;
    return in;
}

/* The piece structure every input must have, walked over [t0, t1]: pieces
 * are half-open, so the piece at a piece's end is a later one; the piece
 * formula at its own end gives the left limit `left(e)`; the value inside a
 * piece equals `value(t)`. */
typedef double (*value_fn)(const fu_input *in, double t);

static void check_piece_walk(const fu_input *in, double t0, double t1,
                             value_fn value, int want_restart, const char *what)
{
    long k = fu_input_piece(in, t0);
    double t = t0;
    int pieces = 0;
    while (t <= t1 && pieces < 10000) {
        int restart = -1;
        double e = fu_input_piece_end(in, k, &restart);
        if (!(e > t)) {
            fprintf(stderr, "%s: piece %ld at t = %.17g ends at %.17g\n", what,
                    k, t, e);
            check_failures++;
            return;
        }
        CHECK(restart == 0 || restart == 1);
        if (isinf(e))
            break;
        CHECK(restart == want_restart);
        /* a point inside the piece */
        double mid = t + 0.5 * (e - t);
        CHECK(fu_input_piece(in, mid) == k);
        CHECK_CLOSE(fu_input_eval(in, k, mid), value(in, mid), 1e-14, 1e-15);
        long next = fu_input_piece(in, e);
        if (next == k) {
            fprintf(stderr, "%s: the piece at its own end %.17g is still %ld "
                    "(pieces are half-open)\n", what, e, k);
            check_failures++;
            return;
        }
        CHECK(next > k);
        t = e;
        k = next;
        pieces++;
    }
}

/* ---- the analytic types ---------------------------------------------------- */

static double value_of(const fu_input *in, double t)
{
    switch (in->type) {
    case FU_INPUT_NONE:
        return 0.0;
    case FU_INPUT_CONSTANT:
        return in->value;
    case FU_INPUT_STEP:
        return t >= in->time ? in->value : 0.0;
    case FU_INPUT_RAMP:
        return t >= in->start ? in->slope * (t - in->start) : 0.0;
    case FU_INPUT_SINE:
        return in->offset
               + in->amplitude * sin(2 * PI * in->frequency * t + in->phase);
    default:
        return NAN;
    }
}

static void check_single_piece(const fu_input *in, const char *what)
{
    for (double t = 0; t < 10; t += 0.37) {
        long k = fu_input_piece(in, t);
        CHECK(k == fu_input_piece(in, 0.0));
        int restart;
        CHECK(isinf(fu_input_piece_end(in, k, &restart)));
        CHECK(fu_input_eval(in, k, t) == value_of(in, t));
    }
    (void)what;
}

static void test_none_constant(void)
{
    fu_input in = make_input(FU_INPUT_NONE);
    check_single_piece(&in, "none");
    in = make_input(FU_INPUT_CONSTANT);
    in.value = -0.0125;
    check_single_piece(&in, "constant");
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 3.0), 3.0) == -0.0125);
}

static void test_step(void)
{
    fu_input in = make_input(FU_INPUT_STEP);
    in.time = 0.5;
    in.value = 0.02;
    long k0 = fu_input_piece(&in, 0.0), k1 = fu_input_piece(&in, 0.5);
    CHECK(k0 != k1);
    CHECK(fu_input_piece(&in, nextafter(0.5, 0)) == k0);
    CHECK(fu_input_piece(&in, 7.0) == k1);
    int restart = -1;
    CHECK(fu_input_piece_end(&in, k0, &restart) == 0.5);
    CHECK(restart == 1);
    CHECK(isinf(fu_input_piece_end(&in, k1, &restart)));
    CHECK(fu_input_eval(&in, k0, 0.2) == 0.0);
    CHECK(fu_input_eval(&in, k0, 0.5) == 0.0);      /* left limit */
    CHECK(fu_input_eval(&in, k1, 0.5) == 0.02);
    CHECK(fu_input_eval(&in, k1, 3.0) == 0.02);
    check_piece_walk(&in, 0.0, 5.0, value_of, 1, "step");

    /* a step at t = 0 acts from the start */
    in.time = 0.0;
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 0.0), 0.0) == 0.02);
}

static void test_ramp(void)
{
    fu_input in = make_input(FU_INPUT_RAMP);
    in.start = 0.5;
    in.slope = 0.01;
    long k0 = fu_input_piece(&in, 0.25), k1 = fu_input_piece(&in, 0.5);
    CHECK(k0 != k1);
    int restart = -1;
    CHECK(fu_input_piece_end(&in, k0, &restart) == 0.5);
    CHECK(restart == 1);
    CHECK(isinf(fu_input_piece_end(&in, k1, &restart)));
    CHECK(fu_input_eval(&in, k0, 0.5) == 0.0);
    CHECK(fu_input_eval(&in, k1, 0.5) == 0.0);
    CHECK_CLOSE(fu_input_eval(&in, k1, 2.0), 0.015, 1e-15, 0.0);
    CHECK_CLOSE(fu_input_eval(&in, k1, 10.5), 0.1, 1e-15, 0.0);
    check_piece_walk(&in, 0.0, 5.0, value_of, 1, "ramp");

    in.slope = -0.004;
    in.start = 0.0;
    k1 = fu_input_piece(&in, 0.0);
    CHECK(fu_input_eval(&in, k1, 0.0) == 0.0);
    CHECK_CLOSE(fu_input_eval(&in, k1, 2.5), -0.01, 1e-15, 0.0);
}

/* The first extremum after t, where 2 pi f t + phase = pi/2 + k pi; when t
 * is (within 1e-9 half periods of) one, the next one. */
static long double next_extremum(const fu_input *in, double t)
{
    long double pil = 3.141592653589793238462643383279503L;
    long double u = (2 * pil * in->frequency * t + in->phase - pil / 2) / pil;
    long double k = floorl(u + 1e-9L) + 1;
    return (pil / 2 + k * pil - in->phase) / (2 * pil * in->frequency);
}

static void test_sine(void)
{
    const double phases[] = {0.0, 0.3, -1.2, PI / 2, 4.0};
    const double freqs[] = {1.0, 0.35, 7.0};
    for (int a = 0; a < 5; a++) {
        for (int b = 0; b < 3; b++) {
            fu_input in = make_input(FU_INPUT_SINE);
            in.amplitude = 0.02;
            in.frequency = freqs[b];
            in.phase = phases[a];
            in.offset = 0.003;
            char what[64];
            snprintf(what, sizeof what, "sine f = %g, phase = %g", in.frequency,
                     in.phase);
            /* the pieces end exactly at the extrema, no restart */
            check_piece_walk(&in, 0.0, 4.0, value_of, 0, what);
            double t = 0.0;
            long k = fu_input_piece(&in, t);
            for (int i = 0; i < 20; i++) {
                int restart = -1;
                double e = fu_input_piece_end(&in, k, &restart);
                long double want = next_extremum(&in, t);
                CHECK_CLOSE(e, (double)want, 1e-14, 1e-14);
                CHECK(restart == 0);
                /* the value at the end is the extremum */
                double v = fu_input_eval(&in, k, e);
                CHECK_CLOSE(fabs(v - in.offset), in.amplitude, 1e-14, 0.0);
                /* monotonic inside the piece */
                double prev = fu_input_eval(&in, k, t);
                int dir = 0;
                for (int j = 1; j <= 16; j++) {
                    double tj = t + (e - t) * j / 16.0;
                    double vj = fu_input_eval(&in, k, tj);
                    int d = (vj > prev) - (vj < prev);
                    if (dir == 0)
                        dir = d;
                    CHECK(d == dir || d == 0);
                    prev = vj;
                }
                t = e;
                long next = fu_input_piece(&in, e);
                if (next == k)
                    break;   /* reported by check_piece_walk */
                k = next;
            }
        }
    }
    /* t = 0 exactly at an extremum (phase = pi/2): the piece from 0 ends a
     * half period later */
    fu_input in = make_input(FU_INPUT_SINE);
    in.amplitude = 1.0;
    in.frequency = 2.0;
    in.phase = PI / 2;
    int restart;
    double e = fu_input_piece_end(&in, fu_input_piece(&in, 0.0), &restart);
    CHECK(e > 0.0);
    CHECK_CLOSE(e, 0.25, 1e-15, 1e-15);
}

/* ---- tables ------------------------------------------------------------------- */

static const double tab_t[] = {0.5, 1.0, 2.0, 2.5};
static const double tab_u[] = {0.0, 0.01, -0.02, 0.005};
#define TAB_N 4

static double table_value(const fu_input *in, double t)
{
    if (t <= in->t[0])
        return in->u[0];
    for (size_t i = 1; i < in->n; i++)
        if (t <= in->t[i])
            return in->u[i - 1] + (in->u[i] - in->u[i - 1])
                   * (t - in->t[i - 1]) / (in->t[i] - in->t[i - 1]);
    return in->u[in->n - 1];
}

static fu_input make_table(const double *t, const double *u, size_t n)
{
    fu_input in = make_input(FU_INPUT_TABLE);
    in.n = n;
    in.t = malloc(n * sizeof *in.t);
    in.u = malloc(n * sizeof *in.u);
    memcpy(in.t, t, n * sizeof *t);
    memcpy(in.u, u, n * sizeof *u);
    return in;
}

static void test_table(void)
{
    fu_input in = make_table(tab_t, tab_u, TAB_N);
    /* held before and after, linear between */
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 0.0), 0.0) == 0.0);
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 0.5), 0.5) == 0.0);
    CHECK_CLOSE(fu_input_eval(&in, fu_input_piece(&in, 0.75), 0.75), 0.005,
                1e-15, 1e-18);
    CHECK_CLOSE(fu_input_eval(&in, fu_input_piece(&in, 1.5), 1.5), -0.005,
                1e-15, 1e-18);
    CHECK_CLOSE(fu_input_eval(&in, fu_input_piece(&in, 2.25), 2.25), -0.0075,
                1e-15, 1e-18);
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 2.5), 2.5) == 0.005);
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 40.0), 40.0) == 0.005);

    /* a restart at every breakpoint; the left limit at each piece end */
    long k = fu_input_piece(&in, 0.0);
    double t = 0.0;
    for (int i = 0; i < TAB_N; i++) {
        int restart = -1;
        double e = fu_input_piece_end(&in, k, &restart);
        CHECK(e == tab_t[i]);
        CHECK(restart == 1);
        CHECK_CLOSE(fu_input_eval(&in, k, e), tab_u[i], 0.0, 1e-17);
        CHECK_CLOSE(fu_input_eval(&in, k, 0.5 * (t + e)),
                    table_value(&in, 0.5 * (t + e)), 1e-15, 1e-18);
        long next = fu_input_piece(&in, e);
        CHECK(next != k);
        CHECK(fu_input_piece(&in, nextafter(e, 0)) == k);
        k = next;
        t = e;
    }
    int restart;
    CHECK(isinf(fu_input_piece_end(&in, k, &restart)));
    check_piece_walk(&in, 0.0, 3.0, table_value, 1, "table");

    /* the left limit where the slope jumps: both formulas agree at the
     * breakpoint, the slopes differ */
    long k1 = fu_input_piece(&in, 0.9), k2 = fu_input_piece(&in, 1.0);
    CHECK_CLOSE(fu_input_eval(&in, k1, 1.0), fu_input_eval(&in, k2, 1.0), 0.0,
                1e-17);

    fu_input_free(&in);
    CHECK(in.t == NULL && in.u == NULL && in.file == NULL);

    /* a one-row table is a constant */
    double t1[1] = {1.0}, u1[1] = {0.007};
    in = make_table(t1, u1, 1);
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 0.0), 0.0) == 0.007);
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 5.0), 5.0) == 0.007);
    fu_input_free(&in);
}

/* ---- hold tables ----------------------------------------------------------- */

static double hold_value(const fu_input *in, double t)
{
    size_t i = 0;
    while (i + 1 < in->n && t >= in->t[i + 1])
        i++;
    return in->u[i];   /* u[0] before t[0] too */
}

static void test_hold(void)
{
    fu_input in = make_table(tab_t, tab_u, TAB_N);
    in.interpolation = FU_INTERP_HOLD;
    /* u[0] before t[0]; each value from its stamp until the next; the last
     * one held */
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 0.0), 0.0) == 0.0);
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 0.75), 0.75) == 0.0);
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 1.0), 1.0) == 0.01);
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 1.99), 1.99) == 0.01);
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 2.0), 2.0) == -0.02);
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 2.5), 2.5) == 0.005);
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 40.0), 40.0) == 0.005);

    /* pieces end at every stamp; a jump (restart) wherever the value
     * changes, so not at t[0] (u[0] on both sides); the left limit at a
     * stamp is the value before it */
    long k = fu_input_piece(&in, 0.0);
    for (int i = 0; i < TAB_N; i++) {
        int restart = -1;
        double e = fu_input_piece_end(&in, k, &restart);
        CHECK(e == tab_t[i]);
        CHECK(restart == (i > 0 && tab_u[i - 1] != tab_u[i]));
        CHECK(fu_input_eval(&in, k, e) == (i > 0 ? tab_u[i - 1] : tab_u[0]));
        long next = fu_input_piece(&in, e);
        CHECK(next == k + 1);
        CHECK(fu_input_eval(&in, next, e) == tab_u[i]);
        CHECK(fu_input_piece(&in, nextafter(e, 0)) == k);
        k = next;
    }
    int restart;
    CHECK(isinf(fu_input_piece_end(&in, k, &restart)));
    for (double t = -1.0; t < 4.0; t += 0.0625)
        CHECK(fu_input_eval(&in, fu_input_piece(&in, t), t)
              == hold_value(&in, t));
    fu_input_free(&in);

    /* an unchanged value is a stop without a restart */
    const double t3[3] = {0.0, 0.25, 0.5}, u3[3] = {1.0, 1.0, -1.0};
    in = make_table(t3, u3, 3);
    in.interpolation = FU_INTERP_HOLD;
    k = fu_input_piece(&in, 0.0);
    CHECK(k == 1);
    CHECK(fu_input_piece_end(&in, k, &restart) == 0.25 && restart == 0);
    CHECK(fu_input_piece_end(&in, k + 1, &restart) == 0.5 && restart == 1);
    CHECK(fu_input_eval(&in, k + 2, 0.5) == -1.0);
    fu_input_free(&in);

    /* one row: a constant */
    double t1[1] = {1.0}, u1[1] = {0.007};
    in = make_table(t1, u1, 1);
    in.interpolation = FU_INTERP_HOLD;
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 0.0), 0.0) == 0.007);
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 5.0), 5.0) == 0.007);
    fu_input_free(&in);
}

/* ---- delay --------------------------------------------------------------------- */

/* The delayed input `in` against its undelayed twin `plain` (the same input
 * with delay 0), walked over [0, t1]: every piece ends after it starts, the
 * piece at its own end is the next one, inside a piece the value is
 * plain(t - delay) (from t = delay) or plain's left limit at 0 (before),
 * and is monotonic; the piece ends are plain's moved by delay, plus
 * t = delay when `lead`; where no restart is flagged the value is
 * continuous. Returns the number of pieces walked. */
static int check_delay_walk(const fu_input *in, const fu_input *plain,
                            double t1, int lead, const char *what)
{
    const double d = in->delay;
    const long k0 = fu_input_piece(plain, nextafter(0.0, -1.0));
    const double before = fu_input_eval(plain, k0, 0.0);
    long k = fu_input_piece(in, 0.0);
    double t = 0.0;
    int pieces = 0, saw_delay = 0;
    while (t <= t1 && pieces < 10000) {
        int restart = -1;
        const double e = fu_input_piece_end(in, k, &restart);
        if (!(e > t)) {
            fprintf(stderr, "%s: piece %ld at t = %.17g ends at %.17g\n",
                    what, k, t, e);
            check_failures++;
            return pieces;
        }
        /* the end is one of plain's, moved (t - delay may round to either
         * side of it), or else t = delay */
        if (!isinf(e)) {
            int r2 = -1, r3 = -1;
            const long kp = fu_input_piece(plain, e - d);
            const double pe = fu_input_piece_end(plain, kp - 1, &r2);
            const double pn = fu_input_piece_end(plain, kp, &r3);
            if (lead && e == d)
                saw_delay = restart == 1;   /* the lead piece ends: a restart */
            else if (pe + d == e)
                CHECK(restart == r2);
            else if (pn + d == e)
                CHECK(restart == r3);
            else {
                fprintf(stderr, "%s: piece end %.17g is not a moved end of "
                        "the undelayed input (%.17g or %.17g, + %.17g)\n",
                        what, e, pe, pn, d);
                check_failures++;
            }
        }
        double prev = NAN;
        int dir = 0;
        const double stop = isinf(e) ? t + 1.0 : e;
        for (int j = 1; j < 16; j++) {
            const double tj = t + (stop - t) * j / 16.0;
            CHECK(fu_input_piece(in, tj) == k);
            const double v = fu_input_eval(in, k, tj);
            double want;
            if (tj < d)
                want = before;
            else
                want = fu_input_eval(plain, fu_input_piece(plain, tj - d),
                                     tj - d);
            CHECK_CLOSE(v, want, 1e-13, 1e-16);
            if (j > 1) {
                const int s = (v > prev) - (v < prev);
                if (dir == 0)
                    dir = s;
                CHECK(s == dir || s == 0);
            }
            prev = v;
        }
        if (isinf(e))
            break;
        const long next = fu_input_piece(in, e);
        if (next <= k) {
            fprintf(stderr, "%s: the piece at its own end %.17g is %ld, not "
                    "after %ld\n", what, e, next, k);
            check_failures++;
            return pieces;
        }
        if (restart == 0)   /* no jump in the value there */
            CHECK_CLOSE(fu_input_eval(in, k, e), fu_input_eval(in, next, e),
                        1e-13, 1e-16);
        t = e;
        k = next;
        pieces++;
    }
    CHECK(saw_delay == lead);
    return pieces;
}

static void test_delay(void)
{
    fu_error err;
    fu_error_clear(&err);

    /* a step at 0.5, 0.25 s late: exactly a step at 0.75 */
    fu_input in = make_input(FU_INPUT_STEP), plain;
    in.time = 0.5;
    in.value = 0.02;
    plain = in;
    in.delay = 0.25;
    CHECK(fu_input_prepare(&in, 5.0, &err) == 0);
    long k = fu_input_piece(&in, 0.0);
    int restart = -1;
    CHECK(fu_input_piece_end(&in, k, &restart) == 0.75 && restart == 1);
    CHECK(fu_input_eval(&in, k, 0.75) == 0.0);
    CHECK(fu_input_piece(&in, nextafter(0.75, 0)) == k);
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 0.75), 0.75) == 0.02);
    check_delay_walk(&in, &plain, 5.0, 0, "step, delay 0.25");

    /* a step at 0 starts late too: u(0-) = 0 before the delay */
    in.time = plain.time = 0.0;
    CHECK(fu_input_prepare(&in, 5.0, &err) == 0);
    k = fu_input_piece(&in, 0.0);
    CHECK(fu_input_eval(&in, k, 0.0) == 0.0);
    CHECK(fu_input_piece_end(&in, k, &restart) == 0.25 && restart == 1);
    CHECK(fu_input_eval(&in, fu_input_piece(&in, 0.25), 0.25) == 0.02);
    check_delay_walk(&in, &plain, 5.0, 0, "step at 0, delay 0.25");

    /* a step before 0 is on when the run starts: it stays on */
    in.time = plain.time = -1.0;
    CHECK(fu_input_prepare(&in, 5.0, &err) == 0);
    k = fu_input_piece(&in, 0.0);
    CHECK(fu_input_eval(&in, k, 0.0) == 0.02);
    CHECK(isinf(fu_input_piece_end(&in, k, &restart)));

    /* a ramp already rising at 0: held at its value there until the delay,
     * then the ramp, late */
    in = make_input(FU_INPUT_RAMP);
    in.start = -0.5;
    in.slope = 0.01;
    plain = in;
    in.delay = 0.125;
    CHECK(fu_input_prepare(&in, 5.0, &err) == 0);
    k = fu_input_piece(&in, 0.0);
    CHECK(fu_input_eval(&in, k, 0.1) == 0.005);
    CHECK(fu_input_piece_end(&in, k, &restart) == 0.125 && restart == 1);
    CHECK_CLOSE(fu_input_eval(&in, fu_input_piece(&in, 1.125), 1.125), 0.015,
                1e-15, 0.0);
    check_delay_walk(&in, &plain, 5.0, 1, "ramp from -0.5, delay 0.125");
    /* a ramp starting later: no lead, its start moves */
    in.start = plain.start = 0.5;
    CHECK(fu_input_prepare(&in, 5.0, &err) == 0);
    check_delay_walk(&in, &plain, 5.0, 0, "ramp from 0.5, delay 0.125");

    /* sines: the extrema move, a lead piece before them */
    const double phases[] = {0.0, 0.3, PI / 2, -2.0};
    const double delays[] = {1e-3, 0.37, 2.0};
    for (int a = 0; a < 4; a++) {
        for (int b = 0; b < 3; b++) {
            in = make_input(FU_INPUT_SINE);
            in.amplitude = 0.02;
            in.frequency = 1.3;
            in.phase = phases[a];
            in.offset = 0.003;
            plain = in;
            in.delay = delays[b];
            CHECK(fu_input_prepare(&in, 5.0, &err) == 0);
            char what[64];
            snprintf(what, sizeof what, "sine phase %g, delay %g", in.phase,
                     in.delay);
            check_delay_walk(&in, &plain, 5.0, 1, what);
            CHECK(fu_input_eval(&in, fu_input_piece(&in, 0.0), 0.0)
                  == fu_input_eval(&plain, fu_input_piece(&plain, 0.0), 0.0));
        }
    }

    /* chirp and multisine */
    in = make_input(FU_INPUT_CHIRP);
    in.amplitude = 0.05;
    in.f0 = 0.2;
    in.f1 = 3.0;
    in.duration = 2.0;
    plain = in;
    in.delay = 0.3;
    CHECK(fu_input_prepare(&in, 4.0, &err) == 0);
    check_delay_walk(&in, &plain, 4.0, 1, "chirp, delay 0.3");

    in = make_input(FU_INPUT_MULTISINE);
    in.amplitude = 0.01;
    in.nsines = 3;
    in.freqs[0] = 0.5;
    in.freqs[1] = 1.5;
    in.freqs[2] = 2.5;
    CHECK(fu_input_prepare(&in, 4.0, &err) == 0);
    plain = in;
    in.extrema = malloc(in.nextrema * sizeof *in.extrema);
    memcpy(in.extrema, plain.extrema, in.nextrema * sizeof *in.extrema);
    in.delay = 0.05;
    CHECK(fu_input_prepare(&in, 4.0, &err) == 0);
    CHECK(in.nextrema == plain.nextrema);
    check_delay_walk(&in, &plain, 3.9, 1, "multisine, delay 0.05");
    fu_input_free(&in);
    fu_input_free(&plain);

    /* tables: linear and held, from t = 0 (no lead: the first value is
     * what acts before) and from before 0 (linear: moving at 0, a lead) */
    const double tt[5] = {0.0, 0.5, 1.0, 2.0, 2.5};
    const double tu[5] = {0.0, 0.01, 0.01, -0.02, 0.005};
    const double tneg[3] = {-1.0, 1.0, 2.0}, uneg[3] = {0.0, 0.02, 0.01};
    for (int hold = 0; hold <= 1; hold++) {
        in = make_table(tt, tu, 5);
        in.interpolation = hold ? FU_INTERP_HOLD : FU_INTERP_LINEAR;
        plain = make_table(tt, tu, 5);
        plain.interpolation = in.interpolation;
        in.delay = 0.004;
        CHECK(fu_input_prepare(&in, 3.0, &err) == 0);
        CHECK(check_delay_walk(&in, &plain, 3.0, 0, hold ? "hold, delay"
                               : "linear, delay") == 5);
        /* the stamps move: the held value changes exactly at t_k + delay */
        if (hold) {
            for (int i = 1; i < 5; i++) {
                const double e = tt[i] + 0.004;
                CHECK(fu_input_eval(&in, fu_input_piece(&in, e), e) == tu[i]);
                CHECK(fu_input_eval(&in, fu_input_piece(&in, nextafter(e, 0)),
                                    nextafter(e, 0)) == tu[i - 1]);
            }
        }
        fu_input_free(&in);
        fu_input_free(&plain);

        in = make_table(tneg, uneg, 3);
        in.interpolation = hold ? FU_INTERP_HOLD : FU_INTERP_LINEAR;
        plain = make_table(tneg, uneg, 3);
        plain.interpolation = in.interpolation;
        in.delay = 0.5;
        CHECK(fu_input_prepare(&in, 3.0, &err) == 0);
        check_delay_walk(&in, &plain, 3.0, !hold, hold ? "hold from -1"
                         : "linear from -1");
        CHECK_CLOSE(fu_input_eval(&in, fu_input_piece(&in, 0.2), 0.2),
                    hold ? 0.0 : 0.01, 1e-17, 0.0);
        fu_input_free(&in);
        fu_input_free(&plain);
    }

    /* delay 0: the very same arithmetic */
    in = make_input(FU_INPUT_SINE);
    in.amplitude = 1.0;
    in.frequency = 0.7;
    in.phase = 0.1;
    plain = in;
    CHECK(fu_input_prepare(&in, 5.0, &err) == 0);
    for (double t = 0.0; t < 5.0; t += 0.0123) {
        CHECK(fu_input_piece(&in, t) == fu_input_piece(&plain, t));
        CHECK(fu_input_eval(&in, fu_input_piece(&in, t), t)
              == plain.offset + plain.amplitude * sin(2 * PI * 0.7 * t + 0.1));
    }
}

/* ---- fu_input_load_table --------------------------------------------------- */

static char tmpdir[256];

static const char *write_file(const char *name, const char *text)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    FILE *f = fopen(path, "w");
    if (f == NULL) {
        perror(path);
        check_failures++;
        return path;
    }
    fputs(text, f);
    fclose(f);
    return path;
}

static void check_load_ok(const char *name, const char *text, size_t n,
                          const double *t, const double *u)
{
    const char *path = write_file(name, text);
    fu_input in = make_input(FU_INPUT_TABLE);
    fu_error err;
    fu_error_clear(&err);
    int rc = fu_input_load_table(&in, path, &err);
    if (rc != 0) {
        fprintf(stderr, "%s: load failed: %s\n", name, err.msg);
        check_failures++;
        return;
    }
    CHECK(!err.set);
    CHECK(in.n == n);
    for (size_t i = 0; i < n && i < in.n; i++) {
        CHECK(in.t[i] == t[i]);
        CHECK(in.u[i] == u[i]);
    }
    fu_input_free(&in);
    remove(path);
}

/* Loading must fail with a message that starts "path:LINE:" (line > 0) or
 * "path:" (line 0), and leave the input as it was. */
static void check_load_fails(const char *name, const char *text, int line)
{
    const char *path = write_file(name, text);
    char want[600];
    if (line > 0)
        snprintf(want, sizeof want, "%s:%d: ", path, line);
    else
        snprintf(want, sizeof want, "%s:", path);
    double t0[2] = {0.0, 1.0}, u0[2] = {3.0, 4.0};
    fu_input in = make_table(t0, u0, 2);
    double *keep_t = in.t, *keep_u = in.u;
    fu_error err;
    fu_error_clear(&err);
    int rc = fu_input_load_table(&in, path, &err);
    if (rc == 0) {
        fprintf(stderr, "%s: loading a broken table succeeded\n", name);
        check_failures++;
    } else if (!err.set || strncmp(err.msg, want, strlen(want)) != 0) {
        fprintf(stderr, "%s: message \"%s\", want it to start \"%s\"\n", name,
                err.msg, want);
        check_failures++;
    }
    CHECK(in.n == 2 && in.t == keep_t && in.u == keep_u);
    CHECK(in.t[1] == 1.0 && in.u[1] == 4.0);
    fu_input_free(&in);
    remove(path);
}

static void test_load_table(void)
{
    const char *base = getenv("TMPDIR");
    snprintf(tmpdir, sizeof tmpdir, "%s/fu_test_input_XXXXXX",
             base && *base ? base : "/tmp");
    if (mkdtemp(tmpdir) == NULL) {
        perror("mkdtemp");
        check_failures++;
        return;
    }
    const double t[4] = {0.0, 0.5, 1.0, 2.0};
    const double u[4] = {0.0, 0.01, -0.02, 0.005};
    check_load_ok("header.csv",
                  "t,tau_u\n0,0\n0.5,0.01\n1.0,-0.02\n2,0.005\n", 4, t, u);
    check_load_ok("noheader.csv", "0,0\n0.5,0.01\n1.0,-0.02\n2,0.005\n", 4, t, u);
    check_load_ok("comments.csv",
                  "# a comment\n\nt,tau_u\n0,0\n# mid\n0.5,0.01\n\n1.0,-0.02\n"
                  "2,0.005", 4, t, u);
    const double t1[1] = {1e-3}, u1[1] = {-2.5e-2};
    check_load_ok("one.csv", "1e-3,-2.5e-2\n", 1, t1, u1);
    /* a voltage column may be named u */
    check_load_ok("volts.csv", "t,u\n1e-3,-2.5e-2\n", 1, t1, u1);
    const double t2[2] = {0.1, 0.30000000000000004},
                 u2[2] = {0.12345678901234568, -1e-300};
    check_load_ok("exact.csv", "0.1,0.12345678901234568\n"
                  "0.30000000000000004,-1e-300\n", 2, t2, u2);

    check_load_fails("nonmono.csv", "t,tau_u\n0,0\n1,1\n0.5,2\n", 4);
    check_load_fails("equal.csv", "0,0\n1,1\n1,2\n", 3);
    check_load_fails("nan_t.csv", "0,0\nnan,1\n", 2);
    check_load_fails("nan_u.csv", "0,nan\n", 1);
    check_load_fails("inf.csv", "0,0\n1,inf\n", 2);
    check_load_fails("huge.csv", "0,0\n\n1,1e400\n", 3);
    check_load_fails("text.csv", "0,0\nabc,1\n", 2);
    check_load_fails("hex.csv", "0,0\n0x10,1\n", 2);
    check_load_fails("twodots.csv", "0,0\n1.5.2,1\n", 2);
    check_load_fails("onefield.csv", "0\n", 1);
    check_load_fails("threefields.csv", "0,1,2\n", 1);
    check_load_fails("emptyfield.csv", "0,0\n1,\n", 2);
    check_load_fails("emptyt.csv", ",1\n", 1);
    check_load_fails("latehdr.csv", "0,0\nt,tau_u\n1,1\n", 2);
    check_load_fails("trailing.csv", "0,0\n1,1x\n", 2);
    check_load_fails("empty.csv", "", 0);
    check_load_fails("onlyhdr.csv", "t,tau_u\n", 0);
    check_load_fails("onlycomments.csv", "# nothing\n\n", 0);

    /* a missing file */
    char missing[512];
    snprintf(missing, sizeof missing, "%s/does-not-exist.csv", tmpdir);
    fu_input in = make_input(FU_INPUT_TABLE);
    fu_error err;
    fu_error_clear(&err);
    CHECK(fu_input_load_table(&in, missing, &err) != 0);
    CHECK(err.set && strncmp(err.msg, missing, strlen(missing)) == 0
          && err.msg[strlen(missing)] == ':');
    CHECK(in.n == 0 && in.t == NULL);

    /* loading replaces an earlier table */
    const char *path = write_file("replace.csv", "0,1\n1,2\n2,3\n");
    in = make_table(tab_t, tab_u, TAB_N);
    fu_error_clear(&err);
    CHECK(fu_input_load_table(&in, path, &err) == 0);
    CHECK(in.n == 3 && in.t[2] == 2.0 && in.u[2] == 3.0);
    fu_input_free(&in);
    remove(path);

    rmdir(tmpdir);
}

static void test_names(void)
{
    const char *names[] = {"none", "constant", "step", "ramp", "sine", "table"};
    for (int k = 0; k < 6; k++) {
        const char *n = fu_input_type_name((fu_input_type)k);
        CHECK(n != NULL && strcmp(n, names[k]) == 0);
        fu_input_type back = FU_INPUT_TABLE;
        CHECK(fu_input_type_parse(names[k], &back) == 0);
        CHECK(back == (fu_input_type)k);
    }
    fu_input_type out = FU_INPUT_RAMP;
    CHECK(fu_input_type_parse("", &out) == -1);
    CHECK(fu_input_type_parse("sin", &out) == -1);
    CHECK(fu_input_type_parse("Step", &out) == -1);
    CHECK(out == FU_INPUT_RAMP);
}

int main(void)
{
    test_none_constant();
    test_step();
    test_ramp();
    test_sine();
    test_table();
    test_hold();
    test_delay();
    test_load_table();
    test_names();
    return check_done();
}
