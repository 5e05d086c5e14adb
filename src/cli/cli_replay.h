/* The replay subcommand of furuta-sim: a scenario's model against
 * recordings of the rig (furuta/replay.h). */
#ifndef FURUTA_CLI_REPLAY_H
#define FURUTA_CLI_REPLAY_H

/* Runs `replay` with the options argv[1..argc-1] (argv[0] is "replay").
 * Returns the exit status: 0 success, 1 out of memory, 2 bad command line,
 * scenario or DATA (nothing on stdout), 3 a simulation failed, 4 an output
 * could not be written. */
int fu_cli_replay(int argc, char **argv);

#endif
