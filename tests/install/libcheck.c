/* A program outside the build, compiled by tests/install/library.sh against
 * the INSTALLED libfuruta with nothing but pkg-config's flags (shared, and
 * --static): it uses the public API as a caller would.
 *
 *   libcheck version
 *       prints "FU_VERSION_STRING fu_version() FU_ABI_VERSION
 *       fu_abi_version() MAJOR.MINOR.PATCH"; status 1 when the library's
 *       version is not the headers'
 *   libcheck run file|text SCENARIO NAME TRAJ EVENTS [SET...]
 *       loads SCENARIO with the overrides SET ("SECTION.KEY=VALUE"): from
 *       the file, or read into memory and loaded as text named NAME (the
 *       text's bytes followed by bytes that are not part of it, which a
 *       loader reading past the length would trip on); runs it whole
 *       through row and event callbacks that count and hand each to
 *       fu_output, writing the CSV trajectory to TRAJ and the events file
 *       to EVENTS as furuta-sim does; prints "rows N events M"
 *   libcheck bad SCENARIO NAME [SET...]
 *       loads SCENARIO as text named NAME, which must fail: prints the
 *       error's message and exits with fu_error_exit_status (status 0 and
 *       "loaded" when it loads)
 * Any other failure: a message on stderr and status 1. */
#include <furuta/furuta.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* what follows a text in memory and is not part of it */
static const char beyond[] = "\n[nonsense\nnot = part of the text\n";

typedef struct counting_sink {
    fu_output *out;
    long rows, events;
} counting_sink;

static int on_row(void *ctx, const fu_sample *s)
{
    counting_sink *c = ctx;
    c->rows++;
    return fu_output_row(c->out, s);
}

static int on_event(void *ctx, double t, int from_mode, int to_mode,
                    const char *cause)
{
    counting_sink *c = ctx;
    c->events++;
    return fu_output_event(c->out, t, from_mode, to_mode, cause);
}

/* The file at path in a buffer of *len bytes and then `beyond`; NULL when
 * it cannot be read. */
static char *read_text(const char *path, size_t *len)
{
    FILE *in = fopen(path, "rb");
    size_t n = 0, cap = sizeof beyond, k;
    char *buf = malloc(cap);
    char chunk[4096];
    if (in == NULL || buf == NULL) {
        if (in != NULL)
            fclose(in);
        free(buf);
        return NULL;
    }
    while ((k = fread(chunk, 1, sizeof chunk, in)) > 0) {
        if (n + k + sizeof beyond > cap) {
            cap = 2 * (n + k + sizeof beyond);
            char *grown = realloc(buf, cap);
            if (grown == NULL) {
                free(buf);
                fclose(in);
                return NULL;
            }
            buf = grown;
        }
        memcpy(buf + n, chunk, k);
        n += k;
    }
    const int failed = ferror(in);
    fclose(in);
    if (failed) {
        free(buf);
        return NULL;
    }
    memcpy(buf + n, beyond, sizeof beyond);
    *len = n;
    return buf;
}

static int load(const char *how, const char *path, const char *name,
                const char *const *sets, int nsets, fu_scenario *sc,
                fu_error *err)
{
    if (strcmp(how, "file") == 0)
        return fu_scenario_load(path, sets, nsets, sc, err);
    size_t len = 0;
    char *text = read_text(path, &len);
    if (text == NULL) {
        memset(sc, 0, sizeof *sc);
        return fu_error_set(err, "libcheck: cannot read %s", path);
    }
    const int rc = fu_scenario_load_text(text, len, name, sets, nsets, sc,
                                         err);
    free(text);   /* the scenario keeps nothing of the text */
    return rc;
}

static int version(void)
{
    char triple[64];
    snprintf(triple, sizeof triple, "%d.%d.%d", FU_VERSION_MAJOR,
             FU_VERSION_MINOR, FU_VERSION_PATCH);
    printf("%s %s %d %d %s\n", FU_VERSION_STRING, fu_version(),
           FU_ABI_VERSION, fu_abi_version(), triple);
    return strcmp(FU_VERSION_STRING, fu_version()) == 0
           && strcmp(FU_VERSION_STRING, triple) == 0
           && FU_ABI_VERSION == fu_abi_version()
           && FU_VERSION_NUMBER == FU_VERSION_MAJOR * 10000
                                   + FU_VERSION_MINOR * 100 + FU_VERSION_PATCH
           ? 0 : 1;
}

static int run(char **argv, int nsets)
{
    const char *traj_path = argv[5], *events_path = argv[6];
    const char *const *sets = (const char *const *)argv + 7;
    fu_error err;
    fu_error_clear(&err);
    fu_scenario sc;
    FILE *traj = NULL, *events = NULL;
    int status = 1;

    if (load(argv[2], argv[3], argv[4], sets, nsets, &sc, &err) != 0) {
        fprintf(stderr, "libcheck: %s\n", err.msg);
        return fu_error_exit_status(&err);
    }
    traj = fopen(traj_path, "w");
    events = fopen(events_path, "w");
    if (traj == NULL || events == NULL) {
        fprintf(stderr, "libcheck: cannot create %s or %s\n", traj_path,
                events_path);
        goto cleanup;
    }
    fu_output out;
    if (fu_output_open(&out, &sc, traj, traj_path, FU_OUTPUT_CSV, events,
                       events_path, &err) != 0) {
        fprintf(stderr, "libcheck: %s\n", err.msg);
        goto cleanup;
    }
    counting_sink count = { &out, 0, 0 };
    const fu_sim_sink sink = { on_row, on_event, &count, NULL };
    fu_sim_stats stats;
    const fu_sim_status rc = fu_sim_run(&sc, &sink, &stats, &err);
    if (rc != FU_SIM_OK || fu_output_finish(&out, &err) != 0) {
        fprintf(stderr, "libcheck: %s\n", err.msg);
        status = fu_error_exit_status(&err);
        goto cleanup;
    }
    if (stats.rows != count.rows || out.rows != count.rows
        || stats.events != count.events) {
        fprintf(stderr, "libcheck: rows %ld (stats %ld, output %ld), "
                "events %ld (stats %ld)\n", count.rows, stats.rows, out.rows,
                count.events, stats.events);
        goto cleanup;
    }
    printf("rows %ld events %ld\n", count.rows, count.events);
    status = 0;

cleanup:
    if (events != NULL && fclose(events) != 0)
        status = 1;
    if (traj != NULL && fclose(traj) != 0)
        status = 1;
    fu_scenario_free(&sc);
    return status;
}

static int bad(char **argv, int nsets)
{
    const char *const *sets = (const char *const *)argv + 4;
    fu_error err;
    fu_error_clear(&err);
    fu_scenario sc;
    if (load("text", argv[2], argv[3], sets, nsets, &sc, &err) == 0) {
        fu_scenario_free(&sc);
        printf("loaded\n");
        return 0;
    }
    printf("%s\n", err.msg);
    return fu_error_exit_status(&err);
}

int main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "version") == 0)
        return version();
    if (argc >= 7 && strcmp(argv[1], "run") == 0
        && (strcmp(argv[2], "file") == 0 || strcmp(argv[2], "text") == 0))
        return run(argv, argc - 7);
    if (argc >= 4 && strcmp(argv[1], "bad") == 0)
        return bad(argv, argc - 4);
    fprintf(stderr, "usage: libcheck version | run file|text SCENARIO NAME "
            "TRAJ EVENTS [SET...] | bad SCENARIO NAME [SET...]\n");
    return 1;
}
