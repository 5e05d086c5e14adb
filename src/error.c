/* Error records (see furuta/error.h). */
#include "furuta/error.h"

#include <stdio.h>
#include <string.h>

void fu_error_clear(fu_error *err)
{
    err->set = 0;
    err->msg[0] = '\0';
}

static void fu_error_vset(fu_error *err, const char *prefix, const char *fmt,
                          va_list ap)
{
    size_t len = strlen(prefix);
    if (len >= sizeof err->msg)
        len = sizeof err->msg - 1;
    memcpy(err->msg, prefix, len);
    err->msg[len] = '\0';
    vsnprintf(err->msg + len, sizeof err->msg - len, fmt, ap);
    err->set = 1;
}

int fu_error_set(fu_error *err, const char *fmt, ...)
{
    if (err == NULL || err->set)
        return -1;
    va_list ap;
    va_start(ap, fmt);
    fu_error_vset(err, "", fmt, ap);
    va_end(ap);
    return -1;
}

int fu_error_at(fu_error *err, const char *file, int line, const char *fmt, ...)
{
    if (err == NULL || err->set)
        return -1;
    /* the prefix goes straight into msg: a path of any legal length keeps
     * its ":LINE: " */
    int n = line > 0 ? snprintf(err->msg, sizeof err->msg, "%s:%d: ", file, line)
                     : snprintf(err->msg, sizeof err->msg, "%s: ", file);
    if (n < 0)
        n = 0;
    if ((size_t)n < sizeof err->msg) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg + n, sizeof err->msg - (size_t)n, fmt, ap);
        va_end(ap);
    }
    err->set = 1;
    return -1;
}
