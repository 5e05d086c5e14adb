/* Output-error refinement of an identification (identify --refine; README,
 * "Identification").
 *
 * The equation-error fit (furuta/ident.h) minimises the residual of the
 * equations of motion at differentiated samples; its accelerations are
 * filtered noise, so it is not the estimate that best predicts the
 * trajectory. This one is: starting from the equation-error estimate, it
 * minimises over the same free parameters the sum of squares of
 *
 *   r = (theta_sim - theta, phi_sim - phi) at every sample of every
 *       recording from replay's first sample on,
 *
 * where the simulation is furuta/replay.h's open loop: from the measured
 * state (the local fits of identify's step 1 at `cutoff`), with the
 * recording's input held from sample to sample, `delay` late, through the
 * library's own simulator. phi's residual is left out for recordings
 * without phi and with the pendulum's equation alone. theta_offset, free
 * or fixed, is added to the recorded theta first (the true theta).
 *
 * Method: Levenberg-Marquardt (Marquardt 1963; More, "The Levenberg-
 * Marquardt algorithm: implementation and theory", 1978) on columns scaled
 * to unit norm, each step the least-squares solution of
 * [J D^-1; sqrt(lambda) I] x = [-r; 0] by Householder QR (furuta/lsq.h),
 * dp = D^-1 x. J by central differences of simulations, step
 * FU_OE_FD_STEP times the parameter's scale (|p|, else its equation-error
 * standard error); forward differences for a friction parameter within a
 * step of 0. Friction parameters stay >= 0 (a step crossing 0 stops at 0;
 * one held at 0 whose gradient points below 0 is left out of that step);
 * a trial point that is no model (alpha beta <= gamma^2, say) or whose
 * simulation fails counts as no decrease. Converged when an accepted step
 * moves every parameter by at most xtol times max(|p|, its standard
 * error), or when no step decreases the sum any more and the undamped
 * step is below FU_OE_STALL of every standard error (a move the data
 * cannot tell from none), or the RMS error is below FU_OE_FLOOR (the
 * simulation's own error is reached). Standard errors: sqrt(s^2 diag((J^T J)^-1)),
 * s^2 = |r|^2 / (m - free); the residuals of a model error are correlated
 * in time, so these are lower bounds on the real uncertainty.
 *
 * The simulated model: the lumped set alpha, beta, beta_s, gamma, delta;
 * Coulomb + viscous friction on the arm (tau_c, tau_v) and on the pendulum
 * joint (tau_c_theta, b_theta); the motor of the options for volts; rtol
 * 1e-12, atol 1e-14 (a hundred times below the scenario defaults, so that
 * the difference quotients see the parameters, not the solver's error). With the pendulum's equation
 * alone the arm is locked: gamma = 0 and the arm at rest, so that alpha
 * (then set to beta) does not matter. */
#ifndef FURUTA_IDENT_OE_H
#define FURUTA_IDENT_OE_H

#include <stddef.h>

#include "furuta/error.h"
#include "furuta/ident.h"

/* Relative finite-difference step; the stall test's fraction of a
 * standard error. */
#define FU_OE_FD_STEP 1e-4
#define FU_OE_STALL 0.1

/* An RMS error [rad] at a simulation's accuracy (that of a recording
 * simulated at the scenario default rtol 1e-10, over seconds to minutes of
 * motion): a model that reproduces the recording. */
#define FU_OE_FLOOR 1e-8

typedef struct fu_oe_options {
    int max_iter;       /* > 0: Jacobians evaluated at most (default 50) */
    double xtol;        /* > 0: see above (default 1e-8) */
} fu_oe_options;

void fu_oe_default_options(fu_oe_options *o);

typedef struct fu_oe_result {
    double p[FU_IDENT_NPAR];      /* the refined values (others: start's) */
    double se[FU_IDENT_NPAR];     /* standard errors (0 unless free) */
    int nfree;
    int free_index[FU_IDENT_NPAR];
    int iterations;               /* Jacobians evaluated */
    int evaluations;              /* simulations of all recordings */
    int converged;                /* 1: the step test, 2: the stall test */
    size_t m;                     /* residuals */
    double rms_before, rms_after;          /* of all residuals [rad] */
    size_t nfiles;
    double theta_before[FU_IDENT_MAX_FILES], theta_after[FU_IDENT_MAX_FILES];
                                           /* per recording, theta [rad] */
    double tp_before[FU_IDENT_MAX_FILES], tp_after[FU_IDENT_MAX_FILES];
                                           /* largest turning-point error
                                              of theta (replay.h) [rad] */
    double cond;                  /* of the scaled Jacobian */
} fu_oe_result;

/* Refines the free parameters of start (the equation-error fit of d[0..nd-1]
 * with options o, fu_ident_run_many) with refinement options ro.
 * FU_IDENT_OK: r holds the refined values. FU_IDENT_BAD_OPTIONS: nothing
 * to refine (no free parameter), or a recording the model cannot simulate
 * (phi moving with the pendulum's equation alone). FU_IDENT_NOT_IDENTIFIED:
 * the start cannot be simulated, the Jacobian is singular, or no
 * convergence within max_iter (r then holds the last values). err says
 * why. FU_IDENT_NOMEM. */
fu_ident_status fu_oe_refine(const fu_ident_data *d, size_t nd,
                             const fu_ident_options *o,
                             const fu_ident_result *start,
                             const fu_oe_options *ro, fu_oe_result *r,
                             fu_error *err);

#endif
