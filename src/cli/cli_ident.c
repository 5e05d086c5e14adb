/* furuta-sim identify: least-squares identification of the lumped model
 * and the friction on both joints from one or more measured trajectories
 * (eqs. 44-46, generalised; the method is in furuta/ident.h).
 *
 * Options are parsed strictly, the data read and the fit made before
 * anything is printed, so that a failure leaves stdout empty. The output is
 * a scenario fragment, [model] and [friction], that furuta-sim accepts as
 * it stands; the diagnostics are "# KEY = VALUE" comment lines (KEY of
 * letters, digits, '_' and '.'), warnings "# warning: ..." lines, also
 * repeated on stderr. */
#include "cli_ident.h"
#include "cli_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "furuta/error.h"
#include "furuta/ident.h"
#include "furuta/ident_oe.h"
#include "furuta/ini.h"
#include "furuta/scenario.h"

enum { EXIT_OK = FU_EXIT_OK, EXIT_INTERNAL = FU_EXIT_INTERNAL,
       EXIT_USAGE = FU_EXIT_USAGE, EXIT_NOT_IDENTIFIED = FU_EXIT_SOLVER,
       EXIT_OUTPUT = FU_EXIT_OUTPUT };

/* identify parses its own options (more than cli_util's table knows);
 * the messages are cli_util's. */

static const char *const usage_text =
    "Usage: furuta-sim identify [OPTIONS] DATA...\n"
    "\n"
    "Fits alpha, beta, gamma, delta (eq. 17), tau_c and tau_v (Coulomb +\n"
    "viscous friction on the arm, eq. 42) and, when asked, beta_s (the\n"
    "general rigid body) and the pendulum joint's friction tau_c_theta and\n"
    "b_theta, to measured trajectories by least squares on the regressor\n"
    "form of eqs. (44)-(46), and prints them as the [model] and [friction]\n"
    "sections of a scenario, with standard errors, the condition number and\n"
    "the residual RMS as '# name = value' comments.\n"
    "\n"
    "Each DATA is a CSV file (- reads standard input) with a header naming\n"
    "at least the columns t, phi, theta, tau_u (or u with a motor; any\n"
    "order; others, logged velocities too, are ignored); time stamps need\n"
    "not be uniform. Several files are differentiated each on its own, at\n"
    "its own rate, and their equations stacked.\n"
    "  --cutoff HZ         the differentiation's cutoff (default 15): the\n"
    "                      velocities and accelerations come from local\n"
    "                      degree-6 fits over +-1.3735/HZ s; the motion's\n"
    "                      content should lie below HZ/4\n"
    "  --eq-cutoff HZ      the low-pass applied alike to every regressor\n"
    "                      column and to tau_u, <= HZ (default HZ/5); it\n"
    "                      filters the noise out of the accelerations\n"
    "  --swing-cutoff HZ   --cutoff for the files without phi (free swings,\n"
    "                      the arm locked; default: --cutoff): a swing's\n"
    "                      content is far below a driven run's\n"
    "  --swing-eq-cutoff HZ  --eq-cutoff for them (default HZ/5)\n"
    "  --trim-start S      drop the first S seconds of each file (default 0)\n"
    "  --trim-end S        drop the last S seconds of each file (default 0)\n"
    "  --weight-theta W    weight of the pendulum's equation (default 1)\n"
    "  --min-speed RAD_S   a joint counts as at rest below this speed; the\n"
    "                      equations with its friction are not used within\n"
    "                      one window of such samples (default 0.05)\n"
    "  --fix KEY=VALUE     a known parameter (repeatable): alpha, beta,\n"
    "                      beta_s, gamma, delta, tau_c, tau_v, tau_c_theta,\n"
    "                      b_theta\n"
    "  --fit LIST          also fit these of beta_s, tau_c_theta, b_theta\n"
    "                      (comma list; by default beta_s = beta and the\n"
    "                      pendulum joint has no friction)\n"
    "  --pendulum-only     the pendulum's equation alone (the arm locked or\n"
    "                      no input logged); fits delta and the pendulum's\n"
    "                      friction with beta fixed; phi may be missing\n"
    "  --motor R_m=OHM,k_t=NM_A,k_m=VS_RAD\n"
    "                      the DC motor: read the voltage u, tau_u =\n"
    "                      k_t (u - k_m phidot) / R_m\n"
    "  --scenario FILE     the motor from FILE's [motor] section\n"
    "  --delay S|auto      the input acts S seconds late (default 0), or\n"
    "                      estimate it (0 to 4 samples)\n"
    "  --input hold|linear the logged input between rows: held (a DAC;\n"
    "                      the default for u) or linear (default for tau_u)\n"
    "  --rate HZ           the files have no t column: row k at k/HZ\n"
    "  --degrees           phi and theta are in degrees\n"
    "  --theta-zero up|hanging\n"
    "                      where theta = 0 is in the logs (default up; with\n"
    "                      hanging, pi is added)\n"
    "  --refine            then refine the free parameters by output error:\n"
    "                      minimise the replayed (open-loop simulated)\n"
    "                      angles' error against each recording, as\n"
    "                      'furuta-sim replay' simulates it, by\n"
    "                      Levenberg-Marquardt; the fragment holds the\n"
    "                      refined values, refine.* comments the rest\n"
    "  --refine-iterations N\n"
    "                      at most N Jacobians (default 50)\n"
    "  -h, --help          print this help and exit\n"
    "Exit status: 0 success, 1 internal error, 2 bad command line or DATA,\n"
    "3 the data do not determine the parameters (or --refine did not\n"
    "converge), 4 output failure.\n";

