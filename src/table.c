/* Reading the table input's CSV file, `t,tau_u` rows (see
 * fu_input_load_table in furuta/input.h), through the CSV reader
 * (csvread.h): the numbers follow the scenario's strict syntax. */
#include "furuta/input.h"

#include "furuta/ini.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csvread.h"

typedef struct table {
    size_t n, cap;
    double *t, *u;
} table;

static int table_push(table *tb, double t, double u)
{
    if (tb->n == tb->cap) {
        const size_t cap = tb->cap ? 2 * tb->cap : 64;
        double *nt = realloc(tb->t, cap * sizeof *nt);
        if (nt == NULL)
            return -1;
        tb->t = nt;
        double *nu = realloc(tb->u, cap * sizeof *nu);
        if (nu == NULL)
            return -1;
        tb->u = nu;
        tb->cap = cap;
    }
    tb->t[tb->n] = t;
    tb->u[tb->n] = u;
    tb->n++;
    return 0;
}

/* One line that is not blank and not a comment: the header (only as the
 * first such line) or a row. */
static int read_content(fu_csvread *rd, int content_lines, table *tb,
                        char *s)
{
    const char *comma = strchr(s, ',');
    char q[FU_INI_QUOTE_MAX];
    if (comma == NULL || strchr(comma + 1, ',') != NULL)
        return fu_error_at(rd->err, rd->name, rd->line,
                           "expected two comma-separated numbers t,tau_u, "
                           "got '%s'", fu_ini_quote(s, q));
    char *field[2];
    fu_csvread_split(s, field, 2);
    const char *ts = field[0], *us = field[1];
    /* the header names the input tau_u, or u (volts, with a motor) */
    if (content_lines == 1 && strcmp(ts, "t") == 0
        && (strcmp(us, "tau_u") == 0 || strcmp(us, "u") == 0))
        return 0;
    double t, u;
    if (fu_csvread_number(rd, "t", ts, &t) != 0
        || fu_csvread_number(rd, "tau_u", us, &u) != 0)
        return -1;
    if (tb->n > 0 && fu_csvread_after(rd, ts, t, tb->t[tb->n - 1]) != 0)
        return -1;
    if (table_push(tb, t, u) != 0)
        return fu_csvread_nomem(rd);
    return 0;
}

static int read_rows(fu_csvread *rd, table *tb)
{
    int content_lines = 0;   /* lines that were neither blank nor comments */
    char *s;
    int got;
    while ((got = fu_csvread_next(rd, &s)) > 0)
        if (read_content(rd, ++content_lines, tb, s) != 0)
            return -1;
    if (got < 0)
        return -1;
    if (tb->n == 0)
        return fu_error_at(rd->err, rd->name, 0,
                           "no data rows (expected lines t,tau_u)");
    return 0;
}

int fu_input_load_table_stream(fu_input *in, FILE *fp, const char *name,
                               fu_error *err)
{
    fu_csvread rd;
    table tb = { 0, 0, NULL, NULL };
    int rc = -1;

    fu_csvread_init(&rd, fp, name, err);
    if (read_rows(&rd, &tb) != 0)
        goto cleanup;
    free(in->t);
    free(in->u);
    in->t = tb.t;
    in->u = tb.u;
    in->n = tb.n;
    tb.t = tb.u = NULL;
    rc = 0;

cleanup:
    fu_csvread_free(&rd);
    free(tb.u);
    free(tb.t);
    return rc;
}

int fu_input_load_table(fu_input *in, const char *path, fu_error *err)
{
    FILE *f = fu_csvread_open(path, err);
    if (f == NULL)
        return -1;
    const int rc = fu_input_load_table_stream(in, f, path, err);
    fclose(f);
    return rc;
}
