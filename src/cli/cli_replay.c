/* furuta-sim replay: a scenario's model against recordings of the rig
 * (furuta/replay.h). Everything is computed before anything is printed, so
 * that a failure leaves stdout empty; the simulated trajectories of -o DIR
 * are written under temporary names and renamed into place only when every
 * recording has been replayed. */
#include "cli_replay.h"
#include "cli_output.h"
#include "cli_util.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "furuta/error.h"
#include "furuta/ident.h"
#include "furuta/ini.h"
#include "furuta/replay.h"
#include "furuta/scenario.h"

static const char *const usage_text =
    "Usage: furuta-sim replay [--horizon H[,H...]] [--cutoff HZ] [--delay S]\n"
    "                         [--trim-start S] [--trim-end S] [-o DIR]\n"
    "                         [--theta-offset RAD]\n"
    "                         [--set S.K=V]... [--unset S.K]... SCENARIO DATA...\n"
    "\n"
    "Simulates each recording DATA through the model of SCENARIO from the\n"
    "measured initial state, with the recording's input held from sample to\n"
    "sample (volts u with a [motor], else tau_u), and prints how well the\n"
    "model predicts the measured angles, as CSV on stdout:\n"
    "  recording,horizon,n,rms_phi,max_phi,rms_theta,max_theta,tp_n,\n"
    "  tp_max_theta\n"
    "one line per recording and horizon ('open': the whole recording in one\n"
    "run; H: runs of H seconds restarted from the measured state every H\n"
    "seconds, error at H), then the same pooled over all recordings\n"
    "(recording 'all'). Errors in rad. tp_n, tp_max_theta (open lines\n"
    "only): theta's turning points compared and their largest error.\n"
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
    "  --theta-offset RAD  added to the recorded theta (identify's\n"
    "                   theta_offset: the logs' zero error; default 0)\n"
    "  -o DIR           write each simulated trajectory to\n"
    "                   DIR/NAME.replay.csv (NAME: the recording's file name\n"
    "                   without .csv): t,phi,phidot,theta,thetadot,u,tau_u\n"
    "                   at the recording's samples, and theta's turning\n"
    "                   points to DIR/NAME.turning.csv:\n"
    "                   t_meas,theta_meas,t_sim,theta_sim\n"
    "  --set S.K=V      override a scenario key (repeatable)\n"
    "  --unset S.K      remove a scenario key (repeatable)\n"
    "  -h, --help       print this help and exit\n"
    "Exit status: 0 success, 1 internal error, 2 bad command line, scenario\n"
    "or DATA, 3 a simulation failed, 4 output failure.\n";

typedef struct args {
    const char *scenario;
    const char **data;
    int ndata;
    const char **sets;
    int nsets;
    const char *dir;
    double delay;
    int delay_given;
    double theta_offset;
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
            return fu_cli_usage_error(FU_CMD_REPLAY, "--horizon: '%.*s' is "
                                      "too long", (int)len, p);
        memcpy(item, p, len);
        item[len] = '\0';
        double h;
        const char *why = fu_ini_parse_real(item, &h);
        if (why != NULL)
            return fu_cli_usage_error(FU_CMD_REPLAY, "--horizon '%s': %s",
                                      item, why);
        if (!(h > 0.0))
            return fu_cli_usage_error(FU_CMD_REPLAY, "--horizon needs "
                                      "numbers > 0, not '%s'", item);
        if (a->o.nhorizons == FU_REPLAY_MAX_HORIZONS)
            return fu_cli_usage_error(FU_CMD_REPLAY, "more than %d horizons "
                                      "given", FU_REPLAY_MAX_HORIZONS);
        a->o.horizon[a->o.nhorizons++] = h;
        if (comma == NULL)
            return -1;
        p = comma + 1;
    }
}

/* One option or operand; returns -1 to go on, else the exit status. */
static int take_argument(void *user, fu_cli_option opt, const char *v)
{
    args *a = user;
    switch (opt) {
    case FU_OPT_HELP:
        return fu_cli_help(usage_text);
    case FU_OPT_OPERAND:
        if (a->scenario == NULL)
            a->scenario = v;
        else
            a->data[a->ndata++] = v;
        return -1;
    case FU_OPT_HORIZON:
        return parse_horizons(a, v);
    case FU_OPT_CUTOFF:
        return fu_cli_number(FU_CMD_REPLAY, opt, 1, v, &a->o.cutoff);
    case FU_OPT_DELAY:
        a->delay_given = 1;
        return fu_cli_number(FU_CMD_REPLAY, opt, 2, v, &a->delay);
    case FU_OPT_TRIM_START:
        return fu_cli_number(FU_CMD_REPLAY, opt, 2, v, &a->o.trim_start);
    case FU_OPT_TRIM_END:
        return fu_cli_number(FU_CMD_REPLAY, opt, 2, v, &a->o.trim_end);
    case FU_OPT_THETA_OFFSET:
        return fu_cli_number(FU_CMD_REPLAY, opt, 0, v, &a->theta_offset);
    case FU_OPT_OUTPUT:
        a->dir = v;
        return -1;
    case FU_OPT_SET:
    case FU_OPT_UNSET:
        return fu_cli_override(opt, v, a->sets, &a->nsets);
    default:
        /* fu_cli_next gives only replay's options */
        return fu_cli_unhandled(FU_CMD_REPLAY, opt);
    }
}

