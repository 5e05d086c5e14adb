/* furuta-sim equilibria | linearize | gains: the analysis subcommands.
 *
 * Each parses its options strictly, loads the scenario exactly as the
 * simulator does (only its [model] is used), computes everything, and only
 * then prints, so that a failure leaves stdout empty. Output formats are
 * described in the README ("Analysis"): CSV, or INI with numbers printed
 * with 17 significant digits; extra results of `gains` are "# name = value"
 * comment lines so that its [input] section can be pasted into a scenario.
 * A data line is "KEY = VALUE" or "# KEY = VALUE" with KEY made of
 * letters, digits, '_' and '.'; other comment lines are prose. */
#include "cli_analysis.h"
#include "cli_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "furuta/analysis.h"
#include "furuta/error.h"
#include "furuta/ini.h"
#include "furuta/linalg.h"
#include "furuta/scenario.h"

static const char *const usage_equilibria =
    "Usage: furuta-sim equilibria [--phidot W] [--format csv|ini]\n"
    "                             [--set SECTION.KEY=VALUE ...] SCENARIO\n"
    "\n"
    "The equilibria of eq. (26) for the scenario's parameters with the arm\n"
    "spinning steadily at W rad/s (default 0): hanging (theta = pi),\n"
    "upright (theta = 0) and, when |W| >= sqrt(delta/beta_s), the spinning\n"
    "pair +-theta0, theta0 = pi - arccos(delta / (beta_s W^2)) (for\n"
    "beta_s < 0: arccos(delta / (-beta_s W^2))).\n"
    "CSV (default): phidot,theta,kind. INI: one section per equilibrium.\n";

static const char *const usage_linearize =
    "Usage: furuta-sim linearize [--about upright|hanging] [--format ini|csv]\n"
    "                            [--set SECTION.KEY=VALUE ...] SCENARIO\n"
    "\n"
    "A (4x4) and B (4x2, columns tau_phi, tau_theta) of the linearisation\n"
    "about upright (default) or hanging, and their eigenvalues, from the\n"
    "closed forms (31)/(33) and from a numerical Jacobian of eq. (24), with\n"
    "their largest differences. Friction and b_theta are not part of the\n"
    "linear model. INI (default): sections [linearization], [closed_form],\n"
    "[jacobian], [check]. CSV: source,quantity,row,col,value.\n";

static const char *const usage_gains =
    "Usage: furuta-sim gains --about upright|hanging --omega1 W1 --zeta1 Z1\n"
    "                        --omega2 W2 --zeta2 Z2 [--period H] [--format ini]\n"
    "                        [--set SECTION.KEY=VALUE ...] SCENARIO\n"
    "\n"
    "State-feedback gains L of eq. (40) (upright) or (41) (hanging) placing\n"
    "the closed-loop poles at the roots of\n"
    "(s^2 + 2 Z1 W1 s + W1^2)(s^2 + 2 Z2 W2 s + W2^2), W > 0, Z >= 0,\n"
    "printed as an [input] section to paste into a scenario. With --period H\n"
    "(> 0, seconds) the section holds the zero-order-hold discrete design\n"
    "(poles z = e^{s H}) and period = H. Checks follow as '# name = value'\n"
    "comment lines: the gains by numerical pole placement, the closed-loop\n"
    "eigenvalues of A - B L (and of Phi - Gamma L) next to the requested\n"
    "poles, and each discrete gain's relative difference. --format ini:\n"
    "the [input] section alone. With a [motor] the gains are in volts, as\n"
    "the scenario's controller applies them: u = (R_m/k_t) tau + k_m phidot,\n"
    "the back-EMF compensated (refused with --period: a held voltage cannot\n"
    "compensate it between samples). The section keeps the scenario's\n"
    "[input] limit.\n";

