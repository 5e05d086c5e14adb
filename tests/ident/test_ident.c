/* Unit tests of furuta/ident.h below the least squares: reading DATA
 * (columns by name, strict numbers, every error "name:LINE: message" and
 * nothing left to free), unwrapping, the local polynomial fits (exact for
 * polynomials up to degree 6, on uniform and irregular time stamps; their
 * accuracy on a sine well below the cutoff; no estimate where the window is
 * cut by the ends), fu_ident_run's refusals of options that do not fit
 * the data, and the regressor rows of eq. (44) (by hand, and as eq. (18)
 * at states of eq. (24)). */
#include "check.h"
#include "rng.h"
#include "furuta/ident.h"
#include "furuta/model.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* Reads text as DATA named "d.csv"; returns the status, the message in
 * msg. */
static int read_text(const char *text, fu_ident_data *d, char *msg,
                     size_t size)
{
    FILE *f = fmemopen((void *)text, strlen(text), "r");
    if (f == NULL)
        return -2;
    fu_error err;
    fu_error_clear(&err);
    const int rc = fu_ident_read(f, "d.csv", d, &err);
    fclose(f);
    snprintf(msg, size, "%s", err.msg);
    return rc;
}

/* "HEADER\n" and n rows "t,phi,theta,tau_u" (in the header's order of the
 * four names, extra columns "0") into buf. */
static void make_rows(char *buf, size_t size, const char *header, int n)
{
    size_t len = (size_t)snprintf(buf, size, "%s\n", header);
    for (int i = 0; i < n && len < size; i++)
        len += (size_t)snprintf(buf + len, size - len, "%g,%g,%g,%g\n",
                                0.001 * i, 0.1 * i, 3.0 + 0.01 * i,
                                0.5 - 0.01 * i);
}

static void expect_error(const char *text, const char *want)
{
    fu_ident_data d;
    char msg[FU_ERROR_MAX];
    const int rc = read_text(text, &d, msg, sizeof msg);
    CHECK(rc == -1);
    CHECK(d.n == 0 && d.t == NULL && d.phi == NULL && d.theta == NULL
          && d.tau == NULL);
    if (strstr(msg, want) == NULL) {
        fprintf(stderr, "message '%s' lacks '%s'\n", msg, want);
        check_failures++;
    }
}

static void test_read(void)
{
    static char buf[1 << 16];
    fu_ident_data d;
    char msg[FU_ERROR_MAX];

    /* columns by name, in any order, extra ones ignored (even their text) */
    snprintf(buf, sizeof buf, "# a comment\n\nphi , x,t,theta,tau_u,mode\n");
    for (int i = 0; i < 30; i++) {
        const size_t len = strlen(buf);
        snprintf(buf + len, sizeof buf - len, "%g,junk,%g,%g,%g,%d\r\n",
                 0.5 * i, 0.01 * i, 3.0, -0.25 * i, i % 3 - 1);
        if (i == 10)
            strcat(buf, "# a comment inside\n\n");
    }
    CHECK(read_text(buf, &d, msg, sizeof msg) == 0);
    CHECK(d.n == 30);
    CHECK(d.header_line == 3);
    CHECK(d.unwrapped == 0);
    for (size_t i = 0; i < d.n; i++) {
        CHECK(d.t[i] == 0.01 * (double)i);
        CHECK(d.phi[i] == 0.5 * (double)i);
        CHECK(d.theta[i] == 3.0);
        CHECK(d.tau[i] == -0.25 * (double)i);
    }
    fu_ident_data_free(&d);
    CHECK(d.t == NULL && d.n == 0);

    /* a byte order mark before the header */
    make_rows(buf, sizeof buf, "\xEF\xBB\xBFt,phi,theta,tau_u", 25);
    CHECK(read_text(buf, &d, msg, sizeof msg) == 0);
    CHECK(d.n == 25);
    fu_ident_data_free(&d);

    /* the errors */
    make_rows(buf, sizeof buf, "t,phi,theta,torque", 25);
    expect_error(buf, "d.csv:1: the header has no column 'tau_u'");
    make_rows(buf, sizeof buf, "t,phi,tau_u", 25);
    expect_error(buf, "d.csv:1: the header has no column 'theta'");
    expect_error("# only a comment\n\n", "d.csv:2: no header line");
    expect_error("", "d.csv: no header line");
    make_rows(buf, sizeof buf, "t,phi,theta,tau_u,phi", 25);
    expect_error(buf, "d.csv:1: column 'phi' appears twice");
    make_rows(buf, sizeof buf, "t,phi,theta,tau_u", 19);
    expect_error(buf, "d.csv:20: 19 data rows; identify needs at least 20");
    make_rows(buf, sizeof buf, "t,phi,theta,tau_u", 0);
    expect_error(buf, "d.csv:1: 0 data rows");

    make_rows(buf, sizeof buf, "t,phi,theta,tau_u", 25);
    char *row = strstr(buf, "\n0.003,");    /* line 5 */
    memcpy(row + 1, "0.001", 5);
    expect_error(buf, "d.csv:5: t = 0.001 is not after the previous row's "
                 "t = 0.002");
    const char *bad[][2] = {
        { "t,phi,theta,tau_u\n0,nan,3,0\n", "d.csv:2: phi = nan:" },
        { "t,phi,theta,tau_u\n0,0,abc,0\n", "d.csv:2: theta = abc:" },
        { "t,phi,theta,tau_u\n0,0,3,\n", "d.csv:2: tau_u:" },
        { "t,phi,theta,tau_u\n0,0,3,1e999\n", "d.csv:2: tau_u = 1e999:" },
        { "t,phi,theta,tau_u\n0x1,0,3,0\n", "d.csv:2: t = 0x1:" },
        { "t,phi,theta,tau_u\n0,0,3,inf\n", "d.csv:2: tau_u = inf:" },
        { "t,phi,theta,tau_u\n0,0,3\n", "d.csv:2: 3 fields, but the header "
          "(line 1) names 4" },
        { "t,phi,theta,tau_u\n0,0,3,0,9\n", "d.csv:2: 5 fields" },
        { "t,phi,theta,tau_u\n0 0,0,3,0\n", "d.csv:2: t = 0 0:" },
    };
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++)
        expect_error(bad[k][0], bad[k][1]);
}

