/* furuta-sim: the command line. Parses the arguments, loads the scenario,
 * runs the simulation with CSV sinks and maps the outcome to an exit status.
 * Everything else lives in the library. */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <sundials/sundials_config.h>

#include "cli_analysis.h"
#include "cli_ident.h"
#include "cli_replay.h"
#include "cli_util.h"
#include "furuta/csv.h"
#include "furuta/error.h"
#include "furuta/measure.h"
#include "furuta/npy.h"
#include "furuta/scenario.h"
#include "furuta/sim.h"

#ifndef FU_VERSION
#define FU_VERSION "unknown"
#endif

enum exit_status {
    EXIT_OK = 0,
    EXIT_INTERNAL = 1,   /* out of memory */
    EXIT_USAGE = 2,      /* bad command line or scenario */
    EXIT_SOLVER = 3,     /* the integration failed */
    EXIT_OUTPUT = 4,     /* creating or writing an output failed */
    EXIT_INTERRUPTED = 5 /* stopped by SIGINT or SIGTERM */
};

/* Refuse runs that would write more rows than this unless --max-rows says
 * otherwise: a typo in dt or t_end should not fill the disk. */
#define DEFAULT_MAX_ROWS 1e9

static const char *const usage_text =
    "Usage: furuta-sim [OPTIONS] SCENARIO        simulate, CSV to stdout\n"
    "       furuta-sim describe [--set ...] SCENARIO\n"
    "                                            print the resolved scenario\n"
    "       furuta-sim equilibria|linearize|gains [OPTIONS] SCENARIO\n"
    "                                            analysis (eqs. 25-41); see\n"
    "                                            furuta-sim COMMAND --help\n"
    "       furuta-sim identify [OPTIONS] DATA...\n"
    "                                            fit the model to recordings\n"
    "       furuta-sim replay [OPTIONS] SCENARIO DATA...\n"
    "                                            the model against recordings\n"
    "\n"
    "SCENARIO is an INI file; - reads it from standard input.\n"
    "\n"
    "Options:\n"
    "  --set SECTION.KEY=VALUE  override or add a scenario key (repeatable)\n"
    "  -o FILE                  write the trajectory to FILE (replaced only\n"
    "                           when the run succeeds)\n"
    "  --events FILE            write every mode switch to FILE as CSV\n"
    "                           t,from_mode,to_mode,cause\n"
    "  --format csv|npy         the trajectory's format (default: npy when\n"
    "                           FILE of -o ends in .npy, else csv)\n"
    "  --stats                  print solver statistics on stderr\n"
    "  --max-rows N             refuse a run of more than N output rows\n"
    "                           (default 1e9; 0 for no limit)\n"
    "  -h, --help               print this help and exit\n"
    "  --version                print the version and exit\n"
    "\n"
    "Exit status: 0 success, 1 internal error, 2 bad command line or\n"
    "scenario, 3 solver failure, 4 output failure, 5 interrupted.\n";

typedef struct options {
    int describe;
    const char *scenario;
    const char **sets;
    int nsets;
    const char *out_path;
    const char *events_path;
    int stats;
    double max_rows;
    int npy;              /* -1: by the name of -o FILE; 0 csv; 1 npy */
} options;

static int usage_error(const char *fmt, const char *arg)
{
    fputs("furuta-sim: ", stderr);
    fprintf(stderr, fmt, arg);
    fputs("\nTry 'furuta-sim --help'.\n", stderr);
    return EXIT_USAGE;
}

