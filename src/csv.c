/* The trajectory CSV (see furuta/csv.h). */
#include "furuta/csv.h"

#include <string.h>

#include "furuta/fmt.h"

#include "names.h"

static const char *const column_names[FU_COL_COUNT] = {
    [FU_COL_T] = "t",
    [FU_COL_PHI] = "phi",
    [FU_COL_PHIDOT] = "phidot",
    [FU_COL_THETA] = "theta",
    [FU_COL_THETADOT] = "thetadot",
    [FU_COL_TAU_U] = "tau_u",
    [FU_COL_TAU_F] = "tau_f",
    [FU_COL_MODE] = "mode",
    [FU_COL_ENERGY] = "energy",
    [FU_COL_P_PHI] = "p_phi",
    [FU_COL_U] = "u",
    [FU_COL_TAU_F_THETA] = "tau_f_theta",
    [FU_COL_MODE_THETA] = "mode_theta",
    [FU_COL_WORK_F] = "work_f",
    [FU_COL_WORK_U] = "work_u",
};

static const fu_names columns = FU_NAMES(column_names);

const char *fu_csv_column_name(fu_column c)
{
    return fu_names_of(&columns, (int)c);
}

static int lookup_column(const char *name, size_t len, fu_column *out)
{
    const int v = fu_names_find(&columns, name, len);
    if (v < 0)
        return -1;
    *out = (fu_column)v;
    return 0;
}

int fu_csv_parse_columns(const char *list, fu_column cols[FU_COL_COUNT],
                         int *ncols, const char **why)
{
    int n = 0, seen[FU_COL_COUNT] = {0};
    const char *p = list;
    for (;;) {
        while (*p == ' ' || *p == '\t')
            p++;
        const char *name = p;
        while (*p && *p != ',' && *p != ' ' && *p != '\t')
            p++;
        const size_t len = (size_t)(p - name);
        while (*p == ' ' || *p == '\t')
            p++;
        fu_column c;
        if (len == 0) {
            *why = "empty column name";
            return -1;
        }
        if (lookup_column(name, len, &c) != 0) {
            *why = "unknown column (known: t, phi, phidot, theta, thetadot, "
                   "u, tau_u, tau_f, mode, energy, p_phi, tau_f_theta, "
                   "mode_theta, work_f, work_u)";
            return -1;
        }
        if (seen[c]) {
            *why = "column listed twice";
            return -1;
        }
        seen[c] = 1;
        cols[n++] = c;
        if (*p == '\0')
            break;
        if (*p != ',') {
            *why = "column names must be separated by commas";
            return -1;
        }
        p++;
    }
    *ncols = n;
    return 0;
}

int fu_csv_write_header(FILE *out, const fu_column *cols, int ncols)
{
    for (int i = 0; i < ncols; i++) {
        if (fputs(column_names[cols[i]], out) == EOF
            || fputc(i + 1 < ncols ? ',' : '\n', out) == EOF)
            return -1;
    }
    return 0;
}

double fu_csv_value(fu_column c, const fu_params *p, const fu_sample *s)
{
    switch (c) {
    case FU_COL_T: return s->t;
    case FU_COL_PHI: return s->y[FU_Y_PHI];
    case FU_COL_PHIDOT: return s->y[FU_Y_PHIDOT];
    case FU_COL_THETA: return s->y[FU_Y_THETA];
    case FU_COL_THETADOT: return s->y[FU_Y_THETADOT];
    case FU_COL_TAU_U: return s->tau_u;
    case FU_COL_TAU_F: return s->tau_f;
    case FU_COL_MODE: return s->mode;
    case FU_COL_ENERGY:
        return fu_model_energy(p, s->y[FU_Y_PHIDOT], s->y[FU_Y_THETA],
                               s->y[FU_Y_THETADOT]);
    case FU_COL_P_PHI:
        return fu_model_p_phi(p, s->y[FU_Y_PHIDOT], s->y[FU_Y_THETA],
                              s->y[FU_Y_THETADOT]);
    case FU_COL_U: return s->u;
    case FU_COL_TAU_F_THETA: return s->tau_f_theta;
    case FU_COL_MODE_THETA: return s->mode_theta;
    case FU_COL_WORK_F: return s->work_f;
    case FU_COL_WORK_U: return s->work_u;
    case FU_COL_COUNT: break;
    }
    return 0.0;
}

/* The mode column, -1, 0 or 1 (snprintf's "%d" costs as much as a whole
 * number from fu_fmt_g). */
static size_t put_mode(char *buf, int mode)
{
    if (mode < -1 || mode > 1)
        return (size_t)snprintf(buf, FU_FMT_BUF, "%d", mode);
    size_t n = 0;
    if (mode < 0)
        buf[n++] = '-';
    buf[n++] = mode ? '1' : '0';
    return n;
}

int fu_csv_write_row(FILE *out, const fu_column *cols, int ncols,
                     int precision, const fu_params *p, const fu_sample *s)
{
    /* the row in one buffer, one fwrite: fu_fmt_g writes exactly what
     * "%.*g" would, several times faster (src/fmt.c) */
    char row[FU_COL_COUNT * (FU_FMT_BUF + 1)];
    size_t n = 0;
    for (int i = 0; i < ncols; i++) {
        /* mode_theta (-1, 0, 1) takes fu_fmt_g's path, which writes the
         * same digits, so that a row pays one test here, not two */
        if (cols[i] == FU_COL_MODE)
            n += put_mode(row + n, s->mode);
        else
            n += (size_t)fu_fmt_g(row + n, fu_csv_value(cols[i], p, s),
                                  precision);
        row[n++] = i + 1 < ncols ? ',' : '\n';
    }
    return fwrite(row, 1, n, out) == n ? 0 : -1;
}
