/* Controllers and the spinning equilibrium, against closed forms and
 * independent computations (no stored data):
 * (1) a small free oscillation about hanging has the period 2 pi / w0 of
 *     the eigenvalues +-i w0, w0 = sqrt(alpha delta / k), k = alpha beta -
 *     gamma^2 (eqs. 33-34);
 * (2) the spinning equilibrium of eq. (26) stays put over a short horizon;
 * (3) balancing with the gains of eqs. (40)/(41), upright and hanging,
 *     with and without pendulum damping: the gains are 50-digit ones
 *     computed independently, the closed loop A - B L (A, B typed from
 *     eqs. 31/33) has the requested poles, and the run follows the
 *     linear closed loop of the independent gains (integrated here by RK4
 *     in long double) from a small deviation;
 * (4) the sampled controller's torque is constant between sampling
 *     instants and changes only at multiples of the period;
 * (5) a continuous saturated controller never exceeds its limit, and its
 *     saturation corners are events where u_raw = limit;
 * (6) swing-up reaches upright (a catch event) and holds it, |tau_u| never
 *     above the limit;
 * (7) with a DC motor every row has tau_u = k_t (u - k_m phidot) / R_m and
 *     |u| <= u_max;
 * (8) every controller runs with every friction model, with a mode column
 *     that agrees with phidot. */
#include "record.h"

#include <string.h>

static double w0_of(const fu_params *p)
{
    const double k = p->alpha * p->beta - p->gamma * p->gamma;
    return sqrt(p->alpha * p->delta / k);
}

static void test_hanging_period(void)
{
    fu_scenario sc = base_scenario();
    const double eps = 1e-4;
    sc.y0[2] = PI + eps;
    sc.t_end = 10.0;
    sc.dt = 1e-3;
    recording r;
    if (run(&sc, &r, "hanging oscillation") == 0) {
        /* upward zero crossings of theta - pi, linearly interpolated */
        double first = -1, last = -1;
        int n = 0;
        for (size_t i = 1; i < r.nrows; i++) {
            const double a = r.rows[i - 1].y[2] - PI, b = r.rows[i].y[2] - PI;
            if (a < 0 && b >= 0) {
                const double tc = r.rows[i - 1].t
                                  + (r.rows[i].t - r.rows[i - 1].t) * a / (a - b);
                if (first < 0)
                    first = tc;
                last = tc;
                n++;
            }
        }
        const double period = (last - first) / (n - 1);
        const double want = 2 * PI / w0_of(&sc.p);
        printf("(1) hanging: period %.12g over %d cycles, 2 pi / w0 = %.12g "
               "(w0 = %.6g rad/s)\n", period, n - 1, want, w0_of(&sc.p));
        CHECK(n > 5);
        /* linear interpolation of crossings at dt = 1e-3 is good to ~1e-7 */
        CHECK_CLOSE(period, want, 1e-6, 0);
    }
    rec_free(&r);
}

static void test_spinning(void)
{
    fu_scenario sc = base_scenario();
    const double w = 8.0;
    const double theta0 = PI - acos(sc.p.delta / (sc.p.beta * w * w));
    sc.y0[1] = w;
    sc.y0[2] = theta0;
    sc.t_end = 2.0;
    recording r;
    if (run(&sc, &r, "spinning equilibrium") == 0) {
        double worst = 0;
        for (size_t i = 0; i < r.nrows; i++) {
            worst = fmax(worst, fabs(r.rows[i].y[2] - theta0));
            worst = fmax(worst, fabs(r.rows[i].y[1] - w) / w);
            worst = fmax(worst, fabs(r.rows[i].y[3]));
        }
        printf("(2) spinning at %g rad/s, theta0 = %.17g: largest departure "
               "%.3g over %g s\n", w, theta0, worst, sc.t_end);
        CHECK(worst < 1e-8);
        CHECK_CLOSE(r.rows[r.nrows - 1].y[0], w * sc.t_end, 1e-10, 0);
        check_row_count(&sc, &r, "spinning equilibrium");
    }
    rec_free(&r);
}

