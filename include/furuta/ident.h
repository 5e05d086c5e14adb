/* Parameter identification from measured trajectories (report section 10,
 * eqs. 44-46; ../shared/MODEL.md, "Parameter identification"; README,
 * "Identification").
 *
 * The general rigid-body model (issue 13: D11 = alpha + beta_s sin^2 theta,
 * D12 = gamma cos theta, D22 = beta, potential delta cos theta), Coulomb +
 * viscous friction on both joints (eq. 42 on each) and the driving torque
 * tau_u on the arm. From T = 1/2 qdot^T D qdot and Lagrange's equations:
 *
 *   d/dt dT/dphidot = (alpha + beta_s s^2) phiddot + 2 beta_s c s phidot
 *                     thetadot + gamma c thetaddot - gamma s thetadot^2
 *   d/dt dT/dthetadot - dL/dtheta = beta thetaddot + gamma c phiddot
 *                     - beta_s c s phidot^2 - delta s
 *
 * so the equations are linear in p = (alpha, beta, beta_s, gamma, delta,
 * tau_c, tau_v, tau_c_theta, b_theta):
 *
 *   row 1 (arm):      phiddot alpha + (s^2 phiddot + 2 c s phidot thetadot)
 *                     beta_s + (c thetaddot - s thetadot^2) gamma
 *                     + sgn(phidot) tau_c + phidot tau_v = tau_u
 *   row 2 (pendulum): thetaddot beta - c s phidot^2 beta_s + c phiddot gamma
 *                     - s delta + sgn(thetadot) tau_c_theta
 *                     + thetadot b_theta = 0
 *
 * Gäfvert's model (24) is beta_s = beta: the default ties the two (their
 * columns are added). With a DC motor the recording gives the voltage u
 * and tau_u = k_t (u - k_m phidot) / R_m: row 1 then reads
 * ... + (k_t k_m / R_m) phidot = (k_t / R_m) u, a column whose coefficient
 * is known.
 *
 * The method, step by step (README, "Identification"; the reasons are in
 * ident.c):
 *
 * 0. Each recording is treated on its own, at its own sampling rate (the
 *    cutoffs are in Hz, so the filters are the same in time whatever the
 *    rate). A step in phi or theta far from what its neighbours predict
 *    (a lost sample, an encoder glitch) splits the recording there: no fit
 *    spans it.
 * 1. Differentiation. phi, theta (and the input, so that y sees the same
 *    filter) are smoothed at every sample by a local polynomial fit: degree
 *    6, biweight kernel (1 - u^2)^2 on |t_j - t_i| < W, evaluated with its
 *    first and second derivative at t_i: a Savitzky-Golay filter that needs
 *    no uniform sampling, since every fit uses the actual time stamps. The
 *    half-width is W = FU_IDENT_DIFF_NU / cutoff, so that the value
 *    filter's gain is 1/sqrt(2) at `cutoff` (for dense uniform samples).
 *    Below 0.3 cutoff the first and second derivatives are exact to 0.2 %,
 *    below 0.2 cutoff to 2e-4. Samples whose window is cut by the ends of
 *    the data, or holds fewer than FU_IDENT_MIN_SIDE samples on either
 *    side, get no estimate. An input delay d is applied first: the input
 *    acting at t is the logged one at t - d (linear interpolation).
 * 2. Exclusion. A sample is slow when |phidot| < min_speed or phidot
 *    changes sign between it and the next. Row 1 is used only at samples
 *    with no slow sample within W: sgn(phidot) is undefined at rest, a stuck
 *    arm's friction is the constraint torque, not tau_c sgn(phidot), and at
 *    every stop or reversal phiddot jumps (the friction changes sign), which
 *    biases every fit whose window holds the jump. Row 2 is dropped within
 *    W of the edges of the arm's slow stretches (slow samples with a moving
 *    sample within W), where phiddot jumps; when the pendulum joint has
 *    friction in the model, also within W of the pendulum's own slow
 *    samples (the same test on thetadot).
 * 3. The same filter on every column and on y. The differentiated noise
 *    grows with frequency (like f^2 in phiddot), and noise in the regressor
 *    biases least squares towards 0 (errors in variables). So each
 *    regressor entry and y of a row are averaged over that row's usable
 *    samples within W2 = FU_IDENT_AVG_NU / eq_cutoff (biweight weights;
 *    gain 1/sqrt(2) at eq_cutoff, by default cutoff / 5), and the
 *    equations are taken FU_IDENT_SPACING / eq_cutoff seconds apart
 *    ("parallel filtering and decimation", the practice in robot
 *    identification). A weighted sum of valid equations is a valid
 *    equation: this low-pass biases nothing however narrow it is.
 * 4. Least squares on the free parameters: the columns of fixed ones (and
 *    the motor's back-EMF) times their values move to y. Row 2 is
 *    multiplied by weight_theta; the columns are scaled to unit norm and
 *    the problem solved by Householder QR (furuta/lsq.h). Standard errors:
 *    kernel (HAC) estimates robust to residuals correlated between
 *    neighbouring equations and to uneven noise, the largest of those
 *    from the residuals and from the two noise estimates below (ident.c,
 *    robust_variance); the
 *    condition number is that of the scaled matrix.
 *    Errors in variables: noise in the columns biases least squares, to
 *    first order by -(A^T A)^-1 N P, N the noise's cross sums of squares
 *    between the free columns and all columns (y included, with
 *    coefficient -1 in P). N is measured, not modelled: steps 1-3 are
 *    repeated with the fits of the even-indexed and of the odd-indexed
 *    samples alone, whose noises are independent (for noise uncorrelated
 *    from sample to sample: quantisation, vibration, timing jitter) and
 *    twice the full fit's in variance, so that their difference d has
 *    E[d d^T] = 4 N. The same d gives the residual that the noise explains,
 *    row by row. The bias is subtracted from the estimates (corrected
 *    least squares) and reported; it is warned about when it exceeds
 *    both FU_IDENT_BIAS_WARN of the estimate and one standard error, and
 *    refused when it exceeds both FU_IDENT_BIAS_FAIL of it and 3 standard
 *    errors (so the test works for a parameter that is truly 0). */
