/* Error records: how every fallible library function reports failure.
 *
 * A function that can fail returns a status and fills an fu_error. The first
 * error wins: once set, later calls leave the record unchanged, so the message
 * the user sees names the root cause. Nothing in the library prints; main()
 * prints err->msg and chooses the exit status. */
#ifndef FURUTA_ERROR_H
#define FURUTA_ERROR_H

#include <stdarg.h>

/* room for a PATH_MAX file name and a message */
#define FU_ERROR_MAX 6144

typedef struct fu_error {
    int set;                 /* 0 until the first error is recorded */
    char msg[FU_ERROR_MAX];  /* "FILE:LINE: message" or "message" */
} fu_error;

/* Clears the record. */
void fu_error_clear(fu_error *err);

/* Records "message" (printf format) unless an error is already recorded.
 * err may be NULL (the message is dropped). Always returns -1, so callers can
 * write `return fu_error_set(err, ...);`. */
int fu_error_set(fu_error *err, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Records "FILE:LINE: message"; with line <= 0 records "FILE: message".
 * Same first-error-wins rule and return value as fu_error_set. */
int fu_error_at(fu_error *err, const char *file, int line, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

#endif
