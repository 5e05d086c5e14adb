/* Unit tests of the scenario loader (furuta/scenario.h) and its lexer and
 * number syntax (furuta/ini.h): what it accepts and rejects, --set
 * overrides, defaults, the Lund rig's physical parameters lumped into
 * Table 2 (MODEL.md), table inputs, stdin, and the describe round trip
 * (describe, load again: the same fu_scenario field by field, and the same
 * describe text byte by byte).
 *
 * Runs in tests/scenario (meson workdir) for its data files; inline cases
 * are written to a private temporary directory, removed at the end. */
#include "check.h"

#include "furuta/ini.h"
#include "furuta/scenario.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define MAX_TEMP_FILES 16

static char temp_dir[64];
static char temp_files[MAX_TEMP_FILES][128];
static int n_temp_files;

/* Writes text to NAME in the temporary directory; returns its path. */
static const char *write_temp(const char *name, const char *text)
{
    char path[128];
    snprintf(path, sizeof path, "%s/%s", temp_dir, name);
    int slot = -1;
    for (int i = 0; i < n_temp_files; i++) {
        if (strcmp(temp_files[i], path) == 0)
            slot = i;
    }
    if (slot < 0) {
        if (n_temp_files == MAX_TEMP_FILES) {
            fprintf(stderr, "too many temporary files\n");
            exit(1);
        }
        slot = n_temp_files++;
        strcpy(temp_files[slot], path);
    }
    FILE *f = fopen(path, "w");
    if (f == NULL || fputs(text, f) == EOF || fclose(f) != 0) {
        perror(path);
        exit(1);
    }
    return temp_files[slot];
}

static void remove_temps(void)
{
    for (int i = 0; i < n_temp_files; i++)
        remove(temp_files[i]);
    rmdir(temp_dir);
}

/* A valid model and solver, to which cases append their own sections. */
#define LUMPED "[model]\nalpha = 1\nbeta = 2\ngamma = 0.5\ndelta = 3\n"
#define SOLVER "[solver]\nt_end = 1\n"

static int load_text(const char *text, const char *const *sets, int nsets,
                     fu_scenario *sc, fu_error *err)
{
    fu_error_clear(err);
    return fu_scenario_load(write_temp("case.ini", text), sets, nsets, sc, err);
}

static void accept_at(int line, const char *text, const char *const *sets,
                      int nsets)
{
    fu_scenario sc;
    fu_error err;
    if (load_text(text, sets, nsets, &sc, &err) != 0) {
        fprintf(stderr, "%s:%d: rejected: %s\n", __FILE__, line, err.msg);
        check_failures++;
        return;
    }
    fu_scenario_free(&sc);
}

/* The load must fail with a message containing `fragment`. */
static void reject_at(int line, const char *text, const char *const *sets,
                      int nsets, const char *fragment)
{
    fu_scenario sc;
    fu_error err;
    if (load_text(text, sets, nsets, &sc, &err) == 0) {
        fprintf(stderr, "%s:%d: accepted, want an error with '%s'\n",
                __FILE__, line, fragment);
        fu_scenario_free(&sc);
        check_failures++;
        return;
    }
    if (!err.set || strstr(err.msg, fragment) == NULL) {
        fprintf(stderr, "%s:%d: error '%s' lacks '%s'\n", __FILE__, line,
                err.msg, fragment);
        check_failures++;
    }
    /* "*sc holds nothing to free" */
    if (sc.in.t != NULL || sc.in.u != NULL || sc.in.file != NULL) {
        fprintf(stderr, "%s:%d: failed load left memory in *sc\n", __FILE__,
                line);
        check_failures++;
    }
}

#define ACCEPT(text) accept_at(__LINE__, (text), NULL, 0)
#define REJECT(text, fragment) reject_at(__LINE__, (text), NULL, 0, (fragment))
#define ACCEPT_SET(text, ...) do { \
    const char *const sets_[] = { __VA_ARGS__ }; \
    accept_at(__LINE__, (text), sets_, (int)(sizeof sets_ / sizeof *sets_)); \
    } while (0)
#define REJECT_SET(text, fragment, ...) do { \
    const char *const sets_[] = { __VA_ARGS__ }; \
    reject_at(__LINE__, (text), sets_, (int)(sizeof sets_ / sizeof *sets_), \
              (fragment)); \
    } while (0)

static void test_numbers(void)
{
    static const struct { const char *s; double x; } good[] = {
        { "1e-3", 1e-3 }, { "-0.5", -0.5 }, { ".5", 0.5 }, { "5.", 5.0 },
        { "+2", 2.0 }, { "0", 0.0 }, { "1E3", 1000.0 },
        { "0.1", 0.1 }, { "1.7976931348623157e308", 1.7976931348623157e308 },
    };
    for (size_t i = 0; i < sizeof good / sizeof *good; i++) {
        double x = -1;
        CHECK(fu_ini_parse_real(good[i].s, &x) == NULL);
        CHECK(x == good[i].x);
    }
    static const char *const bad[] = {
        "", "abc", "1.5.2", "0x10", "1e400", "-1e400", "nan", "inf",
        "-inf", "infinity", "1,5", "1 5", "1e", "e5", "+", "-", ".", "--1",
        "1d", "0x1p3", "1e-400",
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        double x = 42;
        if (fu_ini_parse_real(bad[i], &x) == NULL) {
            fprintf(stderr, "%s:%d: '%s' accepted as a number\n", __FILE__,
                    __LINE__, bad[i]);
            check_failures++;
        }
        CHECK(x == 42);
    }
    long n = 0;
    CHECK(fu_ini_parse_long("10000", &n) == NULL && n == 10000);
    CHECK(fu_ini_parse_long("-3", &n) == NULL && n == -3);
    static const char *const bad_int[] = {
        "", "1.5", "1e3", "0x10", "abc", "99999999999999999999", "1 2", "+",
    };
    for (size_t i = 0; i < sizeof bad_int / sizeof *bad_int; i++) {
        n = 42;
        CHECK(fu_ini_parse_long(bad_int[i], &n) != NULL);
        CHECK(n == 42);
    }
}