#ifndef FURUTA_IDENT_H
#define FURUTA_IDENT_H

#include <stddef.h>
#include <stdio.h>

#include "furuta/error.h"

/* The parameters, in this order (fu_ident_param_name gives the scenario
 * key names). theta_offset [rad] is no model parameter but the logs' error:
 * the true theta is the logged one plus theta_offset (an encoder zeroed a
 * count or two off the hanging rest). Fixed, it shifts theta exactly;
 * fitted, row 2 gains its first-order term -delta theta_offset cos(theta)
 * (a column -c whose coefficient delta theta_offset is divided by delta
 * afterwards). */
enum {
    FU_IDENT_ALPHA, FU_IDENT_BETA, FU_IDENT_BETA_S, FU_IDENT_GAMMA,
    FU_IDENT_DELTA, FU_IDENT_TAU_C, FU_IDENT_TAU_V, FU_IDENT_TAU_C_THETA,
    FU_IDENT_B_THETA, FU_IDENT_THETA_OFFSET, FU_IDENT_NPAR
};

/* Fewer data rows than this are an error when reading. */
#define FU_IDENT_MIN_ROWS 20

/* Angles beyond this [rad] are refused as no measurement. */
#define FU_IDENT_MAX_ANGLE 1e9

/* Recordings per run. */
#define FU_IDENT_MAX_FILES 32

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
 * reported as poorly determined; noise bias: see step 4; a scaled singular
 * value below FU_IDENT_RANK_TOL times the largest means the data do not
 * determine some combination at all; a condition number above
 * FU_IDENT_ILL_COND is reported. */