/* x' = M x by classical RK4 in long double, n steps of h. */
static void rk4(long double M[4][4], long double x[4], long double h, long n)
{
    for (long s = 0; s < n; s++) {
        long double k[4][4], tmp[4];
        for (int stage = 0; stage < 4; stage++) {
            const long double c = stage == 0 ? 0 : stage == 3 ? 1 : 0.5L;
            for (int i = 0; i < 4; i++)
                tmp[i] = x[i] + (stage ? c * h * k[stage - 1][i] : 0);
            for (int i = 0; i < 4; i++) {
                k[stage][i] = 0;
                for (int j = 0; j < 4; j++)
                    k[stage][i] += M[i][j] * tmp[j];
            }
        }
        for (int i = 0; i < 4; i++)
            x[i] += h / 6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
    }
}

static fu_scenario feedback_scenario(void)
{
    fu_scenario sc = base_scenario();
    sc.in.type = FU_INPUT_FEEDBACK;
    sc.ctl.law = FU_LAW_FEEDBACK;
    sc.ctl.about = FU_ABOUT_UPRIGHT;
    fu_control_design(&sc.p, FU_ABOUT_UPRIGHT, 10, 0.7, 5, 0.9, sc.ctl.L);
    return sc;
}

/* det(sI - M) = s^4 + c[3] s^3 + c[2] s^2 + c[1] s + c[0], by
 * Faddeev-LeVerrier. */
static void charpoly4(long double M[4][4], long double c[4])
{
    long double Mk[4][4] = {{0}}, next = 1;   /* M_0 = 0, c_4 = 1 */
    for (int k = 1; k <= 4; k++) {
        long double P[4][4], tr = 0;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                long double sum = 0;
                for (int q = 0; q < 4; q++)
                    sum += M[i][q] * Mk[q][j];
                P[i][j] = sum + (i == j ? next : 0);
            }
        memcpy(Mk, P, sizeof Mk);
        for (int i = 0; i < 4; i++)
            for (int q = 0; q < 4; q++)
                tr += M[i][q] * Mk[q][i];
        next = c[4 - k] = -tr / k;
    }
}

/* One balancing case: the design's poles, the pendulum damping, and the
 * gains of that design computed independently in 50-digit arithmetic
 * (printed to 20 digits) by
 * tests/analytic/gains50.py (mpmath: the L for which det(sI - A + B L),
 * affine in L, equals the wanted polynomial, solved as a 4 x 4 linear
 * system; A, B of MODEL.md eqs. (31)/(33) for the Lund rig; neither
 * eqs. (40)/(41) nor pole placement by the code under test). */
typedef struct balance_case {
    fu_about about;
    double w1, zeta1, w2, zeta2;
    double b_theta;
    long double L50[4];
} balance_case;

#define L50_UPRIGHT {-1.7452160656587863711e-1L, -8.7260803282939318555e-2L, \
                     -1.0914492717931648768L, -1.9927523038913425188e-1L}
#define L50_HANGING {1.4136250131836169606e-1L, 5.3403611609158862956e-2L, \
                     1.3548980884661028398e-1L, -3.0255930907385913445e-2L}

static const balance_case balance_cases[] = {
    {FU_ABOUT_UPRIGHT, 10, 0.7, 5, 0.9, 0.0, L50_UPRIGHT},
    {FU_ABOUT_UPRIGHT, 10, 0.7, 5, 0.9, 2e-4, L50_UPRIGHT},
    {FU_ABOUT_HANGING, 5, 0.5, 9, 0.8, 0.0, L50_HANGING},
    {FU_ABOUT_HANGING, 5, 0.5, 9, 0.8, 2e-4, L50_HANGING},
};

/* Balancing with the designed gains (eq. 40 upright, 41 hanging), checked
 * against data the code under test did not make:
 * - A and both columns of B typed from MODEL.md eqs. (31)/(33): the
 *   closed loop A - B[:, tau_phi] L of the code's gains has the requested
 *   characteristic polynomial (s^2 + 2 zeta1 w1 s + w1^2)(s^2 + 2 zeta2 w2
 *   s + w2^2), and the gains are the 50-digit ones;
 * - the run from a small deviation follows the linear closed loop
 *   x' = (A - B[:, tau_phi] L50 - b_theta B[:, tau_theta] e4^T) x built
 *   from those independent gains, tau_theta = -b_theta thetadot (the
 *   pendulum damping enters through B's tau_theta column), integrated by
 *   RK4 in long double; so it converges at the requested rate. */