static void test_lund(void)
{
    fu_scenario sc;
    fu_error err;
    fu_error_clear(&err);
    if (fu_scenario_load("lund.ini", NULL, 0, &sc, &err) != 0) {
        fprintf(stderr, "lund.ini: %s\n", err.msg);
        check_failures++;
        return;
    }
    CHECK(sc.model_set == FU_SET_PHYSICAL);
    CHECK(sc.ph.m_p == 0.00775 && sc.ph.l_p == 0.4125 && sc.ph.m_a == 0.072);
    CHECK(sc.ph.l_a == 0.250 && sc.ph.M == 0.02025 && sc.ph.J == 0.0000972);
    CHECK(sc.ph.g == 9.81);
    /* MODEL.md, "Measured rig": Table 2 at full precision */
    CHECK_CLOSE(sc.p.alpha, 0.0033472, 1e-14, 0);
    CHECK_CLOSE(sc.p.beta, 0.003885234375, 1e-14, 0);
    CHECK_CLOSE(sc.p.gamma, 0.002487890625, 1e-14, 0);
    CHECK_CLOSE(sc.p.delta, 0.097624828125, 1e-14, 0);
    CHECK(sc.fr.model == FU_FRICTION_STICTION);
    CHECK(sc.fr.tau_c == 0.01 && sc.fr.tau_s == 0.015 && sc.fr.tau_v == 0);
    CHECK(sc.y0[0] == 0 && sc.y0[1] == 0 && sc.y0[3] == 0);
    CHECK(sc.y0[2] == 1.5707963267948966);
    CHECK(sc.t_end == 5 && sc.dt == 0.01);
    fu_scenario_free(&sc);
}

static void test_defaults(void)
{
    fu_scenario sc;
    fu_error err;
    if (load_text(LUMPED SOLVER, NULL, 0, &sc, &err) != 0) {
        fprintf(stderr, "defaults: %s\n", err.msg);
        check_failures++;
        return;
    }
    CHECK(sc.model_set == FU_SET_LUMPED);
    CHECK(sc.p.alpha == 1 && sc.p.beta == 2 && sc.p.gamma == 0.5
          && sc.p.delta == 3 && sc.p.beta_s == 2);
    CHECK(sc.b_theta == 0);
    CHECK(sc.fr.model == FU_FRICTION_NONE);
    CHECK(sc.fr.tau_c == 0 && sc.fr.tau_s == 0 && sc.fr.tau_v == 0
          && sc.fr.phidot_eps == 0);
    for (int i = 0; i < 4; i++)
        CHECK(sc.y0[i] == 0);
    CHECK(sc.in.type == FU_INPUT_NONE && sc.in.n == 0 && sc.in.file == NULL);
    CHECK(sc.t_end == 1);
    CHECK(sc.method == FU_METHOD_ADAMS);
    CHECK(sc.rtol == 1e-10 && sc.atol == 1e-12 && sc.max_step == 0);
    CHECK(sc.max_steps == 10000 && sc.max_events == 10000);
    CHECK(sc.dt == 0.001 && sc.precision == 17 && sc.events == 0);
    fu_column cols[FU_COL_COUNT];
    int ncols;
    const char *why;
    CHECK(fu_csv_parse_columns(FU_CSV_DEFAULT_COLUMNS, cols, &ncols, &why) == 0);
    CHECK(sc.ncols == ncols);
    CHECK(memcmp(sc.cols, cols, (size_t)ncols * sizeof *cols) == 0);
    fu_scenario_free(&sc);

    /* the physical set's g defaults to 9.81; coulomb breaks away at tau_c */
    if (load_text("[model]\nm_p = 1\nl_p = 1\nm_a = 1\nl_a = 1\nM = 0\n"
                  "J = 0\n[friction]\nmodel = coulomb\ntau_c = 0.25\n" SOLVER,
                  NULL, 0, &sc, &err) != 0) {
        fprintf(stderr, "coulomb: %s\n", err.msg);
        check_failures++;
        return;
    }
    CHECK(sc.ph.g == 9.81);
    CHECK(sc.fr.model == FU_FRICTION_COULOMB && sc.fr.tau_c == 0.25
          && sc.fr.tau_s == 0.25 && sc.fr.tau_v == 0);
    fu_scenario_free(&sc);
}

static void test_syntax_accepted(void)
{
    ACCEPT(LUMPED SOLVER);
    ACCEPT("[model]\n\talpha\t=\t1\t\n beta=2\ngamma= 0.5\ndelta =3\n"
           SOLVER);                                   /* tabs, spacing */
    ACCEPT("[model]\r\nalpha = 1\r\nbeta = 2\r\ngamma = 0.5\r\ndelta = 3\r\n"
           "[solver]\r\nt_end = 1\r\n");              /* CRLF */
    ACCEPT(LUMPED "[solver]\nt_end = 1");             /* no final newline */
    ACCEPT("\xEF\xBB\xBF" LUMPED SOLVER);             /* UTF-8 BOM */
    ACCEPT("# comment\n; comment\n   # indented\n\n" LUMPED
           "[solver] # trailing comment on a header\n"
           "t_end = 1 # trailing\nrtol = 1e-8\t; trailing\n");
    ACCEPT(LUMPED SOLVER "[model]\nb_theta = 0.1\n");  /* header repeated */
    ACCEPT(LUMPED SOLVER "[ output ]\ncolumns = t, phi ,mode\n");
    ACCEPT(LUMPED SOLVER "[output]\nevents = true\nprecision = 1\n");
    ACCEPT(LUMPED "[solver]\nt_end = 1\nmethod = bdf\nmax_step = 0.5\n"
           "max_steps = 1\nmax_events = 1\natol = 1e-300\n");
    ACCEPT(LUMPED SOLVER "[friction]\nmodel = karnopp\ntau_c = 0.01\n"
           "tau_s = 0.01\nphidot_eps = 0.02\ntau_v = 0.001\n");
    ACCEPT(LUMPED SOLVER "[friction]\nmodel = viscous\ntau_v = 0\n");
    ACCEPT(LUMPED SOLVER "[input]\ntype = sine\namplitude = 1\n"
           "frequency = 2\n");
    ACCEPT(LUMPED SOLVER "[input]\ntype = step\ntime = -1\nvalue = 0\n");
    ACCEPT("[model]\nalpha = 1\nbeta = 1\ngamma = -0.999\ndelta = 1\n"
           SOLVER);                       /* gamma may be negative */
    ACCEPT(LUMPED "[initial]\nphi = -3\nphidot = 1e-3\ntheta = 3.14\n"
           "thetadot = -.5\n" SOLVER);
}

