/* The identify subcommand of furuta-sim (README, "Identification"): fits
 * the model of eqs. (44)-(46) to a measured trajectory and prints the
 * [model] and [friction] sections of a scenario that reproduces it. */
#ifndef FURUTA_CLI_IDENT_H
#define FURUTA_CLI_IDENT_H

/* Runs `identify` with the options argv[1..argc-1] (argv[0] is
 * "identify"). Returns the exit status: 0 success (warnings, if any, on
 * stderr and as comments in the output), 1 out of memory, 2 bad command
 * line or DATA file (a message on stderr, nothing on stdout), 3 the data do
 * not determine the parameters (why on stderr, nothing on stdout), 4
 * writing stdout failed. */
int fu_cli_ident(int argc, char **argv);

#endif