typedef struct number_option {
    const char *name;
    int positive;        /* 1: > 0, 2: >= 0 */
} number_option;

enum { OPT_CUTOFF, OPT_EQ_CUTOFF, OPT_SWING_CUTOFF, OPT_SWING_EQ_CUTOFF,
       OPT_TRIM_START, OPT_TRIM_END, OPT_WEIGHT_THETA,
       OPT_MIN_SPEED, OPT_RATE, OPT_REFINE_ITER, OPT_COUNT };

static const number_option number_options[OPT_COUNT] = {
    [OPT_CUTOFF] = { "--cutoff", 1 },
    [OPT_EQ_CUTOFF] = { "--eq-cutoff", 1 },
    [OPT_SWING_CUTOFF] = { "--swing-cutoff", 1 },
    [OPT_SWING_EQ_CUTOFF] = { "--swing-eq-cutoff", 1 },
    [OPT_TRIM_START] = { "--trim-start", 2 },
    [OPT_TRIM_END] = { "--trim-end", 2 },
    [OPT_WEIGHT_THETA] = { "--weight-theta", 1 },
    [OPT_MIN_SPEED] = { "--min-speed", 1 },
    [OPT_RATE] = { "--rate", 1 },
    [OPT_REFINE_ITER] = { "--refine-iterations", 1 },
};

typedef struct args {
    const char *data[FU_IDENT_MAX_FILES];
    int ndata;
    double num[OPT_COUNT];
    int given[OPT_COUNT];
    fu_ident_role role[FU_IDENT_NPAR];
    double fixed[FU_IDENT_NPAR];
    int fixed_given[FU_IDENT_NPAR], fit_given[FU_IDENT_NPAR];
    int fit_option;
    int pendulum_only, degrees, theta_hanging, refine;
    const char *motor, *scenario;
    double R_m, k_t, k_m;
    int delay_given, delay_auto, input_hold;
    double delay;
} args;

/* "furuta-sim identify: message" and the hint (cli_util.c). */
#define usage_error(...) fu_cli_usage_error(FU_CMD_IDENTIFY, __VA_ARGS__)

/* A number option's value: strict decimal, given once, > 0 (positive ==
 * 1), >= 0 (2) or any finite value (0); -1 to go on, else the status. */
static int number_value(const char *name, int positive, const char *value,
                        double *out, int *given)
{
    double x;
    if (*given)
        return usage_error("option '%s' given twice", name);
    const char *why = fu_ini_parse_real(value, &x);
    if (why != NULL)
        return usage_error("%s '%s': %s", name, value, why);
    if ((positive == 1 && !(x > 0.0)) || (positive == 2 && !(x >= 0.0)))
        return usage_error("%s needs a number %s, not '%s'", name,
                           positive == 1 ? "> 0" : ">= 0", value);
    *out = x;
    *given = 1;
    return -1;
}

static int parse_number(args *a, int which, const char *value)
{
    const number_option *o = &number_options[which];
    return number_value(o->name, o->positive, value, &a->num[which],
                        &a->given[which]);
}

