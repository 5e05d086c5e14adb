/* Fast, exact number formatting for the CSV writer: the text of
 * printf("%.*g", prec, x), byte for byte as glibc writes it, several times
 * faster than snprintf. */
#ifndef FURUTA_FMT_H
#define FURUTA_FMT_H

/* Room fu_fmt_g needs: the longest text, "-1.2345678901234567e-308", is 24
 * characters and the NUL. */
#define FU_FMT_BUF 32

/* Writes the text snprintf(buf, FU_FMT_BUF, "%.*g", prec, x) writes into
 * buf (at least FU_FMT_BUF bytes) and returns its length. prec is the
 * number of significant digits, 1..17 (17 round-trips every double through
 * strtod); below 1 it is taken as 1, as printf does with 0, above 17 as 17.
 * Every finite double is correctly rounded (ties to even), as glibc does in
 * the default rounding mode, which is assumed; inf and nan come out as
 * "inf", "-inf", "nan", "-nan". Where the fast path cannot decide the
 * rounding (a decimal tie it cannot prove, about one value in 2^64) it
 * calls snprintf. */
int fu_fmt_g(char *buf, double x, int prec);

/* The fast path alone: as fu_fmt_g, but returns -1 (buf undefined) where
 * fu_fmt_g would call snprintf. For tests and measurements. */
int fu_fmt_g_fast(char *buf, double x, int prec);

#endif