static void test_syntax_rejected(void)
{
    REJECT("[modle]\n", "case.ini:1: unknown section [modle]");
    REJECT("[model\n", "case.ini:1: section header without closing ']'");
    REJECT("[]\n", "case.ini:1: empty section name");
    REJECT("[model] x\n", "case.ini:1: unexpected text 'x'");
    REJECT("alpha = 1\n", "case.ini:1: key 'alpha' outside any section");
    REJECT(LUMPED "t_end\n", "case.ini:6: expected 'key = value'");
    REJECT(LUMPED "= 3\n", "case.ini:6: missing key before '='");
    REJECT(LUMPED "Alpha = 1\n", "case.ini:6: [model] unknown key 'Alpha'");
    REJECT(LUMPED "alpha = 1\n",
           "case.ini:6: [model] duplicate key alpha (first given on line 2)");
    REJECT(LUMPED SOLVER "[model]\nbeta = 2\n",
           "case.ini:9: [model] duplicate key beta");
}

/* Strings with an embedded NUL cannot go through write_temp's fputs. */
static void test_nul_byte(void)
{
    char path[128];
    snprintf(path, sizeof path, "%s/case.ini", temp_dir);
    FILE *f = fopen(path, "w");
    static const char text[] = "[solver]\nt_end = 1\0junk\n";
    CHECK(f != NULL && fwrite(text, 1, sizeof text - 1, f) == sizeof text - 1);
    CHECK(f != NULL && fclose(f) == 0);
    fu_scenario sc;
    fu_error err;
    fu_error_clear(&err);
    CHECK(fu_scenario_load(path, NULL, 0, &sc, &err) != 0);
    CHECK(strstr(err.msg, "case.ini:2: NUL byte") != NULL);
}

static void test_values_rejected(void)
{
    static const char *const bad_numbers[] = {
        "abc", "1.5.2", "0x10", "1e400", "nan", "inf", "1,5",
    };
    char text[256], want[128];
    for (size_t i = 0; i < sizeof bad_numbers / sizeof *bad_numbers; i++) {
        snprintf(text, sizeof text, LUMPED "[solver]\nt_end = 1\nrtol = %s\n",
                 bad_numbers[i]);
        snprintf(want, sizeof want, "case.ini:8: [solver] rtol = %s: ",
                 bad_numbers[i]);
        reject_at(__LINE__, text, NULL, 0, want);
    }
    REJECT(LUMPED "[solver]\nt_end =\n", "case.ini:7: [solver] t_end: empty "
           "value, expected a number");
    REJECT(LUMPED "[solver]\nt_end = 1 # \n[output]\ndt = # none\n",
           "case.ini:9: [output] dt: empty value");
    REJECT(LUMPED SOLVER "[solver]\nmax_steps = 1.5\n",
           "case.ini:9: [solver] max_steps = 1.5: expected a decimal integer");
    REJECT(LUMPED SOLVER "[solver]\nmax_events = 0\n",
           "case.ini:9: [solver] max_events = 0: must be >= 1");
    REJECT(LUMPED SOLVER "[solver]\nrtol = 0\n", "rtol = 0: must be > 0");
    REJECT(LUMPED SOLVER "[solver]\nrtol = 1\n", "rtol = 1: must be > 0 and < 1");
    REJECT(LUMPED SOLVER "[solver]\natol = -1e-12\n", "atol = -1e-12: must be > 0");
    REJECT(LUMPED SOLVER "[solver]\nmax_step = -1\n", "max_step = -1: must be >= 0");
    REJECT(LUMPED SOLVER "[solver]\nmethod = rk4\n", "method = rk4: unknown method");
    REJECT(LUMPED "[solver]\nt_end = 0\n", "case.ini:7: [solver] t_end = 0: must be > 0");
    REJECT(LUMPED "[solver]\nt_end = -1\n", "t_end = -1: must be > 0");
    REJECT(LUMPED SOLVER "[output]\ndt = 0\n", "case.ini:9: [output] dt = 0: must be > 0");
    REJECT(LUMPED SOLVER "[output]\nprecision = 18\n",
           "precision = 18: must be between 1 and 17");
    REJECT(LUMPED SOLVER "[output]\nprecision = 0\n", "must be between 1 and 17");
    REJECT(LUMPED SOLVER "[output]\nevents = yes\n",
           "case.ini:9: [output] events = yes: expected true or false");
    REJECT(LUMPED SOLVER "[output]\ncolumns = t,psi\n",
           "case.ini:9: [output] columns = t,psi: unknown column");
    REJECT(LUMPED SOLVER "[output]\ncolumns = t,phi,t\n", "column listed twice");
    REJECT(LUMPED SOLVER "[output]\ncolumns =\n", "[output] columns: ");
}