/* Returns -1 to go on, else the exit status to end with. */
static int parse_args(int argc, char **argv, args *a)
{
    const int rc = fu_cli_scan(FU_CMD_REPLAY, argc, argv, 1, take_argument,
                               a);
    if (rc >= 0)
        return rc;
    if (a->scenario == NULL)
        return fu_cli_usage_error(FU_CMD_REPLAY, "no SCENARIO given");
    if (a->ndata == 0)
        return fu_cli_usage_error(FU_CMD_REPLAY, "no DATA file given");
    int stdin_uses = strcmp(a->scenario, "-") == 0;
    for (int k = 0; k < a->ndata; k++)
        stdin_uses += strcmp(a->data[k], "-") == 0;
    if (stdin_uses > 1)
        return fu_cli_usage_error(FU_CMD_REPLAY, "standard input ('-') "
                                  "given more than once");
    return -1;
}

static const char *display_name(const char *path)
{
    return strcmp(path, "-") == 0 ? "<stdin>" : path;
}

/* A summary line; tp_n, tp_max empty when tp_n is (size_t)-1. */
static void put_err(const char *name, const char *horizon,
                    const fu_replay_err *e, size_t tp_n, double tp_max)
{
    printf("%s,%s,%zu,%.9g,%.9g,%.9g,%.9g,", name, horizon, e->n,
           fu_replay_rms(e->ss_phi, e->n), e->max_phi,
           fu_replay_rms(e->ss_theta, e->n), e->max_theta);
    if (tp_n == (size_t)-1)
        puts(",");
    else
        printf("%zu,%.9g\n", tp_n, tp_max);
}

static void print_summary(const args *a, const fu_replay_result *r)
{
    puts("recording,horizon,n,rms_phi,max_phi,rms_theta,max_theta,tp_n,"
         "tp_max_theta");
    fu_replay_err all_open = {0}, all_h[FU_REPLAY_MAX_HORIZONS];
    memset(all_h, 0, sizeof all_h);
    size_t all_tp = 0;
    double all_tp_max = 0.0;
    const size_t none = (size_t)-1;
    char h[64];
    for (int k = 0; k < a->ndata; k++) {
        const char *name = display_name(a->data[k]);
        put_err(name, "open", &r[k].open, r[k].ntp, r[k].tp_max);
        fu_replay_err_add(&all_open, &r[k].open);
        all_tp += r[k].ntp;
        all_tp_max = fmax(all_tp_max, r[k].tp_max);
        for (int j = 0; j < a->o.nhorizons; j++) {
            snprintf(h, sizeof h, "%.17g", a->o.horizon[j]);
            put_err(name, h, &r[k].horizon[j], none, 0.0);
            fu_replay_err_add(&all_h[j], &r[k].horizon[j]);
        }
    }
    put_err("all", "open", &all_open, all_tp, all_tp_max);
    for (int j = 0; j < a->o.nhorizons; j++) {
        snprintf(h, sizeof h, "%.17g", a->o.horizon[j]);
        put_err("all", h, &all_h[j], none, 0.0);
    }
}

/* DIR/NAME.SUFFIX for recording path (NAME: its base name without a
 * final .csv; "stdin" for -). */
