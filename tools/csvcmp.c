/* csvcmp: compares two trajectory CSV files within tolerances.
 *
 *     csvcmp [--rtol R] [--atol A] [--col NAME=RTOL,ATOL]... REFERENCE CANDIDATE
 *
 * The regression tests compare furuta-sim's output with a stored reference
 * (tests/references/) by this tool rather than byte for byte, because
 * results legitimately differ at round-off level between SUNDIALS versions
 * and compilers (../shared/SOLVER.md, "Stop times").
 *
 * The files must have the same header line and the same number of data rows.
 * A numeric cell b of CANDIDATE matches the cell a of REFERENCE when
 * |a - b| <= atol + rtol*|a|, with the column's tolerances; any other cell
 * must be equal as a string. Cells are separated by commas (no quoting: the
 * trajectory CSV has none); a trailing CR is ignored, so CRLF files compare
 * equal to LF ones. Both files are streamed, so their size and line length
 * are bounded only by memory for one line of each.
 *
 * Exit status: 0 the files match, 1 they differ (a report on stdout names the
 * first differing row and column and the largest error per column), 2 a bad
 * command line or an unreadable or malformed file (a message on stderr). */

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { CMP_SAME = 0, CMP_DIFFER = 1, CMP_ERROR = 2 };

#define DEFAULT_RTOL 1e-8
#define DEFAULT_ATOL 1e-10

typedef struct tolerance {
    double rtol, atol;
} tolerance;

/* One --col NAME=RTOL,ATOL. */
typedef struct col_override {
    const char *name;
    size_t name_len;
    tolerance tol;
    int matched;        /* the header has a column of that name */
} col_override;

struct tube;

typedef struct options {
    tolerance tol;
    col_override *overrides;
    int noverrides;
    int verbose;
    const char *ref_path, *cand_path;
    /* event-aware mode: --events REF_EVENTS CAND_EVENTS */
    const char *ref_events, *cand_events;
    double event_tol;           /* seconds */
    const struct tube *tube;    /* the reference in memory, or NULL */
} options;

/* A CSV file read line by line; the current line is split in place. */
typedef struct csv_reader {
    const char *path;
    FILE *fp;
    int owns_fp;
    char *line;
    size_t line_cap;
    long lineno;        /* 1-based number of the current line */
    char **cells;
    size_t ncells, cells_cap;
} csv_reader;

/* What a comparison has seen of one column. */
typedef struct column_stats {
    tolerance tol;
    int numeric;        /* at least one numeric pair compared */
    double max_diff;    /* largest |a - b| */
    long max_diff_row;
    double max_ratio;   /* largest |a - b| / (atol + rtol*|a|) */
    long max_ratio_row;
    long failures;      /* cells out of tolerance or unequal */
} column_stats;

/* The first cell out of tolerance, kept for the report. */
typedef struct first_diff {
    int found;
    long row, line;
    size_t col;
    char *key;              /* the row's first reference cell (t) */
    char *ref_value, *cand_value;
    double diff, allowed;   /* allowed < 0: a string mismatch */
} first_diff;

static const char *progname = "csvcmp";

static void usage(FILE *out)
{
    fprintf(out,
        "Usage: %s [OPTIONS] REFERENCE CANDIDATE\n"
        "Compare two trajectory CSV files (e.g. furuta-sim output) cell by cell.\n"
        "\n"
        "The header lines must be identical and the data row counts equal. A\n"
        "numeric candidate cell b matches the reference cell a when\n"
        "    |a - b| <= atol + rtol * |a|\n"
        "other cells must be equal as strings. A trailing CR on a line is ignored.\n"
        "Either file may be '-' for standard input.\n"
        "\n"
        "Options:\n"
        "  --rtol R               relative tolerance (default %g)\n"
        "  --atol A               absolute tolerance (default %g)\n"
        "  --col NAME=RTOL,ATOL   tolerances for column NAME (repeatable)\n"
        "  --events REF_EV CAND_EV  event-aware: compare the two --events lists\n"
        "                         (same switches and causes, times within\n"
        "                         --event-tol), and compare trajectory rows within\n"
        "                         --event-tol of an event against a tube: the range\n"
        "                         of the reference over that time window, widened\n"
        "                         by the tolerances (text cells there are skipped)\n"
        "  --event-tol T          event time tolerance [s] (default 1e-6)\n"
        "  -v, --verbose          print the per-column summary even when the files match\n"
        "  -h, --help             show this help and exit\n"
        "\n"
        "Exit status: 0 the files match, 1 they differ (report on stdout: the first\n"
        "differing data row, its line, the column and both values, and the largest\n"
        "error per column), 2 usage error, unreadable file, ragged row or malformed\n"
        "number (message on stderr).\n",
        progname, DEFAULT_RTOL, DEFAULT_ATOL);
}

