/* The trajectory CSV: column selection and row formatting. */
#ifndef FURUTA_CSV_H
#define FURUTA_CSV_H

#include <stdio.h>
#include "furuta/model.h"
#include "furuta/sample.h"   /* fu_sample, fu_column */

#define FU_CSV_DEFAULT_COLUMNS "t,phi,phidot,theta,thetadot,tau_u,tau_f,mode,energy"
/* with a [motor]: the voltage u joins them */
#define FU_CSV_MOTOR_COLUMNS "t,phi,phidot,theta,thetadot,u,tau_u,tau_f,mode,energy"

/* Parses a comma-separated list of column names (spaces around names
 * allowed) into cols[0..*ncols-1] (at most FU_COL_COUNT, no repeats).
 * Returns 0, or -1 with a static reason in *why. */
int fu_csv_parse_columns(const char *list, fu_column cols[FU_COL_COUNT],
                         int *ncols, const char **why);

const char *fu_csv_column_name(fu_column c);

/* The value of column c for sample s (energy and p_phi from p; the mode as
 * a number). */
double fu_csv_value(fu_column c, const fu_params *p, const fu_sample *s);

/* Writes "t,phi,...\n". Returns 0, or -1 when the stream reports an error. */
int fu_csv_write_header(FILE *out, const fu_column *cols, int ncols);

/* Writes one row with `precision` significant digits (1..17; 17 round-trips
 * every double). energy and p_phi are computed from p. Returns 0 or -1. */
int fu_csv_write_row(FILE *out, const fu_column *cols, int ncols,
                     int precision, const fu_params *p, const fu_sample *s);

#endif