#define FU_IDENT_WEAK_RSE 0.1
#define FU_IDENT_BIAS_WARN 0.01
#define FU_IDENT_BIAS_FAIL 0.1
#define FU_IDENT_RANK_TOL 1e-8
#define FU_IDENT_ILL_COND 1e5

/* A row's residual RMS above FU_IDENT_RESIDUAL_RATIO times what the noise
 * explains, and above FU_IDENT_RESIDUAL_FLOOR of the row's largest term,
 * is warned about (a term missing from the model). */
#define FU_IDENT_RESIDUAL_RATIO 5.0
#define FU_IDENT_RESIDUAL_FLOOR 1e-2

/* The velocities' unresolved content (fits at twice the cutoff against
 * those at it, less noise) above this fraction of their RMS is warned
 * about. */
#define FU_IDENT_CONTENT_WARN 0.05

/* A step of an angle that differs from the mean of its neighbours' steps
 * by more than FU_IDENT_JUMP_COUNTS encoder counts (or FU_IDENT_JUMP_RAD
 * when the angle is not quantised) and FU_IDENT_JUMP_SPREAD times their
 * typical difference is a lost sample or a glitch. */
#define FU_IDENT_JUMP_COUNTS 8.0
#define FU_IDENT_JUMP_RAD 0.02
#define FU_IDENT_JUMP_SPREAD 20.0

/* The input column. */
typedef enum fu_ident_input {
    FU_IDENT_IN_TAU = 0,    /* tau_u [N m] */
    FU_IDENT_IN_VOLTS,      /* u [V]: the motor's voltage */
    FU_IDENT_IN_NONE        /* none (row 2 alone) */
} fu_ident_input;

/* The measured trajectory: n rows of time stamps (strictly increasing),
 * the angles [rad] and the input (tau_u [N m] or u [V], see `input`). */
typedef struct fu_ident_data {
    size_t n;
    double *t, *phi, *theta, *tau;
    int header_line;        /* for messages */
    long unwrapped;         /* 2 pi jumps removed from phi and theta */
    fu_ident_input input;   /* what `tau` holds (NULL for NONE) */
    int no_phi;             /* 1: no phi column (the arm locked: phi = 0) */
    int *line;              /* source line of each row, or NULL */
    double step;            /* the angles' quantisation step [rad] found
                               in the data, 0 if none */
    int looks_degrees;      /* 1: theta's steps are 360 / 2^k: degrees */
    const char *name;       /* for messages (not owned), or NULL */
} fu_ident_data;

/* How to read a recording. */
typedef struct fu_ident_read_options {
    int need_phi;           /* 0: a missing phi column reads as 0 */
    int need_input;         /* 0: no input column needed (row 2 alone) */
    int volts;              /* 1: read u (volts) rather than tau_u */
    double rate;            /* > 0: the file has no t: t = k / rate */
    int degrees;            /* 1: phi and theta are in degrees */
    int theta_hanging;      /* 1: theta is 0 hanging: pi is added */
} fu_ident_read_options;

/* Everything needed, t present, radians, theta from upright. */
void fu_ident_default_read_options(fu_ident_read_options *ro);

/* Reads a CSV with a header line naming the columns; t, phi, theta and
 * tau_u (or u, see ro) are required (matched by name, in any order; other
 * columns are ignored, and so are their values: logged velocities are not
 * used). Blank lines and lines starting with '#' are skipped; every row
 * has as many fields as the header. Numbers are strict (fu_ini_parse_real:
 * no nan, inf, hex, empty); t increases strictly; at least
 * FU_IDENT_MIN_ROWS rows. Jumps of phi or theta by more than pi between
 * consecutive rows are taken as wraps (angles logged modulo 2 pi) and
 * removed. Errors "name:LINE: message" in err; on failure *d holds nothing
 * to free. ro NULL: the defaults. */
int fu_ident_read(FILE *in, const char *name, fu_ident_data *d,
                  fu_error *err);
