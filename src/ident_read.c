/* Reading identify's recordings, DATA.csv (see fu_ident_read in
 * furuta/ident.h): the header's columns, the rows, unwrapping and the
 * degrees check. The lines, comments, numbers and time order come from the
 * CSV reader (csvread.h) that the table input shares. */
#include "furuta/ident.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "furuta/ini.h"

#include "csvread.h"
#include "mathconst.h"

enum { COL_T, COL_PHI, COL_THETA, COL_TAU, COL_U, NCOLS };
static const char *const column_names[NCOLS] = { "t", "phi", "theta",
                                                 "tau_u", "u" };

typedef struct reader {
    fu_csvread csv;           /* the lines, their numbers, err */
    const fu_ident_read_options *ro;
    int nfields;              /* from the header; 0 before it */
    int where[NCOLS];         /* field index of each column, or -1 */
    int input_col;            /* COL_TAU, COL_U or -1 */
    size_t cap;
    fu_ident_data *d;
} reader;

static int grow(reader *rd)
{
    fu_ident_data *d = rd->d;
    if (d->n < rd->cap)
        return 0;
    const size_t cap = rd->cap ? 2 * rd->cap : 1024;
    double **cols[4] = { &d->t, &d->phi, &d->theta, &d->tau };
    for (int c = 0; c < 4; c++) {
        if (c == 3 && rd->input_col < 0)
            continue;
        double *p = realloc(*cols[c], cap * sizeof *p);
        if (p == NULL)
            return -1;
        *cols[c] = p;
    }
    int *l = realloc(d->line, cap * sizeof *l);
    if (l == NULL)
        return -1;
    d->line = l;
    rd->cap = cap;
    return 0;
}

#define MAX_FIELDS 256

static int missing_column(reader *rd, int c)
{
    return fu_error_at(rd->csv.err, rd->csv.name,
                           rd->csv.line, "the header has no "
                       "column '%s' (identify needs t, phi, theta and "
                       "tau_u, named in the first line)", column_names[c]);
}

static int read_header(reader *rd, char *s)
{
    char *fields[MAX_FIELDS];
    char q[FU_INI_QUOTE_MAX];
    const fu_ident_read_options *ro = rd->ro;
    const int n = fu_csvread_split(s, fields, MAX_FIELDS);
    if (n < 0)
        return fu_error_at(rd->csv.err, rd->csv.name,
                           rd->csv.line, "the header has "
                           "more than %d columns", MAX_FIELDS);
    for (int c = 0; c < NCOLS; c++)
        rd->where[c] = -1;
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < i; j++)
            if (strcmp(fields[i], fields[j]) == 0 && fields[i][0] != '\0')
                return fu_error_at(rd->csv.err, rd->csv.name,
                           rd->csv.line, "column "
                                   "'%s' appears twice in the header",
                                   fu_ini_quote(fields[i], q));
        for (int c = 0; c < NCOLS; c++)
            if (strcmp(fields[i], column_names[c]) == 0)
                rd->where[c] = i;
    }
    if (ro->rate > 0.0 && rd->where[COL_T] >= 0)
        return fu_error_at(rd->csv.err, rd->csv.name,
                           rd->csv.line, "the header has a "
                           "column 't', and --rate was given: time stamps "
                           "or a rate, not both (drop --rate)");
    if (ro->rate <= 0.0 && rd->where[COL_T] < 0)
        return fu_error_at(rd->csv.err, rd->csv.name,
                           rd->csv.line, "the header has no "
                           "column 't' (identify needs t, phi, theta and "
                           "tau_u, named in the first line; a log without "
                           "time stamps needs --rate HZ)");
    if (rd->where[COL_THETA] < 0)
        return missing_column(rd, COL_THETA);
    if (rd->where[COL_PHI] < 0 && ro->need_phi)
        return fu_error_at(rd->csv.err, rd->csv.name,
                           rd->csv.line, "the header has no "
                           "column 'phi' (identify needs t, phi, theta and "
                           "tau_u, named in the first line; with the arm "
                           "locked, --pendulum-only reads phi as 0)");
    rd->input_col = -1;
    if (ro->need_input) {
        if (ro->volts) {
            if (rd->where[COL_U] < 0)
                return fu_error_at(rd->csv.err, rd->csv.name,
                           rd->csv.line, "the header "
                                   "has no column 'u' (the motor's voltage, "
                                   "which identify reads when the motor is "
                                   "given)");
            rd->input_col = COL_U;
        } else if (rd->where[COL_TAU] < 0) {
            if (rd->where[COL_U] >= 0)
                return fu_error_at(rd->csv.err, rd->csv.name,
                           rd->csv.line, "the header "
                                   "has a column 'u' (the motor's voltage) "
                                   "but no 'tau_u': give the motor's "
                                   "constants, --scenario FILE (its [motor] "
                                   "section) or --motor R_m=OHM,k_t=NM_A,"
                                   "k_m=VS_RAD, to use u");
            return missing_column(rd, COL_TAU);
        } else {
            rd->input_col = COL_TAU;
        }
    } else if (ro->volts && rd->where[COL_U] >= 0) {
        rd->input_col = COL_U;      /* used if present */
    } else if (!ro->volts && rd->where[COL_TAU] >= 0) {
        rd->input_col = COL_TAU;
    }
    rd->nfields = n;
    rd->d->header_line = rd->csv.line;
    rd->d->no_phi = rd->where[COL_PHI] < 0;
    rd->d->input = rd->input_col == COL_TAU ? FU_IDENT_IN_TAU
                   : rd->input_col == COL_U ? FU_IDENT_IN_VOLTS
                                            : FU_IDENT_IN_NONE;
    return 0;
}

