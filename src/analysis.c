/* Equilibria, linearisation and state-feedback design of the Furuta
 * pendulum (see furuta/analysis.h; MODEL.md eqs. (25)-(41)). */
#include "furuta/analysis.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "furuta/linalg.h"

#include "mathconst.h"
#include "names.h"

void fu_analysis_x0(fu_about about, double x0[4])
{
    x0[FU_Y_PHI] = x0[FU_Y_PHIDOT] = x0[FU_Y_THETADOT] = 0.0;
    x0[FU_Y_THETA] = about == FU_ABOUT_HANGING ? FU_PI : 0.0;
}

/* ---- equilibria ------------------------------------------------------------ */

const char *fu_analysis_eq_kind_name(fu_eq_kind kind)
{
    static const char *const kind_names[] = {
        [FU_EQ_HANGING] = "hanging",
        [FU_EQ_UPRIGHT] = "upright",
        [FU_EQ_SPINNING] = "spinning",
    };
    static const fu_names kinds = FU_NAMES(kind_names);
    return fu_names_of(&kinds, (int)kind);
}

double fu_analysis_spin_threshold(const fu_params *p)
{
    /* infinite for beta_s = 0: no spinning equilibrium */
    return sqrt(p->delta / fabs(p->beta_s));
}

int fu_analysis_equilibria(const fu_params *p, double phidot0,
                           fu_equilibrium eq[4])
{
    int n = 0;
    eq[n++] = (fu_equilibrium){ FU_EQ_HANGING, phidot0, FU_PI };
    eq[n++] = (fu_equilibrium){ FU_EQ_UPRIGHT, phidot0, 0.0 };
    /* eq. (26) of the general model: cos(theta0) = -delta / (beta_s
     * phidot0^2), |.| <= 1. beta_s > 0 (every physical pendulum): the
     * pendulum flung outwards below the horizontal, theta0 = pi -
     * arccos(delta / (beta_s phidot0^2)); beta_s < 0 (a lumped set only):
     * above it, theta0 = arccos(delta / (-beta_s phidot0^2)); beta_s = 0:
     * none. At the threshold itself (phidot0 = sqrt(delta/|beta_s|)
     * rounded) the ratio may come out a few ulps above 1. */
    if (p->beta_s == 0.0)
        return n;
    double ratio = p->delta / (fabs(p->beta_s) * phidot0 * phidot0);
    if (ratio > 1.0 && ratio <= 1.0 + 4 * DBL_EPSILON)
        ratio = 1.0;
    if (ratio <= 1.0) {
        const double theta0 = p->beta_s > 0.0 ? FU_PI - acos(ratio)
                                              : acos(ratio);
        eq[n++] = (fu_equilibrium){ FU_EQ_SPINNING, phidot0, theta0 };
        if (theta0 < FU_PI && theta0 > 0.0)
            eq[n++] = (fu_equilibrium){ FU_EQ_SPINNING, phidot0, -theta0 };
    }
    return n;
}

double fu_analysis_eq25_residual(const fu_params *p, double phidot0,
                                 double theta)
{
    return sin(theta) * (p->beta_s * cos(theta) * phidot0 * phidot0
                         + p->delta);
}

/* ---- linearisation ---------------------------------------------------------- */

double fu_analysis_omega(const fu_params *p)
{
    const double k = p->alpha * p->beta - p->gamma * p->gamma;
    return sqrt(p->alpha * p->delta / k);
}

void fu_analysis_linearize(const fu_params *p, fu_about about,
                           fu_linear *lin)
{
    /* beta_s does not enter: about theta = 0 or pi at rest, every term of
     * eq. (24) that holds it carries sin^2(theta), phidot^2 or phidot
     * thetadot, whose derivatives vanish there */
    const double k = p->alpha * p->beta - p->gamma * p->gamma;
    /* upright: theta'' gains +alpha delta/k theta, hanging -; the coupling
     * through cos(theta) flips the sign of the gamma entries of B */
    const double sgn = about == FU_ABOUT_HANGING ? -1.0 : 1.0;
    memset(lin, 0, sizeof *lin);
    lin->a[0 * 4 + 1] = 1.0;
    lin->a[1 * 4 + 2] = -p->delta * p->gamma / k;      /* eqs. (31), (33) */
    lin->a[2 * 4 + 3] = 1.0;
    lin->a[3 * 4 + 2] = sgn * p->alpha * p->delta / k;
    lin->b[1 * 2 + 0] = p->beta / k;
    lin->b[1 * 2 + 1] = -sgn * p->gamma / k;
    lin->b[3 * 2 + 0] = -sgn * p->gamma / k;
    lin->b[3 * 2 + 1] = p->alpha / k;
}