/* --fix KEY=VALUE */
static int parse_fix(args *a, const char *s)
{
    const char *eq = strchr(s, '=');
    char key[64];
    if (eq == NULL || eq == s || (size_t)(eq - s) >= sizeof key)
        return usage_error("--fix '%s': expected KEY=VALUE", s);
    memcpy(key, s, (size_t)(eq - s));
    key[eq - s] = '\0';
    const int k = fu_ident_param_index(key);
    if (k < 0)
        return usage_error("--fix '%s': unknown parameter '%s' (alpha, beta, "
                           "beta_s, gamma, delta, tau_c, tau_v, tau_c_theta, "
                           "b_theta, theta_offset)", s, key);
    if (a->fixed_given[k])
        return usage_error("--fix %s given twice", key);
    double x;
    const char *why = fu_ini_parse_real(eq + 1, &x);
    if (why != NULL)
        return usage_error("--fix %s '%s': %s", key, eq + 1, why);
    if (k != FU_IDENT_GAMMA && k != FU_IDENT_BETA_S
        && k != FU_IDENT_THETA_OFFSET && !(x >= 0.0))
        return usage_error("--fix %s needs a number >= 0, not '%s'", key,
                           eq + 1);
    a->fixed_given[k] = 1;
    a->fixed[k] = x;
    return -1;
}

/* --fit LIST */
static int parse_fit(args *a, const char *s)
{
    if (a->fit_option)
        return usage_error("option '--fit' given twice");
    a->fit_option = 1;
    char buf[256];
    if (strlen(s) >= sizeof buf)
        return usage_error("--fit '%s': too long", s);
    strcpy(buf, s);
    for (char *p = buf;;) {
        char *comma = strchr(p, ',');
        if (comma)
            *comma = '\0';
        const int k = fu_ident_param_index(p);
        if (k < 0)
            return usage_error("--fit '%s': unknown parameter '%s' (beta_s, "
                               "tau_c_theta, b_theta, theta_offset; the "
                               "others are fitted unless fixed)", s, p);
        if (a->fit_given[k])
            return usage_error("--fit '%s': %s named twice", s, p);
        a->fit_given[k] = 1;
        if (comma == NULL)
            break;
        p = comma + 1;
    }
    return -1;
}

/* --motor R_m=..,k_t=..,k_m=.. */
static int parse_motor(args *a, const char *s)
{
    static const char *const keys[3] = { "R_m", "k_t", "k_m" };
    double *dst[3] = { &a->R_m, &a->k_t, &a->k_m };
    int got[3] = { 0 };
    char buf[256];
    if (strlen(s) >= sizeof buf)
        return usage_error("--motor '%s': too long", s);
    strcpy(buf, s);
    for (char *p = buf;;) {
        char *comma = strchr(p, ',');
        if (comma)
            *comma = '\0';
        char *eq = strchr(p, '=');
        int k = -1;
        if (eq != NULL) {
            *eq = '\0';
            for (int j = 0; j < 3; j++)
                if (strcmp(p, keys[j]) == 0)
                    k = j;
        }
        if (k < 0)
            return usage_error("--motor '%s': expected R_m=OHM,k_t=NM_A,"
                               "k_m=VS_RAD", s);
        if (got[k])
            return usage_error("--motor '%s': %s given twice", s, keys[k]);
        const char *why = fu_ini_parse_real(eq + 1, dst[k]);
        if (why != NULL)
            return usage_error("--motor %s '%s': %s", keys[k], eq + 1, why);
        if (k < 2 ? !(*dst[k] > 0.0) : !(*dst[k] >= 0.0))
            return usage_error("--motor %s needs a number %s, not '%s'",
                               keys[k], k < 2 ? "> 0" : ">= 0", eq + 1);
        got[k] = 1;
        if (comma == NULL)
            break;
        p = comma + 1;
    }
    for (int k = 0; k < 3; k++)
        if (!got[k])
            return usage_error("--motor '%s': %s missing (R_m, k_t and k_m "
                               "are needed)", s, keys[k]);
    return -1;
}

