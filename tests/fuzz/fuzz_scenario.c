/* libFuzzer harness: the scenario loader with --set overrides, and the
 * describe round trip.
 *
 * The input is a scenario file, except that every line starting with
 * "--set " is taken out of it and becomes an override (the rest of the
 * line, in order; at most MAX_SETS, later ones stay in the text), so that
 * a crasher reads like the command line that reproduces it:
 *
 *     [solver]
 *     t_end = 1
 *     --set solver.rtol=1e-8
 *
 * The scenario is named FU_FUZZ_SCENARIO_NAME (scenarios/fuzz.ini in the
 * source tree, set by meson): a relative table file such as data/torque.csv
 * resolves against scenarios/.
 *
 * Oracles, each an abort(): a failed load must say why (err set, a
 * message); a successful one must not record an error; and describe's
 * output must load back (no overrides) and describe to the same bytes
 * (README: the document describe prints is itself the scenario). */
#include "furuta/scenario.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef FU_FUZZ_SCENARIO_NAME
#define FU_FUZZ_SCENARIO_NAME "fuzz.ini"
#endif

#define SET_PREFIX "--set "
#define MAX_SETS 8

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* The input split into the scenario text and the overrides. */
typedef struct split_input {
    char *text;                 /* size bytes at most, not NUL-terminated */
    size_t text_len;
    char *sets[MAX_SETS];       /* NUL-terminated copies */
    int nsets;
} split_input;

static void die(const char *what, const char *detail)
{
    fprintf(stderr, "fuzz_scenario: %s%s%s\n", what, detail ? ": " : "",
            detail ? detail : "");
    abort();
}

static void *xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (p == NULL)
        die("out of memory", NULL);
    return p;
}

static void split(const uint8_t *data, size_t size, split_input *in)
{
    const size_t prefix_len = strlen(SET_PREFIX);
    in->text = xmalloc(size);
    in->text_len = 0;
    in->nsets = 0;
    size_t pos = 0;
    while (pos < size) {
        const uint8_t *nl = memchr(data + pos, '\n', size - pos);
        const size_t end = nl ? (size_t)(nl - data) + 1 : size;
        const size_t len = end - pos;
        if (in->nsets < MAX_SETS && len >= prefix_len
            && memcmp(data + pos, SET_PREFIX, prefix_len) == 0) {
            /* without the prefix and the '\n' */
            const size_t n = len - prefix_len - (nl != NULL);
            char *set = xmalloc(n + 1);
            memcpy(set, data + pos + prefix_len, n);
            set[n] = '\0';
            in->sets[in->nsets++] = set;
        } else {
            memcpy(in->text + in->text_len, data + pos, len);
            in->text_len += len;
        }
        pos = end;
    }
}

static void split_free(split_input *in)
{
    for (int i = 0; i < in->nsets; i++)
        free(in->sets[i]);
    free(in->text);
}

/* Loads len bytes of text; returns fu_scenario_load_stream's result. */
static int load(const char *text, size_t len, const char *const *sets,
                int nsets, fu_scenario *sc, fu_error *err)
{
    /* fmemopen reads len bytes, NULs included; a 0-byte buffer is legal */
    static char empty[1];
    FILE *in = fmemopen(len ? (void *)text : empty, len, "r");
    if (in == NULL)
        die("fmemopen failed", NULL);
    fu_error_clear(err);
    const int rc = fu_scenario_load_stream(in, FU_FUZZ_SCENARIO_NAME, sets,
                                           nsets, sc, err);
    fclose(in);
    if (rc != 0 && (rc != -1 || !err->set || err->msg[0] == '\0'))
        die("a failed load gave no message", NULL);
    if (rc == 0 && err->set)
        die("a successful load recorded an error", err->msg);
    return rc;
}

/* describe's text, malloc'ed; *len its length. */
static char *describe(const fu_scenario *sc, size_t *len)
{
    char *buf = NULL;
    FILE *out = open_memstream(&buf, len);
    if (out == NULL)
        die("open_memstream failed", NULL);
    const int rc = fu_scenario_describe(out, sc);
    if (fclose(out) != 0 || rc != 0)
        die("fu_scenario_describe failed", NULL);
    return buf;
}

static void check_round_trip(const fu_scenario *sc)
{
    size_t len1 = 0, len2 = 0;
    char *text1 = describe(sc, &len1);
    fu_scenario again;
    fu_error err;
    if (load(text1, len1, NULL, 0, &again, &err) != 0) {
        fprintf(stderr, "%s", text1);
        die("describe's output does not load back", err.msg);
    }
    char *text2 = describe(&again, &len2);
    if (len1 != len2 || memcmp(text1, text2, len1) != 0) {
        fprintf(stderr, "first:\n%s\nagain:\n%s", text1, text2);
        die("describe, load, describe gives other text", NULL);
    }
    free(text2);
    fu_scenario_free(&again);
    free(text1);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    split_input in;
    split(data, size, &in);
    fu_scenario sc;
    fu_error err;
    if (load(in.text, in.text_len, (const char *const *)in.sets, in.nsets,
             &sc, &err) == 0) {
        /* what describe refuses (a --set value no scenario can spell,
         * such as a [controller] value with " #") is not round-tripped */
        if (fu_scenario_describable(&sc) == NULL)
            check_round_trip(&sc);
        fu_scenario_free(&sc);
    }
    split_free(&in);
    return 0;
}
