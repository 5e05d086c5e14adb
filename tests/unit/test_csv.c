/* Unit tests of the CSV module (furuta/csv.h): the column list parser, the
 * header, and rows: with precision 17 every double must read back
 * bit-identical through strtod, the mode column is an integer, and the
 * energy and p_phi columns are fu_model_energy / fu_model_p_phi of the
 * sample's state; with lower precision a value is its correctly rounded
 * decimal. A stream error must be reported. */
#include "check.h"
#include "rng.h"
#include "furuta/csv.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const fu_params lund = {0.0033472, 0.003885234375, 0.002487890625,
                               0.097624828125, 0.003885234375};

static void check_parse(const char *list, const fu_column *want, int nwant)
{
    fu_column cols[FU_COL_COUNT];
    int n = -1;
    const char *why = NULL;
    int rc = fu_csv_parse_columns(list, cols, &n, &why);
    if (rc != 0 || n != nwant) {
        fprintf(stderr, "columns \"%s\": rc %d, %d columns (%s), want %d\n",
                list, rc, n, why ? why : "", nwant);
        check_failures++;
        return;
    }
    for (int i = 0; i < n; i++)
        CHECK(cols[i] == want[i]);
}

static void check_rejected(const char *list)
{
    fu_column cols[FU_COL_COUNT];
    int n = -1;
    const char *why = NULL;
    if (fu_csv_parse_columns(list, cols, &n, &why) != -1) {
        fprintf(stderr, "columns \"%s\" accepted\n", list);
        check_failures++;
        return;
    }
    CHECK(why != NULL && why[0] != '\0');
}

static void test_parse_columns(void)
{
    const fu_column defaults[] = {FU_COL_T, FU_COL_PHI, FU_COL_PHIDOT,
                                  FU_COL_THETA, FU_COL_THETADOT, FU_COL_TAU_U,
                                  FU_COL_TAU_F, FU_COL_MODE, FU_COL_ENERGY};
    check_parse(FU_CSV_DEFAULT_COLUMNS, defaults, 9);
    check_parse("t,phi,phidot,theta,thetadot,tau_u,tau_f,mode,energy",
                defaults, 9);
    const fu_column reversed[] = {FU_COL_P_PHI, FU_COL_ENERGY, FU_COL_MODE,
                                  FU_COL_TAU_F, FU_COL_TAU_U, FU_COL_THETADOT,
                                  FU_COL_THETA, FU_COL_PHIDOT, FU_COL_PHI,
                                  FU_COL_T};
    check_parse("p_phi,energy,mode,tau_f,tau_u,thetadot,theta,phidot,phi,t",
                reversed, 10);
    const fu_column some[] = {FU_COL_T, FU_COL_PHI, FU_COL_ENERGY};
    check_parse(" t , phi ,energy ", some, 3);
    check_parse("t,phi,energy", some, 3);
    const fu_column one[] = {FU_COL_P_PHI};
    check_parse("p_phi", one, 1);

    check_rejected("t,foo");
    check_rejected("t,t");
    check_rejected("energy,phi,energy");
    check_rejected("");
    check_rejected(" ");
    check_rejected("t,,phi");
    check_rejected("t,");
    check_rejected(",t");
    check_rejected("t phi");
    check_rejected("T");
    check_rejected("time");
    check_rejected("t,phi,phidot,theta,thetadot,tau_u,tau_f,mode,energy,p_phi,t");

    /* every name parses back to its column */
    for (int c = 0; c < FU_COL_COUNT; c++) {
        const char *name = fu_csv_column_name((fu_column)c);
        CHECK(name != NULL);
        if (name == NULL)
            continue;
        fu_column want = (fu_column)c;
        check_parse(name, &want, 1);
    }
}

/* Reads the whole stream back into buf. */
static void slurp(FILE *f, char *buf, size_t size)
{
    rewind(f);
    size_t n = fread(buf, 1, size - 1, f);
    buf[n] = '\0';
}

static void test_header(void)
{
    FILE *f = tmpfile();
    if (f == NULL) {
        perror("tmpfile");
        check_failures++;
        return;
    }
    const fu_column cols[] = {FU_COL_ENERGY, FU_COL_T, FU_COL_MODE,
                              FU_COL_P_PHI};
    CHECK(fu_csv_write_header(f, cols, 4) == 0);
    char buf[256];
    slurp(f, buf, sizeof buf);
    CHECK(strcmp(buf, "energy,t,mode,p_phi\n") == 0);
    fclose(f);
}

static uint64_t rng_state = 0xDA942042E4DD58B5ULL;

static double rnd(void)
{
    return rng_unit(rng_splitmix64(&rng_state));
}

/* Doubles of all kinds: random mantissas over many decades, both signs,
 * and a few awkward ones. */
static double awkward(int i)
{
    static const double special[] = {0.0, -0.0, 1.0, -1.0, 0.1, 1e-300,
                                     -4.9406564584124654e-324, 1.7976931348623157e308,
                                     2.2250738585072014e-308, 0.30000000000000004,
                                     123456789012345678.0, 3.141592653589793};
    int ns = (int)(sizeof special / sizeof special[0]);
    if (i < ns)
        return special[i];
    double m = rnd() * 2 - 1;
    return ldexp(m, (int)(rnd() * 200) - 100);
}

