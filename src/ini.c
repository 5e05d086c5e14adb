/* The INI line lexer and the strict number syntax (see furuta/ini.h). */
#include "furuta/ini.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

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

const char *fu_ini_quote(const char *s, char *out)
{
    static const char hex[] = "0123456789abcdef";
    size_t n = 0, i = 0;
    for (; s[i] != '\0' && i < FU_INI_QUOTE_BYTES; i++) {
        const unsigned char c = (unsigned char)s[i];
        if (c == '\r' || c == '\t' || c == '\n') {
            out[n++] = '\\';
            out[n++] = c == '\r' ? 'r' : c == '\t' ? 't' : 'n';
        } else if (c < 0x20 || c == 0x7f) {
            out[n++] = '\\';
            out[n++] = 'x';
            out[n++] = hex[c >> 4];
            out[n++] = hex[c & 15];
        } else {
            out[n++] = (char)c;
        }
    }
    if (s[i] != '\0') {
        /* do not end inside a UTF-8 sequence */
        while (n > 0 && ((unsigned char)out[n - 1] & 0xC0) == 0x80)
            n--;
        if (n > 0 && ((unsigned char)out[n - 1] & 0xC0) == 0xC0)
            n--;
        memcpy(out + n, "...", 3);
        n += 3;
    }
    out[n] = '\0';
    return out;
}

int fu_ini_read_line(FILE *in, char **buf, size_t *cap, const char *name,
                     int line, fu_error *err)
{
    size_t len = 0;
    int c;
    errno = 0;
    while ((c = getc(in)) != EOF) {
        if (c == '\0')
            return fu_error_at(err, name, line,
                               "NUL byte in line (not a text file?)");
        if (len + 2 > *cap) {
            if (*cap >= FU_INI_MAX_LINE)
                return fu_error_at(err, name, line, "line longer than %d "
                                   "MiB", FU_INI_MAX_LINE / (1024 * 1024));
            const size_t grown = *cap ? 2 * *cap : 256;
            char *p = realloc(*buf, grown);
            if (p == NULL)
                return fu_error_code_at(err, FU_ERR_NOMEM, name, line,
                                "out of memory");
            *buf = p;
            *cap = grown;
        }
        (*buf)[len++] = (char)c;
        if (c == '\n')
            break;
        if (len >= 2 && (*buf)[len - 2] == '\r')
            return fu_error_at(err, name, line, "carriage return inside the "
                               "line (CR-only line ends are not supported)");
    }
    if (c == EOF && ferror(in))
        return fu_error_at(err, name, 0, "cannot read: %s",
                           strerror(errno ? errno : EIO));
    if (len == 0)
        return 0;
    (*buf)[len] = '\0';
    return 1;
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
    char q[FU_INI_QUOTE_MAX];
    if (*rest != '\0' && !is_comment_char(*rest))
        return fu_error_at(lx->err, lx->name, lx->line,
                           "unexpected text '%s' after section header",
                           fu_ini_quote(rest, q));
    const char *name = fu_ini_trim(s + 1);
    if (*name == '\0')
        return fu_error_at(lx->err, lx->name, lx->line, "empty section name");
    char *copy = malloc(strlen(name) + 1);
    if (copy == NULL)
        return fu_error_code_at(lx->err, FU_ERR_NOMEM, lx->name, lx->line,
                                "out of memory");
    strcpy(copy, name);
    free(lx->section);
    lx->section = copy;
    return lx->handler(lx->user, lx->section, NULL, NULL, lx->line);
}

static int lex_pair(lexer *lx, char *s)
{
    char *eq = strchr(s, '=');
    char q[FU_INI_QUOTE_MAX];
    if (eq == NULL)
        return fu_error_at(lx->err, lx->name, lx->line,
                           "expected 'key = value', '[section]' or a comment, "
                           "got '%s'", fu_ini_quote(s, q));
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
                           "must come first)", fu_ini_quote(key, q));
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
        const int got = fu_ini_read_line(in, &buf, &cap, name, lx.line + 1,
                                         err);
        if (got <= 0) {
            rc = got;
            break;
        }
        lx.line++;
        char *s = buf;
        if (lx.line == 1)
            skip_utf8_bom(&s);
        if (lex_line(&lx, s) != 0) {
            rc = -1;
            goto cleanup;
        }
    }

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
