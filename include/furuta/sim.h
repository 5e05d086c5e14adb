/* The CVODE driver: integrates a scenario, switching friction modes at the
 * events it locates, and hands every output row and event to a sink.
 * The only module that includes SUNDIALS headers. */
#ifndef FURUTA_SIM_H
#define FURUTA_SIM_H

#include <signal.h>

#include "furuta/csv.h"
#include "furuta/error.h"
#include "furuta/friction.h"
#include "furuta/scenario.h"

typedef struct fu_sim_sink {
    /* Called for each output row in time order (at k*dt; with [output]
     * events also at each switching instant, with the state and mode after
     * the switch). A non-zero return stops the run with FU_SIM_OUTPUT. */
    int (*row)(void *ctx, const fu_sample *s);
    /* Called at each switch of the friction mode or the controller (may be
     * NULL); cause is fu_friction_cause_name's or fu_control_cause_name's.
     * Non-zero return: as above. */
    int (*event)(void *ctx, double t, int from_mode, int to_mode,
                 const char *cause);
    void *ctx;
    /* Polled once per solver step (may be NULL): when it becomes non-zero
     * the run stops with FU_SIM_INTERRUPTED. A signal handler sets it. */
    const volatile sig_atomic_t *stop;
} fu_sim_sink;

/* Chattering bound: the run fails once FU_SIM_CHATTER_COUNT mode switches
 * in a row each follow the previous one within FU_SIM_CHATTER_WINDOW *
 * max(1, |t|) seconds (Zeno behaviour, which no finite run resolves; cf.
 * Simulink's limit on consecutive zero crossings). */
#define FU_SIM_CHATTER_COUNT 100
#define FU_SIM_CHATTER_WINDOW 1e-9

typedef struct fu_sim_stats {
    long steps, rhs_evals, root_evals, err_test_fails, nonlin_fails;
    long events;      /* mode switches */
    long restarts;    /* solver (re)initialisations: events and input breaks */
    long rows;        /* rows handed to the sink */
    double t_reached; /* the last time the solution is known at */
    /* a swing-up's outcome (swingup = 1 for [input] type = swingup; the
     * rest 0 otherwise): catches and releases (the --events of those
     * causes), the first catch's time (-1: never caught), the time spent
     * balancing (caught, not yet released) up to t_reached, and whether
     * the balancing law is in charge there */
    int swingup;
    long catches, releases;
    double first_catch;
    double time_balanced;
    int balanced;
} fu_sim_stats;

typedef enum fu_sim_status {
    FU_SIM_OK = 0,
    FU_SIM_SOLVER,    /* CVODE failed, or max_steps / max_events exceeded */
    FU_SIM_OUTPUT,    /* the sink reported a failure */
    FU_SIM_INTERRUPTED   /* *sink->stop became non-zero */
} fu_sim_status;

/* The number of rows a run of sc writes on its k*dt grid (without the rows
 * [output] events adds), as a double: it may be absurdly large. */
double fu_sim_rows(const fu_scenario *sc);

/* No run has more rows than 2^53: beyond, the times k*dt are not distinct
 * doubles (and the count no longer fits every integer type). */
#define FU_SIM_MAX_ROWS 9007199254740992.0

/* Runs the scenario from t = 0 to sc->t_end. It starts by resolving the
 * controller (fu_control_resolve) and preparing the input up to t_end
 * (fu_input_prepare) on its own copy, freed at its end; *sc is not
 * changed. On FU_SIM_SOLVER err says at
 * which time, in which mode and why (CVODE's flag and message, max_steps,
 * max_events, or chattering), or that memory ran out; on
 * FU_SIM_INTERRUPTED the time reached. Rows
 * already handed to the sink stay handed. stats (may be NULL) is filled in
 * every case. */
fu_sim_status fu_sim_run(const fu_scenario *sc, const fu_sim_sink *sink,
                         fu_sim_stats *stats, fu_error *err);

/* ---- the persistent driver ----------------------------------------------
 * fu_sim_run is fu_sim_open, fu_sim_advance to t_end and fu_sim_close; the
 * step API (furuta/session.h) keeps a driver open and advances it step by
 * step. One driver owns its solver and its copy of the scenario (the
 * table, if any, stays the caller's and must outlive it); drivers share
 * nothing, so any number may live in one process. */
typedef struct fu_sim fu_sim;

/* Prepares a run of sc (as fu_sim_run does) at t = 0 in its initial state;
 * no row is written yet. sink->row may be NULL: then no rows at all (nor
 * [output] events' rows), and [solver] max_steps bounds the solver steps of
 * one fu_sim_advance instead of those between two rows. Returns NULL with
 * err set (FU_ERR_SOLVER or FU_ERR_NOMEM) on failure. */
fu_sim *fu_sim_open(const fu_scenario *sc, const fu_sim_sink *sink,
                    fu_error *err);

/* Integrates from the time reached to t (nothing when t is not later):
 * the rows at t = 0 first on the first call, rows and events to the sink,
 * input pieces, sampling instants and mode switches handled as by
 * fu_sim_run. A stop at t is not an input piece's end or a sample: those
 * falling exactly at t are taken at the start of the next call. After a
 * failure (its status, err set) every call but fu_sim_restart and
 * fu_sim_close is refused. */
fu_sim_status fu_sim_advance(fu_sim *s, double t, fu_error *err);

/* Only for a driver whose scenario's input is FU_INPUT_CONSTANT with no
 * delay (a session's). fu_sim_hold: from the time reached on the input is
 * u: when u differs from the value held, a jump there, handled as at a
 * held table's stamp (modes decided afresh, which may be events, the
 * saturation afresh, a restart); an equal value changes nothing. Returns
 * 0, or -1 with err set. fu_sim_restart: back to t = 0 at state y with
 * input u, as a run starts (modes by fu_friction_initial_modes, no
 * events); counters and the chattering bound start afresh; it also revives
 * a driver after a failure. */
int fu_sim_hold(fu_sim *s, double u, fu_error *err);
int fu_sim_restart(fu_sim *s, const double y[4], double u, fu_error *err);

/* The time reached. */
double fu_sim_time(const fu_sim *s);

/* The sample at the time reached, every field computed (the friction
 * torques and the pendulum's mode whatever the columns; work_f and work_u
 * only when a column selects them, else 0). */
void fu_sim_sample(const fu_sim *s, fu_sample *out);

/* The friction modes of both joints now. */
void fu_sim_modes(const fu_sim *s, fu_mode *arm, fu_mode *pend);

/* Inside the sink's event callback: the joint the switch reported is of,
 * 0 the arm (also the controller's switches), 1 the pendulum. */
int fu_sim_event_joint(const fu_sim *s);

/* The counters so far (since fu_sim_open or the last fu_sim_restart). */
void fu_sim_get_stats(const fu_sim *s, fu_sim_stats *stats);

/* Frees s (NULL: nothing); stats (may be NULL) gets the final counters. */
void fu_sim_close(fu_sim *s, fu_sim_stats *stats);

#endif
