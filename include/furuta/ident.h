/* Parameter identification from measured trajectories (report section 10,
 * eqs. 44-46; ../shared/MODEL.md, "Parameter identification").
 *
 * With Coulomb + viscous friction (42) and tau_theta = 0 the equations of
 * motion (18) are linear in p = (alpha, beta, gamma, delta, tau_c, tau_v):
 *
 *   row 1 (arm):      phiddot alpha + (s^2 phiddot + 2 c s phidot thetadot) beta
 *                     + (c thetaddot - s thetadot^2) gamma
 *                     + sgn(phidot) tau_c + phidot tau_v = tau_u
 *   row 2 (pendulum): (thetaddot - c s phidot^2) beta + c phiddot gamma
 *                     - s delta = 0
 *
 * The method, step by step (README, "Identification"; the reasons are in
 * ident.c):
 *
 * 1. Differentiation. phi, theta (and tau_u, so that y sees the same
 *    filter) are smoothed at every sample by a local polynomial fit: degree
 *    6, biweight kernel (1 - u^2)^2 on |t_j - t_i| < W, evaluated with its
 *    first and second derivative at t_i: a Savitzky-Golay filter that needs
 *    no uniform sampling, since every fit uses the actual time stamps. The
 *    half-width is W = FU_IDENT_DIFF_NU / cutoff, so that the value
 *    filter's gain is 1/sqrt(2) at `cutoff` (for dense uniform samples).
 *    Below 0.3 cutoff the first and second derivatives are exact to 0.2 %,
 *    below 0.2 cutoff to 2e-4. Samples whose window is cut by the ends of
 *    the data, or holds fewer than FU_IDENT_MIN_SIDE samples on either
 *    side, get no estimate.
 * 2. Exclusion. A sample is slow when |phidot| < min_speed or phidot
 *    changes sign between it and the next. Row 1 is used only at samples
 *    with no slow sample within W: sgn(phidot) is undefined at rest, a stuck
 *    arm's friction is the constraint torque, not tau_c sgn(phidot), and at
 *    every stop or reversal phiddot jumps (the friction changes sign), which
 *    biases every fit whose window holds the jump. Row 2 holds at rest too
 *    (the pendulum swings on a stuck arm), so it is dropped only within W of
 *    the edges of slow stretches (slow samples with a moving sample within
 *    W), where the jumps are.
 * 3. The same filter on every column and on y. The differentiated noise
 *    grows with frequency (like f^2 in phiddot), and noise in the regressor
 *    biases least squares towards 0 (errors in variables). So each of the
 *    12 regressor entries and y of a row are averaged over that row's
 *    usable samples within W2 = FU_IDENT_AVG_NU / eq_cutoff (biweight
 *    weights; gain 1/sqrt(2) at eq_cutoff, by default cutoff / 5), and the
 *    equations are taken FU_IDENT_SPACING / eq_cutoff seconds apart, the
 *    rate at which the filtered equations carry new information ("parallel
 *    filtering and decimation", the practice in robot identification). A
 *    weighted sum of valid equations is a valid equation: this low-pass,
 *    unlike the one in step 1, biases nothing however narrow it is, and at
 *    cutoff / 5 it cuts the differentiated noise's standard deviation 20
 *    times. The decimation leaves the residuals nearly uncorrelated, as the
 *    standard errors assume.
 * 4. Least squares. Row 2 is multiplied by weight_theta; the columns are
 *    scaled to unit norm and the problem solved by Householder QR
 *    (furuta/lsq.h). Standard errors: sqrt(s^2 diag((R^T R)^-1)) with the
 *    residual variance s^2 = |r|^2 / (m - 6), mapped back through the
 *    scaling; the condition number is that of the scaled matrix, from the
 *    singular values of R (one-sided Jacobi), so it says how well the data
 *    separate the parameters, whatever their units.
 *    Errors in variables: noise in the columns biases least squares, to
 *    first order by -(A^T A)^-1 N p, N the noise's sum of squares. N is
 *    measured, not modelled: steps 1-3 are repeated with the fits of the
 *    even-indexed and of the odd-indexed samples alone, whose noises are
 *    independent (for noise uncorrelated from sample to sample) and twice
 *    the full fit's in variance, so that their difference d has
 *    E[d d^T] = 4 N. The bias is reported, warned about beyond 1 % and
 *    refused beyond 10 %. */