/* The right-hand side of eq. (24) as a first-order system. */
static void rhs(const fu_params *p, const double x[4], const double u[2],
                double f[4])
{
    f[FU_Y_PHI] = x[FU_Y_PHIDOT];
    f[FU_Y_THETA] = x[FU_Y_THETADOT];
    fu_model_accel(p, x[FU_Y_PHIDOT], x[FU_Y_THETA], x[FU_Y_THETADOT], u[0],
                   u[1], &f[FU_Y_PHIDOT], &f[FU_Y_THETADOT]);
}

/* Central difference of rhs in component j of the joint vector (x, u)
 * with step h: the points are rounded, and the quotient uses the distance
 * between them as it is represented. */
static void central(const fu_params *p, const double x0[4],
                    const double u0[2], int j, double h, double d[4])
{
    double xp[6], xm[6], fp[4], fm[4];
    memcpy(xp, x0, FU_NSTATE * sizeof *xp);
    memcpy(xp + FU_NSTATE, u0, 2 * sizeof *xp);
    memcpy(xm, xp, sizeof xm);
    xp[j] += h;
    xm[j] -= h;
    rhs(p, xp, xp + FU_NSTATE, fp);
    rhs(p, xm, xm + FU_NSTATE, fm);
    const double dist = xp[j] - xm[j];
    for (int i = 0; i < 4; i++)
        d[i] = (fp[i] - fm[i]) / dist;
}

/* Ridders' method (Numerical Recipes' dfridr) for the derivative of the
 * four components of rhs in component j: central differences at steps
 * h0, h0/2, h0/4, ..., extrapolated to h = 0 by a Neville tableau
 * (Richardson: each column removes the next even power of h), keeping for
 * each component the entry with the smallest error estimate, and stopping
 * once the estimates grow by SAFE (rounding has taken over). */
#define RIDDERS_LEVELS 24
#define RIDDERS_SAFE 2.0
static void ridders(const fu_params *p, const double x0[4],
                    const double u0[2], int j, double h0, double ans[4])
{
    double tab[RIDDERS_LEVELS][RIDDERS_LEVELS][4];
    double err[4];
    int done[4] = { 0, 0, 0, 0 };
    double h = h0;
    central(p, x0, u0, j, h, tab[0][0]);
    for (int c = 0; c < 4; c++) {
        ans[c] = tab[0][0][c];
        err[c] = INFINITY;
    }
    for (int i = 1; i < RIDDERS_LEVELS; i++) {
        h /= 2.0;
        central(p, x0, u0, j, h, tab[0][i]);
        double fac = 4.0;
        for (int m = 1; m <= i; m++, fac *= 4.0)
            for (int c = 0; c < 4; c++) {
                tab[m][i][c] = (tab[m - 1][i][c] * fac - tab[m - 1][i - 1][c])
                               / (fac - 1.0);
                const double e = fmax(fabs(tab[m][i][c] - tab[m - 1][i][c]),
                                      fabs(tab[m][i][c]
                                           - tab[m - 1][i - 1][c]));
                if (!done[c] && e <= err[c]) {
                    err[c] = e;
                    ans[c] = tab[m][i][c];
                }
            }
        int all = 1;
        for (int c = 0; c < 4; c++) {
            if (fabs(tab[i][i][c] - tab[i - 1][i - 1][c])
                >= RIDDERS_SAFE * err[c])
                done[c] = 1;
            all &= done[c];
        }
        if (all)
            break;
    }
}

/* The first step of Ridders' method for component j: within the radius
 * in which f is well approximated by its Taylor series. f is a polynomial
 * of degree <= 2 in phidot, thetadot and the torques, so there any step
 * would do; in theta, den = k + (beta beta_s + gamma^2) sin^2(theta)
 * vanishes at a complex distance ~ sqrt(k / |beta beta_s + gamma^2|) from
 * the real axis, which is the length over which f changes when k is
 * small. */
