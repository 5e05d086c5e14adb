/* The command-line toolkit every furuta-sim command uses (main.c,
 * cli_analysis.c, cli_ident.c, cli_replay.c): the commands and their
 * options in one table, one argument scan (fu_cli_scan, with a callback
 * per command), one usage-error printer, strict number
 * options, messages with the user's text made safe for a terminal, and the
 * end of standard output. Part of the executable, not the library: it
 * prints. The exit statuses are furuta/error.h's. */
#ifndef FURUTA_CLI_UTIL_H
#define FURUTA_CLI_UTIL_H

#include "furuta/error.h"

/* The commands: simulating (no command word) and the subcommands. */
typedef enum fu_cli_command {
    FU_CMD_SIMULATE,
    FU_CMD_DESCRIBE,
    FU_CMD_EQUILIBRIA,
    FU_CMD_LINEARIZE,
    FU_CMD_GAINS,
    FU_CMD_IDENTIFY,
    FU_CMD_REPLAY,
    FU_CMD_COUNT
} fu_cli_command;

/* Every option of every command; fu_cli_next reports them by these. */
typedef enum fu_cli_option {
    FU_OPT_HELP, FU_OPT_VERSION, FU_OPT_SET, FU_OPT_UNSET, FU_OPT_OUTPUT,
    FU_OPT_EVENTS,
    FU_OPT_FORMAT, FU_OPT_STATS, FU_OPT_MAX_ROWS,
    FU_OPT_PHIDOT, FU_OPT_ABOUT, FU_OPT_OMEGA1, FU_OPT_ZETA1, FU_OPT_OMEGA2,
    FU_OPT_ZETA2, FU_OPT_PERIOD,
    FU_OPT_CUTOFF, FU_OPT_EQ_CUTOFF, FU_OPT_SWING_CUTOFF,
    FU_OPT_SWING_EQ_CUTOFF, FU_OPT_TRIM_START, FU_OPT_TRIM_END,
    FU_OPT_WEIGHT_THETA, FU_OPT_MIN_SPEED,
    FU_OPT_HORIZON, FU_OPT_DELAY, FU_OPT_THETA_OFFSET,
    FU_OPT_RATE, FU_OPT_FIX, FU_OPT_FIT, FU_OPT_MOTOR, FU_OPT_SCENARIO,
    FU_OPT_THETA_ZERO, FU_OPT_INPUT, FU_OPT_PENDULUM_ONLY, FU_OPT_REFINE,
    FU_OPT_REFINE_ITER, FU_OPT_DEGREES,
    FU_OPT_COUNT,
    FU_OPT_OPERAND = FU_OPT_COUNT   /* not an option: a file operand */
} fu_cli_option;

/* "describe", "gains", ...; "" for FU_CMD_SIMULATE. */
const char *fu_cli_command_name(fu_cli_command cmd);

/* The option's name as the user types it ("--set", "-o"). */
const char *fu_cli_option_name(fu_cli_option opt);

/* The argument scanner's state: one per command line. */
typedef struct fu_cli_args {
    fu_cli_command cmd;
    int argc;
    char **argv;
    int next;                     /* index of the next argument */
    int given[FU_OPT_COUNT];      /* times each option was given */
} fu_cli_args;

/* Starts scanning argv[first..argc-1] for command cmd. */
void fu_cli_args_init(fu_cli_args *a, fu_cli_command cmd, int argc,
                      char **argv, int first);

/* The next argument: sets *opt (an option of cmd, or FU_OPT_OPERAND for an
 * operand, "-" included) and *value (the option's argument, or the
 * operand; NULL for an option without one) and returns -1; returns 0 when
 * the arguments are exhausted. Misuse (an unknown option, an option of
 * another command: "does not go with", a missing argument, an option given
 * twice other than those that may repeat: --set, --unset, --horizon, and identify's
 * --fix, --motor, --scenario, which check their repeats themselves) is
 * reported as fu_cli_usage_error does and its
 * exit status returned. */
int fu_cli_next(fu_cli_args *a, fu_cli_option *opt, const char **value);

/* Takes one option or operand from fu_cli_scan (as fu_cli_next reports
 * it); returns -1 to go on, else the exit status to end with. */