int fu_ident_read_with(FILE *in, const char *name,
                       const fu_ident_read_options *ro, fu_ident_data *d,
                       fu_error *err);

/* fu_ident_read_with of the file at path ("-": standard input, "<stdin>"
 * in messages); fu_ident_load with the default read options. */
int fu_ident_load_with(const char *path, const fu_ident_read_options *ro,
                       fu_ident_data *d, fu_error *err);
int fu_ident_load(const char *path, fu_ident_data *d, fu_error *err);

void fu_ident_data_free(fu_ident_data *d);

/* What becomes of each parameter. */
typedef enum fu_ident_role {
    FU_IDENT_FREE = 0,      /* fitted */
    FU_IDENT_FIXED,         /* known: fixed[k] */
    FU_IDENT_TIED,          /* beta_s only: equal to beta */
    FU_IDENT_UNUSED         /* in no equation used (row 1's parameters
                               with row 2 alone; gamma without phi) */
} fu_ident_role;

typedef struct fu_ident_options {
    double cutoff;          /* [Hz] > 0: of the differentiation (step 1) */
    double eq_cutoff;       /* [Hz] > 0, <= cutoff: of the filter on the
                               equations (step 3) */
    double swing_cutoff;    /* [Hz] > 0: cutoff for the recordings without
                               phi (free swings, the arm locked); 0: cutoff */
    double swing_eq_cutoff; /* [Hz] > 0, <= swing_cutoff: their eq_cutoff
                               (used when swing_cutoff > 0) */
    double trim_start;      /* [s] >= 0: dropped from each file's start */
    double trim_end;        /* [s] >= 0: dropped from each file's end */
    double weight_theta;    /* > 0: weight of row 2 */
    double min_speed;       /* [rad/s] > 0 */
    fu_ident_role role[FU_IDENT_NPAR];
    double fixed[FU_IDENT_NPAR];
    int pendulum_only;      /* 1: row 2 alone */
    double R_m, k_t, k_m;   /* the motor (R_m > 0) for volts */
    double delay;           /* [s] >= 0: of the input */
    int delay_auto;         /* 1: estimated (minimum row-1 residual) */
    int input_hold;         /* 0: u held, tau_u linear; 1: held; 2:
                               linear between the rows */
} fu_ident_options;

/* cutoff 15 Hz, eq_cutoff 3 Hz, no trimming, weight 1, min_speed
 * 0.05 rad/s; alpha beta gamma delta tau_c tau_v free, beta_s tied to
 * beta, tau_c_theta = b_theta = theta_offset = 0 fixed; both rows; no
 * motor, no delay. */
void fu_ident_default_options(fu_ident_options *o);

typedef enum fu_ident_status {
    FU_IDENT_OK = 0,
    FU_IDENT_NOMEM,         /* out of memory */
    FU_IDENT_BAD_OPTIONS,   /* options that do not fit the data (a trim
                               leaving too little, a cutoff above what the
                               sampling resolves, volts without a motor) */
    FU_IDENT_NOT_IDENTIFIED /* the data do not determine the parameters, or
                               the estimates are not a pendulum */
} fu_ident_status;

#define FU_IDENT_MAX_WARNINGS 16
#define FU_IDENT_WARNING_MAX 512

/* Per recording. */
typedef struct fu_ident_file_result {
    double t_first, t_last;      /* the data used, after trimming */
    double h;                    /* median sample spacing [s] */
    size_t rows;                 /* rows after trimming */
    size_t segments;             /* pieces after splitting at jumps */
    size_t jumps;                /* jumps found (lost samples) */
    size_t estimated;            /* rows with derivative estimates */
    size_t slow;                 /* slow samples (of `estimated`) */
    size_t usable_arm, usable_pendulum;
    size_t eq_arm, eq_pendulum;  /* equations in the least squares */
    double rms_arm, rms_pendulum;      /* residual RMS [N m] */
    double noise_arm, noise_pendulum;  /* what the noise explains [N m] */
    double scale_arm, scale_pendulum;  /* RMS of the row's largest term */
    double content;              /* relative RMS of the velocities'
                                    content the cutoff does not resolve */
} fu_ident_file_result;