static double first_step(const fu_params *p, int j, double xj)
{
    if (j != 2)
        return 0.25 * fmax(1.0, fabs(xj));
    const double k = p->alpha * p->beta - p->gamma * p->gamma;
    const double b2g2 = fabs(p->beta * p->beta_s + p->gamma * p->gamma);
    return 0.25 * fmin(1.0, sqrt(k / b2g2));
}

void fu_analysis_jacobian(const fu_params *p, const double x0[4],
                          const double u0[2], fu_linear *lin)
{
    for (int j = 0; j < 6; j++) {
        const double xj = j < 4 ? x0[j] : u0[j - 4];
        double d[4];
        ridders(p, x0, u0, j, first_step(p, j, xj), d);
        for (int i = 0; i < 4; i++) {
            if (j < 4)
                lin->a[i * 4 + j] = d[i];
            else
                lin->b[i * 2 + (j - 4)] = d[i];
        }
    }
}

/* ---- poles -------------------------------------------------------------------- */

const char *fu_analysis_check_poles(const fu_pole_spec *ps)
{
    const double v[4] = { ps->omega1, ps->zeta1, ps->omega2, ps->zeta2 };
    for (int i = 0; i < 4; i++)
        if (!isfinite(v[i]))
            return "omega1, zeta1, omega2, zeta2 must be finite";
    if (!(ps->omega1 > 0.0) || !(ps->omega2 > 0.0))
        return "omega1 and omega2 must be > 0";
    if (!(ps->zeta1 >= 0.0) || !(ps->zeta2 >= 0.0))
        return "zeta1 and zeta2 must be >= 0 (a negative zeta asks for an "
               "unstable closed loop)";
    return NULL;
}

/* The roots of s^2 + 2 zeta omega s + omega^2, the + one first. */
static void quadratic_roots(double omega, double zeta, double re[2],
                            double im[2])
{
    if (zeta < 1.0) {
        re[0] = re[1] = -zeta * omega;
        im[0] = omega * sqrt((1.0 - zeta) * (1.0 + zeta));
        im[1] = -im[0];
    } else {
        /* the larger root without cancellation, the other from the product
         * omega^2 */
        const double big = -omega * (zeta + sqrt((zeta - 1.0) * (zeta + 1.0)));
        re[0] = omega * omega / big;
        re[1] = big;
        im[0] = im[1] = 0.0;
    }
}

void fu_analysis_poles(const fu_pole_spec *ps, double re[4], double im[4])
{
    quadratic_roots(ps->omega1, ps->zeta1, re, im);
    quadratic_roots(ps->omega2, ps->zeta2, re + 2, im + 2);
}

/* z = e^{s h} and w = (z - 1)/h for the roots of fu_analysis_poles; each
 * conjugate pair is mapped once so that the images are exact conjugates
 * too, and z - 1 is formed without cancellation (expm1, and
 * cos x - 1 = -2 sin^2(x/2)). */
static void map_poles(const fu_pole_spec *ps, double h, double zre[4],
                      double zim[4], double wre[4], double wim[4])
{
    double re[4], im[4];
    fu_analysis_poles(ps, re, im);
    for (int k = 0; k < 4; k++) {
        const int partner = k % 2 == 1 && im[k] != 0.0;
        const double a = re[k] * h, b = (partner ? im[k - 1] : im[k]) * h;
        const double sb = sin(b / 2.0);
        const double zr = exp(a) * cos(b);
        const double zi = exp(a) * sin(b);
        const double wr = (expm1(a) * cos(b) - 2.0 * sb * sb) / h;
        const double wi = zi / h;
        zre[k] = zr;
        zim[k] = partner ? -zi : zi;
        if (wre != NULL) {
            wre[k] = wr;
            wim[k] = partner ? -wi : wi;
        }
    }
}

void fu_analysis_poles_discrete(const fu_pole_spec *ps, double h,
                                double re[4], double im[4])
{
    map_poles(ps, h, re, im, NULL, NULL);
}

/* ---- gains -------------------------------------------------------------------- */

