/* The INI line lexer under the scenario loader, and the strict number syntax
 * shared by scenario values and table files.
 *
 * The lexer knows nothing of which sections and keys exist: like inih, it
 * hands each section header and each `key = value` line, with its line
 * number, to a callback that gives them meaning. */
#ifndef FURUTA_INI_H
#define FURUTA_INI_H

#include <stdio.h>
#include "furuta/error.h"

/* Called for each `[section]` header with key == value == NULL, and for each
 * `key = value` line with the name of the section it is under. Strings are
 * trimmed and valid only during the call. Returns 0 to go on, or -1 (after
 * filling its own error record) to stop the parse. */
typedef int (*fu_ini_handler)(void *user, const char *section,
                              const char *key, const char *value, int line);

/* Reads `in` to its end line by line, `name` naming it in messages.
 * Syntax: blank lines; comments whose first non-blank character is '#' or
 * ';'; `[section]`; `key = value`, where a '#' or ';' preceded by blanks
 * starts a trailing comment. Tabs, CRLF line ends, a missing final newline
 * and a UTF-8 byte order mark are accepted. Returns 0; or -1 when the
 * handler stopped (err untouched here) or on a syntax or read error, which
 * is recorded in err as "name:LINE: message" ("name: message" for a read
 * error). */
int fu_ini_parse(FILE *in, const char *name, fu_ini_handler handler,
                 void *user, fu_error *err);

/* Strips blanks (space, tab, CR, LF, FF, VT) from both ends of s in place;
 * returns the first non-blank character (s itself when there is none). */
char *fu_ini_trim(char *s);

/* Parses the whole of s as a plain decimal floating-point number
 * (`-0.5`, `1e-3`, `.5`; no hex, inf, nan, blanks or trailing characters)
 * that is finite as a double. Returns NULL and sets *out, or returns a
 * static reason and leaves *out alone. */
const char *fu_ini_parse_real(const char *s, double *out);

/* Parses the whole of s as a decimal integer that fits a long (`1.5`,
 * `1e3`, `0x10` are errors). Returns NULL or a static reason, as above. */
const char *fu_ini_parse_long(const char *s, long *out);

#endif
