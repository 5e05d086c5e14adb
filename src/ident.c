/* Parameter identification (see furuta/ident.h for the method).
 *
 * Why these choices:
 * - Local polynomial differentiation rather than a resampled Butterworth
 *   filter: every fit uses the real time stamps, so jittered or irregular
 *   sampling needs no interpolation, and derivatives come from the same fit
 *   as the smoothed value (zero phase: the window is symmetric).
 * - Degree 6 and the biweight kernel. At equal -3 dB cutoff the second
 *   derivative's error at 0.2 cutoff is 1.8e-3 for degree 4 and 1.1e-4 for
 *   degree 6, for 11 % more noise variance: the flat passband lets the
 *   cutoff sit lower, and the noise falls like cutoff^5. A swinging
 *   pendulum's motion is far from sinusoidal (its harmonics reach 5 times
 *   its frequency), and in tests with the Lund rig degree 4 needed a cutoff
 *   of 25 Hz where degree 6 needs 15. The biweight's sidelobes are a third
 *   of the rectangular (plain Savitzky-Golay) window's.
 * - Exclusion with a margin of one window: the arm's acceleration jumps at
 *   every stop, breakaway and reversal (the friction torque jumps by up to
 *   2 tau_c), and no smooth fit represents a jump: the estimates are biased
 *   wherever the window holds one. Excluding them costs data but no
 *   accuracy.
 * - The second filter and the decimation act on equations already built,
 *   with the same weights on every column and on y, over valid samples
 *   only: they never mix an excluded sample into a used one, and they bias
 *   nothing. Without them (eq_cutoff = cutoff) the noise of 2048-count
 *   encoders in the accelerations shrank the Lund rig's estimates by 2 to
 *   3 %; at cutoff / 5 by 0.25 to 0.45 %.
 * - The velocities inside row 2's integrals (products of velocities) from
 *   fits of a quarter of the half-width W (four times the cutoff; at
 *   least FU_IDENT_MIN_SIDE + 1 samples), of all samples, for every set:
 *   the product of two signals smoothed at the cutoff misses the product
 *   of their content near it, and with a switching input that made beta
 *   and delta 0.34 % low on exact recordings (0.05-0.1 % at twice the
 *   cutoff, 0.01 % at four times); their noise enters the products of two
 *   encoders' independent noises, and phidot^2 (5e-4 of it), and is far
 *   below the accelerations' in the columns, so the even/odd split may
 *   share them. The integrals use the cubic Hermite rule with these
 *   velocities as slopes, the Stieltjes sums their local error's
 *   correction: the trapezoid's error, (w h)^2 / 12 at frequency w, was
 *   0.03-0.09 % of beta_s and gamma at 250 Hz.
 * - The noise bias (step 4) subtracted: on the QUBE preset's 2048-count
 *   recordings it was -0.02 to -0.06 % on every inertia, 1 to 2 standard
 *   errors, and the even/odd estimate of it matched the true one (the
 *   recordings' noise against exact ones) within 10 %.
 * - Kernel (HAC) standard errors: on 2048-count recordings the textbook
 *   sqrt(s^2 diag((R^T R)^-1)) put the arm's inertias 4-5 standard
 *   errors off; over 13 simulated recordings the kernel estimate, the
 *   largest of residual, even/odd and dither noise, gives |z| up to 3.
 * - QR on unit-norm columns: the columns differ by orders of magnitude
 *   (sgn(phidot) ~ 1, phiddot ~ 10 rad/s^2); scaling makes the rank and
 *   condition tests meaningful and costs nothing in accuracy. */
#include "furuta/ident.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "furuta/linalg.h"
#include "furuta/lsq.h"
#include "furuta/model.h"

#include "names.h"

/* The local fits' polynomial degree (step 1); FU_IDENT_DIFF_NU belongs to
 * it. NCOEF <= FU_LINALG_MAX. */
#define DEGREE 6
#define NCOEF (DEGREE + 1)

/* The velocities inside the integrals of step 1b come from fits of this
 * fraction of the half-width W (four times the cutoff), or the least that
 * keeps FU_IDENT_MIN_SIDE samples a side. */
#define FU_IDENT_VEL_SHRINK 0.25

/* The kernel's reach in the standard errors (step 4), in units of the
 * reach 2 W + W2 of one equation's noise: equations further apart than
 * 2 (2 W + W2) share no sample. */
#define FU_IDENT_HAC_LAG 2.0

static const char *const param_names[FU_IDENT_NPAR] = {
    "alpha", "beta", "beta_s", "gamma", "delta", "tau_c", "tau_v",
    "tau_c_theta", "b_theta", "theta_offset",
};

static const fu_names params = FU_NAMES(param_names);

const char *fu_ident_param_name(int k)
{
    return fu_names_of(&params, k);
}

int fu_ident_param_index(const char *name)
{
    return fu_names_find(&params, name, strlen(name));
}

void fu_ident_default_options(fu_ident_options *o)
{
    memset(o, 0, sizeof *o);
    o->cutoff = 15.0;
    o->eq_cutoff = 3.0;
    o->trim_start = 0.0;
    o->trim_end = 0.0;
    o->weight_theta = 1.0;
    o->min_speed = 0.05;
    for (int k = 0; k < FU_IDENT_NPAR; k++)
        o->role[k] = FU_IDENT_FREE;
    o->role[FU_IDENT_BETA_S] = FU_IDENT_TIED;
    o->role[FU_IDENT_TAU_C_THETA] = FU_IDENT_FIXED;
    o->role[FU_IDENT_B_THETA] = FU_IDENT_FIXED;
    o->role[FU_IDENT_THETA_OFFSET] = FU_IDENT_FIXED;
}

void fu_ident_default_read_options(fu_ident_read_options *ro)
{
    memset(ro, 0, sizeof *ro);
    ro->need_phi = 1;
    ro->need_input = 1;
}

/* ---- step 1: local polynomial fits ------------------------------------- */

static double biweight(double u)
{
    const double a = 1.0 - u * u;
    return a > 0.0 ? a * a : 0.0;
}

/* Which samples a fit uses: all, or only those of even or odd index (two
 * fits with independent noise, for the noise estimate of step 4). */
enum { SET_ALL, SET_EVEN, SET_ODD, NSETS };

/* A fourth set of fits: all samples with uniform dither of +-step/2 added
 * (quantised angles only): the response to white noise at the
 * quantisation's level, which the even/odd split misses where the angle
 * moves less than a count per sample (both halves then see the same
 * staircase). */
#define SET_DITHER NSETS
#define NFITS (NSETS + 1)

/* The first index >= lo in the set, and the step between its members. */
static size_t set_first(int set, size_t lo)
{
    if (set == SET_ALL)
        return lo;
    return lo + ((lo % 2 == 0) != (set == SET_EVEN));
}

static size_t set_step(int set)
{
    return set == SET_ALL ? 1 : 2;
}

/* Members of the set in [a, b) (a <= b). */
static size_t set_count(int set, size_t a, size_t b)
{
    const size_t f = set_first(set, a);
    return f >= b ? 0 : (b - f - 1) / set_step(set) + 1;
}

/* The fit at t[i] of each signal xs[s] (s < nsig) over the set's samples in
 * lo..hi (|t[j] - t[i]| < w): coefficients c[s][0..2] of the value and the
 * first two derivatives. Centred on x[i], so that a large angle (an arm
 * that turned many times) loses no digits. Returns -1 when the moment
 * matrix is singular. */
static int fit_at(const double *t, const double *const *xs, int nsig,
                  int set, size_t i, size_t lo, size_t hi, double w,
                  double c[][3])
{
    double mom[2 * DEGREE + 1] = { 0 };
    double rhs[NCOEF * 3] = { 0 };   /* row-major NCOEF x nsig */
    for (size_t j = set_first(set, lo); j <= hi; j += set_step(set)) {
        const double u = (t[j] - t[i]) / w;
        const double k = biweight(u);
        double pw = k;
        for (int m = 0; m <= 2 * DEGREE; m++) {
            if (m < NCOEF)
                for (int s = 0; s < nsig; s++)
                    rhs[m * nsig + s] += pw * (xs[s][j] - xs[s][i]);
            mom[m] += pw;
            pw *= u;
        }
    }
    double a[NCOEF * NCOEF], sol[NCOEF * 3];
    for (int r = 0; r < NCOEF; r++)
        for (int q = 0; q < NCOEF; q++)
            a[r * NCOEF + q] = mom[r + q];
    if (fu_linalg_solve(NCOEF, nsig, a, rhs, sol) != 0)
        return -1;
    for (int s = 0; s < nsig; s++) {
        c[s][0] = xs[s][i] + sol[0 * nsig + s];
        c[s][1] = sol[1 * nsig + s] / w;
        c[s][2] = 2.0 * sol[2 * nsig + s] / (w * w);
    }
    return 0;
}

/* Fits nsig (<= 3) signals at every sample, from the samples of `set`;
 * out[s][d] (d = 0, 1, 2; any may be NULL) receive value and derivatives;
 * ok[i] is cleared where the fit fails (see fu_ident_smooth), else left. */
static void smooth_many(size_t n, const double *t, const double *const *xs,
                        int nsig, int set, double w, double *out[][3],
                        unsigned char *ok)
{
    size_t lo = 0, hi = 0;
    for (size_t i = 0; i < n; i++) {
        double c[3][3] = { { 0 } };
        while (t[i] - t[lo] >= w)
            lo++;
        while (hi + 1 < n && t[hi + 1] - t[i] < w)
            hi++;
        /* the window inside the data, and enough samples each side */
        ok[i] = ok[i] && t[i] - t[0] >= w && t[n - 1] - t[i] >= w
                && set_count(set, lo, i) >= FU_IDENT_MIN_SIDE
                && set_count(set, i + 1, hi + 1) >= FU_IDENT_MIN_SIDE
                && fit_at(t, xs, nsig, set, i, lo, hi, w, c) == 0;
        for (int s = 0; s < nsig; s++)
            for (int d = 0; d < 3; d++)
                if (out[s][d] != NULL)
                    out[s][d][i] = ok[i] ? c[s][d] : 0.0;
    }
}

int fu_ident_smooth(size_t n, const double *t, const double *x, double w,
                    double *v0, double *v1, double *v2, unsigned char *ok)
{
    const double *xs[1] = { x };
    double *out[1][3] = { { v0, v1, v2 } };
    if (n == 0)
        return 0;
    memset(ok, 1, n);
    smooth_many(n, t, xs, 1, SET_ALL, w, out, ok);
    return 0;
}

/* ---- step 2: which samples each row may use ---------------------------- */

/* For each i, the time distance from t[i] to the nearest j with mark[j]
 * (INFINITY when there is none). */
static void distance_to_marked(size_t n, const double *t,
                               const unsigned char *mark, double *dist)
{
    double last = -INFINITY;
    for (size_t i = 0; i < n; i++) {
        if (mark[i])
            last = t[i];
        dist[i] = t[i] - last;
    }
    double next = INFINITY;
    for (size_t i = n; i-- > 0;) {
        if (mark[i])
            next = t[i];
        dist[i] = fmin(dist[i], next - t[i]);
    }
}

/* ---- the run: recordings, segments, work arrays ------------------------- */

/* Columns of an equation: the parameters, the motor's back-EMF (known
 * coefficient k_t k_m / R_m) and y (coefficient -1): sum a_k P_k = 0. */
enum { COL_EMF = FU_IDENT_NPAR, COL_Y, NCOLX };

enum { S_PHI, S_PHID, S_PHIDD, S_TH, S_THD, S_THDD, NSERIES };

