/* The line-oriented CSV reader under the table input (table.c) and
 * identify's recordings (ident_read.c), private to the library: the
 * lines, a UTF-8 byte order mark, `#` comments and blank lines, fields,
 * strict numbers and strictly increasing time, each in one place. Every
 * error goes into the caller's fu_error as "name:LINE: message". */
#ifndef FU_CSVREAD_H
#define FU_CSVREAD_H

#include <stdio.h>

#include "furuta/error.h"

typedef struct fu_csvread {
    FILE *in;
    const char *name;   /* the input's name in messages */
    fu_error *err;
    int line;           /* the line last read; 0 before the first */
    char *buf;
    size_t cap;
} fu_csvread;

/* Starts reading in; nothing to free until the first fu_csvread_next. */
void fu_csvread_init(fu_csvread *r, FILE *in, const char *name,
                     fu_error *err);

/* Frees the line buffer; r can be initialised again. */
void fu_csvread_free(fu_csvread *r);

/* Opens path for fu_csvread_init: NULL with "path: cannot open: why" in
 * err when it cannot. */
FILE *fu_csvread_open(const char *path, fu_error *err);

/* The next line that is neither blank nor a comment (first non-blank
 * character '#'), trimmed, in *s (valid until the next call, writable);
 * a byte order mark on the first line is skipped. Returns 1 for a line,
 * 0 at the end, -1 on an error (a read error, a NUL byte, an over-long
 * line, CR-only line ends: see fu_ini_read_line). */
int fu_csvread_next(fu_csvread *r, char **s);

/* Splits s at its commas, in place, into fields[0..] (each trimmed);
 * returns the count, or -1 when there are more than max. */
int fu_csvread_split(char *s, char **fields, int max);

/* The field text, named name in messages, as a strict number (the
 * scenario syntax, fu_ini_parse_real) into *out: 0, or -1 with
 * "name: why" (empty field) or "name = 'text': why" at the current line. */
int fu_csvread_number(fu_csvread *r, const char *name, const char *text,
                      double *out);

/* Time stamps increase strictly: 0 when t > prev, else -1 with the error
 * at the current line quoting text (t's field). */
int fu_csvread_after(fu_csvread *r, const char *text, double t, double prev);

/* "out of memory" (code FU_ERR_NOMEM) at the current line; returns -1. */
int fu_csvread_nomem(fu_csvread *r);

#endif
