/* Unit tests of the persistently exciting inputs (furuta/input.h): chirp
 * and multisine. Values against their formulas (written out here again);
 * pieces: each ends at an extremum of tau_u (or, for the chirp, at
 * duration, the only restart), tau_u is monotonic within each, the piece
 * index and the piece ends agree; a multisine's extrema against a brute
 * force search on a fine grid, also for beating frequencies whose extrema
 * come in close pairs; and determinism. */
#include "check.h"
#include "furuta/input.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

static fu_input chirp(double f0, double f1, double duration, double amp,
                      double offset)
{
    fu_input in;
    memset(&in, 0, sizeof in);
    in.type = FU_INPUT_CHIRP;
    in.f0 = f0;
    in.f1 = f1;
    in.duration = duration;
    in.amplitude = amp;
    in.offset = offset;
    return in;
}

static double chirp_formula(const fu_input *in, double t)
{
    const double T = in->duration;
    double cycles;
    if (t <= T)
        cycles = in->f0 * t + (in->f1 - in->f0) * t * t / (2.0 * T);
    else
        cycles = (in->f0 + in->f1) * T / 2.0 + in->f1 * (t - T);
    return in->offset + in->amplitude * sin(2.0 * PI * cycles);
}

static double value(const fu_input *in, double t)
{
    return fu_input_eval(in, fu_input_piece(in, t), t);
}

/* Walks the pieces over [0, t1]: returns their number; checks that each
 * piece is monotonic (41 points), that piece(end) is the next piece and
 * piece(mid) this one, and counts the restarts and where they are. */
static int walk(const fu_input *in, double t1, int *restarts,
                double *restart_at, double (*dvalue)(const fu_input *,
                                                     double))
{
    long k = fu_input_piece(in, 0.0);
    double t = 0.0;
    int pieces = 0;
    *restarts = 0;
    while (t < t1 && pieces < 100000) {
        int restart;
        const double e = fu_input_piece_end(in, k, &restart);
        if (!(e > t)) {
            fprintf(stderr, "piece %ld at t = %.17g ends at %.17g\n", k, t, e);
            check_failures++;
            return pieces;
        }
        if (isinf(e))
            break;
        if (restart) {
            (*restarts)++;
            *restart_at = e;
        } else if (dvalue != NULL) {
            /* an extremum: the derivative vanishes there */
            CHECK(fabs(dvalue(in, e)) <= 1e-7);
        }
        const double mid = t + 0.5 * (e - t);
        CHECK(fu_input_piece(in, mid) == k);
        CHECK(fu_input_piece(in, e) == k + 1);
        /* monotonic, with the formula of this piece, on the closed piece */
        double prev = fu_input_eval(in, k, t);
        int dir = 0;
        for (int i = 1; i <= 40; i++) {
            const double x = t + (e - t) * i / 40.0;
            const double v = fu_input_eval(in, k, x);
            const int d = (v > prev + 1e-13) - (v < prev - 1e-13);
            if (d != 0 && dir != 0 && d != dir) {
                fprintf(stderr, "piece %ld [%.17g, %.17g] is not monotonic "
                        "at %.17g\n", k, t, e, x);
                check_failures++;
                break;
            }
            if (d != 0)
                dir = d;
            prev = v;
        }
        t = e;
        k++;
        pieces++;
    }
    return pieces;
}

/* d tau_u / dt of a chirp divided by the amplitude and 2 pi f(t): cos of
 * the phase. */
static double chirp_cos(const fu_input *in, double t)
{
    const double T = in->duration;
    double cycles;
    if (t <= T)
        cycles = in->f0 * t + (in->f1 - in->f0) * t * t / (2.0 * T);
    else
        cycles = (in->f0 + in->f1) * T / 2.0 + in->f1 * (t - T);
    return cos(2.0 * PI * cycles);
}

static void test_chirp(void)
{
    const double cases[][4] = {
        /* f0, f1, duration, t1 */
        { 0.1, 1.2, 60.0, 80.0 },
        { 2.0, 0.5, 10.0, 15.0 },     /* down */
        { 1.0, 1.0, 5.0, 7.0 },       /* a sine */
        { 0.3, 3.0, 7.3, 7.3 },
        { 0.25, 0.25, 3.0, 4.0 },     /* an extremum exactly at duration */
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        const fu_input in = chirp(cases[c][0], cases[c][1], cases[c][2],
                                  0.06, 0.01);
        const double T = in.duration, t1 = cases[c][3];
        for (int i = 0; i <= 2000; i++) {
            const double t = t1 * i / 2000.0;
            CHECK_CLOSE(value(&in, t), chirp_formula(&in, t), 0.0, 1e-12);
        }
        int restarts;
        double at = -1.0;
        const int pieces = walk(&in, t1, &restarts, &at, chirp_cos);
        CHECK(restarts == 1);
        CHECK(at == T);
        /* one piece per extremum in (0, t1], and one for duration unless
         * an extremum falls on it (no extremum falls on t1 here) */
        const double c_T = (in.f0 + in.f1) * T / 2.0;
        const double c_1 = c_T + in.f1 * (t1 - T);
        const double extrema = floor(2.0 * c_1 + 0.5);
        const int on_end = fmod(4.0 * c_T, 2.0) == 1.0;
        /* the last piece ends beyond t1, unless t1 is duration */
        CHECK(pieces == (int)extrema + !on_end + (t1 != T));
        /* the half periods count of the scenario limit */
        CHECK_CLOSE(fu_input_chirp_half_periods(&in, t1), 2.0 * c_1, 1e-12,
                    0.0);
    }
    /* f0 = f1: the same values as the sine input */
    fu_input s;
    memset(&s, 0, sizeof s);
    s.type = FU_INPUT_SINE;
    s.amplitude = 0.06;
    s.frequency = 1.0;
    s.offset = 0.01;
    const fu_input c = chirp(1.0, 1.0, 5.0, 0.06, 0.01);
    for (int i = 0; i <= 700; i++) {
        const double t = 0.01 * i;
        CHECK_CLOSE(value(&c, t), value(&s, t), 0.0, 1e-13);
    }
}

