/* furuta-sim identify: least-squares identification of alpha..delta,
 * tau_c and tau_v from a measured trajectory (eqs. 44-46; the method is in
 * furuta/ident.h).
 *
 * Options are parsed strictly, the data read and the fit made before
 * anything is printed, so that a failure leaves stdout empty. The output is
 * a scenario fragment, [model] and [friction], that furuta-sim accepts as
 * it stands; the diagnostics are "# KEY = VALUE" comment lines (KEY of
 * letters, digits, '_' and '.'), warnings "# warning: ..." lines, also
 * repeated on stderr. */
#include "cli_ident.h"
#include "cli_output.h"
#include "cli_util.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "furuta/error.h"
#include "furuta/ident.h"
#include "furuta/ini.h"

static const char *const usage_text =
    "Usage: furuta-sim identify [--cutoff HZ] [--eq-cutoff HZ] [--trim-start S]\n"
    "                           [--trim-end S] [--weight-theta W]\n"
    "                           [--min-speed RAD_S] DATA\n"
    "\n"
    "Fits alpha, beta, gamma, delta (eq. 17), tau_c and tau_v (Coulomb +\n"
    "viscous friction on the arm, eq. 42) to a measured trajectory by least\n"
    "squares on the regressor form of eqs. (44)-(46), and prints them as the\n"
    "[model] and [friction] sections of a scenario, with standard errors, the\n"
    "condition number and the residual RMS as '# name = value' comments.\n"
    "\n"
    "DATA is a CSV file (- reads standard input) with a header naming at\n"
    "least the columns t, phi, theta, tau_u (any order; others are ignored);\n"
    "time stamps need not be uniform.\n"
    "  --cutoff HZ         the differentiation's cutoff (default 15): the\n"
    "                      velocities and accelerations come from local\n"
    "                      degree-6 fits over +-1.3735/HZ s; the motion's\n"
    "                      content should lie below HZ/4\n"
    "  --eq-cutoff HZ      the low-pass applied alike to every regressor\n"
    "                      column and to tau_u, <= HZ (default HZ/5); it\n"
    "                      filters the noise out of the accelerations\n"
    "  --trim-start S      drop the first S seconds (default 0)\n"
    "  --trim-end S        drop the last S seconds (default 0)\n"
    "  --weight-theta W    weight of the pendulum's equation (default 1)\n"
    "  --min-speed RAD_S   the arm counts as at rest below this speed; its\n"
    "                      equation is not used within one window of such\n"
    "                      samples (default 0.05)\n"
    "  -h, --help          print this help and exit\n"
    "Exit status: 0 success, 1 internal error, 2 bad command line or DATA,\n"
    "3 the data do not determine the parameters, 4 output failure.\n";

/* The number options, in the order of args.num, with their range. */
typedef struct number_option {
    fu_cli_option opt;
    int positive;        /* 1: > 0, 2: >= 0 */
} number_option;

enum { OPT_CUTOFF, OPT_EQ_CUTOFF, OPT_TRIM_START, OPT_TRIM_END, OPT_WEIGHT_THETA,
       OPT_MIN_SPEED, OPT_COUNT };

static const number_option number_options[OPT_COUNT] = {
    [OPT_CUTOFF] = { FU_OPT_CUTOFF, 1 },
    [OPT_EQ_CUTOFF] = { FU_OPT_EQ_CUTOFF, 1 },
    [OPT_TRIM_START] = { FU_OPT_TRIM_START, 2 },
    [OPT_TRIM_END] = { FU_OPT_TRIM_END, 2 },
    [OPT_WEIGHT_THETA] = { FU_OPT_WEIGHT_THETA, 1 },
    [OPT_MIN_SPEED] = { FU_OPT_MIN_SPEED, 1 },
};

typedef struct args {
    const char *data;
    double num[OPT_COUNT];
    int given[OPT_COUNT];
} args;

/* One option or operand; returns -1 to go on, else the exit status. */
static int take_argument(args *a, fu_cli_option opt, const char *v)
{
    if (opt == FU_OPT_HELP)
        return fu_cli_help(usage_text);
    if (opt == FU_OPT_OPERAND) {
        if (a->data != NULL)
            return fu_cli_usage_error(FU_CMD_IDENTIFY, "more than one DATA "
                                      "file given ('%s')", v);
        a->data = v;
        return -1;
    }
    for (int k = 0; k < OPT_COUNT; k++) {
        if (number_options[k].opt == opt) {
            a->given[k] = 1;
            return fu_cli_number(FU_CMD_IDENTIFY, opt,
                                 number_options[k].positive, v, &a->num[k]);
        }
    }
    /* fu_cli_next gives only identify's options */
    return fu_cli_usage_error(FU_CMD_IDENTIFY, "option '%s' is not handled",
                              fu_cli_option_name(opt));
}