/* A stretch of one recording with no jump in it. */
typedef struct segment {
    int file;
    size_t first, n;              /* rows first .. first + n - 1 */
    double w, w2, spacing;        /* its recording's W, W2 and spacing */
    const double *t;              /* d->t + first */
    double *s[NFITS][NSERIES];    /* fits (even/odd/dither: S_PHID ..
                                     S_THDD) */
    double *acc2[NFITS][2];       /* phidot, thetadot at 2 cutoff */
    double *vel[NFITS][2];        /* phidot, thetadot inside the integrals
                                     (step 1b): half-width wv */
    double wv;
    int dithered;                 /* the SET_DITHER fits exist */
    double *dphi, *dth;           /* the dithered angles */
    double *ig[NFITS][9];         /* second derivatives of the integrated
                                     series (step 1b) */
    unsigned char *okint[NFITS];
    double *u2d;                  /* ... of the input's double integral */
    unsigned char *ok, *ok2, *okv, *slow, *fast, *edge, *slow_th, *use1, *use2;
    double *dist, *xin;
} segment;

/* One equation: the filtered entries from all samples, and the even- minus
 * the odd-sample entries (noise, step 4). */
typedef struct equation {
    double a[NCOLX], d[NCOLX];
    double q[NCOLX];              /* dithered minus plain (0: none) */
    double t;                     /* the time it is centred on */
    int file, row;
} equation;

typedef struct run {
    const fu_ident_data *d;
    size_t nd;
    const fu_ident_options *o;
    fu_ident_result *r;
    double w, w2, spacing;        /* the first recording's (reported) */
    /* per recording: W, W2, the equations' spacing (--swing-cutoff for
     * those without phi) and the standard errors' kernel reach */
    double fw[FU_IDENT_MAX_FILES], fw2[FU_IDENT_MAX_FILES];
    double fsp[FU_IDENT_MAX_FILES], flag[FU_IDENT_MAX_FILES];
    double y_gain, emf;           /* y = y_gain * input; P[COL_EMF] */
    int pend_friction;            /* row 2 excludes slow pendulum samples */
    double theta_shift;           /* a fixed theta_offset */
    /* per recording and row: 1 / the residual RMS of a first, unweighted
     * fit (step 4: each group of equations weighted by its own noise) */
    double group_weight[FU_IDENT_MAX_FILES][3];
    segment *seg;
    size_t nseg, segcap;
    equation *eq;
    size_t m, eqcap;
    double pfull[NCOLX];          /* P of the last solve */
} run;

static void free_segment(segment *g)
{
    for (int set = 0; set < NFITS; set++) {
        for (int k = 0; k < NSERIES; k++)
            free(g->s[set][k]);
        for (int k = 0; k < 2; k++) {
            free(g->acc2[set][k]);
            free(g->vel[set][k]);
        }
        for (int k = 0; k < 9; k++)
            free(g->ig[set][k]);
        free(g->okint[set]);
    }
    free(g->dphi);
    free(g->dth);
    free(g->u2d);
    unsigned char *flags[] = { g->ok, g->ok2, g->okv, g->slow, g->fast,
                               g->edge, g->slow_th, g->use1, g->use2 };
    for (size_t k = 0; k < sizeof flags / sizeof flags[0]; k++)
        free(flags[k]);
    free(g->dist);
    free(g->xin);
}

static int alloc_segment(segment *g)
{
    const size_t n = g->n;
    for (int set = 0; set < NFITS; set++) {
        for (int k = 0; k < NSERIES; k++)
            if ((set == SET_ALL || k != S_PHI)
                && (g->s[set][k] = calloc(n, sizeof(double))) == NULL)
                return -1;
        for (int k = 0; k < 2; k++)
            if ((g->acc2[set][k] = calloc(n, sizeof(double))) == NULL
                || (g->vel[set][k] = calloc(n, sizeof(double))) == NULL)
                return -1;
        for (int k = 0; k < 9; k++)
            if ((g->ig[set][k] = calloc(n, sizeof(double))) == NULL)
                return -1;
        if ((g->okint[set] = calloc(n, 1)) == NULL)
            return -1;
    }
    if ((g->u2d = calloc(n, sizeof(double))) == NULL)
        return -1;
    unsigned char **flags[] = { &g->ok, &g->ok2, &g->okv, &g->slow, &g->fast,
                                &g->edge, &g->slow_th, &g->use1, &g->use2 };
    for (size_t k = 0; k < sizeof flags / sizeof flags[0]; k++)
        if ((*flags[k] = calloc(n, 1)) == NULL)
            return -1;
    if ((g->dist = calloc(n, sizeof(double))) == NULL
        || (g->xin = calloc(n, sizeof(double))) == NULL)
        return -1;
    return 0;
}

static void free_run(run *rn)
{
    for (size_t k = 0; k < rn->nseg; k++)
        free_segment(&rn->seg[k]);
    free(rn->seg);
    free(rn->eq);
}

static void warn(fu_ident_result *r, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

static void warn(fu_ident_result *r, const char *fmt, ...)
{
    if (r->nwarnings >= FU_IDENT_MAX_WARNINGS)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->warnings[r->nwarnings++], FU_IDENT_WARNING_MAX, fmt, ap);
    va_end(ap);
}

