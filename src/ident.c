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
 * - QR on unit-norm columns: the columns differ by orders of magnitude
 *   (sgn(phidot) ~ 1, phiddot ~ 10 rad/s^2); scaling makes the rank and
 *   condition tests meaningful and costs nothing in accuracy. */
#include "furuta/ident.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "furuta/ini.h"
#include "furuta/linalg.h"
#include "furuta/lsq.h"
#include "furuta/model.h"

static const double pi = 3.14159265358979323846;

/* The local fits' polynomial degree (step 1); FU_IDENT_DIFF_NU belongs to
 * it. NCOEF <= FU_LINALG_MAX. */
#define DEGREE 6
#define NCOEF (DEGREE + 1)

static const char *const param_names[FU_IDENT_NPAR] = {
    "alpha", "beta", "gamma", "delta", "tau_c", "tau_v",
};

const char *fu_ident_param_name(int k)
{
    return k >= 0 && k < FU_IDENT_NPAR ? param_names[k] : "?";
}

void fu_ident_default_options(fu_ident_options *o)
{
    o->cutoff = 15.0;
    o->eq_cutoff = 3.0;
    o->trim_start = 0.0;
    o->trim_end = 0.0;
    o->weight_theta = 1.0;
    o->min_speed = 0.05;
}

/* ---- reading DATA.csv ------------------------------------------------- */

enum { COL_T, COL_PHI, COL_THETA, COL_TAU, NREQ };
static const char *const required_names[NREQ] = { "t", "phi", "theta",
                                                  "tau_u" };

typedef struct reader {
    const char *name;
    fu_error *err;
    int line;
    int nfields;              /* from the header; 0 before it */
    int where[NREQ];          /* field index of each required column */
    size_t cap;
    fu_ident_data *d;
} reader;

static int grow(reader *rd)
{
    fu_ident_data *d = rd->d;
    if (d->n < rd->cap)
        return 0;
    const size_t cap = rd->cap ? 2 * rd->cap : 1024;
    double **cols[NREQ] = { &d->t, &d->phi, &d->theta, &d->tau };
    for (int c = 0; c < NREQ; c++) {
        double *p = realloc(*cols[c], cap * sizeof *p);
        if (p == NULL)
            return -1;
        *cols[c] = p;
    }
    rd->cap = cap;
    return 0;
}

/* Splits s at commas in place into fields[0..] (trimmed); returns the
 * count, or -1 beyond max. */
static int split_fields(char *s, char **fields, int max)
{
    int n = 0;
    for (;;) {
        char *comma = strchr(s, ',');
        if (comma)
            *comma = '\0';
        if (n == max)
            return -1;
        fields[n++] = fu_ini_trim(s);
        if (comma == NULL)
            return n;
        s = comma + 1;
    }
}

#define MAX_FIELDS 256

static int read_header(reader *rd, char *s)
{
    char *fields[MAX_FIELDS];
    char q[FU_INI_QUOTE_MAX];
    const int n = split_fields(s, fields, MAX_FIELDS);
    if (n < 0)
        return fu_error_at(rd->err, rd->name, rd->line, "the header has "
                           "more than %d columns", MAX_FIELDS);
    for (int c = 0; c < NREQ; c++)
        rd->where[c] = -1;
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < i; j++)
            if (strcmp(fields[i], fields[j]) == 0 && fields[i][0] != '\0')
                return fu_error_at(rd->err, rd->name, rd->line, "column "
                                   "'%s' appears twice in the header",
                                   fu_ini_quote(fields[i], q));
        for (int c = 0; c < NREQ; c++)
            if (strcmp(fields[i], required_names[c]) == 0)
                rd->where[c] = i;
    }
    for (int c = 0; c < NREQ; c++) {
        if (rd->where[c] < 0)
            return fu_error_at(rd->err, rd->name, rd->line, "the header "
                               "has no column '%s' (identify needs t, phi, "
                               "theta and tau_u, named in the first line)",
                               required_names[c]);
    }
    rd->nfields = n;
    rd->d->header_line = rd->line;
    return 0;
}

