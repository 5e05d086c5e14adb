/* Sampled inputs as a DAQ applies them (furuta/input.h): a table held
 * between its stamps (zero-order hold) and an open-loop input's delay,
 * through the library's CVODE driver.
 *
 * - Replay of a held table, no friction, no pendulum damping: phi is
 *   cyclic, so dp_phi/dt = tau_u and p_phi(t) = p_phi(0) + the integral of
 *   the held input, piecewise linear in t and exact; the rows at the stamps
 *   show the value after the jump; the solver restarted at every change of
 *   value and nowhere else. Also 3 ms late, and in volts through a motor
 *   (k_m = 0: tau_u = k_t u / R_m, the same closed form; k_m > 0: the
 *   torque column follows the back-EMF).
 * - A delay moves a step exactly: a stuck arm breaks away at time + delay,
 *   and the whole run equals the undelayed step at that time, bit for bit;
 *   a delayed held table equals the table with its stamps moved. */
#include "record.h"

#include "furuta/model.h"

#include <math.h>

/* 2 s of a pseudo-random binary sequence of +-amp at 256 Hz, a value
 * repeated now and then (as in a PRBS, which switches every few samples);
 * stamps from t = 0, exact in binary like the output grid. */
#define N_STAMPS 512
#define STAMP_H (1.0 / 256.0)

static void make_prbs(fu_input *in, double amp)
{
    in->type = FU_INPUT_TABLE;
    in->interpolation = FU_INTERP_HOLD;
    in->n = N_STAMPS;
    in->t = malloc(N_STAMPS * sizeof *in->t);
    in->u = malloc(N_STAMPS * sizeof *in->u);
    unsigned lfsr = 0x5a5au;
    for (int j = 0; j < N_STAMPS; j++) {
        /* x^16 + x^14 + x^13 + x^11 + 1 */
        const unsigned bit = ((lfsr >> 0) ^ (lfsr >> 2) ^ (lfsr >> 3)
                              ^ (lfsr >> 5)) & 1u;
        lfsr = (lfsr >> 1) | (bit << 15);
        in->t[j] = j * STAMP_H;
        in->u[j] = (lfsr & 1u) ? amp : -amp;
    }
}

/* The held input, delayed by d, at t (u[0] before the first stamp moved). */
static double held_at(const fu_input *in, double d, double t)
{
    long j = (long)floor((t - d) / STAMP_H);
    if (j < 0)
        j = 0;
    if (j >= (long)in->n)
        j = (long)in->n - 1;
    return in->u[j];
}

/* Its integral from 0 to t, exact for the binary stamps (long double
 * sums of products of short binary numbers). */
static long double held_integral(const fu_input *in, double d, double t)
{
    long double sum = 0;
    long double a = 0;              /* start of the current stretch */
    for (size_t j = 0; j <= in->n; j++) {
        long double b = j < in->n ? (long double)in->t[j] + d : INFINITY;
        if (j == 0)
            b = d;                  /* u[0] from 0 until t[0] + d = d */
        const long double e = b < t ? b : t;
        const double v = in->u[j == 0 ? 0 : j - 1];
        if (e > a)
            sum += v * (e - a);
        if (!(b < t))
            break;
        a = b;
    }
    return sum;
}

static int changes(const fu_input *in)
{
    int c = 0;
    for (size_t j = 1; j < in->n; j++)
        c += in->u[j] != in->u[j - 1];
    return c;
}