static int read_row(reader *rd, char *s)
{
    char *fields[MAX_FIELDS];
    char q[FU_INI_QUOTE_MAX];
    const int n = fu_csvread_split(s, fields, MAX_FIELDS);
    if (n < 0)
        return fu_error_at(rd->csv.err, rd->csv.name,
                           rd->csv.line, "more than %d "
                           "fields, but the header (line %d) names %d",
                           MAX_FIELDS, rd->d->header_line, rd->nfields);
    if (n != rd->nfields)
        return fu_error_at(rd->csv.err, rd->csv.name,
                           rd->csv.line, "%d fields, but the "
                           "header (line %d) names %d", n,
                           rd->d->header_line, rd->nfields);
    double v[NCOLS] = { 0 };
    for (int c = 0; c < NCOLS; c++) {
        if (rd->where[c] < 0 || (c >= COL_TAU && c != rd->input_col))
            continue;
        if (fu_csvread_number(&rd->csv, column_names[c],
                              fields[rd->where[c]], &v[c]) != 0)
            return -1;
    }
    /* an angle beyond 1e9 rad is no measurement, and unwrapping such
     * values would overflow to inf (found by tests/fuzz) */
    for (int c = COL_PHI; c <= COL_THETA; c++) {
        if (fabs(v[c]) > FU_IDENT_MAX_ANGLE)
            return fu_error_at(rd->csv.err, rd->csv.name,
                           rd->csv.line, "%s = %s: not an "
                               "angle (|%s| > %g)", column_names[c],
                               fu_ini_quote(fields[rd->where[c]], q),
                               column_names[c], FU_IDENT_MAX_ANGLE);
    }
    fu_ident_data *d = rd->d;
    if (rd->ro->rate > 0.0)
        v[COL_T] = (double)d->n / rd->ro->rate;
    else if (d->n > 0
             && fu_csvread_after(&rd->csv, fields[rd->where[COL_T]],
                                 v[COL_T], d->t[d->n - 1]) != 0)
        return -1;
    if (grow(rd) != 0)
        return fu_csvread_nomem(&rd->csv);
    d->t[d->n] = v[COL_T];
    d->phi[d->n] = v[COL_PHI];
    d->theta[d->n] = v[COL_THETA];
    if (rd->input_col >= 0)
        d->tau[d->n] = v[rd->input_col];
    d->line[d->n] = rd->csv.line;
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
            if (fabs(jump) > FU_PI) {
                shift -= 2.0 * FU_PI * nearbyint(jump / (2.0 * FU_PI));
                count++;
            }
        }
        x[i] = raw + shift;
        prev = x[i];
    }
    return count;
}

/* The quantisation step of x: the smallest non-zero step between rows,
 * when (nearly) every step is a whole multiple of it; else 0. */
