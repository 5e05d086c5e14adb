/* The trajectory CSV: column selection and row formatting. */
#ifndef FURUTA_CSV_H
#define FURUTA_CSV_H

#include <stdio.h>
#include "furuta/model.h"

typedef enum fu_column {
    FU_COL_T, FU_COL_PHI, FU_COL_PHIDOT, FU_COL_THETA, FU_COL_THETADOT,
    FU_COL_TAU_U, FU_COL_TAU_F, FU_COL_MODE, FU_COL_ENERGY, FU_COL_P_PHI,
    FU_COL_U, FU_COL_TAU_F_THETA, FU_COL_MODE_THETA, FU_COL_WORK_F,
    FU_COL_WORK_U,
    FU_COL_COUNT
} fu_column;

#define FU_CSV_DEFAULT_COLUMNS "t,phi,phidot,theta,thetadot,tau_u,tau_f,mode,energy"
/* with a [motor]: the voltage u joins them */
#define FU_CSV_MOTOR_COLUMNS "t,phi,phidot,theta,thetadot,u,tau_u,tau_f,mode,energy"

/* One sample of the trajectory, as the driver produces it. */
typedef struct fu_sample {
    double t;
    double y[4];        /* phi, phidot, theta, thetadot */
    double u;           /* actuator signal: tau_u, or the motor's voltage */
    double tau_u;       /* driving torque */
    double tau_f;       /* friction torque acting on the arm */
    int mode;           /* 1, -1, 0: see fu_friction_mode_code */
    double tau_f_theta; /* friction torque on the pendulum joint */
    int mode_theta;     /* the pendulum joint's mode code */
    double work_f;      /* friction's work since t = 0, both joints (>= 0:
                         * energy dissipated) */
    double work_u;      /* the drive's work since t = 0, int phidot tau_u dt;
                         * E(t) - E(0) = work_u - work_f */
} fu_sample;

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
