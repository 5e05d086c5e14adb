/* The Furuta pendulum's equations of motion (Gäfvert 1998; ../shared/MODEL.md).
 *
 * Pure mathematics on the lumped parameters alpha..delta of eq. (17) and
 * beta_s of the general rigid-body model (Cazzolato & Prime 2011): no
 * solver, no friction modes, no I/O. theta is measured from the upward
 * vertical (theta = 0 upright, theta = pi hanging).
 *
 * The mass matrix is D = [alpha + beta_s s^2, gamma c; gamma c, beta]
 * (s = sin(theta), c = cos(theta)): beta is the pendulum's inertia about its
 * own joint, beta_s the part of its inertia about the vertical axis that
 * grows as sin^2(theta). Gäfvert's slender rods are the case beta_s = beta;
 * every parameter set made from his physical set or from a lumped set
 * without beta_s has beta_s = beta exactly. */
#ifndef FURUTA_MODEL_H
#define FURUTA_MODEL_H

/* The state vector's indices, the same for every module and every public
 * double y[4] (fu_sample, fu_scenario's y0, the right-hand sides): the
 * arm's angle and rate, the pendulum's angle and rate. */
enum { FU_Y_PHI, FU_Y_PHIDOT, FU_Y_THETA, FU_Y_THETADOT, FU_NSTATE };

typedef struct fu_params {
    double alpha, beta, gamma, delta;   /* eq. (17) */
    double beta_s;                      /* = beta for Gäfvert's model */
} fu_params;

typedef struct fu_physical {
    double m_p, l_p, m_a, l_a, M, J;    /* Table 1 names, SI units */
    double g;                           /* gravitational acceleration */
} fu_physical;

/* A rigid body on a rigid arm (issue 13; Cazzolato & Prime 2011 without
 * products of inertia), SI units. */
typedef struct fu_rigid {
    double J_arm;   /* arm and all that turns with it, about the vertical
                     * axis, the pendulum excluded */
    double l_a;     /* from the vertical axis to the pendulum joint */
    double m_p;     /* pendulum mass, tip mass included */
    double l_cm;    /* from the pendulum joint to its centre of mass */
    double J_px;    /* principal moments about the centre of mass: about */
    double J_py;    /* the axis parallel to the joint, the third axis, */
    double J_pz;    /* and the pendulum's long axis */
    double g;       /* gravitational acceleration */
} fu_rigid;

/* Lumped parameters from physical ones, eq. (17), beta_s = beta. No
 * validation. */
void fu_model_lump(const fu_physical *ph, fu_params *p);

/* Lumped parameters of a rigid body:
 *   alpha = J_arm + m_p l_a^2 + J_pz    beta = J_px + m_p l_cm^2
 *   beta_s = J_py + m_p l_cm^2 - J_pz   gamma = m_p l_a l_cm
 *   delta = m_p g l_cm.  No validation. */
void fu_model_lump_rigid(const fu_rigid *rb, fu_params *p);

/* NULL when rb is a rigid body (J_arm >= 0, l_a, m_p, l_cm, g > 0,
 * principal moments >= 0 obeying the triangle inequalities J_px <= J_py +
 * J_pz and its cyclic versions), else a static string saying why not. */
const char *fu_model_check_rigid(const fu_rigid *rb);

/* NULL when ph is a physical parameter set (masses and J >= 0, lengths and g
 * > 0), else a static string saying why not. */
const char *fu_model_check_physical(const fu_physical *ph);

/* NULL when p describes a pendulum (alpha, beta, delta > 0,
 * alpha + beta_s > 0 and alpha*beta - gamma^2 > 0, so that D(theta) is
 * positive definite for every theta), else a static string saying why not. */
const char *fu_model_check(const fu_params *p);

/* Accelerations of eq. (24), generalised to beta_s (see model.c):
 * (phiddot, thetaddot) = D^-1 (tau - C qdot - G)
 * for generalised torques tau_phi (arm joint) and tau_theta (pendulum joint).
 * phi does not appear (it is cyclic). */
void fu_model_accel(const fu_params *p, double phidot, double theta,
                    double thetadot, double tau_phi, double tau_theta,
                    double *phiddot, double *thetaddot);

/* Total energy E (MODEL.md, "Invariants"); E = delta at rest upright. */
double fu_model_energy(const fu_params *p, double phidot, double theta,
                       double thetadot);

/* Arm angular momentum p_phi = (alpha + beta_s s^2) phidot + gamma c thetadot. */
double fu_model_p_phi(const fu_params *p, double phidot, double theta,
                      double thetadot);

/* Pendulum acceleration while the arm is held still (phidot = phiddot = 0):
 * (delta sin(theta) + tau_theta) / beta. */
double fu_model_stuck_thetaddot(const fu_params *p, double theta,
                                double tau_theta);

/* The torque tau_phi on the arm joint that makes phiddot = 0 at this state
 * (eq. (24) is affine in tau_phi; this solves its first row for it). With
 * phidot = 0 it is tau_u - fu_model_stick_torque; at phidot = +-phidot_eps
 * it gives the friction of karnopp's sliding motion along the band edge. */
double fu_model_hold_torque(const fu_params *p, double phidot, double theta,
                            double thetadot, double tau_theta);

/* Constraint torque that holds the arm still (MODEL.md, "Exact stick-slip"):
 * tau_stick = tau_u - gamma cos(theta) thetaddot + gamma sin(theta) thetadot^2
 * with thetaddot from fu_model_stuck_thetaddot. While slipping with friction
 * torque F at phidot = 0, phiddot has the sign of tau_stick - F. */
double fu_model_stick_torque(const fu_params *p, double theta, double thetadot,
                             double tau_u, double tau_theta);

#endif