#ifndef FURUTA_IDENT_H
#define FURUTA_IDENT_H

#include <stddef.h>
#include <stdio.h>

#include "furuta/error.h"

/* alpha, beta, gamma, delta, tau_c, tau_v */
#define FU_IDENT_NPAR 6

/* Fewer data rows than this are an error when reading. */
#define FU_IDENT_MIN_ROWS 20

/* Angles beyond this [rad] are refused as no measurement. */
#define FU_IDENT_MAX_ANGLE 1e9

/* Half-widths and spacing times the cutoff (see above): the -3 dB points,
 * in cycles per half-width, of the degree-6 biweight value filter and of
 * the biweight average, computed for dense uniform samples; the equations
 * come at twice eq_cutoff. */
#define FU_IDENT_DIFF_NU 1.3735
#define FU_IDENT_AVG_NU 0.344
#define FU_IDENT_SPACING 0.5

/* The default eq_cutoff is cutoff / FU_IDENT_EQ_RATIO. */
#define FU_IDENT_EQ_RATIO 5.0

/* Each window must hold at least this many samples on each side. */
#define FU_IDENT_MIN_SIDE 5

/* A parameter whose relative standard error exceeds FU_IDENT_WEAK_RSE is
 * reported as poorly determined, one whose noise bias (step 4) exceeds
 * FU_IDENT_BIAS_WARN of it as biased, and beyond FU_IDENT_BIAS_FAIL the
 * estimates are refused; a scaled singular value below FU_IDENT_RANK_TOL
 * times the largest means the data do not determine some combination at
 * all; a condition number above FU_IDENT_ILL_COND is reported. */
#define FU_IDENT_WEAK_RSE 0.1
#define FU_IDENT_BIAS_WARN 0.01
#define FU_IDENT_BIAS_FAIL 0.1
#define FU_IDENT_RANK_TOL 1e-8
#define FU_IDENT_ILL_COND 1e5

/* The measured trajectory: n rows of time stamps (strictly increasing),
 * the angles [rad] and the driving torque [N m]. */
typedef struct fu_ident_data {
    size_t n;
    double *t, *phi, *theta, *tau;
    int header_line;        /* for messages */
    long unwrapped;         /* 2 pi jumps removed from phi and theta */
} fu_ident_data;

/* Reads a CSV with a header line naming the columns; t, phi, theta and
 * tau_u are required (matched by name, in any order; other columns are
 * ignored, and so are their values). Blank lines and lines starting with
 * '#' are skipped; every row has as many fields as the header. Numbers are
 * strict (fu_ini_parse_real: no nan, inf, hex, empty); t increases
 * strictly; at least FU_IDENT_MIN_ROWS rows. Jumps of phi or theta by more
 * than pi between consecutive rows are taken as wraps (angles logged modulo
 * 2 pi) and removed. Errors "name:LINE: message" in err; on failure *d
 * holds nothing to free. */
int fu_ident_read(FILE *in, const char *name, fu_ident_data *d,
                  fu_error *err);

/* fu_ident_read of the file at path ("-": standard input, "<stdin>" in
 * messages). */
int fu_ident_load(const char *path, fu_ident_data *d, fu_error *err);

void fu_ident_data_free(fu_ident_data *d);

typedef struct fu_ident_options {
    double cutoff;          /* [Hz] > 0: of the differentiation (step 1) */
    double eq_cutoff;       /* [Hz] > 0, <= cutoff: of the filter on the
                               equations (step 3) */
    double trim_start;      /* [s] >= 0: dropped from the start */
    double trim_end;        /* [s] >= 0: dropped from the end */
    double weight_theta;    /* > 0: weight of row 2 */
    double min_speed;       /* [rad/s] > 0 */
} fu_ident_options;

