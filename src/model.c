/* The Furuta pendulum's equations of motion (see furuta/model.h). */
#include "furuta/model.h"

#include <math.h>
#include <stddef.h>

void fu_model_lump(const fu_physical *ph, fu_params *p)
{
    /* eq. (17) */
    p->alpha = ph->J + (ph->M + ph->m_a / 3.0 + ph->m_p) * ph->l_a * ph->l_a;
    p->beta = (ph->M + ph->m_p / 3.0) * ph->l_p * ph->l_p;
    p->gamma = (ph->M + ph->m_p / 2.0) * ph->l_a * ph->l_p;
    p->delta = (ph->M + ph->m_p / 2.0) * ph->g * ph->l_p;
    p->beta_s = p->beta;   /* slender rods */
}

void fu_model_lump_rigid(const fu_rigid *rb, fu_params *p)
{
    /* T of the arm, J_arm phidot^2 / 2, plus the pendulum's: its centre of
     * mass at l_a along the arm and l_cm along the pendulum; its angular
     * velocity thetadot about x (the joint) and phidot (-sin, cos) about
     * the body's (y, z) axes, for theta measured from upright. Collecting
     * phidot^2 / 2: J_arm + m l_a^2 + J_pz + (J_py + m l_cm^2 - J_pz) s^2;
     * phidot thetadot: m l_a l_cm c; thetadot^2 / 2: J_px + m l_cm^2. */
    const double ml = rb->m_p * rb->l_cm;
    p->alpha = rb->J_arm + rb->m_p * rb->l_a * rb->l_a + rb->J_pz;
    p->beta = rb->J_px + ml * rb->l_cm;
    p->beta_s = rb->J_py + ml * rb->l_cm - rb->J_pz;
    p->gamma = ml * rb->l_a;
    p->delta = ml * rb->g;
}

const char *fu_model_check_rigid(const fu_rigid *rb)
{
    if (!(rb->J_arm >= 0))
        return "the arm inertia J_arm must be >= 0";
    if (!(rb->l_a > 0 && rb->l_cm > 0))
        return "lengths l_a and l_cm must be > 0";
    if (!(rb->m_p > 0))
        return "the pendulum mass m_p must be > 0";
    if (!(rb->g > 0))
        return "g must be > 0";
    if (!(rb->J_px >= 0 && rb->J_py >= 0 && rb->J_pz >= 0))
        return "principal moments of inertia must be >= 0";
    if (!(rb->J_px <= rb->J_py + rb->J_pz && rb->J_py <= rb->J_pz + rb->J_px
          && rb->J_pz <= rb->J_px + rb->J_py))
        return "the principal moments violate the triangle inequality "
               "(J_px <= J_py + J_pz, J_py <= J_pz + J_px, "
               "J_pz <= J_px + J_py): no physical body has them; give the "
               "lumped set alpha beta beta_s gamma delta for a model that "
               "needs them";
    return NULL;
}

const char *fu_model_check_physical(const fu_physical *ph)
{
    if (!(ph->m_p >= 0 && ph->m_a >= 0 && ph->M >= 0))
        return "masses must be >= 0";
    if (!(ph->J >= 0))
        return "the pillar inertia J must be >= 0";
    if (!(ph->l_p > 0 && ph->l_a > 0))
        return "lengths must be > 0";
    if (!(ph->g > 0))
        return "g must be > 0";
    if (!(ph->M + ph->m_p > 0))
        return "the pendulum has no mass (M + m_p = 0): it is not a pendulum";
    return NULL;
}

const char *fu_model_check(const fu_params *p)
{
    if (!(p->alpha > 0))
        return "alpha must be > 0";
    if (!(p->beta > 0))
        return "beta must be > 0";
    if (!(p->delta > 0))
        return "delta must be > 0";
    if (!(p->alpha + p->beta_s > 0))
        return "alpha + beta_s must be > 0, else D11 = alpha + beta_s "
               "sin^2(theta), the inertia about the vertical axis, is not "
               "positive at theta = pi/2";
    if (!(p->alpha * p->beta - p->gamma * p->gamma > 0))
        return "alpha*beta - gamma^2 must be > 0, else the mass matrix D is "
               "singular at theta = 0 (det D = alpha*beta - gamma^2 there)";
    return NULL;
}

