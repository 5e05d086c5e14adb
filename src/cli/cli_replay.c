/* furuta-sim replay: a scenario's model against recordings of the rig
 * (furuta/replay.h). Everything is computed before anything is printed, so
 * that a failure leaves stdout empty; the simulated trajectories of -o DIR
 * are written under temporary names and renamed into place only when every
 * recording has been replayed. */
#include "cli_replay.h"
#include "cli_util.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "furuta/error.h"
#include "furuta/ident.h"
#include "furuta/ini.h"
#include "furuta/replay.h"
#include "furuta/scenario.h"

static const char *const usage_text =
    "Usage: furuta-sim replay [--horizon H[,H...]] [--cutoff HZ] [--delay S]\n"
    "                         [--trim-start S] [--trim-end S] [-o DIR]\n"
    "                         [--set SECTION.KEY=VALUE]... SCENARIO DATA...\n"
    "\n"
    "Simulates each recording DATA through the model of SCENARIO from the\n"
    "measured initial state, with the recording's input held from sample to\n"
    "sample (volts u with a [motor], else tau_u), and prints how well the\n"
    "model predicts the measured angles, as CSV on stdout:\n"
    "  recording,horizon,n,rms_phi,max_phi,rms_theta,max_theta\n"
    "one line per recording and horizon ('open': the whole recording in one\n"
    "run; H: runs of H seconds restarted from the measured state every H\n"
    "seconds, error at H), then the same pooled over all recordings\n"
    "(recording 'all'). Errors in rad.\n"
    "\n"
    "DATA: CSV with columns t, phi, theta and the input (as identify reads\n"
    "it); - reads standard input.\n"
    "  --horizon LIST   prediction horizons [s], comma-separated, > 0\n"
    "                   (repeatable; at most 16 in all)\n"
    "  --cutoff HZ      the rate estimates' cutoff, as identify's\n"
    "                   (default 15)\n"
    "  --delay S        the input acts S seconds after its time stamp\n"
    "                   (default: the scenario's [input] delay, else 0)\n"
    "  --trim-start S   replay each recording as if it began S s later\n"
    "  --trim-end S     ... and ended S s earlier (defaults 0)\n"
    "  -o DIR           write each simulated trajectory to\n"
    "                   DIR/NAME.replay.csv (NAME: the recording's file name\n"
    "                   without .csv): t,phi,phidot,theta,thetadot,u,tau_u\n"
    "                   at the recording's samples\n"
    "  --set S.K=V      override a scenario key (repeatable)\n"
    "  -h, --help       print this help and exit\n"
    "Exit status: 0 success, 1 internal error, 2 bad command line, scenario\n"
    "or DATA, 3 a simulation failed, 4 output failure.\n";

#define usage_error(...) fu_cli_usage_error("replay", __VA_ARGS__)

typedef struct args {
    const char *scenario;
    const char **data;
    int ndata;
    const char **sets;
    int nsets;
    const char *dir;
    double cutoff, delay;
    int cutoff_given, delay_given, trim_start_given, trim_end_given;
    fu_replay_options o;
} args;

/* Appends the horizons of "H,H,..." to a->o. */
static int parse_horizons(args *a, const char *list)
{
    char item[128];
    const char *p = list;
    for (;;) {
        const char *comma = strchr(p, ',');
        const size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (len >= sizeof item)
            return usage_error("--horizon: '%.*s' is too long", (int)len, p);
        memcpy(item, p, len);
        item[len] = '\0';
        double h;
        const char *why = fu_ini_parse_real(item, &h);
        if (why != NULL)
            return usage_error("--horizon '%s': %s", item, why);
        if (!(h > 0.0))
            return usage_error("--horizon needs numbers > 0, not '%s'", item);
        if (a->o.nhorizons == FU_REPLAY_MAX_HORIZONS)
            return usage_error("more than %d horizons given",
                               FU_REPLAY_MAX_HORIZONS);
        a->o.horizon[a->o.nhorizons++] = h;
        if (comma == NULL)
            return -1;
        p = comma + 1;
    }
}