static fu_sample random_sample(int i)
{
    fu_sample s;
    s.t = i < 12 ? fabs(awkward(i)) : rnd() * 100;
    s.y[0] = awkward(i);
    s.y[1] = awkward(i + 3);
    s.y[2] = i < 24 ? rnd() * 14 - 7 : awkward(i + 5);
    s.y[3] = rnd() * 20 - 10;
    s.tau_u = awkward(i + 7);
    s.tau_f = awkward(i + 11);
    s.mode = (int)(i % 3) - 1;
    /* energy must stay finite: bound the velocities */
    if (!(fabs(s.y[1]) < 1e100))
        s.y[1] = 1e100;
    return s;
}

#define NROWS 500

static void test_rows_roundtrip(void)
{
    fu_column cols[FU_COL_COUNT];
    int ncols;
    const char *why;
    CHECK(fu_csv_parse_columns("t,phi,phidot,theta,thetadot,tau_u,tau_f,mode,"
                               "energy,p_phi", cols, &ncols, &why) == 0);
    FILE *f = tmpfile();
    if (f == NULL) {
        perror("tmpfile");
        check_failures++;
        return;
    }
    static fu_sample samples[NROWS];
    CHECK(fu_csv_write_header(f, cols, ncols) == 0);
    for (int i = 0; i < NROWS; i++) {
        samples[i] = random_sample(i);
        CHECK(fu_csv_write_row(f, cols, ncols, 17, &lund, &samples[i]) == 0);
    }
    rewind(f);
    char line[4096];
    CHECK(fgets(line, sizeof line, f) != NULL);
    CHECK(strcmp(line, "t,phi,phidot,theta,thetadot,tau_u,tau_f,mode,energy,"
                       "p_phi\n") == 0);
    int rows = 0, bad = 0;
    while (fgets(line, sizeof line, f) && rows < NROWS) {
        const fu_sample *s = &samples[rows];
        double want[FU_COL_COUNT] = {
            s->t, s->y[0], s->y[1], s->y[2], s->y[3], s->tau_u, s->tau_f,
            s->mode, fu_model_energy(&lund, s->y[1], s->y[2], s->y[3]),
            fu_model_p_phi(&lund, s->y[1], s->y[2], s->y[3])};
        char *p = line;
        for (int c = 0; c < ncols; c++) {
            char *end;
            double got;
            if (cols[c] == FU_COL_MODE) {
                long m = strtol(p, &end, 10);
                got = (double)m;
            } else {
                got = strtod(p, &end);
            }
            char want_sep = c == ncols - 1 ? '\n' : ',';
            int same = got == want[cols[c]]
                       && signbit(got) == signbit(want[cols[c]]);
            if (end == p || *end != want_sep || !same) {
                if (bad++ < 10)
                    fprintf(stderr, "row %d column %s: read \"%.40s\" -> "
                            "%.17g, wrote %.17g\n", rows,
                            fu_csv_column_name(cols[c]), p, got,
                            want[cols[c]]);
                check_failures++;
                break;
            }
            p = end + 1;
        }
        rows++;
    }
    CHECK(rows == NROWS);
    CHECK(fgets(line, sizeof line, f) == NULL);
    fclose(f);
}

/* With `precision` digits a value reads back as its correctly rounded
 * %.{precision}g decimal, and the columns come in the order asked for. */
static void test_rows_precision(void)
{
    const fu_column cols[] = {FU_COL_ENERGY, FU_COL_PHIDOT, FU_COL_T,
                              FU_COL_MODE};
    const int precisions[] = {1, 3, 6, 12, 16};
    for (int k = 0; k < 5; k++) {
        int prec = precisions[k];
        for (int i = 12; i < 100; i++) {
            fu_sample s = random_sample(i);
            FILE *f = tmpfile();
            if (f == NULL) {
                check_failures++;
                return;
            }
            CHECK(fu_csv_write_row(f, cols, 4, prec, &lund, &s) == 0);
            char line[512];
            slurp(f, line, sizeof line);
            fclose(f);
            double vals[3] = {fu_model_energy(&lund, s.y[1], s.y[2], s.y[3]),
                              s.y[1], s.t};
            char *p = line;
            for (int c = 0; c < 3; c++) {
                char want[64], *end;
                snprintf(want, sizeof want, "%.*g", prec, vals[c]);
                double got = strtod(p, &end);
                if (end == p || *end != ',' || got != strtod(want, NULL)) {
                    fprintf(stderr, "precision %d: \"%s\" field %d, want %s\n",
                            prec, line, c, want);
                    check_failures++;
                    break;
                }
                p = end + 1;
            }
            CHECK(strtol(p, NULL, 10) == s.mode);
        }
    }
}

/* A stream that refuses writes must make the writers return -1. */
static void test_stream_error(void)
{
    FILE *f = fopen("/dev/null", "r");
    if (f == NULL) {
        perror("/dev/null");
        check_failures++;
        return;
    }
    fu_column cols[FU_COL_COUNT];
    int ncols;
    const char *why;
    CHECK(fu_csv_parse_columns(FU_CSV_DEFAULT_COLUMNS, cols, &ncols, &why) == 0);
    fu_sample s = random_sample(40);
    CHECK(fu_csv_write_header(f, cols, ncols) == -1);
    CHECK(fu_csv_write_row(f, cols, ncols, 17, &lund, &s) == -1);
    fclose(f);
}

int main(void)
{
    test_parse_columns();
    test_header();
    test_rows_roundtrip();
    test_rows_precision();
    test_stream_error();
    return check_done();
}
