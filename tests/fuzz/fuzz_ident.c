/* libFuzzer harness: the identification data reader, fu_ident_read, and
 * the identification on what it read, fu_ident_run (furuta/ident.h).
 *
 * The input is the CSV file itself, read from memory.
 *
 * Oracles, each an abort(): a failed read says why; a successful one gives
 * what furuta/ident.h promises: at least FU_IDENT_MIN_ROWS rows, finite
 * numbers (after the unwrapping of phi and theta too), t strictly
 * increasing. fu_ident_run (the default options, but a cutoff that suits
 * the sampling of the input) must then return one of its statuses, with a
 * message unless it succeeded; the sanitizers watch its numerics on data
 * nobody would record. */
#include "furuta/ident.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void die(const char *what, const char *detail)
{
    fprintf(stderr, "fuzz_ident: %s%s%s\n", what, detail ? ": " : "",
            detail ? detail : "");
    abort();
}

static void check_data(const fu_ident_data *d)
{
    if (d->n < FU_IDENT_MIN_ROWS)
        die("a successful read gave too few rows", NULL);
    for (size_t i = 0; i < d->n; i++) {
        if (!isfinite(d->t[i]) || !isfinite(d->phi[i])
            || !isfinite(d->theta[i]) || !isfinite(d->tau[i]))
            die("a successful read gave a non-finite number", NULL);
        if (i > 0 && !(d->t[i] > d->t[i - 1]))
            die("a successful read gave times that do not increase", NULL);
    }
}

static void identify(const fu_ident_data *d)
{
    fu_ident_options o;
    fu_ident_default_options(&o);
    /* The default 15 Hz cutoff suits 1 kHz recordings; for the small
     * inputs here, a cutoff whose window holds 2.5 times the samples
     * fu_ident_run demands, so that the run goes past its option check. */
    const double mean_dt = (d->t[d->n - 1] - d->t[0]) / (double)(d->n - 1);
    const double cutoff = FU_IDENT_DIFF_NU
                          / (2.5 * FU_IDENT_MIN_SIDE * mean_dt);
    if (isfinite(cutoff) && cutoff > 0) {
        o.cutoff = cutoff;
        o.eq_cutoff = cutoff / FU_IDENT_EQ_RATIO;
    }
    fu_ident_result *r = calloc(1, sizeof *r);   /* ~6 KB of warnings */
    if (r == NULL)
        die("out of memory", NULL);
    fu_error err;
    fu_error_clear(&err);
    const fu_ident_status st = fu_ident_run(d, &o, r, &err);
    if (st != FU_IDENT_OK && st != FU_IDENT_NOMEM
        && st != FU_IDENT_BAD_OPTIONS && st != FU_IDENT_NOT_IDENTIFIED)
        die("fu_ident_run returned no status", NULL);
    if (st != FU_IDENT_OK && (!err.set || err.msg[0] == '\0'))
        die("a failed identification gave no message", NULL);
    free(r);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* fmemopen reads size bytes, NULs included; a 0-byte buffer is legal */
    static char empty[1];
    FILE *fp = fmemopen(size ? (void *)data : empty, size, "r");
    if (fp == NULL)
        die("fmemopen failed", NULL);
    fu_ident_data d;
    fu_error err;
    fu_error_clear(&err);
    const int rc = fu_ident_read(fp, "fuzz.csv", &d, &err);
    fclose(fp);
    if (rc == 0) {
        if (err.set)
            die("a successful read recorded an error", err.msg);
        check_data(&d);
        identify(&d);
        fu_ident_data_free(&d);
    } else if (rc != -1 || !err.set || err.msg[0] == '\0') {
        die("a failed read gave no message", NULL);
    }
    return 0;
}