static fu_input multisine(const double *f, int n, double amp)
{
    fu_input in;
    memset(&in, 0, sizeof in);
    in.type = FU_INPUT_MULTISINE;
    in.nsines = n;
    memcpy(in.freqs, f, (size_t)n * sizeof *f);
    in.amplitude = amp;
    in.offset = -0.002;
    return in;
}

/* The formula again, phases phi_k = -pi k (k - 1) / N for k = 1..N. */
static double ms_formula(const fu_input *in, double t, int derivative)
{
    double s = 0.0;
    const int n = in->nsines;
    for (int k = 1; k <= n; k++) {
        const double w = 2.0 * PI * in->freqs[k - 1];
        const double arg = w * t - PI * k * (k - 1) / n;
        s += derivative ? w * cos(arg) : sin(arg);
    }
    return derivative ? in->amplitude * s : in->offset + in->amplitude * s;
}

static double ms_slope(const fu_input *in, double t)
{
    /* relative to the largest slope the sum can have */
    double bound = 0.0;
    for (int k = 0; k < in->nsines; k++)
        bound += 2.0 * PI * in->freqs[k] * fabs(in->amplitude);
    return ms_formula(in, t, 1) / bound;
}

/* Sign changes of the derivative on a grid of step h over [0, t1]. */
static size_t brute_force(const fu_input *in, double t1, double h,
                          double *at, size_t max)
{
    size_t n = 0;
    double prev = ms_formula(in, 0.0, 1);
    const long steps = (long)ceil(t1 / h);
    for (long i = 1; i <= steps; i++) {
        const double t = i == steps ? t1 : h * (double)i;
        const double d = ms_formula(in, t, 1);
        if ((d > 0.0) != (prev > 0.0) && n < max)
            at[n++] = t;
        prev = d;
    }
    return n;
}

static void check_multisine(const double *f, int nf, double t1, double h)
{
    fu_input in = multisine(f, nf, 0.01);
    fu_error err;
    fu_error_clear(&err);
    CHECK(fu_input_prepare(&in, t1, &err) == 0);
    for (int i = 0; i <= 3000; i++) {
        const double t = t1 * i / 3000.0;
        CHECK_CLOSE(value(&in, t), ms_formula(&in, t, 0), 0.0, 1e-13);
    }
    enum { MAX = 100000 };
    double *bf = malloc(MAX * sizeof *bf);
    const size_t n = brute_force(&in, t1, h, bf, MAX);
    CHECK(in.nextrema == n);
    for (size_t i = 0; i < n && i < in.nextrema; i++) {
        if (!(in.extrema[i] <= bf[i] + 1e-12 && in.extrema[i] >= bf[i] - h - 1e-12)) {
            fprintf(stderr, "extremum %zu at %.17g, grid sign change at "
                    "%.17g\n", i, in.extrema[i], bf[i]);
            check_failures++;
        }
    }
    free(bf);
    int restarts;
    double at;
    const int pieces = walk(&in, t1, &restarts, &at, ms_slope);
    CHECK(restarts == 0);
    CHECK((size_t)pieces == in.nextrema);
    /* determinism, and a second prepare replaces the first */
    fu_input again = multisine(f, nf, 0.01);
    CHECK(fu_input_prepare(&again, t1, &err) == 0);
    CHECK(fu_input_prepare(&again, t1, &err) == 0);
    CHECK(again.nextrema == in.nextrema);
    CHECK(memcmp(again.extrema, in.extrema,
                 in.nextrema * sizeof *in.extrema) == 0);
    fu_input_free(&again);
    fu_input_free(&in);
    CHECK(in.extrema == NULL && in.nextrema == 0);
}

static void test_multisine(void)
{
    const double f1[] = { 0.1, 0.23, 0.37, 0.61, 0.83, 1.07 };
    check_multisine(f1, 6, 60.0, 1e-4);
    const double f2[] = { 1.0, 1.02 };   /* beats: close pairs of extrema */
    check_multisine(f2, 2, 60.0, 2e-5);
    const double f3[] = { 0.5 };
    check_multisine(f3, 1, 10.0, 1e-4);
    const double f4[] = { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12 };
    check_multisine(f4, 12, 5.0, 1e-5);
    /* Schroeder's phases */
    CHECK(fu_input_schroeder_phase(0, 5) == 0.0);
    CHECK_CLOSE(fu_input_schroeder_phase(3, 5), -PI * 12.0 / 5.0, 1e-15, 0.0);
    /* amplitude 0: constant, no extrema */
    fu_input flat = multisine(f1, 6, 0.0);
    fu_error err;
    fu_error_clear(&err);
    CHECK(fu_input_prepare(&flat, 10.0, &err) == 0);
    CHECK(flat.nextrema == 0);
    CHECK(value(&flat, 3.0) == -0.002);
    fu_input_free(&flat);
    /* type names */
    fu_input_type ty;
    CHECK(fu_input_type_parse("chirp", &ty) == 0 && ty == FU_INPUT_CHIRP);
    CHECK(fu_input_type_parse("multisine", &ty) == 0
          && ty == FU_INPUT_MULTISINE);
    CHECK(strcmp(fu_input_type_name(FU_INPUT_MULTISINE), "multisine") == 0);
}

int main(void)
{
    test_chirp();
    test_multisine();
    return check_done();
}