/* Returns -1 to go on, else the exit status to end with. */
static int parse_args(int argc, char **argv, args *a)
{
    for (int i = 1; i < argc; i++) {
        const char *s = argv[i];
        const char *next = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(s, "-h") == 0 || strcmp(s, "--help") == 0) {
            fputs(usage_text, stdout);
            return fflush(stdout) == 0 && !ferror(stdout) ? FU_EXIT_OK
                                                         : FU_EXIT_OUTPUT;
        }
        if (strcmp(s, "--horizon") == 0 || strcmp(s, "--cutoff") == 0
            || strcmp(s, "--delay") == 0 || strcmp(s, "--trim-start") == 0
            || strcmp(s, "--trim-end") == 0 || strcmp(s, "-o") == 0
            || strcmp(s, "--set") == 0) {
            if (next == NULL)
                return usage_error("option '%s' needs an argument", s);
            i++;
            int rc = -1;
            if (s[2] == 'h')
                rc = parse_horizons(a, next);
            else if (s[2] == 'c')
                rc = fu_cli_number("replay", "--cutoff", 1, next, &a->cutoff,
                                   &a->cutoff_given);
            else if (s[2] == 'd')
                rc = fu_cli_number("replay", "--delay", 2, next, &a->delay,
                                   &a->delay_given);
            else if (strcmp(s, "--trim-start") == 0)
                rc = fu_cli_number("replay", s, 2, next, &a->o.trim_start,
                                   &a->trim_start_given);
            else if (strcmp(s, "--trim-end") == 0)
                rc = fu_cli_number("replay", s, 2, next, &a->o.trim_end,
                                   &a->trim_end_given);
            else if (s[1] == 'o') {
                if (a->dir != NULL)
                    return usage_error("option '-o' given twice");
                a->dir = next;
            } else
                a->sets[a->nsets++] = next;
            if (rc >= 0)
                return rc;
        } else if (s[0] == '-' && s[1] != '\0') {
            return usage_error("unknown option '%s'", s);
        } else if (a->scenario == NULL) {
            a->scenario = s;
        } else {
            a->data[a->ndata++] = s;
        }
    }
    if (a->scenario == NULL)
        return usage_error("no SCENARIO given");
    if (a->ndata == 0)
        return usage_error("no DATA file given");
    int stdin_uses = strcmp(a->scenario, "-") == 0;
    for (int k = 0; k < a->ndata; k++)
        stdin_uses += strcmp(a->data[k], "-") == 0;
    if (stdin_uses > 1)
        return usage_error("standard input ('-') given more than once");
    return -1;
}

static const char *display_name(const char *path)
{
    return strcmp(path, "-") == 0 ? "<stdin>" : path;
}

static void put_err(const char *name, const char *horizon,
                    const fu_replay_err *e)
{
    printf("%s,%s,%zu,%.9g,%.9g,%.9g,%.9g\n", name, horizon, e->n,
           fu_replay_rms(e->ss_phi, e->n), e->max_phi,
           fu_replay_rms(e->ss_theta, e->n), e->max_theta);
}

static void print_summary(const args *a, const fu_replay_result *r)
{
    puts("recording,horizon,n,rms_phi,max_phi,rms_theta,max_theta");
    fu_replay_err all_open = {0}, all_h[FU_REPLAY_MAX_HORIZONS];
    memset(all_h, 0, sizeof all_h);
    char h[64];
    for (int k = 0; k < a->ndata; k++) {
        const char *name = display_name(a->data[k]);
        put_err(name, "open", &r[k].open);
        fu_replay_err_add(&all_open, &r[k].open);
        for (int j = 0; j < a->o.nhorizons; j++) {
            snprintf(h, sizeof h, "%.17g", a->o.horizon[j]);
            put_err(name, h, &r[k].horizon[j]);
            fu_replay_err_add(&all_h[j], &r[k].horizon[j]);
        }
    }
    put_err("all", "open", &all_open);
    for (int j = 0; j < a->o.nhorizons; j++) {
        snprintf(h, sizeof h, "%.17g", a->o.horizon[j]);
        put_err("all", h, &all_h[j]);
    }
}

/* DIR/NAME.replay.csv for recording path (NAME: its base name without a
 * final .csv; "stdin" for -). */
static int output_path(const char *dir, const char *path, char *out,
                       size_t size)
{
    const char *base = strcmp(path, "-") == 0 ? "stdin" : strrchr(path, '/');
    base = base ? (base[0] == '/' ? base + 1 : base) : path;
    size_t len = strlen(base);
    if (len > 4 && strcmp(base + len - 4, ".csv") == 0)
        len -= 4;
    const int n = snprintf(out, size, "%s/%.*s.replay.csv", dir, (int)len,
                           base);
    return n >= 0 && (size_t)n < size ? 0 : -1;
}

static int write_trajectory(FILE *f, const fu_replay_result *r)
{
    fputs("t,phi,phidot,theta,thetadot,u,tau_u\n", f);
    for (size_t k = 0; k < r->n; k++) {
        const double *v = r->sim + FU_REPLAY_COLS * k;
        fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", v[0], v[1],
                v[2], v[3], v[4], v[5], v[6]);
    }
    return ferror(f) ? -1 : 0;
}

/* Writes every trajectory under a temporary name, then renames them all
 * into place; on a failure removes what it wrote. */
