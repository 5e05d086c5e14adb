/* The scenario loader: INI text and --set overrides in, a validated
 * fu_scenario out; and the way back, describe (see furuta/scenario.h).
 *
 * Loading is three passes over one table of known keys. The lexer (ini.c)
 * hands every line to on_line(), which checks section and key, rejects a
 * duplicate, and parses the value by its kind and range: so the first bad
 * line of the file is the one reported. The --set overrides then go through
 * the same store_value(), replacing what the file said. Last, finish_*()
 * apply the rules that involve several keys (exactly one parameter set, keys
 * a friction model or input type does not use, tau_s >= tau_c, required
 * keys) and fill in the defaults. Errors name the place a value came from:
 * "FILE:LINE: " or "--set SECTION.KEY=VALUE: ".
 *
 * The loader stores what the file says and checks limits cheaply; what
 * only a run needs is computed when one starts (fu_sim_run): the gains
 * designed from poles (fu_control_resolve) and the input's pieces, such as
 * a multisine's extrema (fu_input_prepare). */
/* realpath() is an XSI function, beyond the project's POSIX.1-2008 base. */
#define _XOPEN_SOURCE 700

#include "furuta/scenario.h"

#include "furuta/ini.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

typedef enum section {
    SEC_MODEL, SEC_FRICTION, SEC_INITIAL, SEC_INPUT, SEC_MOTOR, SEC_SOLVER,
    SEC_OUTPUT, SEC_PENDULUM_FRICTION, SEC_COUNT
} section;

static const char *const section_names[SEC_COUNT] = {
    "model", "friction", "initial", "input", "motor", "solver", "output",
    "pendulum_friction",
};

typedef enum key_id {
    KEY_M_P, KEY_L_P, KEY_M_A, KEY_L_A, KEY_M, KEY_J, KEY_G,
    KEY_J_ARM, KEY_L_CM, KEY_J_PX, KEY_J_PY, KEY_J_PZ,
    KEY_ALPHA, KEY_BETA, KEY_GAMMA, KEY_DELTA, KEY_BETA_S, KEY_B_THETA,
    KEY_FRICTION_MODEL, KEY_TAU_C, KEY_TAU_S, KEY_TAU_V, KEY_PHIDOT_EPS,
    KEY_PHI, KEY_PHIDOT, KEY_THETA, KEY_THETADOT,
    KEY_TYPE, KEY_VALUE, KEY_TIME, KEY_START, KEY_SLOPE,
    KEY_AMPLITUDE, KEY_FREQUENCY, KEY_PHASE, KEY_OFFSET, KEY_FILE,
    KEY_ABOUT, KEY_GAINS, KEY_OMEGA1, KEY_ZETA1, KEY_OMEGA2, KEY_ZETA2,
    KEY_PERIOD, KEY_LIMIT, KEY_GAIN, KEY_CATCH_ANGLE,
    KEY_F0, KEY_F1, KEY_DURATION, KEY_FREQUENCIES,
    KEY_INTERPOLATION, KEY_DELAY,
    KEY_R_M, KEY_K_T, KEY_K_M, KEY_U_MAX,
    KEY_T_END, KEY_METHOD, KEY_RTOL, KEY_ATOL, KEY_MAX_STEP, KEY_MAX_STEPS,
    KEY_MAX_EVENTS,
    KEY_DT, KEY_COLUMNS, KEY_PRECISION, KEY_EVENTS,
    KEY_ENCODER_COUNTS, KEY_NOISE_STD, KEY_SEED,
    KEY_PF_MODEL, KEY_PF_TAU_C, KEY_PF_TAU_S, KEY_PF_TAU_V,
    KEY_COUNT
} key_id;

typedef enum kind {
    KIND_REAL,       /* strict decimal double */
    KIND_LONG,       /* strict decimal integer */
    KIND_BOOL,       /* true | false */
    KIND_METHOD,     /* adams | bdf */
    KIND_FRICTION,   /* fu_friction_model_parse */
    KIND_PEND_FRICTION,   /* the same but karnopp */
    KIND_INPUT,      /* fu_input_type_parse */
    KIND_COLUMNS,    /* fu_csv_parse_columns */
    KIND_ABOUT,      /* fu_control_about_parse */
    KIND_GAINS,      /* four strict reals, comma-separated */
    KIND_FREQS,      /* 1..FU_INPUT_MAX_SINES increasing reals > 0 */
    KIND_INTERP,     /* fu_input_interp_parse */
    KIND_PATH        /* non-empty text */
} kind;

typedef enum range {
    RANGE_ANY, RANGE_POSITIVE, RANGE_NONNEGATIVE, RANGE_UNIT_OPEN,
    RANGE_AT_LEAST_1, RANGE_PRECISION, RANGE_ANGLE
} range;

typedef struct key_spec {
    section sec;
    const char *name;
    kind kind;
    range range;
} key_spec;

/* Every key a scenario may hold; the single-key ranges are checked as each
 * value is read (README: the keys, their units, defaults and ranges). */
static const key_spec keys[KEY_COUNT] = {
    [KEY_M_P] = { SEC_MODEL, "m_p", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_L_P] = { SEC_MODEL, "l_p", KIND_REAL, RANGE_POSITIVE },
    [KEY_M_A] = { SEC_MODEL, "m_a", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_L_A] = { SEC_MODEL, "l_a", KIND_REAL, RANGE_POSITIVE },
    [KEY_M] = { SEC_MODEL, "M", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_J] = { SEC_MODEL, "J", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_G] = { SEC_MODEL, "g", KIND_REAL, RANGE_POSITIVE },
    [KEY_J_ARM] = { SEC_MODEL, "J_arm", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_L_CM] = { SEC_MODEL, "l_cm", KIND_REAL, RANGE_POSITIVE },
    [KEY_J_PX] = { SEC_MODEL, "J_px", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_J_PY] = { SEC_MODEL, "J_py", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_J_PZ] = { SEC_MODEL, "J_pz", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_ALPHA] = { SEC_MODEL, "alpha", KIND_REAL, RANGE_POSITIVE },
    [KEY_BETA] = { SEC_MODEL, "beta", KIND_REAL, RANGE_POSITIVE },
    [KEY_GAMMA] = { SEC_MODEL, "gamma", KIND_REAL, RANGE_ANY },
    [KEY_DELTA] = { SEC_MODEL, "delta", KIND_REAL, RANGE_POSITIVE },
    [KEY_BETA_S] = { SEC_MODEL, "beta_s", KIND_REAL, RANGE_ANY },
    [KEY_B_THETA] = { SEC_MODEL, "b_theta", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_FRICTION_MODEL] = { SEC_FRICTION, "model", KIND_FRICTION, RANGE_ANY },
    [KEY_TAU_C] = { SEC_FRICTION, "tau_c", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_TAU_S] = { SEC_FRICTION, "tau_s", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_TAU_V] = { SEC_FRICTION, "tau_v", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_PHIDOT_EPS] = { SEC_FRICTION, "phidot_eps", KIND_REAL,
                         RANGE_POSITIVE },
    [KEY_PHI] = { SEC_INITIAL, "phi", KIND_REAL, RANGE_ANY },
    [KEY_PHIDOT] = { SEC_INITIAL, "phidot", KIND_REAL, RANGE_ANY },
    [KEY_THETA] = { SEC_INITIAL, "theta", KIND_REAL, RANGE_ANY },
    [KEY_THETADOT] = { SEC_INITIAL, "thetadot", KIND_REAL, RANGE_ANY },
    [KEY_TYPE] = { SEC_INPUT, "type", KIND_INPUT, RANGE_ANY },
    [KEY_VALUE] = { SEC_INPUT, "value", KIND_REAL, RANGE_ANY },
    [KEY_TIME] = { SEC_INPUT, "time", KIND_REAL, RANGE_ANY },
    [KEY_START] = { SEC_INPUT, "start", KIND_REAL, RANGE_ANY },
    [KEY_SLOPE] = { SEC_INPUT, "slope", KIND_REAL, RANGE_ANY },
    [KEY_AMPLITUDE] = { SEC_INPUT, "amplitude", KIND_REAL, RANGE_ANY },
    [KEY_FREQUENCY] = { SEC_INPUT, "frequency", KIND_REAL, RANGE_POSITIVE },
    [KEY_PHASE] = { SEC_INPUT, "phase", KIND_REAL, RANGE_ANY },
    [KEY_OFFSET] = { SEC_INPUT, "offset", KIND_REAL, RANGE_ANY },
    [KEY_FILE] = { SEC_INPUT, "file", KIND_PATH, RANGE_ANY },
    [KEY_ABOUT] = { SEC_INPUT, "about", KIND_ABOUT, RANGE_ANY },
    [KEY_GAINS] = { SEC_INPUT, "gains", KIND_GAINS, RANGE_ANY },
    [KEY_OMEGA1] = { SEC_INPUT, "omega1", KIND_REAL, RANGE_POSITIVE },
    [KEY_ZETA1] = { SEC_INPUT, "zeta1", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_OMEGA2] = { SEC_INPUT, "omega2", KIND_REAL, RANGE_POSITIVE },
    [KEY_ZETA2] = { SEC_INPUT, "zeta2", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_PERIOD] = { SEC_INPUT, "period", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_LIMIT] = { SEC_INPUT, "limit", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_GAIN] = { SEC_INPUT, "gain", KIND_REAL, RANGE_POSITIVE },
    [KEY_CATCH_ANGLE] = { SEC_INPUT, "catch_angle", KIND_REAL, RANGE_ANGLE },
    [KEY_F0] = { SEC_INPUT, "f0", KIND_REAL, RANGE_POSITIVE },
    [KEY_F1] = { SEC_INPUT, "f1", KIND_REAL, RANGE_POSITIVE },
    [KEY_DURATION] = { SEC_INPUT, "duration", KIND_REAL, RANGE_POSITIVE },
    [KEY_FREQUENCIES] = { SEC_INPUT, "frequencies", KIND_FREQS, RANGE_ANY },
    [KEY_INTERPOLATION] = { SEC_INPUT, "interpolation", KIND_INTERP,
                            RANGE_ANY },
    [KEY_DELAY] = { SEC_INPUT, "delay", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_R_M] = { SEC_MOTOR, "R_m", KIND_REAL, RANGE_POSITIVE },
    [KEY_K_T] = { SEC_MOTOR, "k_t", KIND_REAL, RANGE_POSITIVE },
    [KEY_K_M] = { SEC_MOTOR, "k_m", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_U_MAX] = { SEC_MOTOR, "u_max", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_T_END] = { SEC_SOLVER, "t_end", KIND_REAL, RANGE_POSITIVE },
    [KEY_METHOD] = { SEC_SOLVER, "method", KIND_METHOD, RANGE_ANY },
    [KEY_RTOL] = { SEC_SOLVER, "rtol", KIND_REAL, RANGE_UNIT_OPEN },
    [KEY_ATOL] = { SEC_SOLVER, "atol", KIND_REAL, RANGE_POSITIVE },
    [KEY_MAX_STEP] = { SEC_SOLVER, "max_step", KIND_REAL, RANGE_NONNEGATIVE },
    [KEY_MAX_STEPS] = { SEC_SOLVER, "max_steps", KIND_LONG, RANGE_AT_LEAST_1 },
    [KEY_MAX_EVENTS] = { SEC_SOLVER, "max_events", KIND_LONG,
                         RANGE_AT_LEAST_1 },
    [KEY_DT] = { SEC_OUTPUT, "dt", KIND_REAL, RANGE_POSITIVE },
    [KEY_COLUMNS] = { SEC_OUTPUT, "columns", KIND_COLUMNS, RANGE_ANY },
    [KEY_PRECISION] = { SEC_OUTPUT, "precision", KIND_LONG, RANGE_PRECISION },
    [KEY_EVENTS] = { SEC_OUTPUT, "events", KIND_BOOL, RANGE_ANY },
    [KEY_ENCODER_COUNTS] = { SEC_OUTPUT, "encoder_counts", KIND_LONG,
                             RANGE_NONNEGATIVE },
    [KEY_NOISE_STD] = { SEC_OUTPUT, "noise_std", KIND_REAL,
                        RANGE_NONNEGATIVE },
    [KEY_SEED] = { SEC_OUTPUT, "seed", KIND_LONG, RANGE_NONNEGATIVE },
    [KEY_PF_MODEL] = { SEC_PENDULUM_FRICTION, "model", KIND_PEND_FRICTION,
                       RANGE_ANY },
    [KEY_PF_TAU_C] = { SEC_PENDULUM_FRICTION, "tau_c", KIND_REAL,
                       RANGE_NONNEGATIVE },
    [KEY_PF_TAU_S] = { SEC_PENDULUM_FRICTION, "tau_s", KIND_REAL,
                       RANGE_NONNEGATIVE },
    [KEY_PF_TAU_V] = { SEC_PENDULUM_FRICTION, "tau_v", KIND_REAL,
                       RANGE_NONNEGATIVE },
};