static void test_model_rules(void)
{
    REJECT("[model]\nb_theta = 0\n" SOLVER,
           "case.ini:1: [model] no model parameters");
    REJECT(SOLVER, "case.ini: [model] no model parameters");
    REJECT("[model]\nm_p = 1\nl_p = 1\nm_a = 1\nM = 1\n" SOLVER,
           "case.ini:1: [model] incomplete physical set: missing l_a, J");
    REJECT("[model]\ng = 9.8\n" SOLVER,
           "case.ini:1: [model] incomplete model: g alone does not say "
           "which set");
    REJECT("[model]\nl_a = 1\nm_p = 1\nl_cm = 0.5\n" SOLVER,
           "case.ini:1: [model] incomplete rigid-body set: missing J_arm, "
           "J_px");
    REJECT("[model]\nJ_arm = 1\nl_a = 1\nm_p = 1\nl_cm = 0.5\n"
           "J_px = 1\nJ_py = 0.1\nJ_pz = 0.2\n" SOLVER,
           "case.ini:8: [model] not a rigid body: the principal moments "
           "violate the triangle inequality");
    REJECT("[model]\nJ_arm = 1\nl_a = 1\nm_p = 1\nl_cm = 0.5\n"
           "J_px = 0.1\nJ_pz = 0.3\n" SOLVER,
           "case.ini:7: [model] not a rigid body: the principal moments "
           "violate the triangle inequality");
    REJECT("[model]\nJ_arm = 1\nl_a = 1\nm_p = 1\nl_cm = 0.5\n"
           "J_px = 0.1\nM = 0\n" SOLVER,
           "case.ini:7: [model] M given together with J_arm");
    REJECT(LUMPED "J_px = 1\n" SOLVER,
           "case.ini:6: [model] J_px given together with alpha");
    REJECT(LUMPED "beta_s = -1\n" SOLVER,
           "case.ini:6: [model] alpha = 1, beta_s = -1 give alpha + beta_s "
           "= 0: the inertia about the vertical axis");
    REJECT("[model]\nalpha = 1\nbeta = 1\n" SOLVER,
           "case.ini:1: [model] incomplete lumped set: missing gamma, delta");
    REJECT(LUMPED "m_p = 1\n" SOLVER,
           "case.ini:6: [model] m_p given together with alpha");
    REJECT("[model]\nm_p = 1\ngamma = 1\n" SOLVER,
           "case.ini:3: [model] gamma given together with m_p");
    REJECT("[model]\nalpha = 1\nbeta = 1\ngamma = 1\ndelta = 1\n" SOLVER,
           "case.ini:4: [model] alpha = 1, beta = 1, gamma = 1 give "
           "alpha*beta - gamma^2 = 0: ");
    REJECT("[model]\nalpha = 1\nbeta = 1\ngamma = 1\ndelta = 1\n" SOLVER,
           "det D");
    REJECT("[model]\nalpha = 1\nbeta = 1\ngamma = -2\ndelta = 1\n" SOLVER,
           "alpha*beta - gamma^2 = -3");
    REJECT("[model]\nalpha = 0\n", "case.ini:2: [model] alpha = 0: must be > 0");
    REJECT("[model]\nbeta = -1\n", "[model] beta = -1: must be > 0");
    REJECT("[model]\ndelta = 0\n", "[model] delta = 0: must be > 0");
    REJECT("[model]\nm_a = -0.1\n", "case.ini:2: [model] m_a = -0.1: must be >= 0");
    REJECT("[model]\nl_p = 0\n", "[model] l_p = 0: must be > 0");
    REJECT("[model]\ng = 0\n", "[model] g = 0: must be > 0");
    REJECT(LUMPED "b_theta = -1\n", "[model] b_theta = -1: must be >= 0");
    REJECT("[model]\nm_p = 0\nl_p = 1\nm_a = 1\nl_a = 1\nM = 0\nJ = 0\n"
           SOLVER, "case.ini:7: [model] not a physical parameter set: ");
}

static void test_friction_rules(void)
{
    REJECT(LUMPED SOLVER "[friction]\nmodel = dry\n",
           "case.ini:9: [friction] model = dry: unknown friction model");
    REJECT(LUMPED SOLVER "[friction]\nmodel = stiction\ntau_c = 0.01\n"
           "tau_s = 0.005\n",
           "case.ini:11: [friction] tau_s = 0.005 is below tau_c = 0.01");
    REJECT(LUMPED SOLVER "[friction]\nmodel = stiction\ntau_c = -0.01\n",
           "case.ini:10: [friction] tau_c = -0.01: must be >= 0");
    REJECT(LUMPED SOLVER "[friction]\nmodel = karnopp\ntau_c = 0.01\n"
           "tau_s = 0.015\n",
           "case.ini:9: [friction] model = karnopp needs phidot_eps");
    REJECT(LUMPED SOLVER "[friction]\nmodel = karnopp\ntau_c = 0.01\n"
           "tau_s = 0.015\nphidot_eps = 0\n",
           "case.ini:12: [friction] phidot_eps = 0: must be > 0");
    REJECT(LUMPED SOLVER "[friction]\nmodel = stiction\n",
           "case.ini:9: [friction] model = stiction needs tau_c, tau_s");
    REJECT(LUMPED SOLVER "[friction]\nmodel = coulomb\ntau_c = 0.01\n"
           "tau_s = 0.02\n",
           "case.ini:11: [friction] tau_s: key not used by model = coulomb "
           "(it uses tau_c, tau_v)");
    REJECT(LUMPED SOLVER "[friction]\ntau_c = 0.01\n",
           "case.ini:9: [friction] tau_c: key not used by model = none "
           "(it uses no other key)");
    REJECT(LUMPED SOLVER "[friction]\nmodel = viscous\n",
           "[friction] model = viscous needs tau_v");
    REJECT(LUMPED SOLVER "[friction]\nmodel = stiction\ntau_c = 0.01\n"
           "tau_s = 0.02\nphidot_eps = 0.1\n",
           "case.ini:12: [friction] phidot_eps: key not used by model = "
           "stiction");
}