/* ---- strict numbers ------------------------------------------------------ */

/* Parses all of s as a decimal floating-point number: no leading or trailing
 * space, no hex, no overflow. Underflow to a subnormal or zero is accepted
 * (it is still the closest double). Returns 0 or -1. */
static int parse_double(const char *s, double *out)
{
    char *end;
    double v;

    if (*s == '\0' || isspace((unsigned char)*s) || strpbrk(s, "xX") != NULL)
        return -1;
    errno = 0;
    v = strtod(s, &end);
    if (end == s || *end != '\0')
        return -1;
    if (errno == ERANGE && fabs(v) > DBL_MIN)
        return -1;
    *out = v;
    return 0;
}

/* A tolerance on the command line: finite and >= 0. */
static int parse_tolerance(const char *s, double *out)
{
    return parse_double(s, out) == 0 && isfinite(*out) && *out >= 0 ? 0 : -1;
}

/* Whether a cell claims to be a number; such a cell must then parse. */
static int looks_numeric(const char *s)
{
    return *s == '+' || *s == '-' || *s == '.' || isdigit((unsigned char)*s);
}

/* ---- reading --------------------------------------------------------------- */

/* Starts reading fp, named `name` in messages; owns_fp: close it at the
 * end. */
static void reader_attach(csv_reader *r, const char *name, FILE *fp,
                          int owns_fp)
{
    memset(r, 0, sizeof *r);
    r->path = name;
    r->fp = fp;
    r->owns_fp = owns_fp;
}

static void reader_close(csv_reader *r)
{
    if (r->owns_fp && r->fp != NULL)
        fclose(r->fp);
    free(r->line);
    free(r->cells);
    r->fp = NULL;
    r->line = NULL;
    r->cells = NULL;
}

static int split_cells(csv_reader *r)
{
    char *p = r->line;

    r->ncells = 0;
    for (;;) {
        if (r->ncells == r->cells_cap) {
            size_t cap = r->cells_cap ? 2 * r->cells_cap : 16;
            char **cells = realloc(r->cells, cap * sizeof *cells);
            if (cells == NULL) {
                fprintf(stderr, "%s: out of memory\n", progname);
                return -1;
            }
            r->cells = cells;
            r->cells_cap = cap;
        }
        r->cells[r->ncells++] = p;
        p = strchr(p, ',');
        if (p == NULL)
            return 0;
        *p++ = '\0';
    }
}

/* Reads the next line and splits it into cells. Returns 1 with a line,
 * 0 at the end of the file, -1 on a read error (reported). */
static int reader_next(csv_reader *r)
{
    ssize_t len;

    errno = 0;
    len = getline(&r->line, &r->line_cap, r->fp);
    if (len < 0) {
        if (ferror(r->fp)) {
            fprintf(stderr, "%s: %s: read error: %s\n", progname, r->path,
                    strerror(errno ? errno : EIO));
            return -1;
        }
        return 0;
    }
    r->lineno++;
    if ((size_t)len != strlen(r->line)) {
        fprintf(stderr, "%s: %s:%ld: NUL byte in line\n", progname, r->path,
                r->lineno);
        return -1;
    }
    if (len > 0 && r->line[len - 1] == '\n')
        r->line[--len] = '\0';
    if (len > 0 && r->line[len - 1] == '\r')
        r->line[--len] = '\0';
    return split_cells(r) == 0 ? 1 : -1;
}

static int check_row_width(const csv_reader *r, size_t width)
{
    if (r->ncells == width)
        return 0;
    fprintf(stderr, "%s: %s:%ld: ragged row: %zu fields, the header has %zu\n",
            progname, r->path, r->lineno, r->ncells, width);
    return -1;
}

/* The number of data rows of r, when `compared` rows have been compared
 * and the last read returned `last` (1: one more row was read, and maybe
 * others follow). The rows not compared must still be `width` wide.
 * Returns -1 on a read error or a ragged row (reported). */
static long reader_total_rows(csv_reader *r, long compared, int last,
                              size_t width)
{
    long n = compared;
    int rc = last;

    while (rc == 1) {
        if (check_row_width(r, width) != 0)
            return -1;
        n++;
        rc = reader_next(r);
    }
    return rc < 0 ? -1 : n;
}

/* ---- command line ---------------------------------------------------------- */

