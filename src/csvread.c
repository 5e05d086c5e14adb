/* The line-oriented CSV reader (see csvread.h). */
#include "csvread.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "furuta/ini.h"

void fu_csvread_init(fu_csvread *r, FILE *in, const char *name,
                     fu_error *err)
{
    r->in = in;
    r->name = name;
    r->err = err;
    r->line = 0;
    r->buf = NULL;
    r->cap = 0;
}

void fu_csvread_free(fu_csvread *r)
{
    free(r->buf);
    r->buf = NULL;
    r->cap = 0;
}

FILE *fu_csvread_open(const char *path, fu_error *err)
{
    FILE *f = fopen(path, "r");
    if (f == NULL)
        fu_error_at(err, path, 0, "cannot open: %s", strerror(errno));
    return f;
}

int fu_csvread_next(fu_csvread *r, char **s)
{
    for (;;) {
        const int got = fu_ini_read_line(r->in, &r->buf, &r->cap, r->name,
                                         r->line + 1, r->err);
        if (got <= 0)
            return got;
        r->line++;
        char *p = r->buf;
        if (r->line == 1 && strncmp(p, "\xEF\xBB\xBF", 3) == 0)
            p += 3;
        p = fu_ini_trim(p);
        if (*p != '\0' && *p != '#') {
            *s = p;
            return 1;
        }
    }
}

int fu_csvread_split(char *s, char **fields, int max)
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

int fu_csvread_number(fu_csvread *r, const char *name, const char *text,
                      double *out)
{
    const char *why = fu_ini_parse_real(text, out);
    if (why == NULL)
        return 0;
    if (*text == '\0')
        return fu_error_at(r->err, r->name, r->line, "%s: %s", name, why);
    char q[FU_INI_QUOTE_MAX];
    return fu_error_at(r->err, r->name, r->line, "%s = %s: %s", name,
                       fu_ini_quote(text, q), why);
}

int fu_csvread_after(fu_csvread *r, const char *text, double t, double prev)
{
    if (t > prev)
        return 0;
    char q[FU_INI_QUOTE_MAX];
    return fu_error_at(r->err, r->name, r->line, "t = %s is not after the "
                       "previous row's t = %.17g (times must increase "
                       "strictly)", fu_ini_quote(text, q), prev);
}

int fu_csvread_nomem(fu_csvread *r)
{
    return fu_error_code_at(r->err, FU_ERR_NOMEM, r->name, r->line,
                            "out of memory");
}
