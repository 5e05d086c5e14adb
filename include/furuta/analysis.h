/* Analysis of the model: equilibria (eqs. 25-26), linearisation (30-35),
 * state-feedback gains (36-41) and their zero-order-hold discrete-time
 * counterpart (../shared/MODEL.md, "Equilibria", "Linearisation", "Linear
 * state feedback").
 *
 * Everything is about the frictionless model of eq. (24) with the lumped
 * parameters alpha..delta: friction and the pendulum joint damping b_theta
 * are not part of the linear model, as in the report. State
 * x = (phi, phidot, theta, thetadot), inputs u = (tau_phi, tau_theta); the
 * feedback law tau_phi = -L (x - x0) drives the arm joint only. Matrices are
 * row-major (furuta/linalg.h). Nothing prints; fallible functions return 0
 * or -1 and fill an fu_error. */
#ifndef FURUTA_ANALYSIS_H
#define FURUTA_ANALYSIS_H

#include "furuta/control.h"
#include "furuta/error.h"
#include "furuta/model.h"

/* fu_about (upright: x0 = (0, 0, 0, 0), hanging: x0 = (0, 0, pi, 0)) and
 * its names (fu_control_about_name, fu_control_about_parse) are those of the
 * feedback controller, furuta/control.h. */

/* x0 of the equilibrium `about`. */
void fu_analysis_x0(fu_about about, double x0[4]);

/* ---- equilibria, eqs. (25)-(26) ---- */

typedef enum fu_eq_kind {
    FU_EQ_HANGING,    /* theta = pi */
    FU_EQ_UPRIGHT,    /* theta = 0 */
    FU_EQ_SPINNING    /* cos(theta) = -delta / (beta_s phidot^2) */
} fu_eq_kind;

/* "hanging", "upright" or "spinning". */
const char *fu_analysis_eq_kind_name(fu_eq_kind kind);

typedef struct fu_equilibrium {
    fu_eq_kind kind;
    double phidot;    /* the arm's steady speed phidot0 */
    double theta;     /* in (-pi, pi] */
} fu_equilibrium;

/* sqrt(delta / |beta_s|): the least |phidot0| with a spinning equilibrium
 * (infinite when beta_s = 0). */
double fu_analysis_spin_threshold(const fu_params *p);

/* The equilibria with the arm spinning steadily at phidot0 (thetadot = 0,
 * no torque), in this order: hanging (theta = pi), upright (theta = 0) and,
 * when |phidot0| >= sqrt(delta/|beta_s|), the spinning pair of eq. (26),
 * cos(theta0) = -delta / (beta_s phidot0^2): for beta_s > 0
 * theta0 = pi - arccos(delta / (beta_s phidot0^2)), for beta_s < 0 (lumped
 * sets only) theta0 = arccos(delta / (-beta_s phidot0^2)), and its mirror
 * image -theta0 (which solves eq. (25) as well: sin(theta) changes sign,
 * cos does not; the pendulum is flung out to either side). At the
 * threshold exactly the pair coincides with hanging (upright for
 * beta_s < 0) and one spinning entry (theta = pi, or 0) is given.
 * Fills eq[0..n-1] and returns n (2, 3 or 4). */
int fu_analysis_equilibria(const fu_params *p, double phidot0,
                           fu_equilibrium eq[4]);

/* The left-hand side of eq. (25), sin(theta) (beta_s cos(theta) phidot0^2 +
 * delta): zero at an equilibrium. */
double fu_analysis_eq25_residual(const fu_params *p, double phidot0,
                                 double theta);

/* ---- linearisation, eqs. (30)-(35) ---- */

/* dx/dt = a x + b u about an equilibrium: a 4 x 4, b 4 x 2 (columns
 * tau_phi, tau_theta). */
typedef struct fu_linear {
    double a[16];
    double b[8];
} fu_linear;

/* The closed forms: eq. (31) about upright, (33) about hanging
 * (MODEL.md, "Linearisation"). */
void fu_analysis_linearize(const fu_params *p, fu_about about,
                           fu_linear *lin);

/* A numerical Jacobian of the right-hand side of eq. (24),
 * f(x, u) = (phidot, phiddot, thetadot, thetaddot), about the state x0 and
 * input u0 (any point, not only an equilibrium), by Ridders' method:
 * central differences at steps h0, h0/2, h0/4, ... extrapolated to h = 0
 * (Richardson) until the error estimate stops falling. h0 is a quarter of
 * max(1, |x0_j|), in theta of min(1, sqrt(k / |beta beta_s + gamma^2|)), the
 * length over which f varies when the mass matrix is nearly singular. About
 * upright and hanging it agrees with the closed forms to a few ulps (about
 * 1e-15 relative, normwise). */
void fu_analysis_jacobian(const fu_params *p, const double x0[4],
                          const double u0[2], fu_linear *lin);

/* sqrt(alpha delta / k), k = alpha beta - gamma^2: the eigenvalues are
 * {0, 0, +-omega} upright and {0, 0, +-i omega} hanging (eq. (34)). */
double fu_analysis_omega(const fu_params *p);

/* ---- state feedback, eqs. (36)-(41) ---- */

/* The wanted closed-loop characteristic polynomial
 * (s^2 + 2 zeta1 omega1 s + omega1^2)(s^2 + 2 zeta2 omega2 s + omega2^2). */