static int parse_col_override(const char *arg, col_override *ov)
{
    const char *eq = strchr(arg, '=');
    const char *comma;
    char buf[128];
    size_t len;

    if (eq == NULL || eq == arg)
        return -1;
    comma = strchr(eq + 1, ',');
    if (comma == NULL)
        return -1;
    len = (size_t)(comma - (eq + 1));
    if (len >= sizeof buf)
        return -1;
    memcpy(buf, eq + 1, len);
    buf[len] = '\0';
    if (parse_tolerance(buf, &ov->tol.rtol) != 0 ||
        parse_tolerance(comma + 1, &ov->tol.atol) != 0)
        return -1;
    ov->name = arg;
    ov->name_len = (size_t)(eq - arg);
    ov->matched = 0;
    return 0;
}

/* The value of option `name` at argv[*i]: "--name=V" or "--name V".
 * Returns NULL when argv[*i] is not that option; sets *missing when it is
 * but has no value. */
static const char *option_value(int argc, char **argv, int *i,
                                const char *name, int *missing)
{
    const char *a = argv[*i];
    size_t n = strlen(name);

    if (strncmp(a, name, n) != 0)
        return NULL;
    if (a[n] == '=')
        return a + n + 1;
    if (a[n] != '\0')
        return NULL;
    if (*i + 1 >= argc) {
        *missing = 1;
        return NULL;
    }
    return argv[++*i];
}

/* Returns -1 to exit 0 (help shown), CMP_ERROR for a usage error, else 0. */
static int parse_args(int argc, char **argv, options *o)
{
    const char *pos[2] = {NULL, NULL};
    int npos = 0, only_files = 0, i;

    o->tol.rtol = DEFAULT_RTOL;
    o->tol.atol = DEFAULT_ATOL;
    o->event_tol = 1e-6;
    o->overrides = calloc((size_t)argc, sizeof *o->overrides);
    o->noverrides = 0;
    o->verbose = 0;
    if (o->overrides == NULL) {
        fprintf(stderr, "%s: out of memory\n", progname);
        return CMP_ERROR;
    }
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v;
        int missing = 0;

        if (only_files || a[0] != '-' || strcmp(a, "-") == 0) {
            if (npos == 2) {
                fprintf(stderr, "%s: too many arguments: '%s'\n", progname, a);
                goto usage_error;
            }
            pos[npos++] = a;
        } else if (strcmp(a, "--") == 0) {
            only_files = 1;
        } else if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            usage(stdout);
            return -1;
        } else if (strcmp(a, "-v") == 0 || strcmp(a, "--verbose") == 0) {
            o->verbose = 1;
        } else if ((v = option_value(argc, argv, &i, "--rtol", &missing))) {
            if (parse_tolerance(v, &o->tol.rtol) != 0) {
                fprintf(stderr, "%s: --rtol '%s': not a number >= 0\n",
                        progname, v);
                goto usage_error;
            }
        } else if ((v = option_value(argc, argv, &i, "--atol", &missing))) {
            if (parse_tolerance(v, &o->tol.atol) != 0) {
                fprintf(stderr, "%s: --atol '%s': not a number >= 0\n",
                        progname, v);
                goto usage_error;
            }
        } else if (strcmp(a, "--events") == 0) {
            if (i + 2 >= argc) {
                fprintf(stderr, "%s: --events needs REF_EVENTS CAND_EVENTS\n",
                        progname);
                goto usage_error;
            }
            o->ref_events = argv[++i];
            o->cand_events = argv[++i];
        } else if ((v = option_value(argc, argv, &i, "--event-tol",
                                     &missing))) {
            if (parse_tolerance(v, &o->event_tol) != 0) {
                fprintf(stderr, "%s: --event-tol '%s': not a number >= 0\n",
                        progname, v);
                goto usage_error;
            }
        } else if ((v = option_value(argc, argv, &i, "--col", &missing))) {
            if (parse_col_override(v, &o->overrides[o->noverrides]) != 0) {
                fprintf(stderr, "%s: --col '%s': expected NAME=RTOL,ATOL "
                        "with numbers >= 0\n", progname, v);
                goto usage_error;
            }
            o->noverrides++;
        } else {
            if (missing)
                fprintf(stderr, "%s: %s needs a value\n", progname, a);
            else
                fprintf(stderr, "%s: unknown option '%s'\n", progname, a);
            goto usage_error;
        }
    }
    if (npos != 2) {
        fprintf(stderr, "%s: expected REFERENCE and CANDIDATE\n", progname);
        goto usage_error;
    }
    if (strcmp(pos[0], "-") == 0 && strcmp(pos[1], "-") == 0) {
        fprintf(stderr, "%s: only one file can be standard input\n", progname);
        goto usage_error;
    }
    o->ref_path = pos[0];
    o->cand_path = pos[1];
    if (o->ref_events && strcmp(o->ref_path, "-") == 0) {
        fprintf(stderr, "%s: with --events the reference must be a file (it "
                "is read twice)\n", progname);
        goto usage_error;
    }
    return 0;