static const char *const usage_common =
    "\n"
    "SCENARIO is a scenario file (- reads standard input); only its [model]\n"
    "is used.\n"
    "  --set SECTION.KEY=VALUE  override or add a scenario key (repeatable)\n"
    "  --unset SECTION.KEY      remove a scenario key: its default, as if\n"
    "                           the file had not given it (repeatable)\n"
    "  -h, --help               print this help and exit\n"
    "Exit status: 0 success, 1 internal error, 2 bad command line or\n"
    "scenario, 3 an eigenvalue iteration did not converge, 4 output\n"
    "failure.\n";

/* The number options: their range, their index in args.num. */
typedef struct number_option {
    fu_cli_option opt;
    int positive;        /* 1: > 0, 2: >= 0, 0: any finite */
} number_option;

enum { NUM_PHIDOT, NUM_OMEGA1, NUM_ZETA1, NUM_OMEGA2, NUM_ZETA2, NUM_PERIOD,
       NUM_COUNT };

static const number_option number_options[NUM_COUNT] = {
    [NUM_PHIDOT] = { FU_OPT_PHIDOT, 0 },
    [NUM_OMEGA1] = { FU_OPT_OMEGA1, 1 },
    [NUM_ZETA1] = { FU_OPT_ZETA1, 2 },
    [NUM_OMEGA2] = { FU_OPT_OMEGA2, 1 },
    [NUM_ZETA2] = { FU_OPT_ZETA2, 2 },
    [NUM_PERIOD] = { FU_OPT_PERIOD, 1 },
};

typedef struct args {
    fu_cli_command cmd;
    const char *scenario;
    const char **sets;
    int nsets;
    int csv, format_given;
    fu_about about;
    int about_given;
    double num[NUM_COUNT];
    int num_given[NUM_COUNT];
} args;

static int print_help(fu_cli_command cmd)
{
    fputs(cmd == FU_CMD_EQUILIBRIA ? usage_equilibria
          : cmd == FU_CMD_LINEARIZE ? usage_linearize : usage_gains, stdout);
    return fu_cli_help(usage_common);
}

/* The index into number_options of opt, or -1. */
static int number_index(fu_cli_option opt)
{
    for (int k = 0; k < NUM_COUNT; k++)
        if (number_options[k].opt == opt)
            return k;
    return -1;
}

/* One option or operand; returns -1 to go on, else the exit status. */
static int take_argument(void *user, fu_cli_option opt, const char *v)
{
    args *a = user;
    static const char *const formats[] = { "csv", "ini" };
    static const char *const gains_formats[] = { "ini" };
    static const char *const abouts[] = { "upright", "hanging" };
    const int k = number_index(opt);
    int choice;
    if (k >= 0) {
        a->num_given[k] = 1;
        return fu_cli_number(a->cmd, opt, number_options[k].positive, v,
                             &a->num[k]);
    }
    switch (opt) {
    case FU_OPT_HELP:
        return print_help(a->cmd);
    case FU_OPT_SET:
    case FU_OPT_UNSET:
        return fu_cli_override(opt, v, a->sets, &a->nsets);
    case FU_OPT_FORMAT:
        a->format_given = 1;
        if (a->cmd == FU_CMD_GAINS)   /* ini: the [input] section alone */
            return fu_cli_choice(a->cmd, opt, v, gains_formats, 1, &choice);
        if (fu_cli_choice(a->cmd, opt, v, formats, 2, &choice) >= 0)
            return FU_EXIT_USAGE;
        a->csv = choice == 0;
        return -1;
    case FU_OPT_ABOUT:
        a->about_given = 1;
        if (fu_cli_choice(a->cmd, opt, v, abouts, 2, &choice) >= 0)
            return FU_EXIT_USAGE;
        a->about = choice == 0 ? FU_ABOUT_UPRIGHT : FU_ABOUT_HANGING;
        return -1;
    case FU_OPT_OPERAND:
        return fu_cli_scenario_operand(a->cmd, &a->scenario, v);
    default:   /* fu_cli_next gives only this command's options */
        return fu_cli_unhandled(a->cmd, opt);
    }
}