static void test_balancing_rate(void)
{
    for (size_t c = 0; c < sizeof balance_cases / sizeof *balance_cases; c++) {
        const balance_case *bc = &balance_cases[c];
        const int up = bc->about == FU_ABOUT_UPRIGHT;
        const char *name = up ? "upright" : "hanging";
        fu_scenario sc = base_scenario();
        sc.in.type = FU_INPUT_FEEDBACK;
        sc.ctl.law = FU_LAW_FEEDBACK;
        sc.ctl.about = bc->about;
        fu_control_design(&sc.p, bc->about, bc->w1, bc->zeta1, bc->w2,
                          bc->zeta2, sc.ctl.L);
        sc.b_theta = bc->b_theta;
        /* small enough that the nonlinear terms (relative size ~ x0) are
         * negligible, large enough that the state stays far above atol
         * over the horizon */
        const double x0 = 1e-5, theta0 = up ? 0.0 : PI;
        sc.y0[2] = theta0 + x0;
        sc.t_end = 1.5;
        sc.dt = 0.25;

        /* eq. (31) about upright, (33) about hanging, typed from MODEL.md */
        const fu_params *p = &sc.p;
        const long double k = (long double)p->alpha * p->beta
                              - (long double)p->gamma * p->gamma;
        const long double sg = up ? 1 : -1;
        const long double A[4][4] = {
            {0, 1, 0, 0},
            {0, 0, -p->delta * p->gamma / k, 0},
            {0, 0, 0, 1},
            {0, 0, sg * p->alpha * p->delta / k, 0},
        };
        const long double B[4][2] = {   /* columns tau_phi, tau_theta */
            {0, 0},
            {p->beta / k, -sg * p->gamma / k},
            {0, 0},
            {-sg * p->gamma / k, p->alpha / k},
        };

        /* the code's gains against the 50-digit ones */
        double gain_err = 0, norm = 0;
        for (int j = 0; j < 4; j++) {
            gain_err = fmax(gain_err, fabs((double)(sc.ctl.L[j] - bc->L50[j])));
            norm = fmax(norm, fabs((double)bc->L50[j]));
        }
        gain_err /= norm;

        /* the closed loop of the code's gains has the requested polynomial,
         * compared in the variable s / rho, rho the largest |pole| */
        long double M[4][4], cp[4];
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                M[i][j] = A[i][j] - B[i][0] * sc.ctl.L[j];
        charpoly4(M, cp);
        const long double a1 = 2.0L * bc->zeta1 * bc->w1, b1 = (long double)bc->w1 * bc->w1;
        const long double a2 = 2.0L * bc->zeta2 * bc->w2, b2 = (long double)bc->w2 * bc->w2;
        const long double want[4] = {b1 * b2, a1 * b2 + a2 * b1,
                                     b1 + b2 + a1 * a2, a1 + a2};
        const long double rho = fmax(bc->w1, bc->w2);
        double poly_err = 0;
        for (int j = 0; j < 4; j++)
            poly_err = fmax(poly_err,
                            (double)(fabsl(cp[j] - want[j]) * powl(rho, j - 4)));

        /* the linear closed loop from the independent gains, with the
         * pendulum damping through B's tau_theta column */
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                M[i][j] = A[i][j] - B[i][0] * bc->L50[j]
                          - (j == 3 ? B[i][1] * bc->b_theta : 0);
        recording r;
        double worst = INFINITY;
        if (run(&sc, &r, name) == 0) {
            long double x[4] = {0, 0, x0, 0};
            worst = 0;
            for (size_t i = 1; i < r.nrows; i++) {
                rk4(M, x, 1e-5L, 25000);   /* 0.25 s */
                double scale = 0;
                for (int j = 0; j < 4; j++)
                    scale = fmax(scale, fabs((double)x[j]));
                for (int j = 0; j < 4; j++) {
                    const double yj = j == 2 ? r.rows[i].y[2] - theta0
                                             : r.rows[i].y[j];
                    worst = fmax(worst, fabs(yj - (double)x[j]) / scale);
                }
            }
        }
        printf("(3) balancing %s (w1 %g zeta1 %g, w2 %g zeta2 %g), b_theta %g: gains "
               "vs 50 digits %.3g, closed-loop polynomial vs requested %.3g, "
               "run vs linear closed loop %.3g (relative to the state's "
               "size), |theta - theta0|(%g) = %.3g\n", name, bc->w1,
               bc->zeta1, bc->w2, bc->zeta2, bc->b_theta, gain_err, poly_err,
               worst, sc.t_end,
               r.nrows ? fabs(r.rows[r.nrows - 1].y[2] - theta0) : NAN);
        CHECK(gain_err < 1e-13);
        CHECK(poly_err < 1e-10);
        CHECK(worst < 1e-4);
        rec_free(&r);
    }
}