/* Angles logged modulo 2 pi come back continuous. */
static void test_unwrap(void)
{
    static char buf[1 << 16];
    size_t len = (size_t)snprintf(buf, sizeof buf, "t,phi,theta,tau_u\n");
    for (int i = 0; i < 400; i++) {
        const double theta = 0.05 * i, phi = -0.07 * i;
        len += (size_t)snprintf(buf + len, sizeof buf - len,
                                "%.17g,%.17g,%.17g,0\n", 0.01 * i,
                                remainder(phi, 2 * PI),
                                remainder(theta, 2 * PI));
    }
    fu_ident_data d;
    char msg[FU_ERROR_MAX];
    CHECK(read_text(buf, &d, msg, sizeof msg) == 0);
    for (size_t i = 0; i < d.n; i++) {
        CHECK_CLOSE(d.theta[i], 0.05 * (double)i, 0.0, 1e-12);
        CHECK_CLOSE(d.phi[i], -0.07 * (double)i, 0.0, 1e-12);
    }
    /* theta passes pi 3 times, phi passes -pi 4 times */
    CHECK(d.unwrapped == 3 + 4);
    fu_ident_data_free(&d);
}

static uint64_t rng = 88172645463325252u;

static double uniform(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) * 0x1.0p-53;
}

static void test_smooth_polynomials(void)
{
    enum { N = 2001 };
    static double t[N], x[N], v0[N], v1[N], v2[N];
    static unsigned char ok[N];
    for (int irregular = 0; irregular <= 1; irregular++) {
        double tt = 10.0;
        for (int i = 0; i < N; i++) {
            t[i] = tt;
            tt += irregular ? 0.0004 + 0.0012 * uniform() : 0.001;
        }
        const double w = 0.07;
        for (int deg = 0; deg <= 6; deg++) {
            /* x = sum c_k (t - 11)^k, values of order 1 over the data */
            double c[7];
            for (int k = 0; k <= 6; k++)
                c[k] = k <= deg ? 1.0 + k : 0.0;
            for (int i = 0; i < N; i++) {
                const double u = t[i] - 11.0;
                double s = 0.0;
                for (int k = 6; k >= 0; k--)
                    s = s * u + c[k];
                x[i] = 100.0 + s;   /* an offset: an arm that turned */
            }
            CHECK(fu_ident_smooth(N, t, x, w, v0, v1, v2, ok) == 0);
            int n_ok = 0;
            for (int i = 0; i < N; i++) {
                const int inside = t[i] - t[0] >= w && t[N - 1] - t[i] >= w;
                if (!inside)
                    CHECK(!ok[i] && v0[i] == 0.0);
                if (!ok[i])
                    continue;
                n_ok++;
                const double u = t[i] - 11.0;
                double s = 0.0, s1 = 0.0, s2 = 0.0;
                for (int k = 6; k >= 0; k--) {
                    s2 = s2 * u + 2.0 * s1;
                    s1 = s1 * u + s;
                    s = s * u + c[k];
                }
                CHECK_CLOSE(v0[i], 100.0 + s, 0.0, 1e-10);
                CHECK_CLOSE(v1[i], s1, 0.0, 1e-7);
                CHECK_CLOSE(v2[i], s2, 0.0, 1e-4);
            }
            CHECK(n_ok > N - (int)(2.0 * w / 0.001) - 200);
        }
    }
}