/* The three parameter sets of [model], required keys first, then the
 * optional ones: Gäfvert's physical set, the rigid body and the lumped set.
 * m_p, l_a and g belong to both the physical and the rigid-body set; the
 * other keys name their set. */
static const key_id physical_keys[] = {
    KEY_M_P, KEY_L_P, KEY_M_A, KEY_L_A, KEY_M, KEY_J, KEY_G,
};
#define N_PHYSICAL_REQUIRED 6
#define N_PHYSICAL 7
static const key_id rigid_keys[] = {
    KEY_J_ARM, KEY_L_A, KEY_M_P, KEY_L_CM, KEY_J_PX, KEY_J_PY, KEY_J_PZ, KEY_G,
};
#define N_RIGID_REQUIRED 5
#define N_RIGID 8
static const key_id lumped_keys[] = {
    KEY_ALPHA, KEY_BETA, KEY_GAMMA, KEY_DELTA, KEY_BETA_S,
};
#define N_LUMPED_REQUIRED 4
#define N_LUMPED 5
static const key_id physical_only_keys[] = { KEY_L_P, KEY_M_A, KEY_M, KEY_J };
static const key_id rigid_only_keys[] = {
    KEY_J_ARM, KEY_L_CM, KEY_J_PX, KEY_J_PY, KEY_J_PZ,
};
static const key_id shared_keys[] = { KEY_M_P, KEY_L_A, KEY_G };
#define N_ELEMS(a) (sizeof (a) / sizeof (a)[0])
#define SETS_TEXT "the physical set m_p l_p m_a l_a M J (optional g), the " \
    "rigid-body set J_arm l_a m_p l_cm J_px (optional J_py J_pz g) or the " \
    "lumped set alpha beta gamma delta (optional beta_s)"

/* Which keys each friction model and each input type reads. A key a
 * variant does not use is an error, not silently ignored: it would mean the
 * file does not say what the run does. */
enum { UNUSED, OPTIONAL, REQUIRED };

static const key_id friction_keys[] = {
    KEY_TAU_C, KEY_TAU_S, KEY_TAU_V, KEY_PHIDOT_EPS,
};
#define N_FRICTION_KEYS 4
static const unsigned char friction_uses[][N_FRICTION_KEYS] = {
    /*                         tau_c     tau_s     tau_v     phidot_eps */
    [FU_FRICTION_NONE]     = { UNUSED,   UNUSED,   UNUSED,   UNUSED },
    [FU_FRICTION_VISCOUS]  = { UNUSED,   UNUSED,   REQUIRED, UNUSED },
    /* coulomb breaks away at tau_c: a tau_s would be a second, unused level */
    [FU_FRICTION_COULOMB]  = { REQUIRED, UNUSED,   OPTIONAL, UNUSED },
    [FU_FRICTION_STICTION] = { REQUIRED, REQUIRED, OPTIONAL, UNUSED },
    [FU_FRICTION_KARNOPP]  = { REQUIRED, REQUIRED, OPTIONAL, REQUIRED },
};

/* [pendulum_friction]: the arm's models but karnopp, the same keys; its
 * tau_v is what [model] b_theta says in scenarios without the section. */
static const key_id pend_friction_keys[] = {
    KEY_PF_TAU_C, KEY_PF_TAU_S, KEY_PF_TAU_V,
};
#define N_PEND_FRICTION_KEYS 3
static const unsigned char pend_friction_uses[][N_PEND_FRICTION_KEYS] = {
    /*                         tau_c     tau_s     tau_v */
    [FU_FRICTION_NONE]     = { UNUSED,   UNUSED,   UNUSED },
    [FU_FRICTION_VISCOUS]  = { UNUSED,   UNUSED,   REQUIRED },
    [FU_FRICTION_COULOMB]  = { REQUIRED, UNUSED,   OPTIONAL },
    [FU_FRICTION_STICTION] = { REQUIRED, REQUIRED, OPTIONAL },
    [FU_FRICTION_KARNOPP]  = { UNUSED,   UNUSED,   UNUSED },   /* refused */
};

static const key_id input_keys[] = {
    KEY_VALUE, KEY_TIME, KEY_START, KEY_SLOPE, KEY_AMPLITUDE, KEY_FREQUENCY,
    KEY_PHASE, KEY_OFFSET, KEY_FILE,
    KEY_ABOUT, KEY_GAINS, KEY_OMEGA1, KEY_ZETA1, KEY_OMEGA2, KEY_ZETA2,
    KEY_PERIOD, KEY_LIMIT, KEY_GAIN, KEY_CATCH_ANGLE,
    KEY_F0, KEY_F1, KEY_DURATION, KEY_FREQUENCIES,
    KEY_INTERPOLATION, KEY_DELAY,
};
#define N_INPUT_KEYS 25
#define R REQUIRED
#define O OPTIONAL
#define U UNUSED
/* feedback and swingup take either `gains` or the four design keys
 * omega1 zeta1 omega2 zeta2 (finish_control checks that rule). */
