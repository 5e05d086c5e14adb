/* Replay: a model (a scenario) against a recording of the real rig.
 *
 * The recording's measured input (tau_u, or the voltage u when the
 * scenario has a [motor]) is applied as a zero-order hold: each value from
 * its time stamp to the next, as the rig's DAC applied it, `delay` seconds
 * late (an actuator's latency). The simulation starts from the measured state:
 * the angles and their rates from the same local polynomial fit identify
 * uses (furuta/ident.h, step 1, with `cutoff`), at the first sample where
 * that fit is not cut by the start of the data. Three measures of how well
 * the model predicts the rig against the recorded angles:
 *
 *  - open loop: one simulation over the whole recording, compared at every
 *    sample from the start on;
 *  - k-step-ahead with horizon H: a fresh simulation from the measured
 *    state at samples H apart (the first at the start), each compared at
 *    its last sample within H of its start (the prediction error at H);
 *  - turning points of theta (its local extrema) in the open loop against
 *    the recorded ones: how well the model keeps a swing's amplitude and
 *    phase. A turning point is the extreme value of a swing that then
 *    reverses by more than a band b (hysteresis: 2 quantisation steps for
 *    quantised angles, else FU_REPLAY_TP_BAND rad), the same rule on both
 *    trajectories; the time of a plateau of equal samples is its middle.
 *    The k-th measured maximum (minimum) pairs with the k-th simulated
 *    one; a turning point of either without a partner (one trajectory
 *    still swinging when the other has stopped) pairs with the other
 *    trajectory's value at its own time. Its error is the difference of
 *    the two values.
 *
 * The scenario supplies the model, friction, motor and solver tolerances;
 * its [initial] state, its [input] and its [output] are not used. */
#ifndef FURUTA_REPLAY_H
#define FURUTA_REPLAY_H

#include <stddef.h>

#include "furuta/error.h"
#include "furuta/ident.h"
#include "furuta/scenario.h"

#define FU_REPLAY_MAX_HORIZONS 16

/* Values per simulated sample in fu_replay_result.sim. */
#define FU_REPLAY_COLS 7

/* The turning points' band for angles that are not quantised [rad]. */
#define FU_REPLAY_TP_BAND 1e-3

typedef struct fu_replay_options {
    double cutoff;            /* [Hz] of the rate estimates (as identify) */
    double delay;             /* [s] >= 0: the input acts this much after
                                 its time stamp */
    double trim_start;        /* [s] >= 0: dropped from the start (as if */
    double trim_end;          /*   the recording began/ended there) */
    int nhorizons;
    double horizon[FU_REPLAY_MAX_HORIZONS];   /* [s] > 0 */
} fu_replay_options;

/* Defaults: cutoff as fu_ident_default_options, no delay, no horizons. */
void fu_replay_default_options(fu_replay_options *o);

/* Errors of the simulated phi and theta against the recorded ones over n
 * comparisons [rad]. */
typedef struct fu_replay_err {
    size_t n;
    double ss_phi, ss_theta;      /* sums of squares */
    double max_phi, max_theta;    /* largest magnitudes */
} fu_replay_err;

/* Adds b's comparisons to a's (pooling recordings). */
void fu_replay_err_add(fu_replay_err *a, const fu_replay_err *b);

/* sqrt(ss / n) (NaN when n = 0). */
double fu_replay_rms(double ss, size_t n);

typedef struct fu_replay_result {
    size_t first;             /* index (in the whole recording) of the sample
                                 the simulation starts at */
    double y0[4];             /* the measured state there */
    fu_replay_err open;
    fu_replay_err horizon[FU_REPLAY_MAX_HORIZONS];
    /* turning points of theta: the measured ones in time order, then the
     * simulated ones without a partner; tp[4k .. 4k+3] = t_meas,
     * theta_meas, t_sim, theta_sim (an unpaired one has both times equal);
     * owned */
    size_t ntp;
    double *tp;
    double tp_band;           /* the band b used [rad] */
    double tp_max, tp_ss;     /* largest |theta_sim - theta_meas| over the
                                 ntp turning points, the sum of squares */
    size_t n;                 /* samples simulated: first .. first + n - 1 */
    double *sim;              /* the open-loop simulation at those samples:
                                 sim[7k .. 7k+6] = t, phi, phidot, theta,
                                 thetadot, u, tau_u (u: the actuator signal,
                                 volts with a motor); owned
                                 (fu_replay_result_free) */
} fu_replay_result;

/* Replays the recording d (its `tau` column is the input: volts when sc
 * has a [motor], else the torque tau_u; NULL: no input) through the scenario sc with
 * options o. Returns 0 with r filled; otherwise -1 with err set (code
 * FU_ERR_INPUT: too few samples for the rate estimates, after trimming;
 * FU_ERR_SOLVER: a simulation failed, the message says which run and
 * why; FU_ERR_NOMEM) and r holding nothing to free. */
int fu_replay_run(const fu_scenario *sc, const fu_ident_data *d,
                  const fu_replay_options *o, fu_replay_result *r,
                  fu_error *err);

void fu_replay_result_free(fu_replay_result *r);

#endif