/* The general rigid-body model (Cazzolato & Prime, "On the dynamics of the
 * Furuta pendulum", J. Control Sci. Eng. 2011, without products of
 * inertia). With s = sin(theta), c = cos(theta), the Lagrangian
 *
 *   L = 1/2 [(alpha + beta_s s^2) phidot^2 + 2 gamma c phidot thetadot
 *            + beta thetadot^2] - delta c
 *
 * gives D qddot + C qdot + G = tau, the matrix form (19) with
 *
 *   D = [alpha + beta_s s^2, gamma c; gamma c, beta],  G = [0; -delta s],
 *   C = [beta_s c s thetadot,   beta_s c s phidot - gamma s thetadot;
 *        -beta_s c s phidot,    0]
 *
 * (only d D11 / d theta = 2 beta_s s c differs from Gäfvert's). Solving, with
 * I = alpha + beta_s s^2 and den = det D = alpha beta - gamma^2
 * + (beta beta_s + gamma^2) s^2 (> 0 when fu_model_check accepts p):
 *
 *   phiddot   = ( beta_s gamma (s^2-1) s phidot^2
 *                 - 2 beta beta_s c s phidot thetadot
 *                 + beta gamma s thetadot^2 - gamma delta c s
 *                 + beta tau_phi - gamma c tau_theta ) / den
 *   thetaddot = ( beta_s I c s phidot^2
 *                 + 2 beta_s gamma (1-s^2) s phidot thetadot
 *                 - gamma^2 c s thetadot^2 + delta I s
 *                 - gamma c tau_phi + I tau_theta ) / den
 *
 * With beta_s = beta this is Gäfvert's eq. (24) term by term; each beta_s
 * stands where Gäfvert's expression has the factor that comes from D11, so
 * the floating-point operations for beta_s == beta are his, in his order. */
void fu_model_accel(const fu_params *p, double phidot, double theta,
                    double thetadot, double tau_phi, double tau_theta,
                    double *phiddot, double *thetaddot)
{
    /* eq. (24), the integration form of (19), general in beta_s (above) */
    const double a = p->alpha, b = p->beta, g = p->gamma, d = p->delta;
    const double bs = p->beta_s;
    const double s = sin(theta), c = cos(theta), s2 = s * s;
    const double den = a * b - g * g + (b * bs + g * g) * s2;
    const double inertia = a + bs * s2;
    *phiddot = (bs * g * (s2 - 1.0) * s * phidot * phidot
                - 2.0 * b * bs * c * s * phidot * thetadot
                + b * g * s * thetadot * thetadot
                - g * d * c * s
                + b * tau_phi - g * c * tau_theta) / den;
    *thetaddot = (bs * inertia * c * s * phidot * phidot
                  + 2.0 * bs * g * (1.0 - s2) * s * phidot * thetadot
                  - g * g * c * s * thetadot * thetadot
                  + d * inertia * s
                  - g * c * tau_phi + inertia * tau_theta) / den;
}

double fu_model_energy(const fu_params *p, double phidot, double theta,
                       double thetadot)
{
    const double s = sin(theta), c = cos(theta);
    return 0.5 * ((p->alpha + p->beta_s * s * s) * phidot * phidot
                  + 2.0 * p->gamma * c * phidot * thetadot
                  + p->beta * thetadot * thetadot)
           + p->delta * c;
}

double fu_model_p_phi(const fu_params *p, double phidot, double theta,
                      double thetadot)
{
    const double s = sin(theta), c = cos(theta);
    return (p->alpha + p->beta_s * s * s) * phidot + p->gamma * c * thetadot;
}

double fu_model_hold_torque(const fu_params *p, double phidot, double theta,
                            double thetadot, double tau_theta)
{
    /* numerator of phiddot in eq. (24) (general form, fu_model_accel)
     * without the beta*tau_phi term */
    const double b = p->beta, bs = p->beta_s, g = p->gamma;
    const double s = sin(theta), c = cos(theta);
    const double rest = bs * g * (s * s - 1.0) * s * phidot * phidot
                        - 2.0 * b * bs * c * s * phidot * thetadot
                        + b * g * s * thetadot * thetadot
                        - g * p->delta * c * s
                        - g * c * tau_theta;
    return -rest / b;
}

/* second row of (18) with phidot = phiddot = 0, from sin(theta); beta_s
 * does not enter: it multiplies phidot^2 there */
static double stuck_thetaddot(const fu_params *p, double sin_theta,
                              double tau_theta)
{
    return (p->delta * sin_theta + tau_theta) / p->beta;
}

double fu_model_stuck_thetaddot(const fu_params *p, double theta,
                                double tau_theta)
{
    return stuck_thetaddot(p, sin(theta), tau_theta);
}

double fu_model_stick_torque(const fu_params *p, double theta, double thetadot,
                             double tau_u, double tau_theta)
{
    /* first row of (18) with phidot = phiddot = 0 (MODEL.md); sin(theta)
     * once (this runs for every row and root check of a stuck arm). beta_s
     * does not enter: its terms there carry phidot or phiddot */
    const double s = sin(theta), c = cos(theta);
    const double thetaddot = stuck_thetaddot(p, s, tau_theta);
    return tau_u - p->gamma * c * thetaddot
           + p->gamma * s * thetadot * thetadot;
}