/* Returns -1 to go on, else the exit status to end with. */
static int parse_args(int argc, char **argv, options *o)
{
    int i = 1;
    if (argc > 1 && strcmp(argv[1], "describe") == 0) {
        o->describe = 1;
        i = 2;
    }
    o->sets = calloc((size_t)argc, sizeof *o->sets);
    if (o->sets == NULL)
        return EXIT_INTERNAL;
    for (; i < argc; i++) {
        const char *a = argv[i];
        const char *next = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            fputs(usage_text, stdout);
            return fflush(stdout) == 0 ? EXIT_OK : EXIT_OUTPUT;
        } else if (strcmp(a, "--version") == 0) {
            printf("furuta-sim %s (SUNDIALS %s)\n", FU_VERSION,
                   SUNDIALS_VERSION);
            return fflush(stdout) == 0 ? EXIT_OK : EXIT_OUTPUT;
        } else if (strcmp(a, "--stats") == 0 && !o->describe) {
            o->stats = 1;
        } else if (strcmp(a, "--max-rows") == 0 && !o->describe) {
            char *end;
            errno = 0;
            o->max_rows = next ? strtod(next, &end) : -1;
            if (next == NULL || errno != 0 || end == next || *end != '\0'
                || !(o->max_rows >= 0) || isinf(o->max_rows))
                return usage_error("--max-rows needs a number >= 0, not '%s'",
                                   next ? next : "");
            i++;
        } else if (strcmp(a, "--format") == 0 && !o->describe) {
            if (next == NULL || (strcmp(next, "csv") != 0
                                 && strcmp(next, "npy") != 0))
                return usage_error("--format needs csv or npy, not '%s'",
                                   next ? next : "");
            o->npy = strcmp(next, "npy") == 0;
            i++;
        } else if (strcmp(a, "--set") == 0 || strcmp(a, "-o") == 0
                   || strcmp(a, "--events") == 0) {
            if (next == NULL)
                return usage_error("option '%s' needs an argument", a);
            if (a[2] == 's')
                o->sets[o->nsets++] = next;
            else if (o->describe)
                return usage_error("option '%s' does not go with describe", a);
            else if (a[1] == 'o')
                o->out_path = next;
            else
                o->events_path = next;
            i++;
        } else if (a[0] == '-' && a[1] != '\0') {
            return usage_error("unknown option '%s'", a);
        } else if (o->scenario != NULL) {
            return usage_error("more than one scenario given ('%s')", a);
        } else {
            o->scenario = a;
        }
    }
    if (o->scenario == NULL)
        return usage_error("%sno scenario given", "");
    if (o->npy < 0) {
        const char *dot = o->out_path ? strrchr(o->out_path, '.') : NULL;
        o->npy = dot != NULL && strcmp(dot, ".npy") == 0;
    }
    return -1;
}

/* An output file written under a temporary name and renamed into place only
 * when everything succeeded, so that a failed run never leaves a truncated
 * file that looks complete. */
typedef struct atomic_file {
    const char *path;
    char *tmp;
    FILE *fp;
} atomic_file;

static int atomic_open(atomic_file *af, const char *path)
{
    af->path = path;
    af->fp = NULL;
    af->tmp = NULL;
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
        /* a device or pipe (/dev/stdout, a FIFO): nothing to replace */
        if ((af->fp = fopen(path, "w")) == NULL) {
            fprintf(stderr, "furuta-sim: %s: cannot open: %s\n", path,
                    strerror(errno));
            return -1;
        }
        return 0;
    }
    af->tmp = malloc(strlen(path) + sizeof ".tmp.XXXXXX");
    if (af->tmp == NULL)
        return -1;
    strcpy(af->tmp, path);
    strcat(af->tmp, ".tmp.XXXXXX");
    const int fd = mkstemp(af->tmp);
    /* mkstemp makes the file private; give it the mode a new file gets */
    const mode_t mask = umask(0);
    umask(mask);
    if (fd < 0 || fchmod(fd, 0666 & ~mask) != 0
        || (af->fp = fdopen(fd, "w")) == NULL) {
        fprintf(stderr, "furuta-sim: %s: cannot create: %s\n", path,
                strerror(errno));
        if (fd >= 0) {
            close(fd);
            unlink(af->tmp);
        }
        free(af->tmp);
        af->tmp = NULL;
        return -1;
    }
    return 0;
}

/* What becomes of an output file when the run ends. */
typedef enum outcome {
    OUTCOME_KEEP,      /* success: the file takes its name */
    OUTCOME_PARTIAL,   /* the run stopped early: kept as FILE.partial */
    OUTCOME_DROP       /* nothing worth keeping: removed */
} outcome;

/* Closes; renames into place (FILE or FILE.partial) or removes, as `what`
 * says. Returns 0 when the file is where `what` wants it. */
static int atomic_close(atomic_file *af, outcome what)
{
    const int success = what == OUTCOME_KEEP;
    if (af->fp == NULL)
        return 0;
    if (af->tmp == NULL) {
        const int rc = fclose(af->fp);
        af->fp = NULL;
        if (rc != 0 && success)
            fprintf(stderr, "furuta-sim: %s: writing failed: %s\n", af->path,
                    strerror(errno));
        return rc == 0 ? 0 : -1;
    }
    int rc = 0;
    if (fclose(af->fp) != 0) {
        if (what != OUTCOME_DROP)
            fprintf(stderr, "furuta-sim: %s: writing failed: %s\n", af->path,
                    strerror(errno));
        rc = -1;
    }
    if (rc == 0 && what != OUTCOME_DROP) {
        char *dest = malloc(strlen(af->path) + sizeof ".partial");
        if (dest == NULL) {
            rc = -1;
        } else {
            strcpy(dest, af->path);
            if (what == OUTCOME_PARTIAL)
                strcat(dest, ".partial");
            if (rename(af->tmp, dest) != 0) {
                fprintf(stderr, "furuta-sim: %s: cannot rename into place: "
                        "%s\n", dest, strerror(errno));
                rc = -1;
            }
            free(dest);
        }
    }
    if (rc != 0 || what == OUTCOME_DROP)
        unlink(af->tmp);
    free(af->tmp);
    af->tmp = NULL;
    af->fp = NULL;
    return rc;
}

