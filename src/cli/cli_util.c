/* The command-line toolkit (see cli_util.h). */
#include "cli_util.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "cli_output.h"
#include "furuta/ini.h"
#include "furuta/scenario.h"

#define BIT(c) (1u << (c))
#define ANALYSIS (BIT(FU_CMD_EQUILIBRIA) | BIT(FU_CMD_LINEARIZE) \
                  | BIT(FU_CMD_GAINS))
#define SCENARIO_COMMANDS (BIT(FU_CMD_SIMULATE) | BIT(FU_CMD_DESCRIBE) \
                           | ANALYSIS)
#define RECORDING_COMMANDS (BIT(FU_CMD_IDENTIFY) | BIT(FU_CMD_REPLAY))

static const char *const command_names[FU_CMD_COUNT] = {
    [FU_CMD_SIMULATE] = "",
    [FU_CMD_DESCRIBE] = "describe",
    [FU_CMD_EQUILIBRIA] = "equilibria",
    [FU_CMD_LINEARIZE] = "linearize",
    [FU_CMD_GAINS] = "gains",
    [FU_CMD_IDENTIFY] = "identify",
    [FU_CMD_REPLAY] = "replay",
};

typedef struct option_spec {
    const char *name;
    const char *alias;    /* a short form, or NULL */
    int takes_value;
    unsigned commands;    /* BIT(command) for each command it belongs to */
    int repeats;          /* may be given more than once */
} option_spec;

static const option_spec options[FU_OPT_COUNT] = {
    [FU_OPT_HELP] = { "--help", "-h", 0, ~0u },
    [FU_OPT_VERSION] = { "--version", NULL, 0,
                         BIT(FU_CMD_SIMULATE) | BIT(FU_CMD_DESCRIBE) },
    [FU_OPT_SET] = { "--set", NULL, 1, SCENARIO_COMMANDS | BIT(FU_CMD_REPLAY),
                     1 },
    [FU_OPT_UNSET] = { "--unset", NULL, 1,
                       SCENARIO_COMMANDS | BIT(FU_CMD_REPLAY), 1 },
    [FU_OPT_OUTPUT] = { "-o", NULL, 1,
                        BIT(FU_CMD_SIMULATE) | BIT(FU_CMD_REPLAY) },
    [FU_OPT_EVENTS] = { "--events", NULL, 1, BIT(FU_CMD_SIMULATE) },
    [FU_OPT_FORMAT] = { "--format", NULL, 1, BIT(FU_CMD_SIMULATE)
                        | BIT(FU_CMD_EQUILIBRIA) | BIT(FU_CMD_LINEARIZE)
                        | BIT(FU_CMD_GAINS) },
    [FU_OPT_STATS] = { "--stats", NULL, 0, BIT(FU_CMD_SIMULATE) },
    [FU_OPT_MAX_ROWS] = { "--max-rows", NULL, 1, BIT(FU_CMD_SIMULATE) },
    [FU_OPT_PHIDOT] = { "--phidot", NULL, 1, BIT(FU_CMD_EQUILIBRIA) },
    [FU_OPT_ABOUT] = { "--about", NULL, 1,
                       BIT(FU_CMD_LINEARIZE) | BIT(FU_CMD_GAINS) },
    [FU_OPT_OMEGA1] = { "--omega1", NULL, 1, BIT(FU_CMD_GAINS) },
    [FU_OPT_ZETA1] = { "--zeta1", NULL, 1, BIT(FU_CMD_GAINS) },
    [FU_OPT_OMEGA2] = { "--omega2", NULL, 1, BIT(FU_CMD_GAINS) },
    [FU_OPT_ZETA2] = { "--zeta2", NULL, 1, BIT(FU_CMD_GAINS) },
    [FU_OPT_PERIOD] = { "--period", NULL, 1, BIT(FU_CMD_GAINS) },
    [FU_OPT_CUTOFF] = { "--cutoff", NULL, 1, RECORDING_COMMANDS },
    [FU_OPT_EQ_CUTOFF] = { "--eq-cutoff", NULL, 1, BIT(FU_CMD_IDENTIFY) },
    [FU_OPT_SWING_CUTOFF] = { "--swing-cutoff", NULL, 1,
                              BIT(FU_CMD_IDENTIFY) },
    [FU_OPT_SWING_EQ_CUTOFF] = { "--swing-eq-cutoff", NULL, 1,
                                 BIT(FU_CMD_IDENTIFY) },
    [FU_OPT_TRIM_START] = { "--trim-start", NULL, 1, RECORDING_COMMANDS },
    [FU_OPT_TRIM_END] = { "--trim-end", NULL, 1, RECORDING_COMMANDS },
    [FU_OPT_WEIGHT_THETA] = { "--weight-theta", NULL, 1,
                              BIT(FU_CMD_IDENTIFY) },
    [FU_OPT_MIN_SPEED] = { "--min-speed", NULL, 1, BIT(FU_CMD_IDENTIFY) },
    [FU_OPT_HORIZON] = { "--horizon", NULL, 1, BIT(FU_CMD_REPLAY), 1 },
    [FU_OPT_DELAY] = { "--delay", NULL, 1, RECORDING_COMMANDS },
    [FU_OPT_RATE] = { "--rate", NULL, 1, BIT(FU_CMD_IDENTIFY) },
    [FU_OPT_FIX] = { "--fix", NULL, 1, BIT(FU_CMD_IDENTIFY), 1 },
    [FU_OPT_FIT] = { "--fit", NULL, 1, BIT(FU_CMD_IDENTIFY) },
    [FU_OPT_MOTOR] = { "--motor", NULL, 1, BIT(FU_CMD_IDENTIFY), 1 },
    [FU_OPT_SCENARIO] = { "--scenario", NULL, 1, BIT(FU_CMD_IDENTIFY), 1 },
    [FU_OPT_THETA_ZERO] = { "--theta-zero", NULL, 1, BIT(FU_CMD_IDENTIFY) },
    [FU_OPT_INPUT] = { "--input", NULL, 1, BIT(FU_CMD_IDENTIFY) },
    [FU_OPT_PENDULUM_ONLY] = { "--pendulum-only", NULL, 0,
                               BIT(FU_CMD_IDENTIFY) },
    [FU_OPT_REFINE] = { "--refine", NULL, 0, BIT(FU_CMD_IDENTIFY) },
    [FU_OPT_REFINE_ITER] = { "--refine-iterations", NULL, 1,
                             BIT(FU_CMD_IDENTIFY) },
    [FU_OPT_DEGREES] = { "--degrees", NULL, 0, BIT(FU_CMD_IDENTIFY) },
    [FU_OPT_THETA_OFFSET] = { "--theta-offset", NULL, 1,
                              BIT(FU_CMD_REPLAY) },
};

