/* The formatting floor of tools/bench: how long printf("%.17g") alone needs
 * to write a trajectory CSV.
 *
 *     floor IN.csv OUT REPEATS
 *
 * Reads IN.csv (furuta-sim's own output) into memory, then REPEATS times
 * opens OUT, writes the same header and rows with the same conversions as
 * furuta-sim's CSV writer (fprintf "%.17g" per number, "%d" for the `mode`
 * column, a 64 KiB stdio buffer like furuta-sim's stdout) and closes it.
 * Only that writing is timed. Prints, one per line, `wall_s CPU_s` of each
 * repetition. With precision 17 the output is byte-identical to IN.csv
 * (tools/bench checks it), so the floor writes exactly what furuta-sim
 * writes. Compiled by tools/bench at run time (cc -O2). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(clockid_t clock)
{
    struct timespec ts;
    clock_gettime(clock, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fputs("usage: floor IN.csv OUT REPEATS\n", stderr);
        return 2;
    }
    FILE *in = fopen(argv[1], "r");
    if (in == NULL) {
        perror(argv[1]);
        return 1;
    }
    char *header = NULL;
    size_t cap = 0;
    if (getline(&header, &cap, in) < 0) {
        fputs("floor: empty input\n", stderr);
        return 1;
    }
    int ncols = 1, mode_col = -1;
    for (char *p = header; *p; p++)
        ncols += *p == ',';
    {   /* which column is `mode` (printed with %d by furuta-sim) */
        char *copy = strdup(header), *save = NULL;
        int i = 0;
        for (char *tok = strtok_r(copy, ",\n", &save); tok;
             tok = strtok_r(NULL, ",\n", &save), i++)
            if (strcmp(tok, "mode") == 0)
                mode_col = i;
        free(copy);
    }
    size_t nrows = 0, rows_cap = 1024;
    double *v = malloc(rows_cap * (size_t)ncols * sizeof *v);
    char *line = NULL;
    size_t line_cap = 0;
    while (getline(&line, &line_cap, in) > 0) {
        if (nrows == rows_cap) {
            rows_cap *= 2;
            v = realloc(v, rows_cap * (size_t)ncols * sizeof *v);
        }
        char *p = line;
        for (int c = 0; c < ncols; c++) {
            v[nrows * (size_t)ncols + (size_t)c] = strtod(p, &p);
            if (*p == ',')
                p++;
        }
        nrows++;
    }
    fclose(in);

    const long repeats = strtol(argv[3], NULL, 10);
    static char buf[1 << 16];
    for (long r = 0; r < repeats; r++) {
        FILE *out = fopen(argv[2], "w");
        if (out == NULL) {
            perror(argv[2]);
            return 1;
        }
        setvbuf(out, buf, _IOFBF, sizeof buf);
        const double w0 = now(CLOCK_MONOTONIC);
        const double c0 = now(CLOCK_PROCESS_CPUTIME_ID);
        fputs(header, out);
        for (size_t i = 0; i < nrows; i++) {
            const double *row = v + i * (size_t)ncols;
            for (int c = 0; c < ncols; c++) {
                const char sep = c + 1 < ncols ? ',' : '\n';
                if (c == mode_col)
                    fprintf(out, "%d%c", (int)row[c], sep);
                else
                    fprintf(out, "%.17g%c", row[c], sep);
            }
        }
        if (fclose(out) != 0) {
            perror(argv[2]);
            return 1;
        }
        printf("%.9f %.9f\n", now(CLOCK_MONOTONIC) - w0,
               now(CLOCK_PROCESS_CPUTIME_ID) - c0);
    }
    free(v);
    free(line);
    free(header);
    return 0;
}