static int output_path(const char *dir, const char *path, const char *suffix,
                       char *out, size_t size)
{
    const char *base = strcmp(path, "-") == 0 ? "stdin" : strrchr(path, '/');
    base = base ? (base[0] == '/' ? base + 1 : base) : path;
    size_t len = strlen(base);
    if (len > 4 && strcmp(base + len - 4, ".csv") == 0)
        len -= 4;
    const int n = snprintf(out, size, "%s/%.*s.%s", dir, (int)len, base,
                           suffix);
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

static int write_turns(FILE *f, const fu_replay_result *r)
{
    fputs("t_meas,theta_meas,t_sim,theta_sim\n", f);
    for (size_t k = 0; k < r->ntp; k++) {
        const double *v = r->tp + 4 * k;
        fprintf(f, "%.17g,%.17g,%.17g,%.17g\n", v[0], v[1], v[2], v[3]);
    }
    return ferror(f) ? -1 : 0;
}

/* Writes every file (two per recording: the trajectory and the turning
 * points) under a temporary name (cli_output.h), then renames them all
 * into place; on a failure removes what it wrote. */
static int write_outputs(const args *a, const fu_replay_result *r)
{
    enum { PATH = 4096 };
    static const char *const suffix[2] = { "replay.csv", "turning.csv" };
    const int nout = 2 * a->ndata;
    char (*paths)[PATH] = calloc((size_t)nout, sizeof *paths);
    fu_cli_output *out = calloc((size_t)nout, sizeof *out);
    fu_error err;
    fu_error_clear(&err);
    int opened = 0, ok = 0;
    if (paths == NULL || out == NULL) {
        fu_error_code_set(&err, FU_ERR_NOMEM, "out of memory");
        goto cleanup;
    }
    for (int k = 0; k < nout; k++) {
        if (output_path(a->dir, a->data[k / 2], suffix[k % 2], paths[k],
                        PATH) != 0) {
            fu_error_code_set(&err, FU_ERR_OUTPUT, "%s: output path too long",
                              a->dir);
            goto cleanup;
        }
        for (int j = 0; j < k; j++)
            if (strcmp(paths[j], paths[k]) == 0) {
                fu_error_set(&err, "%s and %s would both be written to %s",
                             display_name(a->data[j / 2]),
                             display_name(a->data[k / 2]), paths[k]);
                goto cleanup;
            }
    }
    for (; opened < nout; opened++) {
        if (fu_cli_open_output(&out[opened], paths[opened], &err) != 0)
            goto cleanup;
        const fu_replay_result *rk = &r[opened / 2];
        if ((opened % 2 ? write_turns(out[opened].fp, rk)
                        : write_trajectory(out[opened].fp, rk)) != 0) {
            fu_error_code_set(&err, FU_ERR_OUTPUT, "writing %s: %s",
                              out[opened].name, strerror(errno));
            opened++;
            goto cleanup;
        }
    }
    ok = 1;
    for (int k = 0; k < opened; k++)
        if (fu_cli_close_output(&out[k], FU_CLI_KEEP, &err) != 0)
            ok = 0;
    opened = 0;
cleanup:
    for (int k = 0; k < opened; k++)
        fu_cli_close_output(&out[k], FU_CLI_DROP, NULL);
    free(out);
    free(paths);
    if (ok)
        return FU_EXIT_OK;
    fu_cli_error(FU_CMD_REPLAY, "%s", err.msg);
    return fu_error_exit_status(&err);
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
    fu_error err;
    fu_error_clear(&err);
    int status = FU_EXIT_INTERNAL;
    if (a.data == NULL || a.sets == NULL) {
        fu_cli_error(FU_CMD_REPLAY, "out of memory");
        goto cleanup;
    }
    status = parse_args(argc, argv, &a);
    if (status >= 0)
        goto cleanup;
    status = fu_cli_load(a.scenario, a.sets, a.nsets, &sc);
    if (status != 0)
        goto cleanup;
    loaded = 1;
    a.o.delay = a.delay_given ? a.delay : sc.in.delay;
    d = calloc((size_t)a.ndata, sizeof *d);
    r = calloc((size_t)a.ndata, sizeof *r);
    if (d == NULL || r == NULL) {
        fu_cli_error(FU_CMD_REPLAY, "out of memory");
        status = FU_EXIT_INTERNAL;
        goto cleanup;
    }
    for (; nloaded < a.ndata; nloaded++) {
        fu_cli_input in;
        if (fu_cli_open_input(a.data[nloaded], &in, &err) != 0) {
            status = fu_cli_report(&err);
            goto cleanup;
        }
        /* as identify reads it; a recording of the pendulum alone may lack
         * phi (the arm locked) and the input (none applied) */
        fu_ident_read_options ro;
        fu_ident_default_read_options(&ro);
        ro.need_phi = 0;
        ro.need_input = 0;
        ro.volts = sc.ctl.R_m > 0;
        const int bad = fu_ident_read_with(in.fp, in.name, &ro, &d[nloaded],
                                           &err);
        fu_cli_close_input(&in);
        if (bad) {
            status = fu_cli_report(&err);
            goto cleanup;
        }
        for (size_t k = 0; k < d[nloaded].n; k++)
            d[nloaded].theta[k] += a.theta_offset;
    }
    for (; nrun < a.ndata; nrun++) {
        if (fu_replay_run(&sc, &d[nrun], &a.o, &r[nrun], &err) != 0) {
            fu_cli_error(FU_CMD_REPLAY, "%s: %s", display_name(a.data[nrun]),
                         err.msg);
            status = fu_error_exit_status(&err);
            goto cleanup;
        }
    }
    status = a.dir ? write_outputs(&a, r) : FU_EXIT_OK;
    if (status == FU_EXIT_OK)
        print_summary(&a, r);
    status = fu_cli_finish_stdout(status);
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