static int compare_doubles(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The median of x[0..n-1] (n >= 1; x is sorted in place). */
static double median(size_t n, double *x)
{
    qsort(x, n, sizeof *x, compare_doubles);
    return x[(n - 1) / 2];
}

static const char *data_name(const fu_ident_data *d)
{
    return d->name ? d->name : "DATA";
}

static int data_line(const fu_ident_data *d, size_t i)
{
    return d->line ? d->line[i] : (int)i + d->header_line + 1;
}

/* Step 0: the rows [i0, i1] of recording f cut at jumps into segments.
 * Marks in cut[i] = 1 that rows i and i + 1 must not share a fit. */
static int find_jumps(run *rn, int f, size_t i0, size_t i1,
                      unsigned char *cut)
{
    const fu_ident_data *d = &rn->d[f];
    const size_t n = i1 - i0 + 1;
    const double *t = d->t + i0;
    double *dev = malloc(n * sizeof *dev), *tmp = malloc(n * sizeof *tmp);
    if (dev == NULL || tmp == NULL) {
        free(dev);
        free(tmp);
        return -1;
    }
    const double *xs[2] = { d->phi + i0, d->theta + i0 };
    const char *names[2] = { "phi", "theta" };
    for (int a = d->no_phi ? 1 : 0; a < 2; a++) {
        const double *x = xs[a];
        /* dev[i]: step i (rows i, i+1) against its neighbours' rates */
        size_t k = 0;
        for (size_t i = 0; i + 1 < n; i++) {
            dev[i] = 0.0;
            if (i == 0 || i + 2 >= n)
                continue;
            const double v0 = (x[i] - x[i - 1]) / (t[i] - t[i - 1]);
            const double v1 = (x[i + 1] - x[i]) / (t[i + 1] - t[i]);
            const double v2 = (x[i + 2] - x[i + 1]) / (t[i + 2] - t[i + 1]);
            dev[i] = fabs(v1 - 0.5 * (v0 + v2)) * (t[i + 1] - t[i]);
            tmp[k++] = dev[i];
        }
        if (k == 0)
            continue;
        const double typical = median(k, tmp);
        const double thr = fmax(d->step > 0.0
                                ? FU_IDENT_JUMP_COUNTS * d->step
                                : FU_IDENT_JUMP_RAD,
                                FU_IDENT_JUMP_SPREAD * typical);
        for (size_t i = 1; i + 2 < n; i++) {
            /* a step's own deviation, not its neighbours' (half of it);
             * both steps of a one-sample spike (equal deviations) */
            if (!(dev[i] > thr)
                || !(dev[i] > 0.75 * fmax(dev[i - 1], dev[i + 1])) || cut[i])
                continue;
            cut[i] = 1;
            fu_ident_file_result *fr = &rn->r->file[f];
            fr->jumps++;
            if (fr->jumps <= 3) {
                const double jump = x[i + 1] - x[i];
                if (d->step > 0.0)
                    warn(rn->r, "%s:%d: %s jumps by %.0f counts in one "
                         "step, %.0f counts off what its neighbours "
                         "predict: a lost sample or a glitch; the fits do "
                         "not cross it", data_name(d),
                         data_line(d, i0 + i + 1), names[a],
                         jump / d->step, dev[i] / d->step);
                else
                    warn(rn->r, "%s:%d: %s jumps by %.4g rad in one step, "
                         "%.3g rad off what its neighbours predict: a lost "
                         "sample or a glitch; the fits do not cross it",
                         data_name(d), data_line(d, i0 + i + 1), names[a],
                         jump, dev[i]);
            }
        }
    }
    free(dev);
    free(tmp);
    return 0;
}

static int add_segment(run *rn, int f, size_t first, size_t n)
{
    if (rn->nseg == rn->segcap) {
        const size_t cap = rn->segcap ? 2 * rn->segcap : 8;
        segment *p = realloc(rn->seg, cap * sizeof *p);
        if (p == NULL)
            return -1;
        rn->seg = p;
        rn->segcap = cap;
    }
    segment *g = &rn->seg[rn->nseg++];
    memset(g, 0, sizeof *g);
    g->file = f;
    g->first = first;
    g->n = n;
    g->t = rn->d[f].t + first;
    g->w = rn->fw[f];
    g->w2 = rn->fw2[f];
    g->spacing = rn->fsp[f];
    rn->r->file[f].segments++;
    return alloc_segment(g);
}

/* Step 1 on the angles of a segment: all, even and odd samples, at the
 * cutoff and at twice it (for the test of unresolved content). */
static void differentiate(run *rn, segment *g)
{
    const fu_ident_data *d = &rn->d[g->file];
    const double *xs[2] = { d->phi + g->first, d->theta + g->first };
    memset(g->ok, 1, g->n);
    memset(g->ok2, 1, g->n);
    memset(g->okv, 1, g->n);
    for (int set = 0; set < NSETS; set++) {
        double *const *f = g->s[set];
        double *out[2][3] = {
            { f[S_PHI], f[S_PHID], f[S_PHIDD] },
            { f[S_TH], f[S_THD], f[S_THDD] },
        };
        smooth_many(g->n, g->t, xs, 2, set, g->w, out, g->ok);
        double *out2[2][3] = {
            { NULL, g->acc2[set][0], NULL },
            { NULL, g->acc2[set][1], NULL },
        };
        smooth_many(g->n, g->t, xs, 2, set, 0.5 * g->w, out2, g->ok2);
        double *outv[2][3] = {
            { NULL, g->vel[set][0], NULL },
            { NULL, g->vel[set][1], NULL },
        };
        /* the velocities inside the integrals from all samples only
         * (step 1b) */
        if (set == SET_ALL)
            smooth_many(g->n, g->t, xs, 2, set, g->wv, outv, g->okv);
    }
    if (!(d->step > 0.0))
        return;
    double *x2[2];
    x2[0] = malloc(g->n * sizeof(double));
    x2[1] = malloc(g->n * sizeof(double));
    unsigned char *ok = malloc(g->n);
    if (x2[0] != NULL && x2[1] != NULL && ok != NULL) {
        /* a fixed xorshift64* stream: the same data, the same figures */
        uint64_t state = 0x9e3779b97f4a7c15u + (uint64_t)g->first;
        for (int a = 0; a < 2; a++)
            for (size_t i = 0; i < g->n; i++) {
                state ^= state >> 12;
                state ^= state << 25;
                state ^= state >> 27;
                const double u = (double)((state * 0x2545f4914f6cdd1du)
                                          >> 11) * 0x1.0p-53 - 0.5;
                x2[a][i] = xs[a][i] + (a == 0 && d->no_phi ? 0.0
                                                           : d->step * u);
            }
        const double *xd[2] = { x2[0], x2[1] };
        double *const *f = g->s[SET_DITHER];
        double *out[2][3] = {
            { NULL, f[S_PHID], f[S_PHIDD] },
            { f[S_TH], f[S_THD], f[S_THDD] },
        };
        memset(ok, 1, g->n);
        smooth_many(g->n, g->t, xd, 2, SET_ALL, g->w, out, ok);
        double *out2[2][3] = {
            { NULL, g->acc2[SET_DITHER][0], NULL },
            { NULL, g->acc2[SET_DITHER][1], NULL },
        };
        smooth_many(g->n, g->t, xd, 2, SET_ALL, 0.5 * g->w, out2, ok);
        double *outv[2][3] = {
            { NULL, g->vel[SET_DITHER][0], NULL },
            { NULL, g->vel[SET_DITHER][1], NULL },
        };
        smooth_many(g->n, g->t, xd, 2, SET_ALL, g->wv, outv, ok);
        g->dithered = 1;
        g->dphi = x2[0];
        g->dth = x2[1];
        x2[0] = x2[1] = NULL;
    }
    free(x2[0]);
    free(x2[1]);
    free(ok);
}

/* ---- step 1b: the equations' terms as second derivatives --------------
 *
 * Every term of both rows is the second derivative of something the
 * angles give directly or through an integral:
 *
 *   row 1 = d2/dt2 [ alpha phi + beta_s int s^2 dphi + gamma s
 *                    + tau_c iint sgn(phidot) + (tau_v + K) int phi dt
 *                    - y_gain iint u dt ]
 *   row 2 = d2/dt2 [ beta theta + gamma (int c dphi + iint s thetadot
 *                    phidot dt) - beta_s iint c s phidot^2 dt - delta iint s
 *                    + tau_c_theta iint sgn(thetadot) + b_theta int theta dt
 *                    - (delta theta_offset) iint c ]
 *
 * (row 1 is d/dt of the arm's momentum; c phiddot = d/dt (c phidot) +
 * s thetadot phidot). So each column is the local fit's second derivative
 * (the same estimator as phiddot's) of that series: one linear filter on
 * every term, and on the input, whatever the motion's content. An input
 * that switches every few samples makes phiddot jump every few samples;
 * the value filter on u and the second-derivative filter on phi then
 * differ wherever the content lies above the cutoff / 4, and the old form
 * (columns from the fitted derivatives, u smoothed) was biased by 1-2 % on
 * such recordings. The integrals are exact for piecewise linear
 * integrands (trapezoids; Stieltjes sums with the midpoint's angle;
 * sgn integrated between the interpolated zero crossings); the input's
 * double integral is exact for a held (zero-order hold) or a linearly
 * interpolated input. */

enum { I_J, I_SIN, I_IPHI, I_BS, I_G, I_S, I_SG, I_ITH, I_C, NINT };

/* Appends the double integral of piecewise linear f: i1, i2 at b from a. */
static void double_trapezoid(double fa, double fb, double dt, double *i1,
                             double *i2)
{
    *i2 += *i1 * dt + dt * dt * (2.0 * fa + fb) / 6.0;
    *i1 += 0.5 * (fa + fb) * dt;
}

/* The same for the cubic Hermite interpolant of values fa, fb and slopes
 * ma, mb: the corrected trapezoid rule (Euler-Maclaurin). The linear
 * interpolant's error, dt^3 f'' / 12 a step, adds up to a low-pass
 * (1 - (w dt)^2 / 12 at angular frequency w: 0.13 % at 5 Hz and 250 Hz)
 * that the columns fitted from the angles directly do not have. */
static void double_hermite(double fa, double fb, double ma, double mb,
                           double dt, double *i1, double *i2)
{
    const double h2 = dt * dt;
    *i2 += *i1 * dt + h2 * (0.35 * fa + 0.15 * fb)
           + h2 * dt * (ma / 20.0 - mb / 30.0);
    *i1 += 0.5 * (fa + fb) * dt + h2 * (ma - mb) / 12.0;
}

/* The double integral of sgn(v) over [ta, tb], v linear from va to vb. */
static void double_sign(double va, double vb, double dt, double *i1,
                        double *i2)
{
    const double sa = va > 0.0 ? 1.0 : -1.0, sb = vb > 0.0 ? 1.0 : -1.0;
    if (sa == sb) {
        double_trapezoid(sa, sa, dt, i1, i2);
        return;
    }
    const double x = va / (va - vb) * dt;   /* the crossing */
    double_trapezoid(sa, sa, x, i1, i2);
    double_trapezoid(sb, sb, dt - x, i1, i2);
}

/* The local error of the Stieltjes sum g(theta_m) (phi_b - phi_a), theta_m
 * the mean of the step's end angles, against the integral of g(theta)
 * phidot over the step, divided by dt^3 / 24 (Taylor expansion about the
 * step's middle; g1, g2 the first two derivatives of g):
 * 2 g1 thetaddot phidot - g2 thetadot^2 phidot - 2 g1 thetadot phiddot. */
static double stieltjes_error(double g1, double g2, double thd, double thdd,
                              double phid, double phidd)
{
    return 2.0 * g1 * thdd * phid - g2 * thd * thd * phid
           - 2.0 * g1 * thd * phidd;
}

/* The series of set `set` (its samples only: each set is integrated on
 * its own samples, so that the even and odd sets' noises stay
 * independent), from the angles phi, th and the velocity and acceleration
 * fits of `fits`. */
static void integrate_set(const run *rn, const segment *g, int set,
                          int fits, const double *phi, const double *th,
                          double *const *out)
{
    const double *t = g->t;
    const double *phid = g->vel[fits][0], *thd = g->vel[fits][1];
    const double *phidd = g->s[fits][S_PHIDD], *thdd = g->s[fits][S_THDD];
    const double *thw = g->s[fits][S_THD];
    const double sh = rn->theta_shift;
    const size_t step = set == SET_EVEN || set == SET_ODD ? 2 : 1;
    size_t j = set == SET_ODD ? 1 : 0;
    double acc[NINT][2] = { { 0 } };   /* first and second integrals */
    double jsum = 0.0, csum = 0.0;
    for (int k = 0; k < NINT; k++)
        out[k][j] = 0.0;
    out[I_SIN][j] = sin(th[j] + sh);
    for (size_t i = j + step; i < g->n; j = i, i += step) {
        const double dt = t[i] - t[j];
        const double sa = sin(th[j] + sh), sb = sin(th[i] + sh);
        const double ca = cos(th[j] + sh), cb = cos(th[i] + sh);
        const double thm = 0.5 * (th[i] + th[j]) + sh;
        const double dphi = phi[i] - phi[j];
        const double pa = phid[j], pb = phid[i], ta = thd[j], tb = thd[i];
        const double qa = phidd[j], qb = phidd[i];
        const double ra = thdd[j], rb = thdd[i];
        /* the Stieltjes sums less their local error (the middle's
         * derivatives: the means of the ends') */
        const double sm = sin(thm), cm = cos(thm);
        const double tdm = 0.5 * (ta + tb), tddm = 0.5 * (ra + rb);
        const double pdm = 0.5 * (pa + pb), pddm = 0.5 * (qa + qb);
        const double e3 = dt * dt * dt / 24.0;
        jsum += sm * sm * dphi
                - e3 * stieltjes_error(2.0 * sm * cm,
                                       2.0 * (cm * cm - sm * sm), tdm, tddm,
                                       pdm, pddm);
        csum += cm * dphi - e3 * stieltjes_error(-sm, -cm, tdm, tddm, pdm,
                                                 pddm);
        double_hermite(phi[j], phi[i], pa, pb, dt, &acc[I_IPHI][0],
                       &acc[I_IPHI][1]);
        /* -c s phidot^2 and its slope */
        double_hermite(-ca * sa * pa * pa, -cb * sb * pb * pb,
                       -(ca * ca - sa * sa) * ta * pa * pa
                           - 2.0 * ca * sa * pa * qa,
                       -(cb * cb - sb * sb) * tb * pb * pb
                           - 2.0 * cb * sb * pb * qb,
                       dt, &acc[I_BS][0], &acc[I_BS][1]);
        /* s thetadot phidot and its slope */
        double_hermite(sa * ta * pa, sb * tb * pb,
                       ca * ta * ta * pa + sa * ra * pa + sa * ta * qa,
                       cb * tb * tb * pb + sb * rb * pb + sb * tb * qb,
                       dt, &acc[I_G][0], &acc[I_G][1]);
        double_hermite(-sa, -sb, -ca * ta, -cb * tb, dt, &acc[I_S][0],
                       &acc[I_S][1]);
        /* the sign from the fits at the cutoff: a sign is no product,
         * and the wider fit's noise crosses 0 less often */
        double_sign(thw[j], thw[i], dt, &acc[I_SG][0], &acc[I_SG][1]);
        double_hermite(th[j], th[i], ta, tb, dt, &acc[I_ITH][0],
                       &acc[I_ITH][1]);
        double_hermite(-ca, -cb, sa * ta, sb * tb, dt, &acc[I_C][0],
                       &acc[I_C][1]);
        out[I_J][i] = jsum;
        out[I_SIN][i] = sb;
        out[I_IPHI][i] = acc[I_IPHI][0];
        out[I_BS][i] = acc[I_BS][1];
        out[I_G][i] = csum + acc[I_G][1];
        out[I_S][i] = acc[I_S][1];
        out[I_SG][i] = acc[I_SG][1];
        out[I_ITH][i] = acc[I_ITH][0];
        out[I_C][i] = acc[I_C][1];
    }
    /* the other set's samples: a neighbour's values (the fits centre on
     * the value at the sample they are evaluated at; it cancels) */
    if (step == 2)
        for (size_t i = 0; i < g->n; i++)
            if ((i % 2 == 1) != (set == SET_ODD))
                for (int k = 0; k < NINT; k++)
                    out[k][i] = i > 0 ? out[k][i - 1]
                                : g->n > 1 ? out[k][1] : 0.0;
}

/* The second derivatives of the series, per set, into g->ig; samples
 * whose window reaches a sample without velocity estimates (the
 * integrands use them) lose their estimate. Returns -1 when out of
 * memory. */
static int integrate(run *rn, segment *g)
{
    const fu_ident_data *d = &rn->d[g->file];
    const size_t n = g->n;
    double *ser[NINT];
    unsigned char *bad = malloc(n);
    int rc = -1;
    for (int k = 0; k < NINT; k++)
        ser[k] = NULL;
    for (int k = 0; k < NINT; k++)
        if ((ser[k] = malloc(n * sizeof(double))) == NULL)
            goto cleanup;
    if (bad == NULL)
        goto cleanup;
    const int nfits = g->dithered ? NFITS : NSETS;
    for (int set = 0; set < nfits; set++) {
        const double *phi = d->phi + g->first, *th = d->theta + g->first;
        if (set == SET_DITHER) {
            phi = g->dphi;
            th = g->dth;
        }
        integrate_set(rn, g, set == SET_DITHER ? SET_ALL : set, set == SET_DITHER ? SET_DITHER : SET_ALL, phi, th,
                      ser);
        unsigned char *ok = g->okint[set];
        memset(ok, 1, n);
        for (int k0 = 0; k0 < NINT; k0 += 3) {
            const int m = NINT - k0 < 3 ? NINT - k0 : 3;
            const double *xs[3] = { NULL, NULL, NULL };
            double *out[3][3] = { { NULL } };
            for (int q = 0; q < m; q++) {
                xs[q] = ser[k0 + q];
                out[q][2] = g->ig[set][k0 + q];
            }
            smooth_many(n, g->t, xs, m,
                        set == SET_DITHER ? SET_ALL : set, g->w, out, ok);
        }
    }
    for (size_t i = 0; i < n; i++)
        bad[i] = !g->ok[i] || !g->okv[i];
    distance_to_marked(n, g->t, bad, g->dist);
    for (size_t i = 0; i < n; i++)
        g->ok[i] = g->ok[i] && g->okint[SET_ALL][i] && g->dist[i] >= g->w;
    rc = 0;

cleanup:
    for (int k = 0; k < NINT; k++)
        free(ser[k]);
    free(bad);
    return rc;
}

/* The input's double integral at the segment's samples and its second
 * derivative (SET_ALL) in g->u2d: the input acting at t is the logged one
 * at t - delay, held from each row's time to the next (zero-order hold,
 * `hold`) or interpolated linearly; before the first row, the first
 * row's value. */
static void smooth_input(run *rn, segment *g, double delay)
{
    const fu_ident_data *d = &rn->d[g->file];
    if (d->input == FU_IDENT_IN_NONE || rn->o->pendulum_only)
        return;
    const int hold = rn->o->input_hold == 1
                     || (rn->o->input_hold == 0
                         && d->input == FU_IDENT_IN_VOLTS);
    /* breakpoints b_j = t_j + delay carry u_j; integrate from b_0 */
    size_t j = 0;
    double i1 = 0.0, i2 = 0.0, tb = d->t[0] + delay;
    for (size_t i = 0; i < g->n; i++) {
        const double tt = g->t[i];
        /* advance whole pieces up to tt */
        while (j + 1 < d->n && d->t[j + 1] + delay <= tt) {
            const double te = d->t[j + 1] + delay, dt = te - tb;
            if (dt > 0.0) {
                if (hold)
                    double_trapezoid(d->tau[j], d->tau[j], dt, &i1, &i2);
                else
                    double_trapezoid(d->tau[j], d->tau[j + 1], dt, &i1, &i2);
            }
            tb = te;
            j++;
        }
        double a1 = i1, a2 = i2;
        const double dt = tt - tb;
        if (dt > 0.0) {
            double ue = d->tau[j];
            if (!hold && j + 1 < d->n) {
                const double span = d->t[j + 1] - d->t[j];
                ue = d->tau[j] + (d->tau[j + 1] - d->tau[j]) * dt / span;
            }
            double_trapezoid(d->tau[j], ue, dt, &a1, &a2);
        } else if (dt < 0.0) {
            /* before the first breakpoint: the first value */
            double_trapezoid(d->tau[0], d->tau[0], dt, &a1, &a2);
        }
        g->xin[i] = a2;
    }
    const double *xs[1] = { g->xin };
    double *out[1][3] = { { NULL, NULL, g->u2d } };
    unsigned char *ok = malloc(g->n);
    if (ok == NULL) {
        memset(g->u2d, 0, g->n * sizeof(double));
        return;
    }
    memset(ok, 1, g->n);
    smooth_many(g->n, g->t, xs, 1, SET_ALL, g->w, out, ok);
    free(ok);
}

/* Marks slow[i] for |v| < min_speed or a sign change of v (ok samples). */
static void mark_slow(size_t n, const unsigned char *ok, const double *v,
                      double min_speed, unsigned char *slow)
{
    size_t prev = n;
    for (size_t i = 0; i < n; i++) {
        if (!ok[i])
            continue;
        if (fabs(v[i]) < min_speed)
            slow[i] = 1;
        if (prev < n && (v[prev] > 0.0) != (v[i] > 0.0))
            slow[prev] = slow[i] = 1;
        prev = i;
    }
}

/* Marks rest[i] on the stretches of ok samples with |v| < min_speed that
 * last at least w: a joint at rest, not one passing through a reversal. */
static void mark_rest(size_t n, const double *t, const unsigned char *ok,
                      const double *v, double min_speed, double w,
                      unsigned char *rest)
{
    size_t start = 0;
    int in = 0;
    for (size_t i = 0; i <= n; i++) {
        const int slow = i < n && ok[i] && fabs(v[i]) < min_speed;
        if (slow && !in) {
            start = i;
            in = 1;
        } else if (!slow && in) {
            in = 0;
            if (t[i - 1] - t[start] >= w)
                for (size_t j = start; j < i; j++)
                    rest[j] = 1;
        }
    }
}

/* Step 2 for a segment. */
static void classify(run *rn, segment *g)
{
    const size_t n = g->n;
    const double w = g->w;
    fu_ident_file_result *fr = &rn->r->file[g->file];
    const int arm_moves = !rn->d[g->file].no_phi;
    if (arm_moves)
        mark_slow(n, g->ok, g->s[SET_ALL][S_PHID], rn->o->min_speed,
                  g->slow);
    mark_rest(n, g->t, g->ok, g->s[SET_ALL][S_THD], rn->o->min_speed, w,
              g->slow_th);
    for (size_t i = 0; i < n; i++) {
        g->fast[i] = g->ok[i] && !g->slow[i];
        fr->slow += g->slow[i];
        fr->estimated += g->ok[i];
    }
    /* row 1: no slow sample within w */
    distance_to_marked(n, g->t, g->slow, g->dist);
    for (size_t i = 0; i < n; i++)
        g->use1[i] = g->ok[i] && g->dist[i] > w && arm_moves
                     && !rn->o->pendulum_only
                     && rn->d[g->file].input != FU_IDENT_IN_NONE;
    /* row 2: no edge of a slow stretch of the arm within w */
    distance_to_marked(n, g->t, g->fast, g->dist);
    for (size_t i = 0; i < n; i++)
        g->edge[i] = g->slow[i] && g->dist[i] <= w;
    distance_to_marked(n, g->t, g->edge, g->dist);
    for (size_t i = 0; i < n; i++)
        g->use2[i] = g->ok[i] && g->dist[i] > w;
    /* and with pendulum friction, no pendulum at rest within w (its
     * reversals are not excluded: the sign column is smoothed alike) */
    if (rn->pend_friction) {
        distance_to_marked(n, g->t, g->slow_th, g->dist);
        for (size_t i = 0; i < n; i++)
            g->use2[i] = g->use2[i] && g->dist[i] > w;
    }
    for (size_t i = 0; i < n; i++) {
        fr->usable_arm += g->use1[i];
        fr->usable_pendulum += g->use2[i];
    }
}

void fu_ident_regressor(int row, double phidot, double phiddot, double theta,
                        double thetadot, double thetaddot, double sgn_phi,
                        double sgn_theta, double tau_u,
                        double a[FU_IDENT_NPAR], double *y)
{
    const double s = sin(theta), c = cos(theta);
    for (int k = 0; k < FU_IDENT_NPAR; k++)
        a[k] = 0.0;
    if (row == 1) {
        a[FU_IDENT_ALPHA] = phiddot;
        a[FU_IDENT_BETA_S] = s * s * phiddot + 2.0 * c * s * phidot * thetadot;
        a[FU_IDENT_GAMMA] = c * thetaddot - s * thetadot * thetadot;
        a[FU_IDENT_TAU_C] = sgn_phi;
        a[FU_IDENT_TAU_V] = phidot;
        *y = tau_u;
    } else {
        a[FU_IDENT_BETA] = thetaddot;
        a[FU_IDENT_BETA_S] = -c * s * phidot * phidot;
        a[FU_IDENT_GAMMA] = c * phiddot;
        a[FU_IDENT_DELTA] = -s;
        a[FU_IDENT_TAU_C_THETA] = sgn_theta;
        a[FU_IDENT_B_THETA] = thetadot;
        a[FU_IDENT_THETA_OFFSET] = -c;
        *y = 0.0;
    }
}

/* Regressor row `row` (1 or 2) at sample i of a segment from the fits of
 * `set`: a[NCOLX] (step 1b). The arm's sign column and y always come from
 * all samples (the arm's sign is constant within a window of row 1's
 * samples). beta_s tied: its column added to beta's. */
static void regressor(const run *rn, const segment *g, int set, int row,
                      size_t i, double *a)
{
    double *const *f = g->s[set];
    double *const *ig = g->ig[set];
    for (int k = 0; k < NCOLX; k++)
        a[k] = 0.0;
    if (row == 1) {
        a[FU_IDENT_ALPHA] = f[S_PHIDD][i];
        a[FU_IDENT_BETA_S] = ig[I_J][i];
        a[FU_IDENT_GAMMA] = ig[I_SIN][i];
        a[FU_IDENT_TAU_C] = g->s[SET_ALL][S_PHID][i] > 0.0 ? 1.0 : -1.0;
        a[FU_IDENT_TAU_V] = ig[I_IPHI][i];
        a[COL_EMF] = ig[I_IPHI][i];
        a[COL_Y] = rn->y_gain * g->u2d[i];
    } else {
        a[FU_IDENT_BETA] = f[S_THDD][i];
        a[FU_IDENT_BETA_S] = ig[I_BS][i];
        a[FU_IDENT_GAMMA] = ig[I_G][i];
        a[FU_IDENT_DELTA] = ig[I_S][i];
        a[FU_IDENT_TAU_C_THETA] = ig[I_SG][i];
        a[FU_IDENT_B_THETA] = ig[I_ITH][i];
        a[FU_IDENT_THETA_OFFSET] = ig[I_C][i];
    }
    if (rn->o->role[FU_IDENT_BETA_S] == FU_IDENT_TIED) {
        a[FU_IDENT_BETA] += a[FU_IDENT_BETA_S];
        a[FU_IDENT_BETA_S] = 0.0;
    }
}

static equation *new_equation(run *rn)
{
    if (rn->m == rn->eqcap) {
        const size_t cap = rn->eqcap ? 2 * rn->eqcap : 1024;
        equation *p = realloc(rn->eq, cap * sizeof *p);
        if (p == NULL)
            return NULL;
        rn->eq = p;
        rn->eqcap = cap;
    }
    return &rn->eq[rn->m++];
}

/* Step 3 for one row of a segment: equations `spacing` apart, each the
 * biweight average (half-width w2) of the row's usable samples about it. */
static int add_equations(run *rn, const segment *g, int row)
{
    const unsigned char *use = row == 1 ? g->use1 : g->use2;
    const size_t n = g->n;
    const double *t = g->t;
    const double w2 = g->w2;
    size_t lo = 0, hi = 0;
    double last = -INFINITY;
    for (size_t i = 0; i < n; i++) {
        if (!use[i] || t[i] - last < g->spacing)
            continue;
        last = t[i];
        while (t[i] - t[lo] >= w2)
            lo++;
        if (hi < i)
            hi = i;
        while (hi + 1 < n && t[hi + 1] - t[i] < w2)
            hi++;
        double sum[NFITS][NCOLX] = { { 0 } };
        const int nfits = g->dithered ? NFITS : NSETS;
        double ksum = 0.0;
        for (size_t j = lo; j <= hi; j++) {
            if (!use[j])
                continue;
            const double k = biweight((t[j] - t[i]) / w2);
            for (int set = 0; set < nfits; set++) {
                double a[NCOLX];
                regressor(rn, g, set, row, j, a);
                for (int q = 0; q < NCOLX; q++)
                    sum[set][q] += k * a[q];
            }
            ksum += k;
        }
        equation *e = new_equation(rn);
        if (e == NULL)
            return -1;
        e->file = g->file;
        e->row = row;
        e->t = t[i];
        for (int q = 0; q < NCOLX; q++) {
            e->a[q] = sum[SET_ALL][q] / ksum;
            e->d[q] = q == COL_Y || q == FU_IDENT_TAU_C
                      ? 0.0 : (sum[SET_EVEN][q] - sum[SET_ODD][q]) / ksum;
            e->q[q] = g->dithered && q != COL_Y && q != FU_IDENT_TAU_C
                      ? (sum[SET_DITHER][q] - sum[SET_ALL][q]) / ksum : 0.0;
        }
        if (row == 1)
            rn->r->file[g->file].eq_arm++;
        else
            rn->r->file[g->file].eq_pendulum++;
    }
    return 0;
}

/* Steps 1 (input) and 3 for every segment at the given delay. */
static int build_equations(run *rn, double delay)
{
    rn->m = 0;
    for (size_t f = 0; f < rn->nd; f++)
        rn->r->file[f].eq_arm = rn->r->file[f].eq_pendulum = 0;
    for (size_t k = 0; k < rn->nseg; k++) {
        segment *g = &rn->seg[k];
        smooth_input(rn, g, delay);
        if (add_equations(rn, g, 1) != 0 || add_equations(rn, g, 2) != 0)
            return -1;
    }
    return 0;
}

/* The relative RMS of the velocities' content that the cutoff does not
 * resolve: the fits at twice the cutoff minus those at the cutoff, less
 * the former's noise (from its even/odd difference or the dither),
 * against the velocities' RMS, over the samples the rows use. Velocities,
 * because they are what enters the products inside the integrals (step
 * 1b); a jumping acceleration (a switching input) is harmless there.
 * -1: not measured. */
static void unresolved_content(run *rn)
{
    for (size_t f = 0; f < rn->nd; f++) {
        double diff = 0.0, noise = 0.0, sig = 0.0;
        size_t count = 0;
        for (size_t k = 0; k < rn->nseg; k++) {
            const segment *g = &rn->seg[k];
            if (g->file != (int)f)
                continue;
            for (size_t i = 0; i < g->n; i++) {
                if (!(g->use1[i] || g->use2[i]) || !g->ok2[i])
                    continue;
                const int series[2] = { S_PHID, S_THD };
                for (int a = 0; a < 2; a++) {
                    const double e = g->acc2[SET_ALL][a][i]
                                     - g->s[SET_ALL][series[a]][i];
                    const double nz = g->acc2[SET_EVEN][a][i]
                                      - g->acc2[SET_ODD][a][i];
                    const double nq = g->dithered
                                      ? g->acc2[SET_DITHER][a][i]
                                        - g->acc2[SET_ALL][a][i] : 0.0;
                    diff += e * e;
                    noise += fmax(0.25 * nz * nz, nq * nq);
                    sig += g->s[SET_ALL][series[a]][i]
                           * g->s[SET_ALL][series[a]][i];
                }
                count++;
            }
        }
        rn->r->file[f].content = count > 0 && sig > 0.0
                                 ? sqrt(fmax(diff - noise, 0.0) / sig)
                                 : -1.0;
    }
}
/* ---- step 4: least squares ---------------------------------------------- */

/* The parameters in the combination that the data do not determine: the
 * right singular vector of a (near) zero singular value. */
static void name_null_direction(const fu_ident_result *r, const double *v,
                                int k, char *buf, size_t size)
{
    const int nf = r->nfree;
    buf[0] = '\0';
    for (int j = 0; j < nf; j++) {
        if (fabs(v[j * nf + k]) >= 0.1) {
            const size_t len = strlen(buf);
            snprintf(buf + len, size - len, "%s%s", len ? ", " : "",
                     param_names[r->free_index[j]]);
        }
    }
}

/* Scales the m x nf columns of a to unit norm (scale[q] = 1 / norm, 1 for a
 * zero column, flagged in zero[q]). */
static void scale_columns(size_t m, int nf, double *a, double *scale,
                          int *zero)
{
    for (int q = 0; q < nf; q++) {
        double *col = a + (size_t)q * m;
        double big = 0.0, ss = 0.0;
        for (size_t i = 0; i < m; i++)
            big = fmax(big, fabs(col[i]));
        for (size_t i = 0; big > 0.0 && i < m; i++)
            ss += (col[i] / big) * (col[i] / big);
        const double norm = big * sqrt(ss);
        zero[q] = !(norm > 0.0);
        scale[q] = zero[q] ? 1.0 : 1.0 / norm;
        for (size_t i = 0; i < m; i++)
            col[i] *= scale[q];
    }
}

/* The rank test on the singular values of R (scaled columns): names the
 * parameters the data do not determine, and what to do. */
static fu_ident_status check_rank(const fu_ident_result *r, const double *v,
                                  const int *zero, int pendulum_only,
                                  fu_error *err)
{
    char names[256] = "", more[256], zeros[256] = "";
    const int nf = r->nfree;
    for (int k = 0; k < nf; k++) {
        if (r->sv[k] < FU_IDENT_RANK_TOL * r->sv[0]) {
            name_null_direction(r, v, k, more, sizeof more);
            const size_t len = strlen(names);
            snprintf(names + len, sizeof names - len, "%s%s",
                     len ? "; " : "", more);
        }
        if (zero[k]) {
            const size_t len = strlen(zeros);
            snprintf(zeros + len, sizeof zeros - len, "%s%s",
                     len ? ", " : "", param_names[r->free_index[k]]);
        }
    }
    if (names[0] == '\0')
        return FU_IDENT_OK;
    fu_error_set(err, "the data do not determine %s (condition number "
                 "%.3g%s%s%s): the motion does not excite %s; fix what is "
                 "known (--fix KEY=VALUE)%s", names,
                 r->cond, zeros[0] ? "; the columns of " : "", zeros,
                 zeros[0] ? " are 0" : "",
                 strchr(names, ',') || strchr(names, ';')
                 ? "these parameters separately" : "this parameter",
                 pendulum_only ? " or record the arm moving too" : "");
    return FU_IDENT_NOT_IDENTIFIED;
}

/* An equation's place in time, for ordering by recording, then time. */
typedef struct eq_time {
    int file;
    double t;
    size_t i;
} eq_time;

static int compare_eq_time(const void *a, const void *b)
{
    const eq_time *x = a, *y = b;
    if (x->file != y->file)
        return (x->file > y->file) - (x->file < y->file);
    return (x->t > y->t) - (x->t < y->t);
}

/* The variances of the free parameters (scaled columns) robust to
 * residuals that are correlated between equations near in time and to a
 * noise level that varies (a kernel, or "HAC", estimate: Newey and West
 * 1987): with s_i = a_i r_i the score of equation i (weighted, scaled row
 * a_i, residual r_i) and u_i = (R^T R)^-1 s_i its influence on the
 * estimate, var_q = m / (m - nf) sum_i sum_j k(|t_i - t_j| / lag) u_iq
 * u_jq over pairs of the same recording, k the Bartlett (triangle)
 * kernel, whose Fourier transform is >= 0, so the sum is >= 0 for any
 * times. Returns -1 when out of memory or R is singular. */
static int robust_variance(const run *rn, size_t m, int nf, const double *a0,
                           const double *res, const double *rr, double *var)
{
    eq_time *idx = malloc(m * sizeof *idx);
    double *u = malloc(m * (size_t)nf * sizeof *u);
    int rc = -1;
    if (idx == NULL || u == NULL)
        goto cleanup;
    for (size_t i = 0; i < m; i++) {
        double g[FU_IDENT_NPAR];
        for (int q = 0; q < nf; q++)
            g[q] = a0[(size_t)q * m + i] * res[i];
        if (fu_lsq_solve_rtr(nf, rr, g, u + i * (size_t)nf) != 0)
            goto cleanup;
        idx[i].file = rn->eq[i].file;
        idx[i].t = rn->eq[i].t;
        idx[i].i = i;
    }
    qsort(idx, m, sizeof *idx, compare_eq_time);
    for (int q = 0; q < nf; q++)
        var[q] = 0.0;
    for (size_t a = 0; a < m; a++) {
        const eq_time *ea = &idx[a];
        const double *ua = u + ea->i * (size_t)nf;
        for (int q = 0; q < nf; q++)
            var[q] += ua[q] * ua[q];
        for (size_t b = a + 1; b < m; b++) {
            const eq_time *eb = &idx[b];
            const double lag = rn->flag[ea->file];
            if (eb->file != ea->file || !(eb->t - ea->t < lag))
                break;
            /* both orders of the pair */
            const double k = 2.0 * (1.0 - (eb->t - ea->t) / lag);
            const double *ub = u + eb->i * (size_t)nf;
            for (int q = 0; q < nf; q++)
                var[q] += k * ua[q] * ub[q];
        }
    }
    for (int q = 0; q < nf; q++)
        var[q] = fmax(var[q], 0.0) * (double)m / (double)(m - (size_t)nf);
    rc = 0;

cleanup:
    free(idx);
    free(u);
    return rc;
}

/* The noise's N P (step 4) over the free columns (weighted and scaled as
 * the least squares has them): from the even/odd split (use_q 0) or from
 * the dither (1). */
static void noise_product(const run *rn, size_t m, int nf,
                          const int *free_index, const double *wt,
                          const double *scale, const double *P, int use_q,
                          double *np)
{
    for (int q = 0; q < nf; q++)
        np[q] = 0.0;
    for (size_t i = 0; i < m; i++) {
        const equation *e = &rn->eq[i];
        const double *d = use_q ? e->q : e->d;
        const double c = use_q ? 1.0 : 0.25;
        double dn = 0.0;
        for (int k = 0; k < NCOLX; k++)
            dn += d[k] * P[k];
        for (int q = 0; q < nf; q++)
            np[q] += c * wt[i] * d[free_index[q]] * scale[q] * wt[i] * dn;
    }
}

/* Step 4 on the equations of rn: fills r->p, se, raw, bias, sv, cond and
 * the residual statistics. */
static fu_ident_status solve(run *rn, fu_error *err)
{
    fu_ident_result *r = rn->r;
    const fu_ident_options *o = rn->o;
    const size_t m = rn->m;
    const int nf = r->nfree;
    double P[NCOLX];
    for (int k = 0; k < FU_IDENT_NPAR; k++)
        P[k] = r->role[k] == FU_IDENT_FIXED ? o->fixed[k] : 0.0;
    P[FU_IDENT_THETA_OFFSET] = 0.0;   /* fixed: applied to theta */
    P[COL_EMF] = rn->emf;
    P[COL_Y] = -1.0;
    int is_free[NCOLX] = { 0 };
    for (int q = 0; q < nf; q++)
        is_free[r->free_index[q]] = 1;

    r->eq_arm = r->eq_pendulum = 0;
    for (size_t i = 0; i < m; i++) {
        if (rn->eq[i].row == 1)
            r->eq_arm++;
        else
            r->eq_pendulum++;
    }
    if (m < (size_t)(2 * nf) || m == 0) {
        fu_error_set(err, "only %zu equations (%zu of the arm, %zu of the "
                     "pendulum, one every %.3g s of usable data) for %d "
                     "parameters: record longer", m, r->eq_arm,
                     r->eq_pendulum, rn->spacing, nf);
        return FU_IDENT_NOT_IDENTIFIED;
    }
    fu_ident_status st = FU_IDENT_NOMEM;
    double *a = malloc(m * (size_t)nf * sizeof *a);
    double *y = malloc(m * sizeof *y);
    double *a0 = malloc(m * (size_t)nf * sizeof *a0);
    double *y0 = malloc(m * sizeof *y0);
    double *wt = malloc(m * sizeof *wt);
    if (a == NULL || y == NULL || a0 == NULL || y0 == NULL || wt == NULL) {
        fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
        goto cleanup;
    }
    double ymax = 0.0;
    for (size_t i = 0; i < m; i++) {
        const equation *e = &rn->eq[i];
        wt[i] = (e->row == 2 ? o->weight_theta : 1.0)
                 * rn->group_weight[e->file][e->row];
        double yi = 0.0;
        for (int k = 0; k < NCOLX; k++)
            if (!is_free[k])
                yi -= e->a[k] * P[k];
        y[i] = wt[i] * yi;
        ymax = fmax(ymax, fabs(y[i]));
        for (int q = 0; q < nf; q++)
            a[(size_t)q * m + i] = wt[i] * e->a[r->free_index[q]];
    }
    st = FU_IDENT_NOT_IDENTIFIED;
    if (!(ymax > 0.0)) {
        fu_error_set(err, "the equations are homogeneous (tau_u is 0 in "
                     "every sample used, and no parameter is fixed): they "
                     "fix the parameters only up to a common factor; fix "
                     "one that is known (--fix beta=VALUE, e.g. a "
                     "published value) or record a run driven by a known, "
                     "non-zero torque");
        goto cleanup;
    }
    double scale[FU_IDENT_NPAR], rr[FU_IDENT_NPAR * FU_IDENT_NPAR];
    double v[FU_IDENT_NPAR * FU_IDENT_NPAR], z[FU_IDENT_NPAR];
    double dg[FU_IDENT_NPAR];
    int zero[FU_IDENT_NPAR];
    scale_columns(m, nf, a, scale, zero);
    memcpy(a0, a, m * (size_t)nf * sizeof *a0);
    memcpy(y0, y, m * sizeof *y0);
    fu_lsq_qr((int)m, nf, a, y, rr);
    if (fu_lsq_svd(nf, rr, r->sv, v) != 0) {
        fu_error_set(err, "the singular value decomposition of R did not "
                     "converge");
        goto cleanup;
    }
    r->cond = r->sv[nf - 1] > 0.0 ? r->sv[0] / r->sv[nf - 1] : INFINITY;
    if (check_rank(r, v, zero, o->pendulum_only, err) != FU_IDENT_OK)
        goto cleanup;
    if (fu_lsq_solve_r(nf, rr, y, z) != 0
        || fu_lsq_inverse_diag(nf, rr, dg) != 0) {
        fu_error_set(err, "the least-squares problem is singular");
        goto cleanup;
    }
    for (int q = 0; q < nf; q++)
        P[r->free_index[q]] = z[q] * scale[q];
    memcpy(rn->pfull, P, sizeof P);

    /* residuals, and what the noise explains, per recording and row */
    double rss = 0.0, rss_row[3] = { 0 }, noise_row[3] = { 0 };
    double dith_row[3] = { 0 };
    double dith_file[FU_IDENT_MAX_FILES][3];
    memset(dith_file, 0, sizeof dith_file);
    size_t cnt_row[3] = { 0 };
    /* the noise's N P (step 4) from the even/odd split and from the
     * dither; the larger (by the trace of N) is taken: quantisation where
     * the angles creep is seen by the dither only */
    double nP[FU_IDENT_NPAR] = { 0 }, nQ[FU_IDENT_NPAR] = { 0 };
    double tr_d = 0.0, tr_q = 0.0;
    for (size_t f = 0; f < rn->nd; f++) {
        fu_ident_file_result *fr = &r->file[f];
        fr->rms_arm = fr->rms_pendulum = fr->noise_arm = 0.0;
        fr->noise_pendulum = fr->scale_arm = fr->scale_pendulum = 0.0;
    }
    for (size_t i = 0; i < m; i++) {
        const equation *e = &rn->eq[i];
        double res = 0.0, dn = 0.0, dq = 0.0, big = 0.0;
        for (int k = 0; k < NCOLX; k++) {
            res -= e->a[k] * P[k];
            dn += e->d[k] * P[k];
            dq += e->q[k] * P[k];
            big = fmax(big, fabs(e->a[k] * P[k]));
        }
        rss += wt[i] * wt[i] * res * res;
        rss_row[e->row] += res * res;
        noise_row[e->row] += 0.25 * dn * dn;
        dith_row[e->row] += dq * dq;
        dith_file[e->file][e->row] += dq * dq;
        cnt_row[e->row]++;
        fu_ident_file_result *fr = &r->file[e->file];
        if (e->row == 1) {
            fr->rms_arm += res * res;
            fr->noise_arm += 0.25 * dn * dn;
            fr->scale_arm += big * big;
        } else {
            fr->rms_pendulum += res * res;
            fr->noise_pendulum += 0.25 * dn * dn;
            fr->scale_pendulum += big * big;
        }
        for (int q = 0; q < nf; q++) {
            const double wd = wt[i] * e->d[r->free_index[q]] * scale[q];
            const double wq = wt[i] * e->q[r->free_index[q]] * scale[q];
            nP[q] += 0.25 * wd * wt[i] * dn;
            nQ[q] += wq * wt[i] * dq;
            tr_d += 0.25 * wd * wd;
            tr_q += wq * wq;
        }
    }
    for (size_t f = 0; f < rn->nd; f++) {
        fu_ident_file_result *fr = &r->file[f];
        const double n1 = (double)fr->eq_arm, n2 = (double)fr->eq_pendulum;
        fr->rms_arm = n1 > 0 ? sqrt(fr->rms_arm / n1) : 0.0;
        /* white noise at the quantisation's level explains at least as
         * much as the dither shows */
        fr->noise_arm = n1 > 0 ? sqrt(fmax(fr->noise_arm,
                                           dith_file[f][1]) / n1) : 0.0;
        fr->scale_arm = n1 > 0 ? sqrt(fr->scale_arm / n1) : 0.0;
        fr->rms_pendulum = n2 > 0 ? sqrt(fr->rms_pendulum / n2) : 0.0;
        fr->noise_pendulum = n2 > 0 ? sqrt(fmax(fr->noise_pendulum,
                                                dith_file[f][2]) / n2)
                                    : 0.0;
        fr->scale_pendulum = n2 > 0 ? sqrt(fr->scale_pendulum / n2) : 0.0;
    }
    r->rms = sqrt(rss / (double)m);
    r->rms_arm = cnt_row[1] ? sqrt(rss_row[1] / (double)cnt_row[1]) : 0.0;
    r->rms_pendulum = cnt_row[2] ? sqrt(rss_row[2] / (double)cnt_row[2])
                                 : 0.0;
    r->noise_arm = cnt_row[1] ? sqrt(fmax(noise_row[1], dith_row[1])
                                      / (double)cnt_row[1]) : 0.0;
    r->noise_pendulum = cnt_row[2] ? sqrt(fmax(noise_row[2], dith_row[2])
                                          / (double)cnt_row[2]) : 0.0;
    for (int k = 0; k < FU_IDENT_NPAR; k++) {
        r->p[k] = r->raw[k] = r->role[k] == FU_IDENT_TIED
                              ? P[FU_IDENT_BETA] : P[k];
        r->se[k] = r->bias[k] = 0.0;
    }
    /* standard errors robust to correlated and uneven noise: the largest
     * of three kernel estimates (robust_variance), from the residuals,
     * from the noise the even/odd split shows and from the noise the
     * dither shows (neither is projected off the columns, as residuals
     * are: with quantised angles the noise is partly alike to the
     * columns, and the residuals alone understate its effect) */
    double *res_n = malloc(3 * m * sizeof *res_n);
    if (res_n == NULL) {
        fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
        st = FU_IDENT_NOMEM;
        goto cleanup;
    }
    for (size_t i = 0; i < m; i++) {
        double res = y0[i], dn = 0.0, dq = 0.0;
        for (int q = 0; q < nf; q++)
            res -= a0[(size_t)q * m + i] * z[q];
        for (int k = 0; k < NCOLX; k++) {
            dn += rn->eq[i].d[k] * P[k];
            dq += rn->eq[i].q[k] * P[k];
        }
        res_n[i] = res;
        res_n[m + i] = wt[i] * 0.5 * dn;
        res_n[2 * m + i] = wt[i] * dq;
    }
    double var[3][FU_IDENT_NPAR];
    int vrc = 0;
    for (int k = 0; k < 3 && vrc == 0; k++)
        vrc = robust_variance(rn, m, nf, a0, res_n + k * m, rr, var[k]);
    free(res_n);
    if (vrc != 0) {
        fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
        st = FU_IDENT_NOMEM;
        goto cleanup;
    }
    for (int q = 0; q < nf; q++) {
        const double v = fmax(var[0][q], fmax(var[1][q], var[2][q]));
        r->se[r->free_index[q]] = sqrt(v) * scale[q];
    }
    /* the noise bias, and the estimate corrected for it (corrected least
     * squares: P solves (A^T A - N) P = A^T y, by the fixed point P =
     * P_ls + (A^T A)^-1 N P; two passes, since (A^T A)^-1 N is of the
     * order of the relative bias) */
    const int use_q = tr_q > tr_d;
    double b[FU_IDENT_NPAR], Pc[NCOLX];
    memcpy(Pc, P, sizeof Pc);
    for (int pass = 0; pass < 2; pass++) {
        if (pass > 0)
            noise_product(rn, m, nf, r->free_index, wt, scale, Pc, use_q,
                          nP);
        else if (use_q)
            memcpy(nP, nQ, sizeof nP);
        if (fu_lsq_solve_rtr(nf, rr, nP, b) != 0)
            break;
        for (int q = 0; q < nf; q++) {
            r->bias[r->free_index[q]] = -b[q] * scale[q];
            Pc[r->free_index[q]] = P[r->free_index[q]] + b[q] * scale[q];
        }
    }
    for (int q = 0; q < nf; q++) {
        const int k = r->free_index[q];
        r->p[k] = r->raw[k] = Pc[k];
    }
    for (int k = 0; k < FU_IDENT_NPAR; k++)
        if (r->role[k] == FU_IDENT_TIED) {
            r->p[k] = r->raw[k] = Pc[FU_IDENT_BETA];
            r->bias[k] = r->bias[FU_IDENT_BETA];
        }
    memcpy(P, Pc, sizeof Pc);
    r->se[FU_IDENT_BETA_S] = r->role[FU_IDENT_BETA_S] == FU_IDENT_TIED
                             ? r->se[FU_IDENT_BETA] : r->se[FU_IDENT_BETA_S];
    if (r->role[FU_IDENT_THETA_OFFSET] == FU_IDENT_FREE) {
        /* the column's coefficient is delta theta_offset */
        const double dl = fabs(P[FU_IDENT_DELTA]);
        const int k = FU_IDENT_THETA_OFFSET;
        r->p[k] = r->raw[k] = P[k] / P[FU_IDENT_DELTA];
        r->se[k] /= dl;
        r->bias[k] /= dl;
    } else {
        r->p[FU_IDENT_THETA_OFFSET] = r->raw[FU_IDENT_THETA_OFFSET] =
            o->fixed[FU_IDENT_THETA_OFFSET];
    }
    st = FU_IDENT_OK;

cleanup:
    free(a);
    free(y);
    free(a0);
    free(y0);
    free(wt);
    return st;
}

/* A noise bias matters when it exceeds `rel` of the estimate and `nse`
 * standard errors: an absolute bound, so a parameter that is truly 0 is
 * tested too. */
static int bias_matters(const fu_ident_result *r, int k, double rel,
                        double nse)
{
    return fabs(r->bias[k]) > fmax(rel * fabs(r->raw[k]), nse * r->se[k]);
}

static fu_ident_status check_noise_bias(fu_ident_result *r, fu_error *err)
{
    char list[512] = "";
    for (int q = 0; q < r->nfree; q++) {
        const int k = r->free_index[q];
        if (bias_matters(r, k, FU_IDENT_BIAS_FAIL, 3.0)) {
            const size_t len = strlen(list);
            snprintf(list + len, sizeof list - len, "%s%s %+.3g %% (%.3g "
                     "standard errors)", len ? ", " : "", param_names[k],
                     100.0 * r->bias[k] / fabs(r->raw[k]),
                     fabs(r->bias[k]) / r->se[k]);
        }
    }
    if (list[0] != '\0') {
        fu_error_set(err, "the noise in the measured angles biases the "
                     "estimates (%s; errors in variables): the motion is "
                     "too weak for the noise; drive the arm harder, record "
                     "longer or lower --eq-cutoff", list);
        return FU_IDENT_NOT_IDENTIFIED;
    }
    return FU_IDENT_OK;
}

static int used(const fu_ident_result *r, int k)
{
    return r->role[k] != FU_IDENT_UNUSED;
}

/* The estimates must make a scenario furuta-sim accepts. */
static fu_ident_status check_estimates(const run *rn, fu_ident_result *r,
                                       fu_error *err)
{
    const double *p = r->p;
    const fu_ident_data *d = rn->d;
    if (used(r, FU_IDENT_DELTA) && !(p[FU_IDENT_DELTA] > 0.0)) {
        int hanging = 0;
        for (size_t f = 0; f < rn->nd; f++) {
            double c = 0.0;
            for (size_t i = 0; i < d[f].n; i++)
                c += cos(d[f].theta[i]);
            hanging |= c > 0.0;
        }
        fu_error_set(err, "delta = %.6g is not > 0: the data do not fit the "
                     "model%s", p[FU_IDENT_DELTA], hanging
                     ? " (theta is near 0 most of the time: if 0 is the "
                       "hanging position in these logs, --theta-zero "
                       "hanging adds pi; furuta-sim measures theta from "
                       "upright)" : "");
        return FU_IDENT_NOT_IDENTIFIED;
    }
    if (used(r, FU_IDENT_BETA) && !(p[FU_IDENT_BETA] > 0.0)) {
        fu_error_set(err, "beta = %.6g is not > 0: the data do not fit the "
                     "model", p[FU_IDENT_BETA]);
        return FU_IDENT_NOT_IDENTIFIED;
    }
    if (used(r, FU_IDENT_ALPHA) && used(r, FU_IDENT_GAMMA)) {
        const fu_params q = { .alpha = p[FU_IDENT_ALPHA],
                              .beta = p[FU_IDENT_BETA],
                              .gamma = p[FU_IDENT_GAMMA],
                              .delta = p[FU_IDENT_DELTA] };
        const char *why = fu_model_check(&q);
        if (why == NULL && !(p[FU_IDENT_ALPHA] + p[FU_IDENT_BETA_S] > 0.0))
            why = "alpha + beta_s <= 0: the inertia about the vertical "
                  "axis is not positive with the pendulum horizontal";
        if (why != NULL) {
            fu_error_set(err, "the estimates alpha = %.6g, beta = %.6g, "
                         "beta_s = %.6g, gamma = %.6g, delta = %.6g are not "
                         "a pendulum (%s): the data do not fit the model",
                         q.alpha, q.beta, p[FU_IDENT_BETA_S], q.gamma,
                         q.delta, why);
            return FU_IDENT_NOT_IDENTIFIED;
        }
    }
    for (int q = 0; q < r->nfree; q++) {
        const int k = r->free_index[q];
        if (k < FU_IDENT_TAU_C || k > FU_IDENT_B_THETA || r->p[k] >= 0.0)
            continue;
        if (r->p[k] < -3.0 * r->se[k]) {
            fu_error_set(err, "%s = %.6g (standard error %.3g) is negative: "
                         "the data do not fit Coulomb + viscous friction "
                         "(eq. 42)", param_names[k], r->p[k], r->se[k]);
            return FU_IDENT_NOT_IDENTIFIED;
        }
        warn(r, "%s = %.3g is negative but within 3 standard errors "
             "(%.3g) of 0: written as 0", param_names[k], r->p[k], r->se[k]);
        r->p[k] = 0.0;
    }
    return FU_IDENT_OK;
}

static void warn_weak(const run *rn, fu_ident_result *r)
{
    for (int q = 0; q < r->nfree; q++) {
        const int k = r->free_index[q];
        if (bias_matters(r, k, FU_IDENT_BIAS_WARN, 1.0))
            warn(r, "%s is biased by the noise in the angles by about "
                 "%.3g (%+.3g %%, %.3g standard errors; errors in "
                 "variables; lower --eq-cutoff, or drive the arm harder)",
                 param_names[k], r->bias[k],
                 100.0 * r->bias[k] / fabs(r->raw[k]),
                 fabs(r->bias[k]) / r->se[k]);
    }
    for (int q = 0; q < r->nfree; q++) {
        const int k = r->free_index[q];
        const double rse = r->se[k] / fabs(r->raw[k]);
        if (!(rse <= FU_IDENT_WEAK_RSE))
            warn(r, "%s is poorly determined: standard error %.3g, %.3g %% "
                 "of the estimate (the data excite it weakly)",
                 param_names[k], r->se[k], 100.0 * rse);
    }
    if (r->cond > FU_IDENT_ILL_COND)
        warn(r, "the regressor is ill-conditioned (condition number %.3g): "
             "the data hardly separate some parameters", r->cond);
    for (size_t f = 0; f < rn->nd; f++) {
        const fu_ident_file_result *fr = &r->file[f];
        const char *name = data_name(&rn->d[f]);
        const double rms[2] = { fr->rms_arm, fr->rms_pendulum };
        const double nz[2] = { fr->noise_arm, fr->noise_pendulum };
        const double sc[2] = { fr->scale_arm, fr->scale_pendulum };
        for (int row = 0; row < 2; row++)
            if (rms[row] > FU_IDENT_RESIDUAL_RATIO * nz[row]
                && rms[row] > FU_IDENT_RESIDUAL_FLOOR * sc[row])
                warn(r, "%s: the %s equation's residual RMS %.3g N m is "
                     "%.3g times what the noise explains (%.3g N m): a term "
                     "is missing from the model (%s)", name,
                     row == 0 ? "arm's" : "pendulum's", rms[row],
                     nz[row] > 0.0 ? rms[row] / nz[row] : INFINITY, nz[row],
                     row == 0 ? "an input delay (--delay), friction of "
                                "another kind, beta_s (--fit beta_s)?"
                              : "pendulum friction (--fit tau_c_theta,"
                                "b_theta), beta_s (--fit beta_s)?");
        if (fr->content > FU_IDENT_CONTENT_WARN)
            warn(r, "%s: the motion has content above what --cutoff %g Hz "
                 "resolves (the velocities change by %.3g %% RMS at "
                 "twice the cutoff): raise --cutoff", name, rn->o->cutoff,
                 100.0 * fr->content);
        if (rn->d[f].looks_degrees)
            warn(r, "%s: theta's steps are multiples of %.9g = 360/2^k: "
                 "the angles look like degrees (--degrees)", name,
                 rn->d[f].step);
    }
}
/* ---- the run ------------------------------------------------------------ */

/* The message prefix naming recording f when there are several. */
static const char *prefix(const run *rn, size_t f, char *buf, size_t size)
{
    if (rn->nd > 1)
        snprintf(buf, size, "%s: ", data_name(&rn->d[f]));
    else
        buf[0] = '\0';
    return buf;
}

/* Step 0 to 2 for recording f: trimming, checks, segments, fits. */
static fu_ident_status prepare_file(run *rn, size_t f, fu_error *err)
{
    const fu_ident_data *d = &rn->d[f];
    const fu_ident_options *o = rn->o;
    fu_ident_file_result *fr = &rn->r->file[f];
    char pre[300];
    prefix(rn, f, pre, sizeof pre);
    const double t0 = d->t[0] + o->trim_start;
    const double t1 = d->t[d->n - 1] - o->trim_end;
    size_t i0 = 0, i1 = d->n - 1;
    while (i0 < d->n && d->t[i0] < t0)
        i0++;
    while (i1 > 0 && d->t[i1] > t1)
        i1--;
    if (i0 > i1 || i1 - i0 + 1 < FU_IDENT_MIN_ROWS) {
        fu_error_set(err, "%s--trim-start %g and --trim-end %g leave %zu of "
                     "the %zu rows (the data run from t = %.17g to %.17g); "
                     "identify needs at least %d", pre, o->trim_start,
                     o->trim_end, i0 > i1 ? (size_t)0 : i1 - i0 + 1, d->n,
                     d->t[0], d->t[d->n - 1], FU_IDENT_MIN_ROWS);
        return FU_IDENT_BAD_OPTIONS;
    }
    const size_t n = i1 - i0 + 1;
    fr->rows = n;
    fr->t_first = d->t[i0];
    fr->t_last = d->t[i1];
    double *dt = malloc((n - 1) * sizeof *dt);
    unsigned char *cut = calloc(n, 1);
    if (dt == NULL || cut == NULL) {
        free(dt);
        free(cut);
        fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
        return FU_IDENT_NOMEM;
    }
    for (size_t i = 0; i + 1 < n; i++)
        dt[i] = d->t[i0 + i + 1] - d->t[i0 + i];
    const double h = median(n - 1, dt);
    free(dt);
    fr->h = h;
    const double w = rn->fw[f];
    const int swing = d->no_phi && o->swing_cutoff > 0.0;
    const char *opt = swing ? "--swing-cutoff" : "--cutoff";
    const double cut_hz = swing ? o->swing_cutoff : o->cutoff;
    if (w < 2.0 * FU_IDENT_MIN_SIDE * h) {
        free(cut);
        fu_error_set(err, "%s%s %g Hz is too high for samples %.3g s "
                     "apart: the filter's half-width %.3g s must hold %d "
                     "samples; use %s %.3g or lower", pre, opt, cut_hz,
                     h, w, 2 * FU_IDENT_MIN_SIDE, opt,
                     FU_IDENT_DIFF_NU / (2.0 * FU_IDENT_MIN_SIDE * h));
        return FU_IDENT_BAD_OPTIONS;
    }
    if (fr->t_last - fr->t_first <= 2.0 * w) {
        free(cut);
        fu_error_set(err, "%sthe data span %.3g s, no more than the "
                     "filter's window 2 W = %.3g s (%s %g Hz): no "
                     "sample can be differentiated; record longer or raise "
                     "%s", pre, fr->t_last - fr->t_first, 2.0 * w,
                     opt, cut_hz, opt);
        return FU_IDENT_NOT_IDENTIFIED;
    }
    if (find_jumps(rn, (int)f, i0, i1, cut) != 0) {
        free(cut);
        fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
        return FU_IDENT_NOMEM;
    }
    size_t start = 0;
    for (size_t i = 0; i < n; i++) {
        if (!cut[i] && i + 1 < n)
            continue;
        const size_t len = i - start + 1;
        if (len >= 2 * FU_IDENT_MIN_SIDE + 1
            && d->t[i0 + i] - d->t[i0 + start] > 2.0 * w) {
            if (add_segment(rn, (int)f, i0 + start, len) != 0) {
                free(cut);
                fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
                return FU_IDENT_NOMEM;
            }
            segment *g = &rn->seg[rn->nseg - 1];
            g->wv = fmin(w, fmax(FU_IDENT_VEL_SHRINK * w,
                                 (FU_IDENT_MIN_SIDE + 1) * h));
            differentiate(rn, g);
            if (integrate(rn, g) != 0) {
                free(cut);
                fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
                return FU_IDENT_NOMEM;
            }
            classify(rn, g);
        }
        start = i + 1;
    }
    free(cut);
    return FU_IDENT_OK;
}

/* The roles for these data: row 1's parameters unused with row 2 alone,
 * gamma (and a tied beta_s) unused when no recording has phi. */
static void set_roles(run *rn)
{
    fu_ident_result *r = rn->r;
    const fu_ident_options *o = rn->o;
    int any_phi = 0;
    for (size_t f = 0; f < rn->nd; f++)
        any_phi |= !rn->d[f].no_phi;
    for (int k = 0; k < FU_IDENT_NPAR; k++)
        r->role[k] = o->role[k];
    if (o->pendulum_only) {
        r->role[FU_IDENT_ALPHA] = FU_IDENT_UNUSED;
        r->role[FU_IDENT_TAU_C] = FU_IDENT_UNUSED;
        r->role[FU_IDENT_TAU_V] = FU_IDENT_UNUSED;
        if (!any_phi) {
            r->role[FU_IDENT_GAMMA] = FU_IDENT_UNUSED;
            if (r->role[FU_IDENT_BETA_S] == FU_IDENT_TIED)
                r->role[FU_IDENT_BETA_S] = FU_IDENT_UNUSED;
        }
    }
    r->nfree = 0;
    for (int k = 0; k < FU_IDENT_NPAR; k++)
        if (r->role[k] == FU_IDENT_FREE)
            r->free_index[r->nfree++] = k;
    rn->pend_friction = 0;
    for (int k = FU_IDENT_TAU_C_THETA; k <= FU_IDENT_B_THETA; k++)
        rn->pend_friction |= r->role[k] == FU_IDENT_FREE
                             || (r->role[k] == FU_IDENT_FIXED
                                 && o->fixed[k] != 0.0);
}

/* Builds and solves at `delay`; *score: the arm's residual RMS. */
static fu_ident_status attempt(run *rn, double delay, double *score,
                               fu_error *err)
{
    if (build_equations(rn, delay) != 0) {
        fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
        return FU_IDENT_NOMEM;
    }
    for (size_t f = 0; f < rn->nd; f++)
        for (int row = 0; row < 3; row++)
            rn->group_weight[f][row] = 1.0;
    fu_ident_status st = solve(rn, err);
    if (st == FU_IDENT_OK && rn->nd * 2 > 1) {
        /* weighted by each group's residual: a free swing's quiet
         * pendulum equations count for what they are worth beside a
         * driven run's noisy ones */
        int ok = 1;
        for (size_t f = 0; f < rn->nd; f++) {
            const fu_ident_file_result *fr = &rn->r->file[f];
            const double rms[3] = { 0.0, fr->rms_arm, fr->rms_pendulum };
            for (int row = 1; row < 3; row++)
                if (rms[row] > 0.0)
                    rn->group_weight[f][row] = 1.0 / rms[row];
                else if ((row == 1 ? fr->eq_arm : fr->eq_pendulum) > 0)
                    ok = 0;
        }
        if (ok)
            st = solve(rn, err);
    }
    *score = st == FU_IDENT_OK ? rn->r->rms_arm : INFINITY;
    return st;
}

/* The delay that minimises the arm's residual: a grid of half samples
 * from 0 to 4 samples, refined by a parabola through the best three. */
static fu_ident_status estimate_delay(run *rn, double *delay, fu_error *err)
{
    double h = INFINITY;
    for (size_t f = 0; f < rn->nd; f++)
        h = fmin(h, rn->r->file[f].h);
    enum { NGRID = 9 };
    double score[NGRID];
    int best = 0;
    for (int k = 0; k < NGRID; k++) {
        fu_error e2;
        fu_error_clear(&e2);
        const fu_ident_status st = attempt(rn, 0.5 * h * k, &score[k], &e2);
        if (st == FU_IDENT_NOMEM) {
            fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
            return st;
        }
        if (score[k] < score[best])
            best = k;
    }
    *delay = 0.5 * h * best;
    if (best > 0 && best < NGRID - 1 && isfinite(score[best - 1])
        && isfinite(score[best + 1])) {
        /* the residual's square is near quadratic in the delay */
        const double a = score[best - 1] * score[best - 1];
        const double b = score[best] * score[best];
        const double c = score[best + 1] * score[best + 1];
        const double den = a - 2.0 * b + c;
        if (den > 0.0)
            *delay += 0.5 * h * 0.5 * (a - c) / den;
    }
    if (best == NGRID - 1)
        warn(rn->r, "the input delay estimate reached the end of its "
             "search, 4 samples (%.3g s): give it with --delay", *delay);
    return FU_IDENT_OK;
}

fu_ident_status fu_ident_run_many(const fu_ident_data *d, size_t nd,
                                  const fu_ident_options *o,
                                  fu_ident_result *r, fu_error *err)
{
    memset(r, 0, sizeof *r);
    if (nd < 1 || nd > FU_IDENT_MAX_FILES) {
        fu_error_set(err, "%zu recordings: identify takes 1 to %d", nd,
                     FU_IDENT_MAX_FILES);
        return FU_IDENT_BAD_OPTIONS;
    }
    if (o->swing_cutoff > 0.0 && !(o->swing_eq_cutoff > 0.0
                                   && o->swing_eq_cutoff <= o->swing_cutoff)) {
        fu_error_set(err, "--swing-eq-cutoff %g Hz is not in (0, "
                     "--swing-cutoff %g Hz]", o->swing_eq_cutoff,
                     o->swing_cutoff);
        return FU_IDENT_BAD_OPTIONS;
    }
    if (!(o->eq_cutoff <= o->cutoff)) {
        fu_error_set(err, "--eq-cutoff %g Hz is above --cutoff %g Hz: the "
                     "filter on the equations must not be wider than the "
                     "differentiation's", o->eq_cutoff, o->cutoff);
        return FU_IDENT_BAD_OPTIONS;
    }
    run rn;
    memset(&rn, 0, sizeof rn);
    rn.d = d;
    rn.nd = nd;
    rn.o = o;
    rn.r = r;
    r->nfiles = nd;
    rn.w = FU_IDENT_DIFF_NU / o->cutoff;
    rn.w2 = FU_IDENT_AVG_NU / o->eq_cutoff;
    rn.spacing = FU_IDENT_SPACING / o->eq_cutoff;
    r->window = rn.w;
    r->avg_window = rn.w2;
    r->spacing = rn.spacing;
    for (size_t f = 0; f < nd; f++) {
        const int swing = d[f].no_phi && o->swing_cutoff > 0.0;
        const double c = swing ? o->swing_cutoff : o->cutoff;
        const double ec = swing ? o->swing_eq_cutoff : o->eq_cutoff;
        rn.fw[f] = FU_IDENT_DIFF_NU / c;
        rn.fw2[f] = FU_IDENT_AVG_NU / ec;
        rn.fsp[f] = FU_IDENT_SPACING / ec;
        rn.flag[f] = FU_IDENT_HAC_LAG * (2.0 * rn.fw[f] + rn.fw2[f]);
    }
    r->weight_theta = o->weight_theta;
    for (size_t f = 0; f < nd; f++) {
        if (d[f].input == FU_IDENT_IN_VOLTS && !(o->R_m > 0.0)
            && !o->pendulum_only) {
            char pre[300];
            fu_error_set(err, "%sthe recording gives the voltage u and no "
                         "motor is given: --scenario FILE (its [motor]) or "
                         "--motor R_m=OHM,k_t=NM_A,k_m=VS_RAD",
                         prefix(&rn, f, pre, sizeof pre));
            return FU_IDENT_BAD_OPTIONS;
        }
    }
    int any_input = 0;
    for (size_t f = 0; f < nd; f++)
        any_input |= d[f].input != FU_IDENT_IN_NONE && !d[f].no_phi;
    if (!any_input && !o->pendulum_only) {
        fu_error_set(err, "no recording has both phi and an input column "
                     "(tau_u, or u with a motor): the arm's equation needs "
                     "them; --pendulum-only uses the pendulum's alone");
        return FU_IDENT_BAD_OPTIONS;
    }
    set_roles(&rn);
    if (r->nfree == 0) {
        fu_error_set(err, "every parameter this identification uses is "
                     "fixed (--fix): there is nothing to identify; leave "
                     "at least one free");
        return FU_IDENT_BAD_OPTIONS;
    }
    rn.emf = o->R_m > 0.0 ? o->k_t * o->k_m / o->R_m : 0.0;
    rn.theta_shift = r->role[FU_IDENT_THETA_OFFSET] == FU_IDENT_FIXED
                     ? o->fixed[FU_IDENT_THETA_OFFSET] : 0.0;
    rn.y_gain = o->R_m > 0.0 ? o->k_t / o->R_m : 1.0;
    fu_ident_status st = FU_IDENT_OK;
    for (size_t f = 0; f < nd && st == FU_IDENT_OK; f++)
        st = prepare_file(&rn, f, err);
    if (st != FU_IDENT_OK)
        goto cleanup;
    for (size_t f = 0; f < nd; f++) {
        const fu_ident_file_result *fr = &r->file[f];
        r->rows += fr->rows;
        r->estimated += fr->estimated;
        r->slow += fr->slow;
        r->usable_arm += fr->usable_arm;
        r->usable_pendulum += fr->usable_pendulum;
        if (fr->jumps > 3)
            warn(r, "%s: %zu jumps in all (lost samples or glitches); the "
                 "data are split at each", data_name(&d[f]), fr->jumps);
    }
    r->t_first = r->file[0].t_first;
    r->t_last = r->file[0].t_last;
    st = FU_IDENT_NOT_IDENTIFIED;
    if (!o->pendulum_only && r->usable_arm == 0) {
        fu_error_set(err, "no sample of the arm's equation (row 1 of eq. "
                     "(44)) is usable: the arm is slow (|phidot| < %g rad/s, "
                     "--min-speed) or reverses in %.3g %% of the samples, "
                     "and never moves for longer than the filter's window "
                     "2 W = %.3g s; alpha, tau_c and tau_v cannot be "
                     "identified (and the pendulum's equation alone fixes "
                     "only delta/beta: --pendulum-only with --fix beta="
                     "VALUE): drive the arm harder",
                     o->min_speed, r->estimated ? 100.0 * (double)r->slow
                     / (double)r->estimated : 100.0, 2.0 * rn.w);
        goto cleanup;
    }
    unresolved_content(&rn);
    double delay = o->delay, score;
    if (o->delay_auto && !o->pendulum_only) {
        st = estimate_delay(&rn, &delay, err);
        if (st != FU_IDENT_OK)
            goto cleanup;
    }
    r->delay = delay;
    st = attempt(&rn, delay, &score, err);
    if (st == FU_IDENT_OK)
        st = check_noise_bias(r, err);
    if (st == FU_IDENT_OK)
        st = check_estimates(&rn, r, err);
    if (st == FU_IDENT_OK)
        warn_weak(&rn, r);

cleanup:
    free_run(&rn);
    if (st == FU_IDENT_NOT_IDENTIFIED)
        fu_error_set_code(err, FU_ERR_NOT_IDENTIFIED);
    return st;
}

fu_ident_status fu_ident_run(const fu_ident_data *d,
                             const fu_ident_options *o, fu_ident_result *r,
                             fu_error *err)
{
    return fu_ident_run_many(d, 1, o, r, err);
}