/* One option or operand (fu_cli_scan); -1 to go on, else the status. */
static int take_argument(void *user, fu_cli_option opt, const char *v)
{
    args *a = user;
    for (int k = 0; k < OPT_COUNT && opt != FU_OPT_OPERAND; k++)
        if (strcmp(fu_cli_option_name(opt), number_options[k].name) == 0)
            return parse_number(a, k, v);
    switch (opt) {
    case FU_OPT_HELP:
        return fu_cli_help(usage_text);
    case FU_OPT_FIX:
        return parse_fix(a, v);
    case FU_OPT_FIT:
        return parse_fit(a, v);
    case FU_OPT_MOTOR:
    case FU_OPT_SCENARIO:
        if (a->motor != NULL || a->scenario != NULL)
            return usage_error("the motor given twice (--motor or "
                               "--scenario, once)");
        if (opt == FU_OPT_SCENARIO) {
            a->scenario = v;
            return -1;
        }
        a->motor = v;
        return parse_motor(a, v);
    case FU_OPT_DELAY:
        a->delay_given = 1;
        if (strcmp(v, "auto") == 0) {
            a->delay_auto = 1;
            return -1;
        }
        int dummy = 0;
        return number_value("--delay", 2, v, &a->delay, &dummy);
    case FU_OPT_THETA_ZERO:
        if (strcmp(v, "hanging") == 0)
            a->theta_hanging = 1;
        else if (strcmp(v, "up") != 0)
            return usage_error("--theta-zero '%s': expected up or "
                               "hanging", v);
        return -1;
    case FU_OPT_INPUT:
        if (strcmp(v, "hold") == 0)
            a->input_hold = 1;
        else if (strcmp(v, "linear") == 0)
            a->input_hold = 2;
        else
            return usage_error("--input '%s': expected hold or linear", v);
        return -1;
    case FU_OPT_PENDULUM_ONLY:
        a->pendulum_only = 1;
        return -1;
    case FU_OPT_REFINE:
        a->refine = 1;
        return -1;
    case FU_OPT_DEGREES:
        a->degrees = 1;
        return -1;
    case FU_OPT_OPERAND:
        if (a->ndata == FU_IDENT_MAX_FILES)
            return usage_error("more than %d DATA files",
                               FU_IDENT_MAX_FILES);
        for (int k = 0; k < a->ndata; k++)
            if (strcmp(a->data[k], v) == 0)
                return usage_error("DATA file '%s' given twice", v);
        a->data[a->ndata++] = v;
        return -1;
    default:   /* fu_cli_next gives only identify's options */
        return fu_cli_unhandled(FU_CMD_IDENTIFY, opt);
    }
}

/* Returns -1 to go on, else the exit status to end with. */
static int parse_args(int argc, char **argv, args *a)
{
    const int rc = fu_cli_scan(FU_CMD_IDENTIFY, argc, argv, 1,
                               take_argument, a);
    if (rc >= 0)
        return rc;
    if (a->ndata == 0)
        return usage_error("no DATA file given");
    for (int k = 0; k < FU_IDENT_NPAR; k++)
        if (a->fixed_given[k] && a->fit_given[k])
            return usage_error("%s both fixed (--fix) and fitted (--fit)",
                               fu_ident_param_name(k));
    if (a->given[OPT_REFINE_ITER]) {
        const double n = a->num[OPT_REFINE_ITER];
        if (!a->refine)
            return usage_error("--refine-iterations without --refine");
        if (n != floor(n) || n > 1e6)
            return usage_error("--refine-iterations needs a whole number "
                               "from 1 to 1000000, not '%.17g'", n);
    }
    return -1;
}

static void put_value(const char *key, double v)
{
    printf("# %s = %.17g\n", key, v);
}

static void put_count(const char *key, size_t v)
{
    printf("# %s = %zu\n", key, v);
}

static void put_stats(const fu_ident_result *r, int k);

static void put_param(const fu_ident_result *r, int k)
{
    printf("%s = %.17g\n", fu_ident_param_name(k), r->p[k]);
    put_stats(r, k);
}

/* The comment lines of parameter k (named by identify's names). */
static void put_stats(const fu_ident_result *r, int k)
{
    char key[64];
    const char *name = fu_ident_param_name(k);
    if (r->role[k] == FU_IDENT_FIXED) {
        snprintf(key, sizeof key, "fixed.%s", name);
        put_value(key, r->p[k]);
        return;
    }
    if (r->role[k] == FU_IDENT_TIED) {
        printf("# tied.%s = beta\n", name);
        return;
    }
    snprintf(key, sizeof key, "stderr.%s", name);
    put_value(key, r->se[k]);
    snprintf(key, sizeof key, "rel_stderr.%s", name);
    put_value(key, r->se[k] / fabs(r->raw[k]));
    snprintf(key, sizeof key, "noise_bias.%s", name);
    put_value(key, r->bias[k]);
    snprintf(key, sizeof key, "rel_noise_bias.%s", name);
    put_value(key, r->bias[k] / fabs(r->raw[k]));
    if (r->raw[k] != r->p[k]) {
        snprintf(key, sizeof key, "estimate.%s", name);
        put_value(key, r->raw[k]);
    }
}