static const unsigned char input_uses[][N_INPUT_KEYS] = {
    /*      value time start slope ampl freq phase off file
     *      about gains w1 z1 w2 z2 period limit gain catch
     *      f0 f1 duration frequencies  interpolation delay */
    [FU_INPUT_NONE]      = { U, U, U, U, U, U, U, U, U,
                             U, U, U, U, U, U, U, U, U, U,  U, U, U, U,  U, U },
    [FU_INPUT_CONSTANT]  = { R, U, U, U, U, U, U, U, U,
                             U, U, U, U, U, U, U, U, U, U,  U, U, U, U,  U, O },
    [FU_INPUT_STEP]      = { R, R, U, U, U, U, U, U, U,
                             U, U, U, U, U, U, U, U, U, U,  U, U, U, U,  U, O },
    [FU_INPUT_RAMP]      = { U, U, R, R, U, U, U, U, U,
                             U, U, U, U, U, U, U, U, U, U,  U, U, U, U,  U, O },
    [FU_INPUT_SINE]      = { U, U, U, U, R, R, O, O, U,
                             U, U, U, U, U, U, U, U, U, U,  U, U, U, U,  U, O },
    [FU_INPUT_TABLE]     = { U, U, U, U, U, U, U, U, R,
                             U, U, U, U, U, U, U, U, U, U,  U, U, U, U,  O, O },
    /* duration defaults to [solver] t_end */
    [FU_INPUT_CHIRP]     = { U, U, U, U, R, U, U, O, U,
                             U, U, U, U, U, U, U, U, U, U,  R, R, O, U,  U, O },
    [FU_INPUT_MULTISINE] = { U, U, U, U, R, U, U, O, U,
                             U, U, U, U, U, U, U, U, U, U,  U, U, U, R,  U, O },
    /* a delay of a feedback law is refused (finish_input says why) */
    [FU_INPUT_FEEDBACK]  = { U, U, U, U, U, U, U, U, U,
                             O, O, O, O, O, O, O, O, U, U,  U, U, U, U,  U, U },
    [FU_INPUT_SWINGUP]   = { U, U, U, U, U, U, U, U, U,
                             U, O, O, O, O, O, O, R, R, O,  U, U, U, U,  U, U },
};
#undef R
#undef O
#undef U

static const char *const method_names[] = {
    [FU_METHOD_ADAMS] = "adams",
    [FU_METHOD_BDF] = "bdf",
};

/* Where a value came from. */
typedef struct where {
    int seq;            /* order of arrival; 0: not given */
    int line;           /* line in the scenario; 0 when unknown */
    const char *set;    /* the --set argument, NULL for the file */
} where;

typedef union value {
    char *text;         /* KIND_PATH, owned; first, so that {0} makes it NULL */
    double real;
    long integer;       /* KIND_LONG, KIND_BOOL and the named kinds */
} value;

typedef struct loader {
    const char *name;              /* the scenario in messages */
    const char *table_base;        /* relative table files start from this
                                      path's directory; the working
                                      directory when it has no '/' (stdin) */
    fu_error *err;
    section current;               /* section of the lines being read */
    int header_line[SEC_COUNT];    /* first [section] line; 0: none */
    int seq;
    where given[KEY_COUNT];
    value val[KEY_COUNT];
    fu_column cols[FU_COL_COUNT];  /* KEY_COLUMNS */
    int ncols;
    double gains[4];               /* KEY_GAINS */
    double freqs[FU_INPUT_MAX_SINES];   /* KEY_FREQUENCIES */
    int nfreqs;
} loader;

/* ---- errors ---------------------------------------------------------- */

