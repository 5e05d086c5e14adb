/* The INI line lexer and the strict number syntax (see furuta/ini.h). */
#include "furuta/ini.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

typedef struct lexer {
    const char *name;        /* the input's name in messages */
    fu_ini_handler handler;
    void *user;
    fu_error *err;
    char *section;           /* current section (owned), NULL before any */
    int line;
} lexer;

static int is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f'
           || c == '\v';
}

char *fu_ini_trim(char *s)
{
    while (is_blank(*s))
        s++;
    char *end = s + strlen(s);
    while (end > s && is_blank(end[-1]))
        *--end = '\0';
    return s;
}

static int is_comment_char(char c)
{
    return c == '#' || c == ';';
}

/* A '#' or ';' starts a trailing comment only after a blank, so that a
 * value such as `data#2.csv` keeps its '#' (inih's inline-comment rule). */
static void cut_trailing_comment(char *s)
{
    for (char *p = s; *p; p++) {
        if (is_comment_char(*p) && p > s && is_blank(p[-1])) {
            *p = '\0';
            return;
        }
    }
}

/* s starts at '['. */
static int lex_section(lexer *lx, char *s)
{
    char *close = strchr(s, ']');
    if (close == NULL)
        return fu_error_at(lx->err, lx->name, lx->line,
                           "section header without closing ']'");
    *close = '\0';
    const char *rest = fu_ini_trim(close + 1);
    if (*rest != '\0' && !is_comment_char(*rest))
        return fu_error_at(lx->err, lx->name, lx->line,
                           "unexpected text '%s' after section header", rest);
    const char *name = fu_ini_trim(s + 1);
    if (*name == '\0')
        return fu_error_at(lx->err, lx->name, lx->line, "empty section name");
    char *copy = malloc(strlen(name) + 1);
    if (copy == NULL)
        return fu_error_at(lx->err, lx->name, lx->line, "out of memory");
    strcpy(copy, name);
    free(lx->section);
    lx->section = copy;
    return lx->handler(lx->user, lx->section, NULL, NULL, lx->line);
}

static int lex_pair(lexer *lx, char *s)
{
    char *eq = strchr(s, '=');
    if (eq == NULL)
        return fu_error_at(lx->err, lx->name, lx->line,
                           "expected 'key = value', '[section]' or a comment, "
                           "got '%s'", s);
    *eq = '\0';
    const char *key = fu_ini_trim(s);
    char *value = eq + 1;
    cut_trailing_comment(value);
    value = fu_ini_trim(value);
    if (*key == '\0')
        return fu_error_at(lx->err, lx->name, lx->line,
                           "missing key before '='");
    if (lx->section == NULL)
        return fu_error_at(lx->err, lx->name, lx->line,
                           "key '%s' outside any section (a [section] header "
                           "must come first)", key);
    return lx->handler(lx->user, lx->section, key, value, lx->line);
}

static int lex_line(lexer *lx, char *s)
{
    s = fu_ini_trim(s);
    if (*s == '\0' || is_comment_char(*s))
        return 0;
    if (*s == '[')
        return lex_section(lx, s);
    return lex_pair(lx, s);
}

static void skip_utf8_bom(char **s)
{
    if (strncmp(*s, "\xEF\xBB\xBF", 3) == 0)
        *s += 3;
}

int fu_ini_parse(FILE *in, const char *name, fu_ini_handler handler,
                 void *user, fu_error *err)
{
    lexer lx = { name, handler, user, err, NULL, 0 };
    char *buf = NULL;
    size_t cap = 0;
    int rc = 0;

    for (;;) {
        errno = 0;
        const ssize_t len = getline(&buf, &cap, in);
        if (len < 0)
            break;
        lx.line++;
        char *s = buf;
        if (strlen(s) != (size_t)len) {
            rc = fu_error_at(err, name, lx.line,
                             "NUL byte in line (not a text file?)");
            goto cleanup;
        }
        if (lx.line == 1)
            skip_utf8_bom(&s);
        if (lex_line(&lx, s) != 0) {
            rc = -1;
            goto cleanup;
        }
    }
    if (ferror(in) || errno == ENOMEM)
        rc = fu_error_at(err, name, 0, "cannot read: %s",
                         strerror(errno ? errno : EIO));

cleanup:
    free(lx.section);
    free(buf);
    return rc;
}

/* True when every character of s is in `allowed`. */
static int only_chars(const char *s, const char *allowed)
{
    return s[strspn(s, allowed)] == '\0';
}

const char *fu_ini_parse_real(const char *s, double *out)
{
    if (*s == '\0')
        return "empty value, expected a number";
    /* strtod also takes hex, inf and nan, which a scenario must not. */
    if (!only_chars(s, "0123456789.eE+-"))
        return "expected a plain decimal number";
    errno = 0;
    char *end;
    const double x = strtod(s, &end);
    if (end == s || *end != '\0')
        return "expected a plain decimal number";
    if (errno == ERANGE || !isfinite(x))
        return "out of the range of a double";
    *out = x;
    return NULL;
}

const char *fu_ini_parse_long(const char *s, long *out)
{
    if (*s == '\0')
        return "empty value, expected an integer";
    if (!only_chars(s, "0123456789+-"))
        return "expected a decimal integer";
    errno = 0;
    char *end;
    const long x = strtol(s, &end, 10);
    if (end == s || *end != '\0')
        return "expected a decimal integer";
    if (errno == ERANGE)
        return "integer out of range";
    *out = x;
    return NULL;
}
