/* The analysis subcommands of furuta-sim: equilibria, linearize, gains
 * (README, "Analysis"). They print machine-readable results on stdout;
 * messages go to stderr. */
#ifndef FURUTA_CLI_ANALYSIS_H
#define FURUTA_CLI_ANALYSIS_H

/* Runs the subcommand argv[0] ("equilibria", "linearize" or "gains") with
 * the options argv[1..argc-1]. Returns the exit status: 0 success, 1 out of
 * memory, 2 bad command line or scenario (a message on stderr, nothing on
 * stdout), 4 writing stdout failed. */
int fu_cli_analysis(int argc, char **argv);

#endif
