/* Friction on the arm joint and on the pendulum joint, and the hybrid modes
 * they imply (eqs. 42-43 and MODEL.md, "Exact stick-slip"; the pendulum
 * joint's modes and the both-stuck mode are derived in friction.c).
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

/* The pendulum joint's friction has the same models but karnopp; its
 * viscous coefficient is fu_forces.b_theta (tau_v here is not read). */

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
/* the pendulum joint's modes: SMOOTH, FORWARD, BACKWARD, STUCK */
#define FU_FRICTION_PEND_MAX_ROOTS 2

/* Everything a mode's right-hand side and root functions depend on, besides
 * the state: the parameters and the torques from outside. */
typedef struct fu_forces {
    const fu_params *p;
    const fu_friction *fr;
    double b_theta;     /* pendulum joint damping: tau_theta = -b_theta thetadot */
    double tau_u;       /* driving torque on the arm joint at this instant */
    /* The pendulum joint's Coulomb friction (NULL, or model none or
     * viscous: b_theta alone) and its mode now (SMOOTH unless coulomb or
     * stiction). Every arm function below acts with the pendulum in this
     * mode: while it is STUCK the pendulum is held (thetadot = thetaddot =
     * 0) and the arm moves alone. */
    const fu_friction *frp;
    fu_mode pend;
} fu_forces;

/* The mode to start in at state y: by the sign of phidot, and at phidot == 0
 * by comparing the sticking torque with the breakaway level (strictly, so a
 * start exactly at the threshold breaks away). For karnopp: by the band. */
fu_mode fu_friction_initial_mode(const fu_forces *f, const double y[4]);

/* The friction torque tau_F acting in mode m (while stuck: the constraint
 * torque tau_stick; in karnopp's HOLD: tau_u). */
double fu_friction_torque(const fu_forces *f, fu_mode m, const double y[4]);

/* ydot = f(y) in mode m: eq. (24) with tau_phi = tau_u - tau_F and
 * tau_theta = -b_theta thetadot (minus +-tau_c while the pendulum slips
 * with Coulomb friction); while STUCK, phidot' = phi' = 0 and the
 * pendulum swings alone; while the pendulum is STUCK (f->pend), thetadot'
 * = theta' = 0 and the arm moves alone (friction.c, eq. S1). */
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

/* ---- the pendulum joint and both joints together ---------------------
 * The driver's root functions are the arm mode's (fu_friction_nroots),
 * then the pendulum mode's (fu_friction_pend_nroots). A switch of either
 * joint may switch the other at the same instant: when one joint sticks or
 * breaks away, a stuck joint's constraint torque jumps. */

/* Both joints' modes after a switch, and why each changed
 * (FU_CAUSE_NONE: that joint's mode stays). */
typedef struct fu_transition {
    fu_mode arm, pend;
    fu_cause arm_cause, pend_cause;
} fu_transition;

/* 1 when the pendulum joint switches modes (coulomb or stiction). */
int fu_friction_pend_exact(const fu_friction *frp);

/* Number of root functions of pendulum mode pm (0..2). */
int fu_friction_pend_nroots(fu_mode pm);

/* The pendulum mode f->pend's root functions at y, arm in mode `arm`,
 * scaled to order one; and their crossing directions. */
void fu_friction_pend_roots(const fu_forces *f, fu_mode arm, const double y[4],
                            double *g);
void fu_friction_pend_root_dirs(fu_mode pm, int *dir);

/* The friction torque on the pendulum joint (tau_theta = -this): viscous
 * b_theta thetadot plus +-tau_c while slipping; while STUCK the constraint
 * torque that holds it. */
double fu_friction_pend_torque(const fu_forces *f, fu_mode arm,
                               const double y[4]);

/* Both joints' modes at the start of a run: each slipping joint by the
 * sign of its velocity, the joints at rest stuck unless their constraint
 * torques reach the breakaway levels (strictly, as fu_friction_initial_mode).
 * f->pend is not read. With the pendulum smooth, .arm is
 * fu_friction_initial_mode's. */
fu_transition fu_friction_initial_modes(const fu_forces *f, const double y[4]);

/* Root `which` of the driver's friction roots (the arm's first, then the
 * pendulum's) fired at y in modes (arm, f->pend). May set a velocity that
 * reached 0 to exactly 0. With the pendulum smooth this is
 * fu_friction_switch. */
fu_transition fu_friction_event(const fu_forces *f, fu_mode arm, int which,
                                double y[4]);

/* The modes right after the input jumps (both decided afresh as at the
 * start); causes against (arm, f->pend). With the pendulum smooth this is
 * fu_friction_restart. */
fu_transition fu_friction_restart_modes(const fu_forces *f, fu_mode arm,
                                        const double y[4]);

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

/* The pendulum joint's: "stick_theta", "breakaway_theta",
 * "reversal_theta". */
const char *fu_friction_pend_cause_name(fu_cause c);

#endif