/* Returns -1 to go on, else the exit status to end with. */
static int parse_args(int argc, char **argv, args *a)
{
    const int rc = fu_cli_scan(a->cmd, argc, argv, 1, take_argument, a);
    if (rc >= 0)
        return rc;
    if (a->scenario == NULL)
        return fu_cli_usage_error(a->cmd, "no scenario given");
    if (a->cmd == FU_CMD_GAINS) {
        if (!a->about_given)
            return fu_cli_usage_error(a->cmd, "--about upright|hanging is "
                                      "required");
        for (int k = NUM_OMEGA1; k <= NUM_ZETA2; k++)
            if (!a->num_given[k])
                return fu_cli_usage_error(a->cmd, "%s is required",
                           fu_cli_option_name(number_options[k].opt));
    }
    return -1;
}

/* ---- printing ------------------------------------------------------------ */

/* "key = v0, v1, ..." with 17 significant digits; prefix "" or "# ". */
static void put_list(const char *prefix, const char *key, const double *v,
                     int n, int stride)
{
    printf("%s%s = ", prefix, key);
    for (int i = 0; i < n; i++)
        printf(i ? ", %.17g" : "%.17g", v[i * stride]);
    putchar('\n');
}

static void put_value(const char *prefix, const char *key, double v)
{
    printf("%s%s = %.17g\n", prefix, key, v);
}

static void put_ignored_note(const fu_scenario *sc)
{
    if (sc->fr.model != FU_FRICTION_NONE || sc->b_theta != 0.0
        || sc->frp.model != FU_FRICTION_NONE)
        puts("# note: the scenario's friction and b_theta are not part of "
             "the linear model (as in the report)");
}

static int run_equilibria(const args *a, const fu_scenario *sc)
{
    fu_equilibrium eq[4];
    const double w = a->num[NUM_PHIDOT];
    const int n = fu_analysis_equilibria(&sc->p, w, eq);
    if (a->csv || !a->format_given) {
        puts("phidot,theta,kind");
        for (int i = 0; i < n; i++)
            printf("%.17g,%.17g,%s\n", eq[i].phidot, eq[i].theta,
                   fu_analysis_eq_kind_name(eq[i].kind));
        return 0;
    }
    printf("# furuta-sim equilibria of eq. (26): %s\n", a->scenario);
    puts("[equilibria]");
    put_value("", "phidot", w);
    put_value("", "spin_threshold", fu_analysis_spin_threshold(&sc->p));
    printf("count = %d\n", n);
    for (int i = 0; i < n; i++) {
        printf("\n[equilibrium%d]\n", i + 1);
        printf("kind = %s\n", fu_analysis_eq_kind_name(eq[i].kind));
        put_value("", "phidot", eq[i].phidot);
        put_value("", "theta", eq[i].theta);
        put_value("", "residual",
                  fu_analysis_eq25_residual(&sc->p, eq[i].phidot,
                                            eq[i].theta));
    }
    return 0;
}

/* One linear model with its eigenvalues. */
typedef struct linear_result {
    fu_linear lin;
    double re[4], im[4];
} linear_result;

typedef struct linear_check {
    double abs_a, rel_a, abs_b, rel_b, abs_all, rel_all;
    double eig_abs;           /* closed form vs Jacobian, paired */
    double eig_analytic_abs;  /* closed form vs {0, 0, +-omega (i)} */
} linear_check;

static double max_abs(const double *v, int n)
{
    double m = 0.0;
    for (int i = 0; i < n; i++)
        m = fmax(m, fabs(v[i]));
    return m;
}

static double max_abs_diff(const double *x, const double *y, int n)
{
    double m = 0.0;
    for (int i = 0; i < n; i++)
        m = fmax(m, fabs(x[i] - y[i]));
    return m;
}

/* The largest |got_k - want_(perm k)| with the pairing of
 * fu_linalg_match_roots. */