static int fail(loader *ld, const where *w, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static int fail(loader *ld, const where *w, const char *fmt, ...)
{
    char msg[FU_ERROR_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    char q[FU_INI_QUOTE_MAX];
    if (w->set != NULL)
        return fu_error_set(ld->err, "--set %s: %s", fu_ini_quote(w->set, q),
                            msg);
    return fu_error_at(ld->err, ld->name, w->line, "%s", msg);
}

/* For a rule about a section as a whole: its header line when it has one. */
static where section_where(const loader *ld, section sec)
{
    where w = { 0, ld->header_line[sec], NULL };
    return w;
}

/* x in the shortest %g form that reads back as x: messages show the value
 * the user wrote, not 0.0050000000000000001. */
static const char *real_text(double x, char buf[32])
{
    for (int digits = 1; digits <= 17; digits++) {
        snprintf(buf, 32, "%.*g", digits, x);
        if (strtod(buf, NULL) == x)
            break;
    }
    return buf;
}

/* ---- the key table --------------------------------------------------- */

static int find_section(const char *name, section *out)
{
    for (int s = 0; s < SEC_COUNT; s++) {
        if (strcmp(name, section_names[s]) == 0) {
            *out = (section)s;
            return 0;
        }
    }
    return -1;
}

static int find_key(section sec, const char *name)
{
    for (int k = 0; k < KEY_COUNT; k++) {
        if (keys[k].sec == sec && strcmp(keys[k].name, name) == 0)
            return k;
    }
    return -1;
}

/* Appends ", name" (or "name" when buf is empty) to buf, truncating. */
static void append_name(char *buf, size_t size, const char *name)
{
    const size_t len = strlen(buf);
    snprintf(buf + len, size - len, "%s%s", len ? ", " : "", name);
}

static void list_section_keys(section sec, char *buf, size_t size)
{
    buf[0] = '\0';
    for (int k = 0; k < KEY_COUNT; k++) {
        if (keys[k].sec == sec)
            append_name(buf, size, keys[k].name);
    }
}

static int is_given(const loader *ld, key_id k)
{
    return ld->given[k].seq != 0;
}

static double real_or(const loader *ld, key_id k, double dflt)
{
    return is_given(ld, k) ? ld->val[k].real : dflt;
}

static long integer_or(const loader *ld, key_id k, long dflt)
{
    return is_given(ld, k) ? ld->val[k].integer : dflt;
}

/* The key of ks[0..n-1] given first (first == 1) or last, or -1. */
static int given_at_end(const loader *ld, const key_id *ks, size_t n,
                        int first)
{
    int best = -1;
    for (size_t i = 0; i < n; i++) {
        const int seq = ld->given[ks[i]].seq;
        if (seq == 0)
            continue;
        if (best < 0 || (first ? seq < ld->given[best].seq
                               : seq > ld->given[best].seq))
            best = (int)ks[i];
    }
    return best;
}

/* ---- pass 1 and 2: one value ------------------------------------------ */

static int bad_value(loader *ld, key_id k, const char *text, const where *w,
                     const char *why)
{
    const char *sec = section_names[keys[k].sec];
    char q[FU_INI_QUOTE_MAX];
    if (*text == '\0')
        return fail(ld, w, "[%s] %s: %s", sec, keys[k].name, why);
    return fail(ld, w, "[%s] %s = %s: %s", sec, keys[k].name,
                fu_ini_quote(text, q), why);
}

static const char *range_why(range r, double x)
{
    switch (r) {
    case RANGE_ANY:
        return NULL;
    case RANGE_POSITIVE:
        return x > 0 ? NULL : "must be > 0";
    case RANGE_NONNEGATIVE:
        return x >= 0 ? NULL : "must be >= 0";
    case RANGE_UNIT_OPEN:
        return x > 0 && x < 1 ? NULL : "must be > 0 and < 1";
    case RANGE_AT_LEAST_1:
        return x >= 1 ? NULL : "must be >= 1";
    case RANGE_PRECISION:
        return x >= 1 && x <= 17 ? NULL : "must be between 1 and 17";
    case RANGE_ANGLE:
        return x > 0 && x < 3.14159265358979323846
               ? NULL : "must be > 0 and < pi";
    }
    return NULL;
}

/* Parses a name of one of the enumerations into *out. */
static const char *parse_name(kind kd, const char *text, long *out)
{
    switch (kd) {
    case KIND_BOOL:
        if (strcmp(text, "true") == 0 || strcmp(text, "false") == 0) {
            *out = strcmp(text, "true") == 0;
            return NULL;
        }
        return "expected true or false";
    case KIND_METHOD:
        for (size_t i = 0; i < sizeof method_names / sizeof *method_names;
             i++) {
            if (strcmp(text, method_names[i]) == 0) {
                *out = (long)i;
                return NULL;
            }
        }
        return "unknown method (known: adams, bdf)";
    case KIND_FRICTION: {
        fu_friction_model m;
        if (fu_friction_model_parse(text, &m) != 0)
            return "unknown friction model (known: none, viscous, coulomb, "
                   "stiction, karnopp)";
        *out = (long)m;
        return NULL;
    }
    case KIND_PEND_FRICTION: {
        fu_friction_model m;
        if (fu_friction_model_parse(text, &m) != 0)
            return "unknown friction model (known: none, viscous, coulomb, "
                   "stiction)";
        if (m == FU_FRICTION_KARNOPP)
            return "karnopp's band model is for the arm joint only; the "
                   "pendulum joint takes none, viscous, coulomb or stiction "
                   "(exact stick-slip)";
        *out = (long)m;
        return NULL;
    }
    case KIND_INPUT: {
        fu_input_type t;
        if (fu_input_type_parse(text, &t) != 0)
            return "unknown input type (known: none, constant, step, ramp, "
                   "sine, table, chirp, multisine, feedback, swingup)";
        *out = (long)t;
        return NULL;
    }
    case KIND_INTERP: {
        fu_interp m;
        if (fu_input_interp_parse(text, &m) != 0)
            return "unknown interpolation (known: linear, hold)";
        *out = (long)m;
        return NULL;
    }
    case KIND_ABOUT: {
        fu_about a;
        if (fu_control_about_parse(text, &a) != 0)
            return "expected upright or hanging";
        *out = (long)a;
        return NULL;
    }
    default:
        return "internal error: not a named kind";
    }
}

static const char *parse_path(const char *text, value *v)
{
    if (*text == '\0')
        return "empty value, expected a file name";
    char *copy = malloc(strlen(text) + 1);
    if (copy == NULL)
        return "out of memory";
    strcpy(copy, text);
    free(v->text);
    v->text = copy;
    return NULL;
}

static const char *parse_columns(loader *ld, const char *text)
{
    fu_column cols[FU_COL_COUNT];
    int ncols;
    const char *why;
    if (fu_csv_parse_columns(text, cols, &ncols, &why) != 0)
        return why;
    memcpy(ld->cols, cols, sizeof cols);
    ld->ncols = ncols;
    return NULL;
}

/* "l_phi, l_phidot, l_theta, l_thetadot": four strict reals. */
static const char *parse_gains(loader *ld, const char *text)
{
    char buf[512];
    if (strlen(text) >= sizeof buf)
        return "too long for four numbers";
    strcpy(buf, text);
    double g[4];
    char *p = buf;
    for (int i = 0; i < 4; i++) {
        char *comma = strchr(p, ',');
        if ((comma == NULL) != (i == 3))
            return "expected four numbers l_phi, l_phidot, l_theta, "
                   "l_thetadot separated by commas";
        if (comma)
            *comma = '\0';
        const char *why = fu_ini_parse_real(fu_ini_trim(p), &g[i]);
        if (why != NULL)
            return why;
        p = comma ? comma + 1 : p;
    }
    memcpy(ld->gains, g, sizeof g);
    return NULL;
}

/* "f1, f2, ...": 1 to FU_INPUT_MAX_SINES strict reals, each > 0 and
 * greater than the one before. */
static const char *parse_freqs(loader *ld, const char *text)
{
    char buf[4096];
    if (strlen(text) >= sizeof buf)
        return "too long for a list of frequencies";
    strcpy(buf, text);
    double f[FU_INPUT_MAX_SINES];
    int n = 0;
    for (char *p = buf;; n++) {
        char *comma = strchr(p, ',');
        if (comma)
            *comma = '\0';
        if (n == FU_INPUT_MAX_SINES)
            return "more than 32 frequencies";
        const char *why = fu_ini_parse_real(fu_ini_trim(p), &f[n]);
        if (why != NULL)
            return *fu_ini_trim(p) == '\0'
                   ? "expected frequencies f1, f2, ... [Hz] separated by "
                     "commas" : why;
        if (!(f[n] > 0))
            return "every frequency must be > 0";
        if (n > 0 && !(f[n] > f[n - 1]))
            return "frequencies must increase strictly";
        if (comma == NULL)
            break;
        p = comma + 1;
    }
    memcpy(ld->freqs, f, sizeof f);
    ld->nfreqs = n + 1;
    return NULL;
}

/* Parses text as the value of key k into ld->val[k] (or ld->cols);
 * returns NULL or why not. */
static const char *parse_value(loader *ld, key_id k, const char *text)
{
    value *v = &ld->val[k];
    const char *why;
    switch (keys[k].kind) {
    case KIND_REAL: {
        double x;
        if ((why = fu_ini_parse_real(text, &x)) != NULL
            || (why = range_why(keys[k].range, x)) != NULL)
            return why;
        v->real = x;
        return NULL;
    }
    case KIND_LONG: {
        long x;
        if ((why = fu_ini_parse_long(text, &x)) != NULL
            || (why = range_why(keys[k].range, (double)x)) != NULL)
            return why;
        v->integer = x;
        return NULL;
    }
    case KIND_COLUMNS:
        return parse_columns(ld, text);
    case KIND_GAINS:
        return parse_gains(ld, text);
    case KIND_FREQS:
        return parse_freqs(ld, text);
    case KIND_PATH:
        return parse_path(text, v);
    default:
        return parse_name(keys[k].kind, text, &v->integer);
    }
}

/* The one way a value enters: from the file (w->set == NULL), where a
 * second occurrence is an error, or from --set, which replaces. */
static int store_value(loader *ld, section sec, const char *name,
                       const char *text, const where *w)
{
    const int k = find_key(sec, name);
    if (k < 0) {
        char known[256];
        list_section_keys(sec, known, sizeof known);
        char q[FU_INI_QUOTE_MAX];
        return fail(ld, w, "[%s] unknown key '%s' (known: %s)",
                    section_names[sec], fu_ini_quote(name, q), known);
    }
    if (is_given(ld, (key_id)k) && w->set == NULL)
        return fail(ld, w, "[%s] duplicate key %s (first given on line %d)",
                    section_names[sec], name, ld->given[k].line);
    const char *why = parse_value(ld, (key_id)k, text);
    if (why != NULL)
        return bad_value(ld, (key_id)k, text, w, why);
    ld->given[k] = *w;
    return 0;
}

static int unknown_section(loader *ld, const char *name, const where *w)
{
    char q[FU_INI_QUOTE_MAX];
    return fail(ld, w, "unknown section [%s] (known: [model], [friction], "
                "[pendulum_friction], [initial], [input], [motor], [solver], "
                "[output])",
                fu_ini_quote(name, q));
}

/* The lexer's callback: one header or one key = value line of the file. */
static int on_line(void *user, const char *sec, const char *key,
                   const char *value, int line)
{
    loader *ld = user;
    const where w = { ++ld->seq, line, NULL };
    if (key != NULL)
        return store_value(ld, ld->current, key, value, &w);
    if (find_section(sec, &ld->current) != 0)
        return unknown_section(ld, sec, &w);
    if (ld->header_line[ld->current] == 0)
        ld->header_line[ld->current] = line;
    return 0;
}

/* One --set SECTION.KEY=VALUE (blanks around the parts are trimmed; the
 * value is taken literally, with no comment stripping). */
static int apply_set(loader *ld, const char *arg)
{
    const where w = { ++ld->seq, 0, arg };
    char *copy = malloc(strlen(arg) + 1);
    int rc = -1;
    if (copy == NULL) {
        fail(ld, &w, "out of memory");
        fu_error_set_code(ld->err, FU_ERR_NOMEM);
        return -1;
    }
    strcpy(copy, arg);

    char *eq = strchr(copy, '=');
    if (eq == NULL) {
        fail(ld, &w, "expected SECTION.KEY=VALUE (no '=')");
        goto cleanup;
    }
    *eq = '\0';
    char *dot = strchr(copy, '.');
    if (dot == NULL) {
        fail(ld, &w, "expected SECTION.KEY=VALUE (no '.' between section "
             "and key)");
        goto cleanup;
    }
    *dot = '\0';
    const char *sec_name = fu_ini_trim(copy);
    const char *key = fu_ini_trim(dot + 1);
    const char *text = fu_ini_trim(eq + 1);
    section sec;
    if (find_section(sec_name, &sec) != 0) {
        unknown_section(ld, sec_name, &w);
        goto cleanup;
    }
    rc = store_value(ld, sec, key, text, &w);

cleanup:
    free(copy);
    return rc;
}

/* ---- pass 3: the rules across keys, and the defaults ------------------ */

/* Writes into buf the names of the keys of ks[0..n-1] that are not given;
 * returns how many there are. */
static int list_missing(const loader *ld, const key_id *ks, size_t n,
                        char *buf, size_t size)
{
    int missing = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < n; i++) {
        if (!is_given(ld, ks[i])) {
            append_name(buf, size, keys[ks[i]].name);
            missing++;
        }
    }
    return missing;
}

static int finish_physical(loader *ld, fu_scenario *sc)
{
    char missing[128];
    if (list_missing(ld, physical_keys, N_PHYSICAL_REQUIRED, missing,
                     sizeof missing) > 0) {
        const where w = section_where(ld, SEC_MODEL);
        return fail(ld, &w, "[model] incomplete physical set: missing %s",
                    missing);
    }
    const where *last = &ld->given[given_at_end(ld, physical_keys,
                                                N_PHYSICAL, 0)];
    sc->model_set = FU_SET_PHYSICAL;
    sc->ph.m_p = ld->val[KEY_M_P].real;
    sc->ph.l_p = ld->val[KEY_L_P].real;
    sc->ph.m_a = ld->val[KEY_M_A].real;
    sc->ph.l_a = ld->val[KEY_L_A].real;
    sc->ph.M = ld->val[KEY_M].real;
    sc->ph.J = ld->val[KEY_J].real;
    sc->ph.g = real_or(ld, KEY_G, 9.81);
    const char *why = fu_model_check_physical(&sc->ph);
    if (why != NULL)
        return fail(ld, last, "[model] not a physical parameter set: %s", why);
    fu_model_lump(&sc->ph, &sc->p);   /* eq. (17) */
    why = fu_model_check(&sc->p);
    if (why != NULL)
        return fail(ld, last, "[model] the lumped parameters of this "
                    "physical set are not a pendulum: %s", why);
    return 0;
}

static int finish_rigid(loader *ld, fu_scenario *sc)
{
    char missing[128];
    if (list_missing(ld, rigid_keys, N_RIGID_REQUIRED, missing,
                     sizeof missing) > 0) {
        const where w = section_where(ld, SEC_MODEL);
        return fail(ld, &w, "[model] incomplete rigid-body set: missing %s",
                    missing);
    }
    const where *last = &ld->given[given_at_end(ld, rigid_keys, N_RIGID, 0)];
    sc->model_set = FU_SET_RIGID;
    sc->rb.J_arm = ld->val[KEY_J_ARM].real;
    sc->rb.l_a = ld->val[KEY_L_A].real;
    sc->rb.m_p = ld->val[KEY_M_P].real;
    sc->rb.l_cm = ld->val[KEY_L_CM].real;
    sc->rb.J_px = ld->val[KEY_J_PX].real;
    sc->rb.J_py = real_or(ld, KEY_J_PY, sc->rb.J_px);
    sc->rb.J_pz = real_or(ld, KEY_J_PZ, 0.0);
    sc->rb.g = real_or(ld, KEY_G, 9.81);
    const char *why = fu_model_check_rigid(&sc->rb);
    if (why != NULL)
        return fail(ld, last, "[model] not a rigid body: %s", why);
    fu_model_lump_rigid(&sc->rb, &sc->p);
    why = fu_model_check(&sc->p);
    if (why != NULL)
        return fail(ld, last, "[model] the lumped parameters of this rigid "
                    "body are not a pendulum: %s", why);
    return 0;
}

static int finish_lumped(loader *ld, fu_scenario *sc)
{
    char missing[128];
    if (list_missing(ld, lumped_keys, N_LUMPED_REQUIRED, missing,
                     sizeof missing) > 0) {
        const where w = section_where(ld, SEC_MODEL);
        return fail(ld, &w, "[model] incomplete lumped set: missing %s",
                    missing);
    }
    sc->model_set = FU_SET_LUMPED;
    sc->p.alpha = ld->val[KEY_ALPHA].real;
    sc->p.beta = ld->val[KEY_BETA].real;
    sc->p.gamma = ld->val[KEY_GAMMA].real;
    sc->p.delta = ld->val[KEY_DELTA].real;
    sc->p.beta_s = real_or(ld, KEY_BETA_S, sc->p.beta);
    char a[32], b[32], g[32], k[32];
    if (!(sc->p.alpha + sc->p.beta_s > 0)) {
        /* D11 = alpha + beta_s sin^2(theta) <= 0 at theta = pi/2 */
        static const key_id ab[] = { KEY_ALPHA, KEY_BETA_S };
        const where *last = &ld->given[given_at_end(ld, ab, 2, 0)];
        return fail(ld, last, "[model] alpha = %s, beta_s = %s give "
                    "alpha + beta_s = %s: the inertia about the vertical "
                    "axis, alpha + beta_s sin^2(theta), must be > 0 at "
                    "every theta", real_text(sc->p.alpha, a),
                    real_text(sc->p.beta_s, b),
                    real_text(sc->p.alpha + sc->p.beta_s, k));
    }
    const char *why = fu_model_check(&sc->p);
    if (why != NULL) {
        /* blame the one of alpha, beta, gamma given last */
        const where *last = &ld->given[given_at_end(ld, lumped_keys, 3, 0)];
        const double det0 = sc->p.alpha * sc->p.beta - sc->p.gamma * sc->p.gamma;
        return fail(ld, last, "[model] alpha = %s, beta = %s, gamma = %s "
                    "give alpha*beta - gamma^2 = %s: %s",
                    real_text(sc->p.alpha, a), real_text(sc->p.beta, b),
                    real_text(sc->p.gamma, g), real_text(det0, k), why);
    }
    return 0;
}

static int finish_model(loader *ld, fu_scenario *sc)
{
    /* which set: the keys that belong to one set only decide */
    const int phys = given_at_end(ld, physical_only_keys,
                                  N_ELEMS(physical_only_keys), 1);
    const int rigid = given_at_end(ld, rigid_only_keys,
                                   N_ELEMS(rigid_only_keys), 1);
    const int lump = given_at_end(ld, lumped_keys, N_LUMPED, 1);
    const int shared = given_at_end(ld, shared_keys, N_ELEMS(shared_keys), 1);
    /* the first key of another set than the lumped one, shared or not */
    int body = phys;
    if (body < 0 || (rigid >= 0 && ld->given[rigid].seq < ld->given[body].seq))
        body = rigid;
    if (body < 0 || (shared >= 0 && ld->given[shared].seq < ld->given[body].seq))
        body = shared;
    int x = -1, y = -1;   /* two keys of different sets */
    if (lump >= 0 && body >= 0) {
        x = lump;
        y = body;
    } else if (phys >= 0 && rigid >= 0) {
        x = phys;
        y = rigid;
    }
    if (x >= 0) {
        const int later = ld->given[x].seq > ld->given[y].seq ? x : y;
        const int other = later == x ? y : x;
        return fail(ld, &ld->given[later], "[model] %s given together with "
                    "%s: give exactly one of " SETS_TEXT,
                    keys[later].name, keys[other].name);
    }
    if (phys < 0 && rigid < 0 && lump < 0) {
        const where w = section_where(ld, SEC_MODEL);
        if (shared >= 0)
            return fail(ld, &w, "[model] incomplete model: %s alone does not "
                        "say which set; give " SETS_TEXT, keys[shared].name);
        return fail(ld, &w, "[model] no model parameters: give " SETS_TEXT);
    }
    sc->b_theta = real_or(ld, KEY_B_THETA, 0.0);
    if (phys >= 0)
        return finish_physical(ld, sc);
    return rigid >= 0 ? finish_rigid(ld, sc) : finish_lumped(ld, sc);
}

/* Checks the keys ks[0..n-1] of a section against uses[] of the variant
 * `selector = variant` that was chosen: a key given but unused is an error
 * at that key; required keys missing are an error at the selector. */
static int check_uses(loader *ld, const key_id *ks,
                      const unsigned char *uses, size_t n, key_id selector,
                      const char *variant)
{
    const char *sec = section_names[keys[selector].sec];
    const char *sel = keys[selector].name;
    char used[128] = "", missing[128] = "";
    for (size_t i = 0; i < n; i++) {
        if (uses[i] != UNUSED)
            append_name(used, sizeof used, keys[ks[i]].name);
        if (uses[i] == REQUIRED && !is_given(ld, ks[i]))
            append_name(missing, sizeof missing, keys[ks[i]].name);
    }
    for (size_t i = 0; i < n; i++) {
        if (uses[i] == UNUSED && is_given(ld, ks[i]))
            return fail(ld, &ld->given[ks[i]], "[%s] %s: key not used by "
                        "%s = %s (it uses %s)", sec, keys[ks[i]].name, sel,
                        variant, used[0] ? used : "no other key");
    }
    if (missing[0] != '\0') {
        const where w = is_given(ld, selector) ? ld->given[selector]
                                               : section_where(ld, keys[selector].sec);
        return fail(ld, &w, "[%s] %s = %s needs %s", sec, sel, variant,
                    missing);
    }
    return 0;
}

static int finish_friction(loader *ld, fu_scenario *sc)
{
    const fu_friction_model model = (fu_friction_model)
        integer_or(ld, KEY_FRICTION_MODEL, FU_FRICTION_NONE);
    if (check_uses(ld, friction_keys, friction_uses[model], N_FRICTION_KEYS,
                   KEY_FRICTION_MODEL, fu_friction_model_name(model)) != 0)
        return -1;
    if (is_given(ld, KEY_TAU_S) && is_given(ld, KEY_TAU_C)
        && ld->val[KEY_TAU_S].real < ld->val[KEY_TAU_C].real) {
        char s[32], c[32];
        const key_id later = ld->given[KEY_TAU_S].seq > ld->given[KEY_TAU_C].seq
                                 ? KEY_TAU_S : KEY_TAU_C;
        return fail(ld, &ld->given[later], "[friction] tau_s = %s is below "
                    "tau_c = %s (the breakaway level is at least the Coulomb "
                    "level)", real_text(ld->val[KEY_TAU_S].real, s),
                    real_text(ld->val[KEY_TAU_C].real, c));
    }
    sc->fr.model = model;
    sc->fr.tau_c = real_or(ld, KEY_TAU_C, 0.0);
    /* coulomb breaks away at tau_c (eq. 42): its breakaway level is tau_c */
    sc->fr.tau_s = model == FU_FRICTION_COULOMB ? sc->fr.tau_c
                                                : real_or(ld, KEY_TAU_S, 0.0);
    sc->fr.tau_v = real_or(ld, KEY_TAU_V, 0.0);
    sc->fr.phidot_eps = real_or(ld, KEY_PHIDOT_EPS, 0.0);
    return 0;
}

/* tau_s >= tau_c in `sec`, blaming the one given later. */
static int check_levels(loader *ld, key_id tau_s, key_id tau_c)
{
    if (!is_given(ld, tau_s) || !is_given(ld, tau_c)
        || !(ld->val[tau_s].real < ld->val[tau_c].real))
        return 0;
    char s[32], c[32];
    const key_id later = ld->given[tau_s].seq > ld->given[tau_c].seq
                             ? tau_s : tau_c;
    return fail(ld, &ld->given[later], "[%s] tau_s = %s is below tau_c = %s "
                "(the breakaway level is at least the Coulomb level)",
                section_names[keys[tau_s].sec],
                real_text(ld->val[tau_s].real, s),
                real_text(ld->val[tau_c].real, c));
}

/* [pendulum_friction] (after finish_model, which read b_theta). */
static int finish_pendulum_friction(loader *ld, fu_scenario *sc)
{
    const int given = given_at_end(ld, (const key_id[]){ KEY_PF_MODEL,
                                   KEY_PF_TAU_C, KEY_PF_TAU_S, KEY_PF_TAU_V },
                                   4, 0);
    if (given >= 0 && is_given(ld, KEY_B_THETA)) {
        const where *w = ld->given[given].seq > ld->given[KEY_B_THETA].seq
                         ? &ld->given[given] : &ld->given[KEY_B_THETA];
        return fail(ld, w, "[model] b_theta given together with "
                    "[pendulum_friction]: the pendulum joint's viscous "
                    "friction is [pendulum_friction] tau_v (b_theta is its "
                    "name in scenarios without that section)");
    }
    const fu_friction_model model = (fu_friction_model)
        integer_or(ld, KEY_PF_MODEL, FU_FRICTION_NONE);   /* not karnopp */
    if (check_uses(ld, pend_friction_keys, pend_friction_uses[model],
                   N_PEND_FRICTION_KEYS, KEY_PF_MODEL,
                   fu_friction_model_name(model)) != 0
        || check_levels(ld, KEY_PF_TAU_S, KEY_PF_TAU_C) != 0)
        return -1;
    sc->frp.model = model;
    sc->frp.tau_c = real_or(ld, KEY_PF_TAU_C, 0.0);
    sc->frp.tau_s = model == FU_FRICTION_COULOMB
                    ? sc->frp.tau_c : real_or(ld, KEY_PF_TAU_S, 0.0);
    if (given >= 0)
        sc->b_theta = real_or(ld, KEY_PF_TAU_V, 0.0);
    sc->frp.tau_v = sc->b_theta;
    return 0;
}

static int finish_initial(loader *ld, fu_scenario *sc)
{
    sc->y0[0] = real_or(ld, KEY_PHI, 0.0);
    sc->y0[1] = real_or(ld, KEY_PHIDOT, 0.0);
    sc->y0[2] = real_or(ld, KEY_THETA, 0.0);
    sc->y0[3] = real_or(ld, KEY_THETADOT, 0.0);
    return 0;
}

/* The table path as written, made relative to the scenario's directory
 * (unless absolute, or the scenario is stdin). Returns NULL when out of
 * memory. */
static char *table_path(const char *scenario_path, const char *file)
{
    const char *slash = scenario_path ? strrchr(scenario_path, '/') : NULL;
    const size_t dir_len = file[0] == '/' || slash == NULL
                               ? 0 : (size_t)(slash - scenario_path) + 1;
    char *path = malloc(dir_len + strlen(file) + 1);
    if (path == NULL)
        return NULL;
    if (dir_len > 0)
        memcpy(path, scenario_path, dir_len);
    strcpy(path + dir_len, file);
    return path;
}

static int load_table(loader *ld, fu_input *in)
{
    const where *w = &ld->given[KEY_FILE];
    const char *file = ld->val[KEY_FILE].text;
    char *path = NULL, *resolved = NULL;
    int rc = -1;

    path = table_path(ld->table_base, file);
    if (path == NULL) {
        fail(ld, w, "out of memory");
        fu_error_set_code(ld->err, FU_ERR_NOMEM);
        goto cleanup;
    }
    resolved = realpath(path, NULL);
    if (resolved == NULL) {
        char q[FU_INI_QUOTE_MAX];
        fail(ld, w, "[input] file = %s: cannot open %s: %s",
             fu_ini_quote(file, q), path,
             strerror(errno));
        goto cleanup;
    }
    if (fu_input_load_table(in, path, ld->err) != 0)
        goto cleanup;
    in->file = resolved;   /* absolute, so that describe works from anywhere */
    resolved = NULL;
    rc = 0;

cleanup:
    free(resolved);
    free(path);
    return rc;
}

/* A delay given to a feedback law: refused with the rule check_uses
 * states, and why. */
static int refuse_delay(loader *ld, fu_input_type type)
{
    if (!is_given(ld, KEY_DELAY) || type == FU_INPUT_NONE
        || fu_input_is_open_loop(type))
        return 0;
    char used[256] = "";
    for (size_t i = 0; i < N_INPUT_KEYS; i++) {
        if (input_uses[type][i] != UNUSED)
            append_name(used, sizeof used, keys[input_keys[i]].name);
    }
    return fail(ld, &ld->given[KEY_DELAY], "[input] delay: key not used by "
                "type = %s (it uses %s): a delay applies to the open-loop "
                "types constant, step, ramp, sine, table, chirp and "
                "multisine; a feedback law's latency (a delayed measurement "
                "or actuation, with memory) is not modelled",
                fu_input_type_name(type), used);
}

static int finish_input(loader *ld, fu_scenario *sc)
{
    const fu_input_type type = (fu_input_type)
        integer_or(ld, KEY_TYPE, FU_INPUT_NONE);
    if (refuse_delay(ld, type) != 0
        || check_uses(ld, input_keys, input_uses[type], N_INPUT_KEYS, KEY_TYPE,
                      fu_input_type_name(type)) != 0)
        return -1;
    fu_input *in = &sc->in;
    in->type = type;
    in->value = real_or(ld, KEY_VALUE, 0.0);
    in->time = real_or(ld, KEY_TIME, 0.0);
    in->start = real_or(ld, KEY_START, 0.0);
    in->slope = real_or(ld, KEY_SLOPE, 0.0);
    in->amplitude = real_or(ld, KEY_AMPLITUDE, 0.0);
    in->frequency = real_or(ld, KEY_FREQUENCY, 0.0);
    in->phase = real_or(ld, KEY_PHASE, 0.0);
    in->offset = real_or(ld, KEY_OFFSET, 0.0);
    in->f0 = real_or(ld, KEY_F0, 0.0);
    in->f1 = real_or(ld, KEY_F1, 0.0);
    /* a missing t_end is reported by finish_solver */
    in->duration = type == FU_INPUT_CHIRP
                   ? real_or(ld, KEY_DURATION, real_or(ld, KEY_T_END, 1.0))
                   : 0.0;
    in->nsines = type == FU_INPUT_MULTISINE ? ld->nfreqs : 0;
    memcpy(in->freqs, ld->freqs, sizeof in->freqs);
    in->interpolation = (fu_interp)integer_or(ld, KEY_INTERPOLATION,
                                              FU_INTERP_LINEAR);
    in->delay = real_or(ld, KEY_DELAY, 0.0);
    return type == FU_INPUT_TABLE ? load_table(ld, in) : 0;
}

static const key_id design_keys[] = {
    KEY_OMEGA1, KEY_ZETA1, KEY_OMEGA2, KEY_ZETA2,
};
#define N_DESIGN_KEYS 4

/* The balancing law of feedback and swingup: gains given, or the poles
 * that eq. (40)/(41) designs them from (stored, not designed here). */
static int finish_gains(loader *ld, fu_control *c, const char *type)
{
    const int design = given_at_end(ld, design_keys, N_DESIGN_KEYS, 0);
    if (is_given(ld, KEY_GAINS) && design >= 0) {
        const key_id later = ld->given[KEY_GAINS].seq > ld->given[design].seq
                                 ? KEY_GAINS : (key_id)design;
        return fail(ld, &ld->given[later], "[input] give either gains or "
                    "omega1 zeta1 omega2 zeta2 (poles for eq. (40)/(41)), "
                    "not both");
    }
    if (is_given(ld, KEY_GAINS)) {
        memcpy(c->L, ld->gains, sizeof c->L);
        return 0;
    }
    char missing[128];
    if (list_missing(ld, design_keys, N_DESIGN_KEYS, missing,
                     sizeof missing) > 0) {
        const where *w = design >= 0 ? &ld->given[design] : &ld->given[KEY_TYPE];
        return fail(ld, w, "[input] type = %s needs gains = l_phi, l_phidot, "
                    "l_theta, l_thetadot or the poles omega1 zeta1 omega2 "
                    "zeta2: missing %s", type,
                    design >= 0 ? missing : "gains");
    }
    /* the gains follow from these when a run starts (fu_control_resolve) */
    c->designed = 1;
    c->w1 = ld->val[KEY_OMEGA1].real;
    c->zeta1 = ld->val[KEY_ZETA1].real;
    c->w2 = ld->val[KEY_OMEGA2].real;
    c->zeta2 = ld->val[KEY_ZETA2].real;
    return 0;
}

/* The controller of a closed-loop input type (after finish_model). */
static int finish_control(loader *ld, fu_scenario *sc)
{
    fu_control *c = &sc->ctl;
    const fu_input_type type = sc->in.type;
    if (type != FU_INPUT_FEEDBACK && type != FU_INPUT_SWINGUP) {
        c->law = FU_LAW_OPEN;
        return 0;
    }
    c->law = type == FU_INPUT_FEEDBACK ? FU_LAW_FEEDBACK : FU_LAW_SWINGUP;
    /* a swing-up hands over to balancing about upright */
    c->about = (fu_about)integer_or(ld, KEY_ABOUT, FU_ABOUT_UPRIGHT);
    c->period = real_or(ld, KEY_PERIOD, 0.0);
    c->limit = real_or(ld, KEY_LIMIT, 0.0);
    c->gain = real_or(ld, KEY_GAIN, 0.0);
    c->catch_angle = real_or(ld, KEY_CATCH_ANGLE, 0.3);
    c->b_theta = sc->b_theta;
    return finish_gains(ld, c, fu_input_type_name(type));
}

static const key_id motor_keys[] = { KEY_R_M, KEY_K_T, KEY_K_M, KEY_U_MAX };
#define N_MOTOR_REQUIRED 3

static int finish_motor(loader *ld, fu_scenario *sc)
{
    if (given_at_end(ld, motor_keys, N_MOTOR_REQUIRED + 1, 1) < 0)
        return 0;
    char missing[128];
    if (list_missing(ld, motor_keys, N_MOTOR_REQUIRED, missing,
                     sizeof missing) > 0) {
        const where w = section_where(ld, SEC_MOTOR);
        return fail(ld, &w, "[motor] incomplete: missing %s (a DC motor "
                    "needs R_m, k_t and k_m)", missing);
    }
    sc->ctl.R_m = ld->val[KEY_R_M].real;
    sc->ctl.k_t = ld->val[KEY_K_T].real;
    sc->ctl.k_m = ld->val[KEY_K_M].real;
    sc->ctl.u_max = real_or(ld, KEY_U_MAX, 0.0);
    return 0;
}

static int finish_solver(loader *ld, fu_scenario *sc)
{
    if (!is_given(ld, KEY_T_END)) {
        const where w = section_where(ld, SEC_SOLVER);
        return fail(ld, &w, "[solver] t_end is required (the end time of the "
                    "run, > 0)");
    }
    sc->t_end = ld->val[KEY_T_END].real;
    sc->method = (fu_method)integer_or(ld, KEY_METHOD, FU_METHOD_ADAMS);
    sc->rtol = real_or(ld, KEY_RTOL, 1e-10);
    sc->atol = real_or(ld, KEY_ATOL, 1e-12);
    sc->max_step = real_or(ld, KEY_MAX_STEP, 0.0);
    sc->max_steps = integer_or(ld, KEY_MAX_STEPS, 10000);
    sc->max_events = integer_or(ld, KEY_MAX_EVENTS, 10000);
    return 0;
}

static int finish_output(loader *ld, fu_scenario *sc)
{
    const char *why;
    const char *dflt = sc->ctl.R_m > 0 ? FU_CSV_MOTOR_COLUMNS
                                         : FU_CSV_DEFAULT_COLUMNS;
    if (!is_given(ld, KEY_COLUMNS)
        && fu_csv_parse_columns(dflt, ld->cols, &ld->ncols, &why) != 0)
        return fu_error_set(ld->err, "internal error: default columns: %s",
                            why);
    sc->dt = real_or(ld, KEY_DT, 0.001);
    memcpy(sc->cols, ld->cols, sizeof sc->cols);
    sc->ncols = ld->ncols;
    sc->precision = (int)integer_or(ld, KEY_PRECISION, 17);
    sc->events = (int)integer_or(ld, KEY_EVENTS, 0);
    sc->meas.encoder_counts = integer_or(ld, KEY_ENCODER_COUNTS, 0);
    sc->meas.noise_std = real_or(ld, KEY_NOISE_STD, 0.0);
    sc->meas.seed = integer_or(ld, KEY_SEED, 1);
    return 0;
}

/* Bounds that keep a run finite and within what CVODE can resolve: the
 * solver stops at every sine extremum and every sampling instant, and a
 * span below ~1e-154 s squares to zero in CVODE's stop-time test. */
#define MIN_T_END 1e-9
#define MAX_STOPS 1e9
/* a multisine's extrema are computed beforehand and kept (8 bytes each) */
#define MAX_MULTISINE_EXTREMA 1e7

static int finish_limits(loader *ld, fu_scenario *sc)
{
    char a[32], b[32], c[32];
    if (sc->t_end < MIN_T_END)
        return fail(ld, &ld->given[KEY_T_END], "[solver] t_end = %s is below "
                    "%g s", real_text(sc->t_end, a), MIN_T_END);
    if (sc->in.type == FU_INPUT_SINE
        && 2.0 * sc->in.frequency * sc->t_end > MAX_STOPS)
        return fail(ld, &ld->given[KEY_FREQUENCY], "[input] frequency = %s "
                    "with t_end = %s: more than %g half periods, each a "
                    "solver stop", real_text(sc->in.frequency, a),
                    real_text(sc->t_end, b), MAX_STOPS);
    if (sc->in.type == FU_INPUT_CHIRP
        && fu_input_chirp_half_periods(&sc->in, sc->t_end) > MAX_STOPS) {
        const key_id k = ld->given[KEY_F0].seq > ld->given[KEY_F1].seq
                             ? KEY_F0 : KEY_F1;
        return fail(ld, &ld->given[k], "[input] f0 = %s, f1 = %s with "
                    "t_end = %s: more than %g half periods, each a solver "
                    "stop", real_text(sc->in.f0, a), real_text(sc->in.f1, b),
                    real_text(sc->t_end, c), MAX_STOPS);
    }
    if (sc->in.type == FU_INPUT_MULTISINE
        && 2.0 * sc->in.freqs[sc->in.nsines - 1] * sc->t_end
           > MAX_MULTISINE_EXTREMA)
        return fail(ld, &ld->given[KEY_FREQUENCIES], "[input] frequencies "
                    "up to %s Hz with t_end = %s: more than %g extrema to "
                    "compute beforehand", real_text(sc->in.freqs[sc->in.nsines
                                                                  - 1], a),
                    real_text(sc->t_end, b), MAX_MULTISINE_EXTREMA);
    if (sc->ctl.period > 0 && sc->t_end / sc->ctl.period > MAX_STOPS)
        return fail(ld, &ld->given[KEY_PERIOD], "[input] period = %s with "
                    "t_end = %s: more than %g sampling instants, each a "
                    "solver stop", real_text(sc->ctl.period, a),
                    real_text(sc->t_end, b), MAX_STOPS);
    return 0;
}

static int finish(loader *ld, fu_scenario *sc)
{
    if (finish_model(ld, sc) != 0 || finish_friction(ld, sc) != 0
        || finish_pendulum_friction(ld, sc) != 0
        || finish_initial(ld, sc) != 0 || finish_input(ld, sc) != 0
        || finish_motor(ld, sc) != 0 || finish_control(ld, sc) != 0
        || finish_solver(ld, sc) != 0 || finish_output(ld, sc) != 0
        || finish_limits(ld, sc) != 0)
        return -1;
    return 0;
}

/* ---- load -------------------------------------------------------------- */

int fu_scenario_load_stream(FILE *in, const char *name,
                            const char *const *sets, int nsets,
                            fu_scenario *sc, fu_error *err)
{
    loader ld = { 0 };
    ld.name = name;
    ld.table_base = name;   /* "<stdin>" has no '/': the working directory */
    ld.err = err;
    int rc = -1;
    memset(sc, 0, sizeof *sc);

    if (fu_ini_parse(in, ld.name, on_line, &ld, ld.err) != 0)
        goto cleanup;
    for (int i = 0; i < nsets; i++) {
        if (apply_set(&ld, sets[i]) != 0)
            goto cleanup;
    }
    if (finish(&ld, sc) != 0)
        goto cleanup;
    rc = 0;

cleanup:
    free(ld.val[KEY_FILE].text);
    if (rc != 0) {
        fu_scenario_free(sc);
        memset(sc, 0, sizeof *sc);
    }
    return rc;
}

int fu_scenario_load(const char *path, const char *const *sets, int nsets,
                     fu_scenario *sc, fu_error *err)
{
    if (strcmp(path, "-") == 0)
        return fu_scenario_load_stream(stdin, "<stdin>", sets, nsets, sc,
                                       err);
    FILE *in = fopen(path, "r");
    if (in == NULL) {
        memset(sc, 0, sizeof *sc);
        return fu_error_at(err, path, 0, "cannot open: %s", strerror(errno));
    }
    const int rc = fu_scenario_load_stream(in, path, sets, nsets, sc, err);
    fclose(in);
    return rc;
}

void fu_scenario_free(fu_scenario *sc)
{
    fu_input_free(&sc->in);
}

/* ---- describe ---------------------------------------------------------- */

static void put_real(FILE *out, const char *key, double x)
{
    fprintf(out, "%s = %.17g\n", key, x);
}

/* The value of key k in sc, for the keys of the friction and input
 * variants. */
static double variant_value(const fu_scenario *sc, key_id k)
{
    switch (k) {
    case KEY_TAU_C: return sc->fr.tau_c;
    case KEY_TAU_S: return sc->fr.tau_s;
    case KEY_TAU_V: return sc->fr.tau_v;
    case KEY_PHIDOT_EPS: return sc->fr.phidot_eps;
    case KEY_PF_TAU_C: return sc->frp.tau_c;
    case KEY_PF_TAU_S: return sc->frp.tau_s;
    case KEY_PF_TAU_V: return sc->b_theta;
    case KEY_VALUE: return sc->in.value;
    case KEY_TIME: return sc->in.time;
    case KEY_START: return sc->in.start;
    case KEY_SLOPE: return sc->in.slope;
    case KEY_AMPLITUDE: return sc->in.amplitude;
    case KEY_FREQUENCY: return sc->in.frequency;
    case KEY_PHASE: return sc->in.phase;
    case KEY_OFFSET: return sc->in.offset;
    case KEY_OMEGA1: return sc->ctl.w1;
    case KEY_ZETA1: return sc->ctl.zeta1;
    case KEY_OMEGA2: return sc->ctl.w2;
    case KEY_ZETA2: return sc->ctl.zeta2;
    case KEY_PERIOD: return sc->ctl.period;
    case KEY_LIMIT: return sc->ctl.limit;
    case KEY_GAIN: return sc->ctl.gain;
    case KEY_CATCH_ANGLE: return sc->ctl.catch_angle;
    case KEY_F0: return sc->in.f0;
    case KEY_F1: return sc->in.f1;
    case KEY_DURATION: return sc->in.duration;
    case KEY_DELAY: return sc->in.delay;
    default: return 0.0;
    }
}

static void put_freqs(FILE *out, const fu_input *in)
{
    fputs("frequencies = ", out);
    for (int k = 0; k < in->nsines; k++)
        fprintf(out, k ? ", %.17g" : "%.17g", in->freqs[k]);
    fputc('\n', out);
}

/* Every key the variant uses, required and optional: writing a key it does
 * not use would make the output a file the loader rejects. */
static void put_variant_keys(FILE *out, const fu_scenario *sc,
                             const key_id *ks, const unsigned char *uses,
                             size_t n)
{
    const fu_control *c = &sc->ctl;
    for (size_t i = 0; i < n; i++) {
        const int design = ks[i] == KEY_OMEGA1 || ks[i] == KEY_ZETA1
                           || ks[i] == KEY_OMEGA2 || ks[i] == KEY_ZETA2;
        if (uses[i] == UNUSED || (design && !c->designed)
            || (ks[i] == KEY_GAINS && c->designed))
            continue;
        if (ks[i] == KEY_FILE)
            fprintf(out, "file = %s\n", sc->in.file ? sc->in.file : "");
        else if (ks[i] == KEY_ABOUT)
            fprintf(out, "about = %s\n", fu_control_about_name(c->about));
        else if (ks[i] == KEY_GAINS)
            fprintf(out, "gains = %.17g, %.17g, %.17g, %.17g\n", c->L[0],
                    c->L[1], c->L[2], c->L[3]);
        else if (ks[i] == KEY_FREQUENCIES)
            put_freqs(out, &sc->in);
        else if (ks[i] == KEY_INTERPOLATION)
            fprintf(out, "interpolation = %s\n",
                    fu_input_interp_name(sc->in.interpolation));
        else
            put_real(out, keys[ks[i]].name, variant_value(sc, ks[i]));
    }
}

/* The lumped parameters a physical or rigid-body set gives, as comments:
 * keys would clash with the set. */
static void describe_derived(FILE *out, const fu_scenario *sc,
                             const char *source)
{
    fprintf(out, "# derived lumped parameters, %s:\n", source);
    fprintf(out, "# alpha = %.17g\n# beta = %.17g\n# beta_s = %.17g\n"
            "# gamma = %.17g\n# delta = %.17g\n", sc->p.alpha, sc->p.beta,
            sc->p.beta_s, sc->p.gamma, sc->p.delta);
}

static void describe_model(FILE *out, const fu_scenario *sc)
{
    fputs("[model]\n", out);
    switch (sc->model_set) {
    case FU_SET_PHYSICAL:
        put_real(out, "m_p", sc->ph.m_p);
        put_real(out, "l_p", sc->ph.l_p);
        put_real(out, "m_a", sc->ph.m_a);
        put_real(out, "l_a", sc->ph.l_a);
        put_real(out, "M", sc->ph.M);
        put_real(out, "J", sc->ph.J);
        put_real(out, "g", sc->ph.g);
        describe_derived(out, sc, "eq. (17)");
        break;
    case FU_SET_RIGID:
        put_real(out, "J_arm", sc->rb.J_arm);
        put_real(out, "l_a", sc->rb.l_a);
        put_real(out, "m_p", sc->rb.m_p);
        put_real(out, "l_cm", sc->rb.l_cm);
        put_real(out, "J_px", sc->rb.J_px);
        put_real(out, "J_py", sc->rb.J_py);
        put_real(out, "J_pz", sc->rb.J_pz);
        put_real(out, "g", sc->rb.g);
        describe_derived(out, sc, "rigid body");
        break;
    case FU_SET_LUMPED:
        put_real(out, "alpha", sc->p.alpha);
        put_real(out, "beta", sc->p.beta);
        put_real(out, "gamma", sc->p.gamma);
        put_real(out, "delta", sc->p.delta);
        put_real(out, "beta_s", sc->p.beta_s);
        break;
    }
    if (!fu_friction_pend_exact(&sc->frp))   /* else [pendulum_friction] */
        put_real(out, "b_theta", sc->b_theta);
}

static void describe_friction(FILE *out, const fu_scenario *sc)
{
    fprintf(out, "\n[friction]\nmodel = %s\n",
            fu_friction_model_name(sc->fr.model));
    put_variant_keys(out, sc, friction_keys, friction_uses[sc->fr.model],
                     N_FRICTION_KEYS);
    if (!fu_friction_pend_exact(&sc->frp))
        return;   /* none or viscous: [model] b_theta says it */
    fprintf(out, "\n[pendulum_friction]\nmodel = %s\n",
            fu_friction_model_name(sc->frp.model));
    put_variant_keys(out, sc, pend_friction_keys,
                     pend_friction_uses[sc->frp.model], N_PEND_FRICTION_KEYS);
}

static void describe_initial(FILE *out, const fu_scenario *sc)
{
    fputs("\n[initial]\n", out);
    put_real(out, "phi", sc->y0[0]);
    put_real(out, "phidot", sc->y0[1]);
    put_real(out, "theta", sc->y0[2]);
    put_real(out, "thetadot", sc->y0[3]);
}

static void describe_input(FILE *out, const fu_scenario *sc)
{
    fprintf(out, "\n[input]\ntype = %s\n", fu_input_type_name(sc->in.type));
    put_variant_keys(out, sc, input_keys, input_uses[sc->in.type],
                     N_INPUT_KEYS);
}

static void describe_motor(FILE *out, const fu_scenario *sc)
{
    if (!(sc->ctl.R_m > 0))
        return;
    fputs("\n[motor]\n", out);
    put_real(out, "R_m", sc->ctl.R_m);
    put_real(out, "k_t", sc->ctl.k_t);
    put_real(out, "k_m", sc->ctl.k_m);
    put_real(out, "u_max", sc->ctl.u_max);
}

static void describe_solver(FILE *out, const fu_scenario *sc)
{
    fputs("\n[solver]\n", out);
    put_real(out, "t_end", sc->t_end);
    fprintf(out, "method = %s\n", method_names[sc->method]);
    put_real(out, "rtol", sc->rtol);
    put_real(out, "atol", sc->atol);
    put_real(out, "max_step", sc->max_step);
    fprintf(out, "max_steps = %ld\nmax_events = %ld\n", sc->max_steps,
            sc->max_events);
}

static void describe_output(FILE *out, const fu_scenario *sc)
{
    fputs("\n[output]\n", out);
    put_real(out, "dt", sc->dt);
    fputs("columns = ", out);
    for (int i = 0; i < sc->ncols; i++)
        fprintf(out, "%s%s", i ? "," : "", fu_csv_column_name(sc->cols[i]));
    fprintf(out, "\nprecision = %d\nevents = %s\n", sc->precision,
            sc->events ? "true" : "false");
    fprintf(out, "encoder_counts = %ld\n", sc->meas.encoder_counts);
    put_real(out, "noise_std", sc->meas.noise_std);
    fprintf(out, "seed = %ld\n", sc->meas.seed);
}

const char *fu_scenario_describable(const fu_scenario *sc)
{
    const char *f = sc->in.type == FU_INPUT_TABLE ? sc->in.file : NULL;
    if (f == NULL)
        return NULL;
    const size_t n = strlen(f);
    if (n > 0 && (f[0] == ' ' || f[0] == '\t' || f[n - 1] == ' '
                  || f[n - 1] == '\t'))
        return "the table's path begins or ends with a blank, which a "
               "scenario cannot hold (values are trimmed)";
    for (size_t i = 0; i < n; i++) {
        const unsigned char c = (unsigned char)f[i];
        if ((c < 0x20 && c != '\t') || c == 0x7f)
            return "the table's path holds a control character, which a "
                   "scenario cannot hold";
        if ((c == '#' || c == ';') && i > 0 && (f[i - 1] == ' '
                                                || f[i - 1] == '\t'))
            return "the table's path holds a blank before '#' or ';', which "
                   "starts a comment in a scenario; move or link the table "
                   "to a path without one";
    }
    return NULL;
}

int fu_scenario_describe(FILE *out, const fu_scenario *sc)
{
    fputs("# furuta-sim scenario, fully resolved (every key, defaults "
          "filled)\n", out);
    describe_model(out, sc);
    describe_friction(out, sc);
    describe_initial(out, sc);
    describe_input(out, sc);
    describe_motor(out, sc);
    describe_solver(out, sc);
    describe_output(out, sc);
    return ferror(out) ? -1 : 0;
}