static int check_design(const fu_params *p, const fu_pole_spec *ps,
                        fu_error *err)
{
    const char *why = fu_analysis_check_poles(ps);
    if (why != NULL)
        return fu_error_set(err, "%s", why);
    if (p->gamma == 0.0)
        return fu_error_set(err, "gamma = 0: the arm torque does not reach "
                            "the pendulum, which is then not controllable");
    return 0;
}

int fu_analysis_gains(const fu_params *p, fu_about about,
                      const fu_pole_spec *ps, double l[4], fu_error *err)
{
    if (check_design(p, ps, err) != 0)
        return -1;
    /* eqs. (40)/(41), shared with the scenario loader's designed gains */
    fu_control_design(p, about, ps->omega1, ps->zeta1, ps->omega2, ps->zeta2,
                      l);
    return 0;
}

/* Column tau_phi of b. */
static void input_column(const fu_linear *lin, double b[4])
{
    for (int i = 0; i < 4; i++)
        b[i] = lin->b[i * 2];
}

int fu_analysis_gains_placed(const fu_params *p, fu_about about,
                             const fu_pole_spec *ps, double l[4],
                             fu_error *err)
{
    if (check_design(p, ps, err) != 0)
        return -1;
    fu_linear lin;
    double b[4], re[4], im[4], c[5];
    fu_analysis_linearize(p, about, &lin);
    input_column(&lin, b);
    fu_analysis_poles(ps, re, im);
    if (fu_linalg_poly_from_roots(4, re, im, c) != 0
        || fu_linalg_place(4, lin.a, b, c, l) != 0)
        return fu_error_set(err, "pole placement failed: (A, B) is not "
                            "controllable to working precision");
    return 0;
}

int fu_analysis_zoh(const fu_params *p, fu_about about, double h,
                    double phi[16], double gamma[4], fu_error *err)
{
    fu_linear lin;
    double b[4];
    if (!(h > 0.0) || !isfinite(h))
        return fu_error_set(err, "the sampling period must be finite and "
                            "> 0, not %.17g", h);
    fu_analysis_linearize(p, about, &lin);
    input_column(&lin, b);
    if (fu_linalg_zoh(4, 1, lin.a, b, h, phi, gamma) != 0)
        return fu_error_set(err, "period %.17g: e^(A h) overflows", h);
    return 0;
}

int fu_analysis_gains_discrete(const fu_params *p, fu_about about,
                               const fu_pole_spec *ps, double h, double l[4],
                               fu_error *err)
{
    double phi[16], gam[4], psi[16], g[4];
    double zre[4], zim[4], wre[4], wim[4], c[5];
    if (check_design(p, ps, err) != 0
        || fu_analysis_zoh(p, about, h, phi, gam, err) != 0)
        return -1;
    /* the delta form: Psi = (Phi - I)/h, Gamma/h, poles (z - 1)/h */
    for (int i = 0; i < 16; i++)
        psi[i] = (phi[i] - (i % 5 == 0 ? 1.0 : 0.0)) / h;
    for (int i = 0; i < 4; i++)
        g[i] = gam[i] / h;
    map_poles(ps, h, zre, zim, wre, wim);
    if (fu_linalg_poly_from_roots(4, wre, wim, c) != 0
        || fu_linalg_place(4, psi, g, c, l) != 0)
        return fu_error_set(err, "period %.17g: the sampled system is not "
                            "controllable to working precision", h);
    return 0;
}

int fu_analysis_closed_loop(const double m[16], const double b[4],
                            const double l[4], double re[4], double im[4])
{
    double cl[16];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            cl[i * 4 + j] = m[i * 4 + j] - b[i] * l[j];
    return fu_linalg_eig(4, cl, re, im);
}

/* ---- the design with its checks ------------------------------------------- */

/* max_k |c_k - w_k| rho^(k-4) for the polynomial of the matrix m and the
 * one with roots (re, im), rho the largest |root|. */
static double poly_error(const double m[16], const double re[4],
                         const double im[4])
{
    double c[5], w[5], rho = 0.0, worst = 0.0;
    fu_linalg_charpoly(4, m, c);
    if (fu_linalg_poly_from_roots(4, re, im, w) != 0)
        return INFINITY;
    for (int k = 0; k < 4; k++)
        rho = fmax(rho, hypot(re[k], im[k]));
    if (!(rho > 0.0))
        rho = 1.0;
    for (int k = 0; k < 4; k++) {
        const double e = fabs(c[k] - w[k]) * pow(rho, k - 4);
        worst = isnan(e) ? INFINITY : fmax(worst, e);
    }
    return worst;
}