usage_error:
    fprintf(stderr, "Try '%s --help'.\n", progname);
    return CMP_ERROR;
}

/* ---- comparing ------------------------------------------------------------- */

static int headers_equal(const csv_reader *a, const csv_reader *b)
{
    size_t i;

    if (a->ncells != b->ncells)
        return 0;
    for (i = 0; i < a->ncells; i++)
        if (strcmp(a->cells[i], b->cells[i]) != 0)
            return 0;
    return 1;
}

static void print_header_line(const char *what, const csv_reader *r)
{
    size_t i;

    printf("  %s header (%zu columns): ", what, r->ncells);
    for (i = 0; i < r->ncells; i++)
        printf("%s%s", i ? "," : "", r->cells[i]);
    printf("\n");
}

static void report_header_mismatch(const options *o, const csv_reader *ref,
                                   const csv_reader *cand)
{
    size_t i, n = ref->ncells < cand->ncells ? ref->ncells : cand->ncells;

    printf("%s: headers differ: %s vs %s\n", progname, o->ref_path,
           o->cand_path);
    for (i = 0; i < n; i++) {
        if (strcmp(ref->cells[i], cand->cells[i]) != 0) {
            printf("  column %zu: reference '%s', candidate '%s'\n", i + 1,
                   ref->cells[i], cand->cells[i]);
            break;
        }
    }
    print_header_line("reference", ref);
    print_header_line("candidate", cand);
}

/* Gives each column its tolerances; an override naming no column is a
 * usage error. */
static int assign_tolerances(options *o, const csv_reader *header,
                             column_stats *stats)
{
    size_t c;
    int k;

    for (c = 0; c < header->ncells; c++) {
        stats[c].tol = o->tol;
        for (k = 0; k < o->noverrides; k++) {
            col_override *ov = &o->overrides[k];
            if (strlen(header->cells[c]) == ov->name_len &&
                strncmp(header->cells[c], ov->name, ov->name_len) == 0) {
                stats[c].tol = ov->tol;
                ov->matched = 1;
            }
        }
    }
    for (k = 0; k < o->noverrides; k++) {
        if (!o->overrides[k].matched) {
            fprintf(stderr, "%s: --col %.*s: no such column in %s\n",
                    progname, (int)o->overrides[k].name_len,
                    o->overrides[k].name, o->ref_path);
            return -1;
        }
    }
    return 0;
}

static int record_first_diff(first_diff *fd, const csv_reader *ref, long row,
                             size_t col, const char *b, double diff,
                             double allowed)
{
    if (fd->found)
        return 0;
    fd->key = strdup(ref->cells[0]);
    fd->ref_value = strdup(ref->cells[col]);
    fd->cand_value = strdup(b);
    if (fd->key == NULL || fd->ref_value == NULL || fd->cand_value == NULL) {
        fprintf(stderr, "%s: out of memory\n", progname);
        return -1;
    }
    fd->found = 1;
    fd->row = row;
    fd->line = ref->lineno;
    fd->col = col;
    fd->diff = diff;
    fd->allowed = allowed;
    return 0;
}

/* Two numbers that are not both finite match only when they are the same
 * infinity or both NaN. */
static int nonfinite_match(double a, double b)
{
    return (isnan(a) && isnan(b)) || a == b;
}

/* Compares one numeric pair. Returns 1 within tolerance, 0 outside. */
static int compare_numbers(column_stats *st, long row, double a, double b,
                           double *diff, double *allowed)
{
    double ratio;
    int ok;

    st->numeric = 1;
    if (!isfinite(a) || !isfinite(b)) {
        /* No tolerance here: atol + rtol*|a| is infinite for a = inf (any
         * b would match) and NaN for a = NaN (NaN would not match NaN). */
        ok = nonfinite_match(a, b);
        *diff = ok ? 0.0 : HUGE_VAL;
        *allowed = 0.0;
    } else {
        *allowed = st->tol.atol + st->tol.rtol * fabs(a);
        *diff = fabs(a - b);
        ok = *diff <= *allowed;
    }
    if (*diff > st->max_diff) {
        st->max_diff = *diff;
        st->max_diff_row = row;
    }
    ratio = *allowed > 0 ? *diff / *allowed : (*diff > 0 ? HUGE_VAL : 0.0);
    if (ratio > st->max_ratio) {
        st->max_ratio = ratio;
        st->max_ratio_row = row;
    }
    return ok;
}