static double roots_abs_diff(const double *wre, const double *wim,
                             const double *gre, const double *gim)
{
    int perm[4];
    double m = 0.0;
    fu_linalg_match_roots(4, wre, wim, gre, gim, perm);
    for (int k = 0; k < 4; k++)
        m = fmax(m, hypot(gre[perm[k]] - wre[k], gim[perm[k]] - wim[k]));
    return m;
}

static void check_linear(const fu_params *p, fu_about about,
                         const linear_result *cf, const linear_result *jac,
                         linear_check *ck)
{
    ck->abs_a = max_abs_diff(cf->lin.a, jac->lin.a, 16);
    ck->abs_b = max_abs_diff(cf->lin.b, jac->lin.b, 8);
    ck->rel_a = ck->abs_a / max_abs(cf->lin.a, 16);
    ck->rel_b = ck->abs_b / max_abs(cf->lin.b, 8);
    ck->abs_all = fmax(ck->abs_a, ck->abs_b);
    ck->rel_all = fmax(ck->rel_a, ck->rel_b);
    ck->eig_abs = roots_abs_diff(cf->re, cf->im, jac->re, jac->im);
    const double w = fu_analysis_omega(p);
    const int up = about == FU_ABOUT_UPRIGHT;
    const double are[4] = { 0.0, 0.0, up ? w : 0.0, up ? -w : 0.0 };
    const double aim[4] = { 0.0, 0.0, up ? 0.0 : w, up ? 0.0 : -w };
    ck->eig_analytic_abs = roots_abs_diff(are, aim, cf->re, cf->im);
}

static void put_linear_ini(const char *section, const linear_result *r)
{
    char key[32];
    printf("\n[%s]\n", section);
    for (int i = 0; i < 4; i++) {
        snprintf(key, sizeof key, "A.row%d", i + 1);
        put_list("", key, r->lin.a + 4 * i, 4, 1);
    }
    for (int i = 0; i < 4; i++) {
        snprintf(key, sizeof key, "B.row%d", i + 1);
        put_list("", key, r->lin.b + 2 * i, 2, 1);
    }
    for (int k = 0; k < 4; k++) {
        const double z[2] = { r->re[k], r->im[k] };
        snprintf(key, sizeof key, "eig%d", k + 1);
        put_list("", key, z, 2, 1);
    }
}

static void put_linear_csv(const char *source, const linear_result *r)
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            printf("%s,A,%d,%d,%.17g\n", source, i + 1, j + 1,
                   r->lin.a[4 * i + j]);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 2; j++)
            printf("%s,B,%d,%d,%.17g\n", source, i + 1, j + 1,
                   r->lin.b[2 * i + j]);
    for (int k = 0; k < 4; k++) {
        printf("%s,eig,%d,1,%.17g\n", source, k + 1, r->re[k]);
        printf("%s,eig,%d,2,%.17g\n", source, k + 1, r->im[k]);
    }
}

