/* Error records: how every fallible library function reports failure, and
 * the exit statuses of furuta-sim that they map to.
 *
 * A function that can fail returns a status and fills an fu_error: a
 * message and a code saying what kind of failure it was. The first error
 * wins: once set, later calls leave the record unchanged, so the message
 * the user sees names the root cause. Nothing in the library prints; main()
 * prints err->msg and exits with fu_error_exit_status(err). */
#ifndef FURUTA_ERROR_H
#define FURUTA_ERROR_H

#include <stdarg.h>

/* room for a PATH_MAX file name and a message */
#define FU_ERROR_MAX 6144

/* What kind of failure an error record holds. */
typedef enum fu_error_code {
    FU_ERR_NONE = 0,        /* no error recorded */
    FU_ERR_INPUT,           /* bad command line, scenario or data file: the
                             * code of fu_error_set and fu_error_at */
    FU_ERR_NOMEM,           /* out of memory */
    FU_ERR_SOLVER,          /* the integration or a numerical iteration
                             * failed on valid input */
    FU_ERR_NOT_IDENTIFIED,  /* identify: the data do not determine the
                             * parameters */
    FU_ERR_OUTPUT,          /* creating or writing an output failed */
    FU_ERR_INTERRUPTED      /* stopped by a signal */
} fu_error_code;

/* The exit statuses of every furuta-sim command (furuta-sim(1) and README,
 * "Exit status"). */
enum {
    FU_EXIT_OK = 0,
    FU_EXIT_INTERNAL = 1,     /* out of memory */
    FU_EXIT_USAGE = 2,        /* bad command line, scenario or data */
    FU_EXIT_SOLVER = 3,       /* solver failure; identify: not identified */
    FU_EXIT_OUTPUT = 4,       /* an output could not be created or written */
    FU_EXIT_INTERRUPTED = 5   /* SIGINT or SIGTERM */
};

typedef struct fu_error {
    int set;                 /* 0 until the first error is recorded */
    fu_error_code code;      /* FU_ERR_NONE until then */
    char msg[FU_ERROR_MAX];  /* "FILE:LINE: message" or "message" */
} fu_error;

/* Clears the record. */
void fu_error_clear(fu_error *err);

/* Records "message" (printf format) with code FU_ERR_INPUT unless an error
 * is already recorded. err may be NULL (the message is dropped). Always
 * returns -1, so callers can write `return fu_error_set(err, ...);`. */
int fu_error_set(fu_error *err, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Records "FILE:LINE: message"; with line <= 0 records "FILE: message".
 * Code FU_ERR_INPUT; same first-error-wins rule and return value as
 * fu_error_set. */
int fu_error_at(fu_error *err, const char *file, int line, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* As fu_error_set, with the given code. */
int fu_error_code_set(fu_error *err, fu_error_code code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* As fu_error_at, with the given code. */
int fu_error_code_at(fu_error *err, fu_error_code code, const char *file,
                     int line, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

/* Gives the recorded error the code `code` (a caller that knows what kind of
 * failure a callee's message describes); does nothing when err is NULL or
 * holds no error. */
void fu_error_set_code(fu_error *err, fu_error_code code);

/* The exit status for the error recorded in err: FU_EXIT_OK when none,
 * else by its code (the one place that maps codes to statuses). */
int fu_error_exit_status(const fu_error *err);

#endif
