/* The driving torque tau_u(t) and its pieces (see furuta/input.h).
 * Reading a table file is in table.c. */
#include "furuta/input.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double pi = 3.14159265358979323846;

/* Sine: pieces are the half periods between extrema, numbered by
 * floor(u) with u = 2 f t + phase/pi - 1/2 (u is an integer at each
 * extremum, where 2 pi f t + phase = pi/2 + k pi). */
static double sine_half_periods(const fu_input *in, double t)
{
    return 2.0 * in->frequency * t + in->phase / pi - 0.5;
}

/* Table: piece 0 lies before t[0], piece k (1 <= k < n) is [t[k-1], t[k]),
 * piece n from t[n-1] on; so the piece index is the count of t[j] <= t. */
static long table_piece(const fu_input *in, double t)
{
    size_t lo = 0, hi = in->n;
    while (lo < hi) {
        const size_t mid = lo + (hi - lo) / 2;
        if (in->t[mid] <= t)
            lo = mid + 1;
        else
            hi = mid;
    }
    return (long)lo;
}

static long sine_piece(const fu_input *in, double t)
{
    /* piece_end rounds differently from floor(u): let it decide, so that
     * t = piece_end(k) always lies in piece k + 1 */
    long k = (long)floor(sine_half_periods(in, t));
    int restart;
    while (fu_input_piece_end(in, k, &restart) <= t)
        k++;
    while (fu_input_piece_end(in, k - 1, &restart) > t)
        k--;
    return k;
}

long fu_input_piece(const fu_input *in, double t)
{
    switch (in->type) {
    case FU_INPUT_STEP:
        return t >= in->time;
    case FU_INPUT_RAMP:
        return t >= in->start;
    case FU_INPUT_SINE:
        return sine_piece(in, t);
    case FU_INPUT_TABLE:
        return table_piece(in, t);
    default:
        return 0;
    }
}

double fu_input_eval(const fu_input *in, long k, double t)
{
    switch (in->type) {
    case FU_INPUT_NONE:
    case FU_INPUT_FEEDBACK:
    case FU_INPUT_SWINGUP:
        return 0.0;
    case FU_INPUT_CONSTANT:
        return in->value;
    case FU_INPUT_STEP:
        return k > 0 ? in->value : 0.0;
    case FU_INPUT_RAMP:
        return k > 0 ? in->slope * (t - in->start) : 0.0;
    case FU_INPUT_SINE:
        return in->offset
               + in->amplitude * sin(2.0 * pi * in->frequency * t + in->phase);
    case FU_INPUT_TABLE: {
        const size_t n = in->n;
        if (k <= 0)
            return in->u[0];
        if ((size_t)k >= n)
            return in->u[n - 1];
        const double t0 = in->t[k - 1], t1 = in->t[k];
        const double u0 = in->u[k - 1], u1 = in->u[k];
        return u0 + (u1 - u0) * ((t - t0) / (t1 - t0));
    }
    }
    return 0.0;
}

double fu_input_piece_end(const fu_input *in, long k, int *restart)
{
    *restart = 1;
    switch (in->type) {
    case FU_INPUT_STEP:
        return k == 0 ? in->time : INFINITY;
    case FU_INPUT_RAMP:
        return k == 0 ? in->start : INFINITY;
    case FU_INPUT_SINE:
        *restart = 0;
        return ((double)(k + 1) + 0.5 - in->phase / pi) / (2.0 * in->frequency);
    case FU_INPUT_TABLE:
        return (size_t)k < in->n ? in->t[k] : INFINITY;
    default:
        return INFINITY;
    }
}

void fu_input_free(fu_input *in)
{
    free(in->t);
    free(in->u);
    free(in->file);
    in->t = in->u = NULL;
    in->file = NULL;
    in->n = 0;
}

static const char *const type_names[] = {
    [FU_INPUT_NONE] = "none",
    [FU_INPUT_CONSTANT] = "constant",
    [FU_INPUT_STEP] = "step",
    [FU_INPUT_RAMP] = "ramp",
    [FU_INPUT_SINE] = "sine",
    [FU_INPUT_TABLE] = "table",
    [FU_INPUT_FEEDBACK] = "feedback",
    [FU_INPUT_SWINGUP] = "swingup",
};

const char *fu_input_type_name(fu_input_type type)
{
    return type_names[type];
}

int fu_input_type_parse(const char *name, fu_input_type *out)
{
    for (size_t i = 0; i < sizeof type_names / sizeof type_names[0]; i++) {
        if (strcmp(name, type_names[i]) == 0) {
            *out = (fu_input_type)i;
            return 0;
        }
    }
    return -1;
}
