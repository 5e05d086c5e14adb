/* What the subcommands' command lines share (see cli_util.h). */
#include "cli_util.h"

#include <stdarg.h>
#include <stdio.h>

#include "furuta/ini.h"
#include "furuta/scenario.h"

int fu_cli_usage_error(const char *command, const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    fprintf(stderr, "furuta-sim %s: ", command);
    for (const unsigned char *c = (const unsigned char *)msg; *c; c++) {
        if (*c < 0x20 || *c == 0x7f)
            fprintf(stderr, "\\x%02x", *c);
        else
            fputc(*c, stderr);
    }
    fprintf(stderr, "\nTry 'furuta-sim %s --help'.\n", command);
    return FU_EXIT_USAGE;
}

int fu_cli_number(const char *command, const char *name, int positive,
                  const char *value, double *out, int *given)
{
    double x;
    if (*given)
        return fu_cli_usage_error(command, "option '%s' given twice", name);
    const char *why = fu_ini_parse_real(value, &x);
    if (why != NULL)
        return fu_cli_usage_error(command, "%s '%s': %s", name, value, why);
    if ((positive == 1 && !(x > 0.0)) || (positive == 2 && !(x >= 0.0)))
        return fu_cli_usage_error(command, "%s needs a number %s, not '%s'",
                                  name, positive == 1 ? "> 0" : ">= 0",
                                  value);
    *out = x;
    *given = 1;
    return -1;
}

int fu_cli_load(const char *path, const char *const *sets, int nsets,
                fu_scenario *sc)
{
    static char outbuf[1 << 16];
    setvbuf(stdout, outbuf, _IOFBF, sizeof outbuf);
    fu_error err;
    fu_error_clear(&err);
    if (fu_scenario_load(path, sets, nsets, sc, &err) != 0) {
        fprintf(stderr, "%s\n", err.msg);
        return FU_EXIT_USAGE;
    }
    return 0;
}