static int read_row(reader *rd, char *s)
{
    char *fields[MAX_FIELDS];
    char q[FU_INI_QUOTE_MAX];
    const int n = split_fields(s, fields, MAX_FIELDS);
    if (n < 0)
        return fu_error_at(rd->err, rd->name, rd->line, "more than %d "
                           "fields, but the header (line %d) names %d",
                           MAX_FIELDS, rd->d->header_line, rd->nfields);
    if (n != rd->nfields)
        return fu_error_at(rd->err, rd->name, rd->line, "%d fields, but the "
                           "header (line %d) names %d", n,
                           rd->d->header_line, rd->nfields);
    double v[NREQ];
    for (int c = 0; c < NREQ; c++) {
        const char *text = fields[rd->where[c]];
        const char *why = fu_ini_parse_real(text, &v[c]);
        if (why != NULL)
            return *text == '\0'
                   ? fu_error_at(rd->err, rd->name, rd->line, "%s: %s",
                                 required_names[c], why)
                   : fu_error_at(rd->err, rd->name, rd->line, "%s = %s: %s",
                                 required_names[c], fu_ini_quote(text, q),
                                 why);
    }
    /* an angle beyond 1e9 rad is no measurement, and unwrapping such
     * values would overflow to inf (found by tests/fuzz) */
    for (int c = COL_PHI; c <= COL_THETA; c++) {
        if (fabs(v[c]) > FU_IDENT_MAX_ANGLE)
            return fu_error_at(rd->err, rd->name, rd->line, "%s = %s: not an "
                               "angle (|%s| > %g rad)", required_names[c],
                               fu_ini_quote(fields[rd->where[c]], q),
                               required_names[c], FU_IDENT_MAX_ANGLE);
    }
    fu_ident_data *d = rd->d;
    if (d->n > 0 && !(v[COL_T] > d->t[d->n - 1]))
        return fu_error_at(rd->err, rd->name, rd->line, "t = %s is not "
                           "after the previous row's t = %.17g (times must "
                           "increase strictly)", fu_ini_quote(fields[
                           rd->where[COL_T]], q), d->t[d->n - 1]);
    if (grow(rd) != 0)
        return fu_error_code_at(rd->err, FU_ERR_NOMEM, rd->name, rd->line,
                                "out of memory");
    d->t[d->n] = v[COL_T];
    d->phi[d->n] = v[COL_PHI];
    d->theta[d->n] = v[COL_THETA];
    d->tau[d->n] = v[COL_TAU];
    d->n++;
    return 0;
}

/* Angles logged modulo 2 pi jump by about 2 pi where they wrap: a jump of
 * more than pi between two rows is taken as one. */
static long unwrap(size_t n, double *x)
{
    long count = 0;
    double shift = 0.0, prev = 0.0;
    for (size_t i = 0; i < n; i++) {
        const double raw = x[i];
        if (i > 0) {
            const double jump = raw + shift - prev;
            if (fabs(jump) > pi) {
                shift -= 2.0 * pi * nearbyint(jump / (2.0 * pi));
                count++;
            }
        }
        x[i] = raw + shift;
        prev = x[i];
    }
    return count;
}

int fu_ident_read(FILE *in, const char *name, fu_ident_data *d,
                  fu_error *err)
{
    reader rd;
    memset(&rd, 0, sizeof rd);
    rd.name = name;
    rd.err = err;
    rd.d = d;
    memset(d, 0, sizeof *d);
    char *buf = NULL;
    size_t cap = 0;
    int rc = -1;
    for (;;) {
        const int got = fu_ini_read_line(in, &buf, &cap, name, rd.line + 1,
                                         err);
        if (got < 0)
            goto cleanup;
        if (got == 0)
            break;
        rd.line++;
        char *s = buf;
        if (rd.line == 1 && strncmp(s, "\xEF\xBB\xBF", 3) == 0)
            s += 3;
        s = fu_ini_trim(s);
        if (*s == '\0' || *s == '#')
            continue;
        if ((rd.nfields == 0 ? read_header(&rd, s) : read_row(&rd, s)) != 0)
            goto cleanup;
    }
    if (rd.nfields == 0) {
        fu_error_at(err, name, rd.line, "no header line (identify needs a "
                    "CSV whose first line names the columns t, phi, theta, "
                    "tau_u)");
        goto cleanup;
    }
    if (d->n < FU_IDENT_MIN_ROWS) {
        fu_error_at(err, name, rd.line, "%zu data row%s; identify needs at "
                    "least %d", d->n, d->n == 1 ? "" : "s",
                    FU_IDENT_MIN_ROWS);
        goto cleanup;
    }
    d->unwrapped = unwrap(d->n, d->phi) + unwrap(d->n, d->theta);
    rc = 0;

cleanup:
    free(buf);
    if (rc != 0)
        fu_ident_data_free(d);
    return rc;
}