typedef struct sinks {
    const fu_scenario *sc;
    FILE *out;
    FILE *events;   /* NULL: no events file */
    int npy;        /* the trajectory as .npy, else CSV */
    long rows;      /* rows written */
    fu_measure_state meas;   /* [output] encoder_counts, noise_std, seed */
} sinks;

static int write_row(void *ctx, const fu_sample *s)
{
    sinks *k = ctx;
    fu_sample measured;
    k->rows++;
    if (fu_measure_active(&k->sc->meas)) {   /* the rows only, not the run */
        measured = *s;
        fu_measure_apply(&k->meas, &measured.y[0], &measured.y[2]);
        s = &measured;
    }
    if (k->npy)
        return fu_npy_write_row(k->out, k->sc->cols, k->sc->ncols, &k->sc->p,
                                s);
    return fu_csv_write_row(k->out, k->sc->cols, k->sc->ncols,
                            k->sc->precision, &k->sc->p, s);
}

/* The header before the rows (CSV), or the .npy header to be completed
 * by finish_trajectory. */
static int begin_trajectory(sinks *k)
{
    if (!k->npy)
        return fu_csv_write_header(k->out, k->sc->cols, k->sc->ncols);
    return fu_npy_begin(k->out, k->sc->cols, k->sc->ncols);
}

static int finish_trajectory(sinks *k)
{
    if (!k->npy)
        return 0;
    return fu_npy_finish(k->out, k->sc->cols, k->sc->ncols, k->rows);
}

static int write_event(void *ctx, double t, int from, int to,
                       const char *cause)
{
    const sinks *k = ctx;
    if (k->events == NULL)
        return 0;
    return fprintf(k->events, "%.17g,%d,%d,%s\n", t, from, to, cause) < 0
           ? -1 : 0;
}

/* CPU seconds this process has used so far. */
static double cpu_seconds(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) != 0)
        return NAN;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void print_stats(const fu_sim_stats *st, double cpu_run)
{
    fprintf(stderr,
            "steps = %ld\nrhs_evals = %ld\nroot_evals = %ld\n"
            "err_test_fails = %ld\nnonlin_conv_fails = %ld\nevents = %ld\n"
            "restarts = %ld\nrows = %ld\nt_reached = %.17g\n",
            st->steps, st->rhs_evals, st->root_evals, st->err_test_fails,
            st->nonlin_fails, st->events, st->restarts, st->rows,
            st->t_reached);
    /* the run alone, without starting the process and loading the
     * scenario: what the solver (and the output) cost */
    fprintf(stderr, "cpu_run_s = %.6f\n", cpu_run);
    if (st->rhs_evals > 0)
        fprintf(stderr, "cpu_per_rhs_us = %.4f\n",
                1e6 * cpu_run / (double)st->rhs_evals);
    struct rusage ru;
    if (getrusage(RUSAGE_SELF, &ru) == 0)
        fprintf(stderr, "peak_rss_kib = %ld\n", ru.ru_maxrss);
}

static volatile sig_atomic_t stop_signal;

static void on_stop_signal(int signo)
{
    stop_signal = signo;
}

/* SIGINT and SIGTERM end the run at the next solver step, cleanly. */
static void catch_stop_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_stop_signal;
    sa.sa_flags = SA_RESTART;   /* a write in progress completes */
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