const char *fu_cli_command_name(fu_cli_command cmd)
{
    return command_names[cmd];
}

const char *fu_cli_option_name(fu_cli_option opt)
{
    return options[opt].name;
}

/* "furuta-sim" or "furuta-sim COMMAND" */
static void put_program(FILE *f, fu_cli_command cmd)
{
    fputs("furuta-sim", f);
    if (cmd != FU_CMD_SIMULATE)
        fprintf(f, " %s", command_names[cmd]);
}

static void put_escaped(FILE *f, const char *s)
{
    for (const unsigned char *c = (const unsigned char *)s; *c; c++) {
        if (*c < 0x20 || *c == 0x7f)
            fprintf(f, "\\x%02x", *c);
        else
            fputc(*c, f);
    }
}

static void verror(fu_cli_command cmd, const char *fmt, va_list ap)
{
    char msg[FU_ERROR_MAX];
    vsnprintf(msg, sizeof msg, fmt, ap);
    put_program(stderr, cmd);
    fputs(": ", stderr);
    put_escaped(stderr, msg);
    fputc('\n', stderr);
}

void fu_cli_error(fu_cli_command cmd, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    verror(cmd, fmt, ap);
    va_end(ap);
}

int fu_cli_usage_error(fu_cli_command cmd, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    verror(cmd, fmt, ap);
    va_end(ap);
    fputs("Try '", stderr);
    put_program(stderr, cmd);
    fputs(" --help'.\n", stderr);
    return FU_EXIT_USAGE;
}

void fu_cli_args_init(fu_cli_args *a, fu_cli_command cmd, int argc,
                      char **argv, int first)
{
    memset(a, 0, sizeof *a);
    a->cmd = cmd;
    a->argc = argc;
    a->argv = argv;
    a->next = first;
}

static int find_option(const char *s)
{
    for (int k = 0; k < FU_OPT_COUNT; k++)
        if (strcmp(s, options[k].name) == 0
            || (options[k].alias && strcmp(s, options[k].alias) == 0))
            return k;
    return -1;
}

int fu_cli_next(fu_cli_args *a, fu_cli_option *opt, const char **value)
{
    if (a->next >= a->argc)
        return 0;
    const char *s = a->argv[a->next++];
    *value = NULL;
    if (s[0] != '-' || s[1] == '\0') {
        *opt = FU_OPT_OPERAND;
        *value = s;
        return -1;
    }
    const int k = find_option(s);
    if (k < 0)
        return fu_cli_usage_error(a->cmd, "unknown option '%s'", s);
    if (!(options[k].commands & BIT(a->cmd)))
        return fu_cli_usage_error(a->cmd, "option '%s' does not go with %s",
                                  s, a->cmd == FU_CMD_SIMULATE
                                  ? "a simulation" : command_names[a->cmd]);
    if (a->given[k]++ && !options[k].repeats)
        return fu_cli_usage_error(a->cmd, "option '%s' given twice", s);
    if (options[k].takes_value) {
        if (a->next >= a->argc)
            return fu_cli_usage_error(a->cmd, "option '%s' needs an "
                                      "argument", s);
        *value = a->argv[a->next++];
    }
    *opt = (fu_cli_option)k;
    return -1;
}