static void put_file(const args *a, const fu_ident_result *r, int f)
{
    const fu_ident_file_result *fr = &r->file[f];
    char key[96];
#define FILE_KEY(k) (snprintf(key, sizeof key, "recording.%d.%s", f + 1, k), key)
    printf("# recording.%d = %s\n", f + 1, a->data[f]);
    put_value(FILE_KEY("sample_spacing"), fr->h);
    put_value(FILE_KEY("t_first"), fr->t_first);
    put_value(FILE_KEY("t_last"), fr->t_last);
    put_count(FILE_KEY("rows"), fr->rows);
    put_count(FILE_KEY("jumps"), fr->jumps);
    put_count(FILE_KEY("segments"), fr->segments);
    put_count(FILE_KEY("rows_used.arm"), fr->usable_arm);
    put_count(FILE_KEY("rows_used.pendulum"), fr->usable_pendulum);
    put_count(FILE_KEY("equations.arm"), fr->eq_arm);
    put_count(FILE_KEY("equations.pendulum"), fr->eq_pendulum);
    put_value(FILE_KEY("residual_rms.arm"), fr->rms_arm);
    put_value(FILE_KEY("residual_rms.pendulum"), fr->rms_pendulum);
    put_value(FILE_KEY("noise_rms.arm"), fr->noise_arm);
    put_value(FILE_KEY("noise_rms.pendulum"), fr->noise_pendulum);
    put_value(FILE_KEY("unresolved"), fr->content);
#undef FILE_KEY
}

/* A parameter that has no scenario key (yet): comment lines. */
static void put_comment_param(const fu_ident_result *r, int k,
                              const char *what)
{
    const char *name = fu_ident_param_name(k);
    if (r->role[k] == FU_IDENT_FIXED && r->p[k] == 0.0)
        return;
    printf("\n# %s:\n# %s = %.17g\n", what, name, r->p[k]);
    if (r->role[k] == FU_IDENT_FREE) {
        printf("# stderr.%s = %.17g\n", name, r->se[k]);
        printf("# noise_bias.%s = %.17g\n", name, r->bias[k]);
        if (r->raw[k] != r->p[k])
            printf("# estimate.%s = %.17g\n", name, r->raw[k]);
    } else {
        printf("# fixed.%s = %.17g\n", name, r->p[k]);
    }
}

/* The refinement's lines of parameter k (none unless it was refined). */
static void put_refined(const fu_oe_result *oe, const double *start, int k)
{
    if (oe == NULL)
        return;
    for (int j = 0; j < oe->nfree; j++)
        if (oe->free_index[j] == k) {
            const char *name = fu_ident_param_name(k);
            printf("# refine.start.%s = %.17g\n", name, start[k]);
            printf("# refine.stderr.%s = %.17g\n", name, oe->se[k]);
        }
}

/* The refinement's summary. */
static void put_refine(const args *a, const fu_oe_result *oe)
{
    puts("# refine: output error, Levenberg-Marquardt on the replayed\n"
         "# trajectories (furuta-sim replay's open loop). The values below\n"
         "# are refined; refine.start.P is the least-squares value, which\n"
         "# stderr.P and noise_bias.P are about; refine.stderr.P from the\n"
         "# Jacobian; rms_* of all angles [rad], theta_rms and\n"
         "# tp_max_theta (turning points) per recording");
    printf("# refine.iterations = %d\n", oe->iterations);
    printf("# refine.evaluations = %d\n", oe->evaluations);
    printf("# refine.converged = %s\n", oe->converged == 1 ? "step" : "stall");
    put_count("refine.samples", oe->m);
    put_value("refine.condition_number", oe->cond);
    put_value("refine.rms_before", oe->rms_before);
    put_value("refine.rms_after", oe->rms_after);
    char key[96];
    for (int f = 0; f < a->ndata; f++) {
#define REC_KEY(k) (snprintf(key, sizeof key, "refine.recording.%d.%s", f + 1, k), key)
        put_value(REC_KEY("theta_rms_before"), oe->theta_before[f]);
        put_value(REC_KEY("theta_rms_after"), oe->theta_after[f]);
        put_value(REC_KEY("tp_max_theta_before"), oe->tp_before[f]);
        put_value(REC_KEY("tp_max_theta_after"), oe->tp_after[f]);
#undef REC_KEY
    }
}

