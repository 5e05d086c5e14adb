/* The files of the command line: "path or -" for every input and output,
 * and outputs written under a temporary name and renamed into place only
 * when the run succeeded, so that a failed run never leaves a truncated
 * file that looks complete. Errors go into an fu_error (code
 * FU_ERR_OUTPUT, FU_ERR_INPUT or FU_ERR_NOMEM); nothing here prints. */
#ifndef FURUTA_CLI_OUTPUT_H
#define FURUTA_CLI_OUTPUT_H

#include <stdio.h>

#include "furuta/error.h"

/* An input opened by fu_cli_open_input. */
typedef struct fu_cli_input {
    FILE *fp;
    const char *name;    /* for messages: the path, or "<stdin>" */
} fu_cli_input;

/* Opens path for reading; "-" is standard input. Returns 0, or -1 with
 * "PATH: cannot open: REASON" in err. */
int fu_cli_open_input(const char *path, fu_cli_input *in, fu_error *err);

/* Closes what fu_cli_open_input opened (not stdin). */
void fu_cli_close_input(fu_cli_input *in);

/* An output opened by fu_cli_open_output. */
typedef struct fu_cli_output {
    const char *path;    /* NULL for standard output */
    const char *name;    /* for messages: the path, or "standard output" */
    char *tmp;           /* the temporary name, or NULL (stdout, a device) */
    FILE *fp;
} fu_cli_output;

/* Opens path for writing: NULL or "-" is standard output; a regular file
 * (or a new one) is written as PATH.tmp.XXXXXX; a device or FIFO is
 * opened as it is. Returns 0, or -1 with the reason in err (code
 * FU_ERR_OUTPUT, or FU_ERR_NOMEM). */
int fu_cli_open_output(fu_cli_output *o, const char *path, fu_error *err);

/* Refuses, with the reason in err (FU_ERR_OUTPUT), an output whose
 * beginning cannot be rewritten at the end (the .npy header holds the row
 * count): a pipe, a stream opened for appending (>>), or a standard output
 * that does not start at the beginning of its file. Returns 0 or -1. */
int fu_cli_output_rewindable(const fu_cli_output *o, fu_error *err);

/* What becomes of an output when the run ends. */
typedef enum fu_cli_outcome {
    FU_CLI_KEEP,      /* success: the file takes its name */
    FU_CLI_PARTIAL,   /* the run stopped early: kept as PATH.partial */
    FU_CLI_DROP       /* nothing worth keeping: removed */
} fu_cli_outcome;

/* Closes; renames into place (PATH or PATH.partial) or removes, as `what`
 * says. Standard output is left open (fu_cli_finish_stdout ends it).
 * Returns 0 when the file is where `what` wants it, else -1 with the reason
 * in err (only when what is not FU_CLI_DROP). */
int fu_cli_close_output(fu_cli_output *o, fu_cli_outcome what,
                        fu_error *err);

#endif