static void test_input_rules(void)
{
    REJECT(LUMPED SOLVER "[input]\ntype = pulse\n",
           "case.ini:9: [input] type = pulse: unknown input type");
    REJECT(LUMPED SOLVER "[input]\ntype = constant\n",
           "case.ini:9: [input] type = constant needs value");
    REJECT(LUMPED SOLVER "[input]\ntype = step\nvalue = 1\n",
           "case.ini:9: [input] type = step needs time");
    REJECT(LUMPED SOLVER "[input]\ntype = ramp\n",
           "[input] type = ramp needs start, slope");
    REJECT(LUMPED SOLVER "[input]\ntype = constant\nvalue = 1\nslope = 2\n",
           "case.ini:11: [input] slope: key not used by type = constant "
           "(it uses value, delay)");
    REJECT(LUMPED SOLVER "[input]\nvalue = 1\n",
           "case.ini:9: [input] value: key not used by type = none");
    REJECT(LUMPED SOLVER "[input]\ntype = sine\namplitude = 1\n"
           "frequency = 0\n",
           "case.ini:11: [input] frequency = 0: must be > 0");
    REJECT(LUMPED SOLVER "[input]\ntype = table\n",
           "[input] type = table needs file");
    REJECT(LUMPED SOLVER "[input]\ntype = table\nfile = no-such.csv\n",
           "case.ini:10: [input] file = no-such.csv: cannot open ");
    REJECT(LUMPED SOLVER "[input]\ntype = table\nfile =\n",
           "case.ini:10: [input] file: empty value, expected a file name");
    REJECT(LUMPED SOLVER "[input]\ntype = table\nfile = torque.csv\n"
           "interpolation = zoh\n",
           "case.ini:11: [input] interpolation = zoh: unknown interpolation "
           "(known: linear, hold)");
    REJECT(LUMPED SOLVER "[input]\ntype = step\nvalue = 1\ntime = 0\n"
           "delay = -0.001\n",
           "case.ini:12: [input] delay = -0.001: must be >= 0");
    REJECT(LUMPED SOLVER "[input]\ntype = step\nvalue = 1\ntime = 0\n"
           "delay = nan\n",
           "case.ini:12: [input] delay = nan: expected a plain decimal number");
    REJECT(LUMPED SOLVER "[input]\ntype = feedback\ngains = 1, 2, 3, 4\n"
           "delay = 0.001\n",
           "case.ini:11: [input] delay = 0.001 needs period > 0: a sampled "
           "law's u_k acts from k period + delay");
    REJECT(LUMPED SOLVER "[input]\ntype = swingup\ngains = 1, 2, 3, 4\n"
           "gain = 100\nlimit = 0.1\nperiod = 0.001\ndelay = 0.001\n",
           "case.ini:14: [input] delay: key not used by type = swingup (it "
           "uses gains, omega1, zeta1, omega2, zeta2, period, limit, gain, "
           "catch_angle, release_angle, pulse_time, pulse_width, "
           "pulse_value): a delay applies to the open-loop types");
    REJECT(LUMPED SOLVER "[input]\ntype = sine\namplitude = 1\n"
           "frequency = 1\ninterpolation = hold\n",
           "case.ini:12: [input] interpolation: key not used by type = sine");
}

static void test_solver_rules(void)
{
    REJECT(LUMPED, "case.ini: [solver] t_end is required");
    REJECT(LUMPED "[solver]\nrtol = 1e-8\n",
           "case.ini:6: [solver] t_end is required");
}

static void test_sets(void)
{
    fu_scenario sc;
    fu_error err;
    /* override, add a key, add a section the file lacks, the last wins */
    const char *const sets[] = {
        "solver.rtol=1e-6", "model.b_theta = 0.5", "output.precision=6",
        "friction.model=coulomb", "friction.tau_c=0.1",
        "solver.rtol=1e-7", "initial.theta=3",
    };
    if (load_text(LUMPED "[solver]\nt_end = 1\nrtol = 1e-9\n", sets,
                  (int)(sizeof sets / sizeof *sets), &sc, &err) != 0) {
        fprintf(stderr, "sets: %s\n", err.msg);
        check_failures++;
    } else {
        CHECK(sc.rtol == 1e-7);
        CHECK(sc.b_theta == 0.5);
        CHECK(sc.precision == 6);
        CHECK(sc.fr.model == FU_FRICTION_COULOMB && sc.fr.tau_c == 0.1);
        CHECK(sc.y0[2] == 3);
        fu_scenario_free(&sc);
    }
    ACCEPT_SET(LUMPED, "solver.t_end=2");     /* the required key from --set */
    /* a --set replaces a file value that alone would be an error later */
    ACCEPT_SET(LUMPED SOLVER "[friction]\nmodel = stiction\ntau_c = 0.02\n"
               "tau_s = 0.03\n", "friction.tau_s=0.02");
    /* keys of the file's input type stay: switching the type is an error */
    REJECT_SET(LUMPED SOLVER "[input]\ntype = step\ntime = 1\nvalue = 2\n",
               "case.ini:10: [input] time: key not used by type = constant",
               "input.type=constant");
    REJECT_SET(LUMPED SOLVER "[input]\ntype = step\ntime = 1\nvalue = 2\n",
               "--set input.time=: [input] time: empty value", "input.time=");

    /* an override without '=' removes the key (--unset): the file's
     * input type's keys go with it, so switching the type works */
    ACCEPT_SET(LUMPED SOLVER "[input]\ntype = step\ntime = 1\nvalue = 2\n",
               "input.time", "input.type=constant");
    REJECT_SET(LUMPED SOLVER "[input]\ntype = step\ntime = 1\nvalue = 2\n",
               "case.ini:9: [input] type = step needs time", "input.time");
    REJECT_SET(LUMPED SOLVER, "--unset solver: expected SECTION.KEY (no '.'",
               "solver");
    REJECT_SET(LUMPED SOLVER, "--unset solver.rtoll: [solver] unknown key "
               "'rtoll'", "solver.rtoll");
    REJECT_SET(LUMPED SOLVER, "--set rtol=1: expected SECTION.KEY=VALUE",
               "rtol=1");
    REJECT_SET(LUMPED SOLVER, "--set solver.rtoll=1: [solver] unknown key "
               "'rtoll'", "solver.rtoll=1");
    REJECT_SET(LUMPED SOLVER, "--set solvr.rtol=1: unknown section [solvr]",
               "solvr.rtol=1");
    REJECT_SET(LUMPED SOLVER, "--set solver.rtol=abc: [solver] rtol = abc: "
               "expected a plain decimal number", "solver.rtol=abc");
    REJECT_SET(LUMPED SOLVER, "--set solver.rtol=: [solver] rtol: empty value",
               "solver.rtol=");
    REJECT_SET(LUMPED SOLVER, "--set model.gamma=2: [model] alpha = 1, "
               "beta = 2, gamma = 2 give alpha*beta - gamma^2 = -2",
               "model.gamma=2");
    REJECT_SET(LUMPED SOLVER "[friction]\nmodel = stiction\ntau_c = 0.01\n"
               "tau_s = 0.015\n", "--set friction.tau_c=0.02: [friction] "
               "tau_s = 0.015 is below tau_c = 0.02", "friction.tau_c=0.02");
    REJECT_SET(LUMPED SOLVER, "--set input.slope=1: [input] slope: key not "
               "used by type = none", "input.slope=1");
    REJECT_SET(LUMPED SOLVER, "--set model.m_p=1: [model] m_p given together "
               "with alpha", "model.m_p=1");
    /* the first bad --set is the one reported */
    REJECT_SET(LUMPED SOLVER, "--set solver.atol=0: ", "solver.rtol=1e-3",
               "solver.atol=0", "solver.dt=1");
    /* errors in the file come before the overrides */
    REJECT_SET(LUMPED "[solver]\nt_end = x\n", "case.ini:7: [solver] t_end = x",
               "solver.t_end=1");
}