static void print_result(const args *a, const fu_ident_options *o,
                         const fu_ident_data *d, const fu_ident_result *r,
                         const fu_oe_result *oe, const double *start)
{
    printf("# furuta-sim identify:");
    for (int f = 0; f < a->ndata; f++)
        printf(" %s", a->data[f]);
    putchar('\n');
    puts("# least squares on eqs. (44)-(46): lumped model (17) with beta_s,\n"
         "# Coulomb + viscous friction (42) on the arm and the pendulum\n"
         "# joint; paste [model] and [friction] into a scenario. Per\n"
         "# parameter P: stderr.P its standard error, noise_bias.P the\n"
         "# error to expect from the noise in the angles (errors in\n"
         "# variables), rel_ the same divided by |P|; fixed.P a given value");
    put_value("cutoff", o->cutoff);
    put_value("eq_cutoff", o->eq_cutoff);
    if (o->swing_cutoff > 0.0) {
        put_value("swing_cutoff", o->swing_cutoff);
        put_value("swing_eq_cutoff", o->swing_eq_cutoff);
    }
    put_value("window", r->window);
    put_value("average_window", r->avg_window);
    put_value("spacing", r->spacing);
    put_value("min_speed", o->min_speed);
    put_value("weight_theta", o->weight_theta);
    put_value("delay", r->delay);
    if (o->R_m > 0.0) {
        put_value("motor.R_m", o->R_m);
        put_value("motor.k_t", o->k_t);
        put_value("motor.k_m", o->k_m);
    }
    put_value("t_first", r->t_first);
    put_value("t_last", r->t_last);
    put_count("recordings", r->nfiles);
    put_count("rows", r->rows);
    put_count("rows_estimated", r->estimated);
    put_count("rows_slow", r->slow);
    put_count("rows_used.arm", r->usable_arm);
    put_count("rows_used.pendulum", r->usable_pendulum);
    put_count("equations.arm", r->eq_arm);
    put_count("equations.pendulum", r->eq_pendulum);
    long unwrapped = 0;
    for (int f = 0; f < a->ndata; f++)
        unwrapped += d[f].unwrapped;
    printf("# unwrapped = %ld\n", unwrapped);
    put_value("condition_number", r->cond);
    printf("# singular_values = ");
    for (int k = 0; k < r->nfree; k++)
        printf(k ? ", %.17g" : "%.17g", r->sv[k]);
    putchar('\n');
    put_value("residual_rms", r->rms);
    put_value("residual_rms.arm", r->rms_arm);
    put_value("residual_rms.pendulum", r->rms_pendulum);
    put_value("noise_rms.arm", r->noise_arm);
    put_value("noise_rms.pendulum", r->noise_pendulum);
    for (int f = 0; f < a->ndata; f++)
        put_file(a, r, f);
    for (int k = 0; k < r->nwarnings; k++)
        printf("# warning: %s\n", r->warnings[k]);
    if (oe != NULL)
        put_refine(a, oe);
    const int pend_coulomb = r->role[FU_IDENT_TAU_C_THETA] != FU_IDENT_FIXED
                             || r->p[FU_IDENT_TAU_C_THETA] != 0.0;
    puts("[model]");
    static const int model_keys[] = { FU_IDENT_ALPHA, FU_IDENT_BETA,
                                      FU_IDENT_BETA_S, FU_IDENT_GAMMA,
                                      FU_IDENT_DELTA, FU_IDENT_B_THETA };
    for (size_t j = 0; j < sizeof model_keys / sizeof *model_keys; j++) {
        const int k = model_keys[j];
        if (r->role[k] == FU_IDENT_UNUSED || r->role[k] == FU_IDENT_TIED)
            continue;
        /* the pendulum's viscous friction when it is in the model, here
         * when it has no Coulomb part ([pendulum_friction] below) */
        if (k == FU_IDENT_B_THETA
            && ((r->role[k] == FU_IDENT_FIXED && r->p[k] == 0.0)
                || pend_coulomb))
            continue;
        put_param(r, k);
        put_refined(oe, start, k);
    }
    if (r->role[FU_IDENT_BETA_S] == FU_IDENT_TIED)
        printf("# tied.beta_s = beta\n");
    if (r->role[FU_IDENT_TAU_C] != FU_IDENT_UNUSED) {
        puts("\n[friction]\nmodel = coulomb");
        put_param(r, FU_IDENT_TAU_C);
        put_refined(oe, start, FU_IDENT_TAU_C);
        put_param(r, FU_IDENT_TAU_V);
        put_refined(oe, start, FU_IDENT_TAU_V);
    }
    if (pend_coulomb) {
        /* the scenario's keys: tau_c_theta is [pendulum_friction] tau_c,
         * b_theta its tau_v */
        printf("\n[pendulum_friction]\nmodel = coulomb\n");
        printf("tau_c = %.17g\n", r->p[FU_IDENT_TAU_C_THETA]);
        put_stats(r, FU_IDENT_TAU_C_THETA);
        put_refined(oe, start, FU_IDENT_TAU_C_THETA);
        printf("tau_v = %.17g\n", r->p[FU_IDENT_B_THETA]);
        put_stats(r, FU_IDENT_B_THETA);
        put_refined(oe, start, FU_IDENT_B_THETA);
    }
    put_comment_param(r, FU_IDENT_THETA_OFFSET,
                      "the logs' theta offset [rad]: the true theta is the "
                      "logged one plus this");
    put_refined(oe, start, FU_IDENT_THETA_OFFSET);
}

