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
#include "cli_util.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "furuta/error.h"
#include "furuta/ident.h"
#include "furuta/ini.h"

enum { EXIT_OK = FU_EXIT_OK, EXIT_INTERNAL = FU_EXIT_INTERNAL,
       EXIT_USAGE = FU_EXIT_USAGE, EXIT_NOT_IDENTIFIED = FU_EXIT_SOLVER,
       EXIT_OUTPUT = FU_EXIT_OUTPUT };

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

typedef struct number_option {
    const char *name;
    int positive;        /* 1: > 0, 2: >= 0 */
} number_option;

enum { OPT_CUTOFF, OPT_EQ_CUTOFF, OPT_TRIM_START, OPT_TRIM_END, OPT_WEIGHT_THETA,
       OPT_MIN_SPEED, OPT_COUNT };

static const number_option number_options[OPT_COUNT] = {
    [OPT_CUTOFF] = { "--cutoff", 1 },
    [OPT_EQ_CUTOFF] = { "--eq-cutoff", 1 },
    [OPT_TRIM_START] = { "--trim-start", 2 },
    [OPT_TRIM_END] = { "--trim-end", 2 },
    [OPT_WEIGHT_THETA] = { "--weight-theta", 1 },
    [OPT_MIN_SPEED] = { "--min-speed", 1 },
};

typedef struct args {
    const char *data;
    double num[OPT_COUNT];
    int given[OPT_COUNT];
} args;

/* "furuta-sim identify: message" and the hint (cli_util.c). */
#define usage_error(...) fu_cli_usage_error("identify", __VA_ARGS__)

static int parse_number(args *a, int which, const char *value)
{
    const number_option *o = &number_options[which];
    return fu_cli_number("identify", o->name, o->positive, value,
                         &a->num[which], &a->given[which]);
}

/* Returns -1 to go on, else the exit status to end with. */
static int parse_args(int argc, char **argv, args *a)
{
    for (int i = 1; i < argc; i++) {
        const char *s = argv[i];
        const char *next = i + 1 < argc ? argv[i + 1] : NULL;
        int which = -1;
        for (int k = 0; k < OPT_COUNT; k++)
            if (strcmp(s, number_options[k].name) == 0)
                which = k;
        if (strcmp(s, "-h") == 0 || strcmp(s, "--help") == 0) {
            fputs(usage_text, stdout);
            return fflush(stdout) == 0 && !ferror(stdout) ? EXIT_OK
                                                         : EXIT_OUTPUT;
        }
        if (which >= 0) {
            if (next == NULL)
                return usage_error("option '%s' needs an argument", s);
            const int rc = parse_number(a, which, next);
            if (rc >= 0)
                return rc;
            i++;
        } else if (s[0] == '-' && s[1] != '\0') {
            return usage_error("unknown option '%s'", s);
        } else if (a->data != NULL) {
            return usage_error("more than one DATA file given ('%s')", s);
        } else {
            a->data = s;
        }
    }
    if (a->data == NULL)
        return usage_error("no DATA file given");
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
    if (fu_ident_load(a.data, &d, &err) != 0) {
        fprintf(stderr, "%s\n", err.msg);
        return strstr(err.msg, "out of memory") ? EXIT_INTERNAL : EXIT_USAGE;
    }
    fu_ident_result r;
    const fu_ident_status st = fu_ident_run(&d, &o, &r, &err);
    const char *name = strcmp(a.data, "-") == 0 ? "<stdin>" : a.data;
    switch (st) {
    case FU_IDENT_OK:
        for (int k = 0; k < r.nwarnings; k++)
            fprintf(stderr, "furuta-sim identify: %s: warning: %s\n", name,
                    r.warnings[k]);
        print_result(&a, &o, &d, &r);
        status = EXIT_OK;
        break;
    case FU_IDENT_NOMEM:
        fprintf(stderr, "furuta-sim identify: %s: %s\n", name, err.msg);
        status = EXIT_INTERNAL;
        break;
    case FU_IDENT_BAD_OPTIONS:
        fprintf(stderr, "furuta-sim identify: %s: %s\n", name, err.msg);
        status = EXIT_USAGE;
        break;
    case FU_IDENT_NOT_IDENTIFIED:
        fprintf(stderr, "furuta-sim identify: %s: %s\n", name, err.msg);
        status = EXIT_NOT_IDENTIFIED;
        break;
    }
    fu_ident_data_free(&d);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fputs("furuta-sim: writing output failed\n", stderr);
        if (status == EXIT_OK)
            status = EXIT_OUTPUT;
    }
    return status;
}