static double quantum(size_t n, const double *x)
{
    double q = INFINITY;
    for (size_t i = 0; i + 1 < n; i++) {
        const double s = fabs(x[i + 1] - x[i]);
        if (s > 0.0 && s < q)
            q = s;
    }
    if (!isfinite(q))
        return 0.0;
    size_t off = 0, steps = 0;
    for (size_t i = 0; i + 1 < n; i++) {
        const double k = fabs(x[i + 1] - x[i]) / q;
        if (k == 0.0)
            continue;
        steps++;
        if (fabs(k - nearbyint(k)) > 1e-3)
            off++;
    }
    return steps > 0 && off * 100 <= steps ? q : 0.0;
}

/* 1 when q is 360 / 2^k for some k in 6..24 (an encoder's step in
 * degrees). */
static int degrees_step(double q)
{
    for (int k = 6; k <= 24; k++)
        if (fabs(q * ldexp(1.0, k) / 360.0 - 1.0) < 1e-5)
            return 1;
    return 0;
}

int fu_ident_read(FILE *in, const char *name, fu_ident_data *d,
                  fu_error *err)
{
    return fu_ident_read_with(in, name, NULL, d, err);
}

int fu_ident_read_with(FILE *in, const char *name,
                       const fu_ident_read_options *ro, fu_ident_data *d,
                       fu_error *err)
{
    fu_ident_read_options defaults;
    if (ro == NULL) {
        fu_ident_default_read_options(&defaults);
        ro = &defaults;
    }
    reader rd;
    memset(&rd, 0, sizeof rd);
    fu_csvread_init(&rd.csv, in, name, err);
    rd.ro = ro;
    rd.d = d;
    memset(d, 0, sizeof *d);
    int rc = -1, got;
    char *s;
    while ((got = fu_csvread_next(&rd.csv, &s)) > 0)
        if ((rd.nfields == 0 ? read_header(&rd, s) : read_row(&rd, s)) != 0)
            goto cleanup;
    if (got < 0)
        goto cleanup;
    if (rd.nfields == 0) {
        fu_error_at(err, name, rd.csv.line, "no header line (identify needs a "
                    "CSV whose first line names the columns t, phi, theta, "
                    "tau_u)");
        goto cleanup;
    }
    if (d->n < FU_IDENT_MIN_ROWS) {
        fu_error_at(err, name, rd.csv.line, "%zu data row%s; identify needs at "
                    "least %d", d->n, d->n == 1 ? "" : "s",
                    FU_IDENT_MIN_ROWS);
        goto cleanup;
    }
    const double qraw = quantum(d->n, d->theta);
    d->looks_degrees = !ro->degrees && qraw > 0.0 && degrees_step(qraw);
    const double f = ro->degrees ? FU_PI / 180.0 : 1.0;
    for (size_t i = 0; i < d->n; i++) {
        d->phi[i] *= f;
        d->theta[i] = d->theta[i] * f + (ro->theta_hanging ? FU_PI : 0.0);
    }
    d->step = qraw * f;
    d->unwrapped = unwrap(d->n, d->phi) + unwrap(d->n, d->theta);
    rc = 0;

cleanup:
    fu_csvread_free(&rd.csv);
    if (rc != 0)
        fu_ident_data_free(d);
    return rc;
}

int fu_ident_load(const char *path, fu_ident_data *d, fu_error *err)
{
    return fu_ident_load_with(path, NULL, d, err);
}

int fu_ident_load_with(const char *path, const fu_ident_read_options *ro,
                       fu_ident_data *d, fu_error *err)
{
    if (strcmp(path, "-") == 0)
        return fu_ident_read_with(stdin, "<stdin>", ro, d, err);
    FILE *f = fu_csvread_open(path, err);
    if (f == NULL) {
        memset(d, 0, sizeof *d);
        return -1;
    }
    const int rc = fu_ident_read_with(f, path, ro, d, err);
    fclose(f);
    return rc;
}

void fu_ident_data_free(fu_ident_data *d)
{
    free(d->t);
    free(d->phi);
    free(d->theta);
    free(d->tau);
    free(d->line);
    memset(d, 0, sizeof *d);
}
