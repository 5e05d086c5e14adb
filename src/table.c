/* Reading the table input's CSV file, `t,tau_u` rows (see
 * fu_input_load_table in furuta/input.h). The numbers follow the scenario's
 * strict syntax (fu_ini_parse_real). */
#include "furuta/input.h"

#include "furuta/ini.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

typedef struct table {
    size_t n, cap;
    double *t, *u;
} table;

typedef struct reader {
    const char *path;
    fu_error *err;
    int line;
    int content_lines;   /* lines that were neither blank nor comments */
} reader;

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

static int parse_field(reader *rd, const char *name, const char *text,
                       double *out)
{
    const char *why = fu_ini_parse_real(text, out);
    if (why == NULL)
        return 0;
    if (*text == '\0')
        return fu_error_at(rd->err, rd->path, rd->line, "%s: %s", name, why);
    char q[FU_INI_QUOTE_MAX];
    return fu_error_at(rd->err, rd->path, rd->line, "%s = %s: %s", name,
                       fu_ini_quote(text, q), why);
}

/* One line that is not blank and not a comment: the header (only as the
 * first such line) or a row. */
static int read_content(reader *rd, table *tb, char *s)
{
    char *comma = strchr(s, ',');
    char q[FU_INI_QUOTE_MAX];
    if (comma == NULL || strchr(comma + 1, ',') != NULL)
        return fu_error_at(rd->err, rd->path, rd->line,
                           "expected two comma-separated numbers t,tau_u, "
                           "got '%s'", fu_ini_quote(s, q));
    *comma = '\0';
    const char *ts = fu_ini_trim(s), *us = fu_ini_trim(comma + 1);
    /* the header names the input tau_u, or u (volts, with a motor) */
    if (++rd->content_lines == 1 && strcmp(ts, "t") == 0
        && (strcmp(us, "tau_u") == 0 || strcmp(us, "u") == 0))
        return 0;
    double t, u;
    if (parse_field(rd, "t", ts, &t) != 0 || parse_field(rd, "tau_u", us, &u) != 0)
        return -1;
    if (tb->n > 0 && !(t > tb->t[tb->n - 1]))
        return fu_error_at(rd->err, rd->path, rd->line,
                           "t = %s is not after the previous row's t = %.17g "
                           "(times must increase strictly)", fu_ini_quote(ts, q),
                           tb->t[tb->n - 1]);
    if (table_push(tb, t, u) != 0)
        return fu_error_code_at(rd->err, FU_ERR_NOMEM, rd->path, rd->line,
                                "out of memory");
    return 0;
}

static int read_line(reader *rd, table *tb, char *s)
{
    if (rd->line == 1 && strncmp(s, "\xEF\xBB\xBF", 3) == 0)
        s += 3;
    s = fu_ini_trim(s);
    if (*s == '\0' || *s == '#')
        return 0;
    return read_content(rd, tb, s);
}

static int read_rows(reader *rd, table *tb, FILE *in)
{
    char *buf = NULL;
    size_t cap = 0;
    int rc = 0;
    for (;;) {
        const int got = fu_ini_read_line(in, &buf, &cap, rd->path,
                                         rd->line + 1, rd->err);
        if (got < 0) {
            rc = -1;
            goto cleanup;
        }
        if (got == 0)
            break;
        rd->line++;
        if (read_line(rd, tb, buf) != 0) {
            rc = -1;
            goto cleanup;
        }
    }
    if (tb->n == 0)
        rc = fu_error_at(rd->err, rd->path, 0,
                         "no data rows (expected lines t,tau_u)");

cleanup:
    free(buf);
    return rc;
}

int fu_input_load_table_stream(fu_input *in, FILE *fp, const char *name,
                               fu_error *err)
{
    reader rd = { name, err, 0, 0 };
    table tb = { 0, 0, NULL, NULL };
    int rc = -1;

    if (read_rows(&rd, &tb, fp) != 0)
        goto cleanup;
    free(in->t);
    free(in->u);
    in->t = tb.t;
    in->u = tb.u;
    in->n = tb.n;
    tb.t = tb.u = NULL;
    rc = 0;

cleanup:
    free(tb.u);
    free(tb.t);
    return rc;
}

int fu_input_load_table(fu_input *in, const char *path, fu_error *err)
{
    FILE *f = fopen(path, "r");
    if (f == NULL)
        return fu_error_at(err, path, 0, "cannot open: %s", strerror(errno));
    const int rc = fu_input_load_table_stream(in, f, path, err);
    fclose(f);
    return rc;
}
