/* Shared by the analytic tests: a scenario built directly in C (no file),
 * and a sink that records every row and event of fu_sim_run in memory.
 * (inline: a test may leave some of the helpers unused.) */
#ifndef FURUTA_TESTS_RECORD_H
#define FURUTA_TESTS_RECORD_H

#include "check.h"
#include "furuta/csv.h"
#include "furuta/scenario.h"
#include "furuta/sim.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* Table 2 (MODEL.md), the lumped Lund rig. */
static const fu_params lund = {0.0033472, 0.003885234375, 0.002487890625,
                               0.097624828125, 0.003885234375};

typedef struct rec_event {
    double t;
    int from, to;          /* mode codes */
    const char *cause;     /* a static name */
} rec_event;

typedef struct recording {
    fu_sample *rows;
    size_t nrows, rows_cap;
    rec_event *events;
    size_t nevents, events_cap;
    fu_sim_stats stats;
    fu_sim_status status;
    fu_error err;
} recording;

static int rec_row(void *ctx, const fu_sample *s)
{
    recording *r = ctx;
    if (r->nrows == r->rows_cap) {
        size_t cap = r->rows_cap ? 2 * r->rows_cap : 4096;
        fu_sample *p = realloc(r->rows, cap * sizeof *p);
        if (p == NULL)
            return -1;
        r->rows = p;
        r->rows_cap = cap;
    }
    r->rows[r->nrows++] = *s;
    return 0;
}

static int rec_event_cb(void *ctx, double t, int from, int to,
                        const char *cause)
{
    recording *r = ctx;
    if (r->nevents == r->events_cap) {
        size_t cap = r->events_cap ? 2 * r->events_cap : 64;
        rec_event *p = realloc(r->events, cap * sizeof *p);
        if (p == NULL)
            return -1;
        r->events = p;
        r->events_cap = cap;
    }
    r->events[r->nevents++] = (rec_event){t, from, to, cause};
    return 0;
}

static void rec_free(recording *r)
{
    free(r->rows);
    free(r->events);
    memset(r, 0, sizeof *r);
}

/* The default scenario: Lund rig, no friction, no input, at rest upright,
 * the loader's solver and output defaults, 1 s. */
static inline fu_scenario base_scenario(void)
{
    fu_scenario sc;
    memset(&sc, 0, sizeof sc);
    sc.model_set = FU_SET_LUMPED;
    sc.p = lund;
    sc.b_theta = 0.0;
    sc.fr.model = FU_FRICTION_NONE;
    sc.in.type = FU_INPUT_NONE;
    sc.t_end = 1.0;
    sc.method = FU_METHOD_ADAMS;
    sc.rtol = 1e-10;
    sc.atol = 1e-12;
    sc.max_step = 0.0;
    sc.max_steps = 100000;
    sc.max_events = 10000;
    sc.dt = 1e-3;
    const char *why = NULL;
    if (fu_csv_parse_columns(FU_CSV_DEFAULT_COLUMNS, sc.cols, &sc.ncols, &why)
        != 0) {
        fprintf(stderr, "default columns rejected: %s\n", why);
        check_failures++;
    }
    sc.precision = 17;
    sc.events = 0;
    return sc;
}

static inline void set_friction(fu_scenario *sc, fu_friction_model model,
                                double tau_c, double tau_s, double tau_v)
{
    sc->fr.model = model;
    sc->fr.tau_c = tau_c;
    sc->fr.tau_s = tau_s;
    sc->fr.tau_v = tau_v;
    sc->fr.phidot_eps = 0.02;
}

/* Runs sc into r; a failed run counts as a test failure. Returns 0 on
 * success. */
static int run(const fu_scenario *sc, recording *r, const char *what)
{
    memset(r, 0, sizeof *r);
    fu_error_clear(&r->err);
    fu_sim_sink sink = {rec_row, rec_event_cb, r, NULL};
    r->status = fu_sim_run(sc, &sink, &r->stats, &r->err);
    if (r->status != FU_SIM_OK) {
        fprintf(stderr, "%s: fu_sim_run failed (%d): %s\n", what,
                (int)r->status, r->err.msg);
        check_failures++;
        return -1;
    }
    return 0;
}

/* Rows at 0, dt, ..., t_end (plus one per event when sc->events). */
static inline void check_row_count(const fu_scenario *sc,
                                   const recording *r, const char *what)
{
    size_t want = (size_t)(sc->t_end / sc->dt + 0.5) + 1;
    if (sc->events)
        want += r->nevents;
    if (r->nrows != want || (long)r->nrows != r->stats.rows) {
        fprintf(stderr, "%s: %zu rows (stats %ld), want %zu\n", what, r->nrows,
                r->stats.rows, want);
        check_failures++;
    }
    CHECK((long)r->nevents == r->stats.events);
    for (size_t i = 1; i < r->nrows; i++)
        if (!(r->rows[i].t >= r->rows[i - 1].t)) {
            fprintf(stderr, "%s: row %zu at t = %.17g after %.17g\n", what, i,
                    r->rows[i].t, r->rows[i - 1].t);
            check_failures++;
            break;
        }
}

#endif