/* Returns -1 to go on, else the exit status to end with. */
static int parse_args(int argc, char **argv, args *a)
{
    fu_cli_args scan;
    fu_cli_args_init(&scan, FU_CMD_IDENTIFY, argc, argv, 1);
    fu_cli_option opt;
    const char *v;
    int rc;
    while ((rc = fu_cli_next(&scan, &opt, &v)) < 0)
        if ((rc = take_argument(a, opt, v)) >= 0)
            return rc;
    if (rc > 0)
        return rc;
    if (a->data == NULL)
        return fu_cli_usage_error(FU_CMD_IDENTIFY, "no DATA file given");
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

static void put_param(const fu_ident_result *r, int k)
{
    char key[64];
    printf("%s = %.17g\n", fu_ident_param_name(k), r->p[k]);
    snprintf(key, sizeof key, "stderr.%s", fu_ident_param_name(k));
    put_value(key, r->se[k]);
    snprintf(key, sizeof key, "rel_stderr.%s", fu_ident_param_name(k));
    put_value(key, r->se[k] / fabs(r->raw[k]));
    snprintf(key, sizeof key, "noise_bias.%s", fu_ident_param_name(k));
    put_value(key, r->bias[k]);
    snprintf(key, sizeof key, "rel_noise_bias.%s", fu_ident_param_name(k));
    put_value(key, r->bias[k] / fabs(r->raw[k]));
    if (r->raw[k] != r->p[k]) {
        snprintf(key, sizeof key, "estimate.%s", fu_ident_param_name(k));
        put_value(key, r->raw[k]);
    }
}

static void print_result(const args *a, const fu_ident_options *o,
                         const fu_ident_data *d, const fu_ident_result *r)
{
    printf("# furuta-sim identify: %s\n", a->data);
    puts("# least squares on eqs. (44)-(46): lumped model (17), Coulomb +\n"
         "# viscous friction (42) on the arm, none on the pendulum joint;\n"
         "# paste [model] and [friction] into a scenario. Per parameter P:\n"
         "# stderr.P its standard error, noise_bias.P the error to expect\n"
         "# from the noise in the angles (errors in variables), rel_ the\n"
         "# same divided by |P|");
    put_value("cutoff", o->cutoff);
    put_value("eq_cutoff", o->eq_cutoff);
    put_value("window", r->window);
    put_value("average_window", r->avg_window);
    put_value("spacing", r->spacing);
    put_value("min_speed", o->min_speed);
    put_value("weight_theta", o->weight_theta);
    put_value("t_first", r->t_first);
    put_value("t_last", r->t_last);
    put_count("rows", r->rows);
    put_count("rows_estimated", r->estimated);
    put_count("rows_slow", r->slow);
    put_count("rows_used.arm", r->usable_arm);
    put_count("rows_used.pendulum", r->usable_pendulum);
    put_count("equations.arm", r->eq_arm);
    put_count("equations.pendulum", r->eq_pendulum);
    printf("# unwrapped = %ld\n", d->unwrapped);
    put_value("condition_number", r->cond);
    printf("# singular_values = ");
    for (int k = 0; k < FU_IDENT_NPAR; k++)
        printf(k ? ", %.17g" : "%.17g", r->sv[k]);
    putchar('\n');
    put_value("residual_rms", r->rms);
    put_value("residual_rms.arm", r->rms_arm);
    put_value("residual_rms.pendulum", r->rms_pendulum);
    for (int k = 0; k < r->nwarnings; k++)
        printf("# warning: %s\n", r->warnings[k]);
    puts("[model]");
    for (int k = 0; k < 4; k++)
        put_param(r, k);
    puts("\n[friction]\nmodel = coulomb");
    for (int k = 4; k < FU_IDENT_NPAR; k++)
        put_param(r, k);
}

int fu_cli_ident(int argc, char **argv)
{
    args a;
    memset(&a, 0, sizeof a);
    int status = parse_args(argc, argv, &a);
    if (status >= 0)
        return status;
    fu_ident_options o;
    fu_ident_default_options(&o);
    if (a.given[OPT_CUTOFF])
        o.cutoff = a.num[OPT_CUTOFF];
    o.eq_cutoff = a.given[OPT_EQ_CUTOFF] ? a.num[OPT_EQ_CUTOFF]
                                         : o.cutoff / FU_IDENT_EQ_RATIO;
    if (a.given[OPT_TRIM_START])
        o.trim_start = a.num[OPT_TRIM_START];
    if (a.given[OPT_TRIM_END])
        o.trim_end = a.num[OPT_TRIM_END];
    if (a.given[OPT_WEIGHT_THETA])
        o.weight_theta = a.num[OPT_WEIGHT_THETA];
    if (a.given[OPT_MIN_SPEED])
        o.min_speed = a.num[OPT_MIN_SPEED];

    /* everything is printed after the last possible failure */
    static char outbuf[1 << 16];
    setvbuf(stdout, outbuf, _IOFBF, sizeof outbuf);

    fu_ident_data d;
    fu_error err;
    fu_error_clear(&err);
    fu_cli_input in;
    if (fu_cli_open_input(a.data, &in, &err) != 0)
        return fu_cli_report(&err);
    const int loaded = fu_ident_read(in.fp, in.name, &d, &err);
    fu_cli_close_input(&in);
    if (loaded != 0)
        return fu_cli_report(&err);
    fu_ident_result r;
    if (fu_ident_run(&d, &o, &r, &err) == FU_IDENT_OK) {
        for (int k = 0; k < r.nwarnings; k++)
            fu_cli_error(FU_CMD_IDENTIFY, "%s: warning: %s", in.name,
                         r.warnings[k]);
        print_result(&a, &o, &d, &r);
        status = FU_EXIT_OK;
    } else {
        fu_cli_error(FU_CMD_IDENTIFY, "%s: %s", in.name, err.msg);
        status = fu_error_exit_status(&err);
    }
    fu_ident_data_free(&d);
    return fu_cli_finish_stdout(status);
}