/* The options from the arguments; -1 to go on, else an exit status. */
static int make_options(const args *a, fu_ident_options *o,
                        fu_ident_read_options *ro)
{
    fu_ident_default_options(o);
    if (a->given[OPT_CUTOFF])
        o->cutoff = a->num[OPT_CUTOFF];
    o->eq_cutoff = a->given[OPT_EQ_CUTOFF] ? a->num[OPT_EQ_CUTOFF]
                                           : o->cutoff / FU_IDENT_EQ_RATIO;
    if (a->given[OPT_SWING_CUTOFF])
        o->swing_cutoff = a->num[OPT_SWING_CUTOFF];
    if (a->given[OPT_SWING_EQ_CUTOFF] && !a->given[OPT_SWING_CUTOFF]) {
        return usage_error("--swing-eq-cutoff needs --swing-cutoff");
    }
    o->swing_eq_cutoff = a->given[OPT_SWING_EQ_CUTOFF]
                         ? a->num[OPT_SWING_EQ_CUTOFF]
                         : o->swing_cutoff / FU_IDENT_EQ_RATIO;
    if (a->given[OPT_TRIM_START])
        o->trim_start = a->num[OPT_TRIM_START];
    if (a->given[OPT_TRIM_END])
        o->trim_end = a->num[OPT_TRIM_END];
    if (a->given[OPT_WEIGHT_THETA])
        o->weight_theta = a->num[OPT_WEIGHT_THETA];
    if (a->given[OPT_MIN_SPEED])
        o->min_speed = a->num[OPT_MIN_SPEED];
    for (int k = 0; k < FU_IDENT_NPAR; k++) {
        if (a->fit_given[k])
            o->role[k] = FU_IDENT_FREE;
        if (a->fixed_given[k]) {
            o->role[k] = FU_IDENT_FIXED;
            o->fixed[k] = a->fixed[k];
        }
    }
    o->pendulum_only = a->pendulum_only;
    o->delay = a->delay;
    o->delay_auto = a->delay_auto;
    o->input_hold = a->input_hold;
    if (a->motor != NULL) {
        o->R_m = a->R_m;
        o->k_t = a->k_t;
        o->k_m = a->k_m;
    } else if (a->scenario != NULL) {
        fu_scenario sc;
        fu_error err;
        fu_error_clear(&err);
        if (fu_scenario_load(a->scenario, NULL, 0, &sc, &err) != 0) {
            fprintf(stderr, "%s\n", err.msg);
            return EXIT_USAGE;
        }
        const int has_motor = sc.ctl.R_m > 0.0;
        o->R_m = sc.ctl.R_m;
        o->k_t = sc.ctl.k_t;
        o->k_m = sc.ctl.k_m;
        fu_scenario_free(&sc);
        if (!has_motor)
            return usage_error("--scenario %s has no [motor] section (R_m, "
                               "k_t, k_m)", a->scenario);
    }
    fu_ident_default_read_options(ro);
    /* with several files, one may be a free swing with the arm locked
     * (no phi, no input: row 2 alone) */
    ro->need_phi = !a->pendulum_only && a->ndata == 1;
    ro->need_input = !a->pendulum_only && a->ndata == 1;
    ro->volts = o->R_m > 0.0;
    ro->rate = a->given[OPT_RATE] ? a->num[OPT_RATE] : 0.0;
    ro->degrees = a->degrees;
    ro->theta_hanging = a->theta_hanging;
    return -1;
}