static void test_table(void)
{
    fu_scenario sc;
    fu_error err;
    fu_error_clear(&err);
    if (fu_scenario_load("table.ini", NULL, 0, &sc, &err) != 0) {
        fprintf(stderr, "table.ini: %s\n", err.msg);
        check_failures++;
        return;
    }
    CHECK(sc.in.type == FU_INPUT_TABLE);
    CHECK(sc.in.n == 4);
    if (sc.in.n == 4) {
        CHECK(sc.in.t[0] == 0 && sc.in.t[1] == 0.5 && sc.in.t[2] == 1.0
              && sc.in.t[3] == 2.5);
        CHECK(sc.in.u[0] == 0 && sc.in.u[1] == 0.02 && sc.in.u[2] == -0.01
              && sc.in.u[3] == 0);
    }
    CHECK(sc.in.file != NULL && sc.in.file[0] == '/');
    const char *tail = "/tests/scenario/torque.csv";
    CHECK(sc.in.file != NULL && strlen(sc.in.file) > strlen(tail)
          && strcmp(sc.in.file + strlen(sc.in.file) - strlen(tail), tail) == 0);
    fu_scenario_free(&sc);

    /* fu_input_load_table directly: failure leaves the input unchanged */
    fu_input in = { 0 };
    fu_error_clear(&err);
    CHECK(fu_input_load_table(&in, "torque.csv", &err) == 0);
    CHECK(in.n == 4);
    const double *t_before = in.t;
    static const struct { const char *text, *want; } bad[] = {
        { "t,tau_u\n", "tbl.csv: no data rows" },
        { "", "tbl.csv: no data rows" },
        { "0,0\n1,1\n1,2\n", "tbl.csv:3: t = 1 is not after the previous "
                             "row's t = 1" },
        { "0,0\n2,1\n1,2\n", "tbl.csv:3: t = 1 is not after" },
        { "0,0\n1,nan\n", "tbl.csv:2: tau_u = nan: expected a plain decimal" },
        { "0,abc\n", "tbl.csv:1: tau_u = abc: " },
        { "0,0\nx,1\n", "tbl.csv:2: t = x: " },
        { "0,0\n1\n", "tbl.csv:2: expected two comma-separated numbers" },
        { "0,0,0\n", "tbl.csv:1: expected two comma-separated numbers" },
        { "0,0\nt,tau_u\n", "tbl.csv:2: t = t:" },
        { "time,torque\n0,0\n", "tbl.csv:1: t = time:" },
        { "0,\n", "tbl.csv:1: tau_u: empty value" },
        { "0,1e400\n", "tbl.csv:1: tau_u = 1e400: out of the range" },
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        fu_error_clear(&err);
        const char *path = write_temp("tbl.csv", bad[i].text);
        if (fu_input_load_table(&in, path, &err) == 0
            || strstr(err.msg, bad[i].want) == NULL) {
            fprintf(stderr, "%s:%d: table '%s': got '%s', want '%s'\n",
                    __FILE__, __LINE__, bad[i].text, err.msg, bad[i].want);
            check_failures++;
        }
        CHECK(in.n == 4 && in.t == t_before);
    }
    fu_error_clear(&err);
    CHECK(fu_input_load_table(&in, "no-such.csv", &err) != 0);
    CHECK(strstr(err.msg, "no-such.csv: cannot open: ") != NULL);
    fu_error_clear(&err);
    CHECK(fu_input_load_table(&in, write_temp("tbl.csv", "\r\n1e-3 , 5\r\n"),
                              &err) == 0);
    CHECK(in.n == 1 && in.t[0] == 1e-3 && in.u[0] == 5);
    fu_input_free(&in);
}

static void test_stdin(void)
{
    fu_scenario sc;
    fu_error err;
    /* relative table paths resolve against the working directory */
    if (freopen(write_temp("stdin.ini", LUMPED SOLVER "[input]\ntype = table"
                           "\nfile = torque.csv\n"), "r", stdin) == NULL) {
        perror("freopen");
        check_failures++;
        return;
    }
    fu_error_clear(&err);
    if (fu_scenario_load("-", NULL, 0, &sc, &err) != 0) {
        fprintf(stderr, "stdin: %s\n", err.msg);
        check_failures++;
    } else {
        CHECK(sc.in.n == 4);
        fu_scenario_free(&sc);
    }
    CHECK(freopen(write_temp("stdin.ini", LUMPED "[solver]\nt_end = 1\n"
                             "rtol = -1\n"), "r", stdin) != NULL);
    fu_error_clear(&err);
    CHECK(fu_scenario_load("-", NULL, 0, &sc, &err) != 0);
    if (strstr(err.msg, "<stdin>:8: [solver] rtol = -1") != err.msg) {
        fprintf(stderr, "%s:%d: stdin error: %s\n", __FILE__, __LINE__,
                err.msg);
        check_failures++;
    }
}

static void test_files(void)
{
    fu_scenario sc;
    fu_error err;
    fu_error_clear(&err);
    CHECK(fu_scenario_load("no-such.ini", NULL, 0, &sc, &err) != 0);
    CHECK(strcmp(err.msg, "no-such.ini: cannot open: No such file or "
                 "directory") == 0);
    fu_error_clear(&err);
    CHECK(fu_scenario_load(temp_dir, NULL, 0, &sc, &err) != 0);
    CHECK(strstr(err.msg, ": cannot read: Is a directory") != NULL);
    fu_error_clear(&err);
    CHECK(fu_scenario_load("crlf.ini", NULL, 0, &sc, &err) == 0);
    CHECK(sc.p.delta == 3 && sc.t_end == 1);
    fu_scenario_free(&sc);
}