/* A sine at a fifth of the cutoff: value and derivatives to 2e-4. */
static void test_smooth_sine(void)
{
    enum { N = 4001 };
    static double t[N], x[N], v0[N], v1[N], v2[N];
    static unsigned char ok[N];
    const double cutoff = 15.0, f = cutoff / 5.0, om = 2.0 * PI * f;
    for (int i = 0; i < N; i++) {
        t[i] = 0.001 * i;
        x[i] = sin(om * t[i]);
    }
    CHECK(fu_ident_smooth(N, t, x, FU_IDENT_DIFF_NU / cutoff, v0, v1, v2,
                          ok) == 0);
    double e0 = 0.0, e1 = 0.0, e2 = 0.0;
    for (int i = 0; i < N; i++) {
        if (!ok[i])
            continue;
        e0 = fmax(e0, fabs(v0[i] - x[i]));
        e1 = fmax(e1, fabs(v1[i] - om * cos(om * t[i])) / om);
        e2 = fmax(e2, fabs(v2[i] + om * om * x[i]) / (om * om));
    }
    CHECK(e0 < 2e-4 && e1 < 2e-4 && e2 < 2e-4);
    /* at the cutoff the value is attenuated to 1/sqrt(2) */
    const double oc = 2.0 * PI * cutoff;
    for (int i = 0; i < N; i++)
        x[i] = cos(oc * t[i]);
    fu_ident_smooth(N, t, x, FU_IDENT_DIFF_NU / cutoff, v0, v1, v2, ok);
    CHECK_CLOSE(v0[N / 2] / x[N / 2], sqrt(0.5), 0.01, 0.0);
}

/* Options that do not fit the data: FU_IDENT_BAD_OPTIONS, message. */
static void test_run_refusals(void)
{
    enum { N = 3000 };
    static double t[N], phi[N], theta[N], tau[N];
    for (int i = 0; i < N; i++) {
        t[i] = 0.001 * i;
        phi[i] = sin(t[i]);
        theta[i] = PI + 0.1 * sin(3.0 * t[i]);
        tau[i] = 0.01 * cos(t[i]);
    }
    fu_ident_data d = { .n = N, .t = t, .phi = phi, .theta = theta,
                        .tau = tau, .header_line = 1 };
    fu_ident_options o;
    fu_ident_result r;
    fu_error err;
    const struct { double cutoff, eq, ts, te; fu_ident_status st;
                   const char *msg; } cases[] = {
        { 15, 3, 1.5, 1.49, FU_IDENT_BAD_OPTIONS,
          "--trim-start 1.5 and --trim-end 1.49 leave 10 of the 3000 rows" },
        { 15, 3, 3.1, 0, FU_IDENT_BAD_OPTIONS, "leave 0 of the 3000 rows" },
        { 15, 20, 0, 0, FU_IDENT_BAD_OPTIONS,
          "--eq-cutoff 20 Hz is above --cutoff 15 Hz" },
        { 200, 3, 0, 0, FU_IDENT_BAD_OPTIONS,
          "--cutoff 200 Hz is too high for samples 0.001 s apart" },
        { 0.5, 0.1, 0, 0, FU_IDENT_NOT_IDENTIFIED,
          "the data span 3 s, no more than the filter's window" },
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        fu_ident_default_options(&o);
        o.cutoff = cases[k].cutoff;
        o.eq_cutoff = cases[k].eq;
        o.trim_start = cases[k].ts;
        o.trim_end = cases[k].te;
        fu_error_clear(&err);
        CHECK(fu_ident_run(&d, &o, &r, &err) == cases[k].st);
        if (strstr(err.msg, cases[k].msg) == NULL) {
            fprintf(stderr, "message '%s' lacks '%s'\n", err.msg,
                    cases[k].msg);
            check_failures++;
        }
    }
    CHECK(strcmp(fu_ident_param_name(FU_IDENT_TAU_C), "tau_c") == 0);
    CHECK(strcmp(fu_ident_param_name(FU_IDENT_NPAR), "?") == 0);
    CHECK(fu_ident_param_index("tau_c_theta") == FU_IDENT_TAU_C_THETA);
    CHECK(fu_ident_param_index("tau") == -1);
}