static void test_sampled(void)
{
    fu_scenario sc = feedback_scenario();
    const double h = 0.001;
    sc.ctl.period = h;
    sc.ctl.limit = 0.1;
    sc.y0[2] = 0.1;
    sc.t_end = 0.5;
    sc.dt = h / 4;
    recording r;
    if (run(&sc, &r, "sampled feedback") == 0) {
        int within_limit = 1, breaks_on_grid = 1, saturated = 0;
        long changes = 0;
        for (size_t i = 1; i < r.nrows; i++) {
            const fu_sample *a = &r.rows[i - 1], *b = &r.rows[i];
            const int at_sample = i % 4 == 0;   /* t = (i / 4) h exactly */
            if (b->tau_u != a->tau_u) {
                changes++;
                if (!at_sample)
                    breaks_on_grid = 0;
            }
            if (fabs(b->tau_u) > 0.1)
                within_limit = 0;
            if (fabs(b->tau_u) == 0.1)
                saturated = 1;
        }
        printf("(4) sampled at %g s: %ld torque changes, all at multiples of "
               "the period: %s\n", h, changes, breaks_on_grid ? "yes" : "NO");
        CHECK(breaks_on_grid);
        CHECK(within_limit);
        CHECK(saturated);
        CHECK(changes > 100);
    }
    rec_free(&r);
}

static void test_saturation(void)
{
    fu_scenario sc = feedback_scenario();
    sc.ctl.limit = 0.05;
    sc.y0[2] = 0.1;
    sc.t_end = 3.0;
    sc.events = 1;
    recording r;
    if (run(&sc, &r, "saturated feedback") == 0) {
        double top = 0;
        for (size_t i = 0; i < r.nrows; i++)
            top = fmax(top, fabs(r.rows[i].tau_u));
        size_t corners = 0;
        for (size_t i = 0; i < r.nevents; i++)
            corners += strcmp(r.events[i].cause, "desaturate") == 0
                       || strcmp(r.events[i].cause, "saturate") == 0;
        printf("(5) saturated at 0.05 N m: largest |tau_u| %.17g, %zu "
               "corners\n", top, corners);
        CHECK(top <= 0.05);
        CHECK(corners >= 1);
    }
    rec_free(&r);
}

static int load(const char *dir, const char *name, fu_scenario *sc)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    fu_error err;
    fu_error_clear(&err);
    if (fu_scenario_load(path, NULL, 0, sc, &err) != 0) {
        fprintf(stderr, "%s\n", err.msg);
        check_failures++;
        return -1;
    }
    return 0;
}

