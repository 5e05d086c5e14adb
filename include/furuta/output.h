/* A run's outputs as a scenario says: the trajectory (CSV or .npy, the
 * [output] columns and precision) with the [output] measurement model
 * (encoder_counts, noise_std, seed: furuta/measure.h) applied to its rows,
 * and optionally the events file (t,from_mode,to_mode,cause). The one place
 * that knows the output formats: the command line and any library caller
 * get the same bytes for the same scenario.
 *
 * The caller opens the streams (and owns them: nothing here closes one),
 * then: fu_output_open, fu_output_sink handed to fu_sim_run (or
 * fu_output_row / fu_output_event called directly), fu_output_finish. A
 * .npy trajectory needs a stream whose beginning can be rewritten at the
 * end (the header holds the row count). */
#ifndef FURUTA_OUTPUT_H
#define FURUTA_OUTPUT_H

#include <signal.h>
#include <stdio.h>

#include "furuta/error.h"
#include "furuta/measure.h"
#include "furuta/sample.h"
#include "furuta/scenario.h"
#include "furuta/sim.h"

typedef enum fu_output_format {
    FU_OUTPUT_CSV,
    FU_OUTPUT_NPY
} fu_output_format;

/* FU_OUTPUT_NPY when path ends in .npy, in any case (x.NPY too), else
 * FU_OUTPUT_CSV (also for NULL). */
fu_output_format fu_output_format_by_name(const char *path);

typedef struct fu_output {
    const fu_scenario *sc;
    FILE *traj;
    FILE *events;              /* NULL: no events file */
    const char *traj_name;     /* for messages */
    const char *events_name;
    fu_output_format format;
    long rows;                 /* rows written */
    fu_measure_state meas;     /* the rows' random stream */
    int measured;              /* 1: the measurement model changes rows */
    FILE *failed;              /* the stream the first failed write was
                                * to (traj or events), or NULL */
    int failed_errno;          /* its errno (0: unknown) */
} fu_output;

/* Starts the outputs of a run of sc: writes the events header (when events
 * is not NULL) and the trajectory's header (CSV) or its .npy header with
 * room for any row count. The names are for messages ("writing NAME:
 * REASON"). sc must outlive o. Returns 0, or -1 with FU_ERR_OUTPUT in err. */
int fu_output_open(fu_output *o, const fu_scenario *sc, FILE *traj,
                   const char *traj_name, fu_output_format format,
                   FILE *events, const char *events_name, fu_error *err);

/* Writes one trajectory row: the sample with the measurement model applied
 * to phi and theta (the sample itself is left exact). Returns 0, or -1 when
 * the stream reports an error (noted in o; fu_output_finish reports it). */
int fu_output_row(fu_output *o, const fu_sample *s);

/* Writes one events line (nothing without an events file). 0 or -1 as
 * fu_output_row. */
int fu_output_event(fu_output *o, double t, int from_mode, int to_mode,
                    const char *cause);

/* A sink for fu_sim_run writing to o; stop as fu_sim_sink's (may be NULL). */
fu_sim_sink fu_output_sink(fu_output *o, const volatile sig_atomic_t *stop);

/* Ends the trajectory (.npy: the header rewritten with the row count) and
 * flushes nothing else. Returns 0, or -1 with "writing NAME: REASON"
 * (FU_ERR_OUTPUT) in err for the first failed write, this one or an
 * earlier one. */
int fu_output_finish(fu_output *o, fu_error *err);

/* Records the first failed write noted in o, if any, in err as
 * fu_output_finish does. Returns -1 when there was one, else 0. */
int fu_output_error(const fu_output *o, fu_error *err);

#endif
