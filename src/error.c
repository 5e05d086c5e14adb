/* Error records (see furuta/error.h). */
#include "furuta/error.h"

#include <stdio.h>
#include <string.h>

void fu_error_clear(fu_error *err)
{
    err->set = 0;
    err->code = FU_ERR_NONE;
    err->msg[0] = '\0';
}

/* Records prefix + message with code; the caller checked that err is free. */
static void fu_error_vset(fu_error *err, fu_error_code code,
                          const char *prefix, const char *fmt, va_list ap)
{
    size_t len = strlen(prefix);
    if (len >= sizeof err->msg)
        len = sizeof err->msg - 1;
    memcpy(err->msg, prefix, len);
    err->msg[len] = '\0';
    vsnprintf(err->msg + len, sizeof err->msg - len, fmt, ap);
    err->set = 1;
    err->code = code;
}

int fu_error_set(fu_error *err, const char *fmt, ...)
{
    if (err == NULL || err->set)
        return -1;
    va_list ap;
    va_start(ap, fmt);
    fu_error_vset(err, FU_ERR_INPUT, "", fmt, ap);
    va_end(ap);
    return -1;
}

int fu_error_code_set(fu_error *err, fu_error_code code, const char *fmt, ...)
{
    if (err == NULL || err->set)
        return -1;
    va_list ap;
    va_start(ap, fmt);
    fu_error_vset(err, code, "", fmt, ap);
    va_end(ap);
    return -1;
}

/* "FILE:LINE: " or "FILE: " then the message; the caller checked that err
 * is free. */
static void fu_error_vat(fu_error *err, fu_error_code code, const char *file,
                         int line, const char *fmt, va_list ap)
{
    /* the prefix goes straight into msg: a path of any legal length keeps
     * its ":LINE: " */
    int n = line > 0 ? snprintf(err->msg, sizeof err->msg, "%s:%d: ", file, line)
                     : snprintf(err->msg, sizeof err->msg, "%s: ", file);
    if (n < 0)
        n = 0;
    if ((size_t)n < sizeof err->msg)
        vsnprintf(err->msg + n, sizeof err->msg - (size_t)n, fmt, ap);
    err->set = 1;
    err->code = code;
}

int fu_error_at(fu_error *err, const char *file, int line, const char *fmt, ...)
{
    if (err == NULL || err->set)
        return -1;
    va_list ap;
    va_start(ap, fmt);
    fu_error_vat(err, FU_ERR_INPUT, file, line, fmt, ap);
    va_end(ap);
    return -1;
}

int fu_error_code_at(fu_error *err, fu_error_code code, const char *file,
                     int line, const char *fmt, ...)
{
    if (err == NULL || err->set)
        return -1;
    va_list ap;
    va_start(ap, fmt);
    fu_error_vat(err, code, file, line, fmt, ap);
    va_end(ap);
    return -1;
}

void fu_error_set_code(fu_error *err, fu_error_code code)
{
    if (err != NULL && err->set)
        err->code = code;
}

int fu_error_exit_status(const fu_error *err)
{
    if (err == NULL || !err->set)
        return FU_EXIT_OK;
    switch (err->code) {
    case FU_ERR_NONE:           /* a record set without a code: a bug */
    case FU_ERR_NOMEM:
        return FU_EXIT_INTERNAL;
    case FU_ERR_INPUT:
        return FU_EXIT_USAGE;
    case FU_ERR_SOLVER:
    case FU_ERR_NOT_IDENTIFIED:
        return FU_EXIT_SOLVER;
    case FU_ERR_OUTPUT:
        return FU_EXIT_OUTPUT;
    case FU_ERR_INTERRUPTED:
        return FU_EXIT_INTERRUPTED;
    }
    return FU_EXIT_INTERNAL;
}