/* ---- describe round trip ------------------------------------------------ */

/* Bit-identical, so that -0 and 0 differ. */
static int same_real(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

static int same_input(const fu_input *a, const fu_input *b)
{
    if (a->type != b->type || !same_real(a->value, b->value)
        || !same_real(a->time, b->time) || !same_real(a->start, b->start)
        || !same_real(a->slope, b->slope)
        || !same_real(a->amplitude, b->amplitude)
        || !same_real(a->frequency, b->frequency)
        || !same_real(a->phase, b->phase) || !same_real(a->offset, b->offset)
        || a->interpolation != b->interpolation
        || !same_real(a->delay, b->delay)
        || a->n != b->n || (a->file == NULL) != (b->file == NULL))
        return 0;
    if (a->file != NULL && strcmp(a->file, b->file) != 0)
        return 0;
    for (size_t i = 0; i < a->n; i++) {
        if (!same_real(a->t[i], b->t[i]) || !same_real(a->u[i], b->u[i]))
            return 0;
    }
    return 1;
}

static int same_scenario(const fu_scenario *a, const fu_scenario *b)
{
    if (a->model_set != b->model_set || !same_real(a->p.alpha, b->p.alpha)
        || !same_real(a->p.beta, b->p.beta)
        || !same_real(a->p.beta_s, b->p.beta_s)
        || !same_real(a->p.gamma, b->p.gamma)
        || !same_real(a->p.delta, b->p.delta)
        || !same_real(a->b_theta, b->b_theta))
        return 0;
    if (a->model_set == FU_SET_RIGID
        && (!same_real(a->rb.J_arm, b->rb.J_arm)
            || !same_real(a->rb.l_a, b->rb.l_a)
            || !same_real(a->rb.m_p, b->rb.m_p)
            || !same_real(a->rb.l_cm, b->rb.l_cm)
            || !same_real(a->rb.J_px, b->rb.J_px)
            || !same_real(a->rb.J_py, b->rb.J_py)
            || !same_real(a->rb.J_pz, b->rb.J_pz)
            || !same_real(a->rb.g, b->rb.g)))
        return 0;
    if (a->model_set == FU_SET_PHYSICAL
        && (!same_real(a->ph.m_p, b->ph.m_p) || !same_real(a->ph.l_p, b->ph.l_p)
            || !same_real(a->ph.m_a, b->ph.m_a)
            || !same_real(a->ph.l_a, b->ph.l_a) || !same_real(a->ph.M, b->ph.M)
            || !same_real(a->ph.J, b->ph.J) || !same_real(a->ph.g, b->ph.g)))
        return 0;
    if (a->fr.model != b->fr.model || !same_real(a->fr.tau_c, b->fr.tau_c)
        || !same_real(a->fr.tau_s, b->fr.tau_s)
        || !same_real(a->fr.tau_v, b->fr.tau_v)
        || !same_real(a->fr.phidot_eps, b->fr.phidot_eps))
        return 0;
    for (int i = 0; i < 4; i++) {
        if (!same_real(a->y0[i], b->y0[i]))
            return 0;
    }
    if (!same_input(&a->in, &b->in))
        return 0;
    if (!same_real(a->t_end, b->t_end) || a->method != b->method
        || !same_real(a->rtol, b->rtol) || !same_real(a->atol, b->atol)
        || !same_real(a->max_step, b->max_step)
        || a->max_steps != b->max_steps || a->max_events != b->max_events)
        return 0;
    if (!same_real(a->dt, b->dt) || a->ncols != b->ncols
        || a->precision != b->precision || a->events != b->events)
        return 0;
    for (int i = 0; i < a->ncols; i++) {
        if (a->cols[i] != b->cols[i])
            return 0;
    }
    return 1;
}

/* describe(sc) as a string (caller frees), or NULL. */
static char *describe_text(const fu_scenario *sc)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (f == NULL)
        return NULL;
    const int rc = fu_scenario_describe(f, sc);
    if (fclose(f) != 0 || rc != 0) {
        free(buf);
        return NULL;
    }
    return buf;
}

/* Loads path, describes it, loads the description: the two scenarios must
 * be identical and so must a second description. Returns the first
 * description for further checks (caller frees) or NULL. */
static char *round_trip_at(int line, const char *path, const char *const *sets,
                           int nsets)
{
    fu_scenario a, b;
    fu_error err;
    char *text = NULL, *again = NULL;
    int loaded_a = 0, loaded_b = 0, ok = 0;

    fu_error_clear(&err);
    if (fu_scenario_load(path, sets, nsets, &a, &err) != 0)
        goto cleanup;
    loaded_a = 1;
    if ((text = describe_text(&a)) == NULL)
        goto cleanup;
    fu_error_clear(&err);
    if (fu_scenario_load(write_temp("described.ini", text), NULL, 0, &b,
                         &err) != 0)
        goto cleanup;
    loaded_b = 1;
    if (!same_scenario(&a, &b)) {
        snprintf(err.msg, sizeof err.msg, "reloaded scenario differs");
        goto cleanup;
    }
    if ((again = describe_text(&b)) == NULL || strcmp(text, again) != 0) {
        snprintf(err.msg, sizeof err.msg, "second describe differs");
        goto cleanup;
    }
    ok = 1;

cleanup:
    if (!ok) {
        fprintf(stderr, "%s:%d: round trip of %s: %s\n%s", __FILE__, line,
                path, err.msg, text ? text : "");
        check_failures++;
        free(text);
        text = NULL;
    }
    free(again);
    if (loaded_b)
        fu_scenario_free(&b);
    if (loaded_a)
        fu_scenario_free(&a);
    return text;
}

#define ROUND_TRIP(path) round_trip_at(__LINE__, (path), NULL, 0)

