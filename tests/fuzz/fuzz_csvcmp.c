/* libFuzzer harness: csvcmp's command line, and its reading and comparing
 * of two CSV files (tools/csvcmp.c, included here without its main()).
 *
 * The input is: lines starting with "--" (at most MAX_OPTIONS), each one
 * command-line argument, e.g. "--col phi=1e-6,0"; then REFERENCE, a NUL
 * byte, CANDIDATE; without a NUL byte the file is compared with itself.
 * (A NUL byte in CANDIDATE, after the first, is data: csvcmp must reject
 * it.) The arguments, with `-v` first so that the per-column report is
 * always written, go through csvcmp's own parse_args. The reports go to
 * stdout and the messages to stderr, as in the program (tools/fuzz runs
 * with -close_fd_mask=3).
 *
 * Oracles, each an abort(): the result is one of the three exit statuses,
 * and a file compared with itself is never reported as differing. */
#define CSVCMP_NO_MAIN
#include "../../tools/csvcmp.c"

#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void die(const char *what)
{
    fprintf(stderr, "fuzz_csvcmp: %s\n", what);
    abort();
}

/* fmemopen reads len bytes, NULs included; a 0-byte buffer is legal. */
static FILE *open_bytes(const uint8_t *bytes, size_t len)
{
    static char empty[1];
    FILE *fp = fmemopen(len ? (void *)bytes : empty, len, "r");
    if (fp == NULL)
        die("fmemopen failed");
    return fp;
}

static int compare(options *o, const uint8_t *a, size_t a_len,
                   const uint8_t *b, size_t b_len)
{
    csv_reader ref, cand;
    reader_attach(&ref, o->ref_path, open_bytes(a, a_len), 1);
    reader_attach(&cand, o->cand_path, open_bytes(b, b_len), 1);
    const int result = compare_files(o, &ref, &cand);
    reader_close(&cand);
    reader_close(&ref);
    if (result != CMP_SAME && result != CMP_DIFFER && result != CMP_ERROR)
        die("compare_files returned no exit status");
    return result;
}

#define MAX_OPTIONS 4

/* Takes the leading "--" lines of the input as arguments: argv[0..*argc-1]
 * gets "csvcmp", "-v", them, "reference", "candidate"; *data and *size
 * are moved past them. The arguments are malloc'ed into args[]. */
static void take_options(const uint8_t **data, size_t *size, char **argv,
                         int *argc, char **args, int *nargs)
{
    *argc = 0;
    *nargs = 0;
    argv[(*argc)++] = "csvcmp";
    argv[(*argc)++] = "-v";
    while (*nargs < MAX_OPTIONS && *size >= 2 && memcmp(*data, "--", 2) == 0) {
        const uint8_t *nl = memchr(*data, '\n', *size);
        const size_t len = nl ? (size_t)(nl - *data) : *size;
        char *arg = malloc(len + 1);
        if (arg == NULL)
            die("out of memory");
        memcpy(arg, *data, len);
        arg[len] = '\0';   /* a NUL inside ends the argument, as in argv */
        args[(*nargs)++] = arg;
        argv[(*argc)++] = arg;
        *data += len + (nl != NULL);
        *size -= len + (nl != NULL);
    }
    argv[(*argc)++] = "reference";
    argv[(*argc)++] = "candidate";
    argv[*argc] = NULL;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *argv[MAX_OPTIONS + 5], *args[MAX_OPTIONS];
    int argc, nargs;
    take_options(&data, &size, argv, &argc, args, &nargs);
    options o = { 0 };
    /* help shown (-1) or a usage error: nothing to compare */
    if (parse_args(argc, argv, &o) == 0) {
        const uint8_t *nul = memchr(data, '\0', size);
        if (nul == NULL) {
            if (compare(&o, data, size, data, size) == CMP_DIFFER)
                die("a file compared with itself differs");
        } else {
            const size_t a_len = (size_t)(nul - data);
            compare(&o, data, a_len, nul + 1, size - a_len - 1);
        }
    }
    free(o.overrides);
    for (int i = 0; i < nargs; i++)
        free(args[i]);
    return 0;
}
