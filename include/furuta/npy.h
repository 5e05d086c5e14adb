/* The trajectory as a NumPy .npy file (format version 1.0): a structured
 * array, one float64 field per column, named like the CSV columns, so that
 * numpy.load gives named columns with no parsing:
 *     a = numpy.load("out.npy"); a["theta"]
 *     a.view("<f8").reshape(len(a), -1)      # a plain 2-D array
 * The header holds the row count, which is known only at the end: the
 * header is written with room for any count and rewritten by
 * fu_npy_finish, so the file must be seekable (a regular file). */
#ifndef FURUTA_NPY_H
#define FURUTA_NPY_H

#include <stdio.h>

#include "furuta/csv.h"

/* Writes the header for ncols columns and 0 rows. Returns 0, or -1 when
 * the stream reports an error. */
int fu_npy_begin(FILE *out, const fu_column *cols, int ncols);

/* Appends one row (little-endian float64s; the mode as a float). */
int fu_npy_write_row(FILE *out, const fu_column *cols, int ncols,
                     const fu_params *p, const fu_sample *s);

/* Rewrites the header with the number of rows written, leaving the stream
 * at its end. Returns 0, or -1 when seeking or writing fails. */
int fu_npy_finish(FILE *out, const fu_column *cols, int ncols, long rows);

#endif