/* Orders (gre, gim) as perm pairs them with the wanted roots. */
static void apply_perm(const int perm[4], double gre[4], double gim[4])
{
    double r[4], i[4];
    for (int k = 0; k < 4; k++) {
        r[k] = gre[perm[k]];
        i[k] = gim[perm[k]];
    }
    memcpy(gre, r, sizeof r);
    memcpy(gim, i, sizeof i);
}

static double rel_diff(double got, double want)
{
    if (got == want)
        return 0.0;
    return want != 0.0 ? (got - want) / fabs(want) : copysign(INFINITY,
                                                              got - want);
}

static int design_continuous(const fu_params *p, fu_design *d, fu_error *err)
{
    fu_linear lin;
    double b[4], cl[16];
    int perm[4];
    if (fu_analysis_gains(p, d->about, &d->ps, d->l, err) != 0
        || fu_analysis_gains_placed(p, d->about, &d->ps, d->l_placed, err)
               != 0)
        return -1;
    d->placed_rel_diff = 0.0;
    for (int j = 0; j < 4; j++)
        d->placed_rel_diff = fmax(d->placed_rel_diff,
                                  fabs(rel_diff(d->l_placed[j], d->l[j])));
    fu_analysis_linearize(p, d->about, &lin);
    input_column(&lin, b);
    fu_analysis_poles(&d->ps, d->s_re, d->s_im);
    if (fu_analysis_closed_loop(lin.a, b, d->l, d->cl_re, d->cl_im) != 0)
        return fu_error_code_set(err, FU_ERR_SOLVER, "the eigenvalues "
                                 "of A - B L did not converge");
    d->cl_err = fu_linalg_match_roots(4, d->s_re, d->s_im, d->cl_re,
                                      d->cl_im, perm);
    apply_perm(perm, d->cl_re, d->cl_im);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            cl[i * 4 + j] = lin.a[i * 4 + j] - b[i] * d->l[j];
    d->cl_poly_err = poly_error(cl, d->s_re, d->s_im);
    return 0;
}

static int design_discrete(const fu_params *p, fu_design *d, fu_error *err)
{
    double phi[16], gam[4], w[16], wre[4], wim[4];
    int perm[4];
    const double h = d->h;
    if (fu_analysis_gains_discrete(p, d->about, &d->ps, h, d->ld, err) != 0
        || fu_analysis_zoh(p, d->about, h, phi, gam, err) != 0)
        return -1;
    d->max_rel_diff = 0.0;
    for (int j = 0; j < 4; j++) {
        d->rel_diff[j] = rel_diff(d->ld[j], d->l[j]);
        d->max_rel_diff = fmax(d->max_rel_diff, fabs(d->rel_diff[j]));
    }
    map_poles(&d->ps, h, d->z_re, d->z_im, wre, wim);
    if (fu_analysis_closed_loop(phi, gam, d->ld, d->zcl_re, d->zcl_im) != 0)
        return fu_error_code_set(err, FU_ERR_SOLVER, "the eigenvalues "
                                 "of Phi - Gamma L did not converge");
    d->zcl_err = fu_linalg_match_roots(4, d->z_re, d->z_im, d->zcl_re,
                                       d->zcl_im, perm);
    apply_perm(perm, d->zcl_re, d->zcl_im);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            w[i * 4 + j] = (phi[i * 4 + j] - gam[i] * d->ld[j]
                            - (i == j ? 1.0 : 0.0)) / h;
    d->zcl_poly_err = poly_error(w, wre, wim);
    return 0;
}

int fu_analysis_design(const fu_params *p, fu_about about,
                       const fu_pole_spec *ps, double h, fu_design *d,
                       fu_error *err)
{
    memset(d, 0, sizeof *d);
    d->about = about;
    d->ps = *ps;
    d->h = h;
    if (design_continuous(p, d, err) != 0)
        return -1;
    return h == 0.0 ? 0 : design_discrete(p, d, err);
}
