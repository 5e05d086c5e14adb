/* The run's outputs: format selection, the measurement model on the rows,
 * the events file (contract in include/furuta/output.h). */
#include "furuta/output.h"

#include <ctype.h>
#include <errno.h>
#include <string.h>

#include "furuta/csv.h"
#include "furuta/npy.h"

fu_output_format fu_output_format_by_name(const char *path)
{
    static const char ext[] = ".npy";
    const size_t n = path ? strlen(path) : 0, k = sizeof ext - 1;
    if (n <= k)
        return FU_OUTPUT_CSV;
    for (size_t i = 0; i < k; i++)
        if (tolower((unsigned char)path[n - k + i]) != ext[i])
            return FU_OUTPUT_CSV;
    return FU_OUTPUT_NPY;
}

/* Notes the first failed write, to fp, with errno; returns -1. */
static int write_failed(fu_output *o, FILE *fp)
{
    if (o->failed == NULL) {
        o->failed = fp;
        o->failed_errno = errno;
    }
    return -1;
}

int fu_output_error(const fu_output *o, fu_error *err)
{
    if (o->failed == NULL)
        return 0;
    const char *name = o->failed == o->events ? o->events_name
                                              : o->traj_name;
    return fu_error_code_set(err, FU_ERR_OUTPUT, "writing %s: %s", name,
                             o->failed_errno ? strerror(o->failed_errno)
                                             : "write error");
}

int fu_output_open(fu_output *o, const fu_scenario *sc, FILE *traj,
                   const char *traj_name, fu_output_format format,
                   FILE *events, const char *events_name, fu_error *err)
{
    memset(o, 0, sizeof *o);
    o->sc = sc;
    o->traj = traj;
    o->events = events;
    o->traj_name = traj_name;
    o->events_name = events_name;
    o->format = format;
    fu_measure_init(&o->meas, &sc->meas);
    o->measured = fu_measure_active(&sc->meas);
    errno = 0;
    if (events != NULL
        && fputs("t,from_mode,to_mode,cause\n", events) == EOF)
        write_failed(o, events);
    errno = 0;
    if (o->failed == NULL
        && (format == FU_OUTPUT_NPY
            ? fu_npy_begin(traj, sc->cols, sc->ncols)
            : fu_csv_write_header(traj, sc->cols, sc->ncols)) != 0)
        write_failed(o, traj);
    return fu_output_error(o, err);
}

/* fu_output_row's body, inlined into the sink's row callback too (a row
 * is written every dt: the run's hot path outside the solver). */
static inline int output_row(fu_output *o, const fu_sample *s)
{
    const fu_scenario *sc = o->sc;
    fu_sample measured;
    o->rows++;
    if (o->measured) {   /* the rows only, not the run */
        measured = *s;
        fu_measure_apply(&o->meas, &measured.y[FU_Y_PHI],
                         &measured.y[FU_Y_THETA]);
        s = &measured;
    }
    errno = 0;
    const int rc = o->format == FU_OUTPUT_NPY
        ? fu_npy_write_row(o->traj, sc->cols, sc->ncols, &sc->p, s)
        : fu_csv_write_row(o->traj, sc->cols, sc->ncols, sc->precision,
                           &sc->p, s);
    return rc == 0 ? 0 : write_failed(o, o->traj);
}

int fu_output_row(fu_output *o, const fu_sample *s)
{
    return output_row(o, s);
}

int fu_output_event(fu_output *o, double t, int from_mode, int to_mode,
                    const char *cause)
{
    if (o->events == NULL)
        return 0;
    errno = 0;
    if (fprintf(o->events, "%.17g,%d,%d,%s\n", t, from_mode, to_mode,
                cause) < 0)
        return write_failed(o, o->events);
    return 0;
}

static int sink_row(void *ctx, const fu_sample *s)
{
    return output_row(ctx, s);
}

static int sink_event(void *ctx, double t, int from_mode, int to_mode,
                      const char *cause)
{
    return fu_output_event(ctx, t, from_mode, to_mode, cause);
}

fu_sim_sink fu_output_sink(fu_output *o, const volatile sig_atomic_t *stop)
{
    fu_sim_sink sink = { sink_row, sink_event, o, stop };
    return sink;
}

int fu_output_finish(fu_output *o, fu_error *err)
{
    errno = 0;
    if (o->failed == NULL && o->format == FU_OUTPUT_NPY
        && fu_npy_finish(o->traj, o->sc->cols, o->sc->ncols, o->rows) != 0)
        write_failed(o, o->traj);
    return fu_output_error(o, err);
}