/* ---- the regressor rows of eq. (44) --------------------------------- */

/* One sample's rows, written out by hand from MODEL.md (eqs. 44-46):
 *   row 1: (phiddot, s^2 phiddot + 2 c s phidot thetadot,
 *           c thetaddot - s thetadot^2, 0, sgn(phidot), phidot), y = tau_u
 *   row 2: (0, thetaddot - c s phidot^2, c phiddot, -s, 0, 0), y = 0
 * at states where s and c are simple: theta = 0, pi, pi/2, pi/6, -pi/3. */
typedef struct regressor_case {
    double phidot, phiddot, theta, thetadot, thetaddot, sgn, tau_u;
    double row1[FU_IDENT_NPAR], row2[FU_IDENT_NPAR];
} regressor_case;

/* The general rows (ident.h) with beta_s tied to beta are these six
 * columns: alpha, beta + beta_s, gamma, delta, tau_c, tau_v; row 2 also
 * carries sgn(thetadot), thetadot and -c for the pendulum's friction and
 * the theta offset. */
static void check_rows(const regressor_case *rc, const char *what)
{
    static const int six[6] = { FU_IDENT_ALPHA, FU_IDENT_BETA,
                                FU_IDENT_GAMMA, FU_IDENT_DELTA,
                                FU_IDENT_TAU_C, FU_IDENT_TAU_V };
    for (int row = 1; row <= 2; row++) {
        double a[FU_IDENT_NPAR], y = NAN;
        fu_ident_regressor(row, rc->phidot, rc->phiddot, rc->theta,
                           rc->thetadot, rc->thetaddot, rc->sgn, -1.0,
                           rc->tau_u, a, &y);
        const double *want = row == 1 ? rc->row1 : rc->row2;
        for (int j = 0; j < 6; j++) {
            const int k = six[j];
            const double got = k == FU_IDENT_BETA
                               ? a[FU_IDENT_BETA] + a[FU_IDENT_BETA_S] : a[k];
            /* sin, cos of a rounded angle: a few ulps of the largest term */
            if (!(fabs(got - want[j]) <= 1e-14 * (1 + fabs(want[j])))) {
                fprintf(stderr, "%s: row %d column %d (%s) = %.17g, want "
                        "%.17g\n", what, row, j, fu_ident_param_name(k), got,
                        want[j]);
                check_failures++;
            }
        }
        CHECK(a[FU_IDENT_TAU_C_THETA] == (row == 2 ? -1.0 : 0.0));
        CHECK(a[FU_IDENT_B_THETA] == (row == 2 ? rc->thetadot : 0.0));
        CHECK(a[FU_IDENT_THETA_OFFSET] == (row == 2 ? -cos(rc->theta) : 0.0));
        CHECK(y == (row == 1 ? rc->tau_u : 0.0));
    }
}

static void test_regressor_by_hand(void)
{
    const double r3 = sqrt(3.0);
    /* phidot 2, phiddot 3, thetadot 5, thetaddot 7, tau_u 0.25 unless
     * said otherwise */
    const regressor_case cases[] = {
        /* theta = 0: s = 0, c = 1 */
        {2, 3, 0.0, 5, 7, 1, 0.25,
         {3, 0, 7, 0, 1, 2},
         {0, 7, 3, 0, 0, 0}},
        /* theta = pi: s = 0, c = -1 */
        {2, 3, PI, 5, 7, 1, 0.25,
         {3, 0, -7, 0, 1, 2},
         {0, 7, -3, 0, 0, 0}},
        /* theta = pi/2: s = 1, c = 0 */
        {2, 3, PI / 2, 5, 7, 1, 0.25,
         {3, 3, -25, 0, 1, 2},
         {0, 7, 0, -1, 0, 0}},
        /* theta = pi/6: s = 1/2, c = sqrt(3)/2; backwards, phidot -2:
         * 2 c s phidot thetadot = -5 sqrt(3), c s phidot^2 = sqrt(3) */
        {-2, 3, PI / 6, 5, 7, -1, -0.125,
         {3, 0.75 - 5 * r3, 3.5 * r3 - 12.5, 0, -1, -2},
         {0, 7 - r3, 1.5 * r3, -0.5, 0, 0}},
        /* theta = -pi/3: s = -sqrt(3)/2, c = 1/2; phidot 4, phiddot -1,
         * thetadot -2, thetaddot 0.5:
         * row 1: s^2 phiddot = -3/4, 2 c s phidot thetadot = 4 sqrt(3),
         *        c thetaddot - s thetadot^2 = 1/4 + 2 sqrt(3)
         * row 2: thetaddot - c s phidot^2 = 1/2 + 4 sqrt(3),
         *        c phiddot = -1/2, -s = sqrt(3)/2 */
        {4, -1, -PI / 3, -2, 0.5, 1, 0.03,
         {-1, -0.75 + 4 * r3, 0.25 + 2 * r3, 0, 1, 4},
         {0, 0.5 + 4 * r3, -0.5, r3 / 2, 0, 0}},
    };
    char what[64];
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        snprintf(what, sizeof what, "regressor case %zu", i);
        check_rows(&cases[i], what);
    }
}