static int run_linearize(const args *a, const fu_scenario *sc)
{
    const fu_about about = a->about_given ? a->about : FU_ABOUT_UPRIGHT;
    linear_result cf, jac;
    linear_check ck;
    double x0[FU_NSTATE];
    const double u0[2] = { 0.0, 0.0 };
    fu_analysis_x0(about, x0);
    fu_analysis_linearize(&sc->p, about, &cf.lin);
    fu_analysis_jacobian(&sc->p, x0, u0, &jac.lin);
    if (fu_linalg_eig(4, cf.lin.a, cf.re, cf.im) != 0
        || fu_linalg_eig(4, jac.lin.a, jac.re, jac.im) != 0) {
        fu_cli_error(a->cmd, "%s: the eigenvalues of A did not converge",
                     a->scenario);
        return FU_EXIT_SOLVER;
    }
    check_linear(&sc->p, about, &cf, &jac, &ck);
    const struct { const char *key; double v; } checks[] = {
        { "max_abs_difference_A", ck.abs_a },
        { "max_rel_difference_A", ck.rel_a },
        { "max_abs_difference_B", ck.abs_b },
        { "max_rel_difference_B", ck.rel_b },
        { "max_abs_difference", ck.abs_all },
        { "max_rel_difference", ck.rel_all },
        { "eig_max_abs_difference", ck.eig_abs },
        { "eig_analytic_max_abs_difference", ck.eig_analytic_abs },
    };
    const int nchecks = (int)(sizeof checks / sizeof checks[0]);
    const double k = sc->p.alpha * sc->p.beta - sc->p.gamma * sc->p.gamma;
    if (a->csv) {
        puts("source,quantity,row,col,value");
        put_linear_csv("closed_form", &cf);
        put_linear_csv("jacobian", &jac);
        for (int i = 0; i < nchecks; i++)
            printf("check,%s,0,0,%.17g\n", checks[i].key, checks[i].v);
        return 0;
    }
    printf("# furuta-sim linearize: %s\n", a->scenario);
    puts("# the linear model: d(x - x0)/dt = A (x - x0) + B u, "
         "x = (phi, phidot, theta, thetadot), u = (tau_phi, tau_theta)");
    put_ignored_note(sc);
    puts("[linearization]");
    printf("about = %s\n", fu_control_about_name(about));
    put_list("", "x0", x0, FU_NSTATE, 1);
    put_value("", "k", k);
    put_value("", "omega", fu_analysis_omega(&sc->p));
    put_linear_ini("closed_form", &cf);
    put_linear_ini("jacobian", &jac);
    puts("method = central differences with Richardson extrapolation");
    puts("\n[check]");
    for (int i = 0; i < nchecks; i++)
        put_value("", checks[i].key, checks[i].v);
    return 0;
}

/* "# prefix.key1 = re, im" for four roots. */
static void put_roots(const char *prefix, const char *key, const double *re,
                      const double *im)
{
    char name[64];
    for (int k = 0; k < 4; k++) {
        const double z[2] = { re[k], im[k] };
        snprintf(name, sizeof name, "%s.%s%d", prefix, key, k + 1);
        put_list("# ", name, z, 2, 1);
    }
}

/* The [input] section of a feedback law, with the scenario's limit when
 * it has one (a swing-up's, say: the pasted law saturates as it did). */
static void put_input_section(const char *about, const double gains[4],
                              double h, double limit)
{
    puts("[input]");
    puts("type = feedback");
    printf("about = %s\n", about);
    put_list("", "gains", gains, 4, 1);
    put_value("", "period", h);
    if (limit > 0)
        put_value("", "limit", limit);
}