/* Compares one cell. Returns 1 match, 0 mismatch, -1 malformed (reported). */
static int compare_cell(const csv_reader *ref, const csv_reader *cand,
                        size_t c, long row, column_stats *st, first_diff *fd)
{
    const char *a = ref->cells[c], *b = cand->cells[c];
    int a_num = looks_numeric(a), b_num = looks_numeric(b);
    double x = 0, y = 0, diff = 0, allowed = -1;
    int ok;

    if (a_num && parse_double(a, &x) != 0) {
        fprintf(stderr, "%s: %s:%ld: malformed number '%s'\n", progname,
                ref->path, ref->lineno, a);
        return -1;
    }
    if (b_num && parse_double(b, &y) != 0) {
        fprintf(stderr, "%s: %s:%ld: malformed number '%s'\n", progname,
                cand->path, cand->lineno, b);
        return -1;
    }
    if (a_num && b_num)
        ok = compare_numbers(st, row, x, y, &diff, &allowed);
    else
        ok = strcmp(a, b) == 0;
    if (ok)
        return 1;
    st->failures++;
    if (record_first_diff(fd, ref, row, c, b, diff, allowed) != 0)
        return -1;
    return 0;
}

static void report_first_diff(const first_diff *fd, const csv_reader *header)
{
    printf("first difference: data row %ld (line %ld", fd->row, fd->line);
    if (fd->col != 0)
        printf(", %s = %s", header->cells[0], fd->key);
    printf("), column '%s':\n", header->cells[fd->col]);
    printf("  reference %s\n  candidate %s\n", fd->ref_value, fd->cand_value);
    if (fd->allowed >= 0)
        printf("  |difference| %.3g > tolerance %.3g\n", fd->diff, fd->allowed);
    else
        printf("  (not both numbers: compared as strings)\n");
}

static void report_columns(const csv_reader *header, const column_stats *stats)
{
    size_t c, width = 6;

    for (c = 0; c < header->ncells; c++)
        if (strlen(header->cells[c]) > width)
            width = strlen(header->cells[c]);
    printf("%-*s  %-10s %-10s  %-10s %-8s  %-10s %-8s  %s\n", (int)width,
           "column", "rtol", "atol", "max|diff|", "at row", "max|d|/tol",
           "at row", "failing");
    for (c = 0; c < header->ncells; c++) {
        const column_stats *st = &stats[c];
        printf("%-*s  ", (int)width, header->cells[c]);
        if (!st->numeric) {
            printf("%-10s %-10s  %-10s %-8s  %-10s %-8s  ", "-", "-", "(text)",
                   "", "", "");
        } else {
            printf("%-10.3g %-10.3g  ", st->tol.rtol, st->tol.atol);
            if (st->max_diff_row > 0)
                printf("%-10.3g %-8ld  ", st->max_diff, st->max_diff_row);
            else
                printf("%-10s %-8s  ", "0", "-");
            if (st->max_ratio_row > 0)
                printf("%-10.3g %-8ld  ", st->max_ratio, st->max_ratio_row);
            else
                printf("%-10s %-8s  ", "0", "-");
        }
        printf("%ld\n", st->failures);
    }
}

/* ---- event-aware comparison -------------------------------------------- */

/* The reference held in memory, for the rows near an event. */
typedef struct tube {
    size_t nrows, ncols, tcol;
    double *t;          /* the rows' times */
    double *v;          /* nrows * ncols values, NaN for text cells */
    double *events;     /* event times of both lists, sorted */
    size_t nevents;
    double tol;         /* --event-tol */
} tube;

/* The index of the reference row the reader is on when it lies within tol
 * of an event, else -1; -2 when its time is not a number (reported). */