int fu_cli_scan(fu_cli_command cmd, int argc, char **argv, int first,
                fu_cli_take take, void *user)
{
    fu_cli_args a;
    fu_cli_args_init(&a, cmd, argc, argv, first);
    fu_cli_option opt;
    const char *v;
    int rc;
    while ((rc = fu_cli_next(&a, &opt, &v)) < 0)
        if ((rc = take(user, opt, v)) >= 0)
            return rc;
    return rc > 0 ? rc : -1;
}

int fu_cli_scenario_operand(fu_cli_command cmd, const char **scenario,
                            const char *value)
{
    if (*scenario != NULL)
        return fu_cli_usage_error(cmd, "more than one scenario given ('%s')",
                                  value);
    *scenario = value;
    return -1;
}

int fu_cli_unhandled(fu_cli_command cmd, fu_cli_option opt)
{
    return fu_cli_usage_error(cmd, "option '%s' is not handled",
                              options[opt].name);
}

int fu_cli_number(fu_cli_command cmd, fu_cli_option opt, int positive,
                  const char *value, double *out)
{
    double x;
    const char *name = options[opt].name;
    const char *why = fu_ini_parse_real(value, &x);
    if (why != NULL)
        return fu_cli_usage_error(cmd, "%s '%s': %s", name, value, why);
    if ((positive == 1 && !(x > 0.0)) || (positive == 2 && !(x >= 0.0)))
        return fu_cli_usage_error(cmd, "%s needs a number %s, not '%s'",
                                  name, positive == 1 ? "> 0" : ">= 0",
                                  value);
    *out = x;
    return -1;
}

int fu_cli_choice(fu_cli_command cmd, fu_cli_option opt, const char *value,
                  const char *const *names, int n, int *out)
{
    for (int k = 0; k < n; k++) {
        if (strcmp(value, names[k]) == 0) {
            *out = k;
            return -1;
        }
    }
    char list[256] = "";
    for (int k = 0; k < n; k++) {
        const size_t len = strlen(list);
        snprintf(list + len, sizeof list - len, "%s%s",
                 k == 0 ? "" : k == n - 1 ? " or " : ", ", names[k]);
    }
    return fu_cli_usage_error(cmd, "%s must be %s, not '%s'",
                              options[opt].name, list, value);
}

int fu_cli_help(const char *text)
{
    fputs(text, stdout);
    return fu_cli_finish_stdout(FU_EXIT_OK);
}

static int stdout_errno;

void fu_cli_stdout_failed(int errnum)
{
    if (stdout_errno == 0)
        stdout_errno = errnum;
}

const char *fu_cli_stdout_reason(int errnum)
{
    const int e = stdout_errno ? stdout_errno : errnum;
    return e ? strerror(e) : "write error";
}

int fu_cli_finish_stdout(int status)
{
    errno = 0;
    const int flushed = fflush(stdout) == 0;
    if (flushed && !ferror(stdout))
        return status;
    fu_cli_stdout_failed(flushed ? 0 : errno);
    fu_cli_error(FU_CMD_SIMULATE, "writing standard output: %s",
                 fu_cli_stdout_reason(0));
    if (status == FU_EXIT_OK || status == FU_EXIT_SOLVER
        || status == FU_EXIT_INTERRUPTED)
        return FU_EXIT_OUTPUT;
    return status;
}

int fu_cli_report(const fu_error *err)
{
    put_escaped(stderr, err->msg);
    fputc('\n', stderr);
    return fu_error_exit_status(err);
}

int fu_cli_override(fu_cli_option opt, const char *value, const char **sets,
                    int *nsets)
{
    const int has_eq = strchr(value, '=') != NULL;
    if (opt == FU_OPT_SET ? has_eq : !has_eq) {
        sets[(*nsets)++] = value;
        return -1;
    }
    fu_error err;
    fu_error_clear(&err);
    char q[FU_INI_QUOTE_MAX];
    if (opt == FU_OPT_SET)
        fu_error_set(&err, "--set %s: expected SECTION.KEY=VALUE (no '=')",
                     fu_ini_quote(value, q));
    else
        fu_error_set(&err, "--unset %s: expected SECTION.KEY (a key is "
                     "removed, it takes no '=VALUE')", fu_ini_quote(value, q));
    return fu_cli_report(&err);
}

int fu_cli_load(const char *path, const char *const *sets, int nsets,
                fu_scenario *sc)
{
    static char outbuf[1 << 16];
    setvbuf(stdout, outbuf, _IOFBF, sizeof outbuf);
    fu_error err;
    fu_error_clear(&err);
    fu_cli_input in;
    int rc = fu_cli_open_input(path, &in, &err);
    if (rc == 0) {
        rc = fu_scenario_load_stream(in.fp, in.name, sets, nsets, sc, &err);
        fu_cli_close_input(&in);
    } else {
        memset(sc, 0, sizeof *sc);
    }
    return rc == 0 ? 0 : fu_cli_report(&err);
}
