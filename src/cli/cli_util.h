/* What the subcommands' command lines share (cli_analysis.c, cli_ident.c):
 * the usage-error message and strict number options. Part of the
 * executable, not the library: it prints. */
#ifndef FURUTA_CLI_UTIL_H
#define FURUTA_CLI_UTIL_H

/* The exit statuses of every command (README "Exit status"). */
enum {
    FU_EXIT_OK = 0,
    FU_EXIT_INTERNAL = 1,
    FU_EXIT_USAGE = 2,
    FU_EXIT_SOLVER = 3,      /* identify: the data do not determine p */
    FU_EXIT_OUTPUT = 4
};

/* "furuta-sim COMMAND: message" and "Try 'furuta-sim COMMAND --help'." on
 * stderr; the message's control characters (it quotes the user's
 * arguments) are written as \xNN, so that they cannot move the terminal's
 * cursor. Returns FU_EXIT_USAGE. */
int fu_cli_usage_error(const char *command, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* The value of number option `name`: strict decimal (fu_ini_parse_real),
 * given at most once (*given), and > 0 (positive == 1), >= 0 (2) or any
 * finite value (0). Sets *out and *given and returns -1 to go on, or
 * reports the misuse and returns the exit status. */
int fu_cli_number(const char *command, const char *name, int positive,
                  const char *value, double *out, int *given);

struct fu_scenario;

/* Gives stdout a 64 KiB buffer (output is written in large blocks, and a
 * command that fails early has written nothing), then loads the scenario
 * with its --set overrides. Returns 0, or prints the loader's
 * "FILE:LINE: message" on stderr and returns FU_EXIT_USAGE (*sc then holds
 * nothing to free). */
int fu_cli_load(const char *path, const char *const *sets, int nsets,
                struct fu_scenario *sc);

#endif