/* torque_per_unit: tau_u per unit of the input (1, or k_t / R_m). */
static void check_replay(const fu_scenario *sc, double torque_per_unit,
                         const char *what)
{
    recording r;
    if (run(sc, &r, what) != 0) {
        rec_free(&r);
        return;
    }
    check_row_count(sc, &r, what);
    const double d = sc->in.delay;
    const fu_sample *r0 = &r.rows[0];
    const double p0 = fu_model_p_phi(&sc->p, r0->y[1], r0->y[2], r0->y[3]);
    double worst = 0, scale = 0;
    int at_stamps = 0;
    for (size_t i = 0; i < r.nrows; i++) {
        const fu_sample *s = &r.rows[i];
        const double want = (double)(torque_per_unit
                                     * held_integral(&sc->in, d, s->t));
        const double got = fu_model_p_phi(&sc->p, s->y[1], s->y[2], s->y[3])
                           - p0;
        worst = fmax(worst, fabs(got - want));
        /* the size of the terms of p_phi, which the solver's error is
         * relative to */
        const double sv = sin(s->y[2]);
        scale = fmax(scale, fabs((sc->p.alpha + sc->p.beta * sv * sv)
                                 * s->y[1])
                            + fabs(sc->p.gamma * cos(s->y[2]) * s->y[3]));
        /* the input column: the held value, after the jump at a stamp */
        const double u = held_at(&sc->in, d, s->t);
        if (s->u != u) {
            fprintf(stderr, "%s: t = %.17g: u = %.17g, want %.17g\n", what,
                    s->t, s->u, u);
            check_failures++;
            break;
        }
        const double t_rel = (s->t - d) / STAMP_H;
        if (t_rel > 0 && t_rel == floor(t_rel) && t_rel < N_STAMPS)
            at_stamps++;
    }
    printf("%s: p_phi - p_phi(0) against the integral of the held input: "
           "max error %.3g N m s (its terms up to %.3g), %d rows on stamps, %ld "
           "restarts for %d changes of value\n", what, worst, scale,
           at_stamps, r.stats.restarts, changes(&sc->in));
    CHECK(at_stamps == N_STAMPS - 1);
    CHECK(worst <= 1e-9 * scale);
    /* the solver restarted where the value changes, and only there (no
     * friction, no controller: nothing else restarts it) */
    CHECK(r.stats.restarts == changes(&sc->in));
    CHECK(r.nevents == 0);
    rec_free(&r);
}

static void test_replay(void)
{
    fu_scenario sc = base_scenario();
    make_prbs(&sc.in, 0.01);
    sc.y0[2] = PI - 0.5;          /* a swinging pendulum pushes back */
    sc.t_end = 2.5;
    sc.dt = 1.0 / 1024.0;         /* every stamp is a row */
    check_replay(&sc, 1.0, "held table");

    /* three rows late: 3 ms, u[0] until then */
    sc.in.delay = 3.0 / 1024.0;
    fu_error err;
    fu_error_clear(&err);
    CHECK(fu_input_prepare(&sc.in, sc.t_end, &err) == 0);
    check_replay(&sc, 1.0, "held table, 3/1024 s late");

    /* volts through a motor without back-EMF: tau_u = k_t u / R_m */
    sc.in.delay = 0.0;
    sc.ctl.R_m = 8.4;
    sc.ctl.k_t = 0.042;
    sc.ctl.k_m = 0.0;
    fu_input_free(&sc.in);
    make_prbs(&sc.in, 2.0);       /* +-2 V */
    check_replay(&sc, 0.042 / 8.4, "held volts, k_m = 0");
    fu_input_free(&sc.in);

    /* with back-EMF the torque column is k_t (u - k_m phidot) / R_m, the
     * solver restarts at each change of u as before */
    sc.ctl.k_m = 0.042;
    make_prbs(&sc.in, 2.0);
    recording r;
    if (run(&sc, &r, "held volts, k_m > 0") == 0) {
        double worst = 0;
        for (size_t i = 0; i < r.nrows; i++) {
            const fu_sample *s = &r.rows[i];
            CHECK(s->u == held_at(&sc.in, 0.0, s->t));
            worst = fmax(worst, fabs(s->tau_u - 0.042 * (s->u - 0.042
                                                         * s->y[1]) / 8.4));
        }
        CHECK(worst <= 1e-17);
        CHECK(r.stats.restarts == changes(&sc.in));
    }
    rec_free(&r);
    fu_input_free(&sc.in);
}

/* Two recordings, bit for bit. */
/* Bit for bit, field by field: a memcmp of the whole struct would also
 * compare its padding (after the int fields), which no one writes. */
static int same_bits(double x, double y)
{
    return memcmp(&x, &y, sizeof x) == 0;
}