/* cutoff 15 Hz, eq_cutoff 3 Hz, no trimming, weight 1, min_speed
 * 0.05 rad/s. */
void fu_ident_default_options(fu_ident_options *o);

typedef enum fu_ident_status {
    FU_IDENT_OK = 0,
    FU_IDENT_NOMEM,         /* out of memory */
    FU_IDENT_BAD_OPTIONS,   /* options that do not fit the data (a trim
                               leaving too little, a cutoff above what the
                               sampling resolves) */
    FU_IDENT_NOT_IDENTIFIED /* the data do not determine the parameters, or
                               the estimates are not a pendulum */
} fu_ident_status;

#define FU_IDENT_MAX_WARNINGS 12
#define FU_IDENT_WARNING_MAX 512

typedef struct fu_ident_result {
    double p[FU_IDENT_NPAR];     /* the estimates */
    double se[FU_IDENT_NPAR];    /* their standard errors */
    double raw[FU_IDENT_NPAR];   /* before a negative tau_c/tau_v within
                                    3 standard errors of 0 was set to 0 */
    double sv[FU_IDENT_NPAR];    /* singular values, scaled columns */
    double bias[FU_IDENT_NPAR];  /* the estimates' expected error from the
                                    noise in the regressor (step 4) */
    double cond;                 /* sv[0] / sv[5] (INFINITY if singular) */
    double rms;                  /* weighted residual RMS */
    double rms_arm, rms_pendulum;   /* per row, unweighted [N m] */
    double window, avg_window, spacing;   /* W, W2 [s], equation spacing */
    double weight_theta;         /* the weight row 2 had */
    double t_first, t_last;      /* the data used, after trimming */
    size_t rows;                 /* rows after trimming */
    size_t estimated;            /* rows with derivative estimates */
    size_t usable_arm, usable_pendulum;   /* rows usable per row of (44) */
    size_t eq_arm, eq_pendulum;  /* equations in the least squares */
    size_t slow;                 /* slow samples (of `estimated`) */
    int nwarnings;
    char warnings[FU_IDENT_MAX_WARNINGS][FU_IDENT_WARNING_MAX];
} fu_ident_result;

/* Identifies p from d with options o. FU_IDENT_OK: r holds the estimates
 * and diagnostics; warnings (poorly determined parameters, an
 * ill-conditioned regressor, a negative friction estimate set to 0) are in
 * r->warnings. Otherwise err says why (without a file name: the caller
 * prefixes it) and r holds what was computed up to the failure. */
fu_ident_status fu_ident_run(const fu_ident_data *d,
                             const fu_ident_options *o, fu_ident_result *r,
                             fu_error *err);

/* Step 1 on its own: the local polynomial fit (degree 6, biweight kernel of
 * half-width w) of x at every t[i]; value, first and second derivative in
 * v0, v1, v2 (any may be NULL), ok[i] = 1 where the window lies inside
 * [t[0], t[n-1]] and holds FU_IDENT_MIN_SIDE samples on each side, else 0
 * (the outputs there are 0). Returns 0, or -1 when out of memory. */
int fu_ident_smooth(size_t n, const double *t, const double *x, double w,
                    double *v0, double *v1, double *v2, unsigned char *ok);

/* Row `row` (1: the arm, 2: the pendulum) of eq. (44) at one sample, as
 * written at the top of this header: the coefficients a[0..5] of
 * p = (alpha, beta, gamma, delta, tau_c, tau_v) and the row's left-hand
 * side *y (tau_u for row 1, 0 for row 2), from the sample's phidot,
 * phiddot, theta, thetadot, thetaddot and tau_u. sgn stands for
 * sgn(phidot) in row 1 (fu_ident_run passes +1 or -1 from the fit of all
 * samples; row 1 is never used at rest). Pure arithmetic, no checks. */
void fu_ident_regressor(int row, double phidot, double phiddot, double theta,
                        double thetadot, double thetaddot, double sgn,
                        double tau_u, double a[FU_IDENT_NPAR], double *y);

/* "alpha", "beta", "gamma", "delta", "tau_c", "tau_v". */
const char *fu_ident_param_name(int k);

#endif