static long tube_row(const tube *tb, const csv_reader *ref)
{
    double t;
    if (parse_double(ref->cells[tb->tcol], &t) != 0) {
        fprintf(stderr, "%s: %s:%ld: the time '%s' is not a number\n",
                progname, ref->path, ref->lineno, ref->cells[tb->tcol]);
        return -2;
    }
    size_t lo = 0, hi = tb->nevents;
    while (lo < hi) {   /* the first event at or after t - tol */
        const size_t mid = lo + (hi - lo) / 2;
        if (tb->events[mid] < t - tb->tol)
            lo = mid + 1;
        else
            hi = mid;
    }
    if (lo == tb->nevents || tb->events[lo] > t + tb->tol)
        return -1;
    lo = 0, hi = tb->nrows;   /* the row with that time */
    while (lo < hi) {
        const size_t mid = lo + (hi - lo) / 2;
        if (tb->t[mid] < t)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < tb->nrows ? (long)lo : -1;
}

/* Cell c of row `row` near an event: the candidate must lie in the range
 * of the reference over [t - tol, t + tol] (and the rows next to it, so
 * that a tolerance below the row spacing still spans the switch), widened
 * by the column's tolerances. Text cells are not compared there. */
static int compare_in_tube(const tube *tb, long row_index,
                           const csv_reader *ref, const csv_reader *cand,
                           size_t c, long row, column_stats *st,
                           first_diff *fd)
{
    const double t = tb->t[row_index];
    double y;
    if (!looks_numeric(cand->cells[c]) || parse_double(cand->cells[c], &y) != 0
        || isnan(tb->v[(size_t)row_index * tb->ncols + c]))
        return 1;
    size_t first = (size_t)row_index, last = (size_t)row_index;
    while (first > 0 && tb->t[first - 1] >= t - tb->tol)
        first--;
    while (last + 1 < tb->nrows && tb->t[last + 1] <= t + tb->tol)
        last++;
    if (first > 0)
        first--;
    if (last + 1 < tb->nrows)
        last++;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (size_t i = first; i <= last; i++) {
        const double x = tb->v[i * tb->ncols + c];
        if (!isnan(x)) {
            lo = fmin(lo, x);
            hi = fmax(hi, x);
        }
    }
    const double allowed = st->tol.atol + st->tol.rtol * fmax(fabs(lo),
                                                              fabs(hi));
    const double diff = y < lo ? lo - y : y > hi ? y - hi : 0.0;
    st->numeric = 1;
    if (diff <= allowed)
        return 1;
    st->failures++;
    if (diff > st->max_diff) {
        st->max_diff = diff;
        st->max_diff_row = row;
    }
    if (record_first_diff(fd, ref, row, c, cand->cells[c], diff, allowed) != 0)
        return -1;
    return 0;
}

/* Compares the data rows of ref and cand after their (equal) headers. */
static int compare_rows(const options *o, csv_reader *ref, csv_reader *cand,
                        const csv_reader *header, column_stats *stats)
{
    first_diff fd = {0};
    size_t width = header->ncells, c;
    long rows = 0, ref_rows, cand_rows, failing = 0;
    int rr, rc, result = CMP_ERROR;

    for (;;) {
        rr = reader_next(ref);
        rc = reader_next(cand);
        if (rr < 0 || rc < 0)
            goto cleanup;
        if (rr == 0 || rc == 0)
            break;
        rows++;
        if (check_row_width(ref, width) != 0 ||
            check_row_width(cand, width) != 0)
            goto cleanup;
        const long in_tube = o->tube ? tube_row(o->tube, ref) : -1;
        if (in_tube < -1)
            goto cleanup;
        for (c = 0; c < width; c++) {
            int m = in_tube >= 0
                    ? compare_in_tube(o->tube, in_tube, ref, cand, c, rows,
                                      &stats[c], &fd)
                    : compare_cell(ref, cand, c, rows, &stats[c], &fd);
            if (m < 0)
                goto cleanup;
            failing += m == 0;
        }
    }
    ref_rows = reader_total_rows(ref, rows, rr, width);
    cand_rows = reader_total_rows(cand, rows, rc, width);
    if (ref_rows < 0 || cand_rows < 0)
        goto cleanup;

    result = (failing == 0 && ref_rows == cand_rows) ? CMP_SAME : CMP_DIFFER;
    if (result == CMP_DIFFER)
        printf("%s: %s and %s differ\n", progname, o->ref_path, o->cand_path);
    if (ref_rows != cand_rows)
        printf("row count differs: reference has %ld data rows, "
               "candidate %ld\n", ref_rows, cand_rows);
    if (fd.found)
        report_first_diff(&fd, header);
    if (result == CMP_DIFFER || o->verbose) {
        printf("%ld data rows compared, %ld cells out of tolerance\n", rows,
               failing);
        report_columns(header, stats);
    }

cleanup:
    free(fd.key);
    free(fd.ref_value);
    free(fd.cand_value);
    return result;
}

/* Reads the headers; on a match compares the rows. */
static int compare_files(options *o, csv_reader *ref, csv_reader *cand)
{
    csv_reader header = {0};
    column_stats *stats = NULL;
    int hr, hc, result = CMP_ERROR;
    size_t c;

    hr = reader_next(ref);
    hc = reader_next(cand);
    if (hr < 0 || hc < 0)
        goto cleanup;
    if (hr == 0 || hc == 0) {
        if (hr == hc) {
            result = CMP_SAME;
        } else {
            printf("%s: %s is empty, %s is not\n", progname,
                   hr == 0 ? o->ref_path : o->cand_path,
                   hr == 0 ? o->cand_path : o->ref_path);
            result = CMP_DIFFER;
        }
        goto cleanup;
    }
    if (!headers_equal(ref, cand)) {
        report_header_mismatch(o, ref, cand);
        result = CMP_DIFFER;
        goto cleanup;
    }

    /* The readers reuse their line buffers: keep a copy of the header. */
    header.ncells = ref->ncells;
    header.cells = calloc(header.ncells, sizeof *header.cells);
    stats = calloc(header.ncells, sizeof *stats);
    if (header.cells == NULL || stats == NULL) {
        fprintf(stderr, "%s: out of memory\n", progname);
        goto cleanup;
    }
    for (c = 0; c < header.ncells; c++) {
        header.cells[c] = strdup(ref->cells[c]);
        if (header.cells[c] == NULL) {
            fprintf(stderr, "%s: out of memory\n", progname);
            goto cleanup;
        }
    }
    if (assign_tolerances(o, &header, stats) != 0)
        goto cleanup;
    result = compare_rows(o, ref, cand, &header, stats);

cleanup:
    if (header.cells != NULL)
        for (c = 0; c < header.ncells; c++)
            free(header.cells[c]);
    free(header.cells);
    free(stats);
    return result;
}

/* ---- the program ----------------------------------------------------------- */

/* tests/fuzz/fuzz_csvcmp.c includes this file with CSVCMP_NO_MAIN defined
 * and feeds compare_files() from memory instead of files. */
#ifndef CSVCMP_NO_MAIN

static int reader_open(csv_reader *r, const char *path)
{
    if (strcmp(path, "-") == 0) {
        reader_attach(r, "<stdin>", stdin, 0);
        return 0;
    }
    FILE *fp = fopen(path, "r");
    if (fp == NULL) {
        fprintf(stderr, "%s: %s: %s\n", progname, path, strerror(errno));
        return -1;
    }
    reader_attach(r, path, fp, 1);
    return 0;
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* One --events file (furuta-sim's t,from_mode,to_mode,cause) in memory:
 * times, and "from,to,cause" per event. Returns the count, or -1. */
static long read_events(const char *path, double **t, char ***what)
{
    csv_reader r = {0};
    long n = 0, cap = 0;
    *t = NULL;
    *what = NULL;
    if (reader_open(&r, path) != 0)
        return -1;
    int got = reader_next(&r);
    if (got <= 0 || r.ncells != 4 || strcmp(r.cells[0], "t") != 0) {
        if (got >= 0)
            fprintf(stderr, "%s: %s: not an events file (header "
                    "t,from_mode,to_mode,cause)\n", progname, path);
        goto fail;
    }
    while ((got = reader_next(&r)) > 0) {
        if (check_row_width(&r, 4) != 0)
            goto fail;
        if (n == cap) {
            cap = cap ? 2 * cap : 64;
            double *nt = realloc(*t, (size_t)cap * sizeof *nt);
            char **nw = nt ? realloc(*what, (size_t)cap * sizeof *nw) : NULL;
            if (nt) *t = nt;
            if (nw) *what = nw;
            if (nt == NULL || nw == NULL) {
                fprintf(stderr, "%s: out of memory\n", progname);
                goto fail;
            }
        }
        if (parse_double(r.cells[0], &(*t)[n]) != 0) {
            fprintf(stderr, "%s: %s:%ld: malformed time '%s'\n", progname,
                    path, r.lineno, r.cells[0]);
            goto fail;
        }
        const size_t len = strlen(r.cells[1]) + strlen(r.cells[2])
                           + strlen(r.cells[3]) + 3;
        if (((*what)[n] = malloc(len)) == NULL) {
            fprintf(stderr, "%s: out of memory\n", progname);
            goto fail;
        }
        snprintf((*what)[n], len, "%s,%s,%s", r.cells[1], r.cells[2],
                 r.cells[3]);
        n++;
    }
    if (got < 0)
        goto fail;
    reader_close(&r);
    return n;

fail:
    reader_close(&r);
    for (long i = 0; i < n; i++)
        free((*what)[i]);
    free(*what);
    free(*t);
    *t = NULL;
    *what = NULL;
    return -1;
}

/* Compares the two event lists; on a match fills tb->events with both
 * lists' times. Returns CMP_SAME, CMP_DIFFER (reported) or CMP_ERROR. */
static int compare_events(const options *o, tube *tb)
{
    double *ta = NULL, *tc = NULL;
    char **wa = NULL, **wc = NULL;
    const long na = read_events(o->ref_events, &ta, &wa);
    const long nc = na < 0 ? -1 : read_events(o->cand_events, &tc, &wc);
    int result = CMP_ERROR;
    if (na < 0 || nc < 0)
        goto cleanup;
    result = CMP_SAME;
    for (long i = 0; i < na && i < nc && result == CMP_SAME; i++) {
        if (strcmp(wa[i], wc[i]) != 0 || !(fabs(ta[i] - tc[i]) <= o->event_tol)) {
            printf("%s: events differ: event %ld: reference t = %.17g %s, "
                   "candidate t = %.17g %s (|dt| %.3g, --event-tol %g)\n",
                   progname, i + 1, ta[i], wa[i], tc[i], wc[i],
                   fabs(ta[i] - tc[i]), o->event_tol);
            result = CMP_DIFFER;
        }
    }
    if (result == CMP_SAME && na != nc) {
        printf("%s: events differ: reference has %ld, candidate %ld\n",
               progname, na, nc);
        result = CMP_DIFFER;
    }
    if (result == CMP_SAME) {
        tb->events = malloc((size_t)(na + nc + 1) * sizeof *tb->events);
        if (tb->events == NULL) {
            fprintf(stderr, "%s: out of memory\n", progname);
            result = CMP_ERROR;
            goto cleanup;
        }
        /* ta, tc are NULL when a file lists no events */
        if (na > 0)
            memcpy(tb->events, ta, (size_t)na * sizeof *ta);
        if (nc > 0)
            memcpy(tb->events + na, tc, (size_t)nc * sizeof *tc);
        tb->nevents = (size_t)(na + nc);
        qsort(tb->events, tb->nevents, sizeof *tb->events, cmp_double);
    }

cleanup:
    for (long i = 0; i < na; i++)
        free(wa[i]);
    for (long i = 0; i < nc; i++)
        free(wc[i]);
    free(wa);
    free(wc);
    free(ta);
    free(tc);
    return result;
}

/* Reads the whole reference into tb (numbers; NaN for text cells). */
static int load_tube(const options *o, tube *tb)
{
    csv_reader r = {0};
    size_t cap = 0;
    int rc = -1;
    if (reader_open(&r, o->ref_path) != 0)
        return -1;
    if (reader_next(&r) <= 0)
        goto cleanup;
    tb->ncols = r.ncells;
    for (tb->tcol = 0; tb->tcol < r.ncells; tb->tcol++)
        if (strcmp(r.cells[tb->tcol], "t") == 0)
            break;
    if (tb->tcol == r.ncells) {
        fprintf(stderr, "%s: %s: --events needs a column 't'\n", progname,
                o->ref_path);
        goto cleanup;
    }
    int got;
    while ((got = reader_next(&r)) > 0) {
        if (check_row_width(&r, tb->ncols) != 0)
            goto cleanup;
        if (tb->nrows == cap) {
            cap = cap ? 2 * cap : 1024;
            double *nt = realloc(tb->t, cap * sizeof *nt);
            double *nv = nt ? realloc(tb->v, cap * tb->ncols * sizeof *nv)
                            : NULL;
            if (nt) tb->t = nt;
            if (nv) tb->v = nv;
            if (nt == NULL || nv == NULL) {
                fprintf(stderr, "%s: out of memory\n", progname);
                goto cleanup;
            }
        }
        for (size_t c = 0; c < tb->ncols; c++) {
            double x;
            tb->v[tb->nrows * tb->ncols + c] =
                looks_numeric(r.cells[c]) && parse_double(r.cells[c], &x) == 0
                ? x : NAN;
        }
        tb->t[tb->nrows] = tb->v[tb->nrows * tb->ncols + tb->tcol];
        tb->nrows++;
    }
    rc = got < 0 ? -1 : 0;

cleanup:
    reader_close(&r);
    return rc;
}

int main(int argc, char **argv)
{
    options o = {0};
    csv_reader ref = {0}, cand = {0};
    tube tb = {0};
    int result = CMP_ERROR, rc;

    rc = parse_args(argc, argv, &o);
    if (rc != 0) {
        free(o.overrides);
        return rc < 0 ? CMP_SAME : rc;
    }
    if (o.ref_events) {
        tb.tol = o.event_tol;
        result = compare_events(&o, &tb);
        if (result != CMP_SAME)
            goto cleanup;
        result = CMP_ERROR;
        if (load_tube(&o, &tb) != 0)
            goto cleanup;
        o.tube = &tb;
    }
    if (reader_open(&ref, o.ref_path) != 0 ||
        reader_open(&cand, o.cand_path) != 0)
        goto cleanup;
    result = compare_files(&o, &ref, &cand);

cleanup:
    reader_close(&cand);
    reader_close(&ref);
    free(tb.t);
    free(tb.v);
    free(tb.events);
    free(o.overrides);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "%s: writing output failed\n", progname);
        result = CMP_ERROR;
    }
    return result;
}

#endif /* CSVCMP_NO_MAIN */