static void test_swingup(const char *dir, const char *name)
{
    fu_scenario sc;
    if (load(dir, name, &sc) != 0)
        return;
    recording r;
    if (run(&sc, &r, name) == 0) {
        int caught = 0;
        for (size_t i = 0; i < r.nevents; i++)
            caught += strcmp(r.events[i].cause, "catch") == 0;
        double top = 0;
        for (size_t i = 0; i < r.nrows; i++)
            top = fmax(top, fabs(sc.ctl.R_m > 0 ? r.rows[i].u
                                                : r.rows[i].tau_u));
        const fu_sample *end = &r.rows[r.nrows - 1];
        const double off = fabs(remainder(end->y[2], 2 * PI));
        const double lim = sc.ctl.R_m > 0 ? sc.ctl.u_max : sc.ctl.limit;
        printf("(6) %s: %d catch, at the end %.3g rad from upright, "
               "largest |u| %.17g (limit %g)\n", name, caught, off, top, lim);
        CHECK(caught == 1);
        /* with stiction the arm sticks and slips around where it caught,
         * and the pendulum hunts within 0.014 rad (lund-balance-stiction) */
        const int stiction = sc.fr.model == FU_FRICTION_STICTION;
        CHECK(off < (stiction ? 0.02 : 1e-3));
        CHECK(fabs(end->y[3]) < (stiction ? 0.05 : 1e-2));
        CHECK(top <= lim);
        if (sc.ctl.R_m > 0) {
            double worst = 0;
            for (size_t i = 0; i < r.nrows; i++) {
                const fu_sample *s = &r.rows[i];
                const double tau = sc.ctl.k_t * (s->u - sc.ctl.k_m * s->y[1])
                                   / sc.ctl.R_m;
                worst = fmax(worst, fabs(s->tau_u - tau));
            }
            printf("(7) %s: motor torque law holds to %.3g N m\n", name, worst);
            CHECK(worst <= 1e-15);
        }
    }
    rec_free(&r);
    fu_scenario_free(&sc);
}

/* The mode column agrees with phidot (exact models: stuck means phidot
 * == 0; karnopp: the band). */
static int modes_consistent(const fu_scenario *sc, const recording *r)
{
    for (size_t i = 0; i < r->nrows; i++) {
        const fu_sample *s = &r->rows[i];
        const double v = s->y[1], eps = sc->fr.phidot_eps;
        switch (sc->fr.model) {
        case FU_FRICTION_COULOMB:
        case FU_FRICTION_STICTION:
            if ((s->mode == 0 && v != 0) || (s->mode == 1 && v < -1e-9)
                || (s->mode == -1 && v > 1e-9))
                return 0;
            break;
        case FU_FRICTION_KARNOPP:
            if ((s->mode == 0 && fabs(v) > eps * (1 + 1e-6))
                || (s->mode == 1 && v < eps * (1 - 1e-6))
                || (s->mode == -1 && v > -eps * (1 - 1e-6)))
                return 0;
            break;
        default:
            break;
        }
    }
    return 1;
}

static void test_every_pairing(void)
{
    const fu_friction_model models[] = {
        FU_FRICTION_NONE, FU_FRICTION_VISCOUS, FU_FRICTION_COULOMB,
        FU_FRICTION_STICTION, FU_FRICTION_KARNOPP,
    };
    for (int law = 0; law < 3; law++) {
        for (size_t m = 0; m < sizeof models / sizeof *models; m++) {
            fu_scenario sc = feedback_scenario();
            set_friction(&sc, models[m], 0.01, 0.015, 1e-4);
            sc.t_end = 3.0;
            sc.y0[2] = 0.1;
            if (law == 1) {
                sc.ctl.period = 0.001;
                sc.ctl.limit = 0.1;
            } else if (law == 2) {
                sc.in.type = FU_INPUT_SWINGUP;
                sc.ctl.law = FU_LAW_SWINGUP;
                sc.ctl.gain = 10000;
                sc.ctl.limit = 0.1;
                sc.ctl.catch_angle = 0.3;
                sc.ctl.release_angle = 0.6;
                sc.y0[2] = PI;
                sc.y0[3] = 0.1;
            }
            char what[96];
            snprintf(what, sizeof what, "(8) %s with %s friction",
                     law == 0 ? "feedback" : law == 1 ? "sampled feedback"
                                                      : "swing-up",
                     fu_friction_model_name(models[m]));
            recording r;
            if (run(&sc, &r, what) == 0) {
                const int ok = modes_consistent(&sc, &r);
                printf("%s: %zu events, modes %s\n", what, r.nevents,
                       ok ? "consistent" : "INCONSISTENT");
                CHECK(ok);
            }
            rec_free(&r);
        }
    }
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s SCENARIO_DIR\n", argv[0]);
        return 2;
    }
    test_hanging_period();
    test_spinning();
    test_balancing_rate();
    test_sampled();
    test_saturation();
    test_swingup(argv[1], "lund-swingup.ini");
    test_swingup(argv[1], "qube-servo2.ini");
    test_every_pairing();
    return check_done();
}