/* The rows are eq. (18) of the general rigid body with Coulomb + viscous
 * friction on both joints, linear in p: at states whose accelerations come
 * from eq. (24) generalised (fu_model_accel, the simulator's right-hand
 * side, written from D^-1 (tau - C qdot - G), beta_s in D11) with
 * tau_phi = tau_u - tau_c sgn(phidot) - tau_v phidot and tau_theta =
 * -tau_c_theta sgn(thetadot) - b_theta thetadot, row 1 . p = tau_u and
 * row 2 . p = 0, to rounding: for Gäfvert's beta_s = beta without pendulum
 * friction, and for beta_s = 0.6 beta with it. */
static void test_regressor_is_eq18(void)
{
    for (int general = 0; general <= 1; general++) {
        const double beta = 0.003885234375;
        const fu_params lund = { .alpha = 0.0033472, .beta = beta,
                                 .gamma = 0.002487890625,
                                 .delta = 0.097624828125,
                                 .beta_s = general ? 0.6 * beta : beta };
        const double tau_c = 0.01, tau_v = 0.002;
        const double tc_th = general ? 3e-4 : 0.0, b_th = general ? 1e-4 : 0.0;
        double p[FU_IDENT_NPAR] = { 0 };
        p[FU_IDENT_ALPHA] = lund.alpha;
        p[FU_IDENT_BETA] = lund.beta;
        p[FU_IDENT_BETA_S] = lund.beta_s;
        p[FU_IDENT_GAMMA] = lund.gamma;
        p[FU_IDENT_DELTA] = lund.delta;
        p[FU_IDENT_TAU_C] = tau_c;
        p[FU_IDENT_TAU_V] = tau_v;
        p[FU_IDENT_TAU_C_THETA] = tc_th;
        p[FU_IDENT_B_THETA] = b_th;
        uint64_t state = 0x9E3779B97F4A7C15ull;
        double worst[2] = {0, 0};
        for (int i = 0; i < 2000; i++) {
            double u[4];
            for (int k = 0; k < 4; k++)
                u[k] = rng_unit(rng_splitmix64(&state));
            const double phidot = (u[0] - 0.5) * 20, theta = (u[1] - 0.5) * 14;
            const double thetadot = (u[2] - 0.5) * 30;
            const double tau_u = (u[3] - 0.5) * 0.2;
            if (phidot == 0.0 || thetadot == 0.0)
                continue;
            const double sgn = phidot > 0 ? 1.0 : -1.0;
            const double sgn_th = thetadot > 0 ? 1.0 : -1.0;
            double phiddot, thetaddot;
            fu_model_accel(&lund, phidot, theta, thetadot,
                           tau_u - tau_c * sgn - tau_v * phidot,
                           -tc_th * sgn_th - b_th * thetadot, &phiddot,
                           &thetaddot);
            for (int row = 1; row <= 2; row++) {
                double a[FU_IDENT_NPAR], y, sum = 0, size = fabs(tau_u);
                fu_ident_regressor(row, phidot, phiddot, theta, thetadot,
                                   thetaddot, sgn, sgn_th, tau_u, a, &y);
                for (int k = 0; k < FU_IDENT_NPAR; k++) {
                    sum += a[k] * p[k];
                    size += fabs(a[k] * p[k]);
                }
                const double err = fabs(sum - y) / size;
                worst[row - 1] = fmax(worst[row - 1], err);
            }
        }
        printf("regressor rows against eq. (24)%s: worst relative residual "
               "row 1 %.3g, row 2 %.3g\n",
               general ? " (beta_s = 0.6 beta, pendulum friction)" : "",
               worst[0], worst[1]);
        CHECK(worst[0] < 1e-13);
        CHECK(worst[1] < 1e-13);
    }
}

int main(void)
{
    test_read();
    test_unwrap();
    test_smooth_polynomials();
    test_smooth_sine();
    test_run_refusals();
    test_regressor_by_hand();
    test_regressor_is_eq18();
    return check_done();
}