int fu_cli_ident(int argc, char **argv)
{
    args a;
    memset(&a, 0, sizeof a);
    int status = parse_args(argc, argv, &a);
    if (status >= 0)
        return status;
    fu_ident_options o;
    fu_ident_read_options ro;
    status = make_options(&a, &o, &ro);
    if (status >= 0)
        return status;

    /* everything is printed after the last possible failure */
    static char outbuf[1 << 16];
    setvbuf(stdout, outbuf, _IOFBF, sizeof outbuf);

    fu_ident_data d[FU_IDENT_MAX_FILES];
    fu_error err;
    int nread = 0;
    status = -1;
    for (; nread < a.ndata; nread++) {
        fu_error_clear(&err);
        if (fu_ident_load_with(a.data[nread], &ro, &d[nread], &err) != 0) {
            fprintf(stderr, "%s\n", err.msg);
            status = strstr(err.msg, "out of memory") ? EXIT_INTERNAL
                                                      : EXIT_USAGE;
            break;
        }
        d[nread].name = strcmp(a.data[nread], "-") == 0 ? "<stdin>"
                                                        : a.data[nread];
    }
    fu_ident_result *r = NULL;
    if (status < 0 && (r = calloc(1, sizeof *r)) == NULL) {
        fputs("furuta-sim identify: out of memory\n", stderr);
        status = EXIT_INTERNAL;
    }
    if (status < 0) {
        fu_error_clear(&err);
        const fu_ident_status st = fu_ident_run_many(d, (size_t)a.ndata, &o,
                                                     r, &err);
        char pre[300] = "";
        if (a.ndata == 1)
            snprintf(pre, sizeof pre, "%s: ", d[0].name);
        fu_oe_result *oe = NULL;
        double start[FU_IDENT_NPAR];
        memcpy(start, r->p, sizeof start);
        fu_ident_status so = FU_IDENT_OK;
        if (st == FU_IDENT_OK && a.refine) {
            oe = calloc(1, sizeof *oe);
            fu_oe_options ro_oe;
            fu_oe_default_options(&ro_oe);
            if (a.given[OPT_REFINE_ITER])
                ro_oe.max_iter = (int)a.num[OPT_REFINE_ITER];
            fu_error_clear(&err);
            so = oe == NULL ? FU_IDENT_NOMEM
                 : fu_oe_refine(d, (size_t)a.ndata, &o, r, &ro_oe, oe, &err);
            if (oe == NULL)
                fu_error_code_set(&err, FU_ERR_NOMEM, "out of memory");
            if (so == FU_IDENT_OK) {
                /* the fragment gets the refined values */
                for (int j = 0; j < oe->nfree; j++) {
                    const int k = oe->free_index[j];
                    r->p[k] = r->raw[k] = oe->p[k];
                }
            }
        }
        if (st == FU_IDENT_OK && so == FU_IDENT_OK) {
            for (int k = 0; k < r->nwarnings; k++)
                fprintf(stderr, "furuta-sim identify: warning: %s\n",
                        r->warnings[k]);
            print_result(&a, &o, d, r, oe, start);
            status = EXIT_OK;
        } else if (st == FU_IDENT_OK) {
            fprintf(stderr, "furuta-sim identify: %s%s\n", pre, err.msg);
            status = so == FU_IDENT_NOMEM ? EXIT_INTERNAL
                     : so == FU_IDENT_BAD_OPTIONS ? EXIT_USAGE
                                                  : EXIT_NOT_IDENTIFIED;
        } else {
            fprintf(stderr, "furuta-sim identify: %s%s\n", pre, err.msg);
            status = st == FU_IDENT_NOMEM ? EXIT_INTERNAL
                     : st == FU_IDENT_BAD_OPTIONS ? EXIT_USAGE
                                                  : EXIT_NOT_IDENTIFIED;
        }
        free(oe);
    }
    free(r);
    for (int k = 0; k < nread; k++)
        fu_ident_data_free(&d[k]);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fputs("furuta-sim: writing output failed\n", stderr);
        if (status == EXIT_OK)
            status = EXIT_OUTPUT;
    }
    return status;
}
