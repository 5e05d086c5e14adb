/* The trajectory's types: one sample as the driver produces it, and the
 * columns a row of the output can hold. Every output format (csv, npy,
 * output) and every sink (sim) shares them. */
#ifndef FURUTA_SAMPLE_H
#define FURUTA_SAMPLE_H

typedef enum fu_column {
    FU_COL_T, FU_COL_PHI, FU_COL_PHIDOT, FU_COL_THETA, FU_COL_THETADOT,
    FU_COL_TAU_U, FU_COL_TAU_F, FU_COL_MODE, FU_COL_ENERGY, FU_COL_P_PHI,
    FU_COL_U, FU_COL_TAU_F_THETA, FU_COL_MODE_THETA, FU_COL_WORK_F,
    FU_COL_WORK_U,
    FU_COL_COUNT
} fu_column;

/* One sample of the trajectory, as the driver produces it. tau_f,
 * tau_f_theta and mode_theta are computed only when the scenario selects
 * their columns (0 otherwise); work_f and work_u likewise (fu_sim_run). */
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

#endif