typedef struct fu_ident_result {
    double p[FU_IDENT_NPAR];     /* the estimates (fixed: their value) */
    double se[FU_IDENT_NPAR];    /* standard errors (0 unless free) */
    double raw[FU_IDENT_NPAR];   /* before a negative friction within 3
                                    standard errors of 0 was set to 0 */
    double bias[FU_IDENT_NPAR];  /* the estimates' expected error from the
                                    noise in the regressor (step 4) */
    fu_ident_role role[FU_IDENT_NPAR];
    int nfree;
    int free_index[FU_IDENT_NPAR];   /* the free parameters, in order */
    double sv[FU_IDENT_NPAR];    /* singular values (nfree), scaled */
    double cond;                 /* sv[0] / sv[nfree-1] (INFINITY if
                                    singular) */
    double rms;                  /* weighted residual RMS */
    double rms_arm, rms_pendulum;   /* per row, unweighted [N m] */
    double noise_arm, noise_pendulum;
    double window, avg_window, spacing;   /* W, W2 [s], equation spacing */
    double weight_theta;         /* the weight row 2 had */
    double delay;                /* the input delay used [s] */
    double t_first, t_last;      /* the first file's data used */
    size_t rows, estimated, usable_arm, usable_pendulum, slow;   /* sums */
    size_t eq_arm, eq_pendulum;  /* equations in the least squares */
    size_t nfiles;
    fu_ident_file_result file[FU_IDENT_MAX_FILES];
    int nwarnings;
    char warnings[FU_IDENT_MAX_WARNINGS][FU_IDENT_WARNING_MAX];
} fu_ident_result;

/* Identifies p from the nd recordings d[0..nd-1] (1 <= nd <=
 * FU_IDENT_MAX_FILES) with options o. FU_IDENT_OK: r holds the estimates
 * and diagnostics; warnings (poorly determined parameters, an
 * ill-conditioned regressor, a negative friction estimate set to 0, lost
 * samples, a residual the noise does not explain, motion the cutoff does
 * not resolve) are in r->warnings. Otherwise err says why (naming the
 * recording when it concerns one) and r holds what was computed up to the
 * failure. */
fu_ident_status fu_ident_run_many(const fu_ident_data *d, size_t nd,
                                  const fu_ident_options *o,
                                  fu_ident_result *r, fu_error *err);

/* fu_ident_run_many of one recording. */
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

/* Row `row` (1: the arm, 2: the pendulum) of the equations at the top of
 * this header at one sample, in the pointwise form: the coefficients
 * a[0..FU_IDENT_NPAR-1] (beta_s's column apart from beta's; theta_offset's
 * column -cos(theta) in row 2) and the row's left-hand side *y (tau_u for
 * row 1, 0 for row 2), from the sample's phidot, phiddot, theta, thetadot,
 * thetaddot, the friction signs sgn_phi = sgn(phidot), sgn_theta =
 * sgn(thetadot) and tau_u. fu_ident_run uses the equivalent
 * second-derivative form (step 1b); this one is the definition that tests
 * hold against eq. (18). Pure arithmetic, no checks. */
void fu_ident_regressor(int row, double phidot, double phiddot, double theta,
                        double thetadot, double thetaddot, double sgn_phi,
                        double sgn_theta, double tau_u,
                        double a[FU_IDENT_NPAR], double *y);

/* The scenario key of parameter k: "alpha", "beta", "beta_s", "gamma",
 * "delta", "tau_c", "tau_v", "tau_c_theta", "b_theta", "theta_offset"; "?"
 * out of range. */
const char *fu_ident_param_name(int k);

/* The parameter named `name`, or -1. */
int fu_ident_param_index(const char *name);

#endif
