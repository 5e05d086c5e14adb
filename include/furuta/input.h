/* The driving torque tau_u(t) on the arm joint.
 *
 * Every input is a sequence of pieces on which it is smooth and monotonic.
 * Where a piece ends, the driver stops the integrator: at a discontinuity of
 * the value or the slope (step, ramp start, table breakpoints) it restarts
 * the solver; at a turning point (sine extrema) it only stops there, so that
 * a root function depending on tau_u is monotonic in time within each solver
 * step of a stuck arm and cannot rise and fall back unseen (SOLVER.md). */
#ifndef FURUTA_INPUT_H
#define FURUTA_INPUT_H

#include <stddef.h>
#include <stdio.h>
#include "furuta/error.h"

typedef enum fu_input_type {
    FU_INPUT_NONE,
    FU_INPUT_CONSTANT,  /* value */
    FU_INPUT_STEP,      /* 0 before time, value from time on */
    FU_INPUT_RAMP,      /* 0 before start, slope*(t - start) after */
    FU_INPUT_SINE,      /* offset + amplitude sin(2 pi frequency t + phase) */
    FU_INPUT_TABLE,     /* linear interpolation of (t, u), held outside */
    /* closed loop (furuta/control.h): no open-loop signal, tau_u from the
     * state */
    FU_INPUT_FEEDBACK,
    FU_INPUT_SWINGUP
} fu_input_type;

typedef struct fu_input {
    fu_input_type type;
    double value, time;                   /* constant, step */
    double start, slope;                  /* ramp */
    double amplitude, frequency, phase, offset;   /* sine */
    size_t n;            /* table: number of rows (>= 1) */
    double *t, *u;       /* table: strictly increasing t, owned */
    char *file;          /* table: the path as resolved for opening, owned */
} fu_input;

/* Reads a table CSV for the table input into in->t, in->u, in->n (replacing
 * any earlier table). Format: an optional header line `t,tau_u`, then rows
 * `t,u` of strict decimal numbers; `#` lines and blank lines are skipped;
 * t strictly increasing; at least one row. `path` is opened; errors are
 * reported as "path:LINE: message". On failure in is unchanged. */
int fu_input_load_table(fu_input *in, const char *path, fu_error *err);

/* fu_input_load_table for a table already open as `fp` (read to its end,
 * not closed), named `name` in messages ("name:LINE: message"). On failure
 * in is unchanged. */
int fu_input_load_table_stream(fu_input *in, FILE *fp, const char *name,
                               fu_error *err);

/* Frees what in owns and sets the pointers to NULL. */
void fu_input_free(fu_input *in);

/* The index of the piece containing t (pieces are half-open [start, end)). */
long fu_input_piece(const fu_input *in, double t);

/* tau_u at t evaluated with the formula of piece k (valid, and continuous,
 * on the closed piece: at its end it gives the left limit). */
double fu_input_eval(const fu_input *in, long k, double t);

/* The time where piece k ends (INFINITY for the last piece). *restart is set
 * to 1 where value or slope jump there, 0 where it is only a turning point. */
double fu_input_piece_end(const fu_input *in, long k, int *restart);

/* "none", "constant", ...; and back (returns -1 for an unknown name). */
const char *fu_input_type_name(fu_input_type type);
int fu_input_type_parse(const char *name, fu_input_type *out);

#endif