int fu_ident_load(const char *path, fu_ident_data *d, fu_error *err)
{
    if (strcmp(path, "-") == 0)
        return fu_ident_read(stdin, "<stdin>", d, err);
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        memset(d, 0, sizeof *d);
        return fu_error_at(err, path, 0, "cannot open: %s", strerror(errno));
    }
    const int rc = fu_ident_read(f, path, d, err);
    fclose(f);
    return rc;
}

void fu_ident_data_free(fu_ident_data *d)
{
    free(d->t);
    free(d->phi);
    free(d->theta);
    free(d->tau);
    memset(d, 0, sizeof *d);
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

/* ---- the work arrays --------------------------------------------------- */

enum { S_PHI, S_PHID, S_PHIDD, S_TH, S_THD, S_THDD, S_TAU, NSERIES };

typedef struct work {
    size_t n;
    const double *t;
    /* smoothed signals and derivatives of each set (the even and odd sets
     * only S_PHID .. S_THDD) */
    double *s[NSETS][NSERIES];
    unsigned char *ok, *slow, *fast, *edge, *use1, *use2;
    double *dist;
    double *a, *y;                /* the least-squares problem */
    size_t m;
    /* sum over the equations of d d^T, d = the difference of an equation
     * built from the even and from the odd samples */
    double dd[FU_IDENT_NPAR][FU_IDENT_NPAR];
} work;

static void free_work(work *wk)
{
    for (int set = 0; set < NSETS; set++)
        for (int k = 0; k < NSERIES; k++)
            free(wk->s[set][k]);
    free(wk->ok);
    free(wk->slow);
    free(wk->fast);
    free(wk->edge);
    free(wk->use1);
    free(wk->use2);
    free(wk->dist);
    free(wk->a);
    free(wk->y);
}

static int alloc_work(work *wk, size_t n)
{
    memset(wk, 0, sizeof *wk);
    wk->n = n;
    for (int set = 0; set < NSETS; set++)
        for (int k = 0; k < NSERIES; k++)
            if ((set == SET_ALL || (k != S_PHI && k != S_TAU))
                && (wk->s[set][k] = calloc(n, sizeof(double))) == NULL)
                return -1;
    unsigned char **flags[] = { &wk->ok, &wk->slow, &wk->fast, &wk->edge,
                                &wk->use1, &wk->use2 };
    for (size_t k = 0; k < sizeof flags / sizeof flags[0]; k++)
        if ((*flags[k] = calloc(n, 1)) == NULL)
            return -1;
    if ((wk->dist = calloc(n, sizeof(double))) == NULL)
        return -1;
    return 0;
}

void fu_ident_regressor(int row, double phidot, double phiddot, double theta,
                        double thetadot, double thetaddot, double sgn,
                        double tau_u, double a[FU_IDENT_NPAR], double *y)
{
    const double s = sin(theta), c = cos(theta);
    if (row == 1) {
        a[0] = phiddot;
        a[1] = s * s * phiddot + 2.0 * c * s * phidot * thetadot;
        a[2] = c * thetaddot - s * thetadot * thetadot;
        a[3] = 0.0;
        a[4] = sgn;
        a[5] = phidot;
        *y = tau_u;
    } else {
        a[0] = 0.0;
        a[1] = thetaddot - c * s * phidot * phidot;
        a[2] = c * phiddot;
        a[3] = -s;
        a[4] = 0.0;
        a[5] = 0.0;
        *y = 0.0;
    }
}

/* Regressor row `row` (1 or 2) at sample i from the fits of `set`: a[0..5]
 * and y (eq. 44). sgn(phidot) and y always come from all samples. */
static void regressor(const work *wk, int set, int row, size_t i, double *a,
                      double *y)
{
    double *const *f = wk->s[set];
    const double sgn = wk->s[SET_ALL][S_PHID][i] > 0.0 ? 1.0 : -1.0;
    fu_ident_regressor(row, f[S_PHID][i], f[S_PHIDD][i], f[S_TH][i],
                       f[S_THD][i], f[S_THDD][i], sgn,
                       wk->s[SET_ALL][S_TAU][i], a, y);
}

/* ---- the run ----------------------------------------------------------- */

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

/* The median spacing of t[0..n-1] (n >= 2). */
static int median_spacing(size_t n, const double *t, double *h)
{
    double *dt = malloc((n - 1) * sizeof *dt);
    if (dt == NULL)
        return -1;
    for (size_t i = 0; i + 1 < n; i++)
        dt[i] = t[i + 1] - t[i];
    qsort(dt, n - 1, sizeof *dt, compare_doubles);
    *h = dt[(n - 1) / 2];
    free(dt);
    return 0;
}

/* Steps 2: slow samples, edges, and the usable samples of each row. */
static void classify(work *wk, double w, double min_speed, fu_ident_result *r)
{
    const size_t n = wk->n;
    const double *phid = wk->s[SET_ALL][S_PHID];
    size_t prev = n;   /* the previous sample with an estimate */
    for (size_t i = 0; i < n; i++) {
        if (!wk->ok[i])
            continue;
        if (fabs(phid[i]) < min_speed)
            wk->slow[i] = 1;
        if (prev < n && (phid[prev] > 0.0) != (phid[i] > 0.0))
            wk->slow[prev] = wk->slow[i] = 1;
        prev = i;
    }
    for (size_t i = 0; i < n; i++) {
        wk->fast[i] = wk->ok[i] && !wk->slow[i];
        r->slow += wk->slow[i];
        r->estimated += wk->ok[i];
    }
    /* row 1: no slow sample within w */
    distance_to_marked(n, wk->t, wk->slow, wk->dist);
    for (size_t i = 0; i < n; i++)
        wk->use1[i] = wk->ok[i] && wk->dist[i] > w;
    /* row 2: no edge of a slow stretch within w */
    distance_to_marked(n, wk->t, wk->fast, wk->dist);
    for (size_t i = 0; i < n; i++)
        wk->edge[i] = wk->slow[i] && wk->dist[i] <= w;
    distance_to_marked(n, wk->t, wk->edge, wk->dist);
    for (size_t i = 0; i < n; i++) {
        wk->use2[i] = wk->ok[i] && wk->dist[i] > w;
        r->usable_arm += wk->use1[i];
        r->usable_pendulum += wk->use2[i];
    }
}

/* Step 3 for one row: the equations, spaced `spacing` apart, each the
 * biweight average (half-width w2) of the row's usable samples about it.
 * Appends to wk->a (column-major, column stride cap) and wk->y from wk->m
 * on, and adds d d^T to wk->dd, d the same equation from the even-sample
 * fits minus that from the odd-sample fits; returns the count added. */
static size_t add_equations(work *wk, int row, const unsigned char *use,
                            double w2, double spacing, double weight,
                            size_t cap)
{
    const size_t n = wk->n;
    const double *t = wk->t;
    size_t added = 0, lo = 0, hi = 0;
    double last = -INFINITY;
    for (size_t i = 0; i < n; i++) {
        if (!use[i] || t[i] - last < spacing)
            continue;
        last = t[i];
        while (t[i] - t[lo] >= w2)
            lo++;
        if (hi < i)
            hi = i;
        while (hi + 1 < n && t[hi + 1] - t[i] < w2)
            hi++;
        double sum[NSETS][FU_IDENT_NPAR] = { { 0 } }, ysum = 0.0;
        double ksum = 0.0;
        for (size_t j = lo; j <= hi; j++) {
            if (!use[j])
                continue;
            const double k = biweight((t[j] - t[i]) / w2);
            for (int set = 0; set < NSETS; set++) {
                double a[FU_IDENT_NPAR], y;
                regressor(wk, set, row, j, a, &y);
                for (int q = 0; q < FU_IDENT_NPAR; q++)
                    sum[set][q] += k * a[q];
                if (set == SET_ALL)
                    ysum += k * y;
            }
            ksum += k;
        }
        const size_t e = wk->m + added;
        double d[FU_IDENT_NPAR];
        for (int q = 0; q < FU_IDENT_NPAR; q++) {
            wk->a[(size_t)q * cap + e] = weight * sum[SET_ALL][q] / ksum;
            d[q] = weight * (sum[SET_EVEN][q] - sum[SET_ODD][q]) / ksum;
        }
        for (int q = 0; q < FU_IDENT_NPAR; q++)
            for (int r = 0; r < FU_IDENT_NPAR; r++)
                wk->dd[q][r] += d[q] * d[r];
        wk->y[e] = weight * ysum / ksum;
        added++;
    }
    return added;
}

/* Step 1 for all samples and for the even and odd ones alone, on the data
 * rows from `first` on. */
static void differentiate(work *wk, const fu_ident_data *d, size_t first,
                          double w)
{
    const double *xs[3] = { d->phi + first, d->theta + first,
                            d->tau + first };
    memset(wk->ok, 1, wk->n);
    for (int set = 0; set < NSETS; set++) {
        double *const *f = wk->s[set];
        double *out[3][3] = {
            { f[S_PHI], f[S_PHID], f[S_PHIDD] },
            { f[S_TH], f[S_THD], f[S_THDD] },
            { f[S_TAU], NULL, NULL },
        };
        smooth_many(wk->n, wk->t, xs, set == SET_ALL ? 3 : 2, set, w, out,
                    wk->ok);
    }
}

/* Step 3 for both rows: wk->a (column-major, stride wk->m) and wk->y. */
static fu_ident_status build_equations(work *wk, const fu_ident_options *o,
                                       fu_ident_result *r, fu_error *err)
{
    const size_t cap = r->usable_arm + r->usable_pendulum;
    wk->a = malloc(cap * FU_IDENT_NPAR * sizeof *wk->a);
    wk->y = malloc(cap * sizeof *wk->y);
    if (wk->a == NULL || wk->y == NULL) {
        fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
        return FU_IDENT_NOMEM;
    }
    r->eq_arm = add_equations(wk, 1, wk->use1, r->avg_window, r->spacing,
                              1.0, cap);
    wk->m = r->eq_arm;
    r->eq_pendulum = add_equations(wk, 2, wk->use2, r->avg_window,
                                   r->spacing, o->weight_theta, cap);
    wk->m += r->eq_pendulum;
    if (wk->m < 2 * FU_IDENT_NPAR) {
        fu_error_set(err, "only %zu equations (%zu of the arm, %zu of the "
                     "pendulum, one every %.3g s of usable data) for %d "
                     "parameters: record longer", wk->m, r->eq_arm,
                     r->eq_pendulum, r->spacing, FU_IDENT_NPAR);
        return FU_IDENT_NOT_IDENTIFIED;
    }
    /* the columns contiguous, stride m, as fu_lsq_qr wants them (moving
     * down, column q never overwrites a column not yet moved) */
    if (wk->m < cap)
        for (int q = 1; q < FU_IDENT_NPAR; q++)
            memmove(wk->a + (size_t)q * wk->m, wk->a + (size_t)q * cap,
                    wk->m * sizeof *wk->a);
    return FU_IDENT_OK;
}

/* Data rows [*first, *last] after trimming. */
static fu_ident_status trim(const fu_ident_data *d, const fu_ident_options *o,
                            size_t *first, size_t *last, fu_error *err)
{
    const double t0 = d->t[0] + o->trim_start;
    const double t1 = d->t[d->n - 1] - o->trim_end;
    size_t i0 = 0, i1 = d->n - 1;
    while (i0 < d->n && d->t[i0] < t0)
        i0++;
    while (i1 > 0 && d->t[i1] > t1)
        i1--;
    if (i0 > i1 || i1 - i0 + 1 < FU_IDENT_MIN_ROWS) {
        fu_error_set(err, "--trim-start %g and --trim-end %g leave %zu of "
                     "the %zu rows (the data run from t = %.17g to %.17g); "
                     "identify needs at least %d", o->trim_start,
                     o->trim_end, i0 > i1 ? (size_t)0 : i1 - i0 + 1, d->n,
                     d->t[0], d->t[d->n - 1], FU_IDENT_MIN_ROWS);
        return FU_IDENT_BAD_OPTIONS;
    }
    *first = i0;
    *last = i1;
    return FU_IDENT_OK;
}

/* The parameters in the combination that the data do not determine: the
 * right singular vector of a (near) zero singular value. */
static void name_null_direction(const double *v, int k, char *buf,
                                size_t size)
{
    buf[0] = '\0';
    for (int j = 0; j < FU_IDENT_NPAR; j++) {
        if (fabs(v[j * FU_IDENT_NPAR + k]) >= 0.1) {
            const size_t len = strlen(buf);
            snprintf(buf + len, size - len, "%s%s", len ? ", " : "",
                     param_names[j]);
        }
    }
}

/* Scales the columns of wk->a to unit norm (scale[q] = 1 / norm, 1 for a
 * zero column, flagged in zero[q]). */
static void scale_columns(work *wk, double *scale, int *zero)
{
    const size_t m = wk->m;
    for (int q = 0; q < FU_IDENT_NPAR; q++) {
        double *col = wk->a + (size_t)q * m;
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
 * parameters the data do not determine. */
static fu_ident_status check_rank(const fu_ident_result *r, const double *v,
                                  const int *zero, fu_error *err)
{
    char names[128] = "", more[128], zeros[128] = "";
    for (int k = 0; k < FU_IDENT_NPAR; k++) {
        if (r->sv[k] < FU_IDENT_RANK_TOL * r->sv[0]) {
            name_null_direction(v, k, more, sizeof more);
            const size_t len = strlen(names);
            snprintf(names + len, sizeof names - len, "%s%s",
                     len ? "; " : "", more);
        }
        if (zero[k]) {
            const size_t len = strlen(zeros);
            snprintf(zeros + len, sizeof zeros - len, "%s%s",
                     len ? ", " : "", param_names[k]);
        }
    }
    if (names[0] == '\0')
        return FU_IDENT_OK;
    fu_error_set(err, "the data do not determine %s (condition number "
                 "%.3g%s%s%s): the motion does not excite %s", names,
                 r->cond, zeros[0] ? "; the columns of " : "", zeros,
                 zeros[0] ? " are 0" : "",
                 strchr(names, ',') || strchr(names, ';')
                 ? "these parameters separately" : "this parameter");
    return FU_IDENT_NOT_IDENTIFIED;
}

/* Errors in variables: E[p] = p - (A^T A)^-1 N p to first order, N the
 * noise's sum of squares in the columns, estimated as dd / 4 (ident.h,
 * step 4). In the scaled coordinates z, with the factor R of A. */
static void noise_bias(const work *wk, const double *rr, const double *z,
                       const double *scale, fu_ident_result *r)
{
    double np[FU_IDENT_NPAR], b[FU_IDENT_NPAR];
    for (int q = 0; q < FU_IDENT_NPAR; q++) {
        np[q] = 0.0;
        for (int k = 0; k < FU_IDENT_NPAR; k++)
            np[q] += 0.25 * wk->dd[q][k] * scale[q] * scale[k] * z[k];
    }
    if (fu_lsq_solve_rtr(FU_IDENT_NPAR, rr, np, b) != 0)
        return;
    for (int q = 0; q < FU_IDENT_NPAR; q++)
        r->bias[q] = -b[q] * scale[q];
}

/* Step 4: the least squares on wk->a (m x 6, column-major) and wk->y,
 * both destroyed. */
static fu_ident_status solve(work *wk, fu_ident_result *r, fu_error *err)
{
    const size_t m = wk->m;
    double scale[FU_IDENT_NPAR];
    int zero[FU_IDENT_NPAR];
    double rr[FU_IDENT_NPAR * FU_IDENT_NPAR], v[FU_IDENT_NPAR * FU_IDENT_NPAR];
    double z[FU_IDENT_NPAR], d[FU_IDENT_NPAR];
    fu_ident_status st = FU_IDENT_NOT_IDENTIFIED;

    double ymax = 0.0;
    for (size_t i = 0; i < m; i++)
        ymax = fmax(ymax, fabs(wk->y[i]));
    if (!(ymax > 0.0)) {
        fu_error_set(err, "tau_u is 0 in every sample used: the equations "
                     "are homogeneous and fix the parameters only up to a "
                     "common factor (record a run driven by a known, "
                     "non-zero torque)");
        return st;
    }
    scale_columns(wk, scale, zero);
    /* copies for the residuals: the QR overwrites a and y */
    double *a0 = malloc(m * FU_IDENT_NPAR * sizeof *a0);
    double *y0 = malloc(m * sizeof *y0);
    if (a0 == NULL || y0 == NULL) {
        st = FU_IDENT_NOMEM;
        fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
        goto cleanup;
    }
    memcpy(a0, wk->a, m * FU_IDENT_NPAR * sizeof *a0);
    memcpy(y0, wk->y, m * sizeof *y0);
    fu_lsq_qr((int)m, FU_IDENT_NPAR, wk->a, wk->y, rr);
    if (fu_lsq_svd(FU_IDENT_NPAR, rr, r->sv, v) != 0) {
        fu_error_set(err, "the singular value decomposition of R did not "
                     "converge");
        goto cleanup;
    }
    r->cond = r->sv[FU_IDENT_NPAR - 1] > 0.0
              ? r->sv[0] / r->sv[FU_IDENT_NPAR - 1] : INFINITY;
    if (check_rank(r, v, zero, err) != FU_IDENT_OK)
        goto cleanup;
    if (fu_lsq_solve_r(FU_IDENT_NPAR, rr, wk->y, z) != 0
        || fu_lsq_inverse_diag(FU_IDENT_NPAR, rr, d) != 0) {
        fu_error_set(err, "the least-squares problem is singular");
        goto cleanup;
    }
    double rss = 0.0, rss1 = 0.0;
    for (size_t i = 0; i < m; i++) {
        double e = y0[i];
        for (int q = 0; q < FU_IDENT_NPAR; q++)
            e -= a0[(size_t)q * m + i] * z[q];
        rss += e * e;
        if (i < r->eq_arm)
            rss1 += e * e;
    }
    const double s2 = rss / (double)(m - FU_IDENT_NPAR);
    for (int q = 0; q < FU_IDENT_NPAR; q++) {
        r->p[q] = r->raw[q] = z[q] * scale[q];
        r->se[q] = sqrt(s2 * d[q]) * scale[q];
    }
    noise_bias(wk, rr, z, scale, r);
    r->rms = sqrt(rss / (double)m);
    r->rms_arm = sqrt(rss1 / (double)r->eq_arm);
    /* row 2 is weighted: its residual in N m */
    r->rms_pendulum = r->eq_pendulum > 0
                      ? sqrt((rss - rss1) / (double)r->eq_pendulum)
                        / r->weight_theta : 0.0;
    st = FU_IDENT_OK;

cleanup:
    free(y0);
    free(a0);
    return st;
}

/* The estimates must make a scenario furuta-sim accepts. */
static fu_ident_status check_estimates(fu_ident_result *r, fu_error *err)
{
    const fu_params p = { r->p[0], r->p[1], r->p[2], r->p[3], r->p[1] };
    const char *why = fu_model_check(&p);
    if (why != NULL) {
        fu_error_set(err, "the estimates alpha = %.6g, beta = %.6g, "
                     "gamma = %.6g, delta = %.6g are not a pendulum (%s): "
                     "the data do not fit the model", p.alpha, p.beta,
                     p.gamma, p.delta, why);
        return FU_IDENT_NOT_IDENTIFIED;
    }
    for (int q = 4; q < FU_IDENT_NPAR; q++) {
        if (r->p[q] >= 0.0)
            continue;
        if (r->p[q] < -3.0 * r->se[q]) {
            fu_error_set(err, "%s = %.6g (standard error %.3g) is negative: "
                         "the data do not fit Coulomb + viscous friction "
                         "(eq. 42) on the arm and none on the pendulum",
                         param_names[q], r->p[q], r->se[q]);
            return FU_IDENT_NOT_IDENTIFIED;
        }
        warn(r, "%s = %.3g is negative but within 3 standard errors "
             "(%.3g) of 0: written as 0", param_names[q], r->p[q], r->se[q]);
        r->p[q] = 0.0;
    }
    return FU_IDENT_OK;
}

/* The noise's bias (step 4) as a fraction of the estimate: beyond
 * FU_IDENT_BIAS_FAIL the values are refused, beyond FU_IDENT_BIAS_WARN
 * flagged. */
static fu_ident_status check_noise_bias(fu_ident_result *r, fu_error *err)
{
    char list[256] = "";
    double worst = 0.0;
    for (int q = 0; q < FU_IDENT_NPAR; q++) {
        const double rel = r->bias[q] / fabs(r->raw[q]);
        if (!(fabs(rel) <= FU_IDENT_BIAS_FAIL)) {
            const size_t len = strlen(list);
            snprintf(list + len, sizeof list - len, "%s%s %+.3g %%",
                     len ? ", " : "", param_names[q], 100.0 * rel);
            worst = fmax(worst, fabs(rel));
        }
    }
    if (list[0] != '\0') {
        fu_error_set(err, "the noise in the measured angles biases the "
                     "estimates by up to %.3g %% (%s; errors in variables): "
                     "the motion is too weak for the noise; drive the arm "
                     "harder, record longer or lower --eq-cutoff",
                     100.0 * worst, list);
        return FU_IDENT_NOT_IDENTIFIED;
    }
    return FU_IDENT_OK;
}

static void warn_weak(fu_ident_result *r)
{
    for (int q = 0; q < FU_IDENT_NPAR; q++) {
        const double rel = r->bias[q] / fabs(r->raw[q]);
        if (!(fabs(rel) <= FU_IDENT_BIAS_WARN))
            warn(r, "%s is biased by the noise in the angles by about "
                 "%+.3g %% (errors in variables; lower --eq-cutoff, or "
                 "drive the arm harder)", param_names[q], 100.0 * rel);
    }
    for (int q = 0; q < FU_IDENT_NPAR; q++) {
        const double rse = r->se[q] / fabs(r->raw[q]);
        if (!(rse <= FU_IDENT_WEAK_RSE))
            warn(r, "%s is poorly determined: standard error %.3g, %.3g %% "
                 "of the estimate (the data excite it weakly)",
                 param_names[q], r->se[q], 100.0 * rse);
    }
    if (r->cond > FU_IDENT_ILL_COND)
        warn(r, "the regressor is ill-conditioned (condition number %.3g): "
             "the data hardly separate some parameters", r->cond);
}

fu_ident_status fu_ident_run(const fu_ident_data *d,
                             const fu_ident_options *o, fu_ident_result *r,
                             fu_error *err)
{
    memset(r, 0, sizeof *r);
    size_t first, last;
    if (!(o->eq_cutoff <= o->cutoff)) {
        fu_error_set(err, "--eq-cutoff %g Hz is above --cutoff %g Hz: the "
                     "filter on the equations must not be wider than the "
                     "differentiation's", o->eq_cutoff, o->cutoff);
        return FU_IDENT_BAD_OPTIONS;
    }
    fu_ident_status st = trim(d, o, &first, &last, err);
    if (st != FU_IDENT_OK)
        return st;
    const size_t n = last - first + 1;
    const double *t = d->t + first;
    r->rows = n;
    r->t_first = t[0];
    r->t_last = t[n - 1];
    const double w = FU_IDENT_DIFF_NU / o->cutoff;
    r->window = w;
    r->weight_theta = o->weight_theta;
    r->avg_window = FU_IDENT_AVG_NU / o->eq_cutoff;
    r->spacing = FU_IDENT_SPACING / o->eq_cutoff;

    work wk;
    double h;
    st = FU_IDENT_NOMEM;
    if (alloc_work(&wk, n) != 0 || median_spacing(n, t, &h) != 0) {
        fu_error_code_set(err, FU_ERR_NOMEM, "out of memory");
        goto cleanup;
    }
    wk.t = t;
    st = FU_IDENT_BAD_OPTIONS;
    if (w < 2.0 * FU_IDENT_MIN_SIDE * h) {
        fu_error_set(err, "--cutoff %g Hz is too high for samples %.3g s "
                     "apart: the filter's half-width %.3g s must hold %d "
                     "samples; use --cutoff %.3g or lower", o->cutoff, h, w,
                     2 * FU_IDENT_MIN_SIDE,
                     FU_IDENT_DIFF_NU / (2.0 * FU_IDENT_MIN_SIDE * h));
        goto cleanup;
    }
    st = FU_IDENT_NOT_IDENTIFIED;
    if (t[n - 1] - t[0] <= 2.0 * w) {
        fu_error_set(err, "the data span %.3g s, no more than the filter's "
                     "window 2 W = %.3g s (--cutoff %g Hz): no sample can be "
                     "differentiated; record longer or raise --cutoff",
                     t[n - 1] - t[0], 2.0 * w, o->cutoff);
        goto cleanup;
    }

    differentiate(&wk, d, first, w);
    classify(&wk, w, o->min_speed, r);
    if (r->usable_arm == 0) {
        fu_error_set(err, "no sample of the arm's equation (row 1 of eq. "
                     "(44)) is usable: the arm is slow (|phidot| < %g rad/s, "
                     "--min-speed) or reverses in %.3g %% of the samples, "
                     "and never moves for longer than the filter's window "
                     "2 W = %.3g s; alpha, tau_c and tau_v cannot be "
                     "identified (and the pendulum's equation alone fixes "
                     "only delta/beta): drive the arm harder",
                     o->min_speed, r->estimated ? 100.0 * (double)r->slow
                     / (double)r->estimated : 100.0, 2.0 * w);
        goto cleanup;
    }
    st = build_equations(&wk, o, r, err);
    if (st == FU_IDENT_OK)
        st = solve(&wk, r, err);
    if (st == FU_IDENT_OK)
        st = check_noise_bias(r, err);
    if (st == FU_IDENT_OK)
        st = check_estimates(r, err);
    if (st == FU_IDENT_OK)
        warn_weak(r);

cleanup:
    free_work(&wk);
    if (st == FU_IDENT_NOT_IDENTIFIED)
        fu_error_set_code(err, FU_ERR_NOT_IDENTIFIED);
    return st;
}
