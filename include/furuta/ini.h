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

/* The longest line the readers accept: longer ones (an endless stream such
 * as /dev/zero) are an error rather than a buffer that grows until memory
 * runs out. */
#define FU_INI_MAX_LINE (64 * 1024 * 1024)

/* Reads the next line of `in` into *buf (grown as needed; free it after
 * the last call), its line end kept. Returns 1 for a line, 0 at the end of
 * the input, -1 on an error recorded in err as "name:LINE: message" (or
 * "name: message" for a read error): a NUL byte, a line longer than
 * FU_INI_MAX_LINE, a carriage return inside a line (CR-only line ends). */
int fu_ini_read_line(FILE *in, char **buf, size_t *cap, const char *name,
                     int line, fu_error *err);

/* Quoting input text in a message: at most FU_INI_QUOTE_BYTES bytes of s
 * ("..." after a cut), control characters escaped (\r, \t, \xNN), so
 * that neither a 1 MiB value hides the reason nor an escape sequence
 * reaches the terminal. out must hold FU_INI_QUOTE_MAX bytes; returns out. */
#define FU_INI_QUOTE_BYTES 60
#define FU_INI_QUOTE_MAX (4 * FU_INI_QUOTE_BYTES + 4)
const char *fu_ini_quote(const char *s, char *out);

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
