/* libFuzzer harness: the table input's CSV reader, fu_input_load_table_stream.
 *
 * The input is the CSV file itself, read from memory.
 *
 * Oracles, each an abort(): a failed read says why and leaves the input
 * unchanged; a successful one gives what furuta/input.h promises: at least
 * one row, finite numbers, t strictly increasing. The table is read into an
 * fu_input that already holds one, which a successful read must replace
 * without a leak. */
#include "furuta/input.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void die(const char *what, const char *detail)
{
    fprintf(stderr, "fuzz_table: %s%s%s\n", what, detail ? ": " : "",
            detail ? detail : "");
    abort();
}

/* An input holding a one-row table, as after an earlier load. */
static void give_old_table(fu_input *in, double *old_t, double *old_u)
{
    memset(in, 0, sizeof *in);
    in->type = FU_INPUT_TABLE;
    in->n = 1;
    in->t = malloc(sizeof *in->t);
    in->u = malloc(sizeof *in->u);
    if (in->t == NULL || in->u == NULL)
        die("out of memory", NULL);
    in->t[0] = *old_t = -1.0;
    in->u[0] = *old_u = 42.0;
}

static void check_table(const fu_input *in)
{
    if (in->n < 1 || in->t == NULL || in->u == NULL)
        die("a successful read gave no rows", NULL);
    for (size_t i = 0; i < in->n; i++) {
        if (!isfinite(in->t[i]) || !isfinite(in->u[i]))
            die("a successful read gave a non-finite number", NULL);
        if (i > 0 && !(in->t[i] > in->t[i - 1]))
            die("a successful read gave times that do not increase", NULL);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* fmemopen reads size bytes, NULs included; a 0-byte buffer is legal */
    static char empty[1];
    FILE *fp = fmemopen(size ? (void *)data : empty, size, "r");
    if (fp == NULL)
        die("fmemopen failed", NULL);
    fu_input in;
    double old_t, old_u;
    give_old_table(&in, &old_t, &old_u);
    fu_error err;
    fu_error_clear(&err);
    const int rc = fu_input_load_table_stream(&in, fp, "fuzz.csv", &err);
    fclose(fp);
    if (rc == 0) {
        if (err.set)
            die("a successful read recorded an error", err.msg);
        check_table(&in);
    } else {
        if (rc != -1 || !err.set || err.msg[0] == '\0')
            die("a failed read gave no message", NULL);
        if (in.n != 1 || in.t[0] != old_t || in.u[0] != old_u)
            die("a failed read changed the input", err.msg);
    }
    fu_input_free(&in);
    return 0;
}