static int same_row(const fu_sample *a, const fu_sample *b)
{
    int same = same_bits(a->t, b->t) && same_bits(a->u, b->u)
               && same_bits(a->tau_u, b->tau_u)
               && same_bits(a->tau_f, b->tau_f)
               && same_bits(a->tau_f_theta, b->tau_f_theta)
               && same_bits(a->work_f, b->work_f)
               && same_bits(a->work_u, b->work_u)
               && a->mode == b->mode && a->mode_theta == b->mode_theta;
    for (int k = 0; same && k < 4; k++)
        same = same_bits(a->y[k], b->y[k]);
    return same;
}

static void check_same(const recording *a, const recording *b,
                       const char *what)
{
    int same = a->nrows == b->nrows && a->nevents == b->nevents;
    for (size_t i = 0; same && i < a->nrows; i++)
        same = same_row(&a->rows[i], &b->rows[i]);
    for (size_t i = 0; same && i < a->nevents; i++)
        same = a->events[i].t == b->events[i].t
               && a->events[i].to == b->events[i].to;
    if (!same) {
        fprintf(stderr, "%s: the two runs differ\n", what);
        check_failures++;
    }
}

static void test_delayed_step(void)
{
    /* a stuck arm, hanging at rest; a step past tau_s breaks it away */
    fu_scenario sc = base_scenario();
    set_friction(&sc, FU_FRICTION_STICTION, 0.01, 0.015, 0.0);
    sc.y0[2] = PI;
    sc.in.type = FU_INPUT_STEP;
    sc.in.time = 0.25;
    sc.in.value = 0.02;
    sc.in.delay = 0.1;
    fu_error err;
    fu_error_clear(&err);
    CHECK(fu_input_prepare(&sc.in, sc.t_end, &err) == 0);
    sc.events = 1;
    recording a, b;
    if (run(&sc, &a, "step 0.1 s late") == 0) {
        CHECK(a.nevents >= 1);
        if (a.nevents >= 1) {
            printf("step at 0.25, 0.1 s late: breakaway at t = %.17g\n",
                   a.events[0].t);
            CHECK(a.events[0].t == 0.25 + 0.1);
            CHECK(strcmp(a.events[0].cause, "breakaway") == 0);
        }
        /* no row before it moves the arm, every row from it on has the
         * step */
        for (size_t i = 0; i < a.nrows; i++) {
            const fu_sample *s = &a.rows[i];
            CHECK(s->tau_u == (s->t >= 0.25 + 0.1 ? 0.02 : 0.0));
        }
    }
    fu_scenario plain = sc;
    plain.in.time = 0.25 + 0.1;
    plain.in.delay = 0.0;
    if (run(&plain, &b, "step at 0.35") == 0)
        check_same(&a, &b, "step at 0.25, 0.1 s late, vs step at 0.35");
    rec_free(&a);
    rec_free(&b);

    /* a held table 0.01 s late against its stamps moved by 0.01 s */
    fu_scenario late = base_scenario();
    set_friction(&late, FU_FRICTION_STICTION, 0.005, 0.008, 0.0);
    late.y0[2] = PI - 0.3;
    late.events = 1;
    make_prbs(&late.in, 0.01);
    late.in.delay = 0.01;
    CHECK(fu_input_prepare(&late.in, late.t_end, &err) == 0);
    fu_scenario moved = late;
    make_prbs(&moved.in, 0.01);
    moved.in.delay = 0.0;
    for (size_t j = 0; j < moved.in.n; j++)
        moved.in.t[j] += 0.01;
    if (run(&late, &a, "held table 0.01 s late") == 0
        && run(&moved, &b, "held table moved by 0.01 s") == 0) {
        printf("held table with stick-slip, 0.01 s late: %zu events\n",
               a.nevents);
        CHECK(a.nevents >= 2);
        check_same(&a, &b, "held table 0.01 s late vs moved stamps");
    }
    rec_free(&a);
    rec_free(&b);
    fu_input_free(&late.in);
    fu_input_free(&moved.in);
}

int main(void)
{
    test_replay();
    test_delayed_step();
    return check_done();
}