static int write_outputs(const args *a, const fu_replay_result *r)
{
    enum { PATH = 4096 };
    char (*paths)[PATH] = calloc((size_t)a->ndata, sizeof *paths);
    char tmp[PATH + 16];
    int status = FU_EXIT_OK, written = 0;
    if (paths == NULL) {
        fputs("furuta-sim replay: out of memory\n", stderr);
        return FU_EXIT_INTERNAL;
    }
    for (int k = 0; k < a->ndata; k++) {
        if (output_path(a->dir, a->data[k], paths[k], PATH) != 0) {
            fprintf(stderr, "furuta-sim replay: %s: output path too long\n",
                    a->dir);
            status = FU_EXIT_OUTPUT;
            goto cleanup;
        }
        for (int j = 0; j < k; j++)
            if (strcmp(paths[j], paths[k]) == 0) {
                fprintf(stderr, "furuta-sim replay: %s and %s would both be "
                        "written to %s\n", display_name(a->data[j]),
                        display_name(a->data[k]), paths[k]);
                status = FU_EXIT_USAGE;
                goto cleanup;
            }
    }
    for (int k = 0; k < a->ndata; k++, written++) {
        snprintf(tmp, sizeof tmp, "%s.partial", paths[k]);
        FILE *f = fopen(tmp, "w");
        if (f == NULL) {
            fprintf(stderr, "furuta-sim replay: %s: %s\n", tmp,
                    strerror(errno));
            status = FU_EXIT_OUTPUT;
            goto cleanup;
        }
        const int bad = write_trajectory(f, &r[k]);
        const int saved = errno;
        if (fclose(f) != 0 || bad) {
            fprintf(stderr, "furuta-sim replay: writing %s failed: %s\n", tmp,
                    strerror(bad ? saved : errno));
            written++;
            status = FU_EXIT_OUTPUT;
            goto cleanup;
        }
    }
    for (int k = 0; k < a->ndata; k++) {
        snprintf(tmp, sizeof tmp, "%s.partial", paths[k]);
        if (rename(tmp, paths[k]) != 0) {
            fprintf(stderr, "furuta-sim replay: %s: cannot rename into "
                    "place: %s\n", paths[k], strerror(errno));
            status = FU_EXIT_OUTPUT;
            goto cleanup;
        }
    }
    written = 0;
cleanup:
    for (int k = 0; k < written; k++) {
        snprintf(tmp, sizeof tmp, "%s.partial", paths[k]);
        unlink(tmp);
    }
    free(paths);
    return status;
}

int fu_cli_replay(int argc, char **argv)
{
    args a;
    memset(&a, 0, sizeof a);
    fu_replay_default_options(&a.o);
    a.data = calloc((size_t)argc, sizeof *a.data);
    a.sets = calloc((size_t)argc, sizeof *a.sets);
    fu_replay_result *r = NULL;
    fu_ident_data *d = NULL;
    int nloaded = 0, nrun = 0, loaded = 0;
    fu_scenario sc;
    int status = FU_EXIT_INTERNAL;
    if (a.data == NULL || a.sets == NULL) {
        fputs("furuta-sim replay: out of memory\n", stderr);
        goto cleanup;
    }
    status = parse_args(argc, argv, &a);
    if (status >= 0)
        goto cleanup;
    if (a.cutoff_given)
        a.o.cutoff = a.cutoff;
    status = fu_cli_load(a.scenario, a.sets, a.nsets, &sc);
    if (status != 0)
        goto cleanup;
    loaded = 1;
    a.o.delay = a.delay_given ? a.delay : sc.in.delay;
    d = calloc((size_t)a.ndata, sizeof *d);
    r = calloc((size_t)a.ndata, sizeof *r);
    if (d == NULL || r == NULL) {
        fputs("furuta-sim replay: out of memory\n", stderr);
        status = FU_EXIT_INTERNAL;
        goto cleanup;
    }
    fu_error err;
    for (; nloaded < a.ndata; nloaded++) {
        fu_error_clear(&err);
        if (fu_ident_load(a.data[nloaded], &d[nloaded], &err) != 0) {
            fprintf(stderr, "%s\n", err.msg);
            status = FU_EXIT_USAGE;
            goto cleanup;
        }
    }
    for (; nrun < a.ndata; nrun++) {
        fu_error_clear(&err);
        const fu_replay_status st = fu_replay_run(&sc, &d[nrun], &a.o,
                                                  &r[nrun], &err);
        if (st != FU_REPLAY_OK) {
            fprintf(stderr, "furuta-sim replay: %s: %s\n",
                    display_name(a.data[nrun]), err.msg);
            status = st == FU_REPLAY_NOMEM ? FU_EXIT_INTERNAL
                   : st == FU_REPLAY_BAD_DATA ? FU_EXIT_USAGE : FU_EXIT_SOLVER;
            goto cleanup;
        }
    }
    status = a.dir ? write_outputs(&a, r) : FU_EXIT_OK;
    if (status != FU_EXIT_OK)
        goto cleanup;
    print_summary(&a, r);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "furuta-sim replay: writing standard output: %s\n",
                strerror(errno));
        status = FU_EXIT_OUTPUT;
    }
cleanup:
    for (int k = nrun - 1; k >= 0; k--)
        fu_replay_result_free(&r[k]);
    for (int k = nloaded - 1; k >= 0; k--)
        fu_ident_data_free(&d[k]);
    free(r);
    free(d);
    if (loaded)
        fu_scenario_free(&sc);
    free(a.sets);
    free(a.data);
    return status;
}