static int run_gains(const args *a, const fu_scenario *sc)
{
    const fu_pole_spec ps = { a->num[NUM_OMEGA1], a->num[NUM_ZETA1],
                              a->num[NUM_OMEGA2], a->num[NUM_ZETA2] };
    const double h = a->num_given[NUM_PERIOD] ? a->num[NUM_PERIOD] : 0.0;
    const int motor = sc->ctl.R_m > 0;
    if (motor && h > 0.0) {
        fu_cli_error(a->cmd, "%s: with a [motor], --period is refused: the "
                     "design is in torque, and a voltage held between "
                     "samples does not compensate the back-EMF k_m phidot, "
                     "which changes with phidot; design continuous gains "
                     "(no --period), or torque gains on a scenario without "
                     "its [motor]",
                     a->scenario);
        return FU_EXIT_USAGE;
    }
    fu_design d;
    fu_error err;
    fu_error_clear(&err);
    if (fu_analysis_design(&sc->p, a->about, &ps, h, &d, &err) != 0) {
        fu_cli_error(a->cmd, "%s: %s", a->scenario, err.msg);
        return fu_error_exit_status(&err);
    }
    /* the law in u's units: volts with a motor (continuous only, above) */
    double gains[4];
    memcpy(gains, h > 0.0 ? d.ld : d.l, sizeof gains);
    fu_control_gains_to_volts(&sc->ctl, gains);
    const char *about = fu_control_about_name(a->about);
    printf("# furuta-sim gains: %s, about %s, eq. (%s)%s\n", a->scenario,
           about, a->about == FU_ABOUT_UPRIGHT ? "40" : "41",
           h > 0.0 ? ", sampled with a zero-order hold" : "");
    if (a->format_given) {   /* --format ini: the section alone */
        put_input_section(about, gains, h, sc->ctl.limit);
        return 0;
    }
    put_ignored_note(sc);
    put_value("# ", "design.omega1", ps.omega1);
    put_value("# ", "design.zeta1", ps.zeta1);
    put_value("# ", "design.omega2", ps.omega2);
    put_value("# ", "design.zeta2", ps.zeta2);
    put_input_section(about, gains, h, sc->ctl.limit);
    if (motor) {
        puts("# the gains are in volts, l_phi, l_phidot, l_theta, "
             "l_thetadot of u = -L (x - x0), which with the [motor] gives "
             "the torque law tau_u = -L_tau (x - x0), L_tau = continuous.gains: "
             "L = (R_m / k_t) "
             "L_tau - (0, k_m, 0, 0), the back-EMF compensated");
        put_value("# ", "motor.R_m", sc->ctl.R_m);
        put_value("# ", "motor.k_t", sc->ctl.k_t);
        put_value("# ", "motor.k_m", sc->ctl.k_m);
    } else {
        puts("# the gains are l_phi, l_phidot, l_theta, l_thetadot of "
             "tau_u = -L (x - x0)");
    }
    put_list("# ", "continuous.gains", d.l, 4, 1);
    put_list("# ", "continuous.placed_gains", d.l_placed, 4, 1);
    put_value("# ", "continuous.placed_max_rel_difference",
              d.placed_rel_diff);
    put_roots("continuous", "pole", d.s_re, d.s_im);
    put_roots("continuous", "eig", d.cl_re, d.cl_im);
    put_value("# ", "continuous.eig_max_rel_error", d.cl_err);
    put_value("# ", "continuous.charpoly_max_error", d.cl_poly_err);
    if (h > 0.0) {
        put_value("# ", "discrete.period", h);
        put_list("# ", "discrete.gains", d.ld, 4, 1);
        put_list("# ", "discrete.rel_difference", d.rel_diff, 4, 1);
        put_value("# ", "discrete.max_rel_difference", d.max_rel_diff);
        printf("# discrete.below_1_percent = %s\n",
               d.max_rel_diff < 0.01 ? "yes" : "no");
        put_roots("discrete", "pole", d.z_re, d.z_im);
        put_roots("discrete", "eig", d.zcl_re, d.zcl_im);
        put_value("# ", "discrete.eig_max_rel_error", d.zcl_err);
        put_value("# ", "discrete.charpoly_max_error", d.zcl_poly_err);
    }
    return 0;
}

/* ---- entry ----------------------------------------------------------------- */

int fu_cli_analysis(fu_cli_command cmd, int argc, char **argv)
{
    args a;
    memset(&a, 0, sizeof a);
    a.cmd = cmd;
    a.sets = calloc((size_t)argc, sizeof *a.sets);
    if (a.sets == NULL) {
        fu_cli_error(cmd, "out of memory");
        return FU_EXIT_INTERNAL;
    }
    int status = parse_args(argc, argv, &a);
    if (status >= 0) {
        free(a.sets);
        return status;
    }

    /* everything is printed after the last possible failure; the buffer
     * holds it all, so a failure cannot leave partial output either */
    fu_scenario sc;
    status = fu_cli_load(a.scenario, a.sets, a.nsets, &sc);
    free(a.sets);
    if (status != 0)
        return status;
    switch (a.cmd) {
    case FU_CMD_EQUILIBRIA:
        status = run_equilibria(&a, &sc);
        break;
    case FU_CMD_LINEARIZE:
        status = run_linearize(&a, &sc);
        break;
    default:
        status = run_gains(&a, &sc);
        break;
    }
    fu_scenario_free(&sc);
    return fu_cli_finish_stdout(status);
}