typedef int (*fu_cli_take)(void *user, fu_cli_option opt, const char *value);

/* Scans argv[first..argc-1] for command cmd with fu_cli_next, handing each
 * option and operand in turn to take(user, ...). Returns -1 when every
 * argument was taken, else the exit status of the misuse fu_cli_next
 * reported or the one take returned. */
int fu_cli_scan(fu_cli_command cmd, int argc, char **argv, int first,
                fu_cli_take take, void *user);

/* For a take callback: the scenario operand into *scenario, -1; or, when
 * one was given already, the usage error "more than one scenario given". */
int fu_cli_scenario_operand(fu_cli_command cmd, const char **scenario,
                            const char *value);

/* For a take callback's default: an option fu_cli_next accepts for cmd
 * that the command does not handle (a bug, reported as misuse). */
int fu_cli_unhandled(fu_cli_command cmd, fu_cli_option opt);

/* "furuta-sim[ COMMAND]: message" and "Try 'furuta-sim[ COMMAND] --help'."
 * on stderr, the message as fu_cli_error writes it. Returns
 * FU_EXIT_USAGE. */
int fu_cli_usage_error(fu_cli_command cmd, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* "furuta-sim[ COMMAND]: message" on stderr; the message's control
 * characters (it quotes the user's arguments and file names) are written
 * as \xNN, so that they cannot move the terminal's cursor. */
void fu_cli_error(fu_cli_command cmd, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* The value of number option opt: strict decimal (fu_ini_parse_real: no
 * hex, nan, inf, overflow or empty value), and > 0 (positive == 1), >= 0
 * (2) or any finite value (0). Sets *out and returns -1 to go on, or
 * reports the misuse and returns FU_EXIT_USAGE. */
int fu_cli_number(fu_cli_command cmd, fu_cli_option opt, int positive,
                  const char *value, double *out);

/* A name option's value: the index of value in names[0..n-1] into *out,
 * returning -1; or the usage error "OPTION must be A or B, not 'value'". */
int fu_cli_choice(fu_cli_command cmd, fu_cli_option opt, const char *value,
                  const char *const *names, int n, int *out);

/* Prints text (a --help) on stdout and ends it as fu_cli_finish_stdout. */
int fu_cli_help(const char *text);

/* Flushes stdout. When that or an earlier write to it failed, says
 * "furuta-sim: writing standard output: REASON" (strerror of the first
 * failure's errno) and returns FU_EXIT_OUTPUT if status is one whose output
 * matters (success, solver failure, interrupted); else returns status. */
int fu_cli_finish_stdout(int status);

/* Notes errno of a failed write to stdout, for fu_cli_finish_stdout (the
 * first one counts). */
void fu_cli_stdout_failed(int errnum);

/* Why writing to stdout failed: strerror of the errno noted, or of errnum
 * when none was. */
const char *fu_cli_stdout_reason(int errnum);

/* The message of err on stderr (escaped as fu_cli_error does, no prefix:
 * the library's messages start with FILE:LINE) and its exit status. */
int fu_cli_report(const fu_error *err);

/* For a take callback: --set SECTION.KEY=VALUE or --unset SECTION.KEY
 * (opt) appended to sets[*nsets] as fu_scenario_load takes them (an
 * override without '=' removes its key), returning -1; or, for a --set
 * without '=' or an --unset with one, the loader's kind of message
 * ("--set ARG: expected SECTION.KEY=VALUE (no '=')") and FU_EXIT_USAGE.
 * The rest (section, key, value) the loader checks. */
int fu_cli_override(fu_cli_option opt, const char *value, const char **sets,
                    int *nsets);

struct fu_scenario;

/* Gives stdout a 64 KiB buffer (output is written in large blocks, and a
 * command that fails early has written nothing), then loads the scenario
 * at path ("-": standard input) with its --set overrides. Returns 0, or
 * prints the loader's "FILE:LINE: message" on stderr and returns its exit
 * status (*sc then holds nothing to free). */
int fu_cli_load(const char *path, const char *const *sets, int nsets,
                struct fu_scenario *sc);

#endif