typedef struct fu_pole_spec {
    double omega1, zeta1, omega2, zeta2;
} fu_pole_spec;

/* NULL when ps is a usable design (every value finite, omega1, omega2 > 0,
 * zeta1, zeta2 >= 0), else a static string saying why not. */
const char *fu_analysis_check_poles(const fu_pole_spec *ps);

/* The four roots of the polynomial of ps: for each factor, with zeta < 1
 * the pair -zeta omega +- i omega sqrt(1 - zeta^2) (+ first), with zeta = 1
 * the double root -omega, with zeta > 1 the two real roots. Conjugates are
 * exact. */
void fu_analysis_poles(const fu_pole_spec *ps, double re[4], double im[4]);

/* The same mapped to discrete time, z = e^{s h}, for a period h > 0. */
void fu_analysis_poles_discrete(const fu_pole_spec *ps, double h,
                                double re[4], double im[4]);

/* The gains of eq. (40) (upright) or (41) (hanging), as printed in MODEL.md
 * (with its errata): l = (l_phi, l_phidot, l_theta, l_thetadot), for the
 * law tau_phi = -l (x - x0). Returns -1 when ps is not usable or gamma = 0
 * (the arm torque does not reach the pendulum: not controllable). */
int fu_analysis_gains(const fu_params *p, fu_about about,
                      const fu_pole_spec *ps, double l[4], fu_error *err);

/* The same gains by numerical pole placement (Ackermann's formula on
 * (A, B[:, tau_phi])): an independent check of eqs. (40)/(41). */
int fu_analysis_gains_placed(const fu_params *p, fu_about about,
                             const fu_pole_spec *ps, double l[4],
                             fu_error *err);

/* Zero-order hold of (A, B[:, tau_phi]) over the period h:
 * phi = e^{A h}, gamma = int_0^h e^{A s} ds B[:, tau_phi]. */
int fu_analysis_zoh(const fu_params *p, fu_about about, double h,
                    double phi[16], double gamma[4], fu_error *err);

/* The discrete-time design for sampling with period h > 0: ZOH, the poles
 * of ps mapped by z = e^{s h}, gains by pole placement so that the
 * eigenvalues of Phi - Gamma l are those z. The placement is done in the
 * delta form (Middleton and Goodwin): with Psi = (Phi - I)/h,
 * Phi - Gamma l = I + h (Psi - (Gamma/h) l), so l places the eigenvalues of
 * (Psi, Gamma/h) at (z - 1)/h. The result is the same l, but the
 * controllability matrix of (Psi, Gamma/h) is as well conditioned as that
 * of (A, B) instead of degrading like 1/h^3 as that of (Phi, Gamma) does.
 * Returns -1 when the sampled pair is not controllable at this period (for
 * instance h a multiple of pi/omega about hanging). */
int fu_analysis_gains_discrete(const fu_params *p, fu_about about,
                               const fu_pole_spec *ps, double h, double l[4],
                               fu_error *err);

/* The eigenvalues of m - b l (m 4 x 4, b 4 entries, l 4 entries), sorted
 * as fu_linalg_eig sorts them. Returns -1 when the QR iteration fails. */
int fu_analysis_closed_loop(const double m[16], const double b[4],
                            const double l[4], double re[4], double im[4]);

/* A whole design with its checks, as `furuta-sim gains` prints it. */
typedef struct fu_design {
    fu_about about;
    fu_pole_spec ps;
    double h;                   /* 0: continuous only */
    /* continuous */
    double l[4];                /* eqs. (40)/(41) */
    double l_placed[4];         /* Ackermann on (A, B[:, tau_phi]) */
    double placed_rel_diff;     /* max_j |l_placed_j - l_j| / |l_j| */
    double s_re[4], s_im[4];    /* the wanted poles */
    double cl_re[4], cl_im[4];  /* eig(A - B l), paired with s */
    double cl_err;              /* max |eig - s| / |s| */
    double cl_poly_err;         /* characteristic polynomial, scaled */
    /* discrete, when h > 0 */
    double ld[4];               /* the ZOH design */
    double rel_diff[4];         /* (ld_j - l_j) / |l_j| */
    double max_rel_diff;        /* max_j |rel_diff_j| */
    double z_re[4], z_im[4];    /* the wanted poles, z = e^{s h} */
    double zcl_re[4], zcl_im[4];/* eig(Phi - Gamma ld), paired with z */
    double zcl_err;             /* max |eig - z| / |z| */
    double zcl_poly_err;        /* polynomial of (Phi - Gamma ld - I)/h */
} fu_design;

/* Fills d for the design ps about `about`, with the discrete design when
 * h != 0 (h must then be finite and > 0). The polynomial errors compare the closed loop's characteristic
 * polynomial with the wanted one in the variable scaled by rho, the largest
 * |root| (s / rho, resp. ((z - 1)/h) / rho): max_k |c_k - w_k| rho^(k-4).
 * Unlike the eigenvalue errors they stay near 1e-15 when poles are
 * repeated, where the closed loop's eigenvalues are ill-conditioned (a
 * double root moves by ~ sqrt(eps)). Returns -1 as the gain functions do. */
int fu_analysis_design(const fu_params *p, fu_about about,
                       const fu_pole_spec *ps, double h, fu_design *d,
                       fu_error *err);

#endif