static void test_describe(void)
{
    char *text = ROUND_TRIP("lund.ini");
    if (text != NULL) {
        /* the derived lumped parameters as comments, all keys present */
        CHECK(strstr(text, "\n# alpha = ") != NULL);
        CHECK(strstr(text, "\n# delta = ") != NULL);
        CHECK(strstr(text, "\ng = 9.8100000000000005\n") != NULL);
        CHECK(strstr(text, "\ntau_s = 0.014999999999999999\n") != NULL);
        CHECK(strstr(text, "\nrtol = 1e-10\n") != NULL);
        CHECK(strstr(text, "\nmax_events = 10000\n") != NULL);
        CHECK(strstr(text, "\ncolumns = " FU_CSV_DEFAULT_COLUMNS "\n") != NULL);
        CHECK(strstr(text, "\nevents = false\n") != NULL);
        free(text);
    }
    text = ROUND_TRIP("table.ini");
    if (text != NULL) {
        CHECK(strstr(text, "\nfile = /") != NULL);
        CHECK(strstr(text, "\ninterpolation = linear\ndelay = 0\n") != NULL);
        free(text);
    }
    static const char *const held[] = {
        "input.interpolation=hold", "input.delay=0.0040000000000000001",
    };
    text = round_trip_at(__LINE__, "table.ini", held, 2);
    if (text != NULL) {
        CHECK(strstr(text, "\ninterpolation = hold\n"
                     "delay = 0.0040000000000000001\n") != NULL);
        free(text);
    }
    free(ROUND_TRIP("crlf.ini"));
    static const char *const cases[] = {
        LUMPED SOLVER "[friction]\nmodel = karnopp\ntau_c = 0.01\ntau_s = 0.015"
        "\nphidot_eps = 0.02\n[input]\ntype = sine\namplitude = 0.1\n"
        "frequency = 0.7\n[output]\nevents = true\ncolumns = p_phi,t\n"
        "precision = 9\n",
        LUMPED SOLVER "[friction]\nmodel = coulomb\ntau_c = 0.3\ntau_v = 1e-3\n"
        "[input]\ntype = ramp\nstart = 0.25\nslope = -0.1\n[initial]\n"
        "phi = -0\nphidot = 0.1\ntheta = 3.141592653589793\nthetadot = -2\n",
        LUMPED "b_theta = 0.1\n[solver]\nt_end = 1e3\nmethod = bdf\n"
        "rtol = 1e-6\natol = 1e-9\nmax_step = 0.01\nmax_steps = 7\n"
        "max_events = 3\n[friction]\nmodel = viscous\ntau_v = 0.2\n"
        "[input]\ntype = step\ntime = 0.1\nvalue = 1e-300\n",
        LUMPED SOLVER "[input]\ntype = constant\nvalue = 0.30000000000000004\n"
        "[output]\ndt = 0.1\n",
    };
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        char name[32];
        snprintf(name, sizeof name, "rt%zu.ini", i);
        free(round_trip_at(__LINE__, write_temp(name, cases[i]), NULL, 0));
    }
    static const char *const sets[] = {
        "friction.tau_s=0.02", "solver.rtol=1e-8", "output.dt=0.005",
    };
    free(round_trip_at(__LINE__, "lund.ini", sets, 3));
}

/* The rigid-body set: its defaults (J_py = J_px, J_pz = 0, g = 9.81) and
 * the lumped values it gives, against the formulas computed here with
 * numbers whose products are exact in binary (powers of two); and a lumped
 * set's beta_s. */
static void test_rigid(void)
{
    fu_scenario sc;
    fu_error err;
    if (load_text("[model]\nJ_arm = 0.25\nl_a = 0.5\nm_p = 2\nl_cm = 0.25\n"
                  "J_px = 0.125\n" SOLVER, NULL, 0, &sc, &err) != 0) {
        fprintf(stderr, "rigid: %s\n", err.msg);
        check_failures++;
        return;
    }
    CHECK(sc.model_set == FU_SET_RIGID);
    CHECK(sc.rb.J_py == 0.125 && sc.rb.J_pz == 0 && sc.rb.g == 9.81);
    CHECK(sc.p.alpha == 0.25 + 2 * 0.25);          /* J_arm + m l_a^2 */
    CHECK(sc.p.beta == 0.125 + 2 * 0.0625);        /* J_px + m l_cm^2 */
    CHECK(sc.p.beta_s == sc.p.beta);               /* J_py = J_px, J_pz = 0 */
    CHECK(sc.p.gamma == 2 * 0.5 * 0.25);
    CHECK(sc.p.delta == 2 * 0.25 * 9.81);
    fu_scenario_free(&sc);

    if (load_text("[model]\nJ_arm = 0.25\nl_a = 0.5\nm_p = 2\nl_cm = 0.25\n"
                  "J_px = 0.125\nJ_py = 0.0625\nJ_pz = 0.09375\ng = 8\n"
                  SOLVER, NULL, 0, &sc, &err) != 0) {
        fprintf(stderr, "rigid: %s\n", err.msg);
        check_failures++;
        return;
    }
    CHECK(sc.p.alpha == 0.25 + 0.5 + 0.09375);
    CHECK(sc.p.beta == 0.125 + 0.125);
    CHECK(sc.p.beta_s == 0.0625 + 0.125 - 0.09375);
    CHECK(sc.p.delta == 2 * 0.25 * 8);
    fu_scenario_free(&sc);

    if (load_text(LUMPED "beta_s = -0.5\n" SOLVER, NULL, 0, &sc, &err) != 0) {
        fprintf(stderr, "beta_s: %s\n", err.msg);
        check_failures++;
        return;
    }
    CHECK(sc.model_set == FU_SET_LUMPED && sc.p.beta == 2
          && sc.p.beta_s == -0.5);
    fu_scenario_free(&sc);
}

int main(void)
{
    snprintf(temp_dir, sizeof temp_dir, "%s/fu-scenario-XXXXXX",
             getenv("TMPDIR") && strlen(getenv("TMPDIR")) < 32
                 ? getenv("TMPDIR") : "/tmp");
    if (mkdtemp(temp_dir) == NULL) {
        perror("mkdtemp");
        return 1;
    }
    test_numbers();
    test_lund();
    test_defaults();
    test_syntax_accepted();
    test_syntax_rejected();
    test_nul_byte();
    test_values_rejected();
    test_model_rules();
    test_rigid();
    test_friction_rules();
    test_input_rules();
    test_solver_rules();
    test_sets();
    test_table();
    test_stdin();
    test_files();
    test_describe();
    remove_temps();
    return check_done();
}
