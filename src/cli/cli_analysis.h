/* The analysis subcommands of furuta-sim: equilibria, linearize, gains
 * (README, "Analysis"). They print machine-readable results on stdout;
 * messages go to stderr. */
#ifndef FURUTA_CLI_ANALYSIS_H
#define FURUTA_CLI_ANALYSIS_H

#include "cli_util.h"

/* Runs the subcommand cmd (FU_CMD_EQUILIBRIA, _LINEARIZE or _GAINS) with
 * the options argv[1..argc-1] (argv[0] is its name). Returns the exit
 * status: 0 success, 1 out of memory, 2 bad command line or scenario (a
 * message on stderr, nothing on stdout), 3 a numerical iteration did not
 * converge, 4 writing stdout failed. */
int fu_cli_analysis(fu_cli_command cmd, int argc, char **argv);

#endif