static int run(const options *o, const fu_scenario *sc)
{
    atomic_file out_file = {0}, events_file = {0};
    sinks k = { sc, stdout, NULL, o->npy, 0, { { 0 }, 0, 0 } };
    fu_measure_init(&k.meas, &sc->meas);
    int status = EXIT_OUTPUT;
    outcome what = OUTCOME_DROP;

    if (o->out_path) {
        if (atomic_open(&out_file, o->out_path) != 0)
            goto cleanup;
        k.out = out_file.fp;
    }
    if (o->events_path) {
        if (atomic_open(&events_file, o->events_path) != 0)
            goto cleanup;
        k.events = events_file.fp;
        if (fputs("t,from_mode,to_mode,cause\n", k.events) == EOF)
            goto cleanup;
    }
    /* .npy: the row count goes into the header at the end */
    if (k.npy && fseek(k.out, 0, SEEK_CUR) != 0) {
        fputs("furuta-sim: npy output needs a file it can seek in: give "
              "-o FILE.npy\n", stderr);
        goto cleanup;
    }
    if (begin_trajectory(&k) != 0) {
        fputs("furuta-sim: writing output failed\n", stderr);
        goto cleanup;
    }

    catch_stop_signals();
    fu_sim_sink sink = { write_row, write_event, &k, &stop_signal };
    fu_sim_stats stats;
    fu_error err;
    fu_error_clear(&err);
    const double cpu0 = cpu_seconds();
    const fu_sim_status rc = fu_sim_run(sc, &sink, &stats, &err);
    const double cpu_run = cpu_seconds() - cpu0;
    if (o->stats)
        print_stats(&stats, cpu_run);
    switch (rc) {
    case FU_SIM_OK:
        status = EXIT_OK;
        what = OUTCOME_KEEP;
        break;
    case FU_SIM_SOLVER:
        fprintf(stderr, "furuta-sim: %s\n", err.msg);
        status = EXIT_SOLVER;
        what = OUTCOME_PARTIAL;
        break;
    case FU_SIM_INTERRUPTED:
        fprintf(stderr, "furuta-sim: %s (%s)\n", err.msg,
                stop_signal == SIGINT ? "SIGINT" : "SIGTERM");
        status = EXIT_INTERRUPTED;
        what = OUTCOME_PARTIAL;
        break;
    case FU_SIM_OUTPUT:
        fprintf(stderr, "furuta-sim: %s\n", err.msg);
        break;
    }
    if (what != OUTCOME_DROP && finish_trajectory(&k) != 0) {
        fputs("furuta-sim: writing output failed\n", stderr);
        status = EXIT_OUTPUT;
        what = OUTCOME_DROP;
    }

cleanup:
    if (atomic_close(&events_file, what) != 0 && status == EXIT_OK)
        status = EXIT_OUTPUT;
    if (atomic_close(&out_file, what) != 0 && status == EXIT_OK)
        status = EXIT_OUTPUT;
    return status;
}

int main(int argc, char **argv)
{
    if (argc > 1 && (strcmp(argv[1], "equilibria") == 0
                     || strcmp(argv[1], "linearize") == 0
                     || strcmp(argv[1], "gains") == 0))
        return fu_cli_analysis(argc - 1, argv + 1);
    if (argc > 1 && strcmp(argv[1], "identify") == 0)
        return fu_cli_ident(argc - 1, argv + 1);
    if (argc > 1 && strcmp(argv[1], "replay") == 0)
        return fu_cli_replay(argc - 1, argv + 1);
    options o = {0};
    o.max_rows = DEFAULT_MAX_ROWS;
    o.npy = -1;
    int status = parse_args(argc, argv, &o);
    if (status >= 0) {
        free(o.sets);
        return status;
    }

    fu_scenario sc;
    if (fu_cli_load(o.scenario, o.sets, o.nsets, &sc) != 0) {
        free(o.sets);
        return EXIT_USAGE;
    }
    const char *why = o.describe ? fu_scenario_describable(&sc) : NULL;
    if (why != NULL) {
        fprintf(stderr, "furuta-sim: describe %s: %s\n", o.scenario, why);
        status = EXIT_USAGE;
    } else if (o.describe) {
        status = fu_scenario_describe(stdout, &sc) == 0 ? EXIT_OK : EXIT_OUTPUT;
    } else if (!(fu_sim_rows(&sc) <= FU_SIM_MAX_ROWS)) {
        fprintf(stderr, "furuta-sim: %s: the run would write %.3g rows "
                "([solver] t_end = %.17g, [output] dt = %.17g), more than the "
                "2^53 whose times k*dt are distinct doubles\n", o.scenario,
                fu_sim_rows(&sc), sc.t_end, sc.dt);
        status = EXIT_USAGE;
    } else if (o.max_rows > 0 && fu_sim_rows(&sc) > o.max_rows) {
        fprintf(stderr, "furuta-sim: %s: the run would write %.17g rows "
                "([solver] t_end = %.17g, [output] dt = %.17g), more than "
                "--max-rows %.17g; give a larger --max-rows (0: no limit) to "
                "confirm\n", o.scenario, fu_sim_rows(&sc), sc.t_end, sc.dt,
                o.max_rows);
        status = EXIT_USAGE;
    } else {
        status = run(&o, &sc);
    }
    fu_scenario_free(&sc);
    free(o.sets);

    /* data still buffered for stdout must reach it, or the user hears */
    if (fflush(stdout) != 0 || ferror(stdout)) {
        if (status == EXIT_OK || status == EXIT_SOLVER
            || status == EXIT_INTERRUPTED) {
            fputs("furuta-sim: writing output failed\n", stderr);
            status = EXIT_OUTPUT;
        }
    }
    return status;
}
