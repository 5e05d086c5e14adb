/* Friction on the arm joint and the hybrid modes it implies (eqs. 42-43 and
 * MODEL.md, "Exact stick-slip").
 *
 * Each mode has a smooth right-hand side and a set of root functions; a mode
 * changes only where one of them crosses zero, located by the integrator.
 * This module is pure: it knows the state vector layout (phi, phidot, theta,
 * thetadot) but nothing of the solver. */
#ifndef FURUTA_FRICTION_H
#define FURUTA_FRICTION_H

#include "furuta/model.h"

typedef enum fu_friction_model {
    FU_FRICTION_NONE,      /* tau_F = 0 */
    FU_FRICTION_VISCOUS,   /* tau_F = tau_v phidot */
    FU_FRICTION_COULOMB,   /* eq. (42), exact switching, breakaway at tau_c
                              (tau_s is not used) */
    FU_FRICTION_STICTION,  /* exact stick-slip, breakaway at tau_s */
    FU_FRICTION_KARNOPP    /* eq. (43) with the band |phidot| < phidot_eps */
} fu_friction_model;

typedef struct fu_friction {
    fu_friction_model model;
    double tau_c;       /* Coulomb level [N m] */
    double tau_s;       /* breakaway level [N m], >= tau_c */
    double tau_v;       /* viscous coefficient [N m s/rad] */
    double phidot_eps;  /* Karnopp band half-width [rad/s] */
} fu_friction;

/* The hybrid state. SMOOTH is the only mode of none/viscous. FORWARD and
 * BACKWARD slip with tau_F = +-tau_c + tau_v phidot (for karnopp: outside
 * the band). STUCK holds phidot = 0 exactly. The BAND_* modes are karnopp's
 * band: HOLD cancels tau_u (|tau_u| < tau_s), PUSH_* apply +-tau_s.
 *
 * EDGE_* are karnopp's sliding motions along a band edge, phidot = +-eps
 * held exactly: where the friction inside the band lets the arm accelerate
 * out of it and the friction outside pushes it back in, eq. (43) has no
 * classical solution; its Filippov solution slides along the edge with the
 * friction that holds phiddot = 0, which lies between the two. (A solver
 * that switched at every crossing would chatter there, or lose the edge.) */
typedef enum fu_mode {
    FU_MODE_SMOOTH,
    FU_MODE_FORWARD,
    FU_MODE_BACKWARD,
    FU_MODE_STUCK,
    FU_MODE_BAND_HOLD,
    FU_MODE_BAND_PUSH_FWD,
    FU_MODE_BAND_PUSH_BWD,
    FU_MODE_EDGE_FWD,
    FU_MODE_EDGE_BWD
} fu_mode;

/* Why a mode changed (the `cause` column of --events). */
typedef enum fu_cause {
    FU_CAUSE_NONE,
    FU_CAUSE_STICK,       /* slipping, phidot reached 0, |tau_stick| <= tau_s */
    FU_CAUSE_BREAKAWAY,   /* stuck, |tau_stick| reached tau_s */
    FU_CAUSE_REVERSAL,    /* slipping, phidot reached 0 and slips on backwards */
    FU_CAUSE_BAND_ENTER,  /* karnopp: |phidot| fell to phidot_eps */
    FU_CAUSE_BAND_EXIT,   /* karnopp: |phidot| rose to phidot_eps */
    FU_CAUSE_BAND_PUSH,   /* karnopp: in the band, |tau_u| rose to tau_s */
    FU_CAUSE_BAND_HOLD,   /* karnopp: in the band, |tau_u| fell to tau_s */
    FU_CAUSE_SLIDE,       /* karnopp: starts sliding along a band edge */
    FU_CAUSE_SLIDE_END    /* karnopp: leaves the edge outwards, slipping */
} fu_cause;

#define FU_FRICTION_MAX_ROOTS 4

/* Everything a mode's right-hand side and root functions depend on, besides
 * the state: the parameters and the torques from outside. */
typedef struct fu_forces {
    const fu_params *p;
    const fu_friction *fr;
    double b_theta;     /* pendulum joint damping: tau_theta = -b_theta thetadot */
    double tau_u;       /* driving torque on the arm joint at this instant */
} fu_forces;

/* The mode to start in at state y: by the sign of phidot, and at phidot == 0
 * by comparing the sticking torque with the breakaway level (strictly, so a
 * start exactly at the threshold breaks away). For karnopp: by the band. */
fu_mode fu_friction_initial_mode(const fu_forces *f, const double y[4]);

/* The friction torque tau_F acting in mode m (while stuck: the constraint
 * torque tau_stick; in karnopp's HOLD: tau_u). */
double fu_friction_torque(const fu_forces *f, fu_mode m, const double y[4]);

/* ydot = f(y) in mode m: eq. (24) with tau_phi = tau_u - tau_F and
 * tau_theta = -b_theta thetadot; while STUCK, phidot' = phi' = 0 and the
 * pendulum swings alone. */
void fu_friction_rhs(const fu_forces *f, fu_mode m, const double y[4],
                     double ydot[4]);

/* Number of root functions of mode m (0..FU_FRICTION_MAX_ROOTS). */
int fu_friction_nroots(const fu_friction *fr, fu_mode m);

/* The root functions of mode m at y, each scaled to order one (SOLVER.md:
 * 6.4.1 misses roots of tiny functions), into g[0..nroots-1]. */
void fu_friction_roots(const fu_forces *f, fu_mode m, const double y[4],
                       double *g);

/* Crossing directions for CVodeSetRootDirection (+1 rising, -1 falling). */
void fu_friction_root_dirs(const fu_friction *fr, fu_mode m, int *dir);

/* The mode after root `which` of mode m fired at state y (the solver's state
 * just past the crossing). May adjust y: on sticking, phidot is set to
 * exactly 0. Sets *cause. */
fu_mode fu_friction_switch(const fu_forces *f, fu_mode m, int which,
                           double y[4], fu_cause *cause);

/* The mode right after the input jumps (a restart at a discontinuity of
 * tau_u): the mode that fu_friction_initial_mode gives at y with the new
 * tau_u, e.g. a stuck arm breaks away at once when a step lifts |tau_stick|
 * to tau_s or above. Sets *cause (FU_CAUSE_NONE when the mode stays). */
fu_mode fu_friction_restart(const fu_forces *f, fu_mode m, const double y[4],
                            fu_cause *cause);

/* The `mode` column: 1 forward, -1 backward, 0 stuck or inside karnopp's
 * band; for SMOOTH the sign of phidot. */
int fu_friction_mode_code(fu_mode m, double phidot);

/* "none", "viscous", ...; and back (returns -1 for an unknown name). */
const char *fu_friction_model_name(fu_friction_model model);
int fu_friction_model_parse(const char *name, fu_friction_model *out);

/* "smooth", "forward", "backward", "stuck", "band_hold", ... */
const char *fu_friction_mode_name(fu_mode m);

/* "stick", "breakaway", ... */
const char *fu_friction_cause_name(fu_cause c);

#endif
